// core/file_util.h: atomic writes leave nothing behind — not on an exception, not when the
// process is killed by SIGTERM in the middle of writing; output-path checks.
#include "core/file_util.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/utf8.h"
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

TEST(FolderTransaction, AReportFolderIsWrittenWholeOrNotAtAll) {
  TempDir dir;
  const std::string report = dir.File("report");
  // A failure halfway leaves nothing: no folder, no hidden temporary.
  EXPECT_THROW(WriteFolderAtomically(report,
                                     [](const std::string& tmp) {
                                       WriteTextAtomically(tmp + "/a.csv", "a\n");
                                       throw InputError("a value that cannot be written");
                                     }),
               InputError);
  EXPECT_FALSE(fs::exists(report));
  EXPECT_EQ(Entries(dir.File("")), 0u);
  // A success puts the folder in place; a rerun replaces it whole (no stale file survives).
  WriteFolderAtomically(report, [](const std::string& tmp) {
    WriteTextAtomically(tmp + "/a.csv", "1\n");
    WriteTextAtomically(tmp + "/old_only.csv", "x\n");
  });
  WriteFolderAtomically(report,
                        [](const std::string& tmp) { WriteTextAtomically(tmp + "/a.csv", "2\n"); });
  EXPECT_EQ(ReadWholeFile(report + "/a.csv"), "2\n");
  EXPECT_FALSE(fs::exists(report + "/old_only.csv"));
  EXPECT_EQ(Entries(dir.File("")), 1u);
  // A failed rerun keeps the earlier report as it was.
  EXPECT_THROW(WriteFolderAtomically(report, [](const std::string&) { throw InputError("no"); }),
               InputError);
  EXPECT_EQ(ReadWholeFile(report + "/a.csv"), "2\n");
  EXPECT_EQ(Entries(dir.File("")), 1u);
}

TEST(Utf8, WellFormedSequencesOnly) {
  EXPECT_EQ(FirstInvalidUtf8("plain ascii"), std::string_view::npos);
  EXPECT_EQ(FirstInvalidUtf8("Ant\xC3\xB3nio \xE2\x80\x94 \xF0\x9F\x8E\xA8"),
            std::string_view::npos);
  EXPECT_EQ(FirstInvalidUtf8("ab\xFF"), 2u);            // never in UTF-8
  EXPECT_EQ(FirstInvalidUtf8("a\xC3"), 1u);             // truncated
  EXPECT_EQ(FirstInvalidUtf8("\xC0\xAF"), 0u);          // overlong '/'
  EXPECT_EQ(FirstInvalidUtf8("\xED\xA0\x80"), 0u);      // a surrogate
  EXPECT_EQ(FirstInvalidUtf8("\xF4\x90\x80\x80"), 0u);  // above U+10FFFF
  EXPECT_EQ(FirstInvalidUtf8("ok\xE2\x28\xA1"), 2u);    // a bad continuation
}

TEST(Utf8, CsvFilesMustBeUtf8AndMayStartWithAByteOrderMark) {
  TempDir dir;
  testing::WriteFile(dir.File("bom.csv"), "\xEF\xBB\xBFsubject,q1\nana,5\n");
  EXPECT_EQ(ReadCsv(dir.File("bom.csv")).header[0], "subject");
  testing::WriteFile(dir.File("latin1.csv"), "subject,q1\nana,5\nJo\xE3o,6\n");
  try {
    ReadCsv(dir.File("latin1.csv"));
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("latin1.csv: line 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not UTF-8"), std::string::npos);
  }
}

}  // namespace
}  // namespace campelo
