// Cyclic-band direct solver (ftire/cyclic_band.h).
#include "ftire/cyclic_band.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ftire {

CyclicBandSolver::CyclicBandSolver(int n, int half_bandwidth)
    : n_(n), w_(half_bandwidth), width_(3 * half_bandwidth + 1) {
  if (w_ < 1 || n_ < 4 * w_)
    throw std::invalid_argument("CyclicBandSolver: needs w >= 1 and n >= 4 w");
  rows_.assign(static_cast<std::size_t>(n_) * width_, 0.0);
  multipliers_.assign(static_cast<std::size_t>(n_) * w_, 0.0);
  pivots_.assign(static_cast<std::size_t>(n_), 0);
  top_right_ = Eigen::MatrixXd::Zero(w_, w_);
  bottom_left_ = Eigen::MatrixXd::Zero(w_, w_);
}

void CyclicBandSolver::set_zero() {
  std::fill(rows_.begin(), rows_.end(), 0.0);
  top_right_.setZero();
  bottom_left_.setZero();
}

void CyclicBandSolver::add(int r, int c, double value) {
  if (std::abs(r - c) <= w_) {
    band(r, c) += value;
  } else if (r < w_ && c >= n_ - w_) {
    top_right_(r, c - (n_ - w_)) += value;
  } else if (r >= n_ - w_ && c < w_) {
    bottom_left_(r - (n_ - w_), c) += value;
  } else {
    throw std::out_of_range("CyclicBandSolver: entry (" + std::to_string(r) + ", " +
                            std::to_string(c) + ") is outside the cyclic band");
  }
}

void CyclicBandSolver::add(const Eigen::SparseMatrix<double>& m, double scale) {
  for (int c = 0; c < m.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(m, c); it; ++it)
      add(static_cast<int>(it.row()), static_cast<int>(it.col()), scale * it.value());
}

void CyclicBandSolver::add_diagonal(const Eigen::VectorXd& d, double scale) {
  for (int r = 0; r < n_; ++r) band(r, r) += scale * d(r);
}

bool CyclicBandSolver::factorize() {
  // Gaussian elimination of B with partial pivoting inside the band. Row r of lu_ holds the
  // columns r - w .. r + 2w; an interchange of rows k and p (k <= p <= k + w) moves the columns
  // k .. k + 2w, which both rows hold.
  lu_ = rows_;
  const auto at = [&](int r, int c) -> double& {
    return lu_[static_cast<std::size_t>(r) * width_ + (c - r + w_)];
  };
  for (int k = 0; k < n_; ++k) {
    const int last = std::min(n_ - 1, k + w_);
    int p = k;
    for (int r = k + 1; r <= last; ++r)
      if (std::abs(at(r, k)) > std::abs(at(p, k))) p = r;
    pivots_[static_cast<std::size_t>(k)] = p;
    const int c_end = std::min(n_ - 1, k + 2 * w_);
    if (p != k)
      for (int c = k; c <= c_end; ++c) std::swap(at(k, c), at(p, c));
    const double pivot = at(k, k);
    if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return false;
    for (int j = 1; k + j <= last; ++j) {
      const int r = k + j;
      const double m = at(r, k) / pivot;
      multipliers_[static_cast<std::size_t>(k) * w_ + (j - 1)] = m;
      at(r, k) = 0.0;
      if (m == 0.0) continue;
      for (int c = k + 1; c <= c_end; ++c) at(r, c) -= m * at(k, c);
    }
  }
  // Woodbury for the corners: U = [E_1 C_tr, E_n C_bl], V = [E_n, E_1]
  z_ = Eigen::MatrixXd::Zero(n_, 2 * w_);
  z_.topLeftCorner(w_, w_) = top_right_;
  z_.bottomRightCorner(w_, w_) = bottom_left_;
  band_solve_block(z_);
  Eigen::MatrixXd s = Eigen::MatrixXd::Identity(2 * w_, 2 * w_);
  s.topRows(w_) += z_.bottomRows(w_);  // V^T Z: rows n - w .. n - 1 ...
  s.bottomRows(w_) += z_.topRows(w_);  // ... then rows 0 .. w - 1
  capacitance_.compute(s);
  const double det = capacitance_.determinant();
  return std::isfinite(det) && det != 0.0;
}

void CyclicBandSolver::band_solve(Eigen::Ref<Eigen::VectorXd> b) const {
  const auto at = [&](int r, int c) {
    return lu_[static_cast<std::size_t>(r) * width_ + (c - r + w_)];
  };
  // forward: the interchanges and multipliers in elimination order
  for (int k = 0; k < n_; ++k) {
    const int p = pivots_[static_cast<std::size_t>(k)];
    if (p != k) std::swap(b(k), b(p));
    const double bk = b(k);
    if (bk == 0.0) continue;
    const int last = std::min(n_ - 1, k + w_);
    for (int j = 1; k + j <= last; ++j)
      b(k + j) -= multipliers_[static_cast<std::size_t>(k) * w_ + (j - 1)] * bk;
  }
  // backward: U has the diagonal and 2w superdiagonals
  for (int k = n_ - 1; k >= 0; --k) {
    double s = b(k);
    const int c_end = std::min(n_ - 1, k + 2 * w_);
    for (int c = k + 1; c <= c_end; ++c) s -= at(k, c) * b(c);
    b(k) = s / at(k, k);
  }
}

void CyclicBandSolver::band_solve_block(Eigen::MatrixXd& b) const {
  // the same as band_solve on every column, row by row so that the inner loops run over the
  // right-hand sides (contiguous in a row-major copy)
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x = b;
  const auto at = [&](int r, int c) {
    return lu_[static_cast<std::size_t>(r) * width_ + (c - r + w_)];
  };
  for (int k = 0; k < n_; ++k) {
    const int p = pivots_[static_cast<std::size_t>(k)];
    if (p != k) x.row(k).swap(x.row(p));
    const int last = std::min(n_ - 1, k + w_);
    for (int j = 1; k + j <= last; ++j) {
      const double m = multipliers_[static_cast<std::size_t>(k) * w_ + (j - 1)];
      if (m != 0.0) x.row(k + j) -= m * x.row(k);
    }
  }
  for (int k = n_ - 1; k >= 0; --k) {
    const int c_end = std::min(n_ - 1, k + 2 * w_);
    for (int c = k + 1; c <= c_end; ++c) x.row(k) -= at(k, c) * x.row(c);
    x.row(k) /= at(k, k);
  }
  b = x;
}

Eigen::VectorXd CyclicBandSolver::solve(const Eigen::VectorXd& b) const {
  Eigen::VectorXd y = b;
  band_solve(y);
  Eigen::VectorXd vy(2 * w_);
  vy.head(w_) = y.tail(w_);
  vy.tail(w_) = y.head(w_);
  return y - z_ * capacitance_.solve(vy);
}

Eigen::MatrixXd CyclicBandSolver::dense() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_, n_);
  for (int r = 0; r < n_; ++r)
    for (int c = std::max(0, r - w_); c <= std::min(n_ - 1, r + w_); ++c) a(r, c) = band(r, c);
  a.topRightCorner(w_, w_) += top_right_;
  a.bottomLeftCorner(w_, w_) += bottom_left_;
  return a;
}

}  // namespace ftire
