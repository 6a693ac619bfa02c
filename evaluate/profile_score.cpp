#include "evaluate/profile_score.h"

#include <cmath>

namespace campelo {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

double Stat(const StyleProfile& p, const char* name) {
  const auto it = p.stats.find(name);
  return it == p.stats.end() ? kNan : it->second;
}

double HalfL1(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) d += std::abs(a[i] - b[i]);
  return 0.5 * d;
}

}  // namespace

bool IsCharacteristic(const std::string& name) {
  for (const char* c : kCharacteristics)
    if (name == c) return true;
  return false;
}

ProfileComparison CompareProfiles(const StyleProfile& a, const StyleProfile& b) {
  return CompareProfiles(a, b, DefaultDrawingJudge());
}

ProfileComparison CompareProfiles(const StyleProfile& a, const StyleProfile& b,
                                  const DrawingJudge& judge) {
  ProfileComparison c;
  std::map<std::string, std::pair<double, int>> sums;  // characteristic → (Σ similarity, n)
  auto add = [&](const std::string& characteristic, const std::string& name, double distance,
                 double similarity) {
    c.distances[characteristic][name] = distance;
    sums[characteristic].first += similarity;
    sums[characteristic].second += 1;
  };
  // Similarity of one statistic, ungated.
  auto similarity = [&](const ProfileStatistic& s, double* distance) {
    const double x = Stat(a, s.name), y = Stat(b, s.name);
    const bool has_x = std::isfinite(x), has_y = std::isfinite(y);
    if (!has_x || !has_y) {
      *distance = has_x == has_y ? 0.0 : kNan;
      return has_x == has_y ? 1.0 : 0.0;
    }
    *distance = s.compare == ProfileCompare::kLogRatio
                    ? std::abs(std::log((x + s.floor) / (y + s.floor)))
                    : std::abs(x - y);
    return std::exp(-*distance / s.tau);
  };
  std::map<std::string, double> plain;
  for (const ProfileStatistic& s : ProfileStatistics()) {
    double d = 0;
    plain[s.name] = similarity(s, &d);
  }
  for (const ProfileStatistic& s : ProfileStatistics()) {
    double d = 0;
    const double sim = similarity(s, &d) * (s.gated_by ? plain.at(s.gated_by) : 1.0);
    add(s.characteristic, s.name, d, sim);
  }
  c.drawing_likeness = judge.Probability(a.stats) * judge.Typicality(a.stats);
  c.target_likeness = judge.Probability(b.stats) * judge.Typicality(b.stats);
  // For distances (calibrate match): a render is asked to look as much like a drawing as its
  // drawing does, so that an image is at distance 0 from itself.
  c.relative_likeness = std::min(1.0, c.drawing_likeness / std::max(c.target_likeness, 1e-9));
  c.judge_similarity = judge.Similarity(a.stats, b.stats);
  c.reasons = judge.Explain(a.stats);

  // The strokes' direction: half the L1 distance of the orientation histograms (τ 0.3: a third
  // of the strokes must turn before the similarity falls to 1/e).
  const bool has_a = !a.orientation_hist.empty(), has_b = !b.orientation_hist.empty();
  if (has_a && has_b) {
    const double d = HalfL1(a.orientation_hist, b.orientation_hist);
    add("lines", "orientation_l1", d, std::exp(-d / 0.3) * plain.at("dark_stroke_density"));
  } else {
    add("lines", "orientation_l1", has_a == has_b ? 0.0 : kNan, has_a == has_b ? 1.0 : 0.0);
  }
  // Half of a score is being a drawing at all, half being like this drawing.
  const auto score = [&](double similarity) {
    return 10.0 * c.drawing_likeness * (0.5 + 0.5 * similarity);
  };
  double total = c.judge_similarity;
  for (const auto& [name, sum] : sums) {
    const double similarity = sum.first / sum.second;
    c.scores[name] = score(similarity);
    total += similarity;
  }
  c.scores["both"] = score(total / double(sums.size() + 1));
  return c;
}

}  // namespace campelo
