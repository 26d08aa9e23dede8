#pragma once
// Cold instruction caches for `afmpc qp bench --evict-code`: a block of straight-line code that
// is run before each solve, as a flight stack's other tasks would run their code between two
// control steps. Writing other memory (--evict) pushes the solver's data out of L1 and L2; only
// running other code also pushes its instructions out of the instruction cache, the micro-op
// cache and L2.
#include <cstddef>
#include <string>

namespace afmpc::cli {

class CodeEvictor {
 public:
  /// Maps `kib` KiB of no-op instructions followed by a return (x86-64 and AArch64).
  /// Throws std::runtime_error naming the reason when the machine or the system does not allow
  /// it (another architecture, no executable mapping).
  explicit CodeEvictor(int kib);
  ~CodeEvictor();
  CodeEvictor(const CodeEvictor&) = delete;
  CodeEvictor& operator=(const CodeEvictor&) = delete;

  /// Runs the whole block once.
  void run() const noexcept;

 private:
  void* block_ = nullptr;
  std::size_t bytes_ = 0;
};

}  // namespace afmpc::cli
