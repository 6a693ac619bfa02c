// Fuzzes `campelo tune --script`: the script's lines checked by TuneSession::CheckScript on the
// built-in scene (a dry run: every command parsed and range-checked, nothing rendered or
// written), as the command does before its window opens.
#include <sstream>
#include <vector>

#include "app/jobs/tune_session.h"
#include "core/file_util.h"
#include "fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static campelo::TuneSession* session = [] {
    campelo::View view;
    view.width = view.height = 32;
    return new campelo::TuneSession("", campelo::PresetStyle("section3"), view);
  }();
  return campelo::fuzz::Run(data, size, ".txt", [](const std::string& path) {
    std::istringstream in(campelo::ReadWholeFile(path));
    std::vector<std::string> script;
    for (std::string line; std::getline(in, line);)
      if (line.find_first_not_of(" \t\r") != std::string::npos) script.push_back(line);
    session->CheckScript(script);
  });
}
