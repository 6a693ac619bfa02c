// Float images (include/campelo/image.h) and what the stages do with them: pixel rectangles,
// banded writes, blurs and box means. The codec is OpenImageIO, loaded as a module.
#pragma once

#include <campelo/image.h>

#include <algorithm>
#include <functional>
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

// True for the extensions WriteImage writes (lower case, with the dot: LowerExtension).
bool IsImageExtension(const std::string& ext);

// WriteImage (include/campelo/image.h) for an image made a band of rows at a time (a tiled sheet
// too large to hold whole): next_band(y0, band) fills `band` (width wide, any channel count equal
// to `channels`) with the rows from y0 on, and returns their count (> 0); it is called until height
// rows are written. The file appears only when complete.
void WriteImageInBands(const std::string& path, int width, int height, int channels,
                       const std::function<int(int y0, Image* band)>& next_band);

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
