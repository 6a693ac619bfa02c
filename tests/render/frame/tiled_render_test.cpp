// Tiled rendering: a sheet rendered tile by tile, each a window of the sheet with margins,
// against the same sheet rendered whole.
#include "render/frame/tiled_render.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

struct Difference {
  double within = 0;  // share of pixels whose every channel is within 1/255
  float max = 0;
};

Difference Compare(const Image& a, const Image& b) {
  size_t within = 0;
  float most = 0;
  const size_t n = size_t(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    float d = 0;
    for (int c = 0; c < 3; ++c)
      d = std::max(d, std::abs(a.pixels[3 * i + c] - b.pixels[3 * i + c]));
    within += d <= 1.0f / 255.0f + 1e-6f;
    most = std::max(most, d);
  }
  return {double(within) / double(n), most};
}

Difference TiledAgainstWhole(const Mesh& mesh, const glm::vec3& model_up, int size, int tile,
                             const Style& style) {
  View view;
  view.width = view.height = size;
  view.model_up = model_up;
  Renderer renderer(mesh);
  const Camera camera = view.CameraFor(renderer.bounds());
  const Camera reference = view.LightReferenceFor(renderer.bounds());
  const glm::vec3 light = LightToWorld(style, reference);
  const Image whole = renderer.Render(camera, light, style, &reference).final_image;
  TiledRenderOptions options;
  options.tile_px = tile;
  TiledRenderSummary summary;
  const Image tiled =
      RenderTiledImage(renderer, camera, light, style, &reference, options, &summary);
  EXPECT_EQ(summary.tiles_x * summary.tiles_y,
            (size + tile - 1) / tile * ((size + tile - 1) / tile));
  const Difference d = Compare(whole, tiled);
  std::printf("%d² in %d×%d tiles of %d (margin %d): %.4f%% of pixels within 1/255, max %.4f\n",
              size, summary.tiles_x, summary.tiles_y, tile, summary.margin_px, 100.0 * d.within,
              d.max);
  return d;
}

// The built-in scene's long clean outlines are where a tile's pen strokes differ: a chain that
// leaves a window is split anew from where it re-enters (tiled_render.h), and the sphere's and
// cube's outlines are single chains across the tiles. Measured 99.23% within 1/255.
TEST(TiledRender, TheDefaultSceneInFourTilesNearlyEqualsOneRender) {
  View view;
  const Mesh mesh = LoadMeshForView("", &view);
  const Difference d = TiledAgainstWhole(mesh, view.model_up, 512, 256, PresetStyle("campelo"));
  EXPECT_GE(d.within, 0.99);
  // Without pen strokes (the paper's lines) the tiles are exact to the last quantum.
  const Difference paper =
      TiledAgainstWhole(mesh, view.model_up, 512, 256, PresetStyle("section3"));
  EXPECT_GE(paper.within, 0.999);
}

TEST(TiledRender, SharedScansInFourTilesEqualOneRender) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  const Difference igea = TiledAgainstWhole(LoadMesh(testing::SharedPath("models/igea.ply")),
                                            {0, 1, 0}, 1024, 512, PresetStyle("campelo"));
  EXPECT_GE(igea.within, 0.999);
  const Difference nefertiti =
      TiledAgainstWhole(LoadMesh(testing::SharedPath("models/nefertiti.obj")), {0, 0, 1}, 1024, 512,
                        PresetStyle("campelo"));
  EXPECT_GE(nefertiti.within, 0.999);
}

TEST(TiledRender, TheMarginGrowsWithTheSheetAndTheStyle) {
  const Style style = PresetStyle("campelo");
  EXPECT_EQ(TileMargin(style, 1024) % 16, 0);
  EXPECT_GT(TileMargin(style, 8192), 4 * TileMargin(style, 1024));
  Style wide = style;
  wide.wash.cavity_radius_px = 60;
  EXPECT_GT(TileMargin(wide, 1024), 180);
  TiledRenderOptions bad;
  bad.tile_px = 8;
  std::string why;
  EXPECT_FALSE(bad.IsValid(&why));
  EXPECT_NE(why.find("tile"), std::string::npos);
}

}  // namespace
}  // namespace campelo
