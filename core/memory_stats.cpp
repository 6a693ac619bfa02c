#include "core/memory_stats.h"

#include <fstream>
#include <string>

namespace campelo {
namespace {

// A "Name:   1234 kB" line of /proc/self/status.
size_t StatusKb(const char* name) {
  std::ifstream status("/proc/self/status");
  std::string key;
  size_t kb = 0;
  while (status >> key) {
    if (key == name) {
      status >> kb;
      return kb;
    }
    status.ignore(1 << 12, '\n');
  }
  return 0;
}

}  // namespace

size_t CurrentRssBytes() { return StatusKb("VmRSS:") * 1024; }
size_t PeakRssBytes() { return StatusKb("VmHWM:") * 1024; }

bool ResetPeakRss() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
  clear.flush();
  return bool(clear);
}

}  // namespace campelo
