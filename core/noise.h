// Deterministic hashing and value noise: pure functions of integer coordinates and a seed, so
// that any tile of any size, any frame and any machine sees the same numbers. Written here (not a
// library's noise) because the renderer needs the value at one lattice point without building a
// table, and because an orbit must see the same random value for the same surface sample.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/float_to_int.h"

namespace campelo {

// A 32-bit integer mix of three words (the finaliser of MurmurHash3 over a weighted sum).
inline uint32_t HashWords(uint32_t a, uint32_t b, uint32_t c) {
  uint32_t h = a * 374761393u + b * 668265263u + c * 2246822519u + 0x9e3779b9u;
  h = (h ^ (h >> 15)) * 0x85ebca6bu;
  h = (h ^ (h >> 13)) * 0xc2b2ae35u;
  return h ^ (h >> 16);
}

// Uniform in [0, 1).
inline float HashUnit(uint32_t a, uint32_t b, uint32_t c) {
  return float(HashWords(a, b, c) >> 8) * (1.0f / 16777216.0f);
}

// Hash of a lattice point and a seed into [-1, 1] (the sheet's texture uses exactly this).
inline float LatticeHash(int x, int y, uint32_t seed) {
  uint32_t h = uint32_t(x) * 374761393u + uint32_t(y) * 668265263u + seed * 2246822519u;
  h = (h ^ (h >> 13)) * 1274126177u;
  return float(h ^ (h >> 16)) / 4294967295.0f * 2.0f - 1.0f;
}

// Smooth value noise in [-1, 1]: lattice hashes blended by smoothstep, feature size 1.
inline float ValueNoise(float x, float y, uint32_t seed) {
  const int ix = FloorToInt(x), iy = FloorToInt(y);
  const float fx = x - float(ix), fy = y - float(iy);
  const float sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const float h00 = LatticeHash(ix, iy, seed), h10 = LatticeHash(ix + 1, iy, seed);
  const float h01 = LatticeHash(ix, iy + 1, seed), h11 = LatticeHash(ix + 1, iy + 1, seed);
  const float top = h00 + sx * (h10 - h00), bottom = h01 + sx * (h11 - h01);
  return top + sy * (bottom - top);
}

inline float Smoothstep(float a, float b, float x) {
  // std::fmin(std::fmax(q, 0), 1), written as the comparisons x86-64's fmaxf and fminf make
  // (maxss / minss: NaN and -0 give +0), so that it inlines: the calls were 1% of a frame.
  const float q = (x - a) / (b - a);
  const float low = q > 0.0f ? q : 0.0f;
  const float t = low < 1.0f ? low : 1.0f;
  return t * t * (3 - 2 * t);
}

}  // namespace campelo
