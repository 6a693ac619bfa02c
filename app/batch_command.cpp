// `campelo batch MANIFEST [--shard I/N] [--resume] [--merge]`: meshes × views × styles from a
// manifest (app/jobs/batch_job.h), one image per job, and an index of inputs and outputs.
#include <unistd.h>

#include <cstdio>
#include <memory>

#include "app/commands.h"
#include "app/jobs/batch_job.h"
#include "core/error.h"

namespace campelo::cli {

Action AddBatchCommand(CLI::App& app) {
  struct Flags {
    std::string manifest, shard = "1/1", part;
    int jobs = 1, parent = 0;
    bool resume = false, merge = false, quiet = false, allow_outside = false;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "batch",
      "Render a manifest of meshes × views (turntables) × styles: one image per job, an "
      "index.json of inputs' and outputs' SHA-256; --shard for a scheduler");
  sub->add_option("MANIFEST", f->manifest, "manifest JSON (README \"Batch\")")->required();
  sub->add_option("--shard", f->shard,
                  "I/N: run the jobs whose number is I-1 modulo N (each shard writes "
                  "index.shard-I-of-N.json; --merge joins them)")
      ->capture_default_str();
  sub->add_option("--jobs,-j", f->jobs,
                  "worker processes for this shard's jobs (each loads the meshes it needs)")
      ->capture_default_str();
  sub->add_option("--part", f->part, "k/K: a worker's part of the shard (set by --jobs)")
      ->group("");
  sub->add_option("--parent", f->parent, "the worker's parent process (set by --jobs)")->group("");
  sub->add_flag("--resume", f->resume,
                "skip jobs whose output exists and whose inputs (mesh, style, view) and output "
                "match the index");
  sub->add_flag("--merge", f->merge,
                "join the N shards' indexes into index.json (and make the turntable videos)");
  sub->add_flag("-q,--quiet", f->quiet, "no line per job");
  sub->add_flag("--allow-outside", f->allow_outside,
                "let the manifest's outputs and index lie outside its folder (absolute or ../)");
  return [f]() {
    BatchOptions options;
    std::tie(options.shard, options.shards) = ParseShard(f->shard);
    options.resume = f->resume, options.merge = f->merge, options.jobs = f->jobs;
    if (!f->part.empty()) std::tie(options.part, options.parts) = ParseShard(f->part, "--part");
    options.parent_pid = f->parent;
    options.progress_bar = !f->quiet && isatty(fileno(stderr)) && isatty(fileno(stdout));
    std::string why;
    if (!options.IsValid(&why)) throw InputError(why);
    const BatchManifest manifest = LoadBatchManifest(f->manifest, f->allow_outside);
    options.quiet = f->quiet;
    const BatchSummary s = RunBatch(manifest, options);
    if (options.merge) {
      std::printf("batch: merged %d shards' indexes, %d jobs\n  index %s\n", options.shards, s.jobs,
                  s.index_path.c_str());
      for (const std::string& v : s.videos) std::printf("  video %s\n", v.c_str());
      return 0;
    }
    std::printf(
        "batch: %d jobs in shard %d/%d: %d rendered, %d unchanged; %d mesh(es) loaded "
        "(%.0f ms), render %.0f ms, write %.0f ms, total %.1f s\n  index %s\n",
        s.jobs, options.shard, options.shards, s.rendered, s.skipped, s.meshes_loaded, s.load_ms,
        s.render_ms, s.write_ms, s.total_ms / 1000.0, s.index_path.c_str());
    for (const std::string& v : s.videos) std::printf("  video %s\n", v.c_str());
    return 0;
  };
}

}  // namespace campelo::cli
