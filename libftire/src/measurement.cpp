// Cleat-test measurements (ftire/measurement.h, docs/tydex.md).
#include "ftire/measurement.h"

#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <sstream>

#include "ftire/atomic_file.h"
#include "ftire/error.h"
#include "ftire/sha256.h"
#include "ftire/yaml_reader.h"

namespace ftire {

const char* to_string(Axes a) { return a == Axes::kC ? "C" : "W"; }

const char* to_string(Load q) {
  static const char* k[] = {"fx", "fy", "fz", "mx", "my", "mz"};
  return k[static_cast<int>(q)];
}

std::optional<Load> parse_load(const std::string& name) {
  for (int i = 0; i < 6; ++i)
    if (name == to_string(static_cast<Load>(i))) return static_cast<Load>(i);
  return std::nullopt;
}

double load_in_axes(Load q, Axes a, const Eigen::Vector3d& f, const Eigen::Vector3d& m, double h) {
  switch (q) {
    case Load::kFx: return f.x();
    case Load::kFy: return f.y();
    case Load::kFz: return f.z();
    case Load::kMx: return a == Axes::kW ? m.x() - h * f.y() : m.x();
    case Load::kMy: return a == Axes::kW ? m.y() + h * f.x() : m.y();
    case Load::kMz: return m.z();
  }
  return 0.0;
}

const MeasuredChannel* CleatMeasurement::find(Load q) const {
  for (const MeasuredChannel& c : channels)
    if (c.quantity == q) return &c;
  return nullptr;
}

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The TYDEX names of one quantity: W-axis first (the bare force names are W-axis too).
struct ChannelName {
  const char* name;
  Load q;
  Axes a;
};
constexpr ChannelName kChannelNames[] = {
    {"FX", Load::kFx, Axes::kW},  {"FXW", Load::kFx, Axes::kW}, {"FXC", Load::kFx, Axes::kC},
    {"FY", Load::kFy, Axes::kW},  {"FYW", Load::kFy, Axes::kW}, {"FYC", Load::kFy, Axes::kC},
    {"FZ", Load::kFz, Axes::kW},  {"FZW", Load::kFz, Axes::kW}, {"FZC", Load::kFz, Axes::kC},
    {"MXW", Load::kMx, Axes::kW}, {"MXC", Load::kMx, Axes::kC}, {"MYW", Load::kMy, Axes::kW},
    {"MYC", Load::kMy, Axes::kC}, {"MZW", Load::kMz, Axes::kW}, {"MZC", Load::kMz, Axes::kC}};

void check_time(const std::vector<double>& t, const std::string& label, int line,
                const std::string& item, int first_data_line) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    const int row_line = first_data_line > 0 ? first_data_line + static_cast<int>(i) : line;
    if (!std::isfinite(t[i]))
      throw InputError({label, row_line, 0}, item, "a time in every sample", "not available");
    if (i > 0 && !(t[i] > t[i - 1]))
      throw InputError({label, row_line, 0}, item, "strictly increasing times",
                       format_number(t[i]) + " s after " + format_number(t[i - 1]) + " s");
  }
  if (t.size() < 2)
    throw InputError({label, line, 0}, item, "at least two samples", std::to_string(t.size()));
}

void check_conditions(CleatMeasurement& m, const std::string& label) {
  const std::string e = m.conditions.Validate();
  if (!e.empty()) throw InputError({label, 0, 0}, "test conditions", "valid cleat-test conditions", e);
}

CleatProfile profile_from(const std::string& s, const SourceLocation& where, const std::string& item) {
  if (const auto p = parse_cleat_profile(s)) return *p;
  throw InputError(where, item, "rect, trapezoid or round", "'" + s + "'");
}

CleatMeasurement load_tydex_measurement(const std::string& path, const std::string& text) {
  const TydexFile f = parse_tydex(text, path);
  CleatMeasurement m;
  m.path = path;
  m.sha256 = sha256_hex(text);
  m.synthetic = f.find_constant("SYNTHETIC") != nullptr;
  const auto required = [&](const std::string& name, Dimension d) {
    const auto v = f.constant_si(name, d);
    if (!v)
      throw InputError({path, 0, 0}, "**CONSTANTS." + name,
                       std::string("the test condition ") + name + " (" + dimension_name(d) + ")",
                       "no such constant");
    return *v;
  };
  CleatTestOptions& c = m.conditions;
  // speed: the constant, else the mean of the LONGVEL channel
  if (auto v = f.constant_si("LONGVEL", Dimension::kSpeed)) {
    c.speed = *v;
  } else if (auto ch = f.channel_si("LONGVEL", Dimension::kSpeed)) {
    double s = 0.0;
    int n = 0;
    for (double x : *ch)
      if (std::isfinite(x)) s += x, ++n;
    c.speed = n ? s / n : 0.0;
  } else {
    throw InputError({path, 0, 0}, "**CONSTANTS.LONGVEL", "the test speed (constant or channel LONGVEL)",
                     "neither");
  }
  const auto preload = f.constant_si("PRELOAD", Dimension::kForce);
  const auto height = f.constant_si("AXLEHGT", Dimension::kLength);
  if (preload.has_value() == height.has_value())
    throw InputError({path, 0, 0}, "**CONSTANTS.PRELOAD", "exactly one of PRELOAD (load) and AXLEHGT (axle height)",
                     preload ? "both" : "neither");
  c.load_n = preload;
  c.axle_height_m = height;
  c.pressure = required("INFLPRES", Dimension::kPressure);
  if (auto camber = f.constant_si("INCLANGL", Dimension::kAngle); camber && std::abs(*camber) > 1e-9)
    throw InputError({path, f.find_constant("INCLANGL")->line, 0}, "**CONSTANTS.INCLANGL",
                     "0 deg (the cleat rig has no camber yet)", format_number(*camber / kDeg) + " deg");
  c.cleat.cleat.width = required("CLEATWID", Dimension::kLength);
  c.cleat.cleat.height = required("CLEATHGT", Dimension::kLength);
  c.cleat.angle_rad = f.constant_si("CLEATANG", Dimension::kAngle).value_or(0.0);
  c.cleat.cleat.edge = f.constant_si("CLEATEDG", Dimension::kLength).value_or(0.0);
  if (auto p = f.constant_text("CLEATPRF"))
    c.cleat.cleat.profile = profile_from(*p, {path, f.find_constant("CLEATPRF")->line, 0}, "**CONSTANTS.CLEATPRF");
  const std::string rig = f.constant_text("RIG").value_or("flat");
  if (rig == "drum") {
    c.drum_radius_m = required("DRUMRAD", Dimension::kLength);
  } else if (rig != "flat") {
    throw InputError({path, f.find_constant("RIG")->line, 0}, "**CONSTANTS.RIG", "flat or drum", "'" + rig + "'");
  }
  c.lead_in_m = required("LEADIN", Dimension::kLength);
  if (auto w = f.constant_si("ROTSPEED", Dimension::kAngularSpeed)) {
    if (!(*w > 0.0))
      throw InputError({path, f.find_constant("ROTSPEED")->line, 0}, "**CONSTANTS.ROTSPEED", "> 0",
                       format_number(*w));
    c.rolling_radius_m = c.speed / *w;
  }
  const TydexChannel* time = f.find_channel("RUNTIME");
  if (!time)
    throw InputError({path, 0, 0}, "**MEASURCHANNELS.RUNTIME", "a time channel RUNTIME", "none");
  m.time_s = *f.channel_si("RUNTIME", Dimension::kTime);
  check_time(m.time_s, path, time->line, "**MEASURDATA.RUNTIME", f.data_line + 1);
  for (const ChannelName& n : kChannelNames) {
    const TydexChannel* ch = f.find_channel(n.name);
    if (!ch) continue;
    if (const MeasuredChannel* other = m.find(n.q))
      throw InputError({path, ch->line, 0}, std::string("**MEASURCHANNELS.") + n.name,
                       std::string("one channel of ") + to_string(n.q), "also " + other->source);
    MeasuredChannel mc;
    mc.quantity = n.q;
    mc.axes = n.a;
    mc.source = n.name;
    mc.line = ch->line;
    const Dimension d = static_cast<int>(n.q) < 3 ? Dimension::kForce : Dimension::kMoment;
    mc.values = *f.channel_si(n.name, d);
    m.channels.push_back(std::move(mc));
  }
  c.duration_s = m.time_s.back();
  check_conditions(m, path);
  return m;
}

// CSV: a header row of "name [unit]" cells (time and any of fx..mz, optionally suffixed _w or
// _c for the axes; plain names are C-axis as ftire-sim writes them), rows of numbers; the YAML
// sidecar carries the conditions.
CleatMeasurement load_csv_measurement(const std::string& path, const std::string& text) {
  std::filesystem::path side = path;
  side.replace_extension(".yaml");
  if (!std::filesystem::exists(side))
    throw InputError({path, 0, 0}, "sidecar", "the test conditions in " + side.string(), "no such file");
  const std::string side_text = read_text_file(side.string());
  CleatMeasurement m;
  m.path = path;
  m.sha256 = sha256_hex(text + side_text);
  CleatTestOptions& c = m.conditions;
  {
    YamlMap y(YamlValue::load_string(side_text, side.string()));
    c.speed = y.quantity("speed", Dimension::kSpeed, {0.0});
    if (y.has("load") == y.has("axle_height"))
      throw InputError({side.string(), 1, 0}, "load", "exactly one of load and axle_height",
                       y.has("load") ? "both" : "neither");
    if (y.has("load")) c.load_n = y.quantity("load", Dimension::kForce, {0.0});
    if (y.has("axle_height")) c.axle_height_m = y.quantity("axle_height", Dimension::kLength, {0.0});
    c.pressure = y.quantity("pressure", Dimension::kPressure, {0.0});
    if (std::abs(y.quantity_or("camber", Dimension::kAngle, 0.0)) > 1e-9)
      throw InputError({side.string(), 0, 0}, "camber", "0 deg (the cleat rig has no camber yet)", "another");
    YamlMap cl(y.required("cleat"));
    c.cleat.cleat.width = cl.quantity("width", Dimension::kLength, {0.0});
    c.cleat.cleat.height = cl.quantity("height", Dimension::kLength, {0.0});
    c.cleat.cleat.edge = cl.quantity_or("edge", Dimension::kLength, 0.0, {0.0});
    c.cleat.angle_rad = cl.quantity_or("angle", Dimension::kAngle, 0.0);
    if (auto p = cl.optional("profile"))
      c.cleat.cleat.profile = profile_from(p->choice({"rect", "trapezoid", "round"}), p->where(), "cleat.profile");
    cl.finish();
    if (y.has("drum_radius")) c.drum_radius_m = y.quantity("drum_radius", Dimension::kLength, {0.0});
    c.lead_in_m = y.quantity("lead_in", Dimension::kLength, {0.0});
    if (y.has("spin")) c.rolling_radius_m = c.speed / y.quantity("spin", Dimension::kAngularSpeed, {0.0});
    if (auto s = y.optional("synthetic")) m.synthetic = s->boolean();
    y.allow("notes");
    y.finish();
  }
  std::istringstream in(text);
  std::string line;
  int n = 0;
  struct Col {
    std::string name;
    double factor = 1.0;
  };
  std::vector<Col> cols;
  std::vector<std::vector<double>> data;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (cols.empty()) {
      for (const std::string& h : cells) {
        const auto b = h.find('['), e = h.find(']');
        std::string name = h.substr(0, b), unit = "-";
        while (!name.empty() && name.back() == ' ') name.pop_back();
        if (b != std::string::npos && e != std::string::npos && e > b) unit = h.substr(b + 1, e - b - 1);
        Dimension d = Dimension::kDimensionless;
        if (name == "time") d = Dimension::kTime;
        else if (name == "x") d = Dimension::kLength;
        else if (name.size() >= 2 && name[0] == 'f') d = Dimension::kForce;
        else if (name.size() >= 2 && name[0] == 'm') d = Dimension::kMoment;
        const auto conv = tydex_unit_to_si(unit, d);
        if (!conv)
          throw InputError({path, n, 0}, name, std::string("a unit of ") + dimension_name(d), "'" + unit + "'");
        cols.push_back({name, conv->factor});
      }
      data.resize(cols.size());
      continue;
    }
    if (cells.size() != cols.size())
      throw InputError({path, n, 0}, "row", std::to_string(cols.size()) + " cells", std::to_string(cells.size()));
    for (std::size_t i = 0; i < cells.size(); ++i) {
      std::string s = cells[i];
      while (!s.empty() && s.front() == ' ') s.erase(s.begin());
      while (!s.empty() && s.back() == ' ') s.pop_back();
      const auto v = parse_number(s);
      if (s.empty() || s == "NOTAVAIL" || s == "nan") {
        data[i].push_back(kNotAvailable);
      } else if (!v) {
        throw InputError({path, n, 0}, cols[i].name, "a number", "'" + s + "'");
      } else {
        data[i].push_back(*v * cols[i].factor);
      }
    }
  }
  bool have_time = false;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    const std::string& name = cols[i].name;
    if (name == "time") {
      m.time_s = data[i];
      have_time = true;
      continue;
    }
    std::string q = name;
    Axes a = Axes::kC;
    if (q.size() > 2 && q.substr(q.size() - 2) == "_w") a = Axes::kW, q.resize(q.size() - 2);
    else if (q.size() > 2 && q.substr(q.size() - 2) == "_c") q.resize(q.size() - 2);
    const auto load = parse_load(q);
    if (!load) continue;  // other columns (x, ...) are not compared
    if (m.find(*load)) throw InputError({path, 1, 0}, name, "one column of " + q, "a second");
    m.channels.push_back({*load, a, name, 1, data[i]});
  }
  if (!have_time) throw InputError({path, 1, 0}, "time", "a time column", "none");
  check_time(m.time_s, path, 1, "time", 2);
  c.duration_s = m.time_s.back();
  check_conditions(m, side.string());
  return m;
}

}  // namespace

CleatMeasurement load_cleat_measurement(const std::string& path) {
  const std::string text = read_text_file(path);
  if (looks_like_tydex(text)) return load_tydex_measurement(path, text);
  return load_csv_measurement(path, text);
}

TydexFile cleat_test_tydex(const CleatTestResult& r, const CleatTestOptions& o, const TydexWriteInfo& info) {
  TydexFile f;
  const auto entry = [](std::vector<TydexEntry>& list, std::string name, std::string desc, std::string unit,
                        std::string value) { list.push_back({std::move(name), std::move(desc), std::move(unit), std::move(value), 0}); };
  entry(f.header, "RELEASE", "Release of TYDEX format", "-", "1.3");
  entry(f.header, "MEASID", "Measurement identification", "-", info.measurement_id.empty() ? "-" : info.measurement_id);
  entry(f.header, "SUPPLIER", "Data supplier", "-", "ftire-sim");
  if (!info.date.empty()) entry(f.header, "DATE", "Date of measurement", "-", info.date);
  if (!info.tire.empty()) f.comments.push_back("Tire: " + info.tire);
  f.comments.push_back("Fixed-axle cleat test simulated by ftire-sim (FTire). RUNTIME 0 is the start of");
  f.comments.push_back("rolling from the standing preloaded state; the cleat's centre lies LEADIN ahead.");
  f.comments.push_back("Forces: road on tire (= tire on rim) in the W-axis system (x forward, y left, z up,");
  f.comments.push_back("origin on the road plane below the wheel centre); moments about that origin.");
  for (const std::string& c : info.comments) f.comments.push_back(c);
  const auto num = [](double x) { return format_number(x); };
  entry(f.constants, "LONGVEL", "Longitudinal velocity", "m/s", num(o.speed));
  if (o.load_n) entry(f.constants, "PRELOAD", "Preload Fz, then axle held", "N", num(*o.load_n));
  else entry(f.constants, "AXLEHGT", "Axle height above road", "m", num(*o.axle_height_m));
  entry(f.constants, "INFLPRES", "Inflation pressure (gauge)", "Pa", num(o.pressure));
  entry(f.constants, "INCLANGL", "Inclination angle", "deg", "0");
  entry(f.constants, "CLEATWID", "Cleat width", "m", num(o.cleat.cleat.width));
  entry(f.constants, "CLEATHGT", "Cleat height", "m", num(o.cleat.cleat.height));
  entry(f.constants, "CLEATANG", "Cleat angle from transversal", "deg", num(o.cleat.angle_rad * 180.0 / std::numbers::pi));
  entry(f.constants, "CLEATPRF", "Cleat profile", "-", to_string(o.cleat.cleat.profile));
  entry(f.constants, "CLEATEDG", "Cleat edge chamfer or radius", "m", num(o.cleat.cleat.edge));
  entry(f.constants, "RIG", "Test rig", "-", o.drum_radius_m ? "drum" : "flat");
  if (o.drum_radius_m) entry(f.constants, "DRUMRAD", "Drum radius", "m", num(*o.drum_radius_m));
  entry(f.constants, "LEADIN", "Rolled to the cleat centre", "m", num(o.lead_in_m));
  entry(f.constants, "ROTSPEED", "Wheel rotational speed", "rad/s", num(r.spin_rad_s));
  entry(f.constants, "AXLEHELD", "Axle height held (result)", "m", num(r.axle_height_m));
  if (info.synthetic) entry(f.constants, "SYNTHETIC", "Simulated, not measured", "-", "1");
  const std::size_t n = r.time_s.size();
  const auto channel = [&](const char* name, const char* desc, const char* unit, std::vector<double> v) {
    TydexChannel c;
    c.name = name;
    c.description = desc;
    c.unit = unit;
    c.values = std::move(v);
    f.channels.push_back(std::move(c));
  };
  std::vector<double> mx(n), my(n);
  const double h = r.axle_height_m;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d F(r.fx_n[i], r.fy_n[i], r.fz_n[i]), M(r.mx_nm[i], r.my_nm[i], r.mz_nm[i]);
    mx[i] = load_in_axes(Load::kMx, Axes::kW, F, M, h);
    my[i] = load_in_axes(Load::kMy, Axes::kW, F, M, h);
  }
  channel("RUNTIME", "Running time", "s", r.time_s);
  channel("DISTANCE", "Rim travel", "m", r.x_m);
  channel("FX", "Longitudinal force W-axis", "N", r.fx_n);
  channel("FYW", "Lateral force W-axis", "N", r.fy_n);
  channel("FZW", "Vertical force W-axis", "N", r.fz_n);
  channel("MXW", "Overturning moment W-axis", "Nm", mx);
  channel("MYW", "Rolling moment W-axis", "Nm", my);
  channel("MZW", "Aligning moment W-axis", "Nm", r.mz_nm);
  return f;
}

void add_measurement_errors(TydexFile& f, const MeasurementErrors& e) {
  std::mt19937_64 rng(e.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const TydexChannel* time = f.find_channel("RUNTIME");
  if (!time) throw InputError("add_measurement_errors: no RUNTIME channel");
  const std::vector<double> t = time->values;
  for (TydexChannel& c : f.channels) {
    double scale = 0.0;
    if (c.unit == "N") scale = 1.0;
    else if (c.unit == "Nm" || c.unit == "N*m") scale = 0.3;
    if (scale == 0.0) continue;
    for (std::size_t i = 0; i < c.values.size(); ++i)
      c.values[i] += scale * (e.offset + e.drift_per_s * t[i] + e.noise * gauss(rng));
  }
}

}  // namespace ftire
