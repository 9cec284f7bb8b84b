#include "fetire/fe_model.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <type_traits>

#include "ftire/error.h"

namespace fetire {

namespace {
Eigen::Vector3d node_position(const TireMesh& mesh, int node) { return mesh.x[static_cast<size_t>(node)]; }
}  // namespace

FeModel::FeModel(const TireDesign& design, const TireMesh& mesh, const FeModelOptions& options) : mesh_(mesh) {
  n_shell_ = mesh.node_count();
  const int n_tread = static_cast<int>(mesh.tread_nodes.size());
  const int n_nodes = n_shell_ + n_tread;
  reference_.resize(3 * n_nodes);
  for (int k = 0; k < n_shell_; ++k) reference_.segment<3>(3 * k) = node_position(mesh, k);
  for (int t = 0; t < n_tread; ++t) reference_.segment<3>(3 * (n_shell_ + t)) = mesh.tread_nodes[static_cast<size_t>(t)].position;

  // DOF map: the bead rows are on the rim; everything else has three unknowns
  dof_of_node_.assign(static_cast<size_t>(n_nodes), -1);
  for (int k = 0; k < n_nodes; ++k)
    if (k >= n_shell_ || !mesh.is_rim_node(k)) {
      dof_of_node_[static_cast<size_t>(k)] = n_dof_;
      n_dof_ += 3;
    }
  mass_dof_.resize(n_dof_);
  for (int k = 0; k < n_nodes; ++k) {
    const int d = dof_of(k);
    if (d < 0) continue;
    const double m = k < n_shell_ ? mesh.node_mass_kg[static_cast<size_t>(k)]
                                  : mesh.tread_nodes[static_cast<size_t>(k - n_shell_)].mass_kg;
    mass_dof_.segment<3>(d).setConstant(m);
    free_mass_ += m;
  }

  for (const auto& r : design.regions) {
    a_loss_.push_back(r.laminate.a_loss);
    d_loss_.push_back(r.laminate.d_bending_loss);
  }
  tread_loss_factor_ = design.tread.loss_factor;

  // membrane: each quad split along both diagonals, half weight each. Kernel corner order
  // 0 = (i, j), 1 = (i+1, j), 2 = (i, j+1), 3 = (i+1, j+1); the mesh lists the quad cyclically
  // (i, j), (i+1, j), (i+1, j+1), (i, j+1).
  for (const auto& q : mesh.quads) {
    const std::array<int, 4> corner = {q.nodes[0], q.nodes[1], q.nodes[3], q.nodes[2]};
    Eigen::Matrix<double, 12, 1> xr;
    for (int c = 0; c < 4; ++c) xr.segment<3>(3 * c) = node_position(mesh, corner[static_cast<size_t>(c)]);
    const Laminate& lam = design.regions[static_cast<size_t>(q.region)].laminate;
    if (options.membrane == MembraneElement::kQuadAssumedStrain) {
      membrane_quads_.push_back({MembraneQuad(xr, q.e1, lam.a), corner, q.region});
    } else {
      auto tris = membrane_quad_triangles(xr, q.e1, lam.a);
      for (int t = 0; t < 4; ++t) {
        const auto& cc = kMembraneQuadCorners[static_cast<size_t>(t)];
        membranes_.push_back({tris[static_cast<size_t>(t)],
                              {corner[static_cast<size_t>(cc[0])], corner[static_cast<size_t>(cc[1])],
                               corner[static_cast<size_t>(cc[2])]},
                              q.region});
      }
    }
    // twist on the same quad: corners 00, 10, 01, 11
    TwistQuad::Positions xt;
    for (int c = 0; c < 4; ++c) xt.segment<3>(3 * c) = xr.segment<3>(3 * c);
    twists_.push_back({TwistQuad(xt, lam.d_bending), corner, q.region});
  }

  // bending crosses at every node off the bead rows; tributary area a quarter of each adjacent
  // quad, with the half-cells next to the bead rows added to rows 1 and n_mer - 2
  const int nc = mesh.n_circ, nm = mesh.n_mer;
  for (int i = 0; i < nc; ++i)
    for (int j = 1; j <= nm - 2; ++j) {
      // a cross straddling a region end (a node row on it) stands for a half-cell of each
      // laminate: kappa11 shared, M22 shared, the cross's kappa22 their area average
      // (bending_across_row, laminate.h); the stiffness average would over-stiffen the hinge
      double area_s = 0.0, area_n = 0.0;
      for (int di : {-1, 0})
        for (int dj : {-1, 0}) {
          const double a = mesh.quads[static_cast<size_t>(mesh.quad(i + di, j + dj))].area_m2;
          const double share = (j + dj == 0) || (j + dj == nm - 2) ? 0.5 * a : 0.25 * a;  // + the bead row's quarter
          (dj < 0 ? area_s : area_n) += share;
        }
      const double area = area_s + area_n;
      const int rs = mesh.segment_region[static_cast<size_t>(j - 1)], rn = mesh.segment_region[static_cast<size_t>(j)];
      const Laminate& ls = design.regions[static_cast<size_t>(rs)].laminate;
      const Laminate& ln = design.regions[static_cast<size_t>(rn)].laminate;
      const RowBending d = rs == rn ? RowBending{ln.d_bending, ln.d_bending_loss}
                                    : bending_across_row(ls.d_bending, ls.d_bending_loss, area_s / area,
                                                         ln.d_bending, ln.d_bending_loss, 1.0 - area_s / area);
      const std::array<int, 5> nodes = {mesh.node(i, j), mesh.node(i - 1, j), mesh.node(i + 1, j),
                                        mesh.node(i, j - 1), mesh.node(i, j + 1)};
      BendingCross::Positions xr;
      for (int c = 0; c < 5; ++c) xr.segment<3>(3 * c) = node_position(mesh, nodes[static_cast<size_t>(c)]);
      crosses_.push_back({BendingCross(xr, d.d, area), nodes, d.loss});
    }

  // tread nodes on their quads (mesh xi, eta in (-1, 1); the coupling takes [0, 1])
  const TreadRubber rubber{design.tread.rubber_modulus_pa, design.tread.rubber_density_kg_m3};
  // each node stands for an equal share of its quad: the count is the mesh's, which need not be
  // design.mesh's (build_mesh takes its own settings)
  std::vector<int> per_quad(mesh.quads.size(), 0);
  for (const auto& tn : mesh.tread_nodes) ++per_quad[static_cast<size_t>(tn.quad)];
  for (int t = 0; t < n_tread; ++t) {
    const auto& tn = mesh.tread_nodes[static_cast<size_t>(t)];
    const auto& q = mesh.quads[static_cast<size_t>(tn.quad)];
    TreadNodeInput in;
    in.xi = 0.5 * (tn.xi + 1.0);
    in.eta = 0.5 * (tn.eta + 1.0);
    in.offset_m = tn.offset_m;
    in.depth_m = q.tread_depth_m;
    in.net_to_gross = design.tread.net_to_gross;
    in.tributary_area_m2 = q.area_m2 / per_quad[static_cast<size_t>(tn.quad)];
    in.volume_share_m3 = 0.0;  // the mesh lumped the rubber mass already
    in.progressive_compression = options.tread_progressive_compression;
    treads_.push_back({make_tread_coupling(rubber, in), {q.nodes[0], q.nodes[1], q.nodes[2], q.nodes[3], n_shell_ + t}});
  }

  // the cavity: the shell grid closed by the rim band, normals out of the cavity
  CavityGrid grid;
  grid.n_circ = nc;
  grid.n_mer = nm;
  grid.numbering = GridNumbering::kMeridionalFastest;
  cavity_ = cavity_mesh_from_grid(grid);
  orient_outward(cavity_, reference_.head(3 * n_shell_));
  if (!(cavity_volume(reference_, nullptr, nullptr) > 0.0))
    throw ftire::InputError("the cavity of the mesh has no positive volume (check the cross-section)");
  build_tangent_pattern();
}

FeModel::Counts FeModel::counts() const {
  return {static_cast<int>(membranes_.size()), static_cast<int>(crosses_.size()), static_cast<int>(twists_.size()),
          static_cast<int>(treads_.size()), static_cast<int>(cavity_.quads.size()),
          static_cast<int>(membrane_quads_.size())};
}

Eigen::VectorXd FeModel::positions(const Eigen::VectorXd& u) const { return reference_ + scatter_free(u); }

Eigen::VectorXd FeModel::gather_free(const Eigen::VectorXd& all) const {
  Eigen::VectorXd f(n_dof_);
  for (int k = 0; k < node_count(); ++k)
    if (const int d = dof_of(k); d >= 0) f.segment<3>(d) = all.segment<3>(3 * k);
  return f;
}

Eigen::VectorXd FeModel::scatter_free(const Eigen::VectorXd& free) const {
  Eigen::VectorXd all = Eigen::VectorXd::Zero(reference_.size());
  for (int k = 0; k < node_count(); ++k)
    if (const int d = dof_of(k); d >= 0) all.segment<3>(3 * k) = free.segment<3>(d);
  return all;
}

template <int N>
Eigen::Matrix<double, 3 * N, 1> FeModel::gather(const std::array<int, N>& nodes, const Eigen::VectorXd& x) const {
  Eigen::Matrix<double, 3 * N, 1> xe;
  for (int a = 0; a < N; ++a) xe.template segment<3>(3 * a) = x.segment<3>(3 * nodes[static_cast<size_t>(a)]);
  return xe;
}

template <int N>
void FeModel::scatter(const std::array<int, N>& nodes, const Eigen::Matrix<double, 3 * N, 1>& g,
                      const Eigen::Matrix<double, 3 * N, 3 * N>* h, Eigen::VectorXd& force, Triplets* t) const {
  for (int a = 0; a < N; ++a) {
    const int da = dof_of(nodes[static_cast<size_t>(a)]);
    if (da < 0) continue;
    force.segment<3>(da) += g.template segment<3>(3 * a);
    if (!h) continue;
    for (int b = 0; b < N; ++b) {
      const int db = dof_of(nodes[static_cast<size_t>(b)]);
      if (db < 0 || db > da) continue;  // lower triangle only: row block >= column block
      for (int p = 0; p < 3; ++p)
        for (int q = 0; q < 3; ++q)
          if (da + p >= db + q) t->emplace_back(da + p, db + q, (*h)(3 * a + p, 3 * b + q));
    }
  }
}

// ---------------------------------------------------------------------------------------------
// fast assembly on the fixed pattern

void FeModel::build_tangent_pattern() {
  // node-level lower adjacency: for each free column node b, the free row nodes a with
  // dof(a) > dof(b). DOFs are numbered in node order, so node order is DOF order.
  const int n_nodes = node_count();
  std::vector<std::vector<int>> below(static_cast<size_t>(n_nodes));
  auto couple = [&](const int* nodes, int n) {
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) {
        const int na = nodes[a], nb = nodes[b];
        if (dof_of(na) < 0 || dof_of(nb) < 0 || na <= nb) continue;
        below[static_cast<size_t>(nb)].push_back(na);
      }
  };
  for (const auto& m : membranes_) couple(m.nodes.data(), 3);
  for (const auto& m : membrane_quads_) couple(m.nodes.data(), 4);
  for (const auto& c : crosses_) couple(c.nodes.data(), 5);
  for (const auto& w : twists_) couple(w.nodes.data(), 4);
  for (const auto& t : treads_) couple(t.nodes.data(), 5);
  for (const auto& q : cavity_.quads) couple(q.data(), 4);
  for (const auto& t : cavity_.triangles) couple(t.data(), 3);

  // CSC, column db + q: the node's own rows db + q .. db + 2 (diagonal first), then the three
  // rows of every coupled node below, in ascending order
  std::vector<int> outer(static_cast<size_t>(n_dof_) + 1, 0), inner;
  size_t nnz = 0;
  for (int k = 0; k < n_nodes; ++k) {
    if (dof_of(k) < 0) continue;
    auto& b = below[static_cast<size_t>(k)];
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    nnz += 6 + 9 * b.size();
  }
  inner.reserve(nnz);
  for (int k = 0; k < n_nodes; ++k) {
    const int db = dof_of(k);
    if (db < 0) continue;
    for (int q = 0; q < 3; ++q) {
      outer[static_cast<size_t>(db + q)] = static_cast<int>(inner.size());
      for (int p = q; p < 3; ++p) inner.push_back(db + p);
      for (int a : below[static_cast<size_t>(k)])
        for (int p = 0; p < 3; ++p) inner.push_back(dof_of(a) + p);
    }
  }
  outer[static_cast<size_t>(n_dof_)] = static_cast<int>(inner.size());
  const std::vector<double> zeros(inner.size(), 0.0);
  pattern_ = Eigen::Map<const SparseMatrix>(n_dof_, n_dof_, static_cast<Eigen::Index>(inner.size()), outer.data(),
                                            inner.data(), zeros.data());

  for (const auto& m : membranes_) slots_of<3>(m.nodes, membrane_slots_);
  for (const auto& m : membrane_quads_) slots_of<4>(m.nodes, membrane_quad_slots_);
  for (const auto& c : crosses_) slots_of<5>(c.nodes, cross_slots_);
  for (const auto& w : twists_) slots_of<4>(w.nodes, twist_slots_);
  for (const auto& t : treads_) slots_of<5>(t.nodes, tread_slots_);
  for (const auto& q : cavity_.quads) slots_of<4>(q, cavity_quad_slots_);
  for (const auto& t : cavity_.triangles) slots_of<3>(t, cavity_triangle_slots_);
}

template <int N>
void FeModel::slots_of(const std::array<int, N>& nodes, std::vector<int>& slots) const {
  const int* outer = pattern_.outerIndexPtr();
  const int* inner = pattern_.innerIndexPtr();
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < N; ++b) {
      const int da = dof_of(nodes[static_cast<size_t>(a)]), db = dof_of(nodes[static_cast<size_t>(b)]);
      for (int q = 0; q < 3; ++q) {
        if (da < 0 || db < 0 || db > da) {
          slots.push_back(-1);  // not in the lower triangle (as in scatter())
          continue;
        }
        // first entry of the block in column db + q: row da (off-diagonal block) or the
        // diagonal db + q (the node's own block); the block's rows follow contiguously
        const int row = da == db ? db + q : da;
        const int* begin = inner + outer[db + q];
        const int* end = inner + outer[db + q + 1];
        const int* it = std::lower_bound(begin, end, row);
        assert(it != end && *it == row);
        slots.push_back(static_cast<int>(it - inner));
      }
    }
}

template <int N>
void FeModel::add_at_slots(const int* slots, const std::array<int, N>& nodes,
                           const Eigen::Matrix<double, 3 * N, 3 * N>& h, double scale, double* values) const {
  // the entries scatter() would emit for this element, in the same order
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < N; ++b, slots += 3) {
      if (slots[0] < 0) continue;
      if (nodes[static_cast<size_t>(a)] != nodes[static_cast<size_t>(b)]) {
        for (int q = 0; q < 3; ++q)
          for (int p = 0; p < 3; ++p) values[slots[q] + p] += scale * h(3 * a + p, 3 * b + q);
      } else {
        for (int q = 0; q < 3; ++q)
          for (int p = q; p < 3; ++p) values[slots[q] + p - q] += scale * h(3 * a + p, 3 * b + q);
      }
    }
}

bool FeModel::has_tangent_pattern(const SparseMatrix& K) const {
  if (K.rows() != pattern_.rows() || K.cols() != pattern_.cols() || !K.isCompressed() ||
      K.nonZeros() != pattern_.nonZeros())
    return false;
  if (K.outerIndexPtr() == pattern_.outerIndexPtr()) return true;
  return std::equal(K.outerIndexPtr(), K.outerIndexPtr() + K.cols() + 1, pattern_.outerIndexPtr()) &&
         std::equal(K.innerIndexPtr(), K.innerIndexPtr() + K.nonZeros(), pattern_.innerIndexPtr());
}

void FeModel::prepare_pattern(SparseMatrix& K) const {
  if (has_tangent_pattern(K))
    std::fill(K.valuePtr(), K.valuePtr() + K.nonZeros(), 0.0);
  else
    K = pattern_;
}

bool FeModel::assemble_tangent(const Eigen::VectorXd& x, SparseMatrix& K, InternalEvaluation* out) const {
  prepare_pattern(K);
  double* v = K.valuePtr();
  double energy = 0.0;
  bool valid = true;
  Eigen::VectorXd* force = nullptr;
  if (out) {
    out->tangent.clear();
    out->force.setZero(n_dof_);
    force = &out->force;
  }
  // the internal force exactly as scatter() sums it
  auto add_force = [&](const auto& nodes, const auto& g) {
    if (!force) return;
    for (size_t a = 0; a < nodes.size(); ++a)
      if (const int da = dof_of(nodes[a]); da >= 0) force->segment<3>(da) += g.template segment<3>(3 * static_cast<int>(a));
  };
  // the shell elements of one kind, each with 3 N^2 slots
  auto shell = [&](const auto& elements, const std::vector<int>& slots) {
    const int* s = slots.data();
    for (const auto& e : elements) {
      constexpr int N = static_cast<int>(std::tuple_size_v<std::decay_t<decltype(e.nodes)>>);
      const auto r = e.element.evaluate(gather<N>(e.nodes, x), true);
      energy += r.energy;
      add_force(e.nodes, r.gradient);
      add_at_slots<N>(s, e.nodes, r.hessian, 1.0, v);
      s += 3 * N * N;
    }
  };
  shell(membranes_, membrane_slots_);
  shell(membrane_quads_, membrane_quad_slots_);
  shell(crosses_, cross_slots_);
  shell(twists_, twist_slots_);
  const int* s = tread_slots_.data();
  TreadCouplingEval te;
  for (const auto& tr : treads_) {
    TreadElementPositions xe;
    for (int a = 0; a < 5; ++a) xe.col(a) = x.segment<3>(3 * tr.nodes[static_cast<size_t>(a)]);
    tread_coupling(tr.element, xe, te, true);
    if (!te.valid) valid = false;
    energy += te.energy_j;
    add_force(tr.nodes, te.gradient_n);
    add_at_slots<5>(s, tr.nodes, te.hessian_n_m, 1.0, v);
    s += 75;
  }
  if (!std::isfinite(energy) || (force && !force->allFinite())) valid = false;
  if (out) {
    out->energy_j = energy;
    out->valid = valid;
  }
  return valid;
}

double FeModel::add_cavity_hessian(const Eigen::VectorXd& x, double scale, SparseMatrix& K,
                                   Eigen::VectorXd* gradient) const {
  assert(K.rows() == pattern_.rows() && K.nonZeros() == pattern_.nonZeros());
  const double volume = cavity_volume(x, gradient, nullptr);
  double* v = K.valuePtr();
  const int* s = cavity_quad_slots_.data();
  for (const auto& q : cavity_.quads) {
    if (std::any_of(s, s + 48, [](int k) { return k >= 0; })) {
      const QuadVolume h = quad_volume(x.segment<3>(3 * q[0]), x.segment<3>(3 * q[1]), x.segment<3>(3 * q[2]),
                                       x.segment<3>(3 * q[3]));
      add_at_slots<4>(s, q, h.hessian_m, scale, v);
    }
    s += 48;
  }
  s = cavity_triangle_slots_.data();
  for (const auto& t : cavity_.triangles) {
    const TriangleVolume h = triangle_volume(x.segment<3>(3 * t[0]), x.segment<3>(3 * t[1]), x.segment<3>(3 * t[2]));
    add_at_slots<3>(s, t, h.hessian_m, scale, v);
    s += 27;
  }
  return volume;
}

void FeModel::loss_stiffness(const Eigen::VectorXd& x, SparseMatrix& K) const {
  prepare_pattern(K);
  double* v = K.valuePtr();
  // the shell elements of one kind with their regions' loss matrices, 3 N^2 slots each
  auto shell = [&](const auto& elements, const std::vector<int>& slots, const std::vector<Eigen::Matrix3d>& loss) {
    const int* s = slots.data();
    for (const auto& e : elements) {
      constexpr int N = static_cast<int>(std::tuple_size_v<std::decay_t<decltype(e.nodes)>>);
      const Eigen::Matrix3d* c = nullptr;
      if constexpr (requires { e.loss; })
        c = &e.loss;  // a cross carries its own (two laminates on a region end)
      else
        c = &loss[static_cast<size_t>(e.region)];
      const auto h = e.element.material_stiffness(gather<N>(e.nodes, x), *c);
      add_at_slots<N>(s, e.nodes, h, 1.0, v);
      s += 3 * N * N;
    }
  };
  shell(membranes_, membrane_slots_, a_loss_);
  shell(membrane_quads_, membrane_quad_slots_, a_loss_);
  shell(crosses_, cross_slots_, d_loss_);
  shell(twists_, twist_slots_, d_loss_);
  const int* s = tread_slots_.data();
  TreadCouplingEval te;
  for (const auto& tr : treads_) {
    TreadElementPositions xe;
    for (int a = 0; a < 5; ++a) xe.col(a) = x.segment<3>(3 * tr.nodes[static_cast<size_t>(a)]);
    tread_coupling(tr.element, xe, te, true);
    const Eigen::Matrix<double, 15, 15> h = tread_loss_factor_ * te.hessian_n_m;
    add_at_slots<5>(s, tr.nodes, h, 1.0, v);
    s += 75;
  }
}

// ---------------------------------------------------------------------------------------------

void FeModel::evaluate_internal(const Eigen::VectorXd& x, bool want_tangent, InternalEvaluation& out) const {
  out.energy_j = 0.0;
  out.force.setZero(n_dof_);
  out.tangent.clear();
  out.valid = true;
  Triplets* t = want_tangent ? &out.tangent : nullptr;
  if (want_tangent)
    out.tangent.reserve(membranes_.size() * 45 + membrane_quads_.size() * 78 + crosses_.size() * 120 + twists_.size() * 78 + treads_.size() * 120);
  for (const auto& m : membranes_) {
    auto r = m.element.evaluate(gather<3>(m.nodes, x), want_tangent);
    out.energy_j += r.energy;
    scatter<3>(m.nodes, r.gradient, want_tangent ? &r.hessian : nullptr, out.force, t);
  }
  for (const auto& m : membrane_quads_) {
    auto r = m.element.evaluate(gather<4>(m.nodes, x), want_tangent);
    out.energy_j += r.energy;
    scatter<4>(m.nodes, r.gradient, want_tangent ? &r.hessian : nullptr, out.force, t);
  }
  for (const auto& c : crosses_) {
    auto r = c.element.evaluate(gather<5>(c.nodes, x), want_tangent);
    out.energy_j += r.energy;
    scatter<5>(c.nodes, r.gradient, want_tangent ? &r.hessian : nullptr, out.force, t);
  }
  for (const auto& w : twists_) {
    auto r = w.element.evaluate(gather<4>(w.nodes, x), want_tangent);
    out.energy_j += r.energy;
    scatter<4>(w.nodes, r.gradient, want_tangent ? &r.hessian : nullptr, out.force, t);
  }
  TreadCouplingEval te;
  for (const auto& tr : treads_) {
    TreadElementPositions xe;
    for (int a = 0; a < 5; ++a) xe.col(a) = x.segment<3>(3 * tr.nodes[static_cast<size_t>(a)]);
    tread_coupling(tr.element, xe, te, want_tangent);
    if (!te.valid) out.valid = false;
    out.energy_j += te.energy_j;
    scatter<5>(tr.nodes, te.gradient_n, want_tangent ? &te.hessian_n_m : nullptr, out.force, t);
  }
  if (!std::isfinite(out.energy_j) || !out.force.allFinite()) out.valid = false;
}

Eigen::VectorXd FeModel::internal_force_all_nodes(const Eigen::VectorXd& x) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(x.size());
  auto add = [&f](const auto& nodes, const auto& g) {
    for (size_t a = 0; a < nodes.size(); ++a) f.segment<3>(3 * nodes[a]) += g.template segment<3>(3 * static_cast<int>(a));
  };
  for (const auto& m : membranes_) add(m.nodes, m.element.evaluate(gather<3>(m.nodes, x), false).gradient);
  for (const auto& m : membrane_quads_) add(m.nodes, m.element.evaluate(gather<4>(m.nodes, x), false).gradient);
  for (const auto& c : crosses_) add(c.nodes, c.element.evaluate(gather<5>(c.nodes, x), false).gradient);
  for (const auto& w : twists_) add(w.nodes, w.element.evaluate(gather<4>(w.nodes, x), false).gradient);
  TreadCouplingEval te;
  for (const auto& tr : treads_) {
    TreadElementPositions xe;
    for (int a = 0; a < 5; ++a) xe.col(a) = x.segment<3>(3 * tr.nodes[static_cast<size_t>(a)]);
    tread_coupling(tr.element, xe, te, false);
    add(tr.nodes, te.gradient_n);
  }
  return f;
}

double FeModel::cavity_volume(const Eigen::VectorXd& x, Eigen::VectorXd* gradient, Triplets* hessian) const {
  CavityEval ev;
  const CavityRequest req = hessian ? CavityRequest::kHessian : gradient ? CavityRequest::kGradient : CavityRequest::kValue;
  evaluate_cavity(cavity_, x.head(3 * n_shell_), ev, req);
  if (gradient) {
    gradient->setZero(n_dof_);
    for (int k = 0; k < n_shell_; ++k)
      if (const int d = dof_of(k); d >= 0) gradient->segment<3>(d) = ev.gradient_m2.segment<3>(3 * k);
  }
  if (hessian) {
    hessian->clear();
    hessian->reserve(ev.hessian_m.size() / 2);
    for (const auto& t : ev.hessian_m) {
      const int dr = dof_of(t.row() / 3), dc = dof_of(t.col() / 3);
      if (dr < 0 || dc < 0) continue;
      const int r = dr + t.row() % 3, c = dc + t.col() % 3;
      if (r >= c) hessian->emplace_back(r, c, t.value());
    }
  }
  return ev.volume_m3;
}

void FeModel::loss_stiffness(const Eigen::VectorXd& x, Triplets& out) const {
  out.clear();
  Eigen::VectorXd unused = Eigen::VectorXd::Zero(n_dof_);
  for (const auto& m : membranes_) {
    const auto h = m.element.material_stiffness(gather<3>(m.nodes, x), a_loss_[static_cast<size_t>(m.region)]);
    scatter<3>(m.nodes, Eigen::Matrix<double, 9, 1>::Zero(), &h, unused, &out);
  }
  for (const auto& m : membrane_quads_) {
    const auto h = m.element.material_stiffness(gather<4>(m.nodes, x), a_loss_[static_cast<size_t>(m.region)]);
    scatter<4>(m.nodes, Eigen::Matrix<double, 12, 1>::Zero(), &h, unused, &out);
  }
  for (const auto& c : crosses_) {
    const auto h = c.element.material_stiffness(gather<5>(c.nodes, x), c.loss);
    scatter<5>(c.nodes, Eigen::Matrix<double, 15, 1>::Zero(), &h, unused, &out);
  }
  for (const auto& w : twists_) {
    const auto h = w.element.material_stiffness(gather<4>(w.nodes, x), d_loss_[static_cast<size_t>(w.region)]);
    scatter<4>(w.nodes, Eigen::Matrix<double, 12, 1>::Zero(), &h, unused, &out);
  }
  TreadCouplingEval te;
  for (const auto& tr : treads_) {
    TreadElementPositions xe;
    for (int a = 0; a < 5; ++a) xe.col(a) = x.segment<3>(3 * tr.nodes[static_cast<size_t>(a)]);
    tread_coupling(tr.element, xe, te, true);
    const Eigen::Matrix<double, 15, 15> h = tread_loss_factor_ * te.hessian_n_m;
    scatter<5>(tr.nodes, Eigen::Matrix<double, 15, 1>::Zero(), &h, unused, &out);
  }
}

}  // namespace fetire
