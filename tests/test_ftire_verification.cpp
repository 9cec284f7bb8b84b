// Verification of the FTire time-domain model with tread and road (ftire/ftire_model.h): each
// test checks the model against something independent of the code path it exercises -- step
// refinement, the static solver, a linearization, an energy balance, a closed-form estimate --
// and says in a comment why its tolerance is what it is (DESIGN.md section 9).
//
// All tests run the hand-parameterized 205/55 R16 fixture on a coarse discretization (60 belt
// segments, 4 contact lines, 5 mm element spacing: 1440 contact elements) so that the whole
// executable stays well under a minute in Release. Figures are printed (one line per figure) for
// the record.
//
// Known deficiencies found by these tests are marked with GTEST_SKIP() and say why; their checks
// stay in place, unchanged, behind the skip.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ftire/belt_modal.h"
#include "ftire/belt_model.h"
#include "ftire/belt_parameters.h"
#include "ftire/ftire_model.h"
#include "ftire/ftire_rigs.h"
#include "ftire/ftire_static.h"
#include "ftire/tire_data.h"

namespace {

using namespace ftire;
constexpr double kPi = 3.14159265358979323846;
constexpr double kNominalPressure = 2.5e5;  // [Pa] the fixture's operating.nominal_pressure
constexpr double kLoad = 4000.0;            // [N] preload of the standing and rolling cases

const std::string kFixture =
    std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/hand_205_55R16.yaml";

// The fixture with the coarse discretization (the belt data are per metre of circumference, so
// they keep their meaning at 60 segments).
const TireDataFile& coarse_file() {
  static const TireDataFile file = [] {
    TireDataFile f = load_tire_data_file(kFixture);
    f.basic.discretization.belt_segments = 60;
    f.basic.discretization.contact_lines = 4;
    f.basic.discretization.contact_spacing = 0.005;
    return f;
  }();
  return file;
}

// The model of the coarse fixture, its belt parameters edited by `edit` (if given).
std::unique_ptr<FTireModel> make_model(const std::function<void(BeltParameters&)>& edit = {}) {
  const TireDataFile& f = coarse_file();
  BeltParameters b = belt_parameters_from(f, kFixture);
  if (edit) edit(b);
  const double arc = b.radius * 2.0 * kPi / b.node_count;
  const TreadParameters t = tread_parameters_from(f, b.radius, arc, kFixture);
  return std::make_unique<FTireModel>(b, t, f.basic.friction);
}

// Static flat preload to F_z = load (FTire/static, load control).
FTireStaticCaseSummary preload(const FTireModel& model, double pressure, double load) {
  FTireStaticCaseOptions so;
  so.pressure = pressure;
  so.load_n = load;
  so.steps = 5;
  return ftire_static_load_case(model, so);
}

double loaded_height(const FTireStaticCaseSummary& pre) {
  return pre.touch_height_m - pre.steps.back().deflection_m;
}

// The rim-centre height at which the unloaded tread just touches the road plane at camber
// gamma (as ftire_static_load_case computes it).
double touch_height(const FTireModel& model, double camber) {
  const FTireState ref = ftire_reference_state(model);
  const Eigen::Matrix3d q0 = wheel_rotation(0.0, camber, 0.0);
  double lowest = 0.0;
  for (const TreadElement& e : model.tread().elements())
    lowest = std::max(
        lowest, -(q0 * tread_kinematics(model.belt(), e, ref.belt.position).position).z());
  return lowest;
}

RimPose standing_pose(double height, double camber = 0.0) {
  RimPose p;
  p.position = Eigen::Vector3d(0.0, 0.0, height);
  p.rotation = wheel_rotation(0.0, camber, 0.0);
  return p;
}

// Straight rolling at speed v [m/s] and spin omega [rad/s], axle held at `height`.
RimTrajectory rolling_trajectory(double v, double omega, double height) {
  return [=](double t) {
    RimKinematics k;
    k.pose.position = Eigen::Vector3d(v * t, 0.0, height);
    k.pose.rotation = wheel_rotation(0.0, 0.0, omega * t);
    k.pose.velocity = Eigen::Vector3d(v, 0.0, 0.0);
    k.pose.angular_velocity = Eigen::Vector3d(0.0, omega, 0.0);
    return k;
  };
}

// Smallest flange gap g = rho + s (b/2) beta + kappa b/6 - r_e over the nodes (belt_elements.h,
// flange_spring), side s = +1 (left, +y) or -1.
double min_flange_gap(const FTireModel& model, const FTireState& st, double side) {
  const BeltModel& b = model.belt();
  const double w = b.parameters().width, re = b.parameters().flange.engage_radius;
  const Eigen::VectorXd& q = st.belt.position;
  double g = INFINITY;
  for (int i = 0; i < b.node_count(); ++i) {
    const double rho = std::hypot(q(5 * i + kBeltX), q(5 * i + kBeltZ));
    g = std::min(g, rho + side * 0.5 * w * q(5 * i + kBeltTorsion) +
                        q(5 * i + kBeltBending) * w / 6.0 - re);
  }
  return g;
}

// ----- 0. the dissipation outputs --------------------------------------------------------------

TEST(FTireVerification, BeltDissipationPowerIsTheDampingQuadraticForm) {
  // Reference: the assembled damping Jacobian C = df/dv. Every damper of the belt is linear in
  // the velocities, F = c g.v on a measure with gradient g, so the power it dissipates is
  // c (g.v)^2 = -v^T C_element v; the gyroscopic part of C (spinning rim) is antisymmetric and
  // does no work. With the Maxwell and friction states frozen (time step 0) the dissipation
  // output must equal -v^T C v for any v, to round-off (1e-12 relative). Flange springs engaged
  // (30 mm deflection) and given a damper so that their term is covered too.
  const auto model = make_model([](BeltParameters& b) {
    b.lateral_bending_to_rim.stiffness = 2e4;
    b.flange.engage_radius = b.radius - 0.020;
    b.flange.stiffness = 1e7;
    b.flange.damping = 200.0;
    b.lateral_bending_to_rim.damping = 1.0;
  });
  FTireStaticCaseOptions so;
  so.pressure = kNominalPressure;
  so.deflection_m = 0.030;
  so.steps = 10;
  const FTireStaticCaseSummary pre = ftire_static_load_case(*model, so);
  ASSERT_TRUE(pre.converged) << pre.message;
  ASSERT_LT(std::min(min_flange_gap(*model, pre.final_state, 1.0),
                     min_flange_gap(*model, pre.final_state, -1.0)),
            0.0);
  BeltConditions bc;
  bc.pressure = kNominalPressure;
  bc.rim.angular_velocity = Eigen::Vector3d(0.0, 50.0, 0.0);
  std::srand(7);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd v = 0.5 * Eigen::VectorXd::Random(model->belt().dof_count());
    BeltForces bf;
    evaluate_belt(model->belt(), bc, pre.final_state.belt, pre.final_state.belt.position, v, 0.0,
                  true, bf);
    const double quadratic = -v.dot(bf.damping * v);
    std::printf("[dissipation] belt: %.10g W, -v^T C v %.10g W\n", bf.dissipation_power, quadratic);
    EXPECT_GT(bf.dissipation_power, 0.0);
    EXPECT_NEAR(bf.dissipation_power, quadratic, 1e-12 * quadratic);
  }
}

TEST(FTireVerification, TreadDampingPowerIsTheDampingQuadraticForm) {
  // Reference: the contact processor's damping Jacobian C = d f / d q_dot. For elements in
  // contact that stick, the normal damper c_n delta_dot and the shear damper c_t p_dot are the
  // only velocity terms (rim at rest, road still), so their power c_n delta_dot^2 + c_t |p_dot|^2
  // is -q_dot^T C q_dot; clipped elements have neither. Standing 4 kN state, small random belt
  // velocities (no element may slide: then the force is not linear in the rate), 0.1 ms step.
  const auto model = make_model();
  const FTireStaticCaseSummary pre = preload(*model, kNominalPressure, kLoad);
  ASSERT_TRUE(pre.converged) << pre.message;
  const FlatRoad road;
  ContactOptions co;
  co.time_step = 1e-4;
  std::srand(11);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd v = 1e-3 * Eigen::VectorXd::Random(model->belt().dof_count());
    ContactResult cr;
    evaluate_contact(model->belt(), model->tread(), road, 0.0, standing_pose(loaded_height(pre)),
                     pre.final_state.belt.position, v, pre.final_state.tread, co, cr);
    ASSERT_EQ(cr.elements_sliding, 0);
    const double quadratic = -v.dot(cr.damping * v);
    std::printf("[dissipation] tread: %.10g W, -v^T C v %.10g W (%d elements in contact)\n",
                cr.damping_power, quadratic, cr.elements_in_contact);
    EXPECT_GT(cr.damping_power, 0.0);
    EXPECT_NEAR(cr.damping_power, quadratic, 1e-10 * quadratic);
  }
}

// ----- 1. observed order of the integrator with contact -------------------------------------

TEST(FTireVerification, IntegratorOrderWithContact) {
  // Reference: step refinement. The standing tire, preloaded statically to 4 kN, is pushed
  // down by a smooth rim motion z(t) = z0 - A (1 - cos(2 pi f t)), A = 2 mm, f = 20 Hz, over one
  // period (elements enter and leave the growing and shrinking footprint), integrated with
  // h = 1, 1/2, 1/4, 1/8 ms, with FTire's default generalized-alpha (rho_inf = 0.8) and the
  // trapezoidal rule (rho_inf = 1). Both are second order for smooth loads; the contact forces
  // are only piecewise smooth (elements touch down with a damper force, anchors are set at the
  // end of a step), which may lower it, hence the issue's bound 0.9 on log2(e(h) / e(h/2)), e the
  // difference to the h/8 run (Fz at t_end and the belt state).
  const auto model = make_model();
  const FTireStaticCaseSummary pre = preload(*model, kNominalPressure, kLoad);
  ASSERT_TRUE(pre.converged) << pre.message;
  const double z0 = loaded_height(pre);
  const double a = 0.002, w = 2.0 * kPi * 20.0, t_end = 0.05;
  const RimTrajectory traj = [=](double t) {
    RimKinematics k;
    k.pose.position = Eigen::Vector3d(0.0, 0.0, z0 - a * (1.0 - std::cos(w * t)));
    k.pose.velocity = Eigen::Vector3d(0.0, 0.0, -a * w * std::sin(w * t));
    k.acceleration = Eigen::Vector3d(0.0, 0.0, -a * w * w * std::cos(w * t));
    return k;
  };
  const FlatRoad road;
  for (const double rho : {FTireSimulationOptions{}.integrator.spectral_radius, 1.0}) {
    FTireSimulationOptions opt;
    opt.gravity = 0.0;  // the static preload has none: start in equilibrium
    opt.integrator.spectral_radius = rho;
    std::vector<double> fz;
    std::vector<Eigen::VectorXd> q;
    int max_contact = 0;
    for (int level = 0; level < 4; ++level) {
      const double h = 1e-3 / (1 << level);
      FTireSimulation sim(*model, road, opt);
      sim.initialize(pre.final_state, traj, kNominalPressure);
      const int n = static_cast<int>(std::lround(t_end / h));
      for (int k = 0; k < n; ++k) {
        const FTireStepSummary r = sim.step(h);
        ASSERT_TRUE(r.converged) << r.message;
        max_contact = std::max(max_contact, sim.output().elements_in_contact);
      }
      fz.push_back(sim.output().force_c.z());
      q.push_back(sim.state().belt.position);
    }
    const double ef[3] = {std::abs(fz[0] - fz[3]), std::abs(fz[1] - fz[3]),
                          std::abs(fz[2] - fz[3])};
    const double eq[3] = {(q[0] - q[3]).lpNorm<Eigen::Infinity>(),
                          (q[1] - q[3]).lpNorm<Eigen::Infinity>(),
                          (q[2] - q[3]).lpNorm<Eigen::Infinity>()};
    std::printf("[order] rho_inf %.1f: elements in contact %d at the preload, %d at the deepest\n",
                rho, pre.steps.back().elements_in_contact, max_contact);
    std::printf("[order] rho_inf %.1f: Fz(t_end) = %.6f %.6f %.6f %.6f N at h = 1, 1/2, 1/4, 1/8 "
                "ms\n",
                rho, fz[0], fz[1], fz[2], fz[3]);
    std::printf("[order] rho_inf %.1f: e_Fz = %.4g %.4g %.4g N, order %.3f (%.3f); e_q = %.3g %.3g "
                "%.3g m, order %.3f (%.3f)\n",
                rho, ef[0], ef[1], ef[2], std::log2(ef[0] / ef[1]), std::log2(ef[1] / ef[2]),
                eq[0], eq[1], eq[2], std::log2(eq[0] / eq[1]), std::log2(eq[1] / eq[2]));
    EXPECT_GT(max_contact, pre.steps.back().elements_in_contact);  // the footprint did change
    EXPECT_GE(std::log2(ef[0] / ef[1]), 0.9);
    EXPECT_GE(std::log2(eq[0] / eq[1]), 0.9);
  }
}

// ----- 2. pressure step ----------------------------------------------------------------------

TEST(FTireVerification, PressureStepSettlesToTheStaticSolutionWithoutAKick) {
  // Standing tire at the 4 kN static height (2.5 bar), rim held; at t_s = 20 ms the pressure drops
  // to 2.0 bar (FTireSimulation::set_pressure). References:
  //  * the instantaneous response: the rim force of the unchanged belt at the new pressure (the
  //    stiffnesses follow the pressure law at once); the first output after the step may differ
  //    from it only by the motion within that step, |dFz| <= h max|dFz/dt|;
  //  * the settled response: solve_ftire_static at 2.0 bar from the same (pre-step) state, the
  //    mean over the last 50 ms of a 300 ms run within 1 % (issue's bound; the damped belt decays
  //    by exp(-zeta omega t) ~ 1e-3 within it) and its ripple below 1 %;
  //  * no step-size dependent kick: the step method sees the pressure drop inside one step
  //    (generalized-alpha weights f0 at the old and f1 at the new pressure: a step delayed by
  //    alpha_f h), and elements that touch down in the transient do so somewhere inside a step;
  //    neither is resolved finer than h. So the responses at h and h/2 may differ by at most what
  //    Fz changes within one step at its fastest, h max|dFz/dt|, and at h/2 and h/4 by half of it;
  //    a kick of the scheme would not shrink with h. No gravity (the static solve has none).
  const auto model = make_model();
  const double p0 = kNominalPressure, p1 = 2.0e5, t_s = 0.02;
  const FTireStaticCaseSummary pre = preload(*model, p0, kLoad);
  ASSERT_TRUE(pre.converged) << pre.message;
  const double height = loaded_height(pre);
  const FlatRoad road;
  FTireState settled = pre.final_state;
  FTireOutput reference;
  const FTireStaticSummary r = solve_ftire_static(*model, road, standing_pose(height), p1,
                                                  FTireStaticOptions{}, settled, reference);
  ASSERT_TRUE(r.converged) << r.message;
  BeltConditions at_new;
  at_new.pressure = p1;
  BeltForces jump;
  evaluate_belt(model->belt(), at_new, pre.final_state.belt, pre.final_state.belt.position,
                pre.final_state.belt.velocity, 0.0, false, jump);

  const RimTrajectory traj = [=](double) {
    RimKinematics k;
    k.pose.position = Eigen::Vector3d(0.0, 0.0, height);
    return k;
  };
  FTireSimulationOptions opt;
  opt.gravity = 0.0;
  const double h = 5e-4;
  std::vector<std::vector<double>> runs;  // Fz at every step, from t = 0
  for (int level = 0; level < 3; ++level) {
    const double hl = h / (1 << level);
    const double t_end = level == 0 ? 0.3 : 0.08;
    FTireSimulation sim(*model, road, opt);
    sim.initialize(pre.final_state, traj, p0);
    std::vector<double> fz{sim.output().force_c.z()};
    const int n = static_cast<int>(std::lround(t_end / hl));
    for (int k = 1; k <= n; ++k) {
      if (std::abs(sim.state().time - t_s) < 0.25 * hl) sim.set_pressure(p1);
      const FTireStepSummary s = sim.step(hl);
      ASSERT_TRUE(s.converged) << s.message;
      fz.push_back(sim.output().force_c.z());
    }
    runs.push_back(fz);
  }
  const int ks = static_cast<int>(std::lround(t_s / h));  // index of t_s in the h run
  // instantaneous jump and the largest rate after it (h/4 run)
  double rate = 0.0;
  for (std::size_t k = 4 * ks + 2; k < runs[2].size(); ++k)
    rate = std::max(rate, std::abs(runs[2][k] - runs[2][k - 1]) / (0.25 * h));
  const double first = runs[0][ks + 1];
  // settled: mean and ripple over the last 50 ms
  const std::size_t n_tail = static_cast<std::size_t>(std::lround(0.05 / h));
  double mean = 0.0, lo = INFINITY, hi = -INFINITY;
  for (std::size_t k = runs[0].size() - n_tail; k < runs[0].size(); ++k) {
    mean += runs[0][k] / n_tail;
    lo = std::min(lo, runs[0][k]);
    hi = std::max(hi, runs[0][k]);
  }
  // differences between the step sizes at the common output times up to 80 ms
  double e1 = 0.0, e2 = 0.0;
  for (std::size_t k = 0; k <= static_cast<std::size_t>(std::lround(0.08 / h)); ++k) {
    e1 = std::max(e1, std::abs(runs[0][k] - runs[1][2 * k]));
    e2 = std::max(e2, std::abs(runs[1][2 * k] - runs[2][4 * k]));
  }
  std::printf("[pressure] Fz before %.3f N; instantaneous at 2.0 bar %.3f N, first output %.3f N "
              "(bound h max|dFz/dt| = %.2f N)\n",
              runs[0][ks], jump.rim_force.z(), first, h * rate);
  std::printf("[pressure] static at 2.0 bar %.4f N; dynamic mean of the last 50 ms %.4f N, "
              "ripple %.4f N\n",
              reference.force_c.z(), mean, hi - lo);
  std::printf("[pressure] max |Fz_h - Fz_h/2| = %.3f N (bound %.2f N), max |Fz_h/2 - Fz_h/4| = "
              "%.3f N (bound %.2f N), h = 0.5 ms\n",
              e1, h * rate, e2, 0.5 * h * rate);
  EXPECT_NEAR(first, jump.rim_force.z(), h * rate);
  EXPECT_NEAR(mean, reference.force_c.z(), 0.01 * reference.force_c.z());
  EXPECT_LT(hi - lo, 0.01 * reference.force_c.z());
  EXPECT_LT(e1, h * rate);
  EXPECT_LT(e2, 0.5 * h * rate);
  EXPECT_LT(e2, e1);
}

// ----- 3. and 8. cleat runs ------------------------------------------------------------------

// The cleat test at 30 km/h over a 20 x 10 mm rectangular cleat, 4 kN preload, at the default
// substep threshold (1 deg) and at half of it; long enough (1 m after the cleat) for the tail.
struct CleatRuns {
  CleatTestResult coarse, fine;  // 1 deg, 0.5 deg
};

CleatTestOptions cleat_options(double threshold_rad) {
  CleatTestOptions o;
  o.speed = 30.0 / 3.6;
  o.load_n = kLoad;
  o.cleat.cleat.width = 0.020;
  o.cleat.cleat.height = 0.010;
  o.pressure = kNominalPressure;
  // the spin is prescribed: the fixture's rolling radius at this load (0.3083 m, measured at
  // free rolling on this discretization, see the rolling test)
  o.rolling_radius_m = 0.3083;
  o.lead_in_m = 0.3;
  o.duration_s = 1.3 / o.speed;
  o.step_s = 5e-4;  // 0.78 deg of spin: 1 substep at 1 deg, 2 at 0.5 deg
  o.simulation.max_rim_rotation_per_step = threshold_rad;
  return o;
}

const CleatRuns& cleat_runs(const FTireModel& model) {
  static const CleatRuns runs = [&] {
    CleatRuns r;
    r.coarse = run_cleat_test(model, cleat_options(kPi / 180.0));
    r.fine = run_cleat_test(model, cleat_options(0.5 * kPi / 180.0));
    return r;
  }();
  return runs;
}

const FTireModel& default_model() {
  static const std::unique_ptr<FTireModel> model = make_model();
  return *model;
}

struct Peaks {
  double fz = 0.0, fx = 0.0;  // max Fz, max |Fx| [N]
};
Peaks peaks(const CleatTestResult& r) {
  Peaks p;
  for (std::size_t i = 0; i < r.fz_n.size(); ++i) {
    p.fz = std::max(p.fz, r.fz_n[i]);
    p.fx = std::max(p.fx, std::abs(r.fx_n[i]));
  }
  return p;
}

TEST(FTireVerification, CleatVerticalPeakDoesNotDependOnTheSubstepThreshold) {
  // Reference: refinement of the substep threshold (1 deg -> 0.5 deg halves the substep here).
  // The peaks must move by less than 2 % (issue's bound): the discretization error of the
  // default threshold is small against the cleat response.
  const CleatRuns& runs = cleat_runs(default_model());
  ASSERT_TRUE(runs.coarse.converged) << runs.coarse.message;
  ASSERT_TRUE(runs.fine.converged) << runs.fine.message;
  EXPECT_EQ(runs.fine.substeps, 2 * runs.coarse.substeps);
  const Peaks a = peaks(runs.coarse), b = peaks(runs.fine);
  std::printf("[cleat] max Fz %.2f / %.2f N (change %.3f %%), max |Fx| %.2f / %.2f N (change %.3f "
              "%%) at 1 / 0.5 deg\n",
              a.fz, b.fz, 100.0 * std::abs(b.fz / a.fz - 1.0), a.fx, b.fx,
              100.0 * std::abs(b.fx / a.fx - 1.0));
  EXPECT_LT(std::abs(b.fz / a.fz - 1.0), 0.02);
}

TEST(FTireVerification, CleatForcesDoNotDependOnTheNewtonTolerance) {
  // The integrator's default Newton tolerance (1e-6 relative, chosen for speed) against 1e-9 over
  // the impact and 0.2 m of the decay: the rim forces must agree within 1e-3 N. Measured on the
  // default tire at 60 km/h: 2e-5 N (1e-5 relative gave 0.03 N, which this bound would catch).
  CleatTestOptions o = cleat_options(kPi / 180.0);
  o.duration_s = (o.lead_in_m + 0.2) / o.speed;
  const CleatTestResult a = run_cleat_test(default_model(), o);
  o.simulation.integrator.residual_tolerance = 1e-9;
  const CleatTestResult b = run_cleat_test(default_model(), o);
  ASSERT_TRUE(a.converged) << a.message;
  ASSERT_TRUE(b.converged) << b.message;
  ASSERT_EQ(a.fz_n.size(), b.fz_n.size());
  double dz = 0.0, dx = 0.0, fz_max = 0.0;
  for (std::size_t i = 0; i < a.fz_n.size(); ++i) {
    dz = std::max(dz, std::abs(a.fz_n[i] - b.fz_n[i]));
    dx = std::max(dx, std::abs(a.fx_n[i] - b.fx_n[i]));
    fz_max = std::max(fz_max, a.fz_n[i]);
  }
  std::printf("[newton] max |dFz| %.3g N, max |dFx| %.3g N (1e-6 against 1e-9), max Fz %.1f N\n",
              dz, dx, fz_max);
  EXPECT_GT(fz_max, 1.3 * kLoad);  // the cleat was hit
  EXPECT_LT(dz, 1e-3);
  EXPECT_LT(dx, 1e-3);
}

TEST(FTireVerification, CleatLongitudinalPeakDoesNotDependOnTheSubstepThreshold) {
  // Halving the 1 deg substep threshold must move max |Fx| over the cleat by less than 2 %
  // (measured 0.40 %). Until elements were anchored where they touch down (an element anchored
  // where it was at the end of its touch-down step kept a shear bias k_t v_rel h / 2) it moved
  // 2.15 %.
  const CleatRuns& runs = cleat_runs(default_model());
  ASSERT_TRUE(runs.coarse.converged && runs.fine.converged);
  const Peaks a = peaks(runs.coarse), b = peaks(runs.fine);
  EXPECT_LT(std::abs(b.fx / a.fx - 1.0), 0.02);
}

struct DampedFit {
  double frequency_hz = 0.0, decay_per_s = 0.0, amplitude = 0.0, rms_residual = 0.0;
};

// Least-squares fit of y(t) = c0 + c1 t + exp(-s t) (a cos(w t) + b sin(w t)): (w, s) by a grid
// search (f in [f_lo, f_hi] every 0.5 Hz, s in [0, 200] 1/s) refined by shrinking local grids;
// (c0, c1, a, b) by linear least squares for each (w, s) (variable projection).
DampedFit fit_damped_sinusoid(const std::vector<double>& t, const std::vector<double>& y,
                              double f_lo, double f_hi) {
  const auto residual = [&](double w, double s, Eigen::Vector4d* coef) {
    Eigen::MatrixXd a(t.size(), 4);
    Eigen::VectorXd b(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) {
      const double tau = t[i] - t[0], e = std::exp(-s * tau);
      a.row(static_cast<Eigen::Index>(i)) << 1.0, tau, e * std::cos(w * tau), e * std::sin(w * tau);
      b(static_cast<Eigen::Index>(i)) = y[i];
    }
    const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
    if (coef) *coef = c;
    return (a * c - b).squaredNorm();
  };
  double best = INFINITY, bw = 0.0, bs = 0.0;
  for (double f = f_lo; f <= f_hi; f += 0.5)
    for (double s = 0.0; s <= 200.0; s += 5.0)
      if (const double r = residual(2.0 * kPi * f, s, nullptr); r < best) {
        best = r;
        bw = 2.0 * kPi * f;
        bs = s;
      }
  double dw = 2.0 * kPi * 0.5, ds = 5.0;
  for (int it = 0; it < 30; ++it) {
    dw *= 0.6;
    ds *= 0.6;
    const double w0 = bw, s0 = bs;
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) {
        const double w = w0 + i * dw, s = std::max(0.0, s0 + j * ds);
        if (const double r = residual(w, s, nullptr); r < best) {
          best = r;
          bw = w;
          bs = s;
        }
      }
  }
  Eigen::Vector4d c;
  residual(bw, bs, &c);
  return {bw / (2.0 * kPi), bs, std::hypot(c(2), c(3)), std::sqrt(best / t.size())};
}

// Undamped modes of the standing loaded tire at fixed rim: belt linearization (linearize_belt)
// plus the contact stiffness (evaluate_contact's Jacobian, quasi-static: tread shear elements
// sticking), K phi = omega^2 M phi; the frequency [Hz] of the mode with the largest effective
// mass along rim-frame z (vertical) and x (longitudinal).
struct LoadedModes {
  double vertical_hz = 0.0, vertical_mass = 0.0;  // [Hz, kg] the largest z effective mass
  std::vector<double> longitudinal_hz, longitudinal_mass;  // every mode with > 20 % of it along x
};
LoadedModes loaded_modes(const FTireModel& model, const FTireState& state, double height,
                         double pressure, bool maxwell_engaged) {
  BeltConditions bc;
  bc.pressure = pressure;
  const BeltLinearization lin = linearize_belt(model.belt(), state.belt, bc, maxwell_engaged);
  ContactOptions co;
  co.time_step = INFINITY;
  ContactResult cr;
  const FlatRoad road;
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(model.belt().dof_count());
  evaluate_contact(model.belt(), model.tread(), road, 0.0, standing_pose(height),
                   state.belt.position, v0, state.tread, co, cr);
  Eigen::MatrixXd k = lin.stiffness - Eigen::MatrixXd(cr.stiffness);
  k = (0.5 * (k + k.transpose())).eval();  // symmetric at rest (asymmetry ~1e-19 measured)
  const Eigen::MatrixXd m = lin.mass.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(k, m);
  const int n = model.belt().node_count();
  Eigen::VectorXd rx = Eigen::VectorXd::Zero(5 * n), rz = rx;
  for (int i = 0; i < n; ++i) {
    rx(5 * i + kBeltX) = 1.0;
    rz(5 * i + kBeltZ) = 1.0;
  }
  LoadedModes lm;
  const double belt_mass = model.belt().parameters().mass;
  for (int j = 0; j < es.eigenvalues().size(); ++j) {
    const Eigen::VectorXd phi = es.eigenvectors().col(j);  // phi^T M phi = 1
    const double f = std::sqrt(std::max(0.0, es.eigenvalues()(j))) / (2.0 * kPi);
    const double gz = phi.dot(m * rz), gx = phi.dot(m * rx);
    if (gz * gz > lm.vertical_mass) {
      lm.vertical_hz = f;
      lm.vertical_mass = gz * gz;
    }
    if (gx * gx > 0.2 * belt_mass) {
      lm.longitudinal_hz.push_back(f);
      lm.longitudinal_mass.push_back(gx * gx);
    }
  }
  return lm;
}

TEST(FTireVerification, CleatTailFrequencyIsTheLoadedVerticalMode) {
  // Reference: the loaded linearized vertical mode of the standing tire (belt linearization plus
  // the contact stiffness at the 4 kN static state, rim fixed). After the cleat has left the
  // contact (rim 0.15 m past it) the Fz oscillation is fitted by a damped sinusoid over 1 m of
  // rolling; its frequency must lie within 5 % of the mode (issue's bound: rolling at 30 km/h
  // adds gyroscopic and centrifugal terms and lets tread elements slide, and the Maxwell
  // elements are partly engaged at ~85 Hz (omega tau ~ 1): both linearizations, relaxed and
  // engaged, are printed). The Fx oscillation is checked the same way against the modes that
  // carry more than 20 % of the belt mass along x (loaded, the contact ties rotation and
  // translation together: two such modes): it must lie within 5 % of one of them.
  const FTireModel& model = default_model();
  const CleatRuns& runs = cleat_runs(model);
  ASSERT_TRUE(runs.coarse.converged) << runs.coarse.message;
  const CleatTestResult& r = runs.coarse;
  std::vector<double> t, fz, fx;
  for (std::size_t i = 0; i < r.time_s.size(); ++i)
    if (r.x_m[i] > 0.15) {
      t.push_back(r.time_s[i]);
      fz.push_back(r.fz_n[i]);
      fx.push_back(r.fx_n[i]);
    }
  ASSERT_GT(t.size(), 150u);
  const DampedFit vz = fit_damped_sinusoid(t, fz, 30.0, 250.0);
  const DampedFit vx = fit_damped_sinusoid(t, fx, 30.0, 250.0);

  const FTireStaticCaseSummary pre = preload(model, kNominalPressure, kLoad);
  ASSERT_TRUE(pre.converged) << pre.message;
  const LoadedModes relaxed =
      loaded_modes(model, pre.final_state, loaded_height(pre), kNominalPressure, false);
  const LoadedModes engaged =
      loaded_modes(model, pre.final_state, loaded_height(pre), kNominalPressure, true);
  std::printf("[cleat tail] Fz: %.2f Hz, decay %.1f 1/s, amplitude %.1f N, rms residual %.1f N; "
              "vertical mode %.2f Hz (Maxwell engaged %.2f Hz), effective mass %.2f kg\n",
              vz.frequency_hz, vz.decay_per_s, vz.amplitude, vz.rms_residual, relaxed.vertical_hz,
              engaged.vertical_hz, relaxed.vertical_mass);
  std::string modes;
  double nearest = INFINITY;
  for (std::size_t j = 0; j < relaxed.longitudinal_hz.size(); ++j) {
    char item[64];
    std::snprintf(item, sizeof item, " %.2f Hz (%.2f kg)", relaxed.longitudinal_hz[j],
                  relaxed.longitudinal_mass[j]);
    modes += item;
    if (std::abs(vx.frequency_hz / relaxed.longitudinal_hz[j] - 1.0) < std::abs(nearest - 1.0))
      nearest = vx.frequency_hz / relaxed.longitudinal_hz[j];
  }
  std::printf("[cleat tail] Fx: %.2f Hz, decay %.1f 1/s, amplitude %.1f N, rms residual %.1f N; "
              "longitudinal modes%s\n",
              vx.frequency_hz, vx.decay_per_s, vx.amplitude, vx.rms_residual, modes.c_str());
  EXPECT_GT(vz.amplitude, 10.0 * vz.rms_residual);  // a clean damped oscillation
  EXPECT_GT(vz.decay_per_s, 0.0);
  EXPECT_NEAR(vz.frequency_hz / relaxed.vertical_hz, 1.0, 0.05);
  EXPECT_NEAR(nearest, 1.0, 0.05);
}

// ----- 4. free rolling: rolling resistance and power balance --------------------------------

// Means over the last `window` of a straight rolling run from the standing preload.
struct RollingMeans {
  double fx = 0.0, fz = 0.0, my = 0.0;  // [N, N m] tire on rim, C-axis
  double input_power = 0.0;             // -(F . v_rim + M . omega) [W], world frame
  double belt_power = 0.0;              // BeltForces::dissipation_power [W]
  double tread_damping_power = 0.0;     // ContactResult::damping_power [W]
  double friction_power = 0.0;          // ContactResult::friction_power [W]
  double clipped_power = 0.0;           // ContactResult::clipped_normal_power [W]
  int max_substeps = 0;
  bool converged = false;
};

RollingMeans run_rolling(const FTireModel& model, const FTireStaticCaseSummary& pre, double v,
                         double omega, double h, double duration, double window) {
  const FlatRoad road;
  const double pressure = kNominalPressure;
  FTireSimulation sim(model, road, FTireSimulationOptions{});
  const RimTrajectory traj = rolling_trajectory(v, omega, loaded_height(pre));
  sim.initialize(pre.final_state, traj, pressure);
  RollingMeans m;
  const int n = static_cast<int>(std::lround(duration / h));
  const int n_avg = static_cast<int>(std::lround(window / h));
  BeltForces bf;
  for (int k = 1; k <= n; ++k) {
    const BeltState before = sim.state().belt;
    const FTireStepSummary s = sim.step(h);
    if (!s.converged) {
      ADD_FAILURE() << s.message;
      return m;
    }
    m.max_substeps = std::max(m.max_substeps, s.substeps);
    if (k <= n - n_avg) continue;
    const FTireOutput& o = sim.output();
    const RimKinematics kin = traj(sim.state().time);
    const Eigen::Matrix3d c = c_axis(kin.pose.rotation);
    m.fx += o.force_c.x() / n_avg;
    m.fz += o.force_c.z() / n_avg;
    m.my += o.moment_c.y() / n_avg;
    // the rim's power into the tire: minus that of the tire's load on the rim (world frame)
    m.input_power -= ((c * o.force_c).dot(kin.pose.velocity) +
                      (c * o.moment_c).dot(kin.pose.angular_velocity)) /
                     n_avg;
    // the belt's dissipation over the step, re-evaluated from the step's start state exactly as
    // the integrator did (one substep per step: the internal-state rates are over h)
    BeltConditions bc;
    bc.pressure = pressure;
    bc.rim.angular_velocity = kin.pose.rotation.transpose() * kin.pose.angular_velocity;
    evaluate_belt(model.belt(), bc, before, sim.state().belt.position, sim.state().belt.velocity,
                  h, false, bf);
    m.belt_power += bf.dissipation_power / n_avg;
    m.tread_damping_power += sim.contact().damping_power / n_avg;
    m.friction_power += sim.contact().friction_power / n_avg;
    m.clipped_power += sim.contact().clipped_normal_power / n_avg;
  }
  m.converged = true;
  return m;
}

// Free rolling at 60 km/h with the axle at the 4 kN static height: the spin with zero drive
// torque (M_y = 0) by secant iterations over 150 ms runs (means over the last 50 ms; the start
// transient from standing has decayed after ~100 ms), then the power balance at that spin.
struct FreeRolling {
  double v = 60.0 / 3.6, omega = 0.0, h = 2.5e-4;
  std::vector<double> omegas, moments;  // the secant iterates
  RollingMeans at_free, at_free_half_step;  // 250 ms runs at h and h/2, means of the last 100 ms
  bool ok = false;
};

const FreeRolling& free_rolling() {
  static const FreeRolling fr = [] {
    FreeRolling f;
    const FTireModel& model = default_model();
    const FTireStaticCaseSummary pre = preload(model, kNominalPressure, kLoad);
    if (!pre.converged) return f;
    const double r_data = coarse_file().basic.geometry.rolling_circumference / (2.0 * kPi);
    double w0 = f.v / r_data, w1 = 0.995 * w0;
    RollingMeans a = run_rolling(model, pre, f.v, w0, f.h, 0.15, 0.05);
    RollingMeans b = run_rolling(model, pre, f.v, w1, f.h, 0.15, 0.05);
    f.omegas = {w0, w1};
    f.moments = {a.my, b.my};
    // |M_y| <= 0.5 N m: the Fx error at r ~ 0.3 m is then below 2 N (5 % of the resistance)
    for (int it = 0; it < 6 && std::abs(b.my) > 0.5; ++it) {
      const double w2 = w1 - b.my * (w1 - w0) / (b.my - a.my);
      w0 = w1;
      a = b;
      w1 = w2;
      b = run_rolling(model, pre, f.v, w1, f.h, 0.15, 0.05);
      f.omegas.push_back(w1);
      f.moments.push_back(b.my);
    }
    f.omega = w1;
    f.at_free = run_rolling(model, pre, f.v, w1, f.h, 0.25, 0.1);
    f.at_free_half_step = run_rolling(model, pre, f.v, w1, 0.5 * f.h, 0.25, 0.1);
    f.ok = a.converged && b.converged && f.at_free.converged && f.at_free_half_step.converged;
    return f;
  }();
  return fr;
}

TEST(FTireVerification, FreeRollingResistanceIsInTheIssueBounds) {
  // Reference: the issue's bound for a passenger tire, rolling resistance coefficient
  // -Fx/Fz in 0.005..0.015 at free rolling (no drive torque), 60 km/h, 4 kN. The same
  // resistance follows from the power: at M_y = 0 the rim's input power is -Fx v.
  const FreeRolling& f = free_rolling();
  ASSERT_TRUE(f.ok);
  for (std::size_t i = 0; i < f.omegas.size(); ++i)
    std::printf("[rolling] secant %zu: Omega %.6f rad/s, My %.4f N m\n", i, f.omegas[i],
                f.moments[i]);
  const RollingMeans& m = f.at_free;
  const double coefficient = -m.fx / m.fz;
  std::printf("[rolling] free rolling: Omega %.6f rad/s (r_e = V/Omega = %.5f m; data file "
              "%.5f m), Fx %.3f N, Fz %.2f N, My %.4f N m, -Fx/Fz = %.5f, P_in / (V Fz) = %.5f\n",
              f.omega, f.v / f.omega,
              coarse_file().basic.geometry.rolling_circumference / (2.0 * kPi), m.fx, m.fz, m.my,
              coefficient, m.input_power / (f.v * m.fz));
  EXPECT_EQ(m.max_substeps, 1);
  EXPECT_LT(std::abs(m.my), 1.0);
  EXPECT_GE(coefficient, 0.005);
  EXPECT_LE(coefficient, 0.015);
}

TEST(FTireVerification, RollingPowerBalanceCloses) {
  // Reference: energy conservation. At steady rolling the time mean of the power the rim puts
  // into the tire, -(F . v_rim + M . omega) (F, M the tire's load on the rim, C-axis turned into
  // the world), equals the mean dissipation: the belt's (dampers, Maxwell dampers, friction
  // sliders), the tread dampers', the sliding friction's, and the normal spring energy the
  // unilateral tread law gives up while its force is clipped (the surface receding faster than
  // the rubber recovers at the rear of the footprint; without this term the balance misses
  // ~4.7 %: the issue's list of terms does not contain it). 2 % (issue's bound) covers the
  // stored energy's change over the 100 ms window and the integrator's own error. Printed at h
  // and h/2: a numerical dissipation of the staggered contact scheme would shrink with h, a
  // missing physical term would not.
  const FreeRolling& f = free_rolling();
  ASSERT_TRUE(f.ok);
  for (const RollingMeans* m : {&f.at_free, &f.at_free_half_step}) {
    const double listed = m->belt_power + m->tread_damping_power + m->friction_power;
    const double total = listed + m->clipped_power;
    std::printf("[power] h = %.4g ms: P_in %.2f W; belt %.2f, tread dampers %.2f, friction %.2f, "
                "clipped normal %.2f W; gap without the clipped term %.2f %%, with it %.3f %%\n",
                m == &f.at_free ? 1e3 * f.h : 0.5e3 * f.h, m->input_power, m->belt_power,
                m->tread_damping_power, m->friction_power, m->clipped_power,
                100.0 * (m->input_power - listed) / m->input_power,
                100.0 * (m->input_power - total) / m->input_power);
    EXPECT_EQ(m->max_substeps, 1);
    EXPECT_GT(m->input_power, 0.0);
    EXPECT_NEAR(total, m->input_power, 0.02 * m->input_power);
  }
}

TEST(FTireVerification, RollingLongitudinalForceConvergesUnderStepRefinement) {
  // Reference: step refinement while rolling (30 km/h, prescribed spin near free rolling, axle
  // at the 4 kN height, h = 0.5, 0.25, 0.125 ms, one substep each; means of Fx, My over the last
  // 50 ms of 150 ms). The issue's bound: observed order >= 0.9 with contact. (Until elements were
  // anchored where they touch down, the order was 0.94 with an O(h) term of ~60 N at 0.25 ms,
  // 60 km/h; now Fx changes by 1.7 N and then 0.08 N: the differences fall faster than h.)
  const FTireModel& model = default_model();
  const FTireStaticCaseSummary pre = preload(model, kNominalPressure, kLoad);
  ASSERT_TRUE(pre.converged) << pre.message;
  const double v = 30.0 / 3.6, omega = v / 0.3083;
  std::vector<RollingMeans> m;
  for (int level = 0; level < 3; ++level) {
    m.push_back(run_rolling(model, pre, v, omega, 5e-4 / (1 << level), 0.15, 0.05));
    ASSERT_TRUE(m.back().converged);
    EXPECT_EQ(m.back().max_substeps, 1);
  }
  const double e1 = std::abs(m[0].fx - m[1].fx), e2 = std::abs(m[1].fx - m[2].fx);
  std::printf("[rolling order] Fx %.3f %.3f %.3f N, My %.4f %.4f %.4f N m at h = 0.5, 0.25, "
              "0.125 ms; order %.3f\n",
              m[0].fx, m[1].fx, m[2].fx, m[0].my, m[1].my, m[2].my, std::log2(e1 / e2));
  EXPECT_GE(std::log2(e1 / e2), 0.9);
}

// ----- 5. radial load-unload hysteresis ------------------------------------------------------

struct Loop {
  double area = 0.0;         // [J] closed-loop integral of Fz dd (load to d_max and back)
  double loading_work = 0.0;  // [J] integral of Fz dd on the loading branch
  double height_mid = 0.0;   // [N] F_load - F_unload at d_max / 2
  double height_max = 0.0;   // [N] the largest F_load - F_unload at one deflection
  double footprint_mid = 0.0;  // [m] footprint length on the loading branch at d_max / 2
};

Loop load_unload(const FTireModel& model, double d_max, int steps) {
  const FlatRoad road;
  const double touch = touch_height(model, 0.0);
  FTireState st = ftire_reference_state(model);
  std::vector<double> d{0.0}, fz{0.0};
  Loop loop;
  double f_load_mid = 0.0;
  for (int k = 1; k <= 2 * steps; ++k) {
    const double dk = d_max * (k <= steps ? k : 2 * steps - k) / steps;
    FTireOutput o;
    const FTireStaticSummary r = solve_ftire_static(model, road, standing_pose(touch - dk),
                                                    kNominalPressure, FTireStaticOptions{}, st, o);
    EXPECT_TRUE(r.converged) << r.message;
    d.push_back(dk);
    fz.push_back(o.force_c.z());
    if (2 * (k <= steps ? k : 2 * steps - k) == steps) {
      if (k < steps) {
        f_load_mid = o.force_c.z();
        loop.footprint_mid = o.footprint_length;
      } else {
        loop.height_mid = f_load_mid - o.force_c.z();
      }
    }
  }
  for (int k = 1; k < steps; ++k)
    loop.height_max = std::max(loop.height_max, fz[static_cast<std::size_t>(k)] -
                                                    fz[static_cast<std::size_t>(2 * steps - k)]);
  for (std::size_t i = 1; i < d.size(); ++i) {
    const double w = 0.5 * (fz[i] + fz[i - 1]) * (d[i] - d[i - 1]);
    loop.area += w;
    if (i <= static_cast<std::size_t>(steps)) loop.loading_work += w;
  }
  return loop;
}

TEST(FTireVerification, RadialFrictionGivesTheLoadUnloadHysteresis) {
  // Quasi-static (solve_ftire_static every 1 mm) load to 20 mm and unload on a flat road.
  // Estimate of the loop height at mid-deflection d_m = 10 mm (derivation):
  //  * each node's radial slider carries +-F_f' (per metre) once it slides and reverses after
  //    its radial deflection has changed by 2 F_f'/k_f' = 4 mm; from 20 to 10 mm every node in
  //    the footprint changes by 10 mm, so all footprint sliders reverse, and the tread (about 40
  //    times stiffer per metre than the radial springs) holds those nodes where the road puts
  //    them: their whole difference 2 F_f' per metre reaches the road: 2 F_f' L_fp;
  //  * outside the footprint the belt is a tensioned string on an elastic foundation
  //    (T = p b R, k' = k_r'; lambda = sqrt(T/k') = 92 mm): the deflection change decays as
  //    (d_max - d_m) e^{-x/lambda}, so sliders reverse out to x_r = lambda ln((d_max - d_m) /
  //    (2 F_f'/k_f')), and a radial load at x reaches the road with the fraction e^{-x/lambda}
  //    (the rest returns to the rim through the node-rim springs and does not change Fz);
  //  * height ~ 2 F_f' (L_fp + 2 lambda (1 - e^{-x_r/lambda})).
  // Hard bounds: 2 F_f' L_fp (footprint sliders only) <= height <= 2 F_f' (L_fp + 2 x_r) (every
  // slider that can have reversed, fully transmitted). The estimate neglects the belt's bending
  // stiffness (EI/(T lambda^2) ~ 6 %), the tread's series compliance, the discreteness of 60
  // nodes (32 mm against lambda = 92 mm) and of the footprint length (5 mm element spacing,
  // ~7 %), and takes k' between k_r' and k_r' + k_f' (lambda +-5 %): +-30 %.
  const auto model = make_model();
  const BeltParameters& b = model->belt().parameters();
  const Loop loop = load_unload(*model, 0.020, 20);
  const double ff = b.radial.friction_force, kf = b.radial.friction_stiffness;
  const double lambda = std::sqrt(model->belt().pretension(kNominalPressure) / b.radial.stiffness);
  const double x_r = lambda * std::log(0.010 / (2.0 * ff / kf));
  const double estimate =
      2.0 * ff * (loop.footprint_mid + 2.0 * lambda * (1.0 - std::exp(-x_r / lambda)));
  const double lower = 2.0 * ff * loop.footprint_mid;
  const double upper = 2.0 * ff * (loop.footprint_mid + 2.0 * x_r);
  std::printf("[hysteresis] area %.4f J (loading work %.2f J), height at 10 mm %.2f N; estimate "
              "%.2f N (ratio %.3f), bounds [%.2f, %.2f] N; footprint %.4f m, lambda %.4f m, x_r "
              "%.4f m; largest height %.2f N\n",
              loop.area, loop.loading_work, loop.height_mid, estimate, loop.height_mid / estimate,
              lower, upper, loop.footprint_mid, lambda, x_r, loop.height_max);
  EXPECT_GT(loop.height_mid, lower);
  EXPECT_LT(loop.height_mid, upper);
  EXPECT_NEAR(loop.height_mid / estimate, 1.0, 0.3);
  // the loop encloses an area: the trapezoid sum of the height over the 1 mm steps, at most its
  // largest height times d_max; lens-shaped (zero height at both ends, the full height reached
  // within the 4 mm reversal), so more than half the mid height times d_max
  EXPECT_GT(loop.area, 0.5 * loop.height_mid * 0.020);
  EXPECT_LE(loop.area, loop.height_max * 0.020);
}

TEST(FTireVerification, LoadUnloadLoopClosesWithoutRadialFriction) {
  // With belt_radial_friction_force_n_m = 0 nothing else in the quasi-static vertical path
  // dissipates (the tread shear elements stick on this path: raising the road's friction a
  // hundredfold changes nothing), so the loop must close: the unloading branch retraces the
  // loading one. Tolerance from the static solver's: |r| <= 1e-8 (1 + |f|) with |f| ~ 1e3 N per
  // DOF leaves ~1e-5 N per node, ~1e-3 N on Fz; over 40 steps of 1 mm that bounds the area by
  // ~1e-4 J, i.e. 1e-6 of the loading work (~70 J).
  const auto model = make_model([](BeltParameters& b) { b.radial.friction_force = 0.0; });
  const Loop loop = load_unload(*model, 0.020, 20);
  std::printf("[hysteresis] without radial friction: area %.3g J (loading work %.2f J), height "
              "at 10 mm %.3g N\n",
              loop.area, loop.loading_work, loop.height_mid);
  EXPECT_LT(std::abs(loop.area), 1e-6 * loop.loading_work);
  EXPECT_LT(std::abs(loop.height_mid), 1e-3);
}

// ----- 6. Maxwell elements -------------------------------------------------------------------

// Least-squares fit of y(t) = c0 + c1 t + a cos(w t) + b sin(w t); returns (a, b).
Eigen::Vector2d harmonic_fit(const std::vector<double>& t, const std::vector<double>& y, double w) {
  Eigen::MatrixXd a(t.size(), 4);
  Eigen::VectorXd b(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    a.row(static_cast<Eigen::Index>(i)) << 1.0, t[i], std::cos(w * t[i]), std::sin(w * t[i]);
    b(static_cast<Eigen::Index>(i)) = y[i];
  }
  const Eigen::Vector4d c = a.colPivHouseholderQr().solve(b);
  return {c(2), c(3)};
}

// Dynamic vertical stiffness [N/m] while rolling at v: after 100 ms of steady rolling at the 4 kN
// height the rim moves z = H - a (1 - cos(w t')), a = 0.5 mm, 8 Hz (slow: omega tau = 0.1 for the
// 2 ms Maxwell relaxation, far below the 85 Hz vertical mode); K = -(cos coefficient of Fz) / a
// over the last 1.75 periods.
double rolling_stiffness(const FTireModel& model, double kmh) {
  const FTireStaticCaseSummary pre = preload(model, kNominalPressure, kLoad);
  EXPECT_TRUE(pre.converged) << pre.message;
  const double height = loaded_height(pre);
  const double v = kmh / 3.6, omega = v / 0.3083;
  const double a = 5e-4, w = 2.0 * kPi * 8.0, settle = 0.1, periods = 2.0;
  const RimTrajectory traj = [=](double t) {
    RimKinematics k;
    const double u = std::max(0.0, t - settle);
    const double on = t > settle ? 1.0 : 0.0;
    k.pose.position = Eigen::Vector3d(v * t, 0.0, height - a * (1.0 - std::cos(w * u)));
    k.pose.rotation = wheel_rotation(0.0, 0.0, omega * t);
    k.pose.velocity = Eigen::Vector3d(v, 0.0, -on * a * w * std::sin(w * u));
    k.pose.angular_velocity = Eigen::Vector3d(0.0, omega, 0.0);
    k.acceleration = Eigen::Vector3d(0.0, 0.0, -on * a * w * w * std::cos(w * u));
    return k;
  };
  const FlatRoad road;
  FTireSimulation sim(model, road, FTireSimulationOptions{});
  sim.initialize(pre.final_state, traj, kNominalPressure);
  const double h = 2.5e-4;
  std::vector<double> ts, fz;
  const int n = static_cast<int>(std::lround((settle + periods * 2.0 * kPi / w) / h));
  for (int k = 1; k <= n; ++k) {
    const FTireStepSummary s = sim.step(h);
    if (!s.converged) {
      ADD_FAILURE() << s.message;
      return 0.0;
    }
    const double u = sim.state().time - settle;
    if (u > 0.25 * 2.0 * kPi / w) {
      ts.push_back(u);
      fz.push_back(sim.output().force_c.z());
    }
  }
  return -harmonic_fit(ts, fz, w)(0) / a;
}

// Static vertical stiffness [N/m] at the 4 kN preload: central difference of Fz over +-0.5 mm;
// with the radial node deflections of both states (for the profile w_i = d(d_i)/dz).
struct StaticStiffness {
  double k = 0.0;
  std::vector<double> profile;  // w_i [-], radial compression of node i per unit rim lowering
};
StaticStiffness static_stiffness(const FTireModel& model) {
  const FTireStaticCaseSummary pre = preload(model, kNominalPressure, kLoad);
  EXPECT_TRUE(pre.converged) << pre.message;
  const FlatRoad road;
  FTireState lo = pre.final_state, hi = pre.final_state;
  FTireOutput olo, ohi;
  const double dz = 5e-4;
  EXPECT_TRUE(solve_ftire_static(model, road, standing_pose(loaded_height(pre) - dz),
                                 kNominalPressure, FTireStaticOptions{}, lo, olo)
                  .converged);
  EXPECT_TRUE(solve_ftire_static(model, road, standing_pose(loaded_height(pre) + dz),
                                 kNominalPressure, FTireStaticOptions{}, hi, ohi)
                  .converged);
  StaticStiffness s;
  s.k = (olo.force_c.z() - ohi.force_c.z()) / (2.0 * dz);
  for (int i = 0; i < model.belt().node_count(); ++i) {
    const auto rho = [&](const FTireState& st) {
      return std::hypot(st.belt.position(5 * i + kBeltX), st.belt.position(5 * i + kBeltZ));
    };
    s.profile.push_back((rho(hi) - rho(lo)) / (2.0 * dz));
  }
  return s;
}

// Engaged fraction eta of the Maxwell elements rolling at spin omega (first-order theory): a
// node passing the standing deflection profile w(theta) (piecewise linear between the nodes)
// sees its Maxwell damper lag behind, c_m q_m' = k_m (w - q_m) along the world angle theta with
// the angular relaxation omega tau; the Maxwell force k_m (w - q_m) does work on the profile, so
// the stiffness it adds is k_m sum (w - q_m) w, against k_m sum w^2 fully engaged (its first-
// order perturbation estimate of the static k_r -> k_r + k_m change). eta = sum (w - q) w /
// sum w^2, q the periodic solution (exact exponential update per sub-interval, 3 turns).
double maxwell_engaged_fraction(const std::vector<double>& w, double angle_step, double omega,
                                double tau) {
  const int n = static_cast<int>(w.size()), sub = 200;
  const double dth = angle_step / sub, decay = std::exp(-dth / (omega * tau));
  double q = 0.0, num = 0.0, den = 0.0;
  for (int turn = 0; turn < 3; ++turn)
    for (int i = 0; i < n; ++i) {
      if (turn == 2) {
        num += (w[i] - q) * w[i];
        den += w[i] * w[i];
      }
      for (int k = 0; k < sub; ++k) {
        const double u = (k + 0.5) / sub;
        const double wi = (1.0 - u) * w[i] + u * w[(i + 1) % n];
        q = wi + (q - wi) * decay;
      }
    }
  return num / den;
}

struct MaxwellRuns {
  double k_static = 0.0, k_static_engaged = 0.0;  // [N/m] static, k_r and k_r + k_m
  double k10 = 0.0, k100 = 0.0, k10_without = 0.0, k100_without = 0.0;  // [N/m] rolling
  double eta10 = 0.0, eta100 = 0.0;
  double share = 0.0;  // k_m / (k_r + k_f + k_m)
  std::vector<double> profile;  // the standing deflection profile (StaticStiffness::profile)
};

// The rolling stiffnesses of the model `with` and its Maxwell element's engaged fractions over
// the standing profile in `r` (static solves see the Maxwell elements relaxed, so the profile
// and the static stiffnesses do not depend on their relaxation time)
void roll_with_maxwell(const FTireModel& with, MaxwellRuns& r) {
  const BeltParameters& p = with.belt().parameters();
  const double tau = p.radial.maxwell_damping / p.radial.maxwell_stiffness;
  const double step = with.belt().angle_step();
  r.eta10 = maxwell_engaged_fraction(r.profile, step, 10.0 / 3.6 / 0.3083, tau);
  r.eta100 = maxwell_engaged_fraction(r.profile, step, 100.0 / 3.6 / 0.3083, tau);
  r.k10 = rolling_stiffness(with, 10.0);
  r.k100 = rolling_stiffness(with, 100.0);
}

const MaxwellRuns& maxwell_runs() {
  static const MaxwellRuns runs = [] {
    MaxwellRuns r;
    const auto with = make_model();
    const auto without = make_model([](BeltParameters& b) {
      b.radial.maxwell_stiffness = 0.0;
      b.radial.maxwell_damping = 0.0;
    });
    const auto engaged = make_model([](BeltParameters& b) {
      b.radial.stiffness += b.radial.maxwell_stiffness;
      b.radial.maxwell_stiffness = 0.0;
      b.radial.maxwell_damping = 0.0;
    });
    const BeltParameters& p = with->belt().parameters();
    r.share = p.radial.maxwell_stiffness /
              (p.radial.stiffness + p.radial.friction_stiffness + p.radial.maxwell_stiffness);
    const StaticStiffness s = static_stiffness(*with);
    r.k_static = s.k;
    r.profile = s.profile;
    r.k_static_engaged = static_stiffness(*engaged).k;
    roll_with_maxwell(*with, r);
    r.k10_without = rolling_stiffness(*without, 10.0);
    r.k100_without = rolling_stiffness(*without, 100.0);
    return r;
  }();
  return runs;
}

TEST(FTireVerification, MaxwellStiffeningWhileRollingFollowsItsRelaxation) {
  // The Maxwell share of the rolling vertical stiffness, r(V) = K(V) / K_noMaxwell(V) - 1 (the
  // same model with k_m = 0 removes centrifugal and other speed effects), against the
  // first-order relaxation theory: r(V) = eta(V) r_full, with r_full = K_static(k_r + k_m) /
  // K_static(k_r) - 1 the fully engaged share (the Maxwell spring's share of the radial spring,
  // k_m / (k_r + k_f + k_m), times the part of the vertical stiffness the radial elements carry)
  // and eta(V) the engaged fraction of nodes passing the deflection profile with the relaxation
  // time tau = c_m/k_m (maxwell_engaged_fraction). Tolerance 30 %: eta uses the standing
  // profile (rolling shifts and skews it) and first-order perturbation (it reproduces r_full to
  // 2 %), and r(100) is 0.5 % of K, resolved to ~0.05 % by the harmonic fit over 1.75 periods.
  // At 10 km/h the relaxation length V tau = 5.6 mm is far below the profile's: r(10) must stay
  // below a third of r(100).
  const MaxwellRuns& m = maxwell_runs();
  const double r_full = m.k_static_engaged / m.k_static - 1.0;
  const double r10 = m.k10 / m.k10_without - 1.0, r100 = m.k100 / m.k100_without - 1.0;
  std::printf("[maxwell] static K %.2f N/mm, engaged (k_r + k_m) %.2f N/mm: r_full %.4f = share "
              "%.4f x radial part %.3f\n",
              1e-3 * m.k_static, 1e-3 * m.k_static_engaged, r_full, m.share, r_full / m.share);
  std::printf("[maxwell] rolling K at 10 km/h %.3f (without Maxwell %.3f) N/mm, at 100 km/h %.3f "
              "(%.3f) N/mm\n",
              1e-3 * m.k10, 1e-3 * m.k10_without, 1e-3 * m.k100, 1e-3 * m.k100_without);
  std::printf("[maxwell] r(10) = %.5f (theory %.5f, eta %.4f), r(100) = %.5f (theory %.5f, eta "
              "%.4f); K(100)/K(10) - 1 = %.5f, its Maxwell part %.5f\n",
              r10, m.eta10 * r_full, m.eta10, r100, m.eta100 * r_full, m.eta100,
              m.k100 / m.k10 - 1.0, (1.0 + r100) / (1.0 + r10) - 1.0);
  EXPECT_GT(r100, 0.0);
  EXPECT_NEAR(r100 / (m.eta100 * r_full), 1.0, 0.3);
  EXPECT_LT(std::abs(r10), r100 / 3.0);
}

// The issue's criterion: the vertical stiffness rolling at 100 km/h exceeds that at 10 km/h by
// the Maxwell elements' share. With one relaxation time tau that holds only for the part of the
// share engaged at 100 and not at 10 km/h: over the ~0.2 m deflection profile the engaged
// fraction eta(V) (maxwell_engaged_fraction, first-order relaxation) of one Maxwell element
// differs between two speeds a factor 10 apart by at most about 0.72 (tau 10-20 ms), so the
// literal "by the share" is beyond any single element; the fixture's tau = 2 ms engages only
// 0.16 at 100 km/h (see the test above). So here tau = 15 ms, the element (k_m = 5 % of k_r as
// in the fixture) chosen to be mostly relaxed at 10 km/h and mostly engaged at 100 km/h, and
// the Maxwell part of K(100) / K(10) - 1 (each against the same model without Maxwell element,
// which removes the centrifugal and other speed effects) must be positive and equal
// (eta100 - eta10) r_full, r_full the fully engaged share computed exactly by the static
// solver, to 30 % as above (measured 2026-12-18: 0.562 r_full against the theory's 0.710, the
// standing profile's first-order estimate running high as at 100 km/h in the test above).
// About 1.5 s (two rolling runs; the rest is the fixture's, shared with the test above).
TEST(FTireVerification, RollingAt100IsStifferThanAt10ByTheEngagedMaxwellShare) {
  MaxwellRuns m = maxwell_runs();
  roll_with_maxwell(*make_model([](BeltParameters& b) { b.radial.maxwell_damping = 0.015 * b.radial.maxwell_stiffness; }),
                    m);
  const double r_full = m.k_static_engaged / m.k_static - 1.0;
  const double increase = (m.k100 / m.k100_without) / (m.k10 / m.k10_without) - 1.0;
  std::printf("[maxwell] tau 15 ms: eta(10) %.3f, eta(100) %.3f; r_full %.4f; K(100)/K(10) - 1 = %.5f, its "
              "Maxwell part %.5f = %.3f r_full (theory %.3f)\n",
              m.eta10, m.eta100, r_full, m.k100 / m.k10 - 1.0, increase, increase / r_full, m.eta100 - m.eta10);
  EXPECT_GT(m.eta100 - m.eta10, 0.6);  // the choice of tau: most of the element engages between the speeds
  EXPECT_GT(increase, 0.0);
  EXPECT_NEAR(increase / ((m.eta100 - m.eta10) * r_full), 1.0, 0.3);
}

// ----- 7. rim flange -------------------------------------------------------------------------

// Flange springs engaging 20 mm inside the belt radius, 1e7 N/m^2 per flange (about 7 times the
// radial stiffness); the cross-section made stiff in lateral bending (c_kappa' = 2e4 N m/rad
// per m) so that the flange load reaches the node (docs/ftire-structure.md: at most
// 36 c_kappa'/b^2 = 3.2e7 N/m^2 per metre pass through kappa, against 6e5 with the fixture's 377).
std::unique_ptr<FTireModel> flange_model(bool flange) {
  return make_model([&](BeltParameters& b) {
    b.lateral_bending_to_rim.stiffness = 2e4;
    if (flange) {
      b.flange.engage_radius = b.radius - 0.020;
      b.flange.stiffness = 1e7;
    }
  });
}

struct FlangeCurve {
  std::vector<double> d, fz, gap_left, gap_right;  // every 1 mm from 1 mm
};
// The flat or camber-flat static case (rim cambered by R_x(gamma), lowered from the touch height
// in 1 mm steps: the poses of ftire_static_load_case), with the flange gaps at every step.
FlangeCurve flange_curve(const FTireModel& model, double camber, double d_max) {
  const FlatRoad road;
  const double touch = touch_height(model, camber);
  FTireState st = ftire_reference_state(model);
  FlangeCurve c;
  const bool flange = model.belt().parameters().flange.enabled();
  for (int k = 1; k <= static_cast<int>(std::lround(d_max / 0.001)); ++k) {
    const double d = 0.001 * k;
    FTireOutput o;
    const FTireStaticSummary r = solve_ftire_static(model, road, standing_pose(touch - d, camber),
                                                    kNominalPressure, FTireStaticOptions{}, st, o);
    EXPECT_TRUE(r.converged) << r.message;
    if (!r.converged) break;
    c.d.push_back(d);
    c.fz.push_back(o.force_c.z());
    c.gap_left.push_back(flange ? min_flange_gap(model, st, 1.0) : INFINITY);
    c.gap_right.push_back(flange ? min_flange_gap(model, st, -1.0) : INFINITY);
  }
  return c;
}

// slope [N/m] of the curve over [i0, i1] (indices)
double slope(const FlangeCurve& c, std::size_t i0, std::size_t i1) {
  return (c.fz[i1] - c.fz[i0]) / (c.d[i1] - c.d[i0]);
}

TEST(FTireVerification, FlangeSpringsMakeTheFlatCurveProgressive) {
  // Reference: the same model without flange springs. On the flat road both flanges engage
  // where the nodes under the footprint centre have been pushed 20 mm in (plus the tread's
  // compression); from there the slope of Fz(d) must rise by more than 1.5 times (issue's bound)
  // -- a node's flange pair adds ~2e7 N/m^2 per metre, several times the radial springs -- while
  // the curve without flanges keeps its slope over the same range (< 1.15 times: its own
  // progression from the growing footprint).
  const auto with = flange_model(true), without = flange_model(false);
  const FlangeCurve a = flange_curve(*with, 0.0, 0.030), b = flange_curve(*without, 0.0, 0.030);
  ASSERT_EQ(a.d.size(), 30u);
  ASSERT_EQ(b.d.size(), 30u);
  std::size_t e = 0;  // first step with a flange engaged
  while (e < a.d.size() && std::min(a.gap_left[e], a.gap_right[e]) >= 0.0) ++e;
  ASSERT_GE(e, 3u);
  ASSERT_LT(e + 4, a.d.size());
  const double before = slope(a, e - 3, e - 1), after = slope(a, e + 2, e + 4);
  const double before0 = slope(b, e - 3, e - 1), after0 = slope(b, e + 2, e + 4);
  std::printf("[flange] flat: engaged from d = %.0f mm (gaps %.2f / %.2f mm, both sides); slope "
              "%.1f -> %.1f N/mm (x %.2f); without flange %.1f -> %.1f N/mm (x %.3f)\n",
              1e3 * a.d[e], 1e3 * a.gap_left[e], 1e3 * a.gap_right[e], 1e-3 * before,
              1e-3 * after, after / before, 1e-3 * before0, 1e-3 * after0, after0 / before0);
  // below the engagement the flange changes nothing
  for (std::size_t i = 0; i < e; ++i) EXPECT_NEAR(a.fz[i], b.fz[i], 1e-6 * b.fz[i]);
  EXPECT_NEAR(a.gap_left[e], a.gap_right[e], 1e-9);  // symmetric: both at once
  EXPECT_GT(after, 1.5 * before);
  EXPECT_LT(after0, 1.15 * before0);
}

TEST(FTireVerification, UnderCamberOneFlangeEngagesFirst) {
  // Camber-flat at 6 deg (rim top towards -y, ISO 8855): the right (-y) edge of the tread is
  // lower at the contact, carries more load and is pushed towards its flange first. The right
  // flange must engage at a smaller deflection than the left one, with the left still open by
  // several mm there. Cross-check with ftire_static_load_case (camber-flat, deflection control,
  // 1 mm steps): the same Fz and the same flange state at a deflection between the two
  // engagements.
  const auto model = flange_model(true);
  const double camber = 6.0 * kPi / 180.0;
  const FlangeCurve c = flange_curve(*model, camber, 0.040);
  ASSERT_EQ(c.d.size(), 40u);
  std::size_t right = c.d.size(), left = c.d.size();
  for (std::size_t i = c.d.size(); i-- > 0;) {
    if (c.gap_right[i] < 0.0) right = i;
    if (c.gap_left[i] < 0.0) left = i;
  }
  ASSERT_LT(right, c.d.size());
  std::printf("[flange] camber 6 deg: right flange from d = %.0f mm (left gap there %.2f mm), "
              "left flange from d = %s\n",
              1e3 * c.d[right], 1e3 * c.gap_left[right],
              left < c.d.size() ? (std::to_string(std::lround(1e3 * c.d[left])) + " mm").c_str()
                                : "beyond 40 mm");
  EXPECT_LT(right, left);
  EXPECT_GT(c.gap_left[right], 0.005);

  const std::size_t mid = std::min(left, c.d.size()) - 1;  // right engaged, left open
  ASSERT_GT(mid, right);
  FTireStaticCaseOptions so;
  so.load_case = StaticCase::kCamberFlat;
  so.camber_rad = camber;
  so.pressure = kNominalPressure;
  so.deflection_m = c.d[mid];
  so.steps = static_cast<int>(mid) + 1;
  const FTireStaticCaseSummary cs = ftire_static_load_case(*model, so);
  ASSERT_TRUE(cs.converged) << cs.message;
  EXPECT_NEAR(cs.steps.back().force_n.z(), c.fz[mid], 1e-6 * c.fz[mid]);
  EXPECT_LT(min_flange_gap(*model, cs.final_state, -1.0), 0.0);
  EXPECT_GT(min_flange_gap(*model, cs.final_state, 1.0), 0.0);
}

}  // namespace

