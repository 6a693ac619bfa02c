// A drawing scan as calibrate/ and evaluate/ read it: encoded RGB in [0, 1] and its Rec.601
// brightness (core/color.h: luma of the encoded values).
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "core/image.h"

namespace campelo {

struct Scan {
  std::string path;
  cv::Mat rgb;         // CV_32FC3, encoded values in [0, 1], R G B order
  cv::Mat brightness;  // CV_32FC1, Rec.601 luma of rgb
};

// Throws InputError naming the file when it cannot be read or is empty.
Scan LoadScan(const std::string& path);
// An image in memory (a render, a camera frame) as a scan; `name` stands in for the path.
Scan ScanFromImage(const Image& image, const std::string& name);
// A mask image: true where luma > 0.5. Throws when its size differs from (width, height).
cv::Mat LoadMask(const std::string& path, int width, int height);

}  // namespace campelo
