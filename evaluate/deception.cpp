#include "evaluate/deception.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>

#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/format.h"
#include "core/mat_image.h"
#include "evaluate/drawing_controls.h"
#include "evaluate/drawing_features.h"
#include "evaluate/drawing_judge.h"
#include "evaluate/forced_choice.h"
#include "evaluate/style_profile.h"

namespace campelo {

namespace {

// Wilson's 95% interval of k successes in n.
void Wilson(int k, int n, double* low, double* high) {
  if (n == 0) {
    *low = 0, *high = 1;
    return;
  }
  constexpr double z = 1.959964;
  const double p = double(k) / n, d = 1 + z * z / n;
  const double center = (p + z * z / (2 * n)) / d;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4.0 * n * n)) / d;
  *low = std::max(0.0, center - half), *high = std::min(1.0, center + half);
}

// The patches of a profiled region: squares of patch_px, half overlapping, at least three
// quarters figure; each patch's features (the region's paper, its sheet's tooth).
std::vector<std::map<std::string, double>> Patches(const StyleProfile& p, int patch_px) {
  std::vector<std::map<std::string, double>> out;
  const int step = std::max(8, patch_px / 2);
  for (int y = 0; y + patch_px <= p.rgb.rows; y += step)
    for (int x = 0; x + patch_px <= p.rgb.cols; x += step) {
      const cv::Rect r(x, y, patch_px, patch_px);
      if (cv::countNonZero(p.figure(r)) < 0.75 * patch_px * patch_px) continue;
      std::map<std::string, double> s;
      AddDrawingFeatures(p.rgb(r).clone(), p.figure(r).clone(), p.paper_rgb, cv::Mat(), &s);
      const auto tooth = p.stats.find("paper_grain_sd");
      s["sheet_tooth"] = tooth == p.stats.end() ? std::nan("") : tooth->second;
      out.push_back(std::move(s));
    }
  return out;
}

StyleProfile QuietProfile(const cv::Mat& rgb, const ProfileRegion& region, const std::string& name,
                          int height) {
  ProfileOptions o;
  o.height_px = height;
  return Quietly([&] { return ComputeProfile(rgb, region, name, o); });
}

}  // namespace

bool DeceptionOptions::IsValid(std::string* why) const {
  if (crops_path.empty()) return *why = "deception needs the drawing crops (--drawings)", false;
  if (!masks.empty() && masks.size() != renders.size())
    return *why = "give one --mask per --render, or none", false;
  if (profile_height < 64 || profile_height > 1024)
    return *why = "the profile height must be 64..1024 pixels", false;
  if (patch_px < 16 || patch_px > profile_height)
    return *why = "the patch size must be 16 pixels up to the profile height", false;
  return true;
}

DeceptionSummary MeasureDeception(const DeceptionOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  const std::vector<DrawingCrop> crops = LoadDrawingCrops(options.crops_path);
  std::vector<JudgeExample> examples;
  std::map<std::string, cv::Mat> sheets;
  std::mt19937 rng(options.seed);
  for (const DrawingCrop& c : crops) {
    if (!sheets.count(c.scan)) sheets[c.scan] = LoadScan(c.scan).rgb;
    const CropWindow w = CutWindow(sheets[c.scan], c.region, c.name);
    const auto add = [&](const CropWindow& window, bool drawing, const std::string& what) {
      const StyleProfile p =
          QuietProfile(window.rgb, window.region, c.name + what, options.profile_height);
      for (auto& s : Patches(p, options.patch_px))
        examples.push_back({std::move(s), drawing, c.scan, c.name + what});
    };
    add(w, true, "");
    add(Noise(w, rng), false, ": noise");
    add(Blurred(w, 0.025), false, ": blurred");
    add(Inverted(w), false, ": inverted");
  }
  for (const MannerRender& r : AnalyticMannerRenders(options.profile_height)) {
    ProfileRegion region;
    region.paper_outside_figure = true;
    if (SetFigureMask(r.mask, 1, &region) < 64) continue;
    const StyleProfile p = QuietProfile(r.rgb, region, r.name, options.profile_height);
    for (auto& s : Patches(p, options.patch_px))
      examples.push_back({std::move(s), false, r.group, r.name});
  }
  DeceptionSummary summary;
  std::set<std::string> groups;
  for (const JudgeExample& e : examples) {
    groups.insert(e.group);
    (e.drawing ? summary.drawing_patches : summary.other_patches) += 1;
  }
  summary.sheets = int(sheets.size());
  // Sheet-wise cross-validation: each group's patches by a classifier trained without them.
  int right_drawing = 0, right_other = 0;
  for (const std::string& g : groups) {
    std::vector<JudgeExample> train;
    for (const JudgeExample& e : examples)
      if (e.group != g) train.push_back(e);
    const DrawingJudge judge = TrainDrawingJudge(train);
    for (const JudgeExample& e : examples)
      if (e.group == g) {
        const bool taken = judge.Probability(e.stats) >= 0.5;
        (e.drawing ? right_drawing : right_other) += taken == e.drawing;
      }
  }
  summary.heldout_drawing_accuracy = double(right_drawing) / std::max(1, summary.drawing_patches);
  summary.heldout_other_accuracy = double(right_other) / std::max(1, summary.other_patches);
  summary.heldout_accuracy =
      0.5 * (summary.heldout_drawing_accuracy + summary.heldout_other_accuracy);
  const DrawingJudge judge = TrainDrawingJudge(examples);
  for (size_t i = 0; i < options.renders.size(); ++i) {
    const cv::Mat rgb = LoadScan(options.renders[i]).rgb;
    ProfileRegion region;
    if (!options.masks.empty()) {
      region.paper_outside_figure = true;
      if (SetFigureMask(LoadMask(options.masks[i], rgb.cols, rgb.rows), 1, &region) < 64)
        throw FileError(options.masks[i], "the mask holds almost no figure");
    }
    const StyleProfile p = QuietProfile(rgb, region, options.renders[i], options.profile_height);
    DeceptionRate rate;
    rate.render = options.renders[i];
    for (const auto& s : Patches(p, options.patch_px)) {
      ++rate.patches;
      rate.taken += judge.Probability(s) >= 0.5;
    }
    if (rate.patches == 0)
      throw FileError(options.renders[i], "the figure holds no whole patch of " +
                                              std::to_string(options.patch_px) + " px");
    rate.rate = double(rate.taken) / rate.patches;
    Wilson(rate.taken, rate.patches, &rate.low, &rate.high);
    summary.renders.push_back(rate);
  }
  return summary;
}

std::string DeceptionMarkdown(const DeceptionSummary& s) {
  std::ostringstream md;
  md << "Classifier: " << s.drawing_patches << " drawing patches from " << s.sheets
     << " sheets against " << s.other_patches
     << " others (phong, toon, lines and paper renders of analytic scenes; noise, blurred and "
        "inverted copies of the crops). Held-out accuracy (sheet-wise cross-validation, balanced): "
     << FormatFixed(s.heldout_accuracy, 3) << " (drawings "
     << FormatFixed(s.heldout_drawing_accuracy, 3) << ", others "
     << FormatFixed(s.heldout_other_accuracy, 3) << ").\n\n";
  if (!s.renders.empty()) {
    md << "| render | patches | taken for a drawing | deception rate (95% interval) |\n";
    md << "|---|---|---|---|\n";
    for (const DeceptionRate& r : s.renders)
      md << "| " << r.render << " | " << r.patches << " | " << r.taken << " | "
         << FormatFixed(r.rate, 3) << " (" << FormatFixed(r.low, 3) << "–" << FormatFixed(r.high, 3)
         << ") |\n";
  }
  return md.str();
}

nlohmann::json DeceptionToJson(const DeceptionSummary& s) {
  nlohmann::json renders = nlohmann::json::array();
  for (const DeceptionRate& r : s.renders)
    renders.push_back({{"render", r.render},
                       {"patches", r.patches},
                       {"taken", r.taken},
                       {"rate", r.rate},
                       {"interval95", {r.low, r.high}}});
  return {{"drawing_patches", s.drawing_patches},
          {"other_patches", s.other_patches},
          {"sheets", s.sheets},
          {"heldout_accuracy", s.heldout_accuracy},
          {"heldout_drawing_accuracy", s.heldout_drawing_accuracy},
          {"heldout_other_accuracy", s.heldout_other_accuracy},
          {"renders", renders}};
}

}  // namespace campelo
