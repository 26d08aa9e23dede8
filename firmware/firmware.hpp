#pragma once
// What the firmware's runtime (startup.cpp, heap.cpp) tells the test program.
#include <cstddef>

namespace afmpc::firmware {

/// Bytes reserved for the stack (firmware/mps2_an386.ld).
std::size_t stack_size_bytes() noexcept;
/// Paints the stack below the caller's frame again; stack_depth_since_paint() is then how far
/// below that frame the stack has been written since (the depth of the calls made in between).
void paint_stack() noexcept;
std::size_t stack_depth_since_paint() noexcept;

/// The construction arena (heap.cpp): bytes handed out and not freed, and the arena's top.
std::size_t heap_live_bytes() noexcept;
std::size_t heap_high_water_bytes() noexcept;
/// From now on every allocation (operator new, malloc, calloc, realloc) traps: the controllers
/// are built, and their steps must not allocate.
void seal_heap() noexcept;

}  // namespace afmpc::firmware
