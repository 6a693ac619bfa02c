// `campelo render [MESH] -o OUT` and `campelo style defaults`.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "app/jobs/render_job.h"
#include "core/error.h"
#include "core/file_util.h"
#include "core/parse.h"
#include "render/style/style_schema.h"

namespace campelo::cli {
namespace {

nlohmann::json ByExampleJson(const ByExampleResult& e) {
  return {{"synthesis_width", e.synthesis_width},
          {"synthesis_height", e.synthesis_height},
          {"synthesis_scale", e.synthesis_scale},
          {"levels", e.levels},
          {"synthesis_ms", e.synthesis_ms},
          {"total_ms", e.total_ms},
          {"largest_copy_share", e.largest_copy_share},
          {"max_usage_ratio", e.max_usage_ratio},
          {"mean_patch_distance", e.mean_distance},
          {"notes", e.notes}};
}

}  // namespace

Action AddRenderCommand(CLI::App& app) {
  struct Flags {
    RenderJobOptions job;
    std::string size = "1024x1024", eye, target, up, light, model_up = "+y", seed, tile;
    ExemplarFlags exemplar;
    float azimuth = 0, elevation = 0;
    bool quiet = false, json = false, light_follows_view = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub =
      app.add_subcommand("render", "Render a mesh (or the built-in scene) in the Campelo style");
  sub->add_option("MESH", f->job.mesh_path,
                  "mesh file (.ply, .obj, .stl, .gltf, .glb); none: the built-in scene");
  sub->add_option("-o,--output", f->job.output_path, "output image (.png .jpg .tif .exr)")
      ->capture_default_str();
  sub->add_option("--passes", f->job.passes_dir,
                  "folder for every pass (lines, shading, shadow, mask, depth, normal)");
  sub->add_option("--svg", f->job.svg_path, "SVG of the visible object-space lines");
  sub->add_option("--style", f->job.style_path, "style JSON (see `campelo style defaults`)");
  AddPresetOption(sub, &f->job.preset, "the style to start from");
  sub->add_option("--size", f->size, "WIDTHxHEIGHT, or N for N×N")->capture_default_str();
  auto* az = sub->add_option("--azimuth", f->azimuth, "orbit about the up axis, degrees");
  auto* el = sub->add_option("--elevation", f->elevation, "orbit up/down, degrees");
  sub->add_option("--eye", f->eye, "explicit camera position x,y,z (replaces framing)");
  sub->add_option("--target", f->target, "camera target x,y,z (default: the model's centre)");
  sub->add_option("--up", f->up, "camera up x,y,z (default 0,1,0)");
  sub->add_option("--fov", f->job.view.fov_deg, "vertical field of view, degrees")
      ->capture_default_str();
  sub->add_option("--ortho", f->job.view.ortho_height,
                  "orthographic view of this height (world units)");
  sub->add_option("--model-up", f->model_up, "the model's up axis for framing: +y, +z, -x, ...")
      ->capture_default_str();
  sub->add_option(
      "--light", f->light,
      "direction toward the light x,y,z in the camera frame (x right, y up, z to the viewer)");
  sub->add_flag("--light-follows-view", f->light_follows_view,
                "turn the light with --azimuth (a turntable's back lit as its front); by default "
                "the light stays fixed to the reference view");
  sub->add_option("--seed", f->seed,
                  "the sheet's random seed (paper.seed): another piece of paper");
  sub->add_option("--tile", f->tile,
                  "render in tiles of N pixels a side, streamed to the file (print-size sheets "
                  "in bounded memory); 0: the whole sheet at once; default: tiles of 1024 above "
                  "2048x2048");
  sub->add_option("--view", f->job.view_choice,
                  "default view when no --azimuth or --eye: auto (the front, unless another "
                  "azimuth shows clearly more of the object) or front")
      ->check(CLI::IsMember({"auto", "front"}))
      ->capture_default_str();
  sub->add_option("--weld", f->job.load.weld_tolerance,
                  "weld vertices closer than this fraction of the mesh's size, so that patch "
                  "seams are not drawn as borders (0: exact duplicates only, -1: none)")
      ->capture_default_str();
  sub->add_flag("--reference", f->job.reference,
                "draw every stage in its plain form (render/reference/): the same image bit for "
                "bit, slower; to tell a stage's definition from its fast form");
  AddExemplarOptions(sub, &f->exemplar);
  auto* quiet = sub->add_flag("-q,--quiet", f->quiet, "print nothing but warnings and errors");
  sub->add_flag("--json", f->json, "print the summary (times, counts, files written) as JSON")
      ->excludes(quiet);
  return [sub, f, az, el]() {
    RenderJobOptions job = f->job;
    const ImageSize size = ParseSize("--size", f->size, 8, 16384);
    job.view.width = size.width, job.view.height = size.height;
    if (az->count()) job.view.azimuth_deg = f->azimuth;
    if (az->count() && f->light_follows_view) job.view.light_azimuth_deg = f->azimuth;
    if (el->count()) job.view.elevation_deg = f->elevation;
    job.view.eye = ParseOptionalVec3("--eye", f->eye);
    job.view.target = ParseOptionalVec3("--target", f->target);
    job.view.up = ParseOptionalVec3("--up", f->up);
    job.light_direction = ParseOptionalVec3("--light", f->light);
    if (!f->seed.empty()) job.seed = int(ParseInteger("--seed", f->seed, 0, 1000000));
    if (!f->tile.empty()) job.tile_px = int(ParseInteger("--tile", f->tile, 0, 16384));
    job.view.model_up = ParseModelUp(f->model_up);
    job.exemplar = f->exemplar.Parse();
    const RenderJobSummary s = RunRenderJob(job);
    const StageTimings& t = s.timings;
    if (f->quiet) return 0;
    if (f->json) {
      const nlohmann::json stages = {{"gbuffer", t.gbuffer_ms},
                                     {"shadow_map", t.shadow_map_ms},
                                     {"pcf", t.pcf_ms},
                                     {"shading", t.shading_ms},
                                     {"heightening", t.heightening_ms},
                                     {"hatching", t.hatching_ms},
                                     {"object_lines", t.object_lines_ms},
                                     {"image_lines", t.image_lines_ms},
                                     {"composite", t.composite_ms}};
      const nlohmann::json j = {
          {"mesh", s.mesh_name},
          {"triangles", s.triangles},
          {"width", job.view.width},
          {"height", job.view.height},
          {"load_ms", s.load_ms},
          {"bvh_ms", s.bvh_ms},
          {"frame_ms", t.total_ms},
          {"stage_ms", stages},
          {"visible_line_segments", s.visible_segments},
          {"heightening_strokes", s.heightening_strokes},
          {"tiles", s.tile_px ? nlohmann::json({{"tile_px", s.tile_px},
                                                {"columns", s.tiles_x},
                                                {"rows", s.tiles_y},
                                                {"margin_px", s.margin_px}})
                              : nlohmann::json(nullptr)},
          {"auto_azimuth_deg",
           s.auto_azimuth_deg ? nlohmann::json(*s.auto_azimuth_deg) : nlohmann::json(nullptr)},
          {"by_example", s.by_example ? ByExampleJson(*s.by_example) : nlohmann::json(nullptr)},
          {"written", s.written}};
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::printf("rendered %s (%zu triangles) at %dx%d\n", s.mesh_name.c_str(), s.triangles,
                job.view.width, job.view.height);
    std::printf("  load %.1f ms, BVH + adjacency %.1f ms, frame %.1f ms\n", s.load_ms, s.bvh_ms,
                t.total_ms);
    if (s.tile_px)
      std::printf("  in %d x %d tiles of %d px, each with a %d px margin (stages summed)\n",
                  s.tiles_x, s.tiles_y, s.tile_px, s.margin_px);
    std::printf(
        "  stages: gbuffer %.1f, shadow map %.1f, pcf %.1f, shading %.1f, heightening %.1f, "
        "hatching %.1f, object lines %.1f, image lines %.1f, composite %.1f ms\n",
        t.gbuffer_ms, t.shadow_map_ms, t.pcf_ms, t.shading_ms, t.heightening_ms, t.hatching_ms,
        t.object_lines_ms, t.image_lines_ms, t.composite_ms);
    std::printf("  %zu visible line segments, %zu heightening strokes\n", s.visible_segments,
                s.heightening_strokes);
    if (s.auto_azimuth_deg)
      std::printf(
          "  view: azimuth %.0f° (--view auto: the front shows less of the object; "
          "--view front or --azimuth to choose)\n",
          *s.auto_azimuth_deg);
    if (s.by_example) {
      const ByExampleResult& e = *s.by_example;
      std::printf(
          "  by example: synthesis %dx%d (1 px = %.2f render px), %d levels, %.0f ms of %.0f ms; "
          "largest copied chunk %.1f%% of the figure, busiest patch %.1fx its share\n",
          e.synthesis_width, e.synthesis_height, e.synthesis_scale, e.levels, e.synthesis_ms,
          e.total_ms, 100 * e.largest_copy_share, e.max_usage_ratio);
      for (const std::string& note : e.notes) std::printf("  note: %s\n", note.c_str());
    }
    for (const std::string& path : s.written) std::printf("  wrote %s\n", path.c_str());
    return 0;
  };
}

Action AddStyleCommand(CLI::App& app) {
  auto preset = std::make_shared<std::string>("campelo");
  CLI::App* sub = app.add_subcommand("style", "Style files");
  CLI::App* defaults = sub->add_subcommand("defaults", "Print the full default style JSON");
  CLI::App* keys =
      sub->add_subcommand("keys", "Every style key: default, range and meaning (Markdown)");
  CLI::App* schema = sub->add_subcommand(
      "schema", "The JSON Schema of a style file (docs/schemas/style.schema.json)");
  auto output = std::make_shared<std::string>();
  for (CLI::App* s : {defaults, keys, schema}) {
    AddPresetOption(s, preset.get(), "the preset");
    s->add_option("-o,--output", *output, "write to this file instead of standard output");
  }
  sub->require_subcommand(1);
  return [preset, keys, schema, output]() {
    if (!output->empty()) CheckMainOutputFile(*output);
    const Style style = PresetStyle(*preset);
    const std::string text = schema->parsed() ? StyleJsonSchema(style).dump(2) + "\n"
                             : keys->parsed() ? StyleKeysTable(style)
                                              : StyleToJson(style).dump(2) + "\n";
    if (output->empty())
      std::cout << text;
    else
      WriteTextAtomically(*output, text);
    return 0;
  };
}

}  // namespace campelo::cli
