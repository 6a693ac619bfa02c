#include "calibrate/light_accuracy.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "calibrate/light_fit.h"
#include "core/error.h"
#include "core/stats.h"

namespace campelo {
namespace {

double AngleError(double a, double b) {
  double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180.0 ? 360.0 - d : d;
}

}  // namespace

bool LightAccuracyOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* m) { return *why = m, false; };
  if (trials < 1 || trials > 1000000) return fail("--trials must be 1..1000000");
  if (guides < 2 || guides > 1000) return fail("--guides must be 2..1000");
  if (size_pairs < 0 || size_pairs > 1000) return fail("size pairs must be 0..1000");
  if (!(noise_px >= 1e-3 && noise_px <= 1e3)) return fail("--noise must be 0.001..1000 pixels");
  if (!(min_length_px > 0 && max_length_px >= min_length_px && max_length_px <= 1e4))
    return fail("guide lengths must satisfy 0 < min <= max <= 10000 pixels");
  return true;
}

LightAccuracy MeasureLightAccuracy(const LightAccuracyOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError(why);
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, o.noise_px);
  auto jitter = [&](glm::dvec2 p) { return p + glm::dvec2(noise(rng), noise(rng)); };
  std::vector<double> clean_errors, signed_errors, outlier_errors, elevation_errors, sigmas;
  int covered = 0, flagged = 0, false_flags = 0, clean_guides = 0, point_chosen = 0;
  LightFitOptions fit_options;
  fit_options.endpoint_noise_px = o.noise_px;
  for (int trial = 0; trial < 2 * o.trials; ++trial) {
    const bool with_outlier = trial >= o.trials;
    const double az = 360.0 * uniform(rng), el = 20.0 + 50.0 * uniform(rng);
    const glm::dvec2 toward(std::cos(glm::radians(az)), -std::sin(glm::radians(az)));  // y down
    GuideSet set;
    set.source = "monte-carlo";
    for (int k = 0; k < o.guides; ++k) {
      const glm::dvec2 object(300 + 400 * uniform(rng), 300 + 400 * uniform(rng));
      const double length = o.min_length_px + (o.max_length_px - o.min_length_px) * uniform(rng);
      glm::dvec2 dir = toward;
      if (with_outlier && k == 0) {  // a gross outlier: 30–90° off, either side
        const double off =
            glm::radians((30.0 + 60.0 * uniform(rng)) * (uniform(rng) < 0.5 ? -1 : 1));
        dir = glm::dvec2(std::cos(off) * toward.x - std::sin(off) * toward.y,
                         std::sin(off) * toward.x + std::cos(off) * toward.y);
      }
      set.guides.push_back({jitter(object - dir * length), jitter(object)});
    }
    for (int k = 0; k < o.size_pairs; ++k) {
      const double object_length = 60 + 140 * uniform(rng),
                   shadow_length = object_length / std::tan(glm::radians(el));
      const glm::dvec2 a(200 + 600 * uniform(rng), 200 + 600 * uniform(rng));
      const double ang = 2 * M_PI * uniform(rng), ang2 = 2 * M_PI * uniform(rng);
      set.sizes.push_back(
          {jitter(a), jitter(a + object_length * glm::dvec2(std::cos(ang), std::sin(ang))),
           jitter(a), jitter(a + shadow_length * glm::dvec2(std::cos(ang2), std::sin(ang2)))});
    }
    LightFitOptions quiet = fit_options;
    quiet.warn_assumed_elevation = false;  // trials without size pairs are measured on purpose
    const LightFit fit = FitLight(set, quiet);
    const double error = AngleError(fit.azimuth_deg, az);
    if (with_outlier) {
      outlier_errors.push_back(error);
      flagged += std::find(fit.outliers.begin(), fit.outliers.end(), 0) != fit.outliers.end();
    } else {
      clean_errors.push_back(error);
      double signed_error = std::fmod(fit.azimuth_deg - az + 540.0, 360.0) - 180.0;
      signed_errors.push_back(signed_error);
      covered += error <= fit.azimuth_ci95_deg;
      sigmas.push_back(fit.azimuth_sigma_deg);
      false_flags += int(fit.outliers.size());
      clean_guides += o.guides;
      point_chosen += fit.model == "point";
      elevation_errors.push_back(std::abs(fit.elevation_deg - el));
    }
  }
  LightAccuracy r;
  r.azimuth_median_error_deg = stats::Quantile(clean_errors, 0.5);
  r.azimuth_p95_error_deg = stats::Quantile(clean_errors, 0.95);
  r.ci95_coverage = double(covered) / o.trials;
  double sum = 0, sum2 = 0;
  for (double s : sigmas) sum += s;
  for (double e : signed_errors) sum2 += e * e;
  r.sigma_reported_mean_deg = sum / o.trials;
  r.sigma_empirical_deg = std::sqrt(sum2 / o.trials);
  r.outlier_flagged_rate = double(flagged) / o.trials;
  r.false_flag_rate = double(false_flags) / clean_guides;
  r.outlier_azimuth_median_error_deg = stats::Quantile(outlier_errors, 0.5);
  r.elevation_median_error_deg = stats::Quantile(elevation_errors, 0.5);
  r.elevation_p95_error_deg = stats::Quantile(elevation_errors, 0.95);
  r.point_model_chosen_rate = double(point_chosen) / o.trials;
  return r;
}

}  // namespace campelo
