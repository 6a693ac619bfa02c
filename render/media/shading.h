// A stage of the frame (render/frame/renderer.cpp) (§3.4, §3.5): Phong with the diffuse colour
// removed — the paper colour at the darkest tone is the ambient term, diffuse intensity and
// specular are added as white gouache — and the shadows, which interpolate the shaded colour toward
// the ambient colour.
#pragma once

#include <campelo/style.h>

#include <vector>

#include "core/image.h"
#include "render/gbuffer/gbuffer.h"
#include "render/view/camera.h"

namespace campelo {

// The colour a surface takes in full shadow (§3.5: the ambient colour).
glm::vec3 ShadowColor(const Style& style);

// Shaded RGB (H×W×3) before shadows; background pixels hold the paper background.
// to_light: unit world direction toward the light.
void ShadeImage(const GBuffer& gbuffer, const Camera& camera, const glm::vec3& to_light,
                const Style& style, Image* out);

// shaded ← mix(shaded, ShadowColor, shadow) on covered pixels. shadow: H×W in [0, 1].
void ApplyShadows(const GBuffer& gbuffer, const std::vector<float>& shadow, const Style& style,
                  Image* shaded);

}  // namespace campelo
