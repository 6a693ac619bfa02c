#include "app/tune_window.h"

#include <cmath>
#include <iostream>
#include <map>
#include <opencv2/imgproc.hpp>

#include "app/highgui_module.h"
#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/format.h"
#include "core/light_angles.h"
#include "core/module_loader.h"
#include "evaluate/evaluate_job.h"
#include "render/style/style_schema.h"

namespace campelo::cli {
namespace {

constexpr const char* kWindow = "campelo tune";
constexpr int kSteps = 1000;
constexpr const char* kHelp =
    "drag: orbit   wheel: zoom   s: save style   p: save PNG   r: reset   h: help   q: quit\n"
    "trackbars: the style by stage (lines, shading, shadows, paper) and the light (azimuth, "
    "elevation)";

cv::Mat ToBgr(const Image& image) {
  cv::Mat m(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 c = glm::clamp(image.Rgb(x, y), 0.0f, 1.0f) * 255.0f;
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(c.b + 0.5f), uchar(c.g + 0.5f), uchar(c.r + 0.5f));
    }
  return m;
}

}  // namespace

const HighGui& LoadedHighGui() {
  static const HighGui& table = LoadModuleTable<HighGui>("campelo_window.so", "campelo_highgui");
  return table;
}

TuneWindow::TuneWindow(TuneSession* session, const TuneWindowOptions& options)
    : session_(session), options_(options) {
  if (!options.scan_path.empty()) {
    scan_ = LoadScan(options.scan_path).rgb;
    scan_profile_ = ComputeProfile(scan_, ProfileRegion{}, options.scan_path);
  }
  const LightAngles light = LightAnglesFromDirection(glm::dvec3(session->style().light.direction));
  light_azimuth_ = light.azimuth_deg;
  light_elevation_ = std::clamp(light.elevation_deg, 0.0, 90.0);
  for (const StyleKey& key : StyleKeys())
    if (key.HasSlider())
      trackbars_.push_back({this, key.Section(), key.key, key.slider_lo, key.slider_hi});
  // The light, as calibrate/ reports it: image-plane azimuth and elevation out of the picture.
  trackbars_.push_back({this, "light", "light.azimuth", 0.0, 360.0});
  trackbars_.push_back({this, "light", "light.elevation", 0.0, 90.0});
}

void TuneWindow::Execute(const std::string& command) {
  try {
    session_->Execute(command);
    error_.clear();
  } catch (const InputError& e) {
    error_ = e.what();
    std::cerr << "campelo tune: " << e.what() << "\n";
  }
  dirty_ = true;
}

void TuneWindow::OnTrackbar(const Trackbar& bar, int position) {
  if (!ready_) return;
  const double v = bar.lo + (bar.hi - bar.lo) * position / double(kSteps);
  if (bar.key == "light.azimuth" || bar.key == "light.elevation") {
    (bar.key == "light.azimuth" ? light_azimuth_ : light_elevation_) = v;
    Execute("light " + ShortestDecimal(light_azimuth_) + " " + ShortestDecimal(light_elevation_));
  } else {
    Execute("set " + bar.key + " " + ShortestDecimal(v));
  }
}

void TuneWindow::OnMouse(int event, int x, int y, int flags) {
  if (event == cv::EVENT_LBUTTONDOWN) dragging_ = true, last_x_ = x, last_y_ = y;
  if (event == cv::EVENT_LBUTTONUP) dragging_ = false, dirty_ = true;
  if (event == cv::EVENT_MOUSEMOVE && dragging_) {
    Execute("orbit " + ShortestDecimal(-0.4 * (x - last_x_)) + " " +
            ShortestDecimal(0.4 * (y - last_y_)));
    last_x_ = x, last_y_ = y;
  }
  if (event == cv::EVENT_MOUSEWHEEL)
    Execute(LoadedHighGui().mouse_wheel_delta(flags) > 0 ? "zoom 1.1" : "zoom 0.9090909");
}

void TuneWindow::PlaceTrackbars() {
  std::map<std::string, bool> made;
  const int size = session_->view().height;
  for (Trackbar& bar : trackbars_) {
    const std::string window = "campelo " + bar.stage;
    if (!made[window]) {
      LoadedHighGui().named_window(window, cv::WINDOW_NORMAL);
      // Stack the control windows to the right of the render (and the scan, when shown).
      const int right =
          session_->view().width + (scan_.empty() ? 0 : scan_.cols * size / scan_.rows) + 16;
      LoadedHighGui().move_window(window, right, 40 + 260 * int(made.size()));
      LoadedHighGui().imshow(window, cv::Mat(10, 400, CV_8UC3, cv::Scalar(235, 235, 235)));
      made[window] = true;
    }
    double value = bar.key == "light.azimuth" ? light_azimuth_
                   : bar.key == "light.elevation"
                       ? light_elevation_
                       : GetStyleScalar(session_->style(), *FindStyleKey(bar.key));
    const std::string name = bar.key.substr(bar.key.find('.') + 1);
    LoadedHighGui().create_trackbar(
        name, window, kSteps,
        [](int position, void* data) {
          const auto* b = static_cast<const Trackbar*>(data);
          b->window->OnTrackbar(*b, position);
        },
        &bar);
    const int position = int(std::lround((value - bar.lo) / (bar.hi - bar.lo) * kSteps));
    LoadedHighGui().set_trackbar_pos(name, window, std::clamp(position, 0, kSteps));
  }
}

void TuneWindow::Show() {
  const bool preview = dragging_;  // lower resolution while the mouse drags
  cv::Mat frame = ToBgr(session_->Render(preview ? 0.4f : 1.0f));
  if (preview)
    cv::resize(frame, frame, cv::Size(session_->view().width, session_->view().height), 0, 0,
               cv::INTER_LINEAR);
  if (!scan_.empty()) {
    if (!preview) {
      cv::Mat rgb;
      cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
      rgb.convertTo(rgb, CV_32FC3, 1.0 / 255.0);
      score_ = CompareProfiles(ComputeProfile(rgb, ProfileRegion{}, "render"), *scan_profile_)
                   .Score("both");
    }
    cv::Mat side;
    cv::resize(scan_, side, cv::Size(scan_.cols * frame.rows / scan_.rows, frame.rows));
    side.convertTo(side, CV_8UC3, 255.0);
    cv::cvtColor(side, side, cv::COLOR_RGB2BGR);
    cv::hconcat(frame, side, frame);
    cv::putText(frame, "crop score " + FormatFixed(score_, 2), cv::Point(12, 28),
                cv::FONT_HERSHEY_SIMPLEX, 0.7, cv::Scalar(20, 20, 20), 2, cv::LINE_AA);
  }
  if (!error_.empty())
    cv::putText(frame, error_.substr(0, 90), cv::Point(12, frame.rows - 14),
                cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 200), 1, cv::LINE_AA);
  LoadedHighGui().imshow(kWindow, frame);
  dirty_ = preview;
}

void TuneWindow::PrintReproduction() {
  std::string style_file = session_->SavedStyleFile(options_.start_style);
  if (style_file.empty()) {
    Execute("save " + options_.save_style);
    if (!error_.empty()) return;
    style_file = options_.save_style;
    std::cout << "saved the current style to " << style_file << "\n";
  }
  std::cout << "reproduce with: campelo render " << session_->RenderFlags() << " --style "
            << style_file << " -o OUT.png\n";
}

int TuneWindow::Run(const std::vector<std::string>& script) {
  LoadedHighGui().named_window(kWindow, cv::WINDOW_AUTOSIZE);
  LoadedHighGui().move_window(kWindow, 0, 0);
  LoadedHighGui().set_mouse_callback(
      kWindow,
      [](int event, int x, int y, int flags, void* data) {
        static_cast<TuneWindow*>(data)->OnMouse(event, x, y, flags);
      },
      this);
  PlaceTrackbars();
  ready_ = true;
  if (script.empty()) std::cout << kHelp << "\n";
  size_t next = 0;
  while (!session_->quit_requested()) {
    if (dirty_) Show();
    if (!script.empty()) {
      LoadedHighGui().wait_key(1);
      if (next >= script.size()) break;
      Execute(script[next++]);
      if (!error_.empty()) return 2;  // a bad script line is an error, as on the command line
      continue;
    }
    const int key = LoadedHighGui().wait_key(30);
    if (key == 'q' || key == 27) break;
    if (key == 's') {
      Execute("save " + options_.save_style);
      if (error_.empty()) PrintReproduction();
    }
    if (key == 'p')
      Execute("screenshot " + options_.save_png),
          std::cout << "saved " << options_.save_png << "\n";
    if (key == 'r') Execute("reset");
    if (key == 'h') std::cout << kHelp << "\n";
    if (LoadedHighGui().window_property(kWindow, cv::WND_PROP_VISIBLE) < 1) break;
  }
  PrintReproduction();
  LoadedHighGui().destroy_all_windows();
  return 0;
}

}  // namespace campelo::cli
