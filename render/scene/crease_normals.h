// Shading normals that keep hard edges hard ("auto smooth", as in Blender or 3ds Max): at a
// vertex where the faces meet at more than the crease angle (a box's corner, a CAD part's rim),
// each corner takes the area-weighted mean normal of only those faces around the vertex that lie
// within the crease angle of its own face. Everywhere else — all of a smooth scan, nearly — the
// corner takes the vertex normal, so only the crease vertices cost memory.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace campelo {

class Mesh;

class CreaseNormals {
 public:
  // crease_angle_deg in [0, 180]: faces meeting at more than this are not smoothed together.
  CreaseNormals(const Mesh& mesh, float crease_angle_deg);
  float crease_angle_deg() const { return crease_angle_deg_; }
  // The unit shading normal of corner k (0..2) of `face`, whose vertices are `triangle`. (The
  // triangle is passed rather than kept: this object lives in the mesh's derived data, which
  // moves with the mesh, and must not point back at the Mesh object itself.)
  glm::vec3 Corner(const glm::uvec3& triangle, uint32_t face, int k) const;
  // Starts loading what Corner will read for the triangle's corners (a cache hint only).
  void Prefetch(const glm::uvec3& triangle) const {
    for (int k = 0; k < 3; ++k) __builtin_prefetch(&vertex_normals_[triangle[k]]);
  }
  size_t crease_vertices() const { return crease_vertex_count_; }

 private:
  const std::vector<glm::vec3>& vertex_normals_;  // the mesh's, in the same derived data
  float crease_angle_deg_;
  std::vector<bool> crease_vertex_;  // per vertex: faces around it meet at a crease
  size_t crease_vertex_count_ = 0;
  std::vector<uint32_t> crease_faces_;     // ascending: faces with a corner at a crease vertex
  std::vector<glm::vec3> corner_normals_;  // 3 per crease face, in crease_faces_ order
};

}  // namespace campelo
