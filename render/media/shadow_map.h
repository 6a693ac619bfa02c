// A stage of the frame (render/frame/renderer.cpp) (§3.5): orthographic shadow map from the
// directional light (16-bit depth, twice the viewport in both directions), the depth-biased failure
// test and percentage-closer filtering.
#pragma once

#include <campelo/style.h>

#include <vector>

#include "render/gbuffer/gbuffer.h"
#include "render/gbuffer/ray_scene.h"
#include "render/view/camera.h"

namespace campelo {

struct ShadowMap {
  Camera light_view;  // orthographic camera looking along -light direction
  // light_view.height × light_view.width, depth along the light as depth_near + q ×
  // depth_step, q in 0..65534 (65535: empty). 16 bits, as a GPU's D16: the step is under a
  // hundredth of the depth bias, and the map is half the size (a 2048² map 8 MB, not 16).
  std::vector<uint16_t> depth;
  float depth_near = 0.0f, depth_step = 1.0f;
  float texel_world = 0.0f;  // world size of one texel
  glm::vec3 to_light{0.0f};  // unit world direction toward the light
};

inline constexpr int kMaxShadowMapSide = 8192;

// bounds: the scene's bounds (the map covers its bounding sphere). width/height: viewport pixels
// (the whole sheet's); the map is style.map_scale times that, at most kMaxShadowMapSide a side.
// Rebuilds `map` in place (its depth buffer is reused).
void BuildShadowMap(const RayScene& scene, const Bounds3& bounds, const glm::vec3& to_light,
                    int viewport_width, int viewport_height, const ShadowStyle& style,
                    ShadowMap* map);

// The filtered failure map: H×W, 0 = fully lit, 1 = fully in shadow, 0 on background pixels.
void FilteredShadow(const GBuffer& gbuffer, const ShadowMap& map, const ShadowStyle& style,
                    std::vector<float>* shadow);

}  // namespace campelo
