#pragma once
// Scenario files for `ftire-sim run` (docs/ftire-tread.md, "Scenarios"): a road, the inflation
// pressure (a table over time if it changes), the prescribed rim motion as tables over time and
// the output channels. Strict YAML (unknown keys, wrong units, broken rules are InputErrors
// naming file, line and key):
//
//   road: 20x20                # a cleat SPEC, a road file (relative to the scenario) or
//                              # {type: ..., ...} inline as in a road file (docs/roads.md)
//   duration: 0.3 s            # simulated time, > 0
//   step: 0.5 ms               # integration and output step, > 0
//   start: static              # static (equilibrium at the first rim pose, default) or free
//   pressure: {time: [0, 0.1, 0.1001], value: [2.5 bar, 2.5 bar, 2.0 bar]}   # or one value
//   rim:                       # tables over time, monotone cubic (PCHIP) interpolation
//     time: [0, 0.3]           # s, strictly increasing, covering [0, duration]
//     x: [0, 3]                # m, rim centre (world: x forward, y left, z up; road at z = 0)
//     y: [0, 0]                # m (optional, default 0)
//     z: [0.30, 0.30]          # m
//     camber: [0, 0]           # rad or with a unit (optional, default 0)
//     yaw: [0, 0]              # rad (optional)
//     spin_rate: [32, 32]      # rad/s about the spin axis (integrated to the spin angle)
//   outputs: [fx, fy, fz, mx, my, mz, contact_area, elements_in_contact, x, z]  # optional
//
// The rim velocity and acceleration are the derivatives of the interpolants (velocity analytic,
// acceleration by a central difference of it), so a table must be smooth where the tire should
// not feel a kick.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ftire/friction.h"
#include "ftire/ftire_model.h"
#include "ftire/road.h"

namespace ftire {

struct Scenario {
  RoadSpec road = FlatRoadSpec{};
  double duration = 0.0;  ///< [s]
  double step = 5e-4;     ///< [s]
  bool start_static = true;
  std::vector<double> pressure_time, pressure;  ///< [s], [Pa] gauge; empty: the file's nominal
  std::vector<double> time, x, y, z, camber, yaw, spin_rate;  ///< [s, m, m, m, rad, rad, rad/s]
  std::vector<std::string> outputs;  ///< channel names (scenario_channel_names())
};

/// The channels a scenario may ask for, with their units: time [s], x, y, z [m] (rim centre),
/// fx, fy, fz [N], mx, my, mz [N m] (tire on rim, C-axis), contact_area [m^2], peak_pressure [Pa],
/// footprint_length, footprint_width [m], elements_in_contact [-], pressure [Pa].
const std::vector<std::pair<std::string, std::string>>& scenario_channel_names();

Scenario read_scenario_file(const std::string& path);
Scenario read_scenario_string(const std::string& text, const std::string& label,
                              const std::string& base_dir = ".");

struct ScenarioResult {
  bool converged = false;
  std::string message;
  std::map<std::string, std::vector<double>> channels;  ///< "time" plus the outputs
  double cpu_time_s = 0.0;
  long substeps = 0;
};

/// Runs the scenario with `nominal_pressure` [Pa] where it gives none.
ScenarioResult run_scenario(const FTireModel& model, const Scenario& scenario,
                            double nominal_pressure, const FTireSimulationOptions& options);

}  // namespace ftire
