// Reset and fault handling for QEMU's mps2-an386 (Cortex-M4F): the vector table, the FPU switched
// on, .data copied and .bss zeroed (firmware/mps2_an386.ld), the stack painted for its high-water
// mark, static constructors, main(), and main's return value as QEMU's exit status.
#include <cstdint>

#include "firmware.hpp"
#include "semihosting.hpp"

extern "C" {
extern std::uint32_t __data_start, __data_end, __data_load, __bss_start, __bss_end;  // NOLINT
extern std::uint32_t __stack_bottom, __stack_top;                                    // NOLINT
extern void (*__init_array_start[])();                                               // NOLINT
extern void (*__init_array_end[])();                                                 // NOLINT
int afmpc_firmware_main();  // firmware/main.cpp (a C++ program may not call its own main)
[[noreturn]] void afmpc_reset_handler();
[[noreturn]] void afmpc_fault_vector();
}

namespace {
constexpr std::uint32_t kStackPaint = 0xC0FFEE11U;
}  // namespace

namespace afmpc::firmware {

std::size_t stack_size_bytes() noexcept {
  return static_cast<std::size_t>(reinterpret_cast<const char*>(&__stack_top) -
                                  reinterpret_cast<const char*>(&__stack_bottom));
}

namespace {
std::uint32_t* g_painted_from = nullptr;  // the stack pointer of the last paint_stack()
}  // namespace

void paint_stack() noexcept {
  std::uint32_t* sp = nullptr;
  asm volatile("mov %0, sp" : "=r"(sp));
  g_painted_from = sp - 16;  // leave this function's own frame alone
  for (std::uint32_t* p = &__stack_bottom; p < g_painted_from; ++p) *p = kStackPaint;
}

std::size_t stack_depth_since_paint() noexcept {
  const std::uint32_t* p = &__stack_bottom;
  while (p < g_painted_from && *p == kStackPaint) ++p;
  return static_cast<std::size_t>(reinterpret_cast<const char*>(g_painted_from) -
                                  reinterpret_cast<const char*>(p));
}

}  // namespace afmpc::firmware

extern "C" void afmpc_reset_handler() {
  // CPACR: full access to CP10 and CP11 (the FPU), then wait for it to take effect.
  volatile std::uint32_t& cpacr = *reinterpret_cast<volatile std::uint32_t*>(0xE000ED88U);
  cpacr = cpacr | (0xFU << 20);
  asm volatile("dsb\n\tisb" ::: "memory");
  for (std::uint32_t *src = &__data_load, *dst = &__data_start; dst < &__data_end;) *dst++ = *src++;
  for (std::uint32_t* dst = &__bss_start; dst < &__bss_end;) *dst++ = 0;
  // Paint the stack below the current frame (the reset handler's few words stay unpainted).
  std::uint32_t* sp = nullptr;
  asm volatile("mov %0, sp" : "=r"(sp));
  for (std::uint32_t* p = &__stack_bottom; p < sp - 16; ++p) *p = kStackPaint;
  for (void (**f)() = __init_array_start; f < __init_array_end; ++f) (*f)();
  afmpc::firmware::exit(afmpc_firmware_main());
}

// Every fault and unexpected interrupt: say so and stop with exit status 3.
extern "C" void afmpc_fault_vector() {
  afmpc::firmware::write("firmware: fault (hard fault, trap or unexpected exception)\n");
  afmpc::firmware::exit(3);
}

// The vector table: the initial stack pointer, then the handlers (the board boots from 0x0).
using Vector = void (*)();
extern "C" __attribute__((section(".isr_vector"), used))
const Vector afmpc_vector_table[16] = {reinterpret_cast<Vector>(&__stack_top),
                                       afmpc_reset_handler,
                                       afmpc_fault_vector,
                                       afmpc_fault_vector,
                                       afmpc_fault_vector,
                                       afmpc_fault_vector,
                                       afmpc_fault_vector,
                                       nullptr,
                                       nullptr,
                                       nullptr,
                                       nullptr,
                                       afmpc_fault_vector,
                                       afmpc_fault_vector,
                                       nullptr,
                                       afmpc_fault_vector,
                                       afmpc_fault_vector};

// abort() (libstdc++'s __throw_* without exceptions, Eigen's failed allocation): the fault path.
// Defined here so that newlib's abort, and the signal machinery and malloc behind it, stay out.
extern "C" void abort() {
  afmpc::firmware::write("firmware: abort()\n");
  afmpc::firmware::exit(3);
}
