#pragma once
/// How the core reports a bad configuration found at construction or validation time
/// (docs/embedded.md "Errors without exceptions").
///
/// - Builds with exceptions (the host library): `AFMPC_RAISE(e)` is `throw e`, and
///   `AFMPC_TRY` / `AFMPC_CATCH(declaration)` are `try` / `catch (declaration)`: the
///   `ParameterError`s and their messages are exactly those of the C++ code as written.
/// - Builds without exceptions (`-fno-exceptions`, the firmware): `AFMPC_RAISE(e)` does not
///   evaluate `e` (no message is formatted, nothing is allocated) and calls the fault handler
///   `afmpc_fault(file, line, expression)` with the source text of `e`, e.g.
///   `ParameterError("sigma_rad", "> 0 and finite", "got " + format_number(sigma_rad))`.
///   The names in `e` still count as used (`e` is the operand of a `sizeof`). `AFMPC_TRY` runs
///   its block and the `AFMPC_CATCH` block is dead code, so the field a nested struct reports has
///   no prefix there ("sigma_rad", not "fuzzy.sigma_rad"); the file and line name the check.
///   Inside an `AFMPC_CATCH` block, `AFMPC_RAISE_CAUGHT(e)` raises (the caught name is not
///   declared there without exceptions).
/// Only construction and validation raise; no `step()` of the core does.

#if defined(__cpp_exceptions) || defined(__EXCEPTIONS)
#define AFMPC_HAS_EXCEPTIONS 1
#else
#define AFMPC_HAS_EXCEPTIONS 0
#endif

extern "C" {
/// The fault handler of builds without exceptions: called once with the file name, the line and
/// the source text of the error expression of the check that failed. The library's definition is
/// a weak symbol that executes a trap instruction; a program replaces it by defining this
/// function (for instance to report over a debug link and reset the board). It must not return:
/// if it does, the library traps.
void afmpc_fault(const char* file, int line, const char* expression) noexcept;
}

namespace afmpc::detail {
/// Calls afmpc_fault, then traps (no return).
[[noreturn]] void raise_fault(const char* file, int line, const char* expression) noexcept;
}  // namespace afmpc::detail

#if defined(__FILE_NAME__)
#define AFMPC_FAULT_FILE __FILE_NAME__
#else
#define AFMPC_FAULT_FILE __FILE__
#endif

#if AFMPC_HAS_EXCEPTIONS
#define AFMPC_RAISE(...) throw __VA_ARGS__
#define AFMPC_RAISE_CAUGHT(...) throw __VA_ARGS__
#define AFMPC_TRY try
#define AFMPC_CATCH(...) catch (__VA_ARGS__)
#else
#define AFMPC_RAISE(...)                     \
  (static_cast<void>(sizeof((__VA_ARGS__))), \
   ::afmpc::detail::raise_fault(AFMPC_FAULT_FILE, __LINE__, #__VA_ARGS__))
#define AFMPC_RAISE_CAUGHT(...) ::afmpc::detail::raise_fault(AFMPC_FAULT_FILE, __LINE__, #__VA_ARGS__)
#define AFMPC_TRY if (true)
#define AFMPC_CATCH(...) else if (false)
#endif
