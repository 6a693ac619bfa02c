// The guides of drawing by example, read from a picture by one estimator whether it is a scan of
// a drawing or a procedural render, so that the two sides' guides live in one space (Fišer et
// al., "Example-based synthesis of stylized facial animations", SIGGRAPH 2017: guides built
// from the images themselves). Each guide is a share of the paper's value (paper §1.1: the
// sheet is the middle tone, the wash darkens below it, the white lifts above it):
//   wash   how far the tone lies below the paper's, as a share of the paper's luma (blurred);
//   white  how far it lies above, as a share of the way from the paper to white (blurred);
//   line   thin dark marks: the black top-hat of the luma, as a share of the paper's;
//   figure the figure (1) against the blank sheet (0);
//   tone   the luma relative to the paper, blurred wide: where a patch sits in the whole;
//   orientation  the marks' direction θ as (c·cos 2θ, c·sin 2θ), c their coherence: the
//          structure tensor of the luma (Bigün & Granlund 1987; Kass & Witkin 1987), its
//          anisotropy damped where the picture has too little contrast to carry strokes, so
//          that blank paper and flat wash say "no direction" (0, 0); inside the figure only.
// The blurs scale with the figure's height, so a head drawn 450 px tall and a render's 900 px
// figure give alike guides.
#pragma once

#include <glm/glm.hpp>
#include <opencv2/core.hpp>

namespace campelo {

struct MarkGuides {
  cv::Mat wash, white, line, figure, tone;  // CV_32FC1, each the picture's size
  cv::Mat orientation;                      // CV_32FC2 (c·cos 2θ, c·sin 2θ), |·| ≤ 1
  glm::vec3 paper_rgb{0.0f};                // the paper's colour the shares are taken against
  float paper_luma = 0;
};

// rgb: CV_32FC3 in [0, 1]; figure: CV_32FC1 in [0, 1]; figure_height_px: the figure's height in
// this picture's pixels (the blurs' scale); paper_rgb: the blank sheet's colour.
MarkGuides EstimateMarkGuides(const cv::Mat& rgb, const cv::Mat& figure, float figure_height_px,
                              const glm::vec3& paper_rgb);

// The blank sheet's colour: the per-channel median of the pixels where `where` (CV_8UC1) is
// nonzero; nullopt-like (x < 0) when there are fewer than 16 such pixels.
glm::vec3 MedianColour(const cv::Mat& rgb, const cv::Mat& where);

// The luminance remapping of Image Analogies (Hertzmann et al. 2001), by quantiles rather than by
// mean and deviation: the values of `target` where `target_where` is set take the distribution
// of `source`'s values where `source_where` is set (both CV_8UC1), monotonically. Others are kept.
void MatchDistribution(const cv::Mat& source, const cv::Mat& source_where, cv::Mat* target,
                       const cv::Mat& target_where);

}  // namespace campelo
