#include "app/cli/process_heap.h"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>

namespace voussoir::cli {

void prepare_process_heap() {
  constexpr int kFromHeapUpTo = 32 << 20;    // glibc refuses a larger mmap threshold
  constexpr int kHeapGrowth = 512 << 20;     // the heap's first extension: address space, not memory
  constexpr std::uintptr_t kHugePage = 2 << 20;
  mallopt(M_MMAP_THRESHOLD, kFromHeapUpTo);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);        // keep freed memory for the next block
  mallopt(M_TOP_PAD, kHeapGrowth);
  // Threads allocate from the main heap too (a large scene's text is written
  // on two, core/parallel_jobs.h): a thread's own arena would be fresh memory
  // in 4 KB pages, where the main heap has the parser's freed pages to reuse.
  mallopt(M_ARENA_MAX, 1);
  // One block that the heap's top cannot hold makes glibc extend the heap by
  // it plus the pad; that extension is then advised as a whole.
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* probe = std::malloc(1 << 20);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  if (probe != nullptr && after > before + kHugePage) {
    const std::uintptr_t begin = (before + kHugePage - 1) & ~(kHugePage - 1), end = after & ~(kHugePage - 1);
    if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  }
  std::free(probe);
  mallopt(M_TOP_PAD, 128 << 10);  // later growth by glibc's default pad
}

}  // namespace voussoir::cli
