#pragma once
// FETire/static (DESIGN.md section 5 "Solvers"; the FTire/calc load cases of the seed): static
// load cases of the standing tire on a fixed rim against a road that is moved.
//
// Sequence. (1) Inflate under pressure control (fetire/inflation.h); from then on the gas amount
// is fixed and the pressure follows the cavity volume isothermally (kappa = 1, a slow static
// process): p_g = p_abs(V) - p_atm, with the rank-one tangent (p_abs / V) dV dV^T.
// (2) Approach: the road is placed where it just touches the inflated tread (deflection d = 0).
// (3) Deflect in steps, deflection- or load-controlled (for a target F_z the deflection is found
// by secant iterations on F_z(d)). (4) For lateral, longitudinal and torsion the road is then
// moved (or turned) in steps at high friction, at the loaded deflection.
//
// Each step is a Newton solve of r(u) = f_int(u) - p_g(V(u)) dV/du - f_c(u) = 0 with the
// tangent K_int - p_g d2V/du2 + K_c + (kappa p_abs / V) dV dV^T (fetire/contact.h for f_c, K_c;
// with the friction bound frozen during a solve K_c is symmetric, and with the kCurrent bound
// only its symmetric part enters, the solver being symmetric), followed by Uzawa updates of the
// contact multipliers and friction bounds until the penetration and friction tolerances hold
// (ContactEvaluation::within_tolerances); an increment that fails is cut back (halved) and
// retried from the last converged state. Every converged increment commits the contact history
// (anchors, stick flags, bounds), so friction follows the loading path.
//
// Road placement (tire-fixed frame = C-axis system; the rim does not move). The road normal is
// n = R_x(-gamma) e_z = (0, sin gamma, cos gamma) for camber gamma: gamma > 0 is the ISO 8855
// inclination of the wheel, a positive rotation about the x axis (the top of the wheel leans to
// -y, to the right seen from behind). The road plane lies at distance D = h + H - d from the
// wheel centre along -n: h = max_k(-n . x_k) over the inflated, unloaded tread nodes (for
// gamma = 0 the lowest tread-node radius R_free, so the plane is z = -(R_free - d)), H the cleat
// height (0 on a flat road: d is counted from the first touch of the cleat top). The road
// approaches along its own normal, as on a loading rig. Lateral and longitudinal cases move the
// road by s along its y or x axis (the force follows it: F_y = c_y s, c_y > 0), torsion turns it
// by psi about its normal through the point below the wheel centre (M_z = c_psi psi).
//
// Outputs per step: force and moment of the road on the tire in the C-axis system (moments about
// the wheel centre); the same force in the W-axis orientation (x along the wheel plane on the
// road, z the road normal); the hub load (tire on rim) from the element and gas forces on the
// rim nodes, which balances the road force at equilibrium; contact area (sum of the tributary
// areas of the nodes in contact), footprint length and width (extent of the nodes in contact in
// road x and y), peak contact pressure (max node force / tributary area).
#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fetire/contact.h"
#include "ftire/static_case.h"
#include "fetire/fe_model.h"
#include "fetire/inflation.h"
#include "fetire/newton.h"
#include "fetire/tire_design.h"
#include "ftire/road.h"

namespace fetire {

// The load cases are shared with FTire (ftire/static_case.h).
using ftire::StaticCase;
using ftire::to_string;
using ftire::parse_static_case;
using ftire::is_cleat_case;
using ftire::is_camber_case;
using ftire::is_tangential_case;

struct StaticOptions {
  StaticCase load_case = StaticCase::kFlat;
  /// Final deflection d [m] > 0 (deflection control); exactly one of deflection_m and load_n.
  std::optional<double> deflection_m;
  /// Target vertical force F_z [N] > 0 of the road on the tire (load control).
  std::optional<double> load_n;
  /// Deflection steps from first contact to the final deflection [-], >= 1.
  int steps = 10;
  /// Relative tolerance of load control: |F_z - F| <= load_tolerance F [-], in (0, 1). With
  /// friction the equilibrium at a given deflection is not unique (which nodes stick depends on
  /// the path of the solves), and F_z(d) can jump by a few newtons within a fraction of a
  /// micrometre; once F_z - F changes sign over a deflection interval narrower than a tenth
  /// of the contact's penetration tolerance (the resolution of the deflection itself), the
  /// trial nearest to F is taken instead.
  double load_tolerance = 1e-4;
  int max_secant_iterations = 12;  ///< of load control's last step, >= 1
  /// Camber gamma [rad], |gamma| <= 30 deg (camber cases only; 0 otherwise).
  double camber_rad = 0.0;
  /// The cleat of the cleat cases, required there and forbidden elsewhere; x_m, y_m are taken as
  /// given, relative to the point below the wheel centre (road origin). Transversal: the cleat
  /// angle is as given (0 = across); longitudinal: pi/2 is added.
  std::optional<ftire::CleatSpec> cleat;
  /// Final road travel of lateral/longitudinal cases [m] or turn of torsion [rad], >= 0; 0 takes
  /// default_travel(). Must be 0 for the other cases.
  double travel = 0.0;
  int tangential_steps = 10;  ///< steps of the tangential stage [-], >= 1
  /// mu_adh = mu_slide of the "high friction" tangential cases [-] (sticking but for the
  /// footprint's edge, where the normal force vanishes); it replaces contact.friction_data in
  /// both stages of those cases.
  double high_friction_mu = 3.0;
  int max_cutbacks = 6;  ///< halvings of a failed step before giving up, >= 0
  /// Road contact. On a trapezoid or round cleat the tangent plane's spacing is at most a tenth
  /// of the cleat's edge (a plane sampled across the edge tilts the plateau beside it and lowers
  /// a rounded top; docs/fetire-static.md "Cleat edges").
  ContactOptions contact;
  /// Newton settings of every step. The relative residual tolerance is 1e-7 of the force scale
  /// (about 0.5 mN on a 5 kN load), not the smooth inflation's 1e-9: at the stick/slip edge of
  /// the footprint the friction law is non-smooth, and Newton's residual stalls there at about
  /// 1e-7 relative, far below anything the outputs resolve (the hub/road balance is checked to
  /// 1e-6).
  /// The line search is on the slope of the potential (NewtonOptions::LineSearch::kEnergySlope):
  /// with the friction bounds frozen during a solve the static problem has one (strain energy,
  /// gas, penalty contact, Huber-like friction), and a sliding node's zero stiffness along its
  /// slip makes full Newton steps overshoot it where the residual norm is a poor guide.
  NewtonOptions newton = [] {
    NewtonOptions n;
    n.relative_residual_tolerance = 1e-7;
    n.line_search = NewtonOptions::LineSearch::kEnergySlope;
    n.reuse_factorization = true;
    return n;
  }();
  InflationOptions inflation;  ///< pressure_pa must be set; its temperature is the gas temperature
  /// Empty when valid; else names the field and the bound it violates.
  std::string Validate() const;
  /// Default travel of a tangential case: 10 mm lateral / longitudinal, 3 deg torsion.
  static double default_travel(StaticCase c);
};

/// One converged step.
struct StaticStepResult {
  int index = 0;            ///< 1, 2, ... within its stage
  bool tangential = false;  ///< a step of the tangential stage (else of the vertical one)
  double deflection_m = 0.0;    ///< d [m]
  double displacement_m = 0.0;  ///< road travel s [m] (lateral: along y, longitudinal: along x)
  double rotation_rad = 0.0;    ///< road turn psi [rad] (torsion)
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();     ///< road on tire, C-axis [N]
  Eigen::Vector3d moment_nm = Eigen::Vector3d::Zero();   ///< about the wheel centre, C-axis [N m]
  Eigen::Vector3d force_w_n = Eigen::Vector3d::Zero();   ///< road on tire, W-axis orientation [N]
  /// Tire on rim, from the element and gas forces on the rim nodes [N], [N m] (C-axis, about the
  /// wheel centre): equals force_n / moment_nm at equilibrium.
  Eigen::Vector3d hub_force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d hub_moment_nm = Eigen::Vector3d::Zero();
  double contact_area_m2 = 0.0;     ///< sum of the tributary areas of nodes in contact [m^2]
  double footprint_length_m = 0.0;  ///< extent of nodes in contact along road x [m]
  double footprint_width_m = 0.0;   ///< ... along road y [m]
  double peak_pressure_pa = 0.0;    ///< max F_n / A_t [Pa]
  double max_penetration_m = 0.0;   ///< [m] (<= the contact's penetration tolerance)
  int contact_nodes = 0;
  int sliding_nodes = 0;
  double pressure_pa = 0.0;  ///< gauge gas pressure [Pa] (follows the volume)
  double volume_m3 = 0.0;    ///< cavity volume [m^3]
  int newton_iterations = 0;  ///< all solves of the step (cutbacks, Uzawa, secant trials)
  int augmentations = 0;
  int cutbacks = 0;
};

/// State of a converged step, for outputs (VTK).
struct StaticStepState {
  Eigen::VectorXd u;  ///< free-DOF displacements from the reference [m]
  /// Contact force per FE node [N], node-major (zero off the tread nodes), tire frame.
  Eigen::VectorXd contact_force_n;
  /// Contact pressure per FE node as the vector F_n / A_t times the road normal [Pa] (its
  /// magnitude is the pressure), node-major.
  Eigen::VectorXd contact_pressure_pa;
  RoadPose pose;
};

struct StaticSummary {
  Termination termination = Termination::kFailure;
  /// What failed and where: the case, the stage and the step.
  std::string message;
  /// True when the case left the admissible range (a deflection past the rim flange, a load
  /// that would need one, a cleat the tire cannot straddle): bad input, not numerics.
  bool invalid_input = false;
  StaticCase load_case = StaticCase::kFlat;
  int failed_step = 0;  ///< 1-based step that failed (0: none or before the steps)
  InflationSummary inflation;
  std::vector<StaticStepResult> steps;
  double free_radius_m = 0.0;       ///< h of the road placement (R_free for gamma = 0) [m]
  double max_deflection_m = 0.0;    ///< deflection at which the road reaches the rim flange [m]
  double gas_kappa = 1.0;           ///< isothermal
  int newton_iterations = 0;
  int factorizations = 0;           ///< numeric factorizations of the load case's tangents
  int cg_iterations = 0;            ///< CG iterations on earlier factorizations (NewtonOptions::reuse_factorization)
  double solve_time_s = 0.0;        ///< the load case after inflation [s]
  bool converged() const { return termination == Termination::kConverged; }
  /// One line: case, termination, steps, final forces, time.
  std::string BriefReport() const;
  /// dF_z/dd [N/m] from the last two vertical steps (backward difference), 0 if fewer than 2.
  double vertical_stiffness_n_m() const;
};

/// Called after every converged step (for progress and outputs).
using StaticStepObserver = std::function<void(const StaticStepResult&, const StaticStepState&)>;

/// Runs a load case from an inflated state (inflate() with the same model). options.inflation
/// is not used. Invalid options give a Summary with invalid_input set.
StaticSummary static_load_case(const TireDesign& design, const FeModel& model, const InflatedState& inflated,
                               const StaticOptions& options, const StaticStepObserver& observer = {});

/// One tangential stage that continues a shared loading (static_load_cases_from_one_loading).
struct TangentialBranch {
  StaticCase load_case = StaticCase::kLateral;  ///< lateral, longitudinal or torsion
  double travel = 0.0;        ///< as StaticOptions::travel [m] or [rad]
  int tangential_steps = 10;  ///< as StaticOptions::tangential_steps [-]
};

/// Lateral, longitudinal and torsion load the tire the same way before their tangential stages
/// (flat road, no camber, high friction in both stages). This runs that vertical stage once,
/// with `loading` (whose load_case, travel and tangential_steps each branch replaces), and each
/// branch's tangential stage from a copy of the loaded state. Each summary is the one
/// static_load_case gives for its case, vertical steps, iteration counts and the shared stage's
/// time included, except for where the linear solver starts: the factorization that CG reuses
/// (NewtonOptions::reuse_factorization) comes from the branch before, which moves the forces by
/// far less than their tolerances (tested). No observer; if the shared stage fails, every branch
/// reports that.
std::vector<StaticSummary> static_load_cases_from_one_loading(const TireDesign& design, const FeModel& model,
                                                              const InflatedState& inflated, const StaticOptions& loading,
                                                              const std::vector<TangentialBranch>& branches);

/// Inflates (options.inflation) and runs the load case.
StaticSummary static_analysis(const TireDesign& design, const FeModel& model, const StaticOptions& options,
                              const StaticStepObserver& observer = {});

}  // namespace fetire
