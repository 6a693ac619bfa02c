#include "core/light_angles.h"

#include <algorithm>
#include <cmath>

namespace campelo {

glm::dvec3 LightDirectionFromAngles(double azimuth_deg, double elevation_deg) {
  const double a = glm::radians(azimuth_deg), e = glm::radians(elevation_deg);
  return {std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
}

LightAngles LightAnglesFromDirection(const glm::dvec3& direction) {
  const glm::dvec3 d = glm::normalize(direction);
  LightAngles angles;
  angles.azimuth_deg = glm::degrees(std::atan2(d.y, d.x));
  if (angles.azimuth_deg < 0) angles.azimuth_deg += 360.0;
  angles.elevation_deg = glm::degrees(std::asin(std::clamp(d.z, -1.0, 1.0)));
  return angles;
}

}  // namespace campelo
