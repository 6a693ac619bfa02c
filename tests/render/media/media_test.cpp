// The drawing media (render/media/tone_table.h, render/media/wash.h, render/media/heightening.h,
// render/sheet/stroke_raster.h): known answers of the tone table and the stroke rasteriser; strokes
// on the lit side only, deterministic for a seed and different for another; heightening attached to
// the surface, so a 1° orbit keeps the strokes where they were; bad media keys named.
#include <campelo/render.h>
#include <campelo/style.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "core/error.h"
#include "core/float_to_int.h"
#include "core/hypot.h"
#include "core/image.h"
#include "core/noise.h"
#include "render/composite/composite.h"
#include "render/frame/renderer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/lines/image_lines.h"
#include "render/media/heightening.h"
#include "render/media/shadow_map.h"
#include "render/media/tone_table.h"
#include "render/media/wash.h"
#include "render/output/svg_writer.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "render/sheet/stroke_raster.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

TEST(Blur, MatchesADirectConvolutionWithClampedEdges) {
  Image image(37, 23, 2);
  std::mt19937 random(3);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : image.pixels) v = unit(random);
  const float sigma = 1.7f;
  const int radius = int(std::ceil(3 * sigma));
  std::vector<double> kernel(2 * radius + 1);
  double sum = 0;
  for (int k = -radius; k <= radius; ++k)
    sum += kernel[k + radius] = std::exp(-0.5 * k * k / (sigma * sigma));
  for (double& k : kernel) k /= sum;
  const Image blurred = GaussianBlur(image, sigma);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 2; ++c) {
        double expected = 0;
        for (int j = -radius; j <= radius; ++j)
          for (int i = -radius; i <= radius; ++i)
            expected += kernel[j + radius] * kernel[i + radius] *
                        image.At(std::clamp(x + i, 0, image.width - 1),
                                 std::clamp(y + j, 0, image.height - 1), c);
        ASSERT_NEAR(blurred.At(x, y, c), expected, 1e-5) << x << "," << y;
      }
  Image in_place = image, scratch;
  GaussianBlur(in_place, sigma, &scratch, &in_place);
  EXPECT_EQ(in_place.pixels, blurred.pixels);
}

TEST(Blur, AWindowIsTheWholeImageBlurThere) {
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int trial = 0; trial < 120; ++trial) {
    const int w = 20 + int(random() % 140), h = 20 + int(random() % 90), c = 1 + trial % 2;
    const float sigma = 0.3f + 3.3f * unit(random);  // 3-tap kernels to 23
    const int x0 = int(random() % w), y0 = int(random() % h);
    const PixelRect window{x0, y0, x0 + 1 + int(random() % (w - x0)),
                           y0 + 1 + int(random() % (h - y0))};
    Image image(w, h, c);
    for (float& v : image.pixels) v = unit(random);
    const Image whole = GaussianBlur(image, sigma);
    // What lies beyond the blur's reach of the window is never read: NaN there changes nothing.
    const PixelRect span = GaussianBlurSpan(window, sigma, w, h);
    const PixelRect read = span.Grown(GaussianRadius(sigma), w, h);
    if (GaussianRadius(sigma) > 2) {
      ASSERT_EQ(span, window);
    }
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (x < read.x0 || x >= read.x1 || y < read.y0 || y >= read.y1)
          for (int k = 0; k < c; ++k) image.At(x, y, k) = std::nanf("");
    Image out(w, h, c, -7.0f);
    GaussianBlurWindow(image, sigma, window, &out);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int k = 0; k < c; ++k) {
          const bool inside = x >= span.x0 && x < span.x1 && y >= span.y0 && y < span.y1;
          ASSERT_EQ(out.At(x, y, k), inside ? whole.At(x, y, k) : -7.0f)
              << "trial " << trial << " at " << x << "," << y << ", sigma " << sigma;
        }
  }
}

// G-buffers of a sphere cut by the image's left and top edges, of the same sphere whole, and of
// the sphere out of view.
std::vector<GBuffer> SphereGBuffers() {
  const Mesh sphere = MakeSphere(glm::vec3(0.0f), 1.0f, 48, 96);
  Renderer renderer(sphere);
  std::vector<GBuffer> out;
  for (const glm::vec3 target :
       {glm::vec3(0.9f, -0.8f, 0.0f), glm::vec3(0.0f), glm::vec3(0.0f, 9.0f, 0.0f)}) {
    View view;
    view.width = 160, view.height = 120;
    view.eye = glm::vec3(0.0f, 0.0f, 6.0f), view.target = target;
    out.push_back(renderer.Render(view, PresetStyle("campelo")).gbuffer);
  }
  return out;
}

GBuffer WithoutBox(const GBuffer& g) {
  GBuffer unknown = g;
  unknown.covered_box.reset();
  return unknown;
}

// The stages that skip what lies off the figure's box give, bit for bit, what they give over
// the whole image.
TEST(CoveredBox, TheStagesThatUseItChangeNoBit) {
  const Style style = PresetStyle("campelo");
  const std::vector<GBuffer> gbuffers = SphereGBuffers();
  const Mesh sphere = MakeSphere(glm::vec3(0.0f), 1.0f, 48, 96);
  const RayScene scene(sphere);
  ShadowMap map;
  BuildShadowMap(scene, sphere.Bounds(), glm::vec3(-0.4f, 0.6f, 0.7f), 160, 120, style.shadows,
                 &map);
  for (size_t n = 0; n < gbuffers.size(); ++n) {
    const GBuffer& g = gbuffers[n];
    ASSERT_TRUE(g.covered_box.has_value());
    ASSERT_EQ(g.covered_box->Empty(), n == 2);
    const GBuffer unknown = WithoutBox(g);
    Camera camera = FrameModel(Bounds3{glm::vec3(-1.0f), glm::vec3(1.0f)}, 0, 0, g.width, g.height);
    for (const int step : {1, 2, 3}) {
      const Image with_box = NormalDepthLines(g, camera, 3.5f, style.lines, step);
      ASSERT_EQ(with_box.pixels, NormalDepthLines(unknown, camera, 3.5f, style.lines, step).pixels)
          << "sphere " << n << ", step " << step;
    }
    std::vector<float> shadow, shadow_whole;
    FilteredShadow(g, map, style.shadows, &shadow);
    FilteredShadow(unknown, map, style.shadows, &shadow_whole);
    ASSERT_EQ(shadow, shadow_whole) << "sphere " << n;
    ASSERT_EQ(n != 2,
              std::count_if(shadow.begin(), shadow.end(), [](float v) { return v > 0; }) > 0);
    // The soft shadow's and the recesses' block means, at several block sides and offsets.
    Image shadow_image(g.width, g.height, 1), soft, soft_whole, low_a, low_b;
    shadow_image.pixels = shadow;
    for (const float sigma : {2.5f, 5.0f, 9.0f})
      for (const int offset : {0, 3}) {
        const SheetWindow window{offset, offset + 1, g.width + 8, g.height + 8};
        SoftenShadow(g, window, sigma, shadow_image, &soft, &low_a, &low_b);
        SoftenShadow(unknown, window, sigma, shadow_image, &soft_whole, &low_a, &low_b);
        ASSERT_EQ(soft.pixels, soft_whole.pixels) << "sphere " << n << ", sigma " << sigma;
      }
    for (const float scale : {1.0f, 2.5f})
      for (const int offset : {0, 5}) {
        Camera windowed = camera;
        windowed.window_x = offset, windowed.window_y = offset / 2;
        Image wash(g.width, g.height, 1), wash_whole;
        for (size_t i = 0; i < wash.pixels.size(); ++i) wash.pixels[i] = 0.1f * float(i % 7);
        wash_whole = wash;
        const Image before = wash;
        LayCavityWash(g, windowed, style, scale, &wash, &low_a, &low_b);
        LayCavityWash(unknown, windowed, style, scale, &wash_whole, &low_a, &low_b);
        ASSERT_EQ(wash.pixels, wash_whole.pixels) << "sphere " << n << ", scale " << scale;
        if (scale == 1.0f && offset == 0) {
          ASSERT_EQ(n != 2, wash.pixels != before.pixels) << "sphere " << n;
        }
      }
    Image light, texture, a, b;
    LightImage(g, glm::vec3(0.3f, 0.5f, 1.0f), &light);
    Image tone, share, tone_whole, share_whole;
    ToneImage(g, light, shadow_image, ToneTable(style), &tone, &share);
    ToneImage(unknown, light, shadow_image, ToneTable(style), &tone_whole, &share_whole);
    ASSERT_EQ(tone.pixels, tone_whole.pixels) << "sphere " << n;
    ASSERT_EQ(share.pixels, share_whole.pixels) << "sphere " << n;
    MakeWashTexture(style, 1.0f, g.width, g.height, SheetWindow{0, 0, g.width, g.height}, &texture);
    Image density = light, density_whole = light, paper, paper_whole;
    for (float& v : density.pixels) v = std::clamp(1.0f - v, 0.0f, 1.0f);
    density_whole = density;
    WorkWash(g, style, 1.0f, texture, &density, &a, &paper);
    WorkWash(unknown, style, 1.0f, texture, &density_whole, &a, &paper_whole);
    ASSERT_EQ(density.pixels, density_whole.pixels) << "sphere " << n;
    ASSERT_EQ(paper.pixels, paper_whole.pixels) << "sphere " << n;
  }
}

TEST(Blur, WithinTheFigureTheCoveredBoxChangesNoBit) {
  for (const GBuffer& g : SphereGBuffers()) {
    if (g.covered_box->Empty()) continue;
    // The box is the covered pixels' own.
    PixelRect tight{g.width, g.height, 0, 0};
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x)
        if (g.Covered(x, y))
          tight = {std::min(tight.x0, x), std::min(tight.y0, y), std::max(tight.x1, x + 1),
                   std::max(tight.y1, y + 1)};
    ASSERT_EQ(*g.covered_box, tight);
    ASSERT_FALSE(tight.Empty());
    Image light, with_box, without_box, scratch;
    LightImage(g, glm::vec3(0.3f, 0.5f, 1.0f), &light);
    for (const float sigma : {0.0f, 0.5f, 0.7f, 1.5f, 4.0f}) {
      BlurWithinFigure(g, light, sigma, &with_box, &scratch);
      scratch = Image();
      BlurWithinFigure(WithoutBox(g), light, sigma, &without_box, &scratch);
      ASSERT_EQ(with_box.pixels, without_box.pixels) << "sigma " << sigma;
      // The values may live in the scratch itself.
      Image in_scratch = light, in_place_out;
      BlurWithinFigure(g, in_scratch, sigma, &in_place_out, &in_scratch);
      ASSERT_EQ(in_place_out.pixels, with_box.pixels) << "sigma " << sigma;
    }
  }
}

TEST(FloatToInt, TheLibmRoundingsInline) {
  std::vector<float> values = {0.0f,
                               -0.0f,
                               0.5f,
                               -0.5f,
                               1.5f,
                               -1.5f,
                               2.5f,
                               -2.5f,
                               0.49999997f,
                               -0.49999997f,
                               1.0f,
                               -1.0f,
                               8388607.5f,
                               -8388607.5f,
                               2.1e9f,
                               -2.1e9f,
                               std::nextafter(1.0f, 0.0f),
                               std::nextafter(-1.0f, 0.0f)};
  std::mt19937 random(17);
  std::uniform_real_distribution<float> wide(-3e6f, 3e6f), narrow(-4.0f, 4.0f);
  for (int k = 0; k < 200000; ++k) values.push_back(k % 2 ? wide(random) : narrow(random));
  for (int k = -64; k <= 64; ++k) {  // the halves and their neighbours
    const float half = 0.5f * float(k);
    values.insert(values.end(), {half, std::nextafter(half, 1e9f), std::nextafter(half, -1e9f)});
  }
  for (const float v : values) {
    ASSERT_EQ(FloorToInt(v), int(std::floor(v))) << v;
    ASSERT_EQ(CeilToInt(v), int(std::ceil(v))) << v;
    ASSERT_EQ(RoundToInt(v), int(std::lround(v))) << v;
  }
}

// The inline forms give libm's results bit for bit: random bit patterns (every exponent, the
// subnormals), and the edges — zeros of both signs, infinities, NaN, values at the clamps.
TEST(InlineMath, HypotAndSmoothstepEqualTheirLibmForms) {
  std::mt19937 random(23);
  std::uniform_int_distribution<uint32_t> bits;
  auto from_bits = [](uint32_t b) {
    float v;
    std::memcpy(&v, &b, sizeof v);
    return v;
  };
  auto same = [](float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  const float inf = std::numeric_limits<float>::infinity(), nan = std::nanf("");
  const std::vector<float> edges = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 1e-45f, 3e38f, inf, -inf, nan};
  for (int k = 0; k < 400000; ++k) {
    const float a = from_bits(bits(random)), b = from_bits(bits(random));
    if (!std::isfinite(a) || !std::isfinite(b)) continue;
    ASSERT_TRUE(same(Hypot(a, b), std::hypot(a, b))) << a << " " << b;
  }
  std::uniform_real_distribution<float> unit(-2.0f, 2.0f);
  auto libm_smoothstep = [](float lo, float hi, float x) {
    const float t = std::fmin(std::fmax((x - lo) / (hi - lo), 0.0f), 1.0f);
    return t * t * (3 - 2 * t);
  };
  for (const float lo : edges)
    for (const float hi : edges)
      for (const float x : edges)
        ASSERT_TRUE(same(Smoothstep(lo, hi, x), libm_smoothstep(lo, hi, x)))
            << lo << " " << hi << " " << x;
  for (int k = 0; k < 400000; ++k) {
    const float lo = unit(random), hi = unit(random);
    const float x = k % 2 ? from_bits(bits(random)) : unit(random);
    ASSERT_TRUE(same(Smoothstep(lo, hi, x), libm_smoothstep(lo, hi, x)))
        << lo << " " << hi << " " << x;
  }
}

TEST(Bilinear, AllChannelsAtOnceEqualEachChannelAlone) {
  Image image(9, 7, 3);
  std::mt19937 random(5);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (float& v : image.pixels) v = unit(random);
  // Inside, on the pixel centres, and beyond every edge (clamped).
  std::uniform_real_distribution<float> reach(-2.0f, 11.0f);
  for (int k = 0; k < 500; ++k) {
    const float x = k < 2 ? float(k * 8) : reach(random), y = k < 2 ? float(k * 6) : reach(random);
    float all[3];
    image.BilinearChannels(x, y, 0, 3, all);
    for (int c = 0; c < 3; ++c) ASSERT_EQ(all[c], image.Bilinear(x, y, c)) << x << "," << y;
  }
}

// A block field reads what the bilinear read of its blocks gives at the pixel's place on them,
// bit for bit, for every block side, offset and image size the renderer makes.
TEST(Bilinear, ABlockFieldIsTheBilinearReadOfItsBlocks) {
  std::mt19937 random(9);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (const int f : {1, 2, 3, 5, 8})
    for (const int offset : {0, 1, f - 1})
      for (const auto& [w, h] : {std::pair{1, 1}, {7, 5}, {40, 33}}) {
        const int sx = offset % f, sy = (offset + 1) % f;
        Image blocks((w + sx + f - 1) / f, (h + sy + f - 1) / f, 3);
        for (float& v : blocks.pixels) v = unit(random);
        const BlockField field(&blocks, f, sx, sy, w, h);
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) {
            float read[3], expected[3];
            field.AtChannels(x, y, 0, 3, read);
            blocks.BilinearChannels((x + sx + 0.5f) / f - 0.5f, (y + sy + 0.5f) / f - 0.5f, 0, 3,
                                    expected);
            for (int c = 0; c < 3; ++c)
              ASSERT_EQ(read[c], expected[c]) << "f " << f << " pixel " << x << "," << y;
            ASSERT_EQ(field.At(x, y, 1), expected[1]);
          }
      }
}

TEST(ToneTable, ThreeMediaByTheLight) {
  Style style;
  style.wash.passes = 1;
  const ToneTable table(style);
  // Facing the light: full heightening, no wash. Turned away: the full wash, no white. The
  // middle values between the thresholds: bare paper.
  EXPECT_NEAR(table.Lookup(1.0f, 0.0f).heightening, 1.0f, 1e-5f);
  EXPECT_NEAR(table.Lookup(1.0f, 0.0f).wash, 0.0f, 1e-5f);
  EXPECT_NEAR(table.Lookup(-1.0f, 0.0f).wash, style.wash.depth, 1e-4f);
  EXPECT_NEAR(table.Lookup(-1.0f, 0.0f).heightening, 0.0f, 1e-5f);
  const float middle = 0.5f * (style.wash.threshold + style.heightening.threshold);
  EXPECT_LT(table.Lookup(middle, 0.0f).wash, 0.02f);
  EXPECT_LT(table.Lookup(middle, 0.0f).heightening, 0.02f);
  // A cast shadow on a lit surface: the cast-shadow wash and no heightening.
  EXPECT_NEAR(table.Lookup(1.0f, 1.0f).wash, style.wash.depth * style.wash.cast_shadow, 1e-3f);
  EXPECT_NEAR(table.Lookup(1.0f, 1.0f).heightening, 0.0f, 1e-5f);
  // Monotone in the light: more wash as it turns away, more white as it faces the light.
  Style graded;  // the default graded passes keep that
  const ToneTable passes(graded);
  for (float l = -1.0f; l < 1.0f; l += 0.01f) {
    EXPECT_GE(passes.Lookup(l, 0.0f).wash + 1e-6f, passes.Lookup(l + 0.01f, 0.0f).wash) << l;
    EXPECT_LE(passes.Lookup(l, 0.0f).heightening,
              passes.Lookup(l + 0.01f, 0.0f).heightening + 1e-6f);
  }
}

// A G-buffer of orthographic-like size: every pixel covered, depth given by `depth(x, y)`.
template <typename DepthFn>
GBuffer DepthScene(int size, DepthFn depth) {
  GBuffer g;
  g.width = g.height = size;
  const size_t n = size_t(size) * size;
  g.depth.resize(n);
  g.normal.assign(n, glm::vec3(0, 0, 1));
  g.prim.assign(n, 0);
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) g.depth[g.Index(x, y)] = depth(x, y);
  return g;
}

TEST(CavityWash, InRecessesOnlyAndScaledByTheirDepth) {
  Camera camera;
  camera.width = camera.height = 96;
  camera.ortho_height = 2.0f;  // one pixel = 2/96 world units at any depth
  Style style;
  style.wash.cavity = 1.0f;
  style.wash.cavity_radius_px = 4.0f;
  const float pixel = 2.0f / 96, width = 2.0f * 4.0f * pixel;  // the neighbourhood's width
  auto bump = [](int x, int y) {
    const float r2 = (x - 47.5f) * (x - 47.5f) + (y - 47.5f) * (y - 47.5f);
    return std::exp(-r2 / (2.0f * 5.0f * 5.0f));
  };
  auto cavity_at_centre = [&](float amplitude, float* largest) {
    const GBuffer g = DepthScene(96, [&](int x, int y) { return 5.0f + amplitude * bump(x, y); });
    Image density(96, 96, 1), a, b;
    LayCavityWash(g, camera, style, 1.0f, &density, &a, &b);
    *largest = *std::max_element(density.pixels.begin(), density.pixels.end());
    return density.At(48, 48, 0);
  };
  float largest = 0;
  // A flat plane and a dome standing toward the eye take none.
  EXPECT_NEAR(cavity_at_centre(0.0f, &largest), 0.0f, 1e-5f);
  EXPECT_NEAR(largest, 0.0f, 1e-5f);
  EXPECT_NEAR(cavity_at_centre(-0.2f * width, &largest), 0.0f, 1e-5f);
  EXPECT_LT(largest, 0.02f);  // the dome's foot is a little behind its neighbourhood
  // A pit takes wash at its bottom, more for a deeper pit, all of it once it is as deep as wide.
  const float shallow = cavity_at_centre(0.1f * width, &largest);
  const float deeper = cavity_at_centre(0.2f * width, &largest);
  EXPECT_GT(shallow, 0.02f);
  EXPECT_NEAR(deeper / shallow, 2.0f, 0.05f);  // linear in the depth below the neighbourhood
  EXPECT_NEAR(cavity_at_centre(10.0f * width, &largest), 1.0f, 1e-5f);
  // A disc standing well in front of a plane: the plane passes behind it, and is no recess there
  // (no Luft halo); nor is the disc's own rim.
  {
    const GBuffer g = DepthScene(96, [&](int x, int y) {
      return (x - 47.5f) * (x - 47.5f) + (y - 47.5f) * (y - 47.5f) < 15.0f * 15.0f ? 4.0f : 5.0f;
    });
    Image density(96, 96, 1), a, b;
    LayCavityWash(g, camera, style, 1.0f, &density, &a, &b);
    EXPECT_LT(*std::max_element(density.pixels.begin(), density.pixels.end()), 0.05f);
  }
  // On existing density it adds to what is left: d + (1 − d) c; 0 turns it off.
  const GBuffer pit =
      DepthScene(96, [&](int x, int y) { return 5.0f + 0.1f * width * bump(x, y); });
  Image half(96, 96, 1), a, b;
  half.pixels.assign(half.pixels.size(), 0.5f);
  LayCavityWash(pit, camera, style, 1.0f, &half, &a, &b);
  EXPECT_NEAR(half.At(48, 48, 0), 0.5f + 0.5f * shallow, 1e-4f);
  style.wash.cavity = 0.0f;
  half.pixels.assign(half.pixels.size(), 0.5f);
  LayCavityWash(pit, camera, style, 1.0f, &half, &a, &b);
  EXPECT_EQ(half.At(48, 48, 0), 0.5f);
}

TEST(StrokeRaster, WidthTaperAndOpacity) {
  Image coverage(64, 32, 1, 0.0f);
  Stroke s;
  for (int x = 8; x <= 56; ++x) s.points.emplace_back(float(x), 16.0f);
  std::vector<float> arc;
  for (size_t i = 0; i < s.points.size(); ++i) arc.push_back(float(i));
  TaperWidths(arc, 4.0f, 0.25f, &s.widths);
  s.opacity = 0.8f;
  RasterizeStrokes({s}, &coverage);
  auto column_ink = [&](int x) {
    float sum = 0;
    for (int y = 0; y < 32; ++y) sum += coverage.At(x, y);
    return sum;
  };
  // In the middle the stroke is 4 px wide at 0.8; near its ends it narrows.
  EXPECT_NEAR(column_ink(32), 4.0f * 0.8f, 0.3f);
  EXPECT_LT(column_ink(9), 0.6f * column_ink(32));
  float peak = 0;
  for (float v : coverage.pixels) peak = std::max(peak, v);
  EXPECT_NEAR(peak, 0.8f, 1e-5f);
  EXPECT_EQ(column_ink(2), 0.0f);
}

// A unit sphere rendered at 256² in the default style.
struct RenderedSphere {
  explicit RenderedSphere(int rings)
      : mesh(MakeSphere(glm::vec3(0.0f), 1.0f, rings, 2 * rings)), renderer(mesh) {
    view.width = view.height = 256;
    passes = &renderer.Render(view, style);
  }
  const Mesh mesh;
  Renderer renderer;
  View view;
  const Style style;
  const RenderPasses* passes = nullptr;
};

// A lit sphere: heightening strokes only where the surface faces the light.
TEST(Heightening, OnTheLitSideOnly) {
  RenderedSphere scene(96);
  const Renderer& renderer = scene.renderer;
  const View& view = scene.view;
  const Style& style = scene.style;
  const RenderPasses& p = *scene.passes;
  const glm::vec3 light = LightToWorld(style, view.LightReferenceFor(renderer.bounds()));
  ASSERT_GT(p.heightening_strokes.size(), 20u);
  size_t white = 0, white_lit = 0;
  for (int y = 0; y < 256; ++y)
    for (int x = 0; x < 256; ++x) {
      const size_t i = p.gbuffer.Index(x, y);
      if (p.heightening.pixels[i] < 0.3f || p.gbuffer.prim[i] == kNoFace) continue;
      ++white;
      // The stroke's width and the ridge blur may reach a little below the threshold.
      white_lit += glm::dot(p.gbuffer.normal[i], light) > style.heightening.threshold - 0.15f;
    }
  ASSERT_GT(white, 200u);
  EXPECT_GE(double(white_lit) / white, 0.98);
  // And the wash on the side turned away.
  double wash_dark = 0, wash_lit = 0;
  size_t dark = 0, lit = 0;
  for (size_t i = 0; i < p.wash.pixels.size(); ++i) {
    if (p.gbuffer.prim[i] == kNoFace) continue;
    const float l = glm::dot(p.gbuffer.normal[i], light);
    if (l < -0.3f) wash_dark += p.wash.pixels[i], ++dark;
    if (l > 0.6f) wash_lit += p.wash.pixels[i], ++lit;
  }
  EXPECT_GT(wash_dark / dark, 0.4);
  EXPECT_LT(wash_lit / lit, 0.02);
}

// The frame lays the wash over the paper and the white over the wash in the passes that make
// them: the shading equals the separate stages over the frame's own wash and white, bit for bit.
TEST(MediaStages, FusedPassesEqualTheSeparateStages) {
  const Mesh sphere = MakeSphere(glm::vec3(0.0f), 1.0f, 96, 192);
  Renderer renderer(sphere);
  View view;
  view.width = 200, view.height = 160;
  Style style;
  // Chalk: the tooth's factor on the white too.
  for (const HeighteningMedium medium : {HeighteningMedium::kGouache, HeighteningMedium::kChalk}) {
    style.heightening.medium = medium;
    const RenderPasses& p = renderer.Render(view, style);
    Image expected;
    WashOverPaper(p.gbuffer, p.wash, style, &expected);
    LayWhite(p.heightening, style.heightening.color, &expected);
    ASSERT_EQ(expected.pixels.size(), p.shading.pixels.size());
    size_t differing = 0, white = 0;
    for (size_t i = 0; i < expected.pixels.size(); ++i)
      differing += expected.pixels[i] != p.shading.pixels[i];
    for (float a : p.heightening.pixels) white += a > 0.0f;
    EXPECT_EQ(differing, 0u);
    EXPECT_GT(white, 500u);  // the white was laid
  }
}

// The tone pass reads the softened shadow and lays the cavity's wash as it goes: bit for bit
// what SoftenShadow, ToneImage and LayCavityWash give one after another, whether the shadow is
// left sharp, softened at full resolution or softened as blocks, and in a window of a sheet.
TEST(MediaStages, FusedToneEqualsSoftenToneAndCavity) {
  const Mesh scene = MakeDefaultScene();
  Renderer renderer(scene);
  View view;
  view.width = 180, view.height = 150;
  Style style;
  style.wash.cavity = 1.0f;
  const RenderPasses& p = renderer.Render(view, style);
  const GBuffer& g = p.gbuffer;
  const Camera camera = view.CameraFor(renderer.bounds());
  const glm::vec3 to_light = LightToWorld(style, view.LightReferenceFor(renderer.bounds()));
  Image light;
  LightImage(g, to_light, &light);
  const ToneTable table(style);
  size_t shadowed = 0;
  for (float v : p.shadow.pixels) shadowed += v > 0.0f;
  ASSERT_GT(shadowed, 200u);  // the scene casts shadows: the softening has work to do
  for (const float sigma : {0.0f, 1.0f, 2.5f, 6.0f})
    for (const SheetWindow window : {SheetWindow{0, 0, 180, 150}, SheetWindow{7, 5, 400, 300}}) {
      Image soft, wash, share, a, b, c;
      SoftenShadow(g, window, sigma, p.shadow, &soft, &a, &b);
      ToneImage(g, light, soft, table, &wash, &share);
      const std::vector<float> tone_only = wash.pixels;
      LayCavityWash(g, camera, style, 1.0f, &wash, &a, &b);
      EXPECT_NE(tone_only, wash.pixels);  // the recesses took wash
      Image fused_wash, fused_share;
      const SoftShadowField field = MakeSoftShadow(g, window, sigma, p.shadow, &a, &b);
      const CavityField cavity(g, camera, style, 1.0f, &c, &b);
      ToneImage(g, light, field, table, &cavity, &fused_wash, &fused_share);
      EXPECT_EQ(fused_wash.pixels, wash.pixels) << "sigma " << sigma << " x " << window.x;
      EXPECT_EQ(fused_share.pixels, share.pixels) << "sigma " << sigma << " x " << window.x;
    }
}

// The candidate faces kept between frames hold those of every density they are used for: the
// seeds are those found afresh, seed for seed, as the spacing on the surface grows and shrinks
// (an orbit that reframes the model, a zoom) and when the paper's seed changes.
TEST(Heightening, KeptCandidatesGiveTheSeedsFoundAfresh) {
  RenderedSphere lit(160);
  const Mesh& sphere = lit.mesh;
  const Style& style = lit.style;
  const RenderPasses& p = *lit.passes;
  const Camera camera = lit.view.CameraFor(lit.renderer.bounds());
  SeedCandidates kept;
  size_t kept_calls = 0, calls = 0, seeds = 0;
  for (const uint32_t seed : {1u, 2u})
    for (const float spacing : {0.05f, 0.055f, 0.045f, 0.04f, 0.06f, 0.1f, 0.03f, 0.05f}) {
      const SeedCandidates before = kept;
      std::vector<StrokeSeed> with_kept, afresh;
      HeighteningSeeds(sphere, p.gbuffer, camera, p.heightening_share, style.heightening, seed,
                       spacing, &with_kept, &kept);
      HeighteningSeeds(sphere, p.gbuffer, camera, p.heightening_share, style.heightening, seed,
                       spacing, &afresh);
      kept_calls += before.seed == kept.seed && before.per_area == kept.per_area;
      ++calls;
      ASSERT_EQ(with_kept.size(), afresh.size()) << "spacing " << spacing << " seed " << seed;
      for (size_t k = 0; k < afresh.size(); ++k) {
        EXPECT_EQ(with_kept[k].face, afresh[k].face);
        EXPECT_EQ(with_kept[k].index, afresh[k].index);
        EXPECT_EQ(with_kept[k].pixel, afresh[k].pixel);
      }
      seeds += afresh.size();
    }
  EXPECT_GT(seeds, 500u);
  // Kept across some of the changes, found again for the others.
  EXPECT_GT(kept_calls, 0u);
  EXPECT_LT(kept_calls, calls);
}

TEST(Heightening, DeterministicForASeedAndAnotherForAnother) {
  const Mesh scene = MakeDefaultScene();
  View view;
  view.width = view.height = 200;
  Style style;
  const Frame a = Render(scene, style, view);
  const Frame b = Render(scene, style, view);
  EXPECT_EQ(a.final_image.pixels, b.final_image.pixels);
  style.paper.seed = 2;
  const Frame c = Render(scene, style, view);
  EXPECT_NE(a.heightening.pixels, c.heightening.pixels);
}

// The strokes alone (the heightening pass also holds the ridge lines, which no seed moves).
Image StrokePixels(const RenderPasses& p) {
  Image coverage(p.gbuffer.width, p.gbuffer.height, 1, 0.0f);
  RasterizeStrokes(p.heightening_strokes, &coverage);
  return coverage;
}

// The share of frame b's stroke pixels whose surface point, seen from frame a's camera, lands
// within 1 px of a stroke pixel of frame a.
// strokes_only false: the whole heightening pass (strokes, ridge lines, body).
double KeptUnderMotion(const RenderPasses& pa, const Camera& camera_a, const RenderPasses& b,
                       bool strokes_only = true) {
  const int w = pa.gbuffer.width, h = pa.gbuffer.height;
  const Image a = strokes_only ? StrokePixels(pa) : pa.heightening;
  const Image b_strokes = strokes_only ? StrokePixels(b) : b.heightening;
  const CameraFrame frame = camera_a.Frame();
  size_t total = 0, kept = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = b.gbuffer.Index(x, y);
      if (b_strokes.pixels[i] < 0.3f || b.gbuffer.prim[i] == kNoFace) continue;
      ++total;
      const glm::vec3 q = frame.Project(b.gbuffer.Position(x, y));
      const int qx = int(std::floor(q.x)), qy = int(std::floor(q.y));
      bool near = false;
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx) {
          const int u = qx + dx, v = qy + dy;
          near = u >= 0 && v >= 0 && u < w && v < h && a.At(u, v) >= 0.3f;
        }
      kept += near;
    }
  return total ? double(kept) / total : 0.0;
}

void ExpectOrbitStable(const Mesh& mesh, const glm::vec3& model_up, int size) {
  Renderer renderer(mesh);
  View view;
  view.width = view.height = size;
  view.model_up = model_up;
  Style style;
  const Camera camera0 = view.CameraFor(renderer.bounds());
  const glm::vec3 light = LightToWorld(style, view.LightReferenceFor(renderer.bounds()));
  const RenderPasses first = renderer.Render(camera0, light, style);
  view.azimuth_deg = 1.0f;
  const Camera camera1 = view.CameraFor(renderer.bounds());
  const RenderPasses moved = renderer.Render(camera1, light, style);
  style.paper.seed = 7;
  const RenderPasses other_seed = renderer.Render(camera1, light, style);
  const double same = KeptUnderMotion(first, camera0, moved);
  const double other = KeptUnderMotion(first, camera0, other_seed);
  std::printf("1 degree orbit at %d²: %.1f%% of stroke pixels kept, %.1f%% with another seed\n",
              size, 100 * same, 100 * other);
  // Within 1 px of any stroke of a dense hatching is often true by chance: another seed keeps
  // fewer, and loses at least three times as many.
  EXPECT_GE(same, 0.8);
  EXPECT_GE(KeptUnderMotion(first, camera0, moved, /*strokes_only=*/false), 0.8);
  EXPECT_LT(other, same - 0.1);
  EXPECT_GT(1.0 - other, 3.0 * (1.0 - same));
}

TEST(Heightening, AttachedToTheSurfaceUnderAnOrbit) {
  ExpectOrbitStable(MakeDefaultScene(), glm::vec3(0, 1, 0), 384);
}

TEST(Heightening, SharedModelsAttachedToTheSurfaceUnderAnOrbit) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  ExpectOrbitStable(LoadMesh(testing::SharedPath("models/igea.ply")), glm::vec3(0, 1, 0), 512);
  ExpectOrbitStable(LoadMesh(testing::SharedPath("models/nefertiti.obj")), glm::vec3(0, 0, 1), 512);
}

void ExpectBadStyle(const std::string& json_text, const std::string& key) {
  try {
    StyleFromJson(nlohmann::json::parse(json_text), "bad.json");
    ADD_FAILURE() << json_text << " was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  }
}

TEST(MediaStyle, BadValuesNameTheKey) {
  ExpectBadStyle(R"({"heightening": {"spacing_px": -3}})", "heightening.spacing_px");
  ExpectBadStyle(R"({"heightening": {"density": 1.5}})", "heightening.density");
  ExpectBadStyle(R"({"heightening": {"medium": "oil"}})", "heightening.medium");
  ExpectBadStyle(R"({"wash": {"passes": 0}})", "wash.passes");
  ExpectBadStyle(R"({"hatching": {"spacing_px": "wide"}})", "hatching.spacing_px");
  ExpectBadStyle(R"({"hatching": {"opacity": 1e30}})", "hatching.opacity");
  ExpectBadStyle(R"({"hatching": {"angel_deg": 3}})", "hatching.angel_deg");
  ExpectBadStyle(R"({"wash": {"color": [0.8, "brown", 0.5]}})", "wash.color");
  ExpectBadStyle(R"({"shading": {"model": "watercolour"}})", "shading.model");
  // A style built in code is checked against the same ranges.
  Style style;
  style.heightening.taper = 0.9f;
  std::string why;
  EXPECT_FALSE(style.IsValid(&why));
  EXPECT_NE(why.find("heightening.taper"), std::string::npos) << why;
  EXPECT_THROW(Render(MakeDefaultScene(), style, View{}), InputError);
}

TEST(MediaStyle, PresetsKeepTheirModels) {
  EXPECT_EQ(PresetStyle("campelo").shading.model, ShadingModel::kMedia);
  EXPECT_EQ(PresetStyle("section3").shading.model, ShadingModel::kSection3);
  EXPECT_EQ(PresetStyle("section3").shading.ambient_brightness, 0.55f);
  // A written style reads back the same, media keys included.
  Style s;
  s.heightening.medium = HeighteningMedium::kChalk;
  s.wash.passes = 5;
  const Style back = StyleFromJson(StyleToJson(s), "round trip");
  EXPECT_EQ(back.heightening, s.heightening);
  EXPECT_EQ(back.wash, s.wash);
}

TEST(StrokeOutline, EnclosesTheCentrelineAtItsWidth) {
  Stroke s;
  s.points = {{10, 10}, {20, 10}, {30, 10}};
  s.widths = {0, 4, 0};
  const std::vector<glm::vec2> outline = StrokeOutline(s);
  ASSERT_EQ(outline.size(), 6u);
  EXPECT_NEAR(std::abs(outline[1].y - outline[4].y), 4.0f, 1e-5f);  // the middle point's sides
  EXPECT_NEAR(outline[0].y, 10.0f, 1e-5f);                          // a pointed end
}

}  // namespace
}  // namespace campelo
