#pragma once
/// The stability certificate of an MPC-family controller: paper §4's Lyapunov analysis evaluated
/// on the real gains, plus common-Lyapunov LMIs for switching horizons and the T-S blend
/// (docs/stability.md explains every quantity and what is not covered).
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "afmpc/analysis/common_lyapunov.hpp"
#include "afmpc/fuzzy/actuator_lag.hpp"
#include "afmpc/fuzzy/fuzzy_model.hpp"
#include "afmpc/model/quadrotor_params.hpp"
#include "afmpc/model/types.hpp"
#include "afmpc/mpc/mpc_config.hpp"
#include "afmpc/mpc/unconstrained_feedback.hpp"
#include "afmpc/observer/disturbance_observer.hpp"
#include "afmpc/sim/signal.hpp"

namespace afmpc {

/// What is certified: one MPC controller designed on `nominal`, optionally checked on `plant`.
struct CertificateProblem {
  std::string label;           ///< the controller's label (for reports)
  QuadrotorParams nominal;     ///< the controller's model parameters
  QuadrotorParams plant;       ///< the "true" plant; robustness loops are built when it differs
  double sample_time_s = 0.2;  ///< ts [s]
  MpcConfig mpc;
  /// The true plant's motor lags T_m [s] (a flight vehicle's rotor spin-up / spin-down time
  /// constants, each > 0): each gives loops of `plant` with the torque lag tau' = (u - tau) / T_m
  /// ("Multi-rate and move weights", motor lag). Empty: torques act at once (paper §1 plant).
  std::vector<double> motor_time_constants_s = {};
};

struct CertificateOptions {
  double q_weight = 1.0;           ///< Q = q_weight I of the Lyapunov equation, > 0
  double disturbance_rate = 0.0;   ///< d̄ >= ||d_{k+1} - d_k|| [N m per sample], observer case
  double disturbance_bound = 0.0;  ///< >= ||d_k|| [N m], controllers without observer
  int blend_samples_per_axis = 9;  ///< grid of the sampled blend check, >= 2
  CommonLyapunovOptions lmi;
  /// Throws std::invalid_argument naming the option ("--q-weight", "--disturbance-rate", ...).
  void validate() const;
};

/// Paper §4 for one frozen closed loop (rule i, horizon Np) z_{k+1} = M z_k + E e_k, with the
/// estimation error entering through B (matched reading, see docs/stability.md). Without a move
/// weight z = x, M = A_i + B_i K_x, E = B_i (6 states); with one ("Multi-rate and move weights")
/// z = [x; u_prev], M = [A_i + B_i K_x, B_i K_u; K_x, K_u], E = [B_i; 0] (9 states). A_i, B_i are
/// the rule's model at ts; K_x, K_u the first move of the MPC condensed on the model at Tp.
struct VertexCertificate {
  int rule = 0;
  OperatingPoint point;
  int prediction_horizon = 0;
  FeedbackGain k = FeedbackGain::Zero();                     ///< K_x
  PreviousInputGain k_previous = PreviousInputGain::Zero();  ///< K_u (0 without a move weight)
  Eigen::MatrixXd closed_loop;                               ///< M: 6 x 6, 9 x 9, 9 .. 15 (motor lag)
  double spectral_radius = 0.0;                              ///< rho(M), < 1 required
  bool lyapunov_solved = false;                              ///< P exists, P > 0 and residual < 1e-10
  Eigen::MatrixXd p;                                         ///< P of M'PM - P = -Q (empty when not solved)
  double p_min_eigenvalue = 0.0, p_max_eigenvalue = 0.0;
  double lyapunov_residual = 0.0;
  double eta = 0.0;                      ///< Young's parameter, eta = 2 / lambda_min(Q)
  double cross_norm = 0.0;               ///< ||M' P E||_2
  double error_norm = 0.0;               ///< ||E' P E||_2
  double gamma_min = 0.0;                ///< (eta ||M'PE||^2 + ||E'PE||) / (1 - rho_obs^2) (observer case)
  double gamma = 0.0;                    ///< the gamma used (> gamma_min, chosen for the smallest bound)
  double gamma_min_paper_literal = 0.0;  ///< the same with E = B K, as printed in the paper
  /// bound on lim sup ||z_k|| >= lim sup ||x_k|| [rad, rad/s (, N m)] for the configured d̄ / d_max
  double ultimate_bound = 0.0;
  bool certified = false;
};

/// The sampled check of the blended controller x+ = A(mu) x + B(mu) K(mu) x, where K(mu) is the
/// MPC gain of the blended model (not the PDC sum of K_j), against the LMI's P.
struct BlendCheck {
  int samples = 0;                       ///< premise points x Np values checked
  double max_decrease_eigenvalue = 0.0;  ///< max lambda_max(M(mu)' P M(mu) - P), < 0 required
  double max_spectral_radius = 0.0;      ///< max rho(M(mu))
  double max_gain_mismatch = 0.0;        ///< max ||K(mu) - sum_j mu_j K_j||_2 (PDC mismatch)
  bool holds = false;
};

/// All checks of one set of closed loops (nominal model, or the true plant with nominal gains).
struct LoopCertificate {
  std::string name;  ///< "nominal" or "true plant"
  std::vector<VertexCertificate> vertices;
  double observer_contraction = 0.0;  ///< rho of this loop's estimation error (0 without observer)
  CommonLyapunovResult common;        ///< one P for every vertex (switching Np and rules)
  bool has_pairwise = false;          ///< fuzzy models only
  CommonLyapunovResult pairwise;      ///< Tanaka-Ikeda-Wang relaxed condition, every Np
  bool has_blend = false;
  BlendCheck blend;
  /// The motor-lag loops: the observer error is a state of z and the bound is for the disturbance
  /// increment ||d_{k+1} - d_k|| <= d_rate (with an observer) or ||d|| (without one).
  bool motor_lag = false;
};

/// One statement of the report and whether it holds.
struct Claim {
  std::string name;
  bool holds = false;
  std::string detail;
};

struct StabilityCertificate {
  std::string label;
  bool fuzzy = false;
  bool has_observer = false;
  std::vector<int> horizons;          ///< the Np values covered (in prediction steps Tp)
  int prediction_step_samples = 1;    ///< m of Tp = m ts
  bool previous_input_state = false;  ///< z = [x; u_prev]: a move weight makes u_prev a state
  double q_weight = 1.0;
  double disturbance_rate = 0.0;
  double disturbance_bound = 0.0;
  /// Observer error e_{k+1} = Lambda e_k + Delta d_k: rho = max |lambda_i|; the paper's form
  /// rho = |1 - alpha C B| read as ||I - K_obs G||_2 with K_obs = (I - Lambda) G^+ (max over rules).
  double observer_rho = 0.0;
  double observer_rho_paper = 0.0;
  LoopCertificate nominal;
  /// The true-plant loops (exact ZOH of `plant`, nominal gains) are evaluated when the plant's
  /// parameters differ from the nominal ones or the controller's model is not ZOH (Euler variant).
  bool has_true_plant = false;
  LoopCertificate true_plant;
  /// The loops of the true plant with its motor lag (CertificateProblem::motor_time_constants_s).
  bool has_motor_lag = false;
  LoopCertificate motor_lag;
  std::vector<Claim> claims;
  std::vector<std::string> not_covered;
  [[nodiscard]] bool certified() const;  ///< every claim holds
  /// The largest ultimate bound on lim sup ||x_k|| [rad, rad/s] over the certified vertices of every
  /// loop checked: 0 without disturbance (asymptotic stability), > 0 input-to-state stability.
  [[nodiscard]] double ultimate_bound() const;
  /// certified() with ultimate_bound() >= kVacuousBound: stability holds, the bound says nothing.
  [[nodiscard]] bool vacuous() const;
};

/// An ultimate bound b on ||x|| (x = [phi, p, theta, q, psi, r]) is vacuous when b >= pi/2: the
/// ball ||x|| <= b then contains theta = ±pi/2, where the Euler-angle model (and so every model
/// the certificate is about) is singular, so the bound excludes no attitude the model describes.
inline constexpr double kVacuousBound = std::numbers::pi / 2.0;

/// The headline of a certificate: "NOT CERTIFIED ...", or "CERTIFIED: " and what is certified —
/// asymptotic stability (bound 0) or input-to-state stability with its ultimate bound, flagged
/// "(VACUOUS: ...)" when vacuous().
std::string certificate_headline(const StabilityCertificate& certificate);

/// A value judged against 1 (a spectral radius, an observer contraction) for reports: 4
/// significant digits, and more near 1, enough for 3 significant digits of |1 - v| (0.3252,
/// 0.9405, 0.99999634); never "1" for a value that is not exactly 1.
std::string format_near_one(double v);

/// Paper §4 for one closed loop M = a + b k with the error entering through b (matched reading):
/// rho(M), P of M'PM - P = -Q, eta = 2 / q, gamma_min, gamma and the ultimate bound on ||x||
/// (observer_rho: the observer's contraction; nullopt: no observer, the error is d itself,
/// bounded by options.disturbance_bound). rule, point and prediction_horizon are left 0.
VertexCertificate certify_vertex(const StateMatrix& a, const InputMatrix& b, const FeedbackGain& k,
                                 const CertificateOptions& options, std::optional<double> observer_rho);

/// The same for any loop z+ = M z + E e (M n x n, E n x k): `e_literal` (n x k') is the paper's
/// literal error input (B K, n x 6, for z = x; [B K_x; K_x] for z = [x; u_prev]), used for
/// gamma_min_paper_literal only. k and k_previous are left 0. Throws std::invalid_argument when
/// the shapes disagree.
VertexCertificate certify_loop_vertex(const Eigen::MatrixXd& m, const Eigen::MatrixXd& e,
                                      const Eigen::MatrixXd& e_literal, const CertificateOptions& options,
                                      std::optional<double> observer_rho);

/// The loop matrix of one rule and gain at ts (see VertexCertificate): A + B K_x when
/// `previous_input_state` is false, else [A + B K_x, B K_u; K_x, K_u].
Eigen::MatrixXd certificate_loop_matrix(const StateMatrix& a, const InputMatrix& b, const MoveFeedback& k,
                                        bool previous_input_state);

/// The observer in a motor-lag loop: its lambda, gain K = (I - Lambda) G^+ and model (A_n, B_n) at ts.
struct LagLoopObserver {
  Input lambda = Input::Zero();
  ObserverGain gain = ObserverGain::Zero();
  StateMatrix a = StateMatrix::Zero();
  InputMatrix b = InputMatrix::Zero();
};

/// One motor-lag loop z+ = M z + E w at ts (docs/stability.md "Motor lag of the true plant").
struct LagLoop {
  Eigen::MatrixXd m;  ///< n x n
  Eigen::MatrixXd e;  ///< n x 3
};

/// The loop of the true plant x+ = A x + B_tau tau + (B - B_tau) u + B d, tau+ = a tau + (1 - a) u
/// (`lag` over ts) under u = u_c + K_d d̂, K_d = -I, u_c = K_x x + K_u u_prev, u_prev = u_c. With the
/// observer (increment form, d̂+ = Lambda d̂ + K (x+ - A_n x - B_n u)) the state is
/// z = [x; tau + d; u_prev; d - d̂] and w = d_{k+1} - d_k enters through E = [0; I; 0; I]: a constant
/// d is exactly cancelled. Without it z = [x; tau; u_prev], u = u_c, w = d, E = [B; 0; 0]. u_prev is
/// left out (K_u = 0) unless `previous_input_state`.
LagLoop motor_lag_loop(const StateMatrix& a, const InputMatrix& b, const ActuatorLagTerms& lag,
                       const MoveFeedback& k, bool previous_input_state, const LagLoopObserver* observer);

/// Evaluates the certificate (design-time; allocates; SDPA solves).
/// Throws ParameterError for an invalid problem, std::invalid_argument for invalid options.
StabilityCertificate certify(const CertificateProblem& problem, const CertificateOptions& options);

/// max over sampled t in [0, duration] (step ts / 20) of ||d(t + ts) - d(t)||_2 [N m]:
/// the default d̄ of the certificate for a scenario's disturbance signal.
double disturbance_rate_bound(const VectorSignal& disturbance, double ts_s, double duration_s);
/// max over the same samples of ||d(t)||_2 [N m].
double disturbance_magnitude_bound(const VectorSignal& disturbance, double ts_s, double duration_s);

}  // namespace afmpc
