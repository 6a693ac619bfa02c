#include "render/view/camera.h"

#include <campelo/view.h>

#include <algorithm>
#include <cmath>

namespace campelo {

CameraFrame Camera::Frame() const {
  CameraFrame c;
  c.eye = eye;
  c.forward = Forward();
  c.right = Right();
  c.up = TrueUp();
  c.ortho = IsOrtho();
  c.width = float(SheetWidth());
  c.height = float(SheetHeight());
  c.window_x = float(window_x);
  c.window_y = float(window_y);
  const float aspect = c.width / c.height;
  // Half the view height: at unit depth (perspective) or in world units (ortho).
  const float half = c.ortho ? 0.5f * ortho_height : std::tan(glm::radians(fov_deg) * 0.5f);
  // Image point (px, py) maps to sx = (2 px / W - 1) aspect, sy = 1 - 2 py / H.
  c.d00 = c.right * (-aspect * half) + c.up * half + (c.ortho ? glm::vec3(0.0f) : c.forward);
  c.dx = c.right * (2.0f * aspect * half / c.width);
  c.dy = c.up * (-2.0f * half / c.height);
  c.proj_x = 1.0f / (half * aspect);
  c.proj_y = 1.0f / half;
  c.pixel_size_per_depth = 2.0f * half / c.height;
  c.ortho_pixel_size = 2.0f * half / c.height;
  return c;
}

Camera Camera::Window(int x, int y, int w, int h) const {
  Camera c = *this;
  c.sheet_width = SheetWidth(), c.sheet_height = SheetHeight();
  c.window_x = window_x + x, c.window_y = window_y + y;
  c.width = w, c.height = h;
  return c;
}

Ray Camera::PrimaryRay(float px, float py) const { return Frame().PrimaryRay(px, py); }

glm::vec3 Camera::Project(const glm::vec3& world) const { return Frame().Project(world); }

float Camera::PixelWorldSize(float depth) const { return Frame().PixelWorldSize(depth); }

glm::vec3 Camera::CameraToWorld(const glm::vec3& v) const {
  return Right() * v.x + TrueUp() * v.y - Forward() * v.z;
}

bool ParseAxis(const std::string& text, glm::vec3* axis) {
  std::string s = text;
  float sign = 1.0f;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    sign = s[0] == '-' ? -1.0f : 1.0f;
    s = s.substr(1);
  }
  if (s == "x" || s == "X")
    *axis = glm::vec3(sign, 0, 0);
  else if (s == "y" || s == "Y")
    *axis = glm::vec3(0, sign, 0);
  else if (s == "z" || s == "Z")
    *axis = glm::vec3(0, 0, sign);
  else
    return false;
  return true;
}

Camera FrameModel(const Bounds3& bounds, float azimuth_deg, float elevation_deg, int width,
                  int height, float fov_deg, const glm::vec3& model_up) {
  Camera camera;
  camera.width = width;
  camera.height = height;
  camera.fov_deg = fov_deg;
  const glm::vec3 center = bounds.Center();
  const float radius = std::max(bounds.Radius(), 1e-6f);
  // Fit the bounding sphere into the narrower of the two fields of view, with a small margin.
  const float half_v = glm::radians(fov_deg) * 0.5f;
  const float half_h = std::atan(std::tan(half_v) * float(width) / float(height));
  const float distance = 1.05f * radius / std::sin(std::min(half_v, half_h));
  const float az = glm::radians(azimuth_deg), el = glm::radians(elevation_deg);
  // The model frame: `up` and a front axis perpendicular to it (+Z for a Y-up model, -Y for a
  // Z-up one, as 3D scanners and modelling tools store them).
  const glm::vec3 up = glm::normalize(model_up);
  const glm::vec3 front =
      std::abs(up.y) > 0.5f
          ? glm::vec3(0, 0, 1) * (up.y > 0 ? 1.0f : -1.0f)
          : (std::abs(up.z) > 0.5f ? glm::vec3(0, -1, 0) * (up.z > 0 ? 1.0f : -1.0f)
                                   : glm::vec3(0, 0, 1));
  const glm::vec3 right = glm::cross(up, front);
  const glm::vec3 horizontal = front * std::cos(az) + right * std::sin(az);
  const glm::vec3 offset = horizontal * std::cos(el) + up * std::sin(el);
  camera.target = center;
  camera.up = std::abs(std::cos(el)) < 1e-4f ? -horizontal * std::sin(el) : up;
  // Tighter than the bounding sphere: the nearest distance at which every corner of the box
  // projects inside the frame (with a 6% margin).
  camera.eye = center + offset * distance;
  const glm::vec3 f = camera.Forward(), r = camera.Right(), u = camera.TrueUp();
  const float tan_v = std::tan(half_v) * 0.94f, tan_h = std::tan(half_h) * 0.94f;
  float fit = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner(i & 1 ? bounds.hi.x : bounds.lo.x, i & 2 ? bounds.hi.y : bounds.lo.y,
                           i & 4 ? bounds.hi.z : bounds.lo.z);
    const glm::vec3 d = corner - center;
    const float z = -glm::dot(d, f);  // toward the camera
    fit =
        std::max({fit, z + std::abs(glm::dot(d, r)) / tan_h, z + std::abs(glm::dot(d, u)) / tan_v});
  }
  camera.eye = center + offset * std::min(distance, fit);
  return camera;
}

}  // namespace campelo
