// A stage of the frame (render/frame/renderer.cpp) for the media model: the tone table, in the
// manner of X-Toon (Barla, Thollot & Markosian, NPAR 2006) — a 2-D table indexed by the light term
// N·L and the cast shadow that gives each pixel its share of each medium of a drawing on toned
// paper (paper §1.1.2): wash below the paper's tone, bare paper in the middle values, white
// heightening above. The table replaces the §3.4 ambient floor: tones are graded, and the wash
// is laid in `wash.passes` layers, each with a soft edge of its own.
#pragma once

#include <campelo/style.h>

#include <vector>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/media/wash.h"

namespace campelo {

struct ToneEntry {
  float wash = 0;         // wash density, 0 none .. wash.depth
  float heightening = 0;  // share of full heightening, 0 none .. 1
};

class ToneTable {
 public:
  static constexpr int kLightBins = 129;  // N·L from -1 to 1
  static constexpr int kShadowBins = 17;  // cast shadow from 0 (lit) to 1

  explicit ToneTable(const Style& style);
  // Bilinear lookup. n_dot_l in [-1, 1], shadow in [0, 1] (clamped).
  ToneEntry Lookup(float n_dot_l, float shadow) const;

 private:
  std::vector<ToneEntry> table_;  // kShadowBins rows of kLightBins
};

// The media's shares per pixel. light: H×W N·L (LightImage); shadow: H×W cast-shadow share
// (already softened). wash, heightening: H×W, zero on the background.
void ToneImage(const GBuffer& gbuffer, const Image& light, const Image& shadow,
               const ToneTable& table, Image* wash, Image* heightening);
// The same from the softened shadow as it is made, with the cavity's wash (when given) laid over
// the tone's in the same pass: as SoftenShadow, ToneImage and LayCavityWash one after another.
void ToneImage(const GBuffer& gbuffer, const Image& light, const SoftShadowField& shadow,
               const ToneTable& table, const CavityField* cavity, Image* wash, Image* heightening);

// N·L per pixel (H×W), zero on the background: the light of the pen strokes and of the media.
void LightImage(const GBuffer& gbuffer, const glm::vec3& to_light, Image* light);

}  // namespace campelo
