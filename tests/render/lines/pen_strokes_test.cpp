// Pen strokes (render/lines/pen_strokes.h): a stroke's ends are thinner than its middle; a sphere
// lit from the left has its silhouette heavier on the right; long chains are split; density control
// drops the short interior fragments of Igea's hair and keeps the exterior contour; the paper
// preset keeps §3's uniform lines.
#include "render/lines/pen_strokes.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "render/frame/renderer.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

// A unit sphere, size² pixels, lit from `light` (reference camera frame).
RenderPasses RenderSphere(int size, const glm::vec3& light, Style style = {}) {
  const Mesh sphere = MakeSphere(glm::vec3(0.0f), 1.0f, 96, 192);
  View view;
  view.width = view.height = size;
  style.light.direction = light;
  return Renderer(sphere).Render(view, style);
}

TEST(PenStrokes, EndsThinnerThanTheMiddleAndLongChainsSplit) {
  // One long silhouette chain, in shade all round (the light behind the sphere).
  Style style;
  style.pen.wobble_px = 0;
  const RenderPasses p = RenderSphere(512, glm::vec3(0.0f, 0.0f, -1.0f), style);
  ASSERT_GT(p.pen_strokes.strokes.size(), 3u);  // the contour, split by length
  for (const Stroke& s : p.pen_strokes.strokes) {
    if (s.points.size() < 12) continue;
    const float middle = s.widths[s.widths.size() / 2];
    EXPECT_LT(s.widths.front(), 0.5f * middle);
    EXPECT_LT(s.widths.back(), 0.5f * middle);
  }
  float longest = 0;
  for (const Stroke& s : p.pen_strokes.strokes) {
    float length = 0;
    for (size_t k = 1; k < s.points.size(); ++k)
      length += glm::length(s.points[k] - s.points[k - 1]);
    longest = std::max(longest, length);
  }
  const float scale = 512.0f / style.lines.reference_height_px;
  EXPECT_LE(longest, 1.36f * style.pen.max_length_px * scale + 2.0f);
}

TEST(PenStrokes, SilhouetteHeavierOnTheShadeSide) {
  const glm::vec3 from_the_left(-1.0f, 0.0f, 0.3f);
  Style style;
  const RenderPasses p = RenderSphere(384, from_the_left, style);
  double left = 0, right = 0;
  for (int y = 0; y < 384; ++y)
    for (int x = 0; x < 384; ++x) (x < 192 ? left : right) += p.geometry_coverage.At(x, y);
  std::printf("silhouette ink: left (lit) %.1f, right (shade) %.1f\n", left, right);
  EXPECT_GT(right, 1.5 * left);
  // With the pen off (the paper's lines) both sides are alike.
  style.pen.enabled = false;
  const RenderPasses q = RenderSphere(384, from_the_left, style);
  left = right = 0;
  for (int y = 0; y < 384; ++y)
    for (int x = 0; x < 384; ++x) (x < 192 ? left : right) += q.geometry_coverage.At(x, y);
  EXPECT_NEAR(left / right, 1.0, 0.05);
}

TEST(PenStrokes, InkWeightFollowsTheLight) {
  const PenStyle pen;
  EXPECT_FLOAT_EQ(InkWeight(pen, -0.5f), pen.shade_weight);
  EXPECT_FLOAT_EQ(InkWeight(pen, 1.0f), pen.light_weight);
  EXPECT_GT(InkWeight(pen, 0.2f), InkWeight(pen, 0.6f));
}

TEST(PenStrokes, PaperPresetKeepsTheUniformLines) {
  const Mesh scene = MakeDefaultScene();
  View view;
  view.width = view.height = 200;
  const RenderPasses p = Renderer(scene).Render(view, PresetStyle("section3"));
  EXPECT_TRUE(p.pen_strokes.strokes.empty());
  EXPECT_FALSE(p.visible_lines.segments.empty());
}

TEST(PenStrokes, SharedDensityControlThinsTheHairKeepsTheContour) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  const Mesh igea = LoadMesh(testing::SharedPath("models/igea.ply"));
  Renderer renderer(igea);
  View view;
  view.width = view.height = 1024;
  Style style;
  style.pen.light_weight = 1.0f;  // no line lost in the light: density alone decides
  style.pen.density_target = 0;
  const RenderPasses off = renderer.Render(view, style);
  style.pen.density_target = PresetStyle("campelo").pen.density_target;
  const RenderPasses on = renderer.Render(view, style);
  // The hair: the top third of the figure's box.
  std::vector<cv::Point> covered;
  for (int y = 0; y < 1024; ++y)
    for (int x = 0; x < 1024; ++x)
      if (off.gbuffer.Covered(x, y)) covered.emplace_back(x, y);
  const cv::Rect box = cv::boundingRect(covered);
  const cv::Rect hair(box.x, box.y, box.width, box.height / 3);
  auto short_interior = [&](const RenderPasses& p, float max_length = 8.0f) {
    int n = 0;
    for (size_t s = 0; s < p.pen_strokes.strokes.size(); ++s) {
      const Stroke& k = p.pen_strokes.strokes[s];
      if (IsExteriorContour(k, p.gbuffer) ||
          !hair.contains(cv::Point(k.points[0].x, k.points[0].y)))
        continue;
      float length = 0;
      for (size_t i = 1; i < k.points.size(); ++i)
        length += glm::length(k.points[i] - k.points[i - 1]);
      n += length <= max_length;
    }
    return n;
  };
  std::printf("short interior strokes in the hair: %d off, %d on (<= 2 px: %d, %d)\n",
              short_interior(off), short_interior(on), short_interior(off, 2.0f),
              short_interior(on, 2.0f));
  // The exterior contour: the coverage of silhouette and border strokes.
  auto contour = [](const RenderPasses& p) {
    Image c(1024, 1024, 1, 0.0f);
    std::vector<Stroke> strokes;
    for (size_t s = 0; s < p.pen_strokes.strokes.size(); ++s)
      if (IsExteriorContour(p.pen_strokes.strokes[s], p.gbuffer))
        strokes.push_back(p.pen_strokes.strokes[s]);
    RasterizeStrokes(strokes, &c);
    double sum = 0;
    for (float v : c.pixels) sum += v;
    return sum;
  };
  const double contour_off = contour(off), contour_on = contour(on);
  std::printf("exterior contour ink %.0f without density control, %.0f with\n", contour_off,
              contour_on);
  // Igea's hair is a mass of tiny interior pieces (inner silhouettes of the curls): at least
  // three in four of those of 2 px or less go, and the exterior contour stays.
  const int before = short_interior(off, 2.0f), after = short_interior(on, 2.0f);
  ASSERT_GT(before, 50);
  EXPECT_LE(4 * after, before);
  EXPECT_GE(contour_on, 0.95 * contour_off);
}

}  // namespace
}  // namespace campelo
