// What the crop-comparison scorer measures (paper §3.2, §3.6, Fig. 16): the render and the
// drawing never show the same scene, so crops of the same topology are compared characteristic
// by characteristic — lines apart from illumination — each relative to its own paper tone.
#pragma once

#include <glm/glm.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace campelo {

struct CropRegion {
  std::string image;
  std::vector<glm::dvec2> polygon;  // empty: the whole image; a rect becomes 4 corners
};

// A crop brought to the common scale (height `kCropHeight`), with its paper tone.
struct Crop {
  cv::Mat rgb;         // CV_32FC3
  cv::Mat brightness;  // CV_32FC1, Rec.601 luma
  cv::Mat inside;      // CV_8UC1, 255 inside the polygon
  double paper = 0;    // estimated paper (background) brightness
};
inline constexpr int kCropHeight = 256;

// Throws InputError naming the file: missing image, a region outside it, an empty crop.
Crop LoadCrop(const CropRegion& region, const std::string& source);
Crop MakeCrop(const cv::Mat& rgb, const std::vector<glm::dvec2>& polygon, const std::string& what);

struct CropFeatures {
  // Lines (extraction shared with calibrate/).
  cv::Mat line_mask;
  std::vector<double>
      line_tone_hist;              // line brightness relative to paper, kToneBins over [-1, 0.2]
  std::vector<double> width_hist;  // stroke widths, 1 px bins over [0, 12)
  double line_density = 0;         // line pixels / crop pixels
  std::vector<double> orientation_hist;  // 18 bins of doubled angle, weighted by contrast
  // Illumination (non-line pixels, relative to paper).
  std::vector<double> tone_hist;                       // kToneBins over [-0.6, 0.6]
  double shadow_fraction = 0, highlight_fraction = 0;  // below / above paper by > 0.06
  double dark_p5 = 0, light_p95 = 0;                   // percentiles of the relative tone
  double gradient_mean = 0;  // mean gradient magnitude of the blurred tone (per px)
  cv::Mat tone_map;          // 32×32 blurred relative tone, for the structural term
};

CropFeatures ComputeFeatures(const Crop& crop);

}  // namespace campelo
