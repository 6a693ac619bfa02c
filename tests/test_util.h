// Helpers for the tests: a fresh temporary folder per test, and the shared data folder.
#pragma once

#include <filesystem>
#include <string>

namespace campelo::testing {

// A new empty folder under the system temp dir, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  std::string File(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

void WriteFile(const std::string& path, const std::string& bytes);
std::string SharedPath(const std::string& relative);
bool SharedAvailable();

}  // namespace campelo::testing
