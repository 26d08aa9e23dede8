#include "afmpc/analysis/certificate.hpp"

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
#include "certificate_parts.hpp"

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

/// The error input of the loop z = [x; u_prev]: E = [B; 0] (9 x 3), or the paper's literal one
/// [B K_x; K_x] (9 x 6, the error entering as a state error through the gain).
Eigen::MatrixXd augmented_error(const InputMatrix& b, const FeedbackGain* k) {
  if (k == nullptr) {
    Eigen::MatrixXd e = Eigen::MatrixXd::Zero(kStateDim + kInputDim, kInputDim);
    e.topRows<kStateDim>() = b;
    return e;
  }
  Eigen::MatrixXd e(kStateDim + kInputDim, kStateDim);
  e.topRows<kStateDim>() = b * *k;
  e.bottomRows<kInputDim>() = *k;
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

/// The loops' model of the controller's kind (T-S or hover) at a step of dt [s].
FuzzyModel model_at(const QuadrotorParams& nominal, double dt, const MpcConfig& mpc) {
  return mpc.model == PredictionModel::fuzzy ? FuzzyModel(nominal, dt, mpc.fuzzy)
                                             : FuzzyModel::hover(nominal, dt, mpc.fuzzy.discretisation);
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
  detail::add_loop_claims(c, c.nominal, c.has_observer);
  if (c.has_true_plant) {
    c.true_plant =
        evaluate_loop("true plant", design, true_parts, options, c.has_observer, rho_true, c.fuzzy);
    detail::add_loop_claims(c, c.true_plant, c.has_observer);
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
    detail::add_loop_claims(c, c.motor_lag, c.has_observer);
  }
  if (c.has_observer) detail::add_observer_law_claim(c, mpc.observer->law);
  if (mpc.actuator_time_constant_s > 0.0)
    c.claims.push_back({"the prediction model has no motor lag", false,
                        "actuator_time_constant_s > 0: the first move also depends on the controller's "
                        "torque state tau_k, which these loops do not contain; not analysed"});

  detail::add_not_covered(c, problem, mpc, model, lag_analysed);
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
