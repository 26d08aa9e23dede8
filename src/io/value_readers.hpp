#pragma once
// Internal to io: readers of the small value types that several scenario blocks share.
#include <vector>

#include "afmpc/model/types.hpp"
#include "yaml_field.hpp"

namespace afmpc::io::detail {

/// A 3-vector written as one number (every channel) or a list of 3 numbers.
Eigen::Vector3d read_vector3(const Field& f);

/// A number, or `off` for +infinity (a setting whose infinite value switches it off, such as a
/// filter cutoff); `.inf` is refused with a hint to write `off`, as every number must be finite.
double read_number_or_off(const Field& f);

/// A list of numbers (any length, each finite).
std::vector<double> read_number_list(const Field& f);

/// A state [phi, p, theta, q, psi, r]: a list of exactly 6 numbers.
State read_state(const Field& f);

}  // namespace afmpc::io::detail
