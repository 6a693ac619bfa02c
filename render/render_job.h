// What `campelo render` and `campelo info` do, as library functions over an options struct, so
// that the executable stays a thin flag parser (and tests can call the same code).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/mesh_io.h"
#include "render/renderer.h"

namespace campelo {

struct CameraOptions {
  int width = 1024, height = 1024;
  std::optional<float> azimuth_deg, elevation_deg;  // orbit of the auto-framed view
  std::optional<glm::vec3> eye, target, up;         // explicit camera (replaces framing)
  float fov_deg = 30.0f;
  float ortho_height = 0.0f;             // > 0: orthographic
  glm::vec3 model_up{0.0f, 1.0f, 0.0f};  // the model's up axis for framing
  bool IsValid(std::string* why) const;
};

// The camera the options describe, and the reference camera the style's light is given in.
Camera MakeCamera(const CameraOptions& options, const Bounds3& bounds, float default_elevation_deg);
Camera MakeLightReference(const CameraOptions& options, const Bounds3& bounds);

struct RenderJobOptions {
  std::string mesh_path;                     // empty: the built-in default scene
  std::string output_path = "campelo.png";   // .png .jpg .tif .exr
  std::string passes_dir;                    // optional: every pass as an image
  std::string svg_path;                      // optional: visible object-space lines
  std::string style_path;                    // optional style JSON
  std::string preset;                        // optional preset (the style file's own preset wins)
  std::optional<glm::vec3> light_direction;  // optional override, reference camera frame
  CameraOptions camera;
  bool IsValid(std::string* why) const;
};

struct RenderJobSummary {
  std::string mesh_name;
  size_t triangles = 0;
  double load_ms = 0, bvh_ms = 0;
  StageTimings timings;
  size_t visible_segments = 0;
  std::vector<std::string> written;
};

// Loads, renders and writes. Throws InputError for bad input; nothing is written then.
RenderJobSummary RunRenderJob(const RenderJobOptions& options);

// Resolves the style the options ask for (file, then preset, then the campelo default).
Style ResolveStyle(const std::string& style_path, const std::string& preset);

}  // namespace campelo
