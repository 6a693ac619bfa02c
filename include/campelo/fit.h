// campelo's public tier: a style fitted from a drawing scan (paper §3.3.1 lines, §3.4.1 light
// and tones) and the person's annotations on it, in memory. The result is a complete style (the
// contract with Render) and a report of how each part of it was measured.
#pragma once

#include <campelo/image.h>
#include <campelo/style.h>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace campelo {

// Light-direction guides (paper §3.4.1, Figs. 12–13): lines drawn from a shadow point to the
// part of the object that casts it, and pairs of an object part with the length of its shadow.
// Pixels, origin top-left, y down, as drawn over the scan.
struct Guide {
  glm::dvec2 shadow, object;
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

// A region of the scan a person marked for the tones.
struct ToneRegion {
  std::string label;                // paper, darkest, light or specular
  std::vector<glm::dvec2> polygon;  // pixels, y down (a rect becomes 4 corners)
};

struct FitRequest {
  std::string name = "scan";        // names the scan in messages and in the style's name
  Image line_mask;                  // one channel, the scan's size, > 0.5 = line; empty: extracted
  std::optional<GuideSet> guides;   // light guides; none: the base preset's light
  std::vector<ToneRegion> regions;  // tone regions; none: estimated from the scan
  std::string base_preset = "campelo";
};

struct FitResult {
  Style style;
  // lines, tones, media (and light with guides): every measurement behind the style, as
  // `campelo calibrate fit` writes it to result.json.
  nlohmann::json report;
};

// scan: RGB (or grey) in [0, 1]. Throws InputError for unusable input (too few guides, a mask of
// the wrong size, a scan too small).
FitResult FitStyle(const Image& scan, const FitRequest& request = {});

}  // namespace campelo
