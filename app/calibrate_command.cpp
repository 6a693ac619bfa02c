// `campelo calibrate lines|light|tones|fit|light-accuracy`.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "app/jobs/match_job.h"
#include "calibrate/calibrate_report.h"
#include "calibrate/light_accuracy.h"
#include "calibrate/style_fit.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"
#include "core/parse.h"
#include "core/provenance.h"
#include "evaluate/match_report.h"

namespace campelo::cli {

constexpr const char* kGuidesHelp =
    "light guides .json, .csv or .svg, each from a shadow point to the object point casting it; "
    "size pairs give the elevation (README: Input formats, docs/schemas/guides.schema.json)";
constexpr const char* kRegionsHelp =
    "tone regions .json: {\"regions\": [{\"label\": paper|darkest|light|specular, \"rect\": "
    "[x,y,w,h] or \"polygon\"}]} (docs/schemas/regions.schema.json)";

Action AddCalibrateCommand(CLI::App& app, CommandLine command_line) {
  struct Flags {
    std::string which, scan, mask, guides, regions, report, output, preset = "campelo";
    bool json = false;
    double noise = 3.0;
    LightAccuracyOptions accuracy;
    // calibrate match
    std::vector<std::string> scans, rects, polygons, polygon_fracs, papers;
    std::string mesh, start, keys, model_up = "+y", method = "subplex";
    float azimuth = 0, elevation = 0, fov = 30;
    MatchJobOptions job;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* cal = app.add_subcommand(
      "calibrate", "Fit the style from an artwork scan (paper §3.3.1, §3.4.1, §3.5.1)");
  cal->require_subcommand(1);
  auto common = [&](CLI::App* sub) {
    sub->add_flag("--json", f->json, "print the result as JSON");
    AddReportOption(sub, &f->report, "CSV data, PNG/SVG plots and a Markdown summary");
  };
  CLI::App* lines = cal->add_subcommand("lines", "Line brightness range and stroke width");
  lines->add_option("SCAN", f->scan, "the drawing")->required();
  lines->add_option("--mask", f->mask, "line mask (white = line pixels), as painted by a person");
  common(lines);
  CLI::App* light = cal->add_subcommand("light", "Light direction from guide lines");
  light->add_option("GUIDES", f->guides, kGuidesHelp)->required();
  light->add_option("--scan", f->scan, "the drawing, to plot the guides over it");
  light->add_option("--noise", f->noise, "endpoint noise prior, pixels")->capture_default_str();
  common(light);
  CLI::App* tones =
      cal->add_subcommand("tones", "Paper colour, darkest tone, lit range, highlights");
  tones->add_option("SCAN", f->scan, "the drawing")->required();
  tones->add_option("--regions", f->regions, kRegionsHelp)->required();
  common(tones);
  CLI::App* fit = cal->add_subcommand("fit", "Everything available → a complete style file");
  fit->add_option("SCAN", f->scan, "the drawing")->required();
  fit->add_option("--mask", f->mask, "line mask");
  fit->add_option("--guides", f->guides, kGuidesHelp);
  fit->add_option("--regions", f->regions, kRegionsHelp);
  AddPresetOption(fit, &f->preset, "base style")->capture_default_str();
  fit->add_option("-o,--output", f->output, "style .json to write")->required();
  common(fit);
  CLI::App* match = cal->add_subcommand(
      "match",
      "Render, profile and adjust the style until the render's profile matches the "
      "drawing's (closed loop)");
  match->add_option("SCAN", f->scan, "the drawing")->required();
  match->add_option("MESH", f->mesh,
                    "the mesh to render (.ply .obj .stl .gltf .glb; default: the built-in scene)");
  match->add_option("--rect", f->rects,
                    "the crop x,y,w,h in the scan's pixels (once per scan, in order)");
  match->add_option("--polygon", f->polygons, "the figure x1,y1,x2,y2,... in the scan's pixels");
  match->add_option("--polygon-frac", f->polygon_fracs,
                    "the figure as fractions of the crop (heads.json's convention)");
  match->add_option("--paper", f->papers, "blank paper x,y,w,h on the same sheet, or its luma");
  match->add_option("--scan", f->scans,
                    "another drawing of the same style (repeatable; its --rect etc. follow the "
                    "first scan's, in order); the target is the mean profile");
  match->add_option("--model-up", f->model_up, "the mesh's up axis: +y, +z, -x, ...")
      ->capture_default_str();
  auto* match_az = match->add_option("--azimuth", f->azimuth, "orbit about the up axis, degrees");
  auto* match_el = match->add_option("--elevation", f->elevation, "orbit up/down, degrees");
  match->add_option("--fov", f->fov, "vertical field of view, degrees")->capture_default_str();
  match->add_option("--guides", f->guides, std::string(kGuidesHelp) + "; the light is then held");
  match->add_option("--start", f->start, "style .json to start from");
  AddPresetOption(match, &f->preset, "the preset to start from")->capture_default_str();
  match->add_option("--keys", f->keys,
                    "comma-separated style keys to adjust (default: tone table, wash strength, "
                    "heightening, line weight, taper, density, hatching restraint, paper grain and "
                    "mottle)");
  match->add_flag("!--no-light", f->job.match.match_light,
                  "keep the start style's light (otherwise its azimuth and elevation are "
                  "adjusted too, unless --guides)");
  match->add_flag(
      "!--no-probe", f->job.match.probe_halfway,
      "skip the first look halfway to each key's far end (one render per key) before the "
      "local search");
  match->add_option("--budget", f->job.match.budget, "renders at most")->capture_default_str();
  match->add_option("--height,--size", f->job.match.render_height,
                    "render height inside the loop, pixels (default: the crop's own height, "
                    "within 64..512)");
  match->add_option("--method", f->method, "subplex | neldermead | bobyqa")->capture_default_str();
  match->add_option("--seed", f->job.match.seed, "paper.seed of every render")
      ->check(SeedRange(UINT32_MAX))
      ->capture_default_str();
  match->add_option("-o,--output", f->job.output_path, "the matched style .json")->required();
  common(match);
  CLI::App* accuracy =
      cal->add_subcommand("light-accuracy", "Monte Carlo accuracy of the light fit");
  accuracy->add_option("--trials", f->accuracy.trials, "trials per configuration")
      ->capture_default_str();
  accuracy->add_option("--guides", f->accuracy.guides, "guides per trial")->capture_default_str();
  accuracy->add_option("--noise", f->accuracy.noise_px, "endpoint noise σ, pixels")
      ->capture_default_str();
  accuracy->add_option("--seed", f->accuracy.seed, "random seed")
      ->check(SeedRange(UINT64_MAX))
      ->capture_default_str();
  accuracy->add_flag("--json", f->json, "print JSON");

  return [f, cal, command_line, match_az, match_el]() {
    const std::string which = cal->get_subcommands().front()->get_name();
    // Output paths are checked before any work: a bad one fails with nothing written.
    if (!f->report.empty() && which != "light-accuracy") CheckOutputDir(f->report);
    if (which == "fit") CheckOutputFile(f->output);
    // The report folder is written whole or not at all (core/file_util.h).
    FolderTransaction report(which != "light-accuracy" ? f->report : "", "calibrate " + which);
    const std::string& report_dir = report.path();
    nlohmann::json result;
    if (which == "lines") {
      const Scan scan = LoadScan(f->scan);
      const cv::Mat mask =
          f->mask.empty() ? cv::Mat() : LoadMask(f->mask, scan.rgb.cols, scan.rgb.rows);
      const LineCalibration c = CalibrateLines(scan, mask, LineCalibrationOptions{});
      result = LinesToJson(c);
      if (!report_dir.empty())
        WriteCalibrationSummary(report_dir, "Line calibration", WriteLinesReport(report_dir, c),
                                result);
    } else if (which == "light") {
      const GuideSet guides = LoadGuides(f->guides);
      LightFitOptions options;
      options.endpoint_noise_px = f->noise;
      const LightFit fit = FitLight(guides, options);
      result = LightToJson(fit);
      if (!report_dir.empty()) {
        std::optional<Scan> scan;
        if (!f->scan.empty()) scan = LoadScan(f->scan);
        WriteCalibrationSummary(report_dir, "Light calibration",
                                WriteLightReport(report_dir, guides, fit, scan ? &*scan : nullptr),
                                result);
      }
    } else if (which == "tones") {
      const Scan scan = LoadScan(f->scan);
      const ToneCalibration t =
          CalibrateTones(scan, LoadRegions(f->regions, scan.rgb.cols, scan.rgb.rows), cv::Mat());
      result = TonesToJson(t);
      if (!report_dir.empty())
        WriteCalibrationSummary(report_dir, "Tone calibration", WriteTonesReport(report_dir, t),
                                result);
    } else if (which == "match") {
      MatchJobOptions& job = f->job;
      std::vector<std::string> scans = {f->scan};
      scans.insert(scans.end(), f->scans.begin(), f->scans.end());
      auto nth = [](const std::vector<std::string>& v, size_t i, const char* flag, size_t n) {
        if (v.size() > n)
          throw InputError(std::string(flag) + ": given " + std::to_string(v.size()) +
                           " times for " + std::to_string(n) + " scans");
        return i < v.size() ? v[i] : std::string();
      };
      job.targets.clear();
      for (size_t i = 0; i < scans.size(); ++i) {
        MatchTarget t;
        t.scan_path = scans[i];
        t.region = ParseProfileRegion(nth(f->rects, i, "--rect", scans.size()),
                                      nth(f->polygons, i, "--polygon", scans.size()),
                                      nth(f->polygon_fracs, i, "--polygon-frac", scans.size()),
                                      nth(f->papers, i, "--paper", scans.size()));
        job.targets.push_back(t);
      }
      job.mesh_path = f->mesh;
      job.view.model_up = ParseModelUp(f->model_up);
      if (match_az->count()) job.view.azimuth_deg = f->azimuth;
      if (match_el->count()) job.view.elevation_deg = f->elevation;
      job.view.fov_deg = f->fov;
      job.start_style_path = f->start;
      job.preset = f->preset;
      job.guides_path = f->guides;
      job.report_dir = report_dir;
      job.match.keys.clear();
      if (!f->keys.empty()) job.match.keys = SplitList("--keys", f->keys);
      if (f->method == "bobyqa")
        job.match.method = MatchMethod::kBobyqa;
      else if (f->method == "neldermead")
        job.match.method = MatchMethod::kNelderMead;
      else if (f->method == "subplex")
        job.match.method = MatchMethod::kSubplex;
      else
        throw InputError("--method: '" + f->method + "' is not bobyqa, neldermead or subplex");
      std::string why;
      if (!job.IsValid(&why)) throw InputError(NameFlags(why));
      const bool tty = isatty(STDERR_FILENO);
      const StyleMatchSummary s = RunMatchJob(job, [&](const MatchEvaluation& e, int budget) {
        if (tty) {
          const int filled = 30 * (e.index + 1) / budget;
          std::fprintf(stderr, "\r[%-30s] %d/%d  distance %.3f  best %.3f",
                       std::string(size_t(filled), '#').c_str(), e.index + 1, budget, e.distance,
                       e.best);
        } else if (e.index % 10 == 0) {
          std::fprintf(stderr, "render %d/%d: distance %.3f, best %.3f\n", e.index + 1, budget,
                       e.distance, e.best);
        }
        return true;
      });
      if (tty) std::fprintf(stderr, "\n");
      if (!report_dir.empty()) {
        std::vector<std::string> inputs = scans;
        inputs.push_back(f->mesh);
        if (!f->start.empty()) inputs.push_back(f->start);
        if (!f->guides.empty()) inputs.push_back(f->guides);
        WriteProvenance(report_dir, "calibrate " + which, *command_line, inputs);
      }
      report.Commit();
      if (f->json) {
        nlohmann::json j = MatchSummaryToJson(s);
        j.erase("style");
        std::cout << j.dump(2) << "\n";
      } else {
        std::cout << MatchSummaryText(s) << "style: " << job.output_path << "\n";
        if (!f->report.empty()) std::cout << "report: " << f->report << "/summary.md\n";
      }
      return 0;
    } else if (which == "fit") {
      StyleFitOptions o;
      o.scan_path = f->scan, o.mask_path = f->mask, o.guides_path = f->guides,
      o.regions_path = f->regions;
      o.base_preset = f->preset;
      const StyleFitResult r = FitStyle(o);
      result = r.ToJson();
      if (!report_dir.empty()) WriteStyleFitReport(r, o, report_dir);
      SaveStyle(r.style, f->output);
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
    if (!report_dir.empty() && which != "light-accuracy") {
      WriteProvenance(report_dir, "calibrate " + which, *command_line,
                      {f->scan, f->mask, f->guides, f->regions});
    }
    report.Commit();
    if (f->json) {
      std::cout << result.dump(2) << "\n";
    } else {
      // The style itself is in the file written; the text shows what was measured.
      nlohmann::json shown = result;
      if (shown.contains("style")) shown["style"] = "written to " + f->output;
      std::cout << JsonAsText(shown);
      if (!f->report.empty()) std::cout << "report: " << f->report << "/summary.md\n";
    }
    return 0;
  };
}

}  // namespace campelo::cli
