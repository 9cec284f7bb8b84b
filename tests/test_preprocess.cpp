// FTire preprocessing (ftire/preprocess.h, docs/ftire-preprocessing.md): the wave-number
// reduction against the full modal analysis, the round trip basic -> internal -> own analyses ->
// basic on data the model itself produced, recovery of the internal data, the hash skip,
// warm starts, documented defaults for missing data, and errors naming impossible items.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "ftire/atomic_file.h"
#include "ftire/belt_modal.h"
#include "ftire/belt_parameters.h"
#include "ftire/error.h"
#include "ftire/ftire_model.h"
#include "ftire/ftire_static.h"
#include "ftire/preprocess.h"
#include "ftire/tire_data.h"

namespace ftire {
namespace {

const std::string kFixture = std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/hand_205_55R16.yaml";

void set_internal(TireDataFile& f, const std::string& name, double v) {
  for (InternalValue& x : f.preprocessed->internal)
    if (x.name == name) {
      x.values = {v};
      return;
    }
  f.preprocessed->internal.push_back({name, {v}});
}

double internal(const std::vector<InternalValue>& list, const std::string& name) {
  for (const InternalValue& x : list)
    if (x.name == name) return x.values.at(0);
  ADD_FAILURE() << "no internal value " << name;
  return 0.0;
}

// A "truth" inside the family preprocessing parameterizes (docs/ftire-preprocessing.md): the
// hand fixture with the fixed values preprocessing assumes (belt radius and width from the
// geometry, EA and EI_o from the width, mass from the basic data), no torsion spring, an
// effective pressure width, friction slipping beyond 1 mm and a progressive radial spring.
TireDataFile family_truth() {
  TireDataFile f = load_tire_data_file(kFixture);
  const double b = 0.94 * f.basic.geometry.tread_width;
  set_internal(f, "belt_width_m", b);
  set_internal(f, "belt_radius_m", 0.5 * f.basic.geometry.overall_diameter -
                                       std::get<double>(f.basic.geometry.tread_depth) -
                                       f.basic.geometry.cap_base_height - 0.0015);
  set_internal(f, "belt_mass_kg", f.basic.mass.total * f.basic.mass.belt_fraction);
  set_internal(f, "belt_torsion_to_rim_stiffness_n_rad", 0.0);
  set_internal(f, "belt_pressure_width_m", 0.08);
  set_internal(f, "belt_radial_friction_force_n_m", 1.5e5 * 1e-3);
  set_internal(f, "belt_radial_stiffness_quadratic_n_m3", 5.0 * 1.35e6);
  set_internal(f, "belt_extension_stiffness_n", 2e7 * b);
  set_internal(f, "belt_out_of_plane_bending_stiffness_n_m2", 800.0 * std::pow(b / 0.15, 3));
  return f;
}

TireDataFile basic_from_model(const TireDataFile& truth, std::vector<double> pressures) {
  ModelDataRequest rq;
  rq.pressures = std::move(pressures);
  rq.deflections = {0.005, 0.01, 0.015, 0.02, 0.025};
  TireDataFile g;
  g.basic = model_basic_data(truth, "truth", rq);
  g.basic_sha256 = "0";
  return g;
}

// ---- the wave reduction --------------------------------------------------------------------

TEST(BeltWaveModes, HaveExactlyTheEigenvaluesOfTheFullModalAnalysis) {
  // Block-circulant K and M in local coordinates: the union over n of the 5 x 5 problems is the
  // full spectrum (n and N - n give the same eigenvalues, so 0 < n < N/2 count twice).
  const TireDataFile f = load_tire_data_file(kFixture);
  const BeltModel model(belt_parameters_from(f, kFixture));
  const double p = 2.5e5;
  BeltConditions c;
  c.pressure = p;
  const BeltModalSummary full = belt_modes(model, reference_state(model), c, BeltModalOptions{});
  ASSERT_TRUE(full.ok()) << full.message;
  std::vector<double> wave;
  const int n_nodes = model.node_count();
  for (int n = 0; n <= n_nodes / 2; ++n)
    for (const BeltWaveMode& m : belt_wave_modes(reduce_to_wave(model, p, n))) {
      wave.push_back(m.frequency_hz);
      if (n > 0 && 2 * n < n_nodes) wave.push_back(m.frequency_hz);
    }
  std::vector<double> ref;
  for (const BeltMode& m : full.modes) ref.push_back(m.frequency_hz);
  std::sort(wave.begin(), wave.end());
  std::sort(ref.begin(), ref.end());
  ASSERT_EQ(wave.size(), ref.size());
  // both are exact eigen solves of the same matrices: agreement to round-off of the dense
  // 500 x 500 solve (~1e-12 relative on lambda), 1e-8 leaves margin
  for (std::size_t i = 0; i < ref.size(); ++i)
    EXPECT_NEAR(wave[i], ref[i], 1e-8 * std::abs(ref[i]) + 1e-9) << i;
}

TEST(BeltWaveModes, FixedRimModesArePureWavesByTheirWaveFraction) {
  // the unloaded belt is cyclically symmetric: every non-degenerate mode is one Fourier order
  // (+-n), so its wave fraction is 1 to round-off; the 150 Hz section-bending family is one
  // frequency for all n (kappa is not coupled to its neighbours) and mixes orders, so only the
  // modes below it are checked
  const TireDataFile f = load_tire_data_file(kFixture);
  const BeltModel model(belt_parameters_from(f, kFixture));
  BeltConditions c;
  c.pressure = 2.5e5;
  const BeltModalSummary full = belt_modes(model, reference_state(model), c, BeltModalOptions{});
  ASSERT_TRUE(full.ok()) << full.message;
  int checked = 0;
  for (const BeltMode& m : full.modes)
    if (m.frequency_hz > 0.0 && m.frequency_hz < 140.0) {
      EXPECT_NEAR(m.wave_fraction, 1.0, 1e-6) << m.name << " " << m.frequency_hz;
      ++checked;
    }
  EXPECT_GE(checked, 10);
}

TEST(BeltWaveModes, ProjectedDampingMatchesTheComplexEigenvaluesOfTheNamedModes) {
  // The damped belt M q'' + D q' + K q = 0 as a first-order system: lambda = -zeta omega +- i ...
  // The projection phi^T D phi / (2 omega) differs from -Re(lambda)/|lambda| by O(zeta^2) for
  // well separated modes: with zeta ~ 0.05-0.07 the difference must stay inside the 2 %
  // acceptance of the damping targets.
  const TireDataFile f = load_tire_data_file(kFixture);
  const BeltModel model(belt_parameters_from(f, kFixture));
  const double p = 2.5e5;
  BeltConditions c;
  c.pressure = p;
  const BeltLinearization lin = linearize_belt(model, reference_state(model), c);
  const int n = model.dof_count();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  const Eigen::VectorXd minv = lin.mass.cwiseInverse();
  a.topRightCorner(n, n).setIdentity();
  a.bottomLeftCorner(n, n) = -(minv.asDiagonal() * lin.stiffness);
  a.bottomRightCorner(n, n) = -(minv.asDiagonal() * lin.damping);
  Eigen::EigenSolver<Eigen::MatrixXd> es(a, false);
  ASSERT_EQ(es.info(), Eigen::Success);
  struct Named { int wave; bool in_plane; int dominant; };
  for (const Named& nm : {Named{0, true, 1}, Named{1, true, -1}, Named{0, false, 2}, Named{1, false, 2}}) {
    const BeltWaveReduction red = reduce_to_wave(model, p, nm.wave);
    const std::vector<BeltWaveMode> modes = belt_wave_modes(red);
    const BeltWaveMode* pick = nullptr;
    double best = -1.0;
    for (const BeltWaveMode& m : modes) {
      if (m.in_plane != nm.in_plane) continue;
      if (nm.dominant < 0) { pick = &m; break; }
      const double share = red.mass(nm.dominant) * std::norm(m.shape(nm.dominant));
      if (share > best) { best = share; pick = &m; }
    }
    ASSERT_NE(pick, nullptr);
    const double w = 2.0 * std::numbers::pi * pick->frequency_hz;
    // the complex eigenvalue whose damped frequency is closest to this mode's
    double zeta = -1.0, gap = 1e300;
    for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
      const std::complex<double> l = es.eigenvalues()(k);
      if (l.imag() <= 0.0) continue;
      const double wn = std::abs(l);
      if (std::abs(wn - w) < gap) { gap = std::abs(wn - w); zeta = -l.real() / wn; }
    }
    EXPECT_NEAR(pick->damping_ratio, zeta, 0.02 * zeta) << "wave " << nm.wave << " in-plane " << nm.in_plane;
  }
}

// ---- round trips -----------------------------------------------------------------------------

TEST(Preprocess, RoundTripAtTwoPressuresRecoversTheInternalDataAndReproducesTheBasicData) {
  const TireDataFile truth = family_truth();
  const TireDataFile basic = basic_from_model(truth, {2.5e5, 2.0e5});
  PreprocessOptions o;
  const PreprocessSummary s = preprocess_tire_data(basic, "round-trip", o);
  ASSERT_TRUE(s.ok()) << s.FullReport();
  // every fitted target inside its acceptance, and the validation points (the other
  // deflections of every curve at the reference pressure) too: one loading path made them
  int fitted = 0;
  for (const PreprocessTarget& t : s.targets) {
    if (t.fitted) {
      ++fitted;
      EXPECT_LE(std::abs(t.relative_error), t.tolerance) << t.key;
    } else if (t.key.rfind("static[0].", 0) == 0) {
      // same model family, same path: only the solver tolerance (1e-4) separates them
      EXPECT_LE(std::abs(t.relative_error), 2e-3) << t.key;
    }
  }
  EXPECT_EQ(fitted, 2 * (8 + 5));  // per pressure: 4 frequencies, 4 damping ratios, 5 forces
  // recovered internal data: the solver tolerance 1e-4 on the targets maps to ~1e-3 on the
  // well-conditioned unknowns; the friction share k_f / (k_r + k_f) is the least sensitive (the
  // large-deflection force depends on it through the slipped share only), hence 2 %
  const auto& tr = truth.preprocessed->internal;
  for (const char* name : {"belt_tangential_stiffness_n_m2", "belt_lateral_stiffness_n_m2",
                           "belt_pressure_width_m", "belt_in_plane_bending_stiffness_n_m2",
                           "belt_bending_to_rim_stiffness_n_rad", "belt_torsion_stiffness_n_m2"})
    EXPECT_NEAR(internal(s.internal, name), internal(tr, name), 0.01 * internal(tr, name)) << name;
  const double kr_truth = internal(tr, "belt_radial_stiffness_n_m2") + internal(tr, "belt_radial_friction_stiffness_n_m2");
  const double kr = internal(s.internal, "belt_radial_stiffness_n_m2") +
                    internal(s.internal, "belt_radial_friction_stiffness_n_m2");
  EXPECT_NEAR(kr, kr_truth, 1e-3 * kr_truth);
  EXPECT_NEAR(internal(s.internal, "belt_radial_friction_stiffness_n_m2"),
              internal(tr, "belt_radial_friction_stiffness_n_m2"),
              0.02 * internal(tr, "belt_radial_friction_stiffness_n_m2"));
  // the truth's stiffness pressure law (k_p = 0.49 tangential, 0.65 lateral) comes back from
  // the two pressures; b_p had none (0)
  EXPECT_NEAR(internal(s.internal, "belt_tangential_pressure_sensitivity"), 0.49, 0.01);
  EXPECT_NEAR(internal(s.internal, "belt_lateral_pressure_sensitivity"), 0.65, 0.01);
  EXPECT_NEAR(internal(s.internal, "belt_pressure_width_pressure_sensitivity"), 0.0, 0.01);
  // dampers: exact (a linear solve of the projected damping ratios)
  for (const char* name : {"belt_tangential_damping_n_s_m2", "belt_radial_damping_n_s_m2",
                           "belt_lateral_damping_n_s_m2"})
    EXPECT_NEAR(internal(s.internal, name), internal(tr, name), 1e-6 * internal(tr, name)) << name;
}

// A truck tire of the family: 315/80 R22.5 dimensions (D 1.076 m, tread 0.26 m wide, 16 mm
// deep, 65 kg, 8.5 bar, 35 kN), the fixture's stiffnesses scaled with the pressure and the size,
// a 20 x 20 mm cleat and 3 deg camber; synthetic like family_truth().
TireDataFile truck_truth() {
  TireDataFile f = load_tire_data_file(kFixture);
  Geometry& g = f.basic.geometry;
  g.overall_diameter = 1.076;
  g.section_width = 0.315;
  g.tread_width = 0.26;
  g.tread_depth = 0.016;
  g.cap_base_height = 0.004;
  g.rim_diameter = 0.5715;
  g.rim_width = 0.2286;
  g.rolling_circumference = 3.3;
  f.basic.mass.total = 65.0;
  f.basic.mass.belt_fraction = 0.7;
  f.basic.operating.nominal_pressure = 8.5e5;
  f.basic.operating.nominal_load = 35000.0;
  f.basic.discretization.contact_spacing = 0.004;
  const double b = 0.94 * g.tread_width, scale = 1.5 * 8.5 / 2.5;
  const auto& in = f.preprocessed->internal;
  const auto v = [&](const char* n) { return internal(in, n); };
  set_internal(f, "belt_radius_m", 0.5 * g.overall_diameter - 0.016 - 0.004 - 0.0015);
  set_internal(f, "belt_width_m", b);
  set_internal(f, "belt_mass_kg", 65.0 * 0.7);
  set_internal(f, "belt_reference_pressure_pa", 8.5e5);
  for (const char* n : {"belt_radial_stiffness_n_m2", "belt_tangential_stiffness_n_m2",
                        "belt_lateral_stiffness_n_m2", "belt_radial_friction_stiffness_n_m2"})
    set_internal(f, n, v(n) * scale);
  set_internal(f, "belt_torsion_to_rim_stiffness_n_rad", 0.0);
  set_internal(f, "belt_pressure_width_m", 0.6 * b);
  set_internal(f, "belt_radial_friction_force_n_m", v("belt_radial_friction_stiffness_n_m2") * 1e-3);
  set_internal(f, "belt_radial_stiffness_quadratic_n_m3", 3.0 * v("belt_radial_stiffness_n_m2"));
  set_internal(f, "belt_extension_stiffness_n", 2e7 * b);
  set_internal(f, "belt_out_of_plane_bending_stiffness_n_m2", 800.0 * std::pow(b / 0.15, 3));
  set_internal(f, "belt_in_plane_bending_stiffness_n_m2", 12.0 * std::pow(b / 0.15, 3));
  set_internal(f, "belt_torsion_stiffness_n_m2", 60.0 * std::pow(b / 0.15, 3));
  set_internal(f, "belt_bending_to_rim_stiffness_n_rad", 30.0 * v("belt_bending_to_rim_stiffness_n_rad"));
  for (const char* n : {"belt_radial_damping_n_s_m2", "belt_tangential_damping_n_s_m2",
                        "belt_lateral_damping_n_s_m2", "belt_torsion_to_rim_damping_n_s_rad"})
    set_internal(f, n, 8.0 * v(n));
  return f;
}

TEST(Preprocess, RoundTripOfATruckTireAtTwoPressures) {
  const TireDataFile truth = truck_truth();
  ModelDataRequest rq;
  rq.pressures = {8.5e5, 7.0e5};
  rq.deflections = {0.008, 0.016, 0.024, 0.032, 0.040};
  rq.camber = 3.0 * std::numbers::pi / 180.0;
  TireDataFile basic;
  basic.basic = model_basic_data(truth, "truck", rq);
  basic.basic_sha256 = "0";
  PreprocessOptions o;
  o.validate = false;
  const PreprocessSummary s = preprocess_tire_data(basic, "truck", o);
  ASSERT_TRUE(s.ok()) << s.FullReport();
  for (const PreprocessTarget& t : s.targets) {
    if (t.fitted) {
      EXPECT_LE(std::abs(t.relative_error), t.tolerance) << t.key;
    }
  }
  const auto& tr = truth.preprocessed->internal;
  // well conditioned: 1 %; the friction spring 2 % (see the passenger round trip); the torsion
  // coupling 10 %: 3 deg camber on a 0.26 m tread loads the belt's twist little (measured 4 %)
  for (const char* name : {"belt_pressure_width_m", "belt_in_plane_bending_stiffness_n_m2",
                           "belt_tangential_stiffness_n_m2", "belt_lateral_stiffness_n_m2"})
    EXPECT_NEAR(internal(s.internal, name), internal(tr, name), 0.01 * internal(tr, name)) << name;
  EXPECT_NEAR(internal(s.internal, "belt_radial_friction_stiffness_n_m2"),
              internal(tr, "belt_radial_friction_stiffness_n_m2"),
              0.02 * internal(tr, "belt_radial_friction_stiffness_n_m2"));
  EXPECT_NEAR(internal(s.internal, "belt_torsion_stiffness_n_m2"), internal(tr, "belt_torsion_stiffness_n_m2"),
              0.10 * internal(tr, "belt_torsion_stiffness_n_m2"));
}

TEST(Preprocess, ItsStaticFiguresMatchTheDefaultTenStepStaticAnalysis) {
  // preprocessing walks the measured deflections in steps of at most 5 mm; ftire-sim static
  // divides 25 mm in 10 steps. The radial friction elements make the result path dependent in
  // principle; for monotone loading the difference stays far below the 1 % force tolerance.
  const TireDataFile truth = family_truth();
  const TireDataFile basic = basic_from_model(truth, {2.5e5});
  const auto model = load_ftire_model(truth, "truth");
  FTireStaticCaseOptions o;
  o.pressure = 2.5e5;
  o.deflection_m = 0.025;
  const FTireStaticCaseSummary s = ftire_static_load_case(*model, o);
  ASSERT_TRUE(s.converged) << s.message;
  const double f_path = basic.basic.static_data[0].flat->fz.back();
  EXPECT_NEAR(s.steps.back().force_n.z(), f_path, 1e-3 * f_path);
}

TEST(Preprocess, AWarmStartFromANearbySetNeedsFewerEvaluations) {
  // what a fit does: the basic data of a neighbouring tire (3 % stiffer radially, 5 % stiffer
  // in bending) preprocessed from the first tire's internal data
  const TireDataFile truth = family_truth();
  const TireDataFile basic = basic_from_model(truth, {2.5e5});
  TireDataFile truth2 = truth;
  set_internal(truth2, "belt_radial_stiffness_n_m2", 1.03 * internal(truth.preprocessed->internal, "belt_radial_stiffness_n_m2"));
  set_internal(truth2, "belt_in_plane_bending_stiffness_n_m2",
               1.05 * internal(truth.preprocessed->internal, "belt_in_plane_bending_stiffness_n_m2"));
  const TireDataFile near = basic_from_model(truth2, {2.5e5});
  PreprocessOptions o;
  o.validate = false;
  const PreprocessSummary first = preprocess_tire_data(basic, "first", o);
  ASSERT_TRUE(first.ok()) << first.FullReport();
  const PreprocessSummary cold = preprocess_tire_data(near, "near", o);
  ASSERT_TRUE(cold.ok()) << cold.FullReport();
  o.warm_start = first.internal;
  const PreprocessSummary warm = preprocess_tire_data(near, "near-warm", o);
  ASSERT_TRUE(warm.ok()) << warm.FullReport();
  EXPECT_LT(warm.evaluations, cold.evaluations);
  // with the first solve's Jacobians too: no fresh finite-difference Jacobian (m + 1 = 6
  // evaluations) unless Broyden stalls
  o.warm_jacobians = first.jacobians;
  const PreprocessSummary warm_j = preprocess_tire_data(near, "near-warm-j", o);
  ASSERT_TRUE(warm_j.ok()) << warm_j.FullReport();
  EXPECT_LT(warm_j.evaluations, warm.evaluations);
  o.warm_jacobians.clear();
  // from its own solution: the start already meets every target, so one evaluation, no solve
  o.warm_start = cold.internal;
  const PreprocessSummary again = preprocess_tire_data(near, "again", o);
  ASSERT_TRUE(again.ok()) << again.FullReport();
  EXPECT_EQ(again.iterations, 0);
  EXPECT_EQ(again.evaluations, 1);  // the start check only
}

// A warm start gives each pressure its own start, so with two threads the two pressures are
// solved at once. They must not see each other: the same internal data, iterations and
// evaluations as one after the other, bit for bit (each pressure's solve is deterministic; only
// the order of the work differs).
TEST(Preprocess, AWarmStartSolvesBothPressuresAtOnceWithTheSameResult) {
  const TireDataFile file = load_tire_data_file(std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/model_205_55R16.yaml");
  ASSERT_EQ(file.basic.static_data.size(), 2u);
  PreprocessOptions o;
  o.validate = false;
  const PreprocessSummary cold = preprocess_tire_data(file, "cold", o);
  ASSERT_TRUE(cold.ok()) << cold.FullReport();
  // a start 3 % off radially and 5 % in bending: both pressures need iterations
  o.warm_start = cold.internal;
  for (InternalValue& v : o.warm_start) {
    if (v.name == "belt_radial_stiffness_n_m2") v.values[0] *= 1.03;
    if (v.name == "belt_in_plane_bending_stiffness_n_m2") v.values[0] *= 1.05;
  }
  o.warm_jacobians = cold.jacobians;
  o.threads = 1;
  const PreprocessSummary in_turn = preprocess_tire_data(file, "in turn", o);
  ASSERT_TRUE(in_turn.ok()) << in_turn.FullReport();
  o.threads = 2;
  const PreprocessSummary at_once = preprocess_tire_data(file, "at once", o);
  ASSERT_TRUE(at_once.ok()) << at_once.FullReport();
  EXPECT_GT(in_turn.iterations, 0);
  EXPECT_EQ(at_once.iterations, in_turn.iterations);
  EXPECT_EQ(at_once.evaluations, in_turn.evaluations);
  ASSERT_EQ(at_once.internal.size(), in_turn.internal.size());
  for (std::size_t i = 0; i < at_once.internal.size(); ++i) EXPECT_EQ(at_once.internal[i], in_turn.internal[i]);
  ASSERT_EQ(at_once.jacobians.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(at_once.jacobians[i], in_turn.jacobians[i]);
}

// PreprocessOptions::reassess = false (a fit's inner loop) reports the fitted targets from the
// solver's own evaluation at each solution instead of evaluating them again with the model the
// written internal data loads. That shortcut is sound only if both models are the same: the
// one built from the solver's unknowns (with the previous dampers, which no undamped mode and no
// static force at rest sees) and the one loaded from the file (dampers solved, the second
// pressure through the pressure law). So both reports must list the same fitted targets with
// the same values, to 1e-9 relative: round-off of the pressure law and of the damper solve (A c
// against the projection), carried through static paths whose solver stops at 1e-7 of the
// contact forces. Measured: forces identical, frequencies and damping ratios within 2e-16.
TEST(Preprocess, TheSolversReportOfTheTargetsEqualsTheReassessment) {
  const TireDataFile file = load_tire_data_file(std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/model_205_55R16.yaml");
  ASSERT_EQ(file.basic.static_data.size(), 2u);  // two pressures: the pressure law is exercised
  PreprocessOptions o;
  o.validate = false;
  const PreprocessSummary full = preprocess_tire_data(file, "reassessed", o);
  ASSERT_TRUE(full.ok()) << full.FullReport();
  o.reassess = false;
  const PreprocessSummary quick = preprocess_tire_data(file, "solver", o);
  ASSERT_TRUE(quick.ok()) << quick.FullReport();
  // the fitted targets; the reassessment also reports the curves' other points up to the last
  // fitted one (validation), which the solver does not evaluate
  ASSERT_EQ(quick.targets.size(),
            static_cast<std::size_t>(std::count_if(full.targets.begin(), full.targets.end(),
                                                   [](const PreprocessTarget& t) { return t.fitted; })));
  int forces = 0, modal = 0;
  double worst_force = 0.0, worst_modal = 0.0;
  for (const PreprocessTarget& q : quick.targets) {
    const auto f = std::find_if(full.targets.begin(), full.targets.end(),
                                [&](const PreprocessTarget& t) { return t.key == q.key; });
    ASSERT_NE(f, full.targets.end()) << q.key;
    EXPECT_TRUE(q.fitted);
    EXPECT_EQ(q.target, f->target) << q.key;
    EXPECT_EQ(q.tolerance, f->tolerance) << q.key;
    EXPECT_NEAR(q.achieved, f->achieved, 1e-9 * std::abs(f->achieved)) << q.key;
    (q.unit == "N" ? forces : modal) += 1;
    double& worst = q.unit == "N" ? worst_force : worst_modal;
    worst = std::max(worst, std::abs(q.achieved / f->achieved - 1.0));
  }
  std::printf("solver's report against the reassessment: forces %.2e, modal %.2e relative at most\n",
              worst_force, worst_modal);
  EXPECT_GT(forces, 0);
  EXPECT_GT(modal, 0);
  // and the same internal data: the report is all that differs
  ASSERT_EQ(quick.internal.size(), full.internal.size());
  for (std::size_t i = 0; i < quick.internal.size(); ++i) EXPECT_EQ(quick.internal[i], full.internal[i]);
  // validation needs the reassessment
  o.validate = true;
  EXPECT_NE(o.Validate().find("reassess"), std::string::npos);
}

TEST(Preprocess, RollingAtTwoSpeedsRecoversTheMaxwellElements) {
  // the truth's Maxwell spring: 30 % of k_r with tau = 10 ms, engaged more at 120 than at 30
  // km/h (contact passage ~4 against ~15 ms); the two rolling points (free rolling at a fixed
  // axle, 20 mm) fix share and tau. 30 km/h rather than 10: a third of the simulated time
  TireDataFile truth = family_truth();
  const double kr = internal(truth.preprocessed->internal, "belt_radial_stiffness_n_m2");
  set_internal(truth, "belt_radial_maxwell_stiffness_n_m2", 0.3 * kr);
  set_internal(truth, "belt_radial_maxwell_damping_n_s_m2", 0.3 * kr * 0.010);
  ModelDataRequest rq;
  rq.pressures = {2.5e5};
  rq.deflections = {0.005, 0.01, 0.015, 0.02, 0.025};
  rq.rolling_speeds = {30.0 / 3.6, 120.0 / 3.6};
  rq.rolling_deflections = {0.02};
  TireDataFile basic;
  basic.basic = model_basic_data(truth, "truth", rq);
  basic.basic_sha256 = "0";
  const auto& rolling = basic.basic.static_data[0].rolling;
  ASSERT_EQ(rolling.size(), 2u);
  // the Maxwell spring must matter: 120 km/h stiffer than 30 km/h
  ASSERT_GT(rolling[1].curve.fz[0], rolling[0].curve.fz[0]);
  PreprocessOptions o;
  o.validate = false;
  o.fit_rolling = true;
  const PreprocessSummary s = preprocess_tire_data(basic, "rolling", o);
  ASSERT_TRUE(s.ok()) << s.FullReport();
  int rolling_targets = 0;
  for (const PreprocessTarget& t : s.targets)
    if (t.key.find("rolling") != std::string::npos) {
      ++rolling_targets;
      EXPECT_TRUE(t.fitted);
      EXPECT_LE(std::abs(t.relative_error), t.tolerance) << t.key;
    }
  EXPECT_EQ(rolling_targets, 2);
  // share and tau: the rolling runs scatter ~1e-4 of F_z and the fit stops at 0.2 % of the
  // force tolerance; the forces' sensitivity to share and tau is a few percent per unit log,
  // so 10 % on the recovered values
  const double km = internal(s.internal, "belt_radial_maxwell_stiffness_n_m2");
  const double cm = internal(s.internal, "belt_radial_maxwell_damping_n_s_m2");
  EXPECT_NEAR(km / internal(s.internal, "belt_radial_stiffness_n_m2"), 0.3, 0.03);
  EXPECT_NEAR(cm / km, 0.010, 0.001);
}

// ---- missing and impossible data -------------------------------------------------------------

TEST(Preprocess, MissingCasesTakeTheDocumentedDefaultsAndSaySo) {
  const TireDataFile truth = family_truth();
  TireDataFile basic = basic_from_model(truth, {2.5e5});
  basic.basic.static_data[0].cleat_longitudinal.reset();
  basic.basic.static_data[0].camber_flat.reset();
  PreprocessOptions o;
  const PreprocessSummary s = preprocess_tire_data(basic, "missing", o);
  ASSERT_TRUE(s.ok()) << s.FullReport();
  const auto has = [&](const std::string& text) {
    return std::any_of(s.assumed.begin(), s.assumed.end(),
                       [&](const std::string& a) { return a.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has("cleat_longitudinal missing"));
  EXPECT_TRUE(has("camber_flat missing"));
  EXPECT_TRUE(has("one pressure"));
  // the defaults themselves: GJ = 40 N m^2 (b / 0.15 m)^3, stiffness law 0.5 with one pressure
  const double b = 0.94 * basic.basic.geometry.tread_width;
  EXPECT_NEAR(internal(s.internal, "belt_torsion_stiffness_n_m2"), 40.0 * std::pow(b / 0.15, 3), 1e-9);
  EXPECT_DOUBLE_EQ(internal(s.internal, "belt_radial_pressure_sensitivity"), 0.5);
  for (const PreprocessTarget& t : s.targets) EXPECT_EQ(t.key.find("camber_flat"), std::string::npos);
}

std::string input_error_text(const TireDataFile& f) {
  try {
    (void)preprocess_tire_data(f, "bad.yaml", PreprocessOptions{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Preprocess, RotationAboveSqrt2TimesTranslationIsAnErrorNamingBothModes) {
  // omega_rot^2 = k_t / m' and omega_tr^2 ~ (k_r + k_t) / (2 m'): a rotation frequency at or
  // above sqrt(2) times the translation needs a negative radial stiffness
  TireDataFile basic = basic_from_model(family_truth(), {2.5e5});
  for (Mode& m : basic.basic.modal[0].modes)
    if (m.name == "in_plane_rotation") m.frequency = 1.5 * 81.7;
  const std::string e = input_error_text(basic);
  EXPECT_NE(e.find("modal[0].modes.in_plane_rotation.frequency"), std::string::npos) << e;
  EXPECT_NE(e.find("modal[0].modes.in_plane_translation.frequency"), std::string::npos) << e;
  EXPECT_NE(e.find("bad.yaml"), std::string::npos) << e;
}

TEST(Preprocess, DampingRatiosThatNeedANegativeDamperAreAnError) {
  // the in-plane translation is damped by the radial and the tangential dampers; a rotation
  // damped 10 times more than the translation needs c_r < 0
  TireDataFile basic = basic_from_model(family_truth(), {2.5e5});
  for (Mode& m : basic.basic.modal[0].modes) {
    if (m.name == "in_plane_rotation") m.damping_ratio = 0.2;
    if (m.name == "in_plane_translation") m.damping_ratio = 0.01;
  }
  const std::string e = input_error_text(basic);
  EXPECT_NE(e.find("damping_ratio"), std::string::npos) << e;
  EXPECT_NE(e.find("negative radial damper"), std::string::npos) << e;
}

TEST(Preprocess, AMissingRequiredModeIsNamed) {
  TireDataFile basic = basic_from_model(family_truth(), {2.5e5});
  auto& modes = basic.basic.modal[0].modes;
  modes.erase(std::remove_if(modes.begin(), modes.end(),
                             [](const Mode& m) { return m.name == "out_of_plane_rotation"; }),
              modes.end());
  const std::string e = input_error_text(basic);
  EXPECT_NE(e.find("modal[0].modes.out_of_plane_rotation"), std::string::npos) << e;
}

// ---- the file: hash skip, appended document ----------------------------------------------------

TEST(PreprocessFile, ACachedRunSolvesNothingAndAChangedBasicValueTriggersOneSolve) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ftire_preprocess_file_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "tire.yaml").string();
  const TireDataFile basic = basic_from_model(family_truth(), {2.5e5});
  write_text_atomic(path, format_basic_data(basic.basic));
  const std::string first = read_text_file(path);
  PreprocessOptions o;
  o.validate = false;

  const PreprocessFileResult r1 = preprocess_file(path, o);
  ASSERT_TRUE(r1.summary.has_value());
  EXPECT_TRUE(r1.wrote);
  EXPECT_GT(r1.summary->iterations, 0);
  const std::string after = read_text_file(path);
  // the user's document stays byte for byte; the internal data is now current
  EXPECT_EQ(after.substr(0, first.size()), first);
  EXPECT_TRUE(r1.file.preprocessed_is_current(kPreprocessingVersion));

  const PreprocessFileResult r2 = preprocess_file(path, o);
  EXPECT_FALSE(r2.summary.has_value());  // hash and version match: no solve
  EXPECT_FALSE(r2.wrote);
  EXPECT_EQ(read_text_file(path), after);

  // one basic value changed by hand: stale, one solve
  std::string edited = after;
  const std::string key = "nominal_load: ";
  const std::size_t at = edited.find(key);
  ASSERT_NE(at, std::string::npos);
  edited.insert(at + key.size(), "1");  // e.g. 4500 -> 14500 N
  write_text_atomic(path, edited);
  const PreprocessFileResult r3 = preprocess_file(path, o);
  EXPECT_TRUE(r3.summary.has_value());
  EXPECT_TRUE(r3.wrote);
  std::filesystem::remove_all(dir);
}

TEST(PreprocessFile, HandSetInternalDataIsKeptUnlessForced) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ftire_preprocess_hand_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "hand.yaml").string();
  std::filesystem::copy_file(kFixture, path, std::filesystem::copy_options::overwrite_existing);
  const std::string before = read_text_file(path);
  const PreprocessFileResult r = preprocess_file(path, PreprocessOptions{});
  EXPECT_FALSE(r.summary.has_value());
  EXPECT_EQ(read_text_file(path), before);
  std::filesystem::remove_all(dir);
}

// A fitted target the model could not evaluate (a static path that failed: NaN) is not met, and
// neither is a validation figure's NaN a failure: only fitted targets count.
TEST(Preprocess, AFittedTargetThatCouldNotBeEvaluatedIsNotMet) {
  PreprocessSummary s;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.targets.push_back({"static[0].flat.fz[0]", "N", 1000.0, 1001.0, 0.001, true, 0.01, ""});
  s.targets.push_back({"static[0].lateral_stiffness", "N/m", 1e5, nan, nan, false, 0.0, "not computed"});
  EXPECT_DOUBLE_EQ(s.worst_target_ratio(), 0.1);
  s.targets.push_back({"static[0].camber_flat.fz[1]", "N", 3000.0, nan, nan, true, 0.01, "failed"});
  EXPECT_TRUE(std::isinf(s.worst_target_ratio()));
}

// The report evaluates every curve along one loading path; a path that fails beyond the fitted
// point must not take that point with it. The case: the second synthetic fit truth of
// docs/ftire-fit.md (the shipped start data with the in-plane frequencies x 0.92 / x 1.08 and
// damping ratios x 0.75 / x 1.30, at 150 segments and 1 mm), whose transversal cleat path stalled
// at its last point (25 mm) in the report, so that the fitted point at 15 mm read NaN and the
// converged solve was rejected. (Found on the start data of before the contact strip integral;
// on today's data the path does not fail, and the test still asks every fitted point to be
// finite and every missing one to say why.)
TEST(Preprocess, AValidationPointWhosePathFailsLeavesTheFittedPointsBeforeIt) {
  TireDataFile f = load_tire_data_file(std::string(FTIRE_SOURCE_DIR) + "/designs/205_55R16/measurements/start.yaml");
  f.preprocessed.reset();
  auto& modes = f.basic.modal[0].modes;
  modes[0].frequency *= 0.92;  // in_plane_rotation
  modes[0].damping_ratio *= 0.75;
  modes[1].frequency *= 1.08;  // in_plane_translation
  modes[1].damping_ratio *= 1.30;
  f.basic.discretization.belt_segments = 150;
  f.basic.discretization.contact_spacing = 0.001;
  f.basic_sha256 = tire_data_hash(format_basic_data(f.basic));
  PreprocessOptions o;  // validate: the whole curves
  const PreprocessSummary s = preprocess_tire_data(f, "set2", o);
  EXPECT_TRUE(s.ok()) << s.FullReport();
  for (const PreprocessTarget& t : s.targets) {
    if (t.fitted) {
      EXPECT_TRUE(std::isfinite(t.achieved)) << t.key << ": " << t.note;
    }
    // a point that could not be computed says why
    if (!std::isfinite(t.achieved) && t.key.find(".fz[") != std::string::npos) {
      EXPECT_NE(t.note.find("not computed"), std::string::npos) << t.key << ": " << t.note;
    }
  }
}

// Data outside what the ring model reproduces: the hand-set default tire's basic data
// (docs/ftire-preprocessing.md, "Results": its camber curve only 3 % below the flat one, which no
// flat-crowned ring meets). The solve fails (exit 3 in ftire-sim), and the message names the
// unknowns that ran off towards 0 or infinity instead of leaving the reader to spot 1e-24 in a
// list (measured: the friction share, EI and GJ by factors of 1e7-1e25).
TEST(Preprocess, DataOutsideTheModelFamilyNamesTheUnknownsThatRanOff) {
  TireDataFile f = load_tire_data_file(std::string(FTIRE_SOURCE_DIR) + "/designs/205_55R16/ftire.yaml");
  f.preprocessed.reset();
  PreprocessOptions o;
  o.validate = false;
  const PreprocessSummary s = preprocess_tire_data(f, "hand", o);
  ASSERT_FALSE(s.ok());
  const std::size_t went = s.message.find(" went towards 0 or infinity");
  ASSERT_NE(went, std::string::npos) << s.message;
  const std::size_t from = s.message.rfind("; ", went) + 2;
  const std::string named = s.message.substr(from, went - from);
  EXPECT_NE(named.find("torsion coupling GJ"), std::string::npos) << named;
  EXPECT_NE(s.message.find("(start "), std::string::npos) << s.message;
  // the radial progression is linear on the solver scale (it may be negative): never flagged
  EXPECT_EQ(s.message.find("radial progression k2 / k_r went"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace ftire
