// ftire-estimate: the estimate of one family (docs/estimate.md). For each target, the influence
// values are set up (given > designation > influence formula), then every item of the base data
// is evaluated by its formula in a scope that defines `base` and the item's own names (set
// pressure, deflection, lateral position). Names resolve lazily: a variable or an estimated
// influence value is computed when a formula first needs it, so an unknown base value (no load
// index, no flat data) only matters to formulas that use it.
#include <muParser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include "ftire/estimate.h"
#include "ftire/tire_size.h"
#include "ftire/version.h"

namespace ftire {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// 4 significant digits: for warnings, where the exact value is in the report
std::string num(double x) {
  if (!std::isfinite(x)) return "unknown";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

// ---------------------------------------------------------------------------------------------
// base stiffness: curves read with Fz(0) = 0, straight lines between points, the last segment
// extended beyond the table

double deflection_at(const ForceDeflection& c, double fz) {
  double d0 = 0.0, f0 = 0.0;
  for (std::size_t i = 0; i < c.fz.size(); ++i) {
    const double d1 = c.deflection[i], f1 = c.fz[i];
    if (fz <= f1 || i + 1 == c.fz.size()) return d0 + (fz - f0) * (d1 - d0) / (f1 - f0);
    d0 = d1, f0 = f1;
  }
  return kNaN;
}

double force_at(const ForceDeflection& c, double d) {
  double d0 = 0.0, f0 = 0.0;
  for (std::size_t i = 0; i < c.deflection.size(); ++i) {
    const double d1 = c.deflection[i], f1 = c.fz[i];
    if (d <= d1 || i + 1 == c.deflection.size()) return f0 + (d - d0) * (f1 - f0) / (d1 - d0);
    d0 = d1, f0 = f1;
  }
  return kNaN;
}

// ---------------------------------------------------------------------------------------------
// evaluation

// an expression bound to one slot per name it uses; slots never move once bound
struct Compiled {
  mu::Parser parser;
  std::vector<double> slots;
};

class CompiledSet {
 public:
  Compiled& get(const Formula& f) {
    auto it = map_.find(&f);
    if (it != map_.end()) return *it->second;
    auto c = std::make_unique<Compiled>();
    c->slots.assign(f.uses.size(), 0.0);
    c->parser.SetExpr(f.expression);
    for (std::size_t i = 0; i < f.uses.size(); ++i) c->parser.DefineVar(f.uses[i], &c->slots[i]);
    return *map_.emplace(&f, std::move(c)).first->second;
  }

 private:
  std::map<const Formula*, std::unique_ptr<Compiled>> map_;
};

// names defined at one level (tire, data set, item element), and variables evaluated there
struct Scope {
  Scope* parent = nullptr;
  std::map<std::string, double> values;
  std::map<std::string, std::string> undefined;  // known names not defined here, with why
  std::map<std::string, double> memo;
};

struct TargetValue {
  double value = kNaN;
  std::string source;
  SourceLocation where;  // of a given value, for messages
  bool given = false;
  bool estimated = false;  // from an influence formula
};

class TargetEstimator {
 public:
  TargetEstimator(const TireDataFile& base, const TireSize& base_size, const BaseStiffness& stiff,
                  const FormulaSet& fs, const EstimateTarget& target, const EstimateOptions& opt)
      : base_(base.basic), base_size_(base_size), stiff_(stiff), fs_(fs), target_(target),
        opt_(opt), size_(parse_tire_size(target.size, target.where, "size")) {
    label_ = "target " + size_.format();
    setup_base_values();
    setup_target_values();
    for (const auto& entry : target_.pins) pins_unused_.insert(entry.first);
  }

  TargetEstimate run();

 private:
  // -- influence values
  void setup_base_values();
  void setup_target_values();
  double base_value(const std::string& symbol, const std::string& ctx);
  double target_value(const std::string& symbol, const std::string& ctx);
  const InfluenceParameter* builtin(const std::string& symbol) const {
    for (const InfluenceParameter& p : builtin_influence_parameters())
      if (p.symbol == symbol) return &p;
    return nullptr;
  }

  // -- formulas
  double eval(const Formula& f, Scope& s, const std::string& ctx);
  double resolve(const std::string& name, Scope& s, const std::string& ctx);
  [[noreturn]] void fail_value(const Formula& f, const std::string& ctx, double value,
                               const std::string& expected, Scope& s);

  // -- items
  double item(const std::string& formula_key, const std::string& path, int element,
              double base_value, Scope& s, int elements = 1);
  void curve(const std::string& name, const std::string& path, ForceDeflection& c, Scope& set,
             const std::map<std::string, double>& extra);
  void profile(const std::string& key, const std::string& path, std::vector<double>& y,
               std::vector<double>& values, Scope& root);

  void warnings(TargetEstimate& out);

  const TireData& base_;
  const TireSize& base_size_;
  const BaseStiffness& stiff_;
  const FormulaSet& fs_;
  const EstimateTarget& target_;
  const EstimateOptions& opt_;
  TireSize size_;
  std::string label_;

  std::map<std::string, double> base_values_;
  std::map<std::string, std::string> base_notes_;  // why a base value is unknown
  std::map<std::string, TargetValue> target_values_;
  std::set<std::string> in_progress_;
  std::set<std::string> used_;  // tire-level names some formula resolved
  Scope root_;
  CompiledSet compiled_;
  std::vector<ItemEstimate> items_;
  std::vector<std::string> assumed_;
  std::set<std::string> pins_unused_;
};

void TargetEstimator::setup_base_values() {
  const Geometry& g = base_.geometry;
  auto& b = base_values_;
  b["W"] = g.section_width;
  b["D"] = g.overall_diameter;
  b["Drim"] = g.rim_diameter;
  b["H"] = 0.5 * (g.overall_diameter - g.rim_diameter);
  b["Wrim"] = g.rim_width;
  b["m"] = base_.mass.total;
  b["p"] = base_.operating.nominal_pressure;
  b["Fn"] = base_.operating.nominal_load;
  b["Lmax"] = base_size_.has_load_index() ? base_size_.max_load_n() : kNaN;
  if (!base_size_.has_load_index())
    base_notes_["Lmax"] = "the base designation '" + base_.identification.size + "' has no load index";
  b["vmax"] = base_size_.has_speed_rating() ? base_size_.max_speed_mps() : kNaN;
  if (!base_size_.has_speed_rating())
    base_notes_["vmax"] = "the base designation '" + base_.identification.size + "' has no speed symbol";
  b["c"] = stiff_.radial_stiffness;
  if (!std::isfinite(stiff_.radial_stiffness)) base_notes_["c"] = stiff_.note;

  root_.values["sp_b"] = stiff_.pressure_share;
  root_.values["class_b"] = static_cast<int>(base_size_.category);
  root_.values["class_t"] = static_cast<int>(size_.category);
  root_.values["same_class"] = base_size_.category == size_.category ? 1.0 : 0.0;
  root_.values["xl_b"] = base_size_.extra_load ? 1.0 : 0.0;
  root_.values["xl_t"] = size_.extra_load ? 1.0 : 0.0;
  root_.values["runflat_b"] = base_size_.run_flat ? 1.0 : 0.0;
  root_.values["runflat_t"] = size_.run_flat ? 1.0 : 0.0;
}

void TargetEstimator::setup_target_values() {
  // every explicit value must name a parameter of this formula set
  for (const auto& [symbol, given] : target_.values)
    if (!fs_.find_influence(symbol))
      throw InputError(given.where, symbol,
                       "an influence parameter of the formula file " + fs_.label +
                           " (built-in ones by their family key: section_width, mass, ...)",
                       "'" + symbol + "'");
  auto given = [&](const std::string& s) -> const GivenValue* {
    auto it = target_.values.find(s);
    return it == target_.values.end() ? nullptr : &it->second;
  };
  auto set_given = [&](const std::string& s, const GivenValue& g) {
    target_values_[s] = TargetValue{g.value, "given (" + g.where.str() + ")", g.where, true, false};
  };
  auto set = [&](const std::string& s, double v, const std::string& source) {
    target_values_[s] = TargetValue{v, source, {}, false, false};
  };
  const auto& b = base_values_;
  const std::string nominal = "designation (base value times the nominal ratio)";

  // W, H, Drim: the base's value times the ratio of the designations' nominal values, so that
  // a target equal to the base reproduces it exactly; D follows (H = (D - Drim) / 2)
  if (const GivenValue* g = given("W")) set_given("W", *g);
  else set("W", b.at("W") * (size_.section_width_m() / base_size_.section_width_m()), nominal);
  const GivenValue *gD = given("D"), *gH = given("H"), *gR = given("Drim");
  if (gR) set_given("Drim", *gR);
  else set("Drim", b.at("Drim") * (size_.rim_diameter_m() / base_size_.rim_diameter_m()), nominal);
  const double drim = target_values_["Drim"].value;
  if (gD && gH) {
    set_given("D", *gD);
    set_given("H", *gH);
    if (gR) {
      if (std::abs(gD->value - gR->value - 2.0 * gH->value) > 1e-3 * gD->value)
        throw InputError(gH->where, "sidewall_height",
                         "overall_diameter = rim_diameter + 2 sidewall_height within 0.1 % (" +
                             format_number(gD->value) + " m, " + format_number(gR->value) + " m)",
                         format_number(gH->value) + " m");
    } else {
      set("Drim", gD->value - 2.0 * gH->value, "D - 2 H (given)");
    }
  } else if (gD) {
    set_given("D", *gD);
    set("H", 0.5 * (gD->value - drim), "(D - Drim) / 2");
  } else if (gH) {
    set_given("H", *gH);
    set("D", drim + 2.0 * gH->value, "Drim + 2 H");
  } else {
    const double h = b.at("H") * (size_.sidewall_height_m() / base_size_.sidewall_height_m());
    set("H", h, nominal);
    set("D", b.at("D") + (drim - b.at("Drim")) + 2.0 * (h - b.at("H")),
        "D_b + (Drim_t - Drim_b) + 2 (H_t - H_b)");
  }
  for (const char* s : {"H", "Drim"})
    if (!(target_values_[s].value > 0.0))
      throw InputError(target_.where, "size",
                       std::string("a positive ") + (s[0] == 'H' ? "section height" : "rim diameter") +
                           " for " + label_,
                       format_number(target_values_[s].value) + " m (from the given values)");

  if (const GivenValue* g = given("Lmax")) set_given("Lmax", *g);
  else if (size_.has_load_index()) set("Lmax", size_.max_load_n(), "designation (load index)");
  if (const GivenValue* g = given("vmax")) set_given("vmax", *g);
  else if (size_.has_speed_rating()) set("vmax", size_.max_speed_mps(), "designation (speed symbol)");
  if (const GivenValue* g = given("p")) set_given("p", *g);
  else if (opt_.nominal_pressure) set("p", *opt_.nominal_pressure, "--pressure");
  // everything else given, or estimated by its influence formula when a formula needs it
  for (const auto& [symbol, g] : target_.values)
    if (!target_values_.count(symbol)) set_given(symbol, g);
}

double TargetEstimator::base_value(const std::string& symbol, const std::string& ctx) {
  auto it = base_values_.find(symbol);
  if (it == base_values_.end()) {
    // an added parameter: its base formula, over base values only
    const InfluenceFormula* inf = fs_.find_influence(symbol);
    Scope s;
    s.parent = &root_;
    const double v = eval(*inf->base, s, ctx + " (influence " + symbol + "_b)");
    base_values_[symbol] = v;
    return v;
  }
  if (!std::isfinite(it->second)) {
    auto note = base_notes_.find(symbol);
    throw InputError(SourceLocation{opt_.base_path.empty() ? "<base>" : opt_.base_path, 0, 0},
                     symbol + "_b",
                     "a known base value for " + ctx,
                     "none: " + (note == base_notes_.end() ? std::string("unknown") : note->second));
  }
  return it->second;
}

double TargetEstimator::target_value(const std::string& symbol, const std::string& ctx) {
  auto it = target_values_.find(symbol);
  if (it != target_values_.end()) return it->second.value;
  const InfluenceFormula* inf = fs_.find_influence(symbol);
  if (!inf->target) {
    if (!inf->builtin) {
      // an added parameter without target formula keeps the base value
      const double v = base_value(symbol, ctx);
      target_values_[symbol] = TargetValue{v, "kept (base value)", {}, false, true};
      return v;
    }
    const InfluenceParameter* p = builtin(symbol);
    throw InputError(target_.where, symbol + "_t",
                     "a value for " + label_ + " (needed by " + ctx + "): the family file's " +
                         p->family_key + " or an influence formula '" + symbol + "'",
                     "neither (formula file " + fs_.label + ")");
  }
  if (in_progress_.count(symbol))
    throw std::logic_error("influence cycle through " + symbol + " (checked at load)");
  // erased on every way out, so that a failure reported once is reported again, not as a cycle
  struct Mark {
    std::set<std::string>& set;
    std::string name;
    ~Mark() { set.erase(name); }
  } mark{in_progress_, symbol};
  in_progress_.insert(symbol);
  const double v = eval(*inf->target, root_, ctx + " (influence " + symbol + "_t)");
  if (const InfluenceParameter* p = builtin(symbol)) {
    const bool ok = symbol == "p" ? v >= 0.0 : v > 0.0;
    if (!ok)
      throw InputError(inf->target->where, "influence." + symbol,
                       std::string("a ") + dimension_name(p->dimension) +
                           (symbol == "p" ? " >= 0" : " > 0") + " for " + label_,
                       format_number(v) + " " + si_unit(p->dimension) + " from '" +
                           inf->target->expression + "'");
  }
  target_values_[symbol] =
      TargetValue{v, "estimated: " + inf->target->expression, {}, false, true};
  return v;
}

double TargetEstimator::resolve(const std::string& name, Scope& s, const std::string& ctx) {
  for (Scope* p = &s; p; p = p->parent) {
    if (auto it = p->values.find(name); it != p->values.end()) {
      if (p == &root_) used_.insert(name);
      return it->second;
    }
    if (auto it = p->undefined.find(name); it != p->undefined.end())
      throw InputError(SourceLocation{fs_.label, 0, 0}, name,
                       "a name defined for " + ctx, "'" + name + "': " + it->second);
  }
  if (const Formula* var = fs_.find_variable(name)) {
    if (auto it = s.memo.find(name); it != s.memo.end()) return it->second;
    const double v = eval(*var, s, ctx + " via " + name);
    s.memo[name] = v;
    return v;
  }
  if (name == "ps_b" || name == "ps_t" || name == "ps_r")
    return resolve(std::string("p") + name.substr(2), s, ctx);
  if (name.size() > 2) {
    const std::string symbol = name.substr(0, name.size() - 2);
    const std::string suffix = name.substr(name.size() - 2);
    if (fs_.find_influence(symbol)) {
      used_.insert(name);
      if (suffix == "_b") return base_value(symbol, ctx);
      if (suffix == "_t") return target_value(symbol, ctx);
      if (suffix == "_r") return target_value(symbol, ctx) / base_value(symbol, ctx);
    }
  }
  throw InputError(SourceLocation{fs_.label, 0, 0}, name, "a name defined for " + ctx,
                   "'" + name + "', which only some items define (docs/estimate.md)");
}

void TargetEstimator::fail_value(const Formula& f, const std::string& ctx, double value,
                                 const std::string& expected, Scope& s) {
  // say what went in, so that the cause can be seen without a debugger
  std::string inputs;
  for (const std::string& use : f.uses) {
    double v = kNaN;
    try {
      v = resolve(use, s, ctx);
    } catch (const InputError&) {
    }
    inputs += (inputs.empty() ? "" : ", ") + use + " = " + format_number(v);
  }
  throw InputError(f.where, ctx, expected + " for " + label_,
                   format_number(value) + " from '" + f.expression + "'" +
                       (inputs.empty() ? "" : " with " + inputs));
}

double TargetEstimator::eval(const Formula& f, Scope& s, const std::string& ctx) {
  // resolve first (this may evaluate other formulas), then bind: slots are per formula
  std::vector<double> values(f.uses.size());
  for (std::size_t i = 0; i < f.uses.size(); ++i) values[i] = resolve(f.uses[i], s, ctx);
  Compiled& c = compiled_.get(f);
  std::copy(values.begin(), values.end(), c.slots.begin());
  double v = kNaN;
  try {
    v = c.parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw InputError(f.where, ctx, "an expression that evaluates for " + label_,
                     "'" + f.expression + "': " + e.GetMsg());
  }
  if (!std::isfinite(v)) fail_value(f, ctx, v, "a finite value", s);
  return v;
}

double TargetEstimator::item(const std::string& formula_key, const std::string& path, int element,
                             double base_value, Scope& s, int elements) {
  const EstimateItemInfo* info = find_estimate_item(formula_key);
  const std::string key = element < 0 ? path : path + "[" + std::to_string(element) + "]";
  ItemEstimate rec;
  rec.key = key;
  rec.unit = si_unit(info->dimension);
  rec.base = base_value;
  s.values["base"] = base_value;

  // a pinned value wins: the concrete path first, then the formula key
  const PinnedValue* pin = nullptr;
  std::string pin_key;
  for (const std::string& k : {path, formula_key})
    if (auto it = target_.pins.find(k); it != target_.pins.end()) {
      pin = &it->second;
      pin_key = k;
      break;
    }
  double v = kNaN;
  if (pin) {
    pins_unused_.erase(pin_key);
    const bool table = element >= 0;
    if (pin->is_list != table || (table && static_cast<int>(pin->texts.size()) != elements))
      throw InputError(pin->where, "pin." + pin_key,
                       table ? "a list of " + std::to_string(elements) + " values (one per element of " + path + ")"
                             : std::string("one value (") + path + " is a scalar)",
                       pin->is_list ? std::to_string(pin->texts.size()) + " values" : "one value");
    const std::string& text = pin->texts[table ? static_cast<std::size_t>(element) : 0];
    const QuantityParse q = parse_quantity(text, info->dimension);
    if (!q.value_si || !std::isfinite(*q.value_si))
      throw InputError(pin->where, "pin." + pin_key,
                       std::string("a ") + dimension_name(info->dimension) + " (in " +
                           si_unit(info->dimension) + " or with a unit)",
                       "'" + text + "'" + (q.error.empty() ? "" : ": " + q.error));
    v = *q.value_si;
    rec.formula_key = pin_key;
    rec.formula = "pinned";
    rec.origin = "pinned (" + pin->where.str() + ")";
  } else {
    const Formula* f = fs_.find_item(formula_key);
    if (!f)
      throw InputError(SourceLocation{fs_.label, 0, 0}, "items." + formula_key,
                       "a formula for " + key + " (the base has this item; add it, or start the "
                       "file with 'defaults: built-in')",
                       "none");
    v = eval(*f, s, key);
    rec.formula_key = f->name;
    rec.formula = f->expression;
    rec.origin = f->origin == "built-in" ? "built-in" : f->where.str();
    const bool ok = info->sign == ItemSign::kAny ||
                    (info->sign == ItemSign::kPositive ? v > 0.0 : v >= 0.0);
    if (!ok)
      fail_value(*f, key, v,
                 std::string("a ") + (info->sign == ItemSign::kPositive ? "positive " : "non-negative ") +
                     dimension_name(info->dimension),
                 s);
    if (std::find(assumed_.begin(), assumed_.end(), path) == assumed_.end())
      assumed_.push_back(path);
  }
  rec.estimate = v;
  items_.push_back(std::move(rec));
  return v;
}

void TargetEstimator::curve(const std::string& name, const std::string& path, ForceDeflection& c,
                            Scope& set, const std::map<std::string, double>& extra) {
  const int n = static_cast<int>(c.deflection.size());
  std::vector<double> d(c.deflection.size()), f(c.fz.size());
  for (int j = 0; j < n; ++j) {
    Scope e;
    e.parent = &set;
    e.values = extra;
    e.values["d_b"] = c.deflection[j];
    d[j] = item("static." + name + ".deflection", path + ".deflection", j, c.deflection[j], e, n);
  }
  for (int j = 0; j < n; ++j) {
    Scope e;
    e.parent = &set;
    e.values = extra;
    e.values["d_b"] = c.deflection[j];
    e.values["d"] = d[j];
    f[j] = item("static." + name + ".fz", path + ".fz", j, c.fz[j], e, n);
  }
  c.deflection = std::move(d);
  c.fz = std::move(f);
}

void TargetEstimator::profile(const std::string& key, const std::string& path,
                              std::vector<double>& y, std::vector<double>& values, Scope& root) {
  const int n = static_cast<int>(y.size());
  std::vector<double> yt(y.size()), vt(values.size());
  for (int j = 0; j < n; ++j) {
    Scope e;
    e.parent = &root;
    e.values["y_b"] = y[j];
    yt[j] = item(key + ".y", path + ".y", j, y[j], e, n);
  }
  const std::string vkey = key.ends_with("tread_depth") ? ".depth" : ".drop";
  for (int j = 0; j < n; ++j) {
    Scope e;
    e.parent = &root;
    e.values["y_b"] = y[j];
    e.values["y"] = yt[j];
    vt[j] = item(key + vkey, path + vkey, j, values[j], e, n);
  }
  y = std::move(yt);
  values = std::move(vt);
}

void TargetEstimator::warnings(TargetEstimate& out) {
  const double limit = fs_.warn_relative_change;
  const std::string pct = num(limit * 100.0) + " %";
  for (const char* s : {"W", "D", "H", "p", "m"}) {
    const InfluenceValue* iv = nullptr;
    for (const InfluenceValue& x : out.influence)
      if (x.symbol == s) iv = &x;
    if (!iv || !std::isfinite(iv->ratio)) continue;
    if (std::abs(iv->ratio - 1.0) > limit)
      out.warnings.push_back(std::string(s) + "_r = " + num(iv->ratio) + ": " +
                             builtin(s)->description + " differs from the base's by more than " +
                             pct + ": extrapolation risk");
  }
  if (size_.category != base_size_.category)
    out.warnings.push_back(std::string("another tire class: ") + to_string(size_.category) +
                           " (base: " + to_string(base_size_.category) +
                           "): the formulas assume one family: extrapolation risk");
  if (size_.construction != base_size_.construction)
    out.warnings.push_back(std::string("another construction: ") + to_string(size_.construction) +
                           " (base: " + to_string(base_size_.construction) +
                           "): extrapolation risk");
  for (const char* s : {"Lmax", "vmax"}) {
    auto it = target_values_.find(s);
    if (it != target_values_.end() && it->second.estimated)
      out.warnings.push_back(std::string(s) + "_t estimated by its influence formula (the " +
                             "designation has no " + (s[0] == 'L' ? "load index" : "speed symbol") +
                             "): " + num(it->second.value) + " " +
                             si_unit(builtin(s)->dimension));
  }
  if (stiff_.pressure_share_assumed && used_.count("sp_b"))
    out.warnings.push_back("pressure share of the radial stiffness sp_b = " +
                           format_number(stiff_.pressure_share) + " assumed: " + stiff_.note);
}

TargetEstimate TargetEstimator::run() {
  TargetEstimate out;
  out.size = size_.format();
  out.output_name = target_.output_name.empty() ? output_file_name(out.size) : target_.output_name;
  TireData t = base_;
  Scope& root = root_;
  auto tire_item = [&](const std::string& key, double& field) {
    Scope e;
    e.parent = &root;
    field = item(key, key, -1, field, e);
  };

  // tire-level items
  Geometry& g = t.geometry;
  tire_item("geometry.rolling_circumference", g.rolling_circumference);
  tire_item("geometry.overall_diameter", g.overall_diameter);
  tire_item("geometry.section_width", g.section_width);
  tire_item("geometry.rim_diameter", g.rim_diameter);
  tire_item("geometry.rim_width", g.rim_width);
  tire_item("geometry.tread_width", g.tread_width);
  if (auto* depth = std::get_if<double>(&g.tread_depth)) {
    tire_item("geometry.tread_depth", *depth);
  } else {
    auto& p = std::get<TreadDepthProfile>(g.tread_depth);
    profile("geometry.tread_depth", "geometry.tread_depth", p.y, p.depth, root);
  }
  tire_item("geometry.cap_base_height", g.cap_base_height);
  if (g.belt_profile)
    profile("geometry.belt_profile", "geometry.belt_profile", g.belt_profile->y,
            g.belt_profile->drop, root);
  tire_item("mass.total", t.mass.total);
  tire_item("mass.belt_fraction", t.mass.belt_fraction);
  tire_item("tread.rubber_modulus", t.tread.rubber_modulus);
  tire_item("tread.net_to_gross", t.tread.net_to_gross);
  tire_item("tread.rubber_loss_factor", t.tread.rubber_loss_factor);
  // an optional item: a base without it (0, the linear column) does not have it
  if (t.tread.compression_progression != 0.0)
    tire_item("tread.compression_progression", t.tread.compression_progression);
  tire_item("operating.nominal_pressure", t.operating.nominal_pressure);
  tire_item("operating.nominal_load", t.operating.nominal_load);

  // a data set's scope: ps_b, then ps_t once its pressure item is evaluated
  auto set_pressure = [&](const std::string& key, const std::string& path, double& pressure,
                          Scope& set) {
    set.parent = &root;
    set.values["ps_b"] = pressure;
    set.undefined["ps_t"] = set.undefined["ps_r"] = "the result of " + key;
    Scope e;
    e.parent = &set;
    const double pt = item(key, path + ".pressure", -1, pressure, e);
    set.undefined.clear();
    set.values["ps_t"] = pt;
    set.values["ps_r"] = pt / pressure;
    pressure = pt;
  };

  for (std::size_t i = 0; i < t.modal.size(); ++i) {
    ModalDataSet& ms = t.modal[i];
    const std::string path = "modal[" + std::to_string(i) + "]";
    Scope set;
    set_pressure("modal.pressure", path, ms.pressure, set);
    for (Mode& mode : ms.modes) {
      const std::string mp = path + ".modes." + mode.name;
      for (auto [field, value] : {std::pair<const char*, double*>{"frequency", &mode.frequency},
                                  std::pair<const char*, double*>{"damping_ratio", &mode.damping_ratio}}) {
        Scope e;
        e.parent = &set;
        *value = item("modal." + mode.name + "." + field, mp + "." + field, -1, *value, e);
      }
    }
  }

  for (std::size_t i = 0; i < t.static_data.size(); ++i) {
    StaticDataSet& ss = t.static_data[i];
    const std::string path = "static[" + std::to_string(i) + "]";
    Scope set;
    set_pressure("static.pressure", path, ss.pressure, set);
    if (ss.flat) curve("flat", path + ".flat", *ss.flat, set, {});
    if (ss.cleat_transversal)
      curve("cleat_transversal", path + ".cleat_transversal", ss.cleat_transversal->curve, set, {});
    if (ss.cleat_longitudinal)
      curve("cleat_longitudinal", path + ".cleat_longitudinal", ss.cleat_longitudinal->curve, set, {});
    if (ss.camber_flat)
      curve("camber_flat", path + ".camber_flat", ss.camber_flat->curve, set,
            {{"camber", ss.camber_flat->camber}});
    if (ss.camber_cleat)
      curve("camber_cleat", path + ".camber_cleat", ss.camber_cleat->curve, set,
            {{"camber", ss.camber_cleat->camber}});
    for (std::size_t k = 0; k < ss.rolling.size(); ++k)
      curve("rolling", path + ".rolling[" + std::to_string(k) + "]", ss.rolling[k].curve, set,
            {{"v", ss.rolling[k].speed}});
    auto set_item = [&](const std::string& name, std::optional<double>& field) {
      if (!field) return;
      Scope e;
      e.parent = &set;
      field = item("static." + name, path + "." + name, -1, *field, e);
    };
    set_item("lateral_stiffness", ss.lateral_stiffness);
    set_item("longitudinal_stiffness", ss.longitudinal_stiffness);
    set_item("torsional_stiffness", ss.torsional_stiffness);
    if (ss.footprint) {
      for (auto [name, field] : {std::pair<const char*, double*>{"length", &ss.footprint->length},
                                 std::pair<const char*, double*>{"width", &ss.footprint->width}}) {
        Scope e;
        e.parent = &set;
        *field = item(std::string("static.footprint.") + name, path + ".footprint." + name, -1,
                      *field, e);
      }
    }
  }

  if (!pins_unused_.empty()) {
    const std::string& k = *pins_unused_.begin();
    const PinnedValue& pin = target_.pins.at(k);
    throw InputError(pin.where, "pin." + k,
                     "the key of an item the base data has (a formula key such as mass.total, or "
                     "a path such as static[0].lateral_stiffness)",
                     "'" + k + "', which matches no item of " + label_);
  }

  // the influence table, as far as it is known; an unknown value that no formula needed is
  // reported as such, not as an error
  std::vector<std::string> symbols;
  for (const InfluenceFormula& inf : fs_.influence) symbols.push_back(inf.symbol);
  for (const std::string& s : symbols) {
    InfluenceValue iv;
    iv.symbol = s;
    const InfluenceParameter* p = builtin(s);
    iv.unit = p ? si_unit(p->dimension) : "-";
    try {
      iv.base = base_value(s, "the report");
    } catch (const InputError&) {
      iv.base = kNaN;
      auto note = base_notes_.find(s);
      iv.base_note = note == base_notes_.end() ? "unknown" : note->second;
    }
    try {
      iv.target = target_value(s, "the report");
      iv.source = target_values_[s].source;
    } catch (const InputError& e) {
      iv.target = kNaN;
      iv.source = std::string("not estimated: ") + e.what();
    }
    iv.ratio = iv.target / iv.base;
    out.influence.push_back(std::move(iv));
  }
  for (const Formula& v : fs_.variables) {
    Scope e;
    e.parent = &root;
    double x = kNaN;
    try {
      x = eval(v, e, "variable " + v.name);
    } catch (const InputError&) {
    }
    out.variables.push_back(VariableValue{v.name, v.expression, x});
  }

  // the output file: estimated basic data, no internal data, provenance of the estimate
  t.identification.size = out.size;
  // the base's name describes the base; another size says where it came from
  if (out.size != base_size_.format())
    t.identification.name = out.size + " estimated from " +
                            (base_.identification.name ? *base_.identification.name
                                                       : base_.identification.size);
  Provenance pv;
  pv.tool = "ftire-estimate";
  pv.version = kVersion;
  pv.date = opt_.date;
  pv.inputs.push_back({opt_.base_path.empty() ? "<base>" : opt_.base_path, opt_.base_sha256});
  pv.inputs.push_back({fs_.label, fs_.sha256});
  for (const ProvenanceInput& in : opt_.other_inputs) pv.inputs.push_back(in);
  pv.assumed = base_.provenance.assumed;
  for (const std::string& a : assumed_)
    if (std::find(pv.assumed.begin(), pv.assumed.end(), a) == pv.assumed.end())
      pv.assumed.push_back(a);
  std::string notes = "Estimated by ftire-estimate from the base " + base_.identification.size +
                      " (" + pv.inputs[0].path + ") for the target " + out.size +
                      " with the formulas '" + fs_.label +
                      "'. The values listed under assumed follow from those formulas, not from "
                      "measurement or computation.";
  if (base_.provenance.tool)
    notes += " Base data: tool " + *base_.provenance.tool +
             (base_.provenance.version ? " " + *base_.provenance.version : std::string()) + ".";
  pv.notes = notes;
  t.provenance = std::move(pv);
  try {
    check_tire_data(t);
  } catch (const InputError& e) {
    throw InputError(target_.where, "size",
                     "estimated data that follow the data-file rules for " + label_,
                     std::string("a violation: ") + e.what());
  }
  out.data = std::move(t);
  out.items = std::move(items_);
  warnings(out);
  return out;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

BaseStiffness analyze_base_stiffness(const TireData& base, double assumed_pressure_share) {
  BaseStiffness r;
  r.radial_stiffness = kNaN;
  r.nominal_deflection = kNaN;
  r.pressure_share = assumed_pressure_share;
  r.pressure_share_assumed = true;
  std::vector<const StaticDataSet*> sets;
  for (const StaticDataSet& s : base.static_data)
    if (s.flat) sets.push_back(&s);
  if (sets.empty()) {
    r.note = "the base has no static flat data, so its radial stiffness c_b is unknown";
    return r;
  }
  const double pn = base.operating.nominal_pressure, fn = base.operating.nominal_load;
  const StaticDataSet* nominal = *std::min_element(
      sets.begin(), sets.end(), [&](const StaticDataSet* a, const StaticDataSet* b) {
        return std::abs(a->pressure - pn) < std::abs(b->pressure - pn);
      });
  r.nominal_deflection = deflection_at(*nominal->flat, fn);
  r.radial_stiffness = fn / r.nominal_deflection;
  std::string where = "flat data at " + format_display(nominal->pressure) + " Pa";
  if (nominal->pressure != pn) where += " (the set nearest to the nominal " + format_display(pn) + " Pa)";
  if (sets.size() < 2) {
    r.note = "c_b = " + format_display(r.radial_stiffness) + " N/m from the " + where +
             "; flat data at one pressure only, so the pressure share is the formula file's "
             "assumed_pressure_share";
    return r;
  }
  // secant stiffness of every set at the nominal deflection, fitted by a straight line in p
  double sp = 0.0, sk = 0.0, spp = 0.0, spk = 0.0;
  for (const StaticDataSet* s : sets) {
    const double k = force_at(*s->flat, r.nominal_deflection) / r.nominal_deflection;
    sp += s->pressure, sk += k, spp += s->pressure * s->pressure, spk += s->pressure * k;
  }
  const double n = static_cast<double>(sets.size());
  const double var = spp - sp * sp / n;
  const double a = var > 0.0 ? (spk - sp * sk / n) / var : kNaN;
  const double k0 = (sk - a * sp) / n;
  const double share = a * pn / (a * pn + k0);
  if (std::isfinite(share) && share > 0.0 && share <= 1.0) {
    r.pressure_share = share;
    r.pressure_share_assumed = false;
    r.note = "c_b = " + format_display(r.radial_stiffness) + " N/m from the " + where +
             "; pressure share " + format_display(share) + " from a straight line c(p) = " +
             format_display(a) + " m * p + " + format_display(k0) + " N/m through " +
             std::to_string(sets.size()) + " flat data sets at the deflection " +
             format_display(r.nominal_deflection) + " m";
  } else {
    r.note = "c_b = " + format_display(r.radial_stiffness) + " N/m from the " + where +
             "; the flat data sets give a pressure share " + format_display(share) +
             " outside (0, 1], so the formula file's assumed_pressure_share is used";
  }
  return r;
}

void EstimateOptions::Validate() const {
  if (nominal_pressure && !(std::isfinite(*nominal_pressure) && *nominal_pressure >= 0.0 &&
                            *nominal_pressure < 2e7))
    throw InputError(SourceLocation{"--pressure", 0, 0}, "nominal_pressure",
                     "a gauge pressure in [0, 2e7) Pa", format_display(*nominal_pressure) + " Pa");
  if (!base_sha256.empty() && base_sha256.size() != 64)
    throw InputError(SourceLocation{"<options>", 0, 0}, "base_sha256", "64 hexadecimal digits",
                     "'" + base_sha256 + "'");
}

std::string EstimateSummary::BriefReport() const {
  std::size_t warnings = 0;
  for (const TargetEstimate& t : targets) warnings += t.warnings.size();
  return std::to_string(targets.size()) + (targets.size() == 1 ? " target" : " targets") +
         " estimated from " + base_size + "; " + std::to_string(warnings) +
         (warnings == 1 ? " warning" : " warnings");
}

EstimateSummary estimate_family(const TireDataFile& base, const FormulaSet& formulas,
                                const std::vector<EstimateTarget>& targets,
                                const EstimateOptions& options) {
  options.Validate();
  if (targets.empty())
    throw InputError(SourceLocation{"<targets>", 0, 0}, "", "at least one target", "none");
  EstimateSummary out;
  out.base_path = options.base_path;
  out.base_size = base.basic.identification.size;
  out.base_sha256 = options.base_sha256.empty() ? base.basic_sha256 : options.base_sha256;
  out.formula_label = formulas.label;
  out.formula_sha256 = formulas.sha256;
  out.base_stiffness = analyze_base_stiffness(base.basic, formulas.assumed_pressure_share);
  const TireSize base_size = parse_tire_size(base.basic.identification.size);
  EstimateOptions opt = options;
  if (opt.base_sha256.empty()) opt.base_sha256 = base.basic_sha256;

  std::map<std::string, std::string> names;  // output name (lower case) -> target
  for (const EstimateTarget& target : targets) {
    TargetEstimator estimator(base, base_size, out.base_stiffness, formulas, target, opt);
    TargetEstimate t = estimator.run();
    std::string lower = t.output_name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (auto it = names.find(lower); it != names.end())
      throw InputError(target.where, "name",
                       "one output file per target (give the family entry a 'name')",
                       "'" + t.output_name + "' for both " + it->second + " and " + t.size);
    names[lower] = t.size;
    out.targets.push_back(std::move(t));
  }
  return out;
}

}  // namespace ftire
