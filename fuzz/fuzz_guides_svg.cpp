// Fuzzes the light-guide reader (SVG) with arbitrary bytes as a .svg file.
#include "calibrate/guides.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".svg",
                            [](const std::string& path) { campelo::LoadGuides(path); });
}
