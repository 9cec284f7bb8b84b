#pragma once
// Element kernels of the FTire belt structure (DESIGN.md section 6, docs/ftire-structure.md).
//
// Each kernel takes the local degrees of freedom of one element and returns its energy, its
// generalized forces and their analytic derivatives with respect to positions (and velocities
// where the element has rate terms). Kernels know nothing of the global numbering; the
// assembly in belt_model.h scatters them. Forces are those acting ON the nodes (f = -dE/dq).
//
// Frame: the rim-fixed, rotating frame with the C-axis orientation at zero rim rotation:
// x forward, y left along the spin axis, z up, origin at the rim centre. The reference angle
// theta of a node is measured in the wheel plane from +z towards +x, so
//   e_r(theta) = ( sin theta, 0, cos theta)   (radial, outward)
//   e_t(theta) = ( cos theta, 0, -sin theta)  (circumferential, direction of rising theta)
//   e_y        = ( 0, 1, 0)                   (lateral), and e_t x e_y = e_r.
// A positive rim spin Omega about +y turns theta upwards (forward rolling).
#include <Eigen/Core>

namespace ftire {

/// Scalar force law of one node-rim element, for one node (DESIGN.md section 6): a nonlinear
/// spring, a viscous damper, a Maxwell element (spring k_m in series with damper c_m) and a
/// spring-friction series element (spring k_f in series with a Coulomb slider F_f), all in
/// parallel on the same elongation d. The element force (positive when it resists d > 0) is
///   F = k1 d + k2 d|d| + k3 d^3 + c d_dot + k_m (d - q_m) + k_f (d - s)
/// with the internal states q_m (elongation of the Maxwell damper) and s (slip of the slider),
/// |k_f (d - s)| <= F_f. For translational elements d is a length [m] and the units are as
/// stated; for the rotational ones (torsion, lateral bending) d is an angle [rad] and every
/// "m" of the elongation reads "rad" (stiffness N m/rad, damping N m s/rad, F_f N m).
struct RimElementLaw {
  double stiffness = 0.0;            ///< k1 [N/m]
  double stiffness_quadratic = 0.0;  ///< k2 [N/m^2]
  double stiffness_cubic = 0.0;      ///< k3 [N/m^3]
  double damping = 0.0;              ///< c [N s/m]
  double maxwell_stiffness = 0.0;    ///< k_m [N/m]; 0 disables the Maxwell element
  double maxwell_damping = 0.0;      ///< c_m [N s/m], > 0 where k_m > 0
  double friction_stiffness = 0.0;   ///< k_f [N/m]; 0 disables the friction element
  double friction_force = 0.0;       ///< F_f [N] >= 0, slip limit of the friction element
};

/// Internal states of one node-rim element.
struct RimElementState {
  double maxwell = 0.0;  ///< q_m [m] elongation of the Maxwell damper
  double slip = 0.0;     ///< s [m] slip of the friction slider
  bool operator==(const RimElementState&) const = default;
};

/// One evaluation of a RimElementLaw over a time step.
struct RimElementStep {
  double force = 0.0;         ///< F [N] at the end of the step
  double dforce_dd = 0.0;     ///< dF/dd [N/m], consistent with the internal-state update
  double dforce_drate = 0.0;  ///< dF/dd_dot [N s/m]
  /// [J] elastic energy stored at the end of the step: nonlinear spring, Maxwell spring,
  /// friction spring (the damper and slider store none)
  double energy = 0.0;
  RimElementState state;  ///< internal states at the end of the step
};

/// The element law over a step from elongation d_prev (internal states `previous`) to d.
/// time_step selects the internal-state update:
///  * h > 0 finite: Maxwell by the trapezoidal rule, with a = h k_m / c_m,
///      q_m = (q_m,prev (1 - a/2) + a (d_prev + d)/2) / (1 + a/2),  dF_m/dd = k_m / (1 + a/2);
///  * h = 0: instantaneous response, q_m frozen (dF_m/dd = k_m);
///  * h = +infinity: relaxed, q_m = d (no Maxwell force, as in a static analysis).
/// The friction element is rate independent (backward-Euler return mapping at any h): trial
/// F_t = k_f (d - s_prev); if |F_t| <= F_f it sticks (s = s_prev, dF/dd = k_f), otherwise it
/// slips to F = F_f sign(F_t), s = d - F / k_f, dF/dd = 0.
RimElementStep rim_element_step(const RimElementLaw& law, const RimElementState& previous,
                                double d_prev, double d, double d_rate, double time_step);

/// Which elongation a node-rim element measures.
enum class RimDirection {
  kRadial,      ///< d = sqrt(x^2 + z^2) - R: distance from the spin axis minus the reference
  kTangential,  ///< d = R wrap(atan2(x, z) - theta): arc of the node's polar angle change
  kLateral,     ///< d = y
};

/// An elongation d(p) of a node position p [m] with its derivatives.
struct RimMeasure {
  double value = 0.0;                                  ///< d [m]
  Eigen::Vector3d gradient = Eigen::Vector3d::Zero();  ///< g = dd/dp [-]
  Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();   ///< H = d2d/dp2 [1/m]
};

/// d, g, H of the measure `direction` for a node of reference angle theta [rad] and reference
/// radius R [m]. Radial and tangential measures need the node off the spin axis (x, z) != 0.
RimMeasure rim_measure(RimDirection direction, const Eigen::Vector3d& p, double theta,
                       double radius);

/// A node-rim element acting on a node translation.
struct NodeRimResult {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();       ///< f = -F g [N] on the node
  Eigen::Matrix3d dforce_dp = Eigen::Matrix3d::Zero();   ///< df/dp [N/m]
  Eigen::Matrix3d dforce_dv = Eigen::Matrix3d::Zero();   ///< df/dv [N s/m]
  RimElementStep scalar;                                 ///< the scalar law's result
};

/// The node-rim element `law` along `direction`, for the step from p_prev (internal states
/// `previous`) to p with velocity v [m/s]. With d = d(p), d_dot = g . v:
///   f = -F g,  df/dp = -g (F_d g + F_r H v)^T - F H,  df/dv = -F_r g g^T,
/// F_d = dF/dd, F_r = dF/dd_dot.
NodeRimResult node_rim_element(const RimElementLaw& law, RimDirection direction, double theta,
                               double radius, const RimElementState& previous,
                               const Eigen::Vector3d& p_prev, const Eigen::Vector3d& p,
                               const Eigen::Vector3d& v, double time_step);

/// Unilateral rim-flange spring of one node on one flange (DESIGN.md section 6): when the belt
/// is pushed onto the rim (pot-hole, kerb, misuse), the side wall folds between the belt edge
/// and the rim flange and, squeezed, carries a stiff and progressive load. Side s = +1 is the
/// left (+y) flange, s = -1 the right one. For small cross-section rotations (belt_model.h's
/// DOF: beta > 0 lifts the +y edge, w(+-b/2) = kappa b/6) the belt edge at eta = s b/2 is at
/// the radius
///   r_s = rho + s (b/2) beta + kappa b/6,   rho = sqrt(x^2 + z^2),
/// and the gap to the flange is g = r_s - r_e, r_e the radius at which the folded side wall
/// starts to carry load. With g_dot = dg/du . u_dot, the force pushing the edge outwards is
///   F = k (-g) + k2 g^2 - c g_dot   while g < 0, clipped at F >= 0 (the flange cannot pull),
///   F = 0                           for g >= 0,
/// and the spring energy E = k g^2/2 - k2 g^3/3 for g < 0 (the damper stores none).
/// Smoothness at g = 0: the force is continuous, its slope jumps from 0 to k (C1 only when
/// k = 0, a purely quadratic law); a damper c > 0 makes the force jump by c |g_dot| at impact.
struct FlangeLaw {
  double engage_radius = 0.0;        ///< r_e [m] > 0
  double stiffness = 0.0;            ///< k [N/m] >= 0
  double stiffness_quadratic = 0.0;  ///< k2 [N/m^2] >= 0 (progressive)
  double damping = 0.0;              ///< c [N s/m] >= 0, only while engaged
};

/// A flange spring on the local coordinates u = (x, z, beta, kappa) of one node
/// [m, m, rad, rad]; the node's y does not enter (the gap is radial).
struct FlangeResult {
  double gap = 0.0;     ///< g [m], engaged when < 0
  double force = 0.0;   ///< F [N] >= 0 between belt edge and flange
  double energy = 0.0;  ///< E [J] of the spring
  Eigen::Vector4d gradient = Eigen::Vector4d::Zero();  ///< dg/du = (x/rho, z/rho, s b/2, b/6)
  Eigen::Vector4d force_u = Eigen::Vector4d::Zero();   ///< f = F dg/du [N, N, N m, N m] on u
  Eigen::Matrix4d dforce_du = Eigen::Matrix4d::Zero();  ///< df/du
  Eigen::Matrix4d dforce_dv = Eigen::Matrix4d::Zero();  ///< df/du_dot
};

/// The flange spring `law` on side s = +-1 of a belt of width b [m] at u with rate u_dot.
/// With G = dg/du, H = d2g/du2 (the rho Hessian (I - n n^T)/rho in (x, z), n = (x, z)/rho) and,
/// while engaged and not clipped, F_g = dF/dg = -k + 2 k2 g:
///   f = F G,  df/du = G (F_g G - c H u_dot)^T + F H,  df/du_dot = -c G G^T;
/// disengaged or clipped, f = 0 and both derivatives are zero.
FlangeResult flange_spring(const FlangeLaw& law, double side, double width,
                           const Eigen::Vector4d& u, const Eigen::Vector4d& u_dot);

/// A two-node element on positions (p_i, p_j).
struct PairResult {
  double energy = 0.0;                                                ///< [J]
  Eigen::Matrix<double, 6, 1> force = Eigen::Matrix<double, 6, 1>::Zero();  ///< [N] on (i, j)
  Eigen::Matrix<double, 6, 6> jacobian = Eigen::Matrix<double, 6, 6>::Zero();  ///< df/dp [N/m]
};

/// Belt extension between neighbours i and j: a pre-tensioned spring on the chord length
/// l = |p_j - p_i|, tension F = T0 + k (l - l0) [N], energy E = T0 (l - l0) + k (l - l0)^2 / 2.
/// With e = (p_j - p_i) / l: f_i = F e, f_j = -F e, and the tangent block
///   K_l = k e e^T + (F / l) (I - e e^T),  df_i/dp_i = df_j/dp_j = -K_l,  df_i/dp_j = K_l.
PairResult belt_extension(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j,
                          double pretension, double stiffness, double rest_length);

/// Inflation pressure on the belt segment between neighbours i and j (width b, gauge pressure
/// p): the potential E = -p b A of the triangle (rim centre, p_i, p_j) projected on the wheel
/// plane, A = (z_i x_j - x_i z_j) / 2 (positive for theta_j > theta_i). f = p b dA/dp, a
/// follower load normal to the chord of total p b |chord| (its y parts vanish); the tangent
/// p b d2A/dp2 is constant. Summed round the closed belt, E is -p b times the enclosed area.
PairResult pressure_segment(const Eigen::Vector3d& p_i, const Eigen::Vector3d& p_j,
                            double pressure_times_width);

/// A three-node element on positions (p_0, p_1, p_2).
struct TripleResult {
  double energy = 0.0;                                                    ///< [J]
  Eigen::Matrix<double, 9, 1> force = Eigen::Matrix<double, 9, 1>::Zero();   ///< [N]
  Eigen::Matrix<double, 9, 9> jacobian = Eigen::Matrix<double, 9, 9>::Zero();  ///< [N/m]
};

/// In-plane bending at node 1 between its neighbours 0 and 2: psi is the turning angle from
/// chord a = p_1 - p_0 to chord c = p_2 - p_1 projected on the wheel plane,
///   psi = wrap(phi(c) - phi(a)),  phi(w) = atan2(w_x, w_z),
/// and E = k (psi - psi0)^2 / 2 with k = EI / l0 [N m/rad] (discrete curvature (psi - psi0)/l0
/// over the length l0). Invariant under in-plane rigid motions (translations, rotations about
/// y) and lateral translations.
TripleResult in_plane_bending(const Eigen::Vector3d& p_0, const Eigen::Vector3d& p_1,
                              const Eigen::Vector3d& p_2, double stiffness, double rest_angle);

/// A spring on a linear measure m = a^T u of n local coordinates: E = k m^2 / 2,
/// f = -k m a, df/du = -k a a^T. Used where the strain is linear in the coordinates.
template <int n>
struct LinearSpringResult {
  double energy = 0.0;
  Eigen::Matrix<double, n, 1> force = Eigen::Matrix<double, n, 1>::Zero();
  Eigen::Matrix<double, n, n> jacobian = Eigen::Matrix<double, n, n>::Zero();
};
template <int n>
LinearSpringResult<n> linear_measure_spring(const Eigen::Matrix<double, n, 1>& a,
                                            const Eigen::Matrix<double, n, 1>& u, double k) {
  LinearSpringResult<n> r;
  const double m = a.dot(u);
  r.energy = 0.5 * k * m * m;
  r.force = -k * m * a;
  r.jacobian = -k * a * a.transpose();
  return r;
}

/// The measure vector of out-of-plane bending at node 1, on (y_0, y_1, y_2, beta_1):
///   chi = (y_0 - 2 y_1 + y_2) / l0^2 - beta_1 / R      [1/m]
/// (lateral curvature less the part a torsion beta = -y / R of a rigid tilt brings; zero for
/// every rigid tilt of the discrete ring, exactly, and for lateral translation). Energy
/// E = EI_o l0 chi^2 / 2.
Eigen::Vector4d out_of_plane_bending_measure(double chord_length, double radius);

/// The measure vector of torsion coupling between nodes i and j, on (beta_i, beta_j, y_i, y_j):
///   tau = ((beta_j - beta_i) + (y_j - y_i) / R) / l0      [1/m]
/// (rate of twist relative to a rigid tilt, exactly zero for one). Energy E = GJ l0 tau^2 / 2.
Eigen::Vector4d torsion_coupling_measure(double chord_length, double radius);

/// The motion of the rim frame, expressed in the rim frame.
struct RimMotion {
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< a_0 [m/s^2] of the rim centre
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      ///< omega [rad/s]
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< omega_dot [rad/s^2]
};

/// Inertia forces of a node of mass m in the moving rim frame (d'Alembert):
///   f = -m (a_0 + omega_dot x p + omega x (omega x p) + 2 omega x v)
///   df/dp = -m ([omega_dot]x + [omega]x [omega]x),  df/dv = -2 m [omega]x  (gyroscopic)
/// and the centrifugal potential V_c = -m |omega x p|^2 / 2 (its force is the omega x omega
/// term; with constant omega and a_0 = 0 the Jacobi integral T + V + V_c is conserved).
struct NodeInertiaResult {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();      ///< [N]
  Eigen::Matrix3d dforce_dp = Eigen::Matrix3d::Zero();  ///< [N/m]
  Eigen::Matrix3d dforce_dv = Eigen::Matrix3d::Zero();  ///< [N s/m]
  double centrifugal_potential = 0.0;                   ///< V_c [J]
};
NodeInertiaResult node_inertia(double mass, const RimMotion& rim, const Eigen::Vector3d& p,
                               const Eigen::Vector3d& v);

/// Centrifugal generalized force on a cross-section coordinate spinning at Omega about y.
struct SectionInertiaResult {
  double force = 0.0;                  ///< [N m]
  double dforce_dq = 0.0;              ///< [N m/rad]
  double centrifugal_potential = 0.0;  ///< [J]
};
/// Torsion beta of a strip of inertia J = m b^2 / 12 about e_t: tilting it brings its edges
/// to radius offsets +-eta sin(beta), so V_c = -J Omega^2 sin^2(beta) / 2 and
/// f = J Omega^2 sin(beta) cos(beta).
SectionInertiaResult torsion_inertia(double inertia, double omega_y, double beta);
/// Lateral bending kappa, shape w(eta) = kappa b ((eta/b)^2 - 1/12) (zero mean, edge slope
/// kappa), inertia J = m b^2 / 180: V_c = -J Omega^2 kappa^2 / 2, f = J Omega^2 kappa.
SectionInertiaResult bending_inertia(double inertia, double omega_y, double kappa);

}  // namespace ftire
