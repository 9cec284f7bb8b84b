// FTire/fit parameter recovery on the shipped example (docs/ftire-fit.md "Accuracy"): the
// shipped plan (designs/205_55R16/fit.yaml) from measurements/start.yaml against the eight
// SYNTHETIC cleat tests of measurements/, which truth.yaml made at a finer discretization
// (150 segments, 1 mm, 0.25 ms against the fit's 100 segments, 2 mm, 0.5 ms) with 15 N noise,
// offsets and drifts. The start is 4 %, 3 %, 17 % and 18 % off the truth in the two in-plane
// frequencies and damping ratios; the bar for the fitted items is 3 % of the truth.
// Measured 2026-12-18 (final cost 0.0232, 83 evaluations): +0.07 %, -0.05 %, +2.67 %, -1.43 %
// (the two other recovery sets of docs/ftire-fit.md: within 1 %). The whole fit runs here
// (8.5 min alone on two threads), which is why this test has a file of its own and a longer
// time limit (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "ftire/fit.h"
#include "ftire/measurement.h"
#include "ftire/tire_data.h"

namespace {

const std::string kDir = std::string(FTIRE_SOURCE_DIR) + "/designs/205_55R16/";

// the truth's value of a fitted item, by its key (the four in-plane modal items)
double truth_value(const ftire::TireData& truth, const std::string& key) {
  const auto& modes = truth.modal.at(0).modes;
  const auto& mode = key.find("in_plane_rotation") != std::string::npos ? modes.at(0) : modes.at(1);
  EXPECT_EQ(mode.name, key.find("in_plane_rotation") != std::string::npos ? "in_plane_rotation"
                                                                             : "in_plane_translation");
  return key.find("damping_ratio") != std::string::npos ? mode.damping_ratio : mode.frequency;
}

TEST(FitRecovery, TheShippedPlanRecoversTheShippedTruthFromNoisyFinerData) {
  const ftire::TireDataFile start = ftire::load_tire_data_file(kDir + "measurements/start.yaml");
  const ftire::TireDataFile truth = ftire::load_tire_data_file(kDir + "measurements/truth.yaml");
  const ftire::FitPlan plan = ftire::load_fit_plan(kDir + "fit.yaml", start.basic);
  std::vector<ftire::CleatMeasurement> meas;
  for (const auto& e : std::filesystem::directory_iterator(kDir + "measurements"))
    if (e.path().extension() == ".tdx") meas.push_back(ftire::load_cleat_measurement(e.path().string()));
  ASSERT_EQ(meas.size(), 8u);
  ftire::FitOptions o;
  o.threads = 2;
  const ftire::FitSummary s = ftire::run_fit(start, plan, meas, o);
  std::cout << s.Report().substr(0, 1200) << "\n";  // the figures for the record
  ASSERT_TRUE(s.ok) << s.message;
  ASSERT_EQ(s.parameters.size(), 4u);
  for (const ftire::FitParameterResult& p : s.parameters) {
    const double t = truth_value(truth.basic, p.key);
    // the start really is off (the test would pass trivially otherwise)
    EXPECT_GT(std::abs(p.initial / t - 1.0), 0.025) << p.key;
    EXPECT_NEAR(p.fitted / t, 1.0, 0.03) << p.key << ": fitted " << p.fitted << ", truth " << t;
  }
}

}  // namespace
