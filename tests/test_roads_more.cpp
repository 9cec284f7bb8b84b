// The roads beyond flat and cleat (docs/roads.md): plank, pot-hole, sine, step, drum, four-post
// plate and grid. For each: heights at hand-computed points, normals against central
// differences of the height, max_height as an upper bound of dense sampling over random boxes and
// within a stated margin of it, and the road file (round trips and bad input naming the key).
// Drum: the surface velocity against d/dt of a moving cleat point. Grid: bilinear exactness on a
// plane and the CSV reader's errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <numbers>
#include <ostream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "ftire/error.h"
#include "ftire/road.h"

namespace ftire {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

template <class F>
InputError expect_error(F body) {
  try {
    body();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError("none");
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

void expect_normal(const Eigen::Vector3d& n, const Eigen::Vector3d& expected, double tol) {
  EXPECT_NEAR(n.x(), expected.x(), tol) << n.transpose() << " vs " << expected.transpose();
  EXPECT_NEAR(n.y(), expected.y(), tol) << n.transpose() << " vs " << expected.transpose();
  EXPECT_NEAR(n.z(), expected.z(), tol) << n.transpose() << " vs " << expected.transpose();
}

// the normal (-z_x, -z_y, 1)/|.| from central differences of the height with step h
Eigen::Vector3d fd_normal(const Road& road, double x, double y, double t, double h) {
  const double zx = (road.height(x + h, y, t) - road.height(x - h, y, t)) / (2 * h);
  const double zy = (road.height(x, y + h, t) - road.height(x, y - h, t)) / (2 * h);
  return Eigen::Vector3d(-zx, -zy, 1.0).normalized();
}

// max_height over random boxes against the highest of dense samples (an n x n lattice including
// the box edges, plus the given lines where the maximum may sit: kinks, corners, grid lines).
// Asserts bound >= sampled maximum everywhere and returns the largest bound - sample gap.
struct BoxTest {
  double x_lo, x_hi, y_lo, y_hi;  // where boxes start
  double size_max;                // largest box side [m]
  int boxes = 300;
  int n = 40;   // lattice intervals along x (and along y unless ny is set)
  int ny = -1;  // along y; -1: n
  std::vector<double> lines_x{}, lines_y{};
};

double check_bound(const Road& road, double t, const BoxTest& b, unsigned seed = 1) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(b.x_lo, b.x_hi), uy(b.y_lo, b.y_hi), us(0.0, b.size_max);
  double worst = 0.0;
  const int ny = b.ny < 0 ? b.n : b.ny;
  for (int k = 0; k < b.boxes; ++k) {
    const double x0 = ux(rng), y0 = uy(rng), x1 = x0 + us(rng), y1 = y0 + us(rng);
    std::vector<double> xs, ys;
    for (int i = 0; i <= b.n; ++i) xs.push_back(i == b.n ? x1 : x0 + (x1 - x0) * i / b.n);
    for (int j = 0; j <= ny; ++j) ys.push_back(j == ny ? y1 : y0 + (y1 - y0) * j / ny);
    for (double x : b.lines_x)
      if (x >= x0 && x <= x1) xs.push_back(x);
    for (double y : b.lines_y)
      if (y >= y0 && y <= y1) ys.push_back(y);
    double highest = -std::numeric_limits<double>::infinity();
    for (double x : xs)
      for (double y : ys) highest = std::max(highest, road.height(x, y, t));
    const double bound = road.max_height(x0, x1, y0, y1, t);
    EXPECT_GE(bound, highest) << "box [" << x0 << ", " << x1 << "] x [" << y0 << ", " << y1 << "]";
    worst = std::max(worst, bound - highest);
  }
  return worst;
}

// --- plank ---------------------------------------------------------------------------------

PlankSpec plank(double h, double length, double ramp, double x, double angle = 0.0) {
  PlankSpec s;
  s.height_m = h;
  s.length_m = length;
  s.ramp_m = ramp;
  s.x_m = x;
  s.angle_rad = angle;
  return s;
}

TEST(PlankRoad, RampsAndPlateauAtHandComputedPoints) {
  // 20 mm high, 0.3 m plateau, 50 mm ramps, leading foot at x = 1: plateau [1.05, 1.35]
  const PlankRoad road(plank(0.02, 0.3, 0.05, 1.0));
  // 1e-15: the cleat inside works with u = x - centre, centre = 1 + 0.2, a few ulps off
  const double tol = 1e-15;
  EXPECT_NEAR(road.height(0.99, 0.0, 0.0), 0.0, tol);
  EXPECT_NEAR(road.height(1.025, 3.0, 0.0), 0.01, tol);  // mid-ramp: H u / r
  EXPECT_NEAR(road.height(1.04, 0.0, 0.0), 0.016, tol);
  EXPECT_NEAR(road.height(1.05, 0.0, 0.0), 0.02, tol);
  EXPECT_NEAR(road.height(1.2, -7.0, 0.0), 0.02, tol);
  EXPECT_NEAR(road.height(1.35, 0.0, 0.0), 0.02, tol);
  EXPECT_NEAR(road.height(1.375, 0.0, 0.0), 0.01, tol);  // trailing ramp
  EXPECT_EQ(road.height(1.41, 0.0, 0.0), 0.0);
  // the ramp normal leans back on the way up and forward on the way down: slope H / r = 0.4
  expect_normal(road.sample(1.02, 0.0, 0.0).normal, Eigen::Vector3d(-0.4, 0.0, 1.0).normalized(), 1e-15);
  expect_normal(road.sample(1.38, 0.0, 0.0).normal, Eigen::Vector3d(0.4, 0.0, 1.0).normalized(), 1e-15);
  EXPECT_EQ(road.sample(1.2, 0.0, 0.0).normal, Eigen::Vector3d::UnitZ());
  // it is the cleat plank_as_cleat describes
  const CleatSpec c = plank_as_cleat(road.spec());
  EXPECT_EQ(c.cleat.profile, CleatProfile::kTrapezoid);
  EXPECT_DOUBLE_EQ(c.cleat.width, 0.4);
  EXPECT_DOUBLE_EQ(c.cleat.edge, 0.05);
  EXPECT_DOUBLE_EQ(c.x_m, 1.2);
}

TEST(PlankRoad, SquareEndsAndAnAngle) {
  // no ramps: square ends that belong to the plank (0.25 and 0.5 are exact in binary)
  const PlankRoad square(plank(0.01, 0.25, 0.0, 0.5));
  EXPECT_EQ(square.height(0.5, 0.0, 0.0), 0.01);
  EXPECT_EQ(square.height(0.75, 0.0, 0.0), 0.01);
  EXPECT_EQ(square.height(std::nextafter(0.5, 0.0), 0.0, 0.0), 0.0);
  EXPECT_EQ(square.height(0.76, 0.0, 0.0), 0.0);
  // at 90 deg the plank runs along x and its cross direction is +y, starting at y = 0
  const PlankRoad along(plank(0.02, 0.3, 0.05, 0.0, 90 * kDeg));
  for (double x : {-3.0, 0.0, 4.5}) {
    EXPECT_NEAR(along.height(x, 0.025, 0.0), 0.01, 1e-15);
    EXPECT_NEAR(along.height(x, 0.2, 0.0), 0.02, 1e-15);
    EXPECT_NEAR(along.height(x, -0.01, 0.0), 0.0, 1e-15);
  }
}

TEST(PlankRoad, NormalsMatchCentralDifferences) {
  // the surface is piecewise linear, so central differences inside a ramp are exact up to
  // rounding: eps H / h ~ 4e-13 with h = 1e-5
  const PlankRoad road(plank(0.02, 0.3, 0.05, 1.0, 30 * kDeg));
  const Eigen::Vector2d c(std::cos(30 * kDeg), std::sin(30 * kDeg));
  for (double u : {0.01, 0.03, 0.2, 0.37, 0.39}) {
    const Eigen::Vector2d p = Eigen::Vector2d(1.0, 0.0) + u * c + 0.3 * Eigen::Vector2d(-c.y(), c.x());
    expect_normal(road.sample(p.x(), p.y(), 0.0).normal, fd_normal(road, p.x(), p.y(), 0.0, 1e-5), 1e-10);
  }
}

TEST(PlankRoad, MaxHeightIsExactAndABound) {
  const PlankRoad road(plank(0.02, 0.3, 0.05, 1.0));
  EXPECT_NEAR(road.max_height(0.0, 2.0, -1.0, 1.0, 0.0), 0.02, 1e-15);
  // only the leading ramp up to x = 1.02: H 0.02 / 0.05
  EXPECT_NEAR(road.max_height(0.9, 1.02, -1.0, 1.0, 0.0), 0.008, 1e-15);
  EXPECT_LE(road.max_height(0.0, 0.99, -1.0, 1.0, 0.0), 4 * kEps * 0.02);  // 0 plus the guard
  // random boxes at 30 deg; the bound is exact at a box point nearest the plateau, which the
  // lattice misses by at most one spacing on a ramp of slope 0.4: gap <= 0.4 * 0.05 / 40
  const PlankRoad turned(plank(0.02, 0.3, 0.05, 1.0, 30 * kDeg));
  const double gap = check_bound(turned, 0.0, BoxTest{0.7, 1.6, -0.3, 0.3, 0.05});
  EXPECT_LE(gap, 0.4 * 0.05 * std::sqrt(2.0) / 40) << gap;
}

TEST(PlankRoad, RejectsBrokenSpecs) {
  EXPECT_EQ(expect_error([] { PlankRoad r(plank(0.0, 0.3, 0.05, 0.0)); }).key_path(), "plank.height");
  EXPECT_EQ(expect_error([] { PlankRoad r(plank(0.02, -0.3, 0.05, 0.0)); }).key_path(), "plank.length");
  EXPECT_EQ(expect_error([] { PlankRoad r(plank(0.02, 0.3, -0.05, 0.0)); }).key_path(), "plank.ramp");
}

// --- pot-hole ------------------------------------------------------------------------------

PotholeSpec pothole(double depth, double length, double width, double x, double y, double chamfer) {
  PotholeSpec s;
  s.depth_m = depth;
  s.length_m = length;
  s.width_m = width;
  s.x_m = x;
  s.y_m = y;
  s.chamfer_m = chamfer;
  return s;
}

TEST(PotholeRoad, WallsAndFloorAtHandComputedPoints) {
  // binary-exact sizes, so every value below is exact: a = 0.25, b = 0.125, c = D = 0.0625 (45 deg)
  const PotholeRoad road(pothole(0.0625, 0.5, 0.25, 2.0, 0.5, 0.0625));
  EXPECT_EQ(road.height(2.0, 0.5, 0.0), -0.0625);      // floor
  EXPECT_EQ(road.height(2.15, 0.55, 0.0), -0.0625);    // floor up to d = c
  EXPECT_EQ(road.height(2.21875, 0.5, 0.0), -0.03125);  // far x wall, d = 1/32
  EXPECT_EQ(road.height(1.78125, 0.5, 0.0), -0.03125);  // near x wall
  EXPECT_EQ(road.height(2.0, 0.40625, 0.0), -0.03125);  // right y wall, d = 1/32
  EXPECT_EQ(road.height(2.25, 0.5, 0.0), 0.0);          // the rim belongs to the road
  EXPECT_EQ(road.height(2.3, 0.5, 0.0), 0.0);
  EXPECT_EQ(road.height(2.0, 0.7, 0.0), 0.0);
  const double r = std::sqrt(0.5);
  // the far wall rises in +x and faces back, the near one faces forward; the right one (-y)
  // faces left (+y)
  expect_normal(road.sample(2.21875, 0.5, 0.0).normal, {-r, 0.0, r}, 1e-15);
  expect_normal(road.sample(1.78125, 0.5, 0.0).normal, {r, 0.0, r}, 1e-15);
  expect_normal(road.sample(2.0, 0.40625, 0.0).normal, {0.0, r, r}, 1e-15);
  EXPECT_EQ(road.sample(2.0, 0.5, 0.0).normal, Eigen::Vector3d::UnitZ());
  // where an x wall meets a y wall (da = db) is a kink
  EXPECT_EQ(road.sample(2.21875, 0.59375, 0.0).normal, Eigen::Vector3d::UnitZ());
  // no chamfer: vertical walls, the rim on the road
  const PotholeRoad sharp(pothole(0.05, 0.5, 0.25, 0.0, 0.0, 0.0));
  EXPECT_EQ(sharp.height(0.0, 0.0, 0.0), -0.05);
  EXPECT_EQ(sharp.height(std::nextafter(0.25, 0.0), 0.0, 0.0), -0.05);
  EXPECT_EQ(sharp.height(0.25, 0.0, 0.0), 0.0);
}

TEST(PotholeRoad, NormalsMatchCentralDifferences) {
  // planar walls: central differences are exact up to rounding, eps D / h ~ 1e-12 (h = 1e-5)
  const PotholeRoad road(pothole(0.04, 0.6, 0.4, 1.0, 0.2, 0.08));
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{
           {1.28, 0.21}, {0.73, 0.18}, {1.05, 0.37}, {0.95, 0.03}, {1.1, 0.25}, {1.25, 0.38}})
    expect_normal(road.sample(x, y, 0.0).normal, fd_normal(road, x, y, 0.0, 1e-5), 1e-10);
}

TEST(PotholeRoad, MaxHeightIsExact) {
  const PotholeRoad road(pothole(0.0625, 0.5, 0.25, 2.0, 0.5, 0.0625));
  EXPECT_EQ(road.max_height(1.9, 2.1, 0.45, 0.55, 0.0), -0.0625);  // on the floor
  EXPECT_EQ(road.max_height(1.9, 2.21875, 0.45, 0.55, 0.0), -0.03125);
  EXPECT_EQ(road.max_height(1.9, 2.3, 0.45, 0.55, 0.0), 0.0);  // reaches the road
  // the maximum is at a box corner, which the lattice includes: bound and samples agree exactly
  const double gap = check_bound(road, 0.0, BoxTest{1.6, 2.4, 0.3, 0.7, 0.2});
  EXPECT_EQ(gap, 0.0);
}

TEST(PotholeRoad, RejectsBrokenSpecs) {
  const InputError e = expect_error([] { PotholeRoad r(pothole(0.05, 0.5, 0.2, 0.0, 0.0, 0.11)); });
  EXPECT_EQ(e.key_path(), "pothole.chamfer");
  EXPECT_TRUE(contains(e.what(), "a chamfer in [0, 0.1] m")) << e.what();
  EXPECT_EQ(expect_error([] { PotholeRoad r(pothole(-0.05, 0.5, 0.2, 0.0, 0.0, 0.0)); }).key_path(), "pothole.depth");
  EXPECT_EQ(expect_error([] { PotholeRoad r(pothole(0.05, 0.5, 0.0, 0.0, 0.0, 0.0)); }).key_path(), "pothole.width");
}

// --- sine ----------------------------------------------------------------------------------

SineSpec sine(double a, double lambda, double x0, std::optional<double> waves = std::nullopt,
              std::optional<double> lambda_y = std::nullopt, double y0 = 0.0) {
  SineSpec s;
  s.amplitude_m = a;
  s.wavelength_m = lambda;
  s.x_m = x0;
  s.waves = waves;
  s.wavelength_y_m = lambda_y;
  s.y_m = y0;
  return s;
}

TEST(SineRoad, WaveTrainAtHandComputedPoints) {
  // 10 mm, 0.5 m waves from x = 1, two waves: the train ends at x = 2
  const SineRoad road(sine(0.01, 0.5, 1.0, 2.0));
  // 1e-17: cos(pi/2) and sin(pi) are 6e-17 and 1.2e-16, times A
  const double tol = 1e-17;
  EXPECT_EQ(road.height(0.9, 0.0, 0.0), 0.0);
  EXPECT_EQ(road.height(1.0, 0.0, 0.0), 0.0);
  EXPECT_NEAR(road.height(1.125, 5.0, 0.0), 0.01, tol);  // crest a quarter wave on
  EXPECT_NEAR(road.height(1.25, 0.0, 0.0), 0.0, tol);
  EXPECT_NEAR(road.height(1.375, 0.0, 0.0), -0.01, tol);  // trough
  EXPECT_NEAR(road.height(1.05, 0.0, 0.0), 0.01 * std::sin(0.2 * kPi), 1e-17);
  EXPECT_NEAR(road.height(1.875, 0.0, 0.0), -0.01, tol);
  EXPECT_EQ(road.height(2.0, 0.0, 0.0), 0.0);  // the end, exactly (f = 2 reduces to 0)
  EXPECT_EQ(road.height(2.1, 0.0, 0.0), 0.0);
  // the slope at the start: A k = 0.01 * 4 pi, but the start itself is a kink
  expect_normal(road.sample(1.0 + 1e-12, 0.0, 0.0).normal, Eigen::Vector3d(-0.04 * kPi, 0.0, 1.0).normalized(), 1e-12);
  EXPECT_EQ(road.sample(1.0, 0.0, 0.0).normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(road.sample(2.0, 0.0, 0.0).normal, Eigen::Vector3d::UnitZ());
  expect_normal(road.sample(1.125, 0.0, 0.0).normal, Eigen::Vector3d::UnitZ(), 1e-15);  // level at the crest
  // an endless train goes on
  const SineRoad endless(sine(0.01, 0.5, 1.0));
  EXPECT_NEAR(endless.height(1000.125, 0.0, 0.0), 0.01, 1e-15);
}

TEST(SineRoad, VariesAcrossYWithASecondWavelength) {
  // lambda_y = 2 m, crest line at y = 0.25
  const SineRoad road(sine(0.01, 0.5, 1.0, std::nullopt, 2.0, 0.25));
  EXPECT_NEAR(road.height(1.125, 0.25, 0.0), 0.01, 1e-17);
  EXPECT_NEAR(road.height(1.125, 0.75, 0.0), 0.0, 1e-17);  // cos(pi/2)
  EXPECT_NEAR(road.height(1.125, 1.25, 0.0), -0.01, 1e-17);
  EXPECT_NEAR(road.height(1.375, 1.25, 0.0), 0.01, 1e-17);
  EXPECT_NEAR(road.height(1.05, 0.5, 0.0), 0.01 * std::sin(0.2 * kPi) * std::cos(0.25 * kPi), 1e-17);
}

TEST(SineRoad, NormalsMatchCentralDifferences) {
  // central differences err by h^2/6 |z'''| <= h^2/6 A (k^2 + k_y^2)^(3/2) ~ 1e-10 with h = 1e-5,
  // k = 4 pi, k_y = 2 pi / 0.7; rounding adds eps A / h ~ 2e-13
  const SineRoad road(sine(0.01, 0.5, 1.0, 3.0, 0.7, 0.1));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(1.001, 2.499), uy(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double x = ux(rng), y = uy(rng);
    expect_normal(road.sample(x, y, 0.0).normal, fd_normal(road, x, y, 0.0, 1e-5), 1e-9);
  }
}

TEST(SineRoad, TangentPlaneConvergesToTheSurface) {
  // the three-point plane of spacing s on a smooth surface: its height (the mean of three
  // heights on a circle of radius s) errs by s^2/4 (z_xx + z_yy), its slope by
  // s/4 (z_xx - z_yy, -2 z_xy) (the triangle is not point-symmetric), so halving s halves the
  // normal error and quarters the height error; the next terms are smaller by ~ k s <= 5 %
  const SineRoad road(sine(0.01, 0.5, 0.0, std::nullopt, 0.8));
  const double x = 0.21, y = 0.13;
  const RoadSample exact = road.sample(x, y, 0.0);
  std::vector<double> dn, dh;
  for (double s : {4e-3, 2e-3, 1e-3, 5e-4, 2.5e-4}) {
    const RoadPlane p = tangent_plane(road, x, y, 0.0, s);
    dn.push_back((p.normal - exact.normal).norm());
    dh.push_back(std::abs(p.height_m - exact.height_m));
  }
  for (std::size_t i = 1; i < dn.size(); ++i) {
    EXPECT_NEAR(dn[i - 1] / dn[i], 2.0, 0.1) << i;  // first order
    EXPECT_NEAR(dh[i - 1] / dh[i], 4.0, 0.2) << i;  // second order
  }
  // and the leading term's bound: |z_xx|, |z_yy|, |z_xy| <= A k^2, A k_y^2, A k k_y
  const double k = 2 * kPi / 0.5, ky = 2 * kPi / 0.8;
  EXPECT_LT(dn.back(), 2.5e-4 / 4 * 0.01 * (k + ky) * (k + ky));
}

TEST(SineRoad, MaxHeightIsExactAndABound) {
  const SineRoad road(sine(0.01, 0.5, 1.0, 2.0, 0.7, 0.1));
  const double guard = 8 * kEps * 0.01;
  // a box over a crest line: A; between crests: the edge values
  EXPECT_NEAR(road.max_height(1.1, 1.15, 0.05, 0.15, 0.0), 0.01, guard);
  EXPECT_NEAR(road.max_height(1.3, 1.35, 0.1, 0.1, 0.0), 0.01 * std::sin(2 * kPi * 0.6), 2 * guard);
  EXPECT_NEAR(road.max_height(1.25, 1.3, 0.1, 0.1, 0.0), 0.0, 2 * guard);  // the node at x = 1.25
  // trough in x and trough in y: the product is a crest
  EXPECT_NEAR(road.max_height(1.3, 1.4, 0.4, 0.5, 0.0), 0.01, guard);
  EXPECT_NEAR(road.max_height(2.1, 3.0, -1.0, 1.0, 0.0), guard, guard);  // beyond the train: 0
  EXPECT_NEAR(road.max_height(0.0, 1.0, -1.0, 1.0, 0.0), guard, guard);
  // random boxes: the sampled maximum misses an inside crest by at most
  // A ((k dx)^2 + (k_y dy)^2) / 8 with lattice spacings dx, dy = 0.1 / 40
  const double d = 0.1 / 40, k = 4 * kPi, ky = 2 * kPi / 0.7;
  const double gap = check_bound(road, 0.0, BoxTest{0.8, 2.2, -0.5, 0.5, 0.1});
  EXPECT_LE(gap, 0.01 * (k * k + ky * ky) * d * d / 8 + 2 * guard) << gap;
}

TEST(SineRoad, RejectsBrokenSpecs) {
  const InputError e = expect_error([] { SineRoad r(sine(0.01, 0.5, 0.0, 1.3)); });
  EXPECT_EQ(e.key_path(), "sine.waves");
  EXPECT_TRUE(contains(e.what(), "a multiple of 0.5")) << e.what();
  EXPECT_NO_THROW(SineRoad(sine(0.01, 0.5, 0.0, 0.5)));  // a single bump
  EXPECT_EQ(expect_error([] { SineRoad r(sine(0.01, 0.0, 0.0)); }).key_path(), "sine.wavelength");
  EXPECT_EQ(expect_error([] { SineRoad r(sine(0.01, 0.5, 0.0, std::nullopt, -1.0)); }).key_path(),
            "sine.wavelength_y");
}

// --- step ----------------------------------------------------------------------------------

StepSpec step(double h, double x, double ramp) {
  StepSpec s;
  s.height_m = h;
  s.x_m = x;
  s.ramp_m = ramp;
  return s;
}

TEST(StepRoad, UpAndDownAtHandComputedPoints) {
  const StepRoad ramp(step(0.01, 0.5, 0.02));
  EXPECT_EQ(ramp.height(0.49, 0.0, 0.0), 0.0);
  EXPECT_EQ(ramp.height(0.5, 0.0, 0.0), 0.0);
  EXPECT_NEAR(ramp.height(0.51, 0.0, 0.0), 0.005, 1e-15);  // 1e-15: x - x_m = 0.01 is rounded
  EXPECT_NEAR(ramp.height(0.52, 0.0, 0.0), 0.01, 1e-15);
  EXPECT_EQ(ramp.height(7.0, 0.0, 0.0), 0.01);
  expect_normal(ramp.sample(0.51, 0.0, 0.0).normal, Eigen::Vector3d(-0.5, 0.0, 1.0).normalized(), 1e-15);
  expect_normal(ramp.sample(0.51, 0.0, 0.0).normal, fd_normal(ramp, 0.51, 0.0, 0.0, 1e-5), 1e-10);
  EXPECT_EQ(ramp.sample(0.6, 0.0, 0.0).normal, Eigen::Vector3d::UnitZ());
  // sharp steps: the edge belongs to the higher side
  const StepRoad up(step(0.01, 0.5, 0.0)), down(step(-0.01, 0.5, 0.0));
  EXPECT_EQ(up.height(0.5, 0.0, 0.0), 0.01);
  EXPECT_EQ(up.height(std::nextafter(0.5, 0.0), 0.0, 0.0), 0.0);
  EXPECT_EQ(down.height(0.5, 0.0, 0.0), 0.0);
  EXPECT_EQ(down.height(std::nextafter(0.5, 1.0), 0.0, 0.0), -0.01);
  // a ramp down faces forward
  const StepRoad ramp_down(step(-0.01, 0.5, 0.02));
  expect_normal(ramp_down.sample(0.51, 0.0, 0.0).normal, Eigen::Vector3d(0.5, 0.0, 1.0).normalized(), 1e-15);
}

TEST(StepRoad, MaxHeightIsExact) {
  const StepRoad up(step(0.01, 0.5, 0.02)), down(step(-0.01, 0.5, 0.0));
  EXPECT_NEAR(up.max_height(0.0, 0.51, -1.0, 1.0, 0.0), 0.005, 1e-15);
  EXPECT_EQ(up.max_height(0.0, 0.4, -1.0, 1.0, 0.0), 0.0);
  EXPECT_EQ(down.max_height(0.5, 0.6, -1.0, 1.0, 0.0), 0.0);
  EXPECT_EQ(down.max_height(0.51, 0.6, -1.0, 1.0, 0.0), -0.01);
  // monotone in x: the maximum is at a box edge, which the lattice includes
  EXPECT_EQ(check_bound(up, 0.0, BoxTest{0.4, 0.6, -1.0, 1.0, 0.05}), 0.0);
  EXPECT_EQ(check_bound(down, 0.0, BoxTest{0.4, 0.6, -1.0, 1.0, 0.05}), 0.0);
  EXPECT_EQ(expect_error([] { StepRoad r(step(0.0, 0.5, 0.0)); }).key_path(), "step.height");
}

// --- drum ----------------------------------------------------------------------------------

DrumCleat drum_cleat(double width, double height, CleatProfile profile, double edge, double angle) {
  return DrumCleat{Cleat{width, height, profile, edge}, angle};
}

// the surface point of a cleat at arc coordinate u [m] from its centre at time t, and its radius
Eigen::Vector2d drum_point(const DrumRoad& road, std::size_t k, double u, double t) {
  const double R = road.spec().radius_m;
  const Cleat& c = road.spec().cleats[k].cleat;
  // f(u) as in CleatSpec, over the arc coordinate
  const double b = 0.5 * c.width, e = c.edge, a = std::abs(u);
  double f = 0.0;
  if (a > b) f = 0.0;
  else if (a <= b - e || e == 0.0) f = c.height;
  else if (c.profile == CleatProfile::kTrapezoid) f = c.height * (b - a) / e;
  else f = c.height - e + std::sqrt(e * e - (a - (b - e)) * (a - (b - e)));
  const double phi = road.cleat_angle_rad(k, t) + u / R, r = R + f;
  return Eigen::Vector2d(road.spec().x_m - r * std::sin(phi), r * std::cos(phi) - R);
}

TEST(DrumRoad, BareDrumIsACircleMovingBackwardsOnTop) {
  // R = 1 m at x_c = 2, 10 m/s: Omega = 10 rad/s
  const DrumRoad road(1.0, 10.0, {}, 2.0);
  EXPECT_DOUBLE_EQ(road.angular_speed_radps(), 10.0);
  EXPECT_EQ(road.height(2.0, 0.0, 0.0), 0.0);
  EXPECT_NEAR(road.height(2.6, 0.0, 0.0), -0.2, 1e-15);  // sqrt(1 - 0.36) - 1
  EXPECT_NEAR(road.height(1.4, 5.0, 3.0), -0.2, 1e-15);
  EXPECT_EQ(road.height(3.0, 0.0, 0.0), -1.0);  // out of reach: the axis level
  EXPECT_EQ(road.height(-5.0, 0.0, 0.0), -1.0);
  // the normal is radial, the velocity tangential with the surface speed
  const RoadSample s = road.sample(2.6, 0.0, 0.0);
  expect_normal(s.normal, {0.6, 0.0, 0.8}, 1e-15);
  EXPECT_NEAR(s.surface_velocity_mps.x(), -8.0, 1e-13);
  EXPECT_NEAR(s.surface_velocity_mps.z(), 6.0, 1e-13);
  EXPECT_NEAR(s.surface_velocity_mps.norm(), 10.0, 1e-13);
  EXPECT_NEAR(s.surface_velocity_mps.dot(s.normal), 0.0, 1e-13);
  // at the top the surface moves at (-v_s, 0, 0)
  const RoadSample top = road.sample(2.0, 0.3, 1.7);
  EXPECT_EQ(top.surface_velocity_mps, Eigen::Vector3d(-10.0, 0.0, 0.0));
  EXPECT_EQ(top.normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(road.sample(3.5, 0.0, 0.0).surface_velocity_mps, Eigen::Vector3d::Zero());
}

TEST(DrumRoad, RectCleatAtHandComputedPoints) {
  // R = 1, a 20 mm (arc) x 10 mm bar centred on the top at t = 0: beta = 0.01 rad
  const DrumRoad road(1.0, 5.0, {drum_cleat(0.02, 0.01, CleatProfile::kRect, 0.0, 0.0)});
  EXPECT_NEAR(road.height(0.0, 0.0, 0.0), 0.01, 1e-15);
  // on its top arc of radius R + H
  EXPECT_NEAR(road.height(0.005, 0.0, 0.0), std::sqrt(1.01 * 1.01 - 0.005 * 0.005) - 1.0, 1e-15);
  expect_normal(road.sample(0.005, 0.0, 0.0).normal,
                Eigen::Vector3d(0.005, 0.0, std::sqrt(1.01 * 1.01 - 0.005 * 0.005)).normalized(), 1e-15);
  // beyond its top corner at x = 1.01 sin(0.01) the drum (the sides lean outwards, hidden)
  const double corner = 1.01 * std::sin(0.01);
  EXPECT_NEAR(road.height(corner - 1e-9, 0.0, 0.0), 1.01 * std::cos(0.01) - 1.0, 1e-10);
  EXPECT_NEAR(road.height(corner + 1e-9, 0.0, 0.0), std::sqrt(1.0 - std::pow(corner + 1e-9, 2)) - 1.0, 1e-15);
  // a bar at phi_0 = -0.1 (x > 0, coming towards the top): its side at phi = -0.09 faces the top,
  // leans back and is visible; on it z = r cos(0.09) - R with r = x / sin(0.09)
  const DrumRoad ahead(1.0, 5.0, {drum_cleat(0.02, 0.01, CleatProfile::kRect, 0.0, -0.1)});
  const double xs = 1.005 * std::sin(0.09);
  EXPECT_NEAR(ahead.height(xs, 0.0, 0.0), 1.005 * std::cos(0.09) - 1.0, 1e-14);
  expect_normal(ahead.sample(xs, 0.0, 0.0).normal, {-std::cos(0.09), 0.0, std::sin(0.09)}, 1e-15);
  // below the side's foot the drum, above its corner the bar's top arc
  EXPECT_NEAR(ahead.height(0.999 * std::sin(0.09), 0.0, 0.0), std::sqrt(1 - std::pow(0.999 * std::sin(0.09), 2)) - 1,
              1e-15);
  const double xt = 1.01 * std::sin(0.095);
  EXPECT_NEAR(ahead.height(xt, 0.0, 0.0), 1.01 * std::cos(0.095) - 1.0, 1e-14);
}

TEST(DrumRoad, FlanksAtTheirOwnSurfacePoints) {
  // trapezoid and round cleats at several angles: each surface point (x, z) on the side facing
  // the top, on the plateau, and where the far flank is still visible, must come back as
  // height(x) = z. The tolerance 1e-13 covers the Newton root (to a few ulps of phi) times
  // |dz/dphi| <= R and the rounding of the point itself.
  const DrumRoad road(1.2, 3.0,
                      {drum_cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01, -0.2),
                       drum_cleat(0.04, 0.01, CleatProfile::kRound, 0.005, 0.15),
                       drum_cleat(0.03, 0.008, CleatProfile::kTrapezoid, 0.012, 0.005)});
  const double t = 0.01;  // the cleats have moved by 0.025 rad
  for (std::size_t k = 0; k < 3; ++k) {
    const double b = 0.5 * road.spec().cleats[k].cleat.width;
    // the side facing the top: u < 0 for a cleat at phi > 0 (x < x_c), u > 0 for phi < 0
    const double toward = road.cleat_angle_rad(k, t) > 0.0 ? -1.0 : 1.0;
    for (double q : {0.99, 0.9, 0.75, 0.6, 0.3, 0.0, -0.3}) {
      const Eigen::Vector2d p = drum_point(road, k, toward * q * b, t);
      EXPECT_NEAR(road.height(p.x(), 0.0, t), p.y(), 1e-13) << "cleat " << k << " at u/b = " << toward * q;
    }
  }
}

// the top of the drum's solid on the vertical line through x, found without the library's
// piece logic: march phi from the top in steps of 1e-6 rad until X(phi) = rho(phi) sin(phi)
// reaches sigma = |x - x_c|, rho = R + max_k f_k, then bisect the last step
double drum_height_by_search(const DrumRoad& road, double x, double t) {
  const double R = road.spec().radius_m, sigma = std::abs(x - road.spec().x_m);
  const double side = x > road.spec().x_m ? -1.0 : 1.0;  // the sign of phi on this side
  auto rho = [&](double phi) {
    double f = 0.0;
    for (std::size_t k = 0; k < road.spec().cleats.size(); ++k) {
      const Cleat& c = road.spec().cleats[k].cleat;
      const double u = R * (side * phi - road.cleat_angle_rad(k, t));
      const double b = 0.5 * c.width, e = c.edge, a = std::abs(u);
      double fk = 0.0;
      if (a > b) fk = 0.0;
      else if (a <= b - e || e == 0.0 || c.profile == CleatProfile::kRect) fk = c.height;
      else if (c.profile == CleatProfile::kTrapezoid) fk = c.height * (b - a) / e;
      else fk = c.height - e + std::sqrt(std::max(0.0, e * e - (a - (b - e)) * (a - (b - e))));
      f = std::max(f, fk);
    }
    return R + f;
  };
  auto X = [&](double phi) { return rho(phi) * std::sin(phi); };
  const double step = 1e-6;
  double lo = 0.0, hi = step;
  while (X(hi) < sigma) lo = hi, hi += step;
  for (int i = 0; i < 100; ++i) {
    const double m = 0.5 * (lo + hi);
    (X(m) >= sigma ? hi : lo) = m;
  }
  // on a smooth piece the surface meets the line; at a jump of rho (a radial side) the line
  // meets the side below its corner
  return X(hi) - sigma < 1e-12 ? rho(hi) * std::cos(hi) - R : sigma * std::cos(hi) / std::sin(hi) - R;
}

TEST(DrumRoad, MatchesABruteForceSearchOfTheSolid) {
  // overlapping cleats of all profiles on both sides of the top, at several times; 1e-12 covers
  // the search's bisection (to 1e-15 rad) and a first crossing in the 1e-6 rad step it assumes
  const DrumRoad road(1.2, 2.4,
                      {drum_cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.015, -0.12),
                       drum_cleat(0.03, 0.012, CleatProfile::kRound, 0.006, -0.105),
                       drum_cleat(0.02, 0.008, CleatProfile::kRect, 0.0, 0.06),
                       drum_cleat(0.05, 0.01, CleatProfile::kTrapezoid, 0.025, 0.1)});
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> ux(-0.2, 0.2);
  int on_cleats = 0;
  for (double t : {0.0, 0.02, 0.05}) {
    for (int i = 0; i < 60; ++i) {
      const double x = ux(rng);
      const double h = road.height(x, 0.0, t), ref = drum_height_by_search(road, x, t);
      EXPECT_NEAR(h, ref, 1e-12) << "x = " << x << ", t = " << t;
      if (h > -x * x / (1.2 + std::sqrt(1.44 - x * x)) + 1e-6) ++on_cleats;
    }
  }
  EXPECT_GT(on_cleats, 40);  // most samples lie on cleats, not on the bare drum
}

TEST(DrumRoad, NormalsMatchCentralDifferences) {
  // central differences of z(x) with h = 1e-6: truncation h^2/6 |z'''| stays below 1e-8 on the
  // drum and the flanks (|z'''| <= 1/e^2 on a 5 mm rounding); rounding adds ~ 1e-15/h = 1e-9
  const DrumRoad road(1.2, 3.0,
                      {drum_cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01, -0.2),
                       drum_cleat(0.04, 0.01, CleatProfile::kRound, 0.005, 0.15)});
  const double t = 0.0;
  int checked = 0;
  for (std::size_t k = 0; k < 2; ++k) {
    const double b = 0.02, toward = road.cleat_angle_rad(k, t) > 0.0 ? -1.0 : 1.0;
    for (double q : {0.9, 0.8, 0.7, 0.62, 0.45, 0.2, -0.2}) {
      const Eigen::Vector2d p = drum_point(road, k, toward * q * b, t);
      expect_normal(road.sample(p.x(), 0.0, t).normal, fd_normal(road, p.x(), 0.0, t, 1e-6), 1e-7);
      ++checked;
    }
  }
  for (double x : {-0.7, -0.1, 0.05, 0.4, 0.9}) {
    expect_normal(road.sample(x, 0.0, t).normal, fd_normal(road, x, 0.0, t, 1e-6), 1e-7);
    ++checked;
  }
  EXPECT_EQ(checked, 19);
}

TEST(DrumRoad, SurfaceVelocityIsTheTimeDerivativeOfAMovingCleatPoint) {
  // material points of a cleat at u: their position P(t) differentiated by central differences
  // (step 1e-6 s, truncation dt^2/6 Omega^3 r ~ 1e-10, rounding 1e-16/dt ~ 1e-10)
  const DrumRoad road(1.0, 8.0,
                      {drum_cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01, -0.3),
                       drum_cleat(0.02, 0.01, CleatProfile::kRect, 0.0, 0.2)});
  const double dt = 1e-6;
  for (double t : {0.0, 0.01, 0.02, 0.035}) {
    for (std::size_t k = 0; k < 2; ++k) {
      const double toward = road.cleat_angle_rad(k, t) > 0.0 ? -1.0 : 1.0;
      for (double u : {0.0, toward * 0.004, toward * 0.013}) {
        const Eigen::Vector2d p = drum_point(road, k, u, t);
        const Eigen::Vector2d v = (drum_point(road, k, u, t + dt) - drum_point(road, k, u, t - dt)) / (2 * dt);
        const RoadSample s = road.sample(p.x(), 0.0, t);
        ASSERT_NEAR(s.height_m, p.y(), 1e-13);  // the point is the top there
        EXPECT_NEAR(s.surface_velocity_mps.x(), v.x(), 1e-8) << t << " " << k << " " << u;
        EXPECT_EQ(s.surface_velocity_mps.y(), 0.0);
        EXPECT_NEAR(s.surface_velocity_mps.z(), v.y(), 1e-8) << t << " " << k << " " << u;
      }
    }
  }
}

TEST(DrumRoad, CleatAdvancesByOmegaT) {
  // a rect bar starting at phi_0 = -0.3 on a 1.5 m drum at 6 m/s: Omega = 4 rad/s; its top centre
  // is at x = x_c - (R + H) sin(phi_0 + Omega t), and reaches the top at t = 0.075 s
  const double R = 1.5, H = 0.01;
  const DrumRoad road(R, 6.0, {drum_cleat(0.02, H, CleatProfile::kRect, 0.0, -0.3)}, 0.5);
  EXPECT_DOUBLE_EQ(road.angular_speed_radps(), 4.0);
  for (double t : {0.0, 0.02, 0.05, 0.075, 0.1, 0.14}) {
    const double phi = -0.3 + 4.0 * t;
    EXPECT_NEAR(road.cleat_angle_rad(0, t), phi, 1e-15);
    const double x = 0.5 - (R + H) * std::sin(phi);
    EXPECT_NEAR(road.height(x, 0.0, t), (R + H) * std::cos(phi) - R, 1e-14) << t;
  }
  EXPECT_NEAR(road.height(0.5, 0.0, 0.075), H, 1e-14);
  // a negative speed turns it the other way
  const DrumRoad back(R, -6.0, {drum_cleat(0.02, H, CleatProfile::kRect, 0.0, 0.3)}, 0.5);
  EXPECT_NEAR(back.height(0.5, 0.0, 0.075), H, 1e-14);
  EXPECT_EQ(back.sample(0.5, 0.0, 0.0).surface_velocity_mps.x(), 6.0);
}

TEST(DrumRoad, MaxHeightBoundsAndStaysClose) {
  const double R = 1.2;
  const DrumRoad road(R, 3.0,
                      {drum_cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01, -0.2),
                       drum_cleat(0.04, 0.01, CleatProfile::kRound, 0.005, 0.15),
                       drum_cleat(0.02, 0.012, CleatProfile::kRect, 0.0, 0.05)});
  // the bare drum is exact (up to the 1e-12 guard)
  const DrumRoad bare(R, 3.0);
  EXPECT_NEAR(bare.max_height(0.3, 0.5, 0.0, 1.0, 0.0), std::sqrt(R * R - 0.09) - R, 2e-12);
  EXPECT_NEAR(bare.max_height(-0.1, 0.5, 0.0, 1.0, 0.0), 0.0, 2e-12);
  EXPECT_EQ(bare.max_height(1.3, 2.0, 0.0, 1.0, 0.0), -R);
  for (double t : {0.0, 0.03}) {
    // lattice lines: the drum top and every cleat corner (where the heightfield peaks locally)
    BoxTest b{-0.35, 0.3, 0.0, 0.0, 0.06};
    b.boxes = 400;
    b.n = 400;
    b.ny = 1;
    b.lines_x.push_back(0.0);
    for (std::size_t k = 0; k < road.spec().cleats.size(); ++k) {
      const Cleat& c = road.spec().cleats[k].cleat;
      const double e = c.profile == CleatProfile::kRect ? 0.0 : c.edge;
      for (double u : {-0.5 * c.width, -0.5 * c.width + e, 0.5 * c.width - e, 0.5 * c.width})
        b.lines_x.push_back(drum_point(road, k, u, t).x());
    }
    // a flank piece spans delta = (height or rounding radius)/16 in radius (here at most
    // 0.01/16 on the trapezoid), and its bound overshoots by about delta/cos(phi) (1.1 times that
    // observed): the stated margin is 2 delta/cos(phi) with |phi| <= 0.35 rad; the lattice
    // misses a smooth maximum by |z''| (0.06/400)^2/2 ~ 1e-8
    const double delta = 0.01 / DrumRoad::kDrumFlankPieces;
    const double gap = check_bound(road, t, b, 7);
    EXPECT_LE(gap, 2 * delta / std::cos(0.35)) << gap;
    EXPECT_GT(gap, 0.5 * delta) << "the lattice should come close to a flank piece's bound";
  }
}

TEST(DrumRoad, RejectsBrokenSpecs) {
  EXPECT_EQ(expect_error([] { DrumRoad r(0.0, 1.0); }).key_path(), "drum.radius");
  InputError e = expect_error([] { DrumRoad r(1.0, 1.0, {drum_cleat(1.5, 0.01, CleatProfile::kRect, 0.0, 0.0)}); });
  EXPECT_EQ(e.key_path(), "drum.cleats[0].width");
  e = expect_error([] {
    DrumRoad r(1.0, 1.0, {drum_cleat(0.02, 0.01, CleatProfile::kRect, 0.0, 0.0),
                          drum_cleat(0.02, 0.01, CleatProfile::kTrapezoid, 0.02, 0.0)});
  });
  EXPECT_EQ(e.key_path(), "drum.cleats[1].edge");
}

// --- four-post plate -----------------------------------------------------------------------

TEST(FourPostRoad, SinePlateHeightAndVerticalVelocity) {
  FourPostSpec s;
  s.offset_m = 0.01;
  s.amplitude_m = 0.005;
  s.frequency_hz = 2.0;
  const FourPostRoad road(s);
  EXPECT_NEAR(road.height(3.0, -1.0, 0.125), 0.015, 1e-17);  // sin(pi/2)
  EXPECT_NEAR(road.height(0.0, 0.0, 0.375), 0.005, 1e-17);
  const RoadSample at0 = road.sample(1.0, 2.0, 0.0);
  EXPECT_EQ(at0.height_m, 0.01);
  EXPECT_EQ(at0.normal, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(at0.surface_velocity_mps.z(), 2 * kPi * 2.0 * 0.005, 1e-15);
  EXPECT_EQ(at0.surface_velocity_mps.x(), 0.0);
  // the velocity is dz/dt: central differences err by dt^2/6 (2 pi f)^3 A ~ 2e-11 (dt = 1e-5)
  for (double t : {0.03, 0.2, 0.41, 0.77}) {
    const double dt = 1e-5;
    EXPECT_NEAR(road.plate_velocity(t), (road.plate_height(t + dt) - road.plate_height(t - dt)) / (2 * dt), 1e-9);
    EXPECT_EQ(road.max_height(-1.0, 1.0, -1.0, 1.0, t), road.plate_height(t));
  }
}

TEST(FourPostRoad, TablePlateIsPiecewiseLinear) {
  FourPostSpec s;
  s.motion = PlateMotion::kTable;
  s.time_s = {0.0, 0.1, 0.3};
  s.height_m = {0.0, 0.01, -0.01};
  const FourPostRoad road(s);
  EXPECT_NEAR(road.plate_height(0.05), 0.005, 1e-17);
  EXPECT_NEAR(road.plate_velocity(0.05), 0.1, 1e-15);
  EXPECT_EQ(road.plate_height(0.1), 0.01);
  EXPECT_NEAR(road.plate_velocity(0.1), -0.1, 1e-15);  // the later segment at a knot
  EXPECT_NEAR(road.plate_height(0.2), 0.0, 1e-17);
  EXPECT_EQ(road.plate_height(-1.0), 0.0);  // held before and after
  EXPECT_EQ(road.plate_velocity(-1.0), 0.0);
  EXPECT_EQ(road.plate_height(5.0), -0.01);
  EXPECT_EQ(road.plate_velocity(0.3), 0.0);
  EXPECT_NEAR(road.sample(0.0, 0.0, 0.2).surface_velocity_mps.z(), -0.1, 1e-15);
  s.time_s = {0.0, 0.1, 0.1};
  const InputError e = expect_error([&] { FourPostRoad r(s); });
  EXPECT_EQ(e.key_path(), "four_post.table[2]");
  EXPECT_TRUE(contains(e.what(), "a time greater than the previous row's (0.1 s)")) << e.what();
}

// --- grid ----------------------------------------------------------------------------------

// a non-uniform grid holding z = f(x, y) at its nodes
RoadGrid grid_of(const std::vector<double>& xs, const std::vector<double>& ys,
                 const std::function<double(double, double)>& f) {
  RoadGrid g;
  g.x_m = xs;
  g.y_m = ys;
  for (double x : xs)
    for (double y : ys) g.z_m.push_back(f(x, y));
  return g;
}

TEST(GridRoad, IsExactOnAPlane) {
  // bilinear interpolation reproduces z = a x + b y + c exactly (to rounding: 1e-15 at |z| ~ 0.1)
  const double a = 0.03, b = -0.02, c = 0.004;
  const GridRoad road(grid_of({-1.0, -0.3, 0.0, 0.45, 1.0, 2.5}, {-0.5, -0.1, 0.2, 0.6},
                              [&](double x, double y) { return a * x + b * y + c; }));
  const Eigen::Vector3d n = Eigen::Vector3d(-a, -b, 1.0).normalized();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-1.0, 2.5), uy(-0.5, 0.6);
  for (int i = 0; i < 500; ++i) {
    const double x = ux(rng), y = uy(rng);
    const RoadSample s = road.sample(x, y, 0.0);
    EXPECT_NEAR(s.height_m, a * x + b * y + c, 1e-15);
    expect_normal(s.normal, n, 1e-15);
  }
  // on grid lines and nodes too
  EXPECT_NEAR(road.height(0.45, 0.2, 0.0), a * 0.45 + b * 0.2 + c, 1e-16);
  expect_normal(road.sample(0.45, -0.3, 0.0).normal, n, 1e-15);
  expect_normal(road.sample(2.5, 0.6, 0.0).normal, n, 1e-15);
  // outside, flat at the edge: beyond x_max the x slope is gone, the y slope stays
  EXPECT_NEAR(road.height(4.0, 0.1, 0.0), a * 2.5 + b * 0.1 + c, 1e-15);
  expect_normal(road.sample(4.0, 0.1, 0.0).normal, Eigen::Vector3d(0.0, -b, 1.0).normalized(), 1e-15);
  EXPECT_NEAR(road.height(-3.0, -2.0, 0.0), a * -1.0 + b * -0.5 + c, 1e-15);
  EXPECT_EQ(road.sample(-3.0, -2.0, 0.0).normal, Eigen::Vector3d::UnitZ());
}

TEST(GridRoad, BilinearCellAtHandComputedPoints) {
  // one cell [0, 1] x [0, 2] with z = 0, 1 (x = 1), 2 (y = 2), 4 (both)
  RoadGrid g;
  g.x_m = {0.0, 1.0};
  g.y_m = {0.0, 2.0};
  g.z_m = {0.0, 2.0, 1.0, 4.0};  // row x = 0: (0, 2); row x = 1: (1, 4)
  const GridRoad road(g, GridOutside::kZero);
  EXPECT_EQ(road.height(0.5, 1.0, 0.0), 1.75);  // the mean of the four
  EXPECT_EQ(road.height(0.25, 0.5, 0.0), 0.75 * 0.75 * 0 + 0.25 * 0.75 * 1 + 0.75 * 0.25 * 2 + 0.25 * 0.25 * 4);
  // gradient: z_x = (1 - r)(1 - 0) + r (4 - 2) = 1.5, z_y = ((1 - s)(2 - 0) + s (4 - 1)) / 2 = 1.25
  expect_normal(road.sample(0.5, 1.0, 0.0).normal, Eigen::Vector3d(-1.5, -1.25, 1.0).normalized(), 1e-15);
  // outside: the road plane
  EXPECT_EQ(road.height(1.5, 1.0, 0.0), 0.0);
  EXPECT_EQ(road.max_height(1.5, 2.0, 0.0, 1.0, 0.0), 0.0);
  // the corner (1, 1): z = (1 + 4)/2, plus the rounding guard 8 eps 4
  EXPECT_NEAR(road.max_height(0.5, 2.0, 0.0, 1.0, 0.0), 2.5, 1e-14);
}

TEST(GridRoad, NormalsMatchCentralDifferences) {
  // inside a cell z is linear along x and along y, so axis-parallel central differences are
  // exact up to rounding (eps |z| / h ~ 1e-12 with h = 1e-6), when they stay in the cell
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uz(-0.01, 0.01);
  const std::vector<double> xs{0.0, 0.1, 0.25, 0.3, 0.5}, ys{-0.2, 0.0, 0.1, 0.3};
  const GridRoad road(grid_of(xs, ys, [&](double, double) { return uz(rng); }));
  for (std::size_t i = 0; i + 1 < xs.size(); ++i)
    for (std::size_t j = 0; j + 1 < ys.size(); ++j)
      for (double q : {0.2, 0.5, 0.77}) {
        const double x = xs[i] + q * (xs[i + 1] - xs[i]), y = ys[j] + (1 - q) * (ys[j + 1] - ys[j]);
        expect_normal(road.sample(x, y, 0.0).normal, fd_normal(road, x, y, 0.0, 1e-6), 1e-9);
      }
}

TEST(GridRoad, MaxHeightIsExactOverRandomBoxes) {
  // a 37 x 53 grid of random heights; the lattice of each box includes every grid line in it, so
  // it holds the nodes inside, the edge crossings and the corners: sampling finds the exact
  // maximum, and the bound exceeds it by no more than its rounding guard 8 eps max|z|
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> uz(-0.02, 0.03), ustep(0.005, 0.02);
  std::vector<double> xs{0.0}, ys{-0.3};
  while (xs.size() < 37) xs.push_back(xs.back() + ustep(rng));
  while (ys.size() < 53) ys.push_back(ys.back() + ustep(rng));
  for (GridOutside outside : {GridOutside::kEdge, GridOutside::kZero}) {
    const GridRoad road(grid_of(xs, ys, [&](double, double) { return uz(rng); }), outside);
    BoxTest b{xs.front() - 0.05, xs.back(), ys.front() - 0.05, ys.back(), 0.15};
    b.boxes = 500;
    b.n = 8;
    b.lines_x = xs;
    b.lines_y = ys;
    const double gap = check_bound(road, 0.0, b, outside == GridOutside::kEdge ? 17 : 19);
    EXPECT_LE(gap, 8 * kEps * 0.03 + 1e-18) << gap;
  }
}

TEST(GridRoad, ReadsTheCsvFormat) {
  const std::string text =
      "# a measured patch\n"
      "x\\y [m], -0.1, 0, 0.1\n"
      "0.0, 0.001, 0.002, 0.003\n"
      "\n"
      "0.5 , 0.004,0.005, 0.006\r\n"
      "1.0, 0, 0, 0\n";
  const RoadGrid g = parse_road_grid_csv(text, "patch.csv");
  EXPECT_EQ(g.x_m, (std::vector<double>{0.0, 0.5, 1.0}));
  EXPECT_EQ(g.y_m, (std::vector<double>{-0.1, 0.0, 0.1}));
  EXPECT_EQ(g.z_m, (std::vector<double>{0.001, 0.002, 0.003, 0.004, 0.005, 0.006, 0, 0, 0}));
  const GridRoad road(g);
  EXPECT_NEAR(road.height(0.25, 0.05, 0.0), 0.004, 1e-17);  // the mean of a cell's corners
}

struct BadCsv {
  const char* text;
  int line;
  int column;
  const char* key;
  const char* message_part;
};

void PrintTo(const BadCsv& c, std::ostream* os) { *os << "'" << c.text << "'"; }

class MalformedGridCsv : public ::testing::TestWithParam<BadCsv> {};

TEST_P(MalformedGridCsv, NamesTheLineAndTheCell) {
  const BadCsv& c = GetParam();
  const InputError e = expect_error([&] { parse_road_grid_csv(c.text, "g.csv"); });
  EXPECT_EQ(e.where().file, "g.csv");
  EXPECT_EQ(e.where().line, c.line) << e.what();
  EXPECT_EQ(e.where().column, c.column) << e.what();
  EXPECT_EQ(e.key_path(), c.key) << e.what();
  EXPECT_TRUE(contains(e.what(), c.message_part)) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Files, MalformedGridCsv,
    ::testing::Values(
        BadCsv{"x\\y, 0, 1\n0, 1, 2\n1, 3, abc\n", 3, 7, "z[1][1]", "found 'abc'"},
        BadCsv{"x\\y, 0, 1\n0, 1, 2\n1, 3\n", 3, 5, "x[1]", "expected 3 cells, as in the header"},
        BadCsv{"x\\y, 0, 1\n0, 1, 2, 5\n", 2, 10, "x[0]", "found 4 cells"},
        BadCsv{"x\\y, 0, 1\n0, 1, 2\n# note\n0, 3, 4\n", 4, 1, "x[1]", "an x greater than the previous row's (0.0)"},
        BadCsv{"x\\y, 0, 0\n0, 1, 2\n1, 3, 4\n", 1, 9, "y[1]", "a y greater than the one before"},
        BadCsv{"x\\y, 0\n0, 1\n1, 3\n", 1, 1, "y", "at least two y values"},
        BadCsv{"x\\y, 0, 1\n0, 1,\n1, 3, 4\n", 2, 6, "z[0][1]", "found nothing"},
        BadCsv{"x\\y, 0, 1\n0, 1, inf\n", 2, 7, "z[0][1]", "a finite plain number"},
        BadCsv{"x\\y, 0, 1\n0, 1, 2\n", 1, 1, "x", "at least two rows"},
        BadCsv{"# nothing\n\n", 1, 1, "y", "an empty file"}));

// --- road files ----------------------------------------------------------------------------

// a folder of its own under the build tree for the files these tests write
std::string scratch_dir() {
  const std::filesystem::path d = std::filesystem::path(FTIRE_BINARY_DIR) / "tests" / "roads_more_scratch";
  std::filesystem::create_directories(d);
  return d.string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

TEST(RoadFileTypes, ReadsEveryTypeWithUnits) {
  auto read = [](const std::string& text) { return read_road_string(text, "road.yaml"); };
  const PlankSpec p = std::get<PlankSpec>(read("type: plank\nheight: 20 mm\nlength: 0.3\nramp: 5 cm\nx: 1 m\nangle: 10 deg\n"));
  EXPECT_DOUBLE_EQ(p.height_m, 0.02);
  EXPECT_DOUBLE_EQ(p.ramp_m, 0.05);
  EXPECT_DOUBLE_EQ(p.angle_rad, 10 * kDeg);
  const PotholeSpec h = std::get<PotholeSpec>(
      read("type: pothole\ndepth: 50 mm\nlength: 0.6 m\nwidth: 400 mm\nx: 2\ny: -0.1\nchamfer: 2 cm\n"));
  EXPECT_DOUBLE_EQ(h.depth_m, 0.05);
  EXPECT_DOUBLE_EQ(h.width_m, 0.4);
  EXPECT_DOUBLE_EQ(h.chamfer_m, 0.02);
  EXPECT_EQ(h.y_m, -0.1);
  const SineSpec s = std::get<SineSpec>(
      read("type: sine\namplitude: 10 mm\nwavelength: 0.5 m\nwaves: 3\nwavelength_y: 80 cm\nfriction_scale: 0.8\n"));
  EXPECT_DOUBLE_EQ(s.amplitude_m, 0.01);
  EXPECT_EQ(s.waves, 3.0);
  EXPECT_DOUBLE_EQ(*s.wavelength_y_m, 0.8);
  EXPECT_EQ(s.friction_scale, 0.8);
  const StepSpec st = std::get<StepSpec>(read("type: step\nheight: -15 mm\nx: 0.5 m\nramp: 1 cm\n"));
  EXPECT_DOUBLE_EQ(st.height_m, -0.015);
  const DrumSpec d = std::get<DrumSpec>(read(
      "type: drum\nradius: 1.25 m\nsurface_speed: 36 km/h\ncleats:\n"
      "  - {width: 20 mm, height: 10 mm}\n"
      "  - width: 40 mm\n    height: 8 mm\n    profile: round\n    edge: 4 mm\n    angle: -30 deg\n"));
  EXPECT_DOUBLE_EQ(d.radius_m, 1.25);
  EXPECT_DOUBLE_EQ(d.surface_speed_mps, 10.0);
  ASSERT_EQ(d.cleats.size(), 2u);
  EXPECT_EQ(d.cleats[0].cleat.profile, CleatProfile::kRect);
  EXPECT_DOUBLE_EQ(d.cleats[1].cleat.edge, 0.004);
  EXPECT_DOUBLE_EQ(d.cleats[1].angle_rad, -30 * kDeg);
  const FourPostSpec f = std::get<FourPostSpec>(read("type: four_post\namplitude: 5 mm\nfrequency: 2 Hz\nphase: 90 deg\n"));
  EXPECT_EQ(f.motion, PlateMotion::kSine);
  EXPECT_DOUBLE_EQ(f.frequency_hz, 2.0);
  EXPECT_DOUBLE_EQ(f.phase_rad, 0.5 * kPi);
  const FourPostSpec ft = std::get<FourPostSpec>(read("type: four_post\ntable: [[0 s, 0 mm], [100 ms, 10 mm]]\n"));
  EXPECT_EQ(ft.motion, PlateMotion::kTable);
  EXPECT_EQ(ft.time_s, (std::vector<double>{0.0, 0.1}));
  EXPECT_DOUBLE_EQ(ft.height_m[1], 0.01);
}

TEST(RoadFileTypes, ReadsAGridNextToTheRoadFile) {
  const std::string dir = scratch_dir();
  write_file(dir + "/patch.csv", "x\\y, 0, 1\n0, 0, 0.01\n2, 0.02, 0.03\n");
  write_file(dir + "/patch.yaml", "type: grid\nfile: patch.csv\noutside: zero\nfriction_scale: 0.7\n");
  const RoadSpec spec = read_road_file(dir + "/patch.yaml");
  const GridSpec& g = std::get<GridSpec>(spec);
  EXPECT_TRUE(std::filesystem::equivalent(g.path, dir + "/patch.csv"));
  EXPECT_EQ(g.outside, GridOutside::kZero);
  EXPECT_EQ(g.grid.x_m, (std::vector<double>{0.0, 2.0}));
  const auto road = load_road_file(dir + "/patch.yaml");
  EXPECT_NEAR(road->height(1.0, 0.5, 0.0), 0.015, 1e-17);
  EXPECT_EQ(road->height(3.0, 0.5, 0.0), 0.0);
  EXPECT_EQ(road->sample(1.0, 0.5, 0.0).friction_scale, 0.7);
  // a broken CSV is reported at the CSV file, line and cell
  write_file(dir + "/broken.csv", "x\\y, 0, 1\n0, 0, 0.01\n2, 0.02, x\n");
  write_file(dir + "/broken.yaml", "type: grid\nfile: broken.csv\n");
  const InputError e = expect_error([&] { read_road_file(dir + "/broken.yaml"); });
  EXPECT_TRUE(contains(e.where().file, "broken.csv")) << e.what();
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key_path(), "z[1][1]");
}

TEST(RoadFileTypes, RoundTripsEveryType) {
  const std::string dir = scratch_dir();
  write_file(dir + "/round_trip.csv", "x\\y, -0.1, 0.1\n0.1, 0.001, -0.002\n0.7, 0.003, 0.004\n");
  std::vector<RoadSpec> specs;
  specs.push_back(FlatRoadSpec{0.005, 0.6});
  CleatSpec c;
  c.cleat = Cleat{0.04, 0.01, CleatProfile::kRound, 0.005};
  c.angle_rad = 0.7;
  c.x_m = 0.1;
  c.y_m = -0.3;
  c.length_m = 0.3;
  c.friction_scale = 0.9;
  specs.push_back(c);
  PlankSpec p = plank(0.02, 0.3, 0.05, 1.1, -0.2);
  p.y_m = 0.3;
  p.friction_scale = 0.5;
  specs.push_back(p);
  specs.push_back(pothole(0.05, 0.6, 0.4, 2.0, -0.1, 0.02));
  specs.push_back(sine(0.01, 0.5, 1.0, 2.5, 0.8, 0.1));
  specs.push_back(sine(0.013, 1.0 / 3.0, -1.0));
  specs.push_back(step(-0.015, 0.5, 0.01));
  DrumSpec d{1.25, -13.7, 0.2,
             {drum_cleat(0.02, 0.01, CleatProfile::kRect, 0.0, 0.1),
              drum_cleat(0.04, 0.008, CleatProfile::kTrapezoid, 0.01, -2.0 / 3.0)},
             0.95};
  specs.push_back(d);
  specs.push_back(DrumSpec{1.0, 5.0, 0.0, {}, 1.0});
  FourPostSpec f;
  f.offset_m = 0.001;
  f.amplitude_m = 0.005;
  f.frequency_hz = 7.5;
  f.phase_rad = 0.1;
  specs.push_back(f);
  FourPostSpec ft;
  ft.motion = PlateMotion::kTable;
  ft.time_s = {0.0, 0.1, 0.35};
  ft.height_m = {0.0, 0.01, -0.003};
  ft.friction_scale = 0.3;
  specs.push_back(ft);
  const RoadSpec grid = read_road_string("type: grid\nfile: round_trip.csv\noutside: zero\n", dir + "/g.yaml");
  specs.push_back(grid);
  std::vector<std::string> types;
  for (const RoadSpec& s : specs) {
    const std::string text = write_road_string(s);
    // read back from another folder: a grid's path is absolute
    const RoadSpec back = read_road_string(text, "elsewhere/road.yaml");
    EXPECT_TRUE(back == s) << text;
    EXPECT_EQ(road_type_name(back), road_type_name(s));
    types.push_back(road_type_name(s));
  }
  for (const char* t : {"flat", "cleat", "plank", "pothole", "sine", "step", "drum", "four_post", "grid"})
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
}

TEST(RoadFileTypes, MakesTheRoadsTheyDescribe) {
  auto road = [](const std::string& text) { return make_road(read_road_string(text, "road.yaml")); };
  EXPECT_NEAR(road("type: plank\nheight: 20 mm\nlength: 0.3\nramp: 0.05\nx: 1\n")->height(1.2, 0.0, 0.0), 0.02, 1e-15);
  EXPECT_EQ(road("type: pothole\ndepth: 0.05\nlength: 0.5\nwidth: 0.25\n")->height(0.0, 0.0, 0.0), -0.05);
  EXPECT_NEAR(road("type: sine\namplitude: 0.01\nwavelength: 0.5\n")->height(0.125, 0.0, 0.0), 0.01, 1e-17);
  EXPECT_EQ(road("type: step\nheight: 0.01\n")->height(0.1, 0.0, 0.0), 0.01);
  EXPECT_EQ(road("type: drum\nradius: 1\nsurface_speed: 2\n")->sample(0.0, 0.0, 0.0).surface_velocity_mps.x(), -2.0);
  EXPECT_NEAR(road("type: four_post\namplitude: 0.01\nfrequency: 1\n")->height(0.0, 0.0, 0.25), 0.01, 1e-17);
}

struct BadRoad {
  const char* text;
  int line;
  const char* key;
  const char* message_part;
};

void PrintTo(const BadRoad& c, std::ostream* os) { *os << "'" << c.text << "'"; }

class MalformedRoadFile : public ::testing::TestWithParam<BadRoad> {};

TEST_P(MalformedRoadFile, NamesTheKey) {
  const BadRoad& c = GetParam();
  const InputError e = expect_error([&] { read_road_string(c.text, "road.yaml"); });
  EXPECT_EQ(e.where().file, "road.yaml");
  EXPECT_EQ(e.where().line, c.line) << e.what();
  EXPECT_EQ(e.key_path(), c.key) << e.what();
  EXPECT_TRUE(contains(e.what(), c.message_part)) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Files, MalformedRoadFile,
    ::testing::Values(
        BadRoad{"type: plank\nheight: 20 mm\n", 1, "length", "the required key 'length'"},
        BadRoad{"type: plank\nheight: 20 mm\nlength: 0.3\nramp: -1 mm\n", 4, "ramp", "a ramp length >= 0 m"},
        BadRoad{"type: plank\nheigth: 20 mm\nlength: 0.3\n", 2, "heigth", "did you mean 'height'"},
        BadRoad{"type: pothole\ndepth: 0.05\nlength: 0.5\nwidth: 0.2\nchamfer: 0.15\n", 5, "chamfer",
                "a chamfer in [0, 0.1] m"},
        BadRoad{"type: pothole\ndepth: 5 kg\nlength: 0.5\nwidth: 0.2\n", 2, "depth", "where a length is wanted"},
        BadRoad{"type: sine\namplitude: 0.01\nwavelength: 0.5\nwaves: 1.3\n", 4, "waves", "a multiple of 0.5"},
        BadRoad{"type: sine\namplitude: 0.01\nwavelenght: 0.5\n", 3, "wavelenght", "did you mean 'wavelength'"},
        BadRoad{"type: sine\namplitude: 0.01\nwavelength: 0.5\nwaves: 2 m\n", 4, "waves", "a plain number"},
        BadRoad{"type: step\nheight: 0\n", 2, "height", "a step height != 0 m"},
        BadRoad{"type: drum\nradius: 1\n", 1, "surface_speed", "the required key 'surface_speed'"},
        BadRoad{"type: drum\nradius: 1\nsurface_speed: 3 kg\n", 3, "surface_speed", "where a speed is wanted"},
        BadRoad{"type: drum\nradius: 1\nsurface_speed: 3\ncleats:\n  - {width: 0.02, height: 0.01}\n"
                "  - {width: 0.02, hieght: 0.01}\n",
                6, "cleats[1].hieght", "did you mean 'height'"},
        BadRoad{"type: drum\nradius: 1\nsurface_speed: 3\ncleats:\n  - {width: 1.5, height: 0.01}\n", 5,
                "cleats[0].width", "at most the drum radius (1.0 m)"},
        BadRoad{"type: drum\nradius: 1\nsurface_speed: 3\ncleats:\n  - width: 0.02\n    height: 0.01\n"
                "    edge: 2 mm\n",
                7, "cleats[0].edge", "an edge only with profile trapezoid"},
        BadRoad{"type: drum\nradius: 1\nsurface_speed: 3\ncleats:\n  - width: 0.02\n    height: 0.01\n"
                "    profile: trapezoid\n    edge: 11 mm\n",
                8, "cleats[0].edge", "at most half the width"},
        BadRoad{"type: drum\nradius: 1\nsurface_speed: 3\ncleats: 4\n", 4, "cleats", "a sequence"},
        BadRoad{"type: four_post\ntable: [[0, 0], [0, 0.01]]\n", 2, "table[1]", "a time greater than"},
        BadRoad{"type: four_post\ntable: [[0, 0], [0.1, 0.01, 3]]\n", 2, "table[1]", "a row [t, z]"},
        BadRoad{"type: four_post\ntable: [[0, 0], [0.1, 0.01]]\namplitude: 0.01\n", 3, "amplitude",
                "either a table or a sine"},
        BadRoad{"type: four_post\ntable: [[0, 0]]\n", 2, "table", "at least two rows"},
        BadRoad{"type: four_post\namplitude: 0.01\nfrequency: 0 Hz\n", 3, "frequency", "a frequency > 0 Hz"},
        BadRoad{"type: grid\noutside: edge\n", 1, "file", "the required key 'file'"},
        BadRoad{"type: grid\nfile: no_such_grid.csv\n", 2, "file", "which is not a file"},
        BadRoad{"type: grid\nfile: x.csv\noutside: wrap\n", 3, "outside", "one of edge, zero"}));

// --- concurrency ---------------------------------------------------------------------------

TEST(MovingRoads, ConcurrentEvaluationGivesIdenticalResults) {
  const DrumRoad drum(1.2, 3.0,
                      {drum_cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01, -0.2),
                       drum_cleat(0.04, 0.01, CleatProfile::kRound, 0.005, 0.15)});
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> uz(-0.01, 0.01);
  const GridRoad grid(grid_of({0.0, 0.1, 0.2, 0.4}, {0.0, 0.05, 0.1}, [&](double, double) { return uz(rng); }));
  auto evaluate = [&](std::vector<double>& out) {
    out.clear();
    for (int i = 0; i < 4000; ++i) {
      const double x = -0.3 + 0.6 * i / 4000, t = 1e-4 * i;
      const RoadSample d = drum.sample(x, 0.0, t);
      const RoadSample g = grid.sample(x + 0.3, 0.05 * std::sin(0.37 * i), 0.0);
      out.insert(out.end(), {d.height_m, d.normal.x(), d.normal.z(), d.surface_velocity_mps.x(),
                             drum.max_height(x, x + 0.02, 0.0, 0.0, t), g.height_m, g.normal.x(),
                             grid.max_height(x + 0.3, x + 0.35, -0.01, 0.03, 0.0)});
    }
  };
  std::vector<double> serial, a, b;
  evaluate(serial);
  std::thread ta([&] { evaluate(a); }), tb([&] { evaluate(b); });
  ta.join();
  tb.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

}  // namespace
}  // namespace ftire
