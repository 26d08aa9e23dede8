// The tables of report.md: ours beside the paper's for its experiments, neutral for any other.
#include <fmt/format.h>

#include "afmpc/report/paper_results.hpp"
#include "report_parts.hpp"

namespace afmpc::report_detail {
namespace {

constexpr const char* kChannel[3] = {"phi", "theta", "psi"};

std::string settle_text(const SettlingTime& st) {
  return st.settled ? fmt::format("{:.1f}", st.time_s) : "never";
}

/// "t ≥ 2 s" for the scenario's transient.
std::string from_text(const Scenario& s) { return fmt::format("t ≥ {} s", s.metrics.transient_s); }

}  // namespace

const io::RunRecord* find_run(const ExperimentResult& e, std::string_view label) {
  for (const io::RunRecord& r : e.runs) {
    if (r.spec->label == label) return &r;
  }
  return nullptr;
}

std::string paper_rmse_table(const ExperimentResult& e) {
  std::string out =
      "| controller | phi RMSE (ours) | paper | ratio | theta RMSE (ours) | paper | ratio | psi RMSE (ours) "
      "| paper | ratio |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const io::RunRecord& run : e.runs) {
    const auto paper = paper_rmse(e.scenario.paper_experiment, run.spec->label);
    out += "| " + run.spec->label;
    for (std::size_t c = 0; c < 3; ++c) {
      const double ours = run.metrics.rmse(static_cast<int>(c));
      out += paper ? fmt::format(" | {:.4f} | {:.4f} | {:.2f}", ours, paper->rmse[c], ours / paper->rmse[c])
                   : fmt::format(" | {:.4f} | – | –", ours);
    }
    out += " |\n";
  }
  return out;
}

std::string paper_settling_table(const ExperimentResult& e) {
  std::string out = fmt::format(
      "| controller | Np | settling time [s], {} (ours) | paper (roll) | ratio | phi RMSE |\n"
      "|---|---|---|---|---|---|\n",
      e.scenario.metrics.settling.describe());
  for (const io::RunRecord& run : e.runs) {
    const bool mpc = run.spec->uses_mpc();  // pid and px4-cascade have no horizon
    const bool fixed = mpc && run.spec->mpc.horizon.rule == "fixed";
    const int np = run.spec->mpc.horizon.initial;
    std::string paper = "–", ratio = "–";
    const SettlingTime& st = run.metrics.settling;
    for (const PaperSettlingRow& row : kPaperE1) {
      if (!fixed || row.horizon != np) continue;
      paper = fmt::format("≈ {:.1f}", row.settling_time_s);
      if (st.settled) ratio = fmt::format("{:.2f}", st.time_s / row.settling_time_s);
    }
    out += fmt::format("| {} | {} | {} | {} | {} | {:.4f} |\n", run.spec->label,
                       fixed ? std::to_string(np) : (mpc ? "adaptive" : "–"), settle_text(st), paper, ratio,
                       run.metrics.rmse(0));
  }
  return out;
}

std::string transient_rmse_table(const ExperimentResult& e) {
  if (!(e.scenario.metrics.transient_s > 0.0) || e.runs.empty()) return "";
  const std::string from = from_text(e.scenario);
  std::string out = fmt::format(
      "RMSE [rad] over the whole run (the paper's definition, above) and over {}, after the start-up "
      "transient (`metrics.transient_s` of the scenario):\n\n| controller",
      from);
  for (const char* c : kChannel) out += fmt::format(" | {0} whole run | {0} {1}", c, from);
  out += " |\n|---|---|---|---|---|---|---|\n";
  for (const io::RunRecord& run : e.runs) {
    out += "| " + run.spec->label;
    for (int c = 0; c < 3; ++c)
      out += fmt::format(" | {:.4f} | {:.4f}", run.metrics.rmse(c), run.metrics.rmse_after_transient(c));
    out += " |\n";
  }
  return out;
}

std::string neutral_run_table(const ExperimentResult& e) {
  const bool tail = e.scenario.metrics.transient_s > 0.0;
  std::string out = "| controller | phi RMSE | theta RMSE | psi RMSE";
  std::string rule = "|---|---|---|---";
  if (tail) {
    for (const char* c : kChannel) out += fmt::format(" | {} RMSE {}", c, from_text(e.scenario));
    rule += "|---|---|---";
  }
  out += fmt::format(" | settle {} [s] | at a bound [%] | effort [N² m² s] |\n",
                     e.scenario.metrics.settling.describe());
  out += rule + "|---|---|---|\n";
  for (const io::RunRecord& run : e.runs) {
    const RunMetrics& m = run.metrics;
    out += fmt::format("| {} | {:.4f} | {:.4f} | {:.4f}", run.spec->label, m.rmse(0), m.rmse(1), m.rmse(2));
    if (tail) {
      const Output& t = m.rmse_after_transient;
      out += fmt::format(" | {:.4f} | {:.4f} | {:.4f}", t(0), t(1), t(2));
    }
    out += fmt::format(" | {} | {:.1f} | {:.4g} |\n", settle_text(m.settling), 100.0 * m.saturation.any,
                       m.control_effort);
  }
  return out;
}

std::string timing_table(const ExperimentResult& e) {
  std::string out =
      "RMSE over the whole run [rad]; the horizon Np per step (reversals: steps where Np turns back, % of "
      "steps; docs/horizon-policies.md \"Report\"); the wall time of step() [us] (differs between runs).\n\n"
      "| controller | phi RMSE | theta RMSE | psi RMSE | mean Np | Np range | Np reversals [%] | mean step "
      "[us] | median [us] | p99 [us] | max [us] |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const io::RunRecord& r : e.runs) {
    const TimingStats& t = r.metrics.step_time;
    const std::optional<HorizonStats>& h = r.metrics.horizon;
    out += fmt::format("| {} | {:.4f} | {:.4f} | {:.4f} | ", r.spec->label, r.metrics.rmse(0),
                       r.metrics.rmse(1), r.metrics.rmse(2));
    out +=
        h ? fmt::format("{:.2f} | {}–{} | {:.1f}", h->mean, h->minimum, h->maximum, 100.0 * h->reversal_share)
          : std::string("– | – | –");
    out += fmt::format(" | {:.1f} | {:.1f} | {:.1f} | {:.1f} |\n", t.mean_s * 1e6, t.median_s * 1e6,
                       t.p99_s * 1e6, t.max_s * 1e6);
  }
  return out;
}

std::string monte_carlo_table(const ExperimentResult& e) {
  const MonteCarloSummary& mc = *e.monte_carlo;
  const std::string& paper_id = e.scenario.paper_experiment;
  const bool paper = !paper_id.empty();
  std::string out = fmt::format("{} draws, seed {}; 95th percentile = nearest rank; whole-run RMSE [rad].",
                                mc.draws, mc.seed);
  if (paper) {
    out += fmt::format(
        " The paper reports one figure per controller (its {} table); ratio = our mean / paper.", paper_id);
  }
  out += "\n\n| controller";
  for (const char* c : kChannel)
    out += paper ? fmt::format(" | {} mean | p95 | paper | ratio", c) : fmt::format(" | {} mean | p95", c);
  out += paper ? " |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
               : " |\n|---|---|---|---|---|---|---|\n";
  for (const ControllerMonteCarlo& c : mc.controllers) {
    const auto row = paper ? paper_rmse(paper_id, c.label) : std::nullopt;
    out += "| " + c.label;
    for (std::size_t ch = 0; ch < 3; ++ch) {
      const ChannelStats& s = c.rmse[ch];
      out += fmt::format(" | {:.4f} | {:.4f}", s.mean, s.p95);
      if (paper)
        out += row ? fmt::format(" | {:.4f} | {:.2f}", row->rmse[ch], s.mean / row->rmse[ch]) : " | – | –";
    }
    out += " |\n";
  }
  return out;
}

}  // namespace afmpc::report_detail
