// A stage of the frame (render/frame/renderer.cpp) (§3.3 visibility, §3.5 shadow receivers): the
// G-buffer of primary-ray hits.
#pragma once

#include <optional>
#include <vector>

#include "core/image.h"
#include "render/gbuffer/ray_scene.h"
#include "render/scene/mesh.h"
#include "render/view/camera.h"

namespace campelo {

struct GBuffer {
  int width = 0, height = 0;
  std::vector<float> depth;       // H×W, view depth along the camera axis; +inf = background
  std::vector<glm::vec3> normal;  // H×W, unit world-space shading normal, turned toward the eye
  std::vector<uint32_t> prim;     // H×W, triangle index; kNoFace = background (the figure's
                                  // coverage: CoverageMask)
  CameraFrame frame{};            // the camera's: a hit point follows from its depth
  // The box around the covered pixels, when known (RenderGBuffer finds it; a G-buffer made by
  // hand has none): stages whose work lies on and around the figure skip the rest of the image.
  std::optional<PixelRect> covered_box;

  size_t Index(int x, int y) const { return size_t(y) * width + x; }
  bool Covered(int x, int y) const { return prim[Index(x, y)] != kNoFace; }
  // The world-space hit point of a covered pixel: on its primary ray, at its depth. Derived
  // rather than stored: a stored copy was 12 B per pixel (12 MB at 1024²).
  glm::vec3 Position(int x, int y) const {
    const glm::vec3 v = frame.d00 + (float(x) + 0.5f + frame.window_x) * frame.dx +
                        (float(y) + 0.5f + frame.window_y) * frame.dy;
    const float z = depth[Index(x, y)];
    if (frame.ortho) return frame.eye + v + (z - glm::dot(v, frame.forward)) * frame.forward;
    return frame.eye + v * (z / glm::dot(v, frame.forward));
  }
  glm::vec3 Position(size_t i) const { return Position(int(i % width), int(i / width)); }
  // covered_box, or the whole image when it is not known.
  PixelRect CoveredBox() const {
    return covered_box ? *covered_box : PixelRect{0, 0, width, height};
  }
};

// smooth_angle_deg: faces meeting at more than this angle are not smoothed together (the crease
// angle of render/scene/crease_normals.h).
// out: written in full (its buffers are reused between frames).
void RenderGBuffer(const RayScene& scene, const Mesh& mesh, const Camera& camera,
                   float smooth_angle_deg, GBuffer* out);
// As above, and N·L per pixel into light (H×W, zero on the background) in the same pass, as
// LightImage(*out, to_light, light) gives: the normals are not read back.
void RenderGBuffer(const RayScene& scene, const Mesh& mesh, const Camera& camera,
                   float smooth_angle_deg, GBuffer* out, const glm::vec3& to_light, Image* light);
GBuffer RenderGBuffer(const RayScene& scene, const Mesh& mesh, const Camera& camera,
                      float smooth_angle_deg);

// The box around the covered pixels (empty when none is).
PixelRect FindCoveredBox(const GBuffer& gbuffer);

// values (H×W) blurred with sigma_px within the figure: one blur of (values × coverage,
// coverage), whose ratio is the figure's own average, so the background neither darkens nor
// lightens the rim. out: H×W×2 — the figure's average (written back into channel 0) and the
// blurred coverage (1 where the whole neighbourhood is figure). scratch: reused between calls.
void BlurWithinFigure(const GBuffer& gbuffer, const Image& values, float sigma_px, Image* out,
                      Image* scratch);

}  // namespace campelo
