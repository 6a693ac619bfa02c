// File helpers shared by every reader and writer: whole-file reads with clear errors, and
// atomic writes (temporary file in the same folder, then rename) so that a failure never leaves
// partial output behind.
#pragma once

#include <functional>
#include <string>

namespace campelo {

// Throws InputError naming the file when it cannot be read.
std::string ReadWholeFile(const std::string& path);
// The same checks without reading it (for readers that open the file themselves): InputError
// when it does not exist, is a directory or cannot be opened.
void CheckReadableFile(const std::string& path);

// Calls write(temp_path) and renames temp_path onto path. The temporary name keeps the
// extension so that format-by-extension writers (OpenImageIO) pick the right format. If write
// throws, the temporary file is removed and the exception propagates.
void WriteAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

// A report folder written whole or not at all: the writers fill path(), a hidden sibling folder,
// which Commit() puts in place of `dir` (an earlier `dir` is removed only once the new one is
// complete). Destroyed without Commit() (an exception halfway: a value that cannot be written,
// a full disk), it removes the temporary folder: no half-written report is left behind. An
// empty `dir` is no folder: path() is empty and Commit() does nothing.
class FolderTransaction {
 public:
  explicit FolderTransaction(const std::string& dir);
  ~FolderTransaction();
  FolderTransaction(const FolderTransaction&) = delete;
  FolderTransaction& operator=(const FolderTransaction&) = delete;
  const std::string& path() const { return temp_; }
  void Commit();

 private:
  std::string dir_, temp_;
  bool committed_ = false;
};

// The same around one writer: write(temp_dir), then Commit().
void WriteFolderAtomically(const std::string& dir,
                           const std::function<void(const std::string&)>& write);

// Writes text atomically.
void WriteTextAtomically(const std::string& path, const std::string& text);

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
