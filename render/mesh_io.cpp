#include "render/mesh_io.h"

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

}  // namespace campelo
