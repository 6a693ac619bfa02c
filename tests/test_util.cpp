#include "tests/test_util.h"

#include <unistd.h>

#include <atomic>
#include <fstream>

namespace campelo::testing {

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = std::filesystem::temp_directory_path() /
          ("campelo_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void WriteFile(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

std::string SharedPath(const std::string& relative) {
  return std::string(CAMPELO_SHARED_DIR) + "/" + relative;
}

bool SharedAvailable() { return std::filesystem::exists(SharedPath("models/igea.ply")); }

}  // namespace campelo::testing
