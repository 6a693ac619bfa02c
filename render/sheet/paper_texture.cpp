#include "render/sheet/paper_texture.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/noise.h"

namespace campelo {
namespace {

// The brown of foxing, as the factor a fully foxed pixel is multiplied by.
constexpr float kFoxing[3] = {0.80f, 0.66f, 0.50f};

}  // namespace

glm::vec3 AgedSheetColor(const PaperStyle& p) {
  return glm::mix(p.color, kAgedSheet, std::clamp(p.age, 0.0f, 1.0f));
}

Style WithAgedSheet(const Style& style) {
  Style aged = style;
  const float age = std::clamp(style.paper.age, 0.0f, 1.0f);
  aged.paper.color = glm::mix(style.paper.color, kAgedSheet, age);
  aged.paper.background = glm::mix(style.paper.background, kAgedSheet, age);
  aged.paper.age = 0.0f;
  return aged;
}

bool HasPaperTexture(const PaperStyle& p) {
  return p.grain > 0 || p.mottle > 0 || p.edge_darkening > 0 || p.foxing > 0;
}

void MakePaperTexture(const PaperStyle& p, float scale, int width, int height,
                      const SheetWindow& window, Image* out) {
  if (!HasPaperTexture(p)) {
    *out = Image();
    return;
  }
  // Foxing is the one term with a colour; without it the factor is the same in every channel.
  const int channels = p.foxing > 0 ? 3 : 1;
  out->Resize(width, height, channels);
  const uint32_t seed = uint32_t(p.seed);
  const float grain_inv = 1.0f / std::max(p.grain_scale_px * scale, 1e-3f);
  const float mottle_inv = 1.0f / std::max(p.mottle_scale_px * scale, 1e-3f);
  // Foxing: at most one spot per cell, of radius 1–4 % of the cell... in pixels at the
  // reference height: cells of 48 px, spots of 2–9 px, present with the probability that makes
  // their expected area the asked share of the sheet.
  const float cell = 48.0f * scale;
  const float mean_spot_area = float(M_PI) * 30.0f * scale * scale;  // E[r²] for r in 2..9
  const float spot_probability = std::min(1.0f, p.foxing * cell * cell / mean_spot_area);
  const int sheet_w = window.sheet_width > 0 ? window.sheet_width : width;
  const int sheet_h = window.sheet_height > 0 ? window.sheet_height : height;
  tbb::parallel_for(0, height, [&](int row) {
    for (int column = 0; column < width; ++column) {
      const int x = column + window.x, y = row + window.y;  // on the sheet
      float f = 1.0f;
      if (p.grain > 0) {
        f *= 1.0f + p.grain * PaperTooth(float(x), float(y), grain_inv, seed, p.fibre);
      }
      if (p.mottle > 0) {
        const float u = x * mottle_inv, v = y * mottle_inv;
        const float n = 0.6f * ValueNoise(u, v, seed + 101) +
                        0.3f * ValueNoise(2 * u + 5.3f, 2 * v, seed + 202) +
                        0.1f * ValueNoise(4 * u, 4 * v + 9.1f, seed + 303);
        f *= 1.0f + p.mottle * n;
      }
      if (p.edge_darkening > 0) {
        const float du = (x + 0.5f) / sheet_w - 0.5f, dv = (y + 0.5f) / sheet_h - 0.5f;
        const float r = std::sqrt(du * du + dv * dv) / 0.7071f;  // 1 at the corners
        f *= 1.0f - p.edge_darkening * Smoothstep(0.45f, 1.0f, r);
      }
      float fox = 0.0f;
      if (p.foxing > 0) {
        const int cx = int(std::floor(x / cell)), cy = int(std::floor(y / cell));
        for (int j = cy - 1; j <= cy + 1; ++j)
          for (int i = cx - 1; i <= cx + 1; ++i) {
            if (0.5f * (LatticeHash(i, j, seed + 404) + 1.0f) > spot_probability) continue;
            const float sx = (i + 0.5f + 0.4f * LatticeHash(i, j, seed + 505)) * cell,
                        sy = (j + 0.5f + 0.4f * LatticeHash(i, j, seed + 606)) * cell;
            const float radius = (5.5f + 3.5f * LatticeHash(i, j, seed + 707)) * scale;
            const float d = std::hypot(x - sx, y - sy) / std::max(radius, 0.5f);
            fox = std::max(fox, 1.0f - Smoothstep(0.5f, 1.0f, d));
          }
      }
      float* dst = &out->pixels[(size_t(row) * width + column) * channels];
      if (channels == 1) {
        dst[0] = f;
      } else {
        for (int c = 0; c < 3; ++c) dst[c] = f * (1.0f + fox * (kFoxing[c] - 1.0f));
      }
    }
  });
}

}  // namespace campelo
