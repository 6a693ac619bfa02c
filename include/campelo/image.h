// campelo's public tier: float images (row-major, origin top-left, interleaved channels) and
// their file I/O. Values are encoded brightness 0..1 unless a pass says otherwise (depth: view
// depth in world units).
#pragma once

#include <algorithm>
#include <glm/glm.hpp>
#include <string>
#include <vector>

namespace campelo {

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

// Writes through OpenImageIO (format from the extension: png, jpg, tif, exr), atomically.
// 8-bit formats are quantised from [0, 1]; EXR keeps float values. Throws InputError.
void WriteImage(const Image& image, const std::string& path);
// Reads a PNG, JPEG, TIFF or EXR file as float values in [0, 1] (EXR as stored). Throws
// InputError naming the file.
Image ReadImage(const std::string& path);

}  // namespace campelo
