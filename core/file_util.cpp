#include "core/file_util.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"
#include "core/provenance.h"
#include "core/temp_cleanup.h"

namespace campelo {

namespace {

std::ifstream OpenReadable(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw FileError(path, "no such file");
  if (std::filesystem::is_directory(path, ec)) throw FileError(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError(path, "cannot open the file for reading");
  return in;
}

}  // namespace

void CheckReadableFile(const std::string& path) { OpenReadable(path); }

std::string ReadWholeFile(const std::string& path) {
  std::ifstream in = OpenReadable(path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string ResolveBeside(const std::string& dir, const std::string& path) {
  namespace fs = std::filesystem;
  return path.empty() || dir.empty() || fs::path(path).is_absolute()
             ? path
             : (fs::path(dir) / path).string();
}

void CheckOutputFile(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw InputError("an output path is empty");
  if (fs::is_directory(path, ec)) throw FileError(path, "is a folder; an output file was expected");
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty() && !fs::is_directory(parent, ec))
    throw FileError(path, "the output folder does not exist");
}

void CheckOutputDir(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (path.empty()) throw InputError("an output folder path is empty");
  if (fs::exists(path, ec) && !fs::is_directory(path, ec))
    throw FileError(path, "is a file; an output folder was expected");
  for (fs::path p = fs::path(path).parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec)) throw FileError(path, p.string() + " is a file, not a folder");
      break;
    }
    if (p == p.parent_path()) break;
  }
}

std::string LowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

namespace {

namespace fs = std::filesystem;

std::atomic<unsigned> g_temp_counter{0};

// Creates a new, empty temporary file beside `target` whose name keeps the extension: unique
// per call (pid and a counter; O_EXCL), so threads writing one path never share it.
fs::path CreateTempBeside(const fs::path& target) {
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path temp =
        dir / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + "-" +
               std::to_string(g_temp_counter.fetch_add(1)) + target.extension().string());
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return temp;
    }
    if (errno != EEXIST) throw WriteError(target.string(), errno);
  }
  throw EnvironmentError(target.string() + ": cannot create a temporary file beside it");
}

// fsync: the data is on the disk (or the disk said why not) before the file is published.
void SyncFile(const fs::path& file, const std::string& shown) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw WriteError(shown, errno);
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) {  // EINVAL: a target with no sync
    const int e = errno;
    ::close(fd);
    throw WriteError(shown, e);
  }
  if (::close(fd) != 0) throw WriteError(shown, errno);
}

// Copies `file` into the open descriptor `fd`, checking each write.
void CopyFileInto(const fs::path& file, int fd, const std::string& shown) {
  const int in = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) throw WriteError(shown, errno);
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const ssize_t n = ::read(in, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int e = errno;
      ::close(in);
      throw WriteError(shown, e);
    }
    if (n == 0) break;
    try {
      WriteAllOrThrow(fd, buffer.data(), size_t(n), shown);
    } catch (...) {
      ::close(in);
      throw;
    }
  }
  ::close(in);
}

// Written through a temporary file elsewhere and copied into `path` (a device, a FIFO, standard
// output), which is never replaced.
void WriteThroughCopy(const std::string& path, const std::string& extension, bool to_stdout,
                      const std::function<void(const std::string&)>& write) {
  std::error_code ec;
  const fs::path temp = CreateTempBeside(fs::temp_directory_path() / ("campelo" + extension));
  const RegisteredTemp registered(temp.string(), false);
  try {
    write(temp.string());
    const std::string shown = to_stdout ? "standard output" : path;
    if (to_stdout) {
      std::fflush(stdout);
      CopyFileInto(temp, STDOUT_FILENO, shown);
    } else {
      const int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (fd < 0) throw WriteError(path, errno);
      try {
        CopyFileInto(temp, fd, shown);
      } catch (...) {
        ::close(fd);
        throw;
      }
      if (::close(fd) != 0) throw WriteError(path, errno);
    }
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
  fs::remove(temp, ec);
}

}  // namespace

EnvironmentError WriteError(const std::string& path, int error_number) {
  return EnvironmentError(path + ": could not write the file (" + std::strerror(error_number) +
                          ")");
}

void WriteAllOrThrow(int fd, const void* data, size_t size, const std::string& what) {
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw WriteError(what, errno);
    if (n == 0) throw WriteError(what, ENOSPC);
    p += n;
    size -= size_t(n);
  }
}

void WriteAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& write) {
  std::error_code ec;
  if (path == "-") return WriteThroughCopy(path, "", true, write);
  fs::path target(path);
  struct stat followed {};
  if (::stat(path.c_str(), &followed) == 0) {
    if (S_ISDIR(followed.st_mode))
      throw FileError(path, "is a folder; an output file was expected");
    // Not a regular file: written in place, never renamed over (a device, a FIFO, a terminal).
    if (!S_ISREG(followed.st_mode))
      return WriteThroughCopy(path, target.extension().string(), false, write);
    if (fs::is_symlink(target, ec)) target = fs::canonical(target, ec);  // keep the link
    if (ec) throw FileError(path, "cannot follow the link (" + ec.message() + ")");
  } else if (fs::is_symlink(target, ec)) {
    target = fs::weakly_canonical(target, ec);  // a link to a file not yet there: create it
    if (ec) throw FileError(path, "cannot follow the link (" + ec.message() + ")");
  }
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw FileError(path, "the output folder does not exist");
  const fs::path temp = CreateTempBeside(target);
  const RegisteredTemp registered(fs::absolute(temp, ec).string(), false);
  try {
    write(temp.string());
    SyncFile(temp, path);
    fs::rename(temp, target, ec);
    if (ec) throw WriteError(path, ec.value());
  } catch (...) {
    fs::remove(temp, ec);
    throw;
  }
}

int RemoveStaleTemporaries(const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = "." + target.stem().string() + ".tmp";
  const std::string extension = target.extension().string();
  std::error_code ec;
  int removed = 0;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (!name.starts_with(prefix) || !name.ends_with(extension) ||
        name.size() <= prefix.size() + extension.size())
      continue;
    const std::string middle =
        name.substr(prefix.size(), name.size() - prefix.size() - extension.size());
    const size_t digits = std::min(middle.find_first_not_of("0123456789"), middle.size());
    if (digits == 0 || digits > 9) continue;
    if (digits != middle.size() &&
        (middle[digits] != '-' ||
         middle.find_first_not_of("0123456789", digits + 1) != std::string::npos))
      continue;
    const pid_t pid = pid_t(std::stol(middle.substr(0, digits)));
    if (pid == ::getpid() || ::kill(pid, 0) == 0 || errno != ESRCH) continue;  // still running
    if (fs::remove(it->path(), ec)) ++removed;
  }
  return removed;
}

namespace {

// The folder as the user meant it ("report/" names "report"), absolute and normal.
fs::path NormalFolder(const std::string& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(fs::path(dir), ec).lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();
  return p;
}

bool IsEmptyFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_empty(dir, ec) && !ec;
}

}  // namespace

void CheckReplaceableReportDir(const std::string& dir, const std::string& kind) {
  std::error_code ec;
  if (dir.empty()) return;
  const fs::path target = NormalFolder(dir);
  const fs::path cwd = fs::current_path(ec).lexically_normal();
  const auto [end, _] = std::mismatch(target.begin(), target.end(), cwd.begin(), cwd.end());
  if (target == target.root_path() || end == target.end())
    throw FileError(dir, "is the current folder or one above it; name a new folder for the report");
  if (fs::is_symlink(target, ec))
    throw FileError(dir, "is a symbolic link; name a new folder for the report");
  if (!fs::exists(target, ec)) return;
  if (!fs::is_directory(target, ec))
    throw FileError(dir, "is a file; an output folder was expected");
  if (IsEmptyFolder(target)) return;
  const std::string found = ReportKindOf(target.string());
  if (found == kind) return;
  throw FileError(dir, found.empty()
                           ? "already exists and is not a campelo report (no provenance.json); "
                             "it is left as it is: name a new folder, or remove it yourself"
                           : "already holds a campelo '" + found + "' report, not '" + kind +
                                 "'; it is left as it is: name another folder");
}

FolderTransaction::FolderTransaction(const std::string& dir, const std::string& kind) : dir_(dir) {
  if (dir.empty()) return;
  CheckReplaceableReportDir(dir, kind);
  const fs::path target = NormalFolder(dir);
  dir_ = target.string();
  const fs::path parent = target.parent_path();
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (!fs::is_directory(parent, ec)) throw FileError(dir, "the output folder cannot be created");
  for (int attempt = 0;; ++attempt) {
    const fs::path temp =
        parent / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" +
                  std::to_string(g_temp_counter.fetch_add(1)));
    if (fs::create_directory(temp, ec)) {
      temp_ = temp.string();
      break;
    }
    if (ec && ec != std::errc::file_exists) throw WriteError(dir, ec.value());
    if (attempt > 100) throw EnvironmentError(dir + ": cannot create a folder beside it");
  }
  registered_ = std::make_unique<RegisteredTemp>(temp_, true);
}

FolderTransaction::~FolderTransaction() {
  if (temp_.empty() || committed_) return;
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void FolderTransaction::Commit() {
  if (temp_.empty() || committed_) return;
  const fs::path target(dir_);
  std::error_code ec;
  const bool had_target = fs::exists(target, ec);
  fs::path old;
  if (had_target) {
    old = target.parent_path() /
          ("." + target.filename().string() + ".old" + std::to_string(::getpid()) + "-" +
           std::to_string(g_temp_counter.fetch_add(1)));
    fs::rename(target, old, ec);
    if (ec) throw WriteError(dir_, ec.value());
  }
  fs::rename(temp_, target, ec);
  if (ec) {
    const int e = ec.value();
    if (had_target) fs::rename(old, target, ec);
    throw WriteError(dir_, e);
  }
  committed_ = true;
  registered_.reset();
  if (had_target) fs::remove_all(old, ec);  // an earlier report of this kind, checked above
}

void WriteFolderAtomically(const std::string& dir, const std::string& kind,
                           const std::function<void(const std::string&)>& write) {
  FolderTransaction folder(dir, kind);
  write(folder.path());
  folder.Commit();
}

void WriteTextAtomically(const std::string& path, const std::string& text) {
  WriteAtomically(path, [&](const std::string& temp) {
    const int fd = ::open(temp.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
    if (fd < 0) throw WriteError(path, errno);
    try {
      WriteAllOrThrow(fd, text.data(), text.size(), path);
    } catch (...) {
      ::close(fd);
      throw;
    }
    if (::close(fd) != 0) throw WriteError(path, errno);
  });
}

}  // namespace campelo
