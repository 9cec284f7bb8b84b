// FTire/calc (fetire/calc_cycle.h): the options' bounds, the mapping of case results onto the
// tire data file (synthetic results with known curves, no FE solve), and that every committed
// calc output is current with the design and template it was computed from (their sha256 in
// its provenance against the files as they are now; cheap, nothing is recomputed).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "fetire/calc_cycle.h"
#include "fetire/tire_design.h"
#include "ftire/atomic_file.h"
#include "ftire/error.h"
#include "ftire/sha256.h"
#include "ftire/tire_data.h"

namespace {

const std::string kSource = FTIRE_SOURCE_DIR;
const std::string kDesign = kSource + "/designs/205_55R16/design.yaml";

// ---- options

TEST(CalcCycleOptions, DefaultsAreValidOnceThePressuresAreSet) {
  fetire::CalcCycleOptions o;
  EXPECT_NE(o.Validate(), "");  // no pressures yet
  o.nominal_pressure_pa = 2.5e5;
  o.second_pressure_pa = 2.0e5;
  EXPECT_EQ(o.Validate(), "");
  EXPECT_DOUBLE_EQ(o.cleat.cleat.width, 0.020);
  EXPECT_DOUBLE_EQ(o.cleat.cleat.height, 0.020);
  EXPECT_EQ(o.cleat.cleat.profile, ftire::CleatProfile::kRect);
  EXPECT_NEAR(o.camber_rad, 6.0 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_GE(o.vertical_steps, 5);
}

TEST(CalcCycleOptions, ValidateNamesTheField) {
  fetire::CalcCycleOptions o;
  o.nominal_pressure_pa = 2.5e5;
  o.second_pressure_pa = 2.5e5;
  EXPECT_NE(o.Validate().find("second_pressure_pa"), std::string::npos);
  o.second_pressure_pa = 2.0e5;
  o.vertical_steps = 4;
  EXPECT_NE(o.Validate().find("vertical_steps"), std::string::npos);
  o.vertical_steps = 6;
  o.camber_rad = 0.0;
  EXPECT_NE(o.Validate().find("camber_rad"), std::string::npos);
  o.camber_rad = 0.1;
  o.cleat.cleat.width = -1.0;
  EXPECT_NE(o.Validate().find("cleat.width"), std::string::npos);
}

// ---- mapping: a synthetic cycle with known numbers

fetire::StaticStepResult step(bool tangential, double d, double fz, double fx = 0.0, double fy = 0.0,
                              double mz = 0.0) {
  fetire::StaticStepResult r;
  r.tangential = tangential;
  r.deflection_m = d;
  r.force_n = Eigen::Vector3d(fx, fy, fz);
  r.moment_nm = Eigen::Vector3d(0.0, 0.0, mz);
  r.footprint_length_m = 0.12;
  r.footprint_width_m = 0.15;
  return r;
}

fetire::CalcCycleSummary synthetic_cycle(const fetire::TireDesign& design, const fetire::CalcCycleOptions& o) {
  fetire::CalcCycleSummary s;
  s.termination = fetire::Termination::kConverged;
  s.dof = 1000;
  s.n_circ = 36;
  s.n_mer = 13;
  s.mass_kg = 8.5;
  const double f_nom = design.operating.load_n;
  for (double p : {o.nominal_pressure_pa, o.second_pressure_pa}) {
    fetire::CalcInflation inf;
    inf.pressure_pa = p;
    inf.summary.termination = fetire::Termination::kConverged;
    s.inflations.push_back(inf);
    const double k = 2e5 * p / 2.5e5;  // N/m: linear curves, stiffer with pressure
    fetire::CalcCaseResult modal;
    modal.name = "modal";
    modal.pressure_pa = p;
    modal.modal = true;
    modal.converged = true;
    fetire::TireMode m1;
    m1.index = 1;
    m1.frequency_hz = 45.0;
    m1.damping_ratio = 0.03;
    m1.name = "out_of_plane_rotation";
    fetire::TireMode m2 = m1;
    m2.index = 2;
    m2.frequency_hz = 60.0;
    m2.name = "";  // unnamed: not in the file
    fetire::TireMode m3 = m1;
    m3.index = 3;
    m3.frequency_hz = 90.0;
    m3.name = "in_plane_translation";
    modal.modal_result.termination = fetire::Termination::kConverged;
    modal.modal_result.modes = {m1, m2, m3};
    s.cases.push_back(modal);
    for (const char* name : {"flat", "cleat-transversal", "cleat-longitudinal", "camber-flat", "camber-cleat",
                             "lateral", "longitudinal", "torsion"}) {
      fetire::CalcCaseResult c;
      c.name = name;
      c.pressure_pa = p;
      c.converged = std::string(name) != "camber-cleat";  // optional, left out
      c.required = std::string(name) != "camber-cleat";
      c.static_options.load_case = *fetire::parse_static_case(name);
      if (fetire::is_cleat_case(c.static_options.load_case)) c.static_options.cleat = o.cleat;
      if (fetire::is_camber_case(c.static_options.load_case)) c.static_options.camber_rad = o.camber_rad;
      const double f_end = std::string(name) == "flat" ? 1.5 * f_nom : f_nom;
      for (int i = 1; i <= 6; ++i) {
        const double f = f_end * i / 6.0;
        c.static_summary.steps.push_back(step(false, f / k, f));
      }
      c.static_summary.free_radius_m = 0.316;
      if (fetire::is_tangential_case(c.static_options.load_case)) {
        c.static_options.travel = std::string(name) == "torsion" ? 0.01 : 0.002;
        const double s_end = c.static_options.travel;
        const double d = c.static_summary.steps.back().deflection_m;
        if (std::string(name) == "lateral") c.static_summary.steps.push_back(step(true, d, f_nom, 0.0, 1.5e5 * s_end));
        if (std::string(name) == "longitudinal")
          c.static_summary.steps.push_back(step(true, d, f_nom, 2.5e5 * s_end, 0.0));
        if (std::string(name) == "torsion")
          c.static_summary.steps.push_back(step(true, d, f_nom, 0.0, 0.0, 4000.0 * s_end));
      }
      s.cases.push_back(c);
    }
  }
  return s;
}

TEST(CalcTireData, MapsEveryCaseOntoTheSchemaAndPassesTheStrictChecks) {
  const fetire::TireDesign design = fetire::load_tire_design(kDesign);
  fetire::CalcCycleOptions o;
  o.nominal_pressure_pa = design.operating.pressure_pa;
  o.second_pressure_pa = o.nominal_pressure_pa - 0.5e5;
  const fetire::CalcCycleSummary s = synthetic_cycle(design, o);
  fetire::CalcProvenance prov{"designs/205_55R16/design.yaml", std::string(64, 'a'),
                              "templates/passenger_car.yaml", std::string(64, 'b'), "0.1.0", "2026-12-17", ""};
  const ftire::TireData t = fetire::calc_tire_data(design, s, prov);
  EXPECT_NO_THROW(ftire::check_tire_data(t));

  // figures: the flat curve's slope, the secant stiffnesses over the travel
  const fetire::CalcFigures f = fetire::calc_figures(design, s, o.nominal_pressure_pa);
  EXPECT_NEAR(f.vertical_stiffness_n_m, 2e5, 1e-6);
  EXPECT_NEAR(f.nominal_deflection_m, design.operating.load_n / 2e5, 1e-12);
  EXPECT_NEAR(f.lateral_stiffness_n_m, 1.5e5, 1e-6);
  EXPECT_NEAR(f.longitudinal_stiffness_n_m, 2.5e5, 1e-6);
  EXPECT_NEAR(f.torsional_stiffness_nm_rad, 4000.0, 1e-9);

  // two pressures, nominal first; only named modes; camber_cleat left out, everything else there
  ASSERT_EQ(t.modal.size(), 2u);
  EXPECT_EQ(t.modal[0].pressure, o.nominal_pressure_pa);
  ASSERT_EQ(t.modal[0].modes.size(), 2u);
  EXPECT_EQ(t.modal[0].modes[0].name, "out_of_plane_rotation");
  EXPECT_EQ(t.modal[0].modes[1].name, "in_plane_translation");
  ASSERT_EQ(t.static_data.size(), 2u);
  const ftire::StaticDataSet& st = t.static_data[0];
  ASSERT_TRUE(st.flat && st.cleat_transversal && st.cleat_longitudinal && st.camber_flat);
  EXPECT_FALSE(st.camber_cleat);
  EXPECT_EQ(st.flat->deflection.size(), 6u);
  EXPECT_DOUBLE_EQ(st.flat->fz.back(), 1.5 * design.operating.load_n);
  EXPECT_DOUBLE_EQ(st.cleat_transversal->cleat.height, 0.020);
  EXPECT_DOUBLE_EQ(*st.lateral_stiffness, f.lateral_stiffness_n_m);
  EXPECT_DOUBLE_EQ(st.footprint->length, 0.12);
  ASSERT_EQ(st.rolling.size(), 2u);  // assumed
  EXPECT_DOUBLE_EQ(st.rolling[1].curve.fz[0], 1.05 * st.flat->fz[0]);

  // geometry from the design; the tread depth profile mirrored across the centre plane
  EXPECT_DOUBLE_EQ(t.geometry.rim_diameter, design.rim.bead_seat_diameter_m);
  EXPECT_DOUBLE_EQ(t.geometry.tread_width, design.tread.width_m);
  ASSERT_TRUE(std::holds_alternative<ftire::TreadDepthProfile>(t.geometry.tread_depth));
  const auto& prof = std::get<ftire::TreadDepthProfile>(t.geometry.tread_depth);
  EXPECT_EQ(prof.y.size(), 2 * design.tread.depth.y_m.size() - 1);
  EXPECT_DOUBLE_EQ(prof.y.front(), -prof.y.back());
  EXPECT_DOUBLE_EQ(t.mass.total, 8.5);
  // FTire's contact lines meet the longitudinal cleat (20 mm) on its top: an even count with a
  // spacing of at most half its width (162 mm tread: 18 lines, 9 mm), so that the central pair
  // lies at least a quarter width inside the cleat's edges
  const int lines = t.discretization.contact_lines;
  const double spacing = design.tread.width_m / lines;
  EXPECT_EQ(lines % 2, 0);
  EXPECT_LE(spacing, 0.5 * o.cleat.cleat.width + 1e-12);
  EXPECT_LE(0.5 * spacing, 0.25 * o.cleat.cleat.width + 1e-12);
  EXPECT_GE(lines, ftire::Discretization{}.contact_lines);
  EXPECT_LE(lines - 2, 2.0 * design.tread.width_m / o.cleat.cleat.width);  // no more than needed
  // r_e = R_free - d_nom / 3
  EXPECT_NEAR(t.geometry.rolling_circumference, 2.0 * std::numbers::pi * (0.316 - f.nominal_deflection_m / 3.0),
              1e-12);

  // provenance: both inputs, and what was not computed under assumed
  ASSERT_EQ(t.provenance.inputs.size(), 2u);
  EXPECT_EQ(t.provenance.inputs[1].path, "templates/passenger_car.yaml");
  for (const char* a : {"geometry.rolling_circumference", "friction.adhesion", "friction.sliding",
                        "mass.belt_fraction", "static[0].rolling", "static[1].rolling"})
    EXPECT_NE(std::find(t.provenance.assumed.begin(), t.provenance.assumed.end(), a), t.provenance.assumed.end())
        << a;
  EXPECT_NE(t.provenance.notes->find("camber_cleat"), std::string::npos);

  // the written text loads with the strict loader and reads back equal
  const std::string text = ftire::format_basic_data(t);
  const ftire::TireDataFile back = ftire::parse_tire_data(text, "calc.yaml");
  EXPECT_EQ(back.basic, t);
}

// ---- committed calc outputs are current with their inputs

// the inputs whose bytes no longer hash to what the file's provenance says (paths relative to
// the source tree), each as "path: reason"
std::vector<std::string> stale_inputs(const ftire::TireData& data) {
  std::vector<std::string> stale;
  for (const auto& in : data.provenance.inputs) {
    const std::filesystem::path path = std::filesystem::path(kSource) / in.path;
    if (!std::filesystem::exists(path)) {
      stale.push_back(in.path + ": missing");
      continue;
    }
    if (ftire::sha256_hex(ftire::read_text_file(path.string())) != in.sha256)
      stale.push_back(in.path + ": changed since the file was computed");
  }
  return stale;
}

// every data file under designs/ written by fetire-calc run
std::vector<std::filesystem::path> calc_outputs() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(kSource + "/designs")) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || name.rfind("ftire", 0) != 0 || e.path().extension() != ".yaml") continue;
    const ftire::TireDataFile f = ftire::load_tire_data_file(e.path().string());
    if (f.basic.provenance.tool && f.basic.provenance.tool->rfind("fetire-calc", 0) == 0) out.push_back(e.path());
  }
  return out;
}

TEST(CalcOutputs, CommittedOutputsAreCurrentWithTheirDesignAndTemplate) {
  const auto files = calc_outputs();
  ASSERT_FALSE(files.empty()) << "no committed fetire-calc output under designs/";
  for (const auto& path : files) {
    const ftire::TireDataFile f = ftire::load_tire_data_file(path.string());
    EXPECT_EQ(f.basic.provenance.inputs.size(), 2u) << path << ": expected the design and its template";
    for (const std::string& s : stale_inputs(f.basic))
      ADD_FAILURE() << path << " is out of date: " << s
                    << "; regenerate it with `fetire-calc run` (see docs/fetire-calc.md)";
  }
}

TEST(CalcOutputs, AChangedInputIsSeenAsStale) {
  const auto files = calc_outputs();
  ASSERT_FALSE(files.empty());
  ftire::TireData data = ftire::load_tire_data_file(files.front().string()).basic;
  ASSERT_FALSE(data.provenance.inputs.empty());
  EXPECT_TRUE(stale_inputs(data).empty());
  data.provenance.inputs.front().sha256[0] = data.provenance.inputs.front().sha256[0] == '0' ? '1' : '0';
  EXPECT_EQ(stale_inputs(data).size(), 1u);
  data.provenance.inputs.front().path = "designs/no_such/design.yaml";
  ASSERT_EQ(stale_inputs(data).size(), 1u);
  EXPECT_NE(stale_inputs(data).front().find("missing"), std::string::npos);
}

}  // namespace
