// Element kernels of the FTire belt structure (ftire/belt_elements.h).
#include "ftire/belt_elements.h"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>
#include <numbers>

namespace ftire {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;

double wrap_angle(double a) {
  // into (-pi, pi]
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

Matrix3d cross_matrix(const Vector3d& w) {
  Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

// phi(w) = atan2(w_x, w_z), the polar angle in the wheel plane, with gradient and Hessian
// (y components zero): dphi/dw = (w_z, 0, -w_x) / r^2,
// d2phi: xx = -2 x z / r^4, zz = 2 x z / r^4, xz = (x^2 - z^2) / r^4
struct PlaneAngle {
  double value = 0.0;
  Vector3d gradient = Vector3d::Zero();
  Matrix3d hessian = Matrix3d::Zero();
};
PlaneAngle plane_angle(const Vector3d& w) {
  PlaneAngle a;
  const double x = w.x(), z = w.z();
  const double r2 = x * x + z * z;
  assert(r2 > 0.0);
  const double r4 = r2 * r2;
  a.value = std::atan2(x, z);
  a.gradient = Vector3d(z / r2, 0.0, -x / r2);
  a.hessian(0, 0) = -2.0 * x * z / r4;
  a.hessian(2, 2) = 2.0 * x * z / r4;
  a.hessian(0, 2) = a.hessian(2, 0) = (x * x - z * z) / r4;
  return a;
}

}  // namespace

RimElementStep rim_element_step(const RimElementLaw& law, const RimElementState& previous,
                                double d_prev, double d, double d_rate, double time_step) {
  RimElementStep r;
  // nonlinear spring F_s = k1 d + k2 d|d| + k3 d^3, E_s = k1 d^2/2 + k2 |d|^3/3 + k3 d^4/4
  const double ad = std::abs(d);
  r.force = law.stiffness * d + law.stiffness_quadratic * d * ad + law.stiffness_cubic * d * d * d;
  r.dforce_dd = law.stiffness + 2.0 * law.stiffness_quadratic * ad +
                3.0 * law.stiffness_cubic * d * d;
  r.energy = 0.5 * law.stiffness * d * d + law.stiffness_quadratic * ad * ad * ad / 3.0 +
             0.25 * law.stiffness_cubic * d * d * d * d;

  r.force += law.damping * d_rate;
  r.dforce_drate = law.damping;

  // Maxwell element: c_m dq_m/dt = k_m (d - q_m)
  r.state.maxwell = previous.maxwell;
  if (law.maxwell_stiffness > 0.0) {
    const double km = law.maxwell_stiffness;
    double dfm = km;
    if (std::isinf(time_step)) {
      r.state.maxwell = d;
      dfm = 0.0;
    } else if (time_step > 0.0) {
      assert(law.maxwell_damping > 0.0);
      const double a = time_step * km / law.maxwell_damping;
      r.state.maxwell =
          (previous.maxwell * (1.0 - 0.5 * a) + 0.5 * a * (d_prev + d)) / (1.0 + 0.5 * a);
      dfm = km / (1.0 + 0.5 * a);
    }
    const double stretch = d - r.state.maxwell;
    r.force += km * stretch;
    r.dforce_dd += dfm;
    r.energy += 0.5 * km * stretch * stretch;
  }

  // spring-friction series element, radial return of the slider
  r.state.slip = previous.slip;
  if (law.friction_stiffness > 0.0) {
    const double kf = law.friction_stiffness;
    const double trial = kf * (d - previous.slip);
    double ff = trial;
    if (std::abs(trial) <= law.friction_force) {
      r.dforce_dd += kf;
    } else {
      ff = std::copysign(law.friction_force, trial);
      r.state.slip = d - ff / kf;
    }
    r.force += ff;
    r.energy += 0.5 * ff * ff / kf;
  }
  return r;
}

RimMeasure rim_measure(RimDirection direction, const Vector3d& p, double theta, double radius) {
  RimMeasure m;
  switch (direction) {
    case RimDirection::kRadial: {
      // r = |(x, z)|, dr/dp = (x, 0, z) / r, d2r/dp2 = (I2 - n n^T) / r in the (x, z) plane
      const double r = std::hypot(p.x(), p.z());
      assert(r > 0.0);
      const Vector3d n(p.x() / r, 0.0, p.z() / r);
      m.value = r - radius;
      m.gradient = n;
      m.hessian(0, 0) = (1.0 - n.x() * n.x()) / r;
      m.hessian(2, 2) = (1.0 - n.z() * n.z()) / r;
      m.hessian(0, 2) = m.hessian(2, 0) = -n.x() * n.z() / r;
      break;
    }
    case RimDirection::kTangential: {
      const PlaneAngle a = plane_angle(p);
      m.value = radius * wrap_angle(a.value - theta);
      m.gradient = radius * a.gradient;
      m.hessian = radius * a.hessian;
      break;
    }
    case RimDirection::kLateral:
      m.value = p.y();
      m.gradient = Vector3d::UnitY();
      break;
  }
  return m;
}

NodeRimResult node_rim_element(const RimElementLaw& law, RimDirection direction, double theta,
                               double radius, const RimElementState& previous,
                               const Vector3d& p_prev, const Vector3d& p, const Vector3d& v,
                               double time_step) {
  NodeRimResult r;
  const RimMeasure m = rim_measure(direction, p, theta, radius);
  const double d_prev = rim_measure(direction, p_prev, theta, radius).value;
  const double rate = m.gradient.dot(v);
  r.scalar = rim_element_step(law, previous, d_prev, m.value, rate, time_step);
  const double f = r.scalar.force;
  r.force = -f * m.gradient;
  // dF/dp = F_d g + F_r H v (H symmetric)
  const Vector3d df_dp = r.scalar.dforce_dd * m.gradient + r.scalar.dforce_drate * (m.hessian * v);
  r.dforce_dp = -m.gradient * df_dp.transpose() - f * m.hessian;
  r.dforce_dv = -r.scalar.dforce_drate * m.gradient * m.gradient.transpose();
  return r;
}

FlangeResult flange_spring(const FlangeLaw& law, double side, double width,
                           const Eigen::Vector4d& u, const Eigen::Vector4d& u_dot) {
  assert(side == 1.0 || side == -1.0);
  FlangeResult r;
  const double rho = std::hypot(u(0), u(1));
  assert(rho > 0.0);
  const double nx = u(0) / rho, nz = u(1) / rho;
  // g = rho + s (b/2) beta + kappa b/6 - r_e
  r.gradient << nx, nz, 0.5 * side * width, width / 6.0;
  r.gap = rho + r.gradient(2) * u(2) + r.gradient(3) * u(3) - law.engage_radius;
  if (r.gap >= 0.0) return r;

  const double g = r.gap;
  r.energy = 0.5 * law.stiffness * g * g - law.stiffness_quadratic * g * g * g / 3.0;
  const double spring = -law.stiffness * g + law.stiffness_quadratic * g * g;
  const double force = spring - law.damping * r.gradient.dot(u_dot);
  if (force <= 0.0) return r;  // separating faster than the spring can follow: no pull

  r.force = force;
  r.force_u = force * r.gradient;
  Eigen::Matrix4d h = Eigen::Matrix4d::Zero();
  h(0, 0) = nz * nz / rho;
  h(1, 1) = nx * nx / rho;
  h(0, 1) = h(1, 0) = -nx * nz / rho;
  const double f_g = -law.stiffness + 2.0 * law.stiffness_quadratic * g;
  // dF/du = F_g G - c H u_dot (the rate g_dot = G . u_dot depends on u through G)
  const Eigen::Vector4d df_du = f_g * r.gradient - law.damping * (h * u_dot);
  r.dforce_du = r.gradient * df_du.transpose() + force * h;
  r.dforce_dv = -law.damping * r.gradient * r.gradient.transpose();
  return r;
}

PairResult belt_extension(const Vector3d& p_i, const Vector3d& p_j, double pretension,
                          double stiffness, double rest_length) {
  PairResult r;
  const Vector3d c = p_j - p_i;
  const double l = c.norm();
  assert(l > 0.0);
  const Vector3d e = c / l;
  const double stretch = l - rest_length;
  const double f = pretension + stiffness * stretch;
  r.energy = pretension * stretch + 0.5 * stiffness * stretch * stretch;
  r.force.head<3>() = f * e;
  r.force.tail<3>() = -f * e;
  const Matrix3d ee = e * e.transpose();
  const Matrix3d kl = stiffness * ee + (f / l) * (Matrix3d::Identity() - ee);
  r.jacobian.block<3, 3>(0, 0) = -kl;
  r.jacobian.block<3, 3>(3, 3) = -kl;
  r.jacobian.block<3, 3>(0, 3) = kl;
  r.jacobian.block<3, 3>(3, 0) = kl;
  return r;
}

PairResult pressure_segment(const Vector3d& p_i, const Vector3d& p_j, double pb) {
  PairResult r;
  const double area = 0.5 * (p_i.z() * p_j.x() - p_i.x() * p_j.z());
  r.energy = -pb * area;
  // dA/d(x_i, y_i, z_i, x_j, y_j, z_j) = (-z_j, 0, x_j, z_i, 0, -x_i) / 2
  r.force << -p_j.z(), 0.0, p_j.x(), p_i.z(), 0.0, -p_i.x();
  r.force *= 0.5 * pb;
  // d2A: (x_i, z_j) = -1/2, (z_i, x_j) = +1/2
  r.jacobian(0, 5) = r.jacobian(5, 0) = -0.5 * pb;
  r.jacobian(2, 3) = r.jacobian(3, 2) = 0.5 * pb;
  return r;
}

TripleResult in_plane_bending(const Vector3d& p_0, const Vector3d& p_1, const Vector3d& p_2,
                              double stiffness, double rest_angle) {
  TripleResult r;
  const PlaneAngle pa = plane_angle(p_1 - p_0);
  const PlaneAngle pc = plane_angle(p_2 - p_1);
  const double psi = wrap_angle(pc.value - pa.value);
  const double dpsi = psi - rest_angle;
  // grad psi = S_c^T g_c - S_a^T g_a with a = p_1 - p_0, c = p_2 - p_1
  Eigen::Matrix<double, 9, 1> g;
  g << pa.gradient, -pa.gradient - pc.gradient, pc.gradient;
  // hess psi = S_c^T H_c S_c - S_a^T H_a S_a
  Eigen::Matrix<double, 9, 9> h = Eigen::Matrix<double, 9, 9>::Zero();
  h.block<3, 3>(0, 0) -= pa.hessian;
  h.block<3, 3>(0, 3) += pa.hessian;
  h.block<3, 3>(3, 0) += pa.hessian;
  h.block<3, 3>(3, 3) -= pa.hessian;
  h.block<3, 3>(3, 3) += pc.hessian;
  h.block<3, 3>(3, 6) -= pc.hessian;
  h.block<3, 3>(6, 3) -= pc.hessian;
  h.block<3, 3>(6, 6) += pc.hessian;
  r.energy = 0.5 * stiffness * dpsi * dpsi;
  r.force = -stiffness * dpsi * g;
  r.jacobian = -stiffness * (g * g.transpose() + dpsi * h);
  return r;
}

Eigen::Vector4d out_of_plane_bending_measure(double chord_length, double radius) {
  const double s = 1.0 / (chord_length * chord_length);
  return {s, -2.0 * s, s, -1.0 / radius};
}

Eigen::Vector4d torsion_coupling_measure(double chord_length, double radius) {
  const double s = 1.0 / chord_length;
  return {-s, s, -s / radius, s / radius};
}

NodeInertiaResult node_inertia(double mass, const RimMotion& rim, const Vector3d& p,
                               const Vector3d& v) {
  NodeInertiaResult r;
  const Vector3d& w = rim.angular_velocity;
  const Vector3d& wd = rim.angular_acceleration;
  r.force = -mass * (rim.acceleration + wd.cross(p) + w.cross(w.cross(p)) + 2.0 * w.cross(v));
  const Matrix3d ww = cross_matrix(w);
  r.dforce_dp = -mass * (cross_matrix(wd) + ww * ww);
  r.dforce_dv = -2.0 * mass * ww;
  r.centrifugal_potential = -0.5 * mass * w.cross(p).squaredNorm();
  return r;
}

SectionInertiaResult torsion_inertia(double inertia, double omega_y, double beta) {
  const double jw2 = inertia * omega_y * omega_y;
  const double s = std::sin(beta), c = std::cos(beta);
  return {jw2 * s * c, jw2 * (c * c - s * s), -0.5 * jw2 * s * s};
}

SectionInertiaResult bending_inertia(double inertia, double omega_y, double kappa) {
  const double jw2 = inertia * omega_y * omega_y;
  return {jw2 * kappa, jw2, -0.5 * jw2 * kappa * kappa};
}

}  // namespace ftire
