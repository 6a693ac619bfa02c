// core/module_loader.h: the build tree's modules are found from the test binary, a missing
// module is an EnvironmentError that names where it was looked for, and the image codec and the
// window module both load.
#include "core/module_loader.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "core/image_codec.h"

namespace campelo {
namespace {

TEST(ModuleLoader, FindsTheBuildTreesModules) {
  EXPECT_NE(LoadModuleEntry("campelo_image_io.so", "campelo_image_codec"), nullptr);
  EXPECT_NE(LoadModuleEntry("campelo_window.so", "campelo_highgui"), nullptr);
  EXPECT_NO_THROW(LoadedImageCodec());
}

TEST(ModuleLoader, AMissingModuleNamesEveryPlaceLookedIn) {
  setenv("CAMPELO_MODULE_DIR", "/nonexistent/campelo-modules", 1);
  try {
    LoadModuleEntry("campelo_no_such_module.so", "entry");
    ADD_FAILURE() << "no error";
  } catch (const EnvironmentError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot load campelo_no_such_module.so"), std::string::npos) << what;
    EXPECT_NE(what.find("/nonexistent/campelo-modules/campelo_no_such_module.so: not there"),
              std::string::npos)
        << what;
    // Each folder is named once, though the executable is also the binary that holds the code.
    std::vector<std::string> lines;
    for (size_t at = what.find("\n  "); at != std::string::npos; at = what.find("\n  ", at + 1))
      lines.push_back(what.substr(at + 3, what.find('\n', at + 1) - at - 3));
    EXPECT_GE(lines.size(), 3u) << what;
    for (size_t i = 0; i < lines.size(); ++i)
      for (size_t j = i + 1; j < lines.size(); ++j) EXPECT_NE(lines[i], lines[j]) << what;
  }
  unsetenv("CAMPELO_MODULE_DIR");
}

TEST(ModuleLoader, AMissingEntryPointIsNamed) {
  try {
    LoadModuleEntry("campelo_image_io.so", "no_such_entry");
    ADD_FAILURE() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("no entry point no_such_entry"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace campelo
