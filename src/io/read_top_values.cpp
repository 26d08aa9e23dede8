// The single values of a scenario's top level: name and description, timing, seed, initial
// state and the paper experiment.
#include "block_readers.hpp"
#include "value_readers.hpp"

namespace afmpc::io::detail {

void read_name(const Field& root, ScenarioDraft& draft) {
  draft.scenario.name = root.required("name").as_string();
  if (const Field d = root.child("description"); d.defined()) draft.scenario.description = d.as_string();
}

void read_timing(const Field& root, ScenarioDraft& draft) {
  Scenario& s = draft.scenario;
  s.duration_s = root.required("duration_s").as_number();
  root.read_number("sample_time_s", s.sample_time_s);
  root.read_number("integration_step_s", s.integration_step_s);
}

void read_seed(const Field& root, ScenarioDraft& draft) {
  if (const Field c = root.child("seed"); c.defined()) draft.scenario.seed = c.as_uint64();
}

void read_initial_state(const Field& root, ScenarioDraft& draft) {
  if (const Field c = root.child("initial_state"); c.defined()) draft.scenario.initial_state = read_state(c);
}

void read_paper_experiment(const Field& root, ScenarioDraft& draft) {
  if (const Field c = root.child("paper_experiment"); c.defined())
    draft.scenario.paper_experiment = c.as_choice({"E1", "E2", "E3", "E4"});
}

}  // namespace afmpc::io::detail
