#pragma once
/// The reference preview handed to a controller at each sample.
#include <cstddef>
#include <span>

#include "afmpc/model/types.hpp"

namespace afmpc {

/// r(t_k + j ts) for j = 0 .. size()-1: element 0 is the reference at the current sample t_k,
/// element j the reference j samples ahead (docs/experiments.md "Timing and conventions").
/// A non-owning view: the caller keeps the samples alive during step().
class ReferencePreview {
 public:
  ReferencePreview() = default;
  explicit ReferencePreview(std::span<const Output> samples) : samples_(samples) {}

  [[nodiscard]] std::size_t size() const noexcept { return samples_.size(); }
  /// r(t_k + j ts) [rad]; for j beyond the preview, the last available sample (held).
  [[nodiscard]] const Output& at(std::size_t j) const noexcept {
    return samples_[j < samples_.size() ? j : samples_.size() - 1];
  }
  [[nodiscard]] const Output& current() const noexcept { return samples_.front(); }
  [[nodiscard]] bool empty() const noexcept { return samples_.empty(); }

 private:
  std::span<const Output> samples_;
};

}  // namespace afmpc
