// Belt parameters from a tire data file (ftire/belt_parameters.h) and the hand-parameterized
// 205/55 R16 fixture tests/data/ftire/hand_205_55R16.yaml: it loads, its internal data are
// current and hand-parameterized, and the model built from them reproduces the modal data
// its basic data state (the targets of the hand derivation).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <set>
#include <sstream>

#include "ftire/belt_modal.h"
#include "ftire/belt_parameters.h"
#include "ftire/error.h"

namespace {

constexpr double kPi = std::numbers::pi;
const std::string kFixture = std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/hand_205_55R16.yaml";

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// the fixture's text with one line of the second document replaced
std::string edited(const std::string& from, const std::string& to) {
  std::string t = read_text(kFixture);
  const std::size_t at = t.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return t.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    ftire::belt_parameters_from(ftire::parse_tire_data(text, "edited.yaml"), "edited.yaml");
  } catch (const ftire::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BeltParameters, HandFixtureLoadsAndIsCurrentAndHandParameterized) {
  const ftire::TireDataFile f = ftire::load_tire_data_file(kFixture);
  ASSERT_TRUE(f.preprocessed.has_value());
  EXPECT_TRUE(f.preprocessed->hand_parameterized);
  EXPECT_EQ(f.preprocessed->basic_data_sha256, f.basic_sha256);
  const ftire::BeltParameters p = ftire::belt_parameters_from(f, kFixture);
  EXPECT_EQ(p.node_count, 100);
  EXPECT_DOUBLE_EQ(p.mass, 9.0 * 0.72);  // defaulted from the basic data
  EXPECT_GT(p.mass, 6.0);
  EXPECT_LT(p.mass, 7.0);
  EXPECT_DOUBLE_EQ(p.radius, 0.304);
  EXPECT_DOUBLE_EQ(p.reference_pressure, 2.5e5);
  EXPECT_DOUBLE_EQ(p.radial.stiffness, 1.35e6);
  EXPECT_DOUBLE_EQ(p.radial.friction_force, 300.0);
  EXPECT_DOUBLE_EQ(p.torsion.pressure_sensitivity, 0.2);
  EXPECT_TRUE(p.Validate().empty());
}

TEST(BeltParameters, FixtureModelReproducesItsModalData) {
  const ftire::TireDataFile f = ftire::load_tire_data_file(kFixture);
  const ftire::BeltModel model(ftire::belt_parameters_from(f, kFixture));
  for (const ftire::ModalDataSet& set : f.basic.modal) {
    ftire::BeltConditions c;
    c.pressure = set.pressure;
    const ftire::BeltModalSummary s =
        ftire::belt_modes(model, ftire::reference_state(model), c, {});
    ASSERT_TRUE(s.ok()) << s.BriefReport();
    // at the reference pressure the derivation is exact up to the ring-formula rounding
    // (1 %); at 2.0 bar the linear pressure law and the pre-tension p b R share the change
    const double tol = std::abs(set.pressure - 2.5e5) < 1.0 ? 0.01 : 0.03;
    for (const ftire::Mode& m : set.modes) {
      const ftire::BeltMode* bm = ftire::find_mode(s, m.name);
      ASSERT_NE(bm, nullptr) << m.name;
      std::printf("p = %.1f bar  %-26s data %6.2f Hz  model %7.2f Hz\n", set.pressure / 1e5,
                  m.name.c_str(), m.frequency, bm->frequency_hz);
      EXPECT_NEAR(bm->frequency_hz, m.frequency, tol * m.frequency) << m.name;
    }
    for (const char* other : {"in_plane_bending_2", "in_plane_bending_3", "in_plane_breathing",
                              "out_of_plane_bending_2", "torsion_0", "section_bending_0"}) {
      const ftire::BeltMode* bm = ftire::find_mode(s, other);
      ASSERT_NE(bm, nullptr) << other;
      std::printf("p = %.1f bar  %-26s model %7.2f Hz\n", set.pressure / 1e5, other, bm->frequency_hz);
    }
  }
}

TEST(BeltParameters, FixtureVerticalStiffnessFigures) {
  // the radial springs under a 0.135 m footprint alone: (k_r' + k_f') L = 203 N/mm (the per-node
  // radial stiffness times the nodes in the footprint) -- in the 200..250 N/mm range of the
  // measured flat curve. The linearized belt pressed flat over that footprint (rim fixed, the
  // footprint nodes' z prescribed, all else free) is stiffer: the pre-tensioned belt outside
  // the footprint carries load too (about 2 sqrt(T k_r') more). That figure is printed, and
  // bounded from below by the springs alone; the tread/contact model is not part of this.
  const ftire::TireDataFile f = ftire::load_tire_data_file(kFixture);
  const ftire::BeltParameters p = ftire::belt_parameters_from(f, kFixture);
  const double footprint = 0.135;
  const double springs = (p.radial.stiffness + p.radial.friction_stiffness) * footprint;
  EXPECT_GT(springs, 200e3);
  EXPECT_LT(springs, 250e3);

  const ftire::BeltModel model(p);
  ftire::BeltConditions c;
  c.pressure = 2.5e5;
  const ftire::BeltLinearization lin = ftire::linearize_belt(model, ftire::reference_state(model), c);
  std::vector<int> fixed, free;
  for (int i = 0; i < model.node_count(); ++i) {
    const bool in_patch = std::abs(model.node_angle(i) - kPi) * p.radius <= 0.5 * footprint;
    for (int k = 0; k < 5; ++k) (in_patch && k == 2 ? fixed : free).push_back(5 * i + k);
  }
  Eigen::MatrixXd kff(free.size(), free.size()), kfc(free.size(), fixed.size());
  for (std::size_t a = 0; a < free.size(); ++a) {
    for (std::size_t b = 0; b < free.size(); ++b) kff(a, b) = lin.stiffness(free[a], free[b]);
    for (std::size_t b = 0; b < fixed.size(); ++b) kfc(a, b) = lin.stiffness(free[a], fixed[b]);
  }
  const Eigen::VectorXd uf = kff.ldlt().solve(-kfc * Eigen::VectorXd::Ones(fixed.size()));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.dof_count());
  for (std::size_t a = 0; a < free.size(); ++a) u(free[a]) = uf(a);
  for (int k : fixed) u(k) = 1.0;
  const Eigen::VectorXd force = lin.stiffness * u;
  double total = 0.0;
  for (int k : fixed) total += force(k);
  std::printf("radial springs under the footprint %.0f N/mm; linearized flat footprint %.0f N/mm\n",
              springs / 1e3, total / 1e3);
  EXPECT_GT(total, springs);
}

TEST(BeltParameters, BadInternalDataIsReportedWithItsKeyPath) {
  EXPECT_NE(error_of(edited("belt_width_m:", "belt_widht_m:")).find("preprocessed.internal.belt_widht_m"),
            std::string::npos);
  EXPECT_NE(error_of(edited("belt_width_m: 0.15", "other_model_width: 0.15"))
                .find("preprocessed.internal.belt_width_m: expected the required belt value"),
            std::string::npos);
  EXPECT_NE(error_of(edited("belt_radial_damping_n_s_m2: 324", "belt_radial_damping_n_s_m2: -1"))
                .find("expected a value >= 0"),
            std::string::npos);
  EXPECT_NE(error_of(edited("belt_radius_m: 0.304", "belt_radius_m: [0.304, 0.305]"))
                .find("expected one number"),
            std::string::npos);
  // Maxwell spring without its damper: caught by the cross-field check
  EXPECT_NE(error_of(edited("belt_radial_maxwell_damping_n_s_m2: 150", "belt_radial_maxwell_damping_n_s_m2: 0"))
                .find("radial.maxwell_damping"),
            std::string::npos);
  // a first document alone
  std::string basic = read_text(kFixture);
  basic = basic.substr(0, basic.find("\n---\n") + 1);
  EXPECT_NE(error_of(basic).find("no preprocessed data"), std::string::npos);
  // every documented name is unique, has a unit and a row in docs/ftire-structure.md
  const std::string doc = read_text(std::string(FTIRE_SOURCE_DIR) + "/docs/ftire-structure.md");
  std::set<std::string> names;
  for (const ftire::BeltParameterName& n : ftire::belt_parameter_names()) {
    EXPECT_TRUE(names.insert(n.name).second) << n.name;
    EXPECT_FALSE(n.unit.empty()) << n.name;
    EXPECT_NE(doc.find("| `" + n.name + "` | " + n.unit + " |"), std::string::npos) << n.name;
  }
}

TEST(BeltParameters, FlangeSpringsAreOptionalAndChecked) {
  // absent: no flange springs
  const ftire::TireDataFile f = ftire::load_tire_data_file(kFixture);
  EXPECT_FALSE(ftire::belt_parameters_from(f, kFixture).flange.enabled());
  // present: read as given
  const std::string width = "belt_width_m: 0.15";
  const std::string flange = "\n    belt_flange_engage_radius_m: 0.262"
                             "\n    belt_flange_stiffness_n_m2: 2.0e7"
                             "\n    belt_flange_stiffness_quadratic_n_m3: 1.0e10"
                             "\n    belt_flange_damping_n_s_m2: 500";
  const ftire::BeltParameters p = ftire::belt_parameters_from(
      ftire::parse_tire_data(edited(width, width + flange), "edited.yaml"), "edited.yaml");
  EXPECT_TRUE(p.flange.enabled());
  EXPECT_DOUBLE_EQ(p.flange.engage_radius, 0.262);
  EXPECT_DOUBLE_EQ(p.flange.stiffness, 2.0e7);
  EXPECT_DOUBLE_EQ(p.flange.stiffness_quadratic, 1.0e10);
  EXPECT_DOUBLE_EQ(p.flange.damping, 500.0);
  const ftire::BeltModel model(p);
  EXPECT_NEAR(model.flange_law().stiffness, 2.0e7 * 2.0 * kPi * 0.304 / 100, 1e-6);
  // misuse: a stiffness without the radius, a radius outside the belt, a negative value
  EXPECT_NE(error_of(edited(width, width + "\n    belt_flange_stiffness_n_m2: 2.0e7"))
                .find("flange.engage_radius must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(edited(width, width + "\n    belt_flange_engage_radius_m: 0.31"
                                           "\n    belt_flange_stiffness_n_m2: 2.0e7"))
                .find("flange.engage_radius must be < radius"),
            std::string::npos);
  EXPECT_NE(error_of(edited(width, width + "\n    belt_flange_engage_radius_m: 0.262"))
                .find("flange.stiffness or flange.stiffness_quadratic must be > 0"),
            std::string::npos);
  EXPECT_NE(error_of(edited(width, width + "\n    belt_flange_engage_radius_m: 0.262"
                                           "\n    belt_flange_stiffness_quadratic_n_m3: -1"))
                .find("preprocessed.internal.belt_flange_stiffness_quadratic_n_m3"),
            std::string::npos);
}

}  // namespace
