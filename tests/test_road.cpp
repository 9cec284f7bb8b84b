// Roads (docs/roads.md): cleat heights and normals of every profile and orientation against
// hand-computed points, the proximity bound, the three-point tangent plane, the cleat SPEC
// parser and the strict road file, and concurrent evaluation.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>
#include <thread>
#include <vector>

#include "ftire/error.h"
#include "ftire/road.h"

namespace ftire {
namespace {

const std::string kRoadData = std::string(FTIRE_SOURCE_DIR) + "/tests/data/road/";
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kTol = 1e-12;

CleatSpec cleat(double width, double height, CleatProfile profile, double edge, double angle = 0.0,
                double x = 0.0, double y = 0.0) {
  CleatSpec s;
  s.cleat = Cleat{width, height, profile, edge};
  s.angle_rad = angle;
  s.x_m = x;
  s.y_m = y;
  return s;
}

void expect_normal(const Eigen::Vector3d& n, const Eigen::Vector3d& expected, double tol = kTol) {
  EXPECT_NEAR(n.x(), expected.x(), tol) << n.transpose();
  EXPECT_NEAR(n.y(), expected.y(), tol) << n.transpose();
  EXPECT_NEAR(n.z(), expected.z(), tol) << n.transpose();
}

// runs `body` and returns the InputError it must throw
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

// a plane z = a + b x + c y: a user road through the interface, for the tangent plane
class InclinedRoad final : public Road {
 public:
  InclinedRoad(double a, double b, double c) : a_(a), b_(b), c_(c) {}
  RoadSample sample(double x, double y, double) const override {
    RoadSample s;
    s.height_m = a_ + b_ * x + c_ * y;
    s.normal = Eigen::Vector3d(-b_, -c_, 1.0).normalized();
    return s;
  }

 private:
  double a_, b_, c_;
};

// --- flat ----------------------------------------------------------------------------------

TEST(FlatRoad, IsLevelEverywhere) {
  const FlatRoad road(0.005, 0.6);
  const RoadSample s = road.sample(12.0, -3.0, 1.5);
  EXPECT_EQ(s.height_m, 0.005);
  EXPECT_EQ(s.normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(s.friction_scale, 0.6);
  EXPECT_EQ(s.surface_velocity_mps, Eigen::Vector3d::Zero());
  EXPECT_EQ(road.height(-7.0, 2.0, 0.0), 0.005);
  EXPECT_EQ(road.max_height(-1.0, 1.0, -1.0, 1.0, 0.0), 0.005);
  EXPECT_THROW(FlatRoad(0.0, -0.1), InputError);
}

// --- cleat profiles, transversal -----------------------------------------------------------

TEST(CleatRoad, RectangularBarHasSharpClosedEdges) {
  // 20 x 20 mm at x = 0: b = 0.01 is exactly half of 0.02 in binary, so the edge test is exact
  const CleatRoad road(cleat(0.02, 0.02, CleatProfile::kRect, 0.0));
  EXPECT_EQ(road.height(0.0, 0.0, 0.0), 0.02);
  EXPECT_EQ(road.height(0.01, 3.0, 0.0), 0.02);   // the edge belongs to the bar
  EXPECT_EQ(road.height(-0.01, -3.0, 0.0), 0.02);
  EXPECT_EQ(road.height(std::nextafter(0.01, 1.0), 0.0, 0.0), 0.0);
  EXPECT_EQ(road.height(std::nextafter(-0.01, -1.0), 0.0, 0.0), 0.0);
  EXPECT_EQ(road.height(0.5, 0.0, 0.0), 0.0);
  // plateau and road: the normal is up; y does not matter on an infinite transversal bar
  EXPECT_EQ(road.sample(0.005, 100.0, 0.0).normal, Eigen::Vector3d::UnitZ());
  EXPECT_EQ(road.sample(0.05, -100.0, 0.0).normal, Eigen::Vector3d::UnitZ());
}

TEST(CleatRoad, TrapezoidFlanksRunFromTheTopToTheRoad) {
  // 40 mm base, 10 mm high, 10 mm chamfer: top |u| <= 10 mm, 45 deg flanks to |u| = 20 mm
  const CleatRoad road(cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01));
  EXPECT_NEAR(road.height(0.0, 0.0, 0.0), 0.01, kTol);
  EXPECT_NEAR(road.height(0.01, 0.0, 0.0), 0.01, kTol);    // top corner
  EXPECT_NEAR(road.height(0.015, 0.0, 0.0), 0.005, kTol);  // mid-flank
  EXPECT_NEAR(road.height(-0.0175, 0.0, 0.0), 0.0025, kTol);
  EXPECT_NEAR(road.height(0.02, 0.0, 0.0), 0.0, kTol);     // foot: continuous
  EXPECT_EQ(road.height(0.021, 0.0, 0.0), 0.0);
  const double r = std::sqrt(0.5);
  expect_normal(road.sample(0.015, 0.0, 0.0).normal, {r, 0.0, r});    // falls towards +x
  expect_normal(road.sample(-0.015, 0.0, 0.0).normal, {-r, 0.0, r});  // falls towards -x
  expect_normal(road.sample(0.005, 0.0, 0.0).normal, {0.0, 0.0, 1.0});
  // a steeper flank: 20 mm high over 5 mm, slope 4
  const CleatRoad steep(cleat(0.04, 0.02, CleatProfile::kTrapezoid, 0.005));
  EXPECT_NEAR(steep.height(0.016, 0.0, 0.0), 0.02 * 0.004 / 0.005, kTol);
  expect_normal(steep.sample(0.016, 0.0, 0.0).normal, Eigen::Vector3d(4.0, 0.0, 1.0).normalized());
}

TEST(CleatRoad, RoundedEdgesAreQuarterCircles) {
  // 40 x 10 mm, radius 5 mm: arc centre at |u| = 15 mm, z = 5 mm
  const CleatRoad road(cleat(0.04, 0.01, CleatProfile::kRound, 0.005));
  EXPECT_NEAR(road.height(0.015, 0.0, 0.0), 0.01, kTol);
  // d = 3 mm from the arc centre: z = 5 + sqrt(5^2 - 3^2) = 9 mm, normal (3, 0, 4) / 5
  EXPECT_NEAR(road.height(0.018, 0.0, 0.0), 0.009, kTol);
  expect_normal(road.sample(0.018, 0.0, 0.0).normal, {0.6, 0.0, 0.8});
  expect_normal(road.sample(-0.018, 0.0, 0.0).normal, {-0.6, 0.0, 0.8});
  // d = 4 mm: z = 5 + 3 = 8 mm, normal (4, 0, 3) / 5
  EXPECT_NEAR(road.height(-0.019, 0.0, 0.0), 0.008, kTol);
  expect_normal(road.sample(-0.019, 0.0, 0.0).normal, {-0.8, 0.0, 0.6});
  // the arc ends vertical at the side, 5 mm up; the side below is a vertical face
  EXPECT_NEAR(road.height(0.02, 0.0, 0.0), 0.005, 1e-9);  // sqrt near 0 amplifies rounding
  expect_normal(road.sample(0.02, 0.0, 0.0).normal, {1.0, 0.0, 0.0}, 1e-6);
  EXPECT_EQ(road.height(0.0201, 0.0, 0.0), 0.0);
  // every normal is a unit vector, also on the arc
  for (double u = -0.025; u <= 0.025; u += 0.0005)
    EXPECT_NEAR(road.sample(u, 0.0, 0.0).normal.norm(), 1.0, kTol) << u;
}

// --- orientation and length ----------------------------------------------------------------

TEST(CleatRoad, LongitudinalBarVariesWithYOnly) {
  // the trapezoid above turned 90 deg: its cross direction is +y, centred at y = 0.1
  const CleatRoad road(cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01, 90 * kDeg, 0.3, 0.1));
  const double r = std::sqrt(0.5);
  for (double x : {-5.0, 0.3, 7.25}) {
    EXPECT_NEAR(road.height(x, 0.1, 0.0), 0.01, kTol);
    EXPECT_NEAR(road.height(x, 0.115, 0.0), 0.005, kTol);
    EXPECT_NEAR(road.height(x, 0.0825, 0.0), 0.0025, kTol);
    EXPECT_EQ(road.height(x, 0.125, 0.0), 0.0);
    expect_normal(road.sample(x, 0.115, 0.0).normal, {0.0, r, r});
    expect_normal(road.sample(x, 0.085, 0.0).normal, {0.0, -r, r});
  }
}

TEST(CleatRoad, AngleIsCounterClockwiseFromTransversal) {
  // a narrow bar through the origin at +30 deg: its centre line runs through (-tan 30, 1)
  const CleatRoad road(cleat(0.02, 0.02, CleatProfile::kRect, 0.0, 30 * kDeg));
  const double t = std::tan(30 * kDeg);
  EXPECT_EQ(road.height(-t, 1.0, 0.0), 0.02);
  EXPECT_EQ(road.height(t, 1.0, 0.0), 0.0);
  EXPECT_EQ(road.height(t, -1.0, 0.0), 0.02);
  // the width is measured across the bar: 0.0099 off the centre line across it is still on it
  const Eigen::Vector2d c(std::cos(30 * kDeg), std::sin(30 * kDeg));
  EXPECT_EQ(road.height(-t + 0.0099 * c.x(), 1.0 + 0.0099 * c.y(), 0.0), 0.02);
  EXPECT_EQ(road.height(-t + 0.0101 * c.x(), 1.0 + 0.0101 * c.y(), 0.0), 0.0);
}

TEST(CleatRoad, RoundBarAt45DegreesWithFiniteLength) {
  CleatSpec s = cleat(0.04, 0.01, CleatProfile::kRound, 0.005, 45 * kDeg, 0.5, 0.1);
  s.length_m = 0.3;
  const CleatRoad road(s);
  const Eigen::Vector2d p0(0.5, 0.1), c(std::sqrt(0.5), std::sqrt(0.5)), l(-std::sqrt(0.5), std::sqrt(0.5));
  // u = 18 mm across, 70 mm along: on the arc, z = 9 mm, normal 0.6 c + 0.8 z
  const Eigen::Vector2d p = p0 + 0.018 * c + 0.07 * l;
  const RoadSample at = road.sample(p.x(), p.y(), 0.0);
  EXPECT_NEAR(at.height_m, 0.009, kTol);
  expect_normal(at.normal, {0.6 * c.x(), 0.6 * c.y(), 0.8});
  // the far side of the bar falls the other way
  const Eigen::Vector2d q = p0 - 0.018 * c - 0.07 * l;
  expect_normal(road.sample(q.x(), q.y(), 0.0).normal, {-0.6 * c.x(), -0.6 * c.y(), 0.8});
  // the ends are cut square at |s| = 0.15 m
  const Eigen::Vector2d in = p0 + 0.149 * l, out = p0 + 0.151 * l, out2 = p0 - 0.151 * l;
  EXPECT_NEAR(road.height(in.x(), in.y(), 0.0), 0.01, kTol);
  EXPECT_EQ(road.height(out.x(), out.y(), 0.0), 0.0);
  EXPECT_EQ(road.height(out2.x(), out2.y(), 0.0), 0.0);
  EXPECT_EQ(road.sample(out.x(), out.y(), 0.0).normal, Eigen::Vector3d::UnitZ());
}

TEST(CleatRoad, RejectsBrokenGeometry) {
  EXPECT_THROW(CleatRoad(cleat(-0.02, 0.02, CleatProfile::kRect, 0.0)), InputError);
  EXPECT_THROW(CleatRoad(cleat(0.02, 0.0, CleatProfile::kRect, 0.0)), InputError);
  EXPECT_THROW(CleatRoad(cleat(0.02, 0.02, CleatProfile::kTrapezoid, 0.011)), InputError);
  EXPECT_THROW(CleatRoad(cleat(0.04, 0.004, CleatProfile::kRound, 0.005)), InputError);
  EXPECT_NO_THROW(CleatRoad(cleat(0.02, 0.02, CleatProfile::kTrapezoid, 0.01)));  // a triangle
  CleatSpec s = cleat(0.02, 0.02, CleatProfile::kRect, 0.0);
  s.length_m = 0.0;
  const InputError e = expect_error([&] { CleatRoad road(s); });
  EXPECT_EQ(e.key_path(), "cleat.length");
}

// --- proximity bound -----------------------------------------------------------------------

TEST(CleatRoad, MaxHeightIsExactForAnInfiniteBar) {
  const CleatRoad road(cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01));
  EXPECT_NEAR(road.max_height(-0.1, 0.1, -1.0, 1.0, 0.0), 0.01, kTol);
  // only the flank reaches into the box: its highest point is at the box's edge u = 12 mm
  EXPECT_NEAR(road.max_height(0.012, 0.05, -1.0, 1.0, 0.0), 0.008, kTol);
  EXPECT_EQ(road.max_height(0.03, 0.1, -1.0, 1.0, 0.0), 0.0);
  EXPECT_EQ(road.max_height(-0.1, -0.021, -1.0, 1.0, 0.0), 0.0);
}

TEST(CleatRoad, MaxHeightBoundsEveryHeightInTheBox) {
  CleatSpec s = cleat(0.04, 0.01, CleatProfile::kRound, 0.005, 45 * kDeg, 0.5, 0.1);
  s.length_m = 0.3;
  const CleatRoad road(s);
  int boxes_touching = 0;
  for (double x0 = 0.3; x0 < 0.7; x0 += 0.013)
    for (double y0 = -0.1; y0 < 0.3; y0 += 0.017) {
      const double x1 = x0 + 0.02, y1 = y0 + 0.015;
      const double bound = road.max_height(x0, x1, y0, y1, 0.0);
      double highest = 0.0;
      for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j)
          highest = std::max(highest, road.height(x0 + (x1 - x0) * i / 20, y0 + (y1 - y0) * j / 20, 0.0));
      EXPECT_GE(bound, highest) << x0 << " " << y0;
      if (highest > 0.0) ++boxes_touching;
    }
  EXPECT_GT(boxes_touching, 10);
  // beyond the bar's end along its axis the bound knows there is nothing
  const Eigen::Vector2d end = Eigen::Vector2d(0.5, 0.1) + 0.2 * Eigen::Vector2d(-std::sqrt(0.5), std::sqrt(0.5));
  EXPECT_EQ(road.max_height(end.x() - 0.01, end.x() + 0.01, end.y() - 0.01, end.y() + 0.01, 0.0), 0.0);
}

// --- tangent plane -------------------------------------------------------------------------

TEST(TangentPlane, IsExactOnAFlatRoad) {
  const FlatRoad road(0.005);
  const RoadPlane p = tangent_plane(road, 1.0, 2.0, 0.0, 0.003);
  EXPECT_DOUBLE_EQ(p.height_m, 0.005);
  EXPECT_EQ(p.normal, Eigen::Vector3d::UnitZ());
}

TEST(TangentPlane, IsExactOnAnInclinedRoad) {
  const InclinedRoad road(0.01, 0.05, -0.02);
  for (double spacing : {1e-3, 1e-2, 0.5}) {
    const RoadPlane p = tangent_plane(road, 0.7, -0.4, 0.0, spacing);
    EXPECT_NEAR(p.height_m, 0.01 + 0.05 * 0.7 - 0.02 * -0.4, kTol) << spacing;
    expect_normal(p.normal, Eigen::Vector3d(-0.05, 0.02, 1.0).normalized(), 1e-10);
  }
}

TEST(TangentPlane, MatchesTheAnalyticNormalOnAFlank) {
  const CleatRoad road(cleat(0.04, 0.01, CleatProfile::kTrapezoid, 0.01, 30 * kDeg));
  // all three corners on the +u flank (|u| in (10, 20) mm)
  const Eigen::Vector2d c(std::cos(30 * kDeg), std::sin(30 * kDeg));
  const Eigen::Vector2d p = 0.015 * c;
  const RoadPlane plane = tangent_plane(road, p.x(), p.y(), 0.0, 0.002);
  EXPECT_NEAR(plane.height_m, 0.005, kTol);
  expect_normal(plane.normal, road.sample(p.x(), p.y(), 0.0).normal, 1e-10);
}

TEST(TangentPlane, TiltsAtCleatEdgesWhereOneSampleSeesNothing) {
  // transversal rect bar, 20 mm, at x = 0.5; corner P_0 = (x + s, y) points forward
  const CleatRoad road(cleat(0.02, 0.02, CleatProfile::kRect, 0.0, 0.0, 0.5));
  const double s = 0.005;
  // leading edge: P_0 on the bar, P_1 and P_2 before it; the plane rises in +x, so its normal
  // leans back against the rolling direction; symmetric in y
  const RoadPlane lead = tangent_plane(road, 0.488, 0.0, 0.0, s);
  EXPECT_EQ(road.sample(0.488, 0.0, 0.0).height_m, 0.0);
  EXPECT_EQ(road.sample(0.488, 0.0, 0.0).normal, Eigen::Vector3d::UnitZ());
  EXPECT_LT(lead.normal.x(), -0.5);
  EXPECT_EQ(lead.normal.y(), 0.0);
  EXPECT_NEAR(lead.height_m, 0.02 / 3.0, kTol);
  // the plane through (s, 0, h) and two zero heights at x = -s/2: n ~ (-h / 1.5 s, 0, 1)
  expect_normal(lead.normal, Eigen::Vector3d(-0.02 / (1.5 * s), 0.0, 1.0).normalized());
  // trailing edge: the normal leans forward
  const RoadPlane trail = tangent_plane(road, 0.512, 0.0, 0.0, s);
  EXPECT_GT(trail.normal.x(), 0.5);
  EXPECT_EQ(trail.normal.y(), 0.0);
  // left edge of a longitudinal bar (centred at y = 0): the road falls towards +y
  const CleatRoad along(cleat(0.02, 0.02, CleatProfile::kRect, 0.0, 90 * kDeg));
  const RoadPlane left = tangent_plane(along, 0.0, 0.011, 0.0, s);
  EXPECT_GT(left.normal.y(), 0.3);
  EXPECT_GT(std::abs(left.normal.y()), std::abs(left.normal.x()));
  const RoadPlane right = tangent_plane(along, 0.0, -0.011, 0.0, s);
  EXPECT_LT(right.normal.y(), -0.3);
}

// --- the SPEC parser -----------------------------------------------------------------------

TEST(CleatSpecParser, ReadsTheShortForm) {
  const CleatSpec s = parse_cleat_spec("20x20");
  EXPECT_DOUBLE_EQ(s.cleat.width, 0.02);
  EXPECT_DOUBLE_EQ(s.cleat.height, 0.02);
  EXPECT_EQ(s.cleat.profile, CleatProfile::kRect);
  EXPECT_EQ(s.cleat.edge, 0.0);
  EXPECT_EQ(s.angle_rad, 0.0);
  EXPECT_EQ(s.x_m, 0.0);
  EXPECT_FALSE(s.length_m.has_value());
  EXPECT_EQ(s.friction_scale, 1.0);
}

TEST(CleatSpecParser, ReadsEveryOption) {
  const CleatSpec s =
      parse_cleat_spec("40x10:angle=45deg:profile=round:edge=3mm:x=0.5m:y=-10cm:length=300mm:friction=0.8");
  EXPECT_DOUBLE_EQ(s.cleat.width, 0.04);
  EXPECT_DOUBLE_EQ(s.cleat.height, 0.01);
  EXPECT_EQ(s.cleat.profile, CleatProfile::kRound);
  EXPECT_DOUBLE_EQ(s.cleat.edge, 0.003);
  EXPECT_DOUBLE_EQ(s.angle_rad, 45 * kDeg);
  EXPECT_DOUBLE_EQ(s.x_m, 0.5);
  EXPECT_DOUBLE_EQ(s.y_m, -0.1);
  ASSERT_TRUE(s.length_m.has_value());
  EXPECT_DOUBLE_EQ(*s.length_m, 0.3);
  EXPECT_DOUBLE_EQ(s.friction_scale, 0.8);
  // sizes may carry units; options in any order
  const CleatSpec t = parse_cleat_spec("1inx25.4mm:profile=trapezoid:angle=0.5rad:edge=5mm");
  EXPECT_DOUBLE_EQ(t.cleat.width, 0.0254);
  EXPECT_DOUBLE_EQ(t.cleat.height, 0.0254);
  EXPECT_EQ(t.cleat.profile, CleatProfile::kTrapezoid);
  EXPECT_DOUBLE_EQ(t.angle_rad, 0.5);
  // and the road it makes
  const auto road = make_road(parse_cleat_spec("20x20:x=0.5m"));
  EXPECT_EQ(road->height(0.5, 0.0, 0.0), 0.02);
  EXPECT_EQ(road->height(0.52, 0.0, 0.0), 0.0);
}

TEST(CleatSpecParser, NamesThePositionInTheMessage) {
  const InputError e = expect_error([] { parse_cleat_spec("20x20:angle=45", "--cleat"); });
  EXPECT_EQ(std::string(e.what()),
            "--cleat:1:13: angle: expected an angle with a unit, such as '45deg', found '45' without a unit");
  EXPECT_EQ(e.where().column, 13);
}

struct BadSpec {
  const char* spec;
  int column;
  const char* key;
  const char* message_part;
};

void PrintTo(const BadSpec& c, std::ostream* os) { *os << "'" << c.spec << "'"; }

class MalformedCleatSpec : public ::testing::TestWithParam<BadSpec> {};

TEST_P(MalformedCleatSpec, IsRejectedWithPositionAndExpectation) {
  const BadSpec& c = GetParam();
  const InputError e = expect_error([&] { parse_cleat_spec(c.spec); });
  EXPECT_EQ(e.where().file, "cleat spec");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, c.column) << e.what();
  EXPECT_EQ(e.key_path(), c.key) << e.what();
  EXPECT_TRUE(contains(e.what(), c.message_part)) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    Specs, MalformedCleatSpec,
    ::testing::Values(
        BadSpec{"", 1, "", "found an empty text"},
        BadSpec{"20", 1, "", "expected a size 'WxH' in mm"},
        BadSpec{"20x", 4, "height", "found nothing"},
        BadSpec{"abx20", 1, "width", "does not start with a number"},
        BadSpec{"-20x20", 1, "width", "expected a width > 0 m, found '-20'"},
        BadSpec{"20x20:angle=45", 13, "angle", "found '45' without a unit"},
        BadSpec{"20x20:angel=45deg", 7, "angel", "(did you mean 'angle'?)"},
        BadSpec{"20x20:profile=oval", 15, "profile", "expected one of rect, trapezoid, round, found 'oval'"},
        BadSpec{"40x20:profile=trapezoid:edge=25mm", 30, "edge", "at most half the width (0.02 m)"},
        BadSpec{"40x5:profile=round:edge=8mm", 25, "edge", "at most the height (0.005 m)"},
        BadSpec{"20x20:edge=2mm", 12, "edge", "an edge only with profile=trapezoid"},
        BadSpec{"20x20:angle=45deg:angle=30deg", 19, "angle", "each option at most once"},
        BadSpec{"20x20:x=0.5kg", 9, "x", "unit 'kg' of mass where a length is wanted"},
        BadSpec{"20x20:", 7, "", "expected an option 'key=value' after ':', found nothing"},
        BadSpec{"20x20:angle", 7, "", "found 'angle'"},
        BadSpec{"20x20:length=0m", 14, "length", "expected a length > 0 m"},
        BadSpec{"20x20:friction=high", 16, "friction", "a plain number >= 0"},
        BadSpec{"20x20:friction=-1", 16, "friction", "a friction scale >= 0"}));

// --- the road file -------------------------------------------------------------------------

TEST(RoadFile, ReadsACleat) {
  const RoadSpec spec = read_road_file(kRoadData + "cleat_round_45deg.yaml");
  ASSERT_TRUE(std::holds_alternative<CleatSpec>(spec));
  CleatSpec expected = cleat(0.04, 0.01, CleatProfile::kRound, 0.005, 45 * kDeg, 0.5, 0.1);
  expected.length_m = 0.3;
  expected.friction_scale = 0.9;
  const CleatSpec& s = std::get<CleatSpec>(spec);
  EXPECT_DOUBLE_EQ(s.cleat.width, expected.cleat.width);
  EXPECT_DOUBLE_EQ(s.cleat.height, expected.cleat.height);
  EXPECT_DOUBLE_EQ(s.cleat.edge, expected.cleat.edge);
  EXPECT_EQ(s.cleat.profile, expected.cleat.profile);
  EXPECT_DOUBLE_EQ(s.angle_rad, expected.angle_rad);
  EXPECT_DOUBLE_EQ(*s.length_m, 0.3);
  EXPECT_EQ(s.y_m, 0.1);  // a plain number is SI
  EXPECT_EQ(s.friction_scale, 0.9);
  // the loaded road is the one of the hand-computed test above
  const auto road = load_road_file(kRoadData + "cleat_round_45deg.yaml");
  const Eigen::Vector2d p = Eigen::Vector2d(0.5, 0.1) + 0.018 * Eigen::Vector2d(std::sqrt(0.5), std::sqrt(0.5));
  EXPECT_NEAR(road->height(p.x(), p.y(), 0.0), 0.009, kTol);
  EXPECT_EQ(road->sample(p.x(), p.y(), 0.0).friction_scale, 0.9);
}

TEST(RoadFile, ReadsAFlatRoad) {
  const RoadSpec spec = read_road_file(kRoadData + "flat.yaml");
  ASSERT_TRUE(std::holds_alternative<FlatRoadSpec>(spec));
  EXPECT_DOUBLE_EQ(std::get<FlatRoadSpec>(spec).height_m, 0.005);
  EXPECT_EQ(std::get<FlatRoadSpec>(spec).friction_scale, 0.6);
}

TEST(RoadFile, ReportsAMisspeltKeyAsMisspelt) {
  const std::string path = kRoadData + "bad_misspelt_key.yaml";
  const InputError e = expect_error([&] { read_road_file(path); });
  EXPECT_EQ(e.where().file, path);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.where().column, 1);
  EXPECT_EQ(e.key_path(), "widht");
  EXPECT_TRUE(contains(e.what(), "did you mean 'width'")) << e.what();
}

TEST(RoadFile, ReportsAWrongUnit) {
  const InputError e = expect_error([&] { read_road_file(kRoadData + "bad_unit.yaml"); });
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.where().column, 9);
  EXPECT_EQ(e.key_path(), "height");
  EXPECT_TRUE(contains(e.what(), "unit 'kg' of mass where a length is wanted")) << e.what();
}

TEST(RoadFile, ChecksTheRulesWhereTheValueStands) {
  auto error_of = [](const std::string& text) {
    return expect_error([&] { read_road_string(text, "road.yaml"); });
  };
  InputError e = error_of("type: cleat\nwidth: 20 mm\nheight: 20 mm\nprofile: trapezoid\nedge: 11 mm\n");
  EXPECT_EQ(e.where().line, 5);
  EXPECT_EQ(e.key_path(), "edge");
  EXPECT_TRUE(contains(e.what(), "at most half the width")) << e.what();
  e = error_of("type: cleat\nwidth: -20 mm\nheight: 20 mm\n");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_EQ(e.key_path(), "width");
  e = error_of("type: cleat\nwidth: 20 mm\nheight: 20 mm\nedge: 2 mm\n");
  EXPECT_EQ(e.key_path(), "edge");
  EXPECT_TRUE(contains(e.what(), "rect cleat")) << e.what();
  e = error_of("type: oval\n");
  EXPECT_EQ(e.key_path(), "type");
  EXPECT_TRUE(contains(e.what(), "one of flat, cleat, plank, pothole, sine, step, drum, four_post, grid")) << e.what();
  e = error_of("type: flat\nwidth: 20 mm\n");
  EXPECT_EQ(e.key_path(), "width");
  e = error_of("type: cleat\nheight: 20 mm\n");
  EXPECT_TRUE(contains(e.what(), "the required key 'width'")) << e.what();
  e = error_of("- type: flat\n");
  EXPECT_TRUE(contains(e.what(), "a road: a map")) << e.what();
}

TEST(RoadFile, IsAcceptedWhereverASpecIs) {
  const auto from_file = road_from_spec_or_file(kRoadData + "flat.yaml");
  EXPECT_DOUBLE_EQ(from_file->height(0.0, 0.0, 0.0), 0.005);
  const auto from_spec = road_from_spec_or_file("20x10:x=1m");
  EXPECT_DOUBLE_EQ(from_spec->height(1.0, 0.0, 0.0), 0.01);
  // a .yaml name is a file even when it does not exist
  const InputError e = expect_error([] { road_from_spec_or_file("no_such_road.yaml"); });
  EXPECT_TRUE(contains(e.what(), "a readable file")) << e.what();
  EXPECT_TRUE(std::holds_alternative<CleatSpec>(read_road_spec_or_file("20x10")));
}

// --- concurrency ---------------------------------------------------------------------------

TEST(Road, ConcurrentEvaluationGivesIdenticalResults) {
  CleatSpec s = cleat(0.04, 0.01, CleatProfile::kRound, 0.005, 45 * kDeg, 0.5, 0.1);
  s.length_m = 0.3;
  const CleatRoad road(s);
  constexpr int kPoints = 20000;
  auto evaluate = [&](std::vector<double>& out) {
    out.clear();
    for (int i = 0; i < kPoints; ++i) {
      const double x = 0.4 + 0.2 * i / kPoints, y = 0.1 + 0.05 * std::sin(0.37 * i);
      const RoadSample r = road.sample(x, y, 0.0);
      const RoadPlane p = tangent_plane(road, x, y, 0.0, 0.002);
      out.insert(out.end(), {r.height_m, r.normal.x(), r.normal.y(), r.normal.z(), p.height_m,
                             p.normal.x(), p.normal.y(), p.normal.z(), road.max_height(x, x + 0.01, y, y + 0.01, 0.0)});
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
