#include "core/image.h"

#include <OpenImageIO/imageio.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/file_util.h"

namespace campelo {

void WriteImage(const Image& image, const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext != ".png" && ext != ".jpg" && ext != ".jpeg" && ext != ".tif" && ext != ".tiff" &&
      ext != ".exr") {
    throw FileError(path, "unsupported image format '" + ext + "' (use .png, .jpg, .tif or .exr)");
  }
  WriteAtomically(path, [&](const std::string& temp) {
    auto out = OIIO::ImageOutput::create(temp);
    if (!out) throw FileError(path, "OpenImageIO cannot write this format: " + OIIO::geterror());
    const bool is_float = ext == ".exr";
    OIIO::ImageSpec spec(image.width, image.height, image.channels,
                         is_float ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    if (!out->open(temp, spec))
      throw FileError(path, "cannot open for writing: " + out->geterror());
    bool ok;
    if (is_float) {
      ok = out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data());
    } else {
      // Quantise explicitly (rounding, clamping) rather than rely on the library's conversion.
      std::vector<unsigned char> bytes(image.pixels.size());
      for (size_t i = 0; i < bytes.size(); ++i) {
        const float v = std::isfinite(image.pixels[i]) ? image.pixels[i] : 0.0f;
        bytes[i] = static_cast<unsigned char>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
      }
      ok = out->write_image(OIIO::TypeDesc::UINT8, bytes.data());
    }
    if (!ok || !out->close()) throw FileError(path, "write failed: " + out->geterror());
  });
}

Image ReadImage(const std::string& path) {
  ReadWholeFile(path).size();  // uniform "no such file" message
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw FileError(path, "cannot read the image: " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  Image image(spec.width, spec.height, spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.pixels.data())) {
    throw FileError(path, "cannot decode the image: " + in->geterror());
  }
  in->close();
  return image;
}

void GaussianBlur(const Image& image, float sigma, Image* scratch, Image* out) {
  if (sigma <= 0.0f) {
    *out = image;
    return;
  }
  const int radius = std::max(1, int(std::ceil(3.0f * sigma)));
  std::vector<float> kernel(2 * radius + 1);
  float sum = 0.0f;
  for (int k = -radius; k <= radius; ++k) {
    sum += kernel[k + radius] = std::exp(-0.5f * k * k / (sigma * sigma));
  }
  for (float& k : kernel) k /= sum;
  const int w = image.width, h = image.height, c = image.channels;
  scratch->Resize(w, h, c);
  out->Resize(w, h, c);
  const float* src = image.pixels.data();
  float* tmp = scratch->pixels.data();
  float* dst = out->pixels.data();
  tbb::parallel_for(0, h, [&](int y) {
    const float* row = src + size_t(y) * w * c;
    float* out_row = tmp + size_t(y) * w * c;
    for (int x = 0; x < w; ++x)
      for (int ch = 0; ch < c; ++ch) {
        float acc = 0.0f;
        for (int k = -radius; k <= radius; ++k)
          acc += kernel[k + radius] * row[std::clamp(x + k, 0, w - 1) * c + ch];
        out_row[x * c + ch] = acc;
      }
  });
  tbb::parallel_for(0, h, [&](int y) {
    float* out_row = dst + size_t(y) * w * c;
    for (int i = 0; i < w * c; ++i) out_row[i] = 0.0f;
    for (int k = -radius; k <= radius; ++k) {
      const float* row = tmp + size_t(std::clamp(y + k, 0, h - 1)) * w * c;
      const float weight = kernel[k + radius];
      for (int i = 0; i < w * c; ++i) out_row[i] += weight * row[i];
    }
  });
}

Image GaussianBlur(const Image& image, float sigma) {
  Image scratch, out;
  GaussianBlur(image, sigma, &scratch, &out);
  return out;
}

}  // namespace campelo
