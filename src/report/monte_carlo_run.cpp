#include "afmpc/report/monte_carlo_run.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "afmpc/io/config_error.hpp"
#include "afmpc/io/scenario_file.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/report/scenario_runner.hpp"
#include "afmpc/version.hpp"

namespace afmpc {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kPartialFormat = "afmpc-montecarlo-partial-v1";
constexpr const char* kChannelNames[3] = {"phi", "theta", "psi"};

Json vector_json(const auto& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(v(i));
  return out;
}

}  // namespace

std::string hex64(std::uint64_t value) {
  char buffer[24];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(value));
  return buffer;
}

long shard_size(long items, int index, int count) {
  return items > index ? (items - index + count - 1) / count : 0;
}

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

ChannelStats channel_stats(const std::vector<double>& values) {
  if (values.empty()) throw ParameterError("values", "at least one value", "got none");
  const std::size_t n = values.size();
  ChannelStats s;
  double sum = 0.0;
  for (double v : values) sum += v;
  s.mean = sum / static_cast<double>(n);
  double squares = 0.0;
  for (double v : values) squares += (v - s.mean) * (v - s.mean);
  s.std = n > 1 ? std::sqrt(squares / static_cast<double>(n - 1)) : 0.0;
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  s.min = sorted.front();
  s.max = sorted.back();
  // Nearest rank: the ceil(0.95 n)-th smallest, computed in integers (95 n / 100 rounded up).
  const std::size_t rank = std::max<std::size_t>(1, (95 * n + 99) / 100);
  s.p95 = sorted[rank - 1];
  return s;
}

void run_shard_items(long count, const MonteCarloOptions& options, const std::function<void(long)>& run) {
  std::atomic<long> done{0};
  std::mutex progress_mutex;
  const auto body = [&](const oneapi::tbb::blocked_range<long>& range) {
    for (long j = range.begin(); j != range.end(); ++j) {
      run(j);
      const long finished = ++done;
      if (options.progress) {
        const std::lock_guard lock(progress_mutex);
        options.progress(finished, count);
      }
    }
  };
  oneapi::tbb::task_arena arena(options.jobs > 0 ? options.jobs : oneapi::tbb::task_arena::automatic);
  arena.execute([&] { oneapi::tbb::parallel_for(oneapi::tbb::blocked_range<long>(0, count, 1), body); });
}

MonteCarloPlan plan_monte_carlo(const Scenario& scenario, const MonteCarloOptions& options) {
  MonteCarloPlan plan;
  plan.draws = options.draws > 0 ? options.draws : scenario.monte_carlo.draws;
  if (options.draws < 0 || options.draws > MonteCarloConfig::kMaxDraws) {
    throw ParameterError("draws", "1 .. 10000000", "got " + std::to_string(options.draws));
  }
  if (plan.draws <= 0) {
    throw ParameterError("draws", "1 .. 10000000",
                         "the scenario's monte_carlo block sets no draw count and none was given");
  }
  if (options.shard_count < 1) {
    throw ParameterError("shard", "I/K with K >= 1", "got K = " + std::to_string(options.shard_count));
  }
  if (options.shard_index < 0 || options.shard_index >= options.shard_count) {
    throw ParameterError(
        "shard", "I/K with 0 <= I < K",
        "got " + std::to_string(options.shard_index) + "/" + std::to_string(options.shard_count));
  }
  if (options.jobs < 0)
    throw ParameterError("jobs", ">= 0 (0: every core)", "got " + std::to_string(options.jobs));
  plan.seed = options.seed_given ? options.seed : scenario.seed;
  plan.controllers = scenario.select_controllers(options.controllers);  // scenario order, each once
  Scenario effective = scenario;
  effective.seed = plan.seed;
  effective.monte_carlo.draws = plan.draws;
  plan.scenario_hash = fnv1a64(io::scenario_to_yaml(effective));
  return plan;
}

MonteCarloPartial run_monte_carlo_shard(const Scenario& scenario, const MonteCarloOptions& options) {
  const MonteCarloPlan plan = plan_monte_carlo(scenario, options);
  MonteCarloPartial partial;
  partial.scenario_name = scenario.name;
  partial.scenario_hash = plan.scenario_hash;
  partial.seed = plan.seed;
  partial.draws = plan.draws;
  partial.shard_index = options.shard_index;
  partial.shard_count = options.shard_count;
  std::vector<std::string> labels;
  for (const ControllerSpec* spec : plan.controllers) labels.push_back(spec->label);
  partial.controllers = labels;

  const long count = shard_size(plan.draws, options.shard_index, options.shard_count);
  partial.results.resize(static_cast<std::size_t>(count));
  run_shard_items(count, options, [&](long j) {
    const long index = options.shard_index + j * options.shard_count;
    DrawResult& result = partial.results[static_cast<std::size_t>(j)];
    result.draw = make_draw(scenario, plan.seed, index);
    const Scenario drawn = apply_draw(scenario, result.draw);
    for (const io::RunRecord& run : run_scenario(drawn, labels)) result.rmse.push_back(run.metrics.rmse);
  });
  return partial;
}

void require_every_shard(const std::set<int>& present, int count) {
  if (static_cast<int>(present.size()) == count) return;
  std::string missing;
  for (int k = 0; k < count; ++k) {
    if (!present.contains(k)) missing += (missing.empty() ? "" : ", ") + std::to_string(k);
  }
  throw io::ConfigError("merge: shards missing of " + std::to_string(count) + ": " + missing);
}

MonteCarloPartial merge_partials(const std::vector<MonteCarloPartial>& partials) {
  if (partials.empty()) throw io::ConfigError("merge: no partial results given");
  const MonteCarloPartial& first = partials.front();
  const auto differ = [&](const std::string& what, const std::string& a, const std::string& b, int i) {
    throw io::ConfigError("merge: partial " + std::to_string(i) + " (shard " +
                          std::to_string(partials[static_cast<std::size_t>(i)].shard_index) + "/" +
                          std::to_string(partials[static_cast<std::size_t>(i)].shard_count) + ") has " +
                          what + " " + b + " but the first partial has " + a +
                          ": they are not shards of one campaign");
  };
  std::set<int> shards;
  for (std::size_t i = 0; i < partials.size(); ++i) {
    const MonteCarloPartial& p = partials[i];
    const int n = static_cast<int>(i);
    if (p.scenario_hash != first.scenario_hash)
      differ("scenario hash", hex64(first.scenario_hash), hex64(p.scenario_hash), n);
    if (p.seed != first.seed) differ("seed", std::to_string(first.seed), std::to_string(p.seed), n);
    if (p.draws != first.draws) differ("draw count", std::to_string(first.draws), std::to_string(p.draws), n);
    if (p.shard_count != first.shard_count)
      differ("shard count", std::to_string(first.shard_count), std::to_string(p.shard_count), n);
    if (p.controllers != first.controllers) differ("another controller list", "", "", n);
    if (p.shard_index < 0 || p.shard_index >= p.shard_count) {
      throw io::ConfigError("merge: partial " + std::to_string(i) + " has shard " +
                            std::to_string(p.shard_index) + "/" + std::to_string(p.shard_count) +
                            ", outside 0 .. K-1");
    }
    if (!shards.insert(p.shard_index).second) {
      throw io::ConfigError("merge: shard " + std::to_string(p.shard_index) + "/" +
                            std::to_string(p.shard_count) + " is given twice");
    }
    const long expected = shard_size(p.draws, p.shard_index, p.shard_count);
    bool exact = static_cast<long>(p.results.size()) == expected;
    for (long j = 0; exact && j < expected; ++j) {
      const DrawResult& r = p.results[static_cast<std::size_t>(j)];
      exact = r.draw.index == p.shard_index + j * p.shard_count && r.rmse.size() == p.controllers.size();
    }
    if (!exact) {
      throw io::ConfigError("merge: shard " + std::to_string(p.shard_index) + "/" +
                            std::to_string(p.shard_count) + " does not hold exactly its " +
                            std::to_string(expected) +
                            " draws (index % K == I, ascending) with one result per controller");
    }
  }
  require_every_shard(shards, first.shard_count);
  MonteCarloPartial merged = first;
  merged.shard_index = 0;
  merged.shard_count = 1;
  merged.results.assign(static_cast<std::size_t>(first.draws), DrawResult{});
  for (const MonteCarloPartial& p : partials) {
    for (const DrawResult& r : p.results) merged.results[static_cast<std::size_t>(r.draw.index)] = r;
  }
  return merged;
}

MonteCarloSummary summarise(const MonteCarloPartial& complete) {
  if (complete.shard_count != 1 || static_cast<long>(complete.results.size()) != complete.draws) {
    throw io::ConfigError("summarise: the result holds " + std::to_string(complete.results.size()) + " of " +
                          std::to_string(complete.draws) + " draws (merge every shard first)");
  }
  MonteCarloSummary summary;
  summary.scenario_name = complete.scenario_name;
  summary.scenario_hash = complete.scenario_hash;
  summary.seed = complete.seed;
  summary.draws = complete.draws;
  summary.results = complete.results;
  for (std::size_t c = 0; c < complete.controllers.size(); ++c) {
    ControllerMonteCarlo controller;
    controller.label = complete.controllers[c];
    for (const DrawResult& r : complete.results) controller.per_draw_rmse.push_back(r.rmse.at(c));
    for (int ch = 0; ch < 3; ++ch) {
      std::vector<double> values;
      for (const Output& rmse : controller.per_draw_rmse) values.push_back(rmse(ch));
      controller.rmse[static_cast<std::size_t>(ch)] = channel_stats(values);
    }
    summary.controllers.push_back(std::move(controller));
  }
  return summary;
}

MonteCarloSummary run_monte_carlo(const Scenario& scenario, const MonteCarloOptions& options) {
  MonteCarloOptions whole = options;
  whole.shard_index = 0;
  whole.shard_count = 1;
  return summarise(run_monte_carlo_shard(scenario, whole));
}

// ---- files ---------------------------------------------------------------------------------

std::string partial_file_name(int shard_index, int shard_count) {
  return "partial-" + std::to_string(shard_index) + "-of-" + std::to_string(shard_count) + ".json";
}

std::string partial_json(const MonteCarloPartial& p) {
  Json j;
  j["format"] = kPartialFormat;
  j["version"] = kVersion;
  j["scenario"] = p.scenario_name;
  j["scenario_hash"] = hex64(p.scenario_hash);
  j["seed"] = p.seed;
  j["draws"] = p.draws;
  j["shard_index"] = p.shard_index;
  j["shard_count"] = p.shard_count;
  j["controllers"] = p.controllers;
  Json results = Json::array();
  for (const DrawResult& r : p.results) {
    Json d;
    d["index"] = r.draw.index;
    d["seed"] = r.draw.seed;
    d["inertia_scale"] = vector_json(r.draw.inertia_scale);
    d["mass_scale"] = r.draw.mass_scale;
    d["thrust_coefficient_scale"] = r.draw.thrust_coefficient_scale;
    d["disturbance_amplitude_scale"] = r.draw.disturbance_amplitude_scale;
    d["disturbance_phase_rad"] = r.draw.disturbance_phase_rad;
    d["initial_state"] = vector_json(r.draw.initial_state);
    Json rmse = Json::array();
    for (const Output& o : r.rmse) rmse.push_back(vector_json(o));
    d["rmse"] = rmse;
    results.push_back(d);
  }
  j["results"] = results;
  return j.dump(1) + "\n";
}

MonteCarloPartial parse_partial_json(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw io::ConfigError(source + ": not valid JSON: " + e.what());
  }
  try {
    if (!j.is_object() || j.value("format", "") != kPartialFormat) {
      throw io::ConfigError(source + ": not an afmpc Monte Carlo partial result (format " + kPartialFormat +
                            ")");
    }
    MonteCarloPartial p;
    p.scenario_name = j.at("scenario").get<std::string>();
    p.scenario_hash = std::stoull(j.at("scenario_hash").get<std::string>(), nullptr, 16);
    p.seed = j.at("seed").get<std::uint64_t>();
    p.draws = j.at("draws").get<long>();
    p.shard_index = j.at("shard_index").get<int>();
    p.shard_count = j.at("shard_count").get<int>();
    p.controllers = j.at("controllers").get<std::vector<std::string>>();
    for (const Json& d : j.at("results")) {
      DrawResult r;
      r.draw.index = d.at("index").get<long>();
      r.draw.seed = d.at("seed").get<std::uint64_t>();
      for (int i = 0; i < 3; ++i) r.draw.inertia_scale(i) = d.at("inertia_scale").at(i).get<double>();
      r.draw.mass_scale = d.at("mass_scale").get<double>();
      r.draw.thrust_coefficient_scale = d.at("thrust_coefficient_scale").get<double>();
      r.draw.disturbance_amplitude_scale = d.at("disturbance_amplitude_scale").get<double>();
      r.draw.disturbance_phase_rad = d.at("disturbance_phase_rad").get<double>();
      for (int i = 0; i < kStateDim; ++i) r.draw.initial_state(i) = d.at("initial_state").at(i).get<double>();
      for (const Json& o : d.at("rmse"))
        r.rmse.emplace_back(o.at(0).get<double>(), o.at(1).get<double>(), o.at(2).get<double>());
      p.results.push_back(std::move(r));
    }
    return p;
  } catch (const Json::exception& e) {
    throw io::ConfigError(source + ": malformed partial result: " + e.what());
  } catch (const std::logic_error& e) {
    throw io::ConfigError(source + ": malformed partial result: " + e.what());
  }
}

std::string summary_json(const MonteCarloSummary& s) {
  Json j;
  j["scenario"] = s.scenario_name;
  j["version"] = kVersion;
  j["scenario_hash"] = hex64(s.scenario_hash);
  j["seed"] = s.seed;
  j["draws"] = s.draws;
  j["statistics"] =
      "per RMSE channel over the draws: mean, p95 = nearest rank (the ceil(0.95 n)-th smallest), "
      "min, max, std = sample standard deviation (n - 1)";
  Json controllers = Json::array();
  for (const ControllerMonteCarlo& c : s.controllers) {
    Json entry;
    entry["label"] = c.label;
    for (int ch = 0; ch < 3; ++ch) {
      const ChannelStats& st = c.rmse[static_cast<std::size_t>(ch)];
      entry["rmse_rad"][kChannelNames[ch]] = {
          {"mean", st.mean}, {"p95", st.p95}, {"min", st.min}, {"max", st.max}, {"std", st.std}};
    }
    controllers.push_back(entry);
  }
  j["controllers"] = controllers;
  return j.dump(2) + "\n";
}

std::string draws_csv(const MonteCarloSummary& s) {
  std::ostringstream out;
  out << "draw,seed,inertia_scale_xx,inertia_scale_yy,inertia_scale_zz,mass_scale,thrust_coefficient_scale,"
         "disturbance_amplitude_scale,"
         "disturbance_phase_rad,x0_phi,x0_p,x0_theta,x0_q,x0_psi,x0_r";
  for (const ControllerMonteCarlo& c : s.controllers) {
    for (const char* ch : kChannelNames) out << "," << c.label << "_rmse_" << ch;
  }
  out << "\n";
  for (const DrawResult& r : s.results) {
    out << r.draw.index << "," << r.draw.seed;
    for (int i = 0; i < 3; ++i) out << "," << format_number(r.draw.inertia_scale(i));
    out << "," << format_number(r.draw.mass_scale) << "," << format_number(r.draw.thrust_coefficient_scale)
        << "," << format_number(r.draw.disturbance_amplitude_scale) << ","
        << format_number(r.draw.disturbance_phase_rad);
    for (int i = 0; i < kStateDim; ++i) out << "," << format_number(r.draw.initial_state(i));
    for (const Output& o : r.rmse) {
      for (int ch = 0; ch < 3; ++ch) out << "," << format_number(o(ch));
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace afmpc
