// The observer-law interface and registry (observer_registry.hpp), the built-in `low_pass` law on
// its defining properties, and a program's own law given to MpcController.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

#include "afmpc/analysis/certificate.hpp"
#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/mpc/mpc_controller.hpp"
#include "afmpc/observer/low_pass_observer.hpp"
#include "afmpc/observer/observer_registry.hpp"
#include "support/allocation_counter.hpp"

namespace afmpc {
namespace {

constexpr double kTs = 0.2;

DiscreteAffineModel hover_model() {
  return FuzzyModel::hover(QuadrotorParams::paper(), kTs, Discretisation::zoh).local_model(0);
}

ObserverConfig low_pass_config(double tau_f) {
  ObserverConfig c;
  c.law = "low_pass";
  c.set_parameter("filter_time_constant_s", tau_f);
  return c;
}

/// Runs plant = model with disturbance d_k through both laws; calls check(k, paper d̂, law d̂).
template <class Disturbance, class Check>
void run_side_by_side(ObserverLaw& paper, ObserverLaw& law, Disturbance d, Check check, int steps) {
  const DiscreteAffineModel m = hover_model();
  State x = State::Constant(0.05);
  for (int k = 0; k < steps; ++k) {
    const std::optional<Input> a = paper.estimate(x, m), b = law.estimate(x, m);
    ASSERT_TRUE(a && b);
    check(k, *a, *b);
    const Input u = Input(0.01 * std::sin(0.2 * k), 0.0, -0.005);
    ASSERT_TRUE(paper.record_applied_input(u) && law.record_applied_input(u));
    x = m.a * x + m.b * (u + d(k)) + m.r;
  }
}

TEST(ObserverRegistry, BuiltInLawsAreListedAndThePaperLawIsTheDisturbanceObserverBitForBit) {
  const std::vector<std::string> names = observer_law_names();
  ASSERT_GE(names.size(), 2u);
  EXPECT_EQ(names[0], "paper");
  EXPECT_EQ(names[1], "low_pass");
  EXPECT_TRUE(find_observer_law("paper")->certifiable);
  EXPECT_FALSE(find_observer_law("low_pass")->certifiable);
  DisturbanceObserver direct(ObserverConfig{});
  const std::unique_ptr<ObserverLaw> named = make_observer_law(ObserverConfig{}, kTs);
  run_side_by_side(
      direct, *named, [](int k) { return Input(0.1 * std::sin(0.3 * k), -0.05, 0.03); },
      [](int, const Input& a, const Input& b) { EXPECT_EQ(a, b); }, 60);
}

TEST(ObserverRegistry, AnUnknownLawListsTheRegisteredOnesAndASettingIsCheckedAgainstItsRange) {
  ObserverConfig c;
  c.law = "lowpass";
  try {
    validate_observer_law(c);
    FAIL() << "an unknown law is refused";
  } catch (const ParameterError& e) {
    EXPECT_EQ(e.field(), "law");
    EXPECT_EQ(std::string(e.what()).rfind("law: got 'lowpass' (allowed: one of paper, low_pass", 0), 0u)
        << e.what();
  }
  try {
    validate_observer_law(low_pass_config(0.0));
    FAIL() << "tau_f = 0 is refused";
  } catch (const ParameterError& e) {
    EXPECT_STREQ(
        e.what(),
        "filter_time_constant_s: got 0 (allowed: in [1e-06, 1000] (tau_f of the first-order low-pass "
        "on d̂ [s]))");
  }
  ObserverConfig paper;
  paper.set_parameter("filter_time_constant_s", 0.1);
  try {
    validate_observer_law(paper);
    FAIL() << "a setting of another law is refused";
  } catch (const ParameterError& e) {
    EXPECT_STREQ(
        e.what(),
        "filter_time_constant_s: law 'paper' has no setting 'filter_time_constant_s' (allowed: a setting "
        "of law 'paper' (its own: none))");
  }
  EXPECT_THROW(
      register_observer_law(
          {"paper", "again", {}, [](const ObserverLawArgs&) { return std::unique_ptr<ObserverLaw>(); }}),
      std::invalid_argument);
  EXPECT_THROW(register_observer_law({"x",
                                      "shared key",
                                      {{"lambda", 0, 0, 1, false, ""}},
                                      [](const ObserverLawArgs&) { return std::unique_ptr<ObserverLaw>(); }}),
               std::invalid_argument);
}

TEST(LowPassObserver, IsThePaperEstimateThroughTheFirstOrderFilterExactly) {
  // d̂_f,k = d̂_f,k-1 + beta (d̂_k - d̂_f,k-1), beta = 1 - exp(-ts / tau_f), d̂_f,0 = d̂_0 = 0.
  const double tau_f = 0.5;
  const std::unique_ptr<ObserverLaw> law = make_observer_law(low_pass_config(tau_f), kTs);
  DisturbanceObserver paper(ObserverConfig{});
  const double beta = 1.0 - std::exp(-kTs / tau_f);
  EXPECT_DOUBLE_EQ(dynamic_cast<const LowPassObserver&>(*law).filter_gain(), beta);
  std::mt19937_64 g(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  Input expected = Input::Zero();
  run_side_by_side(
      paper, *law, [&](int) { return Input(noise(g), noise(g), noise(g)); },
      [&](int k, const Input& raw, const Input& filtered) {
        expected = k == 0 ? raw : Input(expected + beta * (raw - expected));
        EXPECT_EQ(filtered, expected) << "step " << k;
      },
      200);
}

TEST(LowPassObserver, PassesAConstantDisturbanceUnchangedAndRestartsWithThePaperObserver) {
  const Input d(0.04, -0.03, 0.01);
  LowPassObserver law(ObserverConfig{}, 0.5, kTs);
  DisturbanceObserver paper(ObserverConfig{});
  Input last = Input::Zero();
  run_side_by_side(
      paper, law, [&](int) { return d; }, [&](int, const Input&, const Input& f) { last = f; }, 300);
  EXPECT_LT((last - d).cwiseAbs().maxCoeff(), 1e-12);  // DC gain 1: (0.5^k and 0.67^k)-decay gone
  // A skipped record_applied_input(): both restart, d̂ = 0.
  const DiscreteAffineModel m = hover_model();
  ASSERT_TRUE(law.estimate(State::Zero(), m).has_value());
  EXPECT_EQ(*law.estimate(State::Zero(), m), Input::Zero());
  law.reset();
  EXPECT_FALSE(law.current().has_value());
}

TEST(LowPassObserver, StepsWithoutAllocating) {
  LowPassObserver law(ObserverConfig{}, 0.5, kTs);
  const DiscreteAffineModel m = hover_model();
  ASSERT_TRUE(law.estimate(State::Constant(0.1), m));
  const test::AllocationCounter counter;
  for (int k = 0; k < 20; ++k) {
    (void)law.record_applied_input(Input::Constant(0.01));
    (void)law.estimate(State::Constant(0.1 + 0.01 * k), m);
  }
  EXPECT_EQ(counter.allocations(), 0u);
}

/// A program's own law: d̂ = a constant, to see exactly where the controller uses it.
class ConstantLaw final : public ObserverLaw {
 public:
  explicit ConstantLaw(const Input& d) : d_(d) {}
  std::optional<Input> estimate(const State&, const DiscreteAffineModel&) noexcept override { return d_; }
  bool record_applied_input(const Input&) noexcept override { return true; }
  void reset() noexcept override {}
  [[nodiscard]] std::optional<Input> current() const noexcept override { return d_; }

 private:
  Input d_;
};

TEST(MpcControllerObserverLaw, AProgramsOwnLawIsCompensatedAddAfter) {
  // u = sat(u_c + K_d d̂), K_d = -I: at the first step u_c is the same as without an observer.
  const Input d(0.02, -0.01, 0.005);
  MpcController own(QuadrotorParams::paper(), kTs, MpcConfig{}, nullptr, std::make_unique<ConstantLaw>(d),
                    "own");
  MpcController none(QuadrotorParams::paper(), kTs, MpcConfig{}, "none");
  ASSERT_NE(own.observer_law(), nullptr);
  EXPECT_EQ(none.observer_law(), nullptr);
  const State x = (State() << 0.1, -0.05, 0.02, 0.0, 0.0, 0.0).finished();
  const std::vector<Output> r(static_cast<std::size_t>(own.preview_length()), Output::Zero());
  const Command a = own.step(x, ReferencePreview(r)), b = none.step(x, ReferencePreview(r));
  EXPECT_EQ(a.diagnostics.optimiser_command, b.diagnostics.optimiser_command);
  EXPECT_TRUE(a.diagnostics.disturbance_estimate_valid);
  EXPECT_LT((a.torque - (b.torque - d)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(ObserverLawCertificate, ALawTheAnalysisDoesNotDescribeIsReportedNotCertified) {
  CertificateProblem p;
  p.label = "do-afmpc";
  p.nominal = p.plant = QuadrotorParams::paper();
  p.mpc.horizon.rule = "fixed";
  p.mpc.observer = ObserverConfig{};
  const StabilityCertificate paper = certify(p, CertificateOptions{});
  p.mpc.observer = low_pass_config(0.5);
  const StabilityCertificate filtered = certify(p, CertificateOptions{});
  EXPECT_FALSE(filtered.certified());
  ASSERT_EQ(filtered.claims.size(), paper.claims.size() + 1);
  const Claim& c = filtered.claims[paper.claims.size()];
  EXPECT_EQ(c.name, "the observer law is one the certificate analyses");
  EXPECT_FALSE(c.holds);
  EXPECT_NE(c.detail.find("law 'low_pass'"), std::string::npos);
}

TEST(ObserverLawScenario, TheLawAndItsSettingReadBackFromTheResolvedScenarioAndThePaperLawIsNotWritten) {
  const std::string text =
      "name: x\nduration_s: 1\nreference: {all: 0}\ncontrollers:\n  - do-afmpc\n"
      "  - {type: do-afmpc, label: lp, mpc: {observer: {law: low_pass, filter_time_constant_s: 0.3}}}\n";
  const Scenario first = io::parse_scenario(text, "x.yaml");
  const std::string resolved = io::scenario_to_yaml(first);
  const Scenario again = io::parse_scenario(resolved, "resolved.yaml");
  const ObserverConfig& paper = *again.controllers[0].mpc.observer;
  const ObserverConfig& lp = *again.controllers[1].mpc.observer;
  EXPECT_EQ(paper.law, "paper");
  EXPECT_TRUE(paper.parameters.empty());
  EXPECT_EQ(lp.law, "low_pass");
  EXPECT_EQ(lp.parameter("filter_time_constant_s"), 0.3);
  // Written once, for the one entry whose law is not the paper's.
  const std::size_t at = resolved.find("law: low_pass");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(resolved.find("law:", at + 1), std::string::npos);
  EXPECT_EQ(resolved.find("law: paper"), std::string::npos);
}

}  // namespace
}  // namespace afmpc
