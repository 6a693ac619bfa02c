#include "calibrate/light_fit.h"

#include <ceres/ceres.h>
#include <ceres/manifold.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/format.h"
#include "core/light_angles.h"
#include "core/stats.h"

namespace campelo {
namespace {

// Image coordinates are y-down; the fit works y-up.
glm::dvec2 Up(const glm::dvec2& p) { return {p.x, -p.y}; }
double Cross(const glm::dvec2& a, const glm::dvec2& b) { return a.x * b.y - a.y * b.x; }

// Directional model: the object point's perpendicular miss of the line through the shadow point
// along d, in units of its expected noise.
struct DirectionalResidual {
  DirectionalResidual(glm::dvec2 g, double sigma) : g_(g), inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* d, T* r) const {
    r[0] = (T(g_.x) * d[1] - T(g_.y) * d[0]) * T(inv_sigma_);
    return true;
  }
  glm::dvec2 g_;
  double inv_sigma_;
};

// Point model: the object point's perpendicular miss of the line through the shadow point and
// the light's projection P.
struct PointResidual {
  PointResidual(glm::dvec2 s, glm::dvec2 o, double sigma) : s_(s), o_(o), inv_sigma_(1.0 / sigma) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    const T lx = p[0] - T(s_.x), ly = p[1] - T(s_.y);
    const T len = ceres::sqrt(lx * lx + ly * ly + T(1e-12));
    const T gx = T(o_.x - s_.x), gy = T(o_.y - s_.y);
    r[0] = (lx * gy - ly * gx) / len * T(inv_sigma_);
    return true;
  }
  glm::dvec2 s_, o_;
  double inv_sigma_;
};

SolverSummary Solve(ceres::Problem* problem) {
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  ceres::Solver::Summary summary;
  ceres::Solve(options, problem, &summary);
  SolverSummary out;
  out.termination = ceres::TerminationTypeToString(summary.termination_type);
  out.iterations = int(summary.iterations.size());
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.usable = summary.IsSolutionUsable();
  out.message = summary.message;
  return out;
}

struct DirectionalSolution {
  double d[2];
  SolverSummary summary;
  double tangent_variance = 0;  // of the angle (radians²), for residuals of unit variance
  bool covariance_ok = false;
};

DirectionalSolution FitDirection(const std::vector<glm::dvec2>& g, const std::vector<int>& use,
                                 glm::dvec2 start, double sigma, bool robust) {
  DirectionalSolution sol;
  start = glm::normalize(start);
  sol.d[0] = start.x, sol.d[1] = start.y;
  ceres::Problem problem;
  for (int i : use) {
    auto* cost = new ceres::AutoDiffCostFunction<DirectionalResidual, 1, 2>(
        new DirectionalResidual(g[i], sigma));
    problem.AddResidualBlock(cost, robust ? new ceres::CauchyLoss(2.0) : nullptr, sol.d);
  }
  problem.SetManifold(sol.d, new ceres::SphereManifold<ceres::DYNAMIC>(2));
  sol.summary = Solve(&problem);
  if (!robust) {
    ceres::Covariance::Options options;
    options.algorithm_type = ceres::DENSE_SVD;
    options.null_space_rank = -1;
    ceres::Covariance covariance(options);
    std::vector<std::pair<const double*, const double*>> blocks = {{sol.d, sol.d}};
    // The ambient 2×2 block projected on the circle's tangent (-d_y, d_x) is the variance of the
    // angle in radians² whatever scale the manifold gives its tangent coordinates.
    double ambient[4];
    if (covariance.Compute(blocks, &problem) &&
        covariance.GetCovarianceBlock(sol.d, sol.d, ambient)) {
      const double norm = std::hypot(sol.d[0], sol.d[1]);
      const double tx = -sol.d[1] / norm, ty = sol.d[0] / norm;
      sol.tangent_variance =
          tx * tx * ambient[0] + 2.0 * tx * ty * ambient[1] + ty * ty * ambient[3];
      sol.covariance_ok = true;
    }
  }
  return sol;
}

}  // namespace

bool LightFitOptions::IsValid(std::string* why) const {
  // A noise below a thousandth of a pixel makes the covariance's SVD work on numbers near the
  // smallest doubles; above a thousand pixels nothing is measured.
  if (!(endpoint_noise_px >= 1e-3 && endpoint_noise_px <= 1e3))
    return *why = "endpoint noise (--noise) must be 0.001..1000 pixels", false;
  if (!(outlier_level > 0 && outlier_level < 1))
    return *why = "outlier level must be in (0, 1)", false;
  if (!(point_model_p > 0 && point_model_p < 1))
    return *why = "point-model level must be in (0, 1)", false;
  return true;
}

namespace {

// Guides in y-up pixel coordinates: shadow point, object point, and shadow → object.
struct UpGuides {
  std::vector<glm::dvec2> g, s, obj;
  glm::dvec2 mean_unit{0.0};
};

UpGuides ToUp(const GuideSet& set) {
  UpGuides u;
  for (const Guide& guide : set.guides) {
    u.s.push_back(Up(guide.shadow));
    u.obj.push_back(Up(guide.object));
    u.g.push_back(u.obj.back() - u.s.back());
    u.mean_unit += glm::normalize(u.g.back());
  }
  if (glm::length(u.mean_unit) < 1e-9) u.mean_unit = u.g[0];
  return u;
}

// Outliers one at a time: the largest miss, studentised by the others' scatter, against a
// Bonferroni-corrected t quantile (two-sided level outlier_level over the guides left). Returns
// the inliers; *outliers gets the rest, sorted. Too few inliers left: every guide is kept.
std::vector<int> FlagOutliers(const std::vector<double>& miss, double sigma_perp,
                              double outlier_level, std::vector<int>* outliers) {
  std::vector<int> all(miss.size());
  for (size_t i = 0; i < miss.size(); ++i) all[i] = int(i);
  std::vector<int> inliers = all;
  while (inliers.size() >= 4) {
    double total = 0.0;
    for (int i : inliers) total += miss[i] * miss[i];
    int worst = -1;
    double worst_score = 0.0;
    for (int i : inliers) {
      const double others =
          std::max(std::sqrt((total - miss[i] * miss[i]) / double(inliers.size() - 2)),
                   0.1 * sigma_perp);  // a perfect set must not flag rounding
      const double score = std::abs(miss[i]) / others;
      if (score > worst_score) worst_score = score, worst = i;
    }
    const double m_left = double(inliers.size());
    const double critical =
        stats::StudentTQuantile(1.0 - 0.5 * outlier_level / m_left, m_left - 2.0);
    if (worst_score <= critical) break;
    outliers->push_back(worst);
    inliers.erase(std::find(inliers.begin(), inliers.end(), worst));
  }
  std::sort(outliers->begin(), outliers->end());
  if (inliers.size() < 2) {
    outliers->clear();
    return all;
  }
  return inliers;
}

// Point model: converging guides. Starts at the least-squares intersection of the inlier lines;
// replaces the directional fit in *fit when an F-test prefers it and the light lies beyond every
// object point.
void TryPointModel(const UpGuides& u, const std::vector<int>& inliers, double sigma_perp,
                   double point_model_p, LightFit* fit) {
  const size_t m = inliers.size(), n = u.g.size();
  if (m < 4) {
    fit->point_model_note = "not fitted: it needs 4 inlier guides, there are " + std::to_string(m);
    return;
  }
  glm::dmat2 a(0.0);
  glm::dvec2 b(0.0);
  for (int i : inliers) {
    const glm::dvec2 normal = glm::normalize(glm::dvec2(-u.g[i].y, u.g[i].x));
    a += glm::outerProduct(normal, normal);
    b += normal * glm::dot(normal, u.s[i]);
  }
  if (std::abs(glm::determinant(a)) <= 1e-9) {
    fit->point_model_note = "not fitted: the guides are parallel";
    return;
  }
  const glm::dvec2 start = glm::inverse(a) * b;
  double p[2] = {start.x, start.y};
  ceres::Problem problem;
  for (int i : inliers) {
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<PointResidual, 1, 2>(
                                 new PointResidual(u.s[i], u.obj[i], sigma_perp)),
                             nullptr, p);
  }
  const SolverSummary point_summary = Solve(&problem);
  const glm::dvec2 light(p[0], p[1]);
  double point_rss = 0.0;
  int in_front = 0;
  for (int i : inliers) {
    const glm::dvec2 l = light - u.s[i];
    const double r = Cross(l, u.g[i]) / glm::length(l);
    point_rss += r * r;
    in_front += glm::dot(l, u.g[i]) > glm::dot(u.g[i], u.g[i]);  // the light lies beyond
  }
  fit->point_model_fitted = true;
  fit->point_rss = point_rss;
  const double df2 = double(m - 2);
  const double f = point_rss > 0 ? (fit->directional_rss - point_rss) / (point_rss / df2) : 1e9;
  fit->point_model_p_value = f > 0 ? stats::FSurvival(f, 1.0, df2) : 1.0;
  if (!(point_summary.usable && fit->point_model_p_value < point_model_p && in_front == int(m)))
    return;
  fit->model = "point";
  fit->light_position_px = glm::dvec2(light.x, -light.y);
  fit->summary = point_summary;
  // Azimuth: from the guides' centre toward the light's projection.
  glm::dvec2 centre(0.0);
  for (int i : inliers) centre += u.obj[i] / double(m);
  const glm::dvec2 to_light = glm::normalize(light - centre);
  fit->azimuth_deg = LightAnglesFromDirection(glm::dvec3(to_light, 0.0)).azimuth_deg;
  for (size_t i = 0; i < n; ++i) {
    const glm::dvec2 l = light - u.s[i];
    fit->residuals_px[i] = Cross(l, u.g[i]) / glm::length(l);
    fit->residuals_deg[i] = glm::degrees(std::atan2(Cross(u.g[i], l), glm::dot(u.g[i], l)));
  }
}

// Elevation from the size pairs: object length = tan(el) × shadow length, least squares.
void FitElevation(const std::vector<SizePair>& sizes, double endpoint_noise_px, LightFit* fit) {
  if (sizes.empty()) return;
  double so = 0, ss = 0;
  std::vector<double> objects, shadows;
  for (const SizePair& p : sizes) {
    const double ol = glm::length(p.object_b - p.object_a),
                 sl = glm::length(p.shadow_b - p.shadow_a);
    objects.push_back(ol);
    shadows.push_back(sl);
    so += ol * sl;
    ss += sl * sl;
  }
  const double tan_el = so / ss;
  double res = 0;
  for (size_t i = 0; i < objects.size(); ++i)
    res += (objects[i] - tan_el * shadows[i]) * (objects[i] - tan_el * shadows[i]);
  // Below three pairs the scatter says little: use the endpoint-noise prior instead.
  const double prior = 2.0 * endpoint_noise_px * endpoint_noise_px * (1.0 + tan_el * tan_el);
  const double var_residual =
      objects.size() >= 3 ? std::max(res / double(objects.size() - 1), 1e-12) : prior;
  const double sigma_tan = std::sqrt(var_residual / ss);
  fit->elevation_deg = glm::degrees(std::atan(tan_el));
  fit->elevation_sigma_deg = glm::degrees(sigma_tan / (1.0 + tan_el * tan_el));
  fit->elevation_measured = true;
}

}  // namespace

// 1. Robust fit on every guide, 2. flag outliers from the robust residuals, 3. plain least
// squares on the inliers for the estimate and its covariance, 4. the point model if it does
// better, 5. the elevation from size pairs.
LightFit FitLight(const GuideSet& set, const LightFitOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError(why);
  ValidateGuides(set);
  const UpGuides u = ToUp(set);
  const std::vector<glm::dvec2>& g = u.g;
  const size_t n = g.size();
  // A shadow-to-object miss is the sum of two endpoints' perpendicular errors.
  const double sigma_perp = o.endpoint_noise_px * std::sqrt(2.0);
  std::vector<int> all(n);
  for (size_t i = 0; i < n; ++i) all[i] = int(i);

  LightFit fit;
  DirectionalSolution robust = FitDirection(g, all, u.mean_unit, sigma_perp, true);
  glm::dvec2 d(robust.d[0], robust.d[1]);
  if (glm::dot(d, u.mean_unit) < 0) d = -d;
  std::vector<double> miss(n);
  for (size_t i = 0; i < n; ++i) miss[i] = Cross(g[i], d);
  const std::vector<int> inliers = FlagOutliers(miss, sigma_perp, o.outlier_level, &fit.outliers);

  DirectionalSolution final_fit = FitDirection(g, inliers, d, sigma_perp, false);
  d = glm::normalize(glm::dvec2(final_fit.d[0], final_fit.d[1]));
  if (glm::dot(d, u.mean_unit) < 0) d = -d;
  fit.summary = final_fit.summary;

  double rss = 0.0;
  for (int i : inliers) rss += Cross(g[i], d) * Cross(g[i], d);
  const size_t m = inliers.size();
  fit.directional_rss = rss;
  fit.sigma_px = m > 1 ? std::sqrt(rss / double(m - 1)) : sigma_perp;
  // The covariance assumed σ_perp; rescale it by the observed residual variance when there are
  // enough guides to estimate one.
  const double scale = m > 1 ? (rss / double(m - 1)) / (sigma_perp * sigma_perp) : 1.0;
  const double var = final_fit.covariance_ok ? final_fit.tangent_variance * scale : std::nan("");
  fit.azimuth_sigma_deg = glm::degrees(std::sqrt(std::max(var, 0.0)));
  const double t = m > 1 ? stats::StudentTQuantile(0.975, double(m - 1)) : std::nan("");
  fit.azimuth_ci95_deg = t * fit.azimuth_sigma_deg;
  fit.azimuth_deg = LightAnglesFromDirection(glm::dvec3(d, 0.0)).azimuth_deg;
  for (size_t i = 0; i < n; ++i) {
    fit.residuals_px.push_back(Cross(g[i], d));
    fit.residuals_deg.push_back(glm::degrees(std::atan2(Cross(g[i], d), glm::dot(g[i], d))));
  }
  TryPointModel(u, inliers, sigma_perp, o.point_model_p, &fit);
  FitElevation(set.sizes, o.endpoint_noise_px, &fit);
  if (!fit.elevation_measured && o.warn_assumed_elevation)
    Warn("the light's elevation was not measured (the guides carry no size pairs): " +
         FormatFixed(fit.elevation_deg, 0) +
         "° assumed; add size pairs (an object's length and its shadow's) to measure it");
  fit.direction = LightDirectionFromAngles(fit.azimuth_deg, fit.elevation_deg);
  return fit;
}

}  // namespace campelo
