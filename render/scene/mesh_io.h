// Loading and writing meshes by extension (.ply, .obj, .stl) and the statistics `campelo info`
// prints.
#pragma once

#include <string>

#include "render/scene/mesh.h"

namespace campelo {

struct MeshStats {
  size_t vertices = 0;
  size_t triangles = 0;
  size_t degenerate_dropped = 0;    // triangles with a repeated vertex index
  size_t welded_vertices = 0;       // coincident vertices merged on load
  size_t unreferenced_dropped = 0;  // vertices no triangle uses, dropped on load
  size_t edges = 0;
  size_t border_edges = 0;        // edges with one adjacent triangle
  size_t non_manifold_edges = 0;  // edges with three or more adjacent triangles
  Bounds3 bbox;
};

MeshStats ComputeMeshStats(const Mesh& mesh);

// Writes the format the extension names, atomically: .ply (binary little-endian), .obj (text,
// shortest round-trip decimals), .stl (binary). Any other extension is an InputError, raised by
// CheckMeshOutputPath before any work is done.
void WriteMesh(const Mesh& mesh, const std::string& path);
void CheckMeshOutputPath(const std::string& path);  // extension known, folder writable
void WritePly(const Mesh& mesh, const std::string& path);
void WriteObj(const Mesh& mesh, const std::string& path);
void WriteStl(const Mesh& mesh, const std::string& path);

}  // namespace campelo
