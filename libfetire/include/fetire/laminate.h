#pragma once
// The cord-rubber laminate of one cross-section region (DESIGN.md section 5): each layer of a
// layer list is an orthotropic ply whose engineering constants come from cord and rubber by
// micromechanics; classical laminate theory integrates the rotated plane-stress stiffnesses
// through the thickness into the membrane A, coupling B and bending D matrices of the shell.
//
// Frame and sign conventions (used by every function here):
//  * in-plane axes of the shell's local frame: 1 = circumferential, 2 = meridional. A cord
//    angle theta > 0 turns the cord from axis 1 towards axis 2 (cord direction cos, sin).
//    This assumes e1 x e2 = outward normal; a shell frame of the other handedness must negate
//    every angle (that flips the signs of A16, A26, B16, B26, D16, D26 and nothing else).
//  * through-thickness coordinate z: outward positive (from the inner liner towards the tread,
//    the order of the layer list), z = 0 on the reference surface.
//  * Voigt order [11, 22, 12] with ENGINEERING shear strain gamma12 = 2 eps12 and twist
//    curvature 2 kappa12; strain at height z is eps(z) = eps0 + z kappa.
//  * stress resultants per unit width: N = A eps0 + B kappa [N/m], M = B eps0 + D kappa [N].
#include <Eigen/Core>
#include <string>
#include <vector>

namespace fetire {

/// One layer of a layer list, listed from inside to outside. Either a cord-rubber ply
/// or an isotropic rubber layer (cord_area_m2 or cords_per_m zero: cord fields ignored).
struct Ply {
  std::string name;                        ///< type / name from the layer list, e.g. "1. belt ply"
  double cord_area_m2 = 0.0;               ///< cross-section of one cord [m^2]
  double cords_per_m = 0.0;                ///< cord density: cords per metre of ply width [1/m]
  double thickness_m = 0.0;                ///< layer height h [m], > 0
  double angle_rad = 0.0;                  ///< cord angle from axis 1 towards axis 2 [rad]
  double cord_modulus_pa = 0.0;            ///< cord Young's modulus E_c [Pa]
  double cord_poisson = 0.3;               ///< cord Poisson ratio nu_c [-], in (-1, 0.5]
  double matrix_modulus_pa = 0.0;          ///< rubber Young's modulus E_m [Pa], > 0 (nu_m = 0.5)
  double cord_mass_density_kg_m3 = 0.0;    ///< cord material density [kg/m^3]
  double rubber_mass_density_kg_m3 = 0.0;  ///< rubber density [kg/m^3]
  double loss_factor = 0.0;                ///< material loss factor eta [-] of the ply, >= 0
};

/// Engineering constants of one ply in its own material axes (1 = along the cords).
struct PlyProperties {
  double cord_volume_fraction = 0.0;  ///< phi = A_cord n_cord / h [-], in [0, 1)
  double e1_pa = 0.0;                 ///< modulus along the cords [Pa]
  double e2_pa = 0.0;                 ///< modulus across the cords [Pa]
  double g12_pa = 0.0;                ///< in-plane shear modulus [Pa]
  double nu12 = 0.0;                  ///< major Poisson ratio [-] (strain 2 from stress 1)
  double nu21 = 0.0;                  ///< minor Poisson ratio nu12 E2 / E1 [-]
  double mass_density_kg_m3 = 0.0;    ///< smeared density phi rho_c + (1 - phi) rho_r [kg/m^3]
};

/// Micromechanics of a ply (rule of mixtures for E1 and nu12, Halpin-Tsai for E2 with xi = 2
/// and G12 with xi = 1; rubber G_m = E_m / 3, nu_m = 0.5; cord G_c = E_c / (2 (1 + nu_c))).
/// Throws ftire::InputError naming the ply if phi >= 1 or phi < 0, or if any field is out of
/// range (non-positive thickness or rubber modulus, non-positive cord modulus in a cord ply,
/// nu_c outside (-1, 0.5], negative densities or loss factor, non-finite values).
PlyProperties ply_properties(const Ply& ply);

/// Plane-stress reduced stiffness Q [Pa] in material axes, Voigt [11, 22, 12], engineering
/// shear: Q11 = E1 / (1 - nu12 nu21), Q22 = E2 / (1 - nu12 nu21), Q12 = nu12 Q22, Q66 = G12.
Eigen::Matrix3d reduced_stiffness(const PlyProperties& p);

/// Q [Pa] of material axes turned by angle_rad (from axis 1 towards axis 2) into the shell
/// frame: Qbar, with sigma_shell = Qbar eps_shell (engineering shear in both).
Eigen::Matrix3d rotated_stiffness(const Eigen::Matrix3d& q, double angle_rad);

/// Which surface z = 0 is: the geometric mid-surface of the stack (default), or a surface at a
/// given distance from the inner surface (e.g. the carcass reference line of the design). Any
/// finite offset is accepted, also one outside the stack.
struct ReferenceSurface {
  enum class Kind { kMidSurface, kOffsetFromInner };
  Kind kind = Kind::kMidSurface;
  double offset_from_inner_m = 0.0;  ///< z_ref [m] from the inner surface (kOffsetFromInner)

  static ReferenceSurface mid_surface() { return {}; }
  static ReferenceSurface offset_from_inner(double z_ref_m) {
    return {Kind::kOffsetFromInner, z_ref_m};
  }
};

/// Stiffness, damping and mass of a layer stack about its reference surface.
///
/// B is computed and reported in full. The shell model may neglect it (DESIGN.md section 5:
/// it carries ply-steer and conicity, which come with the imperfection work); a model that
/// does so must say so in its own documentation. Its size tells how much is neglected: about
/// the neutral surface, B11 (or B22) vanishes; B16 and B26 of an unsymmetric +/- belt do not.
struct Laminate {
  /// membrane A = sum Qbar_k (z_k - z_{k-1}) [N/m]
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  /// coupling B = sum Qbar_k (z_k^2 - z_{k-1}^2) / 2 [N]
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  /// bending D = sum Qbar_k (z_k^3 - z_{k-1}^3) / 3 [N m]
  Eigen::Matrix3d d = Eigen::Matrix3d::Zero();

  /// Loss-weighted matrices: the same sums with eta_k Qbar_k, [N/m], [N], [N m]. An element's
  /// dissipative stiffness (modal strain energy method, sum_e eta_e K_e) is built from these
  /// exactly as its stiffness is built from A, B, D.
  Eigen::Matrix3d a_loss = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d b_loss = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d d_loss = Eigen::Matrix3d::Zero();

  /// Bending stiffness the shell elements carry, D* = D - B A^-1 B [N m]: the moment per
  /// curvature when the membrane strain is free to take its energy-minimizing value
  /// eps0 = -A^-1 B kappa (pure bending of the laminate about its own neutral surface). The
  /// shell carries A and D* and neglects B; D* (unlike D) does not depend on the reference
  /// surface, so this neglect does not either. Using D about an offset reference instead would
  /// stiffen a belt package bonded to a carcass reference by its Steiner terms A dz^2 (20x in
  /// the default design's crown).
  Eigen::Matrix3d d_bending = Eigen::Matrix3d::Zero();
  /// Its loss-weighted counterpart to first order in the loss factors (the derivative of D* when
  /// every Qbar_k becomes (1 + i eta_k) Qbar_k) [N m]:
  ///   D*_loss = D_loss - B_loss A^-1 B - B A^-1 B_loss + B A^-1 A_loss A^-1 B.
  Eigen::Matrix3d d_bending_loss = Eigen::Matrix3d::Zero();

  double thickness_m = 0.0;             ///< total thickness sum h_k [m]
  double reference_from_inner_m = 0.0;  ///< position of z = 0, from the inner surface [m]
  /// z of the ply interfaces [m] relative to the reference surface, inner surface first
  /// (size = number of plies + 1); ply k spans [z_interfaces_m[k], z_interfaces_m[k+1]].
  std::vector<double> z_interfaces_m;
  double mass_per_area_kg_m2 = 0.0;  ///< sum h_k (phi_k rho_c,k + (1 - phi_k) rho_r,k) [kg/m^2]

  /// Informational: the surface about which B would vanish in the dominant membrane direction
  /// i (the larger of A11, A22): reference + B_ii / A_ii, measured from the inner surface [m].
  /// Shifting the reference by dz changes B to B - dz A, so only that one entry is made zero.
  double neutral_from_inner_m = 0.0;
  int neutral_direction = 0;  ///< i of the above: 0 = axis 1 (A11), 1 = axis 2 (A22)

  /// [[A, B], [B, D]]: maps [eps0; kappa] to [N; M].
  Eigen::Matrix<double, 6, 6> abd() const;
};

/// Classical laminate theory over plies listed from inside to outside (ply k spans
/// z_{k-1} .. z_k, z_0 = -reference_from_inner). Throws ftire::InputError for an empty list,
/// a non-finite reference offset, or a ply that ply_properties rejects (naming its index and
/// name).
Laminate laminate_stiffness(const std::vector<Ply>& plies,
                            ReferenceSurface ref = ReferenceSurface::mid_surface());

/// Bending stiffness of a shell strip made of two laminates side by side along axis 2 (the
/// meridian), as a bending cross on a node row where two regions meet sees it: laminate s over
/// the share w_s of its tributary area and laminate n over w_n (w_s + w_n = 1, both >= 0).
///
/// Along the row (axis 1) the curvature kappa11 is the same on both sides (compatibility
/// along the interface); across it the moment M22 is (equilibrium), so kappa22 differs, and
/// the cross measures its average kappa22_bar = w_s kappa22_s + w_n kappa22_n. Eliminating the
/// sides' kappa22 at fixed (kappa11, kappa22_bar) gives, with side i's curvatures
/// kappa_i = T_i kappa_bar,
///   T_i = [[1, 0], [(D12 - D12_i) / D22_i, D22 / D22_i]],
///   1 / D22 = sum w_i / D22_i,   D12 = D22 sum w_i D12_i / D22_i,
///   D11 = sum w_i (D11_i - D12_i^2 / D22_i) + D12^2 / D22,
/// which equals sum w_i T_i^T D_i T_i on the (11, 22) block: the exact energy of the two
/// half-cells under that state. The stiffness average (sum w_i D_i) instead takes the two
/// half-cells at equal kappa22, which over-stiffens the hinge at a jump of D22 by up to
/// the ratio of the two means (13x between the bead and the lower sidewall of the default
/// design); its error covers one row spacing, so the frequencies converge only at first order
/// in the meridional spacing with it (docs/fetire-model.md).
///
/// `d` gets that (11, 12, 22) block and `loss` = sum w_i T_i^T L_i T_i on the same block (the
/// dissipation of the same two half-cells, L_i = laminate i's loss-weighted bending matrix);
/// the entries a cross does not carry (66, 16, 26) are the area averages. Throws
/// ftire::InputError for weights outside [0, 1] or not summing to 1, or D22_i <= 0.
struct RowBending {
  Eigen::Matrix3d d;     ///< [N m]
  Eigen::Matrix3d loss;  ///< [N m]
};
RowBending bending_across_row(const Eigen::Matrix3d& d_s, const Eigen::Matrix3d& loss_s, double w_s,
                              const Eigen::Matrix3d& d_n, const Eigen::Matrix3d& loss_n, double w_n);

}  // namespace fetire
