// Harness support for the report folders `campelo export notebook` reads: a folder made once
// with valid files (`fixtures`, and a 2×2 PNG under each name in `pngs`), in which every
// fuzzer input becomes `json_name` before the notebook is built.
#pragma once

#include <filesystem>
#include <fstream>
#include <initializer_list>

#include "core/image.h"
#include "fuzz/fuzz_input.h"
#include "notebooks_export/notebook_export.h"

namespace campelo::fuzz {

template <typename Fixtures>
int RunReportFolder(const uint8_t* data, size_t size, const char* folder, const char* json_name,
                    std::initializer_list<const char*> pngs, const Fixtures& fixtures) {
  return Run(data, size, ".json", [&](const std::string& path) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::path(path).parent_path() / folder;
    static bool made = false;  // the folder is private to the process (fuzz_input.h)
    if (!made) {
      fs::create_directories(dir);
      Image png;
      png.Resize(2, 2, 3);
      for (const char* name : pngs) WriteImage(png, (dir / name).string());
      fixtures(dir);
      made = true;
    }
    fs::copy_file(path, dir / json_name, fs::copy_options::overwrite_existing);
    BuildNotebook(dir.string(), dir.string(), "figures");
  });
}

}  // namespace campelo::fuzz
