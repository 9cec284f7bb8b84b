// The cyclic-band solver (ftire/cyclic_band.h) against a dense LU.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "ftire/cyclic_band.h"

namespace {

using ftire::CyclicBandSolver;

// A random non-symmetric cyclic-band matrix: band entries and wrap-around entries of a ring
// whose node i couples i +- k; diagonal weight `diag` sets how far from singular it is.
void fill(CyclicBandSolver& s, unsigned seed, double diag) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = s.size(), w = s.half_bandwidth();
  s.set_zero();
  for (int r = 0; r < n; ++r)
    for (int d = -w; d <= w; ++d) {
      const int c = ((r + d) % n + n) % n;
      s.add(r, c, u(rng) + (d == 0 ? diag : 0.0));
    }
}

TEST(CyclicBand, SolvesLikeDenseLU) {
  // Random right-hand sides; both are backward-stable direct methods on a well-conditioned
  // matrix (cond ~ 10-100), so they agree to ~1e-13 relative; 1e-11 leaves room.
  for (int n : {20, 76, 250, 500}) {
    const int w = std::min(19, n / 4);
    CyclicBandSolver s(n, w);
    fill(s, 3u + static_cast<unsigned>(n), 3.0 * w);
    const Eigen::MatrixXd a = s.dense();
    ASSERT_TRUE(s.factorize());
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    const Eigen::VectorXd x = s.solve(b);
    const Eigen::VectorXd x_ref = a.partialPivLu().solve(b);
    EXPECT_LT((x - x_ref).norm() / x_ref.norm(), 1e-11) << "n " << n;
    EXPECT_LT((a * x - b).norm() / b.norm(), 1e-11) << "n " << n;
  }
}

TEST(CyclicBand, PivotsWhereTheDiagonalIsSmall) {
  // A weak diagonal (0.1 against off-diagonals of 1) needs row interchanges; without them the
  // elimination would lose many digits. The residual stays at round-off (1e-9 allows the
  // condition number of such a random matrix, ~1e3 - 1e4).
  CyclicBandSolver s(200, 10);
  fill(s, 17u, 0.1);
  const Eigen::MatrixXd a = s.dense();
  ASSERT_TRUE(s.factorize());
  const Eigen::VectorXd b = Eigen::VectorXd::Random(200);
  EXPECT_LT((a * s.solve(b) - b).norm() / b.norm(), 1e-9);
}

TEST(CyclicBand, RejectsEntriesOutsideTheCyclicBand) {
  CyclicBandSolver s(100, 5);
  EXPECT_THROW(s.add(0, 50, 1.0), std::out_of_range);
  EXPECT_NO_THROW(s.add(0, 97, 1.0));  // wrap-around corner
  EXPECT_NO_THROW(s.add(98, 1, 1.0));
  EXPECT_THROW(CyclicBandSolver(10, 5), std::invalid_argument);
}

TEST(CyclicBand, ReportsASingularMatrix) {
  CyclicBandSolver s(40, 3);
  s.set_zero();  // all zero
  EXPECT_FALSE(s.factorize());
}

}  // namespace
