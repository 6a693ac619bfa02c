// Line tone and width from a drawing (paper §3.3.1, Figs. 8–9): the brightness histogram of the
// line pixels, the anti-aliased fringe (Fig. 9's grey tail) told apart from the stroke cores and
// left out, the fitted range, and stroke widths from the distance transform along the skeleton.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibrate/scan_image.h"

namespace campelo {

struct LineCalibrationOptions {
  // Automatic extraction (no mask): black top-hat of this size finds thin dark strokes on
  // tinted paper; a pixel is a line where the top-hat exceeds max(min_contrast, k × its spread).
  int tophat_px = 9;
  float min_contrast = 0.05f;
  float contrast_sigmas = 1.0f;
  int min_component_px = 20;
  float ridge_sigma_px = 1.5f;  // scale of the ridge filter (Hessian of the blurred brightness)
  float ridge_min = 0.02f;      // λ1 - |λ2| of a stroke, brightness per pixel² (Sobel units)
  int scales = 3;               // the top-hat and ridge scale ×1, ×2, ×4: pen to broad brush
  // A masked pixel is a stroke core when it covers at least this fraction of the local
  // paper-to-ink contrast; lighter ones are the fringe.
  float core_coverage = 0.5f;
};

struct LineCalibration {
  bool mask_given = false;
  cv::Mat mask;  // CV_8UC1, 255 = line (given or extracted)
  size_t line_pixels = 0, core_pixels = 0, fringe_pixels = 0;
  std::vector<float> core_brightness, fringe_brightness;  // per pixel
  double brightness_low = 0, brightness_high = 0;         // p5 and p95 of the cores
  double brightness_median = 0;
  std::vector<float> widths_px;  // at each skeleton pixel
  double width_px_median = 0, width_px_p10 = 0, width_px_p25 = 0, width_px_p75 = 0,
         width_px_p90 = 0;
  double width_fraction_of_height = 0;  // median width / image height
  double width_px_dt_median = 0;        // 2d - 1 from the distance transform
  int image_height = 0;
};

// mask: CV_8UC1 (255 = line) or empty for automatic extraction. Throws InputError when no line
// pixel is found.
LineCalibration CalibrateLines(const Scan& scan, const cv::Mat& mask,
                               const LineCalibrationOptions& options);

// The automatic extraction on its own.
cv::Mat ExtractLineMask(const Scan& scan, const LineCalibrationOptions& options);

}  // namespace campelo
