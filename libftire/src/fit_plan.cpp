// Fit plans and the basic-data items they name (ftire/fit.h, docs/ftire-fit.md).
#include <algorithm>
#include <cmath>

#include "fit_internal.h"
#include "ftire/atomic_file.h"
#include "ftire/error.h"
#include "ftire/sha256.h"
#include "ftire/yaml_reader.h"

namespace ftire {

namespace {
// the plan's optimizer names
constexpr std::pair<const char*, FitOptimizer> kOptimizers[] = {
    {"ceres_lm", FitOptimizer::kCeresLevenbergMarquardt}, {"ceres_dogleg", FitOptimizer::kCeresDogleg},
    {"nlopt_bobyqa", FitOptimizer::kNloptBobyqa},          {"nlopt_sbplx", FitOptimizer::kNloptSbplx},
    {"nlopt_crs2", FitOptimizer::kNloptCrs2},              {"nlopt_direct_l", FitOptimizer::kNloptDirectL},
    {"nlopt_mlsl", FitOptimizer::kNloptMlsl}};
}  // namespace

const char* to_string(FitOptimizer o) {
  for (const auto& [name, opt] : kOptimizers)
    if (opt == o) return name;
  return "?";
}

namespace fit_detail {

std::vector<BasicDataItem> basic_data_items(TireData& d) {
  std::vector<BasicDataItem> out;
  const auto scalar = [&](std::string key, double* v, Dimension dim) {
    out.push_back({std::move(key), v, nullptr, dim});
  };
  const auto table = [&](std::string key, std::vector<double>* v, Dimension dim) {
    out.push_back({std::move(key), nullptr, v, dim});
  };
  scalar("geometry.rolling_circumference", &d.geometry.rolling_circumference, Dimension::kLength);
  scalar("geometry.overall_diameter", &d.geometry.overall_diameter, Dimension::kLength);
  scalar("geometry.tread_width", &d.geometry.tread_width, Dimension::kLength);
  scalar("geometry.cap_base_height", &d.geometry.cap_base_height, Dimension::kLength);
  if (auto* depth = std::get_if<double>(&d.geometry.tread_depth))
    scalar("geometry.tread_depth", depth, Dimension::kLength);
  scalar("mass.total", &d.mass.total, Dimension::kMass);
  scalar("mass.belt_fraction", &d.mass.belt_fraction, Dimension::kDimensionless);
  scalar("tread.rubber_modulus", &d.tread.rubber_modulus, Dimension::kPressure);
  scalar("tread.net_to_gross", &d.tread.net_to_gross, Dimension::kDimensionless);
  scalar("tread.rubber_loss_factor", &d.tread.rubber_loss_factor, Dimension::kDimensionless);
  scalar("tread.compression_progression", &d.tread.compression_progression,
         Dimension::kDimensionless);
  if (auto* mu = std::get_if<double>(&d.friction.adhesion))
    scalar("friction.adhesion", mu, Dimension::kDimensionless);
  else
    table("friction.adhesion.mu", &std::get<AdhesionTable>(d.friction.adhesion).mu, Dimension::kDimensionless);
  table("friction.sliding.mu", &d.friction.sliding.mu, Dimension::kDimensionless);
  for (std::size_t i = 0; i < d.modal.size(); ++i) {
    const std::string p = "modal[" + std::to_string(i) + "].modes.";
    for (Mode& m : d.modal[i].modes) {
      scalar(p + m.name + ".frequency", &m.frequency, Dimension::kFrequency);
      scalar(p + m.name + ".damping_ratio", &m.damping_ratio, Dimension::kDimensionless);
    }
  }
  for (std::size_t i = 0; i < d.static_data.size(); ++i) {
    StaticDataSet& s = d.static_data[i];
    const std::string p = "static[" + std::to_string(i) + "].";
    if (s.flat) table(p + "flat.fz", &s.flat->fz, Dimension::kForce);
    if (s.cleat_transversal) table(p + "cleat_transversal.fz", &s.cleat_transversal->curve.fz, Dimension::kForce);
    if (s.cleat_longitudinal) table(p + "cleat_longitudinal.fz", &s.cleat_longitudinal->curve.fz, Dimension::kForce);
    if (s.camber_flat) table(p + "camber_flat.fz", &s.camber_flat->curve.fz, Dimension::kForce);
    if (s.camber_cleat) table(p + "camber_cleat.fz", &s.camber_cleat->curve.fz, Dimension::kForce);
    for (std::size_t j = 0; j < s.rolling.size(); ++j)
      table(p + "rolling[" + std::to_string(j) + "].fz", &s.rolling[j].curve.fz, Dimension::kForce);
    if (s.lateral_stiffness) scalar(p + "lateral_stiffness", &*s.lateral_stiffness, Dimension::kStiffness);
    if (s.longitudinal_stiffness)
      scalar(p + "longitudinal_stiffness", &*s.longitudinal_stiffness, Dimension::kStiffness);
    if (s.torsional_stiffness)
      scalar(p + "torsional_stiffness", &*s.torsional_stiffness, Dimension::kRotationalStiffness);
  }
  return out;
}

const BasicDataItem* find_item(const std::vector<BasicDataItem>& items, const std::string& key) {
  for (const BasicDataItem& it : items)
    if (it.key == key) return &it;
  return nullptr;
}

void set_parameter(TireData& d, const FitParameter& p, double value, const std::vector<double>* base_table) {
  std::vector<BasicDataItem> items = basic_data_items(d);
  const BasicDataItem* it = find_item(items, p.key);
  if (!it) throw InputError("fit: no basic-data item " + p.key);
  if (it->scalar) {
    *it->scalar = value;
  } else {
    for (std::size_t k = 0; k < it->table->size(); ++k) (*it->table)[k] = (*base_table)[k] * value;
  }
}

std::string nearest_keys(const std::vector<BasicDataItem>& items, const std::string& key) {
  std::vector<std::pair<int, std::string>> ranked;
  for (const BasicDataItem& it : items) ranked.push_back({edit_distance(key, it.key), it.key});
  std::sort(ranked.begin(), ranked.end());
  std::string s;
  for (std::size_t i = 0; i < std::min<std::size_t>(3, ranked.size()); ++i) s += (i ? ", " : "") + ranked[i].second;
  return s;
}

}  // namespace fit_detail

namespace {

FitOptimizer parse_optimizer(const YamlValue& v) {
  std::vector<std::string> names;
  for (const auto& [name, opt] : kOptimizers) names.push_back(name);
  const std::string s = v.choice(names);
  for (const auto& [name, opt] : kOptimizers)
    if (s == name) return opt;
  return FitOptimizer::kCeresLevenbergMarquardt;
}

// channels: {fx: 1, fz: {weight: 2}} or [fx, fz]
std::vector<FitChannel> parse_channels(const YamlValue& v) {
  std::vector<FitChannel> out;
  const auto add = [&](const YamlValue& name_node, const std::string& name, double w) {
    const auto q = parse_load(name);
    if (!q)
      throw InputError(name_node.where(), name_node.key_path(), "a channel fx, fy, fz, mx, my or mz",
                       "'" + name + "'");
    out.push_back({*q, w});
  };
  if (v.is_sequence()) {
    for (const YamlValue& item : v.items()) add(item, item.string(), 1.0);
  } else if (v.is_map()) {
    YamlMap m(v);
    for (const std::string name : {"fx", "fy", "fz", "mx", "my", "mz"}) {
      auto c = m.optional(name);
      if (!c) continue;
      double w = 1.0;
      if (c->is_map()) {
        YamlMap cm(*c);
        w = cm.quantity_or("weight", Dimension::kDimensionless, 1.0, {0.0});
        cm.finish();
      } else {
        w = c->number({0.0});
      }
      add(*c, name, w);
    }
    m.finish();
  } else {
    throw InputError(v.where(), v.key_path(), "a list of channels or a map channel: weight", v.describe());
  }
  if (out.empty()) throw InputError(v.where(), v.key_path(), "at least one channel", "none");
  return out;
}

FitWindow parse_window(const YamlValue& v) {
  YamlMap m(v);
  FitWindow w;
  w.from_s = m.quantity("from", Dimension::kTime);
  w.to_s = m.quantity("to", Dimension::kTime);
  m.finish();
  if (!(w.to_s > w.from_s))
    throw InputError(v.where(), v.key_path() + ".to", "a time after `from`", format_number(w.to_s) + " s");
  return w;
}

// tests: {FILE: {weight: W, channels: ..., window: ...}, ...}, by file name
std::vector<FitTestSettings> parse_tests(const YamlValue& v) {
  std::vector<FitTestSettings> out;
  YamlMap tm(v);
  for (const std::string& name : tm.keys()) {
    YamlMap one(tm.required(name));
    FitTestSettings s;
    s.file = name;
    s.weight = one.quantity_or("weight", Dimension::kDimensionless, 1.0, {0.0});
    if (auto c = one.optional("channels")) s.channels = parse_channels(*c);
    if (auto w = one.optional("window")) s.window = parse_window(*w);
    one.finish();
    out.push_back(std::move(s));
  }
  tm.finish();
  return out;
}

}  // namespace

FitPlan load_fit_plan(const std::string& path, const TireData& base) {
  const std::string text = read_text_file(path);
  FitPlan plan;
  plan.path = path;
  plan.sha256 = sha256_hex(text);
  TireData copy = base;
  const std::vector<fit_detail::BasicDataItem> items = fit_detail::basic_data_items(copy);
  YamlMap root(YamlValue::load_string(text, path));
  root.required("fit_plan").number({1.0, 1.0});  // schema version 1
  if (auto sim = root.optional("simulation")) {
    YamlMap s(*sim);
    if (auto v = s.optional("belt_segments")) plan.belt_segments = static_cast<int>(v->number({20, 400}));
    if (auto v = s.optional("contact_lines")) plan.contact_lines = static_cast<int>(v->number({1, 100}));
    if (auto v = s.optional("contact_spacing")) plan.contact_spacing = v->quantity(Dimension::kLength, {1e-4, 0.05});
    plan.step_s = s.quantity_or("step", Dimension::kTime, plan.step_s, {1e-5, 5e-3});
    s.finish();
  }
  if (auto v = root.optional("nuisance")) {
    const std::string n = v->choice({"none", "offset", "offset_drift"});
    plan.nuisance = n == "none" ? FitNuisance::kNone : n == "offset" ? FitNuisance::kOffset : FitNuisance::kOffsetDrift;
  }
  plan.finite_difference_step =
      root.quantity_or("finite_difference_step", Dimension::kDimensionless, plan.finite_difference_step, {1e-3, 0.2});
  plan.preprocess_tolerance =
      root.quantity_or("preprocess_tolerance", Dimension::kDimensionless, plan.preprocess_tolerance, {1e-9, 1e-2});
  plan.preprocess_warm_tolerance = root.quantity_or("preprocess_warm_tolerance", Dimension::kDimensionless,
                                                    plan.preprocess_warm_tolerance, {0.0, 1e-2});
  plan.preprocess_floor =
      root.quantity_or("preprocess_floor", Dimension::kDimensionless, plan.preprocess_floor, {0.0, 0.1});
  if (auto v = root.optional("preprocess_start"))
    plan.preprocess_cold = v->choice({"warm", "cold"}) == "cold";
  if (auto v = root.optional("seed")) plan.seed = static_cast<unsigned long>(v->number({0.0, 4294967295.0}));
  if (auto v = root.optional("channels")) plan.channels = parse_channels(*v);
  if (auto v = root.optional("window")) plan.window = parse_window(*v);
  if (auto tests = root.optional("tests")) plan.tests = parse_tests(*tests);
  const YamlValue stages = root.required("stages");
  if (!stages.is_sequence() || stages.items().empty())
    throw InputError(stages.where(), stages.key_path(), "a list of stages", stages.describe());
  for (const YamlValue& sv : stages.items()) {
    YamlMap sm(sv);
    FitStage st;
    st.name = sm.has("name") ? sm.string("name") : "stage " + std::to_string(plan.stages.size() + 1);
    if (auto o = sm.optional("optimizer")) st.optimizer = parse_optimizer(*o);
    if (auto v = sm.optional("max_evaluations")) st.max_evaluations = static_cast<int>(v->number({1, 1e6}));
    if (auto v = sm.optional("multi_start")) st.multi_start = static_cast<int>(v->number({1, 100}));
    if (auto c = sm.optional("channels")) st.channels = parse_channels(*c);
    if (auto w = sm.optional("window")) st.window = parse_window(*w);
    if (auto t = sm.optional("tests")) st.tests = parse_tests(*t);
    const YamlValue params = sm.required("parameters");
    if (!params.is_sequence() || params.items().empty())
      throw InputError(params.where(), params.key_path(), "a list of parameters", params.describe());
    for (const YamlValue& pv : params.items()) {
      YamlMap pm(pv);
      FitParameter p;
      const YamlValue key = pm.required("key");
      p.key = key.string();
      p.line = pv.where().line;
      const fit_detail::BasicDataItem* it = fit_detail::find_item(items, p.key);
      if (!it)
        throw InputError(key.where(), key.key_path(), "a basic-data item of the tire data file (nearest: " +
                                                          fit_detail::nearest_keys(items, p.key) + ")",
                         "'" + p.key + "'");
      p.scale = it->table != nullptr;
      p.dimension = p.scale ? Dimension::kDimensionless : it->dimension;
      p.initial = p.scale ? 1.0 : *it->scalar;
      if (auto s = pm.optional(p.scale ? "start_factor" : "start")) p.initial = s->quantity(p.dimension);
      const YamlValue bounds = pm.required(p.scale ? "factor_bounds" : "bounds");
      const std::vector<double> b = bounds.quantities(p.dimension);
      if (b.size() != 2 || !(b[0] < b[1]))
        throw InputError(bounds.where(), bounds.key_path(), "[lower, upper] with lower < upper",
                         bounds.describe());
      p.lower = b[0];
      p.upper = b[1];
      const std::string scaling = pm.has("scaling") ? pm.required("scaling").choice({"log", "linear"}) : "log";
      p.log_scale = scaling == "log";
      pm.finish();
      if (!(p.initial >= p.lower && p.initial <= p.upper))
        throw InputError(bounds.where(), bounds.key_path(),
                         "bounds containing the start value " + format_number(p.initial),
                         "[" + format_number(p.lower) + ", " + format_number(p.upper) + "]");
      if (p.log_scale && !(p.lower > 0.0))
        throw InputError(bounds.where(), bounds.key_path(), "a lower bound > 0 for log scaling",
                         format_number(p.lower));
      for (const FitParameter& q : st.parameters)
        if (q.key == p.key)
          throw InputError(key.where(), key.key_path(), "each key once per stage", "'" + p.key + "' again");
      st.parameters.push_back(std::move(p));
    }
    sm.finish();
    plan.stages.push_back(std::move(st));
  }
  root.finish();
  return plan;
}

}  // namespace ftire
