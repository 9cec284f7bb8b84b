// Belt element kernels (ftire/belt_elements.h): analytic Jacobians against central finite
// differences, forces against energy gradients, rigid-body invariance, the unilateral flange
// springs.
//
// Tolerance of every FD comparison: steps h = 1e-6 in m (positions ~0.3 m) or rad give a
// truncation error ~ (h / L)^2 ~ 1e-11 and a round-off error ~ eps |f| / (h |J|) ~ 1e-9
// relative to the largest Jacobian entry; we accept 1e-6. A missing or wrong term is at least
// ~1e-3 of the scale in the chosen states (strongly deformed on purpose, so that the
// geometric F H terms are not hidden under the material terms).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "belt_test_support.h"
#include "ftire/belt_elements.h"

namespace {

using belt_test::central_jacobian;
using belt_test::relative_error;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using ftire::RimDirection;

constexpr double kPi = std::numbers::pi;
constexpr double kH = 1e-6;
constexpr double kTol = 1e-6;

Vector3d ring_point(double r, double theta, double y = 0.0) {
  return {r * std::sin(theta), y, r * std::cos(theta)};
}

ftire::RimElementLaw full_law() {
  ftire::RimElementLaw law;
  law.stiffness = 1.5e5;
  law.stiffness_quadratic = 2.0e6;
  law.stiffness_cubic = 5.0e8;
  law.damping = 30.0;
  law.maxwell_stiffness = 2.0e4;
  law.maxwell_damping = 40.0;
  law.friction_stiffness = 3.0e4;
  law.friction_force = 60.0;
  return law;
}

Matrix3d random_rotation(std::mt19937& gen) {
  std::normal_distribution<double> nd;
  Eigen::Quaterniond q(nd(gen), nd(gen), nd(gen), nd(gen));
  return q.normalized().toRotationMatrix();
}

TEST(BeltRimElementLaw, ForceIsTheEnergyGradientOfTheSprings) {
  ftire::RimElementLaw law = full_law();
  law.damping = 0.0;
  law.maxwell_stiffness = 0.0;
  law.friction_force = 1e9;  // sticks: an elastic spring k_f (d - s)
  const ftire::RimElementState prev{0.0, 0.002};
  for (double d : {-0.02, -0.004, 0.003, 0.015}) {
    const auto e = [&](double x) { return ftire::rim_element_step(law, prev, 0.0, x, 0.0, 0.0).energy; };
    const double fd = (e(d + kH) - e(d - kH)) / (2 * kH);
    const double f = ftire::rim_element_step(law, prev, 0.0, d, 0.0, 0.0).force;
    EXPECT_NEAR(f, fd, kTol * std::abs(f)) << "d = " << d;
  }
}

TEST(BeltRimElementLaw, TangentMatchesFiniteDifferencesInEveryRegime) {
  const ftire::RimElementLaw law = full_law();
  // (previous slip, d): sticking, slipping positive, slipping negative; each with the
  // trapezoidal Maxwell update (h = 1 ms), frozen (h = 0) and relaxed (h = inf)
  const ftire::RimElementState prev{0.001, 0.0005};
  for (double h_step : {1e-3, 0.0, static_cast<double>(INFINITY)}) {
    for (double d : {0.0012, 0.01, -0.008}) {
      const auto f = [&](double x) {
        return ftire::rim_element_step(law, prev, 0.002, x, 0.05, h_step).force;
      };
      const ftire::RimElementStep st = ftire::rim_element_step(law, prev, 0.002, d, 0.05, h_step);
      const double fd = (f(d + kH) - f(d - kH)) / (2 * kH);
      EXPECT_NEAR(st.dforce_dd, fd, kTol * std::abs(fd)) << "h = " << h_step << ", d = " << d;
      const auto fr = [&](double r) {
        return ftire::rim_element_step(law, prev, 0.002, d, r, h_step).force;
      };
      EXPECT_NEAR(st.dforce_drate, (fr(0.05 + kH) - fr(0.05 - kH)) / (2 * kH), 1e-6 * law.damping);
    }
  }
}

TEST(BeltRimElementLaw, FrictionElementSticksBelowAndSlipsAboveItsLimit) {
  ftire::RimElementLaw law;
  law.friction_stiffness = 1.0e4;
  law.friction_force = 50.0;
  ftire::RimElementState s{};
  // loading to 3 mm: elastic up to 5 mm would be 30 N < 50 N
  ftire::RimElementStep st = ftire::rim_element_step(law, s, 0.0, 0.003, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(st.force, 30.0);
  EXPECT_DOUBLE_EQ(st.state.slip, 0.0);
  // to 8 mm: slips at 50 N, slider at 3 mm
  st = ftire::rim_element_step(law, st.state, 0.003, 0.008, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(st.force, 50.0);
  EXPECT_NEAR(st.state.slip, 0.003, 1e-15);
  EXPECT_DOUBLE_EQ(st.dforce_dd, 0.0);
  // unloading back to 0 first sticks (force falls with k_f), then slips at -50 N:
  // a hysteresis loop of height 100 N
  st = ftire::rim_element_step(law, st.state, 0.008, 0.0, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(st.force, -30.0);
  st = ftire::rim_element_step(law, st.state, 0.0, -0.01, 0.0, 1e-3);
  EXPECT_DOUBLE_EQ(st.force, -50.0);
}

TEST(BeltRimElementLaw, MaxwellElementRelaxesWithItsTimeConstant) {
  // a step elongation d held: F_m(t) = k_m d exp(-t k_m / c_m); trapezoidal rule is 2nd order
  ftire::RimElementLaw law;
  law.maxwell_stiffness = 1.0e4;
  law.maxwell_damping = 100.0;  // tau = 10 ms
  const double d = 0.01, tau = 0.01, t_end = 0.02;
  double err_prev = 0.0;
  for (int steps : {20, 40, 80}) {
    const double h = t_end / steps;
    ftire::RimElementState s{};
    double f = 0.0;
    for (int k = 0; k < steps; ++k) {
      // the jump to d happens at t = 0+: first step from q_m = 0 with d_prev = d
      const ftire::RimElementStep st = ftire::rim_element_step(law, s, d, d, 0.0, h);
      s = st.state;
      f = st.force;
    }
    const double err = std::abs(f - 1.0e4 * d * std::exp(-t_end / tau));
    if (err_prev > 0.0) {
      EXPECT_NEAR(err_prev / err, 4.0, 0.2) << steps << " steps";
    }
    err_prev = err;
  }
}

class BeltNodeRimElement : public ::testing::TestWithParam<RimDirection> {};

TEST_P(BeltNodeRimElement, JacobiansMatchFiniteDifferences) {
  const RimDirection dir = GetParam();
  const ftire::RimElementLaw law = full_law();
  const double theta = 0.7, r = 0.3;
  const ftire::RimElementState prev{0.001, -0.0005};
  const Vector3d p_prev = ring_point(r + 0.004, theta + 0.01, 0.002);
  // a point 8 mm out, 15 mm ahead and 5 mm to the side of the reference
  const Vector3d p = ring_point(r + 0.008, theta + 0.05, 0.005);
  const Vector3d v(0.3, -0.2, 0.5);
  for (double h_step : {1e-3, 0.0}) {
    const ftire::NodeRimResult res =
        ftire::node_rim_element(law, dir, theta, r, prev, p_prev, p, v, h_step);
    const auto fp = [&](const VectorXd& x) -> VectorXd {
      return ftire::node_rim_element(law, dir, theta, r, prev, p_prev, x, v, h_step).force;
    };
    const auto fv = [&](const VectorXd& x) -> VectorXd {
      return ftire::node_rim_element(law, dir, theta, r, prev, p_prev, p, x, h_step).force;
    };
    EXPECT_LT(relative_error(res.dforce_dp, central_jacobian(fp, p, kH)), kTol);
    EXPECT_LT(relative_error(res.dforce_dv, central_jacobian(fv, v, kH)), kTol);
  }
}

TEST_P(BeltNodeRimElement, ZeroForceAtTheReferencePosition) {
  const ftire::NodeRimResult res = ftire::node_rim_element(
      full_law(), GetParam(), 2.0, 0.3, {}, ring_point(0.3, 2.0), ring_point(0.3, 2.0),
      Vector3d::Zero(), 1e-3);
  EXPECT_LT(res.force.norm(), 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Directions, BeltNodeRimElement,
                         ::testing::Values(RimDirection::kRadial, RimDirection::kTangential,
                                           RimDirection::kLateral),
                         [](const auto& info) {
                           switch (info.param) {
                             case RimDirection::kRadial: return std::string("radial");
                             case RimDirection::kTangential: return std::string("tangential");
                             default: return std::string("lateral");
                           }
                         });

TEST(BeltRimMeasure, TangentialMeasureIsTheArcOfThePolarAngle) {
  const ftire::RimMeasure m =
      ftire::rim_measure(RimDirection::kTangential, ring_point(0.31, 0.52), 0.5, 0.3);
  EXPECT_NEAR(m.value, 0.3 * 0.02, 1e-15);
  // across the +-pi seam the angle is wrapped
  const ftire::RimMeasure w =
      ftire::rim_measure(RimDirection::kTangential, ring_point(0.3, -kPi + 0.01), kPi - 0.01, 0.3);
  EXPECT_NEAR(w.value, 0.3 * 0.02, 1e-12);
}

// flange springs of a node on a 100-node ring (arc 18.85 mm): k' = 1e7 N/m^2,
// k2' = 1e10 N/m^3, c' = 5e3 N s/m^2 per metre; belt width 0.16 m, r_e = 0.29 m
ftire::FlangeLaw flange_law() { return {0.29, 1.885e5, 1.885e8, 94.0}; }
constexpr double kBeltWidth = 0.16;
const Eigen::Vector4d kAtRest = Eigen::Vector4d::Zero();

// u = (x, z, beta, kappa) of a node at polar angle theta and distance rho from the axis
Eigen::Vector4d flange_coordinates(double rho, double theta, double beta, double kappa) {
  return {rho * std::sin(theta), rho * std::cos(theta), beta, kappa};
}

TEST(BeltFlangeSpring, JacobiansMatchFiniteDifferencesOnBothSidesWhileEngaged) {
  // 3 mm inside r_e, tilted (beta: edges +-1.6 mm) and bent (kappa: edges -0.8 mm): both
  // sides engaged (g = -5.4 mm and -2.2 mm), the damper closing on one side and opening on
  // the other, neither clipped
  const Eigen::Vector4d u = flange_coordinates(0.287, 0.7, 0.02, -0.03);
  const Eigen::Vector4d ud(0.3, -0.5, 2.0, -1.0);
  for (const double side : {1.0, -1.0}) {
    const ftire::FlangeResult r = ftire::flange_spring(flange_law(), side, kBeltWidth, u, ud);
    ASSERT_LT(r.gap, -1e-3) << "side " << side;
    ASSERT_GT(r.force, 0.0);
    const auto fu = [&](const VectorXd& x) -> VectorXd {
      return ftire::flange_spring(flange_law(), side, kBeltWidth, x, ud).force_u;
    };
    const auto fv = [&](const VectorXd& x) -> VectorXd {
      return ftire::flange_spring(flange_law(), side, kBeltWidth, u, x).force_u;
    };
    EXPECT_LT(relative_error(r.dforce_du, central_jacobian(fu, u, kH)), kTol) << "side " << side;
    EXPECT_LT(relative_error(r.dforce_dv, central_jacobian(fv, ud, kH)), kTol) << "side " << side;
    // the rho Hessian (F H) is part of it: without it the error is of order F / (rho |J|)
    const Eigen::Vector2d n = u.head<2>() / 0.287;
    Eigen::Matrix4d no_h = r.dforce_du;
    no_h.topLeftCorner<2, 2>() -=
        r.force * (Eigen::Matrix2d::Identity() - n * n.transpose()) / 0.287;
    EXPECT_GT(relative_error(no_h, central_jacobian(fu, u, kH)), 1e-3);
  }
}

TEST(BeltFlangeSpring, ForceIsMinusTheEnergyGradient) {
  const Eigen::Vector4d u = flange_coordinates(0.286, -2.1, -0.015, 0.02);
  for (const double side : {1.0, -1.0}) {
    const auto energy = [&](const VectorXd& x) -> VectorXd {
      return VectorXd::Constant(
          1, ftire::flange_spring(flange_law(), side, kBeltWidth, x, Eigen::Vector4d::Zero())
                 .energy);
    };
    const ftire::FlangeResult r =
        ftire::flange_spring(flange_law(), side, kBeltWidth, u, Eigen::Vector4d::Zero());
    ASSERT_LT(r.gap, 0.0);
    EXPECT_LT(relative_error(-central_jacobian(energy, u, 1e-7).transpose(), r.force_u), kTol);
    // E = k g^2/2 - k2 g^3/3, F = k (-g) + k2 g^2
    const double g = r.gap, k = flange_law().stiffness, k2 = flange_law().stiffness_quadratic;
    EXPECT_NEAR(r.energy, 0.5 * k * g * g - k2 * g * g * g / 3.0, 1e-12);
    EXPECT_NEAR(r.force, -k * g + k2 * g * g, 1e-9);
  }
}

TEST(BeltFlangeSpring, OpenFlangeCarriesNothing) {
  // 2 mm outside r_e, tilted and bent within the gap; and exactly at contact
  for (const Eigen::Vector4d& u :
       {flange_coordinates(0.292, 1.3, 0.01, 0.02), flange_coordinates(0.29, 0.4, 0.0, 0.0)}) {
    for (const double side : {1.0, -1.0}) {
      const Eigen::Vector4d ud(1.0, -3.0, 5.0, 2.0);
      const ftire::FlangeResult r = ftire::flange_spring(flange_law(), side, kBeltWidth, u, ud);
      EXPECT_GE(r.gap, 0.0);
      EXPECT_EQ(r.force, 0.0);
      EXPECT_EQ(r.energy, 0.0);
      EXPECT_EQ(r.force_u.norm(), 0.0);
      EXPECT_EQ(r.dforce_du.norm(), 0.0);
      EXPECT_EQ(r.dforce_dv.norm(), 0.0);
    }
  }
}

TEST(BeltFlangeSpring, GapFollowsTheEdgeRadiusAndTorsionEngagesOneSideFirst) {
  // node 1 mm outside r_e; beta > 0 lifts the left (+y) edge by (b/2) beta and lowers the right
  const double beta = 0.03;  // edges +-2.4 mm
  const Eigen::Vector4d u = flange_coordinates(0.291, 2.5, beta, 0.0);
  const ftire::FlangeLaw law = flange_law();
  const ftire::FlangeResult left = ftire::flange_spring(law, 1.0, kBeltWidth, u, kAtRest);
  const ftire::FlangeResult right = ftire::flange_spring(law, -1.0, kBeltWidth, u, kAtRest);
  EXPECT_NEAR(left.gap, 0.001 + 0.08 * beta, 1e-15);
  EXPECT_NEAR(right.gap, 0.001 - 0.08 * beta, 1e-15);
  EXPECT_EQ(left.force, 0.0);
  EXPECT_GT(right.force, 0.0);
  // the right flange pushes the node outwards and turns the section towards negative beta
  EXPECT_GT(right.force_u.head<2>().dot(u.head<2>()), 0.0);
  EXPECT_LT(right.force_u(2), 0.0);
  // kappa > 0 lifts both edges by kappa b/6
  const ftire::FlangeResult bent = ftire::flange_spring(
      law, 1.0, kBeltWidth, flange_coordinates(0.291, 2.5, 0.0, 0.06), kAtRest);
  EXPECT_NEAR(bent.gap, 0.001 + 0.06 * kBeltWidth / 6.0, 1e-15);
}

TEST(BeltFlangeSpring, StiffnessIsProgressiveAndTheDamperCannotPull) {
  const ftire::FlangeLaw law = flange_law();
  double slope_prev = 0.0;
  for (double g : {-1e-4, -1e-3, -3e-3, -6e-3}) {
    const Eigen::Vector4d u = flange_coordinates(0.29 + g, 0.0, 0.0, 0.0);
    const ftire::FlangeResult r = ftire::flange_spring(law, 1.0, kBeltWidth, u, kAtRest);
    // radial stiffness -d f_z / dz at the top node: k + 2 k2 |g|, growing with the penetration
    const double slope = -r.dforce_du(1, 1);
    EXPECT_NEAR(slope, law.stiffness + 2.0 * law.stiffness_quadratic * (-g), 1e-6 * slope);
    EXPECT_GT(slope, slope_prev);
    slope_prev = slope;
  }
  // a purely quadratic law is C1 at contact: slope 2 k2 |g| -> 0
  ftire::FlangeLaw quadratic = law;
  quadratic.stiffness = 0.0;
  const ftire::FlangeResult q = ftire::flange_spring(
      quadratic, 1.0, kBeltWidth, flange_coordinates(0.29 - 1e-9, 0.0, 0.0, 0.0), kAtRest);
  EXPECT_LT(-q.dforce_du(1, 1), 1.0);
  // separating (g_dot = +2 m/s) 5 mm inside: spring 5.7e3 N, damper -188 N...
  const Eigen::Vector4d u = flange_coordinates(0.285, 0.0, 0.0, 0.0);
  const ftire::FlangeResult slow =
      ftire::flange_spring(law, 1.0, kBeltWidth, u, Eigen::Vector4d(0.0, 2.0, 0.0, 0.0));
  EXPECT_NEAR(slow.force, law.stiffness * 0.005 + law.stiffness_quadratic * 25e-6 - 94.0 * 2.0,
              1e-9);
  // ...and at 100 m/s the damper (-9.4e3 N) would pull: clipped to zero, no tangent either
  const ftire::FlangeResult fast =
      ftire::flange_spring(law, 1.0, kBeltWidth, u, Eigen::Vector4d(0.0, 100.0, 0.0, 0.0));
  EXPECT_EQ(fast.force, 0.0);
  EXPECT_EQ(fast.dforce_du.norm(), 0.0);
  EXPECT_GT(fast.energy, 0.0);  // the spring is still compressed
}

// a pair of neighbours on a 100-node ring, stretched, bent out of plane and moved
struct Pair {
  Vector3d pi = ring_point(0.305, 0.2, 0.003);
  Vector3d pj = ring_point(0.298, 0.27, -0.004);
};

TEST(BeltExtension, ForceIsMinusEnergyGradientAndJacobianMatches) {
  const Pair s;
  const double t0 = 9000.0, k = 1.6e8, l0 = 2 * 0.3 * std::sin(kPi / 100);
  Eigen::Matrix<double, 6, 1> x;
  x << s.pi, s.pj;
  const auto energy = [&](const VectorXd& u) -> VectorXd {
    return VectorXd::Constant(1, ftire::belt_extension(u.head<3>(), u.tail<3>(), t0, k, l0).energy);
  };
  const auto force = [&](const VectorXd& u) -> VectorXd {
    return ftire::belt_extension(u.head<3>(), u.tail<3>(), t0, k, l0).force;
  };
  const ftire::PairResult r = ftire::belt_extension(s.pi, s.pj, t0, k, l0);
  EXPECT_LT(relative_error(-central_jacobian(energy, x, 1e-7).transpose(), r.force), kTol);
  EXPECT_LT(relative_error(r.jacobian, central_jacobian(force, x, kH)), kTol);
  EXPECT_LT((r.jacobian - r.jacobian.transpose()).norm(), 1e-9 * r.jacobian.norm());
}

TEST(BeltExtension, RigidMotionChangesNoEnergyAndForcesBalance) {
  const Pair s;
  std::mt19937 gen(7);
  const double t0 = 9000.0, k = 1.6e8, l0 = 0.0188;
  const ftire::PairResult r0 = ftire::belt_extension(s.pi, s.pj, t0, k, l0);
  for (int trial = 0; trial < 5; ++trial) {
    const Matrix3d rot = random_rotation(gen);
    const Vector3d shift(0.1 * trial, -0.2, 0.05);
    const ftire::PairResult r = ftire::belt_extension(rot * s.pi + shift, rot * s.pj + shift, t0, k, l0);
    EXPECT_NEAR(r.energy, r0.energy, 1e-9 * std::abs(r0.energy));
    EXPECT_LT((r.force.head<3>() + r.force.tail<3>()).norm(), 1e-9 * r.force.norm());
    const Vector3d moment = (rot * s.pi + shift).cross(Vector3d(r.force.head<3>())) +
                            (rot * s.pj + shift).cross(Vector3d(r.force.tail<3>()));
    EXPECT_LT(moment.norm(), 1e-9 * r.force.norm());
  }
}

TEST(BeltPressureSegment, ForceJacobianAndClosedPolygonLoad) {
  const Pair s;
  const double pb = 2.5e5 * 0.16;
  Eigen::Matrix<double, 6, 1> x;
  x << s.pi, s.pj;
  const auto energy = [&](const VectorXd& u) -> VectorXd {
    return VectorXd::Constant(1, ftire::pressure_segment(u.head<3>(), u.tail<3>(), pb).energy);
  };
  const auto force = [&](const VectorXd& u) -> VectorXd {
    return ftire::pressure_segment(u.head<3>(), u.tail<3>(), pb).force;
  };
  const ftire::PairResult r = ftire::pressure_segment(s.pi, s.pj, pb);
  EXPECT_LT(relative_error(-central_jacobian(energy, x, 1e-7).transpose(), r.force), kTol);
  EXPECT_LT(relative_error(r.jacobian, central_jacobian(force, x, kH)), kTol);

  // a closed, irregular polygon shifted anywhere: the pressure load has no resultant, and the
  // energy is -p b times the enclosed area whatever the shift
  const int n = 40;
  std::vector<Vector3d> pts(n);
  for (int i = 0; i < n; ++i)
    pts[i] = ring_point(0.3 + 0.01 * std::sin(3.0 * i), 2 * kPi * i / n, 0.002 * i) +
             Vector3d(0.05, 0.0, -0.03);
  Vector3d total = Vector3d::Zero();
  double e = 0.0, area = 0.0;
  for (int i = 0; i < n; ++i) {
    const Vector3d& a = pts[i];
    const Vector3d& b = pts[(i + 1) % n];
    const ftire::PairResult seg = ftire::pressure_segment(a, b, pb);
    total += seg.force.head<3>() + seg.force.tail<3>();
    e += seg.energy;
    area += 0.5 * (a.z() * b.x() - a.x() * b.z());  // shoelace in the (z, x) plane
  }
  EXPECT_LT(total.norm(), 1e-9 * pb);
  EXPECT_NEAR(e, -pb * area, 1e-12 * pb);
  EXPECT_GT(area, 0.25);  // about pi 0.3^2
}

TEST(BeltInPlaneBending, JacobianMatchesAndRigidMotionsInThePlaneAreFree) {
  const double dth = 2 * kPi / 100, k = 6.0 / 0.0188;
  // strongly bent: the middle node 6 mm inwards, neighbours off the plane
  const Vector3d p0 = ring_point(0.3, 1.0 - dth, 0.004);
  const Vector3d p1 = ring_point(0.294, 1.0, -0.002);
  const Vector3d p2 = ring_point(0.301, 1.0 + dth, 0.001);
  Eigen::Matrix<double, 9, 1> x;
  x << p0, p1, p2;
  const auto f3 = [&](const VectorXd& u) {
    return ftire::in_plane_bending(u.segment<3>(0), u.segment<3>(3), u.segment<3>(6), k, dth);
  };
  const ftire::TripleResult r = f3(x);
  const auto energy = [&](const VectorXd& u) -> VectorXd { return VectorXd::Constant(1, f3(u).energy); };
  const auto force = [&](const VectorXd& u) -> VectorXd { return f3(u).force; };
  EXPECT_LT(relative_error(-central_jacobian(energy, x, 1e-7).transpose(), r.force), kTol);
  EXPECT_LT(relative_error(r.jacobian, central_jacobian(force, x, kH)), kTol);
  EXPECT_GT(r.energy, 0.0);

  // rotations about y, translations in any direction
  for (double angle : {0.3, -2.0, 3.0}) {
    const Matrix3d rot = Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix();
    const Vector3d shift(0.2, -0.1, 0.4);
    const ftire::TripleResult m =
        ftire::in_plane_bending(rot * p0 + shift, rot * p1 + shift, rot * p2 + shift, k, dth);
    EXPECT_NEAR(m.energy, r.energy, 1e-9 * r.energy);
  }
  // the regular polygon is unbent
  const ftire::TripleResult z =
      ftire::in_plane_bending(ring_point(0.3, 0.0), ring_point(0.3, dth), ring_point(0.3, 2 * dth), k, dth);
  EXPECT_LT(z.force.norm(), 1e-9);
}

TEST(BeltLinearMeasures, RigidTiltOfTheDiscreteRingIsFreeOfBendingAndTwist) {
  // a rigid small rotation alpha about x (or z) of the ring: y_i = -R beta_i with
  // beta_i = alpha e_x . e_t(theta_i); it must strain neither element, at any N
  const double r = 0.3;
  for (int n : {12, 100}) {
    const double dth = 2 * kPi / n, l0 = 2 * r * std::sin(dth / 2);
    const Eigen::Vector4d ob = ftire::out_of_plane_bending_measure(l0, r);
    const Eigen::Vector4d tc = ftire::torsion_coupling_measure(l0, r);
    for (const Vector3d& axis : {Vector3d(1, 0, 0), Vector3d(0, 0, 1), Vector3d(0.6, 0, 0.8)}) {
      const auto beta = [&](int i) {
        const double th = dth * i;
        return 0.01 * axis.dot(Vector3d(std::cos(th), 0, -std::sin(th)));
      };
      const auto y = [&](int i) { return 0.01 * axis.cross(ring_point(r, dth * i)).y(); };
      for (int i = 1; i < n - 1; ++i) {
        EXPECT_NEAR(y(i), -r * beta(i), 1e-15);
        const Eigen::Vector4d uo(y(i - 1), y(i), y(i + 1), beta(i));
        const Eigen::Vector4d ut(beta(i), beta(i + 1), y(i), y(i + 1));
        EXPECT_NEAR(ob.dot(uo), 0.0, 1e-12);
        EXPECT_NEAR(tc.dot(ut), 0.0, 1e-12);
      }
    }
    // and a lateral translation
    EXPECT_NEAR(ob.dot(Eigen::Vector4d(0.01, 0.01, 0.01, 0.0)), 0.0, 1e-12);
    EXPECT_NEAR(tc.dot(Eigen::Vector4d(0.0, 0.0, 0.01, 0.01)), 0.0, 1e-12);
  }
  // the spring on a measure: force and Jacobian
  const Eigen::Vector4d a(1.0, -2.0, 0.5, 3.0), u(0.1, 0.2, -0.3, 0.05);
  const ftire::LinearSpringResult<4> s = ftire::linear_measure_spring<4>(a, u, 7.0);
  const auto energy = [&](const VectorXd& x) -> VectorXd {
    return VectorXd::Constant(1, ftire::linear_measure_spring<4>(a, x, 7.0).energy);
  };
  EXPECT_LT(relative_error(-central_jacobian(energy, u, 1e-7).transpose(), s.force), kTol);
}

TEST(BeltNodeInertia, FictitiousForcesAndTheirJacobians) {
  ftire::RimMotion rim;
  rim.acceleration = Vector3d(1.0, -2.0, 9.81);
  rim.angular_velocity = Vector3d(0.4, 80.0, -0.3);
  rim.angular_acceleration = Vector3d(2.0, 50.0, -1.0);
  const Vector3d p = ring_point(0.3, 0.4, 0.01), v(0.5, -0.3, 0.2);
  const double m = 0.06;
  const ftire::NodeInertiaResult r = ftire::node_inertia(m, rim, p, v);
  const auto fp = [&](const VectorXd& x) -> VectorXd { return ftire::node_inertia(m, rim, x, v).force; };
  const auto fv = [&](const VectorXd& x) -> VectorXd { return ftire::node_inertia(m, rim, p, x).force; };
  EXPECT_LT(relative_error(r.dforce_dp, central_jacobian(fp, p, kH)), kTol);
  EXPECT_LT(relative_error(r.dforce_dv, central_jacobian(fv, v, kH)), kTol);
  // a node spinning with the rim at radius R about y: centrifugal force m Omega^2 R outwards
  ftire::RimMotion spin;
  spin.angular_velocity = Vector3d(0, 90.0, 0);
  const ftire::NodeInertiaResult c = ftire::node_inertia(m, spin, ring_point(0.3, 0.4), Vector3d::Zero());
  EXPECT_LT((c.force - m * 90.0 * 90.0 * ring_point(0.3, 0.4)).norm(), 1e-12);
  // the centrifugal potential's gradient is the centrifugal force
  const auto vc = [&](const VectorXd& x) -> VectorXd {
    return VectorXd::Constant(1, ftire::node_inertia(m, spin, x, Vector3d::Zero()).centrifugal_potential);
  };
  EXPECT_LT(relative_error(-central_jacobian(vc, ring_point(0.3, 0.4), 1e-7).transpose(), c.force), kTol);
  // Coriolis: perpendicular to the velocity, no power
  const ftire::NodeInertiaResult g = ftire::node_inertia(m, spin, Vector3d::Zero(), v);
  EXPECT_NEAR(g.force.dot(v), 0.0, 1e-12);
}

TEST(BeltSectionInertia, CentrifugalTorsionAndBendingTerms) {
  const double j = 1e-4, w = 90.0;
  for (double q : {0.0, 0.05, -0.3}) {
    const ftire::SectionInertiaResult t = ftire::torsion_inertia(j, w, q);
    const auto vt = [&](double x) { return ftire::torsion_inertia(j, w, x).centrifugal_potential; };
    EXPECT_NEAR(t.force, -(vt(q + kH) - vt(q - kH)) / (2 * kH), 1e-9);
    const auto ft = [&](double x) { return ftire::torsion_inertia(j, w, x).force; };
    EXPECT_NEAR(t.dforce_dq, (ft(q + kH) - ft(q - kH)) / (2 * kH), 1e-6);
    const ftire::SectionInertiaResult b = ftire::bending_inertia(j, w, q);
    EXPECT_DOUBLE_EQ(b.force, j * w * w * q);
  }
}

}  // namespace
