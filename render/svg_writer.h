// `--svg`: the visible object-space lines (§3.3) chained into polylines, one class per kind,
// so that they can be restyled — the advantage the paper gives object-space lines.
#pragma once

#include <string>

#include "render/object_lines.h"

namespace campelo {

struct Polyline {
  LineKind kind;
  std::vector<glm::vec2> points;
};

// Joins segments of the same kind whose ends meet (within 1/100 pixel) into polylines.
std::vector<Polyline> ChainSegments(const LineSet& lines);

void WriteSvg(const LineSet& lines, int width, int height, float stroke_width,
              const std::string& path);

}  // namespace campelo
