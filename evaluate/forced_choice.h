// The forced-choice benchmark of the scorer, as an NPR researcher would run it: for each
// drawing crop of a crops file (../shared/data/drawings/heads.json's format), score candidates
// against it — the other sheets' drawings, renders (campelo, and other manners: phong, toon,
// lines), and controls made from the target itself (its own sheet's blank paper, noise at its
// figure's mean and sd, a blurred and a tone-inverted copy) — and count how often the expected
// order holds: drawing > campelo > other manners > control. Leave-one-sheet-out: the judge that
// scores a target is trained without any crop of the target's sheet (evaluate/drawing_judge.h).
// A naive baseline (χ² between histograms of tone, gradient magnitude and LBP codes) is scored
// on the same candidates, in the same run.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "evaluate/drawing_judge.h"
#include "evaluate/style_profile.h"

namespace campelo {

struct DrawingCrop {
  std::string name, kind, technique;
  std::string scan;  // the sheet's path, resolved
  ProfileRegion region;
};
// heads.json: {"heads": [{"name", "kind", "scan", "technique", "rect", "polygon", "paper"}]};
// a scan path is taken from the file's folder or the nearest folder above it that holds it.
// Errors name the file and the dotted key.
std::vector<DrawingCrop> LoadDrawingCrops(const std::string& path);

// A render entered as a candidate: its image, its figure mask (paper: the sheet outside it).
struct RenderCandidate {
  std::string name, image, mask;
  std::string manner;  // "campelo", or another manner ("phong", "toon", "lines", "paper")
};
// {"renders": [{"name", "image", "mask", "manner"}]}, paths relative to the file's folder.
std::vector<RenderCandidate> LoadRenderCandidates(const std::string& path);

struct ForcedChoiceOptions {
  std::string crops_path;
  std::vector<RenderCandidate> renders;
  int profile_height = 256;
  unsigned seed = 1;
  JudgeOptions judge;
  bool IsValid(std::string* why) const;
};

// The four levels of the expected order.
enum class CandidateLevel { kControl = 0, kOtherManner = 1, kCampelo = 2, kDrawing = 3 };

struct ScoredCandidate {
  std::string name, category;  // category: drawing, campelo, a manner, or a control's kind
  CandidateLevel level;
  double score = 0, naive = 0, drawing_likeness = 0;
  std::vector<std::string> reasons;  // why a candidate that is not taken for a drawing lost
};

struct ForcedChoiceMetrics {
  double pairwise = 0;  // cross-level pairs in the expected order (ties half)
  double drawing_over_control = 0;
  double drawing_over_manner = 0;   // NaN without renders of other manners
  double campelo_over_control = 0;  // NaN without campelo renders
  double campelo_over_manner = 0;   // NaN without campelo and other manners' renders
  int top1_drawing = 0, targets = 0;
  // Targets whose best campelo render scores above every phong, toon and lines render.
  int campelo_above_manners = 0;
  double tau_median = 0, tau_min = 0, tau_max = 0;  // Kendall τ-b of score against level
};

struct ForcedChoiceTarget {
  std::string name, sheet;
  std::vector<ScoredCandidate> candidates;
  double tau = 0, naive_tau = 0;
};

struct ForcedChoiceSummary {
  std::vector<ForcedChoiceTarget> targets;
  ForcedChoiceMetrics judge, naive;
  int sheets = 0, crops = 0;
  std::string protocol;  // one paragraph, for the report
};

ForcedChoiceSummary RunForcedChoice(const ForcedChoiceOptions& options);
std::string ForcedChoiceMarkdown(const ForcedChoiceSummary& summary);
nlohmann::json ForcedChoiceToJson(const ForcedChoiceSummary& summary);

// The judge trained on every crop of the file and its controls (`campelo evaluate
// train-judge`): what the library ships.
DrawingJudge TrainJudgeOnCrops(const std::string& crops_path, int profile_height = 256,
                               unsigned seed = 1, const JudgeOptions& judge = {});

}  // namespace campelo
