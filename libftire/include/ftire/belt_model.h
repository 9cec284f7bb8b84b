#pragma once
// The FTire flexible-belt structure model (DESIGN.md section 6, docs/ftire-structure.md):
// N lumped belt nodes on a circle round the rim, tied to the rim and to each other by
// nonlinear, pressure-dependent force elements, loaded by inflation pressure and by the
// inertia forces of the moving rim frame. No tread or road contact here.
//
// Split (STYLE.md): BeltParameters (checked input, per metre of circumference where a value is
// distributed) -> BeltModel (built, constant) ; BeltState (positions, velocities, internal
// states) ; evaluate_belt(model, conditions, previous, q, v, ...) assembles the generalized
// forces and their Jacobians from the kernels of ftire/belt_elements.h.
//
// Frame and degrees of freedom. Everything is in the rim-fixed rotating frame (C-axis
// orientation at zero rim rotation: x forward, y left along the spin axis, z up, origin at the
// rim centre; see belt_elements.h for e_r, e_t, e_y). Node i (0-based) has the reference angle
// theta_i = 2 pi i / N (node 0 on top, node N/4 in front) and 5 DOF at indices 5 i + k:
//   k = 0, 1, 2: x, y, z [m]   absolute position of the node in the rim frame;
//   k = 3: beta [rad]  torsion, rotation of the cross-section about +e_t(theta_i)
//                       (right-hand; beta > 0 lifts the left (+y) belt edge outwards);
//   k = 4: kappa [rad] lateral bending of the cross-section: its radial shape across the width
//                       is w(eta) = kappa b ((eta/b)^2 - 1/12), eta in [-b/2, b/2] the lateral
//                       coordinate, i.e. kappa is the slope of the edges (kappa > 0: edges
//                       outwards, zero mean so it does not move the node).
// The reference (inflated, unloaded) configuration is x = R sin theta, y = 0, z = R cos theta,
// beta = kappa = 0; it is an equilibrium at every pressure with the rim at rest.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <optional>
#include <string>
#include <vector>

#include "ftire/belt_elements.h"
#include "ftire/sparse_assembly.h"

namespace ftire {

/// Indices of a node's degrees of freedom.
enum BeltDof : int { kBeltX = 0, kBeltY = 1, kBeltZ = 2, kBeltTorsion = 3, kBeltBending = 4 };
inline constexpr int kBeltDofPerNode = 5;

/// A node-rim element per metre of belt circumference (radial, tangential or lateral). Per
/// node it is multiplied by the arc length R 2 pi / N. Stiffnesses follow the pressure law
/// c(p) = c_ref max(0, 1 + k_p (p / p_ref - 1)); dampers and the friction limit do not.
struct DistributedRimElement {
  double stiffness = 0.0;            ///< k1' [N/m^2] at p_ref
  double stiffness_quadratic = 0.0;  ///< k2' [N/m^3] at p_ref (F' += k2' d |d|)
  double stiffness_cubic = 0.0;      ///< k3' [N/m^4] at p_ref (F' += k3' d^3)
  double damping = 0.0;              ///< c' [N s/m^2]
  double maxwell_stiffness = 0.0;    ///< k_m' [N/m^2] at p_ref, Maxwell spring
  double maxwell_damping = 0.0;      ///< c_m' [N s/m^2], Maxwell damper (> 0 if k_m' > 0)
  double friction_stiffness = 0.0;   ///< k_f' [N/m^2] at p_ref, spring of the friction element
  double friction_force = 0.0;       ///< F_f' [N/m] slip limit of the friction element
  double pressure_sensitivity = 0.0;  ///< k_p [-] of every stiffness above
  double damping_pressure_sensitivity = 0.0;  ///< [-] the same law for the damper c'
  /// [-] the same law for the friction spring k_f'; absent: pressure_sensitivity
  std::optional<double> friction_stiffness_pressure_sensitivity;
  /// [-] the same law for the progressive term k2'; absent: pressure_sensitivity
  std::optional<double> quadratic_pressure_sensitivity;
  double friction_force_pressure_sensitivity = 0.0;  ///< [-] the same law for F_f'
};

/// A rotational element to the rim per metre of circumference (torsion or lateral bending).
struct DistributedRotationalElement {
  double stiffness = 0.0;  ///< [N m/rad per m = N/rad] at p_ref
  double damping = 0.0;    ///< [N m s/rad per m = N s/rad]
  double pressure_sensitivity = 0.0;  ///< k_p [-] of the stiffness
  double damping_pressure_sensitivity = 0.0;  ///< [-] the same law for the damper
};

/// The unilateral rim-flange springs per metre of circumference, one on each flange
/// (belt_elements.h, FlangeLaw: gap g = rho + s (b/2) beta + kappa b/6 - r_e, force
/// k' (-g) + k2' g^2 - c' g_dot while g < 0). Per node they are multiplied by the arc length
/// R 2 pi / N. They do not depend on pressure: what they model is the side wall folded and
/// squeezed between belt edge and flange, a compressed rubber-and-cord pack, not a
/// membrane held taut by the inflation pressure.
struct DistributedFlange {
  /// r_e [m]: radius at which the squeezed side wall starts to carry load (flange radius plus
  /// the compressed side-wall thickness); 0 = no flange springs, else in (0, R)
  double engage_radius = 0.0;
  double stiffness = 0.0;            ///< k' [N/m^2] >= 0
  double stiffness_quadratic = 0.0;  ///< k2' [N/m^3] >= 0, progressive term
  double damping = 0.0;              ///< c' [N s/m^2] >= 0, only while engaged
  bool enabled() const { return engage_radius > 0.0; }
};

/// A stiffness between neighbouring nodes with its pressure sensitivity.
struct BeltCoupling {
  double stiffness = 0.0;  ///< at p_ref; unit at the field that holds it
  double pressure_sensitivity = 0.0;  ///< k_p [-]
};

/// The belt's physical parameters (SI). Distributed values make the model independent of N.
struct BeltParameters {
  int node_count = 100;  ///< N [-] belt nodes, 8..400 (FTire uses 80..200)
  double radius = 0.0;   ///< R [m] > 0, radius of the node circle, inflated and unloaded
  double width = 0.0;    ///< b [m] > 0, belt width (cross-section, edges, inertia)
  /// b_p [m] in (0, 2 b]: the effective width over which the inflation pressure loads the belt
  /// ring (pressure load p b_p and pretension p b_p R); 0 = b. The pressure acts in the wheel
  /// plane, so the pretension also resists a rigid tilt of the belt by about p b_p R per radian,
  /// which in a tire the pressure following the tilted belt cancels; preprocessing lowers b_p
  /// below b where the measured out_of_plane_rotation frequency asks for less tilt stiffness
  /// than p b R (docs/ftire-preprocessing.md).
  double pressure_width = 0.0;
  double pressure_width_sensitivity = 0.0;  ///< [-] pressure law of b_p (as for stiffnesses)
  double mass = 0.0;     ///< [kg] > 0, belt mass, shared equally by the nodes
  double reference_pressure = 0.0;  ///< p_ref [Pa] > 0 gauge, where stiffnesses are as given

  DistributedRimElement radial;      ///< node-rim, along e_r (side-wall radial stiffness)
  DistributedRimElement tangential;  ///< node-rim, along e_t
  DistributedRimElement lateral;     ///< node-rim, along e_y
  DistributedRotationalElement torsion_to_rim;          ///< on beta
  DistributedRotationalElement lateral_bending_to_rim;  ///< on kappa
  DistributedFlange flange;  ///< unilateral rim-flange springs (off by default)

  BeltCoupling extension;             ///< EA [N], belt extension (plus pre-tension p b R)
  BeltCoupling in_plane_bending;      ///< EI [N m^2], bending in the wheel plane
  BeltCoupling out_of_plane_bending;  ///< EI_o [N m^2], lateral (edgewise) bending
  BeltCoupling torsion;               ///< GJ [N m^2], torsion coupling of neighbours

  /// Empty when valid; else names the field and the bound it violates.
  std::string Validate() const;
};

/// c(p) = c_ref max(0, 1 + k_p (p / p_ref - 1)): the pressure law of every stiffness.
double pressure_scaled(double reference_value, double pressure_sensitivity, double pressure,
                       double reference_pressure);

/// What the caller prescribes at an instant.
struct BeltConditions {
  double pressure = 0.0;  ///< p [Pa] gauge inflation pressure, >= 0
  RimMotion rim;          ///< motion of the rim frame (in the rim frame)
  /// [N, N m] generalized external forces on the 5 N DOF (tread, later); empty: none
  Eigen::VectorXd external_force;
};

/// The built model: constant after construction, shared by any number of states.
class BeltModel {
 public:
  /// Throws InputError (key path "belt.<field>") when parameters.Validate() fails.
  explicit BeltModel(const BeltParameters& parameters);

  const BeltParameters& parameters() const { return parameters_; }
  int node_count() const { return parameters_.node_count; }
  int dof_count() const { return kBeltDofPerNode * parameters_.node_count; }
  double radius() const { return parameters_.radius; }
  double node_angle(int i) const;                  ///< theta_i [rad]
  Eigen::Vector3d reference_position(int i) const;  ///< R e_r(theta_i) [m]
  double angle_step() const { return angle_step_; }    ///< Delta = 2 pi / N [rad]
  double arc_length() const { return arc_length_; }    ///< R Delta [m], node spacing on the arc
  double chord_length() const { return chord_length_; }  ///< l0 = 2 R sin(Delta/2) [m]
  double node_mass() const { return node_mass_; }        ///< m [kg]
  double torsion_inertia() const { return torsion_inertia_; }  ///< J_beta = m b^2/12 [kg m^2]
  double bending_inertia() const { return bending_inertia_; }  ///< J_kappa = m b^2/180 [kg m^2]
  /// The diagonal of the constant mass matrix [kg, kg m^2], 5 N entries.
  const Eigen::VectorXd& mass_diagonal() const { return mass_diagonal_; }

  /// Per-node law of a node-rim element at pressure p [Pa].
  RimElementLaw rim_law(RimDirection direction, double pressure) const;
  RimElementLaw torsion_law(double pressure) const;  ///< on beta, per node
  RimElementLaw bending_law(double pressure) const;  ///< on kappa, per node
  /// Per-node law of the flange springs (pressure independent); meaningful where
  /// parameters().flange.enabled().
  FlangeLaw flange_law() const;
  /// Belt pre-tension T(p) = p b_p R cos(Delta/2) [N]: the tension that balances the pressure
  /// load p b_p R sin(Delta) of a node of the regular N-gon (p b_p R in the continuum).
  double pretension(double pressure) const;
  /// b_p(p) [m], the effective pressure width at gauge pressure p (BeltParameters).
  double pressure_width(double pressure) const;
  double extension_stiffness(double pressure) const;    ///< k = EA / l0 [N/m] per chord
  double in_plane_bending_stiffness(double pressure) const;  ///< EI / l0 [N m/rad] per node
  double out_of_plane_bending_stiffness(double pressure) const;  ///< EI_o l0 [N m^3] per node
  double torsion_coupling_stiffness(double pressure) const;  ///< GJ l0 [N m^3] per chord

 private:
  BeltParameters parameters_;
  double angle_step_ = 0.0, arc_length_ = 0.0, chord_length_ = 0.0;
  double node_mass_ = 0.0, torsion_inertia_ = 0.0, bending_inertia_ = 0.0;
  Eigen::VectorXd mass_diagonal_;
  std::vector<Eigen::Vector3d> reference_positions_;
};

/// Node-rim elements of one node in this order: radial, tangential, lateral, torsion, bending.
inline constexpr int kRimElementsPerNode = 5;

/// The mutable state of one belt.
struct BeltState {
  double time = 0.0;              ///< t [s]
  Eigen::VectorXd position;       ///< q [m, rad], 5 N generalized positions
  Eigen::VectorXd velocity;       ///< q_dot [m/s, rad/s]
  Eigen::VectorXd acceleration;   ///< q_ddot [m/s^2, rad/s^2] (kept by the integrator)
  std::vector<RimElementState> rim;  ///< internal states, kRimElementsPerNode per node
};

/// The inflated, unloaded reference configuration at rest, internal states zero.
BeltState reference_state(const BeltModel& model);

/// Energies of an evaluation [J].
struct BeltEnergy {
  double elastic = 0.0;      ///< springs of every element (incl. Maxwell, friction, flange springs)
  double pressure = 0.0;     ///< -p b A, A the enclosed area in the wheel plane
  double centrifugal = 0.0;  ///< centrifugal potential of nodes and cross-sections
  double potential() const { return elastic + pressure + centrifugal; }
};

/// One evaluation's result.
struct BeltForces {
  /// f [N, N m]: generalized force on every DOF from all elements, pressure, rim-frame
  /// inertia (without -M q_ddot) and the external force
  Eigen::VectorXd force;
  /// [N] force the tire exerts on the rim, in the rim frame: minus the net force of the
  /// structure's elements on the belt. Only the node-rim elements and the flange springs have
  /// one (the other elements and the pressure load on the closed belt have no resultant);
  /// the belt's inertia forces and the external force are not part of it.
  Eigen::Vector3d rim_force = Eigen::Vector3d::Zero();
  /// [N m] moment about the rim centre of the same loads, in the rim frame. A generalized
  /// force f_beta on a torsion DOF is a moment f_beta e_t(theta_i) on the belt, and p x f the
  /// moment of a force f on a node at p. Contributions:
  ///  * node-rim elements (radial, tangential, lateral) and flange springs: -(p x f) and
  ///    -f_beta e_t of their loads on the node (a flange force at the belt edge s b/2 has the
  ///    lever s b/2 e_y; that part is its f_beta = F s b/2);
  ///  * torsion to the rim: -f_beta e_t;
  ///  * lateral bending to the rim (and the flange's force on kappa): none, kappa is a shape
  ///    coordinate of zero mean, self-equilibrated across the section;
  ///  * the pressure load: its couple when the belt leaves the wheel plane (it acts in the
  ///    rim's wheel plane; the enclosed air closes the loop on the rim);
  ///  * in-plane and out-of-plane bending and torsion coupling: the couple of second order in
  ///    the deformation that they exert because they measure the belt's shape in the rim
  ///    frame (projection on the wheel plane; y and beta relative to the rim);
  ///  * extension: none (a central force between two nodes).
  /// So at a static equilibrium with the rim at rest, rim_force and rim_moment are exactly the
  /// resultant and moment of the external load.
  Eigen::Vector3d rim_moment = Eigen::Vector3d::Zero();
  Eigen::SparseMatrix<double> stiffness;  ///< df/dq [N/m ...], cyclic band (when requested)
  Eigen::SparseMatrix<double> damping;    ///< df/dq_dot [N s/m ...] (when requested)
  std::vector<RimElementState> rim;       ///< internal states at the end of the step
  BeltEnergy energy;
  /// [W] >= 0, power dissipated in the structure at (q, v) over the step from `previous`:
  /// every viscous damper c d_dot^2 (node-rim, torsion and bending to the rim, engaged flange
  /// springs' c g_dot^2), every Maxwell damper c_m q_m_dot^2 and every friction slider
  /// F_f |s_dot|, with q_m_dot = (q_m - q_m,prev) / h and s_dot = (s - s_prev) / h the changes
  /// of the internal states over the step of length h = time_step (the trapezoidal Maxwell
  /// update makes c_m q_m_dot the mean Maxwell force of the step). The internal-state parts are
  /// zero for a frozen (h = 0) or relaxed (h = +infinity) evaluation.
  double dissipation_power = 0.0;
  /// assembly workspaces: the Jacobians' pattern repeats, so later calls skip the sort (and the
  /// triplet lists keep their memory: half a megabyte per call for 100 nodes)
  TripletScatter stiffness_scatter, damping_scatter;
  std::vector<Eigen::Triplet<double>> stiffness_triplets, damping_triplets;
};

/// Assembles the generalized forces at (q, v) for the step from `previous` (its positions and
/// internal states feed the Maxwell and friction updates; time_step as in rim_element_step:
/// 0 frozen, +infinity relaxed). Jacobians only when `with_jacobians`; their sparsity pattern
/// is the same at every call for a model (all entries of every element are stored, zeros
/// included: the flange springs' (x, z, beta, kappa) blocks also while they are open). The
/// rim reaction (rim_force, rim_moment) is evaluated at every call.
void evaluate_belt(const BeltModel& model, const BeltConditions& conditions,
                   const BeltState& previous, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                   double time_step, bool with_jacobians, BeltForces& out);

/// Kinetic energy v^T M v / 2 [J] of the velocities relative to the rim frame.
double belt_kinetic_energy(const BeltModel& model, const Eigen::VectorXd& v);

}  // namespace ftire
