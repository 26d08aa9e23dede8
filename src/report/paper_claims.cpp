// The paper's claims (§5), each checked against our numbers for the experiment it is made about.
#include <fmt/format.h>

#include <algorithm>
#include <utility>

#include "afmpc/report/paper_results.hpp"
#include "report_parts.hpp"

namespace afmpc::report_detail {
namespace {

std::string verdict(bool holds) { return holds ? "confirmed" : "not confirmed"; }

/// "DO-AFMPC has the lowest RMSE in every channel", against the paper's comparators only.
std::string lowest_rmse_claim(const ExperimentResult& e) {
  const io::RunRecord* best = find_run(e, "do-afmpc");
  if (best == nullptr) return "";
  bool lowest = true;
  for (const char* label : {"pid", "mpc", "afmpc"}) {
    const io::RunRecord* r = find_run(e, label);
    for (int c = 0; r != nullptr && c < 3; ++c) {
      if (r->metrics.rmse(c) < best->metrics.rmse(c)) lowest = false;
    }
  }
  return fmt::format("- \"DO-AFMPC has the lowest RMSE in every channel\": **{}**.\n", verdict(lowest));
}

/// E3: "roll RMSE 36 % below AFMPC" and "54 % below MPC"; confirmed when ours is at least that.
std::string e3_reduction_claims(const ExperimentResult& e) {
  const io::RunRecord* best = find_run(e, "do-afmpc");
  const io::RunRecord* af = find_run(e, "afmpc");
  const io::RunRecord* mpc = find_run(e, "mpc");
  if (!best || !af || !mpc) return "";
  const double vs_af = 1.0 - best->metrics.rmse(0) / af->metrics.rmse(0);
  const double vs_mpc = 1.0 - best->metrics.rmse(0) / mpc->metrics.rmse(0);
  return fmt::format(
      "- \"roll RMSE {:.0f} % below AFMPC\": ours {:.0f} % → **{}**; \"{:.0f} % below MPC\": ours {:.0f} % → "
      "**{}** (confirmed when ours is at least the paper's figure).\n",
      100 * kPaperE3RollBelowAfmpc, 100 * vs_af, verdict(vs_af >= kPaperE3RollBelowAfmpc),
      100 * kPaperE3RollBelowMpc, 100 * vs_mpc, verdict(vs_mpc >= kPaperE3RollBelowMpc));
}

/// E1: "settling time falls as Np grows", over the fixed-horizon runs that settle.
std::string e1_settling_claim(const ExperimentResult& e) {
  std::vector<std::pair<int, double>> fixed;
  for (const io::RunRecord& r : e.runs) {
    if (r.spec->uses_mpc() && r.spec->mpc.horizon.rule == "fixed" && r.metrics.settling.settled) {
      fixed.emplace_back(r.spec->mpc.horizon.initial, r.metrics.settling.time_s);
    }
  }
  std::sort(fixed.begin(), fixed.end());
  bool falling = fixed.size() >= 2;
  for (std::size_t i = 1; i < fixed.size(); ++i) falling = falling && fixed[i].second < fixed[i - 1].second;
  return fmt::format("- \"settling time falls as Np grows\": **{}**.\n", verdict(falling));
}

/// E4 Monte Carlo: "DO-AFMPC maintains the lowest errors under model mismatch" (mean over draws).
std::string monte_carlo_claim(const MonteCarloSummary& mc) {
  const ControllerMonteCarlo* best = nullptr;
  for (const ControllerMonteCarlo& c : mc.controllers) {
    if (c.label == "do-afmpc") best = &c;
  }
  if (best == nullptr) return "";
  bool lowest = true;
  for (const ControllerMonteCarlo& c : mc.controllers) {
    for (std::size_t ch = 0; ch < 3; ++ch) {
      if (&c != best && c.rmse[ch].mean < best->rmse[ch].mean) lowest = false;
    }
  }
  return fmt::format(
      "- \"DO-AFMPC maintains the lowest errors under model mismatch\" (mean over the draws): **{}**.\n",
      verdict(lowest));
}

}  // namespace

std::string paper_claims(const ExperimentResult& e) {
  const std::string& id = e.scenario.paper_experiment;
  if (id.empty()) return "";
  if (e.monte_carlo) return monte_carlo_claim(*e.monte_carlo);
  std::string out = lowest_rmse_claim(e);
  if (id == "E3") out += e3_reduction_claims(e);
  if (id == "E1") out += e1_settling_claim(e);
  return out;
}

}  // namespace afmpc::report_detail
