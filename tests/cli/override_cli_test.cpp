// `afmpc run --set` into the scalar controller entries of the shipped E2 file (the example of
// docs/scenario-format.md), and a mismatched path as a clean exit 2.
#include "cli_fixture.hpp"

namespace afmpc::cli_test {
namespace {

using OverrideCli = CliFixture;

const std::string kE2 = "'" + (kSourceDir / "scenarios" / "e2_tracking.yaml").string() + "'";

TEST_F(OverrideCli, LabelOfAScalarEntryOfE2) {
  const Outcome o = run("run " + kE2 + " --set 'controllers[1].label=mine' --controller mine --out o");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_TRUE(fs::exists(dir_ / "o" / "mine.csv"));
  const std::string resolved = read_text(dir_ / "o" / "scenario.resolved.yaml");
  EXPECT_NE(resolved.find("  - type: mpc\n    label: \"mine\"\n"), std::string::npos) << resolved;
}

TEST_F(OverrideCli, HorizonRuleOfAScalarEntryOfE2) {
  const Outcome o =
      run("run " + kE2 + " --set 'controllers[2].mpc.horizon.rule=fixed' --controller afmpc --out o");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const std::string resolved = read_text(dir_ / "o" / "scenario.resolved.yaml");
  const std::size_t entry = resolved.find("label: \"afmpc\"");
  ASSERT_NE(entry, std::string::npos) << resolved;
  const std::size_t rule = resolved.find("rule: ", entry);
  EXPECT_EQ(resolved.substr(rule, 11), "rule: fixed") << resolved;
}

TEST_F(OverrideCli, MismatchedPathsExitTwoNamingThePath) {
  Outcome o = run("run " + kE2 + " --set 'controllers.label=x' --out o");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(
      o.err,
      "afmpc: --set controllers.label: 'controllers' is a list in the file, not a map: it has no key 'label' "
      "(select an element: controllers[0].label)\n");
  o = run("run " + kE2 + " --set 'controllers[0].mpc.horizon.initial=3' --out o");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(
      o.err,
      "afmpc: --set controllers[0].mpc.horizon.initial: controllers[0].mpc: mpc settings do not apply to a "
      "controller of type pid (it reads pid)\n");
  o = run("run " + kE2 + " --set 'controllers[x]=pid' --out o");
  EXPECT_EQ(o.exit_code, 2);
  EXPECT_EQ(o.err.rfind("afmpc: --set controllers[x]: malformed key path: ", 0), 0u) << o.err;
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}

}  // namespace
}  // namespace afmpc::cli_test
