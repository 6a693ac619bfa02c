// File helpers shared by every reader and writer: whole-file reads with clear errors, and
// atomic writes (temporary file in the same folder, checked, flushed to disk, then renamed) so
// that a failure never leaves partial output behind and is never reported as a success.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/temp_cleanup.h"

namespace campelo {

// Throws InputError naming the file when it cannot be read.
std::string ReadWholeFile(const std::string& path);
// The same checks without reading it (for readers that open the file themselves): InputError
// when it does not exist, is a directory or cannot be opened.
void CheckReadableFile(const std::string& path);

// Calls write(temp_path), checks the temporary file reached the disk (fsync), and renames it
// onto path. The temporary name is unique per call and keeps the extension, so that
// format-by-extension writers (OpenImageIO) pick the right format. If write throws, the
// temporary file is removed and the exception propagates.
//
// Only a regular file (or nothing) is ever replaced. A symbolic link is followed and its target
// replaced, the link kept. Anything else that exists — a device such as /dev/null, a FIFO, a
// terminal — is written in place, never replaced; "-" is standard output. A failed write, close
// or fsync throws EnvironmentError with the system's reason (exit 1: a full disk, a read-only
// folder).
void WriteAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

// Writes `size` bytes to fd, retrying short writes and EINTR. Throws EnvironmentError naming
// `what` (a file, "standard output") with the system's reason.
void WriteAllOrThrow(int fd, const void* data, size_t size, const std::string& what);

// EnvironmentError "PATH: could not write the file (REASON)" for errno `error_number`.
EnvironmentError WriteError(const std::string& path, int error_number);

// A report folder written whole or not at all: the writers fill path(), a hidden sibling folder,
// which Commit() puts in place of `dir` (an earlier `dir` is removed only once the new one is
// complete). Destroyed without Commit() (an exception halfway: a value that cannot be written,
// a full disk), or on SIGINT/SIGTERM (core/temp_cleanup.h), the temporary folder is removed: no
// half-written report is left behind. An empty `dir` is no folder: path() is empty and Commit()
// does nothing.
//
// An existing `dir` is replaced only when it is empty or an earlier campelo report of the same
// `kind` (its provenance.json says so, core/provenance.h); any other folder — a home folder, a
// report of another command, the current folder or one above it — is refused with InputError
// before any work, and left as it was.
class FolderTransaction {
 public:
  FolderTransaction(const std::string& dir, const std::string& kind);
  ~FolderTransaction();
  FolderTransaction(const FolderTransaction&) = delete;
  FolderTransaction& operator=(const FolderTransaction&) = delete;
  const std::string& path() const { return temp_; }
  void Commit();

 private:
  std::string dir_, temp_;
  bool committed_ = false;
  std::unique_ptr<RegisteredTemp> registered_;  // removed on SIGINT/SIGTERM until committed
};

// The same around one writer: write(temp_dir), then Commit().
void WriteFolderAtomically(const std::string& dir, const std::string& kind,
                           const std::function<void(const std::string&)>& write);

// Throws InputError unless `dir` is absent, an empty folder or an earlier report of `kind`
// (what FolderTransaction checks; commands call it with the other output checks, before work).
void CheckReplaceableReportDir(const std::string& dir, const std::string& kind);

// Writes text atomically.
void WriteTextAtomically(const std::string& path, const std::string& text);

// Removes the temporary files that WriteAtomically left beside `path` in processes that died
// without cleaning up (SIGKILL, a power cut): ".STEM.tmpPID[-N]EXT" whose PID is not running.
// Returns how many were removed.
int RemoveStaleTemporaries(const std::string& path);

// Checks before a command writes anything, so that a bad output path fails before the work and
// leaves nothing behind. A file: not an existing folder, in a folder that exists. A folder: not
// an existing file, and the nearest existing ancestor a folder. Throw InputError naming the path.
void CheckOutputFile(const std::string& path);
void CheckOutputDir(const std::string& path);

// A path as written in a file whose folder is `dir`: a relative path is taken from that folder
// (as pairs, batch manifests and study files say); absolute and empty paths are kept.
std::string ResolveBeside(const std::string& dir, const std::string& path);

// Lower-case extension with the dot ("".ply"), or "" when there is none.
std::string LowerExtension(const std::string& path);

}  // namespace campelo
