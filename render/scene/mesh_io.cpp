#include "render/scene/mesh_io.h"

#include <glm/gtx/component_wise.hpp>

#include "core/error.h"
#include "core/file_util.h"
#include "core/format.h"
#include "render/scene/mesh_readers.h"
#include "render/scene/mesh_weld.h"

namespace campelo {

namespace {

Mesh ReadByExtension(const std::string& path) {
  const std::string ext = LowerExtension(path);
  if (ext == ".ply") return ReadPly(path);
  if (ext == ".obj") return ReadObj(path);
  if (ext == ".stl") return ReadStl(path);
  if (ext == ".gltf" || ext == ".glb") return ReadGltf(path);
  throw FileError(path,
                  "unsupported mesh format '" + ext + "' (use .ply, .obj, .stl, .gltf or .glb)");
}

}  // namespace

Mesh LoadMesh(const std::string& path, const MeshLoadOptions& options) {
  if (!(options.weld_tolerance < 0.1f))
    throw InputError("--weld: the tolerance must be below 0.1 of the mesh's size");
  Mesh mesh = ReadByExtension(path);
  if (options.weld_tolerance >= 0) {
    // The size of what is drawn (an unreferenced stray vertex does not count).
    const float size = glm::compMax(TriangleBounds(mesh).Extent());
    WeldVertices(&mesh, options.weld_tolerance * size);
    RemoveRepeatedTriangles(&mesh);
    if (mesh.triangles.empty())
      throw FileError(path, "welding at " + ShortestDecimal(options.weld_tolerance) +
                                " of its size collapsed every triangle (use a smaller --weld)");
  }
  return mesh;
}

MeshStats ComputeMeshStats(const Mesh& mesh) {
  MeshStats stats;
  stats.vertices = mesh.positions.size();
  stats.triangles = mesh.triangles.size();
  stats.degenerate_dropped = mesh.degenerate_dropped;
  stats.welded_vertices = mesh.welded_vertices;
  stats.unreferenced_dropped = mesh.unreferenced_dropped;
  const EdgeTopology& topo = mesh.Edges();
  stats.edges = topo.edges.size();
  stats.border_edges = topo.border_edges;
  stats.non_manifold_edges = topo.non_manifold_edges;
  stats.bbox = mesh.Bounds();
  return stats;
}

}  // namespace campelo
