#include "render/subdivide.h"

#include <algorithm>

namespace campelo {

Mesh SubdivideMidpoint(const Mesh& mesh) {
  const EdgeTopology& topo = mesh.Edges();
  Mesh out;
  out.positions = mesh.positions;
  out.positions.reserve(mesh.positions.size() + topo.edges.size());
  // Edges are sorted by (v0, v1): the midpoint of (a, b) is found by binary search.
  for (const MeshEdge& e : topo.edges)
    out.positions.push_back(0.5f * (mesh.positions[e.v0] + mesh.positions[e.v1]));
  const uint32_t base = uint32_t(mesh.positions.size());
  auto midpoint = [&](uint32_t a, uint32_t b) {
    if (a > b) std::swap(a, b);
    auto it = std::lower_bound(topo.edges.begin(), topo.edges.end(), std::make_pair(a, b),
                               [](const MeshEdge& e, const std::pair<uint32_t, uint32_t>& key) {
                                 return e.v0 != key.first ? e.v0 < key.first : e.v1 < key.second;
                               });
    return base + uint32_t(it - topo.edges.begin());
  };
  out.triangles.reserve(mesh.triangles.size() * 4);
  for (const glm::uvec3& t : mesh.triangles) {
    const uint32_t ab = midpoint(t.x, t.y), bc = midpoint(t.y, t.z), ca = midpoint(t.z, t.x);
    out.triangles.emplace_back(t.x, ab, ca);
    out.triangles.emplace_back(ab, t.y, bc);
    out.triangles.emplace_back(ca, bc, t.z);
    out.triangles.emplace_back(ab, bc, ca);
  }
  return out;
}

}  // namespace campelo
