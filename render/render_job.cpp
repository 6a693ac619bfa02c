#include "render/render_job.h"

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "render/error.h"
#include "render/file_util.h"
#include "render/procedural.h"
#include "render/svg_writer.h"

namespace campelo {
namespace {

double MsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

bool IsImageExtension(const std::string& ext) {
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff" ||
         ext == ".exr";
}

void CheckOutputFolder(const std::string& path) {
  const std::filesystem::path p(path);
  std::error_code ec;
  if (p.has_parent_path() && !std::filesystem::is_directory(p.parent_path(), ec)) {
    throw FileError(path, "the output folder does not exist");
  }
}

}  // namespace

bool CameraOptions::IsValid(std::string* why) const {
  if (width < 8 || height < 8 || width > 16384 || height > 16384) {
    *why = "--size must be between 8x8 and 16384x16384";
    return false;
  }
  if (!(fov_deg > 0.5f && fov_deg < 170.0f)) {
    *why = "--fov must be between 0.5 and 170 degrees";
    return false;
  }
  if (ortho_height < 0.0f) {
    *why = "--ortho must be positive";
    return false;
  }
  if (eye && target && glm::length(*eye - *target) < 1e-9f) {
    *why = "--eye and --target must differ";
    return false;
  }
  if (up && glm::length(*up) < 1e-9f) {
    *why = "--up must not be the zero vector";
    return false;
  }
  return true;
}

Camera MakeCamera(const CameraOptions& o, const Bounds3& bounds, float default_elevation_deg) {
  Camera camera = FrameModel(bounds, o.azimuth_deg.value_or(0.0f),
                             o.elevation_deg.value_or(default_elevation_deg), o.width, o.height,
                             o.fov_deg, o.model_up);
  if (o.eye) {
    camera.eye = *o.eye;
    camera.target = o.target.value_or(bounds.Center());
    camera.up = o.up.value_or(glm::vec3(0, 1, 0));
    if (glm::length(glm::cross(camera.Forward(), camera.up)) < 1e-6f) {
      throw InputError("--up is parallel to the viewing direction");
    }
  } else {
    if (o.target) camera.target = *o.target;
  }
  if (o.ortho_height > 0.0f) camera.ortho_height = o.ortho_height;
  return camera;
}

Camera MakeLightReference(const CameraOptions& o, const Bounds3& bounds) {
  if (o.eye) return MakeCamera(o, bounds, 0.0f);
  return FrameModel(bounds, 0.0f, 0.0f, o.width, o.height, o.fov_deg, o.model_up);
}

bool RenderJobOptions::IsValid(std::string* why) const {
  if (!camera.IsValid(why)) return false;
  if (!IsImageExtension(LowerExtension(output_path))) {
    *why = output_path + ": unsupported image format (use .png, .jpg, .tif or .exr)";
    return false;
  }
  if (!svg_path.empty() && LowerExtension(svg_path) != ".svg") {
    *why = svg_path + ": --svg needs a .svg file name";
    return false;
  }
  if (light_direction && glm::length(*light_direction) < 1e-9f) {
    *why = "--light must not be the zero vector";
    return false;
  }
  return true;
}

Style ResolveStyle(const std::string& style_path, const std::string& preset) {
  Style style = PresetStyle(preset.empty() ? "campelo" : preset);
  if (!style_path.empty()) {
    nlohmann::json root = nlohmann::json::parse(ReadWholeFile(style_path), nullptr, false);
    if (root.is_discarded()) throw FileError(style_path, "not valid JSON");
    if (!preset.empty() && !root.contains("preset")) root["preset"] = preset;
    style = StyleFromJson(root, style_path);
  }
  return style;
}

RenderJobSummary RunRenderJob(const RenderJobOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  CheckOutputFolder(options.output_path);
  if (!options.svg_path.empty()) CheckOutputFolder(options.svg_path);
  Style style = ResolveStyle(options.style_path, options.preset);
  if (options.light_direction) style.light.direction = glm::normalize(*options.light_direction);

  RenderJobSummary summary;
  auto start = std::chrono::steady_clock::now();
  const bool builtin = options.mesh_path.empty();
  const Mesh mesh = builtin ? MakeDefaultScene() : LoadMesh(options.mesh_path);
  summary.mesh_name =
      builtin ? "built-in scene (box and sphere on a ground square)" : options.mesh_path;
  summary.triangles = mesh.triangles.size();
  summary.load_ms = MsSince(start);

  start = std::chrono::steady_clock::now();
  Renderer renderer(mesh);
  mesh.Edges();  // adjacency is part of the scene set-up, like the BVH
  summary.bvh_ms = MsSince(start);

  const Camera camera =
      MakeCamera(options.camera, renderer.bounds(), builtin ? kDefaultSceneElevationDeg : 0.0f);
  const glm::vec3 to_light =
      LightToWorld(style, MakeLightReference(options.camera, renderer.bounds()));
  const RenderPasses& passes = renderer.Render(camera, to_light, style);
  summary.timings = passes.timings;
  summary.visible_segments = passes.visible_lines.segments.size();

  if (!options.passes_dir.empty()) {
    std::filesystem::create_directories(options.passes_dir);
    const std::filesystem::path dir(options.passes_dir);
    const int w = camera.width, h = camera.height;
    auto write = [&](const Image& image, const char* name) {
      const std::string path = (dir / name).string();
      WriteImage(image, path);
      summary.written.push_back(path);
    };
    write(LineTone(passes.geometry_coverage), "lines_geometry.png");
    write(LineTone(passes.normal_depth_strength), "lines_normal_depth.png");
    write(passes.lines, "lines.png");
    write(passes.shading, "shading.png");
    write(passes.shadow, "shadow.png");
    write(CoverageMask(passes.gbuffer), "mask.png");
    Image depth(w, h, 1), normal(w, h, 3);
    for (size_t i = 0; i < depth.pixels.size(); ++i) {
      depth.pixels[i] = passes.gbuffer.depth[i];
      for (int c = 0; c < 3; ++c) normal.pixels[i * 3 + c] = passes.gbuffer.normal[i][c];
    }
    write(depth, "depth.exr");
    write(normal, "normal.exr");
  }
  if (!options.svg_path.empty()) {
    WriteSvg(passes.visible_lines, camera.width, camera.height,
             ScaledLineWidth(style.lines, camera.height), options.svg_path);
    summary.written.push_back(options.svg_path);
  }
  WriteImage(passes.final_image, options.output_path);
  summary.written.push_back(options.output_path);
  return summary;
}

}  // namespace campelo
