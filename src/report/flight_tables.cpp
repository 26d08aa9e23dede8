// The flight suite's tables in report.md (docs/experiments.md "The flight suite F1-F4").
#include <fmt/format.h>

#include "report_parts.hpp"

namespace afmpc::report_detail {

bool has_flight_runs(const ExperimentResult& e) {
  for (const io::RunRecord& r : e.runs) {
    if (r.metrics.flight) return true;
  }
  return false;
}

std::string flight_run_table(const ExperimentResult& e) {
  std::string out = fmt::format(
      "Per channel phi / theta / psi on the true attitude. Settling: {}. Oscillation: RMS of the applied "
      "torque above {} Hz (first-order high-pass) as a fraction of the bound, per axis u1 / u2 / u3.\n\n",
      e.scenario.metrics.settling.describe(), kOscillationCutoffHz);
  out +=
      "| controller | RMSE [rad] | max error [rad] | settle [s] | rotors at a limit [%] | effort [N² m² s] "
      "| oscillation | step p50 / p99 / max [% of ts] |\n|---|---|---|---|---|---|---|---|\n";
  for (const io::RunRecord& run : e.runs) {
    const RunMetrics& m = run.metrics;
    if (!m.flight) continue;
    const FlightMetrics& f = *m.flight;
    const std::string settle = m.settling.settled ? fmt::format("{:.2f}", m.settling.time_s) : "never";
    out += fmt::format(
        "| {} | {:.4f} / {:.4f} / {:.4f} | {:.3f} / {:.3f} / {:.3f} | {} | {:.1f} | {:.4g} | {:.3f} / {:.3f} "
        "/ "
        "{:.3f} | {:.3f} / {:.3f} / {:.2f} |\n",
        run.spec->label, m.rmse(0), m.rmse(1), m.rmse(2), f.max_error(0), f.max_error(1), f.max_error(2),
        settle, 100.0 * f.rotor_saturation, m.control_effort, f.oscillation(0), f.oscillation(1),
        f.oscillation(2), 100.0 * f.step_time_p50, 100.0 * f.step_time_p99, 100.0 * f.step_time_max);
  }
  return out;
}

}  // namespace afmpc::report_detail
