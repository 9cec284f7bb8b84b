// The assembled FETire model (fetire/fe_model.h), its cavity and inflation (fetire/inflation.h):
// invariants (reference state, rigid motion), finite-difference checks of the assembled force
// and tangent (with the pressure terms), the tread columns whatever the tread nodes per quad, the
// fixed-pattern assembly against the triplet assembly, the cavity volume against an independent computation,
// an inflated long thin cylinder against membrane theory, the ideal gas in the assembled model,
// inflation of the shipped designs, and the shell kernels assembled on flat grids against beam
// and plate theory (a simply supported strip, a simply supported square plate, an annulus in
// torsion).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <map>
#include <numbers>
#include <optional>
#include <ostream>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "fetire/cavity.h"
#include "fetire/fe_model.h"
#include "fetire/inflation.h"
#include "fetire/mesh.h"
#include "fetire/modal_solver.h"
#include "fetire/shell_elements.h"
#include "fetire/tire_design.h"

namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;
using Eigen::VectorXd;
using fetire::FeModel;
using fetire::InflatedState;
using fetire::InflationOptions;
using fetire::InternalEvaluation;
using fetire::MeshSettings;
using fetire::TireDesign;
using fetire::TireMesh;
using fetire::Triplets;

constexpr double kPi = std::numbers::pi;
const std::string kRoot = FTIRE_SOURCE_DIR;
const std::string kFeData = kRoot + "/tests/data/fe";

const TireDesign& shipped_design(const std::string& name) {
  static std::map<std::string, TireDesign> cache;
  auto it = cache.find(name);
  if (it == cache.end())
    it = cache.emplace(name, fetire::load_tire_design(kRoot + "/designs/" + name + "/design.yaml")).first;
  return it->second;
}
const TireDesign& design_205() { return shipped_design("205_55R16"); }

MeshSettings mesh_settings(const TireDesign& d, int n_circ, int n_mer) {
  MeshSettings s = d.mesh;
  s.n_circ = n_circ;
  s.n_mer = n_mer;
  return s;
}

// the coarse model of the derivative checks: 16 x 9 shell nodes, the design's 4 tread nodes per
// tread quad (112 free shell nodes, 128 tread nodes, 720 DOF)
const FeModel& coarse_205() {
  static const TireMesh mesh = fetire::build_mesh(design_205(), mesh_settings(design_205(), 16, 9));
  static const FeModel model(design_205(), mesh);
  return model;
}

// the full symmetric matrix from lower-triangle triplets (duplicates summed)
MatrixXd full_from_lower(const Triplets& t, int n) {
  MatrixXd k = MatrixXd::Zero(n, n);
  for (const auto& e : t) {
    EXPECT_GE(e.row(), e.col()) << "a triplet above the diagonal";
    k(e.row(), e.col()) += e.value();
  }
  MatrixXd full = k + k.transpose();
  full.diagonal() = k.diagonal();
  return full;
}
MatrixXd full_from_lower(const fetire::SparseMatrix& m) {
  const MatrixXd lower = MatrixXd(m).triangularView<Eigen::Lower>();
  MatrixXd full = lower + lower.transpose();
  full.diagonal() = lower.diagonal();
  return full;
}

double energy(const FeModel& m, const VectorXd& x) {
  InternalEvaluation ev;
  m.evaluate_internal(x, false, ev);
  return ev.energy_j;
}
VectorXd force(const FeModel& m, const VectorXd& x) {
  InternalEvaluation ev;
  m.evaluate_internal(x, false, ev);
  return ev.force;
}

VectorXd random_vector(int n, double half_width, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> d(-half_width, half_width);
  VectorXd v(n);
  for (int k = 0; k < n; ++k) v[k] = d(gen);
  return v;
}

Matrix3d random_rotation(unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> nd;
  Eigen::Quaterniond q(nd(gen), nd(gen), nd(gen), nd(gen));
  return q.normalized().toRotationMatrix();
}

VectorXd moved(const VectorXd& x, const Matrix3d& r, const Vector3d& t) {
  VectorXd y(x.size());
  for (Eigen::Index k = 0; k < x.size() / 3; ++k) y.segment<3>(3 * k) = r * x.segment<3>(3 * k) + t;
  return y;
}

InflatedState inflated(const FeModel& model, double pressure_pa) {
  InflationOptions o;
  o.pressure_pa = pressure_pa;
  InflatedState s;
  const auto summary = fetire::inflate(model, o, s);
  EXPECT_TRUE(summary.converged()) << summary.BriefReport();
  return s;
}

// radius of shell node k about the spin axis (y) [m]
double node_radius(const VectorXd& x, int k) { return std::hypot(x[3 * k], x[3 * k + 2]); }

}  // namespace

// ------------------------------------------------------------------------------------------
// invariants

// At the reference every element is at its reference geometry: strains, curvature changes and
// tread deflections are round-off (~1e-16 of the positions). Scales: the same model at a random
// 0.1 mm perturbation stores W1 ~ 1 J with forces |f1| ~ 10-100 N. Round-off energy is
// ~ A eps^2 area ~ 1e-25 J (ratio 1e-25), round-off force ~ A eps L ~ 1e-11 N (ratio 1e-12); the
// bounds 1e-18 and 1e-10 leave decades of margin and still catch any stored reference strain
// (one element strained 1e-9 would give ratios of 1e-18 and 1e-9 / 1e-4).
TEST(FeModel, ReferenceStateStoresNoEnergyAndNoForce) {
  const FeModel& m = coarse_205();
  ASSERT_GT(m.counts().tread_couplings, 0);  // the tread is part of the check
  InternalEvaluation ref, pert;
  m.evaluate_internal(m.reference_positions(), true, ref);
  m.evaluate_internal(m.positions(random_vector(m.dof(), 1e-4, 1u)), false, pert);
  ASSERT_TRUE(ref.valid);
  ASSERT_GT(pert.energy_j, 0.0);
  EXPECT_LE(std::abs(ref.energy_j), 1e-18 * pert.energy_j) << "W_ref = " << ref.energy_j << " J";
  EXPECT_LE(ref.force.lpNorm<Eigen::Infinity>(), 1e-10 * pert.force.lpNorm<Eigen::Infinity>());
  // and the tangent there is positive definite: the unloaded tire on its rim is stable
  const Eigen::LLT<MatrixXd> llt(full_from_lower(ref.tangent, m.dof()));
  EXPECT_EQ(llt.info(), Eigen::Success);
}

// The model's energy and its cavity volume are functions of the positions of *all* nodes (rim
// rows included); a rigid motion of all of them changes neither, and the free nodes' forces
// turn with the rotation. (With the rim fixed a rotation about the spin axis is not an
// admissible displacement u, so the invariance is checked on positions.) Checked at a deformed
// state (random 0.3 mm on the free DOFs) for a random rotation and one about the spin axis by
// an angle that is no multiple of the node spacing. Round-off: positions ~0.3 m, so rotated
// coordinates carry ~1e-16 m errors; relative energy changes ~1e-16 L / u ~ 1e-12, force
// changes ~1e-10 of |f|. Bounds 1e-9 and 1e-7.
TEST(FeModel, RigidMotionOfAllNodesChangesNeitherEnergyNorVolume) {
  const FeModel& m = coarse_205();
  const VectorXd x = m.positions(random_vector(m.dof(), 3e-4, 2u));
  InternalEvaluation e0;
  m.evaluate_internal(x, false, e0);
  const double v0 = m.cavity_volume(x, nullptr, nullptr);
  const Matrix3d spin = Eigen::AngleAxisd(0.3, Vector3d::UnitY()).toRotationMatrix();
  for (const Matrix3d& r : {random_rotation(3u), spin}) {
    const Vector3d t(0.7, -0.2, 1.1);
    InternalEvaluation e1;
    m.evaluate_internal(moved(x, r, t), false, e1);
    EXPECT_NEAR(e1.energy_j, e0.energy_j, 1e-9 * e0.energy_j);
    for (int k = 0; k < m.node_count(); ++k) {
      const int d = m.dof_of(k);
      if (d < 0) continue;
      const Vector3d expected = r * e0.force.segment<3>(d);
      EXPECT_LE((e1.force.segment<3>(d) - expected).norm(), 1e-7 * e0.force.lpNorm<Eigen::Infinity>()) << "node " << k;
    }
    EXPECT_NEAR(m.cavity_volume(moved(x, r, t), nullptr, nullptr), v0, 1e-12 * v0);
  }
}

// ------------------------------------------------------------------------------------------
// finite-difference checks of the assembled model

namespace {

struct FdState {
  std::string name;
  bool inflate_first;  // start from the inflated state (prestress, pressure terms active)
};
void PrintTo(const FdState& s, std::ostream* os) { *os << s.name; }

// the free-DOF displacement of a state: the reference or the inflated state, plus a random
// perturbation so that no force vanishes by symmetry
VectorXd fd_state(const FdState& s) {
  const FeModel& m = coarse_205();
  VectorXd u = VectorXd::Zero(m.dof());
  if (s.inflate_first) u = inflated(m, design_205().operating.pressure_pa).u;
  return u + random_vector(m.dof(), s.inflate_first ? 1e-4 : 5e-4, 4u);
}

class AssembledDerivatives : public ::testing::TestWithParam<FdState> {};

}  // namespace

// f = dW/du by central differences of the energy, every DOF. With h = 1e-7 m: truncation
// h^2 W''' / 6 ~ 1e-14 * (K / L ~ 1e9 N/m^2) ~ 1e-5 N at most, round-off eps |W| / h ~ 1e-16 *
// 1e2 J / 1e-7 m ~ 1e-7 N, against forces of ~1e2 N: the bound 1e-6 |f|_inf.
TEST_P(AssembledDerivatives, InternalForceIsTheEnergyGradient) {
  const FeModel& m = coarse_205();
  const VectorXd u = fd_state(GetParam());
  const VectorXd f = force(m, m.positions(u));
  const double h = 1e-7;
  double worst = 0.0;
  for (int k = 0; k < m.dof(); ++k) {
    VectorXd up = u, um = u;
    up[k] += h;
    um[k] -= h;
    const double fd = (energy(m, m.positions(up)) - energy(m, m.positions(um))) / (2 * h);
    worst = std::max(worst, std::abs(fd - f[k]));
  }
  EXPECT_LE(worst, 1e-6 * f.lpNorm<Eigen::Infinity>()) << "|f|_inf = " << f.lpNorm<Eigen::Infinity>() << " N";
}

// K = df/du (the lower triangle completed by symmetry) by central differences of the force,
// every column. h = 1e-7 m: truncation h^2 f''' / 6 ~ 1e-14 * 1e11 N/m^3 ~ 1e-3 N/m, round-off
// eps |f| / h ~ 1e-7 N/m, against entries up to ~1e7 N/m: the bound 1e-8 |K|_max.
TEST_P(AssembledDerivatives, TangentIsTheForceJacobian) {
  const FeModel& m = coarse_205();
  const VectorXd u = fd_state(GetParam());
  InternalEvaluation ev;
  m.evaluate_internal(m.positions(u), true, ev);
  const MatrixXd k = full_from_lower(ev.tangent, m.dof());
  const double h = 1e-7;
  MatrixXd fd(m.dof(), m.dof());
  for (int c = 0; c < m.dof(); ++c) {
    VectorXd up = u, um = u;
    up[c] += h;
    um[c] -= h;
    fd.col(c) = (force(m, m.positions(up)) - force(m, m.positions(um))) / (2 * h);
  }
  EXPECT_LE((fd - k).cwiseAbs().maxCoeff(), 1e-8 * k.cwiseAbs().maxCoeff());
}

// The pressure-controlled residual r = f_int - p dV/du is the gradient of W - p V, and its
// tangent (K_int - p d2V/du2, lower triangle) the Jacobian of r; under pressure control there
// is no rank-one gas term. Same steps and bounds as above (V is a cubic in u, so the pressure
// part adds no truncation error of its own beyond h^2 p V''' ~ 1e-14 * 2.5e5 Pa * 1 m).
TEST_P(AssembledDerivatives, PressureControlledResidualAndTangent) {
  const FeModel& m = coarse_205();
  const double p = design_205().operating.pressure_pa;
  const VectorXd u = fd_state(GetParam());
  fetire::PressureControlledSystem system(m, p);
  VectorXd r;
  fetire::SparseMatrix kt;
  std::optional<fetire::RankOne> rank_one = fetire::RankOne{};
  ASSERT_TRUE(system.evaluate(u, r, &kt, &rank_one));
  EXPECT_FALSE(rank_one.has_value());
  auto potential = [&](const VectorXd& v) {
    const VectorXd x = m.positions(v);
    return energy(m, x) - p * m.cavity_volume(x, nullptr, nullptr);
  };
  auto residual = [&](const VectorXd& v) {
    VectorXd out;
    EXPECT_TRUE(system.evaluate(v, out, nullptr, nullptr));
    return out;
  };
  const MatrixXd k = full_from_lower(kt);
  const double h = 1e-7;
  double worst_r = 0.0;
  MatrixXd fd(m.dof(), m.dof());
  for (int c = 0; c < m.dof(); ++c) {
    VectorXd up = u, um = u;
    up[c] += h;
    um[c] -= h;
    worst_r = std::max(worst_r, std::abs((potential(up) - potential(um)) / (2 * h) - r[c]));
    fd.col(c) = (residual(up) - residual(um)) / (2 * h);
  }
  VectorXd dv;
  m.cavity_volume(m.positions(u), &dv, nullptr);
  const double r_scale = std::max(r.lpNorm<Eigen::Infinity>(), p * dv.lpNorm<Eigen::Infinity>());
  EXPECT_LE(worst_r, 1e-6 * r_scale);
  EXPECT_LE((fd - k).cwiseAbs().maxCoeff(), 1e-8 * k.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(States, AssembledDerivatives,
                         ::testing::Values(FdState{"PerturbedReference", false},
                                           FdState{"PerturbedInflated", true}),
                         [](const ::testing::TestParamInfo<FdState>& info) { return info.param.name; });

// ------------------------------------------------------------------------------------------
// cavity

namespace {

// Volume of the faceted solid of revolution of the meshed meridian polygon (r_j, y_j), closed by
// the rim band r = r_0: every cut y = const is a polygon inscribed in the circle r(y) at the
// node angles theta_i, of area c r^2 with c = (1/2) sum_i sin(theta_{i+1} - theta_i), and the
// part over one meridian segment is a frustum of a pyramid over such polygons (the grid quads
// are planar isosceles trapezoids), V_seg = c (y_b - y_a) (r_a^2 + r_a r_b + r_b^2) / 3, signed
// by dy so that the sum over the closed polygon is the enclosed volume. A different
// decomposition from the code's (tetrahedra from the origin, eq. (1) of cavity.h).
// c / pi = (n / 2 pi) sin(2 pi / n) is the chord effect against the smooth revolution.
double faceted_revolution_volume(const TireMesh& mesh, double* chord_factor) {
  const int nc = mesh.n_circ, nm = mesh.n_mer;
  double c = 0.0;
  for (int i = 0; i < nc; ++i) {
    double dth = mesh.theta_rad[static_cast<size_t>((i + 1) % nc)] - mesh.theta_rad[static_cast<size_t>(i)];
    if (dth <= 0) dth += 2 * kPi;
    c += 0.5 * std::sin(dth);
  }
  *chord_factor = c / kPi;
  double v = 0.0;
  for (int j = 0; j < nm; ++j) {
    const int jb = (j + 1) % nm;  // j = nm - 1 closes over the rim band back to row 0
    const double ra = mesh.profile_r_m[static_cast<size_t>(j)], rb = mesh.profile_r_m[static_cast<size_t>(jb)];
    const double ya = mesh.profile_y_m[static_cast<size_t>(j)], yb = mesh.profile_y_m[static_cast<size_t>(jb)];
    v += c * (yb - ya) * (ra * ra + ra * rb + rb * rb) / 3.0;
  }
  return v;
}

// Volume enclosed by the cavity quads as bilinear patches, by the divergence theorem with x / 3
// integrated by 2 x 2 Gauss points: x . (x_xi x x_eta) is of degree 2 in each of xi, eta, so the
// rule is exact. Independent of the code's both-diagonal triangle split.
double bilinear_patch_volume(const fetire::CavityMesh& cav, const VectorXd& x) {
  const double g[2] = {0.5 - 0.5 / std::sqrt(3.0), 0.5 + 0.5 / std::sqrt(3.0)};
  double v = 0.0;
  for (const auto& q : cav.quads) {
    std::array<Vector3d, 4> p;
    for (int a = 0; a < 4; ++a) p[static_cast<size_t>(a)] = x.segment<3>(3 * q[static_cast<size_t>(a)]);
    for (double xi : g)
      for (double eta : g) {
        const Vector3d pos = (1 - xi) * (1 - eta) * p[0] + xi * (1 - eta) * p[1] + xi * eta * p[2] + (1 - xi) * eta * p[3];
        const Vector3d d_xi = (1 - eta) * (p[1] - p[0]) + eta * (p[2] - p[3]);
        const Vector3d d_eta = (1 - xi) * (p[3] - p[0]) + xi * (p[2] - p[1]);
        v += 0.25 * pos.dot(d_xi.cross(d_eta)) / 3.0;
      }
  }
  for (const auto& t : cav.triangles) {
    const Vector3d a = x.segment<3>(3 * t[0]), b = x.segment<3>(3 * t[1]), c = x.segment<3>(3 * t[2]);
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v + cav.volume_offset_m3;
}

}  // namespace

// The default design on its default mesh and on a graded one: the code's volume equals the
// frustum sum of the faceted revolution to round-off (1e-13 relative: sums of ~5000 terms of
// ~1e-5 m^3 with cancellation between the shell and the rim band, each exact to 1e-16). The
// chord effect c / pi is reported: the faceted volume is below the smooth revolution of the
// same polygon by 1 - c / pi = 1.3e-3 at 72 nodes.
TEST(Cavity, ReferenceVolumeEqualsTheFacetedRevolutionOfTheMeridianPolygon) {
  const TireDesign& d = design_205();
  MeshSettings graded = d.mesh;
  graded.grading = fetire::CircumferentialGrading{3.0, 0.0, 30.0 * kPi / 180.0};
  for (const MeshSettings& s : {d.mesh, graded}) {
    const TireMesh mesh = fetire::build_mesh(d, s);
    const FeModel m(d, mesh);
    double chord = 0.0;
    const double expected = faceted_revolution_volume(mesh, &chord);
    const double v = m.cavity_volume(m.reference_positions(), nullptr, nullptr);
    EXPECT_NEAR(v, expected, 1e-13 * expected) << (s.grading ? "graded" : "uniform");
    if (!s.grading) {
      EXPECT_NEAR(1.0 - chord, std::pow(2 * kPi / 72, 2) / 6, 1e-6);
    }
    // a plausible passenger-car cavity (the 205/55 R16 holds about 26 l with the rim well
    // excluded): 20-35 l
    EXPECT_GT(v, 0.020);
    EXPECT_LT(v, 0.035);
  }
}

// At a deformed state (random 2 mm on every free node: the quads are no longer planar) the
// volume equals the flux of x / 3 through the bilinear patches (exact Gauss rule): what
// cavity.h claims for the both-diagonal split. Round-off 1e-13 relative as above.
TEST(Cavity, DeformedVolumeEqualsTheBilinearPatchFlux) {
  const FeModel& m = coarse_205();
  const VectorXd x = m.positions(random_vector(m.dof(), 2e-3, 5u));
  const double v = m.cavity_volume(x, nullptr, nullptr);
  EXPECT_NEAR(v, bilinear_patch_volume(m.cavity(), x), 1e-13 * v);
  EXPECT_NE(v, m.cavity_volume(m.reference_positions(), nullptr, nullptr));
}

// V is affine in every single coordinate and dV/dx_a affine in every other one (eqs. (1)-(3) of
// cavity.h), so central differences are exact up to round-off: eps V / h ~ 1e-16 * 0.03 m^3 /
// 1e-4 m = 3e-14 m^2 against gradient entries ~1e-3 m^2 (bound 1e-9 of the largest), and
// eps |dV| / h ~ 1e-15 m against Hessian entries ~1e-2 m (bound 1e-9 of the largest).
TEST(Cavity, GradientAndHessianMatchFiniteDifferences) {
  const FeModel& m = coarse_205();
  const VectorXd u = random_vector(m.dof(), 1e-3, 6u);
  VectorXd g;
  Triplets h;
  m.cavity_volume(m.positions(u), &g, &h);
  const MatrixXd hess = full_from_lower(h, m.dof());
  const double step = 1e-4;
  VectorXd fd_g(m.dof());
  MatrixXd fd_h(m.dof(), m.dof());
  for (int c = 0; c < m.dof(); ++c) {
    VectorXd up = u, um = u;
    up[c] += step;
    um[c] -= step;
    VectorXd gp, gm;
    fd_g[c] = (m.cavity_volume(m.positions(up), &gp, nullptr) - m.cavity_volume(m.positions(um), &gm, nullptr)) / (2 * step);
    fd_h.col(c) = (gp - gm) / (2 * step);
  }
  EXPECT_LE((fd_g - g).lpNorm<Eigen::Infinity>(), 1e-9 * g.lpNorm<Eigen::Infinity>());
  EXPECT_LE((fd_h - hess).cwiseAbs().maxCoeff(), 1e-9 * hess.cwiseAbs().maxCoeff());
  // tread nodes do not bound the cavity: their rows and columns are zero
  const int first_tread_dof = m.dof_of(m.shell_node_count());
  ASSERT_GT(first_tread_dof, 0);
  EXPECT_EQ(g.tail(m.dof() - first_tread_dof).lpNorm<Eigen::Infinity>(), 0.0);
}

// ------------------------------------------------------------------------------------------
// tread coupling in the assembly

// Moving every tread node out along its quad normal by s (shell at the reference) stretches each
// rubber column by s with no tangential part and no progressive term (s > 0 is tension), so
//     W = sum_tread quads  (1/2) (E g A_q / t_q) s^2
// (tread_coupling.h: k_n = E g A_t / t, the tributary areas A_t of a quad's nodes summing to its
// area A_q), whatever the number of tread nodes per quad. Exact up to round-off (1e-12).
TEST(FeModel, TreadColumnStiffnessIsIndependentOfTreadNodesPerQuad) {
  const TireDesign& d = design_205();
  const double s = 1e-4;
  for (int per_quad : {1, 4, 9}) {
    MeshSettings settings = mesh_settings(d, 24, 9);
    settings.tread_nodes_per_quad = per_quad;
    const TireMesh mesh = fetire::build_mesh(d, settings);
    const FeModel m(d, mesh);
    ASSERT_EQ(static_cast<int>(mesh.tread_nodes.size()) % per_quad, 0);
    double expected = 0.0;
    for (const auto& q : mesh.quads)
      if (q.tread)
        expected += 0.5 * d.tread.rubber_modulus_pa * d.tread.net_to_gross * q.area_m2 / q.tread_depth_m * s * s;
    ASSERT_GT(expected, 0.0);
    VectorXd x = m.reference_positions();
    for (size_t t = 0; t < mesh.tread_nodes.size(); ++t) {
      const auto& q = mesh.quads[static_cast<size_t>(mesh.tread_nodes[t].quad)];
      x.segment<3>(3 * (m.shell_node_count() + static_cast<int>(t))) += s * q.normal;
    }
    EXPECT_NEAR(energy(m, x), expected, 1e-12 * expected)
        << per_quad << " tread node(s) per quad (the design's mesh has " << d.mesh.tread_nodes_per_quad << ")";
  }
}

// ------------------------------------------------------------------------------------------
// fast assembly on the fixed pattern

namespace {

// largest |a - b| over all entries of two sparse matrices (any patterns), and the count of
// entries that differ at all
double max_difference(const fetire::SparseMatrix& a, const fetire::SparseMatrix& b, int* differing) {
  const fetire::SparseMatrix diff = a - b;
  double worst = 0.0;
  *differing = 0;
  for (int c = 0; c < diff.outerSize(); ++c)
    for (fetire::SparseMatrix::InnerIterator it(diff, c); it; ++it) {
      worst = std::max(worst, std::abs(it.value()));
      if (it.value() != 0.0) ++*differing;
    }
  return worst;
}

double max_abs(const fetire::SparseMatrix& a) {
  double m = 0.0;
  for (int k = 0; k < a.nonZeros(); ++k) m = std::max(m, std::abs(a.valuePtr()[k]));
  return m;
}

fetire::SparseMatrix from_triplets(const Triplets& t, int n) {
  fetire::SparseMatrix k(n, n);
  k.setFromTriplets(t.begin(), t.end());
  return k;
}

}  // namespace

// fe_model.h promises that the fixed-pattern assembly (assemble_tangent, add_cavity_hessian,
// loss_stiffness into a matrix) adds the same products in the same order as setFromTriplets()
// sums the triplet outputs (evaluate_internal, cavity_volume, loss_stiffness into triplets): the
// matrices, the internal force and the energy agree bit for bit. Checked at an inflated and
// randomly perturbed state of the coarse model (every element with prestress and a non-zero
// tangent part; tread columns in tension and compression), the pressure stiffness added onto
// the tangent in place, and a second assembly into the same matrix (its storage reused, values
// overwritten). The bound is exact equality; a difference would mean a reordered sum (then
// 1e-14 relative would be the bound, a few ulps of the largest entry).
TEST(FeModel, FixedPatternAssemblyEqualsTheTripletAssembly) {
  const FeModel& m = coarse_205();
  const double p = design_205().operating.pressure_pa;
  const VectorXd x = m.positions(inflated(m, p).u + random_vector(m.dof(), 1e-4, 7u));
  InternalEvaluation ev, ev_fast;
  m.evaluate_internal(x, true, ev);
  fetire::SparseMatrix k_fast;
  ASSERT_TRUE(m.assemble_tangent(x, k_fast, &ev_fast));
  EXPECT_TRUE(m.has_tangent_pattern(k_fast));
  EXPECT_TRUE(ev_fast.tangent.empty());
  EXPECT_EQ(ev_fast.energy_j, ev.energy_j);
  EXPECT_EQ((ev_fast.force - ev.force).lpNorm<Eigen::Infinity>(), 0.0);
  int differing = 0;
  const fetire::SparseMatrix k_trip = from_triplets(ev.tangent, m.dof());
  double diff = max_difference(k_fast, k_trip, &differing);
  std::printf("tangent: max |K_fast - K_triplets| = %.3e (of %.3e), %d entries differ\n", diff, max_abs(k_trip),
              differing);
  EXPECT_EQ(diff, 0.0);

  // the pressure stiffness -p d2V/du2 added in place: the triplets appended after the tangent's
  // are summed after them, as add_cavity_hessian adds after assemble_tangent
  VectorXd g_fast, g;
  Triplets hv;
  const double v_fast = m.add_cavity_hessian(x, -p, k_fast, &g_fast);
  const double v = m.cavity_volume(x, &g, &hv);
  EXPECT_EQ(v_fast, v);
  EXPECT_EQ((g_fast - g).lpNorm<Eigen::Infinity>(), 0.0);
  Triplets with_pressure = ev.tangent;
  for (const auto& t : hv) with_pressure.emplace_back(t.row(), t.col(), -p * t.value());
  diff = max_difference(k_fast, from_triplets(with_pressure, m.dof()), &differing);
  std::printf("tangent - p d2V/du2: max difference %.3e, %d entries differ\n", diff, differing);
  EXPECT_EQ(diff, 0.0);
  // the cavity Hessian alone (scale 1 onto a zero matrix of the pattern)
  fetire::SparseMatrix h_fast = m.tangent_pattern();
  m.add_cavity_hessian(x, 1.0, h_fast);
  EXPECT_EQ(max_difference(h_fast, from_triplets(hv, m.dof()), &differing), 0.0);

  // loss stiffness
  Triplets lt;
  m.loss_stiffness(x, lt);
  fetire::SparseMatrix l_fast;
  m.loss_stiffness(x, l_fast);
  EXPECT_TRUE(m.has_tangent_pattern(l_fast));
  const fetire::SparseMatrix l_trip = from_triplets(lt, m.dof());
  ASSERT_GT(max_abs(l_trip), 0.0);
  diff = max_difference(l_fast, l_trip, &differing);
  std::printf("loss stiffness: max difference %.3e (of %.3e), %d entries differ\n", diff, max_abs(l_trip), differing);
  EXPECT_EQ(diff, 0.0);

  // reassembly into a matrix that has the pattern: same storage, values overwritten
  const double* storage = k_fast.valuePtr();
  ASSERT_TRUE(m.assemble_tangent(x, k_fast));
  EXPECT_EQ(k_fast.valuePtr(), storage);
  EXPECT_EQ(max_difference(k_fast, k_trip, &differing), 0.0);
}

// ------------------------------------------------------------------------------------------
// inflated long thin cylinder

// tests/data/fe/cylinder: a tube of radius R = 0.2 m, length 0.5 m between the beads (fixed
// rows: radial, axial and tangential displacement zero, rotation free), wall h = 2 mm of an
// isotropic rubber-like layer E = 200 MPa, nu = 0.5 (A22 = E h / (1 - nu^2), A12 = nu A22),
// inflated to p = 2 kPa. Far from the ends (the end disturbance decays as exp(-beta x) with
// beta = (3 (1 - nu^2))^(1/4) / sqrt(R h) = 61 /m, exp(-beta L / 2) = 2e-7 at mid-length):
//  * hoop equilibrium of the faceted tube, exact in the nonlinear (Green-Lagrange, 2nd
//    Piola-Kirchhoff) membrane:
//        S_theta = A12 E_x + A22 E_theta = (p cos(pi / n) - kappa_x N_x) R lambda_x.
//    cos(pi / n) is the polygon's chord effect (a node gets the pressure of one chord, 2 r
//    sin(pi / n), at the angle pi / n, and the two hoop forces T pull it in by 2 T sin(pi / n)),
//    lambda_x the axial stretch (the hoop force per reference length lambda_theta S_theta /
//    lambda_x balances the load on r = lambda_theta R), and kappa_x N_x the part of the pressure
//    that the axial tension N_x = lambda_x S_x / lambda_theta carries over the meridional
//    curvature kappa_x = 1 / 312 m of the (barely) barrel-shaped line: N_x ~ nu p R = 200 N/m,
//    so kappa_x N_x = 3.2e-4 p, which is not negligible (kappa_x measured on the inflated
//    nodes by the second difference of r(y)). What is left out is the line's slope (zero at
//    mid-length) and the end disturbance (2e-7). Without the curvature term the residual is
//    -3.2e-4 p R; with it -8e-6 p R remains (2.5 % of the term: the node-based strain measures
//    against the triangles' own, at second order in small quantities, not analysed further).
//    Asserted to 3e-5 p R, a tenth of the curvature term, so that dropping it fails.
//  * the beads hold the tube's length and N_x is the same in every cross-section (no axial
//    load between the ends): N_x = A11 mean(E_x) + A12 mean(E_theta), so at mid-length
//        E_x,mid = mean(E_x) - (A12 / A11) d E_theta,mid,  d = 1 - mean(E_theta) / E_theta,mid
//    (the end deficit of the hoop strain). mean(E_x) is not zero although the length is held:
//    the Green strain carries (w')^2 / 2 of the end zones, where the line turns by
//    w' ~ beta w = 9e-3, which gives a mean of 2e-6, a ninth of E_x,mid; it is measured (mean
//    Green strain of the meridional segments). With that, hoop equilibrium gives the hoop strain
//    at mid-length as the plane-strain value p R / A22 (not the free-end p R / (E h), nor the
//    closed-end p R (1 - nu / 2) / (E h)) times
//        [cos(pi / n) (1 - kappa_x N_x / p) lambda_x - A12 mean(E_x) / (p R)] / (1 - d A12^2 / (A11 A22)).
//    The means are trapezoidal over the rings (the elements see exactly that for the hoop
//    strain: half of a quad's triangles take the hoop stretch of each ring, their e1 edge lies
//    on it). These hold up to the discrete strain distribution in the end zones: asserted to 3 %
//    of E_x,mid and 2e-4 in the ratio.
//  * d itself is shell theory: the radial displacement w(x) of a long tube with hinged ends
//    (w = 0, no moment) falls short of its far value by exp(-beta x) cos(beta x), mean
//    deficit 1 / (beta L) = 0.033 over both ends; clamped ends (no rotation) give 2 / (beta L).
//    The discrete ends are between the two (the bead row carries no bending cross, but the
//    first cross, one 12.5 mm row in, already spans 0.77 / beta, so the layer is resolved only
//    roughly; the axial tension also stiffens it a little), and that bracket is what is
//    asserted (measured d = 0.053 against 0.033 and 0.065).
TEST(InflatedCylinder, HoopAndAxialStrainAtMidLengthMatchMembraneTheory) {
  const TireDesign d = fetire::load_tire_design(kFeData + "/cylinder/design.yaml", kFeData + "/templates");
  const TireMesh mesh = fetire::build_mesh(d);
  const FeModel m(d, mesh);
  ASSERT_EQ(m.counts().tread_couplings, 0);
  const fetire::Laminate& lam = d.regions.at(0).laminate;
  const double e = d.variable("E_w"), h = d.variable("h_w"), nu = 0.5;
  // the laminate is the isotropic plate (a check of the fixture, not of the model)
  ASSERT_NEAR(lam.a(1, 1), e * h / (1 - nu * nu), 1e-9 * lam.a(1, 1));
  ASSERT_NEAR(lam.a(0, 1), nu * lam.a(1, 1), 1e-9 * lam.a(1, 1));
  const double a11 = lam.a(0, 0), a12 = lam.a(0, 1), a22 = lam.a(1, 1);
  const double p = d.operating.pressure_pa;
  const InflatedState s = inflated(m, p);
  const VectorXd x = m.positions(s.u);
  const VectorXd& x0 = m.reference_positions();

  const int nc = mesh.n_circ, nm = mesh.n_mer, jm = (nm - 1) / 2;
  // per ring: mean hoop Green strain, mean inflated radius and axial position
  std::vector<double> ring_e_theta(static_cast<size_t>(nm), 0.0), ring_r(static_cast<size_t>(nm), 0.0),
      ring_y(static_cast<size_t>(nm), 0.0);
  for (int j = 0; j < nm; ++j)
    for (int i = 0; i < nc; ++i) {
      const int k = mesh.node(i, j);
      const double lambda_t = node_radius(x, k) / node_radius(x0, k);
      ring_e_theta[static_cast<size_t>(j)] += 0.5 * (lambda_t * lambda_t - 1) / nc;
      ring_r[static_cast<size_t>(j)] += node_radius(x, k) / nc;
      ring_y[static_cast<size_t>(j)] += x[3 * k + 1] / nc;
    }
  double e_x = 0.0, r_ref = 0.0;
  for (int i = 0; i < nc; ++i) {
    const int k = mesh.node(i, jm), ks = mesh.node(i, jm - 1), kn = mesh.node(i, jm + 1);
    const double lambda_x = (x.segment<3>(3 * kn) - x.segment<3>(3 * ks)).norm() /
                            (x0.segment<3>(3 * kn) - x0.segment<3>(3 * ks)).norm();
    e_x += 0.5 * (lambda_x * lambda_x - 1) / nc;
    r_ref += node_radius(x0, k) / nc;
  }
  const double e_theta = ring_e_theta[static_cast<size_t>(jm)];
  // trapezoidal mean over the reference length (uniform rows)
  double mean_e_theta = 0.0;
  for (int j = 0; j + 1 < nm; ++j)
    mean_e_theta += 0.5 * (ring_e_theta[static_cast<size_t>(j)] + ring_e_theta[static_cast<size_t>(j + 1)]) / (nm - 1);
  const double deficit = 1 - mean_e_theta / e_theta;
  // mean axial Green strain of the meridional segments (length-weighted: uniform rows)
  double mean_e_x = 0.0;
  for (int j = 0; j + 1 < nm; ++j)
    for (int i = 0; i < nc; ++i) {
      const int k = mesh.node(i, j), kn = mesh.node(i, j + 1);
      const double l = (x.segment<3>(3 * kn) - x.segment<3>(3 * k)).norm() /
                       (x0.segment<3>(3 * kn) - x0.segment<3>(3 * k)).norm();
      mean_e_x += 0.5 * (l * l - 1) / (nc * (nm - 1));
    }
  const double lambda_x = std::sqrt(1 + 2 * e_x), lambda_t = std::sqrt(1 + 2 * e_theta);
  const double dy = 0.5 * (ring_y[static_cast<size_t>(jm + 1)] - ring_y[static_cast<size_t>(jm - 1)]);
  const double kappa_x = -(ring_r[static_cast<size_t>(jm + 1)] - 2 * ring_r[static_cast<size_t>(jm)] +
                           ring_r[static_cast<size_t>(jm - 1)]) / (dy * dy);
  const double n_x = lambda_x * (a11 * e_x + a12 * e_theta) / lambda_t;
  const double chord = std::cos(kPi / nc);
  const double beta = std::pow(3 * (1 - nu * nu), 0.25) / std::sqrt(r_ref * h);
  const double length = 2 * std::abs(mesh.profile_y_m.front());
  const double plane_strain = p * r_ref / a22;
  const double expected_ratio = (chord * (1 - kappa_x * n_x / p) * lambda_x - a12 * mean_e_x / (p * r_ref)) /
                                (1 - deficit * a12 * a12 / (a11 * a22));
  const double expected_e_x = mean_e_x - a12 / a11 * deficit * e_theta;
  std::printf("cylinder: E_theta %.6e = %.6f x plane strain (expected %.6f), E_x %.4e (expected %.4e), "
              "mean E_x %.3e, kappa_x %.4e /m (1 / 312.5 m = 3.2e-3), N_x %.2f N/m, end deficit d = %.4f "
              "(hinged 1 / (beta L) = %.4f, clamped %.4f)\n",
              e_theta, e_theta / plane_strain, expected_ratio, e_x, expected_e_x, mean_e_x, kappa_x, n_x, deficit,
              1 / (beta * length), 2 / (beta * length));
  std::printf("cylinder: hoop equilibrium residual %.3e of p R\n",
              (a12 * e_x + a22 * e_theta - (p * chord - kappa_x * n_x) * r_ref * lambda_x) / (p * r_ref));

  // hoop equilibrium, exact membrane statement (see above)
  EXPECT_NEAR(a12 * e_x + a22 * e_theta, (p * chord - kappa_x * n_x) * r_ref * lambda_x, 3e-5 * p * r_ref);
  EXPECT_GT(kappa_x, 0.9 / 312.5);
  EXPECT_LT(kappa_x, 1.1 / 312.5);
  // the fixed length and the uniform axial force: E_x at mid-length, and the hoop strain
  EXPECT_LT(e_x, 0.0);
  EXPECT_NEAR(e_x, expected_e_x, 0.03 * std::abs(expected_e_x));
  EXPECT_NEAR(e_theta / plane_strain, expected_ratio, 2e-4);
  // the end deficit between the hinged and the clamped shell-theory values
  EXPECT_GT(deficit, 1 / (beta * length));
  EXPECT_LT(deficit, 2 / (beta * length));
}

// ------------------------------------------------------------------------------------------
// the ideal gas in the assembled model

// After inflation the gas amount is fixed (GasModel from the inflated state). A prescribed
// displacement (every free shell node 1 mm outward, radially) changes the cavity volume; the
// pressure then follows p_abs V = const (isothermal) and p_abs V^1.4 = const (adiabatic), to
// round-off (1e-12). And the fixed-gas residual r(u) = f_int - p_g(V(u)) dV/du has the tangent
// the modal analysis assembles, K_int - p_g d2V/du2 + c dV dV^T with c = kappa p_abs / V (eq. (6)
// of cavity.h), checked by central differences along the displacement.
// The difference step: the residual holds element forces of ~1e3 N that cancel to ~1e2 N, so
// it carries a round-off of ~1e-12 N (measured: the error grows as 1.5e-9 N / h, 1.4e-2 N at
// h = 1e-7, i.e. 1e-10 m); and with the default progressive tread compression (beta = 1) the
// difference is only first-order accurate here: the inflated state leaves the tread columns
// unloaded, s = 0, exactly where W_c = -beta k_n s^3 / (3 t) switches on, so the force is C1
// with a kink in its derivative and the central difference errs by ~ k_n beta h |ds| / (4 t)
// (measured 1.2e-2 N at h = 1e-4, linear in h, with the gas term out or in). Both have nothing
// to do with the gas, so the check takes the linear tread (beta = 0, the force is smooth; the
// progressive term is checked away from s = 0 by the tread-coupling kernel tests and the
// perturbed-state checks above) and h = 1e-3 (1 um): truncation h^2 |du|^2 f''' / 6 and
// round-off 1e-12 N / (h |du|) are both ~1e-6 N (measured 1.1e-6 N) against |K du| = 4e3 N.
// Bound 1e-8 |K du| = 4e-5 N, while the gas term is 22 N: an error of 2e-6 of it would show.
TEST(FixedGas, IdealGasLawAndGasTangentInTheAssembledModel) {
  const TireDesign& d = design_205();
  const TireMesh mesh = fetire::build_mesh(d, mesh_settings(d, 24, 9));
  fetire::FeModelOptions linear_tread;
  linear_tread.tread_progressive_compression = 0.0;
  const FeModel m(d, mesh, linear_tread);
  const InflatedState s = inflated(m, d.operating.pressure_pa);
  const double t0 = s.gas.reference_temperature_k, p_atm = s.gas.atmospheric_pressure_pa;
  const double v0 = s.volume_m3, p0 = s.pressure_pa + p_atm;

  VectorXd du = VectorXd::Zero(m.dof());
  const VectorXd x_infl = m.positions(s.u);
  for (int k = 0; k < m.shell_node_count(); ++k) {
    const int dof = m.dof_of(k);
    if (dof < 0) continue;
    const Vector3d radial = Vector3d(x_infl[3 * k], 0.0, x_infl[3 * k + 2]).normalized();
    du.segment<3>(dof) = 1e-3 * radial;
  }
  const double v1 = m.cavity_volume(m.positions(s.u + du), nullptr, nullptr);
  ASSERT_GT(v1, v0);
  const double p_iso = s.gas.absolute_pressure_pa(v1, t0, fetire::GasProcess::kIsothermal);
  const double p_adi = s.gas.absolute_pressure_pa(v1, t0, fetire::GasProcess::kAdiabatic);
  EXPECT_NEAR(p_iso * v1, p0 * v0, 1e-12 * p0 * v0);
  EXPECT_NEAR(p_adi * std::pow(v1, 1.4), p0 * std::pow(v0, 1.4), 1e-12 * p0 * std::pow(v0, 1.4));
  EXPECT_LT(p_adi, p_iso);  // expansion cools an adiabatic gas

  for (fetire::GasProcess process : {fetire::GasProcess::kIsothermal, fetire::GasProcess::kAdiabatic}) {
    auto residual = [&](const VectorXd& u) {
      const VectorXd x = m.positions(u);
      VectorXd g;
      const double v = m.cavity_volume(x, &g, nullptr);
      return VectorXd(force(m, x) - s.gas.gauge_pressure_pa(v, t0, process) * g);
    };
    const VectorXd x = m.positions(s.u);
    InternalEvaluation ev;
    m.evaluate_internal(x, true, ev);
    VectorXd g;
    Triplets hv;
    const double v = m.cavity_volume(x, &g, &hv);
    const double pg = s.gas.gauge_pressure_pa(v, t0, process);
    EXPECT_NEAR(pg, s.pressure_pa, 1e-9 * s.pressure_pa);  // the gas was fixed at this state
    for (const auto& t : hv) ev.tangent.emplace_back(t.row(), t.col(), -pg * t.value());
    const double c = s.gas.stiffness_coefficient_pa_m3(v, t0, process);
    const VectorXd k_du = full_from_lower(ev.tangent, m.dof()) * du + c * g * g.dot(du);
    const double step = 1e-3;
    const VectorXd fd = (residual(s.u + step * du) - residual(s.u - step * du)) / (2 * step);
    EXPECT_LE((fd - k_du).lpNorm<Eigen::Infinity>(), 1e-8 * k_du.lpNorm<Eigen::Infinity>());
    // the gas term is a visible part of it (a check that the check can see it)
    EXPECT_GT((c * g * g.dot(du)).lpNorm<Eigen::Infinity>(), 1e-3 * k_du.lpNorm<Eigen::Infinity>());
  }
}

// ------------------------------------------------------------------------------------------
// inflation of the shipped designs

namespace {

struct CrownGrowth {
  double mean_m = 0.0;  // mean radial displacement of the zenith row [m]
  double spread_m = 0.0;  // max - min over the row [m] (axisymmetry)
};

CrownGrowth crown_growth(const FeModel& m, const VectorXd& u) {
  const TireMesh& mesh = m.mesh();
  const VectorXd x = m.positions(u);
  const VectorXd& x0 = m.reference_positions();
  const int jm = (mesh.n_mer - 1) / 2;
  CrownGrowth g;
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i < mesh.n_circ; ++i) {
    const int k = mesh.node(i, jm);
    const double dr = node_radius(x, k) - node_radius(x0, k);
    g.mean_m += dr / mesh.n_circ;
    lo = std::min(lo, dr);
    hi = std::max(hi, dr);
  }
  g.spread_m = hi - lo;
  return g;
}

class ShippedDesignInflation : public ::testing::TestWithParam<std::string> {};

}  // namespace

// Each shipped design at its nominal pressure on its default mesh: inflation converges, the
// crown grows radially by a plausible amount and the cavity volume grows. The band 0.1-5 mm
// brackets what radial tires show from 0 to the nominal pressure (typical range: belted crowns
// stretch little, ~0.5-3 mm on passenger tires, more on truck tires); below 0.1 mm the pressure
// would not be acting, above 5 mm the belt would not be carrying. The zenith row stays
// axisymmetric (spread < 1e-9 m: the load and the mesh are).
TEST_P(ShippedDesignInflation, ConvergesWithPlausibleCrownGrowth) {
  const TireDesign& d = shipped_design(GetParam());
  const TireMesh mesh = fetire::build_mesh(d);
  const FeModel m(d, mesh);
  InflationOptions o;
  o.pressure_pa = d.operating.pressure_pa;
  InflatedState s;
  const auto summary = fetire::inflate(m, o, s);
  ASSERT_TRUE(summary.converged()) << summary.BriefReport();
  const CrownGrowth g = crown_growth(m, s.u);
  std::printf("%s: %s; crown growth %.3f mm, volume %.2f -> %.2f l\n", GetParam().c_str(), summary.BriefReport().c_str(),
              1e3 * g.mean_m, 1e3 * summary.volume_uninflated_m3, 1e3 * summary.volume_inflated_m3);
  EXPECT_GT(g.mean_m, 0.1e-3);
  EXPECT_LT(g.mean_m, 5e-3);
  EXPECT_LT(g.spread_m, 1e-9);
  EXPECT_GT(summary.volume_inflated_m3, summary.volume_uninflated_m3);
  EXPECT_DOUBLE_EQ(s.volume_m3, summary.volume_inflated_m3);
  EXPECT_DOUBLE_EQ(s.pressure_pa, d.operating.pressure_pa);
}

INSTANTIATE_TEST_SUITE_P(Designs, ShippedDesignInflation,
                         ::testing::Values("205_55R16", "195_65R15", "225_45R17", "315_80R22.5"),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string n = info.param;
                           std::replace(n.begin(), n.end(), '.', '_');
                           return "d" + n;
                         });

namespace {

// the message a failed inflation must carry: the increment it failed at
void expect_converged_or_named_increment(const fetire::InflationSummary& s, const InflatedState& state) {
  if (s.converged()) {
    EXPECT_TRUE(state.u.allFinite());
    return;
  }
  EXPECT_EQ(s.termination, fetire::Termination::kNoConvergence) << s.message;
  EXPECT_NE(s.message.find("inflation increment to"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find(" Pa"), std::string::npos) << s.message;
  EXPECT_NE(s.BriefReport().find(s.message), std::string::npos);
}

}  // namespace

// Absurd loads are results, not crashes (STYLE.md): 50 bar on the passenger tire, and 2.5 bar on
// a tube of soft rubber (E = 0.5 MPa: membrane theory gives a hoop strain p R (1 - nu^2) /
// (E h) = 37) either converge or return kNoConvergence naming the failed pressure increment.
TEST(Inflation, AbsurdPressureConvergesOrNamesTheFailedIncrement) {
  {
    const TireDesign& d = design_205();
    const TireMesh mesh = fetire::build_mesh(d, mesh_settings(d, 24, 9));
    const FeModel m(d, mesh);
    InflationOptions o;
    o.pressure_pa = 50e5;
    o.max_cutbacks = 3;
    InflatedState s;
    fetire::InflationSummary summary;
    EXPECT_NO_THROW(summary = fetire::inflate(m, o, s));
    std::printf("50 bar: %s\n", summary.BriefReport().c_str());
    expect_converged_or_named_increment(summary, s);
  }
  {
    std::string text;
    {
      std::FILE* f = std::fopen((kFeData + "/cylinder/design.yaml").c_str(), "rb");
      ASSERT_NE(f, nullptr);
      char buf[4096];
      size_t n;
      while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
      std::fclose(f);
    }
    const auto at = text.find("E_w: \"200 MPa\"");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 14, "E_w: \"0.5 MPa\"");
    const TireDesign d = fetire::load_tire_design_string(text, "soft tube", kFeData + "/templates");
    MeshSettings ms = d.mesh;
    ms.n_circ = 16;
    ms.n_mer = 11;
    const TireMesh mesh = fetire::build_mesh(d, ms);
    const FeModel m(d, mesh);
    InflationOptions o;
    o.pressure_pa = 2.5e5;
    o.max_cutbacks = 3;
    InflatedState s;
    fetire::InflationSummary summary;
    EXPECT_NO_THROW(summary = fetire::inflate(m, o, s));
    std::printf("soft tube: %s\n", summary.BriefReport().c_str());
    expect_converged_or_named_increment(summary, s);
  }
}

// A Newton budget too small to converge (one iteration per increment) must end in
// kNoConvergence after max_cutbacks halvings, naming the last increment tried: 4 steps of
// p / 4, cut twice to p / 16 = 15625 Pa ("1.562e+04 Pa" in %.4g) from 0 Pa.
TEST(Inflation, NonConvergenceNamesTheIncrementAndTheCutbacks) {
  const TireDesign& d = design_205();
  const TireMesh mesh = fetire::build_mesh(d, mesh_settings(d, 16, 9));
  const FeModel m(d, mesh);
  InflationOptions o;
  o.pressure_pa = 2.5e5;
  o.pressure_steps = 4;
  o.max_cutbacks = 2;
  o.newton.max_iterations = 1;
  InflatedState s;
  const auto summary = fetire::inflate(m, o, s);
  EXPECT_EQ(summary.termination, fetire::Termination::kNoConvergence);
  EXPECT_NE(summary.message.find("inflation increment to 1.562e+04 Pa (from 0 Pa) failed after 2 cutbacks"),
            std::string::npos)
      << summary.message;
  EXPECT_EQ(summary.steps.size(), 3u);
  // and invalid options are a failure with the field named, not an exception
  o.pressure_pa = -1.0;
  const auto bad = fetire::inflate(m, o, s);
  EXPECT_EQ(bad.termination, fetire::Termination::kFailure);
  EXPECT_NE(bad.message.find("pressure_pa"), std::string::npos) << bad.message;
}

// ------------------------------------------------------------------------------------------
// the shell kernels assembled on flat grids

namespace {

// A flat nx x ny grid in the x-y plane, node (i, j) at (i hx, j hy, 0), index i + nx j, with the
// assembly FeModel uses: every quad split along both diagonals into membrane triangles (axis 1
// along x) plus a twist quad; bending crosses where the caller asks.
struct FlatGrid {
  int nx, ny;
  double hx, hy;
  int id(int i, int j) const { return i + nx * j; }
  Vector3d pos(int i, int j) const { return {i * hx, j * hy, 0.0}; }
  int dofs() const { return 3 * nx * ny; }
};

struct DenseAssembly {
  MatrixXd k;
  explicit DenseAssembly(int n) : k(MatrixXd::Zero(n, n)) {}
  template <typename H, size_t N>
  void add(const H& hess, const std::array<int, N>& nodes) {
    for (size_t p = 0; p < N; ++p)
      for (size_t q = 0; q < N; ++q)
        k.block<3, 3>(3 * nodes[p], 3 * nodes[q]) += hess.template block<3, 3>(3 * static_cast<int>(p), 3 * static_cast<int>(q));
  }
};

// membrane (both diagonals) and twist of every quad, tangents at the flat reference
void add_quads(const FlatGrid& g, const Matrix3d& a, const Matrix3d& d, DenseAssembly& k) {
  for (int j = 0; j + 1 < g.ny; ++j)
    for (int i = 0; i + 1 < g.nx; ++i) {
      const std::array<int, 4> qn = {g.id(i, j), g.id(i + 1, j), g.id(i, j + 1), g.id(i + 1, j + 1)};
      const std::array<Vector3d, 4> qx = {g.pos(i, j), g.pos(i + 1, j), g.pos(i, j + 1), g.pos(i + 1, j + 1)};
      Eigen::Matrix<double, 12, 1> xq;
      for (int c = 0; c < 4; ++c) xq.segment<3>(3 * c) = qx[static_cast<size_t>(c)];
      const auto tris = fetire::membrane_quad_triangles(xq, Vector3d::UnitX(), a);
      for (size_t t = 0; t < 4; ++t) {
        fetire::MembraneTriangle::Positions xt;
        std::array<int, 3> tn{};
        for (size_t c = 0; c < 3; ++c) {
          const auto corner = static_cast<size_t>(fetire::kMembraneQuadCorners[t][c]);
          xt.segment<3>(3 * static_cast<int>(c)) = qx[corner];
          tn[c] = qn[corner];
        }
        k.add(tris[t].evaluate(xt, true).hessian, tn);
      }
      const fetire::TwistQuad twist(xq, d);
      k.add(twist.evaluate(xq, true).hessian, qn);
    }
}

void add_cross(const FlatGrid& g, int i, int j, const Matrix3d& d, double area, DenseAssembly& k) {
  const std::array<int, 5> cn = {g.id(i, j), g.id(i - 1, j), g.id(i + 1, j), g.id(i, j - 1), g.id(i, j + 1)};
  fetire::BendingCross::Positions xc;
  const std::array<Vector3d, 5> p = {g.pos(i, j), g.pos(i - 1, j), g.pos(i + 1, j), g.pos(i, j - 1), g.pos(i, j + 1)};
  for (int c = 0; c < 5; ++c) xc.segment<3>(3 * c) = p[static_cast<size_t>(c)];
  const fetire::BendingCross cross(xc, d, area);
  k.add(cross.evaluate(xc, true).hessian, cn);
}

Matrix3d voigt(double a11, double a22, double a12, double a66) {
  Matrix3d a;
  a << a11, a12, 0, a12, a22, 0, 0, 0, a66;
  return a;
}

// an isotropic plate, E h / (1 - nu^2) and E h^3 / (12 (1 - nu^2)) with the Voigt shear terms
Matrix3d isotropic(double stiffness, double nu) {
  return voigt(stiffness, stiffness, nu * stiffness, 0.5 * (1 - nu) * stiffness);
}

}  // namespace

// A flat strip L = 0.3 m, width 0.03 m (3 node rows, crosses on the centre row carrying the
// whole width, D12 = 0 so EI = D11 b), pinned at both ends (every DOF of the end columns held,
// rotation free: no cross there), a line load q on the centre row (q h per node). The discrete
// energy sum_i (1/2) EI h (second difference of w)^2 is the textbook finite-difference beam
// (the edge rows follow the centre row at zero energy), whose mid-span deflection is exactly
//     w_h = 5 q L^4 / (384 EI) (1 + 0.8 (h / L)^2)
// (the fourth difference of the quartic beam line is exact, the second difference of the
// deflection adds h^2 q / (12 EI) to the curvature: w_h - w = q h^2 x (L - x) / (24 EI)).
// Asserted: that exact discrete value (1e-9: a dense solve of <= 250 unknowns, condition
// ~1e10), and so the Euler-Bernoulli error falls at order 2.
TEST(FlatStrip, PinnedStripUnderLineLoadMatchesBeamTheoryAtSecondOrder) {
  const double length = 0.3, width = 0.03, q = 50.0;  // [m], [m], [N/m]
  const Matrix3d a = voigt(2.0e7, 3.0e4, 1.5e4, 5.0e3);  // cord-like membrane [N/m]
  const Matrix3d d = voigt(0.5, 0.08, 0.0, 0.04);        // [N m]
  const double ei = d(0, 0) * width;
  const double beam = 5 * q * std::pow(length, 4) / (384 * ei);
  double previous_error = 0.0, previous_h = 0.0;
  for (int n : {5, 9, 17, 33}) {
    const FlatGrid g{n, 3, length / (n - 1), width / 2};
    DenseAssembly k(g.dofs());
    add_quads(g, a, d, k);
    for (int i = 1; i + 1 < n; ++i) add_cross(g, i, 1, d, g.hx * width, k);
    std::vector<int> free;
    for (int j = 0; j < 3; ++j)
      for (int i = 1; i + 1 < n; ++i)
        for (int c = 0; c < 3; ++c) free.push_back(3 * g.id(i, j) + c);
    const int nf = static_cast<int>(free.size());
    MatrixXd kf(nf, nf);
    VectorXd f = VectorXd::Zero(nf);
    for (int r = 0; r < nf; ++r) {
      for (int c = 0; c < nf; ++c) kf(r, c) = k.k(free[static_cast<size_t>(r)], free[static_cast<size_t>(c)]);
      const int node = free[static_cast<size_t>(r)] / 3;
      if (free[static_cast<size_t>(r)] % 3 == 2 && node / g.nx == 1) f[r] = q * g.hx;
    }
    const Eigen::LDLT<MatrixXd> ldlt(kf);
    ASSERT_TRUE(ldlt.isPositive());
    const VectorXd w = ldlt.solve(f);
    const int mid = (n - 1) / 2;
    const auto at = std::find(free.begin(), free.end(), 3 * g.id(mid, 1) + 2) - free.begin();
    const double ratio = w[at] / beam;
    const double hl = g.hx / length;
    EXPECT_NEAR(ratio, 1 + 0.8 * hl * hl, 1e-9) << "n = " << n;
    const double error = ratio - 1;
    if (previous_h > 0) {
      EXPECT_NEAR(std::log(previous_error / error) / std::log(previous_h / g.hx), 2.0, 1e-6);
    }
    previous_error = error;
    previous_h = g.hx;
  }
  EXPECT_LT(previous_error, 1e-3);  // 0.8 / 32^2
}

// A simply supported square plate a = 1 m (aluminium-like: E = 70 GPa, nu = 0.3, h = 10 mm,
// rho = 2700 kg/m^3) on an N x N grid: crosses at every interior node (tributary area h^2),
// twist and membrane on every quad, boundary nodes held (w = 0; no cross there, so no moment),
// lumped mass rho h h^2 per node, modes by solve_modes. Reference: Leissa, Vibration of Plates
// (NASA SP-160, 1969), table 4.21: lambda = omega a^2 sqrt(rho h / D) = pi^2 (m^2 + n^2):
// 19.739, 49.348 (x2), 78.957, 98.696 (x2), 128.30 (x2). The sampled sine modes are exact
// eigenvectors of the discrete plate (every operator is a product of the Dirichlet second
// difference, D12 + 2 D66 = D), with lambda_h = a^2 (mu_m^2 + mu_n^2), mu_m = (2 / h) sin(m pi h
// / 2a): asserted to 1e-8 (Lanczos tolerance 1e-10 on omega^2). So the error against Leissa is
// -(pi h / a)^2 (m^4 + n^4) / (12 (m^2 + n^2)) + O(h^4): second order, checked from N = 8 to 32.
TEST(FlatPlate, SimplySupportedSquarePlateFrequenciesMatchLeissa) {
  const double e = 70e9, nu = 0.3, t = 0.01, rho = 2700.0, side = 1.0;
  const double dplate = e * t * t * t / (12 * (1 - nu * nu));
  const Matrix3d a = isotropic(e * t / (1 - nu * nu), nu), d = isotropic(dplate, nu);
  const std::array<std::array<int, 2>, 8> mn = {{{1, 1}, {1, 2}, {2, 1}, {2, 2}, {1, 3}, {3, 1}, {2, 3}, {3, 2}}};
  std::vector<double> previous;
  for (int n : {8, 16, 32}) {
    const FlatGrid g{n + 1, n + 1, side / n, side / n};
    DenseAssembly k(g.dofs());
    add_quads(g, a, d, k);
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i) add_cross(g, i, j, d, g.hx * g.hy, k);
    std::vector<int> free;
    for (int j = 1; j < n; ++j)
      for (int i = 1; i < n; ++i)
        for (int c = 0; c < 3; ++c) free.push_back(3 * g.id(i, j) + c);
    const int nf = static_cast<int>(free.size());
    Triplets trip;
    for (int c = 0; c < nf; ++c)
      for (int r = c; r < nf; ++r) {
        const double v = k.k(free[static_cast<size_t>(r)], free[static_cast<size_t>(c)]);
        if (v != 0.0) trip.emplace_back(r, c, v);
      }
    fetire::SparseMatrix ks(nf, nf);
    ks.setFromTriplets(trip.begin(), trip.end());
    const VectorXd mass = VectorXd::Constant(nf, rho * t * g.hx * g.hy);
    fetire::ModalOptions mo;
    mo.modes = 8;
    const auto sol = fetire::solve_modes(ks, mass, std::nullopt, mo);
    ASSERT_TRUE(sol.converged()) << sol.message;
    std::vector<double> errors;
    for (size_t k2 = 0; k2 < mn.size(); ++k2) {
      const double lambda = std::sqrt(sol.omega2[static_cast<Eigen::Index>(k2)]) * side * side * std::sqrt(rho * t / dplate);
      std::vector<double> discrete;
      for (const auto& p : mn) {
        auto mu2 = [&](int m) { return std::pow(2 / g.hx * std::sin(m * kPi * g.hx / (2 * side)), 2); };
        discrete.push_back(side * side * (mu2(p[0]) + mu2(p[1])));
      }
      std::sort(discrete.begin(), discrete.end());
      EXPECT_NEAR(lambda, discrete[k2], 1e-8 * discrete[k2]) << "N = " << n << ", mode " << k2 + 1;
      const double leissa = kPi * kPi * (mn[k2][0] * mn[k2][0] + mn[k2][1] * mn[k2][1]);
      errors.push_back(std::abs(lambda / leissa - 1));
    }
    std::printf("plate N = %2d: lambda_11 = %.4f (Leissa 19.739), error %.2e .. %.2e\n", n,
                std::sqrt(sol.omega2[0]) * side * side * std::sqrt(rho * t / dplate), errors.front(),
                *std::max_element(errors.begin(), errors.end()));
    if (!previous.empty()) {
      for (size_t k2 = 0; k2 < errors.size(); ++k2) {
        EXPECT_GT(std::log2(previous[k2] / errors[k2]), 1.9) << "mode " << k2 + 1 << ", N = " << n;
      }
    }
    previous = errors;
  }
  EXPECT_LT(*std::max_element(previous.begin(), previous.end()), 0.01);  // N = 32: 1 %
}

namespace {

// Torsional stiffness of the flat annulus r0 .. r1 [m] on an nc x nr grid (circumferential chords
// x radial rows, each quad an isosceles trapezoid split along both diagonals, material axis 1 the
// quad's mean circumferential chord, as FeModel does), inner ring held, outer ring turned by
// phi: u^T K u / phi^2 [N m / rad^2] over the in-plane DOFs (a flat unstressed membrane has no
// out-of-plane stiffness). Sparse, so that fine circumferential meshes stay cheap.
double annulus_torsion_stiffness(const Matrix3d& a, double r0, double r1, int nc, int nr) {
  auto id = [&](int i, int j) { return ((i % nc + nc) % nc) + nc * j; };
  auto pos = [&](int i, int j) {
    const double r = r0 + (r1 - r0) * j / nr, th = 2 * kPi * i / nc;
    return Vector3d(r * std::cos(th), r * std::sin(th), 0.0);
  };
  const int n = 3 * nc * (nr + 1);
  Triplets trip;
  for (int j = 0; j < nr; ++j)
    for (int i = 0; i < nc; ++i) {
      const std::array<int, 4> qn = {id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)};
      const std::array<Vector3d, 4> qx = {pos(i, j), pos(i + 1, j), pos(i, j + 1), pos(i + 1, j + 1)};
      Eigen::Matrix<double, 12, 1> xq;
      for (int c = 0; c < 4; ++c) xq.segment<3>(3 * c) = qx[static_cast<size_t>(c)];
      const Vector3d e1 = ((qx[1] - qx[0]) + (qx[3] - qx[2])).normalized();
      const auto tris = fetire::membrane_quad_triangles(xq, e1, a);
      for (size_t t = 0; t < 4; ++t) {
        fetire::MembraneTriangle::Positions xt;
        std::array<int, 3> tn{};
        for (size_t c = 0; c < 3; ++c) {
          const auto corner = static_cast<size_t>(fetire::kMembraneQuadCorners[t][c]);
          xt.segment<3>(3 * static_cast<int>(c)) = qx[corner];
          tn[c] = qn[corner];
        }
        const auto hess = tris[t].evaluate(xt, true).hessian;
        for (int p = 0; p < 9; ++p)
          for (int q = 0; q < 9; ++q)
            if (p % 3 < 2 && q % 3 < 2 && hess(p, q) != 0.0)
              trip.emplace_back(3 * tn[static_cast<size_t>(p / 3)] + p % 3, 3 * tn[static_cast<size_t>(q / 3)] + q % 3,
                                hess(p, q));
      }
    }
  fetire::SparseMatrix k(n, n);
  k.setFromTriplets(trip.begin(), trip.end());
  // u = u_held + u_free: the outer ring turned by phi = 1 (a linear problem), the free DOFs from
  // K_ff u_f = -K_f. u_held
  std::vector<int> free_index(static_cast<size_t>(n), -1);
  int nf = 0;
  VectorXd u_held = VectorXd::Zero(n);
  for (int j = 0; j <= nr; ++j)
    for (int i = 0; i < nc; ++i)
      for (int c = 0; c < 2; ++c) {
        const int dof = 3 * id(i, j) + c;
        if (j > 0 && j < nr) free_index[static_cast<size_t>(dof)] = nf++;
        if (j == nr) u_held[dof] = Vector3d::UnitZ().cross(pos(i, j))[c];
      }
  Triplets tff;
  VectorXd rhs = VectorXd::Zero(nf);
  const VectorXd k_held = k * u_held;
  for (int c = 0; c < n; ++c)
    for (fetire::SparseMatrix::InnerIterator it(k, c); it; ++it) {
      const int fr = free_index[static_cast<size_t>(it.row())], fc = free_index[static_cast<size_t>(c)];
      if (fr >= 0 && fc >= 0) tff.emplace_back(fr, fc, it.value());
    }
  for (int d = 0; d < n; ++d)
    if (free_index[static_cast<size_t>(d)] >= 0) rhs[free_index[static_cast<size_t>(d)]] = -k_held[d];
  fetire::SparseMatrix kff(nf, nf);
  kff.setFromTriplets(tff.begin(), tff.end());
  const Eigen::SimplicialLDLT<fetire::SparseMatrix> ldlt(kff);
  EXPECT_EQ(ldlt.info(), Eigen::Success);
  const VectorXd u_free = ldlt.solve(rhs);
  VectorXd u = u_held;
  for (int d = 0; d < n; ++d)
    if (free_index[static_cast<size_t>(d)] >= 0) u[d] = u_free[free_index[static_cast<size_t>(d)]];
  return u.dot(k * u);
}

}  // namespace

// An annulus r0 = 0.2 m to r1 = 0.3 m (a sidewall's height), meshed as the tire grid is, inner
// ring held, outer ring turned (annulus_torsion_stiffness): the torsional stiffness of the
// membrane is exactly k = 4 pi A66 / (r0^-2 - r1^-2) (the pure shear state u_theta = r phi(r)
// carries no normal resultant, so it depends on A66 alone, not on A11, A22, A12).
//  * Rubber (isotropic), near-square cells nc x nc / 9: second-order convergence (2.8e-2,
//    7.1e-3, 1.8e-3 at 36, 72, 144 around), within 2 % from the tire's default 72 on.
//  * Radial cords (A22 = 1000 A66, the tire's sidewall), 8 radial rows: the trapezoids
//    shear-lock. The linear triangles on the chords of the curved grid cannot carry
//    u_theta = r phi(r) without a spurious radial strain of order dtheta times the shear, whose
//    energy A22 weighs 1000-fold: the error follows (A22 / A66) dtheta^2 / 4 (190 % at 72 around,
//    48 % at 144, 12 % at 288, 3.0 % at 576, 0.8 % at 1152), second order in the circumferential
//    spacing, independent of the radial one. Asserted: the locking law within 5 % up to 576,
//    the observed order > 1.8 at each doubling, and the 2 % accuracy on the finest mesh only
//    (1152 x 8). Beyond 1152 the radial discretization error of 8 rows (7e-4, as the rubber's at
//    72 x 8) takes over and the rate drops (1.67 from 1152 to 2304), so the sequence stops there.
// This documents a known defect of the membrane element on the curved grid: a locking-free
// membrane is being written, and then the 72-node mesh should meet the 2 % for cords too.
TEST(AnnulusTorsion, StiffnessDependsOnTheShearModulusOnly) {
  const double r0 = 0.2, r1 = 0.3, a66 = 5.0e3;
  const double exact = 4 * kPi * a66 / (1 / (r0 * r0) - 1 / (r1 * r1));
  const Matrix3d rubber = voigt(4 * a66, 4 * a66, 2 * a66, a66);  // E h / 0.75 [[1, .5], [.5, 1]], G h
  const Matrix3d cords = voigt(4 * a66, 1000 * a66, 2 * a66, a66);
  double previous = 0.0;
  for (int nc : {36, 72, 144}) {
    const double error = annulus_torsion_stiffness(rubber, r0, r1, nc, nc / 9) / exact - 1;
    std::printf("annulus torsion, rubber, %d x %d: k / exact - 1 = %.3e\n", nc, nc / 9, error);
    if (nc >= 72) {
      EXPECT_LT(std::abs(error), 0.02) << nc << " x " << nc / 9;
    }
    if (previous != 0.0) {
      EXPECT_GT(std::log2(std::abs(previous / error)), 1.8) << nc << " x " << nc / 9;
    }
    previous = error;
  }
  previous = 0.0;
  for (int nc : {72, 144, 288, 576, 1152}) {
    const double error = annulus_torsion_stiffness(cords, r0, r1, nc, 8) / exact - 1;
    const double locking = 1000 * std::pow(2 * kPi / nc, 2) / 4;
    const double rate = previous != 0.0 ? std::log2(previous / error) : 0.0;
    std::printf("annulus torsion, radial cords, %d x 8: k / exact - 1 = %.3e, (A22/A66) dtheta^2 / 4 = %.3e, "
                "order %.3f\n", nc, error, locking, rate);
    if (nc <= 576) {
      EXPECT_NEAR(error / locking, 1.0, 0.05) << nc << " x 8";
    }
    if (previous != 0.0) {
      EXPECT_GT(rate, 1.8) << nc << " x 8";
    }
    previous = error;
  }
  EXPECT_LT(previous, 0.02) << "the finest mesh, 1152 x 8";
}

// ------------------------------------------------------------------------------------------
// an inflated ring on a radial and tangential foundation

namespace {

// The in-plane frequencies of an inflated, extensible ring on an elastic foundation, from the
// second variation of its potential energy about the inflated circle (derived here; the same
// ring as Huang and Soedel, J. Sound Vib. 115 (1987), and the flexible-ring tire models after
// them). Reference radius R0, inflated R = lambda R0; per unit reference length: extension
// stiffness EA [N], bending EI [N m^2], foundation k_r, k_t [N/m^2] (linear springs anchored at
// the reference), mass m [kg/m]; follower pressure q = p b [N/m] on the band of width b.
// Displacements from the inflated circle w (radial, outward) and v (tangential), ' = d/dtheta:
//   membrane: Green strain E = (|r'|^2 / R0^2 - 1) / 2 with
//             |r'|^2 = (R + w + v')^2 + (w' - v)^2, prestress S = EA E0, E0 = (lambda^2 - 1) / 2
//             d2U = R0 [EA (R (w + v') / R0^2)^2 + S ((w + v')^2 + (w' - v)^2) / R0^2] / 2
//   bending:  d2U = EI ((w + w'') / R0^2)^2 R0 / 2 (curvature change in reference arc length)
//   springs:  d2U = R0 (k_r w^2 + k_t v^2) / 2
//   pressure: the potential -q x (enclosed area), whose second-order part is
//             -q (w^2 + v^2 + w v' - v w') / 2
// With w = W cos(n theta), v = V sin(n theta), averaged over theta (n = 0: w = W, v = V, the
// same formulas), the stiffness and mass of (W, V) per unit angle are (a = EA lambda^2 / R0,
// s = S / R0)
//   K_WW = a + s (1 + n^2) + EI (n^2 - 1)^2 / R0^3 + R0 k_r - q
//   K_VV = a n^2 + s (1 + n^2) + R0 k_t - q
//   K_WV = n (a + 2 s - q),          M = m R0 I,
// and the inflated circle's equilibrium (hoop force T = lambda S) is
//   lambda EA (lambda^2 - 1) / 2 = q R0 lambda - k_r R0^2 (lambda - 1).
// Checks of the formulas: n = 1 with (W, V) = (1, -1) is a rigid translation (K x = 0 without
// springs), and n = 0 rotation V costs s - q + R0 k_t, zero without springs since then s = q.
struct RingTheory {
  double r0, ea, ei, kr, kt, q, m;
  double stretch() const {  // lambda, by Newton on the equilibrium above
    double l = 1.0;
    for (int it = 0; it < 50; ++it) {
      const double f = l * ea * (l * l - 1) / 2 - q * r0 * l + kr * r0 * r0 * (l - 1);
      const double df = ea * (3 * l * l - 1) / 2 - q * r0 + kr * r0 * r0;
      l -= f / df;
      if (std::abs(f) < 1e-14 * q * r0) break;
    }
    return l;
  }
  // the two omega^2 [rad^2/s^2] of wave number n, ascending
  std::array<double, 2> omega2(int n) const {
    const double l = stretch(), s = ea * (l * l - 1) / 2 / r0, a = ea * l * l / r0, nn = n * n;
    Eigen::Matrix2d k;
    k(0, 0) = a + s * (1 + nn) + ei * (nn - 1) * (nn - 1) / std::pow(r0, 3) + r0 * kr - q;
    k(1, 1) = a * nn + s * (1 + nn) + r0 * kt - q;
    k(0, 1) = k(1, 0) = n * (a + 2 * s - q);
    const Eigen::Vector2d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(k / (m * r0)).eigenvalues();
    return {e[0], e[1]};
  }
};

// The same ring as a FETire shell: a cylindrical band, axis y, N nodes per row on three rows
// (y = 0, -b/2, -b: e1 x e2 = e_theta x (-e_y) is the outward normal, as on the tire), assembled
// from the kernels as FeModel assembles them (MembraneQuad and TwistQuad on every quad, a
// BendingCross on every node of the inner row carrying the whole width), with per-node linear
// springs (radial, tangential and lateral, anchored at the reference), lumped mass and the
// follower pressure on each row (the enclosed polygon area in the x-z plane times p and the
// row's share of the width). Row shares 1/4, 1/2, 1/4 of b for mass, springs and pressure.
struct ShellRing {
  int n;
  double r0, b, p, kr, kt, ky, m;
  Matrix3d a, d;
  static constexpr std::array<double, 3> kShare = {0.25, 0.5, 0.25};
  std::vector<fetire::MembraneQuad> quads;
  std::vector<fetire::TwistQuad> twists;
  std::vector<std::array<int, 4>> quad_nodes;
  std::vector<fetire::BendingCross> crosses;
  std::vector<std::array<int, 5>> cross_nodes;
  VectorXd x_ref;

  int id(int i, int j) const { return (i % n + n) % n + n * j; }
  int dofs() const { return 9 * n; }
  double theta(int i) const { return 2 * kPi * i / n; }
  Vector3d er(int i) const { return {std::cos(theta(i)), 0.0, std::sin(theta(i))}; }
  Vector3d et(int i) const { return {-std::sin(theta(i)), 0.0, std::cos(theta(i))}; }
  double node_length() const { return 2 * kPi * r0 / n; }

  void build() {
    x_ref.resize(dofs());
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < n; ++i) x_ref.segment<3>(3 * id(i, j)) = r0 * er(i) + Vector3d(0.0, -0.5 * b * j, 0.0);
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < n; ++i) {
        const std::array<int, 4> qn = {id(i, j), id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)};
        Eigen::Matrix<double, 12, 1> xq;
        for (int c = 0; c < 4; ++c) xq.segment<3>(3 * c) = x_ref.segment<3>(3 * qn[static_cast<size_t>(c)]);
        const Vector3d axis1 = (er(i + 1) - er(i)).normalized();
        quads.emplace_back(xq, axis1, a);
        twists.emplace_back(xq, d);
        quad_nodes.push_back(qn);
      }
    for (int i = 0; i < n; ++i) {
      const std::array<int, 5> cn = {id(i, 1), id(i - 1, 1), id(i + 1, 1), id(i, 0), id(i, 2)};
      fetire::BendingCross::Positions xc;
      for (int c = 0; c < 5; ++c) xc.segment<3>(3 * c) = x_ref.segment<3>(3 * cn[static_cast<size_t>(c)]);
      crosses.emplace_back(xc, d, node_length() * b);
      cross_nodes.push_back(cn);
    }
  }
  VectorXd mass() const {
    VectorXd mm(dofs());
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < n; ++i) mm.segment<3>(3 * id(i, j)).setConstant(kShare[static_cast<size_t>(j)] * m * node_length());
    return mm;
  }
  // gradient of the total potential and its Hessian (all triplets, both triangles) at x
  void evaluate(const VectorXd& x, VectorXd& g, Triplets& h) const {
    g = VectorXd::Zero(dofs());
    h.clear();
    auto scatter = [&](const auto& res, const auto& nodes) {
      const int nn = static_cast<int>(nodes.size());
      for (int p1 = 0; p1 < nn; ++p1) {
        g.segment<3>(3 * nodes[static_cast<size_t>(p1)]) += res.gradient.template segment<3>(3 * p1);
        for (int p2 = 0; p2 < nn; ++p2)
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c)
              h.emplace_back(3 * nodes[static_cast<size_t>(p1)] + r, 3 * nodes[static_cast<size_t>(p2)] + c,
                             res.hessian(3 * p1 + r, 3 * p2 + c));
      }
    };
    for (size_t e = 0; e < quads.size(); ++e) {
      Eigen::Matrix<double, 12, 1> xq;
      for (int c = 0; c < 4; ++c) xq.segment<3>(3 * c) = x.segment<3>(3 * quad_nodes[e][static_cast<size_t>(c)]);
      scatter(quads[e].evaluate(xq, true), quad_nodes[e]);
      scatter(twists[e].evaluate(xq, true), quad_nodes[e]);
    }
    for (size_t e = 0; e < crosses.size(); ++e) {
      fetire::BendingCross::Positions xc;
      for (int c = 0; c < 5; ++c) xc.segment<3>(3 * c) = x.segment<3>(3 * cross_nodes[e][static_cast<size_t>(c)]);
      scatter(crosses[e].evaluate(xc, true), cross_nodes[e]);
    }
    for (int j = 0; j < 3; ++j) {
      const double share = kShare[static_cast<size_t>(j)];
      const double qj = -p * share * b;  // the potential's factor on the row's area
      for (int i = 0; i < n; ++i) {
        const int k = id(i, j);
        const double len = share * node_length();
        const Matrix3d kf = len * (kr * er(i) * er(i).transpose() + kt * et(i) * et(i).transpose() +
                                   ky * Vector3d::UnitY() * Vector3d::UnitY().transpose());
        g.segment<3>(3 * k) += kf * (x.segment<3>(3 * k) - x_ref.segment<3>(3 * k));
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) h.emplace_back(3 * k + r, 3 * k + c, kf(r, c));
        // A = sum_i (x_i z_{i+1} - x_{i+1} z_i) / 2: dA/dx_i = (z_{i+1} - z_{i-1}) / 2,
        // dA/dz_i = (x_{i-1} - x_{i+1}) / 2, d2A/dx_i dz_{i+1} = 1/2 = -d2A/dz_i dx_{i+1}
        const int kp = id(i + 1, j), km = id(i - 1, j);
        g[3 * k] += qj * 0.5 * (x[3 * kp + 2] - x[3 * km + 2]);
        g[3 * k + 2] += qj * 0.5 * (x[3 * km] - x[3 * kp]);
        for (const auto& [r, c, v] : {std::tuple{3 * k, 3 * kp + 2, 0.5}, std::tuple{3 * k + 2, 3 * kp, -0.5}}) {
          h.emplace_back(r, c, qj * v);
          h.emplace_back(c, r, qj * v);
        }
      }
    }
  }
};

// the ring inflated by Newton: its tangent and lumped mass there, for the modes
struct InflatedRing {
  double stretch = 0.0;       // inflated radius / R0 (mean over the nodes)
  int newton_iterations = 0;
  fetire::SparseMatrix k;     // tangent at the inflated state
  VectorXd mass;
};

InflatedRing inflate_ring(const ShellRing& ring) {
  InflatedRing out;
  VectorXd x = ring.x_ref, g;
  Triplets h;
  const int nd = ring.dofs();
  fetire::SparseMatrix k(nd, nd);
  for (int it = 0; it < 20; ++it) {
    ring.evaluate(x, g, h);
    k.setFromTriplets(h.begin(), h.end());
    if (g.norm() < 1e-8 * ring.p * ring.b * ring.node_length()) break;
    const Eigen::SimplicialLDLT<fetire::SparseMatrix> ldlt(k);
    EXPECT_EQ(ldlt.info(), Eigen::Success);
    x -= ldlt.solve(g);
    out.newton_iterations = it + 1;
  }
  double r = 0.0;
  for (int node = 0; node < 3 * ring.n; ++node) r += std::hypot(x[3 * node], x[3 * node + 2]);
  out.stretch = r / (3 * ring.n) / ring.r0;
  out.k = k;
  out.mass = ring.mass();
  return out;
}

// The discrete ring's eigenvalues of wave number n, exactly: the structure is invariant under
// the rotation by 2 pi / N (node shift with the frame), so the 9-dimensional space of
// displacements u(i, j) = Re[c_(j, dir) e^{i n theta_i} e_dir(theta_i)] (dir = r, theta, y) is
// invariant under K and M, and (Phi^H K Phi, Phi^H M Phi) carries all of its eigenvalues.
// Returns omega^2 of the modes whose shape is in-plane and the same on the three rows (at least
// 99 % of the modal mass in uniform radial and tangential motion), ascending.
struct WaveProblem {
  Eigen::VectorXd omega2;        // the 9 eigenvalues [rad^2/s^2], ascending
  Eigen::MatrixXcd coordinates;  // eigenvectors in M-orthonormal coordinates (columns)
  Eigen::VectorXd mass;          // diag(Phi^H M Phi)
};
WaveProblem wave_problem(const ShellRing& ring, const InflatedRing& s, int n) {
  using Complex = std::complex<double>;
  Eigen::MatrixXcd phi = Eigen::MatrixXcd::Zero(ring.dofs(), 9);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < ring.n; ++i) {
      const Complex e = std::exp(Complex(0.0, n * ring.theta(i)));
      const std::array<Vector3d, 3> dir = {ring.er(i), ring.et(i), Vector3d::UnitY()};
      for (int c = 0; c < 3; ++c)
        phi.block<3, 1>(3 * ring.id(i, j), 3 * j + c) = e * dir[static_cast<size_t>(c)].cast<Complex>();
    }
  WaveProblem w;
  const Eigen::MatrixXcd kn = phi.adjoint() * (s.k.cast<Complex>() * phi);
  w.mass = (phi.adjoint() * s.mass.cast<Complex>().asDiagonal() * phi).diagonal().real();
  const Eigen::VectorXd is = w.mass.cwiseSqrt().cwiseInverse();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd> es(is.asDiagonal() * (0.5 * (kn + kn.adjoint())) * is.asDiagonal());
  w.omega2 = es.eigenvalues();
  w.coordinates = es.eigenvectors();
  return w;
}

// omega^2 of the modes of wave number n whose shape is in-plane and the same on the three rows
// (at least 99 % of the modal mass in uniform radial and tangential motion), ascending
std::vector<double> in_plane_ring_modes(const ShellRing& ring, const InflatedRing& s, int n) {
  const WaveProblem w = wave_problem(ring, s, n);
  std::vector<double> out;
  for (int k = 0; k < 9; ++k) {
    double inplane = 0.0;
    for (int c = 0; c < 2; ++c) {  // the uniform radial and tangential shapes in those coordinates
      Eigen::VectorXcd uni = Eigen::VectorXcd::Zero(9);
      for (int j = 0; j < 3; ++j) uni[3 * j + c] = std::sqrt(w.mass[3 * j + c]);
      inplane += std::norm(uni.normalized().dot(w.coordinates.col(k)));
    }
    if (inplane > 0.99) out.push_back(w.omega2[k]);
  }
  return out;
}

}  // namespace

// A belt-like band (R0 = 0.3 m, b = 0.12 m: A11 = 50 MN/m, D11 = 20 N m, so EA = 6 MN,
// EI = 2.4 N m^2; m = 3 kg/m) on sidewall-like springs (k_r = 1.2 MN/m^2, k_t = 0.4 MN/m^2)
// inflated to 2.2 bar, built from the shell kernels, against RingTheory for n = 0 ... 6, both
// branches (the low one bending, tension and foundation; the high one extension). Poisson's
// ratio 0 and D12 = 0 make EA = A11 b and EI = D11 b exactly. D22 = 100 D11 keeps the band's
// cross-section straight, as ring theory assumes: the outer rows carry no circumferential bending
// of their own (the crosses sit on the inner row, as on the tire), and with D22 = D11 they lag
// behind the centre in the short waves, which lowers the low branch by 0.08 % at n = 6 in the
// limit N -> infinity. The shell measures curvature as n . x'' in reference arc length, which
// differs from the ring's (w + w'') / R0^2 by 2 (w + v') / R0^2, the mode's membrane strain over
// R0: below 1e-4 here in both branches. What is left is the discretization (chords, three-point
// curvature, lumped springs and pressure), second order in 2 pi / N: about (n 2 pi / N)^2 / 20,
// 0.12 % for n = 6 at N = 240. Asserted: Newton converges in a few steps, the inflated hoop strain
// within 3e-3 (60 / N)^2 of the theory's (the polygon's pressure resultant, a second-order
// error), every branch within 0.2 % at N = 240 and its error falling at least 3.5 times from
// N = 120 to 240 (order 2: 4) where it is above 1e-4. The reduction to one wave number is checked
// against the full model's lowest 12 modes (solve_modes) at N = 60.
TEST(InflatedRing, FrequenciesOnAnElasticFoundationMatchRingTheory) {
  const double r0 = 0.3, b = 0.12, p = 2.2e5, kr = 1.2e6, kt = 4.0e5, m = 3.0;
  const Matrix3d a = voigt(5.0e7, 5.0e7, 0.0, 2.0e7), d = voigt(20.0, 2000.0, 0.0, 10.0);
  const RingTheory theory{r0, a(0, 0) * b, d(0, 0) * b, kr, kt, p * b, m};
  std::map<int, std::array<double, 14>> errors;  // N -> |relative error of omega| per (n, branch)
  for (int n_circ : {60, 120, 240}) {
    ShellRing ring{n_circ, r0, b, p, kr, kt, kr, m, a, d, {}, {}, {}, {}, {}, {}};
    ring.build();
    const InflatedRing s = inflate_ring(ring);
    EXPECT_LE(s.newton_iterations, 6);
    const double strain_ratio = (s.stretch - 1) / (theory.stretch() - 1);
    std::printf("N = %d: hoop strain %.4e, theory %.4e\n", n_circ, s.stretch - 1, theory.stretch() - 1);
    EXPECT_NEAR(strain_ratio, 1.0, 3e-3 * (60.0 / n_circ) * (60.0 / n_circ)) << "N = " << n_circ;
    for (int wave = 0; wave <= 6; ++wave) {
      const std::vector<double> fe = in_plane_ring_modes(ring, s, wave);
      ASSERT_EQ(fe.size(), 2u) << "N = " << n_circ << ", n = " << wave;
      const std::array<double, 2> th = theory.omega2(wave);
      for (int br = 0; br < 2; ++br) {
        const double e = std::sqrt(fe[static_cast<size_t>(br)] / th[static_cast<size_t>(br)]) - 1;
        errors[n_circ][static_cast<size_t>(2 * wave + br)] = std::abs(e);
        if (n_circ == 240)
          std::printf("n = %d %s: FE %8.3f Hz, theory %8.3f Hz (%+.3f %%)\n", wave, br ? "high" : "low ",
                      std::sqrt(fe[static_cast<size_t>(br)]) / (2 * kPi),
                      std::sqrt(th[static_cast<size_t>(br)]) / (2 * kPi), 100 * e);
      }
    }
    if (n_circ == 60) {
      // the lowest modes of the whole model are those of the wave numbers (each n >= 1 twice)
      fetire::ModalOptions mo;
      mo.modes = 12;
      const auto sol = fetire::solve_modes(s.k, s.mass, std::nullopt, mo);
      ASSERT_TRUE(sol.converged()) << sol.message;
      std::vector<double> all;
      for (int wave = 0; wave <= 30; ++wave) {
        const Eigen::VectorXd ev = wave_problem(ring, s, wave).omega2;  // all, not only in-plane
        for (int k = 0; k < 9; ++k)
          for (int rep = 0; rep < (wave == 0 || 2 * wave == n_circ ? 1 : 2); ++rep) all.push_back(ev[k]);
      }
      std::sort(all.begin(), all.end());
      for (int k = 0; k < mo.modes; ++k)
        EXPECT_NEAR(sol.omega2[k], all[static_cast<size_t>(k)], 1e-7 * all[static_cast<size_t>(k)]) << "mode " << k;
    }
  }
  for (size_t k = 0; k < 14; ++k) {
    EXPECT_LT(errors[240][k], 2e-3) << "n = " << k / 2 << (k % 2 ? " high" : " low");
    if (errors[240][k] > 1e-4) {
      EXPECT_GT(errors[120][k] / errors[240][k], 3.5) << "n = " << k / 2 << (k % 2 ? " high" : " low");
    }
  }
}
