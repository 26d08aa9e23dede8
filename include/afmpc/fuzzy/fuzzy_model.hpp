#pragma once
/// The Takagi-Sugeno fuzzy attitude model of paper §3: local affine models at operating points
/// of (phi, theta), blended with normalised Gaussian memberships.
#include <span>
#include <vector>

#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/fuzzy/fuzzy_config.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// Largest number of rules a FuzzyModelConfig admits (7 x 7 grid).
inline constexpr int kMaxFuzzyRules = 49;

/// One rule's premise: the operating point (phi_i, theta_i) [rad].
struct OperatingPoint {
  Real phi_rad = 0.0;
  Real theta_rad = 0.0;
};

/// One rule as plain data: its operating point and its local model's A (6 x 6), B (6 x 3) and
/// R (6), column-major as Eigen stores them. A table of these can be a constant in read-only
/// memory (a firmware's design data, docs/embedded.md), which FuzzyModel::referencing() reads in
/// place.
struct FuzzyRuleData {
  Real phi_rad, theta_rad;
  Real a[kStateDim * kStateDim];
  Real b[kStateDim * kInputDim];
  Real r[kStateDim];
};

/// T-S model x_{k+1} = sum_i mu_i(z_k) (A_i x_k + B_i u_k + R_i), z = (phi, theta) (paper §3).
///
/// Rule i linearises the nonlinear dynamics of paper §1 at x0 = [phi_i, 0, theta_i, 0, 0, 0],
/// u0 = 0 (AffineModel, with R̄_i = f(x0, u0) - A x0 - B u0) and discretises it with the
/// configured method. Rules are ordered phi-major: i = i_phi * n_theta + i_theta.
///
/// Memberships (normalised products of 1-D Gaussians):
///   w_i(z) = exp(-((phi - phi_i)^2 + (theta - theta_i)^2) / (2 sigma^2)),  mu_i = w_i / sum_j w_j,
/// evaluated as exp(e_i - max_j e_j) so that a state far outside the grid gives the nearest rule(s)
/// weight instead of 0/0. A single-rule model (the hover model of plain MPC) has mu_1 = 1.
///
/// Construction validates and precomputes every local discrete model (allocates); the hot calls
/// memberships() and blend() are const, noexcept and allocation-free.
class FuzzyModel {
 public:
  /// Throws ParameterError: params.validate(), config.validate() (fields unprefixed, as in the
  /// config) and "ts" unless ts > 0 and finite.
  FuzzyModel(const QuadrotorParams& nominal, Real ts_s, const FuzzyModelConfig& config);

  /// The single-rule hover model (phi = theta = 0) of plain MPC, through the same type.
  static FuzzyModel hover(const QuadrotorParams& nominal, Real ts_s, Discretisation method);

  /// A model of rules computed elsewhere (the design data of a firmware, computed on the host:
  /// docs/embedded.md "Design data"), read in place: `rules` must outlive the model and its
  /// copies (a table of static storage). `method` is what the rules were discretised with
  /// (reported only). Throws ParameterError: "rules" unless 1 .. kMaxFuzzyRules rules;
  /// "sigma_rad" and "ts" unless > 0 and finite.
  static FuzzyModel referencing(std::span<const FuzzyRuleData> rules, Real ts_s, Real sigma_rad,
                                Discretisation method);

  [[nodiscard]] int rule_count() const noexcept { return static_cast<int>(rules().size()); }
  /// Rule `rule`'s operating point and local model (copies). Throws std::out_of_range unless
  /// 0 <= rule < rule_count().
  [[nodiscard]] OperatingPoint operating_point(int rule) const;
  [[nodiscard]] DiscreteAffineModel local_model(int rule) const;
  [[nodiscard]] Real sample_time_s() const noexcept { return ts_s_; }
  [[nodiscard]] Real sigma_rad() const noexcept { return sigma_rad_; }
  [[nodiscard]] Discretisation discretisation() const noexcept { return method_; }

  /// mu_i(phi, theta) for i = 0 .. rule_count()-1, written to out[0 .. min(out.size(), rules)-1].
  /// Returns false (and writes NaN) when phi or theta is not finite or so large that every
  /// squared distance overflows; true otherwise, then every mu_i >= 0, sum mu_i = 1 (to rounding).
  bool memberships(Real phi_rad, Real theta_rad, std::span<Real> out) const noexcept;

  /// The blended model at the premise of x: out = sum_i mu_i (A_i, B_i, R_i); the memberships are
  /// also written to memberships_out (its first min(size, rule_count()) entries; may be empty).
  /// Returns false when the premise is not usable (see memberships()); out is then NaN-filled.
  bool blend(const State& x, DiscreteAffineModel& out, std::span<Real> memberships_out = {}) const noexcept;

 private:
  FuzzyModel() = default;
  /// The rules: referenced_ when set (referencing()), else owned_.
  [[nodiscard]] std::span<const FuzzyRuleData> rules() const noexcept {
    return referenced_.empty() ? std::span<const FuzzyRuleData>(owned_) : referenced_;
  }

  std::vector<FuzzyRuleData> owned_;
  std::span<const FuzzyRuleData> referenced_;
  Real ts_s_ = 0.0;
  Real sigma_rad_ = 1.0;
  Discretisation method_ = Discretisation::zoh;
};

}  // namespace afmpc
