#include "calibrate/line_calibration.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/stats.h"
#include "core/thinning.h"

namespace campelo {
namespace {

// One scale of the extraction: the top-hat of this size, its local threshold, and the ridge test
// at the matching blur (the Hessian scale-normalised by σ², so one threshold serves all scales).
cv::Mat LineMaskAtScale(const cv::Mat& b, int tophat_px, float ridge_sigma_px,
                        const LineCalibrationOptions& o) {
  // Black top-hat: closing minus image is large on dark structures thinner than the element.
  const cv::Mat element =
      cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(tophat_px, tophat_px));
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
  cv::GaussianBlur(b, smooth, cv::Size(0, 0), ridge_sigma_px);
  cv::Sobel(smooth, dxx, CV_32F, 2, 0, 3);
  cv::Sobel(smooth, dyy, CV_32F, 0, 2, 3);
  cv::Sobel(smooth, dxy, CV_32F, 1, 1, 3);
  const float normalise = (ridge_sigma_px * ridge_sigma_px) / (o.ridge_sigma_px * o.ridge_sigma_px);
  for (int y = 0; y < b.rows; ++y) {
    for (int x = 0; x < b.cols; ++x) {
      if (!mask.at<uchar>(y, x)) continue;
      const float a = dxx.at<float>(y, x), c = dyy.at<float>(y, x), d = dxy.at<float>(y, x);
      const float root = std::sqrt(0.25f * (a - c) * (a - c) + d * d);
      const float l1 = 0.5f * (a + c) + root, l2 = 0.5f * (a + c) - root;  // l1 ≥ l2
      if (normalise * (l1 - std::abs(l2)) < o.ridge_min) mask.at<uchar>(y, x) = 0;
    }
  }
  return mask;
}

}  // namespace

cv::Mat ExtractLineMask(const Scan& scan, const LineCalibrationOptions& o) {
  const cv::Mat& b = scan.brightness;
  // A stroke is found at the scale that fits it: the pen's hairlines at the base scale, broad
  // brush strokes at twice and four times it (a single 9 px top-hat misses an 8 px stroke's
  // middle and reports its two edges as two thin lines).
  cv::Mat mask = cv::Mat::zeros(b.size(), CV_8UC1);
  for (int s = 0; s < std::max(1, o.scales); ++s) {
    const int factor = 1 << s;
    mask |= LineMaskAtScale(b, o.tophat_px * factor - (factor - 1), o.ridge_sigma_px * factor, o);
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
  // Width along the skeleton: the ink across the stroke, summed in a window around each
  // skeleton pixel and divided by the skeleton's length in it. Summing coverage (the share of
  // the paper-to-ink contrast a pixel holds) rather than counting mask pixels measures an
  // anti-aliased 1 px hairline as 1, not 2; the window grows with the stroke (from the distance
  // transform) so that an 8 px brush stroke is not cut to the window's 7 px. The ink tone is the
  // darkest line pixel within 15 px, so a hairline that never fills a pixel is still measured
  // against the pen's full ink nearby. The distance-transform width (2d - 1) is kept too.
  cv::Mat distance, skeleton;
  cv::distanceTransform(c.mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  skeleton = ZhangSuenThinning(c.mask);
  cv::Mat ink_wide, near_line;
  cv::erode(ink_only, ink_wide, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(15, 15)));
  cv::dilate(c.mask, near_line, cv::Mat());  // the fringe just outside the mask counts too
  cv::Mat coverage(b.size(), CV_32F, cv::Scalar(0));
  for (int y = 0; y < b.rows; ++y)
    for (int x = 0; x < b.cols; ++x) {
      if (!near_line.at<uchar>(y, x)) continue;
      const float p = paper.at<float>(y, x), k = ink_wide.at<float>(y, x);
      if (p - k > 1e-3f)
        coverage.at<float>(y, x) = std::clamp((p - b.at<float>(y, x)) / (p - k), 0.0f, 1.0f);
    }
  cv::Mat coverage_sum, skeleton_sum;
  cv::integral(coverage, coverage_sum, CV_64F);
  cv::integral(skeleton / 255, skeleton_sum, CV_64F);
  auto box = [](const cv::Mat& sum, int x0, int y0, int x1, int y1) {  // [x0, x1) × [y0, y1)
    return sum.at<double>(y1, x1) - sum.at<double>(y0, x1) - sum.at<double>(y1, x0) +
           sum.at<double>(y0, x0);
  };
  std::vector<float> dt_widths;
  for (int y = 0; y < b.rows; ++y)
    for (int x = 0; x < b.cols; ++x)
      if (skeleton.at<uchar>(y, x)) {
        const float d = distance.at<float>(y, x);
        const int half = std::max(3, int(std::ceil(2.0f * d)) + 1);
        const int x0 = std::max(0, x - half), x1 = std::min(b.cols, x + half + 1),
                  y0 = std::max(0, y - half), y1 = std::min(b.rows, y + half + 1);
        const double length = std::max(1.0, box(skeleton_sum, x0, y0, x1, y1));
        c.widths_px.push_back(std::max(0.5f, float(box(coverage_sum, x0, y0, x1, y1) / length)));
        dt_widths.push_back(std::max(1.0f, 2.0f * d - 1.0f));
      }
  c.width_px_dt_median = stats::Quantile(dt_widths, 0.5);
  c.width_px_median = stats::Quantile(c.widths_px, 0.5);
  c.width_px_p10 = stats::Quantile(c.widths_px, 0.1);
  c.width_px_p25 = stats::Quantile(c.widths_px, 0.25);
  c.width_px_p75 = stats::Quantile(c.widths_px, 0.75);
  c.width_px_p90 = stats::Quantile(c.widths_px, 0.9);
  c.width_fraction_of_height = c.width_px_median / double(c.image_height);
  return c;
}

}  // namespace campelo
