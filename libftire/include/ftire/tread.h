#pragma once
// The FTire tread and contact model (DESIGN.md section 6, "Tread"; docs/ftire-tread.md):
// massless contact elements between neighbouring belt nodes, on lines across the tread width
// (parallel or at seeded random lateral positions), each a radial tread-rubber column with a
// unilateral normal spring-damper and a 2-D stick/slip shear element (ftire/friction.h) on the
// road.
//
// Split (STYLE.md): TreadParameters (checked input) -> TreadModel (element layout, constant);
// TreadState (per-element contact memory); evaluate_contact(...) is the contact processor of one
// step: for the belt configuration (q, q_dot) and the rim pose it returns the generalized
// contact forces on the belt DOF (ftire/belt_model.h numbering), their Jacobians and the new
// element states. Pure: the previous state is not changed.
//
// Kinematics of an element at circumferential fraction s in [0, 1) of segment i (between belt
// nodes i and i+1) and lateral position eta [m] (rim frame, as belt_model.h):
//   belt line   P(s) = R e_r(theta_e) + sum_k N_k(s) u_k,   theta_e = theta_i + s Delta,
//               u_k = p_k - R e_r(theta_k) the displacements of the nodes k = i-1 .. i+2 and
//               N_k the Catmull-Rom weights (C1 across segments, sum N_k = 1, so the reference
//               circle is exact and rigid translations are reproduced exactly);
//   tangent     T = dP/ds = R Delta e_t(theta_e) + sum_k N_k'(s) u_k,
//   normal      n = m / |m|,  m = T x e_y = (-T_z, 0, T_x)   (in the wheel plane, outward);
//   torsion and lateral bending interpolated the same way: beta = sum N_k beta_k,
//               kappa = sum N_k kappa_k;
//   surface     X = P + eta cos(beta) e_y + (eta sin(beta) + w(eta) + h(eta)) n,
//               w = kappa b_belt ((eta / b_belt)^2 - 1/12) the cross-section bending shape,
//               h(eta) the height of the unloaded tread surface above the belt line.
// X is the tread surface point of the element: where its rubber column meets the road.
//
// Contact (road frame, ftire/road.h): the road's tangent plane near X from three heights
// (tangent_plane, spacing = contact_spacing / 2), penetration delta = n_r . (P_0 - X_w) >= 0,
// normal force F_n = max(0, k_n delta + c_n delta_dot) along n_r, the shear element between X_w
// and its anchor on the road (stick_slip_update; anchors as world points, projected on the
// current plane each step). An element out of contact has no anchor; it takes one where it first
// touches down.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <string>
#include <vector>

#include "ftire/friction.h"
#include "ftire/road.h"
#include "ftire/tire_data.h"

namespace ftire {

class BeltModel;

/// The tread's physical and layout parameters (SI).
struct TreadParameters {
  double width = 0.0;  ///< b_t [m] > 0, tread width across which the lines are placed
  int lines = 10;      ///< [-] contact lines across the tread, 1..100
  /// [-] contact elements per belt segment and line, 1..50 (FTire: 5..50)
  int elements_per_segment = 10;
  bool random_placement = false;  ///< lateral positions random (seeded) instead of parallel
  long random_seed = 1;           ///< [-] seed of the random placement
  /// [Pa] > 0, tread rubber Young's modulus (compression of the rubber columns)
  double rubber_modulus = 0.0;
  double net_to_gross = 0.7;     ///< [-] in (0, 1], rubber share of the tread surface
  double loss_factor = 0.15;     ///< [-] >= 0, tan(delta) of the tread rubber
  /// [Hz] > 0, frequency at which tan(delta) is turned into a viscous damper c = k tan(delta)/omega
  double damping_frequency = 100.0;
  double cap_base_height = 0.0;  ///< [m] >= 0, rubber under the grooves
  /// beta [-] in [0, 5]: F_n = k_n delta (1 + beta delta / t), t = cap base + groove depth (the
  /// column's height); 0 = linear (TireData Tread::compression_progression)
  double compression_progression = 0.0;
  /// Groove depth d(eta) [m] >= 0 across the tread: (y, depth) knots, piecewise linear,
  /// constant beyond the ends; one knot = uniform
  std::vector<double> depth_y, depth;
  /// Radial drop of the tread surface below the centre at eta [m]: (y, drop) knots; empty = flat
  std::vector<double> drop_y, drop;
  /// [m] > 0, height of the unloaded tread surface above the belt line at the centre (outer
  /// radius minus belt radius)
  double surface_height = 0.0;
  /// [m] > 0, spacing of the three road heights of the tangent plane
  double plane_spacing = 0.001;
  /// [-] 1..16: where the road is not planar under an element (a step, an edge, a kink: the
  /// second difference of the heights across its strip exceeds 10 um), its normal force is
  /// the sum over subpoints x subpoints points spread over its strip (each with its own
  /// tangent plane, spacing plane_spacing / subpoints), so that a cleat edge crossing the strip
  /// changes the force continuously instead of by a whole element; 1 = the point law everywhere
  int subpoints = 1;

  /// Empty when valid; else names the field and the bound it violates.
  std::string Validate() const;
};

/// Tread parameters from the basic data of a tire data file and the belt radius [m]:
/// tread width, depth profile, cap base height, belt profile (as the tread drop), rubber
/// modulus, net-to-gross, loss factor, discretization (lines, spacing -> elements per segment
/// at the belt's arc length, placement, seed) and surface height = overall_diameter / 2 - R.
/// Throws InputError (file `label`) on data the tread cannot use (e.g. tread wider than the
/// section, surface below the belt).
TreadParameters tread_parameters_from(const TireDataFile& file, double belt_radius,
                                      double belt_arc_length, const std::string& label);

/// One contact element's place.
struct TreadElement {
  int segment = 0;     ///< i: between belt nodes i and i+1 (mod N)
  double s = 0.0;      ///< [-] circumferential fraction in [0, 1)
  double eta = 0.0;    ///< [m] lateral position (rim frame y), |eta| <= width / 2
  double height = 0.0;  ///< h(eta) [m] unloaded surface above the belt line
  double normal_stiffness = 0.0;  ///< k_n [N/m] of the rubber column at small compression
  /// beta / t [1/m]: the column's progression, F_n = k_n delta (1 + (beta / t) delta)
  double progression_per_m = 0.0;
  double normal_damping = 0.0;    ///< c_n [N s/m]
  double shear_stiffness = 0.0;   ///< k_t [N/m]
  double shear_damping = 0.0;     ///< c_t [N s/m] (raised per step where mu falls with speed)
  double area = 0.0;              ///< [m^2] rubber area (net) carried by the element
  double length = 0.0;            ///< [m] the element's strip along the circumference (surface)
  double width = 0.0;             ///< [m] the element's strip across the tread
  double sin_theta = 0.0, cos_theta = 1.0;  ///< of the reference angle theta_e (cached)
};

/// The built tread: element layout and laws, constant.
class TreadModel {
 public:
  /// Throws InputError (key path "tread.<field>") when parameters.Validate() fails, or when the
  /// tread is wider than makes sense for the belt (|eta| > 1.5 belt width).
  TreadModel(const BeltModel& belt, const TreadParameters& parameters, const Friction& friction);

  const TreadParameters& parameters() const { return parameters_; }
  const std::vector<TreadElement>& elements() const { return elements_; }
  int element_count() const { return static_cast<int>(elements_.size()); }
  /// The elements of segment i are [segment_begin(i), segment_begin(i + 1)) (ordered by
  /// segment, then station, then line), i = 0..N; the contact processor visits only the
  /// segments its proximity test keeps.
  int segment_begin(int i) const { return segment_begin_[static_cast<std::size_t>(i)]; }
  const FrictionLaw& friction() const { return friction_; }
  /// [m] the largest |eta| of an element
  double max_lateral() const { return max_lateral_; }
  /// [m] the largest unloaded surface height h(eta) above the belt line
  double max_height() const { return max_height_; }
  /// [m] the largest half length or half width of an element's strip
  double max_strip_half() const { return max_strip_half_; }

 private:
  TreadParameters parameters_;
  std::vector<TreadElement> elements_;
  std::vector<int> segment_begin_;  // N + 1 offsets into elements_
  FrictionLaw friction_;
  double max_lateral_ = 0.0, max_height_ = 0.0, max_strip_half_ = 0.0;
};

/// A contact element's memory between steps.
struct TreadElementState {
  Eigen::Vector3d anchor = Eigen::Vector3d::Zero();  ///< [m] world point of the shear tip
  /// [N] normal force of the last step: it sets the shear damping floor of this step (frozen
  /// over the step, so the force stays smooth in q and q_dot)
  double normal_force = 0.0;
  bool in_contact = false;
  bool sticking = true;  ///< stick/slip memory flag
  bool operator==(const TreadElementState&) const = default;
};

/// The per-element memory of the whole tread.
struct TreadState {
  std::vector<TreadElementState> elements;
};
TreadState initial_tread_state(const TreadModel& tread);

/// Pose and motion of the rim in the world (road) frame.
struct RimPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< c [m] rim centre
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< Q: world = c + Q rim-frame
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< c_dot [m/s]
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< omega_w [rad/s], world
};

/// What the contact processor evaluates: the generalized contact forces at (q, q_dot).
struct ContactResult {
  Eigen::VectorXd force;  ///< [N, N m] generalized contact force on the 5 N belt DOF
  Eigen::SparseMatrix<double> stiffness;  ///< d force / d q (when requested)
  Eigen::SparseMatrix<double> damping;    ///< d force / d q_dot (when requested)
  TreadState state;                       ///< element states at the end of the step
  /// indices of the elements in contact (ascending); the next evaluation into this result
  /// resets only these entries of `state`
  std::vector<int> contact_indices;
  // contact patch data (world frame, sums over elements in contact)
  Eigen::Vector3d total_force = Eigen::Vector3d::Zero();  ///< [N] road on tire, world
  Eigen::Vector3d total_moment = Eigen::Vector3d::Zero();  ///< [N m] about the rim centre, world
  int elements_in_contact = 0;
  int elements_sliding = 0;
  int elements_tested = 0;  ///< evaluated past the rapid proximity test
  double contact_area = 0.0;  ///< [m^2] net rubber area in contact
  double peak_pressure = 0.0;  ///< [Pa] largest F_n / area
  double friction_power = 0.0;  ///< [W] dissipated by sliding
  /// [W] >= 0, dissipated by the tread dampers of the elements in contact: the normal damper
  /// c_n delta_dot^2 (while it carries force, F_n > 0) and the shear damper c_t |p_dot - q_dot|^2,
  /// p_dot the base's and q_dot = v_road + s the tip's velocity in the tangent plane (c_t with
  /// its stability floor); zero in a quasi-static evaluation
  double damping_power = 0.0;
  /// [W] >= 0, normal spring energy the unilateral law gives up: while the normal force is
  /// clipped (the surface recedes faster than the rubber recovers, k_n delta + c_n delta_dot
  /// <= 0) the spring's energy k_n delta^2 / 2 falls at k_n delta |delta_dot| with no force doing
  /// work; a loss of the tread that no damper accounts for (zero in a quasi-static evaluation)
  double clipped_normal_power = 0.0;
  Eigen::Vector2d patch_min = Eigen::Vector2d::Zero();  ///< [m] x, y extent of the contact
  Eigen::Vector2d patch_max = Eigen::Vector2d::Zero();  ///< points in the world frame
};

/// Element surface point X(q) in the rim frame with its Jacobian dX/dq on the 20 local DOF
/// (nodes i-1, i, i+1, i+2, 5 each) and, if wanted, the second derivative contracted with a
/// force F: d^2 (F . X) / dq^2 (20 x 20). Exposed for the finite-difference tests.
struct TreadKinematics {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, 20> jacobian = Eigen::Matrix<double, 3, 20>::Zero();
  int nodes[4] = {0, 0, 0, 0};  ///< global node indices i-1, i, i+1, i+2
};
TreadKinematics tread_kinematics(const BeltModel& belt, const TreadElement& element,
                                 const Eigen::VectorXd& q);
Eigen::Matrix<double, 20, 20> tread_geometric_stiffness(const BeltModel& belt,
                                                        const TreadElement& element,
                                                        const Eigen::VectorXd& q,
                                                        const Eigen::Vector3d& force);

struct ContactOptions {
  bool with_jacobians = true;
  /// time step h [s] > 0 of the shear elements' implicit update; +infinity: quasi-static
  /// (rates ignored)
  double time_step = 1e-3;
  /// [1/s] >= 0. When > 0 (and rates count, a finite time step), the rate tangent is folded into
  /// the position tangent: stiffness = dF/dq + rate_factor dF/dq_dot, damping is left empty.
  /// For an integrator whose end-of-step velocity is linear in the position,
  /// q_dot = q_dot_p + rate_factor (q - q_p) (Newmark: gamma / (beta h)), this is the whole
  /// linearization at half the cost.
  double rate_factor = 0.0;
};

/// The contact processor for one step ending at time t [s]: belt configuration (q, q_dot) in
/// the rim frame, rim pose at t, previous element states. Out-of-contact elements lose their
/// anchors. `out` may be reused from call to call: its buffers are kept (entries of
/// out.state.elements left marked in contact are reset). Elements whose belt segment is higher above the road's max_height over the segment's box
/// than any of its surface points can reach are not evaluated (rapid proximity test).
void evaluate_contact(const BeltModel& belt, const TreadModel& tread, const Road& road, double t,
                      const RimPose& rim, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                      const TreadState& previous, const ContactOptions& options,
                      ContactResult& out);

}  // namespace ftire
