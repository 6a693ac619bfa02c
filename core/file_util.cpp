#include "core/file_util.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>

#include "core/error.h"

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

// The temporary files being written, so that SIGINT, SIGTERM or SIGHUP can remove them before
// the process dies: a fixed table of slots (the handler may only touch what needs no allocation),
// each holding a path written once before it is published.
constexpr int kTempSlots = 64;
struct TempSlot {
  std::atomic<bool> used{false};
  char path[4096] = {};
};
TempSlot g_temp_slots[kTempSlots];

extern "C" void RemoveTempFilesAndDie(int signal_number) {
  for (TempSlot& slot : g_temp_slots)
    if (slot.used.load()) ::unlink(slot.path);
  std::signal(signal_number, SIG_DFL);
  std::raise(signal_number);
}

// The slot that now owns `temp` (-1 when the table is full or the path too long: the file is
// then only removed on ordinary failure).
int RegisterTemp(const std::string& temp) {
  static std::once_flag handlers;
  std::call_once(handlers, [] {
    for (int s : {SIGINT, SIGTERM, SIGHUP}) std::signal(s, RemoveTempFilesAndDie);
  });
  if (temp.size() >= sizeof(TempSlot::path)) return -1;
  for (int i = 0; i < kTempSlots; ++i) {
    bool expected = false;
    if (g_temp_slots[i].used.load() ||
        !g_temp_slots[i].used.compare_exchange_strong(expected, true))
      continue;
    // Filled after the claim; a signal in between may unlink a stale name, which is harmless.
    std::memcpy(g_temp_slots[i].path, temp.c_str(), temp.size() + 1);
    return i;
  }
  return -1;
}

void ReleaseTemp(int slot) {
  if (slot >= 0) g_temp_slots[slot].used.store(false);
}

}  // namespace

void WriteAtomically(const std::string& path,
                     const std::function<void(const std::string&)>& write) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw FileError(path, "the output folder does not exist");
  const fs::path temp = dir / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) +
                               target.extension().string());
  const int slot = RegisterTemp(temp.string());
  try {
    write(temp.string());
    fs::rename(temp, target);
  } catch (...) {
    fs::remove(temp, ec);
    ReleaseTemp(slot);
    throw;
  }
  ReleaseTemp(slot);
}

FolderTransaction::FolderTransaction(const std::string& dir) : dir_(dir) {
  namespace fs = std::filesystem;
  if (dir.empty()) return;
  fs::path target(dir);
  if (target.filename().empty()) target = target.parent_path();  // "report/" names "report"
  dir_ = target.string();
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (!fs::is_directory(parent, ec)) throw FileError(dir, "the output folder cannot be created");
  if (fs::exists(target, ec) && !fs::is_directory(target, ec))
    throw FileError(dir, "is a file; an output folder was expected");
  const fs::path temp =
      parent / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  fs::remove_all(temp, ec);
  if (!fs::create_directory(temp, ec))
    throw FileError(dir, "cannot create a folder beside it (" + ec.message() + ")");
  temp_ = temp.string();
}

FolderTransaction::~FolderTransaction() {
  if (temp_.empty() || committed_) return;
  std::error_code ec;
  std::filesystem::remove_all(temp_, ec);
}

void FolderTransaction::Commit() {
  namespace fs = std::filesystem;
  if (temp_.empty() || committed_) return;
  const fs::path target(dir_);
  const fs::path old = target.parent_path() /
                       ("." + target.filename().string() + ".old" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(old, ec);
  const bool had_target = fs::exists(target, ec);
  if (had_target) fs::rename(target, old);
  try {
    fs::rename(temp_, target);
  } catch (...) {
    if (had_target) fs::rename(old, target, ec);
    throw;
  }
  committed_ = true;
  fs::remove_all(old, ec);
}

void WriteFolderAtomically(const std::string& dir,
                           const std::function<void(const std::string&)>& write) {
  FolderTransaction folder(dir);
  write(folder.path());
  folder.Commit();
}

void WriteTextAtomically(const std::string& path, const std::string& text) {
  WriteAtomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw FileError(path, "could not write the file");
  });
}

}  // namespace campelo
