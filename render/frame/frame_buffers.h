// The scratch of one frame (paper §3.1's pipeline): every intermediate image a stage reads or
// writes that is not an output pass. Output passes (render/output/render_passes.h) are only
// written, so a caller may keep, change or poison them between frames; these buffers are kept
// by the renderer so that frames reuse their memory, and no stage reads what an earlier frame
// left in them (tests/render/frame poison them with NaN and see the frame unchanged).
//
// The two branches that run side by side (the shade and the lines) each have their own; within
// a branch one buffer serves several stages one after another, each use ending within its
// stage, and after the branches join the composite reuses the shade's.
#pragma once

#include <vector>

#include "core/image.h"
#include "render/lines/object_lines.h"
#include "render/media/heightening.h"

namespace campelo {

struct FrameBuffers {
  // Made with the G-buffer, read by both branches: N·L at each pixel.
  Image light;
  // The shade branch (media model): the softened shadow's low-resolution blocks (read by its
  // field as the tone is laid), the cavity's neighbourhood means (likewise), and a spare both
  // blurs use while they are made.
  Image soft_shadow_blocks, cavity_means, block_spare;
  // The shade branch's blurs (the wash's edge darkening, the heightening's smoothed light) and,
  // after the join, the composite's.
  Image blurred, blur_spare;
  std::vector<StrokeSeed> heightening_seeds;
  Image white_hatching;  // the white hatch sets, joined with the heightening's strokes
  // The line branch: the visible-or-not feature edges, and two images the suggestive contours
  // and the pen's density control use in turn.
  std::vector<FeatureEdge> features;
  Image line_scratch_a, line_scratch_b;
};

}  // namespace campelo
