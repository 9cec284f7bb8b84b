// The assembled FTire belt model (ftire/belt_model.h): the reference configuration is an
// equilibrium at every pressure, the assembled Jacobians equal finite differences of the
// assembled force in a general state (all elements incl. engaged flange springs, spinning and
// accelerating rim), the free belt (no rim elements) moves rigidly in its plane without force,
// the pressure law, the rim reaction (static balance with the external load), and the flange
// springs in the model (energy, progressive force-deflection, one-sided engagement under
// torsion, linearization).
//
// FD tolerance: steps 1e-7 m / 1e-7 rad; truncation (h/L)^2 ~ 1e-13, round-off
// eps |f| / (h |K|) ~ 1e-8 relative to the largest entry (|f| ~ pre-tension forces 1e3 N,
// |K| ~ EA/l0 ~ 1e8 N/m); accepted 1e-6.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SparseLU>
#include <cmath>
#include <numbers>
#include <random>

#include "belt_test_support.h"
#include "ftire/belt_modal.h"
#include "ftire/belt_model.h"
#include "ftire/error.h"

namespace {

using belt_test::central_jacobian;
using belt_test::relative_error;
using Eigen::Vector3d;
using Eigen::VectorXd;

constexpr double kPi = std::numbers::pi;

ftire::BeltParameters everything(int n) {
  ftire::BeltParameters p = belt_test::uniform_ring(n);
  for (ftire::DistributedRimElement* e : {&p.radial, &p.tangential, &p.lateral}) {
    e->stiffness_quadratic = 2.0e7;
    e->stiffness_cubic = 1.0e10;
    e->damping = 300.0;
    e->maxwell_stiffness = 0.1 * e->stiffness;
    e->maxwell_damping = 100.0;
    e->friction_stiffness = 0.2 * e->stiffness;
    e->friction_force = 500.0;
    e->pressure_sensitivity = 0.4;
  }
  p.torsion_to_rim.damping = 2.0;
  p.torsion_to_rim.pressure_sensitivity = 0.3;
  p.lateral_bending_to_rim.damping = 0.5;
  p.extension.pressure_sensitivity = 0.1;
  p.in_plane_bending.pressure_sensitivity = 0.5;
  p.out_of_plane_bending.pressure_sensitivity = 0.2;
  p.torsion.pressure_sensitivity = 0.2;
  // flange springs 4 mm inside the belt, about 7x the radial spring at contact
  p.flange.engage_radius = p.radius - 0.004;
  p.flange.stiffness = 1.0e7;
  p.flange.stiffness_quadratic = 1.0e10;
  p.flange.damping = 2.0e3;
  return p;
}

// u = (x, z, beta, kappa) of node i, the flange kernel's coordinates
Eigen::Vector4d flange_coordinates(const VectorXd& q, int i) {
  return {q(5 * i), q(5 * i + 2), q(5 * i + 3), q(5 * i + 4)};
}

double flange_gap(const ftire::BeltModel& model, const VectorXd& q, int i, double side) {
  return ftire::flange_spring(model.flange_law(), side, model.parameters().width,
                              flange_coordinates(q, i), Eigen::Vector4d::Zero())
      .gap;
}

Vector3d tangent(double theta) { return {std::cos(theta), 0.0, -std::sin(theta)}; }

// Static equilibrium f(q) = 0 with the rim at rest and the Maxwell elements relaxed
// (time step +inf; friction states from `previous`), by Newton's method from q:
// K dq = -f, K = df/dq. Returns |f|_inf at the result, evaluated into `f`.
double solve_static(const ftire::BeltModel& model, const ftire::BeltConditions& c,
                    const ftire::BeltState& previous, VectorXd& q, ftire::BeltForces& f) {
  const VectorXd v = VectorXd::Zero(model.dof_count());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  for (int it = 0; it < 40; ++it) {
    ftire::evaluate_belt(model, c, previous, q, v, INFINITY, true, f);
    if (it == 0) lu.analyzePattern(f.stiffness);
    lu.factorize(f.stiffness);
    const VectorXd dq = lu.solve(-f.force);
    q += dq;
    if (dq.lpNorm<Eigen::Infinity>() < 1e-14) break;
  }
  ftire::evaluate_belt(model, c, previous, q, v, INFINITY, false, f);
  return f.force.lpNorm<Eigen::Infinity>();
}

VectorXd perturbed(const ftire::BeltModel& model, std::mt19937& gen, double size) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  VectorXd q = ftire::reference_state(model).position;
  for (Eigen::Index k = 0; k < q.size(); ++k) q(k) += size * u(gen);
  return q;
}

TEST(BeltModel, ReferenceConfigurationIsAnEquilibriumAtEveryPressure) {
  const ftire::BeltModel model(everything(100));
  const ftire::BeltState s = ftire::reference_state(model);
  for (double p : {0.0, 1.5e5, 2.5e5, 3.5e5}) {
    ftire::BeltConditions c;
    c.pressure = p;
    ftire::BeltForces f;
    ftire::evaluate_belt(model, c, s, s.position, s.velocity, 1e-3, false, f);
    // balanced: below 1e-10 of the pre-tension's pull on one node, T 2 sin(pi/N), plus the
    // round-off of the stiff chord springs, (EA / l0) eps R with eps ~ 1e-15
    const double tol = 1e-10 * model.pretension(p) * 2.0 * std::sin(kPi / 100) +
                       1e-15 * model.extension_stiffness(p) * model.radius();
    EXPECT_LT(f.force.lpNorm<Eigen::Infinity>(), tol) << "p = " << p;
  }
  double total = 0.0;
  for (int i = 0; i < model.node_count(); ++i) total += model.mass_diagonal()(5 * i);
  EXPECT_NEAR(total, 6.0, 1e-12);
}

TEST(BeltModel, AssembledJacobiansMatchFiniteDifferences) {
  const ftire::BeltModel model(everything(12));
  std::mt19937 gen(11);
  ftire::BeltState prev = ftire::reference_state(model);
  prev.position = perturbed(model, gen, 0.003);
  for (std::size_t e = 0; e < prev.rim.size(); ++e)
    prev.rim[e] = {0.0005 * std::sin(double(e)), 0.001 * std::cos(double(e))};
  VectorXd q = perturbed(model, gen, 0.006);
  // node 0 pressed 7 mm in: both its flange springs engaged whatever the random state
  q.segment<3>(0) *= (model.radius() - 0.007) / std::hypot(q(0), q(2));
  int engaged = 0, open = 0;
  for (int i = 0; i < model.node_count(); ++i)
    for (double side : {1.0, -1.0}) (flange_gap(model, q, i, side) < 0.0 ? engaged : open)++;
  ASSERT_GE(engaged, 2);
  ASSERT_GE(open, 2);
  VectorXd v(model.dof_count());
  for (Eigen::Index k = 0; k < v.size(); ++k) v(k) = 0.3 * std::sin(1.7 * double(k));
  ftire::BeltConditions c;
  c.pressure = 2.2e5;
  c.rim.acceleration = Vector3d(2.0, 0.5, -9.81);
  c.rim.angular_velocity = Vector3d(0.5, 60.0, -0.2);
  c.rim.angular_acceleration = Vector3d(0.0, 40.0, 3.0);
  for (double h : {1e-3, 0.0}) {
    ftire::BeltForces f;
    ftire::evaluate_belt(model, c, prev, q, v, h, true, f);
    const auto fq = [&](const VectorXd& x) -> VectorXd {
      ftire::BeltForces g;
      ftire::evaluate_belt(model, c, prev, x, v, h, false, g);
      return g.force;
    };
    const auto fv = [&](const VectorXd& x) -> VectorXd {
      ftire::BeltForces g;
      ftire::evaluate_belt(model, c, prev, q, x, h, false, g);
      return g.force;
    };
    EXPECT_LT(relative_error(Eigen::MatrixXd(f.stiffness), central_jacobian(fq, q, 1e-7)), 1e-6)
        << "h = " << h;
    // f is affine in v (dampers, Coriolis), so a large step has no truncation error and less
    // round-off: h = 1e-3 m/s
    EXPECT_LT(relative_error(Eigen::MatrixXd(f.damping), central_jacobian(fv, v, 1e-3)), 1e-6)
        << "h = " << h;
    // the pattern is the same at every call (what the integrator's symbolic LU relies on)
    ftire::BeltForces g;
    ftire::evaluate_belt(model, c, prev, ftire::reference_state(model).position, v, h, true, g);
    EXPECT_EQ(g.stiffness.nonZeros(), f.stiffness.nonZeros());
  }
}

TEST(BeltModel, FreeBeltMovesRigidlyInItsPlaneWithoutForce) {
  // no rim elements: only extension (with pre-tension), bending, torsion coupling, pressure
  ftire::BeltParameters p = belt_test::uniform_ring(60);
  p.radial = p.tangential = p.lateral = {};
  p.torsion_to_rim = p.lateral_bending_to_rim = {};
  const ftire::BeltModel model(p);
  const ftire::BeltState s = ftire::reference_state(model);
  ftire::BeltConditions c;
  c.pressure = 2.5e5;
  const double scale = model.pretension(c.pressure) * 2.0 * std::sin(kPi / 60);
  for (double angle : {0.1, 1.0, -2.5}) {
    const Eigen::Matrix3d rot = Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix();
    const Vector3d shift(0.05, -0.02, 0.11);
    VectorXd q = s.position;
    for (int i = 0; i < model.node_count(); ++i)
      q.segment<3>(5 * i) = rot * s.position.segment<3>(5 * i) + shift;
    ftire::BeltForces f;
    ftire::evaluate_belt(model, c, s, q, s.velocity, 0.0, false, f);
    EXPECT_LT(f.force.lpNorm<Eigen::Infinity>(), 1e-9 * scale) << "angle " << angle;
  }
}

TEST(BeltModel, PressureLawScalesEveryStiffness) {
  EXPECT_DOUBLE_EQ(ftire::pressure_scaled(100.0, 0.5, 2.5e5, 2.5e5), 100.0);
  EXPECT_DOUBLE_EQ(ftire::pressure_scaled(100.0, 0.5, 1.25e5, 2.5e5), 75.0);
  EXPECT_DOUBLE_EQ(ftire::pressure_scaled(100.0, 2.0, 0.0, 2.5e5), 0.0);  // clipped at 0
  const ftire::BeltModel model(everything(100));
  const double arc = 2 * kPi * 0.3 / 100;
  EXPECT_NEAR(model.rim_law(ftire::RimDirection::kRadial, 1.5e5).stiffness,
              1.5e6 * arc * (1.0 + 0.4 * (0.6 - 1.0)), 1e-6);
  EXPECT_NEAR(model.in_plane_bending_stiffness(1.5e5), 6.0 * 0.8 / model.chord_length(), 1e-9);
  EXPECT_NEAR(model.pretension(2.0e5), 2.0e5 * 0.16 * 0.3 * std::cos(kPi / 100), 1e-9);
}

TEST(BeltModel, ForceIsMinusTheGradientOfThePotentialWithEngagedFlanges) {
  // conservative elements only (no dampers, Maxwell relaxed, friction sticking), rim spinning
  // at constant speed: f = -d(elastic + pressure + centrifugal)/dq, flange energy included
  ftire::BeltParameters p = everything(12);
  for (ftire::DistributedRimElement* e : {&p.radial, &p.tangential, &p.lateral}) {
    e->damping = 0.0;
    e->friction_force = 1e9;
  }
  p.torsion_to_rim.damping = p.lateral_bending_to_rim.damping = p.flange.damping = 0.0;
  const ftire::BeltModel model(p);
  std::mt19937 gen(5);
  const ftire::BeltState prev = ftire::reference_state(model);
  VectorXd q = perturbed(model, gen, 0.005);
  q.segment<3>(15) *= (model.radius() - 0.008) / std::hypot(q(15), q(17));  // node 3 engaged
  ASSERT_LT(flange_gap(model, q, 3, 1.0), 0.0);
  ftire::BeltConditions c;
  c.pressure = 2.0e5;
  c.rim.angular_velocity = Vector3d(0.0, 50.0, 0.0);
  const VectorXd v = VectorXd::Zero(model.dof_count());
  const auto potential = [&](const VectorXd& x) -> VectorXd {
    ftire::BeltForces g;
    ftire::evaluate_belt(model, c, prev, x, v, INFINITY, false, g);
    return VectorXd::Constant(1, g.energy.potential());
  };
  ftire::BeltForces f;
  ftire::evaluate_belt(model, c, prev, q, v, INFINITY, false, f);
  const VectorXd grad = central_jacobian(potential, q, 1e-7).transpose();
  // round-off of the energy difference: eps |E| / h with |E| ~ p b A ~ 2.3e3 J -> 2e-6 N
  // against forces ~ 1e3 N; accepted 1e-6 relative to the largest force
  EXPECT_LT(relative_error(-grad, f.force), 1e-6);
  // the flange's share is what makes it pass: without it the error is its force
  ftire::BeltParameters open_flange = p;
  open_flange.flange = {};
  ftire::BeltForces g;
  ftire::evaluate_belt(ftire::BeltModel(open_flange), c, prev, q, v, INFINITY, false, g);
  EXPECT_GT(relative_error(g.force, f.force), 1e-3);
}

TEST(BeltRimReaction, IsZeroInTheReferenceState) {
  const ftire::BeltModel model(everything(100));
  const ftire::BeltState s = ftire::reference_state(model);
  for (double p : {0.0, 1.5e5, 2.5e5, 3.5e5}) {
    ftire::BeltConditions c;
    c.pressure = p;
    ftire::BeltForces f;
    ftire::evaluate_belt(model, c, s, s.position, s.velocity, 1e-3, false, f);
    // round-off: the node-rim elongations are ~eps R, their forces ~1e-12 N per node
    EXPECT_LT(f.rim_force.norm(), 1e-9) << "p = " << p;
    EXPECT_LT(f.rim_moment.norm(), 1e-9) << "p = " << p;
  }
}

TEST(BeltRimReaction, IsMinusTheResultantOfTheStructureForcesInAnyState) {
  // rim at rest (no inertia forces), strongly deformed, moving: the structure's forces on the
  // belt are s = f - f_ext; whatever the state, the rim carries -sum s_i and
  // -sum (p_i x s_i + s_beta,i e_t(theta_i)) -- every element either has no resultant or is
  // accounted for. Tolerance: round-off of summing node forces of the pre-tension's size
  // (T ~ 1e4 N) over 12 nodes at lever 0.3 m, ~1e-11.
  const ftire::BeltModel model(everything(12));
  std::mt19937 gen(3);
  ftire::BeltState prev = ftire::reference_state(model);
  prev.position = perturbed(model, gen, 0.002);
  VectorXd q = perturbed(model, gen, 0.006);
  q.segment<3>(0) *= (model.radius() - 0.007) / std::hypot(q(0), q(2));  // flanges engaged
  VectorXd v(model.dof_count());
  for (Eigen::Index k = 0; k < v.size(); ++k) v(k) = 0.2 * std::cos(2.3 * double(k));
  ftire::BeltConditions c;
  c.pressure = 2.5e5;
  c.external_force = VectorXd::Zero(model.dof_count());
  for (Eigen::Index k = 0; k < v.size(); ++k)
    c.external_force(k) = 100.0 * std::sin(0.7 * double(k));
  for (double h : {1e-3, static_cast<double>(INFINITY)}) {
    ftire::BeltForces f;
    ftire::evaluate_belt(model, c, prev, q, v, h, false, f);
    const VectorXd s = f.force - c.external_force;
    Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
    for (int i = 0; i < model.node_count(); ++i) {
      const Vector3d si = s.segment<3>(5 * i);
      force -= si;
      moment -= Vector3d(q.segment<3>(5 * i)).cross(si) +
                s(5 * i + 3) * tangent(model.node_angle(i));
    }
    EXPECT_LT((f.rim_force - force).norm(), 1e-9) << "h = " << h;
    EXPECT_LT((f.rim_moment - moment).norm(), 1e-9) << "h = " << h;
    EXPECT_GT(f.rim_force.norm(), 100.0);
  }
}

TEST(BeltRimReaction, BalancesTheExternalLoadAtAStaticEquilibrium) {
  // loads on a few nodes (forces in every direction, torsion and bending moments), one node
  // pushed onto its flanges, pressure on, rim at rest, Maxwell relaxed; every element type
  // (friction sliding where loaded). At the equilibrium the rim carries the external load:
  //   rim_force = sum f_i,  rim_moment = sum p_i x f_i + sum m_beta,i e_t(theta_i)
  // (m_kappa has no resultant). Tolerance: the balance is an identity up to the residual r of
  // the Newton solution, |sum r_i| <= N |r|_inf and |sum p_i x r_i + r_beta e_t| <=
  // N (R + 1 m) |r|_inf; |r|_inf stops at the round-off of the stiff chord springs,
  // ~1e-15 (EA / l0) R ~ 1e-8 N.
  const int n = 40;
  const ftire::BeltModel model(everything(n));
  const ftire::BeltState ref = ftire::reference_state(model);
  ftire::BeltConditions c;
  c.pressure = 2.5e5;
  c.external_force = VectorXd::Zero(model.dof_count());
  const auto load = [&](int i, Vector3d f, double m_beta, double m_kappa) {
    c.external_force.segment<3>(5 * i) = f;
    c.external_force(5 * i + 3) = m_beta;
    c.external_force(5 * i + 4) = m_kappa;
  };
  load(20, {300.0, 800.0, 6000.0}, 4.0, 0.0);  // bottom node, pushed in (+z) onto the flanges
  load(19, {0.0, 500.0, 800.0}, 20.0, 0.0);
  load(5, {-200.0, -150.0, 100.0}, -20.0, 3.0);
  load(31, {100.0, 400.0, -500.0}, 10.0, -2.0);
  VectorXd q = ref.position;
  ftire::BeltForces f;
  const double residual = solve_static(model, c, ref, q, f);
  ASSERT_LT(residual, 1e-6);
  EXPECT_LT(flange_gap(model, q, 20, 1.0), 0.0);
  EXPECT_LT(flange_gap(model, q, 20, -1.0), 0.0);

  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Vector3d fi = c.external_force.segment<3>(5 * i);
    force += fi;
    moment += Vector3d(q.segment<3>(5 * i)).cross(fi) +
              c.external_force(5 * i + 3) * tangent(model.node_angle(i));
  }
  const double tol = n * (model.radius() + 1.0) * residual + 1e-9;
  EXPECT_LT((f.rim_force - force).norm(), tol) << f.rim_force.transpose();
  EXPECT_LT((f.rim_moment - moment).norm(), tol) << f.rim_moment.transpose();
  // the belt left the wheel plane: the couple of the pressure load (in the wheel plane, at
  // nodes off it) is part of the balance, far above the tolerance
  Vector3d pressure_couple = Vector3d::Zero();
  const double pb = c.pressure * model.parameters().width;
  for (int i = 0; i < n; ++i) {
    const Vector3d a = q.segment<3>(5 * i), b = q.segment<3>((5 * (i + 1)) % (5 * n));
    pressure_couple += 0.5 * pb * Vector3d(a.y() * b.x() - b.y() * a.x(), 0.0,
                                           a.y() * b.z() - b.y() * a.z());
  }
  EXPECT_GT(pressure_couple.norm(), 1e6 * tol);
  std::printf("pressure couple on the belt %.3f %.3f %.3f N m\n", pressure_couple.x(),
              pressure_couple.y(), pressure_couple.z());
  std::printf("rim force %.3f %.3f %.3f N, rim moment %.3f %.3f %.3f N m, |r| %.1e N\n",
              f.rim_force.x(), f.rim_force.y(), f.rim_force.z(), f.rim_moment.x(),
              f.rim_moment.y(), f.rim_moment.z(), residual);
}

// A linear ring of 60 nodes with flanges 8 mm inside: k' = 2e7 N/m^2 (13x the radial spring),
// k2' = 2e10 N/m^3. The flange pushes the belt edges, so its load reaches the node through
// the cross-section's bending kappa: condensing kappa out, the two flanges of a node act on
// its radius like 2 / (1/k + b^2 / (18 c_kappa)) (k the flange spring's tangent, c_kappa the
// section's bending stiffness to the rim, both per node). With the uniform ring's
// c_kappa' = 400 N m/rad per m that is 17 N/mm whatever k (the edges curl up); the stiff section
// c_kappa' = 2e4 N m/rad per m lets the flange springs show.
ftire::BeltParameters ring_with_flanges(double section_bending = 2.0e4) {
  ftire::BeltParameters p = belt_test::uniform_ring(60);
  p.lateral_bending_to_rim.stiffness = section_bending;
  p.flange.engage_radius = p.radius - 0.008;
  p.flange.stiffness = 2.0e7;
  p.flange.stiffness_quadratic = 2.0e10;
  return p;
}

// The condensed flange stiffness on a node's radius, 2 / (1/k + b^2 / (18 c_kappa)) [N/m].
double condensed_flange_stiffness(const ftire::BeltModel& model, double k_tangent) {
  const double b = model.parameters().width;
  const double c_kappa = model.bending_law(2.5e5).stiffness;
  return 2.0 / (1.0 / k_tangent + b * b / (18.0 * c_kappa));
}

// Pushes the bottom node (theta = pi) inwards (+z) with the force F_k = k dF, k = 1..steps,
// plus the torsion moment m_beta on it, solving each static equilibrium from the last.
struct PushCurve {
  std::vector<double> force, deflection, gap_left, gap_right;
  VectorXd q;
};
PushCurve push_bottom_node(const ftire::BeltModel& model, double step, int steps, double m_beta) {
  const int i = model.node_count() / 2;
  const ftire::BeltState ref = ftire::reference_state(model);
  ftire::BeltConditions c;
  c.pressure = 2.5e5;
  c.external_force = VectorXd::Zero(model.dof_count());
  PushCurve curve;
  curve.q = ref.position;
  for (int k = 1; k <= steps; ++k) {
    c.external_force(5 * i + 2) = k * step;
    c.external_force(5 * i + 3) = m_beta;
    ftire::BeltForces f;
    const double residual = solve_static(model, c, ref, curve.q, f);
    EXPECT_LT(residual, 1e-6) << "step " << k;
    curve.force.push_back(k * step);
    curve.deflection.push_back(model.radius() - std::hypot(curve.q(5 * i), curve.q(5 * i + 2)));
    curve.gap_left.push_back(flange_gap(model, curve.q, i, 1.0));
    curve.gap_right.push_back(flange_gap(model, curve.q, i, -1.0));
  }
  return curve;
}

TEST(BeltFlange, ForceDeflectionCurveTurnsProgressiveOnceTheFlangeEngages) {
  const ftire::BeltModel model(ring_with_flanges());
  ftire::BeltParameters no_flange_p = ring_with_flanges();
  no_flange_p.flange = {};
  const ftire::BeltModel no_flange(no_flange_p);
  const int steps = 24;
  const PushCurve with = push_bottom_node(model, 250.0, steps, 0.0);
  const PushCurve without = push_bottom_node(no_flange, 250.0, steps, 0.0);
  // incremental stiffness of each step [N/m]
  std::vector<double> k(steps);
  int first_engaged = -1;
  for (int s = 0; s < steps; ++s) {
    const double dd = with.deflection[s] - (s > 0 ? with.deflection[s - 1] : 0.0);
    k[s] = 250.0 / dd;
    if (first_engaged < 0 && with.gap_left[s] < 0.0) first_engaged = s;
    std::printf("F %6.0f N  deflection %7.3f mm  gap %7.3f mm  step stiffness %8.1f N/mm\n",
                with.force[s], 1e3 * with.deflection[s], 1e3 * with.gap_left[s], 1e-3 * k[s]);
  }
  ASSERT_GT(first_engaged, 2);
  ASSERT_LT(first_engaged, steps - 4);
  for (int s = 0; s < first_engaged; ++s) {
    // open: the flange contributes nothing, the curve is that of the belt alone (to solver
    // tolerance), and nearly linear (the pre-tensioned belt softens by 0.4 % a step)
    EXPECT_NEAR(with.deflection[s], without.deflection[s], 1e-12) << "step " << s;
    EXPECT_NEAR(with.gap_left[s], with.gap_right[s], 1e-12);
    EXPECT_NEAR(k[s], k[0], 0.05 * k[0]) << "step " << s;
  }
  // engaged (from the step after the one that crosses g = 0): stiffer than the belt alone by
  // at least the condensed flange stiffness at contact, and stiffer with every step
  // (progressive: k + 2 k2 |g| grows, and neighbours reach their flanges)
  const double k_contact = condensed_flange_stiffness(model, model.flange_law().stiffness);
  for (int s = first_engaged + 1; s < steps; ++s) {
    const double k_belt = 250.0 / (without.deflection[s] - without.deflection[s - 1]);
    EXPECT_GT(k[s] - k_belt, 0.9 * k_contact) << "step " << s;
    if (s > first_engaged + 1) {
      EXPECT_GT(k[s], k[s - 1]) << "step " << s;
    }
  }
  EXPECT_GT(k[steps - 1], 3.0 * k[0]);
}

TEST(BeltFlange, TorsionMakesOneFlangeEngageFirst) {
  // a torsion moment on the pushed node, as camber's lateral load brings: beta > 0 lifts the
  // left (+y) edge, so the right flange takes load first; the opposite moment mirrors it
  const ftire::BeltModel model(ring_with_flanges());
  for (const double m_beta : {30.0, -30.0}) {
    const PushCurve curve = push_bottom_node(model, 250.0, 24, m_beta);
    const std::vector<double>& first = m_beta > 0.0 ? curve.gap_right : curve.gap_left;
    const std::vector<double>& second = m_beta > 0.0 ? curve.gap_left : curve.gap_right;
    int s_first = -1, s_second = -1;
    for (int s = 0; s < 24; ++s) {
      EXPECT_LT(first[s], second[s]) << "m_beta " << m_beta << ", step " << s;
      if (s_first < 0 && first[s] < 0.0) s_first = s;
      if (s_second < 0 && second[s] < 0.0) s_second = s;
    }
    ASSERT_GE(s_first, 0);
    EXPECT_TRUE(s_second < 0 || s_second > s_first) << s_first << " " << s_second;
    const double beta = curve.q(5 * model.node_count() / 2 + 3);
    EXPECT_GT(beta * m_beta, 0.0);
    std::printf("m_beta %+.0f N m: beta %.4f rad, first flange engages at step %d, second at %d\n",
                m_beta, beta, s_first, s_second);
  }
}

TEST(BeltFlange, LinearizationContainsTheEngagedFlangeStiffness) {
  // linearize_belt takes K = -df/dq from evaluate_belt. At a state with the bottom node pushed
  // onto both flanges (symmetric: x_i = beta_i = 0), K differs from that of the same belt
  // without flanges by exactly the flange springs' -df/du at that node, and the node's point
  // stiffness 1 / (K^-1)_zz by exactly the condensed 2 / (1/k_t + b^2 / (18 c_kappa)),
  // k_t = k + 2 k2 |g| (symmetry decouples x and beta from z; kappa couples to z only through
  // the flanges). Soft section: the edges curl up and the flanges add little.
  for (const double section : {400.0, 2.0e4}) {
    const ftire::BeltModel model(ring_with_flanges(section));
    ftire::BeltParameters no_flange_p = ring_with_flanges(section);
    no_flange_p.flange = {};
    const ftire::BeltModel no_flange(no_flange_p);
    const PushCurve curve = push_bottom_node(model, 340.0, 10, 0.0);
    const int i = model.node_count() / 2;
    ASSERT_LT(curve.gap_left.back(), 0.0);
    ASSERT_LT(curve.gap_right.back(), 0.0);
    for (int j = 0; j < model.node_count(); ++j) {  // the neighbours are still open
      if (j != i) {
        ASSERT_GT(flange_gap(model, curve.q, j, 1.0), 0.0) << "node " << j;
      }
    }
    ftire::BeltState s = ftire::reference_state(model);
    s.position = curve.q;
    ftire::BeltConditions c;
    c.pressure = 2.5e5;
    const Eigen::MatrixXd k_with = ftire::linearize_belt(model, s, c).stiffness;
    const Eigen::MatrixXd k_without = ftire::linearize_belt(no_flange, s, c).stiffness;
    Eigen::Matrix4d expected = Eigen::Matrix4d::Zero();
    for (double side : {1.0, -1.0})
      expected -= ftire::flange_spring(model.flange_law(), side, model.parameters().width,
                                       flange_coordinates(curve.q, i), Eigen::Vector4d::Zero())
                      .dforce_du;
    const int idx[4] = {5 * i, 5 * i + 2, 5 * i + 3, 5 * i + 4};
    Eigen::MatrixXd expected_full = Eigen::MatrixXd::Zero(model.dof_count(), model.dof_count());
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) expected_full(idx[a], idx[b]) = expected(a, b);
    EXPECT_LT((k_with - k_without - expected_full).cwiseAbs().maxCoeff(),
              1e-9 * expected.cwiseAbs().maxCoeff());

    const auto point_stiffness = [&](const Eigen::MatrixXd& k) {
      return 1.0 / k.partialPivLu().inverse()(5 * i + 2, 5 * i + 2);
    };
    const double g = curve.gap_left.back();
    const ftire::FlangeLaw law = model.flange_law();
    const double k_t = law.stiffness - 2.0 * law.stiffness_quadratic * g;
    const double added = point_stiffness(k_with) - point_stiffness(k_without);
    EXPECT_NEAR(added, condensed_flange_stiffness(model, k_t), 1e-6 * added)
        << "c_kappa' " << section;
    std::printf("c_kappa' %.0f N m/rad per m: gap %.3f mm, flange spring tangent %.0f N/mm per "
                "side, added point stiffness %.1f N/mm\n",
                section, 1e3 * g, 1e-3 * k_t, 1e-3 * added);
    const ftire::BeltModalSummary modes = ftire::belt_modes(model, s, c, {});
    EXPECT_TRUE(modes.ok()) << modes.BriefReport();
  }
}

TEST(BeltModel, InvalidParametersAreReportedByName) {
  ftire::BeltParameters p = belt_test::uniform_ring(100);
  p.radial.maxwell_stiffness = 1e5;
  EXPECT_NE(p.Validate().find("radial.maxwell_damping"), std::string::npos);
  p = belt_test::uniform_ring(5);
  EXPECT_NE(p.Validate().find("node_count"), std::string::npos);
  EXPECT_THROW(ftire::BeltModel{p}, ftire::InputError);
  p = belt_test::uniform_ring(100);
  p.width = -0.1;
  EXPECT_NE(p.Validate().find("width"), std::string::npos);
  // flange: a stiffness without its radius, a radius outside the belt, no stiffness
  p = belt_test::uniform_ring(100);
  p.flange.stiffness = 1e7;
  EXPECT_NE(p.Validate().find("flange.engage_radius must be > 0"), std::string::npos);
  p.flange.engage_radius = 0.3;
  EXPECT_NE(p.Validate().find("flange.engage_radius must be < radius"), std::string::npos);
  p.flange.engage_radius = 0.29;
  EXPECT_TRUE(p.Validate().empty()) << p.Validate();
  p.flange.stiffness = 0.0;
  EXPECT_NE(p.Validate().find("flange.stiffness or"), std::string::npos);
  p.flange.stiffness_quadratic = -1.0;
  EXPECT_NE(p.Validate().find("flange.stiffness_quadratic must be finite and >= 0"),
            std::string::npos);
}

}  // namespace
