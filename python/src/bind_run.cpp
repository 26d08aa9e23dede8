// afmpc.run's core: closed-loop runs by the library's runner (report/scenario_runner.hpp,
// sim/closed_loop.hpp), their trajectories copied into named numpy arrays, their metrics as the
// library writes them to metrics.json.
#include <pybind11/stl.h>

#include <algorithm>
#include <vector>

#include "afmpc/analysis/metrics.hpp"
#include "afmpc/io/run_output.hpp"
#include "afmpc/report/scenario_runner.hpp"
#include "afmpc/sim/controller_factory.hpp"
#include "bindings.hpp"

namespace afmpc::python {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The (rows, width) array of get(row) for every row (get returns an Eigen vector of `width`).
template <class Rows, class Get>
py::array_t<double> stack(const Rows& rows, py::ssize_t width, Get get) {
  py::array_t<double> a({static_cast<py::ssize_t>(rows.size()), width});
  double* out = a.mutable_data();
  for (const auto& row : rows) {
    const auto v = get(row);
    out = std::copy_n(v.data(), width, out);
  }
  return a;
}

/// The 1-D array of get(row) for every row.
template <class T, class Rows, class Get>
py::array_t<T> column(const Rows& rows, Get get) {
  py::array_t<T> a(static_cast<py::ssize_t>(rows.size()));
  T* out = a.mutable_data();
  for (const auto& row : rows) *out++ = static_cast<T>(get(row));
  return a;
}

/// mu_1 .. mu_R per sample (R the run's largest rule count), NaN beyond a sample's own count.
py::array_t<double> memberships(const std::vector<TrajectorySample>& rows) {
  int rules = 0;
  for (const TrajectorySample& s : rows) rules = std::max(rules, s.diagnostics.rule_count);
  return stack(rows, rules, [rules](const TrajectorySample& s) {
    Eigen::VectorXd mu = Eigen::VectorXd::Constant(rules, kNaN);
    for (int i = 0; i < s.diagnostics.rule_count; ++i)
      mu(i) = s.diagnostics.memberships[static_cast<std::size_t>(i)];
    return mu;
  });
}

void add_diagnostics(py::dict& d, const std::vector<TrajectorySample>& s) {
  using Row = TrajectorySample;
  d["horizon"] = column<int>(s, [](const Row& r) { return r.diagnostics.horizon; });
  d["control_horizon"] = column<int>(s, [](const Row& r) { return r.diagnostics.control_horizon; });
  py::list status;
  for (const Row& r : s) status.append(io::solve_status_name(r.diagnostics.solve_status));
  d["qp_status"] = status;
  d["qp_iterations"] = column<int>(s, [](const Row& r) { return r.diagnostics.qp_iterations; });
  d["flags"] =
      column<std::uint32_t>(s, [](const Row& r) { return static_cast<std::uint32_t>(r.diagnostics.flags); });
  d["d_hat"] = stack(s, 3, [](const Row& r) {
    return r.diagnostics.disturbance_estimate_valid ? r.diagnostics.disturbance_estimate
                                                    : Input::Constant(kNaN);
  });
  d["optimiser_command"] = stack(s, 3, [](const Row& r) { return r.diagnostics.optimiser_command; });
  d["tracking_error"] = column<double>(s, [](const Row& r) { return r.diagnostics.tracking_error; });
  d["memberships"] = memberships(s);
}

void add_flight(py::dict& d, const std::vector<FlightSample>& f) {
  using Row = FlightSample;
  d["measured"] = stack(f, 6, [](const Row& r) { return r.measured; });
  d["achieved"] = stack(f, 3, [](const Row& r) { return r.achieved; });
  d["thrust_n"] = column<double>(f, [](const Row& r) { return r.thrust_n; });
  d["rotor_command"] = stack(f, 4, [](const Row& r) { return r.rotor_command; });
  d["rotor_speed"] = stack(f, 4, [](const Row& r) { return r.rotor_speed; });
  d["rotor_torque"] = stack(f, 3, [](const Row& r) { return r.rotor_torque; });
  d["rotor_saturated"] = column<bool>(f, [](const Row& r) { return r.rotor_saturated; });
}

/// One run as a dict of arrays (docs/python.md lists the keys) and its metrics.
py::dict run_dict(const io::RunRecord& run) {
  using Row = TrajectorySample;
  const std::vector<Row>& s = run.trajectory.samples;
  py::dict d;
  d["label"] = run.spec->label;
  d["controller"] = run.spec->type;
  d["t"] = column<double>(s, [](const Row& r) { return r.t_s; });
  d["x"] = stack(s, 6, [](const Row& r) { return r.x; });
  d["reference"] = stack(s, 3, [](const Row& r) { return r.reference; });
  d["command"] = stack(s, 3, [](const Row& r) { return r.command; });
  d["applied"] = stack(s, 3, [](const Row& r) { return r.applied; });
  d["disturbance"] = stack(s, 3, [](const Row& r) { return r.disturbance; });
  d["step_wall_time_s"] = column<double>(s, [](const Row& r) { return r.step_wall_time_s; });
  add_diagnostics(d, s);
  if (!run.trajectory.flight.empty()) add_flight(d, run.trajectory.flight);
  py::dict metrics = json_to_python(io::run_metrics_json(run, -1));
  const TimingStats& t = run.metrics.step_time;
  metrics["step_time_us"] = py::dict(py::arg("mean") = t.mean_s * 1e6, py::arg("median") = t.median_s * 1e6,
                                     py::arg("p99") = t.p99_s * 1e6, py::arg("max") = t.max_s * 1e6);
  d["metrics"] = metrics;
  return d;
}

py::list run_labels(const Scenario& scenario, const std::vector<std::string>& labels) {
  std::vector<io::RunRecord> runs;
  {
    const py::gil_scoped_release release;  // the scenario is read-only; the controllers are the run's own
    runs = run_scenario(scenario, labels);
  }
  py::list out;
  for (const io::RunRecord& run : runs) out.append(run_dict(run));
  return out;
}

/// A run of a Python-held controller on `scenario`'s closed loop (the GIL is kept: Python
/// may hold the same controller).
py::dict run_controller(const Scenario& scenario, PyController& c) {
  io::RunRecord run;
  run.spec = &c.spec;
  run.trajectory = run_closed_loop(closed_loop_setup(scenario), *c.controller);
  run.trajectory.controller_name = c.spec.label;
  run.metrics = compute_metrics(run.trajectory, input_bounds(scenario.nominal), scenario.metrics);
  return run_dict(run);
}

}  // namespace

void bind_run(py::module_& m) {
  m.def("_run_labels", &run_labels, py::arg("scenario"), py::arg("labels"),
        "Runs the scenario's controllers with these labels (all when empty), as `afmpc run` does.");
  m.def("_run_controller", &run_controller, py::arg("scenario"), py::arg("controller"),
        "Runs one Controller object in the scenario's closed loop (reset first).");
}

}  // namespace afmpc::python
