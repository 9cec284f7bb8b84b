#pragma once
// A direct solver for the cyclic-band matrices of ring structures (the FTire belt, DESIGN.md
// section 6 "Integration"): entries (r, c) with |r - c| <= w (the band, w = half bandwidth) plus
// the wrap-around corners that couple the first and the last w rows and columns, of a general
// (non-symmetric) matrix A.
//
// What it exploits. The first w unknowns (the "cut" through the ring) are ordered last in
// thought: with b = 0..w-1 the border and i = w..n-1 the inner unknowns,
//   A = [D R; C A_in],
// A_in is a plain band matrix (the cut removes the wrap-around), R and C are nonzero only next to
// the cut and in the corners. A_in is factorized by Gaussian elimination with partial pivoting
// inside the band (row interchanges widen the upper band to 2w, as in LAPACK's gbtrf),
// O(n w^2); then X = A_in^{-1} C (w band solves) and the Schur complement S = D - R X (w x w,
// dense LU). A solve is
//   y = A_in^{-1} b_i,  x_b = S^{-1} (b_b - R y),  x_i = y - X x_b,
// O(n w) per right-hand side. Everything is O(n) for a fixed w, against the fill-in of a general
// sparse LU on the wrapped pattern; the border costs w band solves per factorization (a
// Woodbury splitting of both corners would cost 2w).
#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCore>

#include <vector>

namespace ftire {

class CyclicBandSolver {
 public:
  /// n unknowns, half bandwidth w >= 1 with n >= 4 w (so band and corners do not overlap).
  CyclicBandSolver(int n, int half_bandwidth);

  int size() const { return n_; }
  int half_bandwidth() const { return w_; }

  void set_zero();
  /// A(r, c) += value; (r, c) must lie in the band or the corners (else std::out_of_range).
  void add(int r, int c, double value);
  /// A += scale * m for a sparse m whose entries lie in the band or corners.
  void add(const Eigen::SparseMatrix<double>& m, double scale);
  /// A += scale * diag(d).
  void add_diagonal(const Eigen::VectorXd& d, double scale);

  /// Factorizes the current A; false when a pivot of A_in or the Schur complement is zero (or
  /// not finite): A (or this splitting of it) is singular.
  bool factorize();
  /// x = A^{-1} b after a successful factorize().
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  /// The current A as a dense matrix (tests).
  Eigen::MatrixXd dense() const;

 private:
  double& band(int r, int c) { return rows_[static_cast<std::size_t>(r) * width_ + (c - r + w_)]; }
  double band(int r, int c) const {
    return rows_[static_cast<std::size_t>(r) * width_ + (c - r + w_)];
  }
  void band_solve(Eigen::Ref<Eigen::VectorXd> b) const;
  void band_solve_block(Eigen::MatrixXd& b) const;

  int n_, w_, width_;
  // rows of the band: row r holds the columns r - w .. r + 2w (2w above for the pivoting fill)
  std::vector<double> rows_, lu_;
  std::vector<double> multipliers_;  // l(k, j), j = 1..w
  std::vector<int> pivots_;
  std::vector<int> row_end_;  // last column of U's row r that can be nonzero
  Eigen::MatrixXd top_right_, bottom_left_;  // C_tr (w x w), C_bl (w x w)
  Eigen::MatrixXd d_, r_;  // the border's D (w x w) and R (w x (n - w))
  Eigen::MatrixXd x_;      // A_in^{-1} C ((n - w) x w)
  Eigen::PartialPivLU<Eigen::MatrixXd> capacitance_;  // of the Schur complement S
};

}  // namespace ftire
