#include "kiosk/process_memory.h"

#include <malloc.h>

namespace hatchlight::app {
namespace {

// Below a tonal art map level's layer (64 KiB at 128 texels and up), above most small objects.
constexpr int kDirectBlockBytes = 256 * 1024;
// Free memory kept at the heap's top before it is given back. With the dynamic threshold off,
// glibc's default (128 KiB) gave llvmpipe's per-frame bin memory (about 1 MB at 1280x720) back
// every frame and faulted it in again the next: 280 page faults a frame, about 10 % of a frame's
// time in the kernel. Loads still return everything (release_freed_memory).
constexpr int kKeptHeapTopBytes = 4 * 1024 * 1024;

}  // namespace

void return_large_blocks_to_the_kernel() {
  // Setting it also turns off glibc's dynamic threshold, which is what kept freed maps.
  mallopt(M_MMAP_THRESHOLD, kDirectBlockBytes);
  mallopt(M_TRIM_THRESHOLD, kKeptHeapTopBytes);
}

void release_freed_memory() { malloc_trim(0); }

}  // namespace hatchlight::app
