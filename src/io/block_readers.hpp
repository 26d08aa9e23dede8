#pragma once
// Internal to io: the readers of a scenario file's top-level blocks (docs/scenario-format.md).
// Each reads the keys it owns from the root map into the scenario being read; scenario_file.cpp
// lists them, with those keys, in the order they run (`kBlockReaders`).
#include <optional>
#include <vector>

#include "afmpc/sim/scenario.hpp"
#include "yaml_field.hpp"

namespace afmpc::io::detail {

/// A scenario as the readers fill it in, with what the validation needs to point at a key.
struct ScenarioDraft {
  Scenario scenario;
  std::vector<Field> controller_fields;  // per controller: its settings, the entry's over the shared block
  std::optional<Field> shared_px4;       // the top-level px4 block (read_px4_block), under each px4 entry's
};

/// A top-level reader: reads its own keys of `root` (the file's map) into `draft`. A reader may
/// use what the readers before it have set (metrics reads duration_s); every key it reads must
/// be among the keys its row of `kBlockReaders` declares.
using BlockReader = void (*)(const Field& root, ScenarioDraft& draft);

// Single values of the top level (read_top_values.cpp).
void read_name(const Field& root, ScenarioDraft& draft);    // name, description
void read_timing(const Field& root, ScenarioDraft& draft);  // duration_s, sample_time_s, integration_step_s
void read_seed(const Field& root, ScenarioDraft& draft);    // seed
void read_initial_state(const Field& root, ScenarioDraft& draft);     // initial_state
void read_paper_experiment(const Field& root, ScenarioDraft& draft);  // paper_experiment

void read_plant_params(const Field& root, ScenarioDraft& draft);  // nominal, plant (read_plant_params.cpp)
void read_signals(const Field& root, ScenarioDraft& draft);       // reference, disturbance (read_signals.cpp)
void read_flight(const Field& root, ScenarioDraft& draft);  // vehicle, sensors, turbulence (read_flight.cpp)
void read_monte_carlo(const Field& root, ScenarioDraft& draft);  // monte_carlo (read_monte_carlo.cpp)
void read_metrics(const Field& root, ScenarioDraft& draft);      // metrics (read_metrics.cpp)
void read_sweep(const Field& root, ScenarioDraft& draft);        // sweep (read_sweep.cpp)
void read_px4_block(const Field& root, ScenarioDraft& draft);    // px4 (read_controllers.cpp)
void read_controllers(const Field& root,
                      ScenarioDraft& draft);  // controllers, pid, mpc (read_controllers.cpp)

/// A scalar signal: a number, one term or a list of terms (read_signals.cpp).
ScalarSignal read_signal(const Field& f);

}  // namespace afmpc::io::detail
