// Linearization of the standing FTire model and its hub transfer functions
// (ftire/ftire_linear.h) against the full nonlinear model: a small-amplitude harmonic hub motion
// in the time domain (FTireSimulation), whose amplitude keeps the friction elements stuck.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "ftire/ftire_linear.h"
#include "ftire/ftire_static.h"
#include "ftire/preprocess.h"
#include "ftire/tire_data.h"

namespace ftire {
namespace {

const std::string kData = std::string(FTIRE_SOURCE_DIR) + "/tests/data/ftire/model_205_55R16.yaml";

// The synthetic tire preprocessed in memory (its basic data is the model's own, so this is the
// file ftire-sim info would write).
TireDataFile preprocessed_tire() {
  TireDataFile f = load_tire_data_file(kData);
  PreprocessOptions o;
  o.validate = false;
  const PreprocessSummary s = preprocess_tire_data(f, kData, o);
  EXPECT_TRUE(s.ok()) << s.BriefReport();
  f.preprocessed = preprocessed_data_for(f, s);
  return f;
}

TEST(FTireTransfer, HubZToFzMatchesASmallAmplitudeTimeDomainRunBelow150Hz) {
  const TireDataFile file = preprocessed_tire();
  const auto model = load_ftire_model(file, "tire");
  const double p = file.basic.operating.nominal_pressure;
  FTireStaticCaseOptions so;
  so.pressure = p;
  so.load_n = 4000.0;
  const FTireStaticCaseSummary st = ftire_static_load_case(*model, so);
  ASSERT_TRUE(st.converged) << st.message;
  const double z0 = st.touch_height_m - st.steps.back().deflection_m;
  FlatRoad road(0.0, 1.0);
  RimPose pose;
  pose.position = Eigen::Vector3d(0.0, 0.0, z0);
  const FTireLinearization lin = linearize_ftire(*model, road, pose, st.final_state, p);
  std::vector<double> grid;
  for (double f = 1.0; f <= 150.0; f += 1.0) grid.push_back(f);
  const auto h = hub_transfer(lin, *model, HubInput::kZ, HubOutput::kFz, grid);
  double peak = 0.0;
  for (const auto& x : h) peak = std::max(peak, std::abs(x));

  // 0.1 mm: a tenth of the rim friction elements' 1 mm slip travel, and the tread's tangential
  // motion under a vertical oscillation is far below its slip; 0.3 s covers the decay of the
  // 5 %-damped modes (e-folding time 1/(zeta omega) ~ 80 ms at 40 Hz); the last 10 periods are
  // projected on sin and cos
  const double amplitude = 1e-4, step = 1e-4, duration = 0.3;
  for (double fhz : {20.0, 60.0, 100.0}) {
    const double w = 2.0 * std::numbers::pi * fhz;
    FTireSimulation sim(*model, road, FTireSimulationOptions{});
    const RimTrajectory traj = [&](double t) {
      RimKinematics k;
      k.pose.position = Eigen::Vector3d(0.0, 0.0, z0 + amplitude * std::sin(w * t));
      k.pose.velocity = Eigen::Vector3d(0.0, 0.0, amplitude * w * std::cos(w * t));
      k.acceleration = Eigen::Vector3d(0.0, 0.0, -amplitude * w * w * std::sin(w * t));
      return k;
    };
    FTireState s0 = st.final_state;
    s0.time = 0.0;
    sim.initialize(s0, traj, p);
    const double f0 = sim.output().force_c.z();
    double a = 0.0, b = 0.0;
    int count = 0;
    const int n = static_cast<int>(std::lround(duration / step));
    for (int k = 1; k <= n; ++k) {
      const FTireStepSummary r = sim.step(step);
      ASSERT_TRUE(r.converged) << r.message;
      const double t = k * step;
      if (t > duration - 10.0 / fhz) {
        const double y = sim.output().force_c.z() - f0;
        a += y * std::sin(w * t);
        b += y * std::cos(w * t);
        ++count;
      }
    }
    // y = Re(H A e^{i w t}) = A (Re H sin... ): with u = A sin(w t), y = A (Re H sin + Im H cos)
    const std::complex<double> h_time(2.0 * a / count / amplitude, 2.0 * b / count / amplitude);
    const auto h_lin = hub_transfer(lin, *model, HubInput::kZ, HubOutput::kFz, {fhz})[0];
    // the criterion: within 5 % of the peak magnitude below 150 Hz
    EXPECT_LE(std::abs(h_time - h_lin), 0.05 * peak)
        << fhz << " Hz: linear " << h_lin << ", time domain " << h_time << ", peak " << peak;
    // and each within 2 % of the time-domain value: what is left is the 0.1 mm amplitude's
    // nonlinearity (the progressive radial spring, the footprint's growth) and Newmark's period
    // error (w h)^2 / 12 = 3e-4 at 100 Hz; measured 0.7 % at 20 Hz, 0.02 % at 60 Hz, 0.3 % at
    // 100 Hz. (A linearization that let round-off decide whether the friction elements left at
    // their limit by the static solve stick or slip was 10-17 % off at 60 and 100 Hz.)
    EXPECT_LE(std::abs(h_time - h_lin), 0.02 * std::abs(h_time))
        << fhz << " Hz: linear " << h_lin << ", time domain " << h_time;
  }
}

}  // namespace
}  // namespace ftire
