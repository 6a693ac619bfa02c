// Tones from a drawing (paper §3.4.1): the paper colour, the darkest tone (the paper measured
// 0.55), the range of the lit regions (0.6–0.8) and the share of specular highlights, mapped to
// the style's shading parameters. Regions are given by a person, or estimated from the scan's
// tone distribution when none are.
#pragma once

#include <campelo/fit.h>  // ToneRegion

#include <glm/glm.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "calibrate/scan_image.h"

namespace campelo {

// {"regions": [{"label": "paper", "rect": [x, y, w, h]} | {"label": …, "polygon": [[x, y], …]}]}
// Throws InputError naming the file: unknown labels or keys, rects outside the image, no paper.
std::vector<ToneRegion> LoadRegions(const std::string& path, int width, int height);
// The checks LoadRegions applies, for regions built in code; messages begin with `source`.
void ValidateRegions(const std::vector<ToneRegion>& regions, int width, int height,
                     const std::string& source);

struct ToneCalibration {
  bool from_regions = false;
  glm::vec3 paper_color{0.0f};  // robust (trimmed) mean RGB of the paper
  double paper_brightness = 0;
  double ambient_brightness = 0;         // median brightness of the darkest regions
  double light_low = 0, light_high = 0;  // p10 and p90 of the lit regions
  double specular_brightness = 0;        // median of the specular regions
  double specular_fraction = 0;          // specular area / (light + specular) area
  // Mapped to the style (render/style/style.h).
  double diffuse = 0, specular = 0, shininess = 0;
  size_t pixels_paper = 0, pixels_darkest = 0, pixels_light = 0, pixels_specular = 0;
};

// line_mask (CV_8UC1, may be empty): line pixels left out of every tone.
ToneCalibration CalibrateTones(const Scan& scan, const std::vector<ToneRegion>& regions,
                               const cv::Mat& line_mask);
// Without regions: paper = the modal tone, darkest = p5, light = p90–p99, highlights = brighter
// than halfway from p99 to white.
ToneCalibration EstimateTones(const Scan& scan, const cv::Mat& line_mask);

}  // namespace campelo
