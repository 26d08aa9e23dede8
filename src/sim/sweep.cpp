#include "afmpc/sim/sweep.hpp"

#include <cmath>
#include <random>
#include <set>

#include "afmpc/model/format_number.hpp"
#include "afmpc/model/parameter_error.hpp"
#include "afmpc/sim/monte_carlo.hpp"

namespace afmpc {
namespace {

void validate_range(const SweepRange& r, const std::string& field) {
  if (!std::isfinite(r.min)) throw ParameterError(field + ".min", "finite", "got " + format_number(r.min));
  if (!std::isfinite(r.max)) throw ParameterError(field + ".max", "finite", "got " + format_number(r.max));
  if (r.max < r.min) {
    throw ParameterError(field + ".max", ">= min (" + format_number(r.min) + ")",
                         "got " + format_number(r.max));
  }
  if (r.log && r.min <= 0.0) {
    throw ParameterError(field + ".min", "> 0 (a log range)", "got " + format_number(r.min));
  }
  if (r.integer && std::ceil(r.min) > std::floor(r.max)) {
    throw ParameterError(field + ".max", "a range holding an integer (integer: true)",
                         "[" + format_number(r.min) + ", " + format_number(r.max) + "] holds none");
  }
}

}  // namespace

long SweepConfig::setting_count() const {
  long count = random_count > 0 ? random_count : 1;
  for (const SweepAxis& axis : grid) {
    const long n = static_cast<long>(axis.values.size());
    if (n > 0 && count > kMaxSettings / n + 1) return kMaxSettings + 1;  // saturate, no overflow
    count *= std::max(n, 1L);
  }
  return count;
}

std::vector<std::string> SweepConfig::keys() const {
  std::vector<std::string> out;
  for (const SweepAxis& axis : grid) out.push_back(axis.key);
  for (const SweepRange& range : random) out.push_back(range.key);
  return out;
}

void SweepConfig::validate() const {
  std::set<std::string> seen;
  const auto once = [&](const std::string& key, const std::string& field) {
    if (!seen.insert(key).second)
      throw ParameterError(field, "each key swept once", "'" + key + "' is swept twice");
  };
  for (std::size_t a = 0; a < grid.size(); ++a) {
    const std::string field = "grid[" + std::to_string(a) + "]";
    if (grid[a].values.empty())
      throw ParameterError(field + ".values", "at least one value", "the list is empty");
    once(grid[a].key, field + ".key");
  }
  if (random_count > 0 && random.empty())
    throw ParameterError("random.ranges", "at least one range", "the list is empty");
  if (!random.empty() && random_count <= 0)
    throw ParameterError("random.count", "1 .. 100000", "not set: how many draws per grid point");
  for (std::size_t i = 0; i < random.size(); ++i) {
    const std::string field = "random.ranges[" + std::to_string(i) + "]";
    validate_range(random[i], field);
    once(random[i].key, field + ".key");
  }
  if (setting_count() > kMaxSettings) {
    throw ParameterError(grid.empty() ? "random.count" : "grid", "at most 100000 settings",
                         "the grid's values times random.count make more than 100000");
  }
}

std::string sweep_value(const SweepRange& range, double u) {
  // min x exp(u ln(max / min)): exactly min at u = 0.
  double x = range.log ? range.min * std::exp(u * std::log(range.max / range.min))
                       : range.min + u * (range.max - range.min);
  x = std::clamp(x, range.min, range.max);  // exp(ln x) may land one ulp outside
  if (!range.integer) return format_number(x);
  const double rounded = std::clamp(std::round(x), std::ceil(range.min), std::floor(range.max));
  return std::to_string(static_cast<long long>(rounded));
}

SweepSetting make_setting(const SweepConfig& config, std::uint64_t random_seed, long index) {
  const long draws = config.random_count > 0 ? config.random_count : 1;
  SweepSetting setting(config.grid.size());
  long point = index / draws;
  for (std::size_t a = config.grid.size(); a-- > 0;) {
    const SweepAxis& axis = config.grid[a];
    const long n = static_cast<long>(axis.values.size());
    setting[a] = {axis.key, axis.values[static_cast<std::size_t>(point % n)]};
    point /= n;
  }
  std::mt19937_64 generator(
      draw_seed(splitmix64(random_seed ^ SweepConfig::kSweepSeedSalt), static_cast<std::uint64_t>(index)));
  for (const SweepRange& range : config.random)
    setting.push_back({range.key, sweep_value(range, unit_uniform(generator()))});
  return setting;
}

}  // namespace afmpc
