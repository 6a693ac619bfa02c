#include "calibrate/tone_calibration.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "core/color.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/json_reader.h"
#include "core/stats.h"

namespace campelo {
namespace {

// Trimmed mean RGB (brightness 10th–90th percentile) of the selected pixels.
glm::vec3 RobustMeanColor(const Scan& scan, const cv::Mat& select) {
  std::vector<float> b;
  for (int y = 0; y < select.rows; ++y)
    for (int x = 0; x < select.cols; ++x)
      if (select.at<uchar>(y, x)) b.push_back(scan.brightness.at<float>(y, x));
  const double lo = stats::Quantile(b, 0.1), hi = stats::Quantile(b, 0.9);
  glm::dvec3 sum(0.0);
  size_t n = 0;
  for (int y = 0; y < select.rows; ++y)
    for (int x = 0; x < select.cols; ++x) {
      if (!select.at<uchar>(y, x)) continue;
      const float v = scan.brightness.at<float>(y, x);
      if (v < lo || v > hi) continue;
      const cv::Vec3f c = scan.rgb.at<cv::Vec3f>(y, x);
      sum += glm::dvec3(c[0], c[1], c[2]);
      ++n;
    }
  return n ? glm::vec3(sum / double(n)) : glm::vec3(0.0f);
}

std::vector<float> Values(const Scan& scan, const cv::Mat& select) {
  std::vector<float> v;
  for (int y = 0; y < select.rows; ++y)
    for (int x = 0; x < select.cols; ++x)
      if (select.at<uchar>(y, x)) v.push_back(scan.brightness.at<float>(y, x));
  return v;
}

// Phong highlight share → exponent. On a sphere lit from the viewer's side, the highlight where
// cosⁿ(2α) ≥ ½ (α: angle between normal and half vector) covers a share sin²α of the lit disc.
double ShininessFromFraction(double fraction) {
  const double f = std::clamp(fraction, 1e-4, 0.25);
  const double alpha = std::asin(std::sqrt(f));
  return std::clamp(std::log(0.5) / std::log(std::cos(2.0 * alpha)), 2.0, 2000.0);
}

void MapToStyle(ToneCalibration* t) {
  // White added at N·L = 1 reaches the top of the lit range; the specular term the rest.
  t->diffuse = std::max(0.0, t->light_high - t->ambient_brightness);
  t->specular = std::max(0.05, t->specular_brightness - t->light_high);
  t->shininess = ShininessFromFraction(t->specular_fraction);
}

}  // namespace

std::vector<ToneRegion> LoadRegions(const std::string& path, int width, int height) {
  const nlohmann::json root = ReadJsonFile(path);
  JsonReader top(root, path);
  std::vector<ToneRegion> regions;
  for (JsonReader& r : top.Objects("regions", /*required=*/true)) {
    ToneRegion region;
    r.ReadChoice("label", &region.label, {"paper", "darkest", "light", "specular"});
    if (region.label.empty()) r.Fail("label", "is missing (paper, darkest, light or specular)");
    region.polygon = ReadRectOrPolygon(&r);
    if (region.polygon.empty()) r.FailHere("needs a rect or a polygon");
    for (const glm::dvec2& p : region.polygon) {
      if (p.x < 0 || p.y < 0 || p.x > width || p.y > height)
        r.FailHere("lies outside the " + std::to_string(width) + "x" + std::to_string(height) +
                   " image");
    }
    r.Finish();
    regions.push_back(region);
  }
  top.Finish();
  if (std::none_of(regions.begin(), regions.end(),
                   [](const ToneRegion& r) { return r.label == "paper"; })) {
    throw FileError(path, "needs at least one 'paper' region");
  }
  return regions;
}

void ValidateRegions(const std::vector<ToneRegion>& regions, int width, int height,
                     const std::string& source) {
  bool paper = false;
  for (size_t i = 0; i < regions.size(); ++i) {
    const ToneRegion& r = regions[i];
    const std::string where = source + ": region " + std::to_string(i);
    if (r.label != "paper" && r.label != "darkest" && r.label != "light" && r.label != "specular")
      throw InputError(where + ": label '" + r.label +
                       "' is not paper, darkest, light or specular");
    if (r.polygon.size() < 3) throw InputError(where + ": needs a polygon of 3 points or more");
    for (const glm::dvec2& p : r.polygon)
      if (!(p.x >= 0 && p.y >= 0 && p.x <= width && p.y <= height))
        throw InputError(where + ": lies outside the " + std::to_string(width) + "x" +
                         std::to_string(height) + " image");
    paper = paper || r.label == "paper";
  }
  if (!regions.empty() && !paper) throw InputError(source + ": needs at least one 'paper' region");
}

ToneCalibration CalibrateTones(const Scan& scan, const std::vector<ToneRegion>& regions,
                               const cv::Mat& line_mask) {
  ToneCalibration t;
  t.from_regions = true;
  auto mask_of = [&](const char* label) {
    cv::Mat m = cv::Mat::zeros(scan.brightness.size(), CV_8UC1);
    for (const ToneRegion& r : regions) {
      if (r.label != label) continue;
      std::vector<cv::Point> points;
      for (const glm::dvec2& p : r.polygon)
        points.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
      cv::fillPoly(m, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255));
    }
    if (!line_mask.empty()) m.setTo(0, line_mask);
    return m;
  };
  const cv::Mat paper = mask_of("paper"), darkest = mask_of("darkest"), light = mask_of("light"),
                specular = mask_of("specular");
  t.pixels_paper = cv::countNonZero(paper), t.pixels_darkest = cv::countNonZero(darkest);
  t.pixels_light = cv::countNonZero(light), t.pixels_specular = cv::countNonZero(specular);
  if (t.pixels_paper == 0) throw FileError(scan.path, "the paper regions cover no pixel");
  t.paper_color = RobustMeanColor(scan, paper);
  t.paper_brightness = Luma(t.paper_color);
  t.ambient_brightness =
      t.pixels_darkest ? stats::Quantile(Values(scan, darkest), 0.5) : t.paper_brightness;
  const std::vector<float> lit = Values(scan, light);
  t.light_low = lit.empty() ? t.ambient_brightness : stats::Quantile(lit, 0.1);
  t.light_high = lit.empty() ? t.ambient_brightness + 0.2 : stats::Quantile(lit, 0.9);
  t.specular_brightness = t.pixels_specular ? stats::Quantile(Values(scan, specular), 0.5)
                                            : std::min(1.0, t.light_high + 0.1);
  t.specular_fraction = (t.pixels_light + t.pixels_specular)
                            ? double(t.pixels_specular) / double(t.pixels_light + t.pixels_specular)
                            : 0.01;
  MapToStyle(&t);
  return t;
}

ToneCalibration EstimateTones(const Scan& scan, const cv::Mat& line_mask) {
  ToneCalibration t;
  cv::Mat usable(scan.brightness.size(), CV_8UC1, cv::Scalar(255));
  if (!line_mask.empty()) usable.setTo(0, line_mask);
  const std::vector<float> all = Values(scan, usable);
  if (all.empty()) throw FileError(scan.path, "no pixel left to estimate tones from");
  // The paper is the modal tone: the most populated 1/64 bin.
  std::vector<int> hist(64, 0);
  for (float v : all) ++hist[std::clamp(int(v * 64.0f), 0, 63)];
  const int mode = int(std::max_element(hist.begin(), hist.end()) - hist.begin());
  cv::Mat paper = usable.clone();
  for (int y = 0; y < paper.rows; ++y)
    for (int x = 0; x < paper.cols; ++x)
      if (std::clamp(int(scan.brightness.at<float>(y, x) * 64.0f), 0, 63) != mode)
        paper.at<uchar>(y, x) = 0;
  t.paper_color = RobustMeanColor(scan, paper);
  t.paper_brightness = Luma(t.paper_color);
  t.pixels_paper = cv::countNonZero(paper);
  t.ambient_brightness = stats::Quantile(all, 0.05);
  t.light_low = stats::Quantile(all, 0.90);
  t.light_high = stats::Quantile(all, 0.99);
  // Highlights: pixels past the midpoint between the top of the lit range and white, as a share
  // of everything at least as bright as the lit range's bottom.
  const double highlight = 0.5 * (t.light_high + 1.0);
  size_t lit = 0, specular = 0;
  std::vector<float> highlights;
  for (float v : all) {
    lit += v >= t.light_low;
    if (v >= highlight) highlights.push_back(v), ++specular;
  }
  t.specular_brightness =
      highlights.empty() ? std::min(1.0, t.light_high + 0.05) : stats::Quantile(highlights, 0.5);
  t.specular_fraction = lit ? double(specular) / double(lit) : 0.0;
  MapToStyle(&t);
  return t;
}

}  // namespace campelo
