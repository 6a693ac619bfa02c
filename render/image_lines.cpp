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
  // Difference between two pixels: a covered/background pair is a full-strength depth jump.
  auto difference = [&](int xa, int ya, int xb, int yb) {
    xa = std::clamp(xa, 0, g.width - 1), xb = std::clamp(xb, 0, g.width - 1);
    ya = std::clamp(ya, 0, g.height - 1), yb = std::clamp(yb, 0, g.height - 1);
    const size_t a = g.Index(xa, ya), b = g.Index(xb, yb);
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
  const float threshold = style.threshold;
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      // The pixel's four corners: its 2×2 block, compared along both diagonals.
      const float raw =
          std::max(difference(x, y, x + step, y + step), difference(x + step, y, x, y + step));
      strength.At(x, y) = std::clamp((raw - threshold) / (1.0f - threshold), 0.0f, 1.0f);
    }
  });
}

}  // namespace campelo
