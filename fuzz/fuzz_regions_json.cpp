// Fuzzes the tone-region reader with arbitrary bytes as a .json file.
#include "calibrate/tone_calibration.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".json",
                            [](const std::string& path) { campelo::LoadRegions(path, 640, 480); });
}
