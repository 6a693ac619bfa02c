// `campelo batch`: a manifest of meshes × views (turntables expanded into frames) × styles, run
// as numbered jobs, each one image, with an index of what was made from what.
//
// Scale-out is left to an existing scheduler: `--shard I/N` takes the jobs whose number is
// I−1 modulo N — deterministic and disjoint, so a Slurm job array (scripts/slurm/), GNU
// parallel or a shell loop can fan a manifest out — and each shard writes its own index, which
// `--merge` joins into index.json, checking that every job is there exactly once. Within a
// process each mesh is loaded and its BVH built once, for every view and style of it.
//
// Manifest (JSON, paths relative to its folder; every key checked, unknown keys refused):
//   output    template of each job's image: {mesh} {style} {view} {frame} {job}      required
//   index     the merged index file                                   default "index.json"
//   size      N or [W, H] pixels                                                 default 512
//   meshes    [{"name", "path" (.ply .obj .stl .gltf .glb; absent: the built-in scene),
//               "model_up" ("+y" …), "weld" (fraction of its size)}] or ["path", …]  required
//   styles    [{"name", "preset" | "file", "exemplar": {"scan", "rect" [x, y, w, h],
//               "polygon" [[x, y], …] (scan pixels), "paper" [x, y, w, h]}}]
//             or ["campelo", "style.json", …]                               default campelo
//             (an exemplar draws that style's jobs by example, render/exemplar/; a
//             turntable's frames seed each other)
//   views     [{"name", "azimuth", "elevation" (degrees), "view" ("auto" | "front"),
//               "turntable": {"frames", "elevation", "start"}, "video" ("mp4" | "gif"),
//               "fps", "light" ("world": fixed to the reference view, the default; "view":
//               turns with the camera, so a turntable's back is lit as its front)}]
//                                                                         default one "auto"
#pragma once

#include <campelo/style.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/exemplar/by_example.h"
#include "render/scene/mesh_io.h"
#include "render/view/view.h"

namespace campelo {

struct BatchMesh {
  std::string name, path;  // path empty: the built-in scene
  glm::vec3 model_up{0, 1, 0};
  float weld = 1e-6f;
};
struct BatchStyle {
  std::string name;
  Style style;
  std::string sha256;  // of the resolved style's JSON and its exemplar: a changed key changes it
  std::shared_ptr<const Exemplar> exemplar;  // draw this style's jobs by example
};
struct BatchView {
  std::string name;
  std::optional<float> azimuth_deg, elevation_deg;
  std::string choice = "auto";
  int frames = 0;  // > 0: a turntable of this many frames from `start`, 360°/frames apart
  float start_deg = 0;
  std::string video;  // "", "mp4" or "gif" (turntables)
  int fps = 12;
  bool light_follows_view = false;  // "light": "view"
};

struct BatchJob {
  int number = 0;                                 // 0-based position in the manifest's expansion
  int mesh = 0, style = 0, view = 0, frame = -1;  // indices; frame −1: not a turntable
  std::string output;                             // the image path
};

struct BatchManifest {
  std::string path, dir;  // the file and its folder
  std::string output_template, index_path;
  int width = 512, height = 512;
  std::vector<BatchMesh> meshes;
  std::vector<BatchStyle> styles;
  std::vector<BatchView> views;
  std::vector<BatchJob> jobs;  // meshes × views (× frames) × styles, mesh-major
  bool allow_outside = false;  // outputs may lie outside the manifest's folder (--allow-outside)
};

// Reads, checks and expands a manifest; InputError naming the file and the key otherwise (a
// missing mesh or style file, two jobs writing one output, an unknown key). Every output and
// the index must lie under the manifest's folder (a manifest from elsewhere must not write
// over ~/.bashrc through "../../" or an absolute path) unless `allow_outside`.
BatchManifest LoadBatchManifest(const std::string& path, bool allow_outside = false);

struct BatchOptions {
  int shard = 1, shards = 1;  // --shard I/N
  bool resume = false;        // skip jobs whose output and inputs match the index
  bool merge = false;         // only join the shards' indexes into index.json
  bool progress_bar = false;  // a tty: one bar; otherwise one line per job
  bool quiet = false;         // neither
  // --jobs K: this shard's jobs split over K worker processes (each loads its meshes), their
  // indexes joined into the shard's. part/parts: which split a worker is (internal).
  int jobs = 1;
  int part = 1, parts = 1;
  // A worker's parent (internal): the worker ends with it (PR_SET_PDEATHSIG), so killing
  // `batch --jobs K` leaves no worker rendering on.
  int parent_pid = 0;
  bool IsValid(std::string* why) const;
};
// "I/N" → (I, N); InputError naming `flag` unless 1 ≤ I ≤ N.
std::pair<int, int> ParseShard(const std::string& text, const std::string& flag = "--shard");

struct BatchSummary {
  int jobs = 0, rendered = 0, skipped = 0;
  int meshes_loaded = 0;  // once per mesh with jobs in this shard
  double load_ms = 0, render_ms = 0, write_ms = 0, total_ms = 0;
  std::string index_path;
  std::vector<std::string> videos;
};

// Runs this shard's jobs (or merges), writing images, the shard's index and, when the run covers
// every job (one shard, or --merge), index.json and the turntable videos.
BatchSummary RunBatch(const BatchManifest& manifest, const BatchOptions& options);

// The index file of shard I of N ("index.json" when N is 1), and of part k of K of it.
std::string ShardIndexPath(const BatchManifest& manifest, int shard, int shards);
std::string PartIndexPath(const BatchManifest& manifest, int shard, int shards, int part,
                          int parts);

}  // namespace campelo
