// Closed-loop style matching (evaluate/style_match.h): a known answer on a synthetic "drawing"
// (a render of known keys), the options' and the job's bad input, and one shared head at a
// small budget.
#include "evaluate/style_match.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "app/jobs/match_job.h"
#include "core/error.h"
#include "core/mat_image.h"
#include "evaluate/match_report.h"
#include "render/frame/renderer.h"
#include "render/style/style_schema.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

using testing::SharedAvailable;
using testing::SharedPath;
using testing::TempDir;

StyleProfile ProfileOf(const Mesh& mesh, const View& view, const Style& style) {
  Renderer renderer(mesh);
  const RenderPasses& passes = renderer.Render(view, style);
  cv::Mat mask;
  ToMat(CoverageMask(passes.gbuffer)).convertTo(mask, CV_8UC1, 255.0);
  return ProfileRender(ToMat(passes.final_image), mask > 127, 256, "known style");
}

// A loop over `keys` in the "drawing's" own frame (size² pixels), the light held.
StyleMatchOptions LoopOptions(std::vector<std::string> keys, int budget, int size) {
  StyleMatchOptions options;
  options.keys = std::move(keys);
  options.match_light = false;
  options.budget = budget;
  options.render_height = options.render_width = size;
  return options;
}

// The "drawing" is a render of known keys; starting from the preset, the match recovers them.
TEST(StyleMatch, RecoversTheKeysOfASyntheticDrawing) {
  View view;
  const Mesh mesh = LoadMeshForView("", &view);
  view.width = view.height = 160;
  Style known = PresetStyle("campelo");
  known.wash.depth = 0.45f;
  known.heightening.density = 0.5f;
  known.pen.ink = 0.5f;
  // At 160² the shade's hatching lines are under three pixels apart and are laid as their mean
  // tone, which a profile cannot tell from wash depth and pen ink (tried: hatching.opacity 0.3
  // came back as 0.83, pen.ink 0.5 as 0.72). This is a test of the loop: no hatching.
  known.hatching.density = 0.0f;
  // Likewise the white hatching, which would carry most of the white that heightening.density's
  // strokes are to be recovered from.
  known.heightening.hatch = 0.0f;
  // And a contour kept in the light as well as in the shade, so that pen.ink has lines to show
  // in (the preset loses a third of them to the light, tried: 0.5 came back as 0.75).
  known.pen.lost_light = 0.9f, known.pen.light_weight = 0.3f;
  const StyleProfile target = ProfileOf(mesh, view, known);

  StyleMatchOptions options =
      LoopOptions({"wash.depth", "heightening.density", "pen.ink"}, 150, 160);
  options.seed = uint32_t(known.paper.seed);
  Style start = PresetStyle("campelo");
  start.hatching.density = 0.0f;
  start.heightening.hatch = 0.0f;
  start.pen.lost_light = 0.9f, start.pen.light_weight = 0.3f;
  const StyleMatchSummary s = MatchStyle(mesh, view, start, target, options);
  std::printf(
      "recovered wash.depth %.3f heightening.density %.3f pen.ink %.3f, distance %.3f -> "
      "%.3f after %d renders (%s)\n",
      s.style.wash.depth, s.style.heightening.density, s.style.pen.ink, s.start_distance,
      s.final_distance, s.evaluations, s.termination.c_str());
  EXPECT_NEAR(s.style.wash.depth, 0.45, 0.08);
  EXPECT_NEAR(s.style.heightening.density, 0.5, 0.15);
  EXPECT_NEAR(s.style.pen.ink, 0.5, 0.15);
  EXPECT_LT(s.final_distance, 0.5 * s.start_distance);
  // The scores are not compared: the judge takes neither render for a drawing (both score near
  // 0), so the loop is judged by its distance, which asks the render to look as much like a
  // drawing as its target does.
  EXPECT_LE(s.evaluations, options.budget);
  // Deterministic for the seed: a shorter run retraces the same first renders.
  StyleMatchOptions shorter = options;
  shorter.budget = 30;
  const StyleMatchSummary again = MatchStyle(mesh, view, start, target, shorter);
  ASSERT_EQ(again.history.size(), 30u);
  for (size_t i = 0; i < again.history.size(); ++i)
    EXPECT_EQ(again.history[i].distance, s.history[i].distance) << i;
}

// The probe's renders: after the start, one per key, each changing that key alone (over the
// best so far) to halfway toward the far end of its range; a change is kept only when it lowers
// the distance. Without it the search begins at once.
TEST(StyleMatch, ProbesEachKeyHalfwayToItsFarEndFirst) {
  View view;
  const Mesh mesh = LoadMeshForView("", &view);
  view.width = view.height = 96;
  Style known = PresetStyle("campelo");
  known.wash.depth = 0.3f;
  const StyleProfile target = ProfileOf(mesh, view, known);
  StyleMatchOptions options = LoopOptions({"wash.depth", "pen.ink", "hatching.restraint"}, 8, 96);
  const StyleMatchSummary s = MatchStyle(mesh, view, PresetStyle("campelo"), target, options);
  ASSERT_GE(s.history.size(), 4u);
  std::vector<double> best = s.history[0].x;
  double best_distance = s.history[0].distance;
  for (size_t k = 0; k < options.keys.size(); ++k) {
    const MatchEvaluation& e = s.history[k + 1];
    for (size_t i = 0; i < best.size(); ++i) {
      const double expected = i != k          ? best[i]
                              : best[i] > 0.5 ? 0.5 * best[i]
                                              : 0.5 * (best[i] + 1);
      EXPECT_DOUBLE_EQ(e.x[i], expected) << options.keys[k] << " render, key " << options.keys[i];
    }
    if (e.distance < best_distance) best = e.x, best_distance = e.distance;
    EXPECT_DOUBLE_EQ(e.best, best_distance);
  }
  options.probe_halfway = false;
  const StyleMatchSummary plain = MatchStyle(mesh, view, PresetStyle("campelo"), target, options);
  EXPECT_NE(plain.history[1].x, s.history[1].x);
}

TEST(StyleMatch, OptionsNameWhatIsWrong) {
  std::string why;
  StyleMatchOptions o;
  EXPECT_TRUE(o.IsValid(&why)) << why;
  o.budget = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("budget"), std::string::npos);
  o = {};
  o.keys = {"wash.depth", "wash.nonsense"};
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("wash.nonsense"), std::string::npos);
  o.keys = {"pen.enabled"};  // a switch, not a number
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("pen.enabled"), std::string::npos);
  o = {};
  o.render_height = 4000;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("height"), std::string::npos);
}

TEST(StyleMatch, DistanceIsZeroForTheSameProfileAndTermsAreCapped) {
  cv::Mat rgb(128, 128, CV_32FC3);
  cv::randu(rgb, cv::Scalar(0.3, 0.3, 0.3), cv::Scalar(0.7, 0.7, 0.7));
  const StyleProfile p = ComputeProfile(rgb, ProfileRegion{}, "noise");
  EXPECT_NEAR(ProfileDistance(CompareProfiles(p, p)), 0.0, 1e-9);
  EXPECT_NEAR(ShareInsideTolerance(CompareProfiles(p, p)), 1.0, 1e-12);
  const cv::Mat flat(128, 128, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
  const ProfileComparison c = CompareProfiles(p, ComputeProfile(flat, ProfileRegion{}, "flat"));
  for (const auto& [name, v] : NormalisedTerms(c)) {
    if (std::isfinite(v)) {
      EXPECT_LE(v, kMatchTermCap) << name;
    }
  }
  EXPECT_GT(ProfileDistance(c), 0.0);
  EXPECT_LE(ProfileDistance(c), 2 * kMatchTermCap);
  // The mean of one profile is itself; of two, each statistic their mean.
  const StyleProfile mean = AverageProfiles({p, p});
  for (const auto& [name, v] : p.stats) {
    if (std::isfinite(v)) {
      EXPECT_NEAR(mean.stats.at(name), v, 1e-12) << name;
    }
  }
  EXPECT_THROW(AverageProfiles({}), InputError);
}

// A scan that exists, for the job's bad-input cases: a 64×64 PNG.
std::string WriteTinyScan(const TempDir& dir) {
  const std::string path = dir.File("scan.png");
  cv::Mat rgb(64, 64, CV_8UC3, cv::Scalar(150, 160, 180));
  WriteMat(rgb, path);
  return path;
}

TEST(StyleMatch, JobBadInputFailsAndWritesNothing) {
  TempDir dir;
  MatchJobOptions o;
  o.targets = {{WriteTinyScan(dir), {}}};
  o.output_path = dir.File("style.json");
  o.report_dir = dir.File("report");
  o.match.budget = 3;
  auto expect_fails = [&](const MatchJobOptions& job, const std::string& needle) {
    try {
      RunMatchJob(job);
      ADD_FAILURE() << "no error for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(job.output_path));
    EXPECT_FALSE(std::filesystem::exists(job.report_dir));
  };
  MatchJobOptions outside = o;
  outside.targets[0].region.rect = cv::Rect2d(40, 40, 100, 100);
  expect_fails(outside, "leaves");
  MatchJobOptions empty_polygon = o;
  empty_polygon.targets[0].region.polygon = {{10, 10}, {20, 10}, {30, 10}};
  expect_fails(empty_polygon, "no area");
  MatchJobOptions bad_key = o;
  bad_key.match.keys = {"heightening.nonsense"};
  expect_fails(bad_key, "heightening.nonsense");
  MatchJobOptions no_budget = o;
  no_budget.match.budget = 0;
  expect_fails(no_budget, "budget");
  MatchJobOptions missing_scan = o;
  missing_scan.targets[0].scan_path = dir.File("missing.png");
  expect_fails(missing_scan, "missing.png");
  MatchJobOptions no_folder = o;
  no_folder.output_path = dir.File("missing/style.json");
  expect_fails(no_folder, "the output folder does not exist");
  MatchJobOptions missing_mesh = o;
  missing_mesh.mesh_path = dir.File("missing.ply");
  expect_fails(missing_mesh, "missing.ply");
}

// One head of the shared scans at a small budget: the match beats the preset it started from.
TEST(StyleMatchShared, OneHeadAtASmallBudget) {
  if (!SharedAvailable()) GTEST_SKIP() << "no ../shared";
  TempDir dir;
  MatchJobOptions o;
  MatchTarget t;
  t.scan_path = SharedPath("scans/03_parmigianino_mystic_marriage_pen_sepia_wash_white.png");
  t.region.rect = cv::Rect2d(650, 420, 200, 190);
  t.region.paper_rect = cv::Rect2d(740, 30, 100, 100);
  o.targets = {t};
  o.mesh_path = SharedPath("models/nefertiti.obj");
  o.view.model_up = glm::vec3(0, 0, 1);
  o.output_path = dir.File("matched.json");
  o.report_dir = dir.File("report");
  o.match.budget = 60;
  o.match.render_height = 128;
  const StyleMatchSummary s = RunMatchJob(o);
  std::printf("%s", MatchSummaryText(s).c_str());
  EXPECT_LT(s.final_distance, 0.6 * s.preset_distance);
  EXPECT_LT(s.final_distance, s.start_distance);
  EXPECT_GT(s.final_score, s.preset_score);
  EXPECT_GT(s.final_inside, s.preset_inside);
  // The style written reads back as the matched style; the report has its files.
  EXPECT_EQ(StyleToJson(LoadStyle(o.output_path)), StyleToJson(s.style));
  for (const char* f :
       {"contact_sheet.png", "convergence.png", "convergence.svg", "convergence.csv", "profile.csv",
        "style_diff.csv", "style.json", "result.json", "summary.md"})
    EXPECT_TRUE(std::filesystem::exists(dir.File(std::string("report/") + f))) << f;
}

}  // namespace
}  // namespace campelo
