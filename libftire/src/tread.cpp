// The FTire tread and contact processor (ftire/tread.h, docs/ftire-tread.md).
#include "ftire/tread.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "ftire/belt_model.h"
#include "ftire/error.h"

namespace ftire {

namespace {

// [m] a second difference of the road heights across an element's strip above this is not
// planar (steps, edges, kinks; a smooth road: h'' L^2 / 4, 1e-6 m for a 2 mm element on a road
// curved at 1 m radius)
constexpr double kStripRoughness = 1e-5;

constexpr double kPi = 3.14159265358979323846;

// Piecewise-linear table, constant beyond its ends (one knot: constant).
double table_value(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (x.empty()) return 0.0;
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const auto it = std::upper_bound(x.begin(), x.end(), at);
  const std::size_t j = static_cast<std::size_t>(it - x.begin());
  const double w = (at - x[j - 1]) / (x[j] - x[j - 1]);
  return y[j - 1] + w * (y[j] - y[j - 1]);
}

// Catmull-Rom weights of the nodes i-1, i, i+1, i+2 at s in [0, 1] and their s-derivatives.
void catmull_rom(double s, double n[4], double dn[4]) {
  const double s2 = s * s, s3 = s2 * s;
  n[0] = 0.5 * (-s3 + 2.0 * s2 - s);
  n[1] = 0.5 * (3.0 * s3 - 5.0 * s2 + 2.0);
  n[2] = 0.5 * (-3.0 * s3 + 4.0 * s2 + s);
  n[3] = 0.5 * (s3 - s2);
  dn[0] = 0.5 * (-3.0 * s2 + 4.0 * s - 1.0);
  dn[1] = 0.5 * (9.0 * s2 - 10.0 * s);
  dn[2] = 0.5 * (-9.0 * s2 + 8.0 * s + 1.0);
  dn[3] = 0.5 * (3.0 * s2 - 2.0 * s);
}

// m = T x e_y = S T in the wheel plane.
Eigen::Matrix3d normal_map() {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  s(0, 2) = -1.0;
  s(2, 0) = 1.0;
  return s;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

// The belt line at one circumferential station (segment i, fraction s): everything of an
// element's kinematics that does not depend on its lateral position. The elements of one station
// (one per contact line) share it, so it is computed once per station.
struct Station {
  int nodes[4];
  double n[4], dn[4];
  Eigen::Vector3d p;  // belt-line point, rim frame
  Eigen::Vector3d t, m, normal;
  Eigen::Vector3d u;  // dX/dbeta per unit eta: -sin(beta) e_y + cos(beta) n
  double m_norm = 0.0, beta = 0.0, kappa = 0.0, sin_beta = 0.0, cos_beta = 1.0;
  Eigen::Matrix3d dn_dt;  // dn/dT = (I - n n^T) S / |m|
};

Station station_kinematics(const BeltModel& belt, const TreadElement& e, const Eigen::VectorXd& q) {
  Station st;
  const int n_nodes = belt.node_count();
  const double r = belt.radius();
  catmull_rom(e.s, st.n, st.dn);
  const Eigen::Vector3d e_r(e.sin_theta, 0.0, e.cos_theta);
  const Eigen::Vector3d e_t(e.cos_theta, 0.0, -e.sin_theta);
  st.p = r * e_r;
  st.t = r * belt.angle_step() * e_t;
  for (int a = 0; a < 4; ++a) {
    const int k = ((e.segment - 1 + a) % n_nodes + n_nodes) % n_nodes;
    st.nodes[a] = k;
    const Eigen::Vector3d u = q.segment<3>(kBeltDofPerNode * k) - belt.reference_position(k);
    st.p += st.n[a] * u;
    st.t += st.dn[a] * u;
    st.beta += st.n[a] * q(kBeltDofPerNode * k + kBeltTorsion);
    st.kappa += st.n[a] * q(kBeltDofPerNode * k + kBeltBending);
  }
  st.m = normal_map() * st.t;
  st.m_norm = st.m.norm();
  st.normal = st.m / st.m_norm;
  st.sin_beta = std::sin(st.beta);
  st.cos_beta = std::cos(st.beta);
  st.u = -st.sin_beta * Eigen::Vector3d::UnitY() + st.cos_beta * st.normal;
  st.dn_dt = (Eigen::Matrix3d::Identity() - st.normal * st.normal.transpose()) * normal_map() /
             st.m_norm;
  return st;
}

// X = P + eta cos(beta) e_y + a n,  a = eta sin(beta) + kappa c_kappa + h.
struct Offset {
  double c_kappa = 0.0, a = 0.0;
};

Offset element_offset(const BeltModel& belt, const Station& st, const TreadElement& e) {
  Offset o;
  const double b = belt.parameters().width;
  o.c_kappa = b * ((e.eta / b) * (e.eta / b) - 1.0 / 12.0);
  o.a = e.eta * st.sin_beta + st.kappa * o.c_kappa + e.height;
  return o;
}

Eigen::Vector3d element_position(const Station& st, const TreadElement& e, const Offset& o) {
  return st.p + e.eta * st.cos_beta * Eigen::Vector3d::UnitY() + o.a * st.normal;
}

// The Jacobian in station form. Node a's 3 x 5 block of dX/dq is n_a B + dn_a C with
//   B = [I | dX/dbeta | c_kappa n],  C = [a dn/dT | 0 | 0],
// so dX/dq = R W with R = [B C] (3 x 10) per element and W = [n_a I_5; dn_a I_5] per station.
// Products J^T K J summed over a station's elements are W^T (sum R^T K R) W: the 10 x 10 sum
// per element, the expansion to 20 x 20 once per station.
using Reduced = Eigen::Matrix<double, 3, 10>;
using Reduced10 = Eigen::Matrix<double, 10, 10>;
using Local20 = Eigen::Matrix<double, 20, 20>;

Reduced reduced_jacobian(const Station& st, const TreadElement& e, const Offset& o) {
  Reduced r = Reduced::Zero();
  r.block<3, 3>(0, 0).setIdentity();
  r.col(kBeltTorsion) = e.eta * st.u;
  r.col(kBeltBending) = o.c_kappa * st.normal;
  r.block<3, 3>(0, 5) = o.a * st.dn_dt;
  return r;
}

// d^2 (F . X) / dq^2 with F fixed, in station form (the same W as the Jacobian). X depends
// nonlinearly on q through the normal n(T) and the torsion beta. With phi = F . n(m), m = S T,
// r = |m|:
//   grad_m phi = (F - phi n) / r,
//   hess_m phi = -(F n^T + n F^T) / r^2 - phi (I - 3 n n^T) / r^2,
// and F . X = F . P + eta cos(beta) F_y + a phi. T carries the dn weights, beta and kappa the n
// weights, so the blocks are (dn-pos, dn-pos) a hess_T, (dn-pos, n-beta) da/dbeta grad_T,
// (dn-pos, n-kappa) c_kappa grad_T (and their transposes), (n-beta, n-beta) d2(F.X)/dbeta^2
// with da/dbeta = eta cos(beta) and d2(F.X)/dbeta^2 = -eta (cos(beta) F_y + sin(beta) phi).
// Every block is linear in F with one of the element's factors a, eta, c_kappa, so the sum over
// a station's elements needs only the three weighted force sums F_a = sum a F, F_eta =
// sum eta F, F_c = sum c_kappa F (rim frame).
Reduced10 reduced_geometric_stiffness(const Station& st, const Eigen::Vector3d& f_a,
                                      const Eigen::Vector3d& f_eta, const Eigen::Vector3d& f_c) {
  const Eigen::Matrix3d s = normal_map();
  const double r = st.m_norm;
  const auto grad_t = [&](const Eigen::Vector3d& f) -> Eigen::Vector3d {
    return s.transpose() * ((f - f.dot(st.normal) * st.normal) / r);
  };
  const double phi_a = f_a.dot(st.normal);
  const Eigen::Matrix3d hess_m =
      (-(f_a * st.normal.transpose() + st.normal * f_a.transpose()) -
       phi_a * (Eigen::Matrix3d::Identity() - 3.0 * st.normal * st.normal.transpose())) /
      (r * r);
  const Eigen::Vector3d g_beta = st.cos_beta * grad_t(f_eta), g_kappa = grad_t(f_c);
  Reduced10 g = Reduced10::Zero();
  g.block<3, 3>(5, 5) = s.transpose() * hess_m * s;
  g.block<3, 1>(5, kBeltTorsion) = g_beta;
  g.block<1, 3>(kBeltTorsion, 5) = g_beta.transpose();
  g.block<3, 1>(5, kBeltBending) = g_kappa;
  g.block<1, 3>(kBeltBending, 5) = g_kappa.transpose();
  g(kBeltTorsion, kBeltTorsion) = -st.cos_beta * f_eta.y() - st.sin_beta * f_eta.dot(st.normal);
  return g;
}

// blk += W^T m W: block (a, b) = sum over the weights u, v in {n, dn} of u_a v_b m_uv. The
// reduced m has zero rows and columns 8 and 9 (R's last two columns vanish), and
// block (a, b) = n_a (n_b m_00 + dn_b m_01) + dn_a (n_b m_10 + dn_b m_11): the bracketed
// 5 x 5 and 3 x 5 matrices once per b.
void add_expanded(const Station& st, const Reduced10& m, Local20& blk) {
  Eigen::Matrix<double, 5, 5> p[4];
  Eigen::Matrix<double, 3, 5> r[4];
  for (int b = 0; b < 4; ++b) {
    p[b] = st.n[b] * m.block<5, 5>(0, 0);
    p[b].leftCols<3>() += st.dn[b] * m.block<5, 3>(0, 5);
    r[b] = st.n[b] * m.block<3, 5>(5, 0);
    r[b].leftCols<3>() += st.dn[b] * m.block<3, 3>(5, 5);
  }
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      blk.block<5, 5>(5 * a, 5 * b) += st.n[a] * p[b];
      blk.block<3, 5>(5 * a, 5 * b) += st.dn[a] * r[b];
    }
}

// The normal spring-damper of one element whose strip (length L along e_c, width W along e_l,
// area A, centred on the tip X_w) lies over a road that is not planar there. The column's force
// is the integral over the strip of the rubber's compression,
//   F = (k_n / A) int_strip delta (1 + b delta) n dA + (c_n / A) int_compressed delta_dot n dA,
//   delta = n_z (h(x, y) - z),  delta_dot = -n . (X_w_dot - v_road),
// with the road's own height h and normal n at each point of the strip (its points move with
// the tip: X = X_w + c e_c + l e_l, e_c and e_l from the rim's axle, so a cambered strip tilts
// with the rim). Along the axis the road is rough in (`along_c`) the strip is cut into `m`
// intervals, each integrated exactly as one of three pieces:
//   a step between its ends (heights differing by more than kStripStep, a cleat edge): found by
//     bisection (to 1e-13 m); each side keeps its end's compression d, over the length l up to the step;
//   both ends compressed: delta linear between d_0 and d_1;
//   one end compressed (d > 0 > d_-): delta linear, compressed over l = L_i d / (d - d_-).
// With I_1 = int delta and I_2 = int delta^2 over a piece (l d, l d^2; l (d_0 + d_1) / 2,
// l (d_0^2 + d_0 d_1 + d_1^2) / 3; l d / 2, l d^2 / 3) its force is
//   (k_n / A) row (I_1 + b I_2) n + (c_n / A) row l delta_dot n,  row = W / rows (or L / rows),
// across the axis the strip being `rows` lines (1, or m when both axes are rough). So the force
// follows an edge that crosses the strip continuously, where one point per element changes it
// by a whole element. Tangents with every point's plane held fixed (dd/dX_w = -n^T, as the
// point law holds its plane), including how a piece's length moves: a world-fixed step moves by
// -e_a^T dX_w in strip coordinates (dl = -+ e_a^T dX_w for the piece before / after it), a
// compression that ends inside by dl = L_i (-d_- dd + d dd_-) / (d - d_-)^2. Left out: the
// step's place across the axis (an oblique edge) and the change of the force's direction.
struct StripNormal {
  Eigen::Vector3d spring = Eigen::Vector3d::Zero();  // [N] world, the springs' sum
  Eigen::Vector3d damper = Eigen::Vector3d::Zero();  // [N] world, the dampers' sum
  Eigen::Matrix3d k = Eigen::Matrix3d::Zero();       // [N/m] d(spring + damper)/dX_w
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();       // [N s/m] d(damper)/dX_w_dot
  double coverage = 0.0;       // [-] share of the strip that is compressed
  double penetration = 0.0;    // [m] mean compression over that share
  double damping_power = 0.0;  // [W] of the dampers
};

// [m] a height difference between neighbouring points of a strip above this is a step
constexpr double kStripStep = 1e-4;

StripNormal strip_normal(const Road& road, double t, const Eigen::Vector3d& xw,
                         const Eigen::Vector3d& rel_velocity, const Eigen::Vector3d& e_c,
                         const Eigen::Vector3d& e_l, bool along_c, int m, int rows,
                         const TreadElement& e, double cn) {
  StripNormal r;
  const Eigen::Vector3d& ea = along_c ? e_c : e_l;  // the integration axis
  const Eigen::Vector3d& eb = along_c ? e_l : e_c;  // across it
  const double half_a = 0.5 * (along_c ? e.length : e.width);
  const double half_b = 0.5 * (along_c ? e.width : e.length);
  // per unit length along the axis, one row's share of the column: k_n / (2 half_a rows)
  const double per_length = 1.0 / (2.0 * half_a * rows);
  const double kk = e.normal_stiffness * per_length, cc = cn * per_length;
  const double b = e.progression_per_m;
  struct Point {
    double xi, h, delta;
    Eigen::Vector3d n;
  };
  const auto point_at = [&](const Eigen::Vector3d& row, double xi) {
    const Eigen::Vector3d x = row + xi * ea;
    const RoadSample sm = road.sample(x.x(), x.y(), t);
    return Point{xi, sm.height_m, sm.normal.z() * (sm.height_m - x.z()), sm.normal};
  };
  double covered = 0.0, depth_integral = 0.0;
  // one piece: its integrals I_1, I_2 and compressed length l with their gradients in X_w
  const auto add = [&](const Eigen::Vector3d& n, double len, const Eigen::RowVector3d& dlen,
                       double i1, const Eigen::RowVector3d& di1, double i2,
                       const Eigen::RowVector3d& di2) {
    if (!(len > 0.0)) return;
    covered += len * per_length;
    depth_integral += i1 * per_length;
    const double rate = -n.dot(rel_velocity);
    r.spring += (kk * (i1 + b * i2)) * n;
    r.damper += (cc * len * rate) * n;
    r.k += n * (kk * (di1 + b * di2) + (cc * rate) * dlen);
    r.c -= (cc * len) * (n * n.transpose());
    r.damping_power += cc * len * rate * rate;
  };
  const Eigen::RowVector3d none = Eigen::RowVector3d::Zero();
  const Eigen::RowVector3d ea_t = ea.transpose();
  // a piece of constant compression d (gradient -n^T) over len (gradient dlen)
  const auto add_flat = [&](const Point& p, double len, const Eigen::RowVector3d& dlen) {
    if (!(p.delta > 0.0) || !(len > 0.0)) return;
    const double d = p.delta;
    const Eigen::RowVector3d dd = -p.n.transpose();
    add(p.n, len, dlen, len * d, d * dlen + len * dd, len * d * d, d * d * dlen + 2.0 * len * d * dd);
  };
  for (int row = 0; row < rows; ++row) {
    const double off = rows > 1 ? ((row + 0.5) / rows - 0.5) * 2.0 * half_b : 0.0;
    const Eigen::Vector3d base = xw + off * eb;
    Point p0 = point_at(base, -half_a);
    for (int i = 1; i <= m; ++i) {
      const Point p1 = point_at(base, -half_a + 2.0 * half_a * i / m);
      const double len = p1.xi - p0.xi;
      if (std::abs(p1.h - p0.h) > kStripStep) {
        // a step between them: bisect on the height for where it is, to 1e-13 m (so that its
        // place moves with the strip smoothly enough for the tangent's finite-difference test)
        const double level = 0.5 * (p0.h + p1.h);
        const bool rising = p1.h > p0.h;
        double lo = p0.xi, hi = p1.xi;
        for (int it = 0; it < 48 && hi - lo > 1e-13; ++it) {
          const double mid = 0.5 * (lo + hi);
          const Eigen::Vector3d x = base + mid * ea;
          const bool high = road.height(x.x(), x.y(), t) > level;
          (high == rising ? hi : lo) = mid;
        }
        const double at = 0.5 * (lo + hi);
        add_flat(p0, at - p0.xi, -ea_t);
        add_flat(p1, p1.xi - at, ea_t);
      } else if (p0.delta > 0.0 && p1.delta > 0.0) {
        const double d0 = p0.delta, d1 = p1.delta;
        const Eigen::RowVector3d g0 = -p0.n.transpose(), g1 = -p1.n.transpose();
        add((p0.n + p1.n).normalized(), len, none, 0.5 * len * (d0 + d1), 0.5 * len * (g0 + g1),
            len * (d0 * d0 + d0 * d1 + d1 * d1) / 3.0,
            (len / 3.0) * ((2.0 * d0 + d1) * g0 + (d0 + 2.0 * d1) * g1));
      } else if (p0.delta > 0.0 || p1.delta > 0.0) {
        // compressed up to where delta, linear, reaches 0 inside
        const Point& pp = p0.delta > 0.0 ? p0 : p1;
        const Point& pm = p0.delta > 0.0 ? p1 : p0;
        const double d = pp.delta, dm = pm.delta, span = d - dm;
        const Eigen::RowVector3d gd = -pp.n.transpose(), gm = -pm.n.transpose();
        const double l = len * d / span;
        const Eigen::RowVector3d dl = (len / (span * span)) * (-dm * gd + d * gm);
        // I_1 = l d / 2, I_2 = l d^2 / 3
        add(pp.n, l, dl, 0.5 * l * d, 0.5 * (d * dl + l * gd), l * d * d / 3.0,
            (d * d * dl + 2.0 * l * d * gd) / 3.0);
      }
      p0 = p1;
    }
  }
  r.coverage = covered;
  r.penetration = covered > 0.0 ? depth_integral / covered : 0.0;
  return r;
}

}  // namespace

std::string TreadParameters::Validate() const {
  std::ostringstream s;
  if (!(width > 0.0 && std::isfinite(width))) return "width must be > 0";
  if (lines < 1 || lines > 100) return "lines must be in 1..100";
  if (elements_per_segment < 1 || elements_per_segment > 50)
    return "elements_per_segment must be in 1..50";
  if (!(rubber_modulus > 0.0 && std::isfinite(rubber_modulus)))
    return "rubber_modulus must be > 0";
  if (!(net_to_gross > 0.0 && net_to_gross <= 1.0)) return "net_to_gross must be in (0, 1]";
  if (!(loss_factor >= 0.0 && std::isfinite(loss_factor))) return "loss_factor must be >= 0";
  if (!(damping_frequency > 0.0 && std::isfinite(damping_frequency)))
    return "damping_frequency must be > 0";
  if (!(cap_base_height >= 0.0)) return "cap_base_height must be >= 0";
  if (!(compression_progression >= 0.0 && compression_progression <= 5.0))
    return "compression_progression must be in [0, 5]";
  if (depth.empty() || depth.size() != depth_y.size())
    return "depth needs as many lateral positions as depths (at least one)";
  for (std::size_t i = 0; i < depth.size(); ++i) {
    if (!(depth[i] >= 0.0 && std::isfinite(depth[i]))) return "depth must be >= 0";
    if (i > 0 && !(depth_y[i] > depth_y[i - 1])) return "depth_y must be strictly increasing";
  }
  if (drop.size() != drop_y.size()) return "drop needs as many lateral positions as drops";
  for (std::size_t i = 1; i < drop_y.size(); ++i)
    if (!(drop_y[i] > drop_y[i - 1])) return "drop_y must be strictly increasing";
  if (!(surface_height > 0.0 && std::isfinite(surface_height)))
    return "surface_height must be > 0 (the tread surface lies outside the belt line)";
  if (!(plane_spacing > 0.0)) return "plane_spacing must be > 0";
  if (!(subpoints >= 1 && subpoints <= 16)) return "subpoints must be in [1, 16]";
  return {};
}

TreadParameters tread_parameters_from(const TireDataFile& file, double belt_radius,
                                      double belt_arc_length, const std::string& label) {
  const TireData& d = file.basic;
  TreadParameters p;
  p.width = d.geometry.tread_width;
  p.lines = d.discretization.contact_lines;
  const double spacing = d.discretization.contact_spacing;
  p.elements_per_segment =
      std::clamp(static_cast<int>(std::lround(belt_arc_length / spacing)), 1, 50);
  p.random_placement = d.discretization.contact_placement == ContactPlacement::kRandom;
  p.random_seed = d.discretization.random_seed;
  p.rubber_modulus = d.tread.rubber_modulus;
  p.net_to_gross = d.tread.net_to_gross;
  p.loss_factor = d.tread.rubber_loss_factor;
  p.cap_base_height = d.geometry.cap_base_height;
  p.compression_progression = d.tread.compression_progression;
  if (const auto* uniform = std::get_if<double>(&d.geometry.tread_depth)) {
    p.depth_y = {0.0};
    p.depth = {*uniform};
  } else {
    const auto& prof = std::get<TreadDepthProfile>(d.geometry.tread_depth);
    p.depth_y = prof.y;
    p.depth = prof.depth;
  }
  if (d.geometry.belt_profile) {
    p.drop_y = d.geometry.belt_profile->y;
    p.drop = d.geometry.belt_profile->drop;
  }
  p.surface_height = 0.5 * d.geometry.overall_diameter - belt_radius;
  p.plane_spacing = 0.5 * spacing;
  p.subpoints = d.discretization.contact_subpoints;
  if (!(p.surface_height > 0.0)) {
    std::ostringstream f;
    f << 0.5 * d.geometry.overall_diameter << " m (belt_radius_m = " << belt_radius << " m)";
    throw InputError(SourceLocation{label, 0, 0}, "geometry.overall_diameter",
                     "half the overall diameter above the belt radius", f.str());
  }
  if (!(p.width < d.geometry.section_width)) {
    std::ostringstream f;
    f << p.width << " m (section_width " << d.geometry.section_width << " m)";
    throw InputError(SourceLocation{label, 0, 0}, "geometry.tread_width",
                     "a tread narrower than the section", f.str());
  }
  return p;
}

TreadModel::TreadModel(const BeltModel& belt, const TreadParameters& parameters,
                       const Friction& friction)
    : parameters_(parameters), friction_(friction) {
  if (const std::string m = parameters_.Validate(); !m.empty())
    throw InputError("tread parameters: " + m);
  const TreadParameters& p = parameters_;
  const int n_nodes = belt.node_count();
  const int per = p.elements_per_segment;
  const double half = 0.5 * p.width;
  if (half > 1.5 * belt.parameters().width)
    throw InputError(
        "tread parameters: the tread is wider than 1.5 times the belt (contact elements "
        "would lie outside the belt's cross-section)");
  // Lateral positions: the centres of `lines` equal strips, or seeded uniform random positions
  // (fresh per element) across the width.
  std::mt19937_64 rng(static_cast<unsigned long long>(p.random_seed));
  std::uniform_real_distribution<double> across(-half, half);
  const double strip = p.width / p.lines;
  // Rubber area per element at the tread surface: the strip width times the arc of one element
  // at the surface radius, times net-to-gross.
  const double arc = (belt.radius() + p.surface_height) * belt.angle_step() / per;
  const double omega = 2.0 * kPi * p.damping_frequency;
  elements_.reserve(static_cast<std::size_t>(n_nodes) * per * p.lines);
  segment_begin_.reserve(static_cast<std::size_t>(n_nodes) + 1);
  for (int i = 0; i < n_nodes; ++i) {
    segment_begin_.push_back(static_cast<int>(elements_.size()));
    for (int j = 0; j < per; ++j) {
      for (int l = 0; l < p.lines; ++l) {
        TreadElement e;
        e.segment = i;
        e.s = (j + 0.5) / per;
        const double theta = belt.node_angle(i) + e.s * belt.angle_step();
        e.sin_theta = std::sin(theta);
        e.cos_theta = std::cos(theta);
        e.eta = p.random_placement ? across(rng) : -half + (l + 0.5) * strip;
        const double depth = table_value(p.depth_y, p.depth, e.eta);
        const double centre_depth = table_value(p.depth_y, p.depth, 0.0);
        const double drop = table_value(p.drop_y, p.drop, e.eta);
        // A worn or shallower groove region sits lower than the centre's new surface.
        e.height = p.surface_height - (centre_depth - depth) - drop;
        // Rubber column of height cap base + groove depth; compression k = E A / t, shear
        // k = G A / t with G = E / 3 (incompressible rubber).
        const double thickness = std::max(p.cap_base_height + depth, 1e-4);
        e.area = strip * arc * p.net_to_gross;
        e.length = arc;
        e.width = strip;
        e.normal_stiffness = p.rubber_modulus * e.area / thickness;
        e.progression_per_m = p.compression_progression / thickness;
        e.shear_stiffness = e.normal_stiffness / 3.0;
        e.normal_damping = e.normal_stiffness * p.loss_factor / omega;
        e.shear_damping = e.shear_stiffness * p.loss_factor / omega;
        elements_.push_back(e);
        max_lateral_ = std::max(max_lateral_, std::abs(e.eta));
        max_height_ = std::max(max_height_, std::abs(e.height));
        max_strip_half_ = std::max(max_strip_half_, 0.5 * std::max(e.length, e.width));
      }
    }
  }
  segment_begin_.push_back(static_cast<int>(elements_.size()));
}

TreadState initial_tread_state(const TreadModel& tread) {
  TreadState s;
  s.elements.assign(tread.elements().size(), TreadElementState{});
  return s;
}

TreadKinematics tread_kinematics(const BeltModel& belt, const TreadElement& element,
                                 const Eigen::VectorXd& q) {
  TreadKinematics k;
  const Station st = station_kinematics(belt, element, q);
  const Offset o = element_offset(belt, st, element);
  k.position = element_position(st, element, o);
  const Reduced r = reduced_jacobian(st, element, o);
  for (int a = 0; a < 4; ++a) {
    k.nodes[a] = st.nodes[a];
    k.jacobian.block<3, 5>(0, 5 * a) = st.n[a] * r.leftCols<5>() + st.dn[a] * r.rightCols<5>();
  }
  return k;
}

Eigen::Matrix<double, 20, 20> tread_geometric_stiffness(const BeltModel& belt,
                                                        const TreadElement& element,
                                                        const Eigen::VectorXd& q,
                                                        const Eigen::Vector3d& f) {
  const Station st = station_kinematics(belt, element, q);
  Local20 g = Local20::Zero();
  const Offset o = element_offset(belt, st, element);
  add_expanded(st, reduced_geometric_stiffness(st, o.a * f, element.eta * f, o.c_kappa * f), g);
  return g;
}

void evaluate_contact(const BeltModel& belt, const TreadModel& tread, const Road& road, double t,
                      const RimPose& rim, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                      const TreadState& previous, const ContactOptions& options,
                      ContactResult& out) {
  const int n_dof = belt.dof_count();
  const int n_nodes = belt.node_count();
  const auto& elements = tread.elements();
  out.force.setZero(n_dof);
  // Reused buffers: only the entries still marked in contact need resetting (a fresh 20k-element
  // state per call cost more than the contact itself, mostly in page faults).
  if (out.state.elements.size() != elements.size()) {
    out.state.elements.assign(elements.size(), TreadElementState{});
  } else {
    for (const int idx : out.contact_indices)
      if (idx >= 0 && static_cast<std::size_t>(idx) < elements.size())
        out.state.elements[static_cast<std::size_t>(idx)] = TreadElementState{};
  }
  out.contact_indices.clear();
  out.total_force.setZero();
  out.total_moment.setZero();
  out.elements_in_contact = out.elements_sliding = out.elements_tested = 0;
  out.contact_area = out.peak_pressure = out.friction_power = 0.0;
  out.damping_power = out.clipped_normal_power = 0.0;
  out.patch_min.setConstant(std::numeric_limits<double>::infinity());
  out.patch_max.setConstant(-std::numeric_limits<double>::infinity());
  // Elements of one segment share its four nodes: their tangent blocks are summed per segment
  // (in station form per station, expanded once per station) and scattered once. A few hundred
  // elements touch, but only a dozen segments. Elements come ordered by segment and station.
  struct SegmentBlock {
    int segment = -1;
    int nodes[4] = {0, 0, 0, 0};
    Local20 k, c;
  };
  std::vector<SegmentBlock> blocks;

  const bool quasi_static = !std::isfinite(options.time_step);
  // A quasi-static step has no rates; the shear update then uses a long pseudo step so that its
  // slip "speed" is negligible and mu_slide(0) applies.
  const double dt = quasi_static ? 1e3 : options.time_step;
  const Eigen::Matrix3d& rot = rim.rotation;
  const Eigen::Matrix3d omega_x = skew(rim.angular_velocity);
  // How far below / beside its belt line a surface point can reach: the tread height plus the
  // lateral offset times the tilt of the cross-section in the world (camber from the rim
  // rotation, |Q e_y . e_z|, plus 0.2 rad of belt torsion and normal rotation), plus 5 mm for
  // the bending shape and the interpolation between the nodes.
  const double tilt = std::min(1.0, std::abs(rot(2, 1)) + 0.2);
  // With subpoints an element's strip reaches half its length or width beyond its centre (the
  // strip's lateral axis is the axle's, so under camber its side drops by |e_l,z| W / 2).
  const int subpoints = tread.parameters().subpoints;
  const double strip_half = subpoints > 1 ? tread.max_strip_half() : 0.0;
  const Eigen::Vector3d e_l = rot.col(1);
  Eigen::Vector3d e_c = e_l.cross(Eigen::Vector3d::UnitZ());
  e_c = e_c.norm() > 1e-6 ? e_c.normalized().eval() : Eigen::Vector3d::UnitX().eval();
  const double strip_drop = strip_half * std::abs(e_l.z());
  const double reach_z = tread.max_height() + tread.max_lateral() * tilt + 0.005 + strip_drop;
  const double reach_xy = tread.max_height() + tread.max_lateral() + 0.005 + strip_half;

  // Rapid proximity test per segment: the box of its two nodes grown by the largest offset of
  // a surface point; if the belt line is higher above the road's bound than that, no element of
  // the segment can touch.
  std::vector<char> near(static_cast<std::size_t>(n_nodes), 0);
  for (int i = 0; i < n_nodes; ++i) {
    const int j = (i + 1) % n_nodes;
    const Eigen::Vector3d a = rim.position + rot * q.segment<3>(kBeltDofPerNode * i);
    const Eigen::Vector3d b = rim.position + rot * q.segment<3>(kBeltDofPerNode * j);
    const double lowest = std::min(a.z(), b.z()) - reach_z;
    const double bound = road.max_height(std::min(a.x(), b.x()) - reach_xy,
                                         std::max(a.x(), b.x()) + reach_xy,
                                         std::min(a.y(), b.y()) - reach_xy,
                                         std::max(a.y(), b.y()) + reach_xy, t);
    near[static_cast<std::size_t>(i)] = lowest <= bound;
  }

  // The current station: its kinematics and its elements' sums. With the station's
  // M = [I | u | n | D] (3 x 8, rim frame; u = -sin(beta) e_y + cos(beta) n, D = dn/dT) an
  // element's reduced Jacobian is R = M diag(1, 1, 1, eta, c_kappa, a, a, a) in its first eight
  // columns (the last two are zero), so with the element weights w = (1, eta, c_kappa, a):
  //   R^T F            = [F_1; u . F_eta; n . F_c; D^T F_a; 0; 0],  F_w = sum w F (rim frame),
  //   sum R^T K_rim R  = [M_g^T Q^T (sum w_g w_h K_w) Q M_h]  per pair of weight groups g, h,
  // K_w the element's world tangent (K_rim = Q^T K_w Q). Per element that is ten weighted 3 x 3
  // sums instead of a 10 x 10 product; the products with M happen once per station.
  constexpr int kWeights = 4, kPairs = 10;
  const auto pair_index = [](int g, int h) {
    if (g > h) std::swap(g, h);
    return g * kWeights - g * (g - 1) / 2 + (h - g);  // (0,0)=0 .. (3,3)=9
  };
  Station st;
  int st_segment = -1;
  double st_s = -1.0;
  bool st_touched = false, st_rates = false, st_far = false;
  double st_bound = 0.0;  // [m] road bound over the station's reach
  const double spacing = tread.parameters().plane_spacing;
  const double box = spacing + strip_half;  // [m] the plane's (and strip's) reach in x and y
  // the largest |c_kappa(eta)| = b |(eta / b)^2 - 1/12| over |eta| <= max_lateral
  const double belt_width = belt.parameters().width;
  const double c_kappa_max =
      belt_width * std::max(1.0 / 12.0, std::pow(tread.max_lateral() / belt_width, 2) - 1.0 / 12.0);
  Eigen::Vector3d f_sum[kWeights];
  Eigen::Matrix3d k_sum[kPairs], c_sum[kPairs];
  Eigen::Matrix<double, 5, 1> qd_n = Eigen::Matrix<double, 5, 1>::Zero();
  Eigen::Vector3d qd_d = Eigen::Vector3d::Zero();
  // the rate tangent on its own, or folded into the position tangent (rate_factor)
  const bool rate_tangent = options.with_jacobians && !quasi_static;
  const bool dynamic_tangent = rate_tangent && !(options.rate_factor > 0.0);
  const double fold = rate_tangent && !dynamic_tangent ? options.rate_factor : 0.0;
  // world-frame columns Q M of the station and the reduced 10 x 10 of a sum set
  constexpr int kGroup[8] = {0, 0, 0, 1, 2, 3, 3, 3};
  Eigen::Matrix<double, 3, 8> mw;
  const auto reduced_tangent = [&](const Eigen::Matrix3d* sums, Reduced10& out10) {
    Eigen::Matrix<double, 3, 8> y[kWeights];  // y_g(:, j) = W(g, group j) Q M(:, j)
    for (int g = 0; g < kWeights; ++g)
      for (int j = 0; j < 8; ++j) y[g].col(j) = sums[pair_index(g, kGroup[j])] * mw.col(j);
    out10.setZero();
    for (int i = 0; i < 8; ++i) out10.block<1, 8>(i, 0) = mw.col(i).transpose() * y[kGroup[i]];
  };
  const auto flush_station = [&]() {
    if (!st_touched) return;
    st_touched = false;
    Eigen::Matrix<double, 10, 1> st_force = Eigen::Matrix<double, 10, 1>::Zero();
    st_force.head<3>() = f_sum[0];
    st_force(kBeltTorsion) = st.u.dot(f_sum[1]);
    st_force(kBeltBending) = st.normal.dot(f_sum[2]);
    st_force.segment<3>(5) = st.dn_dt.transpose() * f_sum[3];
    for (int a = 0; a < 4; ++a)
      out.force.segment<5>(kBeltDofPerNode * st.nodes[a]) +=
          st.n[a] * st_force.head<5>() + st.dn[a] * st_force.tail<5>();
    if (!options.with_jacobians) return;
    if (blocks.empty() || blocks.back().segment != st_segment) {
      SegmentBlock& blk = blocks.emplace_back();
      blk.segment = st_segment;
      for (int a = 0; a < 4; ++a) blk.nodes[a] = st.nodes[a];
      blk.k.setZero();
      blk.c.setZero();
    }
    mw.leftCols<3>() = rot;
    mw.col(3) = rot * st.u;
    mw.col(4) = rot * st.normal;
    mw.rightCols<3>() = rot * st.dn_dt;
    Reduced10 red;
    reduced_tangent(k_sum, red);
    red += reduced_geometric_stiffness(st, f_sum[3], f_sum[1], f_sum[2]);
    add_expanded(st, red, blocks.back().k);
    if (dynamic_tangent) {
      reduced_tangent(c_sum, red);
      add_expanded(st, red, blocks.back().c);
    }
  };

  for (int seg = 0; seg < n_nodes; ++seg) {
    if (!near[static_cast<std::size_t>(seg)]) continue;
    for (int element_index = tread.segment_begin(seg); element_index < tread.segment_begin(seg + 1);
         ++element_index) {
      const std::size_t idx = static_cast<std::size_t>(element_index);
      const TreadElement& e = elements[idx];
      if (e.segment != st_segment || e.s != st_s) {
        flush_station();
        st = station_kinematics(belt, e, q);
        st_segment = e.segment;
        st_s = e.s;
        st_rates = false;
        for (Eigen::Vector3d& f : f_sum) f.setZero();
        if (options.with_jacobians)
          for (Eigen::Matrix3d& k : k_sum) k.setZero();
        if (dynamic_tangent)
          for (Eigen::Matrix3d& c : c_sum) c.setZero();
        // The proximity test once more, per station and from its own shape: a surface point is
        // X = P + eta (cos(beta) e_y + sin(beta) n) + (kappa c_kappa(eta) + h) n, so its world
        // height is at least z_P - L |g_1| - (h_max + |kappa| c_max) |g_2| with g_1, g_2 the
        // world z components of Q (cos(beta) e_y + sin(beta) n) and Q n, L the largest |eta|,
        // c_max the largest |c_kappa| (the segment's box above allowed 0.2 rad of tilt for all
        // its stations). st_bound bounds the road under every element's plane triangle.
        const Eigen::Vector3d pw = rim.position + rot * st.p;
        const Eigen::Vector3d lateral =
            st.cos_beta * Eigen::Vector3d::UnitY() + st.sin_beta * st.normal;
        const double g1 = std::abs(rot.row(2).dot(lateral));
        const double g2 = std::abs(rot.row(2).dot(st.normal));
        const double reach = tread.max_lateral() * g1 +
                             (tread.max_height() + std::abs(st.kappa) * c_kappa_max) * g2 + 1e-6 +
                             strip_drop;
        const double grow = reach_xy + box;
        st_bound = road.max_height(pw.x() - grow, pw.x() + grow, pw.y() - grow, pw.y() + grow, t);
        st_far = pw.z() - reach > st_bound;
      }
      if (st_far) continue;
      ++out.elements_tested;
      // position first; the Jacobian only for elements that touch
      const Offset off = element_offset(belt, st, e);
      const Eigen::Vector3d x_local = element_position(st, e, off);
      const Eigen::Vector3d xw = rim.position + rot * x_local;
      // the plane height is the mean of three heights within +-spacing (+-the strip with
      // subpoints): above their bound (and so above the station's), no touch
      const double tip_z = xw.z() - strip_drop;
      if (tip_z > st_bound) continue;
      const double box_top =
          road.max_height(xw.x() - box, xw.x() + box, xw.y() - box, xw.y() + box, t);
      if (tip_z > box_top) continue;
      // Is the road planar across the element's strip (kStripRoughness: the second differences
      // of the heights at its ends and sides against its centre)? If not, the strip integral
      // (strip_normal) along the rough axis; else the point law.
      int m_c = 1, m_l = 1;
      if (subpoints > 1 &&
          box_top - road.min_height(xw.x() - box, xw.x() + box, xw.y() - box, xw.y() + box, t) >
              kStripRoughness) {
        const auto h = [&](double dc, double dl) {
          const Eigen::Vector3d x = xw + dc * e_c + dl * e_l;
          return road.height(x.x(), x.y(), t);
        };
        const double h0 = road.height(xw.x(), xw.y(), t);
        const double lc = std::max(0.5 * e.length, spacing), ll = std::max(0.5 * e.width, spacing);
        if (std::abs(h(lc, 0.0) + h(-lc, 0.0) - 2.0 * h0) > kStripRoughness) m_c = subpoints;
        if (std::abs(h(0.0, ll) + h(0.0, -ll) - 2.0 * h0) > kStripRoughness) m_l = subpoints;
      }
      const bool on_strip = m_c * m_l > 1;
      RoadPlane plane;
      double penetration = 0.0;
      if (!on_strip) {
        plane = tangent_plane(road, xw.x(), xw.y(), t, spacing);
        penetration = plane.normal.z() * (plane.height_m - xw.z());
        if (!(penetration > 0.0)) continue;
      }
      // local velocity X_dot = R W q_dot in the rim frame, R = M diag(1, 1, 1, eta, c_kappa, a,
      // a, a): with the station's rates sum n_a q_dot_a (qd_n) and D sum dn_a q_dot_a (qd_d),
      // X_dot = qd_n(x, y, z) + eta qd_n(beta) u + c_kappa qd_n(kappa) n + a qd_d
      if (!st_rates) {
        st_rates = true;
        qd_n.setZero();
        Eigen::Vector3d qd_dn = Eigen::Vector3d::Zero();
        for (int a = 0; a < 4; ++a) {
          qd_n += st.n[a] * v.segment<5>(kBeltDofPerNode * st.nodes[a]);
          qd_dn += st.dn[a] * v.segment<3>(kBeltDofPerNode * st.nodes[a]);
        }
        qd_d = st.dn_dt * qd_dn;
      }
      const Eigen::Vector3d x_dot = qd_n.head<3>() + (e.eta * qd_n(kBeltTorsion)) * st.u +
                                    (off.c_kappa * qd_n(kBeltBending)) * st.normal + off.a * qd_d;
      const RoadSample sample = road.sample(xw.x(), xw.y(), t);
      const Eigen::Vector3d xw_dot =
          quasi_static ? Eigen::Vector3d::Zero().eval()
                       : (rim.velocity + omega_x * (rot * x_local) + rot * x_dot).eval();
      const Eigen::Vector3d vs = quasi_static ? Eigen::Vector3d::Zero().eval()
                                              : sample.surface_velocity_mps;
      const double cn = quasi_static ? 0.0 : e.normal_damping;
      // The normal force: magnitude fn along nr, its vector and tangents (kn = d F_n / d X_w,
      // cnm = d F_n / d X_w_dot; dfn_dx, dfn_dv those of the magnitude), the covered share.
      Eigen::Vector3d nr, normal_force;
      Eigen::Matrix3d kn, cnm;
      Eigen::RowVector3d dfn_dx, dfn_dv;
      double fn = 0.0, spring = 0.0, penetration_rate = 0.0, coverage = 1.0, normal_power = 0.0;
      if (!on_strip) {
        nr = plane.normal;
        penetration_rate = -nr.dot(xw_dot - vs);
        // the rubber column, progressive in compression: F_s = k_n delta (1 + (beta / t) delta),
        // dF_s/d delta = k_n (1 + 2 (beta / t) delta); plus the normal damper c_n delta_dot
        spring = e.normal_stiffness * penetration * (1.0 + e.progression_per_m * penetration);
        const double k_tangent =
            e.normal_stiffness * (1.0 + 2.0 * e.progression_per_m * penetration);
        fn = spring + cn * penetration_rate;
        dfn_dx = -k_tangent * nr.transpose();
        dfn_dv = -cn * nr.transpose();
        normal_force = fn * nr;
        kn = nr * dfn_dx;
        cnm = nr * dfn_dv;
        normal_power = cn * penetration_rate * penetration_rate;
      } else {
        // along the circumference when that axis is rough (then m_l rows across), else across
        const bool along_c = m_c > 1;
        const StripNormal sn = strip_normal(road, t, xw, xw_dot - vs, e_c, e_l, along_c,
                                            along_c ? m_c : m_l, along_c ? m_l : 1, e, cn);
        spring = sn.spring.norm();
        if (!(spring > 0.0)) continue;
        nr = sn.spring / spring;  // the column's force direction
        penetration = sn.penetration;
        penetration_rate = -nr.dot(xw_dot - vs);
        coverage = sn.coverage;
        fn = nr.dot(sn.spring + sn.damper);
        kn = sn.k;
        cnm = sn.c;
        dfn_dx = nr.transpose() * sn.k;
        dfn_dv = nr.transpose() * sn.c;
        normal_force = sn.spring + sn.damper;
        normal_power = sn.damping_power;
      }
      if (fn <= 0.0) {  // separating faster than the rubber recovers: touching, no force
        // the spring's energy int F_s d delta falls while no force does work: a loss of the law
        if (!quasi_static) out.clipped_normal_power += spring * std::max(0.0, -penetration_rate);
        fn = 0.0;
        dfn_dx.setZero();
        dfn_dv.setZero();
        normal_force.setZero();
        kn.setZero();
        cnm.setZero();
      } else {
        out.damping_power += normal_power;  // normal dampers
      }
      const double area = e.area * coverage;  // [m^2] the rubber in contact

      // tangent-plane basis: road x projected, and n x t1
      Eigen::Vector3d t1 = Eigen::Vector3d::UnitX() - nr.x() * nr;
      t1.normalize();
      const Eigen::Vector3d t2 = nr.cross(t1);
      Eigen::Matrix<double, 3, 2> basis;
      basis.col(0) = t1;
      basis.col(1) = t2;

      const TreadElementState& prev = previous.elements[idx];
      // An element touching down in this step is anchored where it touched down: it penetrated
      // over tau = min(h, delta / delta_dot) before the end of the step, so its tip sits at
      // p - (p_dot - v_road) tau, and the stick/slip update takes it from there (its slip limit
      // applies at once). Anchoring it where it is at the end of the step would drop that shear
      // and bias the force by about k_t v_rel h / 2 per element: a first-order error in h.
      // The tip then depends on the rates, not on q: its position tangent is zero and its rate
      // tangent -k_t tau while it sticks. A quasi-static step has no rates: tau = 0, no shear.
      const bool touch_down = !prev.in_contact;
      double tau = 0.0;
      StickSlipResult ssr;
      StickSlipInput in;
      in.position = basis.transpose() * xw;
      in.velocity = basis.transpose() * xw_dot;
      in.surface_velocity = basis.transpose() * vs;
      StickSlipState ss;
      if (touch_down) {
        if (!quasi_static)
          tau = penetration_rate > 0.0 ? std::min(dt, penetration / penetration_rate) : dt;
        ss.anchor =
            in.position - (in.velocity - in.surface_velocity) * tau - in.surface_velocity * dt;
        ss.sticking = true;
      } else {
        ss.anchor = basis.transpose() * prev.anchor;
        ss.sticking = prev.sticking;
      }
      if (touch_down && quasi_static) {
        ssr.state.anchor = in.position;
        ssr.state.sticking = true;
      } else {
        in.normal_force = fn;
        in.contact_pressure = fn / area;
        in.time_step = dt;
        in.friction_scale = sample.friction_scale;
        StickSlipElement se;
        // (a partly covered strip keeps its whole shear spring: its friction limit mu F_n, which
        // follows the covered share, bounds the shear force; so the tangent needs no d/dcoverage)
        se.shear_stiffness = e.shear_stiffness;
        // Where mu falls with speed the shear damper must hold the massless tip (friction.h,
        // c_t > F_n max(-dmu/dv)); the floor uses the last step's normal force (the current one
        // at touch-down) so that it is constant within the step.
        se.shear_damping =
            quasi_static ? 0.0
                         : std::max(e.shear_damping,
                                    1.5 * minimum_shear_damping(tread.friction(),
                                                                touch_down ? fn : prev.normal_force,
                                                                sample.friction_scale));
        ssr = stick_slip_update(tread.friction(), se, ss, in);
        // shear damper power: its rate is the base's velocity less the tip's, v_road + s
        const Eigen::Vector2d rate = in.velocity - in.surface_velocity - ssr.slip_velocity;
        out.damping_power += se.shear_damping * rate.squaredNorm();
        if (touch_down) {
          ssr.df_dp.setZero();
          if (ssr.state.sticking)
            ssr.df_dv -= e.shear_stiffness * tau * Eigen::Matrix2d::Identity();
        }
      }

      TreadElementState& now = out.state.elements[idx];
      now.in_contact = true;
      now.sticking = ssr.state.sticking;
      now.normal_force = fn;
      now.anchor = xw + basis * (ssr.state.anchor - in.position);
      out.contact_indices.push_back(element_index);

      const Eigen::Vector3d fw = normal_force + basis * ssr.force;
      const Eigen::Vector3d f_rim = rot.transpose() * fw;
      const double w[kWeights] = {1.0, e.eta, off.c_kappa, off.a};
      for (int g = 0; g < kWeights; ++g) f_sum[g] += w[g] * f_rim;
      st_touched = true;

      out.total_force += fw;
      out.total_moment += (xw - rim.position).cross(fw);
      ++out.elements_in_contact;
      if (!ssr.state.sticking) ++out.elements_sliding;
      out.contact_area += area;
      out.peak_pressure = std::max(out.peak_pressure, fn / area);
      out.friction_power += ssr.friction_power;
      out.patch_min = out.patch_min.cwiseMin(xw.head<2>());
      out.patch_max = out.patch_max.cwiseMax(xw.head<2>());

      if (!options.with_jacobians) continue;
      // world tangents: dF_w/dX_w and dF_w/dX_w_dot
      const Eigen::Matrix3d kw =
          kn + basis * (ssr.df_dp * basis.transpose() + ssr.df_dfn * dfn_dx);
      const Eigen::Matrix3d cw =
          cnm + basis * (ssr.df_dv * basis.transpose() + ssr.df_dfn * dfn_dv);
      // rim frame: X_w = c + Q X, X_w_dot = c_dot + omega x (Q X) + Q X_dot, so
      // K_rim = Q^T (K_w + C_w [omega x]) Q and C_rim = Q^T C_w Q. The term d(J q_dot)/dq of the
      // rate is left out of the tangent (it vanishes at rest and is of the order of the belt's
      // deformation rate, not the rolling speed).
      const Eigen::Matrix3d k_world = kw + cw * omega_x + fold * cw;
      for (int g = 0; g < kWeights; ++g)
        for (int h = g; h < kWeights; ++h) {
          const int p = pair_index(g, h);
          k_sum[p] += (w[g] * w[h]) * k_world;
          if (dynamic_tangent) c_sum[p] += (w[g] * w[h]) * cw;
        }
    }
  }
  flush_station();
  std::vector<Eigen::Triplet<double>> tk, tc;
  if (options.with_jacobians) {
    tk.reserve(blocks.size() * 400);
    if (dynamic_tangent) tc.reserve(blocks.size() * 400);
    for (const SegmentBlock& blk : blocks) {
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          for (int r = 0; r < 5; ++r)
            for (int c = 0; c < 5; ++c) {
              const int gi = kBeltDofPerNode * blk.nodes[a] + r;
              const int gj = kBeltDofPerNode * blk.nodes[b] + c;
              tk.emplace_back(gi, gj, blk.k(5 * a + r, 5 * b + c));
              if (dynamic_tangent) tc.emplace_back(gi, gj, blk.c(5 * a + r, 5 * b + c));
            }
    }
  }
  if (out.elements_in_contact == 0) {
    out.patch_min.setZero();
    out.patch_max.setZero();
  }
  if (options.with_jacobians) {
    out.stiffness.resize(n_dof, n_dof);
    out.stiffness.setFromTriplets(tk.begin(), tk.end());
    out.damping.resize(n_dof, n_dof);
    out.damping.setFromTriplets(tc.begin(), tc.end());
  }
}

}  // namespace ftire
