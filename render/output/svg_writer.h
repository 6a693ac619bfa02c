// `--svg`: the visible object-space lines (§3.3) chained into polylines, one class per kind,
// so that they can be restyled — the advantage the paper gives object-space lines — and the
// media model's white heightening strokes as their own group: each stroke a filled outline of
// its tapering width, with its centreline and per-point widths kept as data attributes.
#pragma once

#include <string>

#include "render/lines/object_lines.h"
#include "render/lines/pen_strokes.h"
#include "render/sheet/stroke_raster.h"

namespace campelo {

// heightening: the white strokes (image pixels), drawn under the lines in `white` (RGB 0..1).
// pen: the lines as pen strokes; when given, they replace the uniform polylines, as tapered
// outlines grouped by family (<g id="silhouette">, "border", "crease").
void WriteSvg(const LineSet& lines, int width, int height, float stroke_width,
              const std::string& path, const std::vector<Stroke>& heightening = {},
              const glm::vec3& white = glm::vec3(1.0f), const PenStrokes* pen = nullptr);

// The outline of a stroke of varying width: the left side forward, the right side back.
std::vector<glm::vec2> StrokeOutline(const Stroke& stroke);

}  // namespace campelo
