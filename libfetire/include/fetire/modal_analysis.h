#pragma once
// FETire/modal (DESIGN.md section 5): modes of the inflated, unloaded tire on a fixed rim.
// The tangent at the inflated state carries the stress stiffness (geometric terms of every
// element) and the pressure stiffness -p_g d2V/dx2, plus the gas term (kappa p_abs / V) dV dV^T
// (adiabatic, kappa = 1.4, by default) applied by Sherman–Morrison. Lowest modes by wave
// numbers where the mesh is cyclically symmetric (fetire/cyclic_modal.h: exact, one sector per
// wave number), else by shift-invert Lanczos on the whole model; each mode is classified and
// named; modal damping by the modal strain
// energy method  zeta_r = (1/2) phi^T (sum_e eta_e K_e) phi / phi^T K_T phi.
//
// Classification of a mode shape u (shell nodes, cylindrical components radial u_r,
// tangential u_t, lateral u_y at each node's angle theta_i):
//  * in-plane / out-of-plane from the mirror symmetry about the centre plane (node (i, j)
//    against (i, n_mer-1-j)): the in-plane part is symmetric in u_r, u_t and antisymmetric in
//    u_y; the out-of-plane part the opposite. The mass-weighted energy fraction of the larger
//    part decides, and is reported.
//  * the circumferential wave number n from the discrete Fourier power of u around the
//    circumference (each row j, each component), summed mass-weighted; the dominant n and its
//    energy fraction are reported.
//  * names: in-plane n = 0 with mostly tangential motion: in_plane_rotation; in-plane n = 1:
//    in_plane_translation; out-of-plane n = 0: out_of_plane_translation; out-of-plane n = 1:
//    out_of_plane_rotation; n >= 2: in_plane_bending_n / out_of_plane_bending_n. Only the lowest
//    mode of each name carries it (higher ones are higher cross-section orders: no name).
//  * degenerate pairs (n >= 1: sine and cosine shapes at one frequency) are listed once with
//    multiplicity 2.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

#include "fetire/cavity.h"
#include "fetire/cyclic_modal.h"
#include "fetire/fe_model.h"
#include "fetire/inflation.h"
#include "fetire/modal_solver.h"

namespace fetire {

/// How the eigenproblem is solved.
enum class ModalMethod {
  kAuto,     ///< kCyclic when the model is a rotated copy of one sector (cyclic_sectors), else kLanczos
  kLanczos,  ///< shift-invert Lanczos on the full problem (sparse Cholesky of K - sigma M)
  kCyclic    ///< one Hermitian problem per wave number (fetire/cyclic_modal.h); fails if not cyclic
};

struct ModalAnalysisOptions {
  ModalMethod method = ModalMethod::kAuto;
  int modes = 30;                                ///< eigenpairs computed (pairs count twice)
  GasProcess gas_process = GasProcess::kAdiabatic;  ///< gas stiffness: kappa 1.4 (or 1)
  /// relative frequency difference below which two modes of the same class form a pair [-]
  double pair_tolerance = 0.02;
  ModalOptions lanczos;  ///< its `modes` is overwritten by `modes`
  std::string Validate() const;
};

/// Shape class of one eigenvector.
struct ModeClass {
  bool in_plane = true;
  double plane_fraction = 0.0;   ///< energy share of the dominant symmetry part [-], in [0.5, 1]
  int wave_number = 0;           ///< dominant circumferential wave number n
  double wave_fraction = 0.0;    ///< energy share of that n [-]
  double tangential_fraction = 0.0;  ///< energy share of tangential motion [-]
  double radial_fraction = 0.0;      ///< ... radial
  double lateral_fraction = 0.0;     ///< ... lateral
};

struct TireMode {
  int index = 0;                ///< 1-based, in ascending frequency, pairs counted once
  double frequency_hz = 0.0;    ///< [Hz]
  double damping_ratio = 0.0;   ///< modal damping ratio [-]
  int multiplicity = 1;         ///< 2 for a degenerate pair
  ModeClass shape_class;
  std::string name;             ///< empty when the mode has none
  Eigen::VectorXd shape;        ///< mass-normalized, free DOFs [m/sqrt(kg)] (first of a pair)
};

struct ModalAnalysisResult {
  Termination termination = Termination::kFailure;
  std::string message;
  int dof = 0;
  double pressure_pa = 0.0;       ///< gauge [Pa]
  double kappa = 1.4;             ///< gas exponent used [-]
  std::vector<TireMode> modes;    ///< distinct modes, ascending
  double solve_time_s = 0.0;      ///< tangent, factorization and Lanczos (or the wave problems) [s]
  std::string method;             ///< "Lanczos" or "cyclic: N wave problems of s DOF" (what ran)
  bool converged() const { return termination == Termination::kConverged; }
};

/// Modes of the inflated tire `state` (from inflate()).
ModalAnalysisResult modal_analysis(const FeModel& model, const InflatedState& state, const ModalAnalysisOptions& options);

/// Classification of one free-DOF mode shape (see the file comment).
ModeClass classify_mode_shape(const FeModel& model, const Eigen::VectorXd& shape);

/// The name of a class ("" when it has none by itself; see the file comment).
std::string mode_class_name(const ModeClass& c);

}  // namespace fetire
