// A stage of the frame (render/frame/renderer.cpp) for the media model: white heightening (paper
// §1.1.2: light is white gouache laid with the brush on the lit planes, as hatching and short
// touches), in the manner of Praun et al., "Real-time hatching" (SIGGRAPH 2001) — strokes whose
// density follows the tone and that are attached to the surface — with directions as in Hertzmann &
// Zorin, "Illustrating smooth surfaces" (SIGGRAPH 2000), and white highlight lines on thin bright
// ridges after Lee, Markosian, Lee & Hughes, "Line drawings via abstracted shading" (SIGGRAPH
// 2007).
//
// Seeds are samples of the mesh surface: face f holds area/spacing² candidate points at hashed
// barycentric coordinates, so an orbit or a zoom keeps the same points where they were (a
// zoom adds or drops candidates at the end of each face's list). A seed is drawn when it is
// visible and its hashed threshold lies under the heightening share there (density follows the
// light). From it a stroke is traced in the image along the direction field and its width
// tapered at both ends.
//
// The direction field is the tangent of the isophotes (the lines of equal N·L) in the image:
// strokes wrap around the lit form, along the ridge of a nose, around the ball of a cheek,
// concentric about a sphere's highlight, as heightening laid with the brush is; where the light
// is even (a plane) the hand's own hatching angle takes over. It is chosen over projected
// principal-curvature directions (Hertzmann & Zorin) because it comes from the G-buffer at the
// cost of one blur, is attached to the surface (the light is fixed to the world, so an orbit
// carries the isophotes with the model), and stays smooth on laser scans, whose per-vertex
// curvature directions are noisy at a million triangles; and over the cross-contour direction
// (the projected normal), which was tried and makes strokes radiate from the middle of every
// rounded form like spines.
#pragma once

#include <campelo/style.h>

#include <cstdint>
#include <vector>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/media/hatching.h"
#include "render/scene/mesh.h"
#include "render/sheet/stroke_raster.h"
#include "render/view/camera.h"

namespace campelo {

struct StrokeSeed {
  uint32_t face = 0, index = 0;  // the index-th candidate point of the face
  glm::vec2 pixel{0.0f};         // where it lies in the image
  float share = 0;               // the heightening share there
};

// The faces that may hold a candidate point for a seed and a density of points — those past
// their first draw; most faces of a scan hold under one point — in ascending order. They depend
// on neither the view nor the light, and those for a density hold those for any lower one, so
// frames keep them while the seed is unchanged and the density within [per_area / 2,
// per_area] (an orbit that reframes the model changes the spacing on the surface a little).
struct SeedCandidates {
  uint32_t seed = 0;
  float per_area = -1.0f;  // points per unit area they were found for: 1 / spacing_world²
  std::vector<uint32_t> faces;
};

// The visible, lit seeds, sorted by (face, index). share: H×W heightening share (ToneImage).
// spacing_world: the mean distance between candidate points on the surface, world units.
// candidates: when given, kept between calls (the mesh must be the same).
void HeighteningSeeds(const Mesh& mesh, const GBuffer& gbuffer, const Camera& camera,
                      const Image& share, const HeighteningStyle& style, uint32_t seed,
                      float spacing_world, std::vector<StrokeSeed>* out,
                      SeedCandidates* candidates = nullptr);

// One stroke per seed, traced along the direction field in both directions for half its length
// each, stopping where the light fades, the figure ends or the surface folds away.
// smooth_light: H×W×2, N·L blurred within the figure (BlurWithinFigure).
void TraceHeighteningStrokes(const std::vector<StrokeSeed>& seeds, const GBuffer& gbuffer,
                             const Camera& camera, const Image& share, const Image& smooth_light,
                             const HeighteningStyle& style, uint32_t seed, float scale,
                             std::vector<Stroke>* out);

// White lines on thin bright ridges of the light term: where the largest downward curvature of
// the smoothed N·L (BlurWithinFigure) is strong on a lit part of the figure. The line opacity
// 0..1 at pixel (x, y), 1 ≤ x < W − 1 and 1 ≤ y < H − 1 (LayHeightening takes it per pixel,
// without an image of its own).
float HighlightLineAt(const Image& smooth_light, const HeighteningStyle& style, float sigma_px,
                      int x, int y);

// The whole stage: seeds → strokes → coverage, with the smooth body and the highlight lines.
struct HeighteningInputs {
  const Mesh& mesh;
  const GBuffer& gbuffer;
  const Camera& camera;
  const Image& share;  // H×W the tone table's heightening share (ToneImage)
  const Image& light;  // H×W N·L
  const Style& style;
  float scale = 1;  // pixels per reference pixel (image height / lines.reference_height_px)
  // The view depth of the model's centre: the seed spacing is measured there, so it does not
  // change as the camera orbits.
  float reference_depth = 1;
  // H×W white hatching coverage (LayWhiteHatching), joined with the strokes; null or empty:
  // none.
  const Image* white_hatching = nullptr;
};
// The stage's scratch: the seeds of this frame, and two images for the smoothed light and its
// blur (any size; overwritten).
struct HeighteningScratch {
  std::vector<StrokeSeed>* seeds;
  Image* smooth_light;
  Image* spare;
};
// strokes: the strokes laid (image pixels). coverage: H×W white opacity 0..1. shaded: when
// given, the white laid over it as LayWhite(coverage, heightening.color, shaded) lays it, in the
// same pass. candidates: kept between frames (HeighteningSeeds).
struct HeighteningOutputs {
  std::vector<Stroke>* strokes;
  Image* coverage;
  Image* shaded = nullptr;
};
// The white hatching's strokes as a pen hatching of one or two sets (HatchingStyle), from the
// heightening keys; no restraint (white over white does not darken).
HatchingStyle WhiteHatchingStyle(const HeighteningStyle& style);
// out: H×W white coverage 0..1 of the hatch sets, laid where the heightening share is
// (share: ToneImage's). hatch_reference: the camera the hatch directions are given in; origin:
// the model's centre; pixel_world: the world size of a reference pixel at the reference depth;
// patches: the model's patches for heightening.hatch_patch_px (null: one set of planes).
// Empty (0×0) when heightening.hatch is 0.
void LayWhiteHatching(const GBuffer& gbuffer, const Camera& camera, const Image& share,
                      const Camera& hatch_reference, const glm::vec3& origin, float pixel_world,
                      const Style& style, float scale, const HatchPatches* patches, Image* out);

void LayHeightening(const HeighteningInputs& in, SeedCandidates* candidates,
                    const HeighteningScratch& scratch, const HeighteningOutputs& out);

}  // namespace campelo
