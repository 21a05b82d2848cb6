// The in-process swarm's robots share one heap, so a robot's step that grows it pays the page
// faults (12–16 µs each on this project's virtual machine) for memory the others then reuse: a
// cost that falls on whichever robot, and method, first reaches the heap's new high-water mark,
// and that no robot of a real swarm pays in its long-running process. On Grid's Table II protocol
// 15 525 such faults landed in NoFENNEL's first pose sweeps (up to 24 ms of a 52 ms sweep), 1 177
// in Proposed's and one in Baseline's. So the process keeps freed memory, and SolveDgs faults in
// what its run will allocate before it starts the robots' clocks (ASAPP's timed steps allocate
// nothing; its DGS start is a SolveDgs).
#pragma once

#include <cstddef>

namespace bdpgo {

// Freed memory stays in the process for reuse (no trimming of the heap's top, no mmap for
// allocations up to glibc's largest threshold), as in a robot's long-running process. glibc's
// defaults give the top of the heap back to the kernel, so each solve paid its factors' page
// faults again: a robot whose turn came last in a round, when the heap had to grow, took up to
// 40 % longer to factor the same matrix (Cubicle, 10 robots). Idempotent; process-wide.
void KeepFreedMemory();

// Keeps freed memory, then faults in `bytes` of it, at most WarmHeapLimit(): blocks that size are
// allocated (from the heap's free memory, or by growing its top), one byte per page is written,
// and they are freed for the run that follows to allocate from.
void WarmHeap(std::size_t bytes);

// A quarter of the machine's physical memory: an estimate of a run's need for a huge graph never
// makes the process hold more than that.
[[nodiscard]] std::size_t WarmHeapLimit();

}  // namespace bdpgo
