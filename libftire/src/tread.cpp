// The FTire tread and contact processor (ftire/tread.h, docs/ftire-tread.md).
#include "ftire/tread.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <sstream>

#include "ftire/belt_model.h"
#include "ftire/error.h"

namespace ftire {

namespace {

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

// Everything of an element's kinematics the force and the geometric stiffness need.
struct Local {
  int nodes[4];
  double n[4], dn[4];
  Eigen::Vector3d t, m, normal;
  double m_norm = 0.0, beta = 0.0, kappa = 0.0, c_kappa = 0.0, a = 0.0;
};

Local local_kinematics(const BeltModel& belt, const TreadElement& e, const Eigen::VectorXd& q,
                       Eigen::Vector3d* position) {
  Local l;
  const int n_nodes = belt.node_count();
  const double r = belt.radius();
  const double delta = belt.angle_step();
  catmull_rom(e.s, l.n, l.dn);
  const Eigen::Vector3d e_r(e.sin_theta, 0.0, e.cos_theta);
  const Eigen::Vector3d e_t(e.cos_theta, 0.0, -e.sin_theta);
  Eigen::Vector3d p = r * e_r;
  l.t = r * delta * e_t;
  for (int a = 0; a < 4; ++a) {
    const int k = ((e.segment - 1 + a) % n_nodes + n_nodes) % n_nodes;
    l.nodes[a] = k;
    const Eigen::Vector3d u = q.segment<3>(kBeltDofPerNode * k) - belt.reference_position(k);
    p += l.n[a] * u;
    l.t += l.dn[a] * u;
    l.beta += l.n[a] * q(kBeltDofPerNode * k + kBeltTorsion);
    l.kappa += l.n[a] * q(kBeltDofPerNode * k + kBeltBending);
  }
  l.m = normal_map() * l.t;
  l.m_norm = l.m.norm();
  l.normal = l.m / l.m_norm;
  const double b = belt.parameters().width;
  l.c_kappa = b * ((e.eta / b) * (e.eta / b) - 1.0 / 12.0);
  l.a = e.eta * std::sin(l.beta) + l.kappa * l.c_kappa + e.height;
  if (position)
    *position = p + e.eta * std::cos(l.beta) * Eigen::Vector3d::UnitY() + l.a * l.normal;
  return l;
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
  for (int i = 0; i < n_nodes; ++i) {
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
        e.normal_stiffness = p.rubber_modulus * e.area / thickness;
        e.shear_stiffness = e.normal_stiffness / 3.0;
        e.normal_damping = e.normal_stiffness * p.loss_factor / omega;
        e.shear_damping = e.shear_stiffness * p.loss_factor / omega;
        elements_.push_back(e);
        max_lateral_ = std::max(max_lateral_, std::abs(e.eta));
        max_height_ = std::max(max_height_, std::abs(e.height));
      }
    }
  }
}

TreadState initial_tread_state(const TreadModel& tread) {
  TreadState s;
  s.elements.assign(tread.elements().size(), TreadElementState{});
  return s;
}

TreadKinematics tread_kinematics(const BeltModel& belt, const TreadElement& element,
                                 const Eigen::VectorXd& q) {
  TreadKinematics k;
  const Local l = local_kinematics(belt, element, q, &k.position);
  // dn/dT = (I - n n^T) S / |m|
  const Eigen::Matrix3d dn_dt =
      (Eigen::Matrix3d::Identity() - l.normal * l.normal.transpose()) * normal_map() / l.m_norm;
  const Eigen::Vector3d dx_dbeta = -element.eta * std::sin(l.beta) * Eigen::Vector3d::UnitY() +
                                   element.eta * std::cos(l.beta) * l.normal;
  for (int a = 0; a < 4; ++a) {
    k.nodes[a] = l.nodes[a];
    k.jacobian.block<3, 3>(0, 5 * a) =
        l.n[a] * Eigen::Matrix3d::Identity() + l.a * l.dn[a] * dn_dt;
    k.jacobian.col(5 * a + kBeltTorsion) = l.n[a] * dx_dbeta;
    k.jacobian.col(5 * a + kBeltBending) = l.n[a] * l.c_kappa * l.normal;
  }
  return k;
}

// d^2 (F . X) / dq^2 with F fixed: X depends nonlinearly on q through the normal n(T) and the
// torsion beta. With phi = F . n(m), m = S T, r = |m|:
//   grad_m phi = (F - phi n) / r,
//   hess_m phi = -(F n^T + n F^T) / r^2 - phi (I - 3 n n^T) / r^2,
// and F . X = F . P + eta cos(beta) F_y + a phi, a = eta sin(beta) + kappa c_kappa + h.
Eigen::Matrix<double, 20, 20> tread_geometric_stiffness(const BeltModel& belt,
                                                        const TreadElement& element,
                                                        const Eigen::VectorXd& q,
                                                        const Eigen::Vector3d& f) {
  const Local l = local_kinematics(belt, element, q, nullptr);
  const Eigen::Matrix3d s = normal_map();
  const double r = l.m_norm;
  const double phi = f.dot(l.normal);
  const Eigen::Vector3d grad_t = s.transpose() * ((f - phi * l.normal) / r);
  const Eigen::Matrix3d hess_m =
      (-(f * l.normal.transpose() + l.normal * f.transpose()) -
       phi * (Eigen::Matrix3d::Identity() - 3.0 * l.normal * l.normal.transpose())) /
      (r * r);
  const Eigen::Matrix3d hess_t = s.transpose() * hess_m * s;
  const double da_dbeta = element.eta * std::cos(l.beta);
  const double d2_beta = -element.eta * std::cos(l.beta) * f.y() -
                         element.eta * std::sin(l.beta) * phi;
  Eigen::Matrix<double, 20, 20> g = Eigen::Matrix<double, 20, 20>::Zero();
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      g.block<3, 3>(5 * a, 5 * b) = l.a * l.dn[a] * l.dn[b] * hess_t;
      const Eigen::Vector3d pb = l.dn[a] * l.n[b] * grad_t;  // d2/(dp_a dbeta_b), per unit
      g.block<3, 1>(5 * a, 5 * b + kBeltTorsion) = da_dbeta * pb;
      g.block<1, 3>(5 * b + kBeltTorsion, 5 * a) = da_dbeta * pb.transpose();
      g.block<3, 1>(5 * a, 5 * b + kBeltBending) = l.c_kappa * pb;
      g.block<1, 3>(5 * b + kBeltBending, 5 * a) = l.c_kappa * pb.transpose();
      g(5 * a + kBeltTorsion, 5 * b + kBeltTorsion) = l.n[a] * l.n[b] * d2_beta;
    }
  }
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
  out.state.elements.assign(elements.size(), TreadElementState{});
  out.total_force.setZero();
  out.total_moment.setZero();
  out.elements_in_contact = out.elements_sliding = out.elements_tested = 0;
  out.contact_area = out.peak_pressure = out.friction_power = 0.0;
  out.damping_power = out.clipped_normal_power = 0.0;
  out.patch_min.setConstant(std::numeric_limits<double>::infinity());
  out.patch_max.setConstant(-std::numeric_limits<double>::infinity());
  std::vector<Eigen::Triplet<double>> tk, tc;
  struct SegmentBlock {
    bool used = false;
    int nodes[4] = {0, 0, 0, 0};
    Eigen::Matrix<double, 20, 20> k, c;
  };
  std::map<int, SegmentBlock> blocks;  // by segment, in segment order (deterministic)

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
  const double reach_z = tread.max_height() + tread.max_lateral() * tilt + 0.005;
  const double reach_xy = tread.max_height() + tread.max_lateral() + 0.005;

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

  for (std::size_t idx = 0; idx < elements.size(); ++idx) {
    const TreadElement& e = elements[idx];
    if (!near[static_cast<std::size_t>(e.segment)]) continue;
    ++out.elements_tested;
    // position first; the Jacobian only for elements that touch
    Eigen::Vector3d x_local;
    local_kinematics(belt, e, q, &x_local);
    const Eigen::Vector3d xw = rim.position + rot * x_local;
    const double spacing = tread.parameters().plane_spacing;
    // the plane height is the mean of three heights within +-spacing: above their bound, no touch
    if (xw.z() > road.max_height(xw.x() - spacing, xw.x() + spacing, xw.y() - spacing,
                                 xw.y() + spacing, t))
      continue;
    const RoadPlane plane = tangent_plane(road, xw.x(), xw.y(), t, spacing);
    const Eigen::Vector3d& nr = plane.normal;
    const double penetration = nr.z() * (plane.height_m - xw.z());
    if (!(penetration > 0.0)) continue;
    const TreadKinematics kin = tread_kinematics(belt, e, q);

    // local velocity: X_dot = J q_dot in the rim frame
    Eigen::Matrix<double, 20, 1> qd;
    for (int a = 0; a < 4; ++a) qd.segment<5>(5 * a) = v.segment<5>(kBeltDofPerNode * kin.nodes[a]);
    const Eigen::Vector3d x_dot = kin.jacobian * qd;
    const RoadSample sample = road.sample(xw.x(), xw.y(), t);
    const Eigen::Vector3d xw_dot =
        quasi_static ? Eigen::Vector3d::Zero().eval()
                     : (rim.velocity + omega_x * (rot * kin.position) + rot * x_dot).eval();
    const Eigen::Vector3d vs = quasi_static ? Eigen::Vector3d::Zero().eval()
                                            : sample.surface_velocity_mps;
    const double penetration_rate = -nr.dot(xw_dot - vs);
    const double cn = quasi_static ? 0.0 : e.normal_damping;
    double fn = e.normal_stiffness * penetration + cn * penetration_rate;
    Eigen::RowVector3d dfn_dx = -e.normal_stiffness * nr.transpose();
    Eigen::RowVector3d dfn_dv = -cn * nr.transpose();
    if (fn <= 0.0) {  // separating faster than the rubber recovers: touching, no force
      // the spring's energy k_n delta^2 / 2 falls while no force does work: a loss of the law
      if (!quasi_static)
        out.clipped_normal_power +=
            e.normal_stiffness * penetration * std::max(0.0, -penetration_rate);
      fn = 0.0;
      dfn_dx.setZero();
      dfn_dv.setZero();
    } else {
      out.damping_power += cn * penetration_rate * penetration_rate;  // normal damper
    }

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
      ss.anchor = in.position - (in.velocity - in.surface_velocity) * tau - in.surface_velocity * dt;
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
      in.contact_pressure = fn / e.area;
      in.time_step = dt;
      in.friction_scale = sample.friction_scale;
      StickSlipElement se;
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
        if (ssr.state.sticking) ssr.df_dv -= e.shear_stiffness * tau * Eigen::Matrix2d::Identity();
      }
    }

    TreadElementState& now = out.state.elements[idx];
    now.in_contact = true;
    now.sticking = ssr.state.sticking;
    now.normal_force = fn;
    now.anchor = xw + basis * (ssr.state.anchor - in.position);

    const Eigen::Vector3d fw = fn * nr + basis * ssr.force;
    const Eigen::Vector3d f_rim = rot.transpose() * fw;
    Eigen::Matrix<double, 20, 1> fl = kin.jacobian.transpose() * f_rim;
    for (int a = 0; a < 4; ++a)
      out.force.segment<5>(kBeltDofPerNode * kin.nodes[a]) += fl.segment<5>(5 * a);

    out.total_force += fw;
    out.total_moment += (xw - rim.position).cross(fw);
    ++out.elements_in_contact;
    if (!ssr.state.sticking) ++out.elements_sliding;
    out.contact_area += e.area;
    out.peak_pressure = std::max(out.peak_pressure, fn / e.area);
    out.friction_power += ssr.friction_power;
    out.patch_min = out.patch_min.cwiseMin(xw.head<2>());
    out.patch_max = out.patch_max.cwiseMax(xw.head<2>());

    if (!options.with_jacobians) continue;
    // world tangents: dF_w/dX_w and dF_w/dX_w_dot
    const Eigen::Matrix3d kw = nr * dfn_dx +
                               basis * (ssr.df_dp * basis.transpose() + ssr.df_dfn * dfn_dx);
    const Eigen::Matrix3d cw = nr * dfn_dv +
                               basis * (ssr.df_dv * basis.transpose() + ssr.df_dfn * dfn_dv);
    // rim frame: X_w = c + Q X, X_w_dot = c_dot + omega x (Q X) + Q X_dot
    const Eigen::Matrix3d k_rim = rot.transpose() * (kw * rot + cw * omega_x * rot);
    const Eigen::Matrix3d c_rim = rot.transpose() * cw * rot;
    // The term d(J q_dot)/dq of the rate is left out of the tangent (it vanishes at rest and is
    // of the order of the belt's deformation rate, not the rolling speed).
    // Elements of one segment share its four nodes: their 20 x 20 blocks are summed per segment
    // and scattered once (a few hundred elements touch, but only a dozen segments).
    SegmentBlock& blk = blocks[e.segment];
    if (!blk.used) {
      blk.used = true;
      blk.k.setZero();
      blk.c.setZero();
      for (int a = 0; a < 4; ++a) blk.nodes[a] = kin.nodes[a];
    }
    // small fixed-size products, coefficient by coefficient (no GEMM kernel set-up)
    const Eigen::Matrix<double, 3, 20> kj = k_rim.lazyProduct(kin.jacobian);
    blk.k.noalias() += kin.jacobian.transpose().lazyProduct(kj);
    blk.k += tread_geometric_stiffness(belt, e, q, f_rim);
    if (!quasi_static) {
      const Eigen::Matrix<double, 3, 20> cj = c_rim.lazyProduct(kin.jacobian);
      blk.c.noalias() += kin.jacobian.transpose().lazyProduct(cj);
    }
  }
  if (options.with_jacobians) {
    for (const auto& [segment, blk] : blocks) {
      (void)segment;
      for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
          for (int r = 0; r < 5; ++r)
            for (int c = 0; c < 5; ++c) {
              const int gi = kBeltDofPerNode * blk.nodes[a] + r;
              const int gj = kBeltDofPerNode * blk.nodes[b] + c;
              tk.emplace_back(gi, gj, blk.k(5 * a + r, 5 * b + c));
              if (!quasi_static) tc.emplace_back(gi, gj, blk.c(5 * a + r, 5 * b + c));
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
