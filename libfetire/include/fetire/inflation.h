#pragma once
// FETire inflation (DESIGN.md section 5, "Pressure" and "Solvers"): the unloaded tire on a
// fixed rim is inflated under pressure control, r(u) = f_int(u) - p_g dV/du = 0, with the load
// stiffness -p_g d2V/du2 in the tangent, by Newton with load stepping in pressure (steps cut
// back on failure). The inflated state then fixes the gas amount for later analyses:
// m R = p_abs V / T (ideal gas, absolute pressure).
#include <Eigen/Core>

#include <string>
#include <vector>

#include "fetire/cavity.h"
#include "fetire/fe_model.h"
#include "fetire/newton.h"

namespace fetire {

struct InflationOptions {
  double pressure_pa = 0.0;        ///< target gauge pressure [Pa], > 0
  /// equal pressure increments, >= 1 (two suffice for the shipped designs: the inflation curve
  /// is smooth and the secant predictor starts the second close; a failing one is cut back)
  int pressure_steps = 2;
  int max_cutbacks = 6;            ///< halvings of a failed increment before giving up
  double temperature_k = 293.15;   ///< gas temperature [K]
  double atmospheric_pressure_pa = 101325.0;  ///< [Pa]
  /// Solve the Newton steps through one sector when the model is cyclically symmetric and the
  /// start state rotation invariant (fetire/cyclic_modal.h, WaveZeroReduction): exact, since
  /// the inflated state of such a model is invariant, and linear in the DOF. false: always the
  /// sparse Cholesky of the whole tangent.
  bool use_symmetry = true;
  /// Newton settings; an earlier factorization is reused as the CG preconditioner (the
  /// inflation tangent is positive definite on a fixed rim, and changes smoothly with pressure).
  NewtonOptions newton = [] {
    NewtonOptions n;
    n.reuse_factorization = true;
    return n;
  }();
  std::string Validate() const;
};

struct InflationStep {
  double pressure_pa = 0.0;  ///< gauge pressure of the increment [Pa]
  NewtonSummary newton;
};

struct InflationSummary {
  Termination termination = Termination::kFailure;
  std::string message;  ///< what failed and where, when not converged
  std::vector<InflationStep> steps;
  double volume_uninflated_m3 = 0.0;
  double volume_inflated_m3 = 0.0;
  int newton_iterations = 0;
  int factorizations = 0;
  bool by_symmetry = false;  ///< the steps were solved through one sector (use_symmetry)
  double time_s = 0.0;
  bool converged() const { return termination == Termination::kConverged; }
  std::string BriefReport() const;
};

/// The inflated, unloaded tire on a fixed rim.
struct InflatedState {
  Eigen::VectorXd u;        ///< free-DOF displacements from the reference [m]
  double pressure_pa = 0.0; ///< gauge [Pa]
  double volume_m3 = 0.0;   ///< cavity volume [m^3]
  GasModel gas;             ///< gas amount fixed at the inflated state
};

/// Inflates from the reference (or from `state.u` if it has the model's size).
InflationSummary inflate(const FeModel& model, const InflationOptions& options, InflatedState& state);

/// r(u) = f_int(u) - p_g dV/du at a fixed gauge pressure, for Newton (pressure control).
class PressureControlledSystem : public NonlinearSystem {
 public:
  PressureControlledSystem(const FeModel& model, double pressure_pa) : model_(model), p_(pressure_pa) {}
  Eigen::Index size() const override { return model_.dof(); }
  bool evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& residual, SparseMatrix* tangent,
                std::optional<RankOne>* rank_one) override;
  double force_scale() const override { return scale_; }

 private:
  const FeModel& model_;
  double p_;
  double scale_ = 1.0;
  InternalEvaluation internal_;
  Triplets volume_hessian_;
  Eigen::VectorXd volume_gradient_;
};

}  // namespace fetire
