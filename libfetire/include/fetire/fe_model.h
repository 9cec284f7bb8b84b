#pragma once
// The FETire finite-element model (DESIGN.md section 5): the shell mesh's element kernels, the
// tread nodes with their coupling elements, the cavity closed by the rim, the lumped masses and
// the DOF map. Built once from a design and its mesh, then constant (STYLE.md: model apart from
// state); the solvers take it by const reference together with a position vector.
//
// Nodes: the n_circ x n_mer shell nodes (mesh numbering i * n_mer + j) followed by the tread
// nodes (in mesh order). Positions x are node-major [x0, y0, z0, x1, ...] in the tire-fixed
// frame of fetire/mesh.h [m]. The bead rows sit on the rigid rim: their DOFs are prescribed
// (fixed at the reference for a rim at rest) and carry no unknowns; every other node has 3.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <vector>

#include "fetire/cavity.h"
#include "fetire/mesh.h"
#include "fetire/shell_elements.h"
#include "fetire/tire_design.h"
#include "fetire/tread_coupling.h"

namespace fetire {

using Triplets = std::vector<Eigen::Triplet<double>>;
/// Column-major sparse matrix with int indices (the same type as in fetire/sparse_solver.h).
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

/// The shell's membrane element (fetire/shell_elements.h, docs/fetire-model.md).
enum class MembraneElement {
  /// MembraneQuad: one assumed-strain quad per grid quad; no shear locking with stiff cords.
  kQuadAssumedStrain,
  /// membrane_quad_triangles: four half-weight constant-strain triangles per grid quad (both
  /// diagonals). Locks in in-plane shear when the cords are stiff and radial (torsion of the
  /// sidewall too stiff at the default mesh); kept for comparison.
  kTriangles,
};

struct FeModelOptions {
  /// membrane element of every grid quad
  MembraneElement membrane = MembraneElement::kQuadAssumedStrain;
  /// beta of the tread coupling's progressive compression [-] (tread_coupling.h); 1 is the
  /// small-strain neo-Hookean rubber column.
  double tread_progressive_compression = 1.0;
};

/// Internal (elastic) energy, forces and tangent of the whole model at one state.
struct InternalEvaluation {
  double energy_j = 0.0;          ///< stored elastic energy [J]
  Eigen::VectorXd force;          ///< dW/du per free DOF [N]
  Triplets tangent;               ///< d2W/du2 [N/m], lower triangle (row >= col), free DOFs
  bool valid = true;              ///< false: a degenerate element (inverted, collapsed)
};

class FeModel {
 public:
  FeModel(const TireDesign& design, const TireMesh& mesh, const FeModelOptions& options = {});

  int shell_node_count() const { return n_shell_; }
  int node_count() const { return static_cast<int>(reference_.size() / 3); }
  /// Unknowns: 3 per free node [-].
  int dof() const { return n_dof_; }
  /// First DOF of a node, or -1 for a node on the rim.
  int dof_of(int node) const { return dof_of_node_[static_cast<size_t>(node)]; }
  /// Reference positions of all nodes [m].
  const Eigen::VectorXd& reference_positions() const { return reference_; }
  /// Lumped mass per free DOF [kg].
  const Eigen::VectorXd& lumped_mass() const { return mass_dof_; }
  /// Total mass of the free nodes [kg] (the bead rows' share rides with the rim).
  double free_mass_kg() const { return free_mass_; }
  const CavityMesh& cavity() const { return cavity_; }
  const TireMesh& mesh() const { return mesh_; }

  /// Positions of all nodes for free-DOF displacements u [m] (rim nodes at the reference).
  Eigen::VectorXd positions(const Eigen::VectorXd& u) const;
  /// Free-DOF part of an all-node vector (a force or displacement).
  Eigen::VectorXd gather_free(const Eigen::VectorXd& all_nodes) const;
  /// All-node vector from free-DOF values (rim nodes zero).
  Eigen::VectorXd scatter_free(const Eigen::VectorXd& free) const;

  /// Elastic energy, internal force and (if want_tangent) tangent at positions x [m].
  void evaluate_internal(const Eigen::VectorXd& x, bool want_tangent, InternalEvaluation& out) const;
  /// dW/dx at positions x [m] for every node, rim nodes included [N], node-major over all nodes
  /// (the size of x). At equilibrium the rim-node entries are what the rim holds: the static
  /// analysis sums them (with the gas force on the rim) into the hub load.
  Eigen::VectorXd internal_force_all_nodes(const Eigen::VectorXd& x) const;
  /// The dissipative stiffness sum_e eta_e K_e (material parts, loss-weighted laminate
  /// matrices and the tread rubber loss factor) at x, lower triangle, free DOFs [N/m]: the
  /// numerator of the modal strain energy method (DESIGN.md section 5).
  void loss_stiffness(const Eigen::VectorXd& x, Triplets& out) const;

  /// Cavity volume V [m^3] at positions x, with (if given) dV/du per free DOF [m^2] and
  /// d2V/du2 on free DOFs, lower triangle [m].
  double cavity_volume(const Eigen::VectorXd& x, Eigen::VectorXd* gradient, Triplets* hessian) const;

  // -- fast assembly on a fixed pattern ---------------------------------------------------
  // The triplet outputs above build a new matrix at every call (a million triplets and a sort
  // for the default mesh). The functions below write into a matrix that holds
  // tangent_pattern(), with every element's lower-triangle blocks mapped to their places in
  // the value array once, at model build. They add the same numbers in the same order as
  // setFromTriplets() on the triplet outputs, so the matrices agree bit for bit.

  /// The sparsity pattern of every tangent of the model: lower triangle (row >= col) over the
  /// free DOFs, the union of all element couplings and the cavity faces (so that -p d2V/du2
  /// fits), diagonal included; compressed, values zero. Built with the model.
  const SparseMatrix& tangent_pattern() const { return pattern_; }
  /// True when K has exactly the tangent pattern (size and index arrays).
  bool has_tangent_pattern(const SparseMatrix& K) const;

  /// Tangent d2W/du2 at positions x [m] into K [N/m] (lower triangle, free DOFs): K gets the
  /// tangent pattern (its storage is reused when it has it already) and its values are
  /// overwritten. With `out`, also energy, internal force and validity as evaluate_internal
  /// computes them (out->tangent is left empty). Returns false for a degenerate element.
  bool assemble_tangent(const Eigen::VectorXd& x, SparseMatrix& K, InternalEvaluation* out = nullptr) const;
  /// Adds scale * d2V/du2 [scale x m] at positions x into K, which must hold the tangent
  /// pattern (e.g. scale = -p_g for the pressure stiffness). Returns the cavity volume V [m^3];
  /// with `gradient`, dV/du per free DOF [m^2] as cavity_volume() gives it.
  double add_cavity_hessian(const Eigen::VectorXd& x, double scale, SparseMatrix& K,
                            Eigen::VectorXd* gradient = nullptr) const;
  /// loss_stiffness() into K [N/m] on the tangent pattern (values overwritten).
  void loss_stiffness(const Eigen::VectorXd& x, SparseMatrix& K) const;

  /// Element counts, for reports.
  struct Counts {
    int membrane_triangles = 0, bending_crosses = 0, twist_quads = 0, tread_couplings = 0, cavity_quads = 0;
    int membrane_quads = 0;  ///< MembraneQuad elements (0 with MembraneElement::kTriangles)
  };
  Counts counts() const;

 private:
  template <int N>
  void scatter(const std::array<int, N>& nodes, const Eigen::Matrix<double, 3 * N, 1>& g,
               const Eigen::Matrix<double, 3 * N, 3 * N>* h, Eigen::VectorXd& force, Triplets* t) const;
  template <int N>
  Eigen::Matrix<double, 3 * N, 1> gather(const std::array<int, N>& nodes, const Eigen::VectorXd& x) const;
  // the fixed pattern: built once; slots_of() writes, for node pair (a, b) of an element and
  // column q of the 3x3 block, the value index of its first lower-triangle entry (-1: none)
  void build_tangent_pattern();
  template <int N>
  void slots_of(const std::array<int, N>& nodes, std::vector<int>& slots) const;
  template <int N>
  void add_at_slots(const int* slots, const std::array<int, N>& nodes, const Eigen::Matrix<double, 3 * N, 3 * N>& h,
                    double scale, double* values) const;
  void prepare_pattern(SparseMatrix& K) const;

  struct Membrane {
    MembraneTriangle element;
    std::array<int, 3> nodes;
    int region;
  };
  struct MembraneQ {
    MembraneQuad element;
    std::array<int, 4> nodes;  // kernel corner order (i, j), (i+1, j), (i, j+1), (i+1, j+1)
    int region;
  };
  struct Cross {
    BendingCross element;
    std::array<int, 5> nodes;
    Eigen::Matrix3d loss;  // loss-weighted bending matrix [N m] (bending_across_row on a region end)
  };
  struct Twist {
    TwistQuad element;
    std::array<int, 4> nodes;
    int region;
  };
  struct Tread {
    TreadCoupling element;
    std::array<int, 5> nodes;  // x00, x10, x11, x01, tread node
  };

  TireMesh mesh_;
  int n_shell_ = 0;
  int n_dof_ = 0;
  Eigen::VectorXd reference_;
  std::vector<int> dof_of_node_;
  Eigen::VectorXd mass_dof_;
  double free_mass_ = 0.0;
  std::vector<Membrane> membranes_;
  std::vector<MembraneQ> membrane_quads_;  // either these or membranes_ (FeModelOptions::membrane)
  std::vector<Cross> crosses_;
  std::vector<Twist> twists_;
  std::vector<Tread> treads_;
  std::vector<Eigen::Matrix3d> a_loss_, d_loss_;  // per region
  double tread_loss_factor_ = 0.0;
  CavityMesh cavity_;
  SparseMatrix pattern_;
  // slots per element, 3 N^2 each, in the order of membranes_, crosses_, twists_, treads_ and
  // the cavity faces (quads, then triangles)
  std::vector<int> membrane_slots_, cross_slots_, twist_slots_, tread_slots_, cavity_quad_slots_,
      cavity_triangle_slots_;
  std::vector<int> membrane_quad_slots_;  // 3 * 4^2 per element, in the order of membrane_quads_
};

}  // namespace fetire
