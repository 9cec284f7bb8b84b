// Scenario files and their runs (ftire/ftire_scenario.h).
#include "ftire/ftire_scenario.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "ftire/error.h"
#include "ftire/yaml_reader.h"

namespace ftire {

const std::vector<std::pair<std::string, std::string>>& scenario_channel_names() {
  static const std::vector<std::pair<std::string, std::string>> names = {
      {"time", "s"},        {"x", "m"},
      {"y", "m"},           {"z", "m"},
      {"fx", "N"},          {"fy", "N"},
      {"fz", "N"},          {"mx", "N m"},
      {"my", "N m"},        {"mz", "N m"},
      {"contact_area", "m^2"}, {"peak_pressure", "Pa"},
      {"footprint_length", "m"}, {"footprint_width", "m"},
      {"elements_in_contact", "-"}, {"pressure", "Pa"}};
  return names;
}

namespace {

void fail(const YamlValue& at, const std::string& expected, const std::string& found) {
  throw InputError(at.where(), at.key_path(), expected, found);
}

std::vector<double> table(YamlMap& m, const std::string& key, Dimension d, std::size_t n,
                          bool required) {
  std::optional<YamlValue> v = required ? std::optional<YamlValue>(m.required(key)) : m.optional(key);
  if (!v) return std::vector<double>(n, 0.0);
  std::vector<double> out = v->quantities(d);
  if (out.size() != n) {
    std::ostringstream f;
    f << out.size() << " values";
    fail(*v, std::to_string(n) + " values, one per rim.time", f.str());
  }
  return out;
}

}  // namespace

Scenario read_scenario_string(const std::string& text, const std::string& label,
                              const std::string& base_dir) {
  const YamlValue root = YamlValue::load_string(text, label);
  YamlMap m(root);
  Scenario s;
  if (auto r = m.optional("road")) {
    if (r->is_scalar()) {
      std::string spec = r->string();
      const std::filesystem::path p(spec);
      if ((spec.ends_with(".yaml") || spec.ends_with(".yml")) && p.is_relative())
        spec = (std::filesystem::path(base_dir) / p).string();
      s.road = read_road_spec_or_file(spec);
    } else {
      YAML::Emitter e;
      e << r->node();
      s.road = read_road_string(e.c_str(), label + " (road)");
    }
  }
  s.duration = m.quantity("duration", Dimension::kTime, Range::positive());
  s.step = m.quantity_or("step", Dimension::kTime, 5e-4, Range::positive());
  if (s.step > 0.01) fail(m.required("step"), "a step of at most 10 ms", std::to_string(s.step) + " s");
  if (auto st = m.optional("start")) s.start_static = st->choice({"static", "free"}) == "static";
  if (auto pr = m.optional("pressure")) {
    if (pr->is_map()) {
      YamlMap pm(*pr);
      s.pressure_time = pm.required("time").quantities(Dimension::kTime, Range::non_negative());
      const YamlValue pv = pm.required("value");
      s.pressure = pv.quantities(Dimension::kPressure, Range::positive());
      if (s.pressure.size() != s.pressure_time.size() || s.pressure.empty())
        fail(pv, "as many pressures as times (at least one)", std::to_string(s.pressure.size()));
      for (std::size_t i = 1; i < s.pressure_time.size(); ++i)
        if (!(s.pressure_time[i] > s.pressure_time[i - 1]))
          fail(pm.value(), "strictly increasing pressure times", "a time not above the one before");
      pm.finish();
    } else {
      s.pressure_time = {0.0};
      s.pressure = {pr->quantity(Dimension::kPressure, Range::positive())};
    }
  }
  const YamlValue rim_v = m.required("rim");
  YamlMap rim(rim_v);
  const YamlValue tv = rim.required("time");
  s.time = tv.quantities(Dimension::kTime, Range::non_negative());
  if (s.time.size() < 2) fail(tv, "at least two times", std::to_string(s.time.size()));
  for (std::size_t i = 1; i < s.time.size(); ++i)
    if (!(s.time[i] > s.time[i - 1])) fail(tv, "strictly increasing times", "a time not above the one before");
  if (s.time.front() > 0.0 || s.time.back() < s.duration)
    fail(tv, "times covering [0, duration]", std::to_string(s.time.front()) + " .. " + std::to_string(s.time.back()) + " s");
  const std::size_t n = s.time.size();
  s.x = table(rim, "x", Dimension::kLength, n, true);
  s.y = table(rim, "y", Dimension::kLength, n, false);
  s.z = table(rim, "z", Dimension::kLength, n, true);
  s.camber = table(rim, "camber", Dimension::kAngle, n, false);
  s.yaw = table(rim, "yaw", Dimension::kAngle, n, false);
  s.spin_rate = table(rim, "spin_rate", Dimension::kAngularSpeed, n, true);
  rim.finish();
  if (auto out = m.optional("outputs")) {
    std::vector<std::string> allowed;
    for (const auto& [name, unit] : scenario_channel_names()) allowed.push_back(name);
    for (const YamlValue& item : out->items()) s.outputs.push_back(item.choice(allowed));
  } else {
    s.outputs = {"x", "z", "fx", "fy", "fz", "mx", "my", "mz", "elements_in_contact"};
  }
  m.finish();
  return s;
}

Scenario read_scenario_file(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw InputError(SourceLocation{path, 0, 0}, "", "a readable scenario file", "cannot open it");
  std::stringstream text;
  text << in.rdbuf();
  return read_scenario_string(text.str(), path, std::filesystem::path(path).parent_path().string());
}

ScenarioResult run_scenario(const FTireModel& model, const Scenario& s, double nominal_pressure,
                            const FTireSimulationOptions& options) {
  ScenarioResult res;
  const std::unique_ptr<Road> road = make_road(s.road);
  const MonotoneCubicTable tx(s.time, s.x), ty(s.time, s.y), tz(s.time, s.z),
      tcam(s.time, s.camber), tyaw(s.time, s.yaw), tspin(s.time, s.spin_rate);
  // spin angle: the integral of the spin rate (trapezoidal on a fine grid, then interpolated)
  std::vector<double> grid_t, grid_phi;
  {
    const int per = 200;
    double phi = 0.0;
    for (std::size_t i = 0; i + 1 < s.time.size(); ++i)
      for (int k = 0; k < per; ++k) {
        const double a = s.time[i] + (s.time[i + 1] - s.time[i]) * k / per;
        const double b = s.time[i] + (s.time[i + 1] - s.time[i]) * (k + 1) / per;
        if (grid_t.empty()) {
          grid_t.push_back(a);
          grid_phi.push_back(0.0);
        }
        phi += 0.5 * (b - a) * (tspin.value(a) + tspin.value(b));
        grid_t.push_back(b);
        grid_phi.push_back(phi);
      }
  }
  const auto spin_angle = [&](double t) {
    const auto it = std::upper_bound(grid_t.begin(), grid_t.end(), t);
    if (it == grid_t.begin()) return 0.0;
    if (it == grid_t.end()) return grid_phi.back();
    const std::size_t j = static_cast<std::size_t>(it - grid_t.begin());
    const double w = (t - grid_t[j - 1]) / (grid_t[j] - grid_t[j - 1]);
    return grid_phi[j - 1] + w * (grid_phi[j] - grid_phi[j - 1]);
  };
  // MonotoneCubicTable::derivative is 0 from the last knot on: take the motion's slopes just
  // inside the table there (the run ends at the last knot at the latest)
  const double t_hi = std::nextafter(s.time.back(), -INFINITY);
  const RimTrajectory trajectory = [&, t_hi](double t_in) {
    RimKinematics k;
    const double t = std::min(t_in, t_hi);
    const double yaw = tyaw.value(t), cam = tcam.value(t);
    k.pose.position = Eigen::Vector3d(tx.value(t_in), ty.value(t_in), tz.value(t_in));
    k.pose.rotation = wheel_rotation(yaw, cam, spin_angle(t_in));
    k.pose.velocity = Eigen::Vector3d(tx.derivative(t), ty.derivative(t), tz.derivative(t));
    // omega_w = yaw_dot e_z + camber_dot (R_z e_x) + spin_rate (Q e_y)
    const Eigen::Matrix3d rz = wheel_rotation(yaw, 0.0, 0.0);
    k.pose.angular_velocity = tyaw.derivative(t) * Eigen::Vector3d::UnitZ() +
                              tcam.derivative(t) * (rz * Eigen::Vector3d::UnitX()) +
                              tspin.value(t) * k.pose.rotation.col(1);
    // central difference of the analytic velocity, one-sided at the table ends (outside the table
    // the interpolant is clamped: its derivative there is not the motion's)
    const double a = std::max(s.time.front(), t - 1e-5), b = std::min(t_hi, t + 1e-5);
    k.acceleration = Eigen::Vector3d(tx.derivative(b) - tx.derivative(a),
                                     ty.derivative(b) - ty.derivative(a),
                                     tz.derivative(b) - tz.derivative(a)) / (b - a);
    k.angular_acceleration = (tspin.value(b) - tspin.value(a)) / (b - a) * k.pose.rotation.col(1);
    return k;
  };
  const auto pressure_at = [&](double t) {
    if (s.pressure.empty()) return nominal_pressure;
    if (s.pressure.size() == 1) return s.pressure.front();
    // piecewise linear (a step is two close knots)
    if (t <= s.pressure_time.front()) return s.pressure.front();
    if (t >= s.pressure_time.back()) return s.pressure.back();
    const auto it = std::upper_bound(s.pressure_time.begin(), s.pressure_time.end(), t);
    const std::size_t j = static_cast<std::size_t>(it - s.pressure_time.begin());
    const double w = (t - s.pressure_time[j - 1]) / (s.pressure_time[j] - s.pressure_time[j - 1]);
    return s.pressure[j - 1] + w * (s.pressure[j] - s.pressure[j - 1]);
  };

  FTireState state = ftire_reference_state(model);
  if (s.start_static) {
    RimPose p0 = trajectory(0.0).pose;
    FTireOutput out0;
    // load in five steps from the touch height to the first pose's height
    double lowest = 0.0;
    for (const TreadElement& e : model.tread().elements())
      lowest = std::max(lowest, -(p0.rotation * tread_kinematics(model.belt(), e, state.belt.position).position).z());
    const double z_touch = std::max(lowest, p0.position.z());
    for (int k = 1; k <= 5; ++k) {
      RimPose p = p0;
      p.position.z() = z_touch + (p0.position.z() - z_touch) * k / 5.0;
      const FTireStaticSummary st =
          solve_ftire_static(model, *road, p, pressure_at(0.0), FTireStaticOptions{}, state, out0);
      if (!st.converged) {
        res.message = "static start: " + st.message;
        return res;
      }
    }
  }
  FTireSimulation sim(model, *road, options);
  sim.initialize(state, trajectory, pressure_at(0.0));
  res.channels["time"] = {};
  for (const std::string& c : s.outputs) res.channels[c] = {};
  const auto record = [&](const FTireOutput& o, double t) {
    const RimKinematics k = trajectory(t);
    res.channels["time"].push_back(t);
    for (const std::string& c : s.outputs) {
      double v = 0.0;
      if (c == "x") v = k.pose.position.x();
      else if (c == "y") v = k.pose.position.y();
      else if (c == "z") v = k.pose.position.z();
      else if (c == "fx") v = o.force_c.x();
      else if (c == "fy") v = o.force_c.y();
      else if (c == "fz") v = o.force_c.z();
      else if (c == "mx") v = o.moment_c.x();
      else if (c == "my") v = o.moment_c.y();
      else if (c == "mz") v = o.moment_c.z();
      else if (c == "contact_area") v = o.contact_area;
      else if (c == "peak_pressure") v = o.peak_pressure;
      else if (c == "footprint_length") v = o.footprint_length;
      else if (c == "footprint_width") v = o.footprint_width;
      else if (c == "elements_in_contact") v = o.elements_in_contact;
      else if (c == "pressure") v = pressure_at(t);
      else if (c == "time") v = t;
      res.channels[c].push_back(v);
    }
  };
  record(sim.output(), 0.0);
  const auto t0 = std::chrono::steady_clock::now();
  const long n = std::max(1L, std::lround(s.duration / s.step));
  for (long k = 1; k <= n; ++k) {
    sim.set_pressure(pressure_at(k * s.step));
    const FTireStepSummary r = sim.step(s.step);
    if (!r.converged) {
      res.message = r.message;
      return res;
    }
    res.substeps += r.substeps;
    record(sim.output(), sim.state().time);
  }
  res.cpu_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.converged = true;
  return res;
}

}  // namespace ftire
