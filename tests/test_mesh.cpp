// The FETire mesh: topology, periodicity, rim rows, frames, area convergence, grading, masses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "fetire/mesh.h"

using fetire::MeshSettings;
using fetire::TireDesign;
using fetire::TireMesh;

namespace {

const std::string kRoot = FTIRE_SOURCE_DIR;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

const TireDesign& design_205() {
  static const TireDesign d = fetire::load_tire_design(kRoot + "/designs/205_55R16/design.yaml");
  return d;
}
const TireDesign& design_315() {
  static const TireDesign d = fetire::load_tire_design(kRoot + "/designs/315_80R22.5/design.yaml");
  return d;
}
const TireDesign& design_torus() {
  static const TireDesign d = fetire::load_tire_design(kRoot + "/tests/data/design/torus/design.yaml",
                                                       kRoot + "/tests/data/design/templates");
  return d;
}

MeshSettings settings(int n_circ, int n_mer) {
  MeshSettings s;
  s.n_circ = n_circ;
  s.n_mer = n_mer;
  return s;
}

}  // namespace

TEST(Mesh, CountsAndDegreesOfFreedom) {
  const TireMesh m = fetire::build_mesh(design_205());
  EXPECT_EQ(m.n_circ, 72);
  EXPECT_EQ(m.n_mer, 25);
  EXPECT_EQ(m.node_count(), 1800);
  EXPECT_EQ(m.x.size(), 1800u);
  EXPECT_EQ(m.quads.size(), 72u * 24u);
  EXPECT_EQ(m.free_shell_node_count(), 72 * 23);
  int tread_quads = 0;
  for (const auto& q : m.quads) tread_quads += q.tread ? 1 : 0;
  EXPECT_EQ(m.tread_nodes.size(), 4u * tread_quads);
  EXPECT_EQ(m.dof(), 3 * (72 * 23 + 4 * tread_quads));
  EXPECT_GE(m.dof(), 5000);  // the default mesh is at least the seed's 5130-DOF modal model

  // per-region counts add up to the whole
  int nodes = 0, quads = 0;
  double area = 0.0;
  for (const auto& r : m.regions) nodes += r.nodes, quads += r.quads, area += r.shell_area_m2;
  EXPECT_EQ(nodes, m.node_count());
  EXPECT_EQ(quads, static_cast<int>(m.quads.size()));
  EXPECT_NEAR(area, m.shell_area_m2(), 1e-12);
}

TEST(Mesh, EveryShippedDesignHasAtLeast5000DegreesOfFreedom) {
  for (const char* folder : {"205_55R16", "195_65R15", "225_45R17", "315_80R22.5"}) {
    const TireMesh m = fetire::build_mesh(fetire::load_tire_design(kRoot + "/designs/" + folder + "/design.yaml"));
    EXPECT_GE(m.dof(), 5000) << folder;
  }
}

TEST(Mesh, IsPeriodicAroundTheCircumference) {
  const TireMesh m = fetire::build_mesh(design_205());
  for (int j = 0; j < m.n_mer; ++j) {
    EXPECT_EQ(m.node(m.n_circ, j), m.node(0, j));
    EXPECT_EQ(m.node(-1, j), m.node(m.n_circ - 1, j));
  }
  // the last column of quads closes onto the first column of nodes
  for (int j = 0; j + 1 < m.n_mer; ++j) {
    const auto& q = m.quads[m.quad(m.n_circ - 1, j)];
    EXPECT_EQ(q.nodes[1], m.node(0, j));
    EXPECT_EQ(q.nodes[2], m.node(0, j + 1));
  }
  // uniform spacing, the angles wrapping to 2 pi
  for (int i = 0; i < m.n_circ; ++i) {
    const double next = i + 1 < m.n_circ ? m.theta_rad[i + 1] : m.theta_rad[0] + kTwoPi;
    EXPECT_NEAR(next - m.theta_rad[i], kTwoPi / m.n_circ, 1e-14);
  }
}

TEST(Mesh, RimNodesLieOnTheBeadCircle) {
  const TireDesign& d = design_205();
  const TireMesh m = fetire::build_mesh(d);
  const Eigen::Vector2d bead = d.cross_section.points().front();
  int rim_nodes = 0;
  for (int n = 0; n < m.node_count(); ++n) {
    if (!m.is_rim_node(n)) continue;
    ++rim_nodes;
    const Eigen::Vector3d& x = m.x[n];
    EXPECT_NEAR(std::hypot(x.x(), x.z()), bead.x(), 1e-12);
    EXPECT_NEAR(std::abs(x.y()), bead.y(), 1e-12);
  }
  EXPECT_EQ(rim_nodes, 2 * m.n_circ);
  EXPECT_DOUBLE_EQ(m.rim.radius_m, bead.x());
  EXPECT_DOUBLE_EQ(m.rim.half_width_m, bead.y());
  // j = 0 is the bead at y < 0, j = n_mer - 1 the one at y > 0
  EXPECT_LT(m.x[m.node(0, 0)].y(), 0.0);
  EXPECT_GT(m.x[m.node(0, m.n_mer - 1)].y(), 0.0);
}

TEST(Mesh, FrameAxesAndLocalDirections) {
  const TireMesh m = fetire::build_mesh(design_205());
  // node 0 of the zenith row is the bottom contact point: x = 0, z = -r
  const int jz = m.n_mer / 2;
  const Eigen::Vector3d& bottom = m.x[m.node(0, jz)];
  EXPECT_NEAR(bottom.x(), 0.0, 1e-15);
  EXPECT_NEAR(bottom.y(), 0.0, 1e-15);
  EXPECT_LT(bottom.z(), -0.3);
  for (const auto& q : m.quads) {
    EXPECT_NEAR(q.e1.norm(), 1.0, 1e-12);
    EXPECT_NEAR(q.e2.norm(), 1.0, 1e-12);
    EXPECT_NEAR(q.e1.dot(q.e2), 0.0, 1e-12);
    EXPECT_NEAR((q.e1.cross(q.e2) - q.normal).norm(), 0.0, 1e-12);
    // e1 is the circumferential tangent: perpendicular to the axis and to the radius
    const Eigen::Vector3d c = 0.25 * (m.x[q.nodes[0]] + m.x[q.nodes[1]] + m.x[q.nodes[2]] + m.x[q.nodes[3]]);
    const Eigen::Vector3d radial = Eigen::Vector3d(c.x(), 0.0, c.z()).normalized();
    EXPECT_NEAR(q.e1.y(), 0.0, 1e-12);
    EXPECT_NEAR(q.e1.dot(radial), 0.0, 1e-12);
    // the normal points out of the cavity: outward on the crown, away from y = 0 on the sides
    if (q.tread) {
      EXPECT_GT(q.normal.dot(radial), 0.9);
    }
    EXPECT_GT(q.normal.dot(radial) + q.normal.y() * (c.y() > 0 ? 1.0 : -1.0), 0.0);
  }
}

TEST(Mesh, ShellAreaConvergesToTheSurfaceOfRevolutionAtSecondOrder) {
  // reference: Pappus, 2 pi int r ds over the full meridian, by quadrature on the spline. The
  // bilinear quads cut chords in both directions: the area error is O(h^2), so doubling both
  // node counts must divide it by about 4 (observed order > 1.75). The meridional rows sit on
  // the region ends with whole segment counts per region (meridional_rows), so the rows of
  // 25 and 49 nodes are not nested and the error constant shifts a little between levels:
  // 2.37 at the first level of the 205/55 R16 (its 25 rows leave the sidewall one 28 mm
  // segment, as the rim's interval takes two), 1.8-2.2 beyond.
  for (const TireDesign* d : {&design_205(), &design_torus()}) {
    const double exact = fetire::surface_of_revolution_area(d->cross_section);
    std::vector<double> err;
    // 48 x 25 (the default's meridian) to 384 x 193; below 48 x 25 the order is still rising
    for (int level = 1; level <= 4; ++level) {
      const int k = 1 << level;
      const TireMesh m = fetire::build_mesh(*d, settings(24 * k, 12 * k + 1));
      err.push_back(std::abs(m.shell_area_m2() - exact) / exact);
    }
    for (std::size_t i = 1; i < err.size(); ++i) {
      const double order = std::log2(err[i - 1] / err[i]);
      EXPECT_GT(order, 1.75) << "level " << i << ": " << err[i - 1] << " -> " << err[i];
      EXPECT_LT(order, 2.5) << "level " << i << ": " << err[i - 1] << " -> " << err[i];
    }
    EXPECT_LT(err.back(), 2e-4);
  }
  // and the spline's own area against the exact torus-arc value 2 pi R (r_c (pi - 2 phi0) +
  // 2 R cos phi0), r_c = 0.25, R = 0.06, phi0 = -60 deg: the spline error is O(h^4), far below
  const double R = 0.06, rc = 0.25, phi0 = -std::numbers::pi / 3;
  const double torus = kTwoPi * R * (rc * (std::numbers::pi - 2 * phi0) + 2 * R * std::cos(phi0));
  EXPECT_NEAR(fetire::surface_of_revolution_area(design_torus().cross_section) / torus, 1.0, 1e-5);
}

TEST(Mesh, GradedSpacingSumsToTwoPiAndIsFinestAtTheRefinementAngle) {
  fetire::CircumferentialGrading g;
  g.factor = 4.0;
  g.centre_rad = 0.3;
  g.half_width_rad = 20.0 * std::numbers::pi / 180.0;
  const int n = 90;
  const std::vector<double> th = fetire::circumferential_angles(n, g);
  ASSERT_EQ(th.size(), static_cast<std::size_t>(n));
  EXPECT_DOUBLE_EQ(th[0], g.centre_rad);
  std::vector<double> h(n);
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    h[i] = (i + 1 < n ? th[i + 1] : th[0] + kTwoPi) - th[i];
    EXPECT_GT(h[i], 0.0) << i;  // monotone
    sum += h[i];
  }
  EXPECT_NEAR(sum, kTwoPi, 1e-12);
  const auto [lo, hi] = std::minmax_element(h.begin(), h.end());
  // finest next to node 0 (at the centre angle), coarsest opposite it
  EXPECT_TRUE(lo - h.begin() == 0 || lo - h.begin() == n - 1) << lo - h.begin();
  EXPECT_NEAR(h[n / 2] / *hi, 1.0, 1e-9);  // (far from the zone the spacing is flat)
  // the discrete ratio follows the density ratio `factor` up to the cell averaging
  EXPECT_NEAR(*hi / *lo, g.factor, 0.15 * g.factor);
  // one smooth refinement zone: spacing grows monotonically away from the centre on both sides,
  // neighbours differing by a bounded ratio (no jumps)
  for (int i = 0; i + 1 < n / 2; ++i) {
    EXPECT_GE(h[i + 1], h[i] * (1 - 1e-12)) << i;
    EXPECT_GE(h[n - 2 - i], h[n - 1 - i] * (1 - 1e-12)) << i;
  }
  for (int i = 0; i < n; ++i) EXPECT_LT(std::abs(h[(i + 1) % n] / h[i] - 1.0), 0.4) << i;

  // in the mesh: graded nodes are still periodic and the area still converges to the same value
  MeshSettings s = settings(n, 25);
  s.grading = g;
  const TireMesh m = fetire::build_mesh(design_205(), s);
  EXPECT_NEAR(m.theta_rad[0], g.centre_rad, 1e-15);
  EXPECT_NEAR(m.shell_area_m2() / fetire::surface_of_revolution_area(design_205().cross_section), 1.0, 1e-2);
}

TEST(Mesh, TreadQuadsLieInsideTheTreadWidthOnTheCrown) {
  const TireDesign& d = design_205();
  const TireMesh m = fetire::build_mesh(d);
  const double half = 0.5 * d.tread.width_m;
  int count = 0;
  for (const auto& q : m.quads) {
    const double y_mid = 0.5 * (m.profile_y_m[q.j] + m.profile_y_m[q.j + 1]);
    const double s_mid = 0.5 * (m.sigma_m[q.j] + m.sigma_m[q.j + 1]);
    if (!q.tread) {
      EXPECT_EQ(q.tread_depth_m, 0.0);
      continue;
    }
    ++count;
    EXPECT_LE(std::abs(y_mid), half * 1.05);  // |y| of the line at the midpoint, within the tread
    EXPECT_GT(std::min(s_mid, 2 * m.half_length_m - s_mid), d.cross_section.max_width_arc_length_m());
    EXPECT_NEAR(q.tread_depth_m, d.tread.depth.at(std::abs(y_mid)), 2e-4);
  }
  EXPECT_EQ(count % m.n_circ, 0);
  EXPECT_GT(count, 0);
  // the tread nodes sit on the tread surface: carcass line + outer laminate + depth
  for (const auto& t : m.tread_nodes) {
    const auto& q = m.quads[t.quad];
    EXPECT_NEAR(t.offset_m, d.regions[q.region].outer_thickness_m() + q.tread_depth_m, 1e-15);
    const double r = std::hypot(t.position.x(), t.position.z());
    EXPECT_GT(r, 0.5 * d.overall_diameter_m() - 0.015);  // crown drop towards the tread edge
    EXPECT_LT(r, 0.5 * d.overall_diameter_m() + 1e-3);
  }
}

TEST(Mesh, MassOfThe205_55R16IsInThePublishedRange) {
  // literature: a 205/55 R16 passenger tire weighs about 8-9.5 kg; accepted 7-10 kg
  const TireMesh m = fetire::build_mesh(design_205());
  EXPECT_GT(m.total_mass_kg, 7.0);
  EXPECT_LT(m.total_mass_kg, 10.0);
}

TEST(Mesh, MassOfThe315_80R22_5IsInThePublishedRange) {
  const TireMesh m = fetire::build_mesh(design_315());
  EXPECT_GT(m.total_mass_kg, 55.0);
  EXPECT_LT(m.total_mass_kg, 75.0);
}

TEST(Mesh, MassesAddUpAndConvergeUnderRefinement) {
  const TireDesign& d = design_205();
  const TireMesh m = fetire::build_mesh(d);
  double nodes = 0.0, tread = 0.0, regions = 0.0;
  for (double x : m.node_mass_kg) nodes += x;
  for (const auto& t : m.tread_nodes) tread += t.mass_kg;
  for (const auto& r : m.regions) regions += r.mass_kg;
  EXPECT_NEAR(nodes + tread, m.total_mass_kg, 1e-12);
  EXPECT_NEAR(regions, m.total_mass_kg, 1e-12);
  EXPECT_GT(tread, 0.0);
  // tread rubber: rho x net-to-gross x depth over the tread zone, about 2 kg here
  EXPECT_GT(tread, 1.5);
  EXPECT_LT(tread, 2.5);

  // mass by overlap does not jump when region ends move across nodes: refinement changes it by
  // the O(h^2) area error only
  const TireMesh fine = fetire::build_mesh(d, settings(144, 49));
  const TireMesh finer = fetire::build_mesh(d, settings(288, 97));
  EXPECT_NEAR(fine.total_mass_kg / finer.total_mass_kg, 1.0, 2e-3);
  EXPECT_NEAR(m.total_mass_kg / finer.total_mass_kg, 1.0, 1e-2);
}

TEST(Mesh, RejectsUnusableSettings) {
  MeshSettings s = settings(72, 25);
  s.tread_nodes_per_quad = 3;
  EXPECT_THROW(fetire::build_mesh(design_205(), s), ftire::InputError);
  EXPECT_THROW(fetire::build_mesh(design_205(), settings(2, 25)), ftire::InputError);
}

// Meridional rows (fetire/mesh.h, meridional_rows): a node row on every region end and on the
// tread edge, so every region and the tread zone are unions of whole quad rows and the
// midpoint rule of the region and tread assignment is exact. For every shipped design at its default
// mesh and at refinements: exactly n_mer rows, mirror-symmetric, strictly increasing, a row on
// each breakpoint (to round-off), at least one quad row per region, every quad's whole span in
// its region, and the quad count per region matching the overlap-based area (no region lost,
// none over-represented).
TEST(Mesh, MeridionalRowsLieOnEveryRegionEndAndTheTreadEdge) {
  for (const char* folder : {"205_55R16", "195_65R15", "225_45R17", "315_80R22.5"}) {
    const TireDesign d = fetire::load_tire_design(kRoot + "/designs/" + folder + "/design.yaml");
    const std::vector<double> b = fetire::meridional_breakpoints(d);
    ASSERT_EQ(b.size(), d.regions.size()) << folder;  // region ends + the tread edge
    for (int n_mer : {d.mesh.n_mer, 2 * d.mesh.n_mer - 1, 2 * d.mesh.n_mer, 4 * d.mesh.n_mer - 3}) {
      const TireMesh m = fetire::build_mesh(d, settings(24, n_mer));
      const double len = m.half_length_m, tol = 1e-12;
      ASSERT_EQ(static_cast<int>(m.sigma_m.size()), n_mer);
      EXPECT_EQ(m.sigma_m.front(), 0.0);
      EXPECT_NEAR(m.sigma_m.back(), 2 * len, tol);
      for (int j = 0; j < n_mer; ++j) {
        EXPECT_NEAR(m.sigma_m[j] + m.sigma_m[n_mer - 1 - j], 2 * len, tol) << folder << " " << n_mer << " j " << j;
        if (j + 1 < n_mer) {
          EXPECT_GT(m.sigma_m[j + 1], m.sigma_m[j]) << folder << " " << n_mer << " j " << j;
        }
      }
      // the region ends and the tread edge (every shipped design keeps it at its default 25
      // rows: no segment beyond 2 x the uniform spacing)
      for (double s : b) {
        double nearest = 1.0;
        for (double sigma : m.sigma_m) nearest = std::min({nearest, std::abs(sigma - s), std::abs(sigma - (2 * len - s))});
        EXPECT_LT(nearest, tol) << folder << " n_mer " << n_mer << ": no row at s = " << s;
      }
      for (std::size_t k = 0; k < d.regions.size(); ++k) {
        EXPECT_GE(m.regions[k].quads, m.n_circ) << folder << " n_mer " << n_mer << " " << d.regions[k].name;
        double area = 0.0;  // quads by midpoint against the exact overlap area
        for (const auto& q : m.quads)
          if (q.region == static_cast<int>(k)) area += q.area_m2;
        EXPECT_NEAR(area, m.regions[k].shell_area_m2, 1e-12) << folder << " " << d.regions[k].name;
      }
      for (int j = 0; j + 1 < n_mer; ++j) {
        // both ends of every segment in its region (the ends themselves may be breakpoints)
        const auto half = [&](double sigma) { return sigma <= len ? sigma : 2 * len - sigma; };
        const int r = m.segment_region[j];
        for (double sigma : {m.sigma_m[j], m.sigma_m[j + 1]}) {
          const double s = half(sigma);
          EXPECT_GE(s, d.regions[r].s_begin_m - tol) << folder << " " << n_mer << " j " << j;
          EXPECT_LE(s, d.regions[r].s_end_m + tol) << folder << " " << n_mer << " j " << j;
        }
      }
    }
  }
}

// The row counts are spent where the segments' measure (length + 0.1 L x the angle the tangent
// turns through, fetire/mesh.h) is largest, after two segments for the interval at the rim (the
// bead row is held in position only). Checked here from the rows alone, with the turn
// integrated independently (midpoint rule, 400 points per interval; the curvature is bounded,
// so that is exact to 1e-5 of a segment's measure):
// * at the default 25 rows the side wall (39 deg of turn in 28.1 mm) has two segments and the
//   nearly flat crown four (33.1 mm, 2.16 h with h = 2 L / (n_mer - 1)); nothing is longer than
//   the 2.5 h that bounds the crown's stretch;
// * the greedy equidistributes: an interval above its minimum count had the largest measure
//   per segment before its last step, so its measure per segment is at least (c - 1) / c
//   (central interval: (c - 2) / c) of the largest; with 97 rows every such interval lies
//   within a factor 0.6 of the largest (a uniform measure density);
// * at 25 rows the shortest segment is the shortest breakpoint interval (the tread edge to the
//   shoulder end, 4.3 mm), not a sliver.
TEST(Mesh, MeridionalRowsEquidistributeLengthAndTurn) {
  const TireDesign& d = design_205();
  std::vector<double> b = fetire::meridional_breakpoints(d);
  const double len = d.cross_section.length_m(), bead_end = b.front();
  b.insert(b.begin(), 0.0);
  b.push_back(len);
  auto measure = [&](double s0, double s1) {
    double turn = 0.0;
    const int n = 400;
    for (int i = 0; i < n; ++i) turn += std::abs(d.cross_section.curvature(s0 + (i + 0.5) * (s1 - s0) / n));
    return (s1 - s0) * (1.0 + 0.1 * len * turn / n);
  };
  for (int n_mer : {25, 37, 49, 97}) {
    const TireMesh m = fetire::build_mesh(d, settings(24, n_mer));
    const double h = 2 * len / (n_mer - 1);
    // segments per half-meridian interval (the central one counted on the y < 0 half)
    std::vector<int> count(b.size() - 1, 0);
    double longest = 0.0, shortest = 1.0;
    for (int j = 0; j + 1 < n_mer; ++j) {
      longest = std::max(longest, m.sigma_m[j + 1] - m.sigma_m[j]);
      shortest = std::min(shortest, m.sigma_m[j + 1] - m.sigma_m[j]);
      if (m.sigma_m[j + 1] > len + 1e-12) continue;
      const double mid = 0.5 * (m.sigma_m[j] + m.sigma_m[j + 1]);
      for (std::size_t k = 0; k + 1 < b.size(); ++k)
        if (mid > b[k] && mid < b[k + 1]) ++count[k];
    }
    EXPECT_LT(longest, 2.5 * h) << n_mer;
    EXPECT_LT(m.sigma_m[1], 0.5 * bead_end + 1e-12) << n_mer << ": one segment in the interval at the rim";
    std::vector<double> per_segment(count.size());
    for (std::size_t k = 0; k < count.size(); ++k) {
      ASSERT_GT(count[k], 0) << n_mer << " interval " << k;
      per_segment[k] = measure(b[k], b[k + 1]) / count[k];
    }
    const double largest = *std::max_element(per_segment.begin(), per_segment.end());
    for (std::size_t k = 0; k < count.size(); ++k) {
      const bool central = k + 1 == count.size();
      const int minimum = k == 0 ? 2 : 1;
      if (count[k] <= minimum) continue;
      // the central interval's count here is half of its full count (one half-meridian)
      const double full = central ? 2.0 * count[k] : count[k];
      const double bound = n_mer == 97 ? 0.6 : (full - (central ? 2.0 : 1.0)) / full;
      EXPECT_GE(per_segment[k], bound * largest - 1e-9) << n_mer << " interval " << k;
    }
    if (n_mer == 25) {
      EXPECT_GT(shortest, 4e-3);
      EXPECT_EQ(count[2], 2) << "the side wall";
      EXPECT_EQ(count.back(), 2) << "the crown, per half";
      EXPECT_NEAR(longest / h, 2.16, 0.01);
    }
  }
}

// Too few rows for one segment per interval with no segment longer than 2.5 x the uniform
// spacing: first the rim interval's second segment, then the tread edge is dropped, then the rows fall back to uniform spacing; n_mer
// is always honoured. On the 205/55 R16 (6 region ends and the tread edge per half), 17 rows
// would fit all 15 intervals but leave the crown 2 segments of 62 mm (2.7 x the uniform 23 mm):
// region ends only (crown 4 x 31 mm). 13 and fewer rows: uniform.
TEST(Mesh, CoarseMeridiansFallBackToFewerBreakpointsThenUniformRows) {
  const TireDesign& d = design_205();
  const TireMesh regions_only = fetire::build_mesh(d, settings(24, 17));
  ASSERT_EQ(fetire::meridional_breakpoints(d, true).size(), fetire::meridional_breakpoints(d, false).size() + 1);
  const double s_edge = d.cross_section.crown_arc_length_at_y(0.5 * d.tread.width_m);
  double nearest_edge = 1.0;
  for (double sigma : regions_only.sigma_m) nearest_edge = std::min(nearest_edge, std::abs(sigma - s_edge));
  EXPECT_GT(nearest_edge, 1e-3);
  for (double s : fetire::meridional_breakpoints(d, false)) {
    double nearest = 1.0;
    for (double sigma : regions_only.sigma_m) nearest = std::min(nearest, std::abs(sigma - s));
    EXPECT_LT(nearest, 1e-12) << s;
  }
  for (int n_mer : {5, 9, 13}) {
    const TireMesh m = fetire::build_mesh(d, settings(24, n_mer));
    ASSERT_EQ(static_cast<int>(m.sigma_m.size()), n_mer);
    for (int j = 0; j < n_mer; ++j) EXPECT_NEAR(m.sigma_m[j], 2 * m.half_length_m * j / (n_mer - 1), 1e-15) << n_mer;
  }
}
