#include "fetire/laminate.h"

#include <Eigen/Cholesky>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "ftire/error.h"

namespace fetire {

namespace {

constexpr double kRubberPoisson = 0.5;  // nu_m: rubber is taken incompressible

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

// "label.field: expected ..., found ..." -- the shape of every InputError message.
[[noreturn]] void reject(const std::string& label, const std::string& field,
                         const std::string& expected, const std::string& found) {
  throw ftire::InputError(label + "." + field + ": expected " + expected + ", found " + found);
}

void require_finite(const std::string& label, const std::string& field, double x) {
  if (!std::isfinite(x)) reject(label, field, "a finite number", num(x));
}

// Halpin-Tsai: M / M_m = (1 + xi eta phi) / (1 - eta phi), eta = (M_c/M_m - 1) / (M_c/M_m + xi).
// xi -> infinity gives the rule of mixtures (Voigt), xi = 0 the inverse rule (Reuss).
double halpin_tsai(double m_cord, double m_matrix, double xi, double phi) {
  const double ratio = m_cord / m_matrix;
  const double eta = (ratio - 1.0) / (ratio + xi);
  return m_matrix * (1.0 + xi * eta * phi) / (1.0 - eta * phi);
}

PlyProperties properties_of(const Ply& ply, const std::string& label) {
  require_finite(label, "thickness_m", ply.thickness_m);
  require_finite(label, "cord_area_m2", ply.cord_area_m2);
  require_finite(label, "cords_per_m", ply.cords_per_m);
  require_finite(label, "angle_rad", ply.angle_rad);
  require_finite(label, "matrix_modulus_pa", ply.matrix_modulus_pa);
  require_finite(label, "cord_mass_density_kg_m3", ply.cord_mass_density_kg_m3);
  require_finite(label, "rubber_mass_density_kg_m3", ply.rubber_mass_density_kg_m3);
  require_finite(label, "loss_factor", ply.loss_factor);
  if (!(ply.thickness_m > 0.0)) reject(label, "thickness_m", "> 0 m", num(ply.thickness_m));
  if (ply.cord_area_m2 < 0.0) reject(label, "cord_area_m2", ">= 0 m^2", num(ply.cord_area_m2));
  if (ply.cords_per_m < 0.0) reject(label, "cords_per_m", ">= 0 1/m", num(ply.cords_per_m));
  if (!(ply.matrix_modulus_pa > 0.0))
    reject(label, "matrix_modulus_pa", "> 0 Pa", num(ply.matrix_modulus_pa));
  if (ply.cord_mass_density_kg_m3 < 0.0)
    reject(label, "cord_mass_density_kg_m3", ">= 0 kg/m^3", num(ply.cord_mass_density_kg_m3));
  if (ply.rubber_mass_density_kg_m3 < 0.0)
    reject(label, "rubber_mass_density_kg_m3", ">= 0 kg/m^3", num(ply.rubber_mass_density_kg_m3));
  if (ply.loss_factor < 0.0) reject(label, "loss_factor", ">= 0", num(ply.loss_factor));

  PlyProperties p;
  // phi = A_cord n_cord / h: cord area per unit width over layer height
  const double phi = ply.cord_area_m2 * ply.cords_per_m / ply.thickness_m;
  if (!(phi >= 0.0 && phi < 1.0))
    reject(label, "cord_volume_fraction", "phi = A_cord n_cord / h in [0, 1)",
           num(phi) + " (A_cord = " + num(ply.cord_area_m2) + " m^2, n_cord = " +
               num(ply.cords_per_m) + " 1/m, h = " + num(ply.thickness_m) + " m)");
  p.cord_volume_fraction = phi;

  const double e_m = ply.matrix_modulus_pa;
  const double g_m = e_m / 3.0;  // G_m = E_m / (2 (1 + nu_m)) with nu_m = 0.5
  if (phi == 0.0) {
    // rubber only: isotropic, the cord fields carry no meaning and are not checked
    p.e1_pa = e_m;
    p.e2_pa = e_m;
    p.g12_pa = g_m;
    p.nu12 = kRubberPoisson;
  } else {
    require_finite(label, "cord_modulus_pa", ply.cord_modulus_pa);
    require_finite(label, "cord_poisson", ply.cord_poisson);
    if (!(ply.cord_modulus_pa > 0.0))
      reject(label, "cord_modulus_pa", "> 0 Pa in a ply with cords", num(ply.cord_modulus_pa));
    if (!(ply.cord_poisson > -1.0 && ply.cord_poisson <= 0.5))
      reject(label, "cord_poisson", "nu_c in (-1, 0.5]", num(ply.cord_poisson));
    const double e_c = ply.cord_modulus_pa;
    const double g_c = e_c / (2.0 * (1.0 + ply.cord_poisson));
    // E1 = E_c phi + E_m (1 - phi); nu12 = phi nu_c + (1 - phi) nu_m
    p.e1_pa = e_c * phi + e_m * (1.0 - phi);
    p.e2_pa = halpin_tsai(e_c, e_m, 2.0, phi);
    p.g12_pa = halpin_tsai(g_c, g_m, 1.0, phi);
    p.nu12 = phi * ply.cord_poisson + (1.0 - phi) * kRubberPoisson;
  }
  p.nu21 = p.nu12 * p.e2_pa / p.e1_pa;
  // Q is positive definite iff E1, E2, G12 > 0 and nu12 nu21 < 1; with the bounds above this
  // holds, but a ply that fails it would make the shell unstable, so it is an input error.
  if (!(p.e2_pa > 0.0 && p.g12_pa > 0.0 && p.nu12 * p.nu21 < 1.0))
    reject(label, "stiffness", "a positive definite ply stiffness (E2 > 0, G12 > 0, nu12 nu21 < 1)",
           "E2 = " + num(p.e2_pa) + " Pa, G12 = " + num(p.g12_pa) +
               " Pa, nu12 nu21 = " + num(p.nu12 * p.nu21));
  p.mass_density_kg_m3 =
      phi * ply.cord_mass_density_kg_m3 + (1.0 - phi) * ply.rubber_mass_density_kg_m3;
  return p;
}

std::string ply_label(const Ply& ply) { return "ply '" + ply.name + "'"; }

}  // namespace

PlyProperties ply_properties(const Ply& ply) { return properties_of(ply, ply_label(ply)); }

Eigen::Matrix3d reduced_stiffness(const PlyProperties& p) {
  const double denom = 1.0 - p.nu12 * p.nu21;
  Eigen::Matrix3d q = Eigen::Matrix3d::Zero();
  q(0, 0) = p.e1_pa / denom;
  q(1, 1) = p.e2_pa / denom;
  q(0, 1) = p.nu12 * p.e2_pa / denom;  // = nu21 E1 / denom: symmetric by nu21 = nu12 E2 / E1
  q(1, 0) = q(0, 1);
  q(2, 2) = p.g12_pa;
  return q;
}

Eigen::Matrix3d rotated_stiffness(const Eigen::Matrix3d& q, double angle_rad) {
  // material-axis strain from shell-frame strain, cord along (c, s):
  //   eps'11 = c^2 eps11 + s^2 eps22 + c s g12, eps'22 = s^2 eps11 + c^2 eps22 - c s g12,
  //   g'12 = -2 c s eps11 + 2 c s eps22 + (c^2 - s^2) g12, i.e. eps' = T eps,
  // and energy invariance eps'^T Q eps' = eps^T Qbar eps gives Qbar = T^T Q T.
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d t;
  // clang-format off
  t << c * c, s * s, c * s,
       s * s, c * c, -c * s,
       -2.0 * c * s, 2.0 * c * s, c * c - s * s;
  // clang-format on
  Eigen::Matrix3d qbar = t.transpose() * q * t;
  // symmetric in exact arithmetic; make it so bit for bit for the solvers downstream
  return 0.5 * (qbar + qbar.transpose());
}

Eigen::Matrix<double, 6, 6> Laminate::abd() const {
  Eigen::Matrix<double, 6, 6> m;
  m << a, b, b, d;
  return m;
}

Laminate laminate_stiffness(const std::vector<Ply>& plies, ReferenceSurface ref) {
  if (plies.empty()) throw ftire::InputError("layer list: expected at least one ply, found none");

  Laminate lam;
  for (const Ply& ply : plies) lam.thickness_m += ply.thickness_m;
  if (ref.kind == ReferenceSurface::Kind::kMidSurface) {
    lam.reference_from_inner_m = 0.5 * lam.thickness_m;
  } else {
    if (!std::isfinite(ref.offset_from_inner_m))
      throw ftire::InputError("reference_surface.offset_from_inner_m: expected a finite number, "
                              "found " + num(ref.offset_from_inner_m));
    lam.reference_from_inner_m = ref.offset_from_inner_m;
  }

  // A = sum Qbar_k (z_k - z_{k-1}), B = 1/2 sum Qbar_k (z_k^2 - z_{k-1}^2),
  // D = 1/3 sum Qbar_k (z_k^3 - z_{k-1}^3), z_0 = -z_ref, z outward
  lam.z_interfaces_m.reserve(plies.size() + 1);
  double z0 = -lam.reference_from_inner_m;
  lam.z_interfaces_m.push_back(z0);
  for (std::size_t k = 0; k < plies.size(); ++k) {
    const Ply& ply = plies[k];
    const PlyProperties p =
        properties_of(ply, "plies[" + std::to_string(k) + "] '" + ply.name + "'");
    const Eigen::Matrix3d qbar = rotated_stiffness(reduced_stiffness(p), ply.angle_rad);
    const double z1 = z0 + ply.thickness_m;
    const double w1 = z1 - z0;
    const double w2 = 0.5 * (z1 * z1 - z0 * z0);
    const double w3 = (z1 * z1 * z1 - z0 * z0 * z0) / 3.0;
    lam.a += w1 * qbar;
    lam.b += w2 * qbar;
    lam.d += w3 * qbar;
    lam.a_loss += (ply.loss_factor * w1) * qbar;
    lam.b_loss += (ply.loss_factor * w2) * qbar;
    lam.d_loss += (ply.loss_factor * w3) * qbar;
    lam.mass_per_area_kg_m2 += p.mass_density_kg_m3 * ply.thickness_m;
    lam.z_interfaces_m.push_back(z1);
    z0 = z1;
  }

  // D* = D - B A^-1 B and its first-order loss counterpart (see laminate.h)
  {
    const Eigen::LDLT<Eigen::Matrix3d> a_inv(lam.a);
    const Eigen::Matrix3d ainv_b = a_inv.solve(lam.b);            // A^-1 B
    const Eigen::Matrix3d ainv_bl = a_inv.solve(lam.b_loss);      // A^-1 B_loss
    lam.d_bending = lam.d - lam.b * ainv_b;
    lam.d_bending_loss = lam.d_loss - lam.b_loss * ainv_b - lam.b * ainv_bl + ainv_b.transpose() * lam.a_loss * ainv_b;
    // exact symmetry (the products are symmetric up to round-off)
    lam.d_bending = 0.5 * (lam.d_bending + lam.d_bending.transpose()).eval();
    lam.d_bending_loss = 0.5 * (lam.d_bending_loss + lam.d_bending_loss.transpose()).eval();
  }

  // moving the reference outward by dz: B' = B - dz A, so B'_ii = 0 at dz = B_ii / A_ii
  const int i = lam.a(1, 1) > lam.a(0, 0) ? 1 : 0;
  lam.neutral_direction = i;
  lam.neutral_from_inner_m = lam.reference_from_inner_m + lam.b(i, i) / lam.a(i, i);
  return lam;
}

RowBending bending_across_row(const Eigen::Matrix3d& d_s, const Eigen::Matrix3d& loss_s, double w_s,
                              const Eigen::Matrix3d& d_n, const Eigen::Matrix3d& loss_n, double w_n) {
  const std::string label = "bending_across_row";
  if (!(w_s >= 0.0 && w_n >= 0.0 && std::abs(w_s + w_n - 1.0) <= 1e-12))
    reject(label, "weights", "w_s, w_n >= 0 with w_s + w_n = 1", num(w_s) + ", " + num(w_n));
  if (!(d_s(1, 1) > 0.0 && d_n(1, 1) > 0.0))
    reject(label, "D22", "> 0 on both sides", num(d_s(1, 1)) + ", " + num(d_n(1, 1)));
  const std::array<const Eigen::Matrix3d*, 2> d = {&d_s, &d_n}, loss = {&loss_s, &loss_n};
  const std::array<double, 2> w = {w_s, w_n};
  // 1 / D22 = sum w_i / D22_i,  D12 = D22 sum w_i D12_i / D22_i
  double c22 = 0.0, r12 = 0.0;
  for (int i = 0; i < 2; ++i) {
    c22 += w[i] / (*d[i])(1, 1);
    r12 += w[i] * (*d[i])(0, 1) / (*d[i])(1, 1);
  }
  const double d22 = 1.0 / c22, d12 = d22 * r12;
  RowBending out;
  out.d = w_s * d_s + w_n * d_n;  // 66, 16, 26: area averages (not carried by a cross)
  out.loss = w_s * loss_s + w_n * loss_n;
  Eigen::Matrix2d dd = Eigen::Matrix2d::Zero(), ll = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 2; ++i) {
    // side i's (kappa11, kappa22) from the cross's (kappa11, kappa22_bar)
    Eigen::Matrix2d t;
    t << 1.0, 0.0, (d12 - (*d[i])(0, 1)) / (*d[i])(1, 1), d22 / (*d[i])(1, 1);
    dd += w[i] * t.transpose() * (*d[i]).topLeftCorner<2, 2>() * t;
    ll += w[i] * t.transpose() * (*loss[i]).topLeftCorner<2, 2>() * t;
  }
  out.d.topLeftCorner<2, 2>() = dd;
  out.loss.topLeftCorner<2, 2>() = ll;
  return out;
}

}  // namespace fetire
