#include "render/mesh.h"

#include <algorithm>
#include <limits>

#include "render/crease_normals.h"

namespace campelo {

Mesh& Mesh::operator=(const Mesh& other) {
  positions = other.positions;
  triangles = other.triangles;
  degenerate_dropped = other.degenerate_dropped;
  welded_vertices = other.welded_vertices;
  InvalidateDerived();
  return *this;
}

const std::vector<glm::vec3>& Mesh::FaceNormals() const {
  std::call_once(derived_->face_normals_once, [this] {
    auto& normals = derived_->face_normals;
    normals.resize(triangles.size());
    for (size_t f = 0; f < triangles.size(); ++f) {
      const glm::uvec3& t = triangles[f];
      glm::vec3 n = glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
      float len = glm::length(n);
      normals[f] = len > 0.0f ? n / len : glm::vec3(0.0f);
    }
  });
  return derived_->face_normals;
}

const std::vector<float>& Mesh::FaceAreas() const {
  std::call_once(derived_->face_areas_once, [this] {
    auto& areas = derived_->face_areas;
    areas.resize(triangles.size());
    for (size_t f = 0; f < triangles.size(); ++f) {
      const glm::uvec3& t = triangles[f];
      areas[f] = 0.5f * glm::length(glm::cross(positions[t.y] - positions[t.x],
                                               positions[t.z] - positions[t.x]));
    }
  });
  return derived_->face_areas;
}

const std::vector<glm::vec3>& Mesh::VertexNormals() const {
  std::call_once(derived_->vertex_normals_once, [this] {
    auto& normals = derived_->vertex_normals;
    normals.assign(positions.size(), glm::vec3(0.0f));
    for (const glm::uvec3& t : triangles) {
      // The unnormalised cross product weights each face by its area.
      glm::vec3 n = glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]);
      normals[t.x] += n;
      normals[t.y] += n;
      normals[t.z] += n;
    }
    for (glm::vec3& n : normals) {
      float len = glm::length(n);
      n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    }
  });
  return derived_->vertex_normals;
}

const CreaseNormals& Mesh::Creases(float crease_angle_deg) const {
  std::lock_guard<std::mutex> lock(derived_->creases_mutex);
  if (!derived_->creases || derived_->creases->crease_angle_deg() != crease_angle_deg)
    derived_->creases = std::make_shared<CreaseNormals>(*this, crease_angle_deg);
  return *derived_->creases;
}

const EdgeTopology& Mesh::Edges() const {
  std::call_once(derived_->edges_once, [this] {
    struct HalfEdge {
      uint64_t key;
      uint32_t face;
    };
    std::vector<HalfEdge> half_edges;
    half_edges.reserve(triangles.size() * 3);
    for (uint32_t f = 0; f < triangles.size(); ++f) {
      const glm::uvec3& t = triangles[f];
      const uint32_t v[3] = {t.x, t.y, t.z};
      for (int i = 0; i < 3; ++i) {
        uint32_t a = v[i], b = v[(i + 1) % 3];
        if (a > b) std::swap(a, b);
        half_edges.push_back({(uint64_t(a) << 32) | b, f});
      }
    }
    std::sort(half_edges.begin(), half_edges.end(), [](const HalfEdge& a, const HalfEdge& b) {
      return a.key != b.key ? a.key < b.key : a.face < b.face;
    });
    EdgeTopology& topo = derived_->edges;
    topo.edges.reserve(half_edges.size() / 2 + 1);
    for (size_t i = 0; i < half_edges.size();) {
      size_t j = i;
      while (j < half_edges.size() && half_edges[j].key == half_edges[i].key) ++j;
      MeshEdge e;
      e.v0 = uint32_t(half_edges[i].key >> 32);
      e.v1 = uint32_t(half_edges[i].key & 0xffffffffu);
      e.f0 = half_edges[i].face;
      if (j - i >= 2) e.f1 = half_edges[i + 1].face;
      e.non_manifold = (j - i) > 2;
      topo.border_edges += (j - i) == 1;
      topo.non_manifold_edges += e.non_manifold;
      topo.edges.push_back(e);
      i = j;
    }
  });
  return derived_->edges;
}

Bounds3 TriangleBounds(const Mesh& mesh) {
  Bounds3 b;
  b.lo = glm::vec3(std::numeric_limits<float>::max());
  b.hi = glm::vec3(-std::numeric_limits<float>::max());
  for (const glm::uvec3& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      b.lo = glm::min(b.lo, mesh.positions[t[k]]);
      b.hi = glm::max(b.hi, mesh.positions[t[k]]);
    }
  return b;
}

const Bounds3& Mesh::Bounds() const {
  std::call_once(derived_->bounds_once, [this] {
    Bounds3& b = derived_->bounds;
    if (positions.empty()) return;
    b.lo = b.hi = positions[0];
    for (const glm::vec3& p : positions) {
      b.lo = glm::min(b.lo, p);
      b.hi = glm::max(b.hi, p);
    }
  });
  return derived_->bounds;
}

void AppendMesh(Mesh& mesh, const Mesh& other) {
  const uint32_t offset = uint32_t(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
  for (const glm::uvec3& t : other.triangles) mesh.triangles.push_back(t + glm::uvec3(offset));
  mesh.degenerate_dropped += other.degenerate_dropped;
  mesh.InvalidateDerived();
}

}  // namespace campelo
