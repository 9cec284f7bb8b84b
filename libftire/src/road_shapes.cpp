// The closed-form roads of ftire/road.h: plank, pot-hole, sine, step and the four-post plate
// (docs/roads.md). Each is immutable; every query is const and pure.
#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <string>

#include "ftire/error.h"
#include "ftire/road.h"
#include "ftire/units.h"

namespace ftire {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();

std::optional<RoadSpecIssue> issue(const std::string& field, const std::string& expected, double found) {
  return RoadSpecIssue{field, expected, format_number(found)};
}

bool finite_all(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

std::optional<RoadSpecIssue> check_friction(double friction_scale) {
  if (!std::isfinite(friction_scale) || !(friction_scale >= 0.0))
    return issue("friction_scale", "a friction scale >= 0", friction_scale);
  return std::nullopt;
}

[[noreturn]] void throw_issue(const std::string& road, const RoadSpecIssue& i) {
  throw InputError(SourceLocation{}, road + "." + i.field, i.expected, i.found);
}

Eigen::Vector3d unit_normal(double zx, double zy) { return Eigen::Vector3d(-zx, -zy, 1.0).normalized(); }

// sin(2 pi f) and cos(2 pi f), with f reduced to [-1/4, 1/4] about the nearest multiple h/2 of
// 1/2: half-integer f give exact zeros of the sine, and large f keep their accuracy. The
// reduction f - h/2 is exact (Sterbenz) since h/2 lies within a factor 2 of f or h = 0.
void sin_cos_turns(double f, double* s, double* c) {
  const double h = std::round(2.0 * f);
  const double a = kTwoPi * (f - 0.5 * h);
  double sa = std::sin(a), ca = std::cos(a);
  if (std::fmod(h, 2.0) != 0.0) sa = -sa, ca = -ca;  // shifted by pi
  *s = sa;
  *c = ca;
}

struct Interval {
  double lo, hi;
};

// the range of sin(2 pi f) (or cos(2 pi f)) over f in [f0, f1]: the ends, and +1 / -1 where a
// crest / trough lies inside (crests of the sine at f = m + 1/4, of the cosine at f = m)
Interval wave_range(double f0, double f1, bool cosine) {
  if (f1 - f0 >= 1.0) return {-1.0, 1.0};
  double s0, c0, s1, c1;
  sin_cos_turns(f0, &s0, &c0);
  sin_cos_turns(f1, &s1, &c1);
  const double v0 = cosine ? c0 : s0, v1 = cosine ? c1 : s1;
  Interval r{std::min(v0, v1), std::max(v0, v1)};
  const double crest = cosine ? 0.0 : 0.25, trough = crest + 0.5;
  if (std::ceil(f0 - crest) + crest <= f1) r.hi = 1.0;
  if (std::ceil(f0 - trough) + trough <= f1) r.lo = -1.0;
  return r;
}

}  // namespace

// --- plank ---------------------------------------------------------------------------------

std::optional<RoadSpecIssue> check_plank_spec(const PlankSpec& s) {
  if (!std::isfinite(s.height_m) || !(s.height_m > 0.0)) return issue("height", "a height > 0 m", s.height_m);
  if (!std::isfinite(s.length_m) || !(s.length_m > 0.0)) return issue("length", "a length > 0 m", s.length_m);
  if (!std::isfinite(s.ramp_m) || !(s.ramp_m >= 0.0)) return issue("ramp", "a ramp length >= 0 m", s.ramp_m);
  if (!std::isfinite(s.x_m)) return issue("x", "a finite position", s.x_m);
  if (!std::isfinite(s.y_m)) return issue("y", "a finite position", s.y_m);
  if (!std::isfinite(s.angle_rad)) return issue("angle", "a finite angle", s.angle_rad);
  return check_friction(s.friction_scale);
}

CleatSpec plank_as_cleat(const PlankSpec& s) {
  CleatSpec c;
  const double width = s.length_m + 2.0 * s.ramp_m;
  c.cleat = Cleat{width, s.height_m, s.ramp_m > 0.0 ? CleatProfile::kTrapezoid : CleatProfile::kRect, s.ramp_m};
  c.angle_rad = s.angle_rad;
  // the bar's centre line lies half a width beyond the leading foot line, across the bar
  c.x_m = s.x_m + 0.5 * width * std::cos(s.angle_rad);
  c.y_m = s.y_m + 0.5 * width * std::sin(s.angle_rad);
  c.friction_scale = s.friction_scale;
  return c;
}

namespace {
CleatSpec checked_plank(const PlankSpec& s) {
  if (auto i = check_plank_spec(s)) throw_issue("plank", *i);
  return plank_as_cleat(s);
}
}  // namespace

PlankRoad::PlankRoad(const PlankSpec& spec) : spec_(spec), cleat_(checked_plank(spec)) {}

RoadSample PlankRoad::sample(double x, double y, double t) const { return cleat_.sample(x, y, t); }

double PlankRoad::height(double x, double y, double t) const { return cleat_.height(x, y, t); }

double PlankRoad::max_height(double x0, double x1, double y0, double y1, double t) const {
  // at an angle the box corners' and the samples' u are rounded differently: a few ulps of H
  return cleat_.max_height(x0, x1, y0, y1, t) + 4.0 * kEps * spec_.height_m;
}

// --- pot-hole ------------------------------------------------------------------------------

std::optional<RoadSpecIssue> check_pothole_spec(const PotholeSpec& s) {
  if (!std::isfinite(s.depth_m) || !(s.depth_m > 0.0)) return issue("depth", "a depth > 0 m", s.depth_m);
  if (!std::isfinite(s.length_m) || !(s.length_m > 0.0)) return issue("length", "a length > 0 m", s.length_m);
  if (!std::isfinite(s.width_m) || !(s.width_m > 0.0)) return issue("width", "a width > 0 m", s.width_m);
  if (!std::isfinite(s.x_m)) return issue("x", "a finite position", s.x_m);
  if (!std::isfinite(s.y_m)) return issue("y", "a finite position", s.y_m);
  const double half = 0.5 * std::min(s.length_m, s.width_m);
  if (!std::isfinite(s.chamfer_m) || !(s.chamfer_m >= 0.0) || s.chamfer_m > half)
    return issue("chamfer", "a chamfer in [0, " + format_number(half) + "] m (half the smaller of length and width)",
                 s.chamfer_m);
  return check_friction(s.friction_scale);
}

PotholeRoad::PotholeRoad(const PotholeSpec& spec) : spec_(spec) {
  if (auto i = check_pothole_spec(spec)) throw_issue("pothole", *i);
}

double PotholeRoad::depth_at(double da, double db) const {
  const double d = std::min(da, db);
  if (d <= 0.0) return 0.0;  // the rim belongs to the road, the higher side
  const double c = spec_.chamfer_m;
  if (d >= c) return -spec_.depth_m;
  return -spec_.depth_m * d / c;
}

RoadSample PotholeRoad::sample(double x, double y, double) const {
  RoadSample r;
  r.friction_scale = spec_.friction_scale;
  const double dx = x - spec_.x_m, dy = y - spec_.y_m;
  const double da = 0.5 * spec_.length_m - std::abs(dx), db = 0.5 * spec_.width_m - std::abs(dy);
  r.height_m = depth_at(da, db);
  const double d = std::min(da, db), c = spec_.chamfer_m;
  // on a wall (not on its rim, foot or the diagonal corner lines, which are kinks):
  // z = -D (a - |dx|) / c has dz/dx = sign(dx) D / c, and likewise across y
  if (d > 0.0 && d < c && da != db) {
    const double g = spec_.depth_m / c;
    r.normal = da < db ? unit_normal(dx > 0.0 ? g : -g, 0.0) : unit_normal(0.0, dy > 0.0 ? g : -g);
  }
  return r;
}

double PotholeRoad::height(double x, double y, double) const {
  return depth_at(0.5 * spec_.length_m - std::abs(x - spec_.x_m), 0.5 * spec_.width_m - std::abs(y - spec_.y_m));
}

double PotholeRoad::max_height(double x0, double x1, double y0, double y1, double) const {
  // z falls with the rim distance d = min(a - |dx|, b - |dy|); over a box d is least where |dx|
  // and |dy| are largest, i.e. at a corner; subtraction, min and the profile are monotone in
  // floating point too, so the bound holds bit for bit
  const double mx = std::max(std::abs(x0 - spec_.x_m), std::abs(x1 - spec_.x_m));
  const double my = std::max(std::abs(y0 - spec_.y_m), std::abs(y1 - spec_.y_m));
  return depth_at(0.5 * spec_.length_m - mx, 0.5 * spec_.width_m - my);
}

// --- sine ----------------------------------------------------------------------------------

std::optional<RoadSpecIssue> check_sine_spec(const SineSpec& s) {
  if (!std::isfinite(s.amplitude_m) || !(s.amplitude_m > 0.0))
    return issue("amplitude", "an amplitude > 0 m", s.amplitude_m);
  if (!std::isfinite(s.wavelength_m) || !(s.wavelength_m > 0.0))
    return issue("wavelength", "a wavelength > 0 m", s.wavelength_m);
  if (!std::isfinite(s.x_m)) return issue("x", "a finite position", s.x_m);
  if (s.waves && (!std::isfinite(*s.waves) || !(*s.waves > 0.0) || 2.0 * *s.waves != std::round(2.0 * *s.waves)))
    return issue("waves", "a number of waves > 0 that is a multiple of 0.5 (so the train ends at z = 0)", *s.waves);
  if (s.wavelength_y_m && (!std::isfinite(*s.wavelength_y_m) || !(*s.wavelength_y_m > 0.0)))
    return issue("wavelength_y", "a wavelength > 0 m", *s.wavelength_y_m);
  if (!std::isfinite(s.y_m)) return issue("y", "a finite position", s.y_m);
  return check_friction(s.friction_scale);
}

SineRoad::SineRoad(const SineSpec& spec) : spec_(spec) {
  if (auto i = check_sine_spec(spec)) throw_issue("sine", *i);
}

RoadSample SineRoad::sample(double x, double y, double) const {
  RoadSample r;
  r.friction_scale = spec_.friction_scale;
  // f and g count waves (turns) along x and y: z = A sin(2 pi f) cos(2 pi g)
  const double f = (x - spec_.x_m) / spec_.wavelength_m;
  if (f < 0.0 || (spec_.waves && f > *spec_.waves)) return r;
  double sx, cx, sy = 0.0, cy = 1.0;
  sin_cos_turns(f, &sx, &cx);
  if (spec_.wavelength_y_m) sin_cos_turns((y - spec_.y_m) / *spec_.wavelength_y_m, &sy, &cy);
  const double a = spec_.amplitude_m;
  r.height_m = a * sx * cy;
  // the start and end of the train are kinks
  if (f > 0.0 && !(spec_.waves && f == *spec_.waves)) {
    const double zx = a * (kTwoPi / spec_.wavelength_m) * cx * cy;
    const double zy = spec_.wavelength_y_m ? -a * sx * (kTwoPi / *spec_.wavelength_y_m) * sy : 0.0;
    r.normal = unit_normal(zx, zy);
  }
  return r;
}

double SineRoad::height(double x, double y, double) const {
  const double f = (x - spec_.x_m) / spec_.wavelength_m;
  if (f < 0.0 || (spec_.waves && f > *spec_.waves)) return 0.0;
  double sx, cx, sy = 0.0, cy = 1.0;
  sin_cos_turns(f, &sx, &cx);
  if (spec_.wavelength_y_m) sin_cos_turns((y - spec_.y_m) / *spec_.wavelength_y_m, &sy, &cy);
  return spec_.amplitude_m * sx * cy;
}

double SineRoad::max_height(double x0, double x1, double y0, double y1, double) const {
  const double f0 = (x0 - spec_.x_m) / spec_.wavelength_m, f1 = (x1 - spec_.x_m) / spec_.wavelength_m;
  const double end = spec_.waves ? *spec_.waves : std::numeric_limits<double>::infinity();
  const double a0 = std::max(f0, 0.0), a1 = std::min(f1, end);
  if (a0 > a1) return 0.0;  // the box misses the train: z = 0 all over it
  // z = A S(x) C(y) is separable and the box a product, so z takes exactly the products of the
  // two factors' ranges; its maximum is at a corner of the range rectangle
  Interval s = wave_range(a0, a1, false);
  if (f0 < 0.0 || f1 > end) s.lo = std::min(s.lo, 0.0), s.hi = std::max(s.hi, 0.0);  // the road beside
  Interval c{1.0, 1.0};
  if (spec_.wavelength_y_m)
    c = wave_range((y0 - spec_.y_m) / *spec_.wavelength_y_m, (y1 - spec_.y_m) / *spec_.wavelength_y_m, true);
  const double m = std::max({s.lo * c.lo, s.lo * c.hi, s.hi * c.lo, s.hi * c.hi});
  // sin and cos are faithfully rounded, not guaranteed monotone: a few ulps of A cover them
  return spec_.amplitude_m * m + 8.0 * kEps * spec_.amplitude_m;
}

// --- step ----------------------------------------------------------------------------------

std::optional<RoadSpecIssue> check_step_spec(const StepSpec& s) {
  if (!std::isfinite(s.height_m) || s.height_m == 0.0)
    return issue("height", "a step height != 0 m (negative: a step down)", s.height_m);
  if (!std::isfinite(s.x_m)) return issue("x", "a finite position", s.x_m);
  if (!std::isfinite(s.ramp_m) || !(s.ramp_m >= 0.0)) return issue("ramp", "a ramp length >= 0 m", s.ramp_m);
  return check_friction(s.friction_scale);
}

StepRoad::StepRoad(const StepSpec& spec) : spec_(spec) {
  if (auto i = check_step_spec(spec)) throw_issue("step", *i);
}

double StepRoad::height(double x, double, double) const {
  const double u = x - spec_.x_m, h = spec_.height_m, r = spec_.ramp_m;
  if (r == 0.0) {
    // a vertical step: its edge belongs to the higher side
    if (h > 0.0) return u >= 0.0 ? h : 0.0;
    return u > 0.0 ? h : 0.0;
  }
  if (u <= 0.0) return 0.0;
  if (u >= r) return h;
  return h * u / r;
}

RoadSample StepRoad::sample(double x, double y, double t) const {
  RoadSample r;
  r.friction_scale = spec_.friction_scale;
  r.height_m = height(x, y, t);
  const double u = x - spec_.x_m;
  if (spec_.ramp_m > 0.0 && u > 0.0 && u < spec_.ramp_m) r.normal = unit_normal(spec_.height_m / spec_.ramp_m, 0.0);
  return r;
}

double StepRoad::max_height(double x0, double x1, double, double, double t) const {
  // z is monotone in x (rising for H > 0), so its maximum is at one end of [x0, x1]
  return spec_.height_m > 0.0 ? height(x1, 0.0, t) : height(x0, 0.0, t);
}

// --- four-post plate -----------------------------------------------------------------------

std::optional<RoadSpecIssue> check_four_post_spec(const FourPostSpec& s) {
  if (s.motion == PlateMotion::kSine) {
    if (!std::isfinite(s.offset_m)) return issue("offset", "a finite offset", s.offset_m);
    if (!std::isfinite(s.amplitude_m) || !(s.amplitude_m >= 0.0))
      return issue("amplitude", "an amplitude >= 0 m", s.amplitude_m);
    if (!std::isfinite(s.frequency_hz) || !(s.frequency_hz > 0.0))
      return issue("frequency", "a frequency > 0 Hz", s.frequency_hz);
    if (!std::isfinite(s.phase_rad)) return issue("phase", "a finite phase", s.phase_rad);
  } else {
    if (s.time_s.size() < 2 || s.time_s.size() != s.height_m.size())
      return RoadSpecIssue{"table", "at least two rows [t, z]",
                           std::to_string(std::min(s.time_s.size(), s.height_m.size())) + " rows"};
    for (std::size_t i = 0; i < s.time_s.size(); ++i) {
      const std::string at = "table[" + std::to_string(i) + "]";
      if (!finite_all({s.time_s[i], s.height_m[i]}))
        return RoadSpecIssue{at, "a finite time and height", format_number(s.time_s[i]) + ", " + format_number(s.height_m[i])};
      if (i > 0 && !(s.time_s[i] > s.time_s[i - 1]))
        return issue(at, "a time greater than the previous row's (" + format_number(s.time_s[i - 1]) + " s)", s.time_s[i]);
    }
  }
  return check_friction(s.friction_scale);
}

FourPostRoad::FourPostRoad(const FourPostSpec& spec) : spec_(spec) {
  if (auto i = check_four_post_spec(spec)) throw_issue("four_post", *i);
}

double FourPostRoad::plate_height(double t) const {
  if (spec_.motion == PlateMotion::kSine)
    return spec_.offset_m + spec_.amplitude_m * std::sin(kTwoPi * spec_.frequency_hz * t + spec_.phase_rad);
  const auto& ts = spec_.time_s;
  const auto& zs = spec_.height_m;
  if (t <= ts.front()) return zs.front();
  if (t >= ts.back()) return zs.back();
  // the segment [t_i, t_i+1) holding t
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
  const double w = (t - ts[i]) / (ts[i + 1] - ts[i]);
  return zs[i] + w * (zs[i + 1] - zs[i]);
}

double FourPostRoad::plate_velocity(double t) const {
  if (spec_.motion == PlateMotion::kSine)
    return kTwoPi * spec_.frequency_hz * spec_.amplitude_m *
           std::cos(kTwoPi * spec_.frequency_hz * t + spec_.phase_rad);
  const auto& ts = spec_.time_s;
  if (t < ts.front() || t >= ts.back()) return 0.0;  // held at the end values
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(ts.begin(), ts.end(), t) - ts.begin()) - 1;
  return (spec_.height_m[i + 1] - spec_.height_m[i]) / (ts[i + 1] - ts[i]);
}

RoadSample FourPostRoad::sample(double, double, double t) const {
  RoadSample r;
  r.friction_scale = spec_.friction_scale;
  r.height_m = plate_height(t);
  r.surface_velocity_mps = Eigen::Vector3d(0.0, 0.0, plate_velocity(t));
  return r;
}

double FourPostRoad::height(double, double, double t) const { return plate_height(t); }

double FourPostRoad::max_height(double, double, double, double, double t) const { return plate_height(t); }

}  // namespace ftire
