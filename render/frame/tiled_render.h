// Print-size sheets (6000–9000 px) tile by tile: each tile is rendered as a window of the sheet
// (Camera::Window: the sheet's rays, scale, shadow map and paper) with a margin wide enough for
// every image-space neighbourhood of the pipeline (blurs, the cavity wash's blocks, heightening
// strokes, the line-density window), and only its core is kept. Peak memory is the mesh, one
// window's buffers and one band of output rows, whatever the sheet's size.
//
// What a margin cannot make exact: a pen stroke is split along its chain of visible lines from
// the chain's start (render/lines/pen_strokes.h), and a chain that leaves a window starts anew in
// the next one, so near a tile's edge a stroke may be split elsewhere than in one whole render.
#pragma once

#include <campelo/style.h>

#include <string>

#include "core/image.h"
#include "render/frame/renderer.h"
#include "render/view/camera.h"

namespace campelo {

struct TiledRenderOptions {
  int tile_px = 1024;  // the core of each tile, pixels a side (16..16384)
  int margin_px = -1;  // the window's extra pixels on each side; < 0: TileMargin(style, height)
  bool IsValid(std::string* why) const;
};

struct TiledRenderSummary {
  int tile_px = 0, tiles_x = 0, tiles_y = 0;
  int margin_px = 0;
  StageTimings timings;                                  // every stage summed over the tiles
  size_t visible_segments = 0, heightening_strokes = 0;  // summed over the tiles (margins too)
};

// The margin that covers the style's widest image-space neighbourhood at this sheet height,
// rounded up to 16 pixels.
int TileMargin(const Style& style, int sheet_height);

// The tiles' grid and margin for this sheet (throws InputError for invalid options).
TiledRenderSummary PlanTiles(const Camera& camera, const Style& style,
                             const TiledRenderOptions& options);

// Renders row `tile_row` of the plan's tiles into `rows` (the sheet's width × the tiles'
// height × 3, final RGB); adds its stages' times and counts to `plan`. Returns the row count.
int RenderTileRow(Renderer& renderer, const Camera& camera, const glm::vec3& to_light_world,
                  const Style& style, const Camera* reference, int tile_row,
                  TiledRenderSummary* plan, Image* rows);

// The same, gathered into one image (tests; small sheets).
Image RenderTiledImage(Renderer& renderer, const Camera& camera, const glm::vec3& to_light_world,
                       const Style& style, const Camera* reference,
                       const TiledRenderOptions& options, TiledRenderSummary* summary = nullptr);

}  // namespace campelo
