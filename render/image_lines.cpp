#include "render/image_lines.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace campelo {

Image NormalDepthLines(const GBuffer& g, const Camera& camera, float model_size,
                       const LineStyle& style, int step) {
  Image strength;
  NormalDepthLines(g, camera, model_size, style, step, &strength);
  return strength;
}

void NormalDepthLines(const GBuffer& g, const Camera& camera, float model_size,
                      const LineStyle& style, int step, Image* out) {
  Image& strength = *out;
  strength.Resize(g.width, g.height, 1);
  const float inv_size = 1.0f / std::max(model_size, 1e-12f);
  const float diagonal = 1.41421356f * float(step);
  const CameraFrame frame = camera.Frame();
  // Difference between two pixels (indices): a covered/background pair is a full-strength
  // depth jump.
  auto difference_at = [&](size_t a, size_t b) {
    const bool ca = g.prim[a] != kNoFace, cb = g.prim[b] != kNoFace;
    if (!ca && !cb) return 0.0f;
    if (ca != cb) return 1e6f;
    const float normal = 1.0f - glm::dot(g.normal[a], g.normal[b]);
    const float raw_depth = std::abs(g.depth[a] - g.depth[b]) * inv_size;
    // Compensation only lowers the value: below the threshold already, it cannot matter.
    if (style.depth_gain * raw_depth + style.normal_gain * normal <= style.threshold) {
      return style.depth_gain * raw_depth + style.normal_gain * normal;
    }
    // tan θ of each surface to its view ray, from the shading normal.
    auto tan_view = [&](size_t i) {
      const glm::vec3 view =
          frame.ortho ? frame.forward : glm::normalize(g.Position(i) - frame.eye);
      const float c = std::clamp(std::abs(glm::dot(g.normal[i], view)), 1e-3f, 1.0f);
      return std::sqrt(1.0f - c * c) / c;
    };
    const float footprint = diagonal * frame.PixelWorldSize(0.5f * (g.depth[a] + g.depth[b]));
    const float explained =
        style.depth_slope_compensation * footprint * std::min(tan_view(a), tan_view(b));
    const float depth = std::max(0.0f, std::abs(g.depth[a] - g.depth[b]) - explained) * inv_size;
    return style.depth_gain * depth + style.normal_gain * normal;
  };
  // At the image's last rows and columns the far corners are clamped to it.
  auto difference = [&](int xa, int ya, int xb, int yb) {
    xa = std::clamp(xa, 0, g.width - 1), xb = std::clamp(xb, 0, g.width - 1);
    ya = std::clamp(ya, 0, g.height - 1), yb = std::clamp(yb, 0, g.height - 1);
    return difference_at(g.Index(xa, ya), g.Index(xb, yb));
  };
  const float threshold = style.threshold;
  auto strength_of = [&](float raw) {
    return std::clamp((raw - threshold) / (1.0f - threshold), 0.0f, 1.0f);
  };
  const size_t down = size_t(step) * size_t(g.width);
  tbb::parallel_for(0, g.height, [&](int y) {
    const bool inner_row = y + step < g.height;
    const int inner_end = inner_row ? std::max(0, g.width - step) : 0;
    float* row = &strength.pixels[size_t(y) * g.width];
    // The pixel's four corners: its block of step × step, compared along both diagonals.
    for (int x = 0; x < inner_end; ++x) {
      const size_t i = g.Index(x, y);
      row[x] = strength_of(
          std::max(difference_at(i, i + down + step), difference_at(i + step, i + down)));
    }
    for (int x = inner_end; x < g.width; ++x) {
      row[x] = strength_of(
          std::max(difference(x, y, x + step, y + step), difference(x + step, y, x, y + step)));
    }
  });
}

}  // namespace campelo
