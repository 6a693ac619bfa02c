// `--svg`: the visible object-space lines (§3.3) chained into polylines, one class per kind,
// so that they can be restyled — the advantage the paper gives object-space lines — and the
// media model's white heightening strokes as their own group: each stroke a filled outline of
// its tapering width, with its centreline and per-point widths kept as data attributes.
#pragma once

#include <string>

#include "render/object_lines.h"
#include "render/stroke_raster.h"

namespace campelo {

struct Polyline {
  LineKind kind;
  std::vector<glm::vec2> points;
};

// Joins segments of the same kind whose ends meet (within 1/100 pixel) into polylines.
std::vector<Polyline> ChainSegments(const LineSet& lines);

// heightening: the white strokes (image pixels), drawn under the lines in `white` (RGB 0..1).
void WriteSvg(const LineSet& lines, int width, int height, float stroke_width,
              const std::string& path, const std::vector<Stroke>& heightening = {},
              const glm::vec3& white = glm::vec3(1.0f));

// The outline of a stroke of varying width: the left side forward, the right side back.
std::vector<glm::vec2> StrokeOutline(const Stroke& stroke);

}  // namespace campelo
