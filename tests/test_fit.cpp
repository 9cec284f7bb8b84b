// FTire/fit: plans are checked against the data they change; a fit recovers known basic data
// from cleat tests simulated with it; bounds and non-identifiable items are flagged.
//
// Fixture (tests/data/ftire/fit_start.yaml): the synthetic model-consistent 205/55 R16 data
// (2.5 bar) at the fit's discretization (80 segments, 5 lines, 4 mm), with internal data. The
// truth is the same with the in-plane rotation frequency x 1.04 and the in-plane translation
// frequency x 0.97, preprocessed the way a fit evaluation preprocesses a candidate (warm from
// the start data): noise-free data "at the fit's own resolution".
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <filesystem>

#include "ftire/atomic_file.h"
#include "ftire/error.h"
#include "ftire/fit.h"
#include "ftire/ftire_model.h"
#include "ftire/measurement.h"
#include "ftire/preprocess.h"

namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/";
const std::string kRot = "modal[0].modes.in_plane_rotation.frequency";
const std::string kTrans = "modal[0].modes.in_plane_translation.frequency";

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::path(FTIRE_BINARY_DIR) / "test_tmp" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& dir, const std::string& name, const std::string& text) {
  const std::string p = (dir / name).string();
  ftire::write_text_atomic(p, text);
  return p;
}

// The plan text written as DIR/plan.yaml (a fresh folder) and read against the fit's start file.
ftire::FitPlan load_plan_text(const std::string& dir, const std::string& plan_text) {
  const std::string p = write(fresh_dir(dir), "plan.yaml", plan_text);
  return ftire::load_fit_plan(p, ftire::load_tire_data_file(kData + "fit_start.yaml").basic);
}

void expect_plan_error(const std::string& plan_text, const std::string& needle, int line) {
  try {
    load_plan_text("fit_plan_errors", plan_text);
    ADD_FAILURE() << "no error for " << needle;
  } catch (const ftire::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("plan.yaml"), std::string::npos) << e.what();
    if (line > 0) {
      EXPECT_EQ(e.where().line, line) << e.what();
    }
  }
}

TEST(FitPlan, BadPlansAreLocatedErrors) {
  // an unknown key names the nearest ones
  expect_plan_error("fit_plan: 1\nstages:\n  - parameters:\n      - {key: 'modal[0].modes.in_plane_rotaton.frequency', "
                    "bounds: [30 Hz, 50 Hz]}\n",
                    "in_plane_rotation.frequency", 4);
  // bounds that exclude the start value (the file's 40.001 Hz)
  expect_plan_error("fit_plan: 1\nstages:\n  - parameters:\n      - key: " + kRot + "\n        bounds: [41 Hz, 50 Hz]\n",
                    "bounds containing the start value", 5);
  // log scaling needs a positive lower bound
  expect_plan_error("fit_plan: 1\nstages:\n  - parameters:\n      - key: friction.adhesion\n        bounds: [-1, 2]\n"
                    "        scaling: log\n",
                    "lower bound > 0", 5);
  expect_plan_error("fit_plan: 1\nstages:\n  - optimizer: ceres_magic\n    parameters:\n      - {key: '" + kRot +
                        "', bounds: [30 Hz, 50 Hz]}\n",
                    "ceres_lm", 3);
  expect_plan_error("fit_plan: 1\nchannels: [fz, fq]\nstages:\n  - parameters:\n      - {key: '" + kRot +
                        "', bounds: [30 Hz, 50 Hz]}\n",
                    "fq", 2);
  // how candidates are preprocessed: warm or cold, nothing else
  expect_plan_error("fit_plan: 1\npreprocess_start: hot\nstages:\n  - parameters:\n      - {key: '" + kRot +
                        "', bounds: [30 Hz, 50 Hz]}\n",
                    "cold", 2);
  EXPECT_TRUE(load_plan_text("fit_plan_cold", "fit_plan: 1\npreprocess_start: cold\nstages:\n  - parameters:\n"
                             "      - {key: '" + kRot + "', bounds: [30 Hz, 50 Hz]}\n")
                  .preprocess_cold);
}

// A table item is a factor on every entry; keys list what the file has.
TEST(FitPlan, TablesAreFactorsAndStartsDefaultToTheFile) {
  const ftire::FitPlan plan =
      load_plan_text("fit_plan_ok",
                     "fit_plan: 1\nsimulation: {belt_segments: 60, step: 1 ms}\nstages:\n"
                     "  - name: s\n    optimizer: nlopt_bobyqa\n    multi_start: 2\n    parameters:\n"
                     "      - {key: 'static[0].flat.fz', factor_bounds: [0.8, 1.2]}\n"
                     "      - {key: '" + kRot + "', bounds: [30 Hz, 50 Hz], scaling: linear}\n");
  const ftire::TireDataFile base = ftire::load_tire_data_file(kData + "fit_start.yaml");
  ASSERT_EQ(plan.stages.size(), 1u);
  const auto& ps = plan.stages[0].parameters;
  ASSERT_EQ(ps.size(), 2u);
  EXPECT_TRUE(ps[0].scale);
  EXPECT_DOUBLE_EQ(ps[0].initial, 1.0);
  EXPECT_FALSE(ps[1].scale);
  EXPECT_FALSE(ps[1].log_scale);
  EXPECT_DOUBLE_EQ(ps[1].initial, base.basic.modal[0].modes[0].frequency);
  EXPECT_EQ(plan.stages[0].optimizer, ftire::FitOptimizer::kNloptBobyqa);
  EXPECT_EQ(*plan.belt_segments, 60);
  EXPECT_DOUBLE_EQ(plan.step_s, 1e-3);
}

// A stage may compare its own window and its own settings per test (channels, weight, window);
// absent, the plan's hold.
TEST(FitPlan, AStageHasItsOwnWindowAndTestSettings) {
  const ftire::FitPlan plan = load_plan_text(
      "fit_plan_stage_settings",
      "fit_plan: 1\nwindow: {from: -20 ms, to: 110 ms}\nstages:\n"
      "  - name: a\n    parameters:\n      - {key: '" + kRot + "', bounds: [30 Hz, 50 Hz]}\n"
      "  - name: b\n    window: {from: 15 ms, to: 100 ms}\n"
      "    tests: {v40.tdx: {weight: 2, channels: [fz], window: {from: 0 ms, to: 50 ms}}}\n"
      "    parameters:\n      - {key: '" + kRot + "', bounds: [30 Hz, 50 Hz]}\n");
  ASSERT_EQ(plan.stages.size(), 2u);
  EXPECT_FALSE(plan.stages[0].window.has_value());
  EXPECT_TRUE(plan.stages[0].tests.empty());
  ASSERT_TRUE(plan.stages[1].window.has_value());
  EXPECT_DOUBLE_EQ(plan.stages[1].window->from_s, 0.015);
  EXPECT_DOUBLE_EQ(plan.stages[1].window->to_s, 0.100);
  ASSERT_EQ(plan.stages[1].tests.size(), 1u);
  const ftire::FitTestSettings& t = plan.stages[1].tests[0];
  EXPECT_EQ(t.file, "v40.tdx");
  EXPECT_DOUBLE_EQ(t.weight, 2.0);
  ASSERT_TRUE(t.channels.has_value());
  ASSERT_EQ(t.channels->size(), 1u);
  EXPECT_EQ((*t.channels)[0].quantity, ftire::Load::kFz);
  ASSERT_TRUE(t.window.has_value());
  EXPECT_DOUBLE_EQ(t.window->to_s, 0.050);
  // an unknown key in a stage's test entry is located
  expect_plan_error("fit_plan: 1\nstages:\n  - tests: {v40.tdx: {wieght: 2}}\n    parameters:\n      - {key: '" + kRot +
                        "', bounds: [30 Hz, 50 Hz]}\n",
                    "wieght", 3);
}

// The preprocessing tolerance of the truth and of the recovery fit's candidates. The plan's
// default (8e-3) is made for data from another discretization, whose static targets the fit's
// model cannot meet below about 0.5 %; here the data come from the fit's own discretization and
// can be met exactly, so 1e-4. At 8e-3 each candidate's internal data move within that
// tolerance depending on where its solve stops, which makes the objective rough at the scale of
// the finite-difference step: the same fit ended 0.1-0.5 % off in the frequencies, or 0.55 %
// and 2 % off (cost 0.0033 against 0.0176) after a change of the contact's summation order
// alone (rounding).
constexpr double kTightTolerance = 1e-4;

ftire::TireDataFile truth_data() {
  const ftire::TireDataFile start = ftire::load_tire_data_file(kData + "fit_start.yaml");
  ftire::TireDataFile truth = start;
  truth.basic.modal[0].modes[0].frequency *= 1.04;  // in_plane_rotation
  truth.basic.modal[0].modes[1].frequency *= 0.97;  // in_plane_translation
  truth.basic_sha256 = ftire::tire_data_hash(ftire::format_basic_data(truth.basic));
  ftire::PreprocessOptions po;  // as ftire::run_fit preprocesses a candidate (FitPlan defaults)
  po.validate = false;
  po.tolerance = kTightTolerance;
  po.warm_tolerance = ftire::FitPlan{}.preprocess_warm_tolerance;
  po.warm_start = start.preprocessed->internal;
  const ftire::PreprocessSummary s = ftire::preprocess_tire_data(truth, "truth", po);
  EXPECT_TRUE(s.ok()) << s.message;
  truth.preprocessed = ftire::preprocessed_data_for(truth, s);
  return truth;
}

// Cleat tests simulated from the truth at the fit's own discretization, noise-free.
std::vector<ftire::CleatMeasurement> truth_tests(const fs::path& dir) {
  const ftire::TireDataFile truth = truth_data();
  const auto model = ftire::load_ftire_model(truth, "truth");
  std::vector<ftire::CleatMeasurement> out;
  for (double kmh : {20.0, 40.0}) {
    ftire::CleatTestOptions o;
    o.speed = kmh / 3.6;
    o.load_n = 4000.0;
    o.pressure = 2.5e5;
    o.cleat.cleat.width = o.cleat.cleat.height = 0.02;
    o.lead_in_m = 0.3;
    o.duration_s = o.lead_in_m / o.speed + 0.1;
    const ftire::CleatTestResult r = ftire::run_cleat_test(*model, o);
    EXPECT_TRUE(r.converged) << r.message;
    ftire::TydexWriteInfo info;
    info.measurement_id = "truth";
    const std::string p = write(dir, "v" + std::to_string(static_cast<int>(kmh)) + ".tdx",
                                ftire::format_tydex(ftire::cleat_test_tydex(r, o, info)));
    out.push_back(ftire::load_cleat_measurement(p));
  }
  return out;
}

// The multi-start diagnosis on hand-made stage results: a start far above the best cost is a
// local minimum; two starts at the same cost but 2 % apart in an item are a flat or rough valley
// (the shipped fit's first stage did that: 0.1088 and 0.1083, frequencies apart); 0.1 % apart is
// not flagged (the threshold is 1 %).
TEST(FitDiagnostics, MultiStartSpreadIsFlagged) {
  ftire::FitStage stage;
  stage.name = "s";
  ftire::FitParameter a, b;
  a.key = "modal[0].modes.in_plane_rotation.frequency";
  b.key = "modal[0].modes.in_plane_translation.frequency";
  stage.parameters = {a, b};
  ftire::FitStageSummary ss;
  ss.name = "s";
  ss.start_costs = {0.1088, 0.10833, 0.2};
  ss.start_solutions = {{41.0, 78.0}, {40.2, 78.05}, {35.0, 90.0}};
  const std::vector<std::string> f = ftire::multi_start_flags(ss, stage);
  int cost_flags = 0, spread_rot = 0, spread_trans = 0;
  for (const std::string& x : f) {
    cost_flags += x.find("more than 5 % above") != std::string::npos;
    spread_rot += x.find("apart in " + a.key) != std::string::npos;
    spread_trans += x.find("apart in " + b.key) != std::string::npos;
  }
  EXPECT_EQ(cost_flags, 1);
  EXPECT_EQ(spread_rot, 1);    // 41.0 vs 40.2: 2 %
  EXPECT_EQ(spread_trans, 0);  // 78.0 vs 78.05: 0.06 % (the 0.2 start is not near the best)
  ss.start_costs = {0.1, 0.1};
  ss.start_solutions = {{40.0, 78.0}, {40.04, 78.0}};
  EXPECT_TRUE(ftire::multi_start_flags(ss, stage).empty());
}

// Noise-free at the fit's resolution, starting 4 % and 3 % off: both frequencies come back
// within 0.5 % (the figure for this case; measured 2026-12-18: +0.010 % and -0.014 %,
// cost 0.0156 -> 2.5e-7, what is left being the optimizer's stopping tolerance on the
// finite-difference Jacobian of a simulation). The candidates are preprocessed to the truth's
// tolerance (kTightTolerance).
TEST(Fit, RecoversTwoFrequencies) {
  const fs::path d = fresh_dir("fit_recovery");
  const auto meas = truth_tests(d);
  const ftire::TireDataFile start = ftire::load_tire_data_file(kData + "fit_start.yaml");
  const ftire::TireDataFile truth = truth_data();
  const std::string p = write(d, "plan.yaml",
                              "fit_plan: 1\nwindow: {from: -20 ms, to: 90 ms}\nfinite_difference_step: 0.01\n"
                              "preprocess_tolerance: " + std::to_string(kTightTolerance) + "\nstages:\n"
                              "  - name: in-plane\n    max_evaluations: 60\n    parameters:\n"
                              "      - {key: '" + kRot + "', bounds: [30 Hz, 55 Hz]}\n"
                              "      - {key: '" + kTrans + "', bounds: [60 Hz, 95 Hz]}\n");
  const ftire::FitPlan plan = ftire::load_fit_plan(p, start.basic);
  ftire::FitOptions fo;
  fo.threads = 2;
  const ftire::FitSummary s = ftire::run_fit(start, plan, meas, fo);
  std::cout << s.Report().substr(0, 900) << "\n";  // the figures for the record
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_LT(s.cost_final, 0.05 * s.cost_initial);
  ASSERT_EQ(s.parameters.size(), 2u);
  const double rot_truth = truth.basic.modal[0].modes[0].frequency;
  const double trans_truth = truth.basic.modal[0].modes[1].frequency;
  EXPECT_NEAR(s.parameters[0].fitted / rot_truth, 1.0, 5e-3) << s.Report();
  EXPECT_NEAR(s.parameters[1].fitted / trans_truth, 1.0, 5e-3) << s.Report();
  for (const std::string& f : s.flags) EXPECT_EQ(f.find("non-identifiable"), std::string::npos) << f;
  // the fitted data carries the values
  EXPECT_DOUBLE_EQ(s.fitted.modal[0].modes[0].frequency, s.parameters[0].fitted);
  EXPECT_EQ(s.tests.size(), 2u);
}

// An item that does not act on Fx and Fz over a transversal cleat (the out-of-plane rotation
// damping) beside one that does: flagged non-identifiable from the Jacobian at the start (one
// evaluation allowed, so the stage stops at once and the report is of the start point).
TEST(Fit, AnItemWithoutEffectIsFlaggedNonIdentifiable) {
  const fs::path d = fresh_dir("fit_nonidentifiable");
  const auto meas = truth_tests(d);
  const ftire::TireDataFile start = ftire::load_tire_data_file(kData + "fit_start.yaml");
  const std::string p = write(d, "plan.yaml",
                              "fit_plan: 1\nwindow: {from: -20 ms, to: 90 ms}\nstages:\n"
                              "  - max_evaluations: 1\n    parameters:\n"
                              "      - {key: '" + kRot + "', bounds: [30 Hz, 55 Hz]}\n"
                              "      - {key: 'modal[0].modes.out_of_plane_rotation.damping_ratio', bounds: [0.01, 0.2]}\n");
  const ftire::FitSummary s = ftire::run_fit(start, ftire::load_fit_plan(p, start.basic), meas, {});
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_FALSE(s.complete);  // the evaluation limit ended the stage
  bool flagged = false;
  for (const std::string& f : s.flags)
    flagged = flagged || (f.find("non-identifiable") != std::string::npos &&
                          (f.find("out_of_plane_rotation") != std::string::npos || f.find("singular") != std::string::npos));
  EXPECT_TRUE(flagged) << s.Report();
}

// preprocess_floor (FitPlan): which missed preprocessings a fit takes. Converged: always.
// Missed: only with a floor, internal data present, and every fitted target evaluated (a
// failed static path leaves it non-finite) within the floor; validation figures do not count.
// The key is bounded like the other tolerances (0 .. 0.1).
TEST(FitPlan, APreprocessingFloorAcceptsOnlyMissesWithinIt) {
  ftire::PreprocessSummary s;
  s.termination = ftire::PreprocessTermination::kNoConvergence;
  s.internal.push_back({});
  const auto target = [](double err, bool fitted) {
    ftire::PreprocessTarget t;
    t.relative_error = err;
    t.fitted = fitted;
    return t;
  };
  s.targets = {target(0.004, true), target(-0.0138, true), target(0.2, false)};
  EXPECT_FALSE(ftire::accepted_at_floor(s, 0.0));   // no floor: a miss is rejected
  EXPECT_TRUE(ftire::accepted_at_floor(s, 0.02));   // |-1.38 %| within 2 %; validation ignored
  EXPECT_FALSE(ftire::accepted_at_floor(s, 0.01));  // not within 1 %
  s.targets[0].relative_error = std::nan("");
  EXPECT_FALSE(ftire::accepted_at_floor(s, 0.05));  // a target not computed
  s.targets[0].relative_error = 0.004;
  s.internal.clear();
  EXPECT_FALSE(ftire::accepted_at_floor(s, 0.05));  // no internal data
  s.termination = ftire::PreprocessTermination::kConverged;
  EXPECT_TRUE(ftire::accepted_at_floor(s, 0.0));
  expect_plan_error("fit_plan: 1\npreprocess_floor: 0.5\nstages:\n  - parameters:\n      - {key: '" + kRot +
                        "', bounds: [30 Hz, 50 Hz]}\n",
                    "preprocess_floor", 2);
  const fs::path d = fresh_dir("fit_floor_plan");
  const ftire::TireDataFile base = ftire::load_tire_data_file(kData + "fit_start.yaml");
  const std::string p = write(d, "plan.yaml",
                              "fit_plan: 1\npreprocess_floor: 0.03\nstages:\n  - parameters:\n      - {key: '" + kRot +
                                  "', bounds: [30 Hz, 50 Hz]}\n");
  EXPECT_DOUBLE_EQ(ftire::load_fit_plan(p, base.basic).preprocess_floor, 0.03);
}

// An upper bound below the truth: the item ends at the bound and is flagged.
TEST(Fit, AnItemPushedAgainstItsBoundIsFlagged) {
  const fs::path d = fresh_dir("fit_bound");
  const auto meas = truth_tests(d);
  const ftire::TireDataFile start = ftire::load_tire_data_file(kData + "fit_start.yaml");
  const std::string p = write(d, "plan.yaml",
                              "fit_plan: 1\nwindow: {from: -20 ms, to: 90 ms}\nstages:\n"
                              "  - max_evaluations: 30\n    parameters:\n"
                              "      - {key: '" + kRot + "', bounds: [35 Hz, 40.8 Hz]}\n");
  const ftire::FitPlan plan = ftire::load_fit_plan(p, start.basic);
  const ftire::FitSummary s = ftire::run_fit(start, plan, meas, {});
  ASSERT_TRUE(s.ok) << s.message;
  ASSERT_EQ(s.parameters.size(), 1u);
  EXPECT_NEAR(s.parameters[0].fitted, 40.8, 1e-3) << s.Report();
  EXPECT_TRUE(s.parameters[0].at_bound);
  bool flagged = false;
  for (const std::string& f : s.flags) flagged = flagged || f.find("at bound") != std::string::npos;
  EXPECT_TRUE(flagged) << s.Report();
}

// The stage's settings are what its evaluations compare: its window must hold samples of every
// test, its test entries must name a measurement and its channels must be measured.
TEST(Fit, AStagesWindowAndTestSettingsAreWhatItCompares) {
  const fs::path d = fresh_dir("fit_stage_settings");
  auto meas = truth_tests(d);
  const ftire::TireDataFile start = ftire::load_tire_data_file(kData + "fit_start.yaml");
  const auto fails_with = [&](const std::string& stage_lines, const std::string& n1, const std::string& n2) {
    const std::string p = write(d, "plan.yaml", "fit_plan: 1\nstages:\n  - max_evaluations: 1\n" + stage_lines +
                                                    "    parameters:\n      - {key: '" + kRot +
                                                    "', bounds: [35 Hz, 45 Hz]}\n");
    const ftire::FitPlan plan = ftire::load_fit_plan(p, start.basic);
    try {
      ftire::run_fit(start, plan, meas, {});
      ADD_FAILURE() << "no error for " << stage_lines;
    } catch (const ftire::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(n1), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(n2), std::string::npos) << e.what();
    }
  };
  // 0.4-0.5 s after the cleat: beyond the 0.1 s the tests last (the plan's window is fine)
  fails_with("    window: {from: 400 ms, to: 500 ms}\n", "window", "at least 8 available samples");
  fails_with("    tests: {v40.tdx: {window: {from: 400 ms, to: 500 ms}}}\n", "v40.tdx", "at least 8 available samples");
  fails_with("    tests: {nope.tdx: {weight: 2}}\n", "stages[0].tests.nope.tdx", "no such measurement");
  fails_with("    tests: {v20.tdx: {weight: 0}, v40.tdx: {weight: 0}}\n", "stages[0].tests", "weight > 0");
  std::erase_if(meas[1].channels, [](const ftire::MeasuredChannel& c) { return c.quantity == ftire::Load::kFy; });
  fails_with("    tests: {v40.tdx: {channels: [fz, fy]}}\n", "v40.tdx", "fy");
}

TEST(Fit, AMeasurementWithoutAComparedChannelIsAnInputError) {
  const fs::path d = fresh_dir("fit_missing_channel");
  auto meas = truth_tests(d);
  meas[1].channels.erase(meas[1].channels.begin());  // drop FX
  const ftire::TireDataFile start = ftire::load_tire_data_file(kData + "fit_start.yaml");
  const std::string p = write(d, "plan.yaml", "fit_plan: 1\nstages:\n  - parameters:\n      - {key: '" + kRot +
                                                  "', bounds: [35 Hz, 45 Hz]}\n");
  const ftire::FitPlan plan = ftire::load_fit_plan(p, start.basic);
  try {
    ftire::run_fit(start, plan, meas, {});
    FAIL();
  } catch (const ftire::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("v40.tdx"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("fx"), std::string::npos) << e.what();
  }
}

}  // namespace
