// ftire-estimate: the catalogue of influence parameters and items, and the formula file loader
// (docs/estimate.md). Every expression is parsed here once with muparser, so that a syntax
// error, an unknown name, a name outside an item's scope or a dependency cycle is an input error
// at load time, with the line and the column of the offending character.
#include <muParser.h>

#include <algorithm>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "ftire/atomic_file.h"
#include "ftire/estimate.h"
#include "ftire/sha256.h"
#include "ftire/yaml_reader.h"

namespace ftire {

namespace {

using Dim = Dimension;

// names every formula may use besides the influence values and the variables
const std::vector<std::string>& tire_level_names() {
  static const std::vector<std::string> names = {
      "sp_b", "class_b", "class_t", "same_class", "xl_b", "xl_t", "runflat_b", "runflat_t",
      "ps_b", "ps_t",    "ps_r"};
  return names;
}

// names that only some items define (their `scope`); `base` belongs to every item
const std::vector<std::string>& item_scope_names() {
  static const std::vector<std::string> names = {"base", "d_b", "d", "v", "camber", "y_b", "y"};
  return names;
}

// muparser's built-in functions: a variable of that name would shadow them
const std::set<std::string>& muparser_function_names() {
  static const std::set<std::string> names = {
      "sin",  "cos",  "tan",  "asin", "acos", "atan", "sinh", "cosh", "tanh", "asinh", "acosh",
      "atanh", "log2", "log10", "log", "ln",  "exp",  "sqrt", "sign", "rint", "abs",  "sum",
      "avg",  "min",  "max"};
  return names;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

bool is_name(const std::string& s) {
  static const std::regex re(R"(^[A-Za-z][A-Za-z0-9_]*$)");
  return std::regex_match(s, re);
}

// a mode name or a pattern of one: lower case, digits, '_' and '*'
bool is_mode_pattern(std::string_view s) {
  if (s.empty()) return false;
  const bool chars_ok = std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '*';
  });
  if (!chars_ok) return false;
  return s.find('*') != std::string_view::npos || is_valid_mode_name(s);
}

// glob match with '*' standing for any run of characters
bool glob_match(std::string_view pattern, std::string_view text) {
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && pattern[p] == text[t]) {
      ++p, ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++, mark = t;
    } else if (star != std::string_view::npos) {
      p = star + 1, t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

// "modal.<mode>.frequency" -> the mode part, else empty
std::string_view mode_part(std::string_view key, std::string_view* field = nullptr) {
  for (std::string_view f : {std::string_view(".frequency"), std::string_view(".damping_ratio")}) {
    if (key.starts_with("modal.") && key.ends_with(f) && key.size() > 6 + f.size()) {
      if (field) *field = f;
      return key.substr(6, key.size() - 6 - f.size());
    }
  }
  return {};
}

std::string nearest(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  int best_d = 3;
  for (const std::string& c : candidates) {
    const int d = edit_distance(name, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// where the expression's first character stands: after an opening quote of a flow scalar
SourceLocation expression_start(const YamlValue& v, const std::vector<std::string>& lines) {
  SourceLocation at = v.where();
  if (at.line >= 1 && at.line <= static_cast<int>(lines.size()) && at.column >= 1) {
    const std::string& l = lines[at.line - 1];
    const auto col = static_cast<std::size_t>(at.column - 1);
    if (col < l.size() && (l[col] == '"' || l[col] == '\'')) ++at.column;
  }
  return at;
}

// muparser says "... at position N" with N from 0; we say where in the file and which character
std::string without_position(std::string msg) {
  static const std::regex re(R"( at position -?\d+)");
  return std::regex_replace(msg, re, "");
}

// parses `f.expression` and fills f.uses; a syntax error is an InputError at the character
void parse_uses(Formula& f, const std::string& key_path) {
  if (f.expression.find_first_not_of(" \t") == std::string::npos)
    throw InputError(f.where, key_path, "a muparser expression", "an empty text");
  mu::Parser parser;
  try {
    parser.SetExpr(f.expression);
    f.uses.clear();
    for (const auto& entry : parser.GetUsedVar()) f.uses.push_back(entry.first);
    std::sort(f.uses.begin(), f.uses.end());
  } catch (const mu::Parser::exception_type& e) {
    const int len = static_cast<int>(f.expression.size());
    const int pos = std::clamp(e.GetPos(), 0, len);
    SourceLocation at = f.where;
    if (at.column > 0) at.column += pos;
    throw InputError(at, key_path, "a muparser expression",
                     "'" + f.expression + "': " + without_position(e.GetMsg()) + " at character " +
                         std::to_string(pos + 1) + " of the formula");
  }
}

Formula read_formula(const YamlValue& v, const std::string& name, const std::string& origin,
                     const std::vector<std::string>& lines) {
  if (!v.is_scalar() || v.is_null()) v.fail("a formula (a muparser expression as text)");
  Formula f;
  f.name = name;
  f.expression = v.string();
  f.where = expression_start(v, lines);
  f.origin = origin;
  parse_uses(f, v.key_path());
  return f;
}

template <class T>
void put(std::vector<T>& list, T entry, const std::function<const std::string&(const T&)>& name) {
  for (T& e : list)
    if (name(e) == name(entry)) {
      e = std::move(entry);
      return;
    }
  list.push_back(std::move(entry));
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// -------------------------------------------------------------------------------------------
// checks across the whole set

class SetChecker {
 public:
  explicit SetChecker(const FormulaSet& fs) : fs_(fs) {
    for (const InfluenceFormula& inf : fs.influence)
      for (const char* suffix : {"_b", "_t", "_r"}) influence_names_.push_back(inf.symbol + suffix);
    for (const Formula& v : fs.variables) variable_names_.push_back(v.name);
    known_ = influence_names_;
    known_.insert(known_.end(), variable_names_.begin(), variable_names_.end());
    known_.insert(known_.end(), tire_level_names().begin(), tire_level_names().end());
    known_.insert(known_.end(), item_scope_names().begin(), item_scope_names().end());
  }

  void check_names() const {
    for (const InfluenceFormula& inf : fs_.influence) {
      if (inf.base) check_base_formula(*inf.base);
      if (inf.target) check_tire_level(*inf.target, "influence." + inf.symbol);
    }
    for (const Formula& v : fs_.variables) check_known(v, "variables." + v.name);
    for (const Formula& it : fs_.items) check_item(it);
  }

  // a cycle among variables and influence formulas would never end: report it spelled out
  void check_cycles() const {
    std::map<std::string, int> state;  // 0 new, 1 on the path, 2 done
    std::vector<std::string> path;
    std::function<void(const std::string&)> visit = [&](const std::string& node) {
      state[node] = 1;
      path.push_back(node);
      const Formula* f = formula_of(node);
      if (f)
        for (const std::string& use : f->uses)
          for (const std::string& next : nodes_of(use)) {
          if (state[next] == 1) {
            std::string cycle;
            // reported at a formula of the user's file if the cycle has one: that is the edit
            // that made it
            const Formula* at = f;
            std::string at_node = node;
            auto it = std::find(path.begin(), path.end(), next);
            for (; it != path.end(); ++it) {
              cycle += label(*it) + " -> ";
              const Formula* g = formula_of(*it);
              if (g && g->origin != "built-in" && at->origin == "built-in") at = g, at_node = *it;
            }
            cycle += label(next);
            throw InputError(at->where, label(at_node), "formulas without a dependency cycle",
                             "the cycle " + cycle);
          }
          if (state[next] == 0) visit(next);
        }
      path.pop_back();
      state[node] = 2;
    };
    for (const Formula& v : fs_.variables)
      if (state["v:" + v.name] == 0) visit("v:" + v.name);
    for (const InfluenceFormula& inf : fs_.influence) {
      if (inf.target && state["t:" + inf.symbol] == 0) visit("t:" + inf.symbol);
      if (inf.base && state["b:" + inf.symbol] == 0) visit("b:" + inf.symbol);
    }
  }

 private:
  // graph node of a used name: a variable, an influence target formula or a user base formula
  std::vector<std::string> nodes_of(const std::string& use) const {
    if (fs_.find_variable(use)) return {"v:" + use};
    std::vector<std::string> out;
    if (use.size() > 2) {
      const std::string symbol = use.substr(0, use.size() - 2);
      const std::string suffix = use.substr(use.size() - 2);
      if (const InfluenceFormula* inf = fs_.find_influence(symbol)) {
        if ((suffix == "_t" || suffix == "_r") && inf->target) out.push_back("t:" + symbol);
        if ((suffix == "_b" || suffix == "_r") && inf->base) out.push_back("b:" + symbol);
      }
    }
    return out;
  }
  const Formula* formula_of(const std::string& node) const {
    const std::string name = node.substr(2);
    if (node[0] == 'v') return fs_.find_variable(name);
    const InfluenceFormula* inf = fs_.find_influence(name);
    if (!inf) return nullptr;
    return node[0] == 't' ? (inf->target ? &*inf->target : nullptr)
                          : (inf->base ? &*inf->base : nullptr);
  }
  static std::string label(const std::string& node) {
    const std::string name = node.substr(2);
    return node[0] == 'v' ? name : node[0] == 't' ? name + "_t" : name + "_b";
  }

  void check_known(const Formula& f, const std::string& key_path) const {
    for (const std::string& use : f.uses) {
      if (contains(known_, use)) continue;
      const std::string near = nearest(use, known_);
      throw InputError(f.where, key_path,
                       near.empty() ? std::string("known names (docs/estimate.md lists them)")
                                    : "a known name (did you mean '" + near + "'?)",
                       "the unknown name '" + use + "' in '" + f.expression + "'");
    }
  }

  // influence target formulas are evaluated once per tire: no item's base, no deflection
  void check_tire_level(const Formula& f, const std::string& key_path) const {
    check_known(f, key_path);
    for (const std::string& use : f.uses)
      if (contains(item_scope_names(), use))
        throw InputError(f.where, key_path,
                         "tire-level names (influence values, variables, " +
                             join_names(tire_level_names()) + ")",
                         "'" + use + "', which only items define, in '" + f.expression + "'");
  }

  // a user parameter's base value can only depend on the base tire
  void check_base_formula(const Formula& f) const {
    const std::string key_path = "influence." + f.name + ".base";
    for (const std::string& use : f.uses) {
      const bool base_side = (use.ends_with("_b") && contains(influence_names_, use)) ||
                             use == "class_b" || use == "xl_b" || use == "runflat_b" ||
                             use == "sp_b";
      if (!base_side)
        throw InputError(f.where, key_path,
                         "names of the base tire only (X_b, class_b, xl_b, runflat_b, sp_b)",
                         "'" + use + "' in '" + f.expression + "'");
    }
  }

  void check_item(const Formula& f) const {
    const std::string key_path = "items." + f.name;
    check_known(f, key_path);
    const EstimateItemInfo* info = find_estimate_item(f.name);
    for (const std::string& use : f.uses) {
      if (!contains(item_scope_names(), use) || use == "base" || contains(info->scope, use))
        continue;
      std::vector<std::string> here = {"base"};
      for (const std::string& s : info->scope)
        if (contains(item_scope_names(), s)) here.push_back(s);
      throw InputError(f.where, key_path,
                       "names defined for this item (here: " + join_names(here) + ")",
                       "'" + use + "' in '" + f.expression + "'");
    }
  }

  const FormulaSet& fs_;
  std::vector<std::string> influence_names_;
  std::vector<std::string> variable_names_;
  std::vector<std::string> known_;
};

void check_variable_name(const YamlValue& at, const std::string& name, const FormulaSet& fs) {
  if (!is_name(name))
    at.fail("a variable name: a letter, then letters, digits or '_'", "'" + name + "'");
  std::vector<std::string> reserved = tire_level_names();
  reserved.insert(reserved.end(), item_scope_names().begin(), item_scope_names().end());
  for (const InfluenceFormula& inf : fs.influence)
    for (const char* suffix : {"_b", "_t", "_r"}) reserved.push_back(inf.symbol + suffix);
  if (contains(reserved, name) || muparser_function_names().count(name))
    at.fail("a variable name that is not a built-in name", "'" + name + "'");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// catalogue

const std::vector<InfluenceParameter>& builtin_influence_parameters() {
  static const std::vector<InfluenceParameter> params = {
      {"W", "section_width", Dim::kLength, "section width"},
      {"D", "overall_diameter", Dim::kLength, "overall diameter"},
      {"H", "sidewall_height", Dim::kLength, "section height (D - Drim) / 2"},
      {"Drim", "rim_diameter", Dim::kLength, "rim diameter"},
      {"Wrim", "rim_width", Dim::kLength, "rim width"},
      {"m", "mass", Dim::kMass, "tire mass"},
      {"Lmax", "max_load", Dim::kForce, "rated maximum load (load index)"},
      {"vmax", "max_speed", Dim::kSpeed, "rated maximum speed (speed symbol)"},
      {"p", "nominal_pressure", Dim::kPressure, "nominal inflation pressure (gauge)"},
      {"c", "radial_stiffness", Dim::kStiffness,
       "radial stiffness (flat road, nominal pressure, secant at nominal load)"},
      {"Fn", "nominal_load", Dim::kForce, "nominal load"},
  };
  return params;
}

const std::vector<EstimateItemInfo>& estimate_items() {
  static const std::vector<EstimateItemInfo> items = [] {
    using S = ItemSign;
    std::vector<EstimateItemInfo> v = {
        {"geometry.rolling_circumference", Dim::kLength, S::kPositive, {}, "free rolling circumference"},
        {"geometry.overall_diameter", Dim::kLength, S::kPositive, {}, "overall diameter"},
        {"geometry.section_width", Dim::kLength, S::kPositive, {}, "section width"},
        {"geometry.rim_diameter", Dim::kLength, S::kPositive, {}, "rim diameter"},
        {"geometry.rim_width", Dim::kLength, S::kPositive, {}, "rim width"},
        {"geometry.tread_width", Dim::kLength, S::kPositive, {}, "tread width"},
        {"geometry.tread_depth", Dim::kLength, S::kNonNegative, {}, "uniform tread depth"},
        {"geometry.tread_depth.y", Dim::kLength, S::kAny, {"y_b"}, "tread depth profile: lateral positions"},
        {"geometry.tread_depth.depth", Dim::kLength, S::kNonNegative, {"y_b", "y"}, "tread depth profile: depths"},
        {"geometry.cap_base_height", Dim::kLength, S::kPositive, {}, "rubber under the grooves"},
        {"geometry.belt_profile.y", Dim::kLength, S::kAny, {"y_b"}, "belt profile: lateral positions"},
        {"geometry.belt_profile.drop", Dim::kLength, S::kAny, {"y_b", "y"}, "belt profile: radial drop"},
        {"mass.total", Dim::kMass, S::kPositive, {}, "tire mass"},
        {"mass.belt_fraction", Dim::kDimensionless, S::kPositive, {}, "share of the mass in the belt"},
        {"tread.rubber_modulus", Dim::kPressure, S::kPositive, {}, "tread rubber modulus"},
        {"tread.net_to_gross", Dim::kDimensionless, S::kPositive, {}, "net-to-gross ratio"},
        {"tread.rubber_loss_factor", Dim::kDimensionless, S::kNonNegative, {}, "tread rubber loss factor"},
        {"tread.compression_progression", Dim::kDimensionless, S::kNonNegative, {},
         "progression of the tread rubber column in compression"},
        {"operating.nominal_pressure", Dim::kPressure, S::kNonNegative, {}, "nominal pressure"},
        {"operating.nominal_load", Dim::kForce, S::kPositive, {}, "nominal load"},
        {"modal.pressure", Dim::kPressure, S::kNonNegative, {}, "pressure of a modal data set"},
        {"modal.<mode>.frequency", Dim::kFrequency, S::kPositive, {}, "eigenfrequency"},
        {"modal.<mode>.damping_ratio", Dim::kDimensionless, S::kNonNegative, {}, "modal damping ratio"},
        {"static.pressure", Dim::kPressure, S::kNonNegative, {}, "pressure of a static data set"},
    };
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"flat", ""}, {"cleat_transversal", ""}, {"cleat_longitudinal", ""},
        {"camber_flat", "camber"}, {"camber_cleat", "camber"}, {"rolling", "v"}};
    for (const auto& [c, extra] : cases) {
      std::vector<std::string> ds = {"d_b"}, fs = {"d_b", "d"};
      if (!extra.empty()) ds.push_back(extra), fs.push_back(extra);
      v.push_back({"static." + c + ".deflection", Dim::kLength, S::kPositive, ds,
                   c + ": deflections"});
      v.push_back({"static." + c + ".fz", Dim::kForce, S::kPositive, fs, c + ": vertical forces"});
    }
    v.push_back({"static.lateral_stiffness", Dim::kStiffness, S::kPositive, {}, "lateral stiffness"});
    v.push_back({"static.longitudinal_stiffness", Dim::kStiffness, S::kPositive, {},
                 "longitudinal stiffness"});
    v.push_back({"static.torsional_stiffness", Dim::kRotationalStiffness, S::kPositive, {},
                 "torsional stiffness"});
    v.push_back({"static.footprint.length", Dim::kLength, S::kPositive, {}, "footprint length"});
    v.push_back({"static.footprint.width", Dim::kLength, S::kPositive, {}, "footprint width"});
    return v;
  }();
  return items;
}

const EstimateItemInfo* find_estimate_item(std::string_view key) {
  std::string lookup(key);
  std::string_view field;
  const std::string_view mode = mode_part(key, &field);
  if (!mode.empty() && mode.find('.') == std::string_view::npos && is_mode_pattern(mode))
    lookup = "modal.<mode>" + std::string(field);
  for (const EstimateItemInfo& info : estimate_items())
    if (info.key == lookup) return &info;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// FormulaSet

const InfluenceFormula* FormulaSet::find_influence(std::string_view symbol) const {
  for (const InfluenceFormula& f : influence)
    if (f.symbol == symbol) return &f;
  return nullptr;
}

const Formula* FormulaSet::find_variable(std::string_view name) const {
  for (const Formula& f : variables)
    if (f.name == name) return &f;
  return nullptr;
}

const Formula* FormulaSet::find_item(std::string_view key) const {
  for (const Formula& f : items)
    if (f.name == key) return &f;
  std::string_view field;
  const std::string_view mode = mode_part(key, &field);
  if (mode.empty()) return nullptr;
  // the most specific pattern: the most literal characters; the first on a tie
  const Formula* best = nullptr;
  std::size_t best_literal = 0;
  for (const Formula& f : items) {
    std::string_view f_field;
    const std::string_view pattern = mode_part(f.name, &f_field);
    if (pattern.empty() || f_field != field || pattern.find('*') == std::string_view::npos)
      continue;
    if (!glob_match(pattern, mode)) continue;
    const auto literal = static_cast<std::size_t>(
        std::count_if(pattern.begin(), pattern.end(), [](char c) { return c != '*'; }));
    if (!best || literal > best_literal) best = &f, best_literal = literal;
  }
  return best;
}

FormulaSet parse_formula_text(const std::string& text, const std::string& label) {
  const std::vector<std::string> lines = split_lines(text);
  const YamlValue doc = YamlValue::load_string(text, label);
  if (!doc.is_map())
    doc.fail("a formula file: a map with formula_file_version, defaults, settings, influence, "
             "variables and items");
  YamlMap top(doc);
  top.required("formula_file_version").integer(1, 1);
  std::string defaults = "none";
  if (auto d = top.optional("defaults")) defaults = d->choice({"none", "built-in"});

  FormulaSet fs;
  if (defaults == "built-in") fs = default_formula_set();
  fs.label = label;
  fs.sha256 = sha256_hex(text);
  const bool is_default = label == "built-in default";
  // formulas taken over from the defaults keep the origin "built-in"; the file's own are its
  const std::string origin = is_default ? "built-in" : label;
  if (fs.influence.empty())
    for (const InfluenceParameter& p : builtin_influence_parameters())
      fs.influence.push_back({p.symbol, true, std::nullopt, std::nullopt});

  if (auto s = top.optional("settings")) {
    YamlMap m(*s);
    if (auto w = m.optional("warn_relative_change"))
      fs.warn_relative_change = w->number(Range{0.0, 10.0, true, false});
    if (auto a = m.optional("assumed_pressure_share"))
      fs.assumed_pressure_share = a->number(Range{0.0, 1.0, true, false});
    m.finish();
  }

  if (auto inf = top.optional("influence")) {
    YamlMap m(*inf);
    for (const std::string& symbol : m.keys()) {
      const YamlValue v = m.required(symbol);
      const InfluenceParameter* builtin = nullptr;
      for (const InfluenceParameter& p : builtin_influence_parameters())
        if (p.symbol == symbol) builtin = &p;
      InfluenceFormula f{symbol, builtin != nullptr, std::nullopt, std::nullopt};
      if (builtin) {
        if (symbol == "W" || symbol == "D" || symbol == "H" || symbol == "Drim")
          v.fail("no formula: " + symbol + " comes from the designation or the family file's " +
                     builtin->family_key,
                 "a formula for it");
        f.target = read_formula(v, symbol, origin, lines);
      } else {
        if (!is_name(symbol) || muparser_function_names().count(symbol))
          v.fail("an influence parameter name: a letter, then letters, digits or '_'",
                 "'" + symbol + "'");
        if (!v.is_map())
          v.fail("for an added influence parameter a map {base: EXPR, target: EXPR} (target "
                 "optional: default the base value)");
        YamlMap pm(v);
        f.base = read_formula(pm.required("base"), symbol, origin, lines);
        if (auto t = pm.optional("target")) f.target = read_formula(*t, symbol, origin, lines);
        pm.finish();
      }
      put<InfluenceFormula>(fs.influence, std::move(f),
                            [](const InfluenceFormula& x) -> const std::string& { return x.symbol; });
    }
  }
  // names derived from influence symbols must stay unambiguous
  for (const InfluenceFormula& inf : fs.influence)
    for (const char* suffix : {"_b", "_t", "_r"}) {
      const std::string n = inf.symbol + suffix;
      if (contains(tire_level_names(), n) || contains(item_scope_names(), n))
        throw InputError(doc.where(), "influence." + inf.symbol,
                         "an influence name whose X_b, X_t, X_r are not built-in names",
                         "'" + inf.symbol + "'");
    }

  if (auto vars = top.optional("variables")) {
    YamlMap m(*vars);
    for (const std::string& name : m.keys()) {
      const YamlValue v = m.required(name);
      check_variable_name(v, name, fs);
      put<Formula>(fs.variables, read_formula(v, name, origin, lines),
                   [](const Formula& x) -> const std::string& { return x.name; });
    }
  }

  if (auto items = top.optional("items")) {
    YamlMap m(*items);
    for (const std::string& key : m.keys()) {
      const YamlValue v = m.required(key);
      if (!find_estimate_item(key)) {
        std::vector<std::string> keys;
        for (const EstimateItemInfo& info : estimate_items()) keys.push_back(info.key);
        const std::string near = nearest(key, keys);
        throw InputError(v.where(), "items." + key,
                         near.empty() ? "an item key (docs/estimate.md lists them)"
                                      : "an item key (did you mean '" + near + "'?)",
                         "the unknown key '" + key + "'");
      }
      put<Formula>(fs.items, read_formula(v, key, origin, lines),
                   [](const Formula& x) -> const std::string& { return x.name; });
    }
  }
  top.finish();

  const SetChecker checker(fs);
  checker.check_names();
  checker.check_cycles();
  return fs;
}

FormulaSet load_formula_file(const std::string& path) {
  return parse_formula_text(read_text_file(path), path);
}

FormulaSet default_formula_set() {
  static const FormulaSet set =
      parse_formula_text(std::string(default_formula_text()), "built-in default");
  return set;
}

}  // namespace ftire
