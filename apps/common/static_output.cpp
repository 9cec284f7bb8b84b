#include "static_output.h"

#include <numbers>
#include <sstream>

#include "app.h"

namespace ftire::app {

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
