// glibc's allocator policy for LibTorch inference: freed tensor memory is kept for the next
// window instead of being handed back to the kernel and faulted in again page by page.
//
// Contract. `keep_freed_memory_for_reuse` sets, once per process, glibc's mmap threshold (64 MiB:
// below it blocks come from the heap) and trim threshold (256 MiB of free heap top before any is
// returned), which also stops glibc's own adjustment of both. A process that sets
// GLIBC_TUNABLES with a malloc setting keeps its own; elsewhere than glibc it does nothing. It
// cost a third to two thirds of the keypoint model's time before (page faults, docs/performance.md).
// The standard registry (learned/register_learned.hpp) calls it, so the command, the C API and
// Python get it with the learned methods.
#pragma once

namespace mdn {

void keep_freed_memory_for_reuse();

}  // namespace mdn
