#pragma once
// FTire preprocessing (DESIGN.md section 6, docs/ftire-preprocessing.md): from the basic data of
// a tire data file derive the belt's internal data so that the discrete model's own analyses
// reproduce a square set of targets exactly (to solver tolerance), per inflation pressure:
//
//   target (basic data)                                  internal unknown it fixes
//   modal in_plane_rotation frequency                    k_t   tangential stiffness
//   modal in_plane_translation frequency                 K_r = k_r + k_f  radial (small amplitude)
//   modal out_of_plane_translation frequency             k_y   lateral stiffness
//   modal out_of_plane_rotation frequency                c_b   torsion-to-rim stiffness
//   modal out_of_plane_bending_2 frequency (if given)    EI_o  out-of-plane bending stiffness
//   static flat F_z at the smallest deflection           u_f   slip displacement F_f / k_f
//   static flat F_z at the largest deflection            s_f   friction share k_f / K_r
//   static cleat_transversal F_z (one deflection)        EI    in-plane bending stiffness
//   static cleat_longitudinal F_z (one deflection)       c_k   section-bending stiffness to rim
//   static camber_flat F_z (one deflection)              GJ    torsion coupling
//   the four modal damping ratios                        c_t, c_r, c_y, d_b (linear solve)
//
// The frequencies come from the Fourier reduction of the linearized belt (belt_wave_modes), the
// forces from ftire_static_load_case walking the measured deflections, with the model built
// exactly as load_ftire_model builds it. The nine (ten) unknowns solve the square nonlinear
// system r_i = achieved_i / target_i - 1 = 0 (log / logit scaled unknowns; Newton with Broyden
// updates of a forward-difference Jacobian evaluated in parallel, Ceres' dogleg where it stalls); the dampers then follow
// from the linear system of the projected modal damping ratios. With two pressures every value
// is solved at both and the pressure law c(p) = c_ref (1 + k_p (p / p_ref - 1)) goes through
// both exactly. What is missing takes a documented default and is listed as assumed; every
// other data item is validation, computed and reported beside the targets, never fitted.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "ftire/json.h"
#include "ftire/tire_data.h"

namespace ftire {

/// Written to preprocessed.preprocessing_version; a cached result with another version is
/// stale.
inline constexpr const char* kPreprocessingVersion = "1";

struct PreprocessOptions {
  /// [-] the solver stops when every fitted target's relative residual is below this (well
  /// inside the acceptance tolerances 0.5 % frequencies, 1 % forces, 2 % damping ratios)
  double tolerance = 5e-4;
  int max_iterations = 40;  ///< Newton (and then dogleg) iterations per pressure, >= 1
  /// >= 1: parallel Jacobian columns; with a warm start also the pressures at once (each is
  /// then independent of the other; the results are the same as one after the other)
  int threads = 2;
  /// compute the validation figures (every other data item); a fit's inner loop skips them
  bool validate = true;
  /// fit the Maxwell elements (share of the radial spring and relaxation time) to the slowest and
  /// the fastest rolling curve of the reference pressure, one point each (free-rolling runs at a
  /// fixed axle height: seconds per evaluation, so off by default; then the Maxwell values are
  /// assumed and rolling is validation)
  bool fit_rolling = false;
  /// internal data of a nearby parameter set to start from (the belt_* values are read by
  /// name); empty: the closed-form ring estimates
  std::vector<InternalValue> warm_start;
  /// with warm_start: the Jacobians of that solve (PreprocessSummary::jacobians), so that a
  /// nearby set needs no fresh finite-difference Jacobian (a fit's next evaluation)
  std::vector<Eigen::MatrixXd> warm_jacobians;
  /// [-] with warm_start: a start whose residual norm (relative errors of the static targets) is
  /// below this is kept without a solve (0: `tolerance`). A fit sets it a few times `tolerance`
  /// so that nearby candidates keep the static values instead of re-solving through the
  /// static paths' numerical noise (about 1e-3 relative) every time
  double warm_tolerance = 0.0;
  /// [m] largest step of the static loading paths between measured deflections
  double max_static_step = 0.005;
  /// Evaluate every fitted target again with the model as the written file loads it (the round
  /// trip of the internal data and the pressure law through both pressures; one more static
  /// evaluation per pressure). Off, the fitted targets are reported from the solver's own
  /// evaluation at each solution and the damping ratios from the damper solve, noted as such
  /// (needs validate = false and fit_rolling = false). A fit's inner loop turns it off: the round
  /// trip is the same code for every candidate, and the tests check that both reports agree.
  bool reassess = true;
  std::string Validate() const;
};

/// One target or validation figure.
struct PreprocessTarget {
  std::string key;   ///< basic-data key path, e.g. "static[0].flat.fz[5]"
  std::string unit;  ///< "Hz", "-", "N", "N/m", "N m/rad", "m"
  double target = 0.0;
  double achieved = 0.0;
  double relative_error = 0.0;  ///< achieved / target - 1
  bool fitted = false;          ///< in the square target set (else validation)
  double tolerance = 0.0;       ///< [-] acceptance of a fitted target; 0 for validation
  std::string note;             ///< e.g. the deflection, or why a figure was not computed
};

enum class PreprocessTermination { kConverged, kNoConvergence };
const char* to_string(PreprocessTermination t);

struct PreprocessSummary {
  PreprocessTermination termination = PreprocessTermination::kNoConvergence;
  std::string message;  ///< what failed where (empty when converged)
  std::vector<PreprocessTarget> targets;  ///< fitted first, then validation
  std::vector<InternalValue> internal;    ///< the derived internal data (belt_* names, SI)
  /// What was assumed rather than derived: "belt_width_m = 0.94 tread_width (no data)", ...
  std::vector<std::string> assumed;
  int evaluations = 0;  ///< model evaluations (each: modes and static paths at one pressure)
  /// per fitted pressure that needed a solve: the last Jacobian estimate d r / d z of the static
  /// targets over the solver-scale unknowns (for PreprocessOptions::warm_jacobians)
  std::vector<Eigen::MatrixXd> jacobians;
  int iterations = 0;   ///< solver iterations, all pressures
  double time_s = 0.0;  ///< [s] wall time
  /// true: the internal data came from the file (check_preprocessed), no solve was run
  bool cached = false;
  bool ok() const { return termination == PreprocessTermination::kConverged; }
  /// The worst fitted target's |relative error| divided by its tolerance (<= 1: all met).
  double worst_target_ratio() const;
  std::string BriefReport() const;
  /// Every target and validation figure, the internal data and the assumptions.
  std::string FullReport() const;
};

/// Preprocesses `file.basic` (its preprocessed part is ignored except through
/// options.warm_start). Throws InputError (file `label`, key paths of the items in conflict)
/// for basic data no positive internal data can reproduce, e.g. an in_plane_rotation
/// frequency at or above sqrt(2) times in_plane_translation, missing required data, or damping
/// ratios that need a negative damper. A solve that does not meet the tolerance returns
/// kNoConvergence with the residual of every target in `targets`.
PreprocessSummary preprocess_tire_data(const TireDataFile& file, const std::string& label,
                                       const PreprocessOptions& options);

/// The same report for the internal data `file` already has (hand-set, or cached from an
/// earlier preprocessing): every target evaluated with the model as it loads, no solve;
/// `cached` is set. kNoConvergence when a fitted target misses its tolerance.
PreprocessSummary check_preprocessed(const TireDataFile& file, const std::string& label,
                                     const PreprocessOptions& options);

/// What model_basic_data computes.
struct ModelDataRequest {
  std::vector<double> pressures;    ///< [Pa] gauge, one modal and one static set each
  std::vector<double> deflections;  ///< [m] strictly increasing: every static curve's points
  Cleat cleat;                      ///< of the cleat cases (default 20 x 20 mm, rect)
  double camber = 6.0 * 3.14159265358979323846 / 180.0;  ///< [rad] of camber_flat
  double max_static_step = 0.005;   ///< [m] as PreprocessOptions::max_static_step
  std::vector<double> rolling_speeds;       ///< [m/s] rolling curves (free rolling), none by default
  std::vector<double> rolling_deflections;  ///< [m] their points (empty: `deflections`)
  ModelDataRequest() { cleat.width = cleat.height = 0.02; }
};

/// The other direction of the round trip: the basic data the model of `file` (which must have
/// internal data) produces with the analyses preprocessing uses: per pressure the four fitted
/// modes (frequency, projected damping ratio) and the flat, cleat_transversal,
/// cleat_longitudinal and camber_flat curves at the requested deflections. The rest of the
/// basic data is copied from `file`. Throws NumericalError when an analysis fails.
TireData model_basic_data(const TireDataFile& file, const std::string& label,
                          const ModelDataRequest& request);

/// summary.targets as a JSON array: {key, unit, target, achieved, relative_error, fitted,
/// tolerance (fitted only), note (when there is one)}; shared by ftire-sim info and the
/// FETire -> FTire comparison of fetire-calc run.
Json targets_json(const PreprocessSummary& summary);

/// What preprocess_file did.
struct PreprocessFileResult {
  TireDataFile file;  ///< as it is afterwards (with current internal data, unless hand-set)
  /// set when a solve ran (the internal data was missing or stale, or `force`)
  std::optional<PreprocessSummary> summary;
  bool wrote = false;  ///< the appended document was written back to the file
  /// the file's internal data is hand-parameterized and stale: used as it is, not replaced
  bool stale_hand_data = false;
};

/// Loads the tire data file at `path` and makes its internal data current: when it is missing,
/// or its basic-data hash or preprocessing version differ from the basic data and
/// kPreprocessingVersion (or `force`), preprocesses and writes the internal data back as the
/// file's second document (atomically; the first document stays byte for byte). Hand-set
/// internal data is replaced only with `force`. A solve that does not meet its targets throws
/// NumericalError listing every target's residual and leaves the file untouched.
PreprocessFileResult preprocess_file(const std::string& path, const PreprocessOptions& options,
                                     bool force = false);

/// The second document for `file`: its basic_sha256, kPreprocessingVersion and
/// summary.internal.
PreprocessedData preprocessed_data_for(const TireDataFile& file, const PreprocessSummary& summary);

}  // namespace ftire
