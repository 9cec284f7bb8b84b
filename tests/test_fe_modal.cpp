// FETire/modal (fetire/modal_analysis.h) on the shipped default design: the named modes of the
// inflated tire on a fixed rim against the frequency bands of passenger-tire modal tests, and
// the modal damping ratio of the modal strain energy method against the energy a damping matrix
// dissipates per cycle of the mode.
#include <gtest/gtest.h>

#include <Eigen/SparseCore>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>

#include "fetire/cavity.h"
#include "fetire/fe_model.h"
#include "fetire/inflation.h"
#include "fetire/mesh.h"
#include "fetire/modal_analysis.h"
#include "fetire/sparse_solver.h"
#include "fetire/tire_design.h"

namespace {

using Eigen::VectorXd;
using fetire::FeModel;
using fetire::InflatedState;
using fetire::MeshSettings;
using fetire::TireDesign;
using fetire::TireMesh;
using fetire::Triplets;

constexpr double kPi = std::numbers::pi;
const std::string kRoot = FTIRE_SOURCE_DIR;

const TireDesign& design_205() {
  static const TireDesign d = fetire::load_tire_design(kRoot + "/designs/205_55R16/design.yaml");
  return d;
}

InflatedState inflated(const FeModel& model, double pressure_pa) {
  fetire::InflationOptions o;
  o.pressure_pa = pressure_pa;
  InflatedState s;
  const auto summary = fetire::inflate(model, o, s);
  EXPECT_TRUE(summary.converged()) << summary.BriefReport();
  return s;
}

// the modes that carry a name, by name
std::map<std::string, fetire::TireMode> by_name(const fetire::ModalAnalysisResult& r) {
  std::map<std::string, fetire::TireMode> named;
  for (const auto& m : r.modes)
    if (!m.name.empty()) named.emplace(m.name, m);
  return named;
}

// phi^T A phi for a lower-triangle sparse A
double quadratic_form(const fetire::SparseMatrix& lower, const VectorXd& phi) {
  return phi.dot(lower.selfadjointView<Eigen::Lower>() * phi);
}


// The default design on an n_circ x n_mer mesh, optionally graded around (a factor 2 within
// +-0.5 rad of the contact point).
std::unique_ptr<FeModel> model_on(int n_circ, int n_mer, bool graded = false) {
  const TireDesign& d = design_205();
  MeshSettings ms = d.mesh;
  ms.n_circ = n_circ;
  ms.n_mer = n_mer;
  if (graded) ms.grading = fetire::CircumferentialGrading{2.0, 0.0, 0.5};
  return std::make_unique<FeModel>(d, fetire::build_mesh(d, ms));
}

// The default design on a 36 x 13 mesh (2.5k DOF), inflated to its nominal pressure, its lowest
// `modes` eigenpairs, and the linearization they come from, assembled here from the triplet
// outputs: K_T (lower triangle: evaluate_internal and the cavity Hessian with -p_g) with the
// adiabatic gas term c (dV . q) dV as its rank-one part, and K_loss.
struct CoarseLinearization {
  std::unique_ptr<FeModel> model;
  InflatedState state;
  fetire::ModalAnalysisResult modal;
  fetire::SparseMatrix k_t, k_loss;
  VectorXd dv;
  double c_gas = 0.0;
};

CoarseLinearization coarse_linearization(int modes) {
  const TireDesign& d = design_205();
  CoarseLinearization c;
  c.model = model_on(36, 13);
  const FeModel& model = *c.model;
  c.state = inflated(model, d.operating.pressure_pa);
  fetire::ModalAnalysisOptions o;
  o.modes = modes;
  c.modal = fetire::modal_analysis(model, c.state, o);

  const VectorXd x = model.positions(c.state.u);
  fetire::InternalEvaluation ev;
  model.evaluate_internal(x, true, ev);
  Triplets hv;
  const double v = model.cavity_volume(x, &c.dv, &hv);
  for (const auto& t : hv) ev.tangent.emplace_back(t.row(), t.col(), -c.state.pressure_pa * t.value());
  c.k_t.resize(model.dof(), model.dof());
  c.k_t.setFromTriplets(ev.tangent.begin(), ev.tangent.end());
  c.c_gas = c.state.gas.stiffness_coefficient_pa_m3(v, c.state.gas.reference_temperature_k,
                                                    fetire::GasProcess::kAdiabatic);
  Triplets lt;
  model.loss_stiffness(x, lt);
  c.k_loss.resize(model.dof(), model.dof());
  c.k_loss.setFromTriplets(lt.begin(), lt.end());
  return c;
}
}  // namespace

// The default design (205/55 R16) at its nominal pressure, unloaded on a fixed rim, 30
// eigenpairs on the default 72 x 25 mesh. Bands of the four rigid-belt modes, Hz:
//     in_plane_translation      70 - 100    (vertical / fore-aft, n = 1 in-plane pair)
//     out_of_plane_translation  30 -  55    (lateral, n = 0 out-of-plane)
//     out_of_plane_rotation     35 -  65    (camber / steer tilt, n = 1 out-of-plane pair)
//     in_plane_rotation         25 -  70    (torsional, n = 0 in-plane)
// These are ranges for passenger-car tires of this size on a fixed hub as reported in modal
// tests (the seed's table of measured modes; Kindt, Sas and Desmet 2009, "Measurement and
// analysis of rolling tire vibrations", Optics and Lasers in Engineering; Guan et al. on tire
// modal parameters; Zegelaar 1998, PhD thesis, TU Delft, for the in-plane modes), wide because
// they cover sizes, constructions and pressures: the model must land in them, not on a value.
// And for a belt that moves as a rigid ring on the sidewall foundation (radial k_r, tangential
// k_t, lateral k_y per length): in-plane rotation w^2 = k_t / m against translation
// w^2 = (k_r + k_t) / (2 m), so f_rot / f_trans = sqrt(2 k_t / (k_r + k_t)) < sqrt(2); out of
// plane, the tilt moves the ring laterally by R psi cos(theta), weighting foundation and mass
// alike, plus the sidewall's resistance to the twist of the belt section, so
// f_rot / f_trans = sqrt((1 + k_psi / (k_y R^2)) / (1 + J / (m R^2))), below sqrt(2) as long as
// the twist stiffness k_psi is below k_y R^2 (a sidewall that is about as stiff radially as
// laterally). Both ratios are asserted below sqrt(2). Runtime: inflation and Lanczos on
// 13608 DOF, a few seconds.
TEST(FeModal, DefaultDesignRigidBeltModesLieInTheMeasuredBands) {
  const TireDesign& d = design_205();
  const TireMesh mesh = fetire::build_mesh(d);
  const FeModel model(d, mesh);
  const InflatedState state = inflated(model, d.operating.pressure_pa);
  fetire::ModalAnalysisOptions o;
  o.modes = 30;
  const auto r = fetire::modal_analysis(model, state, o);
  ASSERT_TRUE(r.converged()) << r.message;
  EXPECT_EQ(r.kappa, 1.4);
  for (const auto& m : r.modes)
    std::printf("mode %2d: %7.2f Hz x%d  %-26s zeta %.4f  %s n = %d (plane %.3f, wave %.3f)\n", m.index, m.frequency_hz,
                m.multiplicity, m.name.empty() ? "-" : m.name.c_str(), m.damping_ratio,
                m.shape_class.in_plane ? "in " : "out", m.shape_class.wave_number, m.shape_class.plane_fraction,
                m.shape_class.wave_fraction);
  const auto named = by_name(r);
  struct Band {
    const char* name;
    double lo, hi;
    int multiplicity;
  };
  for (const Band& b : {Band{"in_plane_translation", 70, 100, 2}, Band{"out_of_plane_translation", 30, 55, 1},
                        Band{"out_of_plane_rotation", 35, 65, 2}, Band{"in_plane_rotation", 25, 70, 1}}) {
    const auto it = named.find(b.name);
    ASSERT_NE(it, named.end()) << b.name << " not among the 30 eigenpairs";
    EXPECT_GE(it->second.frequency_hz, b.lo) << b.name;
    EXPECT_LE(it->second.frequency_hz, b.hi) << b.name;
    EXPECT_EQ(it->second.multiplicity, b.multiplicity) << b.name;
  }
  EXPECT_LT(named.at("in_plane_rotation").frequency_hz, std::sqrt(2.0) * named.at("in_plane_translation").frequency_hz);
  EXPECT_LT(named.at("out_of_plane_rotation").frequency_hz,
            std::sqrt(2.0) * named.at("out_of_plane_translation").frequency_hz);
}

// The mesh criterion: the first 8 distinct mode families, matched by name, change by
// less than 2 % from the default mesh (72 x 25) to one twice as fine in each direction
// (144 x 49). Measured 2026-12-18 with the turn-weighted rows (fetire/mesh.h): at most 1.01 %
// (out_of_plane_translation, 37.97 -> 38.36 Hz), the next out_of_plane_bending_3 0.80 %; with
// rows by length alone 1.94 % (in_plane_translation). Around the circumference the tire
// converges to 0.1 % already at 72 (the polar membrane reading); what is left is the
// meridian's 25 rows. Runtime: two inflations and modal solves, 10152 and 51408 DOF, about 1 s.
TEST(FeModal, FirstEightModeFamiliesChangeLessThanTwoPercentOnTheMeshTwiceAsFine) {
  const TireDesign& d = design_205();
  const auto frequencies = [&](int n_circ, int n_mer) {
    fetire::MeshSettings s = d.mesh;
    s.n_circ = n_circ;
    s.n_mer = n_mer;
    const FeModel model(d, fetire::build_mesh(d, s));
    const InflatedState state = inflated(model, d.operating.pressure_pa);
    fetire::ModalAnalysisOptions o;
    o.modes = 30;
    const auto r = fetire::modal_analysis(model, state, o);
    EXPECT_TRUE(r.converged()) << r.message;
    return by_name(r);
  };
  ASSERT_EQ(d.mesh.n_circ, 72);
  ASSERT_EQ(d.mesh.n_mer, 25);
  const auto coarse = frequencies(72, 25), fine = frequencies(144, 49);
  for (const char* name : {"out_of_plane_translation", "out_of_plane_rotation", "in_plane_rotation",
                           "in_plane_translation", "out_of_plane_bending_2", "in_plane_bending_2",
                           "in_plane_bending_3", "out_of_plane_bending_3"}) {
    ASSERT_TRUE(coarse.count(name) && fine.count(name)) << name;
    const double change = fine.at(name).frequency_hz / coarse.at(name).frequency_hz - 1.0;
    std::printf("%-26s %8.2f -> %8.2f Hz  %+.2f %%\n", name, coarse.at(name).frequency_hz, fine.at(name).frequency_hz,
                100.0 * change);
    EXPECT_LT(std::abs(change), 0.02) << name;
  }
}

// The modal strain energy damping ratio (modal_analysis.h, DESIGN.md section 5)
//     zeta_r = (1/2) phi^T K_loss phi / phi^T K_T phi
// against what it stands for: the mode phi sin(w t) with the damping matrix C = K_loss / w
// (structural damping eta_e K_e of every element, equivalent viscous at the mode's frequency)
// dissipates per cycle
//     E_d = int_0^T qdot^T C qdot dt = pi w phi^T C phi = pi phi^T K_loss phi,
// and the mode stores at most U = (1/2) phi^T K_T phi, so zeta = E_d / (4 pi U). Computed here
// from independent pieces: K_loss and K_T from the triplet outputs (evaluate_internal, the
// cavity Hessian with -p_g, and the adiabatic gas term c (dV . phi)^2 written out, which belongs
// in the denominator; the lowest ten modes keep the volume to first order, so its share is
// round-off here, 1e-30, and this test does not exercise it), E_d by a 32-point rule over one
// period (exact for the cos^2 integrand, a trigonometric polynomial of degree 2). Damping
// ratios 1 - 15 % are what rubber-cord composites give. The mass-normalized shapes have
// phi^T K_T phi = w^2 to the Lanczos tolerance (1e-10 on w^2): asserted to 1e-8. The ratios
// then agree to round-off of sums of ~1e5 terms of mixed sign (1e-10 relative asserted). On a
// 36 x 13 mesh (2.5k DOF), the first 10 eigenpairs: fast.
TEST(FeModal, ModalDampingRatioEqualsTheEnergyDissipatedPerCycle) {
  const CoarseLinearization lin = coarse_linearization(10);
  const auto& r = lin.modal;
  ASSERT_TRUE(r.converged()) << r.message;
  const fetire::SparseMatrix& k_t = lin.k_t;
  const fetire::SparseMatrix& k_loss = lin.k_loss;
  const VectorXd& dv = lin.dv;
  const double c_gas = lin.c_gas;

  ASSERT_GE(r.modes.size(), 4u);
  for (const auto& mode : r.modes) {
    const VectorXd& phi = mode.shape;
    const double omega = 2 * kPi * mode.frequency_hz;
    const double gas = c_gas * std::pow(dv.dot(phi), 2);
    const double ktk = quadratic_form(k_t, phi) + gas;
    EXPECT_NEAR(ktk, omega * omega, 1e-8 * omega * omega) << "mode " << mode.index;
    // energy dissipated over one period by C = K_loss / omega: qdot = omega phi cos(omega t)
    const double c_phi = quadratic_form(k_loss, phi) / omega;
    const int steps = 32;
    const double period = 2 * kPi / omega;
    double dissipated = 0.0;
    for (int k = 0; k < steps; ++k) {
      const double t = (k + 0.5) * period / steps;
      const double qdot = omega * std::cos(omega * t);  // times phi
      dissipated += qdot * qdot * c_phi * period / steps;
    }
    const double strain_energy = 0.5 * ktk;
    const double zeta = dissipated / (4 * kPi * strain_energy);
    std::printf("mode %2d %-26s %7.2f Hz: zeta %.6f (modal analysis %.6f), gas share of phi^T K_T phi %.2e\n",
                mode.index, mode.name.c_str(), mode.frequency_hz, zeta, mode.damping_ratio, gas / ktk);
    EXPECT_NEAR(mode.damping_ratio, zeta, 1e-10 * zeta) << "mode " << mode.index;
    EXPECT_GT(zeta, 0.01);
    EXPECT_LT(zeta, 0.15);
  }
}

// A free decay in the time domain against the modal damping ratio. The linearized tire at the
// inflated state, M q'' + C q' + K q = 0 with the lumped M, the tangent K (stress and pressure
// stiffness, the adiabatic gas term as a rank-one part) and, for mode r, the damping matrix
// C = K_loss / w_r (every element's structural damping, equivalent viscous at that frequency),
// is integrated by Newmark's average-acceleration rule from q(0) = phi_r at rest. The modal
// amplitude a(t) = phi_r^T M q(t) of a single damped mode is e^(-zeta w t)(cos w_d t + ...),
// whose maxima lie exactly at w_d t = 2 pi k with ratio exp(-2 pi zeta / sqrt(1 - zeta^2)), so
// the logarithmic decrement over the first N periods gives zeta. It must match the modal strain
// energy ratio of modal_analysis within the 5 %. What can separate them: the damping is
// not proportional (phi_s^T C phi_r != 0 couples other modes in, a second-order effect away from
// other frequencies), the rule's period and damping error O((w h)^2) = 1e-3 at 200 steps per
// period, and the peak interpolation (a parabola through three samples, O(h^3)). The error
// found is printed; it is far inside 5 %. Three modes of the 36 x 13 mesh (2.5k DOF), 6 periods
// of 200 steps each, one factorization per mode: about a second.
TEST(FeModal, FreeDecayInTheTimeDomainReproducesTheModalDampingRatio) {
  const CoarseLinearization lin = coarse_linearization(6);
  const auto& r = lin.modal;
  ASSERT_TRUE(r.converged()) << r.message;
  ASSERT_GE(r.modes.size(), 3u);
  const FeModel& model = *lin.model;
  const int n = model.dof();
  const fetire::SparseMatrix& k_t = lin.k_t;
  const fetire::SparseMatrix& k_loss = lin.k_loss;
  const VectorXd& dv = lin.dv;
  const double c_gas = lin.c_gas;
  const VectorXd& m = model.lumped_mass();
  fetire::SparseMatrix mass(n, n);
  {
    Triplets mt;
    for (int i = 0; i < n; ++i) mt.emplace_back(i, i, m[i]);
    mass.setFromTriplets(mt.begin(), mt.end());
  }
  auto stiffness_times = [&](const VectorXd& q) -> VectorXd {
    return k_t.selfadjointView<Eigen::Lower>() * q + c_gas * dv.dot(q) * dv;
  };

  for (int k = 0; k < 3; ++k) {
    const fetire::TireMode& mode = r.modes[static_cast<size_t>(k)];
    const VectorXd& phi = mode.shape;
    const double omega = 2 * kPi * mode.frequency_hz;
    const fetire::SparseMatrix c = k_loss / omega;
    auto damping_times = [&](const VectorXd& q) -> VectorXd { return c.selfadjointView<Eigen::Lower>() * q; };
    // Newmark, gamma = 1/2, beta = 1/4: K_eff q_{n+1} = M (a0 q + a2 v + a3 a) + C (a1 q + a4 v + a5 a)
    const int per_period = 200, periods = 6;
    const double h = 2 * kPi / omega / per_period;
    const double beta = 0.25, gamma = 0.5;
    const double a0 = 1 / (beta * h * h), a1 = gamma / (beta * h), a2 = 1 / (beta * h), a3 = 1 / (2 * beta) - 1,
                 a4 = gamma / beta - 1, a5 = h * (gamma / (2 * beta) - 1);
    const fetire::SparseMatrix k_eff = k_t + a1 * c + a0 * mass;
    fetire::SymmetricSolver solver;
    ASSERT_TRUE(solver.factorize(k_eff, fetire::RankOne{c_gas, dv})) << solver.message();
    VectorXd q = phi, vel = VectorXd::Zero(n);
    VectorXd acc = -(stiffness_times(q) + damping_times(vel)).cwiseQuotient(m);
    std::vector<double> amp{phi.dot(m.cwiseProduct(q))};
    for (int step = 0; step < per_period * periods + 8; ++step) {  // peak() looks 6 samples past the last period
      const VectorXd rhs = m.cwiseProduct(a0 * q + a2 * vel + a3 * acc) + damping_times(a1 * q + a4 * vel + a5 * acc);
      const VectorXd q1 = solver.solve(rhs);
      const VectorXd acc1 = a0 * (q1 - q) - a2 * vel - a3 * acc;
      vel += h * ((1 - gamma) * acc + gamma * acc1);
      q = q1;
      acc = acc1;
      amp.push_back(phi.dot(m.cwiseProduct(q)));
    }
    // the maximum near sample per_period * j, refined by a parabola through its neighbours
    auto peak = [&](int j) {
      int i = j * per_period;
      if (i > 0) {
        for (int t = i - 5; t <= i + 5; ++t)
          if (amp[static_cast<size_t>(t)] > amp[static_cast<size_t>(i)]) i = t;
      }
      if (i == 0) return amp[0];
      const double ym = amp[static_cast<size_t>(i - 1)], y0 = amp[static_cast<size_t>(i)],
                   yp = amp[static_cast<size_t>(i + 1)];
      const double den = ym - 2 * y0 + yp;
      return den < 0.0 ? y0 - 0.125 * (yp - ym) * (yp - ym) / den : y0;
    };
    const double delta = std::log(peak(0) / peak(periods)) / periods;
    const double zeta = delta / std::sqrt(4 * kPi * kPi + delta * delta);
    std::printf("mode %d %-26s %7.2f Hz: free decay zeta %.5f, modal analysis %.5f (%+.3f %%)\n", mode.index,
                mode.name.c_str(), mode.frequency_hz, zeta, mode.damping_ratio,
                100 * (zeta / mode.damping_ratio - 1));
    EXPECT_NEAR(zeta, mode.damping_ratio, 0.05 * mode.damping_ratio) << "mode " << mode.index;
    EXPECT_GT(zeta, 0.005);  // a decay, not a numerical artefact
  }
}

// ----- the wave-number reduction (fetire/cyclic_modal.h) ------------------------------------

namespace {

struct BothMethods {
  std::unique_ptr<FeModel> model;
  InflatedState state;
  fetire::ModalAnalysisResult lanczos, cyclic;
};

BothMethods both_methods(int n_circ, int n_mer, int modes) {
  BothMethods b;
  b.model = model_on(n_circ, n_mer);
  b.state = inflated(*b.model, design_205().operating.pressure_pa);
  fetire::ModalAnalysisOptions o;
  o.modes = modes;
  o.method = fetire::ModalMethod::kLanczos;
  b.lanczos = fetire::modal_analysis(*b.model, b.state, o);
  o.method = fetire::ModalMethod::kCyclic;
  b.cyclic = fetire::modal_analysis(*b.model, b.state, o);
  EXPECT_TRUE(b.lanczos.converged()) << b.lanczos.message;
  EXPECT_TRUE(b.cyclic.converged()) << b.cyclic.message;
  return b;
}

}  // namespace

TEST(FeModalCyclic, WaveProblemsGiveTheFullProblemsModes) {
  // The reduction is exact (block-circulant K and M, fetire/cyclic_modal.h), so the two methods
  // must agree to the solvers' accuracy: Lanczos' Ritz values to 1e-10 (its tolerance) and the
  // wave problems' residuals to the same, hence 1e-8 on frequencies (measured 1e-11); the
  // damping ratios are quadratic forms of the shapes (pairs: of any basis of the pair's plane,
  // the same value), 1e-7. Names,
  // classes and pair multiplicities must be identical. Meshes: an odd ring (no n = N/2 wave) and
  // an even one with the default 25 rows.
  for (const auto& [n_circ, n_mer] : {std::pair{37, 13}, std::pair{48, 25}}) {
    const BothMethods b = both_methods(n_circ, n_mer, 30);
    EXPECT_EQ(b.lanczos.method, "Lanczos");
    EXPECT_NE(b.cyclic.method.find("cyclic"), std::string::npos) << b.cyclic.method;
    ASSERT_EQ(b.lanczos.modes.size(), b.cyclic.modes.size()) << n_circ << " x " << n_mer;
    for (std::size_t i = 0; i < b.lanczos.modes.size(); ++i) {
      const auto& l = b.lanczos.modes[i];
      const auto& c = b.cyclic.modes[i];
      EXPECT_NEAR(c.frequency_hz / l.frequency_hz, 1.0, 1e-8) << n_circ << " x " << n_mer << " mode " << i;
      EXPECT_NEAR(c.damping_ratio / l.damping_ratio, 1.0, 1e-7) << n_circ << " x " << n_mer << " mode " << i;
      EXPECT_EQ(c.name, l.name);
      EXPECT_EQ(c.multiplicity, l.multiplicity);
      EXPECT_EQ(c.shape_class.wave_number, l.shape_class.wave_number);
      EXPECT_EQ(c.shape_class.in_plane, l.shape_class.in_plane);
    }
  }
}

TEST(FeModalCyclic, ExpandedShapesAreMassOrthonormalEigenvectorsOfTheFullProblem) {
  // The shapes come back from one sector's complex vectors, turned into the global frame around
  // the ring: they must solve the full problem, K phi + c (dV . phi) dV = w^2 M phi, with a
  // residual at round-off of the reduction (1e-8 of |K phi|) and be M-orthonormal (1e-10),
  // both halves of every pair (cosine and sine) included: the solver's own output, since
  // TireMode keeps the first shape of a pair only.
  const auto owner = model_on(37, 13);
  const FeModel& model = *owner;
  const InflatedState state = inflated(model, design_205().operating.pressure_pa);
  const VectorXd x = model.positions(state.u);
  fetire::SparseMatrix K;
  ASSERT_TRUE(model.assemble_tangent(x, K));
  VectorXd dv;
  const double volume = model.add_cavity_hessian(x, -state.pressure_pa, K, &dv);
  const fetire::RankOne gas{state.gas.stiffness_coefficient_pa_m3(volume, state.gas.reference_temperature_k,
                                                                   fetire::GasProcess::kAdiabatic),
                            dv};
  const auto sectors = fetire::cyclic_sectors(model);
  ASSERT_TRUE(sectors.has_value());
  const fetire::ModalSolution sol = fetire::solve_cyclic_modes(K, model.lumped_mass(), gas, *sectors, 20);
  ASSERT_TRUE(sol.converged()) << sol.message;
  ASSERT_EQ(sol.shapes.cols(), 20);
  const VectorXd& m = model.lumped_mass();
  const Eigen::MatrixXd gram = sol.shapes.transpose() * m.asDiagonal() * sol.shapes;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(20, 20)).cwiseAbs().maxCoeff(), 1e-10);
  for (int k = 0; k < 20; ++k) {
    const VectorXd phi = sol.shapes.col(k);
    const VectorXd kphi = K.selfadjointView<Eigen::Lower>() * phi + gas.c * dv.dot(phi) * dv;
    const VectorXd residual = kphi - sol.omega2[k] * m.cwiseProduct(phi);
    EXPECT_LT(residual.norm(), 1e-8 * kphi.norm()) << "mode " << k << " at " << sol.frequency_hz[k] << " Hz";
  }
}

TEST(FeModalCyclic, AGradedMeshIsNotCyclicAndFallsBackToLanczos) {
  // Graded circumferential spacing breaks the rotation symmetry: the automatic choice must take
  // Lanczos, and asking for the cyclic method must fail saying why.
  const auto owner = model_on(36, 13, true);
  const FeModel& model = *owner;
  std::string why;
  EXPECT_FALSE(fetire::cyclic_sectors(model, &why).has_value());
  EXPECT_NE(why.find("not uniform"), std::string::npos) << why;
  const InflatedState state = inflated(model, design_205().operating.pressure_pa);
  fetire::ModalAnalysisOptions o;
  o.modes = 10;
  const auto automatic = fetire::modal_analysis(model, state, o);
  EXPECT_TRUE(automatic.converged()) << automatic.message;
  EXPECT_EQ(automatic.method, "Lanczos");
  o.method = fetire::ModalMethod::kCyclic;
  const auto forced = fetire::modal_analysis(model, state, o);
  EXPECT_FALSE(forced.converged());
  EXPECT_NE(forced.message.find("cyclically symmetric"), std::string::npos) << forced.message;
}

TEST(FeModalCyclic, InflationThroughOneSectorEqualsTheWholeModels) {
  // The inflated state of a cyclic model is rotation invariant, so its Newton steps can be
  // solved through one sector (InflationOptions::use_symmetry, WaveZeroReduction). Against the
  // sparse Cholesky of the whole tangent: the same state to Newton's tolerance (displacements
  // within 1e-10 m of 1.3-1.6 mm, measured 5e-13; volume within 1e-10 relative), on an odd and an
  // even ring; a graded mesh is not cyclic and takes the whole matrix.
  const TireDesign& d = design_205();
  for (const auto& [n_circ, n_mer] : {std::pair{37, 13}, std::pair{48, 17}}) {
    const auto owner = model_on(n_circ, n_mer);
    const FeModel& model = *owner;
    fetire::InflationOptions o;
    o.pressure_pa = d.operating.pressure_pa;
    InflatedState whole, sector;
    o.use_symmetry = false;
    const auto a = fetire::inflate(model, o, whole);
    o.use_symmetry = true;
    const auto b = fetire::inflate(model, o, sector);
    ASSERT_TRUE(a.converged()) << a.BriefReport();
    ASSERT_TRUE(b.converged()) << b.BriefReport();
    EXPECT_FALSE(a.by_symmetry);
    EXPECT_TRUE(b.by_symmetry);
    EXPECT_LT((whole.u - sector.u).lpNorm<Eigen::Infinity>(), 1e-10) << n_circ << " x " << n_mer;
    EXPECT_NEAR(sector.volume_m3 / whole.volume_m3, 1.0, 1e-10);
  }
  const auto graded = model_on(36, 13, true);
  const FeModel& model = *graded;
  fetire::InflationOptions o;
  o.pressure_pa = d.operating.pressure_pa;
  InflatedState s;
  const auto r = fetire::inflate(model, o, s);
  EXPECT_TRUE(r.converged()) << r.BriefReport();
  EXPECT_FALSE(r.by_symmetry);
}
