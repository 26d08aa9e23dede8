#include "code_evictor.hpp"

#include <sys/mman.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace afmpc::cli {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("--evict-code: " + what); }

// Fills `bytes` (a multiple of 8, > 8) with no-ops and a final return; returns false on an
// architecture without an encoding here.
bool fill_block(unsigned char* code, std::size_t bytes) {
#if defined(__x86_64__)
  // 8-byte NOPL 0x0(%rax,%rax,1): one instruction per 8 bytes, 8 per 64-byte line.
  static constexpr unsigned char nop8[8] = {0x0f, 0x1f, 0x84, 0x00, 0x00, 0x00, 0x00, 0x00};
  for (std::size_t i = 0; i + 8 <= bytes - 8; i += 8) std::memcpy(code + i, nop8, 8);
  std::memset(code + bytes - 8, 0xcc, 8);  // int3 after the return
  code[bytes - 8] = 0xc3;                  // ret
  return true;
#elif defined(__aarch64__)
  const std::uint32_t nop = 0xd503201f;
  const std::uint32_t ret = 0xd65f03c0;
  for (std::size_t i = 0; i + 4 <= bytes - 4; i += 4) std::memcpy(code + i, &nop, 4);
  std::memcpy(code + bytes - 4, &ret, 4);
  __builtin___clear_cache(reinterpret_cast<char*>(code), reinterpret_cast<char*>(code + bytes));
  return true;
#else
  (void)code;
  (void)bytes;
  return false;
#endif
}

}  // namespace

CodeEvictor::CodeEvictor(int kib) : bytes_(static_cast<std::size_t>(kib) * 1024) {
  if (kib < 1) fail("the size must be >= 1 KiB, not " + std::to_string(kib));
  void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) fail(std::string("cannot map the code block: ") + std::strerror(errno));
  block_ = p;
  if (!fill_block(static_cast<unsigned char*>(p), bytes_)) {
    munmap(p, bytes_);
    block_ = nullptr;
    fail("not available on this architecture (x86-64 and AArch64 only)");
  }
  if (mprotect(p, bytes_, PROT_READ | PROT_EXEC) != 0) {
    const int err = errno;
    munmap(p, bytes_);
    block_ = nullptr;
    fail(std::string("the system refuses executable memory: ") + std::strerror(err));
  }
}

CodeEvictor::~CodeEvictor() {
  if (block_ != nullptr) munmap(block_, bytes_);
}

void CodeEvictor::run() const noexcept {
  using Block = void (*)();
  // A data pointer to code: the mapping above is executable, which is all the cast needs on the
  // two architectures this supports.
  Block block = nullptr;
  std::memcpy(&block, &block_, sizeof block);
  block();
}

}  // namespace afmpc::cli
