#include "render/lines/suggestive_contours.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

namespace campelo {

void SuggestiveContours(const GBuffer& g, const Camera& camera, const LineStyle& style, float scale,
                        Image* strength, Image* a, Image* b) {
  if (!style.suggestive) return;
  const int W = g.width, H = g.height;
  const CameraFrame frame = camera.Frame();
  // n·v per pixel, toward the eye (perspective) or along the view axis (orthographic).
  Image& nv = *b;
  nv.Resize(W, H, 1);
  tbb::parallel_for(0, H, [&](int y) {
    for (int x = 0; x < W; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) {
        nv.pixels[i] = 0.0f;
        continue;
      }
      const glm::vec3 to_eye =
          frame.ortho ? -frame.forward : glm::normalize(camera.eye - g.Position(x, y));
      nv.pixels[i] = glm::dot(g.normal[i], to_eye);
    }
  });
  // Smoothed within the figure, so the background's zero does not make a valley at the rim.
  BlurWithinFigure(g, nv, std::max(1.0f * scale, 0.7f), a, b);  // b (n·v) is read first
  const int step = std::max(1, int(std::lround(scale)));
  const float reach = std::max(float(step), style.suggestive_radius_px * scale);
  const float depth_min = style.suggestive_threshold;
  auto smooth = [&](float x, float y) { return a->Bilinear(x, y, 0); };
  // The smoothed n·v at an integer pixel, clamped to the image as Bilinear clamps: bit for bit
  // Bilinear there (its far corners weigh 0), without its weights.
  const float* sm = a->pixels.data();
  auto at = [&](int x, int y) {
    x = std::clamp(x, 0, W - 1), y = std::clamp(y, 0, H - 1);
    return sm[2 * g.Index(x, y)];
  };
  auto inside = [&](float fx, float fy) {
    const int x = int(std::lround(fx)), y = int(std::lround(fy));
    return x >= 0 && y >= 0 && x < W && y < H && g.prim[g.Index(x, y)] != kNoFace &&
           a->pixels[2 * g.Index(x, y) + 1] > 0.99f;
  };
  // Only the figure's pixels can hold a line: its box is walked, not the image.
  const PixelRect box = g.CoveredBox();
  tbb::parallel_for(box.y0, box.y1, [&](int y) {
    for (int x = box.x0; x < box.x1; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace || !(sm[2 * i + 1] > 0.99f)) continue;  // inside(x, y)
      const float c = sm[2 * i];
      if (c < 0.05f) continue;  // a contour, or turned away: the other families' lines
      const float fx = float(x), fy = float(y), s = float(step);
      // The direction across the valley: the Hessian's larger eigenvector.
      const float dxx = at(x + step, y) - 2 * c + at(x - step, y),
                  dyy = at(x, y + step) - 2 * c + at(x, y - step),
                  dxy = 0.25f * (at(x + step, y + step) - at(x + step, y - step) -
                                 at(x - step, y + step) + at(x - step, y - step));
      const float across =
          0.5f * (dxx + dyy) + std::sqrt(0.25f * (dxx - dyy) * (dxx - dyy) + dxy * dxy);
      if (across <= 0.0f) continue;
      glm::vec2 e = std::abs(dxy) > 1e-12f ? glm::vec2(across - dyy, dxy)
                                           : (dxx >= dyy ? glm::vec2(1, 0) : glm::vec2(0, 1));
      e = glm::normalize(e);
      // The valley's floor (no lower neighbour across it), and its depth at the given reach on
      // both sides (DeCarlo et al.'s intensity test, along the one direction that matters).
      if (!(c <= smooth(fx + s * e.x, fy + s * e.y) && c < smooth(fx - s * e.x, fy - s * e.y)))
        continue;
      const glm::vec2 r = reach * e;
      if (!inside(fx + r.x, fy + r.y) || !inside(fx - r.x, fy - r.y)) continue;
      const float depth = 0.5f * (smooth(fx + r.x, fy + r.y) + smooth(fx - r.x, fy - r.y)) - c;
      if (depth <= depth_min) continue;
      const float v = std::min(1.0f, (depth - depth_min) / depth_min);
      strength->pixels[i] = std::max(strength->pixels[i], v);
    }
  });
}

}  // namespace campelo
