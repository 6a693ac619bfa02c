// Float-to-integer rounding for per-pixel loops. Baseline x86-64 (SSE2) has no rounding
// instruction, so int(std::floor(v)) is a call into libm for every pixel; these give the same
// integers inline, for every v whose result fits in an int (where the libm forms are defined).
#pragma once

namespace campelo {

// int(std::floor(v)).
inline int FloorToInt(float v) {
  const int t = int(v);  // toward zero
  return t - (float(t) > v);
}

// int(std::ceil(v)).
inline int CeilToInt(float v) {
  const int t = int(v);
  return t + (float(t) < v);
}

// int(std::lround(v)): to nearest, halves away from zero. v - trunc(v) is exact in float, so
// the comparison with one half is too.
inline int RoundToInt(float v) {
  const int t = int(v);
  const float fraction = v - float(t);
  return t + (fraction >= 0.5f) - (fraction <= -0.5f);
}

}  // namespace campelo
