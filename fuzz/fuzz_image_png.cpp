// Fuzzes the image reader (PNG) with arbitrary bytes as a .png file.
#include "core/image.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".png",
                            [](const std::string& path) { campelo::ReadImage(path); });
}
