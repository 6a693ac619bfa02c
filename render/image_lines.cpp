#include "render/image_lines.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace campelo {

Image NormalDepthLines(const GBuffer& g, const Camera& camera, float model_size,
                       const LineStyle& style, int step) {
  Image strength(g.width, g.height, 1, 0.0f);
  const float inv_size = 1.0f / std::max(model_size, 1e-12f);
  const float diagonal = 1.41421356f * float(step);
  // Difference between two pixels: a covered/background pair is a full-strength depth jump.
  auto difference = [&](int xa, int ya, int xb, int yb) {
    xa = std::clamp(xa, 0, g.width - 1), xb = std::clamp(xb, 0, g.width - 1);
    ya = std::clamp(ya, 0, g.height - 1), yb = std::clamp(yb, 0, g.height - 1);
    const size_t a = g.Index(xa, ya), b = g.Index(xb, yb);
    const bool ca = g.prim[a] != kNoFace, cb = g.prim[b] != kNoFace;
    if (!ca && !cb) return 0.0f;
    if (ca != cb) return 1e6f;
    // tan θ of each surface to its view ray, from the shading normal.
    auto tan_view = [&](size_t i) {
      const glm::vec3 view =
          camera.IsOrtho() ? camera.Forward() : glm::normalize(g.position[i] - camera.eye);
      const float c = std::clamp(std::abs(glm::dot(g.normal[i], view)), 1e-3f, 1.0f);
      return std::sqrt(1.0f - c * c) / c;
    };
    const float footprint = diagonal * camera.PixelWorldSize(0.5f * (g.depth[a] + g.depth[b]));
    const float explained =
        style.depth_slope_compensation * footprint * std::min(tan_view(a), tan_view(b));
    const float depth = std::max(0.0f, std::abs(g.depth[a] - g.depth[b]) - explained) * inv_size;
    const float normal = 1.0f - glm::dot(g.normal[a], g.normal[b]);
    return style.depth_gain * depth + style.normal_gain * normal;
  };
  const float threshold = style.threshold;
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      // The pixel's four corners: its 2×2 block, compared along both diagonals.
      const float raw =
          std::max(difference(x, y, x + step, y + step), difference(x + step, y, x, y + step));
      strength.At(x, y) = std::clamp((raw - threshold) / (1.0f - threshold), 0.0f, 1.0f);
    }
  });
  return strength;
}

}  // namespace campelo
