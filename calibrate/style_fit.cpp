#include "calibrate/style_fit.h"

#include <campelo/render.h>

#include <algorithm>
#include <filesystem>

#include "calibrate/calibrate_report.h"
#include "core/error.h"
#include "core/format.h"
#include "render/frame/renderer.h"
#include "render/style/style_schema.h"

namespace campelo {

StyleFitResult FitStyle(const Scan& scan, const StyleFitInputs& in) {
  StyleFitResult r;
  r.scan = scan;
  if (!in.line_mask.empty() &&
      (in.line_mask.cols != scan.rgb.cols || in.line_mask.rows != scan.rgb.rows))
    throw FileError(scan.path, "the line mask's size differs from the scan's");
  r.lines = CalibrateLines(scan, in.line_mask, in.lines);
  if (in.guides) {
    r.guides = in.guides;
    r.light = FitLight(*r.guides, in.light);
  }
  r.tones = in.regions.empty() ? EstimateTones(scan, r.lines.mask)
                               : CalibrateTones(scan, in.regions, r.lines.mask);
  Style& s = r.style;
  s = PresetStyle(in.base_preset);
  s.name = "calibrated from " + std::filesystem::path(scan.path).filename().string();
  auto fit = [](const char* key, double value) { return float(ClampToStyleRange(key, value)); };
  s.lines.brightness_dark = fit("lines.brightness_dark", r.lines.brightness_low);
  s.lines.brightness_light =
      std::max(s.lines.brightness_dark, fit("lines.brightness_light", r.lines.brightness_high));
  s.lines.width_px =
      fit("lines.width_px", r.lines.width_fraction_of_height * s.lines.reference_height_px);
  if (r.light) s.light.direction = glm::vec3(r.light->direction);
  s.paper.color = s.paper.background = glm::clamp(r.tones.paper_color, 0.0f, 1.0f);
  s.paper.age = 0.0f;  // the scan's sheet is measured as it is now, age and all
  s.shading.ambient_brightness = fit("shading.ambient_brightness", r.tones.ambient_brightness);
  s.shading.diffuse = fit("shading.diffuse", r.tones.diffuse);
  s.shading.specular = fit("shading.specular", r.tones.specular);
  s.shading.shininess = fit("shading.shininess", r.tones.shininess);
  r.media = CalibrateMedia(scan, in.regions, r.lines.mask, r.tones, s);
  s.wash.color = r.media.wash_color;
  s.wash.depth = fit("wash.depth", r.media.wash_depth);
  s.paper.grain = r.media.grain;
  s.paper.mottle = r.media.mottle;
  s.heightening.density = r.media.heightening_density;
  std::string why;
  if (!s.IsValid(&why)) throw InputError(scan.path + ": the fitted style is invalid: " + why);
  // The keys set above; the rest are the preset's, and the summary says so.
  std::vector<std::string> fitted = {"lines.brightness_dark",
                                     "lines.brightness_light",
                                     "lines.width_px",
                                     "paper.color",
                                     "paper.background",
                                     "paper.age",
                                     "shading.ambient_brightness",
                                     "shading.diffuse",
                                     "shading.specular",
                                     "shading.shininess",
                                     "wash.color",
                                     "wash.depth",
                                     "paper.grain",
                                     "paper.mottle",
                                     "heightening.density"};
  if (r.light) fitted.push_back("light.direction");
  for (const StyleKey& key : StyleKeys())
    if (std::find(fitted.begin(), fitted.end(), key.key) == fitted.end())
      r.kept_at_preset.push_back(key.key);
  if (!r.light) {
    const glm::vec3 d = s.light.direction;
    r.notes.push_back("light not fitted: no guides; kept light.direction (" + FormatFixed(d.x, 2) +
                      ", " + FormatFixed(d.y, 2) + ", " + FormatFixed(d.z, 2) + ") of the " +
                      in.base_preset + " preset (give --guides to fit it)");
  }
  r.notes.push_back(std::to_string(r.kept_at_preset.size()) + " of " +
                    std::to_string(StyleKeys().size()) + " style keys kept at the " +
                    in.base_preset + " preset's values (listed in the report)");
  return r;
}

StyleFitResult FitStyle(const StyleFitOptions& o) {
  const Scan scan = LoadScan(o.scan_path);
  StyleFitInputs in;
  if (!o.mask_path.empty()) in.line_mask = LoadMask(o.mask_path, scan.rgb.cols, scan.rgb.rows);
  if (!o.guides_path.empty()) in.guides = LoadGuides(o.guides_path);
  if (!o.regions_path.empty())
    in.regions = LoadRegions(o.regions_path, scan.rgb.cols, scan.rgb.rows);
  in.base_preset = o.base_preset;
  in.lines = o.lines;
  in.light = o.light;
  return FitStyle(scan, in);
}

nlohmann::json StyleFitResult::ToJson() const {
  nlohmann::json j{{"lines", LinesToJson(lines)},
                   {"tones", TonesToJson(tones)},
                   {"media",
                    {{"pixels_wash", media.pixels_wash},
                     {"pixels_paper", media.pixels_paper},
                     {"pixels_lit", media.pixels_lit},
                     {"deepest_wash_over_paper",
                      {media.deepest_ratio.r, media.deepest_ratio.g, media.deepest_ratio.b}},
                     {"paper_grain_sd", media.paper_grain_sd},
                     {"paper_mottle_sd", media.paper_mottle_sd},
                     {"white_stroke_share_of_lit", media.white_stroke_share}}},
                   {"style", StyleToJson(style)}};
  if (light) j["light"] = LightToJson(*light);
  j["notes"] = notes;
  j["kept_at_preset"] = kept_at_preset;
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
  View preview;
  preview.width = preview.height = 384;
  const Mesh scene = LoadMeshForView("", &preview);
  WriteImage(Render(scene, r.style, preview).final_image,
             (std::filesystem::path(dir) / "preview.png").string());
  md +=
      "## Preview\n\nThe built-in scene in the fitted style "
      "(`style.json`):\n\n![preview](preview.png)\n";
  md += "\n## What the fit did not measure\n\n";
  for (const std::string& note : r.notes) md += "- " + note + "\n";
  md += "\nKept at the " + o.base_preset + " preset: ";
  for (size_t i = 0; i < r.kept_at_preset.size(); ++i)
    md += (i ? ", `" : "`") + r.kept_at_preset[i] + "`";
  md += ".\n";
  WriteCalibrationSummary(
      dir, "Calibration of " + std::filesystem::path(o.scan_path).filename().string(), md,
      r.ToJson());
}

}  // namespace campelo
