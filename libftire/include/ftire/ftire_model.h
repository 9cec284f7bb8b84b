#pragma once
// FTire: the flexible belt (ftire/belt_model.h) with the tread and contact model
// (ftire/tread.h) on a road, in the time domain and in static equilibrium (DESIGN.md section 6;
// docs/ftire-tread.md).
//
// Split (STYLE.md): FTireModel (belt + tread, built from a tire data file, constant);
// FTireState (belt state, tread state, time); FTireSimulation (advances a state along a rim
// trajectory: contact processor, then the belt by the implicit generalized-alpha step with the
// contact forces linearized about the predicted state; substeps when the rim turns more than a
// threshold); solve_ftire_static (quasi-static equilibrium at a fixed rim pose, from a previous
// state, friction incremental). No global state: instances are independent and may run on
// different threads.
//
// Frames. World = road frame (x forward, y left, z up, road plane z = 0). The rim frame is the
// belt's (ftire/belt_model.h): world = c + Q rim. C-axis (wheel carrier): y_C = Q e_y (spin
// axis), x_C = y_C x e_z normalized (forward, horizontal), z_C = x_C x y_C. Reported forces are
// those the tire exerts on the rim (the wheel load Fz is positive), moments about the rim centre.
#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>

#include "ftire/belt_integrator.h"
#include "ftire/belt_model.h"
#include "ftire/road.h"
#include "ftire/tire_data.h"
#include "ftire/tread.h"

namespace ftire {

/// The whole FTire model of one tire.
class FTireModel {
 public:
  FTireModel(const BeltParameters& belt, const TreadParameters& tread, const Friction& friction);
  const BeltModel& belt() const { return *belt_; }
  const TreadModel& tread() const { return *tread_; }
  /// [m] the largest radius of the unloaded tread surface (belt radius + centre surface height)
  double outer_radius() const { return outer_radius_; }

 private:
  std::unique_ptr<BeltModel> belt_;
  std::unique_ptr<TreadModel> tread_;
  double outer_radius_ = 0.0;
};

/// Builds the model from a tire data file with internal data (belt_parameters_from and
/// tread_parameters_from); InputError on data it cannot use.
std::unique_ptr<FTireModel> load_ftire_model(const TireDataFile& file, const std::string& label);

/// Rim pose and motion at an instant, world frame.
struct RimKinematics {
  RimPose pose;
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< c_ddot [m/s^2]
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< omega_w_dot [rad/s^2]
};
/// The caller's prescribed rim motion as a function of time [s].
using RimTrajectory = std::function<RimKinematics(double)>;

/// Rotation of a wheel with camber `camber` [rad] (about world x; positive leans the top
/// to -y, ISO 8855 inclination), toe/yaw `yaw` [rad] (about world z) and spin angle `spin` [rad] (about the
/// spin axis): Q = R_z(yaw) R_x(camber) R_y(spin).
Eigen::Matrix3d wheel_rotation(double yaw, double camber, double spin);

struct FTireState {
  double time = 0.0;  ///< [s]
  BeltState belt;
  TreadState tread;
};
/// The unloaded, inflated reference at rest, no contact.
FTireState ftire_reference_state(const FTireModel& model);

/// What one evaluation reports (C-axis unless said otherwise).
struct FTireOutput {
  double time = 0.0;  ///< [s]
  Eigen::Vector3d force_c = Eigen::Vector3d::Zero();   ///< [N] tire on rim, C-axis
  Eigen::Vector3d moment_c = Eigen::Vector3d::Zero();  ///< [N m] about the rim centre, C-axis
  Eigen::Vector3d contact_force_w = Eigen::Vector3d::Zero();  ///< [N] road on tire, world
  int elements_in_contact = 0;
  int elements_sliding = 0;
  double contact_area = 0.0;    ///< [m^2]
  double peak_pressure = 0.0;   ///< [Pa]
  double footprint_length = 0.0;  ///< [m] x extent of the elements in contact (world)
  double footprint_width = 0.0;   ///< [m] y extent
  double friction_power = 0.0;  ///< [W]
};

struct FTireSimulationOptions {
  /// The belt's generalized-alpha step; FTire's default spectral radius is 0.8 (DESIGN.md
  /// section 6): the contact forces switch element by element as the tread enters and leaves
  /// the patch, and some numerical damping of the highest frequencies keeps those switches from
  /// ringing (rho_inf = 1, the trapezoidal rule, is available).
  BeltIntegratorOptions integrator = [] {
    BeltIntegratorOptions o;
    o.spectral_radius = 0.8;
    return o;
  }();
  /// [rad] > 0: a step whose rim spin angle exceeds this is split into equal substeps
  double max_rim_rotation_per_step = 0.017453292519943295;
  /// [m/s^2] >= 0 along -z of the world, on the belt mass. 0 by default, as a rig's tared hub
  /// measurement and the static solver (which has none); 9.81 for a vehicle simulation.
  double gravity = 0.0;
  std::string Validate() const;
};

struct FTireStepSummary {
  bool converged = false;
  int substeps = 0;
  int newton_iterations = 0;  ///< summed over substeps
  int retries = 0;  ///< substeps that Newton failed and that were split in two
  std::string message;        ///< what failed, where (empty when converged)
};

/// Advances one tire along a prescribed rim trajectory on a road.
class FTireSimulation {
 public:
  /// Model and road must outlive the simulation. Throws InputError on invalid options.
  FTireSimulation(const FTireModel& model, const Road& road, const FTireSimulationOptions& options);
  ~FTireSimulation();

  /// Starts from `state` at state.time with the rim at trajectory(state.time) and pressure
  /// [Pa, gauge]; evaluates the contact and the consistent accelerations.
  void initialize(const FTireState& state, const RimTrajectory& trajectory, double pressure);
  /// Advances by h [s] > 0 (in substeps); on failure the state stays at the last good substep.
  FTireStepSummary step(double h);
  /// Changes the inflation pressure from the next step on [Pa, gauge].
  void set_pressure(double pressure) { pressure_ = pressure; }

  const FTireState& state() const { return state_; }
  const FTireOutput& output() const { return output_; }
  const ContactResult& contact() const { return contact_; }

 private:
  BeltConditions conditions_at(const RimKinematics& k) const;
  bool advance(double hs, int depth, FTireStepSummary& summary, std::string& message);
  void evaluate_output(const RimKinematics& k);

  const FTireModel& model_;
  const Road& road_;
  FTireSimulationOptions options_;
  RimTrajectory trajectory_;
  double pressure_ = 0.0;
  FTireState state_;
  FTireOutput output_;
  ContactResult contact_;
  ContactResult predicted_;  // the contact processor at the predicted end of a substep
  std::unique_ptr<BeltIntegrator> integrator_;
};

/// The C-axis rotation (columns x_C, y_C, z_C in world) for a rim rotation Q.
Eigen::Matrix3d c_axis(const Eigen::Matrix3d& rim_rotation);

// ----- static equilibrium -----

struct FTireStaticOptions {
  int max_iterations = 60;  ///< Newton iterations per load step
  /// converged when |r|_inf <= tolerance * (1 N + p b_p R Delta + |f_contact|_inf + |f_belt|_inf)
  /// [relative]; p b_p R Delta is one node's pressure load, the scale of the internal forces
  double tolerance = 1e-8;
  std::string Validate() const;
};

struct FTireStaticSummary {
  bool converged = false;
  int iterations = 0;
  double residual_norm = 0.0;  ///< [N] |r|_inf at return
  std::string message;
};

/// Buffers of solve_ftire_static that keep their memory, and the tangent's sparsity pattern,
/// from one call to the next on the same model: a sequence of solves (a load case's steps,
/// preprocessing's static targets) passes one, so that it does not allocate, fault in and
/// re-sort the belt's triplet lists and the 20k-element tread state at every call (that was
/// about half of a preprocessing evaluation). One per thread; the contents carry no results.
struct FTireStaticWorkspace {
  BeltForces belt;
  ContactResult contact;
};

/// Quasi-static equilibrium of the belt at a fixed rim pose (rim at rest, Maxwell elements
/// relaxed, the spring-friction and tread shear elements incremental from `state`), pressure
/// [Pa, gauge]. Newton with the analytic tangent of belt and contact and a backtracking line
/// search on |r|. On success `state` becomes the equilibrium and `output` its forces.
/// `workspace` (optional) is reused across calls (see FTireStaticWorkspace). `start` (optional)
/// is Newton's first iterate instead of state.belt.position (a predictor); the increments of
/// the friction elements are still taken from `state`.
FTireStaticSummary solve_ftire_static(const FTireModel& model, const Road& road,
                                      const RimPose& pose, double pressure,
                                      const FTireStaticOptions& options, FTireState& state,
                                      FTireOutput& output, FTireStaticWorkspace* workspace = nullptr,
                                      const Eigen::VectorXd* start = nullptr);

}  // namespace ftire
