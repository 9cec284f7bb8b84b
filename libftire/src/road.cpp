#include "ftire/road.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "ftire/error.h"
#include "ftire/units.h"
#include "ftire/yaml_reader.h"

namespace ftire {

Road::~Road() = default;

double Road::height(double x, double y, double t) const { return sample(x, y, t).height_m; }

double Road::max_height(double, double, double, double, double) const {
  return std::numeric_limits<double>::infinity();
}

double Road::min_height(double, double, double, double, double) const {
  return -std::numeric_limits<double>::infinity();
}

RoadPlane tangent_plane(const Road& road, double x, double y, double t, double spacing_m) {
  assert(spacing_m > 0.0);
  const double s = spacing_m;
  const double hs = 0.5 * std::sqrt(3.0) * s;
  // corners of an equilateral triangle centred on (x, y), counter-clockwise seen from above
  const Eigen::Vector3d p0(x + s, y, road.height(x + s, y, t));
  const Eigen::Vector3d p1(x - 0.5 * s, y + hs, road.height(x - 0.5 * s, y + hs, t));
  const Eigen::Vector3d p2(x - 0.5 * s, y - hs, road.height(x - 0.5 * s, y - hs, t));
  // counter-clockwise order makes n_z = 3 s hs > 0: the normal points up
  const Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
  RoadPlane plane;
  plane.normal = n.normalized();
  // (x, y) is the centroid, where a plane's height is the mean of the corner heights
  plane.height_m = (p0.z() + p1.z() + p2.z()) / 3.0;
  return plane;
}

// --- flat ----------------------------------------------------------------------------------

FlatRoad::FlatRoad(double height_m, double friction_scale)
    : height_m_(height_m), friction_scale_(friction_scale) {
  if (!std::isfinite(height_m))
    throw InputError(SourceLocation{}, "road.height", "a finite height [m]", format_number(height_m));
  if (!(friction_scale >= 0.0) || !std::isfinite(friction_scale))
    throw InputError(SourceLocation{}, "road.friction_scale", "a finite friction scale >= 0",
                     format_number(friction_scale));
}

RoadSample FlatRoad::sample(double, double, double) const {
  RoadSample r;
  r.height_m = height_m_;
  r.friction_scale = friction_scale_;
  return r;
}

double FlatRoad::height(double, double, double) const { return height_m_; }

double FlatRoad::max_height(double, double, double, double, double) const { return height_m_; }

double FlatRoad::min_height(double, double, double, double, double) const { return height_m_; }

// --- cleat ---------------------------------------------------------------------------------

std::optional<CleatSpecIssue> check_cleat_spec(const CleatSpec& s) {
  auto issue = [](const char* field, std::string expected, double found) {
    return std::optional<CleatSpecIssue>(CleatSpecIssue{field, std::move(expected), format_number(found)});
  };
  const Cleat& c = s.cleat;
  if (!std::isfinite(c.width) || !(c.width > 0.0)) return issue("width", "a width > 0 m", c.width);
  if (!std::isfinite(c.height) || !(c.height > 0.0)) return issue("height", "a height > 0 m", c.height);
  if (!std::isfinite(c.edge) || !(c.edge >= 0.0)) return issue("edge", "an edge >= 0 m", c.edge);
  if (c.profile != CleatProfile::kRect && c.edge > 0.5 * c.width)
    return issue("edge", "an edge of at most half the width (" + format_number(0.5 * c.width) + " m)",
                 c.edge);
  if (c.profile == CleatProfile::kRound && c.edge > c.height)
    return issue("edge", "a rounding radius of at most the height (" + format_number(c.height) + " m)",
                 c.edge);
  if (!std::isfinite(s.angle_rad)) return issue("angle", "a finite angle", s.angle_rad);
  if (!std::isfinite(s.x_m)) return issue("x", "a finite position", s.x_m);
  if (!std::isfinite(s.y_m)) return issue("y", "a finite position", s.y_m);
  if (s.length_m && (!std::isfinite(*s.length_m) || !(*s.length_m > 0.0)))
    return issue("length", "a length > 0 m", *s.length_m);
  if (!std::isfinite(s.friction_scale) || !(s.friction_scale >= 0.0))
    return issue("friction", "a friction scale >= 0", s.friction_scale);
  return std::nullopt;
}

CleatRoad::CleatRoad(const CleatSpec& spec) : spec_(spec) {
  if (auto issue = check_cleat_spec(spec))
    throw InputError(SourceLocation{}, "cleat." + issue->field, issue->expected, issue->found);
  if (spec_.cleat.profile == CleatProfile::kRect) spec_.cleat.edge = 0.0;
  cos_a_ = std::cos(spec.angle_rad);
  sin_a_ = std::sin(spec.angle_rad);
  // cos(pi/2) is 6e-17, not 0: snap so that a longitudinal bar's edges lie exactly at its y
  if (std::abs(cos_a_) < 1e-15) cos_a_ = 0.0;
  if (std::abs(sin_a_) < 1e-15) sin_a_ = 0.0;
}

bool CleatRoad::across(double x, double y, double* u) const {
  const double dx = x - spec_.x_m, dy = y - spec_.y_m;
  *u = dx * cos_a_ + dy * sin_a_;
  if (!spec_.length_m) return true;
  const double s = -dx * sin_a_ + dy * cos_a_;
  return std::abs(s) <= 0.5 * *spec_.length_m;
}

double CleatRoad::profile(double u, double* n_u, double* n_z) const {
  const double b = 0.5 * spec_.cleat.width, H = spec_.cleat.height, e = spec_.cleat.edge;
  const double a = std::abs(u);
  const double side = u < 0.0 ? -1.0 : 1.0;
  double z = 0.0, nu = 0.0, nz = 1.0;
  if (a > b) {
    z = 0.0;  // the road plane beside the bar
  } else if (a <= b - e || e == 0.0) {
    z = H;  // plateau (and all of a rect bar)
  } else if (spec_.cleat.profile == CleatProfile::kTrapezoid) {
    // flank z = H (b - a) / e; normal of z = f(a) is (-f', 1) / |.| with -f' = H / e
    const double g = H / e;
    z = H * (b - a) / e;
    const double inv = 1.0 / std::sqrt(1.0 + g * g);
    nu = side * g * inv;
    nz = inv;
  } else {
    // rounded corner: circle of radius e about (b - e, H - e); its normal is radial
    const double d = a - (b - e);
    const double root = std::sqrt(std::max(0.0, e * e - d * d));
    z = H - e + root;
    nu = side * d / e;
    nz = root / e;
  }
  if (n_u) *n_u = nu;
  if (n_z) *n_z = nz;
  return z;
}

RoadSample CleatRoad::sample(double x, double y, double) const {
  RoadSample r;
  r.friction_scale = spec_.friction_scale;
  double u = 0.0;
  if (!across(x, y, &u)) return r;
  double nu = 0.0, nz = 1.0;
  r.height_m = profile(u, &nu, &nz);
  // the (u, z) normal turned into the road frame: u runs along c = (cos a, sin a)
  r.normal = Eigen::Vector3d(nu * cos_a_, nu * sin_a_, nz);
  return r;
}

double CleatRoad::height(double x, double y, double) const {
  double u = 0.0;
  if (!across(x, y, &u)) return 0.0;
  return profile(u, nullptr, nullptr);
}

double CleatRoad::max_height(double x0, double x1, double y0, double y1, double) const {
  // the box's extent across (u) and along (s) the bar: linear functions over a box take their
  // extremes at the corners
  const std::array<double, 2> xs{x0 - spec_.x_m, x1 - spec_.x_m}, ys{y0 - spec_.y_m, y1 - spec_.y_m};
  double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo, s_lo = u_lo, s_hi = -u_lo;
  for (double dx : xs)
    for (double dy : ys) {
      const double u = dx * cos_a_ + dy * sin_a_, s = -dx * sin_a_ + dy * cos_a_;
      u_lo = std::min(u_lo, u), u_hi = std::max(u_hi, u);
      s_lo = std::min(s_lo, s), s_hi = std::max(s_hi, s);
    }
  const double b = 0.5 * spec_.cleat.width;
  if (u_hi < -b || u_lo > b) return 0.0;
  if (spec_.length_m && (s_hi < -0.5 * *spec_.length_m || s_lo > 0.5 * *spec_.length_m)) return 0.0;
  // f is even and non-increasing in |u|: its maximum over [u_lo, u_hi] is at the point nearest
  // u = 0. Every u of the interval is reached inside the box (a convex set), so for an infinite
  // bar this is exact; a finite one may reach fewer.
  return profile(std::clamp(0.0, u_lo, u_hi), nullptr, nullptr);
}

double CleatRoad::min_height(double, double, double, double, double) const { return 0.0; }

// --- the SPEC parser -----------------------------------------------------------------------

namespace {

// built piece by piece: GCC 12 warns falsely (-Wrestrict) on "'" + std::string(s) + "'"
std::string in_quotes(std::string_view s) {
  std::string q;
  q.reserve(s.size() + 2);
  q.push_back('\'');
  q.append(s);
  q.push_back('\'');
  return q;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// one piece of the spec text and the 1-based column where it starts
struct Piece {
  std::string_view text;
  int column = 1;
};

class SpecParser {
 public:
  SpecParser(std::string_view spec, const std::string& label) : spec_(spec), label_(label) {}

  [[noreturn]] void fail(int column, const std::string& key, const std::string& expected,
                         const std::string& found) const {
    throw InputError(SourceLocation{label_, 1, column}, key, expected, found);
  }

  // a size: a plain number in mm or a number with a length unit
  double size(Piece p, const std::string& key) const {
    const std::string expected =
        "the " + key + " in mm such as '20' (or with a unit such as '20mm' or '0.8in')";
    const std::string_view t = trim(p.text);
    if (t.empty()) fail(p.column, key, expected, "nothing");
    double v = 0.0;
    if (auto n = parse_number(t)) {
      v = *n * 1e-3;
    } else {
      QuantityParse q = parse_quantity(t, Dimension::kLength);
      if (!q.value_si) fail(p.column, key, expected, q.error);
      v = *q.value_si;
    }
    if (!std::isfinite(v)) fail(p.column, key, "a finite " + key, in_quotes(t));
    return v;
  }

  // an option value of dimension d; a unit is required, since a plain number is ambiguous here
  double quantity(Piece p, const std::string& key, Dimension d, const char* example) const {
    const std::string name = dimension_name(d);
    const bool vowel = name.find_first_of("aeiou") == 0;
    const std::string expected = (vowel ? "an " : "a ") + name + " with a unit, such as '" + example + "'";
    const std::string_view t = trim(p.text);
    if (t.empty()) fail(p.column, key, expected, "nothing");
    if (parse_number(t)) fail(p.column, key, expected, in_quotes(t) + " without a unit");
    QuantityParse q = parse_quantity(t, d);
    if (!q.value_si) fail(p.column, key, expected, q.error);
    if (!std::isfinite(*q.value_si)) fail(p.column, key, "a finite " + std::string(dimension_name(d)), in_quotes(t));
    return *q.value_si;
  }

  CleatSpec parse() {
    if (trim(spec_).empty())
      fail(1, "", "a cleat SPEC 'WxH[:key=value...]' such as '20x20' or '20x10:angle=45deg'",
           "an empty text");
    std::vector<Piece> pieces;
    size_t start = 0;
    for (;;) {
      const size_t colon = spec_.find(':', start);
      const size_t end = colon == std::string_view::npos ? spec_.size() : colon;
      pieces.push_back({spec_.substr(start, end - start), static_cast<int>(start) + 1});
      if (colon == std::string_view::npos) break;
      start = colon + 1;
    }

    CleatSpec s;
    // the size: W x H
    const Piece wh = pieces.front();
    const size_t x = wh.text.find('x');
    if (x == std::string_view::npos)
      fail(wh.column, "", "a size 'WxH' in mm (width x height) such as '20x20'", in_quotes(wh.text));
    const Piece w{wh.text.substr(0, x), wh.column};
    const Piece h{wh.text.substr(x + 1), wh.column + static_cast<int>(x) + 1};
    s.cleat.width = size(w, "width");
    s.cleat.height = size(h, "height");
    columns_[0] = w.column;
    columns_[1] = h.column;

    // the options
    static const std::vector<std::string> kKeys{"angle", "profile", "edge", "x", "y", "length", "friction"};
    std::vector<std::string> seen;
    bool edge_given = false;
    for (size_t i = 1; i < pieces.size(); ++i) {
      const Piece& p = pieces[i];
      if (trim(p.text).empty())
        fail(p.column, "", "an option 'key=value' after ':'", "nothing");
      const size_t eq = p.text.find('=');
      if (eq == std::string_view::npos)
        fail(p.column, "", "an option 'key=value' such as 'angle=45deg'", in_quotes(p.text));
      const std::string key(trim(p.text.substr(0, eq)));
      const Piece value{p.text.substr(eq + 1), p.column + static_cast<int>(eq) + 1};
      if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end()) {
        std::string best;
        int best_d = 3;  // suggest only near misses
        for (const auto& k : kKeys)
          if (int d = edit_distance(key, k); d < best_d) best_d = d, best = k;
        std::string found = "the unknown option " + in_quotes(key);
        if (!best.empty()) found += " (did you mean '" + best + "'?)";
        fail(p.column, key, "one of the options angle, profile, edge, x, y, length, friction", found);
      }
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        fail(p.column, key, "each option at most once", "a second " + in_quotes(key));
      seen.push_back(key);
      column(key) = value.column;

      if (key == "angle") {
        s.angle_rad = quantity(value, key, Dimension::kAngle, "45deg");
      } else if (key == "profile") {
        const std::string_view v = trim(value.text);
        if (v == "rect") s.cleat.profile = CleatProfile::kRect;
        else if (v == "trapezoid") s.cleat.profile = CleatProfile::kTrapezoid;
        else if (v == "round") s.cleat.profile = CleatProfile::kRound;
        else fail(value.column, key, "one of rect, trapezoid, round", in_quotes(v));
      } else if (key == "edge") {
        s.cleat.edge = quantity(value, key, Dimension::kLength, "2mm");
        edge_given = true;
      } else if (key == "x") {
        s.x_m = quantity(value, key, Dimension::kLength, "0.5m");
      } else if (key == "y") {
        s.y_m = quantity(value, key, Dimension::kLength, "0m");
      } else if (key == "length") {
        s.length_m = quantity(value, key, Dimension::kLength, "0.3m");
      } else {  // friction
        const std::string_view v = trim(value.text);
        auto n = parse_number(v);
        if (!n) fail(value.column, key, "a friction scale, a plain number >= 0 such as '0.8'", in_quotes(v));
        s.friction_scale = *n;
      }
    }

    // the rules, reported where the offending value was written
    if (auto issue = check_cleat_spec(s)) {
      const std::string& f = issue->field;
      fail(column(f), f, issue->expected,
           in_quotes(trim(f == "width" ? w.text : f == "height" ? h.text : value_text(f, pieces))));
    }
    if (edge_given && s.cleat.profile == CleatProfile::kRect && s.cleat.edge > 0.0)
      fail(column("edge"), "edge",
           "an edge only with profile=trapezoid (chamfer width) or profile=round (radius)",
           "an edge on a rect cleat, which has sharp edges");
    return s;
  }

 private:
  int& column(const std::string& key) {
    static const std::vector<std::string> kFields{"width", "height", "angle", "profile", "edge",
                                                  "x",     "y",      "length", "friction"};
    const auto it = std::find(kFields.begin(), kFields.end(), key);
    assert(it != kFields.end());
    return columns_[static_cast<size_t>(it - kFields.begin())];
  }

  // the text written after "key=" (for 'found' texts of broken rules)
  static std::string_view value_text(const std::string& key, const std::vector<Piece>& pieces) {
    for (size_t i = 1; i < pieces.size(); ++i) {
      const size_t eq = pieces[i].text.find('=');
      if (trim(pieces[i].text.substr(0, eq)) == key) return pieces[i].text.substr(eq + 1);
    }
    return {};
  }

  std::string_view spec_;
  const std::string& label_;
  std::array<int, 9> columns_{1, 1, 1, 1, 1, 1, 1, 1, 1};
};

// --- the road YAML file --------------------------------------------------------------------

const std::vector<std::string>& road_types() {
  static const std::vector<std::string> kTypes{"flat", "cleat", "plank", "pothole", "sine",
                                               "step", "drum", "four_post", "grid"};
  return kTypes;
}

// the keys each road type allows, in the order the docs list them
const std::vector<std::string>& road_keys(const std::string& type) {
  static const std::vector<std::pair<std::string, std::vector<std::string>>> kKeys{
      {"flat", {"height", "friction_scale"}},
      {"cleat", {"width", "height", "profile", "edge", "angle", "x", "y", "length", "friction_scale"}},
      {"plank", {"height", "length", "ramp", "x", "y", "angle", "friction_scale"}},
      {"pothole", {"depth", "length", "width", "x", "y", "chamfer", "friction_scale"}},
      {"sine", {"amplitude", "wavelength", "x", "waves", "wavelength_y", "y", "friction_scale"}},
      {"step", {"height", "x", "ramp", "friction_scale"}},
      {"drum", {"radius", "surface_speed", "x", "cleats", "friction_scale"}},
      {"four_post", {"amplitude", "frequency", "offset", "phase", "table", "friction_scale"}},
      {"grid", {"file", "outside", "friction_scale"}}};
  for (const auto& [t, keys] : kKeys)
    if (t == type) return keys;
  assert(false);
  return kKeys.front().second;
}

CleatProfile read_profile(const YamlValue& v) {
  const std::string p = v.choice({"rect", "trapezoid", "round"});
  return p == "rect" ? CleatProfile::kRect : p == "trapezoid" ? CleatProfile::kTrapezoid : CleatProfile::kRound;
}

// reads the values of one road map and remembers where each stands, so that a broken rule
// (a RoadSpecIssue, whose field is the value's key path) is reported at its value
class RoadKeys {
 public:
  RoadKeys(YamlMap& map, const YamlValue& root) : map_(map), root_(root) {}

  std::optional<YamlValue> get(const std::string& key) { return keep(map_.optional(key)); }
  YamlValue need(const std::string& key) { return *keep(map_.required(key)); }
  std::optional<YamlValue> keep(std::optional<YamlValue> v) {
    if (v) at_.insert_or_assign(v->key_path(), *v);
    return v;
  }

  // an optional quantity into `out` (which keeps its default when the key is absent)
  void read(const std::string& key, Dimension d, double* out) {
    if (auto v = get(key)) *out = v->quantity(d);
  }
  double required(const std::string& key, Dimension d) { return need(key).quantity(d); }

  [[noreturn]] void fail(const RoadSpecIssue& issue) const {
    const auto it = at_.find(issue.field);
    if (it != at_.end()) it->second.fail(issue.expected, it->second.describe());
    // a rule broken by a default: report it at the road's map
    throw InputError(root_.where(), issue.field, issue.expected, issue.found);
  }
  void check(const std::optional<RoadSpecIssue>& issue) const {
    if (issue) fail(*issue);
  }

 private:
  YamlMap& map_;
  const YamlValue& root_;
  std::map<std::string, YamlValue> at_;
};

// a grid's `file:` relative to the road file's folder, made absolute so that the spec names the
// same file from wherever it is used or written again
std::string resolve_next_to(const std::string& file, const std::string& road_file) {
  namespace fs = std::filesystem;
  fs::path p(file);
  if (p.is_relative()) p = fs::path(road_file).parent_path() / p;
  return fs::absolute(p).lexically_normal().string();
}

RoadSpec read_road_value(const YamlValue& root) {
  if (!root.is_map())
    root.fail("a road: a map with 'type:' one of flat, cleat, plank, pothole, sine, step, drum, four_post, grid");
  YamlMap m(root);
  const std::string type = m.required("type").choice(road_types());
  // unknown keys first, so that a misspelt required key is reported as misspelt, not missing
  for (const auto& k : road_keys(type)) m.allow(k);
  m.finish();
  RoadKeys keys(m, root);

  if (type == "flat") {
    FlatRoadSpec f;
    if (auto v = m.optional("height")) f.height_m = v->quantity(Dimension::kLength);
    if (auto v = m.optional("friction_scale"))
      f.friction_scale = v->quantity(Dimension::kDimensionless, Range::non_negative());
    return f;
  }

  if (type == "cleat") {
    CleatSpec s;
    const YamlValue width = m.required("width");
    const YamlValue height = m.required("height");
    s.cleat.width = width.quantity(Dimension::kLength);
    s.cleat.height = height.quantity(Dimension::kLength);
    if (auto v = m.optional("profile")) s.cleat.profile = read_profile(*v);
    const std::optional<YamlValue> edge = m.optional("edge");
    if (edge) s.cleat.edge = edge->quantity(Dimension::kLength);
    if (auto v = m.optional("angle")) s.angle_rad = v->quantity(Dimension::kAngle);
    if (auto v = m.optional("x")) s.x_m = v->quantity(Dimension::kLength);
    if (auto v = m.optional("y")) s.y_m = v->quantity(Dimension::kLength);
    const std::optional<YamlValue> length = m.optional("length");
    if (length) s.length_m = length->quantity(Dimension::kLength);
    const std::optional<YamlValue> friction = m.optional("friction_scale");
    if (friction) s.friction_scale = friction->quantity(Dimension::kDimensionless);

    if (auto issue = check_cleat_spec(s)) {
      const std::string& f = issue->field;
      // the loader's quantities are finite, so only these fields can break a rule here
      const YamlValue* at = f == "width" ? &width : f == "height" ? &height : &root;
      if (f == "edge" && edge) at = &*edge;
      if (f == "length" && length) at = &*length;
      if (f == "friction" && friction) at = &*friction;
      at->fail(issue->expected, at->describe());
    }
    if (edge && s.cleat.profile == CleatProfile::kRect && s.cleat.edge > 0.0)
      edge->fail("an edge only with profile trapezoid (chamfer width) or round (radius)",
                 "an edge on a rect cleat, which has sharp edges");
    return s;
  }

  if (type == "plank") {
    PlankSpec s;
    s.height_m = keys.required("height", Dimension::kLength);
    s.length_m = keys.required("length", Dimension::kLength);
    keys.read("ramp", Dimension::kLength, &s.ramp_m);
    keys.read("x", Dimension::kLength, &s.x_m);
    keys.read("y", Dimension::kLength, &s.y_m);
    keys.read("angle", Dimension::kAngle, &s.angle_rad);
    keys.read("friction_scale", Dimension::kDimensionless, &s.friction_scale);
    keys.check(check_plank_spec(s));
    return s;
  }

  if (type == "pothole") {
    PotholeSpec s;
    s.depth_m = keys.required("depth", Dimension::kLength);
    s.length_m = keys.required("length", Dimension::kLength);
    s.width_m = keys.required("width", Dimension::kLength);
    keys.read("x", Dimension::kLength, &s.x_m);
    keys.read("y", Dimension::kLength, &s.y_m);
    keys.read("chamfer", Dimension::kLength, &s.chamfer_m);
    keys.read("friction_scale", Dimension::kDimensionless, &s.friction_scale);
    keys.check(check_pothole_spec(s));
    return s;
  }

  if (type == "sine") {
    SineSpec s;
    s.amplitude_m = keys.required("amplitude", Dimension::kLength);
    s.wavelength_m = keys.required("wavelength", Dimension::kLength);
    keys.read("x", Dimension::kLength, &s.x_m);
    if (auto v = keys.get("waves")) s.waves = v->number();
    if (auto v = keys.get("wavelength_y")) s.wavelength_y_m = v->quantity(Dimension::kLength);
    keys.read("y", Dimension::kLength, &s.y_m);
    keys.read("friction_scale", Dimension::kDimensionless, &s.friction_scale);
    keys.check(check_sine_spec(s));
    return s;
  }

  if (type == "step") {
    StepSpec s;
    s.height_m = keys.required("height", Dimension::kLength);
    keys.read("x", Dimension::kLength, &s.x_m);
    keys.read("ramp", Dimension::kLength, &s.ramp_m);
    keys.read("friction_scale", Dimension::kDimensionless, &s.friction_scale);
    keys.check(check_step_spec(s));
    return s;
  }

  if (type == "drum") {
    DrumSpec s;
    s.radius_m = keys.required("radius", Dimension::kLength);
    s.surface_speed_mps = keys.required("surface_speed", Dimension::kSpeed);
    keys.read("x", Dimension::kLength, &s.x_m);
    keys.read("friction_scale", Dimension::kDimensionless, &s.friction_scale);
    if (auto list = keys.get("cleats")) {
      for (const YamlValue& item : list->items()) {
        if (!item.is_map()) item.fail("a drum cleat: a map with width, height, [profile, edge, angle]");
        YamlMap cm(item);
        for (const char* k : {"width", "height", "profile", "edge", "angle"}) cm.allow(k);
        cm.finish();
        DrumCleat c;
        c.cleat.width = keys.keep(cm.required("width"))->quantity(Dimension::kLength);
        c.cleat.height = keys.keep(cm.required("height"))->quantity(Dimension::kLength);
        if (auto v = cm.optional("profile")) c.cleat.profile = read_profile(*v);
        const std::optional<YamlValue> edge = keys.keep(cm.optional("edge"));
        if (edge) c.cleat.edge = edge->quantity(Dimension::kLength);
        if (auto v = keys.keep(cm.optional("angle"))) c.angle_rad = v->quantity(Dimension::kAngle);
        if (edge && c.cleat.profile == CleatProfile::kRect && c.cleat.edge > 0.0)
          edge->fail("an edge only with profile trapezoid (chamfer width) or round (radius)",
                     "an edge on a rect cleat, which has sharp edges");
        s.cleats.push_back(c);
      }
    }
    keys.check(check_drum_spec(s));
    return s;
  }

  if (type == "four_post") {
    FourPostSpec s;
    if (auto table = keys.get("table")) {
      s.motion = PlateMotion::kTable;
      for (const char* k : {"amplitude", "frequency", "offset", "phase"})
        if (auto v = m.optional(k))
          v->fail("either a table or a sine (amplitude, frequency, offset, phase), not both",
                  "'" + std::string(k) + "' next to 'table'");
      for (const YamlValue& row : table->items()) {
        keys.keep(row);
        const std::vector<YamlValue> cells = row.is_sequence() ? row.items() : std::vector<YamlValue>{};
        if (cells.size() != 2) row.fail("a row [t, z]: a time and a plate height");
        s.time_s.push_back(cells[0].quantity(Dimension::kTime));
        s.height_m.push_back(cells[1].quantity(Dimension::kLength));
      }
    } else {
      s.motion = PlateMotion::kSine;
      s.amplitude_m = keys.required("amplitude", Dimension::kLength);
      s.frequency_hz = keys.required("frequency", Dimension::kFrequency);
      keys.read("offset", Dimension::kLength, &s.offset_m);
      keys.read("phase", Dimension::kAngle, &s.phase_rad);
    }
    keys.read("friction_scale", Dimension::kDimensionless, &s.friction_scale);
    keys.check(check_four_post_spec(s));
    return s;
  }

  // grid
  GridSpec s;
  const YamlValue file = keys.need("file");
  if (auto v = keys.get("outside")) s.outside = v->choice({"edge", "zero"}) == "edge" ? GridOutside::kEdge : GridOutside::kZero;
  keys.read("friction_scale", Dimension::kDimensionless, &s.friction_scale);
  if (!std::isfinite(s.friction_scale) || !(s.friction_scale >= 0.0))
    keys.fail(RoadSpecIssue{"friction_scale", "a friction scale >= 0", format_number(s.friction_scale)});
  s.path = resolve_next_to(file.string(), root.file());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.path, ec))
    file.fail("a grid CSV file (relative to the road file's folder)", in_quotes(s.path) + ", which is not a file");
  s.grid = read_road_grid_csv(s.path);
  return s;
}

// --- writing road files --------------------------------------------------------------------

// a YAML single-quoted scalar: quotes inside are doubled
std::string yaml_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') q.push_back('\'');
    q.push_back(c);
  }
  return q + "'";
}

class YamlWriter {
 public:
  explicit YamlWriter(const std::string& type) { text_ = "# road file (docs/roads.md); plain numbers are SI\ntype: " + type + "\n"; }
  YamlWriter& number(const char* key, double v) { return line(key, format_number(v)); }
  YamlWriter& line(const char* key, const std::string& v) {
    text_ += std::string(key) + ": " + v + "\n";
    return *this;
  }
  std::string text() const { return text_; }

 private:
  std::string text_;
};

std::string write_spec(const FlatRoadSpec& s) {
  return YamlWriter("flat").number("height", s.height_m).number("friction_scale", s.friction_scale).text();
}

std::string write_spec(const CleatSpec& s) {
  YamlWriter w("cleat");
  w.number("width", s.cleat.width).number("height", s.cleat.height).line("profile", to_string(s.cleat.profile));
  if (s.cleat.profile != CleatProfile::kRect) w.number("edge", s.cleat.edge);
  w.number("angle", s.angle_rad).number("x", s.x_m).number("y", s.y_m);
  if (s.length_m) w.number("length", *s.length_m);
  return w.number("friction_scale", s.friction_scale).text();
}

std::string write_spec(const PlankSpec& s) {
  return YamlWriter("plank")
      .number("height", s.height_m)
      .number("length", s.length_m)
      .number("ramp", s.ramp_m)
      .number("x", s.x_m)
      .number("y", s.y_m)
      .number("angle", s.angle_rad)
      .number("friction_scale", s.friction_scale)
      .text();
}

std::string write_spec(const PotholeSpec& s) {
  return YamlWriter("pothole")
      .number("depth", s.depth_m)
      .number("length", s.length_m)
      .number("width", s.width_m)
      .number("x", s.x_m)
      .number("y", s.y_m)
      .number("chamfer", s.chamfer_m)
      .number("friction_scale", s.friction_scale)
      .text();
}

std::string write_spec(const SineSpec& s) {
  YamlWriter w("sine");
  w.number("amplitude", s.amplitude_m).number("wavelength", s.wavelength_m).number("x", s.x_m);
  if (s.waves) w.number("waves", *s.waves);
  if (s.wavelength_y_m) w.number("wavelength_y", *s.wavelength_y_m);
  return w.number("y", s.y_m).number("friction_scale", s.friction_scale).text();
}

std::string write_spec(const StepSpec& s) {
  return YamlWriter("step")
      .number("height", s.height_m)
      .number("x", s.x_m)
      .number("ramp", s.ramp_m)
      .number("friction_scale", s.friction_scale)
      .text();
}

std::string write_spec(const DrumSpec& s) {
  YamlWriter w("drum");
  w.number("radius", s.radius_m).number("surface_speed", s.surface_speed_mps).number("x", s.x_m);
  if (!s.cleats.empty()) {
    std::string list;
    for (const DrumCleat& c : s.cleats) {
      list += "\n  - {width: " + format_number(c.cleat.width) + ", height: " + format_number(c.cleat.height) +
              ", profile: " + to_string(c.cleat.profile);
      if (c.cleat.profile != CleatProfile::kRect) list += ", edge: " + format_number(c.cleat.edge);
      list += ", angle: " + format_number(c.angle_rad) + "}";
    }
    w.line("cleats", list);
  }
  return w.number("friction_scale", s.friction_scale).text();
}

std::string write_spec(const FourPostSpec& s) {
  YamlWriter w("four_post");
  if (s.motion == PlateMotion::kSine) {
    w.number("amplitude", s.amplitude_m).number("frequency", s.frequency_hz).number("offset", s.offset_m);
    w.number("phase", s.phase_rad);
  } else {
    std::string rows;
    for (std::size_t i = 0; i < s.time_s.size(); ++i)
      rows += "\n  - [" + format_number(s.time_s[i]) + ", " + format_number(s.height_m[i]) + "]";
    w.line("table", rows);
  }
  return w.number("friction_scale", s.friction_scale).text();
}

std::string write_spec(const GridSpec& s) {
  return YamlWriter("grid")
      .line("file", yaml_quoted(s.path))
      .line("outside", s.outside == GridOutside::kEdge ? "edge" : "zero")
      .number("friction_scale", s.friction_scale)
      .text();
}

bool has_yaml_extension(const std::string& text) {
  auto ends = [&](std::string_view suffix) {
    return text.size() >= suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends(".yaml") || ends(".yml");
}

}  // namespace

CleatSpec parse_cleat_spec(std::string_view spec, const std::string& label) {
  return SpecParser(spec, label).parse();
}

RoadSpec read_road_file(const std::string& path) { return read_road_value(YamlValue::load_file(path)); }

RoadSpec read_road_string(const std::string& text, const std::string& label) {
  return read_road_value(YamlValue::load_string(text, label));
}

RoadSpec read_road_spec_or_file(const std::string& text) {
  std::error_code ec;
  if (has_yaml_extension(text) || std::filesystem::is_regular_file(text, ec)) return read_road_file(text);
  return parse_cleat_spec(text);
}

std::string write_road_string(const RoadSpec& spec) {
  return std::visit([](const auto& s) { return write_spec(s); }, spec);
}

std::string road_type_name(const RoadSpec& spec) {
  static_assert(std::variant_size_v<RoadSpec> == 9, "road_types() lists one name per RoadSpec alternative");
  return road_types()[spec.index()];
}

std::unique_ptr<Road> make_road(const CleatSpec& spec) { return std::make_unique<CleatRoad>(spec); }

std::unique_ptr<Road> make_road(const FlatRoadSpec& spec) {
  return std::make_unique<FlatRoad>(spec.height_m, spec.friction_scale);
}

std::unique_ptr<Road> make_road(const PlankSpec& spec) { return std::make_unique<PlankRoad>(spec); }
std::unique_ptr<Road> make_road(const PotholeSpec& spec) { return std::make_unique<PotholeRoad>(spec); }
std::unique_ptr<Road> make_road(const SineSpec& spec) { return std::make_unique<SineRoad>(spec); }
std::unique_ptr<Road> make_road(const StepSpec& spec) { return std::make_unique<StepRoad>(spec); }
std::unique_ptr<Road> make_road(const DrumSpec& spec) { return std::make_unique<DrumRoad>(spec); }
std::unique_ptr<Road> make_road(const FourPostSpec& spec) { return std::make_unique<FourPostRoad>(spec); }

std::unique_ptr<Road> make_road(const GridSpec& spec) {
  RoadGrid grid = spec.grid.x_m.empty() ? read_road_grid_csv(spec.path) : spec.grid;
  return std::make_unique<GridRoad>(std::move(grid), spec.outside, spec.friction_scale);
}

std::unique_ptr<Road> make_road(const RoadSpec& spec) {
  return std::visit([](const auto& s) { return make_road(s); }, spec);
}

std::unique_ptr<Road> load_road_file(const std::string& path) { return make_road(read_road_file(path)); }

std::unique_ptr<Road> road_from_spec_or_file(const std::string& text) {
  return make_road(read_road_spec_or_file(text));
}

}  // namespace ftire
