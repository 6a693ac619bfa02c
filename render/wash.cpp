#include "render/wash.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/noise.h"
#include "render/paper_texture.h"

namespace campelo {

void SoftenShadow(const GBuffer& g, float sigma_px, Image* shadow, Image* a, Image* b) {
  if (sigma_px < 0.3f) return;
  // One blur of (shadow × coverage, coverage): their ratio is the figure's own average.
  a->Resize(g.width, g.height, 2);
  for (size_t i = 0; i < shadow->pixels.size(); ++i) {
    a->pixels[2 * i] = shadow->pixels[i] * g.coverage[i];
    a->pixels[2 * i + 1] = g.coverage[i];
  }
  GaussianBlur(*a, sigma_px, b, a);  // in place: the first pass reads all before the second
  for (size_t i = 0; i < shadow->pixels.size(); ++i) {
    if (g.prim[i] == kNoFace) continue;
    shadow->pixels[i] =
        std::clamp(a->pixels[2 * i] / std::max(a->pixels[2 * i + 1], 1e-3f), 0.0f, 1.0f);
  }
}

void WorkWash(const GBuffer& g, const Style& style, float scale, Image* density, Image* a,
              Image* b) {
  const WashStyle& w = style.wash;
  const PaperStyle& p = style.paper;
  // The inner edge of each pass: where the density exceeds its neighbourhood's.
  const bool edges = w.edge_darkening > 0;
  if (edges) GaussianBlur(*density, std::max(2.0f * scale, 0.7f), b, a);
  const float variation_inv = 1.0f / std::max(60.0f * scale, 1e-3f);
  const float grain_inv = 1.0f / std::max(p.grain_scale_px * scale, 1e-3f);
  const uint32_t seed = uint32_t(p.seed);
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      float d = density->pixels[i];
      if (g.prim[i] == kNoFace || d <= 0.0f) continue;
      if (edges) d += 2.0f * w.edge_darkening * std::max(d - a->pixels[i], 0.0f);
      if (w.pigment_variation > 0) {
        const float n = 0.7f * ValueNoise(x * variation_inv, y * variation_inv, seed + 811) +
                        0.3f * ValueNoise(3 * x * variation_inv, 3 * y * variation_inv, seed + 812);
        d *= 1.0f + w.pigment_variation * n;
      }
      // More pigment in the tooth's valleys (where the sheet's texture is darker).
      if (w.granulation > 0)
        d *= 1.0f - w.granulation * PaperTooth(float(x), float(y), grain_inv, seed);
      density->pixels[i] = std::clamp(d, 0.0f, 1.0f);
    }
  });
}

void WashOverPaper(const GBuffer& g, const Image& density, const Style& style, Image* out) {
  out->Resize(g.width, g.height, 3);
  const glm::vec3 absorb = glm::vec3(1.0f) - style.wash.color;
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) {
        out->SetRgb(x, y, style.paper.background);
        continue;
      }
      out->SetRgb(x, y, style.paper.color * (glm::vec3(1.0f) - density.pixels[i] * absorb));
    }
  });
}

}  // namespace campelo
