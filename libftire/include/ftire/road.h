#pragma once
// Roads: the surface a tire model touches (DESIGN.md section 6, "Roads"; docs/roads.md).
//
// Frame: the road's own earth-fixed ISO 8855 frame, x forward, y left, z up, with the nominal
// road plane at z = 0. A road answers "height, normal, friction scale, surface velocity at
// (x, y, t)" and gives an upper bound of its height over a box for the contact elements' rapid
// proximity test. Roads are immutable once built: every query is const and touches no shared
// mutable state, so one road may serve many tire instances on many threads at once.
//
// Built-in roads: FlatRoad, CleatRoad (a bar with a rectangular, trapezoidal or rounded
// cross-section at any angle), PlankRoad, PotholeRoad, SineRoad, StepRoad, DrumRoad (a rotating
// drum with cleats), FourPostRoad (a plate moving up and down) and GridRoad (a height grid from a
// CSV file). A cleat is given on the command line as a SPEC ("20x20",
// "20x10:angle=45deg:profile=round:edge=3mm:x=0.5m"); every road can be a strict road YAML file;
// see parse_cleat_spec() and load_road_file().
//
// Conventions shared by all roads: heights are exact (to rounding); normals are analytic where
// the surface is smooth and (0, 0, 1) on kinks and steps, where a heightfield has none (use
// tangent_plane() there); where a height jumps, the point on the jump belongs to the higher side,
// so max_height() bounds are attained; max_height() is an upper bound that is exact or within a
// stated margin for every road.
#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ftire/tire_data.h"

namespace ftire {

/// What a road is at one point and time.
struct RoadSample {
  double height_m = 0.0;  ///< [m] surface height z above the nominal road plane
  /// [-] unit upward surface normal (n_z > 0); (0, 0, 1) where the height is not differentiable
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double friction_scale = 1.0;  ///< [-] factor on the tire's friction coefficients, >= 0
  /// [m/s] velocity of the surface material (drums, moving plates); zero for fixed roads
  Eigen::Vector3d surface_velocity_mps = Eigen::Vector3d::Zero();
};

/// A road surface z = h(x, y, t) in the road frame (x forward, y left, z up, SI units).
/// Implementations must be safe to evaluate concurrently from many threads.
class Road {
 public:
  virtual ~Road();

  /// Everything the contact model needs at (x, y) [m] and time t [s].
  virtual RoadSample sample(double x, double y, double t) const = 0;
  /// [m] Height only (the exact-distance test); defaults to sample().height_m.
  virtual double height(double x, double y, double t) const;
  /// [m] An upper bound of the height over the box [x0, x1] x [y0, y1] [m] at time t [s], for a
  /// rapid proximity test: a point above it cannot touch the road there. The default,
  /// +infinity, never rules anything out; concrete roads give a tight bound.
  virtual double max_height(double x0, double x1, double y0, double y1, double t) const;
  /// [m] A lower bound of the height over the same box: with max_height it tells the contact
  /// model where the road is level enough to need no closer look (ftire/tread.h, subpoints).
  /// The default, -infinity, rules nothing out.
  virtual double min_height(double x0, double x1, double y0, double y1, double t) const;
};

/// A road tangent plane at a point: the plane's height there and its unit upward normal.
struct RoadPlane {
  double height_m = 0.0;                              ///< [m] plane height at the query point
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< [-] unit normal, n_z > 0
};

/// The road tangent plane near (x, y) [m] at t [s] from three road heights (the FTire tread
/// model's method, which sees sharp cleat edges a single height sample would miss): the heights
/// h_i at the corners P_i of an equilateral triangle of circumradius `spacing_m` [m] > 0 centred
/// on (x, y), with P_0 = (x + s, y), P_1,2 = (x - s/2, y +- s sqrt(3)/2). The plane through the
/// three points has normal n = (P_1 - P_0) x (P_2 - P_0) / |...| and, since (x, y) is the
/// triangle's centroid, height (h_0 + h_1 + h_2) / 3 there. Exact on any planar road.
RoadPlane tangent_plane(const Road& road, double x, double y, double t, double spacing_m);

/// A level road at a constant height.
class FlatRoad final : public Road {
 public:
  /// height_m [m] of the surface; friction_scale [-] >= 0 (InputError otherwise).
  explicit FlatRoad(double height_m = 0.0, double friction_scale = 1.0);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  double max_height(double x0, double x1, double y0, double y1, double t) const override;
  double min_height(double x0, double x1, double y0, double y1, double t) const override;

 private:
  double height_m_;
  double friction_scale_;
};

/// A cleat (obstacle bar) on the nominal road plane, as a SPEC or a road file describes it.
///
/// The bar's cross direction is c = (cos a, sin a) and its long axis l = (-sin a, cos a), with
/// a = angle_rad from transversal, positive counter-clockwise seen from above: a = 0 lies across
/// the road (long axis along y, a tire rolling in x hits it), a = pi/2 lies along the road. With
/// u = ((x, y) - (x_m, y_m)) . c across and s = ((x, y) - (x_m, y_m)) . l along the bar, the
/// height is z = f(u) for |s| <= length/2 and 0 elsewhere, with b = width/2, H = height, e = edge:
///   rect:      f = H                                   for |u| <= b
///   trapezoid: f = H                                   for |u| <= b - e  (top width w - 2e)
///              f = H (b - |u|) / e                     for b - e < |u| <= b  (flanks reach the
///                                                      road plane at |u| = b: base width w)
///   round:     f = H                                   for |u| <= b - e
///              f = H - e + sqrt(e^2 - d^2), d = |u| - (b - e)   for b - e < |u| <= b
///              (top corners rounded with radius e, vertical sides below height H - e)
/// and f = 0 for |u| > b. Boundaries belong to the cleat (closed intervals).
struct CleatSpec {
  Cleat cleat;             ///< width [m] > 0, height [m] > 0, profile, edge [m] (see above)
  double angle_rad = 0.0;  ///< [rad] from transversal, counter-clockwise seen from above
  double x_m = 0.0;        ///< [m] x of the bar's centre line
  double y_m = 0.0;        ///< [m] y of the bar's centre (matters for finite length and angle)
  std::optional<double> length_m;  ///< [m] > 0 along the long axis, centred; absent: infinite
  double friction_scale = 1.0;     ///< [-] >= 0, on the cleat and the road around it
  bool operator==(const CleatSpec&) const = default;
};

/// A level road described by a road file of type flat.
struct FlatRoadSpec {
  double height_m = 0.0;        ///< [m]
  double friction_scale = 1.0;  ///< [-] >= 0
  bool operator==(const FlatRoadSpec&) const = default;
};

/// A cleat on an otherwise flat road at z = 0; heights exact, normals analytic where the
/// surface is smooth (flanks, rounded edges), (0, 0, 1) on the plateaus and the road.
class CleatRoad final : public Road {
 public:
  /// Throws InputError if the spec breaks a rule of check_cleat_spec().
  explicit CleatRoad(const CleatSpec& spec);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  /// Exact for an infinite bar; an upper bound for a finite one.
  double max_height(double x0, double x1, double y0, double y1, double t) const override;
  /// 0, the road beside the bar (the bar is never below it)
  double min_height(double x0, double x1, double y0, double y1, double t) const override;

  const CleatSpec& spec() const { return spec_; }

 private:
  // profile height f(u) [m] and, if wanted, its unit normal (n_u, n_z) in the (u, z) plane
  double profile(double u, double* n_u, double* n_z) const;
  // whether (x, y) lies within the bar's length; sets u
  bool across(double x, double y, double* u) const;

  CleatSpec spec_;
  double cos_a_, sin_a_;  // the cross direction c
};

/// A rule a road spec breaks: which field, what was expected and what was found.
struct RoadSpecIssue {
  /// the field: for a cleat "width", "height", "edge", "length", "angle", "x", "y", "friction";
  /// for the other roads the road file's key ("ramp", "cleats[1].edge", "table[2]", ...)
  std::string field;
  std::string expected;
  std::string found;
};
/// The issue type of check_cleat_spec() (its historical name).
using CleatSpecIssue = RoadSpecIssue;

/// Checks a cleat: width > 0, height > 0, 0 <= edge <= width/2, for round also edge <= height,
/// length > 0 if given, friction scale >= 0, every number finite. The first issue, if any.
/// (A rect profile ignores its edge here; the SPEC parser and the road file reject an edge on a
/// rect cleat, where it can only be a mistake.)
std::optional<CleatSpecIssue> check_cleat_spec(const CleatSpec& spec);

/// Parses a cleat SPEC from the command line:
///   WxH[:key=value]...
/// W and H are the width and height, plain numbers in millimetres ("20x20") or with a unit
/// ("0.5inx20mm"); the bar is rectangular and transversal at x = 0 unless options say otherwise:
///   angle=45deg        from transversal, counter-clockwise seen from above (unit required)
///   profile=rect|trapezoid|round
///   edge=2mm           chamfer width (trapezoid) or rounding radius (round) (unit required)
///   x=0.5m, y=0m       position of the bar's centre (unit required)
///   length=0.3m        finite length along the bar (unit required); default infinite
///   friction=0.8       friction scale [-]
/// Errors are InputErrors located at `label`, line 1, the column of the offending piece, with
/// the option's key as key path, saying what was expected and what was found.
CleatSpec parse_cleat_spec(std::string_view spec, const std::string& label = "cleat spec");

// --- plank ---------------------------------------------------------------------------------

/// A plank: a long, low plateau with a ramp at each end, across the road (a cleat of large
/// width with a trapezoidal cross-section). Its cross direction is c = (cos a, sin a), a =
/// angle_rad from transversal, counter-clockwise seen from above, as for a cleat. With
/// u = ((x, y) - (x_m, y_m)) . c the distance from the leading foot line, the height is
///   z = H u / r                  for 0 <= u < r                  (leading ramp)
///   z = H                        for r <= u <= r + L             (plateau)
///   z = H (2 r + L - u) / r      for r + L < u <= 2 r + L        (trailing ramp)
/// and 0 elsewhere (H = height_m, L = length_m, r = ramp_m; with r = 0 the ends are vertical and
/// belong to the plank). The plank is infinite along its long axis.
struct PlankSpec {
  double height_m = 0.0;  ///< [m] H > 0, plateau height above the road plane
  double length_m = 0.0;  ///< [m] L > 0, plateau length across the plank (along x at angle 0)
  double ramp_m = 0.0;    ///< [m] r >= 0, horizontal run of each ramp; 0: square ends
  double x_m = 0.0;       ///< [m] x of the leading foot line (where the first ramp starts) at y_m
  double y_m = 0.0;       ///< [m] y of that point (matters only at an angle)
  double angle_rad = 0.0;       ///< [rad] from transversal, counter-clockwise seen from above
  double friction_scale = 1.0;  ///< [-] >= 0
  bool operator==(const PlankSpec&) const = default;
};

/// Checks a plank: height > 0, length > 0, ramp >= 0, friction scale >= 0, all finite.
std::optional<RoadSpecIssue> check_plank_spec(const PlankSpec& spec);
/// The same plank as a trapezoidal (ramp > 0) or rectangular (ramp = 0) cleat of width L + 2 r.
CleatSpec plank_as_cleat(const PlankSpec& spec);

/// A plank on an otherwise flat road at z = 0 (a CleatRoad inside): ramp normals
/// (-H/r c, 1)/|.| on the leading ramp, mirrored on the trailing one; max_height exact (plus a
/// rounding guard of a few ulps of H).
class PlankRoad final : public Road {
 public:
  /// Throws InputError if the spec breaks a rule of check_plank_spec().
  explicit PlankRoad(const PlankSpec& spec);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  double max_height(double x0, double x1, double y0, double y1, double t) const override;

  const PlankSpec& spec() const { return spec_; }

 private:
  PlankSpec spec_;
  CleatRoad cleat_;
};

// --- pot-hole ------------------------------------------------------------------------------

/// A rectangular pot-hole, axis-aligned, with planar sloped walls. With dx = x - x_m,
/// dy = y - y_m, a = length/2, b = width/2 and d = min(a - |dx|, b - |dy|) the distance from the
/// rim (inside, along the axes), the height is
///   z = 0                      for d <= 0        (the road, and the rim itself)
///   z = -D d / c               for 0 < d < c     (the walls; c = chamfer_m)
///   z = -D                     for d >= c        (the floor; with c = 0 for every d > 0)
/// with D = depth_m: a truncated pyramid whose floor is (length - 2c) x (width - 2c).
struct PotholeSpec {
  double depth_m = 0.0;    ///< [m] D > 0, floor below the road plane
  double length_m = 0.0;   ///< [m] > 0, along x, at the rim
  double width_m = 0.0;    ///< [m] > 0, along y, at the rim
  double x_m = 0.0;        ///< [m] x of the centre
  double y_m = 0.0;        ///< [m] y of the centre
  double chamfer_m = 0.0;  ///< [m] c, horizontal run of each wall, 0 <= c <= min(length, width)/2
  double friction_scale = 1.0;  ///< [-] >= 0
  bool operator==(const PotholeSpec&) const = default;
};

/// Checks a pot-hole: depth, length and width > 0, 0 <= chamfer <= min(length, width)/2,
/// friction scale >= 0, all finite.
std::optional<RoadSpecIssue> check_pothole_spec(const PotholeSpec& spec);

/// A pot-hole in an otherwise flat road at z = 0. Normals on the walls
/// (-sign(dx) D/c, 0, 1)/|.| or (0, -sign(dy) D/c, 1)/|.|; max_height exact.
class PotholeRoad final : public Road {
 public:
  /// Throws InputError if the spec breaks a rule of check_pothole_spec().
  explicit PotholeRoad(const PotholeSpec& spec);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  double max_height(double x0, double x1, double y0, double y1, double t) const override;

  const PotholeSpec& spec() const { return spec_; }

 private:
  // height at distances (a - |dx|, b - |dy|) from the rim
  double depth_at(double da, double db) const;

  PotholeSpec spec_;
};

// --- sine ----------------------------------------------------------------------------------

/// A sinusoidal road (a wave train) starting at x = x_m:
///   z = A sin(2 pi (x - x_m) / lambda) C(y)       for x_m <= x <= x_m + n lambda,  0 elsewhere
///   C(y) = cos(2 pi (y - y_m) / lambda_y)          with lambda_y given, else C = 1
/// with A = amplitude_m, lambda = wavelength_m, n = waves (infinite when absent). The train
/// starts (and, since 2 n is an integer, ends) at z = 0, so the road is continuous; the start and
/// end are kinks with normal (0, 0, 1). Elsewhere the normal is (-z_x, -z_y, 1)/|.| with
/// z_x = A k cos(k xi) C, z_y = -A S k_y sin(k_y eta), k = 2 pi/lambda, k_y = 2 pi/lambda_y.
struct SineSpec {
  double amplitude_m = 0.0;   ///< [m] A > 0
  double wavelength_m = 0.0;  ///< [m] lambda > 0, along x
  double x_m = 0.0;           ///< [m] x where the train starts (z = 0, rising)
  /// [-] number of waves n > 0, a multiple of 1/2 (so that the train ends at z = 0); absent: the
  /// train goes on for ever
  std::optional<double> waves;
  /// [m] lambda_y > 0: the heights vary across y too, with this wavelength; absent: constant in y
  std::optional<double> wavelength_y_m;
  double y_m = 0.0;             ///< [m] y where C(y) = 1 (a crest line across y)
  double friction_scale = 1.0;  ///< [-] >= 0
  bool operator==(const SineSpec&) const = default;
};

/// Checks a sine road: amplitude > 0, wavelength > 0, waves > 0 and a multiple of 1/2,
/// wavelength_y > 0, friction scale >= 0, all finite.
std::optional<RoadSpecIssue> check_sine_spec(const SineSpec& spec);

/// A sine road; max_height is exact: over a box, z is A times the product of the range of the
/// x factor and the range of the y factor, whose extremes are at the box edges or at crests and
/// troughs inside it (plus a rounding guard of a few ulps of A).
class SineRoad final : public Road {
 public:
  /// Throws InputError if the spec breaks a rule of check_sine_spec().
  explicit SineRoad(const SineSpec& spec);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  double max_height(double x0, double x1, double y0, double y1, double t) const override;

  const SineSpec& spec() const { return spec_; }

 private:
  SineSpec spec_;
};

// --- step ----------------------------------------------------------------------------------

/// A transversal step of height H at x = x_m, up (H > 0) or down (H < 0), with an optional
/// straight ramp of horizontal run r:
///   z = 0                  for x < x_m
///   z = H (x - x_m) / r    for x_m <= x < x_m + r
///   z = H                  for x >= x_m + r
/// With r = 0 the step is vertical and its edge belongs to the higher side (z(x_m) = max(0, H)).
struct StepSpec {
  double height_m = 0.0;        ///< [m] H != 0: the road beyond the step; negative: a step down
  double x_m = 0.0;             ///< [m] where the step (its ramp) starts
  double ramp_m = 0.0;          ///< [m] r >= 0, horizontal run of the ramp; 0: a sharp step
  double friction_scale = 1.0;  ///< [-] >= 0
  bool operator==(const StepSpec&) const = default;
};

/// Checks a step: height != 0, ramp >= 0, friction scale >= 0, all finite.
std::optional<RoadSpecIssue> check_step_spec(const StepSpec& spec);

/// A step road; normal (-H/r, 0, 1)/|.| on the ramp; z is monotone in x, so max_height is exact.
class StepRoad final : public Road {
 public:
  /// Throws InputError if the spec breaks a rule of check_step_spec().
  explicit StepRoad(const StepSpec& spec);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  double max_height(double x0, double x1, double y0, double y1, double t) const override;

  const StepSpec& spec() const { return spec_; }

 private:
  StepSpec spec_;
};

// --- drum ----------------------------------------------------------------------------------

/// A cleat fixed on a drum's surface. Its profile is a cleat's f(u) (see CleatSpec) over the arc
/// coordinate u = R (phi - phi_c) on the drum surface, raised radially: the cleat fills
/// R <= r <= R + f(u). Width and edge are arc lengths on the drum surface.
struct DrumCleat {
  /// width [m] (arc) > 0 and <= R, height [m] > 0 and <= R/2, profile, edge [m] (arc) as for a
  /// cleat: 0 <= edge <= width/2, for round also edge <= height
  Cleat cleat;
  double angle_rad = 0.0;  ///< [rad] phi_0, angular position of its centre at t = 0 (see DrumSpec)
  bool operator==(const DrumCleat&) const = default;
};

/// A rotating drum (a test rig's road wheel) below the tire, its axis along y, its top at z = 0,
/// x = x_m; its centre is at (x_m, -R).
///
/// Angles phi are measured at the centre from the top, positive towards -x: a point at angle phi
/// and radius r is at x = x_m - r sin(phi), z = r cos(phi) - R. The drum turns at
/// Omega = v_s / R [rad/s], so a material point's angle grows as phi_0 + Omega t, and at the top
/// the surface moves at (-v_s, 0, 0). This is a rolling road: a positive surface speed carries
/// the top surface backwards (-x), as the road moves relative to a vehicle driving forward (+x),
/// so a tire standing on the drum rolls as if it drove forward at v_s. A cleat at phi_0 < 0
/// (x > x_m) comes towards the top and reaches it at t = -phi_0 / Omega.
///
/// The surface is r = rho(phi) = R + max_k f_k(R (phi - phi_k(t))), phi_k(t) = phi_0k + Omega t.
/// The height at x is the top of that solid on the vertical line there (exact, by a safeguarded
/// Newton iteration on the flanks); for a bare drum z = sqrt(R^2 - (x - x_m)^2) - R. For
/// |x - x_m| >= R the drum is out of reach and the height is -R (the axis level; a tire never
/// gets there). The surface velocity is that of the rigid drum, Omega x r:
///   v = Omega (-(z + R), 0, x - x_m)
/// at a surface point (x, z); zero out of reach.
struct DrumSpec {
  double radius_m = 0.0;           ///< [m] R > 0
  double surface_speed_mps = 0.0;  ///< [m/s] v_s, any sign; positive moves the top towards -x
  double x_m = 0.0;                ///< [m] x of the top (and the axis)
  std::vector<DrumCleat> cleats;   ///< cleats on the drum, any number (may overlap)
  double friction_scale = 1.0;     ///< [-] >= 0, drum and cleats
  bool operator==(const DrumSpec&) const = default;
};

/// Checks a drum: radius > 0, every cleat as check_cleat_spec() plus width <= R and
/// height <= R/2, friction scale >= 0, all finite. Cleat fields are "cleats[k].width" etc.
std::optional<RoadSpecIssue> check_drum_spec(const DrumSpec& spec);

/// A rotating drum with cleats (time dependent). Normals are the outward normal of the polar
/// curve rho(phi), n ~ rho e_r - rho' e_phi (e_r = (-sin phi, 0, cos phi),
/// e_phi = (-cos phi, 0, -sin phi)); on a cleat's radial side facing the top it is -e_phi; at
/// corners (0, 0, 1). max_height bounds the solid by annular sectors: exact on the bare drum and
/// the cleat plateaus; on flanks, cut into kDrumFlankPieces pieces by height, about
/// delta / cos(phi) above the true maximum, delta = (height or rounding radius) /
/// kDrumFlankPieces (the tests allow twice that).
class DrumRoad final : public Road {
 public:
  /// pieces a cleat flank is cut into for max_height (see above)
  static constexpr int kDrumFlankPieces = 16;

  /// Throws InputError if the spec breaks a rule of check_drum_spec().
  explicit DrumRoad(const DrumSpec& spec);
  /// radius_m [m] R > 0, surface_speed_mps [m/s] v_s, cleats on the drum; the top at x = x_m [m].
  DrumRoad(double radius_m, double surface_speed_mps, std::vector<DrumCleat> cleats = {},
           double x_m = 0.0, double friction_scale = 1.0);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  double max_height(double x0, double x1, double y0, double y1, double t) const override;

  /// [rad/s] Omega = v_s / R: the rate at which every material angle phi grows.
  double angular_speed_radps() const { return omega_; }
  /// [rad] phi_k(t) = phi_0k + Omega t of cleat k at time t [s] (not wrapped).
  double cleat_angle_rad(std::size_t k, double t) const;
  const DrumSpec& spec() const { return spec_; }

 private:
  struct Top;  // the top point found on a vertical line
  Top top(double x, double t) const;

  DrumSpec spec_;
  double omega_ = 0.0;
};

// --- four-post plate -----------------------------------------------------------------------

/// How a four-post rig's plate moves.
enum class PlateMotion {
  kSine,   ///< z(t) = z_0 + A sin(2 pi f t + psi)
  kTable,  ///< z(t) piecewise linear through (t_i, z_i), held at the end values outside
};

/// A flat plate (one post of a four-post rig) under the tire, its height z(t) a function of time
/// only. The surface velocity is the plate's: (0, 0, dz/dt), dz/dt = 2 pi f A cos(2 pi f t + psi)
/// for a sine; for a table the slope of the segment [t_i, t_i+1) holding t (the later segment at a
/// knot), and 0 before the first and from the last time on.
struct FourPostSpec {
  PlateMotion motion = PlateMotion::kSine;
  double offset_m = 0.0;      ///< [m] z_0 (sine)
  double amplitude_m = 0.0;   ///< [m] A >= 0 (sine)
  double frequency_hz = 0.0;  ///< [Hz] f > 0 (sine)
  double phase_rad = 0.0;     ///< [rad] psi (sine)
  std::vector<double> time_s;    ///< [s] t_i, at least two, strictly increasing (table)
  std::vector<double> height_m;  ///< [m] z_i at t_i, as many as time_s (table)
  double friction_scale = 1.0;   ///< [-] >= 0
  bool operator==(const FourPostSpec&) const = default;
};

/// Checks a plate: for a sine amplitude >= 0 and frequency > 0; for a table at least two rows,
/// equal lengths, strictly increasing times; friction scale >= 0; all finite.
std::optional<RoadSpecIssue> check_four_post_spec(const FourPostSpec& spec);

/// A four-post plate: level, normal (0, 0, 1), height and max_height z(t), vertical velocity.
class FourPostRoad final : public Road {
 public:
  /// Throws InputError if the spec breaks a rule of check_four_post_spec().
  explicit FourPostRoad(const FourPostSpec& spec);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  double max_height(double x0, double x1, double y0, double y1, double t) const override;

  /// [m] z(t) at time t [s].
  double plate_height(double t) const;
  /// [m/s] dz/dt at time t [s] (see FourPostSpec).
  double plate_velocity(double t) const;
  const FourPostSpec& spec() const { return spec_; }

 private:
  FourPostSpec spec_;
};

// --- grid ----------------------------------------------------------------------------------

/// Heights on a rectilinear grid: z_m[i * y_m.size() + j] [m] at (x_m[i], y_m[j]) [m]. Both axes
/// strictly increasing with at least two values (the spacing need not be uniform).
struct RoadGrid {
  std::vector<double> x_m;  ///< [m] x_i, strictly increasing
  std::vector<double> y_m;  ///< [m] y_j, strictly increasing
  std::vector<double> z_m;  ///< [m] heights, row i (one x) after row i - 1
  bool operator==(const RoadGrid&) const = default;
};

/// What a grid road is outside its grid.
enum class GridOutside {
  kEdge,  ///< the nearest edge value: (x, y) clamped into the grid, so flat outwards
  kZero,  ///< the road plane z = 0
};

/// Reads a grid CSV file (docs/roads.md), all values plain numbers in metres:
///   x\y, y_0, y_1, ...           header: any label, then the y values
///   x_0, z_00, z_01, ...         one row per x: x, then the heights at y_0, y_1, ...
/// Cells are separated by commas (spaces around them are ignored); empty lines and lines
/// starting with '#' are skipped. Errors are InputErrors at file, line and column, with the key
/// "y[j]", "x[i]" or "z[i][j]" of the offending cell, saying what was expected and found.
RoadGrid read_road_grid_csv(const std::string& path);
/// The same from text; `label` stands for the file name in messages.
RoadGrid parse_road_grid_csv(const std::string& text, const std::string& label);

/// A grid road as a road file describes it.
struct GridSpec {
  /// the CSV file; read_road_file() takes a relative `file:` relative to the road file's folder
  /// and keeps it here made absolute
  std::string path;
  GridOutside outside = GridOutside::kEdge;
  double friction_scale = 1.0;  ///< [-] >= 0
  RoadGrid grid;                ///< the heights read from `path` (empty: make_road reads it)
  bool operator==(const GridSpec&) const = default;
};

/// A road from a height grid, bilinear in each cell:
///   z = (1-s)(1-r) z_00 + s (1-r) z_10 + (1-s) r z_01 + s r z_11,
///   s = (x - x_i)/(x_i+1 - x_i), r = (y - y_j)/(y_j+1 - y_j),
/// normal (-z_x, -z_y, 1)/|.| from the bilinear gradient (on a grid line, of the cell above it).
/// max_height is exact: a bilinear function takes its maximum over a rectangle at its corners, so
/// the maximum over a box is that over the grid nodes inside it (from a max-pyramid, O(log n)
/// levels with pruning) and over the box edges' crossings with the grid lines (plus a rounding
/// guard of a few ulps).
class GridRoad final : public Road {
 public:
  /// Throws InputError if the grid is not a valid RoadGrid or friction_scale < 0.
  explicit GridRoad(RoadGrid grid, GridOutside outside = GridOutside::kEdge, double friction_scale = 1.0);

  RoadSample sample(double x, double y, double t) const override;
  double height(double x, double y, double t) const override;
  double max_height(double x0, double x1, double y0, double y1, double t) const override;

  const RoadGrid& grid() const { return grid_; }
  GridOutside outside() const { return outside_; }

 private:
  // the cell index i of [v_i, v_i+1) holding v (the last cell holds the far edge)
  static std::size_t cell(const std::vector<double>& axis, double v);
  // height and, if wanted, gradient at a point inside the grid's extent (clamped by the caller)
  double bilinear(double x, double y, double* zx, double* zy) const;
  // the same in the known cell (i, j)
  double bilinear_in(std::size_t i, std::size_t j, double x, double y, double* zx, double* zy) const;
  // the maximum over nodes [i0, i1] x [j0, j1] (inclusive) from the pyramid
  double node_max(std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1) const;
  void node_max_visit(std::size_t level, std::size_t a, std::size_t b, std::size_t i0, std::size_t i1,
                      std::size_t j0, std::size_t j1, double* best) const;

  RoadGrid grid_;
  GridOutside outside_;
  double friction_scale_;
  double guard_m_ = 0.0;  // rounding guard of max_height
  // level l holds maxima over blocks of 2^l x 2^l nodes; level 0 is the grid itself
  struct Level {
    std::size_t nx = 0, ny = 0;
    std::vector<double> z;
  };
  std::vector<Level> pyramid_;
};

// --- specs, files and factories ------------------------------------------------------------

/// Any road a SPEC or a road file can describe.
using RoadSpec = std::variant<FlatRoadSpec, CleatSpec, PlankSpec, PotholeSpec, SineSpec, StepSpec,
                              DrumSpec, FourPostSpec, GridSpec>;

/// The road file's type of a spec: "flat", "cleat", "plank", "pothole", "sine", "step", "drum",
/// "four_post", "grid".
std::string road_type_name(const RoadSpec& spec);

/// Reads a strict road YAML file (docs/roads.md), `type:` one of
///   flat       [height, friction_scale]
///   cleat      width, height, [profile, edge, angle, x, y, length, friction_scale]
///   plank      height, length, [ramp, x, y, angle, friction_scale]
///   pothole    depth, length, width, [x, y, chamfer, friction_scale]
///   sine       amplitude, wavelength, [x, waves, wavelength_y, y, friction_scale]
///   step       height, [x, ramp, friction_scale]
///   drum       radius, surface_speed, [x, cleats, friction_scale]; each cleat: width, height,
///              [profile, edge, angle]
///   four_post  either amplitude, frequency, [offset, phase] or table: [[t, z], ...];
///              [friction_scale]
///   grid       file, [outside: edge | zero, friction_scale]
/// Plain numbers are SI (m, s, rad, m/s, Hz); units are allowed ("20 mm", "45 deg", "80 km/h").
/// Unknown keys, missing keys, wrong units and broken rules are InputErrors with file, line,
/// column and key path; a grid's CSV is read here too, with its errors at the CSV file.
RoadSpec read_road_file(const std::string& path);
/// The same from text; `label` stands for the file name in messages (and its folder is the one a
/// grid's relative `file:` is taken from).
RoadSpec read_road_string(const std::string& text, const std::string& label);

/// A road file that read_road_string() reads back as the same spec: every key of the spec's
/// type (absent optional ones left out), plain SI numbers with round-trip precision; a grid
/// writes its path, not its heights.
std::string write_road_string(const RoadSpec& spec);

/// A text is a road file if it ends in ".yaml" or ".yml" or names an existing file; else a SPEC.
RoadSpec read_road_spec_or_file(const std::string& text);

/// Builds the road a spec describes (checks it first).
std::unique_ptr<Road> make_road(const CleatSpec& spec);
std::unique_ptr<Road> make_road(const FlatRoadSpec& spec);
std::unique_ptr<Road> make_road(const PlankSpec& spec);
std::unique_ptr<Road> make_road(const PotholeSpec& spec);
std::unique_ptr<Road> make_road(const SineSpec& spec);
std::unique_ptr<Road> make_road(const StepSpec& spec);
std::unique_ptr<Road> make_road(const DrumSpec& spec);
std::unique_ptr<Road> make_road(const FourPostSpec& spec);
/// Reads spec.path if spec.grid is empty.
std::unique_ptr<Road> make_road(const GridSpec& spec);
std::unique_ptr<Road> make_road(const RoadSpec& spec);

/// read_road_file() then make_road().
std::unique_ptr<Road> load_road_file(const std::string& path);
/// read_road_spec_or_file() then make_road(): what a command-line road option accepts.
std::unique_ptr<Road> road_from_spec_or_file(const std::string& text);

}  // namespace ftire
