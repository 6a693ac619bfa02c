// `--view auto` on shapes with a known best side: a slab seen flat-on and a rod seen end-on
// turn to a three-quarter view; a sphere and the shared scans keep their front view.
#include "render/frame/view_choice.h"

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

TEST(ViewChoice, ASphereAndTheSharedScansKeepTheirFront) {
  EXPECT_TRUE(Choose(MakeSphere({0, 0, 0}, 1.0f, 24, 48)).front_kept);
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  EXPECT_TRUE(Choose(LoadMesh(testing::SharedPath("models/igea.ply"))).front_kept);
  EXPECT_TRUE(Choose(LoadMesh(testing::SharedPath("models/stanford-bunny.obj"))).front_kept);
  EXPECT_TRUE(Choose(LoadMesh(testing::SharedPath("models/nefertiti.obj")), {0, 0, 1}).front_kept);
}

}  // namespace
}  // namespace campelo
