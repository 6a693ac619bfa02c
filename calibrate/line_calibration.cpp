#include "calibrate/line_calibration.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <opencv2/ximgproc.hpp>

#include "core/error.h"
#include "core/stats.h"

namespace campelo {
namespace {}  // namespace

cv::Mat ExtractLineMask(const Scan& scan, const LineCalibrationOptions& o) {
  const cv::Mat& b = scan.brightness;
  // Black top-hat: closing minus image is large on dark structures thinner than the element.
  const cv::Mat element =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(o.tophat_px, o.tophat_px));
  cv::Mat closed, tophat;
  cv::morphologyEx(b, closed, cv::MORPH_CLOSE, element);
  tophat = closed - b;
  // Its local spread (halftone and paper grain) sets the threshold.
  cv::Mat mean, sq, spread;
  cv::GaussianBlur(tophat, mean, cv::Size(0, 0), 12.0);
  cv::GaussianBlur(tophat.mul(tophat), sq, cv::Size(0, 0), 12.0);
  cv::sqrt(cv::max(sq - mean.mul(mean), 0.0), spread);
  cv::Mat threshold = cv::max(mean + o.contrast_sigmas * spread, o.min_contrast);
  cv::Mat mask = tophat > threshold;
  // Ridge filter: a pen stroke is a dark valley, curved strongly across and little along
  // (Hessian eigenvalues λ1 ≫ |λ2|); paper grain and halftone dots curve alike both ways.
  cv::Mat smooth, dxx, dyy, dxy;
  cv::GaussianBlur(b, smooth, cv::Size(0, 0), o.ridge_sigma_px);
  cv::Sobel(smooth, dxx, CV_32F, 2, 0, 3);
  cv::Sobel(smooth, dyy, CV_32F, 0, 2, 3);
  cv::Sobel(smooth, dxy, CV_32F, 1, 1, 3);
  for (int y = 0; y < b.rows; ++y) {
    for (int x = 0; x < b.cols; ++x) {
      if (!mask.at<uchar>(y, x)) continue;
      const float a = dxx.at<float>(y, x), c = dyy.at<float>(y, x), d = dxy.at<float>(y, x);
      const float root = std::sqrt(0.25f * (a - c) * (a - c) + d * d);
      const float l1 = 0.5f * (a + c) + root, l2 = 0.5f * (a + c) - root;  // l1 ≥ l2
      if (l1 - std::abs(l2) < o.ridge_min) mask.at<uchar>(y, x) = 0;
    }
  }
  // Drop specks: connected components smaller than min_component_px.
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8);
  std::vector<uchar> keep(n, 0);
  for (int i = 1; i < n; ++i) keep[i] = stats.at<int>(i, cv::CC_STAT_AREA) >= o.min_component_px;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x) mask.at<uchar>(y, x) = keep[labels.at<int>(y, x)] ? 255 : 0;
  return mask;
}

LineCalibration CalibrateLines(const Scan& scan, const cv::Mat& given_mask,
                               const LineCalibrationOptions& o) {
  LineCalibration c;
  c.image_height = scan.brightness.rows;
  c.mask_given = !given_mask.empty();
  c.mask = c.mask_given ? given_mask.clone() : ExtractLineMask(scan, o);
  const cv::Mat& b = scan.brightness;
  c.line_pixels = size_t(cv::countNonZero(c.mask));
  if (c.line_pixels == 0)
    throw FileError(scan.path,
                    c.mask_given ? "the mask marks no line pixel" : "no line pixel found");
  // Local paper tone: normalised convolution of the unmasked pixels. Local ink tone: the darkest
  // masked pixel nearby.
  cv::Mat paper_weight, inv_mask;
  cv::bitwise_not(c.mask, inv_mask);
  inv_mask.convertTo(paper_weight, CV_32F, 1.0 / 255.0);
  cv::Mat num, den, paper;
  cv::GaussianBlur(b.mul(paper_weight), num, cv::Size(0, 0), 6.0);
  cv::GaussianBlur(paper_weight, den, cv::Size(0, 0), 6.0);
  paper = num / cv::max(den, 1e-4);
  cv::Mat ink_only = b.clone();
  ink_only.setTo(1.0f, inv_mask);
  cv::Mat ink;
  cv::erode(ink_only, ink, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(5, 5)));
  for (int y = 0; y < b.rows; ++y) {
    for (int x = 0; x < b.cols; ++x) {
      if (!c.mask.at<uchar>(y, x)) continue;
      const float v = b.at<float>(y, x), p = paper.at<float>(y, x), k = ink.at<float>(y, x);
      const float coverage = p - k > 1e-3f ? (p - v) / (p - k) : 1.0f;
      (coverage >= o.core_coverage ? c.core_brightness : c.fringe_brightness).push_back(v);
    }
  }
  c.core_pixels = c.core_brightness.size();
  c.fringe_pixels = c.fringe_brightness.size();
  c.brightness_low = stats::Quantile(c.core_brightness, 0.05);
  c.brightness_high = stats::Quantile(c.core_brightness, 0.95);
  c.brightness_median = stats::Quantile(c.core_brightness, 0.5);
  // Width along the skeleton. The distance transform gives 2d - 1 pixels across for a pixel-centre
  // distance d to the background, which cannot tell a 2-pixel stroke from a 1-pixel one (both
  // have d = 1); the mask area over the skeleton length in a 7×7 window around each skeleton
  // pixel resolves that, and is the width reported. The distance-transform width is kept too.
  cv::Mat distance, skeleton, area, length;
  cv::distanceTransform(c.mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::ximgproc::thinning(c.mask, skeleton, cv::ximgproc::THINNING_ZHANGSUEN);
  cv::boxFilter(c.mask / 255, area, CV_32F, cv::Size(7, 7), cv::Point(-1, -1), false);
  cv::boxFilter(skeleton / 255, length, CV_32F, cv::Size(7, 7), cv::Point(-1, -1), false);
  std::vector<float> dt_widths;
  for (int y = 0; y < b.rows; ++y)
    for (int x = 0; x < b.cols; ++x)
      if (skeleton.at<uchar>(y, x)) {
        c.widths_px.push_back(
            std::max(1.0f, area.at<float>(y, x) / std::max(length.at<float>(y, x), 1.0f)));
        dt_widths.push_back(std::max(1.0f, 2.0f * distance.at<float>(y, x) - 1.0f));
      }
  c.width_px_dt_median = stats::Quantile(dt_widths, 0.5);
  c.width_px_median = stats::Quantile(c.widths_px, 0.5);
  c.width_px_p10 = stats::Quantile(c.widths_px, 0.1);
  c.width_px_p90 = stats::Quantile(c.widths_px, 0.9);
  c.width_fraction_of_height = c.width_px_median / double(c.image_height);
  return c;
}

}  // namespace campelo
