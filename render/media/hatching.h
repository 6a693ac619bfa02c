// A stage of the frame (render/frame/renderer.cpp) for the media model: pen hatching in the shade,
// the dark counterpart of the white heightening (paper §1.1: "over that colour the artist applies a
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

#include <campelo/style.h>

#include <algorithm>
#include <vector>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/media/hatch_patches.h"
#include "render/view/camera.h"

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
  // Sets that follow the form (hatch_patches.h): each patch's frame for the two layers; null:
  // one family of planes over the whole model.
  const HatchPatches* patches = nullptr;
  std::vector<PatchFrame> patch_layer, patch_cross;
  float seam_world = 0;  // how far a patch's strokes run past its edge, thinning out
  bool UsesPatches() const {
    return patches && !patches->Empty() && patch_layer.size() == patches->patches.size() &&
           patch_cross.size() == patches->patches.size();
  }
};
// The geometry of `style` in the frame of `reference`, about `origin`. pixel_world: the world size
// of one pixel at lines.reference_height_px, at the depth where spacing is measured (the model's
// centre, so the lines keep their place on the surface as the camera moves). patches: the
// model's patches for style.patch_px (HatchPatchCell), or null for one family of planes.
HatchGeometry MakeHatchGeometry(const HatchingStyle& style, const Camera& reference,
                                const glm::vec3& origin, float pixel_world,
                                const HatchPatches* patches = nullptr);
// The patches' cell side (world units) for `style`, 0 when it lays one family of planes:
// style.patch_px reference pixels, on a ladder of eighth-octave steps of world units, so that an
// orbit (whose pixel size at the model's centre wavers in its last bits) keeps its patches, and
// a zoom changes them only past a step (9%).
float HatchPatchCell(const HatchingStyle& style, float pixel_world);

// The restraint of paper §1.1 ("the areas that were darkest do not become darker … dark regions
// but not too dark"): with hatching.restraint r = 1 the ink takes no pixel below the tone of the
// full wash. Over wash density d a hatch of ink h composites (WashOverPaper, DarkenByLines) to
// (1 − d·a)(1 − h·k) of the paper's luma, with a the share of it the full wash absorbs and k the
// ink's share (lines.ink_color); that stays ≥ 1 − a while h ≤ (1 − (1 − a)/(1 − d·a))/k. r blends
// that bound with the composite's own floor (lines.brightness_dark).
struct HatchRestraint {
  float restraint = 0;  // hatching.restraint
  float floor = 0.4f;   // lines.brightness_dark: no ink beyond 1 − floor in any case
  float absorbed = 0;   // a
  float ink = 1;        // k
  // The most ink a stroke may lay over wash density d, 0 .. 1 − floor.
  float MaxInk(float d) const;
};
HatchRestraint HatchRestraintFor(const Style& style);

// out: H×W ink coverage 0..1 (hatching.opacity included); zero where the wash density is below
// hatching.threshold or hatching.density is 0. wash: H×W wash density. scale: pixels per
// reference pixel (image height / lines.reference_height_px). Each stroke's ink is capped by
// restraint.MaxInk of the wash under the stroke's middle, so it is one weight along its length,
// as a pen stroke is, rather than fading where the wash under it deepens.
void LayHatching(const GBuffer& gbuffer, const Camera& camera, const Image& wash,
                 const HatchGeometry& geometry, const HatchingStyle& style,
                 const HatchRestraint& restraint, float scale, uint32_t seed, Image* out);

// The lines' tone darkened by the hatching: lines × (1 − hatching), kept at or above `floor`
// (lines.brightness_dark, the darkest tone the composite may take).
void DarkenLinesByHatching(const Image& hatching, float floor, Image* lines);
// The same at one pixel: a line tone under a hatching ink.
inline float LineUnderHatching(float line, float hatch, float floor) {
  return hatch > 0.0f ? std::max(std::min(line, floor), line * (1.0f - hatch)) : line;
}

}  // namespace campelo
