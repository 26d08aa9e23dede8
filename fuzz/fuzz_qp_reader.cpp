// libFuzzer target: the qpset v1 reader on arbitrary text; records the reader accepts and the
// solver can hold are solved too. Rejection must be a QpFormatError; a crash, another exception,
// a sanitizer report or an `optimal` answer with a non-finite x is a bug.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "afmpc/io/qp_format.hpp"
#include "afmpc/qp/solver.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    for (const afmpc::qp::Problem& problem : afmpc::io::read_qp_string(text, "fuzz.qp")) {
      const int n = problem.num_variables();
      const int m = problem.num_constraints();
      if (n > afmpc::qp::kMaxVariables || m > afmpc::qp::kMaxConstraints) continue;
      afmpc::qp::Solver solver(n, m);
      if (solver.solve(problem, afmpc::qp::Start::cold, afmpc::qp::Hessian::changed) ==
          afmpc::qp::Status::optimal) {
        for (int i = 0; i < n; ++i) {
          if (!std::isfinite(solver.result().x[i])) __builtin_trap();
        }
      }
    }
  } catch (const afmpc::io::QpFormatError&) {
    // rejected with a message
  }
  return 0;
}
