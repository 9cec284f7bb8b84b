// The assumed-strain membrane quad (fetire::MembraneQuad, fetire/shell_elements.h): finite-
// difference derivatives, rigid-body invariance, the membrane patch test (parallelograms: any A;
// any plane quad: the strain itself; isotropic A: the energy), the absence of hourglass modes,
// and an annulus with radial cords in torsion against the analytic torsional stiffness, where
// the triangle split (membrane_quad_triangles) locks.
//
// Typical values (passenger-car tire shell, element size L = 20 mm):
//   rubber          A11 = A22 = 13.3 kN/m, A12 = 6.67 kN/m = 2 A66 (E h = 10 kN/m, nu 0.5)
//   carcass ply     radial cords: A22 = 3 MN/m along the cords, A11 = 12 kN/m,
//                   A12 = 6 kN/m, A66 = 3 kN/m (A22 / A66 = 1e3, A12 != A66)
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "fetire/fe_model.h"
#include "fetire/laminate.h"
#include "fetire/mesh.h"
#include "fetire/shell_elements.h"
#include "fetire/tire_design.h"
#include "ftire/error.h"

namespace {

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using fetire::MembraneQuad;
using Quad = MembraneQuad::Positions;

constexpr double kPi = std::numbers::pi;
constexpr double kL = 0.02;  // element size [m]

Matrix3d voigt(double a11, double a22, double a12, double a66, double a16 = 0, double a26 = 0) {
  Matrix3d a;
  a << a11, a12, a16, a12, a22, a26, a16, a26, a66;
  return a;
}

Matrix3d rubber_a() { return voigt(1.0e4 / 0.75, 1.0e4 / 0.75, 0.5e4 / 0.75, 1.0e4 / 3.0); }
Matrix3d carcass_a() { return voigt(1.2e4, 3.0e6, 6.0e3, 3.0e3); }
// a smeared bead core (the default design's bead region): hoop 1300 x shear
Matrix3d bead_core_a() { return voigt(2.2e8, 3.9e6, 3.0e5, 1.7e5); }
// a cord laminate turned by 30 deg: A16, A26 != 0
Matrix3d cord_a_rotated() {
  return fetire::rotated_stiffness(voigt(2.0e7, 3.0e4, 1.5e4, 5.0e3), 30.0 * kPi / 180.0);
}

Matrix2d mat2(double a, double b, double c, double d) {
  Matrix2d m;
  m << a, b, c, d;
  return m;
}

struct Random {
  std::mt19937 gen{20240917u};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  Vector3d vector(double half_width) {
    return {uniform(-half_width, half_width), uniform(-half_width, half_width), uniform(-half_width, half_width)};
  }
  Matrix3d rotation() {  // uniform on SO(3)
    std::normal_distribution<double> nd;
    Eigen::Quaterniond q(nd(gen), nd(gen), nd(gen), nd(gen));
    return q.normalized().toRotationMatrix();
  }
};

Quad stack(const std::array<Vector3d, 4>& p) {
  Quad x;
  for (int a = 0; a < 4; ++a) x.segment<3>(3 * a) = p[static_cast<size_t>(a)];
  return x;
}

Quad rigid(const Quad& x, const Matrix3d& r, const Vector3d& t) {
  Quad y;
  for (int a = 0; a < 4; ++a) y.segment<3>(3 * a) = r * x.segment<3>(3 * a) + t;
  return y;
}

// a plane quad in the (x, y) plane from 2D corners in the kMembraneQuadCorners order
Quad plane_quad(const std::array<Vector2d, 4>& c) {
  std::array<Vector3d, 4> p;
  for (size_t a = 0; a < 4; ++a) p[a] = Vector3d(c[a].x(), c[a].y(), 0.0);
  return stack(p);
}
Quad rectangle() { return plane_quad({{{0, 0}, {kL, 0}, {0, 0.7 * kL}, {kL, 0.7 * kL}}}); }
Quad parallelogram() {
  return plane_quad({{{0, 0}, {kL, 0.2 * kL}, {0.4 * kL, 0.8 * kL}, {1.4 * kL, 1.0 * kL}}});
}
// an isosceles trapezoid as on the tire (edges 0-1 and 2-3 parallel, 2-3 longer)
Quad trapezoid() {
  return plane_quad({{{-0.45 * kL, 0}, {0.45 * kL, 0}, {-0.55 * kL, 0.8 * kL}, {0.55 * kL, 0.8 * kL}}});
}
Quad general_convex() {
  return plane_quad({{{0, 0}, {kL, 0.1 * kL}, {-0.2 * kL, 0.9 * kL}, {1.1 * kL, 1.2 * kL}}});
}

// a doubly curved, tire-like surface (as in test_shell_elements.cpp): grid quads on it are
// plane trapezoids; jittered nodes make them warped
Vector3d tire_surface(double s, double y) {
  const double r0 = 0.3;
  const double r = r0 + 0.3 * y - 2.0 * y * y;
  const double th = s / r0;
  return {r * std::sin(th), y, r * std::cos(th)};
}
Quad warped_quad(Random& rnd) {
  const double s0 = rnd.uniform(-0.5, 0.5), y0 = rnd.uniform(-0.05, 0.05);
  const std::array<Vector2d, 4> sy = {{{0, 0}, {1, 0}, {0, 1}, {1, 1}}};
  std::array<Vector3d, 4> p;
  for (size_t a = 0; a < 4; ++a)
    p[a] = tire_surface(s0 + sy[a].x() * kL, y0 + sy[a].y() * kL) + rnd.vector(0.05 * kL);
  return stack(p);
}

// large rigid motion on top of random node displacements of up to 15 % of the element size
Quad deformed(Random& rnd, const Quad& x_ref) {
  Quad x = x_ref;
  for (int i = 0; i < x.size(); ++i) x[i] += rnd.uniform(-0.15, 0.15) * kL;
  return rigid(x, rnd.rotation(), rnd.vector(1.0));
}

// ------------------------------------------------------------------------------------------
// derivatives and invariance

// Central differences with h = 1e-5 L: truncation ~ (h / L)^2 = 1e-10 relative, round-off of
// the energy differences ~ 1e-9 with positions |x| ~ 1 m; 1e-6 leaves room (as for the other
// kernels in test_shell_elements.cpp).
TEST(MembraneQuad, DerivativesMatchFiniteDifferences) {
  Random rnd;
  for (int trial = 0; trial < 20; ++trial) {
    const Quad x_ref = trial % 2 == 0 ? warped_quad(rnd) : rigid(general_convex(), rnd.rotation(), rnd.vector(0.3));
    const MembraneQuad k(x_ref, rnd.vector(1.0), cord_a_rotated());
    const Quad x = deformed(rnd, x_ref);
    const auto res = k.evaluate(x, true);
    const double h = 1e-5 * kL;
    Quad g_fd;
    MembraneQuad::Hessian h_fd;
    for (int i = 0; i < x.size(); ++i) {
      Quad xp = x, xm = x;
      xp[i] += h;
      xm[i] -= h;
      const auto rp = k.evaluate(xp, false), rm = k.evaluate(xm, false);
      g_fd[i] = (rp.energy - rm.energy) / (2 * h);
      h_fd.col(i) = (rp.gradient - rm.gradient) / (2 * h);
    }
    EXPECT_LT((g_fd - res.gradient).norm(), 1e-6 * res.gradient.norm()) << "trial " << trial;
    EXPECT_LT((h_fd - res.hessian).norm(), 1e-6 * res.hessian.norm()) << "trial " << trial;
    EXPECT_LT((res.hessian - res.hessian.transpose()).norm(), 1e-13 * res.hessian.norm());
    const auto lean = k.evaluate(x, false);
    EXPECT_EQ(lean.energy, res.energy);
    EXPECT_EQ(lean.gradient, res.gradient);
    EXPECT_EQ(lean.hessian.norm(), 0.0);
  }
}

// Positions of order 1 m against element differences of order 1e-2 m cost two digits: energies
// agree to 1e-10, forces and tangents to 1e-9 (relative), as for the other kernels.
TEST(MembraneQuad, RigidBodyMotionStoresNothingAndRotatesTheResponse) {
  Random rnd;
  for (int trial = 0; trial < 20; ++trial) {
    const Quad x_ref = trial % 2 == 0 ? warped_quad(rnd) : rigid(trapezoid(), rnd.rotation(), rnd.vector(0.3));
    const MembraneQuad k(x_ref, rnd.vector(1.0), trial % 3 == 0 ? carcass_a() : cord_a_rotated());
    const Quad x = deformed(rnd, x_ref);
    const auto res = k.evaluate(x, true);
    ASSERT_GT(res.energy, 0.0);

    const Matrix3d r = rnd.rotation();
    const Vector3d t = rnd.vector(1.0);
    const auto moved = k.evaluate(rigid(x, r, t), true);
    EXPECT_NEAR(moved.energy, res.energy, 1e-10 * res.energy);
    MembraneQuad::Gradient g_rot;
    MembraneQuad::Hessian h_rot;
    for (int a = 0; a < 4; ++a) {
      g_rot.segment<3>(3 * a) = r * res.gradient.segment<3>(3 * a);
      for (int b = 0; b < 4; ++b)
        h_rot.block<3, 3>(3 * a, 3 * b) = r * res.hessian.block<3, 3>(3 * a, 3 * b) * r.transpose();
    }
    EXPECT_LT((moved.gradient - g_rot).norm(), 1e-9 * res.gradient.norm());
    EXPECT_LT((moved.hessian - h_rot).norm(), 1e-9 * res.hessian.norm());

    // no net force and no net moment
    Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
    for (int a = 0; a < 4; ++a) {
      const Vector3d f = res.gradient.segment<3>(3 * a);
      force += f;
      moment += (x.segment<3>(3 * a) - x.segment<3>(0)).cross(f);
    }
    EXPECT_LT(force.norm(), 1e-12 * res.gradient.norm());
    EXPECT_LT(moment.norm(), 1e-12 * kL * res.gradient.norm());

    // the reference and a finite rigid motion of it: zero energy and force (to round-off)
    const auto ref = k.evaluate(x_ref, false);
    EXPECT_EQ(ref.energy, 0.0);
    EXPECT_EQ(ref.gradient.norm(), 0.0);
    const auto ref_moved = k.evaluate(rigid(x_ref, r, t), false);
    EXPECT_LT(ref_moved.energy, 1e-18 * res.energy);
    EXPECT_LT(ref_moved.gradient.norm(), 1e-9 * res.gradient.norm());
  }
}

TEST(MembraneQuad, MaterialStiffnessIsTheLinearizedTangentAndLinearInC) {
  Random rnd;
  const Quad x_ref = warped_quad(rnd);
  const MembraneQuad k(x_ref, Vector3d(1, 0, 0), cord_a_rotated());
  // at the reference the resultants vanish: the tangent is all material part
  const auto ref = k.evaluate(x_ref, true);
  const MembraneQuad::Hessian km = k.material_stiffness(x_ref, k.stiffness());
  EXPECT_LT((km - ref.hessian).norm(), 1e-14 * km.norm());
  const Quad x = deformed(rnd, x_ref);
  EXPECT_LT((k.material_stiffness(x, 0.1 * k.stiffness()) - 0.1 * k.material_stiffness(x, k.stiffness())).norm(),
            1e-14 * k.material_stiffness(x, k.stiffness()).norm());
  // material + geometric = tangent: the geometric part vanishes with A -> 0 at fixed strain,
  // so compare with an element whose stiffness is scaled: H(sA) = s M + s G
  const MembraneQuad k2(x_ref, Vector3d(1, 0, 0), 2.0 * cord_a_rotated());
  const auto r1 = k.evaluate(x, true), r2 = k2.evaluate(x, true);
  EXPECT_LT((r2.hessian - 2.0 * r1.hessian).norm(), 1e-13 * r2.hessian.norm());
  EXPECT_GT((r1.hessian - k.material_stiffness(x, k.stiffness())).norm(), 1e-3 * r1.hessian.norm());
}

// ------------------------------------------------------------------------------------------
// patch tests

// Green-Lagrange tensor of a plane deformation gradient f, in the material axes (e1, e2) of one
// Gauss point (reference vectors in the (x, y) plane): [E11, E22, 2 E12]
Vector3d material_strain(const Matrix2d& f, const Vector3d& e1, const Vector3d& e2) {
  const Matrix2d e = 0.5 * (f.transpose() * f - Matrix2d::Identity());
  const Vector2d a = e1.head<2>(), b = e2.head<2>();
  return {a.dot(e * a), b.dot(e * b), 2.0 * a.dot(e * b)};
}

// x = R [F X; 0] + t: a uniform in-plane strain with a large rigid motion on top
Quad strained(const Quad& x_ref, const Matrix2d& f, const Matrix3d& r, const Vector3d& t) {
  Quad x;
  for (int a = 0; a < 4; ++a) {
    Vector3d xf = Vector3d::Zero();
    xf.head<2>() = f * x_ref.segment<2>(3 * a);
    x.segment<3>(3 * a) = r * xf + t;
  }
  return x;
}

struct PatchCase {
  std::string name;
  Matrix3d a;
  double axis_angle_rad;  // material axis 1 against the grid's x axis
  Matrix2d f;             // in-plane deformation gradient
};
void PrintTo(const PatchCase& c, std::ostream* os) { *os << c.name; }
class MembraneQuadPatch : public ::testing::TestWithParam<PatchCase> {};

// A 6 x 5 patch of parallelogram quads (a sheared, unequally spaced grid): every Gauss point
// sees the same eps exactly, so the energy is area eps^T A eps / 2 up to round-off (strains of
// 1e-2 along stiff cords cancel two digits in |x_,eta|^2 - |X_,eta|^2; observed < 1e-14), and
// the interior nodes are in equilibrium against the boundary forces.
TEST_P(MembraneQuadPatch, ParallelogramPatchStoresExactlyTheLaminateEnergy) {
  const PatchCase& c = GetParam();
  Random rnd;
  const int nx = 7, ny = 6;
  const std::array<double, 6> hx = {0.02, 0.013, 0.025, 0.017, 0.02, 0.011};
  const std::array<double, 5> hy = {0.015, 0.02, 0.012, 0.018, 0.016};
  const Vector2d skew(0.35, 1.0);  // the grid's second direction (first: x)
  std::vector<Vector3d> nodes(static_cast<size_t>(nx * ny));
  auto id = [&](int i, int j) { return static_cast<size_t>(i + nx * j); };
  double sx = 0.0;
  for (int i = 0; i < nx; ++i) {
    double sy = 0.0;
    for (int j = 0; j < ny; ++j) {
      nodes[id(i, j)] = Vector3d(sx + sy * skew.x(), sy * skew.y(), 0.0);
      if (j + 1 < ny) sy += hy[static_cast<size_t>(j)];
    }
    if (i + 1 < nx) sx += hx[static_cast<size_t>(i)];
  }
  const Vector3d axis1(std::cos(c.axis_angle_rad), std::sin(c.axis_angle_rad), 0.0);
  const Matrix3d r = rnd.rotation();
  const Vector3d t = rnd.vector(1.0);

  double w = 0.0, area = 0.0;
  std::vector<Vector3d> force(nodes.size(), Vector3d::Zero());
  Vector3d eps = Vector3d::Zero();
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const std::array<size_t, 4> qn = {id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)};
      const Quad x_ref = stack({nodes[qn[0]], nodes[qn[1]], nodes[qn[2]], nodes[qn[3]]});
      const MembraneQuad k(x_ref, axis1, c.a);
      const auto res = k.evaluate(strained(x_ref, c.f, r, t), false);
      for (int p = 0; p < 4; ++p) {
        eps = material_strain(c.f, k.axis1(p), k.axis2(p));
        EXPECT_LT((res.strain[static_cast<size_t>(p)] - eps).norm(), 1e-13 * (1.0 + eps.norm()));
        // the axes are the given ones (a parallelogram's meridional lines are parallel)
        EXPECT_LT((k.axis1(p) - axis1).norm(), 1e-14);
      }
      w += res.energy;
      area += k.area_m2();
      for (size_t a = 0; a < 4; ++a) force[qn[a]] += res.gradient.segment<3>(3 * static_cast<int>(a));
    }
  // the patch's area: the sheared grid's
  const double sum_hx = 0.106, sum_hy = 0.081;
  EXPECT_NEAR(area, sum_hx * sum_hy * skew.y(), 1e-15);
  const double w_exact = area * 0.5 * eps.dot(c.a * eps);
  EXPECT_NEAR(w, w_exact, 1e-12 * w_exact);

  double boundary_force = 0.0, interior_force = 0.0;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const bool interior = i > 0 && i < nx - 1 && j > 0 && j < ny - 1;
      double& f = interior ? interior_force : boundary_force;
      f = std::max(f, force[id(i, j)].norm());
    }
  EXPECT_LT(interior_force, 1e-11 * boundary_force);
}

INSTANTIATE_TEST_SUITE_P(
    UniformStrains, MembraneQuadPatch,
    ::testing::Values(
        PatchCase{"rubber_uniaxial_large_stretch", rubber_a(), 0.0, mat2(1.6, 0, 0, 0.85)},
        PatchCase{"rubber_shear", rubber_a(), 0.0, mat2(1.0, 0.3, 0, 1.0)},
        PatchCase{"rubber_axes_35deg", rubber_a(), 35 * kPi / 180, mat2(1.3, 0.2, -0.1, 0.9)},
        PatchCase{"carcass_stretch_along_cords", carcass_a(), kPi / 2, mat2(1.02, 0, 0, 1.01)},
        PatchCase{"carcass_shear", carcass_a(), 0.0, mat2(1.0, 0.2, 0.0, 1.0)},
        PatchCase{"carcass_general_axes_20deg", carcass_a(), 20 * kPi / 180, mat2(1.05, 0.1, -0.2, 1.1)},
        PatchCase{"a16_general", cord_a_rotated(), 0.0, mat2(1.1, 0.2, 0.05, 0.95)},
        PatchCase{"a16_axes_-50deg", cord_a_rotated(), -50 * kPi / 180, mat2(1.4, -0.1, 0.3, 1.05)}),
    [](const ::testing::TestParamInfo<PatchCase>& info) {
      std::string n = info.param.name;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// A grid quad of the tire as a chord quad of an annular sector: radii r0 < r1 along y, half
// angle alpha about the y axis, in the x-y plane; corners (i, j), (i+1, j), (i, j+1), (i+1, j+1).
Quad sector(double r0, double r1, double alpha) {
  const double sa = std::sin(alpha), ca = std::cos(alpha);
  return plane_quad({{{-r0 * sa, r0 * ca}, {r0 * sa, r0 * ca}, {-r1 * sa, r1 * ca}, {r1 * sa, r1 * ca}}});
}
// nodes of x_ref moved in-plane: each corner radially by dr and turned about the origin by dpsi
// (its ring's values: corners 0, 1 on ring 0, corners 2, 3 on ring 1)
Quad ring_motion(const Quad& x_ref, const std::array<double, 2>& dr, const std::array<double, 2>& dpsi) {
  Quad x = x_ref;
  for (int a = 0; a < 4; ++a) {
    const Vector2d p = x_ref.segment<2>(3 * a);
    const int ring = a < 2 ? 0 : 1;
    const double r = p.norm() + dr[static_cast<size_t>(ring)], th = std::atan2(p.y(), p.x()) + dpsi[static_cast<size_t>(ring)];
    x.segment<2>(3 * a) = Vector2d(r * std::cos(th), r * std::sin(th));
  }
  return x;
}

// The polar states of a sector quad, for the cord-stiff and the hoop-stiff laminates of the tire
// (radial carcass cords, A22 / A66 = 1000; a bead core, A11 / A66 = 1300) and a rubber:
//  * a uniform expansion (a linear map: every Gauss point the same Green strain, exactly);
//  * a torsion (the two rings turned by different small angles): a pure shear, no strain along
//    the chord (the hoop) nor along the meridional line (the cords), to the second order of the
//    rotation. The Cartesian reading of the natural strains (the exact tensor transform at each
//    Gauss point, whose axes turn by +-omega across the element) put 2 sin(dw) of the shear onto
//    the hoop, dw = omega_p - omega_0 (here 0.07 gamma): with A11 ~ 1e3 A66 in the bead that
//    locked the tire's n >= 1 modes around the circumference (docs/fetire-model.md);
//  * a radial translation of both rings (u = c e_r): hoop strain along the chord, no strain
//    along the meridional line, and no shear on average over the element (the Cartesian
//    reading added E11 sin(dw) at each point).
// Tolerances: round-off for the linear map (1e-13); the second-order terms of a rotation or
// translation of 1e-5 against its first-order strain (ratio 1e-5 expected, 1e-4 allowed).
TEST(MembraneQuadPatch, SectorQuadReproducesThePolarStatesExactly) {
  const Matrix3d bead = bead_core_a();
  for (const Quad& x_ref : {sector(0.3, 0.32, kPi / 72), sector(0.2, 0.3, 7.0 * kPi / 180)})
    for (const Matrix3d& a : {carcass_a(), bead, rubber_a()}) {
      const Vector2d c = 0.25 * (x_ref.segment<2>(0) + x_ref.segment<2>(3) + x_ref.segment<2>(6) + x_ref.segment<2>(9));
      const Vector3d axis1(-c.y(), c.x(), 0.0);  // normal to the meridional line at the centre
      const MembraneQuad k(x_ref, axis1, a);
      // uniform expansion by 1 %
      const auto rx = k.evaluate(strained(x_ref, mat2(1.01, 0, 0, 1.01), Matrix3d::Identity(), Vector3d::Zero()), false);
      const double e = 0.01 + 0.5 * 0.01 * 0.01;
      for (const Vector3d& eps : rx.strain) EXPECT_LT((eps - Vector3d(e, e, 0.0)).norm(), 1e-13);
      // torsion: ring 1 turned by 1e-5 against ring 0
      const auto rt = k.evaluate(ring_motion(x_ref, {0.0, 0.0}, {0.0, 1e-5}), false);
      for (const Vector3d& eps : rt.strain) {
        ASSERT_GT(std::abs(eps(2)), 1e-7);
        EXPECT_LT(std::abs(eps(0)), 1e-4 * std::abs(eps(2))) << "hoop strain from torsion";
        EXPECT_LT(std::abs(eps(1)), 1e-4 * std::abs(eps(2))) << "cord strain from torsion";
      }
      // radial translation of both rings by 1e-5 of the radius; the assumed shear (h for u3)
      // leaves a shear odd in xi of about alpha / 2 E11 (not a linear field), zero on average
      const auto rr = k.evaluate(ring_motion(x_ref, {3e-6, 3e-6}, {0.0, 0.0}), false);
      const double alpha = std::atan2(x_ref(3) - x_ref(0), 2.0 * x_ref(1));
      double mean_shear = 0.0;
      for (const Vector3d& eps : rr.strain) {
        ASSERT_GT(eps(0), 1e-6);
        EXPECT_LT(std::abs(eps(1)), 1e-4 * eps(0));
        EXPECT_LT(std::abs(eps(2)), alpha * eps(0)) << "shear from a radial translation";
        mean_shear += 0.25 * eps(2);
      }
      EXPECT_LT(std::abs(mean_shear), 1e-4 * rr.strain[0](0));
    }
}

// Uniform (Cartesian) strain on a trapezoid or a general convex quad, where the angle between
// the chord and the meridional line varies across the element (by dw at a Gauss point against
// the centre): the strain at each Gauss point is the uniform tensor up to about 2 sin|dw| |eps|
// (the polar reading above exchanges shear and hoop strain at that order), which vanishes as
// the mesh is refined on a smooth surface (dw = 2 pi / n_circ / (2 sqrt 3) = 1.4 deg on the
// default 72 around); on a parallelogram (dw = 0) it is exact (the patch test above). Asserted:
// the error below 2.5 sin|dw| |eps| at every point (observed up to 2.2 for large shears of the
// general quad); and the isotropic energy within 2 sin(dw_max) of the exact value with the
// exact area (observed 0.7 % at dw = 4 deg).
TEST(MembraneQuadPatch, UniformStrainOnATrapezoidToTheOrderOfItsAngleVariation) {
  Random rnd;
  const std::array<Matrix2d, 3> fs = {mat2(1.3, 0.2, -0.1, 0.9), mat2(1.02, 0.15, 0.05, 1.2),
                                      mat2(0.9, -0.3, 0.25, 1.1)};
  for (const Quad& x_ref : {trapezoid(), general_convex(), sector(0.3, 0.32, kPi / 72)})
    for (const Matrix2d& f : fs) {
      const Matrix3d r = rnd.rotation();
      const Vector3d t = rnd.vector(1.0);
      const Quad x = strained(x_ref, f, r, t);
      // the chord / meridional-line angle at each Gauss point and at the centre
      const auto corner = [&](int a) { return Vector3d(x_ref.segment<3>(3 * a)); };
      const Vector3d u1 = 0.25 * (-corner(0) + corner(1) - corner(2) + corner(3));
      const Vector3d u2 = 0.25 * (-corner(0) - corner(1) + corner(2) + corner(3));
      const Vector3d u3 = 0.25 * (corner(0) - corner(1) - corner(2) + corner(3));
      const double w0 = std::acos(u1.normalized().dot(u2.normalized()));
      const MembraneQuad kc(x_ref, Vector3d(1, 0.2, 0), cord_a_rotated());
      const auto rc = kc.evaluate(x, false);
      double dw_max = 0.0;
      for (int p = 0; p < 4; ++p) {
        const Vector2d g = MembraneQuad::gauss_point(p);
        const Vector3d vv = u1 + g.y() * u3, tt = u2 + g.x() * u3;
        const double dw = std::abs(std::acos(vv.normalized().dot(tt.normalized())) - w0);
        dw_max = std::max(dw_max, dw);
        const Vector3d eps = material_strain(f, kc.axis1(p), kc.axis2(p));
        EXPECT_LT((rc.strain[static_cast<size_t>(p)] - eps).norm(), 2.5 * std::sin(dw) * eps.norm() + 1e-13)
            << "point " << p << ", dw " << dw;
      }
      const MembraneQuad ki(x_ref, Vector3d(1, 0.2, 0), rubber_a());
      const Vector3d eps = material_strain(f, Vector3d(1, 0, 0), Vector3d(0, 1, 0));
      const Vector2d d30 = x_ref.segment<2>(9) - x_ref.segment<2>(0), d21 = x_ref.segment<2>(6) - x_ref.segment<2>(3);
      const double area = 0.5 * std::abs(d30.x() * d21.y() - d30.y() * d21.x());
      EXPECT_NEAR(ki.area_m2(), area, 1e-14 * area);
      const double w_exact = area * 0.5 * eps.dot(rubber_a() * eps);
      EXPECT_NEAR(ki.evaluate(x, false).energy, w_exact, 2.0 * std::sin(dw_max) * w_exact + 1e-15);
    }
}

// A warped quad (corners off the plane by +-delta, z = delta xi eta): the reference stores
// nothing (tested above); an in-plane uniform map x = (F X, z) is reproduced only up to terms of
// second order in the warp. This records it: the largest strain error over the Gauss points,
// relative to |eps|, is about 4 (delta / L)^2 (observed 1.0e-2 at delta = 0.05 L) and drops by
// a factor of 4 when delta halves.
double warped_strain_error(double delta, Random& rnd) {
  double worst = 0.0;
  for (int trial = 0; trial < 10; ++trial) {
    Quad x_ref = rectangle();
    x_ref[2] += delta, x_ref[5] -= delta, x_ref[8] -= delta, x_ref[11] += delta;
    const MembraneQuad k(x_ref, Vector3d(1, 0, 0), rubber_a());
    const Matrix2d f = mat2(1.0 + rnd.uniform(-0.05, 0.05), rnd.uniform(-0.05, 0.05), rnd.uniform(-0.05, 0.05),
                            1.0 + rnd.uniform(-0.05, 0.05));
    Quad x = x_ref;
    for (int a = 0; a < 4; ++a) x.segment<2>(3 * a) = f * x_ref.segment<2>(3 * a);
    const auto res = k.evaluate(x, false);
    const Vector3d eps = material_strain(f, Vector3d(1, 0, 0), Vector3d(0, 1, 0));
    for (int p = 0; p < 4; ++p) worst = std::max(worst, (res.strain[static_cast<size_t>(p)] - eps).norm() / eps.norm());
  }
  return worst;
}

TEST(MembraneQuadPatch, WarpedQuadReproducesUniformStrainToTheOrderOfTheWarp) {
  Random rnd1, rnd2, rnd3;
  const double e1 = warped_strain_error(0.05 * kL, rnd1);
  const double e2 = warped_strain_error(0.025 * kL, rnd2);
  const double e0 = warped_strain_error(0.0, rnd3);
  std::printf("warped quad, relative strain error: delta/L = 0.05: %.3e, 0.025: %.3e, 0: %.3e\n", e1, e2, e0);
  EXPECT_LT(e0, 1e-13);
  EXPECT_LT(e1, 0.02);
  EXPECT_GT(e1 / e2, 3.5);
}

// ------------------------------------------------------------------------------------------
// no hourglass modes

// eigenvalues of the reference tangent (symmetric), ascending
Eigen::VectorXd eigenvalues(const Eigen::MatrixXd& h) { return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(h).eigenvalues(); }

// A single free plane quad at its reference: the in-plane 8 x 8 tangent has exactly 3 zero
// eigenvalues (two translations, one rotation) and 5 positive ones, so there is no hourglass
// mode; with the out-of-plane DOFs (12 x 12) there are 7: the 6 rigid motions and the
// inextensional out-of-plane twist w ~ xi eta, which no membrane stiffens at zero stress (the
// bending elements carry it; under tension the stress stiffness does, checked below).
// "Zero" is < 1e-10 of the largest eigenvalue (round-off: observed < 3e-16 of it); the smallest
// non-zero one must be > 1e-6 of the largest (observed: ~ 1e-3 = A66 / A22 with the carcass
// ply, > 0.1 with rubber; an hourglass mode would sit at round-off).
TEST(MembraneQuad, NoHourglassModesOnASingleFreeQuad) {
  for (const Quad& x_ref : {rectangle(), parallelogram(), trapezoid(), general_convex()})
    for (const Matrix3d& a : {carcass_a(), rubber_a()}) {
      const MembraneQuad k(x_ref, Vector3d(1, 0, 0), a);
      const MembraneQuad::Hessian h = k.evaluate(x_ref, true).hessian;
      Eigen::Matrix<double, 8, 8> hp;
      for (int a1 = 0; a1 < 4; ++a1)
        for (int b1 = 0; b1 < 4; ++b1) hp.block<2, 2>(2 * a1, 2 * b1) = h.block<2, 2>(3 * a1, 3 * b1);
      const Eigen::VectorXd ev = eigenvalues(hp);
      const double top = ev(7);
      for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(ev(i)), 1e-10 * top) << "in-plane eigenvalue " << i;
      EXPECT_GT(ev(3), 1e-6 * top) << "hourglass mode: smallest deforming eigenvalue " << ev(3) / top;
      const Eigen::VectorXd ev12 = eigenvalues(h);
      for (int i = 0; i < 7; ++i) EXPECT_LT(std::abs(ev12(i)), 1e-10 * top);
      EXPECT_GT(ev12(7), 1e-6 * top);
    }
}

// Under an equibiaxial pre-stretch the stress stiffness holds the out-of-plane twist
// w = (1, -1, -1, 1) (xi eta at the corners): its second variation is positive, the membrane
// analogue of a drum skin, for both laminates and all plane shapes.
TEST(MembraneQuad, StressStiffnessHoldsTheOutOfPlaneTwistUnderTension) {
  for (const Quad& x_ref : {rectangle(), trapezoid(), general_convex()})
    for (const Matrix3d& a : {carcass_a(), rubber_a()}) {
      const MembraneQuad k(x_ref, Vector3d(1, 0, 0), a);
      const Quad x = strained(x_ref, mat2(1.01, 0, 0, 1.01), Matrix3d::Identity(), Vector3d::Zero());
      const MembraneQuad::Hessian h = k.evaluate(x, true).hessian;
      MembraneQuad::Gradient w = MembraneQuad::Gradient::Zero();
      w[2] = 1, w[5] = -1, w[8] = -1, w[11] = 1;
      EXPECT_GT(w.dot(h * w), 0.0);
    }
}

// ------------------------------------------------------------------------------------------
// annulus in torsion with radial cords

// A flat annulus r_i <= r <= r_o, cords radial (axis 2 = meridional = radial), inner edge
// fixed, outer edge turned by a small angle Phi. Polar orthotropy, u_theta = r phi(r), u_r = 0:
// eps_rr = eps_tt = 0, gamma = r phi'; moment equilibrium of a ring d(2 pi r^2 N_rt)/dr = 0 gives
// N_rt = T / (2 pi r^2) = A66 gamma, so phi' = T / (2 pi A66 r^3) and
//   Phi = T (1/r_i^2 - 1/r_o^2) / (4 pi A66),   k = T / Phi = 4 pi A66 r_i^2 r_o^2 / (r_o^2 - r_i^2).
// Only A66 enters; the cord stiffness A22 must not. The FE value is k_h = 2 W / Phi^2 from the
// linear solution at the reference tangent (in-plane DOFs).
struct AnnulusResult {
  double k_h = 0.0;
  double k_exact = 0.0;
  double error() const { return k_h / k_exact - 1.0; }
};

enum class Membrane { kQuad, kTriangles };

AnnulusResult annulus_torsion(int n_circ, int n_rad, const Matrix3d& a, Membrane membrane) {
  const double ri = 0.2, ro = 0.3, phi = 1e-3;
  const int n_ring = n_rad + 1;
  auto id = [&](int i, int j) { return ((i % n_circ + n_circ) % n_circ) * n_ring + j; };
  auto pos = [&](int i, int j) {
    const double r = ri + (ro - ri) * j / n_rad, th = 2 * kPi * i / n_circ;
    return Vector3d(r * std::cos(th), r * std::sin(th), 0.0);
  };
  const int n_nodes = n_circ * n_ring;
  // in-plane DOFs 2 per node
  std::vector<Eigen::Triplet<double>> trip;
  auto add = [&](const std::vector<int>& nodes, const Eigen::MatrixXd& h) {
    const int n = static_cast<int>(nodes.size());
    for (int p = 0; p < n; ++p)
      for (int q = 0; q < n; ++q)
        for (int c1 = 0; c1 < 2; ++c1)
          for (int c2 = 0; c2 < 2; ++c2)
            trip.emplace_back(2 * nodes[static_cast<size_t>(p)] + c1, 2 * nodes[static_cast<size_t>(q)] + c2,
                              h(3 * p + c1, 3 * q + c2));
  };
  for (int i = 0; i < n_circ; ++i)
    for (int j = 0; j < n_rad; ++j) {
      const std::vector<int> nodes = {id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)};
      const Quad x_ref = stack({pos(i, j), pos(i + 1, j), pos(i, j + 1), pos(i + 1, j + 1)});
      const double thc = 2 * kPi * (i + 0.5) / n_circ;
      const Vector3d e1(-std::sin(thc), std::cos(thc), 0.0);
      if (membrane == Membrane::kQuad) {
        add(nodes, MembraneQuad(x_ref, e1, a).evaluate(x_ref, true).hessian);
      } else {
        const auto tris = fetire::membrane_quad_triangles(x_ref, e1, a);
        for (size_t t = 0; t < 4; ++t) {
          fetire::MembraneTriangle::Positions xt;
          std::vector<int> tn;
          for (size_t c = 0; c < 3; ++c) {
            const int corner = fetire::kMembraneQuadCorners[t][c];
            xt.segment<3>(3 * static_cast<int>(c)) = x_ref.segment<3>(3 * corner);
            tn.push_back(nodes[static_cast<size_t>(corner)]);
          }
          add(tn, tris[t].evaluate(xt, true).hessian);
        }
      }
    }
  Eigen::SparseMatrix<double> k(2 * n_nodes, 2 * n_nodes);
  k.setFromTriplets(trip.begin(), trip.end());

  // prescribed: ring 0 at rest, ring n_rad turned by phi (u = phi z x X); free: the rest
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * n_nodes);
  std::vector<int> free_dof, map(static_cast<size_t>(2 * n_nodes), -1);
  for (int i = 0; i < n_circ; ++i)
    for (int j = 0; j < n_ring; ++j) {
      const int n = id(i, j);
      if (j == n_rad) {
        const Vector3d x = pos(i, j);
        u(2 * n) = -phi * x.y();
        u(2 * n + 1) = phi * x.x();
      } else if (j > 0) {
        for (int c = 0; c < 2; ++c) {
          map[static_cast<size_t>(2 * n + c)] = static_cast<int>(free_dof.size());
          free_dof.push_back(2 * n + c);
        }
      }
    }
  const int nf = static_cast<int>(free_dof.size());
  std::vector<Eigen::Triplet<double>> tf;
  Eigen::VectorXd rhs = -(k * u);
  Eigen::VectorXd bf(nf);
  for (int i = 0; i < nf; ++i) bf(i) = rhs(free_dof[static_cast<size_t>(i)]);
  for (int c = 0; c < k.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(k, c); it; ++it) {
      const int r = map[static_cast<size_t>(it.row())], cc = map[static_cast<size_t>(it.col())];
      if (r >= 0 && cc >= 0) tf.emplace_back(r, cc, it.value());
    }
  Eigen::SparseMatrix<double> kf(nf, nf);
  kf.setFromTriplets(tf.begin(), tf.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(kf);
  const Eigen::VectorXd uf = ldlt.solve(bf);
  for (int i = 0; i < nf; ++i) u(free_dof[static_cast<size_t>(i)]) = uf(i);
  const double w = 0.5 * u.dot(k * u);

  AnnulusResult res;
  res.k_h = 2.0 * w / (phi * phi);
  res.k_exact = 4 * kPi * a(2, 2) * ri * ri * ro * ro / (ro * ro - ri * ri);
  return res;
}

// The quad converges to the analytic stiffness at second order (observed +5.1e-3, +1.3e-3,
// +3.2e-4 at 36 x 4, 72 x 8, 144 x 16) and is within 2 % at 72 x 8 (asserted); the triangle split
// of the same mesh locks (observed +190 %; asserted > +50 %).
TEST(MembraneQuadAnnulus, TorsionWithRadialCordsConvergesToTheAnalyticStiffness) {
  const Matrix3d a = carcass_a();
  const AnnulusResult coarse = annulus_torsion(36, 4, a, Membrane::kQuad);
  const AnnulusResult mid = annulus_torsion(72, 8, a, Membrane::kQuad);
  const AnnulusResult fine = annulus_torsion(144, 16, a, Membrane::kQuad);
  const AnnulusResult tri = annulus_torsion(72, 8, a, Membrane::kTriangles);
  RecordProperty("quad_error_36x4", std::to_string(coarse.error()));
  RecordProperty("quad_error_72x8", std::to_string(mid.error()));
  RecordProperty("quad_error_144x16", std::to_string(fine.error()));
  RecordProperty("triangle_error_72x8", std::to_string(tri.error()));
  std::printf("annulus torsion, k_exact = %.6g N m/rad: quad error 36x4 %+.3e, 72x8 %+.3e, 144x16 %+.3e; "
              "triangles 72x8 %+.3e\n",
              mid.k_exact, coarse.error(), mid.error(), fine.error(), tri.error());
  EXPECT_LT(std::abs(mid.error()), 0.02);
  // second order: halving h in both directions cuts the error by ~4 (> 3.5 required)
  EXPECT_GT(std::abs(coarse.error()) / std::abs(mid.error()), 3.5);
  EXPECT_GT(std::abs(mid.error()) / std::abs(fine.error()), 3.5);
  EXPECT_GT(tri.error(), 0.5);
}

// The same for isotropic rubber (no locking for either, the quad still second order).
TEST(MembraneQuadAnnulus, TorsionOfARubberAnnulus) {
  const AnnulusResult mid = annulus_torsion(72, 8, rubber_a(), Membrane::kQuad);
  const AnnulusResult fine = annulus_torsion(144, 16, rubber_a(), Membrane::kQuad);
  EXPECT_LT(std::abs(mid.error()), 0.02);
  EXPECT_GT(std::abs(mid.error()) / std::abs(fine.error()), 3.5);
}

// A hoop-stiff annulus (the default design's bead core: A11 = 1300 A66, A22 = 23 A66): in torsion
// the hoop strain of the continuum is zero, so again only A66 enters. The polar reading of the
// quad's natural strains keeps the hoop free in torsion; the Cartesian reading it replaced put
// 2 sin(dw) of the shear on the hoop and locked: +328 % / +82 % / +20.5 % at 36 x 4 / 72 x 8 /
// 144 x 16 (measured with it, 2026-12-18; now -0.51 / -0.13 / -0.03 %, the radial-cord
// annulus's figures). Asserted: within 1 % at 72 x 8 and second order.
TEST(MembraneQuadAnnulus, TorsionOfAHoopStiffAnnulusDoesNotLock) {
  const Matrix3d bead = bead_core_a();
  const AnnulusResult coarse = annulus_torsion(36, 4, bead, Membrane::kQuad);
  const AnnulusResult mid = annulus_torsion(72, 8, bead, Membrane::kQuad);
  const AnnulusResult fine = annulus_torsion(144, 16, bead, Membrane::kQuad);
  std::printf("hoop-stiff annulus torsion: quad error 36x4 %+.3e, 72x8 %+.3e, 144x16 %+.3e\n", coarse.error(),
              mid.error(), fine.error());
  EXPECT_LT(std::abs(mid.error()), 0.01);
  EXPECT_GT(std::abs(coarse.error()) / std::abs(mid.error()), 3.5);
  EXPECT_GT(std::abs(mid.error()) / std::abs(fine.error()), 3.5);
}

// ------------------------------------------------------------------------------------------
// the membrane option of FeModel

// The coarse 205/55 R16 model (16 x 9 shell nodes) with either membrane: the element counts,
// and, at a randomly perturbed state, the fixed-pattern tangent and loss stiffness equal the
// triplet ones bit for bit (same products, same order), and the internal force is the energy
// gradient (central differences on a few DOFs, h = 1e-7 m: relative error ~ 1e-7 expected,
// 1e-5 allowed).
TEST(FeModelMembrane, BothOptionsAssembleConsistently) {
  const fetire::TireDesign d = fetire::load_tire_design(std::string(FTIRE_SOURCE_DIR) + "/designs/205_55R16/design.yaml");
  fetire::MeshSettings ms = d.mesh;
  ms.n_circ = 16;
  ms.n_mer = 9;
  const fetire::TireMesh mesh = fetire::build_mesh(d, ms);
  const int n_quads = static_cast<int>(mesh.quads.size());
  for (const auto kind : {fetire::MembraneElement::kQuadAssumedStrain, fetire::MembraneElement::kTriangles}) {
    fetire::FeModelOptions o;
    o.membrane = kind;
    const fetire::FeModel m(d, mesh, o);
    const bool quad = kind == fetire::MembraneElement::kQuadAssumedStrain;
    EXPECT_EQ(m.counts().membrane_quads, quad ? n_quads : 0);
    EXPECT_EQ(m.counts().membrane_triangles, quad ? 0 : 4 * n_quads);

    std::mt19937 gen(11u);
    std::uniform_real_distribution<double> uni(-1e-3, 1e-3);
    Eigen::VectorXd u(m.dof());
    for (int i = 0; i < m.dof(); ++i) u[i] = uni(gen);
    const Eigen::VectorXd x = m.positions(u);
    fetire::InternalEvaluation ev, ev_fast;
    m.evaluate_internal(x, true, ev);
    fetire::SparseMatrix k_fast, k_trip(m.dof(), m.dof());
    ASSERT_TRUE(m.assemble_tangent(x, k_fast, &ev_fast));
    k_trip.setFromTriplets(ev.tangent.begin(), ev.tangent.end());
    EXPECT_EQ(ev_fast.energy_j, ev.energy_j);
    EXPECT_EQ((ev_fast.force - ev.force).lpNorm<Eigen::Infinity>(), 0.0);
    EXPECT_EQ((Eigen::MatrixXd(k_fast) - Eigen::MatrixXd(k_trip)).lpNorm<Eigen::Infinity>(), 0.0);
    fetire::Triplets lt;
    m.loss_stiffness(x, lt);
    fetire::SparseMatrix l_fast, l_trip(m.dof(), m.dof());
    m.loss_stiffness(x, l_fast);
    l_trip.setFromTriplets(lt.begin(), lt.end());
    EXPECT_GT(l_trip.norm(), 0.0);
    EXPECT_EQ((Eigen::MatrixXd(l_fast) - Eigen::MatrixXd(l_trip)).lpNorm<Eigen::Infinity>(), 0.0);

    const double h = 1e-7;
    for (int i = 0; i < m.dof(); i += m.dof() / 7) {
      Eigen::VectorXd up = u, um = u;
      up[i] += h;
      um[i] -= h;
      fetire::InternalEvaluation ep, em;
      m.evaluate_internal(m.positions(up), false, ep);
      m.evaluate_internal(m.positions(um), false, em);
      EXPECT_NEAR((ep.energy_j - em.energy_j) / (2 * h), ev.force[i], 1e-5 * ev.force.lpNorm<Eigen::Infinity>())
          << "DOF " << i;
    }
  }
}

// ------------------------------------------------------------------------------------------
// bad input

TEST(MembraneQuadInput, DegenerateInputIsRejected) {
  EXPECT_NO_THROW(MembraneQuad(rectangle(), Vector3d::UnitX(), rubber_a()));
  EXPECT_THROW(MembraneQuad(rectangle(), Vector3d::UnitZ(), rubber_a()), ftire::InputError);  // axis normal
  Quad collapsed = rectangle();
  collapsed.segment<3>(9) = collapsed.segment<3>(6);  // corner 3 on corner 2
  EXPECT_THROW(MembraneQuad(collapsed, Vector3d::UnitX(), rubber_a()), ftire::InputError);
  // cyclic numbering (0, 1, 3, 2 as the mesh lists a quad) instead of the grid order: a bow tie
  Quad bowtie = rectangle();
  bowtie.segment<3>(6).swap(bowtie.segment<3>(9));
  EXPECT_THROW(MembraneQuad(bowtie, Vector3d::UnitX(), rubber_a()), ftire::InputError);
  // non-convex (a re-entrant corner)
  const Quad dart = plane_quad({{{0, 0}, {kL, 0}, {0, kL}, {0.2 * kL, 0.2 * kL}}});
  EXPECT_THROW(MembraneQuad(dart, Vector3d::UnitX(), rubber_a()), ftire::InputError);
  Matrix3d unsym = rubber_a();
  unsym(0, 1) *= 1.5;
  EXPECT_THROW(MembraneQuad(rectangle(), Vector3d::UnitX(), unsym), ftire::InputError);
  Quad nan_quad = rectangle();
  nan_quad[4] = std::nan("");
  EXPECT_THROW(MembraneQuad(nan_quad, Vector3d::UnitX(), rubber_a()), ftire::InputError);
}

}  // namespace
