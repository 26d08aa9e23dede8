// The afmpc Python module (_afmpc, wrapped by the afmpc package): scenarios, controllers, runs,
// the QP solver, Monte Carlo and the stability certificate, numpy in and out (docs/python.md).
#include <algorithm>

#include "afmpc/io/config_error.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/version.hpp"
#include "bindings.hpp"

namespace afmpc::python {

py::array_t<double> to_array(const double* data, py::ssize_t n) {
  py::array_t<double> a(n);
  std::copy_n(data, n, a.mutable_data());
  return a;
}

py::array_t<double> matrix_to_array(const Eigen::MatrixXd& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto view = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) view(i, j) = m(i, j);
  return a;
}

py::object json_to_python(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

void bind_errors(py::module_& m) {
  // The CLI prints "afmpc: " + what() for both; Python gets what() itself, unchanged.
  py::register_exception<io::ConfigError>(m, "ConfigError", PyExc_ValueError);
  py::register_exception<ParameterError>(m, "ParameterError", PyExc_ValueError);
  m.attr("ConfigError").attr("__doc__") =
      "Bad user input: a scenario file, an override or an argument. The message is the CLI's, "
      "'<file>:<line>:<column>: <key>: <problem>' (or '--set <key>: ...' for an override).";
  m.attr("ParameterError").attr("__doc__") =
      "A configuration value outside its allowed range: '<field>: <problem> (allowed: <range>)', "
      "as the CLI prints it.";
}

}  // namespace afmpc::python

PYBIND11_MODULE(_afmpc, m) {
  using namespace afmpc::python;
  m.doc() = "afmpc's C++ core (use the afmpc package, which wraps it).";
  m.attr("__version__") = afmpc::kVersion;
  bind_errors(m);
  bind_scenario(m);
  bind_controller(m);
  bind_run(m);
  bind_qp(m);
  bind_montecarlo(m);
  bind_certify(m);
  bind_registries(m);
}
