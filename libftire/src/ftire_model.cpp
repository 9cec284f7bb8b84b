// FTire: belt + tread on a road, dynamic and static (ftire/ftire_model.h).
#include "ftire/ftire_model.h"

#include <Eigen/Geometry>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "ftire/belt_parameters.h"
#include "ftire/cyclic_band.h"
#include "ftire/error.h"

namespace ftire {

namespace {

// Every 5x5 block a contact element can fill: segment i couples nodes i-1 .. i+2.
Eigen::SparseMatrix<double> contact_pattern(const BeltModel& belt) {
  const int n = belt.node_count();
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(n) * 7 * 25);
  for (int i = 0; i < n; ++i)
    for (int d = -3; d <= 3; ++d) {
      const int j = ((i + d) % n + n) % n;
      for (int r = 0; r < kBeltDofPerNode; ++r)
        for (int c = 0; c < kBeltDofPerNode; ++c)
          t.emplace_back(kBeltDofPerNode * i + r, kBeltDofPerNode * j + c, 1.0);
    }
  Eigen::SparseMatrix<double> m(belt.dof_count(), belt.dof_count());
  m.setFromTriplets(t.begin(), t.end(), [](double a, double) { return a; });
  return m;
}

void fill_contact_output(const ContactResult& c, FTireOutput& out) {
  out.contact_force_w = c.total_force;
  out.elements_in_contact = c.elements_in_contact;
  out.elements_sliding = c.elements_sliding;
  out.contact_area = c.contact_area;
  out.peak_pressure = c.peak_pressure;
  out.friction_power = c.friction_power;
  out.footprint_length = c.elements_in_contact ? c.patch_max.x() - c.patch_min.x() : 0.0;
  out.footprint_width = c.elements_in_contact ? c.patch_max.y() - c.patch_min.y() : 0.0;
}

void fill_rim_output(const Eigen::Matrix3d& rotation, const BeltForces& belt, FTireOutput& out) {
  const Eigen::Matrix3d c = c_axis(rotation);
  out.force_c = c.transpose() * (rotation * belt.rim_force);
  out.moment_c = c.transpose() * (rotation * belt.rim_moment);
}

}  // namespace

FTireModel::FTireModel(const BeltParameters& belt, const TreadParameters& tread,
                       const Friction& friction)
    : belt_(std::make_unique<BeltModel>(belt)),
      tread_(std::make_unique<TreadModel>(*belt_, tread, friction)) {
  outer_radius_ = belt_->radius();
  for (const TreadElement& e : tread_->elements())
    outer_radius_ = std::max(outer_radius_, belt_->radius() + e.height);
}

std::unique_ptr<FTireModel> load_ftire_model(const TireDataFile& file, const std::string& label) {
  const BeltParameters belt = belt_parameters_from(file, label);
  const double arc = belt.radius * 2.0 * 3.14159265358979323846 / belt.node_count;
  const TreadParameters tread = tread_parameters_from(file, belt.radius, arc, label);
  return std::make_unique<FTireModel>(belt, tread, file.basic.friction);
}

Eigen::Matrix3d wheel_rotation(double yaw, double camber, double spin) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(camber, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Matrix3d c_axis(const Eigen::Matrix3d& rim_rotation) {
  const Eigen::Vector3d y = rim_rotation.col(1);
  Eigen::Vector3d x = y.cross(Eigen::Vector3d::UnitZ());
  x.normalize();
  Eigen::Matrix3d c;
  c.col(0) = x;
  c.col(1) = y;
  c.col(2) = x.cross(y);
  return c;
}

FTireState ftire_reference_state(const FTireModel& model) {
  FTireState s;
  s.belt = reference_state(model.belt());
  s.tread = initial_tread_state(model.tread());
  return s;
}

std::string FTireSimulationOptions::Validate() const {
  if (const std::string m = integrator.Validate(); !m.empty()) return m;
  if (!(max_rim_rotation_per_step > 0.0)) return "max_rim_rotation_per_step must be > 0";
  if (!(gravity >= 0.0 && std::isfinite(gravity))) return "gravity must be >= 0";
  return {};
}

FTireSimulation::FTireSimulation(const FTireModel& model, const Road& road,
                                 const FTireSimulationOptions& options)
    : model_(model), road_(road), options_(options) {
  if (const std::string m = options_.Validate(); !m.empty())
    throw InputError("FTire simulation options: " + m);
  integrator_ = std::make_unique<BeltIntegrator>(model.belt(), options_.integrator);
  integrator_->set_load_pattern(contact_pattern(model.belt()));
}

FTireSimulation::~FTireSimulation() = default;

BeltConditions FTireSimulation::conditions_at(const RimKinematics& k) const {
  BeltConditions c;
  c.pressure = pressure_;
  const Eigen::Matrix3d qt = k.pose.rotation.transpose();
  // gravity as an upward acceleration of the rim frame (d'Alembert)
  c.rim.acceleration = qt * (k.acceleration + options_.gravity * Eigen::Vector3d::UnitZ());
  c.rim.angular_velocity = qt * k.pose.angular_velocity;
  c.rim.angular_acceleration = qt * k.angular_acceleration;
  return c;
}

void FTireSimulation::initialize(const FTireState& state, const RimTrajectory& trajectory,
                                 double pressure) {
  state_ = state;
  trajectory_ = trajectory;
  pressure_ = pressure;
  const RimKinematics k = trajectory_(state_.time);
  ContactOptions co;
  co.with_jacobians = false;
  evaluate_contact(model_.belt(), model_.tread(), road_, state_.time, k.pose, state_.belt.position,
                   state_.belt.velocity, state_.tread, co, contact_);
  integrator_->initialize(state_.belt, conditions_at(k), contact_.force);
  evaluate_output(k);
}

void FTireSimulation::evaluate_output(const RimKinematics& k) {
  output_.time = state_.time;
  fill_contact_output(contact_, output_);
  fill_rim_output(k.pose.rotation, integrator_->last_evaluation(), output_);
}

FTireStepSummary FTireSimulation::step(double h) {
  FTireStepSummary summary;
  if (!(h > 0.0 && std::isfinite(h))) {
    summary.message = "the step length must be > 0 and finite";
    return summary;
  }
  const RimKinematics k_start = trajectory_(state_.time);
  const RimKinematics k_end = trajectory_(state_.time + h);
  const double spin = std::max(k_start.pose.angular_velocity.norm(),
                               k_end.pose.angular_velocity.norm()) * h;
  const int n = std::max(1, static_cast<int>(std::ceil(spin / options_.max_rim_rotation_per_step -
                                                        1e-12)));
  const double hs = h / n;
  for (int sub = 0; sub < n; ++sub) {
    std::string message;
    if (!advance(hs, 0, summary, message)) {
      std::ostringstream msg;
      msg << "substep " << sub + 1 << "/" << n << ": " << message;
      summary.message = msg.str();
      return summary;
    }
  }
  summary.converged = true;
  evaluate_output(k_end);
  return summary;
}

bool FTireSimulation::advance(double hs, int depth, FTireStepSummary& summary,
                              std::string& message) {
  const double t1 = state_.time + hs;
  const RimKinematics k = trajectory_(t1);
  if (!k.pose.position.allFinite() || !k.pose.velocity.allFinite() ||
      !k.pose.angular_velocity.allFinite() || !k.pose.rotation.allFinite() ||
      !k.acceleration.allFinite() || !k.angular_acceleration.allFinite()) {
    std::ostringstream s;
    s << "the rim kinematics at t = " << t1 << " s are not finite";
    message = s.str();
    return false;
  }
  const BeltConditions cond = conditions_at(k);
  // Contact processor at the predicted end of the step (constant acceleration), then the
  // structure with the contact forces linearized about that prediction.
  const BeltState& b = state_.belt;
  LinearizedLoad load;
  load.position = b.position + hs * b.velocity + 0.5 * hs * hs * b.acceleration;
  load.velocity = b.velocity + hs * b.acceleration;
  ContactOptions predict;
  predict.time_step = hs;
  // the step's velocity is linear in its position about this predictor: one folded tangent
  predict.rate_factor = integrator_->velocity_per_position(hs);
  ContactResult& predicted = predicted_;  // a member: its buffers are reused
  evaluate_contact(model_.belt(), model_.tread(), road_, t1, k.pose, load.position, load.velocity,
                   state_.tread, predict, predicted);
  load.force = std::move(predicted.force);
  load.stiffness = std::move(predicted.stiffness);
  load.damping = std::move(predicted.damping);
  BeltState trial = state_.belt;
  const BeltStepSummary s = integrator_->step(trial, cond, hs, &load);
  summary.newton_iterations += s.iterations;
  if (!s.converged()) {
    // A step across an abrupt change of the contact (a cleat edge) may defeat Newton from the
    // predictor: retry it as two half steps, up to 1/16 of the substep.
    if (depth < 4) {
      ++summary.retries;
      return advance(0.5 * hs, depth + 1, summary, message) &&
             advance(0.5 * hs, depth + 1, summary, message);
    }
    std::ostringstream msg;
    msg << "belt step to t = " << t1 << " s (h = " << hs << " s): " << s.BriefReport();
    message = msg.str();
    return false;
  }
  // Tread states at the converged belt (forces only): what the next step starts from.
  ContactOptions correct = predict;
  correct.with_jacobians = false;
  evaluate_contact(model_.belt(), model_.tread(), road_, t1, k.pose, trial.position,
                   trial.velocity, state_.tread, correct, contact_);
  // Penetration far beyond the tread (the belt itself reaching the road) is a misuse case the
  // model cannot represent: report it instead of integrating on.
  if (contact_.peak_pressure > 1e3 * model_.tread().parameters().rubber_modulus) {
    std::ostringstream msg;
    msg << "at t = " << t1 << " s the contact pressure " << contact_.peak_pressure
        << " Pa exceeds 1000 times the tread modulus: the belt has run into the road";
    message = msg.str();
    return false;
  }
  state_.belt = std::move(trial);
  state_.tread = contact_.state;
  state_.time = t1;
  ++summary.substeps;
  return true;
}

std::string FTireStaticOptions::Validate() const {
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (!(tolerance > 0.0)) return "tolerance must be > 0";
  return {};
}

FTireStaticSummary solve_ftire_static(const FTireModel& model, const Road& road,
                                      const RimPose& pose, double pressure,
                                      const FTireStaticOptions& options, FTireState& state,
                                      FTireOutput& output, FTireStaticWorkspace* workspace,
                                      const Eigen::VectorXd* start) {
  if (const std::string m = options.Validate(); !m.empty())
    throw InputError("FTire static options: " + m);
  FTireStaticSummary summary;
  const BeltModel& belt = model.belt();
  BeltConditions cond;
  cond.pressure = pressure;
  RimPose at_rest = pose;
  at_rest.velocity.setZero();
  at_rest.angular_velocity.setZero();
  const Eigen::VectorXd v0 = Eigen::VectorXd::Zero(belt.dof_count());
  ContactOptions co;
  co.time_step = INFINITY;
  const double relaxed = INFINITY;

  Eigen::VectorXd q = start ? *start : state.belt.position;
  FTireStaticWorkspace local;
  FTireStaticWorkspace& ws = workspace ? *workspace : local;
  BeltForces& bf = ws.belt;
  ContactResult& cf = ws.contact;
  const auto residual = [&](const Eigen::VectorXd& at, bool jac) {
    evaluate_belt(belt, cond, state.belt, at, v0, relaxed, jac, bf);
    co.with_jacobians = jac;
    evaluate_contact(belt, model.tread(), road, state.time, at_rest, at, v0, state.tread, co, cf);
    return Eigen::VectorXd(bf.force + cf.force);
  };
  CyclicBandSolver band(belt.dof_count(), kBeltDofPerNode * 3 + kBeltDofPerNode - 1);
  // The force scale includes the pressure load of one node, p b_p R Delta: the belt's internal
  // forces (pretension, the springs balancing it) are of that order however small the net
  // force is, and set the residual's round-off and the friction elements' stick/slip noise.
  // Without it the first contact step of a high-pressure tire (net forces of a few N) asked
  // for 1e-7 N absolute against internal forces of 1e4 N (a truck at 8.5 bar).
  const double node_load = pressure * belt.pressure_width(pressure) * belt.radius() * belt.angle_step();
  Eigen::VectorXd r = residual(q, true);
  for (int it = 0; it <= options.max_iterations; ++it) {
    summary.iterations = it;
    summary.residual_norm = r.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(summary.residual_norm)) {
      summary.message = "the static residual is not finite";
      return summary;
    }
    const double scale =
        1.0 + node_load + cf.force.lpNorm<Eigen::Infinity>() + bf.force.lpNorm<Eigen::Infinity>();
    if (summary.residual_norm <= options.tolerance * scale) {
      summary.converged = true;
      break;
    }
    if (it == options.max_iterations) break;
    // Newton on r(q) = f_belt + f_contact = 0, tangent dr/dq = K_belt + K_contact.
    band.set_zero();
    band.add(bf.stiffness, 1.0);
    if (cf.stiffness.nonZeros() > 0) band.add(cf.stiffness, 1.0);
    if (!band.factorize()) {
      summary.message = "the static tangent is singular";
      return summary;
    }
    const Eigen::VectorXd dq = band.solve(-r);
    // backtracking on |r|: the contact set and the friction states switch inside a step. The
    // full step, accepted in most iterations, is evaluated with the tangent at once (saving a
    // second evaluation at the same point); a shorter one gets its tangent after acceptance.
    double alpha = 1.0;
    Eigen::VectorXd q_try, r_try;
    bool tangent_at_try = false;
    for (int ls = 0; ls < 8; ++ls) {
      q_try = q + alpha * dq;
      tangent_at_try = ls == 0;
      r_try = residual(q_try, tangent_at_try);
      if (r_try.lpNorm<Eigen::Infinity>() < summary.residual_norm) break;
      alpha *= 0.5;
    }
    q = q_try;
    r = tangent_at_try ? r_try : residual(q, true);
  }
  if (!summary.converged) {
    std::ostringstream m;
    m << "static equilibrium not reached in " << options.max_iterations
      << " Newton iterations (|r| = " << summary.residual_norm << " N)";
    summary.message = m.str();
    return summary;
  }
  state.belt.position = q;
  state.belt.velocity.setZero();
  state.belt.acceleration.setZero();
  state.belt.rim = bf.rim;
  state.tread = cf.state;
  output.time = state.time;
  fill_contact_output(cf, output);
  fill_rim_output(pose.rotation, bf, output);
  return summary;
}

}  // namespace ftire
