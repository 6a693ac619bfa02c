// Brightness as the whole toolkit measures it: Rec.601 luma of the encoded (not linear) value,
// 0 black .. 1 white — what a viewer of the scan sees, and what the paper's tones (§3.3.1,
// §3.4.1) are quoted in.
#pragma once

#include <glm/glm.hpp>

namespace campelo {

inline constexpr float kLumaRed = 0.299f, kLumaGreen = 0.587f, kLumaBlue = 0.114f;

inline float Luma(const glm::vec3& c) {
  return kLumaRed * c.r + kLumaGreen * c.g + kLumaBlue * c.b;
}
inline float Luma(float r, float g, float b) { return Luma(glm::vec3(r, g, b)); }

}  // namespace campelo
