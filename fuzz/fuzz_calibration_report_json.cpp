// A calibration report folder's result.json as `campelo export notebook` reads it (the other
// files of the folder fixed and valid).
#include <filesystem>
#include <fstream>

#include "core/image.h"
#include "fuzz/fuzz_input.h"
#include "notebooks_export/notebook_export.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::Run(data, size, ".json", [](const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(path).parent_path() / "calibration_report";
    static const bool made = [&] {
      fs::create_directories(dir);
      campelo::Image png;
      png.Resize(2, 2, 3);
      for (const char* name : {"preview.png", "line_histogram.png", "guides.png"})
        campelo::WriteImage(png, (dir / name).string());
      std::ofstream(dir / "summary.md") << "# calibration\n";
      std::ofstream(dir / "line_histogram.csv") << "width_px,count\n1,2\n";
      std::ofstream(dir / "guides.csv") << "shadow_x,shadow_y,object_x,object_y\n0,0,1,1\n";
      return true;
    }();
    (void)made;
    fs::copy_file(path, dir / "result.json", fs::copy_options::overwrite_existing);
    campelo::BuildNotebook(dir.string(), dir.string(), "figures");
  });
}
