#include "app/jobs/bench.h"

#include <sys/resource.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/memory_stats.h"
#include "core/timer.h"
#include "render/frame/renderer.h"
#include "render/scene/mesh_io.h"
#include "render/scene/procedural.h"
#include "render/scene/subdivide.h"
#include "render/view/camera.h"

namespace campelo {
namespace {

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
  if (frames < 1 || frames > 10000) return *why = "bench.frames must be 1..10000", false;
  if (subdivide < 0 || subdivide > 4) return *why = "bench.subdivide must be 0..4", false;
  if (!std::isfinite(orbit_deg)) return *why = "bench.orbit_deg must be finite", false;
  return view.IsValid(why);
}

BenchResult RunBench(const BenchOptions& o) {
  std::string why;
  if (!o.IsValid(&why)) throw InputError(why);
  BenchResult r;
  r.width = o.view.width, r.height = o.view.height, r.frames = o.frames;
  r.threads = tbb::this_task_arena::max_concurrency();
  constexpr double kMb = 1024.0 * 1024.0;
  ResetPeakRss();
  r.rss_start_mb = CurrentRssBytes() / kMb;
  Stopwatch clock;
  View view = o.view;
  Mesh mesh = LoadMeshForView(o.mesh_path, &view);
  r.load_ms = clock.LapMs();
  r.peak_load_mb = PeakRssBytes() / kMb;
  r.mesh = o.mesh_path.empty() ? "built-in scene" : o.mesh_path;
  for (int i = 0; i < o.subdivide; ++i) mesh = SubdivideMidpoint(mesh);
  r.subdivide_ms = clock.LapMs();
  r.triangles = mesh.triangles.size();
  if (o.subdivide > 0) {
    // SubdivideMidpoint reserves exactly, with the spare vertex that lets Embree read the
    // positions in place; a shrink would take it away.
    mesh.triangles.shrink_to_fit();
    ResetPeakRss();
  }

  Renderer renderer(mesh);
  renderer.UseReferenceStages(o.reference);
  mesh.Edges();
  mesh.VertexNormals();
  r.bvh_ms = clock.LapMs();
  const double before_frame_mb = CurrentRssBytes() / kMb;
  r.bytes_per_triangle =
      std::max(0.0, before_frame_mb - r.rss_start_mb) * kMb / std::max<size_t>(1, r.triangles);
  const double peak_before_frames_mb = PeakRssBytes() / kMb;
  ResetPeakRss();

  const Style style = ResolveStyle(o.style_path, o.preset);
  const Camera reference = view.LightReferenceFor(renderer.bounds());
  const glm::vec3 to_light = LightToWorld(style, reference);
  std::vector<double> frame, full, visibility;
  std::map<std::string, std::vector<double>> stages;
  const auto camera_of_frame = [&](int k) {
    View frame_view = view;
    frame_view.azimuth_deg =
        o.frames > 1 ? -0.5f * o.orbit_deg + o.orbit_deg * k / (o.frames - 1) : 0.0f;
    frame_view.elevation_deg = 10.0f;
    return frame_view.CameraFor(renderer.bounds());
  };
  {
    // The visibility-only frames first, before the renderer allocates its passes, so that their
    // hit buffer (16 B per pixel) is not counted in the styled frames' peak: a renderer that only
    // traced would not hold both.
    std::vector<RayHit> hits;
    renderer.TraceVisibility(camera_of_frame(0), &hits);  // warm-up: page the BVH in
    for (int k = 0; k < o.frames; ++k) {
      Stopwatch visibility_clock;
      renderer.TraceVisibility(camera_of_frame(k), &hits);
      visibility.push_back(visibility_clock.ElapsedMs());
    }
  }
  // Warm-up: page in, build the shadow map once.
  renderer.Render(reference, to_light, style, &reference);
  for (int k = 0; k < o.frames; ++k) {
    const Camera camera = camera_of_frame(k);
    const StageTimings t = renderer.Render(camera, to_light, style, &reference).timings;
    frame.push_back(t.total_ms);
    renderer.InvalidateShadowMap();
    const StageTimings rebuilt = renderer.Render(camera, to_light, style, &reference).timings;
    full.push_back(rebuilt.total_ms);
    stages["gbuffer"].push_back(t.gbuffer_ms);
    stages["shadow_map"].push_back(rebuilt.shadow_map_ms);
    stages["pcf"].push_back(t.pcf_ms);
    stages["shading"].push_back(t.shading_ms);
    stages["heightening"].push_back(t.heightening_ms);
    stages["hatching"].push_back(t.hatching_ms);
    stages["object_lines"].push_back(t.object_lines_ms);
    stages["image_lines"].push_back(t.image_lines_ms);
    stages["composite"].push_back(t.composite_ms);
  }
  if (o.exemplar) {
    const Exemplar exemplar = LoadExemplar(*o.exemplar);
    r.exemplar_width = exemplar.rgb.width, r.exemplar_height = exemplar.rgb.height;
    // How much the drawing changes from one frame of the orbit to the next, cold and coherent.
    auto change = [](const Image& a, const Image& b) {
      double sum = 0;
      for (size_t i = 0; i < a.pixels.size(); ++i) sum += std::abs(a.pixels[i] - b.pixels[i]);
      return sum / std::max<size_t>(1, a.pixels.size());
    };
    std::vector<double> by_example, synthesis;
    double cold_change = 0, coherent_change = 0;
    Image last;
    ResetPeakRss();
    for (int k = 0; k < o.frames; ++k) {
      Stopwatch by_example_clock;
      const RenderPasses& passes = renderer.Render(camera_of_frame(k), to_light, style, &reference);
      ByExampleResult drawn = RenderByExample(passes, style, exemplar);
      by_example.push_back(by_example_clock.ElapsedMs());
      synthesis.push_back(drawn.synthesis_ms);
      r.synthesis_width = drawn.synthesis_width, r.synthesis_height = drawn.synthesis_height;
      if (k > 0) cold_change += change(drawn.image, last) / (o.frames - 1);
      last = std::move(drawn.image);
    }
    // The same orbit again, each frame seeded by the previous one's field (the turntable mode).
    std::vector<double> coherent;
    std::optional<ExemplarCoherence> previous;
    for (int k = 0; k < o.frames; ++k) {
      const RenderPasses& passes = renderer.Render(camera_of_frame(k), to_light, style, &reference);
      Stopwatch coherent_clock;
      ByExampleResult drawn =
          RenderByExample(passes, style, exemplar, previous ? &*previous : nullptr);
      if (k > 0) {  // the first frame is a cold one
        coherent.push_back(coherent_clock.ElapsedMs() + passes.timings.total_ms);
        coherent_change += change(drawn.image, last) / (o.frames - 1);
      }
      last = std::move(drawn.image);
      previous = std::move(drawn.coherence);
    }
    if (!coherent.empty()) r.coherent_frame = Summarise(coherent);
    r.coherent_change = coherent_change, r.cold_change = cold_change;
    r.by_example_frame = Summarise(by_example);
    r.synthesis = Summarise(synthesis);
    r.by_example_peak_mb = PeakRssBytes() / kMb;
  }
  r.frame = Summarise(frame);
  r.frame_full = Summarise(full);
  r.visibility_only = Summarise(visibility);
  for (auto& [name, values] : stages) r.stages[name] = Summarise(values);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  r.peak_rss_mb = double(usage.ru_maxrss) / 1024.0;
  const double peak_frames_mb = PeakRssBytes() / kMb;
  r.frame_buffers_mb = std::max(0.0, peak_frames_mb - before_frame_mb);
  r.peak_render_mb = std::max(peak_before_frames_mb, peak_frames_mb);
  return r;
}

}  // namespace campelo
