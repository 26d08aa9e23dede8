// The `monte_carlo` block: the draw count and the ranges `afmpc montecarlo` draws the plant,
// disturbance and initial state from (each optional).
#include <optional>

#include "block_readers.hpp"
#include "value_readers.hpp"

namespace afmpc::io::detail {
namespace {

UniformRange read_range(const Field& f) {
  f.expect_map({"min", "max"});
  f.require_keys({"min", "max"});
  return {f.child("min").as_number(), f.child("max").as_number()};
}

void read_range_if_set(const Field& f, const char* key, std::optional<UniformRange>& target) {
  if (const Field c = f.child(key); c.defined()) target = read_range(c);
}

}  // namespace

void read_monte_carlo(const Field& root, ScenarioDraft& draft) {
  const Field f = root.child("monte_carlo");
  if (!f.defined()) return;
  MonteCarloConfig& mc = draft.scenario.monte_carlo;
  f.expect_map({"draws", "inertia_scale", "mass_scale", "thrust_coefficient_scale",
                "disturbance_amplitude_scale", "disturbance_phase_rad", "initial_state"});
  if (const Field c = f.child("draws"); c.defined())
    mc.draws = c.as_int(1, static_cast<int>(MonteCarloConfig::kMaxDraws));
  read_range_if_set(f, "inertia_scale", mc.inertia_scale);
  read_range_if_set(f, "mass_scale", mc.mass_scale);
  read_range_if_set(f, "thrust_coefficient_scale", mc.thrust_coefficient_scale);
  read_range_if_set(f, "disturbance_amplitude_scale", mc.disturbance_amplitude_scale);
  read_range_if_set(f, "disturbance_phase_rad", mc.disturbance_phase_rad);
  if (const Field c = f.child("initial_state"); c.defined()) {
    c.expect_map({"min", "max"});
    c.require_keys({"min", "max"});
    mc.initial_state = StateRange{read_state(c.child("min")), read_state(c.child("max"))};
  }
}

}  // namespace afmpc::io::detail
