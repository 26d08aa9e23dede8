// afmpc.qp.solve: the project's dense dual active-set QP solver (qp/solver.hpp) on numpy data.
#include <pybind11/stl.h>

#include <string>

#include "afmpc/qp/solver.hpp"
#include "bindings.hpp"

namespace afmpc::python {
namespace {

/// What afmpc.qp.solve returns.
struct QpSolution {
  std::string status;
  py::array_t<double> x;
  py::array_t<double> multipliers_variable;
  py::array_t<double> multipliers_constraint;
  int iterations = 0;
  bool primal_feasible = false;
  double max_violation = 0.0;
  py::dict kkt;
};

Eigen::VectorXd vector_or(const py::object& v, Eigen::Index n, double fill, const char* what) {
  if (v.is_none()) return Eigen::VectorXd::Constant(n, fill);
  const auto a = v.cast<DoubleArray>();
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(std::string(what) + ": expected a 1-D array of " + std::to_string(n) + " values");
  return Eigen::Map<const Eigen::VectorXd>(a.data(), n);
}

Eigen::MatrixXd matrix(const DoubleArray& a, Eigen::Index rows, Eigen::Index cols, const char* what) {
  if (a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != cols)
    throw py::value_error(std::string(what) + ": expected a " + std::to_string(rows) + " x " +
                          std::to_string(cols) + " array");
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(a.data(), rows, cols);
}

qp::Problem problem_of(const DoubleArray& h, const DoubleArray& f, const py::object& lb, const py::object& ub,
                       const py::object& a, const py::object& lba, const py::object& uba) {
  const Eigen::Index n = f.ndim() == 1 ? f.shape(0) : -1;
  if (n < 1) throw py::value_error("f: expected a 1-D array of n >= 1 values");
  const Eigen::Index m = a.is_none() ? 0 : a.cast<DoubleArray>().shape(0);
  qp::Problem p = qp::Problem::sized(static_cast<int>(n), static_cast<int>(m));
  p.hessian = matrix(h, n, n, "H");
  p.gradient = vector_or(f, n, 0.0, "f");
  p.variable_lower = vector_or(lb, n, -qp::kInfinity, "lb");
  p.variable_upper = vector_or(ub, n, qp::kInfinity, "ub");
  if (m > 0) {
    p.constraint_matrix = matrix(a.cast<DoubleArray>(), m, n, "A");
    p.constraint_lower = vector_or(lba, m, -qp::kInfinity, "lbA");
    p.constraint_upper = vector_or(uba, m, qp::kInfinity, "ubA");
  }
  return p;
}

QpSolution solve(const DoubleArray& h, const DoubleArray& f, const py::object& lb, const py::object& ub,
                 const py::object& a, const py::object& lba, const py::object& uba, int max_iterations) {
  const qp::Problem p = problem_of(h, f, lb, ub, a, lba, uba);
  qp::Settings settings;
  settings.max_iterations = max_iterations;
  qp::Solver solver(p.num_variables(), p.num_constraints(), settings);  // std::invalid_argument: ValueError
  solver.solve(p);
  const qp::Result& r = solver.result();
  const qp::KktResiduals k = qp::kkt_residuals(p, r);
  QpSolution s;
  s.status = qp::to_string(r.status);
  s.x = to_array(r.x);
  s.multipliers_variable = to_array(r.multipliers_variable);
  s.multipliers_constraint = to_array(r.multipliers_constraint);
  s.iterations = r.iterations;
  s.primal_feasible = r.primal_feasible;
  s.max_violation = r.max_violation;
  s.kkt = py::dict(
      py::arg("stationarity") = k.stationarity, py::arg("primal_feasibility") = k.primal_feasibility,
      py::arg("dual_feasibility") = k.dual_feasibility, py::arg("complementarity") = k.complementarity);
  return s;
}

}  // namespace

void bind_qp(py::module_& m) {
  py::module_ qp = m.def_submodule("qp", "The dense strictly convex QP solver (docs/qp-solver.md).");
  py::class_<QpSolution>(qp, "Solution", "The result of afmpc.qp.solve.")
      .def_readonly("status", &QpSolution::status,
                    "'optimal', 'iteration_limit', 'primal_infeasible', 'not_positive_definite' or "
                    "'invalid_problem'.")
      .def_readonly("x", &QpSolution::x, "The primal solution (or last iterate), shape (n,).")
      .def_readonly(
          "multipliers_variable", &QpSolution::multipliers_variable,
          "Bound multipliers, (n,): > 0 upper bound active, < 0 lower (H x + f + l_box + A'l_A = 0).")
      .def_readonly("multipliers_constraint", &QpSolution::multipliers_constraint,
                    "Row multipliers, (m,), same sign convention.")
      .def_readonly("iterations", &QpSolution::iterations, "Dual iterations.")
      .def_readonly("primal_feasible", &QpSolution::primal_feasible,
                    "x satisfies every constraint (tolerance).")
      .def_readonly("max_violation", &QpSolution::max_violation,
                    "Largest absolute constraint violation of x.")
      .def_readonly("kkt", &QpSolution::kkt,
                    "Scaled KKT residuals computed from the data: stationarity, primal_feasibility, "
                    "dual_feasibility, complementarity.")
      .def("__repr__", [](const QpSolution& s) { return "<afmpc.qp.Solution " + s.status + ">"; });
  qp.def("solve", &solve, py::arg("H"), py::arg("f"), py::arg("lb") = py::none(), py::arg("ub") = py::none(),
         py::arg("A") = py::none(), py::arg("lbA") = py::none(), py::arg("ubA") = py::none(),
         py::arg("max_iterations") = 0,
         "minimise 1/2 x'Hx + f'x  s.t.  lb <= x <= ub,  lbA <= A x <= ubA  (H SPD n x n, A m x n,\n"
         "n <= 48, m <= 192; None: no such bound; +-inf allowed; lb_i == ub_i is an equality).\n"
         "max_iterations 0: automatic cap. Returns a Solution; raises ValueError for ill-shaped data.");
}

}  // namespace afmpc::python
