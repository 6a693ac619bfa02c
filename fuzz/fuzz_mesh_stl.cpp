// Fuzzes the STL reader with arbitrary bytes as a .stl file.
#include "fuzz/fuzz_input.h"
#include "render/scene/mesh_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".stl",
                            [](const std::string& path) { campelo::LoadMesh(path); });
}
