// Guides drawn in Inkscape over the scan: <line>, <polyline> and <path> elements inside groups
// (layers) labelled "guides" (drawn from shadow to object) and "sizes" (object then shadow, in
// pairs), with every transform on the way down applied. A small XML reader is enough: SVG from
// Inkscape is well-formed and the elements needed carry their data in attributes.
#include <cctype>
#include <charconv>
#include <cmath>
#include <glm/glm.hpp>
#include <map>
#include <sstream>

#include "calibrate/guides.h"
#include "core/error.h"
#include "core/file_util.h"

namespace campelo {
namespace {

using Affine = glm::dmat3;  // column-major 2D affine transform

glm::dvec2 Apply(const Affine& m, const glm::dvec2& p) {
  const glm::dvec3 q = m * glm::dvec3(p, 1.0);
  return {q.x, q.y};
}

// One SVG number at s[i] (an optional sign, digits, a fraction, an exponent), locale-free;
// false when there is none. On success i moves past it.
bool ReadNumber(const std::string& s, size_t* i, double* value) {
  size_t k = *i;
  if (k < s.size() && s[k] == '+') ++k;  // std::from_chars takes '-' only
  const auto [end, ec] = std::from_chars(s.data() + k, s.data() + s.size(), *value);
  if (ec != std::errc() || !std::isfinite(*value)) return false;
  *i = size_t(end - s.data());
  return true;
}

std::vector<double> Numbers(const std::string& s) {
  std::vector<double> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() &&
           !(std::isdigit((unsigned char)s[i]) || s[i] == '-' || s[i] == '+' || s[i] == '.'))
      ++i;
    if (i >= s.size()) break;
    double v = 0;
    if (!ReadNumber(s, &i, &v)) break;
    out.push_back(v);
  }
  return out;
}

// SVG transform lists: matrix, translate, scale, rotate, skewX, skewY, applied left to right.
Affine ParseTransform(const std::string& text, const std::string& path) {
  Affine result(1.0);
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (std::isspace((unsigned char)text[i]) || text[i] == ',')) ++i;
    if (i >= text.size()) break;
    const size_t open = text.find('(', i), close = text.find(')', i);
    if (open == std::string::npos || close == std::string::npos)
      throw FileError(path, "bad transform '" + text + "'");
    std::string name = text.substr(i, open - i);
    while (!name.empty() && std::isspace((unsigned char)name.back())) name.pop_back();
    const std::vector<double> a = Numbers(text.substr(open + 1, close - open - 1));
    Affine m(1.0);
    auto need = [&](size_t n) {
      if (a.size() < n)
        throw FileError(path, "transform " + name + " needs " + std::to_string(n) + " numbers");
    };
    if (name == "matrix") {
      need(6);
      m = Affine(a[0], a[1], 0, a[2], a[3], 0, a[4], a[5], 1);
    } else if (name == "translate") {
      need(1);
      m[2] = glm::dvec3(a[0], a.size() > 1 ? a[1] : 0.0, 1);
    } else if (name == "scale") {
      need(1);
      m[0][0] = a[0];
      m[1][1] = a.size() > 1 ? a[1] : a[0];
    } else if (name == "rotate") {
      need(1);
      const double r = a[0] * M_PI / 180.0, c = std::cos(r), s = std::sin(r);
      Affine rot(c, s, 0, -s, c, 0, 0, 0, 1);
      if (a.size() >= 3) {
        Affine to(1.0), back(1.0);
        to[2] = glm::dvec3(a[1], a[2], 1);
        back[2] = glm::dvec3(-a[1], -a[2], 1);
        rot = to * rot * back;
      }
      m = rot;
    } else if (name == "skewX") {
      need(1);
      m[1][0] = std::tan(a[0] * M_PI / 180.0);
    } else if (name == "skewY") {
      need(1);
      m[0][1] = std::tan(a[0] * M_PI / 180.0);
    } else {
      throw FileError(path, "unknown transform '" + name + "'");
    }
    result = result * m;
    i = close + 1;
  }
  return result;
}

// The points of a path's "d": moveto/lineto (absolute and relative), H, V, Z; curves use their
// end points (guides are straight lines; a curve's end points are what the person meant).
std::vector<glm::dvec2> PathPoints(const std::string& d) {
  std::vector<glm::dvec2> points;
  glm::dvec2 current(0.0), start(0.0);
  char command = 'M';
  size_t i = 0;
  auto number = [&]() {
    while (i < d.size() && (std::isspace((unsigned char)d[i]) || d[i] == ',')) ++i;
    double v = 0;
    if (!ReadNumber(d, &i, &v))
      throw InputError("path data: expected a number at character " + std::to_string(i) + " of '" +
                       d.substr(0, 60) + "'");
    return v;
  };
  while (i < d.size()) {
    while (i < d.size() && (std::isspace((unsigned char)d[i]) || d[i] == ',')) ++i;
    if (i >= d.size()) break;
    if (std::isalpha((unsigned char)d[i])) command = d[i++];
    const bool relative = std::islower((unsigned char)command);
    const char c = char(std::toupper((unsigned char)command));
    if (c == 'Z') {
      // Z takes no numbers: one here would be read again and again.
      while (i < d.size() && (std::isspace((unsigned char)d[i]) || d[i] == ',')) ++i;
      if (i < d.size() && !std::isalpha((unsigned char)d[i]))
        throw InputError("path data: a number after Z at character " + std::to_string(i));
      current = start;
      continue;
    }
    int pairs = c == 'C' ? 3 : (c == 'S' || c == 'Q') ? 2 : (c == 'A') ? 0 : 1;
    glm::dvec2 p = current;
    // Coordinates are read in sequence (argument evaluation order is unspecified in C++).
    auto pair = [&]() {
      const double x = number();
      const double y = number();
      return glm::dvec2(x, y);
    };
    if (c == 'H')
      p.x = number() + (relative ? current.x : 0.0);
    else if (c == 'V')
      p.y = number() + (relative ? current.y : 0.0);
    else if (c == 'A') {
      for (int k = 0; k < 5; ++k) number();
      p = pair() + (relative ? current : glm::dvec2(0.0));
    } else {
      for (int k = 0; k < pairs; ++k) p = pair() + (relative ? current : glm::dvec2(0.0));
    }
    current = p;
    if (c == 'M') {
      start = p;
      command = relative ? 'l' : 'L';  // implicit lineto after a moveto
    }
    points.push_back(p);
  }
  return points;
}

struct Element {
  std::string name;
  std::map<std::string, std::string> attributes;
  bool closing = false, self_closing = false;
};

// Splits the document into tags (comments, declarations and text skipped).
std::vector<Element> Tags(const std::string& xml, const std::string& path) {
  std::vector<Element> tags;
  size_t i = 0;
  while ((i = xml.find('<', i)) != std::string::npos) {
    if (xml.compare(i, 4, "<!--") == 0) {
      i = xml.find("-->", i);
      if (i == std::string::npos) throw FileError(path, "unterminated comment");
      continue;
    }
    if (xml.compare(i, 2, "<?") == 0 || xml.compare(i, 2, "<!") == 0) {
      i = xml.find('>', i);
      continue;
    }
    const size_t end = xml.find('>', i);
    if (end == std::string::npos)
      throw FileError(path, "unterminated tag at byte " + std::to_string(i));
    std::string body = xml.substr(i + 1, end - i - 1);
    Element e;
    if (!body.empty() && body[0] == '/') e.closing = true, body = body.substr(1);
    if (!body.empty() && body.back() == '/') e.self_closing = true, body.pop_back();
    size_t k = 0;
    while (k < body.size() && !std::isspace((unsigned char)body[k])) ++k;
    e.name = body.substr(0, k);
    while (k < body.size()) {
      while (k < body.size() && std::isspace((unsigned char)body[k])) ++k;
      const size_t eq = body.find('=', k);
      if (eq == std::string::npos) break;
      std::string key = body.substr(k, eq - k);
      while (!key.empty() && std::isspace((unsigned char)key.back())) key.pop_back();
      size_t q = eq + 1;
      while (q < body.size() && std::isspace((unsigned char)body[q])) ++q;
      if (q >= body.size() || (body[q] != '"' && body[q] != '\'')) break;
      const size_t close = body.find(body[q], q + 1);
      if (close == std::string::npos)
        throw FileError(path, "unterminated attribute near byte " + std::to_string(i));
      e.attributes[key] = body.substr(q + 1, close - q - 1);
      k = close + 1;
    }
    tags.push_back(e);
    i = end + 1;
  }
  return tags;
}

}  // namespace

GuideSet ReadGuidesSvg(const std::string& path) {
  const std::vector<Element> tags = Tags(ReadWholeFile(path), path);
  GuideSet set;
  set.source = path;
  struct Frame {
    Affine transform;
    std::string layer;
  };
  std::vector<Frame> stack = {{Affine(1.0), ""}};
  std::vector<std::vector<glm::dvec2>> guide_lines, size_lines;
  for (const Element& e : tags) {
    if (e.closing) {
      if (stack.size() > 1 && (e.name == "g" || e.name == "svg" || e.name == "a")) stack.pop_back();
      continue;
    }
    auto attr = [&](const char* key) {
      auto it = e.attributes.find(key);
      return it == e.attributes.end() ? std::string() : it->second;
    };
    Frame frame = stack.back();
    if (!attr("transform").empty())
      frame.transform = frame.transform * ParseTransform(attr("transform"), path);
    if (e.name == "svg") {
      const std::vector<double> box = Numbers(attr("viewBox"));
      if (box.size() == 4)
        set.image_width = int(std::lround(box[2])), set.image_height = int(std::lround(box[3]));
    }
    if (e.name == "g" || e.name == "svg" || e.name == "a") {
      std::string label = attr("inkscape:label");
      if (label.empty()) label = attr("id");
      if (label == "guides" || label == "sizes") frame.layer = label;
      if (!e.self_closing) stack.push_back(frame);
      continue;
    }
    if (frame.layer.empty()) continue;
    std::vector<glm::dvec2> points;
    if (e.name == "line") {
      const auto n = [&](const char* k) {
        return Numbers(attr(k)).empty() ? 0.0 : Numbers(attr(k))[0];
      };
      points = {{n("x1"), n("y1")}, {n("x2"), n("y2")}};
    } else if (e.name == "polyline") {
      const std::vector<double> v = Numbers(attr("points"));
      for (size_t k = 0; k + 1 < v.size(); k += 2) points.emplace_back(v[k], v[k + 1]);
    } else if (e.name == "path") {
      try {
        points = PathPoints(attr("d"));
      } catch (const std::exception&) {
        throw FileError(path, "cannot read the path d=\"" + attr("d") + "\"");
      }
    } else {
      continue;
    }
    if (points.size() < 2)
      throw FileError(path,
                      "a " + e.name + " in layer '" + frame.layer + "' has fewer than 2 points");
    for (glm::dvec2& p : points) p = Apply(frame.transform, p);
    (frame.layer == "guides" ? guide_lines : size_lines).push_back({points.front(), points.back()});
  }
  for (const auto& line : guide_lines) set.guides.push_back({line[0], line[1]});
  if (size_lines.size() % 2 != 0) {
    throw FileError(path, "layer 'sizes' needs lines in pairs (object, then its shadow); it has " +
                              std::to_string(size_lines.size()));
  }
  for (size_t k = 0; k + 1 < size_lines.size(); k += 2) {
    set.sizes.push_back(
        {size_lines[k][0], size_lines[k][1], size_lines[k + 1][0], size_lines[k + 1][1]});
  }
  return set;
}

}  // namespace campelo
