// End-to-end checks of `afmpc certify`: exit codes, messages and the JSON file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result run_cli(const std::string& args) {
  const std::string command = std::string(AFMPC_CLI_PATH) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return r;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) r.output += buffer;
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string scenario(const char* name) { return std::string(AFMPC_SOURCE_DIR) + "/scenarios/" + name; }

class CertifyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    if (std::string(AFMPC_CLI_PATH).empty()) GTEST_SKIP() << "afmpc_cli not built";
  }
};

TEST_F(CertifyCli, DefaultMpcIsCertifiedAndWritesJson) {
  const std::filesystem::path json = std::filesystem::temp_directory_path() / "afmpc_certify_test.json";
  const Result r =
      run_cli("certify " + scenario("e2_tracking.yaml") + " --controller mpc --json " + json.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("mpc: CERTIFIED"), std::string::npos) << r.output;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("certified").get<bool>());
  ASSERT_EQ(j.at("certificates").size(), 1u);
  EXPECT_EQ(j.at("certificates")[0].at("controller"), "mpc");
  EXPECT_LT(j.at("certificates")[0].at("nominal").at("vertices")[0].at("spectral_radius").get<double>(), 1.0);
  std::filesystem::remove(json);
}

TEST_F(CertifyCli, DivergingTruePlantExitsThree) {
  const Result r = run_cli("certify " + scenario("e4_uncertainty.yaml") +
                           " --controller mpc --set plant.inertia_xx=0.0015");
  EXPECT_EQ(r.code, 3) << r.output;
  EXPECT_NE(r.output.find("NOT CERTIFIED"), std::string::npos) << r.output;
}

TEST_F(CertifyCli, AVacuousBoundIsFlaggedAndExitsFour) {
  // E3's mpc has no observer and no integral action: stable, but its bound is 78 rad.
  const std::filesystem::path json = std::filesystem::temp_directory_path() / "afmpc_certify_vacuous.json";
  const Result r =
      run_cli("certify " + scenario("e3_disturbance.yaml") + " --controller mpc --json " + json.string());
  EXPECT_EQ(r.code, 4) << r.output;
  EXPECT_NE(r.output.find("mpc: CERTIFIED: input-to-state stable, ultimate bound ||x|| <= 78.18 (rad, rad/s) "
                          "for ||d|| <= 0.1732 N m (VACUOUS: larger than the attitude range pi/2 rad"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("result: certified, but the ultimate bound is VACUOUS (>= pi/2) for mpc"),
            std::string::npos)
      << r.output;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_TRUE(j.at("certified").get<bool>());
  EXPECT_TRUE(j.at("vacuous").get<bool>());
  EXPECT_TRUE(j.at("certificates")[0].at("vacuous").get<bool>());
  EXPECT_NEAR(j.at("certificates")[0].at("ultimate_bound").get<double>(), 78.18, 0.01);
  std::filesystem::remove(json);
}

TEST_F(CertifyCli, ASpectralRadiusNearOnePrintsItsDigits) {
  // An input weight 2.4e7 times the output weight slows the loop to rho = 0.99999634 (it printed
  // as "1" with 4 digits). Only the ratio matters; both weights stay inside their ranges.
  const Result r = run_cli("certify " + scenario("e3_disturbance.yaml") +
                           " --controller mpc --set mpc.output_weight=0.04 --set mpc.input_weight=960000");
  EXPECT_NE(r.output.find("max spectral radius 0.99999634"), std::string::npos) << r.output;
  const Result slow =
      run_cli("certify " + scenario("e3_disturbance.yaml") + " --controller mpc --set mpc.input_weight=1e6");
  EXPECT_EQ(slow.code, 4) << slow.output;
  EXPECT_NE(slow.output.find("VACUOUS"), std::string::npos) << slow.output;
  EXPECT_NE(slow.output.find("max spectral radius 0.9999122"), std::string::npos) << slow.output;
}

TEST_F(CertifyCli, AMultiRatePredictionWithAMoveWeightIsCertifiedOnTheFlightModel) {
  // do-afmpc-flight: Tp = 10 ts, move weight 1, and the vehicle's rotors lag (12.5 / 25 ms); its
  // horizon pinned to Np = 20 so that the test solves 18 lag loops, not the preset's 198 (55 s;
  // docs/stability.md "Multi-rate and move weights" has the whole preset's figures).
  const std::filesystem::path json = std::filesystem::temp_directory_path() / "afmpc_certify_flight.json";
  const Result r = run_cli("certify " + scenario("flight/f2_tracking.yaml") +
                           " --controller do-afmpc-flight --set 'controllers[5].mpc.timing.horizon_min_s=0.8'"
                           " --json " +
                           json.string());
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(
      r.output.find("do-afmpc-flight: CERTIFIED: asymptotically stable (unconstrained regulation loops; "
                    "the disturbance is constant or zero, d_rate = 0)"),
      std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("Tp = 10 ts, z = [x; u_prev]"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("(Np 20..20)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("18/18 vertices"), std::string::npos) << r.output;  // 2 lags x 1 Np x 9 rules
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  const nlohmann::json& c = j.at("certificates")[0];
  EXPECT_EQ(c.at("prediction_step_samples").get<int>(), 10);
  EXPECT_EQ(c.at("nominal").at("vertices")[0].at("k_previous").size(), 3u);
  EXPECT_EQ(c.at("motor_lag").at("vertices").size(), 18u);
  std::filesystem::remove(json);
}

TEST_F(CertifyCli, BadInputExitsTwoWithAPlainMessage) {
  Result r = run_cli("certify " + scenario("e2_tracking.yaml") + " --controller pid");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("certify applies to the MPC family"), std::string::npos) << r.output;
  r = run_cli("certify " + scenario("e2_tracking.yaml") + " --controller nope");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("pid, mpc, afmpc, do-afmpc"), std::string::npos) << r.output;
  r = run_cli("certify " + scenario("e2_tracking.yaml") + " --controller mpc --q-weight 0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("--q-weight"), std::string::npos) << r.output;
  r = run_cli("certify " + scenario("e2_tracking.yaml") + " --controller mpc --disturbance-rate -1");
  EXPECT_EQ(r.code, 2);
  r = run_cli("certify /nonexistent/scenario.yaml");
  EXPECT_EQ(r.code, 2);
}

}  // namespace
