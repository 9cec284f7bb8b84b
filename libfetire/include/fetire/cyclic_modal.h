#pragma once
// Modes of a cyclically symmetric FETire model by wave numbers (DESIGN.md section 5, FETire/modal).
//
// The unloaded tire on a fixed rim with uniform circumferential spacing is invariant under the
// rotation by Delta = 2 pi / N about the spin axis: every sector k (the nodes of ring i = k and
// the tread nodes of its quads) is sector 0 turned by k Delta. In each node's cylindrical frame
// (radial, tangential, lateral at its angle theta; u_global = R(theta) u_local) the tangent K and
// the lumped mass M are then block circulant, K(k a, l b) = K_(l-k)(a, b) for local DOFs a, b of
// one sector (s of them). The Fourier ansatz u(k b) = phi(b) e^(i n k Delta) turns K u = w^2 M u
// into one Hermitian problem per wave number n = 0 .. N/2:
//     K_n phi = w^2 M_0 phi,   K_n(a, b) = sum_k K(0 a, k b) e^(i n k Delta),          (1)
// whose eigenvalues are exactly those of the full problem (n and N - n are complex conjugates:
// for 0 < n < N/2 each eigenvalue is a degenerate pair of the full problem, with the real shapes
// Re and Im of the expanded phi). The gas term c dV dV^T is cyclic with dV(k b) = dV_0(b) and
// enters only n = 0, as N c dV_0 dV_0^T. Each K_n is s x s (141 on the default 72 x 25 mesh)
// and, with the sector's nodes in meridional order, a band of half width w = 32 (the default
// design on any mesh): a complex band Cholesky of H_n = M_0^-1/2 K_n M_0^-1/2 - sigma,
// O(s w^2), and shift-invert Lanczos for its lowest eigenpairs, O(N s w^2) in all: linear in
// the DOF under refinement in both directions,
// against the whole model's sparse Cholesky (DOF^1.4-1.8 over 6k-20k DOF; docs/PERFORMANCE.md).
//
// A model qualifies when its sectors are the rotated copies of sector 0 (positions to 1e-9 of
// the radius, masses to 1e-12) and the tangent's sector-1 rows equal sector 0's (to 1e-9 of its
// largest entry): a graded circumferential mesh does not, and is solved by Lanczos instead.
#include <Eigen/Core>

#include <optional>
#include <string>

#include "fetire/fe_model.h"
#include "fetire/modal_solver.h"
#include "fetire/sparse_solver.h"

namespace fetire {

/// The sector structure of a model: for each free DOF its sector, its local index in the sector
/// (3 per node: radial, tangential, lateral) and its node's angle.
struct CyclicSectors {
  int sectors = 0;     ///< N, the circumferential node count
  int sector_dof = 0;  ///< s, the free DOFs of one sector
  std::vector<int> sector;    ///< per free DOF
  std::vector<int> local;     ///< per free DOF, in [0, s)
  std::vector<double> theta;  ///< per free DOF, its node's angle [rad]
};

/// The sector structure when the mesh is a rotated copy of one sector; nullopt (with `why`)
/// when it is not (graded spacing, unequal sectors).
std::optional<CyclicSectors> cyclic_sectors(const FeModel& model, std::string* why = nullptr);

/// The rotation-invariant (wave number 0) part of a cyclic linear problem: for b equal in every
/// sector in its node frames, K x = b has the invariant solution x = expand(K_0^-1 restrict(b)),
/// K_0 = sum_k K(0 a, k b) (+ N c dV_0 dV_0^T for a rank-one term), s x s. The inflation of a
/// cyclic model stays invariant, so its Newton steps are solved this way (SymmetricSolver).
class WaveZeroReduction {
 public:
  explicit WaveZeroReduction(CyclicSectors sectors);
  const CyclicSectors& sectors() const { return sectors_; }
  /// K_0 (dense, symmetric) from K's lower triangle (or both), with the rank-one term.
  Eigen::MatrixXd reduce(const SparseMatrix& K, const std::optional<RankOne>& rank_one) const;
  /// The sector average of b in the node frames (size s).
  Eigen::VectorXd restrict(const Eigen::VectorXd& b) const;
  /// Every sector x0 in its node frame, in the global frame (size of the model).
  Eigen::VectorXd expand(const Eigen::VectorXd& x0) const;

 private:
  CyclicSectors sectors_;
  std::vector<Eigen::Matrix3d> frames_;  // per free node (DOF / 3)
};

/// The lowest `modes` eigenpairs of K u = w^2 M u (+ the rank-one term) by the wave-number
/// reduction (1), in the same form as solve_modes(): ascending, shapes mass-normalized in the
/// global frame, a degenerate pair as two shapes (cosine and sine). K holds the lower triangle
/// (or both); kFailure with a message when K is not block circulant over `sectors` or a K_n is
/// not positive definite.
ModalSolution solve_cyclic_modes(const SparseMatrix& K, const Eigen::VectorXd& mass,
                                 const std::optional<RankOne>& rank_one, const CyclicSectors& sectors,
                                 int modes);

}  // namespace fetire
