#include "calibrate/scan_image.h"

#include "core/color.h"
#include "core/error.h"
#include "core/image.h"

namespace campelo {

Scan LoadScan(const std::string& path) { return ScanFromImage(ReadImage(path), path); }

Scan ScanFromImage(const Image& image, const std::string& path) {
  if (image.width < 2 || image.height < 2) throw FileError(path, "the image is empty");
  Scan scan;
  scan.path = path;
  scan.rgb.create(image.height, image.width, CV_32FC3);
  scan.brightness.create(image.height, image.width, CV_32FC1);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 c = image.Rgb(x, y);
      scan.rgb.at<cv::Vec3f>(y, x) = cv::Vec3f(c.r, c.g, c.b);
      scan.brightness.at<float>(y, x) = Luma(c);
    }
  }
  return scan;
}

cv::Mat LoadMask(const std::string& path, int width, int height) {
  const Image image = ReadImage(path);
  if (image.width != width || image.height != height) {
    throw FileError(path, "mask is " + std::to_string(image.width) + "x" +
                              std::to_string(image.height) + " but the scan is " +
                              std::to_string(width) + "x" + std::to_string(height));
  }
  cv::Mat mask(height, width, CV_8UC1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const glm::vec3 c = image.Rgb(x, y);
      mask.at<uchar>(y, x) = (Luma(c)) > 0.5f ? 255 : 0;
    }
  return mask;
}

}  // namespace campelo
