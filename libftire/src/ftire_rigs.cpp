// Test rigs run with FTire (ftire/ftire_rigs.h).
#include "ftire/ftire_rigs.h"

#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "ftire/error.h"
#include "ftire/ftire_static.h"

namespace ftire {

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
  if (!(rolling_radius_m > 0.0)) return "rolling radius must be > 0";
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
  const double omega = v / o.rolling_radius_m;
  res.spin_rad_s = omega;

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
