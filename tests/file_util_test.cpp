// core/file_util.h: atomic writes leave nothing behind — not on an exception, not when the
// process is killed by SIGTERM in the middle of writing; output-path checks.
#include "core/file_util.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "tests/test_util.h"

namespace campelo {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

size_t Entries(const fs::path& dir) {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(FileUtil, AFailedWriteLeavesNothing) {
  TempDir dir;
  EXPECT_THROW(WriteAtomically(dir.File("out.txt"),
                               [](const std::string& temp) {
                                 std::ofstream(temp) << "half";
                                 throw InputError("stop");
                               }),
               InputError);
  EXPECT_EQ(Entries(dir.path()), 0u);
}

TEST(FileUtil, KilledWhileWritingLeavesNoTemporaryFile) {
  TempDir dir;
  const std::string out = dir.File("out.txt");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    WriteAtomically(out, [](const std::string& temp) {
      std::ofstream(temp) << "half of it";
      std::raise(SIGTERM);  // killed mid-write
    });
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_EQ(Entries(dir.path()), 0u) << "a temporary file was left behind";
}

TEST(FileUtil, OutputPathsAreCheckedBeforeTheWork) {
  TempDir dir;
  fs::create_directories(dir.File("folder"));
  std::ofstream(dir.File("file")) << "x";
  EXPECT_THROW(CheckOutputFile(dir.File("folder")), InputError);
  EXPECT_THROW(CheckOutputFile(dir.File("missing/out.png")), InputError);
  EXPECT_NO_THROW(CheckOutputFile(dir.File("out.png")));
  EXPECT_THROW(CheckOutputDir(dir.File("file")), InputError);
  EXPECT_THROW(CheckOutputDir(dir.File("file/inside")), InputError);
  EXPECT_NO_THROW(CheckOutputDir(dir.File("new/deeper")));
  EXPECT_NO_THROW(CheckOutputDir(dir.File("folder")));
}

}  // namespace
}  // namespace campelo
