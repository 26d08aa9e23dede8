// The claims and the "not covered" list of a stability certificate (docs/stability.md "What it
// does not cover"), from the loops certify() evaluated.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include "afmpc/observer/observer_registry.hpp"
#include "certificate_parts.hpp"

namespace afmpc::detail {
namespace {

std::string fmt_g(double v) { return fmt::format("{:.4g}", v); }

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

/// The claim that an LMI holds: its status, margin and largest decrease eigenvalue.
Claim lmi_claim(std::string name, const CommonLyapunovResult& lmi, const char* eigenvalue_label) {
  return {std::move(name), lmi.feasible(),
          fmt::format("{}, margin {}, {} {}", to_string(lmi.status), fmt_g(lmi.margin), eigenvalue_label,
                      fmt_g(lmi.max_decrease_eigenvalue))};
}

}  // namespace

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
    c.claims.push_back(lmi_claim(
        "common quadratic Lyapunov function over all vertices (arbitrary switching of Np and rule)" + on,
        loop.common, "max eig(M'PM - P)"));
  if (loop.has_pairwise)
    c.claims.push_back(
        lmi_claim("T-S pairwise condition (Tanaka-Ikeda-Wang 1998) for the PDC blend, every Np" + on,
                  loop.pairwise, "max eig"));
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

void add_not_covered(StabilityCertificate& c, const CertificateProblem& problem, const MpcConfig& mpc,
                     const FuzzyModel& model, bool lag_analysed) {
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
}

}  // namespace afmpc::detail
