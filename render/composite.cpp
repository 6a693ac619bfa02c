#include "render/composite.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace campelo {

void CompositeLines(const Image& geometry, const Image& normal_depth, const LineStyle& style,
                    Image* blurred, Image* scratch, Image* out) {
  GaussianBlur(geometry, style.geometry_blur_px, scratch, blurred);
  out->Resize(normal_depth.width, normal_depth.height, 1);
  const float* g = blurred->pixels.data();
  const float* nd = normal_depth.pixels.data();
  float* lines = out->pixels.data();
  const float range = 1.0f - style.brightness_dark;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, out->pixels.size(), 16384),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i < r.end(); ++i) {
                        const float strength = std::clamp(
                            style.geometry_weight * g[i] + style.normal_depth_weight * nd[i], 0.0f,
                            1.0f);
                        lines[i] = 1.0f - range * strength;
                      }
                    });
}

void DarkenByLines(const Image& shaded, const Image& lines, const Image& grain,
                   const LineStyle& style, Image* out) {
  out->Resize(shaded.width, shaded.height, 3);
  const bool has_grain = !grain.pixels.empty();
  tbb::parallel_for(0, shaded.height, [&](int y) {
    const float* src = &shaded.pixels[size_t(y) * shaded.width * 3];
    const float* line = &lines.pixels[size_t(y) * shaded.width];
    const float* tooth = has_grain ? &grain.pixels[size_t(y) * shaded.width] : nullptr;
    float* dst = &out->pixels[size_t(y) * shaded.width * 3];
    for (int x = 0; x < shaded.width; ++x) {
      const float darkening = 1.0f - line[x];  // 0 = no line
      const float g = has_grain ? tooth[x] : 1.0f;
      for (int c = 0; c < 3; ++c) {
        dst[3 * x + c] =
            std::clamp(src[3 * x + c] * (1.0f - darkening * style.ink_color[c]) * g, 0.0f, 1.0f);
      }
    }
  });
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

void MakePaperGrain(const PaperStyle& paper, float scale, int width, int height, Image* out) {
  if (paper.grain <= 0.0f) {
    *out = Image();
    return;
  }
  out->Resize(width, height, 1);
  const float inv = 1.0f / std::max(paper.grain_scale_px * scale, 1e-3f);
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      // Two octaves: fibres along x, and a finer tooth.
      const float n = 0.65f * ValueNoise(x * inv * 0.5f, y * inv * 1.5f) +
                      0.35f * ValueNoise(x * inv * 2.0f + 17.0f, y * inv * 2.0f);
      out->At(x, y) = 1.0f + paper.grain * n;
    }
  });
}

}  // namespace campelo
