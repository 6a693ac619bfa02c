// The Monte Carlo accuracy benchmark of the light fit (paper §3.4.1): random true directions,
// guides with Gaussian endpoint noise, with and without one gross outlier. Reported in the README;
// never a timed or thresholded unit test.
#pragma once

#include <cstdint>
#include <string>

namespace campelo {

struct LightAccuracyOptions {
  int trials = 2000;
  int guides = 8;
  int size_pairs = 4;
  double noise_px = 3.0;
  double min_length_px = 80, max_length_px = 300;  // guide lengths, in a 1000×1000 image
  uint64_t seed = 1;
  bool IsValid(std::string* why) const;  // names the option
};

struct LightAccuracy {
  double azimuth_median_error_deg = 0, azimuth_p95_error_deg = 0;
  double ci95_coverage = 0;  // fraction of clean trials whose 95% interval holds the truth
  double sigma_reported_mean_deg = 0;  // mean covariance σ over clean trials
  double sigma_empirical_deg = 0;      // standard deviation of the clean errors
  double outlier_flagged_rate = 0;     // trials with a gross outlier where it was flagged
  double false_flag_rate = 0;          // clean guides flagged, per guide
  double outlier_azimuth_median_error_deg = 0;
  double elevation_median_error_deg = 0, elevation_p95_error_deg = 0;
  double point_model_chosen_rate = 0;  // clean directional trials that chose "point" (should be ~0)
};

LightAccuracy MeasureLightAccuracy(const LightAccuracyOptions& options);

}  // namespace campelo
