// Generalized-alpha integration of the FTire belt (ftire/belt_integrator.h).
#include "ftire/belt_integrator.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <chrono>
#include <cmath>
#include <sstream>

#include "ftire/cyclic_band.h"
#include "ftire/error.h"

namespace ftire {

struct BeltIntegrator::Solver {
  // the cyclic-band solver where the ring is long enough for it (node couplings up to +-3 nodes:
  // half bandwidth 5 * 3 + 4 = 19), else the general sparse LU
  std::unique_ptr<CyclicBandSolver> band;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  bool analyzed = false;
  Eigen::SparseMatrix<double> mass;
  Eigen::SparseMatrix<double> pattern;  // zero-valued union of all load patterns (may be empty)
};

const char* to_string(BeltStepTermination t) {
  switch (t) {
    case BeltStepTermination::kConverged: return "converged";
    case BeltStepTermination::kNoConvergence: return "no convergence";
    case BeltStepTermination::kFailure: return "failure";
  }
  return "?";
}

std::string BeltIntegratorOptions::Validate() const {
  if (!(spectral_radius >= 0.0 && spectral_radius <= 1.0))
    return "spectral_radius must be in [0, 1]";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(residual_tolerance > 0.0)) return "residual_tolerance must be > 0";
  if (!(position_tolerance >= 0.0)) return "position_tolerance must be >= 0";
  return {};
}

std::string BeltStepSummary::BriefReport() const {
  std::ostringstream s;
  s << "belt step: " << to_string(termination) << ", " << iterations << " iterations, |r| "
    << residual_norm << " N, " << time_s << " s";
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

BeltIntegrator::BeltIntegrator(const BeltModel& model, const BeltIntegratorOptions& options)
    : model_(model), options_(options), solver_(std::make_unique<Solver>()) {
  if (const std::string m = options_.Validate(); !m.empty())
    throw InputError("belt integrator options: " + m);
  const double rho = options_.spectral_radius;
  alpha_m_ = (2.0 * rho - 1.0) / (rho + 1.0);
  alpha_f_ = rho / (rho + 1.0);
  gamma_ = 0.5 - alpha_m_ + alpha_f_;
  beta_ = 0.25 * (1.0 - alpha_m_ + alpha_f_) * (1.0 - alpha_m_ + alpha_f_);
  solver_->mass.resize(model.dof_count(), model.dof_count());
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < model.dof_count(); ++k) t.emplace_back(k, k, model.mass_diagonal()(k));
  solver_->mass.setFromTriplets(t.begin(), t.end());
  constexpr int kHalfBandwidth = kBeltDofPerNode * 3 + kBeltDofPerNode - 1;
  if (model.dof_count() >= 4 * kHalfBandwidth)
    solver_->band = std::make_unique<CyclicBandSolver>(model.dof_count(), kHalfBandwidth);
}

BeltIntegrator::~BeltIntegrator() = default;

void BeltIntegrator::initialize(BeltState& state, const BeltConditions& conditions) {
  initialize(state, conditions, Eigen::VectorXd::Zero(model_.dof_count()));
}

void BeltIntegrator::initialize(BeltState& state, const BeltConditions& conditions,
                                const Eigen::VectorXd& extra_force) {
  evaluate_belt(model_, conditions, state, state.position, state.velocity, 0.0, false, eval_);
  f0_ = eval_.force + extra_force;
  state.acceleration = f0_.cwiseQuotient(model_.mass_diagonal());
}

void BeltIntegrator::set_load_pattern(const Eigen::SparseMatrix<double>& pattern) {
  solver_->pattern = 0.0 * pattern;
  solver_->analyzed = false;
}

BeltStepSummary BeltIntegrator::step(BeltState& state, const BeltConditions& c, double h) {
  return step(state, c, h, nullptr);
}

BeltStepSummary BeltIntegrator::step(BeltState& state, const BeltConditions& c, double h,
                                     const LinearizedLoad* load) {
  const auto start = std::chrono::steady_clock::now();
  BeltStepSummary summary;
  const Eigen::VectorXd& m = model_.mass_diagonal();
  const Eigen::VectorXd& q0 = state.position;
  const Eigen::VectorXd& v0 = state.velocity;
  const Eigen::VectorXd& a0 = state.acceleration;
  const double bh2 = beta_ * h * h;
  // predictor: constant acceleration
  Eigen::VectorXd q1 = q0 + h * v0 + 0.5 * h * h * a0;
  Eigen::VectorXd a1, v1, r;
  const double c_mass = (1.0 - alpha_m_) / bh2;
  const double c_damp = gamma_ / (beta_ * h);
  const double f0_norm = f0_.lpNorm<Eigen::Infinity>();

  bool converged = false;
  bool factorized = false;  // a factorization of this step's Jacobian is at hand
  double last_residual = INFINITY;
  double last_step = INFINITY;
  for (int it = 0; it < options_.max_iterations; ++it) {
    a1 = (q1 - q0 - h * v0 - h * h * (0.5 - beta_) * a0) / bh2;
    v1 = v0 + h * ((1.0 - gamma_) * a0 + gamma_ * a1);
    // The belt's Jacobian only where the step's matrix is (re)factorized: a modified-Newton
    // iteration reuses the factorization and needs the force alone.
    const bool jacobian_needed = !factorized || !options_.reuse_factorization;
    evaluate_belt(model_, c, state, q1, v1, h, jacobian_needed, eval_);
    if (load) {
      eval_.force += load->force;
      if (load->stiffness.nonZeros() > 0) eval_.force += load->stiffness * (q1 - load->position);
      if (load->damping.nonZeros() > 0) eval_.force += load->damping * (v1 - load->velocity);
    }
    const Eigen::VectorXd inertia = m.cwiseProduct((1.0 - alpha_m_) * a1 + alpha_m_ * a0);
    r = inertia - (1.0 - alpha_f_) * eval_.force - alpha_f_ * f0_;
    summary.iterations = it + 1;
    summary.residual_norm = r.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(summary.residual_norm)) {
      summary.termination = BeltStepTermination::kFailure;
      summary.message = "the residual is not finite";
      break;
    }
    const double scale = 1.0 + m.cwiseProduct(a1).lpNorm<Eigen::Infinity>() +
                         eval_.force.lpNorm<Eigen::Infinity>() + f0_norm;
    if (summary.residual_norm <= options_.residual_tolerance * scale ||
        last_step <= options_.position_tolerance) {
      converged = true;
      break;
    }
    Eigen::VectorXd dq;
    const bool refactor = !factorized || !options_.reuse_factorization ||
                          summary.residual_norm > 0.5 * last_residual;
    last_residual = summary.residual_norm;
    if (solver_->band && !refactor) {
      dq = solver_->band->solve(-r);
    } else if (solver_->band) {
      // the same configuration again, now with its Jacobian (r is kept: the force would be the
      // same; eval_ is evaluated afresh in the next iteration)
      if (!jacobian_needed) evaluate_belt(model_, c, state, q1, v1, h, true, eval_);
      factorized = true;
      CyclicBandSolver& b = *solver_->band;
      b.set_zero();
      b.add_diagonal(m, c_mass);
      b.add(eval_.stiffness, -(1.0 - alpha_f_));
      b.add(eval_.damping, -(1.0 - alpha_f_) * c_damp);
      if (load && load->stiffness.nonZeros() > 0) b.add(load->stiffness, -(1.0 - alpha_f_));
      if (load && load->damping.nonZeros() > 0) b.add(load->damping, -(1.0 - alpha_f_) * c_damp);
      if (!b.factorize()) {
        summary.termination = BeltStepTermination::kFailure;
        summary.message = "the step Jacobian is singular";
        break;
      }
      dq = b.solve(-r);
    } else {
      Eigen::SparseMatrix<double> jac =
          c_mass * solver_->mass - (1.0 - alpha_f_) * (eval_.stiffness + c_damp * eval_.damping);
      // A fixed pattern for the LU's one symbolic analysis: the union with the declared load
      // pattern (zeros), whatever part of it the load fills this step.
      if (solver_->pattern.nonZeros() > 0) jac = jac + solver_->pattern;
      if (load && load->stiffness.nonZeros() > 0) jac -= (1.0 - alpha_f_) * load->stiffness;
      if (load && load->damping.nonZeros() > 0) jac -= (1.0 - alpha_f_) * c_damp * load->damping;
      if (!solver_->analyzed) {
        solver_->lu.analyzePattern(jac);
        solver_->analyzed = true;
      }
      solver_->lu.factorize(jac);
      if (solver_->lu.info() != Eigen::Success) {
        summary.termination = BeltStepTermination::kFailure;
        summary.message = "the step Jacobian is singular";
        break;
      }
      dq = solver_->lu.solve(-r);
    }
    q1 += dq;
    last_step = dq.lpNorm<Eigen::Infinity>();
  }
  if (converged) {
    summary.termination = BeltStepTermination::kConverged;
    state.time += h;
    state.position = q1;
    state.velocity = v1;
    state.acceleration = a1;
    state.rim = eval_.rim;
    f0_ = eval_.force;
  } else if (summary.termination != BeltStepTermination::kFailure) {
    summary.termination = BeltStepTermination::kNoConvergence;
    summary.message = "Newton did not converge in " + std::to_string(options_.max_iterations) +
                      " iterations";
  }
  summary.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ftire
