// Loadable modules of campelo (campelo_image_io.so, campelo_window.so): heavy libraries that
// only some commands need are opened on first use instead of being mapped into every process.
// One search for all of them, so that every binary (the executable, the tests, the Python
// module, a program built against the installed package) finds the same files.
#pragma once

#include <string>

namespace campelo {

// Opens `module_file` (a file name, e.g. "campelo_image_io.so") and returns its extern "C"
// function `entry`. Looks in, in order: $CAMPELO_MODULE_DIR; the directory an installed
// package's consumer was told (its config defines campelo_module_dir); beside the binary that
// holds this code and beside the running executable, each also at ../lib/campelo/; the build
// tree; the configured install prefix. Modules are never closed. Throws EnvironmentError that
// names every place looked in (a broken installation, not the user's input).
void* LoadModuleEntry(const std::string& module_file, const std::string& entry);

// The table of functions a module's entry point `const T* entry()` returns, loaded once.
template <class T>
const T& LoadModuleTable(const std::string& module_file, const std::string& entry) {
  using Entry = const T* (*)();
  return *reinterpret_cast<Entry>(LoadModuleEntry(module_file, entry))();
}

}  // namespace campelo
