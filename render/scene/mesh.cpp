#include "render/scene/mesh.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <limits>
#include <mutex>

#include "core/error.h"
#include "render/scene/crease_normals.h"

namespace campelo {

struct Mesh::Derived {
  std::once_flag face_normals_once, area_bounds_once, vertex_normals_once, edges_once, bounds_once;
  Bounds3 bounds;
  std::vector<glm::vec3> face_normals, vertex_normals;
  std::vector<float> area_bounds;  // FaceAreaBounds
  EdgeTopology edges;
  std::mutex creases_mutex;
  std::shared_ptr<const CreaseNormals> creases;
};

Mesh::Mesh() : derived_(std::make_unique<Derived>()) {}
Mesh::Mesh(const Mesh& other)
    : positions(other.positions),
      triangles(other.triangles),
      degenerate_dropped(other.degenerate_dropped),
      welded_vertices(other.welded_vertices),
      unreferenced_dropped(other.unreferenced_dropped),
      derived_(std::make_unique<Derived>()) {}
Mesh::Mesh(Mesh&& other) noexcept
    : positions(std::move(other.positions)),
      triangles(std::move(other.triangles)),
      degenerate_dropped(other.degenerate_dropped),
      welded_vertices(other.welded_vertices),
      unreferenced_dropped(other.unreferenced_dropped),
      derived_(std::move(other.derived_)) {}
Mesh& Mesh::operator=(Mesh&& other) noexcept {
  positions = std::move(other.positions), triangles = std::move(other.triangles);
  degenerate_dropped = other.degenerate_dropped, welded_vertices = other.welded_vertices;
  unreferenced_dropped = other.unreferenced_dropped;
  derived_ = std::move(other.derived_);
  return *this;
}
Mesh::~Mesh() = default;
void Mesh::InvalidateDerived() { derived_ = std::make_unique<Derived>(); }

Mesh& Mesh::operator=(const Mesh& other) {
  positions = other.positions;
  triangles = other.triangles;
  degenerate_dropped = other.degenerate_dropped;
  welded_vertices = other.welded_vertices;
  unreferenced_dropped = other.unreferenced_dropped;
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

const std::vector<float>& Mesh::FaceAreaBounds() const {
  std::call_once(derived_->area_bounds_once, [this] {
    const size_t blocks = (triangles.size() + kAreaBlock - 1) / kAreaBlock;
    std::vector<float>& bounds = derived_->area_bounds;
    bounds.assign(blocks, 0.0f);
    tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
      const size_t end = std::min(triangles.size(), (b + 1) * kAreaBlock);
      for (size_t f = b * kAreaBlock; f < end; ++f) bounds[b] = std::max(bounds[b], FaceArea(f));
    });
  });
  return derived_->area_bounds;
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

// Edges grouped by their lower vertex (a counting sort, CSR): each vertex's few (upper vertex,
// face) pairs sorted in place. It needs 8 bytes per half-edge and one offset per vertex, where a
// global sort of (edge key, face) records took 16 bytes per half-edge — 800 MB at 17M triangles.
const EdgeTopology& Mesh::Edges() const {
  std::call_once(derived_->edges_once, [this] {
    const size_t nv = positions.size(), nt = triangles.size();
    if (nt > kMaxEdgeTriangles)
      throw InputError("a mesh of " + std::to_string(nt) + " triangles is more than the " +
                       std::to_string(kMaxEdgeTriangles) + " whose edges can be found");
    struct Upper {
      uint32_t vertex, face_corner;  // as MeshEdge::face_corner
      bool operator<(const Upper& o) const {
        return vertex != o.vertex
                   ? vertex < o.vertex
                   : (face_corner & MeshEdge::kFaceMask) < (o.face_corner & MeshEdge::kFaceMask);
      }
    };
    std::vector<uint32_t> start(nv + 1, 0);
    for (const glm::uvec3& t : triangles)
      for (int i = 0; i < 3; ++i) ++start[std::min(t[i], t[(i + 1) % 3]) + 1];
    for (size_t v = 0; v < nv; ++v) start[v + 1] += start[v];
    std::vector<Upper> uppers(3 * nt);
    {
      std::vector<uint32_t> fill(start.begin(), start.end() - 1);
      for (uint32_t f = 0; f < nt; ++f) {
        const glm::uvec3& t = triangles[f];
        for (int i = 0; i < 3; ++i) {
          const uint32_t a = t[i], b = t[(i + 1) % 3];
          uppers[fill[std::min(a, b)]++] = {std::max(a, b),
                                            f | (uint32_t(i) << MeshEdge::kFaceBits)};
        }
      }
    }
    tbb::parallel_for(size_t(0), nv, [&](size_t v) {
      std::sort(uppers.begin() + start[v], uppers.begin() + start[v + 1]);
    });
    // Each run of one upper vertex within a lower vertex's list is one edge.
    auto for_each_edge = [&](auto&& visit) {
      for (uint32_t v = 0; v < nv; ++v) {
        for (uint32_t i = start[v]; i < start[v + 1];) {
          uint32_t j = i;
          while (j < start[v + 1] && uppers[j].vertex == uppers[i].vertex) ++j;
          visit(v, i, j);
          i = j;
        }
      }
    };
    size_t count = 0;
    for_each_edge([&](uint32_t, uint32_t, uint32_t) { ++count; });
    EdgeTopology& topo = derived_->edges;
    topo.edges.reserve(count);
    for_each_edge([&](uint32_t, uint32_t i, uint32_t j) {
      MeshEdge e;
      e.face_corner = uppers[i].face_corner;
      if (j - i >= 2) e.f1 = uppers[i + 1].face_corner & MeshEdge::kFaceMask;
      topo.border_edges += (j - i) == 1;
      topo.non_manifold_edges += (j - i) > 2;
      topo.edges.push_back(e);
    });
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
