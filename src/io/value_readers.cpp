#include "value_readers.hpp"

#include <limits>
#include <set>
#include <string>

namespace afmpc::io::detail {

Eigen::Vector3d read_vector3(const Field& f) {
  if (f.is_scalar()) return Eigen::Vector3d::Constant(f.as_number());
  if (f.sequence_size() != 3)
    f.fail("expected 3 numbers or one number, got a list of " + std::to_string(f.sequence_size()));
  return {f.element(0).as_number(), f.element(1).as_number(), f.element(2).as_number()};
}

double read_number_or_off(const Field& f) {
  if (!f.is_scalar()) return f.as_number();  // the number reader's message for a list or map
  const std::string text = f.as_string();
  if (text == "off") return std::numeric_limits<double>::infinity();
  static const std::set<std::string> infinity = {".inf",  ".Inf", ".INF", "+.inf",   "+.Inf",
                                                 "+.INF", "inf",  "+inf", "infinity"};
  if (infinity.count(text) != 0)
    f.fail("expected a number or off, got " + text + " (write off for infinity)");
  return f.as_number();
}

std::vector<double> read_number_list(const Field& f) {
  std::vector<double> out;
  for (std::size_t i = 0; i < f.sequence_size(); ++i) out.push_back(f.element(i).as_number());
  return out;
}

State read_state(const Field& f) {
  if (f.sequence_size() != kStateDim) {
    f.fail("expected 6 numbers [phi, p, theta, q, psi, r], got " + std::to_string(f.sequence_size()));
  }
  State x;
  for (int i = 0; i < kStateDim; ++i) x(i) = f.element(static_cast<std::size_t>(i)).as_number();
  return x;
}

}  // namespace afmpc::io::detail
