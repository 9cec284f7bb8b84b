#pragma once
// The step table, CSV and JSON of a static load case, shared by `fetire-calc static` and
// `ftire-sim static` so that both tools print and write the same shape (DESIGN.md section 8).
#include <Eigen/Core>

#include <string>
#include <vector>

#include "ftire/csv.h"
#include "ftire/json.h"

namespace ftire::app {

/// One step of a static load case, as both models report it.
struct StaticRow {
  bool tangential = false;
  double deflection_m = 0.0;
  double displacement_m = 0.0;  ///< road travel [m]
  double rotation_rad = 0.0;    ///< road turn [rad] (torsion)
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();    ///< road on tire, C-axis [N]
  Eigen::Vector3d moment_nm = Eigen::Vector3d::Zero();  ///< about the wheel centre [N m]
  double contact_area_m2 = 0.0;
  double footprint_length_m = 0.0;
  double footprint_width_m = 0.0;
  double peak_pressure_pa = 0.0;
  int newton_iterations = 0;
};

/// The table: header line and one line per step (columns in mm, N, N m, cm^2, kPa).
std::string static_table(const std::vector<StaticRow>& rows, bool torsion);
/// The CSV columns (SI, units in the header).
std::vector<CsvColumn> static_csv(const std::vector<StaticRow>& rows);
/// The JSON object of one step (the keys of both tools; the caller adds its own extras).
Json static_step_json(const StaticRow& row, bool torsion);

}  // namespace ftire::app
