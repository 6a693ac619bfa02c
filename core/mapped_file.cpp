#include "core/mapped_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"
#include "core/file_util.h"

namespace campelo {

MappedFile::MappedFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  struct stat info {};
  if (fd >= 0 && ::fstat(fd, &info) == 0 && S_ISREG(info.st_mode) && info.st_size > 0) {
    void* m = ::mmap(nullptr, size_t(info.st_size), PROT_READ, MAP_PRIVATE, fd, 0);
    ::close(fd);
    if (m != MAP_FAILED) {
      ::madvise(m, size_t(info.st_size), MADV_SEQUENTIAL);
      mapping_ = m;
      data_ = static_cast<const char*>(m);
      size_ = size_t(info.st_size);
      return;
    }
  } else if (fd >= 0) {
    ::close(fd);
  }
  // Not mappable (missing, a folder, a pipe, empty): the plain reader says why or reads it.
  fallback_ = ReadWholeFile(path);
  data_ = fallback_.data();
  size_ = fallback_.size();
}

MappedFile::~MappedFile() {
  if (mapping_) ::munmap(mapping_, size_);
}

}  // namespace campelo
