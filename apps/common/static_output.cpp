#include "static_output.h"

#include <numbers>
#include <sstream>

#include "app.h"
#include "ftire/error.h"

namespace ftire::app {

StaticCaseChoice parse_static_case_options(const StaticCaseText& t, const std::string& default_cleat) {
  const auto c = parse_static_case(t.load_case);
  if (!c)
    throw InputError("--case: expected one of flat, cleat-transversal, cleat-longitudinal, camber-flat, "
                     "camber-cleat, lateral, longitudinal, torsion; found '" + t.load_case + "'");
  StaticCaseChoice o;
  o.load_case = *c;
  const std::string name = to_string(*c);
  if (!t.deflection.empty() && !t.load.empty())
    throw InputError("--deflection and --load contradict each other: give one (deflection control) or the "
                     "other (load control)");
  if (!t.deflection.empty())
    o.deflection_m = parse_option_quantity("--deflection", t.deflection, Dimension::kLength, "20 mm");
  if (!t.load.empty()) o.load_n = parse_option_quantity("--load", t.load, Dimension::kForce, "4000 N");
  if (!t.camber.empty()) {
    if (!is_camber_case(*c))
      throw InputError("--camber applies to the cases camber-flat and camber-cleat only, not to '" + name + "'");
    o.camber_rad = parse_option_quantity("--camber", t.camber, Dimension::kAngle, "4 deg", true);
  } else if (is_camber_case(*c)) {
    throw InputError("the case '" + name + "' needs --camber (e.g. --camber \"4 deg\")");
  }
  if (!t.cleat.empty() && !is_cleat_case(*c))
    throw InputError("--cleat applies to the cases cleat-transversal, cleat-longitudinal and camber-cleat "
                     "only, not to '" + name + "'");
  if (is_cleat_case(*c)) {
    const RoadSpec spec = read_road_spec_or_file(t.cleat.empty() ? default_cleat : t.cleat);
    if (!std::holds_alternative<CleatSpec>(spec))
      throw InputError("--cleat: expected a cleat (SPEC or road file of type cleat), found a road of type " +
                       road_type_name(spec));
    o.cleat = std::get<CleatSpec>(spec);
  }
  if (!t.travel.empty()) {
    if (!is_tangential_case(*c))
      throw InputError("--travel applies to the cases lateral, longitudinal and torsion only, not to '" + name + "'");
    o.travel = *c == StaticCase::kTorsion
                   ? parse_option_quantity("--travel", t.travel, Dimension::kAngle, "3 deg")
                   : parse_option_quantity("--travel", t.travel, Dimension::kLength, "10 mm");
  }
  return o;
}

std::string static_table(const std::vector<StaticRow>& rows, bool torsion) {
  std::ostringstream out;
  out << pad_left("step", 5) << pad_left("d [mm]", 9) << pad_left("Fx [N]", 10) << pad_left("Fy [N]", 10)
      << pad_left("Fz [N]", 10) << pad_left("Mx [N m]", 10) << pad_left("My [N m]", 10) << pad_left("Mz [N m]", 10)
      << pad_left(torsion ? "turn [deg]" : "travel [mm]", 12) << pad_left("area [cm^2]", 12)
      << pad_left("length [mm]", 12) << pad_left("width [mm]", 11) << pad_left("p_peak [kPa]", 13) << "\n";
  for (size_t k = 0; k < rows.size(); ++k) {
    const StaticRow& r = rows[k];
    out << pad_left(std::to_string(k + 1), 5) << pad_left(fixed(1e3 * r.deflection_m, 3), 9)
        << pad_left(fixed(r.force_n.x(), 1), 10) << pad_left(fixed(r.force_n.y(), 1), 10)
        << pad_left(fixed(r.force_n.z(), 1), 10) << pad_left(fixed(r.moment_nm.x(), 2), 10)
        << pad_left(fixed(r.moment_nm.y(), 2), 10) << pad_left(fixed(r.moment_nm.z(), 2), 10)
        << pad_left(torsion ? fixed(r.rotation_rad * 180.0 / std::numbers::pi, 3) : fixed(1e3 * r.displacement_m, 3), 12)
        << pad_left(fixed(1e4 * r.contact_area_m2, 1), 12) << pad_left(fixed(1e3 * r.footprint_length_m, 1), 12)
        << pad_left(fixed(1e3 * r.footprint_width_m, 1), 11) << pad_left(fixed(1e-3 * r.peak_pressure_pa, 1), 13)
        << "\n";
  }
  return out.str();
}

std::vector<CsvColumn> static_csv(const std::vector<StaticRow>& rows) {
  std::vector<CsvColumn> cols = {
      {"step", "-", {}},         {"tangential", "-", {}},  {"deflection", "m", {}},
      {"fx", "N", {}},           {"fy", "N", {}},          {"fz", "N", {}},
      {"mx", "N m", {}},         {"my", "N m", {}},        {"mz", "N m", {}},
      {"displacement", "m", {}}, {"rotation", "rad", {}},  {"contact_area", "m^2", {}},
      {"footprint_length", "m", {}}, {"footprint_width", "m", {}}, {"peak_pressure", "Pa", {}}};
  for (size_t k = 0; k < rows.size(); ++k) {
    const StaticRow& r = rows[k];
    const double v[] = {static_cast<double>(k + 1), r.tangential ? 1.0 : 0.0, r.deflection_m, r.force_n.x(),
                        r.force_n.y(), r.force_n.z(), r.moment_nm.x(), r.moment_nm.y(), r.moment_nm.z(),
                        r.displacement_m, r.rotation_rad, r.contact_area_m2, r.footprint_length_m,
                        r.footprint_width_m, r.peak_pressure_pa};
    for (size_t c = 0; c < cols.size(); ++c) cols[c].values.push_back(v[c]);
  }
  return cols;
}

Json static_step_json(const StaticRow& r, bool torsion) {
  Json js = Json::object();
  js.set("stage", r.tangential ? "tangential" : "vertical");
  js.set("deflection_m", r.deflection_m);
  js.set("fx_n", r.force_n.x());
  js.set("fy_n", r.force_n.y());
  js.set("fz_n", r.force_n.z());
  js.set("mx_nm", r.moment_nm.x());
  js.set("my_nm", r.moment_nm.y());
  js.set("mz_nm", r.moment_nm.z());
  if (torsion) js.set("rotation_rad", r.rotation_rad);
  else js.set("displacement_m", r.displacement_m);
  js.set("contact_area_m2", r.contact_area_m2);
  js.set("footprint_length_m", r.footprint_length_m);
  js.set("footprint_width_m", r.footprint_width_m);
  js.set("peak_pressure_pa", r.peak_pressure_pa);
  js.set("newton_iterations", r.newton_iterations);
  return js;
}

}  // namespace ftire::app
