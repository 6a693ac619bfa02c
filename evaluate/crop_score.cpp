#include "evaluate/crop_score.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace campelo {
namespace {

// Earth mover's distance of two normalised 1D histograms, in units of the bin axis.
double Emd(const std::vector<double>& a, const std::vector<double>& b, double bin_width) {
  double cdf = 0.0, d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    cdf += a[i] - b[i];
    d += std::abs(cdf);
  }
  return d * bin_width;
}

double HalfL1(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d += std::abs(a[i] - b[i]);
  return 0.5 * d;
}

double LogRatio(double a, double b, double floor) {
  return std::abs(std::log((a + floor) / (b + floor)));
}

// SSIM of two small tone maps, one window (the whole map).
double Ssim(const cv::Mat& a, const cv::Mat& b) {
  cv::Scalar ma, sa, mb, sb;
  cv::meanStdDev(a, ma, sa);
  cv::meanStdDev(b, mb, sb);
  const double cov = cv::mean((a - ma[0]).mul(b - mb[0]))[0];
  const double c1 = 1e-4, c2 = 9e-4;
  return ((2 * ma[0] * mb[0] + c1) * (2 * cov + c2)) /
         ((ma[0] * ma[0] + mb[0] * mb[0] + c1) * (sa[0] * sa[0] + sb[0] * sb[0] + c2));
}

double Score(const std::map<std::string, double>& distances) {
  const auto& tau = DistanceScales();
  double sum = 0.0;
  for (const auto& [name, d] : distances) sum += std::exp(-d / tau.at(name));
  return 10.0 * sum / double(distances.size());
}

}  // namespace

const std::map<std::string, double>& DistanceScales() {
  static const std::map<std::string, double> kTau = {
      // lines
      {"line_tone_emd", 0.08},          // a fifth of the paper's 0.4–0.8 line range
      {"line_width_emd", 1.0},          // one pixel at the common 256 px height
      {"line_density_log_ratio", 0.7},  // ink per area within a factor of two
      {"line_orientation_l1", 0.3},     // share of the orientation histogram that must move
      // illumination
      {"tone_emd", 0.06},  // a third of the paper's 0.6–0.8 lit range
      {"shadow_fraction", 0.15},
      {"highlight_fraction", 0.15},
      {"dark_p5", 0.1},
      {"light_p95", 0.1},
      {"gradient_log_ratio", 0.7},
      {"structure_1_minus_ssim", 0.5},
  };
  return kTau;
}

CropComparison CompareCrops(const CropFeatures& r, const CropFeatures& d) {
  CropComparison c;
  c.line_distances["line_tone_emd"] =
      Emd(r.line_tone_hist, d.line_tone_hist, 1.2 / r.line_tone_hist.size());
  c.line_distances["line_width_emd"] = Emd(r.width_hist, d.width_hist, 1.0);
  c.line_distances["line_density_log_ratio"] = LogRatio(r.line_density, d.line_density, 0.005);
  c.line_distances["line_orientation_l1"] = HalfL1(r.orientation_hist, d.orientation_hist);
  c.illumination_distances["tone_emd"] = Emd(r.tone_hist, d.tone_hist, 1.2 / r.tone_hist.size());
  c.illumination_distances["shadow_fraction"] = std::abs(r.shadow_fraction - d.shadow_fraction);
  c.illumination_distances["highlight_fraction"] =
      std::abs(r.highlight_fraction - d.highlight_fraction);
  c.illumination_distances["dark_p5"] = std::abs(r.dark_p5 - d.dark_p5);
  c.illumination_distances["light_p95"] = std::abs(r.light_p95 - d.light_p95);
  c.illumination_distances["gradient_log_ratio"] = LogRatio(r.gradient_mean, d.gradient_mean, 1e-3);
  c.illumination_distances["structure_1_minus_ssim"] =
      std::max(0.0, 1.0 - Ssim(r.tone_map, d.tone_map));
  c.lines_score = Score(c.line_distances);
  c.illumination_score = Score(c.illumination_distances);
  return c;
}

}  // namespace campelo
