// An evaluation report folder's results.json as `campelo export notebook` reads it (the other
// files of the folder fixed and valid).
#include "fuzz/fuzz_report_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::RunReportFolder(
      data, size, "evaluation_report", "results.json", {"contact_sheet.png"},
      [](const std::filesystem::path& dir) {
        std::ofstream(dir / "scores.csv") << "name,characteristic,lines_score\npair,both,5\n";
        std::ofstream(dir / "scores.md") << "| pair |\n";
      });
}
