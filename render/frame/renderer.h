// The pipeline (paper §3.1, Fig. 7) as explicit stages over plain data, one room of render/ each,
// in the order they run: gbuffer/ → then side by side media/ (shadow map + PCF, shading; the
// media model: tone table → wash → heightening → hatching) and lines/ (object-space lines →
// image-space lines → pen strokes) → composite/ → output/. Renderer owns the BVH, the frame's
// scratch (FrameBuffers) and what frames keep for the next (FrameCache); the passes it writes
// (RenderPasses) are only written.
#pragma once

#include <campelo/style.h>

#include "core/image.h"
#include "render/frame/frame_buffers.h"
#include "render/frame/frame_cache.h"
#include "render/gbuffer/gbuffer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/lines/object_lines.h"
#include "render/output/render_passes.h"
#include "render/scene/mesh.h"
#include "render/sheet/paper_texture.h"
#include "render/view/camera.h"
#include "render/view/view.h"

namespace campelo {

// The shared inputs of one frame's stages, found once at its start.
struct FrameSetup {
  const Camera& camera;
  glm::vec3 to_light{0.0f};
  const Style& style;
  const Camera* reference = nullptr;  // the hatch directions' camera (null: camera)
  int width = 0, height = 0;          // the image (a window of the sheet, or all of it)
  SheetWindow window;                 // where it lies on the sheet
  float scale = 1;            // pixels per reference pixel: sheet height / reference_height_px
  float reference_depth = 1;  // the view depth of the model's centre (> 0)
  bool media = false;         // shading.model is the media model
};

class Renderer {
 public:
  explicit Renderer(const Mesh& mesh);  // builds the BVH (the mesh must outlive the renderer)

  // to_light_world: unit direction toward the light in world space. reference: the camera the
  // style's hatch directions are given in (View::LightReferenceFor; null: `camera` itself, so
  // the hatching turns with the view). The passes live in the renderer and are overwritten by
  // the next call (frames reuse their buffers).
  const RenderPasses& Render(const Camera& camera, const glm::vec3& to_light_world,
                             const Style& style, const Camera* reference = nullptr);
  // The same into the caller's passes, which are only written (never read).
  void Render(const Camera& camera, const glm::vec3& to_light_world, const Style& style,
              const Camera* reference, RenderPasses* passes);
  // The view's camera, and the style's light through the view's light reference.
  const RenderPasses& Render(const View& view, const Style& style);

  // Primary rays only, into `hits` (the benchmark's baseline).
  void TraceVisibility(const Camera& camera, std::vector<RayHit>* hits) const {
    scene_.TraceCamera(camera, hits);
  }
  // true: every frame through the plain form of each stage (reference::RenderFrame), bit for
  // bit the same and several times slower; for bisecting an artefact.
  void UseReferenceStages(bool on) { reference_ = on; }

  // Forces the next Render to rebuild the shadow map (the benchmark times its build).
  void InvalidateShadowMap() { cache_.shadow_map.Invalidate(); }
  // Forces the next Render to make every kept product afresh (render/frame/frame_cache.h).
  void InvalidateCaches() { cache_.Invalidate(); }

  const Mesh& mesh() const { return mesh_; }
  const Bounds3& bounds() const { return bounds_; }
  // The frame's scratch, which no frame reads before writing: open for tests that poison it.
  FrameBuffers& buffers() { return buffers_; }

 private:
  FrameSetup Setup(const Camera& camera, const glm::vec3& to_light, const Style& style,
                   const Camera* reference) const;
  // The two branches that run side by side after the G-buffer, and the composite after them.
  void Shade(const FrameSetup& f, RenderPasses* passes);
  void ShadeWithMedia(const FrameSetup& f, RenderPasses* passes);
  void DrawLines(const FrameSetup& f, RenderPasses* passes);
  void Composite(const FrameSetup& f, RenderPasses* passes);

  const Mesh& mesh_;
  Bounds3 bounds_;
  RayScene scene_;
  FeatureEdgeFinder feature_finder_;
  RenderPasses passes_;  // the passes of Render's first form
  FrameBuffers buffers_;
  FrameCache cache_;
  bool reference_ = false;
};

// Pass images for --passes: a line strength as a white-to-black tone (1 - strength), and the
// object coverage.
Image LineTone(const Image& strength);
Image CoverageMask(const GBuffer& gbuffer);

// The light direction of a style (reference camera frame) in world space. The reference camera
// is the auto-framed view at azimuth 0, elevation 0 (looking along -Z, +Y up), or the explicit
// camera when one is given, so orbiting moves the camera while the light stays put.
glm::vec3 LightToWorld(const Style& style, const Camera& reference);

}  // namespace campelo
