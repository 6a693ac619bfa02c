#include "render/mesh_weld.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <tuple>

namespace campelo {
namespace {

using Cell = std::array<int64_t, 3>;

Cell CellOf(const glm::vec3& p, double cell_size) {
  // Clamped: a stray vertex far outside the mesh (unreferenced, up to 3e38) must not overflow.
  auto index = [&](float v) {
    return int64_t(std::clamp(std::floor(double(v) / cell_size), -4e18, 4e18));
  };
  return {index(p.x), index(p.y), index(p.z)};
}

}  // namespace

// A spatial hash would do the same; a sorted array of cells needs no hashing of 17M keys and
// no per-bucket allocation, and finds a cell's vertices by binary search.
WeldResult WeldVertices(Mesh* mesh, float tolerance) {
  WeldResult result;
  const size_t n = mesh->positions.size();
  if (n == 0) return result;
  const std::vector<glm::vec3>& p = mesh->positions;
  // Cells at least `tolerance` wide: two vertices within it lie in the same or adjacent cells.
  const double cell = tolerance > 0 ? double(tolerance) : 0.0;
  std::vector<uint32_t> keep(n);
  std::iota(keep.begin(), keep.end(), 0u);
  if (cell > 0) {
    std::vector<std::pair<Cell, uint32_t>> cells(n);
    for (uint32_t i = 0; i < n; ++i) cells[i] = {CellOf(p[i], cell), i};
    std::sort(cells.begin(), cells.end());
    const double tol2 = double(tolerance) * tolerance;
    for (uint32_t i = 0; i < n; ++i) {
      const Cell c = CellOf(p[i], cell);
      uint32_t best = i;
      // The neighbouring cells toward which the point lies (2×2×2 of them).
      int64_t step[3];
      for (int k = 0; k < 3; ++k) {
        const double f = p[i][k] / cell - std::floor(p[i][k] / cell);
        step[k] = f < 0.5 ? -1 : 1;
      }
      for (int mask = 0; mask < 8; ++mask) {
        const Cell q = {c[0] + ((mask & 1) ? step[0] : 0), c[1] + ((mask & 2) ? step[1] : 0),
                        c[2] + ((mask & 4) ? step[2] : 0)};
        auto it = std::lower_bound(cells.begin(), cells.end(), std::pair<Cell, uint32_t>{q, 0});
        for (; it != cells.end() && it->first == q && it->second < best; ++it) {
          const uint32_t j = it->second;
          if (keep[j] != j) continue;  // merged already: its keeper is in reach too
          const glm::dvec3 d = glm::dvec3(p[i]) - glm::dvec3(p[j]);
          if (glm::dot(d, d) <= tol2) best = j;
        }
      }
      keep[i] = best;
    }
  } else {
    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    auto less = [&](uint32_t a, uint32_t b) {
      return std::tie(p[a].x, p[a].y, p[a].z, a) < std::tie(p[b].x, p[b].y, p[b].z, b);
    };
    std::sort(order.begin(), order.end(), less);
    for (size_t k = 1; k < n; ++k)
      if (p[order[k]] == p[order[k - 1]]) keep[order[k]] = keep[order[k - 1]];
  }
  // Compact: kept vertices in their original order.
  std::vector<uint32_t> index(n);
  std::vector<glm::vec3> positions;
  positions.reserve(n);
  for (uint32_t i = 0; i < n; ++i) {
    if (keep[i] == i) {
      index[i] = uint32_t(positions.size());
      positions.push_back(p[i]);
    } else {
      ++result.merged_vertices;
    }
  }
  if (result.merged_vertices == 0) return result;
  for (uint32_t i = 0; i < n; ++i) index[i] = index[keep[i]];
  std::vector<glm::uvec3> triangles;
  triangles.reserve(mesh->triangles.size());
  for (const glm::uvec3& t : mesh->triangles) {
    const glm::uvec3 w(index[t.x], index[t.y], index[t.z]);
    if (w.x == w.y || w.y == w.z || w.x == w.z) {
      ++result.collapsed_triangles;
      continue;
    }
    triangles.push_back(w);
  }
  mesh->positions = std::move(positions);
  mesh->triangles = std::move(triangles);
  mesh->degenerate_dropped += result.collapsed_triangles;
  mesh->welded_vertices += result.merged_vertices;
  mesh->InvalidateDerived();
  return result;
}

}  // namespace campelo
