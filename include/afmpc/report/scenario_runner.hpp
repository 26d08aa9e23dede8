#pragma once
/// Runs the controllers of a scenario in closed loop and computes their metrics.
#include <string>
#include <vector>

#include "afmpc/io/run_output.hpp"
#include "afmpc/sim/scenario.hpp"

namespace afmpc {

class QpSink;

/// Runs every controller of `scenario` whose label is in `labels` (all when empty), in the
/// scenario's order. Throws ParameterError("controller", ...) for a label the scenario lacks,
/// listing the labels it has. When `qp_sink` is given, every QP the MPC controllers solve is
/// passed to it, in order.
std::vector<io::RunRecord> run_scenario(const Scenario& scenario, const std::vector<std::string>& labels = {},
                                        QpSink* qp_sink = nullptr);

}  // namespace afmpc
