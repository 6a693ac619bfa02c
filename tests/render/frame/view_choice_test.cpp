// `--view auto` on shapes with a known best side: a slab seen flat-on and a rod seen end-on
// turn to a three-quarter view; a sphere and the shared scans keep their front view. The light
// is chosen with the view: it comes from the chosen view's upper front-left.
#include "render/frame/view_choice.h"

#include <campelo/render.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

AutoView Choose(const Mesh& mesh, const glm::vec3& model_up = {0, 1, 0}) {
  Renderer renderer(mesh);
  View view;
  view.model_up = model_up;
  const AutoView v = ChooseAutoView(renderer, view);
  return v;
}

bool Diagonal(float azimuth_deg) { return std::fmod(azimuth_deg, 90.0f) == 45.0f; }

TEST(ViewChoice, AFlatSlabSeenFlatOnTurnsToAThreeQuarterView) {
  const AutoView v = Choose(MakeBox({-1, -1, -0.03f}, {1, 1, 0.03f}));
  EXPECT_FALSE(v.front_kept);
  EXPECT_TRUE(Diagonal(v.azimuth_deg)) << v.azimuth_deg;
  EXPECT_GT(v.candidates[0].facing, 0.9);  // the front sees one face square-on
}

TEST(ViewChoice, ARodSeenEndOnTurnsToAThreeQuarterView) {
  const AutoView v = Choose(MakeBox({-0.1f, -0.1f, -1.5f}, {0.1f, 0.1f, 1.5f}));
  EXPECT_FALSE(v.front_kept);
  EXPECT_TRUE(Diagonal(v.azimuth_deg)) << v.azimuth_deg;
  EXPECT_LT(v.candidates[0].coverage, v.candidates[2].coverage);  // end-on covers least
}

TEST(ViewChoice, TheLightIsChosenWithTheView) {
  const Mesh rod = MakeBox({-0.1f, -0.1f, -1.5f}, {0.1f, 0.1f, 1.5f});
  const AutoView v = Choose(rod);
  ASSERT_FALSE(v.front_kept);
  View view;
  view.width = view.height = 96;
  const Style style = PresetStyle("campelo");
  RenderOptions automatic;
  automatic.view_choice = "auto";
  const Frame chosen = Render(rod, style, view, automatic);
  View together = view, world_light = view;
  together.azimuth_deg = world_light.azimuth_deg = v.azimuth_deg;
  together.light_azimuth_deg = v.azimuth_deg;
  EXPECT_EQ(chosen.final_image.pixels, Render(rod, style, together).final_image.pixels);
  // An explicit azimuth keeps the light fixed to the world, as an orbit does.
  EXPECT_NE(chosen.final_image.pixels, Render(rod, style, world_light).final_image.pixels);
  // The light's frame is the chosen view's, level.
  const Camera reference = together.LightReferenceFor(rod.Bounds());
  View level = together;
  level.elevation_deg = 0.0f;
  const Camera seen = level.CameraFor(rod.Bounds());
  EXPECT_LT(glm::length(reference.eye - seen.eye), 1e-4f);
}

TEST(ViewChoice, ASphereAndTheSharedScansKeepTheirFront) {
  EXPECT_TRUE(Choose(MakeSphere({0, 0, 0}, 1.0f, 24, 48)).front_kept);
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  EXPECT_TRUE(Choose(LoadMesh(testing::SharedPath("models/igea.ply"))).front_kept);
  EXPECT_TRUE(Choose(LoadMesh(testing::SharedPath("models/stanford-bunny.obj"))).front_kept);
  EXPECT_TRUE(Choose(LoadMesh(testing::SharedPath("models/nefertiti.obj")), {0, 0, 1}).front_kept);
}

}  // namespace
}  // namespace campelo
