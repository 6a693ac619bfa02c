// Fuzzes the image reader (PPM) with arbitrary bytes as a .ppm file.
#include "core/image.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".ppm",
                            [](const std::string& path) { campelo::ReadImage(path); });
}
