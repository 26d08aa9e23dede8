// `afmpc sweep` and `afmpc merge` of its shards: the files are byte-identical for any --jobs and
// any --shard split; errors exit 2 with the messages of the library.
#include "cli_fixture.hpp"

namespace afmpc::cli_test {
namespace {

class SweepCli : public CliFixture {};

// E2 shortened, two controllers, a grid of two MPC horizons on two plant draws.
const std::string kSweepOptions =
    "--set duration_s=4 --controller pid --controller mpc --draws 2 "
    "--set 'monte_carlo={mass_scale: {min: 0.9, max: 1.1}}' "
    "--set 'sweep={grid: [{key: mpc.horizon.initial, values: [5, 10, 15]}]}' --no-plot";

std::string e2() {
  std::string quoted = "'";
  return quoted.append((kSourceDir / "scenarios" / "e2_tracking.yaml").string()).append("' ");
}

TEST_F(SweepCli, ShardsMergedAndAnyJobsGiveTheSameBytes) {
  ASSERT_EQ(run("sweep " + e2() + kSweepOptions + " --jobs 1 --out one").exit_code, 0);
  ASSERT_EQ(run("sweep " + e2() + kSweepOptions + " --jobs 2 --out two").exit_code, 0);
  for (int i = 0; i < 4; ++i) {
    const Outcome shard =
        run("sweep " + e2() + kSweepOptions + " --out shards --shard " + std::to_string(i) + "/4");
    ASSERT_EQ(shard.exit_code, 0) << shard.err;
  }
  const Outcome merged =
      run("merge shards/partial-3-of-4.json shards/partial-1-of-4.json shards/partial-0-of-4.json "
          "shards/partial-2-of-4.json --out merged --no-plot");
  ASSERT_EQ(merged.exit_code, 0) << merged.err;
  EXPECT_NE(merged.out.find("E2-tracking: 3 settings x 2 draws x 2 controllers"), std::string::npos)
      << merged.out;
  for (const char* file : {"sweep.csv", "sweep_summary.csv"}) {
    const std::string one = read_text(dir_ / "one" / file);
    EXPECT_FALSE(one.empty()) << file;
    EXPECT_EQ(read_text(dir_ / "two" / file), one) << file;
    EXPECT_EQ(read_text(dir_ / "merged" / file), one) << file;
  }
}

TEST_F(SweepCli, BadInputExitsTwoWithTheMessage) {
  const Outcome none = run("sweep " + e2() + "--out x");
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_EQ(none.err,
            "afmpc: " + (kSourceDir / "scenarios" / "e2_tracking.yaml").string() +
                ": the scenario has no sweep block; add one, e.g. sweep: {grid: [{key: "
                "mpc.horizon.initial, values: [5, 10, 20]}]} (docs/scenario-format.md \"sweep\")\n");
  EXPECT_FALSE(fs::exists(dir_ / "x"));
  ASSERT_EQ(run("sweep " + e2() + kSweepOptions + " --out s --shard 0/2").exit_code, 0);
  ASSERT_EQ(run("montecarlo " + e2() +
                "--draws 2 --controller pid --set duration_s=4 "
                "--set 'monte_carlo={mass_scale: {min: 0.9, max: 1.1}}' --out m --shard 1/2")
                .exit_code,
            0);
  const Outcome mixed = run("merge s/partial-0-of-2.json m/partial-1-of-2.json --out merged");
  EXPECT_EQ(mixed.exit_code, 2);
  EXPECT_EQ(
      mixed.err,
      "afmpc: merge: m/partial-1-of-2.json is not a sweep partial but s/partial-0-of-2.json is: give the "
      "partials of one campaign\n");
}

}  // namespace
}  // namespace afmpc::cli_test
