// "Reading the ratios": why our figures differ from the paper's and what decides them. Every
// sentence that depends on a number is generated from the runs, so it stays true when they change.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "afmpc/report/paper_results.hpp"
#include "report_parts.hpp"

namespace afmpc::report_detail {
namespace {

constexpr const char* kChannel[3] = {"phi", "theta", "psi"};
constexpr const char* kComparators[4] = {"pid", "mpc", "afmpc", "do-afmpc"};

struct Range {
  double min = std::numeric_limits<double>::infinity();
  double max = -std::numeric_limits<double>::infinity();
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
  }
  [[nodiscard]] bool empty() const { return min > max; }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// ours / paper for every comparator and channel of an RMSE experiment (Monte Carlo: the mean).
std::vector<double> rmse_ratios(const ExperimentResult& e) {
  std::vector<double> out;
  const std::string& id = e.scenario.paper_experiment;
  for (const char* label : kComparators) {
    const auto paper = paper_rmse(id, label);
    if (!paper) continue;
    for (std::size_t c = 0; c < 3; ++c) {
      if (const io::RunRecord* r = find_run(e, label))
        out.push_back(r->metrics.rmse(static_cast<int>(c)) / paper->rmse[c]);
      if (e.monte_carlo) {
        for (const ControllerMonteCarlo& m : e.monte_carlo->controllers)
          if (m.label == label) out.push_back(m.rmse[c].mean / paper->rmse[c]);
      }
    }
  }
  return out;
}

/// Share of the run's squared error in channel c that falls before t = from_s.
double startup_share(const io::RunRecord& run, int c, double from_s) {
  double before = 0.0, all = 0.0;
  for (const TrajectorySample& s : run.trajectory.samples) {
    const double e2 = std::pow(s.reference(c) - output_of(s.x)(c), 2);
    all += e2;
    if (s.t_s < from_s - 1e-9 * run.trajectory.sample_time_s) before += e2;
  }
  return all > 0.0 ? before / all : 0.0;
}

bool same_plant(const QuadrotorParams& a, const QuadrotorParams& b) {
  auto tie = [](const QuadrotorParams& p) {
    return std::tie(p.mass_kg, p.arm_length_m, p.thrust_coefficient, p.drag_coefficient, p.inertia_xx,
                    p.inertia_yy, p.inertia_zz, p.omega_min, p.omega_max, p.gravity);
  };
  return tie(a) == tie(b);
}

double mean_horizon(const io::RunRecord& r) {
  double sum = 0.0;
  for (const TrajectorySample& s : r.trajectory.samples) sum += s.diagnostics.horizon;
  return sum / static_cast<double>(r.trajectory.size());
}

/// E1: how fast our steps settle, how much Np changes it, and whether any bound is reached.
std::string e1_reading(const ExperimentResult& e) {
  std::map<int, double> by_np;  // fixed-horizon runs that settle
  Range ours, paper, saturation;
  const MpcConfig* weights = nullptr;
  for (const io::RunRecord& r : e.runs) {
    saturation.add(r.metrics.saturation.any);
    if (!r.spec->uses_mpc() || r.spec->mpc.horizon.rule != "fixed") continue;
    if (!r.metrics.settling.settled || r.spec->mpc.fuzzy.discretisation != Discretisation::zoh) continue;
    for (const PaperSettlingRow& row : kPaperE1) {
      if (row.horizon != r.spec->mpc.horizon.initial) continue;
      by_np[row.horizon] = r.metrics.settling.time_s;
      ours.add(r.metrics.settling.time_s);
      paper.add(row.settling_time_s);
      weights = &r.spec->mpc;
    }
  }
  if (ours.empty()) return "";
  const double ts = e.scenario.sample_time_s;
  const double samples = std::round((ours.max - ours.min) / ts);
  std::string out = fmt::format(
      "Our fixed-horizon runs settle in {:.1f}–{:.1f} s against the paper's {:.0f}–{:.0f} s; from Np = {} "
      "to {} the settling time changes by {:.1f} s ({:.0f} sample{} of ts = {} s){}.",
      ours.min, ours.max, paper.min, paper.max, by_np.begin()->first, by_np.rbegin()->first,
      ours.max - ours.min, samples, samples == 1.0 ? "" : "s", ts,
      samples <= 1.0 ? ", so Np hardly matters at this sample resolution" : "");
  if (saturation.max == 0.0) {
    out += fmt::format(
        " No command reaches a torque bound in any run, so the step is the linear response of the weights "
        "Q = {} I, W = {} I at ts = {} s{}.",
        weights->output_weight(0), weights->input_weight(0), ts,
        ours.max < paper.min
            ? fmt::format(", faster than any of the paper's; its {:.0f}–{:.0f} s and its Np trend need a "
                          "slower loop",
                          paper.min, paper.max)
            : "");
  } else {
    out += fmt::format(
        " Commands reach a torque bound in up to {:.0f} % of the samples, so the bounds shape the step.",
        100.0 * saturation.max);
  }
  return out;
}

/// The channel whose whole-run RMSE is mostly the start-up transient, as a sentence ("" if none).
std::string transient_sentence(const ExperimentResult& e) {
  const double from = e.scenario.metrics.transient_s;
  const io::RunRecord* r = find_run(e, "do-afmpc");
  if (r == nullptr) r = find_run(e, "afmpc");
  if (!(from > 0.0) || r == nullptr) return "";
  int worst = 0;
  for (int c = 1; c < 3; ++c) {
    const auto ratio = [&](int i) { return r->metrics.rmse(i) / r->metrics.rmse_after_transient(i); };
    if (ratio(c) > ratio(worst)) worst = c;
  }
  if (r->metrics.rmse(worst) < 2.0 * r->metrics.rmse_after_transient(worst)) return "";
  const double jump = e.scenario.reference.evaluate(0.0)(worst) - output_of(e.scenario.initial_state)(worst);
  const auto paper = paper_rmse(e.scenario.paper_experiment, r->spec->label);
  return fmt::format(
      " The whole-run RMSE of {0} is mostly the start-up: its reference starts {1:.2f} rad from the "
      "initial attitude, and {2:.0f} % of {3}'s squared {0} error falls before t = {4} s ({5:.4f} whole "
      "run, {6:.4f} from {4} s){7}.",
      kChannel[worst], std::abs(jump), 100.0 * startup_share(*r, worst, from), r->spec->label, from,
      r->metrics.rmse(worst), r->metrics.rmse_after_transient(worst),
      paper ? fmt::format(", so its {} ratio of {:.2f} compares start-ups, not tracking", kChannel[worst],
                          r->metrics.rmse(worst) / paper->rmse[static_cast<std::size_t>(worst)])
            : "");
}

/// Which comparator is lowest in each channel (whole run).
std::string lowest_sentence(const ExperimentResult& e) {
  std::string out = " Lowest whole-run RMSE among the comparators:";
  for (int c = 0; c < 3; ++c) {
    const io::RunRecord* best = nullptr;
    for (const char* label : kComparators) {
      const io::RunRecord* r = find_run(e, label);
      if (r != nullptr && (best == nullptr || r->metrics.rmse(c) < best->metrics.rmse(c))) best = r;
    }
    if (best == nullptr) return "";
    out += fmt::format("{} {} {} ({:.4f})", c == 0 ? "" : ",", kChannel[c], best->spec->label,
                       best->metrics.rmse(c));
  }
  return out + " (the paper has do-afmpc lowest everywhere).";
}

/// Without an external disturbance the observer has (almost) nothing to do.
std::string observer_sentence(const ExperimentResult& e) {
  const io::RunRecord* d = find_run(e, "do-afmpc");
  const io::RunRecord* a = find_run(e, "afmpc");
  const auto pd = paper_rmse(e.scenario.paper_experiment, "do-afmpc");
  const auto pa = paper_rmse(e.scenario.paper_experiment, "afmpc");
  if (!d || !a || !pd || !pa) return "";
  for (const TrajectorySample& s : d->trajectory.samples)
    if (!s.disturbance.isZero()) return "";
  Range ours, paper;
  for (std::size_t c = 0; c < 3; ++c) {
    ours.add(std::abs(d->metrics.rmse(static_cast<int>(c)) / a->metrics.rmse(static_cast<int>(c)) - 1.0));
    paper.add(1.0 - pd->rmse[c] / pa->rmse[c]);
  }
  return fmt::format(
      " There is no external disturbance, so the observer has {} to estimate: do-afmpc and afmpc differ "
      "by at most {:.1f} % in any channel, where the paper has do-afmpc {:.0f}–{:.0f} % below afmpc.",
      same_plant(e.scenario.nominal, e.scenario.plant) ? "nothing" : "only the model mismatch",
      100.0 * ours.max, 100.0 * paper.min, 100.0 * paper.max);
}

/// The variants that change one choice each: the horizon rule (fuzzy-mpc-Np10 vs afmpc) and the
/// model (mpc vs fuzzy-mpc-Np10, both Np 10).
std::string variant_sentence(const ExperimentResult& e) {
  const io::RunRecord* fixed = find_run(e, "fuzzy-mpc-Np10");
  const io::RunRecord* adaptive = find_run(e, "afmpc");
  const io::RunRecord* hover = find_run(e, "mpc");
  // By label: a user's scenario may give these labels to controllers that are not MPCs.
  if (!fixed || !adaptive || !fixed->spec->uses_mpc() || !adaptive->spec->uses_mpc()) return "";
  const MpcConfig& fm = fixed->spec->mpc;
  const MpcConfig& am = adaptive->spec->mpc;
  const bool one_change = fm.model == am.model && fm.fuzzy.discretisation == am.fuzzy.discretisation &&
                          fm.horizon.rule == "fixed" && am.horizon.rule == "adaptive" && !fm.observer &&
                          !am.observer;
  if (!one_change) return "";
  if (hover != nullptr &&
      (!hover->spec->uses_mpc() || hover->spec->mpc.model != PredictionModel::hover ||
       hover->spec->mpc.horizon.rule != "fixed" || hover->spec->mpc.horizon.initial != fm.horizon.initial))
    hover = nullptr;
  const double f = fixed->metrics.rmse(0), a = adaptive->metrics.rmse(0);
  std::string out = fmt::format(
      " The T-S model with a fixed Np = 10 (variant fuzzy-mpc-Np10) has roll RMSE {:.4f} against "
      "afmpc's {:.4f} (adaptive Np, mean {:.1f}): the adaptive horizon {} roll accuracy here",
      f, a, mean_horizon(*adaptive), a > f ? "costs" : "gains");
  if (hover != nullptr) {
    const double h = hover->metrics.rmse(0);
    out +=
        fmt::format(", and at the same Np = 10 the T-S model {} it against the hover model of mpc ({:.4f})",
                    f < h ? "improves" : "does not improve", h);
  }
  return out + ".";
}

/// E3's observer variants: the roll RMSE left for each Lambda, against afmpc's and the paper's 36 %.
std::string observer_gain_sentence(const ExperimentResult& e) {
  const io::RunRecord* af = find_run(e, "afmpc");
  std::vector<std::pair<double, double>> lambdas;  // (Lambda, roll RMSE), paper compensation, increment form
  for (const io::RunRecord& r : e.runs) {
    const auto& o = r.spec->mpc.observer;
    if (r.spec->type == "do-afmpc" && o && o->compensation == Compensation::paper &&
        o->form == ObserverForm::increment && o->lambda.isConstant(o->lambda(0)))
      lambdas.emplace_back(o->lambda(0), r.metrics.rmse(0));
  }
  std::sort(lambdas.begin(), lambdas.end());
  if (lambdas.size() < 2 || af == nullptr) return "";
  Range reduction;
  std::string text = " How much is left is set by the observer gain: Lambda";
  for (const auto& [l, v] : lambdas) {
    text += fmt::format(" {} → {:.4f},", l, v);
    reduction.add(1.0 - v / af->metrics.rmse(0));
  }
  text.back() = ';';
  return text + fmt::format(" that is {:.0f}–{:.0f} % below afmpc's roll RMSE, {} the paper's {:.0f} %.",
                            100.0 * reduction.min, 100.0 * reduction.max,
                            reduction.min >= kPaperE3RollBelowAfmpc ? "every one beyond" : "against",
                            100.0 * kPaperE3RollBelowAfmpc);
}

/// How a controller that is not an MPC without observer removes E3's disturbance, for the reading.
std::string how_it_removes(const ControllerSpec& spec) {
  if (spec.block() == SettingsBlock::pid) return "PID, with its integral action,";
  if (spec.block() == SettingsBlock::px4) return spec.label + ", with its rate integrator,";
  if (spec.uses_mpc()) return spec.label + ", which estimates and cancels the matched torque,";
  return spec.label + ",";
}

/// E3: what removes the disturbance decides the table.
std::string e3_reading(const ExperimentResult& e) {
  Range none_rmse, none_ratio;
  std::vector<std::string> others;
  for (const char* label : kComparators) {
    const io::RunRecord* r = find_run(e, label);
    const auto paper = paper_rmse("E3", label);
    if (r == nullptr || !paper) continue;
    const double ratio = r->metrics.rmse(0) / paper->rmse[0];
    if (r->spec->uses_mpc() && !r->spec->mpc.observer) {
      none_rmse.add(r->metrics.rmse(0));
      none_ratio.add(ratio);
      continue;
    }
    others.push_back(
        fmt::format("{} {:.4f} ({:.2f} × the paper's)", how_it_removes(*r->spec), r->metrics.rmse(0), ratio));
  }
  if (none_rmse.empty()) return "";
  std::string text = fmt::format(
      "What decides E3 is whether a controller removes the disturbance. The MPCs without an estimate "
      "of d and without integral action keep {:.4f}–{:.4f} rad RMS in roll ({:.2f}–{:.2f} × the paper's)",
      none_rmse.min, none_rmse.max, none_ratio.min, none_ratio.max);
  for (const std::string& o : others) text += "; " + o;
  return text + "." + observer_gain_sentence(e);
}

/// E4 Monte Carlo: the spread over the draws, and how far the means are from E2's runs.
std::string monte_carlo_reading(const ExperimentResult& e, const ExperimentResult* e2) {
  Range spread, vs_e2;
  for (const ControllerMonteCarlo& c : e.monte_carlo->controllers) {
    const io::RunRecord* r = e2 ? find_run(*e2, c.label) : nullptr;
    for (std::size_t ch = 0; ch < 3; ++ch) {
      spread.add(c.rmse[ch].p95 / c.rmse[ch].mean - 1.0);
      if (r) vs_e2.add(std::abs(c.rmse[ch].mean / r->metrics.rmse(static_cast<int>(ch)) - 1.0));
    }
  }
  std::string out = fmt::format(
      "Over {} draws the 95th percentile is at most {:.1f} % above the mean in every channel: the "
      "inertia draws barely move our RMSE",
      e.monte_carlo->draws, 100.0 * spread.max);
  if (vs_e2.empty()) return out + ".";
  out += fmt::format(", and the means are within {:.1f} % of E2's (same references, nominal plant)",
                     100.0 * vs_e2.max);
  return out + (vs_e2.max < 0.05 ? "; the ratios differ from the paper's for E2's reasons." : ".");
}

std::string experiment_reading(const ExperimentResult& e, const ExperimentResult* e2) {
  const std::string& id = e.scenario.paper_experiment;
  if (e.monte_carlo) return monte_carlo_reading(e, e2);
  if (id == "E1") return e1_reading(e);
  if (id == "E3") return e3_reading(e);
  const std::vector<double> ratios = rmse_ratios(e);
  if (ratios.empty()) return "";
  const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
  return fmt::format("Our RMSE is {:.2f}–{:.2f} × the paper's.", *lo, *hi) + transient_sentence(e) +
         observer_sentence(e) + variant_sentence(e) + lowest_sentence(e);
}

}  // namespace

std::string ratio_interpretation(const std::vector<ExperimentResult>& experiments) {
  std::vector<double> ratios;
  const ExperimentResult* e2 = nullptr;
  for (const ExperimentResult& e : experiments) {
    if (e.scenario.paper_experiment.empty()) continue;
    if (e.scenario.paper_experiment == "E2" && !e.monte_carlo) e2 = &e;
    for (double r : rmse_ratios(e)) ratios.push_back(r);
  }
  std::string bullets;
  for (const ExperimentResult& e : experiments) {
    if (e.scenario.paper_experiment.empty()) continue;
    const std::string text = experiment_reading(e, e2);
    if (!text.empty()) bullets += fmt::format("- **{}.** {}\n", e.id, text);
  }
  if (bullets.empty()) return "";
  std::string out =
      "## Reading the ratios\n\nThe paper gives neither its weights and gains nor the exact timing of "
      "its references; docs/experiments.md fixes them for this project and nothing was tuned towards the "
      "paper's figures. A ratio far from 1 therefore says that the paper's loops were set up differently, "
      "not that either is wrong; what carries over is the ordering of the controllers and their relative "
      "gaps, which the claims check.";
  if (!ratios.empty()) {
    const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
    out += fmt::format(
        " Over the comparators' RMSE our figures are {:.2f}–{:.2f} × the paper's (median {:.2f}).", *lo, *hi,
        median(ratios));
  }
  return out + "\n\n" + bullets + "\n";
}

}  // namespace afmpc::report_detail
