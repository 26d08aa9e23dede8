#include "afmpc/analysis/certificate.hpp"

#include <fmt/format.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <tuple>

#include "afmpc/analysis/lyapunov.hpp"
#include "afmpc/fuzzy/discrete_affine_model.hpp"
#include "afmpc/model/dynamics.hpp"
#include "afmpc/mpc/condenser.hpp"
#include "afmpc/mpc/horizon_registry.hpp"
#include "afmpc/mpc/mpc_timing.hpp"
#include "afmpc/observer/disturbance_observer.hpp"
#include "afmpc/observer/observer_registry.hpp"
#include "certificate_motor_lag.hpp"

namespace afmpc {
namespace {

double norm2(const Eigen::MatrixXd& m) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  return svd.singularValues()(0);
}

bool same_params(const QuadrotorParams& a, const QuadrotorParams& b) {
  auto tie = [](const QuadrotorParams& p) {
    return std::tie(p.mass_kg, p.arm_length_m, p.thrust_coefficient, p.drag_coefficient, p.inertia_xx,
                    p.inertia_yy, p.inertia_zz, p.omega_min, p.omega_max, p.gravity);
  };
  return tie(a) == tie(b);
}

/// Every Np the configuration's policy can return: [minimum(), capacity()] (HorizonPolicy), in
/// prediction steps Tp = m ts.
std::vector<int> horizons_of(const HorizonConfig& h, double sample_time_s, int step_samples) {
  const std::unique_ptr<HorizonPolicy> policy =
      make_horizon_policy(h, HorizonTiming{sample_time_s, step_samples});
  std::vector<int> out;
  for (int np = policy->minimum(); np <= policy->capacity(); ++np) out.push_back(np);
  return out;
}

/// One plant's linear parts for rule i at ts: A, B.
struct LinearPart {
  StateMatrix a;
  InputMatrix b;
};

State operating_state(const OperatingPoint& p) {
  State x = State::Zero();
  x(state_index::kPhi) = p.phi_rad;
  x(state_index::kTheta) = p.theta_rad;
  return x;
}

/// The error input E = [B; 0] and the paper's literal one [B K_x; K_x] of the loop z = [x; u_prev].
Eigen::MatrixXd augmented_error(const InputMatrix& b, const FeedbackGain* k) {
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(kStateDim + kInputDim, kInputDim);
  if (k == nullptr) {
    e.topRows<kStateDim>() = b;
  } else {
    e.topRows<kStateDim>() = b * *k;
    e.bottomRows<kInputDim>() = *k;
  }
  return e;
}

/// Paper §4 for v's gains on `plant`: the 6-state loop z = x, or z = [x; u_prev] with a move weight.
void evaluate_vertex(VertexCertificate& v, const LinearPart& plant, const CertificateOptions& o,
                     bool observer, double rho_obs, bool previous_input_state) {
  const std::optional<double> rho = observer ? std::optional<double>(rho_obs) : std::nullopt;
  VertexCertificate out;
  if (previous_input_state) {
    out = certify_loop_vertex(certificate_loop_matrix(plant.a, plant.b, {v.k, v.k_previous}, true),
                              augmented_error(plant.b, nullptr), augmented_error(plant.b, &v.k), o, rho);
    out.k = v.k;
    out.k_previous = v.k_previous;
  } else {
    out = certify_vertex(plant.a, plant.b, v.k, o, rho);
  }
  out.rule = v.rule;
  out.point = v.point;
  out.prediction_horizon = v.prediction_horizon;
  v = std::move(out);
}

struct Design {
  const FuzzyModel* model;  ///< the prediction model, on Tp = m ts (its rules are those at ts)
  Condenser* condenser;
  const std::vector<int>* horizons;
  int step_samples = 1;               ///< m
  bool previous_input_state = false;  ///< z = [x; u_prev] (a move weight)
  /// gains[h][i]: K_x, K_u of rule i at horizons[h].
  std::vector<std::vector<MoveFeedback>> gains;
};

/// The sampled blended law at one premise point and every Np (see BlendCheck).
void check_blend_point(BlendCheck& b, const Design& design, const std::vector<LinearPart>& parts,
                       const OperatingPoint& op, const Eigen::MatrixXd& p) {
  const int rules = design.model->rule_count();
  const std::vector<int>& horizons = *design.horizons;
  std::vector<double> mu(static_cast<std::size_t>(rules));
  DiscreteAffineModel blended;
  design.model->blend(operating_state(op), blended, mu);
  LinearPart plant{StateMatrix::Zero(), InputMatrix::Zero()};
  for (int i = 0; i < rules; ++i) {
    plant.a += mu[static_cast<std::size_t>(i)] * parts[static_cast<std::size_t>(i)].a;
    plant.b += mu[static_cast<std::size_t>(i)] * parts[static_cast<std::size_t>(i)].b;
  }
  for (std::size_t h = 0; h < horizons.size(); ++h) {
    const MoveFeedback k =
        unconstrained_move_feedback(*design.condenser, blended, horizons[h], design.step_samples);
    MoveFeedback pdc;
    for (int j = 0; j < rules; ++j) {
      pdc.state += mu[static_cast<std::size_t>(j)] * design.gains[h][static_cast<std::size_t>(j)].state;
      pdc.previous += mu[static_cast<std::size_t>(j)] * design.gains[h][static_cast<std::size_t>(j)].previous;
    }
    if (design.previous_input_state) {
      const Eigen::MatrixXd m = certificate_loop_matrix(plant.a, plant.b, k, true);
      Eigen::MatrixXd mismatch(kInputDim, kStateDim + kInputDim);
      mismatch << k.state - pdc.state, k.previous - pdc.previous;
      b.max_gain_mismatch = std::max(b.max_gain_mismatch, norm2(mismatch));
      b.max_spectral_radius = std::max(b.max_spectral_radius, spectral_radius(m));
      b.max_decrease_eigenvalue =
          std::max(b.max_decrease_eigenvalue, max_symmetric_eigenvalue(m.transpose() * p * m - p));
    } else {
      const StateMatrix m = plant.a + plant.b * k.state;
      b.max_gain_mismatch = std::max(b.max_gain_mismatch, norm2(k.state - pdc.state));
      b.max_spectral_radius = std::max(b.max_spectral_radius, spectral_radius(m));
      b.max_decrease_eigenvalue =
          std::max(b.max_decrease_eigenvalue, max_symmetric_eigenvalue(m.transpose() * p * m - p));
    }
    ++b.samples;
  }
}

LoopCertificate evaluate_loop(const std::string& name, const Design& design,
                              const std::vector<LinearPart>& parts, const CertificateOptions& o,
                              bool observer, double rho_obs, bool fuzzy) {
  LoopCertificate loop;
  loop.name = name;
  loop.observer_contraction = observer ? rho_obs : 0.0;
  const int rules = design.model->rule_count();
  const std::vector<int>& horizons = *design.horizons;
  std::vector<Eigen::MatrixXd> all;
  for (std::size_t h = 0; h < horizons.size(); ++h) {
    for (int i = 0; i < rules; ++i) {
      VertexCertificate v;
      v.rule = i;
      v.point = design.model->operating_point(i);
      v.prediction_horizon = horizons[h];
      v.k = design.gains[h][static_cast<std::size_t>(i)].state;
      v.k_previous = design.gains[h][static_cast<std::size_t>(i)].previous;
      evaluate_vertex(v, parts[static_cast<std::size_t>(i)], o, observer, rho_obs,
                      design.previous_input_state);
      all.emplace_back(v.closed_loop);
      loop.vertices.push_back(std::move(v));
    }
  }
  loop.common = common_lyapunov(all, o.lmi);
  if (fuzzy && rules > 1) {
    loop.has_pairwise = true;
    std::vector<Eigen::MatrixXd> pairs;
    for (std::size_t h = 0; h < horizons.size(); ++h) {
      std::vector<std::vector<Eigen::MatrixXd>> g(static_cast<std::size_t>(rules));
      for (int i = 0; i < rules; ++i)
        for (int j = 0; j < rules; ++j)
          g[static_cast<std::size_t>(i)].emplace_back(certificate_loop_matrix(
              parts[static_cast<std::size_t>(i)].a, parts[static_cast<std::size_t>(i)].b,
              design.gains[h][static_cast<std::size_t>(j)], design.previous_input_state));
      for (Eigen::MatrixXd& m : pairwise_vertices(g)) pairs.push_back(std::move(m));
    }
    loop.pairwise = common_lyapunov(pairs, o.lmi);

    // Sampled blend: premise grid over the operating-point range, the controller's own K(mu).
    loop.has_blend = true;
    const Eigen::MatrixXd& p = loop.pairwise.feasible() ? loop.pairwise.p : loop.common.p;
    double phi_lo = 0, phi_hi = 0, th_lo = 0, th_hi = 0;
    for (int i = 0; i < rules; ++i) {
      const OperatingPoint& op = design.model->operating_point(i);
      phi_lo = std::min(phi_lo, op.phi_rad);
      phi_hi = std::max(phi_hi, op.phi_rad);
      th_lo = std::min(th_lo, op.theta_rad);
      th_hi = std::max(th_hi, op.theta_rad);
    }
    BlendCheck& b = loop.blend;
    b.max_decrease_eigenvalue = -std::numeric_limits<double>::infinity();
    const int n = o.blend_samples_per_axis;
    for (int ia = 0; ia < n; ++ia)
      for (int ib = 0; ib < n; ++ib)
        check_blend_point(
            b, design, parts,
            OperatingPoint{phi_lo + (phi_hi - phi_lo) * ia / (n - 1), th_lo + (th_hi - th_lo) * ib / (n - 1)},
            p);
    b.holds = (loop.pairwise.feasible() || loop.common.feasible()) && b.max_decrease_eigenvalue < 0.0;
  }
  return loop;
}

std::string fmt_g(double v) { return fmt::format("{:.4g}", v); }

void add_loop_claims(StabilityCertificate& c, const LoopCertificate& loop, bool observer) {
  const std::string on = " [" + loop.name + "]";
  double worst_rho = 0.0, worst_bound = 0.0, worst_gamma = 0.0;
  int stable = 0, certified = 0;
  for (const VertexCertificate& v : loop.vertices) {
    worst_rho = std::max(worst_rho, v.spectral_radius);
    if (v.spectral_radius < 1.0) ++stable;
    if (v.certified) {
      ++certified;
      worst_bound = std::max(worst_bound, v.ultimate_bound);
      worst_gamma = std::max(worst_gamma, v.gamma_min);
    }
  }
  const int n = static_cast<int>(loop.vertices.size());
  c.claims.push_back(
      {"every frozen closed loop A_i + B_i K is Schur stable" + on, stable == n,
       fmt::format("{}/{} vertices, max spectral radius {}", stable, n, format_near_one(worst_rho))});
  if (observer && !loop.motor_lag)
    c.claims.push_back({"observer error contracts (rho < 1)" + on, loop.observer_contraction < 1.0,
                        fmt::format("rho = {}", format_near_one(loop.observer_contraction))});
  std::string bound_detail = fmt::format("{}/{} vertices", certified, n);
  if (certified > 0 && loop.motor_lag)
    bound_detail += observer ? fmt::format(
                                   ", ultimate bound ||z|| <= {} for d_rate = {} (the observer error is a "
                                   "state of z = [x; tau + d; u_prev; d - d̂])",
                                   fmt_g(worst_bound), fmt_g(c.disturbance_rate))
                             : fmt::format(", ultimate bound ||z|| <= {} for ||d|| <= {}", fmt_g(worst_bound),
                                           fmt_g(c.disturbance_bound));
  else if (certified > 0)
    bound_detail += observer ? fmt::format(", max gamma_min {}, ultimate bound ||x|| <= {} for d_rate = {}",
                                           fmt_g(worst_gamma), fmt_g(worst_bound), fmt_g(c.disturbance_rate))
                             : fmt::format(", ultimate bound ||x|| <= {} for ||d|| <= {}", fmt_g(worst_bound),
                                           fmt_g(c.disturbance_bound));
  c.claims.push_back(
      {"paper §4 bound (P > 0, gamma, Delta V < 0 outside a bounded set) per frozen vertex" + on,
       certified == n, bound_detail});
  if (n > 1)
    c.claims.push_back(
        {"common quadratic Lyapunov function over all vertices (arbitrary switching of Np and rule)" + on,
         loop.common.feasible(),
         fmt::format("{}, margin {}, max eig(M'PM - P) {}", to_string(loop.common.status),
                     fmt_g(loop.common.margin), fmt_g(loop.common.max_decrease_eigenvalue))});
  if (loop.has_pairwise)
    c.claims.push_back(
        {"T-S pairwise condition (Tanaka-Ikeda-Wang 1998) for the PDC blend, every Np" + on,
         loop.pairwise.feasible(),
         fmt::format("{}, margin {}, max eig {}", to_string(loop.pairwise.status),
                     fmt_g(loop.pairwise.margin), fmt_g(loop.pairwise.max_decrease_eigenvalue))});
  if (loop.has_blend)
    c.claims.push_back(
        {"sampled blended MPC law K(mu) decreases the LMI's V (evidence, not proof)" + on, loop.blend.holds,
         fmt::format("{} samples, max eig(M'PM - P) {}, max rho {}, max ||K(mu) - sum mu_j K_j|| {}",
                     loop.blend.samples, fmt_g(loop.blend.max_decrease_eigenvalue),
                     format_near_one(loop.blend.max_spectral_radius), fmt_g(loop.blend.max_gain_mismatch))});
}

/// A law the observer analysis does not describe (ObserverLawDefinition::certifiable): the
/// bounds above are the paper observer's, so the certificate says the law is not covered.
void add_observer_law_claim(StabilityCertificate& c, const std::string& law) {
  const std::shared_ptr<const ObserverLawDefinition> definition = find_observer_law(law);
  if (definition && definition->certifiable) return;
  c.claims.push_back({"the observer law is one the certificate analyses", false,
                      "law '" + law +
                          "': the observer claims and bounds are those of the paper's law "
                          "(e_{k+1} = (I - K B) e_k); this law is not analysed"});
}

/// The loops' model of the controller's kind (T-S or hover) at a step of dt [s].
FuzzyModel model_at(const QuadrotorParams& nominal, double dt, const MpcConfig& mpc) {
  return mpc.model == PredictionModel::fuzzy ? FuzzyModel(nominal, dt, mpc.fuzzy)
                                             : FuzzyModel::hover(nominal, dt, mpc.fuzzy.discretisation);
}

/// What the loops of a multi-rate prediction or a move weight contain, and what they leave out.
void add_multi_rate_notes(StabilityCertificate& c) {
  if (c.prediction_step_samples > 1)
    c.not_covered.emplace_back(fmt::format(
        "multi-rate prediction (Tp = {} ts): nothing is left out; the gains are the QP's on the model "
        "at Tp and the loops are the model at ts under them (re-solved every ts, u held over one ts), so "
        "the prediction model's mismatch with the ts loop is part of the loops, not lumped into d",
        c.prediction_step_samples));
  if (c.previous_input_state)
    c.not_covered.emplace_back(
        "with the move weight the loops are z = [x; u_prev] (9 states) and the bound is on ||z|| >= ||x|| "
        "(rad, rad/s and N m mixed): conservative for x");
}

/// What the motor-lag loops leave out.
void add_motor_lag_notes(StabilityCertificate& c, const CertificateProblem& problem, bool analysed) {
  if (problem.motor_time_constants_s.empty()) return;
  if (!analysed) {
    c.not_covered.emplace_back(
        "the plant's motor lag with integrated compensation: the motor-lag loops are for u = u_c - d̂; not "
        "analysed");
    return;
  }
  std::string values;
  for (const double t : problem.motor_time_constants_s) values += (values.empty() ? "" : ", ") + fmt_g(t);
  c.not_covered.emplace_back(fmt::format(
      "the motor lag as one first-order torque lag of every rotor, at each T_m in {{{}}} s (linearised "
      "about hover, frozen per vertex; the common P covers switching between them): a command that spins "
      "some rotors up and others down mixes the lags, which is not modelled",
      values));
}

}  // namespace

bool StabilityCertificate::certified() const {
  return std::all_of(claims.begin(), claims.end(), [](const Claim& c) { return c.holds; });
}

StabilityCertificate certify(const CertificateProblem& problem, const CertificateOptions& options) {
  options.validate();
  problem.nominal.validate();
  problem.plant.validate();
  problem.mpc.validate();
  const MpcConfig mpc = resolve_timing(problem.mpc, problem.sample_time_s);  // unchanged without timing
  const int m = mpc.prediction_step_samples;
  StabilityCertificate c;
  c.label = problem.label;
  c.fuzzy = mpc.model == PredictionModel::fuzzy;
  c.has_observer = mpc.observer.has_value();
  c.horizons = horizons_of(mpc.horizon, problem.sample_time_s, m);
  c.prediction_step_samples = m;
  c.previous_input_state = (mpc.move_weight.array() > 0.0).any();
  c.q_weight = options.q_weight;
  c.disturbance_rate = options.disturbance_rate;
  c.disturbance_bound = options.disturbance_bound;

  // The loop's model at ts (the observer's and the plant's sample), and the QP's on Tp = m ts.
  const FuzzyModel model = model_at(problem.nominal, problem.sample_time_s, mpc);
  const std::optional<FuzzyModel> on_tp =
      m == 1 ? std::nullopt
             : std::optional<FuzzyModel>(model_at(problem.nominal, problem.sample_time_s * m, mpc));
  const FuzzyModel& prediction = on_tp ? *on_tp : model;
  Condenser condenser(CondenserConfig::from(resolve_weights(mpc, input_bounds(problem.nominal))));
  Design design{&prediction, &condenser, &c.horizons, m, c.previous_input_state, {}};
  for (const int np : c.horizons) {
    std::vector<MoveFeedback> row;
    row.reserve(static_cast<std::size_t>(prediction.rule_count()));
    for (int i = 0; i < prediction.rule_count(); ++i)
      row.push_back(unconstrained_move_feedback(condenser, prediction.local_model(i), np, m));
    design.gains.push_back(std::move(row));
  }
  std::vector<LinearPart> nominal_parts, true_parts;
  for (int i = 0; i < model.rule_count(); ++i) {
    nominal_parts.push_back({model.local_model(i).a, model.local_model(i).b});
    const DiscreteAffineModel t =
        discretise(linearise(problem.plant, operating_state(model.operating_point(i)), Input::Zero()),
                   problem.sample_time_s, Discretisation::zoh);
    true_parts.push_back({t.a, t.b});
  }
  // The real loop differs from the model when the parameters differ or the controller's model is
  // not the exact ZOH discretisation (Euler variant): then the true plant is checked too.
  c.has_true_plant =
      !same_params(problem.nominal, problem.plant) || model.discretisation() != Discretisation::zoh;

  double rho_true = 0.0;
  if (c.has_observer) {
    const Input& lambda = mpc.observer->lambda;
    c.observer_rho = lambda.cwiseAbs().maxCoeff();
    for (int i = 0; i < model.rule_count(); ++i) {
      ObserverGain k;
      if (!observer_gain(lambda, nominal_parts[static_cast<std::size_t>(i)].b, k)) {
        c.observer_rho_paper = std::numeric_limits<double>::infinity();
        rho_true = std::numeric_limits<double>::infinity();
        continue;
      }
      const Eigen::Matrix3d eye = Eigen::Matrix3d::Identity();
      c.observer_rho_paper =
          std::max(c.observer_rho_paper, norm2(eye - k * nominal_parts[static_cast<std::size_t>(i)].b));
      // True plant: the estimate inverts the nominal B, the error enters through the true B.
      rho_true = std::max(rho_true, spectral_radius(eye - k * true_parts[static_cast<std::size_t>(i)].b));
    }
  }
  c.nominal =
      evaluate_loop("nominal", design, nominal_parts, options, c.has_observer, c.observer_rho_paper, c.fuzzy);
  add_loop_claims(c, c.nominal, c.has_observer);
  if (c.has_true_plant) {
    c.true_plant =
        evaluate_loop("true plant", design, true_parts, options, c.has_observer, rho_true, c.fuzzy);
    add_loop_claims(c, c.true_plant, c.has_observer);
  }
  const bool lag_analysed =
      !c.has_observer || mpc.observer->compensation == Compensation::paper;  // u = u_c - d̂
  if (!problem.motor_time_constants_s.empty() && lag_analysed) {
    c.has_motor_lag = true;
    const std::optional<Input> lambda =
        c.has_observer ? std::optional<Input>(mpc.observer->lambda) : std::nullopt;
    c.motor_lag = detail::motor_lag_loops(
        problem, detail::LagLoopDesign{&model, &c.horizons, &design.gains, c.previous_input_state, lambda},
        options);
    add_loop_claims(c, c.motor_lag, c.has_observer);
  }
  if (c.has_observer) add_observer_law_claim(c, mpc.observer->law);
  if (mpc.actuator_time_constant_s > 0.0)
    c.claims.push_back({"the prediction model has no motor lag", false,
                        "actuator_time_constant_s > 0: the first move also depends on the controller's "
                        "torque state tau_k, which these loops do not contain; not analysed"});

  c.not_covered = {
      "active constraints: amplitude and rate limits (the certificate is for the unconstrained law; "
      "saturation makes the loop nonlinear)",
      "tracking: non-zero references and the affine terms R_i (the loops are regulation about each operating "
      "point, reference zero)",
      "the nonlinear plant beyond the T-S model: approximation error between and beyond the operating points",
      "time variation of the blend beyond the pairwise PDC condition: the real law K(mu) is only sampled",
  };
  if (c.has_observer && mpc.observer->compensation == Compensation::integrated)
    c.not_covered.emplace_back(
        "integrated compensation: the error is read as entering through B (u = u_c - d̂ of "
        "the paper's mode); with d̂ inside the prediction the unconstrained law's gain on d̂ is "
        "the QP's, not exactly -I");
  if (c.has_observer && mpc.observer->form == ObserverForm::literal && c.fuzzy)
    c.not_covered.emplace_back(
        "the literal observer form with a changing blended G: its error law has an extra "
        "(K_{k+1} - K_k) x term");
  double range = 0.0;
  for (int i = 0; i < model.rule_count(); ++i)
    range = std::max(
        {range, std::abs(model.operating_point(i).phi_rad), std::abs(model.operating_point(i).theta_rad)});
  const double worst = c.ultimate_bound();
  if (worst > std::max(range, 0.5))
    c.not_covered.emplace_back(fmt::format(
        "the ultimate bound ||x|| <= {} exceeds the model's range ({} rad): the paper's bound proves "
        "boundedness but is vacuous as a precision statement here",
        fmt_g(worst), fmt_g(std::max(range, 0.5))));
  add_multi_rate_notes(c);
  add_motor_lag_notes(c, problem, lag_analysed);
  if (c.has_true_plant)
    c.not_covered.emplace_back(
        "true plant (exact ZOH of the plant's parameters): the model mismatch terms (A_true - A) x + (B_true "
        "- B) u lumped into d "
        "are not bounded by the disturbance rate");
  return c;
}

double disturbance_rate_bound(const VectorSignal& disturbance, double ts_s, double duration_s) {
  double worst = 0.0;
  const double dt = ts_s / 20.0;
  for (double t = 0.0; t <= duration_s + 1e-12; t += dt)
    worst = std::max(worst, (disturbance.evaluate(t + ts_s) - disturbance.evaluate(t)).norm());
  return worst;
}

double disturbance_magnitude_bound(const VectorSignal& disturbance, double ts_s, double duration_s) {
  double worst = 0.0;
  const double dt = ts_s / 20.0;
  for (double t = 0.0; t <= duration_s + 1e-12; t += dt)
    worst = std::max(worst, disturbance.evaluate(t).norm());
  return worst;
}

}  // namespace afmpc
