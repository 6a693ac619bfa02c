// Stage 4 (§3.3): image-space lines from the normal-depth buffer — differences in depth and in
// normal across the four corners of each pixel (Roberts cross), mapped to a line strength.
#pragma once

#include "render/gbuffer.h"
#include "render/image.h"
#include "render/style.h"

namespace campelo {

// Strength: H×W, 0 = no line .. 1 = strongest. model_size: world size that depth differences
// are measured against (the bounding-box diagonal). step: corner spacing in pixels (≥ 1), so the
// line width scales with resolution.
Image NormalDepthLines(const GBuffer& gbuffer, float model_size, const LineStyle& style, int step);

}  // namespace campelo
