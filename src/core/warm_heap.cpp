#include <algorithm>
#include <cstdlib>
#include <malloc.h>
#include <mutex>
#include <unistd.h>
#include <vector>

#include <bdpgo/core/warm_heap.hpp>

namespace bdpgo {
namespace {

constexpr std::size_t kMaxMmapThreshold = std::size_t{32} << 20;  // glibc's largest on 64 bits
// Blocks under the mmap threshold come from the heap, and so stay in it when freed.
constexpr std::size_t kWarmBlock = kMaxMmapThreshold / 2;
constexpr std::size_t kPage = 4096;

}  // namespace

std::size_t WarmHeapLimit() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page_size <= 0) return 0;  // unknown memory: warm nothing
  return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page_size) / 4;
}

void KeepFreedMemory() {
  static std::once_flag once;
  std::call_once(once, [] {
    constexpr int kTrimThreshold = 1 << 30;
    mallopt(M_MMAP_THRESHOLD, static_cast<int>(kMaxMmapThreshold));
    mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
  });
}

void WarmHeap(std::size_t bytes) {
  KeepFreedMemory();
  bytes = std::min(bytes, WarmHeapLimit());
  std::vector<void*> blocks;
  blocks.reserve(bytes / kWarmBlock + 1);
  for (std::size_t warmed = 0; warmed < bytes; warmed += kWarmBlock) {
    const std::size_t size = std::min(kWarmBlock, bytes - warmed);
    void* const block = std::malloc(size);
    if (block == nullptr) break;  // no more to warm: the run pays its own faults
    blocks.push_back(block);
    // Written through a volatile pointer, so that the compiler keeps the writes.
    auto* const bytes_of_block = static_cast<volatile char*>(block);
    for (std::size_t offset = 0; offset < size; offset += kPage) bytes_of_block[offset] = 0;
  }
  for (void* block : blocks) std::free(block);
}

}  // namespace bdpgo
