// An evaluation report folder's results.json as `campelo export notebook` reads it (the other
// files of the folder fixed and valid).
#include <filesystem>
#include <fstream>

#include "core/image.h"
#include "fuzz/fuzz_input.h"
#include "notebooks_export/notebook_export.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".json", [](const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(path).parent_path() / "evaluation_report";
    static const bool made = [&] {
      fs::create_directories(dir);
      campelo::Image png;
      png.Resize(2, 2, 3);
      campelo::WriteImage(png, (dir / "contact_sheet.png").string());
      std::ofstream(dir / "scores.csv") << "name,characteristic,lines_score\npair,both,5\n";
      std::ofstream(dir / "scores.md") << "| pair |\n";
      return true;
    }();
    (void)made;
    fs::copy_file(path, dir / "results.json", fs::copy_options::overwrite_existing);
    campelo::BuildNotebook(dir.string(), dir.string(), "figures");
  });
}
