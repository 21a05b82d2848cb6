#include <cstddef>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <sys/resource.h>
#include <vector>

#include <gtest/gtest.h>

#include <bdpgo/core/warm_heap.hpp>

namespace bdpgo {
namespace {

// AddressSanitizer replaces glibc's allocator (its freed blocks wait in a quarantine), so what
// the warm-up keeps only holds, and is only tested, with glibc's.
#if !defined(__SANITIZE_ADDRESS__)

long MinorFaults() {
  rusage usage{};
  getrusage(RUSAGE_THREAD, &usage);
  return usage.ru_minflt;
}

// What a run does with the heap: many blocks of assorted sizes, every page written.
std::vector<std::unique_ptr<char[]>> AllocateAndTouch(std::size_t bytes) {
  std::vector<std::unique_ptr<char[]>> blocks;
  std::size_t size = 4096;
  for (std::size_t allocated = 0; allocated < bytes; allocated += size) {
    size = size >= (std::size_t{4} << 20) ? 4096 : 2 * size;
    blocks.emplace_back(new char[size]);
    std::memset(blocks.back().get(), 1, size);
  }
  return blocks;
}

constexpr std::size_t kRun = std::size_t{48} << 20;
constexpr long kRunPages = static_cast<long>(kRun / 4096);

TEST(WarmHeapTest, ARunOnAWarmedHeapPaysNoPageFaults) {
  WarmHeap(kRun + (std::size_t{16} << 20));  // a run's need, with the blocks' slack
  const long before = MinorFaults();
  const auto run = AllocateAndTouch(kRun);
  EXPECT_LT(MinorFaults() - before, kRunPages / 50);
}

TEST(WarmHeapTest, ARunPastTheWarmedBytesPaysItsFaults) {
  // The control: the same run on a heap warmed for a quarter of it faults in most of its pages,
  // so the test above measures what it claims to.
  WarmHeap(kRun / 4);
  const long before = MinorFaults();
  const auto run = AllocateAndTouch(kRun);
  EXPECT_GT(MinorFaults() - before, kRunPages / 2);
}

TEST(WarmHeapTest, FreedMemoryIsKeptForTheNextRun) {
  KeepFreedMemory();
  { const auto first = AllocateAndTouch(kRun); }
  const long before = MinorFaults();
  const auto second = AllocateAndTouch(kRun);
  EXPECT_LT(MinorFaults() - before, kRunPages / 50);
}

#endif

TEST(WarmHeapTest, ItsLimitIsAQuarterOfTheMachinesMemory) {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::size_t total_kib = 0;
  while (meminfo >> key && key != "MemTotal:") meminfo.ignore(256, '\n');
  ASSERT_TRUE(meminfo >> total_kib) << "/proc/meminfo has MemTotal";
  const double quarter = 1024.0 * static_cast<double>(total_kib) / 4.0;
  // The kernel's MemTotal leaves out what it reserved at boot; the page count includes it.
  EXPECT_GE(static_cast<double>(WarmHeapLimit()), quarter);
  EXPECT_LE(static_cast<double>(WarmHeapLimit()), 1.1 * quarter);
}

}  // namespace
}  // namespace bdpgo
