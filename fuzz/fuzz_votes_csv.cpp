// Fuzzes the questionnaire votes reader with arbitrary bytes as a .csv file.
#include "fuzz/fuzz_input.h"
#include "survey/survey_data.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".csv",
                            [](const std::string& path) { campelo::LoadVotes(path); });
}
