// Helpers over the public mesh (include/campelo/mesh.h): an edge's vertices, the bounds of the
// vertices in use, and appending meshes.
#pragma once

#include <campelo/mesh.h>

#include <glm/glm.hpp>

namespace campelo {

// An edge's vertex indices, the lower first.
inline glm::uvec2 EdgeVertices(const Mesh& mesh, const MeshEdge& edge) {
  const glm::uvec3& t = mesh.triangles[edge.f0()];
  const int c = edge.corner();
  const uint32_t a = t[c], b = t[(c + 1) % 3];
  return a < b ? glm::uvec2(a, b) : glm::uvec2(b, a);
}

// The bounds of the vertices the triangles use (an unreferenced vertex does not count).
Bounds3 TriangleBounds(const Mesh& mesh);

// Appends `other` to `mesh` (used to build analytic test scenes).
void AppendMesh(Mesh& mesh, const Mesh& other);

}  // namespace campelo
