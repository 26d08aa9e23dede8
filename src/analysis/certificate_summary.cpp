// What a stability certificate certifies, in words: its headline, the vacuous-bound test and the
// number format of values judged against 1 (docs/stability.md "Headline and exit codes").
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "afmpc/analysis/certificate.hpp"

namespace afmpc {
namespace {

std::string fmt_g(double v) { return fmt::format("{:.4g}", v); }

}  // namespace

double StabilityCertificate::ultimate_bound() const {
  double worst = 0.0;
  for (const LoopCertificate* loop : {&nominal, &true_plant, &motor_lag})
    for (const VertexCertificate& v : loop->vertices)
      if (v.certified) worst = std::max(worst, v.ultimate_bound);
  return worst;
}

bool StabilityCertificate::vacuous() const { return certified() && ultimate_bound() >= kVacuousBound; }

std::string certificate_headline(const StabilityCertificate& c) {
  if (!c.certified()) return "NOT CERTIFIED (see the claims marked 'no')";
  const double bound = c.ultimate_bound();
  if (bound == 0.0) {
    return c.has_observer
               ? "CERTIFIED: asymptotically stable (unconstrained regulation loops; the disturbance "
                 "is constant or zero, d_rate = 0)"
               : "CERTIFIED: asymptotically stable (unconstrained regulation loops, no disturbance)";
  }
  const std::string input = c.has_observer ? fmt::format("d_rate <= {} N m/sample", fmt_g(c.disturbance_rate))
                                           : fmt::format("||d|| <= {} N m", fmt_g(c.disturbance_bound));
  std::string out =
      fmt::format("CERTIFIED: input-to-state stable, ultimate bound ||x|| <= {} (rad, rad/s) for {}",
                  fmt_g(bound), input);
  if (c.vacuous()) {
    out +=
        " (VACUOUS: larger than the attitude range pi/2 rad, so it proves boundedness and says nothing "
        "about precision)";
  }
  return out;
}

std::string format_near_one(double v) {
  const double distance = std::abs(1.0 - v);
  if (!std::isfinite(v) || distance == 0.0 || distance >= 0.1) return fmt_g(v);
  // Digits after the point: the zeros of |1 - v| after the point and 3 significant digits of it; as
  // significant digits (so no trailing zeros), one more for the leading 1 of a value above 1.
  const int decimals = static_cast<int>(std::floor(-std::log10(distance))) + 3;
  return fmt::format("{:.{}g}", v, std::min(decimals + (v >= 1.0 ? 1 : 0), 17));
}

}  // namespace afmpc
