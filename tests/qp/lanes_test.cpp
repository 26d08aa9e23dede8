// The portable two-lane helpers of the QP solver (src/qp/lanes.hpp) against the native vector
// ones: every operation the kernels use gives the same bits, lane by lane, so a build with
// AFMPC_QP_PORTABLE (or for a target without SSE2) computes the same solutions.
#include "../../src/qp/lanes.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace afmpc::qp::detail {
namespace {

#if defined(AFMPC_QP_HAVE_VECTOR_LANES)

// Equal bit patterns; two NaNs count as equal (the solver never reads a NaN's payload).
bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void expect_same(native::Lanes2 v, portable::Lanes2 p, const char* what) {
  EXPECT_TRUE(same_bits(native::lane0(v), portable::lane0(p))) << what << " lane 0";
  EXPECT_TRUE(same_bits(native::lane1(v), portable::lane1(p))) << what << " lane 1";
}

// Special values (signed zeros, infinities, NaN, subnormals, extremes) and seeded random ones
// spread over many magnitudes.
std::vector<double> test_values() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> v = {0.0,
                           -0.0,
                           1.0,
                           -1.0,
                           inf,
                           -inf,
                           std::numeric_limits<double>::quiet_NaN(),
                           5e-324,
                           -5e-324,
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           1e-300,
                           1e300,
                           0.1,
                           1.0 / 3.0};
  std::mt19937_64 engine(19);
  for (int i = 0; i < 40; ++i) {
    const double unit = static_cast<double>(engine() >> 11) * 0x1.0p-53;
    const int exponent = static_cast<int>(engine() % 41) - 20;
    v.push_back((unit - 0.5) * std::ldexp(1.0, exponent));
  }
  return v;
}

TEST(QpLanes, PortableLanesGiveTheNativeBitsForEveryOperation) {
  const std::vector<double> values = test_values();
  for (const double a0 : values) {
    for (const double b0 : values) {
      // GIVEN pairs (a0, b0) and (b0, a0), as both implementations load them
      const std::array<double, 2> a_mem = {a0, b0};
      const std::array<double, 2> b_mem = {b0, a0};
      const native::Lanes2 na = native::load2(a_mem.data());
      const native::Lanes2 nb = native::load2(b_mem.data());
      const portable::Lanes2 pa = portable::load2(a_mem.data());
      const portable::Lanes2 pb = portable::load2(b_mem.data());
      // THEN every operation of the kernels agrees lane by lane
      expect_same(na + nb, pa + pb, "a + b");
      expect_same(na - nb, pa - pb, "a - b");
      expect_same(na * nb, pa * pb, "a * b");
      expect_same(na * b0, pa * b0, "a * s");
      expect_same(a0 * nb, a0 * pb, "s * b");
      native::Lanes2 nacc = na;
      portable::Lanes2 pacc = pa;
      nacc += nb;
      pacc += pb;
      expect_same(nacc, pacc, "a += b");
      expect_same(native::greater_of(na, nb), portable::greater_of(pa, pb), "greater_of");
      expect_same(native::magnitude(na), portable::magnitude(pa), "magnitude");
      EXPECT_EQ(native::positive_bits(na), portable::positive_bits(pa)) << a0 << " " << b0;
      EXPECT_EQ(native::nonzero_bits(na), portable::nonzero_bits(pa)) << a0 << " " << b0;
      std::array<double, 2> n_out{};
      std::array<double, 2> p_out{};
      native::store2(n_out.data(), na);
      portable::store2(p_out.data(), pa);
      EXPECT_TRUE(same_bits(n_out[0], p_out[0]) && same_bits(n_out[1], p_out[1]));
    }
  }
  expect_same(native::splat(0.25), portable::splat(0.25), "splat");
}

#endif

// Whichever implementation the solver was built with, its pairs sum as two accumulators do.
TEST(QpLanes, PairedSumEqualsTwoScalarAccumulators) {
  const std::array<double, 6> x = {1e16, 1.0, -1e16, 3.0, 0.5, -2.0};
  Lanes2 acc = splat(0.0);
  for (int i = 0; i + 1 < 6; i += 2) acc += load2(x.data() + i) * load2(x.data() + i);
  double even = 0.0;
  double odd = 0.0;
  for (int i = 0; i < 6; i += 2) {
    even += x[static_cast<std::size_t>(i)] * x[static_cast<std::size_t>(i)];
    odd += x[static_cast<std::size_t>(i) + 1] * x[static_cast<std::size_t>(i) + 1];
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(lane0(acc)), std::bit_cast<std::uint64_t>(even));
  EXPECT_EQ(std::bit_cast<std::uint64_t>(lane1(acc)), std::bit_cast<std::uint64_t>(odd));
}

}  // namespace
}  // namespace afmpc::qp::detail
