#include "render/scene/subdivide.h"

#include <algorithm>

namespace campelo {

Mesh SubdivideMidpoint(const Mesh& mesh) {
  const EdgeTopology& topo = mesh.Edges();
  Mesh out;
  out.positions.reserve(mesh.positions.size() + topo.edges.size() + 1);
  out.positions = mesh.positions;
  // The midpoint of each edge, and which edge each triangle's corner starts: the first
  // triangle's is stored, the second's is the corner whose two vertices are the edge's.
  const uint32_t base = uint32_t(mesh.positions.size());
  std::vector<uint32_t> corner_edge(3 * mesh.triangles.size(), kNoFace);
  for (uint32_t e = 0; e < topo.edges.size(); ++e) {
    const MeshEdge& edge = topo.edges[e];
    const glm::uvec2 v = EdgeVertices(mesh, edge);
    out.positions.push_back(0.5f * (mesh.positions[v.x] + mesh.positions[v.y]));
    corner_edge[3 * size_t(edge.f0()) + edge.corner()] = base + e;
    if (edge.f1 != kNoFace) {
      const glm::uvec3& t = mesh.triangles[edge.f1];
      for (int c = 0; c < 3; ++c)
        if (glm::uvec2(std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3])) == v)
          corner_edge[3 * size_t(edge.f1) + c] = base + e;
    }
  }
  // A third triangle on a non-manifold edge: found by its vertices (the edges are sorted by them).
  auto midpoint = [&](uint32_t a, uint32_t b) {
    const glm::uvec2 key(std::min(a, b), std::max(a, b));
    auto it = std::lower_bound(topo.edges.begin(), topo.edges.end(), key,
                               [&](const MeshEdge& e, const glm::uvec2& k) {
                                 const glm::uvec2 v = EdgeVertices(mesh, e);
                                 return v.x != k.x ? v.x < k.x : v.y < k.y;
                               });
    return base + uint32_t(it - topo.edges.begin());
  };
  out.triangles.reserve(mesh.triangles.size() * 4);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    uint32_t m[3];
    for (int c = 0; c < 3; ++c) {
      m[c] = corner_edge[3 * f + c];
      if (m[c] == kNoFace) m[c] = midpoint(t[c], t[(c + 1) % 3]);
    }
    const uint32_t ab = m[0], bc = m[1], ca = m[2];
    out.triangles.emplace_back(t.x, ab, ca);
    out.triangles.emplace_back(ab, t.y, bc);
    out.triangles.emplace_back(ca, bc, t.z);
    out.triangles.emplace_back(ab, bc, ca);
  }
  return out;
}

}  // namespace campelo
