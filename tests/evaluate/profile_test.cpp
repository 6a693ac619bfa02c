// The style profile and its scores (evaluate/style_profile.h, evaluate/profile_score.h),
// measured against drawings and controls only — never against renders (those are in
// evaluate_acceptance_test.cpp). Heads: the four of ../shared/data/drawings/heads.json and four
// cropped here from the same scans. Known answers on synthetic images; the ranking identical >
// shifted > same sheet > another sheet; controls (blank paper, noise at the paper's mean and sd,
// an inverted copy, flat grey, a smooth Phong sphere on black) below the different-drawing
// median; the paper tone robust to a tight crop.
#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "calibrate/scan_image.h"
#include "core/color.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/mat_image.h"
#include "core/stats.h"
#include "evaluate/evaluate_job.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

struct Head {
  std::string name, sheet;  // sheet: the scan's path
  ProfileRegion region;
};

// heads.json (rect and paper in scan pixels, polygon as fractions of the rect), and our own.
std::vector<Head> SharedHeads() {
  std::vector<Head> heads;
  const nlohmann::json j =
      nlohmann::json::parse(ReadWholeFile(testing::SharedPath("data/drawings/heads.json")));
  for (const auto& h : j["heads"]) {
    Head head;
    head.name = h["name"];
    head.sheet = testing::SharedPath(h["scan"].get<std::string>());
    const auto& r = h["rect"];
    head.region.rect = cv::Rect2d(r[0], r[1], r[2], r[3]);
    for (const auto& p : h["polygon"])
      head.region.polygon.emplace_back(double(r[0]) + double(p[0]) * double(r[2]),
                                       double(r[1]) + double(p[1]) * double(r[3]));
    const auto& q = h["paper"];
    head.region.paper_rect = cv::Rect2d(q[0], q[1], q[2], q[3]);
    heads.push_back(head);
  }
  const std::string parm =
      testing::SharedPath("scans/03_parmigianino_mystic_marriage_pen_sepia_wash_white.png");
  const std::string bramante =
      testing::SharedPath("scans/12_bramante_st_christopher_silverpoint_white_on_blue.png");
  auto own = [&](const char* name, const std::string& sheet, cv::Rect2d rect,
                 std::optional<cv::Rect2d> paper) {
    Head head;
    head.name = name, head.sheet = sheet;
    head.region.rect = rect;
    head.region.paper_rect = paper;
    heads.push_back(head);
  };
  own("parmigianino-top-man-head", parm, {490, 150, 110, 120}, cv::Rect2d(740, 30, 100, 100));
  own("parmigianino-left-man-head", parm, {70, 300, 130, 140}, cv::Rect2d(740, 30, 100, 100));
  own("parmigianino-child-head", parm, {210, 410, 110, 100}, cv::Rect2d(740, 30, 100, 100));
  own("bramante-christopher-head", bramante, {320, 50, 160, 170}, std::nullopt);
  return heads;
}

class ProfileShared : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!testing::SharedAvailable()) return;
    heads_ = SharedHeads();
    for (const Head& h : heads_) {
      if (!sheets_.count(h.sheet)) sheets_[h.sheet] = LoadScan(h.sheet).rgb;
      profiles_.push_back(ComputeProfile(sheets_[h.sheet], h.region, h.name));
    }
  }
  void SetUp() override {
    if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  }
  static double Score(const StyleProfile& a, const StyleProfile& b) {
    return CompareProfiles(a, b).Score("both");
  }
  // Scores of every pair of heads from different sheets.
  static std::vector<double> DifferentDrawingScores() {
    std::vector<double> scores;
    for (size_t i = 0; i < heads_.size(); ++i)
      for (size_t j = 0; j < heads_.size(); ++j)
        if (i != j && heads_[i].sheet != heads_[j].sheet)
          scores.push_back(Score(profiles_[i], profiles_[j]));
    return scores;
  }
  // Blank paper of each sheet, checked by eye (heads.json's Parmigianino patch holds a hand and
  // a pen line, so the control takes another).
  static cv::Rect2d BlankPaper(const Head& head) {
    const std::string& sheet = head.sheet;
    if (sheet.find("02_veronese") != std::string::npos) return {40, 40, 100, 125};
    if (sheet.find("03_parmigianino") != std::string::npos) return {740, 30, 100, 100};
    if (sheet.find("01_durer") != std::string::npos) return {900, 300, 300, 300};
    if (sheet.find("12_bramante") != std::string::npos) return {20, 950, 80, 80};
    return *head.region.paper_rect;  // heads.json's patch
  }
  static inline std::vector<Head> heads_;
  static inline std::map<std::string, cv::Mat> sheets_;
  static inline std::vector<StyleProfile> profiles_;
};

TEST(Profile, KnownAnswersOnSyntheticStrokes) {
  // Paper 0.6 with three dark strokes of known width and length, tapered at both ends.
  cv::Mat rgb(256, 256, CV_32FC3, cv::Scalar(0.6, 0.6, 0.6));
  for (int k = 0; k < 3; ++k) {
    const int y = 60 + 60 * k;
    for (int x = 40; x <= 200; ++x) {
      const double t = (x - 40) / 160.0;
      const double half = 0.5 + 1.5 * std::sin(M_PI * t);  // 1 px at the ends, 4 px mid
      cv::line(rgb, cv::Point(x, y - int(half)), cv::Point(x, y + int(half)),
               cv::Scalar(0.3, 0.3, 0.3), 1);
    }
  }
  ProfileRegion region;
  region.paper_tone = 0.6;
  const StyleProfile p = ComputeProfile(rgb, region, "synthetic");
  EXPECT_NEAR(p.stats.at("dark_stroke_length_p90"), 160, 12);
  EXPECT_NEAR(p.stats.at("dark_endpoints_per_100px"), 100.0 * 6 / (3 * 160), 0.6);
  EXPECT_LT(p.stats.at("dark_taper"), 0.7);  // the ends are thinner than the middle
  EXPECT_NEAR(p.stats.at("line_core_tone"), -0.3, 0.02);
  EXPECT_NEAR(p.stats.at("tone_p50"), 0.0, 1e-6);
  EXPECT_EQ(p.stats.at("white_stroke_density"), 0.0);
  EXPECT_TRUE(std::isnan(p.stats.at("highlight_hf_share")));  // nothing above the paper
  // Horizontal strokes: the direction histogram peaks at 0° / 180°.
  const auto& h = p.orientation_hist;
  EXPECT_GT(h.front() + h.back(), 0.8);
}

TEST(Profile, PaperFromPatchValueOrSheet) {
  cv::Mat rgb(300, 300, CV_32FC3, cv::Scalar(0.40, 0.45, 0.55));
  cv::circle(rgb, cv::Point(150, 150), 80, cv::Scalar(0.2, 0.18, 0.15), cv::FILLED);
  ProfileRegion tight;
  tight.rect = cv::Rect2d(100, 100, 100, 100);  // all figure: the border is not paper
  const StyleProfile estimated = ComputeProfile(rgb, tight, "tight");
  EXPECT_NEAR(estimated.paper, Luma(0.40f, 0.45f, 0.55f), 0.01);
  EXPECT_EQ(estimated.paper_source, "estimated");
  tight.paper_rect = cv::Rect2d(0, 0, 40, 40);
  EXPECT_NEAR(ComputeProfile(rgb, tight, "patch").paper, Luma(0.40f, 0.45f, 0.55f), 1e-4);
  tight.paper_rect.reset();
  tight.paper_tone = 0.5;
  EXPECT_EQ(ComputeProfile(rgb, tight, "value").paper, 0.5);
}

TEST(Profile, DoubtfulPaperWarns) {
  // Noise everywhere, no flat sheet: the estimate is flagged.
  cv::Mat rgb(200, 200, CV_32FC3);
  cv::randu(rgb, cv::Scalar(0, 0, 0), cv::Scalar(1, 1, 1));
  std::vector<std::string> warnings;
  WarningSink previous = SetWarningSink([&](const std::string& w) { warnings.push_back(w); });
  const StyleProfile p = ComputeProfile(rgb, ProfileRegion{}, "noise");
  SetWarningSink(previous);
  EXPECT_LT(p.paper_confidence, 0.3);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("doubtful"), std::string::npos);
}

TEST(Profile, BadRegionsFailClearly) {
  const cv::Mat rgb(100, 100, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
  ProfileRegion outside;
  outside.rect = cv::Rect2d(50, 50, 80, 80);
  EXPECT_THROW(ComputeProfile(rgb, outside, "x"), InputError);
  ProfileRegion tiny;
  tiny.rect = cv::Rect2d(10, 10, 4, 4);
  EXPECT_THROW(ComputeProfile(rgb, tiny, "x"), InputError);
  ProfileRegion flat_polygon;
  flat_polygon.polygon = {{10, 10}, {50, 10}, {90, 10}};  // zero area
  EXPECT_THROW(ComputeProfile(rgb, flat_polygon, "x"), InputError);
  ProfileRegion nan_rect;
  nan_rect.rect = cv::Rect2d(std::nan(""), 0, 10, 10);
  EXPECT_THROW(ComputeProfile(rgb, nan_rect, "x"), InputError);
  cv::Mat nan_pixels = rgb.clone();
  nan_pixels.at<cv::Vec3f>(5, 5)[1] = std::nanf("");
  EXPECT_THROW(ComputeProfile(nan_pixels, ProfileRegion{}, "x"), InputError);
}

TEST(Profile, IdenticalIsTenTimesTheLikenessAndScoresAreBounded) {
  cv::Mat rgb(128, 128, CV_32FC3);
  cv::randu(rgb, cv::Scalar(0.3, 0.3, 0.3), cv::Scalar(0.7, 0.7, 0.7));
  const StyleProfile p = ComputeProfile(rgb, ProfileRegion{}, "noise");
  const ProfileComparison c = CompareProfiles(p, p);
  for (const char* k : kCharacteristics)
    EXPECT_NEAR(c.Score(k), 10.0 * c.drawing_likeness, 1e-9) << k;
  EXPECT_LT(c.drawing_likeness, 0.5) << "uniform noise is not taken for a drawing";
  EXPECT_FALSE(c.reasons.empty()) << "and the comparison says why";
  const cv::Mat flat(128, 128, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
  const ProfileComparison d = CompareProfiles(p, ComputeProfile(flat, ProfileRegion{}, "flat"));
  for (const char* k : kCharacteristics) {
    EXPECT_GE(d.Score(k), 0.0);
    EXPECT_LT(d.Score(k), 10.0);
  }
}

// The ranking the paper's questionnaire presumes: identical > shifted 20 px > another head of
// the same sheet > a head of another sheet.
TEST_F(ProfileShared, RankingHoldsOnTheSharedHeads) {
  const std::vector<double> different = DifferentDrawingScores();
  const double different_median = stats::Quantile(different, 0.5);
  std::vector<double> same_sheet;
  for (size_t i = 0; i < heads_.size(); ++i)
    for (size_t j = 0; j < heads_.size(); ++j)
      if (i != j && heads_[i].sheet == heads_[j].sheet)
        same_sheet.push_back(Score(profiles_[i], profiles_[j]));
  ASSERT_FALSE(same_sheet.empty());
  const double same_median = stats::Quantile(same_sheet, 0.5);
  std::vector<double> shifted;
  for (size_t i = 0; i < heads_.size(); ++i) {
    const ProfileComparison self = CompareProfiles(profiles_[i], profiles_[i]);
    EXPECT_NEAR(self.Score("both"), 10.0 * self.drawing_likeness, 1e-9);
    ProfileRegion moved = heads_[i].region;
    const cv::Mat& sheet = sheets_[heads_[i].sheet];
    const double dx = moved.rect.x + moved.rect.width + 20 <= sheet.cols ? 20 : -20;
    moved.rect.x += dx;
    for (glm::dvec2& q : moved.polygon) q.x += dx;
    shifted.push_back(
        Score(ComputeProfile(sheet, moved, heads_[i].name + " shifted"), profiles_[i]));
    EXPECT_LT(shifted.back(), 10.0) << heads_[i].name;
  }
  const double shifted_median = stats::Quantile(shifted, 0.5);
  std::printf("identical 10 > shifted %.2f > same sheet %.2f > different sheets %.2f (%.2f-%.2f)\n",
              shifted_median, same_median, different_median,
              *std::min_element(different.begin(), different.end()),
              *std::max_element(different.begin(), different.end()));
  EXPECT_GT(shifted_median, same_median);
  EXPECT_GT(same_median, different_median);
  // Each head's own shifted copy beats its median against the other sheets.
  for (size_t i = 0; i < heads_.size(); ++i) {
    std::vector<double> others;
    for (size_t j = 0; j < heads_.size(); ++j)
      if (heads_[i].sheet != heads_[j].sheet) others.push_back(Score(profiles_[i], profiles_[j]));
    EXPECT_GT(shifted[i], stats::Quantile(others, 0.5)) << heads_[i].name;
  }
}

// Things that are not drawings of this tradition score below two different drawings of it.
TEST_F(ProfileShared, ControlsScoreBelowTheDifferentDrawingMedian) {
  const double different_median = stats::Quantile(DifferentDrawingScores(), 0.5);
  std::map<std::string, std::vector<double>> control_scores;
  for (size_t i = 0; i < heads_.size(); ++i) {
    const Head& h = heads_[i];
    const cv::Mat& sheet = sheets_[h.sheet];
    std::vector<std::pair<std::string, StyleProfile>> controls;
    // Blank paper of the head's own sheet, cropped like the head.
    const cv::Rect2d blank = BlankPaper(h);
    ProfileRegion paper_region;
    paper_region.rect = blank;
    paper_region.paper_rect = blank;
    controls.emplace_back("blank paper", ComputeProfile(sheet, paper_region, "blank"));
    // Gaussian noise at the paper's mean and sd.
    cv::Scalar mean, sd;
    cv::meanStdDev(LumaOf(sheet(cv::Rect(blank))), mean, sd);
    cv::Mat noise(256, 256, CV_32FC1);
    cv::RNG(7 + i).fill(noise, cv::RNG::NORMAL, mean[0], std::max(sd[0], 0.005));
    cv::Mat noise_rgb;
    cv::merge(std::vector<cv::Mat>{noise, noise, noise}, noise_rgb);
    controls.emplace_back("noise", ComputeProfile(noise_rgb, ProfileRegion{}, "noise"));
    // The head's tone-inverted copy (its paper inverted too).
    const cv::Mat inverted = cv::Scalar(1, 1, 1) - sheet;
    controls.emplace_back("inverted", ComputeProfile(inverted, h.region, "inverted"));
    // Flat grey.
    const cv::Mat grey(256, 256, CV_32FC3, cv::Scalar(0.5, 0.5, 0.5));
    controls.emplace_back("flat grey", ComputeProfile(grey, ProfileRegion{}, "grey"));
    // A smooth Phong-shaded sphere on black, drawn analytically (not with the renderer).
    cv::Mat sphere(256, 256, CV_32FC3, cv::Scalar(0, 0, 0));
    const glm::vec3 light = glm::normalize(glm::vec3(-0.5f, 0.7f, 0.5f));
    for (int y = 0; y < 256; ++y)
      for (int x = 0; x < 256; ++x) {
        const float u = (x - 128) / 100.0f, v = (128 - y) / 100.0f;
        if (u * u + v * v >= 1) continue;
        const glm::vec3 n(u, v, std::sqrt(1 - u * u - v * v));
        const glm::vec3 r = 2.0f * glm::dot(n, light) * n - light;
        const float c = 0.1f + 0.7f * std::max(0.0f, glm::dot(n, light)) +
                        0.3f * std::pow(std::max(0.0f, r.z), 32.0f);
        sphere.at<cv::Vec3f>(y, x) = cv::Vec3f(c, c, c);
      }
    ProfileRegion disc;
    disc.polygon = {{40, 40}, {216, 40}, {216, 216}, {40, 216}};
    controls.emplace_back("phong on black", ComputeProfile(sphere, disc, "phong"));
    for (const auto& [name, control] : controls) {
      const double s = Score(control, profiles_[i]);
      control_scores[name].push_back(s);
      EXPECT_LT(s, different_median) << name << " vs " << h.name;
    }
  }
  std::printf("different-drawing median %.2f; controls (max over heads):", different_median);
  for (const auto& [name, s] : control_scores)
    std::printf(" %s %.2f", name.c_str(), *std::max_element(s.begin(), s.end()));
  std::printf("\n");
}

TEST_F(ProfileShared, TightCropKeepsTheSheetsPaperTone) {
  // Each head without its paper patch: the estimate from the whole sheet stays near the patch.
  for (size_t i = 0; i < heads_.size(); ++i) {
    if (!heads_[i].region.paper_rect) continue;
    ProfileRegion unpatched = heads_[i].region;
    unpatched.paper_rect.reset();
    std::vector<std::string> warnings;
    WarningSink previous = SetWarningSink([&](const std::string& w) { warnings.push_back(w); });
    const StyleProfile p = ComputeProfile(sheets_[heads_[i].sheet], unpatched, heads_[i].name);
    SetWarningSink(previous);
    const bool close = std::abs(p.paper - profiles_[i].paper) <= 0.03;
    EXPECT_TRUE(close || !warnings.empty())
        << heads_[i].name << ": estimated " << p.paper << ", patch " << profiles_[i].paper;
  }
}

// The distance scales: each τ is about the median difference of its statistic between heads of
// different sheets (so a typical different drawing scores e^-1 on each term). Within a factor of
// two of what these heads measure; the spread is printed for the README.
TEST_F(ProfileShared, DistanceScalesFollowTheDrawingSpread) {
  for (const ProfileStatistic& st : ProfileStatistics()) {
    std::vector<double> d;
    for (size_t i = 0; i < heads_.size(); ++i)
      for (size_t j = i + 1; j < heads_.size(); ++j) {
        if (heads_[i].sheet == heads_[j].sheet) continue;
        const double a = profiles_[i].stats.at(st.name), b = profiles_[j].stats.at(st.name);
        if (!std::isfinite(a) || !std::isfinite(b)) continue;
        d.push_back(st.compare == ProfileCompare::kLogRatio
                        ? std::abs(std::log((a + st.floor) / (b + st.floor)))
                        : std::abs(a - b));
      }
    ASSERT_GE(d.size(), 10u) << st.name;
    const double spread = stats::Quantile(d, 0.5);
    std::printf("%-26s tau %.3f  spread %.3f\n", st.name, st.tau, spread);
    EXPECT_LE(st.tau, 2.0 * spread) << st.name;
    EXPECT_GE(st.tau, 0.5 * spread) << st.name;
  }
}

}  // namespace
}  // namespace campelo
