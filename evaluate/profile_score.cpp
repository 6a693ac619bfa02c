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
  // Media polarity (paper §1.1: pen and wash below the paper's middle tone, white heightening
  // above it, laid as shorter touches): statistics whose sign is the same in every drawing head
  // of the shared scans. Agreement of two values: 1 when they share a sign, exp(x·y / τ²) when
  // not — near 1 when either is near zero (no evidence), 0 when they are clearly opposite (a
  // negative image). The polarity is the geometric mean of the agreements (each statistic a
  // witness; one clear contradiction weighs), and every characteristic is multiplied by it:
  // strokes are pen and heightening, and tones wash and white, only with the media the right
  // way round.
  double log_agreement = 0;
  int polarity_terms = 0;
  for (const auto& [name, scale] : kPolarityStatistics) {
    const ProfileStatistic* s = nullptr;
    for (const ProfileStatistic& st : ProfileStatistics())
      if (std::string(st.name) == name) s = &st;
    const double x = Stat(a, name), y = Stat(b, name);
    if (!s || (!std::isfinite(x) && !std::isfinite(y))) continue;
    // One region has the witness and the other lacks it (no strokes of a family): the media
    // cannot be confirmed, which costs as much as a one-τ contradiction.
    const double product = std::isfinite(x) && std::isfinite(y) ? x * y : -s->tau * s->tau;
    const double tau = scale * s->tau;
    log_agreement += product >= 0 ? 0.0 : product / (tau * tau);
    ++polarity_terms;
  }
  c.polarity = polarity_terms ? std::exp(log_agreement / polarity_terms) : 1.0;

  // The strokes' direction: half the L1 distance of the orientation histograms (τ 0.3: a third
  // of the strokes must turn before the similarity falls to 1/e).
  const bool has_a = !a.orientation_hist.empty(), has_b = !b.orientation_hist.empty();
  if (has_a && has_b) {
    const double d = HalfL1(a.orientation_hist, b.orientation_hist);
    add("lines", "orientation_l1", d, std::exp(-d / 0.3) * plain.at("dark_stroke_density"));
  } else {
    add("lines", "orientation_l1", has_a == has_b ? 0.0 : kNan, has_a == has_b ? 1.0 : 0.0);
  }
  double total = 0;
  for (const auto& [name, sum] : sums) {
    c.scores[name] = 10.0 * sum.first / sum.second;
    c.scores[name] *= c.polarity;
    total += c.scores[name];
  }
  c.scores["both"] = total / double(sums.size());
  return c;
}

}  // namespace campelo
