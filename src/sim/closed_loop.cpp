#include "afmpc/sim/closed_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/flight_loop.hpp"
#include "afmpc/sim/plant.hpp"
#include "loop_parts.hpp"

namespace afmpc {
namespace {

void require_positive(const char* field, double value) {
  if (!std::isfinite(value) || value <= 0.0) {
    throw ParameterError(field, "> 0 and finite", "got " + format_number(value));
  }
}

void require_finite_terms(const std::string& name, const ScalarSignal& signal) {
  const auto& terms = signal.terms;
  for (std::size_t j = 0; j < terms.size(); ++j) {
    const SignalTerm& term = terms[j];
    const std::pair<const char*, double> fields[] = {{"value", term.value},
                                                     {"before", term.before},
                                                     {"time_s", term.time_s},
                                                     {"amplitude", term.amplitude},
                                                     {"frequency_hz", term.frequency_hz},
                                                     {"phase_rad", term.phase_rad},
                                                     {"offset", term.offset},
                                                     {"duration_s", term.duration_s}};
    for (const auto& [field, value] : fields) {
      if (!std::isfinite(value)) {
        throw ParameterError(name + ".terms[" + std::to_string(j) + "]." + field, "finite",
                             "got " + format_number(value));
      }
    }
  }
}

void require_finite_signal(const std::string& name, const VectorSignal& signal) {
  for (std::size_t i = 0; i < signal.channels.size(); ++i) {
    require_finite_terms(name + ".channels[" + std::to_string(i) + "]", signal.channels[i]);
  }
}

}  // namespace

void ClosedLoopSetup::validate() const {
  try {
    true_params.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("true_params");
  }
  require_positive("integration_step_s", integration_step_s);
  require_positive("sample_time_s", sample_time_s);
  if (integer_multiple(sample_time_s, integration_step_s) == 0) {
    throw ParameterError(
        "sample_time_s",
        "an integer multiple of integration_step_s (" + format_number(integration_step_s) + ")",
        "got " + format_number(sample_time_s));
  }
  require_positive("duration_s", duration_s);
  if (integer_multiple(duration_s, sample_time_s) == 0) {
    throw ParameterError("duration_s",
                         "an integer multiple of sample_time_s (" + format_number(sample_time_s) + ")",
                         "got " + format_number(duration_s));
  }
  if (!initial_state.allFinite()) {
    throw ParameterError("initial_state", "finite", "a component is NaN or infinite");
  }
  require_finite_signal("reference", reference);
  require_finite_signal("disturbance", disturbance);
  try {
    flight.validate(sample_time_s);
  } catch (const ParameterError& e) {
    throw e.nested_in("flight");
  }
  if (flight.vehicle) require_finite_terms("flight.vehicle.thrust_n", flight.vehicle->thrust_n);
}

long ClosedLoopSetup::sample_count() const {
  validate();
  return integer_multiple(duration_s, sample_time_s);
}

Trajectory run_closed_loop(const ClosedLoopSetup& setup, Controller& controller) {
  if (setup.flight.any()) return run_flight_loop(setup, controller);
  const long n = setup.sample_count();
  const double ts = setup.sample_time_s;
  const Plant plant(setup.true_params, PlantConfig{setup.integration_step_s}, setup.disturbance);

  Trajectory trajectory = detail::sized_trajectory(controller, ts, n);
  detail::PreviewBuffer preview(controller, setup.reference, ts);

  controller.reset();
  State x = setup.initial_state;
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * ts;
    TrajectorySample& row = trajectory.samples[static_cast<std::size_t>(k)];
    const Command command = detail::timed_step(controller, x, preview.at(t), row.step_wall_time_s);
    row.t_s = t;
    row.x = x;
    row.reference = preview.current();
    row.command = command.torque;
    row.applied = plant.applied(command.torque);
    row.disturbance = plant.disturbance(t);
    row.diagnostics = command.diagnostics;

    if (k < n) x = plant.advance(x, row.applied, t, ts);
  }
  return trajectory;
}

}  // namespace afmpc
