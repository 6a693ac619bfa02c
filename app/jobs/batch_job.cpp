#include "app/jobs/batch_job.h"

#include <campelo/version.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/file.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include "core/error.h"
#include "core/file_util.h"
#include "core/json_reader.h"
#include "core/sha256.h"
#include "core/timer.h"
#include "core/utf8.h"
#include "render/frame/renderer.h"
#include "render/frame/view_choice.h"
#include "render/view/camera.h"

extern char** environ;

namespace campelo {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// A name fit for a file name: what a template puts into a path.
void CheckName(const JsonReader& r, const char* key, const std::string& name) {
  if (name.empty() || name.find_first_of("/\\{}") != std::string::npos || name == "." ||
      name == "..")
    r.Fail(key, "must be a non-empty name without / \\ { } ('" + name + "')");
}

// "name" of every item unique within its list.
template <typename T>
void CheckUnique(const std::vector<T>& items, const JsonReader& r, const char* list) {
  std::set<std::string> seen;
  for (const T& item : items)
    if (!seen.insert(item.name).second)
      r.Fail(list, "two entries are named '" + item.name + "' (names must differ)");
}

BatchMesh ReadMesh(const json& value, size_t i, const BatchManifest& m) {
  const std::string where = "meshes[" + std::to_string(i) + "]";
  BatchMesh mesh;
  if (value.is_string()) {
    mesh.path = value.get<std::string>();
    mesh.name = fs::path(mesh.path).stem().string();
  } else {
    if (!value.is_object())
      throw FileError(m.path, "key '" + where + "' must be a path or an object");
    JsonReader r(value, m.path, where);
    r.Read("path", &mesh.path);
    mesh.name = mesh.path.empty() ? "default" : fs::path(mesh.path).stem().string();
    r.Read("name", &mesh.name);
    ReadModelUp(r, "model_up", &mesh.model_up);
    r.Read("weld", &mesh.weld, -1.0f, 0.099f);
    r.Finish();
  }
  if (!mesh.path.empty()) {
    mesh.path = ResolveBeside(m.dir, mesh.path);
    std::error_code ec;
    if (!fs::is_regular_file(mesh.path, ec))
      throw FileError(m.path, "key '" + where + "': mesh file '" + mesh.path + "' does not exist");
  }
  return mesh;
}

BatchStyle ReadStyle(const json& value, size_t i, const BatchManifest& m) {
  const std::string where = "styles[" + std::to_string(i) + "]";
  BatchStyle s;
  std::string preset, file, exemplar_key;
  if (value.is_string()) {
    const std::string text = value.get<std::string>();
    (LowerExtension(text) == ".json" ? file : preset) = text;
    s.name = file.empty() ? preset : fs::path(file).stem().string();
  } else {
    if (!value.is_object())
      throw FileError(m.path, "key '" + where + "' must be a preset, a file or an object");
    JsonReader r(value, m.path, where);
    r.Read("preset", &preset);
    r.Read("file", &file);
    if (preset.empty() == file.empty()) r.FailHere("needs exactly one of 'preset' and 'file'");
    s.name = file.empty() ? preset : fs::path(file).stem().string();
    r.Read("name", &s.name);
    if (r.Has("exemplar")) {
      JsonReader e = r.Object("exemplar");
      ExemplarCrop crop;
      crop.path = ResolveBeside(m.dir, e.String("scan"));
      auto pixels = [](const std::array<double, 4>& q) {
        return PixelRect{int(std::lround(q[0])), int(std::lround(q[1])),
                         int(std::lround(q[0] + q[2])), int(std::lround(q[1] + q[3]))};
      };
      if (e.Has("rect")) crop.rect = pixels(e.Rect("rect"));
      if (e.Has("polygon")) crop.polygon = e.Points("polygon", 3);
      if (e.Has("paper")) crop.paper_rect = pixels(e.Rect("paper"));
      e.Finish();
      try {
        s.exemplar = std::make_shared<const Exemplar>(LoadExemplar(crop));
      } catch (const InputError& error) {
        throw FileError(m.path, "key '" + where + ".exemplar': " + error.what());
      }
      exemplar_key = FileSha256Hex(crop.path) + value.at("exemplar").dump();
    }
    r.Finish();
  }
  try {
    s.style = file.empty() ? PresetStyle(preset) : LoadStyle(ResolveBeside(m.dir, file));
  } catch (const InputError& e) {
    throw FileError(m.path, "key '" + where + "': " + e.what());
  }
  s.sha256 = Sha256Hex(StyleToJson(s.style).dump() + exemplar_key);
  return s;
}

BatchView ReadView(const json& value, size_t i, const BatchManifest& m) {
  const std::string where = "views[" + std::to_string(i) + "]";
  if (!value.is_object()) throw FileError(m.path, "key '" + where + "' must be an object");
  JsonReader r(value, m.path, where);
  BatchView v;
  v.name = r.String("name");
  CheckName(r, "name", v.name);
  float a = 0, e = 0;
  if (r.Read("azimuth", &a, -360.0f, 360.0f)) v.azimuth_deg = a;
  if (r.Read("elevation", &e, -89.0f, 89.0f)) v.elevation_deg = e;
  r.ReadChoice("view", &v.choice, {"auto", "front"});
  JsonReader turntable = r.Object("turntable");
  if (r.Has("turntable")) {
    v.frames = turntable.Integer("frames", 1, 3600);
    if (turntable.Read("elevation", &e, -89.0f, 89.0f)) v.elevation_deg = e;
    turntable.Read("start", &v.start_deg, -360.0f, 360.0f);
    turntable.Finish();
    if (v.azimuth_deg) r.Fail("azimuth", "a turntable turns through every azimuth; give 'start'");
  }
  if (r.ReadChoice("video", &v.video, {"mp4", "gif"}) && v.frames == 0)
    r.Fail("video", "is a turntable's (add \"turntable\": {\"frames\": N})");
  r.Read("fps", &v.fps, 1, 120);
  std::string light = "world";
  r.ReadChoice("light", &light, {"world", "view"});
  v.light_follows_view = light == "view";
  r.Finish();
  return v;
}

// The output template `t` filled in for a job.
std::string Expand(const BatchManifest& m, const std::string& t, const BatchJob& job) {
  std::string out;
  for (size_t i = 0; i < t.size(); ++i) {
    if (t[i] != '{') {
      out += t[i];
      continue;
    }
    const size_t close = t.find('}', i);
    const std::string field = t.substr(i + 1, close == std::string::npos ? 0 : close - i - 1);
    char frame[16];
    std::snprintf(frame, sizeof frame, "%03d", std::max(job.frame, 0));
    if (field == "mesh")
      out += m.meshes[job.mesh].name;
    else if (field == "style")
      out += m.styles[job.style].name;
    else if (field == "view")
      out += m.views[job.view].name;
    else if (field == "frame")
      out += frame;
    else if (field == "job")
      out += std::to_string(job.number);
    else
      throw FileError(m.path, "key 'output': unknown field {" + field +
                                  "} (use {mesh} {style} {view} {frame} {job})");
    i = close;
  }
  return ResolveBeside(m.dir, out);
}

// What a job's image depends on, besides the mesh file and the style.
json ViewJson(const BatchManifest& m, const BatchJob& job) {
  const BatchView& v = m.views[job.view];
  json j = {{"name", v.name}, {"choice", v.choice}, {"size", {m.width, m.height}}};
  if (v.azimuth_deg) j["azimuth"] = *v.azimuth_deg;
  if (v.elevation_deg) j["elevation"] = *v.elevation_deg;
  if (job.frame >= 0) j["frame"] = job.frame, j["frames"] = v.frames, j["start"] = v.start_deg;
  if (v.light_follows_view) j["light"] = "view";
  const BatchMesh& mesh = m.meshes[job.mesh];
  j["model_up"] = {mesh.model_up.x, mesh.model_up.y, mesh.model_up.z};
  j["weld"] = mesh.weld;
  return j;
}

}  // namespace

BatchManifest LoadBatchManifest(const std::string& path, bool allow_outside) {
  BatchManifest m;
  m.path = path;
  m.allow_outside = allow_outside;
  m.dir = fs::path(path).parent_path().string();
  const json doc = ReadJsonFile(path);
  if (!doc.is_object()) throw FileError(path, "a batch manifest is a JSON object");
  JsonReader r(doc, path);
  r.Skip("$schema");
  r.Skip("comment");
  m.output_template = r.String("output");
  if (!IsImageExtension(LowerExtension(m.output_template)))
    r.Fail("output", "must name an image (.png, .jpg, .tif or .exr)");
  m.index_path = "index.json";
  r.Read("index", &m.index_path);
  if (LowerExtension(m.index_path) != ".json") r.Fail("index", "must name a .json file");
  m.index_path = ResolveBeside(m.dir, m.index_path);
  // Outputs stay under the manifest's folder unless the user says otherwise.
  const fs::path root = fs::absolute(m.dir.empty() ? "." : m.dir).lexically_normal();
  auto check_inside = [&](const char* key, const std::string& file) {
    if (allow_outside) return;
    const fs::path p = fs::absolute(file).lexically_normal();
    const fs::path rel = p.lexically_relative(root);
    if (rel.empty() || *rel.begin() == "..")
      r.Fail(key, "would write '" + p.string() + "', outside the manifest's folder " +
                      root.string() + " (give --allow-outside to let it)");
  };
  check_inside("index", m.index_path);
  // The index is JSON, which carries UTF-8 only: a name that is not is refused before any job
  // (it failed after every render, when index.json could not be written).
  auto check_utf8 = [&](const char* key, const std::string& text) {
    if (FirstInvalidUtf8(text) != std::string::npos)
      r.Fail(key, "'" + text + "' is not UTF-8 (the index, JSON, cannot name it): rename it");
  };
  check_utf8("index", m.index_path);
  r.ReadSize("size", 8, 16384, &m.width, &m.height);
  {
    View size_check;
    size_check.width = m.width, size_check.height = m.height;
    std::string why;
    if (!size_check.IsValid(&why)) r.Fail("size", why.substr(why.find(' ') + 1));
  }
  auto list = [&](const char* key, bool required) -> const json* {
    r.Skip(key);
    const auto it = doc.find(key);
    if (it == doc.end()) {
      if (required) r.Fail(key, "is missing");
      return nullptr;
    }
    if (!it->is_array() || it->empty()) r.Fail(key, "must be a non-empty array");
    return &*it;
  };
  if (const json* a = list("meshes", true))
    for (size_t i = 0; i < a->size(); ++i) m.meshes.push_back(ReadMesh((*a)[i], i, m));
  if (const json* a = list("styles", false))
    for (size_t i = 0; i < a->size(); ++i) m.styles.push_back(ReadStyle((*a)[i], i, m));
  else
    m.styles.push_back(ReadStyle("campelo", 0, m));
  if (const json* a = list("views", false))
    for (size_t i = 0; i < a->size(); ++i) m.views.push_back(ReadView((*a)[i], i, m));
  else
    m.views.emplace_back().name = "auto";
  r.Finish();
  CheckUnique(m.meshes, r, "meshes");
  CheckUnique(m.styles, r, "styles");
  CheckUnique(m.views, r, "views");
  for (const BatchMesh& mesh : m.meshes) {
    CheckName(r, "meshes", mesh.name);
    check_utf8("meshes", mesh.path);
    check_utf8("meshes", mesh.name);
  }
  for (const BatchStyle& style : m.styles) CheckName(r, "styles", style.name);

  std::map<std::string, int> owner;
  for (int mi = 0; mi < int(m.meshes.size()); ++mi)
    for (int vi = 0; vi < int(m.views.size()); ++vi)
      for (int f = m.views[vi].frames ? 0 : -1; f < m.views[vi].frames; ++f)
        for (int si = 0; si < int(m.styles.size()); ++si) {
          BatchJob job{int(m.jobs.size()), mi, si, vi, f, ""};
          job.output = Expand(m, m.output_template, job);
          check_inside("output", job.output);
          if (job.number == 0) check_utf8("output", job.output);  // the folder is every job's
          const auto [it, fresh] =
              owner.emplace(fs::path(job.output).lexically_normal().string(), job.number);
          if (!fresh)
            r.Fail("output", "would write '" + job.output + "' for both jobs " +
                                 std::to_string(it->second) + " and " + std::to_string(job.number) +
                                 " (add {mesh} {style} {view} {frame} to the template)");
          m.jobs.push_back(std::move(job));
          if (m.jobs.size() > 1000000) r.Fail("views", "more than a million jobs");
        }
  return m;
}

bool BatchOptions::IsValid(std::string* why) const {
  if (shards < 1 || shard < 1 || shard > shards) {
    *why = "--shard I/N needs 1 ≤ I ≤ N (got " + std::to_string(shard) + "/" +
           std::to_string(shards) + ")";
    return false;
  }
  if (jobs < 1 || jobs > 256) {
    *why = "--jobs must be 1..256 (got " + std::to_string(jobs) + ")";
    return false;
  }
  if (parts < 1 || part < 1 || part > parts || (parts > 1 && jobs > 1)) {
    *why = "--part k/K needs 1 ≤ k ≤ K and no --jobs";
    return false;
  }
  if (merge && resume) {
    *why = "--merge joins the shards' indexes; it runs no job, so --resume does not apply";
    return false;
  }
  return true;
}

std::pair<int, int> ParseShard(const std::string& text, const std::string& flag) {
  int i = 0, n = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &i, &n, &tail) != 2 || n < 1 || i < 1 || i > n ||
      n > 100000)
    throw InputError(flag + ": expected I/N with 1 ≤ I ≤ N, not '" + text + "'");
  return {i, n};
}

std::string ShardIndexPath(const BatchManifest& m, int shard, int shards) {
  if (shards == 1) return m.index_path;
  fs::path p(m.index_path);
  return (p.parent_path() / (p.stem().string() + ".shard-" + std::to_string(shard) + "-of-" +
                             std::to_string(shards) + p.extension().string()))
      .string();
}

std::string PartIndexPath(const BatchManifest& m, int shard, int shards, int part, int parts) {
  if (parts == 1) return ShardIndexPath(m, shard, shards);
  fs::path p(ShardIndexPath(m, shard, shards));
  return (p.parent_path() / (p.stem().string() + ".part-" + std::to_string(part) + "-of-" +
                             std::to_string(parts) + p.extension().string()))
      .string();
}

namespace {

// The entries of an index document by job number.
std::map<int, json> IndexEntries(const json& doc, const std::string& path) {
  std::map<int, json> entries;
  if (!doc.is_object() || !doc.contains("jobs") || !doc["jobs"].is_array())
    throw FileError(path, "not a campelo batch index (no 'jobs' array)");
  for (const json& e : doc["jobs"]) {
    if (!e.is_object() || !e.contains("job") || !e["job"].is_number_integer())
      throw FileError(path, "a job entry has no 'job' number");
    entries[e["job"].get<int>()] = e;
  }
  return entries;
}

// An index names the manifest it indexes: two manifests in one folder would otherwise share
// index.json, each run's --resume and --merge reading the other's jobs. Compared by file name,
// so that a batch folder moved whole still resumes.
void CheckIndexBelongs(const json& doc, const std::string& path, const BatchManifest& m) {
  if (!doc.is_object() || !doc.contains("manifest") || !doc["manifest"].is_string()) return;
  const std::string theirs = fs::path(doc["manifest"].get<std::string>()).filename().string();
  if (theirs != fs::path(m.path).filename().string())
    throw FileError(path, "is the index of manifest '" + theirs + "', not of '" +
                              fs::path(m.path).filename().string() +
                              "': give each manifest its own \"index\"");
}

// The entries of an index file by job number; empty when there is none.
std::map<int, json> ReadIndex(const std::string& path, const BatchManifest& m) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return {};
  const json doc = ReadJsonFile(path);
  CheckIndexBelongs(doc, path, m);
  return IndexEntries(doc, path);
}

void WriteIndex(const BatchManifest& m, const std::string& path, const std::map<int, json>& entries,
                int shard, int shards, const BatchSummary* summary = nullptr) {
  json jobs = json::array();
  for (const auto& [number, e] : entries) jobs.push_back(e);
  json doc = {{"manifest", m.path},
              {"campelo_version", kCampeloVersion},
              {"shard", {shard, shards}},
              {"jobs_in_manifest", m.jobs.size()},
              {"jobs", jobs}};
  if (summary)
    doc["summary"] = {{"rendered", summary->rendered},           {"skipped", summary->skipped},
                      {"meshes_loaded", summary->meshes_loaded}, {"load_ms", summary->load_ms},
                      {"render_ms", summary->render_ms},         {"write_ms", summary->write_ms}};
  fs::create_directories(fs::path(path).parent_path().empty() ? "." : fs::path(path).parent_path());
  WriteTextAtomically(path, doc.dump(1) + "\n");
}

std::string VideoPath(const BatchManifest& m, const BatchJob& first, const std::string& format) {
  std::string t = m.output_template;
  for (size_t at; (at = t.find("{frame}")) != std::string::npos;) t.replace(at, 7, "turntable");
  return fs::path(Expand(m, t, first)).replace_extension("." + format).string();
}

// Starts a process (search_path: find argv[0] on PATH); -1 when it cannot be started.
pid_t Spawn(std::vector<std::string> args, bool search_path) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int rc = search_path ? posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ)
                             : posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ);
  return rc == 0 ? pid : -1;
}

// A started process's exit code (128 + the signal when one killed it).
int Wait(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The turntables' frames assembled with ffmpeg (Debian's `ffmpeg`), one video per mesh × style.
std::vector<std::string> MakeVideos(const BatchManifest& m) {
  std::vector<std::string> made;
  for (int vi = 0; vi < int(m.views.size()); ++vi) {
    const BatchView& v = m.views[vi];
    if (v.video.empty()) continue;
    for (int mi = 0; mi < int(m.meshes.size()); ++mi)
      for (int si = 0; si < int(m.styles.size()); ++si) {
        std::vector<const BatchJob*> frames;
        for (const BatchJob& j : m.jobs)
          if (j.mesh == mi && j.view == vi && j.style == si) frames.push_back(&j);
        const fs::path temp =
            fs::temp_directory_path() / ("campelo-video-" + std::to_string(getpid()));
        fs::remove_all(temp);
        fs::create_directories(temp);
        for (size_t k = 0; k < frames.size(); ++k) {
          char name[32];
          std::snprintf(name, sizeof name, "%05zu%s", k,
                        fs::path(frames[k]->output).extension().c_str());
          fs::create_symlink(fs::absolute(frames[k]->output), temp / name);
        }
        const std::string out = VideoPath(m, *frames.front(), v.video);
        const std::string ext = fs::path(frames.front()->output).extension().string();
        const std::string tmp_out = out + ".part." + v.video;
        std::vector<std::string> args = {"ffmpeg",     "-y",
                                         "-loglevel",  "error",
                                         "-framerate", std::to_string(v.fps),
                                         "-i",         (temp / ("%05d" + ext)).string()};
        if (v.video == "mp4")
          args.insert(args.end(), {"-c:v", "libx264", "-pix_fmt", "yuv420p", "-vf",
                                   "pad=ceil(iw/2)*2:ceil(ih/2)*2"});
        args.push_back(tmp_out);
        const pid_t pid = Spawn(args, true);
        const int code = pid < 0 ? -1 : Wait(pid);
        fs::remove_all(temp);
        if (pid < 0)
          throw EnvironmentError(
              "video: ffmpeg is not installed (apt-get install ffmpeg), needed for '" + out + "'");
        if (code != 0) {
          fs::remove(tmp_out);
          throw EnvironmentError("video: ffmpeg failed making '" + out + "'");
        }
        fs::rename(tmp_out, out);
        made.push_back(out);
      }
  }
  return made;
}

// --jobs K: K copies of this executable, each a part of the shard, then their indexes joined.
// Processes rather than threads: each render already uses every core through TBB, and a worker
// of its own keeps the mesh's lazily derived data and the renderer's buffers unshared.
BatchSummary RunWorkers(const BatchManifest& m, const BatchOptions& options) {
  Stopwatch total;
  const std::string self = fs::read_symlink("/proc/self/exe").string();
  std::vector<pid_t> pids;
  for (int k = 1; k <= options.jobs; ++k) {
    std::vector<std::string> args = {
        self,
        "batch",
        m.path,
        "--shard",
        std::to_string(options.shard) + "/" + std::to_string(options.shards),
        "--part",
        std::to_string(k) + "/" + std::to_string(options.jobs)};
    if (options.resume) args.push_back("--resume");
    if (m.allow_outside) args.push_back("--allow-outside");
    args.push_back("--parent");
    args.push_back(std::to_string(getpid()));
    if (options.quiet || options.progress_bar) args.push_back("-q");  // no bars over each other
    const pid_t pid = Spawn(args, false);
    if (pid < 0) throw EnvironmentError("--jobs: cannot start a worker process");
    pids.push_back(pid);
  }
  int failed = 0, failed_code = 0;
  for (pid_t pid : pids)
    if (const int code = Wait(pid); code != 0) ++failed, failed_code = code;
  if (failed)
    throw EnvironmentError("--jobs: " + std::to_string(failed) + " of " +
                           std::to_string(options.jobs) + " workers failed (exit " +
                           std::to_string(failed_code) + "; their messages are above)");
  BatchSummary summary;
  std::map<int, json> entries;
  for (int k = 1; k <= options.jobs; ++k) {
    const std::string part = PartIndexPath(m, options.shard, options.shards, k, options.jobs);
    const json doc = ReadJsonFile(part);
    for (auto& [number, e] : IndexEntries(doc, part)) entries[number] = e;
    const json& s = doc.at("summary");
    summary.rendered += s.at("rendered").get<int>(), summary.skipped += s.at("skipped").get<int>();
    summary.meshes_loaded += s.at("meshes_loaded").get<int>();
    summary.load_ms += s.at("load_ms").get<double>(),
        summary.render_ms += s.at("render_ms").get<double>();
    summary.write_ms += s.at("write_ms").get<double>();
    fs::remove(part);
  }
  summary.jobs = int(entries.size());
  summary.index_path = ShardIndexPath(m, options.shard, options.shards);
  WriteIndex(m, summary.index_path, entries, options.shard, options.shards, &summary);
  if (options.shards == 1) summary.videos = MakeVideos(m);
  summary.total_ms = total.LapMs();
  return summary;
}

}  // namespace

namespace {

// One run at a time per index: an exclusive flock on a hidden file beside it, held for the
// run (the kernel drops it when the process ends, however it ends). Two runs of one manifest's
// shard wrote each other's part indexes (one ended with exit 3, "key 'summary' not found").
class IndexLock {
 public:
  explicit IndexLock(const std::string& index) {
    const fs::path p(index);
    path_ = (p.parent_path() / ("." + p.filename().string() + ".lock")).string();
    fs::create_directories(p.parent_path().empty() ? "." : p.parent_path());
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw EnvironmentError(path_ + ": cannot open the batch's lock file");
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw EnvironmentError(index +
                             ": another campelo batch is running on this index (wait for "
                             "it, or give this run another shard or manifest)");
    }
  }
  ~IndexLock() {
    ::unlink(path_.c_str());  // still held: a run waiting on it gets a fresh file
    ::close(fd_);
  }
  IndexLock(const IndexLock&) = delete;
  IndexLock& operator=(const IndexLock&) = delete;

 private:
  std::string path_;
  int fd_ = -1;
};

}  // namespace

BatchSummary RunBatch(const BatchManifest& m, const BatchOptions& options) {
  std::string why;
  if (!options.IsValid(&why)) throw InputError(why);
  if (options.parent_pid > 0) {
    // A worker ends with the batch that started it (SIGTERM, whose handler removes its
    // temporaries); and if that batch ended before this line, now.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != options.parent_pid)
      throw EnvironmentError("batch: the run that started this worker has ended");
  }
  // Workers run under their parent's lock.
  std::optional<IndexLock> lock;
  if (options.parts == 1)
    lock.emplace(options.merge ? m.index_path : ShardIndexPath(m, options.shard, options.shards));
  BatchSummary summary;
  Stopwatch total;
  // Another manifest's index is never overwritten, before any job runs.
  for (const std::string& path : {m.index_path, ShardIndexPath(m, options.shard, options.shards)}) {
    std::error_code ec;
    if (fs::is_regular_file(path, ec)) CheckIndexBelongs(ReadJsonFile(path), path, m);
  }
  if (options.merge) {
    std::map<int, json> all;
    for (int s = 1; s <= options.shards; ++s) {
      const std::string path = ShardIndexPath(m, s, options.shards);
      std::error_code ec;
      if (!fs::exists(path, ec))
        throw FileError(path,
                        "shard " + std::to_string(s) + "'s index is missing (did the shard run?)");
      for (auto& [number, e] : ReadIndex(path, m)) {
        if (all.count(number))
          throw FileError(path, "job " + std::to_string(number) + " is in two shards' indexes");
        all[number] = e;
        all[number]["_from"] = path;
      }
    }
    for (const BatchJob& j : m.jobs)
      if (!all.count(j.number))
        throw InputError("--merge: job " + std::to_string(j.number) + " (" + j.output +
                         ") is in no shard's index");
    // What the merged index says is checked, not taken on trust: each entry's output is the
    // manifest's own for that job, and the file there is the one its shard wrote.
    for (const BatchJob& j : m.jobs) {
      json& e = all.at(j.number);
      const std::string from = e["_from"].get<std::string>();
      e.erase("_from");
      if (!e.contains("output") || !e["output"].is_string() || e["output"] != j.output)
        throw FileError(from, "job " + std::to_string(j.number) + " lists output '" +
                                  (e.contains("output") ? e["output"].dump() : "none") +
                                  "', not the manifest's '" + j.output + "'");
      std::error_code ec;
      if (!fs::is_regular_file(j.output, ec))
        throw FileError(j.output, "job " + std::to_string(j.number) +
                                      "'s output is missing (its shard indexed it)");
      if (!e.contains("output_sha256") || e["output_sha256"] != FileSha256Hex(j.output))
        throw FileError(j.output, "job " + std::to_string(j.number) +
                                      "'s output changed since its shard wrote it (SHA-256 "
                                      "differs from " +
                                      from + "); run that shard again");
    }
    if (all.size() != m.jobs.size())
      throw InputError("--merge: the indexes list jobs the manifest does not have");
    WriteIndex(m, m.index_path, all, 1, 1);
    summary.jobs = int(m.jobs.size());
    summary.skipped = summary.jobs;
    summary.index_path = m.index_path;
    summary.videos = MakeVideos(m);
    summary.total_ms = total.LapMs();
    return summary;
  }

  if (options.jobs > 1) return RunWorkers(m, options);
  const std::string index_path =
      PartIndexPath(m, options.shard, options.shards, options.part, options.parts);
  std::map<int, json> previous = options.resume ? ReadIndex(index_path, m) : std::map<int, json>{};
  // A worker's part counts the shard's index (its earlier run), a shard the merged index.
  if (options.resume && options.parts > 1)
    for (auto& [number, e] : ReadIndex(ShardIndexPath(m, options.shard, options.shards), m))
      previous.emplace(number, e);
  if (options.resume && options.shards > 1)
    for (auto& [number, e] : ReadIndex(m.index_path, m)) previous.emplace(number, e);
  std::vector<const BatchJob*> mine;
  for (const BatchJob& j : m.jobs)
    if (j.number % options.shards == options.shard - 1 &&
        (j.number / options.shards) % options.parts == options.part - 1)
      mine.push_back(&j);
  summary.jobs = int(mine.size());
  for (const BatchJob* j : mine) {  // outputs' folders and writability, before any work
    fs::create_directories(
        fs::path(j->output).parent_path().empty() ? "." : fs::path(j->output).parent_path());
    CheckOutputFile(j->output);
    RemoveStaleTemporaries(j->output);  // a worker killed with SIGKILL leaves its temporary
  }

  std::map<int, json> entries;
  std::map<int, std::string> mesh_sha;
  auto unchanged = [&](const BatchJob& j) {
    const auto it = previous.find(j.number);
    std::error_code ec;
    if (it == previous.end() || !fs::is_regular_file(j.output, ec)) return false;
    const json& e = it->second;
    if (!mesh_sha.count(j.mesh))
      mesh_sha[j.mesh] =
          m.meshes[j.mesh].path.empty() ? "built-in" : FileSha256Hex(m.meshes[j.mesh].path);
    return e.value("output", "") == j.output &&
           e.value("output_sha256", "") == FileSha256Hex(j.output) && e.contains("inputs") &&
           e["inputs"].value("mesh_sha256", "") == mesh_sha[j.mesh] &&
           e["inputs"].value("style_sha256", "") == m.styles[j.style].sha256 &&
           e["inputs"].value("view", json()) == ViewJson(m, j) &&
           // A render of another campelo (or of one that did not say) is redone.
           e["inputs"].value("campelo_version", "") == kCampeloVersion;
  };
  int done = 0;
  auto report = [&](const BatchJob& j, const char* what, double ms) {
    ++done;
    if (options.quiet) return;
    if (options.progress_bar) {
      const int width = 30, filled = summary.jobs ? width * done / summary.jobs : width;
      std::fprintf(stderr, "\r[%s%s] %d/%d %s", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), done, summary.jobs, j.output.c_str());
      if (done == summary.jobs) std::fprintf(stderr, "\n");
      std::fflush(stderr);
    } else {
      std::printf("[%d/%d] job %d %s %s (%.0f ms)\n", done, summary.jobs, j.number, what,
                  j.output.c_str(), ms);
      std::fflush(stdout);
    }
  };

  size_t next = 0;
  while (next < mine.size()) {
    const int mi = mine[next]->mesh;
    std::vector<const BatchJob*> group;
    for (; next < mine.size() && mine[next]->mesh == mi; ++next) group.push_back(mine[next]);
    std::vector<const BatchJob*> todo;
    for (const BatchJob* j : group) {
      if (options.resume && unchanged(*j)) {
        entries[j->number] = previous[j->number];
        ++summary.skipped;
        report(*j, "unchanged", 0);
      } else {
        todo.push_back(j);
      }
    }
    if (todo.empty()) continue;
    // The mesh loaded and its BVH built once for all its views and styles.
    const BatchMesh& bm = m.meshes[mi];
    Stopwatch clock;
    View base;
    base.width = m.width, base.height = m.height, base.model_up = bm.model_up;
    MeshLoadOptions load;
    load.weld_tolerance = bm.weld;
    const Mesh mesh = LoadMeshForView(bm.path, &base, load);
    if (!mesh_sha.count(mi)) mesh_sha[mi] = bm.path.empty() ? "built-in" : FileSha256Hex(bm.path);
    Renderer renderer(mesh);
    mesh.Edges();
    ++summary.meshes_loaded;
    summary.load_ms += clock.LapMs();
    std::map<int, std::optional<float>> auto_azimuth;  // per view, chosen once
    // Per style and view, the last turntable frame drawn by example (it seeds the next).
    std::map<std::pair<int, int>, ExemplarCoherence> coherence;
    for (const BatchJob* j : todo) {
      const BatchView& v = m.views[j->view];
      View view = base;
      view.elevation_deg = v.elevation_deg;
      if (j->frame >= 0)
        view.azimuth_deg = v.start_deg + 360.0f * float(j->frame) / float(v.frames);
      else
        view.azimuth_deg = v.azimuth_deg;
      if (!view.azimuth_deg && v.choice == "auto" && !bm.path.empty()) {
        if (!auto_azimuth.count(j->view)) {
          const AutoView chosen = ChooseAutoView(renderer, view);
          auto_azimuth[j->view] =
              chosen.front_kept ? std::nullopt : std::optional<float>(chosen.azimuth_deg);
        }
        view.azimuth_deg = auto_azimuth[j->view];
        if (view.azimuth_deg) view.light_azimuth_deg = *view.azimuth_deg;  // chosen together
      }
      // The light turns with the camera when asked (a turntable's back lit as its front).
      if (v.light_follows_view && view.azimuth_deg) view.light_azimuth_deg = *view.azimuth_deg;
      if (!view.IsValid(&why)) throw InputError(m.path + ": view '" + v.name + "': " + why);
      clock.LapMs();
      const BatchStyle& bs = m.styles[j->style];
      const RenderPasses& passes = renderer.Render(view, bs.style);
      std::optional<ByExampleResult> drawn;
      if (bs.exemplar) {
        // A turntable's frames seed each other: the last frame of this view and style.
        const auto key = std::make_pair(j->style, j->view);
        const auto last = coherence.find(key);
        drawn = RenderByExample(passes, bs.style, *bs.exemplar,
                                j->frame > 0 && last != coherence.end() ? &last->second : nullptr);
        if (j->frame >= 0) coherence[key] = drawn->coherence;
      }
      const double render_ms = clock.LapMs();
      WriteImage(drawn ? drawn->image : passes.final_image, j->output);
      const double write_ms = clock.LapMs();
      summary.render_ms += render_ms, summary.write_ms += write_ms;
      ++summary.rendered;
      entries[j->number] = {{"job", j->number},
                            {"mesh", bm.name},
                            {"style", m.styles[j->style].name},
                            {"view", v.name},
                            {"frame", j->frame >= 0 ? json(j->frame) : json()},
                            {"azimuth_deg", view.azimuth_deg.value_or(0.0f)},
                            {"output", j->output},
                            {"output_sha256", FileSha256Hex(j->output)},
                            {"inputs",
                             {{"mesh", bm.path.empty() ? "built-in" : bm.path},
                              {"mesh_sha256", mesh_sha[mi]},
                              {"style_sha256", m.styles[j->style].sha256},
                              {"view", ViewJson(m, *j)},
                              {"campelo_version", kCampeloVersion}}},
                            {"timings_ms", {{"render", render_ms}, {"write", write_ms}}}};
      report(*j, "rendered", render_ms + write_ms);
      if (summary.rendered % 16 == 0)
        WriteIndex(m, index_path, entries, options.shard, options.shards);
    }
  }
  WriteIndex(m, index_path, entries, options.shard, options.shards, &summary);
  summary.index_path = index_path;
  if (options.shards == 1 && options.parts == 1) summary.videos = MakeVideos(m);
  summary.total_ms = total.LapMs();
  return summary;
}

}  // namespace campelo
