// A stage of the frame (render/frame/renderer.cpp) (§3.3): image-space lines from the normal-depth
// buffer — differences in depth and in normal across the four corners of each pixel (Roberts
// cross), mapped to a line strength.
#pragma once

#include <campelo/style.h>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/view/camera.h"

namespace campelo {

// Strength: H×W, 0 = no line .. 1 = strongest. model_size: world size that depth differences
// are measured against (the bounding-box diagonal). step: corner spacing in pixels (≥ 1), so the
// line width scales with resolution.
//
// Beyond the paper: a surface seen at a grazing angle changes depth steeply from pixel to pixel
// without any edge there, which would widen every curved silhouette into a band. The part of a
// depth difference that the flatter of the two surfaces' own slope explains
// (depth_slope_compensation × footprint × tan θ) is discounted; 0 restores the plain difference.
void NormalDepthLines(const GBuffer& gbuffer, const Camera& camera, float model_size,
                      const LineStyle& style, int step, Image* out);
Image NormalDepthLines(const GBuffer& gbuffer, const Camera& camera, float model_size,
                       const LineStyle& style, int step);

}  // namespace campelo
