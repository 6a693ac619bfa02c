// Float images (row-major, origin top-left, interleaved channels) and their OpenImageIO I/O.
// Values are encoded brightness 0..1 unless a pass says otherwise (depth.exr: view depth).
#pragma once

#include <algorithm>
#include <functional>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace campelo {

// A rectangle of pixels, [x0, x1) × [y0, y1); empty when either side is not positive.
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;

  bool Empty() const { return x1 <= x0 || y1 <= y0; }
  // Grown by margin pixels on every side, then clipped to a width × height image.
  PixelRect Grown(int margin, int width, int height) const {
    if (Empty()) return {};
    return {std::max(0, x0 - margin), std::max(0, y0 - margin), std::min(width, x1 + margin),
            std::min(height, y1 + margin)};
  }
  // Row y's columns within the rect, [*begin, *end); both `width` (an empty span at the row's
  // end) for a row outside it, so that [0, *begin) and [*end, width) are the row's rest.
  void RowSpan(int y, int width, int* begin, int* end) const {
    const bool inside = y >= y0 && y < y1;
    *begin = inside ? x0 : width, *end = inside ? x1 : width;
  }
  bool operator==(const PixelRect&) const = default;
};

// The bilinear blend of `count` channels from the four corners' values (p00 at the low corner,
// p10 one step in x, p01 one in y), tx and ty the weights of the far corners, into out.
inline void BilinearBlend(const float* p00, const float* p10, const float* p01, const float* p11,
                          float tx, float ty, int count, float* out) {
  for (int c = 0; c < count; ++c)
    out[c] = (1 - ty) * ((1 - tx) * p00[c] + tx * p10[c]) + ty * ((1 - tx) * p01[c] + tx * p11[c]);
}

struct Image {
  int width = 0, height = 0, channels = 1;
  std::vector<float> pixels;

  Image() = default;
  Image(int w, int h, int c, float fill = 0.0f)
      : width(w), height(h), channels(c), pixels(size_t(w) * h * c, fill) {}
  // Resizes without giving back capacity (frames reuse their buffers) and fills.
  void Reset(int w, int h, int c, float fill) {
    width = w, height = h, channels = c;
    pixels.assign(size_t(w) * h * c, fill);
  }
  // Resizes without filling: for stages that write every pixel.
  // Keeps the buffer when it is large enough; grows it to exactly the new size otherwise (a
  // vector grown by doubling kept a 4-channel buffer for 3 channels at every frame size).
  void Resize(int w, int h, int c) {
    width = w, height = h, channels = c;
    const size_t n = size_t(w) * h * c;
    if (n > pixels.capacity()) pixels.reserve(n);
    pixels.resize(n);
  }
  float& At(int x, int y, int c = 0) { return pixels[(size_t(y) * width + x) * channels + c]; }
  float At(int x, int y, int c = 0) const { return pixels[(size_t(y) * width + x) * channels + c]; }
  // Channel c at (x, y) in pixel-index coordinates (pixel i's value at x = i), interpolated
  // bilinearly and clamped to the edge pixels.
  float Bilinear(float x, float y, int c = 0) const {
    float value;
    BilinearChannels(x, y, c, 1, &value);
    return value;
  }
  // Bilinear(x, y, c) for channels first .. first + count - 1 into out[c - first], the weights
  // found once.
  void BilinearChannels(float x, float y, int first, int count, float* out) const {
    x = std::clamp(x, 0.0f, float(width - 1)), y = std::clamp(y, 0.0f, float(height - 1));
    const int x0 = int(x), y0 = int(y), x1 = std::min(x0 + 1, width - 1),
              y1 = std::min(y0 + 1, height - 1);
    const float tx = x - x0, ty = y - y0;
    const float* p00 = &pixels[(size_t(y0) * width + x0) * channels + first];
    const float* p10 = &pixels[(size_t(y0) * width + x1) * channels + first];
    const float* p01 = &pixels[(size_t(y1) * width + x0) * channels + first];
    const float* p11 = &pixels[(size_t(y1) * width + x1) * channels + first];
    BilinearBlend(p00, p10, p01, p11, tx, ty, count, out);
  }
  glm::vec3 Rgb(int x, int y) const {
    const float* p = &pixels[(size_t(y) * width + x) * channels];
    return channels >= 3 ? glm::vec3(p[0], p[1], p[2]) : glm::vec3(p[0]);
  }
  void SetRgb(int x, int y, const glm::vec3& c) {
    float* p = &pixels[(size_t(y) * width + x) * channels];
    p[0] = c.r, p[1] = c.g, p[2] = c.b;
  }
};

// True for the extensions WriteImage writes (lower case, with the dot: LowerExtension).
bool IsImageExtension(const std::string& ext);

// Writes through OpenImageIO (format from the extension: png, jpg, tif, exr), atomically.
// 8-bit formats are quantised from [0, 1]; EXR keeps float values. Throws InputError.
void WriteImage(const Image& image, const std::string& path);
// The same for an image made a band of rows at a time (a tiled sheet too large to hold whole):
// next_band(y0, band) fills `band` (width wide, any channel count equal to `channels`) with the
// rows from y0 on, and returns their count (> 0); it is called until height rows are written.
// The file appears only when complete.
void WriteImageInBands(const std::string& path, int width, int height, int channels,
                       const std::function<int(int y0, Image* band)>& next_band);
Image ReadImage(const std::string& path);

// Separable Gaussian blur of every channel, edges clamped, its kernel cut at GaussianRadius
// pixels. scratch: reused between calls.
void GaussianBlur(const Image& image, float sigma, Image* scratch, Image* out);
Image GaussianBlur(const Image& image, float sigma);
int GaussianRadius(float sigma);
// GaussianBlur's pixels in GaussianBlurSpan(window) only, bit for bit: the window, or its whole
// rows for kernels of 5 taps or fewer. They read the image up to GaussianRadius(sigma) around
// the span (clamped at the image's edges), and nothing else. out (not image) is sized as image;
// its pixels outside the span are left as they were.
void GaussianBlurWindow(const Image& image, float sigma, const PixelRect& window, Image* out);
PixelRect GaussianBlurSpan(const PixelRect& window, float sigma, int width, int height);
// The mean over a size × size window (size odd) of a one-channel image, edges clamped; out must
// not be image.
void BoxMean(const Image& image, int size, Image* out);

}  // namespace campelo
