#pragma once
// Sparse symmetric linear solves for FETire: CHOLMOD simplicial Cholesky (through Eigen's
// CholmodSupport; on the shell tangents of 5k-25k DOF, with their ~60-wide fronts, it factors
// 2-3x faster than the supernodal method, whose dense blocks are too small to pay off) with the symbolic analysis kept across refactorizations of the same pattern,
// a fallback to CHOLMOD's LDL^T when the matrix is not positive definite, and an optional dense
// rank-one term c u u^T (the gas stiffness) applied by Sherman–Morrison, never assembled.
#include <Eigen/Sparse>

#include <memory>
#include <optional>
#include <string>

namespace fetire {

using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// A dense symmetric rank-one term c u u^T.
struct RankOne {
  double c = 0.0;     ///< coefficient (units of the matrix times 1/(units of u)^2)
  Eigen::VectorXd u;  ///< the vector (for the gas term: the cavity volume gradient dV/dx, m^2)
};

/// Factorizes K (+ c u u^T) and solves with it. K holds both triangles or the lower one only;
/// only the lower triangle is read.
class SymmetricSolver {
 public:
  enum class Method { kCholesky, kLdlt };

  SymmetricSolver();
  ~SymmetricSolver();
  SymmetricSolver(const SymmetricSolver&) = delete;
  SymmetricSolver& operator=(const SymmetricSolver&) = delete;

  /// Numeric factorization of K, reusing the symbolic analysis while the pattern (size and
  /// non-zero count) is unchanged. Tries Cholesky first; falls back to LDL^T when K is not
  /// positive definite. Returns false when both fail (singular); message() says why.
  bool factorize(const SparseMatrix& K, const std::optional<RankOne>& rank_one = std::nullopt);

  /// x = (K + c u u^T)^{-1} b with the last factorization.
  Eigen::VectorXd solve(const Eigen::VectorXd& b) const;

  /// True when a factorization of size n is held (solve() may be called for vectors of size n).
  bool has_factorization(Eigen::Index n) const;

  /// Solve through the rotation-invariant reduction of a cyclic model from now on (nullptr:
  /// the whole matrix again): factorize() forms the dense K_0 of one sector and solve() returns
  /// the invariant solution for the invariant part of b (fetire/cyclic_modal.h). Exact for the
  /// invariant problems of a cyclic model (its inflation); the caller guarantees invariance.
  void set_wave_zero(std::shared_ptr<const class WaveZeroReduction> reduction);

  /// Which factorization the last factorize() used.
  Method method() const { return method_; }
  /// True when the last factorization found K positive definite (Cholesky succeeded).
  bool positive_definite() const { return method_ == Method::kCholesky; }
  /// Symbolic analyses performed so far (stays at 1 while the pattern does not change).
  int symbolic_analyses() const { return analyses_; }
  const std::string& message() const { return message_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  Method method_ = Method::kCholesky;
  int analyses_ = 0;
  std::string message_;
};

}  // namespace fetire
