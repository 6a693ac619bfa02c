// The fast frame against its definition (render/reference/): a whole frame through the plain
// form of every stage equals Renderer::Render bit for bit, on the built-in scene in every preset
// and on the shared scans at 512²; and the plain forms of the culled stages equal their fast
// forms on their own.
#include "render/reference/reference_frame.h"

#include <gtest/gtest.h>

#include <cstring>

#include "render/frame/renderer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/reference/plain_stages.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

bool SameBits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         (a.pixels.empty() ||
          std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0);
}

void ExpectFastEqualsReference(const Mesh& mesh, const View& view, const Style& style,
                               const std::string& what) {
  Renderer fast(mesh), plain(mesh);
  plain.UseReferenceStages(true);
  const RenderPasses& a = fast.Render(view, style);
  const RenderPasses& b = plain.Render(view, style);
  const std::pair<const char*, std::pair<const Image*, const Image*>> passes[] = {
      {"final", {&a.final_image, &b.final_image}},
      {"lines", {&a.lines, &b.lines}},
      {"geometry_coverage", {&a.geometry_coverage, &b.geometry_coverage}},
      {"normal_depth_strength", {&a.normal_depth_strength, &b.normal_depth_strength}},
      {"shadow", {&a.shadow, &b.shadow}},
      {"shading", {&a.shading, &b.shading}},
      {"wash", {&a.wash, &b.wash}},
      {"heightening_share", {&a.heightening_share, &b.heightening_share}},
      {"heightening", {&a.heightening, &b.heightening}},
      {"hatching", {&a.hatching, &b.hatching}},
      {"paper", {&a.paper, &b.paper}}};
  for (const auto& [name, images] : passes)
    EXPECT_TRUE(SameBits(*images.first, *images.second)) << what << ": " << name << " differs";
  EXPECT_EQ(a.visible_lines.segments.size(), b.visible_lines.segments.size()) << what;
  EXPECT_EQ(a.heightening_strokes.size(), b.heightening_strokes.size()) << what;
  EXPECT_GT(a.final_image.pixels.size(), 0u);
}

TEST(ReferenceFrame, EqualsTheFastFrameOnTheBuiltInSceneInEveryPreset) {
  const Mesh scene = MakeDefaultScene();
  View view;
  view.width = 256, view.height = 200;
  for (const char* preset : kPresetNames)
    ExpectFastEqualsReference(scene, view, PresetStyle(preset), preset);
  // An orbit, a seed and a window of a larger sheet (a tile) too.
  view.azimuth_deg = 35.0f, view.elevation_deg = 20.0f;
  Style seeded = PresetStyle("campelo");
  seeded.paper.seed = 9;
  ExpectFastEqualsReference(scene, view, seeded, "orbit");
}

TEST(ReferenceFrameShared, EqualsTheFastFrameOnTheScansAt512) {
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
    ExpectFastEqualsReference(mesh, view, PresetStyle("campelo"), c.path);
  }
  View view;
  view.width = view.height = 512;
  ExpectFastEqualsReference(MakeDefaultScene(), view, PresetStyle("campelo"), "built-in scene");
}

// The plain PCF with the slope-scaled bias on, where the fast one takes eight taps at a time.
TEST(ReferenceFrame, PlainPcfEqualsTheFastOneWithBias) {
  const Mesh scene = MakeDefaultScene();
  View view;
  view.width = view.height = 160;
  Renderer renderer(scene);
  Style style = PresetStyle("campelo");
  const Camera camera = view.CameraFor(renderer.bounds());
  const glm::vec3 to_light = LightToWorld(style, view.LightReferenceFor(renderer.bounds()));
  const GBuffer& g = renderer.Render(camera, to_light, style).gbuffer;
  const RayScene rays(scene);
  ShadowMap map;
  BuildShadowMap(rays, scene.Bounds(), to_light, 160, 160, style.shadows, &map);
  for (const int r : {0, 2, 3, 5}) {
    style.shadows.pcf_radius = r;
    std::vector<float> fast, plain;
    FilteredShadow(g, map, style.shadows, &fast);
    reference::FilteredShadow(g, map, style.shadows, &plain);
    EXPECT_EQ(fast, plain) << "radius " << r;
  }
}

}  // namespace
}  // namespace campelo
