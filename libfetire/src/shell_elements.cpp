#include "fetire/shell_elements.h"

#include <array>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Geometry>

#include "ftire/error.h"

namespace fetire {

namespace {

using Eigen::Matrix2d;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

template <int K>
using NodeVector = Eigen::Matrix<double, 3 * K, 1>;
template <int K>
using NodeMatrix = Eigen::Matrix<double, 3 * K, 3 * K>;
template <int K>
using NodeWeights = Eigen::Matrix<double, K, 1>;

// below this sine of the angle between the two vectors spanning a normal, the reference
// geometry is taken as degenerate (a mesh with such an element is broken, not just coarse)
constexpr double kMinSine = 1e-6;

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

[[noreturn]] void reject(const std::string& element, const std::string& field,
                         const std::string& expected, const std::string& found) {
  throw ftire::InputError(element + "." + field + ": expected " + expected + ", found " + found);
}

template <typename Derived>
void require_finite(const std::string& element, const std::string& field,
                    const Eigen::MatrixBase<Derived>& m) {
  if (!m.allFinite()) reject(element, field, "finite numbers", "a non-finite entry");
}

void require_positive(const std::string& element, const std::string& field, double x,
                      const std::string& unit) {
  if (!(std::isfinite(x) && x > 0.0)) reject(element, field, "> 0 " + unit, num(x));
}

template <int K>
Vector3d node(const NodeVector<K>& x, int a) {
  return x.template segment<3>(3 * a);
}

// s = sum_a w_a x_a (the stencils are sparse, so zero weights are skipped)
template <int K>
Vector3d combine(const NodeVector<K>& x, const NodeWeights<K>& w) {
  Vector3d s = Vector3d::Zero();
  for (int a = 0; a < K; ++a)
    if (w[a] != 0.0) s += w[a] * node<K>(x, a);
  return s;
}

// [a]x with [a]x b = a x b
Matrix3d cross_matrix(const Vector3d& a) {
  Matrix3d m;
  m << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return m;
}

// The unit normal n = m / r of two difference vectors, m = u x v, r = |m|, with
// u = sum_a su_a x_a and v = sum_a sv_a x_a.
struct SpannedNormal {
  Vector3d u, v, n;
  double r = 0.0;
};

template <int K>
SpannedNormal spanned_normal(const NodeVector<K>& x, const NodeWeights<K>& su,
                             const NodeWeights<K>& sv) {
  SpannedNormal s;
  s.u = combine<K>(x, su);
  s.v = combine<K>(x, sv);
  const Vector3d m = s.u.cross(s.v);
  s.r = m.norm();
  assert(s.r > 0.0 && "degenerate normal: the normal-defining nodes are collinear");
  s.n = m / s.r;
  return s;
}

// Every bending measure here is a projection f = n . c with c = sum_a w_a x_a.
// Its node gradient, with t = df/dm = P c / r and P = I - n n^T:
//   df/dx_a = w_a n + su_a (v x t) + sv_a (t x u)
// (dm = du x v + u x dv, and t . (du x v) = du . (v x t), t . (u x dv) = dv . (t x u)).
template <int K>
NodeVector<K> projection_gradient(const SpannedNormal& s, const Vector3d& c,
                                  const NodeWeights<K>& w, const NodeWeights<K>& su,
                                  const NodeWeights<K>& sv) {
  const Vector3d t = (c - s.n * s.n.dot(c)) / s.r;
  const Vector3d fu = s.v.cross(t);
  const Vector3d fv = t.cross(s.u);
  NodeVector<K> g;
  for (int a = 0; a < K; ++a) g.template segment<3>(3 * a) = w[a] * s.n + su[a] * fu + sv[a] * fv;
  return g;
}

// h += scale * d2f/dx2 for f = n . c. Blocks in (c, u, v), with M_u = dm/du = -[v]x and
// M_v = dm/dv = [u]x:
//   f_cm = P / r,   f_mm = -((n . c) P + n (P c)^T + (P c) n^T) / r^2,   f_cc = 0
//   H_cu = f_cm M_u,   H_cv = f_cm M_v,
//   H_uu = M_u^T f_mm M_u,   H_vv = M_v^T f_mm M_v,   H_uv = M_u^T f_mm M_v - [t]x
// (the last term from the bilinear m: t . (du x dv) = du^T (-[t]x) dv), and the node blocks
//   H_ab = T_a H T_b^T,   T_a = [w_a I, su_a I, sv_a I].
template <int K>
void add_projection_hessian(const SpannedNormal& s, const Vector3d& c, const NodeWeights<K>& w,
                            const NodeWeights<K>& su, const NodeWeights<K>& sv, double scale,
                            NodeMatrix<K>& h) {
  const Matrix3d p = Matrix3d::Identity() - s.n * s.n.transpose();
  const Vector3d pc = p * c;
  const Vector3d t = pc / s.r;
  const Matrix3d f_cm = p / s.r;
  const Matrix3d f_mm =
      -(s.n.dot(c) * p + s.n * pc.transpose() + pc * s.n.transpose()) / (s.r * s.r);
  const Matrix3d mu = -cross_matrix(s.v);
  const Matrix3d mv = cross_matrix(s.u);
  const Matrix3d h_cu = f_cm * mu;
  const Matrix3d h_cv = f_cm * mv;
  const Matrix3d f_mm_mu = f_mm * mu;
  const Matrix3d f_mm_mv = f_mm * mv;
  const Matrix3d h_uu = mu.transpose() * f_mm_mu;
  const Matrix3d h_vv = mv.transpose() * f_mm_mv;
  const Matrix3d h_uv = mu.transpose() * f_mm_mv - cross_matrix(t);

  // g_*(b) = (H T_b^T) split into its c, u, v block rows; every stencil node enters u or v
  // (or neither) with weight +-1, so the zero terms are skipped
  std::array<Matrix3d, K> g_c, g_u, g_v;
  for (int b = 0; b < K; ++b) {
    g_c[b] = su[b] * h_cu + sv[b] * h_cv;
    g_u[b] = w[b] * h_cu.transpose();
    g_v[b] = w[b] * h_cv.transpose();
    if (su[b] != 0.0) {
      g_u[b] += su[b] * h_uu;
      g_v[b] += su[b] * h_uv.transpose();
    }
    if (sv[b] != 0.0) {
      g_u[b] += sv[b] * h_uv;
      g_v[b] += sv[b] * h_vv;
    }
  }
  // the upper block triangle, mirrored (H is symmetric)
  for (int b = 0; b < K; ++b)
    for (int a = 0; a <= b; ++a) {
      Matrix3d blk = w[a] * g_c[b];
      if (su[a] != 0.0) blk += su[a] * g_u[b];
      if (sv[a] != 0.0) blk += sv[a] * g_v[b];
      blk *= scale;
      h.template block<3, 3>(3 * a, 3 * b) += blk;
      if (a != b) h.template block<3, 3>(3 * b, 3 * a) += blk.transpose();
    }
}

// weights of the second divided difference at x_1 of the line x_0, x_1, x_2:
//   k = 2 [(x_2 - x_1) / l_21 - (x_1 - x_0) / l_10] / (l_10 + l_21)
// (exact for a quadratic in arc length, also on an unequal spacing)
void second_difference_weights(double l10, double l21, double& w0, double& w1, double& w2) {
  w0 = 2.0 / (l10 * (l10 + l21));
  w2 = 2.0 / (l21 * (l10 + l21));
  w1 = -(w0 + w2);
}

// the difference vectors spanning the normal of each kernel, as node weights
NodeWeights<5> weights5(double a0, double a1, double a2, double a3, double a4) {
  NodeWeights<5> w;
  w << a0, a1, a2, a3, a4;
  return w;
}
NodeWeights<4> weights4(double a0, double a1, double a2, double a3) {
  NodeWeights<4> w;
  w << a0, a1, a2, a3;
  return w;
}
// (function-local statics: safe to use from other translation units' static initializers)
// cross (b, W, E, S, N): u = x_E - x_W, v = x_N - x_S
const NodeWeights<5>& cross_u() {
  static const NodeWeights<5> w = weights5(0, -1, 1, 0, 0);
  return w;
}
const NodeWeights<5>& cross_v() {
  static const NodeWeights<5> w = weights5(0, 0, 0, -1, 1);
  return w;
}
// line (0, 1, 2, minus, plus): u = x_2 - x_0, v = x_plus - x_minus
const NodeWeights<5>& line_u() {
  static const NodeWeights<5> w = weights5(-1, 0, 1, 0, 0);
  return w;
}
const NodeWeights<5>& line_v() {
  static const NodeWeights<5> w = weights5(0, 0, 0, -1, 1);
  return w;
}
// twist quad (00, 10, 01, 11): u = x_11 - x_00, v = x_01 - x_10, c = (x_11 - x_10 - x_01 + x_00)
const NodeWeights<4>& twist_u() {
  static const NodeWeights<4> w = weights4(-1, 0, 0, 1);
  return w;
}
const NodeWeights<4>& twist_v() {
  static const NodeWeights<4> w = weights4(0, -1, 1, 0);
  return w;
}
const NodeWeights<4>& twist_c() {
  static const NodeWeights<4> w = weights4(1, -1, -1, 1);
  return w;
}

template <int K>
void check_normal(const std::string& element, const NodeVector<K>& x_ref, const NodeWeights<K>& su,
                  const NodeWeights<K>& sv) {
  const Vector3d u = combine<K>(x_ref, su);
  const Vector3d v = combine<K>(x_ref, sv);
  const double r = u.cross(v).norm();
  if (!(r > kMinSine * u.norm() * v.norm()))
    reject(
        element, "x_ref", "two non-parallel directions spanning the normal",
        "sine of their angle " + num(u.norm() * v.norm() > 0.0 ? r / (u.norm() * v.norm()) : 0.0));
}

double checked_length(const std::string& element, const Vector3d& d, const std::string& what) {
  const double l = d.norm();
  if (!(l > 0.0)) reject(element, "x_ref", "distinct nodes " + what, "coincident nodes");
  return l;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// MembraneTriangle

MembraneTriangle::MembraneTriangle(const Positions& x_ref, const Eigen::Vector3d& axis1_direction,
                                   const Eigen::Matrix3d& a, double weight)
    : weight_(weight) {
  const std::string el = "MembraneTriangle";
  require_finite(el, "x_ref", x_ref);
  require_finite(el, "axis1_direction", axis1_direction);
  require_finite(el, "a", a);
  require_positive(el, "weight", weight, "");
  if ((a - a.transpose()).cwiseAbs().maxCoeff() > 1e-12 * a.cwiseAbs().maxCoeff())
    reject(el, "a", "a symmetric matrix", "A12 " + num(a(0, 1)) + " vs A21 " + num(a(1, 0)));
  a_ = 0.5 * (a + a.transpose());

  const Vector3d x0 = node<3>(x_ref, 0);
  const Vector3d d1 = node<3>(x_ref, 1) - x0;
  const Vector3d d2 = node<3>(x_ref, 2) - x0;
  const Vector3d m = d1.cross(d2);
  const double r = m.norm();
  if (!(r > kMinSine * d1.norm() * d2.norm()))
    reject(el, "x_ref", "a non-degenerate triangle", "area " + num(0.5 * r) + " m^2");
  n_ = m / r;
  area_ = 0.5 * r;

  // e1: axis1_direction projected onto the triangle plane; e2 = n x e1 (so e1 x e2 = n)
  const Vector3d p = axis1_direction - n_ * n_.dot(axis1_direction);
  if (!(p.norm() > 1e-3 * axis1_direction.norm()))
    reject(el, "axis1_direction", "a direction not normal to the triangle",
           "angle to the plane's normal < 0.06 deg");
  e1_ = p.normalized();
  e2_ = n_.cross(e1_);

  // local coordinates q_a = (X_a - X_0) . (e1, e2); for a linear triangle with 2 A0 = det,
  // g_a = [q_b2 - q_c2, q_c1 - q_b1] / (2 A0), (a, b, c) cyclic
  Eigen::Matrix<double, 2, 3> q;
  q.col(0).setZero();
  q.col(1) << d1.dot(e1_), d1.dot(e2_);
  q.col(2) << d2.dot(e1_), d2.dot(e2_);
  const double two_area =
      (q(0, 1) - q(0, 0)) * (q(1, 2) - q(1, 0)) - (q(0, 2) - q(0, 0)) * (q(1, 1) - q(1, 0));
  for (int ia = 0; ia < 3; ++ia) {
    const int ib = (ia + 1) % 3;
    const int ic = (ia + 2) % 3;
    g_(0, ia) = (q(1, ib) - q(1, ic)) / two_area;
    g_(1, ia) = (q(0, ic) - q(0, ib)) / two_area;
  }
}

MembraneTriangle::Result MembraneTriangle::evaluate(const Positions& x, bool want_hessian) const {
  Result res;
  // F = sum_a x_a g_a^T, columns F1, F2
  Vector3d f1 = Vector3d::Zero();
  Vector3d f2 = Vector3d::Zero();
  for (int ia = 0; ia < 3; ++ia) {
    f1 += g_(0, ia) * node<3>(x, ia);
    f2 += g_(1, ia) * node<3>(x, ia);
  }
  // eps = [E11, E22, 2 E12] with E = (F^T F - I) / 2
  res.strain << 0.5 * (f1.squaredNorm() - 1.0), 0.5 * (f2.squaredNorm() - 1.0), f1.dot(f2);
  res.resultant = a_ * res.strain;
  const double wa = weight_ * area_;
  res.energy = 0.5 * wa * res.strain.dot(res.resultant);

  // dW/dx_a = w A0 F S g_a
  Matrix2d s;
  s << res.resultant(0), res.resultant(2), res.resultant(2), res.resultant(1);
  const Eigen::Matrix<double, 2, 3> sg = s * g_;
  for (int ia = 0; ia < 3; ++ia)
    res.gradient.segment<3>(3 * ia) = wa * (sg(0, ia) * f1 + sg(1, ia) * f2);

  if (!want_hessian) {
    res.hessian.setZero();
    return res;
  }
  // H_ab = w A0 (B_a^T A B_b + (g_a . S g_b) I), filled for b >= a and mirrored
  std::array<Matrix3d, 3> bm;
  for (int ia = 0; ia < 3; ++ia) {
    bm[ia].row(0) = g_(0, ia) * f1.transpose();
    bm[ia].row(1) = g_(1, ia) * f2.transpose();
    bm[ia].row(2) = g_(0, ia) * f2.transpose() + g_(1, ia) * f1.transpose();
  }
  for (int ib = 0; ib < 3; ++ib) {
    const Matrix3d ab = a_ * bm[ib];
    for (int ia = 0; ia <= ib; ++ia) {
      Matrix3d blk = bm[ia].transpose() * ab;
      blk.diagonal().array() += g_.col(ia).dot(sg.col(ib));
      res.hessian.block<3, 3>(3 * ia, 3 * ib) = wa * blk;
      if (ia != ib) res.hessian.block<3, 3>(3 * ib, 3 * ia) = wa * blk.transpose();
    }
  }
  return res;
}

MembraneTriangle::Hessian MembraneTriangle::material_stiffness(const Positions& x,
                                                               const Eigen::Matrix3d& c) const {
  Vector3d f1 = Vector3d::Zero();
  Vector3d f2 = Vector3d::Zero();
  for (int ia = 0; ia < 3; ++ia) {
    f1 += g_(0, ia) * node<3>(x, ia);
    f2 += g_(1, ia) * node<3>(x, ia);
  }
  Eigen::Matrix<double, 3, kDofs> b;  // [B_0, B_1, B_2]
  for (int ia = 0; ia < 3; ++ia) {
    b.block<1, 3>(0, 3 * ia) = g_(0, ia) * f1.transpose();
    b.block<1, 3>(1, 3 * ia) = g_(1, ia) * f2.transpose();
    b.block<1, 3>(2, 3 * ia) = g_(0, ia) * f2.transpose() + g_(1, ia) * f1.transpose();
  }
  return (weight_ * area_) * b.transpose() * c * b;
}

std::array<MembraneTriangle, 4> membrane_quad_triangles(const Eigen::Matrix<double, 12, 1>& x_ref,
                                                        const Eigen::Vector3d& axis1_direction,
                                                        const Eigen::Matrix3d& a) {
  auto make = [&](int t) {
    MembraneTriangle::Positions p;
    for (int k = 0; k < 3; ++k)
      p.segment<3>(3 * k) = x_ref.segment<3>(3 * kMembraneQuadCorners[t][k]);
    // half weight: each diagonal's pair of triangles covers the quad once
    return MembraneTriangle(p, axis1_direction, a, 0.5);
  };
  return {make(0), make(1), make(2), make(3)};
}

// ---------------------------------------------------------------------------------------------
// MembraneQuad

Eigen::Vector2d MembraneQuad::gauss_point(int p) {
  assert(p >= 0 && p < kGaussPoints);
  const double g = 1.0 / std::sqrt(3.0);
  // the same order as the corners: (xi, eta) = (-, -), (+, -), (-, +), (+, +)
  return {(p % 2 == 0 ? -g : g), (p < 2 ? -g : g)};
}

MembraneQuad::MembraneQuad(const Positions& x_ref, const Eigen::Vector3d& axis1_direction,
                           const Eigen::Matrix3d& a) {
  const std::string el = "MembraneQuad";
  require_finite(el, "x_ref", x_ref);
  require_finite(el, "axis1_direction", axis1_direction);
  require_finite(el, "a", a);
  if ((a - a.transpose()).cwiseAbs().maxCoeff() > 1e-12 * a.cwiseAbs().maxCoeff())
    reject(el, "a", "a symmetric matrix", "A12 " + num(a(0, 1)) + " vs A21 " + num(a(1, 0)));
  a_ = 0.5 * (a + a.transpose());

  // node coefficients of u1 = x_,xi, u2 = x_,eta at the centre and u3 = x_,xieta
  const Eigen::Vector4d s1(-0.25, 0.25, -0.25, 0.25);
  const Eigen::Vector4d s2(-0.25, -0.25, 0.25, 0.25);
  const Eigen::Vector4d s3(0.25, -0.25, -0.25, 0.25);
  Eigen::Matrix<double, 3, 4> d;  // X_a - X_0
  for (int ia = 0; ia < 4; ++ia) d.col(ia) = node<4>(x_ref, ia) - node<4>(x_ref, 0);
  const Vector3d u1 = d * s1, u2 = d * s2, u3 = d * s3;

  // convexity: the Jacobian X_,xi x X_,eta must point along the centre normal at every corner
  // (it is bilinear, so then it is positive everywhere on a plane quad)
  const Vector3d m0 = u1.cross(u2);
  if (!(m0.norm() > kMinSine * u1.norm() * u2.norm()))
    reject(el, "x_ref", "a non-degenerate quad", "centre Jacobian " + num(m0.norm()) + " m^2");
  const Vector3d n0 = m0.normalized();
  for (int ia = 0; ia < 4; ++ia) {
    const double xi = ia % 2 == 0 ? -1.0 : 1.0, eta = ia < 2 ? -1.0 : 1.0;
    const Vector3d gx = u1 + eta * u3, ge = u2 + xi * u3;
    const double j = n0.dot(gx.cross(ge));
    if (!(j > kMinSine * gx.norm() * ge.norm()))
      reject(el, "x_ref", "a convex quad numbered (i, j), (i+1, j), (i, j+1), (i+1, j+1)",
             "Jacobian " + num(j) + " m^2 at corner " + std::to_string(ia));
  }

  // H = alpha U1 + beta U2: the least-squares part of U3 in the centre plane
  Matrix2d g0;
  g0 << u1.dot(u1), u1.dot(u2), u1.dot(u2), u2.dot(u2);
  const Vector2d ab = g0.inverse() * Vector2d(u1.dot(u3), u2.dot(u3));
  const Eigen::Vector4d sh = ab(0) * s1 + ab(1) * s2;

  // psi: the angle of axis 1 from m1 = m2 x n at the centre (m2 along U2)
  const Vector3d p = axis1_direction - n0 * n0.dot(axis1_direction);
  if (!(p.norm() > 1e-3 * axis1_direction.norm()))
    reject(el, "axis1_direction", "a direction not normal to the quad",
           "angle to the quad's normal < 0.06 deg");
  const Vector3d a1 = p.normalized();
  const Vector3d m2c = u2.normalized();
  const Vector3d m1c = m2c.cross(n0);
  const double cpsi = a1.dot(m1c), spsi = a1.dot(m2c);
  const double rpsi = std::hypot(cpsi, spsi);
  // the centre's chord / meridional-line angle and material axes (the polar reading below)
  const Vector3d u1c = u1.normalized();
  const double cos_0 = u1c.dot(m2c), sin_0 = std::sqrt(std::max(0.0, 1.0 - cos_0 * cos_0));
  const Vector3d e1c = (cpsi * m1c + spsi * m2c) / rpsi;
  const Vector3d e2c = n0.cross(e1c);

  area_ = 0.0;
  for (int ip = 0; ip < kGaussPoints; ++ip) {
    const Vector2d g = gauss_point(ip);
    const double xi = g(0), eta = g(1);
    Point& pt = pts_[static_cast<size_t>(ip)];
    pt.v = s1 + eta * s3;
    pt.t = s2 + xi * s3;
    pt.p = s1 + eta * sh;
    pt.q = s2 + xi * sh;
    // the same operations as in evaluate, so that the reference strain cancels to the last bit
    const Vector3d vv = d * pt.v, tt = d * pt.t, pp = d * pt.p, qq = d * pt.q;
    pt.ref << vv.squaredNorm(), tt.squaredNorm(), pp.dot(qq);

    // reference frame at the point: Jacobian weight, normal, and the meridional line tt
    const Vector3d m = vv.cross(tt);
    const double w = m.norm();
    w_[static_cast<size_t>(ip)] = w;
    area_ += w;
    const Vector3d n = m / w;
    const Vector3d m2 = tt.normalized();
    const Vector3d m1 = m2.cross(n);
    e1_[static_cast<size_t>(ip)] = (cpsi * m1 + spsi * m2) / rpsi;
    e2_[static_cast<size_t>(ip)] = n.cross(e1_[static_cast<size_t>(ip)]);
    n_[static_cast<size_t>(ip)] = n;

    // Polar reading of the natural strains (see the header): the chord vv and the meridional
    // line tt through the point are material lines, whose reference angle omega_p differs
    // from the centre's omega_0 only because the chord is straight. k2 = 2 E_xieta measures
    // d(P . Q) = d(|P||Q|) cos(omega_p) - |P||Q| sin(omega_p) d(omega); the same angle change
    // d(omega) at the centre's angle gives
    //   k2* = b k2 + |P||Q| (cos w0 - b cos wp) (k0 / |P|^2 + k1 / |Q|^2),  b = sin w0 / sin wp,
    // and the strains are then transformed exactly as at the centre, with the point's lengths.
    const double lv = vv.norm(), lt = tt.norm();
    const double cos_p = vv.dot(tt) / (lv * lt), sin_p = std::sqrt(std::max(0.0, 1.0 - cos_p * cos_p));
    const double b = sin_0 / sin_p, a = cos_0 - b * cos_p;
    Matrix3d polar = Matrix3d::Identity();
    polar.row(2) << a * lt / lv, a * lv / lt, b;
    // covariant basis of the centre's directions with the point's lengths, its contravariant
    // basis, and the material axes at psi from the centre's m1
    const Vector3d gx = lv * u1c, ge = lt * m2c;
    Matrix2d gm;
    gm << gx.dot(gx), gx.dot(ge), gx.dot(ge), ge.dot(ge);
    const Matrix2d gi = gm.inverse();
    const Vector3d gup_xi = gi(0, 0) * gx + gi(0, 1) * ge;
    const Vector3d gup_eta = gi(1, 0) * gx + gi(1, 1) * ge;
    const double c11 = e1c.dot(gup_xi), c12 = e1c.dot(gup_eta);
    const double c21 = e2c.dot(gup_xi), c22 = e2c.dot(gup_eta);
    Matrix3d t;
    t << c11 * c11, c12 * c12, c11 * c12,  //
        c21 * c21, c22 * c22, c21 * c22,   //
        2.0 * c11 * c21, 2.0 * c12 * c22, c11 * c22 + c12 * c21;
    pt.tmat = t * polar;
  }
}

namespace {

// B = d eps / dx at one Gauss point (3 x 12) from the natural strains' node coefficients and
// the current vectors V, T, P, Q: dk_0/dx_a = v_a V, dk_1/dx_a = t_a T, dk_2/dx_a = p_a Q + q_a P
Eigen::Matrix<double, 3, 12> quad_strain_jacobian(const Eigen::Vector4d& v, const Eigen::Vector4d& t,
                                                  const Eigen::Vector4d& p, const Eigen::Vector4d& q,
                                                  const Vector3d& vv, const Vector3d& tt,
                                                  const Vector3d& pp, const Vector3d& qq,
                                                  const Matrix3d& tmat) {
  Eigen::Matrix<double, 3, 12> bk;
  for (int ia = 0; ia < 4; ++ia) {
    bk.block<1, 3>(0, 3 * ia) = v(ia) * vv.transpose();
    bk.block<1, 3>(1, 3 * ia) = t(ia) * tt.transpose();
    bk.block<1, 3>(2, 3 * ia) = p(ia) * qq.transpose() + q(ia) * pp.transpose();
  }
  return tmat * bk;
}

}  // namespace

MembraneQuad::Result MembraneQuad::evaluate(const Positions& x, bool want_hessian) const {
  Result res;
  res.energy = 0.0;
  res.gradient.setZero();
  res.hessian.setZero();
  Eigen::Matrix<double, 3, 4> d;
  for (int ia = 0; ia < 4; ++ia) d.col(ia) = node<4>(x, ia) - node<4>(x, 0);
  for (int ip = 0; ip < kGaussPoints; ++ip) {
    const Point& pt = pts_[static_cast<size_t>(ip)];
    const double w = w_[static_cast<size_t>(ip)];
    const Vector3d vv = d * pt.v, tt = d * pt.t, pp = d * pt.p, qq = d * pt.q;
    // natural strains k = [E_xixi, E_etaeta, 2 E_xieta], material strains eps = T k
    const Vector3d k(0.5 * (vv.squaredNorm() - pt.ref(0)), 0.5 * (tt.squaredNorm() - pt.ref(1)),
                     pp.dot(qq) - pt.ref(2));
    const Vector3d eps = pt.tmat * k;
    const Vector3d nres = a_ * eps;
    res.strain[static_cast<size_t>(ip)] = eps;
    res.resultant[static_cast<size_t>(ip)] = nres;
    res.energy += 0.5 * w * eps.dot(nres);
    const Eigen::Matrix<double, 3, 12> b =
        quad_strain_jacobian(pt.v, pt.t, pt.p, pt.q, vv, tt, pp, qq, pt.tmat);
    res.gradient.noalias() += (w * b.transpose()) * nres;
    if (!want_hessian) continue;
    // material part B^T A B, geometric part (s_0 v v^T + s_1 t t^T + s_2 (p q^T + q p^T)) x I3
    // coefficient-based product: at 12 x 3 x 12 the blocked GEMM kernel costs more than it saves
    res.hessian.noalias() += (b.transpose() * (w * a_)).lazyProduct(b);
    const Vector3d s = w * (pt.tmat.transpose() * nres);
    const Eigen::Matrix4d g = s(0) * pt.v * pt.v.transpose() + s(1) * pt.t * pt.t.transpose() +
                              s(2) * (pt.p * pt.q.transpose() + pt.q * pt.p.transpose());
    for (int ib = 0; ib < 4; ++ib)
      for (int ia = 0; ia < 4; ++ia) res.hessian.block<3, 3>(3 * ia, 3 * ib).diagonal().array() += g(ia, ib);
  }
  return res;
}

MembraneQuad::Hessian MembraneQuad::material_stiffness(const Positions& x, const Eigen::Matrix3d& c) const {
  Hessian h = Hessian::Zero();
  Eigen::Matrix<double, 3, 4> d;
  for (int ia = 0; ia < 4; ++ia) d.col(ia) = node<4>(x, ia) - node<4>(x, 0);
  for (int ip = 0; ip < kGaussPoints; ++ip) {
    const Point& pt = pts_[static_cast<size_t>(ip)];
    const Eigen::Matrix<double, 3, 12> b = quad_strain_jacobian(
        pt.v, pt.t, pt.p, pt.q, d * pt.v, d * pt.t, d * pt.p, d * pt.q, pt.tmat);
    h.noalias() += b.transpose() * (w_[static_cast<size_t>(ip)] * c) * b;
  }
  return h;
}

// ---------------------------------------------------------------------------------------------
// BendingCross

BendingCross::BendingCross(const Positions& x_ref, const Eigen::Matrix3d& d,
                           double tributary_area_m2)
    : area_(tributary_area_m2) {
  const std::string el = "BendingCross";
  require_finite(el, "x_ref", x_ref);
  require_finite(el, "d", d);
  require_positive(el, "tributary_area_m2", tributary_area_m2, "m^2");
  const Vector3d xb = node<5>(x_ref, 0);
  const double lw = checked_length(el, xb - node<5>(x_ref, 1), "b, W");
  const double le = checked_length(el, node<5>(x_ref, 2) - xb, "b, E");
  const double ls = checked_length(el, xb - node<5>(x_ref, 3), "b, S");
  const double ln = checked_length(el, node<5>(x_ref, 4) - xb, "b, N");
  check_normal<5>(el, x_ref, cross_u(), cross_v());

  double ww, wb, we, ws, wn;
  second_difference_weights(lw, le, ww, wb, we);
  w_circ_ = weights5(wb, ww, we, 0, 0);
  second_difference_weights(ls, ln, ws, wb, wn);
  w_mer_ = weights5(wb, 0, 0, ws, wn);

  d_ << d(0, 0), 0.5 * (d(0, 1) + d(1, 0)), 0.5 * (d(0, 1) + d(1, 0)), d(1, 1);
  const SpannedNormal s = spanned_normal<5>(x_ref, cross_u(), cross_v());
  kappa0_ << s.n.dot(combine<5>(x_ref, w_circ_)), s.n.dot(combine<5>(x_ref, w_mer_));
}

BendingCross::Result BendingCross::evaluate(const Positions& x, bool want_hessian) const {
  Result res;
  const SpannedNormal s = spanned_normal<5>(x, cross_u(), cross_v());
  const Vector3d c1 = combine<5>(x, w_circ_);
  const Vector3d c2 = combine<5>(x, w_mer_);
  res.normal = s.n;
  res.curvature << s.n.dot(c1) - kappa0_(0), s.n.dot(c2) - kappa0_(1);
  res.moment = d_ * res.curvature;
  res.energy = 0.5 * area_ * res.curvature.dot(res.moment);

  // dW/dx = A_b J M, J = [dkappa11/dx, dkappa22/dx], M = D kappa
  Eigen::Matrix<double, kDofs, 2> j;
  j.col(0) = projection_gradient<5>(s, c1, w_circ_, cross_u(), cross_v());
  j.col(1) = projection_gradient<5>(s, c2, w_mer_, cross_u(), cross_v());
  res.gradient = area_ * (j * res.moment);

  res.hessian.setZero();
  if (!want_hessian) return res;
  // d2W/dx2 = A_b (J D J^T + sum_i M_i d2kappa_i/dx2); kappa_i is linear in its c_i, so the
  // sum is the Hessian of one projection n . (M_1 c_1 + M_2 c_2)
  res.hessian.noalias() = (j * (area_ * d_)).lazyProduct(j.transpose());
  add_projection_hessian<5>(s, res.moment(0) * c1 + res.moment(1) * c2,
                            res.moment(0) * w_circ_ + res.moment(1) * w_mer_, cross_u(), cross_v(),
                            area_, res.hessian);
  return res;
}

BendingCross::Hessian BendingCross::material_stiffness(const Positions& x,
                                                       const Eigen::Matrix3d& c) const {
  const SpannedNormal s = spanned_normal<5>(x, cross_u(), cross_v());
  Eigen::Matrix<double, kDofs, 2> j;
  j.col(0) = projection_gradient<5>(s, combine<5>(x, w_circ_), w_circ_, cross_u(), cross_v());
  j.col(1) = projection_gradient<5>(s, combine<5>(x, w_mer_), w_mer_, cross_u(), cross_v());
  Matrix2d c2;
  c2 << c(0, 0), 0.5 * (c(0, 1) + c(1, 0)), 0.5 * (c(0, 1) + c(1, 0)), c(1, 1);
  return j * (area_ * c2) * j.transpose();
}

// ---------------------------------------------------------------------------------------------
// BendingLine

BendingLine::BendingLine(const Positions& x_ref, double stiffness_nm, double tributary_area_m2)
    : d_(stiffness_nm), area_(tributary_area_m2) {
  const std::string el = "BendingLine";
  require_finite(el, "x_ref", x_ref);
  if (!(std::isfinite(stiffness_nm) && stiffness_nm >= 0.0))
    reject(el, "stiffness_nm", ">= 0 N m", num(stiffness_nm));
  require_positive(el, "tributary_area_m2", tributary_area_m2, "m^2");
  const double l10 = checked_length(el, node<5>(x_ref, 1) - node<5>(x_ref, 0), "0, 1");
  const double l21 = checked_length(el, node<5>(x_ref, 2) - node<5>(x_ref, 1), "1, 2");
  check_normal<5>(el, x_ref, line_u(), line_v());
  double w0, w1, w2;
  second_difference_weights(l10, l21, w0, w1, w2);
  w_ = weights5(w0, w1, w2, 0, 0);
  const SpannedNormal s = spanned_normal<5>(x_ref, line_u(), line_v());
  kappa0_ = s.n.dot(combine<5>(x_ref, w_));
}

BendingLine::Result BendingLine::evaluate(const Positions& x, bool want_hessian) const {
  Result res;
  const SpannedNormal s = spanned_normal<5>(x, line_u(), line_v());
  const Vector3d c = combine<5>(x, w_);
  res.curvature = s.n.dot(c) - kappa0_;
  res.moment = d_ * res.curvature;
  res.energy = 0.5 * area_ * res.moment * res.curvature;
  // W = A_b D kappa^2 / 2: dW/dx = A_b M J, d2W/dx2 = A_b (D J J^T + M d2kappa/dx2)
  const Gradient j = projection_gradient<5>(s, c, w_, line_u(), line_v());
  res.gradient = (area_ * res.moment) * j;
  res.hessian.setZero();
  if (!want_hessian) return res;
  res.hessian.noalias() = (area_ * d_) * j * j.transpose();
  add_projection_hessian<5>(s, c, w_, line_u(), line_v(), area_ * res.moment, res.hessian);
  return res;
}

BendingLine::Hessian BendingLine::material_stiffness(const Positions& x, double c) const {
  const SpannedNormal s = spanned_normal<5>(x, line_u(), line_v());
  const Gradient j = projection_gradient<5>(s, combine<5>(x, w_), w_, line_u(), line_v());
  return (area_ * c) * j * j.transpose();
}

// ---------------------------------------------------------------------------------------------
// TwistQuad

TwistQuad::TwistQuad(const Positions& x_ref, const Eigen::Matrix3d& d) : d66_(d(2, 2)) {
  const std::string el = "TwistQuad";
  require_finite(el, "x_ref", x_ref);
  require_finite(el, "d", d);
  const Vector3d x00 = node<4>(x_ref, 0), x10 = node<4>(x_ref, 1);
  const Vector3d x01 = node<4>(x_ref, 2), x11 = node<4>(x_ref, 3);
  a_ = 0.5 * (checked_length(el, x10 - x00, "00, 10") + checked_length(el, x11 - x01, "01, 11"));
  b_ = 0.5 * (checked_length(el, x01 - x00, "00, 01") + checked_length(el, x11 - x10, "10, 11"));
  check_normal<4>(el, x_ref, twist_u(), twist_v());
  const SpannedNormal s = spanned_normal<4>(x_ref, twist_u(), twist_v());
  // A_q = |(X_11 - X_00) x (X_01 - X_10)| / 2, exact for a plane quad
  area_ = 0.5 * s.r;
  // the same operations as in evaluate, so that the reference twist cancels to the last bit
  kappa0_ = s.n.dot(combine<4>(x_ref, NodeWeights<4>(twist_c() / (a_ * b_))));
}

TwistQuad::Result TwistQuad::evaluate(const Positions& x, bool want_hessian) const {
  Result res;
  const NodeWeights<4> w = twist_c() / (a_ * b_);
  const SpannedNormal s = spanned_normal<4>(x, twist_u(), twist_v());
  const Vector3d c = combine<4>(x, w);
  res.twist = s.n.dot(c) - kappa0_;
  res.moment = d66_ * 2.0 * res.twist;
  // W = A_q D66 (2 kappa12)^2 / 2 = 2 A_q D66 kappa12^2: dW/dx = 4 A_q D66 kappa12 J,
  // d2W/dx2 = 4 A_q D66 (J J^T + kappa12 d2kappa12/dx2)
  res.energy = 0.5 * area_ * res.moment * 2.0 * res.twist;
  const double k4 = 4.0 * area_ * d66_;
  const Gradient j = projection_gradient<4>(s, c, w, twist_u(), twist_v());
  res.gradient = (k4 * res.twist) * j;
  res.hessian.setZero();
  if (!want_hessian) return res;
  res.hessian.noalias() = k4 * j * j.transpose();
  add_projection_hessian<4>(s, c, w, twist_u(), twist_v(), k4 * res.twist, res.hessian);
  return res;
}

TwistQuad::Hessian TwistQuad::material_stiffness(const Positions& x,
                                                 const Eigen::Matrix3d& c) const {
  const NodeWeights<4> w = twist_c() / (a_ * b_);
  const SpannedNormal s = spanned_normal<4>(x, twist_u(), twist_v());
  const Gradient j = projection_gradient<4>(s, combine<4>(x, w), w, twist_u(), twist_v());
  return (4.0 * area_ * c(2, 2)) * j * j.transpose();
}

}  // namespace fetire
