// An optional third family of lines (off in every preset): suggestive contours, after DeCarlo,
// Finkelstein, Rusinkiewicz and Santella, "Suggestive contours for conveying shape" (SIGGRAPH
// 2003), found in image space as their §4 does: the valleys of the n·v image, where the surface
// turns away from the eye and back without ever becoming a contour (the flank of a bump, the
// side of a nose, the fold under a lip). They continue the contours the object-space lines draw.
#pragma once

#include <campelo/style.h>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/view/camera.h"

namespace campelo {

// Adds suggestive-contour strength into `strength` (H×W, 0..1, the normal-depth lines': the
// larger of the two is kept). A pixel is on one when n·v, lightly smoothed, is a valley's floor
// there: lower than both neighbours across the valley (the direction of the Hessian's larger,
// positive eigenvalue), and lower by more than lines.suggestive_threshold than the mean of the
// two points lines.suggestive_radius_px away across it, on a surface facing the eye (n·v >
// 0.05). Strength grows from 0 at the threshold to 1 at twice it.
// scale: image height over lines.reference_height_px.
void SuggestiveContours(const GBuffer& gbuffer, const Camera& camera, const LineStyle& style,
                        float scale, Image* strength, Image* scratch_a, Image* scratch_b);

}  // namespace campelo
