#include <cstddef>
#include <cstdio>
#include <cstdlib>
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

// A run of kRun bytes after `prepare`, in a process of its own, passes when its minor faults
// satisfy `ok`. The heap's state (what an earlier test warmed, kept or freed) belongs to the
// process, so each measurement starts from a fresh one: gtest's threadsafe death-test style
// re-executes the test binary for the child, where the default style forks and inherits it.
template <typename Prepare, typename Ok>
void ExpectOfAFreshRun(Prepare prepare, Ok ok) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        prepare();
        const long before = MinorFaults();
        const auto run = AllocateAndTouch(kRun);
        const long faults = MinorFaults() - before;
        std::fprintf(stderr, "the run of %ld pages took %ld minor faults\n", kRunPages, faults);
        std::_Exit(ok(faults) ? 0 : 1);
      },
      ::testing::ExitedWithCode(0),
      "");
}

TEST(WarmHeapTest, ARunOnAWarmedHeapPaysNoPageFaults) {
  // A run's need, with the blocks' slack.
  ExpectOfAFreshRun([] { WarmHeap(kRun + (std::size_t{16} << 20)); },
                    [](long faults) { return faults < kRunPages / 50; });
}

TEST(WarmHeapTest, ARunPastTheWarmedBytesPaysItsFaults) {
  // The control: the same run on a heap warmed for a quarter of it faults in most of its pages,
  // so the test above measures what it claims to.
  ExpectOfAFreshRun([] { WarmHeap(kRun / 4); }, [](long faults) { return faults > kRunPages / 2; });
}

TEST(WarmHeapTest, FreedMemoryIsKeptForTheNextRun) {
  ExpectOfAFreshRun(
      [] {
        KeepFreedMemory();
        const auto first = AllocateAndTouch(kRun);
      },
      [](long faults) { return faults < kRunPages / 50; });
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
