#include "render/lines/image_lines.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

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
  // tan θ of a pixel's surface to its view ray, from the shading normal.
  auto tan_view = [&](int x, int y, size_t i) {
    const glm::vec3 view =
        frame.ortho ? frame.forward : glm::normalize(g.Position(x, y) - frame.eye);
    const float c = std::clamp(std::abs(glm::dot(g.normal[i], view)), 1e-3f, 1.0f);
    return std::sqrt(1.0f - c * c) / c;
  };
  const float threshold = style.threshold;
  auto strength_of = [&](float raw) {
    return std::clamp((raw - threshold) / (1.0f - threshold), 0.0f, 1.0f);
  };
  const size_t down = size_t(step) * size_t(g.width);
  // A block whose four corners lie off the figure's box compares background with background:
  // the pixels up to `step` before the box and within it are the only ones to compute.
  const PixelRect box = g.CoveredBox();
  const int reach_x0 = std::max(0, box.x0 - step), reach_y0 = std::max(0, box.y0 - step);
  const PixelRect reach = box.Empty() ? PixelRect{} : PixelRect{reach_x0, reach_y0, box.x1, box.y1};
  const float nothing = strength_of(0.0f);
  // Bands of rows in parallel. On a curved surface about half the pixel pairs exceed the
  // threshold on their raw depth and then need both pixels' tan θ: a branch on it mispredicts
  // as often as not, so tan θ is made up front for the band (rows y0 .. y1 + step, each pixel a
  // corner of four blocks) and both values are formed without a branch.
  tbb::parallel_for(
      tbb::blocked_range<int>(0, g.height, 16), [&](const tbb::blocked_range<int>& rows) {
        const int y0 = rows.begin(), band_rows = std::min(g.height, rows.end() + step) - y0;
        const size_t base = g.Index(0, y0), band_size = size_t(band_rows) * g.width;
        // Read only at covered pixels, which all lie in the box and are all written: the rest
        // is left unset rather than zero-filled.
        const std::unique_ptr<float[]> tan_of(new float[band_size]);
        for (int y = std::max(y0, box.y0); y < std::min(y0 + band_rows, box.y1); ++y)
          for (int x = box.x0; x < box.x1; ++x) {
            const size_t i = g.Index(x, y);
            if (g.prim[i] != kNoFace) tan_of[i - base] = tan_view(x, y, i);
          }
        // Difference between two pixels (indices): a covered/background pair is a
        // full-strength depth jump.
        auto difference_at = [&](size_t a, size_t b) {
          const bool ca = g.prim[a] != kNoFace, cb = g.prim[b] != kNoFace;
          if (!ca && !cb) return 0.0f;
          if (ca != cb) return 1e6f;
          const float normal = 1.0f - glm::dot(g.normal[a], g.normal[b]);
          const float depth_step = std::abs(g.depth[a] - g.depth[b]);
          const float plain =
              style.depth_gain * (depth_step * inv_size) + style.normal_gain * normal;
          // Compensation only lowers the value: below the threshold already, it cannot matter.
          const float footprint = diagonal * frame.PixelWorldSize(0.5f * (g.depth[a] + g.depth[b]));
          const float explained = style.depth_slope_compensation * footprint *
                                  std::min(tan_of[a - base], tan_of[b - base]);
          const float depth = std::max(0.0f, depth_step - explained) * inv_size;
          const float compensated = style.depth_gain * depth + style.normal_gain * normal;
          return plain <= style.threshold ? plain : compensated;
        };
        // At the image's last rows and columns the far corners are clamped to it.
        auto difference = [&](int xa, int ya, int xb, int yb) {
          xa = std::clamp(xa, 0, g.width - 1), xb = std::clamp(xb, 0, g.width - 1);
          ya = std::clamp(ya, 0, g.height - 1), yb = std::clamp(yb, 0, g.height - 1);
          return difference_at(g.Index(xa, ya), g.Index(xb, yb));
        };
        for (int y = rows.begin(); y < rows.end(); ++y) {
          float* row = &strength.pixels[size_t(y) * g.width];
          if (y < reach.y0 || y >= reach.y1) {
            std::fill_n(row, g.width, nothing);
            continue;
          }
          const bool inner_row = y + step < g.height;
          const int inner_end = inner_row ? std::max(0, g.width - step) : 0;
          std::fill_n(row, reach.x0, nothing);
          // The pixel's four corners: its block of step × step, compared along both diagonals.
          for (int x = reach.x0; x < std::min(inner_end, reach.x1); ++x) {
            const size_t i = g.Index(x, y);
            row[x] = strength_of(
                std::max(difference_at(i, i + down + step), difference_at(i + step, i + down)));
          }
          for (int x = std::max(inner_end, reach.x0); x < reach.x1; ++x) {
            row[x] = strength_of(std::max(difference(x, y, x + step, y + step),
                                          difference(x + step, y, x, y + step)));
          }
          std::fill(row + reach.x1, row + g.width, nothing);
        }
      });
}

}  // namespace campelo
