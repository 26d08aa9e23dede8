// afmpc.Controller, afmpc.StepDiagnostics and afmpc.make_controller: a scenario's controller
// stepped from Python, so that a plant written in Python can close the loop.
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "afmpc/io/run_output.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/sim/controller_factory.hpp"
#include "bindings.hpp"

namespace afmpc::python {
namespace {

/// The preview of step(): a (P, 3) array (or one (3,) sample) copied into `buffer`, which grows
/// only when a longer preview arrives.
ReferencePreview read_preview(const DoubleArray& a, std::vector<Output>& buffer) {
  const bool single = a.ndim() == 1 && a.shape(0) == 3;
  if (!single && (a.ndim() != 2 || a.shape(1) != 3 || a.shape(0) < 1))
    throw py::value_error("reference_preview: expected a (P, 3) array with P >= 1, or one (3,) sample");
  const auto rows = static_cast<std::size_t>(single ? 1 : a.shape(0));
  if (buffer.size() < rows) buffer.resize(rows);
  const double* p = a.data();
  for (std::size_t j = 0; j < rows; ++j) buffer[j] = Eigen::Map<const Output>(p + 3 * j);
  return ReferencePreview(std::span<const Output>(buffer.data(), rows));
}

/// The controller of entry `entry` of `scenario`: a label, or a dict that is one entry of a
/// scenario's `controllers:` list (docs/scenario-format.md), read by the library's scenario
/// reader as the only entry of the scenario's file (its overrides, then `controllers=[entry]`).
std::unique_ptr<PyController> build(const std::shared_ptr<LoadedScenario>& scenario,
                                    const py::object& entry) {
  auto out = std::make_unique<PyController>();
  if (py::isinstance<py::str>(entry)) {
    const std::string label = entry.cast<std::string>();
    const ControllerSpec* spec = scenario->find_controller(label);
    if (spec == nullptr) (void)scenario->select_controllers({label});  // throws the CLI's ParameterError
    out->spec = *spec;
    out->scenario = scenario;
  } else {
    std::vector<io::Override> overrides = scenario->overrides;
    const std::string json = py::module_::import("json").attr("dumps")(entry).cast<std::string>();
    overrides.push_back(io::parse_override("controllers=[" + json + "]"));
    out->scenario = std::make_shared<Scenario>(io::load_scenario(scenario->source, overrides));
    out->spec = out->scenario->controllers.front();
  }
  out->controller = make_controller(out->spec, *out->scenario);
  return out;
}

py::tuple step(PyController& c, const DoubleArray& x, const DoubleArray& preview) {
  const State state = fixed_vector<State>(x, "x");
  const ReferencePreview r = read_preview(preview, c.preview_buffer);
  const Command command = c.controller->step(state, r);
  return py::make_tuple(to_array(command.torque), py::cast(command.diagnostics));
}

/// step() that also returns the wall time [s] of the C++ step() inside the call, so that
/// bench/python/step_overhead.py can subtract exactly the time spent in C++ from the call's.
py::tuple step_timed(PyController& c, const DoubleArray& x, const DoubleArray& preview) {
  const State state = fixed_vector<State>(x, "x");
  const ReferencePreview r = read_preview(preview, c.preview_buffer);
  const auto start = std::chrono::steady_clock::now();
  const Command command = c.controller->step(state, r);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return py::make_tuple(to_array(command.torque), py::cast(command.diagnostics), seconds);
}

/// Median wall time [s] of `repeats` C++ step() calls on these inputs, without Python in the loop
/// (bench/python/step_overhead.py subtracts it from the Python call's time).
double time_step(PyController& c, const DoubleArray& x, const DoubleArray& preview, int repeats) {
  if (repeats < 1) throw py::value_error("repeats must be >= 1");
  const State state = fixed_vector<State>(x, "x");
  const ReferencePreview r = read_preview(preview, c.preview_buffer);
  std::vector<double> times(static_cast<std::size_t>(repeats));
  for (double& t : times) {
    const auto start = std::chrono::steady_clock::now();
    [[maybe_unused]] const Command command = c.controller->step(state, r);
    t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  std::nth_element(times.begin(), times.begin() + repeats / 2, times.end());
  return times[static_cast<std::size_t>(repeats / 2)];
}

void bind_diagnostics(py::module_& m) {
  py::class_<StepDiagnostics>(m, "StepDiagnostics", "What happened inside one controller step.")
      .def_readonly("horizon", &StepDiagnostics::horizon,
                    "Prediction horizon Np of this step's QP (0: none).")
      .def_readonly("control_horizon", &StepDiagnostics::control_horizon, "min(Nc, Np) (0: none).")
      .def_property_readonly(
          "qp_status", [](const StepDiagnostics& d) { return io::solve_status_name(d.solve_status); },
          "'not_run', 'optimal', 'iteration_limit', 'infeasible' or 'not_positive_definite'.")
      .def_readonly("qp_iterations", &StepDiagnostics::qp_iterations, "Dual iterations of the QP.")
      .def_property_readonly(
          "flags", [](const StepDiagnostics& d) { return static_cast<std::uint32_t>(d.flags); },
          "Bit set: 1 non-finite measurement, 2 QP not optimal, 4 saturated, 8 horizon cap, 16 recovered.")
      .def_property_readonly(
          "d_hat",
          [](const StepDiagnostics& d) -> py::object {
            if (!d.disturbance_estimate_valid) return py::none();
            return to_array(d.disturbance_estimate);
          },
          "The disturbance estimate d̂_k [N m], or None without an observer.")
      .def_property_readonly(
          "optimiser_command", [](const StepDiagnostics& d) { return to_array(d.optimiser_command); },
          "u_c, the QP's first move [N m] (MPC family).")
      .def_property_readonly(
          "memberships",
          [](const StepDiagnostics& d) { return to_array(d.memberships.data(), d.rule_count); },
          "The normalised fuzzy memberships mu_i(z_k) of the step's rules (empty: none).")
      .def_readonly("tracking_error", &StepDiagnostics::tracking_error, "||y_k - r_k|| [rad] (NaN: none).");
}

}  // namespace

void bind_controller(py::module_& m) {
  bind_diagnostics(m);
  py::class_<PyController>(m, "Controller",
                           "A scenario's attitude controller (designed on its nominal parameters and ts).")
      .def(py::init(&build), py::arg("scenario"), py::arg("entry"),
           "The controller `entry` of `scenario`: a label of scenario.controllers, or a dict that is one\n"
           "entry of the scenario file's `controllers:` list (its shared blocks apply), e.g.\n"
           "{'type': 'mpc', 'label': 'm', 'mpc': {...}}; the file is read again for it.\n"
           "Raises afmpc.ConfigError / afmpc.ParameterError with the CLI's messages.")
      .def("step", &step, py::arg("x"), py::arg("reference_preview"),
           "One sample: x = [phi, p, theta, q, psi, r] measured at t_k and the (P, 3) preview\n"
           "r(t_k + j ts), j = 0 .. P-1 (scenario.reference_preview(t, controller.preview_length)).\n"
           "Returns (torque [N m] of shape (3,), StepDiagnostics). Never raises for NaN input: the\n"
           "controller's fallback is returned and flagged.")
      .def(
          "observe_applied",
          [](PyController& c, const DoubleArray& u) {
            c.controller->observe_applied(fixed_vector<Input>(u, "u"));
          },
          py::arg("torque"),
          "Feeds back the torque the vehicle actually produced for the last command [N m].")
      .def(
          "reset", [](PyController& c) { c.controller->reset(); },
          "Back to the state after construction (integrators, observer, warm start, horizon).")
      .def("step_timed", &step_timed, py::arg("x"), py::arg("reference_preview"),
           "step() plus the wall time [s] of the C++ step inside the call: (torque, diagnostics, seconds).")
      .def("time_step", &time_step, py::arg("x"), py::arg("reference_preview"), py::arg("repeats"),
           "Median wall time [s] of `repeats` C++ step() calls on these inputs (for benchmarks).")
      .def_property_readonly(
          "name", [](const PyController& c) { return std::string(c.controller->name()); },
          "The C++ controller's name() (the scenario's controllers carry their label).")
      .def_property_readonly(
          "type", [](const PyController& c) { return c.spec.type; },
          "'pid', 'mpc', 'fuzzy-mpc', 'afmpc', 'do-afmpc' or 'px4-cascade'.")
      .def_property_readonly(
          "label", [](const PyController& c) { return c.spec.label; }, "The entry's label.")
      .def_property_readonly(
          "preview_length", [](const PyController& c) { return std::max(1, c.controller->preview_length()); },
          "Preview samples step() reads at most (the closed loop passes this many).");
}

}  // namespace afmpc::python
