// A whole input file as read-only bytes: memory-mapped when it is a regular file (the kernel
// pages it in as the reader walks it, with no copy and no growing buffer), read into memory
// otherwise (a pipe, /dev/stdin). Errors are FileErrors naming the path.
#pragma once

#include <string>
#include <string_view>

namespace campelo {

class MappedFile {
 public:
  explicit MappedFile(const std::string& path);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  size_t size_ = 0;
  void* mapping_ = nullptr;  // the mmap'd region; null when read into `fallback_`
  std::string fallback_;
};

}  // namespace campelo
