#pragma once
// The process's heap, kept to what it holds. A scene load makes tonal art maps of several MB a
// style on the CPU and frees them once the driver has its copy. glibc's default raises its mmap
// threshold each time such a block is freed, so the later ones are carved from the heap and
// stay resident after they are freed: the shader compiles of the first frame then land on top
// of them. Measured on llvmpipe, render at 1280x720: 226 -> 213 MB peak with these two calls.
namespace hatchlight::app {

// Blocks of 256 KiB and more straight from the kernel and back to it when freed, and the
// heap's top kept up to 4 MiB free between frames; call once, first thing in main().
void return_large_blocks_to_the_kernel();

// Gives the heap's free pages back to the kernel (malloc_trim): after a scene load, after the
// kiosk's warm-up and after `render`'s first frame (what the shader compiles freed).
void release_freed_memory();

}  // namespace hatchlight::app
