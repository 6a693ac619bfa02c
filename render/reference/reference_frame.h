// A whole frame (paper §3.1, Fig. 7) through the plain form of every stage (plain_stages.h): no
// fusion, no culling, no covered box, nothing kept from an earlier frame. It must equal
// Renderer::Render bit for bit (tests/render/reference/ on the shared scans and the built-in
// scene); `campelo render --reference` draws it, to tell whether an artefact lies in the
// definition of a stage or in its fast form.
#pragma once

#include <campelo/style.h>

#include <glm/glm.hpp>

#include "render/gbuffer/ray_scene.h"
#include "render/output/render_passes.h"
#include "render/scene/mesh.h"
#include "render/view/camera.h"

namespace campelo::reference {

// As Renderer::Render(camera, to_light, style, hatch_reference, out): `scene` is the mesh's
// BVH; hatch_reference the camera the hatch directions are given in (null: `camera`).
void RenderFrame(const Mesh& mesh, const RayScene& scene, const Camera& camera,
                 const glm::vec3& to_light, const Style& style, const Camera* hatch_reference,
                 RenderPasses* out);

}  // namespace campelo::reference
