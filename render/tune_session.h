// The state behind `campelo tune` (the paper's Fig. 17 tool): a mesh, its BVH, the style and the
// view, changed by commands that both the window's keys, mouse and trackbars and a headless
// --script drive, so the two are one code path. The BVH and shadow map are reused while the mesh
// and light allow (render/renderer.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "render/mesh.h"
#include "render/renderer.h"
#include "render/style.h"

namespace campelo {

struct TuneView {
  float azimuth_deg = 0, elevation_deg = 0;  // orbit of the auto-framed view
  float fov_deg = 30;                        // zoom
  int width = 768, height = 768;
  glm::vec3 model_up{0, 1, 0};
};

class TuneSession {
 public:
  // mesh_path empty: the built-in scene. Throws InputError for bad input.
  TuneSession(const std::string& mesh_path, const Style& style, const TuneView& view);

  // One command: "orbit DAZ DEL", "zoom FACTOR", "light AZ EL" (degrees: image-plane angle and
  // elevation out of the picture plane, as calibrate/ reports them), "set KEY VALUE" (a dotted
  // style key, e.g. shading.ambient_brightness 0.5), "size WxH", "save STYLE.json",
  // "screenshot OUT.png", "reset", "quit". Throws InputError naming the command.
  void Execute(const std::string& command);
  bool quit_requested() const { return quit_; }

  // Renders the current state; scale < 1 renders smaller (while dragging).
  const Image& Render(float scale = 1.0f);
  const Style& style() const { return style_; }
  const TuneView& view() const { return view_; }
  // The `campelo render` flags that reproduce the current view with a saved style.
  std::string RenderFlags() const;
  // Every numeric style key with its value, for the trackbars.
  std::vector<std::pair<std::string, double>> NumericKeys() const;
  void SetKey(const std::string& dotted_key, double value);

 private:
  std::unique_ptr<Mesh> mesh_;
  std::unique_ptr<Renderer> renderer_;
  std::string mesh_path_;
  Style style_, initial_style_;
  TuneView view_, initial_view_;
  Image last_;
  bool quit_ = false;
};

}  // namespace campelo
