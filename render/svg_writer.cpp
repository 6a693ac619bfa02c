#include "render/svg_writer.h"

#include <cmath>
#include <map>
#include <sstream>

#include "core/file_util.h"

namespace campelo {
namespace {

using PointKey = std::tuple<int, long long, long long>;

PointKey Key(LineKind kind, const glm::vec2& p) {
  return {int(kind), std::llround(p.x * 100.0), std::llround(p.y * 100.0)};
}

}  // namespace

std::vector<Polyline> ChainSegments(const LineSet& lines) {
  const auto& segs = lines.segments;
  std::multimap<PointKey, size_t> ends;  // endpoint → segment index
  for (size_t i = 0; i < segs.size(); ++i) {
    ends.emplace(Key(segs[i].kind, segs[i].a), i);
    ends.emplace(Key(segs[i].kind, segs[i].b), i);
  }
  std::vector<bool> used(segs.size(), false);
  auto take_next = [&](LineKind kind, const glm::vec2& at, glm::vec2* other) {
    auto range = ends.equal_range(Key(kind, at));
    for (auto it = range.first; it != range.second; ++it) {
      if (used[it->second]) continue;
      used[it->second] = true;
      const LineSegment& s = segs[it->second];
      *other = Key(kind, s.a) == Key(kind, at) ? s.b : s.a;
      return true;
    }
    return false;
  };
  std::vector<Polyline> polylines;
  for (size_t i = 0; i < segs.size(); ++i) {
    if (used[i]) continue;
    used[i] = true;
    Polyline line{segs[i].kind, {segs[i].a, segs[i].b}};
    glm::vec2 next;
    while (take_next(line.kind, line.points.back(), &next)) line.points.push_back(next);
    std::vector<glm::vec2> head;
    glm::vec2 front = line.points.front();
    while (take_next(line.kind, front, &next)) head.push_back(front = next);
    line.points.insert(line.points.begin(), head.rbegin(), head.rend());
    polylines.push_back(std::move(line));
  }
  return polylines;
}

void WriteSvg(const LineSet& lines, int width, int height, float stroke_width,
              const std::string& path) {
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\">\n"
      << "<style>polyline{fill:none;stroke:#3b2a1a;stroke-linecap:round;stroke-linejoin:round;"
         "stroke-width:"
      << stroke_width << "}.crease{stroke-opacity:0.7}.border{stroke-opacity:0.85}</style>\n";
  svg.setf(std::ios::fixed);
  svg.precision(2);
  for (const Polyline& line : ChainSegments(lines)) {
    svg << "<polyline class=\"" << LineKindName(line.kind) << "\" points=\"";
    for (size_t k = 0; k < line.points.size(); ++k) {
      svg << (k ? " " : "") << line.points[k].x << "," << line.points[k].y;
    }
    svg << "\"/>\n";
  }
  svg << "</svg>\n";
  WriteTextAtomically(path, svg.str());
}

}  // namespace campelo
