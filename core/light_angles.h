// A light direction and the two angles a person reads off a drawing (paper §3.4.1, Figs.
// 12–13): the azimuth in the picture plane (0° = toward +x, counter-clockwise, y up) and the
// elevation out of the picture plane toward the viewer (+z). Frame: x right, y up, z toward the
// viewer — the reference camera frame of the style's light.
#pragma once

#include <glm/glm.hpp>

namespace campelo {

struct LightAngles {
  double azimuth_deg = 0;    // [0, 360)
  double elevation_deg = 0;  // [-90, 90]
};

// Unit direction toward the light.
glm::dvec3 LightDirectionFromAngles(double azimuth_deg, double elevation_deg);
// The inverse; a direction along ±z has azimuth 0.
LightAngles LightAnglesFromDirection(const glm::dvec3& direction);

}  // namespace campelo
