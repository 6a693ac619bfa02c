// The drawing media measured on a scan (paper §1.1.2; the model of render/media/wash.h,
// render/media/heightening.h and render/sheet/paper_texture.h): the wash's colour from the scan's
// washed (dark) pixels relative to the paper, the sheet's tooth and mottle from its blank paper,
// and the density of white heightening from the share of the lit regions its strokes cover.
#pragma once

#include <campelo/style.h>

#include <glm/glm.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "calibrate/scan_image.h"
#include "calibrate/tone_calibration.h"

namespace campelo {

struct MediaCalibration {
  size_t pixels_wash = 0, pixels_paper = 0, pixels_lit = 0;
  // The deepest wash (median of the darkest tenth of the wash pixels) over the paper, per
  // channel: 1 none, 0 black.
  glm::vec3 deepest_ratio{1.0f};
  float wash_depth = 0;        // fitted wash.depth
  glm::vec3 wash_color{1.0f};  // fitted wash.color (transmittance at full density)
  // On the blank paper, the sheet scaled to lines.reference_height_px: sd of (Y − blur σ 8)
  // (the tooth) and of (blur σ 8) (the mottle).
  double paper_grain_sd = 0, paper_mottle_sd = 0;
  float grain = 0, mottle = 0;    // fitted paper.grain, paper.mottle
  double white_stroke_share = 0;  // share of the lit pixels in white strokes (top-hat > 0.07)
  float heightening_density = 0;  // fitted heightening.density
};

// regions: as for CalibrateTones ("paper", "darkest" = the wash, "light" and "specular" = lit),
// or empty: paper-toned flat pixels, washed = more than 0.06 below the paper, lit = more than
// 0.06 above it. line_mask (may be empty): pen lines, left out. base: the style whose stroke
// geometry (length, width, spacing) the density is fitted for.
MediaCalibration CalibrateMedia(const Scan& scan, const std::vector<ToneRegion>& regions,
                                const cv::Mat& line_mask, const ToneCalibration& tones,
                                const Style& base);

}  // namespace campelo
