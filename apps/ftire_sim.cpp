// ftire-sim: run an FTire tire data file through test rigs (cleat/drum, static, footprint,
// modal, side-force and mu-slip sweeps) and check or inspect data files and size designations.
#include <string>
#include <vector>

#include <iostream>
#include <sstream>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <map>
#include <variant>

#include "app.h"
#include "static_output.h"
#include "ftire/atomic_file.h"
#include "ftire/belt_modal.h"
#include "ftire/csv.h"
#include "ftire/error.h"
#include "ftire/ftire_linear.h"
#include "ftire/ftire_model.h"
#include "ftire/ftire_rigs.h"
#include "ftire/ftire_scenario.h"
#include "ftire/ftire_static.h"
#include "ftire/measurement.h"
#include "ftire/preprocess.h"
#include "ftire/road.h"
#include "ftire/sha256.h"
#include "ftire/tire_data.h"
#include "ftire/tire_size.h"
#include "ftire/units.h"

namespace {

using ftire::kPreprocessingVersion;

int run_check(const std::string& path, const std::string& json_path) {
  const ftire::TireDataFile file = ftire::load_tire_data_file(path);
  const ftire::TireData& d = file.basic;
  const ftire::TireSize size = ftire::parse_tire_size(d.identification.size);
  ftire::Json j = ftire::Json::object();
  j.set("file", path);
  j.set("schema_version", ftire::kTireDataSchemaVersion);
  j.set("size", size.format());
  j.set("basic_data_sha256", file.basic_sha256);
  j.set("mass_kg", d.mass.total);
  j.set("rolling_circumference_m", d.geometry.rolling_circumference);
  j.set("nominal_pressure_pa", d.operating.nominal_pressure);
  j.set("nominal_load_n", d.operating.nominal_load);
  auto& modal = j.set("modal", ftire::Json::array());
  for (const auto& set : d.modal) {
    auto& m = modal.push(ftire::Json::object());
    m.set("pressure_pa", set.pressure);
    m.set("modes", static_cast<int>(set.modes.size()));
  }
  auto& stat = j.set("static", ftire::Json::array());
  for (const auto& set : d.static_data) {
    auto& s = stat.push(ftire::Json::object());
    s.set("pressure_pa", set.pressure);
    auto& cases = s.set("cases", ftire::Json::array());
    if (set.flat) cases.push("flat");
    if (set.cleat_transversal) cases.push("cleat_transversal");
    if (set.cleat_longitudinal) cases.push("cleat_longitudinal");
    if (set.camber_flat) cases.push("camber_flat");
    if (set.camber_cleat) cases.push("camber_cleat");
    if (!set.rolling.empty()) cases.push("rolling");
  }
  std::string internal = "none";
  if (file.preprocessed) {
    internal = file.preprocessed_is_current(kPreprocessingVersion) ? "current" : "stale";
    if (file.preprocessed->hand_parameterized) internal += " (hand-parameterized)";
  }
  j.set("preprocessed", internal);
  auto& assumed = j.set("assumed", ftire::Json::array());
  for (const auto& a : d.provenance.assumed) assumed.push(a);

  std::cout << path << ": valid tire data file (schema version " << ftire::kTireDataSchemaVersion << ")\n"
            << "  size                   " << size.format() << "\n"
            << "  mass                   " << ftire::format_display(d.mass.total) << " kg\n"
            << "  rolling circumference  " << ftire::format_display(d.geometry.rolling_circumference) << " m\n"
            << "  nominal pressure, load " << ftire::format_display(d.operating.nominal_pressure) << " Pa, "
            << ftire::format_display(d.operating.nominal_load) << " N\n"
            << "  modal data sets        " << d.modal.size() << "\n"
            << "  static data sets       " << d.static_data.size() << "\n"
            << "  assumed values         " << d.provenance.assumed.size() << "\n"
            << "  preprocessed data      " << internal << "\n"
            << "  basic data sha256      " << file.basic_sha256 << "\n";
  ftire::app::write_json(json_path, j, {path});
  return 0;
}

int run_size(const std::string& designation, const std::string& json_path) {
  const ftire::TireSize s = ftire::parse_tire_size(designation);
  ftire::Json j = ftire::Json::object();
  j.set("designation", s.format());
  j.set("category", ftire::to_string(s.category));
  j.set("construction", ftire::to_string(s.construction));
  j.set("section_width_m", s.section_width_m());
  j.set("aspect_ratio", s.aspect_ratio());
  j.set("aspect_ratio_derived", s.aspect_ratio_derived);
  j.set("sidewall_height_m", s.sidewall_height_m());
  j.set("rim_diameter_m", s.rim_diameter_m());
  j.set("overall_diameter_m", s.overall_diameter_m());
  j.set("rolling_circumference_m", s.rolling_circumference_m());
  std::ostringstream os;
  os << "  designation            " << s.format() << " (" << ftire::to_string(s.category) << ", "
     << ftire::to_string(s.construction) << ")\n"
     << "  section width          " << ftire::format_display(s.section_width_m()) << " m\n"
     << "  aspect ratio           " << ftire::format_display(s.aspect_ratio())
     << (s.aspect_ratio_derived ? " (not marked: nominal value)" : "") << "\n"
     << "  sidewall height        " << ftire::format_display(s.sidewall_height_m()) << " m\n"
     << "  rim diameter           " << ftire::format_display(s.rim_diameter_m()) << " m\n"
     << "  overall diameter       " << ftire::format_display(s.overall_diameter_m()) << " m\n"
     << "  rolling circumference  " << ftire::format_display(s.rolling_circumference_m()) << " m (nominal, "
     << ftire::format_display(s.rolling_circumference_factor()) << " x overall diameter)\n";
  if (s.has_load_index()) {
    j.set("load_index", *s.load_index);
    j.set("max_load_kg", s.max_load_kg());
    j.set("max_load_n", s.max_load_n());
    os << "  load capacity          " << ftire::format_display(s.max_load_kg()) << " kg = "
       << ftire::format_display(s.max_load_n()) << " N (load index " << *s.load_index << ")\n";
    if (s.load_index_dual) {
      j.set("load_index_dual", *s.load_index_dual);
      j.set("max_load_dual_kg", s.max_load_dual_kg());
      os << "  dual load capacity     " << ftire::format_display(s.max_load_dual_kg()) << " kg\n";
    }
  }
  if (s.has_speed_rating()) {
    j.set("max_speed_mps", s.max_speed_mps());
    j.set("max_speed_is_lower_bound", s.max_speed_is_open());
    os << "  speed rating           " << ftire::format_display(s.max_speed_mps() * 3.6) << " km/h = "
       << ftire::format_display(s.max_speed_mps()) << " m/s" << (s.max_speed_is_open() ? " or more" : "") << "\n";
  }
  std::cout << os.str();
  ftire::app::write_json(json_path, j, {});
  return 0;
}


using ftire::Json;
using ftire::app::fixed;
using ftire::app::pad_left;
using ftire::app::parse_option_quantity;
using ftire::app::parse_pressure;
using ftire::app::pressure_text;

// The FTire model of a data file. Missing or stale internal data is preprocessed first and
// written back as the file's second document (docs/ftire-preprocessing.md); hand-set internal
// data is used as it is, with a warning when it is stale.
struct LoadedTire {
  ftire::TireDataFile file;
  std::unique_ptr<ftire::FTireModel> model;
};

ftire::PreprocessFileResult preprocess_or_load(const std::string& path, bool force = false,
                                              bool rolling = false) {
  ftire::PreprocessOptions po;
  po.fit_rolling = rolling;
  ftire::PreprocessFileResult r = ftire::preprocess_file(path, po, force);
  if (r.summary)
    std::cerr << "ftire-sim: " << path << ": " << r.summary->BriefReport()
              << "; internal data appended to the file\n";
  if (r.stale_hand_data)
    std::cerr << "ftire-sim: warning: " << path
              << ": the hand-set internal data was made for other basic data (hash differs); "
                 "used as it is (ftire-sim info --force replaces it)\n";
  return r;
}

LoadedTire load_tire(const std::string& path) {
  LoadedTire t{preprocess_or_load(path).file, nullptr};
  t.model = ftire::load_ftire_model(t.file, path);
  return t;
}

// ---- info ------------------------------------------------------------------------------------

int run_info(const std::string& path, const std::string& json_path, bool force, bool rolling) {
  if (!json_path.empty()) ftire::ensure_not_an_input(json_path, {path});
  ftire::PreprocessFileResult r = preprocess_or_load(path, force, rolling);
  ftire::PreprocessSummary s;
  if (r.summary) {
    s = *r.summary;
  } else {
    ftire::PreprocessOptions po;
    po.fit_rolling = rolling;
    s = ftire::check_preprocessed(r.file, path, po);
  }
  std::cout << path << ": internal data "
            << (r.summary ? "preprocessed now" : r.file.preprocessed->hand_parameterized ? "hand-set" : "current (cached)")
            << ", preprocessing version " << r.file.preprocessed->preprocessing_version << "\n"
            << s.FullReport();
  Json j = Json::object();
  j.set("file", path);
  j.set("preprocess_time_s", r.summary ? r.summary->time_s : 0.0);
  j.set("cached", !r.summary.has_value());
  j.set("hand_parameterized", r.file.preprocessed->hand_parameterized);
  j.set("preprocessing_version", r.file.preprocessed->preprocessing_version);
  j.set("termination", ftire::to_string(s.termination));
  j.set("targets", ftire::targets_json(s));
  auto& internal = j.set("internal", Json::object());
  for (const ftire::InternalValue& v : r.file.preprocessed->internal)
    if (v.values.size() == 1) internal.set(v.name, v.values[0]);
  auto& assumed = j.set("assumed", Json::array());
  for (const std::string& a : s.assumed) assumed.push(a);
  ftire::app::write_json(json_path, j, {path});
  return s.ok() ? 0 : 3;
}

// What every rig command does before its run: check --pressure, load TIRE, refuse outputs over
// inputs, and take --pressure or the file's nominal pressure [Pa].
struct RigInputs {
  LoadedTire tire;
  std::vector<std::string> inputs;
  double pressure = 0.0;
};
RigInputs load_rig_inputs(const std::string& tire, const std::string& pressure,
                          const std::vector<std::string>& outputs) {
  const double pressure_arg = pressure.empty() ? 0.0 : parse_pressure(pressure);
  RigInputs r{load_tire(tire), {tire}, 0.0};
  for (const std::string& out : outputs) ftire::ensure_not_an_input(out, r.inputs);
  r.pressure = pressure.empty() ? r.tire.file.basic.operating.nominal_pressure : pressure_arg;
  return r;
}

// The tire standing on a flat road preloaded to `load` [N], linearized there.
struct Standing {
  ftire::FTireStaticCaseSummary preload;
  ftire::FTireLinearization lin;
  double fz = 0.0;  ///< [N] reached
};
Standing standing(const RigInputs& rig, double load) {
  const ftire::FTireModel& model = *rig.tire.model;
  ftire::FTireStaticCaseOptions so;
  so.pressure = rig.pressure;
  so.load_n = load;
  Standing s{ftire::ftire_static_load_case(model, so), {}, 0.0};
  if (!s.preload.converged) throw ftire::NumericalError("the static preload failed: " + s.preload.message);
  const ftire::FlatRoad road(0.0, 1.0);
  ftire::RimPose pose;
  pose.position = Eigen::Vector3d(0.0, 0.0, s.preload.touch_height_m - s.preload.steps.back().deflection_m);
  s.lin = ftire::linearize_ftire(model, road, pose, s.preload.final_state, rig.pressure);
  s.fz = s.preload.steps.back().force_n.z();
  return s;
}

// ---- modal -----------------------------------------------------------------------------------

int run_modal_cli(const ftire::app::CommonOptions& common, const std::string& path,
                  const std::string& pressure_text_arg, const std::string& load, const std::string& json_path) {
  const RigInputs rig = load_rig_inputs(path, pressure_text_arg, {json_path});
  const ftire::BeltModel& belt = rig.tire.model->belt();
  const ftire::BeltState ref = ftire::reference_state(belt);
  ftire::BeltConditions c;
  c.pressure = rig.pressure;
  ftire::BeltLinearization lin;
  std::optional<Standing> st;
  ftire::BeltModalOptions mo;
  if (load.empty()) {
    lin = ftire::linearize_belt(belt, ref, c);
  } else {
    // the loaded standing tire: belt and contact tangents; contact friction and the deformed
    // geometry make K slightly unsymmetric: its symmetric part is solved, the asymmetry reported
    st = standing(rig, parse_option_quantity("--load", load, ftire::Dimension::kForce, "4000 N", true));
    lin.stiffness = -st->lin.stiffness;
    lin.damping = -st->lin.damping;
    lin.mass = st->lin.mass;
    mo.asymmetry_tolerance = 0.05;
  }
  const ftire::BeltModalSummary ms = ftire::belt_modes_of(belt, lin, mo);
  if (!ms.ok()) throw ftire::NumericalError("modal analysis of " + path + ": " + ms.message);
  ftire::app::log(common, ms.BriefReport());
  // pairs of a wave number n > 0 (cos and sin shapes) merged into one line
  struct Row {
    const ftire::BeltMode* mode;
    int multiplicity;
    double zeta;
  };
  std::vector<Row> rows;
  for (const ftire::BeltMode& m : ms.modes) {
    if (m.frequency_hz <= 0.0) continue;
    if (!rows.empty() && rows.back().mode->name == m.name &&
        std::abs(rows.back().mode->frequency_hz - m.frequency_hz) <= 1e-6 * m.frequency_hz) {
      ++rows.back().multiplicity;
      continue;
    }
    const double omega = 2.0 * std::numbers::pi * m.frequency_hz;
    rows.push_back({&m, 1, m.shape.dot(lin.damping * m.shape) / (2.0 * omega)});
  }
  std::ostringstream out;
  out << "FTire/modal: " << path << " on a fixed rim at " << pressure_text(rig.pressure)
      << (st ? ", standing on a flat road at Fz = " + fixed(st->fz, 1) + " N (stiffness asymmetry " +
                   ftire::format_display(ms.stiffness_asymmetry, 3) + ", symmetric part solved)"
             : std::string(", unloaded"))
      << "; belt " << belt.node_count() << " nodes, " << belt.dof_count()
      << " DOF; damping ratio: projected modal damping (Maxwell relaxed, friction stuck)\n\n"
      << pad_left("#", 4) << pad_left("f [Hz]", 10) << pad_left("zeta [%]", 10) << pad_left("plane", 7)
      << pad_left("n", 4) << pad_left("mult", 6) << "  " << ftire::app::pad_right("name", 28)
      << pad_left("plane frac", 11) << pad_left("wave frac", 11) << "\n";
  int index = 0;
  for (const Row& r : rows)
    out << pad_left(std::to_string(++index), 4) << pad_left(fixed(r.mode->frequency_hz, 2), 10)
        << pad_left(fixed(100.0 * r.zeta, 2), 10) << pad_left(r.mode->in_plane ? "in" : "out", 7)
        << pad_left(std::to_string(r.mode->wave_number), 4) << pad_left(std::to_string(r.multiplicity), 6)
        << "  " << ftire::app::pad_right(r.mode->name, 28)
        << pad_left(fixed(r.mode->in_plane ? r.mode->in_plane_fraction : 1.0 - r.mode->in_plane_fraction, 3), 11)
        << pad_left(fixed(r.mode->wave_fraction, 3), 11) << "\n";
  std::fputs(out.str().c_str(), stdout);
  Json j = Json::object();
  j.set("dof", belt.dof_count());
  j.set("pressure_pa", rig.pressure);
  if (st) {
    j.set("load_n", st->fz);
    j.set("stiffness_asymmetry", ms.stiffness_asymmetry);
  }
  Json modes = Json::array();
  index = 0;
  for (const Row& r : rows) {
    Json jm = Json::object();
    jm.set("index", ++index);
    jm.set("frequency_hz", r.mode->frequency_hz);
    jm.set("damping_ratio", r.zeta);
    jm.set("wave_number", r.mode->wave_number);
    jm.set("plane", r.mode->in_plane ? "in" : "out");
    jm.set("multiplicity", r.multiplicity);
    jm.set("plane_fraction", r.mode->in_plane ? r.mode->in_plane_fraction : 1.0 - r.mode->in_plane_fraction);
    jm.set("wave_fraction", r.mode->wave_fraction);
    jm.set("name", r.mode->name);
    modes.push(jm);
  }
  j.set("modes", modes);
  ftire::app::write_json(json_path, j, rig.inputs);
  return 0;
}

// ---- transfer --------------------------------------------------------------------------------

struct TransferCliOptions {
  std::string tire, input, output, freq = "1:200:1", load, pressure, csv, json;
};

int run_transfer(const ftire::app::CommonOptions& common, const TransferCliOptions& tc) {
  ftire::HubInput in;
  if (tc.input == "hub-x") in = ftire::HubInput::kX;
  else if (tc.input == "hub-y") in = ftire::HubInput::kY;
  else if (tc.input == "hub-z") in = ftire::HubInput::kZ;
  else throw ftire::InputError("--input: expected one of hub-x, hub-y, hub-z, found '" + tc.input + "'");
  ftire::HubOutput out;
  if (tc.output == "fx") out = ftire::HubOutput::kFx;
  else if (tc.output == "fy") out = ftire::HubOutput::kFy;
  else if (tc.output == "fz") out = ftire::HubOutput::kFz;
  else if (tc.output == "my") out = ftire::HubOutput::kMy;
  else throw ftire::InputError("--output: expected one of fx, fy, fz, my, found '" + tc.output + "'");
  // --freq START:STOP:STEP [Hz]
  std::vector<double> f;
  {
    double a = 0, b = 0, st = 0;
    char c1 = 0, c2 = 0;
    std::istringstream is(tc.freq);
    if (!(is >> a >> c1 >> b >> c2 >> st) || c1 != ':' || c2 != ':' || !(a > 0.0) || !(b >= a) || !(st > 0.0) ||
        (b - a) / st > 100000)
      throw ftire::InputError("--freq: expected START:STOP:STEP in Hz with 0 < START <= STOP, STEP > 0, found '" +
                              tc.freq + "'");
    for (int k = 0; a + k * st <= b * (1.0 + 1e-12); ++k) f.push_back(a + k * st);
  }
  const RigInputs rig = load_rig_inputs(tc.tire, tc.pressure, {tc.csv, tc.json});
  const double load = tc.load.empty() ? rig.tire.file.basic.operating.nominal_load
                                      : parse_option_quantity("--load", tc.load, ftire::Dimension::kForce, "4000 N", true);
  const ftire::FTireModel& model = *rig.tire.model;
  const Standing sd = standing(rig, load);
  const ftire::FTireLinearization& lin = sd.lin;
  const std::vector<std::complex<double>> h = ftire::hub_transfer(lin, model, in, out, f);
  ftire::app::log(common, "transfer: linearized at Fz = " + fixed(sd.fz, 1) + " N, " +
                              std::to_string(f.size()) + " frequencies");
  const char* unit = out == ftire::HubOutput::kMy ? "N m/m" : "N/m";
  std::ostringstream os;
  os << "FTire/transfer: " << tc.tire << ", standing on a flat road at Fz = " << fixed(sd.fz, 1)
     << " N, " << pressure_text(rig.pressure) << "; " << tc.output << " (tire on rim, C-axis) per " << tc.input
     << " (hub displacement), linearized: friction stuck, Maxwell elements as complex stiffness\n\n"
     << pad_left("f [Hz]", 10) << pad_left(std::string("|H| [") + unit + "]", 16) << pad_left("phase [deg]", 13)
     << pad_left("Re H", 14) << pad_left("Im H", 14) << "\n";
  std::vector<double> mag, ph, re, im;
  for (std::size_t i = 0; i < f.size(); ++i) {
    mag.push_back(std::abs(h[i]));
    ph.push_back(std::arg(h[i]) * 180.0 / std::numbers::pi);
    re.push_back(h[i].real());
    im.push_back(h[i].imag());
    os << pad_left(fixed(f[i], 2), 10) << pad_left(ftire::format_display(mag.back(), 6), 16)
       << pad_left(fixed(ph.back(), 2), 13) << pad_left(ftire::format_display(re.back(), 6), 14)
       << pad_left(ftire::format_display(im.back(), 6), 14) << "\n";
  }
  std::fputs(os.str().c_str(), stdout);
  if (!tc.csv.empty()) {
    const std::vector<ftire::CsvColumn> cols = {{"frequency", "Hz", f}, {"magnitude", unit, mag},
                                                {"phase", "deg", ph}, {"real", unit, re}, {"imaginary", unit, im}};
    ftire::write_file_atomic(tc.csv, [&](std::ostream& o) { ftire::write_csv(o, cols); }, rig.inputs);
  }
  Json j = Json::object();
  j.set("input", tc.input);
  j.set("output", tc.output);
  j.set("unit", unit);
  j.set("load_n", sd.fz);
  j.set("pressure_pa", rig.pressure);
  j.set("frequency_hz", Json(f));
  j.set("magnitude", Json(mag));
  j.set("phase_deg", Json(ph));
  j.set("real", Json(re));
  j.set("imaginary", Json(im));
  ftire::app::write_json(tc.json, j, rig.inputs);
  return 0;
}

// ---- static ----------------------------------------------------------------------------------

struct StaticCliOptions {
  std::string tire, load_case, pressure, deflection, load, camber, cleat, travel, csv, json;
  int steps = 10;
  int tangential_steps = 5;
};

int run_static(const ftire::app::CommonOptions& common, const StaticCliOptions& sc) {
  const ftire::app::StaticCaseChoice ch = ftire::app::parse_static_case_options(
      {sc.load_case, sc.deflection, sc.load, sc.camber, sc.cleat, sc.travel}, "20x10");
  const std::string name = ftire::to_string(ch.load_case);
  ftire::FTireStaticCaseOptions o;
  ftire::app::apply_static_case_choice(ch, sc.steps, sc.tangential_steps, o);
  const RigInputs rig = load_rig_inputs(sc.tire, sc.pressure, {sc.csv, sc.json});
  const LoadedTire& t = rig.tire;
  const std::vector<std::string>& inputs = rig.inputs;
  o.pressure = rig.pressure;
  if (!o.deflection_m && !o.load_n) o.load_n = t.file.basic.operating.nominal_load;
  if (std::string e = o.Validate(); !e.empty()) throw ftire::InputError("static options: " + e);

  int k = 0;
  const ftire::FTireStaticCaseSummary res = ftire::ftire_static_load_case(*t.model, o, [&](const ftire::FTireStaticStep& s) {
    ftire::app::log(common, "  step " + std::to_string(++k) + ": d = " + fixed(1e3 * s.deflection_m, 3) +
                                " mm, Fz = " + fixed(s.force_n.z(), 1) + " N, " +
                                std::to_string(s.newton_iterations) + " Newton iterations");
  });
  if (!res.converged) throw ftire::NumericalError("ftire-sim static " + name + ": " + res.message);

  const bool torsion = ch.load_case == ftire::StaticCase::kTorsion;
  std::ostringstream out;
  out << "FTire/static: " << t.file.basic.identification.size << ", case " << name << ", " << pressure_text(o.pressure)
      << "\n  " << t.model->belt().node_count() << " belt segments, " << t.model->tread().element_count()
      << " contact elements; d = 0 at rim height " << fixed(1e3 * res.touch_height_m, 2) << " mm\n"
      << "  forces of the road on the tire and moments about the wheel centre, C-axis (x forward, y left, z up)\n\n";
  std::vector<ftire::app::StaticRow> rows;
  for (const auto& r : res.steps)
    rows.push_back({r.tangential, r.deflection_m, r.displacement_m, r.rotation_rad, r.force_n, r.moment_nm,
                    r.contact_area_m2, r.footprint_length_m, r.footprint_width_m, r.peak_pressure_pa,
                    r.newton_iterations});
  out << ftire::app::static_table(rows, torsion);
  if (const double kz = res.vertical_stiffness_n_m(); kz > 0.0)
    out << "\n  vertical stiffness dFz/dd over the last vertical step: " << ftire::format_display(kz * 1e-3, 4)
        << " N/mm\n";
  std::fputs(out.str().c_str(), stdout);

  if (!sc.csv.empty()) {
    const std::vector<ftire::CsvColumn> cols = ftire::app::static_csv(rows);
    ftire::write_file_atomic(sc.csv, [&](std::ostream& os) { ftire::write_csv(os, cols); }, inputs);
  }
  if (!sc.json.empty()) {
    Json j = Json::object();
    j.set("case", name);
    j.set("dof", t.model->belt().dof_count());
    j.set("pressure_pa", o.pressure);
    j.set("camber_rad", o.camber_rad);
    j.set("belt_segments", t.model->belt().node_count());
    j.set("contact_elements", t.model->tread().element_count());
    j.set("vertical_stiffness_n_per_m", res.vertical_stiffness_n_m());
    Json steps = Json::array();
    for (size_t k = 0; k < res.steps.size(); ++k) {
      Json js = ftire::app::static_step_json(rows[k], torsion);
      js.set("elements_in_contact", res.steps[k].elements_in_contact);
      steps.push(std::move(js));
    }
    j.set("steps", std::move(steps));
    j.set("solve_time_s", res.solve_time_s);
    ftire::app::write_json(sc.json, j, inputs);
  }
  return 0;
}

// ---- cleat -----------------------------------------------------------------------------------

struct CleatCliOptions {
  std::string tire, speed, load, axle_height, cleat, rig = "flat", duration, step, pressure, rolling_radius, csv,
      tydex, json, lead_in, noise, offset, drift, measurement_id;
  unsigned long seed = 1;
};

int run_cleat(const ftire::app::CommonOptions& common, const CleatCliOptions& cc) {
  ftire::CleatTestOptions o;
  o.speed = parse_option_quantity("--speed", cc.speed, ftire::Dimension::kSpeed, "60 km/h");
  if (cc.load.empty() == cc.axle_height.empty())
    throw ftire::InputError("give exactly one of --load (preload Fz, then the axle is held) and --axle-height");
  if (!cc.load.empty()) o.load_n = parse_option_quantity("--load", cc.load, ftire::Dimension::kForce, "4000 N");
  if (!cc.axle_height.empty())
    o.axle_height_m = parse_option_quantity("--axle-height", cc.axle_height, ftire::Dimension::kLength, "295 mm");
  const ftire::RoadSpec spec = ftire::read_road_spec_or_file(cc.cleat);
  if (!std::holds_alternative<ftire::CleatSpec>(spec))
    throw ftire::InputError("--cleat: expected a cleat (SPEC or road file of type cleat), found a road of type " + ftire::road_type_name(spec));
  o.cleat = std::get<ftire::CleatSpec>(spec);
  if (cc.rig.rfind("drum:", 0) == 0) {
    o.drum_radius_m = parse_option_quantity("--rig drum:RADIUS", cc.rig.substr(5), ftire::Dimension::kLength, "1.25 m");
  } else if (cc.rig != "flat") {
    throw ftire::InputError("--rig: expected flat or drum:RADIUS (e.g. drum:1.25m), found '" + cc.rig + "'");
  }
  if (!cc.duration.empty())
    o.duration_s = parse_option_quantity("--duration", cc.duration, ftire::Dimension::kTime, "0.1 s");
  if (!cc.step.empty()) o.step_s = parse_option_quantity("--step", cc.step, ftire::Dimension::kTime, "0.5 ms");
  if (!cc.lead_in.empty()) o.lead_in_m = parse_option_quantity("--lead-in", cc.lead_in, ftire::Dimension::kLength, "0.3 m");
  ftire::MeasurementErrors errors;
  errors.seed = cc.seed;
  if (!cc.noise.empty()) errors.noise = parse_option_quantity("--add-noise", cc.noise, ftire::Dimension::kForce, "20 N");
  // offset and drift may have either sign
  const auto signed_force = [](const std::string& option, const std::string& text) {
    const ftire::QuantityParse q = ftire::parse_quantity(text, ftire::Dimension::kForce);
    if (!q.value_si) throw ftire::InputError(option + ": expected a force (e.g. -30 N), found '" + text + "' (" + q.error + ")");
    return *q.value_si;
  };
  if (!cc.offset.empty()) errors.offset = signed_force("--add-offset", cc.offset);
  if (!cc.drift.empty()) errors.drift_per_s = signed_force("--add-drift", cc.drift);
  const bool add_errors = errors.noise != 0.0 || errors.offset != 0.0 || errors.drift_per_s != 0.0;
  if (add_errors && cc.tydex.empty())
    throw ftire::UsageError("--add-noise, --add-offset and --add-drift apply to the --tydex output only");
  if (!(errors.noise >= 0.0)) throw ftire::InputError("--add-noise: expected a standard deviation >= 0");
  const RigInputs rig = load_rig_inputs(cc.tire, cc.pressure, {cc.csv, cc.json, cc.tydex});
  const LoadedTire& t = rig.tire;
  const std::vector<std::string>& inputs = rig.inputs;
  o.pressure = rig.pressure;
  if (!cc.rolling_radius.empty())
    o.rolling_radius_m = parse_option_quantity("--rolling-radius", cc.rolling_radius, ftire::Dimension::kLength, "0.305 m");
  o.simulation.max_rim_rotation_per_step = t.file.basic.discretization.max_rim_rotation_per_step;
  if (std::string e = o.Validate(); !e.empty()) throw ftire::InputError("cleat options: " + e);

  ftire::app::log(common, "cleat test: " + t.file.basic.identification.size + " at " +
                              ftire::format_display(o.speed * 3.6, 4) + " km/h, " + pressure_text(o.pressure));
  const ftire::CleatTestResult r = ftire::run_cleat_test(*t.model, o);
  if (!r.converged) throw ftire::NumericalError("ftire-sim cleat: " + r.message);

  // summary on stdout: preload, then the peaks over the run
  const auto span = [](const std::vector<double>& v) {
    double lo = v.front(), hi = v.front();
    for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
    return std::pair{lo, hi};
  };
  const auto [fx_lo, fx_hi] = span(r.fx_n);
  const auto [fz_lo, fz_hi] = span(r.fz_n);
  std::ostringstream out;
  out << "FTire cleat test: " << t.file.basic.identification.size << ", " << (o.drum_radius_m ? "drum" : "flat")
      << " rig, cleat " << fixed(o.cleat.cleat.width * 1e3, 1) << " x " << fixed(o.cleat.cleat.height * 1e3, 1)
      << " mm, " << fixed(o.speed * 3.6, 1) << " km/h, " << pressure_text(o.pressure) << "\n"
      << "  axle held at " << fixed(r.axle_height_m * 1e3, 2) << " mm (preload Fz " << fixed(r.preload_n, 1)
      << " N), spin " << fixed(r.spin_rad_s, 3) << " rad/s (rolling radius " << fixed(1e3 * r.rolling_radius_m, 2)
      << " mm" << (cc.rolling_radius.empty() ? ", free rolling; rolling resistance " + fixed(r.rolling_resistance_n, 1) + " N" : "")
      << ")\n"
      << "  Fx " << fixed(fx_lo, 1) << " .. " << fixed(fx_hi, 1) << " N, Fz " << fixed(fz_lo, 1) << " .. "
      << fixed(fz_hi, 1) << " N (tire on rim, C-axis)\n"
      << "  " << r.time_s.size() - 1 << " steps of " << ftire::format_display(o.step_s * 1e3, 4) << " ms, "
      << r.substeps << " substeps; " << fixed(r.simulated_time_s, 4) << " s simulated in " << fixed(r.cpu_time_s, 3)
      << " s CPU (real-time factor " << ftire::format_display(r.real_time_factor(), 3) << ")\n";
  std::fputs(out.str().c_str(), stdout);

  if (!cc.csv.empty()) {
    std::vector<ftire::CsvColumn> cols = {{"time", "s", r.time_s}, {"x", "m", r.x_m},   {"fx", "N", r.fx_n},
                                          {"fy", "N", r.fy_n},     {"fz", "N", r.fz_n}, {"mx", "N m", r.mx_nm},
                                          {"my", "N m", r.my_nm},  {"mz", "N m", r.mz_nm}};
    ftire::write_file_atomic(cc.csv, [&](std::ostream& os) { ftire::write_csv(os, cols); }, inputs);
  }
  if (!cc.json.empty()) {
    Json j = Json::object();
    j.set("real_time_factor", r.real_time_factor());
    j.set("simulated_time_s", r.simulated_time_s);
    j.set("cpu_time_s", r.cpu_time_s);
    j.set("belt_segments", t.model->belt().node_count());
    j.set("contact_elements", t.model->tread().element_count());
    j.set("substeps", static_cast<double>(r.substeps));
    j.set("speed_mps", o.speed);
    j.set("pressure_pa", o.pressure);
    j.set("axle_height_m", r.axle_height_m);
    j.set("preload_n", r.preload_n);
    j.set("spin_rad_s", r.spin_rad_s);
    j.set("rolling_radius_m", r.rolling_radius_m);
    j.set("rolling_resistance_n", r.rolling_resistance_n);
    j.set("rig", o.drum_radius_m ? "drum" : "flat");
    Json ch = Json::object();
    ch.set("time_s", Json(r.time_s));
    ch.set("x_m", Json(r.x_m));
    ch.set("fx_n", Json(r.fx_n));
    ch.set("fy_n", Json(r.fy_n));
    ch.set("fz_n", Json(r.fz_n));
    ch.set("mx_nm", Json(r.mx_nm));
    ch.set("my_nm", Json(r.my_nm));
    ch.set("mz_nm", Json(r.mz_nm));
    j.set("channels", std::move(ch));
    ftire::app::write_json(cc.json, j, inputs);
  }
  if (!cc.tydex.empty()) {
    ftire::TydexWriteInfo info;
    info.measurement_id = cc.measurement_id.empty() ? "ftire-sim-cleat" : cc.measurement_id;
    info.tire = t.file.basic.identification.size + " (" + cc.tire + ", sha256 " + ftire::sha256_hex(ftire::read_text_file(cc.tire)).substr(0, 16) + ")";
    info.synthetic = true;
    info.comments.push_back("SYNTHETIC: simulated by FTire, not measured.");
    if (add_errors)
      info.comments.push_back("Synthetic measurement errors added to every force (moments: times 0.3 m): noise " +
                              ftire::format_display(errors.noise) + " N std, offset " + ftire::format_display(errors.offset) +
                              " N, drift " + ftire::format_display(errors.drift_per_s) + " N/s, seed " + std::to_string(cc.seed) + ".");
    ftire::TydexFile f = ftire::cleat_test_tydex(r, o, info);
    if (add_errors) ftire::add_measurement_errors(f, errors);
    ftire::write_text_atomic(cc.tydex, ftire::format_tydex(f), inputs);
  }
  return 0;
}


// ---- sweep -----------------------------------------------------------------------------------

struct SweepCliOptions {
  std::string tire, kind, load, speed, range, pressure, rolling_radius, csv, json;
};

// START:STOP:STEP of slip angles (SI rad or with a unit, "2 deg") or slip ratios (plain numbers)
std::vector<double> parse_range(const std::string& text, bool angle) {
  std::vector<std::string> parts;
  std::string cur;
  for (char ch : text) {
    if (ch == ':') {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  parts.push_back(cur);
  if (parts.size() != 3)
    throw ftire::InputError("--range: expected START:STOP:STEP (e.g. \"-8deg:8deg:2deg\" or \"-0.2:0.2:0.05\"), found '" +
                            text + "'");
  double v[3];
  for (int i = 0; i < 3; ++i)
    v[i] = angle ? parse_option_quantity("--range", parts[static_cast<size_t>(i)], ftire::Dimension::kAngle, "2 deg", true)
                 : parse_option_quantity("--range", parts[static_cast<size_t>(i)], ftire::Dimension::kDimensionless,
                                         "0.05", true);
  if (!(v[2] > 0.0) || !(v[1] >= v[0]) || (v[1] - v[0]) / v[2] > 200)
    throw ftire::InputError("--range: expected START <= STOP and 0 < STEP with at most 200 points, found '" + text + "'");
  std::vector<double> pts;
  for (int k = 0; v[0] + k * v[2] <= v[1] + 1e-9 * v[2]; ++k) pts.push_back(v[0] + k * v[2]);
  return pts;
}

int run_sweep(const ftire::app::CommonOptions& common, const SweepCliOptions& sc) {
  ftire::SweepOptions o;
  if (sc.kind == "side-force") o.kind = ftire::SweepOptions::Kind::kSideForce;
  else if (sc.kind == "mu-slip") o.kind = ftire::SweepOptions::Kind::kMuSlip;
  else throw ftire::InputError("--kind: expected side-force or mu-slip, found '" + sc.kind + "'");
  const bool side = o.kind == ftire::SweepOptions::Kind::kSideForce;
  o.load_n = parse_option_quantity("--load", sc.load, ftire::Dimension::kForce, "4000 N");
  o.speed = parse_option_quantity("--speed", sc.speed, ftire::Dimension::kSpeed, "60 km/h");
  o.points = parse_range(sc.range.empty() ? (side ? "-8deg:8deg:2deg" : "-0.2:0.2:0.05") : sc.range, side);
  const RigInputs rig = load_rig_inputs(sc.tire, sc.pressure, {sc.csv, sc.json});
  const LoadedTire& t = rig.tire;
  const std::vector<std::string>& inputs = rig.inputs;
  o.pressure = rig.pressure;
  if (!sc.rolling_radius.empty())
    o.rolling_radius_m = parse_option_quantity("--rolling-radius", sc.rolling_radius, ftire::Dimension::kLength, "0.305 m");
  o.simulation.max_rim_rotation_per_step = t.file.basic.discretization.max_rim_rotation_per_step;
  if (std::string e = o.Validate(); !e.empty()) throw ftire::InputError("sweep options: " + e);
  ftire::app::log(common, "sweep " + sc.kind + ": " + std::to_string(o.points.size()) + " points at " +
                              ftire::format_display(o.speed * 3.6, 4) + " km/h, Fz " + ftire::format_display(o.load_n, 5) + " N");
  const ftire::SweepResult r = ftire::run_sweep(*t.model, o);
  if (!r.converged) throw ftire::NumericalError("ftire-sim sweep: " + r.message);
  std::ostringstream out;
  out << "FTire " << sc.kind << " sweep: " << t.file.basic.identification.size << ", " << fixed(o.speed * 3.6, 1)
      << " km/h, preload " << fixed(o.load_n, 0) << " N (axle held at " << fixed(1e3 * r.axle_height_m, 2)
      << " mm, rolling radius " << fixed(1e3 * r.rolling_radius_m, 2) << " mm), "
      << pressure_text(o.pressure) << "\n  steady-state means, tire on rim, C-axis (x forward, y left, z up)"
      << (side ? "; slip angle tan(alpha) = -v_y / v_x" : "; slip ratio kappa = Omega r_e / V - 1") << "\n\n"
      << pad_left(side ? "alpha [deg]" : "kappa [-]", 12) << pad_left("Fx [N]", 10) << pad_left("Fy [N]", 10)
      << pad_left("Fz [N]", 10) << pad_left("Mx [N m]", 10) << pad_left("My [N m]", 10) << pad_left("Mz [N m]", 10)
      << pad_left("sliding", 9) << pad_left("relax [mm]", 12) << "\n";
  for (const auto& p : r.points)
    out << pad_left(side ? fixed(p.slip * 180.0 / std::numbers::pi, 2) : fixed(p.slip, 3), 12)
        << pad_left(fixed(p.force_c.x(), 1), 10) << pad_left(fixed(p.force_c.y(), 1), 10)
        << pad_left(fixed(p.force_c.z(), 1), 10) << pad_left(fixed(p.moment_c.x(), 2), 10)
        << pad_left(fixed(p.moment_c.y(), 2), 10) << pad_left(fixed(p.moment_c.z(), 2), 10)
        << pad_left(fixed(p.sliding_share, 3), 9) << pad_left(fixed(1e3 * p.relaxation_length_m, 1), 12) << "\n";
  std::fputs(out.str().c_str(), stdout);
  std::vector<double> slip, fx, fy, fz, mx, my, mz, sl, relax;
  for (const auto& p : r.points) {
    slip.push_back(p.slip);
    fx.push_back(p.force_c.x());
    fy.push_back(p.force_c.y());
    fz.push_back(p.force_c.z());
    mx.push_back(p.moment_c.x());
    my.push_back(p.moment_c.y());
    mz.push_back(p.moment_c.z());
    sl.push_back(p.sliding_share);
    relax.push_back(p.relaxation_length_m);
  }
  if (!sc.csv.empty()) {
    const std::vector<ftire::CsvColumn> cols = {
        {side ? "slip_angle" : "slip_ratio", side ? "rad" : "-", slip}, {"fx", "N", fx}, {"fy", "N", fy},
        {"fz", "N", fz}, {"mx", "N m", mx}, {"my", "N m", my}, {"mz", "N m", mz}, {"sliding_share", "-", sl},
        {"relaxation_length", "m", relax}};
    ftire::write_file_atomic(sc.csv, [&](std::ostream& os) { ftire::write_csv(os, cols); }, inputs);
  }
  if (!sc.json.empty()) {
    Json j = Json::object();
    j.set("kind", sc.kind);
    j.set("speed_mps", o.speed);
    j.set("load_n", o.load_n);
    j.set("pressure_pa", o.pressure);
    j.set("axle_height_m", r.axle_height_m);
    j.set("rolling_radius_m", r.rolling_radius_m);
    j.set(side ? "slip_angle_rad" : "slip_ratio", Json(slip));
    j.set("fx_n", Json(fx));
    j.set("fy_n", Json(fy));
    j.set("fz_n", Json(fz));
    j.set("mx_nm", Json(mx));
    j.set("my_nm", Json(my));
    j.set("mz_nm", Json(mz));
    j.set("sliding_share", Json(sl));
    j.set("relaxation_length_m", Json(relax));
    j.set("cpu_time_s", r.cpu_time_s);
    ftire::app::write_json(sc.json, j, inputs);
  }
  return 0;
}


// ---- run -------------------------------------------------------------------------------------

struct RunCliOptions {
  std::string tire, scenario, csv, json;
};

int run_scenario_cli(const ftire::app::CommonOptions& common, const RunCliOptions& rc) {
  const ftire::Scenario sc = ftire::read_scenario_file(rc.scenario);
  const LoadedTire t = load_tire(rc.tire);
  const std::vector<std::string> inputs = {rc.tire, rc.scenario};
  ftire::ensure_not_an_input(rc.csv, inputs);
  ftire::ensure_not_an_input(rc.json, inputs);
  ftire::FTireSimulationOptions so;
  so.max_rim_rotation_per_step = t.file.basic.discretization.max_rim_rotation_per_step;
  ftire::app::log(common, "scenario " + rc.scenario + ": " + ftire::format_display(sc.duration, 4) + " s in steps of " +
                              ftire::format_display(sc.step * 1e3, 4) + " ms on a road of type " +
                              ftire::road_type_name(sc.road));
  const ftire::ScenarioResult r = ftire::run_scenario(*t.model, sc, t.file.basic.operating.nominal_pressure, so);
  if (!r.converged) throw ftire::NumericalError("ftire-sim run: " + r.message);
  const double simulated = r.channels.at("time").back();
  std::ostringstream out;
  out << "FTire run: " << t.file.basic.identification.size << ", scenario " << rc.scenario << "\n  "
      << r.channels.at("time").size() - 1 << " steps, " << r.substeps << " substeps; " << fixed(simulated, 4)
      << " s simulated in " << fixed(r.cpu_time_s, 3) << " s (real-time factor "
      << ftire::format_display(simulated > 0 ? r.cpu_time_s / simulated : 0.0, 3) << ")\n";
  for (const std::string& c : sc.outputs) {
    const auto& v = r.channels.at(c);
    double lo = v.front(), hi = v.front();
    for (double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
    out << "  " << pad_left(c, 20) << "  " << ftire::format_display(lo, 6) << " .. " << ftire::format_display(hi, 6)
        << "\n";
  }
  std::fputs(out.str().c_str(), stdout);
  std::map<std::string, std::string> unit;
  for (const auto& [name, u] : ftire::scenario_channel_names()) unit[name] = u;
  if (!rc.csv.empty()) {
    std::vector<ftire::CsvColumn> cols = {{"time", "s", r.channels.at("time")}};
    for (const std::string& c : sc.outputs) cols.push_back({c, unit[c], r.channels.at(c)});
    ftire::write_file_atomic(rc.csv, [&](std::ostream& os) { ftire::write_csv(os, cols); }, inputs);
  }
  if (!rc.json.empty()) {
    Json j = Json::object();
    j.set("scenario", rc.scenario);
    j.set("simulated_time_s", simulated);
    j.set("cpu_time_s", r.cpu_time_s);
    j.set("real_time_factor", simulated > 0 ? r.cpu_time_s / simulated : 0.0);
    Json ch = Json::object();
    ch.set("time_s", Json(r.channels.at("time")));
    for (const std::string& c : sc.outputs) {
      std::string key = c;
      const std::string& u = unit[c];
      if (u == "N") key += "_n";
      else if (u == "N m") key += "_nm";
      else if (u == "m") key += "_m";
      else if (u == "m^2") key += "_m2";
      else if (u == "Pa") key += "_pa";
      ch.set(key, Json(r.channels.at(c)));
    }
    j.set("channels", std::move(ch));
    ftire::app::write_json(rc.json, j, inputs);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "ftire-sim: run an FTire tire data file through test rigs and inspect tire data.\n"
      "Units: SI in all outputs; forces of the road on the tire, rim forces in the C-axis system\n"
      "(ISO 8855 / TYDEX: x forward, y left along the spin axis, z up).\n\n"
      "Sample runs:\n"
      "  ftire-sim check designs/205_55R16/ftire.yaml\n"
      "  ftire-sim size \"205/55 R16 91V\"\n"
      "  ftire-sim info my-tire.yaml --json info.json   (preprocesses stale basic data, appends it)\n"
      "  ftire-sim modal my-tire.yaml --pressure \"2.0 bar\"\n"
      "  ftire-sim static designs/205_55R16/ftire.yaml --case flat --deflection \"20 mm\"\n"
      "  ftire-sim cleat designs/205_55R16/ftire.yaml --speed \"30 km/h\" --load \"4000 N\" --cleat 20x20",
      "ftire-sim"};
  ftire::app::CommonOptions common;
  ftire::app::add_common_options(app, common);
  app.require_subcommand(1);

  std::string tire_path, json_path, designation;

  StaticCliOptions st;
  auto* stat = app.add_subcommand(
      "static",
      "FTire/static: a static load case of the standing tire, with the cases, options and JSON of\n"
      "fetire-calc static: the rim is placed where the tread touches the road (d = 0) and lowered in steps\n"
      "(--deflection: deflection control; --load or neither: load control to that force or to the file's\n"
      "nominal load); lateral, longitudinal and torsion then move the road along y or x, or turn it, at high\n"
      "friction (mu = 3). Cases: flat, cleat-transversal, cleat-longitudinal, camber-flat, camber-cleat (need\n"
      "--camber), lateral, longitudinal, torsion. Table per step: deflection, forces of the road on the tire and\n"
      "moments about the wheel centre (C-axis: x forward, y left, z up), travel, contact area, footprint length\n"
      "and width, peak contact pressure.\n"
      "Sample run: ftire-sim static designs/205_55R16/ftire.yaml --case flat --deflection \"20 mm\" --json s.json");
  stat->add_option("TIRE", st.tire, "Tire data file with internal data (YAML, docs/data-file.md)")->required();
  stat->add_option("--case", st.load_case, "Load case (see above)")->required();
  stat->add_option("--pressure", st.pressure, "Inflation (gauge) pressure: Pa or e.g. \"2.2 bar\" (default: nominal)");
  stat->add_option("--deflection", st.deflection, "Final deflection from first contact: m or e.g. \"20 mm\"");
  stat->add_option("--load", st.load, "Final Fz: N or e.g. \"4000 N\" (load control; default: the nominal load)");
  stat->add_option("--camber", st.camber, "Camber (ISO inclination, positive: top of the wheel to -y): e.g. \"4 deg\"");
  stat->add_option("--cleat", st.cleat, "Cleat SPEC (default \"20x10\") or road file (docs/roads.md)");
  stat->add_option("--travel", st.travel, "Road travel (default \"10 mm\") or turn of torsion (default \"3 deg\")");
  stat->add_option("--steps", st.steps, "Deflection steps")->check(CLI::Range(1, 1000))->capture_default_str();
  stat->add_option("--tangential-steps", st.tangential_steps, "Steps of the tangential stage")
      ->check(CLI::Range(1, 1000))->capture_default_str();
  stat->add_option("--csv", st.csv, "Write the steps as CSV to this file");
  stat->add_option("--json", st.json, "Write the steps as JSON to this file");

  RunCliOptions rn;
  auto* run = app.add_subcommand(
      "run",
      "Run a scenario file (docs/ftire-tread.md, \"Scenarios\"): a road (cleat SPEC, road file or inline),\n"
      "the rim motion as tables over time (x, y, z [m], camber, yaw [rad], spin rate [rad/s]; world frame: x\n"
      "forward, y left, z up, road at z = 0), the pressure (constant or a table), duration and step, the output\n"
      "channels (forces of the tire on the rim, C-axis, moments about its centre [N, N m], contact data).\n"
      "Sample run: ftire-sim run designs/205_55R16/ftire.yaml --scenario designs/205_55R16/scenarios/cleat.yaml "
      "--csv run.csv");
  run->add_option("TIRE", rn.tire, "Tire data file with internal data")->required();
  run->add_option("--scenario", rn.scenario, "Scenario YAML file")->required();
  run->add_option("--csv", rn.csv, "Write the channels as CSV");
  run->add_option("--json", rn.json, "Write the channels as JSON");

  SweepCliOptions sw;
  auto* sweep = app.add_subcommand(
      "sweep",
      "Steady-state sweeps: the tire is preloaded standing to --load, the axle held at that height, and at\n"
      "each point it rolls at --speed on a flat road until steady (0.8 m) and the forces are averaged over\n"
      "0.2 m. side-force: the wheel is yawed by the slip angle (tan alpha = -v_y / v_x, points in rad or\n"
      "with a unit, default -8deg:8deg:2deg) -> Fy(alpha), Mz(alpha); mu-slip: spin (1 + kappa) V / r_e\n"
      "(default -0.2:0.2:0.05) -> Fx(kappa). Forces of the tire on the rim, C-axis [N, N m], and the\n"
      "relaxation length: the distance rolled until the force reaches 1 - 1/e of its steady value.\n"
      "Sample run: ftire-sim sweep designs/205_55R16/ftire.yaml --kind side-force --load \"4000 N\" "
      "--speed \"36 km/h\" --range=-4deg:4deg:2deg");
  sweep->add_option("TIRE", sw.tire, "Tire data file with internal data")->required();
  sweep->add_option("--kind", sw.kind, "side-force or mu-slip")->required();
  sweep->add_option("--load", sw.load, "Preload Fz: N or e.g. \"4000 N\"")->required();
  sweep->add_option("--speed", sw.speed, "Rolling speed: m/s or e.g. \"60 km/h\"")->required();
  sweep->add_option("--range", sw.range, "START:STOP:STEP of slip angles or slip ratios");
  sweep->add_option("--pressure", sw.pressure, "Inflation (gauge) pressure (default: nominal)");
  sweep->add_option("--rolling-radius", sw.rolling_radius,
                    "Rolling radius r_e of the spin (default: the model's free rolling, M_y = 0, found first)");
  sweep->add_option("--csv", sw.csv, "Write the points as CSV");
  sweep->add_option("--json", sw.json, "Write the points as JSON");

  CleatCliOptions cl;
  auto* cleat = app.add_subcommand(
      "cleat",
      "Fixed-axle cleat test: the tire is preloaded standing (--load) or placed (--axle-height), the axle is\n"
      "held at that height and the tire rolls at --speed over the cleat (flat rig: the rim moves forward,\n"
      "the cleat's centre 0.5 m ahead; drum rig: the drum surface moves, its cleat reaching the top after\n"
      "0.5 m). Spin at free rolling (zero drive torque, found first) unless --rolling-radius. Channels every step: time, x, forces of the tire on\n"
      "the rim and moments about its centre in the C-axis system (x forward, y left, z up) [s, m, N, N m].\n"
      "Sample run: ftire-sim cleat designs/205_55R16/ftire.yaml --speed \"30 km/h\" --load \"4000 N\" "
      "--cleat 20x20 --json c.json");
  cleat->add_option("TIRE", cl.tire, "Tire data file with internal data")->required();
  cleat->add_option("--speed", cl.speed, "Rolling speed: m/s or e.g. \"60 km/h\"")->required();
  cleat->add_option("--load", cl.load, "Static preload Fz before the axle is held: N or e.g. \"4000 N\"");
  cleat->add_option("--axle-height", cl.axle_height, "Axle height above the road (drum top): m or e.g. \"295 mm\"");
  cleat->add_option("--cleat", cl.cleat, "Cleat SPEC (e.g. 20x20, 20x10:profile=trapezoid:edge=3mm) or road file")
      ->required();
  cleat->add_option("--rig", cl.rig, "flat or drum:RADIUS (e.g. drum:1.25m)")->capture_default_str();
  cleat->add_option("--duration", cl.duration, "Simulated time (default: 0.9 m of travel / speed)");
  cleat->add_option("--step", cl.step, "Integration and output step (default 0.5 ms)");
  cleat->add_option("--pressure", cl.pressure, "Inflation (gauge) pressure (default: nominal)");
  cleat->add_option("--rolling-radius", cl.rolling_radius,
                    "Rolling radius r_e of the spin (default: the model's free rolling, M_y = 0, found first)");
  cleat->add_option("--csv", cl.csv, "Write the channels as CSV");
  cleat->add_option("--tydex", cl.tydex,
                    "Write the test as TYDEX 1.3 (docs/tydex.md): conditions as constants, FX FYW FZW MXW MYW MZW (W-axis)");
  cleat->add_option("--lead-in", cl.lead_in, "Distance rolled before the cleat's centre (default 0.5 m)");
  cleat->add_option("--add-noise", cl.noise, "Synthetic measurement: white noise std added to the TYDEX forces [N] (moments x 0.3 m)");
  cleat->add_option("--add-offset", cl.offset, "Synthetic measurement: constant offset added to the TYDEX forces [N]");
  cleat->add_option("--add-drift", cl.drift, "Synthetic measurement: linear drift added to the TYDEX forces [N per s]");
  cleat->add_option("--seed", cl.seed, "Seed of the synthetic noise (default 1)");
  cleat->add_option("--measurement-id", cl.measurement_id, "MEASID written to the TYDEX header");
  cleat->add_option("--json", cl.json, "Write the channels and run figures as JSON");
  std::string modal_pressure, modal_load;
  auto* modal = app.add_subcommand(
      "modal",
      "FTire/modal: modes of the belt linearized on a fixed rim at rest (unloaded, inflated), friction\n"
      "elements stuck and Maxwell elements relaxed: frequency [Hz], projected modal damping ratio, plane\n"
      "(in: x-z wheel plane, out), circumferential wave number n, multiplicity (cos/sin pairs merged) and\n"
      "the names of DESIGN section 5 (in_plane_rotation, in_plane_translation, in_plane_bending_n,\n"
      "out_of_plane_translation, out_of_plane_rotation, out_of_plane_bending_n, ...); JSON as\n"
      "fetire-calc modal. --load: the tire standing on a flat road preloaded to that Fz (belt and contact\n"
      "tangents, tread stuck; the symmetric part of K is solved and its asymmetry reported).\n"
      "Sample run: ftire-sim modal designs/205_55R16/ftire.yaml --pressure \"2.0 bar\" --json modal.json");
  modal->add_option("TIRE", tire_path, "Tire data file (YAML, docs/data-file.md)")->required();
  modal->add_option("--pressure", modal_pressure, "Inflation (gauge) pressure (default: nominal)");
  modal->add_option("--load", modal_load, "Vertical load of the standing tire: N or e.g. \"4000 N\"");
  modal->add_option("--json", json_path, "Write the modes as JSON to this file");

  TransferCliOptions tr;
  auto* transfer = app.add_subcommand(
      "transfer",
      "Transfer functions of the linearized FTire model standing on a flat road, preloaded to --load:\n"
      "H(f) = output / input for a small harmonic hub displacement (hub-x, hub-y, hub-z [m], world axes) and\n"
      "an output force of the tire on the rim (fx, fy, fz [N], C-axis) or the moment my [N m]; dry friction\n"
      "linearized as stuck, Maxwell elements as their complex stiffness. Table: f [Hz], |H|, phase [deg], Re, Im.\n"
      "Sample run: ftire-sim transfer my-tire.yaml --input hub-z --output fz --freq 1:200:1 --csv h.csv");
  transfer->add_option("TIRE", tr.tire, "Tire data file")->required();
  transfer->add_option("--input", tr.input, "hub-x, hub-y or hub-z")->required();
  transfer->add_option("--output", tr.output, "fx, fy, fz or my")->required();
  transfer->add_option("--freq", tr.freq, "START:STOP:STEP [Hz]")->capture_default_str();
  transfer->add_option("--load", tr.load, "Preload Fz (default: the nominal load)");
  transfer->add_option("--pressure", tr.pressure, "Inflation (gauge) pressure (default: nominal)");
  transfer->add_option("--csv", tr.csv, "Write the transfer function as CSV");
  transfer->add_option("--json", tr.json, "Write the transfer function as JSON");

  bool force = false;
  auto* info = app.add_subcommand(
      "info",
      "Internal data of a tire data file and how well each target is met: preprocesses the basic data\n"
      "first when the internal data is missing or stale (its basic-data hash or preprocessing version\n"
      "differ) and appends it to the file as its second document; otherwise evaluates the cached data.\n"
      "Table: every fitted target (modal frequencies [Hz] and damping ratios [-], static Fz [N] at a\n"
      "deflection) and every validation figure: target, what the model achieves, relative error.\n"
      "Exit 3 when a fitted target misses its tolerance (0.5 % frequencies, 1 % forces, 2 % damping).\n"
      "Sample run: ftire-sim info designs/205_55R16/ftire.yaml --json info.json");
  info->add_option("TIRE", tire_path, "Tire data file (YAML, docs/data-file.md)")->required();
  info->add_option("--json", json_path, "Write the targets and internal data as JSON to this file");
  info->add_flag("--force", force, "Preprocess even when the internal data is current or hand-set");
  bool rolling = false;
  info->add_flag("--rolling", rolling,
                 "Also fit the Maxwell elements to the slowest and fastest rolling curve (free-rolling runs: "
                 "slow; the cached data is not re-fitted unless --force)");

  auto* check = app.add_subcommand(
      "check",
      "Load a tire data file strictly and summarize it: identification, data sets, and whether\n"
      "its preprocessed internal data is current for its basic data.\n"
      "Sample run: ftire-sim check designs/205_55R16/ftire.yaml");
  check->add_option("TIRE", tire_path, "Tire data file (YAML, docs/data-file.md)")->required();
  check->add_option("--json", json_path, "Write the summary as JSON to this file");

  auto* size = app.add_subcommand(
      "size",
      "Dimensions of a tire size designation [m, kg, N, km/h, m/s]: section width, aspect\n"
      "ratio, sidewall height, rim and overall diameter, nominal rolling circumference, load\n"
      "capacity and speed rating.\n"
      "Sample run: ftire-sim size \"205/55 R16 91V\"");
  size->add_option("DESIGNATION", designation, "e.g. \"205/55 R16 91V\", \"315/80 R22.5 156/150L\"")->required();
  size->add_option("--json", json_path, "Write the dimensions as JSON to this file");

  return ftire::app::run(app, argc, argv, [&]() -> int {
    if (app.got_subcommand(check)) return run_check(tire_path, json_path);
    if (app.got_subcommand(info)) return run_info(tire_path, json_path, force, rolling);
    if (app.got_subcommand(transfer)) return run_transfer(common, tr);
    if (app.got_subcommand(modal)) return run_modal_cli(common, tire_path, modal_pressure, modal_load, json_path);
    if (app.got_subcommand(stat)) return run_static(common, st);
    if (app.got_subcommand(cleat)) return run_cleat(common, cl);
    if (app.got_subcommand(sweep)) return run_sweep(common, sw);
    if (app.got_subcommand(run)) return run_scenario_cli(common, rn);
    if (app.got_subcommand(size)) return run_size(designation, json_path);
    return 0;
  });
}
