#pragma once
/// The discrete disturbance observer of paper §2 and its compensation gain K_d.
#include <Eigen/Core>
#include <optional>

#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/observer/observer_config.hpp"
#include "afmpc/observer/observer_law.hpp"

namespace afmpc {

using ObserverGain = Eigen::Matrix<Real, kInputDim, kStateDim>;  ///< K, 3 x 6

/// K = (I - Lambda) G^+ with G^+ = (G'G)^{-1} G' (G full column rank, 6 x 3). Paper §2.
/// Returns false (k NaN-filled) when G'G is not numerically positive definite or not finite.
bool observer_gain(const Input& lambda, const InputMatrix& g, ObserverGain& k) noexcept;

/// Estimates the lumped matched disturbance d of x_{k+1} = A x_k + B u_k + R + G d_k, G = B,
/// with the blended model (A_k, B_k, R_k) of each step (paper §2; docs/experiments.md conventions):
///  - estimate(x_k, model_k) is called before the QP of step k and returns d̂_k [N m];
///  - record_applied_input(u_k) is called after it with the saturated command actually applied.
/// The first estimate() after construction or reset() initialises z_0 = K_0 x_0, so d̂_0 = 0.
/// Before it there is no estimate: current() is empty (never a plausible zero).
/// Error law with plant = model and constant Lambda: d̂_{k+1} = Lambda d̂_k + (I - Lambda) d_k
/// (exact for ObserverForm::increment; for literal only while G_k stays constant).
/// All calls are noexcept and allocation-free. The law "paper" of the observer registry.
class DisturbanceObserver final : public ObserverLaw {
 public:
  explicit DisturbanceObserver(const ObserverConfig& config);  ///< validates (throws ParameterError)

  /// d̂_k from x_k and the model of step k. Returns nullopt and changes nothing when x or the
  /// model is not finite, or G = B is rank-deficient. If the previous estimate() was not followed
  /// by record_applied_input() (a skipped step), the observer re-initialises (d̂_k = 0).
  std::optional<Input> estimate(const State& x, const DiscreteAffineModel& model) noexcept override;

  /// u_k actually applied (saturated) [N m], after estimate() of the same step. Returns false and
  /// ignores u when there is no pending estimate or u is not finite (the next estimate()
  /// then re-initialises).
  bool record_applied_input(const Input& u_applied) noexcept override;

  /// Back to "not initialised".
  void reset() noexcept override;

  [[nodiscard]] bool initialised() const noexcept { return initialised_; }
  /// d̂ of the last estimate(), or nullopt before the first one.
  [[nodiscard]] std::optional<Input> current() const noexcept override {
    return initialised_ ? std::optional<Input>(d_hat_) : std::nullopt;
  }
  /// The gain K of the last estimate() (NaN before the first).
  [[nodiscard]] const ObserverGain& gain() const noexcept { return k_; }
  [[nodiscard]] const ObserverConfig& config() const noexcept { return config_; }

 private:
  void initialise(const State& x) noexcept;

  ObserverConfig config_;
  bool initialised_ = false;
  bool pending_ = false;  // estimate() done, waiting for record_applied_input()
  Input d_hat_ = Input::Zero();
  Input z_ = Input::Zero();                       // literal form
  ObserverGain k_ = ObserverGain::Constant(NAN);  // K of the current step
  // The current step's data, kept for the transition to the next step.
  State x_ = State::Zero();
  DiscreteAffineModel model_;
  Input u_ = Input::Zero();
  bool have_transition_ = false;  // x_, model_, u_ describe step k-1 -> k
};

/// Steady-state compensation gain K_d (paper §2, read as the standard condition; derivation in
/// docs/fuzzy-observer-notes.md): for x_{k+1} = A x + B (u_c + K_d d) + G d with a stabilising
/// feedback u_c = F x, the steady-state output C x_ss = C Phi (B K_d + G) d, Phi = (I - A - B F)^{-1},
/// vanishes for every constant d when C Phi B K_d = -C Phi G, i.e. K_d = -(C Phi B)^+ (C Phi G).
/// For a matched disturbance G = B this is K_d = -I whatever F. Throws std::invalid_argument when
/// I - A - B F or C Phi B is singular (rcond < 1e-12). Design-time.
Eigen::Matrix3<Real> compensation_gain(const DiscreteAffineModel& model, const InputMatrix& g,
                                       const Eigen::Matrix<Real, kInputDim, kStateDim>& feedback);

}  // namespace afmpc
