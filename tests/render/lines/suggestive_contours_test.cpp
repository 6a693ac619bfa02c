// Suggestive contours (render/lines/suggestive_contours.h): a Gaussian bump seen from above has
// one, a ring where its flank is steepest (n·v lowest); a sphere, whose n·v only falls toward the
// contour, has none; off by default and in every preset.
#include "render/lines/suggestive_contours.h"

#include <campelo/style.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "render/gbuffer/gbuffer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/scene/procedural.h"

namespace campelo {
namespace {

constexpr float kSigma = 0.3f, kHeight = 0.3f;

// z = kHeight · exp(−r² / 2σ²) over [−1, 1]², n × n quads.
Mesh GaussianBump(int n) {
  Mesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = -1.0f + 2.0f * i / n, y = -1.0f + 2.0f * j / n;
      mesh.positions.emplace_back(x, y,
                                  kHeight * std::exp(-(x * x + y * y) / (2 * kSigma * kSigma)));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
  return mesh;
}

Camera TopView(int size) {
  Camera camera;
  camera.eye = {0, 0, 5};
  camera.target = {0, 0, 0};
  camera.up = {0, 1, 0};
  camera.ortho_height = 2.0f;
  camera.width = camera.height = size;
  return camera;
}

Image Suggestive(const Mesh& mesh, const Camera& camera, bool on) {
  RayScene scene(mesh);
  const GBuffer g = RenderGBuffer(scene, mesh, camera, 180.0f);
  LineStyle style;
  style.suggestive = on;
  style.suggestive_radius_px = 60.0f;  // the bump's flank is broad: 30 px across at 512²
  style.suggestive_threshold = 0.01f;
  Image strength(camera.width, camera.height, 1), a, b;
  SuggestiveContours(g, camera, style, float(camera.height) / style.reference_height_px, &strength,
                     &a, &b);
  return strength;
}

TEST(SuggestiveContours, ABumpHasARingWhereItsFlankIsSteepest) {
  const int size = 512;
  const Image s = Suggestive(GaussianBump(256), TopView(size), true);
  const float pixel = 2.0f / size;
  double weight = 0, radius = 0;
  int bins[36] = {};
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float v = s.At(x, y);
      if (v <= 0) continue;
      const float wx = (x + 0.5f) * pixel - 1.0f, wy = 1.0f - (y + 0.5f) * pixel;
      const float r = std::hypot(wx, wy);
      weight += v, radius += v * r;
      if (std::abs(r - kSigma) < 0.25f * kSigma)
        ++bins[int((std::atan2(wy, wx) + M_PI) / (2 * M_PI) * 36) % 36];
    }
  ASSERT_GT(weight, 50.0);
  EXPECT_NEAR(radius / weight, kSigma, 0.15 * kSigma);  // the inflection of the Gaussian
  int covered = 0;
  for (int b : bins) covered += b > 0;
  std::printf("bump: suggestive ink at mean radius %.3f (sigma %.3f), %d of 36 directions\n",
              radius / weight, kSigma, covered);
  EXPECT_GE(covered, 32);  // all the way round
  // Off: nothing.
  const Image off = Suggestive(GaussianBump(256), TopView(size), false);
  for (float v : off.pixels) ASSERT_EQ(v, 0.0f);
}

TEST(SuggestiveContours, ASphereHasNone) {
  const Image s = Suggestive(MakeSphere(glm::vec3(0), 0.8f, 96, 192), TopView(512), true);
  size_t lit = 0;
  for (float v : s.pixels) lit += v > 0;
  EXPECT_LT(lit, 10u);
}

// The default draws interior features; the other presets keep the lines they had.
TEST(SuggestiveContours, OnInTheDefaultStyleOnlyOffInTheOtherPresets) {
  for (const char* preset : kPresetNames)
    EXPECT_EQ(PresetStyle(preset).lines.suggestive, std::string(preset) == "campelo") << preset;
}

}  // namespace
}  // namespace campelo
