// The light from the drawing (paper §3.4.1, §3.5.1): the paper averaged the angles of its guide
// lines and compared shadow and object sizes by eye. campelo fits them: the image-plane
// direction as a unit vector on a manifold (no wrap-around at 0/360°, nothing special about
// vertical lines), a robust loss, outliers flagged, uncertainties from Ceres's covariance; a
// near-light (point) model for converging guides in the manner of Kee, O'Brien and Farid.
#pragma once

#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/guides.h"

namespace campelo {

struct LightFitOptions {
  double endpoint_noise_px = 3.0;  // prior σ of a drawn endpoint (the robust loss's scale)
  // A guide is an outlier when its miss, studentised by the other guides' scatter, exceeds the
  // two-sided t quantile at this level, Bonferroni-corrected for the number of guides.
  double outlier_level = 0.01;
  double point_model_p = 0.01;  // the point model must beat the directional one at this level
  bool warn_assumed_elevation = true;  // Warn() when no size pairs measure the elevation
  bool IsValid(std::string* why) const;
};

struct SolverSummary {
  std::string termination;  // Ceres's termination type
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  bool usable = false;
  std::string message;
};

struct LightFit {
  std::string model = "directional";  // or "point"
  // Image-plane angle of the direction from shadow toward object (toward the light), counter-
  // clockwise from +x with y up, 0–360°.
  double azimuth_deg = 0, azimuth_sigma_deg = 0, azimuth_ci95_deg = 0;
  // atan(object length / shadow length): the light's angle out of the picture plane toward the
  // viewer. 45° (the paper's value) when no size pairs are given.
  double elevation_deg = 45, elevation_sigma_deg = 0;
  bool elevation_measured = false;
  glm::dvec3 direction{0.0};  // toward the light, camera frame: x right, y up, z toward the viewer
  std::optional<glm::dvec2>
      light_position_px;              // point model: the light's projection, pixels, y down
  std::vector<double> residuals_deg;  // per guide: signed angle from the fitted direction
  std::vector<double> residuals_px;   // per guide: perpendicular miss of the object point
  std::vector<int> outliers;          // 0-based guide indices
  double sigma_px = 0;                // noise estimated from the inliers
  double directional_rss = 0;
  // The point-light alternative: fitted only with 4 or more inlier guides in general position;
  // when not, point_model_note says why and the two numbers below mean nothing.
  bool point_model_fitted = false;
  std::string point_model_note;
  double point_rss = 0, point_model_p_value = 1;
  SolverSummary summary;
};

// Throws InputError for invalid guides (see ValidateGuides). A fit that fails to converge is
// reported in summary.usable, not thrown.
LightFit FitLight(const GuideSet& guides, const LightFitOptions& options);

}  // namespace campelo
