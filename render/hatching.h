// Stage 3 of Renderer::Render for the media model: pen hatching in the shade, the dark
// counterpart of the white heightening (paper §1.1: "over that colour the artist applies a
// white or black ink"; the shade of the chiaroscuro drawings in ../shared/scans is laid as
// parallel pen or brush strokes over the wash, crossed in the deepest parts).
//
// The hatch lines are the surface's sections by a family of parallel planes fixed to the model
// (the planes' normal lies in the reference camera's image plane, hatching.angle_deg from its
// y axis): on a plane facing the eye they are straight parallel lines at the hand's angle; on a
// rounded form they curve around it, as the cross-contour hatching of Dürer's and Leonardo's
// studies do (the intersection lines of Deussen, Hamel, Raab, Schlechtweg & Strothotte, "An
// illustration technique using hardware-based intersections and skeletons", Graphics Interface
// 1999, with one family of parallel planes instead of planes along a skeleton). Each line
// is broken into strokes of hatching.length_px with hashed gaps and tapered ends, drawn where the
// wash is deep enough for the stroke's own hashed threshold, so the number of strokes follows the
// shade (a tonal art map, Praun et al., SIGGRAPH 2001, without its textures). Everything is a
// function of the surface point, the line's index and the seed, so an orbit carries the strokes
// with the model and a tile sees what the whole image sees.
//
// Written here rather than taken from a library: no Debian package draws strokes from a
// G-buffer; the per-pixel form (distance to the nearest section line over the screen gradient
// of the plane coordinate) is a few lines and needs no stroke tracing.
#pragma once

#include "core/image.h"
#include "render/camera.h"
#include "render/gbuffer.h"
#include "render/style.h"

namespace campelo {

// The two layers' world-space frames: `normal` is the planes' normal (the coordinate whose
// integer levels are the hatch lines), `along` the stroke direction on a plane facing the
// reference camera (the coordinate that splits a line into strokes).
struct HatchFrame {
  glm::vec3 normal{0.0f, 1.0f, 0.0f}, along{1.0f, 0.0f, 0.0f};
};
// reference: the camera the style's light and hatch directions are given in.
HatchFrame HatchFrameFor(float angle_deg, const Camera& reference);

struct HatchGeometry {
  HatchFrame layer, cross;
  glm::vec3 origin{0.0f};   // the model's centre (keeps the plane coordinates small)
  float spacing_world = 0;  // hatch line spacing on a plane at the reference depth, world units
  float period_world = 0;   // stroke + gap along a line, world units
};
// The geometry of `style` in the frame of `reference`, about `origin`. pixel_world: the world size
// of one pixel at lines.reference_height_px, at the depth where spacing is measured (the model's
// centre, so the lines keep their place on the surface as the camera moves).
HatchGeometry MakeHatchGeometry(const HatchingStyle& style, const Camera& reference,
                                const glm::vec3& origin, float pixel_world);

// out: H×W ink coverage 0..1 (hatching.opacity included); zero where the wash density is below
// hatching.threshold or hatching.density is 0. wash: H×W wash density. scale: pixels per
// reference pixel (image height / lines.reference_height_px).
void LayHatching(const GBuffer& gbuffer, const Camera& camera, const Image& wash,
                 const HatchGeometry& geometry, const HatchingStyle& style, float scale,
                 uint32_t seed, Image* out);

// The lines' tone darkened by the hatching: lines × (1 − hatching), kept at or above `floor`
// (lines.brightness_dark, the darkest tone the composite may take). With style.restraint r > 0 the
// floor rises where the wash is light, so a hatched pixel gets no darker than the full wash:
// (1 − d·a)(1 − (1 − L)·k) ≥ 1 − a, with d the wash density, a the share of the paper's luma the
// full wash absorbs, k the ink's share (lines.ink_color); r blends that floor with `floor`.
// wash: H×W density; may be empty (no restraint).
void DarkenLinesByHatching(const Image& hatching, const Image& wash, const Style& style,
                           Image* lines);

}  // namespace campelo
