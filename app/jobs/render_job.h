// The path-based render job behind `campelo render`: load the mesh and the style, render the
// view in memory (render/frame/renderer.h), write the image, the passes and the SVG. Tests call the
// same function the executable does.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/exemplar/by_example.h"
#include "render/frame/renderer.h"
#include "render/view/view.h"

namespace campelo {

struct RenderJobOptions {
  std::string mesh_path;  // empty: the built-in default scene
  MeshLoadOptions load;   // welding
  // "auto": the front view unless another azimuth shows clearly more (render/frame/view_choice.h);
  // "front": azimuth 0. Either only when no azimuth or explicit camera is given.
  std::string view_choice = "auto";
  std::string output_path = "campelo.png";   // .png .jpg .tif .exr
  std::string passes_dir;                    // optional: every pass as an image
  std::string svg_path;                      // optional: visible object-space lines
  std::string style_path;                    // optional style JSON
  std::string preset;                        // optional preset (the style file's own preset wins)
  std::optional<glm::vec3> light_direction;  // optional override, reference camera frame
  std::optional<int> seed;                   // optional override of paper.seed (0..1000000)
  // Tiles a side (render/frame/tiled_render.h); 0: the whole sheet at once; unset: tiles of
  // kAutoTilePx when the sheet is over kUntiledMaxPixels. A tiled sheet is streamed to the
  // output, so --passes and --svg (which need the whole sheet's buffers) need an untiled one.
  std::optional<int> tile_px;
  // Every stage in its plain form (render/reference/): the same image, bit for bit, slower.
  bool reference = false;
  // Drawing by example (render/exemplar/by_example.h): the render's marks made of this crop's.
  std::optional<ExemplarCrop> exemplar;
  View view;
  bool IsValid(std::string* why) const;
  int TilePx() const;  // the tile size this job renders with; 0: untiled
};

inline constexpr int kAutoTilePx = 1024;
inline constexpr long long kUntiledMaxPixels = 2048LL * 2048LL;

struct RenderJobSummary {
  std::string mesh_name;
  size_t triangles = 0;
  double load_ms = 0, bvh_ms = 0;
  StageTimings timings;
  size_t visible_segments = 0;
  size_t heightening_strokes = 0;         // the media model's white strokes
  std::optional<float> auto_azimuth_deg;  // set when --view auto turned away from the front
  int tile_px = 0, tiles_x = 0, tiles_y = 0, margin_px = 0;  // a tiled render (tile_px > 0)
  std::optional<ByExampleResult> by_example;                 // set when an exemplar was given
  std::vector<std::string> written;
};

// Loads, renders and writes. Throws InputError for bad input; nothing is written then.
RenderJobSummary RunRenderJob(const RenderJobOptions& options);

// The passes as the images `--passes DIR` writes: name → image (paper.png: the bare sheet, the
// paper colour under its texture, when the style has one).
std::vector<std::pair<std::string, Image>> PassImages(const RenderPasses& passes,
                                                      const glm::vec3& paper_color);

}  // namespace campelo
