#pragma once
/// Fixed delays of whole samples: measurement latency and the computation delay (issue 14).
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "afmpc/model/parameter_error.hpp"
#include "afmpc/model/types.hpp"

namespace afmpc {

/// y_k = x_{k-n} for a fixed n >= 0 samples, with y_k = fill for k < n.
///
/// A ring buffer of n values allocated at construction; shift() is called once per sample with
/// x_k and returns y_k. The fill is either given, or (hold-first) the first input x_0 itself:
/// then the output holds x_0 until x_0 itself comes out at k = n. n = 0 is the identity.
template <class T>
class DelayLine {
 public:
  /// A delay of `samples` whose output before sample n is the first input (hold-first).
  /// Throws ParameterError("samples", ...) when samples < 0.
  explicit DelayLine(long samples) : ring_(checked(samples)) {}
  /// A delay of `samples` whose output before sample n is `fill`.
  DelayLine(long samples, const T& fill) : ring_(checked(samples)), given_fill_(fill), fill_(fill) {}

  /// y_k for the input x_k of sample k. Allocation-free.
  T shift(const T& input) noexcept {
    if (ring_.empty()) return input;
    if (count_ == 0 && !given_fill_) fill_ = input;
    T output = count_ >= ring_.size() ? ring_[next_] : fill_;
    ring_[next_] = input;
    next_ = next_ + 1 == ring_.size() ? 0 : next_ + 1;
    if (count_ < ring_.size()) ++count_;
    return output;
  }

  /// Back to sample 0 (the buffer's contents are forgotten).
  void reset() noexcept {
    count_ = 0;
    next_ = 0;
    if (given_fill_) fill_ = *given_fill_;
  }

  /// n, the delay in samples.
  [[nodiscard]] long samples() const noexcept { return static_cast<long>(ring_.size()); }

 private:
  static std::size_t checked(long samples) {
    if (samples < 0) throw ParameterError("samples", ">= 0", "got " + std::to_string(samples));
    return static_cast<std::size_t>(samples);
  }

  std::vector<T> ring_;
  std::optional<T> given_fill_;
  T fill_{};
  std::size_t count_ = 0;  ///< inputs seen, up to n
  std::size_t next_ = 0;   ///< the slot of x_{k-n} and of x_k
};

/// The computation delay of issue 14: the command computed at sample k, from the measurement of
/// t_k, is applied during [t_{k+1}, t_{k+2}) - as on a flight computer that writes the actuators
/// at the next timer tick - instead of during [t_k, t_{k+1}).
/// During the first interval [t_0, t_1) the initial command is applied (zero torque by default).
class CommandDelay {
 public:
  /// Throws ParameterError("initial_command", "finite", ...) for a non-finite command.
  explicit CommandDelay(const Input& initial_command = Input::Zero()) : line_(1, checked(initial_command)) {}

  /// The command to apply during [t_k, t_{k+1}) when `computed` is the controller's u_k:
  /// u_{k-1}, or the initial command at k = 0. Allocation-free.
  Input apply(const Input& computed) noexcept { return line_.shift(computed); }
  /// Back to sample 0 (the next apply() returns the initial command).
  void reset() noexcept { line_.reset(); }

 private:
  static Input checked(const Input& u) {
    if (!u.allFinite()) throw ParameterError("initial_command", "finite", "a component is NaN or infinite");
    return u;
  }

  DelayLine<Input> line_;
};

}  // namespace afmpc
