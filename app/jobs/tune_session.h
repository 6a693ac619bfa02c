// The state behind `campelo tune` (the paper's Fig. 17 tool): a mesh, its BVH, the style and the
// view, changed by commands that both the window's keys, mouse and trackbars and a headless
// --script drive, so the two are one code path. The BVH and shadow map are reused while the mesh
// and light allow (render/frame/renderer.h).
#pragma once

#include <campelo/style.h>

#include <memory>
#include <string>
#include <vector>

#include "render/frame/renderer.h"
#include "render/scene/mesh.h"
#include "render/view/view.h"

namespace campelo {

class TuneSession {
 public:
  // mesh_path empty: the built-in scene. Throws InputError for bad input.
  // The view's azimuth and elevation (default 0 and the mesh's default elevation) are the orbit.
  TuneSession(const std::string& mesh_path, const Style& style, const View& view);

  // One command: "orbit DAZ DEL", "zoom FACTOR", "light AZ EL" (degrees: image-plane angle and
  // elevation out of the picture plane, as calibrate/ reports them), "set KEY VALUE" (a dotted
  // style key, e.g. shading.ambient_brightness 0.5), "size WxH", "save STYLE.json",
  // "screenshot OUT.png", "reset", "quit". Throws InputError naming the command.
  void Execute(const std::string& command);
  // Every line parsed and checked (numbers, keys, ranges, output paths) without effect: a script
  // fails before the window opens. Throws InputError naming the first bad line.
  void CheckScript(const std::vector<std::string>& script);
  bool quit_requested() const { return quit_; }

  // Renders the current state; scale < 1 renders smaller (while dragging).
  const Image& Render(float scale = 1.0f);
  const Style& style() const { return style_; }
  const View& view() const { return view_; }
  // The `campelo render` flags that reproduce the current view with a saved style.
  std::string RenderFlags() const;
  // The file that holds the current style: the last `save` target when nothing changed since,
  // else empty. `start_style_file` (the --style the session began from) counts while the style
  // is still the initial one.
  std::string SavedStyleFile(const std::string& start_style_file) const;
  // A scalar style key (render/style/style_schema.h); InputError naming the key when out of range.
  void SetKey(const std::string& dotted_key, double value);

 private:
  std::unique_ptr<Mesh> mesh_;
  std::unique_ptr<Renderer> renderer_;
  std::string mesh_path_;
  Style style_, initial_style_;
  View view_, initial_view_;
  Image last_;
  std::string saved_file_, saved_json_;  // the last save: its path and the style it wrote
  bool quit_ = false;
  bool dry_run_ = false;  // CheckScript: parse, change nothing outside the session
};

}  // namespace campelo
