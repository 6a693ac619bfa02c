// The drawing judge (evaluate/drawing_judge.h) and its features (evaluate/drawing_features.h):
// known answers on synthetic images (strokes, noise, blur, blank paper), the judge's fit and
// its file, and — on the shared crops — the forced-choice benchmark leave-one-sheet-out,
// against drawings and controls only (renders are in tests/forced_choice_acceptance.sh).
#include "evaluate/drawing_judge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/error.h"
#include "evaluate/deception.h"
#include "evaluate/drawing_features.h"
#include "evaluate/forced_choice.h"
#include "evaluate/profile_score.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

// Paper 0.55 with parallel dark hatching on the lower half and white hatching on the upper.
cv::Mat Hatched(int size) {
  cv::Mat rgb(size, size, CV_32FC3, cv::Scalar(0.62, 0.55, 0.45));
  for (int k = 8; k < size; k += 6) {
    cv::line(rgb, cv::Point(k, size / 2), cv::Point(k - 40, size - 4), cv::Scalar(0.3, 0.22, 0.15),
             1, cv::LINE_AA);
    cv::line(rgb, cv::Point(k, 4), cv::Point(k + 30, size / 2 - 4), cv::Scalar(0.95, 0.93, 0.9), 1,
             cv::LINE_AA);
  }
  return rgb;
}

std::map<std::string, double> Features(const cv::Mat& rgb) {
  std::map<std::string, double> s;
  const cv::Mat figure(rgb.size(), CV_8UC1, cv::Scalar(255));
  AddDrawingFeatures(rgb, figure, glm::dvec3(0.62, 0.55, 0.45), cv::Mat(), &s);
  return s;
}

TEST(DrawingFeatures, StrokesNoiseBlurAndBlankPaperKnownApart) {
  const cv::Mat hatched = Hatched(256);
  cv::Mat noise = hatched.clone(), blurred, blank(256, 256, CV_32FC3, cv::Scalar(0.62, 0.55, 0.45));
  cv::Scalar mean, sd;
  cv::meanStdDev(hatched, mean, sd);
  cv::randn(noise, mean, sd);
  cv::GaussianBlur(hatched, blurred, cv::Size(), 6.0);
  const auto h = Features(hatched), n = Features(noise), b = Features(blurred), p = Features(blank);
  for (const DrawingFeature& f : DrawingFeatures()) EXPECT_TRUE(h.count(f.name)) << f.name;
  // Strokes persist across scales; noise does not.
  EXPECT_GT(h.at("ps_cross_scale_0"), n.at("ps_cross_scale_0") + 0.2);
  // Parallel hatching is oriented; noise is not.
  EXPECT_GT(h.at("ps_anisotropy_0"), n.at("ps_anisotropy_0") + 0.1);
  // A blurred copy loses its fine marks; blank paper has almost no energy at all.
  EXPECT_LT(b.at("ps_fine_coarse_log"), h.at("ps_fine_coarse_log") - 1.0);
  EXPECT_LT(p.at("ps_energy_0"), h.at("ps_energy_0") - 3.0);
  // The hatching runs at one angle in each family: its direction entropy is low, noise's high.
  EXPECT_LT(h.at("dark_marks_directions"), 0.6);
  EXPECT_GT(n.at("dark_marks_directions"), 0.8);
  EXPECT_GT(h.at("dark_marks_coherence"), n.at("dark_marks_coherence"));
  // Blank paper has no marks (their statistics are NaN, not 0: nothing to measure).
  EXPECT_EQ(p.at("light_marks_coverage"), 0.0);
  EXPECT_TRUE(std::isnan(p.at("light_marks_coherence")));
}

TEST(DrawingFeatures, WhiteMassedOnTheLitSideAndTheSheetInAbsoluteColour) {
  // A disc lit from the left: white marks on the lit half only, then strewn over both halves.
  const int size = 200;
  cv::Mat massed(size, size, CV_32FC3, cv::Scalar(0.35, 0.42, 0.6)), strewn;
  cv::circle(massed, cv::Point(100, 100), 80, cv::Scalar(0.4, 0.47, 0.65), -1);
  for (int y = 25; y < 175; y += 5)
    cv::line(massed, cv::Point(40, y), cv::Point(90, y - 10), cv::Scalar(0.9, 0.9, 0.9), 1);
  strewn = massed.clone();
  cv::circle(strewn, cv::Point(100, 100), 80, cv::Scalar(0.4, 0.47, 0.65), -1);
  std::mt19937 rng(5);
  for (int k = 0; k < 150; ++k) {
    const int x = 30 + int(rng() % 140), y = 30 + int(rng() % 140);
    cv::circle(strewn, cv::Point(x, y), 1, cv::Scalar(0.9, 0.9, 0.9), -1);
  }
  cv::Mat figure(size, size, CV_8UC1, cv::Scalar(0));
  cv::circle(figure, cv::Point(100, 100), 80, cv::Scalar(255), -1);
  std::map<std::string, double> m, s;
  const glm::dvec3 paper(0.35, 0.42, 0.6);
  AddDrawingFeatures(massed, figure, paper, cv::Mat(), &m);
  AddDrawingFeatures(strewn, figure, paper, cv::Mat(), &s);
  EXPECT_GT(m.at("light_marks_massing"), 0.5);
  EXPECT_LT(std::abs(s.at("light_marks_massing")), 0.35);
  EXPECT_GT(m.at("light_marks_coherence"), s.at("light_marks_coherence"));
  // A blue sheet: negative b*, its chroma clear.
  EXPECT_LT(m.at("sheet_b"), -0.1);
  EXPECT_GT(m.at("sheet_chroma"), 0.1);
}

TEST(DrawingJudge, LearnsASeparableSetAndRoundTripsThroughItsFile) {
  std::mt19937 rng(11);
  std::normal_distribution<double> unit(0.0, 1.0);
  std::vector<JudgeExample> examples;
  for (int i = 0; i < 80; ++i) {
    JudgeExample e;
    e.drawing = i % 2 == 0;
    e.group = "sheet" + std::to_string(i % 5);
    for (const DrawingFeature& f : DrawingFeatures()) e.stats[f.name] = unit(rng);
    e.stats["ps_cross_scale_0"] = (e.drawing ? 0.7 : 0.1) + 0.05 * unit(rng);
    examples.push_back(e);
  }
  const DrawingJudge j = TrainDrawingJudge(examples);
  EXPECT_EQ(j.training_accuracy, 1.0);
  EXPECT_EQ(j.training_groups, 5);
  std::map<std::string, double> drawing = examples[0].stats, control = examples[1].stats;
  EXPECT_GT(j.Probability(drawing), 0.9);
  EXPECT_LT(j.Probability(control), 0.1);
  EXPECT_TRUE(j.Explain(drawing).empty());
  ASSERT_FALSE(j.Explain(control).empty());
  EXPECT_NE(j.Explain(control)[0].find("no structure across scales"), std::string::npos)
      << j.Explain(control)[0];
  EXPECT_NEAR(j.Similarity(drawing, drawing), 1.0, 1e-12);
  EXPECT_LT(j.Similarity(drawing, control), j.Similarity(drawing, examples[2].stats) + 0.5);
  // Missing features count as no evidence, and 1e30 is clipped, never NaN.
  std::map<std::string, double> hostile = {{"ps_cross_scale_0", 1e30}};
  EXPECT_TRUE(std::isfinite(j.Probability(hostile)));
  EXPECT_TRUE(std::isfinite(j.Probability({})));
  const DrawingJudge back = DrawingJudge::FromJson(j.ToJson(), "judge.json");
  EXPECT_DOUBLE_EQ(back.Probability(drawing), j.Probability(drawing));
  EXPECT_DOUBLE_EQ(back.Similarity(drawing, control), j.Similarity(drawing, control));
  // A lying file names the key.
  nlohmann::json bad = j.ToJson();
  bad["features"][3]["scale"] = "wide";
  try {
    DrawingJudge::FromJson(bad, "judge.json");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("features[3].scale"), std::string::npos) << e.what();
  }
  bad = j.ToJson();
  bad["features"][0]["name"] = "made_up";
  EXPECT_THROW(DrawingJudge::FromJson(bad, "judge.json"), InputError);
  EXPECT_THROW(TrainDrawingJudge({examples[0]}), InputError);  // no controls
}

TEST(DrawingJudge, TheShippedJudgeIsCompiledInAndWhole) {
  const DrawingJudge& j = DefaultDrawingJudge();
  EXPECT_EQ(j.features.size(), DrawingFeatures().size());
  EXPECT_GE(j.training_groups, 10);
  EXPECT_GE(j.training_accuracy, 0.9);
}

// The protocol of evaluate/forced_choice.h on every shared crop, drawings and controls only:
// each target is scored by a judge that never saw its sheet.
TEST(ForcedChoiceShared, LeaveOneSheetOutDrawingsBeatTheirControls) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  ForcedChoiceOptions o;
  o.crops_path = testing::SharedPath("data/drawings/heads.json");
  const ForcedChoiceSummary s = RunForcedChoice(o);
  std::printf("%s", ForcedChoiceMarkdown(s).c_str());
  EXPECT_GE(s.sheets, 10);
  EXPECT_GE(s.judge.pairwise, 0.85);
  EXPECT_GE(s.judge.drawing_over_control, 0.95);
  EXPECT_EQ(s.judge.top1_drawing, s.judge.targets);
  EXPECT_GE(s.judge.pairwise, s.naive.pairwise + 0.15) << "the naive baseline, same run";
  // Each control that is not taken for a drawing says why.
  int said = 0, lost = 0;
  for (const ForcedChoiceTarget& t : s.targets)
    for (const ScoredCandidate& c : t.candidates)
      if (c.level == CandidateLevel::kControl && c.drawing_likeness < 0.5) {
        ++lost;
        said += !c.reasons.empty();
      }
  EXPECT_GT(lost, 0);
  EXPECT_EQ(said, lost);
}

}  // namespace
}  // namespace campelo

namespace campelo {
namespace {

TEST(Deception, OptionsNameWhatIsWrong) {
  DeceptionOptions o;
  std::string why;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("--drawings"), std::string::npos);
  o.crops_path = "heads.json";
  o.renders = {"a.png", "b.png"};
  o.masks = {"a_mask.png"};
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("--mask"), std::string::npos);
  o.masks.clear();
  o.patch_px = 4;
  EXPECT_FALSE(o.IsValid(&why));
  o.patch_px = 64;
  EXPECT_TRUE(o.IsValid(&why));
}

// Sheet-wise cross-validation of the patch classifier on the shared crops: drawings against the
// presets' renders of analytic scenes, noise, blurred and inverted copies.
TEST(DeceptionShared, HeldOutAccuracyOnSheetsItDidNotLearnFrom) {
  if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  DeceptionOptions o;
  o.crops_path = testing::SharedPath("data/drawings/heads.json");
  const DeceptionSummary s = MeasureDeception(o);
  std::printf("%s", DeceptionMarkdown(s).c_str());
  EXPECT_GE(s.sheets, 10);
  EXPECT_GT(s.drawing_patches, 200);
  EXPECT_GE(s.heldout_accuracy, 0.9);
}

}  // namespace
}  // namespace campelo
