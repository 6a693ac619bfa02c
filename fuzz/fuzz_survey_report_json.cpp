// The survey report folder's report.json as `campelo export notebook` reads it (the other files
// of the folder fixed and valid).
#include "fuzz/fuzz_report_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::RunReportFolder(
      data, size, "survey_report", "report.json", {"question_means.png", "votes_heatmap.png"},
      [](const std::filesystem::path& dir) {
        std::ofstream(dir / "questions.csv") << "question,n,mean\n1,2,5\n";
        std::ofstream(dir / "subjects.csv") << "subject,n,mean\nA,1,5\n";
        std::ofstream(dir / "votes.csv") << "subject,q1\nA,5\n";
        std::ofstream(dir / "report.md") << "# report\n";
      });
}
