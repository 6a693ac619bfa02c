// Pinhole or orthographic camera, auto-framing and orbiting (paper §3.4.1: the light is given in a
// reference view). Pixel coordinates: origin at the top-left corner of the image, x right, y down,
// pixel (i, j) covers [i, i+1) × [j, j+1). View depth: distance along the viewing axis, world
// units.
#pragma once

#include <cmath>
#include <glm/glm.hpp>
#include <string>

#include "render/scene/mesh.h"

namespace campelo {

struct Ray {
  glm::vec3 origin;
  glm::vec3 direction;  // unit length
};

// A camera's basis and projection constants, computed once per frame so that per-pixel and
// per-sample loops do no normalisation or trigonometry. Camera's own methods go through it, so
// both give bit-identical rays.
struct CameraFrame {
  glm::vec3 eye, forward, right, up;
  glm::vec3 d00, dx, dy;  // ray direction (perspective) or origin offset (ortho) at pixel (px, py):
                          // d00 + px * dx + py * dy
  bool ortho = false;
  float proj_x = 1, proj_y = 1;  // camera-space x, y (over depth when perspective) → pixel scale
  float width = 1, height = 1;   // the whole sheet's
  float window_x = 0, window_y = 0;  // the window's corner on the sheet (Camera::window_x, _y)
  float pixel_size_per_depth = 0, ortho_pixel_size = 0;

  Ray PrimaryRay(float px, float py) const {
    // px + window_x is exact for the sheet's half-pixel centres, so a window's rays are the
    // sheet's, bit for bit.
    const glm::vec3 v = d00 + (px + window_x) * dx + (py + window_y) * dy;
    if (ortho) return {eye + v, forward};
    return {eye, v * (1.0f / std::sqrt(glm::dot(v, v)))};
  }
  glm::vec3 Project(const glm::vec3& world) const {
    const glm::vec3 d = world - eye;
    const float x = glm::dot(d, right), y = glm::dot(d, up), z = glm::dot(d, forward);
    const float s = ortho ? 1.0f : 1.0f / z;
    return {(x * s * proj_x + 1.0f) * 0.5f * width - window_x,
            (1.0f - y * s * proj_y) * 0.5f * height - window_y, z};
  }
  float PixelWorldSize(float depth) const {
    return ortho ? ortho_pixel_size : depth * pixel_size_per_depth;
  }
};

struct Camera {
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fov_deg = 30.0f;      // vertical field of view (perspective)
  float ortho_height = 0.0f;  // > 0: orthographic with this view height in world units
  int width = 1024;           // the image's pixels (a window's, when it is a window of a sheet)
  int height = 1024;
  // A window of a larger sheet (a tile): the sheet's size, and where the window's top-left
  // pixel lies on it. 0 × 0: the image is the whole sheet. Rays, projections and the pixel size
  // are the sheet's; pixel coordinates are the window's.
  int sheet_width = 0, sheet_height = 0;
  int window_x = 0, window_y = 0;

  bool IsOrtho() const { return ortho_height > 0.0f; }
  int SheetWidth() const { return sheet_width > 0 ? sheet_width : width; }
  int SheetHeight() const { return sheet_height > 0 ? sheet_height : height; }
  // The window [x, x + w) × [y, y + h) of this camera's whole sheet.
  Camera Window(int x, int y, int w, int h) const;
  glm::vec3 Forward() const { return glm::normalize(target - eye); }
  glm::vec3 Right() const { return glm::normalize(glm::cross(Forward(), up)); }
  glm::vec3 TrueUp() const { return glm::cross(Right(), Forward()); }

  CameraFrame Frame() const;
  // The ray through image point (px, py).
  Ray PrimaryRay(float px, float py) const;
  // World point → (px, py, view depth).
  glm::vec3 Project(const glm::vec3& world) const;
  // World size of one pixel at the given view depth.
  float PixelWorldSize(float depth) const;
  // Camera-frame vector (x right, y up, z toward the viewer) → world.
  glm::vec3 CameraToWorld(const glm::vec3& v) const;
};

// The whole model in view: looks along -Z with +Y up, then orbits by azimuth (about the up
// axis, positive = camera moves to the right) and elevation (positive = camera moves up).
// model_up: the model's up axis (scans differ: +Y for Igea, +Z for Nefertiti); the reference
// view then looks at the model's front, perpendicular to that axis.
Camera FrameModel(const Bounds3& bounds, float azimuth_deg, float elevation_deg, int width,
                  int height, float fov_deg = 30.0f, const glm::vec3& model_up = {0, 1, 0});

}  // namespace campelo
