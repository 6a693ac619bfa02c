// campelo_window.so: OpenCV highgui behind the table of app/highgui_module.h.
#include "app/highgui_module.h"

#include <opencv2/highgui.hpp>

extern "C" __attribute__((visibility("default"))) const campelo::cli::HighGui* campelo_highgui() {
  static const campelo::cli::HighGui table{
      [](const std::string& window, int flags) { cv::namedWindow(window, flags); },
      [](const std::string& window, int x, int y) { cv::moveWindow(window, x, y); },
      [](const std::string& window, const cv::Mat& bgr) { cv::imshow(window, bgr); },
      [](const std::string& bar, const std::string& window, int count,
         cv::TrackbarCallback on_change,
         void* data) { return cv::createTrackbar(bar, window, nullptr, count, on_change, data); },
      [](const std::string& bar, const std::string& window, int position) {
        cv::setTrackbarPos(bar, window, position);
      },
      [](const std::string& window, cv::MouseCallback on_mouse, void* data) {
        cv::setMouseCallback(window, on_mouse, data);
      },
      [](int flags) { return cv::getMouseWheelDelta(flags); },
      [](int delay_ms) { return cv::waitKey(delay_ms); },
      [](const std::string& window, int property) {
        return cv::getWindowProperty(window, property);
      },
      [] { cv::destroyAllWindows(); },
  };
  return &table;
}
