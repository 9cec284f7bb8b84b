#include "fetire/calc_cycle.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <numbers>
#include <thread>

namespace fetire {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string bar_text(double p_pa) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4g bar", p_pa / 1e5);
  return buf;
}

// runs tasks[0..n) on min(threads, n) workers; each task catches its own exceptions
void run_pool(const std::vector<std::function<void()>>& tasks, int threads) {
  std::atomic<size_t> next{0};
  auto worker = [&]() {
    for (size_t k = next++; k < tasks.size(); k = next++) tasks[k]();
  };
  const size_t n = std::min(tasks.size(), static_cast<size_t>(std::max(threads, 1)));
  if (n <= 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  pool.reserve(n);
  for (size_t t = 0; t < n; ++t) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
}

struct Point {
  double d = 0.0;
  double f = 0.0;
};

// the vertical steps of a static case as (deflection, F_z)
std::vector<Point> vertical_points(const StaticSummary& s) {
  std::vector<Point> pts;
  for (const auto& r : s.steps)
    if (!r.tangential) pts.push_back({r.deflection_m, r.force_n.z()});
  return pts;
}

// the curve the schema accepts: deflection and force positive and strictly increasing (a point
// that breaks this is left out rather than written)
ftire::ForceDeflection curve_of(const StaticSummary& s) {
  ftire::ForceDeflection c;
  for (const Point& p : vertical_points(s)) {
    if (!(p.d > 0.0) || !(p.f > 0.0)) continue;
    if (!c.deflection.empty() && (p.d <= c.deflection.back() || p.f <= c.fz.back())) continue;
    c.deflection.push_back(p.d);
    c.fz.push_back(p.f);
  }
  return c;
}

// the cleat as the data file states it (road.h and tire_data.h share the type)
ftire::Cleat schema_cleat(const ftire::CleatSpec& spec) { return spec.cleat; }

}  // namespace

ftire::CleatSpec CalcCycleOptions::default_cleat() {
  ftire::CleatSpec c;
  c.cleat.width = 0.020;
  c.cleat.height = 0.020;
  c.cleat.profile = ftire::CleatProfile::kRect;
  return c;
}

std::string CalcCycleOptions::Validate() const {
  if (!(nominal_pressure_pa > 0.0) || !std::isfinite(nominal_pressure_pa))
    return "nominal_pressure_pa: expected a gauge pressure > 0";
  if (!(second_pressure_pa > 0.0) || !std::isfinite(second_pressure_pa))
    return "second_pressure_pa: expected a gauge pressure > 0";
  if (std::abs(second_pressure_pa - nominal_pressure_pa) < 1e-6 * nominal_pressure_pa)
    return "second_pressure_pa: expected a pressure different from the nominal";
  if (!(load_factor >= 1.0 && load_factor <= 3.0)) return "load_factor: expected a value in [1, 3]";
  if (vertical_steps < 5) return "vertical_steps: expected >= 5 (one curve point per step)";
  if (auto issue = ftire::check_cleat_spec(cleat))
    return "cleat." + issue->field + ": expected " + issue->expected + ", found " + issue->found;
  if (!(std::abs(camber_rad) > 0.0 && std::abs(camber_rad) <= 30.0 * kDeg))
    return "camber_rad: expected 0 < |camber| <= 30 deg";
  if (!(tangential_travel_m > 0.0)) return "tangential_travel_m: expected > 0";
  if (!(torsion_turn_rad > 0.0)) return "torsion_turn_rad: expected > 0";
  if (tangential_steps < 1) return "tangential_steps: expected >= 1";
  if (modes < 1) return "modes: expected >= 1";
  if (threads < 1) return "threads: expected >= 1";
  return {};
}

const CalcCaseResult* CalcCycleSummary::find(const std::string& name, double pressure_pa) const {
  for (const auto& c : cases)
    if (c.name == name && c.pressure_pa == pressure_pa) return &c;
  return nullptr;
}

std::string CalcCycleSummary::BriefReport() const {
  int ok = 0;
  for (const auto& c : cases) ok += c.converged ? 1 : 0;
  char buf[160];
  std::snprintf(buf, sizeof buf, "calc cycle %s: %d of %zu cases converged, %d DOF, %d threads, %.1f s",
                to_string(termination), ok, cases.size(), dof, threads, wall_time_s);
  return std::string(buf) + (message.empty() ? "" : ": " + message);
}

CalcCycleSummary run_calc_cycle(const TireDesign& design, const FeModel& model, const CalcCycleOptions& options,
                                const CalcProgress& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  CalcCycleSummary sum;
  sum.dof = model.dof();
  sum.n_circ = model.mesh().n_circ;
  sum.n_mer = model.mesh().n_mer;
  sum.mass_kg = model.mesh().total_mass_kg;
  sum.threads = options.threads;
  if (std::string e = options.Validate(); !e.empty()) {
    sum.invalid_input = true;
    sum.message = "calc options: " + e;
    return sum;
  }
  const int max_modes = std::min((model.dof() - 1) / 2, model.dof() - 20);
  if (options.modes > max_modes) {
    sum.invalid_input = true;
    sum.message = "calc options: modes: expected at most " + std::to_string(std::max(max_modes, 0)) +
                  " for a model of " + std::to_string(model.dof()) + " DOF";
    return sum;
  }
  const double f_nom = design.operating.load_n;
  const std::vector<double> pressures{options.nominal_pressure_pa, options.second_pressure_pa};

  // 1. inflate at both pressures (the states are then shared read-only by the cases)
  std::vector<InflatedState> states(pressures.size());
  sum.inflations.resize(pressures.size());
  {
    std::vector<std::function<void()>> tasks;
    for (size_t k = 0; k < pressures.size(); ++k)
      tasks.push_back([&, k]() {
        const auto t = std::chrono::steady_clock::now();
        CalcInflation& inf = sum.inflations[k];
        inf.pressure_pa = pressures[k];
        InflationOptions io;
        io.pressure_pa = pressures[k];
        try {
          inf.summary = inflate(model, io, states[k]);
        } catch (const std::exception& e) {
          inf.summary.termination = Termination::kFailure;
          inf.summary.message = e.what();
        }
        inf.wall_time_s = seconds_since(t);
      });
    run_pool(tasks, options.threads);
  }

  // 2. the cases, per pressure in a fixed order
  for (size_t k = 0; k < pressures.size(); ++k) {
    const double p = pressures[k];
    CalcCaseResult modal;
    modal.name = "modal";
    modal.pressure_pa = p;
    modal.modal = true;
    sum.cases.push_back(modal);
    auto add_static = [&](StaticCase c, double load_n, bool required) {
      CalcCaseResult r;
      r.name = to_string(c);
      r.pressure_pa = p;
      r.required = required;
      StaticOptions& so = r.static_options;
      so.load_case = c;
      so.load_n = load_n;
      so.steps = options.vertical_steps;
      so.inflation.pressure_pa = p;
      if (is_camber_case(c)) so.camber_rad = options.camber_rad;
      if (is_cleat_case(c)) so.cleat = options.cleat;
      if (is_tangential_case(c)) {
        so.travel = c == StaticCase::kTorsion ? options.torsion_turn_rad : options.tangential_travel_m;
        so.tangential_steps = options.tangential_steps;
      }
      sum.cases.push_back(r);
    };
    add_static(StaticCase::kFlat, options.load_factor * f_nom, true);
    add_static(StaticCase::kCleatTransversal, f_nom, true);
    add_static(StaticCase::kCleatLongitudinal, f_nom, true);
    add_static(StaticCase::kCamberFlat, options.load_factor * f_nom, true);
    add_static(StaticCase::kCamberCleat, f_nom, false);
    add_static(StaticCase::kLateral, f_nom, true);
    add_static(StaticCase::kLongitudinal, f_nom, true);
    add_static(StaticCase::kTorsion, f_nom, true);
  }

  std::mutex progress_mutex;
  int done = 0;
  const int total = static_cast<int>(sum.cases.size());
  auto pressure_index = [&](const CalcCaseResult& r) {
    return static_cast<size_t>(std::find(pressures.begin(), pressures.end(), r.pressure_pa) - pressures.begin());
  };
  auto report = [&](const CalcCaseResult& r) {
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (progress) progress(r, done, total);
  };
  auto not_inflated = [&](CalcCaseResult& r) {
    const size_t k = pressure_index(r);
    if (sum.inflations[k].summary.converged()) return false;
    r.message = r.name + " at " + bar_text(r.pressure_pa) + ": not run, the inflation failed: " +
                sum.inflations[k].summary.message;
    return true;
  };
  auto take_static = [&](CalcCaseResult& r) {
    r.converged = r.static_summary.converged();
    r.invalid_input = r.static_summary.invalid_input;
    if (!r.converged) r.message = "at " + bar_text(r.pressure_pa) + ": " + r.static_summary.message;
  };
  std::vector<std::function<void()>> tasks;
  // lateral, longitudinal and torsion at one pressure load the tire alike (flat road, high
  // friction, the nominal load): one task runs that vertical stage once and branches from it
  // (static_load_cases_from_one_loading). These tasks are the longest, so they go first.
  std::vector<bool> grouped(sum.cases.size(), false);
  for (size_t k = 0; k < pressures.size(); ++k) {
    std::vector<size_t> members;
    for (size_t i = 0; i < sum.cases.size(); ++i)
      if (!sum.cases[i].modal && sum.cases[i].pressure_pa == pressures[k] &&
          is_tangential_case(sum.cases[i].static_options.load_case))
        members.push_back(i);
    if (members.empty()) continue;
    for (size_t i : members) grouped[i] = true;
    tasks.push_back([&, members]() {
      const auto t = std::chrono::steady_clock::now();
      CalcCaseResult& first = sum.cases[members.front()];
      if (not_inflated(first)) {
        for (size_t i : members) not_inflated(sum.cases[i]);
      } else {
        std::vector<TangentialBranch> branches;
        for (size_t i : members) {
          const StaticOptions& so = sum.cases[i].static_options;
          branches.push_back({so.load_case, so.travel, so.tangential_steps});
        }
        try {
          const std::vector<StaticSummary> out = static_load_cases_from_one_loading(
              design, model, states[pressure_index(first)], first.static_options, branches);
          for (size_t j = 0; j < members.size(); ++j) {
            CalcCaseResult& r = sum.cases[members[j]];
            r.ran = true;
            r.static_summary = out[j];
            take_static(r);
          }
        } catch (const std::exception& e) {
          for (size_t i : members) {
            CalcCaseResult& r = sum.cases[i];
            r.ran = true;
            r.converged = false;
            r.message = r.name + " at " + bar_text(r.pressure_pa) + ": " + e.what();
          }
        }
      }
      // each case's time: the shared vertical stage and its own tangential stage
      for (size_t i : members) {
        CalcCaseResult& r = sum.cases[i];
        r.wall_time_s = r.ran ? r.static_summary.solve_time_s : seconds_since(t);
        report(r);
      }
    });
  }
  for (size_t i = 0; i < sum.cases.size(); ++i) {
    if (grouped[i]) continue;
    tasks.push_back([&, i]() {
      CalcCaseResult& r = sum.cases[i];
      const auto t = std::chrono::steady_clock::now();
      if (!not_inflated(r)) {
        r.ran = true;
        try {
          if (r.modal) {
            ModalAnalysisOptions ma;
            ma.modes = options.modes;
            r.modal_result = modal_analysis(model, states[pressure_index(r)], ma);
            for (auto& m : r.modal_result.modes) m.shape.resize(0);  // the file needs none
            r.converged = r.modal_result.converged();
            if (!r.converged)
              r.message = "modal at " + bar_text(r.pressure_pa) + ": " + r.modal_result.message;
          } else {
            r.static_summary = static_load_case(design, model, states[pressure_index(r)], r.static_options);
            take_static(r);
          }
        } catch (const std::exception& e) {
          r.converged = false;
          r.message = r.name + " at " + bar_text(r.pressure_pa) + ": " + e.what();
        }
      }
      r.wall_time_s = seconds_since(t);
      report(r);
    });
  }
  run_pool(tasks, options.threads);

  // 3. the verdict: the first failure in case order (bad input before numerics)
  sum.termination = Termination::kConverged;
  for (size_t k = 0; k < pressures.size(); ++k)
    if (!sum.inflations[k].summary.converged()) {
      sum.termination = Termination::kNoConvergence;
      sum.message = "inflation to " + bar_text(pressures[k]) + ": " + sum.inflations[k].summary.message;
      break;
    }
  if (sum.converged()) {
    for (const auto& c : sum.cases)
      if (c.required && c.invalid_input) {
        sum.termination = Termination::kFailure;
        sum.invalid_input = true;
        sum.message = c.message;
        break;
      }
  }
  if (sum.converged()) {
    for (const auto& c : sum.cases)
      if (c.required && !c.converged) {
        sum.termination = Termination::kNoConvergence;
        sum.message = c.message;
        break;
      }
  }
  sum.wall_time_s = seconds_since(t0);
  return sum;
}

CalcFigures calc_figures(const TireDesign& design, const CalcCycleSummary& summary, double pressure_pa) {
  CalcFigures f;
  f.pressure_pa = pressure_pa;
  const double f_nom = design.operating.load_n;
  if (const CalcCaseResult* flat = summary.find("flat", pressure_pa); flat && flat->converged) {
    // the segment of the (0, 0) + steps polyline that holds F_nom: linear interpolation for the
    // deflection, its slope for the stiffness
    std::vector<Point> pts{{0.0, 0.0}};
    for (const Point& p : vertical_points(flat->static_summary)) pts.push_back(p);
    for (size_t i = 1; i < pts.size(); ++i)
      if (pts[i].f >= f_nom && pts[i].d > pts[i - 1].d) {
        const double k = (pts[i].f - pts[i - 1].f) / (pts[i].d - pts[i - 1].d);
        f.vertical_stiffness_n_m = k;
        f.nominal_deflection_m = pts[i - 1].d + (f_nom - pts[i - 1].f) / k;
        break;
      }
  }
  auto tangential = [&](const char* name, auto&& value, double& out) {
    const CalcCaseResult* c = summary.find(name, pressure_pa);
    if (!c || !c->converged) return;
    const StaticStepResult* last_vertical = nullptr;
    const StaticStepResult* last = nullptr;
    for (const auto& r : c->static_summary.steps) (r.tangential ? last : last_vertical) = &r;
    if (!last || !last_vertical) return;
    const double travel = c->static_options.travel;
    out = (value(*last) - value(*last_vertical)) / travel;
  };
  tangential("lateral", [](const StaticStepResult& r) { return r.force_n.y(); }, f.lateral_stiffness_n_m);
  tangential("longitudinal", [](const StaticStepResult& r) { return r.force_n.x(); }, f.longitudinal_stiffness_n_m);
  tangential("torsion", [](const StaticStepResult& r) { return r.moment_nm.z(); }, f.torsional_stiffness_nm_rad);
  if (const CalcCaseResult* c = summary.find("lateral", pressure_pa); c && c->converged)
    for (const auto& r : c->static_summary.steps)
      if (!r.tangential) {
        f.footprint_length_m = r.footprint_length_m;
        f.footprint_width_m = r.footprint_width_m;
      }
  return f;
}

ftire::TireData calc_tire_data(const TireDesign& design, const CalcCycleSummary& summary,
                               const CalcProvenance& provenance, const CalcAssumptions& assumed) {
  ftire::TireData t;
  std::vector<std::string> assumed_paths;
  std::string notes;

  t.identification.size = design.size_text;
  t.identification.name = (design.description.empty() ? design.size_text : design.description) +
                          " (computed by fetire-calc run)";

  // geometry, rim and tread from the design
  ftire::Geometry& g = t.geometry;
  g.overall_diameter = design.overall_diameter_m();
  g.section_width = design.section_width_m();
  g.rim_diameter = design.rim.bead_seat_diameter_m;
  g.rim_width = design.rim.width_m;
  g.tread_width = design.tread.width_m;
  const TreadDepthProfile& dp = design.tread.depth;
  if (dp.y_m.size() <= 1) {
    g.tread_depth = dp.depth_m.empty() ? 0.0 : dp.depth_m.front();
  } else {
    // the design gives |y| >= 0; the file wants y across the whole tread, strictly increasing
    ftire::TreadDepthProfile prof;
    for (size_t i = dp.y_m.size(); i-- > 0;)
      if (dp.y_m[i] > 0.0) {
        prof.y.push_back(-dp.y_m[i]);
        prof.depth.push_back(dp.depth_m[i]);
      }
    for (size_t i = 0; i < dp.y_m.size(); ++i) {
      prof.y.push_back(dp.y_m[i]);
      prof.depth.push_back(dp.depth_m[i]);
    }
    g.tread_depth = prof;
  }
  g.cap_base_height = design.tread.cap_base_height_m;
  // belt contour across the tread: the radial drop of the carcass line below its zenith
  // (uninflated design line; the belt follows it), at 9 points over the tread width
  {
    const CrossSection& cs = design.cross_section;
    const double r_zenith = cs.position(cs.length_m()).x();
    const double half = 0.5 * g.tread_width;
    // r at lateral position y: march from the zenith (y = 0) towards the bead until the line
    // reaches y (it does before the maximum width, well outside the tread), interpolate
    const auto r_at = [&](double y) {
      const int n = 4000;
      Eigen::Vector2d prev = cs.position(cs.length_m());
      for (int i = 1; i <= n; ++i) {
        const Eigen::Vector2d p = cs.position(cs.length_m() * (1.0 - double(i) / n));
        if (p.y() >= y) {
          const double t = p.y() > prev.y() ? (y - prev.y()) / (p.y() - prev.y()) : 1.0;
          return prev.x() + t * (p.x() - prev.x());
        }
        prev = p;
      }
      return prev.x();
    };
    ftire::BeltProfile bp;
    for (int k = -4; k <= 4; ++k) {
      const double y = half * k / 4.0;
      bp.y.push_back(y);
      bp.drop.push_back(std::max(0.0, r_zenith - r_at(std::abs(y))));
    }
    g.belt_profile = bp;
  }
  t.mass.total = summary.mass_kg;
  t.mass.belt_fraction = assumed.belt_fraction;
  assumed_paths.push_back("mass.belt_fraction");
  t.tread.rubber_modulus = design.tread.rubber_modulus_pa;
  t.tread.net_to_gross = design.tread.net_to_gross;
  t.tread.rubber_loss_factor = design.tread.loss_factor;

  // friction: not computed
  t.friction.adhesion = assumed.adhesion;
  t.friction.sliding.sliding_speed = assumed.sliding_speed;
  t.friction.sliding.mu = assumed.sliding_mu;
  assumed_paths.push_back("friction.adhesion");
  assumed_paths.push_back("friction.sliding");

  t.operating.nominal_pressure = design.operating.pressure_pa;
  t.operating.nominal_load = design.operating.load_n;

  // modal and static data per pressure, nominal first
  for (size_t k = 0; k < summary.inflations.size(); ++k) {
    const double p = summary.inflations[k].pressure_pa;
    if (const CalcCaseResult* m = summary.find("modal", p); m && m->converged) {
      ftire::ModalDataSet set;
      set.pressure = p;
      for (const auto& mode : m->modal_result.modes)
        if (!mode.name.empty() && ftire::is_valid_mode_name(mode.name))
          set.modes.push_back({mode.name, mode.frequency_hz, mode.damping_ratio});
      if (!set.modes.empty()) t.modal.push_back(set);
    }
    ftire::StaticDataSet s;
    s.pressure = p;
    auto curve = [&](const char* name) -> std::optional<ftire::ForceDeflection> {
      const CalcCaseResult* c = summary.find(name, p);
      if (!c || !c->converged) return std::nullopt;
      ftire::ForceDeflection fd = curve_of(c->static_summary);
      if (fd.deflection.empty()) return std::nullopt;
      return fd;
    };
    s.flat = curve("flat");
    if (auto c = curve("cleat-transversal")) s.cleat_transversal = ftire::CleatCase{schema_cleat(summary.find("cleat-transversal", p)->static_options.cleat.value()), *c};
    if (auto c = curve("cleat-longitudinal")) s.cleat_longitudinal = ftire::CleatCase{schema_cleat(summary.find("cleat-longitudinal", p)->static_options.cleat.value()), *c};
    if (auto c = curve("camber-flat")) s.camber_flat = ftire::CamberFlatCase{summary.find("camber-flat", p)->static_options.camber_rad, *c};
    if (auto c = curve("camber-cleat")) {
      const StaticOptions& so = summary.find("camber-cleat", p)->static_options;
      s.camber_cleat = ftire::CamberCleatCase{so.camber_rad, schema_cleat(so.cleat.value()), *c};
    } else {
      notes += " camber_cleat at " + bar_text(p) + " left out: the case did not converge.";
    }
    const CalcFigures f = calc_figures(design, summary, p);
    if (f.lateral_stiffness_n_m > 0.0) s.lateral_stiffness = f.lateral_stiffness_n_m;
    if (f.longitudinal_stiffness_n_m > 0.0) s.longitudinal_stiffness = f.longitudinal_stiffness_n_m;
    if (f.torsional_stiffness_nm_rad > 0.0) s.torsional_stiffness = f.torsional_stiffness_nm_rad;
    if (f.footprint_length_m > 0.0 && f.footprint_width_m > 0.0)
      s.footprint = ftire::Footprint{f.footprint_length_m, std::min(f.footprint_width_m, g.section_width)};
    // rolling: not computed; the static flat curve scaled by a documented factor per speed
    if (s.flat) {
      for (size_t j = 0; j < assumed.rolling_speed.size(); ++j) {
        ftire::RollingCase rc;
        rc.speed = assumed.rolling_speed[j];
        rc.curve = *s.flat;
        for (double& fz : rc.curve.fz) fz *= assumed.rolling_factor[j];
        s.rolling.push_back(rc);
      }
      assumed_paths.push_back("static[" + std::to_string(t.static_data.size()) + "].rolling");
    }
    t.static_data.push_back(s);
  }

  // FTire's contact lines across the tread (y_k = -w/2 + (k + 1/2) w / n) must meet the
  // longitudinal cleat on its top, away from its edges, where the road's tangent plane is the
  // edge's slope: with 10 lines on a 185 mm tread the two central ones sat 0.75 mm inside a
  // 20 mm cleat's edges and FTire's cleat force came out 53-65 % low. An even count with the
  // spacing at most half the cleat width puts the central pair within a quarter width of the
  // centre line; never fewer than the default
  for (const auto& inflation : summary.inflations) {
    const CalcCaseResult* c = summary.find("cleat-longitudinal", inflation.pressure_pa);
    if (!c || !c->static_options.cleat) continue;
    const double w_cleat = c->static_options.cleat->cleat.width;
    if (!(w_cleat > 0.0)) continue;
    int lines = static_cast<int>(std::ceil(2.0 * design.tread.width_m / w_cleat - 1e-9));
    lines += lines % 2;
    t.discretization.contact_lines =
        std::min(std::max(lines, t.discretization.contact_lines), 100);  // the schema allows 1..100
  }

  // rolling circumference: 2 pi r_e with the effective rolling radius of a radial tire
  // r_e = R_free - d_nom / 3 (R_free: inflated free radius, d_nom: deflection at F_nom),
  // within the schema's (pi rim diameter, pi overall diameter]
  double r_free = 0.0;
  if (const CalcCaseResult* flat = summary.find("flat", design.operating.pressure_pa); flat && flat->converged)
    r_free = flat->static_summary.free_radius_m;
  const CalcFigures nominal = calc_figures(design, summary, design.operating.pressure_pa);
  const double r_e = r_free > 0.0 ? r_free - nominal.nominal_deflection_m / 3.0 : 0.5 * g.overall_diameter;
  g.rolling_circumference = std::min(2.0 * std::numbers::pi * r_e, std::numbers::pi * g.overall_diameter);
  assumed_paths.insert(assumed_paths.begin(), "geometry.rolling_circumference");

  ftire::Provenance& pv = t.provenance;
  pv.tool = "fetire-calc run";
  pv.version = provenance.tool_version;
  pv.date = provenance.date;
  pv.inputs.push_back({provenance.design_path, provenance.design_sha256});
  pv.inputs.push_back({provenance.template_path, provenance.template_sha256});
  pv.assumed = assumed_paths;
  std::string text = "Computed by the FTire/calc cycle from the FE tire (FETire) of the design: mesh " +
                     std::to_string(summary.n_circ) + " x " + std::to_string(summary.n_mer) + ", " +
                     std::to_string(summary.dof) + " DOF, at " + bar_text(summary.inflations.at(0).pressure_pa) +
                     " and " + bar_text(summary.inflations.at(1).pressure_pa) +
                     ". Computed: mass.total (FE mesh), modal (FETire/modal, named modes, modal strain energy "
                     "damping), static flat, cleat_transversal, cleat_longitudinal, camber_flat, camber_cleat "
                     "(FETire/static, load control), lateral/longitudinal/torsional stiffness (secant over the "
                     "tangential travel at the nominal load, mu = 3), footprint (node extents at the nominal load). "
                     "From the design: geometry, rim, tread, operating.";
  text += " Assumed (not computed): rolling_circumference = 2 pi (R_free - d_nom / 3); belt profile flat; "
          "belt_fraction 0.7; friction tables (mu 1.0 as the FE vertical cases); rolling curves = the static "
          "flat curve x 1.00 at 10 km/h and x 1.05 at 100 km/h.";
  text += notes;
  if (!provenance.notes.empty()) text += " " + provenance.notes;
  pv.notes = text;
  return t;
}

}  // namespace fetire
