// afmpc.Scenario, afmpc.load_scenario and afmpc.Plant: a scenario file read by the library (the
// CLI's --set overrides included) and the paper's RK4 plant of a scenario.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <vector>

#include "afmpc/io/scenario_file.hpp"
#include "afmpc/sim/controller_factory.hpp"
#include "afmpc/sim/plant.hpp"
#include "bindings.hpp"

namespace afmpc::python {
namespace {

/// A Python value as the VALUE of `--set KEY=VALUE`: a str as it is, anything else as JSON
/// (which YAML reads; floats in their shortest round-trip form).
std::string override_text(const py::handle& value) {
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  return py::module_::import("json").attr("dumps")(value).cast<std::string>();
}

std::shared_ptr<LoadedScenario> load(const std::filesystem::path& path, const py::object& overrides) {
  std::vector<io::Override> parsed;
  if (!overrides.is_none()) {
    for (const auto& [key, value] : overrides.cast<py::dict>())
      parsed.push_back(io::parse_override(py::str(key).cast<std::string>() + "=" + override_text(value)));
  }
  return std::make_shared<LoadedScenario>(LoadedScenario{io::load_scenario(path, parsed), path, parsed});
}

py::dict params_dict(const QuadrotorParams& p) {
  py::dict d;
  d["mass_kg"] = p.mass_kg;
  d["arm_length_m"] = p.arm_length_m;
  d["thrust_coefficient"] = p.thrust_coefficient;
  d["drag_coefficient"] = p.drag_coefficient;
  d["inertia_xx"] = p.inertia_xx;
  d["inertia_yy"] = p.inertia_yy;
  d["inertia_zz"] = p.inertia_zz;
  d["omega_min"] = p.omega_min;
  d["omega_max"] = p.omega_max;
  d["gravity"] = p.gravity;
  return d;
}

/// r(t + j ts), j = 0 .. length-1, as the closed loop builds its preview (sim/loop_parts.hpp).
py::array_t<double> reference_preview(const Scenario& s, double t, py::ssize_t length) {
  if (length < 1) throw py::value_error("reference_preview: length must be >= 1");
  py::array_t<double> a({length, py::ssize_t{3}});
  auto view = a.mutable_unchecked<2>();
  for (py::ssize_t j = 0; j < length; ++j) {
    const Output r = s.reference.evaluate(t + static_cast<double>(j) * s.sample_time_s);
    for (py::ssize_t i = 0; i < 3; ++i) view(j, i) = r(i);
  }
  return a;
}

std::vector<std::string> labels(const Scenario& s) {
  std::vector<std::string> out;
  for (const ControllerSpec& c : s.controllers) out.push_back(c.label);
  return out;
}

void bind_scenario_class(py::module_& m) {
  py::class_<Scenario, std::shared_ptr<Scenario>> base(m, "_ScenarioData", "The values of a scenario.");
  // The Python type Scenario; its attributes are the base's (inherited).
  const py::class_<LoadedScenario, Scenario, std::shared_ptr<LoadedScenario>> loaded(
      m, "Scenario", "A validated scenario (docs/scenario-format.md), from afmpc.load_scenario; read-only.");
  base.def_readonly("name", &Scenario::name, "The scenario's name.")
      .def_readonly("description", &Scenario::description, "Its description.")
      .def_readonly("sample_time_s", &Scenario::sample_time_s, "ts [s].")
      .def_readonly("duration_s", &Scenario::duration_s, "t_N [s], a multiple of ts.")
      .def_readonly("integration_step_s", &Scenario::integration_step_s, "The plant's RK4 step [s].")
      .def_readonly("seed", &Scenario::seed, "Base seed of the scenario's random draws.")
      .def_readonly("paper_experiment", &Scenario::paper_experiment, "'E1'..'E4' or ''.")
      .def_property_readonly("controllers", &labels, "The controllers' labels, in the file's order.")
      .def_property_readonly(
          "sample_count", [](const Scenario& s) { return closed_loop_setup(s).sample_count(); },
          "N = duration / ts (a run has N + 1 samples).")
      .def_property_readonly(
          "initial_state", [](const Scenario& s) { return to_array(s.initial_state); },
          "x(0) = [phi, p, theta, q, psi, r] [rad, rad/s].")
      .def_property_readonly(
          "nominal", [](const Scenario& s) { return params_dict(s.nominal); },
          "The parameters the controllers are designed on (SI units).")
      .def_property_readonly(
          "plant", [](const Scenario& s) { return params_dict(s.plant); }, "The true plant's parameters.")
      .def_property_readonly(
          "flight", [](const Scenario& s) { return s.flight.any(); },
          "True when the scenario has flight blocks (rotors, sensors, delays, turbulence).")
      .def_property_readonly(
          "input_bounds", [](const Scenario& s) { return to_array(input_bounds(s.nominal).upper); },
          "The nominal torque bounds: |u_i| <= input_bounds[i] [N m].")
      .def(
          "reference", [](const Scenario& s, double t) { return to_array(s.reference.evaluate(t)); },
          py::arg("t"), "r(t) = [phi, theta, psi] [rad].")
      .def(
          "disturbance", [](const Scenario& s, double t) { return to_array(s.disturbance.evaluate(t)); },
          py::arg("t"), "d(t) [N m] on (u1, u2, u3).")
      .def("reference_preview", &reference_preview, py::arg("t"), py::arg("length"),
           "The (length, 3) preview r(t + j ts), j = 0 .. length-1, exactly as afmpc.run builds it.")
      .def(
          "to_yaml", [](const Scenario& s) { return io::scenario_to_yaml(s); },
          "The fully resolved scenario as YAML (what `afmpc run` writes to scenario.resolved.yaml).")
      .def("__repr__", [](const Scenario& s) { return "<afmpc.Scenario '" + s.name + "'>"; });
}

void bind_plant(py::module_& m) {
  py::class_<Plant>(m, "Plant",
                    "The scenario's true quadrotor: nonlinear attitude model, RK4 at the scenario's step, "
                    "zero-order hold of sat(u) + d(t) (the paper world; flight blocks are not modelled).")
      .def(py::init([](const Scenario& s) {
             const ClosedLoopSetup setup = closed_loop_setup(s);
             return Plant(setup.true_params, PlantConfig{setup.integration_step_s}, setup.disturbance);
           }),
           py::arg("scenario"), "The plant of `scenario` (its true parameters and disturbance).")
      .def_property_readonly(
          "input_bounds", [](const Plant& p) { return to_array(p.bounds().upper); },
          "The true torque bounds [N m].")
      .def(
          "applied",
          [](const Plant& p, const DoubleArray& u) {
            return to_array(p.applied(fixed_vector<Input>(u, "u")));
          },
          py::arg("u"), "sat(u) to the true bounds [N m] (NaN maps to 0).")
      .def(
          "disturbance", [](const Plant& p, double t) { return to_array(p.disturbance(t)); }, py::arg("t"),
          "d(t) [N m].")
      .def(
          "advance",
          [](const Plant& p, const DoubleArray& x, const DoubleArray& u, double t0, double duration) {
            return to_array(
                p.advance(fixed_vector<State>(x, "x"), fixed_vector<Input>(u, "u"), t0, duration));
          },
          py::arg("x"), py::arg("u"), py::arg("t0"), py::arg("duration"),
          "x(t0 + duration) from x(t0) with sat(u) held; duration a multiple of the RK4 step [s].");
}

}  // namespace

void bind_scenario(py::module_& m) {
  bind_scenario_class(m);
  bind_plant(m);
  m.def("load_scenario", &load, py::arg("path"), py::arg("overrides") = py::none(),
        "Reads, overrides and validates a scenario file, as `afmpc run FILE --set KEY=VALUE ...` does.\n\n"
        "overrides: {dotted key: value}, e.g. {'mpc.horizon.initial': 12, 'controllers[1].label': 'mine'};\n"
        "a str value is YAML text, anything else is written as JSON. Raises afmpc.ConfigError with the\n"
        "CLI's message (file, line, column, key) for any problem.");
}

}  // namespace afmpc::python
