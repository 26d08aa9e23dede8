// The `metrics` block: what the settling time and the after-transient RMSE measure.
#include <array>
#include <cmath>
#include <string>

#include "afmpc/model/format_number.hpp"
#include "block_readers.hpp"

namespace afmpc::io::detail {
namespace {

/// `channels` is one name or a non-empty list of distinct names of phi, theta, psi.
std::array<bool, kOutputDim> read_settling_channels(const Field& c) {
  std::array<bool, kOutputDim> selected{false, false, false};
  const auto select = [&](const Field& e) {
    const std::string name = e.as_choice({"phi", "theta", "psi"});
    const std::size_t i = name == "phi" ? 0 : name == "theta" ? 1 : 2;
    if (selected[i]) e.fail("'" + name + "' is listed twice");
    selected[i] = true;
  };
  if (c.is_sequence()) {
    if (c.sequence_size() == 0) c.fail("expected at least one of phi, theta, psi, got an empty list");
    for (std::size_t i = 0; i < c.sequence_size(); ++i) select(c.element(i));
  } else {
    select(c);
  }
  return selected;
}

void read_settling(const Field& st, SettlingOptions& settling) {
  st.expect_map({"channels", "band_rad"});
  if (const Field c = st.child("channels"); c.defined()) settling.channels = read_settling_channels(c);
  if (const Field b = st.child("band_rad"); b.defined()) {
    settling.band_rad = b.as_number();
    if (settling.band_rad < 0.0)
      b.fail("out of range: got " + format_number(settling.band_rad) + " (allowed: >= 0)");
  }
}

}  // namespace

/// `metrics: {settling: {channels: [phi, theta], band_rad: 0.05}, transient_s: 2}`; every key is
/// optional (defaults: phi, 0.05 rad, 0 s). 0 <= transient_s < duration_s (checked once
/// duration_s is itself valid).
void read_metrics(const Field& root, ScenarioDraft& draft) {
  const Field f = root.child("metrics");
  if (!f.defined()) return;
  MetricsConfig& m = draft.scenario.metrics;
  const double duration_s = draft.scenario.duration_s;
  f.expect_map({"settling", "transient_s"});
  if (const Field st = f.child("settling"); st.defined()) read_settling(st, m.settling);
  if (const Field t = f.child("transient_s"); t.defined()) {
    m.transient_s = t.as_number();
    const bool duration_valid = std::isfinite(duration_s) && duration_s > 0.0;
    if (m.transient_s < 0.0 || (duration_valid && m.transient_s >= duration_s)) {
      t.fail("out of range: got " + format_number(m.transient_s) +
             " (allowed: 0 <= transient_s < duration_s = " + format_number(duration_s) + ")");
    }
  }
}

}  // namespace afmpc::io::detail
