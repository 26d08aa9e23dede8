// "The improved preset": where the row labelled do-afmpc-plus stands against its targets
// (docs/horizon-policies.md "do-afmpc-plus"), generated from the runs. Its settings were chosen on
// E2; every other experiment is a test set for it.
#include <fmt/format.h>

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "report_parts.hpp"

namespace afmpc::report_detail {
namespace {

constexpr const char* kPlus = "do-afmpc-plus";
constexpr const char* kFlightPreset = "do-afmpc-flight";

/// One channel's verdict: our value, and the best other row when it is lower (a missed target in
/// bold when the channel is a target).
std::string verdict(double ours, double best_other, const std::string& best_label, const char* met_word,
                    bool is_target) {
  if (!(ours > best_other)) return fmt::format("{:.5f} ({})", ours, met_word);
  return fmt::format("{:.5f} ({}: {} {:.5f}, +{:.1f} %)", ours, is_target ? "**no**" : "not lowest",
                     best_label, best_other, 100.0 * (ours / best_other - 1.0));
}

/// The RMSE of every channel of `label` in `e`: the whole-run figure, or the Monte Carlo mean.
std::optional<std::array<double, 3>> rmse_of(const ExperimentResult& e, const std::string& label) {
  std::array<double, 3> out{};
  if (e.monte_carlo) {
    for (const ControllerMonteCarlo& c : e.monte_carlo->controllers) {
      if (c.label != label) continue;
      for (int ch = 0; ch < 3; ++ch)
        out[static_cast<std::size_t>(ch)] = c.rmse[static_cast<std::size_t>(ch)].mean;
      return out;
    }
    return std::nullopt;
  }
  const io::RunRecord* r = find_run(e, label);
  if (r == nullptr) return std::nullopt;
  for (int ch = 0; ch < 3; ++ch) out[static_cast<std::size_t>(ch)] = r->metrics.rmse(ch);
  return out;
}

std::vector<std::string> labels_of(const ExperimentResult& e) {
  std::vector<std::string> out;
  for (const ControllerSpec& c : e.scenario.controllers) out.push_back(c.label);
  return out;
}

/// A paper experiment: lowest of all rows in every channel (E1 also: roll settling no later than the
/// best fixed horizon). A flight scenario: no higher than the flight preset in every channel.
std::string experiment_row(const ExperimentResult& e, const std::array<double, 3>& plus) {
  const bool flight = e.scenario.paper_experiment.empty();
  const bool tuning = e.scenario.paper_experiment == "E2" && !e.monte_carlo;
  const bool e1 = e.scenario.paper_experiment == "E1";  // its target is the settling time alone
  const std::vector<std::string> others = flight ? std::vector<std::string>{kFlightPreset} : labels_of(e);
  std::array<std::string, 3> cells;
  for (std::size_t c = 0; c < 3; ++c) {
    double best = std::numeric_limits<double>::infinity();
    std::string best_label;
    for (const std::string& label : others) {
      const auto other = label == kPlus ? std::nullopt : rmse_of(e, label);
      if (other && (*other)[c] < best) {
        best = (*other)[c];
        best_label = label;
      }
    }
    cells[c] = verdict(plus[c], best, best_label, flight ? "yes" : "lowest", !e1);
  }
  return fmt::format("| {} | {} | {} | {} | {} | {} |\n", e.id, tuning ? "tuning" : "test",
                     flight ? "no higher than do-afmpc-flight"
                     : e1   ? "none (roll settling, below)"
                            : "lowest of all rows",
                     cells[0], cells[1], cells[2]);
}

/// E1: the preset's roll settling time against the earliest of the fixed-horizon MPC rows.
std::string settling_sentence(const ExperimentResult& e) {
  const io::RunRecord* plus = find_run(e, kPlus);
  const io::RunRecord* best = nullptr;
  for (const io::RunRecord& r : e.runs) {
    if (!r.spec->uses_mpc() || r.spec->mpc.horizon.rule != "fixed" || !r.metrics.settling.settled) continue;
    if (best == nullptr || r.metrics.settling.time_s < best->metrics.settling.time_s) best = &r;
  }
  if (plus == nullptr || best == nullptr) return "";
  const bool met =
      plus->metrics.settling.settled && plus->metrics.settling.time_s <= best->metrics.settling.time_s;
  return fmt::format(
      " In {} the preset's roll settles in {} against {:.1f} s for the earliest fixed horizon, {}: {}.", e.id,
      plus->metrics.settling.settled ? fmt::format("{:.1f} s", plus->metrics.settling.time_s) : "never",
      best->metrics.settling.time_s, best->spec->label, met ? "met" : "**missed**");
}

}  // namespace

std::string improved_preset_section(const std::vector<ExperimentResult>& experiments) {
  std::string rows, settling;
  const ControllerSpec* spec = nullptr;
  for (const ExperimentResult& e : experiments) {
    const auto plus = rmse_of(e, kPlus);
    if (!plus) continue;
    const bool flight = e.scenario.paper_experiment.empty();
    if (flight && !rmse_of(e, kFlightPreset)) continue;
    rows += experiment_row(e, *plus);
    if (e.scenario.paper_experiment == "E1" && !e.monte_carlo) settling = settling_sentence(e);
    if (spec == nullptr) spec = e.scenario.find_controller(kPlus);
  }
  if (rows.empty()) return "";
  std::string out = "## The improved preset (do-afmpc-plus)\n\n";
  if (spec != nullptr && spec->uses_mpc()) {
    const HorizonConfig& h = spec->mpc.horizon;
    out += fmt::format(
        "do-afmpc-plus is an extra row, not one of the paper's comparators: horizon rule `{}` within "
        "[{}, {}], input weight {}, {} compensation. ",
        h.rule, h.minimum, h.maximum, spec->mpc.input_weight(0),
        spec->mpc.observer
            ? (spec->mpc.observer->compensation == Compensation::paper ? "the paper's add-after"
                                                                       : "integrated")
            : "no");
  }
  out +=
      "Its settings were chosen on E2 only (the tuning set; docs/horizon-policies.md \"do-afmpc-plus\" lists "
      "the candidates and the criterion) and run unchanged on every other experiment (the test sets). Per "
      "channel its whole-run RMSE (the mean over the draws in a Monte Carlo campaign) against its target; "
      "where it is missed, the closest row and the gap.\n\n"
      "| experiment | set | target | phi | theta | psi |\n|---|---|---|---|---|---|\n";
  return out + rows + "\n" + (settling.empty() ? "" : settling.substr(1) + "\n\n");
}

}  // namespace afmpc::report_detail
