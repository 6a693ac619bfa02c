#include "evaluate/crop_features.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "calibrate/line_calibration.h"
#include "calibrate/scan_image.h"
#include "core/error.h"
#include "core/mat_image.h"
#include "core/stats.h"

namespace campelo {
namespace {

constexpr int kToneBins = 48;

std::vector<double> Histogram(const std::vector<float>& values, double lo, double hi, int bins) {
  std::vector<double> h(bins, 0.0);
  for (float v : values) h[std::clamp(int((v - lo) / (hi - lo) * bins), 0, bins - 1)] += 1.0;
  const double total = std::max(1.0, double(values.size()));
  for (double& x : h) x /= total;
  return h;
}

// The paper tone: the modal brightness of the crop's outer band, where the subject of a crop
// rarely reaches (the whole crop when the band is too small).
double PaperTone(const cv::Mat& b, const cv::Mat& inside) {
  const int band = std::max(2, std::min(b.rows, b.cols) / 12);
  std::vector<int> hist(64, 0);
  for (int y = 0; y < b.rows; ++y)
    for (int x = 0; x < b.cols; ++x) {
      if (!inside.at<uchar>(y, x)) continue;
      const bool border = x < band || y < band || x >= b.cols - band || y >= b.rows - band;
      if (border) ++hist[std::clamp(int(b.at<float>(y, x) * 64.0f), 0, 63)];
    }
  const int mode = int(std::max_element(hist.begin(), hist.end()) - hist.begin());
  return (mode + 0.5) / 64.0;
}

}  // namespace

Crop MakeCrop(const cv::Mat& rgb_full, const std::vector<glm::dvec2>& polygon,
              const std::string& what) {
  cv::Rect box(0, 0, rgb_full.cols, rgb_full.rows);
  cv::Mat inside_full(rgb_full.size(), CV_8UC1, cv::Scalar(255));
  if (!polygon.empty()) {
    double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
    for (const glm::dvec2& p : polygon) {
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.x < 0 || p.y < 0 || p.x > rgb_full.cols ||
          p.y > rgb_full.rows) {
        throw InputError(what + ": the region leaves the " + std::to_string(rgb_full.cols) + "x" +
                         std::to_string(rgb_full.rows) + " image");
      }
      x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x),
      y1 = std::max(y1, p.y);
    }
    box = cv::Rect(int(std::floor(x0)), int(std::floor(y0)), int(std::ceil(x1) - std::floor(x0)),
                   int(std::ceil(y1) - std::floor(y0)));
    box &= cv::Rect(0, 0, rgb_full.cols, rgb_full.rows);
    inside_full.setTo(0);
    std::vector<cv::Point> points;
    for (const glm::dvec2& p : polygon)
      points.emplace_back(int(std::lround(p.x)), int(std::lround(p.y)));
    cv::fillPoly(inside_full, std::vector<std::vector<cv::Point>>{points}, cv::Scalar(255));
  }
  if (box.width < 8 || box.height < 8)
    throw InputError(what + ": the crop is empty or smaller than 8×8 pixels");
  Crop crop;
  const double scale = double(kCropHeight) / box.height;
  const cv::Size size(std::max(8, int(std::lround(box.width * scale))), kCropHeight);
  cv::resize(rgb_full(box), crop.rgb, size, 0, 0, scale < 1 ? cv::INTER_AREA : cv::INTER_CUBIC);
  cv::resize(inside_full(box), crop.inside, size, 0, 0, cv::INTER_NEAREST);
  crop.brightness = LumaOf(crop.rgb);
  crop.brightness = cv::min(cv::max(crop.brightness, 0.0), 1.0);
  crop.paper = PaperTone(crop.brightness, crop.inside);
  return crop;
}

Crop LoadCrop(const CropRegion& region, const std::string& source) {
  const Scan scan = LoadScan(region.image);
  return MakeCrop(scan.rgb, region.polygon, source + ": " + region.image);
}

CropFeatures ComputeFeatures(const Crop& crop) {
  CropFeatures f;
  Scan scan;
  scan.path = "crop";
  scan.rgb = crop.rgb;
  scan.brightness = crop.brightness;
  f.line_mask = ExtractLineMask(scan, LineCalibrationOptions{}) & crop.inside;
  const cv::Mat& b = crop.brightness;
  std::vector<float> line_tones, other_tones;
  size_t inside = 0;
  for (int y = 0; y < b.rows; ++y)
    for (int x = 0; x < b.cols; ++x) {
      if (!crop.inside.at<uchar>(y, x)) continue;
      ++inside;
      const float t = b.at<float>(y, x) - float(crop.paper);
      (f.line_mask.at<uchar>(y, x) ? line_tones : other_tones).push_back(t);
    }
  f.line_density = double(line_tones.size()) / std::max<size_t>(1, inside);
  f.line_tone_hist = Histogram(line_tones, -1.0, 0.2, kToneBins);
  // Widths along the skeleton (as calibrate/ measures them) at the common scale.
  if (!line_tones.empty()) {
    const LineCalibration lines = CalibrateLines(scan, f.line_mask, LineCalibrationOptions{});
    f.width_hist = Histogram(lines.widths_px, 0.0, 12.0, 12);
  } else {
    f.width_hist.assign(12, 0.0);
  }
  // Orientation of the strokes: the gradient at line pixels, angle doubled so that a stroke and
  // its reverse agree, weighted by the gradient's magnitude.
  cv::Mat smooth, gx, gy;
  cv::GaussianBlur(b, smooth, cv::Size(0, 0), 1.0);
  cv::Sobel(smooth, gx, CV_32F, 1, 0, 3);
  cv::Sobel(smooth, gy, CV_32F, 0, 1, 3);
  f.orientation_hist.assign(18, 0.0);
  double total = 0.0;
  for (int y = 0; y < b.rows; ++y)
    for (int x = 0; x < b.cols; ++x) {
      if (!f.line_mask.at<uchar>(y, x)) continue;
      const double a = std::atan2(gy.at<float>(y, x), gx.at<float>(y, x)) * 2.0;
      const double m = std::hypot(gx.at<float>(y, x), gy.at<float>(y, x));
      const int bin = std::clamp(int((a + M_PI) / (2 * M_PI) * 18), 0, 17);
      f.orientation_hist[bin] += m;
      total += m;
    }
  if (total > 0)
    for (double& h : f.orientation_hist) h /= total;
  // Illumination.
  f.tone_hist = Histogram(other_tones, -0.6, 0.6, kToneBins);
  size_t shadow = 0, highlight = 0;
  for (float t : other_tones) shadow += t<-0.06f, highlight += t> 0.06f;
  const double n = std::max<size_t>(1, other_tones.size());
  f.shadow_fraction = shadow / n;
  f.highlight_fraction = highlight / n;
  f.dark_p5 = stats::Quantile(other_tones, 0.05);
  f.light_p95 = stats::Quantile(other_tones, 0.95);
  cv::Mat tone = b - crop.paper, blurred, bx, by, magnitude;
  cv::GaussianBlur(tone, blurred, cv::Size(0, 0), 2.0);
  cv::Sobel(blurred, bx, CV_32F, 1, 0, 3, 1.0 / 8.0);
  cv::Sobel(blurred, by, CV_32F, 0, 1, 3, 1.0 / 8.0);
  cv::magnitude(bx, by, magnitude);
  f.gradient_mean = cv::mean(magnitude, crop.inside)[0];
  cv::Mat tone_blur;
  cv::GaussianBlur(tone, tone_blur, cv::Size(0, 0), 4.0);
  cv::resize(tone_blur, f.tone_map, cv::Size(32, 32), 0, 0, cv::INTER_AREA);
  return f;
}

}  // namespace campelo
