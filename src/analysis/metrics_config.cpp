#include "afmpc/analysis/metrics_config.hpp"

#include <fmt/format.h>

#include <cmath>

#include "afmpc/model/parameter_error.hpp"

namespace afmpc {

SettlingOptions::SettlingOptions(int channel, double band) : channels{false, false, false}, band_rad(band) {
  if (channel < 0 || channel >= kOutputDim)
    throw ParameterError("channels", "0, 1 or 2 (phi, theta, psi)", "got " + std::to_string(channel));
  channels[static_cast<std::size_t>(channel)] = true;
}

SettlingOptions::SettlingOptions(const std::array<bool, kOutputDim>& selected, double band)
    : channels(selected), band_rad(band) {}

void SettlingOptions::validate() const {
  if (!channels[0] && !channels[1] && !channels[2])
    throw ParameterError("channels", "at least one of phi, theta, psi", "got none");
  if (!std::isfinite(band_rad) || band_rad < 0.0)
    throw ParameterError("band_rad", ">= 0 and finite", "got " + format_number(band_rad));
}

std::string SettlingOptions::channel_list() const {
  std::string out;
  for (std::size_t c = 0; c < channels.size(); ++c) {
    if (!channels[c]) continue;
    if (!out.empty()) out += ", ";
    out += kOutputChannelNames[c];
  }
  return out;
}

std::string SettlingOptions::describe() const { return fmt::format("{} ±{} rad", channel_list(), band_rad); }

void MetricsConfig::validate() const {
  try {
    settling.validate();
  } catch (const ParameterError& e) {
    throw e.nested_in("settling");
  }
  if (!std::isfinite(transient_s) || transient_s < 0.0)
    throw ParameterError("transient_s", ">= 0 and finite", "got " + format_number(transient_s));
}

}  // namespace afmpc
