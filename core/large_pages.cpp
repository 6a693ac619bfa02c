// Large allocations backed by transparent huge pages. On this kind of virtual machine the first
// touch of each 4 KiB page is a trap to the hypervisor: reading a 1M-triangle mesh spent half
// its time in page faults, the BVH build a third. glibc's allocator leaves huge pages off unless
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 is set before the process starts; this does the same
// for blocks of 2 MiB and more (madvise(MADV_HUGEPAGE), honoured when the kernel's THP mode is
// "madvise" or "always"), and leaves smaller ones alone. Memory still comes from malloc and
// goes back through free. Linked into the executable and the tests only (not the Python module,
// which must not replace its host's operator new), and left out of sanitizer builds, whose
// runtime owns operator new.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugeBlock = std::size_t(2) << 20;

void AdviseHugePages(void* p, std::size_t n) {
  static const std::uintptr_t page = std::uintptr_t(sysconf(_SC_PAGESIZE));
  const std::uintptr_t begin = (std::uintptr_t(p) + page - 1) & ~(page - 1);
  const std::uintptr_t end = (std::uintptr_t(p) + n) & ~(page - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

}  // namespace

void* operator new(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) throw std::bad_alloc();
  if (n >= kHugeBlock) AdviseHugePages(p, n);
  return p;
}

void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

#endif
