#include "calibrate/calibrate_report.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "core/file_util.h"
#include "core/format.h"
#include "core/limits.h"
#include "core/mat_image.h"
#include "core/plot_canvas.h"

namespace campelo {
namespace {

using nlohmann::json;

json Num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string F(double v, int digits = 3) { return FormatFixed(v, digits); }

std::string Join(const std::string& dir, const char* name) {
  return (std::filesystem::path(dir) / name).string();
}

// Residual colour: green (on the fit) to red (4° or more off).
cv::Scalar ResidualColor(double degrees, bool outlier) {
  if (outlier) return cv::Scalar(255, 0, 255);
  const double t = std::min(std::abs(degrees) / 4.0, 1.0);
  return cv::Scalar(40, 255 * (1 - t), 255 * t);  // BGR
}

}  // namespace

json LinesToJson(const LineCalibration& c) {
  return json{{"mask", c.mask_given ? "given" : "extracted"},
              {"line_pixels", c.line_pixels},
              {"core_pixels", c.core_pixels},
              {"fringe_pixels", c.fringe_pixels},
              {"brightness_low", Num(c.brightness_low)},
              {"brightness_high", Num(c.brightness_high)},
              {"brightness_median", Num(c.brightness_median)},
              {"width_px_median", Num(c.width_px_median)},
              {"width_px_p10", Num(c.width_px_p10)},
              {"width_px_p25", Num(c.width_px_p25)},
              {"width_px_p75", Num(c.width_px_p75)},
              {"width_px_p90", Num(c.width_px_p90)},
              {"width_px_distance_transform_median", Num(c.width_px_dt_median)},
              {"width_fraction_of_height", Num(c.width_fraction_of_height)}};
}

json LightToJson(const LightFit& f) {
  json j{
      {"model", f.model},
      {"azimuth_deg", f.azimuth_deg},
      {"azimuth_sigma_deg", Num(f.azimuth_sigma_deg)},
      {"azimuth_ci95_deg", Num(f.azimuth_ci95_deg)},
      {"elevation_deg", f.elevation_deg},
      {"elevation_sigma_deg", Num(f.elevation_sigma_deg)},
      {"elevation_measured", f.elevation_measured},
      {"direction", {f.direction.x, f.direction.y, f.direction.z}},
      {"outliers", f.outliers},
      {"residuals_deg", f.residuals_deg},
      {"residuals_px", f.residuals_px},
      {"sigma_px", f.sigma_px},
      {"directional_rss", f.directional_rss},
      {"point_rss", f.point_model_fitted ? json(f.point_rss) : json(nullptr)},
      {"point_model_p_value", f.point_model_fitted ? json(f.point_model_p_value) : json(nullptr)},
      {"solver",
       {{"termination", f.summary.termination},
        {"iterations", f.summary.iterations},
        {"initial_cost", f.summary.initial_cost},
        {"final_cost", f.summary.final_cost},
        {"usable", f.summary.usable},
        {"message", f.summary.message}}}};
  if (!f.point_model_fitted) j["point_model_note"] = f.point_model_note;
  if (f.light_position_px)
    j["light_position_px"] = {f.light_position_px->x, f.light_position_px->y};
  return j;
}

json TonesToJson(const ToneCalibration& t) {
  return json{{"source", t.from_regions ? "regions" : "estimated from the tone distribution"},
              {"paper_color", {t.paper_color.r, t.paper_color.g, t.paper_color.b}},
              {"paper_brightness", t.paper_brightness},
              {"ambient_brightness", t.ambient_brightness},
              {"light_low", t.light_low},
              {"light_high", t.light_high},
              {"specular_brightness", t.specular_brightness},
              {"specular_fraction", t.specular_fraction},
              {"diffuse", t.diffuse},
              {"specular", t.specular},
              {"shininess", t.shininess},
              {"pixels",
               {{"paper", t.pixels_paper},
                {"darkest", t.pixels_darkest},
                {"light", t.pixels_light},
                {"specular", t.pixels_specular}}}};
}

std::string WriteLinesReport(const std::string& dir, const LineCalibration& c) {
  std::filesystem::create_directories(dir);
  constexpr int kBins = 50;
  std::vector<int> core(kBins, 0), fringe(kBins, 0);
  for (float v : c.core_brightness) ++core[std::clamp(int(v * kBins), 0, kBins - 1)];
  for (float v : c.fringe_brightness) ++fringe[std::clamp(int(v * kBins), 0, kBins - 1)];
  std::ostringstream csv;
  csv << "bin_low,bin_high,core,fringe\n";
  for (int i = 0; i < kBins; ++i)
    csv << F(double(i) / kBins, 2) << "," << F(double(i + 1) / kBins, 2) << "," << core[i] << ","
        << fringe[i] << "\n";
  WriteTextAtomically(Join(dir, "line_histogram.csv"), csv.str());
  std::ostringstream widths;
  widths << "width_px\n";
  for (float w : c.widths_px) widths << F(w, 3) << "\n";
  WriteTextAtomically(Join(dir, "line_widths.csv"), widths.str());
  WriteMat(c.mask, Join(dir, c.mask_given ? "line_mask_given.png" : "line_mask_extracted.png"));

  // The histogram (the paper's Fig. 9), cores dark, fringe grey, the fitted range marked.
  const float left = 60, top = 40, w = 600, h = 260;
  PlotCanvas plot{int(left + w + 30), int(top + h + 60)};
  plot.Text({left, 24},
            "Line brightness (Fig. 9): cores dark, anti-aliased fringe grey; fitted range dashed",
            13);
  int peak = 1;
  for (int i = 0; i < kBins; ++i) peak = std::max(peak, core[i] + fringe[i]);
  for (int i = 0; i < kBins; ++i) {
    const float x = left + w * i / kBins, bw = w / kBins - 1;
    const float hc = h * core[i] / peak, hf = h * fringe[i] / peak;
    plot.Rect({x, top + h - hc}, {bw, hc}, {0.35f, 0.25f, 0.18f});
    plot.Rect({x, top + h - hc - hf}, {bw, hf}, {0.75f, 0.75f, 0.75f});
  }
  plot.Line({left, top + h}, {left + w, top + h}, glm::vec3(0.2f));
  for (int k = 0; k <= 10; k += 2)
    plot.Text({left + w * k / 10.0f, top + h + 18}, F(k / 10.0, 1), 11, 0.5f);
  for (double v : {c.brightness_low, c.brightness_high}) {
    plot.Line({left + float(w * v), top}, {left + float(w * v), top + h}, {0.1f, 0.3f, 0.8f}, 1.5f,
              true);
  }
  plot.Text({left + w * 0.5f, top + h + 40}, "brightness (Rec.601 luma, 0 black .. 1 white)", 12,
            0.5f);
  plot.WritePng(Join(dir, "line_histogram.png"));
  plot.WriteSvg(Join(dir, "line_histogram.svg"));

  std::ostringstream md;
  md << "## Lines (paper §3.3.1)\n\n"
     << "- mask: "
     << (c.mask_given ? "given"
                      : "extracted automatically (black top-hat and ridge filter; "
                        "`line_mask_extracted.png`)")
     << ", " << c.line_pixels << " pixels: " << c.core_pixels << " stroke cores, "
     << c.fringe_pixels << " fringe (left out)\n"
     << "- core brightness: " << F(c.brightness_low) << " – " << F(c.brightness_high)
     << " (p5–p95; median " << F(c.brightness_median) << "); the paper measured 0.4 – 0.8\n"
     << "- stroke width along the skeleton: median " << F(c.width_px_median, 2) << " px (p10 "
     << F(c.width_px_p10, 2) << ", p25 " << F(c.width_px_p25, 2) << ", p75 " << F(c.width_px_p75, 2)
     << ", p90 " << F(c.width_px_p90, 2) << "; every width in "
     << "line_widths.csv), " << F(100.0 * c.width_fraction_of_height, 3)
     << "% of the image height\n\n"
     << "![histogram](line_histogram.png)\n\n";
  return md.str();
}

std::string WriteLightReport(const std::string& dir, const GuideSet& guides, const LightFit& f,
                             const Scan* scan) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "guide,shadow_x,shadow_y,object_x,object_y,residual_deg,residual_px,outlier\n";
  for (size_t i = 0; i < guides.guides.size(); ++i) {
    const Guide& g = guides.guides[i];
    const bool outlier =
        std::find(f.outliers.begin(), f.outliers.end(), int(i)) != f.outliers.end();
    csv << i << "," << F(g.shadow.x, 2) << "," << F(g.shadow.y, 2) << "," << F(g.object.x, 2) << ","
        << F(g.object.y, 2) << "," << F(f.residuals_deg[i], 4) << "," << F(f.residuals_px[i], 3)
        << "," << (outlier ? "true" : "false") << "\n";
  }
  WriteTextAtomically(Join(dir, "guides.csv"), csv.str());
  // Guides over the scan, coloured by residual; the fitted direction drawn from each shadow point.
  cv::Mat canvas;
  double s = 1.0;  // canvas pixels per image pixel
  if (scan) {
    scan->rgb.convertTo(canvas, CV_8UC3, 255.0);
    cv::cvtColor(canvas, canvas, cv::COLOR_RGB2BGR);
  } else {
    // Sized from the guides, but never past the plot limit: the figure is drawn smaller then.
    double w = std::max(1, guides.image_width), h = std::max(1, guides.image_height);
    for (const Guide& g : guides.guides)
      w = std::max(w, std::max(g.shadow.x, g.object.x) + 20),
      h = std::max(h, std::max(g.shadow.y, g.object.y) + 20);
    s = std::min(1.0, CurrentLimits().max_plot_px / std::max(w, h));
    canvas = cv::Mat(std::max(1, int(h * s)), std::max(1, int(w * s)), CV_8UC3,
                     cv::Scalar(255, 255, 255));
  }
  auto at = [s](const glm::dvec2& p) { return cv::Point2d(p.x * s, p.y * s); };
  const glm::dvec2 fitted(std::cos(glm::radians(f.azimuth_deg)),
                          -std::sin(glm::radians(f.azimuth_deg)));
  const int thickness = std::max(2, canvas.rows / 400);
  for (size_t i = 0; i < guides.guides.size(); ++i) {
    const Guide& g = guides.guides[i];
    const bool outlier =
        std::find(f.outliers.begin(), f.outliers.end(), int(i)) != f.outliers.end();
    const double length = glm::length(g.object - g.shadow);
    const glm::dvec2 tip = f.light_position_px ? *f.light_position_px : g.shadow + fitted * length;
    const glm::dvec2 end =
        f.light_position_px ? g.shadow + glm::normalize(tip - g.shadow) * length : tip;
    cv::line(canvas, at(g.shadow), at(end), cv::Scalar(255, 200, 0), 1, cv::LINE_AA);
    cv::line(canvas, at(g.shadow), at(g.object), ResidualColor(f.residuals_deg[i], outlier),
             thickness, cv::LINE_AA);
    cv::circle(canvas, at(g.shadow), thickness + 2, cv::Scalar(0, 0, 0), cv::FILLED, cv::LINE_AA);
    cv::putText(canvas, std::to_string(i), at(g.object) + cv::Point2d(6, 0),
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(255, 255, 255), 2);
  }
  cv::Mat rgb;
  cv::cvtColor(canvas, rgb, cv::COLOR_BGR2RGB);
  WriteMat(rgb, Join(dir, "guides.png"));

  std::ostringstream md;
  md << "## Light (paper §3.4.1, §3.5.1)\n\n"
     << "- model: " << f.model
     << (f.model == "point"
             ? " (the guides converge; F-test p = " + F(f.point_model_p_value, 4) + ")"
         : f.point_model_fitted
             ? " (a point light was fitted too and did not do better; F-test p = " +
                   F(f.point_model_p_value, 4) + ")"
             : " (point light " + f.point_model_note + ")")
     << "\n- azimuth " << F(f.azimuth_deg, 2) << "° ± " << F(f.azimuth_sigma_deg, 2)
     << "° (σ; 95% interval ± " << F(f.azimuth_ci95_deg, 2)
     << "°), from shadow toward object, counter-clockwise from +x, y up\n"
     << "- elevation " << F(f.elevation_deg, 2) << "°"
     << (f.elevation_measured ? " ± " + F(f.elevation_sigma_deg, 2) + "° from " +
                                    std::to_string(guides.sizes.size()) + " size pairs"
                              : " — NOT MEASURED (no size pairs): the paper's 45° assumed")
     << "\n- direction toward the light (camera frame): [" << F(f.direction.x) << ", "
     << F(f.direction.y) << ", " << F(f.direction.z) << "]\n"
     << "- " << guides.guides.size() << " guides, outliers: ";
  if (f.outliers.empty()) md << "none";
  for (int i : f.outliers) md << i << " ";
  md << "; residual scatter " << F(f.sigma_px, 2) << " px\n"
     << "- solver: " << f.summary.termination << " after " << f.summary.iterations
     << " iterations, cost " << F(f.summary.initial_cost, 4) << " → " << F(f.summary.final_cost, 4)
     << (f.summary.usable ? "" : " (NOT usable)") << "\n\n"
     << "![guides](guides.png)\n\n";
  return md.str();
}

std::string WriteTonesReport(const std::string& dir, const ToneCalibration& t) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv << "quantity,value\npaper_r," << t.paper_color.r << "\npaper_g," << t.paper_color.g
      << "\npaper_b," << t.paper_color.b << "\npaper_brightness," << t.paper_brightness
      << "\nambient_brightness," << t.ambient_brightness << "\nlight_low," << t.light_low
      << "\nlight_high," << t.light_high << "\nspecular_brightness," << t.specular_brightness
      << "\nspecular_fraction," << t.specular_fraction << "\ndiffuse," << t.diffuse << "\nspecular,"
      << t.specular << "\nshininess," << t.shininess << "\n";
  WriteTextAtomically(Join(dir, "tones.csv"), csv.str());
  std::ostringstream md;
  md << "## Tones (paper §3.4.1)\n\n"
     << "- from "
     << (t.from_regions ? "the labelled regions"
                        : "the scan's tone distribution (no regions given)")
     << "\n"
     << "- paper colour RGB [" << F(t.paper_color.r) << ", " << F(t.paper_color.g) << ", "
     << F(t.paper_color.b) << "], brightness " << F(t.paper_brightness) << "\n"
     << "- darkest tone (ambient) " << F(t.ambient_brightness) << " (the paper: 0.55); lit range "
     << F(t.light_low) << " – " << F(t.light_high) << " (the paper: 0.6 – 0.8)\n"
     << "- highlights: brightness " << F(t.specular_brightness) << ", "
     << F(100 * t.specular_fraction, 1) << "% of the lit area → diffuse " << F(t.diffuse)
     << ", specular " << F(t.specular) << ", shininess " << F(t.shininess, 1) << "\n\n";
  return md.str();
}

void WriteCalibrationSummary(const std::string& dir, const std::string& title,
                             const std::string& markdown, const json& result) {
  std::filesystem::create_directories(dir);
  WriteTextAtomically(Join(dir, "summary.md"), "# " + title + "\n\n" + markdown);
  WriteTextAtomically(Join(dir, "result.json"), result.dump(2) + "\n");
}

}  // namespace campelo
