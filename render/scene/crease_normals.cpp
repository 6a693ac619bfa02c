#include "render/scene/crease_normals.h"

#include <algorithm>
#include <cmath>

#include "render/scene/mesh.h"

namespace campelo {

CreaseNormals::CreaseNormals(const Mesh& mesh, float crease_angle_deg)
    : vertex_normals_(mesh.VertexNormals()), crease_angle_deg_(crease_angle_deg) {
  const size_t nv = mesh.positions.size(), nf = mesh.triangles.size();
  const std::vector<glm::vec3>& fn = mesh.FaceNormals();
  const float cos_crease = std::cos(glm::radians(std::clamp(crease_angle_deg, 0.0f, 180.0f)));
  auto is_zero = [&](uint32_t f) { return fn[f] == glm::vec3(0.0f); };
  // A vertex whose faces all lie within half the crease angle of its normal has no two faces
  // further apart than the crease angle (the triangle inequality on the sphere): only the
  // others, few on a scan, need their faces listed and compared pair by pair. A list of every
  // vertex's faces was 12 B per triangle for a few crease vertices.
  const std::vector<glm::vec3>& vertex_normals = vertex_normals_;
  std::vector<float> closest(nv, 1.0f);  // the lowest cos between a face and the vertex normal
  for (uint32_t f = 0; f < nf; ++f) {
    if (is_zero(f)) continue;
    const glm::uvec3& t = mesh.triangles[f];
    for (int k = 0; k < 3; ++k)
      closest[t[k]] = std::min(closest[t[k]], glm::dot(fn[f], vertex_normals[t[k]]));
  }
  const float half_crease = 0.5f * glm::radians(std::clamp(crease_angle_deg, 0.0f, 180.0f));
  const float margin = 1e-3f;  // radians: rounding must not hide a crease
  crease_vertex_.assign(nv, false);
  for (size_t v = 0; v < nv; ++v)
    crease_vertex_[v] = std::acos(std::clamp(closest[v], -1.0f, 1.0f)) > half_crease - margin;
  closest = std::vector<float>();
  // The candidates' faces, grouped by vertex.
  struct VertexFace {
    uint32_t vertex, face;
    bool operator<(const VertexFace& o) const {
      return vertex != o.vertex ? vertex < o.vertex : face < o.face;
    }
  };
  std::vector<VertexFace> around;
  for (uint32_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (crease_vertex_[mesh.triangles[f][k]]) around.push_back({mesh.triangles[f][k], f});
  std::sort(around.begin(), around.end());
  for (size_t a = 0; a < around.size();) {
    size_t b = a;
    while (b < around.size() && around[b].vertex == around[a].vertex) ++b;
    bool crease = false;
    for (size_t i = a; i < b && !crease; ++i)
      for (size_t j = i + 1; j < b && !crease; ++j)
        crease = !is_zero(around[i].face) && !is_zero(around[j].face) &&
                 glm::dot(fn[around[i].face], fn[around[j].face]) < cos_crease;
    crease_vertex_[around[a].vertex] = crease;
    crease_vertex_count_ += crease;
    a = b;
  }
  if (crease_vertex_count_ == 0) return;
  for (uint32_t f = 0; f < nf; ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    if (crease_vertex_[t.x] || crease_vertex_[t.y] || crease_vertex_[t.z])
      crease_faces_.push_back(f);
  }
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
      auto it = std::lower_bound(around.begin(), around.end(), VertexFace{v, 0});
      for (; it != around.end() && it->vertex == v; ++it) {
        const uint32_t g = it->face;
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
