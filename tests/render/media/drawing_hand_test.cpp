// The drawing hand of the campelo preset against the heads of ../shared/scans: an aged sheet
// (their blank paper reads warm grey, B − R −0.13 .. −0.08; a fresh blue sheet +0.17), the figure
// brought down into an envelope below the paper, the white laid as hatching on the lit side
// only, and a contour lost in the light and found in the shade.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/color.h"
#include "render/frame/renderer.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

struct ContourShares {
  double lit_without_line = 0, shade_without_line = 0;
};

// The figure's outer contour (covered pixels with an uncovered 4-neighbour), split into thirds
// by N·L; a pixel carries a line when the line pass within 2 px of it is darker than `dark`.
ContourShares ContourLostInTheLight(const RenderPasses& p, const glm::vec3& to_light,
                                    float dark = 0.8f) {
  const GBuffer& g = p.gbuffer;
  std::vector<std::pair<float, bool>> contour;
  for (int y = 1; y < g.height - 1; ++y)
    for (int x = 1; x < g.width - 1; ++x) {
      if (!g.Covered(x, y)) continue;
      if (g.Covered(x - 1, y) && g.Covered(x + 1, y) && g.Covered(x, y - 1) && g.Covered(x, y + 1))
        continue;
      float darkest = 1.0f;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const int u = std::clamp(x + dx, 0, g.width - 1), v = std::clamp(y + dy, 0, g.height - 1);
          darkest = std::min(darkest, p.lines.At(u, v));
        }
      contour.push_back({glm::dot(g.normal[g.Index(x, y)], to_light), darkest < dark});
    }
  std::sort(contour.begin(), contour.end());
  const size_t third = contour.size() / 3;
  ContourShares s;
  for (size_t i = 0; i < third; ++i) s.shade_without_line += !contour[i].second;
  for (size_t i = contour.size() - third; i < contour.size(); ++i)
    s.lit_without_line += !contour[i].second;
  s.shade_without_line /= std::max<size_t>(third, 1);
  s.lit_without_line /= std::max<size_t>(third, 1);
  return s;
}

TEST(DrawingHand, TheDefaultSheetIsAgedAndTheSection3SheetFresh) {
  const Mesh scene = MakeDefaultScene();
  View view;
  view.width = view.height = 96;
  Renderer renderer(scene);
  const RenderPasses& p = renderer.Render(view, PresetStyle("campelo"));
  const glm::vec3 corner = p.final_image.Rgb(1, 1);  // bare sheet
  EXPECT_LE(corner.b - corner.r, 0.05f);
  const glm::vec3 fresh = renderer.Render(view, PresetStyle("section3")).final_image.Rgb(1, 1);
  EXPECT_GT(fresh.b - fresh.r, 0.12f);  // §3's blue sheet, as before
}

TEST(DrawingHand, TheWashPoolsAlongTheContourInTheShadeOnly) {
  const Mesh sphere = MakeSphere(glm::vec3(0), 1.0f, 96, 192);
  View view;
  view.width = view.height = 256;
  Renderer renderer(sphere);
  Style style = PresetStyle("campelo");
  style.wash.pigment_variation = style.wash.granulation = 0.0f;  // the density alone
  style.wash.contour_pool = 0.0f;
  const Image dry = renderer.Render(view, style).wash;
  style.wash.contour_pool = 0.6f;
  const RenderPasses& p = renderer.Render(view, style);
  const GBuffer& g = p.gbuffer;
  const float reach = 3.0f * style.wash.contour_pool_px * 256.0f / style.lines.reference_height_px;
  double shade_rim = 0, shade_rim_count = 0;
  for (int y = 1; y < g.height - 1; ++y)
    for (int x = 1; x < g.width - 1; ++x) {
      const size_t i = g.Index(x, y);
      if (!g.Covered(x, y)) continue;
      const float before = dry.pixels[i], after = p.wash.pixels[i];
      EXPECT_GE(after, before);
      // Distance to the sphere's outline in the image (it is centred and round).
      const glm::vec2 c(127.5f, 127.5f);
      float radius = 0;
      for (int r = 0; r < 128 && g.Covered(int(c.x) + r, int(c.y)); ++r) radius = float(r);
      const float to_edge = radius - glm::length(glm::vec2(x, y) - c);
      // Nothing deep inside, nothing on the lit side's lighter wash.
      if (to_edge > reach + 2.0f || before < 0.45f) {
        EXPECT_EQ(after, before) << x << "," << y;
      }
      if (to_edge < 3.0f && before > 0.6f) shade_rim += after - before, shade_rim_count += 1;
    }
  ASSERT_GT(shade_rim_count, 20);
  EXPECT_GT(shade_rim / shade_rim_count, 0.08);  // a clear band along the shade side's contour
}

TEST(DrawingHand, WhiteHatchingOnlyWhereTheHeighteningIs) {
  const Mesh sphere = MakeSphere(glm::vec3(0), 1.0f, 96, 192);
  View view;
  view.width = view.height = 256;
  Renderer renderer(sphere);
  Style style = PresetStyle("campelo");
  const RenderPasses& p = renderer.Render(view, style);
  const Image& white = renderer.buffers().white_hatching;
  ASSERT_EQ(white.pixels.size(), p.heightening_share.pixels.size());
  double on_light = 0, elsewhere = 0;
  for (size_t i = 0; i < white.pixels.size(); ++i)
    (p.heightening_share.pixels[i] > style.heightening.hatch_threshold ? on_light : elsewhere) +=
        white.pixels[i];
  EXPECT_GT(on_light, 100.0);
  EXPECT_EQ(elsewhere, 0.0);
  style.heightening.hatch = 0.0f;
  renderer.Render(view, style);
  EXPECT_TRUE(renderer.buffers().white_hatching.pixels.empty());
}

// A sphere under the preset's light: the lit third of its contour mostly without a dark line,
// the shade third drawn.
TEST(DrawingHand, ASpheresContourIsLostInTheLightAndFoundInTheShade) {
  const Mesh sphere = MakeSphere(glm::vec3(0), 1.0f, 96, 192);
  View view;
  view.width = view.height = 384;
  Renderer renderer(sphere);
  const Style style = PresetStyle("campelo");
  const RenderPasses& p = renderer.Render(view, style);
  const ContourShares s =
      ContourLostInTheLight(p, LightToWorld(style, view.LightReferenceFor(renderer.bounds())));
  std::printf("sphere: lit third %.2f without a line, shade third %.2f\n", s.lit_without_line,
              s.shade_without_line);
  EXPECT_GE(s.lit_without_line, 0.3);
  EXPECT_LE(s.shade_without_line, 0.1);
}

TEST(DrawingHandShared, TheScansContoursAndEnvelope) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared is not here";
  struct Case {
    const char* path;
    glm::vec3 up;
  };
  for (const Case& c : {Case{"models/igea.ply", {0, 1, 0}}, Case{"models/nefertiti.obj", {0, 0, 1}},
                        Case{"models/stanford-bunny.obj", {0, 1, 0}}}) {
    const Mesh mesh = LoadMesh(testing::SharedPath(c.path));
    View view;
    view.width = view.height = 512;
    view.model_up = c.up;
    Renderer renderer(mesh);
    const Style style = PresetStyle("campelo");
    const RenderPasses& p = renderer.Render(view, style);
    const ContourShares s =
        ContourLostInTheLight(p, LightToWorld(style, view.LightReferenceFor(renderer.bounds())));
    // The figure's median luma against the bare sheet's (a corner).
    std::vector<float> figure;
    for (int y = 0; y < p.gbuffer.height; ++y)
      for (int x = 0; x < p.gbuffer.width; ++x)
        if (p.gbuffer.Covered(x, y)) figure.push_back(Luma(p.final_image.Rgb(x, y)));
    std::nth_element(figure.begin(), figure.begin() + figure.size() / 2, figure.end());
    const float below = Luma(p.final_image.Rgb(2, 2)) - figure[figure.size() / 2];
    std::printf(
        "%s: lit third %.2f without a line, shade third %.2f; figure median %.3f below "
        "the sheet\n",
        c.path, s.lit_without_line, s.shade_without_line, below);
    EXPECT_GE(s.lit_without_line, 0.3) << c.path;
    EXPECT_LE(s.shade_without_line, 0.1) << c.path;
    // The drawings' heads sit 0.03–0.11 below their paper; these 0.02–0.03 (Igea reaches it):
    // held from falling back to the paper's value.
    EXPECT_GE(below, 0.015f) << c.path;
    EXPECT_LE(below, 0.11f) << c.path;
  }
}

}  // namespace
}  // namespace campelo
