#include "calibrate/scan_image.h"

#include "render/error.h"
#include "render/image.h"

namespace campelo {

Scan LoadScan(const std::string& path) {
  const Image image = ReadImage(path);
  if (image.width < 2 || image.height < 2) throw FileError(path, "the image is empty");
  Scan scan;
  scan.path = path;
  scan.rgb.create(image.height, image.width, CV_32FC3);
  scan.brightness.create(image.height, image.width, CV_32FC1);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const glm::vec3 c = image.Rgb(x, y);
      scan.rgb.at<cv::Vec3f>(y, x) = cv::Vec3f(c.r, c.g, c.b);
      scan.brightness.at<float>(y, x) = 0.299f * c.r + 0.587f * c.g + 0.114f * c.b;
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
      mask.at<uchar>(y, x) = (0.299f * c.r + 0.587f * c.g + 0.114f * c.b) > 0.5f ? 255 : 0;
    }
  return mask;
}

void WriteMat(const cv::Mat& m, const std::string& path) {
  const int channels = m.channels();
  Image image(m.cols, m.rows, channels);
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x)
      for (int c = 0; c < channels; ++c) {
        float v;
        if (m.depth() == CV_8U)
          v = m.ptr<uchar>(y)[x * channels + c] / 255.0f;
        else
          v = m.ptr<float>(y)[x * channels + c];
        image.At(x, y, c) = v;
      }
  WriteImage(image, path);
}

}  // namespace campelo
