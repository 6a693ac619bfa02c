// Patches of hatching that follow the form, for the pen's shade hatching and the white hatching
// (render/media/hatching.h). A draughtsman lays hatching in sets: a patch of parallel strokes
// at one angle, the next patch at another, crossing where two meet at a turn of the form (the
// pen and white hatching of the chiaroscuro drawings in ../shared/scans). Each patch here is a
// cell of a Voronoi partition of the model's surface by jittered points of a 3D grid (Worley,
// "A cellular texture basis function", SIGGRAPH 1996), and its strokes are the surface's
// sections by planes whose normal is the patch's axis of least curvature, so they run around
// the form across its greatest curvature — the cross-contour direction of Hertzmann & Zorin,
// "Illustrating smooth surfaces" (SIGGRAPH 2000), rows across a forehead, rings around a limb.
// Where a patch curves alike every way (a sphere, a plane) the hand's own angle takes over.
//
// The axis is estimated per patch from the spread of the surface normals over it (the
// normal-variation tensor; its least eigenvector in the tangent plane is the direction along
// which the normal changes least): it averages over hundreds of triangles, where per-vertex
// principal directions of a laser scan are noise, and it needs neither a parametrisation nor
// an optimised field. Everything is fixed to the model, so an orbit keeps each patch and its
// strokes where they were.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "render/scene/mesh.h"

namespace campelo {

struct HatchPatches {
  float cell_world = 0;  // the grid's cell side (world units); 0: no patches
  uint32_t seed = 0;
  glm::vec3 origin{0.0f};
  size_t face_count = 0;  // of the mesh the patches were made for
  struct Patch {
    glm::vec3 site{0.0f};                // its Voronoi site
    glm::vec3 normal{0.0f, 0.0f, 1.0f};  // the area-weighted mean normal of its faces
    glm::vec3 axis{1.0f, 0.0f, 0.0f};    // its tangent direction of least curvature
    float anisotropy = 0;  // 0: it curves alike every way (or not at all); 1: like a cylinder
    uint32_t salt = 0;     // a hash of its cell
    float area = 0;        // of the faces nearest its site
  };
  std::vector<Patch> patches;
  // Per face: the patches of the two sites nearest to its centroid (the nearest first).
  std::vector<glm::uvec2> face_patches;
  bool Empty() const { return patches.empty(); }
};

// The patches of `mesh` for cells of side cell_world about `origin`.
void BuildHatchPatches(const Mesh& mesh, float cell_world, const glm::vec3& origin, uint32_t seed,
                       HatchPatches* out);

// One patch's hatch frame for a layer: `normal` the planes' normal, `along` the stroke direction.
struct PatchFrame {
  glm::vec3 normal{0.0f}, along{0.0f};
};
// The frames of every patch for a layer whose planes' normal is `hand` (HatchFrameFor's) where
// the form is even: the hand's normal, in the patch's tangent plane, turned toward the patch's
// axis by form × anisotropy, then by jitter_deg × a hashed −1..1 per patch and by turn_deg (a
// crossing layer's angle to the first), both about the patch's normal.
void PatchFrames(const HatchPatches& patches, const glm::vec3& hand, float form, float jitter_deg,
                 float turn_deg, std::vector<PatchFrame>* out);

}  // namespace campelo
