// What a frame leaves behind (paper §3.1, Fig. 7): every pass a stage writes, as the user sees
// it, and the time each stage took. Only the stages write these images, and none of them reads
// one as scratch (render/frame/frame_buffers.h holds the scratch), so a caller may keep, change
// or poison them between frames.
#pragma once

#include <vector>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/lines/object_lines.h"
#include "render/lines/pen_strokes.h"
#include "render/sheet/stroke_raster.h"

namespace campelo {

// Wall time per stage, ms. The shading stages (shadow map, PCF, shading, heightening, hatching)
// and the line stages (object and image lines) run side by side, so each is timed while it
// shares the machine with the other branch, and the stages add up to more than total_ms.
struct StageTimings {
  double gbuffer_ms = 0, shadow_map_ms = 0, pcf_ms = 0, shading_ms = 0, heightening_ms = 0,
         hatching_ms = 0, object_lines_ms = 0, image_lines_ms = 0, composite_ms = 0, total_ms = 0;
  StageTimings& operator+=(const StageTimings& o) {  // the stages of several frames (tiles)
    gbuffer_ms += o.gbuffer_ms, shadow_map_ms += o.shadow_map_ms, pcf_ms += o.pcf_ms;
    shading_ms += o.shading_ms, heightening_ms += o.heightening_ms, hatching_ms += o.hatching_ms;
    object_lines_ms += o.object_lines_ms, image_lines_ms += o.image_lines_ms;
    composite_ms += o.composite_ms, total_ms += o.total_ms;
    return *this;
  }
};

struct RenderPasses {
  GBuffer gbuffer;
  LineSet visible_lines;        // object-space lines that passed hidden-line removal
  PenStrokes pen_strokes;       // pen.enabled: the visible lines as strokes (image pixels)
  Image geometry_coverage;      // H×W, anti-aliased coverage of the visible object-space lines
  Image normal_depth_strength;  // H×W, normal-depth line strength, 0 none .. 1 strongest
  Image lines;                  // H×W, the composite line tone in [brightness_dark, 1]
  Image shadow;                 // H×W, filtered failure map, 0 lit .. 1 shadow
  Image shading;  // H×W×3, shaded and shadowed (media: wash and white), before lines
  // The media model only (empty otherwise):
  Image wash;                               // H×W wash density, 0 none .. 1 the full colour
  Image heightening_share;                  // H×W the tone table's heightening share, 0 .. 1
  Image heightening;                        // H×W white opacity laid (strokes, ridge lines, body)
  std::vector<Stroke> heightening_strokes;  // the strokes, image pixels
  Image hatching;                           // H×W pen hatching ink in the shade, 0 .. 1
  Image final_image;                        // H×W×3
  Image paper;  // H×W texture factors of the sheet (H×W×3 when foxed); empty when it has none
  StageTimings timings;
};

}  // namespace campelo
