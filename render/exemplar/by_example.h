// Drawing by example: a render's marks replaced by a drawing's (Hertzmann et al., Image
// Analogies, SIGGRAPH 2001, "texture by numbers"; Fišer et al., StyLit, SIGGRAPH 2016). The
// procedural render decides where wash, white and line go (it knows the form and the light);
// the exemplar, a crop of a drawing's scan, supplies how they look. Both pictures are read by one
// estimator (exemplar_guides.h); the render's guides take the exemplar's distribution inside the
// figure (luminance remapping); guided patch synthesis (patch_synthesis.h) makes the target of
// the exemplar's patches; the sheet around the figure comes from the exemplar's blank paper.
//
// Scale: the marks keep their size relative to the figure (exemplar.mark_scale 1: a head drawn
// 450 px tall with strokes 4 px apart gives a 900 px figure strokes 8 px apart). The synthesis
// runs at the smaller of the two pictures' scales and the final pass, at the render's full
// resolution, reads the exemplar at sub-pixel positions through the field, so no picture is
// resampled twice.
#pragma once

#include <campelo/render.h>
#include <campelo/style.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/image.h"
#include "render/exemplar/patch_synthesis.h"
#include "render/gbuffer/gbuffer.h"
#include "render/output/render_passes.h"

namespace campelo {

// Where the exemplar lies on its scan, in scan pixels (the crop flags of `evaluate profile`).
struct ExemplarCrop {
  std::string path;                     // the scan
  std::optional<PixelRect> rect;        // the crop; none: the whole scan
  std::vector<glm::dvec2> polygon;      // the figure, scan pixels; none: the whole crop
  std::optional<PixelRect> paper_rect;  // blank paper on the same scan
};

// The exemplar in memory: the crop, its figure, and blank paper (the public tier's struct).
using Exemplar = DrawingExemplar;

inline constexpr int kMinExemplarPx = 64;        // a crop's shorter side at least
inline constexpr int kMaxExemplarSidePx = 1024;  // a longer crop is scaled down to this

// Reads the crop. InputError naming the file and flag when the scan cannot be read, the crop or
// the paper leaves it, the crop is under kMinExemplarPx, the polygon leaves the crop, or the
// figure is blank paper. A crop over kMaxExemplarSidePx is scaled down (a note says so).
Exemplar LoadExemplar(const ExemplarCrop& crop);
// The same checks for an exemplar made in memory (the library API, Python).
void CheckExemplar(Exemplar* exemplar);

// What a frame leaves for the next of a turntable: its field at the synthesis scale and its
// camera, so that the next frame's field starts where the surface's patches were.
struct ExemplarCoherence {
  NearestField field;
  CameraFrame camera;
  double synthesis_scale = 1;
};

struct ByExampleResult {
  Image image;  // the drawing by example, the render's size, RGB
  // At the synthesis scale, for --passes: both sides' guides (wash, white, line, figure, tone as
  // RGB pictures) and the field as colour (red: source x, green: source y, blue: 0.5).
  std::vector<std::pair<std::string, Image>> pictures;
  double synthesis_scale = 1;  // render pixels per synthesis pixel
  int synthesis_width = 0, synthesis_height = 0, levels = 0;
  double largest_copy_share = 0;  // the largest rigidly copied chunk / the figure's pixels
  double max_usage_ratio = 0;     // the most-used exemplar patch / its uniform share
  double mean_distance = 0;       // the final field's mean patch distance per pixel and channel
  double synthesis_ms = 0, total_ms = 0;
  bool seeded = false;  // started from the previous frame's field
  ExemplarCoherence coherence;
  std::vector<std::string> notes;
};

// `drawn` is the procedural render (RGB) and `gbuffer` its G-buffer (the figure's coverage);
// `paper_colour` the style's sheet, used when the render shows no blank sheet. Deterministic for
// `seed`. Throws InputError for bad style values or an exemplar no patch fits in.
// `previous` (optional): the last frame of a turntable; its field, reprojected through this
// frame's G-buffer, seeds the synthesis, which then runs exemplar.coherent_iterations rounds at
// the finest level only.
// `lines` (optional) is the render's line tone (RenderPasses::lines, 1 = none, `lines_dark` the
// strongest), drawn over the result by exemplar.keep_lines.
ByExampleResult RenderByExample(const Image& drawn, const GBuffer& gbuffer,
                                const Exemplar& exemplar, const ExemplarStyle& style,
                                const glm::vec3& paper_colour, uint32_t seed,
                                const Image* lines = nullptr, float lines_dark = 0.4f,
                                const ExemplarCoherence* previous = nullptr);

// RenderByExample over a frame's passes in `style`: its picture, G-buffer and line tone, the
// style's exemplar keys, sheet colour and seed.
ByExampleResult RenderByExample(const RenderPasses& passes, const Style& style,
                                const Exemplar& exemplar,
                                const ExemplarCoherence* previous = nullptr);

}  // namespace campelo
