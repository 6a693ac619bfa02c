// Finds and opens campelo_image_io.so (core/image_codec.h), once per process.
#include "core/image_codec.h"

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <vector>

#include "core/error.h"

// A program built against an installed campelo defines this (the package's config generates
// it with the install prefix's path); the campelo executable and the Python module leave it
// undefined and find the module beside themselves.
extern "C" {
extern const char campelo_image_io_module_path[] __attribute__((weak));
}

namespace campelo {
namespace {

constexpr const char* kModuleName = "campelo_image_io.so";

void AddBeside(const std::filesystem::path& file, std::vector<std::string>* places) {
  if (file.empty()) return;
  const std::filesystem::path dir = file.parent_path();
  places->push_back((dir / kModuleName).string());
  places->push_back((dir / ".." / "lib" / "campelo" / kModuleName).lexically_normal().string());
}

// In the order tried: an explicit override, the consumer's installed path, beside the binary
// that holds this code (the executable, or the Python module's .so), beside the running
// executable, then the build tree and the configured install prefix.
std::vector<std::string> Places() {
  std::vector<std::string> places;
  if (const char* env = std::getenv("CAMPELO_IMAGE_IO")) places.emplace_back(env);
  if (campelo_image_io_module_path) places.emplace_back(campelo_image_io_module_path);
  Dl_info info{};
  if (dladdr(reinterpret_cast<const void*>(&Places), &info) && info.dli_fname)
    AddBeside(info.dli_fname, &places);
  std::error_code ec;
  AddBeside(std::filesystem::read_symlink("/proc/self/exe", ec), &places);
#ifdef CAMPELO_IMAGE_IO_BUILD_PATH
  places.emplace_back(CAMPELO_IMAGE_IO_BUILD_PATH);
#endif
#ifdef CAMPELO_IMAGE_IO_INSTALL_PATH
  places.emplace_back(CAMPELO_IMAGE_IO_INSTALL_PATH);
#endif
  return places;
}

const ImageCodec* Load(std::string* why) {
  for (const std::string& place : Places()) {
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
    using Entry = const ImageCodec* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "campelo_image_codec"));
    if (!entry) {
      *why += "\n  " + place + ": no campelo_image_codec entry point";
      continue;
    }
    return entry();  // never closed: the codec lives as long as the process
  }
  return nullptr;
}

}  // namespace

const ImageCodec& LoadedImageCodec() {
  static std::once_flag once;
  static const ImageCodec* codec = nullptr;
  static std::string why;
  std::call_once(once, [] { codec = Load(&why); });
  if (!codec) {
    throw EnvironmentError(
        std::string("cannot load the image reader and writer (") + kModuleName +
        ", OpenImageIO); set CAMPELO_IMAGE_IO to its path or reinstall campelo. Looked in:" + why);
  }
  return *codec;
}

}  // namespace campelo
