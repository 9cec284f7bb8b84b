#pragma once
// Element kernels of the FETire shell (DESIGN.md section 5): the membrane triangle and the
// assumed-strain membrane quad, the discrete bending cross and line, and the twist quad. Each kernel is built once from its
// reference geometry and material (checked there, stored in the kernel) and then evaluated at
// current node positions; it knows nothing of the mesh or of assembly.
//
// Conventions shared by every kernel here:
//  * SI units: positions [m], energy [J], gradient = internal nodal force +dW/dx [N], Hessian =
//    tangent stiffness d2W/dx2 [N/m]. DOF vectors are node-major, [x_0, y_0, z_0, x_1, ...].
//  * the mesh is a structured grid on the carcass reference surface, node (i, j) with i
//    circumferential (periodic) and j meridional from bead to bead. Material axis 1 =
//    circumferential, 2 = meridional; laminate matrices A [N/m] and D [N m] are 3x3 in Voigt
//    order [11, 22, 12] with engineering shear gamma12 = 2 eps12 and twist 2 kappa12
//    (fetire/laminate.h).
//  * every normal is oriented as e1 x e2 (increasing i) x (increasing j). laminate.h takes
//    e1 x e2 = outward, so the mesh builder must number j such that this points out of the
//    tire; the kernels then use the outward normal. Only the membrane depends on this
//    handedness (through the signs of A16, A26); the bending energies are even in n.
//  * curvature sign: kappa = n . x'' (positive when the surface bends towards its outward
//    normal). The laminate's kappa (eps(z) = eps0 + z kappa, z outward) is its negative. The
//    bending energies are even in kappa, so the sign matters only once B is carried.
//  * the coupling matrix B is neglected (it carries ply-steer and conicity, which come with the
//    imperfection work), and so are D16 and D26: the cross carries D11, D12, D22, the twist quad
//    D66. The laminate report shows B, D16, D26 so that what is dropped is visible.
//  * a degenerate current state (zero-area triangle, coincident normal-defining nodes) gives
//    non-finite results; the solver's NaN counters are meant to catch that.
#include <array>

#include <Eigen/Core>

namespace fetire {

/// Constant-strain membrane triangle, total Lagrangian with Green-Lagrange strain and the
/// laminate membrane matrix A (an exact realization of A: any uniform strain state stores
/// 0.5 eps^T A eps per reference area).
///
/// With g_a the shape-function gradients in the reference material frame (e1, e2):
///   F = sum_a x_a g_a^T (3x2),  E = (F^T F - I) / 2,  eps = [E11, E22, 2 E12],  N = A eps,
///   W = w A0 eps^T A eps / 2,   dW/dx_a = w A0 F S g_a,  S = [[N11, N12], [N12, N22]],
///   d2W/dx_a dx_b = w A0 (B_a^T A B_b + (g_a^T S g_b) I3),
///   B_a rows: g_a1 F1^T, g_a2 F2^T, g_a1 F2^T + g_a2 F1^T (F1, F2 the columns of F),
/// with A0 the reference area and w the integration weight (1/2 for the both-diagonal split).
class MembraneTriangle {
 public:
  static constexpr int kNodes = 3;
  static constexpr int kDofs = 3 * kNodes;
  using Positions = Eigen::Matrix<double, kDofs, 1>;  ///< [x_0; x_1; x_2] [m]
  using Gradient = Eigen::Matrix<double, kDofs, 1>;
  using Hessian = Eigen::Matrix<double, kDofs, kDofs>;

  struct Result {
    double energy = 0.0;        ///< W [J]
    Gradient gradient;          ///< internal force dW/dx [N]
    Hessian hessian;            ///< tangent d2W/dx2 [N/m]; zero unless requested
    Eigen::Vector3d strain;     ///< eps = [E11, E22, 2 E12], material axes [-]
    Eigen::Vector3d resultant;  ///< N = A eps (2nd Piola-Kirchhoff, per reference width) [N/m]
  };

  /// x_ref: reference node positions [m], numbered counter-clockwise about the outward normal
  /// (n = (X1 - X0) x (X2 - X0) / |...|). axis1_direction: any vector [-] along material axis 1;
  /// it is projected onto the triangle plane and normalized (e1), and e2 = n x e1.
  /// a: membrane stiffness [N/m] (symmetric). weight: integration weight w [-], > 0.
  /// Throws ftire::InputError for a degenerate triangle, an axis1_direction (nearly) normal
  /// to the triangle, a non-symmetric or non-finite a, or a non-positive weight.
  MembraneTriangle(const Positions& x_ref, const Eigen::Vector3d& axis1_direction,
                   const Eigen::Matrix3d& a, double weight = 1.0);

  /// Energy, force and (if want_hessian) tangent at current positions x [m].
  Result evaluate(const Positions& x, bool want_hessian) const;

  /// The material part w A0 sum B_a^T C B_b of the tangent at x [m] with any 3x3 symmetric
  /// matrix c [N/m] in place of A: with c = A_loss (Laminate::a_loss) it is the element's
  /// dissipative stiffness sum eta K for the modal strain energy method (the geometric part
  /// dissipates nothing, so it is left out). Unit: [N/m].
  Hessian material_stiffness(const Positions& x, const Eigen::Matrix3d& c) const;

  double area_m2() const { return area_; }   ///< reference area A0 [m^2] (without the weight)
  double weight() const { return weight_; }  ///< integration weight w [-]
  const Eigen::Matrix3d& stiffness() const { return a_; }  ///< A [N/m]
  /// Shape-function gradients g_a [1/m] in the material frame, column a for node a.
  const Eigen::Matrix<double, 2, 3>& shape_gradients() const { return g_; }
  const Eigen::Vector3d& axis1() const { return e1_; }  ///< reference e1 [-]
  const Eigen::Vector3d& axis2() const { return e2_; }  ///< reference e2 = n x e1 [-]
  const Eigen::Vector3d& normal() const { return n_; }  ///< reference unit normal [-]

 private:
  Eigen::Matrix<double, 2, 3> g_;
  Eigen::Matrix3d a_;
  Eigen::Vector3d e1_, e2_, n_;
  double area_ = 0.0;
  double weight_ = 1.0;
};

/// Corners of a grid quad as numbered by membrane_quad_triangles and TwistQuad:
/// 0 = node (i, j), 1 = (i+1, j), 2 = (i, j+1), 3 = (i+1, j+1).
/// kMembraneQuadCorners[t] lists the quad corners of triangle t: triangles 0, 1 split the quad
/// along the diagonal 0-3, triangles 2, 3 along 1-2, each counter-clockwise in (i, j).
inline constexpr std::array<std::array<int, 3>, 4> kMembraneQuadCorners = {
    {{0, 1, 3}, {0, 3, 2}, {0, 1, 2}, {1, 3, 2}}};

/// The four half-weight triangles of a grid quad split along both diagonals, so that neither
/// diagonal is preferred (a single split makes the in-plane shear response depend on which one
/// was drawn). x_ref: corners [m] in the order of kMembraneQuadCorners (12 values);
/// axis1_direction and a as for MembraneTriangle. Triangle t uses the corners
/// kMembraneQuadCorners[t]; the assembler scatters its 9 DOFs to those corners' nodes.
std::array<MembraneTriangle, 4> membrane_quad_triangles(const Eigen::Matrix<double, 12, 1>& x_ref,
                                                        const Eigen::Vector3d& axis1_direction,
                                                        const Eigen::Matrix3d& a);

/// Assumed-strain membrane quad on one grid quad, total Lagrangian with Green-Lagrange strain
/// and the laminate membrane matrix A: the locking-free alternative to membrane_quad_triangles.
///
/// Why: with stiff meridional cords (A22 / A66 ~ 1e3 in a carcass ply) the constant-strain
/// triangles lock in in-plane shear. A grid quad of the tire is a trapezoid (the meridional
/// edges converge towards the spin axis); interpolated linearly on its triangles, a rotation of
/// each ring about the axis (torsion, the in-plane rotation mode) puts a spurious strain along
/// the cords of order gamma * dtheta, which the cord stiffness multiplies (an annulus in torsion
/// at 72 x 8: +190 % torsional stiffness).
///
/// Kinematics. Natural coordinates (xi, eta) in [-1, 1]^2, corners 0 = (-1, -1), 1 = (1, -1),
/// 2 = (-1, 1), 3 = (1, 1) (kMembraneQuadCorners numbering: xi along i, eta along j), bilinear
/// x(xi, eta). With the node combinations
///   u1 = (-x0 + x1 - x2 + x3) / 4,  u2 = (-x0 - x1 + x2 + x3) / 4,  u3 = (x0 - x1 - x2 + x3) / 4
/// (capitals U1, U2, U3 at the reference) the covariant base vectors are x_,xi = u1 + eta u3
/// and x_,eta = u2 + xi u3, and the covariant strains used are
///   E_xixi   = (|u1 + eta u3|^2 - |U1 + eta U3|^2) / 2                 (depends on eta only)
///   E_etaeta = (|u2 + xi u3|^2 - |U2 + xi U3|^2) / 2                   (depends on xi only)
///   2 E_xieta = (u1 + eta h) . (u2 + xi h) - (U1 + eta H) . (U2 + xi H),  h = alpha u1 + beta u2
/// where H = alpha U1 + beta U2 is the part of U3 in the plane of U1, U2 (least squares; H = U3
/// for a plane quad). The normal strains are those of the bilinear displacement field: each is
/// the stretch of the straight line between equal-parameter points of two opposite edges
/// (E_etaeta at xi: the line from the point xi on edge 0-1 to the point xi on edge 2-3), so it
/// depends only on the other coordinate; on a parallelogram (U3 = 0) its linear part is the
/// edge-midpoint tying of the classical assumed-natural-strain quad. The shear is assumed: the
/// hourglass vector u3 is replaced by h, which is u3 for every linear (uniform-gradient) field
/// (u3 = F U3 = F H) but is zero for the two hourglass modes, so the parasitic shear of the
/// bilinear quad in in-plane bending is gone (on a parallelogram, alpha = beta = 0: the
/// centre shear of the classical ANS quad). Five strain parameters (two per normal strain, one
/// shear) against 8 - 3 in-plane degrees of freedom: no spurious zero-energy (hourglass) mode.
///
/// Polar reading of the natural strains. On the tire a grid quad is the chord quad of an
/// annular sector: the chord (X_,xi) and the meridional line through a Gauss point (X_,eta, a
/// ray of the sector) are material lines, the hoop and the cords, orthogonal on the tire but
/// at an angle omega_p = 90 deg -+ dw in the quad, only because the chord is straight
/// (dw = (pi / n_circ) / sqrt 3 at the Gauss points). The natural strains are therefore read
/// as strains of those two lines, with the angle frozen at the centre's omega_0:
///   E_xixi / |X_,xi|^2 is the strain along the chord, E_etaeta / |X_,eta|^2 along the line;
///   the shear is the change of the angle between them, d(P . Q) = d(|P||Q|) cos(omega_p)
///   - |P||Q| sin(omega_p) d(omega), re-expressed at omega_0:
///     k2* = b k2 + |P||Q| (cos omega_0 - b cos omega_p) (k0 / |P|^2 + k1 / |Q|^2),
///     b = sin omega_0 / sin omega_p, (k0, k1, k2) = (E_xixi, E_etaeta, 2 E_xieta),
///   and [E_xixi, E_etaeta, k2*] is transformed to the material axes (e1, e2) exactly as at the
///   centre, with the point's lengths |X_,xi|, |X_,eta|: c_ia = e_i . G*^a, G*_xi =
///   |X_,xi| unit(U1), G*_eta = |X_,eta| unit(U2), e1 = cos(psi) m1 + sin(psi) m2, e2 = n x e1,
///   m2 = unit(U2), m1 = m2 x n at the centre, psi the angle axis1_direction makes with m1;
///     T = [[c11^2, c12^2, c11 c12], [c21^2, c22^2, c21 c22],
///          [2 c11 c21, 2 c12 c22, c11 c22 + c12 c21]] * P,   P = I but row 3 = (b-terms above).
/// Why: the exact tensor transform at each Gauss point (axes turning with the meridional line)
/// reads a torsion of the rings (a pure shear gamma) as a hoop strain of 2 sin(dw) gamma / 2,
/// and a ring translation along the rays (a pure hoop strain) as a shear. With the hoop 1000
/// times stiffer than the shear (the bead core, the steel belts) that locked: a bead-core
/// annulus in torsion came out +82 % stiff at 72 x 8, and the default tire's n >= 1 modes
/// converged around the circumference only from 2-5 % above (docs/fetire-model.md). With
/// psi = 0 (axis 1 the hoop, as on the tire) torsion puts neither hoop nor cord strain.
/// Per Gauss point eps = [E11, E22, 2 E12] = T [E_xixi, E_etaeta, 2 E_xieta].
/// Energy W = sum_p w_p eps_p^T A eps_p / 2 over the 2 x 2 Gauss points, w_p = |X_,xi x X_,eta|
/// at p (Gauss weights 1), N_p = A eps_p. Every natural strain is a quadratic form of the node
/// positions (k = sum_ab M_ab x_a . x_b / 2 - const), so with B_p = d eps_p / dx:
///   dW/dx = sum_p w_p B_p^T N_p,   d2W/dx2 = sum_p w_p (B_p^T A B_p + (sum_k s_pk M_k) x I3),
/// s_p = T_p^T N_p (the natural-component stress resultants).
///
/// What holds (tests/test_membrane_quad.cpp):
///  * parallelogram (omega_p = omega_0): every uniform deformation gradient gives the exact
///    uniform Green-Lagrange tensor at every Gauss point and any uniform strain stores exactly
///    area eps^T A eps / 2 for any A (A12 != A66, A16, A26 != 0) and any axis1 (patch test).
///  * sector quad (the tire's grid quads): the polar states exactly: a uniform expansion, a
///    torsion of the rings (no hoop or cord strain), a translation along the rays (no cord
///    strain; the assumed shear leaves a shear odd in xi, zero on average).
///  * trapezoid or general convex plane quad: a uniform (Cartesian) strain is reproduced to
///    about 2 sin|omega_p - omega_0| |eps| at each point, which vanishes under refinement of a
///    smooth mesh; the reference area is exact. axis1(p), axis2(p), normal(p) report the
///    point's own frame (m2 along X_,eta there).
///  * warped (non-plane) reference quad: rigid-body invariance, zero reference strain and exact
///    derivatives hold; an in-plane uniform map is reproduced up to a relative strain error of
///    second order in the warp (about 4 (delta / L)^2 for corners +-delta off the plane of a
///    quad of size L), which vanishes as the mesh is refined on a smooth surface. The tire
///    mesh's quads are plane (two parallel circumferential chords), so this does not arise
///    there.
/// A12 != A66 is carried exactly (no Cauchy relation), as with the triangles.
class MembraneQuad {
 public:
  static constexpr int kNodes = 4;
  static constexpr int kDofs = 3 * kNodes;
  static constexpr int kGaussPoints = 4;
  using Positions = Eigen::Matrix<double, kDofs, 1>;  ///< [x_0; x_1; x_2; x_3] [m]
  using Gradient = Eigen::Matrix<double, kDofs, 1>;
  using Hessian = Eigen::Matrix<double, kDofs, kDofs>;

  struct Result {
    double energy = 0.0;  ///< W [J]
    Gradient gradient;    ///< internal force dW/dx [N]
    Hessian hessian;      ///< tangent d2W/dx2 [N/m]; zero unless requested
    /// eps_p = [E11, E22, 2 E12] at Gauss point p, material axes of that point [-]
    std::array<Eigen::Vector3d, kGaussPoints> strain;
    /// N_p = A eps_p (2nd Piola-Kirchhoff, per reference width) [N/m]
    std::array<Eigen::Vector3d, kGaussPoints> resultant;
  };

  /// x_ref: reference corners [m] in the kMembraneQuadCorners order (0 = (i, j), 1 = (i+1, j),
  /// 2 = (i, j+1), 3 = (i+1, j+1)), so that n = (X1 - X0 + X3 - X2) x (X2 - X0 + X3 - X1)
  /// is the outward normal. axis1_direction: any vector [-] along material axis 1 at the quad
  /// centre (projected onto the centre tangent plane; see above for how the axes follow the
  /// element). a: membrane stiffness [N/m] (symmetric).
  /// Throws ftire::InputError for a non-finite input, a non-symmetric a, a degenerate or
  /// non-convex quad (the Jacobian must be positive at every corner), or an axis1_direction
  /// (nearly) normal to the quad.
  MembraneQuad(const Positions& x_ref, const Eigen::Vector3d& axis1_direction, const Eigen::Matrix3d& a);

  /// Energy, force and (if want_hessian) tangent at current positions x [m].
  Result evaluate(const Positions& x, bool want_hessian) const;

  /// The material part sum_p w_p B_p^T C B_p of the tangent at x [m] with any 3x3 symmetric
  /// matrix c [N/m] in place of A (c = Laminate::a_loss gives the element's dissipative
  /// stiffness for the modal strain energy method). Unit: [N/m].
  Hessian material_stiffness(const Positions& x, const Eigen::Matrix3d& c) const;

  double area_m2() const { return area_; }                 ///< reference area sum_p w_p [m^2]
  const Eigen::Matrix3d& stiffness() const { return a_; }  ///< A [N/m]
  /// Natural coordinates (xi, eta) of Gauss point p (+-1/sqrt(3)) [-].
  static Eigen::Vector2d gauss_point(int p);
  double gauss_weight(int p) const { return w_[static_cast<size_t>(p)]; }  ///< w_p [m^2]
  /// Material axis 1 / 2 and unit normal at Gauss point p (reference) [-].
  const Eigen::Vector3d& axis1(int p) const { return e1_[static_cast<size_t>(p)]; }
  const Eigen::Vector3d& axis2(int p) const { return e2_[static_cast<size_t>(p)]; }
  const Eigen::Vector3d& normal(int p) const { return n_[static_cast<size_t>(p)]; }

 private:
  // one Gauss point: node coefficients of the vectors V = sum_a v_a x_a etc. whose squared
  // lengths or product give the natural strains, E_xixi = (|V|^2 - ref_0) / 2,
  // E_etaeta = (|T|^2 - ref_1) / 2, 2 E_xieta = P . Q - ref_2 (ref: the same at x_ref), and T
  struct Point {
    Eigen::Vector4d v, t, p, q;
    Eigen::Vector3d ref;
    Eigen::Matrix3d tmat;
  };
  std::array<Point, kGaussPoints> pts_;
  std::array<double, kGaussPoints> w_{};
  std::array<Eigen::Vector3d, kGaussPoints> e1_, e2_, n_;
  Eigen::Matrix3d a_;
  double area_ = 0.0;
};

/// Discrete bending element of five nodes: a centre b with its west / east neighbours on the
/// circumferential line and its south / north neighbours on the meridional line. Nodes, in
/// this order: b = (i, j), W = (i-1, j), E = (i+1, j), S = (i, j-1), N = (i, j+1).
///
///   k_circ = 2 [(x_E - x_b) / L_E - (x_b - x_W) / L_W] / (L_E + L_W)   (k_mer alike, S / N)
///   m = (x_E - x_W) x (x_N - x_S),  n = m / |m|  (e1 x e2, outward; see the file comment)
///   kappa11 = n . k_circ - kappa11_0,   kappa22 = n . k_mer - kappa22_0
///   W = A_b (D11 kappa11^2 + 2 D12 kappa11 kappa22 + D22 kappa22^2) / 2
/// with reference lengths L = |X_E - X_b| etc., kappa_0 the same expressions at the reference
/// (so the reference state and its rigid motions store nothing) and A_b the tributary area.
///
/// At the grid boundary (the bead rows j = 0 and j = n_mer - 1 have no south / north) the
/// assembler should place a cross at every node with 1 <= j <= n_mer - 2 (i periodic, so every
/// such node has W and E) and give each cross the reference area it represents, the boundary
/// half-cells included in the crosses of rows 1 and n_mer - 2. The bead rows are attached to
/// the rigid rim, so their circumferential bending stores nothing; if a bead row is ever left
/// free, cover it with a BendingLine along the row with a one-sided normal pair (b, N) or
/// (S, b). Meridional clamping by the rim (a rotation condition) is left to the rim
/// attachment.
class BendingCross {
 public:
  static constexpr int kNodes = 5;
  static constexpr int kDofs = 3 * kNodes;
  using Positions = Eigen::Matrix<double, kDofs, 1>;  ///< [x_b; x_W; x_E; x_S; x_N] [m]
  using Gradient = Eigen::Matrix<double, kDofs, 1>;
  using Hessian = Eigen::Matrix<double, kDofs, kDofs>;

  struct Result {
    double energy = 0.0;        ///< W [J]
    Gradient gradient;          ///< internal force dW/dx [N]
    Hessian hessian;            ///< tangent d2W/dx2 [N/m]; zero unless requested
    Eigen::Vector2d curvature;  ///< [kappa11, kappa22], change from the reference [1/m]
    Eigen::Vector2d moment;     ///< [M11, M22] = [[D11, D12], [D12, D22]] kappa [N]
    Eigen::Vector3d normal;     ///< current unit normal n at b [-]
  };

  /// x_ref: reference positions [m] in the node order above. d: bending stiffness [N m]
  /// (Voigt 3x3; D11, D12, D22 are used, D66 belongs to TwistQuad, D16 / D26 are not carried).
  /// tributary_area_m2: A_b [m^2], > 0. Throws ftire::InputError for coincident reference
  /// nodes, a degenerate reference normal, a non-finite d or a non-positive area.
  BendingCross(const Positions& x_ref, const Eigen::Matrix3d& d, double tributary_area_m2);

  /// Energy, force and (if want_hessian) tangent at current positions x [m].
  Result evaluate(const Positions& x, bool want_hessian) const;

  /// A_b J^T C J: the tangent's curvature-Jacobian part with the 2x2 [[C11, C12], [C12, C22]]
  /// of a 3x3 c [N m] in place of D (c = Laminate::d_loss gives the dissipative stiffness
  /// sum eta K). Unit: [N/m].
  Hessian material_stiffness(const Positions& x, const Eigen::Matrix3d& c) const;

  double tributary_area_m2() const { return area_; }                      ///< A_b [m^2]
  const Eigen::Vector2d& reference_curvature() const { return kappa0_; }  ///< kappa_0 [1/m]

 private:
  Eigen::Matrix<double, kNodes, 1> w_circ_, w_mer_;  // k = sum_a w_a x_a [1/m^2]
  Eigen::Vector2d kappa0_;
  Eigen::Matrix2d d_;
  double area_ = 0.0;
};

/// Discrete bending along one grid line only (D11 on a circumferential line, D22 on a
/// meridional one), for boundary rows or wherever a full cross does not fit. Five slots: the
/// line prev, centre, next (slots 0, 1, 2) and a normal pair minus, plus (slots 3, 4):
///   k = 2 [(x_2 - x_1) / L_21 - (x_1 - x_0) / L_10] / (L_10 + L_21)
///   m = (x_2 - x_0) x (x_4 - x_3),  n = m / |m|,  kappa = n . k - kappa_0,
///   W = A_b D kappa^2 / 2.
/// The normal pair may share a node with the line (e.g. slot 3 = the centre for a one-sided
/// normal at a bead row): the assembler adds each slot's rows and columns to its node, which is
/// the exact derivative with respect to the shared node. The energy is even in n, so the order
/// of the pair does not matter.
class BendingLine {
 public:
  static constexpr int kNodes = 5;
  static constexpr int kDofs = 3 * kNodes;
  using Positions = Eigen::Matrix<double, kDofs, 1>;  ///< [x_0; ...; x_4] [m], slots as above
  using Gradient = Eigen::Matrix<double, kDofs, 1>;
  using Hessian = Eigen::Matrix<double, kDofs, kDofs>;

  struct Result {
    double energy = 0.0;     ///< W [J]
    Gradient gradient;       ///< internal force dW/dx [N]
    Hessian hessian;         ///< tangent d2W/dx2 [N/m]; zero unless requested
    double curvature = 0.0;  ///< kappa, change from the reference [1/m]
    double moment = 0.0;     ///< D kappa [N]
  };

  /// x_ref: reference positions [m] of the five slots. stiffness_nm: D [N m] (D11 or D22),
  /// >= 0. tributary_area_m2: A_b [m^2], > 0. Throws ftire::InputError for coincident line
  /// nodes, a degenerate reference normal, or out-of-range numbers.
  BendingLine(const Positions& x_ref, double stiffness_nm, double tributary_area_m2);

  /// Energy, force and (if want_hessian) tangent at current positions x [m].
  Result evaluate(const Positions& x, bool want_hessian) const;

  /// A_b c J J^T with c [N m] in place of D (c from Laminate::d_loss). Unit: [N/m].
  Hessian material_stiffness(const Positions& x, double c) const;

  double tributary_area_m2() const { return area_; }      ///< A_b [m^2]
  double reference_curvature() const { return kappa0_; }  ///< kappa_0 [1/m]

 private:
  Eigen::Matrix<double, kNodes, 1> w_;
  double kappa0_ = 0.0;
  double d_ = 0.0;
  double area_ = 0.0;
};

/// Twist element on one grid quad, corners 00 = (i, j), 10 = (i+1, j), 01 = (i, j+1),
/// 11 = (i+1, j+1) in this order (kMembraneQuadCorners numbering):
///   n_q = m / |m|,  m = (x_11 - x_00) x (x_01 - x_10)   (e1 x e2, outward)
///   kappa12 = n_q . (x_11 - x_10 - x_01 + x_00) / (a b) - kappa12_0
///   W = A_q D66 (2 kappa12)^2 / 2
/// with a, b the reference edge lengths (circumferential, meridional; each the mean of the two
/// opposite edges, since quads on a tire are trapezoids), A_q = |m_ref| / 2 the reference area
/// and kappa12_0 the reference twist. The stencil reads the mixed second derivative, so it
/// assumes (near) orthogonal grid lines, as on the tire's (i, j) grid.
class TwistQuad {
 public:
  static constexpr int kNodes = 4;
  static constexpr int kDofs = 3 * kNodes;
  using Positions = Eigen::Matrix<double, kDofs, 1>;  ///< [x_00; x_10; x_01; x_11] [m]
  using Gradient = Eigen::Matrix<double, kDofs, 1>;
  using Hessian = Eigen::Matrix<double, kDofs, kDofs>;

  struct Result {
    double energy = 0.0;  ///< W [J]
    Gradient gradient;    ///< internal force dW/dx [N]
    Hessian hessian;      ///< tangent d2W/dx2 [N/m]; zero unless requested
    double twist = 0.0;   ///< kappa12 (tensor component), change from the reference [1/m]
    double moment = 0.0;  ///< M12 = D66 (2 kappa12) [N]
  };

  /// x_ref: reference corners [m]. d: bending stiffness [N m] (Voigt 3x3; D66 = d(2, 2) is
  /// used). Throws ftire::InputError for a degenerate reference quad or a non-finite d.
  TwistQuad(const Positions& x_ref, const Eigen::Matrix3d& d);

  /// Energy, force and (if want_hessian) tangent at current positions x [m].
  Result evaluate(const Positions& x, bool want_hessian) const;

  /// 4 A_q C66 J J^T with C66 = c(2, 2) [N m] in place of D66 (c = Laminate::d_loss gives the
  /// dissipative stiffness). Unit: [N/m].
  Hessian material_stiffness(const Positions& x, const Eigen::Matrix3d& c) const;

  double area_m2() const { return area_; }            ///< A_q [m^2]
  double reference_twist() const { return kappa0_; }  ///< kappa12_0 [1/m]
  double edge_length_circ_m() const { return a_; }    ///< a [m]
  double edge_length_mer_m() const { return b_; }     ///< b [m]

 private:
  double kappa0_ = 0.0;
  double d66_ = 0.0;
  double area_ = 0.0;
  double a_ = 0.0;
  double b_ = 0.0;
};

}  // namespace fetire
