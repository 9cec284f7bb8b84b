#include "fetire/static_analysis.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <utility>

#include "ftire/error.h"

namespace fetire {

// ---------------------------------------------------------------------------------------------
// names and options

double StaticOptions::default_travel(StaticCase c) {
  if (c == StaticCase::kTorsion) return 3.0 * std::numbers::pi / 180.0;
  return is_tangential_case(c) ? 0.010 : 0.0;
}

std::string StaticOptions::Validate() const {
  const std::string name = to_string(load_case);
  if (deflection_m.has_value() == load_n.has_value()) return "exactly one of deflection_m and load_n must be set";
  if (deflection_m && !(std::isfinite(*deflection_m) && *deflection_m > 0.0)) return "deflection_m must be > 0";
  if (load_n && !(std::isfinite(*load_n) && *load_n > 0.0)) return "load_n must be > 0";
  if (steps < 1) return "steps must be >= 1";
  if (!(load_tolerance > 0.0 && load_tolerance < 1.0)) return "load_tolerance must be in (0, 1)";
  if (max_secant_iterations < 1) return "max_secant_iterations must be >= 1";
  if (!std::isfinite(camber_rad) || std::abs(camber_rad) > 30.0 * std::numbers::pi / 180.0 + 1e-12)
    return "camber_rad must be within +-30 deg";
  if (camber_rad != 0.0 && !is_camber_case(load_case)) return "camber_rad must be 0 for the case " + name;
  if (is_cleat_case(load_case) && !cleat) return "cleat must be set for the case " + name;
  if (!is_cleat_case(load_case) && cleat) return "cleat must not be set for the case " + name;
  if (cleat)
    if (auto issue = ftire::check_cleat_spec(*cleat))
      return "cleat." + issue->field + " must be " + issue->expected + " (found " + issue->found + ")";
  if (!std::isfinite(travel) || travel < 0.0) return "travel must be >= 0";
  if (travel != 0.0 && !is_tangential_case(load_case)) return "travel must be 0 for the case " + name;
  if (tangential_steps < 1) return "tangential_steps must be >= 1";
  if (!(std::isfinite(high_friction_mu) && high_friction_mu > 0.0)) return "high_friction_mu must be > 0";
  if (max_cutbacks < 0) return "max_cutbacks must be >= 0";
  if (std::string e = contact.Validate(); !e.empty()) return "contact." + e;
  if (std::string e = newton.Validate(); !e.empty()) return "newton." + e;
  return "";
}

std::string StaticSummary::BriefReport() const {
  char buf[320];
  const StaticStepResult* last = steps.empty() ? nullptr : &steps.back();
  std::snprintf(buf, sizeof buf,
                "static %s: %s, %zu steps, %d Newton iterations, d = %.4g mm, F = (%.5g, %.5g, %.5g) N, %.3f s",
                to_string(load_case), to_string(termination), steps.size(), newton_iterations,
                last ? 1e3 * last->deflection_m : 0.0, last ? last->force_n.x() : 0.0, last ? last->force_n.y() : 0.0,
                last ? last->force_n.z() : 0.0, solve_time_s);
  return std::string(buf) + (message.empty() ? "" : " (" + message + ")");
}

double StaticSummary::vertical_stiffness_n_m() const {
  const StaticStepResult* a = nullptr;
  const StaticStepResult* b = nullptr;
  for (const auto& s : steps)
    if (!s.tangential) {
      a = b;
      b = &s;
    }
  if (!a || !(b->deflection_m > a->deflection_m)) return 0.0;
  return (b->force_n.z() - a->force_n.z()) / (b->deflection_m - a->deflection_m);
}

// ---------------------------------------------------------------------------------------------
// the residual of one static state

namespace {

constexpr GasProcess kStaticGas = GasProcess::kIsothermal;
// largest tangent-plane spacing on a chamfered or rounded cleat, as a fraction of its edge [-]
// (docs/fetire-static.md, "Cleat edges")
constexpr double kEdgeSpacingFraction = 0.1;

// r(u) = f_int(u) - p_g(V) dV/du - f_c(u) with the gas amount fixed (isothermal) and the road at
// the contact's current pose; tangent K_int - p_g d2V/du2 + sym(K_c) + (p_abs / V) dV dV^T, the
// last term as the rank-one part (Sherman-Morrison in the solver).
class StaticSystem final : public NonlinearSystem {
 public:
  StaticSystem(const FeModel& model, const GasModel& gas, const RoadContact& contact,
               const std::vector<std::array<int, 6>>& slots)
      : model_(model), gas_(gas), contact_(contact), slots_(slots) {}

  Eigen::Index size() const override { return model_.dof(); }
  double force_scale() const override { return scale_; }

  bool evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& residual, SparseMatrix* tangent,
                std::optional<RankOne>* rank_one) override {
    const Eigen::VectorXd x = model_.positions(u);
    const double T = gas_.reference_temperature_k;
    volume_ = model_.cavity_volume(x, nullptr, nullptr);
    pressure_ = gas_.gauge_pressure_pa(volume_, T, kStaticGas);
    if (!(volume_ > 0.0) || !std::isfinite(pressure_)) return false;
    if (tangent) {
      if (!model_.assemble_tangent(x, *tangent, &internal_)) return false;
      model_.add_cavity_hessian(x, -pressure_, *tangent, &gradient_);
    } else {
      model_.evaluate_internal(x, false, internal_);
      if (!internal_.valid) return false;
      model_.cavity_volume(x, &gradient_, nullptr);
    }
    contact_.evaluate(x, tangent != nullptr, contact_eval_);
    residual = internal_.force - pressure_ * gradient_;
    double* values = tangent ? tangent->valuePtr() : nullptr;
    for (int k = 0; k < contact_.size(); ++k) {
      const ContactNodeResult& c = contact_eval_.nodes[static_cast<size_t>(k)];
      if (!c.active) continue;
      const int d = model_.dof_of(contact_.fe_node(k));
      residual.segment<3>(d) -= c.force_n;
      if (!values) continue;
      // a sliding node's K_c is unsymmetric; the symmetric solver gets its symmetric part
      const Eigen::Matrix3d ks = 0.5 * (c.stiffness_n_m + c.stiffness_n_m.transpose());
      const auto& s = slots_[static_cast<size_t>(k)];
      int e = 0;
      for (int q = 0; q < 3; ++q)
        for (int p = q; p < 3; ++p) values[s[static_cast<size_t>(e++)]] += ks(p, q);
    }
    if (rank_one) *rank_one = RankOne{gas_.stiffness_coefficient_pa_m3(volume_, T, kStaticGas), gradient_};
    scale_ = std::max({1.0, pressure_ * gradient_.norm(), contact_eval_.force_n.norm()});
    return residual.allFinite();
  }

  const ContactEvaluation& contact_evaluation() const { return contact_eval_; }
  double pressure_pa() const { return pressure_; }
  double volume_m3() const { return volume_; }

 private:
  const FeModel& model_;
  const GasModel& gas_;
  const RoadContact& contact_;
  const std::vector<std::array<int, 6>>& slots_;
  InternalEvaluation internal_;
  Eigen::VectorXd gradient_;
  ContactEvaluation contact_eval_;
  double volume_ = 0.0, pressure_ = 0.0, scale_ = 1.0;
};

// value index of entry (row, col), row >= col, in a compressed lower-triangle matrix
int value_index(const SparseMatrix& K, int row, int col) {
  const int* inner = K.innerIndexPtr();
  const int* begin = inner + K.outerIndexPtr()[col];
  const int* end = inner + K.outerIndexPtr()[col + 1];
  const int* it = std::lower_bound(begin, end, row);
  if (it == end || *it != row) throw std::logic_error("static analysis: a contact entry is not in the tangent pattern");
  return static_cast<int>(it - inner);
}

Eigen::Matrix3d rotation_x(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotation_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// where the road is along the path: deflection d, travel s (along road x or y), turn psi
struct RoadPosition {
  double d = 0.0, s = 0.0, psi = 0.0;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// a converged state on the path: what a step starts from and what a cutback returns to
struct PathState {
  Eigen::VectorXd u;
  RoadContact contact;
  RoadPosition at;
  // the last converged increment (displacement per unit of the path parameter), for the predictor
  Eigen::VectorXd du_last;
  double dparam_last = 0.0;
  // the contact at u with the history the solve used (before the commit): what equilibrium holds
  // with, and what the outputs report (re-evaluating after the commit would move the friction
  // bound and with it a sliding node's force, by up to the friction tolerance)
  ContactEvaluation contact_eval;
};

struct StepStats {
  int newton_iterations = 0, augmentations = 0, cutbacks = 0;
};

class LoadCaseRunner {
 public:
  LoadCaseRunner(const TireDesign& design, const FeModel& model, const InflatedState& inflated,
                 const StaticOptions& options, const StaticStepObserver& observer, StaticSummary& summary)
      : design_(design), model_(model), inflated_(inflated), options_(options), observer_(observer), s_(&summary) {}

  void run();
  // the tangential branches of one loading (static_load_cases_from_one_loading): the vertical
  // stage once, with options_, then each branch from a copy of the loaded state into out[i]
  void run_branches(const std::vector<TangentialBranch>& branches, std::vector<StaticSummary>& out);

 private:
  // checks, the road and the contact, the approach and the vertical stage into *s_; the loaded
  // state, or nothing when the case ended there (s_ says why)
  std::optional<PathState> load();
  RoadPose pose_at(const RoadPosition& at) const;
  // one Newton solve with Uzawa updates from `from` to the road position `to`, starting at
  // u_start; on success `out` holds the new (uncommitted) state. `message` says why it failed.
  bool solve(const PathState& from, const RoadPosition& to, const Eigen::VectorXd& u_start, PathState& out,
             StepStats& stats, std::string& message);
  // from `state` to `to` along the path, cutting the increment back on failure; commits each
  // converged sub-increment into `state`. param(): the path parameter of a position.
  bool advance(PathState& state, const RoadPosition& to, bool tangential, StepStats& stats, std::string& message);
  StaticStepResult record(const PathState& state, int index, bool tangential, const StepStats& stats,
                          StaticStepState* out_state);
  void fail(Termination t, int step, const std::string& stage, const std::string& why);
  void invalid(const std::string& why) {
    s_->termination = Termination::kFailure;
    s_->invalid_input = true;
    s_->message = std::string(to_string(options_.load_case)) + ": " + why;
  }
  bool vertical_stage(PathState& state);
  bool tangential_stage(PathState& state);

  const TireDesign& design_;
  const FeModel& model_;
  const InflatedState& inflated_;
  StaticOptions options_;  // a copy: run_branches() sets each branch's case
  const StaticStepObserver& observer_;
  StaticSummary* s_;

  std::unique_ptr<ftire::Road> road_;
  ContactOptions contact_options_;
  std::vector<std::array<int, 6>> slots_;
  SymmetricSolver solver_;
  double camber_ = 0.0;
  double free_distance_ = 0.0;  // h
  double cleat_height_ = 0.0;   // H
};

RoadPose LoadCaseRunner::pose_at(const RoadPosition& at) const {
  // Q = R_x(-gamma) R_z(psi): the road tilted by the camber, turned about its own normal;
  // n = Q e_z, origin = -(h + H - d) n (the point below the wheel centre) + travel in the plane
  RoadPose pose;
  pose.rotation = rotation_x(-camber_) * rotation_z(at.psi);
  const Eigen::Vector3d n = pose.rotation.col(2);
  pose.origin = -(free_distance_ + cleat_height_ - at.d) * n;
  if (options_.load_case == StaticCase::kLateral) pose.origin += at.s * pose.rotation.col(1);
  if (options_.load_case == StaticCase::kLongitudinal) pose.origin += at.s * pose.rotation.col(0);
  return pose;
}

bool LoadCaseRunner::solve(const PathState& from, const RoadPosition& to, const Eigen::VectorXd& u_start,
                           PathState& out, StepStats& stats, std::string& message) {
  out.contact = from.contact;
  out.contact.set_pose(pose_at(to));
  out.at = to;
  out.u = u_start;
  StaticSystem system(model_, inflated_.gas, out.contact, slots_);
  for (int aug = 0;; ++aug) {
    NewtonSummary ns = solve_newton(system, out.u, options_.newton, solver_);
    stats.newton_iterations += static_cast<int>(ns.iterations.size());
    s_->newton_iterations += static_cast<int>(ns.iterations.size());
    s_->factorizations += ns.factorizations;
    s_->cg_iterations += ns.cg_iterations;
    if (!ns.converged()) {
      message = ns.BriefReport();
      return false;
    }
    // the contact state at the solution (the last evaluation may have been a line-search trial)
    Eigen::VectorXd r;
    if (!system.evaluate(out.u, r, nullptr, nullptr)) {
      message = "the converged state is not admissible";
      return false;
    }
    const ContactEvaluation& ce = system.contact_evaluation();
    const double resolution = options_.newton.relative_residual_tolerance * system.force_scale() +
                              options_.newton.absolute_residual_tolerance;
    if (ce.within_tolerances(contact_options_, resolution)) return true;
    if (aug >= options_.contact.max_augmentations) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "the contact is not within its tolerances after %d Uzawa updates: penetration %.3g mm "
                    "(tolerance %.3g mm), friction bound error %.3g N (tolerance %.3g N)",
                    aug, 1e3 * ce.max_penetration_m, 1e3 * contact_options_.penetration_tolerance_m,
                    ce.max_friction_bound_error_n, ce.friction_bound_tolerance_n(contact_options_, resolution));
      message = buf;
      return false;
    }
    // Uzawa: lambda <- F_n and the friction bound towards F_n (under-relaxed after two plain
    // updates, against stick/slip cycles), then solve again with the same history otherwise
    out.contact.augment(ce, aug < 2 ? 1.0 : 0.5);
    ++stats.augmentations;
  }
}

bool LoadCaseRunner::advance(PathState& state, const RoadPosition& to, bool tangential, StepStats& stats,
                             std::string& message) {
  auto param = [&](const RoadPosition& p) { return tangential ? (options_.load_case == StaticCase::kTorsion ? p.psi : p.s) : p.d; };
  auto at_param = [&](double v) {
    RoadPosition p = state.at;
    if (!tangential) p.d = v;
    else if (options_.load_case == StaticCase::kTorsion) p.psi = v;
    else p.s = v;
    return p;
  };
  const double target = param(to);
  double increment = target - param(state.at);
  int cutbacks = 0;
  while (std::abs(target - param(state.at)) > 1e-14 * std::max(1.0, std::abs(target))) {
    const double p0 = param(state.at);
    const double p1 = std::abs(target - p0) <= std::abs(increment) * (1.0 + 1e-9) ? target : p0 + increment;
    // secant predictor from the last converged increment; should it fail, the last state
    PathState next{Eigen::VectorXd(), state.contact, state.at, {}, 0.0, {}};
    bool ok = false;
    std::string why;
    if (state.dparam_last != 0.0 && state.du_last.size() == state.u.size()) {
      const Eigen::VectorXd start = state.u + ((p1 - p0) / state.dparam_last) * state.du_last;
      ok = solve(state, at_param(p1), start, next, stats, why);
    }
    if (!ok) ok = solve(state, at_param(p1), state.u, next, stats, why);
    if (ok) {
      // accept: commit the contact history at the new state
      const Eigen::VectorXd x = model_.positions(next.u);
      next.contact.evaluate(x, false, next.contact_eval);
      next.contact.commit(x, next.contact_eval);
      next.du_last = next.u - state.u;
      next.dparam_last = p1 - p0;
      state = std::move(next);
      continue;
    }
    if (++cutbacks > options_.max_cutbacks) {
      char buf[200];
      std::snprintf(buf, sizeof buf, "the increment from %.6g to %.6g failed after %d cutbacks: ", p0, p1,
                    options_.max_cutbacks);
      message = buf + why;
      return false;
    }
    ++stats.cutbacks;
    increment = 0.5 * (p1 - p0);
  }
  return true;
}

StaticStepResult LoadCaseRunner::record(const PathState& state, int index, bool tangential, const StepStats& stats,
                                        StaticStepState* out_state) {
  StaticStepResult r;
  r.index = index;
  r.tangential = tangential;
  r.deflection_m = state.at.d;
  r.displacement_m = state.at.s;
  r.rotation_rad = state.at.psi;
  r.newton_iterations = stats.newton_iterations;
  r.augmentations = stats.augmentations;
  r.cutbacks = stats.cutbacks;

  const Eigen::VectorXd x = model_.positions(state.u);
  const RoadContact& contact = state.contact;
  const ContactEvaluation& ce = state.contact_eval;
  r.force_n = ce.force_n;
  r.moment_nm = ce.moment_nm;
  r.contact_nodes = ce.active_nodes;
  r.sliding_nodes = ce.sliding_nodes;
  r.max_penetration_m = ce.max_penetration_m;

  // W-axis orientation: x_w along wheel plane (normal e_y) and road plane (normal n), z_w = n
  const RoadPose& pose = contact.pose();
  const Eigen::Vector3d n = pose.rotation.col(2);
  const Eigen::Vector3d xw = Eigen::Vector3d::UnitY().cross(n).normalized();
  const Eigen::Vector3d yw = n.cross(xw);
  r.force_w_n = Eigen::Vector3d(xw.dot(r.force_n), yw.dot(r.force_n), n.dot(r.force_n));

  // footprint: nodes in contact, extent in road x and y, pressure F_n / A_t
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  if (out_state) {
    out_state->contact_force_n = Eigen::VectorXd::Zero(x.size());
    out_state->contact_pressure_pa = Eigen::VectorXd::Zero(x.size());
  }
  for (int k = 0; k < contact.size(); ++k) {
    const ContactNodeResult& c = ce.nodes[static_cast<size_t>(k)];
    if (!c.active) continue;
    const int node = contact.fe_node(k);
    const double area = contact.params(k).tributary_area_m2;
    const double p = c.normal_force_n / area;
    r.contact_area_m2 += area;
    r.peak_pressure_pa = std::max(r.peak_pressure_pa, p);
    const Eigen::Vector3d xr = pose.to_road(x.segment<3>(3 * node));
    xmin = std::min(xmin, xr.x());
    xmax = std::max(xmax, xr.x());
    ymin = std::min(ymin, xr.y());
    ymax = std::max(ymax, xr.y());
    if (out_state) {
      out_state->contact_force_n.segment<3>(3 * node) = c.force_n;
      out_state->contact_pressure_pa.segment<3>(3 * node) = p * contact.plane_at(x.segment<3>(3 * node)).normal;
    }
  }
  if (r.contact_nodes > 0) {
    r.footprint_length_m = xmax - xmin;
    r.footprint_width_m = ymax - ymin;
  }

  // hub load: minus the elastic forces on the rim nodes plus the gas pressure on them (the rim
  // band included), the tire's push on the rim
  const double volume = model_.cavity_volume(x, nullptr, nullptr);
  const double pressure = inflated_.gas.gauge_pressure_pa(volume, inflated_.gas.reference_temperature_k, kStaticGas);
  r.pressure_pa = pressure;
  r.volume_m3 = volume;
  const Eigen::VectorXd f_int = model_.internal_force_all_nodes(x);
  CavityEval cav;
  const int n_shell = model_.shell_node_count();
  evaluate_cavity(model_.cavity(), x.head(3 * n_shell), cav, CavityRequest::kGradient);
  for (int k = 0; k < n_shell; ++k) {
    if (model_.dof_of(k) >= 0) continue;
    const Eigen::Vector3d f = -f_int.segment<3>(3 * k) + pressure * cav.gradient_m2.segment<3>(3 * k);
    r.hub_force_n += f;
    r.hub_moment_nm += x.segment<3>(3 * k).cross(f);
  }
  if (out_state) {
    out_state->u = state.u;
    out_state->pose = pose;
  }
  return r;
}

void LoadCaseRunner::fail(Termination t, int step, const std::string& stage, const std::string& why) {
  s_->termination = t;
  s_->failed_step = step;
  s_->message = std::string(to_string(options_.load_case)) + ", " + stage + " step " + std::to_string(step) + ": " + why;
}

bool LoadCaseRunner::vertical_stage(PathState& state) {
  const int n = options_.steps;
  const double d_max = s_->max_deflection_m;
  auto emit = [&](int k, const StepStats& st) {
    StaticStepState ss;
    s_->steps.push_back(record(state, k, false, st, observer_ ? &ss : nullptr));
    if (observer_) observer_(s_->steps.back(), ss);
  };
  std::string why;
  if (options_.deflection_m) {
    const double d_final = *options_.deflection_m;
    if (d_final > d_max) {
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "deflection %.4g mm is past the rim flange: the road reaches the flange at %.4g mm (inflated "
                    "free distance %.4g mm, flange top at %.4g mm from the wheel centre)",
                    1e3 * d_final, 1e3 * d_max, 1e3 * s_->free_radius_m, 1e3 * (s_->free_radius_m - d_max));
      invalid(buf);
      return false;
    }
    for (int k = 1; k <= n; ++k) {
      StepStats st;
      RoadPosition to = state.at;
      to.d = d_final * k / n;
      if (!advance(state, to, false, st, why)) {
        fail(Termination::kNoConvergence, k, "vertical", why);
        return false;
      }
      emit(k, st);
    }
    return true;
  }

  // load control: each step goes a share of the way to the current estimate of the final
  // deflection, re-estimated by the secant of F_z(d); the last step iterates the secant until
  // |F_z - F| <= load_tolerance F. Every trial loads monotonically: it goes on from the deepest
  // trial so far that stayed below F if that lies above it, else from step n - 1, so no trial
  // unloads the tire and the friction history is that of a monotone path (an unloading would
  // leave its hysteresis in the result: 0.5 % in the deflection of a cleat case, measured).
  // Restarting every trial from step n - 1 made each a full step of several millimetres, and at
  // mu = 3 (the tangential cases) those solves fell into a 4-cycle of Newton iterates and
  // cutbacks: 450-750 iterations for the last step of the default design at 2 bar.
  const double f_target = *options_.load_n;
  auto secant = [&](double d0, double f0, double d1, double f1) {
    const double slope = (f1 - f0) / (d1 - d0);
    // a flat or falling curve (no contact yet): extrapolate through the origin, or double
    if (!(slope > 0.0) || !std::isfinite(slope)) return f1 > 0.0 ? d1 * f_target / f1 : 2.0 * d1;
    return d1 + (f_target - f1) / slope;
  };
  auto too_far = [&](double f_at_flange) {
    char buf[240];
    std::snprintf(buf, sizeof buf,
                  "the load %.6g N needs a deflection past the rim flange (F_z = %.6g N where the road reaches the "
                  "flange, d = %.4g mm)",
                  f_target, f_at_flange, 1e3 * d_max);
    invalid(buf);
  };
  // a first guess for the final deflection: a quarter of the flange clearance
  double d_est = 0.25 * d_max;
  double d_prev = 0.0, f_prev = 0.0, step_prev = 0.0;  // step_prev: the last step's length
  for (int k = 1; k < n; ++k) {
    StepStats st;
    RoadPosition to = state.at;
    to.d = std::min(d_max, state.at.d + (d_est - state.at.d) / (n - k + 1));
    if (!advance(state, to, false, st, why)) {
      fail(Termination::kNoConvergence, k, "vertical", why);
      return false;
    }
    const double fz = record(state, k, false, st, nullptr).force_n.z();
    if (state.at.d >= d_max * (1.0 - 1e-12) && fz < f_target) {
      too_far(fz);
      return false;
    }
    d_est = secant(d_prev, f_prev, state.at.d, fz);
    // overshot: creep on and let the last step come back
    if (!(d_est > state.at.d)) d_est = state.at.d * (1.0 + 1.0 / (n - k));
    d_est = std::min(d_est, d_max);
    step_prev = state.at.d - d_prev;
    d_prev = state.at.d;
    f_prev = fz;
    emit(k, st);
  }
  StepStats st;
  const PathState before = state;
  // the first trial stops 10 % of the step short of the secant's estimate (on a stiffening curve
  // the secant through the last two steps overshoots), and goes at most as far as the step
  // before, so that the next trials can go on from it: where the curve stiffens sharply (a cleat
  // along the tread at 1.8 bar, whose flanks reach the road in the last step) the estimate was
  // twice the step before, and that one trial took 700 Newton iterations and 3 cutbacks
  constexpr double kFirstTrialShortfall = 0.1;
  double db = d_prev, fb = f_prev, fa = 0.0;
  double da = std::min(d_est - kFirstTrialShortfall * (d_est - d_prev), d_max);
  if (step_prev > 0.0) da = std::min(da, d_prev + step_prev);
  // the trial nearest to the target, and the bracket d_lo < d_hi with F_z(d_lo) < F < F_z(d_hi)
  // once the trials have found one
  std::optional<PathState> best;
  double best_error = std::numeric_limits<double>::infinity();
  double d_lo = -1.0, f_lo = 0.0, d_hi = -1.0, f_hi = 0.0;
  // the state of the trial at d_lo: later trials deeper than it go on from there
  std::optional<PathState> lo_state;
  const double d_resolution = 0.1 * options_.contact.penetration_tolerance_m;
  for (int it = 0;; ++it) {
    PathState trial = lo_state && lo_state->at.d < da ? *lo_state : before;
    RoadPosition to = before.at;
    to.d = da;
    if (!advance(trial, to, false, st, why)) {
      char buf[80];
      std::snprintf(buf, sizeof buf, "load control at d = %.5g mm: ", 1e3 * da);
      fail(Termination::kNoConvergence, n, "vertical", buf + why);
      return false;
    }
    state = std::move(trial);
    fa = record(state, n, false, st, nullptr).force_n.z();
    if (std::abs(fa - f_target) <= options_.load_tolerance * f_target) break;
    if (std::abs(fa - f_target) < best_error) {
      best_error = std::abs(fa - f_target);
      best = state;
    }
    if (fa < f_target && (d_lo < 0.0 || da > d_lo)) {
      d_lo = da, f_lo = fa;
      lo_state = state;
    }
    if (fa > f_target && (d_hi < 0.0 || da < d_hi)) d_hi = da, f_hi = fa;
    const bool bracketed = d_lo >= 0.0 && d_hi >= 0.0 && d_lo < d_hi;
    if (bracketed && d_hi - d_lo <= d_resolution) {
      // F_z jumps across the target within the deflection's resolution: the nearest trial
      state = std::move(*best);
      break;
    }
    if (da >= d_max * (1.0 - 1e-12) && fa < f_target) {
      too_far(fa);
      return false;
    }
    if (it + 1 >= options_.max_secant_iterations) {
      char buf[240];
      std::snprintf(buf, sizeof buf, "load control did not reach F_z = %.6g N within %d secant iterations (F_z = %.6g N at d = %.5g mm",
                    f_target, options_.max_secant_iterations, fa, 1e3 * da);
      std::string msg = buf;
      if (bracketed) {
        std::snprintf(buf, sizeof buf, "; the target lies between the trials at d = %.6g and %.6g mm, F_z = %.6g and %.6g N",
                      1e3 * d_lo, 1e3 * d_hi, f_lo, f_hi);
        msg += buf;
      }
      msg += ")";
      fail(Termination::kNoConvergence, n, "vertical", msg);
      return false;
    }
    double d_new = std::clamp(secant(db, fb, da, fa), 0.5 * da, d_max);
    // inside the bracket: the secant step if it stays there, else bisection
    if (bracketed && !(d_new > d_lo && d_new < d_hi)) d_new = 0.5 * (d_lo + d_hi);
    db = da;
    fb = fa;
    da = d_new;
  }
  emit(n, st);
  return true;
}

bool LoadCaseRunner::tangential_stage(PathState& state) {
  const int n = options_.tangential_steps;
  const double travel = options_.travel > 0.0 ? options_.travel : StaticOptions::default_travel(options_.load_case);
  std::string why;
  for (int k = 1; k <= n; ++k) {
    StepStats st;
    RoadPosition to = state.at;
    if (options_.load_case == StaticCase::kTorsion) to.psi = travel * k / n;
    else to.s = travel * k / n;
    // the first tangential increment starts from rest: the vertical predictor does not apply
    if (k == 1) state.dparam_last = 0.0;
    if (!advance(state, to, true, st, why)) {
      fail(Termination::kNoConvergence, k, "tangential", why);
      return false;
    }
    StaticStepState ss;
    s_->steps.push_back(record(state, k, true, st, observer_ ? &ss : nullptr));
    if (observer_) observer_(s_->steps.back(), ss);
  }
  return true;
}

std::optional<PathState> LoadCaseRunner::load() {
  s_->load_case = options_.load_case;
  s_->gas_kappa = inflated_.gas.kappa(kStaticGas);
  if (std::string e = options_.Validate(); !e.empty()) {
    invalid("invalid options: " + e);
    return std::nullopt;
  }
  if (inflated_.u.size() != model_.dof() || !(inflated_.gas.gas_amount_j_k > 0.0)) {
    s_->termination = Termination::kFailure;
    s_->message = "the inflated state does not belong to the model (inflate() it first)";
    return std::nullopt;
  }
  camber_ = is_camber_case(options_.load_case) ? options_.camber_rad : 0.0;

  // the road: flat, or the cleat in the road frame (longitudinal: turned a quarter)
  if (options_.cleat) {
    ftire::CleatSpec c = *options_.cleat;
    if (options_.load_case == StaticCase::kCleatLongitudinal) c.angle_rad += 0.5 * std::numbers::pi;
    road_ = ftire::make_road(c);
    cleat_height_ = c.cleat.height;
  } else {
    road_ = std::make_unique<ftire::FlatRoad>(0.0, 1.0);
  }
  contact_options_ = options_.contact;
  // the tangent plane must resolve a chamfered or rounded edge (StaticOptions::contact)
  if (options_.cleat && options_.cleat->cleat.profile != ftire::CleatProfile::kRect && options_.cleat->cleat.edge > 0.0)
    contact_options_.plane_spacing_m =
        std::min(contact_options_.plane_spacing_m, kEdgeSpacingFraction * options_.cleat->cleat.edge);
  if (is_tangential_case(options_.load_case))
    contact_options_.friction_data = ContactOptions::default_friction(options_.high_friction_mu);

  // h = max_k(-n . x_k) over the inflated tread nodes: the road plane touching the tread
  const Eigen::Vector3d n0 = rotation_x(-camber_).col(2);
  const Eigen::VectorXd x_infl = model_.positions(inflated_.u);
  free_distance_ = -std::numeric_limits<double>::infinity();
  for (int k = model_.shell_node_count(); k < model_.node_count(); ++k)
    free_distance_ = std::max(free_distance_, -n0.dot(x_infl.segment<3>(3 * k)));
  if (model_.node_count() == model_.shell_node_count()) {
    invalid("the mesh has no tread nodes to touch the road");
    return std::nullopt;
  }
  s_->free_radius_m = free_distance_;
  // the rim flange: the circle r_f = bead seat / 2 + flange height at y = +-width / 2, whose
  // lowest point along -n lies at r_f cos(gamma) + |sin(gamma)| width / 2 from the wheel centre
  const double r_flange = 0.5 * design_.rim.bead_seat_diameter_m + design_.rim.flange_height_m;
  const double flange_distance = r_flange * std::cos(camber_) + std::abs(std::sin(camber_)) * 0.5 * design_.rim.width_m;
  s_->max_deflection_m = free_distance_ - flange_distance;
  if (!(s_->max_deflection_m > 0.0)) {
    invalid("the inflated tread does not stand out of the rim flange");
    return std::nullopt;
  }

  // a cleat narrower than the tread-node spacing falls between the nodes (contact is node to
  // surface): some node that the first cleat height of deflection brings down must lie over the
  // cleat's top
  if (options_.cleat) {
    const ftire::CleatSpec& c = static_cast<const ftire::CleatRoad&>(*road_).spec();
    const Eigen::Vector2d across(std::cos(c.angle_rad), std::sin(c.angle_rad));
    const RoadPose pose0 = pose_at(RoadPosition{});
    double nearest = std::numeric_limits<double>::infinity();
    for (int k = model_.shell_node_count(); k < model_.node_count(); ++k) {
      const Eigen::Vector3d xk = x_infl.segment<3>(3 * k);
      if (-n0.dot(xk) < free_distance_ - cleat_height_) continue;
      const Eigen::Vector3d xr = pose0.to_road(xk);
      nearest = std::min(nearest, std::abs((Eigen::Vector2d(xr.x(), xr.y()) - Eigen::Vector2d(c.x_m, c.y_m)).dot(across)));
    }
    if (!(nearest <= 0.5 * c.cleat.width)) {
      char buf[320];
      std::snprintf(buf, sizeof buf,
                    "the %.4g mm wide cleat falls between the tread nodes: the nearest one is %.4g mm from its centre "
                    "line; refine the mesh (n_circ, n_mer or circumferential grading)",
                    1e3 * c.cleat.width, 1e3 * nearest);
      invalid(buf);
      return std::nullopt;
    }
  }

  RoadContact contact(design_, model_, *road_, contact_options_);
  // the value slots of each contact node's diagonal block (lower triangle, column by column)
  const SparseMatrix& pattern = model_.tangent_pattern();
  slots_.resize(static_cast<size_t>(contact.size()));
  for (int k = 0; k < contact.size(); ++k) {
    const int d = model_.dof_of(contact.fe_node(k));
    int e = 0;
    for (int q = 0; q < 3; ++q)
      for (int p = q; p < 3; ++p) slots_[static_cast<size_t>(k)][static_cast<size_t>(e++)] = value_index(pattern, d + p, d + q);
  }

  // approach: the road just touches the tread (d = 0); commit the contact there, so that nodes
  // touching down in the first step anchor where they stood
  PathState state{inflated_.u, contact, RoadPosition{}, {}, 0.0, {}};
  state.contact.set_pose(pose_at(state.at));
  state.contact.evaluate(x_infl, false, state.contact_eval);
  state.contact.commit(x_infl, state.contact_eval);
  if (!vertical_stage(state)) return std::nullopt;
  return state;
}

void LoadCaseRunner::run() {
  const auto t0 = std::chrono::steady_clock::now();
  std::optional<PathState> state = load();
  if (state && (!is_tangential_case(options_.load_case) || tangential_stage(*state)))
    s_->termination = Termination::kConverged;
  s_->solve_time_s = seconds_since(t0);
}

void LoadCaseRunner::run_branches(const std::vector<TangentialBranch>& branches, std::vector<StaticSummary>& out) {
  const auto t0 = std::chrono::steady_clock::now();
  out.assign(branches.size(), StaticSummary{});
  if (branches.empty()) return;
  StaticSummary loaded_summary;
  s_ = &loaded_summary;
  options_.load_case = branches.front().load_case;
  std::optional<PathState> loaded;
  if (is_tangential_case(options_.load_case)) loaded = load();
  else invalid("a branch of a shared loading must be lateral, longitudinal or torsion");
  const double t_loading = seconds_since(t0);
  for (std::size_t i = 0; i < branches.size(); ++i) {
    const auto ti = std::chrono::steady_clock::now();
    const TangentialBranch& b = branches[i];
    StaticSummary& s = out[i];
    s = loaded_summary;
    s.load_case = b.load_case;
    s_ = &s;
    options_.load_case = b.load_case;
    options_.travel = b.travel;
    options_.tangential_steps = b.tangential_steps;
    if (!loaded) {
      // the shared stage failed: every branch says so (the message names the first case)
      if (i > 0) s.message = std::string(to_string(b.load_case)) + ": the shared vertical stage failed: " + s.message;
    } else if (!is_tangential_case(b.load_case)) {
      invalid("a branch of a shared loading must be lateral, longitudinal or torsion");
    } else if (std::string e = options_.Validate(); !e.empty()) {
      invalid("invalid options: " + e);
    } else {
      PathState state = *loaded;
      if (tangential_stage(state)) s.termination = Termination::kConverged;
    }
    s.solve_time_s = t_loading + seconds_since(ti);
  }
}

}  // namespace

StaticSummary static_load_case(const TireDesign& design, const FeModel& model, const InflatedState& inflated,
                               const StaticOptions& options, const StaticStepObserver& observer) {
  StaticSummary s;
  LoadCaseRunner(design, model, inflated, options, observer, s).run();
  return s;
}

std::vector<StaticSummary> static_load_cases_from_one_loading(const TireDesign& design, const FeModel& model,
                                                              const InflatedState& inflated, const StaticOptions& loading,
                                                              const std::vector<TangentialBranch>& branches) {
  std::vector<StaticSummary> out;
  StaticSummary unused;
  LoadCaseRunner(design, model, inflated, loading, {}, unused).run_branches(branches, out);
  return out;
}

StaticSummary static_analysis(const TireDesign& design, const FeModel& model, const StaticOptions& options,
                              const StaticStepObserver& observer) {
  InflatedState inflated;
  InflationSummary inflation = inflate(model, options.inflation, inflated);
  if (!inflation.converged()) {
    StaticSummary s;
    s.load_case = options.load_case;
    s.termination = inflation.termination;
    s.message = std::string(to_string(options.load_case)) + ", inflation: " + inflation.message;
    s.inflation = std::move(inflation);
    return s;
  }
  StaticSummary s = static_load_case(design, model, inflated, options, observer);
  s.inflation = std::move(inflation);
  return s;
}

}  // namespace fetire
