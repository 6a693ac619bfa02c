#include "render/scene/mesh_weld.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <bit>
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

// A cell as one sortable 64-bit key: equal cells, equal keys. Distinct cells may share a key
// (a hash collision); the distance test then tells their vertices apart, at some cost in time.
uint64_t KeyOf(const Cell& c) {
  uint64_t h = 0x9e3779b97f4a7c15ull;
  for (int64_t v : c) {
    h ^= uint64_t(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    h *= 0xff51afd7ed558ccdull;
  }
  return h ^ (h >> 33);
}

}  // namespace

// A sorted array of 16-byte (cell key, vertex) pairs, each key's run found through a flat
// open-addressing table: no per-bucket allocation for 17M keys, unlike a node-based hash map. The
// search is in two passes: in parallel, which vertices have any earlier vertex within reach (scans:
// none or few); then, in order, only those choose their keeper, exactly as one ordered pass would.
WeldResult WeldVertices(Mesh* mesh, float tolerance) {
  WeldResult result;
  const size_t n = mesh->positions.size();
  if (n == 0) return result;
  const std::vector<glm::vec3>& p = mesh->positions;
  // Cells sixteen tolerances wide: a vertex's partners lie in its own cell (found beside it in
  // the sorted array), or across a face, edge or corner it is within `tolerance` of (0.4 other
  // cells to look up on average, where cells one tolerance wide needed 7).
  const double cell = tolerance > 0 ? 16.0 * double(tolerance) : 0.0;
  std::vector<uint32_t> keep(n);
  std::iota(keep.begin(), keep.end(), 0u);
  if (cell > 0) {
    using Entry = std::pair<uint64_t, uint32_t>;
    std::vector<Entry> cells(n);
    tbb::parallel_for(size_t(0), n, [&](size_t i) {
      cells[i] = {KeyOf(CellOf(p[i], cell)), uint32_t(i)};
    });
    tbb::parallel_sort(cells.begin(), cells.end());
    // Each key's run of entries, found by open addressing on the run's first entry (4 bytes a
    // slot: the key is read from the entry; a 19-step binary search per neighbour cell cost more
    // than the rest of the load).
    constexpr uint32_t kEmpty = 0xffffffffu;
    size_t runs = 0;
    for (size_t k = 0; k < n; ++k) runs += k == 0 || cells[k].first != cells[k - 1].first;
    const size_t capacity = std::bit_ceil(runs + runs / 2 + 1);
    std::vector<uint32_t> table(capacity, kEmpty);
    for (size_t k = 0; k < n; ++k) {
      if (k > 0 && cells[k].first == cells[k - 1].first) continue;
      size_t slot = cells[k].first & (capacity - 1);
      while (table[slot] != kEmpty) slot = (slot + 1) & (capacity - 1);
      table[slot] = uint32_t(k);
    }
    // The first entry of the key's run, or n when no vertex has that key.
    auto run_of = [&](uint64_t key) -> size_t {
      for (size_t slot = key & (capacity - 1);; slot = (slot + 1) & (capacity - 1)) {
        if (table[slot] == kEmpty) return n;
        if (cells[table[slot]].first == key) return table[slot];
      }
    };
    const double tol2 = double(tolerance) * tolerance;
    std::vector<uint32_t> sorted_at(n);  // where each vertex lies in `cells`
    tbb::parallel_for(size_t(0), n, [&](size_t k) { sorted_at[cells[k].second] = uint32_t(k); });
    // Calls visit(j) for every earlier vertex j < i within reach of p[i]: in its own cell (the
    // entries just before it, sorted by vertex within a key), then in the cells across the faces,
    // edges and corners it is near. Stops when visit returns false.
    auto neighbours = [&](uint32_t i, auto&& visit) {
      auto near = [&](uint32_t j) {
        const glm::dvec3 d = glm::dvec3(p[i]) - glm::dvec3(p[j]);
        return glm::dot(d, d) <= tol2;
      };
      const uint64_t own = cells[sorted_at[i]].first;
      for (uint32_t k = sorted_at[i]; k > 0 && cells[k - 1].first == own;)
        if (const uint32_t j = cells[--k].second; near(j) && !visit(j)) return;
      const Cell c = CellOf(p[i], cell);
      int64_t step[3];  // toward the nearer face of the cell on each axis; 0 when out of reach
      for (int k = 0; k < 3; ++k) {
        const double at = double(p[i][k]) - double(c[k]) * cell;  // in [0, cell)
        step[k] = at < tolerance ? -1 : at > cell - tolerance ? 1 : 0;
      }
      for (int mask = 1; mask < 8; ++mask) {
        if (((mask & 1) && !step[0]) || ((mask & 2) && !step[1]) || ((mask & 4) && !step[2]))
          continue;
        const uint64_t key =
            KeyOf({c[0] + ((mask & 1) ? step[0] : 0), c[1] + ((mask & 2) ? step[1] : 0),
                   c[2] + ((mask & 4) ? step[2] : 0)});
        if (key == own) continue;  // a collision with its own cell's key: seen already
        for (size_t k = run_of(key); k < n && cells[k].first == key && cells[k].second < i; ++k)
          if (near(cells[k].second) && !visit(cells[k].second)) return;
      }
    };
    std::vector<uint8_t> has_earlier(n, 0);
    tbb::parallel_for(size_t(0), n, [&](size_t i) {
      neighbours(uint32_t(i), [&](uint32_t) { return has_earlier[i] = 1, false; });
    });
    // Exact copies (a scene graph instancing one cube 10^5 times puts 10^5 vertices on each
    // corner) take their first copy's keeper: the keeper a scan would find, since every vertex
    // within reach of one copy is within reach of all, without scanning the copies before it
    // (that scan made the weld quadratic in the copies: 3·10^4 of them took 6.7 s).
    std::vector<uint32_t> first_copy(n);
    {
      std::vector<uint32_t> order(n);
      std::iota(order.begin(), order.end(), 0u);
      tbb::parallel_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        return std::tie(p[a].x, p[a].y, p[a].z, a) < std::tie(p[b].x, p[b].y, p[b].z, b);
      });
      for (size_t k = 0; k < n; ++k)
        first_copy[order[k]] =
            k > 0 && p[order[k]] == p[order[k - 1]] ? first_copy[order[k - 1]] : order[k];
    }
    for (uint32_t i = 0; i < n; ++i) {
      if (!has_earlier[i]) continue;
      if (first_copy[i] != i) {
        keep[i] = keep[first_copy[i]];
        continue;
      }
      uint32_t best = i;
      neighbours(i, [&](uint32_t j) {
        if (keep[j] == j && j < best) best = j;  // merged already: its keeper is in reach too
        return true;
      });
      keep[i] = best;
    }
  } else {
    std::vector<uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0u);
    auto less = [&](uint32_t a, uint32_t b) {
      return std::tie(p[a].x, p[a].y, p[a].z, a) < std::tie(p[b].x, p[b].y, p[b].z, b);
    };
    tbb::parallel_sort(order.begin(), order.end(), less);
    for (size_t k = 1; k < n; ++k)
      if (p[order[k]] == p[order[k - 1]]) keep[order[k]] = keep[order[k - 1]];
  }
  // Compact: kept vertices in their original order.
  std::vector<uint32_t> index(n);
  std::vector<glm::vec3> positions;
  positions.reserve(n + 1);  // a spare vertex: Embree may read them in place (RayScene)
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

size_t RemoveRepeatedTriangles(Mesh* mesh) {
  std::vector<glm::uvec3>& t = mesh->triangles;
  // Each triangle turned to start at its smallest vertex: repeats become equal keys.
  auto key = [&](uint32_t i) {
    const glm::uvec3 v = t[i];
    if (v.y < v.x && v.y < v.z) return std::tuple(v.y, v.z, v.x);
    if (v.z < v.x && v.z < v.y) return std::tuple(v.z, v.x, v.y);
    return std::tuple(v.x, v.y, v.z);
  };
  std::vector<uint32_t> order(t.size());
  std::iota(order.begin(), order.end(), 0u);
  tbb::parallel_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
    return std::tuple(key(a), a) < std::tuple(key(b), b);
  });
  std::vector<uint8_t> repeat(t.size(), 0);
  size_t dropped = 0;
  for (size_t k = 1; k < order.size(); ++k)
    if (key(order[k]) == key(order[k - 1])) repeat[order[k]] = 1, ++dropped;
  if (dropped == 0) return 0;
  std::vector<glm::uvec3> kept;
  kept.reserve(t.size() - dropped);
  for (size_t i = 0; i < t.size(); ++i)
    if (!repeat[i]) kept.push_back(t[i]);
  t = std::move(kept);
  mesh->degenerate_dropped += dropped;
  mesh->InvalidateDerived();
  return dropped;
}

}  // namespace campelo
