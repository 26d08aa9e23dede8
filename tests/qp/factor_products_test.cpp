// The single stored factor J0 = L^-T (src/qp/factorization.hpp): every product the solver forms
// with a column of L^-1, read as a row of J0 with stride n, has the bits of the same product on an
// explicit L^-1 = J0' stored column by column (the second copy the solver kept before), for the
// compile-time orders 3 and 9 and the run-time factorisation.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <vector>

#include "../../src/qp/factorization.hpp"
#include "random_qp.hpp"

namespace afmpc::qp::detail {
namespace {

bool same_bits(Scalar a, Scalar b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Products of one random SPD H of order n through InverseFactors<N> (N = n or 0), against the
// formulas on the transposed copy X = L^-1: scale_copy and combine of its columns, the axpy sweep
// over its columns for a dense normal, dot<N>(m, m) of a sparse row's m, and a column's squares.
template <int N>
void check_products(int n, std::uint64_t seed) {
  test::Rng rng(seed);
  const Eigen::MatrixXd h = test::random_spd(rng, n, 0.1);
  std::vector<Scalar> j0(static_cast<std::size_t>(n * n), 0.0);
  std::vector<Scalar> norm2(static_cast<std::size_t>(n), 0.0);
  ASSERT_TRUE(factorize<N>(h.data(), n, 1e-12, FactorView{j0.data(), norm2.data()}));
  std::vector<Scalar> x(static_cast<std::size_t>(n * n));  // X = J0', column-major
  for (int c = 0; c < n; ++c)
    for (int r = 0; r < n; ++r)
      x[static_cast<std::size_t>(r + c * n)] = j0[static_cast<std::size_t>(c + r * n)];
  const InverseFactors<N> inverse{.j0 = j0.data(), .bound_norm2 = norm2.data(), .n = n};
  std::vector<Scalar> values(static_cast<std::size_t>(n));
  for (auto& v : values) v = rng.uniform(-2.0, 2.0);
  std::vector<Scalar> got(static_cast<std::size_t>(n));
  std::vector<Scalar> want(static_cast<std::size_t>(n));
  for (int p = 0; p < n; ++p) {
    const Scalar* xp = x.data() + p * n;
    // ||L^-1 e_p||^2: the run-time factorisation's dot of the column; U D U' sums the rows in order.
    const Scalar col2 = N == 0 ? dot<N>(xp, xp, n) : ordered_dot<N>(xp, xp, n);
    EXPECT_TRUE(same_bits(norm2[static_cast<std::size_t>(p)], col2)) << "||L^-1 e_p||^2, p = " << p;
    inverse.to_w_space(Normal{Normal::bound, p, p, -1.5, 0.0, nullptr}, got.data());
    scale_copy<N>(-1.5, xp, want.data(), n);
    for (int i = 0; i < n; ++i) EXPECT_TRUE(same_bits(got[i], want[i])) << "bound p = " << p << ", i = " << i;
    const int q = (p + 1) % n;
    const Scalar* xq = x.data() + q * n;
    inverse.to_w_space(Normal{Normal::sparse, p, q, 0.7, -1.3, nullptr}, got.data());
    combine<N>(xp, 0.7, xq, -1.3, want.data(), n);
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(same_bits(got[i], want[i])) << "sparse p = " << p << ", i = " << i;
    EXPECT_TRUE(same_bits(inverse.sparse_norm2(p, 0.7, q, -1.3), dot<N>(want.data(), want.data(), n)))
        << "sparse ||m||^2, p = " << p;
  }
  inverse.to_w_space(Normal{Normal::dense, 0, 0, 0.0, 0.0, values.data()}, got.data());
  for (int i = 0; i < n; ++i) want[i] = 0.0;
  for (int k = 0; k < n; ++k) axpy<N>(values[k], x.data() + k * n, want.data(), n);
  for (int i = 0; i < n; ++i) EXPECT_TRUE(same_bits(got[i], want[i])) << "dense, i = " << i;
}

TEST(QpFactorProducts, StridedRowsOfJ0GiveTheBitsOfStoredColumnsOfInverseL) {
  for (std::uint64_t trial = 0; trial < 20; ++trial) {
    const std::uint64_t seed = test::trial_seed(0x5eed0f4c7, trial);
    check_products<3>(3, seed);
    check_products<9>(9, seed);
    check_products<0>(9, seed);
    check_products<0>(2 + static_cast<int>(trial % 11), seed);
  }
}

}  // namespace
}  // namespace afmpc::qp::detail
