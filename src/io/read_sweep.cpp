// The `sweep` block: the settings `afmpc sweep` varies by dotted key path (grid values and seeded
// random draws; include/afmpc/sim/sweep.hpp). Here only the block's shape and the key paths'
// syntax are checked: whether a value fits its key is checked when the sweep is planned, by
// reading the scenario with it (report/sweep_run.hpp).
#include "block_readers.hpp"
#include "scenario_override.hpp"

namespace afmpc::io::detail {
namespace {

/// A dotted key path of the scenario, as `--set` takes it; not one inside the sweep block itself.
std::string read_key(const Field& f) {
  std::string key = f.as_string();
  try {
    (void)normalise_key(key);
  } catch (const ConfigError&) {
    f.fail("'" + key +
           "' is not a key path (a dotted path like mpc.horizon.initial or controllers[1].label)");
  }
  if (key == "sweep" || key.rfind("sweep.", 0) == 0) f.fail("a sweep cannot vary its own block");
  return key;
}

SweepAxis read_axis(const Field& f) {
  f.expect_map({"key", "values"});
  f.require_keys({"key", "values"});
  SweepAxis axis;
  axis.key = read_key(f.child("key"));
  const Field values = f.child("values");
  if (!values.is_sequence()) values.fail("expected a list of values, e.g. [5, 10, 20]");
  for (std::size_t i = 0; i < values.sequence_size(); ++i) {
    const Field value = values.element(i);
    axis.values.push_back(value.as_yaml_text());
    axis.value_locations.push_back(value.location() + ": " + value.path());
  }
  return axis;
}

SweepRange read_range(const Field& f) {
  f.expect_map({"key", "min", "max", "log", "integer"});
  f.require_keys({"key", "min", "max"});
  SweepRange range;
  range.key = read_key(f.child("key"));
  range.min = f.child("min").as_number();
  range.max = f.child("max").as_number();
  f.read_bool("log", range.log);
  f.read_bool("integer", range.integer);
  range.location = f.location() + ": " + f.path();
  return range;
}

void read_random(const Field& f, SweepConfig& sweep) {
  f.expect_map({"count", "seed", "ranges"});
  f.require_keys({"count", "ranges"});
  sweep.random_count = f.child("count").as_int(1, static_cast<int>(SweepConfig::kMaxSettings));
  if (const Field seed = f.child("seed"); seed.defined()) sweep.random_seed = seed.as_uint64();
  const Field ranges = f.child("ranges");
  if (!ranges.is_sequence()) ranges.fail("expected a list of {key, min, max} ranges");
  for (std::size_t i = 0; i < ranges.sequence_size(); ++i)
    sweep.random.push_back(read_range(ranges.element(i)));
}

}  // namespace

void read_sweep(const Field& root, ScenarioDraft& draft) {
  const Field f = root.child("sweep");
  if (!f.defined()) return;
  f.expect_map({"grid", "random"});
  if (!f.child("grid").defined() && !f.child("random").defined())
    f.fail("expected grid, random or both (docs/scenario-format.md \"sweep\")");
  SweepConfig& sweep = draft.scenario.sweep;
  if (const Field grid = f.child("grid"); grid.defined()) {
    if (!grid.is_sequence()) grid.fail("expected a list of {key, values} axes");
    for (std::size_t i = 0; i < grid.sequence_size(); ++i) sweep.grid.push_back(read_axis(grid.element(i)));
  }
  if (const Field random = f.child("random"); random.defined()) read_random(random, sweep);
}

}  // namespace afmpc::io::detail
