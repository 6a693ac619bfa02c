#include "render/media/hatch_patches.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/noise.h"

namespace campelo {
namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();
// A site lies within this share of its cell's side about the cell's centre: irregular cells
// that are still about the cell's size (none much smaller, none much larger).
constexpr float kJitter = 0.8f;
// The grid has at most this many cells along the model's longest side: the dense index of
// cells stays a few megabytes whatever the zoom (a patch is then at least 1/96 of the model).
constexpr float kMostCellsAcross = 96.0f;

struct Grid {
  glm::ivec3 lo{0}, dims{0};
  float cell = 1;
  glm::vec3 origin{0.0f};
  uint32_t seed = 0;
  size_t Index(const glm::ivec3& c) const {
    const glm::ivec3 r = c - lo;
    return (size_t(r.z) * size_t(dims.y) + size_t(r.y)) * size_t(dims.x) + size_t(r.x);
  }
  uint32_t Hash(const glm::ivec3& c) const {
    return HashWords(uint32_t(c.x), uint32_t(c.y), uint32_t(c.z) ^ (seed * 0x9e3779b9u));
  }
  glm::vec3 Site(const glm::ivec3& c) const {
    const uint32_t h = Hash(c);
    const glm::vec3 u(float(h & 1023u), float((h >> 10) & 1023u), float((h >> 20) & 1023u));
    return origin + (glm::vec3(c) + 0.5f + kJitter * (u * (1.0f / 1024.0f) - 0.5f)) * cell;
  }
  glm::ivec3 CellOf(const glm::vec3& p) const {
    const glm::vec3 q = glm::floor((p - origin) / cell);
    return glm::clamp(glm::ivec3(q), lo + 1, lo + dims - 2);
  }
};

}  // namespace

void BuildHatchPatches(const Mesh& mesh, float cell_world, const glm::vec3& origin, uint32_t seed,
                       HatchPatches* out) {
  out->patches.clear();
  out->face_patches.clear();
  out->seed = seed;
  out->origin = origin;
  out->face_count = mesh.triangles.size();
  const Bounds3& bounds = mesh.Bounds();
  const glm::vec3 extent = bounds.Extent();
  const float longest = std::max({extent.x, extent.y, extent.z});
  if (!(cell_world > 0) || mesh.triangles.empty() || !(longest > 0)) {
    out->cell_world = 0;
    return;
  }
  Grid grid;
  grid.cell = std::max(cell_world, longest / kMostCellsAcross);
  grid.origin = origin;
  grid.seed = seed;
  // Every centroid's cell and its neighbours: one cell of margin beyond the bounds either way.
  grid.lo = glm::ivec3(glm::floor((bounds.lo - origin) / grid.cell)) - 1;
  const glm::ivec3 hi = glm::ivec3(glm::floor((bounds.hi - origin) / grid.cell)) + 1;
  grid.dims = hi - grid.lo + 1;
  out->cell_world = grid.cell;

  const std::vector<glm::vec3>& vertex_normals = mesh.VertexNormals();
  const size_t faces = mesh.triangles.size();
  // The two sites nearest to each centroid, as dense cell indices first.
  out->face_patches.resize(faces);
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, faces, 4096), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t f = range.begin(); f < range.end(); ++f) {
          const glm::uvec3& t = mesh.triangles[f];
          const glm::vec3 c =
              (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) * (1.0f / 3.0f);
          const glm::ivec3 home = grid.CellOf(c);
          float best[2] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max()};
          size_t which[2] = {grid.Index(home), grid.Index(home)};
          for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
              for (int dx = -1; dx <= 1; ++dx) {
                const glm::ivec3 cell = home + glm::ivec3(dx, dy, dz);
                const glm::vec3 d = grid.Site(cell) - c;
                const float d2 = glm::dot(d, d);
                if (d2 < best[0]) {
                  best[1] = best[0], which[1] = which[0];
                  best[0] = d2, which[0] = grid.Index(cell);
                } else if (d2 < best[1]) {
                  best[1] = d2, which[1] = grid.Index(cell);
                }
              }
          out->face_patches[f] = glm::uvec2(uint32_t(which[0]), uint32_t(which[1]));
        }
      });
  // Dense cells → patches, in cell order (the same for any thread count).
  std::vector<uint32_t> patch_of(size_t(grid.dims.x) * grid.dims.y * grid.dims.z, kNone);
  for (const glm::uvec2& fp : out->face_patches) patch_of[fp.x] = patch_of[fp.y] = 0;
  uint32_t count = 0;
  for (size_t cell = 0; cell < patch_of.size(); ++cell) {
    if (patch_of[cell] == kNone) continue;
    patch_of[cell] = count++;
    const size_t x = cell % size_t(grid.dims.x), y = (cell / size_t(grid.dims.x)) % grid.dims.y,
                 z = cell / (size_t(grid.dims.x) * grid.dims.y);
    const glm::ivec3 c = grid.lo + glm::ivec3(int(x), int(y), int(z));
    HatchPatches::Patch patch;
    patch.site = grid.Site(c);
    patch.salt = grid.Hash(c);
    out->patches.push_back(patch);
  }
  tbb::parallel_for(size_t(0), faces, [&](size_t f) {
    glm::uvec2& fp = out->face_patches[f];
    fp = glm::uvec2(patch_of[fp.x], patch_of[fp.y]);
  });

  // Each patch's shape operator, fitted by least squares over the faces nearest its site (their
  // centroids and normals): the normal's change against the position's, dn ≈ S dp in the
  // tangent plane. Its eigenvectors are the principal directions; the axis is the one of least
  // |curvature|. Fitting S, rather than taking the spread of the normals alone, keeps a cell
  // that cuts a long sliver of a sphere from looking like a cylinder. Summed in face order
  // (serially, so the sums are the same bits on any machine).
  struct Sums {
    glm::dvec3 p{0.0}, n{0.0};
    glm::dmat3 pp{0.0}, np{0.0};  // Σ a p pᵀ, Σ a n pᵀ
    double weight = 0;
  };
  std::vector<Sums> sums(out->patches.size());
  for (size_t f = 0; f < faces; ++f) {
    const glm::uvec3& t = mesh.triangles[f];
    const glm::vec3 m = vertex_normals[t.x] + vertex_normals[t.y] + vertex_normals[t.z];
    const float len = glm::length(m);
    const double a = mesh.FaceArea(f);
    if (!(len > 1e-12f) || !(a > 0)) continue;
    const glm::dvec3 n = glm::dvec3(m / len);
    const glm::dvec3 c =
        glm::dvec3(mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0 -
        glm::dvec3(out->patches[out->face_patches[f].x].site);
    Sums& s = sums[out->face_patches[f].x];
    s.p += a * c, s.n += a * n;
    s.pp += a * glm::outerProduct(c, c);
    s.np += a * glm::outerProduct(n, c);
    s.weight += a;
  }
  for (size_t k = 0; k < out->patches.size(); ++k) {
    const Sums& s = sums[k];
    HatchPatches::Patch& patch = out->patches[k];
    if (!(s.weight > 0) || !(glm::length(s.n) > 1e-12 * s.weight)) continue;
    const glm::dvec3 n = glm::normalize(s.n);
    patch.normal = glm::vec3(n);
    patch.area = float(s.weight);
    // A tangent basis: t1 from the axis least aligned with the normal.
    const glm::dvec3 pick = std::abs(n.x) < 0.6 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    const glm::dvec3 t1 = glm::normalize(pick - glm::dot(pick, n) * n), t2 = glm::cross(n, t1);
    const glm::dvec3 mean_p = s.p / s.weight, mean_n = s.n / s.weight;
    const glm::dmat3 cov_pp = s.pp / s.weight - glm::outerProduct(mean_p, mean_p);
    const glm::dmat3 cov_np = s.np / s.weight - glm::outerProduct(mean_n, mean_p);
    const glm::dvec3 t[2] = {t1, t2};
    glm::dmat2 P, Q;  // P[j][i] = tiᵀ cov_pp tj; Q[j][i] = tiᵀ cov_np tj (dn_i against dp_j)
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 2; ++j) {
        P[j][i] = glm::dot(t[i], cov_pp * t[j]);
        Q[j][i] = glm::dot(t[i], cov_np * t[j]);
      }
    const double det = glm::determinant(P);
    // A patch of faces along a line (or one face) has no second direction to fit.
    if (!(det > 1e-12 * (P[0][0] + P[1][1]) * (P[0][0] + P[1][1]))) continue;
    glm::dmat2 S = Q * glm::inverse(P);
    S = 0.5 * (S + glm::transpose(S));
    const double a = S[0][0], b = S[1][0], c = S[1][1];
    const double half_gap = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
    const double k1 = 0.5 * (a + c) + half_gap, k2 = 0.5 * (a + c) - half_gap;
    // k1's direction, and the axis at right angles to whichever bends more.
    const double theta = 0.5 * std::atan2(2.0 * b, a - c);
    const glm::dvec3 e1 = std::cos(theta) * t1 + std::sin(theta) * t2;
    const glm::dvec3 e2 = -std::sin(theta) * t1 + std::cos(theta) * t2;
    const bool first_bends_more = std::abs(k1) >= std::abs(k2);
    patch.axis = glm::vec3(first_bends_more ? e2 : e1);
    const double most = std::max(std::abs(k1), std::abs(k2)),
                 least = std::min(std::abs(k1), std::abs(k2));
    // How far the normal turns across the patch (radians, its size times the larger
    // curvature): below about 2° the patch is flat, with no axis to follow.
    const double bend = most * std::sqrt(std::max(P[0][0] + P[1][1], 0.0));
    patch.anisotropy =
        float((most - least) / (most + least + 1e-12)) * Smoothstep(0.03f, 0.08f, float(bend));
  }
}

void PatchFrames(const HatchPatches& patches, const glm::vec3& hand, float form, float jitter_deg,
                 float turn_deg, std::vector<PatchFrame>* out) {
  out->resize(patches.patches.size());
  const float jitter = glm::radians(jitter_deg), turn = glm::radians(turn_deg);
  for (size_t k = 0; k < patches.patches.size(); ++k) {
    const HatchPatches::Patch& p = patches.patches[k];
    glm::vec3 h = hand - glm::dot(hand, p.normal) * p.normal;
    const float h_len = glm::length(h);
    h = h_len > 1e-4f ? h / h_len : p.axis;  // a patch seen edge-on to the hand's planes
    const glm::vec3 axis = glm::dot(p.axis, h) < 0.0f ? -p.axis : p.axis;
    const float w = std::clamp(form, 0.0f, 1.0f) * p.anisotropy;
    glm::vec3 normal = glm::normalize((1.0f - w) * h + w * axis);
    const float angle = turn + jitter * (2.0f * float(p.salt >> 8) * (1.0f / 16777216.0f) - 1.0f);
    const glm::vec3 side = glm::cross(p.normal, normal);
    normal = glm::normalize(std::cos(angle) * normal + std::sin(angle) * side);
    (*out)[k] = {normal, glm::normalize(glm::cross(p.normal, normal))};
  }
}

}  // namespace campelo
