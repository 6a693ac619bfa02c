#include "core/temp_cleanup.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <mutex>

namespace campelo {

namespace {

// A fixed table of slots: the handler may only touch what needs no allocation. Each path is
// written before its slot is published.
constexpr int kTempSlots = 256;
struct TempSlot {
  std::atomic<int> state{0};  // 0 free, 1 being filled, 2 a file, 3 a folder
  char path[4096] = {};
};
TempSlot g_temp_slots[kTempSlots];

// Removes a folder and what it holds with async-signal-safe calls only (openat, unlinkat and
// the getdents behind readdir on an fd we opened; no allocation beyond the stack). Report
// folders are a few levels deep; deeper ones stop at kMaxDepth and are left.
void RemoveTreeAt(int parent_fd, const char* name, int depth) {
  constexpr int kMaxDepth = 8;
  if (::unlinkat(parent_fd, name, 0) == 0) return;
  if (depth > kMaxDepth) return;
  const int fd = ::openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  DIR* dir = ::fdopendir(fd);  // glibc's fdopendir allocates once; acceptable at death
  if (!dir) {
    ::close(fd);
    return;
  }
  while (const dirent* e = ::readdir(dir)) {
    if (std::strcmp(e->d_name, ".") == 0 || std::strcmp(e->d_name, "..") == 0) continue;
    RemoveTreeAt(fd, e->d_name, depth + 1);
  }
  ::closedir(dir);
  ::unlinkat(parent_fd, name, AT_REMOVEDIR);
}

extern "C" void RemoveTempsAndDie(int signal_number) {
  for (TempSlot& slot : g_temp_slots) {
    const int state = slot.state.load();
    if (state == 2) ::unlink(slot.path);
    if (state == 3) RemoveTreeAt(AT_FDCWD, slot.path, 0);
  }
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

}  // namespace

void InstallTempCleanupHandlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(s, nullptr, &old) != 0) continue;
      if (old.sa_handler == SIG_IGN) continue;  // nohup, or a shell's background job
      struct sigaction action {};
      action.sa_handler = RemoveTempsAndDie;
      sigemptyset(&action.sa_mask);
      ::sigaction(s, &action, nullptr);
    }
  });
}

RegisteredTemp::RegisteredTemp(const std::string& path, bool is_folder) {
  if (path.size() >= sizeof(TempSlot::path)) return;  // then only removed on ordinary failure
  for (int i = 0; i < kTempSlots; ++i) {
    int expected = 0;
    if (!g_temp_slots[i].state.compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_temp_slots[i].path, path.c_str(), path.size() + 1);
    g_temp_slots[i].state.store(is_folder ? 3 : 2);
    slot_ = i;
    return;
  }
}

RegisteredTemp::~RegisteredTemp() {
  if (slot_ >= 0) g_temp_slots[slot_].state.store(0);
}

}  // namespace campelo
