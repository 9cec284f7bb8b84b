#pragma once
// Implicit time integration of the FTire belt (DESIGN.md section 6, "Integration";
// docs/ftire-structure.md): the generalized-alpha method of Chung and Hulbert (1993) with
// spectral radius rho_inf; rho_inf = 1 is the trapezoidal rule (Newmark gamma = 1/2,
// beta = 1/4, no numerical damping). The rim motion and pressure are prescribed by the caller
// at the end of each step.
//
// With a_m = (2 rho - 1)/(rho + 1), a_f = rho/(rho + 1), gamma = 1/2 - a_m + a_f,
// beta = (1 - a_m + a_f)^2 / 4, one step h from (q0, v0, a0, f0) solves for q1
//   r(q1) = M ((1 - a_m) a1 + a_m a0) - (1 - a_f) f(q1, v1) - a_f f0 = 0,
//   a1 = (q1 - q0 - h v0 - h^2 (1/2 - beta) a0) / (beta h^2),
//   v1 = v0 + h ((1 - gamma) a0 + gamma a1),
// by Newton's method with the analytic Jacobian
//   dr/dq1 = (1 - a_m)/(beta h^2) M - (1 - a_f) (K + gamma/(beta h) C),  K = df/dq, C = df/dv.
// The internal states (Maxwell, friction) update inside f over the step (belt_elements.h). The
// Jacobian is a cyclic band matrix (node i couples to i +- 2), not symmetric when the rim spins
// (gyroscopic terms) or friction slides; it is solved by a sparse LU whose symbolic analysis
// (fill-reducing ordering of the fixed pattern) is done once per integrator.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <memory>
#include <string>

#include "ftire/belt_model.h"

namespace ftire {

struct BeltIntegratorOptions {
  double spectral_radius = 1.0;  ///< rho_inf in [0, 1]: high-frequency amplification
  int max_iterations = 25;       ///< Newton iterations per step
  /// converged when |r|_inf <= residual_tolerance * (1 + |M a1|_inf + |f1|_inf + |f0|_inf)
  /// [relative; the scale includes the large, balanced pre-tension and pressure forces]. 1e-6
  /// leaves |r| of about 1e-3 N on the default tire: at the step matrix's mass term m / (beta h^2)
  /// (1e6 N/m and more) a position error below 1e-9 m. Measured on the default tire over a
  /// 20 mm cleat at 60 km/h against 1e-9: rim forces within 2e-5 N (3e-9 of their spread),
  /// 9 % less time; 1e-5 moves them by 0.03 N (docs/PERFORMANCE.md)
  double residual_tolerance = 1e-6;
  /// ...or when the Newton correction |dq|_inf <= position_tolerance [m, rad] after the
  /// residual has been evaluated at least once
  double position_tolerance = 1e-13;
  /// Modified Newton: keep the step Jacobian's factorization over the iterations of a step and
  /// refactorize only when the residual falls by less than half in an iteration (the converged
  /// solution is the same; only the path to it differs). Iterations on a kept factorization
  /// evaluate the belt forces without their Jacobian.
  bool reuse_factorization = true;
  std::string Validate() const;
};

enum class BeltStepTermination { kConverged, kNoConvergence, kFailure };
const char* to_string(BeltStepTermination t);

struct BeltStepSummary {
  BeltStepTermination termination = BeltStepTermination::kFailure;
  std::string message;
  int iterations = 0;
  double residual_norm = 0.0;  ///< [N] |r|_inf at return
  double time_s = 0.0;
  bool converged() const { return termination == BeltStepTermination::kConverged; }
  /// One line: termination, iterations, residual, time.
  std::string BriefReport() const;
};

/// An external load linearized about (q_p, v_p), e.g. the tread contact forces the contact
/// processor evaluated at the predicted state (DESIGN.md section 6, "Integration"):
///   f_ext(q, v) = force + stiffness (q - position) + damping (v - velocity).
/// Its Jacobian enters the step Jacobian; the pattern of `stiffness` and `damping` must lie within
/// the pattern given to BeltIntegrator::set_load_pattern().
struct LinearizedLoad {
  Eigen::VectorXd force;     ///< [N, N m] at (q_p, v_p)
  Eigen::VectorXd position;  ///< q_p [m, rad]
  Eigen::VectorXd velocity;  ///< v_p [m/s, rad/s]
  Eigen::SparseMatrix<double> stiffness;  ///< d f_ext / d q (empty: none)
  Eigen::SparseMatrix<double> damping;    ///< d f_ext / d q_dot (empty: none)
};

/// Integrates one belt. Holds the last force f0 and the LU workspace; step() continues from
/// the state it last initialized or produced.
class BeltIntegrator {
 public:
  /// Throws InputError when options.Validate() fails.
  BeltIntegrator(const BeltModel& model, const BeltIntegratorOptions& options);
  ~BeltIntegrator();
  BeltIntegrator(const BeltIntegrator&) = delete;
  BeltIntegrator& operator=(const BeltIntegrator&) = delete;

  /// Starts from `state` (positions, velocities, internal states): evaluates f0 under
  /// `conditions` (internal states frozen) and sets the consistent acceleration M a0 = f0.
  void initialize(BeltState& state, const BeltConditions& conditions);
  /// The same with an extra generalized force on the belt at `state` (e.g. the contact forces).
  void initialize(BeltState& state, const BeltConditions& conditions,
                  const Eigen::VectorXd& extra_force);

  /// Declares the largest pattern a LinearizedLoad's matrices may have (any values; only the
  /// pattern counts). Call before the first step; it fixes the LU's symbolic analysis.
  void set_load_pattern(const Eigen::SparseMatrix<double>& pattern);

  /// Advances `state` by h [s] > 0 to the conditions at the end of the step. On failure the
  /// state is left as it was.
  BeltStepSummary step(BeltState& state, const BeltConditions& conditions_at_end, double h);
  /// The same with the linearized external load `load` (nullptr: none) added to the belt forces.
  BeltStepSummary step(BeltState& state, const BeltConditions& conditions_at_end, double h,
                       const LinearizedLoad* load);

  /// dv/dq [1/s] within a step of length h: the end velocity is v_p + gamma / (beta h) (q - q_p)
  /// about the constant-acceleration predictor q_p = q0 + h v0 + h^2 a0 / 2, v_p = v0 + h a0,
  /// exactly (Newmark's update is linear in q). A load linearized about (q_p, v_p) may fold its
  /// damping into its stiffness with this factor.
  double velocity_per_position(double h) const { return gamma_ / (beta_ * h); }

  /// The force f of the last accepted state [N, N m] (with the external load, if any).
  const Eigen::VectorXd& force() const { return f0_; }
  const BeltForces& last_evaluation() const { return eval_; }

 private:
  struct Solver;
  const BeltModel& model_;
  BeltIntegratorOptions options_;
  double alpha_m_ = 0.0, alpha_f_ = 0.0, gamma_ = 0.0, beta_ = 0.0;
  Eigen::VectorXd f0_;
  BeltForces eval_;
  std::unique_ptr<Solver> solver_;
};

}  // namespace ftire
