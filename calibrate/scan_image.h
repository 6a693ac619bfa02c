// A drawing scan as calibrate/ and evaluate/ read it: encoded RGB in [0, 1] and its Rec.601
// brightness (issue 3: luma of the 8-bit encoded values / 255).
#pragma once

#include <opencv2/core.hpp>
#include <string>

namespace campelo {

struct Scan {
  std::string path;
  cv::Mat rgb;         // CV_32FC3, encoded values in [0, 1], R G B order
  cv::Mat brightness;  // CV_32FC1, Rec.601 luma of rgb
};

// Throws InputError naming the file when it cannot be read or is empty.
Scan LoadScan(const std::string& path);
// A mask image: true where luma > 0.5. Throws when its size differs from (width, height).
cv::Mat LoadMask(const std::string& path, int width, int height);
// Writes a CV_8UC1 / CV_8UC3 (RGB order) or CV_32F image through OpenImageIO, atomically.
void WriteMat(const cv::Mat& image, const std::string& path);

}  // namespace campelo
