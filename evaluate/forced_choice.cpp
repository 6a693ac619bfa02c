#include "evaluate/forced_choice.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <set>
#include <sstream>

#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"
#include "core/json_reader.h"
#include "core/mat_image.h"
#include "core/stats.h"
#include "evaluate/drawing_controls.h"
#include "evaluate/evaluate_job.h"
#include "evaluate/profile_score.h"

namespace campelo {

namespace {

namespace fs = std::filesystem;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The naive baseline's histograms (each normalised): tone relative to the paper, gradient
// magnitude, and 8-neighbour LBP codes, over the figure at the profile scale.
std::vector<double> NaiveHistogram(const StyleProfile& p) {
  const cv::Mat luma = LumaOf(p.rgb);
  cv::Mat gx, gy, magnitude;
  cv::Sobel(luma, gx, CV_32F, 1, 0, 3);
  cv::Sobel(luma, gy, CV_32F, 0, 1, 3);
  cv::magnitude(gx, gy, magnitude);
  std::vector<double> tone(32, 0), gradient(32, 0), lbp(256, 0);
  double n = 0;
  for (int y = 1; y + 1 < luma.rows; ++y)
    for (int x = 1; x + 1 < luma.cols; ++x) {
      if (!p.figure.at<uchar>(y, x)) continue;
      const float c = luma.at<float>(y, x);
      tone[std::clamp(int((c - p.paper + 0.6) / 1.2 * 32), 0, 31)] += 1;
      gradient[std::clamp(int(magnitude.at<float>(y, x) / 2.0 * 32), 0, 31)] += 1;
      static constexpr int kDx[8] = {-1, 0, 1, 1, 1, 0, -1, -1},
                           kDy[8] = {-1, -1, -1, 0, 1, 1, 1, 0};
      int code = 0;
      for (int k = 0; k < 8; ++k) code |= (luma.at<float>(y + kDy[k], x + kDx[k]) >= c) << k;
      lbp[code] += 1;
      n += 1;
    }
  std::vector<double> h;
  for (auto* part : {&tone, &gradient, &lbp})
    for (double v : *part) h.push_back(n > 0 ? v / n : 0.0);
  return h;
}

double ChiSquare(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] + b[i] > 0) d += (a[i] - b[i]) * (a[i] - b[i]) / (a[i] + b[i]);
  return 0.5 * d;
}

struct Profiled {
  std::string name, category, group;
  CandidateLevel level;
  StyleProfile profile;
  std::vector<double> naive;
};

Profiled ProfileCropWindow(const CropWindow& w, const std::string& name,
                           const std::string& category, const std::string& group,
                           CandidateLevel level, int height) {
  Profiled p{name, category, group, level, {}, {}};
  ProfileOptions options;
  options.height_px = height;
  p.profile = Quietly([&] { return ComputeProfile(w.rgb, w.region, name, options); });
  p.naive = NaiveHistogram(p.profile);
  return p;
}

// One crop's drawing, its mirror (training only) and its controls, profiled.
struct CropProfiles {
  Profiled drawing, mirrored;
  std::vector<Profiled> controls;        // scored as candidates against this crop
  std::vector<Profiled> extra_controls;  // training only: other blur widths
};

CropProfiles ProfileCrop(const DrawingCrop& crop, const cv::Mat& sheet, int height, unsigned seed,
                         const std::vector<cv::Rect2d>& sheet_figures) {
  const CropWindow w = CutWindow(sheet, crop.region, crop.name);
  std::mt19937 rng(seed ^ std::hash<std::string>()(crop.name));
  CropProfiles c;
  const CandidateLevel control = CandidateLevel::kControl;
  c.drawing =
      ProfileCropWindow(w, crop.name, "drawing", crop.scan, CandidateLevel::kDrawing, height);
  c.mirrored = ProfileCropWindow(Mirrored(w), crop.name + " (mirrored)", "drawing", crop.scan,
                                 CandidateLevel::kDrawing, height);
  const StyleProfile& d = c.drawing.profile;
  const cv::Mat blank =
      BlankestPatch(sheet, cv::Size(int(crop.region.rect.width), int(crop.region.rect.height)),
                    d.paper, sheet_figures);
  if (!blank.empty())
    c.controls.push_back(ProfileCropWindow(BlankPaper(w, blank), crop.name + ": its blank paper",
                                           "blank", crop.scan, control, height));
  c.controls.push_back(
      ProfileCropWindow(Noise(w, rng), crop.name + ": noise", "noise", crop.scan, control, height));
  c.controls.push_back(ProfileCropWindow(Blurred(w, 0.025), crop.name + ": blurred", "blur",
                                         crop.scan, control, height));
  c.controls.push_back(ProfileCropWindow(Inverted(w), crop.name + ": inverted", "inverted",
                                         crop.scan, control, height));
  c.extra_controls.push_back(ProfileCropWindow(PureNoise(w, rng), crop.name + ": pure noise",
                                               "noise", crop.scan, control, height));
  for (double share : {0.01, 0.05})
    c.extra_controls.push_back(ProfileCropWindow(Blurred(w, share), crop.name + ": blurred", "blur",
                                                 crop.scan, control, height));
  return c;
}

std::vector<CropProfiles> ProfileCrops(const std::vector<DrawingCrop>& crops,
                                       const std::map<std::string, cv::Mat>& sheets, int height,
                                       unsigned seed) {
  std::map<std::string, std::vector<cv::Rect2d>> figures;
  for (const DrawingCrop& c : crops) figures[c.scan].push_back(c.region.rect);
  std::vector<CropProfiles> profiled;
  for (const DrawingCrop& c : crops)
    profiled.push_back(ProfileCrop(c, sheets.at(c.scan), height, seed, figures.at(c.scan)));
  return profiled;
}

std::vector<JudgeExample> MannerExamples(int height) {
  std::vector<JudgeExample> examples;
  for (const MannerRender& r : AnalyticMannerRenders(height)) {
    ProfileRegion region;
    region.paper_outside_figure = true;
    if (SetFigureMask(r.mask, 1, &region) < 64) continue;
    ProfileOptions options;
    options.height_px = height;
    const StyleProfile p = Quietly([&] { return ComputeProfile(r.rgb, region, r.name, options); });
    examples.push_back({p.stats, false, r.group, r.name});
  }
  return examples;
}

std::vector<JudgeExample> Examples(const std::vector<CropProfiles>& crops,
                                   const std::string& without_sheet) {
  std::vector<JudgeExample> examples;
  auto add = [&](const Profiled& p, bool drawing) {
    if (p.group == without_sheet) return;
    examples.push_back({p.profile.stats, drawing, p.group, p.name});
  };
  for (const CropProfiles& c : crops) {
    add(c.drawing, true);
    add(c.mirrored, true);
    for (const Profiled& p : c.controls) add(p, false);
    for (const Profiled& p : c.extra_controls) add(p, false);
  }
  return examples;
}

std::map<std::string, cv::Mat> LoadSheets(const std::vector<DrawingCrop>& crops) {
  std::map<std::string, cv::Mat> sheets;
  for (const DrawingCrop& c : crops)
    if (!sheets.count(c.scan)) sheets[c.scan] = LoadScan(c.scan).rgb;
  return sheets;
}

// Kendall's τ-b of two sequences.
double KendallTauB(const std::vector<double>& x, const std::vector<double>& y) {
  double concordant = 0, discordant = 0, ties_x = 0, ties_y = 0;
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = i + 1; j < x.size(); ++j) {
      const double dx = x[i] - x[j], dy = y[i] - y[j];
      if (dx == 0 && dy == 0) continue;
      if (dx == 0) {
        ties_x += 1;
      } else if (dy == 0) {
        ties_y += 1;
      } else {
        (dx * dy > 0 ? concordant : discordant) += 1;
      }
    }
  const double n =
      std::sqrt((concordant + discordant + ties_x) * (concordant + discordant + ties_y));
  return n > 0 ? (concordant - discordant) / n : kNan;
}

bool IsManner(CandidateLevel l) { return l == CandidateLevel::kOtherManner; }

ForcedChoiceMetrics Metrics(const std::vector<ForcedChoiceTarget>& targets, bool naive) {
  ForcedChoiceMetrics m;
  double pairs = 0, right = 0, dc = 0, dc_right = 0, dm = 0, dm_right = 0, cc = 0, cc_right = 0,
         cm = 0, cm_right = 0;
  std::vector<double> taus;
  for (const ForcedChoiceTarget& t : targets) {
    const auto score = [&](const ScoredCandidate& c) { return naive ? c.naive : c.score; };
    const ScoredCandidate* top = nullptr;
    for (const ScoredCandidate& c : t.candidates)
      if (!top || score(c) > score(*top)) top = &c;
    m.top1_drawing += top && top->level == CandidateLevel::kDrawing;
    ++m.targets;
    double best_campelo = -1, best_manner = -1;
    for (const ScoredCandidate& c : t.candidates) {
      if (c.level == CandidateLevel::kCampelo) best_campelo = std::max(best_campelo, score(c));
      if (IsManner(c.level)) best_manner = std::max(best_manner, score(c));
    }
    m.campelo_above_manners += best_campelo >= 0 && best_manner >= 0 && best_campelo > best_manner;
    taus.push_back(naive ? t.naive_tau : t.tau);
    for (const ScoredCandidate& a : t.candidates)
      for (const ScoredCandidate& b : t.candidates) {
        if (a.level <= b.level) continue;  // a is expected above b
        const double credit = score(a) > score(b) ? 1.0 : score(a) == score(b) ? 0.5 : 0.0;
        pairs += 1, right += credit;
        if (a.level == CandidateLevel::kDrawing && b.level == CandidateLevel::kControl)
          dc += 1, dc_right += credit;
        if (a.level == CandidateLevel::kDrawing && IsManner(b.level)) dm += 1, dm_right += credit;
        if (a.level == CandidateLevel::kCampelo && b.level == CandidateLevel::kControl)
          cc += 1, cc_right += credit;
        if (a.level == CandidateLevel::kCampelo && IsManner(b.level)) cm += 1, cm_right += credit;
      }
  }
  m.pairwise = pairs ? right / pairs : kNan;
  m.drawing_over_control = dc ? dc_right / dc : kNan;
  m.drawing_over_manner = dm ? dm_right / dm : kNan;
  m.campelo_over_control = cc ? cc_right / cc : kNan;
  m.campelo_over_manner = cm ? cm_right / cm : kNan;
  std::vector<double> finite;
  for (double t : taus)
    if (std::isfinite(t)) finite.push_back(t);
  if (!finite.empty()) {
    m.tau_median = stats::Quantile(finite, 0.5);
    m.tau_min = *std::min_element(finite.begin(), finite.end());
    m.tau_max = *std::max_element(finite.begin(), finite.end());
  }
  return m;
}

std::string ResolveScan(const fs::path& json_dir, const std::string& scan) {
  if (fs::path(scan).is_absolute()) return scan;
  std::error_code ec;
  for (fs::path d = json_dir; !d.empty(); d = d.parent_path()) {
    if (fs::exists(d / scan, ec)) return (d / scan).string();
    if (d == d.parent_path()) break;
  }
  return (json_dir / scan).string();  // reported missing when loaded
}

}  // namespace

std::vector<DrawingCrop> LoadDrawingCrops(const std::string& path) {
  const nlohmann::json j = ReadJsonFile(path);
  if (!j.is_object()) throw FileError(path, "a crops file must be a JSON object with \"heads\"");
  JsonReader r(j, path);
  r.Skip("about");
  const fs::path dir = fs::absolute(fs::path(path)).parent_path();
  std::vector<DrawingCrop> crops;
  std::set<std::string> names;
  for (JsonReader& h : r.Objects("heads", true)) {
    DrawingCrop c;
    c.name = h.String("name");
    if (!names.insert(c.name).second) h.Fail("name", "'" + c.name + "' names two crops");
    c.scan = ResolveScan(dir, h.String("scan"));
    h.Read("kind", &c.kind);
    h.Read("technique", &c.technique);
    const std::array<double, 4> rect = h.Rect("rect");
    c.region.rect = cv::Rect2d(rect[0], rect[1], rect[2], rect[3]);
    if (h.Has("polygon"))
      for (const glm::dvec2& q : h.Points("polygon", 3)) {
        if (q.x < -0.01 || q.x > 1.01 || q.y < -0.01 || q.y > 1.01)
          h.Fail("polygon", "points are fractions of the crop, 0..1");
        c.region.polygon.emplace_back(rect[0] + q.x * rect[2], rect[1] + q.y * rect[3]);
      }
    if (h.Has("paper")) {
      const std::array<double, 4> q = h.Rect("paper");
      c.region.paper_rect = cv::Rect2d(q[0], q[1], q[2], q[3]);
    }
    // Further keys (notes, sources) are the crop list's own business.
    crops.push_back(c);
  }
  if (crops.empty()) r.Fail("heads", "lists no crop");
  return crops;
}

std::vector<RenderCandidate> LoadRenderCandidates(const std::string& path) {
  const nlohmann::json j = ReadJsonFile(path);
  if (!j.is_object())
    throw FileError(path, "a renders file must be a JSON object with \"renders\"");
  JsonReader r(j, path);
  const std::string dir = fs::path(path).parent_path().string();
  std::vector<RenderCandidate> renders;
  for (JsonReader& e : r.Objects("renders", true)) {
    RenderCandidate c;
    c.name = e.String("name");
    c.image = ResolveBeside(dir, e.String("image"));
    c.mask = ResolveBeside(dir, e.String("mask"));
    c.manner = e.String("manner");
    e.Finish();
    renders.push_back(c);
  }
  r.Finish();
  return renders;
}

bool ForcedChoiceOptions::IsValid(std::string* why) const {
  if (crops_path.empty()) return *why = "the benchmark needs a crops file (--drawings)", false;
  if (profile_height < 64 || profile_height > 1024)
    return *why = "the profile height must be 64..1024 pixels", false;
  return judge.IsValid(why);
}

ForcedChoiceSummary RunForcedChoice(const ForcedChoiceOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  const std::vector<DrawingCrop> crops = LoadDrawingCrops(options.crops_path);
  const std::map<std::string, cv::Mat> sheets = LoadSheets(crops);
  const std::vector<CropProfiles> profiled =
      ProfileCrops(crops, sheets, options.profile_height, options.seed);
  std::vector<Profiled> renders;
  for (const RenderCandidate& r : options.renders) {
    ProfileRegion region;
    region.paper_outside_figure = true;
    ProfileOptions po;
    po.height_px = options.profile_height;
    Profiled p{r.name,
               r.manner,
               "",
               r.manner == "campelo" ? CandidateLevel::kCampelo : CandidateLevel::kOtherManner,
               Quietly([&] { return ProfileImage(r.image, region, po, r.mask, 1); }),
               {}};
    p.naive = NaiveHistogram(p.profile);
    renders.push_back(std::move(p));
  }

  ForcedChoiceSummary summary;
  summary.crops = int(crops.size());
  summary.sheets = int(sheets.size());
  std::map<std::string, DrawingJudge> judges;  // one per held-out sheet
  const std::vector<JudgeExample> manners = MannerExamples(options.profile_height);
  for (const auto& [sheet, image] : sheets) {
    std::vector<JudgeExample> examples = Examples(profiled, sheet);
    examples.insert(examples.end(), manners.begin(), manners.end());
    judges[sheet] = TrainDrawingJudge(examples, options.judge);
  }
  for (size_t t = 0; t < crops.size(); ++t) {
    const CropProfiles& target = profiled[t];
    const DrawingJudge& judge = judges.at(crops[t].scan);
    ForcedChoiceTarget result;
    result.name = crops[t].name, result.sheet = crops[t].scan;
    std::vector<const Profiled*> candidates;
    for (const CropProfiles& other : profiled)
      if (other.drawing.group != target.drawing.group) candidates.push_back(&other.drawing);
    for (const Profiled& r : renders) candidates.push_back(&r);
    for (const Profiled& c : target.controls) candidates.push_back(&c);
    std::vector<double> scores, naive, levels;
    for (const Profiled* c : candidates) {
      const ProfileComparison comparison =
          CompareProfiles(c->profile, target.drawing.profile, judge);
      ScoredCandidate s{c->name,
                        c->category,
                        c->level,
                        comparison.Score("both"),
                        -ChiSquare(c->naive, target.drawing.naive),
                        comparison.drawing_likeness,
                        {}};
      if (c->level != CandidateLevel::kDrawing) s.reasons = judge.Explain(c->profile.stats);
      scores.push_back(s.score), naive.push_back(s.naive), levels.push_back(double(c->level));
      result.candidates.push_back(std::move(s));
    }
    result.tau = KendallTauB(scores, levels);
    result.naive_tau = KendallTauB(naive, levels);
    summary.targets.push_back(std::move(result));
  }
  summary.judge = Metrics(summary.targets, false);
  summary.naive = Metrics(summary.targets, true);
  std::ostringstream protocol;
  protocol << summary.crops << " drawing crops from " << summary.sheets
           << " sheets; for each, the other sheets' drawings, " << renders.size()
           << " renders and the crop's own controls (its sheet's blank paper, noise at its "
              "figure's mean and sd, blurred by 2.5% of its height, tone-inverted) are scored "
              "against it by a judge trained without any crop of its sheet (leave-one-sheet-out); "
              "expected order: drawing > campelo > other manners > control.";
  summary.protocol = protocol.str();
  return summary;
}

namespace {

std::string Cell(double v, int digits = 2) {
  return std::isfinite(v) ? FormatFixed(v, digits) : "—";
}

}  // namespace

std::string ForcedChoiceMarkdown(const ForcedChoiceSummary& s) {
  std::ostringstream md;
  md << s.protocol << "\n\n";
  md << "| measure | campelo's judge | naive baseline (χ² of tone, gradient, LBP histograms) |\n";
  md << "|---|---|---|\n";
  auto row = [&](const char* what, double a, double b) {
    md << "| " << what << " | " << Cell(a) << " | " << Cell(b) << " |\n";
  };
  row("cross-category pairs in the expected order", s.judge.pairwise, s.naive.pairwise);
  row("drawing > control", s.judge.drawing_over_control, s.naive.drawing_over_control);
  row("drawing > phong/toon/lines", s.judge.drawing_over_manner, s.naive.drawing_over_manner);
  row("campelo render > control", s.judge.campelo_over_control, s.naive.campelo_over_control);
  row("campelo render > phong/toon/lines", s.judge.campelo_over_manner,
      s.naive.campelo_over_manner);
  md << "| top-scored candidate is a drawing | " << s.judge.top1_drawing << " of "
     << s.judge.targets << " | " << s.naive.top1_drawing << " of " << s.naive.targets << " |\n";
  md << "| Kendall τ per target (median; min … max) | " << Cell(s.judge.tau_median) << "; "
     << Cell(s.judge.tau_min) << " … " << Cell(s.judge.tau_max) << " | " << Cell(s.naive.tau_median)
     << "; " << Cell(s.naive.tau_min) << " … " << Cell(s.naive.tau_max) << " |\n";
  return md.str();
}

nlohmann::json ForcedChoiceToJson(const ForcedChoiceSummary& s) {
  using nlohmann::json;
  auto finite = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };
  auto metrics = [&](const ForcedChoiceMetrics& m) {
    return json{{"pairwise", finite(m.pairwise)},
                {"drawing_over_control", finite(m.drawing_over_control)},
                {"drawing_over_manner", finite(m.drawing_over_manner)},
                {"campelo_over_control", finite(m.campelo_over_control)},
                {"campelo_over_manner", finite(m.campelo_over_manner)},
                {"campelo_above_manners", m.campelo_above_manners},
                {"top1_drawing", m.top1_drawing},
                {"targets", m.targets},
                {"tau_median", finite(m.tau_median)},
                {"tau_min", finite(m.tau_min)},
                {"tau_max", finite(m.tau_max)}};
  };
  json targets = json::array();
  for (const ForcedChoiceTarget& t : s.targets) {
    json candidates = json::array();
    for (const ScoredCandidate& c : t.candidates)
      candidates.push_back({{"name", c.name},
                            {"category", c.category},
                            {"score", c.score},
                            {"naive", c.naive},
                            {"drawing_likeness", c.drawing_likeness},
                            {"reasons", c.reasons}});
    targets.push_back({{"name", t.name},
                       {"sheet", t.sheet},
                       {"tau", finite(t.tau)},
                       {"naive_tau", finite(t.naive_tau)},
                       {"candidates", candidates}});
  }
  return json{{"protocol", s.protocol},    {"crops", s.crops},          {"sheets", s.sheets},
              {"judge", metrics(s.judge)}, {"naive", metrics(s.naive)}, {"targets", targets}};
}

DrawingJudge TrainJudgeOnCrops(const std::string& crops_path, int profile_height, unsigned seed,
                               const JudgeOptions& judge) {
  const std::vector<DrawingCrop> crops = LoadDrawingCrops(crops_path);
  const std::map<std::string, cv::Mat> sheets = LoadSheets(crops);
  const std::vector<CropProfiles> profiled = ProfileCrops(crops, sheets, profile_height, seed);
  std::vector<JudgeExample> examples = Examples(profiled, "");
  for (JudgeExample& e : MannerExamples(profile_height)) examples.push_back(std::move(e));
  return TrainDrawingJudge(examples, judge);
}

}  // namespace campelo
