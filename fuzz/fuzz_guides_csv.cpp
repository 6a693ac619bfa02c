// Fuzzes the light-guide reader (CSV) with arbitrary bytes as a .csv file.
#include "calibrate/guides.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".csv",
                            [](const std::string& path) { campelo::LoadGuides(path); });
}
