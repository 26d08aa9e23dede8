// `--set KEY=VALUE` through every shape a key path can meet: maps, lists, scalars, missing
// values, scalar controller entries, malformed paths. Every mismatch is a ConfigError naming
// the override and the part of the path that does not fit (exit 2), never another exception.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "afmpc/io/scenario_file.hpp"

namespace afmpc::io {
namespace {

const std::string kScenario =
    "name: t\n"
    "duration_s: 1\n"
    "reference: {phi: 0.1, theta: [{constant: 0.1}, {sine: {amplitude: 0.1, frequency_hz: 0.5}}]}\n"
    "controllers:\n"
    "  - pid\n"
    "  - afmpc\n"
    "  - {type: mpc, label: m}\n"
    "mpc:\n"
    "  output_weight: 1\n"
    "  input_weight: [0.1, 0.1, 0.1]\n";

Scenario with(const std::vector<std::string>& sets) {
  std::vector<Override> overrides;
  for (const std::string& s : sets) overrides.push_back(parse_override(s));
  return parse_scenario(kScenario, "t.yaml", overrides);
}

/// The message of the ConfigError the overrides raise ("" when the scenario loads). Any other
/// exception fails the test: it would reach the CLI as "internal error" (exit 1).
std::string error_of(const std::vector<std::string>& sets) {
  try {
    (void)with(sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Override, KeyIntoAScalarControllerEntryMakesItAMapOfItsType) {
  const Scenario s = with({"controllers[1].label=mine"});
  ASSERT_EQ(s.controllers.size(), 3u);
  EXPECT_EQ(s.controllers[1].type, "afmpc");
  EXPECT_EQ(s.controllers[1].label, "mine");
  EXPECT_EQ(s.controllers[0].label, "pid");  // the neighbours are untouched
  EXPECT_EQ(s.controllers[2].label, "m");

  const Scenario fixed = with({"controllers[1].mpc.horizon.rule=fixed"});
  EXPECT_EQ(fixed.controllers[1].mpc.horizon.rule, "fixed");
  EXPECT_EQ(fixed.controllers[1].label, "afmpc");

  // Two overrides into one entry: the second finds the map the first made.
  const Scenario both = with({"controllers[0].label=p", "controllers[0].pid.closed_loop_pole=0.5"});
  EXPECT_EQ(both.controllers[0].label, "p");
  EXPECT_DOUBLE_EQ(both.controllers[0].pid.closed_loop_pole, 0.5);

  const Scenario retyped = with({"controllers[0].type=mpc"});
  EXPECT_EQ(retyped.controllers[0].type, "mpc");
}

TEST(Override, ErrorsInAMapMadeByTheOverrideNameTheOverride) {
  // The made map has no line in the file: its errors name the --set.
  EXPECT_EQ(error_of({"controllers[0].mpc.control_horizon=4"}),
            "--set controllers[0].mpc.control_horizon: controllers[0].mpc: mpc settings do not apply to a "
            "controller of type pid (it reads pid)");
}

TEST(Override, TheTypeOfAnExpandedEntryKeepsItsLineInTheFile) {
  try {
    (void)parse_scenario("name: t\nduration_s: 1\ncontrollers:\n  - pdi\n", "t.yaml",
                         {parse_override("controllers[0].label=x")});
    FAIL() << "a bad type was accepted";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "t.yaml:4:5: controllers[0].type: unknown value 'pdi' (allowed: pid, mpc, fuzzy-mpc, afmpc, "
                 "do-afmpc, px4-cascade); did you mean 'pid'?");
  }
}

TEST(Override, MapsAndListsOnThePathWork) {
  EXPECT_EQ(with({"controllers[2].label=n"}).controllers[2].label, "n");                 // map entry
  EXPECT_EQ(with({"mpc.input_weight[1]=0.5"}).controllers[1].mpc.input_weight(1), 0.5);  // list element
  EXPECT_EQ(with({"reference.theta[1].sine.amplitude=0.2"}).reference.channels[1].terms[1].amplitude, 0.2);
  EXPECT_DOUBLE_EQ(with({"pid.closed_loop_pole=0.5"}).controllers[0].pid.closed_loop_pole,
                   0.5);                                                             // `pid:` null
  EXPECT_EQ(with({"mpc.horizon.initial=7"}).controllers[1].mpc.horizon.initial, 7);  // made in a map
  // An empty value on the path (`pid:` with nothing) becomes the map.
  EXPECT_DOUBLE_EQ(
      parse_scenario(kScenario + "pid:\n", "t.yaml", {parse_override("pid.closed_loop_pole=0.5")})
          .controllers[0]
          .pid.closed_loop_pole,
      0.5);
  const Scenario replaced = with({"controllers[1]={type: do-afmpc, label: d}"});  // a whole element
  EXPECT_EQ(replaced.controllers[1].type, "do-afmpc");
  EXPECT_EQ(replaced.controllers[1].label, "d");
  EXPECT_EQ(with({"controllers=[pid]"}).controllers.size(), 1u);  // a whole list
  EXPECT_EQ(with({"mpc.output_weight=[1, 2, 3]"}).controllers[1].mpc.output_weight(2), 3.0);
}

struct BadOverride {
  const char* set;
  const char* message;
};

TEST(Override, EveryMismatchOfPathAndFileNamesThePath) {
  const std::vector<BadOverride> rows = {
      // a key into a list
      {"controllers.label=x",
       "--set controllers.label: 'controllers' is a list in the file, not a map: it has no key 'label' "
       "(select "
       "an element: controllers[0].label)"},
      // a key into a scalar that is not a controller entry
      {"reference.phi.sine.amplitude=1",
       "--set reference.phi.sine.amplitude: 'reference.phi' is the scalar '0.1' in the file, not a map: it "
       "has "
       "no key 'sine' (set 'reference.phi' as a whole instead)"},
      {"duration_s.x=1",
       "--set duration_s.x: 'duration_s' is the scalar '1' in the file, not a map: it has no key 'x' (set "
       "'duration_s' as a whole instead)"},
      {"controllers[1].mpc.horizon.rule.x=1",
       "--set controllers[1].mpc.horizon.rule.x: controllers[1].mpc.horizon.rule: expected a scalar, got a "
       "map"},
      // an index into a map, a scalar, a missing value
      {"mpc[0]=1",
       "--set mpc[0]: 'mpc' is a map in the file, not a list: it has no element [0] (set 'mpc' as a whole "
       "instead)"},
      {"mpc.output_weight[1]=2",
       "--set mpc.output_weight[1]: 'mpc.output_weight' is the scalar '1' in the file, not a list: it has no "
       "element [1] (set 'mpc.output_weight' as a whole instead)"},
      {"controllers[0][0]=x",
       "--set controllers[0][0]: 'controllers[0]' is the scalar 'pid' in the file, not a list: it has no "
       "element [0] (set 'controllers[0]' as a whole instead)"},
      {"initial_state[2]=0.1",
       "--set initial_state[2]: 'initial_state' is not set in the file: it has no element [2] (set the whole "
       "list: --set 'initial_state=[...]')"},
      {"pid[0]=1",
       "--set pid[0]: 'pid' is not set in the file: it has no element [0] (set the whole list: --set "
       "'pid=[...]')"},
      // past the end
      {"controllers[3].label=x",
       "--set controllers[3].label: 'controllers' has 3 elements (indices 0 .. 2): it has no element [3]"},
      {"controllers[3]=pid",
       "--set controllers[3]: 'controllers' has 3 elements (indices 0 .. 2): it has no element [3]"},
      // malformed paths
      {"a..b=1",
       "--set a..b: malformed key path: an empty key after '.' (a dotted path like mpc.horizon.initial or "
       "controllers[1].label)"},
      {".a=1",
       "--set .a: malformed key path: it does not start with a key (a dotted path like mpc.horizon.initial "
       "or controllers[1].label)"},
      {"a.=1",
       "--set a.: malformed key path: an empty key after '.' (a dotted path like mpc.horizon.initial or "
       "controllers[1].label)"},
      {"[0].label=x",
       "--set [0].label: malformed key path: it starts with an index, but the top level of a scenario is a "
       "map (a dotted path like mpc.horizon.initial or controllers[1].label)"},
      {"controllers[1=x",
       "--set controllers[1: malformed key path: '[' without its ']' (a dotted path like "
       "mpc.horizon.initial or controllers[1].label)"},
      {"controllers]=x",
       "--set controllers]: malformed key path: ']' without its '[' (a dotted path like mpc.horizon.initial "
       "or controllers[1].label)"},
      {"controllers[x].label=y",
       "--set controllers[x].label: malformed key path: '[x]' is not a list index (0, 1, 2, ...) (a dotted "
       "path like mpc.horizon.initial or controllers[1].label)"},
      {"controllers[-1].label=y",
       "--set controllers[-1].label: malformed key path: '[-1]' is not a list index (0, 1, 2, ...) (a dotted "
       "path like mpc.horizon.initial or controllers[1].label)"},
      {"controllers[].label=y",
       "--set controllers[].label: malformed key path: '[]' is not a list index (0, 1, 2, ...) (a dotted "
       "path like mpc.horizon.initial or controllers[1].label)"},
      {"controllers[99999999999999999999999].label=y",
       "--set controllers[99999999999999999999999].label: malformed key path: '[99999999999999999999999]' is "
       "not a list index (0, 1, 2, ...) (a dotted path like mpc.horizon.initial or controllers[1].label)"},
      {"controllers[1]x=y",
       "--set controllers[1]x: malformed key path: '.' or '[' expected after ']' (a dotted path like "
       "mpc.horizon.initial or controllers[1].label)"},
      // the value
      {"duration_s=[1", "--set duration_s: the value is not valid YAML: end of sequence flow not found"},
      {"duration_s=", "--set duration_s: empty value"},
  };
  for (const BadOverride& row : rows) EXPECT_EQ(error_of({row.set}), row.message) << row.set;
}

}  // namespace
}  // namespace afmpc::io
