// evaluate/ (paper §3.2, §3.6) on drawings only: identical crops score highest, scores fall
// monotonically as a drawing crop is degraded, and bad pairs files fail clearly. Renders are
// scored in evaluate_acceptance_test.cpp.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/image.h"
#include "evaluate/evaluate_job.h"
#include "render/scene/mesh_io.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

const char* kVeronese = "scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png";

ProfileRegion Region(double x, double y, double w, double h) {
  ProfileRegion r;
  r.rect = cv::Rect2d(x, y, w, h);
  r.paper_rect = cv::Rect2d(40, 40, 100, 125);  // blank paper of the Veronese sheet
  return r;
}

double Overall(const StyleProfile& a, const StyleProfile& b) {
  return CompareProfiles(a, b).Score("both");
}

class EvaluateShared : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
    drawing_ = LoadScan(testing::SharedPath(kVeronese)).rgb;
  }
  StyleProfile Head(const cv::Mat& image) {
    return ComputeProfile(image, Region(410, 378, 100, 125), "veronese head");
  }
  cv::Mat drawing_;
};

TEST_F(EvaluateShared, IdenticalCropsScoreHighest) {
  const StyleProfile head = Head(drawing_);
  const double same = Overall(head, head);
  EXPECT_GT(same, 9.0) << "a drawing against itself";
  const StyleProfile other =
      ComputeProfile(drawing_, Region(300, 700, 120, 150), "veronese drapery");
  EXPECT_LT(Overall(head, other), same - 1.0);
}

TEST_F(EvaluateShared, ScoresFallMonotonicallyWithDegradation) {
  const StyleProfile reference = Head(drawing_);
  auto score = [&](const cv::Mat& degraded) { return Overall(Head(degraded), reference); };
  std::vector<double> blur, noise, flat;
  for (double sigma : {0.0, 1.0, 2.0, 4.0}) {
    cv::Mat out = drawing_.clone();
    if (sigma > 0) cv::GaussianBlur(drawing_, out, cv::Size(0, 0), sigma);
    blur.push_back(score(out));
  }
  std::mt19937 rng(3);
  for (double sigma : {0.0, 0.03, 0.08, 0.16}) {
    cv::Mat n(drawing_.size(), CV_32FC3);
    cv::randn(n, cv::Scalar::all(0), cv::Scalar::all(sigma));
    noise.push_back(score(cv::min(cv::max(drawing_ + n, 0.0), 1.0)));
  }
  const cv::Scalar mean = cv::mean(drawing_);
  for (double keep : {1.0, 0.6, 0.3, 0.1})
    flat.push_back(score(drawing_ * keep + mean * (1.0 - keep)));
  for (const auto* series : {&blur, &noise, &flat}) {
    EXPECT_GT(series->front(), 9.0);
    for (size_t i = 1; i < series->size(); ++i)
      EXPECT_LT((*series)[i], (*series)[i - 1]) << (series == &blur    ? "blur"
                                                    : series == &noise ? "noise"
                                                                       : "flatten")
                                                << " step " << i;
  }
}

TEST(Evaluate, BadPairsFilesFailClearly) {
  testing::TempDir dir;
  Image image(64, 64, 3, 0.5f);
  WriteImage(image, dir.File("a.png"));
  auto error_of = [&](const std::string& text) {
    testing::WriteFile(dir.File("p.json"), text);
    try {
      EvaluatePairs(LoadPairs(dir.File("p.json")), dir.File("p.json"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(
      error_of(
          R"({"pairs": [{"render": {"image": "missing.png"}, "drawing": {"image": "a.png"}}]})")
          .find("no such file"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"pairs": [{"render": {"image": "a.png", "rect": [50, 50, 40, 40]}, "drawing": {"image": "a.png"}}]})")
          .find("leaves"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"pairs": [{"render": {"image": "a.png", "rect": [10, 10, 3, 3]}, "drawing": {"image": "a.png"}}]})")
          .find("empty"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"pairs": [{"render": {"image": "a.png"}, "drawing": {"image": "a.png"}, "colour": 1}]})")
          .find("unknown key 'pairs[0].colour'"),
      std::string::npos);
  EXPECT_NE(
      error_of(
          R"({"pairs": [{"render": {"image": "a.png"}, "drawing": {"image": "a.png"}, "characteristic": "mood"}]})")
          .find("characteristic"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"pairs": []})").find("no pairs"), std::string::npos);
}

}  // namespace
}  // namespace campelo
