#include "render/reference/plain_stages.h"

#include <algorithm>
#include <cmath>

#include "core/float_to_int.h"

namespace campelo::reference {

void FilteredShadow(const GBuffer& g, const ShadowMap& map, const ShadowStyle& style,
                    std::vector<float>* shadow_out) {
  std::vector<float>& shadow = *shadow_out;
  shadow.assign(size_t(g.width) * g.height, 0.0f);
  const CameraFrame view = map.light_view.Frame();
  const int map_w = map.light_view.width, map_h = map.light_view.height;
  const int r = style.pcf_radius;
  const float taps = float((2 * r + 1) * (2 * r + 1));
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) continue;
      const glm::vec3 p = view.Project(g.Position(x, y));
      const float cos_theta = std::clamp(glm::dot(g.normal[i], map.to_light), 0.05f, 1.0f);
      const float tan_theta = std::min(std::sqrt(1.0f - cos_theta * cos_theta) / cos_theta, 10.0f);
      const float bias =
          map.texel_world * (style.bias_texels + style.slope_bias * tan_theta * (1.0f + r));
      const float receiver = (p.z - bias - map.depth_near) / map.depth_step;
      const float below = std::ceil(std::clamp(receiver, 0.0f, 65535.0f));
      const int cx = FloorToInt(p.x), cy = FloorToInt(p.y);
      int failed = 0;
      for (int sy = cy - r; sy <= cy + r; ++sy)
        for (int sx = cx - r; sx <= cx + r; ++sx)
          if (sx >= 0 && sy >= 0 && sx < map_w && sy < map_h)
            failed += float(map.depth[size_t(sy) * map_w + sx]) < below;
      shadow[i] = float(failed) / taps;
    }
  }
}

std::vector<FeatureEdge> FindFeatureEdges(const Mesh& mesh, const Camera& camera,
                                          const LineStyle& style) {
  const auto& normals = mesh.FaceNormals();
  const EdgeTopology& topo = mesh.Edges();
  // Eq. 1: n · (c − eye) < 0 means the face looks at the camera (c: its centroid); in an
  // orthographic view n · forward < 0.
  auto front = [&](uint32_t f) {
    const glm::uvec3 t = mesh.triangles[f];
    const glm::vec3 c = (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0f;
    return (camera.IsOrtho() ? glm::dot(normals[f], camera.Forward())
                             : glm::dot(normals[f], c) - glm::dot(normals[f], camera.eye)) < 0.0f;
  };
  const float cos_crease = std::cos(glm::radians(style.crease_angle_deg));
  std::vector<FeatureEdge> out;
  for (uint32_t e = 0; e < topo.edges.size(); ++e) {
    const MeshEdge& edge = topo.edges[e];
    if (edge.f1 == kNoFace) continue;
    if (style.silhouettes && front(edge.f0()) != front(edge.f1))
      out.push_back({e, LineKind::kSilhouette});
    else if (style.creases && glm::dot(normals[edge.f0()], normals[edge.f1]) < cos_crease)
      out.push_back({e, LineKind::kCrease});
  }
  if (style.borders)
    for (uint32_t e = 0; e < topo.edges.size(); ++e)
      if (topo.edges[e].f1 == kNoFace) out.push_back({e, LineKind::kBorder});
  return out;
}

GBuffer WithoutCoveredBox(const GBuffer& gbuffer) {
  GBuffer plain = gbuffer;
  plain.covered_box.reset();
  return plain;
}

}  // namespace campelo::reference
