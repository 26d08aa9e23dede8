// Computes the design data of the firmware's DO-AFMPC on the host (docs/embedded.md "Design
// data") and writes it as a C++ table that firmware/design.hpp turns into an MpcDesign: the
// discretised T-S rule models, the compensation gain K_d and the torque bounds, from
// QuadrotorParams::paper(), embedded::do_afmpc_config() and the recording's sample time, through
// design_mpc() (what MpcController's construction computes). Values are printed with 17
// significant digits: the double build reads them back exactly (tests/core/firmware_design_test.cpp
// checks the committed table against design_mpc()); the firmware rounds them to float.
//
// Usage: afmpc_firmware_design OUT_FILE  (the committed one: firmware/do_afmpc_design.inc)
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

#include "recordings.hpp"
#include "replay.hpp"

namespace {

std::string number(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

template <class Matrix>
void put_entries(std::ostream& out, const Matrix& m) {  // column-major, as Eigen stores it
  out << "{";
  for (Eigen::Index i = 0; i < m.size(); ++i)
    out << (i ? ", " : "") << number(static_cast<double>(m.data()[i]));
  out << "}";
}

// One rule's initialiser: {phi, theta, A, B, R}.
void put_rule(std::ostream& out, const afmpc::OperatingPoint& p, const afmpc::DiscreteAffineModel& m) {
  out << "    {" << number(p.phi_rad) << ", " << number(p.theta_rad);
  put_entries(out << ",\n     ", m.a);
  put_entries(out << ",\n     ", m.b);
  put_entries(out << ",\n     ", m.r);
  out << "},\n";
}

// The table's settings are those firmware/design.hpp assumes (one rate, the registry's "adaptive"
// rule, no timing to resolve): anything else is refused rather than written wrong.
bool supported(const afmpc::MpcConfig& config) {
  return config.prediction_step_samples == 1 && config.horizon.rule == "adaptive" && !config.timing.any() &&
         !(config.observer && config.observer->time_constant_s);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: afmpc_firmware_design OUT_FILE\n";
    return 2;
  }
  using namespace afmpc;
  const MpcConfig config = embedded::do_afmpc_config();
  if (!supported(config)) {
    std::cerr << "afmpc_firmware_design: do_afmpc_config() has settings the table does not hold "
                 "(prediction_step_samples 1, horizon rule adaptive, no durations)\n";
    return 1;
  }
  const double ts = embedded::recorded::do_afmpc().sample_time_s;
  const MpcDesign design = design_mpc(QuadrotorParams::paper(), ts, config).design;
  std::ofstream out(argv[1]);
  out << "// DO-AFMPC's design data (docs/embedded.md \"Design data\"), generated on the host by\n"
         "// afmpc_firmware_design (firmware/tools/design_tables.cpp): QuadrotorParams::paper(),\n"
         "// embedded::do_afmpc_config(), ts of tests/data/embedded/do_afmpc.inc. Do not edit.\n"
         "// Rule i: operating point (phi, theta) [rad], A (6 x 6) and B (6 x 3) column-major, R (6).\n";
  out << "inline constexpr double kSampleTime_s = " << number(ts) << ";\n";
  out << "inline constexpr Real kSigma_rad = " << number(design.model.sigma_rad()) << ";\n";
  out << "inline constexpr RuleData kRules[] = {\n";
  for (int i = 0; i < design.model.rule_count(); ++i)
    put_rule(out, design.model.operating_point(i), design.model.local_model(i));
  out << "};\n";
  out << "inline constexpr Real kCompensationGain[] = ";
  put_entries(out, design.compensation_gain);
  out << ";\n";
  out << "inline constexpr Real kTorqueBound_nm[] = ";
  put_entries(out, design.bounds.upper);
  out << ";\n";
  if (!out) {
    std::cerr << "afmpc_firmware_design: cannot write " << argv[1] << "\n";
    return 1;
  }
  return 0;
}
