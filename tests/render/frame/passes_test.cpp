// Property tests: every pass stays inside the paper's bounds (§3.3.1 line tones 0.4–0.8, §3.4.1
// darkest tone 0.55 and lit regions mostly 0.6–0.8), on the shared scans and the default scene.
#include <campelo/render.h>
#include <gtest/gtest.h>

#include <algorithm>

#include "app/jobs/render_job.h"
#include "core/color.h"
#include "render/frame/renderer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

void CheckBounds(const Mesh& mesh, const glm::vec3& model_up, const std::string& name,
                 float elevation = 0.0f) {
  View view;
  view.width = view.height = 320;
  view.model_up = model_up;
  view.default_elevation_deg = elevation;
  Renderer renderer(mesh);
  const Style style = PresetStyle("section3");  // §3 as written (the media model has its own tests)
  const RenderPasses p = renderer.Render(view, style);
  const glm::vec3 light = LightToWorld(style, view.LightReferenceFor(renderer.bounds()));
  const GBuffer& g = p.gbuffer;
  size_t covered = 0, lit = 0, lit_in_range = 0, line_core = 0, line_core_in_range = 0;
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const float line = p.lines.At(x, y);
      ASSERT_GE(line, style.lines.brightness_dark - 1e-5f) << name;
      ASSERT_LE(line, 1.0f + 1e-6f) << name;
      // Stroke cores (darker than the fringe) lie inside [0.4, 0.8].
      if (line < style.lines.brightness_light) {
        ++line_core;
        line_core_in_range += line >= style.lines.brightness_dark - 1e-5f;
      }
      const float s = p.shadow.At(x, y);
      ASSERT_GE(s, 0.0f);
      ASSERT_LE(s, 1.0f);
      if (!g.Covered(x, y)) {
        EXPECT_EQ(p.shading.Rgb(x, y), style.paper.background);
        continue;
      }
      ++covered;
      const float brightness = Luma(p.shading.Rgb(x, y));
      ASSERT_GE(brightness, style.shading.ambient_brightness - 0.01f)
          << name << " at " << x << "," << y;
      const float n_dot_l = glm::dot(g.normal[g.Index(x, y)], light);
      if (n_dot_l > 0.25f && s == 0.0f) {
        ++lit;
        lit_in_range += brightness >= 0.6f && brightness <= 0.8f;
      }
    }
  }
  ASSERT_GT(covered, size_t(320 * 320 / 10)) << name;
  ASSERT_GT(lit, covered / 10) << name;
  EXPECT_GT(double(lit_in_range) / lit, 0.75) << name << ": lit regions mostly 0.6–0.8";
  EXPECT_GT(line_core, 100u) << name;
  EXPECT_EQ(line_core, line_core_in_range);
}

TEST(Passes, DefaultSceneStaysInsideThePapersBounds) {
  CheckBounds(MakeDefaultScene(), {0, 1, 0}, "default scene", kDefaultSceneElevationDeg);
}

TEST(Passes, SharedModelsStayInsideThePapersBounds) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  CheckBounds(LoadMesh(testing::SharedPath("models/igea.ply")), {0, 1, 0}, "igea");
  CheckBounds(LoadMesh(testing::SharedPath("models/nefertiti.obj")), {0, 0, 1}, "nefertiti");
  CheckBounds(LoadMesh(testing::SharedPath("models/stanford-bunny.obj")), {0, 1, 0}, "bunny");
}

TEST(Passes, CompositeIsShadingDarkenedByLines) {
  const Mesh mesh = MakeDefaultScene();
  Renderer r(mesh);
  Style style;
  style.paper.grain = 0.0f;  // no sheet texture: final is exactly shading × lines
  style.paper.mottle = 0.0f;
  const Camera camera = FrameModel(r.bounds(), 0, 25, 200, 200);
  const RenderPasses p = r.Render(camera, glm::normalize(glm::vec3(-0.5f, 0.7f, 0.5f)), style);
  for (int y = 0; y < 200; y += 7)
    for (int x = 0; x < 200; x += 7) {
      const glm::vec3 expected =
          p.shading.Rgb(x, y) *
          (glm::vec3(1.0f) - (1.0f - p.lines.At(x, y)) * style.lines.ink_color);
      const glm::vec3 got = p.final_image.Rgb(x, y);
      EXPECT_NEAR(got.r, expected.r, 1e-5f);
      EXPECT_NEAR(got.b, expected.b, 1e-5f);
    }
}

}  // namespace
}  // namespace campelo

namespace campelo {
namespace {

// The ray tracer works in a canonical frame: the same shape at either end of the working range
// (render/scene/mesh.h) draws the same picture as at unit size.
TEST(Passes, SameShapeDrawsTheSameAcrossTheWorkingRange) {
  Mesh unit = MakeDefaultScene();
  auto scaled = [&](float s) {
    Mesh m;
    m.triangles = unit.triangles;
    for (const glm::vec3& p : unit.positions) m.positions.push_back(p * s);
    return m;
  };
  View view;
  view.width = view.height = 96;
  const Image reference = Render(unit, PresetStyle("campelo"), view).final_image;
  for (float s : {1e-5f, 1e8f}) {
    const Image other = Render(scaled(s), PresetStyle("campelo"), view).final_image;
    double diff = 0;
    for (size_t i = 0; i < other.pixels.size(); ++i)
      diff += std::abs(other.pixels[i] - reference.pixels[i]);
    EXPECT_LT(diff / other.pixels.size(), 0.01) << "scale " << s;
  }
}

// Embree reads a tame mesh's positions in place (no vertex copy) and sees the same surfaces as
// through the canonical frame's copy; a mesh far from the origin or without spare capacity is
// copied.
TEST(Passes, SharedVertexBufferTracesAsTheCopy) {
  Mesh shared = MakeDefaultScene();
  shared.positions.reserve(shared.positions.size() + 1);
  Mesh copied = shared;  // a copy's capacity is its size
  copied.positions.shrink_to_fit();
  ASSERT_EQ(copied.positions.capacity(), copied.positions.size());
  const RayScene a(shared), b(copied);
  EXPECT_TRUE(a.SharesPositions());
  EXPECT_FALSE(b.SharesPositions());
  Mesh far = shared;
  for (glm::vec3& p : far.positions) p += glm::vec3(1e5f, 0.0f, 0.0f);
  far.positions.reserve(far.positions.size() + 1);
  EXPECT_FALSE(RayScene(far).SharesPositions());

  View view;
  view.width = view.height = 128;
  const Camera camera = view.CameraFor(shared.Bounds());
  std::vector<RayHit> ha, hb;
  a.TraceCamera(camera, &ha);
  b.TraceCamera(camera, &hb);
  ASSERT_EQ(ha.size(), hb.size());
  size_t hits = 0, same_prim = 0;
  for (size_t i = 0; i < ha.size(); ++i) {
    ASSERT_EQ(std::isinf(ha[i].t), std::isinf(hb[i].t)) << i;
    if (std::isinf(ha[i].t)) continue;
    ++hits;
    same_prim += ha[i].prim == hb[i].prim;
    EXPECT_NEAR(ha[i].t, hb[i].t, 1e-4f * ha[i].t) << i;
  }
  EXPECT_GT(hits, 1500u);
  EXPECT_GE(double(same_prim), 0.999 * double(hits));  // a ray along a shared edge may differ
}

}  // namespace
}  // namespace campelo
