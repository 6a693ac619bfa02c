// Closed-loop style matching (paper §5, future work; the paper tuned its style by hand in a
// viewer, Fig. 17): render the mesh, profile the render's figure (evaluate/style_profile.h),
// compare it with the drawing crop's profile (evaluate/profile_score.h) and adjust the style
// keys with a derivative-free optimiser (NLopt's BOBYQA, Powell 2009, or Nelder–Mead) over keys
// normalised to their style-schema slider ranges, until the render's profile matches the
// drawing's. What has a closed-form estimate — the paper's colour and the wash's hue from the
// crop, the light from guides — is set first and held.
//
// It lives in evaluate/ rather than calibrate/ because it needs the style profile, and the
// layers run render ← calibrate ← evaluate; `campelo calibrate match` is its command.
#pragma once

#include <campelo/style.h>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "evaluate/profile_score.h"
#include "evaluate/style_profile.h"
#include "render/scene/mesh.h"
#include "render/view/view.h"

namespace campelo {

// The keys a match adjusts when none are named: the tone table, the wash's strength, the
// heightening's density, opacity and spacing, the line weight, taper and density target, the
// hatching's restraint, the paper's grain and mottle.
const std::vector<std::string>& DefaultMatchKeys();

enum class MatchMethod { kBobyqa, kNelderMead, kSubplex };

struct StyleMatchOptions {
  std::vector<std::string> keys;  // scalar style keys with a slider range; empty: the defaults
  // Also adjust the light's azimuth and elevation (in the reference camera frame); off when the
  // light came from guides.
  bool match_light = true;
  int budget = 300;  // renders of the search, at least 2 (the start and one more); the start
                     // style's own render, before the closed-form keys, is one more
  // Pixels, 32..512; 0 = the drawing crop's own height (within 64..512), so that render and
  // drawing reach the profile's scale through the same resampling. The width follows the
  // crop's aspect.
  int render_height = 0;
  int render_width = 0;  // 0 = from the crop's aspect; else pixels, 32..1024
  int profile_height = 256;
  // Subplex (Rowan 1990: Nelder–Mead on low-dimensional subspaces) by default: the profile's
  // statistics are thresholded counts, piecewise flat at small steps, which misleads BOBYQA's
  // quadratic model and stalls a single simplex in twenty dimensions.
  MatchMethod method = MatchMethod::kSubplex;
  double initial_step = 0.15;  // the optimiser's first step, in units of each key's slider range
  // Before the local search, render each key once halfway to the far end of its range from the
  // start and keep the change when the distance falls (greedy, one key after another): a key whose
  // effect is not monotone — a switch-like key such as hatching.restraint, whose statistics move
  // only past a threshold — can leave the start in a valley a simplex never climbs out of.
  // One render per key.
  bool probe_halfway = true;
  uint32_t seed = 1;                     // paper.seed of every render in the loop (the result is
                                         // deterministic for it)
  bool IsValid(std::string* why) const;  // names the option
};

// The distance of a render's profile from the drawing's: the mean over the statistics of d/τ
// (each capped at kMatchTermCap; a statistic one side lacks counts the cap, one both lack 0),
// plus the cap × (1 − the judge's drawing likeness), with the judge's feature distance as one more
// term. 0 = the same profile.
inline constexpr double kMatchTermCap = 4.0;
double ProfileDistance(const ProfileComparison& comparison);
// statistic → d/τ (capped as above; NaN when one side lacks it).
std::map<std::string, double> NormalisedTerms(const ProfileComparison& comparison);
// A statistic is inside the drawing's tolerance when its d ≤ τ (similarity ≥ 1/e).
double ShareInsideTolerance(const ProfileComparison& comparison);

// One target profile from several drawings' (a style of the artist rather than of one sheet):
// each statistic the mean of the profiles that have it, the paper colour their mean.
StyleProfile AverageProfiles(const std::vector<StyleProfile>& profiles);

struct MatchEvaluation {
  int index = 0;          // 0 = the start style
  double distance = 0;    // this render's
  double best = 0;        // the best so far
  std::vector<double> x;  // the normalised keys tried
};

struct StyleMatchSummary {
  std::string termination;  // "budget" | "converged" | "no keys to adjust" | NLopt's failure
  int evaluations = 0;
  // The preset as given (before the closed-form keys), the start (after them), the match.
  double preset_distance = 0, preset_inside = 0, preset_score = 0;
  double start_distance = 0, final_distance = 0;
  double start_inside = 0, final_inside = 0;  // ShareInsideTolerance
  double start_score = 0, final_score = 0;    // evaluate's "both" score against the target
  std::vector<std::string> keys;              // what was adjusted (light.azimuth/elevation too)
  std::vector<MatchEvaluation> history;
  Style start, style;  // the start (with the closed-form keys set) and the matched style
  int render_width = 0, render_height = 0;
  StyleProfile target, preset_profile, start_profile, matched_profile;
  ProfileComparison start_comparison, matched_comparison;
  std::vector<std::string> held;  // the closed-form keys, as "key = value (from …)"
  double ms = 0;                  // wall time
};

// Called after each render; return false to stop early (the best so far is kept).
using MatchProgress = std::function<bool(const MatchEvaluation&, int budget)>;

// The library's entry point. start: the style to begin from (its light is held when
// light_from_guides). view: the camera (its size is set from the target's aspect and
// options.render_height). Throws InputError for invalid options or keys.
StyleMatchSummary MatchStyle(const Mesh& mesh, const View& view, const Style& start,
                             const StyleProfile& target, const StyleMatchOptions& options,
                             bool light_from_guides = false, const MatchProgress& progress = {});

// The profile of a render's figure as the match sees it: the mask pass eroded by 1 px, the
// paper the sheet outside it. rgb: the final image as CV_32FC3.
StyleProfile ProfileRender(const cv::Mat& rgb, const cv::Mat& mask, int profile_height,
                           const std::string& name);

}  // namespace campelo
