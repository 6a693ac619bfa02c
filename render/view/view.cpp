#include "render/view/view.h"

#include <cmath>

#include "core/error.h"
#include "core/format.h"
#include "core/limits.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"

namespace campelo {
namespace {

bool Finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

bool View::IsValid(std::string* why, long long held_pixels) const {
  auto fail = [&](const std::string& s) {
    if (why) *why = s;
    return false;
  };
  if (width < 8 || height < 8 || width > 16384 || height > 16384)
    return fail("view.size " + std::to_string(width) + "x" + std::to_string(height) +
                " must be between 8x8 and 16384x16384");
  const double mpx = double(held_pixels > 0 ? held_pixels : (long long)width * height) / 1e6;
  if (mpx > CurrentLimits().max_render_mpx)
    return fail("view.size " + std::to_string(width) + "x" + std::to_string(height) +
                (held_pixels > 0 ? " in tiles holds " : " is ") + FormatFixed(mpx, 1) +
                " Mpx, more than the render limit of " +
                FormatFixed(CurrentLimits().max_render_mpx, 1) +
                " Mpx (about 180 bytes a pixel; raise it with --max-render-mpx)");
  if (!(fov_deg > 0.5f && fov_deg < 170.0f))
    return fail("view.fov_deg must be between 0.5 and 170 degrees");
  if (!std::isfinite(ortho_height) || ortho_height < 0.0f || ortho_height > kMaxWorldCoordinate)
    return fail("view.ortho_height must be a positive, finite height");
  for (const auto& [name, angle] : {std::pair{"view.azimuth_deg", azimuth_deg},
                                    std::pair{"view.elevation_deg", elevation_deg}}) {
    if (angle && !(std::isfinite(*angle) && std::abs(*angle) <= 1e6f))
      return fail(std::string(name) + " must be a finite angle");
  }
  if (!(std::isfinite(light_azimuth_deg) && std::abs(light_azimuth_deg) <= 1e6f))
    return fail("view.light_azimuth_deg must be a finite angle");
  if (elevation_deg && std::abs(*elevation_deg) >= 90.0f)
    return fail("view.elevation_deg must be between -90 and 90 degrees (exclusive)");
  for (const auto& [name, v] :
       {std::pair{"view.eye", eye}, std::pair{"view.target", target}, std::pair{"view.up", up}}) {
    if (v && !(Finite(*v) && glm::length(*v) < kMaxWorldCoordinate))
      return fail(std::string(name) + " must be finite and below 1e9");
  }
  if (eye && target && glm::length(*eye - *target) < 1e-9f)
    return fail("view.eye and view.target must differ");
  if (up && glm::length(*up) < 1e-9f) return fail("view.up must not be the zero vector");
  return true;
}

Camera View::CameraFor(const Bounds3& bounds) const {
  Camera camera =
      FrameModel(bounds, azimuth_deg.value_or(0.0f), elevation_deg.value_or(default_elevation_deg),
                 width, height, fov_deg, model_up);
  if (eye) {
    camera.eye = *eye;
    camera.target = target.value_or(bounds.Center());
    camera.up = up.value_or(glm::vec3(0, 1, 0));
    if (glm::length(glm::cross(camera.Forward(), camera.up)) < 1e-6f)
      throw InputError("view.up is parallel to the viewing direction");
  } else if (target) {
    camera.target = *target;
  }
  if (ortho_height > 0.0f) camera.ortho_height = ortho_height;
  return camera;
}

Camera View::LightReferenceFor(const Bounds3& bounds) const {
  if (eye) {
    View explicit_view = *this;
    explicit_view.default_elevation_deg = 0.0f;
    return explicit_view.CameraFor(bounds);
  }
  return FrameModel(bounds, light_azimuth_deg, 0.0f, width, height, fov_deg, model_up);
}

View View::Scaled(float scale) const {
  View v = *this;
  v.width = std::max(16, int(std::lround(width * scale)));
  v.height = std::max(16, int(std::lround(height * scale)));
  return v;
}

bool ReadModelUp(JsonReader& r, const char* key, glm::vec3* up) {
  std::string text;
  if (!r.Read(key, &text)) return false;
  if (!ParseAxis(text, up)) r.Fail(key, "must be an axis (+x, -y, +z, ...), not '" + text + "'");
  return true;
}

Mesh LoadMeshForView(const std::string& path, View* view, const MeshLoadOptions& load) {
  if (!path.empty()) return LoadMesh(path, load);
  if (view) view->default_elevation_deg = kDefaultSceneElevationDeg;
  return MakeDefaultScene();
}

std::string MeshDescription(const std::string& path) {
  return path.empty() ? "built-in scene (box and sphere on a ground square)" : path;
}

}  // namespace campelo
