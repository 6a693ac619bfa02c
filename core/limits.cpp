#include "core/limits.h"

#include "core/error.h"
#include "core/format.h"

namespace campelo {
namespace {
Limits& Mutable() {
  static Limits limits;
  return limits;
}
}  // namespace

const Limits& CurrentLimits() { return Mutable(); }
void SetLimits(const Limits& limits) { Mutable() = limits; }

void CheckImageSize(const std::string& source, long long width, long long height) {
  if (width <= 0 || height <= 0)
    throw FileError(source, "the image claims a size of " + std::to_string(width) + "x" +
                                std::to_string(height));
  const double mpx = double(width) * double(height) / 1e6;
  if (mpx > CurrentLimits().max_image_mpx)
    throw FileError(source, "the image claims " + std::to_string(width) + "x" +
                                std::to_string(height) + " = " + FormatFixed(mpx, 1) +
                                " Mpx, more than the limit of " +
                                FormatFixed(CurrentLimits().max_image_mpx, 1) +
                                " Mpx (raise it with --max-image-mpx)");
}

void CheckImageBytes(const std::string& source, long long width, long long height, int channels,
                     unsigned long long file_bytes) {
  const double pixels = double(width) * double(height), values = pixels * channels;
  const double limit = CurrentLimits().max_image_mpx * 1e6 * 4;  // RGBA at the pixel limit
  if (values > limit)
    throw FileError(source, "the image claims " + std::to_string(width) + "x" +
                                std::to_string(height) + " with " + std::to_string(channels) +
                                " channels = " + FormatFixed(values * 4 / 1e9, 1) +
                                " GB as floats, more than the limit of " +
                                FormatFixed(limit * 4 / 1e9, 1) +
                                " GB (the pixel limit in RGBA; raise it with --max-image-mpx)");
  if (file_bytes > 0 && values > 4096.0 * double(file_bytes))
    throw FileError(source, "the header claims " + std::to_string(width) + "x" +
                                std::to_string(height) + "x" + std::to_string(channels) +
                                " values but the file holds " + std::to_string(file_bytes) +
                                " bytes, more than any compression packs into it: the file is "
                                "cut short or its header is wrong");
}

void CheckTriangleCount(const std::string& source, double triangles) {
  if (triangles > CurrentLimits().max_mesh_mtri * 1e6)
    throw FileError(source, "the mesh would hold " + FormatFixed(triangles / 1e6, 1) +
                                " million triangles, more than the limit of " +
                                FormatFixed(CurrentLimits().max_mesh_mtri, 1) +
                                " million (raise it with --max-mesh-mtri)");
}

}  // namespace campelo
