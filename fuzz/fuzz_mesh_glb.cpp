// Fuzzes the glTF reader with arbitrary bytes as a .glb file (the JSON chunk reaches the text
// parser too, and buffer URIs the external-file path).
#include "fuzz/fuzz_input.h"
#include "render/scene/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".glb",
                            [](const std::string& path) { campelo::LoadMesh(path); });
}
