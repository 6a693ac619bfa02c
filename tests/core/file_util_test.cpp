// core/file_util.h: atomic writes leave nothing behind — not on an exception, not when the
// process is killed by SIGTERM in the middle of writing; output-path checks.
#include "core/file_util.h"

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "core/csv.h"
#include "core/error.h"
#include "core/image.h"
#include "core/provenance.h"
#include "core/temp_cleanup.h"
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
    InstallTempCleanupHandlers();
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
  EXPECT_THROW(WriteFolderAtomically(report, "evaluate",
                                     [](const std::string& tmp) {
                                       WriteTextAtomically(tmp + "/a.csv", "a\n");
                                       throw InputError("a value that cannot be written");
                                     }),
               InputError);
  EXPECT_FALSE(fs::exists(report));
  EXPECT_EQ(Entries(dir.File("")), 0u);
  // A success puts the folder in place; a rerun replaces it whole (no stale file survives).
  WriteFolderAtomically(report, "evaluate", [](const std::string& tmp) {
    WriteTextAtomically(tmp + "/a.csv", "1\n");
    WriteTextAtomically(tmp + "/old_only.csv", "x\n");
    WriteProvenance(tmp, "evaluate", "campelo evaluate p.json --report report", {});
  });
  WriteFolderAtomically(report, "evaluate", [](const std::string& tmp) {
    WriteTextAtomically(tmp + "/a.csv", "2\n");
    WriteProvenance(tmp, "evaluate", "campelo evaluate p.json --report report", {});
  });
  EXPECT_EQ(ReadWholeFile(report + "/a.csv"), "2\n");
  EXPECT_FALSE(fs::exists(report + "/old_only.csv"));
  EXPECT_EQ(Entries(dir.File("")), 1u);
  // A failed rerun keeps the earlier report as it was.
  EXPECT_THROW(
      WriteFolderAtomically(report, "evaluate", [](const std::string&) { throw InputError("no"); }),
      InputError);
  EXPECT_EQ(ReadWholeFile(report + "/a.csv"), "2\n");
  EXPECT_EQ(Entries(dir.File("")), 1u);
}

TEST(FolderTransaction, AFolderThatIsNotAReportOfThatKindIsNeverReplaced) {
  TempDir dir;
  const std::string home = dir.File("home");
  fs::create_directories(home + "/.ssh");
  fs::create_directories(home + "/Documents");
  testing::WriteFile(home + "/.ssh/id_ed25519", "key");
  const auto write = [](const std::string& tmp) { WriteTextAtomically(tmp + "/a.csv", "1\n"); };
  EXPECT_THROW(WriteFolderAtomically(home, "evaluate", write), InputError);
  EXPECT_THROW(CheckReplaceableReportDir(home, "evaluate"), InputError);
  EXPECT_EQ(ReadWholeFile(home + "/.ssh/id_ed25519"), "key");
  EXPECT_TRUE(fs::is_directory(home + "/Documents"));
  EXPECT_EQ(Entries(dir.path()), 1u) << "no temporary folder is left beside it";
  // A report of another command is not this command's to replace.
  const std::string survey = dir.File("survey");
  WriteFolderAtomically(survey, "survey report", [&](const std::string& tmp) {
    write(tmp);
    WriteProvenance(tmp, "survey report", "campelo survey report --report survey", {});
  });
  try {
    WriteFolderAtomically(survey, "evaluate", write);
    ADD_FAILURE() << "a survey report was replaced by an evaluation";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'survey report'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ReportKindOf(survey), "survey report");
  // An empty folder (made beforehand with mkdir) is taken.
  fs::create_directories(dir.File("empty"));
  EXPECT_NO_THROW(WriteFolderAtomically(dir.File("empty"), "evaluate", write));
  EXPECT_TRUE(fs::exists(dir.File("empty/a.csv")));
  // A report written before the kind was recorded is known by its command line.
  fs::create_directories(dir.File("old"));
  testing::WriteFile(dir.File("old/provenance.json"),
                     R"({"campelo_version": "0.9", "command_line": )"
                     R"("campelo --max-image-mpx 9 calibrate lines s.png --report old", )"
                     R"("inputs": []})");
  EXPECT_EQ(ReportKindOf(dir.File("old")), "calibrate lines");
  EXPECT_NO_THROW(CheckReplaceableReportDir(dir.File("old"), "calibrate lines"));
  EXPECT_THROW(CheckReplaceableReportDir(dir.File("old"), "evaluate"), InputError);
}

TEST(FolderTransaction, TheCurrentFolderAndItsAncestorsAreRefused) {
  TempDir dir;
  const fs::path before = fs::current_path();
  fs::create_directories(dir.File("work"));
  fs::current_path(dir.File("work"));
  testing::WriteFile("keep.txt", "x");
  const auto write = [](const std::string& tmp) { WriteTextAtomically(tmp + "/a.csv", "1\n"); };
  for (const char* d : {".", "./", "..", "../..", "/", "../work"})
    EXPECT_THROW(WriteFolderAtomically(d, "evaluate", write), InputError) << d;
  EXPECT_TRUE(fs::exists("keep.txt"));
  fs::current_path(before);
  EXPECT_EQ(Entries(dir.path()), 1u);
}

TEST(FolderTransaction, KilledWhileWritingAReportLeavesNoFolder) {
  TempDir dir;
  const std::string report = dir.File("report");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    InstallTempCleanupHandlers();
    FolderTransaction folder(report, "evaluate");
    fs::create_directories(folder.path() + "/plots");
    WriteTextAtomically(folder.path() + "/plots/a.svg", "<svg/>");
    WriteTextAtomically(folder.path() + "/a.csv", "1\n");
    std::raise(SIGTERM);
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM);
  EXPECT_EQ(Entries(dir.path()), 0u) << "the hidden report folder was left behind";
}

// Device nodes, FIFOs and links are written through, never renamed over.
TEST(FileUtil, OnlyRegularFilesAreReplaced) {
  TempDir dir;
  // A symbolic link keeps being one; its target gets the content.
  testing::WriteFile(dir.File("target.txt"), "old");
  fs::create_symlink(dir.File("target.txt"), dir.File("link.txt"));
  WriteTextAtomically(dir.File("link.txt"), "new");
  EXPECT_TRUE(fs::is_symlink(dir.File("link.txt")));
  EXPECT_EQ(ReadWholeFile(dir.File("target.txt")), "new");
  // A FIFO stays a FIFO, and its reader gets the bytes.
  const std::string fifo = dir.File("pipe.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = ReadWholeFile(fifo); });
  WriteTextAtomically(fifo, "a,b\n1,2\n");
  reader.join();
  EXPECT_EQ(received, "a,b\n1,2\n");
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  // A character device (the system's /dev/null) stays one.
  WriteTextAtomically("/dev/null", "discarded");
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  // /dev/full is a device that is always full: the write fails, with the reason, exit 1.
  try {
    WriteTextAtomically("/dev/full", "x");
    ADD_FAILURE() << "a write to /dev/full succeeded";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left"), std::string::npos) << e.what();
  }
  ASSERT_EQ(::lstat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(Entries(dir.path()), 3u);
}

TEST(FileUtil, TemporariesOfDeadProcessesAreRemoved) {
  TempDir dir;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) _exit(0);
  ASSERT_EQ(waitpid(child, nullptr, 0), child);  // a process that is no more
  const std::string dead = std::to_string(child), alive = std::to_string(::getppid());
  for (const std::string& name : std::vector<std::string>{
           ".out.tmp" + dead + "-3.png", ".out.tmp" + dead + ".png", ".out.tmp" + alive + "-1.png",
           ".out.tmpnotes.png", ".other.tmp" + dead + "-1.png", "out.png"})
    testing::WriteFile(dir.File(name), "x");
  EXPECT_EQ(RemoveStaleTemporaries(dir.File("out.png")), 2);
  EXPECT_FALSE(fs::exists(dir.File(".out.tmp" + dead + "-3.png")));
  EXPECT_TRUE(fs::exists(dir.File(".out.tmp" + alive + "-1.png")));  // still being written
  EXPECT_TRUE(fs::exists(dir.File(".out.tmpnotes.png")));
  EXPECT_TRUE(fs::exists(dir.File(".other.tmp" + dead + "-1.png")));
  EXPECT_EQ(Entries(dir.path()), 4u);
}

TEST(FileUtil, ThreadsWritingOnePathNeverMixTheirFiles) {
  TempDir dir;
  const std::string out = dir.File("same.txt");
  std::vector<std::thread> threads;
  for (int t = 0; t < 6; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 40; ++i) WriteTextAtomically(out, std::string(20000, char('a' + t)));
    });
  for (std::thread& t : threads) t.join();
  const std::string text = ReadWholeFile(out);
  ASSERT_EQ(text.size(), 20000u);
  EXPECT_EQ(text, std::string(20000, text[0])) << "two writers' bytes were mixed";
  EXPECT_EQ(Entries(dir.path()), 1u);
}

// A library installs no process-wide handler; an executable's handlers leave what its parent
// ignored ignored (nohup, a shell's background job).
TEST(TempCleanup, SignalsAreTheExecutablesAndIgnoredOnesStayIgnored) {
  TempDir dir;
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    std::signal(SIGHUP, SIG_IGN);
    WriteTextAtomically(dir.File("a.txt"), "x");
    struct sigaction now {};
    ::sigaction(SIGINT, nullptr, &now);
    if (now.sa_handler != SIG_DFL) _exit(10);  // the library took Ctrl-C
    InstallTempCleanupHandlers();
    ::sigaction(SIGINT, nullptr, &now);
    if (now.sa_handler == SIG_DFL) _exit(11);  // the executable's handler is missing
    std::raise(SIGHUP);                        // ignored: the process goes on
    _exit(0);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// A full disk: a tmpfs of 64 kB that the test mounts (as root; skipped otherwise).
class FullDisk : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "mounting a small tmpfs needs root";
    if (::mount("campelo-test", dir_.path().c_str(), "tmpfs", 0, "size=64k") != 0)
      GTEST_SKIP() << "cannot mount a tmpfs here: " << std::strerror(errno);
    mounted_ = true;
  }
  void TearDown() override {
    if (mounted_) ::umount2(dir_.path().c_str(), MNT_DETACH);
  }
  TempDir dir_;
  bool mounted_ = false;
};

TEST_F(FullDisk, AWriteThatDoesNotFitFailsWithTheReasonAndLeavesNothing) {
  try {
    WriteTextAtomically(dir_.File("big.json"), std::string(1 << 20, 'x'));
    ADD_FAILURE() << "1 MB written to a 64 kB disk";
  } catch (const EnvironmentError& e) {
    EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("big.json"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Entries(dir_.path()), 0u);
  EXPECT_THROW(WriteFolderAtomically(dir_.File("report"), "evaluate",
                                     [](const std::string& tmp) {
                                       WriteTextAtomically(tmp + "/a.csv",
                                                           std::string(1 << 20, 'y'));
                                     }),
               EnvironmentError);
  EXPECT_EQ(Entries(dir_.path()), 0u);
}

TEST_F(FullDisk, AnImageThatDoesNotFitIsNeverCalledWritten) {
  // Noise does not compress: each format's file is far larger than the disk.
  Image noise(256, 256, 3);
  uint32_t state = 12345;
  for (float& v : noise.pixels)
    v = float((state = state * 1664525u + 1013904223u) >> 8) / 16777216.0f;
  for (const char* name : {"cut.png", "cut.jpg", "cut.tif", "cut.exr"}) {
    try {
      WriteImage(noise, dir_.File(name));
      ADD_FAILURE() << name << " was written to a 64 kB disk";
    } catch (const EnvironmentError& e) {
      EXPECT_NE(std::string(e.what()).find("No space left on device"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(Entries(dir_.path()), 0u) << name;
  }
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

// The dialects spreadsheets write: European Excel's ';' with a byte-order mark, a TSV, and a
// ';' inside a quoted field of a comma file.
TEST(Csv, SemicolonAndTabDelimitersAreReadFromTheHeader) {
  TempDir dir;
  testing::WriteFile(dir.File("excel.csv"), "\xEF\xBB\xBFsubject;q1;q2\r\nana;5;7\r\nrui;6;\r\n");
  const CsvTable excel = ReadCsv(dir.File("excel.csv"));
  EXPECT_EQ(excel.header, (std::vector<std::string>{"subject", "q1", "q2"}));
  ASSERT_EQ(excel.rows.size(), 2u);
  EXPECT_EQ(excel.rows[1], (std::vector<std::string>{"rui", "6", ""}));
  testing::WriteFile(dir.File("votes.tsv"), "subject\tq1\nana\t5\n");
  EXPECT_EQ(ReadCsv(dir.File("votes.tsv")).rows[0], (std::vector<std::string>{"ana", "5"}));
  testing::WriteFile(dir.File("comma.csv"), "\"a;b\",c\n\"x;y\",1\n");
  const CsvTable comma = ReadCsv(dir.File("comma.csv"));
  EXPECT_EQ(comma.header, (std::vector<std::string>{"a;b", "c"}));
  EXPECT_EQ(comma.rows[0], (std::vector<std::string>{"x;y", "1"}));
}

}  // namespace
}  // namespace campelo
