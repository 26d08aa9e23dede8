#include "afmpc/report/scenario_runner.hpp"

#include "afmpc/model/input_bounds.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/sim/controller_factory.hpp"

namespace afmpc {

std::vector<io::RunRecord> run_scenario(const Scenario& scenario, const std::vector<std::string>& labels,
                                        QpSink* qp_sink) {
  const std::vector<const ControllerSpec*> selected = scenario.select_controllers(labels);
  const ClosedLoopSetup setup = closed_loop_setup(scenario);
  const InputBounds bounds = input_bounds(scenario.nominal);
  std::vector<io::RunRecord> runs;
  for (const ControllerSpec* spec : selected) {
    auto controller = make_controller(*spec, scenario);
    if (auto* mpc = dynamic_cast<MpcController*>(controller.get()); mpc != nullptr) mpc->set_qp_sink(qp_sink);
    io::RunRecord run;
    run.spec = spec;
    run.trajectory = run_closed_loop(setup, *controller);
    run.trajectory.controller_name = spec->label;
    run.metrics = compute_metrics(run.trajectory, bounds, scenario.metrics);
    runs.push_back(std::move(run));
  }
  return runs;
}

}  // namespace afmpc
