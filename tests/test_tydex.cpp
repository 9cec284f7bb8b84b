// TYDEX files and cleat-test measurements: hand-written files with units, factors, offsets and
// NOTAVAIL samples; located errors for malformed files and missing conditions; the writer's
// round trip; the W-axis moment transfer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "ftire/atomic_file.h"
#include "ftire/error.h"
#include "ftire/measurement.h"
#include "ftire/tydex.h"

namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::path(FTIRE_BINARY_DIR) / "test_tmp" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A hand-written cleat test in non-SI units: km/h, kN with a factor, bar, mm, deg, rpm, ms.
const char* kHandWritten = R"(**HEADER
RELEASE   Release of TYDEX format       -         1.3
MEASID    Hand written test             -         hand-1
**COMMENTS
Written by hand for the reader's tests.
**CONSTANTS
LONGVEL   Longitudinal velocity         km/h      36
PRELOAD   Vertical preload              kN        4.5
INFLPRES  Inflation pressure            bar       2.5
INCLANGL  Inclination angle             deg       0
CLEATWID  Cleat width                   mm        20
CLEATHGT  Cleat height                  mm        15
CLEATANG  Cleat angle                   deg       30
CLEATPRF  Cleat profile                 -         trapezoid
CLEATEDG  Cleat chamfer                 mm        3
RIG       Test rig                      -         drum
DRUMRAD   Drum radius                   m         1.25
LEADIN    Rolled to the cleat           cm        40
ROTSPEED  Wheel speed                   rpm       300
**MEASURCHANNELS
RUNTIME   Running time                  ms        1         0
FX        Longitudinal force            kN        0.001     0
FZW       Vertical force                N         2         100
MYW       Rolling moment                Nm        1
**MEASURDATA
0 10 2000 5
1 -20 NOTAVAIL 6
2 30 2010 7
**END
)";

TEST(Tydex, ReadsAHandWrittenFileWithUnitsFactorsAndNotAvail) {
  const ftire::TydexFile f = ftire::parse_tydex(kHandWritten, "hand.tdx");
  EXPECT_EQ(f.header.size(), 2u);
  EXPECT_EQ(f.comments.size(), 1u);
  ASSERT_EQ(f.channels.size(), 4u);
  EXPECT_EQ(f.samples(), 3u);
  // factor and offset are applied at reading: FZW = 2 * stored + 100 [N]
  const auto fz = *f.channel_si("FZW", ftire::Dimension::kForce);
  EXPECT_DOUBLE_EQ(fz[0], 4100.0);
  EXPECT_TRUE(std::isnan(fz[1]));  // NOTAVAIL
  EXPECT_DOUBLE_EQ(fz[2], 4120.0);
  // FX: stored 10 x factor 0.001 = 0.01 kN = 10 N
  EXPECT_DOUBLE_EQ((*f.channel_si("FX", ftire::Dimension::kForce))[0], 10.0);
  EXPECT_DOUBLE_EQ((*f.channel_si("RUNTIME", ftire::Dimension::kTime))[2], 0.002);
  EXPECT_DOUBLE_EQ(*f.constant_si("LONGVEL", ftire::Dimension::kSpeed), 10.0);
  EXPECT_DOUBLE_EQ(*f.constant_si("INFLPRES", ftire::Dimension::kPressure), 2.5e5);
  EXPECT_FALSE(f.constant_si("NOSUCH", ftire::Dimension::kForce).has_value());
  // a unit of the wrong dimension names the line of the constant
  try {
    f.constant_si("LONGVEL", ftire::Dimension::kForce);
    FAIL();
  } catch (const ftire::InputError& e) {
    EXPECT_EQ(e.where().line, 7);
    EXPECT_NE(std::string(e.what()).find("**CONSTANTS.LONGVEL"), std::string::npos);
  }
}

TEST(Tydex, MeasurementConditionsComeFromTheFile) {
  const fs::path d = fresh_dir("tydex_conditions");
  const std::string p = (d / "hand.tdx").string();
  ftire::write_text_atomic(p, kHandWritten);
  const ftire::CleatMeasurement m = ftire::load_cleat_measurement(p);
  const ftire::CleatTestOptions& c = m.conditions;
  EXPECT_DOUBLE_EQ(c.speed, 10.0);
  ASSERT_TRUE(c.load_n.has_value());
  EXPECT_DOUBLE_EQ(*c.load_n, 4500.0);
  EXPECT_DOUBLE_EQ(c.pressure, 2.5e5);
  EXPECT_DOUBLE_EQ(c.cleat.cleat.width, 0.02);
  EXPECT_DOUBLE_EQ(c.cleat.cleat.height, 0.015);
  EXPECT_DOUBLE_EQ(c.cleat.cleat.edge, 0.003);
  EXPECT_EQ(c.cleat.cleat.profile, ftire::CleatProfile::kTrapezoid);
  EXPECT_NEAR(c.cleat.angle_rad, std::numbers::pi / 6.0, 1e-15);
  ASSERT_TRUE(c.drum_radius_m.has_value());
  EXPECT_DOUBLE_EQ(*c.drum_radius_m, 1.25);
  EXPECT_DOUBLE_EQ(c.lead_in_m, 0.4);
  // r_e = V / Omega with Omega = 300 rpm = 10 pi rad/s
  EXPECT_NEAR(c.rolling_radius_m, 10.0 / (10.0 * std::numbers::pi), 1e-14);
  EXPECT_DOUBLE_EQ(m.cleat_time_s(), 0.04);
  ASSERT_NE(m.find(ftire::Load::kFz), nullptr);
  EXPECT_EQ(m.find(ftire::Load::kFz)->axes, ftire::Axes::kW);
  EXPECT_EQ(m.find(ftire::Load::kMy)->source, "MYW");
  EXPECT_EQ(m.find(ftire::Load::kFy), nullptr);
}

// Each malformed file gives an InputError at the right line naming the item.
struct Broken {
  std::string what, from, to;
  int line;
  std::string item;
};

TEST(Tydex, MalformedFilesGiveLocatedErrors) {
  const std::vector<Broken> cases = {
      {"no header", "**HEADER\n", "", 1, "section"},
      {"a row too short", "1 -20 NOTAVAIL 6\n", "1 -20 6\n", 27, "**MEASURDATA"},
      {"a word in the data", "2 30 2010 7\n", "2 thirty 2010 7\n", 28, "**MEASURDATA.FX"},
      {"no **END", "**END\n", "", 28, "**END"},
      {"a channel without a factor", "FX        Longitudinal force            kN        0.001     0\n",
       "FX        Longitudinal force\n", 22, "**MEASURCHANNELS.FX"},
      {"sections out of order", "**COMMENTS\n", "**MEASURDATA\n", 4, "section"},
  };
  for (const Broken& b : cases) {
    std::string text = kHandWritten;
    const auto at = text.find(b.from);
    ASSERT_NE(at, std::string::npos) << b.what;
    text.replace(at, b.from.size(), b.to);
    try {
      ftire::parse_tydex(text, "broken.tdx");
      ADD_FAILURE() << b.what << ": no error";
    } catch (const ftire::InputError& e) {
      EXPECT_EQ(e.where().file, "broken.tdx") << b.what;
      EXPECT_EQ(e.where().line, b.line) << b.what << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(b.item), std::string::npos) << b.what << ": " << e.what();
    }
  }
}

TEST(Tydex, MissingConditionsUnknownUnitsAndTimeOrderAreErrors) {
  const fs::path d = fresh_dir("tydex_bad_conditions");
  const auto expect_error = [&](const std::string& from, const std::string& to, const std::string& item) {
    std::string text = kHandWritten;
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const std::string p = (d / "bad.tdx").string();
    ftire::write_text_atomic(p, text);
    try {
      ftire::load_cleat_measurement(p);
      ADD_FAILURE() << item << ": no error";
    } catch (const ftire::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(item), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.tdx"), std::string::npos) << e.what();
    }
  };
  expect_error("INFLPRES  Inflation pressure            bar       2.5\n", "", "INFLPRES");
  expect_error("LEADIN    Rolled to the cleat           cm        40\n", "", "LEADIN");
  expect_error("PRELOAD   Vertical preload              kN        4.5\n", "", "PRELOAD");
  expect_error("INFLPRES  Inflation pressure            bar       2.5", "INFLPRES  Inflation pressure  bars  2.5",
               "INFLPRES");
  expect_error("FZW       Vertical force                N         2         100",
               "FZW       Vertical force                furlong   2         100", "FZW");
  expect_error("2 30 2010 7\n", "0.5 30 2010 7\n", "RUNTIME");  // time goes back
  expect_error("INCLANGL  Inclination angle             deg       0", "INCLANGL  Inclination angle  deg  3",
               "INCLANGL");
}

// A simulated result written as TYDEX and read back gives the same channels (9 significant
// digits written: relative 1e-8) and conditions; moments move to the W-axis origin by h x F.
TEST(Tydex, CleatResultRoundTripAndWAxisMoments) {
  ftire::CleatTestResult r;
  r.converged = true;
  r.axle_height_m = 0.3;
  r.spin_rad_s = 30.0;
  for (int k = 0; k < 5; ++k) {
    r.time_s.push_back(5e-4 * k);
    r.x_m.push_back(-0.3 + 5e-3 * k);
    r.fx_n.push_back(-100.0 + 10 * k);
    r.fy_n.push_back(20.0 * k);
    r.fz_n.push_back(4000.0 + 3.3 * k);
    r.mx_nm.push_back(1.0 * k);
    r.my_nm.push_back(-5.0 + k);
    r.mz_nm.push_back(0.25 * k);
  }
  ftire::CleatTestOptions o;
  o.speed = 10.0;
  o.load_n = 4000.0;
  o.pressure = 2.4e5;
  o.cleat.cleat.width = 0.02;
  o.cleat.cleat.height = 0.01;
  o.lead_in_m = 0.3;
  ftire::TydexWriteInfo info;
  info.measurement_id = "round-trip";
  const fs::path d = fresh_dir("tydex_round_trip");
  const std::string p = (d / "sim.tdx").string();
  ftire::write_text_atomic(p, ftire::format_tydex(ftire::cleat_test_tydex(r, o, info)));
  const ftire::CleatMeasurement m = ftire::load_cleat_measurement(p);
  EXPECT_TRUE(m.synthetic);
  EXPECT_DOUBLE_EQ(m.conditions.speed, 10.0);
  EXPECT_DOUBLE_EQ(*m.conditions.load_n, 4000.0);
  EXPECT_NEAR(m.conditions.rolling_radius_m, 10.0 / 30.0, 1e-15);
  ASSERT_EQ(m.time_s.size(), 5u);
  const auto* fz = m.find(ftire::Load::kFz);
  const auto* mx = m.find(ftire::Load::kMx);
  const auto* my = m.find(ftire::Load::kMy);
  ASSERT_TRUE(fz && mx && my);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(fz->values[k], r.fz_n[k], 1e-8 * 4000.0);
    // M_W = M_C + (0, 0, h) x F: M_x - h F_y, M_y + h F_x
    EXPECT_NEAR(mx->values[k], r.mx_nm[k] - 0.3 * r.fy_n[k], 1e-6);
    EXPECT_NEAR(my->values[k], r.my_nm[k] + 0.3 * r.fx_n[k], 1e-6);
    const Eigen::Vector3d F(r.fx_n[k], r.fy_n[k], r.fz_n[k]), M(r.mx_nm[k], r.my_nm[k], r.mz_nm[k]);
    EXPECT_NEAR(ftire::load_in_axes(ftire::Load::kMy, ftire::Axes::kW, F, M, 0.3), my->values[k], 1e-6);
    EXPECT_DOUBLE_EQ(ftire::load_in_axes(ftire::Load::kMy, ftire::Axes::kC, F, M, 0.3), M.y());
  }
}

// The CSV alternative: columns "name [unit]" (plain names C-axis, _w W-axis), conditions in
// the YAML sidecar beside it; a sidecar key that does not exist is an error naming the sidecar.
TEST(Tydex, CsvWithSidecar) {
  const fs::path d = fresh_dir("csv_sidecar");
  const std::string csv = (d / "t1.csv").string();
  ftire::write_text_atomic(csv, "time [ms],fx [kN],fz_w [N],x [m]\n0,0.1,4000,0\n1,0.2,,0.01\n2,0.3,4010,0.02\n");
  ftire::write_text_atomic((d / "t1.yaml").string(),
                           "speed: 36 km/h\nload: 4 kN\npressure: 2.5 bar\n"
                           "cleat: {width: 20 mm, height: 10 mm, profile: round, edge: 2 mm}\nlead_in: 0.3 m\n"
                           "spin: 30 rad/s\nsynthetic: true\n");
  const ftire::CleatMeasurement m = ftire::load_cleat_measurement(csv);
  EXPECT_TRUE(m.synthetic);
  EXPECT_DOUBLE_EQ(m.conditions.speed, 10.0);
  EXPECT_DOUBLE_EQ(*m.conditions.load_n, 4000.0);
  EXPECT_EQ(m.conditions.cleat.cleat.profile, ftire::CleatProfile::kRound);
  EXPECT_NEAR(m.conditions.rolling_radius_m, 1.0 / 3.0, 1e-15);
  ASSERT_EQ(m.time_s.size(), 3u);
  EXPECT_DOUBLE_EQ(m.time_s[2], 0.002);
  const auto* fx = m.find(ftire::Load::kFx);
  const auto* fz = m.find(ftire::Load::kFz);
  ASSERT_TRUE(fx && fz);
  EXPECT_EQ(fx->axes, ftire::Axes::kC);
  EXPECT_EQ(fz->axes, ftire::Axes::kW);
  EXPECT_DOUBLE_EQ(fx->values[1], 200.0);
  EXPECT_TRUE(std::isnan(fz->values[1]));
  ftire::write_text_atomic((d / "t1.yaml").string(), "speed: 10\nload: 4000\npressure: 2.5e5\n"
                                                      "cleat: {width: 0.02, height: 0.01}\nlead_in: 0.3\nspeeed: 3\n");
  try {
    ftire::load_cleat_measurement(csv);
    FAIL();
  } catch (const ftire::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("t1.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("speeed"), std::string::npos) << e.what();
  }
}

// Synthetic errors: the offset and drift are exact, the noise has the requested spread.
TEST(Tydex, SyntheticErrorsHaveTheRequestedSize) {
  ftire::TydexFile f;
  ftire::TydexChannel t, fz;
  t.name = "RUNTIME";
  t.unit = "s";
  fz.name = "FZW";
  fz.unit = "N";
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    t.values.push_back(1e-4 * k);
    fz.values.push_back(0.0);
  }
  f.channels = {t, fz};
  ftire::MeasurementErrors e;
  e.noise = 10.0;
  e.offset = 50.0;
  e.drift_per_s = 100.0;
  ftire::add_measurement_errors(f, e);
  double mean_res = 0.0, var = 0.0;
  for (int k = 0; k < n; ++k) mean_res += (f.channels[1].values[k] - 50.0 - 100.0 * 1e-4 * k) / n;
  for (int k = 0; k < n; ++k) {
    const double r = f.channels[1].values[k] - 50.0 - 100.0 * 1e-4 * k;
    var += r * r / n;
  }
  // n = 20000 samples: the sample mean of N(0, 10^2) is within 4 sigma / sqrt(n) = 0.28 N, the
  // sample std within 3 % of 10
  EXPECT_NEAR(mean_res, 0.0, 0.3);
  EXPECT_NEAR(std::sqrt(var), 10.0, 0.3);
  EXPECT_EQ(f.channels[0].values[5], 5e-4);  // time untouched
}

}  // namespace
