// Known answers for §3.5: a box on a plane under a 45° light casts a shadow as long as the box
// is high; percentage-closer filtering widens the penumbra monotonically with its kernel.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/color.h"
#include "render/frame/renderer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/media/shadow_map.h"
#include "render/scene/procedural.h"

namespace campelo {
namespace {

struct BoxScene {
  Mesh mesh;
  Camera camera;
  glm::vec3 to_light;
  float height = 1.0f;
  float face_x = 0.25f;  // the box's +x face; the shadow falls toward +x
};

BoxScene MakeBoxScene(int size) {
  BoxScene s;
  s.mesh = MakeGroundSquare(0.0f, 3.0f, 6);
  AppendMesh(s.mesh,
             MakeBox(glm::vec3(-0.25f, 0.0f, -0.25f), glm::vec3(s.face_x, s.height, 0.25f)));
  s.camera.eye = glm::vec3(0, 10, 0);
  s.camera.target = glm::vec3(0, 0, 0);
  s.camera.up = glm::vec3(0, 0, -1);
  s.camera.ortho_height = 4.0f;  // 4 world units across
  s.camera.width = s.camera.height = size;
  s.to_light = glm::normalize(glm::vec3(-1.0f, 1.0f, 0.0f));  // 45° above the horizontal, from -x
  return s;
}

// Where the shadow ends along the row through the box's centre, in world x.
float ShadowEndX(const RenderPasses& passes, const Camera& camera) {
  const int y = camera.height / 2;
  float end = -1e9f;
  for (int x = 0; x < camera.width; ++x) {
    if (passes.gbuffer.Covered(x, y) && passes.shadow.At(x, y) > 0.5f) {
      end = std::max(end, passes.gbuffer.Position(x, y).x);
    }
  }
  return end;
}

int PenumbraPixels(const RenderPasses& passes, const Camera& camera) {
  const int y = camera.height / 2;
  int count = 0;
  for (int x = camera.width / 2; x < camera.width; ++x) {
    const float s = passes.shadow.At(x, y);
    count += s > 0.02f && s < 0.98f;
  }
  return count;
}

TEST(Shadows, BoxUnder45DegreeLightCastsShadowAsLongAsItIsHigh) {
  const BoxScene scene = MakeBoxScene(400);  // 100 px per world unit
  Renderer renderer(scene.mesh);
  Style style;
  style.shadows.pcf_radius = 1;
  style.shading.model = ShadingModel::kSection3;  // §3.5 as written
  const RenderPasses passes = renderer.Render(scene.camera, scene.to_light, style);
  const float length = ShadowEndX(passes, scene.camera) - scene.face_x;
  const float pixel = scene.camera.ortho_height / scene.camera.height;
  EXPECT_NEAR(length, scene.height, 3.0f * pixel) << "shadow length " << length;
  // In front of the box (toward the light) the ground is lit.
  const int y = scene.camera.height / 2;
  EXPECT_LT(passes.shadow.At(scene.camera.width / 2 - 60, y), 0.01f);
  // Shadowed ground takes the ambient tone (§3.5): brightness 0.55.
  const int x_in = int((scene.face_x + 0.5f * scene.height) / pixel) + scene.camera.width / 2;
  EXPECT_NEAR(Luma(passes.shading.Rgb(x_in, y)), style.shading.ambient_brightness, 0.01f);
  // The media model lays the cast shadow as wash, and none on the lit ground.
  style.shading.model = ShadingModel::kMedia;
  const RenderPasses media = renderer.Render(scene.camera, scene.to_light, style);
  const float cast = style.wash.depth * style.wash.cast_shadow;
  EXPECT_NEAR(media.wash.At(x_in, y), cast, 0.35f * cast);
  EXPECT_LT(media.wash.At(scene.camera.width / 2 - 60, y), 0.02f);
}

TEST(Shadows, PcfWidensPenumbraMonotonically) {
  const BoxScene scene = MakeBoxScene(400);
  Renderer renderer(scene.mesh);
  int previous = -1, first = 0, last = 0;
  for (int radius : {0, 1, 2, 4, 6}) {
    Style style;
    style.shadows.pcf_radius = radius;
    const int penumbra =
        PenumbraPixels(renderer.Render(scene.camera, scene.to_light, style), scene.camera);
    EXPECT_GE(penumbra, previous) << "radius " << radius;
    if (radius == 0) first = penumbra;
    last = penumbra;
    previous = penumbra;
  }
  EXPECT_LE(first, 1);  // a hard shadow without filtering
  EXPECT_GE(last, 4);
}

// Each receiver counts the window's texels nearer the light than itself, once each: checked
// against a plain count at radii whose window fits one 8-texel load and one that does not, on a
// small map (every receiver lies within 8 texels of an edge) and a larger one, with texels
// across the whole 16-bit range (the upper half must compare as unsigned).
TEST(Shadows, PcfCountsEachTapOnceAtEveryRadius) {
  const BoxScene scene = MakeBoxScene(96);
  Renderer renderer(scene.mesh);
  Style style;
  style.shadows.bias_texels = 0.0f;
  style.shadows.slope_bias = 0.0f;  // the receiver's own depth: the count below is the spec
  const GBuffer& g = renderer.Render(scene.camera, scene.to_light, style).gbuffer;
  const RayScene rays(scene.mesh);
  std::mt19937 random(11);
  std::uniform_int_distribution<int> texel(0, 65535);
  for (const int viewport : {6, 40}) {
    ShadowMap map;
    BuildShadowMap(rays, scene.mesh.Bounds(), scene.to_light, viewport, viewport, style.shadows,
                   &map);
    for (uint16_t& q : map.depth) q = uint16_t(texel(random));
    const CameraFrame view = map.light_view.Frame();
    const int map_w = map.light_view.width, map_h = map.light_view.height;
    for (const int r : {0, 1, 2, 3, 4}) {
      style.shadows.pcf_radius = r;
      std::vector<float> shadow;
      FilteredShadow(g, map, style.shadows, &shadow);
      int compared = 0;
      for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x) {
          if (!g.Covered(x, y)) {
            ASSERT_EQ(shadow[g.Index(x, y)], 0.0f);
            continue;
          }
          const glm::vec3 p = view.Project(g.Position(x, y));
          const int cx = int(std::floor(p.x)), cy = int(std::floor(p.y));
          const float receiver = (p.z - map.depth_near) / map.depth_step;
          const int below = int(std::ceil(std::clamp(receiver, 0.0f, 65535.0f)));
          int failed = 0;
          for (int sy = cy - r; sy <= cy + r; ++sy)
            for (int sx = cx - r; sx <= cx + r; ++sx)
              if (sx >= 0 && sy >= 0 && sx < map_w && sy < map_h)
                failed += map.depth[size_t(sy) * map_w + sx] < below;
          ASSERT_EQ(shadow[g.Index(x, y)], float(failed) / float((2 * r + 1) * (2 * r + 1)))
              << "map " << map_w << ", radius " << r << ", pixel " << x << " " << y;
          ++compared;
        }
      EXPECT_GT(compared, g.width * g.height / 2);
    }
  }
}

}  // namespace
}  // namespace campelo
