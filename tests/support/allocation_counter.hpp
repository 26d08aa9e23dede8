#pragma once
/// Counts global heap allocations, so tests can prove a hot call allocates nothing.
/// Usage: `AllocationCounter c; hot_call(); EXPECT_EQ(c.allocations(), 0);`
#include <cstddef>

namespace afmpc::test {

/// Number of calls to global operator new (all forms) since program start.
std::size_t global_allocation_count() noexcept;

/// Measures the allocations made between its construction and a call to allocations().
class AllocationCounter {
 public:
  AllocationCounter() noexcept : start_(global_allocation_count()) {}
  [[nodiscard]] std::size_t allocations() const noexcept { return global_allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace afmpc::test
