#include "fetire/sparse_solver.h"

#include <Eigen/Cholesky>

#include "fetire/cyclic_modal.h"

#include <Eigen/CholmodSupport>

namespace fetire {

struct SymmetricSolver::Impl {
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> llt;
  Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> ldlt;
  Eigen::Index rows = -1;
  Eigen::Index nonzeros = -1;
  bool llt_analyzed = false;
  bool ldlt_analyzed = false;
  bool factorized = false;  // the last factorize() succeeded
  // Sherman–Morrison data: z = K^{-1} u and the scalar 1 + c u.z
  std::optional<RankOne> rank_one;
  Eigen::VectorXd z;
  double denominator = 1.0;
  // the rotation-invariant reduction (set_wave_zero) and its dense factorization
  std::shared_ptr<const WaveZeroReduction> wave_zero;
  Eigen::LLT<Eigen::MatrixXd> wave_llt;
  Eigen::LDLT<Eigen::MatrixXd> wave_ldlt;
};

SymmetricSolver::SymmetricSolver() : impl_(std::make_unique<Impl>()) {
  impl_->llt.setMode(Eigen::CholmodSimplicialLLt);
  impl_->ldlt.setMode(Eigen::CholmodLDLt);
  // the library never prints: CHOLMOD's warnings (e.g. "not positive definite", which the
  // fallback below handles) are results here, not messages
  impl_->llt.cholmod().print = 0;
  impl_->ldlt.cholmod().print = 0;
}
SymmetricSolver::~SymmetricSolver() = default;

void SymmetricSolver::set_wave_zero(std::shared_ptr<const WaveZeroReduction> reduction) {
  impl_->wave_zero = std::move(reduction);
  impl_->factorized = false;
}

bool SymmetricSolver::factorize(const SparseMatrix& K, const std::optional<RankOne>& rank_one) {
  Impl& d = *impl_;
  message_.clear();
  d.factorized = false;
  if (d.wave_zero) {
    // one sector's dense K_0 (rank-one term included): Cholesky, else LDL^T
    const Eigen::MatrixXd k0 = d.wave_zero->reduce(K, rank_one);
    d.rows = K.rows();
    d.wave_llt.compute(k0);
    if (d.wave_llt.info() == Eigen::Success) {
      method_ = Method::kCholesky;
    } else {
      d.wave_ldlt.compute(k0);
      if (d.wave_ldlt.info() != Eigen::Success || !(d.wave_ldlt.vectorD().cwiseAbs().minCoeff() > 0.0)) {
        message_ = "the rotation-invariant tangent K_0 is singular";
        return false;
      }
      method_ = Method::kLdlt;
    }
    d.rank_one.reset();
    d.factorized = true;
    return true;
  }
  if (K.rows() != d.rows || K.nonZeros() != d.nonzeros) {
    d.rows = K.rows();
    d.nonzeros = K.nonZeros();
    d.llt_analyzed = d.ldlt_analyzed = false;
  }
  if (!d.llt_analyzed) {
    d.llt.analyzePattern(K);
    d.llt_analyzed = true;
    ++analyses_;
  }
  d.llt.factorize(K);
  if (d.llt.info() == Eigen::Success) {
    method_ = Method::kCholesky;
  } else {
    // indefinite (e.g. past a buckling point, or an unconstrained direction): LDL^T without
    // the positive-definiteness requirement
    if (!d.ldlt_analyzed) {
      d.ldlt.analyzePattern(K);
      d.ldlt_analyzed = true;
      ++analyses_;
    }
    d.ldlt.factorize(K);
    if (d.ldlt.info() != Eigen::Success) {
      message_ = "the tangent matrix is singular: both Cholesky and LDL^T factorizations failed";
      return false;
    }
    method_ = Method::kLdlt;
    message_ = "the tangent matrix is not positive definite; LDL^T used";
  }
  d.rank_one = rank_one;
  if (rank_one && rank_one->c != 0.0) {
    // (K + c u u^T)^{-1} b = y - c (u.y) / (1 + c u.z) z,  with K y = b, K z = u
    d.z = method_ == Method::kCholesky ? Eigen::VectorXd(d.llt.solve(rank_one->u))
                                       : Eigen::VectorXd(d.ldlt.solve(rank_one->u));
    d.denominator = 1.0 + rank_one->c * rank_one->u.dot(d.z);
    if (std::abs(d.denominator) < 1e-14) {
      message_ = "the rank-one update makes the matrix singular (1 + c u.K^-1 u = 0)";
      return false;
    }
  }
  d.factorized = true;
  return true;
}

bool SymmetricSolver::has_factorization(Eigen::Index n) const { return impl_->factorized && impl_->rows == n; }

Eigen::VectorXd SymmetricSolver::solve(const Eigen::VectorXd& b) const {
  const Impl& d = *impl_;
  if (d.wave_zero) {
    const Eigen::VectorXd b0 = d.wave_zero->restrict(b);
    return d.wave_zero->expand(method_ == Method::kCholesky ? Eigen::VectorXd(d.wave_llt.solve(b0))
                                                            : Eigen::VectorXd(d.wave_ldlt.solve(b0)));
  }
  Eigen::VectorXd y = method_ == Method::kCholesky ? Eigen::VectorXd(d.llt.solve(b))
                                                   : Eigen::VectorXd(d.ldlt.solve(b));
  if (d.rank_one && d.rank_one->c != 0.0) y -= (d.rank_one->c * d.rank_one->u.dot(y) / d.denominator) * d.z;
  return y;
}

}  // namespace fetire
