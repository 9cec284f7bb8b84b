#pragma once
// Test rigs run with FTire (the seed's FTire/calc and FTire/fit procedures; docs/ftire-tread.md):
// the fixed-axle cleat test on a flat road or a drum.
//
// Cleat test. The standing tire is loaded statically on the flat road (or the drum at rest) to
// the load F_z, or placed at the axle height H; that height is then held (a fixed axle, as on a
// cleat rig) while the tire rolls at speed V: on the flat rig the rim moves forward at V over a
// cleat lying lead_in ahead; on the drum rig the rim stays and the drum's surface moves at V
// (its cleat reaches the top after lead_in). The rim spins at Omega = V / r_e (prescribed spin, as
// the FTire interface takes rim motion; the rim's own spin dynamics belong to the vehicle model),
// r_e given or found as the free-rolling radius (zero drive torque M_y) of the model itself.
// Channels: forces of the tire on the rim (= road on tire in statics) and moments about the rim
// centre, C-axis, every step.
#include <optional>
#include <string>
#include <vector>

#include "ftire/ftire_model.h"
#include "ftire/road.h"

namespace ftire {

struct CleatTestOptions {
  double speed = 0.0;                   ///< V [m/s] > 0
  std::optional<double> load_n;         ///< F_z [N] > 0 preload, or
  std::optional<double> axle_height_m;  ///< H [m] > 0 above the road plane / drum top: one of them
  CleatSpec cleat;                      ///< the cleat (its x is ignored: placed lead_in ahead)
  std::optional<double> drum_radius_m;  ///< drum rig of this radius [m]; absent: flat road
  double pressure = 0.0;                ///< [Pa] gauge > 0
  /// r_e [m] of the prescribed spin Omega = V / r_e; 0: free rolling (M_y = 0) found first on the
  /// flat road at the held axle height (find_free_rolling), also on the drum rig
  double rolling_radius_m = 0.0;
  double lead_in_m = 0.5;               ///< [m] > 0 rolled before the cleat's centre
  double duration_s = 0.0;              ///< [s] >= 0; 0: (lead_in + 0.4 m) / V
  double step_s = 5e-4;                 ///< [s] > 0 output and integration step
  FTireSimulationOptions simulation;
  std::string Validate() const;
};

struct CleatTestResult {
  bool converged = false;
  std::string message;  ///< what failed, where (empty when converged)
  double axle_height_m = 0.0;    ///< [m] held during the run
  double preload_n = 0.0;        ///< [N] F_z of the static preload
  double spin_rad_s = 0.0;       ///< [rad/s] Omega
  double rolling_radius_m = 0.0;  ///< [m] r_e used
  double rolling_resistance_n = 0.0;  ///< [N] -F_x at free rolling (0 when r_e was given)
  double simulated_time_s = 0.0;
  double cpu_time_s = 0.0;  ///< of the rolling run (not the preload)
  long substeps = 0;
  std::vector<double> time_s, x_m, fx_n, fy_n, fz_n, mx_nm, my_nm, mz_nm;
  std::vector<int> contact_elements;  ///< in contact per step
  double real_time_factor() const { return simulated_time_s > 0 ? cpu_time_s / simulated_time_s : 0.0; }
};

CleatTestResult run_cleat_test(const FTireModel& model, const CleatTestOptions& options);

}  // namespace ftire

namespace ftire {

/// Steady-state sweeps (the seed's side-force and mu-slip characteristics). At each point the
/// tire, preloaded standing to F_z and then held at that axle height, rolls at speed V on a flat
/// road for `settle_m` metres (several relaxation lengths) and the forces are averaged over the
/// last `average_m` metres.
///   side force: the wheel is yawed by the slip angle alpha about the vertical while the rim
///     moves along world x, so that in the wheel frame tan(alpha) = -v_y / v_x; spin from r_e;
///   mu-slip:    no yaw, spin Omega = (1 + kappa) V / r_e (kappa > 0 drives).
struct SweepOptions {
  enum class Kind { kSideForce, kMuSlip };
  Kind kind = Kind::kSideForce;
  double speed = 0.0;            ///< V [m/s] > 0
  double load_n = 0.0;           ///< F_z [N] > 0 of the preload
  double pressure = 0.0;         ///< [Pa] > 0 gauge
  double rolling_radius_m = 0.0;  ///< r_e [m]; 0: free rolling found first (find_free_rolling)
  std::vector<double> points;    ///< alpha [rad] or kappa [-]
  double settle_m = 0.8;         ///< [m] > 0 rolled before averaging
  double average_m = 0.2;        ///< [m] > 0 averaged over
  double step_s = 5e-4;          ///< [s]
  FTireSimulationOptions simulation;
  std::string Validate() const;
};

struct SweepPoint {
  double slip = 0.0;  ///< alpha [rad] or kappa [-]
  Eigen::Vector3d force_c = Eigen::Vector3d::Zero();   ///< [N] mean, tire on rim, C-axis
  Eigen::Vector3d moment_c = Eigen::Vector3d::Zero();  ///< [N m] mean, about the rim centre
  double sliding_share = 0.0;  ///< [-] of the elements in contact, mean over the window
  /// [m] relaxation length: the distance rolled until the force (Fy for side force, Fx for
  /// mu-slip) first reaches 1 - 1/e of its steady value, from the slip applied at once at the
  /// start of the run (a first-order lag's time constant times V); 0 if the force is ~0
  double relaxation_length_m = 0.0;
};

struct SweepResult {
  bool converged = false;
  std::string message;
  double axle_height_m = 0.0;
  double rolling_radius_m = 0.0;  ///< [m] r_e used
  std::vector<SweepPoint> points;
  double cpu_time_s = 0.0;
};

SweepResult run_sweep(const FTireModel& model, const SweepOptions& options);

/// The free-rolling state at the axle height h [m] (above the flat road z = 0) and speed V [m/s]:
/// the spin at which the tire exerts no torque about the spin axis on the rim (M_y = 0, zero
/// drive torque), found by secant iterations on M_y(Omega) over short straight runs of
/// `run_m` metres (means over the last 20 %), starting from V / r_guess. Reports the effective
/// rolling radius r_e = V / Omega [m] and the rolling-resistance force -F_x there.
struct FreeRolling {
  bool converged = false;
  std::string message;
  double spin_rad_s = 0.0;
  double rolling_radius_m = 0.0;
  Eigen::Vector3d force_c = Eigen::Vector3d::Zero();   ///< [N] mean at free rolling
  Eigen::Vector3d moment_c = Eigen::Vector3d::Zero();  ///< [N m]
  int runs = 0;
};
FreeRolling find_free_rolling(const FTireModel& model, const FTireState& standing, double height,
                              double speed, double pressure, double r_guess,
                              const FTireSimulationOptions& simulation, double run_m = 0.6,
                              double step_s = 5e-4);

}  // namespace ftire
