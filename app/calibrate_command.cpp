// `campelo calibrate lines|light|tones|fit|light-accuracy`.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "calibrate/calibrate_report.h"
#include "calibrate/light_accuracy.h"
#include "calibrate/style_fit.h"
#include "core/error.h"
#include "core/provenance.h"

namespace campelo::cli {

Action AddCalibrateCommand(CLI::App& app, CommandLine command_line) {
  struct Flags {
    std::string which, scan, mask, guides, regions, report, output, preset = "campelo";
    bool json = false;
    double noise = 3.0;
    LightAccuracyOptions accuracy;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cal = app.add_subcommand(
      "calibrate", "Fit the style from an artwork scan (paper §3.3.1, §3.4.1, §3.5.1)");
  cal->require_subcommand(1);
  auto common = [&](CLI::App* sub) {
    sub->add_flag("--json", f->json, "print the result as JSON");
    sub->add_option("--report", f->report,
                    "folder for CSV data, PNG/SVG plots and a Markdown summary");
  };
  CLI::App* lines = cal->add_subcommand("lines", "Line brightness range and stroke width");
  lines->add_option("SCAN", f->scan, "the drawing")->required();
  lines->add_option("--mask", f->mask, "line mask (white = line pixels), as painted by a person");
  common(lines);
  CLI::App* light = cal->add_subcommand("light", "Light direction from guide lines");
  light->add_option("GUIDES", f->guides, "guides .json, .csv or .svg")->required();
  light->add_option("--scan", f->scan, "the drawing, to plot the guides over it");
  light->add_option("--noise", f->noise, "endpoint noise prior, pixels")->capture_default_str();
  common(light);
  CLI::App* tones =
      cal->add_subcommand("tones", "Paper colour, darkest tone, lit range, highlights");
  tones->add_option("SCAN", f->scan, "the drawing")->required();
  tones->add_option("--regions", f->regions, "regions .json (paper, darkest, light, specular)")
      ->required();
  common(tones);
  CLI::App* fit = cal->add_subcommand("fit", "Everything available → a complete style file");
  fit->add_option("SCAN", f->scan, "the drawing")->required();
  fit->add_option("--mask", f->mask, "line mask");
  fit->add_option("--guides", f->guides, "light guides");
  fit->add_option("--regions", f->regions, "tone regions");
  fit->add_option("--preset", f->preset, "base style")->capture_default_str();
  fit->add_option("-o,--output", f->output, "style .json to write")->required();
  common(fit);
  CLI::App* accuracy =
      cal->add_subcommand("light-accuracy", "Monte Carlo accuracy of the light fit");
  accuracy->add_option("--trials", f->accuracy.trials, "trials per configuration")
      ->capture_default_str();
  accuracy->add_option("--guides", f->accuracy.guides, "guides per trial")->capture_default_str();
  accuracy->add_option("--noise", f->accuracy.noise_px, "endpoint noise σ, pixels")
      ->capture_default_str();
  accuracy->add_option("--seed", f->accuracy.seed, "random seed")->capture_default_str();
  accuracy->add_flag("--json", f->json, "print JSON");

  return [f, cal, command_line]() {
    const std::string which = cal->get_subcommands().front()->get_name();
    nlohmann::json result;
    if (which == "lines") {
      const Scan scan = LoadScan(f->scan);
      const cv::Mat mask =
          f->mask.empty() ? cv::Mat() : LoadMask(f->mask, scan.rgb.cols, scan.rgb.rows);
      const LineCalibration c = CalibrateLines(scan, mask, LineCalibrationOptions{});
      result = LinesToJson(c);
      if (!f->report.empty())
        WriteCalibrationSummary(f->report, "Line calibration", WriteLinesReport(f->report, c),
                                result);
    } else if (which == "light") {
      const GuideSet guides = LoadGuides(f->guides);
      LightFitOptions options;
      options.endpoint_noise_px = f->noise;
      const LightFit fit = FitLight(guides, options);
      result = LightToJson(fit);
      if (!f->report.empty()) {
        std::optional<Scan> scan;
        if (!f->scan.empty()) scan = LoadScan(f->scan);
        WriteCalibrationSummary(f->report, "Light calibration",
                                WriteLightReport(f->report, guides, fit, scan ? &*scan : nullptr),
                                result);
      }
    } else if (which == "tones") {
      const Scan scan = LoadScan(f->scan);
      const ToneCalibration t =
          CalibrateTones(scan, LoadRegions(f->regions, scan.rgb.cols, scan.rgb.rows), cv::Mat());
      result = TonesToJson(t);
      if (!f->report.empty())
        WriteCalibrationSummary(f->report, "Tone calibration", WriteTonesReport(f->report, t),
                                result);
    } else if (which == "fit") {
      StyleFitOptions o;
      o.scan_path = f->scan, o.mask_path = f->mask, o.guides_path = f->guides,
      o.regions_path = f->regions;
      o.base_preset = f->preset;
      const StyleFitResult r = FitStyle(o);
      SaveStyle(r.style, f->output);
      result = r.ToJson();
      if (!f->report.empty()) WriteStyleFitReport(r, o, f->report);
    } else {
      const LightAccuracy a = MeasureLightAccuracy(f->accuracy);
      result = {{"trials", f->accuracy.trials},
                {"guides", f->accuracy.guides},
                {"noise_px", f->accuracy.noise_px},
                {"azimuth_median_error_deg", a.azimuth_median_error_deg},
                {"azimuth_p95_error_deg", a.azimuth_p95_error_deg},
                {"ci95_coverage", a.ci95_coverage},
                {"sigma_reported_mean_deg", a.sigma_reported_mean_deg},
                {"sigma_empirical_deg", a.sigma_empirical_deg},
                {"outlier_flagged_rate", a.outlier_flagged_rate},
                {"false_flag_rate_per_guide", a.false_flag_rate},
                {"outlier_trials_azimuth_median_error_deg", a.outlier_azimuth_median_error_deg},
                {"elevation_median_error_deg", a.elevation_median_error_deg},
                {"elevation_p95_error_deg", a.elevation_p95_error_deg},
                {"point_model_chosen_rate", a.point_model_chosen_rate}};
    }
    if (!f->report.empty() && which != "light-accuracy") {
      WriteProvenance(f->report, *command_line, {f->scan, f->mask, f->guides, f->regions});
    }
    if (f->json) {
      std::cout << result.dump(2) << "\n";
    } else {
      for (auto it = result.begin(); it != result.end(); ++it)
        std::cout << it.key() << ": " << it.value().dump() << "\n";
      if (!f->report.empty()) std::cout << "report: " << f->report << "/summary.md\n";
    }
    return 0;
  };
}

}  // namespace campelo::cli
