#include "fetire/mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace fetire {

namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// 8-point Gauss-Legendre on [-1, 1]
constexpr std::array<double, 8> kGx{-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                                    -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                                    0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kGw{0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                    0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                    0.2223810344533745, 0.1012285362903763};

template <class F>
double gauss(F f, double a, double b, int pieces) {
  double sum = 0.0;
  const double h = (b - a) / pieces;
  for (int p = 0; p < pieces; ++p) {
    const double mid = a + (p + 0.5) * h, half = 0.5 * h;
    for (std::size_t i = 0; i < kGx.size(); ++i) sum += kGw[i] * half * f(mid + half * kGx[i]);
  }
  return sum;
}

double overlap(double a0, double a1, double b0, double b1) {
  return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

}  // namespace

std::vector<double> circumferential_angles(int n, const std::optional<CircumferentialGrading>& g) {
  std::vector<double> theta(static_cast<std::size_t>(n));
  if (!g || g->factor == 1.0) {
    const double c = g ? g->centre_rad : 0.0;
    for (int i = 0; i < n; ++i) theta[i] = c + kTwoPi * i / n;
    return theta;
  }
  // dtheta/du = kappa (1 - a bump(u)); bump = 1 at the centre, e^-1 at +/- w from it
  const double c = g->centre_rad, w = g->half_width_rad;
  const double denom = 1.0 - std::cos(w);
  auto bump = [&](double u) { return std::exp(-(1.0 - std::cos(u - c)) / denom); };
  const double g_min = std::exp(-2.0 / denom);
  const double a = (g->factor - 1.0) / (g->factor - g_min);
  std::vector<double> cumulative(static_cast<std::size_t>(n) + 1, 0.0);
  for (int i = 0; i < n; ++i) {
    const double u0 = c + kTwoPi * i / n, u1 = c + kTwoPi * (i + 1) / n;
    cumulative[i + 1] = cumulative[i] + gauss(bump, u0, u1, 4);
  }
  // kappa makes theta(c + 2 pi) = c + 2 pi with the same quadrature sum, so the spacings
  // telescope to 2 pi up to rounding
  const double kappa = kTwoPi / (kTwoPi - a * cumulative[n]);
  for (int i = 0; i < n; ++i) theta[i] = c + kappa * (kTwoPi * i / n - a * cumulative[i]);
  return theta;
}

double TireMesh::shell_area_m2() const {
  double a = 0.0;
  for (const MeshQuad& q : quads) a += q.area_m2;
  return a;
}

double surface_of_revolution_area(const CrossSection& cs) {
  // 2 pi int r ds over both halves = 4 pi int_0^L r ds; per spline segment, where r(s) is smooth
  const int n = static_cast<int>(cs.points().size());
  double half = 0.0;
  for (int k = 0; k + 1 < n; ++k)
    half += gauss([&](double s) { return cs.position(s).x(); }, cs.point_arc_length_m(k),
                  cs.point_arc_length_m(k + 1), 8);
  return 2.0 * kTwoPi * half;
}

std::vector<double> meridional_breakpoints(const TireDesign& design, bool with_tread_edge) {
  const double len = design.cross_section.length_m();
  std::vector<double> b;
  for (std::size_t k = 0; k + 1 < design.regions.size(); ++k) b.push_back(design.regions[k].s_end_m);
  if (with_tread_edge) {
    // the tread edge, unless it (nearly) coincides with a region end: a sliver row of less
    // than kMinRowGap would cost stiffness conditioning for a stiffness error below that width
    constexpr double kMinRowGap = 1e-3;
    const double s_edge = design.cross_section.crown_arc_length_at_y(0.5 * design.tread.width_m);
    bool apart = s_edge > kMinRowGap && s_edge < len - kMinRowGap;
    for (double x : b) apart = apart && std::abs(x - s_edge) >= kMinRowGap;
    if (apart) b.push_back(s_edge);
  }
  std::sort(b.begin(), b.end());
  return b;
}

std::vector<double> meridional_rows(const TireDesign& design, int n_mer) {
  const double len = design.cross_section.length_m();
  const int n_seg = n_mer - 1;
  std::vector<double> sigma(static_cast<std::size_t>(n_mer));
  // intervals of the full meridian: side intervals [b_{k-1}, b_k] (b_0 = 0) on the y < 0 half,
  // their mirrors, and the central one [b_m, 2 L - b_m] across the zenith. Each side interval
  // and its mirror get the same count n_k, so the central count has the parity of n_seg.
  // Candidates in order of preference: with the tread edge, then without; the interval at the
  // rim with two segments, then with one. The bead row is held in position only, so a single
  // segment next to it turns about it as a link with no cross of its own region inside: on
  // the default 205/55 R16 at 25 rows that one segment put out_of_plane_translation 2.3 %
  // above its converged value (docs/fetire-model.md, "Meridional discretization").
  const int central_min = n_seg % 2 == 1 ? 1 : 2;
  // An interval's measure is its length plus rho times the angle its tangent turns through,
  // rho = kTurnWeight L: the greedy then spends rows where the section curves (the side wall,
  // which carries the flexing under load) before the flat crown, and scaled sections get the
  // same rows. On the default 205/55 R16 at 25 rows this gives the side wall (39 deg of turn
  // in 28 mm) its second segment for the crown's third pair: F_z at the nominal deflection
  // then changes by -2.34 % to the mesh twice as fine instead of -3.01 %, the first eight mode
  // families by at most 1.0 % instead of 1.9 %, on 15 % fewer DOF (docs/fetire-model.md,
  // "Meridional discretization"). Any rho in 0.05 - 0.2 L gives those rows there.
  constexpr double kTurnWeight = 0.1;
  for (bool with_tread_edge : {true, false}) {
    const std::vector<double> b = meridional_breakpoints(design, with_tread_edge);
    const int m = static_cast<int>(b.size());
    std::vector<double> length(static_cast<std::size_t>(m) + 1), turn(length.size());
    for (int k = 0; k <= m; ++k) {
      const double s0 = k == 0 ? 0.0 : b[k - 1], s1 = k == m ? len : b[k];
      length[k] = s1 - s0;
      turn[k] = gauss([&](double s) { return std::abs(design.cross_section.curvature(s)); }, s0, s1, 16);
    }
    length[m] *= 2.0;  // the central interval spans both halves
    turn[m] *= 2.0;
    for (int first_min : {2, 1}) {
      if (m == 0 && first_min == 2) continue;
      const int fixed = 2 * (m + first_min - 1) + central_min;  // the minimum counts
      if (n_seg < fixed) continue;  // too few rows for the minimum per interval
      // with the turn weight first; when that would stretch the crown too far, by length alone
      std::vector<int> count;
      bool accepted = false;
      for (double rho : {kTurnWeight * len, 0.0}) {
        count.assign(static_cast<std::size_t>(m) + 1, 1);
        count[m] = central_min;
        if (m > 0) count[0] = first_min;
        // greedy minimax: each step spends 2 segments (one per half, or 2 on the central
        // interval) on the interval with the largest measure per segment
        auto per_segment = [&](int k) { return (length[k] + rho * turn[k]) / count[k]; };
        for (int left = n_seg - fixed; left > 0; left -= 2) {
          int worst = 0;
          for (int k = 1; k <= m; ++k)
            if (per_segment(k) > per_segment(worst)) worst = k;
          count[worst] += worst == m ? 2 : 1;
        }
        // on a coarse meridian the minimum counts of the short intervals can starve the long
        // ones: accept the rows only if no segment exceeds kMaxStretch x the uniform spacing.
        // With the turn weight the flat crown's segments are longer than uniform by design
        // (2.16 x on the default design at 25 rows); 2.5 x still bounds the starvation.
        constexpr double kMaxStretch = 2.5;
        double longest = 0.0;
        for (int k = 0; k <= m; ++k) longest = std::max(longest, length[k] / count[k]);
        if (longest <= kMaxStretch * 2.0 * len / n_seg) {
          accepted = true;
          break;
        }
      }
      if (!accepted) continue;
      int j = 0;
      double start = 0.0;
      for (int k = 0; k < m; ++k) {
        for (int s = 0; s < count[k]; ++s) sigma[j++] = start + length[k] * s / count[k];
        start = b[k];
      }
      for (int s = 0; s < count[m]; ++s) sigma[j++] = start + length[m] * s / count[m];
      // the second half mirrors the first exactly: sigma_(n-1-j) = 2 L - sigma_j
      if (n_mer % 2 == 1) sigma[static_cast<std::size_t>(n_mer / 2)] = len;
      for (int jj = (n_mer + 1) / 2; jj < n_mer; ++jj) sigma[jj] = 2.0 * len - sigma[n_mer - 1 - jj];
      return sigma;
    }
  }
  // fallback for very coarse meshes: uniform rows, regions then by segment midpoint
  for (int j = 0; j < n_mer; ++j) sigma[j] = 2.0 * len * j / n_seg;
  return sigma;
}

TireMesh build_mesh(const TireDesign& design) { return build_mesh(design, design.mesh); }

TireMesh build_mesh(const TireDesign& design, const MeshSettings& settings) {
  if (settings.n_circ < 3 || settings.n_mer < 3)
    throw ftire::InputError("mesh: expected n_circ >= 3 and n_mer >= 3, found " +
                            std::to_string(settings.n_circ) + " x " + std::to_string(settings.n_mer));
  const int k_tread = settings.tread_nodes_per_quad;
  const int m_tread = static_cast<int>(std::lround(std::sqrt(static_cast<double>(k_tread))));
  if (k_tread < 1 || m_tread * m_tread != k_tread)
    throw ftire::InputError("mesh.tread_nodes_per_quad: expected 1, 4, 9 or 16, found " +
                            std::to_string(k_tread));

  const CrossSection& cs = design.cross_section;
  const double len = cs.length_m();
  TireMesh mesh;
  mesh.n_circ = settings.n_circ;
  mesh.n_mer = settings.n_mer;
  mesh.half_length_m = len;
  const int nc = mesh.n_circ, nm = mesh.n_mer;
  auto half_s = [&](double sigma) { return sigma <= len ? sigma : 2.0 * len - sigma; };

  // meridian rows: a row on every region end and on the tread edge (meridional_rows), y
  // mirrored on the first half
  mesh.theta_rad = circumferential_angles(nc, settings.grading);
  mesh.sigma_m = meridional_rows(design, nm);
  mesh.profile_r_m.resize(nm);
  mesh.profile_y_m.resize(nm);
  for (int j = 0; j < nm; ++j) {
    const double sigma = mesh.sigma_m[j];
    const Eigen::Vector2d p = cs.position(half_s(sigma));
    mesh.profile_r_m[j] = p.x();
    mesh.profile_y_m[j] = 2 * j < nm - 1 ? -p.y() : (2 * j == nm - 1 ? 0.0 : p.y());
  }
  mesh.x.resize(static_cast<std::size_t>(nc) * nm);
  for (int i = 0; i < nc; ++i) {
    const double st = std::sin(mesh.theta_rad[i]), ct = std::cos(mesh.theta_rad[i]);
    for (int j = 0; j < nm; ++j)
      mesh.x[mesh.node(i, j)] = {-mesh.profile_r_m[j] * st, mesh.profile_y_m[j], -mesh.profile_r_m[j] * ct};
  }

  // region spans on the full meridian: [s_b, s_e] on the y < 0 half, mirrored on the other
  const int nr = static_cast<int>(design.regions.size());
  struct Span {
    double a0, a1, b0, b1;
  };
  std::vector<Span> spans(nr);
  for (int k = 0; k < nr; ++k) {
    const double sb = design.regions[k].s_begin_m, se = design.regions[k].s_end_m;
    spans[k] = {sb, se, 2.0 * len - se, 2.0 * len - sb};
  }
  auto share = [&](int k, double c0, double c1) {  // length of [c0, c1] inside region k
    const Span& sp = spans[k];
    if (sp.a1 >= sp.b0) return overlap(c0, c1, sp.a0, sp.b1);  // last region: one interval
    return overlap(c0, c1, sp.a0, sp.a1) + overlap(c0, c1, sp.b0, sp.b1);
  };

  // tread zone: |y| <= width / 2 on the crown side of the maximum-width point
  const double s_edge = cs.crown_arc_length_at_y(0.5 * design.tread.width_m);
  const double zone0 = s_edge, zone1 = 2.0 * len - s_edge;
  const double tread_per_area_per_depth = design.tread.rubber_density_kg_m3 * design.tread.net_to_gross;

  mesh.segment_region.resize(nm - 1);
  for (int j = 0; j + 1 < nm; ++j)
    mesh.segment_region[j] = design.region_at(half_s(0.5 * (mesh.sigma_m[j] + mesh.sigma_m[j + 1])));

  mesh.regions.resize(nr);
  for (int k = 0; k < nr; ++k) mesh.regions[k].name = design.regions[k].name;
  mesh.node_mass_kg.assign(mesh.x.size(), 0.0);
  mesh.quads.resize(static_cast<std::size_t>(nc) * (nm - 1));

  for (int i = 0; i < nc; ++i)
    for (int j = 0; j + 1 < nm; ++j) {
      MeshQuad& q = mesh.quads[mesh.quad(i, j)];
      q.i = i;
      q.j = j;
      q.nodes = {mesh.node(i, j), mesh.node(i + 1, j), mesh.node(i + 1, j + 1), mesh.node(i, j + 1)};
      q.region = mesh.segment_region[j];
      const Eigen::Vector3d& x0 = mesh.x[q.nodes[0]];
      const Eigen::Vector3d& x1 = mesh.x[q.nodes[1]];
      const Eigen::Vector3d& x2 = mesh.x[q.nodes[2]];
      const Eigen::Vector3d& x3 = mesh.x[q.nodes[3]];
      // bilinear X(xi, eta) = sum N_a X_a: area = int |X_xi x X_eta| by 2 x 2 Gauss (exact for
      // a planar quad, O(h^4) per quad otherwise)
      auto dxi = [&](double eta) { return 0.25 * ((x1 - x0) * (1 - eta) + (x2 - x3) * (1 + eta)); };
      auto deta = [&](double xi) { return 0.25 * ((x3 - x0) * (1 - xi) + (x2 - x1) * (1 + xi)); };
      const double gp = 1.0 / std::sqrt(3.0);
      q.area_m2 = 0.0;
      for (double xi : {-gp, gp})
        for (double eta : {-gp, gp}) q.area_m2 += dxi(eta).cross(deta(xi)).norm();
      // at the centre X_xi is the mean of two chords, exactly along e_theta(theta_mid)
      q.e1 = dxi(0.0).normalized();
      const Eigen::Vector3d t2 = deta(0.0);
      q.e2 = (t2 - t2.dot(q.e1) * q.e1).normalized();
      q.normal = q.e1.cross(q.e2);

      // masses by exact overlap of the span [sigma_j, sigma_j+1] with regions and tread zone
      const double c0 = mesh.sigma_m[j], c1 = mesh.sigma_m[j + 1], dc = c1 - c0;
      const double s_mid = half_s(0.5 * (c0 + c1));
      const double depth = design.tread.depth.at(cs.position(s_mid).y());
      const double sigma_mid = 0.5 * (c0 + c1);
      q.tread = sigma_mid >= zone0 && sigma_mid <= zone1;
      q.tread_depth_m = q.tread ? depth : 0.0;
      const double t0 = std::max(c0, zone0), t1 = std::min(c1, zone1);
      double lam_mass = 0.0, tread_mass = 0.0;
      for (int k = 0; k < nr; ++k) {
        const double o = share(k, c0, c1) / dc;
        const double ot = t1 > t0 ? share(k, t0, t1) / dc : 0.0;
        const double ml = design.regions[k].laminate.mass_per_area_kg_m2 * q.area_m2 * o;
        const double mt = tread_per_area_per_depth * depth * q.area_m2 * ot;
        lam_mass += ml;
        tread_mass += mt;
        mesh.regions[k].shell_area_m2 += q.area_m2 * o;
        mesh.regions[k].mass_kg += ml + mt;
      }
      q.shell_mass_kg = lam_mass + (q.tread ? 0.0 : tread_mass);
      q.tread_mass_kg = q.tread ? tread_mass : 0.0;
      for (int a = 0; a < 4; ++a) mesh.node_mass_kg[q.nodes[a]] += 0.25 * q.shell_mass_kg;
      mesh.regions[q.region].quads += 1;

      if (q.tread) {
        const double offset = design.regions[q.region].outer_thickness_m() + depth;
        for (int b = 0; b < m_tread; ++b)
          for (int a = 0; a < m_tread; ++a) {
            MeshTreadNode tn;
            tn.quad = mesh.quad(i, j);
            tn.xi = -1.0 + (2.0 * a + 1.0) / m_tread;
            tn.eta = -1.0 + (2.0 * b + 1.0) / m_tread;
            tn.offset_m = offset;
            const double n0 = 0.25 * (1 - tn.xi) * (1 - tn.eta), n1 = 0.25 * (1 + tn.xi) * (1 - tn.eta);
            const double n2 = 0.25 * (1 + tn.xi) * (1 + tn.eta), n3 = 0.25 * (1 - tn.xi) * (1 + tn.eta);
            tn.position = n0 * x0 + n1 * x1 + n2 * x2 + n3 * x3 + offset * q.normal;
            tn.mass_kg = q.tread_mass_kg / k_tread;
            mesh.tread_nodes.push_back(tn);
          }
      }
    }

  for (int j = 0; j < nm; ++j) mesh.regions[design.region_at(half_s(mesh.sigma_m[j]))].nodes += nc;
  mesh.total_mass_kg = 0.0;
  for (double m : mesh.node_mass_kg) mesh.total_mass_kg += m;
  for (const MeshTreadNode& t : mesh.tread_nodes) mesh.total_mass_kg += t.mass_kg;

  mesh.rim.radius_m = mesh.profile_r_m.front();
  mesh.rim.half_width_m = std::abs(mesh.profile_y_m.front());
  mesh.rim.rim = design.rim;
  return mesh;
}

}  // namespace fetire
