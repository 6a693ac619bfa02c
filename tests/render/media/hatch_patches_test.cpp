// Hatching in sets that follow the form (render/media/hatch_patches.h). Known answers on analytic
// shapes: a cylinder's patches find its axis and a sphere's find none; on a cylinder lit from the
// side the white sets run around it (cross-contour) within 10° whatever the hand's angle, and
// without the form they run at the hand's angle (so the measure sees a direction); their spacing
// grows toward the shade (nested sets); a sphere's highlight gets parallel sets, not rings.
#include "render/media/hatch_patches.h"

#include <campelo/style.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/frame/renderer.h"
#include "render/scene/procedural.h"

namespace campelo {
namespace {

constexpr float kPi = 3.14159265f;

// An open vertical cylinder (axis y) of `radius` and `height`, counter-clockwise outward.
Mesh MakeCylinder(float radius, float height, int rings, int segments) {
  Mesh m;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const float a = 2.0f * kPi * float(s) / float(segments);
      m.positions.push_back(glm::vec3(radius * std::sin(a), height * (float(r) / rings - 0.5f),
                                      radius * std::cos(a)));
    }
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = uint32_t(r * segments + s),
                     b = uint32_t(r * segments + (s + 1) % segments);
      const uint32_t c = a + uint32_t(segments), d = b + uint32_t(segments);
      m.triangles.push_back(glm::uvec3(a, b, d));
      m.triangles.push_back(glm::uvec3(a, d, c));
    }
  return m;
}

// The white sets laid in patches that follow the form, the isophote strokes off.
Style PatchedWhite(float form, float hand_angle_deg) {
  Style style = PresetStyle("campelo");
  style.heightening.hatch_patch_px = 110.0f;
  style.heightening.hatch_form = form;
  style.heightening.hatch_angle_deg = hand_angle_deg;
  style.heightening.hatch_cross = 0.0f;
  style.heightening.hatch_patch_jitter_deg = 0.0f;
  style.heightening.density = 0.0f;
  return style;
}

// The strokes' direction, degrees in [0, 180) counter-clockwise from the image's x axis, over
// the pixels of `coverage` inside [x0, x1) × [y0, y1): the structure tensor's least eigenvector
// (a stroke's gradient points across it). *coherence: 0 (no direction) .. 1 (all one way).
double StrokeAngleDeg(const Image& coverage, int x0, int y0, int x1, int y1,
                      double* coherence = nullptr) {
  double jxx = 0, jxy = 0, jyy = 0;
  for (int y = std::max(y0, 1); y < std::min(y1, coverage.height - 1); ++y)
    for (int x = std::max(x0, 1); x < std::min(x1, coverage.width - 1); ++x) {
      const double gx = 0.5 * (coverage.At(x + 1, y) - coverage.At(x - 1, y));
      const double gy = 0.5 * (coverage.At(x, y + 1) - coverage.At(x, y - 1));
      jxx += gx * gx, jxy += gx * gy, jyy += gy * gy;
    }
  // The gradient's main direction (image y down), then the stroke at right angles to it.
  const double across = 0.5 * std::atan2(2.0 * jxy, jxx - jyy);
  if (coherence) {
    const double gap = std::sqrt((jxx - jyy) * (jxx - jyy) + 4.0 * jxy * jxy);
    *coherence = jxx + jyy > 0 ? gap / (jxx + jyy) : 0.0;
  }
  double along = -(across + 0.5 * kPi) * 180.0 / kPi;  // counter-clockwise, y up
  along = std::fmod(along + 360.0, 180.0);
  return along;
}

double AngleApart(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 180.0);
  return std::min(d, 180.0 - d);
}

View Front(int size) {
  View view;
  view.width = view.height = size;
  return view;
}

TEST(HatchPatches, ACylinderFindsItsAxisAndASphereNone) {
  const Mesh cylinder = MakeCylinder(1.0f, 4.0f, 64, 128);
  HatchPatches patches;
  BuildHatchPatches(cylinder, 0.6f, glm::vec3(0.0f), 7u, &patches);
  ASSERT_FALSE(patches.Empty());
  ASSERT_EQ(patches.face_patches.size(), cylinder.triangles.size());
  // Patches cut as small slivers by their cells bend too little to tell: the hand takes them.
  // Those holding a fair share of the surface (a third of a cell's cross-section) find the axis.
  int curved = 0;
  for (const HatchPatches::Patch& p : patches.patches) {
    if (p.area < 0.33f * 0.6f * 0.6f) continue;
    EXPECT_GT(std::abs(p.axis.y), std::cos(glm::radians(5.0f)));
    EXPECT_GT(p.anisotropy, 0.8f);
    ++curved;
  }
  EXPECT_GT(curved, 20);

  const Mesh sphere = MakeSphere(glm::vec3(0.0f), 1.0f, 96, 192);
  BuildHatchPatches(sphere, 0.4f, glm::vec3(0.0f), 7u, &patches);
  ASSERT_FALSE(patches.Empty());
  for (const HatchPatches::Patch& p : patches.patches) EXPECT_LT(p.anisotropy, 0.25f);
}

TEST(HatchPatches, NoCellsMeansNoPatches) {
  HatchPatches patches;
  BuildHatchPatches(MakeSphere(glm::vec3(0.0f), 1.0f, 8, 16), 0.0f, glm::vec3(0.0f), 1u, &patches);
  EXPECT_TRUE(patches.Empty());
  EXPECT_TRUE(patches.face_patches.empty());
}

// A vertical cylinder lit from the right and a little in front, seen from the front.
struct LitCylinder {
  Mesh mesh = MakeCylinder(1.0f, 4.0f, 96, 192);
  Renderer renderer{mesh};
  const RenderPasses* passes = nullptr;
  const Image& WhiteFor(Style style) {
    style.light.direction = glm::normalize(glm::vec3(0.8f, 0.15f, 0.6f));
    passes = &renderer.Render(Front(512), style);
    return renderer.buffers().white_hatching;
  }
};

// The covered box of the white where it is laid: its columns and rows with any white.
void WhiteBox(const Image& white, int* x0, int* y0, int* x1, int* y1) {
  *x0 = white.width, *y0 = white.height, *x1 = 0, *y1 = 0;
  for (int y = 0; y < white.height; ++y)
    for (int x = 0; x < white.width; ++x)
      if (white.At(x, y) > 0.05f)
        *x0 = std::min(*x0, x), *x1 = std::max(*x1, x + 1), *y0 = std::min(*y0, y),
        *y1 = std::max(*y1, y + 1);
}

TEST(WhiteHatchingSets, OnACylinderLitFromTheSideTheyRunAroundIt) {
  LitCylinder scene;
  for (const float hand : {20.0f, 45.0f, 70.0f}) {
    const Image& white = scene.WhiteFor(PatchedWhite(1.0f, hand));
    int x0, y0, x1, y1;
    WhiteBox(white, &x0, &y0, &x1, &y1);
    ASSERT_GT(x1 - x0, 20) << "hand " << hand;
    // Away from the ends, where the cylinder's rim turns the sections.
    const int top = y0 + (y1 - y0) / 4, bottom = y1 - (y1 - y0) / 4;
    const double angle = StrokeAngleDeg(white, x0, top, x1, bottom);
    EXPECT_LE(AngleApart(angle, 0.0), 10.0) << "hand " << hand << ": " << angle;
  }
  // Without the form the sets keep the hand's angle: the measure sees a direction.
  const Image& white = scene.WhiteFor(PatchedWhite(0.0f, 45.0f));
  int x0, y0, x1, y1;
  WhiteBox(white, &x0, &y0, &x1, &y1);
  const double angle = StrokeAngleDeg(white, x0, y0 + (y1 - y0) / 4, x1, y1 - (y1 - y0) / 4);
  EXPECT_LE(AngleApart(angle, 45.0), 12.0) << angle;
}

TEST(WhiteHatchingSets, TheirSpacingGrowsTowardTheShade) {
  LitCylinder scene;
  Style style = PatchedWhite(1.0f, 20.0f);
  const Image& white = scene.WhiteFor(style);
  const Image& share = scene.passes->heightening_share;
  int x0, y0, x1, y1;
  WhiteBox(white, &x0, &y0, &x1, &y1);
  const int top = y0 + (y1 - y0) / 4, bottom = y1 - (y1 - y0) / 4;
  // Per column: the strokes crossing it (runs of white) and the share at its middle; columns
  // binned by that share, from full light toward the shade.
  constexpr int kBins = 4;
  const float edges[kBins + 1] = {1.01f, 0.95f, 0.7f, 0.45f, 0.2f};
  double strokes[kBins] = {}, rows[kBins] = {};
  for (int x = x0; x < x1; ++x) {
    const float s = share.At(x, (top + bottom) / 2);
    int bin = 0;
    while (bin < kBins && !(s < edges[bin] && s >= edges[bin + 1])) ++bin;
    if (bin == kBins) continue;
    bool in_stroke = false;
    for (int y = top; y < bottom; ++y) {
      const bool on = white.At(x, y) > 0.3f;
      if (on && !in_stroke) strokes[bin] += 1;
      in_stroke = on;
    }
    rows[bin] += bottom - top;
  }
  double spacing[kBins];
  for (int b = 0; b < kBins; ++b) {
    ASSERT_GT(strokes[b], 0) << "bin " << b;
    spacing[b] = rows[b] / strokes[b];
  }
  // Never closer toward the shade (within the count's noise), and far apart at its edge.
  for (int b = 1; b < kBins; ++b) EXPECT_GT(spacing[b], 0.9 * spacing[b - 1]) << "bin " << b;
  EXPECT_GT(spacing[kBins - 1], 2.0 * spacing[0]);
}

TEST(WhiteHatchingSets, ASpheresHighlightGetsParallelSetsNotRings) {
  const Mesh sphere = MakeSphere(glm::vec3(0.0f), 1.0f, 128, 256);
  Renderer renderer(sphere);
  Style style = PatchedWhite(1.0f, 20.0f);
  style.heightening.hatch_patch_jitter_deg = 8.0f;
  renderer.Render(Front(512), style);
  const Image& white = renderer.buffers().white_hatching;
  // Each 32 px block with white: its strokes' direction; rings would turn through 180°.
  double c = 0, s = 0;
  int blocks = 0;
  for (int by = 0; by + 32 <= 512; by += 32)
    for (int bx = 0; bx + 32 <= 512; bx += 32) {
      double white_sum = 0;
      for (int y = by; y < by + 32; ++y)
        for (int x = bx; x < bx + 32; ++x) white_sum += white.At(x, y);
      if (white_sum < 40.0) continue;
      double coherence = 0;
      const double a = StrokeAngleDeg(white, bx, by, bx + 32, by + 32, &coherence);
      if (coherence < 0.3) continue;
      c += std::cos(2.0 * a * kPi / 180.0), s += std::sin(2.0 * a * kPi / 180.0);
      ++blocks;
    }
  ASSERT_GT(blocks, 8);
  // The mean resultant length of the doubled angles: 1 all parallel, 0 for rings.
  EXPECT_GT(std::hypot(c, s) / blocks, 0.85);
}

}  // namespace
}  // namespace campelo
