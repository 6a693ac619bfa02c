// The plain forms of the frame's stages (the pbrt-v4 habit of a SimplePathIntegrator beside the
// fast one): each is the direct statement of what a fast or fused stage computes, without its
// culling, blocking, vector lanes or fusion, and the fast stage is held to it bit for bit
// (tests/render/reference/). reference::RenderFrame (reference_frame.h) draws a whole frame
// with them, to bisect an artefact between the fast path and the definition.
//
//   plain form                     fast or fused form it defines
//   FilteredShadow (every tap)     campelo::FilteredShadow (eight-wide SSE2 taps, covered box)
//   FindFeatureEdges (every face)  FeatureEdgeFinder::Find (normal-cone culling of blocks)
//   LightImage after the G-buffer  RenderGBuffer(..., to_light, light) (one pass)
//   SoftenShadow, ToneImage,       ToneImage(SoftShadowField, CavityField) (one pass for three)
//     LayCavityWash
//   WashOverPaper after WorkWash   WorkWash(..., over_paper) (one pass)
//   LayWhite after LayHeightening  LayHeightening(..., shaded) (one pass)
//   DarkenLinesByHatching after    CompositeLines(..., hatching) (one pass)
//     CompositeLines
//   a G-buffer without its box     GBuffer::covered_box (stages skip what lies off the figure)
//
// The plain forms of the fused passes share their per-pixel rules with the fast ones and live
// beside them (render/media/, render/composite/); they are named here so that one header lists
// every plain form.
#pragma once

#include <campelo/style.h>

#include <vector>

#include "render/composite/composite.h"
#include "render/gbuffer/gbuffer.h"
#include "render/lines/object_lines.h"
#include "render/media/hatching.h"
#include "render/media/shadow_map.h"
#include "render/media/tone_table.h"
#include "render/media/wash.h"
#include "render/scene/mesh.h"
#include "render/view/camera.h"

namespace campelo::reference {

// The filtered failure map as §3.5 defines it: for each covered pixel, the share of the
// (2r + 1)² map texels around its projection, inside the map, that lie nearer the light than
// the receiver less its slope-scaled bias. H×W, 0 on the background.
void FilteredShadow(const GBuffer& gbuffer, const ShadowMap& map, const ShadowStyle& style,
                    std::vector<float>* shadow);

// Eq. 1 on every face and every edge: silhouettes (one face front, one back), then creases
// (faces meeting at more than lines.crease_angle_deg), in edge order; then borders.
std::vector<FeatureEdge> FindFeatureEdges(const Mesh& mesh, const Camera& camera,
                                          const LineStyle& style);

// The G-buffer with its covered box forgotten: every stage then works over the whole image.
GBuffer WithoutCoveredBox(const GBuffer& gbuffer);

using campelo::DarkenLinesByHatching;
using campelo::LayCavityWash;
using campelo::LayWhite;
using campelo::LightImage;
using campelo::SoftenShadow;
using campelo::WashOverPaper;

}  // namespace campelo::reference
