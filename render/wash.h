// Stage 3 of Renderer::Render for the media model: the bistre wash (paper §1.1.2: "a
// transparent warm wash laid over the toned paper"). The tone table's density is worked as
// watercolour is in Bousseau et al., "Interactive watercolor rendering with temporal
// coherence and abstraction" (NPAR 2006) and Montesdeoca et al., "Art-directed watercolor
// stylization of 3D animations" (2017): pigment gathers at the inner edge of each pass (edge
// darkening), varies at low frequency (pigment variation) and settles in the paper's tooth
// (granulation); then the pigment is multiplied over the paper, a subtractive transparent layer.
#pragma once

#include "core/image.h"
#include "render/gbuffer.h"
#include "render/style.h"

namespace campelo {

// Softens the cast-shadow edges: a Gaussian blur of sigma_px restricted to the figure
// (normalised by the blurred coverage, so the background does not lighten the rim).
// shadow: H×W in [0, 1], in place. scratch: reused buffers.
void SoftenShadow(const GBuffer& gbuffer, float sigma_px, Image* shadow, Image* scratch_a,
                  Image* scratch_b);

// density: H×W from ToneImage, in place: edge darkening, pigment variation, granulation.
// scale: image height over lines.reference_height_px. The noises are fixed to the sheet (as the
// paper's texture is) and seeded by paper.seed.
void WorkWash(const GBuffer& gbuffer, const Style& style, float scale, Image* density,
              Image* scratch_a, Image* scratch_b);

// out: H×W×3, paper.color × (1 − density × (1 − wash.color)) on the figure, paper.background
// elsewhere.
void WashOverPaper(const GBuffer& gbuffer, const Image& density, const Style& style, Image* out);

}  // namespace campelo
