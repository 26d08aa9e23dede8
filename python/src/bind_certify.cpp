// afmpc.certify: the stability certificate of one MPC-family controller of a scenario
// (analysis/certificate.hpp), with the options `afmpc certify` derives from the scenario
// (report/scenario_certificate.hpp).
#include <pybind11/stl.h>

#include <optional>

#include "afmpc/analysis/certificate.hpp"
#include "afmpc/report/scenario_certificate.hpp"
#include "bindings.hpp"

namespace afmpc::python {
namespace {

py::dict certificate_dict(const StabilityCertificate& c) {
  py::list claims;
  for (const Claim& claim : c.claims)
    claims.append(py::dict(py::arg("claim") = claim.name, py::arg("holds") = claim.holds,
                           py::arg("detail") = claim.detail));
  py::list radii;
  for (const VertexCertificate& v : c.nominal.vertices) radii.append(v.spectral_radius);
  py::dict d;
  d["controller"] = c.label;
  d["certified"] = c.certified();
  d["vacuous"] = c.vacuous();
  d["headline"] = certificate_headline(c);
  d["ultimate_bound"] = c.ultimate_bound();
  d["fuzzy"] = c.fuzzy;
  d["observer"] = c.has_observer;
  d["observer_rho"] = c.observer_rho;
  d["prediction_horizons"] = c.horizons;
  d["disturbance_rate"] = c.disturbance_rate;
  d["nominal_spectral_radii"] = radii;
  d["claims"] = claims;
  d["not_covered"] = c.not_covered;
  return d;
}

py::dict certify_controller(const Scenario& scenario, const std::string& label, double q_weight,
                            std::optional<double> disturbance_rate) {
  const ControllerSpec* spec = scenario.select_controllers({label}).front();
  const MpcConfig mpc = certifiable_mpc(*spec, scenario.sample_time_s);
  const CertificateOptions options = scenario_certificate_options(scenario, q_weight, disturbance_rate);
  const CertificateProblem problem = scenario_certificate_problem(scenario, *spec, mpc);
  StabilityCertificate c;
  {
    // SDPA's solves are serialised by common_lyapunov (src/analysis/common_lyapunov.cpp).
    const py::gil_scoped_release release;
    c = certify(problem, options);
  }
  add_scenario_notes(c, scenario);
  return certificate_dict(c);
}

}  // namespace

void bind_certify(py::module_& m) {
  m.def("certify", &certify_controller, py::arg("scenario"), py::arg("controller"), py::arg("q_weight") = 1.0,
        py::arg("disturbance_rate") = py::none(),
        "The Lyapunov stability certificate of one MPC-family controller (docs/stability.md), as\n"
        "`afmpc certify FILE --controller LABEL` computes it. disturbance_rate None: sampled from the\n"
        "scenario's disturbance. The GIL is released while it solves. Returns a dict: certified,\n"
        "vacuous, headline, ultimate_bound, claims [{claim, holds, detail}], ...");
}

}  // namespace afmpc::python
