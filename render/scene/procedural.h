// Analytic meshes for the built-in default scene and for known-answer tests.
#pragma once

#include "render/scene/mesh.h"

namespace campelo {

// Axis-aligned box, 8 vertices, 12 outward-facing triangles.
Mesh MakeBox(const glm::vec3& lo, const glm::vec3& hi);
// UV sphere with `rings` latitude bands and `segments` longitude bands, outward facing.
Mesh MakeSphere(const glm::vec3& center, float radius, int rings, int segments);
// Open square in the plane y = height, facing +y, split into n×n cells (it has border edges).
Mesh MakeGroundSquare(float height, float half_size, int cells);

}  // namespace campelo
