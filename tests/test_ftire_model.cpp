// FTire with tread and road (ftire/ftire_model.h): static equilibrium on a flat road, the
// dynamic model settling to it, free rolling (rolling resistance and power balance), and the
// independence of instances.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <thread>

#include "ftire/friction.h"
#include "ftire/ftire_model.h"
#include "ftire/ftire_rigs.h"
#include "ftire/ftire_scenario.h"
#include "ftire/ftire_static.h"
#include "ftire/error.h"
#include "ftire/tire_data.h"

namespace {

using namespace ftire;

const std::string kFixture =
    std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/hand_205_55R16.yaml";

struct Fixture {
  TireDataFile file = load_tire_data_file(kFixture);
  std::unique_ptr<FTireModel> model = load_ftire_model(file, kFixture);
  double pressure = file.basic.operating.nominal_pressure;
};

RimPose standing(double height, double camber = 0.0) {
  RimPose p;
  p.position = Eigen::Vector3d(0.0, 0.0, height);
  p.rotation = wheel_rotation(0.0, camber, 0.0);
  return p;
}

// Deflection-controlled static loading in `steps` equal steps to deflection d [m].
std::vector<FTireOutput> press(const Fixture& f, const Road& road, double d, int steps,
                               FTireState& state, double camber = 0.0) {
  std::vector<FTireOutput> out;
  for (int k = 1; k <= steps; ++k) {
    FTireOutput o;
    const FTireStaticSummary s = solve_ftire_static(
        *f.model, road, standing(f.model->outer_radius() - d * k / steps, camber), f.pressure,
        FTireStaticOptions{}, state, o);
    EXPECT_TRUE(s.converged) << s.message;
    out.push_back(o);
  }
  return out;
}

TEST(FTireStatic, FlatRoadEquilibriumAndSymmetry) {
  const Fixture f;
  const FlatRoad road;
  FTireState state = ftire_reference_state(*f.model);
  const auto curve = press(f, road, 0.02, 8, state);
  double last = 0.0;
  for (const FTireOutput& o : curve) {
    // The belt's reaction on the rim balances the road's force on the tread (no gravity in the
    // static solve): equal to the solver tolerance (1e-8 of the largest nodal force).
    EXPECT_NEAR(o.force_c.z(), o.contact_force_w.z(), 1e-6 * o.force_c.z());
    // A symmetric tire on a flat road: no side force, no aligning torque, no longitudinal
    // force beyond round-off of the friction states (1e-6 of Fz).
    EXPECT_LT(std::abs(o.force_c.y()), 1e-6 * o.force_c.z());
    EXPECT_LT(std::abs(o.force_c.x()), 1e-6 * o.force_c.z());
    EXPECT_LT(std::abs(o.moment_c.z()), 1e-6 * o.force_c.z());
    EXPECT_GT(o.force_c.z(), last);  // monotone
    last = o.force_c.z();
  }
  const FTireOutput& end = curve.back();
  // a passenger-car footprint at ~20 mm: 0.1 .. 0.2 m long, about the tread width wide
  EXPECT_GT(end.footprint_length, 0.10);
  EXPECT_LT(end.footprint_length, 0.20);
  EXPECT_GT(end.footprint_width, 0.12);
  EXPECT_LE(end.footprint_width, 0.16);
}

TEST(FTireDynamic, StandingTireSettlesToTheStaticSolution) {
  // The rim lowered to the static height over 50 ms and held: the damped belt settles to the
  // static force. Friction anchors depend on the path (dynamic approach vs static steps), so
  // the forces agree to 1 %, not to solver tolerance.
  const Fixture f;
  const FlatRoad road;
  FTireState st = ftire_reference_state(*f.model);
  const double d = 0.015;
  const FTireOutput s = press(f, road, d, 6, st).back();

  FTireSimulationOptions opt;
  opt.gravity = 0.0;
  FTireSimulation sim(*f.model, road, opt);
  const double h0 = f.model->outer_radius(), h1 = h0 - d, ramp = 0.05;
  const RimTrajectory traj = [&](double t) {
    RimKinematics k;
    const double u = std::min(t / ramp, 1.0);
    // smooth ramp z = h0 - (h0 - h1)(3u^2 - 2u^3)
    k.pose.position.z() = h0 - (h0 - h1) * (3 * u * u - 2 * u * u * u);
    k.pose.velocity.z() = t < ramp ? -(h0 - h1) * (6 * u - 6 * u * u) / ramp : 0.0;
    k.acceleration.z() = t < ramp ? -(h0 - h1) * (6 - 12 * u) / (ramp * ramp) : 0.0;
    return k;
  };
  sim.initialize(ftire_reference_state(*f.model), traj, f.pressure);
  for (int k = 0; k < 400; ++k) {
    const FTireStepSummary r = sim.step(5e-4);
    ASSERT_TRUE(r.converged) << r.message;
  }
  EXPECT_NEAR(sim.output().force_c.z(), s.force_c.z(), 0.01 * s.force_c.z());
}

}  // namespace

namespace {

TEST(FTireStatic, TangentMatchesFiniteDifferencesUnderCamber) {
  // The contact part of the static Newton tangent at a loaded, cambered state, sheared sideways
  // (elements sticking and sliding, some touching down), against central differences. Steps of
  // 1e-8 m / 1e-7 rad keep the FD from crossing the stick/slip and contact kinks of the elements
  // at the patch edge; FD error ~eps |f| / h ~ 1e-6 relative, hence 1e-5. (The belt's own
  // tangent is checked in test_belt_model.cpp; here its radial friction sliders sit exactly on
  // their slip limit after the load steps, a kink no central difference resolves.)
  const Fixture f;
  const FlatRoad road;
  FTireState state = ftire_reference_state(*f.model);
  press(f, road, 0.010, 2, state, 0.07);
  Eigen::VectorXd q = state.belt.position;
  for (int i = 0; i < f.model->belt().node_count(); ++i) q(5 * i + 1) += 2e-4;  // shear sideways
  const RimPose pose = standing(f.model->outer_radius() - 0.010, 0.07);
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(q.size());
  ContactOptions co;
  co.time_step = INFINITY;
  const auto residual = [&](const Eigen::VectorXd& at, Eigen::MatrixXd* k) {
    ContactResult cf;
    co.with_jacobians = k != nullptr;
    evaluate_contact(f.model->belt(), f.model->tread(), road, 0.0, pose, at, v0, state.tread, co, cf);
    if (k) *k = Eigen::MatrixXd(cf.stiffness);
    return Eigen::VectorXd(cf.force);
  };
  Eigen::MatrixXd k;
  residual(q, &k);
  // compare the columns of the nodes near the contact patch (bottom, node N/2) only: FD of all
  // 500 columns is slow and the rest carries no contact terms
  const int n = f.model->belt().node_count();
  double worst = 0.0;
  for (int node = n / 2 - 4; node <= n / 2 + 4; ++node)
    for (int d = 0; d < 5; ++d) {
      const int col = 5 * node + d;
      Eigen::VectorXd qp = q, qm = q;
      const double h = d < 3 ? 1e-8 : 1e-7;
      qp(col) += h;
      qm(col) -= h;
      const Eigen::VectorXd fd = (residual(qp, nullptr) - residual(qm, nullptr)) / (2 * h);
      worst = std::max(worst, (fd - k.col(col)).cwiseAbs().maxCoeff() / k.col(col).cwiseAbs().maxCoeff());
    }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace

namespace {

// The fixture at a coarse resolution for the rolling tests (speed: 60 segments, 4 lines, 5 mm).
std::unique_ptr<FTireModel> coarse_model(const TireDataFile& file) {
  TireDataFile f = file;
  f.basic.discretization.belt_segments = 60;
  f.basic.discretization.contact_lines = 4;
  f.basic.discretization.contact_spacing = 0.005;
  return load_ftire_model(f, kFixture);
}

TEST(FTireRigs, SideForcePassesThroughZeroAndSaturatesAtMuFz) {
  // Steady-state side force of the free-rolling tire at 10 m/s, 3000 N. References: symmetry
  // (Fy(-alpha) = -Fy(alpha) for the symmetric tire, to 1e-6 of Fz: only round-off differs),
  // Fy(0) = 0, dFy/dalpha > 0 with tan(alpha) = -v_y / v_x, and at 30 deg, where nearly the
  // whole patch slides, the resultant road force saturates: at most mu_adh Fz (no element can
  // carry more), and at least 0.7 mu_slide(v_slide) Fz. The gap to mu_slide Fz is real and
  // measured: the elements at the leading edge still adhere and build up shear, and an element
  // carries no shear in the substep it touches down in; at this coarse resolution (5 mm, 60
  // segments) the resultant is 0.73 mu_slide Fz, at the default one (2 mm, 100) 0.82 (ftire-sim
  // sweep, docs/ftire-tread.md).
  const Fixture f;
  const auto model = coarse_model(f.file);
  SweepOptions o;
  o.kind = SweepOptions::Kind::kSideForce;
  o.speed = 10.0;
  o.load_n = 3000.0;
  o.pressure = f.pressure;
  const double deg = 3.14159265358979323846 / 180.0;
  o.points = {-1.0 * deg, 0.0, 1.0 * deg, 30.0 * deg};
  o.settle_m = 0.6;
  o.average_m = 0.15;
  const SweepResult r = run_sweep(*model, o);
  ASSERT_TRUE(r.converged) << r.message;
  const double fz = r.points[1].force_c.z();
  EXPECT_LT(std::abs(r.points[1].force_c.y()), 1e-6 * fz);
  EXPECT_GT(r.points[2].force_c.y(), 0.0);
  EXPECT_NEAR(r.points[0].force_c.y(), -r.points[2].force_c.y(), 1e-6 * fz);
  // cornering stiffness of a passenger tire at 3 kN: tens of kN/rad
  const double c_alpha = r.points[2].force_c.y() / (1.0 * deg);
  EXPECT_GT(c_alpha, 2e4);
  EXPECT_LT(c_alpha, 2e5);
  const SweepPoint& big = r.points[3];
  const double resultant = std::hypot(big.force_c.x(), big.force_c.y());
  const FrictionLaw law(f.file.basic.friction);
  const double v_slide = o.speed * std::sin(30.0 * deg);
  EXPECT_GT(big.sliding_share, 0.9);
  EXPECT_GT(resultant, 0.7 * law.mu_sliding(v_slide) * big.force_c.z());
  EXPECT_LT(resultant, 1.0 * law.mu_adhesion(0.0) * big.force_c.z());
}

TEST(FTireRigs, FreeRollingResistanceIsInThePassengerRange) {
  // Free rolling (zero drive torque) at 60 km/h on a flat road with the axle held at a 4000 N
  // preload: the rolling-resistance coefficient -Fx/Fz must lie in 0.005..0.015 (the issue's
  // bound, the range of passenger tires), coming only from the model's dampers, Maxwell and
  // friction elements and the tread's rubber damping and micro-slip.
  const Fixture f;
  const auto model = coarse_model(f.file);
  FTireStaticCaseOptions so;
  so.pressure = f.pressure;
  so.load_n = 4000.0;
  so.steps = 4;
  const FTireStaticCaseSummary pre = ftire_static_load_case(*model, so);
  ASSERT_TRUE(pre.converged) << pre.message;
  const double h = pre.touch_height_m - pre.steps.back().deflection_m;
  const FreeRolling fr = find_free_rolling(*model, pre.final_state, h, 60.0 / 3.6, f.pressure,
                                           0.305, FTireSimulationOptions{}, 0.8);
  ASSERT_TRUE(fr.converged) << fr.message;
  const double cr = -fr.force_c.x() / fr.force_c.z();
  std::printf("free rolling at 60 km/h: c_r = %.4f, r_e = %.4f m, Fz = %.1f N\n", cr,
              fr.rolling_radius_m, fr.force_c.z());
  EXPECT_GT(cr, 0.005) << "rolling resistance coefficient " << cr;
  EXPECT_LT(cr, 0.015) << "rolling resistance coefficient " << cr;
  // the effective rolling radius lies between the loaded and the free radius
  EXPECT_LT(fr.rolling_radius_m, model->outer_radius());
  EXPECT_GT(fr.rolling_radius_m, h);
}

}  // namespace

namespace {

TEST(FTireScenario, StandingScenarioKeepsTheStaticForce) {
  // A scenario whose rim stands still at 300 mm, started in static equilibrium: the start is an
  // equilibrium of the dynamic model too (no gravity in either), so the force holds to the
  // static solver's tolerance plus what the Maxwell elements and dampers see of round-off rates:
  // 1e-6 of Fz.
  const Fixture f;
  const auto model = coarse_model(f.file);
  const Scenario s = read_scenario_string(
      "road: {type: flat}\nduration: 0.01 s\nstep: 0.5 ms\nrim: {time: [0, 0.01], x: [0, 0], "
      "z: [0.3, 0.3], spin_rate: [0, 0]}\noutputs: [fz, fx]\n",
      "<standing>");
  const ScenarioResult r = run_scenario(*model, s, f.pressure, FTireSimulationOptions{});
  ASSERT_TRUE(r.converged) << r.message;
  const std::vector<double>& fz = r.channels.at("fz");
  ASSERT_EQ(fz.size(), 21u);
  EXPECT_GT(fz.front(), 3000.0);
  EXPECT_NEAR(fz.back(), fz.front(), 1e-6 * fz.front());
}

TEST(FTireScenario, BadFilesNameTheKey) {
  const auto error_of = [](const std::string& text) {
    try {
      read_scenario_string(text, "s.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string rim = "rim: {time: [0, 1], x: [0, 1], z: [0.3, 0.3], spin_rate: [0, 0]}\n";
  EXPECT_NE(error_of("duration: 1 s\n" + rim + "colour: red\n").find("colour"), std::string::npos);
  EXPECT_NE(error_of("duration: 2 s\n" + rim).find("rim.time"), std::string::npos);  // not covered
  EXPECT_NE(error_of("duration: 1 s\nrim: {time: [0, 1], x: [0], z: [0.3, 0.3], spin_rate: [0, 0]}\n")
                .find("rim.x"),
            std::string::npos);
  EXPECT_NE(error_of("duration: 1 kg\n" + rim).find("duration"), std::string::npos);
  EXPECT_NE(error_of("duration: 1 s\n" + rim + "outputs: [fz, speed]\n").find("outputs"),
            std::string::npos);
}

}  // namespace
