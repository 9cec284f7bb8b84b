// The FTire belt structure: parameters, the built model and the force assembly
// (ftire/belt_model.h). The assembly only scatters kernels (ftire/belt_elements.h).
#include "ftire/belt_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numbers>
#include <sstream>

#include "ftire/error.h"

namespace ftire {

namespace {

using Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

std::string check_non_negative(const std::string& name, double v) {
  if (!std::isfinite(v) || v < 0.0) {
    std::ostringstream s;
    s << name << " must be finite and >= 0, found " << v;
    return s.str();
  }
  return {};
}

std::string check_positive(const std::string& name, double v) {
  if (!std::isfinite(v) || v <= 0.0) {
    std::ostringstream s;
    s << name << " must be finite and > 0, found " << v;
    return s.str();
  }
  return {};
}

std::string check_element(const std::string& name, const DistributedRimElement& e) {
  for (const auto& [field, value] :
       {std::pair<const char*, double>{"stiffness", e.stiffness},
        {"damping", e.damping},
        {"maxwell_stiffness", e.maxwell_stiffness},
        {"maxwell_damping", e.maxwell_damping},
        {"friction_stiffness", e.friction_stiffness},
        {"friction_force", e.friction_force}})
    if (auto m = check_non_negative(name + "." + field, value); !m.empty()) return m;
  // sensitivities may have either sign: the law clamps the scale at 0
  for (const auto& [field, value] :
       {std::pair<const char*, double>{"stiffness_quadratic", e.stiffness_quadratic},
        {"stiffness_cubic", e.stiffness_cubic},
        {"pressure_sensitivity", e.pressure_sensitivity},
        {"damping_pressure_sensitivity", e.damping_pressure_sensitivity},
        {"friction_stiffness_pressure_sensitivity",
         e.friction_stiffness_pressure_sensitivity.value_or(0.0)},
        {"quadratic_pressure_sensitivity", e.quadratic_pressure_sensitivity.value_or(0.0)},
        {"friction_force_pressure_sensitivity", e.friction_force_pressure_sensitivity}})
    if (!std::isfinite(value)) return name + "." + field + " must be finite";
  if (e.maxwell_stiffness > 0.0 && !(e.maxwell_damping > 0.0))
    return name + ".maxwell_damping must be > 0 where maxwell_stiffness > 0";
  return {};
}

std::string check_rotational(const std::string& name, const DistributedRotationalElement& e) {
  if (auto m = check_non_negative(name + ".stiffness", e.stiffness); !m.empty()) return m;
  if (auto m = check_non_negative(name + ".damping", e.damping); !m.empty()) return m;
  if (!std::isfinite(e.pressure_sensitivity) || !std::isfinite(e.damping_pressure_sensitivity))
    return name + ": pressure sensitivities must be finite";
  return {};
}

std::string check_flange(const DistributedFlange& f, double radius) {
  for (const auto& [field, value] :
       {std::pair<const char*, double>{"engage_radius", f.engage_radius},
        {"stiffness", f.stiffness},
        {"stiffness_quadratic", f.stiffness_quadratic},
        {"damping", f.damping}})
    if (auto m = check_non_negative(std::string("flange.") + field, value); !m.empty()) return m;
  if (!f.enabled()) {
    // a stiffness without the radius would be dropped silently
    if (f.stiffness > 0.0 || f.stiffness_quadratic > 0.0 || f.damping > 0.0)
      return "flange.engage_radius must be > 0 where a flange stiffness or damping is given";
    return {};
  }
  if (!(f.engage_radius < radius)) {
    std::ostringstream s;
    s << "flange.engage_radius must be < radius " << radius
      << " (open in the reference configuration), found " << f.engage_radius;
    return s.str();
  }
  if (!(f.stiffness > 0.0 || f.stiffness_quadratic > 0.0))
    return "flange.stiffness or flange.stiffness_quadratic must be > 0 where flange.engage_radius "
           "is given";
  return {};
}

std::string check_coupling(const std::string& name, const BeltCoupling& c) {
  if (auto m = check_non_negative(name + ".stiffness", c.stiffness); !m.empty()) return m;
  if (!std::isfinite(c.pressure_sensitivity)) return name + ".pressure_sensitivity must be finite";
  return {};
}

RimElementLaw per_node(const DistributedRimElement& e, double arc, double p, double p_ref) {
  const auto s = [&](double c) { return pressure_scaled(c, e.pressure_sensitivity, p, p_ref); };
  RimElementLaw law;
  law.stiffness = arc * s(e.stiffness);
  law.stiffness_quadratic =
      arc * pressure_scaled(e.stiffness_quadratic,
                            e.quadratic_pressure_sensitivity.value_or(e.pressure_sensitivity), p, p_ref);
  law.stiffness_cubic = arc * s(e.stiffness_cubic);
  law.damping = arc * pressure_scaled(e.damping, e.damping_pressure_sensitivity, p, p_ref);
  law.maxwell_stiffness = arc * s(e.maxwell_stiffness);
  law.maxwell_damping = arc * e.maxwell_damping;
  law.friction_stiffness =
      arc * pressure_scaled(e.friction_stiffness,
                            e.friction_stiffness_pressure_sensitivity.value_or(e.pressure_sensitivity),
                            p, p_ref);
  law.friction_force =
      arc * pressure_scaled(e.friction_force, e.friction_force_pressure_sensitivity, p, p_ref);
  return law;
}

RimElementLaw per_node(const DistributedRotationalElement& e, double arc, double p,
                       double p_ref) {
  RimElementLaw law;
  law.stiffness = arc * pressure_scaled(e.stiffness, e.pressure_sensitivity, p, p_ref);
  law.damping = arc * pressure_scaled(e.damping, e.damping_pressure_sensitivity, p, p_ref);
  return law;
}

// scatter helpers: global DOF index of local coordinate k of node i
int dof(int i, int k) { return kBeltDofPerNode * i + k; }

// e_t(theta) = (cos theta, 0, -sin theta), the axis of the torsion DOF beta
Vector3d tangent(double theta) { return {std::cos(theta), 0.0, -std::sin(theta)}; }

using Triplets = std::vector<Eigen::Triplet<double>>;

// Power [W] of the Maxwell damper and the friction slider of one element over a step of length
// h [s] from `before` to `after`: c_m q_m_dot^2 + F_f |s_dot| with the rates the state changes
// over h (a slipping slider carries exactly F_f); zero for a frozen or relaxed step.
double internal_state_power(const RimElementLaw& law, const RimElementState& before,
                            const RimElementState& after, double h) {
  if (!(h > 0.0 && std::isfinite(h))) return 0.0;
  const double qm_dot = (after.maxwell - before.maxwell) / h;
  return law.maxwell_damping * qm_dot * qm_dot +
         law.friction_force * std::abs(after.slip - before.slip) / h;
}

template <class Block>
void add_block(Triplets& t, const int* rows, int n_rows, const int* cols, int n_cols,
               const Block& b) {
  for (int r = 0; r < n_rows; ++r)
    for (int c = 0; c < n_cols; ++c) t.emplace_back(rows[r], cols[c], b(r, c));
}

}  // namespace

double pressure_scaled(double reference_value, double pressure_sensitivity, double pressure,
                       double reference_pressure) {
  return reference_value *
         std::max(0.0, 1.0 + pressure_sensitivity * (pressure / reference_pressure - 1.0));
}

std::string BeltParameters::Validate() const {
  if (node_count < 8 || node_count > 400) {
    std::ostringstream s;
    s << "node_count must be in [8, 400], found " << node_count;
    return s.str();
  }
  for (const auto& [field, value] : {std::pair<const char*, double>{"radius", radius},
                                     {"width", width},
                                     {"mass", mass},
                                     {"reference_pressure", reference_pressure}})
    if (auto m = check_positive(field, value); !m.empty()) return m;
  if (auto m = check_element("radial", radial); !m.empty()) return m;
  if (auto m = check_element("tangential", tangential); !m.empty()) return m;
  if (auto m = check_element("lateral", lateral); !m.empty()) return m;
  if (auto m = check_rotational("torsion_to_rim", torsion_to_rim); !m.empty()) return m;
  if (!(pressure_width >= 0.0 && pressure_width <= 2.0 * width))
    return "pressure_width must be in [0, 2 width] (0: width)";
  if (!std::isfinite(pressure_width_sensitivity)) return "pressure_width_sensitivity must be finite";
  if (auto m = check_rotational("lateral_bending_to_rim", lateral_bending_to_rim); !m.empty())
    return m;
  if (auto m = check_flange(flange, radius); !m.empty()) return m;
  if (auto m = check_coupling("extension", extension); !m.empty()) return m;
  if (auto m = check_coupling("in_plane_bending", in_plane_bending); !m.empty()) return m;
  if (auto m = check_coupling("out_of_plane_bending", out_of_plane_bending); !m.empty()) return m;
  if (auto m = check_coupling("torsion", torsion); !m.empty()) return m;
  if (!(extension.stiffness > 0.0)) return "extension.stiffness must be > 0";
  return {};
}

BeltModel::BeltModel(const BeltParameters& parameters) : parameters_(parameters) {
  if (const std::string m = parameters_.Validate(); !m.empty())
    throw InputError("belt parameters: " + m);
  const int n = parameters_.node_count;
  const double r = parameters_.radius, b = parameters_.width;
  angle_step_ = 2.0 * kPi / n;
  arc_length_ = r * angle_step_;
  chord_length_ = 2.0 * r * std::sin(0.5 * angle_step_);
  node_mass_ = parameters_.mass / n;
  torsion_inertia_ = node_mass_ * b * b / 12.0;
  bending_inertia_ = node_mass_ * b * b / 180.0;
  mass_diagonal_.resize(dof_count());
  for (int i = 0; i < n; ++i) {
    mass_diagonal_.segment<3>(dof(i, 0)).setConstant(node_mass_);
    mass_diagonal_(dof(i, kBeltTorsion)) = torsion_inertia_;
    mass_diagonal_(dof(i, kBeltBending)) = bending_inertia_;
  }
  reference_positions_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double th = node_angle(i);
    reference_positions_[static_cast<std::size_t>(i)] =
        parameters_.radius * Vector3d(std::sin(th), 0.0, std::cos(th));
  }
}

double BeltModel::node_angle(int i) const { return angle_step_ * i; }

Vector3d BeltModel::reference_position(int i) const {
  return reference_positions_[static_cast<std::size_t>(i)];
}

RimElementLaw BeltModel::rim_law(RimDirection direction, double p) const {
  const double pr = parameters_.reference_pressure;
  switch (direction) {
    case RimDirection::kRadial: return per_node(parameters_.radial, arc_length_, p, pr);
    case RimDirection::kTangential: return per_node(parameters_.tangential, arc_length_, p, pr);
    case RimDirection::kLateral: return per_node(parameters_.lateral, arc_length_, p, pr);
  }
  return {};
}

RimElementLaw BeltModel::torsion_law(double p) const {
  return per_node(parameters_.torsion_to_rim, arc_length_, p, parameters_.reference_pressure);
}

RimElementLaw BeltModel::bending_law(double p) const {
  return per_node(parameters_.lateral_bending_to_rim, arc_length_, p,
                  parameters_.reference_pressure);
}

FlangeLaw BeltModel::flange_law() const {
  const DistributedFlange& f = parameters_.flange;
  return {f.engage_radius, arc_length_ * f.stiffness, arc_length_ * f.stiffness_quadratic,
          arc_length_ * f.damping};
}

double BeltModel::pretension(double p) const {
  return p * pressure_width(p) * parameters_.radius * std::cos(0.5 * angle_step_);
}

double BeltModel::pressure_width(double p) const {
  const double b = parameters_.pressure_width > 0.0 ? parameters_.pressure_width : parameters_.width;
  return pressure_scaled(b, parameters_.pressure_width_sensitivity, p, parameters_.reference_pressure);
}

namespace {
double scaled(const BeltCoupling& c, double p, double p_ref) {
  return pressure_scaled(c.stiffness, c.pressure_sensitivity, p, p_ref);
}
}  // namespace

double BeltModel::extension_stiffness(double p) const {
  return scaled(parameters_.extension, p, parameters_.reference_pressure) / chord_length_;
}
double BeltModel::in_plane_bending_stiffness(double p) const {
  return scaled(parameters_.in_plane_bending, p, parameters_.reference_pressure) / chord_length_;
}
double BeltModel::out_of_plane_bending_stiffness(double p) const {
  return scaled(parameters_.out_of_plane_bending, p, parameters_.reference_pressure) *
         chord_length_;
}
double BeltModel::torsion_coupling_stiffness(double p) const {
  return scaled(parameters_.torsion, p, parameters_.reference_pressure) * chord_length_;
}

BeltState reference_state(const BeltModel& model) {
  BeltState s;
  const int n = model.node_count();
  s.position = Eigen::VectorXd::Zero(model.dof_count());
  for (int i = 0; i < n; ++i) s.position.segment<3>(dof(i, 0)) = model.reference_position(i);
  s.velocity = Eigen::VectorXd::Zero(model.dof_count());
  s.acceleration = Eigen::VectorXd::Zero(model.dof_count());
  s.rim.assign(static_cast<std::size_t>(kRimElementsPerNode * n), RimElementState{});
  return s;
}

double belt_kinetic_energy(const BeltModel& model, const Eigen::VectorXd& v) {
  return 0.5 * v.dot(model.mass_diagonal().cwiseProduct(v));
}

void evaluate_belt(const BeltModel& model, const BeltConditions& c, const BeltState& previous,
                   const Eigen::VectorXd& q, const Eigen::VectorXd& v, double time_step,
                   bool with_jacobians, BeltForces& out) {
  const int n = model.node_count();
  const int ndof = model.dof_count();
  assert(q.size() == ndof && v.size() == ndof);
  assert(previous.rim.size() == static_cast<std::size_t>(kRimElementsPerNode * n));
  const double p = c.pressure;
  const double r = model.radius();
  const double l0 = model.chord_length();

  out.force = Eigen::VectorXd::Zero(ndof);
  out.rim.resize(previous.rim.size());
  out.energy = BeltEnergy{};
  out.dissipation_power = 0.0;
  out.rim_force.setZero();
  out.rim_moment.setZero();
  Triplets& tk = out.stiffness_triplets;
  Triplets& tc = out.damping_triplets;
  tk.clear();
  tc.clear();
  if (with_jacobians) {
    tk.reserve(static_cast<std::size_t>(n) * 330);
    tc.reserve(static_cast<std::size_t>(n) * 24);
  }

  const RimElementLaw laws[3] = {model.rim_law(RimDirection::kRadial, p),
                                 model.rim_law(RimDirection::kTangential, p),
                                 model.rim_law(RimDirection::kLateral, p)};
  const RimDirection dirs[3] = {RimDirection::kRadial, RimDirection::kTangential,
                                RimDirection::kLateral};
  const RimElementLaw torsion_law = model.torsion_law(p);
  const RimElementLaw bending_law = model.bending_law(p);
  const double t0 = model.pretension(p);
  const double k_ext = model.extension_stiffness(p);
  const double k_in = model.in_plane_bending_stiffness(p);
  const double k_out = model.out_of_plane_bending_stiffness(p);
  const double k_tor = model.torsion_coupling_stiffness(p);
  const double pb = p * model.pressure_width(p);
  const double omega_y = c.rim.angular_velocity.y();
  const Eigen::Vector4d a_out = out_of_plane_bending_measure(l0, r);
  const Eigen::Vector4d a_tor = torsion_coupling_measure(l0, r);
  const bool flange = model.parameters().flange.enabled();
  const FlangeLaw flange_law = model.flange_law();
  const double width = model.parameters().width;

  // The rim reaction, by Newton's third law: an element written in the rim frame that puts
  // the force f on a node at p and the generalized force f_beta on its torsion DOF (a moment
  // f_beta e_t(theta)) puts -f and -(p x f + f_beta e_t) on the rim.
  const auto react = [&](const Vector3d& at, const Vector3d& f, double f_beta, double theta) {
    out.rim_force -= f;
    out.rim_moment -= at.cross(f) + f_beta * tangent(theta);
  };

  const auto pos = [&](const Eigen::VectorXd& x, int i) -> Vector3d {
    return x.segment<3>(dof(i, 0));
  };

  for (int i = 0; i < n; ++i) {
    const int im = (i + n - 1) % n, ip = (i + 1) % n;
    const Vector3d pi = pos(q, i), vi = pos(v, i), pi_prev = pos(previous.position, i);
    const int ti[3] = {dof(i, 0), dof(i, 1), dof(i, 2)};
    const double theta = model.node_angle(i);

    // node-rim elements along e_r, e_t, e_y
    for (int d = 0; d < 3; ++d) {
      const std::size_t e = static_cast<std::size_t>(kRimElementsPerNode * i + d);
      const NodeRimResult nr = node_rim_element(laws[d], dirs[d], theta, r, previous.rim[e],
                                                pi_prev, pi, vi, time_step);
      out.force.segment<3>(ti[0]) += nr.force;
      react(pi, nr.force, 0.0, theta);
      out.rim[e] = nr.scalar.state;
      out.energy.elastic += nr.scalar.energy;
      // damper power c (g . v)^2 = v^T (-df/dv) v, plus Maxwell damper and friction slider
      out.dissipation_power += -vi.dot(nr.dforce_dv * vi) +
                               internal_state_power(laws[d], previous.rim[e], nr.scalar.state,
                                                    time_step);
      if (with_jacobians) {
        add_block(tk, ti, 3, ti, 3, nr.dforce_dp);
        add_block(tc, ti, 3, ti, 3, nr.dforce_dv);
      }
    }
    // torsion and lateral bending to the rim: the DOF is the elongation itself
    for (int d = 3; d < 5; ++d) {
      const std::size_t e = static_cast<std::size_t>(kRimElementsPerNode * i + d);
      const int k = dof(i, d);
      const RimElementStep st = rim_element_step(d == 3 ? torsion_law : bending_law,
                                                 previous.rim[e], previous.position(k), q(k),
                                                 v(k), time_step);
      out.force(k) -= st.force;
      // torsion: a moment about e_t on the rim; lateral bending: none (kappa has zero mean)
      if (d == 3) react(pi, Vector3d::Zero(), -st.force, theta);
      out.rim[e] = st.state;
      out.energy.elastic += st.energy;
      out.dissipation_power += st.dforce_drate * v(k) * v(k);
      if (with_jacobians) {
        tk.emplace_back(k, k, -st.dforce_dd);
        tc.emplace_back(k, k, -st.dforce_drate);
      }
    }

    // flange springs, one per side, on (x, z, beta, kappa); their blocks are stored also while
    // both are open so that the Jacobian pattern does not depend on the state
    if (flange) {
      const int fi[4] = {dof(i, kBeltX), dof(i, kBeltZ), dof(i, kBeltTorsion),
                         dof(i, kBeltBending)};
      Eigen::Vector4d u, ud;
      for (int a = 0; a < 4; ++a) {
        u(a) = q(fi[a]);
        ud(a) = v(fi[a]);
      }
      Eigen::Matrix4d jk = Eigen::Matrix4d::Zero(), jc = Eigen::Matrix4d::Zero();
      for (const double side : {1.0, -1.0}) {
        const FlangeResult fl = flange_spring(flange_law, side, width, u, ud);
        for (int a = 0; a < 4; ++a) out.force(fi[a]) += fl.force_u(a);
        out.energy.elastic += fl.energy;
        react(pi, Vector3d(fl.force_u(0), 0.0, fl.force_u(1)), fl.force_u(2), theta);
        out.dissipation_power += -ud.dot(fl.dforce_dv * ud);  // c g_dot^2 while engaged
        jk += fl.dforce_du;
        jc += fl.dforce_dv;
      }
      if (with_jacobians) {
        add_block(tk, fi, 4, fi, 4, jk);
        add_block(tc, fi, 4, fi, 4, jc);
      }
    }

    // rim-frame inertia
    {
      const NodeInertiaResult in = node_inertia(model.node_mass(), c.rim, pi, vi);
      out.force.segment<3>(ti[0]) += in.force;
      out.energy.centrifugal += in.centrifugal_potential;
      const SectionInertiaResult tr =
          torsion_inertia(model.torsion_inertia(), omega_y, q(dof(i, kBeltTorsion)));
      const SectionInertiaResult br =
          bending_inertia(model.bending_inertia(), omega_y, q(dof(i, kBeltBending)));
      out.force(dof(i, kBeltTorsion)) += tr.force;
      out.force(dof(i, kBeltBending)) += br.force;
      out.energy.centrifugal += tr.centrifugal_potential + br.centrifugal_potential;
      if (with_jacobians) {
        add_block(tk, ti, 3, ti, 3, in.dforce_dp);
        add_block(tc, ti, 3, ti, 3, in.dforce_dv);
        tk.emplace_back(dof(i, kBeltTorsion), dof(i, kBeltTorsion), tr.dforce_dq);
        tk.emplace_back(dof(i, kBeltBending), dof(i, kBeltBending), br.dforce_dq);
      }
    }

    // chord (i, i+1): extension, pressure, torsion coupling
    {
      const Vector3d pj = pos(q, ip);
      const int idx[6] = {dof(i, 0), dof(i, 1), dof(i, 2), dof(ip, 0), dof(ip, 1), dof(ip, 2)};
      const PairResult ext = belt_extension(pi, pj, t0, k_ext, l0);
      const PairResult pr = pressure_segment(pi, pj, pb);
      for (int a = 0; a < 6; ++a) out.force(idx[a]) += ext.force(a) + pr.force(a);
      // extension is a central force: no reaction. The pressure load of the closed belt has
      // no resultant; its couple, sum p x f of f_i = p b/2 (-z_j, 0, x_j),
      // f_j = p b/2 (z_i, 0, -x_i), is p b/2 (y_i x_j - y_j x_i, 0, y_i z_j - y_j z_i)
      out.rim_moment -= 0.5 * pb *
                        Vector3d(pi.y() * pj.x() - pj.y() * pi.x(), 0.0,
                                 pi.y() * pj.z() - pj.y() * pi.z());
      out.energy.elastic += ext.energy;
      out.energy.pressure += pr.energy;
      if (with_jacobians) {
        add_block(tk, idx, 6, idx, 6, ext.jacobian);
        add_block(tk, idx, 6, idx, 6, pr.jacobian);
      }
      const int ti4[4] = {dof(i, kBeltTorsion), dof(ip, kBeltTorsion), dof(i, kBeltY),
                          dof(ip, kBeltY)};
      Eigen::Vector4d u;
      for (int a = 0; a < 4; ++a) u(a) = q(ti4[a]);
      const LinearSpringResult<4> tor = linear_measure_spring<4>(a_tor, u, k_tor);
      for (int a = 0; a < 4; ++a) out.force(ti4[a]) += tor.force(a);
      // torsion coupling and both bendings measure the belt in the rim frame (y and beta
      // relative to the rim, projection on its wheel plane): they have no resultant, but a
      // couple of second order in the deformation, and its counterpart is on the rim
      react(pi, Vector3d(0.0, tor.force(2), 0.0), tor.force(0), theta);
      react(pj, Vector3d(0.0, tor.force(3), 0.0), tor.force(1), model.node_angle(ip));
      out.energy.elastic += tor.energy;
      if (with_jacobians) add_block(tk, ti4, 4, ti4, 4, tor.jacobian);
    }

    // node i between its neighbours: in-plane and out-of-plane bending
    {
      const int idx[9] = {dof(im, 0), dof(im, 1), dof(im, 2), dof(i, 0),  dof(i, 1),
                          dof(i, 2),  dof(ip, 0), dof(ip, 1), dof(ip, 2)};
      const Vector3d pm = pos(q, im), pp = pos(q, ip);
      const TripleResult bend = in_plane_bending(pm, pi, pp, k_in, model.angle_step());
      for (int a = 0; a < 9; ++a) out.force(idx[a]) += bend.force(a);
      react(pm, bend.force.segment<3>(0), 0.0, 0.0);
      react(pi, bend.force.segment<3>(3), 0.0, 0.0);
      react(pp, bend.force.segment<3>(6), 0.0, 0.0);
      out.energy.elastic += bend.energy;
      if (with_jacobians) add_block(tk, idx, 9, idx, 9, bend.jacobian);

      const int oi[4] = {dof(im, kBeltY), dof(i, kBeltY), dof(ip, kBeltY), dof(i, kBeltTorsion)};
      Eigen::Vector4d u;
      for (int a = 0; a < 4; ++a) u(a) = q(oi[a]);
      const LinearSpringResult<4> ob = linear_measure_spring<4>(a_out, u, k_out);
      for (int a = 0; a < 4; ++a) out.force(oi[a]) += ob.force(a);
      react(pm, Vector3d(0.0, ob.force(0), 0.0), 0.0, 0.0);
      react(pi, Vector3d(0.0, ob.force(1), 0.0), ob.force(3), theta);
      react(pp, Vector3d(0.0, ob.force(2), 0.0), 0.0, 0.0);
      out.energy.elastic += ob.energy;
      if (with_jacobians) add_block(tk, oi, 4, oi, 4, ob.jacobian);
    }
  }

  assert(c.external_force.size() == 0 || c.external_force.size() == ndof);
  if (c.external_force.size() == ndof) out.force += c.external_force;
  if (with_jacobians) {
    out.stiffness_scatter.assemble(tk, ndof, ndof, out.stiffness);
    out.damping_scatter.assemble(tc, ndof, ndof, out.damping);
  }
}

}  // namespace ftire
