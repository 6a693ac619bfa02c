// Fuzzes the style parser with arbitrary bytes as a .json file.
#include <campelo/style.h>

#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".json",
                            [](const std::string& path) { campelo::LoadStyle(path); });
}
