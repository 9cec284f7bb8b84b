#pragma once
// Newton–Raphson for the static FE equations r(u) = f_int(u) - f_ext(u) = 0 with a sparse
// symmetric tangent (plus an optional dense rank-one term), a line search (backtracking on the
// merit function |r|^2 / 2, or on the slope of the potential), and an Options/Summary pair (STYLE.md). Non-convergence is a
// result, not an exception: the caller decides what to report.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "fetire/sparse_solver.h"

namespace fetire {

/// The system a Newton solver drives to r(u) = 0.
class NonlinearSystem {
 public:
  virtual ~NonlinearSystem() = default;
  virtual Eigen::Index size() const = 0;
  /// Residual at u [N]; when `tangent` is given, dr/du (lower triangle suffices) [N/m]; when
  /// `rank_one` is given, a dense symmetric rank-one part of the tangent (or nullopt).
  /// Returns false when u is not an admissible state (an inverted element, a NaN), so that the
  /// line search shortens the step.
  virtual bool evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& residual, SparseMatrix* tangent,
                        std::optional<RankOne>* rank_one) = 0;
  /// Force scale for the relative tolerance, e.g. the norm of the external load [N].
  virtual double force_scale() const { return 1.0; }
};

enum class Termination { kConverged, kNoConvergence, kFailure };
const char* to_string(Termination t);

struct NewtonOptions {
  int max_iterations = 40;
  /// converged when |r|_2 <= relative_residual_tolerance * force_scale + absolute_residual_tolerance
  double relative_residual_tolerance = 1e-9;
  double absolute_residual_tolerance = 1e-9;  ///< [N]
  /// ...and the last step is small: |du|_inf <= step_tolerance [m] (or the residual is 1e-3 of
  /// its tolerance, so a converged state need not move)
  double step_tolerance = 1e-7;
  /// How a step length alpha along the Newton direction du is chosen.
  enum class LineSearch {
    /// Backtracking (halving) until |r|^2/2 decreases by the Armijo condition.
    kResidualNorm,
    /// For systems with a potential Pi (r = dPi/du: conservative loads, frozen friction bounds):
    /// the step that makes Pi stationary along du, found from the slope s(alpha) = du . r(u +
    /// alpha du) alone (no Pi needed): alpha = 1 when s(1) <= slope_ratio |s(0)|, else regula
    /// falsi (Illinois) on the bracket where s changes sign. Unlike the residual norm, Pi stays
    /// smooth where a contact node slides (its friction energy is Huber-like, C1), so a step
    /// that overshoots along a sliding node's zero-stiffness direction is cut back to the energy
    /// minimum instead of being halved many times. Falls back to kResidualNorm where du is not
    /// a descent direction of Pi (s(0) >= 0: an indefinite tangent) or where the slope changes
  /// sign within min_slope_step.
    kEnergySlope
  };
  LineSearch line_search = LineSearch::kResidualNorm;
  int max_line_search_steps = 12;        ///< halvings (or regula falsi steps) before giving up
  double sufficient_decrease = 1e-4;     ///< Armijo constant on |r|^2/2 (kResidualNorm)
  /// kEnergySlope accepts alpha when |s(alpha)| <= slope_ratio |s(0)| (or s(1) <= 0) [-], in (0, 1)
  double slope_ratio = 0.5;
  /// kEnergySlope hands over to kResidualNorm for an iteration whose slope search ends below
  /// this step length [-] (a kink or jump of the potential along du), in (0, 1)
  double min_slope_step = 1e-3;
  /// Reuse the last Cholesky factorization held by the solver (from an earlier iteration or an
  /// earlier solve) as the preconditioner of conjugate gradients on the current tangent, and
  /// factorize afresh only when CG misses reuse_tolerance within reuse_max_cg_iterations. Between
  /// Newton iterations and load steps the tangent changes by the contact nodes that touched down,
  /// lifted off or changed between stick and slip, and by the smooth geometric change: a low-rank
  /// plus small perturbation, which CG with the old factor resolves in a few iterations, each
  /// costing a triangular solve and a product (about 1/40 of a factorization on the tire mesh).
  /// Needs a positive definite tangent (CG reports a non-positive curvature and then refactorizes).
  bool reuse_factorization = false;
  /// CG accepts the step when |K du + r| <= eta |r| with the forcing term eta [-], in (0, 1):
  /// reuse_tolerance, or with adaptive_forcing at least that. An inexact Newton step contracts
  /// the residual by about eta near the solution, so 1e-4 costs no iteration where the residual
  /// falls from ~1e-3 to the tolerance in two steps anyway (the flat benchmark case: 132 Newton
  /// iterations with exact and with these steps).
  double reuse_tolerance = 1e-4;
  /// Eisenstat and Walker's forcing term (SIAM J. Sci. Comput. 17, 1996, choice 2) for the CG
  /// solves: eta_k = 0.9 (|r_k| / |r_k-1|)^2 clamped to [reuse_tolerance, 0.1] (their
  /// safeguard against an abrupt fall of eta only acts above 0.1; a smaller eta is only more
  /// precise), reuse_tolerance in the first iteration of a solve; and never below
  /// 0.5 tol / |r_k| (a step need not reduce the residual far below the convergence tolerance).
  /// While the residual falls slowly (contact nodes touching down or changing between stick and
  /// slip) a precise solve buys nothing; once Newton converges quadratically the ratio, and with
  /// it eta, is small. The flat benchmark case: 1524 -> 1051 CG iterations, 141 -> 147 Newton
  /// iterations, 17 -> 14 factorizations, same forces to the Newton tolerance.
  bool adaptive_forcing = true;
  /// CG iterations before a fresh factorization, >= 1. A factorization of the default tire
  /// mesh costs about 50 CG iterations (55 ms against 1.1 ms); typical reused steps take 8-12.
  int reuse_max_cg_iterations = 20;
  /// Empty when valid; else names the field and the bound it violates.
  std::string Validate() const;
};

struct NewtonIteration {
  int iteration = 0;
  double residual_norm = 0.0;  ///< [N] |r|_2 before the step
  double step_norm = 0.0;      ///< [m] |alpha du|_inf
  double alpha = 0.0;          ///< line-search step length [-]
  bool positive_definite = true;
};

struct NewtonSummary {
  Termination termination = Termination::kFailure;
  std::string message;
  std::vector<NewtonIteration> iterations;
  double final_residual_norm = 0.0;  ///< [N]
  int factorizations = 0;
  int reused_factorizations = 0;  ///< iterations solved by CG on an earlier factorization
  int cg_iterations = 0;          ///< CG iterations, including those of attempts that fell back
  double time_s = 0.0;
  bool converged() const { return termination == Termination::kConverged; }
  /// One line: termination, iterations, final residual, time.
  std::string BriefReport() const;
};

/// Solves r(u) = 0 from the start value in `u` (overwritten with the last iterate).
NewtonSummary solve_newton(NonlinearSystem& system, Eigen::VectorXd& u, const NewtonOptions& options,
                           SymmetricSolver& solver);

}  // namespace fetire
