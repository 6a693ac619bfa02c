// Drawing by example (render/exemplar/by_example.h), known answers: texture by numbers from a
// hatched sphere drawn here (light parallel strokes of known spacing in the light, dark cross-
// hatching in the shade, on a mid-toned sheet) onto a torus seen from above whose "render" is
// only its two tones. The torus must come out hatched at the exemplar's spacing in its light,
// cross-hatched in its shade, on the exemplar's paper, without any exemplar patch used far more
// than its share; the same seed gives the same drawing. Hatching drawn one way turned to run
// the render's way by the orientation guide and turned copies. And the crop checks' messages.
#include "render/exemplar/by_example.h"

#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/core.hpp>
#include <vector>

#include "core/color.h"
#include "core/error.h"
#include "render/frame/renderer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/scene/procedural.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

constexpr float kPaper = 0.5f;
constexpr float kSpacing = 6.0f;  // the exemplar's hatch interval, pixels
const glm::vec2 kLight = glm::normalize(glm::vec2(-1.0f, -1.0f));  // toward the upper left

// Coverage-weighted lines at angle `deg` (image coordinates), `spacing` apart, `width` wide.
float Lines(float x, float y, float deg, float spacing, float width) {
  const float a = deg * 3.14159265f / 180.0f;
  const float t = x * -std::sin(a) + y * std::cos(a);
  const float d = std::abs(t / spacing - std::round(t / spacing)) * spacing;
  return std::clamp(width / 2 + 0.5f - d, 0.0f, 1.0f);
}

void SetGrey(Image* image, int x, int y, float v) {
  for (int c = 0; c < 3; ++c) image->At(x, y, c) = v;
}

// A sphere of radius `radius` at the centre of a size² sheet: lit side (n·l > 0) light strokes
// at 45°, shade side dark strokes at 45° and −45°.
Exemplar HatchedSphere(int size, float radius) {
  Exemplar e;
  e.source = "hatched sphere";
  e.rgb = Image(size, size, 3);
  const float c = size / 2.0f;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::vec2 p((x + 0.5f - c) / radius, (y + 0.5f - c) / radius);
      float v = kPaper + 0.01f * std::sin(0.7f * x + 1.3f * y);  // a faint tooth
      if (glm::dot(p, p) < 1) {
        if (glm::dot(p, kLight) > 0)
          v += 0.4f * Lines(x, y, 45, kSpacing, 2.0f);
        else
          v -= 0.35f * std::max(Lines(x, y, 45, kSpacing, 1.5f), Lines(x, y, -45, kSpacing, 1.5f));
      }
      SetGrey(&e.rgb, x, y, v);
    }
  for (int k = 0; k < 32; ++k) {
    const float a = k * 2 * 3.14159265f / 32;
    e.figure.emplace_back(c + radius * std::cos(a), c + radius * std::sin(a));
  }
  CheckExemplar(&e);
  return e;
}

// A torus seen from above: an annulus of outer radius `outer`, tube radius `tube`; lit where the
// tube's normal faces the light. Its "render" is the two tones only, no marks.
struct Torus {
  Image picture;
  GBuffer gbuffer;
  std::vector<int> lit;  // 1 lit, 0 shade, -1 background
};

Torus MakeTorus(int size, float outer, float tube) {
  Torus t;
  t.picture = Image(size, size, 3);
  t.gbuffer.width = t.gbuffer.height = size;
  t.gbuffer.prim.assign(size_t(size) * size, kNoFace);
  t.lit.assign(size_t(size) * size, -1);
  const float c = size / 2.0f, ring = outer - tube;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const glm::vec2 p(x + 0.5f - c, y + 0.5f - c);
      const float rho = glm::length(p), off = rho - ring;
      float v = kPaper;
      if (std::abs(off) < tube) {
        // The tube's normal: radial by off / tube, up by the rest; the light is from above-left.
        const glm::vec2 radial = p / std::max(rho, 1e-3f);
        const glm::vec3 n(radial * (off / tube), std::sqrt(1 - (off / tube) * (off / tube)));
        const bool lit = glm::dot(glm::vec3(kLight, 0.55f), n) > 0.3f;
        t.lit[size_t(y) * size + x] = lit;
        t.gbuffer.prim[size_t(y) * size + x] = 0;
        v = lit ? kPaper + 0.15f : kPaper - 0.12f;
      }
      SetGrey(&t.picture, x, y, v);
    }
  return t;
}

float LumaAt(const Image& image, int x, int y) {
  return Luma(image.At(x, y, 0), image.At(x, y, 1), image.At(x, y, 2));
}

// The strongest frequency of a square window's luma (its mean removed) at least 2 cycles across
// (below that, the window's own slope): (fu, fv) in cycles per window.
glm::vec2 StrongestFrequency(const Image& image, int x0, int y0, int n) {
  cv::Mat window(n, n, CV_32FC1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) window.at<float>(y, x) = LumaAt(image, x0 + x, y0 + y);
  window -= cv::mean(window)[0];
  cv::Mat spectrum;
  cv::dft(window, spectrum, cv::DFT_COMPLEX_OUTPUT);
  float best = 0;
  glm::vec2 strongest(0.0f);
  for (int v = 0; v < n; ++v)
    for (int u = 0; u < n; ++u) {
      const int fu = u <= n / 2 ? u : u - n, fv = v <= n / 2 ? v : v - n;
      if (std::hypot(float(fu), float(fv)) < 2) continue;
      const cv::Vec2f z = spectrum.at<cv::Vec2f>(v, u);
      const float power = z[0] * z[0] + z[1] * z[1];
      if (power > best) best = power, strongest = glm::vec2(fu, fv);
    }
  return strongest;
}

// The hatch period of a square window, pixels.
float DominantPeriod(const Image& image, int x0, int y0, int n) {
  return n / glm::length(StrongestFrequency(image, x0, y0, n));
}

TEST(ByExample, TextureByNumbersHatchesATorusAsTheSphereWasHatched) {
  const Exemplar sphere = HatchedSphere(320, 140);
  const Torus torus = MakeTorus(320, 140, 50);
  ExemplarStyle style;
  const ByExampleResult r =
      RenderByExample(torus.picture, torus.gbuffer, sphere, style, glm::vec3(kPaper), 7);
  ASSERT_EQ(r.image.width, 320);
  EXPECT_DOUBLE_EQ(r.synthesis_scale, 1.0);  // figures of one size: no scaling

  // Lit or shade, read from the drawing: lighter than the paper over a hatch interval or two.
  Image blurred = GaussianBlur(r.image, 4.0f);
  size_t right = 0, counted = 0;
  std::vector<uint8_t> interior_at(size_t(320) * 320, 0);
  for (int y = 0; y < 320; ++y)
    for (int x = 0; x < 320; ++x) {
      const int lit = torus.lit[size_t(y) * 320 + x];
      if (lit < 0) continue;
      // Away from the torus's rim and its light's terminator, where the 4 px blur mixes both.
      bool interior = true;
      for (int d = -8; d <= 8 && interior; d += 2)
        for (int e = -8; e <= 8 && interior; e += 2) {
          const int xx = std::clamp(x + d, 0, 319), yy = std::clamp(y + e, 0, 319);
          interior = torus.lit[size_t(yy) * 320 + xx] == lit;
        }
      if (!interior) continue;
      interior_at[size_t(y) * 320 + x] = 1;
      ++counted;
      right += (LumaAt(blurred, x, y) > kPaper) == (lit == 1);
    }
  ASSERT_GT(counted, 5000u);
  EXPECT_GE(double(right) / counted, 0.95) << right << " of " << counted;

  // The background is the exemplar's paper.
  EXPECT_NEAR(LumaAt(blurred, 8, 8), kPaper, 0.03);
  EXPECT_NEAR(LumaAt(blurred, 160, 160), kPaper, 0.03);  // the hole

  // The stroke interval in a window wholly in the light, and in one wholly in the shade.
  for (int lit : {1, 0}) {
    bool found = false;
    for (int y0 = 0; y0 + 32 <= 320 && !found; y0 += 8)
      for (int x0 = 0; x0 + 32 <= 320 && !found; x0 += 8) {
        bool all = true;
        for (int y = y0; y < y0 + 32 && all; ++y)
          for (int x = x0; x < x0 + 32 && all; ++x) all = torus.lit[size_t(y) * 320 + x] == lit;
        if (!all) continue;
        found = true;
        EXPECT_NEAR(DominantPeriod(r.image, x0, y0, 32), kSpacing, kSpacing * 0.1f)
            << (lit ? "light" : "shade") << " window at " << x0 << "," << y0;
      }
    EXPECT_TRUE(found);
  }

  // Uniformity: no exemplar patch used more than four times its share.
  EXPECT_LE(r.max_usage_ratio, 4.0);
  EXPECT_LT(r.largest_copy_share, 0.04);

  // With turned copies of the sphere (exemplar.rotations 4) and the torus's two tones saying no
  // direction, the tones still decide and the turned copies share their pixels' occupancy.
  ExemplarStyle turned = style;
  turned.rotations = 4;
  const ByExampleResult t =
      RenderByExample(torus.picture, torus.gbuffer, sphere, turned, glm::vec3(kPaper), 7);
  const Image turned_blurred = GaussianBlur(t.image, 4.0f);
  size_t turned_right = 0;
  for (int y = 0; y < 320; ++y)
    for (int x = 0; x < 320; ++x) {
      const int lit = torus.lit[size_t(y) * 320 + x];
      if (lit >= 0 && interior_at[size_t(y) * 320 + x])
        turned_right += (LumaAt(turned_blurred, x, y) > kPaper) == (lit == 1);
    }
  EXPECT_GE(double(turned_right) / counted, 0.95) << turned_right << " of " << counted;
  EXPECT_LE(t.max_usage_ratio, 4.0);
  EXPECT_LT(t.largest_copy_share, 0.04);

  // Deterministic for the seed; another seed, another drawing.
  const ByExampleResult again =
      RenderByExample(torus.picture, torus.gbuffer, sphere, style, glm::vec3(kPaper), 7);
  EXPECT_EQ(again.image.pixels, r.image.pixels);
  const ByExampleResult other =
      RenderByExample(torus.picture, torus.gbuffer, sphere, style, glm::vec3(kPaper), 8);
  EXPECT_NE(other.image.pixels, r.image.pixels);
}

// The stroke direction of a square window, degrees in [0, 180) in image coordinates: across its
// strongest frequency.
float DominantStrokeAngle(const Image& image, int x0, int y0, int n) {
  const glm::vec2 f = StrongestFrequency(image, x0, y0, n);
  return std::fmod(std::atan2(f.y, f.x) * 57.2957795f + 90 + 360.0f, 180.0f);
}

float AngleApart(float a, float b) {
  const float d = std::fmod(std::abs(a - b), 180.0f);
  return std::min(d, 180 - d);
}

// Orientation: an exemplar hatched one way only (horizontal strokes) onto a square whose render
// hatches its left half vertically and its right half at 45°. With turned copies and the
// orientation guide the drawing's strokes run the render's way in each half; with the exemplar
// only as it lies they cannot turn (the control: the measure sees the difference), and are at
// least 30° off wherever the render's direction is not the drawing's.
TEST(ByExample, HatchingTurnsToRunWhereTheRendersStrokesRun) {
  constexpr int kSize = 240;
  Exemplar e;
  e.source = "horizontal hatching";
  e.rgb = Image(kSize, kSize, 3);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const bool inside = x >= 30 && y >= 30 && x < kSize - 30 && y < kSize - 30;
      const float v = kPaper + 0.01f * std::sin(0.7f * x + 1.3f * y) -
                      (inside ? 0.35f * Lines(x, y, 0, kSpacing, 1.5f) : 0.0f);
      SetGrey(&e.rgb, x, y, v);
    }
  e.figure = {{30, 30}, {kSize - 30.0f, 30}, {kSize - 30.0f, kSize - 30.0f}, {30, kSize - 30.0f}};
  CheckExemplar(&e);

  Torus square;  // a figure with its procedural strokes
  square.picture = Image(kSize, kSize, 3);
  square.gbuffer.width = square.gbuffer.height = kSize;
  square.gbuffer.prim.assign(size_t(kSize) * kSize, kNoFace);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      float v = kPaper;
      if (x >= 20 && y >= 20 && x < kSize - 20 && y < kSize - 20) {
        square.gbuffer.prim[size_t(y) * kSize + x] = 0;
        v -= 0.2f * Lines(x, y, x < kSize / 2 ? 90 : 45, 8.0f, 1.5f);
      }
      SetGrey(&square.picture, x, y, v);
    }
  ExemplarStyle style;
  style.line_weight = 0;  // the render's strokes reach the synthesis only as their direction
  style.rotations = 4, style.orientation_weight = 4;
  const ByExampleResult turned =
      RenderByExample(square.picture, square.gbuffer, e, style, glm::vec3(kPaper), 5);
  style.rotations = 1;
  const ByExampleResult as_drawn =
      RenderByExample(square.picture, square.gbuffer, e, style, glm::vec3(kPaper), 5);
  // Windows inside each half, clear of the figure's edge and the halves' seam.
  for (auto [x0, want] : {std::pair{40, 90.0f}, std::pair{150, 45.0f}})
    for (int y0 : {50, 110, 160}) {
      EXPECT_LE(AngleApart(DominantStrokeAngle(turned.image, x0, y0, 32), want), 12.0f)
          << "turned copies, window at " << x0 << "," << y0;
      EXPECT_GE(AngleApart(DominantStrokeAngle(as_drawn.image, x0, y0, 32), want), 30.0f)
          << "as drawn, window at " << x0 << "," << y0;
    }
}

// A turntable's next frame starts from the last one's field, reprojected through the surface:
// seeded by a frame of the same view, the drawing keeps a third of its patches or more through
// the seeded rounds (a cold frame with another seed keeps almost none).
TEST(ByExample, ATurntableFrameStartsFromTheLastFramesPatches) {
  const Exemplar sphere = HatchedSphere(200, 80);
  const Mesh mesh = MakeSphere(glm::vec3(0.0f), 1.0f, 48, 96);
  Renderer renderer(mesh);  // holds the mesh by reference
  View view;
  view.width = view.height = 200;
  const Style style = PresetStyle("campelo");
  const RenderPasses& passes = renderer.Render(view, style);
  const ByExampleResult first =
      RenderByExample(passes.final_image, passes.gbuffer, sphere, style.exemplar, style.paper.color,
                      3, &passes.lines, style.lines.brightness_dark);
  EXPECT_FALSE(first.seeded);
  const ByExampleResult next =
      RenderByExample(passes.final_image, passes.gbuffer, sphere, style.exemplar, style.paper.color,
                      3, &passes.lines, style.lines.brightness_dark, &first.coherence);
  EXPECT_TRUE(next.seeded);
  const ByExampleResult other =
      RenderByExample(passes.final_image, passes.gbuffer, sphere, style.exemplar, style.paper.color,
                      4, &passes.lines, style.lines.brightness_dark);
  auto kept = [&](const NearestField& a, const NearestField& b) {
    size_t same = 0;
    for (size_t i = 0; i < a.x.size(); ++i) same += a.x[i] == b.x[i] && a.y[i] == b.y[i];
    return double(same) / a.x.size();
  };
  // Measured 0.47 and 0.09 (0.55 and 0.11 before the orientation guide).
  const double seeded = kept(first.coherence.field, next.coherence.field);
  const double cold = kept(first.coherence.field, other.coherence.field);
  EXPECT_GT(seeded, 0.3);
  EXPECT_LT(cold, 0.2);
  EXPECT_GT(seeded, 2.5 * cold);
}

void ExpectBadExemplar(Exemplar e, const std::string& says) {
  try {
    CheckExemplar(&e);
    ADD_FAILURE() << "accepted; expected: " << says;
  } catch (const InputError& error) {
    EXPECT_NE(std::string(error.what()).find(says), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find(e.source), std::string::npos) << error.what();
  }
}

TEST(ByExample, ABadCropIsRefusedNamingTheFlag) {
  const Exemplar good = HatchedSphere(160, 60);
  Exemplar small = good;
  small.rgb = Image(40, 200, 3, 0.5f);
  ExpectBadExemplar(small, "--rect");
  Exemplar blank = good;
  for (float& v : blank.rgb.pixels) v = 0.5f;
  ExpectBadExemplar(blank, "blank");
  Exemplar outside = good;
  outside.figure[3] = glm::vec2(500, 20);
  ExpectBadExemplar(outside, "--polygon");
  Exemplar no_paper = good;
  no_paper.figure.clear();
  ExpectBadExemplar(no_paper, "--paper");
}

// A crop made in memory with NaN and 1e30 pixels and a NaN polygon point: refused or drawn,
// never a crash or a NaN in the drawing.
TEST(ByExample, HostileCropsInMemoryAreRefusedOrDrawnFinite) {
  Exemplar nan_point = HatchedSphere(160, 60);
  nan_point.figure[2].x = std::nanf("");
  ExpectBadExemplar(nan_point, "--polygon");
  Exemplar poisoned = HatchedSphere(160, 60);
  for (size_t i = 0; i < poisoned.rgb.pixels.size(); i += 7)
    poisoned.rgb.pixels[i] = (i / 7) % 2 ? std::nanf("") : 1e30f;
  const Torus torus = MakeTorus(160, 70, 25);
  try {
    CheckExemplar(&poisoned);
    const ByExampleResult r = RenderByExample(torus.picture, torus.gbuffer, poisoned,
                                              ExemplarStyle{}, glm::vec3(kPaper), 1);
    for (size_t i = 0; i < r.image.pixels.size(); ++i)
      ASSERT_TRUE(std::isfinite(r.image.pixels[i])) << "pixel " << i / 3;
  } catch (const InputError&) {  // refusing it is as good as drawing it finite
  }
}

TEST(ByExample, AHugeCropIsScaledDownAndSaysSo) {
  Exemplar e = HatchedSphere(160, 60);
  Image big(2400, 1200, 3);
  for (int y = 0; y < 1200; ++y)
    for (int x = 0; x < 2400; ++x)
      for (int c = 0; c < 3; ++c) big.At(x, y, c) = e.rgb.At(x % 160, y % 160, c);
  e.rgb = big;
  CheckExemplar(&e);
  EXPECT_EQ(e.rgb.width, kMaxExemplarSidePx);
  EXPECT_EQ(e.rgb.height, kMaxExemplarSidePx / 2);
  ASSERT_EQ(e.notes.size(), 1u);
  EXPECT_NE(e.notes[0].find("2400x1200"), std::string::npos) << e.notes[0];
}

TEST(ByExample, LoadingACropChecksItAgainstTheScan) {
  testing::TempDir dir;
  const std::string scan = dir.File("scan.png");
  WriteImage(HatchedSphere(200, 80).rgb, scan);
  ExemplarCrop crop;
  crop.path = scan;
  crop.rect = PixelRect{10, 10, 190, 190};
  crop.polygon = {{30, 30}, {170, 30}, {170, 170}, {30, 170}};
  const Exemplar e = LoadExemplar(crop);
  EXPECT_EQ(e.rgb.width, 180);
  EXPECT_FLOAT_EQ(e.figure[0].x, 20);
  ExemplarCrop leaving = crop;
  leaving.rect = PixelRect{100, 100, 260, 260};
  EXPECT_THROW(LoadExemplar(leaving), InputError);
  ExemplarCrop polygon_out = crop;
  polygon_out.polygon[1] = {195, 30};
  EXPECT_THROW(LoadExemplar(polygon_out), InputError);
  ExemplarCrop paper_out = crop;
  paper_out.paper_rect = PixelRect{150, 150, 230, 230};
  EXPECT_THROW(LoadExemplar(paper_out), InputError);
  ExemplarCrop missing = crop;
  missing.path = dir.File("none.png");
  EXPECT_THROW(LoadExemplar(missing), InputError);
}

}  // namespace
}  // namespace campelo
