// campelo's public tier: the view of a render (paper §3.4.1, "Camera and light"): the camera —
// auto-framed and orbited, or explicit — and the reference camera in which the style's light
// direction is given, so that orbiting moves the camera while the light stays put. Messages name
// the fields ("view.fov_deg …").
#pragma once

#include <campelo/mesh.h>

#include <glm/glm.hpp>
#include <optional>
#include <string>

namespace campelo {

struct Camera;  // render/view/camera.h

struct View {
  int width = 1024, height = 1024;                  // pixels, each 8..16384
  std::optional<float> azimuth_deg, elevation_deg;  // orbit of the auto-framed view, degrees
  std::optional<glm::vec3> eye, target, up;         // explicit camera, world units
  float fov_deg = 30.0f;                            // vertical field of view, (0.5, 170)
  float ortho_height = 0.0f;                        // > 0: orthographic, world units
  glm::vec3 model_up{0.0f, 1.0f, 0.0f};             // the model's up axis for framing
  float default_elevation_deg = 0.0f;               // when elevation_deg is not given
  // The azimuth the style's light and hatch directions are given from (LightReferenceFor): 0,
  // the model's front, keeps the light fixed to the world as an orbit turns, as a draughtsman's
  // light stays where he put it; `--view auto` sets it to the azimuth it chooses, so the light
  // comes from the upper front-left of the view it shows.
  float light_azimuth_deg = 0.0f;

  // held_pixels: the pixels rendered at once, checked against the render limit
  // (CurrentLimits().max_render_mpx); 0: the whole view (a tiled render holds one window).
  bool IsValid(std::string* why, long long held_pixels = 0) const;
  // The camera, framed on `bounds` (render/view/camera.h). Throws InputError when up is parallel to
  // the view.
  Camera CameraFor(const Bounds3& bounds) const;
  // The frame of the style's light: the auto-framed view at azimuth light_azimuth_deg and
  // elevation 0 (at 0: looking along -Z, +Y up), or the explicit camera when one is given.
  Camera LightReferenceFor(const Bounds3& bounds) const;
  // The same view at `scale` times the size (at least 16 px a side): previews while dragging.
  View Scaled(float scale) const;
};

// Parses "+y", "-z", "x", ... into a unit axis; false when the text is not an axis.
bool ParseAxis(const std::string& text, glm::vec3* axis);

}  // namespace campelo
