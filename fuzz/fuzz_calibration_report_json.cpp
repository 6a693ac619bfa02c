// A calibration report folder's result.json as `campelo export notebook` reads it (the other
// files of the folder fixed and valid).
#include "fuzz/fuzz_report_folder.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return campelo::fuzz::RunReportFolder(
      data, size, "calibration_report", "result.json",
      {"preview.png", "line_histogram.png", "guides.png"}, [](const std::filesystem::path& dir) {
        std::ofstream(dir / "summary.md") << "# calibration\n";
        std::ofstream(dir / "line_histogram.csv") << "width_px,count\n1,2\n";
        std::ofstream(dir / "guides.csv") << "shadow_x,shadow_y,object_x,object_y\n0,0,1,1\n";
      });
}
