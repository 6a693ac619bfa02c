// Welding coincident vertices. Meshes made of patches (a teapot's Bézier patches, a CAD export,
// photogrammetry tiles) repeat each seam vertex once per patch; unwelded, every seam is a
// border — drawn as an ink line — and a crease in the shading. Welding merges vertices closer
// than a tolerance, drops the triangles it collapses, and keeps the vertex order otherwise.
#pragma once

#include <cstddef>

#include "render/scene/mesh.h"

namespace campelo {

struct WeldResult {
  size_t merged_vertices = 0;      // vertices folded into an earlier one
  size_t collapsed_triangles = 0;  // triangles left with a repeated vertex, dropped
};

// Merges every vertex within `tolerance` (world units, ≥ 0; 0 merges exact duplicates only)
// of an earlier kept vertex into it. O(n log n); exact duplicates always merge.
WeldResult WeldVertices(Mesh* mesh, float tolerance);

// Drops every triangle that repeats an earlier one: the same three vertices in the same turn
// (its mirror, the back of a two-sided sheet, stays). Coincident copies (a scene graph's 10^5
// instances of one cube, welded) add nothing to a drawing and made every ray test them all.
// Returns how many were dropped (counted in degenerate_dropped). O(n log n).
size_t RemoveRepeatedTriangles(Mesh* mesh);

}  // namespace campelo
