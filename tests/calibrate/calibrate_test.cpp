// calibrate/ (paper §3.3.1, §3.4.1, §3.5.1): known answers on synthetic scans and guide sets made
// here, every input format, bad input, and a smoke run over the shared scans.
#include <campelo/style.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calibrate/guides.h"
#include "calibrate/light_fit.h"
#include "calibrate/line_calibration.h"
#include "calibrate/style_fit.h"
#include "calibrate/tone_calibration.h"
#include "core/error.h"
#include "core/mat_image.h"
#include "render/sheet/paper_texture.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

GuideSet GuidesToward(double azimuth_deg, int count, double noise, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const glm::dvec2 toward(std::cos(glm::radians(azimuth_deg)),
                          -std::sin(glm::radians(azimuth_deg)));
  GuideSet set;
  set.source = "synthetic";
  for (int k = 0; k < count; ++k) {
    const glm::dvec2 object(300 + 400 * u(rng), 300 + 400 * u(rng));
    const double length = 100 + 200 * u(rng);
    set.guides.push_back({object - toward * length + glm::dvec2(n(rng), n(rng)),
                          object + glm::dvec2(n(rng), n(rng))});
  }
  return set;
}

double AngleError(double a, double b) {
  const double d = std::fmod(std::abs(a - b), 360.0);
  return d > 180 ? 360 - d : d;
}

TEST(LightFit, DirectionsAllRoundTheCircleIncludingVertical) {
  for (double az = 0; az < 360; az += 15) {
    const LightFit fit = FitLight(GuidesToward(az, 6, 0.0, 1), LightFitOptions{});
    EXPECT_LT(AngleError(fit.azimuth_deg, az), 1e-6) << az;
    EXPECT_TRUE(fit.summary.usable);
    EXPECT_TRUE(fit.outliers.empty());
    EXPECT_EQ(fit.model, "directional");
    EXPECT_GE(fit.azimuth_deg, 0.0);
    EXPECT_LT(fit.azimuth_deg, 360.0);
  }
  // Across the 0/360 seam: guides at 359° and 1° average to 0°, not 180°.
  GuideSet seam;
  seam.source = "seam";
  seam.guides = {{{100, 500}, {300, 500 + 200 * std::tan(glm::radians(1.0))}},
                 {{100, 600}, {300, 600 - 200 * std::tan(glm::radians(1.0))}}};
  EXPECT_LT(AngleError(FitLight(seam, LightFitOptions{}).azimuth_deg, 0.0), 1e-6);
}

TEST(LightFit, NoisyGuidesGiveAnIntervalThatHoldsTheTruth) {
  int covered = 0;
  for (int seed = 0; seed < 40; ++seed) {
    const LightFit fit = FitLight(GuidesToward(60, 8, 3.0, seed), LightFitOptions{});
    EXPECT_LT(AngleError(fit.azimuth_deg, 60), 3.0);
    EXPECT_GT(fit.azimuth_sigma_deg, 0.0);
    covered += AngleError(fit.azimuth_deg, 60) <= fit.azimuth_ci95_deg;
  }
  EXPECT_GE(covered, 33);  // 95% nominal; 33 of 40 is far below any plausible miss rate
}

TEST(LightFit, GrossOutlierIsFlaggedAndIgnored) {
  GuideSet set = GuidesToward(200, 8, 1.0, 3);
  const glm::dvec2 mid = set.guides[2].object;
  set.guides[2].shadow = mid + glm::dvec2(-150, -150);  // 45°+ off
  const LightFit fit = FitLight(set, LightFitOptions{});
  ASSERT_EQ(fit.outliers, std::vector<int>{2});
  EXPECT_LT(AngleError(fit.azimuth_deg, 200), 1.0);
  EXPECT_GT(std::abs(fit.residuals_deg[2]), 20.0);
}

TEST(LightFit, ConvergingGuidesChooseThePointModel) {
  const glm::dvec2 light(420, -300);  // above the image, y down
  GuideSet set;
  set.source = "converging";
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, 0.5);
  for (int k = 0; k < 8; ++k) {
    const glm::dvec2 object(150 + 90 * k, 500 + 30 * (k % 3));
    const glm::dvec2 shadow = object + glm::normalize(object - light) * 150.0;
    set.guides.push_back(
        {shadow + glm::dvec2(n(rng), n(rng)), object + glm::dvec2(n(rng), n(rng))});
  }
  const LightFit fit = FitLight(set, LightFitOptions{});
  EXPECT_EQ(fit.model, "point");
  ASSERT_TRUE(fit.light_position_px.has_value());
  EXPECT_LT(glm::length(*fit.light_position_px - light), 25.0);
  // Parallel guides keep the directional model.
  EXPECT_EQ(FitLight(GuidesToward(90, 8, 0.5, 9), LightFitOptions{}).model, "directional");
}

TEST(LightFit, ElevationFromSizePairs) {
  GuideSet set = GuidesToward(135, 4, 0.0, 2);
  for (double h : {60.0, 100.0, 150.0}) {
    const double shadow = h / std::tan(glm::radians(40.0));
    set.sizes.push_back({{0, 0}, {0, h}, {10, 0}, {10 + shadow, 0}});
  }
  const LightFit fit = FitLight(set, LightFitOptions{});
  EXPECT_TRUE(fit.elevation_measured);
  EXPECT_NEAR(fit.elevation_deg, 40.0, 1e-6);
  // The paper's case: shadows as long as the parts → 45°; direction in the camera frame.
  GuideSet paper = GuidesToward(135, 3, 0.0, 4);
  paper.sizes.push_back({{0, 0}, {0, 80}, {0, 0}, {80, 0}});
  const LightFit p = FitLight(paper, LightFitOptions{});
  EXPECT_NEAR(p.elevation_deg, 45.0, 1e-9);
  EXPECT_NEAR(p.direction.x, -0.5, 1e-6);
  EXPECT_NEAR(p.direction.y, 0.5, 1e-6);
  EXPECT_NEAR(p.direction.z, std::sqrt(0.5), 1e-6);
}

TEST(LightFit, AnAssumedElevationIsAWarningAndNoPointModelIsReportedUnfitted) {
  std::vector<std::string> warnings;
  const WarningSink previous = SetWarningSink([&](const std::string& w) { warnings.push_back(w); });
  const LightFit fit = FitLight(GuidesToward(120, 3, 0.0, 5), LightFitOptions{});
  SetWarningSink(previous);
  EXPECT_FALSE(fit.elevation_measured);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("elevation was not measured"), std::string::npos);
  // Three guides cannot test a point light: not fitted, and said so, not "p = 1".
  EXPECT_FALSE(fit.point_model_fitted);
  EXPECT_NE(fit.point_model_note.find("needs 4 inlier guides, there are 3"), std::string::npos);
  // Size pairs measure it: no warning.
  GuideSet measured = GuidesToward(120, 5, 0.5, 5);
  measured.sizes.push_back({{0, 0}, {0, 80}, {0, 0}, {80, 0}});
  warnings.clear();
  const WarningSink again = SetWarningSink([&](const std::string& w) { warnings.push_back(w); });
  const LightFit m = FitLight(measured, LightFitOptions{});
  SetWarningSink(again);
  EXPECT_TRUE(warnings.empty());
  EXPECT_TRUE(m.point_model_fitted);
  // Exactly parallel guides have no point to converge to.
  GuideSet parallel = GuidesToward(120, 5, 0.0, 5);
  parallel.sizes = measured.sizes;
  const LightFit p = FitLight(parallel, LightFitOptions{});
  EXPECT_FALSE(p.point_model_fitted);
  EXPECT_NE(p.point_model_note.find("parallel"), std::string::npos);
}

TEST(LightFit, BadGuidesAreClearErrors) {
  GuideSet one = GuidesToward(10, 1, 0.0, 1);
  EXPECT_THROW(FitLight(one, LightFitOptions{}), InputError);
  GuideSet zero = GuidesToward(10, 3, 0.0, 1);
  zero.guides[1].shadow = zero.guides[1].object;
  try {
    FitLight(zero, LightFitOptions{});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("guide 1 has zero length"), std::string::npos);
  }
  GuideSet nan = GuidesToward(10, 3, 0.0, 1);
  nan.guides[0].object.x = std::nan("");
  EXPECT_THROW(FitLight(nan, LightFitOptions{}), InputError);
}

TEST(Guides, JsonCsvAndSvgWithTransformsAgree) {
  testing::TempDir dir;
  testing::WriteFile(
      dir.File("g.json"),
      R"({"image": {"width": 800, "height": 600}, "guides": [{"shadow": [100, 200], "object": [150, 120]},
                     {"shadow": [300, 400], "object": [350, 320]}], "sizes": [{"object": [[0,0],[0,50]], "shadow": [[0,0],[50,0]]}]})");
  testing::WriteFile(dir.File("g.csv"),
                     "kind,shadow_x,shadow_y,object_x,object_y,shadow_x2,shadow_y2,object_x2,"
                     "object_y2\nguide,100,200,150,120,,,,\nguide,300,400,350,320,,,,\n"
                     "size,0,0,0,0,50,0,0,50\n");
  testing::WriteFile(dir.File("plain.csv"),
                     "shadow_x,shadow_y,object_x,object_y\n100,200,150,120\n300,400,350,320\n");
  // The same two guides through nested transforms: translate, scale, a rotation by 90° about a
  // point, and a matrix; one as a relative path, one as a line.
  testing::WriteFile(dir.File("g.svg"), R"SVG(<?xml version="1.0"?>
<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" viewBox="0 0 800 600">
  <g inkscape:label="guides" transform="translate(100,200)">
    <g transform="scale(2)"><path d="m 0,0 25,-40"/></g>
    <g transform="rotate(90 0 0)"><line x1="200" y1="-200" x2="120" y2="-250"/></g>
  </g>
  <g inkscape:label="sizes" transform="matrix(1 0 0 1 10 10)">
    <line x1="-10" y1="-10" x2="-10" y2="40"/><line x1="-10" y1="-10" x2="40" y2="-10"/>
  </g>
  <g inkscape:label="other"><line x1="0" y1="0" x2="1" y2="1"/></g>
</svg>)SVG");
  const GuideSet j = LoadGuides(dir.File("g.json")), c = LoadGuides(dir.File("g.csv")),
                 s = LoadGuides(dir.File("g.svg"));
  ASSERT_EQ(s.guides.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    for (const GuideSet* other : {&c, &s}) {
      EXPECT_NEAR(glm::length(other->guides[i].shadow - j.guides[i].shadow), 0.0, 1e-9) << i;
      EXPECT_NEAR(glm::length(other->guides[i].object - j.guides[i].object), 0.0, 1e-9) << i;
    }
  }
  EXPECT_EQ(LoadGuides(dir.File("plain.csv")).guides.size(), 2u);
  for (const GuideSet* set : {&j, &c, &s}) {
    ASSERT_EQ(set->sizes.size(), 1u);
    EXPECT_NEAR(glm::length(set->sizes[0].object_b - glm::dvec2(0, 50)), 0.0, 1e-9);
    EXPECT_NEAR(glm::length(set->sizes[0].shadow_b - glm::dvec2(50, 0)), 0.0, 1e-9);
  }
  testing::WriteFile(dir.File("badkind.csv"),
                     "kind,shadow_x,shadow_y,object_x,object_y\nguide,1,2,3,4\nsizes,5,6,7,8\n");
  try {
    LoadGuides(dir.File("badkind.csv"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 3, column 'kind'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.image_width, 800);
  testing::WriteFile(dir.File("bad.json"), R"({"guides": [{"shadow": [1, 2], "objekt": [3, 4]}]})");
  EXPECT_THROW(LoadGuides(dir.File("bad.json")), InputError);
  testing::WriteFile(dir.File("bad.csv"),
                     "shadow_x,shadow_y,object_x,object_y\n1,2,three,4\n5,6,7,8\n");
  EXPECT_THROW(LoadGuides(dir.File("bad.csv")), InputError);
}

// A synthetic scan: paper at 0.62 with anti-aliased strokes of brightness 0.3, 2 and 4 px wide.
Scan SyntheticScan(cv::Mat* core_mask) {
  const int w = 400, h = 300;
  Scan scan;
  scan.path = "synthetic";
  cv::Mat coverage = cv::Mat::zeros(h * 4, w * 4, CV_32F);  // 4× supersampled
  for (int k = 0; k < 5; ++k) {
    const int width = k < 3 ? 2 : 4;
    cv::line(coverage, cv::Point(40 * 4, (40 + 50 * k) * 4), cv::Point(360 * 4, (60 + 50 * k) * 4),
             cv::Scalar(1.0), width * 4);
  }
  cv::Mat small;
  cv::resize(coverage, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  scan.brightness = 0.62f - (0.62f - 0.3f) * small;
  std::vector<cv::Mat> channels = {scan.brightness * 0.9f + 0.05f, scan.brightness,
                                   scan.brightness * 1.1f - 0.05f};
  cv::merge(channels, scan.rgb);
  *core_mask = small > 0.02f;
  return scan;
}

TEST(LineCalibration, MaskedStrokesGiveTheirToneAndWidth) {
  cv::Mat mask;
  const Scan scan = SyntheticScan(&mask);
  const LineCalibration c = CalibrateLines(scan, mask, LineCalibrationOptions{});
  EXPECT_GT(c.fringe_pixels, 0u);  // the anti-aliased edge is told apart
  EXPECT_NEAR(c.brightness_low, 0.30, 0.02);
  EXPECT_LT(c.brightness_high, 0.48);
  EXPECT_GT(c.width_px_p90, 3.0);
  EXPECT_GT(c.width_px_median, 1.5);
  EXPECT_LT(c.width_px_median, 3.5);
}

TEST(LineCalibration, AutomaticExtractionFindsTheStrokes) {
  cv::Mat truth;
  const Scan scan = SyntheticScan(&truth);
  const cv::Mat found = ExtractLineMask(scan, LineCalibrationOptions{});
  const double overlap = cv::countNonZero(found & truth) / double(cv::countNonZero(truth));
  const double spurious =
      cv::countNonZero(found & ~truth) / double(std::max(1, cv::countNonZero(found)));
  EXPECT_GT(overlap, 0.6);
  EXPECT_LT(spurious, 0.1);
  const LineCalibration c = CalibrateLines(scan, cv::Mat(), LineCalibrationOptions{});
  EXPECT_NEAR(c.brightness_low, 0.30, 0.03);
  cv::Mat empty_mask = cv::Mat::zeros(truth.size(), CV_8UC1);
  EXPECT_THROW(CalibrateLines(scan, empty_mask, LineCalibrationOptions{}), InputError);
}

// Strokes of one known width: straight, slanted and curved pen lines (anti-aliased, 4×
// supersampled) on a toned, grainy paper, spaced well apart.
Scan StrokesOfWidth(double width_px, uint64_t seed) {
  const int w = 480, h = 360, ss = 4;
  cv::Mat coverage = cv::Mat::zeros(h * ss, w * ss, CV_32F);
  const int thickness = std::max(1, int(std::lround(width_px * ss)));
  for (int k = 0; k < 4; ++k) {
    const int y = (50 + 80 * k) * ss;
    cv::line(coverage, cv::Point(40 * ss, y), cv::Point(250 * ss, y + (k - 1) * 25 * ss),
             cv::Scalar(1.0), thickness, cv::LINE_8);
  }
  for (int k = 0; k < 3; ++k)
    cv::ellipse(coverage, cv::Point((330 + 40 * k) * ss, 180 * ss),
                cv::Size((40 + 25 * k) * ss, (70 + 30 * k) * ss), 0, 200, 340, cv::Scalar(1.0),
                thickness, cv::LINE_8);
  cv::Mat small;
  cv::resize(coverage, small, cv::Size(w, h), 0, 0, cv::INTER_AREA);
  cv::Mat grain(h, w, CV_32F);
  cv::RNG rng(seed);
  rng.fill(grain, cv::RNG::NORMAL, 0.0, 0.015);
  Scan scan;
  scan.path = "strokes " + std::to_string(width_px) + " px";
  scan.brightness = 0.62f - (0.62f - 0.25f) * small + grain;
  std::vector<cv::Mat> channels = {scan.brightness * 0.9f + 0.05f, scan.brightness,
                                   scan.brightness * 1.1f - 0.05f};
  cv::merge(channels, scan.rgb);
  return scan;
}

TEST(LineCalibration, WidthsOfKnownStrokesFrom1To8Px) {
  for (double width : {1.0, 2.0, 4.0, 8.0}) {
    SCOPED_TRACE(width);
    const LineCalibration c =
        CalibrateLines(StrokesOfWidth(width, 3), cv::Mat(), LineCalibrationOptions{});
    std::printf("width %.0f: p10 %.2f p25 %.2f median %.2f p75 %.2f p90 %.2f (dt %.2f)\n", width,
                c.width_px_p10, c.width_px_p25, c.width_px_median, c.width_px_p75, c.width_px_p90,
                c.width_px_dt_median);
    EXPECT_NEAR(c.width_px_median, width, 0.15 * width + 0.3);
    EXPECT_LE(c.width_px_p25, c.width_px_median);
    EXPECT_GE(c.width_px_p75, c.width_px_median);
  }
}

TEST(ToneCalibration, RegionsGiveTheirTones) {
  Scan scan;
  scan.path = "tones";
  scan.rgb = cv::Mat(200, 200, CV_32FC3, cv::Scalar(0.40, 0.50, 0.60));
  scan.rgb(cv::Rect(0, 100, 100, 100)) = cv::Scalar(0.55, 0.55, 0.55);
  scan.rgb(cv::Rect(100, 100, 100, 100)) = cv::Scalar(0.72, 0.72, 0.72);
  scan.rgb(cv::Rect(150, 150, 20, 20)) = cv::Scalar(0.95, 0.95, 0.95);
  scan.brightness = LumaOf(scan.rgb);
  testing::TempDir dir;
  testing::WriteFile(dir.File("r.json"),
                     R"({"regions": [{"label": "paper", "rect": [0, 0, 200, 100]},
    {"label": "darkest", "rect": [0, 100, 100, 100]}, {"label": "light", "polygon": [[100,100],[200,100],[200,200],[100,200]]},
    {"label": "specular", "rect": [150, 150, 20, 20]}]})");
  const ToneCalibration t =
      CalibrateTones(scan, LoadRegions(dir.File("r.json"), 200, 200), cv::Mat());
  EXPECT_NEAR(t.paper_color.r, 0.40, 1e-5);
  EXPECT_NEAR(t.paper_color.b, 0.60, 1e-5);
  EXPECT_NEAR(t.ambient_brightness, 0.55, 1e-5);
  EXPECT_NEAR(t.light_high, 0.72, 1e-5);
  EXPECT_NEAR(t.specular_fraction, 400.0 / 10000.0, 0.01);
  EXPECT_NEAR(t.diffuse, 0.72 - 0.55, 1e-5);
  testing::WriteFile(dir.File("out.json"),
                     R"({"regions": [{"label": "paper", "rect": [150, 150, 100, 10]}]})");
  EXPECT_THROW(LoadRegions(dir.File("out.json"), 200, 200), InputError);
  testing::WriteFile(dir.File("label.json"),
                     R"({"regions": [{"label": "sky", "rect": [0, 0, 10, 10]}]})");
  EXPECT_THROW(LoadRegions(dir.File("label.json"), 200, 200), InputError);
}

// A synthetic sheet with a known wash, a known tooth and white strokes over a lit region: the
// fitted keys render the wash's colour back, the tooth's amplitude back (through the
// renderer's own texture), and more strokes ask for a higher density.
TEST(MediaCalibration, KnownWashToothAndStrokes) {
  const glm::vec3 paper(0.55f, 0.63f, 0.72f), transmittance(0.8f, 0.62f, 0.45f);
  const float depth = 0.7f;
  auto sheet = [&](int stroke_every) {
    Scan scan;
    scan.path = "synthetic";
    scan.rgb = cv::Mat(400, 400, CV_32FC3, cv::Scalar(paper.r, paper.g, paper.b));
    const glm::vec3 washed = paper * (glm::vec3(1.0f) - depth * (glm::vec3(1.0f) - transmittance));
    scan.rgb(cv::Rect(0, 200, 200, 200)) = cv::Scalar(washed.r, washed.g, washed.b);
    for (int y = 210; y < 390; y += stroke_every)  // white strokes, 2 px thick
      cv::line(scan.rgb, cv::Point(210, y), cv::Point(390, y), cv::Scalar(0.95, 0.95, 0.92), 2);
    // Tooth: ±3 % noise on the paper, fine.
    cv::Mat noise(400, 400, CV_32FC1);
    cv::RNG(1).fill(noise, cv::RNG::NORMAL, 0.0, 0.03);
    std::vector<cv::Mat> channels;
    cv::split(scan.rgb, channels);
    for (cv::Mat& c : channels) c = c.mul(1.0 + noise);
    cv::merge(channels, scan.rgb);
    scan.brightness = LumaOf(scan.rgb);
    return scan;
  };
  std::vector<ToneRegion> regions = {{"paper", {{0, 0}, {400, 0}, {400, 190}, {0, 190}}},
                                     {"darkest", {{0, 200}, {200, 200}, {200, 400}, {0, 400}}},
                                     {"light", {{200, 200}, {400, 200}, {400, 400}, {200, 400}}}};
  const Scan sparse = sheet(20), dense = sheet(6);
  const ToneCalibration tones = CalibrateTones(sparse, regions, cv::Mat());
  const Style base = PresetStyle("campelo");
  const MediaCalibration m = CalibrateMedia(sparse, regions, cv::Mat(), tones, base);
  for (int k = 0; k < 3; ++k) {
    const float expected = 1.0f - depth * (1.0f - transmittance[k]);
    const float rendered = 1.0f - m.wash_depth * (1.0f - m.wash_color[k]);
    EXPECT_NEAR(rendered, expected, 0.03f) << "channel " << k;
  }
  EXPECT_GT(m.wash_color.r, m.wash_color.g);  // warm: more blue absorbed
  EXPECT_GT(m.wash_color.g, m.wash_color.b);
  // The tooth: a sheet rendered with the fitted grain shows the scan's amplitude.
  EXPECT_GT(m.grain, 0.05f);
  PaperStyle fitted = base.paper;
  fitted.grain = m.grain, fitted.mottle = 0;
  Image factors;
  MakePaperTexture(fitted, 1.0f, 400, 400, {}, &factors);
  cv::Mat y(400, 400, CV_32FC1), low;
  for (int i = 0; i < 400 * 400; ++i)
    y.at<float>(i / 400, i % 400) = factors.At(i % 400, i / 400, 0);
  cv::GaussianBlur(y, low, cv::Size(0, 0), 8.0);
  cv::Scalar mean, sd;
  cv::meanStdDev(y - low, mean, sd);
  EXPECT_NEAR(sd[0] * tones.paper_brightness, m.paper_grain_sd, 0.25 * m.paper_grain_sd);
  // Denser strokes over the lit region: a denser heightening.
  const MediaCalibration md = CalibrateMedia(dense, regions, cv::Mat(), tones, base);
  EXPECT_GT(md.white_stroke_share, 2.0 * m.white_stroke_share);
  EXPECT_GT(md.heightening_density, m.heightening_density);
}

TEST(Calibrate, SharedScansSmoke) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  for (const auto& entry : std::filesystem::directory_iterator(testing::SharedPath("scans"))) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".png" && ext != ".jpg") continue;
    const Scan scan = LoadScan(entry.path().string());
    const LineCalibration lines = CalibrateLines(scan, cv::Mat(), LineCalibrationOptions{});
    const std::string name = entry.path().filename().string();
    EXPECT_GT(lines.line_pixels, 500u) << name;
    EXPECT_LT(lines.line_pixels, size_t(scan.rgb.total() / 4)) << name;
    EXPECT_GE(lines.brightness_low, 0.0) << name;
    EXPECT_LT(lines.brightness_low, lines.brightness_high) << name;
    EXPECT_LE(lines.brightness_high, 1.0) << name;
    EXPECT_GE(lines.width_px_median, 1.0) << name;
    EXPECT_LE(lines.width_px_median, 6.0) << name;
    const ToneCalibration tones = EstimateTones(scan, lines.mask);
    EXPECT_GT(tones.paper_brightness, 0.15) << name;
    EXPECT_LT(tones.paper_brightness, 0.95) << name;
    EXPECT_LT(tones.ambient_brightness, tones.light_high) << name;
  }
}

TEST(Calibrate, FitWritesAStyleThatRenderAccepts) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  StyleFitOptions o;
  o.scan_path =
      testing::SharedPath("scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png");
  o.guides_path = std::string(CAMPELO_SOURCE_DIR) + "/docs/calibration/veronese_guides.svg";
  const StyleFitResult r = FitStyle(o);
  ASSERT_TRUE(r.light.has_value());
  EXPECT_EQ(r.guides->guides.size(), 6u);
  testing::TempDir dir;
  SaveStyle(r.style, dir.File("style.json"));
  const Style back = LoadStyle(dir.File("style.json"));
  EXPECT_NEAR(back.lines.brightness_dark, r.lines.brightness_low, 1e-6);
  EXPECT_NEAR(glm::length(back.light.direction - glm::vec3(r.light->direction)), 0.0, 1e-5);
  // The media keys come from the scan: a warm bistre wash, the sheet's own tooth.
  EXPECT_GT(back.wash.color.r, back.wash.color.b);
  EXPECT_NEAR(back.paper.grain, r.media.grain, 1e-6);
  EXPECT_GT(r.media.pixels_wash, 1000u);
  EXPECT_GT(r.media.pixels_lit, 1000u);
}

}  // namespace
}  // namespace campelo
