#include "evaluate/style_match.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/mat_image.h"
#include "core/stats.h"
#include "render/frame/renderer.h"
#include "render/style/style_schema.h"

namespace campelo {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The light's orbit the match may search, degrees in the reference camera frame: any side,
// from just below the horizon to nearly overhead.
constexpr double kAzimuthRange[2] = {-150.0, 150.0};
constexpr double kElevationRange[2] = {-10.0, 85.0};
constexpr const char* kAzimuthKey = "light.azimuth_deg";
constexpr const char* kElevationKey = "light.elevation_deg";

// One adjusted dimension: a style key over its slider range, or the light's orbit.
struct Dimension {
  std::string name;
  const StyleKey* key = nullptr;  // null for the light's azimuth / elevation
  double lo = 0, hi = 1;
};

double AzimuthOf(const glm::vec3& d) { return std::atan2(d.x, d.z) * 180.0 / kPi; }
double ElevationOf(const glm::vec3& d) {
  return std::asin(std::clamp(d.y / std::max(glm::length(d), 1e-9f), -1.0f, 1.0f)) * 180.0 / kPi;
}
glm::vec3 DirectionOf(double azimuth_deg, double elevation_deg) {
  const double a = azimuth_deg * kPi / 180.0, e = elevation_deg * kPi / 180.0;
  return glm::vec3(float(std::cos(e) * std::sin(a)), float(std::sin(e)),
                   float(std::cos(e) * std::cos(a)));
}

double Get(const Style& s, const Dimension& d) {
  if (d.key) return GetStyleScalar(s, *d.key);
  return d.name == kAzimuthKey ? AzimuthOf(s.light.direction) : ElevationOf(s.light.direction);
}

// x: each dimension normalised to [0, 1] over its range.
Style Apply(const Style& base, const std::vector<Dimension>& dims, const std::vector<double>& x) {
  Style s = base;
  double azimuth = AzimuthOf(base.light.direction), elevation = ElevationOf(base.light.direction);
  bool light = false;
  for (size_t i = 0; i < dims.size(); ++i) {
    const Dimension& d = dims[i];
    double v = d.lo + std::clamp(x[i], 0.0, 1.0) * (d.hi - d.lo);
    if (d.key) {
      if (d.key->kind == StyleKeyKind::kInteger) v = std::round(v);
      SetStyleScalar(&s, *d.key, std::clamp(v, d.key->lo, d.key->hi), "match");
    } else {
      (d.name == kAzimuthKey ? azimuth : elevation) = v;
      light = true;
    }
  }
  if (light) s.light.direction = DirectionOf(azimuth, elevation);
  return s;
}

// The hue of the drawing's deepest wash: its darkest tenth of washed figure pixels (smoothed,
// pen strokes left out) over the paper, channel by channel. Empty when there is too little wash.
std::optional<glm::vec3> DeepestWashRatio(const StyleProfile& p) {
  if (p.rgb.empty() || p.figure.empty()) return std::nullopt;
  cv::Mat smooth;
  cv::GaussianBlur(p.rgb, smooth, cv::Size(0, 0), 2.0);
  const cv::Mat luma = LumaOf(smooth);
  // The pen's ink is left out with the reach of the smoothing around it.
  cv::Mat ink;
  if (!p.dark_strokes.empty())
    cv::dilate(p.dark_strokes, ink, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(9, 9)));
  std::vector<std::pair<float, cv::Vec3f>> washed;
  for (int y = 0; y < luma.rows; ++y)
    for (int x = 0; x < luma.cols; ++x) {
      if (!p.figure.at<uchar>(y, x)) continue;
      if (!ink.empty() && ink.at<uchar>(y, x)) continue;
      const float t = luma.at<float>(y, x) - float(p.paper);
      if (t < -0.05f) washed.emplace_back(t, smooth.at<cv::Vec3f>(y, x));
    }
  if (washed.size() < 50) return std::nullopt;
  std::sort(washed.begin(), washed.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const size_t n = std::max<size_t>(1, washed.size() / 10);
  glm::vec3 ratio(1.0f);
  for (int k = 0; k < 3; ++k) {
    std::vector<float> r;
    for (size_t i = 0; i < n; ++i)
      r.push_back(washed[i].second[k] / std::max(float(p.paper_rgb[k]), 1e-3f));
    ratio[k] = std::clamp(float(stats::Quantile(r, 0.5)), 0.0f, 1.0f);
  }
  return ratio;
}

std::string F3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3f", v);
  return b;
}

}  // namespace

const std::vector<std::string>& DefaultMatchKeys() {
  static const std::vector<std::string> keys = {"wash.depth",
                                                "wash.threshold",
                                                "wash.softness",
                                                "wash.envelope",
                                                "wash.accent",
                                                "wash.contour_pool",
                                                "heightening.threshold",
                                                "heightening.softness",
                                                "heightening.density",
                                                "heightening.opacity",
                                                "heightening.spacing_px",
                                                "heightening.length_px",
                                                "heightening.width_px",
                                                "heightening.highlight_lines",
                                                "heightening.body",
                                                "heightening.hatch_spacing_px",
                                                "heightening.hatch_opacity",
                                                "heightening.hatch_form",
                                                "heightening.hatch_patch_px",
                                                "pen.ink",
                                                "pen.width_scale",
                                                "pen.taper",
                                                "pen.light_weight",
                                                "pen.max_length_px",
                                                "pen.density_target",
                                                "paper.grain",
                                                "paper.mottle",
                                                "paper.fibre",
                                                "hatching.restraint"};
  return keys;
}

bool StyleMatchOptions::IsValid(std::string* why) const {
  auto fail = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (budget < 2) return fail("budget must be at least 2 renders (the start and one more)");
  if (budget > 100000) return fail("budget must be at most 100000 renders");
  if (render_height != 0 && (render_height < 32 || render_height > 512))
    return fail("render height must be 32..512 pixels (or 0: the crop's own)");
  if (render_width != 0 && (render_width < 32 || render_width > 1024))
    return fail("render width must be 32..1024 pixels (or 0: from the crop's aspect)");
  if (profile_height < 32 || profile_height > 2048)
    return fail("profile height must be 32..2048 pixels");
  if (!(initial_step > 0 && initial_step <= 1)) return fail("initial step must be in (0, 1]");
  for (const std::string& k : keys) {
    const StyleKey* key = FindStyleKey(k);
    if (!key) return fail("'" + k + "' is not a style key (see `campelo style keys`)");
    if (!key->IsScalar() || !key->HasSlider() || key->kind == StyleKeyKind::kBool)
      return fail("'" + k + "' cannot be matched: only number keys with a slider range can");
  }
  return true;
}

std::map<std::string, double> NormalisedTerms(const ProfileComparison& c) {
  std::map<std::string, double> terms;
  for (const ProfileStatistic& s : ProfileStatistics()) {
    const double d = c.distances.at(s.characteristic).at(s.name);
    terms[s.name] = std::isfinite(d) ? std::min(d / s.tau, kMatchTermCap) : d;
  }
  return terms;
}

double ProfileDistance(const ProfileComparison& c) {
  double sum = 0;
  int n = 0;
  for (const ProfileStatistic& s : ProfileStatistics()) {
    const double d = c.distances.at(s.characteristic).at(s.name);
    if (std::isnan(d)) {
      // NaN: one side lacks it (the other has it).
      sum += kMatchTermCap, ++n;
    } else {
      sum += std::min(d / s.tau, kMatchTermCap), ++n;
    }
  }
  // The judge's view: its features' distance (the oriented texture, the marks' placement, the
  // sheet's absolute colour) as one more term, and a render not taken for a drawing pays up to
  // the cap.
  const double judge_term = std::min(-std::log(std::max(c.judge_similarity, 1e-12)), kMatchTermCap);
  sum += judge_term, ++n;
  return sum / n + kMatchTermCap * (1.0 - c.relative_likeness);
}

double ShareInsideTolerance(const ProfileComparison& c) {
  int inside = 0, n = 0;
  for (const ProfileStatistic& s : ProfileStatistics()) {
    const double d = c.distances.at(s.characteristic).at(s.name);
    ++n;
    if (std::isfinite(d) && d <= s.tau) ++inside;
  }
  return n ? double(inside) / n : 0.0;
}

StyleProfile AverageProfiles(const std::vector<StyleProfile>& profiles) {
  if (profiles.empty()) throw InputError("no drawing to match");
  if (profiles.size() == 1) return profiles.front();
  StyleProfile out = profiles.front();
  out.source = "the mean of " + std::to_string(profiles.size()) + " drawings";
  glm::dvec3 paper_rgb(0.0);
  double paper = 0;
  for (const StyleProfile& p : profiles) paper_rgb += p.paper_rgb, paper += p.paper;
  out.paper_rgb = paper_rgb / double(profiles.size());
  out.paper = paper / double(profiles.size());
  for (auto& [name, value] : out.stats) {
    double sum = 0;
    int n = 0;
    for (const StyleProfile& p : profiles) {
      const auto it = p.stats.find(name);
      if (it != p.stats.end() && std::isfinite(it->second)) sum += it->second, ++n;
    }
    value = n ? sum / n : std::nan("");
  }
  for (size_t b = 0; b < out.orientation_hist.size(); ++b) {
    double sum = 0;
    for (const StyleProfile& p : profiles)
      sum += b < p.orientation_hist.size() ? p.orientation_hist[b] : 0.0;
    out.orientation_hist[b] = sum / profiles.size();
  }
  return out;
}

StyleProfile ProfileRender(const cv::Mat& rgb, const cv::Mat& mask, int profile_height,
                           const std::string& name) {
  ProfileRegion region;
  if (SetFigureMask(mask, 1, &region) == 0)
    throw InputError(name + ": the mesh covers no pixel of the render");
  region.paper_outside_figure = true;
  ProfileOptions options;
  options.height_px = profile_height;
  return ComputeProfile(rgb, region, name, options);
}

StyleMatchSummary MatchStyle(const Mesh& mesh, const View& view_in, const Style& start_in,
                             const StyleProfile& target, const StyleMatchOptions& options,
                             bool light_from_guides, const MatchProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (!start_in.IsValid(&why)) throw InputError("start style: " + why);
  if (target.figure_pixels == 0 || target.rgb.empty())
    throw InputError(target.source + ": the drawing's profile has no figure");

  StyleMatchSummary sum;
  sum.target = target;
  // The render's size: the crop's aspect at the loop's height.
  View view = view_in;
  const double aspect = double(target.rgb.cols) / std::max(1, target.rgb.rows);
  const int native = int(std::lround(target.rgb.rows / std::max(target.scale, 1e-9)));
  view.height = options.render_height > 0 ? options.render_height : std::clamp(native, 64, 512);
  view.width = options.render_width > 0
                   ? options.render_width
                   : std::clamp(int(std::lround(view.height * aspect)), 16, 1024);
  sum.render_width = view.width, sum.render_height = view.height;
  if (!view.IsValid(&why)) throw InputError(why);

  Renderer renderer(mesh);  // one BVH for every evaluation
  auto profile_of = [&](const Style& s, const std::string& name) {
    const RenderPasses& passes = renderer.Render(view, s);
    cv::Mat mask;
    ToMat(CoverageMask(passes.gbuffer)).convertTo(mask, CV_8UC1, 255.0);
    mask = mask > 127;
    return ProfileRender(ToMat(passes.final_image), mask, options.profile_height, name);
  };

  {
    Style preset = start_in;
    preset.paper.seed = int(options.seed);
    sum.preset_profile = profile_of(preset, "preset render");
    const ProfileComparison c = CompareProfiles(sum.preset_profile, target);
    sum.preset_distance = ProfileDistance(c);
    sum.preset_inside = ShareInsideTolerance(c);
    sum.preset_score = c.Score("both");
  }
  // Closed form first, then held: the paper's colour, the wash's hue, the render's seed.
  Style start = start_in;
  start.paper.seed = int(options.seed);
  // The sheet's texture changes the paper's median a little: the preset's render says by how
  // much (its paper outside the figure over its paper colour), and the colour is set so that
  // the render's paper comes out as the drawing's.
  glm::vec3 response(1.0f);
  for (int k = 0; k < 3; ++k)
    if (start_in.paper.background[k] > 0.02f)
      response[k] = std::clamp(
          float(sum.preset_profile.paper_rgb[k]) / start_in.paper.background[k], 0.5f, 1.5f);
  const glm::vec3 paper = glm::clamp(glm::vec3(target.paper_rgb) / response, 0.0f, 1.0f);
  start.paper.color = start.paper.background = paper;
  sum.held.push_back("paper.color = paper.background = [" + F3(paper.r) + ", " + F3(paper.g) +
                     ", " + F3(paper.b) + "] (the drawing's paper, " + target.paper_source + ")");
  const auto ratio = DeepestWashRatio(target);
  const auto preset_ratio = DeepestWashRatio(sum.preset_profile);
  if (ratio && preset_ratio) {
    // The drawing's deepest wash gives the hue. What the estimate sees of the preset's own
    // render, whose wash colour is known, corrects it channel by channel for what else lies
    // in a render's deepest wash (the lines' ink, the edge darkening). The start's strongest
    // absorption is kept, so wash.depth stays the strength the optimiser adjusts.
    const glm::vec3 known_absorb = glm::vec3(1.0f) - start_in.wash.color;
    const glm::vec3 seen_absorb = glm::vec3(1.0f) - *preset_ratio;
    glm::vec3 absorb = glm::vec3(1.0f) - *ratio;
    for (int k = 0; k < 3; ++k)
      if (seen_absorb[k] > 0.02f && known_absorb[k] > 0.0f)
        absorb[k] *= std::clamp(known_absorb[k] / seen_absorb[k], 0.25f, 4.0f);
    const float peak = std::max({absorb.r, absorb.g, absorb.b});
    const float strength = std::max({known_absorb.r, known_absorb.g, known_absorb.b});
    if (peak > 0.02f && strength > 0.0f) {
      start.wash.color = glm::clamp(glm::vec3(1.0f) - absorb / peak * strength, 0.0f, 1.0f);
      sum.held.push_back("wash.color = [" + F3(start.wash.color.r) + ", " + F3(start.wash.color.g) +
                         ", " + F3(start.wash.color.b) +
                         "] (the hue of the drawing's deepest wash)");
    }
  }
  if (light_from_guides) sum.held.push_back("light.direction (from the guides)");
  if (!start.IsValid(&why)) throw InputError("start style after the closed-form keys: " + why);

  std::vector<Dimension> dims;
  for (const std::string& k : options.keys.empty() ? DefaultMatchKeys() : options.keys) {
    const StyleKey* key = FindStyleKey(k);
    dims.push_back({k, key, key->slider_lo, key->slider_hi});
  }
  if (options.match_light && !light_from_guides) {
    dims.push_back({kAzimuthKey, nullptr, kAzimuthRange[0], kAzimuthRange[1]});
    dims.push_back({kElevationKey, nullptr, kElevationRange[0], kElevationRange[1]});
  }
  for (const Dimension& d : dims) sum.keys.push_back(d.name);

  std::vector<double> x0(dims.size());
  for (size_t i = 0; i < dims.size(); ++i) {
    const double v = Get(start, dims[i]);
    x0[i] = std::clamp((v - dims[i].lo) / (dims[i].hi - dims[i].lo), 0.0, 1.0);
  }
  sum.start = Apply(start, dims, x0);
  sum.start_profile = profile_of(sum.start, "start render");
  sum.start_comparison = CompareProfiles(sum.start_profile, target);
  sum.start_distance = ProfileDistance(sum.start_comparison);
  sum.history.push_back({0, sum.start_distance, sum.start_distance, x0});
  bool stopped = progress && !progress(sum.history.back(), options.budget);

  double best = sum.start_distance;
  std::vector<double> best_x = x0;
  StyleProfile best_profile = sum.start_profile;
  sum.termination = "budget";
  if (dims.empty()) {
    sum.termination = "no keys to adjust";
  } else if (!stopped && options.budget > 1) {
    struct Context {
      std::function<double(const std::vector<double>&)> f;
    } context;
    context.f = [&](const std::vector<double>& x) {
      const int index = int(sum.history.size());
      const StyleProfile p = profile_of(Apply(start, dims, x), "render " + std::to_string(index));
      const double d = ProfileDistance(CompareProfiles(p, target));
      if (d < best) best = d, best_x = x, best_profile = p;
      sum.history.push_back({index, d, best, x});
      if (progress && !progress(sum.history.back(), options.budget)) throw nlopt::forced_stop();
      return d;
    };
    const nlopt::algorithm algorithm = options.method == MatchMethod::kBobyqa ? nlopt::LN_BOBYQA
                                       : options.method == MatchMethod::kSubplex
                                           ? nlopt::LN_SBPLX
                                           : nlopt::LN_NELDERMEAD;
    // Restarts from the best point with half the step: a simplex that has collapsed on a
    // plateau of the thresholded statistics gets a fresh look around (the budget allowing),
    // until two restarts in a row gain less than 0.1%.
    double step_size = options.initial_step;
    int stalls = 0;
    try {
      for (size_t i = 0;
           options.probe_halfway && i < dims.size() && int(sum.history.size()) < options.budget;
           ++i) {
        std::vector<double> x = best_x;
        x[i] = x[i] > 0.5 ? 0.5 * x[i] : 0.5 * (x[i] + 1.0);  // halfway to the far end
        context.f(x);  // keeps x as best_x when it lowers the distance
      }
    } catch (const nlopt::forced_stop&) {
      sum.termination = "stopped";
      stopped = true;
    }
    while (!stopped && int(sum.history.size()) < options.budget) {
      nlopt::opt opt(algorithm, unsigned(dims.size()));
      opt.set_lower_bounds(std::vector<double>(dims.size(), 0.0));
      opt.set_upper_bounds(std::vector<double>(dims.size(), 1.0));
      opt.set_maxeval(options.budget - int(sum.history.size()));
      opt.set_xtol_abs(1e-3);  // a thousandth of a slider's range
      opt.set_ftol_abs(1e-4);
      std::vector<double> step(dims.size());
      for (size_t i = 0; i < dims.size(); ++i)
        // BOBYQA's first steps must stay inside the bounds from the start point.
        step[i] = std::min(step_size, std::max({best_x[i], 1.0 - best_x[i], 1e-3}) * 0.99);
      opt.set_initial_step(step);
      opt.set_min_objective([](const std::vector<double>& x, std::vector<double>&,
                               void* data) { return static_cast<Context*>(data)->f(x); },
                            &context);
      std::vector<double> x = best_x;
      double fx = 0;
      const double before = best;
      try {
        opt.optimize(x, fx);
      } catch (const nlopt::forced_stop&) {
        sum.termination = "stopped";
        break;
      } catch (const nlopt::roundoff_limited&) {
        // converged as far as the arithmetic allows: a restart decides
      } catch (const std::runtime_error& e) {
        // A failed search is a result, not a crash: the best render so far stands.
        sum.termination = std::string("optimiser failure: ") + e.what();
        break;
      }
      if (int(sum.history.size()) >= options.budget) break;
      stalls = before - best < 1e-3 * before ? stalls + 1 : 0;
      if (stalls >= 2) {
        sum.termination = "converged";
        break;
      }
      step_size = std::max(0.5 * step_size, 0.01);
    }
  }
  sum.evaluations = int(sum.history.size());
  sum.style = Apply(start, dims, best_x);
  sum.matched_profile = best_profile;
  sum.matched_comparison = CompareProfiles(best_profile, target);
  sum.final_distance = ProfileDistance(sum.matched_comparison);
  sum.start_inside = ShareInsideTolerance(sum.start_comparison);
  sum.final_inside = ShareInsideTolerance(sum.matched_comparison);
  sum.start_score = sum.start_comparison.Score("both");
  sum.final_score = sum.matched_comparison.Score("both");
  sum.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace campelo
