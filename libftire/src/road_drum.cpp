// The rotating drum of ftire/road.h (docs/roads.md, "Drum").
//
// Polar coordinates about the drum axis: a point at angle phi (from the top, positive towards
// -x) and radius r is at x = x_c - r sin(phi), z = r cos(phi) - R. With sigma = x_c - x the
// vertical line through x holds the points r sin(phi) = sigma, at height z = sigma cot(phi) - R,
// which falls as |phi| grows. The solid is r <= rho(phi), so the top point on the line is at the
// smallest |phi| (same sign as sigma) where the surface reaches the line:
//     X(phi) = rho(phi) sin(phi) >= sigma.
// For sigma > 0 (sigma < 0 is mirrored) we search phi in (0, phi_d], phi_d = asin(sigma / R) the
// bare drum's answer, piece by piece over each cleat: on a cleat's near flank and plateau X rises
// with phi (rho and sin both rise); on its far flank X' = R f'(u) sin(phi) + rho cos(phi) falls
// strictly (each term does), so X rises to one maximum and falls. Each piece thus holds at most
// one first crossing, found in closed form on the plateau (rho = R + H) and by safeguarded Newton
// on the flanks.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "ftire/error.h"
#include "ftire/road.h"
#include "ftire/units.h"

namespace ftire {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kInf = std::numeric_limits<double>::infinity();

// an angle in (-pi, pi]
double wrap(double a) { return a - 2.0 * kPi * std::round(a / (2.0 * kPi)); }

// a cleat's profile f(u) [m] over the arc coordinate u [m] and df/du, closed at |u| = b (as
// CleatRoad's); df/du is infinite where a rounded corner meets its vertical side
double profile(const Cleat& c, double u, double* dfdu) {
  const double b = 0.5 * c.width, h = c.height, e = c.profile == CleatProfile::kRect ? 0.0 : c.edge;
  const double a = std::abs(u), side = u < 0.0 ? -1.0 : 1.0;
  *dfdu = 0.0;
  if (a > b) return 0.0;
  if (a <= b - e || e == 0.0) return h;
  if (c.profile == CleatProfile::kTrapezoid) {
    *dfdu = -side * h / e;
    return h * (b - a) / e;
  }
  const double d = a - (b - e), root = std::sqrt(std::max(0.0, e * e - d * d));
  *dfdu = root > 0.0 ? -side * d / root : -side * kInf;
  return h - e + root;
}

// the first point where an increasing g reaches 0 on [a, b], g(a) < 0 <= g(b): Newton steps,
// kept inside the shrinking bracket, else bisection
template <class G>
double solve_increasing(const G& g, double a, double b) {
  double x = 0.5 * (a + b);
  for (int it = 0; it < 200; ++it) {
    double dg = 0.0;
    const double v = g(x, &dg);
    if (v >= 0.0) b = x;
    else a = x;
    if (b - a <= 2.0 * kEps * std::abs(b)) break;
    double next = x - v / dg;
    if (!(std::isfinite(next) && next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) <= kEps * std::abs(x)) {
      x = next;
      break;
    }
    x = next;
  }
  return x;
}

// the maximum of z = r cos(phi) - R [m] over the annular sector phi in [pa, pb], R <= r <= rho_m
// within the strip sigma = r sin(phi) in [s0, s1]; -inf if they miss each other. On a vertical
// line the sector's top is on its outer arc or on a radial side, so those are the candidates.
double sector_max(double R, double pa, double pb, double rho_m, double s0, double s1) {
  pa = std::max(pa, -0.5 * kPi);
  pb = std::min(pb, 0.5 * kPi);
  if (pa > pb || s0 > s1) return -kInf;
  double best = -kInf;
  // the outer arc: rho_m sin(phi) in [s0, s1], nearest phi = 0 is highest
  if (s0 <= rho_m && s1 >= -rho_m) {
    const double lo = std::max(pa, std::asin(std::max(-1.0, s0 / rho_m)));
    const double hi = std::min(pb, std::asin(std::min(1.0, s1 / rho_m)));
    if (lo <= hi) best = std::max(best, rho_m * std::cos(std::clamp(0.0, lo, hi)));
  }
  // the radial sides: the largest r on them within the strip
  for (double p : {pa, pb}) {
    const double sp = std::sin(p);
    double r_lo = R, r_hi = rho_m;
    if (sp > 0.0) r_lo = std::max(r_lo, s0 / sp), r_hi = std::min(r_hi, s1 / sp);
    else if (sp < 0.0) r_lo = std::max(r_lo, s1 / sp), r_hi = std::min(r_hi, s0 / sp);
    else if (s0 > 0.0 || s1 < 0.0) continue;
    if (r_lo <= r_hi) best = std::max(best, r_hi * std::cos(p));
  }
  return best - R;
}

}  // namespace

std::optional<RoadSpecIssue> check_drum_spec(const DrumSpec& s) {
  auto issue = [](const std::string& field, const std::string& expected, double found) {
    return std::optional<RoadSpecIssue>(RoadSpecIssue{field, expected, format_number(found)});
  };
  if (!std::isfinite(s.radius_m) || !(s.radius_m > 0.0)) return issue("radius", "a radius > 0 m", s.radius_m);
  if (!std::isfinite(s.surface_speed_mps)) return issue("surface_speed", "a finite speed", s.surface_speed_mps);
  if (!std::isfinite(s.x_m)) return issue("x", "a finite position", s.x_m);
  for (std::size_t k = 0; k < s.cleats.size(); ++k) {
    const std::string at = "cleats[" + std::to_string(k) + "].";
    const DrumCleat& c = s.cleats[k];
    CleatSpec as_bar;
    as_bar.cleat = c.cleat;
    if (auto i = check_cleat_spec(as_bar)) return RoadSpecIssue{at + i->field, i->expected, i->found};
    // narrow and low against the drum, so that a cleat's span stays far from the drum's bottom
    if (c.cleat.width > s.radius_m)
      return issue(at + "width", "a width of at most the drum radius (" + format_number(s.radius_m) + " m)", c.cleat.width);
    if (c.cleat.height > 0.5 * s.radius_m)
      return issue(at + "height", "a height of at most half the drum radius (" + format_number(0.5 * s.radius_m) + " m)",
                   c.cleat.height);
    if (!std::isfinite(c.angle_rad)) return issue(at + "angle", "a finite angle", c.angle_rad);
  }
  if (!std::isfinite(s.friction_scale) || !(s.friction_scale >= 0.0))
    return issue("friction_scale", "a friction scale >= 0", s.friction_scale);
  return std::nullopt;
}

struct DrumRoad::Top {
  double z = 0.0;                                     // [m] height
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit normal
  bool reach = true;                                  // |x - x_c| < R
};

DrumRoad::DrumRoad(const DrumSpec& spec) : spec_(spec) {
  if (auto i = check_drum_spec(spec)) throw InputError(SourceLocation{}, "drum." + i->field, i->expected, i->found);
  // a rect cleat ignores its edge (as CleatRoad does)
  for (auto& c : spec_.cleats)
    if (c.cleat.profile == CleatProfile::kRect) c.cleat.edge = 0.0;
  omega_ = spec_.surface_speed_mps / spec_.radius_m;
}

DrumRoad::DrumRoad(double radius_m, double surface_speed_mps, std::vector<DrumCleat> cleats, double x_m,
                   double friction_scale)
    : DrumRoad(DrumSpec{radius_m, surface_speed_mps, x_m, std::move(cleats), friction_scale}) {}

double DrumRoad::cleat_angle_rad(std::size_t k, double t) const {
  assert(k < spec_.cleats.size());
  return spec_.cleats[k].angle_rad + omega_ * t;
}

DrumRoad::Top DrumRoad::top(double x, double t) const {
  const double R = spec_.radius_m;
  const double dx = x - spec_.x_m;
  Top top;
  if (!(std::abs(dx) < R)) {
    top.z = -R;  // out of reach: the axis level
    top.reach = false;
    return top;
  }
  // sigma >= 0 after mirroring; mirrored cleat angles, and the normal's x flipped back at the end
  const bool mirror = dx > 0.0;
  const double sigma = std::abs(dx);
  const double flip = mirror ? -1.0 : 1.0;
  // the outward normal of r = rho(phi) in (x, z): rho e_r - rho' e_phi with e_r = (-sin, cos),
  // e_phi = (-cos, -sin), rho' = R f'(u)
  auto smooth_normal = [&](double phi, double rho, double drho) {
    const double s = std::sin(phi), c = std::cos(phi);
    if (!std::isfinite(drho)) return Eigen::Vector3d(flip * (drho > 0.0 ? c : -c), 0.0, drho > 0.0 ? s : -s);
    return Eigen::Vector3d(flip * (-rho * s + drho * c), 0.0, rho * c + drho * s).normalized();
  };

  if (sigma == 0.0) {
    // the line through the axis: the top is rho(0)
    double f_best = 0.0, df_best = 0.0;
    for (std::size_t k = 0; k < spec_.cleats.size(); ++k) {
      double df = 0.0;
      const double f = profile(spec_.cleats[k].cleat, R * wrap(-cleat_angle_rad(k, t)), &df);
      if (f > f_best) f_best = f, df_best = df;
    }
    top.z = f_best;
    if (f_best > 0.0) top.normal = smooth_normal(0.0, R + f_best, R * df_best);
    return top;
  }

  // the bare drum: z = sqrt(R^2 - sigma^2) - R, written without cancellation
  const double root = std::sqrt(R * R - sigma * sigma);
  double phi_best = std::asin(sigma / R);
  top.z = -sigma * sigma / (R + root);
  top.normal = Eigen::Vector3d(-flip * sigma / R, 0.0, root / R);

  for (std::size_t k = 0; k < spec_.cleats.size(); ++k) {
    const Cleat& c = spec_.cleats[k].cleat;
    const double pk = flip * wrap(cleat_angle_rad(k, t));
    const double b = 0.5 * c.width, e = c.profile == CleatProfile::kRect ? 0.0 : c.edge;
    // pieces in order of phi: near flank, plateau, far flank (the flanks empty for a rect)
    const double near0 = pk - b / R, plat0 = pk - (b - e) / R, plat1 = pk + (b - e) / R, far1 = pk + b / R;
    for (int piece = 0; piece < 3; ++piece) {
      if (piece != 1 && e == 0.0) continue;
      const double pa = piece == 0 ? near0 : piece == 1 ? plat0 : plat1;
      const double pb = piece == 0 ? plat0 : piece == 1 ? plat1 : far1;
      const double lo = std::max(pa, 0.0), hi = std::min(pb, phi_best);
      if (!(lo <= hi) || !(lo < phi_best)) continue;
      // rho = R + f and d rho / d phi on this piece; a flank's arc distance from the cleat centre
      // is clamped to the flank, so that rounding never moves a point to a neighbouring piece
      auto rho_of = [&](double phi, double* drho) {
        if (piece == 1) {
          *drho = 0.0;
          return R + c.height;
        }
        const double side = piece == 0 ? -1.0 : 1.0;  // u < 0 on the near flank
        double dfdu = 0.0;
        const double a = std::clamp(side * R * (phi - pk), b - e, b);
        const double f = profile(c, side * a, &dfdu);
        *drho = R * dfdu;
        return R + f;
      };
      // g = X(phi) - sigma and dg/dphi
      auto g = [&](double phi, double* dg) {
        double drho = 0.0;
        const double rho = rho_of(phi, &drho);
        const double s = std::sin(phi);
        *dg = drho * s + rho * std::cos(phi);
        return rho * s - sigma;
      };
      double dg = 0.0;
      const double g_lo = g(lo, &dg);
      if (g_lo >= 0.0) {
        // the surface passes the line already where the piece starts: it meets the radial side
        // facing the top (a jump of rho), at z = sigma cot(phi) - R with normal -e_phi
        if (lo > 0.0) {
          phi_best = lo;
          top.z = sigma * std::cos(lo) / std::sin(lo) - R;
          top.normal = g_lo > 0.0 ? Eigen::Vector3d(flip * std::cos(lo), 0.0, std::sin(lo)) : Eigen::Vector3d::UnitZ();
        }
        break;  // later pieces lie at larger phi
      }
      if (piece == 1) {
        // the plateau, rho = R + H: sigma = rho sin(phi) in closed form
        const double rho = R + c.height;
        if (sigma > rho * std::sin(hi)) continue;
        const double q = std::sqrt(rho * rho - sigma * sigma);
        phi_best = std::max(lo, std::asin(sigma / rho));
        top.z = q - R;
        top.normal = Eigen::Vector3d(-flip * sigma / rho, 0.0, q / rho);
        break;
      }
      double end = hi;
      if (piece == 2) {
        // X rises to one maximum on the far flank: find it by bisection on X'
        double d_lo = 0.0, d_hi = 0.0;
        g(lo, &d_lo);
        g(hi, &d_hi);
        if (d_lo <= 0.0) continue;  // falling from the start, where g < 0
        if (d_hi < 0.0) {
          double a = lo, z = hi;
          for (int it = 0; it < 200 && z - a > 2.0 * kEps * std::abs(z); ++it) {
            const double m = 0.5 * (a + z);
            double dm = 0.0;
            g(m, &dm);
            (dm > 0.0 ? a : z) = m;
          }
          end = a;
        }
      }
      if (g(end, &dg) < 0.0) continue;
      const double phi = solve_increasing(g, lo, end);
      double drho = 0.0;
      const double rho = rho_of(phi, &drho);
      phi_best = phi;
      top.z = rho * std::cos(phi) - R;
      top.normal = smooth_normal(phi, rho, drho);
      break;
    }
  }
  return top;
}

RoadSample DrumRoad::sample(double x, double, double t) const {
  const Top tp = top(x, t);
  RoadSample r;
  r.height_m = tp.z;
  r.normal = tp.normal;
  r.friction_scale = spec_.friction_scale;
  // the rigid drum's velocity Omega x r at the surface point (x, z): (-(z + R), 0, x - x_c) Omega
  if (tp.reach) r.surface_velocity_mps = omega_ * Eigen::Vector3d(-(tp.z + spec_.radius_m), 0.0, x - spec_.x_m);
  return r;
}

double DrumRoad::height(double x, double, double t) const { return top(x, t).z; }

double DrumRoad::max_height(double x0, double x1, double, double, double t) const {
  const double R = spec_.radius_m;
  // sigma = x_c - x over the box, clipped to where the drum is within reach
  const double s0 = spec_.x_m - x1, s1 = spec_.x_m - x0;
  const double m = s0 <= 0.0 && s1 >= 0.0 ? 0.0 : std::min(std::abs(s0), std::abs(s1));
  if (!(m < R)) return -R;
  const double c0 = std::max(s0, -R), c1 = std::min(s1, R);
  // the bare drum, exact: its height falls with |sigma|
  double best = -m * m / (R + std::sqrt(R * R - m * m));
  double h_max = 0.0;
  for (std::size_t k = 0; k < spec_.cleats.size(); ++k) {
    const Cleat& c = spec_.cleats[k].cleat;
    h_max = std::max(h_max, c.height);
    const double pk = wrap(cleat_angle_rad(k, t));
    const double b = 0.5 * c.width, e = c.profile == CleatProfile::kRect ? 0.0 : c.edge;
    const double beta = b / R;
    // the whole cleat at full height first: most boxes end here
    if (sector_max(R, pk - beta, pk + beta, R + c.height, c0, c1) <= best) continue;
    // the plateau exactly, each flank cut into pieces by height; a piece is bounded by its
    // highest radius, so it overshoots by about the height it spans
    best = std::max(best, sector_max(R, pk - (b - e) / R, pk + (b - e) / R, R + c.height, c0, c1));
    if (e == 0.0) continue;
    // the angles a point of the strip at a radius in [R, R + H] can have: pieces outside are
    // skipped without trigonometry
    const double w_lo = std::asin(std::clamp(c0 / (c0 >= 0.0 ? R + c.height : R), -1.0, 1.0));
    const double w_hi = std::asin(std::clamp(c1 / (c1 >= 0.0 ? R : R + c.height), -1.0, 1.0));
    auto piece = [&](double pa, double pb, double rho_m) {
      if (pb >= w_lo && pa <= w_hi) best = std::max(best, sector_max(R, pa, pb, rho_m, c0, c1));
    };
    const int n = kDrumFlankPieces;
    for (int j = 0; j < n; ++j) {
      // arc distances |u| in [u_in, u_out] from the centre, and the piece's highest f
      double u_in, u_out, f_top;
      if (c.profile == CleatProfile::kTrapezoid) {
        u_out = b - e * j / n;
        u_in = b - e * (j + 1) / n;
        f_top = c.height * (j + 1) / n;
      } else {
        // the rounded corner: f = H - e + sqrt(e^2 - d^2) rises by e/n per piece
        const double q0 = static_cast<double>(j) / n, q1 = static_cast<double>(j + 1) / n;
        u_out = b - e + e * std::sqrt(std::max(0.0, 1.0 - q0 * q0));
        u_in = b - e + e * std::sqrt(std::max(0.0, 1.0 - q1 * q1));
        f_top = c.height - e + e * q1;
      }
      piece(pk - u_out / R, pk - u_in / R, R + f_top);
      piece(pk + u_in / R, pk + u_out / R, R + f_top);
    }
  }
  // the heights come from asin, square roots and Newton roots: a guard far below any tire's
  // resolution keeps the bound above them
  return best + 1e-12 * (R + h_max);
}

}  // namespace ftire
