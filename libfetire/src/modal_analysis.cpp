#include "fetire/modal_analysis.h"

#include <chrono>
#include <cmath>
#include <complex>
#include <numbers>
#include <set>

namespace fetire {

std::string ModalAnalysisOptions::Validate() const {
  if (modes < 1) return "modes must be >= 1";
  if (!(pair_tolerance >= 0.0 && pair_tolerance < 0.5)) return "pair_tolerance must be in [0, 0.5)";
  return "";
}

ModeClass classify_mode_shape(const FeModel& model, const Eigen::VectorXd& shape) {
  const TireMesh& mesh = model.mesh();
  const int nc = mesh.n_circ, nm = mesh.n_mer;
  const Eigen::VectorXd& mass = model.lumped_mass();
  // cylindrical components per shell node; rim nodes do not move
  std::vector<Eigen::Vector3d> cyl(static_cast<size_t>(nc * nm), Eigen::Vector3d::Zero());  // (r, t, y)
  std::vector<double> m(static_cast<size_t>(nc * nm), 0.0);
  for (int i = 0; i < nc; ++i) {
    const double th = mesh.theta_rad[static_cast<size_t>(i)];
    // x = -r sin(theta), z = -r cos(theta): radial (-sin, 0, -cos), tangential (-cos, 0, sin)
    const Eigen::Vector3d er(-std::sin(th), 0.0, -std::cos(th)), et(-std::cos(th), 0.0, std::sin(th));
    for (int j = 0; j < nm; ++j) {
      const int k = mesh.node(i, j), d = model.dof_of(k);
      if (d < 0) continue;
      const Eigen::Vector3d u = shape.segment<3>(d);
      cyl[static_cast<size_t>(k)] = Eigen::Vector3d(u.dot(er), u.dot(et), u[1]);
      m[static_cast<size_t>(k)] = mass[d];
    }
  }
  ModeClass c;
  double e_in = 0.0, e_out = 0.0, e_r = 0.0, e_t = 0.0, e_y = 0.0;
  for (int i = 0; i < nc; ++i)
    for (int j = 0; j < nm; ++j) {
      const int k = mesh.node(i, j), km = mesh.node(i, nm - 1 - j);
      const Eigen::Vector3d& a = cyl[static_cast<size_t>(k)];
      const Eigen::Vector3d& b = cyl[static_cast<size_t>(km)];
      const double w = m[static_cast<size_t>(k)];
      // in-plane: symmetric radial and tangential, antisymmetric lateral
      const Eigen::Vector3d in(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] - b[2]));
      const Eigen::Vector3d out = a - in;
      e_in += w * in.squaredNorm();
      e_out += w * out.squaredNorm();
      e_r += w * a[0] * a[0];
      e_t += w * a[1] * a[1];
      e_y += w * a[2] * a[2];
    }
  const double e = e_in + e_out;
  c.in_plane = e_in >= e_out;
  c.plane_fraction = e > 0 ? std::max(e_in, e_out) / e : 0.0;
  c.radial_fraction = e > 0 ? e_r / e : 0.0;
  c.tangential_fraction = e > 0 ? e_t / e : 0.0;
  c.lateral_fraction = e > 0 ? e_y / e : 0.0;

  // circumferential Fourier power, mass-weighted over rows and components; node spacing
  // weights dtheta make the sums quadrature rules on graded meshes too
  const int n_max = nc / 2;
  std::vector<double> power(static_cast<size_t>(n_max + 1), 0.0);
  std::vector<double> dth(static_cast<size_t>(nc));
  for (int i = 0; i < nc; ++i) {
    const double prev = mesh.theta_rad[static_cast<size_t>((i + nc - 1) % nc)], next = mesh.theta_rad[static_cast<size_t>((i + 1) % nc)];
    double span = next - prev;
    while (span <= 0) span += 2 * std::numbers::pi;
    dth[static_cast<size_t>(i)] = 0.5 * span;
  }
  // the factors e^{-i n theta_i}, once per shape rather than once per row and component
  std::vector<std::complex<double>> twiddle(static_cast<size_t>((n_max + 1) * nc));
  for (int n = 0; n <= n_max; ++n)
    for (int i = 0; i < nc; ++i)
      twiddle[static_cast<size_t>(n * nc + i)] = std::polar(1.0, -n * mesh.theta_rad[static_cast<size_t>(i)]);
  std::vector<double> weighted(static_cast<size_t>(nc));
  for (int j = 0; j < nm; ++j) {
    const double w = m[static_cast<size_t>(mesh.node(0, j))];
    if (w <= 0) continue;
    for (int comp = 0; comp < 3; ++comp) {
      for (int i = 0; i < nc; ++i)
        weighted[static_cast<size_t>(i)] = cyl[static_cast<size_t>(mesh.node(i, j))][comp] * dth[static_cast<size_t>(i)];
      for (int n = 0; n <= n_max; ++n) {
        const std::complex<double>* t = twiddle.data() + static_cast<size_t>(n * nc);
        std::complex<double> s = 0.0;
        for (int i = 0; i < nc; ++i) s += weighted[static_cast<size_t>(i)] * t[i];
        // n = 0 and n = N/2 carry one real component, the others cosine and sine
        power[static_cast<size_t>(n)] += w * std::norm(s) * ((n == 0 || 2 * n == nc) ? 1.0 : 2.0);
      }
    }
  }
  double total = 0.0;
  for (double p : power) total += p;
  int best = 0;
  for (int n = 1; n <= n_max; ++n)
    if (power[static_cast<size_t>(n)] > power[static_cast<size_t>(best)]) best = n;
  c.wave_number = best;
  c.wave_fraction = total > 0 ? power[static_cast<size_t>(best)] / total : 0.0;
  return c;
}

std::string mode_class_name(const ModeClass& c) {
  const int n = c.wave_number;
  if (c.in_plane) {
    if (n == 0) return c.tangential_fraction > c.radial_fraction ? "in_plane_rotation" : "";
    if (n == 1) return "in_plane_translation";
    return "in_plane_bending_" + std::to_string(n);
  }
  if (n == 0) return "out_of_plane_translation";
  if (n == 1) return "out_of_plane_rotation";
  return "out_of_plane_bending_" + std::to_string(n);
}

namespace {
// phi_k^T A phi_k for every column k of `shapes`, A given by its lower triangle: one pass over
// A with the shapes row by row (a sparse-times-dense product per column would sweep A once per
// shape: 30 sweeps of a 5 MB matrix on the default mesh)
Eigen::VectorXd quadratic_forms(const SparseMatrix& lower, const Eigen::MatrixXd& shapes) {
  const Eigen::Index m = shapes.cols();
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> rows = shapes;
  Eigen::VectorXd forms = Eigen::VectorXd::Zero(m);
  for (int c = 0; c < lower.outerSize(); ++c) {
    const double* pc = rows.data() + static_cast<std::ptrdiff_t>(c) * m;
    for (SparseMatrix::InnerIterator it(lower, c); it; ++it) {
      if (it.row() < c) continue;  // the lower triangle (a full matrix counts once)
      const double v = it.row() == c ? it.value() : 2.0 * it.value();
      const double* pr = rows.data() + static_cast<std::ptrdiff_t>(it.row()) * m;
      for (Eigen::Index k = 0; k < m; ++k) forms[k] += v * pr[k] * pc[k];
    }
  }
  return forms;
}
}  // namespace

ModalAnalysisResult modal_analysis(const FeModel& model, const InflatedState& state, const ModalAnalysisOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  ModalAnalysisResult res;
  res.dof = model.dof();
  res.pressure_pa = state.pressure_pa;
  res.kappa = state.gas.kappa(options.gas_process);
  auto done = [&](Termination t, std::string msg) {
    res.termination = t;
    res.message = std::move(msg);
    res.solve_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  if (std::string e = options.Validate(); !e.empty()) return done(Termination::kFailure, "invalid options: " + e);

  // tangent at the inflated state: K_int (with stress stiffness) - p d2V/du2, + gas rank one,
  // assembled on the model's fixed pattern
  const Eigen::VectorXd x = model.positions(state.u);
  SparseMatrix K;
  if (!model.assemble_tangent(x, K)) return done(Termination::kFailure, "the inflated state has degenerate elements");
  Eigen::VectorXd dv;
  const double volume = model.add_cavity_hessian(x, -state.pressure_pa, K, &dv);
  RankOne gas{state.gas.stiffness_coefficient_pa_m3(volume, state.gas.reference_temperature_k, options.gas_process), dv};

  // the wave-number reduction where the mesh allows it (exactly the same eigenpairs, tested
  // against Lanczos to 1e-9), else Lanczos on the full problem
  std::string not_cyclic;
  const std::optional<CyclicSectors> sectors =
      options.method == ModalMethod::kLanczos ? std::nullopt : cyclic_sectors(model, &not_cyclic);
  if (options.method == ModalMethod::kCyclic && !sectors)
    return done(Termination::kFailure, "the cyclic modal method needs a cyclically symmetric mesh: " + not_cyclic);
  ModalSolution sol;
  if (sectors) {
    sol = solve_cyclic_modes(K, model.lumped_mass(), gas, *sectors, options.modes);
    res.method = "cyclic: " + std::to_string(sectors->sectors / 2 + 1) + " wave problems of " +
                 std::to_string(sectors->sector_dof) + " DOF";
  } else {
    ModalOptions lanczos = options.lanczos;
    lanczos.modes = options.modes;
    sol = solve_modes(K, model.lumped_mass(), gas, lanczos);
    res.method = "Lanczos";
  }
  if (!sol.converged()) return done(sol.termination, "modal solve (" + res.method + "): " + sol.message);

  // modal strain energy damping: zeta = (1/2) phi^T K_loss phi / phi^T K_T phi, where
  // phi^T K_T phi = omega^2 for mass-normalized shapes (K_T including the gas term); the
  // products for all shapes at once
  SparseMatrix K_loss;
  model.loss_stiffness(x, K_loss);
  const Eigen::VectorXd k_form = quadratic_forms(K, sol.shapes), loss_form = quadratic_forms(K_loss, sol.shapes);
  const Eigen::VectorXd u_phi = sol.shapes.transpose() * gas.u;

  std::set<std::string> used;
  for (int k = 0; k < sol.omega2.size(); ++k) {
    const auto phi = sol.shapes.col(k);
    const ModeClass cls = classify_mode_shape(model, phi);
    const double f = sol.frequency_hz[k];
    if (!res.modes.empty()) {
      TireMode& last = res.modes.back();
      if (last.multiplicity == 1 && cls.in_plane == last.shape_class.in_plane &&
          cls.wave_number == last.shape_class.wave_number && cls.wave_number >= 1 &&
          std::abs(f - last.frequency_hz) <= options.pair_tolerance * last.frequency_hz) {
        last.multiplicity = 2;
        continue;
      }
    }
    TireMode mode;
    mode.index = static_cast<int>(res.modes.size()) + 1;
    mode.frequency_hz = f;
    const double ktk = k_form[k] + gas.c * std::pow(u_phi[k], 2);
    mode.damping_ratio = 0.5 * loss_form[k] / ktk;
    mode.shape_class = cls;
    std::string name = mode_class_name(cls);
    if (!name.empty() && used.insert(name).second) mode.name = name;
    mode.shape = phi;
    res.modes.push_back(std::move(mode));
  }
  return done(Termination::kConverged, "");
}

}  // namespace fetire
