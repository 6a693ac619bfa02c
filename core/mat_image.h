// OpenCV matrices written through the same atomic OpenImageIO writer as core/image.h, for the
// report figures of calibrate/ and evaluate/.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/image.h"

namespace campelo {

// CV_8UC1 / CV_8UC3 (RGB order) or CV_32F, atomically. Throws InputError.
void WriteMat(const cv::Mat& image, const std::string& path);
// Rec.601 luma (core/color.h) of a CV_32FC3 RGB matrix, as CV_32FC1.
cv::Mat LumaOf(const cv::Mat& rgb);
// The values of a CV_32FC1 matrix where a CV_8UC1 mask of its size is non-zero, row by row.
std::vector<float> MaskedValues(const cv::Mat& image, const cv::Mat& mask);
// An Image as a CV_32FC(channels) matrix (channel order kept).
cv::Mat ToMat(const Image& image);

}  // namespace campelo
