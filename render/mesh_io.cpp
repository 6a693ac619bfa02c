#include "render/mesh_io.h"

#include <cstring>

#include "core/error.h"
#include "core/file_util.h"
#include "render/mesh_readers.h"

namespace campelo {

Mesh LoadMesh(const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".ply") return ReadPly(path);
  if (ext == ".obj") return ReadObj(path);
  if (ext == ".stl") return ReadStl(path);
  throw FileError(path, "unsupported mesh format '" + ext + "' (use .ply, .obj or .stl)");
}

MeshStats ComputeMeshStats(const Mesh& mesh) {
  MeshStats stats;
  stats.vertices = mesh.positions.size();
  stats.triangles = mesh.triangles.size();
  stats.degenerate_dropped = mesh.degenerate_dropped;
  const EdgeTopology& topo = mesh.Edges();
  stats.edges = topo.edges.size();
  stats.border_edges = topo.border_edges;
  stats.non_manifold_edges = topo.non_manifold_edges;
  stats.bbox = mesh.Bounds();
  return stats;
}

void WritePly(const Mesh& mesh, const std::string& path) {
  std::string out =
      "ply\nformat binary_little_endian 1.0\ncomment written by campelo\nelement vertex " +
      std::to_string(mesh.positions.size()) +
      "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
      std::to_string(mesh.triangles.size()) +
      "\nproperty list uchar int vertex_indices\nend_header\n";
  const size_t header = out.size();
  out.resize(header + mesh.positions.size() * 12 + mesh.triangles.size() * 13);
  char* p = out.data() + header;
  for (const glm::vec3& v : mesh.positions) {
    std::memcpy(p, &v, 12);
    p += 12;
  }
  for (const glm::uvec3& t : mesh.triangles) {
    *p++ = 3;
    const int32_t idx[3] = {int32_t(t.x), int32_t(t.y), int32_t(t.z)};
    std::memcpy(p, idx, 12);
    p += 12;
  }
  WriteTextAtomically(path, out);
}

}  // namespace campelo
