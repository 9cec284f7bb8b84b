#pragma once
// FTire/static: the load cases of FTire/calc (ftire/static_case.h) computed with the FTire model
// itself, with the options and the result shape of FETire/static (fetire/static_analysis.h), so
// that the two models answer the same questions (DESIGN.md section 8; docs/ftire-tread.md).
//
// The road stays at rest and the rim moves (the same relative motion as FETire's moving road):
// the rim is cambered by R_x(gamma) (gamma > 0 leans the top of the wheel to -y, ISO 8855), placed
// where the tread just touches the road or the cleat top (deflection d = 0), and lowered by d in
// steps; for load control each step's d is found by secant iterations on F_z(d). Lateral,
// longitudinal and torsion cases then move the rim by -s along y or x, or turn it by -psi about the
// vertical, at the loaded height and high friction (the road's friction scale raises the tire's
// adhesion to high_friction_mu), so the road travels +s / turns +psi relative to the tire as in
// FETire. Every step is solve_ftire_static() from the previous step's state: friction follows the
// loading path. Forces are those of the road on the tire, C-axis, moments about the rim centre.
#include <Eigen/Core>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ftire/ftire_model.h"
#include "ftire/road.h"
#include "ftire/static_case.h"

namespace ftire {

struct FTireStaticCaseOptions {
  StaticCase load_case = StaticCase::kFlat;
  double pressure = 0.0;              ///< [Pa] gauge, > 0
  std::optional<double> deflection_m;  ///< [m] > 0 final deflection (deflection control), or
  std::optional<double> load_n;        ///< [N] > 0 final F_z (load control): exactly one
  int steps = 10;                     ///< vertical steps >= 1
  /// [m] instead of deflection_m and steps: the vertical steps end exactly at these
  /// deflections (strictly increasing, each in (0, 0.2)), one step each (preprocessing walks a
  /// measured curve's deflections in one loading path)
  std::vector<double> deflection_path;
  FTireStaticOptions solver;  ///< Newton options of every step
  double camber_rad = 0.0;            ///< [rad], |gamma| <= 30 deg, camber cases only
  std::optional<CleatSpec> cleat;     ///< cleat cases (cleat-longitudinal turns it along x)
  double travel = 0.0;                ///< [m] or [rad] (torsion); 0: 10 mm / 3 deg
  int tangential_steps = 5;           ///< >= 1
  double high_friction_mu = 3.0;      ///< [-] adhesion of the tangential cases
  /// flat case only: a road to load the tire on instead of the level road at z = 0 (a drum at
  /// rest, say); d stays counted from the touch of the plane z = 0. Must outlive the call.
  const Road* road = nullptr;
  /// Buffers for the solves (FTireStaticWorkspace), or nullptr for the case's own: pass one to
  /// a sequence of cases on the same model so that they share it. Not thread-safe: one per
  /// thread. Must outlive the call.
  FTireStaticWorkspace* workspace = nullptr;
  std::string Validate() const;
};

struct FTireStaticStep {
  bool tangential = false;
  double deflection_m = 0.0;    ///< d [m]
  double displacement_m = 0.0;  ///< s [m] of the road relative to the tire
  double rotation_rad = 0.0;    ///< psi [rad] of the road relative to the tire (torsion)
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();    ///< [N] road on tire, C-axis
  Eigen::Vector3d moment_nm = Eigen::Vector3d::Zero();  ///< [N m] about the rim centre, C-axis
  double contact_area_m2 = 0.0;
  double footprint_length_m = 0.0;
  double footprint_width_m = 0.0;
  double peak_pressure_pa = 0.0;
  int elements_in_contact = 0;
  int newton_iterations = 0;
};

struct FTireStaticCaseSummary {
  bool converged = false;
  std::string message;  ///< what failed at which step (empty when converged)
  std::vector<FTireStaticStep> steps;
  double touch_height_m = 0.0;  ///< [m] rim-centre height at d = 0
  double solve_time_s = 0.0;
  FTireState final_state;
  /// dF_z/dd [N/m] over the last two vertical steps (0 with fewer than two).
  double vertical_stiffness_n_m() const;
};

/// Runs one load case; `on_step` (optional) sees every converged step.
FTireStaticCaseSummary ftire_static_load_case(
    const FTireModel& model, const FTireStaticCaseOptions& options,
    const std::function<void(const FTireStaticStep&)>& on_step = {});

}  // namespace ftire
