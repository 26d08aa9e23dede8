// The only allocator the firmware links: a bump arena in .bss for the controllers' construction
// (their workspace is sized once there), sealed before the control loop; any allocation after
// that traps (the fault vector: exit status 3). newlib's malloc is not linked: malloc, free,
// calloc and realloc are these. free() returns the last block to the arena and counts the
// others as freed (their bytes stay in the arena).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>

#include "firmware.hpp"

namespace {

constexpr std::size_t kArenaBytes = 256 * 1024;
constexpr std::size_t kAlignment = 8;
alignas(kAlignment) unsigned char g_arena[kArenaBytes];
std::size_t g_top = 0;
std::size_t g_high_water = 0;
std::size_t g_live = 0;
bool g_sealed = false;

struct Header {
  std::size_t size;      // bytes of the block (rounded up to kAlignment)
  std::size_t previous;  // the arena's top before this block: free() of the last block returns to it
};
static_assert(sizeof(Header) == kAlignment);

[[noreturn]] void trap() { __builtin_trap(); }

void* allocate(std::size_t size, std::size_t alignment = kAlignment) {
  if (g_sealed) trap();
  if (alignment < kAlignment) alignment = kAlignment;
  const std::size_t rounded = (size + kAlignment - 1) / kAlignment * kAlignment;
  const auto base = reinterpret_cast<std::uintptr_t>(g_arena);
  const std::uintptr_t start = (base + g_top + sizeof(Header) + alignment - 1) / alignment * alignment;
  const std::size_t end = start - base + rounded;
  if (end > kArenaBytes) trap();
  auto* header = reinterpret_cast<Header*>(start) - 1;
  header->size = rounded;
  header->previous = g_top;
  g_top = end;
  if (g_top > g_high_water) g_high_water = g_top;
  g_live += rounded;
  return reinterpret_cast<void*>(start);
}

void release(void* p) {
  if (p == nullptr) return;
  if (g_sealed) trap();
  Header* header = static_cast<Header*>(p) - 1;
  g_live -= header->size;
  if (static_cast<unsigned char*>(p) + header->size == g_arena + g_top) g_top = header->previous;
}

}  // namespace

namespace afmpc::firmware {
std::size_t heap_live_bytes() noexcept { return g_live; }
std::size_t heap_high_water_bytes() noexcept { return g_high_water; }
void seal_heap() noexcept { g_sealed = true; }
}  // namespace afmpc::firmware

extern "C" {
void* malloc(std::size_t size) { return allocate(size); }
void free(void* p) { release(p); }
void* calloc(std::size_t count, std::size_t size) {
  void* p = allocate(count * size);
  std::memset(p, 0, count * size);
  return p;
}
void* realloc(void* p, std::size_t size) {
  void* q = allocate(size);
  if (p != nullptr) {
    const std::size_t old = (static_cast<Header*>(p) - 1)->size;
    std::memcpy(q, p, old < size ? old : size);
    release(p);
  }
  return q;
}
}

void* operator new(std::size_t size) { return allocate(size); }
void* operator new[](std::size_t size) { return allocate(size); }
void* operator new(std::size_t size, std::align_val_t a) {
  return allocate(size, static_cast<std::size_t>(a));
}
void* operator new[](std::size_t size, std::align_val_t a) {
  return allocate(size, static_cast<std::size_t>(a));
}
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }
void operator delete(void* p, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::align_val_t) noexcept { release(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { release(p); }
