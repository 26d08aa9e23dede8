#include "semihosting.hpp"

#include <cmath>

namespace afmpc::firmware {
namespace {

constexpr int kSysWrite0 = 0x04;
constexpr int kSysExitExtended = 0x20;
constexpr std::uint32_t kApplicationExit = 0x20026;  // ADP_Stopped_ApplicationExit

int call(int operation, const void* argument) noexcept {
  register int r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void write(const char* text) noexcept { call(kSysWrite0, text); }

void write_int(long long value) noexcept {
  char text[24];
  char* p = text + sizeof text;
  *--p = '\0';
  const bool negative = value < 0;
  unsigned long long magnitude = negative ? 0ULL - static_cast<unsigned long long>(value) : value;
  do {
    *--p = static_cast<char>('0' + magnitude % 10);
    magnitude /= 10;
  } while (magnitude != 0);
  if (negative) *--p = '-';
  write(p);
}

void write_sci(double v) noexcept {
  if (!std::isfinite(v)) {
    write(v != v ? "nan" : (v > 0 ? "inf" : "-inf"));
    return;
  }
  if (v < 0) {
    write("-");
    v = -v;
  }
  int exponent = 0;
  if (v != 0) {
    while (v >= 10) v /= 10, ++exponent;
    while (v < 1) v *= 10, --exponent;
  }
  long long digits = std::llround(v * 100);  // d.dd
  if (digits >= 1000) digits /= 10, ++exponent;
  char text[8] = {static_cast<char>('0' + digits / 100), '.', static_cast<char>('0' + digits / 10 % 10),
                  static_cast<char>('0' + digits % 10),  'e', '\0'};
  write(text);
  write_int(exponent);
}

void exit(int code) noexcept {
  const std::uint32_t block[2] = {kApplicationExit, static_cast<std::uint32_t>(code)};
  call(kSysExitExtended, block);
  for (;;) {
  }
}

}  // namespace afmpc::firmware
