#include "render/scene/mesh_builder.h"

#include <algorithm>
#include <cmath>
#include <glm/gtx/component_wise.hpp>
#include <limits>

#include "core/error.h"
#include "core/format.h"

namespace campelo {

void MeshBuilder::AddTriangle(uint32_t a, uint32_t b, uint32_t c) {
  if (a == b || b == c || a == c) {
    ++mesh_.degenerate_dropped;
    return;
  }
  mesh_.triangles.emplace_back(a, b, c);
}

void MeshBuilder::AddPolygon(const uint32_t* indices, size_t count) {
  for (size_t i = 1; i + 1 < count; ++i) AddTriangle(indices[0], indices[i], indices[i + 1]);
}

void MeshBuilder::DropUnreferencedVertices() {
  constexpr uint32_t kUnused = std::numeric_limits<uint32_t>::max();
  std::vector<uint32_t> remap(mesh_.positions.size(), kUnused);
  for (const glm::uvec3& t : mesh_.triangles) remap[t.x] = remap[t.y] = remap[t.z] = 0;
  uint32_t kept = 0;
  for (uint32_t& r : remap)
    if (r != kUnused) r = kept++;
  if (kept == mesh_.positions.size()) return;
  for (size_t i = 0; i < remap.size(); ++i)
    if (remap[i] != kUnused) mesh_.positions[remap[i]] = mesh_.positions[i];
  mesh_.unreferenced_dropped += mesh_.positions.size() - kept;
  mesh_.positions.resize(kept);
  for (glm::uvec3& t : mesh_.triangles) t = glm::uvec3(remap[t.x], remap[t.y], remap[t.z]);
}

Mesh MeshBuilder::Finish() {
  const size_t n = mesh_.positions.size();
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3& p = mesh_.positions[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw FileError(path_,
                      "vertex " + std::to_string(i) + " has a non-finite coordinate (NaN or inf)");
    }
  }
  for (size_t f = 0; f < mesh_.triangles.size(); ++f) {
    const glm::uvec3& t = mesh_.triangles[f];
    if (t.x >= n || t.y >= n || t.z >= n) {
      throw FileError(path_, "triangle " + std::to_string(f) + " refers to vertex " +
                                 std::to_string(std::max({t.x, t.y, t.z})) + " but the file has " +
                                 std::to_string(n) + " vertices");
    }
  }
  if (mesh_.triangles.empty()) throw FileError(path_, "the mesh has no triangles");
  // The renderer's working range (render/scene/mesh.h); and a shape smaller than a millionth of its
  // distance from the origin has no float precision left to be drawn with.
  const Bounds3 bounds = TriangleBounds(mesh_);
  const glm::vec3 lo = bounds.lo, hi = bounds.hi;
  const float reach = std::max(glm::compMax(glm::abs(lo)), glm::compMax(glm::abs(hi)));
  const float extent = glm::compMax(hi - lo);
  if (reach > kMaxWorldCoordinate)
    throw FileError(path_, "a coordinate of the triangles reaches " + ShortestDecimal(reach) +
                               "; coordinates must lie within ±1e9 (rescale the mesh)");
  if (!(extent > 0.0f))
    throw FileError(path_,
                    "every vertex of the triangles lies at one point: the mesh has no "
                    "extent");
  if (extent < kMinWorldExtent)
    throw FileError(path_, "the mesh is " + ShortestDecimal(extent) +
                               " across; it must be at least 1e-6 (rescale the mesh)");
  if (extent < 1e-6f * reach)
    throw FileError(path_, "the mesh is " + ShortestDecimal(extent) + " across but " +
                               ShortestDecimal(reach) +
                               " from the origin: too small to draw in float precision "
                               "(move it near the origin)");
  DropUnreferencedVertices();
  return std::move(mesh_);
}

}  // namespace campelo
