#include "afmpc/model/error_policy.hpp"

// The default handler: a trap. Weak, so that a program's own definition takes its place.
extern "C" __attribute__((weak)) void afmpc_fault(const char* /*file*/, int /*line*/,
                                                  const char* /*expression*/) noexcept {
  __builtin_trap();
}

namespace afmpc::detail {

void raise_fault(const char* file, int line, const char* expression) noexcept {
  afmpc_fault(file, line, expression);
  __builtin_trap();  // the handler returned
}

}  // namespace afmpc::detail
