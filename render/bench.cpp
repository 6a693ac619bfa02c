#include "render/bench.h"

#include <sys/resource.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>

#include "render/camera.h"
#include "render/error.h"
#include "render/mesh_io.h"
#include "render/procedural.h"
#include "render/renderer.h"
#include "render/subdivide.h"

namespace campelo {
namespace {

using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

BenchStat Summarise(std::vector<double> v) {
  BenchStat s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  s.min = v.front();
  s.max = v.back();
  return s;
}

}  // namespace

bool BenchOptions::IsValid(std::string* why) const {
  if (frames < 1 || frames > 10000) return *why = "--frames must be 1..10000", false;
  if (subdivide < 0 || subdivide > 4) return *why = "--subdivide must be 0..4", false;
  if (width < 8 || height < 8 || width > 16384 || height > 16384)
    return *why = "--size must be 8x8..16384x16384", false;
  glm::vec3 axis;
  if (!ParseAxis(model_up, &axis)) return *why = "--model-up must be an axis (+y, -z, ...)", false;
  return true;
}

BenchResult RunBench(const BenchOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError(why);
  BenchResult r;
  r.width = o.width, r.height = o.height, r.frames = o.frames;
  r.threads = tbb::this_task_arena::max_concurrency();
  auto start = Clock::now();
  Mesh mesh = o.mesh_path.empty() ? MakeDefaultScene() : LoadMesh(o.mesh_path);
  r.load_ms = Ms(start);
  r.mesh = o.mesh_path.empty() ? "built-in scene" : o.mesh_path;
  start = Clock::now();
  for (int i = 0; i < o.subdivide; ++i) mesh = SubdivideMidpoint(mesh);
  r.subdivide_ms = Ms(start);
  r.triangles = mesh.triangles.size();

  start = Clock::now();
  Renderer renderer(mesh);
  mesh.Edges();
  mesh.VertexNormals();
  r.bvh_ms = Ms(start);

  glm::vec3 up;
  ParseAxis(o.model_up, &up);
  const Style style;
  const Camera reference = FrameModel(renderer.bounds(), 0, 0, o.width, o.height, 30.0f, up);
  const glm::vec3 to_light = LightToWorld(style, reference);
  std::vector<double> frame, full, visibility;
  std::map<std::string, std::vector<double>> stages;
  std::vector<RayHit> hits;
  renderer.Render(reference, to_light, style);  // warm-up: page in, build the shadow map once
  for (int k = 0; k < o.frames; ++k) {
    const float azimuth =
        o.frames > 1 ? -0.5f * o.orbit_deg + o.orbit_deg * k / (o.frames - 1) : 0.0f;
    const Camera camera =
        FrameModel(renderer.bounds(), azimuth, 10.0f, o.width, o.height, 30.0f, up);
    start = Clock::now();
    renderer.TraceVisibility(camera, &hits);
    visibility.push_back(Ms(start));
    const StageTimings t = renderer.Render(camera, to_light, style).timings;
    frame.push_back(t.total_ms);
    renderer.InvalidateShadowMap();
    const StageTimings rebuilt = renderer.Render(camera, to_light, style).timings;
    full.push_back(rebuilt.total_ms);
    stages["gbuffer"].push_back(t.gbuffer_ms);
    stages["shadow_map"].push_back(rebuilt.shadow_map_ms);
    stages["pcf"].push_back(t.pcf_ms);
    stages["shading"].push_back(t.shading_ms);
    stages["object_lines"].push_back(t.object_lines_ms);
    stages["image_lines"].push_back(t.image_lines_ms);
    stages["composite"].push_back(t.composite_ms);
  }
  r.frame = Summarise(frame);
  r.frame_full = Summarise(full);
  r.visibility_only = Summarise(visibility);
  for (auto& [name, values] : stages) r.stages[name] = Summarise(values);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  r.peak_rss_mb = double(usage.ru_maxrss) / 1024.0;
  return r;
}

}  // namespace campelo
