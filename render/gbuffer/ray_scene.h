// The one owner of Embree's device and scene (the only file that includes <embree3/rtcore.h>).
// Used for the G-buffer's primary rays (§3.3 visibility) and the light's shadow map (§3.5).
#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "render/scene/mesh.h"
#include "render/view/camera.h"

namespace campelo {

struct RayHit {
  float t = std::numeric_limits<float>::infinity();  // distance along the unit ray; inf = miss
  uint32_t prim = kNoFace;                           // triangle index
  float u = 0.0f, v = 0.0f;                          // barycentrics of corners 1 and 2
};

// The hits of one packet (a 4×4 tile of pixels), as TraceCamera hands them to a sink.
struct PacketHits {
  int count = 0;              // the packet's pixels inside the image, in the arrays' first slots
  int x[16], y[16];           // their pixels
  float t[16], u[16], v[16];  // t: distance along the unit ray; u, v: barycentrics (as RayHit)
  uint32_t prim[16];          // kNoFace: a miss
};

class RayScene {
 public:
  // Builds the BVH over the mesh: its triangles read in place, its vertices too when the mesh's
  // units are tame (extent 0.01..1e4, centre within 8 extents of the origin) and its positions
  // have a spare element of capacity, else copied into a canonical frame. The mesh must outlive
  // the scene and keep its positions and triangles unchanged. Throws std::runtime_error when
  // Embree fails.
  explicit RayScene(const Mesh& mesh);
  ~RayScene();
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  // One ray through the centre of every pixel of the camera; hits: width*height, row-major.
  // Traced as 4×4 coherent packets in parallel tiles.
  void TraceCamera(const Camera& camera, std::vector<RayHit>* hits) const;
  // The same rays, handed packet by packet to sink, on TBB's threads (each packet once; no two
  // packets share a pixel): the G-buffer computes its attributes while the hits are fresh.
  void TraceCamera(const Camera& camera, const std::function<void(const PacketHits&)>& sink) const;
  // Hit distances only, for the shadow map: width*height, row-major, each quantised to
  // round((t - near) / step) clamped to 0..65534; 65535 = a miss.
  void TraceDepth(const Camera& camera, float near, float step, std::vector<uint16_t>* depth) const;
  // Whether Embree reads the mesh's positions in place (no copy of the vertices).
  bool SharesPositions() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace campelo
