// The FTire C API (ftire/ftire_c.h): life cycle and error reporting, a loaded start, agreement
// with the C++ simulation driven by the same analytic trajectory (which the API's rim
// interpolation reproduces exactly for constant speed and spin), independence of instances on
// threads, invalid rim states, road callbacks against the built-in flat road, a pressure
// change mid-run, calls out of order, and the header compiled as strict C99.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <unistd.h>
#include <vector>

#include "ftire/ftire_c.h"
#include "ftire/ftire_model.h"
#include "ftire/tire_data.h"

namespace {

namespace fs = std::filesystem;

const std::string kFixture =
    std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/hand_205_55R16.yaml";

// A temp folder of this process, removed at exit.
const fs::path& temp_dir() {
  struct Dir {
    fs::path path = fs::path(testing::TempDir()) / ("ftire_c_api_" + std::to_string(getpid()));
    Dir() { fs::create_directories(path); }
    ~Dir() {
      std::error_code ec;
      fs::remove_all(path, ec);
    }
  };
  static const Dir dir;
  return dir.path;
}

// The fixture with a coarse discretization (60 belt segments, 4 contact lines, 5 mm spacing:
// about 1/7 of the contact elements and 0.6 of the belt DOF; Fz within 0.5 % of the full one at
// 15 mm), written into temp_dir() (the same text on every call).
std::string coarse_fixture() {
  std::ifstream in(kFixture);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  const std::string from = "discretization:\n  belt_segments: 100\n";
  const std::size_t at = text.find(from);
  if (at == std::string::npos) return "";
  text.replace(at, from.size(),
               "discretization:\n  belt_segments: 60\n  contact_lines: 4\n  contact_spacing: 0.005\n");
  const fs::path path = temp_dir() / "coarse.yaml";
  std::ofstream(path) << text;
  return path.string();
}

// The rim of a wheel on the ground plane at axle height z [m], rolling along x at v [m/s] with
// spin w [rad/s] about the spin axis y: the analytic trajectory every rolling test uses.
ftire::RimKinematics analytic_rim(double t, double z, double v, double w) {
  ftire::RimKinematics k;
  k.pose.position = Eigen::Vector3d(v * t, 0.0, z);
  k.pose.rotation = ftire::wheel_rotation(0.0, 0.0, w * t);
  k.pose.velocity = Eigen::Vector3d(v, 0.0, 0.0);
  k.pose.angular_velocity = Eigen::Vector3d(0.0, w, 0.0);
  return k;
}

ftire_rim_state c_rim(const ftire::RimKinematics& k, double t) {
  ftire_rim_state r{};
  r.time = t;
  for (int i = 0; i < 3; ++i) {
    r.position[i] = k.pose.position(i);
    r.velocity[i] = k.pose.velocity(i);
    r.angular_velocity[i] = k.pose.angular_velocity(i);
    for (int j = 0; j < 3; ++j) r.rotation[3 * i + j] = k.pose.rotation(i, j);
  }
  return r;
}

constexpr double kDeflection = 0.015;  // [m]
constexpr double kSpeed = 10.0;        // [m/s]
constexpr double kStep = 1e-3;         // [s]
// free-rolling spin from the fixture's rolling circumference 1.93 m
const double kSpin = kSpeed / (1.93 / (2.0 * std::numbers::pi));

ftire_rim_state rolling_state(double t, double z) { return c_rim(analytic_rim(t, z, kSpeed, kSpin), t); }

// An instance owned by the test (a test failure if it cannot be created).
struct Tire {
  ftire_tire* t = nullptr;
  explicit Tire(const std::string& path) {
    char msg[512];
    const int rc = ftire_create_ex(path.c_str(), &t, msg, sizeof msg);
    EXPECT_EQ(rc, FTIRE_OK) << msg;
  }
  ~Tire() { ftire_destroy(t); }
  Tire(const Tire&) = delete;
  Tire& operator=(const Tire&) = delete;
  double axle_height() const { return ftire_outer_radius(t) - kDeflection; }
};

// The rolling scenario: loaded start at 15 mm, then `steps` steps of 1 ms at 10 m/s. The
// outputs after initialize and after every step, each zeroed before the call so that memcmp
// sees only what the library wrote.
std::vector<ftire_outputs> run_rolling(const std::string& path, int steps) {
  Tire tire(path);
  std::vector<ftire_outputs> out(static_cast<std::size_t>(steps) + 1);
  std::memset(out.data(), 0, out.size() * sizeof(ftire_outputs));
  const double z = tire.axle_height();
  const ftire_rim_state r0 = rolling_state(0.0, z);
  if (ftire_initialize(tire.t, &r0, 1) != FTIRE_OK) return {};
  if (ftire_get_outputs(tire.t, &out[0]) != FTIRE_OK) return {};
  for (int k = 1; k <= steps; ++k) {
    const ftire_rim_state r = rolling_state(k * kStep, z);
    if (ftire_step(tire.t, &r, &out[static_cast<std::size_t>(k)]) != FTIRE_OK) return {};
  }
  return out;
}

bool bitwise_equal(const std::vector<ftire_outputs>& a, const std::vector<ftire_outputs>& b) {
  return a.size() == b.size() && !a.empty() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(ftire_outputs)) == 0;
}

// ---- (1) life cycle and error messages ---------------------------------------------------------

TEST(CApi, CreateDestroyAndBadPath) {
  const std::string path = coarse_fixture();
  ASSERT_FALSE(path.empty());
  {
    Tire tire(path);
    ASSERT_NE(tire.t, nullptr);
    EXPECT_EQ(ftire_belt_node_count(tire.t), 60);
    // the fixture's outer radius: diameter 632 mm
    EXPECT_NEAR(ftire_outer_radius(tire.t), 0.316, 1e-3);
    EXPECT_STREQ(ftire_message(tire.t), "");
  }
  ftire_destroy(nullptr);  // a no-op

  ftire_tire* t = reinterpret_cast<ftire_tire*>(&t);  // not NULL: must be reset
  char msg[256] = "unchanged";
  EXPECT_EQ(ftire_create_ex("/no/such/dir/missing_tire.yaml", &t, msg, sizeof msg), FTIRE_INVALID_INPUT);
  EXPECT_EQ(t, nullptr);
  EXPECT_NE(std::strstr(msg, "missing_tire.yaml"), nullptr) << msg;
  // a short buffer: truncated and NUL-terminated
  char tiny[8];
  std::memset(tiny, 'x', sizeof tiny);
  EXPECT_EQ(ftire_create_ex("/no/such/dir/missing_tire.yaml", &t, tiny, sizeof tiny), FTIRE_INVALID_INPUT);
  EXPECT_EQ(std::strlen(tiny), sizeof tiny - 1);
  // the plain form and NULL arguments
  EXPECT_EQ(ftire_create("/no/such/file.yaml", &t), FTIRE_INVALID_INPUT);
  EXPECT_EQ(t, nullptr);
  EXPECT_EQ(ftire_create(nullptr, &t), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_create(path.c_str(), nullptr), FTIRE_INVALID_INPUT);
  // a file that is not a tire data file: the message names it
  const std::string bad = (temp_dir() / "not_a_tire.yaml").string();
  std::ofstream(bad) << "schema_version: 1\nidentification: {size: 205/55 R16}\n";
  EXPECT_EQ(ftire_create_ex(bad.c_str(), &t, msg, sizeof msg), FTIRE_INVALID_INPUT);
  EXPECT_NE(std::strstr(msg, "not_a_tire.yaml"), nullptr) << msg;
  EXPECT_STREQ(ftire_status_name(FTIRE_NUMERICAL_FAILURE), "FTIRE_NUMERICAL_FAILURE");
}

// ---- (2) a loaded start at rest ------------------------------------------------------------

TEST(CApi, StandingLoadedStartHoldsItsForce) {
  // Gravity off: the static equilibrium is solved without it, so with gravity the belt's weight
  // (6.5 kg, 64 N = 1.3 % of Fz) would settle in during the steps. Without it the loaded state
  // is an equilibrium of the dynamic model too (rim at rest: no rates, Maxwell elements
  // relaxed), off only by the static solver's residual: at most 1e-8 of the largest nodal force
  // (the ~11 kN belt pre-tension), 1e-4 N per DOF, 6e-3 N = 1.2e-6 Fz even if all 60 nodes
  // added up. 1e-5 Fz is that with margin (observed 7e-15), 100 times tighter than the 0.1 % a
  // user would call "holds its load".
  Tire tire(coarse_fixture());
  ASSERT_EQ(ftire_set_gravity(tire.t, 0.0), FTIRE_OK);
  ftire_rim_state rim = c_rim(analytic_rim(0.0, tire.axle_height(), 0.0, 0.0), 0.0);
  ASSERT_EQ(ftire_initialize(tire.t, &rim, 1), FTIRE_OK) << ftire_message(tire.t);
  ftire_outputs start{};
  ASSERT_EQ(ftire_get_outputs(tire.t, &start), FTIRE_OK);
  const double fz0 = start.force_c[2];
  // the fixture's hand internal data give 5.07 kN at 15 mm with its own discretization (they
  // are not fitted to its measured flat curve, 3.36 kN), the coarse one 0.5 % less
  EXPECT_GT(fz0, 4000.0);
  EXPECT_LT(fz0, 6000.0);
  EXPECT_GT(start.elements_in_contact, 0);
  for (int k = 1; k <= 20; ++k) {
    rim.time = k * kStep;
    ftire_outputs o{};
    ASSERT_EQ(ftire_step(tire.t, &rim, &o), FTIRE_OK) << ftire_message(tire.t);
    EXPECT_NEAR(o.force_c[2], fz0, 1e-5 * fz0) << "step " << k;
    EXPECT_EQ(o.substeps, 1);  // no spin: one substep per step
  }
  // the belt shape: N rim-frame nodes, the lowest flattened by about the deflection
  std::vector<double> xyz(3 * 60);
  ASSERT_EQ(ftire_belt_positions(tire.t, xyz.data(), 60), FTIRE_OK);
  const double bottom = xyz[3 * 30 + 2];  // node N/2 is at the bottom
  EXPECT_GT(bottom, -0.304 + 0.005);
  EXPECT_LT(bottom, -0.304 + 0.02);
}

// ---- (3) the interpolated rim against the analytic trajectory -------------------------------

// Runs the C API and the C++ simulation side by side with the same model, road and start; the
// C API sees only the rim states at the step ends, the C++ run the analytic trajectory.
void compare_with_cpp(const std::string& path, double step, int steps) {
  Tire tire(path);
  // gravity on: its direction in the rim frame is one more thing the rotation must get right
  ASSERT_EQ(ftire_set_gravity(tire.t, 9.81), FTIRE_OK);
  const double z = tire.axle_height();
  const ftire::TireDataFile file = ftire::load_tire_data_file(path);
  const std::unique_ptr<ftire::FTireModel> model = ftire::load_ftire_model(file, path);
  const double pressure = file.basic.operating.nominal_pressure;
  const ftire::FlatRoad road;
  ftire::FTireState state = ftire::ftire_reference_state(*model);
  ftire::FTireOutput stat;
  ASSERT_TRUE(ftire::solve_ftire_static(*model, road, analytic_rim(0.0, z, kSpeed, kSpin).pose, pressure,
                                        ftire::FTireStaticOptions{}, state, stat)
                  .converged);
  ftire::FTireSimulationOptions options;
  options.max_rim_rotation_per_step = file.basic.discretization.max_rim_rotation_per_step;
  options.gravity = 9.81;
  ftire::FTireSimulation sim(*model, road, options);
  sim.initialize(state, [z](double t) { return analytic_rim(t, z, kSpeed, kSpin); }, pressure);

  const ftire_rim_state r0 = rolling_state(0.0, z);
  ASSERT_EQ(ftire_initialize(tire.t, &r0, 1), FTIRE_OK) << ftire_message(tire.t);
  ftire_outputs o{};
  ASSERT_EQ(ftire_get_outputs(tire.t, &o), FTIRE_OK);
  // the same static solve and the same initialization: identical to the last bit
  EXPECT_EQ(o.force_c[2], sim.output().force_c.z());

  double worst_force = 0.0, worst_moment = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const ftire_rim_state r = rolling_state(k * step, z);
    ASSERT_EQ(ftire_step(tire.t, &r, &o), FTIRE_OK) << ftire_message(tire.t);
    const ftire::FTireStepSummary s = sim.step(step);
    ASSERT_TRUE(s.converged) << s.message;
    ASSERT_EQ(o.substeps, s.substeps);
    const ftire::FTireOutput& c = sim.output();
    const double scale = c.force_c.norm();
    for (int i = 0; i < 3; ++i) {
      worst_force = std::max(worst_force, std::abs(o.force_c[i] - c.force_c(i)) / scale);
      worst_moment = std::max(worst_moment,
                              std::abs(o.moment_c[i] - c.moment_c(i)) / (scale * ftire_outer_radius(tire.t)));
    }
    EXPECT_EQ(o.elements_in_contact, c.elements_in_contact);
  }
  // For constant velocity and spin the Hermite position, the geodesic rotation and the linear
  // angular velocity are the analytic motion exactly; what differs is round-off in the rim
  // kinematics (~1e-16 relative: R_y(s phi) Q0 vs R_y(w t), c0 + s v h vs v t, accelerations
  // ~eps v / h instead of 0). Newton stops at 1e-11 relative residual, so the converged forces
  // may differ by about that; 1e-9 relative (force: of |F|; moment: of |F| times the outer
  // radius, since Mx, Mz are near zero) leaves a factor 100 over it (observed 3e-14) and is far
  // below any interpolation error (a wrong turn, a chord instead of the arc). A touch-down or
  // stick/slip switch of one element tipped over by round-off would jump by ~1e-2; none is.
  EXPECT_LT(worst_force, 1e-9);
  EXPECT_LT(worst_moment, 1e-9);
}

TEST(CApi, InterpolatedRimMatchesTheAnalyticTrajectory) {
  compare_with_cpp(coarse_fixture(), kStep, 20);
}

TEST(CApi, LongStepsTurnTheWayTheRimSpins) {
  // One step of 0.1 s at 32.6 rad/s turns the rim by 3.26 rad, more than half a turn: the
  // shortest geodesic would turn it 3.03 rad backwards. Inside, the simulation still takes its
  // 1-degree substeps (187); the comparison is the same as above.
  compare_with_cpp(coarse_fixture(), 0.1, 1);
}

// A rim off the ground (no contact, so the rim force is the belt's inertia and weight, a
// smooth function of the rim motion) moving as x = v0 t + a0 t^2 / 2 + j t^3 / 6 with the spin
// angle x / r of rolling, and bouncing: z = z0 + A sin(2 pi f t).
struct Motion {
  double v0 = 0.0, a0 = 0.0, jerk = 0.0;  // [m/s], [m/s^2], [m/s^3]
  double amplitude = 0.0;                 // [m] at 15 Hz
};

ftire::RimKinematics moving_rim(const Motion& m, double t, double z0) {
  const double r = 1.93 / (2.0 * std::numbers::pi), w = 2.0 * std::numbers::pi * 15.0;
  const double x = m.v0 * t + m.a0 * t * t / 2.0 + m.jerk * t * t * t / 6.0;
  const double v = m.v0 + m.a0 * t + m.jerk * t * t / 2.0, a = m.a0 + m.jerk * t;
  ftire::RimKinematics k;
  k.pose.position = Eigen::Vector3d(x, 0.0, z0 + m.amplitude * std::sin(w * t));
  k.pose.rotation = ftire::wheel_rotation(0.0, 0.0, x / r);
  k.pose.velocity = Eigen::Vector3d(v, 0.0, m.amplitude * w * std::cos(w * t));
  k.pose.angular_velocity = Eigen::Vector3d(0.0, v / r, 0.0);
  k.acceleration = Eigen::Vector3d(a, 0.0, -m.amplitude * w * w * std::sin(w * t));
  k.angular_acceleration = Eigen::Vector3d(0.0, a / r, 0.0);
  return k;
}

// max over t = 2, 4, .., 20 ms of |F_C - F_C++|, relative to the largest |F_C++|, with steps of
// h [s]: the C API fed the rim states at the step ends, the C++ simulation the analytic motion.
double interpolation_error(const std::string& path, const Motion& m, double h) {
  Tire tire(path);
  EXPECT_EQ(ftire_set_gravity(tire.t, 9.81), FTIRE_OK);
  const double z0 = ftire_outer_radius(tire.t) + 0.05;
  const ftire::TireDataFile file = ftire::load_tire_data_file(path);
  const std::unique_ptr<ftire::FTireModel> model = ftire::load_ftire_model(file, path);
  const double pressure = file.basic.operating.nominal_pressure;
  const ftire::FlatRoad road;
  ftire::FTireSimulationOptions options;
  options.max_rim_rotation_per_step = file.basic.discretization.max_rim_rotation_per_step;
  options.gravity = 9.81;  // the belt's weight on top of its inertia: a rim force at rest too
  ftire::FTireSimulation sim(*model, road, options);
  sim.initialize(ftire::ftire_reference_state(*model), [&](double t) { return moving_rim(m, t, z0); },
                 pressure);
  const ftire_rim_state r0 = c_rim(moving_rim(m, 0.0, z0), 0.0);
  EXPECT_EQ(ftire_initialize(tire.t, &r0, 0), FTIRE_OK);
  const int n = static_cast<int>(std::lround(0.02 / h)), every = static_cast<int>(std::lround(0.002 / h));
  double worst = 0.0, scale = 0.0;
  for (int k = 1; k <= n; ++k) {
    const ftire_rim_state r = c_rim(moving_rim(m, k * h, z0), k * h);
    ftire_outputs o{};
    EXPECT_EQ(ftire_step(tire.t, &r, &o), FTIRE_OK) << ftire_message(tire.t);
    EXPECT_TRUE(sim.step(h).converged);
    if (k % every) continue;
    const Eigen::Vector3d fc(o.force_c[0], o.force_c[1], o.force_c[2]);
    worst = std::max(worst, (fc - sim.output().force_c).norm());
    scale = std::max(scale, sim.output().force_c.norm());
  }
  return worst / scale;
}

TEST(CApi, RimInterpolationConvergesToTheAnalyticMotion) {
  const std::string path = coarse_fixture();
  // Bouncing (no spin): the Hermite position is 4th-order, its acceleration 2nd-order accurate,
  // so halving h divides the error by about 4 (observed 3.9); 3 asks for order > 1.58.
  const Motion bounce{0.0, 0.0, 0.0, 0.002};
  const double b2 = interpolation_error(path, bounce, 2e-3), b1 = interpolation_error(path, bounce, 1e-3),
               b05 = interpolation_error(path, bounce, 5e-4);
  EXPECT_GT(b2 / b1, 3.0) << b2 << " " << b1;
  EXPECT_GT(b1 / b05, 3.0) << b1 << " " << b05;
  // Spinning up with a jerk: the linear angular velocity's angular acceleration is constant
  // over a step, the mean of the true one rather than its end value, a lag of h/2 that makes
  // this part first order (observed ratio 2.0, 3.2 at the coarsest step); 1.7 asks for order
  // > 0.77.
  const Motion spin_up{5.0, 0.0, 5000.0, 0.0};
  const double s2 = interpolation_error(path, spin_up, 2e-3), s1 = interpolation_error(path, spin_up, 1e-3),
               s05 = interpolation_error(path, spin_up, 5e-4);
  EXPECT_GT(s2 / s1, 1.7) << s2 << " " << s1;
  EXPECT_GT(s1 / s05, 1.7) << s1 << " " << s05;
  // Accelerating from the first instant: ftire_initialize knows no acceleration; the first step
  // re-derives the belt's consistent accelerations from its segment (exact here), without which
  // the integrator, which damps only the highest frequencies, carries a 10 % error on (0.105
  // observed); what is left is the geodesic's O(h^2) miss of the quadratic spin angle at the
  // substep ends inside a step (1.2e-6 observed).
  const Motion launch{5.0, 20.0, 0.0, 0.0};
  EXPECT_LT(interpolation_error(path, launch, 1e-3), 1e-4);
}

// ---- (4) instances on threads ---------------------------------------------------------------

TEST(CApi, InstancesOnTwoThreadsMatchOneAloneBitwise) {
  // No shared mutable state: two instances running at once give the very bits of one alone.
  const std::string path = coarse_fixture();
  const std::vector<ftire_outputs> alone = run_rolling(path, 30);
  ASSERT_EQ(alone.size(), 31u);
  std::vector<ftire_outputs> a, b;
  std::thread ta([&] { a = run_rolling(path, 30); });
  std::thread tb([&] { b = run_rolling(path, 30); });
  ta.join();
  tb.join();
  EXPECT_TRUE(bitwise_equal(alone, a));
  EXPECT_TRUE(bitwise_equal(alone, b));
  EXPECT_GT(alone.back().force_c[2], 2000.0);
}

// ---- (5) invalid rim states -------------------------------------------------------------------

TEST(CApi, InvalidRimStateIsRejectedAndTheInstanceStaysUsable) {
  const std::string path = coarse_fixture();
  const std::vector<ftire_outputs> reference = run_rolling(path, 3);
  ASSERT_EQ(reference.size(), 4u);

  Tire tire(path);
  const double z = tire.axle_height();
  std::vector<ftire_outputs> out(4);
  std::memset(out.data(), 0, out.size() * sizeof(ftire_outputs));
  const ftire_rim_state r0 = rolling_state(0.0, z);
  ASSERT_EQ(ftire_initialize(tire.t, &r0, 1), FTIRE_OK);
  ASSERT_EQ(ftire_get_outputs(tire.t, &out[0]), FTIRE_OK);
  ftire_rim_state r1 = rolling_state(kStep, z);
  ASSERT_EQ(ftire_step(tire.t, &r1, &out[1]), FTIRE_OK);

  // every way of being wrong, each rejected before anything changes
  ftire_rim_state bad = rolling_state(2 * kStep, z);
  bad.position[2] = std::nan("");
  EXPECT_EQ(ftire_step(tire.t, &bad, nullptr), FTIRE_INVALID_INPUT);
  EXPECT_NE(std::strstr(ftire_message(tire.t), "position"), nullptr) << ftire_message(tire.t);
  bad = rolling_state(2 * kStep, z);
  bad.angular_velocity[1] = INFINITY;
  EXPECT_EQ(ftire_step(tire.t, &bad, nullptr), FTIRE_INVALID_INPUT);
  bad = rolling_state(2 * kStep, z);
  bad.rotation[0] *= 1.01;  // scaled: not a rotation
  EXPECT_EQ(ftire_step(tire.t, &bad, nullptr), FTIRE_INVALID_INPUT);
  EXPECT_NE(std::strstr(ftire_message(tire.t), "rotation"), nullptr) << ftire_message(tire.t);
  bad = rolling_state(2 * kStep, z);
  for (int j = 0; j < 3; ++j) bad.rotation[j] = -bad.rotation[j];  // a reflection, det -1
  EXPECT_EQ(ftire_step(tire.t, &bad, nullptr), FTIRE_INVALID_INPUT);
  bad = rolling_state(2 * kStep, z);
  const Eigen::Matrix3d lying = ftire::wheel_rotation(0.0, 0.5 * std::numbers::pi, 0.0);  // spin axis up
  for (int i = 0; i < 9; ++i) bad.rotation[i] = lying(i / 3, i % 3);
  EXPECT_EQ(ftire_step(tire.t, &bad, nullptr), FTIRE_INVALID_INPUT);
  EXPECT_NE(std::strstr(ftire_message(tire.t), "C-axis"), nullptr) << ftire_message(tire.t);
  bad = rolling_state(kStep, z);  // h = 0
  EXPECT_EQ(ftire_step(tire.t, &bad, nullptr), FTIRE_INVALID_INPUT);
  bad = rolling_state(0.5 * kStep, z);  // h < 0
  EXPECT_EQ(ftire_step(tire.t, &bad, nullptr), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_step(tire.t, nullptr, nullptr), FTIRE_INVALID_INPUT);

  // ...and the run goes on as if they had never been made
  for (int k = 2; k <= 3; ++k) {
    const ftire_rim_state r = rolling_state(k * kStep, z);
    ASSERT_EQ(ftire_step(tire.t, &r, &out[static_cast<std::size_t>(k)]), FTIRE_OK) << ftire_message(tire.t);
  }
  EXPECT_TRUE(bitwise_equal(reference, out));
  EXPECT_STREQ(ftire_message(tire.t), "");

  // an invalid initial state: rejected, the instance not started
  Tire fresh(path);
  bad = rolling_state(0.0, z);
  bad.time = NAN;
  EXPECT_EQ(ftire_initialize(fresh.t, &bad, 1), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_step(fresh.t, &r1, nullptr), FTIRE_USAGE_ERROR);
}

// ---- (6) road callbacks ---------------------------------------------------------------------

// A flat road at z = 0 by callback: only the height is set, the other outputs keep their
// defaults (normal up, friction scale 1, road at rest).
int flat_callback(void*, double, double, double, double* height, double*, double*, double*) {
  *height = 0.0;
  return 0;
}

struct Switchable {
  int fail_with = 0;  // the code to return; 0: succeed
  bool nan_height = false;
};
int switchable_callback(void* user, double, double, double, double* height, double*, double*, double*) {
  const Switchable& s = *static_cast<const Switchable*>(user);
  *height = s.nan_height ? std::nan("") : 0.0;
  return s.fail_with;
}

// Loaded start at 15 mm, then `steps` steps of 1 ms at speed v [m/s] and spin w [rad/s].
std::vector<ftire_outputs> run_on(ftire_tire* t, int steps, double v, double w) {
  std::vector<ftire_outputs> out(static_cast<std::size_t>(steps) + 1);
  std::memset(out.data(), 0, out.size() * sizeof(ftire_outputs));
  const double z = ftire_outer_radius(t) - kDeflection;
  const ftire_rim_state r0 = c_rim(analytic_rim(0.0, z, v, w), 0.0);
  if (ftire_initialize(t, &r0, 1) != FTIRE_OK || ftire_get_outputs(t, &out[0]) != FTIRE_OK) return {};
  for (int k = 1; k <= steps; ++k) {
    const ftire_rim_state r = c_rim(analytic_rim(k * kStep, z, v, w), k * kStep);
    if (ftire_step(t, &r, &out[static_cast<std::size_t>(k)]) != FTIRE_OK) return {};
  }
  return out;
}

TEST(CApi, FlatRoadCallbackGivesTheFlatRoadsForcesBitwise) {
  // The callback road has no height bound, so the proximity test lets every element through to
  // the exact distance test; those that do not touch add nothing, so the static equilibrium, a
  // few steps standing and a few rolling must come out identical to the last bit.
  const std::string path = coarse_fixture();
  Tire builtin(path), callback(path);
  ASSERT_EQ(ftire_set_road_flat(builtin.t, 0.0, 1.0), FTIRE_OK);
  ASSERT_EQ(ftire_set_road_callback(callback.t, flat_callback, nullptr), FTIRE_OK);
  for (const double v : {0.0, kSpeed}) {
    const double w = v > 0.0 ? kSpin : 0.0;
    const std::vector<ftire_outputs> a = run_on(builtin.t, 5, v, w), b = run_on(callback.t, 5, v, w);
    ASSERT_EQ(a.size(), 6u);
    ASSERT_EQ(b.size(), 6u);
    EXPECT_TRUE(bitwise_equal(a, b)) << "v = " << v;
    EXPECT_GT(a[0].elements_in_contact, 0);
  }
}

TEST(CApi, FailingRoadCallbackIsAnErrorNotACrash) {
  Tire tire(coarse_fixture());
  Switchable user;
  ASSERT_EQ(ftire_set_road_callback(tire.t, switchable_callback, &user), FTIRE_OK);
  const double z = tire.axle_height();
  const ftire_rim_state r0 = rolling_state(0.0, z), r1 = rolling_state(kStep, z),
                        r2 = rolling_state(2 * kStep, z);
  ASSERT_EQ(ftire_initialize(tire.t, &r0, 1), FTIRE_OK) << ftire_message(tire.t);
  ASSERT_EQ(ftire_step(tire.t, &r1, nullptr), FTIRE_OK);

  // an error code in a step: that step fails, the instance is failed until initialized again
  user.fail_with = 7;
  EXPECT_EQ(ftire_step(tire.t, &r2, nullptr), FTIRE_INVALID_INPUT);
  EXPECT_NE(std::strstr(ftire_message(tire.t), "road callback"), nullptr) << ftire_message(tire.t);
  EXPECT_NE(std::strstr(ftire_message(tire.t), "code 7"), nullptr) << ftire_message(tire.t);
  EXPECT_EQ(ftire_step(tire.t, &r2, nullptr), FTIRE_FAILED_STATE);
  user.fail_with = 0;
  EXPECT_EQ(ftire_step(tire.t, &r2, nullptr), FTIRE_FAILED_STATE);
  ASSERT_EQ(ftire_initialize(tire.t, &r0, 1), FTIRE_OK) << ftire_message(tire.t);
  EXPECT_EQ(ftire_step(tire.t, &r1, nullptr), FTIRE_OK) << ftire_message(tire.t);

  // a NaN height in the static equilibrium of ftire_initialize
  user.nan_height = true;
  EXPECT_EQ(ftire_initialize(tire.t, &r0, 1), FTIRE_INVALID_INPUT);
  EXPECT_NE(std::strstr(ftire_message(tire.t), "non-finite height"), nullptr) << ftire_message(tire.t);
  EXPECT_EQ(ftire_step(tire.t, &r1, nullptr), FTIRE_FAILED_STATE);
  EXPECT_EQ(ftire_set_road_callback(tire.t, nullptr, nullptr), FTIRE_INVALID_INPUT);
}

// ---- (7) pressure change mid-run ----------------------------------------------------------------

TEST(CApi, PressureChangeMidRunContinues) {
  // 10 steps at the nominal 2.5 bar, then 2.0 bar for 10 steps, against a run held at 2.5 bar:
  // every step converges, and at the fixed axle height the softer tire carries less. The
  // side-wall stiffnesses follow c(p) = c_ref (1 + k_p (p/p_ref - 1)), k_p = 0.49 (radial):
  // -9.8 % at once, so 3 % is a safe margin that a pressure that did not apply would miss.
  const std::string path = coarse_fixture();
  Tire held(path), dropped(path);
  const double z = held.axle_height();
  const ftire_rim_state r0 = rolling_state(0.0, z);
  ASSERT_EQ(ftire_initialize(held.t, &r0, 1), FTIRE_OK);
  ASSERT_EQ(ftire_initialize(dropped.t, &r0, 1), FTIRE_OK);
  ftire_outputs a{}, b{};
  for (int k = 1; k <= 20; ++k) {
    if (k == 11) {
      ASSERT_EQ(ftire_set_pressure(dropped.t, 2.0e5), FTIRE_OK);
    }
    const ftire_rim_state r = rolling_state(k * kStep, z);
    ASSERT_EQ(ftire_step(held.t, &r, &a), FTIRE_OK) << ftire_message(held.t);
    ASSERT_EQ(ftire_step(dropped.t, &r, &b), FTIRE_OK) << ftire_message(dropped.t);
    if (k <= 10) {
      EXPECT_EQ(a.force_c[2], b.force_c[2]);
    }
  }
  EXPECT_LT(b.force_c[2], 0.97 * a.force_c[2]);
  EXPECT_GT(b.force_c[2], 0.5 * a.force_c[2]);
  EXPECT_EQ(ftire_set_pressure(dropped.t, -1.0), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_set_pressure(dropped.t, NAN), FTIRE_INVALID_INPUT);
}

// ---- (8) calls out of order and NULL handles ----------------------------------------------------

TEST(CApi, CallsOutOfOrderReturnErrorCodes) {
  Tire tire(coarse_fixture());
  const ftire_rim_state r = rolling_state(kStep, tire.axle_height());
  ftire_outputs o{};
  EXPECT_EQ(ftire_step(tire.t, &r, &o), FTIRE_USAGE_ERROR);
  EXPECT_NE(std::strstr(ftire_message(tire.t), "ftire_initialize"), nullptr) << ftire_message(tire.t);
  EXPECT_EQ(ftire_get_outputs(tire.t, &o), FTIRE_USAGE_ERROR);
  // before a run the belt is the inflated reference: node 0 on top at the belt radius 0.304 m
  std::vector<double> xyz(3 * 60);
  EXPECT_EQ(ftire_belt_positions(tire.t, xyz.data(), 59), FTIRE_INVALID_INPUT);
  ASSERT_EQ(ftire_belt_positions(tire.t, xyz.data(), 60), FTIRE_OK);
  EXPECT_NEAR(xyz[2], 0.304, 1e-12);
  EXPECT_NEAR(xyz[0], 0.0, 1e-12);

  // bad road inputs: errors with messages, the instance unaffected
  EXPECT_EQ(ftire_set_road_file(tire.t, "/no/such/road.yaml"), FTIRE_INVALID_INPUT);
  EXPECT_NE(std::strstr(ftire_message(tire.t), "road.yaml"), nullptr) << ftire_message(tire.t);
  EXPECT_EQ(ftire_set_road_cleat_spec(tire.t, "20x"), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_set_road_flat(tire.t, 0.0, -1.0), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_set_gravity(tire.t, -9.81), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_set_road_cleat_spec(tire.t, "20x20:profile=round:edge=3mm:x=0.5m"), FTIRE_OK);
  EXPECT_STREQ(ftire_message(tire.t), "");

  // NULL handles never crash
  EXPECT_EQ(ftire_step(nullptr, &r, &o), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_initialize(nullptr, &r, 0), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_set_pressure(nullptr, 2e5), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_belt_positions(nullptr, xyz.data(), 60), FTIRE_INVALID_INPUT);
  EXPECT_EQ(ftire_belt_node_count(nullptr), 0);
  EXPECT_TRUE(std::isnan(ftire_outer_radius(nullptr)));
  EXPECT_NE(ftire_message(nullptr), nullptr);
}

// ---- the header is C99 ------------------------------------------------------------------------

TEST(CApi, HeaderAndExampleCompileAsStrictC99) {
  // The project's C compiler, from the build's CMake cache, checks tests/c_api_smoke.c (which
  // includes ftire/ftire_c.h) in C99 with every pedantic warning an error.
  std::ifstream cache(std::string(FTIRE_BINARY_DIR) + "/CMakeCache.txt");
  std::string line, cc;
  while (std::getline(cache, line))
    if (line.rfind("CMAKE_C_COMPILER:", 0) == 0) cc = line.substr(line.find('=') + 1);
  ASSERT_FALSE(cc.empty()) << "no CMAKE_C_COMPILER in the CMake cache";
  const std::string src = std::string(FTIRE_SOURCE_DIR);
  const std::string cmd = "'" + cc + "' -std=c99 -pedantic-errors -Wall -Wextra -Werror -fsyntax-only -I'" +
                          src + "/libftire/include' '" + src + "/tests/c_api_smoke.c' 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string diagnostics;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) diagnostics += buf;
  EXPECT_EQ(pclose(p), 0) << cmd << "\n" << diagnostics;
}

}  // namespace
