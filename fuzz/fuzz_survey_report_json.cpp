// The survey report folder's report.json as `campelo export notebook` reads it (the other files
// of the folder fixed and valid).
#include <filesystem>

#include "core/image.h"
#include "fuzz/fuzz_input.h"
#include "notebooks_export/notebook_export.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".json", [](const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(path).parent_path() / "survey_report";
    static const bool made = [&] {
      fs::create_directories(dir);
      campelo::Image png;
      png.Resize(2, 2, 3);
      for (const char* name : {"question_means.png", "votes_heatmap.png"})
        campelo::WriteImage(png, (dir / name).string());
      std::ofstream(dir / "questions.csv") << "question,n,mean\n1,2,5\n";
      std::ofstream(dir / "subjects.csv") << "subject,n,mean\nA,1,5\n";
      std::ofstream(dir / "votes.csv") << "subject,q1\nA,5\n";
      std::ofstream(dir / "report.md") << "# report\n";
      return true;
    }();
    (void)made;
    fs::copy_file(path, dir / "report.json", fs::copy_options::overwrite_existing);
    campelo::BuildNotebook(dir.string(), dir.string(), "figures");
  });
}
