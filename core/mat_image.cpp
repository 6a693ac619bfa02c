#include "core/mat_image.h"

#include "core/color.h"

namespace campelo {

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

cv::Mat LumaOf(const cv::Mat& rgb) {
  cv::Mat luma;
  cv::transform(rgb, luma, cv::Matx13f(kLumaRed, kLumaGreen, kLumaBlue));
  return luma;
}

std::vector<float> MaskedValues(const cv::Mat& image, const cv::Mat& mask) {
  std::vector<float> v;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      if (mask.at<uchar>(y, x)) v.push_back(image.at<float>(y, x));
  return v;
}

cv::Mat ToMat(const Image& image) {
  cv::Mat m(image.height, image.width, CV_32FC(image.channels));
  std::copy(image.pixels.begin(), image.pixels.end(), m.ptr<float>(0));
  return m;
}

}  // namespace campelo
