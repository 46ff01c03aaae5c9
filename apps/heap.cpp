#include "apps/heap.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace cdf::app {

// A phase allocates tens of megabytes and frees them, and by default glibc maps large blocks
// afresh and returns freed ones to the kernel, so each phase faulted its pages in again (about
// 6 us per 4 KiB page on the machines we measure on): half of a thesis case's run. Blocks under
// 40 MiB now come from the heap and stay there when freed, and the heap's first 32 MiB take
// huge pages (the donut case's process: 5,100 page faults before, 900 to 1,400 now). Larger
// blocks are still mapped and unmapped: kept in the heap they raised the 3D cases' peak memory
// by a third.
void keep_heap_warm() {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  constexpr std::size_t reserve = std::size_t{32} << 20, huge_page = std::size_t{2} << 20;
  mallopt(M_MMAP_THRESHOLD, 40 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  void* block = std::malloc(reserve);  // grows the heap; untouched, it costs no memory
  if (!block) return;
  // Advice only, on the whole huge pages inside the block: a failure leaves ordinary pages.
  const std::size_t skip =
      (huge_page - reinterpret_cast<std::uintptr_t>(block) % huge_page) % huge_page;
  if (const std::size_t length = (reserve - skip) / huge_page * huge_page; length > 0)
    madvise(static_cast<char*>(block) + skip, length, MADV_HUGEPAGE);
  std::free(block);
#endif
}

}  // namespace cdf::app
