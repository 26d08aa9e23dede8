#pragma once
// ARM semihosting (the debugger's, here QEMU's, services through `bkpt 0xAB`): text out and the
// program's exit code. QEMU runs with -semihosting-config enable=on,target=native.
#include <cstdint>

namespace afmpc::firmware {

/// Writes a NUL-terminated string to the host's stdout (SYS_WRITE0).
void write(const char* text) noexcept;
/// Writes a signed integer in decimal.
void write_int(long long value) noexcept;
/// Writes v in scientific notation with 3 significant digits (no printf: newlib's pulls in malloc).
void write_sci(double v) noexcept;
/// Ends the program with `code` as QEMU's exit status (SYS_EXIT_EXTENDED).
[[noreturn]] void exit(int code) noexcept;

}  // namespace afmpc::firmware
