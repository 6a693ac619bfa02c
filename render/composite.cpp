#include "render/composite.h"

#include <algorithm>

namespace campelo {

Image CompositeLines(const Image& geometry, const Image& normal_depth, const LineStyle& style) {
  Image lines(normal_depth.width, normal_depth.height, 1, 1.0f);
  const Image blurred = GaussianBlur(geometry, style.geometry_blur_px);
  for (size_t i = 0; i < lines.pixels.size(); ++i) {
    const float strength = std::clamp(style.geometry_weight * blurred.pixels[i] +
                                          style.normal_depth_weight * normal_depth.pixels[i], 0.0f, 1.0f);
    lines.pixels[i] = 1.0f - (1.0f - style.brightness_dark) * strength;
  }
  return lines;
}

Image DarkenByLines(const Image& shaded, const Image& lines, const LineStyle& style) {
  Image out = shaded;
  for (int y = 0; y < shaded.height; ++y) {
    for (int x = 0; x < shaded.width; ++x) {
      const float darkening = 1.0f - lines.At(x, y);  // 0 = no line
      const glm::vec3 factor = glm::vec3(1.0f) - darkening * style.ink_color;
      out.SetRgb(x, y, glm::clamp(shaded.Rgb(x, y) * factor, 0.0f, 1.0f));
    }
  }
  return out;
}

}  // namespace campelo
