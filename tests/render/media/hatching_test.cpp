// Pen hatching in the shade (render/media/hatching.h). Known answers on a plane facing the eye: the
// lines run at the hand's angle and lie hatching.spacing_px apart; no ink where the wash is
// below the threshold and more as it deepens; the crossing layer only in the deepest shade;
// each stroke's ends thinner than its middle; the strokes fixed to the model when the camera
// moves. The restraint: with it no hatched pixel is darker than the full wash (paper §1.1), a
// pen line under the hatching keeps its own tone. Through the renderer: only on a sphere's shade
// side, and none in the paper preset.
#include "render/media/hatching.h"

#include <campelo/style.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/color.h"
#include "core/image.h"
#include "render/composite/composite.h"
#include "render/frame/renderer.h"
#include "render/scene/procedural.h"

namespace campelo {
namespace {

constexpr int kSize = 160;

// An orthographic camera over the plane z = 0, one pixel = 1/80 world units.
Camera PlaneCamera(float pan_x = 0.0f) {
  Camera c;
  c.width = c.height = kSize;
  c.ortho_height = 2.0f;
  c.eye = glm::vec3(pan_x, 0.0f, 5.0f);
  c.target = glm::vec3(pan_x, 0.0f, 0.0f);
  return c;
}

// The G-buffer of the plane z = 0 seen by `camera`.
GBuffer PlaneGBuffer(const Camera& camera) {
  GBuffer g;
  g.width = camera.width, g.height = camera.height;
  const size_t n = size_t(g.width) * g.height;
  g.depth.resize(n);
  g.normal.assign(n, glm::vec3(0, 0, 1));
  g.prim.assign(n, 0);
  const CameraFrame frame = camera.Frame();
  g.frame = frame;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const Ray r = frame.PrimaryRay(x + 0.5f, y + 0.5f);
      const float t = -r.origin.z / r.direction.z;  // onto the plane z = 0
      g.depth[g.Index(x, y)] = glm::dot(r.origin + t * r.direction - frame.eye, frame.forward);
    }
  return g;
}

// Plain, continuous, untapered lines: every stroke drawn, no gaps, no waver, no crossing.
HatchingStyle PlainLines(float angle_deg) {
  HatchingStyle s;
  s.angle_deg = angle_deg;
  s.density = 1.0f;
  s.gap = 0.0f;
  s.taper = 0.0f;
  s.wobble_px = 0.0f;
  s.cross = 0.0f;
  s.opacity = 1.0f;
  s.width_px = 1.5f;
  s.spacing_px = 8.0f;
  s.threshold = 0.0f;
  s.softness = 0.01f;
  return s;
}

Image Hatch(const Camera& camera, const Camera& reference, const HatchingStyle& style,
            const Image& wash, uint32_t seed = 7u, const HatchRestraint& restraint = {}) {
  const HatchGeometry geo = MakeHatchGeometry(style, reference, glm::vec3(0.0f), 2.0f / kSize);
  Image out;
  LayHatching(PlaneGBuffer(camera), camera, wash, geo, style, restraint, 1.0f, seed, &out);
  return out;
}

Image Uniform(float v) { return Image(kSize, kSize, 1, v); }

// The ink's line direction in the image (y up), degrees: the angle whose projection of the ink
// across it is sharpest (the peak of the Radon transform), searched in 0.1° steps about `guess`.
double LineAngleDeg(const Image& ink, double guess) {
  double best = guess, best_sharpness = -1;
  for (double a = guess - 10; a <= guess + 10; a += 0.1) {
    const double r = glm::radians(a);
    std::vector<double> bins(4 * 4 * kSize, 0.0);  // quarter-pixel bins of the normal coordinate
    for (int y = 0; y < ink.height; ++y)
      for (int x = 0; x < ink.width; ++x) {
        const double u = -(x + 0.5) * std::sin(r) + (kSize - y - 0.5) * std::cos(r);
        bins[size_t(std::floor(4 * (u + 2 * kSize)))] += ink.At(x, y);
      }
    double sharpness = 0;
    for (double b : bins) sharpness += b * b;
    if (sharpness > best_sharpness) best_sharpness = sharpness, best = a;
  }
  return best;
}

TEST(Hatching, ParallelLinesAtTheHandsAngleAndSpacing) {
  const Camera camera = PlaneCamera();
  for (float angle : {0.0f, 30.0f, 55.0f, -40.0f}) {
    const Image ink = Hatch(camera, camera, PlainLines(angle), Uniform(1.0f));
    EXPECT_NEAR(LineAngleDeg(ink, angle + 4.0), angle, 0.3) << angle;
  }
  // Horizontal lines: the rows' ink peaks lie spacing_px apart, each line as wide as asked.
  const HatchingStyle style = PlainLines(0.0f);
  const Image ink = Hatch(camera, camera, style, Uniform(1.0f));
  std::vector<double> rows(kSize, 0.0);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) rows[y] += ink.At(x, y) / kSize;
  std::vector<double> centres;
  for (int y = 0; y < kSize;) {
    if (rows[y] < 0.05) {
      ++y;
      continue;
    }
    const int begin = y;
    double mass = 0, moment = 0;
    for (; y < kSize && rows[y] >= 0.05; ++y) mass += rows[y], moment += rows[y] * y;
    if (begin == 0 || y == kSize) continue;   // cut by the image's edge
    EXPECT_NEAR(mass, style.width_px, 0.02);  // the ink across one line: its width
    centres.push_back(moment / mass);
  }
  ASSERT_GE(centres.size(), 18u);
  for (size_t k = 1; k < centres.size(); ++k)
    EXPECT_NEAR(centres[k] - centres[k - 1], style.spacing_px, 0.02);
}

TEST(Hatching, FollowsTheShadeAndCrossesOnlyInTheDeepest) {
  const Camera camera = PlaneCamera();
  HatchingStyle style;  // the default strokes
  style.cross = 0.0f;
  // Wash rising from 0 on the left to 1 on the right.
  Image wash(kSize, kSize, 1);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) wash.At(x, y) = float(x) / (kSize - 1);
  const Image ink = Hatch(camera, camera, style, wash);
  auto mean_ink = [&](const Image& im, float lo, float hi) {
    double sum = 0;
    int n = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        if (wash.At(x, y) >= lo && wash.At(x, y) < hi) sum += im.At(x, y), ++n;
    return sum / std::max(n, 1);
  };
  EXPECT_EQ(mean_ink(ink, 0.0f, style.threshold), 0.0);
  const double light = mean_ink(ink, style.threshold, style.threshold + 0.15f);
  const double middle = mean_ink(ink, style.threshold + 0.15f, style.threshold + 0.3f);
  const double deep = mean_ink(ink, style.threshold + style.softness, 1.01f);
  std::printf("mean hatching ink: %.3f, %.3f, %.3f from the lightest shade to the deepest\n", light,
              middle, deep);
  EXPECT_LT(light, middle);
  EXPECT_LT(middle, deep);
  // In full shade: ink = width / spacing × opacity × density × (1 − gap) × (1 − taper), the
  // share of a line the strokes cover times the mean of their tapered width.
  const double expected = style.width_px / style.spacing_px * style.opacity * style.density *
                          (1.0 - style.gap) * (1.0 - style.taper);
  EXPECT_NEAR(deep, expected, 0.2 * expected);
  // The crossing layer adds ink only where the hatching share is above 0.7.
  style.cross = 1.0f;
  const Image crossed = Hatch(camera, camera, style, wash);
  const float start = style.threshold + 0.5f * style.softness;  // share 0.5 lies here
  double before = 0, after = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double added = crossed.At(x, y) - ink.At(x, y);
      EXPECT_GE(added, -1e-6);
      (wash.At(x, y) < start ? before : after) += added;
    }
  EXPECT_EQ(before, 0.0);
  EXPECT_GT(after, 0.0);
}

TEST(Hatching, StrokeEndsThinnerThanTheirMiddles) {
  const Camera camera = PlaneCamera();
  HatchingStyle style = PlainLines(0.0f);
  style.gap = 0.3f;
  style.taper = 0.3f;
  style.length_px = 40.0f;
  const Image ink = Hatch(camera, camera, style, Uniform(1.0f));
  // Each line's width along x: the ink summed over its band of rows. Line k lies at world
  // y = k·spacing, the pixel edge 80 − 8k: the bands are the rows 8k + 4 .. 8k + 11.
  int strokes = 0;
  for (int band = 4; band + 8 <= kSize; band += 8) {
    std::vector<double> width(kSize, 0.0);
    for (int y = band; y < band + 8; ++y)
      for (int x = 0; x < kSize; ++x) width[x] += ink.At(x, y);
    for (int x = 0; x < kSize;) {
      if (width[x] < 0.02) {
        ++x;
        continue;
      }
      const int begin = x;
      while (x < kSize && width[x] >= 0.02) ++x;
      const int end = x, n = end - begin;
      if (begin == 0 || end == kSize || n < 20) continue;  // cut by the image
      // Mean width over a tenth at each tip against over the middle 40%.
      const int tip = std::max(1, n / 10);
      double tips = 0, middle = 0;
      for (int k = 0; k < tip; ++k) tips += width[begin + k] + width[end - 1 - k];
      for (int k = n * 3 / 10; k < n * 7 / 10; ++k) middle += width[begin + k];
      tips /= 2.0 * tip;
      middle /= n * 7 / 10 - n * 3 / 10;
      EXPECT_LT(tips, 0.6 * middle) << "stroke at x " << begin << ".." << end;
      EXPECT_NEAR(middle, style.width_px, 0.05);
      ++strokes;
    }
  }
  EXPECT_GE(strokes, 20);
}

TEST(Hatching, FixedToTheModelWhenTheCameraMoves) {
  // The camera pans 12 pixels to the right; the reference frame stays. The same surface points
  // take the same ink, 12 pixels further left in the image.
  const Camera reference = PlaneCamera();
  const Camera panned = PlaneCamera(12 * 2.0f / kSize);
  HatchingStyle style;
  const Image a = Hatch(reference, reference, style, Uniform(1.0f));
  const Image b = Hatch(panned, reference, style, Uniform(1.0f));
  double diff = 0, ink = 0;
  for (int y = 1; y < kSize - 1; ++y)
    for (int x = 1; x + 12 < kSize - 1; ++x) {
      diff = std::max(diff, double(std::abs(b.At(x, y) - a.At(x + 12, y))));
      ink += a.At(x + 12, y);
    }
  EXPECT_GT(ink, 100.0);
  EXPECT_LT(diff, 2e-3);
  // Another seed is another hand.
  const Image other = Hatch(reference, reference, style, Uniform(1.0f), 8u);
  double changed = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i) changed += std::abs(a.pixels[i] - other.pixels[i]);
  EXPECT_GT(changed, 0.3 * ink);
}

// The campelo preset's hatching (opacity 1, so the restraint is what bounds the ink) over a
// uniform wash of density d on the plane, composited as the renderer does (WashOverPaper's paper
// × (1 − d × absorption), then DarkenByLines); pixel (0, 0) holds a pen line of tone 0.3 under
// it. Returns the composite's luma and, in *ink, the most hatching ink laid.
Image HatchedWashLuma(const Style& style, float d, float* ink) {
  HatchingStyle hatching = style.hatching;
  hatching.opacity = 1.0f;
  const Camera camera = PlaneCamera();
  Image lines(kSize, kSize, 1, 1.0f), shaded(kSize, kSize, 3, 0.0f), out;
  const Image ink_image = Hatch(camera, camera, hatching, Uniform(d), 7u, HatchRestraintFor(style));
  *ink = *std::max_element(ink_image.pixels.begin(), ink_image.pixels.end());
  const glm::vec3 absorb = glm::vec3(1.0f) - style.wash.color;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      shaded.SetRgb(x, y, style.paper.color * (glm::vec3(1.0f) - d * absorb));
  lines.At(0, 0) = 0.3f;
  DarkenLinesByHatching(ink_image, style.lines.brightness_dark, &lines);
  DarkenByLines(shaded, lines, Image(), style.lines, &out);
  Image luma(kSize, kSize, 1, 0.0f);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x)
      luma.At(x, y) = Luma(glm::vec3(out.At(x, y, 0), out.At(x, y, 1), out.At(x, y, 2)));
  return luma;
}

// The composite darkens its lines by the hatching in its own pass exactly as
// DarkenLinesByHatching does after it, hatched or not, line or none, ink or none.
TEST(Hatching, TheCompositesHatchedLinesAreTheLinesDarkenedAfterwards) {
  const Style style = PresetStyle("campelo");
  Image geometry(kSize, kSize, 1), normal_depth(kSize, kSize, 1), hatching(kSize, kSize, 1);
  uint32_t state = 5;
  auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return float(state >> 8) / 16777216.0f;
  };
  for (Image* image : {&geometry, &normal_depth, &hatching})
    for (float& v : image->pixels) v = next() < 0.4f ? 0.0f : next();
  Image blurred, scratch, separate, fused;
  CompositeLines(geometry, normal_depth, style.lines, &blurred, &scratch, &separate);
  DarkenLinesByHatching(hatching, style.lines.brightness_dark, &separate);
  CompositeLines(geometry, normal_depth, style.lines, &blurred, &scratch, &fused, &hatching);
  EXPECT_EQ(fused.pixels, separate.pixels);
  Image plain;
  CompositeLines(geometry, normal_depth, style.lines, &blurred, &scratch, &plain);
  EXPECT_NE(plain.pixels, fused.pixels);  // the hatching darkened some
}

TEST(Hatching, RestraintKeepsTheShadeNoDarkerThanTheFullWash) {
  Style style = PresetStyle("campelo");
  ASSERT_EQ(style.hatching.restraint, 1.0f);
  style.hatching.threshold = 0.2f;  // strokes over every wash tried, down to d = 0.3
  const float full_wash = Luma(style.paper.color * style.wash.color);  // the wash alone at most
  for (const float d : {0.3f, 0.5f, 0.7f, 0.9f, 1.0f}) {
    float ink = 0;
    const Image restrained = HatchedWashLuma(style, d, &ink);
    float darkest = 1.0f;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        if (x || y) darkest = std::min(darkest, restrained.At(x, y));
    std::printf("wash %.1f: most ink %.3f, darkest %.4f (full wash %.4f)\n", d, ink, darkest,
                full_wash);
    EXPECT_GE(darkest, full_wash - 2e-3f) << "wash density " << d;
    if (d <= 0.7f) {
      // Over lighter wash the strokes still mark, down to the full wash's tone.
      EXPECT_GT(ink, 0.05f) << d;
      EXPECT_NEAR(darkest, full_wash, 0.1f * d + 0.02f) << d;
    }
    if (d == 1.0f) {
      EXPECT_EQ(ink, 0.0f);  // in the full wash it adds nothing
    }
    // A pen line under the hatching keeps its own darker tone.
    EXPECT_LT(restrained.At(0, 0), full_wash - 0.1f) << d;
  }
  // Without the restraint the same ink goes well below the full wash.
  style.hatching.restraint = 0.0f;
  float ink = 0;
  const Image free = HatchedWashLuma(style, 1.0f, &ink);
  EXPECT_LT(*std::min_element(free.pixels.begin() + 1, free.pixels.end()), full_wash - 0.1f);
}

TEST(Hatching, OnASpheresShadeSideAndNotInThePaperPreset) {
  const Mesh sphere = MakeSphere(glm::vec3(0), 1.0f, 96, 192);
  Renderer renderer(sphere);
  View view;
  view.width = view.height = 256;
  Style style = PresetStyle("campelo");
  style.shadows.enabled = false;
  style.wash.cavity = 0.0f;
  // A side light (§3.4.1's), so that the sphere has a broad shade side, and the shade alone:
  // no envelope, the hatching from the light wash's threshold.
  style.light.direction = PresetStyle("section3").light.direction;
  style.wash.envelope = 0.0f;
  style.hatching.threshold = 0.2f;
  const RenderPasses& p = renderer.Render(view, style);
  const glm::vec3 light = LightToWorld(style, view.LightReferenceFor(renderer.bounds()));
  double lit_ink = 0, shade_ink = 0;
  for (size_t i = 0; i < p.hatching.pixels.size(); ++i) {
    if (p.gbuffer.prim[i] == kNoFace) {
      EXPECT_EQ(p.hatching.pixels[i], 0.0f);
      continue;
    }
    (glm::dot(p.gbuffer.normal[i], light) > style.wash.threshold ? lit_ink : shade_ink) +=
        p.hatching.pixels[i];
  }
  EXPECT_EQ(lit_ink, 0.0);
  EXPECT_GT(shade_ink, 50.0);
  style.hatching.density = 0.0f;
  const std::vector<float>& none = renderer.Render(view, style).hatching.pixels;
  EXPECT_EQ(*std::max_element(none.begin(), none.end()), 0.0f);
  EXPECT_TRUE(renderer.Render(view, PresetStyle("section3")).hatching.pixels.empty());
}

}  // namespace
}  // namespace campelo
