#include "render/media/tone_table.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/noise.h"

namespace campelo {
namespace {

// The wash's raw share in [0, 1] laid in `passes` graded layers: each layer adds 1/passes of
// the density over a soft step, so the tone falls in visible bands with soft edges, as washes
// laid one over another when the previous one has dried.
float GradedPasses(float raw, int passes) {
  if (passes <= 1) return raw;
  const float half_edge = 0.32f / float(passes);
  float sum = 0.0f;
  for (int k = 0; k < passes; ++k) {
    const float step = (float(k) + 0.5f) / float(passes);
    sum += Smoothstep(step - half_edge, step + half_edge, raw);
  }
  return sum / float(passes);
}

}  // namespace

ToneTable::ToneTable(const Style& style) : table_(size_t(kLightBins) * kShadowBins) {
  const WashStyle& w = style.wash;
  const HeighteningStyle& h = style.heightening;
  for (int j = 0; j < kShadowBins; ++j) {
    const float shadow = float(j) / float(kShadowBins - 1);
    for (int i = 0; i < kLightBins; ++i) {
      const float l = -1.0f + 2.0f * float(i) / float(kLightBins - 1);
      // Turned from the light: the wash grows over `softness` below `threshold`. In a cast
      // shadow a lit surface takes the cast-shadow density.
      const float own = Smoothstep(w.threshold, w.threshold - w.softness, l);
      const float cast = shadow * w.cast_shadow;
      ToneEntry& e = table_[size_t(j) * kLightBins + i];
      e.wash = w.depth * GradedPasses(std::max(own, cast), w.passes);
      // Facing the light and not shadowed: heightening over `softness` above `threshold`.
      e.heightening = Smoothstep(h.threshold, h.threshold + h.softness, l) * (1.0f - shadow);
      // The envelope: a ground wash everywhere the white is not laid, graded as a brush lays
      // it, from 0.7 of its depth where the white begins to all of it on the turned planes.
      if (w.envelope > 0.0f) {
        const float graded = 0.7f + 0.3f * Smoothstep(h.threshold, -0.5f, l);
        e.wash = std::max(e.wash, w.envelope * w.depth * graded * (1.0f - e.heightening));
      }
    }
  }
}

ToneEntry ToneTable::Lookup(float n_dot_l, float shadow) const {
  const float fx = std::clamp((n_dot_l + 1.0f) * 0.5f, 0.0f, 1.0f) * (kLightBins - 1);
  const float fy = std::clamp(shadow, 0.0f, 1.0f) * (kShadowBins - 1);
  const int x0 = std::min(int(fx), kLightBins - 2), y0 = std::min(int(fy), kShadowBins - 2);
  const float tx = fx - float(x0), ty = fy - float(y0);
  auto at = [&](int x, int y) { return table_[size_t(y) * kLightBins + x]; };
  const ToneEntry a = at(x0, y0), b = at(x0 + 1, y0), c = at(x0, y0 + 1), d = at(x0 + 1, y0 + 1);
  auto mix = [&](float p, float q, float r, float s) {
    return (p + tx * (q - p)) + ty * ((r + tx * (s - r)) - (p + tx * (q - p)));
  };
  return {mix(a.wash, b.wash, c.wash, d.wash),
          mix(a.heightening, b.heightening, c.heightening, d.heightening)};
}

void ToneImage(const GBuffer& g, const Image& light, const Image& shadow, const ToneTable& table,
               Image* wash, Image* heightening) {
  SoftShadowField sharp;
  sharp.sharp = &shadow;
  ToneImage(g, light, sharp, table, nullptr, wash, heightening);
}

void ToneImage(const GBuffer& g, const Image& light, const SoftShadowField& shadow,
               const ToneTable& table, const CavityField* cavity, Image* wash, Image* heightening) {
  wash->Resize(g.width, g.height, 1);
  heightening->Resize(g.width, g.height, 1);
  if (cavity && cavity->empty()) cavity = nullptr;
  // Beyond the figure's box every pixel is background: zero, written without reading it.
  const PixelRect box = g.CoveredBox();
  tbb::parallel_for(0, g.height, [&](int y) {
    int x0, x1;
    box.RowSpan(y, g.width, &x0, &x1);
    for (Image* out : {wash, heightening}) {
      float* row = &out->pixels[g.Index(0, y)];
      std::fill(row, row + x0, 0.0f);
      std::fill(row + x1, row + g.width, 0.0f);
    }
    for (int x = x0; x < x1; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) {
        wash->pixels[i] = heightening->pixels[i] = 0.0f;
        continue;
      }
      const ToneEntry e = table.Lookup(light.pixels[i], shadow.At(g, x, y));
      float d = e.wash;
      // The recesses' wash over the tone's: it takes a share c of the paper left.
      if (cavity) {
        const float c = cavity->At(g, x, y);
        if (c > 0.0f) d += (1.0f - d) * c;
      }
      wash->pixels[i] = d;
      heightening->pixels[i] = e.heightening;
    }
  });
}

void LightImage(const GBuffer& g, const glm::vec3& to_light, Image* light) {
  light->Resize(g.width, g.height, 1);
  const glm::vec3 l = glm::normalize(to_light);
  tbb::parallel_for(size_t(0), light->pixels.size(), [&](size_t i) {
    light->pixels[i] = g.prim[i] == kNoFace ? 0.0f : glm::dot(g.normal[i], l);
  });
}

}  // namespace campelo
