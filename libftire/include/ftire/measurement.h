#pragma once
// Cleat-test measurements (the input of FTire/fit, docs/tydex.md): the test conditions and the
// measured force and moment channels of one fixed-axle cleat test, read from a TYDEX file (or a
// CSV file with a YAML sidecar), and the other direction: a simulated cleat test written as
// TYDEX, so that simulations can stand in for measurements.
//
// Axis systems. The simulation gives the forces of the tire on the rim and the moments about the
// rim centre in the C-axis system (x forward, y left, z up, origin at the wheel centre, not
// spinning). TYDEX channels with a trailing W (FYW, FZW, MXW, MYW, MZW; FX has the same value in
// both at zero camber) are in the W-axis system: the same directions at zero camber, origin at
// the road plane below the wheel centre, so with h the wheel centre's height above that point
//   F_W = F_C,   M_W = M_C + (0, 0, h) x F_C = (M_x - h F_y, M_y + h F_x, M_z).
// Names ending in C (FXC ... MZC) are C-axis. Comparisons are made in the measurement's axes.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "ftire/ftire_rigs.h"
#include "ftire/tydex.h"

namespace ftire {

enum class Axes { kC, kW };
const char* to_string(Axes a);

/// The six wheel loads, as channel quantities.
enum class Load { kFx, kFy, kFz, kMx, kMy, kMz };
const char* to_string(Load q);  ///< "fx" ... "mz"
std::optional<Load> parse_load(const std::string& name);  ///< "fx" ... "mz"
/// The value of `q` in axes `a` from C-axis force [N] and moment [N m] at height h [m].
double load_in_axes(Load q, Axes a, const Eigen::Vector3d& force_c, const Eigen::Vector3d& moment_c,
                    double h);

struct MeasuredChannel {
  Load quantity = Load::kFz;
  Axes axes = Axes::kW;
  std::string source;  ///< channel name in the file, e.g. "FZW"
  int line = 0;        ///< its line in the file (0: unknown)
  std::vector<double> values;  ///< SI (N, N m); NaN: not available
};

struct CleatMeasurement {
  std::string path;    ///< as given
  std::string sha256;  ///< of the file's bytes (the sidecar's too, for CSV: of both)
  bool synthetic = false;  ///< the file says it was simulated
  /// The test conditions as a cleat test: speed, load or axle height, pressure, cleat (with
  /// angle), rig, lead-in (RUNTIME 0 is the start of rolling, the cleat's centre lead_in ahead),
  /// rolling radius from the measured spin when given (else 0: free rolling), duration the last
  /// sample's time. step_s and simulation are left at their defaults for the caller to set.
  CleatTestOptions conditions;
  std::vector<double> time_s;  ///< strictly increasing, from 0
  std::vector<MeasuredChannel> channels;
  const MeasuredChannel* find(Load q) const;
  /// [s] when the cleat's centre passes below the wheel centre: lead_in / speed
  double cleat_time_s() const { return conditions.lead_in_m / conditions.speed; }
};

/// Reads a TYDEX file (first line **HEADER) or a CSV file with its YAML sidecar (the CSV path
/// with its extension replaced by .yaml). Throws InputError naming the file, line and item for
/// missing or invalid test conditions, unknown units, a non-increasing time column, NaN times.
CleatMeasurement load_cleat_measurement(const std::string& path);

/// What a simulated test file says about itself.
struct TydexWriteInfo {
  std::string measurement_id;  ///< MEASID, one token
  std::string tire;            ///< tire description for the comments
  std::string date;            ///< ISO date for DATE; empty: not written
  std::vector<std::string> comments;  ///< more comment lines (e.g. SYNTHETIC, the noise added)
  bool synthetic = true;       ///< writes the SYNTHETIC constant
};

/// A cleat-test result as a TYDEX file: conditions as constants (LONGVEL, PRELOAD or AXLEHGT,
/// INFLPRES, INCLANGL, CLEATWID, CLEATHGT, CLEATANG, CLEATPRF, CLEATEDG, RIG, DRUMRAD, LEADIN,
/// ROTSPEED), channels RUNTIME, DISTANCE, FX, FYW, FZW, MXW, MYW, MZW (W-axis, h the held axle
/// height above the road plane; on the drum rig above the drum top).
TydexFile cleat_test_tydex(const CleatTestResult& result, const CleatTestOptions& options,
                           const TydexWriteInfo& info);

/// Synthetic measurement errors added to a simulated channel: white noise of standard deviation
/// `noise`, a constant offset and a linear drift over time (units of the channel: N or N m, and
/// per second), seeded so that files are reproducible.
struct MeasurementErrors {
  double noise = 0.0;
  double offset = 0.0;
  double drift_per_s = 0.0;
  unsigned long seed = 1;
};
/// Adds `e` to every force and moment channel of `file` (forces as given; moments scaled by
/// 0.3 m, a lever of the order of the wheel radius) in place.
void add_measurement_errors(TydexFile& file, const MeasurementErrors& e);

}  // namespace ftire
