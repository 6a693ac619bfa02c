#include "render/output/svg_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/file_util.h"

namespace campelo {
std::vector<glm::vec2> StrokeOutline(const Stroke& stroke) {
  const size_t n = stroke.points.size();
  std::vector<glm::vec2> left, right;
  for (size_t i = 0; i < n; ++i) {
    const glm::vec2 a = stroke.points[i > 0 ? i - 1 : i], b = stroke.points[i + 1 < n ? i + 1 : i];
    glm::vec2 t = b - a;
    const float len = glm::length(t);
    t = len > 1e-6f ? t / len : glm::vec2(1.0f, 0.0f);
    const glm::vec2 normal(-t.y, t.x);
    const float r = 0.5f * stroke.widths[i];
    left.push_back(stroke.points[i] + r * normal);
    right.push_back(stroke.points[i] - r * normal);
  }
  left.insert(left.end(), right.rbegin(), right.rend());
  return left;
}

void WriteSvg(const LineSet& lines, int width, int height, float stroke_width,
              const std::string& path, const std::vector<Stroke>& heightening,
              const glm::vec3& white, const PenStrokes* pen) {
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\">\n"
      << "<style>polyline{fill:none;stroke:#3b2a1a;stroke-linecap:round;stroke-linejoin:round;"
         "stroke-width:"
      << stroke_width << "}.crease{stroke-opacity:0.7}.border{stroke-opacity:0.85}</style>\n";
  svg.setf(std::ios::fixed);
  svg.precision(2);
  if (!heightening.empty()) {
    auto channel = [](float v) { return int(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    char fill[8];
    std::snprintf(fill, sizeof(fill), "#%02x%02x%02x", channel(white.r), channel(white.g),
                  channel(white.b));
    svg << "<g id=\"heightening\" fill=\"" << fill << "\" stroke=\"none\">\n";
    for (const Stroke& stroke : heightening) {
      svg << "<polygon class=\"heightening\" fill-opacity=\"" << stroke.opacity << "\" points=\"";
      const std::vector<glm::vec2> outline = StrokeOutline(stroke);
      for (size_t k = 0; k < outline.size(); ++k)
        svg << (k ? " " : "") << outline[k].x << "," << outline[k].y;
      svg << "\" data-centerline=\"";
      for (size_t k = 0; k < stroke.points.size(); ++k)
        svg << (k ? " " : "") << stroke.points[k].x << "," << stroke.points[k].y;
      svg << "\" data-widths=\"";
      for (size_t k = 0; k < stroke.widths.size(); ++k) svg << (k ? " " : "") << stroke.widths[k];
      svg << "\"/>\n";
    }
    svg << "</g>\n";
  }
  auto outline = [&](const Stroke& stroke, const char* cls) {
    svg << "<polygon class=\"" << cls << "\" points=\"";
    const std::vector<glm::vec2> points = StrokeOutline(stroke);
    for (size_t k = 0; k < points.size(); ++k)
      svg << (k ? " " : "") << points[k].x << "," << points[k].y;
    svg << "\" data-widths=\"";
    for (size_t k = 0; k < stroke.widths.size(); ++k) svg << (k ? " " : "") << stroke.widths[k];
    svg << "\"/>\n";
  };
  if (pen) {
    for (LineKind kind : {LineKind::kSilhouette, LineKind::kBorder, LineKind::kCrease}) {
      svg << "<g id=\"" << LineKindName(kind) << "\" fill=\"#3b2a1a\" stroke=\"none\">\n";
      for (size_t s = 0; s < pen->strokes.size(); ++s)
        if (pen->kinds[s] == kind) outline(pen->strokes[s], LineKindName(kind));
      svg << "</g>\n";
    }
    svg << "</svg>\n";
    WriteTextAtomically(path, svg.str());
    return;
  }
  svg << "<g id=\"lines\">\n";
  for (const Polyline& line : ChainSegments(lines)) {
    svg << "<polyline class=\"" << LineKindName(line.kind) << "\" points=\"";
    for (size_t k = 0; k < line.points.size(); ++k) {
      svg << (k ? " " : "") << line.points[k].x << "," << line.points[k].y;
    }
    svg << "\"/>\n";
  }
  svg << "</g>\n</svg>\n";
  WriteTextAtomically(path, svg.str());
}

}  // namespace campelo
