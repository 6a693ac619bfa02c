#include "evaluate/drawing_judge.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <set>

#include "core/error.h"
#include "core/json_reader.h"
#include "core/stats.h"
#include "evaluate/drawing_features.h"

namespace campelo {

namespace {

constexpr double kClip = 6;           // a standardised feature counts at most this many scales
constexpr double kSimilarityCap = 3;  // one feature's share of a distance, in drawing scales

double Value(const std::map<std::string, double>& stats, const std::string& name) {
  const auto it = stats.find(name);
  return it == stats.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

// Median and 1.4826 × MAD of the finite values (scale floored so that a constant feature
// standardises to 0).
void RobustCenterScale(std::vector<double> v, double* center, double* scale) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) {
    *center = 0, *scale = 1;
    return;
  }
  *center = stats::Quantile(v, 0.5);
  for (double& x : v) x = std::abs(x - *center);
  *scale = std::max(1.4826 * stats::Quantile(v, 0.5), 1e-4);
}

double Standardised(double x, double center, double scale) {
  if (!std::isfinite(x)) return 0;  // missing: the centre, no evidence either way
  return std::clamp((x - center) / scale, -kClip, kClip);
}

struct Phrase {
  const char* prefix;
  const char* low;
  const char* high;
};
// What a losing value says, by feature (the first prefix that matches).
constexpr Phrase kPhrases[] = {
    {"ps_energy_floor", "no grain and no fine marks: blurred or smoothly shaded",
     "grain coarser than any paper's, like noise"},
    {"ps_energy", "no strokes found: the figure is as flat as blank paper",
     "texture denser and finer than any drawing's, like noise"},
    {"ps_fine_coarse", "no fine marks: blurred or smoothly shaded",
     "all fine grain and no modelling, like noise"},
    {"ps_cross_scale", "no structure across scales, like noise",
     "structure across scales unlike a drawing's"},
    {"ps_kurtosis", "marks not sparse: a uniform grain, like noise",
     "a few isolated marks, not a drawing's strokes"},
    {"ps_anisotropy", "no parallel strokes", "strokes more uniformly parallel than any drawing's"},
    {"luma", "the values are unlike a drawing's", "the values are unlike a drawing's"},
    {"dark_accent", "darker accents than any drawing's", "no dark accents"},
    {"light_marks_coverage", "no light marks", "light marks cover the figure"},
    {"dark_marks_coverage", "no dark marks", "dark marks cover the figure"},
    {"dark_marks_b",
     "the darks are blue where ink and chalk are brown or black: tone field inverted",
     "the darks are yellower than any ink's"},
    {"light_marks_b", "the lights are blue where white media are neutral: tone field inverted",
     "the lights are yellower than any white's"},
    {"dark_marks_d", "the darks' colour against the sheet is unlike any ink's",
     "the darks' colour against the sheet is unlike any ink's"},
    {"light_marks_d", "the lights' colour against the sheet is unlike any white's",
     "the lights' colour against the sheet is unlike any white's"},
    {"light_marks_chroma", "the lights are greyer than any white's",
     "the lights are more coloured than any white's"},
    {"light_marks_directions", "the light marks run at one angle",
     "the light marks run every way, like noise"},
    {"dark_marks_directions", "the dark marks run at one angle",
     "the dark marks run every way, like noise"},
    {"light_marks_coherence", "the light marks form no strokes (strewn)",
     "the light marks are more regular than any hand's"},
    {"dark_marks_coherence", "the dark marks form no strokes",
     "the dark marks are more regular than any hand's"},
    {"light_marks", "the light marks are strewn, not massed on the lit planes",
     "the light marks are placed unlike a draughtsman's"},
    {"dark_marks", "the darks are strewn, not massed in the shade",
     "the dark marks are placed unlike a draughtsman's"},
    {"contour", "the contour is unlike a drawn one", "the contour is unlike a drawn one"},
    {"sheet_luma", "the sheet is darker than any paper: tone field inverted",
     "the sheet is lighter than the drawings' papers"},
    {"sheet_tooth", "the paper has no tooth", "the paper's grain is coarser than any sheet's"},
    {"sheet_chroma", "the sheet is greyer than any paper",
     "the sheet is more saturated than any paper"},
    {"sheet", "the sheet's colour is unlike any paper's",
     "the sheet's colour is unlike any paper's"},
};

std::string PhraseFor(const std::string& feature, bool low) {
  for (const Phrase& p : kPhrases)
    if (feature.rfind(p.prefix, 0) == 0) return low ? p.low : p.high;
  return "unlike a drawing";
}

std::vector<double> Row(const DrawingJudge& j, const std::map<std::string, double>& stats) {
  std::vector<double> z(j.features.size());
  for (size_t i = 0; i < z.size(); ++i)
    z[i] = Standardised(Value(stats, j.features[i]), j.center[i], j.scale[i]);
  return z;
}

double Logistic(double t) { return 1.0 / (1.0 + std::exp(-t)); }

}  // namespace

bool JudgeOptions::IsValid(std::string* why) const {
  if (!(l2 > 0 && l2 < 1e6)) return *why = "the judge's l2 must be in (0, 1e6)", false;
  if (iterations < 1 || iterations > 1000)
    return *why = "the judge's iterations must be 1..1000", false;
  return true;
}

double DrawingJudge::Probability(const std::map<std::string, double>& stats) const {
  const std::vector<double> z = Row(*this, stats);
  double t = bias;
  for (size_t i = 0; i < z.size(); ++i) t += weights[i] * z[i];
  return Logistic(t);
}

double DrawingJudge::Typicality(const std::map<std::string, double>& stats) const {
  constexpr double kWithin = 2.5;
  double excess = 0;
  int n = 0;
  for (size_t i = 0; i < features.size(); ++i) {
    const double x = Value(stats, features[i]);
    if (!std::isfinite(x)) continue;
    excess += std::min(std::max(0.0, std::abs(x - drawing_center[i]) / drawing_scale[i] - kWithin),
                       kSimilarityCap);
    ++n;
  }
  return n ? std::exp(-excess / n) : 1.0;
}

double DrawingJudge::Similarity(const std::map<std::string, double>& a,
                                const std::map<std::string, double>& b) const {
  double d = 0;
  int n = 0;
  for (size_t i = 0; i < features.size(); ++i) {
    const double x = Value(a, features[i]), y = Value(b, features[i]);
    if (!std::isfinite(x) && !std::isfinite(y)) continue;
    const double dz = std::isfinite(x) && std::isfinite(y)
                          ? std::abs(x - y) / drawing_scale[i]
                          : kSimilarityCap;  // one has it, the other lacks it
    d += std::min(dz, kSimilarityCap), ++n;
  }
  return n ? std::exp(-(d / n) / similarity_tau) : 1.0;
}

std::vector<std::string> DrawingJudge::Explain(const std::map<std::string, double>& stats) const {
  const double p = Probability(stats), t = Typicality(stats);
  if (p * t >= 0.5) return {};
  const std::vector<double> z = Row(*this, stats);
  // The features that weigh against it, those furthest outside every drawing's range first
  // (in the drawings' own scales: what a person would name), then by their weight.
  std::vector<std::pair<double, size_t>> against;
  for (size_t i = 0; i < z.size(); ++i) {
    const double x = Value(stats, features[i]);
    const bool outside = std::isfinite(x) && (x < drawing_low[i] || x > drawing_high[i]);
    const bool weighs = weights[i] * z[i] < 0;
    if (!(outside && (weighs || p >= 0.5)) && !(weighs && p < 0.5)) continue;
    const double rank =
        outside ? -100.0 - std::abs(x - drawing_center[i]) / drawing_scale[i] : weights[i] * z[i];
    against.emplace_back(rank, i);
  }
  std::sort(against.begin(), against.end());
  std::vector<std::string> why;
  std::set<std::string> said;
  for (const auto& [contribution, i] : against) {
    if (why.size() == 2) break;
    const double x = Value(stats, features[i]);
    const bool low = std::isfinite(x) ? x < drawing_center[i] : z[i] < 0;
    std::string phrase = PhraseFor(features[i], low);
    if (!said.insert(phrase).second) continue;
    const bool outside = std::isfinite(x) && (x < drawing_low[i] || x > drawing_high[i]);
    phrase += " (" + features[i] + (outside ? (low ? " below" : " above") : " far from") +
              " the drawings')";
    why.push_back(phrase);
  }
  return why;
}

DrawingJudge TrainDrawingJudge(const std::vector<JudgeExample>& examples,
                               const JudgeOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  DrawingJudge j;
  for (const DrawingFeature& f : DrawingFeatures()) j.features.push_back(f.name);
  const size_t d = j.features.size(), n = examples.size();
  std::set<std::string> groups;
  for (const JudgeExample& e : examples) {
    (e.drawing ? j.training_drawings : j.training_controls) += 1;
    groups.insert(e.group);
  }
  j.training_groups = int(groups.size());
  if (j.training_drawings == 0 || j.training_controls == 0)
    throw InputError("the judge needs drawings and controls to learn from");
  j.center.resize(d), j.scale.resize(d), j.drawing_center.resize(d), j.drawing_scale.resize(d);
  j.drawing_low.resize(d), j.drawing_high.resize(d);
  for (size_t i = 0; i < d; ++i) {
    std::vector<double> all, drawn;
    for (const JudgeExample& e : examples) {
      const double x = Value(e.stats, j.features[i]);
      all.push_back(x);
      if (e.drawing && std::isfinite(x)) drawn.push_back(x);
    }
    RobustCenterScale(all, &j.center[i], &j.scale[i]);
    RobustCenterScale(drawn, &j.drawing_center[i], &j.drawing_scale[i]);
    j.drawing_low[i] = drawn.empty() ? j.center[i] : stats::Quantile(drawn, 0.02);
    j.drawing_high[i] = drawn.empty() ? j.center[i] : stats::Quantile(drawn, 0.98);
  }
  // Newton's method (IRLS) with a ridge penalty and classes weighted to count equally.
  // OpenCV's ml::LogisticRegression is plain gradient descent with a fixed learning rate and
  // iteration count that would need tuning for each training set; Newton's method on a few
  // dozen standardised features converges in a handful of steps, deterministically.
  cv::Mat x(int(n), int(d) + 1, CV_64F), y(int(n), 1, CV_64F), w(int(n), 1, CV_64F);
  for (size_t r = 0; r < n; ++r) {
    const std::vector<double> z = Row(j, examples[r].stats);
    for (size_t i = 0; i < d; ++i) x.at<double>(int(r), int(i)) = z[i];
    x.at<double>(int(r), int(d)) = 1.0;
    y.at<double>(int(r)) = examples[r].drawing ? 1.0 : 0.0;
    w.at<double>(int(r)) =
        0.5 * double(n) / (examples[r].drawing ? j.training_drawings : j.training_controls);
  }
  cv::Mat beta = cv::Mat::zeros(int(d) + 1, 1, CV_64F);
  cv::Mat penalty = cv::Mat::eye(int(d) + 1, int(d) + 1, CV_64F) * options.l2;
  penalty.at<double>(int(d), int(d)) = 1e-6;  // the bias is not shrunk
  for (int it = 0; it < options.iterations; ++it) {
    cv::Mat t = x * beta, p(int(n), 1, CV_64F), s(int(n), 1, CV_64F);
    for (int r = 0; r < int(n); ++r) {
      p.at<double>(r) = Logistic(t.at<double>(r));
      s.at<double>(r) = w.at<double>(r) * p.at<double>(r) * (1 - p.at<double>(r));
    }
    cv::Mat xs = x.clone();
    for (int r = 0; r < int(n); ++r) xs.row(r) *= s.at<double>(r);
    const cv::Mat hessian = x.t() * xs + penalty;
    const cv::Mat gradient = x.t() * (w.mul(y - p)) - penalty * beta;
    cv::Mat step;
    cv::solve(hessian, gradient, step, cv::DECOMP_CHOLESKY);
    beta += step;
    if (cv::norm(step, cv::NORM_INF) < 1e-8) break;
  }
  j.weights.assign(beta.ptr<double>(), beta.ptr<double>() + d);
  j.bias = beta.at<double>(int(d));
  int right = 0;
  for (const JudgeExample& e : examples) right += (j.Probability(e.stats) >= 0.5) == e.drawing;
  j.training_accuracy = double(right) / double(n);
  // The similarity's scale: the median distance between drawings of different sheets.
  j.similarity_tau = 1;
  std::vector<double> distances;
  for (size_t a = 0; a < n; ++a)
    for (size_t b = a + 1; b < n; ++b)
      if (examples[a].drawing && examples[b].drawing && examples[a].group != examples[b].group)
        distances.push_back(-std::log(j.Similarity(examples[a].stats, examples[b].stats)));
  if (!distances.empty()) j.similarity_tau = std::max(stats::Quantile(distances, 0.5), 1e-3);
  return j;
}

nlohmann::json DrawingJudge::ToJson() const {
  nlohmann::json f = nlohmann::json::array();
  for (size_t i = 0; i < features.size(); ++i)
    f.push_back({{"name", features[i]},
                 {"center", center[i]},
                 {"scale", scale[i]},
                 {"weight", weights[i]},
                 {"drawing_center", drawing_center[i]},
                 {"drawing_scale", drawing_scale[i]},
                 {"drawing_low", drawing_low[i]},
                 {"drawing_high", drawing_high[i]}});
  return {{"about",
           "campelo's drawing judge (evaluate/drawing_judge.h): logistic regression on robustly "
           "standardised drawing features; made by `campelo evaluate train-judge`"},
          {"bias", bias},
          {"similarity_tau", similarity_tau},
          {"training",
           {{"drawings", training_drawings},
            {"controls", training_controls},
            {"sheets", training_groups},
            {"accuracy", training_accuracy}}},
          {"features", f}};
}

DrawingJudge DrawingJudge::FromJson(const nlohmann::json& j, const std::string& source) {
  constexpr double kBig = 1e6;
  if (!j.is_object()) throw InputError(source + ": a drawing judge must be a JSON object");
  JsonReader r(j, source);
  r.Skip("about");
  DrawingJudge judge;
  judge.bias = r.Number("bias", -kBig, kBig);
  judge.similarity_tau = r.Number("similarity_tau", 1e-6, kBig);
  JsonReader t = r.Object("training");
  judge.training_drawings = t.Integer("drawings", 0, 1 << 30);
  judge.training_controls = t.Integer("controls", 0, 1 << 30);
  judge.training_groups = t.Integer("sheets", 0, 1 << 30);
  judge.training_accuracy = t.Number("accuracy", 0, 1);
  t.Finish();
  std::set<std::string> known;
  for (const DrawingFeature& f : DrawingFeatures()) known.insert(f.name);
  for (JsonReader& f : r.Objects("features", true)) {
    const std::string name = f.String("name");
    if (!known.count(name)) f.Fail("name", "'" + name + "' is not a drawing feature");
    judge.features.push_back(name);
    judge.center.push_back(f.Number("center", -kBig, kBig));
    judge.scale.push_back(f.Number("scale", 1e-9, kBig));
    judge.weights.push_back(f.Number("weight", -kBig, kBig));
    judge.drawing_center.push_back(f.Number("drawing_center", -kBig, kBig));
    judge.drawing_scale.push_back(f.Number("drawing_scale", 1e-9, kBig));
    judge.drawing_low.push_back(f.Number("drawing_low", -kBig, kBig));
    judge.drawing_high.push_back(f.Number("drawing_high", -kBig, kBig));
    f.Finish();
  }
  r.Finish();
  return judge;
}

const DrawingJudge& DefaultDrawingJudge() {
  static const DrawingJudge judge = [] {
    static const char kModel[] =
#include "evaluate/drawing_judge_model.inc"
        ;
    return DrawingJudge::FromJson(nlohmann::json::parse(kModel), "the built-in drawing judge");
  }();
  return judge;
}

}  // namespace campelo
