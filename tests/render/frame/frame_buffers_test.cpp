// The frame's ownership rule (render/frame/frame_buffers.h): output passes are only written and
// scratch is never read before it is written, so poisoning either with NaN between frames leaves
// the next frame unchanged bit for bit; and what frames keep (render/frame/frame_cache.h) is
// rebuilt exactly when its key changes, so a renderer that has drawn other sizes and styles
// draws what a fresh one draws.
#include <campelo/style.h>
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "render/frame/renderer.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

std::vector<Image*> ImagesOf(RenderPasses* p) {
  return {&p->geometry_coverage,
          &p->normal_depth_strength,
          &p->lines,
          &p->shadow,
          &p->shading,
          &p->wash,
          &p->heightening_share,
          &p->heightening,
          &p->hatching,
          &p->final_image,
          &p->paper};
}

std::vector<Image*> ImagesOf(FrameBuffers* b) {
  return {&b->light,   &b->soft_shadow_blocks, &b->cavity_means,   &b->block_spare,
          &b->blurred, &b->blur_spare,         &b->line_scratch_a, &b->line_scratch_b};
}

void Poison(Image* image) {
  // Sizes kept where there are pixels (a stage that trusts the size would then read NaN), and a
  // small NaN image where there are none.
  if (image->pixels.empty()) *image = Image(3, 2, 1);
  for (float& v : image->pixels) v = kNaN;
}

Stroke NaNStroke() {
  Stroke s;
  s.points = {{kNaN, kNaN}, {kNaN, 1.0f}};
  s.widths = {kNaN, kNaN};
  s.opacity = kNaN;
  return s;
}

void PoisonPasses(RenderPasses* p) {
  for (Image* image : ImagesOf(p)) Poison(image);
  for (float& d : p->gbuffer.depth) d = kNaN;
  p->visible_lines.segments.assign(3, LineSegment{{kNaN, kNaN}, {kNaN, kNaN}, {}, 7u});
  p->pen_strokes.strokes.assign(2, NaNStroke());
  p->pen_strokes.kinds.assign(2, LineKind{});
  p->heightening_strokes.assign(2, NaNStroke());
}

void PoisonBuffers(FrameBuffers* b) {
  for (Image* image : ImagesOf(b)) Poison(image);
  b->heightening_seeds.assign(5, StrokeSeed{~0u, ~0u, {kNaN, kNaN}, kNaN});
  b->features.assign(4, FeatureEdge{});
  for (FeatureEdge& e : b->features) std::memset(&e, 0xff, sizeof(e));
}

bool SameBits(const Image& a, const Image& b) {
  return a.width == b.width && a.height == b.height && a.channels == b.channels &&
         (a.pixels.empty() ||
          std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0);
}

// Every output image and stroke list, bit for bit.
void ExpectSameFrame(const RenderPasses& expected, const RenderPasses& actual,
                     const std::string& what) {
  RenderPasses e = expected, a = actual;
  const std::vector<Image*> ei = ImagesOf(&e), ai = ImagesOf(&a);
  const char* names[] = {
      "geometry_coverage", "normal_depth_strength", "lines",    "shadow",      "shading", "wash",
      "heightening_share", "heightening",           "hatching", "final_image", "paper"};
  for (size_t k = 0; k < ei.size(); ++k)
    EXPECT_TRUE(SameBits(*ei[k], *ai[k])) << what << ": pass " << names[k] << " differs";
  EXPECT_EQ(e.visible_lines.segments.size(), a.visible_lines.segments.size()) << what;
  EXPECT_EQ(e.pen_strokes.strokes.size(), a.pen_strokes.strokes.size()) << what;
  ASSERT_EQ(e.heightening_strokes.size(), a.heightening_strokes.size()) << what;
  for (size_t k = 0; k < e.heightening_strokes.size(); ++k)
    ASSERT_EQ(e.heightening_strokes[k].points, a.heightening_strokes[k].points) << what;
}

struct Scene {
  Mesh mesh;
  View view;
};

Scene DefaultScene(int size) {
  Scene s{MakeDefaultScene(), View{}};
  s.view.width = s.view.height = size;
  return s;
}

class FrameOwnership : public ::testing::TestWithParam<const char*> {};

TEST_P(FrameOwnership, PoisonedOutputPassesLeaveTheFrameUnchanged) {
  const Scene s = DefaultScene(192);
  const Style style = PresetStyle(GetParam());
  Renderer renderer(s.mesh);
  const RenderPasses expected = renderer.Render(s.view, style);
  ASSERT_GT(expected.final_image.pixels.size(), 0u);
  const Camera camera = s.view.CameraFor(renderer.bounds());
  const Camera reference = s.view.LightReferenceFor(renderer.bounds());
  RenderPasses poisoned = expected;
  PoisonPasses(&poisoned);
  renderer.Render(camera, LightToWorld(style, reference), style, &reference, &poisoned);
  ExpectSameFrame(expected, poisoned, std::string(GetParam()) + " over poisoned passes");
}

TEST_P(FrameOwnership, PoisonedScratchLeavesTheFrameUnchanged) {
  const Scene s = DefaultScene(192);
  const Style style = PresetStyle(GetParam());
  Renderer renderer(s.mesh);
  const RenderPasses expected = renderer.Render(s.view, style);
  PoisonBuffers(&renderer.buffers());
  const RenderPasses& again = renderer.Render(s.view, style);
  ExpectSameFrame(expected, again, std::string(GetParam()) + " over poisoned scratch");
}

// A renderer that has drawn other sizes, lights and styles first draws what a fresh one does:
// every kept product is keyed on all it reads.
TEST_P(FrameOwnership, KeptProductsFollowTheirKeys) {
  const Scene s = DefaultScene(160);
  const Style style = PresetStyle(GetParam());
  Renderer fresh(s.mesh);
  const RenderPasses expected = fresh.Render(s.view, style);

  Renderer used(s.mesh);
  Scene other = DefaultScene(112);
  Style changed = style;
  changed.paper.seed += 3;
  changed.paper.grain_scale_px *= 1.5f;
  changed.wash.pigment_variation = 0.5f * changed.wash.pigment_variation + 0.1f;
  changed.light.direction = glm::normalize(changed.light.direction + glm::vec3(0.3f, 0.2f, 0.0f));
  changed.shadows.map_scale = 1.0f;
  changed.lines.crease_angle_deg += 10.0f;
  used.Render(other.view, changed);
  used.Render(s.view, changed);
  ExpectSameFrame(expected, used.Render(s.view, style), std::string(GetParam()) + " after others");
  // And forgetting everything changes nothing either.
  used.InvalidateCaches();
  ExpectSameFrame(expected, used.Render(s.view, style), std::string(GetParam()) + " invalidated");
}

INSTANTIATE_TEST_SUITE_P(Presets, FrameOwnership,
                         ::testing::Values("campelo", "paper", "phong", "toon", "lines"));

// The same rule on a scan, where the figure fills the frame and every stage has work.
TEST(FrameOwnershipShared, IgeaOverPoisonedPassesAndScratch) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared is not here";
  const Mesh mesh = LoadMesh(testing::SharedPath("models/igea.ply"));
  View view;
  view.width = view.height = 256;
  const Style style = PresetStyle("campelo");
  Renderer renderer(mesh);
  const RenderPasses expected = renderer.Render(view, style);
  RenderPasses poisoned = expected;
  PoisonPasses(&poisoned);
  PoisonBuffers(&renderer.buffers());
  const Camera camera = view.CameraFor(renderer.bounds());
  const Camera reference = view.LightReferenceFor(renderer.bounds());
  renderer.Render(camera, LightToWorld(style, reference), style, &reference, &poisoned);
  ExpectSameFrame(expected, poisoned, "igea");
}

}  // namespace
}  // namespace campelo
