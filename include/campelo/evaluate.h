// campelo's public tier: a render region scored against a drawing region (paper §3.2, §3.6,
// Fig. 16) — line, illumination and texture scores 0–10 from style profiles, weighed by how far
// the judge takes the render for a drawing — and the style profile of one region.
#pragma once

#include <campelo/image.h>

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace campelo {

// Where the figure and the paper are in an image. Pixels, origin top-left, y down.
struct Region {
  std::optional<std::array<double, 4>> rect;        // the crop (x, y, w, h); none: the whole image
  std::vector<std::array<double, 2>> polygon;       // the figure; empty: the crop (or the mask)
  Image mask;                                       // optional: the figure, one channel > 0.5
  std::optional<std::array<double, 4>> paper_rect;  // blank paper on the same sheet
  std::optional<double> paper_tone;                 // or the paper's luma, known
  bool paper_outside_mask = false;  // or the sheet outside `mask` (a render's background)
  // None of the three: the paper is estimated from the sheet's flat tones.
};

// The profile of a region: {"stats": {name: value}, "paper", "paper_rgb", "paper_source",
// "orientation_hist", "warnings", …} as `campelo evaluate profile --format json` prints it.
// height_px: the crop is scaled to this height before measuring.
nlohmann::json Profile(const Image& image, const Region& region, int height_px = 256);

struct EvaluateResult {
  double score = 0;             // the characteristic's score, 0–10
  double drawing_likeness = 0;  // 0–1: how far the judge takes the render for a drawing
  // {"scores", "distances", "reasons", "render", "drawing", …} as `campelo evaluate` writes a
  // pair into results.json.
  nlohmann::json report;
};

// characteristic: lines, illumination, texture or both. Throws InputError naming `name` for an
// unusable region.
EvaluateResult Evaluate(const Image& render, const Region& render_region, const Image& drawing,
                        const Region& drawing_region, const std::string& characteristic = "both",
                        const std::string& name = "pair");

}  // namespace campelo
