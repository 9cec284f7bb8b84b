// Loading and checking the tire data file (docs/data-file.md). Reading is in two passes: the
// reader turns YAML into TireData, checking structure, types and units and noting where every
// value stood; then one set of rules (ranges and cross-field checks) runs on the typed data, so
// that check_tire_data() applies exactly the rules of the loader to data built in code.
#include "ftire/tire_data.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <regex>
#include <set>
#include <unordered_map>

#include "ftire/atomic_file.h"
#include "ftire/error.h"
#include "ftire/sha256.h"
#include "ftire/tire_size.h"
#include "ftire/units.h"
#include "ftire/yaml_reader.h"

namespace ftire {

namespace {

using Dim = Dimension;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxPressure = 2e7;  // [Pa] gauge; well above any tire, below nonsense
constexpr double kMaxCamber = std::numbers::pi / 6.0;  // [rad] 30 deg

// lengths and counts of the schema
constexpr long kMinBeltSegments = 20, kMaxBeltSegments = 400;
constexpr long kMinContactLines = 1, kMaxContactLines = 100;
constexpr long kMaxContactSubpoints = 16;
constexpr long kMaxSeed = 4294967295L;

std::string join(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}
std::string at(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

SourceLocation location_of(const YAML::Mark& m, const std::string& file) {
  SourceLocation loc{file, 0, 0};
  if (!m.is_null()) {
    loc.line = m.line + 1;
    loc.column = m.column + 1;
  }
  return loc;
}

// a bound in a message: 4 significant digits are plenty to say which limit was crossed
std::string bound_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::string count_text(std::size_t n) {
  return std::to_string(n) + (n == 1 ? " value" : " values");
}

// ---------------------------------------------------------------------------------------------
// where values stood in the file, by key path, for the rules pass

struct Spot {
  SourceLocation where;
  std::string text;  // the scalar as written; empty for maps and sequences
};
using Spots = std::unordered_map<std::string, Spot>;

// ---------------------------------------------------------------------------------------------
// rules pass: ranges and cross-field checks on typed data

class Checker {
 public:
  Checker(const Spots* spots, std::string file) : spots_(spots), file_(std::move(file)) {}

  // the recorded location of `path`, else of its nearest recorded parent
  SourceLocation where(std::string path) const {
    if (spots_) {
      while (true) {
        auto it = spots_->find(path);
        if (it != spots_->end()) return it->second.where;
        const auto cut = path.find_last_of(".[");
        if (cut == std::string::npos) break;
        path.resize(cut);
      }
    }
    return SourceLocation{file_, 0, 0};
  }

  // what stood in the file at `path`, quoted; for data built in code, the value and its unit
  std::string found(const std::string& path, double v, Dim d) const {
    if (spots_) {
      auto it = spots_->find(path);
      if (it != spots_->end() && !it->second.text.empty()) return "'" + it->second.text + "'";
    }
    return d == Dim::kDimensionless ? format_number(v) : format_number(v) + " " + si_unit(d);
  }
  std::string found_text(const std::string& path, const std::string& fallback) const {
    if (spots_) {
      auto it = spots_->find(path);
      if (it != spots_->end() && !it->second.text.empty()) return "'" + it->second.text + "'";
    }
    return "'" + fallback + "'";
  }

  [[noreturn]] void fail(const std::string& path, const std::string& expected,
                         const std::string& found) const {
    throw InputError(where(path), path, expected, found);
  }

  // "a mass > 0 kg", "a pressure in [0, 2e+07) Pa", "a number in (0, 1]"
  static std::string describe(Dim d, const Range& r) {
    const std::string name = dimension_name(d);
    const bool vowel = std::string_view("aeiou").find(name.front()) != std::string_view::npos;
    const std::string noun = d == Dim::kDimensionless ? "a number" : (vowel ? "an " : "a ") + name;
    const std::string unit = d == Dim::kDimensionless ? "" : std::string(" ") + si_unit(d);
    const bool lo = std::isfinite(r.min), hi = std::isfinite(r.max);
    if (lo && hi)
      return noun + " in " + (r.min_exclusive ? "(" : "[") + bound_text(r.min) + ", " +
             bound_text(r.max) + (r.max_exclusive ? ")" : "]") + unit;
    if (lo) return noun + (r.min_exclusive ? " > " : " >= ") + bound_text(r.min) + unit;
    if (hi) return noun + (r.max_exclusive ? " < " : " <= ") + bound_text(r.max) + unit;
    return "a finite " + (d == Dim::kDimensionless ? std::string("number") : name);
  }

  // `why` names the other field a bound comes from ("below the section width")
  void range(const std::string& path, double v, Dim d, const Range& r,
             const std::string& why = "") const {
    if (!std::isfinite(v)) fail(path, "a finite value", found(path, v, d));
    if (!r.contains(v)) fail(path, describe(d, r) + (why.empty() ? "" : ", " + why), found(path, v, d));
  }

  void count(const std::string& path, long v, long lo, long hi) const {
    if (v < lo || v > hi)
      fail(path, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]",
           found_text(path, std::to_string(v)));
  }

  // a table x -> y: at least `min_points`, x strictly increasing, y as long as x, both in range
  void table(const std::string& path, const char* x_key, const std::vector<double>& x, Dim x_dim,
             const Range& x_range, const char* y_key, const std::vector<double>& y, Dim y_dim,
             const Range& y_range, std::size_t min_points, const std::string& x_why = "") const {
    const std::string xp = join(path, x_key), yp = join(path, y_key);
    if (x.size() < min_points)
      fail(xp, "at least " + count_text(min_points), count_text(x.size()));
    for (std::size_t i = 0; i < x.size(); ++i) {
      range(at(xp, i), x[i], x_dim, x_range, x_why);
      if (i > 0 && !(x[i] > x[i - 1]))
        fail(at(xp, i),
             std::string("values strictly increasing (> ") + format_number(x[i - 1]) +
                 (x_dim == Dim::kDimensionless ? "" : std::string(" ") + si_unit(x_dim)) +
                 ", the value before)",
             found(at(xp, i), x[i], x_dim));
    }
    if (y.size() != x.size())
      fail(yp, std::string("as many values as ") + x_key + " (" + std::to_string(x.size()) + ")",
           count_text(y.size()));
    for (std::size_t i = 0; i < y.size(); ++i) range(at(yp, i), y[i], y_dim, y_range);
  }

  // vertical force over deflection: deflections in (0, max_deflection), forces positive and
  // increasing with deflection (a tire gets stiffer, never softer, as it is pressed)
  void curve(const std::string& path, const ForceDeflection& c, double max_deflection) const {
    table(path, "deflection", c.deflection, Dim::kLength, Range{0.0, max_deflection, true, true},
          "fz", c.fz, Dim::kForce, Range::positive(), 1, "below the section height");
    const std::string fp = join(path, "fz");
    for (std::size_t i = 1; i < c.fz.size(); ++i)
      if (!(c.fz[i] > c.fz[i - 1]))
        fail(at(fp, i),
             "forces increasing with deflection (> " + format_number(c.fz[i - 1]) +
                 " N, the force at the smaller deflection before)",
             found(at(fp, i), c.fz[i], Dim::kForce));
  }

  const std::string& file() const { return file_; }

 private:
  const Spots* spots_;
  std::string file_;
};

bool is_lower_hex64(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

bool is_iso_date(const std::string& s) {
  static const std::regex re(
      R"(^(\d{4})-(\d{2})-(\d{2})(T\d{2}:\d{2}(:\d{2}(\.\d+)?)?(Z|[+-]\d{2}(:?\d{2})?)?)?$)");
  std::smatch m;
  if (!std::regex_match(s, m, re)) return false;
  const int month = std::stoi(m[2].str()), day = std::stoi(m[3].str());
  return month >= 1 && month <= 12 && day >= 1 && day <= 31;
}

bool is_key_path(const std::string& s) {
  static const std::regex re(R"(^[a-z_][a-z0-9_]*(\[\d+\])*(\.[a-z_][a-z0-9_]*(\[\d+\])*)*$)");
  return std::regex_match(s, re);
}

bool is_internal_name(const std::string& s) {
  static const std::regex re(R"(^[A-Za-z][A-Za-z0-9_]*$)");
  // a plain `null` key reads back as a null node, not as the name
  if (s == "null" || s == "Null" || s == "NULL") return false;
  return std::regex_match(s, re);
}

void check_cleat(const Checker& c, const std::string& path, const Cleat& cl, double max_height) {
  c.range(join(path, "width"), cl.width, Dim::kLength, Range::positive());
  c.range(join(path, "height"), cl.height, Dim::kLength, Range{0.0, max_height, true, true},
          "below the section height");
  // a chamfer or rounding cannot be larger than half the cleat's smaller side
  c.range(join(path, "edge"), cl.edge, Dim::kLength,
          Range::closed(0.0, 0.5 * std::min(cl.width, cl.height)),
          "at most half the smaller of width and height");
}

// every rule of docs/data-file.md on the basic data
void check_basic(const TireData& t, const Checker& c) {
  const Range pos = Range::positive();
  const Range pressure_range{0.0, kMaxPressure, false, true};

  // identification: the size must be a designation the size parser accepts
  const std::string& size_text = t.identification.size;
  if (size_text.empty())
    c.fail("identification.size", "a tire size designation such as '205/55 R16 91V'",
           "an empty text");
  const TireSize size = parse_tire_size(size_text, c.where("identification.size"), "identification.size");

  // geometry
  const Geometry& g = t.geometry;
  c.range("geometry.rolling_circumference", g.rolling_circumference, Dim::kLength, pos);
  c.range("geometry.overall_diameter", g.overall_diameter, Dim::kLength, pos);
  c.range("geometry.section_width", g.section_width, Dim::kLength, pos);
  c.range("geometry.rim_diameter", g.rim_diameter, Dim::kLength,
          Range{0.0, g.overall_diameter, true, true}, "below the overall diameter");
  // the bead seat is the size's rim code; 5 % catches a wrong rim code, not tolerances
  const double d_rim = size.rim_diameter_m();
  if (std::abs(g.rim_diameter - d_rim) > 0.05 * d_rim)
    c.fail("geometry.rim_diameter",
           "a rim diameter within 5 % of the size's " + bound_text(d_rim) + " m (" +
               size_text + ")",
           c.found("geometry.rim_diameter", g.rim_diameter, Dim::kLength));
  c.range("geometry.rim_width", g.rim_width, Dim::kLength, Range{0.0, g.section_width, true, true},
          "narrower than the section width");
  c.range("geometry.tread_width", g.tread_width, Dim::kLength,
          Range{0.0, g.section_width, true, true}, "narrower than the section width");
  // free rolling circumference lies between the rim and the unloaded outer circumference
  c.range("geometry.rolling_circumference", g.rolling_circumference, Dim::kLength,
          Range{std::numbers::pi * g.rim_diameter, std::numbers::pi * g.overall_diameter, true,
                false},
          "between pi * rim_diameter and pi * overall_diameter");
  const double section_height = 0.5 * (g.overall_diameter - g.rim_diameter);
  double max_depth = 0.0;
  if (const auto* depth = std::get_if<double>(&g.tread_depth)) {
    c.range("geometry.tread_depth", *depth, Dim::kLength, Range{0.0, section_height, false, true},
            "below the section height (overall_diameter - rim_diameter) / 2");
    max_depth = *depth;
  } else {
    const auto& p = std::get<TreadDepthProfile>(g.tread_depth);
    const double half = 0.5 * g.section_width;
    c.table("geometry.tread_depth", "y", p.y, Dim::kLength, Range::closed(-half, half), "depth",
            p.depth, Dim::kLength, Range{0.0, section_height, false, true}, 2);
    max_depth = *std::max_element(p.depth.begin(), p.depth.end());
  }
  c.range("geometry.cap_base_height", g.cap_base_height, Dim::kLength,
          Range{0.0, section_height - max_depth, true, true},
          "so that tread depth and cap base stay below the section height");
  if (g.belt_profile) {
    const double half = 0.5 * g.section_width;
    c.table("geometry.belt_profile", "y", g.belt_profile->y, Dim::kLength,
            Range::closed(-half, half), "drop", g.belt_profile->drop, Dim::kLength,
            Range{-section_height, section_height, true, true}, 2);
  }

  // mass and tread
  c.range("mass.total", t.mass.total, Dim::kMass, pos);
  c.range("mass.belt_fraction", t.mass.belt_fraction, Dim::kDimensionless,
          Range{0.0, 1.0, true, true});
  c.range("tread.rubber_modulus", t.tread.rubber_modulus, Dim::kPressure, pos);
  c.range("tread.net_to_gross", t.tread.net_to_gross, Dim::kDimensionless,
          Range{0.0, 1.0, true, false});
  c.range("tread.rubber_loss_factor", t.tread.rubber_loss_factor, Dim::kDimensionless,
          Range::closed(0.0, 2.0));
  c.range("tread.compression_progression", t.tread.compression_progression, Dim::kDimensionless,
          Range::closed(0.0, 5.0));

  // friction: coefficients positive and at most 5 (beyond that it is a typo, not rubber)
  const Range mu_range{0.0, 5.0, true, false};
  if (const auto* mu = std::get_if<double>(&t.friction.adhesion)) {
    c.range("friction.adhesion", *mu, Dim::kDimensionless, mu_range);
  } else {
    const auto& a = std::get<AdhesionTable>(t.friction.adhesion);
    c.table("friction.adhesion", "contact_pressure", a.contact_pressure, Dim::kPressure,
            Range::non_negative(), "mu", a.mu, Dim::kDimensionless, mu_range, 2);
  }
  c.table("friction.sliding", "sliding_speed", t.friction.sliding.sliding_speed, Dim::kSpeed,
          Range::non_negative(), "mu", t.friction.sliding.mu, Dim::kDimensionless, mu_range, 2);

  // modal data: one set per distinct pressure, each with named, distinct modes
  for (std::size_t i = 0; i < t.modal.size(); ++i) {
    const ModalDataSet& set = t.modal[i];
    const std::string p = at("modal", i);
    c.range(join(p, "pressure"), set.pressure, Dim::kPressure, pressure_range);
    for (std::size_t j = 0; j < i; ++j)
      if (t.modal[j].pressure == set.pressure)
        c.fail(join(p, "pressure"),
               "a pressure different from that of " + at("modal", j) + " (one set per pressure)",
               c.found(join(p, "pressure"), set.pressure, Dim::kPressure));
    if (set.modes.empty()) c.fail(join(p, "modes"), "at least one mode", "none");
    std::set<std::string> names;
    for (const Mode& m : set.modes) {
      const std::string mp = join(join(p, "modes"), m.name);
      if (!is_valid_mode_name(m.name))
        c.fail(mp,
               "a mode name: in_plane_rotation, in_plane_translation, out_of_plane_translation, "
               "out_of_plane_rotation, in_plane_bending_N or out_of_plane_bending_N (N >= 2)",
               "'" + m.name + "'");
      if (!names.insert(m.name).second) c.fail(mp, "each mode once", "'" + m.name + "' again");
      c.range(join(mp, "frequency"), m.frequency, Dim::kFrequency, pos);
      c.range(join(mp, "damping_ratio"), m.damping_ratio, Dim::kDimensionless,
              Range{0.0, 1.0, false, true});
    }
  }

  // static data: one set per distinct pressure; deflections and cleats below the section height
  for (std::size_t i = 0; i < t.static_data.size(); ++i) {
    const StaticDataSet& s = t.static_data[i];
    const std::string p = at("static", i);
    c.range(join(p, "pressure"), s.pressure, Dim::kPressure, pressure_range);
    for (std::size_t j = 0; j < i; ++j)
      if (t.static_data[j].pressure == s.pressure)
        c.fail(join(p, "pressure"),
               "a pressure different from that of " + at("static", j) + " (one set per pressure)",
               c.found(join(p, "pressure"), s.pressure, Dim::kPressure));
    const bool any = s.flat || s.cleat_transversal || s.cleat_longitudinal || s.camber_flat ||
                     s.camber_cleat || !s.rolling.empty() || s.lateral_stiffness ||
                     s.longitudinal_stiffness || s.torsional_stiffness || s.footprint;
    if (!any)
      c.fail(p,
             "at least one static case (flat, cleat_transversal, cleat_longitudinal, camber_flat, "
             "camber_cleat, rolling, lateral_stiffness, longitudinal_stiffness, "
             "torsional_stiffness, footprint)",
             "only the pressure");
    const Range camber_range = Range::closed(-kMaxCamber, kMaxCamber);
    if (s.flat) c.curve(join(p, "flat"), *s.flat, section_height);
    if (s.cleat_transversal) {
      check_cleat(c, join(join(p, "cleat_transversal"), "cleat"), s.cleat_transversal->cleat,
                  section_height);
      c.curve(join(p, "cleat_transversal"), s.cleat_transversal->curve, section_height);
    }
    if (s.cleat_longitudinal) {
      check_cleat(c, join(join(p, "cleat_longitudinal"), "cleat"), s.cleat_longitudinal->cleat,
                  section_height);
      c.curve(join(p, "cleat_longitudinal"), s.cleat_longitudinal->curve, section_height);
    }
    if (s.camber_flat) {
      c.range(join(join(p, "camber_flat"), "camber"), s.camber_flat->camber, Dim::kAngle,
              camber_range);
      c.curve(join(p, "camber_flat"), s.camber_flat->curve, section_height);
    }
    if (s.camber_cleat) {
      c.range(join(join(p, "camber_cleat"), "camber"), s.camber_cleat->camber, Dim::kAngle,
              camber_range);
      check_cleat(c, join(join(p, "camber_cleat"), "cleat"), s.camber_cleat->cleat,
                  section_height);
      c.curve(join(p, "camber_cleat"), s.camber_cleat->curve, section_height);
    }
    for (std::size_t k = 0; k < s.rolling.size(); ++k) {
      const std::string rp = at(join(p, "rolling"), k);
      c.range(join(rp, "speed"), s.rolling[k].speed, Dim::kSpeed, pos);
      for (std::size_t j = 0; j < k; ++j)
        if (s.rolling[j].speed == s.rolling[k].speed)
          c.fail(join(rp, "speed"), "a speed different from that of " + at(join(p, "rolling"), j),
                 c.found(join(rp, "speed"), s.rolling[k].speed, Dim::kSpeed));
      c.curve(rp, s.rolling[k].curve, section_height);
    }
    if (s.lateral_stiffness)
      c.range(join(p, "lateral_stiffness"), *s.lateral_stiffness, Dim::kStiffness, pos);
    if (s.longitudinal_stiffness)
      c.range(join(p, "longitudinal_stiffness"), *s.longitudinal_stiffness, Dim::kStiffness, pos);
    if (s.torsional_stiffness)
      c.range(join(p, "torsional_stiffness"), *s.torsional_stiffness, Dim::kRotationalStiffness,
              pos);
    if (s.footprint) {
      const std::string fp = join(p, "footprint");
      c.range(join(fp, "length"), s.footprint->length, Dim::kLength,
              Range{0.0, g.overall_diameter, true, true}, "shorter than the overall diameter");
      c.range(join(fp, "width"), s.footprint->width, Dim::kLength,
              Range{0.0, g.section_width, true, false}, "at most the section width");
    }
  }

  // operating conditions
  c.range("operating.nominal_pressure", t.operating.nominal_pressure, Dim::kPressure,
          pressure_range);
  c.range("operating.nominal_load", t.operating.nominal_load, Dim::kForce, pos);
  c.range("operating.ambient_temperature", t.operating.ambient_temperature, Dim::kTemperature,
          Range::closed(200.0, 400.0));

  // discretization
  const Discretization& z = t.discretization;
  c.count("discretization.belt_segments", z.belt_segments, kMinBeltSegments, kMaxBeltSegments);
  c.count("discretization.contact_lines", z.contact_lines, kMinContactLines, kMaxContactLines);
  c.range("discretization.contact_spacing", z.contact_spacing, Dim::kLength,
          Range{0.0, 0.1, true, false});
  c.count("discretization.random_seed", z.random_seed, 0, kMaxSeed);
  c.count("discretization.contact_subpoints", z.contact_subpoints, 1, kMaxContactSubpoints);
  c.range("discretization.max_rim_rotation_per_step", z.max_rim_rotation_per_step, Dim::kAngle,
          Range{0.0, std::numbers::pi / 4.0, true, false});

  // provenance
  const Provenance& pv = t.provenance;
  if (pv.date && !is_iso_date(*pv.date))
    c.fail("provenance.date", "an ISO 8601 date such as 2024-05-01 or 2024-05-01T12:00:00Z",
           c.found_text("provenance.date", *pv.date));
  for (std::size_t i = 0; i < pv.inputs.size(); ++i) {
    const std::string ip = at("provenance.inputs", i);
    if (pv.inputs[i].path.empty()) c.fail(join(ip, "path"), "a file path", "an empty text");
    if (!is_lower_hex64(pv.inputs[i].sha256))
      c.fail(join(ip, "sha256"), "64 lower-case hexadecimal digits",
             c.found_text(join(ip, "sha256"), pv.inputs[i].sha256));
  }
  for (std::size_t i = 0; i < pv.assumed.size(); ++i)
    if (!is_key_path(pv.assumed[i]))
      c.fail(at("provenance.assumed", i), "a key path such as mass.belt_fraction",
             c.found_text(at("provenance.assumed", i), pv.assumed[i]));
}

void check_internal(const PreprocessedData& d, const Checker& c) {
  const std::string p = "preprocessed";
  if (!is_lower_hex64(d.basic_data_sha256))
    c.fail(join(p, "basic_data_sha256"), "64 lower-case hexadecimal digits",
           c.found_text(join(p, "basic_data_sha256"), d.basic_data_sha256));
  if (d.preprocessing_version.empty())
    c.fail(join(p, "preprocessing_version"), "a version text", "an empty text");
  std::set<std::string> names;
  for (const InternalValue& v : d.internal) {
    const std::string vp = join(join(p, "internal"), v.name);
    if (!is_internal_name(v.name))
      c.fail(vp, "a name of letters, digits and '_', starting with a letter (not null)",
             "'" + v.name + "'");
    if (!names.insert(v.name).second) c.fail(vp, "each name once", "'" + v.name + "' again");
    if (v.values.empty()) c.fail(vp, "a number or a sequence of at least one number", "none");
    for (std::size_t i = 0; i < v.values.size(); ++i)
      if (!std::isfinite(v.values[i]))
        c.fail(v.values.size() == 1 ? vp : at(vp, i), "a finite number",
               format_number(v.values[i]));
  }
}

// ---------------------------------------------------------------------------------------------
// reading pass: YAML to typed data, checking structure, types and units

class Reader {
 public:
  explicit Reader(Spots& spots) : spots_(spots) {}

  void note(const YamlValue& v) {
    spots_[v.key_path()] = Spot{v.where(), v.is_scalar() ? v.node().Scalar() : std::string()};
  }
  void note_key(const std::string& path, const YAML::Mark& mark, const std::string& file) {
    spots_[path] = Spot{location_of(mark, file), std::string()};
  }

  // a map with a fixed set of keys; unknown keys are reported before a missing one, so that a
  // misspelt required key gets its did-you-mean rather than "missing"
  YamlMap map(const YamlValue& v, std::initializer_list<const char*> keys) {
    note(v);
    YamlMap m(v);
    for (const char* k : keys) m.allow(k);
    m.finish();
    return m;
  }
  double quantity(const YamlValue& v, Dim d) {
    note(v);
    return v.quantity(d);
  }
  std::vector<double> quantities(const YamlValue& v, Dim d) {
    note(v);
    std::vector<double> out;
    for (const auto& item : v.items()) out.push_back(quantity(item, d));
    return out;
  }
  double number(const YamlValue& v) {
    note(v);
    return v.number();
  }
  std::string text(const YamlValue& v) {
    note(v);
    return v.string();
  }
  long integer(const YamlValue& v, long lo, long hi) {
    note(v);
    return v.integer(lo, hi);
  }
  std::string choice(const YamlValue& v, const std::vector<std::string>& choices) {
    note(v);
    return v.choice(choices);
  }
  bool boolean(const YamlValue& v) {
    note(v);
    return v.boolean();
  }
  SourceLocation where(const std::string& path) const {
    auto it = spots_.find(path);
    return it == spots_.end() ? SourceLocation{} : it->second.where;
  }
  std::optional<std::string> opt_text(YamlMap& m, const char* key) {
    if (auto v = m.optional(key)) return text(*v);
    return std::nullopt;
  }

 private:
  Spots& spots_;
};

Identification read_identification(Reader& r, const YamlValue& v) {
  YamlMap m = r.map(v, {"size", "name", "manufacturer"});
  Identification id;
  id.size = r.text(m.required("size"));
  id.name = r.opt_text(m, "name");
  id.manufacturer = r.opt_text(m, "manufacturer");
  return id;
}

Geometry read_geometry(Reader& r, const YamlValue& v, const Identification& id,
                       std::vector<std::string>& defaulted) {
  YamlMap m = r.map(v, {"rolling_circumference", "overall_diameter", "section_width",
                        "rim_diameter", "rim_width", "tread_width", "tread_depth",
                        "cap_base_height", "belt_profile"});
  Geometry g;
  g.rolling_circumference = r.quantity(m.required("rolling_circumference"), Dim::kLength);

  // diameter and width default to the nominal values of the size designation
  const auto od = m.optional("overall_diameter");
  const auto sw = m.optional("section_width");
  if (!od || !sw) {
    // the size was read as text; parse it here (at its own location) only when needed
    const TireSize size = parse_tire_size(id.size, r.where("identification.size"),
                                          "identification.size");
    if (!od) {
      g.overall_diameter = size.overall_diameter_m();
      defaulted.push_back("geometry.overall_diameter");
    }
    if (!sw) {
      g.section_width = size.section_width_m();
      defaulted.push_back("geometry.section_width");
    }
  }
  if (od) g.overall_diameter = r.quantity(*od, Dim::kLength);
  if (sw) g.section_width = r.quantity(*sw, Dim::kLength);

  g.rim_diameter = r.quantity(m.required("rim_diameter"), Dim::kLength);
  g.rim_width = r.quantity(m.required("rim_width"), Dim::kLength);
  g.tread_width = r.quantity(m.required("tread_width"), Dim::kLength);
  const YamlValue depth = m.required("tread_depth");
  if (depth.is_map()) {
    YamlMap t = r.map(depth, {"y", "depth"});
    TreadDepthProfile p;
    p.y = r.quantities(t.required("y"), Dim::kLength);
    p.depth = r.quantities(t.required("depth"), Dim::kLength);
    g.tread_depth = std::move(p);
  } else {
    g.tread_depth = r.quantity(depth, Dim::kLength);
  }
  g.cap_base_height = r.quantity(m.required("cap_base_height"), Dim::kLength);
  if (auto b = m.optional("belt_profile")) {
    YamlMap t = r.map(*b, {"y", "drop"});
    BeltProfile p;
    p.y = r.quantities(t.required("y"), Dim::kLength);
    p.drop = r.quantities(t.required("drop"), Dim::kLength);
    g.belt_profile = std::move(p);
  }
  return g;
}

Mass read_mass(Reader& r, const YamlValue& v, std::vector<std::string>& defaulted) {
  YamlMap m = r.map(v, {"total", "belt_fraction"});
  Mass mass;
  mass.total = r.quantity(m.required("total"), Dim::kMass);
  if (auto b = m.optional("belt_fraction"))
    mass.belt_fraction = r.quantity(*b, Dim::kDimensionless);
  else
    defaulted.push_back("mass.belt_fraction");
  return mass;
}

Tread read_tread(Reader& r, const YamlValue& v, std::vector<std::string>& defaulted) {
  YamlMap m = r.map(v, {"rubber_modulus", "net_to_gross", "rubber_loss_factor",
                        "compression_progression"});
  Tread t;
  t.rubber_modulus = r.quantity(m.required("rubber_modulus"), Dim::kPressure);
  t.net_to_gross = r.quantity(m.required("net_to_gross"), Dim::kDimensionless);
  if (auto l = m.optional("rubber_loss_factor"))
    t.rubber_loss_factor = r.quantity(*l, Dim::kDimensionless);
  else
    defaulted.push_back("tread.rubber_loss_factor");
  // absent: the linear column of the files written before the item existed (not an assumption
  // about the tire, so not listed as defaulted)
  if (auto b = m.optional("compression_progression"))
    t.compression_progression = r.quantity(*b, Dim::kDimensionless);
  return t;
}

Friction read_friction(Reader& r, const YamlValue& v) {
  YamlMap m = r.map(v, {"adhesion", "sliding"});
  Friction f;
  const YamlValue a = m.required("adhesion");
  if (a.is_map()) {
    YamlMap t = r.map(a, {"contact_pressure", "mu"});
    AdhesionTable table;
    table.contact_pressure = r.quantities(t.required("contact_pressure"), Dim::kPressure);
    table.mu = r.quantities(t.required("mu"), Dim::kDimensionless);
    f.adhesion = std::move(table);
  } else {
    f.adhesion = r.quantity(a, Dim::kDimensionless);
  }
  YamlMap s = r.map(m.required("sliding"), {"sliding_speed", "mu"});
  f.sliding.sliding_speed = r.quantities(s.required("sliding_speed"), Dim::kSpeed);
  f.sliding.mu = r.quantities(s.required("mu"), Dim::kDimensionless);
  return f;
}

// a present list must hold at least one entry: an empty one is more likely a mistake than intent
std::vector<YamlValue> non_empty_items(Reader& r, const YamlValue& v, const char* what) {
  r.note(v);
  std::vector<YamlValue> items = v.items();
  if (items.empty()) v.fail(std::string("at least one ") + what, "an empty sequence");
  return items;
}

std::vector<ModalDataSet> read_modal(Reader& r, const YamlValue& v) {
  std::vector<ModalDataSet> out;
  for (const YamlValue& item : non_empty_items(r, v, "modal data set")) {
    YamlMap m = r.map(item, {"pressure", "modes"});
    ModalDataSet set;
    set.pressure = r.quantity(m.required("pressure"), Dim::kPressure);
    const YamlValue modes = m.required("modes");
    r.note(modes);
    YamlMap mm(modes);  // rejects duplicate mode names
    for (auto it = modes.node().begin(); it != modes.node().end(); ++it) {
      Mode mode;
      mode.name = it->first.Scalar();
      YamlMap f = r.map(mm.required(mode.name), {"frequency", "damping_ratio"});
      mode.frequency = r.quantity(f.required("frequency"), Dim::kFrequency);
      mode.damping_ratio = r.quantity(f.required("damping_ratio"), Dim::kDimensionless);
      // a bad name is reported at the name itself
      r.note_key(join(modes.key_path(), mode.name), it->first.Mark(), modes.file());
      set.modes.push_back(std::move(mode));
    }
    out.push_back(std::move(set));
  }
  return out;
}

ForceDeflection read_curve(Reader& r, YamlMap& m) {
  ForceDeflection c;
  c.deflection = r.quantities(m.required("deflection"), Dim::kLength);
  c.fz = r.quantities(m.required("fz"), Dim::kForce);
  return c;
}

Cleat read_cleat(Reader& r, const YamlValue& v) {
  YamlMap m = r.map(v, {"width", "height", "profile", "edge"});
  Cleat c;
  c.width = r.quantity(m.required("width"), Dim::kLength);
  c.height = r.quantity(m.required("height"), Dim::kLength);
  const std::string p = r.choice(m.required("profile"), {"rect", "trapezoid", "round"});
  c.profile = p == "rect" ? CleatProfile::kRect
              : p == "trapezoid" ? CleatProfile::kTrapezoid
                                 : CleatProfile::kRound;
  if (auto e = m.optional("edge")) c.edge = r.quantity(*e, Dim::kLength);
  return c;
}

std::vector<StaticDataSet> read_static(Reader& r, const YamlValue& v) {
  std::vector<StaticDataSet> out;
  for (const YamlValue& item : non_empty_items(r, v, "static data set")) {
    YamlMap m = r.map(item, {"pressure", "flat", "cleat_transversal", "cleat_longitudinal",
                             "camber_flat", "camber_cleat", "rolling", "lateral_stiffness",
                             "longitudinal_stiffness", "torsional_stiffness", "footprint"});
    StaticDataSet s;
    s.pressure = r.quantity(m.required("pressure"), Dim::kPressure);
    if (auto f = m.optional("flat")) {
      YamlMap fm = r.map(*f, {"deflection", "fz"});
      s.flat = read_curve(r, fm);
    }
    for (const char* key : {"cleat_transversal", "cleat_longitudinal"}) {
      auto c = m.optional(key);
      if (!c) continue;
      YamlMap cm = r.map(*c, {"cleat", "deflection", "fz"});
      CleatCase cc;
      cc.cleat = read_cleat(r, cm.required("cleat"));
      cc.curve = read_curve(r, cm);
      (std::string(key) == "cleat_transversal" ? s.cleat_transversal : s.cleat_longitudinal) = cc;
    }
    if (auto c = m.optional("camber_flat")) {
      YamlMap cm = r.map(*c, {"camber", "deflection", "fz"});
      CamberFlatCase cc;
      cc.camber = r.quantity(cm.required("camber"), Dim::kAngle);
      cc.curve = read_curve(r, cm);
      s.camber_flat = std::move(cc);
    }
    if (auto c = m.optional("camber_cleat")) {
      YamlMap cm = r.map(*c, {"camber", "cleat", "deflection", "fz"});
      CamberCleatCase cc;
      cc.camber = r.quantity(cm.required("camber"), Dim::kAngle);
      cc.cleat = read_cleat(r, cm.required("cleat"));
      cc.curve = read_curve(r, cm);
      s.camber_cleat = std::move(cc);
    }
    if (auto rl = m.optional("rolling")) {
      for (const YamlValue& ri : non_empty_items(r, *rl, "rolling case")) {
        YamlMap rm = r.map(ri, {"speed", "deflection", "fz"});
        RollingCase rc;
        rc.speed = r.quantity(rm.required("speed"), Dim::kSpeed);
        rc.curve = read_curve(r, rm);
        s.rolling.push_back(std::move(rc));
      }
    }
    if (auto k = m.optional("lateral_stiffness"))
      s.lateral_stiffness = r.quantity(*k, Dim::kStiffness);
    if (auto k = m.optional("longitudinal_stiffness"))
      s.longitudinal_stiffness = r.quantity(*k, Dim::kStiffness);
    if (auto k = m.optional("torsional_stiffness"))
      s.torsional_stiffness = r.quantity(*k, Dim::kRotationalStiffness);
    if (auto f = m.optional("footprint")) {
      YamlMap fm = r.map(*f, {"length", "width"});
      s.footprint = Footprint{r.quantity(fm.required("length"), Dim::kLength),
                              r.quantity(fm.required("width"), Dim::kLength)};
    }
    out.push_back(std::move(s));
  }
  return out;
}

Operating read_operating(Reader& r, const YamlValue& v) {
  YamlMap m = r.map(v, {"nominal_pressure", "nominal_load", "ambient_temperature"});
  Operating o;
  o.nominal_pressure = r.quantity(m.required("nominal_pressure"), Dim::kPressure);
  o.nominal_load = r.quantity(m.required("nominal_load"), Dim::kForce);
  if (auto t = m.optional("ambient_temperature"))
    o.ambient_temperature = r.quantity(*t, Dim::kTemperature);
  return o;
}

Discretization read_discretization(Reader& r, const YamlValue& v) {
  YamlMap m = r.map(v, {"belt_segments", "contact_lines", "contact_spacing", "contact_placement",
                        "random_seed", "max_rim_rotation_per_step", "contact_subpoints"});
  Discretization z;
  // integers are bounded here already: they must fit their field
  if (auto x = m.optional("belt_segments"))
    z.belt_segments = static_cast<int>(r.integer(*x, kMinBeltSegments, kMaxBeltSegments));
  if (auto x = m.optional("contact_lines"))
    z.contact_lines = static_cast<int>(r.integer(*x, kMinContactLines, kMaxContactLines));
  if (auto x = m.optional("contact_spacing")) z.contact_spacing = r.quantity(*x, Dim::kLength);
  if (auto x = m.optional("contact_placement"))
    z.contact_placement = r.choice(*x, {"parallel", "random"}) == "parallel"
                              ? ContactPlacement::kParallel
                              : ContactPlacement::kRandom;
  if (auto x = m.optional("random_seed")) z.random_seed = r.integer(*x, 0, kMaxSeed);
  if (auto x = m.optional("max_rim_rotation_per_step"))
    z.max_rim_rotation_per_step = r.quantity(*x, Dim::kAngle);
  if (auto x = m.optional("contact_subpoints"))
    z.contact_subpoints = static_cast<int>(r.integer(*x, 1, kMaxContactSubpoints));
  return z;
}

Provenance read_provenance(Reader& r, const YamlValue& v) {
  YamlMap m = r.map(v, {"tool", "version", "date", "inputs", "assumed", "notes"});
  Provenance p;
  p.tool = r.opt_text(m, "tool");
  p.version = r.opt_text(m, "version");
  p.date = r.opt_text(m, "date");
  if (auto in = m.optional("inputs")) {
    r.note(*in);
    for (const YamlValue& item : in->items()) {
      YamlMap im = r.map(item, {"path", "sha256"});
      ProvenanceInput pi;
      pi.path = r.text(im.required("path"));
      pi.sha256 = r.text(im.required("sha256"));
      p.inputs.push_back(std::move(pi));
    }
  }
  if (auto as = m.optional("assumed")) {
    r.note(*as);
    for (const YamlValue& item : as->items()) p.assumed.push_back(r.text(item));
  }
  p.notes = r.opt_text(m, "notes");
  return p;
}

TireData read_basic(Reader& r, const YamlValue& doc) {
  if (!doc.is_map())
    doc.fail("the basic data: a map with schema_version, identification, geometry, ...");
  // the version first: a file of another version is reported as such, not as unknown keys
  r.note(doc);
  YamlMap m(doc);
  const YamlValue version = m.required("schema_version");
  r.note(version);
  if (!version.is_scalar() || version.node().Scalar() != std::to_string(kTireDataSchemaVersion))
    version.fail("schema version " + std::to_string(kTireDataSchemaVersion) +
                 " (the only version this build reads)");
  for (const char* k : {"identification", "geometry", "mass", "tread", "friction", "modal",
                        "static", "operating", "discretization", "provenance"})
    m.allow(k);
  m.finish();

  TireData t;
  std::vector<std::string> defaulted;
  t.identification = read_identification(r, m.required("identification"));
  t.geometry = read_geometry(r, m.required("geometry"), t.identification, defaulted);
  t.mass = read_mass(r, m.required("mass"), defaulted);
  t.tread = read_tread(r, m.required("tread"), defaulted);
  t.friction = read_friction(r, m.required("friction"));
  if (auto x = m.optional("modal")) t.modal = read_modal(r, *x);
  if (auto x = m.optional("static")) t.static_data = read_static(r, *x);
  t.operating = read_operating(r, m.required("operating"));
  if (auto x = m.optional("discretization")) t.discretization = read_discretization(r, *x);
  if (auto x = m.optional("provenance")) t.provenance = read_provenance(r, *x);

  // physical values the file left out are assumptions, and the provenance says so
  for (const std::string& path : defaulted)
    if (std::find(t.provenance.assumed.begin(), t.provenance.assumed.end(), path) ==
        t.provenance.assumed.end())
      t.provenance.assumed.push_back(path);
  return t;
}

PreprocessedData read_preprocessed(Reader& r, const YamlValue& doc) {
  if (!doc.is_map()) doc.fail("the preprocessed data: a map with the key 'preprocessed'");
  YamlMap top = r.map(doc, {"preprocessed"});
  YamlMap m = r.map(top.required("preprocessed"),
                    {"basic_data_sha256", "preprocessing_version", "hand_parameterized",
                     "internal"});
  PreprocessedData d;
  d.basic_data_sha256 = r.text(m.required("basic_data_sha256"));
  d.preprocessing_version = r.text(m.required("preprocessing_version"));
  if (auto h = m.optional("hand_parameterized")) d.hand_parameterized = r.boolean(*h);
  const YamlValue internal = m.required("internal");
  r.note(internal);
  YamlMap im(internal);
  for (auto it = internal.node().begin(); it != internal.node().end(); ++it) {
    InternalValue iv;
    iv.name = it->first.Scalar();
    const YamlValue v = im.required(iv.name);
    if (v.is_sequence()) {
      r.note(v);
      for (const YamlValue& x : v.items()) iv.values.push_back(r.number(x));
    } else {
      iv.values.push_back(r.number(v));
    }
    // a bad name is reported at the name itself
    r.note_key(join(internal.key_path(), iv.name), it->first.Mark(), internal.file());
    d.internal.push_back(std::move(iv));
  }
  return d;
}

// the first tab in a line's leading whitespace, up to line `last_line` (YAML indents with spaces
// only); {0, 0} when there is none
struct LineColumn {
  int line = 0;
  int column = 0;
};
LineColumn first_indenting_tab(std::string_view text, int last_line) {
  int line = 1;
  std::size_t pos = 0;
  while (pos < text.size() && (last_line <= 0 || line <= last_line)) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    for (std::size_t i = pos; i < end && (text[i] == ' ' || text[i] == '\t'); ++i)
      if (text[i] == '\t') return {line, static_cast<int>(i - pos) + 1};
    pos = end + 1;
    ++line;
  }
  return {};
}

}  // namespace

// ---------------------------------------------------------------------------------------------

bool Provenance::empty() const {
  return !tool && !version && !date && inputs.empty() && assumed.empty() && !notes;
}

bool TireDataFile::preprocessed_is_current(std::string_view current_version) const {
  return preprocessed && preprocessed->basic_data_sha256 == basic_sha256 &&
         preprocessed->preprocessing_version == current_version;
}

const char* to_string(CleatProfile p) {
  switch (p) {
    case CleatProfile::kRect: return "rect";
    case CleatProfile::kTrapezoid: return "trapezoid";
    case CleatProfile::kRound: return "round";
  }
  return "rect";
}

std::optional<CleatProfile> parse_cleat_profile(std::string_view name) {
  for (CleatProfile p : {CleatProfile::kRect, CleatProfile::kTrapezoid, CleatProfile::kRound})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

bool is_valid_mode_name(std::string_view name) {
  if (name == "in_plane_rotation" || name == "in_plane_translation" ||
      name == "out_of_plane_translation" || name == "out_of_plane_rotation")
    return true;
  for (std::string_view prefix : {"in_plane_bending_", "out_of_plane_bending_"}) {
    if (!name.starts_with(prefix)) continue;
    const std::string_view n = name.substr(prefix.size());
    // N >= 2, written without a leading zero (so each mode has exactly one name)
    if (n.empty() || n.size() > 4 || n.front() == '0') return false;
    if (!std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; }))
      return false;
    return std::stoi(std::string(n)) >= 2;
  }
  return false;
}

TireDataDocuments split_tire_data_documents(std::string_view text, const std::string& label) {
  TireDataDocuments docs;
  docs.first_end = text.size();
  bool started = false;  // a document has begun: content or a `---` start marker was seen
  std::size_t pos = 0;
  int line = 1;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view l = text.substr(pos, end - pos);
    const bool marker = l.starts_with("---") &&
                        (l.size() == 3 || l[3] == ' ' || l[3] == '\t' || l[3] == '\r');
    if (marker) {
      if (started) {
        if (docs.second_begin != std::string::npos)
          throw InputError(SourceLocation{label, line, 1}, "",
                           "at most two YAML documents (the basic data, then the preprocessed "
                           "data)",
                           "a third document");
        docs.second_begin = pos;
        docs.first_end = pos;
        docs.separator_line = line;
      }
      started = true;
    } else if (!started) {
      // blank lines, comments and directives before the first content belong to no document
      // yet; a `---` after them is the first document's start marker
      const std::size_t first = l.find_first_not_of(" \t\r");
      if (first != std::string_view::npos && l[first] != '#' && l[0] != '%') started = true;
    }
    pos = end + 1;
    ++line;
  }
  return docs;
}

std::string tire_data_hash(std::string_view text) {
  const TireDataDocuments docs = split_tire_data_documents(text, "<text>");
  std::string first(text.substr(0, docs.first_end));
  // a file whose last line has no line feed hashes as if it had one, so that appending a
  // second document (which needs that line feed) keeps the hash
  if (docs.second_begin == std::string::npos && !first.empty() && first.back() != '\n')
    first += '\n';
  return sha256_hex(first);
}

TireDataFile parse_tire_data(const std::string& text, const std::string& label) {
  const TireDataDocuments split = split_tire_data_documents(text, label);
  const std::size_t expected_docs = split.second_begin == std::string::npos ? 1 : 2;

  std::vector<YAML::Node> nodes;
  try {
    nodes = YAML::LoadAll(text);
  } catch (const YAML::ParserException& e) {
    // yaml-cpp reports a tab in the indentation as e.g. "illegal map value"; say what it is
    const SourceLocation at = location_of(e.mark, label);
    if (const auto tab = first_indenting_tab(text, at.line); tab.line > 0)
      throw InputError(SourceLocation{label, tab.line, tab.column}, "",
                       "well-formed YAML (indentation by spaces)", "a tab in the indentation");
    throw InputError(at, "", "well-formed YAML", e.msg);
  }
  if (nodes.empty())
    throw InputError(SourceLocation{label, 1, 1}, "",
                     "the basic data: a map with schema_version, identification, geometry, ...",
                     "an empty file");
  if (nodes.size() > expected_docs)
    // yaml-cpp starts a document after `...` even without `---`; the hash could not tell
    throw InputError(location_of(nodes[expected_docs].Mark(), label), "",
                     "a line '---' before the preprocessed data",
                     "a document without one (after '...')");
  if (nodes.size() < expected_docs || (expected_docs == 2 && nodes[1].IsNull()))
    throw InputError(SourceLocation{label, split.separator_line, 1}, "",
                     "the preprocessed data after '---'", "an empty document");

  auto file = std::make_shared<const std::string>(label);
  Spots spots;
  Reader reader(spots);
  TireDataFile out;
  out.basic = read_basic(reader, YamlValue(nodes[0], file, ""));
  std::optional<PreprocessedData> pre;
  if (nodes.size() == 2) pre = read_preprocessed(reader, YamlValue(nodes[1], file, ""));

  const Checker checker(&spots, label);
  check_basic(out.basic, checker);
  if (pre) check_internal(*pre, checker);
  out.preprocessed = std::move(pre);
  out.basic_sha256 = tire_data_hash(text);
  return out;
}

TireDataFile load_tire_data_file(const std::string& path) {
  return parse_tire_data(read_text_file(path), path);
}

void check_tire_data(const TireData& data) { check_basic(data, Checker(nullptr, "<data>")); }

void check_preprocessed(const PreprocessedData& data) {
  check_internal(data, Checker(nullptr, "<data>"));
}

}  // namespace ftire
