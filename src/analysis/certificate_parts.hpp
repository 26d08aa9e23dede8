#pragma once
// Internal to analysis: the parts of certify() in other files: the motor-lag loops
// (certificate_motor_lag.cpp), the claims and the "not covered" list (certificate_claims.cpp).
#include <optional>
#include <string>
#include <vector>

#include "afmpc/analysis/certificate.hpp"

namespace afmpc::detail {

/// What the motor-lag loops take from certify(): the controller's model at ts (rules, observer
/// model), its gains per horizon and rule, and the observer's lambda (nullopt: none).
struct LagLoopDesign {
  const FuzzyModel* model;
  const std::vector<int>* horizons;
  const std::vector<std::vector<MoveFeedback>>* gains;  ///< [h][i]
  bool previous_input_state = false;
  std::optional<Input> lambda;
};

/// Every vertex (T_m, Np, rule) of problem.motor_time_constants_s, their common Lyapunov function
/// and, for a T-S model, the pairwise condition (per T_m and Np). Throws ParameterError for a T_m
/// outside (0, 10] s.
LoopCertificate motor_lag_loops(const CertificateProblem& problem, const LagLoopDesign& design,
                                const CertificateOptions& options);

/// The claims of one loop: Schur stability, the observer's contraction (not for the motor-lag
/// loops, whose state holds the error), the per-vertex bound, the common P, the pairwise condition
/// and the sampled blend when evaluated. `observer`: the controller has one.
void add_loop_claims(StabilityCertificate& c, const LoopCertificate& loop, bool observer);

/// A failing claim when `law` is not one the certificate analyses (ObserverLawDefinition::certifiable).
void add_observer_law_claim(StabilityCertificate& c, const std::string& law);

/// The "not covered" list of c (after every loop and claim): the fixed items, the configuration's
/// (integrated compensation, literal observer, a bound beyond the model's range, multi-rate, move
/// weight, motor lag: `lag_analysed` false when the plant's lag was not analysed), the true plant's.
void add_not_covered(StabilityCertificate& c, const CertificateProblem& problem, const MpcConfig& mpc,
                     const FuzzyModel& model, bool lag_analysed);

}  // namespace afmpc::detail
