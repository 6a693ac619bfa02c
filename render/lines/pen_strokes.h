// A stage of the frame (render/frame/renderer.cpp): pen strokes from the visible object-space lines
// (§3.3 lines, §5's "reduce or control the quantity of lines in a region … avoid the removal of
// visually important lines, such as the exterior contour lines"), in the manner of Freestyle's
// chains and stroke shaders (Grabli et al., "Programmable rendering of line drawing from 3D
// scenes", TOG 2010): the visible segments chained, the chains split into strokes (sharp turns,
// lines lost in the light, a jittered maximum length), each stroke given a width along its length —
// tapering at both ends, heavier on the shade side and thinning to nothing in strong light (after
// Goodwin et al., "Isophote distance", NPAR 2007) — and a small waver fixed to the surface; then,
// where lines crowd, the short interior strokes dropped and the rest thinned (after Grabli, Durand
// & Sillion, "Density measure for line-drawing simplification", PG 2004); silhouettes and borders
// are never dropped.
#pragma once

#include <campelo/style.h>

#include <vector>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/lines/object_lines.h"
#include "render/sheet/stroke_raster.h"
#include "render/view/camera.h"

namespace campelo {

struct Polyline {
  LineKind kind;
  std::vector<glm::vec2> points;
};

// Joins segments of the same kind whose ends meet (within 1/100 pixel) into polylines.
std::vector<Polyline> ChainSegments(const LineSet& lines);

struct PenStrokes {
  std::vector<Stroke> strokes;  // image pixels, widths in pixels
  std::vector<LineKind> kinds;  // one per stroke
  void Clear() { strokes.clear(), kinds.clear(); }
};

// The ink weight of a line where the surface has this N·L: pen.shade_weight at N·L ≤ 0,
// falling smoothly to pen.light_weight at pen.lost_light and above.
float InkWeight(const PenStyle& pen, float n_dot_l);

// N·L of the figure near image point p (the mean over covered pixels within 2 px; a silhouette
// lies on the figure's edge), and the world position of the nearest covered pixel. False when
// no covered pixel is near.
bool SurfaceNear(const GBuffer& gbuffer, const Image& light, glm::vec2 p, float* n_dot_l,
                 glm::vec3* position);

// The image-space lines under the same light rule as the strokes: each pixel's strength times
// InkWeight of the N·L under it (or, off the figure, of the surface near it), at most 1.
// strength: H×W normal-depth strength, in place. light: H×W N·L.
void WeighImageLinesByLight(const PenStyle& pen, const GBuffer& gbuffer, const Image& light,
                            Image* strength);

// The strokes of the chains. light: H×W N·L. scale: image height over the reference height.
// reference_depth: the view depth of the model's centre (the waver's wavelength is measured
// there, in world units, so it stays on the surface as the camera orbits). seed: paper.seed.
void BuildPenStrokes(const std::vector<Polyline>& chains, const GBuffer& gbuffer,
                     const Image& light, const Camera& camera, const Style& style, float scale,
                     float reference_depth, PenStrokes* out);

// True when the stroke is part of the exterior contour: at half or more of its points the
// figure ends within 2.5 px to one side (a silhouette against the sheet, not one inside the
// figure such as a curl of hair in front of another).
bool IsExteriorContour(const Stroke& stroke, const GBuffer& gbuffer);

// Density control (pen.density_target > 0): the local line density is the line ink (stroke
// widths splatted at their points, plus the normal-depth strength) averaged over 13 px; interior
// strokes (creases and inner silhouettes) where it exceeds the target are dropped when shorter than
// pen.min_length_px and thinned otherwise, and the normal-depth lines there are weakened; the
// exterior contour is never touched. strokes, normal_depth_strength: in place. scratch: reused
// buffers.
void ControlLineDensity(const PenStyle& pen, float scale, const GBuffer& gbuffer,
                        PenStrokes* strokes, Image* normal_depth_strength, Image* scratch_a,
                        Image* scratch_b);

}  // namespace campelo
