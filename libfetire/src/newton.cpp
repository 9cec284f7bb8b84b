#include "fetire/newton.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace fetire {

const char* to_string(Termination t) {
  switch (t) {
    case Termination::kConverged: return "converged";
    case Termination::kNoConvergence: return "no convergence";
    case Termination::kFailure: return "failure";
  }
  return "?";
}

std::string NewtonOptions::Validate() const {
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(relative_residual_tolerance >= 0.0)) return "relative_residual_tolerance must be >= 0";
  if (!(absolute_residual_tolerance > 0.0)) return "absolute_residual_tolerance must be > 0";
  if (!(step_tolerance > 0.0)) return "step_tolerance must be > 0";
  if (max_line_search_steps < 0) return "max_line_search_steps must be >= 0";
  if (!(sufficient_decrease > 0.0 && sufficient_decrease < 0.5)) return "sufficient_decrease must be in (0, 0.5)";
  if (!(slope_ratio > 0.0 && slope_ratio < 1.0)) return "slope_ratio must be in (0, 1)";
  if (!(min_slope_step > 0.0 && min_slope_step < 1.0)) return "min_slope_step must be in (0, 1)";
  if (!(reuse_tolerance > 0.0 && reuse_tolerance < 1.0)) return "reuse_tolerance must be in (0, 1)";
  if (reuse_max_cg_iterations < 1) return "reuse_max_cg_iterations must be >= 1";
  return "";
}

std::string NewtonSummary::BriefReport() const {
  char buf[256];
  if (reused_factorizations > 0) {
    std::snprintf(buf, sizeof buf,
                  "Newton: %s after %zu iterations, |r| = %.3e N, %d factorizations, %d steps by CG on an "
                  "earlier factorization (%d CG iterations), %.3f s",
                  to_string(termination), iterations.size(), final_residual_norm, factorizations,
                  reused_factorizations, cg_iterations, time_s);
  } else {
    std::snprintf(buf, sizeof buf, "Newton: %s after %zu iterations, |r| = %.3e N, %d factorizations, %.3f s",
                  to_string(termination), iterations.size(), final_residual_norm, factorizations, time_s);
  }
  return std::string(buf) + (message.empty() ? "" : " (" + message + ")");
}

namespace {

// Backtracking on |r|^2/2: the Newton direction is a descent direction for it. On success
// alpha is the accepted step length along du from u.
bool residual_norm_search(NonlinearSystem& system, const NewtonOptions& options, const Eigen::VectorXd& u,
                          const Eigen::VectorXd& du, const Eigen::VectorXd& r, Eigen::VectorXd& r_trial,
                          double& alpha) {
  const double merit0 = 0.5 * r.squaredNorm();
  alpha = 1.0;
  for (int ls = 0; ls <= options.max_line_search_steps; ++ls, alpha *= 0.5) {
    if (!system.evaluate(u + alpha * du, r_trial, nullptr, nullptr) || !r_trial.allFinite()) continue;
    if (0.5 * r_trial.squaredNorm() <= (1.0 - 2.0 * options.sufficient_decrease * alpha) * merit0) return true;
  }
  return false;
}

// The stationary point of the potential along du from its slope s(a) = du . r(u + a du), with
// s(0) < 0: the full step when s(1) <= slope_ratio |s(0)|, else Illinois regula falsi on the
// bracket [a_lo, a_hi] with s(a_lo) < 0 < s(a_hi) (an inadmissible trial shrinks the bracket
// like a positive slope would, by halving). Ends at a step with |s| <= slope_ratio |s(0)|, or,
// when the steps run out, at the bracket's lower end if it moved (the potential fell along
// [0, a_lo], where the slope stayed negative at every sampled point).
bool energy_slope_search(NonlinearSystem& system, const NewtonOptions& options, const Eigen::VectorXd& u,
                         const Eigen::VectorXd& du, const Eigen::VectorXd& r, Eigen::VectorXd& r_trial,
                         double& alpha) {
  const double s0 = du.dot(r);
  const double accept = options.slope_ratio * std::abs(s0);
  double a_lo = 0.0, s_lo = s0, a_hi = 1.0, s_hi = 0.0;
  bool have_hi = false;  // s(a_hi) known (else a_hi is only an admissibility bound)
  int kept_side = 0;     // Illinois: which end stayed fixed in the last step (-1 lo, +1 hi)
  alpha = 1.0;
  for (int ls = 0; ls <= options.max_line_search_steps; ++ls) {
    const bool ok = system.evaluate(u + alpha * du, r_trial, nullptr, nullptr) && r_trial.allFinite();
    if (ok) {
      const double sa = du.dot(r_trial);
      if (std::abs(sa) <= accept || (ls == 0 && sa <= 0.0)) return true;
      if (sa < 0.0) {
        a_lo = alpha;
        s_lo = sa;
        if (kept_side == +1 && have_hi) s_hi *= 0.5;
        kept_side = +1;
      } else {
        a_hi = alpha;
        s_hi = sa;
        have_hi = true;
        if (kept_side == -1) s_lo *= 0.5;
        kept_side = -1;
      }
    } else {
      a_hi = alpha;
      have_hi = false;
    }
    // next trial: regula falsi where both slopes are known, else halve towards a_lo
    alpha = have_hi ? a_lo + (a_hi - a_lo) * (-s_lo) / (s_hi - s_lo) : 0.5 * (a_lo + a_hi);
    if (!(alpha > a_lo && alpha < a_hi)) alpha = 0.5 * (a_lo + a_hi);
  }
  alpha = a_lo;
  return a_lo > 0.0;
}

// Preconditioned conjugate gradients for (K + c u u^T) x = b with the factorization M held by
// `solver` as the preconditioner, from x = 0. Stops when |b - A x| <= tolerance |b| (true) or
// after max_iterations or at a non-positive curvature p.A p <= 0 (false). `iterations` counts
// the products with A.
bool preconditioned_cg(const SparseMatrix& K, const std::optional<RankOne>& rank_one, const SymmetricSolver& solver,
                       const Eigen::VectorXd& b, double tolerance, int max_iterations, Eigen::VectorXd& x,
                       int& iterations) {
  const double stop = tolerance * b.norm();
  x.setZero(b.size());
  Eigen::VectorXd res = b, z = solver.solve(res), p = z, q(b.size());
  double rz = res.dot(z);
  for (iterations = 1; iterations <= max_iterations; ++iterations) {
    q.noalias() = K.selfadjointView<Eigen::Lower>() * p;
    if (rank_one && rank_one->c != 0.0) q += (rank_one->c * rank_one->u.dot(p)) * rank_one->u;
    const double curvature = p.dot(q);
    if (!(curvature > 0.0)) return false;
    const double a = rz / curvature;
    x += a * p;
    res -= a * q;
    if (res.norm() <= stop) return true;
    z = solver.solve(res);
    const double rz_next = res.dot(z);
    p = z + (rz_next / rz) * p;
    rz = rz_next;
  }
  iterations = max_iterations;
  return false;
}

// The CG tolerance eta of an iteration with residual norm `norm` (NewtonOptions::adaptive_forcing):
// Eisenstat-Walker choice 2 (gamma = 0.9, exponent 2) from the last iteration's norm
// (previous_norm = 0: the first iteration), clamped as documented there.
double forcing_term(const NewtonOptions& options, double norm, double previous_norm, double tolerance) {
  constexpr double kGamma = 0.9, kMax = 0.1;
  if (!options.adaptive_forcing || !(previous_norm > 0.0)) return options.reuse_tolerance;
  const double eta = std::clamp(kGamma * (norm / previous_norm) * (norm / previous_norm), options.reuse_tolerance, kMax);
  return std::max(eta, std::min(kMax, 0.5 * tolerance / norm));
}

}  // namespace

NewtonSummary solve_newton(NonlinearSystem& system, Eigen::VectorXd& u, const NewtonOptions& options,
                           SymmetricSolver& solver) {
  const auto t0 = std::chrono::steady_clock::now();
  NewtonSummary s;
  auto finish = [&](Termination t, std::string msg) {
    s.termination = t;
    s.message = std::move(msg);
    s.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  };
  if (std::string err = options.Validate(); !err.empty()) return finish(Termination::kFailure, "invalid options: " + err);

  Eigen::VectorXd r(system.size()), r_trial(system.size());
  SparseMatrix K;
  std::optional<RankOne> rank_one;
  if (!system.evaluate(u, r, &K, &rank_one)) return finish(Termination::kFailure, "the start state is not admissible");
  const double tol = options.relative_residual_tolerance * system.force_scale() + options.absolute_residual_tolerance;

  double previous_norm = 0.0;  // |r| of the last iteration (0: none yet)
  for (int it = 1; it <= options.max_iterations; ++it) {
    NewtonIteration rec;
    rec.iteration = it;
    rec.residual_norm = r.norm();
    s.final_residual_norm = rec.residual_norm;
    if (!std::isfinite(rec.residual_norm)) return finish(Termination::kFailure, "the residual is not finite");
    if (rec.residual_norm <= 1e-3 * tol) return finish(Termination::kConverged, "");

    Eigen::VectorXd du;
    bool solved = false;
    if (options.reuse_factorization && solver.has_factorization(r.size()) && solver.positive_definite()) {
      int cg = 0;
      const double eta = forcing_term(options, rec.residual_norm, previous_norm, tol);
      solved = preconditioned_cg(K, rank_one, solver, -r, eta, options.reuse_max_cg_iterations, du, cg);
      s.cg_iterations += cg;
      if (solved) ++s.reused_factorizations;
    }
    if (!solved) {
      if (!solver.factorize(K, rank_one)) return finish(Termination::kFailure, solver.message());
      ++s.factorizations;
      rec.positive_definite = solver.positive_definite();
      du = -solver.solve(r);
    }
    if (!du.allFinite()) return finish(Termination::kFailure, "the Newton step is not finite");

    double alpha = 0.0;
    bool accepted = false;
    if (options.line_search == NewtonOptions::LineSearch::kEnergySlope && r.dot(du) < 0.0) {
      // a slope that changes sign within a tiny step means the potential has a kink or jump
      // here (a node lifting off keeps its frozen friction bound until the Uzawa update, so its
      // friction force vanishes abruptly): the residual norm is the better guide then
      accepted = energy_slope_search(system, options, u, du, r, r_trial, alpha) && alpha >= options.min_slope_step;
    }
    if (!accepted) accepted = residual_norm_search(system, options, u, du, r, r_trial, alpha);
    if (!accepted) {
      s.iterations.push_back(rec);
      return finish(Termination::kNoConvergence,
                    "the line search found no acceptable step along the Newton direction");
    }
    previous_norm = rec.residual_norm;
    u += alpha * du;
    rec.alpha = alpha;
    rec.step_norm = alpha * du.lpNorm<Eigen::Infinity>();
    s.iterations.push_back(rec);
    if (!system.evaluate(u, r, &K, &rank_one)) return finish(Termination::kFailure, "an accepted state is not admissible");
    s.final_residual_norm = r.norm();
    if (s.final_residual_norm <= tol && rec.step_norm <= options.step_tolerance)
      return finish(Termination::kConverged, "");
  }
  return finish(Termination::kNoConvergence, "the iteration limit was reached");
}

}  // namespace fetire
