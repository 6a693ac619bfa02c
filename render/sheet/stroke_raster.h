// Strokes as polylines with a width at every point (Freestyle's model: a chain of points that
// stroke shaders give a thickness along its length), and their anti-aliased rasterisation.
// Used by the white heightening (render/media/heightening.h).
#pragma once

#include <glm/glm.hpp>
#include <vector>

#include "core/image.h"

namespace campelo {

struct Stroke {
  std::vector<glm::vec2> points;  // image pixels, x right, y down, in drawing order
  std::vector<float> widths;      // full width in pixels at each point
  float opacity = 1.0f;           // 0..1
};

// Width along a stroke: `width` in the middle, narrowing to nothing over `taper` (share of the
// length) at each end, as a pen or brush lifts. arc: each point's arc length from the start.
void TaperWidths(const std::vector<float>& arc, float width, float taper, std::vector<float>* out);

// Coverage × opacity of every stroke, composited by maximum into `coverage` (H×W, already
// sized and filled): a white laid twice is no whiter. Each segment is a capsule whose radius
// is interpolated along it; the edge is anti-aliased over one pixel, and strokes thinner than a
// pixel keep their ink by fading instead of vanishing.
void RasterizeStrokes(const std::vector<Stroke>& strokes, Image* coverage);

}  // namespace campelo
