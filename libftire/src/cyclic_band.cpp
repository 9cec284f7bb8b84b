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
  row_end_.assign(static_cast<std::size_t>(n_), 0);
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
  const int w = w_, m = n_ - w_;
  // The border: D = A(0:w, 0:w), R = A(0:w, w:n), C = A(w:n, 0:w) (band entries next to the
  // cut plus the wrap-around corners), read before the elimination moves rows.
  d_.resize(w, w);
  for (int r = 0; r < w; ++r)
    for (int c = 0; c < w; ++c) d_(r, c) = band(r, c);
  r_.setZero(w, m);
  x_.setZero(m, w);
  for (int r = 0; r < w; ++r)
    for (int c = w; c <= r + w; ++c) r_(r, c - w) = band(r, c);
  r_.rightCols(w) += top_right_;
  for (int r = w; r < 2 * w; ++r)
    for (int c = r - w; c < w; ++c) x_(r - w, c) = band(r, c);
  x_.bottomRows(w) += bottom_left_;

  // Gaussian elimination of the inner band A(w:n, w:n) with partial pivoting inside the band.
  // Row r of lu_ holds the columns r - w .. r + 2w; an interchange of rows k and p
  // (k <= p <= k + w) moves the columns k .. k + 2w, which both rows hold. Columns below w (the
  // border) are never touched. row_end_[r] is the last column row r can hold a nonzero in:
  // r + w for a band row, more only where an interchange brought in a lower row's entries (the
  // step matrices of the dynamic belt are dominated by their diagonal and are never
  // interchanged), so U's work is w, not 2w, columns per row when nothing is interchanged.
  lu_ = rows_;
  const auto at = [&](int r, int c) -> double& {
    return lu_[static_cast<std::size_t>(r) * width_ + (c - r + w_)];
  };
  for (int r = 0; r < n_; ++r) row_end_[static_cast<std::size_t>(r)] = std::min(n_ - 1, r + w_);
  for (int k = w; k < n_; ++k) {
    const int last = std::min(n_ - 1, k + w_);
    int p = k;
    for (int r = k + 1; r <= last; ++r)
      if (std::abs(at(r, k)) > std::abs(at(p, k))) p = r;
    pivots_[static_cast<std::size_t>(k)] = p;
    if (p != k) {
      const int swap_end = std::max(row_end_[static_cast<std::size_t>(k)],
                                    row_end_[static_cast<std::size_t>(p)]);
      for (int c = k; c <= swap_end; ++c) std::swap(at(k, c), at(p, c));
      std::swap(row_end_[static_cast<std::size_t>(k)], row_end_[static_cast<std::size_t>(p)]);
    }
    const double pivot = at(k, k);
    if (!(std::abs(pivot) > 0.0) || !std::isfinite(pivot)) return false;
    const int c_end = row_end_[static_cast<std::size_t>(k)];
    for (int j = 1; k + j <= last; ++j) {
      const int r = k + j;
      const double mult = at(r, k) / pivot;
      multipliers_[static_cast<std::size_t>(k) * w_ + (j - 1)] = mult;
      at(r, k) = 0.0;
      if (mult == 0.0) continue;
      for (int c = k + 1; c <= c_end; ++c) at(r, c) -= mult * at(k, c);
      int& end_r = row_end_[static_cast<std::size_t>(r)];
      end_r = std::max(end_r, c_end);
    }
  }
  // X = A_inner^{-1} C (w right-hand sides), then the Schur complement S = D - R X.
  band_solve_block(x_);
  // R is nonzero only in its first w columns (the band next to the cut) and its last w (the
  // corner): R X from those two blocks (2 w^3 instead of (n - w) w^2)
  capacitance_.compute(d_ - r_.leftCols(w) * x_.topRows(w) - r_.rightCols(w) * x_.bottomRows(w));
  const double det = capacitance_.determinant();
  return std::isfinite(det) && det != 0.0 && x_.allFinite();
}

void CyclicBandSolver::band_solve(Eigen::Ref<Eigen::VectorXd> b) const {
  // b holds the inner unknowns w .. n - 1 (b(i) is unknown w + i)
  const int o = w_;
  const auto at = [&](int r, int c) {
    return lu_[static_cast<std::size_t>(r) * width_ + (c - r + w_)];
  };
  // forward: the interchanges and multipliers in elimination order
  for (int k = o; k < n_; ++k) {
    const int p = pivots_[static_cast<std::size_t>(k)];
    if (p != k) std::swap(b(k - o), b(p - o));
    const double bk = b(k - o);
    if (bk == 0.0) continue;
    const int last = std::min(n_ - 1, k + w_);
    for (int j = 1; k + j <= last; ++j)
      b(k + j - o) -= multipliers_[static_cast<std::size_t>(k) * w_ + (j - 1)] * bk;
  }
  // backward: U has the diagonal and up to 2w superdiagonals (row_end_)
  for (int k = n_ - 1; k >= o; --k) {
    double s = b(k - o);
    const int c_end = row_end_[static_cast<std::size_t>(k)];
    for (int c = k + 1; c <= c_end; ++c) s -= at(k, c) * b(c - o);
    b(k - o) = s / at(k, k);
  }
}

void CyclicBandSolver::band_solve_block(Eigen::MatrixXd& b) const {
  // the same as band_solve on every column, row by row so that the inner loops run over the
  // right-hand sides (contiguous in a row-major copy)
  const int o = w_;
  const int nc = static_cast<int>(b.cols());
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x = b;
  const auto at = [&](int r, int c) {
    return lu_[static_cast<std::size_t>(r) * width_ + (c - r + w_)];
  };
  const auto row = [&](int k) { return x.data() + static_cast<std::ptrdiff_t>(k - o) * nc; };
  for (int k = o; k < n_; ++k) {
    const int p = pivots_[static_cast<std::size_t>(k)];
    if (p != k) x.row(k - o).swap(x.row(p - o));
    const int last = std::min(n_ - 1, k + w_);
    const double* xk = row(k);
    for (int j = 1; k + j <= last; ++j) {
      const double mult = multipliers_[static_cast<std::size_t>(k) * w_ + (j - 1)];
      if (mult == 0.0) continue;
      double* xr = row(k + j);
      for (int c = 0; c < nc; ++c) xr[c] -= mult * xk[c];
    }
  }
  for (int k = n_ - 1; k >= o; --k) {
    const int c_end = row_end_[static_cast<std::size_t>(k)];
    double* xk = row(k);
    for (int c = k + 1; c <= c_end; ++c) {
      const double u = at(k, c);
      const double* xc = row(c);
      for (int i = 0; i < nc; ++i) xk[i] -= u * xc[i];
    }
    const double inv = 1.0 / at(k, k);
    for (int i = 0; i < nc; ++i) xk[i] *= inv;
  }
  b = x;
}

Eigen::VectorXd CyclicBandSolver::solve(const Eigen::VectorXd& b) const {
  // [D R; C A_in] [x_b; x_in] = [b_b; b_in]:  y = A_in^{-1} b_in,
  // x_b = S^{-1} (b_b - R y),  x_in = y - X x_b
  Eigen::VectorXd x(n_);
  x.tail(n_ - w_) = b.tail(n_ - w_);
  band_solve(x.tail(n_ - w_));
  // R y from its two nonzero column blocks (see factorize)
  x.head(w_) = capacitance_.solve(b.head(w_) - r_.leftCols(w_) * x.segment(w_, w_) -
                                  r_.rightCols(w_) * x.tail(w_));
  x.tail(n_ - w_) -= x_ * x.head(w_);
  return x;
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
