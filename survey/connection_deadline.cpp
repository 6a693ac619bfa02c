#include "survey/connection_deadline.h"

#include <arpa/inet.h>
#include <dirent.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <map>
#include <string>

namespace campelo {
namespace {

// "socket:[12345]" → 12345; 0 when the descriptor is not a socket (or is gone).
unsigned long SocketInode(int fd) {
  char link[64], target[64];
  std::snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
  const ssize_t n = ::readlink(link, target, sizeof target - 1);
  if (n <= 0) return 0;
  target[n] = '\0';
  if (std::string(target).rfind("socket:[", 0) != 0) return 0;
  return std::strtoul(target + 8, nullptr, 10);
}

// The local port of a connected TCP socket; -1 for a listener or anything else.
int ConnectedLocalPort(int fd) {
  sockaddr_storage local{}, peer{};
  socklen_t ll = sizeof local, pl = sizeof peer;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &ll) != 0) return -1;
  if (::getpeername(fd, reinterpret_cast<sockaddr*>(&peer), &pl) != 0) return -1;
  if (local.ss_family == AF_INET) return ntohs(reinterpret_cast<sockaddr_in*>(&local)->sin_port);
  if (local.ss_family == AF_INET6) return ntohs(reinterpret_cast<sockaddr_in6*>(&local)->sin6_port);
  return -1;
}

}  // namespace

ConnectionDeadline::ConnectionDeadline(int port, double seconds)
    : port_(port), seconds_(seconds), thread_([this] { Watch(); }) {}

ConnectionDeadline::~ConnectionDeadline() {
  stop_ = true;
  thread_.join();
}

void ConnectionDeadline::Watch() {
  using Clock = std::chrono::steady_clock;
  std::map<unsigned long, Clock::time_point> first_seen;  // by socket inode
  while (!stop_) {
    const Clock::time_point now = Clock::now();
    std::map<unsigned long, Clock::time_point> seen;
    if (DIR* dir = ::opendir("/proc/self/fd")) {
      while (const dirent* entry = ::readdir(dir)) {
        const int fd = std::atoi(entry->d_name);
        if (fd <= 2 || fd == ::dirfd(dir)) continue;
        const unsigned long inode = SocketInode(fd);
        if (!inode || ConnectedLocalPort(fd) != port_) continue;
        const auto it = first_seen.find(inode);
        const Clock::time_point since = it == first_seen.end() ? now : it->second;
        seen[inode] = since;
        // The same connection still (a closed descriptor reused since would be another inode).
        if (std::chrono::duration<double>(now - since).count() > seconds_ &&
            SocketInode(fd) == inode) {
          ::shutdown(fd, SHUT_RDWR);
          ++expired_;
          seen.erase(inode);
        }
      }
      ::closedir(dir);
    }
    first_seen = std::move(seen);
    for (int i = 0; i < 5 && !stop_; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

}  // namespace campelo
