#include "render/gbuffer/gbuffer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "render/scene/crease_normals.h"

namespace campelo {

GBuffer RenderGBuffer(const RayScene& scene, const Mesh& mesh, const Camera& camera,
                      float smooth_angle_deg) {
  GBuffer g;
  RenderGBuffer(scene, mesh, camera, smooth_angle_deg, &g);
  return g;
}

void RenderGBuffer(const RayScene& scene, const Mesh& mesh, const Camera& camera,
                   float smooth_angle_deg, GBuffer* out) {
  RenderGBuffer(scene, mesh, camera, smooth_angle_deg, out, glm::vec3(0.0f), nullptr);
}

void RenderGBuffer(const RayScene& scene, const Mesh& mesh, const Camera& camera,
                   float smooth_angle_deg, GBuffer* out, const glm::vec3& to_light, Image* light) {
  GBuffer& g = *out;
  g.width = camera.width;
  g.height = camera.height;
  const size_t n = size_t(g.width) * g.height;
  g.depth.resize(n);
  g.normal.resize(n);
  g.prim.resize(n);
  const CreaseNormals& creases = mesh.Creases(smooth_angle_deg);
  const auto& face_normals = mesh.FaceNormals();
  const CameraFrame frame = camera.Frame();
  g.frame = frame;
  const glm::vec3 forward = frame.forward;
  if (light) light->Resize(g.width, g.height, 1);
  const glm::vec3 l = light ? glm::normalize(to_light) : glm::vec3(0.0f);
  // Each packet's attributes are made as soon as it is traced, while its hits are fresh: one
  // pass over the pixels instead of a hit buffer written and read back.
  scene.TraceCamera(camera, [&](const PacketHits& hits) {
    // The packet's faces and their corners' normals lie anywhere in the mesh's arrays: the loads
    // are issued for all 16 hits before any is used, so their cache misses overlap.
    for (int k = 0; k < hits.count; ++k)
      if (hits.prim[k] != kNoFace) __builtin_prefetch(&mesh.triangles[hits.prim[k]]);
    for (int k = 0; k < hits.count; ++k) {
      const uint32_t prim = hits.prim[k];
      if (prim == kNoFace) continue;
      const glm::uvec3& t = mesh.triangles[prim];
      creases.Prefetch(t);
      __builtin_prefetch(&face_normals[prim]);
    }
    for (int k = 0; k < hits.count; ++k) {
      const int x = hits.x[k], y = hits.y[k];
      const size_t i = g.Index(x, y);
      const uint32_t prim = hits.prim[k];
      if (prim == kNoFace) {
        g.depth[i] = std::numeric_limits<float>::infinity();
        g.normal[i] = glm::vec3(0.0f);
        g.prim[i] = kNoFace;
        if (light) light->pixels[i] = 0.0f;
        continue;
      }
      const Ray ray = frame.PrimaryRay(float(x) + 0.5f, float(y) + 0.5f);
      // Auto-smooth: faces meeting at more than the crease angle (a box's edge, a CAD rim)
      // are not averaged together, so hard edges stay hard and their faces flat.
      const glm::uvec3& t = mesh.triangles[prim];
      const float u = hits.u[k], v = hits.v[k];
      glm::vec3 n = (1.0f - u - v) * creases.Corner(t, prim, 0) + u * creases.Corner(t, prim, 1) +
                    v * creases.Corner(t, prim, 2);
      n = glm::length(n) > 1e-12f ? glm::normalize(n) : face_normals[prim];
      // Seen from behind (open meshes): shade the side that faces the viewer.
      if (glm::dot(face_normals[prim], ray.direction) > 0.0f) n = -n;
      g.depth[i] = glm::dot(ray.origin + hits.t[k] * ray.direction - camera.eye, forward);
      g.normal[i] = n;
      g.prim[i] = prim;
      if (light) light->pixels[i] = glm::dot(n, l);
    }
  });
  g.covered_box = FindCoveredBox(g);
}

PixelRect FindCoveredBox(const GBuffer& g) {
  // Each row from both ends to its first covered pixel: most of the figure is never read.
  struct Span {
    int x0, x1, y0, y1;
  };
  const Span none{g.width, 0, g.height, 0};
  const Span box = tbb::parallel_reduce(
      tbb::blocked_range<int>(0, g.height), none,
      [&](const tbb::blocked_range<int>& rows, Span s) {
        for (int y = rows.begin(); y < rows.end(); ++y) {
          const uint32_t* row = &g.prim[g.Index(0, y)];
          int first = 0;
          while (first < g.width && row[first] == kNoFace) ++first;
          if (first == g.width) continue;
          int last = g.width - 1;
          while (row[last] == kNoFace) --last;
          s = {std::min(s.x0, first), std::max(s.x1, last + 1), std::min(s.y0, y),
               std::max(s.y1, y + 1)};
        }
        return s;
      },
      [](const Span& a, const Span& b) {
        return Span{std::min(a.x0, b.x0), std::max(a.x1, b.x1), std::min(a.y0, b.y0),
                    std::max(a.y1, b.y1)};
      });
  if (box.x1 <= box.x0) return {};
  return {box.x0, box.y0, box.x1, box.y1};
}

void BlurWithinFigure(const GBuffer& g, const Image& values, float sigma_px, Image* out,
                      Image* scratch) {
  // (value × coverage, coverage) is laid in the scratch and blurred into out, so the blur needs
  // no copy of its input; values that live in the scratch itself are laid in out, blurred into
  // the scratch, and the two images swapped.
  Image* weighted = &values == scratch ? out : scratch;
  Image* blurred = weighted == out ? scratch : out;
  const int w = g.width, h = g.height;
  // Both channels are zero beyond the blur's reach of the figure (the background's values are
  // finite, and its coverage 0): the pairs are laid where the blur reads, the blur is taken
  // where it can be non-zero, and the rest of out is zero, as the whole-image blur gives.
  const int radius = GaussianRadius(sigma_px);
  const PixelRect box = g.CoveredBox();
  const PixelRect reach = GaussianBlurSpan(box.Grown(radius, w, h), sigma_px, w, h);
  const PixelRect read = reach.Grown(radius, w, h);
  weighted->Resize(w, h, 2);
  tbb::parallel_for(read.y0, read.y1, [&](int y) {
    for (int x = read.x0; x < read.x1; ++x) {
      const size_t i = g.Index(x, y);
      const float covered = g.prim[i] != kNoFace ? 1.0f : 0.0f;
      weighted->pixels[2 * i] = values.pixels[i] * covered;
      weighted->pixels[2 * i + 1] = covered;
    }
  });
  GaussianBlurWindow(*weighted, sigma_px, reach, blurred);
  if (blurred != out) std::swap(*out, *scratch);  // the values were the scratch: now spent
  tbb::parallel_for(0, h, [&](int y) {
    float* row = &out->pixels[2 * g.Index(0, y)];
    if (y < reach.y0 || y >= reach.y1) {
      std::fill_n(row, 2 * size_t(w), 0.0f);
      return;
    }
    std::fill_n(row, 2 * size_t(reach.x0), 0.0f);
    for (int x = reach.x0; x < reach.x1; ++x) row[2 * x] /= std::max(row[2 * x + 1], 1e-3f);
    std::fill(row + 2 * size_t(reach.x1), row + 2 * size_t(w), 0.0f);
  });
}

}  // namespace campelo
