#include "core/image.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "core/error.h"
#include "core/file_util.h"
#include "core/image_codec.h"
#include "core/jpeg_markers.h"
#include "core/limits.h"
#include "core/mapped_file.h"

namespace campelo {

bool IsImageExtension(const std::string& ext) {
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff" ||
         ext == ".exr";
}

namespace {

// Quantises explicitly (rounding, clamping) rather than rely on the library's conversion.
void Quantise(const float* pixels, size_t n, std::vector<unsigned char>* bytes) {
  bytes->resize(n);
  for (size_t i = 0; i < n; ++i) {
    const float v = std::isfinite(pixels[i]) ? pixels[i] : 0.0f;
    (*bytes)[i] = static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
  }
}

// Writes width × height × channels through the image codec, atomically. next_rows(y0, &rows)
// returns the pixels of the rows from y0 on (floats, row-major) and sets how many they are.
void WriteRows(const std::string& path, int width, int height, int channels,
               const std::function<const float*(int y0, int* rows)>& next_rows) {
  const std::string ext = LowerExtension(path);
  if (!IsImageExtension(ext)) {
    throw FileError(path, "unsupported image format '" + ext + "' (use .png, .jpg, .tif or .exr)");
  }
  // libjpeg ends the process on a larger side (JPEG_MAX_DIMENSION) instead of failing.
  constexpr int kJpegMaxSide = 65500;
  if ((ext == ".jpg" || ext == ".jpeg") && std::max(width, height) > kJpegMaxSide)
    throw FileError(path, "a JPEG holds at most 65,500 pixels a side; this image is " +
                              std::to_string(width) + "x" + std::to_string(height) +
                              " (write .png, .tif or .exr)");
  const ImageCodec& codec = LoadedImageCodec();
  WriteAtomically(path, [&](const std::string& temp) {
    const bool is_float = ext == ".exr";
    std::string error;
    auto out = codec.OpenForWriting(temp, {width, height, channels}, is_float, &error);
    if (!out) throw EnvironmentError(path + ": " + error);
    std::vector<unsigned char> bytes;
    for (int y0 = 0; y0 < height;) {
      int rows = 0;
      const float* pixels = next_rows(y0, &rows);
      bool ok;
      if (is_float) {
        ok = out->WriteRows(y0, y0 + rows, pixels, &error);
      } else {
        Quantise(pixels, size_t(rows) * width * channels, &bytes);
        ok = out->WriteRows(y0, y0 + rows, bytes.data(), &error);
      }
      if (!ok && out->SystemError()) throw WriteError(path, out->SystemError());
      if (!ok) throw EnvironmentError(path + ": write failed: " + error);
      y0 += rows;
    }
    if (!out->Close(&error)) {
      if (out->SystemError()) throw WriteError(path, out->SystemError());
      throw EnvironmentError(path + ": write failed: " + error);
    }
  });
}

}  // namespace

void WriteImage(const Image& image, const std::string& path) {
  WriteRows(path, image.width, image.height, image.channels, [&](int, int* rows) {
    *rows = image.height;
    return image.pixels.data();
  });
}

void WriteImageInBands(const std::string& path, int width, int height, int channels,
                       const std::function<int(int y0, Image* band)>& next_band) {
  Image band;
  WriteRows(path, width, height, channels, [&](int y0, int* rows) {
    *rows = next_band(y0, &band);
    if (*rows <= 0 || y0 + *rows > height || band.width != width || band.channels != channels ||
        band.pixels.size() < size_t(*rows) * width * channels)
      throw std::logic_error("WriteImageInBands: a band that does not fit the image");
    return band.pixels.data();
  });
}

Image ReadImage(const std::string& path) {
  CheckReadableFile(path);  // the uniform "no such file" and "is a directory" messages
  std::string error;
  auto in = LoadedImageCodec().OpenForReading(path, &error);
  if (!in) throw FileError(path, "cannot read the image: " + error);
  const ImageFileSpec& spec = in->Spec();
  // From the header, before anything is allocated: a 69-byte file may claim 20000².
  CheckImageSize(path, spec.width, spec.height);
  if (spec.channels < 1 || spec.channels > 16)
    throw FileError(path, "the image claims " + std::to_string(spec.channels) + " channels");
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(path, ec);
  const std::uintmax_t file_bytes = regular ? std::filesystem::file_size(path, ec) : 0;
  CheckImageBytes(path, spec.width, spec.height, spec.channels, ec ? 0 : file_bytes);
  if (regular) {
    const MappedFile file(path);
    if (LooksLikeJpeg(file.bytes()) && !JpegReachesItsEnd(file.bytes()))
      throw FileError(path,
                      "the JPEG stops before its end-of-image marker: the file is cut short "
                      "(its missing rows would be read as grey)");
  }
  Image image(spec.width, spec.height, spec.channels);
  if (!in->ReadFloats(image.pixels.data(), &error))
    throw FileError(path, "cannot decode the image: " + error);
  return image;
}

namespace {

// filter(from_band, to_band) over bands of rows in parallel: a band's filter reads the rows
// around it from the whole image (an OpenCV ROI keeps its parent), so the bands join seamlessly.
template <typename Filter>
void FilterInRowBands(const cv::Mat& from, cv::Mat& to, const Filter& filter) {
  constexpr int kBand = 64;
  tbb::parallel_for(0, (from.rows + kBand - 1) / kBand, [&](int band) {
    const cv::Range rows(band * kBand, std::min(from.rows, (band + 1) * kBand));
    cv::Mat band_to = to.rowRange(rows);
    filter(from.rowRange(rows), band_to);
  });
}

}  // namespace

void BoxMean(const Image& image, int size, Image* out) {
  const int w = image.width, h = image.height;
  out->Resize(w, h, 1);
  const cv::Mat src(h, w, CV_32FC1, const_cast<float*>(image.pixels.data()));
  cv::Mat dst(h, w, CV_32FC1, out->pixels.data());
  FilterInRowBands(src, dst, [&](const cv::Mat& from, cv::Mat& to) {
    cv::boxFilter(from, to, -1, cv::Size(size, size), cv::Point(-1, -1), true,
                  cv::BORDER_REPLICATE);
  });
}

int GaussianRadius(float sigma) { return std::max(1, int(std::ceil(3.0f * sigma))); }

void GaussianBlur(const Image& image, float sigma, Image* scratch, Image* out) {
  if (sigma <= 0.0f) {
    if (out != &image) *out = image;
    return;
  }
  // The kernel is cut at 3 sigma; edges are clamped (replicated). OpenCV's separable filter
  // runs vectorised and in parallel.
  const int radius = GaussianRadius(sigma);
  const cv::Mat kernel = cv::getGaussianKernel(2 * radius + 1, sigma, CV_32F);
  const int w = image.width, h = image.height, c = image.channels;
  const Image* input = &image;
  if (out == &image) {  // in place: filter from a copy
    *scratch = image;
    input = scratch;
  } else {
    out->Resize(w, h, c);
  }
  const cv::Mat src(h, w, CV_32FC(c), const_cast<float*>(input->pixels.data()));
  cv::Mat dst(h, w, CV_32FC(c), out->pixels.data());
  FilterInRowBands(src, dst, [&](const cv::Mat& from, cv::Mat& to) {
    cv::sepFilter2D(from, to, CV_32F, kernel, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  });
}

PixelRect GaussianBlurSpan(const PixelRect& window, float sigma, int width, int height) {
  PixelRect r = window.Grown(0, width, height);
  // OpenCV filters kernels of 3 and 5 taps in a path of their own whose vector body and scalar
  // tail associate the sums differently, so a pixel's value would depend on where the window's
  // rows end: for those the window spans whole rows.
  if (!r.Empty() && sigma > 0.0f && GaussianRadius(sigma) <= 2) r.x0 = 0, r.x1 = width;
  return r;
}

void GaussianBlurWindow(const Image& image, float sigma, const PixelRect& window, Image* out) {
  const int w = image.width, h = image.height, c = image.channels;
  out->Resize(w, h, c);
  const PixelRect r = GaussianBlurSpan(window, sigma, w, h);
  if (r.Empty()) return;
  const int radius = GaussianRadius(sigma);
  if (sigma <= 0.0f) {
    for (int y = r.y0; y < r.y1; ++y)
      std::copy_n(&image.pixels[(size_t(y) * w + r.x0) * c], size_t(r.x1 - r.x0) * c,
                  &out->pixels[(size_t(y) * w + r.x0) * c]);
    return;
  }
  const cv::Mat kernel = cv::getGaussianKernel(2 * radius + 1, sigma, CV_32F);
  // An OpenCV ROI keeps its parent: the filter reads the image's own pixels around the window
  // and clamps only at the image's edges, as it does for the whole image, and its per-pixel
  // arithmetic does not depend on where the window lies (test
  // Blur.AWindowIsTheWholeImageBlurThere).
  const cv::Mat src(h, w, CV_32FC(c), const_cast<float*>(image.pixels.data()));
  cv::Mat dst(h, w, CV_32FC(c), out->pixels.data());
  const cv::Rect roi(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0);
  cv::Mat dst_window = dst(roi);
  FilterInRowBands(src(roi), dst_window, [&](const cv::Mat& from, cv::Mat& to) {
    cv::sepFilter2D(from, to, CV_32F, kernel, kernel, cv::Point(-1, -1), 0, cv::BORDER_REPLICATE);
  });
}

Image GaussianBlur(const Image& image, float sigma) {
  Image scratch, out;
  GaussianBlur(image, sigma, &scratch, &out);
  return out;
}

}  // namespace campelo
