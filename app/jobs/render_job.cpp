#include "app/jobs/render_job.h"

#include <filesystem>

#include "core/error.h"
#include "core/file_util.h"
#include "core/timer.h"
#include "render/frame/tiled_render.h"
#include "render/frame/view_choice.h"
#include "render/output/svg_writer.h"

namespace campelo {
bool RenderJobOptions::IsValid(std::string* why) const {
  const int tile = TilePx();
  if (tile_px && tile != 0) {
    TiledRenderOptions tiles;
    tiles.tile_px = tile;
    if (!tiles.IsValid(why)) return false;
  }
  // A tiled render holds one window, at least the tile (its margins follow from the style: the
  // job checks the whole window once the style is read).
  const long long core =
      tile > 0 ? (long long)std::min(view.width, tile) * std::min(view.height, tile) : 0;
  if (!view.IsValid(why, core)) return false;
  if (!IsImageExtension(LowerExtension(output_path))) {
    *why = output_path + ": unsupported image format (use .png, .jpg, .tif or .exr)";
    return false;
  }
  if (!svg_path.empty() && LowerExtension(svg_path) != ".svg") {
    *why = svg_path + ": svg_path needs a .svg file name";
    return false;
  }
  if (light_direction &&
      !(glm::length(*light_direction) > 1e-9f && std::isfinite(glm::length(*light_direction)))) {
    *why = "light_direction must be a finite, non-zero vector";
    return false;
  }
  if (seed && (*seed < 0 || *seed > 1000000)) {
    *why = "seed must be between 0 and 1000000";
    return false;
  }
  if (tile > 0 && (!passes_dir.empty() || !svg_path.empty())) {
    *why = std::string(passes_dir.empty() ? "--svg" : "--passes") +
           " needs the whole sheet in memory: render at most 2048x2048 pixels, or give --tile 0";
    return false;
  }
  if (tile > 0 && exemplar) {
    *why =
        "--exemplar needs the whole sheet in memory: render at most 2048x2048 pixels, or give "
        "--tile 0";
    return false;
  }
  return true;
}

int RenderJobOptions::TilePx() const {
  if (tile_px) return *tile_px;
  return (long long)view.width * view.height > kUntiledMaxPixels ? kAutoTilePx : 0;
}

std::vector<std::pair<std::string, Image>> PassImages(const RenderPasses& passes,
                                                      const glm::vec3& paper_color) {
  const int w = passes.final_image.width, h = passes.final_image.height;
  Image depth(w, h, 1), normal(w, h, 3);
  for (size_t i = 0; i < depth.pixels.size(); ++i) {
    depth.pixels[i] = passes.gbuffer.depth[i];
    for (int c = 0; c < 3; ++c) normal.pixels[i * 3 + c] = passes.gbuffer.normal[i][c];
  }
  std::vector<std::pair<std::string, Image>> images = {
      {"lines_geometry.png", LineTone(passes.geometry_coverage)},
      {"lines_normal_depth.png", LineTone(passes.normal_depth_strength)},
      {"lines.png", passes.lines},
      {"shading.png", passes.shading},
      {"shadow.png", passes.shadow},
      {"mask.png", CoverageMask(passes.gbuffer)},
      {"depth.exr", std::move(depth)},
      {"normal.exr", std::move(normal)}};
  // The media: wash density as the pigment on white (dark = dense), the white laid as white on
  // black.
  if (!passes.wash.pixels.empty()) {
    images.emplace_back("wash.png", LineTone(passes.wash));
    images.emplace_back("heightening.png", passes.heightening);
    images.emplace_back("hatching.png", LineTone(passes.hatching));  // ink on white
  }
  if (!passes.paper.pixels.empty()) {
    // The bare sheet: the paper colour under its texture (one factor per pixel unless foxed).
    const Image& factors = passes.paper;
    Image sheet(factors.width, factors.height, 3);
    for (size_t i = 0; i < sheet.pixels.size(); ++i)
      sheet.pixels[i] = factors.pixels[factors.channels == 3 ? i : i / 3] * paper_color[i % 3];
    images.emplace_back("paper.png", std::move(sheet));
  }
  return images;
}

RenderJobSummary RunRenderJob(const RenderJobOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  CheckOutputFile(options.output_path);
  if (!options.svg_path.empty()) CheckOutputFile(options.svg_path);
  if (!options.passes_dir.empty()) CheckOutputDir(options.passes_dir);
  Style style = ResolveStyle(options.style_path, options.preset);
  // The exemplar is read before the render so that a bad crop costs no frame.
  std::optional<Exemplar> exemplar;
  if (options.exemplar) exemplar = LoadExemplar(*options.exemplar);
  if (options.light_direction) style.light.direction = glm::normalize(*options.light_direction);
  if (options.seed) style.paper.seed = *options.seed;

  RenderJobSummary summary;
  Stopwatch clock;
  View view = options.view;
  const Mesh mesh = LoadMeshForView(options.mesh_path, &view, options.load);
  summary.mesh_name = MeshDescription(options.mesh_path);
  summary.triangles = mesh.triangles.size();
  summary.load_ms = clock.LapMs();

  Renderer renderer(mesh);
  renderer.UseReferenceStages(options.reference);
  mesh.Edges();  // adjacency is part of the scene set-up, like the BVH
  summary.bvh_ms = clock.LapMs();

  if (options.view_choice == "auto" && !view.azimuth_deg && !view.eye &&
      !options.mesh_path.empty()) {
    const AutoView chosen = ChooseAutoView(renderer, view);
    if (!chosen.front_kept) {
      view.azimuth_deg = chosen.azimuth_deg;
      view.light_azimuth_deg = chosen.azimuth_deg;  // light and view chosen together
      summary.auto_azimuth_deg = chosen.azimuth_deg;
    }
  }
  const int tile = options.TilePx();
  if (tile > 0) {
    const Camera camera = view.CameraFor(renderer.bounds());
    const Camera reference = view.LightReferenceFor(renderer.bounds());
    const glm::vec3 light = LightToWorld(style, reference);
    TiledRenderOptions tiles;
    tiles.tile_px = tile;
    TiledRenderSummary plan = PlanTiles(camera, style, tiles);
    const int side = tile + 2 * plan.margin_px;
    if (!view.IsValid(&why, (long long)std::min(view.width, side) * std::min(view.height, side)))
      throw InputError(why);
    WriteImageInBands(
        options.output_path, camera.width, camera.height, 3, [&](int y0, Image* band) {
          return RenderTileRow(renderer, camera, light, style, &reference, y0 / tile, &plan, band);
        });
    summary.timings = plan.timings;
    summary.visible_segments = plan.visible_segments;
    summary.heightening_strokes = plan.heightening_strokes;
    summary.tile_px = tile, summary.tiles_x = plan.tiles_x, summary.tiles_y = plan.tiles_y;
    summary.margin_px = plan.margin_px;
    summary.written.push_back(options.output_path);
    return summary;
  }
  const RenderPasses& passes = renderer.Render(view, style);
  summary.timings = passes.timings;
  if (exemplar) summary.by_example = RenderByExample(passes, style, *exemplar);
  summary.visible_segments = passes.visible_lines.segments.size();
  summary.heightening_strokes = passes.heightening_strokes.size();

  if (!options.passes_dir.empty()) {
    std::filesystem::create_directories(options.passes_dir);
    for (const auto& [name, image] : PassImages(passes, style.paper.color)) {
      const std::string path = (std::filesystem::path(options.passes_dir) / name).string();
      WriteImage(image, path);
      summary.written.push_back(path);
    }
    if (summary.by_example) {  // both sides' guides and the field, at the synthesis scale
      const std::filesystem::path dir = std::filesystem::path(options.passes_dir) / "exemplar";
      std::filesystem::create_directories(dir);
      summary.by_example->pictures.emplace_back("procedural.png", passes.final_image);
      for (const auto& [name, image] : summary.by_example->pictures) {
        const std::string path = (dir / name).string();
        WriteImage(image, path);
        summary.written.push_back(path);
      }
    }
  }
  if (!options.svg_path.empty()) {
    WriteSvg(passes.visible_lines, view.width, view.height,
             ScaledLineWidth(style.lines, view.height), options.svg_path,
             passes.heightening_strokes, style.heightening.color,
             style.pen.enabled && style.lines.enabled ? &passes.pen_strokes : nullptr);
    summary.written.push_back(options.svg_path);
  }
  WriteImage(summary.by_example ? summary.by_example->image : passes.final_image,
             options.output_path);
  summary.written.push_back(options.output_path);
  return summary;
}

}  // namespace campelo
