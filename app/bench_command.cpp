// `campelo bench MESH [...]` and `campelo mesh subdivide IN OUT`.
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "app/jobs/bench.h"
#include "core/file_util.h"
#include "core/parse.h"
#include "render/scene/mesh_io.h"
#include "render/scene/subdivide.h"

namespace campelo::cli {

Action AddBenchCommand(CLI::App& app) {
  struct Flags {
    BenchOptions options;
    std::string size = "1024x1024", model_up = "+y";
    ExemplarFlags exemplar;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub =
      app.add_subcommand("bench", "Time the full style over an orbit (medians of K frames)");
  sub->add_option("MESH", f->options.mesh_path, "mesh file; none: the built-in scene");
  sub->add_option("--subdivide", f->options.subdivide, "rounds of 1-to-4 splitting first")
      ->capture_default_str();
  sub->add_option("--size", f->size, "WIDTHxHEIGHT, or N for N×N")->capture_default_str();
  sub->add_option("--frames", f->options.frames, "frames of the orbit")->capture_default_str();
  sub->add_option("--model-up", f->model_up, "the model's up axis")->capture_default_str();
  AddPresetOption(sub, &f->options.preset, "the style timed")->capture_default_str();
  sub->add_option("--style", f->options.style_path, "style JSON (wins over --preset)");
  sub->add_flag("--reference", f->options.reference,
                "time the plain form of every stage (render/reference/), not the fast path");
  AddExemplarOptions(sub, &f->exemplar);
  sub->add_flag("--json", f->json, "print JSON");
  return [f]() {
    BenchOptions o = f->options;
    o.exemplar = f->exemplar.Parse();
    const ImageSize size = ParseSize("--size", f->size, 8, 16384);
    o.view.width = size.width, o.view.height = size.height;
    o.view.model_up = ParseModelUp(f->model_up);
    const BenchResult r = RunBench(o);
    auto stat = [](const BenchStat& s) {
      return nlohmann::json{{"median", s.median}, {"min", s.min}, {"max", s.max}};
    };
    if (f->json) {
      nlohmann::json stages = nlohmann::json::object();
      for (const auto& [name, s] : r.stages) stages[name + "_ms"] = stat(s);
      nlohmann::json j{{"mesh", r.mesh},
                       {"triangles", r.triangles},
                       {"threads", r.threads},
                       {"width", r.width},
                       {"height", r.height},
                       {"frames", r.frames},
                       {"load_ms", r.load_ms},
                       {"subdivide_ms", r.subdivide_ms},
                       {"bvh_ms", r.bvh_ms},
                       {"frame_ms_median", r.frame.median},
                       {"frame_ms", stat(r.frame)},
                       {"frame_full_ms_median", r.frame_full.median},
                       {"frame_full_ms", stat(r.frame_full)},
                       {"visibility_only_ms_median", r.visibility_only.median},
                       {"visibility_only_ms", stat(r.visibility_only)},
                       {"style_over_visibility", r.frame.median / r.visibility_only.median},
                       {"stages", stages},
                       {"peak_rss_mb", r.peak_rss_mb},
                       {"rss_start_mb", r.rss_start_mb},
                       {"peak_load_mb", r.peak_load_mb},
                       {"peak_render_mb", r.peak_render_mb},
                       {"frame_buffers_mb", r.frame_buffers_mb},
                       {"bytes_per_triangle", r.bytes_per_triangle}};
      if (o.exemplar) {
        const double mp = double(r.width) * r.height / 1e6;
        j["by_example"] = {
            {"frame_ms", stat(r.by_example_frame)},
            {"synthesis_ms", stat(r.synthesis)},
            {"coherent_frame_ms", stat(r.coherent_frame)},
            {"coherent_over_cold", r.coherent_frame.median / r.by_example_frame.median},
            {"frame_to_frame_change", {{"cold", r.cold_change}, {"coherent", r.coherent_change}}},
            {"ms_per_megapixel", r.by_example_frame.median / mp},
            {"synthesis_size", {r.synthesis_width, r.synthesis_height}},
            {"exemplar_size", {r.exemplar_width, r.exemplar_height}},
            {"peak_rss_mb", r.by_example_peak_mb}};
      }
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::printf("%s: %zu triangles, %dx%d, %d frames, %d threads\n", r.mesh.c_str(), r.triangles,
                r.width, r.height, r.frames, r.threads);
    std::printf(
        "  load %.0f ms, subdivide %.0f ms, BVH + adjacency + normals %.0f ms, peak RSS %.0f MB\n",
        r.load_ms, r.subdivide_ms, r.bvh_ms, r.peak_rss_mb);
    std::printf(
        "  memory: %.0f MB at start, peak %.0f MB reading the mesh, %.0f MB with BVH and frames "
        "(mesh, BVH and derived data %.0f B per triangle; frames %.0f MB above them)\n",
        r.rss_start_mb, r.peak_load_mb, r.peak_render_mb, r.bytes_per_triangle, r.frame_buffers_mb);
    std::printf("  %-28s %9s %9s %9s\n", "", "median", "min", "max");
    auto row = [](const char* name, const BenchStat& s) {
      std::printf("  %-28s %9.1f %9.1f %9.1f ms\n", name, s.median, s.min, s.max);
    };
    row("frame (shadow map reused)", r.frame);
    row("frame (shadow map rebuilt)", r.frame_full);
    row("visibility only", r.visibility_only);
    std::printf("  stages (shading and lines run side by side: their times overlap)\n");
    for (const auto& [name, s] : r.stages) row(("  " + name).c_str(), s);
    std::printf("  frame / visibility only = %.2f\n", r.frame.median / r.visibility_only.median);
    if (o.exemplar) {
      std::printf("  by example (exemplar %dx%d, synthesis %dx%d):\n", r.exemplar_width,
                  r.exemplar_height, r.synthesis_width, r.synthesis_height);
      row("  frame and drawing by example", r.by_example_frame);
      row("  synthesis", r.synthesis);
      row("  turntable frame (coherent)", r.coherent_frame);
      std::printf(
          "    coherent / cold = %.2f; mean change between frames %.4f cold, %.4f coherent\n",
          r.coherent_frame.median / r.by_example_frame.median, r.cold_change, r.coherent_change);
      std::printf("    %.0f ms per megapixel of the frame; peak RSS over these frames %.0f MB\n",
                  r.by_example_frame.median / (double(r.width) * r.height / 1e6),
                  r.by_example_peak_mb);
    }
    return 0;
  };
}

Action AddMeshCommand(CLI::App& app) {
  struct Flags {
    std::string in, out;
    int rounds = 1;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* mesh = app.add_subcommand("mesh", "Mesh utilities");
  mesh->require_subcommand(1);
  CLI::App* sub = mesh->add_subcommand(
      "subdivide", "1-to-4 midpoint subdivision, written in the format OUT names");
  sub->add_option("IN", f->in, "input mesh")->required();
  sub->add_option("OUT", f->out, "output .ply (binary), .obj or .stl (binary)")->required();
  sub->add_option("--rounds", f->rounds, "rounds of splitting (each ×4 the triangles)")
      ->check(CLI::Range(1, 4));
  return [f]() {
    CheckMeshOutputPath(f->out);
    Mesh out = LoadMesh(f->in);
    // Each round's input is released before the next one (a 17M-triangle result keeps one
    // 4M-triangle mesh beside it, not every generation).
    for (int r = 0; r < f->rounds; ++r) out = SubdivideMidpoint(out);
    WriteMesh(out, f->out);
    std::printf("wrote %s: %zu vertices, %zu triangles\n", f->out.c_str(), out.positions.size(),
                out.triangles.size());
    return 0;
  };
}

}  // namespace campelo::cli
