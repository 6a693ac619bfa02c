#include "core/module_loader.h"

#include <dlfcn.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

#include "core/error.h"

// A program built against an installed campelo defines this (the package's config generates it
// with the install prefix's module directory); the campelo executable and the Python module
// leave it undefined and find their modules beside themselves.
extern "C" {
extern const char campelo_module_dir[] __attribute__((weak));
}

namespace campelo {
namespace {

void AddBeside(const std::filesystem::path& binary, std::vector<std::filesystem::path>* dirs) {
  if (binary.empty()) return;
  dirs->push_back(binary.parent_path());
  dirs->push_back((binary.parent_path() / ".." / "lib" / "campelo").lexically_normal());
}

// Whether `binary` lies inside the build tree this code was compiled in.
bool InBuildTree(const std::filesystem::path& binary) {
#ifdef CAMPELO_BUILD_TREE
  std::error_code ec;
  const std::string tree = std::filesystem::weakly_canonical(CAMPELO_BUILD_TREE, ec).string();
  const std::string file = std::filesystem::weakly_canonical(binary, ec).string();
  return !tree.empty() && file.rfind(tree + "/", 0) == 0;
#else
  return false;
#endif
}

std::vector<std::filesystem::path> SearchDirectories() {
  std::vector<std::filesystem::path> dirs;
  if (const char* env = std::getenv("CAMPELO_MODULE_DIR"); env && *env) dirs.emplace_back(env);
  if (campelo_module_dir) dirs.emplace_back(campelo_module_dir);
  Dl_info info{};
  std::filesystem::path holder;
  if (dladdr(reinterpret_cast<const void*>(&SearchDirectories), &info) && info.dli_fname)
    holder = info.dli_fname;
  AddBeside(holder, &dirs);
  std::error_code ec;
  AddBeside(std::filesystem::read_symlink("/proc/self/exe", ec), &dirs);
#ifdef CAMPELO_MODULE_BUILD_DIR
  // Only for the build tree's own binaries (tests, fuzzers, the Python module there): an
  // installed program must find the installed modules, never a build tree that happens to exist.
  if (InBuildTree(holder)) dirs.emplace_back(CAMPELO_MODULE_BUILD_DIR);
#endif
#ifdef CAMPELO_MODULE_INSTALL_DIR
  dirs.emplace_back(CAMPELO_MODULE_INSTALL_DIR);
#endif
  // The binary holding this code is often the executable itself: each folder once.
  std::vector<std::filesystem::path> unique;
  for (const auto& dir : dirs)
    if (std::find(unique.begin(), unique.end(), dir) == unique.end()) unique.push_back(dir);
  return unique;
}

void* Load(const std::string& module_file, const std::string& entry, std::string* why) {
  for (const std::filesystem::path& dir : SearchDirectories()) {
    const std::string place = (dir / module_file).string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(place, ec)) {
      *why += "\n  " + place + ": not there";
      continue;
    }
    void* handle = dlopen(place.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      *why += "\n  " + place + ": " + dlerror();
      continue;
    }
    if (void* function = dlsym(handle, entry.c_str())) return function;
    *why += "\n  " + place + ": no entry point " + entry;
  }
  return nullptr;
}

}  // namespace

void* LoadModuleEntry(const std::string& module_file, const std::string& entry) {
  static std::mutex mutex;
  static std::map<std::string, std::pair<void*, std::string>>
      loaded;  // file:entry → (function, why)
  std::lock_guard lock(mutex);
  const std::string key = module_file + ":" + entry;
  auto it = loaded.find(key);
  if (it == loaded.end()) {
    std::string why;
    void* function = Load(module_file, entry, &why);
    it = loaded.emplace(key, std::make_pair(function, why)).first;
  }
  if (!it->second.first) {
    throw EnvironmentError("cannot load " + module_file +
                           " (reinstall campelo, or set CAMPELO_MODULE_DIR to the folder that "
                           "holds it). Looked in:" +
                           it->second.second);
  }
  return it->second.first;
}

}  // namespace campelo
