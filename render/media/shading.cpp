#include "render/media/shading.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "core/color.h"

namespace campelo {
namespace {

// The paper colour scaled to the given Rec.601 brightness (hue kept).
glm::vec3 AtBrightness(const glm::vec3& color, float brightness) {
  const float luma = Luma(color);
  if (luma <= 1e-6f) return glm::vec3(brightness);
  return glm::clamp(color * (brightness / luma), 0.0f, 1.0f);
}

}  // namespace

glm::vec3 ShadowColor(const Style& style) {
  const ShadingStyle& s = style.shading;
  switch (s.model) {
    case ShadingModel::kSection3:
      return AtBrightness(style.paper.color, s.ambient_brightness);
    case ShadingModel::kPhong:
      return s.object_color * s.ambient_brightness;
    case ShadingModel::kToon:
      return s.toon_wash_color;
    case ShadingModel::kFlat:
    case ShadingModel::kMedia:  // laid by render/media/wash.h, not here
      return style.paper.color;
  }
  return style.paper.color;
}

void ShadeImage(const GBuffer& g, const Camera& camera, const glm::vec3& to_light,
                const Style& style, Image* out) {
  Image& image = *out;
  image.Resize(g.width, g.height, 3);
  const ShadingStyle& s = style.shading;
  const glm::vec3 ambient = ShadowColor(style);
  const glm::vec3 l = glm::normalize(to_light);
  const CameraFrame frame = camera.Frame();
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace) {
        image.SetRgb(x, y, style.paper.background);
        continue;
      }
      const glm::vec3 n = g.normal[i];
      const glm::vec3 v =
          frame.ortho ? -frame.forward : glm::normalize(frame.eye - g.Position(x, y));
      const float n_dot_l = glm::dot(n, l);
      const float diffuse = std::max(n_dot_l, 0.0f);
      const float gouache = std::pow(diffuse, s.diffuse_exponent);
      float specular = 0.0f;
      if (n_dot_l > 0.0f) {
        const glm::vec3 r = glm::reflect(-l, n);
        specular = std::pow(std::max(glm::dot(r, v), 0.0f), s.shininess);
      }
      glm::vec3 c;
      switch (s.model) {
        case ShadingModel::kSection3:
          c = ambient + glm::vec3(s.diffuse * gouache + s.specular * specular);
          break;
        case ShadingModel::kPhong:
          c = s.object_color * (s.ambient_brightness + s.diffuse * diffuse) +
              glm::vec3(s.specular * specular);
          break;
        case ShadingModel::kToon:
          c = n_dot_l > s.toon_threshold ? style.paper.color : s.toon_wash_color;
          break;
        case ShadingModel::kFlat:
        case ShadingModel::kMedia:
          c = style.paper.color;
          break;
      }
      image.SetRgb(x, y, glm::clamp(c, 0.0f, 1.0f));
    }
  });
}

void ApplyShadows(const GBuffer& g, const std::vector<float>& shadow, const Style& style,
                  Image* shaded) {
  const glm::vec3 dark = ShadowColor(style);
  tbb::parallel_for(0, g.height, [&](int y) {
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.Index(x, y);
      if (g.prim[i] == kNoFace || shadow[i] <= 0.0f) continue;
      shaded->SetRgb(x, y, glm::mix(shaded->Rgb(x, y), dark, shadow[i]));
    }
  });
}

}  // namespace campelo
