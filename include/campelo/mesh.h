// campelo's public tier: the triangle mesh a render draws, and how to load one. Derived data
// (face and vertex normals, edge adjacency for paper §3.3's lines, bounds) is computed lazily,
// once, in one place (trimesh2 style); call InvalidateDerived() after editing positions or
// triangles.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <string>
#include <vector>

namespace campelo {

// The renderer's working range in world units (meshes, cameras, targets). It works in float
// with a few absolute tolerances; inside this range every stage was checked to draw the same
// picture at any scale (a tetrahedron 1e-6 and 1e9 across), outside it Embree's traversal
// asserts or stages stall. A mesh must be at least kMinWorldExtent across.
inline constexpr float kMaxWorldCoordinate = 1e9f;
inline constexpr float kMinWorldExtent = 1e-6f;

inline constexpr uint32_t kNoFace = 0xffffffffu;

class CreaseNormals;

// An undirected mesh edge and the (up to two) triangles that share it, in 8 bytes: its vertices
// are those of the first triangle's corner `corner()` and the next one (EdgeVertices). Scans
// have 1.5 edges per triangle; two more vertex indices per edge were 12 B per triangle, 200 MB
// on a 17M-triangle scan.
struct MeshEdge {
  static constexpr uint32_t kFaceBits = 30, kFaceMask = (1u << kFaceBits) - 1;
  uint32_t face_corner = kNoFace;  // the first triangle (low 30 bits) and the corner (top 2)
  uint32_t f1 = kNoFace;           // the second adjacent triangle; kNoFace on a border edge

  uint32_t f0() const { return face_corner & kFaceMask; }
  int corner() const { return int(face_corner >> kFaceBits); }
};
// Meshes of more triangles than this cannot be given edges (MeshEdge packs the face index).
inline constexpr size_t kMaxEdgeTriangles = MeshEdge::kFaceMask;

struct EdgeTopology {
  std::vector<MeshEdge> edges;  // sorted by (lower vertex, upper vertex)
  size_t border_edges = 0;
  size_t non_manifold_edges = 0;  // edges shared by more than two triangles (f0, f1: the first two)
};

struct Bounds3 {
  glm::vec3 lo{0.0f}, hi{0.0f};
  glm::vec3 Center() const { return 0.5f * (lo + hi); }
  glm::vec3 Extent() const { return hi - lo; }
  float Radius() const { return 0.5f * glm::length(hi - lo); }
};

class Mesh {
 public:
  std::vector<glm::vec3> positions;   // world units, as stored in the file
  std::vector<glm::uvec3> triangles;  // counter-clockwise = front (right-handed)
  // Triangles with a repeated vertex, or repeating an earlier triangle (the same three vertices
  // in the same turn), dropped on load.
  size_t degenerate_dropped = 0;
  size_t welded_vertices = 0;  // coincident vertices merged on load (render/scene/mesh_weld.h)
  // Vertices no triangle uses, dropped on load: a stray one far away would otherwise frame the
  // view on nothing (and reach past the ray tracer's range).
  size_t unreferenced_dropped = 0;

  Mesh();
  Mesh(const Mesh& other);  // copies the geometry; the copy builds its own derived data
  Mesh& operator=(const Mesh& other);
  Mesh(Mesh&&) noexcept;
  Mesh& operator=(Mesh&&) noexcept;
  ~Mesh();

  // Unit face normals, one per triangle (zero for zero-area triangles).
  const std::vector<glm::vec3>& FaceNormals() const;
  // A triangle's area, world units squared (surface sampling: render/media/heightening.h), computed
  // when asked: a stored array was 4 B per triangle for a stage that needs few of them.
  float FaceArea(size_t face) const {
    const glm::uvec3& t = triangles[face];
    return 0.5f * glm::length(
                      glm::cross(positions[t.y] - positions[t.x], positions[t.z] - positions[t.x]));
  }
  // The largest area in each block of kAreaBlock consecutive triangles (the sampler's bound:
  // scans store neighbouring triangles together, so most faces need no area at all).
  static constexpr size_t kAreaBlock = 256;
  const std::vector<float>& FaceAreaBounds() const;
  // Area-weighted unit vertex normals, one per position.
  const std::vector<glm::vec3>& VertexNormals() const;
  const EdgeTopology& Edges() const;
  // Shading normals with hard edges past `crease_angle_deg` (render/scene/crease_normals.h); built
  // on first use and kept until the angle changes.
  const CreaseNormals& Creases(float crease_angle_deg) const;
  const Bounds3& Bounds() const;

  void InvalidateDerived();

 private:
  struct Derived;  // face and vertex normals, edges, bounds, creases: built once, on first use
  std::unique_ptr<Derived> derived_;
};

struct MeshLoadOptions {
  // Vertices closer than this fraction of the mesh's largest bounding-box side are welded:
  // patch seams are not borders. 0: exact duplicates only; < 0: no welding.
  float weld_tolerance = 1e-6f;
};

// A .ply, .obj, .stl, .gltf or .glb mesh. Throws InputError naming the file and the problem.
Mesh LoadMesh(const std::string& path, const MeshLoadOptions& options = {});

// The built-in scene: a box and a sphere standing on an open ground square — silhouettes,
// borders, creases and cast shadows in one picture; looked at from kDefaultSceneElevationDeg.
Mesh MakeDefaultScene();
inline constexpr float kDefaultSceneElevationDeg = 25.0f;

}  // namespace campelo
