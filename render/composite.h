// Stage 6 of Renderer::Render (§3.3 composition, §3.6 results): geometry lines (lighter, slightly
// blurred) and normal-depth lines joined 30/70, toned into [brightness_dark, 1], and the
// shaded-and-shadowed image darkened by them (multiplied); the paper's grain last.
#pragma once

#include "core/image.h"
#include "render/style.h"

namespace campelo {

// geometry_coverage, normal_depth_strength: H×W in [0, 1]. out: the line image L, H×W,
// 1 = no line, brightness_dark = the strongest line. blurred, scratch: reused buffers.
void CompositeLines(const Image& geometry_coverage, const Image& normal_depth_strength,
                    const LineStyle& style, Image* blurred, Image* scratch, Image* out);

// final = shaded × line darkening (per channel, weighted by the ink colour) × grain.
// shaded: H×W×3; grain: H×W factors or empty (no grain).
void DarkenByLines(const Image& shaded, const Image& lines, const Image& grain,
                   const LineStyle& style, Image* out);

// The tooth of the prepared paper as per-pixel factors 1 + grain × noise (noise in [-1, 1],
// deterministic value noise of grain_scale_px × scale pixels); empty when paper.grain is 0.
void MakePaperGrain(const PaperStyle& paper, float scale, int width, int height, Image* out);

}  // namespace campelo
