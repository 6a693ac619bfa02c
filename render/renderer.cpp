#include "render/renderer.h"

#include <chrono>
#include <cmath>

#include "render/composite.h"
#include "render/image_lines.h"
#include "render/shading.h"

namespace campelo {
namespace {

class StageClock {
 public:
  double Lap() {
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - last_).count();
    last_ = now;
    return ms;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

Image ToImage(const std::vector<float>& values, int w, int h) {
  Image image(w, h, 1);
  image.pixels = values;
  return image;
}

Image Inverted(const Image& image) {
  Image out = image;
  for (float& v : out.pixels) v = 1.0f - v;
  return out;
}

}  // namespace

float ScaledLineWidth(const LineStyle& style, int image_height) {
  return style.width_px * float(image_height) / style.reference_height_px;
}

glm::vec3 LightToWorld(const Style& style, const Camera& reference) {
  return glm::normalize(reference.CameraToWorld(style.light.direction));
}

Renderer::Renderer(const Mesh& mesh) : mesh_(mesh), bounds_(mesh.Bounds()), scene_(mesh) {}

const ShadowMap& Renderer::ShadowMapFor(const glm::vec3& to_light, const Camera& camera,
                                        const ShadowStyle& style, double* ms) {
  StageClock clock;
  if (!shadow_map_ || to_light != shadow_light_ || camera.width != shadow_w_ ||
      camera.height != shadow_h_ || style.map_scale != shadow_scale_) {
    shadow_map_ = BuildShadowMap(scene_, bounds_, to_light, camera.width, camera.height, style);
    shadow_light_ = to_light;
    shadow_w_ = camera.width;
    shadow_h_ = camera.height;
    shadow_scale_ = style.map_scale;
  }
  *ms = clock.Lap();
  return *shadow_map_;
}

RenderPasses Renderer::Render(const Camera& camera, const glm::vec3& to_light, const Style& style) {
  RenderPasses passes;
  StageTimings& t = passes.timings;
  StageClock total, clock;
  const int w = camera.width, h = camera.height;

  passes.gbuffer = RenderGBuffer(scene_, mesh_, camera, style.shading.smooth_angle_deg);
  const GBuffer& g = passes.gbuffer;
  passes.mask = ToImage(g.coverage, w, h);
  t.gbuffer_ms = clock.Lap();

  std::vector<float> shadow(size_t(w) * h, 0.0f);
  if (style.shadows.enabled) {
    const ShadowMap& map = ShadowMapFor(to_light, camera, style.shadows, &t.shadow_map_ms);
    clock.Lap();
    shadow = FilteredShadow(g, map, style.shadows);
    t.pcf_ms = clock.Lap();
  }
  passes.shadow = ToImage(shadow, w, h);

  passes.shading = ShadeImage(g, camera, to_light, style);
  ApplyShadows(g, shadow, style, &passes.shading);
  t.shading_ms = clock.Lap();

  Image geometry(w, h, 1, 0.0f), normal_depth(w, h, 1, 0.0f);
  if (style.lines.enabled) {
    const std::vector<FeatureEdge> features = FindFeatureEdges(mesh_, camera, style.lines);
    passes.visible_lines = VisibleSegments(mesh_, features, camera, g, style.lines);
    geometry = RasterizeLines(passes.visible_lines, w, h, ScaledLineWidth(style.lines, h));
    t.object_lines_ms = clock.Lap();
    const int step = std::max(1, int(std::lround(float(h) / style.lines.reference_height_px)));
    normal_depth = NormalDepthLines(g, camera, glm::length(bounds_.Extent()), style.lines, step);
    t.image_lines_ms = clock.Lap();
  }
  passes.lines_geometry = Inverted(geometry);
  passes.lines_normal_depth = Inverted(normal_depth);
  passes.lines = CompositeLines(geometry, normal_depth, style.lines);
  passes.final_image = DarkenByLines(passes.shading, passes.lines, style.lines);
  ApplyPaperGrain(style.paper, float(h) / style.lines.reference_height_px, &passes.final_image);
  t.composite_ms = clock.Lap();
  t.total_ms = total.Lap();
  return passes;
}

}  // namespace campelo
