// The benchmark behind `campelo bench`: frame times of the full style over a camera orbit with the
// light fixed, medians of K frames, with the bare visibility pass timed in the same run so that the
// ratio is measured, not assumed.
#pragma once

#include <campelo/style.h>

#include <map>
#include <string>

#include "render/exemplar/by_example.h"
#include "render/view/view.h"

namespace campelo {

struct BenchOptions {
  std::string mesh_path;  // empty: the built-in scene
  int subdivide = 0;      // rounds of 1-to-4 splitting before the run
  View view;              // size, field of view and model up; frames orbit it at 10° elevation
  int frames = 10;
  float orbit_deg = 40.0f;         // azimuth swept over the K frames
  std::string preset = "campelo";  // the style timed (a style file's path wins)
  std::string style_path;
  bool reference = false;  // time the plain form of every stage (render/reference/)
  // Also time drawing by example from this crop (render/exemplar/by_example.h) on each frame.
  std::optional<ExemplarCrop> exemplar;
  bool IsValid(std::string* why) const;
};

struct BenchStat {
  double median = 0, min = 0, max = 0;
};

struct BenchResult {
  std::string mesh;
  size_t triangles = 0;
  int threads = 0;
  int width = 0, height = 0, frames = 0;
  double load_ms = 0, subdivide_ms = 0, bvh_ms = 0;
  BenchStat frame, frame_full, visibility_only;
  std::map<std::string, BenchStat>
      stages;              // from the reused-shadow-map frames (shadow map: full frames)
  double peak_rss_mb = 0;  // the whole run's high-water mark (ru_maxrss)
  // Resident memory by phase (MB; 0 where /proc is unreadable): before the mesh is read (the
  // libraries), the peak while reading it, and the peak of the mesh in memory with its BVH,
  // derived data and frames — after any in-memory subdivision, whose copies a file of that mesh
  // would not need.
  double rss_start_mb = 0, peak_load_mb = 0, peak_render_mb = 0;
  double bytes_per_triangle = 0;  // resident before the first frame, less rss_start, per triangle
  double frame_buffers_mb = 0;    // the frames' peak above what was resident before them
  // With an exemplar: the procedural frame and its drawing by example, the synthesis alone, and
  // the resident peak over those frames.
  BenchStat by_example_frame, synthesis;
  BenchStat coherent_frame;  // the orbit's frames seeded by the previous one's field
  double coherent_change = 0, cold_change = 0;  // mean |Δ| between consecutive frames' figures
  double by_example_peak_mb = 0;
  int synthesis_width = 0, synthesis_height = 0;
  int exemplar_width = 0, exemplar_height = 0;
};

BenchResult RunBench(const BenchOptions& options);

}  // namespace campelo
