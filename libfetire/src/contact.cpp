#include "fetire/contact.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "ftire/error.h"

namespace fetire {

namespace {
// step of the central differences on curved road parts [m]: truncation ~h^2 / (edge radius)^2
// (1e-8 for a 1 mm edge), round-off ~eps F / (h k_n) (1e-8 for 100 N on 1e6 N/m)
constexpr double kPlaneDifferenceStep = 1e-7;
}  // namespace

ContactNodeResult contact_node(const ContactNodeParams& params, const ContactFriction& friction,
                               const ContactPlane& plane, const ContactNodeHistory& previous,
                               const Eigen::Vector3d& x, bool extended) {
  assert(params.normal_penalty_n_m > 0.0 && params.tributary_area_m2 > 0.0);
  ContactNodeResult r;
  const Eigen::Vector3d& n = plane.normal;
  // g = n . (x - p0); F_n = lambda - k_n g where positive
  r.gap_m = n.dot(x - plane.point);
  const double fn = previous.multiplier_n - params.normal_penalty_n_m * r.gap_m;
  if (!(fn > 0.0) && !extended) {
    r.history = ContactNodeHistory{0.0, x - r.gap_m * n, true, 0.0};
    return r;
  }
  r.active = true;
  r.normal_force_n = fn;
  // dF_n/dx = -k_n n: the normal part of K is k_n n n^T
  r.stiffness_n_m = params.normal_penalty_n_m * n * n.transpose();
  r.force_n = fn * n;
  // committing keeps lambda (Uzawa updates are RoadContact::augment's); the next step's frozen
  // friction bound is this F_n
  r.history = ContactNodeHistory{previous.multiplier_n, previous.anchor, true, fn};
  if (friction.model == FrictionModel::kFrictionless || !(plane.friction_scale > 0.0)) {
    r.history.anchor = x - r.gap_m * n;
    return r;
  }

  // the 2-D return mapping in the plane's basis E = [t1 t2], the anchor at the 2-D origin, with
  // the Coulomb limit at F_n or at the frozen bound F_b
  assert(friction.law && params.tangential_penalty_n_m > 0.0 && friction.pseudo_time_step_s > 0.0);
  const bool frozen = friction.bound == FrictionBound::kFrozen;
  // frozen: F_b, but never above the current F_n, so that a node lifting off loses its friction
  // continuously (an uncapped F_b dropped to 0 at F_n = 0: a jump of mu F_b in the residual that
  // Newton cannot converge across); the cap's dF_b/dF_n is left out of K (see contact.h)
  const double fb_frozen = std::max(0.0, previous.friction_bound_n);
  const double fb = frozen ? (friction.cap_bound ? std::min(fn, fb_frozen) : fb_frozen) : std::max(0.0, fn);
  Eigen::Matrix<double, 3, 2> E;
  E.col(0) = plane.t1;
  E.col(1) = plane.t2;
  ftire::StickSlipInput in;
  in.position = E.transpose() * (x - previous.anchor);  // s
  in.normal_force = fb;
  in.contact_pressure = fb / params.tributary_area_m2;
  in.time_step = friction.pseudo_time_step_s;
  in.friction_scale = plane.friction_scale;
  const ftire::StickSlipElement spring{params.tangential_penalty_n_m, 0.0};
  const ftire::StickSlipResult ss =
      ftire::stick_slip_update(*friction.law, spring, ftire::StickSlipState{Eigen::Vector2d::Zero(), previous.sticking}, in);
  r.sliding = !ss.state.sticking;
  r.force_n += E * ss.force;
  // K += -E (df_t/ds) E^T + k_n E (df_t/dF_n) n^T, eq. (2)
  r.stiffness_n_m -= E * ss.df_dp * E.transpose();
  if (!frozen) r.stiffness_n_m += params.normal_penalty_n_m * (E * ss.df_dfn) * n.transpose();
  r.history.anchor = previous.anchor + E * ss.state.anchor;
  r.history.sticking = ss.state.sticking;
  if (frozen) {
    // the friction force the current F_n would allow: on the cone mu F_n when sliding, inside
    // mu_adh F_n when sticking
    if (r.sliding) {
      r.friction_bound_error_n = ss.mu * std::abs(fn - fb);
    } else {
      const double mu_adh = plane.friction_scale * friction.law->mu_adhesion(fn / params.tributary_area_m2);
      r.friction_bound_error_n = std::max(0.0, ss.force.norm() - mu_adh * fn);
    }
  }
  return r;
}

// ---------------------------------------------------------------------------------------------

ftire::Friction ContactOptions::default_friction(double mu) {
  ftire::Friction f;
  f.adhesion = mu;
  f.sliding.sliding_speed = {0.0};
  f.sliding.mu = {mu};
  return f;
}

std::string ContactOptions::Validate() const {
  if (!(penalty_factor >= 1.0) || !std::isfinite(penalty_factor)) return "penalty_factor must be >= 1";
  if (!(tangential_penalty_factor >= 1.0) || !std::isfinite(tangential_penalty_factor))
    return "tangential_penalty_factor must be >= 1";
  if (!(penetration_tolerance_m > 0.0)) return "penetration_tolerance_m must be > 0";
  if (!(friction_bound_tolerance > 0.0)) return "friction_bound_tolerance must be > 0";
  if (max_augmentations < 0) return "max_augmentations must be >= 0";
  if (!(pseudo_time_step_s > 0.0)) return "pseudo_time_step_s must be > 0";
  if (!(plane_spacing_m > 0.0)) return "plane_spacing_m must be > 0";
  return "";
}

RoadContact::RoadContact(const TireDesign& design, const FeModel& model, const ftire::Road& road,
                         const ContactOptions& options)
    : road_(&road), options_(options), law_(options.friction_data) {
  if (std::string e = options.Validate(); !e.empty()) throw ftire::InputError("contact options: " + e);
  const TireMesh& mesh = model.mesh();
  // tread nodes per quad, for the tributary area A_t = quad area / count (as the model's
  // coupling elements take it)
  std::vector<int> per_quad(mesh.quads.size(), 0);
  for (const auto& t : mesh.tread_nodes) ++per_quad[static_cast<size_t>(t.quad)];
  const double e_rubber = design.tread.rubber_modulus_pa, g = design.tread.net_to_gross;
  const int n_tread = static_cast<int>(mesh.tread_nodes.size());
  for (int k = 0; k < n_tread; ++k) {
    const auto& t = mesh.tread_nodes[static_cast<size_t>(k)];
    const auto& q = mesh.quads[static_cast<size_t>(t.quad)];
    const double area = q.area_m2 / per_quad[static_cast<size_t>(t.quad)];
    // the tread column under the node, k_col = E g A_t / t (fetire/tread_coupling.h)
    const double k_col = e_rubber * g * area / q.tread_depth_m;
    node_.push_back(model.shell_node_count() + k);
    params_.push_back({options.penalty_factor * k_col, options.tangential_penalty_factor * k_col, area});
  }
  const size_t n = node_.size();
  in_contact_.assign(n, false);
  multiplier_.assign(n, 0.0);
  friction_bound_.assign(n, 0.0);
  sticking_.assign(n, true);
  anchor_road_.assign(n, Eigen::Vector3d::Zero());
  previous_road_.resize(n);
  const Eigen::VectorXd& x0 = model.reference_positions();
  for (size_t k = 0; k < n; ++k) previous_road_[k] = pose_.to_road(x0.segment<3>(3 * node_[k]));
}

ContactPlane RoadContact::plane_at(const Eigen::Vector3d& x) const {
  const Eigen::Vector3d xr = pose_.to_road(x);
  const ftire::RoadPlane rp = ftire::tangent_plane(*road_, xr.x(), xr.y(), 0.0, options_.plane_spacing_m);
  ContactPlane p;
  p.point = pose_.to_tire(Eigen::Vector3d(xr.x(), xr.y(), rp.height_m));
  p.normal = (pose_.rotation * rp.normal).normalized();
  // t1: the road's x axis projected into the plane (the basis must not flip between steps)
  const Eigen::Vector3d ex = pose_.rotation.col(0);
  p.t1 = (ex - p.normal * p.normal.dot(ex)).normalized();
  p.t2 = p.normal.cross(p.t1);
  p.friction_scale = road_->sample(xr.x(), xr.y(), 0.0).friction_scale;
  return p;
}

ContactNodeHistory RoadContact::history_for(int k, const ContactPlane& plane) const {
  const size_t i = static_cast<size_t>(k);
  ContactNodeHistory h;
  h.multiplier_n = multiplier_[i];
  h.friction_bound_n = friction_bound_[i];
  h.sticking = in_contact_[i] ? bool(sticking_[i]) : true;
  if (in_contact_[i]) {
    h.anchor = pose_.to_tire(anchor_road_[i]);
  } else {
    // a node touching down sticks where it stood above the road at the last converged step
    const Eigen::Vector3d p = pose_.to_tire(previous_road_[i]);
    h.anchor = p - plane.normal * plane.normal.dot(p - plane.point);
  }
  return h;
}

void RoadContact::evaluate(const Eigen::VectorXd& x, bool want_stiffness, ContactEvaluation& out) const {
  const int n = size();
  out.nodes.assign(static_cast<size_t>(n), ContactNodeResult{});
  out.force_n.setZero();
  out.moment_nm.setZero();
  out.active_nodes = out.sliding_nodes = 0;
  out.max_penetration_m = out.max_normal_force_n = out.max_friction_bound_error_n = 0.0;
  const ContactFriction friction{options_.friction, &law_, options_.friction_bound, options_.pseudo_time_step_s};
  const double margin = 2.0 * options_.plane_spacing_m;
  for (int k = 0; k < n; ++k) {
    const Eigen::Vector3d xk = x.segment<3>(3 * fe_node(k));
    const size_t i = static_cast<size_t>(k);
    // rapid proximity test: a node above the highest road point near it (with no multiplier
    // holding it) cannot touch
    const Eigen::Vector3d xr = pose_.to_road(xk);
    if (multiplier_[i] == 0.0 &&
        xr.z() > road_->max_height(xr.x() - margin, xr.x() + margin, xr.y() - margin, xr.y() + margin, 0.0) + margin) {
      ContactNodeResult& r = out.nodes[i];
      r.gap_m = xr.z();
      r.history = ContactNodeHistory{0.0, xk, true, 0.0};
      continue;
    }
    const ContactPlane plane = plane_at(xk);
    const ContactNodeHistory history = history_for(k, plane);
    ContactNodeResult r = contact_node(params_[i], friction, plane, history, xk);
    if (!want_stiffness) {
      r.stiffness_n_m.setZero();
    } else if (r.active && (pose_.rotation.transpose() * plane.normal - Eigen::Vector3d::UnitZ()).norm() > 1e-12) {
      // a curved or tilted part of the road (cleat edges and flanks): the plane moves with the
      // node, which (2) leaves out, and at a cleat's edge its tilt changes over the sampling
      // width of tangent_plane. The node's K by central differences of (1) with the plane
      // re-computed at each position (six kernel calls, history fixed) keeps Newton's rate there.
      // The frozen bound is held at its capped value here, min(F_b, F_n(x_k)): differenced
      // through the cap, a sliding node whose F_n fell below F_b got the block mu k_n e n^T that
      // (2) leaves out, and its symmetric part made the tangent indefinite (the 5 mm round
      // cleat edge: Newton stalled at |r| ~ 0.3 N as the first nodes touched down on the arc).
      // The normal force is continued past lift-off for the same reason: a node touching down
      // with F_n below k_n h (about 1 N) would lose its whole force, friction included, on one
      // side of the stencil (a 9 mm round edge: eigenvalues of -2e5 N/m at 0.3 N).
      ContactNodeHistory held = history;
      ContactFriction held_friction = friction;
      if (friction.bound == FrictionBound::kFrozen) {
        held.friction_bound_n = std::min(r.normal_force_n, std::max(0.0, history.friction_bound_n));
        held_friction.cap_bound = false;
      }
      const double h = kPlaneDifferenceStep;
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector3d xp = xk, xm = xk;
        xp(c) += h;
        xm(c) -= h;
        const Eigen::Vector3d fp = contact_node(params_[i], held_friction, plane_at(xp), held, xp, true).force_n;
        const Eigen::Vector3d fm = contact_node(params_[i], held_friction, plane_at(xm), held, xm, true).force_n;
        r.stiffness_n_m.col(c) = -(fp - fm) / (2.0 * h);
      }
    }
    if (r.active) {
      ++out.active_nodes;
      if (r.sliding) ++out.sliding_nodes;
      out.force_n += r.force_n;
      out.moment_nm += xk.cross(r.force_n);
      out.max_penetration_m = std::max(out.max_penetration_m, -r.gap_m);
      out.max_normal_force_n = std::max(out.max_normal_force_n, r.normal_force_n);
      out.max_friction_bound_error_n = std::max(out.max_friction_bound_error_n, r.friction_bound_error_n);
    }
    out.nodes[i] = r;
  }
}

void RoadContact::commit(const Eigen::VectorXd& x, const ContactEvaluation& e) {
  assert(static_cast<int>(e.nodes.size()) == size());
  for (int k = 0; k < size(); ++k) {
    const size_t i = static_cast<size_t>(k);
    const ContactNodeResult& r = e.nodes[i];
    in_contact_[i] = r.active;
    sticking_[i] = r.active ? r.history.sticking : true;
    multiplier_[i] = r.active ? multiplier_[i] : 0.0;
    // the next step starts from the bound of this converged state
    friction_bound_[i] = r.active ? r.normal_force_n : 0.0;
    anchor_road_[i] = pose_.to_road(r.history.anchor);
    previous_road_[i] = pose_.to_road(x.segment<3>(3 * fe_node(k)));
  }
}

void RoadContact::augment(const ContactEvaluation& e, double bound_relaxation) {
  assert(bound_relaxation > 0.0 && bound_relaxation <= 1.0);
  for (int k = 0; k < size(); ++k) {
    const size_t i = static_cast<size_t>(k);
    multiplier_[i] = e.nodes[i].active ? e.nodes[i].normal_force_n : 0.0;
    friction_bound_[i] = e.nodes[i].active ? friction_bound_[i] + bound_relaxation * (multiplier_[i] - friction_bound_[i]) : 0.0;
  }
}

}  // namespace fetire
