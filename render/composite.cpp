#include "render/composite.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace campelo {

Image CompositeLines(const Image& geometry, const Image& normal_depth, const LineStyle& style) {
  Image lines(normal_depth.width, normal_depth.height, 1, 1.0f);
  const Image blurred = GaussianBlur(geometry, style.geometry_blur_px);
  for (size_t i = 0; i < lines.pixels.size(); ++i) {
    const float strength = std::clamp(style.geometry_weight * blurred.pixels[i] +
                                          style.normal_depth_weight * normal_depth.pixels[i],
                                      0.0f, 1.0f);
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

namespace {

float Hash(int x, int y) {
  uint32_t h = uint32_t(x) * 374761393u + uint32_t(y) * 668265263u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return float(h ^ (h >> 16)) / 4294967295.0f * 2.0f - 1.0f;
}

float ValueNoise(float x, float y) {
  const int ix = int(std::floor(x)), iy = int(std::floor(y));
  const float fx = x - ix, fy = y - iy;
  const float sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const float top = Hash(ix, iy) + sx * (Hash(ix + 1, iy) - Hash(ix, iy));
  const float bottom = Hash(ix, iy + 1) + sx * (Hash(ix + 1, iy + 1) - Hash(ix, iy + 1));
  return top + sy * (bottom - top);
}

}  // namespace

void ApplyPaperGrain(const PaperStyle& paper, float scale, Image* image) {
  if (paper.grain <= 0.0f) return;
  const float inv = 1.0f / std::max(paper.grain_scale_px * scale, 1e-3f);
  for (int y = 0; y < image->height; ++y) {
    for (int x = 0; x < image->width; ++x) {
      // Two octaves: fibres along x, and a finer tooth.
      const float n = 0.65f * ValueNoise(x * inv * 0.5f, y * inv * 1.5f) +
                      0.35f * ValueNoise(x * inv * 2.0f + 17.0f, y * inv * 2.0f);
      image->SetRgb(x, y, glm::clamp(image->Rgb(x, y) * (1.0f + paper.grain * n), 0.0f, 1.0f));
    }
  }
}

}  // namespace campelo
