#include "evaluate/drawing_controls.h"

#include <campelo/style.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/mat_image.h"
#include "render/frame/renderer.h"
#include "render/scene/procedural.h"

namespace campelo {

// The sheet around a crop: the bounding box of the crop and its paper patch, so that controls
// are made by changing a small image, and the region in its coordinates.

CropWindow CutWindow(const cv::Mat& sheet, const ProfileRegion& region, const std::string& name) {
  cv::Rect2d box = region.rect;
  if (region.paper_rect) box |= *region.paper_rect;
  const cv::Rect whole(0, 0, sheet.cols, sheet.rows);
  const cv::Rect cut = cv::Rect(int(std::floor(box.x)), int(std::floor(box.y)),
                                int(std::ceil(box.width)) + 2, int(std::ceil(box.height)) + 2) &
                       whole;
  if (cut.area() <= 0) throw InputError(name + ": the crop lies outside its sheet");
  CropWindow w;
  w.rgb = sheet(cut).clone();
  w.region = region;
  const cv::Point2d shift(cut.x, cut.y);
  w.region.rect.x -= shift.x, w.region.rect.y -= shift.y;
  if (w.region.paper_rect) w.region.paper_rect->x -= shift.x, w.region.paper_rect->y -= shift.y;
  for (glm::dvec2& p : w.region.polygon) p -= glm::dvec2(shift.x, shift.y);
  return w;
}

cv::Mat FigureMask(const CropWindow& w) {
  cv::Mat mask(w.rgb.size(), CV_8UC1, cv::Scalar(0));
  if (w.region.polygon.size() >= 3) {
    std::vector<cv::Point> points;
    for (const glm::dvec2& q : w.region.polygon)
      points.emplace_back(int(std::lround(q.x)), int(std::lround(q.y)));
    cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255));
  } else {
    mask(cv::Rect(w.region.rect) & cv::Rect(0, 0, mask.cols, mask.rows)).setTo(255);
  }
  return mask;
}

// The controls: what a scorer must never take for a drawing.
CropWindow BlankPaper(const CropWindow& w, const cv::Mat& blank) {
  CropWindow c = w;
  c.rgb = w.rgb.clone();
  const cv::Rect crop = cv::Rect(w.region.rect) & cv::Rect(0, 0, w.rgb.cols, w.rgb.rows);
  cv::Mat patch;
  cv::resize(blank, patch, crop.size(), 0, 0, cv::INTER_AREA);
  patch.copyTo(c.rgb(crop));
  return c;
}

// The sheet's blankest patch of a crop's size: the place, away from the sheet's edges and from
// every crop of the sheet, whose luma is near the paper's and has the least fine structure.
// A crops file's paper patch is meant to be blank, but one of the shared ones holds a hand and
// a pen line; the control must be paper and nothing else.
cv::Mat BlankestPatch(const cv::Mat& sheet, const cv::Size& size, double paper_luma,
                      const std::vector<cv::Rect2d>& figures) {
  const double factor = std::max(1.0, std::min(size.width, size.height) / 24.0);
  cv::Mat small, luma;
  cv::resize(sheet, small, cv::Size(), 1.0 / factor, 1.0 / factor, cv::INTER_AREA);
  luma = LumaOf(small);
  cv::Mat blurred, detail, local_detail, local_luma;
  cv::GaussianBlur(luma, blurred, cv::Size(), 1.5);
  detail = cv::abs(luma - blurred);
  const cv::Size box(std::max(2, int(size.width / factor)), std::max(2, int(size.height / factor)));
  cv::boxFilter(detail, local_detail, CV_32F, box, cv::Point(0, 0));
  cv::boxFilter(luma, local_luma, CV_32F, box, cv::Point(0, 0));
  const int margin_x = small.cols / 20, margin_y = small.rows / 20;
  double best = std::numeric_limits<double>::infinity();
  cv::Point at(-1, -1);
  for (int y = margin_y; y + box.height <= small.rows - margin_y; ++y)
    for (int x = margin_x; x + box.width <= small.cols - margin_x; ++x) {
      if (std::abs(local_luma.at<float>(y, x) - paper_luma) > 0.06) continue;
      const cv::Rect2d here(x * factor, y * factor, size.width, size.height);
      bool overlaps = false;
      for (const cv::Rect2d& f : figures) overlaps = overlaps || (here & f).area() > 0;
      if (overlaps || local_detail.at<float>(y, x) >= best) continue;
      best = local_detail.at<float>(y, x), at = cv::Point(x, y);
    }
  if (at.x < 0) return cv::Mat();
  const cv::Rect r = cv::Rect(int(at.x * factor), int(at.y * factor), size.width, size.height) &
                     cv::Rect(0, 0, sheet.cols, sheet.rows);
  return sheet(r).clone();
}

CropWindow Noise(const CropWindow& w, std::mt19937& rng) {
  CropWindow c = w;
  c.rgb = w.rgb.clone();
  const cv::Mat mask = FigureMask(w);
  cv::Scalar mean, sd;
  cv::meanStdDev(w.rgb, mean, sd, mask);
  std::normal_distribution<float> unit(0.0f, 1.0f);
  for (int y = 0; y < c.rgb.rows; ++y)
    for (int x = 0; x < c.rgb.cols; ++x)
      if (mask.at<uchar>(y, x)) {
        cv::Vec3f& v = c.rgb.at<cv::Vec3f>(y, x);
        for (int k = 0; k < 3; ++k)
          v[k] = std::clamp(float(mean[k] + sd[k] * unit(rng)), 0.0f, 1.0f);
      }
  return c;
}

// Each control writes a new image: a CropWindow's copy shares its pixels (cv::Mat is a handle).
// The whole window uniform noise of the figure's mean and sd: a picture with no sheet at all.
CropWindow PureNoise(const CropWindow& w, std::mt19937& rng) {
  CropWindow c = w;
  c.rgb = cv::Mat(w.rgb.size(), CV_32FC3);
  cv::Scalar mean, sd;
  cv::meanStdDev(w.rgb, mean, sd, FigureMask(w));
  std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
  for (int y = 0; y < c.rgb.rows; ++y)
    for (int x = 0; x < c.rgb.cols; ++x) {
      cv::Vec3f& v = c.rgb.at<cv::Vec3f>(y, x);
      const float u = unit(rng);
      for (int k = 0; k < 3; ++k)
        v[k] = std::clamp(float(mean[k] + std::sqrt(3.0) * sd[k] * u), 0.0f, 1.0f);
    }
  return c;
}

CropWindow Blurred(const CropWindow& w, double share_of_height) {
  CropWindow c = w;
  c.rgb = cv::Mat();
  cv::GaussianBlur(w.rgb, c.rgb, cv::Size(), std::max(0.5, share_of_height * w.region.rect.height));
  return c;
}

CropWindow Inverted(const CropWindow& w) {
  CropWindow c = w;
  c.rgb = cv::Mat();
  c.rgb = cv::Scalar(1.0, 1.0, 1.0) - w.rgb;
  return c;
}

CropWindow Mirrored(const CropWindow& w) {
  CropWindow c = w;
  c.rgb = cv::Mat();
  cv::flip(w.rgb, c.rgb, 1);
  const double width = w.rgb.cols;
  c.region.rect.x = width - w.region.rect.x - w.region.rect.width;
  if (c.region.paper_rect)
    c.region.paper_rect->x = width - w.region.paper_rect->x - w.region.paper_rect->width;
  for (glm::dvec2& p : c.region.polygon) p.x = width - p.x;
  return c;
}

StyleProfile Quietly(const std::function<StyleProfile()>& make) {
  const WarningSink previous = SetWarningSink([](const std::string&) {});
  try {
    StyleProfile p = make();
    SetWarningSink(previous);
    return p;
  } catch (...) {
    SetWarningSink(previous);
    throw;
  }
}

std::vector<MannerRender> AnalyticMannerRenders(int height) {
  std::vector<Mesh> meshes;
  meshes.push_back(MakeSphere(glm::vec3(0.0f), 1.0f, 48, 96));
  meshes.push_back(MakeBox(glm::vec3(-1.0f), glm::vec3(1.0f)));
  Mesh both = MakeSphere(glm::vec3(-0.6f, 0.0f, 0.0f), 0.8f, 32, 64);
  AppendMesh(both, MakeBox(glm::vec3(0.3f, -0.7f, -0.5f), glm::vec3(1.3f, 0.7f, 0.5f)));
  meshes.push_back(std::move(both));
  std::vector<MannerRender> renders;
  for (size_t m = 0; m < meshes.size(); ++m) {
    Renderer renderer(meshes[m]);
    for (const char* preset : {"phong", "toon", "lines", "paper"})
      for (float azimuth : {-35.0f, 20.0f, 70.0f}) {
        View view;
        view.width = view.height = height;
        view.azimuth_deg = azimuth;
        view.elevation_deg = 15.0f;
        const RenderPasses& passes = renderer.Render(view, PresetStyle(preset));
        MannerRender r;
        r.name = std::string(preset) + " render of analytic scene " + std::to_string(m);
        r.group = "analytic scene " + std::to_string(m);
        r.rgb = ToMat(passes.final_image).clone();
        ToMat(CoverageMask(passes.gbuffer)).convertTo(r.mask, CV_8U, 255.0);
        renders.push_back(std::move(r));
      }
  }
  return renders;
}

}  // namespace campelo
