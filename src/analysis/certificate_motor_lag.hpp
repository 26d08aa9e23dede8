#pragma once
// Internal to analysis: the motor-lag loops of certify() (certificate_motor_lag.cpp).
#include <optional>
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

}  // namespace afmpc::detail
