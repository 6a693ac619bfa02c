// evaluate/ (paper §3.2, §3.6): identical crops score highest, scores fall monotonically as a
// drawing crop is degraded, the Campelo style outscores the other presets on head crops of the
// shared drawings, and bad pairs files fail clearly.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "app/jobs/render_job.h"
#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/image.h"
#include "evaluate/evaluate_job.h"
#include "render/mesh_io.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

const char* kVeronese = "scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png";
const char* kParmigianino = "scans/03_parmigianino_mystic_marriage_pen_sepia_wash_white.png";

std::vector<glm::dvec2> Rect(double x, double y, double w, double h) {
  return {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
}

double Overall(const Crop& a, const Crop& b) {
  return OverallScore("both", CompareCrops(ComputeFeatures(a), ComputeFeatures(b)));
}

class EvaluateShared : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
    drawing_ = LoadScan(testing::SharedPath(kVeronese)).rgb;
  }
  Crop Head(const cv::Mat& image) {
    return MakeCrop(image, Rect(410, 378, 100, 125), "veronese head");
  }
  cv::Mat drawing_;
};

TEST_F(EvaluateShared, IdenticalCropsScoreHighest) {
  const Crop head = Head(drawing_);
  const double same = Overall(head, head);
  EXPECT_NEAR(same, 10.0, 1e-9);
  const Crop other = MakeCrop(drawing_, Rect(300, 700, 120, 150), "veronese drapery");
  EXPECT_LT(Overall(head, other), same - 1.0);
}

TEST_F(EvaluateShared, ScoresFallMonotonicallyWithDegradation) {
  const Crop head = Head(drawing_);
  const CropFeatures reference = ComputeFeatures(head);
  auto score = [&](const cv::Mat& degraded) {
    return OverallScore("both", CompareCrops(ComputeFeatures(Head(degraded)), reference));
  };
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
    EXPECT_NEAR(series->front(), 10.0, 1e-9);
    for (size_t i = 1; i < series->size(); ++i)
      EXPECT_LT((*series)[i], (*series)[i - 1]) << "step " << i;
  }
}

TEST_F(EvaluateShared, CampeloOutscoresTheOtherStylesOnHeadCrops) {
  testing::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> models = {{"models/igea.ply", "+y"},
                                                                   {"models/nefertiti.obj", "+z"}};
  const std::vector<std::pair<std::string, std::vector<glm::dvec2>>> heads = {
      {kVeronese, Rect(410, 378, 100, 125)},          // the Victory
      {kParmigianino, Rect(650, 420, 200, 190)},      // the woman in profile, right
      {kParmigianino, Rect(70, 295, 145, 155)},       // the man in shadow, left
      {kParmigianino, Rect(345, 215, 130, 140)},      // the Madonna
      {kParmigianino, Rect(480, 145, 130, 140)}};     // the man at the top
  std::map<std::string, std::vector<double>> scores;  // preset → score per comparison
  for (size_t m = 0; m < models.size(); ++m) {
    for (const char* preset : {"campelo", "phong", "toon", "lines"}) {
      RenderJobOptions job;
      job.mesh_path = testing::SharedPath(models[m].first);
      job.preset = preset;
      job.view.width = job.view.height = 512;
      ParseAxis(models[m].second, &job.view.model_up);
      job.output_path = dir.File(std::to_string(m) + preset + ".png");
      job.passes_dir = dir.File(std::to_string(m) + preset);
      RunRenderJob(job);
      // Same topology: the render cropped to the head, as the drawing's crop is.
      const cv::Mat mask = LoadMask(job.passes_dir + "/mask.png", 512, 512);
      std::vector<cv::Point> covered;
      cv::findNonZero(mask, covered);
      // A margin of paper around it, as a person cropping a head would leave.
      cv::Rect box = cv::boundingRect(covered);
      const int margin = int(0.08 * std::max(box.width, box.height));
      box = cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin,
                     box.height + 2 * margin) &
            cv::Rect(0, 0, 512, 512);
      const Crop render = MakeCrop(LoadScan(job.output_path).rgb,
                                   Rect(box.x, box.y, box.width, box.height), job.output_path);
      const CropFeatures rf = ComputeFeatures(render);
      for (const auto& [scan, rect] : heads) {
        const CropFeatures df =
            ComputeFeatures(MakeCrop(LoadScan(testing::SharedPath(scan)).rgb, rect, scan));
        scores[preset].push_back(OverallScore("both", CompareCrops(rf, df)));
      }
    }
  }
  for (const auto& [preset, values] : scores) {
    std::string row = preset;
    for (double v : values) row += " " + std::to_string(v);
    std::cout << row << "\n";
  }
  for (const char* other : {"phong", "toon", "lines"}) {
    int wins = 0;
    for (size_t i = 0; i < scores["campelo"].size(); ++i)
      wins += scores["campelo"][i] > scores[other][i];
    EXPECT_GE(4 * wins, 3 * int(scores["campelo"].size()))
        << "campelo beats " << other << " in " << wins << " of " << scores["campelo"].size();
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
