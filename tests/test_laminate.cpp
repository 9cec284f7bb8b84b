// Laminate stiffness of cord-rubber layer stacks (fetire/laminate.h) against hand calculations,
// closed-form laminate results, an independent slicing of the thickness, and invariances.
//
// Typical values used throughout (passenger-car tire):
//   polyester body ply: cord area 0.25 mm^2, 1.0 cords/mm, h = 1.0 mm  -> phi = 0.25,
//                       E_c = 4 GPa, skim E_m = 4 MPa, rho_c = 1380, rho_r = 1100 kg/m^3
//   steel belt ply:     cord area 0.20 mm^2, 0.9 cords/mm, h = 1.2 mm  -> phi = 0.15,
//                       E_c = 170 GPa, skim E_m = 5 MPa, rho_c = 7850, rho_r = 1150 kg/m^3
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "fetire/laminate.h"
#include "ftire/error.h"

namespace {

using fetire::Laminate;
using fetire::Ply;
using fetire::ReferenceSurface;

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Ply polyester_body_ply(const std::string& name, double angle_rad) {
  Ply p;
  p.name = name;
  p.cord_area_m2 = 0.25e-6;
  p.cords_per_m = 1000.0;
  p.thickness_m = 1.0e-3;
  p.angle_rad = angle_rad;
  p.cord_modulus_pa = 4.0e9;
  p.matrix_modulus_pa = 4.0e6;
  p.cord_mass_density_kg_m3 = 1380.0;
  p.rubber_mass_density_kg_m3 = 1100.0;
  p.loss_factor = 0.10;
  return p;
}

Ply steel_belt_ply(const std::string& name, double angle_rad) {
  Ply p;
  p.name = name;
  p.cord_area_m2 = 0.20e-6;
  p.cords_per_m = 900.0;
  p.thickness_m = 1.2e-3;
  p.angle_rad = angle_rad;
  p.cord_modulus_pa = 170.0e9;
  p.matrix_modulus_pa = 5.0e6;
  p.cord_mass_density_kg_m3 = 7850.0;
  p.rubber_mass_density_kg_m3 = 1150.0;
  p.loss_factor = 0.15;
  return p;
}

Ply rubber_layer(const std::string& name, double thickness_m) {
  Ply p;
  p.name = name;
  p.thickness_m = thickness_m;
  p.matrix_modulus_pa = 3.0e6;
  p.rubber_mass_density_kg_m3 = 1150.0;
  p.loss_factor = 0.2;
  return p;
}

// inside to outside: 2 body plies at 90 deg (radial carcass), 2 steel belts at +24 / -24 deg
std::vector<Ply> belt_stack() {
  return {polyester_body_ply("1. body ply", 90.0 * kDeg),
          polyester_body_ply("2. body ply", 90.0 * kDeg),
          steel_belt_ply("1. belt ply", 24.0 * kDeg),  //
          steel_belt_ply("2. belt ply", -24.0 * kDeg)};
}

Eigen::Matrix3d qbar_of(const Ply& p) {
  return fetire::rotated_stiffness(fetire::reduced_stiffness(fetire::ply_properties(p)),
                                   p.angle_rad);
}

// |actual - expected| <= tol entrywise, with the entry named on failure
void expect_near(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected, double tol,
                 const std::string& what) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(actual(i, j), expected(i, j), tol) << what << "(" << i << "," << j << ")";
}

double max_abs(const Eigen::Matrix3d& m) { return m.cwiseAbs().maxCoeff(); }

// ---------------------------------------------------------------------------------------------
// micromechanics

TEST(PlyProperties, SteelBeltHandCalculation) {
  // phi = 0.2e-6 m^2 * 900 /m / 1.2e-3 m = 0.15
  // E1  = 170 GPa * 0.15 + 5 MPa * 0.85 = 25.5 GPa + 4.25 MPa = 25.50425 GPa (DESIGN: 15-30 GPa)
  // E2, Halpin-Tsai xi = 2: ratio = 170e9 / 5e6 = 34000, eta = 33999 / 34002 = 0.99991177
  //     E2 = 5 MPa (1 + 2 * 0.99991177 * 0.15) / (1 - 0.99991177 * 0.15)
  //        = 5 MPa * 1.29997353 / 0.85001323 = 7.646784 MPa
  // G12, xi = 1: G_c = 170e9 / 2.6 = 65.38462 GPa, G_m = 5e6 / 3 = 1.666667 MPa,
  //     ratio = 39230.77, eta = 39229.77 / 39231.77 = 0.99994902
  //     G12 = 1.666667 MPa * 1.14999235 / 0.85000765 = 2.254867 MPa
  // nu12 = 0.15 * 0.3 + 0.85 * 0.5 = 0.47; nu21 = 0.47 * 7.646784e6 / 25.50425e9 = 1.409172e-4
  const fetire::PlyProperties p = fetire::ply_properties(steel_belt_ply("belt", 0.0));
  // phi, E1, nu12 are a few exact-in-decimal flops: only rounding of the inputs (1e-15 rel)
  EXPECT_NEAR(p.cord_volume_fraction, 0.15, 1e-14);
  EXPECT_NEAR(p.e1_pa, 25.50425e9, 25.50425e9 * 1e-13);
  EXPECT_GE(p.e1_pa, 15e9);
  EXPECT_LE(p.e1_pa, 30e9);
  EXPECT_NEAR(p.nu12, 0.47, 1e-14);
  // hand values above are rounded to 7 significant digits: 1e-6 relative
  EXPECT_NEAR(p.e2_pa, 7.646784e6, 7.646784e6 * 1e-6);
  EXPECT_NEAR(p.g12_pa, 2.254867e6, 2.254867e6 * 1e-6);
  EXPECT_NEAR(p.nu21, 1.409172e-4, 1.409172e-4 * 1e-6);
  // rho = 0.15 * 7850 + 0.85 * 1150 = 1177.5 + 977.5 = 2155 kg/m^3 (rounding only)
  EXPECT_NEAR(p.mass_density_kg_m3, 2155.0, 1e-10);
}

TEST(PlyProperties, RubberOnlyIsIsotropicIncompressible) {
  // no cords: phi = 0, E1 = E2 = E_m, G12 = E_m / 3 = E / (2 (1 + 0.5)), nu12 = nu21 = 0.5;
  // the cord modulus is meaningless and left at 0 without error
  const fetire::PlyProperties p = fetire::ply_properties(rubber_layer("liner", 1e-3));
  EXPECT_EQ(p.cord_volume_fraction, 0.0);
  EXPECT_EQ(p.e1_pa, 3.0e6);
  EXPECT_EQ(p.e2_pa, 3.0e6);
  EXPECT_DOUBLE_EQ(p.g12_pa, 1.0e6);
  EXPECT_EQ(p.nu12, 0.5);
  EXPECT_EQ(p.nu21, 0.5);
}

TEST(PlyProperties, HalpinTsaiLiesBetweenReussAndVoigtBounds) {
  // Halpin-Tsai interpolates between the Reuss bound (xi = 0, 1/M = phi/M_c + (1-phi)/M_m) and
  // the Voigt bound (xi -> inf, rule of mixtures); with equal phases it must return the matrix.
  Ply same = polyester_body_ply("same", 0.0);
  same.cord_modulus_pa = same.matrix_modulus_pa;
  same.cord_poisson = 0.5;  // makes G_c = E_c / 3 = G_m as well
  const fetire::PlyProperties ps = fetire::ply_properties(same);
  EXPECT_NEAR(ps.e2_pa, same.matrix_modulus_pa, same.matrix_modulus_pa * 1e-14);
  EXPECT_NEAR(ps.g12_pa, same.matrix_modulus_pa / 3.0, same.matrix_modulus_pa * 1e-14);

  for (double n_cord : {100.0, 500.0, 1000.0, 2000.0, 3500.0}) {
    Ply p = steel_belt_ply("sweep", 0.0);
    p.cords_per_m = n_cord;
    const fetire::PlyProperties pp = fetire::ply_properties(p);
    const double phi = pp.cord_volume_fraction;
    const double reuss = 1.0 / (phi / p.cord_modulus_pa + (1.0 - phi) / p.matrix_modulus_pa);
    EXPECT_GT(pp.e2_pa, reuss) << "phi = " << phi;
    EXPECT_LT(pp.e2_pa, pp.e1_pa) << "phi = " << phi;
  }
}

// ---------------------------------------------------------------------------------------------
// ply stiffness

TEST(ReducedStiffness, PolyesterPlyHandCalculation) {
  // phi = 0.25e-6 * 1000 / 1e-3 = 0.25; E1 = 4e9 * 0.25 + 4e6 * 0.75 = 1.003 GPa
  // E2: ratio 1000, eta = 999 / 1002 = 0.9970060, E2 = 4 MPa * 1.4985030 / 0.7507485
  //     = 7.984048 MPa
  // G12: G_c = 4e9 / 2.6 = 1.538462 GPa, G_m = 1.333333 MPa, ratio 1153.846,
  //     eta = 0.9982682, G12 = 1.333333 MPa * 1.2495670 / 0.7504330 = 2.220171 MPa
  // nu12 = 0.25 * 0.3 + 0.75 * 0.5 = 0.45, nu21 = 0.45 * 7.984048e6 / 1.003e9 = 3.582075e-3
  // 1 - nu12 nu21 = 0.9983881
  // Q11 = 1.003e9 / 0.9983881 = 1.004619e9, Q22 = 7.996938e6, Q12 = 0.45 Q22 = 3.598622e6,
  // Q66 = G12 = 2.220171e6 Pa
  const Eigen::Matrix3d q =
      fetire::reduced_stiffness(fetire::ply_properties(polyester_body_ply("body", 0.0)));
  // 7 significant digits in the hand values: 1e-6 relative
  EXPECT_NEAR(q(0, 0), 1.004619e9, 1.004619e9 * 1e-6);
  EXPECT_NEAR(q(1, 1), 7.996938e6, 7.996938e6 * 1e-6);
  EXPECT_NEAR(q(0, 1), 3.598622e6, 3.598622e6 * 1e-6);
  EXPECT_EQ(q(1, 0), q(0, 1));
  EXPECT_NEAR(q(2, 2), 2.220171e6, 2.220171e6 * 1e-6);
  EXPECT_EQ(q(0, 2), 0.0);
  EXPECT_EQ(q(1, 2), 0.0);
}

TEST(RotatedStiffness, MatchesClosedFormAndConservesEnergy) {
  const Eigen::Matrix3d q =
      fetire::reduced_stiffness(fetire::ply_properties(steel_belt_ply("belt", 0.0)));
  const double q11 = q(0, 0), q22 = q(1, 1), q12 = q(0, 1), q66 = q(2, 2);
  const Eigen::Vector3d eps(1.0e-3, -0.4e-3, 0.7e-3);  // [eps11, eps22, gamma12] shell frame
  for (double deg : {-75.0, -24.0, 0.0, 10.0, 24.0, 45.0, 60.0, 90.0, 135.0}) {
    const double t = deg * kDeg, c = std::cos(t), s = std::sin(t);
    const Eigen::Matrix3d qbar = fetire::rotated_stiffness(q, t);
    // textbook closed form (e.g. Jones, Mechanics of Composite Materials, eq. 2.85)
    Eigen::Matrix3d ref;
    ref(0, 0) = q11 * c * c * c * c + 2 * (q12 + 2 * q66) * s * s * c * c + q22 * s * s * s * s;
    ref(1, 1) = q11 * s * s * s * s + 2 * (q12 + 2 * q66) * s * s * c * c + q22 * c * c * c * c;
    ref(0, 1) = (q11 + q22 - 4 * q66) * s * s * c * c + q12 * (s * s * s * s + c * c * c * c);
    ref(0, 2) = (q11 - q12 - 2 * q66) * s * c * c * c + (q12 - q22 + 2 * q66) * s * s * s * c;
    ref(1, 2) = (q11 - q12 - 2 * q66) * s * s * s * c + (q12 - q22 + 2 * q66) * s * c * c * c;
    ref(2, 2) =
        (q11 + q22 - 2 * q12 - 2 * q66) * s * s * c * c + q66 * (s * s * s * s + c * c * c * c);
    ref(1, 0) = ref(0, 1);
    ref(2, 0) = ref(0, 2);
    ref(2, 1) = ref(1, 2);
    // both are a few dozen flops on entries of size Q11: rounding, 1e-13 of Q11
    expect_near(qbar, ref, 1e-13 * q11, "Qbar at " + std::to_string(deg) + " deg");

    // energy: rotate the strain TENSOR into cord axes (n = (c, s), m = (-s, c)) and evaluate
    // eps'^T Q eps' there; must equal eps^T Qbar eps (same rounding argument)
    Eigen::Matrix2d e;
    e << eps(0), 0.5 * eps(2), 0.5 * eps(2), eps(1);
    Eigen::Matrix2d r;
    r << c, -s, s, c;  // columns: cord direction, transverse direction
    const Eigen::Matrix2d em = r.transpose() * e * r;
    const Eigen::Vector3d eps_m(em(0, 0), em(1, 1), 2.0 * em(0, 1));
    const double w_material = eps_m.dot(q * eps_m);
    const double w_shell = eps.dot(qbar * eps);
    EXPECT_NEAR(w_shell, w_material, 1e-13 * q11 * eps.squaredNorm()) << deg << " deg";
    EXPECT_EQ(qbar(0, 1), qbar(1, 0));  // symmetric bit for bit
  }
}

// ---------------------------------------------------------------------------------------------
// laminate integration

TEST(Laminate, SingleZeroDegreePly) {
  // one ply about its mid-surface: z in [-h/2, h/2], so A = Q h, B = Q (h^2/4 - h^2/4)/2 = 0,
  // D = Q ((h/2)^3 - (-h/2)^3) / 3 = Q h^3 / 12. With the hand Q of the polyester ply and
  // h = 1 mm: A11 = 1.004619e6 N/m, A22 = 7996.938 N/m, A12 = 3598.622 N/m, A66 = 2220.171 N/m,
  // D11 = 1.004619e9 * 1e-9 / 12 = 0.08371825 N m.
  const Ply ply = polyester_body_ply("body", 0.0);
  const Laminate lam = fetire::laminate_stiffness({ply});
  const Eigen::Matrix3d q = qbar_of(ply);
  const double h = ply.thickness_m;
  // A and D are one product each: rounding, 1e-14 relative
  expect_near(lam.a, q * h, 1e-14 * max_abs(q) * h, "A");
  expect_near(lam.b, Eigen::Matrix3d::Zero(), 1e-14 * max_abs(q) * h * h, "B");
  expect_near(lam.d, q * h * h * h / 12.0, 1e-14 * max_abs(q) * h * h * h, "D");
  // against the hand numbers (7 digits): 1e-6 relative
  EXPECT_NEAR(lam.a(0, 0), 1.004619e6, 1.004619e6 * 1e-6);
  EXPECT_NEAR(lam.a(1, 1), 7996.938, 7996.938 * 1e-6);
  EXPECT_NEAR(lam.a(0, 1), 3598.622, 3598.622 * 1e-6);
  EXPECT_NEAR(lam.a(2, 2), 2220.171, 2220.171 * 1e-6);
  EXPECT_NEAR(lam.d(0, 0), 0.08371825, 0.08371825 * 1e-6);
  EXPECT_DOUBLE_EQ(lam.thickness_m, h);
  EXPECT_DOUBLE_EQ(lam.reference_from_inner_m, h / 2);
  ASSERT_EQ(lam.z_interfaces_m.size(), 2u);
  EXPECT_DOUBLE_EQ(lam.z_interfaces_m[0], -h / 2);
  EXPECT_DOUBLE_EQ(lam.z_interfaces_m[1], h / 2);
  // the ABD block matrix is assembled from the three parts
  const Eigen::Matrix<double, 6, 6> abd = lam.abd();
  EXPECT_TRUE((abd.topLeftCorner<3, 3>() == lam.a));
  EXPECT_TRUE((abd.topRightCorner<3, 3>() == lam.b));
  EXPECT_TRUE((abd.bottomLeftCorner<3, 3>() == lam.b));
  EXPECT_TRUE((abd.bottomRightCorner<3, 3>() == lam.d));
}

TEST(Laminate, NinetyDegreePlySwapsQ11AndQ22) {
  // cords meridional (radial carcass): Qbar11 = Q22, Qbar22 = Q11, Q12 and Q66 unchanged,
  // no shear coupling. cos(pi/2) = 6e-17 leaves terms of order 1e-16 Q11: tolerance 1e-14 Q11.
  const Ply p0 = polyester_body_ply("body", 0.0);
  const Ply p90 = polyester_body_ply("body", 90.0 * kDeg);
  const Eigen::Matrix3d q = qbar_of(p0);
  const Laminate lam = fetire::laminate_stiffness({p90});
  const double tol = 1e-14 * q(0, 0) * p90.thickness_m;
  const double h = p90.thickness_m;
  EXPECT_NEAR(lam.a(0, 0), q(1, 1) * h, tol);
  EXPECT_NEAR(lam.a(1, 1), q(0, 0) * h, tol);
  EXPECT_NEAR(lam.a(0, 1), q(0, 1) * h, tol);
  EXPECT_NEAR(lam.a(2, 2), q(2, 2) * h, tol);
  EXPECT_NEAR(lam.a(0, 2), 0.0, tol);
  EXPECT_NEAR(lam.a(1, 2), 0.0, tol);
  // the stiff direction is now axis 2, and a single ply's neutral surface is its middle
  EXPECT_EQ(lam.neutral_direction, 1);
  EXPECT_NEAR(lam.neutral_from_inner_m, h / 2, 1e-15);
}

TEST(Laminate, AntisymmetricAnglePairCouplesStretchAndTwist) {
  // +theta (inner, z in [-h, 0]) / -theta (outer, z in [0, h]) about the mid-surface.
  // Qbar11, 22, 12, 66 are even in theta, Qbar16, Qbar26 odd. So
  //   A16 = Qbar16 h - Qbar16 h = 0                                 (balanced)
  //   B16 = Qbar16 (0 - h^2)/2 - Qbar16 (h^2 - 0)/2 = -Qbar16(theta) h^2   (not symmetric)
  //   B11 = Qbar11 (-h^2 + h^2)/2 = 0, D16 = Qbar16 (h^3 - h^3)/3 = 0
  const double theta = 24.0 * kDeg;
  const Ply plus = steel_belt_ply("1. belt ply", theta);
  const Ply minus = steel_belt_ply("2. belt ply", -theta);
  const Laminate lam = fetire::laminate_stiffness({plus, minus});
  const Eigen::Matrix3d q = qbar_of(plus);
  const double h = plus.thickness_m;
  // sums of two terms of size Q11 h^n: rounding, 1e-14 of that scale
  const double ta = 1e-14 * max_abs(q) * h;
  EXPECT_NEAR(lam.a(0, 2), 0.0, ta);
  EXPECT_NEAR(lam.a(1, 2), 0.0, ta);
  EXPECT_NEAR(lam.a(0, 0), 2 * q(0, 0) * h, ta);
  const double tb = 1e-14 * max_abs(q) * h * h;
  EXPECT_GT(std::abs(q(0, 2)), 0.1 * q(0, 0));  // the coupling tested is substantial
  EXPECT_NEAR(lam.b(0, 2), -q(0, 2) * h * h, tb);
  EXPECT_NEAR(lam.b(1, 2), -q(1, 2) * h * h, tb);
  EXPECT_NEAR(lam.b(0, 0), 0.0, tb);
  EXPECT_NEAR(lam.b(1, 1), 0.0, tb);
  EXPECT_NEAR(lam.b(0, 1), 0.0, tb);
  EXPECT_NEAR(lam.b(2, 2), 0.0, tb);
  const double td = 1e-14 * max_abs(q) * h * h * h;
  EXPECT_NEAR(lam.d(0, 2), 0.0, td);
  EXPECT_NEAR(lam.d(0, 0), 2 * q(0, 0) * h * h * h / 3, td);  // two plies at |z| in [0, h]
}

TEST(Laminate, SymmetricAngleStackHasNoCoupling) {
  // +/-/-/+ with interfaces at -2h, -h, 0, h, 2h: every ply has its mirror image with the same
  // angle, so B = 0 and A16 = 0; but D16 does not vanish:
  //   D16 = Qbar16/3 [(-h)^3 - (-2h)^3 - (0 - (-h)^3) - (h^3 - 0) + ((2h)^3 - h^3)]
  //       = Qbar16/3 [7 - 1 - 1 + 7] h^3 = 4 Qbar16(theta) h^3
  const double theta = 24.0 * kDeg;
  const Ply plus = steel_belt_ply("+", theta);
  const Ply minus = steel_belt_ply("-", -theta);
  const Laminate lam = fetire::laminate_stiffness({plus, minus, minus, plus});
  const Eigen::Matrix3d q = qbar_of(plus);
  const double h = plus.thickness_m;
  // four terms of size Q11 (2h)^n: rounding, 1e-13 of Q11 h^n
  expect_near(lam.b, Eigen::Matrix3d::Zero(), 1e-13 * max_abs(q) * h * h, "B");
  EXPECT_NEAR(lam.a(0, 2), 0.0, 1e-13 * max_abs(q) * h);
  EXPECT_NEAR(lam.a(1, 2), 0.0, 1e-13 * max_abs(q) * h);
  EXPECT_NEAR(lam.d(0, 2), 4 * q(0, 2) * h * h * h, 1e-13 * max_abs(q) * h * h * h);
  EXPECT_NEAR(lam.d(1, 2), 4 * q(1, 2) * h * h * h, 1e-13 * max_abs(q) * h * h * h);
  // about a symmetric stack's mid-surface, the neutral surface is that mid-surface
  EXPECT_NEAR(lam.neutral_from_inner_m, 2 * h, 1e-15);
}

TEST(Laminate, RubberLayerIsIsotropicWithCauchyViolation) {
  // incompressible rubber in plane stress: Q11 = E / (1 - 0.25) = 4E/3, Q12 = 0.5 Q11 = 2E/3,
  // Q66 = G = E/3, so A12 = 2 A66 (not the A12 = A66 of a central-force network, DESIGN 5)
  // and A11 = A12 + 2 A66 (isotropy). E = 3 MPa, h = 2 mm: A11 = 8000, A12 = 4000, A66 = 2000 N/m.
  // Any angle gives the same matrices (isotropy).
  const double h = 2e-3;
  for (double deg : {0.0, 17.0, 45.0, 90.0}) {
    Ply r = rubber_layer("tread base", h);
    r.angle_rad = deg * kDeg;
    const Laminate lam = fetire::laminate_stiffness({r});
    // few flops on numbers of size 8000 N/m: rounding, 1e-11 N/m absolute
    const double tol = 1e-11;
    EXPECT_NEAR(lam.a(0, 0), 8000.0, tol) << deg;
    EXPECT_NEAR(lam.a(1, 1), 8000.0, tol) << deg;
    EXPECT_NEAR(lam.a(0, 1), 4000.0, tol) << deg;
    EXPECT_NEAR(lam.a(2, 2), 2000.0, tol) << deg;
    EXPECT_NEAR(lam.a(0, 2), 0.0, tol) << deg;
    EXPECT_NEAR(lam.a(1, 2), 0.0, tol) << deg;
    EXPECT_NEAR(lam.a(0, 1), 2.0 * lam.a(2, 2), tol) << deg;
    EXPECT_NEAR(lam.a(0, 0), lam.a(0, 1) + 2.0 * lam.a(2, 2), tol) << deg;
  }
}

TEST(Laminate, BeltStackMatchesSlicedThicknessIntegration) {
  // independent integration of A = int Qbar dz, B = int Qbar z dz, D = int Qbar z^2 dz by the
  // midpoint rule over slices of h_s = 1 um; the plies (1.0, 1.0, 1.2, 1.2 mm) are whole numbers
  // of slices, so each slice lies in one ply. Midpoint is exact for A (constant integrand) and
  // B (linear); for D, int z^2 over a slice = h_s z_mid^2 + h_s^3/12, so the sliced D is low by
  // exactly (h_s^2 / 12) A: bounded by h_s^2/12 * max|A|, i.e. 2e-8 of max|A| h^2.
  const std::vector<Ply> plies = belt_stack();
  const std::vector<int> slices_per_ply = {1000, 1000, 1200, 1200};
  const double h_s = 1e-6;
  for (const ReferenceSurface ref :
       {ReferenceSurface::mid_surface(), ReferenceSurface::offset_from_inner(1.0e-3),
        ReferenceSurface::offset_from_inner(-0.5e-3)}) {
    const Laminate lam = fetire::laminate_stiffness(plies, ref);
    const double z_ref = lam.reference_from_inner_m;
    Eigen::Matrix3d a = Eigen::Matrix3d::Zero(), b = a, d = a;
    int slice = 0;
    for (std::size_t k = 0; k < plies.size(); ++k) {
      const Eigen::Matrix3d q = qbar_of(plies[k]);
      for (int i = 0; i < slices_per_ply[k]; ++i, ++slice) {
        const double z = (slice + 0.5) * h_s - z_ref;
        a += q * h_s;
        b += q * (h_s * z);
        d += q * (h_s * z * z);
      }
    }
    ASSERT_EQ(slice, 4400);
    EXPECT_NEAR(lam.thickness_m, 4.4e-3, 1e-15);
    const double h = lam.thickness_m;
    const double scale = max_abs(lam.a);
    // A, B: 4400 rounded additions, ~1e-12 relative; 1e-10 leaves margin
    expect_near(lam.a, a, 1e-10 * scale, "A");
    expect_near(lam.b, b, 1e-10 * scale * h, "B");
    // D: the midpoint defect h_s^2/12 max|A| (plus the same rounding), doubled for margin
    expect_near(lam.d, d, 2.0 * h_s * h_s / 12.0 * scale + 1e-10 * scale * h * h, "D");
    // the defect is real and of the predicted sign: D exceeds the sliced D on the diagonal
    EXPECT_GT(lam.d(0, 0), d(0, 0));
  }
}

TEST(Laminate, HalfTurnOfEveryPlyChangesNothing) {
  // a cord at theta + 180 deg is the same cord: Qbar is made of c^4, s^4, c^2 s^2, c^3 s, c s^3,
  // all invariant under (c, s) -> (-c, -s). cos/sin of angle + pi differ from -cos/-sin by
  // rounding of pi: 1e-15 relative, so 1e-13 of each matrix scale.
  std::vector<Ply> plies = belt_stack();
  const Laminate ref = fetire::laminate_stiffness(plies);
  for (Ply& p : plies) p.angle_rad += kPi;
  const Laminate turned = fetire::laminate_stiffness(plies);
  const double h = ref.thickness_m;
  const double scale = max_abs(ref.a);
  expect_near(turned.a, ref.a, 1e-13 * scale, "A");
  expect_near(turned.b, ref.b, 1e-13 * scale * h, "B");
  expect_near(turned.d, ref.d, 1e-13 * scale * h * h, "D");
}

TEST(Laminate, ReferenceShiftAndNeutralSurface) {
  // moving the reference outward by dz (z' = z - dz): A' = A, B' = B - dz A,
  // D' = D - 2 dz B + dz^2 A. The neutral surface (B_ii = 0 in the dominant direction) is a
  // property of the stack and does not depend on where the reference was put.
  const std::vector<Ply> plies = belt_stack();
  const Laminate mid = fetire::laminate_stiffness(plies);
  const double z_ref = 1.0e-3;  // e.g. the carcass line between the two body plies
  const Laminate off =
      fetire::laminate_stiffness(plies, ReferenceSurface::offset_from_inner(z_ref));
  const double dz = z_ref - mid.reference_from_inner_m;
  const double h = mid.thickness_m;
  const double scale = max_abs(mid.a);
  // rounding of sums of 4 plies, with cancellation of terms of size scale h^n: 1e-12
  expect_near(off.a, mid.a, 1e-12 * scale, "A");
  expect_near(off.b, mid.b - dz * mid.a, 1e-12 * scale * h, "B");
  expect_near(off.d, mid.d - 2 * dz * mid.b + dz * dz * mid.a, 1e-12 * scale * h * h, "D");
  EXPECT_NEAR(off.neutral_from_inner_m, mid.neutral_from_inner_m, 1e-12 * h);
  EXPECT_EQ(mid.neutral_direction, 0);  // +/-24 deg steel belts make A11 dominant

  // steel belts are outside: the neutral surface lies in the belt package (beyond 2.0 mm)
  EXPECT_GT(mid.neutral_from_inner_m, 2.0e-3);
  EXPECT_LT(mid.neutral_from_inner_m, h);
  const Laminate neutral = fetire::laminate_stiffness(
      plies, ReferenceSurface::offset_from_inner(mid.neutral_from_inner_m));
  EXPECT_NEAR(neutral.b(0, 0), 0.0, 1e-12 * scale * h);
  // unsymmetric +/- belt: stretch-twist coupling survives at the neutral surface
  EXPECT_GT(std::abs(neutral.b(0, 2)), 1e-3 * scale * h);
}

TEST(Laminate, MassPerAreaHandCheck) {
  // body ply: rho = 0.25 * 1380 + 0.75 * 1100 = 345 + 825 = 1170 kg/m^3, * 1.0 mm = 1.170 kg/m^2
  // belt ply: rho = 0.15 * 7850 + 0.85 * 1150 = 1177.5 + 977.5 = 2155 kg/m^3,
  //           * 1.2 mm = 2.586 kg/m^2
  // stack: 2 * 1.170 + 2 * 2.586 = 7.512 kg/m^2; with a 0.8 mm liner of 1150 kg/m^3 (+0.92):
  // 8.432 kg/m^2. Rounding only: 1e-13 absolute.
  const Laminate lam = fetire::laminate_stiffness(belt_stack());
  EXPECT_NEAR(lam.mass_per_area_kg_m2, 7.512, 1e-13);
  std::vector<Ply> with_liner = belt_stack();
  with_liner.insert(with_liner.begin(), rubber_layer("inner liner", 0.8e-3));
  EXPECT_NEAR(fetire::laminate_stiffness(with_liner).mass_per_area_kg_m2, 8.432, 1e-13);
}

TEST(Laminate, LossWeightedMatrices) {
  // A_loss = sum eta_k Qbar_k h_k (same for B, D): with one eta for all plies it is eta * A;
  // with eta 0.10 for the body plies and 0.15 for the belts it is the sum of the two
  // sub-stacks' contributions, each taken from laminates of the same geometry with one eta.
  std::vector<Ply> plies = belt_stack();
  const Laminate mixed = fetire::laminate_stiffness(plies);
  for (Ply& p : plies) p.loss_factor = 0.12;
  const Laminate uniform = fetire::laminate_stiffness(plies);
  const double h = uniform.thickness_m;
  const double scale = max_abs(uniform.a);
  // one multiplication per ply apart: rounding, 1e-14 of the scale
  expect_near(uniform.a_loss, 0.12 * uniform.a, 1e-14 * scale, "A_loss");
  expect_near(uniform.b_loss, 0.12 * uniform.b, 1e-14 * scale * h, "B_loss");
  expect_near(uniform.d_loss, 0.12 * uniform.d, 1e-14 * scale * h * h, "D_loss");

  // split by hand: body plies (k = 0, 1) with eta = 0.10, belts (k = 2, 3) with 0.15, using the
  // interfaces from the mid-surface laminate
  Eigen::Matrix3d a_loss = Eigen::Matrix3d::Zero(), d_loss = a_loss;
  const std::vector<Ply> stack = belt_stack();
  for (std::size_t k = 0; k < stack.size(); ++k) {
    const double z0 = mixed.z_interfaces_m[k], z1 = mixed.z_interfaces_m[k + 1];
    a_loss += stack[k].loss_factor * qbar_of(stack[k]) * (z1 - z0);
    d_loss += stack[k].loss_factor * qbar_of(stack[k]) * (z1 * z1 * z1 - z0 * z0 * z0) / 3.0;
  }
  expect_near(mixed.a_loss, a_loss, 1e-14 * scale, "A_loss mixed");
  expect_near(mixed.d_loss, d_loss, 1e-14 * scale * h * h, "D_loss mixed");
  // belts damp more than body plies and dominate A11: the effective eta lies between
  const double eta_eff = mixed.a_loss(0, 0) / mixed.a(0, 0);
  EXPECT_GT(eta_eff, 0.10);
  EXPECT_LT(eta_eff, 0.15);
}

// ---------------------------------------------------------------------------------------------
// input errors

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ftire::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected ftire::InputError";
  return {};
}

TEST(LaminateErrors, CordVolumeFractionAtOrAboveOneNamesThePly) {
  // 0.4 mm^2 cords at 3 per mm in a 1.2 mm ply: phi = 0.4e-6 * 3000 / 1.2e-3 = 1.0
  Ply p = steel_belt_ply("1. belt ply", 24.0 * kDeg);
  p.cord_area_m2 = 0.4e-6;
  p.cords_per_m = 3000.0;
  ASSERT_GE(p.cord_area_m2 * p.cords_per_m / p.thickness_m, 1.0);  // exactly 1.0 in doubles
  const std::string m1 = message_of([&] { fetire::ply_properties(p); });
  EXPECT_NE(m1.find("1. belt ply"), std::string::npos) << m1;
  EXPECT_NE(m1.find("phi"), std::string::npos) << m1;

  std::vector<Ply> plies = belt_stack();
  plies[2] = p;
  const std::string m2 = message_of([&] { fetire::laminate_stiffness(plies); });
  EXPECT_NE(m2.find("plies[2] '1. belt ply'"), std::string::npos) << m2;

  p.cords_per_m = 4000.0;  // phi = 1.33
  EXPECT_THROW(fetire::ply_properties(p), ftire::InputError);
}

TEST(LaminateErrors, OutOfRangeFieldsAreRejected) {
  const Ply good = polyester_body_ply("body", 0.0);
  auto expect_rejected = [&](Ply p, const std::string& field) {
    const std::string m = message_of([&] { fetire::ply_properties(p); });
    EXPECT_NE(m.find("'body'"), std::string::npos) << m;
    EXPECT_NE(m.find(field), std::string::npos) << m;
  };
  Ply p = good;
  p.cord_area_m2 = -1e-7;  // negative area: phi < 0
  expect_rejected(p, "cord_area_m2");
  p = good;
  p.thickness_m = 0.0;
  expect_rejected(p, "thickness_m");
  p = good;
  p.matrix_modulus_pa = 0.0;
  expect_rejected(p, "matrix_modulus_pa");
  p = good;
  p.cord_modulus_pa = 0.0;  // cords present but no modulus
  expect_rejected(p, "cord_modulus_pa");
  p = good;
  p.cord_poisson = 0.7;
  expect_rejected(p, "cord_poisson");
  p = good;
  p.loss_factor = -0.1;
  expect_rejected(p, "loss_factor");
  p = good;
  p.angle_rad = std::nan("");
  expect_rejected(p, "angle_rad");

  EXPECT_THROW(fetire::laminate_stiffness({}), ftire::InputError);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(fetire::laminate_stiffness({good}, ReferenceSurface::offset_from_inner(inf)),
               ftire::InputError);
}

}  // namespace

TEST(Laminate, ReducedBendingStiffnessIsIndependentOfTheReferenceSurface) {
  // D* = D - B A^-1 B is the bending stiffness about the laminate's own neutral surface: moving
  // the reference by dz turns B into B - dz A and D into D - 2 dz B + dz^2 A, which leaves D*
  // unchanged (exact algebra; round-off of the cancellation is ~1e-12 of A dz^2 for dz of a few
  // mm, hence the tolerance relative to the largest Steiner term).
  const std::vector<Ply> plies = belt_stack();
  const Laminate mid = fetire::laminate_stiffness(plies);
  const double h = mid.thickness_m;
  for (double z_ref : {0.0, 0.3 * h, h, 3.0 * h}) {
    const Laminate off = fetire::laminate_stiffness(plies, fetire::ReferenceSurface::offset_from_inner(z_ref));
    const double steiner = max_abs(mid.a) * 9.0 * h * h;
    expect_near(off.d_bending, mid.d_bending, 1e-12 * steiner, "D* at z_ref");
    expect_near(off.d_bending_loss, mid.d_bending_loss, 1e-12 * steiner, "D*_loss at z_ref");
  }
  // a single homogeneous ply bends about its middle: D* = Qbar h^3 / 12 wherever the reference
  // lies (a 3 mm offset makes D itself 1 + 12 (3/h)^2 times larger)
  const std::vector<Ply> one = {plies.front()};
  const Laminate single = fetire::laminate_stiffness(one, fetire::ReferenceSurface::offset_from_inner(0.003));
  const double t = single.thickness_m;
  const Eigen::Matrix3d expected = qbar_of(one.front()) * t * t * t / 12.0;
  expect_near(single.d_bending, expected, 1e-10 * max_abs(expected), "single ply D*");
  EXPECT_GT(single.d(0, 0), 10.0 * single.d_bending(0, 0));
  // one loss factor for all plies: D*_loss = eta D* (each term is linear in the eta-scaled
  // matrices, and the first-order expansion of D*(1 + i eta) is eta D*)
  std::vector<Ply> damped = plies;
  for (Ply& p : damped) p.loss_factor = 0.12;
  const Laminate u = fetire::laminate_stiffness(damped, fetire::ReferenceSurface::offset_from_inner(0.002));
  expect_near(u.d_bending_loss, 0.12 * u.d_bending, 1e-12 * max_abs(u.a) * 9.0 * h * h, "D*_loss uniform eta");
  // D* is positive definite and never exceeds D about any reference (B A^-1 B is PSD)
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> ev(mid.d - mid.d_bending);
  EXPECT_GE(ev.eigenvalues().minCoeff(), -1e-12 * max_abs(mid.d));
}

// A bending cross on a node row where two regions meet (fetire::bending_across_row) against
// its definition, solved independently here: the two half-cells share kappa11 (compatibility
// along the row), the cross's kappa22 is their area average, and the half-cells' kappa22 are
// whatever minimizes their energy under that constraint (which is what makes M22 equal on both
// sides). The minimum is a 3 x 3 Lagrange system per state; its energy must equal
// kappa^T D kappa / 2 and its dissipation kappa^T L kappa / 2 for every state (1e-12: the
// algebra is exact, round-off only).
TEST(RowBending, IsTheConstrainedMinimumOfTheTwoHalfCells) {
  // three body plies against one (and a +-20 deg belt pair on the stiff side for D12, D11)
  const Laminate bead = fetire::laminate_stiffness({polyester_body_ply("body 1", 90.0 * kDeg),
                                                    polyester_body_ply("body 2", 90.0 * kDeg),
                                                    steel_belt_ply("belt 1", 20.0 * kDeg),
                                                    steel_belt_ply("belt 2", -20.0 * kDeg)});
  const Laminate wall = fetire::laminate_stiffness({polyester_body_ply("body", 90.0 * kDeg)});
  const Eigen::Matrix3d ds = bead.d_bending, dn = wall.d_bending, ls = bead.d_bending_loss, ln = wall.d_bending_loss;
  ASSERT_GT(ds(1, 1) / dn(1, 1), 3.0);  // a real jump across the row
  for (double ws : {0.2, 0.5, 0.8}) {
    const double wn = 1.0 - ws;
    const fetire::RowBending rb = fetire::bending_across_row(ds, ls, ws, dn, ln, wn);
    for (const Eigen::Vector2d& k : {Eigen::Vector2d(1.0, 0.0), Eigen::Vector2d(0.0, 1.0), Eigen::Vector2d(0.7, -0.4)}) {
      // unknowns kappa22_s, kappa22_n, lambda:  w_i (D12_i k11 + D22_i kappa22_i) = w_i lambda,
      // w_s kappa22_s + w_n kappa22_n = kappa22_bar
      Eigen::Matrix3d m;
      m << ws * ds(1, 1), 0.0, -ws, 0.0, wn * dn(1, 1), -wn, ws, wn, 0.0;
      const Eigen::Vector3d rhs(-ws * ds(0, 1) * k(0), -wn * dn(0, 1) * k(0), k(1));
      const Eigen::Vector3d sol = m.fullPivLu().solve(rhs);
      const Eigen::Vector2d ks(k(0), sol(0)), kn(k(0), sol(1));
      const auto quad = [](const Eigen::Matrix3d& a, const Eigen::Vector2d& v) {
        return 0.5 * v.dot(a.topLeftCorner<2, 2>() * v);
      };
      const double energy = ws * quad(ds, ks) + wn * quad(dn, kn);
      const double dissipation = ws * quad(ls, ks) + wn * quad(ln, kn);
      EXPECT_NEAR(quad(rb.d, k), energy, 1e-12 * energy) << "w_s " << ws << ", kappa " << k.transpose();
      EXPECT_NEAR(quad(rb.loss, k), dissipation, 1e-12 * dissipation) << "w_s " << ws;
      // the two sides' M22 agree (the Lagrange multiplier is that moment)
      EXPECT_NEAR(ds(0, 1) * k(0) + ds(1, 1) * sol(0), sol(2), 1e-12 * std::abs(ds(1, 1) * sol(0)) + 1e-15);
    }
    // never stiffer than the area average (which takes both half-cells at the same kappa22),
    // softer in D22 by the harmonic against the arithmetic mean
    const Eigen::Matrix3d avg = ws * ds + wn * dn;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> ev((avg - rb.d).topLeftCorner<2, 2>());
    EXPECT_GE(ev.eigenvalues().minCoeff(), -1e-12 * avg(0, 0));
    EXPECT_NEAR(rb.d(1, 1), 1.0 / (ws / ds(1, 1) + wn / dn(1, 1)), 1e-12 * ds(1, 1));
    // what a cross does not carry stays the area average
    EXPECT_DOUBLE_EQ(rb.d(2, 2), avg(2, 2));
  }
  // one laminate on both sides: itself, at any split
  const fetire::RowBending same = fetire::bending_across_row(ds, ls, 0.3, ds, ls, 0.7);
  expect_near(same.d, ds, 1e-12 * max_abs(ds), "D, one laminate");
  expect_near(same.loss, ls, 1e-12 * max_abs(ls), "loss, one laminate");
  EXPECT_THROW(fetire::bending_across_row(ds, ls, 0.3, dn, ln, 0.6), ftire::InputError);
  EXPECT_THROW(fetire::bending_across_row(ds, ls, -0.1, dn, ln, 1.1), ftire::InputError);
  EXPECT_THROW(fetire::bending_across_row(Eigen::Matrix3d::Zero(), ls, 0.5, dn, ln, 0.5), ftire::InputError);
}
