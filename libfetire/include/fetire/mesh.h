#pragma once
// The FETire structured mesh (DESIGN.md section 5, "Shell structure"): the carcass reference
// line, mirrored to a full bead-to-bead meridian, revolved about the spin axis and sampled on
// an n_circ x n_mer grid of shell nodes.
//
// Frame (tire-fixed, C-axis orientation at rest): origin at the wheel centre, y along the spin
// axis (to the left), z up, x forward. A node at circumferential angle theta, radius r and
// axial position y sits at
//     x = -r sin(theta),  y = y,  z = -r cos(theta),
// so theta = 0 is the bottom (contact) point and theta grows in the sense of forward rolling
// (a positive rotation about +y; the bottom point moves backwards relative to the centre).
//
// Meridian: sigma in [0, 2 L] (L = half-line length) from the bead at y < 0 (j = 0, the
// mirrored half) over the zenith (sigma = L, y = 0) to the bead at y > 0 (j = n_mer - 1). The
// half-line arc length of meridian position sigma is s = sigma for sigma <= L, 2 L - sigma
// beyond. Node rows lie on every region end and on the tread edge, uniform in sigma between
// them, with more rows where the section curves (meridional_rows()), so every region has at
// least one row of quads of its own.
//
// Indexing: node (i, j) -> i * n_mer + j with i the circumferential and j the meridional index;
// i wraps (i = n_circ is i = 0). Quad (i, j), j < n_mer - 1, has the nodes (i, j), (i + 1, j),
// (i + 1, j + 1), (i, j + 1) and index i * (n_mer - 1) + j. Its local axes: e1 the unit
// circumferential tangent (material axis 1, the direction of growing theta), e2 the unit
// meridional tangent (growing j) made orthogonal to e1, normal = e1 x e2, which points out of
// the cavity (the handedness laminate.h assumes for its cord angles).
//
// Regions: a quad takes the laminate of the region in which its meridional midpoint lies (for
// stiffness). With a row on every region end (the default whenever n_mer allows, see
// meridional_rows()) that region is the quad's whole span and the rule is exact; only the
// coarse-mesh fallback (uniform rows) blurs region ends. Masses use the exact overlap of the
// quad's meridional span with each region either way (see build_mesh()).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "fetire/tire_design.h"

namespace fetire {

/// One shell quad.
struct MeshQuad {
  std::array<int, 4> nodes{};  ///< (i, j), (i+1, j), (i+1, j+1), (i, j+1)
  int i = 0, j = 0;            ///< grid position
  int region = 0;              ///< region of the meridional midpoint (its laminate)
  double area_m2 = 0.0;        ///< area of the bilinear quad through its nodes [m^2]
  Eigen::Vector3d e1 = Eigen::Vector3d::Zero();      ///< circumferential unit tangent [-]
  Eigen::Vector3d e2 = Eigen::Vector3d::Zero();      ///< meridional unit tangent, _|_ e1 [-]
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< outward unit normal e1 x e2 [-]
  bool tread = false;          ///< carries tread nodes
  double tread_depth_m = 0.0;  ///< local tread depth at its midpoint [m] (0 if not tread)
  double shell_mass_kg = 0.0;  ///< laminate mass (+ tread rubber of a partly covered quad) [kg]
  double tread_mass_kg = 0.0;  ///< tread rubber carried by its tread nodes [kg]
};

/// A tread node of the mesh: a mass on the tread surface above a point of its shell quad
/// (DESIGN.md section 5 "Tread"). Its coupling element to the four shell nodes is
/// fetire/tread_coupling.h; the mesh gives only where it sits and what it weighs.
struct MeshTreadNode {
  int quad = 0;                 ///< quad index
  double xi = 0.0, eta = 0.0;   ///< bilinear coordinates in the quad, in (-1, 1): xi along e1
  /// distance from the shell reference surface along the quad normal [m]:
  /// outer laminate thickness + local tread depth
  double offset_m = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< reference position [m]
  double mass_kg = 0.0;
};

/// Counts and masses per design region (quads by midpoint; nodes by their own s; masses by
/// overlap).
struct RegionSummary {
  std::string name;
  int nodes = 0;  ///< shell nodes whose half-line arc length lies in the region
  int quads = 0;  ///< quads whose midpoint lies in the region
  double shell_area_m2 = 0.0;  ///< area overlapping the region [m^2]
  double mass_kg = 0.0;        ///< laminate + tread mass overlapping the region [kg]
};

/// The surface that closes the cavity: the cylinder r = radius_m between the bead rows
/// y = -half_width_m and +half_width_m (the rim face; DESIGN.md section 5 "Pressure").
struct RimClosure {
  double radius_m = 0.0;      ///< radius of the bead rows [m]
  double half_width_m = 0.0;  ///< |y| of the bead rows [m]
  RimSpec rim;                ///< the design's rim
};

/// The mesh of a design: geometry, topology, regions, masses. Immutable once built.
struct TireMesh {
  int n_circ = 0;
  int n_mer = 0;
  std::vector<double> theta_rad;   ///< node angles, size n_circ, increasing, in [c, c + 2 pi)
  std::vector<double> sigma_m;     ///< meridional arc length of node row j [m], size n_mer
  std::vector<double> profile_r_m; ///< r of row j [m]
  std::vector<double> profile_y_m; ///< y of row j [m]
  std::vector<Eigen::Vector3d> x;  ///< reference positions [m], node (i, j) at i * n_mer + j
  std::vector<int> segment_region; ///< region of meridional segment j (j, j+1), size n_mer - 1
  std::vector<MeshQuad> quads;     ///< quad (i, j) at i * (n_mer - 1) + j
  std::vector<MeshTreadNode> tread_nodes;
  std::vector<double> node_mass_kg;  ///< lumped shell mass per node [kg]
  std::vector<RegionSummary> regions;
  RimClosure rim;
  double half_length_m = 0.0;  ///< L: half-line arc length [m]
  double total_mass_kg = 0.0;  ///< shell + tread [kg]

  /// Node index of grid position (i, j), i taken modulo n_circ.
  int node(int i, int j) const {
    const int ii = ((i % n_circ) + n_circ) % n_circ;
    return ii * n_mer + j;
  }
  /// Quad index of grid position (i, j), i modulo n_circ.
  int quad(int i, int j) const {
    const int ii = ((i % n_circ) + n_circ) % n_circ;
    return ii * (n_mer - 1) + j;
  }
  /// True for the bead rows j = 0 and j = n_mer - 1, attached to the rigid rim.
  bool is_rim_node(int node_index) const {
    const int j = node_index % n_mer;
    return j == 0 || j == n_mer - 1;
  }
  int node_count() const { return n_circ * n_mer; }
  int free_shell_node_count() const { return n_circ * (n_mer - 2); }
  /// Degrees of freedom: 3 (free shell nodes + tread nodes).
  int dof() const { return 3 * (free_shell_node_count() + static_cast<int>(tread_nodes.size())); }
  /// Sum of the quad areas [m^2].
  double shell_area_m2() const;
};

/// Angles theta_i, i = 0 .. n - 1, of the circumferential nodes: uniform 2 pi i / n from
/// grading centre c (0 without grading), or graded as documented at CircumferentialGrading
/// (node 0 at the centre, theta_i = theta(c + 2 pi i / n)). Spacings sum to exactly 2 pi.
std::vector<double> circumferential_angles(int n_circ, const std::optional<CircumferentialGrading>& g);

/// Arc lengths s in (0, L) of the half-line [m], increasing, where the meridional node rows
/// must lie: every region end but the last (which is the centre plane) and, with
/// `with_tread_edge`, the tread edge (|y| = tread width / 2 on the crown side), unless that lies
/// within 1 mm of a region end.
std::vector<double> meridional_breakpoints(const TireDesign& design, bool with_tread_edge = true);

/// Meridional positions sigma_j, j = 0 .. n_mer - 1, of the node rows [m], in [0, 2 L],
/// mirror-symmetric (sigma_(n_mer-1-j) = 2 L - sigma_j) with exactly n_mer rows.
///
/// The full meridian is cut at the breakpoints b_1 < ... < b_m of meridional_breakpoints() and
/// their mirrors 2 L - b_k into 2 m + 1 intervals; each gets n_k >= 1 equal segments, the two
/// intervals at the rims n_0 >= 2, mirror intervals equal counts, sum n_k = n_mer - 1 (the
/// central interval across the zenith takes the parity of n_mer - 1). The counts are chosen
/// greedily to minimize the largest measure per segment, an interval's measure being its length
/// plus 0.1 L times the angle its tangent turns through: rows go to the curved side wall before
/// the flat crown (and the same rows to a scaled section). Then every segment lies in one region and on one
/// side of the tread edge, so the quad midpoint rule of the region and tread assignment is
/// exact. Why two at the rim: the bead row is held in position only, so one segment there
/// turns about it as a link with no bending cross of its region inside, which on the default
/// design put the out-of-plane modes 2 % above their converged values at 25 rows. When the
/// counts would leave a segment longer than 2.5 x the uniform spacing 2 L / (n_mer - 1), the
/// counts by length alone are tried; when those do too (or the minimum counts do not fit), the
/// rim intervals fall back to one segment, then the tread edge is
/// dropped (with two, then one at the rim); failing all (n_mer below about 2 x regions + 3 on
/// the shipped designs), rows are uniform in sigma.
std::vector<double> meridional_rows(const TireDesign& design, int n_mer);

/// Builds the mesh of `design` with `settings` (design.mesh by default).
///
/// Masses (lumped): a quad's laminate mass is sum_k (mass per area of region k) x (quad area) x
/// (share of the quad's meridional span in region k), a quarter to each of its nodes. Tread
/// rubber: rho_tread x net-to-gross x depth(|y_mid|) x area x (share of the span inside the
/// tread zone); a quad is a tread quad when its midpoint lies in the tread zone (|y| <= tread
/// width / 2, on the crown side of the maximum-width point) and then its tread rubber goes
/// equally to its tread nodes; the tread rubber of a partly covered quad outside the zone goes
/// to its shell nodes. Areas are those of the reference surface: the radial offset of outer
/// layers (a few % at the crown) is neglected.
TireMesh build_mesh(const TireDesign& design, const MeshSettings& settings);
TireMesh build_mesh(const TireDesign& design);

/// Exact area of the revolved full meridian, 2 pi int_0^{2L} r dsigma [m^2] (Pappus), by
/// Gauss quadrature on the spline: the reference for the mesh's area convergence.
double surface_of_revolution_area(const CrossSection& cs);

}  // namespace fetire
