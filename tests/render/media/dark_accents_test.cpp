// Known answers for the dark accents (render/media/wash.h, LayDarkAccents): a groove as deep as it
// is wide takes an accent on its floor and nothing on the faces either side of it; a convex
// sphere takes none anywhere; and on the shared heads the accents are few (the darkest darks are
// small) and darker than the washed figure around them.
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

// Two slabs 0.03 thick with a gap of 0.03 between them, on a back plate: seen from +z, a groove
// as deep as it is wide, about the width of the neighbourhood a recess is measured in (12 px at
// lines.reference_height_px; a deeper step reads as one surface passing behind another).
Mesh Groove() {
  Mesh m = MakeBox({-1.0f, -1.0f, 0.0f}, {-0.015f, 1.0f, 0.03f});
  AppendMesh(m, MakeBox({0.015f, -1.0f, 0.0f}, {1.0f, 1.0f, 0.03f}));
  AppendMesh(m, MakeBox({-1.0f, -1.0f, -1.0f}, {1.0f, 1.0f, 0.0f}));
  return m;
}

View FrontView(int size) {
  View view;
  view.width = view.height = size;
  view.eye = glm::vec3(0.0f, 0.0f, 6.0f), view.target = glm::vec3(0.0f),
  view.up = glm::vec3(0, 1, 0);
  view.ortho_height = 2.4f;
  return view;
}

Style Accents(float accent) {
  Style style = PresetStyle("campelo");
  style.wash.accent = accent;
  // Grazing light: the faces alike and in the half-tone, where no white is laid over an accent.
  style.light.direction = glm::normalize(glm::vec3(0.0f, 1.0f, 0.25f));
  return style;
}

// Mean luma of the shading pass over columns [x0, x1) of the middle half of the rows.
double ColumnsLuma(const Image& shading, int x0, int x1) {
  double sum = 0;
  int n = 0;
  for (int y = shading.height / 4; y < 3 * shading.height / 4; ++y)
    for (int x = x0; x < x1; ++x, ++n) sum += Luma(shading.Rgb(x, y));
  return sum / n;
}

TEST(DarkAccents, AGrooveFloorTakesAnAccentItsFacesDoNot) {
  const Mesh groove = Groove();
  Renderer renderer(groove);
  const View view = FrontView(512);
  const Image without = renderer.Render(view, Accents(0.0f)).shading;
  const Image with = renderer.Render(view, Accents(1.0f)).shading;
  // 0.03 world units of a 2.4 high view: the gap spans columns 250..262 of 512.
  const double floor_without = ColumnsLuma(without, 254, 258);
  const double floor_with = ColumnsLuma(with, 254, 258);
  EXPECT_LT(floor_with, 0.8 * floor_without) << floor_with << " vs " << floor_without;
  // The slabs' faces more than a neighbourhood away from the gap are left as they were.
  for (const auto& [x0, x1] : {std::pair{90, 200}, std::pair{312, 420}})
    EXPECT_DOUBLE_EQ(ColumnsLuma(with, x0, x1), ColumnsLuma(without, x0, x1));
}

TEST(DarkAccents, AConvexSphereTakesNone) {
  const Mesh sphere = MakeSphere(glm::vec3(0.0f), 1.0f, 64, 128);
  Renderer renderer(sphere);
  View view;
  view.width = view.height = 200;
  EXPECT_EQ(renderer.Render(view, Accents(1.0f)).shading.pixels,
            renderer.Render(view, Accents(0.0f)).shading.pixels);
}

TEST(DarkAccents, SharedHeadsTakeFewAccentsDarkerThanTheirWash) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  for (const auto& [file, up] : {std::pair{"models/igea.ply", glm::vec3(0, 1, 0)},
                                 std::pair{"models/nefertiti.obj", glm::vec3(0, 0, 1)}}) {
    const Mesh mesh = LoadMesh(testing::SharedPath(file));
    Renderer renderer(mesh);
    View view;
    view.width = view.height = 512, view.model_up = up;
    const RenderPasses with = renderer.Render(view, Accents(0.85f));
    const Image shading = with.shading;
    const Image without = renderer.Render(view, Accents(0.0f)).shading;
    size_t figure = 0, accented = 0;
    std::vector<float> figure_luma;
    double accent_darkening = 0;
    for (int y = 0; y < shading.height; ++y)
      for (int x = 0; x < shading.width; ++x) {
        if (!with.gbuffer.Covered(x, y)) continue;
        ++figure;
        const float a = Luma(shading.Rgb(x, y)), b = Luma(without.Rgb(x, y));
        figure_luma.push_back(b);
        if (a < b - 0.02f) ++accented, accent_darkening += b - a;
      }
    const double share = double(accented) / figure;
    // Small and few: a few percent of the figure at most, but present.
    EXPECT_GT(share, 0.002) << file;
    EXPECT_LT(share, 0.08) << file;
    // Where laid, an accent takes the washed figure down by a clear step (a tenth of the
    // figure's median tone or more on average).
    std::nth_element(figure_luma.begin(), figure_luma.begin() + figure_luma.size() / 2,
                     figure_luma.end());
    EXPECT_GT(accent_darkening / accented, 0.1 * figure_luma[figure_luma.size() / 2]) << file;
  }
}

}  // namespace
}  // namespace campelo
