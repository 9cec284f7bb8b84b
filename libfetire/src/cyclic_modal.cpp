// Wave-number reduction of the FETire modal problem (fetire/cyclic_modal.h).
#include "fetire/cyclic_modal.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <complex>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>

namespace fetire {

namespace {

using Complex = std::complex<double>;

// Columns: the radial, tangential and lateral unit vectors at angle theta (x = -r sin theta,
// z = -r cos theta, the mesh's convention): u_global = R u_local.
Eigen::Matrix3d cylindrical_frame(double theta) {
  const double s = std::sin(theta), c = std::cos(theta);
  Eigen::Matrix3d r;
  r << -s, -c, 0.0,  //
      0.0, 0.0, 1.0,  //
      -c, s, 0.0;
  return r;
}

// Visits every entry of K (read from its lower triangle, both orientations) whose row lies in
// a sector below `row_sectors`, in the node frames: f(row sector, local a, local b, sector offset
// of the column, value) for the 3 x 3 block R_i^T K_ij R_j entry by entry (global (r, c) =
// (3 i + alpha, 3 j + beta) adds R_i(alpha, p) K(r, c) R_j(beta, q) to local (p, q)).
template <class F>
void for_each_local_entry(const SparseMatrix& K, const CyclicSectors& cs, const std::vector<Eigen::Matrix3d>& frames,
                          int row_sectors, F&& f) {
  const int N = cs.sectors;
  const auto visit = [&](int r, int c, double value) {
    const int sr = cs.sector[static_cast<std::size_t>(r)];
    if (sr >= row_sectors) return;
    const int offset = ((cs.sector[static_cast<std::size_t>(c)] - sr) % N + N) % N;
    const Eigen::Matrix3d& fr = frames[static_cast<std::size_t>(r / 3)];
    const Eigen::Matrix3d& fc = frames[static_cast<std::size_t>(c / 3)];
    const int ar = cs.local[static_cast<std::size_t>(r)] - r % 3, bc = cs.local[static_cast<std::size_t>(c)] - c % 3;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q) f(sr, ar + p, bc + q, offset, fr(r % 3, p) * value * fc(c % 3, q));
  };
  for (int c = 0; c < K.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(K, c); it; ++it) {
      const int r = static_cast<int>(it.row());
      if (r < c) continue;  // the lower triangle (K may hold both)
      visit(r, c, it.value());
      if (r != c) visit(c, r, it.value());
    }
}

// The node frames of every free node (DOF / 3).
std::vector<Eigen::Matrix3d> node_frames(const CyclicSectors& cs) {
  std::vector<Eigen::Matrix3d> frames(cs.theta.size() / 3);
  for (std::size_t d = 0; d < cs.theta.size(); d += 3) frames[d / 3] = cylindrical_frame(cs.theta[d]);
  return frames;
}

struct WaveEigen {
  double omega2 = 0.0;
  int wave = 0;
  int index = 0;  // in the wave's ascending eigenvalues
};

// One entry of sector 0's rows: H_n(a, b) += value e^(i n offset Delta), a >= b.
struct WaveEntry {
  int a = 0, b = 0, offset = 0;
  double value = 0.0;
};

// A Hermitian band matrix (lower band, half bandwidth w) and its Cholesky factor A = L L^H,
// O(s w^2), and solves with it, O(s w) (no pivoting: used on H_n - sigma, positive definite
// for a stable tire, and a non-positive pivot is reported).
class HermitianBand {
 public:
  HermitianBand(int n, int w) : n_(n), w_(w), a_(static_cast<std::size_t>(n) * (w + 1), Complex(0.0)) {}
  Complex& at(int i, int j) { return a_[static_cast<std::size_t>(i) * (w_ + 1) + (i - j)]; }  // i >= j
  Complex at(int i, int j) const { return a_[static_cast<std::size_t>(i) * (w_ + 1) + (i - j)]; }
  bool factorize() {
    for (int j = 0; j < n_; ++j) {
      double d = at(j, j).real();
      for (int k = std::max(0, j - w_); k < j; ++k) d -= std::norm(at(j, k));
      if (!(d > 0.0) || !std::isfinite(d)) return false;
      const double l = std::sqrt(d);
      at(j, j) = l;
      for (int i = j + 1; i <= std::min(n_ - 1, j + w_); ++i) {
        Complex v = at(i, j);
        for (int k = std::max(0, i - w_); k < j; ++k) v -= at(i, k) * std::conj(at(j, k));
        at(i, j) = v / l;
      }
    }
    return true;
  }
  void solve(Eigen::VectorXcd& b) const {
    for (int i = 0; i < n_; ++i) {
      Complex v = b[i];
      for (int k = std::max(0, i - w_); k < i; ++k) v -= at(i, k) * b[k];
      b[i] = v / at(i, i).real();
    }
    for (int i = n_ - 1; i >= 0; --i) {
      Complex v = b[i];
      for (int k = i + 1; k <= std::min(n_ - 1, i + w_); ++k) v -= std::conj(at(k, i)) * b[k];
      b[i] = v / at(i, i).real();
    }
  }

 private:
  int n_, w_;
  std::vector<Complex> a_;
};

struct WaveModes {
  std::vector<double> lambda;  // ascending eigenvalues of H_n [rad^2/s^2]
  Eigen::MatrixXcd vectors;    // unit eigenvectors of H_n, one column each
  int operations = 0;          // shift-invert solves
  bool complete = false;       // the Krylov space is exhausted: there are no more to find
};

// The lowest `wanted` eigenpairs of H_n (+ c g g^T) by shift-invert Lanczos with full
// reorthogonalization (complex Hermitian; every wave's problem has distinct eigenvalues, and
// the deterministic start vector has no zero component along them in practice). A Ritz pair
// is taken when its residual |beta_m y_m| is below 1e-10 of its Ritz value, the tolerance of
// the whole-model Lanczos (the eigenvalue error is of the order of the residual squared over the
// gap: measured within 1e-11 of Lanczos); the whole space (m = s) is the fallback.
//
// With a finite `cut` [rad^2/s^2] a wave may also stop early with none: once its top Ritz value
// theta_1 (the lowest lambda) has settled (residual rho_1 <= 1e-3 theta_1) and even the bound
// lambda >= sigma + 1 / (theta_1 + rho_1) lies above the cut, none of its eigenvalues is wanted
// (Lanczos finds the extreme eigenvalue first; the high wave numbers of a fine ring stop here).
bool wave_modes(const std::vector<WaveEntry>& entries, int s, int w, int wave, double delta, double gas,
                const Eigen::VectorXd& g, int wanted, double cut, WaveModes& out, std::string& failure) {
  out.operations = 0;
  // shift slightly below zero, as the Lanczos path's, so that H - sigma is positive definite
  const double sigma = -1.0;
  HermitianBand h(s, w);
  for (const WaveEntry& e : entries) h.at(e.a, e.b) += e.value * std::polar(1.0, wave * e.offset * delta);
  for (int i = 0; i < s; ++i) h.at(i, i) = Complex(h.at(i, i).real() - sigma, 0.0);
  if (!h.factorize()) {
    failure = "H - sigma M is not positive definite (an unstable or unconstrained tire)";
    return false;
  }
  // (A + c g g^T)^-1 b = A^-1 b - z (c g^T A^-1 b) / (1 + c g^T z), z = A^-1 g
  const Eigen::VectorXcd gc = g.cast<Complex>();
  Eigen::VectorXcd z;
  Complex denominator(1.0);
  if (gas != 0.0) {
    z = gc;
    h.solve(z);
    denominator += gas * gc.dot(z);
  }
  const auto op = [&](Eigen::VectorXcd& x) {
    h.solve(x);
    if (gas != 0.0) x -= z * (gas * gc.dot(x) / denominator);
    ++out.operations;
  };
  const int m_max = s;
  Eigen::MatrixXcd V(s, std::min(m_max, std::max(2 * wanted + 20, 40)));
  std::vector<double> alpha, beta;
  Eigen::VectorXcd v(s);
  for (int i = 0; i < s; ++i) v[i] = Complex(std::sin(1.7 * i + 0.3) + 1.1, std::cos(2.3 * i + 0.1));
  v.normalize();
  for (int j = 0; j < m_max; ++j) {
    if (j == V.cols()) V.conservativeResize(Eigen::NoChange, std::min<Eigen::Index>(m_max, 2 * V.cols()));
    V.col(j) = v;
    Eigen::VectorXcd x = v;
    op(x);
    alpha.push_back(v.dot(x).real());
    for (int pass = 0; pass < 2; ++pass) x -= V.leftCols(j + 1) * (V.leftCols(j + 1).adjoint() * x);
    const double b = x.norm();
    const int m = j + 1;
    const bool exhausted = m == s || !(b > 1e-14 * std::abs(alpha.front()));
    if (m >= std::min(s, wanted) && (m % 3 == 0 || exhausted)) {
      Eigen::MatrixXd t = Eigen::MatrixXd::Zero(m, m);
      for (int i = 0; i < m; ++i) {
        t(i, i) = alpha[static_cast<std::size_t>(i)];
        if (i + 1 < m) t(i, i + 1) = t(i + 1, i) = beta[static_cast<std::size_t>(i)];
      }
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(t);
      // theta descending <-> lambda = sigma + 1 / theta ascending
      const double theta1 = es.eigenvalues()[m - 1], rho1 = std::abs(b * es.eigenvectors()(m - 1, m - 1));
      if (std::isfinite(cut) && rho1 <= 1e-3 * theta1 && sigma + 1.0 / (theta1 + rho1) > cut) {
        out.lambda.clear();
        out.vectors.resize(s, 0);
        out.complete = true;
        return true;
      }
      int good = 0;
      for (int k = m - 1; k >= 0 && good < wanted; --k, ++good)
        if (!(exhausted || std::abs(b * es.eigenvectors()(m - 1, k)) <= 1e-10 * std::abs(es.eigenvalues()[k]))) break;
      if (good >= std::min(wanted, m) || exhausted) {
        const int take = std::min(good, wanted);
        out.complete = exhausted;
        out.lambda.clear();
        out.vectors.resize(s, take);
        for (int q = 0; q < take; ++q) {
          const int k = m - 1 - q;
          out.lambda.push_back(sigma + 1.0 / es.eigenvalues()[k]);
          out.vectors.col(q) = (V.leftCols(m) * es.eigenvectors().col(k).cast<Complex>()).normalized();
        }
        return true;
      }
    }
    if (exhausted) break;
    beta.push_back(b);
    v = x / b;
  }
  failure = "Lanczos did not converge";
  return false;
}
}  // namespace

std::optional<CyclicSectors> cyclic_sectors(const FeModel& model, std::string* why) {
  const auto fail = [&](const std::string& m) -> std::optional<CyclicSectors> {
    if (why) *why = m;
    return std::nullopt;
  };
  const TireMesh& mesh = model.mesh();
  const int N = mesh.n_circ, nm = mesh.n_mer;
  const double delta = 2.0 * std::numbers::pi / N;
  for (int i = 0; i < N; ++i)
    if (std::abs(mesh.theta_rad[static_cast<std::size_t>(i)] - mesh.theta_rad[0] - i * delta) > 1e-12)
      return fail("the circumferential spacing is not uniform (node ring " + std::to_string(i) + ")");
  CyclicSectors cs;
  cs.sectors = N;
  const int ndof = model.dof();
  cs.sector.assign(static_cast<std::size_t>(ndof), -1);
  cs.local.assign(static_cast<std::size_t>(ndof), -1);
  cs.theta.assign(static_cast<std::size_t>(ndof), 0.0);
  const Eigen::VectorXd& x0 = model.reference_positions();
  const int n_shell = model.shell_node_count();
  // The free nodes of each sector in meridional order (shell row j at 2 j, a tread node of a
  // quad on rows j, j + 1 at 2 j + 1 + eta / 2), so that each wave matrix is a narrow band.
  std::vector<std::vector<std::pair<double, int>>> by_sector(static_cast<std::size_t>(N));
  for (int nd = 0; nd < model.node_count(); ++nd) {
    if (model.dof_of(nd) < 0) continue;
    if (nd < n_shell) {
      by_sector[static_cast<std::size_t>(nd / nm)].emplace_back(2.0 * (nd % nm), nd);
    } else {
      const MeshTreadNode& t = mesh.tread_nodes[static_cast<std::size_t>(nd - n_shell)];
      const MeshQuad& q = mesh.quads[static_cast<std::size_t>(t.quad)];
      by_sector[static_cast<std::size_t>(q.i)].emplace_back(2.0 * q.j + 1.0 + 0.5 * t.eta, nd);
    }
  }
  for (int k = 0; k < N; ++k)
    if (by_sector[static_cast<std::size_t>(k)].size() != by_sector[0].size())
      return fail("sector " + std::to_string(k) + " has " + std::to_string(by_sector[static_cast<std::size_t>(k)].size()) +
                  " free nodes, sector 0 " + std::to_string(by_sector[0].size()));
  const int s_nodes = static_cast<int>(by_sector[0].size());
  cs.sector_dof = 3 * s_nodes;
  std::vector<int> node_of_local(static_cast<std::size_t>(s_nodes), -1);  // sector 0's node of each local node
  std::vector<std::array<int, 3>> nodes;  // (model node, sector, local node)
  for (int k = 0; k < N; ++k) {
    auto& list = by_sector[static_cast<std::size_t>(k)];
    std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (int l = 0; l < s_nodes; ++l) {
      const int nd = list[static_cast<std::size_t>(l)].second, dof = model.dof_of(nd);
      nodes.push_back({nd, k, l});
      if (k == 0) node_of_local[static_cast<std::size_t>(l)] = nd;
      const double theta = std::atan2(-x0[3 * nd], -x0[3 * nd + 2]);
      for (int c = 0; c < 3; ++c) {
        cs.sector[static_cast<std::size_t>(dof + c)] = k;
        cs.local[static_cast<std::size_t>(dof + c)] = 3 * l + c;
        cs.theta[static_cast<std::size_t>(dof + c)] = theta;
      }
    }
  }
  // every node is its sector-0 counterpart turned by k Delta, with the same mass
  const double radius = mesh.profile_r_m.empty() ? 1.0 : *std::max_element(mesh.profile_r_m.begin(), mesh.profile_r_m.end());
  const Eigen::VectorXd& m = model.lumped_mass();
  for (const auto& [nd, k, l] : nodes) {
    const int n0 = node_of_local[static_cast<std::size_t>(l)];
    const double a = k * delta, c = std::cos(a), s = std::sin(a);
    const Eigen::Vector3d p0 = x0.segment<3>(3 * n0);
    const Eigen::Vector3d turned(p0.x() * c + p0.z() * s, p0.y(), p0.z() * c - p0.x() * s);
    if ((x0.segment<3>(3 * nd) - turned).norm() > 1e-9 * radius)
      return fail("node " + std::to_string(nd) + " is not sector 0's node turned by " + std::to_string(k) + " x 2 pi / N");
    const double m0 = m[model.dof_of(n0)], mk = m[model.dof_of(nd)];
    if (std::abs(mk - m0) > 1e-12 * m0) return fail("node " + std::to_string(nd) + " has another mass than its sector-0 counterpart");
  }
  return cs;
}

WaveZeroReduction::WaveZeroReduction(CyclicSectors sectors)
    : sectors_(std::move(sectors)), frames_(node_frames(sectors_)) {}

Eigen::MatrixXd WaveZeroReduction::reduce(const SparseMatrix& K, const std::optional<RankOne>& rank_one) const {
  const CyclicSectors& cs = sectors_;
  const int s = cs.sector_dof;
  Eigen::MatrixXd k0 = Eigen::MatrixXd::Zero(s, s);
  // global (r, c) = (3 i + alpha, 3 j + beta) of a sector-0 row adds R_i(alpha, p) K R_j(beta, q)
  // to local (p, q) of K_0, whatever the column's sector
  for_each_local_entry(K, cs, frames_, 1, [&](int, int a, int b, int, double v) { k0(a, b) += v; });
  if (rank_one && rank_one->c != 0.0) {
    const Eigen::VectorXd u0 = restrict(rank_one->u);
    k0 += (cs.sectors * rank_one->c) * (u0 * u0.transpose());
  }
  return 0.5 * (k0 + k0.transpose());
}

Eigen::VectorXd WaveZeroReduction::restrict(const Eigen::VectorXd& b) const {
  const CyclicSectors& cs = sectors_;
  Eigen::VectorXd b0 = Eigen::VectorXd::Zero(cs.sector_dof);
  for (Eigen::Index d = 0; d < b.size(); d += 3) {
    const Eigen::Vector3d local = frames_[static_cast<std::size_t>(d / 3)].transpose() * b.segment<3>(d);
    b0.segment<3>(cs.local[static_cast<std::size_t>(d)]) += local;
  }
  return b0 / cs.sectors;
}

Eigen::VectorXd WaveZeroReduction::expand(const Eigen::VectorXd& x0) const {
  const CyclicSectors& cs = sectors_;
  Eigen::VectorXd x(static_cast<Eigen::Index>(cs.sector.size()));
  for (Eigen::Index d = 0; d < x.size(); d += 3)
    x.segment<3>(d) = frames_[static_cast<std::size_t>(d / 3)] * x0.segment<3>(cs.local[static_cast<std::size_t>(d)]);
  return x;
}

ModalSolution solve_cyclic_modes(const SparseMatrix& K, const Eigen::VectorXd& mass,
                                 const std::optional<RankOne>& rank_one, const CyclicSectors& cs, int modes) {
  const auto t0 = std::chrono::steady_clock::now();
  ModalSolution sol;
  const auto done = [&](Termination t, std::string m) {
    sol.termination = t;
    sol.message = std::move(m);
    sol.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return sol;
  };
  const int n = static_cast<int>(K.rows()), N = cs.sectors, s = cs.sector_dof;
  if (n != static_cast<int>(cs.sector.size()) || mass.size() != n) return done(Termination::kFailure, "size mismatch");
  if (modes < 1) return done(Termination::kFailure, "modes must be >= 1");
  const double delta = 2.0 * std::numbers::pi / N;

  const std::vector<Eigen::Matrix3d> frames = node_frames(cs);  // u_global = R u_local per node
  Eigen::VectorXd m0(s), dv0 = Eigen::VectorXd::Zero(s);
  for (int d = 0; d < n; d += 3) {
    if (cs.sector[static_cast<std::size_t>(d)] != 0) continue;
    const int a = cs.local[static_cast<std::size_t>(d)];
    m0.segment<3>(a) = mass.segment<3>(d);
    if (rank_one) dv0.segment<3>(a) = frames[static_cast<std::size_t>(d / 3)].transpose() * rank_one->u.segment<3>(d);
  }
  const Eigen::VectorXd m_inv_sqrt = m0.cwiseSqrt().cwiseInverse();
  // The entries K(0 a, k b) of sector 0's rows in the node frames, R_r^T K R_c block by block,
  // with a >= b (the lower triangle of every K_n), and the same read from sector 1's rows,
  // which must be equal: the check that K is block circulant. K's stored lower triangle stands
  // for both (r, c) and (c, r); only rows of sectors 0 and 1 are visited.
  std::map<std::array<int, 3>, double> rows0, rows1;  // (a, b, offset) -> M0^-1/2 K M0^-1/2
  double largest = 0.0;
  for_each_local_entry(K, cs, frames, 2, [&](int sector, int a, int b, int offset, double value) {
    if (a < b || value == 0.0) return;
    (sector == 0 ? rows0 : rows1)[{a, b, offset}] += m_inv_sqrt[a] * value * m_inv_sqrt[b];
  });
  for (const auto& [key, v] : rows0) largest = std::max(largest, std::abs(v));
  int w = 0;
  std::vector<WaveEntry> entries;
  entries.reserve(rows0.size());
  for (const auto& [key, v] : rows0) {
    const auto other = rows1.find(key);
    const double diff = std::abs(v - (other == rows1.end() ? 0.0 : other->second));
    if (diff > 1e-9 * largest) {
      std::ostringstream m;
      m << "the tangent is not block circulant: local entry (" << key[0] << ", " << key[1] << ") at sector offset "
        << key[2] << " differs by " << diff << " between the rows of sectors 0 and 1 (largest entry " << largest << ", mass-scaled)";
      return done(Termination::kFailure, m.str());
    }
    entries.push_back({key[0], key[1], key[2], v});
    w = std::max(w, key[0] - key[1]);
  }
  if (rows1.size() != rows0.size()) {
    for (const auto& [key, v] : rows1)
      if (!rows0.count(key) && std::abs(v) > 1e-9 * largest)
        return done(Termination::kFailure, "the tangent is not block circulant: sector 1 couples (" + std::to_string(key[0]) +
                                               ", " + std::to_string(key[1]) + ") at an offset sector 0 does not");
  }
  const Eigen::VectorXd g = m_inv_sqrt.cwiseProduct(dv0);  // the gas vector, scaled as H
  const double gas = rank_one ? N * rank_one->c : 0.0;      // enters wave 0 only

  // per wave: the lowest eigenvalues of H_n by Lanczos on (H_n - sigma)^-1, more where the
  // global cut-off needs them (a wave whose highest found eigenvalue lies below it)
  const int waves = N / 2 + 1;
  const auto multiplicity = [&](int wave) { return wave == 0 || 2 * wave == N ? 1 : 2; };
  std::vector<WaveModes> found(static_cast<std::size_t>(waves));
  std::vector<int> wanted(static_cast<std::size_t>(waves), std::min(s, 2));
  std::vector<bool> stale(static_cast<std::size_t>(waves), true);
  // the `modes`-th lowest eigenvalue found so far, counting pairs twice (infinite while fewer
  // are known): it only falls as more are found, so a wave found above it stays unwanted
  const auto cut_off = [&]() {
    std::vector<double> lambda;
    for (int wave = 0; wave < waves; ++wave)
      for (double l : found[static_cast<std::size_t>(wave)].lambda)
        for (int q = 0; q < multiplicity(wave); ++q) lambda.push_back(l);
    if (static_cast<int>(lambda.size()) < modes) return std::numeric_limits<double>::infinity();
    std::nth_element(lambda.begin(), lambda.begin() + (modes - 1), lambda.end());
    return lambda[static_cast<std::size_t>(modes - 1)];
  };
  for (bool more = true; more;) {
    for (int wave = 0; wave < waves; ++wave) {
      if (!stale[static_cast<std::size_t>(wave)]) continue;
      std::string failure;
      if (!wave_modes(entries, s, w, wave, delta, wave == 0 ? gas : 0.0, g, wanted[static_cast<std::size_t>(wave)],
                      cut_off(), found[static_cast<std::size_t>(wave)], failure))
        return done(Termination::kFailure, "wave " + std::to_string(wave) + ": " + failure);
      stale[static_cast<std::size_t>(wave)] = false;
      sol.operations += found[static_cast<std::size_t>(wave)].operations;
    }
    const double cut = cut_off();
    more = false;
    for (int wave = 0; wave < waves; ++wave) {
      const WaveModes& f = found[static_cast<std::size_t>(wave)];
      if (!f.complete && static_cast<int>(f.lambda.size()) < s && !f.lambda.empty() && f.lambda.back() <= cut) {
        wanted[static_cast<std::size_t>(wave)] = std::min(s, 2 * wanted[static_cast<std::size_t>(wave)]);
        stale[static_cast<std::size_t>(wave)] = more = true;
      }
    }
  }
  std::vector<WaveEigen> all;
  for (int wave = 0; wave < waves; ++wave)
    for (int i = 0; i < static_cast<int>(found[static_cast<std::size_t>(wave)].lambda.size()); ++i)
      all.push_back({found[static_cast<std::size_t>(wave)].lambda[static_cast<std::size_t>(i)], wave, i});
  std::sort(all.begin(), all.end(), [](const WaveEigen& a, const WaveEigen& b) {
    return a.omega2 < b.omega2 || (a.omega2 == b.omega2 && a.wave < b.wave);
  });
  int count = 0;
  std::vector<WaveEigen> chosen;
  for (const WaveEigen& e : all) {
    if (count >= modes) break;
    chosen.push_back(e);
    count += std::min(multiplicity(e.wave), modes - count);
  }

  // the shapes: phi of the wave expanded around, u(k b) = R(theta) Re or Im (phi(b) e^(i n k Delta))
  sol.omega2.resize(count);
  sol.frequency_hz.resize(count);
  sol.shapes.resize(n, count);
  int col = 0;
  for (const WaveEigen& e : chosen) {
    // phi^H M0 phi = 1
    Eigen::VectorXcd phi = m_inv_sqrt.cast<Complex>().asDiagonal() * found[static_cast<std::size_t>(e.wave)].vectors.col(e.index);
    const int mult = multiplicity(e.wave);
    if (mult == 1) {
      // a real problem (K_0, K_(N/2)): the vector is real up to one phase, removed
      Eigen::Index big = 0;
      phi.cwiseAbs().maxCoeff(&big);
      phi *= std::conj(phi[big]) / std::abs(phi[big]);
    }
    const double scale = std::sqrt(static_cast<double>(mult) / N);
    std::vector<Complex> phase(static_cast<std::size_t>(N));
    for (int k = 0; k < N; ++k) phase[static_cast<std::size_t>(k)] = scale * std::polar(1.0, e.wave * k * delta);
    for (int part = 0; part < mult && col < count; ++part, ++col) {
      for (int d = 0; d < n; d += 3) {
        const Complex turn = phase[static_cast<std::size_t>(cs.sector[static_cast<std::size_t>(d)])];
        const Eigen::Vector3cd z = turn * phi.segment<3>(cs.local[static_cast<std::size_t>(d)]);
        const Eigen::Vector3d local = part == 0 ? Eigen::Vector3d(z.real()) : Eigen::Vector3d(z.imag());
        sol.shapes.col(col).segment<3>(d) = frames[static_cast<std::size_t>(d / 3)] * local;
      }
      sol.omega2[col] = e.omega2;
      const double f = std::sqrt(std::abs(e.omega2)) / (2.0 * std::numbers::pi);
      sol.frequency_hz[col] = e.omega2 < 0.0 ? -f : f;
    }
  }
  return done(Termination::kConverged, "");
}

}  // namespace fetire
