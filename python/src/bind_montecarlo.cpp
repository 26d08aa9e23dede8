// afmpc.montecarlo: a Monte Carlo campaign of a scenario (report/monte_carlo_run.hpp) on every
// core with the GIL released; the summary as the library writes montecarlo.json.
#include <pybind11/stl.h>

#include <optional>
#include <vector>

#include "afmpc/report/monte_carlo_run.hpp"
#include "bindings.hpp"

namespace afmpc::python {
namespace {

py::dict montecarlo(const Scenario& scenario, long draws, std::optional<std::uint64_t> seed, int jobs,
                    const std::vector<std::string>& controllers) {
  MonteCarloOptions options;
  options.draws = draws;
  options.seed_given = seed.has_value();
  options.seed = seed.value_or(0);
  options.jobs = jobs;
  options.controllers = controllers;
  MonteCarloSummary summary;
  {
    const py::gil_scoped_release release;  // TBB workers only read the scenario
    summary = run_monte_carlo(scenario, options);
  }
  py::dict out = json_to_python(summary_json(summary));
  py::dict per_draw;
  for (const ControllerMonteCarlo& c : summary.controllers) {
    py::array_t<double> a({static_cast<py::ssize_t>(c.per_draw_rmse.size()), py::ssize_t{3}});
    double* p = a.mutable_data();
    for (const Output& r : c.per_draw_rmse) p = std::copy_n(r.data(), 3, p);
    per_draw[py::str(c.label)] = a;
  }
  out["per_draw_rmse"] = per_draw;
  return out;
}

}  // namespace

void bind_montecarlo(py::module_& m) {
  m.def("montecarlo", &montecarlo, py::arg("scenario"), py::arg("draws") = 0, py::arg("seed") = py::none(),
        py::arg("jobs") = 0, py::arg("controllers") = std::vector<std::string>{},
        "A Monte Carlo campaign of the scenario's monte_carlo block, as `afmpc montecarlo` runs it.\n\n"
        "draws 0: the scenario's count; seed None: the scenario's; jobs 0: every core (the GIL is\n"
        "released); controllers: labels (all when empty). Returns the montecarlo.json summary as a dict\n"
        "(per controller and channel: mean, p95, min, max, std of the RMSE [rad]) plus\n"
        "'per_draw_rmse': {label: (draws, 3) array}. Same result for any jobs.");
}

}  // namespace afmpc::python
