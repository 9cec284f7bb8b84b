// FTire with tread and road (ftire/ftire_model.h): static equilibrium on a flat road, the
// dynamic model settling to it, free rolling (rolling resistance and power balance), and the
// independence of instances.
#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "ftire/ftire_model.h"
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
