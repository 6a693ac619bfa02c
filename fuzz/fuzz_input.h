// libFuzzer harness support: each harness hands the fuzzer's bytes to one of campelo's readers
// through a file (the readers take paths, as the commands do). Bad input must end as an
// InputError (exit 2); any other exception, a crash, a hang or a sanitizer report is a bug.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include "core/error.h"
#include "core/limits.h"

namespace campelo::fuzz {

// A folder private to the process, removed with everything in it when the process ends
// (libFuzzer ends a run with exit(), which runs static destructors; a crash leaves the input).
class InputFolder {
 public:
  InputFolder() {
    char pattern[] = "/tmp/campelo_fuzz_XXXXXX";
    const char* made = mkdtemp(pattern);
    if (!made) std::abort();
    path_ = made;
  }
  ~InputFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The bytes as a file with this extension, in the process's folder.
inline std::string WriteInput(const uint8_t* data, size_t size, const std::string& extension) {
  static const InputFolder folder;
  const std::string path = folder.path() + "/input" + extension;
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), long(size));
  return path;
}

// Runs the reader: InputError is the expected answer to bad bytes; anything else aborts, which
// libFuzzer reports with the input that caused it.
template <typename Reader>
int Run(const uint8_t* data, size_t size, const std::string& extension, const Reader& read) {
  static const bool limited = [] {
    Limits limits;
    limits.max_image_mpx = 4;  // memory-bounded like the CI machine, not like a museum scan
    SetLimits(limits);
    SetWarningSink([](const std::string&) {});  // warnings are answers too; they need no printing
    return true;
  }();
  (void)limited;
  const std::string path = WriteInput(data, size, extension);
  try {
    read(path);
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n", e.what());
    std::abort();
  }
  return 0;
}

}  // namespace campelo::fuzz
