// A stage of the frame (render/frame/renderer.cpp) (§3.3 composition, §3.6 results): geometry lines
// (lighter, slightly blurred) and normal-depth lines joined 30/70, toned into [brightness_dark, 1],
// and the shaded-and-shadowed image darkened by them (multiplied); the paper's texture last.
#pragma once

#include <campelo/style.h>

#include "core/image.h"

namespace campelo {

// geometry_coverage, normal_depth_strength: H×W in [0, 1]. out: the line image L, H×W,
// 1 = no line, brightness_dark = the strongest line. blurred, scratch: reused buffers.
// hatching: when given (H×W), L is darkened by it as DarkenLinesByHatching does, in the same pass.
void CompositeLines(const Image& geometry_coverage, const Image& normal_depth_strength,
                    const LineStyle& style, Image* blurred, Image* scratch, Image* out,
                    const Image* hatching = nullptr);

// White laid over the shaded image: shaded ← mix(shaded, color, coverage). coverage: H×W.
void LayWhite(const Image& coverage, const glm::vec3& color, Image* shaded);

// final = shaded × line darkening (per channel, weighted by the ink colour) × paper.
// shaded: H×W×3; paper: H×W×3 factors (render/sheet/paper_texture.h) or empty (none).
void DarkenByLines(const Image& shaded, const Image& lines, const Image& paper,
                   const LineStyle& style, Image* out);

}  // namespace campelo
