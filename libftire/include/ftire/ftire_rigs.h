#pragma once
// Test rigs run with FTire (the seed's FTire/calc and FTire/fit procedures; docs/ftire-tread.md):
// the fixed-axle cleat test on a flat road or a drum.
//
// Cleat test. The standing tire is loaded statically on the flat road (or the drum at rest) to
// the load F_z, or placed at the axle height H; that height is then held (a fixed axle, as on a
// cleat rig) while the tire rolls at speed V: on the flat rig the rim moves forward at V over a
// cleat lying lead_in ahead; on the drum rig the rim stays and the drum's surface moves at V
// (its cleat reaches the top after lead_in). The rim spins at Omega = V / r_e with the effective
// rolling radius r_e = rolling_circumference / (2 pi) of the data file (prescribed spin, as the
// FTire interface takes rim motion; the rim's own spin dynamics belong to the vehicle model).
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
  double rolling_radius_m = 0.0;        ///< r_e [m] > 0 of the prescribed spin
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
  double simulated_time_s = 0.0;
  double cpu_time_s = 0.0;  ///< of the rolling run (not the preload)
  long substeps = 0;
  std::vector<double> time_s, x_m, fx_n, fy_n, fz_n, mx_nm, my_nm, mz_nm;
  std::vector<int> contact_elements;  ///< in contact per step
  double real_time_factor() const { return simulated_time_s > 0 ? cpu_time_s / simulated_time_s : 0.0; }
};

CleatTestResult run_cleat_test(const FTireModel& model, const CleatTestOptions& options);

}  // namespace ftire
