#include "certify_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "afmpc/analysis/certificate.hpp"
#include "afmpc/io/config_error.hpp"
#include "afmpc/io/run_output.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/report/scenario_certificate.hpp"
#include "afmpc/version.hpp"
#include "exit_codes.hpp"

namespace afmpc::cli {
namespace {

struct CertifyOptions {
  std::string scenario;
  std::vector<std::string> controllers;
  double q_weight = 1.0;
  std::optional<double> disturbance_rate;
  std::string json;
  std::vector<std::string> sets;
};

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json lmi_json(const CommonLyapunovResult& r) {
  return {{"status", to_string(r.status)},
          {"margin", r.margin},
          {"max_decrease_eigenvalue", r.max_decrease_eigenvalue},
          {"min_p_eigenvalue", r.min_p_eigenvalue},
          {"iterations", r.iterations},
          {"solver_phase", r.solver_phase},
          {"p", matrix_json(r.p)}};
}

nlohmann::json loop_json(const LoopCertificate& loop) {
  nlohmann::json j;
  j["name"] = loop.name;
  j["observer_contraction"] = loop.observer_contraction;
  nlohmann::json vertices = nlohmann::json::array();
  for (const VertexCertificate& v : loop.vertices) {
    vertices.push_back({{"rule", v.rule},
                        {"phi_rad", v.point.phi_rad},
                        {"theta_rad", v.point.theta_rad},
                        {"prediction_horizon", v.prediction_horizon},
                        {"spectral_radius", v.spectral_radius},
                        {"lyapunov_solved", v.lyapunov_solved},
                        {"lyapunov_residual", v.lyapunov_residual},
                        {"p_min_eigenvalue", v.p_min_eigenvalue},
                        {"p_max_eigenvalue", v.p_max_eigenvalue},
                        {"eta", v.eta},
                        {"cross_norm", v.cross_norm},
                        {"error_norm", v.error_norm},
                        {"gamma_min", v.gamma_min},
                        {"gamma", v.gamma},
                        {"gamma_min_paper_literal", v.gamma_min_paper_literal},
                        {"ultimate_bound", v.ultimate_bound},
                        {"certified", v.certified},
                        {"k", matrix_json(v.k)}});
    if (v.closed_loop.rows() > kStateDim) vertices.back()["k_previous"] = matrix_json(v.k_previous);
  }
  j["vertices"] = vertices;
  j["common_lyapunov"] = lmi_json(loop.common);
  if (loop.has_pairwise) j["pairwise"] = lmi_json(loop.pairwise);
  if (loop.has_blend)
    j["blend"] = {{"samples", loop.blend.samples},
                  {"max_decrease_eigenvalue", loop.blend.max_decrease_eigenvalue},
                  {"max_spectral_radius", loop.blend.max_spectral_radius},
                  {"max_gain_mismatch", loop.blend.max_gain_mismatch},
                  {"holds", loop.blend.holds}};
  return j;
}

nlohmann::json certificate_json(const StabilityCertificate& c) {
  nlohmann::json j;
  j["controller"] = c.label;
  j["certified"] = c.certified();
  j["headline"] = certificate_headline(c);
  j["ultimate_bound"] = c.ultimate_bound();
  j["vacuous"] = c.vacuous();
  j["vacuous_threshold"] = kVacuousBound;
  j["fuzzy"] = c.fuzzy;
  j["observer"] = c.has_observer;
  j["true_plant_checked"] = c.has_true_plant;
  j["prediction_horizons"] = c.horizons;
  if (c.prediction_step_samples > 1 || c.previous_input_state) {  // absent: Tp = ts, z = x
    j["prediction_step_samples"] = c.prediction_step_samples;
    j["previous_input_state"] = c.previous_input_state;
  }
  j["q_weight"] = c.q_weight;
  j["disturbance_rate"] = c.disturbance_rate;
  j["disturbance_bound"] = c.disturbance_bound;
  if (c.has_observer) {
    j["observer_rho"] = c.observer_rho;
    j["observer_rho_paper"] = c.observer_rho_paper;
  }
  nlohmann::json claims = nlohmann::json::array();
  for (const Claim& claim : c.claims)
    claims.push_back({{"claim", claim.name}, {"holds", claim.holds}, {"detail", claim.detail}});
  j["claims"] = claims;
  j["not_covered"] = c.not_covered;
  j["nominal"] = loop_json(c.nominal);
  if (c.has_true_plant) j["true_plant"] = loop_json(c.true_plant);
  if (c.has_motor_lag) j["motor_lag"] = loop_json(c.motor_lag);
  return j;
}

void print_certificate(const StabilityCertificate& c) {
  std::cout << fmt::format("{}: {}\n", c.label, certificate_headline(c));
  std::cout << fmt::format("  model {}, {} vertex loops per plant (Np {}..{}), Q = {} I",
                           c.fuzzy ? "T-S" : "hover", c.nominal.vertices.size(), c.horizons.front(),
                           c.horizons.back(), c.q_weight);
  if (c.prediction_step_samples > 1) std::cout << fmt::format(", Tp = {} ts", c.prediction_step_samples);
  if (c.previous_input_state) std::cout << ", z = [x; u_prev]";
  if (c.has_observer)
    std::cout << fmt::format(
        ", observer rho = max|lambda| = {} (paper's |1 - alpha C B| read as "
        "||I - K_obs B||: {}), d_rate = {:.4g} N m/sample\n",
        format_near_one(c.observer_rho), format_near_one(c.observer_rho_paper), c.disturbance_rate);
  else
    std::cout << fmt::format(", no observer: ||d|| <= {:.4g} N m\n", c.disturbance_bound);
  for (const Claim& claim : c.claims)
    std::cout << fmt::format("  [{}] {}\n        {}\n", claim.holds ? "yes" : " no", claim.name,
                             claim.detail);
  std::cout << "  not covered:\n";
  for (const std::string& s : c.not_covered) std::cout << "    - " << s << "\n";
}

int certify_scenario(const CertifyOptions& options) {
  std::vector<io::Override> overrides;
  for (const std::string& s : options.sets) overrides.push_back(io::parse_override(s));
  const Scenario scenario = io::load_scenario(options.scenario, overrides);
  std::vector<std::pair<const ControllerSpec*, MpcConfig>> specs;
  if (options.controllers.empty()) {
    for (const ControllerSpec& s : scenario.controllers)
      if (s.uses_mpc()) specs.emplace_back(&s, certifiable_mpc(s, scenario.sample_time_s));
    if (specs.empty())
      throw io::ConfigError(options.scenario +
                            ": no MPC controller to certify (certify applies to the MPC family)");
  } else {
    for (const ControllerSpec* spec : scenario.select_controllers(options.controllers))
      specs.emplace_back(spec, certifiable_mpc(*spec, scenario.sample_time_s));
  }
  const CertificateOptions copt =
      scenario_certificate_options(scenario, options.q_weight, options.disturbance_rate);

  std::cout << fmt::format("stability certificate: {} ({}), ts = {} s\n\n", scenario.name, options.scenario,
                           scenario.sample_time_s);
  nlohmann::json out;
  out["afmpc_version"] = kVersion;
  out["scenario"] = scenario.name;
  out["scenario_file"] = options.scenario;
  out["certificates"] = nlohmann::json::array();
  bool all = true;
  std::vector<std::string> vacuous;
  for (const auto& [spec, mpc] : specs) {
    StabilityCertificate c = certify(scenario_certificate_problem(scenario, *spec, mpc), copt);
    add_scenario_notes(c, scenario);
    print_certificate(c);
    std::cout << "\n";
    out["certificates"].push_back(certificate_json(c));
    all = all && c.certified();
    if (c.vacuous()) vacuous.push_back(spec->label);
  }
  out["certified"] = all;
  out["vacuous"] = !vacuous.empty();
  if (!options.json.empty()) {
    io::write_file_atomically(options.json, out.dump(2) + "\n");
    std::cout << "JSON written to " << options.json << "\n";
  }
  if (!all) {
    std::cout << "result: NOT certified\n";
    return kNotCertified;
  }
  if (!vacuous.empty()) {
    std::string labels;
    for (const std::string& l : vacuous) labels += (labels.empty() ? "" : ", ") + l;
    std::cout << "result: certified, but the ultimate bound is VACUOUS (>= pi/2) for " << labels << "\n";
    return kCertifiedVacuous;
  }
  std::cout << "result: certified\n";
  return kOk;
}

}  // namespace

void add_certify_command(CLI::App& app) {
  auto options = std::make_shared<CertifyOptions>();
  CLI::App* cmd =
      app.add_subcommand("certify", "Lyapunov stability certificate of a scenario's MPC controllers");
  cmd->add_option("scenario", options->scenario, "Scenario file (YAML, docs/scenario-format.md)")->required();
  cmd->add_option("--controller", options->controllers,
                  "Controller label to certify (repeatable; default: every MPC controller)");
  cmd->add_option("--q-weight", options->q_weight, "Q = X I in the Lyapunov equation (X > 0; default 1)");
  cmd->add_option(
      "--disturbance-rate", options->disturbance_rate,
      "Bound on ||d(t+ts) - d(t)|| [N m] (>= 0; default: sampled from the scenario's disturbance)");
  cmd->add_option("--json", options->json, "Write the full certificate as JSON to FILE");
  cmd->add_option("--set", options->sets, "Override a scenario value: KEY=VALUE (repeatable)");
  cmd->callback([options]() { throw CLI::RuntimeError(certify_scenario(*options)); });
}

}  // namespace afmpc::cli
