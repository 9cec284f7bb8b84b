// Shell element kernels (fetire/shell_elements.h): derivatives against finite differences,
// rigid-body invariance, the membrane and bending patch tests, and a cantilever strip against
// Euler-Bernoulli beam theory.
//
// Typical values used throughout (passenger-car tire shell, element size L = 20 mm):
//   rubber-like membrane  A11 = A22 = 13.3 kN/m, A12 = 6.67 kN/m = 2 A66 (E h = 10 kN/m, nu 0.5)
//   cord-like membrane    A11 = 20 MN/m, A22 = 30 kN/m, A12 = 15 kN/m, A66 = 5 kN/m
//   bending               D11 = 0.5, D22 = 0.08, D12 = 0.03, D66 = 0.04 N m
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "fetire/laminate.h"
#include "fetire/shell_elements.h"
#include "ftire/error.h"

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using fetire::BendingCross;
using fetire::BendingLine;
using fetire::MembraneTriangle;
using fetire::TwistQuad;

constexpr double kPi = std::numbers::pi;
constexpr double kL = 0.02;  // element size [m]

Matrix3d voigt(double a11, double a22, double a12, double a66, double a16 = 0, double a26 = 0) {
  Matrix3d a;
  a << a11, a12, a16, a12, a22, a26, a16, a26, a66;
  return a;
}

Matrix3d rubber_a() { return voigt(1.0e4 / 0.75, 1.0e4 / 0.75, 0.5e4 / 0.75, 1.0e4 / 3.0); }
Matrix3d cord_a() { return voigt(2.0e7, 3.0e4, 1.5e4, 5.0e3); }
// the cord laminate turned by 30 deg: A16, A26 != 0
Matrix3d cord_a_rotated() { return fetire::rotated_stiffness(cord_a(), 30.0 * kPi / 180.0); }
Matrix3d bending_d() { return voigt(0.5, 0.08, 0.03, 0.04); }

struct Random {
  std::mt19937 gen{20240611u};
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen);
  }
  Vector3d vector(double half_width) {
    return {uniform(-half_width, half_width), uniform(-half_width, half_width),
            uniform(-half_width, half_width)};
  }
  // uniform on SO(3): large rotations included
  Matrix3d rotation() {
    std::normal_distribution<double> nd;
    Eigen::Quaterniond q(nd(gen), nd(gen), nd(gen), nd(gen));
    return q.normalized().toRotationMatrix();
  }
};

// a doubly curved, tire-like reference surface: s circumferential arc length at the crown,
// y meridional; the radius r(y) changes along the meridian, so grid quads are trapezoids.
// e1 x e2 = (d/ds) x (d/dy) points outward (away from the spin axis, the y axis).
Vector3d tire_surface(double s, double y) {
  const double r0 = 0.3;
  const double r = r0 + 0.3 * y - 2.0 * y * y;
  const double th = s / r0;
  return {r * std::sin(th), y, r * std::cos(th)};
}

template <int N>
Eigen::Matrix<double, 3 * N, 1> stack(const std::array<Vector3d, N>& p) {
  Eigen::Matrix<double, 3 * N, 1> x;
  for (int a = 0; a < N; ++a) x.template segment<3>(3 * a) = p[a];
  return x;
}

template <int N>
Eigen::Matrix<double, 3 * N, 1> rigid(const Eigen::Matrix<double, 3 * N, 1>& x, const Matrix3d& r,
                                      const Vector3d& t) {
  Eigen::Matrix<double, 3 * N, 1> y;
  for (int a = 0; a < N; ++a) y.template segment<3>(3 * a) = r * x.template segment<3>(3 * a) + t;
  return y;
}

// ------------------------------------------------------------------------------------------
// one random reference element and deformed states per kernel type

struct MembraneCase {
  using Kernel = MembraneTriangle;
  static Kernel make(Random& rnd, MembraneTriangle::Positions& x_ref) {
    const Matrix3d r0 = rnd.rotation();
    const Vector3d o = rnd.vector(0.3);
    x_ref =
        stack<3>({o, o + r0 * Vector3d(kL, 0.1 * kL, 0), o + r0 * Vector3d(0.3 * kL, 0.9 * kL, 0)});
    return Kernel(x_ref, rnd.vector(1.0), cord_a_rotated(), 0.5);
  }
};

template <int N>
Eigen::Matrix<double, 3 * N, 1> on_surface(Random& rnd, const std::array<Eigen::Vector2d, N>& sy) {
  // random placement on the tire surface, with a small jitter of the grid
  const double s0 = rnd.uniform(-0.5, 0.5);
  const double y0 = rnd.uniform(-0.05, 0.05);
  std::array<Vector3d, N> p;
  for (int a = 0; a < N; ++a)
    p[a] = tire_surface(s0 + sy[a].x() * kL, y0 + sy[a].y() * kL) + rnd.vector(0.05 * kL);
  return stack<N>(p);
}

struct CrossCase {
  using Kernel = BendingCross;
  static Kernel make(Random& rnd, BendingCross::Positions& x_ref) {
    x_ref = on_surface<5>(rnd, {{{0, 0}, {-1, 0}, {1.2, 0}, {0, -0.9}, {0, 1}}});
    return Kernel(x_ref, bending_d(), kL * kL);
  }
};

struct LineCase {
  using Kernel = BendingLine;
  static Kernel make(Random& rnd, BendingLine::Positions& x_ref) {
    x_ref = on_surface<5>(rnd, {{{0, -1}, {0, 0}, {0, 1.1}, {-1, 0}, {1, 0}}});
    return Kernel(x_ref, 0.08, kL * kL);
  }
};

struct TwistCase {
  using Kernel = TwistQuad;
  static Kernel make(Random& rnd, TwistQuad::Positions& x_ref) {
    x_ref = on_surface<4>(rnd, {{{0, 0}, {1, 0}, {0, 1}, {1, 1}}});
    return Kernel(x_ref, bending_d());
  }
};

// large rotation + translation of the reference with random node displacements of up to
// 15 % of the element size: strains and curvature changes of order 0.1 and 10 1/m
template <class Pos>
Pos deformed(Random& rnd, const Pos& x_ref) {
  Pos x = x_ref;
  for (int i = 0; i < x.size(); ++i) x[i] += rnd.uniform(-0.15, 0.15) * kL;
  constexpr int n = Pos::RowsAtCompileTime / 3;
  return rigid<n>(x, rnd.rotation(), rnd.vector(1.0));
}

template <class Case>
class ShellKernel : public ::testing::Test {};
using KernelCases = ::testing::Types<MembraneCase, CrossCase, LineCase, TwistCase>;
TYPED_TEST_SUITE(ShellKernel, KernelCases);

// Central differences with step h = 1e-5 L: truncation error ~ (h / L)^2 = 1e-10 relative;
// round-off of the energy differences ~ eps (|x| / L) (L / h) ~ 1e-9 with positions |x| ~ 1 m
// (observed: below 1e-8). 1e-6 leaves two decades for unlucky states.
TYPED_TEST(ShellKernel, DerivativesMatchFiniteDifferences) {
  using Kernel = typename TypeParam::Kernel;
  using Pos = typename Kernel::Positions;
  Random rnd;
  for (int trial = 0; trial < 20; ++trial) {
    Pos x_ref;
    const Kernel k = TypeParam::make(rnd, x_ref);
    const Pos x = deformed(rnd, x_ref);
    const auto res = k.evaluate(x, true);
    const double h = 1e-5 * kL;
    Pos g_fd;
    typename Kernel::Hessian h_fd;
    for (int i = 0; i < x.size(); ++i) {
      Pos xp = x, xm = x;
      xp[i] += h;
      xm[i] -= h;
      const auto rp = k.evaluate(xp, false);
      const auto rm = k.evaluate(xm, false);
      g_fd[i] = (rp.energy - rm.energy) / (2 * h);
      h_fd.col(i) = (rp.gradient - rm.gradient) / (2 * h);
    }
    EXPECT_LT((g_fd - res.gradient).norm(), 1e-6 * res.gradient.norm()) << "trial " << trial;
    EXPECT_LT((h_fd - res.hessian).norm(), 1e-6 * res.hessian.norm()) << "trial " << trial;
    // the energy is smooth, so its Hessian is symmetric to round-off
    EXPECT_LT((res.hessian - res.hessian.transpose()).norm(), 1e-13 * res.hessian.norm());
    // evaluate without the Hessian gives the same energy and force and a zero Hessian
    const auto lean = k.evaluate(x, false);
    EXPECT_EQ(lean.energy, res.energy);
    EXPECT_EQ(lean.gradient, res.gradient);
    EXPECT_EQ(lean.hessian.norm(), 0.0);
  }
}

// Positions of order 1 m against element differences of order 1e-3 m cost three digits, so
// energies agree to 1e-10 and forces and tangents to 1e-9 (relative).
TYPED_TEST(ShellKernel, RigidBodyMotionInvariance) {
  using Kernel = typename TypeParam::Kernel;
  using Pos = typename Kernel::Positions;
  constexpr int n = Kernel::kNodes;
  Random rnd;
  for (int trial = 0; trial < 20; ++trial) {
    Pos x_ref;
    const Kernel k = TypeParam::make(rnd, x_ref);
    const Pos x = deformed(rnd, x_ref);
    const auto res = k.evaluate(x, true);
    ASSERT_GT(res.energy, 0.0);

    const Matrix3d r = rnd.rotation();
    const Vector3d t = rnd.vector(1.0);
    const auto moved = k.evaluate(rigid<n>(x, r, t), true);
    EXPECT_NEAR(moved.energy, res.energy, 1e-10 * res.energy);
    typename Kernel::Gradient g_rot;
    typename Kernel::Hessian h_rot;
    for (int a = 0; a < n; ++a) {
      g_rot.template segment<3>(3 * a) = r * res.gradient.template segment<3>(3 * a);
      for (int b = 0; b < n; ++b)
        h_rot.template block<3, 3>(3 * a, 3 * b) =
            r * res.hessian.template block<3, 3>(3 * a, 3 * b) * r.transpose();
    }
    EXPECT_LT((moved.gradient - g_rot).norm(), 1e-9 * res.gradient.norm());
    EXPECT_LT((moved.hessian - h_rot).norm(), 1e-9 * res.hessian.norm());

    // a translation and a rotation do no work: sum_a f_a = 0 and sum_a (x_a - c) x f_a = 0
    Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
    const Vector3d c = x.template segment<3>(0);
    for (int a = 0; a < n; ++a) {
      const Vector3d f = res.gradient.template segment<3>(3 * a);
      force += f;
      moment += (x.template segment<3>(3 * a) - c).cross(f);
    }
    EXPECT_LT(force.norm(), 1e-12 * res.gradient.norm());
    EXPECT_LT(moment.norm(), 1e-12 * kL * res.gradient.norm());

    // the reference state and its rigid motions store nothing and push nothing: against the
    // energy and force of the deformed state, round-off of the strains and curvatures (~1e-13
    // of their deformed values) allows 1e-18 in energy and 1e-9 in force
    const auto ref = k.evaluate(x_ref, false);
    EXPECT_LT(ref.energy, 1e-18 * res.energy);
    EXPECT_LT(ref.gradient.norm(), 1e-9 * res.gradient.norm());
    const auto ref_moved = k.evaluate(rigid<n>(x_ref, r, t), false);
    EXPECT_LT(ref_moved.energy, 1e-18 * res.energy);
    EXPECT_LT(ref_moved.gradient.norm(), 1e-9 * res.gradient.norm());
  }
}

// ------------------------------------------------------------------------------------------
// material (loss) stiffness

TEST(MembraneTriangle, MaterialStiffnessIsTheLinearizedTangentAndLinearInC) {
  Random rnd;
  MembraneTriangle::Positions x_ref;
  const MembraneTriangle tri = MembraneCase::make(rnd, x_ref);
  // at the reference S = 0, so the tangent is all material part
  const auto ref = tri.evaluate(x_ref, true);
  const MembraneTriangle::Hessian km = tri.material_stiffness(x_ref, tri.stiffness());
  EXPECT_LT((km - ref.hessian).norm(), 1e-14 * km.norm());
  // away from it, the tangent is material + geometric part w A0 (g_a . S g_b) I
  const MembraneTriangle::Positions x = deformed(rnd, x_ref);
  const auto res = tri.evaluate(x, true);
  Eigen::Matrix2d s;
  s << res.resultant(0), res.resultant(2), res.resultant(2), res.resultant(1);
  MembraneTriangle::Hessian kg = MembraneTriangle::Hessian::Zero();
  const auto& g = tri.shape_gradients();
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      kg.block<3, 3>(3 * a, 3 * b) =
          tri.weight() * tri.area_m2() * g.col(a).dot(s * g.col(b)) * Matrix3d::Identity();
  EXPECT_LT((tri.material_stiffness(x, tri.stiffness()) + kg - res.hessian).norm(),
            1e-13 * res.hessian.norm());
  // eta K with a uniform loss factor eta is eta times the material part
  EXPECT_LT((tri.material_stiffness(x, 0.1 * tri.stiffness()) -
             0.1 * tri.material_stiffness(x, tri.stiffness()))
                .norm(),
            1e-14 * km.norm());
}

TEST(BendingElements, MaterialStiffnessEqualsTheTangentAtTheReference) {
  // kappa = 0 there, so the curvature-Hessian term of the tangent vanishes
  Random rnd;
  BendingCross::Positions xc;
  const BendingCross cross = CrossCase::make(rnd, xc);
  EXPECT_LT((cross.material_stiffness(xc, bending_d()) - cross.evaluate(xc, true).hessian).norm(),
            1e-14 * cross.evaluate(xc, true).hessian.norm());
  TwistQuad::Positions xt;
  const TwistQuad twist = TwistCase::make(rnd, xt);
  EXPECT_LT((twist.material_stiffness(xt, bending_d()) - twist.evaluate(xt, true).hessian).norm(),
            1e-14 * twist.evaluate(xt, true).hessian.norm());
  BendingLine::Positions xl;
  const BendingLine line = LineCase::make(rnd, xl);
  EXPECT_LT((line.material_stiffness(xl, 0.08) - line.evaluate(xl, true).hessian).norm(),
            1e-14 * line.evaluate(xl, true).hessian.norm());
}

// ------------------------------------------------------------------------------------------
// a one-sided BendingLine (normal pair = centre, neighbour) assembled over a shared node

TEST(BendingLine, OneSidedNormalAssembledOverASharedNode) {
  // four distinct nodes: line 0-1-2 along the bead row, 3 the meridional neighbour of node 1;
  // slots (0, 1, 2, minus = 1, plus = 3)
  Random rnd;
  std::array<Vector3d, 4> p = {tire_surface(-kL, 0), tire_surface(0, 0), tire_surface(1.1 * kL, 0),
                               tire_surface(0, kL)};
  const std::array<int, 5> slot_node = {0, 1, 2, 1, 3};
  auto slots = [&](const Eigen::Matrix<double, 12, 1>& xn) {
    BendingLine::Positions xs;
    for (int s = 0; s < 5; ++s) xs.segment<3>(3 * s) = xn.segment<3>(3 * slot_node[s]);
    return xs;
  };
  const Eigen::Matrix<double, 12, 1> x_ref = stack<4>(p);
  const BendingLine line(slots(x_ref), 0.5, kL * kL);
  Eigen::Matrix<double, 12, 1> x = x_ref;
  for (int i = 0; i < 12; ++i) x[i] += rnd.uniform(-0.15, 0.15) * kL;

  // scatter-add the slots onto the nodes, as the assembler does
  auto assembled = [&](const Eigen::Matrix<double, 12, 1>& xn, Eigen::Matrix<double, 12, 1>& g,
                       Eigen::Matrix<double, 12, 12>& h) {
    const auto r = line.evaluate(slots(xn), true);
    g.setZero();
    h.setZero();
    for (int a = 0; a < 5; ++a) {
      g.segment<3>(3 * slot_node[a]) += r.gradient.segment<3>(3 * a);
      for (int b = 0; b < 5; ++b)
        h.block<3, 3>(3 * slot_node[a], 3 * slot_node[b]) += r.hessian.block<3, 3>(3 * a, 3 * b);
    }
    return r.energy;
  };
  Eigen::Matrix<double, 12, 1> g, gp, gm, g_fd;
  Eigen::Matrix<double, 12, 12> h, hp, h_fd;
  assembled(x, g, h);
  const double step = 1e-5 * kL;  // as in DerivativesMatchFiniteDifferences
  for (int i = 0; i < 12; ++i) {
    Eigen::Matrix<double, 12, 1> xp = x, xm = x;
    xp[i] += step;
    xm[i] -= step;
    const double wp = assembled(xp, gp, hp);
    const double wm = assembled(xm, gm, hp);
    g_fd[i] = (wp - wm) / (2 * step);
    h_fd.col(i) = (gp - gm) / (2 * step);
  }
  EXPECT_LT((g_fd - g).norm(), 1e-6 * g.norm());
  EXPECT_LT((h_fd - h).norm(), 1e-6 * h.norm());
}

// ------------------------------------------------------------------------------------------
// membrane patch test

// A flat nx x ny grid patch in the (x, y) plane, spacing hx, hy, interior nodes jittered in the
// plane (a constant-strain triangle reproduces a uniform strain on any triangulation).
struct Patch {
  int nx = 0, ny = 0;
  std::vector<Vector3d> nodes;  // node (i, j) at i + nx j
  int id(int i, int j) const { return i + nx * j; }
};

Patch flat_patch(int nx, int ny, double hx, double hy, double jitter, Random& rnd) {
  Patch p;
  p.nx = nx;
  p.ny = ny;
  p.nodes.resize(nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      Vector3d x(i * hx, j * hy, 0.0);
      if (i > 0 && i < nx - 1 && j > 0 && j < ny - 1)
        x += Vector3d(rnd.uniform(-jitter, jitter) * hx, rnd.uniform(-jitter, jitter) * hy, 0);
      p.nodes[p.id(i, j)] = x;
    }
  return p;
}

// corners of quad (i, j) in the kMembraneQuadCorners order
std::array<int, 4> quad_nodes(const Patch& p, int i, int j) {
  return {p.id(i, j), p.id(i + 1, j), p.id(i, j + 1), p.id(i + 1, j + 1)};
}

struct MembranePatchCase {
  std::string name;
  Matrix3d a;
  double axis_angle_rad;  // material axis 1 against the grid's x axis
  Eigen::Matrix2d f;      // in-plane deformation gradient (uniform)
};

void PrintTo(const MembranePatchCase& c, std::ostream* os) { *os << c.name; }

class MembranePatch : public ::testing::TestWithParam<MembranePatchCase> {};

// Every triangle sees the same E exactly, so the sum differs from area eps^T A eps / 2 only by
// round-off: F^T F - I cancels up to two digits at these strains (E11 = 0.01 along stiff cords),
// a few hundred terms are summed; 1e-12 relative (observed: below 5e-14). Interior nodes are in
// equilibrium (the classical patch test) to the same round-off against the boundary forces.
TEST_P(MembranePatch, UniformStrainStoresExactlyTheLaminateEnergy) {
  const MembranePatchCase& c = GetParam();
  Random rnd;
  const double hx = 0.02, hy = 0.015;
  const Patch p = flat_patch(7, 6, hx, hy, 0.2, rnd);
  const Vector3d axis1(std::cos(c.axis_angle_rad), std::sin(c.axis_angle_rad), 0.0);

  // current positions: x = R [F X; 0] + t, a large rigid motion on top of the strain
  const Matrix3d r = rnd.rotation();
  const Vector3d t = rnd.vector(1.0);
  std::vector<Vector3d> x(p.nodes.size());
  for (size_t n = 0; n < x.size(); ++n) {
    Vector3d xf = Vector3d::Zero();
    xf.head<2>() = c.f * p.nodes[n].head<2>();
    x[n] = r * xf + t;
  }

  // E in grid axes, turned into the material axes (e1, e2) = Q
  const Eigen::Matrix2d e_grid = 0.5 * (c.f.transpose() * c.f - Eigen::Matrix2d::Identity());
  Eigen::Matrix2d q;
  q << std::cos(c.axis_angle_rad), -std::sin(c.axis_angle_rad), std::sin(c.axis_angle_rad),
      std::cos(c.axis_angle_rad);
  const Eigen::Matrix2d e_mat = q.transpose() * e_grid * q;
  const Vector3d eps(e_mat(0, 0), e_mat(1, 1), 2.0 * e_mat(0, 1));
  const double area = (p.nx - 1) * hx * (p.ny - 1) * hy;
  const double w_exact = area * 0.5 * eps.dot(c.a * eps);

  double w = 0.0;
  std::vector<Vector3d> force(p.nodes.size(), Vector3d::Zero());
  for (int j = 0; j + 1 < p.ny; ++j)
    for (int i = 0; i + 1 < p.nx; ++i) {
      const std::array<int, 4> qn = quad_nodes(p, i, j);
      Eigen::Matrix<double, 12, 1> x_ref;
      for (int k = 0; k < 4; ++k) x_ref.segment<3>(3 * k) = p.nodes[qn[k]];
      const auto tris = fetire::membrane_quad_triangles(x_ref, axis1, c.a);
      for (int tr = 0; tr < 4; ++tr) {
        MembraneTriangle::Positions xt;
        for (int k = 0; k < 3; ++k)
          xt.segment<3>(3 * k) = x[qn[fetire::kMembraneQuadCorners[tr][k]]];
        const auto res = tris[tr].evaluate(xt, false);
        EXPECT_LT((res.strain - eps).norm(), 1e-13 * (1.0 + eps.norm()));
        w += res.energy;
        for (int k = 0; k < 3; ++k)
          force[qn[fetire::kMembraneQuadCorners[tr][k]]] += res.gradient.segment<3>(3 * k);
      }
    }
  EXPECT_NEAR(w, w_exact, 1e-12 * w_exact);

  double boundary_force = 0.0, interior_force = 0.0;
  for (int j = 0; j < p.ny; ++j)
    for (int i = 0; i < p.nx; ++i) {
      const bool interior = i > 0 && i < p.nx - 1 && j > 0 && j < p.ny - 1;
      double& f = interior ? interior_force : boundary_force;
      f = std::max(f, force[p.id(i, j)].norm());
    }
  EXPECT_LT(interior_force, 1e-11 * boundary_force);
}

Eigen::Matrix2d mat2(double a, double b, double c, double d) {
  Eigen::Matrix2d m;
  m << a, b, c, d;
  return m;
}

INSTANTIATE_TEST_SUITE_P(
    UniformStrains, MembranePatch,
    ::testing::Values(
        // rubber-like A12 = 2 A66: not reachable by a central-force network (Cauchy relation)
        MembranePatchCase{"rubber_uniaxial_large_stretch", rubber_a(), 0.0, mat2(1.6, 0, 0, 0.85)},
        MembranePatchCase{"rubber_shear", rubber_a(), 0.0, mat2(1.0, 0.3, 0, 1.0)},
        MembranePatchCase{"rubber_general_axes_35deg", rubber_a(), 35 * kPi / 180,
                          mat2(1.3, 0.2, -0.1, 0.9)},
        // cord-like, strongly anisotropic
        MembranePatchCase{"cord_stretch_along_cords", cord_a(), 0.0, mat2(1.02, 0, 0, 1.25)},
        MembranePatchCase{"cord_general", cord_a(), 0.0, mat2(1.01, 0.15, 0.05, 1.2)},
        MembranePatchCase{"cord_axes_rotated_20deg", cord_a(), 20 * kPi / 180,
                          mat2(1.05, 0.1, -0.2, 1.1)},
        // A16, A26 != 0 (the cord laminate turned by 30 deg), also with turned axes
        MembranePatchCase{"cord_a16_general", cord_a_rotated(), 0.0, mat2(1.1, 0.2, 0.05, 0.95)},
        MembranePatchCase{"cord_a16_axes_rotated_-50deg", cord_a_rotated(), -50 * kPi / 180,
                          mat2(1.4, -0.1, 0.3, 1.05)}),
    [](const ::testing::TestParamInfo<MembranePatchCase>& info) {
      std::string n = info.param.name;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// ------------------------------------------------------------------------------------------
// bending patch test

// Energy of the bending elements of a grid whose nodes are given by position(i, j): crosses at
// the interior nodes (tributary area from the reference spacings), twists on every quad.
struct BendingSums {
  double cross = 0.0;       // [J]
  double twist = 0.0;       // [J]
  double cross_area = 0.0;  // [m^2]
  double twist_area = 0.0;  // [m^2]
};

BendingSums bending_energy(int nx, int ny, const std::function<Vector3d(int, int)>& reference,
                           const std::function<Vector3d(int, int)>& current, const Matrix3d& d) {
  BendingSums sum;
  for (int j = 1; j + 1 < ny; ++j)
    for (int i = 1; i + 1 < nx; ++i) {
      const std::array<std::array<int, 2>, 5> ij = {
          {{i, j}, {i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}}};
      BendingCross::Positions xr, xc;
      for (int k = 0; k < 5; ++k) {
        xr.segment<3>(3 * k) = reference(ij[k][0], ij[k][1]);
        xc.segment<3>(3 * k) = current(ij[k][0], ij[k][1]);
      }
      const double area = 0.25 * (xr.segment<3>(6) - xr.segment<3>(3)).norm() *
                          (xr.segment<3>(12) - xr.segment<3>(9)).norm();
      const BendingCross cross(xr, d, area);
      sum.cross += cross.evaluate(xc, false).energy;
      sum.cross_area += area;
    }
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const std::array<std::array<int, 2>, 4> ij = {
          {{i, j}, {i + 1, j}, {i, j + 1}, {i + 1, j + 1}}};
      TwistQuad::Positions xr, xc;
      for (int k = 0; k < 4; ++k) {
        xr.segment<3>(3 * k) = reference(ij[k][0], ij[k][1]);
        xc.segment<3>(3 * k) = current(ij[k][0], ij[k][1]);
      }
      const TwistQuad twist(xr, d);
      sum.twist += twist.evaluate(xc, false).energy;
      sum.twist_area += twist.area_m2();
    }
  return sum;
}

struct BendingPatchCase {
  std::string name;
  double k11, k22, k12;  // [1/m]
};

void PrintTo(const BendingPatchCase& c, std::ostream* os) { *os << c.name; }

class BendingPatch : public ::testing::TestWithParam<BendingPatchCase> {};

// w = (k11 x^2 + k22 y^2) / 2 + k12 x y on a graded tensor grid centred at the origin. The
// divided differences of a quadratic are exact (also on the unequal spacing), so the only error
// is the tilt of the normal: n . e_z = 1 / sqrt(1 + s^2) with s the (secant) slope at the element,
// which scales each curvature by >= 1 - s^2 / 2 and its energy by >= 1 - s^2. The tolerance is
// s_max^2 relative, s_max = max |grad w| over the patch ~ k L_patch (2e-3 to 6e-3 here; the
// observed error is the patch mean, about 4e-4).
TEST_P(BendingPatch, QuadraticDeflectionRecoversTheFullD) {
  const BendingPatchCase& c = GetParam();
  const Matrix3d d = bending_d();
  const int nx = 9, ny = 7;
  std::vector<double> xs(nx), ys(ny);
  for (int i = 0; i < nx; ++i) xs[i] = 0.02 * (i - 4) * (1.0 + 0.1 * (i - 4));  // graded
  for (int j = 0; j < ny; ++j) ys[j] = 0.015 * (j - 3) * (1.0 - 0.08 * (j - 3));
  auto reference = [&](int i, int j) { return Vector3d(xs[i], ys[j], 0.0); };
  auto w = [&](double x, double y) {
    return 0.5 * (c.k11 * x * x + c.k22 * y * y) + c.k12 * x * y;
  };
  auto current = [&](int i, int j) { return Vector3d(xs[i], ys[j], w(xs[i], ys[j])); };

  const BendingSums sum = bending_energy(nx, ny, reference, current, d);
  const double cross_exact =
      sum.cross_area * 0.5 *
      (d(0, 0) * c.k11 * c.k11 + 2 * d(0, 1) * c.k11 * c.k22 + d(1, 1) * c.k22 * c.k22);
  const double twist_exact = sum.twist_area * 0.5 * d(2, 2) * (2 * c.k12) * (2 * c.k12);

  double s2 = 0.0;
  for (double x : {xs.front(), xs.back()})
    for (double y : {ys.front(), ys.back()})
      s2 = std::max(s2, std::pow(c.k11 * x + c.k12 * y, 2) + std::pow(c.k22 * y + c.k12 * x, 2));
  const double tol = s2;
  EXPECT_NEAR(sum.cross, cross_exact, tol * cross_exact + 1e-30);
  EXPECT_NEAR(sum.twist, twist_exact, tol * twist_exact + 1e-30);
  EXPECT_NEAR(sum.cross + sum.twist, cross_exact + twist_exact, tol * (cross_exact + twist_exact));
  // a pure k11 / k22 field does not twist and a pure k12 field does not bend the crosses
  // (the mixed difference of x^2, y^2 and the line differences of x y vanish): round-off only
  const double scale = cross_exact + twist_exact;
  if (c.k12 == 0.0) {
    EXPECT_LT(sum.twist, 1e-20 * scale);
  }
  if (c.k11 == 0.0 && c.k22 == 0.0) {
    EXPECT_LT(sum.cross, 1e-20 * scale);
  }
}

INSTANTIATE_TEST_SUITE_P(Curvatures, BendingPatch,
                         ::testing::Values(BendingPatchCase{"k11", 0.4, 0.0, 0.0},
                                           BendingPatchCase{"k22", 0.0, -0.5, 0.0},
                                           BendingPatchCase{"k12", 0.0, 0.0, 0.3},
                                           BendingPatchCase{"k11_k22_synclastic", 0.4, 0.5, 0.0},
                                           BendingPatchCase{"k11_k22_anticlastic", 0.4, -0.5, 0.0},
                                           BendingPatchCase{"combined", 0.3, -0.4, 0.25}),
                         [](const ::testing::TestParamInfo<BendingPatchCase>& info) {
                           return info.param.name;
                         });

// A cylinder of radius R (circumferential lines are circles): the reference stores nothing,
// and bending it to R' < R at constant arc length stores A D11 (1/R' - 1/R)^2 / 2. On a circle
// the discrete curvature with chord lengths c is exact, (c^2 / R) / c^2; bent further, the current
// chord c' = 2 R' sin(s / 2R') is divided by the reference chord c, so the curvature change is
// low by (s^2 / 12) (1/R') (1/R' + 1/R) relative (s the arc spacing), the energy by twice that.
// The chord areas of the crosses are low by s^2 / (6 R^2). The sum must match this leading-order
// deviation (3.5e-3) to 5 % of it: the next order is (s / R')^4 ~ 1e-4 of the energy.
TEST(BendingPatch, CylinderReferenceStoresNothingAndBendsFurtherAsTheory) {
  const Matrix3d d = bending_d();
  const int nx = 9, ny = 5;
  const double r = 0.3, r_bent = 0.2, s = 0.02, hy = 0.015;
  auto cylinder = [&](double radius) {
    return [=](int i, int j) {
      const double th = (i - 4) * s / radius;
      return Vector3d(radius * std::sin(th), (j - 2) * hy, radius * std::cos(th) - radius);
    };
  };
  const BendingSums bent = bending_energy(nx, ny, cylinder(r), cylinder(r_bent), d);
  const double dk = 1.0 / r_bent - 1.0 / r;
  // the energy of the continuum on arc-length areas
  const double exact = (nx - 2) * s * (ny - 2) * hy * 0.5 * d(0, 0) * dk * dk;

  // round-off of the reference curvature 1 / R cancels to ~1e-16 / R: energy ~1e-32 of exact
  const BendingSums ref = bending_energy(nx, ny, cylinder(r), cylinder(r), d);
  EXPECT_LT(ref.cross + ref.twist, 1e-25 * exact);
  const double predicted = -(s * s / 6) * (1 / r_bent) * (1 / r_bent + 1 / r) - s * s / (6 * r * r);
  EXPECT_NEAR(bent.cross / exact - 1.0, predicted, 0.05 * std::abs(predicted));
  // the cylinder's x(th, y) is separable, so the mixed difference and the twist stay zero
  EXPECT_LT(bent.twist, 1e-20 * exact);

  // and the reference also stores nothing at a rigid motion of it (positions ~1 m against
  // spacings of 0.02 m: curvature round-off ~1e-12 / m, energy ~1e-24 of exact)
  Random rnd;
  const Matrix3d rot = rnd.rotation();
  const Vector3d t = rnd.vector(1.0);
  auto moved = [&](int i, int j) { return Vector3d(rot * cylinder(r)(i, j) + t); };
  const BendingSums ref_moved = bending_energy(nx, ny, cylinder(r), moved, d);
  EXPECT_LT(ref_moved.cross + ref_moved.twist, 1e-18 * exact);
}

// ------------------------------------------------------------------------------------------
// cantilever strip

// How the tip of the strip is loaded (all loads along z).
enum class TipLoad {
  kForceOnCentre,   // force F on the centre tip node (i = n-1, j = 1)
  kMomentOnCentre,  // moment M as a couple: +M / hx at (n-1, 1), -M / hx at (n-2, 1)
  kForceOverWidth,  // force F spread over the three tip nodes, F / 3 each
};

// Tip deflection [m] of an n x 3 flat strip of the given length (from the clamp line, see
// CantileverStrip below) and width, clamped by holding the node rows i = 0, 1: one Newton step
// at the unstressed flat state, membrane + crosses + twists assembled densely. The deflection
// is that of the centre tip node, or the mean over the tip row for kForceOverWidth.
double cantilever_tip_deflection(int n, double length, double width, const Matrix3d& a,
                                 const Matrix3d& d, TipLoad load, double magnitude) {
  const int ny = 3;
  const double hx = length / (n - 1.5);  // clamp line half-way between the held rows
  const double hy = width / (ny - 1);
  auto id = [&](int i, int j) { return i + n * j; };
  auto pos = [&](int i, int j) { return Vector3d(i * hx, j * hy, 0.0); };
  const int ndof = 3 * n * ny;
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(ndof, ndof);
  auto scatter = [&](const auto& hess, const auto& nodes) {
    for (size_t p = 0; p < nodes.size(); ++p)
      for (size_t q = 0; q < nodes.size(); ++q)
        k.block<3, 3>(3 * nodes[p], 3 * nodes[q]) += hess.template block<3, 3>(3 * p, 3 * q);
  };
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const std::array<int, 4> qn = {id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)};
      const std::array<Vector3d, 4> qx = {pos(i, j), pos(i + 1, j), pos(i, j + 1),
                                          pos(i + 1, j + 1)};
      const Eigen::Matrix<double, 12, 1> xq = stack<4>(qx);
      const auto tris = fetire::membrane_quad_triangles(xq, Vector3d::UnitX(), a);
      for (int t = 0; t < 4; ++t) {
        MembraneTriangle::Positions xt;
        std::array<int, 3> tn;
        for (int c = 0; c < 3; ++c) {
          xt.segment<3>(3 * c) = qx[fetire::kMembraneQuadCorners[t][c]];
          tn[c] = qn[fetire::kMembraneQuadCorners[t][c]];
        }
        scatter(tris[t].evaluate(xt, true).hessian, tn);
      }
      const TwistQuad twist(xq, d);
      scatter(twist.evaluate(xq, true).hessian, qn);
    }
  // one row of crosses (j = 1) carries the whole width: tributary area hx * width
  for (int i = 1; i + 1 < n; ++i) {
    const std::array<int, 5> cn = {id(i, 1), id(i - 1, 1), id(i + 1, 1), id(i, 0), id(i, 2)};
    const BendingCross::Positions xc =
        stack<5>({pos(i, 1), pos(i - 1, 1), pos(i + 1, 1), pos(i, 0), pos(i, 2)});
    const BendingCross cross(xc, d, hx * width);
    scatter(cross.evaluate(xc, true).hessian, cn);
  }

  Eigen::VectorXd f = Eigen::VectorXd::Zero(ndof);
  switch (load) {
    case TipLoad::kForceOnCentre:
      f[3 * id(n - 1, 1) + 2] = magnitude;
      break;
    case TipLoad::kMomentOnCentre:
      f[3 * id(n - 1, 1) + 2] = magnitude / hx;
      f[3 * id(n - 2, 1) + 2] = -magnitude / hx;
      break;
    case TipLoad::kForceOverWidth:
      for (int j = 0; j < ny; ++j) f[3 * id(n - 1, j) + 2] = magnitude / ny;
      break;
  }
  // free DOFs: every node but those of rows i = 0, 1
  std::vector<int> free;
  for (int j = 0; j < ny; ++j)
    for (int i = 2; i < n; ++i)
      for (int c = 0; c < 3; ++c) free.push_back(3 * id(i, j) + c);
  const int nf = static_cast<int>(free.size());
  Eigen::MatrixXd kf(nf, nf);
  Eigen::VectorXd ff(nf);
  for (int p = 0; p < nf; ++p) {
    ff[p] = f[free[p]];
    for (int q = 0; q < nf; ++q) kf(p, q) = k(free[p], free[q]);
  }
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(kf);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  EXPECT_TRUE(ldlt.isPositive());
  Eigen::VectorXd u = Eigen::VectorXd::Zero(ndof);
  const Eigen::VectorXd uf = ldlt.solve(ff);
  for (int p = 0; p < nf; ++p) u[free[p]] = uf[p];
  if (load != TipLoad::kForceOverWidth) return u[3 * id(n - 1, 1) + 2];
  double tip = 0.0;
  for (int j = 0; j < ny; ++j) tip += u[3 * id(n - 1, j) + 2] / ny;
  return tip;
}

// Strip 0.3 m x 0.03 m. D12 = 0: a strip with D12 != 0 bends anticlastically and its EI is
// (D11 - D12^2 / D22) width, not the D11 width of the beam formula.
constexpr double kStripLength = 0.3, kStripWidth = 0.03;  // [m]
Matrix3d strip_d() { return voigt(0.5, 0.08, 0.0, 0.04); }

struct CantileverCase {
  std::string name;
  TipLoad load;
  double magnitude;  // F [N] or M [N m]
  double beam;       // Euler-Bernoulli tip deflection [m]: F L^3 / (3 EI) or M L^2 / (2 EI)
};

void PrintTo(const CantileverCase& c, std::ostream* os) { *os << c.name; }

class CantileverStrip : public ::testing::TestWithParam<CantileverCase> {};

// Why O(h^2): each cross's moment is exactly the beam's moment at its node (discrete
// equilibrium), and the slopes at the midpoints between nodes are its exact integrals (midpoint
// rule, moment linear), with zero slope half-way between the two held rows; that line is the
// clamp, and the length is measured from it. Left is the midpoint rule for the deflection,
// O(h^2). The test asserts the error below 2 %, shrinking at every halving of h with an
// observed order above 1.8.
TEST_P(CantileverStrip, TipDeflectionConvergesToEulerBernoulliAtSecondOrder) {
  const CantileverCase& c = GetParam();
  double previous_error = 0.0, previous_h = 0.0;
  for (int n : {6, 11, 21, 41, 81}) {
    const double h = kStripLength / (n - 1.5);
    const double tip = cantilever_tip_deflection(n, kStripLength, kStripWidth, cord_a(), strip_d(),
                                                 c.load, c.magnitude);
    const double error = std::abs(tip / c.beam - 1.0);
    SCOPED_TRACE("n = " + std::to_string(n) + ": tip " + std::to_string(tip) + " m, beam " +
                 std::to_string(c.beam) + " m, error " + std::to_string(error));
    EXPECT_LT(error, 0.02);
    if (previous_h > 0.0) {
      EXPECT_LT(error, previous_error);
      EXPECT_GT(std::log(previous_error / error) / std::log(previous_h / h), 1.8);
    }
    previous_error = error;
    previous_h = h;
  }
}

const double kStripEi = 0.5 * kStripWidth;  // D11 width [N m^2]

INSTANTIATE_TEST_SUITE_P(
    TipLoads, CantileverStrip,
    ::testing::Values(CantileverCase{"force", TipLoad::kForceOnCentre, 2.0,
                                     2.0 * std::pow(kStripLength, 3) / (3 * kStripEi)},
                      CantileverCase{"moment", TipLoad::kMomentOnCentre, 0.05,
                                     0.05 * std::pow(kStripLength, 2) / (2 * kStripEi)}),
    [](const ::testing::TestParamInfo<CantileverCase>& info) { return info.param.name; });

// A tip force spread over the width also loads the edge rows, which carry no D11 of their own
// (the one row of crosses holds the whole width) and hand their share to the centre row through
// D22 and D66 near the tip. That local compliance belongs to the 3-node width, not to h, so the
// error tends to a small constant (4e-4 here) instead of zero: asserted are the few-percent
// agreement, and that the discrete solution converges (successive changes shrink by > 2.5).
TEST(CantileverStrip, TipForceOverTheWidthAgreesWithEulerBernoulli) {
  const double force = 2.0;
  const double beam = force * kStripLength * kStripLength * kStripLength / (3 * kStripEi);
  std::vector<double> tips;
  for (int n : {6, 11, 21, 41, 81}) {
    tips.push_back(cantilever_tip_deflection(n, kStripLength, kStripWidth, cord_a(), strip_d(),
                                             TipLoad::kForceOverWidth, force));
    EXPECT_NEAR(tips.back(), beam, 0.02 * beam) << "n = " << n;
  }
  EXPECT_NEAR(tips.back(), beam, 2e-3 * beam);
  for (size_t m = 2; m < tips.size(); ++m)
    EXPECT_LT(std::abs(tips[m] - tips[m - 1]), std::abs(tips[m - 1] - tips[m - 2]) / 2.5);
}

// ------------------------------------------------------------------------------------------
// a strip of two laminates along the meridian (axis 2), as across the tire's region ends

// Tip deflection [m] under a tip moment M [N m] of a cantilever strip along axis 2: nodes
// (i, j), i = 0..2 across (axis 1, spacing hx), j along y[j] (y[0] = 0, rows j = 0, 1 held, so
// the clamp line is y[1] / 2). The three columns are tied (one deflection w_j per row: the
// strip bends cylindrically, kappa11 = 0), so only the centre column's crosses store energy,
// each over the whole width times its tributary length. d_of(j): the D of the cross at row j.
// At the flat unstressed reference the crosses' tangent acts on z alone, so one Newton step is
// the small-deflection answer.
double meridional_cantilever_tip(const std::vector<double>& y, double width,
                                 const std::function<Matrix3d(int)>& d_of, double moment) {
  const int n = static_cast<int>(y.size());
  const double hx = width / 2.0;
  auto pos = [&](int i, int j) { return Vector3d((i - 1) * hx, y[j], 0.0); };
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);  // in the row deflections w_j
  for (int j = 1; j + 1 < n; ++j) {
    const std::array<int, 5> row = {j, j, j, j - 1, j + 1};  // b, W, E, S, N -> their rows
    const BendingCross::Positions xc = stack<5>({pos(1, j), pos(0, j), pos(2, j), pos(1, j - 1), pos(1, j + 1)});
    const double area = width * 0.5 * (y[j + 1] - y[j - 1]);
    const auto h = BendingCross(xc, d_of(j), area).evaluate(xc, true).hessian;
    for (int p = 0; p < 5; ++p)
      for (int q = 0; q < 5; ++q) k(row[p], row[q]) += h(3 * p + 2, 3 * q + 2);
  }
  Eigen::VectorXd f = Eigen::VectorXd::Zero(n);
  const double h_tip = y[n - 1] - y[n - 2];
  f[n - 1] = moment / h_tip;
  f[n - 2] = -moment / h_tip;
  const Eigen::MatrixXd kf = k.bottomRightCorner(n - 2, n - 2);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(kf);
  EXPECT_TRUE(ldlt.isPositive());
  return ldlt.solve(f.tail(n - 2))(n - 3);
}

// Two laminates meeting at a node row, D22 10 : 1 (the default design's bead to lower sidewall
// is 13 : 1), rows 2.2 times denser in the stiff part (as the tire's rows on region ends give
// unequal spacings either side), under a tip moment. Beam theory with EI = D22 b per part,
// s from the clamp: w = M / b [L1 (L - L1 / 2) / D22_1 + L2^2 / (2 D22_2)]. Under a uniform
// moment each cross's hinge angle is the integral of the curvature over its tributary length
// when its D22 is the series (compliance) combination of its two half-cells, which is what
// bending_across_row gives on the interface row; what is left is the midpoint rule for
// int kappa (L - s) ds across the interface node, O(h^2). The stiffness average instead makes
// that hinge too stiff by a fixed factor over a length h: a first-order error. Asserted: the
// error falls at an observed order above 1.8 at every refinement and is below 1e-5 on the
// finest grid (measured: 4.5e-4 at m = 4 down to 1.4e-6 at m = 64); the stiffness average on
// the same grids converges at an order below 1.3 (measured: 19.5 % down to 1.0 %, so the strip
// does tell the two rules apart).
TEST(MeridionalStrip, TwoLaminatesConvergeAtSecondOrderWithTheSeriesRule) {
  const double l1 = 0.06, l2 = 0.12, width = 0.02, moment = 0.01;
  const Matrix3d d1 = voigt(0.3, 2.0, 0.1, 0.2), d2 = voigt(0.3, 0.2, 0.05, 0.1);
  const Matrix3d loss = Matrix3d::Zero();
  const double beam = moment / width * (l1 * (l1 + l2 - 0.5 * l1) / d1(1, 1) + 0.5 * l2 * l2 / d2(1, 1));
  double prev_series = 0.0, prev_average = 0.0, prev_h = 0.0;
  for (int m : {4, 8, 16, 32, 64}) {
    // rows 0 .. m in part 1 (clamp at y[1] / 2, the interface at row m), then n2 rows of part 2
    const double h1 = l1 / (m - 0.5);
    const int n2 = std::max(1, static_cast<int>(std::lround(l2 / (2.2 * h1))));
    std::vector<double> y;
    for (int j = 0; j <= m; ++j) y.push_back(j * h1);
    for (int j = 1; j <= n2; ++j) y.push_back(m * h1 + j * l2 / n2);
    const auto rule = [&](bool series) {
      return [&, series](int j) {
        if (j != m) return j < m ? d1 : d2;
        const double ws = 0.5 * h1 / (0.5 * h1 + 0.5 * l2 / n2);
        return series ? fetire::bending_across_row(d1, loss, ws, d2, loss, 1.0 - ws).d
                      : Matrix3d(ws * d1 + (1.0 - ws) * d2);
      };
    };
    const double series = std::abs(meridional_cantilever_tip(y, width, rule(true), moment) / beam - 1.0);
    const double average = std::abs(meridional_cantilever_tip(y, width, rule(false), moment) / beam - 1.0);
    SCOPED_TRACE("m = " + std::to_string(m) + ": error " + std::to_string(series) + " (stiffness average " +
                 std::to_string(average) + ")");
    if (prev_h > 0.0) {
      EXPECT_GT(std::log(prev_series / series) / std::log(prev_h / h1), 1.8);
      EXPECT_LT(std::log(prev_average / average) / std::log(prev_h / h1), 1.3);
    }
    if (m == 64) {
      EXPECT_LT(series, 1e-5);
    }
    prev_series = series;
    prev_average = average;
    prev_h = h1;
  }
}

// ------------------------------------------------------------------------------------------
// bad input

TEST(ShellElementInput, DegenerateReferenceGeometryIsRejected) {
  MembraneTriangle::Positions line;
  line << 0, 0, 0, 1, 0, 0, 2, 0, 0;
  EXPECT_THROW(MembraneTriangle(line, Vector3d::UnitX(), rubber_a()), ftire::InputError);
  MembraneTriangle::Positions tri;
  tri << 0, 0, 0, kL, 0, 0, 0, kL, 0;
  EXPECT_THROW(MembraneTriangle(tri, Vector3d::UnitZ(), rubber_a()), ftire::InputError);
  EXPECT_THROW(MembraneTriangle(tri, Vector3d::UnitX(), rubber_a(), 0.0), ftire::InputError);
  Matrix3d unsym = rubber_a();
  unsym(0, 1) *= 1.5;
  EXPECT_THROW(MembraneTriangle(tri, Vector3d::UnitX(), unsym), ftire::InputError);

  BendingCross::Positions cross =
      stack<5>({Vector3d(0, 0, 0), Vector3d(-kL, 0, 0), Vector3d(kL, 0, 0), Vector3d(0, -kL, 0),
                Vector3d(0, kL, 0)});
  EXPECT_NO_THROW(BendingCross(cross, bending_d(), kL * kL));
  EXPECT_THROW(BendingCross(cross, bending_d(), 0.0), ftire::InputError);
  BendingCross::Positions collapsed = cross;
  collapsed.segment<3>(3) = collapsed.segment<3>(0);  // W on b
  EXPECT_THROW(BendingCross(collapsed, bending_d(), kL * kL), ftire::InputError);
  BendingCross::Positions parallel = cross;
  parallel.segment<3>(9) = Vector3d(-kL, 0, 0);  // S, N on the E-W line
  parallel.segment<3>(12) = Vector3d(kL, 0, 0);
  EXPECT_THROW(BendingCross(parallel, bending_d(), kL * kL), ftire::InputError);

  TwistQuad::Positions quad =
      stack<4>({Vector3d(0, 0, 0), Vector3d(kL, 0, 0), Vector3d(0, kL, 0), Vector3d(kL, kL, 0)});
  EXPECT_NO_THROW(TwistQuad(quad, bending_d()));
  EXPECT_NEAR(TwistQuad(quad, bending_d()).area_m2(), kL * kL, 1e-18);
  TwistQuad::Positions flat_quad = quad;
  flat_quad.segment<3>(9) = Vector3d(0, 0, 0);  // 11 on 00
  EXPECT_THROW(TwistQuad(flat_quad, bending_d()), ftire::InputError);

  BendingLine::Positions bl = cross;
  EXPECT_THROW(BendingLine(bl, -1.0, kL * kL), ftire::InputError);
}

}  // namespace
