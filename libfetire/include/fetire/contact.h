#pragma once
// Road contact of the FETire tread nodes (DESIGN.md section 5 "Tread" and "Solvers: static";
// section 6 "Tread: friction"): the contact element of one tread node against a locally planar
// road (the kernel, with its residual and consistent tangent), and the road contact of a whole
// model that evaluates every tread node against a Road placed in the tire-fixed frame (the
// assembler's side: which plane, which anchor, what to commit after a converged step).
//
// Frames. The FE model lives in the tire-fixed frame of fetire/mesh.h (the C-axis system at
// rest: x forward, y left along the spin axis, z up, origin at the wheel centre); the rim is
// fixed there. The road keeps its own frame (ftire/road.h: x forward, y left, z up, nominal
// plane z = 0) and is *moved*: a RoadPose places it in the tire frame,
//     x_tire = origin + Q x_road,
// so deflection, camber, lateral/longitudinal displacement and torsion are road poses.
//
// Normal contact: augmented Lagrangian on the gap to the road tangent plane. With the plane
// through p0 with unit upward normal n (tire frame) and a node at x,
//     g   = n . (x - p0)                       gap [m], < 0: penetration,
//     F_n = max(0, lambda - k_n g)             normal force [N] (lambda: Uzawa multiplier),
// k_n the penalty stiffness (a multiple of the node's tread column stiffness). lambda = 0 is the
// pure penalty method; Uzawa updates lambda <- F_n between solves until max(-g) <= a stated
// penetration tolerance, so the constraint holds to that tolerance whatever k_n is.
//
// Friction: a tangential anchor a on the road (where the node stuck) and a tangential penalty
// spring k_t. In the tangent basis E = [t1 t2] of the plane the slip is s = E^T (x - a), the
// trial force -k_t s, and the 2-D isotropic Coulomb return mapping of ftire/friction.h
// (stick_slip_update with the shear spring k_t, no damper, a pseudo time step) gives the 2-D
// friction force f_t: stick while |k_t s| <= mu_adh F_n, else slide with |f_t| = mu_slide(v) F_n
// along the trial direction, the anchor moving along. The force of the road on the node is
//     f = F_n n + E f_t                                                              (1)
// and the kernel's stiffness is K = -df/dx (it enters dr/dx for r = f_int - f_ext):
//     K = k_n n n^T - E (df_t/ds) E^T + k_n E (df_t/dF_n) n^T   (active node),  0 otherwise, (2)
// with df_t/ds, df_t/dF_n from the return mapping (stick: df_t/ds = -k_t I, df_t/dF_n = 0, so
// K = k_n n n^T + k_t E E^T, symmetric; sliding: the last term makes K unsymmetric).
//
// Friction bound. With the Coulomb limit mu F_n(x) taken at the current normal force (kCurrent)
// (1)-(2) are exact, but a sliding node's K has the unsymmetric block k_n mu E e n^T (e the slip
// direction), as large as the penalty itself: a symmetric solver given its symmetric part loses
// the Newton direction and the line search stalls where footprint-edge nodes slide. The static
// solver therefore freezes the bound during a Newton solve (kFrozen, the augmented-Lagrangian
// friction of Simo and Laursen): the return mapping takes F_b, the normal force of the last
// converged solve, so df_t/dF_n = 0 and K is symmetric for sticking and sliding nodes alike
// (sliding with constant mu: df_t/ds = -k_t mu F_b / |T| (I - e e^T)). A node touching down in
// a step has no bound yet (F_b = 0) and is frictionless in the first solve; taking the current
// F_n for it instead brings the stalls back (tried). The frozen bound is capped at the current
// normal force, F_b,eff = min(F_b, F_n), so that a node lifting off loses its friction with its
// normal force: uncapped, |f_t| = mu F_b held until F_n reached 0 and then dropped to 0, a jump
// in the residual that Newton could not converge across (the camber-flat case of the default
// design spent a third of its iterations and three cutbacks at such nodes). K leaves out the
// cap's dF_b/dF_n (the unsymmetric block above, for the capped nodes only), so it stays
// symmetric. The Uzawa loop then sets
// F_b <- F_n with the multipliers and solves again until the friction force is within a stated
// tolerance of the one the current F_n gives (ContactNodeResult::friction_bound_error_n).
// The plane (p0, n, E) is data of the kernel: (1)-(2) are exact for it, and for a flat road it
// is the road itself. On curved or tilted parts of a road (cleat edges and flanks) the plane is
// re-computed from the node's position at each evaluation (ftire::tangent_plane, three heights),
// and its change with x, which (2) leaves out, matters where the plane's tilt changes over the
// sampling width: there RoadContact takes the node's K by central differences of (1) with the
// plane re-computed (six kernel calls per such node), holding the frozen bound at its capped
// value and continuing F_n linearly past lift-off, so that the differences, like (2), leave out
// dF_b/dF_n and do not straddle the lift-off kink (either made the tangent indefinite where tread
// nodes touched down on a rounded cleat edge).
#include <Eigen/Core>

#include <string>
#include <vector>

#include "fetire/fe_model.h"
#include "fetire/tire_design.h"
#include "ftire/friction.h"
#include "ftire/road.h"

namespace fetire {

/// Where the road is: x_tire = origin + rotation x_road.
struct RoadPose {
  /// Q [-]: columns are the road's x, y, z axes in the tire frame (orthonormal, det +1).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< the road frame's origin in the tire frame [m]

  Eigen::Vector3d to_road(const Eigen::Vector3d& x_tire) const { return rotation.transpose() * (x_tire - origin); }
  Eigen::Vector3d to_tire(const Eigen::Vector3d& x_road) const { return origin + rotation * x_road; }
};

/// The road tangent plane at a node, in the tire frame.
struct ContactPlane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();    ///< p0 on the plane [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< n, unit, pointing out of the road [-]
  Eigen::Vector3d t1 = Eigen::Vector3d::UnitX();      ///< first tangent, unit, _|_ n [-]
  Eigen::Vector3d t2 = Eigen::Vector3d::UnitY();      ///< second tangent n x t1 [-]
  double friction_scale = 1.0;                        ///< the road's factor on mu [-]
};

/// How the tangential contact force is computed.
enum class FrictionModel {
  kFrictionless,  ///< f_t = 0
  kCoulomb        ///< anchors with the 2-D Coulomb return mapping (mu_adh, mu_slide(v))
};

/// Which normal force the Coulomb limit takes (see "Friction bound" above).
enum class FrictionBound {
  kCurrent,  ///< F_n(x): exact, unsymmetric tangent for sliding nodes
  kFrozen    ///< min(F_b, F_n), F_b of the history: symmetric tangent, made consistent by Uzawa updates
};

/// Constant data of one contact node.
struct ContactNodeParams {
  double normal_penalty_n_m = 0.0;      ///< k_n [N/m] > 0
  double tangential_penalty_n_m = 0.0;  ///< k_t [N/m] > 0 (only used with friction)
  double tributary_area_m2 = 0.0;       ///< A_t [m^2] > 0: the contact pressure is F_n / A_t
};

/// What the kernel remembers of the last converged step.
struct ContactNodeHistory {
  double multiplier_n = 0.0;  ///< lambda [N] >= 0 (augmented Lagrangian; 0: pure penalty)
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  ///< a [m], tire frame, on the road
  bool sticking = true;  ///< the stick/slip memory flag of the return mapping
  /// F_b [N] >= 0, the frozen normal force of the Coulomb limit (0 until a solve gave one)
  double friction_bound_n = 0.0;
};

/// Friction of the kernel: the model, the law and the pseudo time step of a static step.
struct ContactFriction {
  FrictionModel model = FrictionModel::kFrictionless;
  const ftire::FrictionLaw* law = nullptr;  ///< required for kCoulomb
  FrictionBound bound = FrictionBound::kCurrent;
  /// dt [s] > 0: a static step counts as this much time, so the sliding speed entering
  /// mu_slide(v) is the slip of one step per dt.
  double pseudo_time_step_s = 1.0;
  /// kFrozen: cap the bound at the current normal force, min(F_b, F_n) (see "Friction bound").
  /// RoadContact's finite-difference tangent on tilted planes turns the cap off around a point,
  /// with F_b set to the capped value there, so that it leaves out dF_b/dF_n as (2) does.
  bool cap_bound = true;
};

/// Result of one contact node.
struct ContactNodeResult {
  bool active = false;     ///< F_n > 0
  bool sliding = false;    ///< the return mapping slid
  double gap_m = 0.0;      ///< g [m] (< 0: penetration), also for inactive nodes
  double normal_force_n = 0.0;  ///< F_n [N] >= 0
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();  ///< f of eq. (1) [N], road on node, tire frame
  /// K = -df/dx of eq. (2) [N/m] (unsymmetric for a sliding node); zero when inactive
  Eigen::Matrix3d stiffness_n_m = Eigen::Matrix3d::Zero();
  /// How far the friction force f_t is from the one the current F_n would give [N]: with
  /// kFrozen, mu |F_n - F_b| for a sliding node and max(0, |f_t| - mu_adh F_n) for a sticking
  /// one; 0 with kCurrent or without friction.
  double friction_bound_error_n = 0.0;
  ContactNodeHistory history;  ///< the history to commit if the step is accepted
};

/// The contact kernel: force (1) and stiffness (2) of one node at x [m] against `plane`, from
/// the history of the last converged step. With `extended`, (1) is continued linearly past lift-off
/// (F_n = lambda - k_n g also where that is <= 0, the node counted active): RoadContact's
/// finite-difference tangent uses it so that its stencil does not straddle the lift-off kink.
ContactNodeResult contact_node(const ContactNodeParams& params, const ContactFriction& friction,
                               const ContactPlane& plane, const ContactNodeHistory& previous,
                               const Eigen::Vector3d& x, bool extended = false);

/// Options of the road contact of a model.
struct ContactOptions {
  /// k_n = penalty_factor x (the node's tread column stiffness E g A_t / t) [-], >= 1.
  /// 100 keeps the penetration near 1 % of the tread rubber's compression.
  double penalty_factor = 100.0;
  /// k_t = tangential_penalty_factor x (the same column stiffness) [-], >= 1: the anchor spring
  /// in series with the tread shear (column stiffness / 3) of the coupling, which it softens by
  /// 1 / (3 factor): 3.3 % for 10. Stiffer anchors sharpen the stick/slip corner of the return
  /// mapping and cost Newton iterations (5 steps of the flat case on a 48 x 17 mesh: 141
  /// iterations at 100, 95 at 10, 70 at 3).
  double tangential_penalty_factor = 10.0;
  /// Uzawa updates follow a converged solve while max(-g) > penetration_tolerance_m [m] > 0.
  double penetration_tolerance_m = 5e-5;
  /// ... and while a friction force is off by more than friction_bound_tolerance x (the largest
  /// node normal force) [-] > 0 (FrictionBound::kFrozen), or by more than the Newton residual
  /// tolerance where that is larger (the static solver passes it to within_tolerances()).
  double friction_bound_tolerance = 1e-3;
  int max_augmentations = 12;  ///< Uzawa updates per step before giving up, >= 0
  FrictionModel friction = FrictionModel::kCoulomb;
  FrictionBound friction_bound = FrictionBound::kFrozen;
  /// The tread rubber's friction (constant mu_adh = mu_slide = 1 by default, a dry road).
  ftire::Friction friction_data = default_friction(1.0);
  double pseudo_time_step_s = 1.0;  ///< see ContactFriction [s] > 0
  /// Circumradius of the three-height triangle of ftire::tangent_plane [m] > 0: resolves cleat
  /// edges over about twice this width.
  double plane_spacing_m = 1e-3;
  /// Empty when valid; else names the field and the bound it violates.
  std::string Validate() const;

  /// Constant mu_adh = mu_slide = mu [-] (a sliding table of one point).
  static ftire::Friction default_friction(double mu);
};

/// Everything evaluated over all contact nodes at one state.
struct ContactEvaluation {
  std::vector<ContactNodeResult> nodes;  ///< one per tread node (RoadContact order)
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();    ///< sum of f [N]: road on tire, tire frame
  Eigen::Vector3d moment_nm = Eigen::Vector3d::Zero();  ///< sum of x x f about the wheel centre [N m]
  int active_nodes = 0;
  int sliding_nodes = 0;
  double max_penetration_m = 0.0;  ///< max(0, -g) over active nodes [m]
  double max_normal_force_n = 0.0;  ///< max F_n over the nodes [N]
  double max_friction_bound_error_n = 0.0;  ///< max friction_bound_error_n over the nodes [N]
  /// True when the Uzawa loop may stop: penetration and friction bound within their tolerances.
  /// The friction bound's tolerance is friction_bound_tolerance x the largest normal force, but
  /// not below `resolution_n` [N] >= 0, the force the equilibrium itself is solved to (the
  /// Newton residual tolerance): as the first nodes touch down the largest normal force is a
  /// fraction of a newton, and a bound error below the residual tolerance is not resolved.
  bool within_tolerances(const ContactOptions& o, double resolution_n = 0.0) const {
    return max_penetration_m <= o.penetration_tolerance_m &&
           max_friction_bound_error_n <= friction_bound_tolerance_n(o, resolution_n);
  }
  /// The friction-bound error within_tolerances() accepts [N].
  double friction_bound_tolerance_n(const ContactOptions& o, double resolution_n = 0.0) const {
    return std::max(o.friction_bound_tolerance * max_normal_force_n, resolution_n);
  }
};

/// The tread nodes of a model against one road (the assembler side of the contact kernel).
/// Holds the constant node data (penalties from the tread column stiffness) and the history of
/// the last converged step; evaluate() is const, commit()/augment() change the history.
class RoadContact {
 public:
  /// The road is referenced, not copied: it must outlive this object (copies of a RoadContact
  /// share it, so that a copy is a snapshot of the history to restore). Throws ftire::InputError
  /// for invalid options.
  RoadContact(const TireDesign& design, const FeModel& model, const ftire::Road& road, const ContactOptions& options);

  /// Places the road for the following evaluations.
  void set_pose(const RoadPose& pose) { pose_ = pose; }
  const RoadPose& pose() const { return pose_; }
  const ContactOptions& options() const { return options_; }

  /// Number of contact nodes (the model's tread nodes) and the FE node of contact node k.
  int size() const { return static_cast<int>(node_.size()); }
  int fe_node(int k) const { return node_[static_cast<size_t>(k)]; }
  const ContactNodeParams& params(int k) const { return params_[static_cast<size_t>(k)]; }

  /// The road tangent plane below (or above) a point x [m] of the tire frame.
  ContactPlane plane_at(const Eigen::Vector3d& x) const;

  /// Evaluates every contact node at positions x of all FE nodes [m] (FeModel numbering).
  /// Without want_stiffness the stiffness matrices are left zero.
  void evaluate(const Eigen::VectorXd& x, bool want_stiffness, ContactEvaluation& out) const;

  /// Accepts `e` (evaluated at x with the current pose) as the converged state: anchors, stick
  /// flags and multipliers of active nodes are kept and their friction bounds set to F_n (the
  /// next step starts from them), inactive nodes forget theirs; every node's
  /// position is remembered in road coordinates (a node that touches down in a later step
  /// anchors where it stood above the road).
  void commit(const Eigen::VectorXd& x, const ContactEvaluation& e);
  /// One Uzawa update for every active node (inactive: 0): lambda <- F_n and
  /// F_b <- F_b + omega (F_n - F_b) with the relaxation omega in (0, 1] [-]. omega < 1 damps the
  /// period-2 cycle of a footprint-edge node that slides with one bound and sticks with the next.
  void augment(const ContactEvaluation& e, double bound_relaxation = 1.0);

 private:
  ContactNodeHistory history_for(int k, const ContactPlane& plane) const;

  const ftire::Road* road_;
  ContactOptions options_;
  ftire::FrictionLaw law_;
  RoadPose pose_;
  std::vector<int> node_;                  // FE node per contact node
  std::vector<ContactNodeParams> params_;
  // committed history, anchors and previous positions in road coordinates (they move with it)
  std::vector<bool> in_contact_;
  std::vector<double> multiplier_;
  std::vector<double> friction_bound_;
  std::vector<bool> sticking_;
  std::vector<Eigen::Vector3d> anchor_road_;
  std::vector<Eigen::Vector3d> previous_road_;
};

}  // namespace fetire
