// A total deadline for every connection of a server whose library only bounds each read: a
// client that sends a header line every few seconds (slowloris) keeps a worker forever under
// cpp-httplib's per-read timeout. A watchdog thread finds this process's TCP connections on the
// server's port (/proc/self/fd, each socket known by its inode so a reused descriptor is a new
// connection) and shuts down any older than the deadline; the server's read then fails and it
// closes the socket as usual. Linux only, as the rest of the server.
#pragma once

#include <atomic>
#include <thread>

namespace campelo {

class ConnectionDeadline {
 public:
  // Watches connections to local `port`; `seconds` > 0.
  ConnectionDeadline(int port, double seconds);
  ~ConnectionDeadline();
  ConnectionDeadline(const ConnectionDeadline&) = delete;
  ConnectionDeadline& operator=(const ConnectionDeadline&) = delete;

  // Connections shut down so far.
  int Expired() const { return expired_.load(); }

 private:
  void Watch();
  int port_;
  double seconds_;
  std::atomic<bool> stop_{false};
  std::atomic<int> expired_{0};
  std::thread thread_;
};

}  // namespace campelo
