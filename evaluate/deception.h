// The deception rate, after Sanakoyeu et al. ("A Style-Aware Content Loss for Real-time HD Style
// Transfer", ECCV 2018), whose metric is the share of stylised images that a classifier trained
// on an artist's work takes for the artist's: a classifier (evaluate/drawing_judge.h, on the
// features of evaluate/drawing_features.h) learns drawing patches of the crops file against
// patches that are not drawings — phong, toon, lines and paper renders of analytic scenes, noise,
// blurred and inverted copies of the crops (evaluate/drawing_controls.h; without the inverted
// copies a phong render of a scan was taken for a drawing as often as a drawn one, because a
// detailed figure lighter than its ground had no counterexample) — and a render's rate is the
// share of its figure's patches it takes for a drawing, with a Wilson 95% interval. Its held-out
// accuracy comes from sheet-wise cross-validation: each sheet's patches (and each analytic
// scene's) are classified by a classifier trained without them.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace campelo {

struct DeceptionOptions {
  std::string crops_path;
  std::vector<std::string> renders, masks;  // a mask per render (white = figure)
  int profile_height = 256;                 // crops and renders scaled to this height first
  int patch_px = 64;                        // square patches, at the profile scale
  unsigned seed = 1;
  bool IsValid(std::string* why) const;
};

struct DeceptionRate {
  std::string render;
  int patches = 0, taken = 0;
  double rate = 0, low = 0, high = 0;  // share taken for a drawing, Wilson 95% interval
};

struct DeceptionSummary {
  int drawing_patches = 0, other_patches = 0, sheets = 0;
  double heldout_accuracy = 0;          // balanced: the mean of the two classes' accuracies
  double heldout_drawing_accuracy = 0;  // drawing patches taken for drawings
  double heldout_other_accuracy = 0;    // other patches taken for what they are
  std::vector<DeceptionRate> renders;
};

DeceptionSummary MeasureDeception(const DeceptionOptions& options);
std::string DeceptionMarkdown(const DeceptionSummary& summary);
nlohmann::json DeceptionToJson(const DeceptionSummary& summary);

}  // namespace campelo
