#include "afmpc/analysis/certificate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/unconstrained_feedback.hpp"

namespace afmpc {
namespace {

CertificateProblem hover_mpc_problem() {
  CertificateProblem p;
  p.label = "mpc";
  p.mpc.model = PredictionModel::hover;
  p.mpc.horizon.rule = "fixed";
  p.mpc.horizon.initial = 10;
  return p;
}

/// The hover model's local model (ts = 0.2 s, zoh) and the unconstrained MPC gain at Np = 10.
struct HoverLoop {
  DiscreteAffineModel model;
  FeedbackGain gain;
};
HoverLoop hover_loop() {
  const FuzzyModel hover = FuzzyModel::hover(QuadrotorParams::paper(), 0.2, Discretisation::zoh);
  Condenser condenser(CondenserConfig::from(MpcConfig{}));
  return {hover.local_model(0), unconstrained_feedback(condenser, hover.local_model(0), 10)};
}

TEST(Certificate, MpcGainOnTheHoverModelIsCertifiedWithAZeroBoundWithoutDisturbance) {
  const CertificateProblem problem = hover_mpc_problem();
  const StabilityCertificate c = certify(problem, CertificateOptions{});
  EXPECT_TRUE(c.certified());
  ASSERT_EQ(c.nominal.vertices.size(), 1u);
  const VertexCertificate& v = c.nominal.vertices.front();
  EXPECT_LT(v.spectral_radius, 1.0);
  EXPECT_TRUE(v.lyapunov_solved);
  EXPECT_LT(v.lyapunov_residual, 1e-10);
  EXPECT_EQ(v.ultimate_bound, 0.0);
  EXPECT_FALSE(c.has_true_plant);
}

TEST(Certificate, ZeroGainOnTheDoubleIntegratorsIsNotCertified) {
  // GIVEN the hover model (three double integrators) and K = 0: rho(A) = 1, no P > 0.
  const FuzzyModel hover = FuzzyModel::hover(QuadrotorParams::paper(), 0.2, Discretisation::zoh);
  const VertexCertificate v = certify_vertex(hover.local_model(0).a, hover.local_model(0).b,
                                             FeedbackGain::Zero(), CertificateOptions{}, std::nullopt);
  EXPECT_NEAR(v.spectral_radius, 1.0, 1e-12);
  EXPECT_FALSE(v.lyapunov_solved);
  EXPECT_FALSE(v.certified);
}

TEST(Certificate, DestabilisingGainIsNotCertifiedAndTheMpcGainIs) {
  const HoverLoop loop = hover_loop();
  const auto& m = loop.model;
  const FeedbackGain& k = loop.gain;
  const VertexCertificate good = certify_vertex(m.a, m.b, k, CertificateOptions{}, 0.5);
  EXPECT_TRUE(good.certified);
  EXPECT_GT(good.gamma, good.gamma_min);
  // Positive feedback on the angles drives them away: unstable.
  const VertexCertificate bad = certify_vertex(m.a, m.b, -k, CertificateOptions{}, 0.5);
  EXPECT_GT(bad.spectral_radius, 1.0);
  EXPECT_FALSE(bad.certified);
}

TEST(Certificate, UltimateBoundGrowsLinearlyWithTheDisturbanceRate) {
  const HoverLoop loop = hover_loop();
  const auto& m = loop.model;
  const FeedbackGain& k = loop.gain;
  CertificateOptions o;
  o.disturbance_rate = 0.01;
  const double b1 = certify_vertex(m.a, m.b, k, o, 0.5).ultimate_bound;
  o.disturbance_rate = 0.02;
  const double b2 = certify_vertex(m.a, m.b, k, o, 0.5).ultimate_bound;
  EXPECT_GT(b1, 0.0);
  EXPECT_NEAR(b2 / b1, 2.0, 1e-9);  // every term of the bound is homogeneous of degree 1 in d̄
  EXPECT_FALSE(certify_vertex(m.a, m.b, k, o, 1.0).certified);  // rho = 1: no gamma exists
}

TEST(Certificate, PlantFarFromTheNominalIsReportedNotCertified) {
  // GIVEN a true roll inertia 20 times smaller: the nominal gain overshoots, the roll loop diverges.
  CertificateProblem problem = hover_mpc_problem();
  problem.plant.inertia_xx = problem.nominal.inertia_xx / 20.0;
  const StabilityCertificate c = certify(problem, CertificateOptions{});
  ASSERT_TRUE(c.has_true_plant);
  EXPECT_LT(c.nominal.vertices.front().spectral_radius, 1.0);
  EXPECT_GT(c.true_plant.vertices.front().spectral_radius, 1.0);
  EXPECT_FALSE(c.certified());
}

TEST(Certificate, FuzzyAdaptiveObserverConfigurationHasCommonAndPairwiseLyapunovFunctions) {
  CertificateProblem problem;
  problem.label = "do-afmpc";
  problem.mpc.horizon.minimum = 3;
  problem.mpc.horizon.maximum = 6;  // a short range keeps the test fast
  problem.mpc.horizon.initial = 4;
  problem.mpc.observer = ObserverConfig{};
  const StabilityCertificate c = certify(problem, CertificateOptions{});
  EXPECT_EQ(c.nominal.vertices.size(), 9u * 4u);
  EXPECT_DOUBLE_EQ(c.observer_rho, 0.5);
  EXPECT_NEAR(c.observer_rho_paper, 0.5, 1e-12);  // ||I - (I - Lambda) B^+ B|| = max |lambda|
  EXPECT_TRUE(c.nominal.common.feasible());
  EXPECT_TRUE(c.nominal.has_pairwise);
  EXPECT_TRUE(c.nominal.pairwise.feasible());
  EXPECT_TRUE(c.nominal.blend.holds);
  EXPECT_TRUE(c.certified());
}

TEST(Certificate, InvalidOptionsThrowNamingTheOption) {
  CertificateOptions o;
  o.q_weight = 0.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
  o.q_weight = 1.0;
  o.disturbance_rate = -1.0;
  EXPECT_THROW(o.validate(), std::invalid_argument);
}

TEST(Certificate, DisturbanceRateOfASineIsAmplitudeTimesTheChordOfOneSample) {
  VectorSignal d;
  SignalTerm sine;
  sine.kind = SignalTerm::Kind::sine;
  sine.amplitude = 0.1;
  sine.frequency_hz = 0.0318;
  d.channels[0].terms.push_back(sine);
  // max_t |sin(w(t+ts)) - sin(w t)| = 2 sin(w ts / 2).
  const double expected = 0.1 * 2.0 * std::sin(M_PI * 0.0318 * 0.2);
  EXPECT_NEAR(disturbance_rate_bound(d, 0.2, 40.0), expected, 1e-6);
  EXPECT_NEAR(disturbance_magnitude_bound(d, 0.2, 40.0), 0.1, 1e-4);
}

}  // namespace
}  // namespace afmpc

namespace afmpc {
namespace {

TEST(Certificate, CoversTheNpSetOfARegisteredRule) {
  // do-afmpc-plus (scenarios/e2_tracking.yaml): the scheduled rule within [3, 10], with the observer.
  CertificateProblem p;
  p.label = "do-afmpc-plus";
  p.mpc.horizon.rule = "scheduled";
  p.mpc.horizon.initial = 3;
  p.mpc.horizon.minimum = 3;
  p.mpc.horizon.maximum = 10;
  p.mpc.horizon.set_parameter("calm_horizon", 3);
  p.mpc.horizon.set_parameter("transient_horizon", 10);
  p.mpc.observer = ObserverConfig{};
  const StabilityCertificate c = certify(p, CertificateOptions{});
  EXPECT_EQ(c.horizons, (std::vector<int>{3, 4, 5, 6, 7, 8, 9, 10}));
  EXPECT_EQ(c.nominal.vertices.size(), 8u * 9u);  // every Np of the set at each of the 9 rules
  EXPECT_TRUE(c.certified());
}

}  // namespace
}  // namespace afmpc
