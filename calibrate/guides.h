// Light-direction guides (paper §3.4.1, Figs. 12–13): lines drawn from a shadow point to the
// part of the object that casts it, and pairs of an object part with the length of its shadow.
// Pixels, origin top-left, y down, as drawn over the scan.
#pragma once

#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace campelo {

struct Guide {
  glm::dvec2 shadow, object;  // pixels, y down
};

struct SizePair {
  glm::dvec2 object_a, object_b;  // the casting part
  glm::dvec2 shadow_a, shadow_b;  // its shadow
};

struct GuideSet {
  std::string source;
  int image_width = 0, image_height = 0;  // 0 when unknown
  std::vector<Guide> guides;
  std::vector<SizePair> sizes;
};

// .json, .csv or .svg (Inkscape layers "guides" and "sizes", transforms applied). Throws
// InputError naming the file: fewer than 2 guides, a zero-length line, NaN or inf coordinates.
GuideSet LoadGuides(const std::string& path);

// The checks LoadGuides applies, for sets built in code.
void ValidateGuides(const GuideSet& set);

GuideSet ReadGuidesSvg(const std::string& path);

}  // namespace campelo
