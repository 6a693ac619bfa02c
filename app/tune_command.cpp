// `campelo tune MESH [--style S.json] [--scan SCAN] [--script FILE]`: the paper's NPR tuning tool
// (Fig. 17) as an OpenCV window — the live render, trackbars for the style grouped by stage,
// mouse drag to orbit, wheel to zoom, the scan beside it with the live crop score. Keys and the
// headless --script drive the same TuneSession commands.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>

#include "app/commands.h"
#include "calibrate/scan_image.h"
#include "evaluate/evaluate_job.h"
#include "render/error.h"
#include "render/render_job.h"
#include "render/tune_session.h"

namespace campelo::cli {
namespace {

constexpr const char* kWindow = "campelo tune";
constexpr int kSteps = 1000;

struct Slider {
  const char* stage;
  const char* key;
  double lo, hi;
};
const Slider kSliders[] = {
    {"lines", "lines.width_px", 0.25, 5.0},
    {"lines", "lines.brightness_dark", 0.0, 1.0},
    {"lines", "lines.geometry_weight", 0.0, 1.0},
    {"lines", "lines.normal_depth_weight", 0.0, 1.0},
    {"lines", "lines.normal_gain", 0.0, 40.0},
    {"lines", "lines.depth_gain", 0.0, 400.0},
    {"lines", "lines.threshold", 0.0, 0.9},
    {"lines", "lines.crease_angle_deg", 5.0, 180.0},
    {"shading", "shading.ambient_brightness", 0.0, 1.0},
    {"shading", "shading.diffuse", 0.0, 1.0},
    {"shading", "shading.diffuse_exponent", 0.1, 6.0},
    {"shading", "shading.specular", 0.0, 1.0},
    {"shading", "shading.shininess", 1.0, 200.0},
    {"shadows", "shadows.pcf_radius", 0.0, 8.0},
    {"shadows", "shadows.bias_texels", 0.0, 10.0},
    {"paper", "paper.grain", 0.0, 0.2},
    // The light, as calibrate/ reports it: image-plane azimuth and elevation out of the picture.
    {"light", "light.azimuth", 0.0, 360.0},
    {"light", "light.elevation", 0.0, 90.0},
};

struct Ui {
  TuneSession* session = nullptr;
  double light_azimuth = 0, light_elevation = 45;
  bool ready = false;  // trackbar callbacks fired while the bars are being placed change nothing
  bool dirty = true, dragging = false;
  int last_x = 0, last_y = 0;
  std::string error;
};

cv::Mat ToBgr(const Image& image) {
  cv::Mat m(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 c = glm::clamp(image.Rgb(x, y), 0.0f, 1.0f) * 255.0f;
      m.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(c.b + 0.5f), uchar(c.g + 0.5f), uchar(c.r + 0.5f));
    }
  return m;
}

void Run(Ui& ui, const std::string& command) {
  try {
    ui.session->Execute(command);
    ui.error.clear();
  } catch (const InputError& e) {
    ui.error = e.what();
    std::cerr << "campelo tune: " << e.what() << "\n";
  }
  ui.dirty = true;
}

const char* kHelp =
    "drag: orbit   wheel: zoom   s: save style   p: save PNG   r: reset   h: help   q: quit\n"
    "trackbars: the style by stage (lines, shading, shadows, paper) and the light (azimuth, "
    "elevation)";

}  // namespace

Action AddTuneCommand(CLI::App& app) {
  struct Flags {
    std::string mesh, style, scan, script, preset,
        model_up = "+y", save_style = "campelo_tune_style.json", save_png = "campelo_tune.png";
    int size = 768;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand("tune", "The live tuning window (paper Fig. 17)");
  sub->add_option("MESH", f->mesh, "mesh file; none: the built-in scene");
  sub->add_option("--style", f->style, "style JSON to start from");
  sub->add_option("--preset", f->preset, "preset to start from");
  sub->add_option("--scan", f->scan,
                  "a drawing to show beside the render, with the live crop score");
  sub->add_option(
      "--script", f->script,
      "commands to run instead of waiting for keys (orbit, set, save, screenshot, quit, ...)");
  sub->add_option("--model-up", f->model_up, "the model's up axis")->capture_default_str();
  sub->add_option("--size", f->size, "render size (square)")->capture_default_str();
  sub->add_option("--save-style", f->save_style, "where 's' saves the style")
      ->capture_default_str();
  sub->add_option("--save-png", f->save_png, "where 'p' saves the image")->capture_default_str();
  return [f]() {
    TuneView view;
    view.width = view.height = f->size;
    if (!ParseAxis(f->model_up, &view.model_up))
      throw InputError("--model-up: '" + f->model_up + "' is not an axis");
    TuneSession session(f->mesh, ResolveStyle(f->style, f->preset), view);
    std::vector<std::string> script;
    if (!f->script.empty()) {
      std::ifstream in(f->script);
      if (!in) throw InputError(f->script + ": cannot read the script");
      for (std::string line; std::getline(in, line);) script.push_back(line);
    }
    cv::Mat scan;
    if (!f->scan.empty()) scan = LoadScan(f->scan).rgb;
    std::optional<CropFeatures> scan_features;
    if (!scan.empty()) scan_features = ComputeFeatures(MakeCrop(scan, {}, f->scan));

    Ui ui;
    ui.session = &session;
    cv::namedWindow(kWindow, cv::WINDOW_AUTOSIZE);
    cv::moveWindow(kWindow, 0, 0);
    cv::setMouseCallback(
        kWindow,
        [](int event, int x, int y, int flags, void* data) {
          Ui& u = *static_cast<Ui*>(data);
          if (event == cv::EVENT_LBUTTONDOWN) u.dragging = true, u.last_x = x, u.last_y = y;
          if (event == cv::EVENT_LBUTTONUP) u.dragging = false, u.dirty = true;
          if (event == cv::EVENT_MOUSEMOVE && u.dragging) {
            Run(u, "orbit " + std::to_string(-0.4 * (x - u.last_x)) + " " +
                       std::to_string(0.4 * (y - u.last_y)));
            u.last_x = x, u.last_y = y;
          }
          if (event == cv::EVENT_MOUSEWHEEL)
            Run(u, cv::getMouseWheelDelta(flags) > 0 ? "zoom 1.1" : "zoom 0.9090909");
        },
        &ui);
    // One control window per stage, a trackbar per parameter.
    std::map<std::string, bool> made;
    static std::vector<std::pair<Ui*, const Slider*>> bindings;
    bindings.clear();
    for (const Slider& s : kSliders) bindings.emplace_back(&ui, &s);
    auto keys = session.NumericKeys();
    {
      const glm::vec3 d = glm::normalize(session.style().light.direction);
      ui.light_azimuth = std::fmod(glm::degrees(std::atan2(d.y, d.x)) + 360.0, 360.0);
      ui.light_elevation = std::clamp(double(glm::degrees(std::asin(d.z))), 0.0, 90.0);
      keys.emplace_back("light.azimuth", ui.light_azimuth);
      keys.emplace_back("light.elevation", ui.light_elevation);
    }
    for (auto& binding : bindings) {
      const Slider& s = *binding.second;
      const std::string window = std::string("campelo ") + s.stage;
      if (!made[window]) {
        cv::namedWindow(window, cv::WINDOW_NORMAL);
        // Stack the control windows to the right of the render (and the scan, when shown).
        const int right = f->size + (scan.empty() ? 0 : scan.cols * f->size / scan.rows) + 16;
        cv::moveWindow(window, right, 40 + 260 * int(made.size()));
        cv::imshow(window, cv::Mat(10, 400, CV_8UC3, cv::Scalar(235, 235, 235)));
        made[window] = true;
      }
      double value = s.lo;
      for (const auto& [k, v] : keys)
        if (k == s.key) value = v;
      const int position = int(std::lround((value - s.lo) / (s.hi - s.lo) * kSteps));
      cv::createTrackbar(
          std::string(s.key).substr(std::string(s.key).find('.') + 1), window, nullptr, kSteps,
          [](int pos, void* data) {
            auto* b = static_cast<std::pair<Ui*, const Slider*>*>(data);
            const double v = b->second->lo + (b->second->hi - b->second->lo) * pos / double(kSteps);
            Ui& u = *b->first;
            if (!u.ready) return;
            const std::string key = b->second->key;
            if (key == "light.azimuth" || key == "light.elevation") {
              (key == "light.azimuth" ? u.light_azimuth : u.light_elevation) = v;
              Run(u, "light " + std::to_string(u.light_azimuth) + " " +
                         std::to_string(u.light_elevation));
            } else {
              Run(u, "set " + key + " " + std::to_string(v));
            }
          },
          &binding);
      cv::setTrackbarPos(std::string(s.key).substr(std::string(s.key).find('.') + 1), window,
                         std::clamp(position, 0, kSteps));
    }
    ui.ready = true;
    size_t next = 0;
    double score = -1;
    std::cout << kHelp << "\n";
    while (!session.quit_requested()) {
      if (ui.dirty) {
        const bool preview = ui.dragging;  // lower resolution while the mouse drags
        cv::Mat frame = ToBgr(session.Render(preview ? 0.4f : 1.0f));
        if (preview)
          cv::resize(frame, frame, cv::Size(session.view().width, session.view().height), 0, 0,
                     cv::INTER_LINEAR);
        if (!scan.empty()) {
          if (!preview) {
            cv::Mat rgb;
            cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
            rgb.convertTo(rgb, CV_32FC3, 1.0 / 255.0);
            score = OverallScore(
                "both", CompareCrops(ComputeFeatures(MakeCrop(rgb, {}, "render")), *scan_features));
          }
          cv::Mat side;
          cv::resize(scan, side, cv::Size(scan.cols * frame.rows / scan.rows, frame.rows));
          side.convertTo(side, CV_8UC3, 255.0);
          cv::cvtColor(side, side, cv::COLOR_RGB2BGR);
          cv::hconcat(frame, side, frame);
          char text[64];
          std::snprintf(text, sizeof(text), "crop score %.2f", score);
          cv::putText(frame, text, cv::Point(12, 28), cv::FONT_HERSHEY_SIMPLEX, 0.7,
                      cv::Scalar(20, 20, 20), 2, cv::LINE_AA);
        }
        if (!ui.error.empty())
          cv::putText(frame, ui.error.substr(0, 90), cv::Point(12, frame.rows - 14),
                      cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 200), 1, cv::LINE_AA);
        cv::imshow(kWindow, frame);
        ui.dirty = preview;
      }
      if (!script.empty()) {
        cv::waitKey(1);
        if (next >= script.size()) break;
        Run(ui, script[next++]);
        if (!ui.error.empty()) return 2;  // a bad script line is an error, as on the command line
        continue;
      }
      const int key = cv::waitKey(30);
      if (key == 'q' || key == 27) break;
      if (key == 's') {
        Run(ui, "save " + f->save_style);
        std::cout << "saved " << f->save_style << "; reproduce with: campelo render "
                  << session.RenderFlags() << " --style " << f->save_style << " -o OUT.png\n";
      }
      if (key == 'p')
        Run(ui, "screenshot " + f->save_png), std::cout << "saved " << f->save_png << "\n";
      if (key == 'r') Run(ui, "reset");
      if (key == 'h') std::cout << kHelp << "\n";
      if (cv::getWindowProperty(kWindow, cv::WND_PROP_VISIBLE) < 1) break;
    }
    std::cout << "view: campelo render " << session.RenderFlags() << "\n";
    cv::destroyAllWindows();
    return 0;
  };
}

}  // namespace campelo::cli
