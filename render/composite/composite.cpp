#include "render/composite/composite.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "render/media/hatching.h"

namespace campelo {

void CompositeLines(const Image& geometry, const Image& normal_depth, const LineStyle& style,
                    Image* blurred, Image* scratch, Image* out, const Image* hatching) {
  GaussianBlur(geometry, style.geometry_blur_px, scratch, blurred);
  out->Resize(normal_depth.width, normal_depth.height, 1);
  const float* g = blurred->pixels.data();
  const float* nd = normal_depth.pixels.data();
  float* lines = out->pixels.data();
  const float range = 1.0f - style.brightness_dark;
  auto compose = [&](auto under_hatching) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, out->pixels.size(), 16384),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t i = r.begin(); i < r.end(); ++i) {
                          const float strength = std::clamp(
                              style.geometry_weight * g[i] + style.normal_depth_weight * nd[i],
                              0.0f, 1.0f);
                          lines[i] = under_hatching(1.0f - range * strength, i);
                        }
                      });
  };
  if (hatching) {
    const float* hatch = hatching->pixels.data();
    compose([&](float line, size_t i) {
      return LineUnderHatching(line, hatch[i], style.brightness_dark);
    });
  } else {
    compose([](float line, size_t) { return line; });
  }
}

void LayWhite(const Image& coverage, const glm::vec3& color, Image* shaded) {
  tbb::parallel_for(0, shaded->height, [&](int y) {
    for (int x = 0; x < shaded->width; ++x) {
      const float a = coverage.At(x, y);
      if (a > 0.0f) shaded->SetRgb(x, y, glm::mix(shaded->Rgb(x, y), color, a));
    }
  });
}

void DarkenByLines(const Image& shaded, const Image& lines, const Image& paper,
                   const LineStyle& style, Image* out) {
  out->Resize(shaded.width, shaded.height, 3);
  const bool has_paper = !paper.pixels.empty();
  tbb::parallel_for(0, shaded.height, [&](int y) {
    const float* src = &shaded.pixels[size_t(y) * shaded.width * 3];
    const float* line = &lines.pixels[size_t(y) * shaded.width];
    const int paper_channels = has_paper ? paper.channels : 0;  // 1: untinted, 3: foxed
    const float* sheet =
        has_paper ? &paper.pixels[size_t(y) * shaded.width * paper_channels] : nullptr;
    float* dst = &out->pixels[size_t(y) * shaded.width * 3];
    // One loop per shape of the sheet's texture, so that none tests the shape per channel.
    auto darken = [&](auto tooth_of) {
      for (int x = 0; x < shaded.width; ++x) {
        const float darkening = 1.0f - line[x];  // 0 = no line
        for (int c = 0; c < 3; ++c)
          dst[3 * x + c] =
              std::clamp(src[3 * x + c] * (1.0f - darkening * style.ink_color[c]) * tooth_of(x, c),
                         0.0f, 1.0f);
      }
    };
    if (paper_channels == 1)
      darken([&](int x, int) { return sheet[x]; });
    else if (paper_channels == 3)
      darken([&](int x, int c) { return sheet[3 * x + c]; });
    else
      darken([](int, int) { return 1.0f; });
  });
}

}  // namespace campelo
