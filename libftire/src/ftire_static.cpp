// FTire/static load cases (ftire/ftire_static.h).
#include "ftire/ftire_static.h"

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <sstream>

#include "ftire/error.h"

namespace ftire {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Rim pose of a static step: camber, turn psi of the tire relative to the road (the rim turns by
// -psi), rim centre at (-s_x, -s_y, z).
RimPose static_pose(double camber, double psi, double sx, double sy, double z) {
  RimPose p;
  p.rotation = wheel_rotation(-psi, camber, 0.0);
  p.position = Eigen::Vector3d(-sx, -sy, z);
  return p;
}

FTireStaticStep step_result(const FTireOutput& o, const Eigen::Matrix3d& /*rotation*/) {
  FTireStaticStep s;
  s.force_n = o.force_c;
  s.moment_nm = o.moment_c;
  s.contact_area_m2 = o.contact_area;
  s.footprint_length_m = o.footprint_length;
  s.footprint_width_m = o.footprint_width;
  s.peak_pressure_pa = o.peak_pressure;
  s.elements_in_contact = o.elements_in_contact;
  return s;
}

}  // namespace

std::string FTireStaticCaseOptions::Validate() const {
  if (!(pressure > 0.0 && std::isfinite(pressure))) return "pressure must be > 0";
  if (int(deflection_m.has_value()) + int(load_n.has_value()) + int(!deflection_path.empty()) != 1)
    return "give exactly one of deflection (deflection control), a deflection path and load "
           "(load control)";
  for (std::size_t i = 0; i < deflection_path.size(); ++i)
    if (!(deflection_path[i] > (i ? deflection_path[i - 1] : 0.0) && deflection_path[i] < 0.2))
      return "the deflection path must increase strictly within (0, 0.2) m";
  if (deflection_m && !(*deflection_m > 0.0 && *deflection_m < 0.2))
    return "deflection must be in (0, 0.2) m";
  if (load_n && !(*load_n > 0.0 && std::isfinite(*load_n))) return "load must be > 0";
  if (steps < 1 || tangential_steps < 1) return "steps and tangential_steps must be >= 1";
  if (!(std::abs(camber_rad) <= 30.0 * kPi / 180.0)) return "camber must be within +-30 deg";
  if (camber_rad != 0.0 && !is_camber_case(load_case))
    return "camber applies to camber-flat and camber-cleat only";
  if (is_cleat_case(load_case) != cleat.has_value())
    return is_cleat_case(load_case) ? "the cleat cases need a cleat" : "a cleat applies to cleat cases only";
  if (travel != 0.0 && !is_tangential_case(load_case))
    return "travel applies to lateral, longitudinal and torsion only";
  if (!(travel >= 0.0 && std::isfinite(travel))) return "travel must be >= 0";
  if (!(high_friction_mu > 0.0)) return "high_friction_mu must be > 0";
  if (const std::string m = solver.Validate(); !m.empty()) return "solver: " + m;
  if (road && load_case != StaticCase::kFlat) return "a road of one's own applies to the flat case only";
  return {};
}

double FTireStaticCaseSummary::vertical_stiffness_n_m() const {
  const FTireStaticStep* a = nullptr;
  const FTireStaticStep* b = nullptr;
  for (const FTireStaticStep& s : steps)
    if (!s.tangential) {
      a = b;
      b = &s;
    }
  if (!a || !b || b->deflection_m == a->deflection_m) return 0.0;
  return (b->force_n.z() - a->force_n.z()) / (b->deflection_m - a->deflection_m);
}

FTireStaticCaseSummary ftire_static_load_case(
    const FTireModel& model, const FTireStaticCaseOptions& o,
    const std::function<void(const FTireStaticStep&)>& on_step) {
  if (const std::string m = o.Validate(); !m.empty()) throw InputError("FTire static: " + m);
  const auto start = std::chrono::steady_clock::now();
  FTireStaticCaseSummary summary;
  const bool tangential = is_tangential_case(o.load_case);
  // high friction for the tangential cases: the road scales the tire's adhesion up to the
  // wanted coefficient (at a typical contact pressure of 0.2 MPa)
  const double scale = tangential
                           ? o.high_friction_mu / model.tread().friction().mu_adhesion(2e5)
                           : 1.0;
  std::unique_ptr<Road> road;
  double cleat_height = 0.0;
  if (o.cleat) {
    CleatSpec c = *o.cleat;
    if (o.load_case == StaticCase::kCleatLongitudinal) c.angle_rad += 0.5 * kPi;
    c.friction_scale *= scale;
    cleat_height = c.cleat.height;
    road = make_road(c);
  } else if (!o.road) {
    road = std::make_unique<FlatRoad>(0.0, scale);
  }
  const Road& the_road = road ? *road : *o.road;
  const double camber = is_camber_case(o.load_case) ? o.camber_rad : 0.0;

  // d = 0 where the lowest unloaded surface point touches the road plane (+ the cleat height)
  FTireState state = ftire_reference_state(model);
  const Eigen::Matrix3d q0 = wheel_rotation(0.0, camber, 0.0);
  double lowest = 0.0;
  for (const TreadElement& e : model.tread().elements())
    lowest = std::max(lowest, -(q0 * tread_kinematics(model.belt(), e, state.belt.position).position).z());
  summary.touch_height_m = lowest + cleat_height;

  const FTireStaticOptions& so = o.solver;
  FTireStaticWorkspace own;
  FTireStaticWorkspace* workspace = o.workspace ? o.workspace : &own;
  int total_iterations = 0;
  const auto solve = [&](double d, double s, double psi, FTireState& st, FTireOutput& out,
                         const Eigen::VectorXd* start = nullptr) {
    const double sx = o.load_case == StaticCase::kLongitudinal ? s : 0.0;
    const double sy = o.load_case == StaticCase::kLateral ? s : 0.0;
    const FTireStaticSummary r = solve_ftire_static(
        model, the_road, static_pose(camber, psi, sx, sy, summary.touch_height_m - d), o.pressure, so,
        st, out, workspace, start);
    total_iterations += r.iterations;
    return r;
  };
  const auto fail = [&](const std::string& where, const FTireStaticSummary& r) {
    summary.message = where + ": " + r.message;
    summary.solve_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return summary;
  };

  // vertical stage
  double d = 0.0, fz = 0.0, k_est = 2e5;  // k_est [N/m]: a first guess of dF_z/dd
  const bool on_path = !o.deflection_path.empty();
  const int vertical_steps = on_path ? static_cast<int>(o.deflection_path.size()) : o.steps;
  Eigen::VectorXd q_before = state.belt.position;  // the converged state before the last one
  double d_before = 0.0;
  for (int k = 1; k <= vertical_steps; ++k) {
    FTireOutput out;
    total_iterations = 0;
    const double d_prev = d, f_prev = fz;
    std::ostringstream where;
    where << "vertical step " << k << "/" << vertical_steps;
    if (on_path || o.deflection_m) {
      d = on_path ? o.deflection_path[k - 1] : *o.deflection_m * k / o.steps;
      // linear predictor from the last two converged states (the unloaded one before step 2):
      // Newton's start only, the friction increments are taken from the committed state; 14 %
      // fewer Newton iterations along preprocessing's loading paths
      Eigen::VectorXd start;
      const bool predict = k >= 2 && d_prev > d_before;
      if (predict) start = state.belt.position + ((d - d_prev) / (d_prev - d_before)) * (state.belt.position - q_before);
      q_before = state.belt.position;
      d_before = d_prev;
      const FTireStaticSummary r = solve(d, 0.0, 0.0, state, out, predict ? &start : nullptr);
      if (!r.converged) return fail(where.str(), r);
    } else {
      // secant on F_z(d) from the last converged state
      const double target = *o.load_n * k / o.steps;
      const double tol = std::max(1e-5 * target, 0.01);
      double d_a = d, f_a = fz;
      double d_try = d + (target - fz) / k_est;
      bool met = false;
      for (int it = 0; it < 20 && !met; ++it) {
        FTireState trial = state;
        const FTireStaticSummary r = solve(d_try, 0.0, 0.0, trial, out);
        if (!r.converged) return fail(where.str(), r);
        const double f = out.force_c.z();
        if (std::abs(f - target) <= tol) {
          met = true;
          state = trial;
          d = d_try;
          break;
        }
        if (f != f_a && d_try != d_a) k_est = std::max((f - f_a) / (d_try - d_a), 1e3);
        d_a = d_try;
        f_a = f;
        d_try = d_try + (target - f) / k_est;
      }
      if (!met) {
        FTireStaticSummary r;
        r.message = "the load " + std::to_string(target) + " N was not met in 20 secant iterations";
        return fail(where.str(), r);
      }
    }
    if (d > d_prev) k_est = std::max((out.force_c.z() - f_prev) / (d - d_prev), 1e3);
    fz = out.force_c.z();
    FTireStaticStep s = step_result(out, q0);
    s.deflection_m = d;
    s.newton_iterations = total_iterations;
    summary.steps.push_back(s);
    if (on_step) on_step(s);
  }

  // tangential stage
  if (tangential) {
    const double travel = o.travel > 0.0 ? o.travel
                          : o.load_case == StaticCase::kTorsion ? 3.0 * kPi / 180.0 : 0.010;
    for (int k = 1; k <= o.tangential_steps; ++k) {
      const double amount = travel * k / o.tangential_steps;
      const bool torsion = o.load_case == StaticCase::kTorsion;
      FTireOutput out;
      total_iterations = 0;
      const FTireStaticSummary r =
          solve(d, torsion ? 0.0 : amount, torsion ? amount : 0.0, state, out);
      if (!r.converged)
        return fail("tangential step " + std::to_string(k) + "/" +
                        std::to_string(o.tangential_steps), r);
      FTireStaticStep s = step_result(out, q0);
      s.tangential = true;
      s.deflection_m = d;
      if (torsion) s.rotation_rad = amount;
      else s.displacement_m = amount;
      s.newton_iterations = total_iterations;
      summary.steps.push_back(s);
      if (on_step) on_step(s);
    }
  }
  summary.converged = true;
  summary.final_state = state;
  summary.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace ftire
