// A stage of the frame (render/frame/renderer.cpp) (§3.3, eq. 1; §2.1.3): object-space feature
// edges — silhouettes, borders, ridge/valley creases — and their hidden-line removal against the
// G-buffer in the item-buffer manner: each edge is cut into sub-pixel samples, each tested, and
// visible runs kept as segments.
#pragma once

#include <campelo/style.h>

#include <optional>
#include <vector>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/scene/mesh.h"
#include "render/view/camera.h"

namespace campelo {

enum class LineKind : uint8_t { kSilhouette, kBorder, kCrease };
const char* LineKindName(LineKind kind);

struct FeatureEdge {
  uint32_t edge;  // index into mesh.Edges().edges
  LineKind kind;  // silhouette wins over border over crease
};

// Per-mesh data that makes finding feature edges cheap each frame: each face's plane offset
// (so eq. 1 is one dot product per face), the borders, the creases for the last crease angle
// asked (view-independent, so found again only when the angle changes), and for each block of
// kEdgeBlock edges in the edges' order a cone holding its faces' normals and a sphere holding
// their centroids: a block whose faces all face the eye, or all face away, holds no silhouette,
// and its faces are not tested (Sander et al., "Silhouette clipping", SIGGRAPH 2000, in the
// manner of their anchored cones). The mesh must outlive the finder.
class FeatureEdgeFinder {
 public:
  explicit FeatureEdgeFinder(const Mesh& mesh);
  // Every feature edge for this camera, visible or not (what FindFeatureEdges returns).
  void Find(const Camera& camera, const LineStyle& style, std::vector<FeatureEdge>* out);

 private:
  const Mesh& mesh_;
  std::vector<float> plane_offset_;  // n_f · centroid_f
  std::vector<uint32_t> border_edges_;
  // The interior edges whose faces meet at more than crease_angle_deg_, in ascending order: a
  // scan has few, where a cosine per edge took 4 B per edge.
  std::vector<uint32_t> crease_edges_;
  std::optional<float> crease_angle_deg_;
  // A block's faces: a cone holding their normals, a sphere holding their centroids.
  struct ConeBounds {
    glm::vec3 axis{0.0f};                     // unit mean normal
    float cos_half = -2.0f, sin_half = 0.0f;  // the cone's half-angle; cos_half < 0: no cone
    glm::vec3 centre{0.0f};
    float radius = 0.0f;
    float extent = 0.0f;  // |centre| + radius, for the rounding margin
  };
  enum class Facing : uint8_t { kMixed, kFront, kBack };
  Facing BlockFacing(const ConeBounds& block, const Camera& camera) const;
  static constexpr size_t kBlock = 64;
  std::vector<ConeBounds> face_blocks_;  // faces [k × kBlock, (k + 1) × kBlock)
  std::vector<ConeBounds> edge_blocks_;  // the faces of edges [k × kBlock, ...)'s interior edges
  std::vector<uint8_t> front_;           // per-frame scratch: eq. 1 per face
};

// Every feature edge of the mesh for this camera, visible or not.
std::vector<FeatureEdge> FindFeatureEdges(const Mesh& mesh, const Camera& camera,
                                          const LineStyle& style);

struct LineSegment {
  glm::vec2 a, b;  // image pixels (origin top-left, y down)
  LineKind kind;
  uint32_t edge;  // mesh edge it came from
};

struct LineSet {
  std::vector<LineSegment> segments;  // visible pieces only
};

// Keeps the visible pieces of each feature edge.
LineSet VisibleSegments(const Mesh& mesh, const std::vector<FeatureEdge>& features,
                        const Camera& camera, const GBuffer& gbuffer, const LineStyle& style);

// Line width in pixels at this image height.
float ScaledLineWidth(const LineStyle& style, int image_height);

// Anti-aliased coverage of the segments drawn `width_px` wide: H×W, 0..1.
void RasterizeLines(const LineSet& lines, int width, int height, float width_px, Image* out);

}  // namespace campelo
