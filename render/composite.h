// Stage 7 (§3.3 composition, §3.6 results): geometry lines (lighter, slightly blurred) and
// normal-depth lines joined 30/70, toned into [brightness_dark, 1], and the shaded-and-shadowed
// image darkened by them (multiplied).
#pragma once

#include "render/image.h"
#include "render/style.h"

namespace campelo {

// geometry_coverage, normal_depth_strength: H×W in [0, 1]. Returns the line image L: H×W,
// 1 = no line, brightness_dark = the strongest line.
Image CompositeLines(const Image& geometry_coverage, const Image& normal_depth_strength,
                     const LineStyle& style);

// final = shaded × line darkening (per channel, weighted by the ink colour). shaded: H×W×3.
Image DarkenByLines(const Image& shaded, const Image& lines, const LineStyle& style);

// Multiplies the image by 1 + grain × noise (noise in [-1, 1], deterministic value noise of the
// given feature size in pixels): the tooth of the prepared paper.
void ApplyPaperGrain(const PaperStyle& paper, float scale, Image* image);

}  // namespace campelo
