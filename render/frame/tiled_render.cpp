#include "render/frame/tiled_render.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"

namespace campelo {

bool TiledRenderOptions::IsValid(std::string* why) const {
  if (tile_px < 16 || tile_px > 16384) {
    if (why) *why = "tile must be 16..16384 pixels, not " + std::to_string(tile_px);
    return false;
  }
  if (margin_px > 4096) {
    if (why) *why = "tile margin must be at most 4096 pixels";
    return false;
  }
  return true;
}

int TileMargin(const Style& style, int sheet_height) {
  const float scale = float(sheet_height) / style.lines.reference_height_px;
  // Each reach in pixels at the reference height: three sigmas of a Gaussian, a stroke's
  // longest half (heightening strokes are up to 1.3 × their length, split at most 70 / 30),
  // the line-density window's half plus the exterior contour's 3 px, the cavity's blocks.
  const float wash_reach =
      std::max(3.0f * style.wash.shadow_soften_px, 3.0f * style.wash.cavity_radius_px + 8.0f);
  const float reach = std::max(
      {wash_reach, 0.91f * style.heightening.length_px + style.heightening.width_px + 4.5f,
       style.hatching.length_px,
       // a hatch stroke reads the wash under its middle, half a period away
       0.5f * style.hatching.length_px / std::max(1.0f - style.hatching.gap, 0.1f) + wash_reach,
       6.0f + 3.0f + 2.0f, 3.0f * style.lines.suggestive_radius_px + 3.0f,
       // half a pen stroke: a chain cut there is split as in one render
       0.675f * style.pen.max_length_px});
  const float px = reach * scale + 3.0f * style.lines.geometry_blur_px + 8.0f;
  return int(std::ceil(std::min(px, 4096.0f) / 16.0f)) * 16;
}

TiledRenderSummary PlanTiles(const Camera& camera, const Style& style,
                             const TiledRenderOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  TiledRenderSummary plan;
  plan.tile_px = options.tile_px;
  plan.margin_px = options.margin_px >= 0 ? options.margin_px : TileMargin(style, camera.height);
  plan.tiles_x = (camera.width + options.tile_px - 1) / options.tile_px;
  plan.tiles_y = (camera.height + options.tile_px - 1) / options.tile_px;
  return plan;
}

int RenderTileRow(Renderer& renderer, const Camera& camera, const glm::vec3& to_light_world,
                  const Style& style, const Camera* reference, int tile_row,
                  TiledRenderSummary* plan, Image* rows) {
  const int W = camera.width, H = camera.height, tile = plan->tile_px, margin = plan->margin_px;
  const int y0 = tile_row * tile, y1 = std::min(H, y0 + tile);
  rows->Resize(W, y1 - y0, 3);
  for (int tx = 0; tx < plan->tiles_x; ++tx) {
    const int x0 = tx * tile, x1 = std::min(W, x0 + tile);
    // The window: the core and its margins, cut at the sheet's own edges (there a window sees
    // what the whole render sees).
    const int wx0 = std::max(0, x0 - margin), wy0 = std::max(0, y0 - margin);
    const int wx1 = std::min(W, x1 + margin), wy1 = std::min(H, y1 + margin);
    const Camera window = camera.Window(wx0, wy0, wx1 - wx0, wy1 - wy0);
    const RenderPasses& passes = renderer.Render(window, to_light_world, style, reference);
    plan->timings += passes.timings;
    plan->visible_segments += passes.visible_lines.segments.size();
    plan->heightening_strokes += passes.heightening_strokes.size();
    const Image& image = passes.final_image;
    for (int y = y0; y < y1; ++y)
      std::memcpy(&rows->pixels[(size_t(y - y0) * W + x0) * 3],
                  &image.pixels[(size_t(y - wy0) * image.width + (x0 - wx0)) * 3],
                  sizeof(float) * 3 * size_t(x1 - x0));
  }
  return y1 - y0;
}

Image RenderTiledImage(Renderer& renderer, const Camera& camera, const glm::vec3& to_light_world,
                       const Style& style, const Camera* reference,
                       const TiledRenderOptions& options, TiledRenderSummary* summary) {
  TiledRenderSummary plan = PlanTiles(camera, style, options);
  Image out(camera.width, camera.height, 3), rows;
  for (int ty = 0; ty < plan.tiles_y; ++ty) {
    RenderTileRow(renderer, camera, to_light_world, style, reference, ty, &plan, &rows);
    std::copy(rows.pixels.begin(), rows.pixels.end(),
              out.pixels.begin() + ptrdiff_t(size_t(ty) * options.tile_px * camera.width * 3));
  }
  if (summary) *summary = plan;
  return out;
}

}  // namespace campelo
