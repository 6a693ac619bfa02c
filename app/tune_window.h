// The tuning window of `campelo tune` (the paper's Fig. 17 tool) over OpenCV highgui: the live
// render, one control window per style stage with a trackbar per key that has a slider range in
// render/style/style_schema.h, plus the light's azimuth and elevation; drag to orbit, wheel to
// zoom; the scan beside the render with the live crop score. Every control drives a TuneSession
// command, the same ones a --script runs.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/jobs/tune_session.h"
#include "evaluate/style_profile.h"

namespace campelo::cli {

struct TuneWindowOptions {
  std::string scan_path;  // optional drawing shown beside the render
  std::string save_style = "campelo_tune_style.json", save_png = "campelo_tune.png";
  std::string start_style;  // the --style file the session began from (may be empty)
};

class TuneWindow {
 public:
  TuneWindow(TuneSession* session, const TuneWindowOptions& options);
  // Runs the script's commands (exit 2 at the first bad one), or waits for keys and the mouse
  // until q, Esc or the window is closed. Returns the exit code.
  int Run(const std::vector<std::string>& script);

 private:
  struct Trackbar {
    TuneWindow* window;
    std::string stage, key;  // key: a style key, or light.azimuth / light.elevation
    double lo, hi;
  };
  void Execute(const std::string& command);
  void PlaceTrackbars();
  void OnTrackbar(const Trackbar& bar, int position);
  void OnMouse(int event, int x, int y, int flags);
  void Show();
  // Prints the `campelo render` command that reproduces the last frame, style file included
  // (the current style is saved to save_style first when no file holds it).
  void PrintReproduction();

  TuneSession* session_;
  TuneWindowOptions options_;
  cv::Mat scan_;
  std::optional<StyleProfile> scan_profile_;
  std::vector<Trackbar> trackbars_;
  double light_azimuth_ = 0, light_elevation_ = 45, score_ = -1;
  bool ready_ = false;  // trackbar callbacks fired while the bars are being placed change nothing
  bool dirty_ = true, dragging_ = false;
  int last_x_ = 0, last_y_ = 0;
  std::string error_;
};

}  // namespace campelo::cli
