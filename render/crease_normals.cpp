#include "render/crease_normals.h"

#include <algorithm>
#include <cmath>

#include "render/mesh.h"

namespace campelo {

CreaseNormals::CreaseNormals(const Mesh& mesh, float crease_angle_deg)
    : vertex_normals_(mesh.VertexNormals()), crease_angle_deg_(crease_angle_deg) {
  const size_t nv = mesh.positions.size(), nf = mesh.triangles.size();
  const std::vector<glm::vec3>& fn = mesh.FaceNormals();
  const float cos_crease = std::cos(glm::radians(std::clamp(crease_angle_deg, 0.0f, 180.0f)));
  // Faces around each vertex (compressed rows).
  std::vector<uint32_t> start(nv + 1, 0);
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++start[t[k] + 1];
  for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> faces(start[nv]), fill(start.begin(), start.end() - 1);
  for (uint32_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) faces[fill[mesh.triangles[f][k]]++] = f;

  auto is_zero = [&](uint32_t f) { return fn[f] == glm::vec3(0.0f); };
  crease_vertex_.assign(nv, false);
  for (size_t v = 0; v < nv; ++v) {
    bool crease = false;
    for (uint32_t a = start[v]; a < start[v + 1] && !crease; ++a)
      for (uint32_t b = a + 1; b < start[v + 1] && !crease; ++b)
        crease = !is_zero(faces[a]) && !is_zero(faces[b]) &&
                 glm::dot(fn[faces[a]], fn[faces[b]]) < cos_crease;
    if (crease) crease_vertex_[v] = true, ++crease_vertex_count_;
  }
  if (crease_vertex_count_ == 0) return;
  for (uint32_t f = 0; f < nf; ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    if (crease_vertex_[t.x] || crease_vertex_[t.y] || crease_vertex_[t.z])
      crease_faces_.push_back(f);
  }
  const std::vector<glm::vec3>& vertex_normals = vertex_normals_;
  corner_normals_.resize(crease_faces_.size() * 3);
  for (size_t i = 0; i < crease_faces_.size(); ++i) {
    const uint32_t f = crease_faces_[i];
    for (int k = 0; k < 3; ++k) {
      const uint32_t v = mesh.triangles[f][k];
      if (!crease_vertex_[v] || is_zero(f)) {
        corner_normals_[3 * i + k] = vertex_normals[v];
        continue;
      }
      glm::vec3 sum(0.0f);
      for (uint32_t a = start[v]; a < start[v + 1]; ++a) {
        const uint32_t g = faces[a];
        if (glm::dot(fn[f], fn[g]) < cos_crease) continue;
        const glm::uvec3& u = mesh.triangles[g];
        // The unnormalised cross product weights each face by its area.
        sum += glm::cross(mesh.positions[u.y] - mesh.positions[u.x],
                          mesh.positions[u.z] - mesh.positions[u.x]);
      }
      const float len = glm::length(sum);
      corner_normals_[3 * i + k] = len > 0.0f ? sum / len : fn[f];
    }
  }
}

glm::vec3 CreaseNormals::Corner(const glm::uvec3& triangle, uint32_t face, int k) const {
  const uint32_t v = triangle[k];
  if (!crease_vertex_[v]) return vertex_normals_[v];
  const auto it = std::lower_bound(crease_faces_.begin(), crease_faces_.end(), face);
  return corner_normals_[size_t(it - crease_faces_.begin()) * 3 + size_t(k)];
}

}  // namespace campelo
