// The FTire tread and contact processor (ftire/tread.h): element kinematics and its Jacobian,
// the geometric stiffness, the contact forces' tangent against finite differences, and the
// contact element against an analytic Coulomb pull.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include <Eigen/Geometry>

#include "belt_test_support.h"
#include "ftire/belt_model.h"
#include "ftire/road.h"
#include "ftire/tread.h"

namespace {

using belt_test::central_jacobian;
using belt_test::relative_error;
using namespace ftire;

constexpr double kPi = 3.14159265358979323846;

TreadParameters test_tread(int lines, int per_segment) {
  TreadParameters p;
  p.width = 0.16;
  p.lines = lines;
  p.elements_per_segment = per_segment;
  p.rubber_modulus = 6e6;
  p.net_to_gross = 0.7;
  p.loss_factor = 0.15;
  p.cap_base_height = 0.0025;
  p.depth_y = {0.0};
  p.depth = {0.008};
  p.drop_y = {-0.08, 0.0, 0.08};
  p.drop = {0.004, 0.0, 0.004};
  p.surface_height = 0.012;
  return p;
}

Friction test_friction(double mu) {
  Friction f;
  f.adhesion = mu;
  f.sliding.sliding_speed = {0.0, 1.0, 10.0};
  f.sliding.mu = {mu, 0.95 * mu, 0.8 * mu};
  return f;
}

// A belt configuration away from the reference: every coordinate perturbed.
Eigen::VectorXd perturbed(const BeltModel& belt, double size, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q = reference_state(belt).position;
  for (Eigen::Index k = 0; k < q.size(); ++k) q(k) += size * u(rng);
  return q;
}

TEST(TreadKinematics, ReferenceSurfaceIsTheTreadContour) {
  // At the reference the belt line is the circle R e_r(theta) (displacement interpolation) and
  // the surface lies h(eta) outside it along e_r, at y = eta: exact up to round-off.
  const BeltModel belt(belt_test::uniform_ring(40));
  const TreadModel tread(belt, test_tread(5, 4), test_friction(1.0));
  const Eigen::VectorXd q = reference_state(belt).position;
  for (const TreadElement& e : tread.elements()) {
    const double theta = belt.node_angle(e.segment) + e.s * belt.angle_step();
    const Eigen::Vector3d expect((belt.radius() + e.height) * std::sin(theta), e.eta,
                                 (belt.radius() + e.height) * std::cos(theta));
    ASSERT_LT((tread_kinematics(belt, e, q).position - expect).norm(), 1e-14);
  }
  // the drop profile lowers the shoulder lines: eta = +-0.064 m sits 3.2 mm below the centre
  EXPECT_NEAR(tread.elements()[0].height, 0.012 - 0.004 * 0.064 / 0.08, 1e-15);
}

TEST(TreadKinematics, RigidTranslationMovesEverySurfacePointAlike) {
  // The Catmull-Rom weights sum to one, so a rigid translation of all nodes moves every
  // element by the same vector and leaves the normal unchanged.
  const BeltModel belt(belt_test::uniform_ring(40));
  const TreadModel tread(belt, test_tread(3, 5), test_friction(1.0));
  const Eigen::VectorXd q0 = reference_state(belt).position;
  Eigen::VectorXd q1 = q0;
  const Eigen::Vector3d d(0.003, -0.002, 0.005);
  for (int i = 0; i < belt.node_count(); ++i) q1.segment<3>(5 * i) += d;
  for (const TreadElement& e : tread.elements()) {
    const Eigen::Vector3d x0 = tread_kinematics(belt, e, q0).position;
    const Eigen::Vector3d x1 = tread_kinematics(belt, e, q1).position;
    ASSERT_LT((x1 - x0 - d).norm(), 1e-15);
  }
}

TEST(TreadKinematics, JacobianMatchesFiniteDifferences) {
  // Central differences with step 1e-6 m: truncation ~ h^2 |X'''| ~ 1e-12 / l^2 and round-off
  // eps |X| / h ~ 1e-10; 1e-7 relative holds both with margin.
  const BeltModel belt(belt_test::uniform_ring(30));
  const TreadModel tread(belt, test_tread(4, 3), test_friction(1.0));
  const Eigen::VectorXd q = perturbed(belt, 0.004, 7);
  for (std::size_t idx : {std::size_t(0), std::size_t(5), std::size_t(47), std::size_t(359)}) {
    const TreadElement& e = tread.elements()[idx];
    const TreadKinematics k = tread_kinematics(belt, e, q);
    Eigen::VectorXd local(20);
    for (int a = 0; a < 4; ++a) local.segment<5>(5 * a) = q.segment<5>(5 * k.nodes[a]);
    const auto x_of = [&](const Eigen::VectorXd& l) {
      Eigen::VectorXd full = q;
      for (int a = 0; a < 4; ++a) full.segment<5>(5 * k.nodes[a]) = l.segment<5>(5 * a);
      return Eigen::VectorXd(tread_kinematics(belt, e, full).position);
    };
    const Eigen::MatrixXd fd = central_jacobian(x_of, local, 1e-6);
    EXPECT_LT(relative_error(k.jacobian, fd), 1e-7) << "element " << idx;
  }
}

TEST(TreadKinematics, GeometricStiffnessMatchesFiniteDifferences) {
  // d(J^T F)/dq at fixed F: the second derivatives of X; step 1e-6, tolerance as above but
  // relative to the (small) geometric terms themselves, hence 1e-6.
  const BeltModel belt(belt_test::uniform_ring(30));
  const TreadModel tread(belt, test_tread(4, 3), test_friction(1.0));
  const Eigen::VectorXd q = perturbed(belt, 0.004, 11);
  const Eigen::Vector3d f(30.0, -12.0, 400.0);
  for (std::size_t idx : {std::size_t(2), std::size_t(50), std::size_t(300)}) {
    const TreadElement& e = tread.elements()[idx];
    const TreadKinematics k = tread_kinematics(belt, e, q);
    Eigen::VectorXd local(20);
    for (int a = 0; a < 4; ++a) local.segment<5>(5 * a) = q.segment<5>(5 * k.nodes[a]);
    const auto gen = [&](const Eigen::VectorXd& l) {
      Eigen::VectorXd full = q;
      for (int a = 0; a < 4; ++a) full.segment<5>(5 * k.nodes[a]) = l.segment<5>(5 * a);
      return Eigen::VectorXd(tread_kinematics(belt, e, full).jacobian.transpose() * f);
    };
    const Eigen::MatrixXd fd = central_jacobian(gen, local, 1e-6);
    EXPECT_LT(relative_error(tread_geometric_stiffness(belt, e, q, f), fd), 1e-6)
        << "element " << idx;
  }
}

// The belt pressed 4 mm onto a flat road under the bottom node (node N/2 at theta = pi), rim at
// the origin: height of the road = -(R + h) + 4 mm.
struct Pressed {
  BeltModel belt{belt_test::uniform_ring(40)};
  TreadModel tread;
  FlatRoad road;
  RimPose pose;
  Eigen::VectorXd q;
  // beta: TreadParameters::compression_progression (0: the linear column)
  explicit Pressed(double mu, double beta = 0.0)
      : tread(belt, with_progression(test_tread(4, 3), beta), test_friction(mu)),
        road(-(0.3 + 0.012) + 0.004) {
    q = perturbed(belt, 0.0005, 3);
  }
  static TreadParameters with_progression(TreadParameters p, double beta) {
    p.compression_progression = beta;
    return p;
  }
};

TEST(TreadContact, QuasiStaticTangentMatchesFiniteDifferences) {
  // Sticking elements (anchors from a first evaluation, then the belt moved a little so the
  // shear is nonzero): the force is smooth in q as long as no element changes stick/slip or
  // contact, which the small FD step (1e-7 m) does not. Tolerance 1e-5: the contact Jacobian
  // leaves out the dependence of the road plane on where the point is; on a flat road that is
  // zero, so what remains is FD error.
  // beta = 2: the progressive column (its tangent k_n (1 + 2 beta delta / t)), 4 mm into a
  // 10.5 mm column, so the progressive part is 40 % of the linear one at the deepest element
  for (auto [mu, beta] : {std::pair{2.0, 0.0}, std::pair{0.05, 0.0}, std::pair{2.0, 2.0},
                          std::pair{0.05, 2.0}}) {  // all stick / many slide
    Pressed s(mu, beta);
    ContactOptions co;
    co.time_step = INFINITY;
    ContactResult first;
    const TreadState none = initial_tread_state(s.tread);
    evaluate_contact(s.belt, s.tread, s.road, 0.0, s.pose, s.q, Eigen::VectorXd::Zero(s.q.size()),
                     none, co, first);
    ASSERT_GT(first.elements_in_contact, 10);
    Eigen::VectorXd q1 = s.q;
    for (int i = 0; i < s.belt.node_count(); ++i) q1(5 * i) += 0.0004;  // shear forwards
    ContactResult r;
    evaluate_contact(s.belt, s.tread, s.road, 0.0, s.pose, q1, Eigen::VectorXd::Zero(q1.size()),
                     first.state, co, r);
    // high friction: only the lightly loaded elements at the patch edge slide
    if (mu < 1.0) EXPECT_GT(r.elements_sliding, r.elements_in_contact / 2);
    else EXPECT_LT(r.elements_sliding, r.elements_in_contact / 4);
    const auto f = [&](const Eigen::VectorXd& at) {
      ContactResult c;
      ContactOptions o = co;
      o.with_jacobians = false;
      evaluate_contact(s.belt, s.tread, s.road, 0.0, s.pose, at, Eigen::VectorXd::Zero(at.size()),
                       first.state, o, c);
      return c.force;
    };
    const Eigen::MatrixXd fd = central_jacobian(f, q1, 1e-7);
    EXPECT_LT(relative_error(Eigen::MatrixXd(r.stiffness), fd), 1e-5) << "mu " << mu << " beta " << beta;
  }
}

// The pressed tread on a rolling rim (omega about y), moving forwards, with a random belt
// velocity of about 1 cm/s (seeded); returns the velocity.
Eigen::VectorXd roll(Pressed& s, unsigned seed) {
  s.pose.angular_velocity = Eigen::Vector3d(0.0, 3.0, 0.0);
  s.pose.velocity = Eigen::Vector3d(0.9, 0.0, 0.0);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd v(s.q.size());
  for (Eigen::Index k = 0; k < v.size(); ++k) v(k) = 0.01 * u(rng);
  return v;
}

TEST(TreadContact, DynamicTangentsMatchFiniteDifferences) {
  // With rates: d f / d q and d f / d q_dot at a rolling rim (omega about y), a moving rim and a
  // belt velocity, sticking friction; step 1e-7 (positions) and 1e-5 (velocities). The column
  // is progressive (beta = 2), which the linear one checks as a special case.
  Pressed s(2.0, 2.0);
  const Eigen::VectorXd v = roll(s, 5);
  ContactOptions co;
  co.time_step = 1e-3;
  ContactResult first, r;
  evaluate_contact(s.belt, s.tread, s.road, 0.0, s.pose, s.q, v, initial_tread_state(s.tread), co,
                   first);
  ASSERT_GT(first.elements_in_contact, 10);
  evaluate_contact(s.belt, s.tread, s.road, 1e-3, s.pose, s.q, v, first.state, co, r);
  const auto force = [&](const Eigen::VectorXd& at_q, const Eigen::VectorXd& at_v) {
    ContactResult c;
    ContactOptions o = co;
    o.with_jacobians = false;
    evaluate_contact(s.belt, s.tread, s.road, 1e-3, s.pose, at_q, at_v, first.state, o, c);
    return c.force;
  };
  const Eigen::MatrixXd fd_v =
      central_jacobian([&](const Eigen::VectorXd& x) { return force(s.q, x); }, v, 1e-5);
  EXPECT_LT(relative_error(Eigen::MatrixXd(r.damping), fd_v), 1e-6);
  // The position tangent leaves out d(J q_dot)/dq (documented); with q_dot of 1 cm/s against
  // the rolling speed that part is a small share, so compare at zero belt velocity.
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(v.size());
  ContactResult r0;
  evaluate_contact(s.belt, s.tread, s.road, 1e-3, s.pose, s.q, zero, first.state, co, r0);
  const Eigen::MatrixXd fd_q =
      central_jacobian([&](const Eigen::VectorXd& x) { return force(x, zero); }, s.q, 1e-7);
  EXPECT_LT(relative_error(Eigen::MatrixXd(r0.stiffness), fd_q), 1e-5);
}

TEST(TreadContact, FoldedRateTangentIsStiffnessPlusFactorTimesDamping) {
  // ContactOptions::rate_factor: the integrator's q_dot = q_dot_p + f (q - q_p) folds the rate
  // tangent into the position tangent. Reference: the separate tangents (each checked against
  // finite differences above) combined, K + f C; the same forces. Tolerance 1e-12 relative:
  // the same products summed in another order (rounding only).
  Pressed s(2.0);
  const Eigen::VectorXd v = roll(s, 7);
  ContactOptions co;
  co.time_step = 1e-3;
  ContactResult first, separate, folded;
  evaluate_contact(s.belt, s.tread, s.road, 0.0, s.pose, s.q, v, initial_tread_state(s.tread), co,
                   first);
  evaluate_contact(s.belt, s.tread, s.road, 1e-3, s.pose, s.q, v, first.state, co, separate);
  ContactOptions fo = co;
  fo.rate_factor = 0.5 / (0.25 * 1e-3);  // trapezoidal rule, h = 1 ms
  evaluate_contact(s.belt, s.tread, s.road, 1e-3, s.pose, s.q, v, first.state, fo, folded);
  ASSERT_GT(folded.elements_in_contact, 10);
  EXPECT_EQ(folded.damping.nonZeros(), 0);
  const Eigen::MatrixXd expected =
      Eigen::MatrixXd(separate.stiffness) + fo.rate_factor * Eigen::MatrixXd(separate.damping);
  EXPECT_LT(relative_error(Eigen::MatrixXd(folded.stiffness), expected), 1e-12);
  EXPECT_LT((folded.force - separate.force).cwiseAbs().maxCoeff(),
            1e-12 * separate.force.cwiseAbs().maxCoeff());
}

TEST(TreadContact, ProximityTestSkipsOnlyWhatCannotTouch) {
  // The rapid test must not change the result: the same evaluation on a road that reports no
  // bound (max_height = +infinity) gives the same forces.
  struct Unbounded final : Road {
    FlatRoad inner;
    explicit Unbounded(double h) : inner(h) {}
    RoadSample sample(double x, double y, double t) const override { return inner.sample(x, y, t); }
  };
  Pressed s(1.0);
  const Unbounded unbounded(-(0.3 + 0.012) + 0.004);
  ContactOptions co;
  co.time_step = INFINITY;
  ContactResult a, b;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(s.q.size());
  evaluate_contact(s.belt, s.tread, s.road, 0.0, s.pose, s.q, zero, initial_tread_state(s.tread),
                   co, a);
  evaluate_contact(s.belt, s.tread, unbounded, 0.0, s.pose, s.q, zero,
                   initial_tread_state(s.tread), co, b);
  EXPECT_EQ(a.elements_in_contact, b.elements_in_contact);
  EXPECT_EQ((a.force - b.force).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT(a.elements_tested, b.elements_tested / 4);  // most segments are skipped
}

TEST(TreadContact, NormalForceIsTheRubberColumnsCompression) {
  // Undeformed belt pressed by delta at the bottom: each element in contact carries
  // k_n (delta - (R + h)(1 - cos theta_e) ...) exactly; check the sum against a direct sum of
  // k_n * penetration over the elements (independent of the assembly).
  const BeltModel belt(belt_test::uniform_ring(60));
  TreadParameters tp = test_tread(6, 4);
  tp.drop_y.clear();
  tp.drop.clear();
  const TreadModel tread(belt, tp, test_friction(1.0));
  const double road_h = -(0.3 + 0.012) + 0.005;
  const FlatRoad road(road_h);
  ContactOptions co;
  co.time_step = INFINITY;
  ContactResult r;
  const Eigen::VectorXd q = reference_state(belt).position;
  evaluate_contact(belt, tread, road, 0.0, RimPose{}, q, Eigen::VectorXd::Zero(q.size()),
                   initial_tread_state(tread), co, r);
  double expect = 0.0;
  int count = 0;
  for (const TreadElement& e : tread.elements()) {
    const double theta = belt.node_angle(e.segment) + e.s * belt.angle_step();
    const double z = (0.3 + e.height) * std::cos(theta);
    if (z < road_h) {
      expect += e.normal_stiffness * (road_h - z);
      ++count;
    }
  }
  EXPECT_EQ(r.elements_in_contact, count);
  EXPECT_NEAR(r.total_force.z(), expect, 1e-9 * expect);
  EXPECT_NEAR(r.total_force.x(), 0.0, 1e-9 * expect);  // symmetric patch, no shear yet
  // the rubber area: strip * arc * net-to-gross per element
  const TreadElement& e0 = tread.elements()[0];
  EXPECT_NEAR(e0.area, (0.16 / 6) * (0.312 * 2 * kPi / 60 / 4) * 0.7, 1e-15);
}

TEST(TreadContact, AProgressiveColumnStiffensAsItIsSqueezed) {
  // The column law F_n = k_n delta (1 + beta delta / t), t = cap base + groove depth, against
  // the direct sum over the elements of the undeformed belt pressed 5 mm (as above); t from
  // the test's tread data (2.5 + 8 mm), k_n as the linear column's. At the deepest element
  // (delta = 5 mm) beta = 1.5 adds 71 % to the linear force.
  const BeltModel belt(belt_test::uniform_ring(60));
  TreadParameters tp = test_tread(6, 4);
  tp.drop_y.clear();
  tp.drop.clear();
  tp.compression_progression = 1.5;
  const double t = 0.0025 + 0.008;
  const TreadModel tread(belt, tp, test_friction(1.0));
  tp.compression_progression = 0.0;
  const TreadModel linear(belt, tp, test_friction(1.0));
  const double road_h = -(0.3 + 0.012) + 0.005;
  const FlatRoad road(road_h);
  ContactOptions co;
  co.time_step = INFINITY;
  const Eigen::VectorXd q = reference_state(belt).position;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
  ContactResult r, rl;
  evaluate_contact(belt, tread, road, 0.0, RimPose{}, q, zero, initial_tread_state(tread), co, r);
  evaluate_contact(belt, linear, road, 0.0, RimPose{}, q, zero, initial_tread_state(linear), co, rl);
  double expect = 0.0, expect_linear = 0.0;
  for (const TreadElement& e : tread.elements()) {
    const double theta = belt.node_angle(e.segment) + e.s * belt.angle_step();
    const double delta = road_h - (0.3 + e.height) * std::cos(theta);
    if (delta > 0.0) {
      expect += e.normal_stiffness * delta * (1.0 + 1.5 * delta / t);
      expect_linear += e.normal_stiffness * delta;
    }
  }
  ASSERT_GT(r.elements_in_contact, 20);
  EXPECT_EQ(r.elements_in_contact, rl.elements_in_contact);
  EXPECT_NEAR(r.total_force.z(), expect, 1e-9 * expect);
  EXPECT_NEAR(rl.total_force.z(), expect_linear, 1e-9 * expect_linear);
  EXPECT_GT(expect, 1.2 * expect_linear);  // the progression is not lost in the noise
  EXPECT_EQ(tread.elements()[0].normal_stiffness, linear.elements()[0].normal_stiffness);
}

// The undeformed belt (60 segments, 6 lines, 4 elements per segment) pressed 5 mm onto the
// plateau of a wide cleat whose leading edge lies at x_edge inside the footprint; the ground
// beside it is 50 mm lower (out of reach). The rim sits at the world origin plus lift.
struct OnAnEdge {
  static constexpr double kHeight = 0.05;
  BeltModel belt{belt_test::uniform_ring(60)};
  TreadModel tread;
  CleatRoad road;
  RimPose pose;
  double plateau = -(0.3 + 0.012) + 0.005;  // [m] plateau height in the rim's frame
  static TreadParameters params(int subpoints) {
    TreadParameters p = test_tread(6, 4);
    p.drop_y.clear();
    p.drop.clear();
    p.plane_spacing = 0.5 * 0.312 * 2 * kPi / 240;  // half the element spacing, as from a file
    p.subpoints = subpoints;
    return p;
  }
  static CleatSpec edge_at(double x_edge) {
    CleatSpec c;
    c.cleat.width = 1.0;
    c.cleat.height = kHeight;
    c.x_m = x_edge + 0.5;  // plateau for x >= x_edge
    return c;
  }
  OnAnEdge(int subpoints, double x_edge)
      : tread(belt, params(subpoints), test_friction(1.0)), road(edge_at(x_edge)) {
    pose.position = Eigen::Vector3d(0.0, 0.0, kHeight - plateau);
  }
};

TEST(TreadContact, AStripOverAnEdgeCarriesTheCoveredShareOfItsColumn) {
  // Hand calculation: the tip of an element of the undeformed belt sits at x = -(R + h)
  // sin(theta), z = (R + h) cos(theta) (rim frame; the bottom is theta = pi), its strip spans
  // [x - L/2, x + L/2] at that height, so with subpoints its column carries
  //   k_n max(0, plateau - z) clamp((x + L/2 - x_edge) / L, 0, 1),
  // the share of the strip over the plateau, whatever the number of points (a step is found by
  // bisection to 1e-13 m, so the tolerance is round-off). The point law instead carries an
  // element's whole column or nothing: at 7 edge places across one element it misses the
  // covered share by at least a fifth of a column somewhere, which shows what is tested.
  const double length = OnAnEdge(8, 0.0).tread.elements()[0].length;
  double point_law_miss = 0.0;
  for (int i = 0; i < 7; ++i) {
    const double x_edge = -0.011 + (i / 6.0) * length;
    for (int subpoints : {8, 1}) {
      OnAnEdge s(subpoints, x_edge);
      const Eigen::VectorXd q = reference_state(s.belt).position;
      ContactOptions co;
      co.time_step = INFINITY;
      ContactResult r;
      evaluate_contact(s.belt, s.tread, s.road, 0.0, s.pose, q, Eigen::VectorXd::Zero(q.size()),
                       initial_tread_state(s.tread), co, r);
      double expect = 0.0, column = 0.0;
      for (const TreadElement& e : s.tread.elements()) {
        const double theta = s.belt.node_angle(e.segment) + e.s * s.belt.angle_step();
        const double x = -(0.3 + e.height) * std::sin(theta);
        const double delta = s.plateau - (0.3 + e.height) * std::cos(theta);
        if (!(delta > 0.0)) continue;
        const double share = std::clamp((x + 0.5 * e.length - x_edge) / e.length, 0.0, 1.0);
        expect += e.normal_stiffness * delta * share;
        column = std::max(column, e.normal_stiffness * delta);
      }
      ASSERT_GT(r.elements_in_contact, 10);
      if (subpoints > 1) {
        EXPECT_NEAR(r.total_force.z(), expect, 1e-9 * expect) << "edge at " << x_edge;
        EXPECT_NEAR(r.total_force.x(), 0.0, 1e-9 * expect);  // the plateau's normal is vertical
      } else {
        point_law_miss = std::max(point_law_miss, std::abs(r.total_force.z() - expect) / column);
      }
    }
  }
  EXPECT_GT(point_law_miss, 0.2);
}

TEST(TreadContact, AStripsTangentsOverAnEdgeMatchFiniteDifferences) {
  // The strip integral's tangents, including how the compressed length of a strip moves with
  // the tip (a world-fixed step, a compression ending inside a strip), on the perturbed belt
  // over the cleat edge, friction sticking (mu 2) and sliding (mu 0.05), quasi-static and
  // with rates. The plateau's normal is vertical everywhere, so no left-out term (the force's
  // direction) applies and the tolerance is the finite differences' (step 1e-7 m, 1e-5 m/s),
  // as in the flat-road tests above. Without the step's length terms it misses by 0.17.
  for (double mu : {2.0, 0.05}) {
    OnAnEdge s(8, -0.0047);
    TreadParameters p = OnAnEdge::params(8);
    const TreadModel tread(s.belt, p, test_friction(mu));
    const Eigen::VectorXd q = perturbed(s.belt, 0.0005, 3);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    for (bool with_rates : {false, true}) {
      ContactOptions co;
      co.time_step = with_rates ? 1e-3 : INFINITY;
      RimPose pose = s.pose;
      Eigen::VectorXd v = zero;
      if (with_rates) {
        pose.angular_velocity = Eigen::Vector3d(0.0, 3.0, 0.0);
        pose.velocity = Eigen::Vector3d(0.9, 0.0, 0.0);
      }
      ContactResult first, r;
      evaluate_contact(s.belt, tread, s.road, 0.0, pose, q, v, initial_tread_state(tread), co,
                       first);
      ASSERT_GT(first.elements_in_contact, 10);
      Eigen::VectorXd q1 = q;
      for (int i = 0; i < s.belt.node_count(); ++i) q1(5 * i) += 0.0002;  // shear forwards
      evaluate_contact(s.belt, tread, s.road, 1e-3, pose, q1, v, first.state, co, r);
      const auto force = [&](const Eigen::VectorXd& at_q, const Eigen::VectorXd& at_v) {
        ContactResult c;
        ContactOptions o = co;
        o.with_jacobians = false;
        evaluate_contact(s.belt, tread, s.road, 1e-3, pose, at_q, at_v, first.state, o, c);
        return c.force;
      };
      const Eigen::MatrixXd fd_q =
          central_jacobian([&](const Eigen::VectorXd& x) { return force(x, v); }, q1, 1e-7);
      EXPECT_LT(relative_error(Eigen::MatrixXd(r.stiffness), fd_q), 1e-5)
          << "mu " << mu << (with_rates ? " with rates" : " quasi-static");
      if (with_rates) {
        const Eigen::MatrixXd fd_v =
            central_jacobian([&](const Eigen::VectorXd& x) { return force(q1, x); }, v, 1e-5);
        EXPECT_LT(relative_error(Eigen::MatrixXd(r.damping), fd_v), 1e-6) << "mu " << mu;
      }
    }
  }
}

TEST(TreadContact, SubpointsChangeNothingOnAFlatRoad) {
  // The strip integral is used only where the road is not planar under an element; on a flat
  // road the contact is the point law's to the bit.
  Pressed a(1.0);
  TreadParameters p = Pressed::with_progression(test_tread(4, 3), 0.0);
  p.subpoints = 8;
  const TreadModel tread8(a.belt, p, test_friction(1.0));
  ContactOptions co;
  co.time_step = 1e-3;
  const Eigen::VectorXd v = roll(a, 7);
  ContactResult r1, r8;
  evaluate_contact(a.belt, a.tread, a.road, 0.0, a.pose, a.q, v, initial_tread_state(a.tread), co,
                   r1);
  evaluate_contact(a.belt, tread8, a.road, 0.0, a.pose, a.q, v, initial_tread_state(tread8), co,
                   r8);
  ASSERT_GT(r1.elements_in_contact, 10);
  EXPECT_EQ(r1.elements_in_contact, r8.elements_in_contact);
  EXPECT_EQ(r1.force, r8.force);
  EXPECT_EQ(r1.contact_area, r8.contact_area);
}

TEST(TreadContact, CircularPullKeepsCoulombForceOppositeTheSlip) {
  // One contact element dragged round a circle on the road (rim translated on a circle of
  // 5 mm radius, belt rigid): once it slides, |F_t| = mu_slide(v) F_n and the force points
  // against the slip velocity. The slip direction is known to the update only through the
  // implicit return mapping (no per-axis treatment), so a 1 deg bound tests its isotropy.
  const BeltModel belt(belt_test::uniform_ring(40));
  TreadParameters tp = test_tread(1, 1);
  tp.width = 0.01;
  const TreadModel tread(belt, tp, test_friction(0.8));
  // only the element of segment N/2 - 1 near the bottom touches: its surface point at
  // theta = pi - Delta/2; put the road 0.5 mm into it
  const TreadElement* bottom = nullptr;
  std::size_t index = 0;
  for (std::size_t i = 0; i < tread.elements().size(); ++i)
    if (tread.elements()[i].segment == belt.node_count() / 2 - 1) {
      bottom = &tread.elements()[i];
      index = i;
    }
  ASSERT_NE(bottom, nullptr);
  const Eigen::VectorXd q = reference_state(belt).position;
  // turn the rim by Delta/2 so that this element is the lowest (theta = pi) and its neighbour
  // stays 3.8 mm above the road
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(0.5 * belt.angle_step(), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const double zs = (turn * tread_kinematics(belt, *bottom, q).position).z();
  const FlatRoad road(zs + 0.0005);
  const double h = 1e-4, radius = 0.005, w = 2 * kPi * 10.0;  // 10 Hz circle, 0.31 m/s
  TreadState state = initial_tread_state(tread);
  ContactOptions co;
  co.time_step = h;
  co.with_jacobians = false;
  double worst_deg = 0.0, worst_ratio = 0.0;
  int sliding_steps = 0;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * h;
    RimPose pose;
    pose.rotation = turn;
    pose.position = Eigen::Vector3d(radius * std::cos(w * t), radius * std::sin(w * t), 0.0);
    pose.velocity = Eigen::Vector3d(-radius * w * std::sin(w * t), radius * w * std::cos(w * t), 0.0);
    ContactResult r;
    evaluate_contact(belt, tread, road, t, pose, q, Eigen::VectorXd::Zero(q.size()), state, co, r);
    ASSERT_EQ(r.elements_in_contact, 1);
    if (k > 100 && r.elements_sliding == 1) {
      ++sliding_steps;
      const Eigen::Vector2d ft = r.total_force.head<2>();
      const double fn = r.total_force.z();
      // the tip's slip velocity from its anchor's motion over the step (world points)
      const Eigen::Vector2d slip =
          ((r.state.elements[index].anchor - state.elements[index].anchor) / h).head<2>();
      const double cosang = -ft.dot(slip) / (ft.norm() * slip.norm());
      worst_deg = std::max(worst_deg, std::acos(std::min(1.0, cosang)) * 180.0 / kPi);
      FrictionLaw law(test_friction(0.8));
      worst_ratio = std::max(worst_ratio,
                             std::abs(ft.norm() / (law.mu_sliding(slip.norm()) * fn) - 1.0));
    }
    state = r.state;
  }
  EXPECT_GT(sliding_steps, 250);
  EXPECT_LT(worst_deg, 1.0);
  // |F| = mu_slide(|s|) F_n is what the return mapping solves to 1e-13; the anchors are stored
  // as world points and re-projected, so 1e-9 bounds that bookkeeping
  EXPECT_LT(worst_ratio, 1e-9);
}

}  // namespace
