// Test rigs run with FTire (ftire/ftire_rigs.h).
#include "ftire/ftire_rigs.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "ftire/error.h"
#include "ftire/ftire_static.h"

namespace ftire {

namespace {

// Straight rolling on the flat road at the axle height h, speed V along world x, the wheel
// yawed by `yaw` and spinning at Omega about its axis, from a standing state (tread anchors
// dropped: the rolling start re-anchors every element); `n` steps, means over the last `n_avg`.
struct StraightRun {
  bool converged = false;
  std::string message;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  double sliding_share = 0.0;
  std::vector<Eigen::Vector3d> forces;  // force_c of every step
};
StraightRun straight_run(const FTireModel& model, const FTireState& standing, double h, double v,
                         double yaw, double omega, double pressure,
                         const FTireSimulationOptions& sim_options, long n, long n_avg,
                         double step_s) {
  StraightRun run;
  const FlatRoad road;
  const RimTrajectory trajectory = [=](double t) {
    RimKinematics k;
    k.pose.position = Eigen::Vector3d(v * t, 0.0, h);
    k.pose.rotation = wheel_rotation(yaw, 0.0, omega * t);
    k.pose.velocity = Eigen::Vector3d(v, 0.0, 0.0);
    k.pose.angular_velocity = k.pose.rotation.col(1) * omega;  // about the yawed wheel axis
    return k;
  };
  FTireState start = standing;
  start.time = 0.0;
  start.tread = initial_tread_state(model.tread());
  FTireSimulation sim(model, road, sim_options);
  sim.initialize(start, trajectory, pressure);
  run.forces.reserve(static_cast<std::size_t>(n));
  for (long k = 1; k <= n; ++k) {
    const FTireStepSummary s = sim.step(step_s);
    if (!s.converged) {
      run.message = s.message;
      return run;
    }
    const FTireOutput& out = sim.output();
    run.forces.push_back(out.force_c);
    if (k > n - n_avg) {
      run.force += out.force_c / n_avg;
      run.moment += out.moment_c / n_avg;
      if (out.elements_in_contact > 0)
        run.sliding_share +=
            static_cast<double>(out.elements_sliding) / out.elements_in_contact / n_avg;
    }
  }
  run.converged = true;
  return run;
}

// The rolling radius of a rig: the given one, or the model's free rolling at the preloaded
// height (0 on failure, with the message set).
double rig_rolling_radius(const FTireModel& model, const FTireStaticCaseSummary& pre, double h,
                          double v, double pressure, double given,
                          const FTireSimulationOptions& simulation, double step_s,
                          double* rolling_resistance, std::string& message) {
  if (given > 0.0) return given;
  const FreeRolling fr = find_free_rolling(model, pre.final_state, h, v, pressure,
                                           model.outer_radius() - pre.steps.back().deflection_m / 3.0,
                                           simulation, 0.6, step_s);
  if (!fr.converged) {
    message = fr.message;
    return 0.0;
  }
  if (rolling_resistance) *rolling_resistance = -fr.force_c.x();
  return fr.rolling_radius_m;
}

}  // namespace

std::string CleatTestOptions::Validate() const {
  if (!(speed > 0.0 && std::isfinite(speed))) return "speed must be > 0";
  if (load_n.has_value() == axle_height_m.has_value())
    return "give exactly one of load and axle height";
  if (load_n && !(*load_n > 0.0 && std::isfinite(*load_n))) return "load must be > 0";
  if (axle_height_m && !(*axle_height_m > 0.0 && std::isfinite(*axle_height_m)))
    return "axle height must be > 0";
  if (drum_radius_m && !(*drum_radius_m > 0.0 && std::isfinite(*drum_radius_m)))
    return "drum radius must be > 0";
  if (!(pressure > 0.0)) return "pressure must be > 0";
  if (!(rolling_radius_m >= 0.0 && std::isfinite(rolling_radius_m)))
    return "rolling radius must be >= 0 (0: free rolling)";
  if (!(lead_in_m > 0.0)) return "lead-in must be > 0";
  if (!(duration_s >= 0.0 && std::isfinite(duration_s))) return "duration must be >= 0";
  if (!(step_s > 0.0 && step_s <= 0.01)) return "step must be in (0, 10 ms]";
  if (auto issue = check_cleat_spec(cleat))
    return "cleat " + issue->field + ": expected " + issue->expected + ", found " + issue->found;
  return simulation.Validate();
}

CleatTestResult run_cleat_test(const FTireModel& model, const CleatTestOptions& o) {
  if (const std::string m = o.Validate(); !m.empty()) throw InputError("cleat test: " + m);
  CleatTestResult res;
  const double v = o.speed;

  // 1. static preload, standing, on the rig's surface without the cleat
  std::unique_ptr<Road> resting;
  if (o.drum_radius_m) resting = std::make_unique<DrumRoad>(*o.drum_radius_m, 0.0);
  FTireStaticCaseOptions so;
  so.load_case = StaticCase::kFlat;
  so.pressure = o.pressure;
  so.steps = 5;
  so.road = resting.get();
  const double touch_probe = model.outer_radius();
  if (o.load_n) so.load_n = *o.load_n;
  else so.deflection_m = touch_probe - *o.axle_height_m;
  if (so.deflection_m && !(*so.deflection_m > 0.0)) {
    std::ostringstream m;
    m << "the axle height " << *o.axle_height_m << " m leaves the tire off the road (it touches "
      << "below " << touch_probe << " m)";
    throw InputError("cleat test: " + m.str());
  }
  const FTireStaticCaseSummary pre = ftire_static_load_case(model, so);
  if (!pre.converged) {
    res.message = "static preload: " + pre.message;
    return res;
  }
  res.axle_height_m = pre.touch_height_m - pre.steps.back().deflection_m;
  res.preload_n = pre.steps.back().force_n.z();
  const double r_e = rig_rolling_radius(model, pre, res.axle_height_m, v, o.pressure,
                                        o.rolling_radius_m, o.simulation, o.step_s,
                                        &res.rolling_resistance_n, res.message);
  if (!(r_e > 0.0)) return res;
  const double omega = v / r_e;
  res.spin_rad_s = omega;
  res.rolling_radius_m = r_e;

  // 2. the rolling run at the fixed axle height
  std::unique_ptr<Road> road;
  double x0 = 0.0, vx = v;
  if (o.drum_radius_m) {
    DrumCleat c;
    c.cleat = o.cleat.cleat;
    // the cleat's centre reaches the top (phi = 0) after lead_in of surface travel
    c.angle_rad = -o.lead_in_m / *o.drum_radius_m;
    road = std::make_unique<DrumRoad>(*o.drum_radius_m, v, std::vector<DrumCleat>{c});
    vx = 0.0;
  } else {
    CleatSpec c = o.cleat;
    c.x_m = 0.0;
    road = make_road(c);
    x0 = -o.lead_in_m;
  }
  const double h = res.axle_height_m;
  const RimTrajectory trajectory = [=](double t) {
    RimKinematics k;
    k.pose.position = Eigen::Vector3d(x0 + vx * t, 0.0, h);
    k.pose.rotation = wheel_rotation(0.0, 0.0, omega * t);
    k.pose.velocity = Eigen::Vector3d(vx, 0.0, 0.0);
    k.pose.angular_velocity = Eigen::Vector3d(0.0, omega, 0.0);
    return k;
  };
  // the preloaded state, moved to the start (the belt state is in the rim frame; the tread
  // anchors are world points and move with it)
  FTireState start = pre.final_state;
  start.time = 0.0;
  for (TreadElementState& e : start.tread.elements)
    if (e.in_contact) e.anchor.x() += x0;
  FTireSimulation sim(model, *road, o.simulation);
  sim.initialize(start, trajectory, o.pressure);
  const double duration = o.duration_s > 0.0 ? o.duration_s : (o.lead_in_m + 0.4) / v;
  const long n = std::max(1L, std::lround(duration / o.step_s));
  const auto record = [&](double t, const FTireOutput& out) {
    res.time_s.push_back(t);
    res.x_m.push_back(x0 + vx * t);
    res.fx_n.push_back(out.force_c.x());
    res.fy_n.push_back(out.force_c.y());
    res.fz_n.push_back(out.force_c.z());
    res.mx_nm.push_back(out.moment_c.x());
    res.my_nm.push_back(out.moment_c.y());
    res.mz_nm.push_back(out.moment_c.z());
    res.contact_elements.push_back(out.elements_in_contact);
  };
  record(0.0, sim.output());
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 1; k <= n; ++k) {
    const FTireStepSummary s = sim.step(o.step_s);
    if (!s.converged) {
      res.message = s.message;
      res.cpu_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      return res;
    }
    res.substeps += s.substeps;
    record(sim.state().time, sim.output());
  }
  res.cpu_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.simulated_time_s = sim.state().time;
  res.converged = true;
  return res;
}

}  // namespace ftire

namespace ftire {

std::string SweepOptions::Validate() const {
  if (!(speed > 0.0 && std::isfinite(speed))) return "speed must be > 0";
  if (!(load_n > 0.0 && std::isfinite(load_n))) return "load must be > 0";
  if (!(pressure > 0.0)) return "pressure must be > 0";
  if (!(rolling_radius_m >= 0.0 && std::isfinite(rolling_radius_m)))
    return "rolling radius must be >= 0 (0: free rolling)";
  if (points.empty()) return "at least one sweep point";
  for (double p : points) {
    if (!std::isfinite(p)) return "sweep points must be finite";
    if (kind == Kind::kSideForce && !(std::abs(p) < 0.5 * 3.14159265358979323846))
      return "slip angles must lie within +-90 deg";
    if (kind == Kind::kMuSlip && !(p > -1.0 && p < 10.0)) return "slip ratios must lie in (-1, 10)";
  }
  if (!(settle_m > 0.0 && average_m > 0.0)) return "settle and average lengths must be > 0";
  if (!(step_s > 0.0 && step_s <= 0.01)) return "step must be in (0, 10 ms]";
  return simulation.Validate();
}

SweepResult run_sweep(const FTireModel& model, const SweepOptions& o) {
  if (const std::string m = o.Validate(); !m.empty()) throw InputError("sweep: " + m);
  SweepResult res;
  FTireStaticCaseOptions so;
  so.load_case = StaticCase::kFlat;
  so.pressure = o.pressure;
  so.steps = 5;
  so.load_n = o.load_n;
  const FTireStaticCaseSummary pre = ftire_static_load_case(model, so);
  if (!pre.converged) {
    res.message = "static preload: " + pre.message;
    return res;
  }
  const double h = pre.touch_height_m - pre.steps.back().deflection_m;
  res.axle_height_m = h;
  const auto t0 = std::chrono::steady_clock::now();
  const double v = o.speed;
  const double r_e = rig_rolling_radius(model, pre, h, v, o.pressure, o.rolling_radius_m,
                                        o.simulation, o.step_s, nullptr, res.message);
  if (!(r_e > 0.0)) return res;
  res.rolling_radius_m = r_e;
  const double duration = (o.settle_m + o.average_m) / v;
  const long n = std::max(2L, std::lround(duration / o.step_s));
  const long n_avg = std::max(1L, std::lround(o.average_m / v / o.step_s));
  for (double slip : o.points) {
    const bool side = o.kind == SweepOptions::Kind::kSideForce;
    const double yaw = side ? slip : 0.0;
    const double omega = side ? v / r_e : (1.0 + slip) * v / r_e;
    const StraightRun run =
        straight_run(model, pre.final_state, h, v, yaw, omega, o.pressure, o.simulation, n, n_avg, o.step_s);
    if (!run.converged) {
      std::ostringstream m;
      m << "sweep point " << slip << ": " << run.message;
      res.message = m.str();
      return res;
    }
    SweepPoint pt;
    pt.slip = slip;
    pt.force_c = run.force;
    pt.moment_c = run.moment;
    pt.sliding_share = run.sliding_share;
    std::vector<double> history;  // the force of the sweep's kind per step
    for (const Eigen::Vector3d& f : run.forces) history.push_back(side ? f.y() : f.x());
    const double steady = side ? pt.force_c.y() : pt.force_c.x();
    if (std::abs(steady) > 1e-3 * o.load_n) {
      const double target = (1.0 - std::exp(-1.0)) * steady;
      for (std::size_t k = 0; k < history.size(); ++k)
        if ((steady > 0.0 && history[k] >= target) || (steady < 0.0 && history[k] <= target)) {
          // linear interpolation between the steps around the crossing
          const double prev = k > 0 ? history[k - 1] : 0.0;
          const double frac = (target - prev) / (history[k] - prev);
          pt.relaxation_length_m = v * o.step_s * (static_cast<double>(k) + frac);
          break;
        }
    }
    res.points.push_back(pt);
  }
  res.cpu_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.converged = true;
  return res;
}

FreeRolling find_free_rolling(const FTireModel& model, const FTireState& standing, double height,
                              double speed, double pressure, double r_guess,
                              const FTireSimulationOptions& simulation, double run_m,
                              double step_s) {
  FreeRolling fr;
  const long n = std::max(5L, std::lround(run_m / speed / step_s));
  struct Point {
    double w = 0.0;  // [rad/s] spin
    Eigen::Vector3d f, m;
  };
  const auto roll = [&](double omega, Point& p) {
    const StraightRun run = straight_run(model, standing, height, speed, 0.0, omega, pressure,
                                         simulation, n, std::max(1L, n / 5), step_s);
    if (!run.converged) fr.message = "free rolling run: " + run.message;
    p.w = omega;
    p.f = run.force;
    p.m = run.moment;
    if (run.converged) ++fr.runs;
    return run.converged;
  };
  // M_y is close to linear in Omega near free rolling (the longitudinal slip stiffness), but the
  // tread's stick/slip bends it: secant steps (at most 5 % of the spin each) until M_y changes
  // sign, then the Illinois variant of regula falsi on the bracket, which cannot leave it.
  Point a, b;
  if (!roll(speed / r_guess, a) || !roll(speed / (0.99 * r_guess), b)) return fr;
  const auto tol = [](const Point& p) { return 1e-3 * std::max(1.0, std::abs(p.f.z())) * 0.3; };
  double ma = a.m.y();  // M_y at a, halved by the Illinois rule
  bool bracket = (a.m.y() > 0.0) != (b.m.y() > 0.0);
  for (int it = 0; it < 8 && std::abs(b.m.y()) > tol(b) && b.m.y() != ma; ++it) {
    double w = b.w - b.m.y() * (b.w - a.w) / (b.m.y() - ma);
    if (!bracket) w = std::clamp(w, 0.95 * b.w, 1.05 * b.w);
    Point c;
    if (!roll(w, c)) return fr;
    if (bracket && (c.m.y() > 0.0) == (b.m.y() > 0.0)) {
      ma *= 0.5;  // b's side again: keep a, halve its weight
    } else {
      bracket = bracket || (c.m.y() > 0.0) != (b.m.y() > 0.0);
      a = b;
      ma = a.m.y();
    }
    b = c;
  }
  fr.converged = std::abs(b.m.y()) <= tol(b);
  if (!fr.converged) {
    std::ostringstream m;
    m << "free rolling not found: M_y = " << b.m.y() << " N m after " << fr.runs << " runs";
    fr.message = m.str();
  }
  fr.spin_rad_s = b.w;
  fr.rolling_radius_m = speed / b.w;
  fr.force_c = b.f;
  fr.moment_c = b.m;
  return fr;
}

}  // namespace ftire
