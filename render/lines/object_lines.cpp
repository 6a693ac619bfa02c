#include "render/lines/object_lines.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace campelo {

const char* LineKindName(LineKind kind) {
  switch (kind) {
    case LineKind::kSilhouette:
      return "silhouette";
    case LineKind::kBorder:
      return "border";
    case LineKind::kCrease:
      return "crease";
  }
  return "line";
}

namespace {

// Runs body(begin, end, out) over `count` items in fixed chunks, in parallel, and concatenates
// the chunks' outputs in order, so the result does not depend on scheduling.
template <typename T, typename Body>
void ParallelCollect(size_t count, std::vector<T>* out, const Body& body) {
  const size_t chunk = 4096, chunks = (count + chunk - 1) / chunk;
  std::vector<std::vector<T>> parts(chunks);
  tbb::parallel_for(size_t(0), chunks, [&](size_t c) {
    body(c * chunk, std::min(count, (c + 1) * chunk), &parts[c]);
  });
  out->clear();
  for (const auto& part : parts) out->insert(out->end(), part.begin(), part.end());
}

}  // namespace

FeatureEdgeFinder::FeatureEdgeFinder(const Mesh& mesh) : mesh_(mesh) {
  const auto& normals = mesh.FaceNormals();
  plane_offset_.resize(mesh.triangles.size());
  tbb::parallel_for(size_t(0), mesh.triangles.size(), [&](size_t f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 centroid =
        (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f;
    plane_offset_[f] = glm::dot(normals[f], centroid);
  });
  const EdgeTopology& topo = mesh.Edges();
  border_edges_.reserve(topo.border_edges);
  for (uint32_t e = 0; e < topo.edges.size(); ++e)
    if (topo.edges[e].f1 == kNoFace) border_edges_.push_back(e);
  // The blocks' cones and spheres: over their faces, and over the faces of the edge blocks'
  // interior edges (the only ones that can be silhouettes). A block with a degenerate face (no
  // normal: it faces neither way) or a cone of 90° or more keeps no cone.
  auto bound = [&](auto each_face, ConeBounds* out) {
    auto centroid = [&](uint32_t f) {
      const glm::uvec3 t = mesh.triangles[f];
      return (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f;
    };
    glm::vec3 sum(0.0f), lo(std::numeric_limits<float>::max()), hi(-lo);
    bool degenerate = false, any = false;
    each_face([&](uint32_t f) {
      any = true;
      degenerate |= !(glm::dot(normals[f], normals[f]) > 0.5f);
      sum += normals[f];
      const glm::vec3 c = centroid(f);
      lo = glm::min(lo, c), hi = glm::max(hi, c);
    });
    ConeBounds& bounds = *out;
    if (!any) {  // no faces: all of them face the eye, vacuously
      bounds.cos_half = 1.0f, bounds.axis = glm::vec3(0, 0, 1);
      return;
    }
    const float length = glm::length(sum);
    if (degenerate || !(length > 1e-6f)) return;
    bounds.axis = sum / length;
    // The box's sphere: one pass over the centroids, the second over the normals only.
    bounds.centre = 0.5f * (lo + hi);
    const float radius = 0.5f * glm::length(hi - lo);
    float cos_half = 1.0f;
    each_face(
        [&](uint32_t f) { cos_half = std::min(cos_half, glm::dot(bounds.axis, normals[f])); });
    // Widened past the rounding of the dot products and lengths above.
    bounds.cos_half = cos_half > 1e-3f ? cos_half - 1e-5f : -2.0f;
    bounds.sin_half = std::sqrt(std::max(0.0f, 1.0f - bounds.cos_half * bounds.cos_half));
    bounds.radius = radius * (1.0f + 1e-5f) + 1e-6f * glm::length(bounds.centre);
    bounds.extent = glm::length(bounds.centre) + bounds.radius;
  };
  const size_t faces = mesh.triangles.size();
  face_blocks_.resize((faces + kBlock - 1) / kBlock);
  tbb::parallel_for(size_t(0), face_blocks_.size(), [&](size_t b) {
    const uint32_t begin = uint32_t(b * kBlock), end = uint32_t(std::min(faces, (b + 1) * kBlock));
    bound(
        [&](auto&& visit) {
          for (uint32_t f = begin; f < end; ++f) visit(f);
        },
        &face_blocks_[b]);
  });
  edge_blocks_.resize((topo.edges.size() + kBlock - 1) / kBlock);
  tbb::parallel_for(size_t(0), edge_blocks_.size(), [&](size_t b) {
    const size_t begin = b * kBlock, end = std::min(topo.edges.size(), begin + kBlock);
    bound(
        [&](auto&& visit) {
          for (size_t e = begin; e < end; ++e) {
            const MeshEdge& edge = topo.edges[e];
            if (edge.f1 == kNoFace) continue;
            visit(edge.f0()), visit(edge.f1);
          }
        },
        &edge_blocks_[b]);
  });
}

FeatureEdgeFinder::Facing FeatureEdgeFinder::BlockFacing(const ConeBounds& b,
                                                         const Camera& camera) const {
  // Every face of the block faces the eye, or every one faces away, when n · (eye − c) keeps
  // one sign over the cone of normals and the sphere of centroids. With E = eye − centre, α the
  // angle between the axis and E and θ the cone's half-angle, n · (eye − c) lies within
  // |E| cos(α ± θ) ∓ radius (in an orthographic view n · (−forward) within cos(α ± θ)). The
  // margin is far above the rounding of eq. 1 as Find computes it per face.
  if (b.cos_half < 0.0f) return Facing::kMixed;
  const bool ortho = camera.IsOrtho();
  const glm::vec3 toward = ortho ? -camera.Forward() : camera.eye - b.centre;
  const float distance = ortho ? 1.0f : glm::length(toward);
  if (!(distance > 0.0f)) return Facing::kMixed;
  const float cos_a = std::clamp(glm::dot(b.axis, toward) / distance, -1.0f, 1.0f);
  const float sin_a = std::sqrt(1.0f - cos_a * cos_a);
  const float reach = ortho ? 0.0f : b.radius;
  const float margin = ortho ? 1e-5f : 1e-5f * (glm::length(camera.eye) + b.extent + distance);
  const float lowest = distance * (cos_a * b.cos_half - sin_a * b.sin_half) - reach;
  if (lowest > margin) return Facing::kFront;
  const float highest =
      (cos_a <= b.cos_half ? distance * (cos_a * b.cos_half + sin_a * b.sin_half) : distance) +
      reach;
  return highest < -margin ? Facing::kBack : Facing::kMixed;
}

void FeatureEdgeFinder::Find(const Camera& camera, const LineStyle& style,
                             std::vector<FeatureEdge>* out) {
  const auto& normals = mesh_.FaceNormals();
  const EdgeTopology& topo = mesh_.Edges();
  // Eq. 1: n · (c - eye) < 0 means the face looks at the camera (c: the face's centroid);
  // with the plane offset d = n · c that is d - n · eye < 0. A block of faces that all face
  // one way is filled without reading them.
  const glm::vec3 eye = camera.eye, forward = camera.Forward();
  const bool ortho = camera.IsOrtho();
  front_.resize(mesh_.triangles.size());
  if (style.silhouettes) {
    tbb::parallel_for(size_t(0), face_blocks_.size(), [&](size_t b) {
      const size_t begin = b * kBlock, end = std::min(front_.size(), begin + kBlock);
      const Facing facing = BlockFacing(face_blocks_[b], camera);
      if (facing != Facing::kMixed) {
        std::fill(front_.begin() + begin, front_.begin() + end, facing == Facing::kFront);
        return;
      }
      for (size_t f = begin; f < end; ++f)
        front_[f] = (ortho ? glm::dot(normals[f], forward)
                           : plane_offset_[f] - glm::dot(normals[f], eye)) < 0.0f;
    });
  }
  if (style.creases && crease_angle_deg_ != style.crease_angle_deg) {
    const float cos_crease = std::cos(glm::radians(style.crease_angle_deg));
    ParallelCollect<uint32_t>(
        topo.edges.size(), &crease_edges_,
        [&](size_t begin, size_t end, std::vector<uint32_t>* part) {
          for (size_t e = begin; e < end; ++e) {
            const MeshEdge& edge = topo.edges[e];
            if (edge.f1 != kNoFace && glm::dot(normals[edge.f0()], normals[edge.f1]) < cos_crease)
              part->push_back(uint32_t(e));
          }
        });
    crease_angle_deg_ = style.crease_angle_deg;
  }
  // In the edges' order, as one pass over every edge would give: the creases are walked beside
  // the edges, a silhouette winning over a crease. A block of edges whose faces all face one
  // way has its creases and no silhouette.
  static_assert(4096 % kBlock == 0, "a chunk of ParallelCollect holds whole blocks");
  ParallelCollect<FeatureEdge>(
      topo.edges.size(), out, [&](size_t begin, size_t end, std::vector<FeatureEdge>* part) {
        auto crease = style.creases
                          ? std::lower_bound(crease_edges_.begin(), crease_edges_.end(), begin)
                          : crease_edges_.end();
        for (size_t block = begin; block < end; block += kBlock) {
          const size_t block_end = std::min(end, block + kBlock);
          if (!style.silhouettes ||
              BlockFacing(edge_blocks_[block / kBlock], camera) != Facing::kMixed) {
            for (; crease != crease_edges_.end() && *crease < block_end; ++crease)
              part->push_back({*crease, LineKind::kCrease});
            continue;
          }
          for (size_t e = block; e < block_end; ++e) {
            const MeshEdge& edge = topo.edges[e];
            const bool is_crease = crease != crease_edges_.end() && *crease == e;
            if (is_crease) ++crease;
            if (edge.f1 == kNoFace) continue;
            if (front_[edge.f0()] != front_[edge.f1]) {
              part->push_back({uint32_t(e), LineKind::kSilhouette});
            } else if (is_crease) {
              part->push_back({uint32_t(e), LineKind::kCrease});
            }
          }
        }
      });
  if (style.borders) {
    for (uint32_t e : border_edges_) out->push_back({e, LineKind::kBorder});
  }
}

std::vector<FeatureEdge> FindFeatureEdges(const Mesh& mesh, const Camera& camera,
                                          const LineStyle& style) {
  FeatureEdgeFinder finder(mesh);
  std::vector<FeatureEdge> features;
  finder.Find(camera, style, &features);
  return features;
}

namespace {

// Item-buffer test of one sample (§2.1.3, Markosian): visible when a pixel of the 3×3
// neighbourhood is background, belongs to one of the edge's faces, or is not in front of the
// sample by more than the tolerance.
bool SampleVisible(const GBuffer& g, float px, float py, float depth, float tolerance, uint32_t f0,
                   uint32_t f1) {
  const int cx = int(std::floor(px)), cy = int(std::floor(py));
  if (cx < 0 || cy < 0 || cx >= g.width || cy >= g.height) return false;
  for (int dy = -1; dy <= 1; ++dy) {
    const int y = cy + dy;
    if (y < 0 || y >= g.height) continue;
    for (int dx = -1; dx <= 1; ++dx) {
      const int x = cx + dx;
      if (x < 0 || x >= g.width) continue;
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace || g.prim[i] == f0 || g.prim[i] == f1) return true;
      if (depth <= g.depth[i] + tolerance) return true;
    }
  }
  return false;
}

}  // namespace

LineSet VisibleSegments(const Mesh& mesh, const std::vector<FeatureEdge>& features,
                        const Camera& camera, const GBuffer& gbuffer, const LineStyle& style) {
  const EdgeTopology& topo = mesh.Edges();
  const CameraFrame frame = camera.Frame();
  const float near_depth = 1e-5f * std::max(mesh.Bounds().Radius(), 1e-6f);
  LineSet lines;
  ParallelCollect<LineSegment>(
      features.size(), &lines.segments,
      [&](size_t begin, size_t end, std::vector<LineSegment>* part) {
        for (size_t k = begin; k < end; ++k) {
          const MeshEdge& edge = topo.edges[features[k].edge];
          const glm::uvec2 v = EdgeVertices(mesh, edge);
          const glm::vec3 wa = mesh.positions[v.x], wb = mesh.positions[v.y];
          const glm::vec3 pa = frame.Project(wa), pb = frame.Project(wb);
          if (pa.z <= near_depth || pb.z <= near_depth) continue;  // behind the eye: not drawn
          const float length_px = glm::length(glm::vec2(pb) - glm::vec2(pa));
          const int samples = std::max(2, int(std::ceil(length_px / 0.5f)));
          int run_start = -1;
          auto close_run = [&](int end) {
            const glm::vec3 a = frame.Project(glm::mix(wa, wb, float(run_start) / samples));
            const glm::vec3 b = frame.Project(glm::mix(wa, wb, float(end) / samples));
            part->push_back({glm::vec2(a), glm::vec2(b), features[k].kind, features[k].edge});
            run_start = -1;
          };
          for (int s = 0; s < samples; ++s) {
            const glm::vec3 p = frame.Project(glm::mix(wa, wb, (float(s) + 0.5f) / samples));
            const float tolerance = style.visibility_tolerance_px * frame.PixelWorldSize(p.z);
            const bool visible =
                SampleVisible(gbuffer, p.x, p.y, p.z, tolerance, edge.f0(), edge.f1);
            if (visible && run_start < 0) run_start = s;
            if (!visible && run_start >= 0) close_run(s);
          }
          if (run_start >= 0) close_run(samples);
        }
      });
  return lines;
}

float ScaledLineWidth(const LineStyle& style, int image_height) {
  return style.width_px * float(image_height) / style.reference_height_px;
}

void RasterizeLines(const LineSet& lines, int width, int height, float width_px, Image* out) {
  Image& coverage = *out;
  coverage.Reset(width, height, 1, 0.0f);
  const float half = 0.5f * width_px;
  for (const LineSegment& s : lines.segments) {
    const glm::vec2 d = s.b - s.a;
    const float len2 = glm::dot(d, d);
    const int x0 = std::max(0, int(std::floor(std::min(s.a.x, s.b.x) - half - 1)));
    const int x1 = std::min(width - 1, int(std::ceil(std::max(s.a.x, s.b.x) + half + 1)));
    const int y0 = std::max(0, int(std::floor(std::min(s.a.y, s.b.y) - half - 1)));
    const int y1 = std::min(height - 1, int(std::ceil(std::max(s.a.y, s.b.y) + half + 1)));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
        const float t = len2 > 0.0f ? std::clamp(glm::dot(p - s.a, d) / len2, 0.0f, 1.0f) : 0.0f;
        const float dist = glm::length(p - (s.a + t * d));
        // Box-filtered coverage of a capsule of radius `half`.
        const float c = std::clamp(half + 0.5f - dist, 0.0f, 1.0f);
        float& dst = coverage.At(x, y);
        dst = std::max(dst, c);
      }
    }
  }
}

}  // namespace campelo
