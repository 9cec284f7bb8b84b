// FETire/static (fetire/static_analysis.h) and its contact kernel (fetire/contact.h): the kernel
// against finite differences and against Coulomb's law on a block (stick -> slip, a circular
// pull), then the load cases on coarse meshes against invariants that must hold whatever the
// construction values: global equilibrium (hub load = road load), contact force = sum of
// pressure x tributary area, mirror symmetry, the signs of camber and the ordering of flat and
// cleat, pressure and vertical stiffness, the Uzawa loop's penetration tolerance, load control,
// and the bad inputs found before any solve. The figures the issue asks for (vertical stiffness,
// cx / cy of the default design) are printed with the test that measures them.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <ostream>
#include <string>
#include <tuple>

#include "fetire/contact.h"
#include "fetire/fe_model.h"
#include "fetire/inflation.h"
#include "fetire/mesh.h"
#include "fetire/static_analysis.h"
#include "fetire/tire_design.h"
#include "ftire/friction.h"
#include "ftire/road.h"

namespace {

using namespace fetire;
const std::string kRoot = FTIRE_SOURCE_DIR;
constexpr double kDeg = std::numbers::pi / 180.0;

// ---------------------------------------------------------------------------------------------
// the kernel

// a tilted plane with a non-trivial basis, so that no term hides behind an axis
ContactPlane tilted_plane() {
  ContactPlane p;
  p.normal = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
  p.point = Eigen::Vector3d(0.01, 0.02, -0.3);
  const Eigen::Vector3d ex = Eigen::Vector3d::UnitX();
  p.t1 = (ex - p.normal * p.normal.dot(ex)).normalized();
  p.t2 = p.normal.cross(p.t1);
  return p;
}

ftire::Friction friction_table(double mu_adh, std::vector<double> v, std::vector<double> mu) {
  ftire::Friction f;
  f.adhesion = mu_adh;
  f.sliding.sliding_speed = std::move(v);
  f.sliding.mu = std::move(mu);
  return f;
}

// K = -df/dx by central differences of the kernel's force (same history, the trial state)
Eigen::Matrix3d fd_stiffness(const ContactNodeParams& par, const ContactFriction& fr, const ContactPlane& pl,
                             const ContactNodeHistory& h, const Eigen::Vector3d& x, double step,
                             bool extended = false) {
  Eigen::Matrix3d k;
  for (int c = 0; c < 3; ++c) {
    Eigen::Vector3d xp = x, xm = x;
    xp(c) += step;
    xm(c) -= step;
    k.col(c) = -(contact_node(par, fr, pl, h, xp, extended).force_n - contact_node(par, fr, pl, h, xm, extended).force_n) /
               (2.0 * step);
  }
  return k;
}

struct KernelCase {
  const char* name;
  FrictionBound bound;
  double tangential_offset_m;  // of the node from its anchor along t1 + 0.5 t2
  bool sliding;
};

// ctest lists a parameter by this, not by its bytes
void PrintTo(const KernelCase& c, std::ostream* os) { *os << c.name; }

class ContactKernelFd : public ::testing::TestWithParam<KernelCase> {};

// The tangent of eq. (2) against central differences of the force in four regimes: sticking
// and sliding, with the Coulomb limit at the current F_n (exact, unsymmetric when sliding) and
// at the frozen bound (symmetric). mu_slide falls with speed (pseudo time step 0.01 s), so the
// d mu / d v term is exercised too. Tolerance 1e-6 relative to |K|: central differences with
// h = 1e-8 m have truncation error ~h^2 |f'''| (the force is piecewise smooth away from the
// stick/slip and contact boundaries, which the states keep clear of) and round-off
// ~eps |f| / h = 1e-16 * 1e2 N / 1e-8 m = 1e-6 N/m against |K| ~ 1e6 N/m.
TEST_P(ContactKernelFd, TangentMatchesFiniteDifferences) {
  const KernelCase& kc = GetParam();
  const ftire::FrictionLaw law(friction_table(1.1, {0.0, 0.05, 0.2}, {1.0, 0.9, 0.8}));
  const ContactNodeParams par{1e6, 3e5, 1e-4};
  const ContactFriction fr{FrictionModel::kCoulomb, &law, kc.bound, 0.01};
  const ContactPlane pl = tilted_plane();
  ContactNodeHistory h;
  h.multiplier_n = 20.0;
  h.anchor = pl.point;
  h.friction_bound_n = 80.0;  // near, not equal, the F_n of the state (the frozen case)
  const Eigen::Vector3d dir = (pl.t1 + 0.5 * pl.t2).normalized();
  // penetration 0.1 mm: F_n = 20 + 1e6 * 1e-4 = 120 N
  const Eigen::Vector3d x = pl.point - 1e-4 * pl.normal + kc.tangential_offset_m * dir;
  const ContactNodeResult r = contact_node(par, fr, pl, h, x);
  ASSERT_TRUE(r.active);
  EXPECT_EQ(r.sliding, kc.sliding);
  EXPECT_NEAR(r.normal_force_n, 120.0, 1e-9);
  const Eigen::Matrix3d k_fd = fd_stiffness(par, fr, pl, h, x, 1e-8);
  EXPECT_LE((r.stiffness_n_m - k_fd).norm(), 1e-6 * r.stiffness_n_m.norm())
      << "analytic\n" << r.stiffness_n_m << "\nfinite differences\n" << k_fd;
  if (kc.bound == FrictionBound::kFrozen) {
    EXPECT_LE((r.stiffness_n_m - r.stiffness_n_m.transpose()).norm(), 1e-12 * r.stiffness_n_m.norm())
        << "the frozen bound must give a symmetric tangent";
  }
}

// stick: |k_t s| = 3e5 * 1e-4 = 30 N < 1.1 F_b; slide: 3e5 * 1e-3 = 300 N > 1.1 * 120 N
INSTANTIATE_TEST_SUITE_P(Regimes, ContactKernelFd,
                         ::testing::Values(KernelCase{"StickCurrent", FrictionBound::kCurrent, 1e-4, false},
                                           KernelCase{"SlideCurrent", FrictionBound::kCurrent, 1e-3, true},
                                           KernelCase{"StickFrozen", FrictionBound::kFrozen, 1e-4, false},
                                           KernelCase{"SlideFrozen", FrictionBound::kFrozen, 1e-3, true}),
                         [](const auto& info) { return std::string(info.param.name); });

// Above the plane (and with no multiplier) the node feels nothing, and its stiffness is zero.
TEST(ContactKernel, NodeAboveTheRoadIsFree) {
  const ftire::FrictionLaw law(ContactOptions::default_friction(1.0));
  const ContactNodeParams par{1e6, 3e5, 1e-4};
  const ContactFriction fr{FrictionModel::kCoulomb, &law, FrictionBound::kCurrent, 1.0};
  const ContactPlane pl = tilted_plane();
  const ContactNodeResult r = contact_node(par, fr, pl, ContactNodeHistory{}, pl.point + 1e-6 * pl.normal);
  EXPECT_FALSE(r.active);
  EXPECT_NEAR(r.gap_m, 1e-6, 1e-15);
  EXPECT_EQ(r.force_n, Eigen::Vector3d::Zero());
  EXPECT_EQ(r.stiffness_n_m, Eigen::Matrix3d::Zero());
}

// The frozen bound is capped at the current normal force: F_b,eff = min(F_b, F_n). A sliding
// node with F_b = 200 N raised out of the plane in steps of 1 um carries mu min(F_b, F_n), so
// its friction force falls to 0 with F_n instead of dropping from mu F_b to 0 at lift-off (a
// jump of 180 N that Newton cannot converge across: the camber-flat case stalled there). Each
// step changes F_n by k_n 1 um = 1 N, so no step may change |f_t| by more than mu 1 N; the
// force itself is exact to round-off. In the capped range K leaves out dF_b/dF_n (it stays
// symmetric), so only its response to tangential motion is checked against central differences
// (1e-6 of |K|, as in TangentMatchesFiniteDifferences).
TEST(ContactKernel, AFrozenBoundAboveTheCurrentNormalForceIsCappedSoLiftOffIsContinuous) {
  const ftire::FrictionLaw law(friction_table(1.0, {0.0}, {0.9}));
  const ContactNodeParams par{1e6, 3e5, 1e-4};
  const ContactFriction fr{FrictionModel::kCoulomb, &law, FrictionBound::kFrozen, 0.01};
  const ContactPlane pl = tilted_plane();
  ContactNodeHistory h;
  h.anchor = pl.point;
  h.friction_bound_n = 200.0;
  const Eigen::Vector3d dir = (pl.t1 + 0.5 * pl.t2).normalized();
  const Eigen::Vector3d slid = 2e-3 * dir;  // trial force 600 N: sliding throughout
  double previous = -1.0, largest_change = 0.0;
  for (int um = 300; um >= -2; --um) {
    const ContactNodeResult r = contact_node(par, fr, pl, h, pl.point - 1e-6 * um * pl.normal + slid);
    const double ft = (r.force_n - r.force_n.dot(pl.normal) * pl.normal).norm();
    if (um > 0) {
      ASSERT_TRUE(r.active) << um;
      ASSERT_TRUE(r.sliding) << um;
      EXPECT_NEAR(ft, 0.9 * std::min(200.0, r.normal_force_n), 1e-9) << um << " um";
    } else if (um < 0) {  // (at 0 the gap is round-off)
      EXPECT_FALSE(r.active) << um;
      EXPECT_EQ(ft, 0.0);
    }
    if (previous >= 0.0) largest_change = std::max(largest_change, std::abs(ft - previous));
    previous = ft;
  }
  EXPECT_LE(largest_change, 0.9 * 1.0 + 1e-9);
  // the capped range: F_n = 100 N < F_b
  const Eigen::Vector3d x = pl.point - 1e-4 * pl.normal + slid;
  const ContactNodeResult r = contact_node(par, fr, pl, h, x);
  ASSERT_NEAR(r.normal_force_n, 100.0, 1e-9);
  const Eigen::Matrix3d k_fd = fd_stiffness(par, fr, pl, h, x, 1e-8);
  for (const Eigen::Vector3d& t : {pl.t1, pl.t2})
    EXPECT_LE((r.stiffness_n_m * t - k_fd * t).norm(), 1e-6 * r.stiffness_n_m.norm())
        << "analytic\n" << r.stiffness_n_m << "\nfinite differences\n" << k_fd;
  EXPECT_LE((r.stiffness_n_m - r.stiffness_n_m.transpose()).norm(), 1e-12 * r.stiffness_n_m.norm());
}

// What RoadContact differences on tilted planes (contact.cpp): the kernel with the frozen bound
// held (cap_bound = false, F_b at its capped value) and continued past lift-off (extended).
// Its full finite-difference K must then equal the analytic (2), which leaves out dF_b/dF_n,
// in the capped range and for a node that barely touches (F_n = 0.1 N, below k_n h at the
// differencing step h = 1e-6 m used here): differenced through the cap or the lift-off, the
// same node shows the unsymmetric block mu k_n e n^T (the capped node) or loses its whole force
// on one side of the stencil (the barely touching one), and the symmetric part is indefinite,
// which is what stalled Newton where tread nodes touched down on a rounded cleat edge. The
// extended kernel past lift-off gives F_n = lambda - k_n g < 0, counted active, the friction at
// the held bound. Tolerance 1e-6 of |K| as in TangentMatchesFiniteDifferences (the force is
// linear in the normal direction here, so the larger step costs no truncation error).
TEST(ContactKernel, TheHeldAndExtendedKernelDifferencesToTheAnalyticTangent) {
  const ftire::FrictionLaw law(friction_table(1.0, {0.0}, {0.9}));
  const ContactNodeParams par{1e6, 3e5, 1e-4};
  const ContactFriction fr{FrictionModel::kCoulomb, &law, FrictionBound::kFrozen, 0.01};
  ContactFriction held = fr;
  held.cap_bound = false;
  const ContactPlane pl = tilted_plane();
  const Eigen::Vector3d slid = 2e-3 * (pl.t1 + 0.5 * pl.t2).normalized();  // sliding throughout
  const double h_fd = 1e-6;
  for (const double gap : {-1e-4, -1e-7}) {  // F_n = 100 N (capped: F_b = 200 N), F_n = 0.1 N
    ContactNodeHistory h;
    h.anchor = pl.point;
    h.friction_bound_n = 200.0;
    const Eigen::Vector3d x = pl.point + gap * pl.normal + slid;
    const ContactNodeResult r = contact_node(par, fr, pl, h, x);
    ASSERT_TRUE(r.active && r.sliding) << gap;
    ContactNodeHistory hh = h;
    hh.friction_bound_n = std::min(h.friction_bound_n, r.normal_force_n);
    const Eigen::Matrix3d k_held = fd_stiffness(par, held, pl, hh, x, h_fd, true);
    const Eigen::Matrix3d k_plain = fd_stiffness(par, fr, pl, h, x, h_fd);
    EXPECT_LE((k_held - r.stiffness_n_m).norm(), 1e-6 * r.stiffness_n_m.norm())
        << gap << "\nanalytic\n" << r.stiffness_n_m << "\nheld and extended\n" << k_held;
    const Eigen::Matrix3d sym = 0.5 * (k_plain + k_plain.transpose());
    EXPECT_LT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(sym).eigenvalues()(0), -1e3)
        << gap << ": the plain differences are expected indefinite here\n" << k_plain;
  }
  // past lift-off: the linear continuation, counted active
  ContactNodeHistory h;
  h.anchor = pl.point;
  h.friction_bound_n = 50.0;
  const ContactNodeResult off = contact_node(par, held, pl, h, pl.point + 1e-6 * pl.normal + slid, true);
  EXPECT_TRUE(off.active);
  EXPECT_NEAR(off.normal_force_n, -1.0, 1e-9);
  const double ft = (off.force_n - off.force_n.dot(pl.normal) * pl.normal).norm();
  EXPECT_NEAR(ft, 0.9 * 50.0, 1e-9);
  EXPECT_FALSE(contact_node(par, fr, pl, h, pl.point + 1e-6 * pl.normal + slid).active);
}

// A block pressed on the plane (F_n = 100 N) and pulled along t1 in steps of 1 um, each step
// committed: the friction force is -k_t s (stick) until k_t s exceeds mu_adh F_n = 120 N, then
// the block slides at mu_slide F_n = 90 N and stays sliding (kinetic friction below the
// adhesion limit, the memory flag). Exact up to round-off (1e-9 N), the switch within one step.
TEST(ContactKernel, BlockSticksThenSlidesAtTheAdhesionLimit) {
  const ftire::FrictionLaw law(friction_table(1.2, {0.0}, {0.9}));
  const double kt = 1e6, fn = 100.0;
  const ContactNodeParams par{1e6, kt, 1e-4};
  const ContactFriction fr{FrictionModel::kCoulomb, &law, FrictionBound::kCurrent, 1.0};
  ContactPlane pl;  // z = 0, t1 = x
  ContactNodeHistory h;
  const double depth = fn / par.normal_penalty_n_m;
  int first_slide = -1;
  for (int k = 1; k <= 300; ++k) {
    const double s = 1e-6 * k;
    const ContactNodeResult r = contact_node(par, fr, pl, h, Eigen::Vector3d(s, 0.0, -depth));
    ASSERT_TRUE(r.active);
    ASSERT_NEAR(r.normal_force_n, fn, 1e-9);
    const double ft = -r.force_n.x();
    EXPECT_NEAR(r.force_n.y(), 0.0, 1e-12);
    if (!r.sliding) {
      EXPECT_LT(first_slide, 0) << "the block stuck again at step " << k;
      EXPECT_NEAR(ft, kt * s, 1e-9);
      EXPECT_LE(ft, 1.2 * fn + 1e-9);
    } else {
      if (first_slide < 0) first_slide = k;
      EXPECT_NEAR(ft, 0.9 * fn, 1e-9);
    }
    h = r.history;
  }
  // k_t s = mu_adh F_n at s = 120 um: sticking through step 120, sliding from step 121
  EXPECT_EQ(first_slide, 121);
}

// The block pulled around a circle of radius 10 mm in 720 steps (0.5 deg), each step committed:
// once sliding, |f_t| = mu F_n and f_t opposes the block's motion relative to the road. The
// tolerance of 1 deg covers the lag of the anchor behind the block, mu F_n / k_t / R = 1e-3 rad,
// and the chord of a step against the tangent (a quarter step, 0.125 deg).
TEST(ContactKernel, CircularPullKeepsCoulombForceOppositeTheSlip) {
  const ftire::FrictionLaw law(ContactOptions::default_friction(1.0));
  const double kt = 1e7, fn = 100.0, radius = 0.01;
  const ContactNodeParams par{1e6, kt, 1e-4};
  const ContactFriction fr{FrictionModel::kCoulomb, &law, FrictionBound::kCurrent, 1.0};
  ContactPlane pl;
  ContactNodeHistory h;
  h.anchor = Eigen::Vector3d(radius, 0.0, 0.0);
  const double depth = fn / par.normal_penalty_n_m;
  Eigen::Vector3d x_prev(radius, 0.0, -depth);
  double worst_angle = 0.0, worst_magnitude = 0.0;
  const int n = 720;
  for (int k = 1; k <= 2 * n; ++k) {
    const double a = 2.0 * std::numbers::pi * k / n;
    const Eigen::Vector3d x(radius * std::cos(a), radius * std::sin(a), -depth);
    const ContactNodeResult r = contact_node(par, fr, pl, h, x);
    h = r.history;
    const Eigen::Vector3d v = x - x_prev;  // the block's motion over the step (the road is at rest)
    x_prev = x;
    if (k < n / 4) continue;  // let the sliding settle after the start
    ASSERT_TRUE(r.sliding) << "step " << k;
    const Eigen::Vector2d f(r.force_n.x(), r.force_n.y());
    const Eigen::Vector2d minus_v(-v.x(), -v.y());
    worst_magnitude = std::max(worst_magnitude, std::abs(f.norm() - fn) / fn);
    worst_angle = std::max(worst_angle, std::acos(std::clamp(f.dot(minus_v) / (f.norm() * minus_v.norm()), -1.0, 1.0)));
  }
  EXPECT_LT(worst_magnitude, 1e-12);
  EXPECT_LT(worst_angle, 1.0 * kDeg) << "worst angle " << worst_angle / kDeg << " deg";
}

// ---------------------------------------------------------------------------------------------
// the load cases on coarse meshes (each test a few seconds: 36-48 x 13-17, few steps)

struct TireSetup {
  TireDesign design;
  TireMesh mesh;
  std::unique_ptr<FeModel> model;
  InflatedState inflated;
};

// designs, meshes and inflated states are shared between tests (inflation is the slow part)
// grading: coarsest / finest circumferential spacing (1: uniform), finest at the contact point
const TireSetup& setup(const std::string& design_path, int n_circ, int n_mer, double pressure_pa = 0.0,
                       double grading = 1.0) {
  static std::map<std::tuple<std::string, int, int, double, double>, std::unique_ptr<TireSetup>> cache;
  auto key = std::make_tuple(design_path, n_circ, n_mer, pressure_pa, grading);
  auto it = cache.find(key);
  if (it != cache.end()) return *it->second;
  auto s = std::make_unique<TireSetup>();
  s->design = load_tire_design(design_path, kRoot + "/templates");
  MeshSettings ms = s->design.mesh;
  ms.n_circ = n_circ;
  ms.n_mer = n_mer;
  if (grading > 1.0) ms.grading = CircumferentialGrading{grading, 0.0, 30.0 * kDeg};
  s->mesh = build_mesh(s->design, ms);
  s->model = std::make_unique<FeModel>(s->design, s->mesh);
  InflationOptions io;
  io.pressure_pa = pressure_pa > 0.0 ? pressure_pa : s->design.operating.pressure_pa;
  const InflationSummary inf = inflate(*s->model, io, s->inflated);
  EXPECT_TRUE(inf.converged()) << inf.BriefReport();
  return *cache.emplace(key, std::move(s)).first->second;
}

const std::string kDefaultDesign = kRoot + "/designs/205_55R16/design.yaml";
const std::string kSymmetricDesign = kRoot + "/tests/data/fe/static/symmetric_205_55R16.yaml";

struct CaseRun {
  StaticSummary summary;
  std::vector<StaticStepState> states;
};

CaseRun run_case(const TireSetup& s, const StaticOptions& o) {
  CaseRun r;
  r.summary = static_load_case(s.design, *s.model, s.inflated, o,
                               [&](const StaticStepResult&, const StaticStepState& st) { r.states.push_back(st); });
  return r;
}

StaticOptions deflection_case(StaticCase c, double d, int steps) {
  StaticOptions o;
  o.load_case = c;
  o.deflection_m = d;
  o.steps = steps;
  return o;
}

// Equilibrium of the whole tire: the tire's push on the rim, summed from the elastic and gas
// forces on the rim nodes (an independent sum over the other side of the structure), equals the
// road's push on the tread nodes, forces and moments about the wheel centre. The gap is the
// Newton residual, |r| <= 1e-9 x (force scale ~1e4 N) ~ 1e-5 N, so 1e-6 relative is loose by
// some 100x and still fails for any force or moment lost between kernel, assembly and report.
// The same run checks the contact force against the pressure x tributary area, with the areas
// computed here from the mesh (quad area / tread nodes on the quad): exact up to round-off
// (1e-12 relative), since the normal force per node is F_n = p A_t by definition; what it
// catches is an inconsistent area or normal between kernel, contact and outputs.
TEST(FeStatic, FlatHubLoadBalancesRoadLoadAndPressureTimesAreaIsTheForce) {
  const TireSetup& s = setup(kDefaultDesign, 48, 17);
  const CaseRun run = run_case(s, deflection_case(StaticCase::kFlat, 0.012, 3));
  ASSERT_TRUE(run.summary.converged()) << run.summary.BriefReport();
  ASSERT_EQ(run.summary.steps.size(), 3u);
  std::vector<int> per_quad(s.mesh.quads.size(), 0);
  for (const auto& t : s.mesh.tread_nodes) ++per_quad[static_cast<size_t>(t.quad)];
  for (size_t k = 0; k < run.summary.steps.size(); ++k) {
    const StaticStepResult& r = run.summary.steps[k];
    const double f = r.force_n.norm();
    ASSERT_GT(r.force_n.z(), 100.0);
    EXPECT_LE((r.hub_force_n - r.force_n).norm(), 1e-6 * f) << "step " << k + 1;
    EXPECT_LE((r.hub_moment_nm - r.moment_nm).norm(), 1e-6 * f * run.summary.free_radius_m);
    // sum of p A_t over the tread nodes against the normal component of the road force
    const StaticStepState& st = run.states[k];
    double sum = 0.0, area = 0.0;
    for (size_t t = 0; t < s.mesh.tread_nodes.size(); ++t) {
      const int node = s.model->shell_node_count() + static_cast<int>(t);
      const double p = st.contact_pressure_pa.segment<3>(3 * node).norm();
      if (p == 0.0) continue;
      const auto q = static_cast<size_t>(s.mesh.tread_nodes[t].quad);
      const double a = s.mesh.quads[q].area_m2 / per_quad[q];
      sum += p * a;
      area += a;
    }
    EXPECT_NEAR(sum, r.force_w_n.z(), 1e-12 * r.force_w_n.z()) << "step " << k + 1;
    EXPECT_NEAR(area, r.contact_area_m2, 1e-12 * area);
    EXPECT_LE(r.max_penetration_m, 5e-5);
  }
  // the road moved up, the force grows with it
  EXPECT_LT(run.summary.steps[0].force_n.z(), run.summary.steps[1].force_n.z());
  EXPECT_LT(run.summary.steps[1].force_n.z(), run.summary.steps[2].force_n.z());
}

// The mirror-symmetric variant of the default design (belts at 0 deg) on a flat road: every
// lateral quantity vanishes by symmetry, so |Fy| and |Mx| stay below 1e-6 Fz (Mx over the free
// radius). What breaks the symmetry is round-off in assembly order and the Newton residual
// (~1e-5 N against Fz ~ 4e3 N, i.e. 1e-9), far below the bound; a kernel, placement or
// footprint measure with a lateral bias would exceed it by orders of magnitude.
TEST(FeStatic, SymmetricDesignOnFlatRoadHasNoLateralForceOrOverturningMoment) {
  const TireSetup& s = setup(kSymmetricDesign, 36, 13);
  const CaseRun run = run_case(s, deflection_case(StaticCase::kFlat, 0.010, 2));
  ASSERT_TRUE(run.summary.converged()) << run.summary.BriefReport();
  const StaticStepResult& r = run.summary.steps.back();
  ASSERT_GT(r.force_n.z(), 1000.0);
  EXPECT_LT(std::abs(r.force_n.y()), 1e-6 * r.force_n.z()) << "Fy " << r.force_n.y();
  EXPECT_LT(std::abs(r.moment_nm.x()), 1e-6 * r.force_n.z() * run.summary.free_radius_m) << "Mx " << r.moment_nm.x();
  std::printf("[ figures  ] symmetric design, flat, d = 10 mm: Fz = %.1f N, Fy = %.3g N, Mx = %.3g N m, Mz = %.3g N m\n",
              r.force_n.z(), r.force_n.y(), r.moment_nm.x(), r.moment_nm.z());
}

// The default design (belts at +-24 deg) on a flat road, for the record: Fy and Mz come only
// from what breaks the mirror symmetry (ply steer); the shell carries A16 = 0 of the belt pair
// and leaves out B and D16 (fetire/shell_elements.h), so they stay at round-off too.
TEST(FeStatic, DefaultDesignOnFlatRoadReportsFyAndMz) {
  const TireSetup& s = setup(kDefaultDesign, 36, 13);
  const CaseRun run = run_case(s, deflection_case(StaticCase::kFlat, 0.010, 2));
  ASSERT_TRUE(run.summary.converged()) << run.summary.BriefReport();
  const StaticStepResult& r = run.summary.steps.back();
  std::printf("[ figures  ] default design, flat, d = 10 mm: Fz = %.1f N, Fy = %.3g N, Mz = %.3g N m\n", r.force_n.z(),
              r.force_n.y(), r.moment_nm.z());
  EXPECT_LT(std::abs(r.force_n.y()), 1e-3 * r.force_n.z());
}

// Camber +4 deg (top of the wheel to -y) on the symmetric design. Signs: the road normal leans
// to +y in the C-axis system, n = (0, sin g, cos g), so the road's push has Fy ~ Fz tan g > 0;
// the leaning side (-y) is pressed harder, so the pressure centroid lies at y < 0 and the
// footprint's peak pressure is there; -4 deg mirrors all of it (equal |Fy| within the 1e-6
// of the symmetry test above, scaled by Fz).
TEST(FeStatic, CamberGivesLateralForceTowardsTheRoadNormalAndAsymmetricFootprint) {
  const TireSetup& s = setup(kSymmetricDesign, 36, 13);
  double fy[2], fz[2], yc[2];
  for (int side = 0; side < 2; ++side) {
    StaticOptions o = deflection_case(StaticCase::kCamberFlat, 0.010, 2);
    o.camber_rad = (side == 0 ? 4.0 : -4.0) * kDeg;
    const CaseRun run = run_case(s, o);
    ASSERT_TRUE(run.summary.converged()) << run.summary.BriefReport();
    const StaticStepResult& r = run.summary.steps.back();
    const StaticStepState& st = run.states.back();
    const Eigen::VectorXd x = s.model->positions(st.u);
    double sum = 0.0, moment = 0.0;
    for (int k = s.model->shell_node_count(); k < s.model->node_count(); ++k) {
      const double f = st.contact_force_n.segment<3>(3 * k).norm();
      sum += f;
      moment += f * st.pose.to_road(x.segment<3>(3 * k)).y();
    }
    fy[side] = r.force_n.y();
    fz[side] = r.force_n.z();
    yc[side] = moment / sum;
    std::printf("[ figures  ] camber %+.0f deg, d = 10 mm: Fy = %.1f N (W-axis %.1f N), Fz = %.1f N, Mx = %.2f N m, "
                "pressure centroid y = %.2f mm, footprint %.1f x %.1f mm\n",
                o.camber_rad / kDeg, r.force_n.y(), r.force_w_n.y(), r.force_n.z(), r.moment_nm.x(), 1e3 * yc[side],
                1e3 * r.footprint_length_m, 1e3 * r.footprint_width_m);
  }
  EXPECT_GT(fy[0], 0.0);
  EXPECT_LT(fy[1], 0.0);
  EXPECT_LT(yc[0], -1e-3) << "the leaning side carries more";
  EXPECT_GT(yc[1], 1e-3);
  EXPECT_NEAR(fy[0], -fy[1], 1e-6 * fz[0]);
  EXPECT_NEAR(fz[0], fz[1], 1e-6 * fz[0]);
}

// At equal small deflection (5 mm from first touch) a 20 x 10 mm cleat across the tread pushes
// less than the flat road: it meets the tread on a 20 mm band instead of the whole footprint.
// Both on the same graded mesh (finest spacing at the contact), so that tread nodes lie over
// the cleat's top. An ordering, not a tolerance.
TEST(FeStatic, CleatGivesLessForceThanFlatRoadAtEqualDeflection) {
  const TireSetup& s = setup(kDefaultDesign, 36, 13, 0.0, 3.0);
  const CaseRun flat = run_case(s, deflection_case(StaticCase::kFlat, 0.005, 2));
  StaticOptions o = deflection_case(StaticCase::kCleatTransversal, 0.005, 2);
  o.cleat = ftire::parse_cleat_spec("20x10:profile=round:edge=3mm");
  const CaseRun cleat = run_case(s, o);
  ASSERT_TRUE(flat.summary.converged()) << flat.summary.BriefReport();
  ASSERT_TRUE(cleat.summary.converged()) << cleat.summary.BriefReport();
  const double f_flat = flat.summary.steps.back().force_n.z(), f_cleat = cleat.summary.steps.back().force_n.z();
  std::printf("[ figures  ] d = 5 mm: Fz flat %.1f N, transversal cleat 20 x 10 mm %.1f N\n", f_flat, f_cleat);
  EXPECT_GT(f_cleat, 0.0);
  EXPECT_LT(f_cleat, f_flat);
}

// A cleat between the tread nodes of a coarse mesh cannot be felt: that is bad input, found
// before any solve (the uniform 36-node mesh has 27 mm between tread nodes at the contact).
TEST(FeStatic, CleatNarrowerThanTheTreadNodeSpacingIsInvalidInput) {
  const TireSetup& s = setup(kDefaultDesign, 36, 13);
  StaticOptions o = deflection_case(StaticCase::kCleatTransversal, 0.005, 2);
  o.cleat = ftire::parse_cleat_spec("10x10");
  const CaseRun run = run_case(s, o);
  EXPECT_FALSE(run.summary.converged());
  EXPECT_TRUE(run.summary.invalid_input);
  EXPECT_NE(run.summary.message.find("falls between the tread nodes"), std::string::npos) << run.summary.message;
}

// Vertical stiffness rises with pressure: the pressure carries most of the load, through the
// footprint area it acts on. dFz/dd at 10 mm (backward difference over the last of 2 steps) at
// 1.8 and 2.8 bar; an ordering, with the figures printed.
TEST(FeStatic, VerticalStiffnessRisesWithPressure) {
  double k[2];
  const double p[2] = {1.8e5, 2.8e5};
  for (int i = 0; i < 2; ++i) {
    const TireSetup& s = setup(kDefaultDesign, 36, 13, p[i]);
    const CaseRun run = run_case(s, deflection_case(StaticCase::kFlat, 0.010, 2));
    ASSERT_TRUE(run.summary.converged()) << run.summary.BriefReport();
    k[i] = run.summary.vertical_stiffness_n_m();
    std::printf("[ figures  ] %.1f bar: Fz(10 mm) = %.1f N, dFz/dd = %.1f N/mm\n", p[i] * 1e-5,
                run.summary.steps.back().force_n.z(), 1e-3 * k[i]);
  }
  EXPECT_GT(k[1], k[0]);
}

// Load control reaches its target within load_tolerance (1e-4 relative, the secant's stopping
// rule), and the hub load still balances the road load.
TEST(FeStatic, LoadControlReachesTheTargetForce) {
  const TireSetup& s = setup(kDefaultDesign, 36, 13);
  StaticOptions o;
  o.load_n = 3000.0;
  o.steps = 3;
  const CaseRun run = run_case(s, o);
  ASSERT_TRUE(run.summary.converged()) << run.summary.BriefReport();
  const StaticStepResult& r = run.summary.steps.back();
  EXPECT_NEAR(r.force_n.z(), 3000.0, 1e-4 * 3000.0);
  EXPECT_LE((r.hub_force_n - r.force_n).norm(), 1e-6 * r.force_n.norm());
  EXPECT_GT(r.deflection_m, 0.0);
}

// Deflection past the rim flange is bad input (the road would hit the rim), found before any
// solve; so are contradictory options.
TEST(FeStatic, DeflectionPastTheRimFlangeAndContradictoryOptionsAreInvalid) {
  const TireSetup& s = setup(kDefaultDesign, 36, 13);
  const CaseRun run = run_case(s, deflection_case(StaticCase::kFlat, 0.2, 2));
  EXPECT_TRUE(run.summary.invalid_input);
  EXPECT_NE(run.summary.message.find("past the rim flange"), std::string::npos) << run.summary.message;
  // the flange top: bead seat radius + flange height; the free radius is the inflated tread's
  const double flange = 0.5 * s.design.rim.bead_seat_diameter_m + s.design.rim.flange_height_m;
  EXPECT_NEAR(run.summary.max_deflection_m, run.summary.free_radius_m - flange, 1e-12);
  EXPECT_TRUE(run.summary.steps.empty());

  StaticOptions o = deflection_case(StaticCase::kFlat, 0.01, 2);
  o.load_n = 1000.0;
  EXPECT_NE(o.Validate().find("exactly one"), std::string::npos);
  o = deflection_case(StaticCase::kFlat, 0.01, 2);
  o.camber_rad = 2.0 * kDeg;
  EXPECT_NE(o.Validate().find("camber_rad"), std::string::npos);
  o = deflection_case(StaticCase::kFlat, 0.01, 2);
  o.cleat = ftire::parse_cleat_spec("20x10");
  EXPECT_NE(o.Validate().find("cleat"), std::string::npos);
  o = deflection_case(StaticCase::kCleatTransversal, 0.01, 2);
  EXPECT_NE(o.Validate().find("cleat must be set"), std::string::npos);
  EXPECT_EQ(deflection_case(StaticCase::kTorsion, 0.01, 2).Validate(), "");
  for (StaticCase c : {StaticCase::kFlat, StaticCase::kCleatTransversal, StaticCase::kCleatLongitudinal,
                       StaticCase::kCamberFlat, StaticCase::kCamberCleat, StaticCase::kLateral,
                       StaticCase::kLongitudinal, StaticCase::kTorsion})
    EXPECT_EQ(parse_static_case(to_string(c)), c);
  EXPECT_FALSE(parse_static_case("flat "));
}

// Longitudinal and lateral stiffness of the default design: the road moved by 2 mm (1 step)
// at high friction from the loaded state (the nominal load). The figures: cx = Fx / s,
// cy = Fy / s and their ratio, which the issue expects at 1.5-3 for passenger tires (the tread
// band is much stiffer in its own plane than the sidewalls are in lateral bending). Asserted:
// both positive (the force follows the road) and cx > cy; the range is reported, not tuned:
// this 36 x 13 mesh gives about 1.05, its 11 rows from bead to bead being stiff in lateral
// bending; the default 72 x 25 mesh gives about 2.0 (fetire-calc static --case lateral /
// longitudinal, docs/fetire-static.md). The torsion case runs from the same load: Mz follows
// the turn.
TEST(FeStatic, LongitudinalLateralAndTorsionalStiffnessOfTheDefaultDesign) {
  const TireSetup& s = setup(kDefaultDesign, 36, 13);
  double c[3];
  const StaticCase cases[3] = {StaticCase::kLongitudinal, StaticCase::kLateral, StaticCase::kTorsion};
  for (int i = 0; i < 3; ++i) {
    StaticOptions o;
    o.load_case = cases[i];
    o.load_n = s.design.operating.load_n;
    o.steps = 2;
    o.travel = cases[i] == StaticCase::kTorsion ? 1.0 * kDeg : 0.002;
    o.tangential_steps = 1;
    const CaseRun run = run_case(s, o);
    ASSERT_TRUE(run.summary.converged()) << run.summary.BriefReport();
    const StaticStepResult& r = run.summary.steps.back();
    ASSERT_TRUE(r.tangential);
    c[i] = i == 0 ? r.force_n.x() / r.displacement_m : i == 1 ? r.force_n.y() / r.displacement_m
                                                              : r.moment_nm.z() / r.rotation_rad;
    EXPECT_LE((r.hub_force_n - r.force_n).norm(), 1e-6 * r.force_n.norm());
  }
  std::printf("[ figures  ] default design, 36 x 13, Fz = %.0f N: cx = %.1f N/mm, cy = %.1f N/mm, cx / cy = %.2f, "
              "c_psi = %.1f N m/deg\n",
              s.design.operating.load_n, 1e-3 * c[0], 1e-3 * c[1], c[0] / c[1], c[2] * kDeg);
  EXPECT_GT(c[0], 0.0);
  EXPECT_GT(c[1], 0.0);
  EXPECT_GT(c[2], 0.0);
  EXPECT_GT(c[0], c[1]);
}

// Uzawa: with a soft penalty (k_n = 1 x the tread column, so the pure penalty would let the road
// sink in by about half the tread's compression) the augmentations must bring the largest
// penetration below a 5 um tolerance, and the force must come out as with the stiff default
// penalty (within 1 %: the remaining penetration, 5 um against 10 mm of deflection, and the
// different friction path of the footprint's edge nodes).
TEST(FeStatic, UzawaUpdatesEnforceThePenetrationTolerance) {
  const TireSetup& s = setup(kDefaultDesign, 36, 13);
  StaticOptions soft = deflection_case(StaticCase::kFlat, 0.010, 2);
  soft.contact.penalty_factor = 1.0;
  soft.contact.penetration_tolerance_m = 5e-6;
  soft.contact.max_augmentations = 30;
  const CaseRun a = run_case(s, soft);
  const CaseRun b = run_case(s, deflection_case(StaticCase::kFlat, 0.010, 2));
  ASSERT_TRUE(a.summary.converged()) << a.summary.BriefReport();
  ASSERT_TRUE(b.summary.converged()) << b.summary.BriefReport();
  const StaticStepResult& ra = a.summary.steps.back();
  EXPECT_LE(ra.max_penetration_m, 5e-6);
  EXPECT_GT(ra.augmentations, 0);
  EXPECT_NEAR(ra.force_n.z(), b.summary.steps.back().force_n.z(), 0.01 * b.summary.steps.back().force_n.z());
  std::printf("[ figures  ] soft penalty + Uzawa: Fz = %.1f N after %d updates (max penetration %.2g um); stiff "
              "penalty: Fz = %.1f N\n",
              ra.force_n.z(), ra.augmentations, 1e6 * ra.max_penetration_m, b.summary.steps.back().force_n.z());
}

}  // namespace

namespace {

// Circumferential refinement near the contact patch (mesh.grading: spacing 3 times finer at the
// contact point than at the top, over +-30 deg) must converge, and must pay: F_z at 15 mm on
// graded meshes of 36, 72 and 144 nodes around (13 rows, 3 steps). The differences must shrink
// by more than half per halving of the spacing, i.e. better than first order: the shell and the
// tread coupling are second order in the element size, and the footprint's edge cutting through
// the elements costs about half an order (measured 2026-12-17: ratio 2.75, order 1.46, the same
// on uniform meshes: 48 -> 96 -> 192 nodes, order 1.6). And at equal node count the graded mesh
// must lie nearer the fine uniform mesh (144) than the uniform one does (measured: 72 nodes,
// 72 N against 134 N, on F_z near 4.8 kN).
TEST(FeStatic, CircumferentialRefinementNearThePatchConverges) {
  auto fz = [&](int n_circ, double grading) {
    const TireSetup& s = setup(kDefaultDesign, n_circ, 13, 0.0, grading);
    const CaseRun run = run_case(s, deflection_case(StaticCase::kFlat, 0.015, 3));
    EXPECT_TRUE(run.summary.converged()) << n_circ << " nodes, grading " << grading << ": "
                                         << run.summary.BriefReport();
    return run.summary.steps.empty() ? 0.0 : run.summary.steps.back().force_n.z();
  };
  const double g36 = fz(36, 3.0), g72 = fz(72, 3.0), g144 = fz(144, 3.0);
  const double u72 = fz(72, 1.0), u144 = fz(144, 1.0);
  std::printf("[ figures  ] F_z at 15 mm, 13 rows: graded 36 / 72 / 144 nodes %.1f / %.1f / %.1f N, "
              "uniform 72 / 144 %.1f / %.1f N\n",
              g36, g72, g144, u72, u144);
  const double d1 = g36 - g72, d2 = g72 - g144;
  EXPECT_GT(d1 * d2, 0.0);  // monotone
  EXPECT_LT(std::abs(d2), 0.5 * std::abs(d1));
  EXPECT_LT(std::abs(g72 - u144), std::abs(u72 - u144));
}

}  // namespace

// Rounded cleat edges under the tread nodes. On 36 x 13 the tread nodes next to the contact
// point lie 13.8 mm from it, on the arc of a 40 mm cleat rounded with 8 or 10 mm (the arc starts
// at 12 or 10 mm, so they touch down on it, 13 or 22 deg from its top). Before the finite-difference
// tangent of tilted planes held the friction bound and continued the force past lift-off
// (contact.cpp) both failed in the first load step (Newton stalled at |r| = 0.6-89 N, 6
// cutbacks); now both reach 3000 N in 5 load-controlled steps (measured 241 and 533 Newton
// iterations, about 1.5 s each). Checked: convergence, the load, global equilibrium (1e-6
// relative, as in FlatHubLoadBalancesRoadLoad...), and that the rounded bar, whose flat top is
// narrower (16 or 20 mm against 40), needs more deflection than the rectangular one for the same
// force. The 5 mm round edge of the default mesh's 20 x 20 mm cleat (the nodes at 7.2 mm, on the
// arc from 5 mm) converges the same way (docs/fetire-static.md, "Cleat edges").
TEST(FeStatic, TreadNodesTouchingDownOnARoundedCleatEdgeConverge) {
  const TireSetup& s = setup(kDefaultDesign, 36, 13);
  auto run_cleat = [&](const std::string& spec) {
    StaticOptions o;
    o.load_case = StaticCase::kCleatTransversal;
    o.cleat = ftire::parse_cleat_spec(spec);
    o.load_n = 3000.0;
    o.steps = 5;
    return run_case(s, o);
  };
  const CaseRun rect = run_cleat("40x20");
  ASSERT_TRUE(rect.summary.converged()) << rect.summary.BriefReport();
  for (const char* spec : {"40x20:profile=round:edge=8mm", "40x20:profile=round:edge=10mm"}) {
    const CaseRun run = run_cleat(spec);
    ASSERT_TRUE(run.summary.converged()) << spec << ": " << run.summary.BriefReport();
    const StaticStepResult& r = run.summary.steps.back();
    EXPECT_NEAR(r.force_n.z(), 3000.0, 1e-4 * 3000.0) << spec;
    EXPECT_LE((r.hub_force_n - r.force_n).norm(), 1e-6 * r.force_n.norm()) << spec;
    EXPECT_GT(r.deflection_m, rect.summary.steps.back().deflection_m) << spec;
    std::printf("[ figures  ] %s: d = %.2f mm at %.0f N (rectangular: %.2f mm), %d Newton iterations\n", spec,
                1e3 * r.deflection_m, r.force_n.z(), 1e3 * rect.summary.steps.back().deflection_m,
                run.summary.newton_iterations);
  }
}

// The mesh criterion for the static cases: F_z at the nominal deflection changes less
// than 3 % from the default mesh (72 x 25) to one twice as fine in both directions (144 x 49).
// The nominal deflection is the default mesh's at the design's nominal load (load control);
// the fine mesh is pushed to that deflection. Both in 6 steps (friction makes the path matter a
// little). Measured 2026-12-18 with the turn-weighted rows (fetire/mesh.h): 4825.0 N at
// 18.86 mm against 4712.0 N, -2.34 %; with rows by length alone it was -3.01 %, the side wall
// one segment. About 40 s (the fine mesh: 51 408 DOF).
TEST(FeStatic, NominalDeflectionForceChangesLessThanThreePercentOnTheMeshTwiceAsFine) {
  const TireSetup& coarse = setup(kDefaultDesign, 72, 25);
  ASSERT_EQ(coarse.design.mesh.n_circ, 72);
  ASSERT_EQ(coarse.design.mesh.n_mer, 25);
  StaticOptions o;
  o.load_n = coarse.design.operating.load_n;
  o.steps = 6;
  const CaseRun nominal = run_case(coarse, o);
  ASSERT_TRUE(nominal.summary.converged()) << nominal.summary.BriefReport();
  const StaticStepResult& c = nominal.summary.steps.back();
  const TireSetup& fine = setup(kDefaultDesign, 144, 49);
  const CaseRun refined = run_case(fine, deflection_case(StaticCase::kFlat, c.deflection_m, 6));
  ASSERT_TRUE(refined.summary.converged()) << refined.summary.BriefReport();
  const StaticStepResult& f = refined.summary.steps.back();
  const double change = f.force_n.z() / c.force_n.z() - 1.0;
  std::printf("[ figures  ] F_z at %.2f mm: 72 x 25 (%d DOF) %.1f N, 144 x 49 (%d DOF) %.1f N, %+.2f %%\n",
              1e3 * c.deflection_m, coarse.model->dof(), c.force_n.z(), fine.model->dof(), f.force_n.z(),
              100.0 * change);
  EXPECT_LT(std::abs(change), 0.03);
}

// NewtonOptions::reuse_factorization (the static solver's default) changes how each Newton step
// is solved, not the equations: with and without it a flat and a lateral case must reach the
// same forces. Both runs stop at the same residual tolerance (1e-7 of the force scale) and the
// same contact tolerances, so they can differ by what these leave open: friction makes the
// equilibrium path dependent, and a different iterate sequence may settle a stick/slip node
// elsewhere inside its tolerance. 1e-5 relative bounds that, 1e2 above the largest deviation
// measured on the default mesh (none visible to 1e-4 N on 5.3 kN over 10 flat and 14 lateral
// steps); a wrong CG step (a stale factor taken as the tangent) would show as non-convergence
// or as forces off at the per-cent level.
TEST(FeStatic, ReusedFactorizationsLeaveTheForcesUnchanged) {
  const TireSetup& s = setup(kDefaultDesign, 48, 17);
  for (StaticCase c : {StaticCase::kFlat, StaticCase::kLateral}) {
    std::vector<Eigen::Vector3d> forces[2];
    int factorizations[2] = {0, 0};
    for (int reuse = 0; reuse < 2; ++reuse) {
      StaticOptions o = deflection_case(c, 0.015, 3);
      if (c == StaticCase::kLateral) {
        o.travel = 0.004;
        o.tangential_steps = 3;
      }
      o.newton.reuse_factorization = reuse == 1;
      const CaseRun run = run_case(s, o);
      ASSERT_TRUE(run.summary.converged()) << run.summary.BriefReport();
      for (const auto& st : run.summary.steps) forces[reuse].push_back(st.force_n);
      factorizations[reuse] = run.summary.factorizations;
    }
    ASSERT_EQ(forces[0].size(), forces[1].size());
    for (size_t k = 0; k < forces[0].size(); ++k)
      EXPECT_LE((forces[1][k] - forces[0][k]).norm(), 1e-5 * forces[0][k].norm())
          << to_string(c) << " step " << k + 1;
    EXPECT_LT(factorizations[1], factorizations[0]) << to_string(c);
    std::printf("%s: %d factorizations exact, %d with reuse\n", to_string(c), factorizations[0], factorizations[1]);
  }
}

// static_load_cases_from_one_loading runs the vertical stage that lateral, longitudinal and
// torsion share once and branches from its loaded state. Each branch must give what its own
// run gives: the vertical steps identical (the same solves), the tangential steps within the
// tolerance of ReusedFactorizationsLeaveTheForcesUnchanged (1e-5 relative), since only the
// factorization CG starts from differs (the previous branch's instead of the vertical stage's).
// A load-controlled loading, as fetire-calc runs it.
TEST(FeStatic, TangentialCasesFromOneLoadingMatchTheirOwnRuns) {
  const TireSetup& s = setup(kDefaultDesign, 48, 17);
  StaticOptions loading;
  loading.load_n = 3000.0;
  loading.steps = 3;
  const std::vector<TangentialBranch> branches{{StaticCase::kLateral, 0.002, 2},
                                               {StaticCase::kLongitudinal, 0.002, 2},
                                               {StaticCase::kTorsion, 0.01, 2}};
  const std::vector<StaticSummary> shared = static_load_cases_from_one_loading(s.design, *s.model, s.inflated, loading, branches);
  ASSERT_EQ(shared.size(), branches.size());
  for (size_t i = 0; i < branches.size(); ++i) {
    StaticOptions own = loading;
    own.load_case = branches[i].load_case;
    own.travel = branches[i].travel;
    own.tangential_steps = branches[i].tangential_steps;
    const StaticSummary alone = run_case(s, own).summary;
    const std::string name = to_string(branches[i].load_case);
    ASSERT_TRUE(alone.converged()) << alone.BriefReport();
    ASSERT_TRUE(shared[i].converged()) << shared[i].BriefReport();
    EXPECT_EQ(shared[i].load_case, branches[i].load_case);
    ASSERT_EQ(shared[i].steps.size(), alone.steps.size()) << name;
    for (size_t k = 0; k < alone.steps.size(); ++k) {
      const StaticStepResult &a = alone.steps[k], &b = shared[i].steps[k];
      EXPECT_EQ(b.tangential, a.tangential);
      if (!a.tangential) {
        EXPECT_EQ(b.force_n, a.force_n) << name << " vertical step " << k + 1;
        EXPECT_EQ(b.deflection_m, a.deflection_m);
      } else {
        EXPECT_LE((b.force_n - a.force_n).norm(), 1e-5 * a.force_n.norm()) << name << " step " << k + 1;
        EXPECT_LE((b.moment_nm - a.moment_nm).norm(), 1e-5 * a.moment_nm.norm() + 1e-6) << name << " step " << k + 1;
        EXPECT_EQ(b.displacement_m, a.displacement_m);
        EXPECT_EQ(b.rotation_rad, a.rotation_rad);
      }
    }
  }
  // a branch that is no tangential case is bad input for that branch alone
  const std::vector<StaticSummary> bad = static_load_cases_from_one_loading(
      s.design, *s.model, s.inflated, loading, {{StaticCase::kLateral, 0.001, 1}, {StaticCase::kFlat, 0.0, 1}});
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_TRUE(bad[0].converged());
  EXPECT_TRUE(bad[1].invalid_input);
}

// A cleat with 2 mm chamfers (trapezoid 20 x 10 mm, top 16 mm) on the default mesh, whose two
// tread rows nearest the contact land 7.2 mm either side of the cleat's centre line, 0.8 mm
// inside the chamfers. With the tangent plane sampled over 1 mm there (the default spacing) the
// plane tilted the plateau under those rows and lowered it by up to 0.8 mm, and the first step
// failed after 6 cutbacks; the static case now takes the spacing at most edge / 10 (0.2 mm).
// Asserted: it converges, and halving the spacing again leaves Fz unchanged (1e-6: both planes
// are the plateau's own under those rows, so what is left is the Newton tolerance), which a
// spacing that still reached the chamfer would not.
TEST(FeStatic, AChamferedCleatIsResolvedAndConvergesWithThePlaneSpacing) {
  const TireSetup& s = setup(kDefaultDesign, 72, 25);
  StaticOptions o = deflection_case(StaticCase::kCleatTransversal, 0.010, 4);
  o.cleat = ftire::parse_cleat_spec("20x10:profile=trapezoid:edge=2mm");
  const CaseRun coarse = run_case(s, o);
  ASSERT_TRUE(coarse.summary.converged()) << coarse.summary.BriefReport();
  o.contact.plane_spacing_m = 0.1e-3;
  const CaseRun fine = run_case(s, o);
  ASSERT_TRUE(fine.summary.converged()) << fine.summary.BriefReport();
  ASSERT_EQ(coarse.summary.steps.size(), fine.summary.steps.size());
  for (size_t k = 0; k < fine.summary.steps.size(); ++k) {
    const double a = coarse.summary.steps[k].force_n.z(), b = fine.summary.steps[k].force_n.z();
    std::printf("[ figures  ] step %zu: Fz %.2f N (spacing 0.2 mm), %.2f N (0.1 mm)\n", k + 1, a, b);
    EXPECT_NEAR(a / b, 1.0, 1e-6) << "step " << k + 1;
  }
}
