// Shared by the mesh readers: polygon triangulation, degenerate dropping and the final
// validation every loaded mesh goes through (finite coordinates, indices in range, ≥ 1 triangle).
#pragma once

#include <string>

#include "render/scene/mesh.h"

namespace campelo {

class MeshBuilder {
 public:
  explicit MeshBuilder(std::string path) : path_(std::move(path)) {}

  void AddVertex(const glm::vec3& p) { mesh_.positions.push_back(p); }
  // n more vertices, to be written through the pointer before the next call (bulk readers).
  glm::vec3* AppendVertices(size_t n) {
    const size_t at = mesh_.positions.size();
    // One spare vertex of capacity: Embree may then read the positions in place (RayScene).
    if (mesh_.positions.capacity() < at + n + 1) mesh_.positions.reserve(at + n + 1);
    mesh_.positions.resize(at + n);
    return mesh_.positions.data() + at;
  }
  // Room for n more triangles: the reader's arrays grow once, not by doubling.
  void ReserveTriangles(size_t n) { mesh_.triangles.reserve(mesh_.triangles.size() + n); }
  // Fan-triangulates a convex polygon; triangles that repeat a vertex are dropped and counted.
  void AddPolygon(const uint32_t* indices, size_t count);
  void AddTriangle(uint32_t a, uint32_t b, uint32_t c);
  size_t VertexCount() const { return mesh_.positions.size(); }

  // Validates and hands over the mesh, without the vertices no triangle uses (counted in
  // Mesh::unreferenced_dropped); throws InputError naming the file.
  Mesh Finish();

 private:
  void DropUnreferencedVertices();
  std::string path_;
  Mesh mesh_;
};

}  // namespace campelo
