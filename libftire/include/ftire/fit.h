#pragma once
// FTire/fit (the seed's procedure 3; docs/ftire-fit.md): least-squares identification of basic
// data items of a tire data file from cleat-test measurements.
//
// A fit plan names the free basic-data items (by their key paths in the data file), their bounds,
// start values and scaling, the channels, time windows and weights per test, and the optimizer
// of each stage. Every objective evaluation writes the candidate basic data, preprocesses it
// (warm-started from the stage's start point, keeping its static values within
// preprocess_warm_tolerance; cached by the basic-data hash), builds the
// model at the plan's discretization and simulates every test (in parallel). The residual of a
// test channel over its window is
//   e_i = (s(t_i) - m_i) - (a + b t_i),    r_i = sqrt(w / n) e_i / sigma
// with s the simulated channel interpolated at the measured times t_i, m the measurement, a and
// b the offset and drift of that measurement channel (nuisance parameters, eliminated exactly
// by linear least squares in every evaluation: the residual is the projection of s - m off
// span{1, t}), sigma the measured channel's standard deviation over the window (so channels
// of different size weigh alike), n the number of samples and w the product of the test's and
// the channel's weights. The cost is 1/2 sum r_i^2: 1/2 sum w (normalized RMS error)^2.
#include <Eigen/Core>

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ftire/json.h"
#include "ftire/measurement.h"
#include "ftire/preprocess.h"
#include "ftire/tire_data.h"
#include "ftire/units.h"

namespace ftire {

/// A basic-data item the fit may change.
struct FitParameter {
  std::string key;  ///< key path, e.g. "modal[0].modes.in_plane_rotation.frequency"
  /// true for a table (e.g. "static[0].flat.fz"): the free value is a factor on every entry
  bool scale = false;
  Dimension dimension = Dimension::kDimensionless;  ///< of the value (factor: dimensionless)
  double initial = 0.0;  ///< SI (or the factor): the plan's start, else the file's value (1)
  double lower = 0.0;    ///< SI, < upper
  double upper = 0.0;
  bool log_scale = true;  ///< the optimizer works on ln(value) (needs lower > 0)
  int line = 0;           ///< in the plan
};

struct FitChannel {
  Load quantity = Load::kFz;
  double weight = 1.0;  ///< >= 0
};

/// [s] relative to the cleat passage (lead_in / speed).
struct FitWindow {
  double from_s = -0.03;
  double to_s = 0.12;
};

/// Settings for the tests whose file name (without directory) equals `file`.
struct FitTestSettings {
  std::string file;
  double weight = 1.0;
  std::optional<std::vector<FitChannel>> channels;
  std::optional<FitWindow> window;
};

enum class FitOptimizer {
  kCeresLevenbergMarquardt,  ///< ceres_lm
  kCeresDogleg,              ///< ceres_dogleg
  kNloptBobyqa,              ///< nlopt_bobyqa (derivative-free local)
  kNloptSbplx,               ///< nlopt_sbplx (derivative-free local)
  kNloptCrs2,                ///< nlopt_crs2 (global, needs finite bounds)
  kNloptDirectL,             ///< nlopt_direct_l (global)
  kNloptMlsl,                ///< nlopt_mlsl (global multi-level single-linkage, BOBYQA inside)
};
const char* to_string(FitOptimizer o);

struct FitStage {
  std::string name;
  FitOptimizer optimizer = FitOptimizer::kCeresLevenbergMarquardt;
  std::vector<FitParameter> parameters;
  int max_evaluations = 200;  ///< objective evaluations (a Jacobian counts as its columns)
  int multi_start = 1;        ///< starts: the current values, then seeded random points
  std::optional<std::vector<FitChannel>> channels;  ///< absent: the plan's
  std::optional<FitWindow> window;                  ///< absent: the plan's (or the test's)
  /// this stage's settings per test; an entry replaces the plan's entry for that test
  std::vector<FitTestSettings> tests;
};

enum class FitNuisance { kNone, kOffset, kOffsetDrift };

struct FitPlan {
  std::string path;
  std::string sha256;
  // the simulation of every evaluation (absent: the tire data file's discretization)
  std::optional<int> belt_segments;
  std::optional<int> contact_lines;
  std::optional<double> contact_spacing;  ///< [m]
  double step_s = 5e-4;                   ///< [s] integration step of the simulated tests
  FitNuisance nuisance = FitNuisance::kOffsetDrift;
  /// relative finite-difference step (on the log scale: of ln value; linear: of the range), >= 1e-3
  double finite_difference_step = 5e-3;
  /// [-] solver tolerance (residual norm of the static targets) of a candidate's re-solve:
  /// inside the 1 % acceptance of a force target, but above the floor that a discretization
  /// other than the one the data came from leaves (about 0.5 %), so that a re-solve ends in a
  /// few Broyden steps instead of running into its iteration limit
  double preprocess_tolerance = 8e-3;
  /// [-] a candidate whose static targets are met within this by the nearest earlier solution's
  /// static values keeps them (PreprocessOptions::warm_tolerance)
  double preprocess_warm_tolerance = 1e-2;
  /// [-] 0 (default): a candidate whose preprocessing misses its tolerance is rejected. > 0: it
  /// is accepted, with the least-squares internal data the solve ended at, when every fitted
  /// target is within this relative error (a static floor the fit's discretization cannot get
  /// below, e.g. 100 segments against data made at 150); counted in FitSummary::floor_accepted
  double preprocess_floor = 0.0;
  /// plan key preprocess_start: false = "warm" (from the stage's start point), true = "cold":
  /// every candidate preprocessed from the ring estimates of its own basic data, as
  /// preprocessing of a data file does. The static unknowns are ill-conditioned (several
  /// internal sets meet the static targets within tolerance, with different cleat responses),
  /// so a warm-started candidate can end on another of them than the same basic data
  /// preprocessed on its own (docs/ftire-fit.md "Accuracy")
  bool preprocess_cold = false;
  std::vector<FitChannel> channels = {{Load::kFx, 1.0}, {Load::kFz, 1.0}};
  FitWindow window;
  std::vector<FitTestSettings> tests;
  std::vector<FitStage> stages;
  unsigned long seed = 1;  ///< of the multi-start points
};

/// Whether a fit takes a candidate's preprocessing: converged, or (floor > 0) missed with its
/// internal data present and every fitted target evaluated and within `floor` relative error
/// (FitPlan::preprocess_floor).
bool accepted_at_floor(const PreprocessSummary& s, double floor);

/// Loads a fit plan (schema docs/ftire-fit.md) against the basic data it will change: every key
/// must name an item of `base` (InputError naming the plan, line and key, with the keys that
/// exist nearby), bounds must contain the start value, log scaling needs a positive lower bound.
FitPlan load_fit_plan(const std::string& path, const TireData& base);

struct FitOptions {
  int threads = 2;  ///< >= 1: tests and finite-difference columns in parallel
  /// set from another thread (a signal handler): the fit stops at the next evaluation and
  /// reports the best result so far, marked incomplete
  const std::atomic<bool>* stop = nullptr;
  /// progress lines (one per evaluation batch); empty: silent
  std::function<void(const std::string&)> progress;
};

struct FitParameterResult {
  std::string key;
  std::string unit;      ///< SI unit of the value ("-" for a factor)
  bool scale = false;
  double initial = 0.0;  ///< SI or factor
  double fitted = 0.0;
  double std_dev = 0.0;  ///< [same unit] from the covariance at the end (NaN if singular)
  bool at_bound = false;
  std::string stage;
};

struct FitChannelResult {
  Load quantity = Load::kFz;
  Axes axes = Axes::kW;
  std::string source;
  double rms = 0.0;         ///< [N or N m] of e over the window (after the nuisance terms)
  double normalized = 0.0;  ///< [-] rms / sigma
  double rms_initial = 0.0;
  double offset = 0.0;      ///< [N or N m] measured - simulated, a (at the window's first time)
  double drift = 0.0;       ///< [N/s or N m/s] b
  int samples = 0;
  // the channel over the window for the CSV: times, measured, simulated (with a + b t added)
  std::vector<double> time_s, measured, simulated;
};

struct FitTestResult {
  std::string file;
  std::vector<FitChannelResult> channels;
};

struct FitStageSummary {
  std::string name;
  FitOptimizer optimizer = FitOptimizer::kCeresLevenbergMarquardt;
  std::string termination;  ///< in words
  double cost_initial = 0.0, cost_final = 0.0;
  int evaluations = 0;
  std::vector<double> start_costs;  ///< final cost of every start
  std::vector<std::vector<double>> start_solutions;  ///< SI values of every start's end
};

/// The multi-start flags of one stage (part of FitSummary::flags): starts that found no
/// evaluable point; starts ending more than 5 % above the best cost (local minima); starts
/// within 5 % of the best cost whose items lie more than 1 % apart (a flat or rough valley).
std::vector<std::string> multi_start_flags(const FitStageSummary& stage_summary, const FitStage& stage);

struct FitSummary {
  bool complete = false;  ///< false: stopped (Ctrl-C) or evaluation limit; best so far reported
  bool ok = false;        ///< a finite cost was reached
  std::string message;
  double cost_initial = 0.0, cost_final = 0.0;
  int evaluations = 0;  ///< objective evaluations (candidates simulated)
  int rejected = 0;     ///< candidates that failed (preprocessing, divergence, NaN)
  std::vector<std::string> rejections;  ///< what failed, the first few
  int cache_hits = 0;   ///< preprocessing results reused by hash
  /// candidates whose preprocessing missed its tolerance but stayed within preprocess_floor
  int floor_accepted = 0;
  double wall_time_s = 0.0;
  double preprocess_time_s = 0.0;  ///< [s] summed over evaluations (thread time)
  double simulation_time_s = 0.0;  ///< [s] summed over evaluations (thread time)
  std::vector<FitParameterResult> parameters;  ///< every free item, plan order
  Eigen::MatrixXd correlation;                 ///< of the parameters at the end
  std::vector<FitTestResult> tests;
  std::vector<FitStageSummary> stages;
  std::vector<std::string> flags;  ///< non-identifiable, at bound, multi-start spread, ...
  TireData fitted;                 ///< the basic data with the fitted values
  std::string Report() const;      ///< the text report
  Json ToJson() const;             ///< the JSON of docs/ftire-fit.md
};

/// Runs the plan's stages against the measurements, starting from `base` (its basic data; its
/// internal data, if any, warm-starts the first preprocessing). Throws InputError for a
/// measurement that lacks a channel the plan compares; evaluations that fail are rejected and
/// counted (summary.rejected); `ok` is false when no candidate could be evaluated.
FitSummary run_fit(const TireDataFile& base, const FitPlan& plan,
                   const std::vector<CleatMeasurement>& measurements, const FitOptions& options);

}  // namespace ftire
