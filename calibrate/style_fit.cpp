#include "calibrate/style_fit.h"

#include <algorithm>
#include <filesystem>

#include "calibrate/calibrate_report.h"
#include "render/error.h"
#include "render/render_job.h"

namespace campelo {

StyleFitResult FitStyle(const StyleFitOptions& o) {
  StyleFitResult r;
  r.scan = LoadScan(o.scan_path);
  const Scan& scan = r.scan;
  const cv::Mat mask =
      o.mask_path.empty() ? cv::Mat() : LoadMask(o.mask_path, scan.rgb.cols, scan.rgb.rows);
  r.lines = CalibrateLines(scan, mask, o.lines);
  if (!o.guides_path.empty()) {
    r.guides = LoadGuides(o.guides_path);
    r.light = FitLight(*r.guides, o.light);
  }
  r.tones = o.regions_path.empty()
                ? EstimateTones(scan, r.lines.mask)
                : CalibrateTones(scan, LoadRegions(o.regions_path, scan.rgb.cols, scan.rgb.rows),
                                 r.lines.mask);
  Style& s = r.style;
  s = PresetStyle(o.base_preset);
  s.name = "calibrated from " + std::filesystem::path(o.scan_path).filename().string();
  s.lines.brightness_dark = float(std::clamp(r.lines.brightness_low, 0.0, 1.0));
  s.lines.brightness_light =
      float(std::clamp(r.lines.brightness_high, double(s.lines.brightness_dark), 1.0));
  s.lines.width_px =
      float(std::clamp(r.lines.width_fraction_of_height * s.lines.reference_height_px, 0.25, 50.0));
  if (r.light) s.light.direction = glm::vec3(r.light->direction);
  s.paper.color = s.paper.background = glm::clamp(r.tones.paper_color, 0.0f, 1.0f);
  s.shading.ambient_brightness = float(std::clamp(r.tones.ambient_brightness, 0.0, 1.0));
  s.shading.diffuse = float(std::clamp(r.tones.diffuse, 0.0, 2.0));
  s.shading.specular = float(std::clamp(r.tones.specular, 0.0, 2.0));
  s.shading.shininess = float(std::clamp(r.tones.shininess, 1.0, 10000.0));
  std::string why;
  if (!s.IsValid(&why)) throw InputError(o.scan_path + ": the fitted style is invalid: " + why);
  return r;
}

nlohmann::json StyleFitResult::ToJson() const {
  nlohmann::json j{
      {"lines", LinesToJson(lines)}, {"tones", TonesToJson(tones)}, {"style", StyleToJson(style)}};
  if (light) j["light"] = LightToJson(*light);
  return j;
}

void WriteStyleFitReport(const StyleFitResult& r, const StyleFitOptions& o,
                         const std::string& dir) {
  const Scan& scan = r.scan;
  std::string md = "Scan: `" + o.scan_path + "`\n\n";
  md += WriteLinesReport(dir, r.lines);
  if (r.light) md += WriteLightReport(dir, *r.guides, *r.light, &scan);
  md += WriteTonesReport(dir, r.tones);
  const std::string style_path = (std::filesystem::path(dir) / "style.json").string();
  SaveStyle(r.style, style_path);
  RenderJobOptions preview;
  preview.style_path = style_path;
  preview.camera.width = preview.camera.height = 384;
  preview.output_path = (std::filesystem::path(dir) / "preview.png").string();
  RunRenderJob(preview);
  md +=
      "## Preview\n\nThe built-in scene in the fitted style "
      "(`style.json`):\n\n![preview](preview.png)\n";
  WriteCalibrationSummary(
      dir, "Calibration of " + std::filesystem::path(o.scan_path).filename().string(), md,
      r.ToJson());
}

}  // namespace campelo
