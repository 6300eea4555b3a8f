#include "kiosk/process_memory.h"

#include <malloc.h>

namespace hatchlight::app {
namespace {

// Below a tonal art map level's layer (64 KiB at 128 texels and up), above most small objects.
constexpr int kDirectBlockBytes = 256 * 1024;
// Free space the heap keeps at its top. Fixing the mmap threshold fixes glibc's trim threshold
// at 128 KiB too, and a frame's transient allocations (1-2 MB at 1280x720, mostly the driver's)
// were then handed back with brk at the end of each frame and faulted in (zeroed by the kernel)
// again in the next: ~30 brk calls a frame and a third of the process's system time.
constexpr int kKeptHeapTopBytes = 4 * 1024 * 1024;

}  // namespace

void return_large_blocks_to_the_kernel() {
  // Setting it also turns off glibc's dynamic threshold, which is what kept freed maps.
  mallopt(M_MMAP_THRESHOLD, kDirectBlockBytes);
  mallopt(M_TRIM_THRESHOLD, kKeptHeapTopBytes);
}

void release_freed_memory() { malloc_trim(0); }

}  // namespace hatchlight::app
