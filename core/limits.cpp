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

}  // namespace campelo
