// Zhang & Suen, "A fast parallel algorithm for thinning digital patterns" (CACM 27(3), 1984):
// the one-pixel skeleton of a binary mask, as the line statistics measure strokes.
// Written here rather than taken from OpenCV's ximgproc::thinning (which it reproduces pixel for
// pixel, tests/core/thinning_test.cpp): ximgproc's dependency closure is ~150 shared libraries and
// ~50 MB resident in every process that links it, for forty lines of code.
#pragma once

#include <opencv2/core.hpp>

namespace campelo {

// mask: CV_8UC1, nonzero = inside (values ≥ 128 count as set, as ximgproc's rounding does).
// Returns CV_8UC1 0/255. The outermost rows and columns are never thinned.
cv::Mat ZhangSuenThinning(const cv::Mat& mask);

}  // namespace campelo
