// What a person sees first in a drawing, measured on a profile's figure (evaluate/
// style_profile.h): multi-scale oriented texture statistics after Portilla & Simoncelli ("A
// Parametric Texture Model Based on Joint Statistics of Complex Wavelet Coefficients", IJCV
// 2000) — band energies, their orientation dominance and sparseness, and the correlation of
// magnitudes across scales, which a drawing has and noise, blur and blank paper lack by
// construction — together with where the light and dark marks go (massed on the lit planes or
// strewn), how coherent their strokes are, whether the contour is lost in the light, and the
// sheet and the media in absolute colour. No statistic assumes a polarity: a dark-dominant
// drawing is a drawing. The judge (evaluate/drawing_judge.h) learns from these.
#pragma once

#include <glm/glm.hpp>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace campelo {

struct DrawingFeature {
  const char* name;
  const char* group;  // "texture", "marks", "contour", "sheet": what a losing value is said to be
  const char* about;
};
// Every feature, in the judge's order.
const std::vector<DrawingFeature>& DrawingFeatures();

// Adds each feature of DrawingFeatures() to *stats (NaN where the region has none of what it
// measures). rgb: CV_32FC3 in [0, 1] at the profile scale; figure: CV_8UC1 of the same size;
// paper: the blank paper's RGB; paper_patch_luma: the blank patch's luma at the same scale
// (empty when none was given).
void AddDrawingFeatures(const cv::Mat& rgb, const cv::Mat& figure, const glm::dvec3& paper,
                        const cv::Mat& paper_patch_luma, std::map<std::string, double>* stats);

}  // namespace campelo
