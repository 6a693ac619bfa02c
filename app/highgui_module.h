// The OpenCV highgui calls of the tuning window, from a module (campelo_window.so) opened when
// the window opens: highgui brings Qt, OpenGL and X11 (~20 shared libraries, ~10 MB resident),
// which no other command needs (core/module_loader.h). The table mirrors highgui's functions;
// its enums and callback types come from the header, which links nothing by itself.
#pragma once

#include <opencv2/highgui.hpp>
#include <string>

namespace campelo::cli {

struct HighGui {
  void (*named_window)(const std::string& window, int flags);
  void (*move_window)(const std::string& window, int x, int y);
  void (*imshow)(const std::string& window, const cv::Mat& bgr);
  int (*create_trackbar)(const std::string& bar, const std::string& window, int count,
                         cv::TrackbarCallback on_change, void* data);
  void (*set_trackbar_pos)(const std::string& bar, const std::string& window, int position);
  void (*set_mouse_callback)(const std::string& window, cv::MouseCallback on_mouse, void* data);
  int (*mouse_wheel_delta)(int flags);
  int (*wait_key)(int delay_ms);
  double (*window_property)(const std::string& window, int property);
  void (*destroy_all_windows)();
};

// Throws EnvironmentError when the module cannot be found.
const HighGui& LoadedHighGui();

}  // namespace campelo::cli

extern "C" const campelo::cli::HighGui* campelo_highgui();  // the module's entry point
