#pragma once
// Internal to the Python module: the binding functions of each concept (one .cpp each) and the
// numpy conversions they share. Nothing here holds logic of the library; it only converts.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "afmpc/control/controller.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc::python {

namespace py = pybind11;

/// A C-contiguous float64 array (numpy converts other dtypes and layouts on the way in).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// The scenario a Python object stands for: loaded once, never changed afterwards (so threads
/// that run it with the GIL released only read it).
using ScenarioPtr = std::shared_ptr<const Scenario>;

/// A scenario as load_scenario read it, with where it came from: a controller config dict is
/// read as one more entry of that file's `controllers:` list (shared blocks apply to it).
struct LoadedScenario : Scenario {
  std::filesystem::path source;
  std::vector<io::Override> overrides;
};

/// A controller built from a scenario entry: the controller, its resolved entry (label, type,
/// settings) and the scenario it was designed on (kept alive for the controller's lifetime).
struct PyController {
  std::unique_ptr<Controller> controller;
  ControllerSpec spec;
  ScenarioPtr scenario;
  std::vector<Output> preview_buffer;  ///< step()'s copy of the preview, grown when needed
};

/// A fixed-size Eigen vector from a 1-D array of exactly `Vec::SizeAtCompileTime` values;
/// throws ValueError naming `what` and the expected length otherwise.
template <class Vec>
Vec fixed_vector(const DoubleArray& a, const char* what) {
  constexpr int n = Vec::SizeAtCompileTime;
  if (a.ndim() != 1 || a.shape(0) != n)
    throw py::value_error(std::string(what) + ": expected a 1-D array of " + std::to_string(n) + " values");
  return Eigen::Map<const Vec>(a.data());
}

/// A new 1-D float64 array holding the `n` values of `data`.
py::array_t<double> to_array(const double* data, py::ssize_t n);

/// A new 1-D float64 array holding an Eigen vector.
template <class Vec>
py::array_t<double> to_array(const Vec& v) {
  return to_array(v.data(), static_cast<py::ssize_t>(v.size()));
}

/// A new row-major float64 array holding a matrix (any Eigen storage order).
py::array_t<double> matrix_to_array(const Eigen::MatrixXd& m);

/// `text` (JSON) as Python objects, through the json module: the library's own JSON writers
/// decide the fields, so the bindings do not repeat them.
py::object json_to_python(const std::string& text);

void bind_errors(py::module_& m);
void bind_scenario(py::module_& m);
void bind_controller(py::module_& m);
void bind_run(py::module_& m);
void bind_qp(py::module_& m);
void bind_montecarlo(py::module_& m);
void bind_certify(py::module_& m);
void bind_registries(py::module_& m);

}  // namespace afmpc::python
