// Temporary outputs removed when the process is interrupted: the atomic writers register each
// temporary file or folder they create, and, once the executable has asked for it, SIGINT,
// SIGTERM and SIGHUP remove them before the process dies of the signal. A library never installs
// process-wide handlers on its own (a Python interpreter or a Jupyter kernel keeps its Ctrl-C),
// and a signal the parent left ignored (nohup, a shell's `&` job) stays ignored.
#pragma once

#include <string>

namespace campelo {

// Installs the handlers (once; later calls do nothing). For executables only.
void InstallTempCleanupHandlers();

// A temporary path registered for removal on a signal for as long as the object lives. A folder
// is removed with what it holds. Destroying it only unregisters: removing the path on an
// ordinary failure is the owner's job.
class RegisteredTemp {
 public:
  RegisteredTemp(const std::string& path, bool is_folder);
  ~RegisteredTemp();
  RegisteredTemp(const RegisteredTemp&) = delete;
  RegisteredTemp& operator=(const RegisteredTemp&) = delete;

 private:
  int slot_ = -1;
};

}  // namespace campelo
