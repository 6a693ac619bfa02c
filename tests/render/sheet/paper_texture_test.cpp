// The sheet's texture (render/sheet/paper_texture.h): off means none; deterministic for a seed and
// different for another; the same statistics at any resolution; edges darker with ageing;
// foxing covers about the share asked; fixed to the sheet, not to the model.
#include "render/sheet/paper_texture.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/stats.h"
#include "render/frame/renderer.h"
#include "render/scene/procedural.h"

namespace campelo {
namespace {

double Sd(const Image& image) {
  double sum = 0, sum2 = 0;
  for (float v : image.pixels) sum += v, sum2 += double(v) * v;
  const double n = image.pixels.size();
  return std::sqrt(std::max(0.0, sum2 / n - (sum / n) * (sum / n)));
}

// Mean |difference| between neighbours across x over that across y: how much longer the tooth's
// features are along x than along y (1 for an even speckle).
double GrainStretch(const Image& t) {
  double dx = 0, dy = 0;
  for (int y = 0; y + 1 < t.height; ++y)
    for (int x = 0; x + 1 < t.width; ++x) {
      dx += std::abs(t.At(x + 1, y) - t.At(x, y));
      dy += std::abs(t.At(x, y + 1) - t.At(x, y));
    }
  return dy / dx;
}

TEST(PaperTexture, TheToothIsAnEvenSpeckleWithoutFibres) {
  PaperStyle p;
  p.mottle = 0.0f;
  p.grain = 0.1f;
  Image even, fibres;
  p.fibre = 0.0f;
  MakePaperTexture(p, 1.0f, 256, 256, {}, &even);
  p.fibre = 1.0f;
  MakePaperTexture(p, 1.0f, 256, 256, {}, &fibres);
  EXPECT_NEAR(GrainStretch(even), 1.0, 0.12);
  EXPECT_GT(GrainStretch(fibres), 1.4);  // the first release's sheet: streaks along x
  // The default sheet is the even one.
  PaperStyle campelo = PresetStyle("campelo").paper;
  campelo.mottle = 0.0f;
  Image preset;
  MakePaperTexture(campelo, 1.0f, 256, 256, {}, &preset);
  EXPECT_NEAR(GrainStretch(preset), 1.0, 0.12);
}

TEST(PaperTexture, OffMeansNone) {
  PaperStyle p;
  p.grain = p.mottle = p.edge_darkening = p.foxing = 0;
  EXPECT_FALSE(HasPaperTexture(p));
  Image out(4, 4, 3, 0.5f);
  MakePaperTexture(p, 1.0f, 64, 64, {}, &out);
  EXPECT_TRUE(out.pixels.empty());
}

TEST(PaperTexture, DeterministicForASeed) {
  PaperStyle p;
  Image a, b, c;
  MakePaperTexture(p, 0.5f, 128, 96, {}, &a);
  MakePaperTexture(p, 0.5f, 128, 96, {}, &b);
  p.seed = 2;
  MakePaperTexture(p, 0.5f, 128, 96, {}, &c);
  EXPECT_EQ(a.pixels, b.pixels);
  size_t differ = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    differ += std::abs(a.pixels[i] - c.pixels[i]) > 1e-4f;
  EXPECT_GT(differ, a.pixels.size() / 2);
}

TEST(PaperTexture, ScalesWithTheResolution) {
  // The same sheet at 512 and at 1024 px, each brought to 256 px: about the same texture.
  const PaperStyle p;
  Image small, large;
  MakePaperTexture(p, 0.5f, 512, 512, {}, &small);
  MakePaperTexture(p, 1.0f, 1024, 1024, {}, &large);
  Image a(256, 256, 1), b(256, 256, 1);
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      float s = 0, l = 0;
      for (int k = 0; k < 4; ++k) s += small.At(2 * x + k % 2, 2 * y + k / 2, 0) / 4;
      for (int k = 0; k < 16; ++k) l += large.At(4 * x + k % 4, 4 * y + k / 4, 0) / 16;
      a.At(x, y) = s, b.At(x, y) = l;
    }
  EXPECT_NEAR(Sd(a) / Sd(b), 1.0, 0.15);
}

TEST(PaperTexture, AgeingDarkensTheEdgesAndFoxesTheSheet) {
  PaperStyle p;
  p.grain = p.mottle = 0;
  p.edge_darkening = 0.3f;
  Image out;
  MakePaperTexture(p, 1.0f, 200, 200, {}, &out);
  EXPECT_NEAR(out.At(100, 100, 0), 1.0f, 1e-6f);
  EXPECT_NEAR(out.At(0, 0, 0), 0.7f, 0.02f);
  p.edge_darkening = 0;
  p.foxing = 0.02f;
  MakePaperTexture(p, 1.0f, 1024, 1024, {}, &out);
  size_t foxed = 0;
  for (int y = 0; y < 1024; ++y)
    for (int x = 0; x < 1024; ++x) foxed += out.At(x, y, 2) < 0.9f;  // brown: blue absorbed
  const double share = double(foxed) / (1024 * 1024);
  EXPECT_GT(share, 0.005);
  EXPECT_LT(share, 0.05);
}

TEST(PaperTexture, FixedToTheSheetNotToTheModel) {
  const Mesh scene = MakeDefaultScene();
  Renderer renderer(scene);
  View view;
  view.width = view.height = 128;
  const Style style;
  view.azimuth_deg = 0;
  const RenderPasses first = renderer.Render(view, style);
  view.azimuth_deg = 30;
  const RenderPasses& second = renderer.Render(view, style);
  // Wherever both frames show bare background (no surface, no line), they show the same paper.
  size_t compared = 0, same = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      if (first.gbuffer.Covered(x, y) || second.gbuffer.Covered(x, y)) continue;
      if (first.lines.At(x, y) < 1.0f || second.lines.At(x, y) < 1.0f) continue;
      ++compared;
      same += std::abs(first.final_image.At(x, y, 0) - second.final_image.At(x, y, 0)) < 1e-6f;
    }
  ASSERT_GT(compared, 1000u);
  EXPECT_EQ(same, compared);
}

}  // namespace
}  // namespace campelo
