// The files of a sweep campaign (sweep_run.hpp): the partial JSON of a shard, the rows and the
// per-setting summary as CSV.
#include <nlohmann/json.hpp>
#include <sstream>

#include "afmpc/io/config_error.hpp"
#include "afmpc/model/format_number.hpp"
#include "afmpc/report/sweep_run.hpp"
#include "afmpc/version.hpp"

namespace afmpc {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kSweepPartialFormat = "afmpc-sweep-partial-v1";

/// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out;
  out.reserve(text.size() + 2);
  out.push_back('"');
  for (const char c : text) {
    if (c == '"') out.push_back('"');
    out.push_back(c);
  }
  out.push_back('"');
  return out;
}

void require_complete(const SweepPartial& p, const char* what) {
  if (p.shard_count != 1 || p.rows.size() != p.settings.size() * static_cast<std::size_t>(p.draws)) {
    throw io::ConfigError(std::string(what) + ": the result holds " + std::to_string(p.rows.size()) + " of " +
                          std::to_string(p.settings.size() * static_cast<std::size_t>(p.draws)) +
                          " items (merge every shard first)");
  }
}

/// "setting,<keys>" and a setting's "s,<values>".
std::string keys_header(const SweepPartial& p) {
  std::string out = "setting";
  for (const std::string& key : p.keys) out.append(",").append(csv_field(key));
  return out;
}
std::string setting_fields(const SweepPartial& p, long s) {
  std::string out = std::to_string(s);
  for (const SweepAssignment& a : p.settings[static_cast<std::size_t>(s)])
    out.append(",").append(csv_field(a.value));
  return out;
}

}  // namespace

std::string sweep_partial_json(const SweepPartial& p) {
  Json j;
  j["format"] = kSweepPartialFormat;
  j["version"] = kVersion;
  j["scenario"] = p.scenario_name;
  j["scenario_hash"] = hex64(p.scenario_hash);
  j["seed"] = p.seed;
  j["random_seed"] = p.random_seed;
  j["draws"] = p.draws;
  j["shard_index"] = p.shard_index;
  j["shard_count"] = p.shard_count;
  j["keys"] = p.keys;
  j["grid_keys"] = p.grid_keys;
  Json settings = Json::array();
  for (const SweepSetting& setting : p.settings) {
    Json values = Json::array();
    for (const SweepAssignment& a : setting) values.push_back(a.value);
    settings.push_back(values);
  }
  j["settings"] = settings;
  j["controllers"] = p.controllers;
  Json rows = Json::array();
  for (const SweepRow& r : p.rows) {
    rows.push_back(
        {{"setting", r.setting}, {"draw", r.draw}, {"draw_seed", r.draw_seed}, {"metrics", r.metrics}});
  }
  j["rows"] = rows;
  return j.dump(1) + "\n";
}

bool is_sweep_partial(const std::string& text) {
  return text.find(std::string("\"format\": \"") + kSweepPartialFormat + "\"") != std::string::npos;
}

SweepPartial parse_sweep_partial_json(const std::string& text, const std::string& source) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw io::ConfigError(source + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || j.value("format", "") != kSweepPartialFormat)
    throw io::ConfigError(source + ": not an afmpc sweep partial result (format " + kSweepPartialFormat +
                          ")");
  try {
    SweepPartial p;
    p.scenario_name = j.at("scenario").get<std::string>();
    p.scenario_hash = std::stoull(j.at("scenario_hash").get<std::string>(), nullptr, 16);
    p.seed = j.at("seed").get<std::uint64_t>();
    p.random_seed = j.at("random_seed").get<std::uint64_t>();
    p.draws = j.at("draws").get<long>();
    p.shard_index = j.at("shard_index").get<int>();
    p.shard_count = j.at("shard_count").get<int>();
    p.keys = j.at("keys").get<std::vector<std::string>>();
    p.grid_keys = j.at("grid_keys").get<std::size_t>();
    for (const Json& values : j.at("settings")) {
      SweepSetting setting;
      for (std::size_t k = 0; k < p.keys.size(); ++k)
        setting.push_back({p.keys[k], values.at(k).get<std::string>()});
      p.settings.push_back(std::move(setting));
    }
    p.controllers = j.at("controllers").get<std::vector<std::string>>();
    for (const Json& r : j.at("rows")) {
      p.rows.push_back({r.at("setting").get<long>(), r.at("draw").get<long>(),
                        r.at("draw_seed").get<std::uint64_t>(),
                        r.at("metrics").get<std::vector<SweepMetrics>>()});
    }
    return p;
  } catch (const Json::exception& e) {
    throw io::ConfigError(source + ": malformed sweep partial result: " + e.what());
  } catch (const std::logic_error& e) {
    throw io::ConfigError(source + ": malformed sweep partial result: " + e.what());
  }
}

std::string sweep_rows_csv(const SweepPartial& p) {
  require_complete(p, "sweep.csv");
  std::ostringstream out;
  out << "setting,draw,draw_seed";
  for (const std::string& key : p.keys) out << "," << csv_field(key);
  out << ",controller";
  for (const char* name : kSweepMetricNames) out << "," << name;
  out << "\n";
  for (const SweepRow& r : p.rows) {
    for (std::size_t c = 0; c < p.controllers.size(); ++c) {
      out << r.setting << "," << r.draw << "," << r.draw_seed;
      for (const SweepAssignment& a : p.settings[static_cast<std::size_t>(r.setting)])
        out << "," << csv_field(a.value);
      out << "," << csv_field(p.controllers[c]);
      for (const double v : r.metrics[c]) out << "," << format_number(v);
      out << "\n";
    }
  }
  return out.str();
}

std::string sweep_summary_csv(const SweepPartial& p) {
  require_complete(p, "sweep_summary.csv");
  std::ostringstream out;
  out << keys_header(p) << ",controller,draws";
  for (const char* name : kSweepMetricNames) out << "," << name << "_mean," << name << "_p95";
  out << "\n";
  for (std::size_t s = 0; s < p.settings.size(); ++s) {
    for (std::size_t c = 0; c < p.controllers.size(); ++c) {
      out << setting_fields(p, static_cast<long>(s)) << "," << csv_field(p.controllers[c]) << "," << p.draws;
      for (std::size_t m = 0; m < kSweepMetricCount; ++m) {
        std::vector<double> values;
        for (long d = 0; d < p.draws; ++d)
          values.push_back(
              p.rows[s * static_cast<std::size_t>(p.draws) + static_cast<std::size_t>(d)].metrics[c][m]);
        const ChannelStats stats = channel_stats(values);
        out << "," << format_number(stats.mean) << "," << format_number(stats.p95);
      }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace afmpc
