// The generic FE solvers: sparse symmetric solves (CHOLMOD, LDL^T fallback, Sherman–Morrison
// rank-one term), Newton with line search, and shift-invert Lanczos modes, each against a
// problem with a known answer.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <random>

#include "fetire/modal_solver.h"
#include "fetire/newton.h"
#include "fetire/sparse_solver.h"

using fetire::RankOne;
using fetire::SparseMatrix;

namespace {

// stiffness matrix of a fixed-fixed chain of n masses and springs k (tridiagonal 2k, -k)
SparseMatrix chain_stiffness(int n, double k, bool lower_only) {
  std::vector<Eigen::Triplet<double>> t;
  for (int i = 0; i < n; ++i) {
    t.emplace_back(i, i, 2.0 * k);
    if (i + 1 < n) {
      t.emplace_back(i + 1, i, -k);
      if (!lower_only) t.emplace_back(i, i + 1, -k);
    }
  }
  SparseMatrix K(n, n);
  K.setFromTriplets(t.begin(), t.end());
  return K;
}

Eigen::VectorXd random_vector(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = d(rng);
  return v;
}

}  // namespace

// round-off level agreement with a dense LU: the chain matrix has condition ~ n^2 = 1e4
TEST(SymmetricSolver, CholeskyMatchesDenseAndReusesTheAnalysis) {
  const int n = 100;
  SparseMatrix K = chain_stiffness(n, 1e5, true);
  Eigen::MatrixXd Kd = Eigen::MatrixXd(chain_stiffness(n, 1e5, false));
  fetire::SymmetricSolver s;
  ASSERT_TRUE(s.factorize(K));
  EXPECT_TRUE(s.positive_definite());
  Eigen::VectorXd b = random_vector(n, 1);
  EXPECT_LT((s.solve(b) - Kd.lu().solve(b)).norm() / Kd.lu().solve(b).norm(), 1e-10);
  SparseMatrix K2 = K * 2.0;  // same pattern: no new symbolic analysis
  ASSERT_TRUE(s.factorize(K2));
  EXPECT_EQ(s.symbolic_analyses(), 1);
  EXPECT_LT((s.solve(b) - 0.5 * Kd.lu().solve(b)).norm() / Kd.lu().solve(b).norm(), 1e-10);
}

TEST(SymmetricSolver, IndefiniteFallsBackToLdlt) {
  const int n = 50;
  SparseMatrix K = chain_stiffness(n, 1.0, true);
  K.coeffRef(0, 0) = -3.0;  // one negative pivot: indefinite but regular
  Eigen::MatrixXd Kd = Eigen::MatrixXd(K).selfadjointView<Eigen::Lower>();
  fetire::SymmetricSolver s;
  ASSERT_TRUE(s.factorize(K)) << s.message();
  EXPECT_FALSE(s.positive_definite());
  Eigen::VectorXd b = random_vector(n, 2);
  Eigen::VectorXd x = Kd.lu().solve(b);
  EXPECT_LT((s.solve(b) - x).norm() / x.norm(), 1e-9);
}

// (K + c u u^T) x = b by Sherman–Morrison against the assembled dense matrix
TEST(SymmetricSolver, RankOneTermBySheringMorrison) {
  const int n = 80;
  SparseMatrix K = chain_stiffness(n, 1e3, true);
  RankOne r1{2.5e4, random_vector(n, 3)};
  Eigen::MatrixXd Kd = Eigen::MatrixXd(chain_stiffness(n, 1e3, false)) + r1.c * r1.u * r1.u.transpose();
  fetire::SymmetricSolver s;
  ASSERT_TRUE(s.factorize(K, r1));
  Eigen::VectorXd b = random_vector(n, 4);
  Eigen::VectorXd x = Kd.lu().solve(b);
  EXPECT_LT((s.solve(b) - x).norm() / x.norm(), 1e-9);
}

namespace {
// a chain of n hardening springs (force k e + k3 e^3 at elongation e), fixed at the left end,
// pulled by F at the right: every spring carries F, so each elongation solves k e + k3 e^3 = F
class SpringChain : public fetire::NonlinearSystem {
 public:
  SpringChain(int n, double k, double k3, double F) : n_(n), k_(k), k3_(k3), F_(F) {}
  Eigen::Index size() const override { return n_; }
  double force_scale() const override { return F_; }
  bool evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& r, SparseMatrix* K,
                std::optional<RankOne>* r1) override {
    r.setZero(n_);
    std::vector<Eigen::Triplet<double>> t;
    for (int s = 0; s < n_; ++s) {  // spring s joins node s-1 (or the wall) and node s
      double e = u[s] - (s ? u[s - 1] : 0.0);
      double f = k_ * e + k3_ * e * e * e, kt = k_ + 3 * k3_ * e * e;
      r[s] += f;
      if (s) r[s - 1] -= f;
      t.emplace_back(s, s, kt);
      if (s) {
        t.emplace_back(s - 1, s - 1, kt);
        t.emplace_back(s, s - 1, -kt);
      }
    }
    r[n_ - 1] -= F_;
    if (K) {
      K->resize(n_, n_);
      K->setFromTriplets(t.begin(), t.end());
    }
    if (r1) r1->reset();
    return true;
  }

 private:
  int n_;
  double k_, k3_, F_;
};
}  // namespace

TEST(Newton, HardeningSpringChainConvergesQuadratically) {
  const int n = 20;
  const double k = 1e4, k3 = 1e8, F = 500.0;
  SpringChain chain(n, k, k3, F);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
  fetire::SymmetricSolver solver;
  fetire::NewtonOptions opt;
  auto s = fetire::solve_newton(chain, u, opt, solver);
  ASSERT_TRUE(s.converged()) << s.BriefReport();
  // the elongation from the scalar equation, solved independently by bisection
  double lo = 0, hi = F / k;
  for (int i = 0; i < 200; ++i) {
    double mid = 0.5 * (lo + hi);
    (k * mid + k3 * mid * mid * mid > F ? hi : lo) = mid;
  }
  EXPECT_NEAR(u[n - 1], n * lo, 1e-10);
  // quadratic convergence: near the solution each residual is at most ~ C r^2
  const auto& it = s.iterations;
  ASSERT_GE(it.size(), 3u);
  bool quadratic_seen = false;
  for (size_t i = 1; i + 1 < it.size(); ++i)
    if (it[i].residual_norm < 1e-2 * F && it[i + 1].residual_norm < 10.0 * it[i].residual_norm * it[i].residual_norm / F)
      quadratic_seen = true;
  EXPECT_TRUE(quadratic_seen);
  EXPECT_FALSE(s.BriefReport().empty());
}

TEST(Newton, InvalidOptionsAreReported) {
  SpringChain chain(3, 1.0, 0.0, 1.0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3);
  fetire::SymmetricSolver solver;
  fetire::NewtonOptions opt;
  opt.max_iterations = 0;
  auto s = fetire::solve_newton(chain, u, opt, solver);
  EXPECT_EQ(s.termination, fetire::Termination::kFailure);
  EXPECT_NE(s.message.find("max_iterations"), std::string::npos);
}

// fixed-fixed chain of n masses m and springs k: omega_j^2 = (2k/m)(1 - cos(j pi/(n+1)))
TEST(ModalSolver, ChainFrequenciesMatchTheAnalyticSolution) {
  const int n = 400;
  const double k = 2e5, m = 0.05;
  SparseMatrix K = chain_stiffness(n, k, true);
  Eigen::VectorXd mass = Eigen::VectorXd::Constant(n, m);
  fetire::ModalOptions opt;
  opt.modes = 12;
  auto sol = fetire::solve_modes(K, mass, std::nullopt, opt);
  ASSERT_TRUE(sol.converged()) << sol.message;
  for (int j = 1; j <= opt.modes; ++j) {
    double w2 = 2.0 * k / m * (1.0 - std::cos(j * std::numbers::pi / (n + 1)));
    EXPECT_NEAR(sol.omega2[j - 1] / w2, 1.0, 1e-9) << "mode " << j;  // Lanczos tol 1e-10
  }
  // mass-normalized shapes: phi^T M phi = I
  Eigen::MatrixXd G = sol.shapes.transpose() * mass.asDiagonal() * sol.shapes;
  EXPECT_LT((G - Eigen::MatrixXd::Identity(opt.modes, opt.modes)).norm(), 1e-8);
}

// the dense rank-one term enters the modes exactly as if it were assembled
TEST(ModalSolver, RankOneTermMatchesDenseGeneralizedProblem) {
  const int n = 120;
  SparseMatrix K = chain_stiffness(n, 1e4, true);
  Eigen::VectorXd mass(n);
  for (int i = 0; i < n; ++i) mass[i] = 0.01 * (1.0 + 0.5 * std::sin(0.1 * i));
  RankOne r1{3e4, random_vector(n, 7)};
  fetire::ModalOptions opt;
  opt.modes = 8;
  auto sol = fetire::solve_modes(K, mass, r1, opt);
  ASSERT_TRUE(sol.converged()) << sol.message;
  Eigen::MatrixXd Kd = Eigen::MatrixXd(chain_stiffness(n, 1e4, false)) + r1.c * r1.u * r1.u.transpose();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(Kd, Eigen::MatrixXd(mass.asDiagonal()));
  for (int j = 0; j < opt.modes; ++j) EXPECT_NEAR(sol.omega2[j] / dense.eigenvalues()[j], 1.0, 1e-8) << j;
}

namespace {
// Coulomb blocks in a chain: block i (displacement u_i from its anchor) is held by a stick spring
// k_t up to the friction bound mu N (a frozen bound, as in FETire/static's solves), then slides
// with the constant force mu N: f_i = k_t u_i inside |u_i| <= rho = mu N / k_t, mu N sign(u_i)
// outside. Neighbours are joined by springs k_c, and the last block is pulled by a spring k_p
// towards U. The potential is sum k_c (u_i - u_{i-1})^2 / 2 + k_p (u_n - U)^2 / 2 + sum h(u_i)
// with the Huber-like h (k_t u^2 / 2 inside, mu N (|u| - rho / 2) outside): convex and C1, the
// residual is its gradient, and a sliding block has no stiffness of its own.
class CoulombChain : public fetire::NonlinearSystem {
 public:
  CoulombChain(int n, double kt, double bound, double kc, double kp, double U)
      : n_(n), kt_(kt), bound_(bound), kc_(kc), kp_(kp), U_(U) {}
  Eigen::Index size() const override { return n_; }
  double force_scale() const override { return bound_; }
  double friction(double u, double* k) const {
    if (std::abs(kt_ * u) <= bound_) {
      if (k) *k = kt_;
      return kt_ * u;
    }
    if (k) *k = 0.0;
    return u > 0.0 ? bound_ : -bound_;
  }
  bool evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& r, SparseMatrix* K,
                std::optional<RankOne>* r1) override {
    r.setZero(n_);
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n_; ++i) {
      double k = 0.0;
      r[i] += friction(u[i], &k);
      t.emplace_back(i, i, k);
      if (i) {  // the spring between blocks i-1 and i
        const double f = kc_ * (u[i] - u[i - 1]);
        r[i] += f;
        r[i - 1] -= f;
        t.emplace_back(i, i, kc_);
        t.emplace_back(i - 1, i - 1, kc_);
        t.emplace_back(i, i - 1, -kc_);
      }
    }
    r[n_ - 1] += kp_ * (u[n_ - 1] - U_);
    t.emplace_back(n_ - 1, n_ - 1, kp_);
    if (K) {
      K->resize(n_, n_);
      K->setFromTriplets(t.begin(), t.end());
    }
    if (r1) r1->reset();
    return true;
  }
  // an independent solution: block-wise exact minimization of the convex potential (each block's
  // 1-D problem k u + h'(u) = c with k its springs, c what its neighbours pull, in closed form),
  // swept until nothing moves
  Eigen::VectorXd reference() const {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n_);
    for (int sweep = 0; sweep < 200000; ++sweep) {
      double change = 0.0;
      for (int i = 0; i < n_; ++i) {
        double k = 0.0, c = 0.0;
        if (i) k += kc_, c += kc_ * u[i - 1];
        if (i + 1 < n_) k += kc_, c += kc_ * u[i + 1];
        if (i == n_ - 1) k += kp_, c += kp_ * U_;
        // stick if the sticking solution lies inside the disc, else slide
        double v = c / (k + kt_);
        if (std::abs(kt_ * v) > bound_) v = (c > 0.0 ? c - bound_ : c + bound_) / k;
        change = std::max(change, std::abs(v - u[i]));
        u[i] = v;
      }
      if (change < 1e-16) break;
    }
    return u;
  }

 private:
  int n_;
  double kt_, bound_, kc_, kp_, U_;
};
}  // namespace

// The chain starts with every block displaced far into the sliding range (20 rho) while at the
// solution the blocks near the wall stick: the Newton step from there moves the sliding blocks
// along their zero-stiffness direction by far too much. Both line searches must reach the same
// (independent) solution; the step on the potential's slope must do it in fewer iterations
// than halving on |r| (why it is FETire/static's line search). The 1e-12 m agreement: the
// Newton tolerance is 1e-9 N relative on forces of k ~ 1e5 N/m.
TEST(Newton, EnergySlopeLineSearchSettlesCoulombBlocksFasterThanHalving) {
  const int n = 8;
  const double kt = 1e6, bound = 50.0, kc = 2e4, kp = 1e4, U = 0.02;
  CoulombChain chain(n, kt, bound, kc, kp, U);
  const Eigen::VectorXd ref = chain.reference();
  int sliding = 0;
  for (int i = 0; i < n; ++i) sliding += std::abs(kt * ref[i]) > bound;
  ASSERT_GT(sliding, 0);   // the case mixes sliding and sticking blocks
  ASSERT_LT(sliding, n);
  int iterations[2] = {0, 0};
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 20.0 * bound / kt);
    fetire::SymmetricSolver solver;
    fetire::NewtonOptions opt;
    opt.max_iterations = 200;
    opt.max_line_search_steps = 40;
    opt.line_search = pass ? fetire::NewtonOptions::LineSearch::kEnergySlope
                           : fetire::NewtonOptions::LineSearch::kResidualNorm;
    auto s = fetire::solve_newton(chain, u, opt, solver);
    ASSERT_TRUE(s.converged()) << "pass " << pass << ": " << s.BriefReport();
    EXPECT_LT((u - ref).lpNorm<Eigen::Infinity>(), 1e-12) << "pass " << pass;
    iterations[pass] = static_cast<int>(s.iterations.size());
  }
  std::printf("Coulomb chain: %d iterations halving on |r|, %d on the potential's slope\n", iterations[0], iterations[1]);
  EXPECT_LT(iterations[1], iterations[0]);
}

// NewtonOptions::reuse_factorization: after the first factorization, CG on each new tangent,
// preconditioned by the held factorization, replaces the refactorization while it reaches the
// forcing tolerance. The Newton iteration must still reach the independent solution (bisection
// for the spring chain; block-wise minimization for the Coulomb chain, whose tangent jumps as
// blocks switch between stick and slip, so that CG also has to fall back) to the same 1e-10 /
// 1e-12 m as with exact steps, and factorize less often than it iterates.
TEST(Newton, ReusedFactorizationReachesTheSameSolutionWithFewerFactorizations) {
  {
    const int n = 20;
    const double k = 1e4, k3 = 1e8, F = 500.0;
    SpringChain chain(n, k, k3, F);
    double lo = 0, hi = F / k;
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (k * mid + k3 * mid * mid * mid > F ? hi : lo) = mid;
    }
    Eigen::VectorXd u = Eigen::VectorXd::Zero(n);
    fetire::SymmetricSolver solver;
    fetire::NewtonOptions opt;
    opt.reuse_factorization = true;
    const auto s = fetire::solve_newton(chain, u, opt, solver);
    ASSERT_TRUE(s.converged()) << s.BriefReport();
    EXPECT_NEAR(u[n - 1], n * lo, 1e-10);
    EXPECT_GT(s.reused_factorizations, 0);
    EXPECT_LT(s.factorizations, static_cast<int>(s.iterations.size()));
    EXPECT_NE(s.BriefReport().find("CG"), std::string::npos);
    std::printf("spring chain with reuse: %zu iterations, %d factorizations, %d CG iterations\n",
                s.iterations.size(), s.factorizations, s.cg_iterations);
  }
  {
    const int n = 8;
    const double kt = 1e6, bound = 50.0, kc = 2e4, kp = 1e4, U = 0.02;
    CoulombChain chain(n, kt, bound, kc, kp, U);
    const Eigen::VectorXd ref = chain.reference();
    Eigen::VectorXd u = Eigen::VectorXd::Constant(n, 20.0 * bound / kt);
    fetire::SymmetricSolver solver;
    fetire::NewtonOptions opt;
    opt.max_iterations = 200;
    opt.max_line_search_steps = 40;
    opt.line_search = fetire::NewtonOptions::LineSearch::kEnergySlope;
    opt.reuse_factorization = true;
    opt.reuse_max_cg_iterations = 3;  // fewer than the blocks: a changed stick/slip set must fall back
    const auto s = fetire::solve_newton(chain, u, opt, solver);
    ASSERT_TRUE(s.converged()) << s.BriefReport();
    EXPECT_LT((u - ref).lpNorm<Eigen::Infinity>(), 1e-12);
    EXPECT_GT(s.reused_factorizations, 0);
    EXPECT_GT(s.factorizations, 1);  // some steps needed a fresh factorization
    std::printf("Coulomb chain with reuse: %zu iterations, %d factorizations, %d CG iterations\n",
                s.iterations.size(), s.factorizations, s.cg_iterations);
  }
}

// The reuse options are validated like the others.
TEST(Newton, InvalidReuseOptionsAreReported) {
  SpringChain chain(3, 1.0, 0.0, 1.0);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(3);
  fetire::SymmetricSolver solver;
  fetire::NewtonOptions opt;
  opt.reuse_tolerance = 1.0;
  auto s = fetire::solve_newton(chain, u, opt, solver);
  EXPECT_EQ(s.termination, fetire::Termination::kFailure);
  EXPECT_NE(s.message.find("reuse_tolerance"), std::string::npos);
  opt = fetire::NewtonOptions{};
  opt.reuse_max_cg_iterations = 0;
  s = fetire::solve_newton(chain, u, opt, solver);
  EXPECT_NE(s.message.find("reuse_max_cg_iterations"), std::string::npos);
}
