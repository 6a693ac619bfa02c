// The pipeline (paper §3.1, Fig. 7) as explicit stages over plain data, in the order they run:
// 1 GBuffer → 2 ShadowMap (+ PCF) → 3 shading + shadows (the media model: tone table → wash →
// heightening) → 4 object-space LineSet → 5 normal-depth lines → 6 composite. Each stage's
// header carries its number.
// Renderer owns the BVH and reuses the shadow map while the light and size do not change.
#pragma once

#include <memory>
#include <optional>

#include "core/image.h"
#include "render/camera.h"
#include "render/gbuffer.h"
#include "render/heightening.h"
#include "render/mesh.h"
#include "render/object_lines.h"
#include "render/pen_strokes.h"
#include "render/ray_scene.h"
#include "render/shadow_map.h"
#include "render/stroke_raster.h"
#include "render/style.h"
#include "render/suggestive_contours.h"
#include "render/view.h"
#include "render/wash.h"

namespace campelo {

// Wall time per stage, ms. The shading stages (shadow map, PCF, shading, heightening, hatching)
// and the line stages (object and image lines) run side by side, so each is timed while it
// shares the machine with the other branch, and the stages add up to more than total_ms.
struct StageTimings {
  double gbuffer_ms = 0, shadow_map_ms = 0, pcf_ms = 0, shading_ms = 0, heightening_ms = 0,
         hatching_ms = 0, object_lines_ms = 0, image_lines_ms = 0, composite_ms = 0, total_ms = 0;
  StageTimings& operator+=(const StageTimings& o) {  // the stages of several frames (tiles)
    gbuffer_ms += o.gbuffer_ms, shadow_map_ms += o.shadow_map_ms, pcf_ms += o.pcf_ms;
    shading_ms += o.shading_ms, heightening_ms += o.heightening_ms, hatching_ms += o.hatching_ms;
    object_lines_ms += o.object_lines_ms, image_lines_ms += o.image_lines_ms;
    composite_ms += o.composite_ms, total_ms += o.total_ms;
    return *this;
  }
};

struct RenderPasses {
  GBuffer gbuffer;
  LineSet visible_lines;        // object-space lines that passed hidden-line removal
  PenStrokes pen_strokes;       // pen.enabled: the visible lines as strokes (image pixels)
  Image geometry_coverage;      // H×W, anti-aliased coverage of the visible object-space lines
  Image normal_depth_strength;  // H×W, normal-depth line strength, 0 none .. 1 strongest
  Image lines;                  // H×W, the composite line tone in [brightness_dark, 1]
  Image shadow;                 // H×W, filtered failure map, 0 lit .. 1 shadow
  Image shading;  // H×W×3, shaded and shadowed (media: wash and white), before lines
  // The media model only (empty otherwise):
  Image wash;                               // H×W wash density, 0 none .. 1 the full colour
  Image heightening_share;                  // H×W the tone table's heightening share, 0 .. 1
  Image heightening;                        // H×W white opacity laid (strokes, ridge lines, body)
  std::vector<Stroke> heightening_strokes;  // the strokes, image pixels
  Image hatching;                           // H×W pen hatching ink in the shade, 0 .. 1
  Image final_image;                        // H×W×3
  Image paper;  // H×W texture factors of the sheet (H×W×3 when foxed); empty when it has none
  StageTimings timings;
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
  // The view's camera, and the style's light through the view's light reference.
  const RenderPasses& Render(const View& view, const Style& style);

  // Primary rays only, into `hits` (the benchmark's baseline).
  void TraceVisibility(const Camera& camera, std::vector<RayHit>* hits) const {
    scene_.TraceCamera(camera, hits);
  }
  // Forces the next Render to rebuild the shadow map.
  void InvalidateShadowMap() { shadow_valid_ = false; }

  const Mesh& mesh() const { return mesh_; }
  const Bounds3& bounds() const { return bounds_; }

 private:
  const ShadowMap& ShadowMapFor(const glm::vec3& to_light, const Camera& camera,
                                const ShadowStyle& style, double* ms);

  const Mesh& mesh_;
  Bounds3 bounds_;
  RayScene scene_;
  std::optional<ShadowMap> shadow_map_;
  glm::vec3 shadow_light_{0.0f};
  int shadow_w_ = 0, shadow_h_ = 0;
  float shadow_scale_ = 0.0f;
  bool shadow_valid_ = false;  // the map's buffer is kept when invalidated
  // Per-frame buffers kept between frames.
  RenderPasses passes_;
  FeatureEdgeFinder feature_finder_;
  std::vector<FeatureEdge> features_;
  // Scratch shared by the shading's stages (blurs, the heightening's smoothed light) and, after
  // the two branches join, the composite: each use ends within its stage. The lines' branch
  // uses its own output passes as scratch instead.
  Image blurred_, scratch_;
  Image light_, cavity_means_;  // N·L; the cavity's blurred neighbourhood means
  HeighteningBuffers heightening_buffers_;
  // The wash's pigment texture and what it was made for.
  Image wash_texture_;
  std::optional<WashTextureKey> wash_texture_key_;
  // What passes_.paper was made for: the sheet's keys and the image size.
  std::optional<PaperStyle> paper_style_;
  int paper_width_ = 0, paper_height_ = 0;
  float paper_scale_ = 0;
  SheetWindow paper_window_;
};

// One frame from nothing (the library's entry point): builds the BVH, renders, returns the
// passes. For many frames of one mesh keep a Renderer. Throws InputError for an invalid view or
// style.
RenderPasses Render(const Mesh& mesh, const Style& style, const View& view);

// Pass images for --passes: a line strength as a white-to-black tone (1 - strength), and the
// object coverage.
Image LineTone(const Image& strength);
Image CoverageMask(const GBuffer& gbuffer);

// The light direction of a style (reference camera frame) in world space. The reference camera
// is the auto-framed view at azimuth 0, elevation 0 (looking along -Z, +Y up), or the explicit
// camera when one is given, so orbiting moves the camera while the light stays put.
glm::vec3 LightToWorld(const Style& style, const Camera& reference);

// Line width in pixels at this image height.
float ScaledLineWidth(const LineStyle& style, int image_height);

}  // namespace campelo
