// The scorer on renders (paper §3.6), apart from the scorer's own tests, which use drawings and
// controls only: the campelo preset against the other presets on head crops; drawing media
// added synthetically to a render's passes move its scores toward the drawings; the paper tone
// of a render crop that runs into the figure's shadow.
#include <campelo/style.h>
#include <gtest/gtest.h>

#include <iostream>
#include <opencv2/imgproc.hpp>
#include <random>

#include "app/jobs/render_job.h"
#include "calibrate/scan_image.h"
#include "core/color.h"
#include "core/error.h"
#include "core/mat_image.h"
#include "core/stats.h"
#include "evaluate/evaluate_job.h"
#include "render/frame/renderer.h"
#include "render/scene/mesh_io.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

const char* kVeronese = "scans/02_veronese_allegory_victory_pen_bistre_white_on_grey_blue.png";
const char* kParmigianino = "scans/03_parmigianino_mystic_marriage_pen_sepia_wash_white.png";

ProfileRegion Rect(double x, double y, double w, double h) {
  ProfileRegion r;
  r.rect = cv::Rect2d(x, y, w, h);
  return r;
}

class EvaluateRenders : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!testing::SharedAvailable()) GTEST_SKIP() << "../shared not present";
  }
};

// The render's figure with a margin of paper around it, as a person cropping a head would leave.
ProfileRegion FigureCrop(const cv::Mat& mask) {
  std::vector<cv::Point> covered;
  cv::findNonZero(mask, covered);
  cv::Rect box = cv::boundingRect(covered);
  const int margin = int(0.08 * std::max(box.width, box.height));
  box = cv::Rect(box.x - margin, box.y - margin, box.width + 2 * margin, box.height + 2 * margin) &
        cv::Rect(0, 0, mask.cols, mask.rows);
  ProfileRegion r = Rect(box.x, box.y, box.width, box.height);
  r.figure_mask = mask;
  return r;
}

std::vector<std::pair<std::string, ProfileRegion>> DrawingHeads() {
  std::vector<std::pair<std::string, ProfileRegion>> heads = {
      {kVeronese, Rect(410, 378, 100, 125)},       // the Victory
      {kParmigianino, Rect(650, 420, 200, 190)},   // the woman in profile, right
      {kParmigianino, Rect(70, 295, 145, 155)},    // the man in shadow, left
      {kParmigianino, Rect(345, 215, 130, 140)},   // the Madonna
      {kParmigianino, Rect(480, 145, 130, 140)}};  // the man at the top
  heads[0].second.paper_rect = cv::Rect2d(40, 40, 100, 125);
  for (size_t i = 1; i < heads.size(); ++i)
    heads[i].second.paper_rect = cv::Rect2d(700, 250, 120, 120);
  return heads;
}

TEST_F(EvaluateRenders, CampeloOutscoresTheOtherStylesOnHeadCrops) {
  testing::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> models = {{"models/igea.ply", "+y"},
                                                                   {"models/nefertiti.obj", "+z"}};
  const auto heads = DrawingHeads();
  std::map<std::string, std::vector<double>> scores, illumination;  // preset → per comparison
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
      const StyleProfile rf =
          ComputeProfile(LoadScan(job.output_path).rgb, FigureCrop(mask), job.output_path);
      for (const auto& [scan, region] : heads) {
        const StyleProfile df =
            ComputeProfile(LoadScan(testing::SharedPath(scan)).rgb, region, scan);
        const ProfileComparison c = CompareProfiles(rf, df);
        scores[preset].push_back(c.Score("both"));
        illumination[preset].push_back(c.Score("illumination"));
      }
    }
  }
  for (const auto& [preset, values] : scores) {
    std::string row = preset;
    for (double v : values) row += " " + std::to_string(v);
    std::cout << row << "\n";
  }
  // The drawing judge (evaluate/drawing_judge.h, learned from drawings and controls, never from
  // this renderer) takes today's campelo default for a drawing with a likeness near 0.06: more
  // than the Phong and line-only presets, less than the bi-tonal toon preset, whose flat masses
  // and hard edges it finds more drawing-like. That gap is the drawing hand's to close
  // (bench/forced_choice.sh reports it); here the campelo render must beat Phong and lines.
  for (const char* other : {"phong", "lines"}) {
    int wins = 0;
    for (size_t i = 0; i < scores["campelo"].size(); ++i)
      wins += scores["campelo"][i] > scores[other][i];
    EXPECT_GE(4 * wins, 3 * int(scores["campelo"].size()))
        << "campelo beats " << other << " in " << wins << " of " << scores["campelo"].size();
  }
  int illumination_wins = 0;
  for (size_t i = 0; i < illumination["campelo"].size(); ++i)
    illumination_wins += illumination["campelo"][i] > illumination["phong"][i];
  EXPECT_GE(4 * illumination_wins, 3 * int(illumination["campelo"].size()))
      << "campelo's illumination beats phong's in " << illumination_wins;
}

// The render's passes, for laying drawing media over it by hand.
struct RenderedHead {
  cv::Mat final_rgb, shading_luma, mask;
  double paper = 0;
  ProfileRegion region;
};

// The §3 render (the paper preset), for laying media over it by hand. sheet: the paper
// section's keys to override, as JSON ("" = the preset's own faint sheet).
RenderedHead RenderIgea(const testing::TempDir& dir, const std::string& sheet = "") {
  RenderJobOptions job;
  job.preset = "section3";
  if (!sheet.empty()) {
    job.style_path = dir.File("sheet.json");
    testing::WriteFile(job.style_path, R"({"paper": )" + sheet + "}");
  }
  job.mesh_path = testing::SharedPath("models/igea.ply");
  job.view.width = job.view.height = 512;
  job.output_path = dir.File("igea.png");
  job.passes_dir = dir.File("igea");
  RunRenderJob(job);
  RenderedHead r;
  r.final_rgb = LoadScan(job.output_path).rgb;
  r.shading_luma = LumaOf(LoadScan(job.passes_dir + "/shading.png").rgb);
  r.mask = LoadMask(job.passes_dir + "/mask.png", 512, 512);
  r.paper = Luma(PresetStyle("section3").paper.color);
  r.region = FigureCrop(r.mask);
  return r;
}

// Mean scores of a render against the drawing heads.
std::map<std::string, double> MeanScores(const cv::Mat& rgb, const ProfileRegion& region) {
  const StyleProfile render = ComputeProfile(rgb, region, "render");
  std::map<std::string, double> mean;
  const auto heads = DrawingHeads();
  for (const auto& [scan, head] : heads) {
    const ProfileComparison c = CompareProfiles(
        render, ComputeProfile(LoadScan(testing::SharedPath(scan)).rgb, head, scan));
    for (const char* k : kCharacteristics) mean[k] += c.Score(k) / heads.size();
  }
  return mean;
}

TEST_F(EvaluateRenders, DrawingMediaMoveARenderTowardTheDrawings) {
  testing::TempDir dir;
  const RenderedHead r = RenderIgea(dir);
  // A graded warm wash over the shadow side: bistre multiplied in, deeper where the shading is
  // darker, softened like a wash laid with a brush.
  cv::Mat depth = cv::max(0.0, (r.paper + 0.05) - r.shading_luma) * 4.0;
  cv::min(depth, 1.0, depth);
  cv::GaussianBlur(depth, depth, cv::Size(0, 0), 3.0);
  depth.setTo(0, r.mask == 0);
  cv::Mat washed = r.final_rgb.clone();
  const cv::Vec3f bistre(0.72f, 0.55f, 0.38f);
  for (int y = 0; y < washed.rows; ++y)
    for (int x = 0; x < washed.cols; ++x) {
      const float d = 0.7f * depth.at<float>(y, x);
      cv::Vec3f& c = washed.at<cv::Vec3f>(y, x);
      for (int k = 0; k < 3; ++k) c[k] *= 1.0f - d + d * bistre[k];
    }
  // White heightening laid as short parallel strokes on the lit planes, denser where the light
  // is stronger.
  cv::Mat heightened = washed.clone();
  std::mt19937 random(11);
  std::uniform_real_distribution<float> unit(0.0f, 1.0f);
  for (int y = 0; y < heightened.rows; y += 4)
    for (int x = (y / 4 % 2) * 3; x < heightened.cols; x += 6) {
      if (!r.mask.at<uchar>(y, x)) continue;
      const float light = r.shading_luma.at<float>(y, x) - float(r.paper);
      if (light < 0.03f || unit(random) > 4.0f * light) continue;
      const int length = 5 + int(unit(random) * 6);
      cv::line(heightened, cv::Point(x, y), cv::Point(x + length, y - length / 2),
               cv::Scalar(0.95, 0.95, 0.92), 1, cv::LINE_AA);
    }
  const auto plain = MeanScores(r.final_rgb, r.region);
  const auto with_media = MeanScores(heightened, r.region);
  std::printf("plain: illumination %.2f texture %.2f; with wash and heightening: %.2f %.2f\n",
              plain.at("illumination"), plain.at("texture"), with_media.at("illumination"),
              with_media.at("texture"));
  EXPECT_GT(with_media.at("illumination"), plain.at("illumination"));
  EXPECT_GT(with_media.at("texture"), plain.at("texture"));

  // Paper tooth and mottle laid over a render whose sheet has none, of the strength measured on
  // the drawings' blank paper; and the renderer's own default sheet against the bare one.
  const RenderedHead bare = RenderIgea(dir, R"({"grain": 0, "mottle": 0})");
  // The campelo preset's sheet under the same §3 shading.
  const PaperStyle sheet = PresetStyle("campelo").paper;
  const RenderedHead default_sheet =
      RenderIgea(dir, R"({"grain": )" + std::to_string(sheet.grain) + R"(, "grain_scale_px": )" +
                          std::to_string(sheet.grain_scale_px) + R"(, "mottle": )" +
                          std::to_string(sheet.mottle) + R"(, "mottle_scale_px": )" +
                          std::to_string(sheet.mottle_scale_px) + R"(, "seed": )" +
                          std::to_string(sheet.seed) + "}");
  const auto default_sheet_scores = MeanScores(default_sheet.final_rgb, default_sheet.region);
  const double grain_sd = 0.06, mottle_sd = 0.8;  // measured after scaling: 0.009 and 0.011
  cv::Mat grain(512, 512, CV_32FC1), mottle(512, 512, CV_32FC1);
  cv::RNG(5).fill(grain, cv::RNG::NORMAL, 0.0, grain_sd);
  cv::GaussianBlur(grain, grain, cv::Size(0, 0), 0.8);
  cv::RNG(6).fill(mottle, cv::RNG::NORMAL, 0.0, mottle_sd);
  cv::GaussianBlur(mottle, mottle, cv::Size(0, 0), 10.0);
  cv::Mat factor = 1.0 + grain + mottle, factor3, grained;
  cv::merge(std::vector<cv::Mat>{factor, factor, factor}, factor3);
  cv::multiply(bare.final_rgb, factor3, grained);
  const auto bare_scores = MeanScores(bare.final_rgb, bare.region);
  const auto with_grain = MeanScores(grained, bare.region);
  std::printf(
      "texture on bare paper %.2f, with grain laid over %.2f, with the default sheet %.2f\n",
      bare_scores.at("texture"), with_grain.at("texture"), default_sheet_scores.at("texture"));
  EXPECT_GT(with_grain.at("texture"), bare_scores.at("texture") + 0.3);
  EXPECT_GT(default_sheet_scores.at("texture"), bare_scores.at("texture") + 0.3);
}

// A render crop that runs into the figure's shadow keeps the background's paper tone (the sheet
// is estimated as a whole), or says it is unsure.
TEST_F(EvaluateRenders, TightCropIntoTheShadowKeepsThePaperTone) {
  testing::TempDir dir;
  const RenderedHead r = RenderIgea(dir);
  const cv::Rect box = cv::Rect(r.region.rect);
  // The lower half of the figure's box, inside the silhouette: neck, shoulders and their shadow.
  ProfileRegion tight;
  tight.rect = cv::Rect2d(box.x + box.width * 0.2, box.y + box.height * 0.55, box.width * 0.6,
                          box.height * 0.4);
  std::vector<std::string> warnings;
  WarningSink previous = SetWarningSink([&](const std::string& w) { warnings.push_back(w); });
  const StyleProfile p = ComputeProfile(r.final_rgb, tight, "tight render crop");
  SetWarningSink(previous);
  std::printf("paper estimated %.3f, background %.3f, %zu warnings\n", p.paper, r.paper,
              warnings.size());
  EXPECT_TRUE(std::abs(p.paper - r.paper) <= 0.02 || !warnings.empty());
}

// The default sheet's tooth and mottle, measured as the profile measures them on the drawings'
// blank paper at head scale, fall inside the range of the shared sheets — at 512² and 1024².
TEST_F(EvaluateRenders, DefaultPaperTextureFallsInTheDrawingsRange) {
  struct Sheet {
    const char* scan;
    cv::Rect2d head, blank;
  };
  const Sheet sheets[] = {{kVeronese, {410, 378, 100, 125}, {40, 40, 100, 125}},
                          {kParmigianino, {650, 420, 200, 190}, {740, 30, 100, 100}},
                          {"scans/01_durer_praying_hands_1508_brush_white_on_blue.jpg",
                           {140, 440, 760, 1000},
                           {900, 300, 300, 300}},
                          {"scans/12_bramante_st_christopher_silverpoint_white_on_blue.png",
                           {320, 50, 160, 170},
                           {20, 950, 80, 80}}};
  double grain_lo = 1e9, grain_hi = 0, mottle_lo = 1e9, mottle_hi = 0;
  for (const Sheet& s : sheets) {
    ProfileRegion r;
    r.rect = s.head;
    r.paper_rect = s.blank;
    const StyleProfile p = ComputeProfile(LoadScan(testing::SharedPath(s.scan)).rgb, r, s.scan);
    grain_lo = std::min(grain_lo, p.stats.at("paper_grain_sd"));
    grain_hi = std::max(grain_hi, p.stats.at("paper_grain_sd"));
    mottle_lo = std::min(mottle_lo, p.stats.at("paper_mottle_sd"));
    mottle_hi = std::max(mottle_hi, p.stats.at("paper_mottle_sd"));
  }
  testing::TempDir dir;
  for (int size : {512, 1024}) {
    RenderJobOptions job;
    job.mesh_path = testing::SharedPath("models/igea.ply");
    job.view.width = job.view.height = size;
    job.output_path = dir.File("igea.png");
    job.passes_dir = dir.File("passes");
    RunRenderJob(job);
    ProfileRegion r = FigureCrop(LoadMask(job.passes_dir + "/mask.png", size, size));
    const int corner = size / 8;
    r.paper_rect = cv::Rect2d(0, 0, corner, corner);  // the sheet's corner: bare paper
    const StyleProfile p = ComputeProfile(LoadScan(job.output_path).rgb, r, "igea");
    const double grain = p.stats.at("paper_grain_sd"), mottle = p.stats.at("paper_mottle_sd");
    std::printf("%d²: grain %.4f in [%.4f, %.4f], mottle %.4f in [%.4f, %.4f]\n", size, grain,
                grain_lo, grain_hi, mottle, mottle_lo, mottle_hi);
    EXPECT_GE(grain, grain_lo);
    EXPECT_LE(grain, grain_hi);
    EXPECT_GE(mottle, mottle_lo);
    EXPECT_LE(mottle, mottle_hi);
  }
}

}  // namespace
}  // namespace campelo
