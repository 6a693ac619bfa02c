// hypot inline for per-pixel loops. glibc's hypotf is a call per pixel (with an overflow check
// for errno); for finite floats it is the correctly rounded sqrt(a² + b²), which double gives
// exactly: the squares of floats are exact in double, and the sum and root round once each.
#pragma once

#include <cmath>

namespace campelo {

// std::hypot(a, b) for finite a and b, bit for bit; infinite when the result overflows float.
inline float Hypot(float a, float b) {
  return float(std::sqrt(double(a) * double(a) + double(b) * double(b)));
}

}  // namespace campelo
