// Linearization and hub transfer functions of the standing FTire model (ftire/ftire_linear.h).
#include "ftire/ftire_linear.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <cmath>
#include <functional>
#include <numbers>

#include "ftire/error.h"

namespace ftire {

namespace {

// rim force and moment (tire on rim, rim frame) of one belt evaluation
Eigen::Matrix<double, 6, 1> rim_load(const BeltModel& belt, const BeltConditions& c, const BeltState& prev,
                                     const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                     double time_step = INFINITY) {
  BeltForces f;
  evaluate_belt(belt, c, prev, q, v, time_step, false, f);
  Eigen::Matrix<double, 6, 1> r;
  r << f.rim_force, f.rim_moment;
  return r;
}

// 6 x n central differences of load(x) over the entries of x, step h
Eigen::MatrixXd central_differences(Eigen::VectorXd x, double h,
                                    const std::function<Eigen::Matrix<double, 6, 1>(const Eigen::VectorXd&)>& load) {
  Eigen::MatrixXd out(6, x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    x(k) += h;
    const Eigen::Matrix<double, 6, 1> fp = load(x);
    x(k) -= 2.0 * h;
    const Eigen::Matrix<double, 6, 1> fm = load(x);
    x(k) += h;
    out.col(k) = (fp - fm) / (2.0 * h);
  }
  return out;
}

}  // namespace

FTireLinearization linearize_ftire(const FTireModel& model, const Road& road, const RimPose& pose,
                                   const FTireState& state, double pressure, double contact_step) {
  if (!(contact_step > 0.0)) throw InputError("linearize_ftire: contact_step must be > 0");
  // The dry-friction elements linearized as stuck: a static solution leaves every element that
  // slipped on the way exactly at its limit, |k_f (x - z)| = F_f, where the slip test is
  // decided by round-off; a small oscillation about that state unloads it elastically (stuck).
  // So the linearization takes a belt whose friction limits cannot be reached (the forces at
  // the state are the same: the element's spring force k_f (x - z) is what it carried).
  BeltParameters stuck_parameters = model.belt().parameters();
  for (auto member : {&BeltParameters::radial, &BeltParameters::tangential, &BeltParameters::lateral})
    if ((stuck_parameters.*member).friction_stiffness > 0.0) (stuck_parameters.*member).friction_force = 1e30;
  const BeltModel belt(stuck_parameters);
  BeltConditions c;
  c.pressure = pressure;
  FTireLinearization lin;
  BeltForces f;
  // Maxwell elements relaxed (time step +infinity), the friction elements stuck at their state
  evaluate_belt(belt, c, state.belt, state.belt.position, state.belt.velocity, INFINITY, true, f);
  ContactOptions co;
  co.with_jacobians = true;
  co.time_step = contact_step;
  ContactResult cr;
  evaluate_contact(belt, model.tread(), road, state.time, pose, state.belt.position, state.belt.velocity,
                   state.tread, co, cr);
  lin.contact_stiffness = Eigen::MatrixXd(cr.stiffness);
  lin.contact_damping = Eigen::MatrixXd(cr.damping);
  lin.stiffness = Eigen::MatrixXd(f.stiffness) + lin.contact_stiffness;
  lin.damping = Eigen::MatrixXd(f.damping) + lin.contact_damping;
  lin.mass = belt.mass_diagonal();
  // C_q, C_v by central differences of the rim reaction: it is a sum of element forces, smooth
  // in q and q_dot where the elements stick (steps far below every element's slip travel)
  const double hq = 1e-7, hv = 1e-5;
  const Eigen::VectorXd& q = state.belt.position;
  const Eigen::VectorXd& v = state.belt.velocity;
  lin.force_q = central_differences(q, hq, [&](const Eigen::VectorXd& x) { return rim_load(belt, c, state.belt, x, v); });
  lin.force_v = central_differences(v, hv, [&](const Eigen::VectorXd& x) { return rim_load(belt, c, state.belt, q, x); });
  // Maxwell families: engaged (time step 0) minus relaxed tangents of a belt whose only Maxwell
  // elements are those of one direction
  for (auto member : {&BeltParameters::radial, &BeltParameters::tangential, &BeltParameters::lateral}) {
    const DistributedRimElement& e = belt.parameters().*member;
    if (!(e.maxwell_stiffness > 0.0)) continue;
    BeltParameters only = belt.parameters();
    for (auto other : {&BeltParameters::radial, &BeltParameters::tangential, &BeltParameters::lateral})
      if (other != member) (only.*other).maxwell_stiffness = (only.*other).maxwell_damping = 0.0;
    const BeltModel bm(only);
    BeltForces fe, fr;
    evaluate_belt(bm, c, state.belt, state.belt.position, state.belt.velocity, 0.0, true, fe);
    evaluate_belt(bm, c, state.belt, state.belt.position, state.belt.velocity, INFINITY, true, fr);
    FTireLinearization::Maxwell mx;
    mx.stiffness = Eigen::MatrixXd(fe.stiffness) - Eigen::MatrixXd(fr.stiffness);
    mx.relaxation_time = e.maxwell_damping / e.maxwell_stiffness;
    mx.force_q = central_differences(q, hq, [&](const Eigen::VectorXd& x) {
      return Eigen::Matrix<double, 6, 1>(rim_load(bm, c, state.belt, x, v, 0.0) - rim_load(bm, c, state.belt, x, v));
    });
    lin.maxwell.push_back(std::move(mx));
  }
  return lin;
}

std::vector<std::complex<double>> hub_transfer(const FTireLinearization& lin, const FTireModel& model,
                                               HubInput input, HubOutput output,
                                               const std::vector<double>& frequencies_hz) {
  using C = std::complex<double>;
  const BeltModel& belt = model.belt();
  const int n = belt.dof_count();
  // t: every node translated by one metre along the input axis
  Eigen::VectorXd t = Eigen::VectorXd::Zero(n);
  const int axis = input == HubInput::kX ? kBeltX : input == HubInput::kY ? kBeltY : kBeltZ;
  for (int i = 0; i < belt.node_count(); ++i) t(kBeltDofPerNode * i + axis) = 1.0;
  const Eigen::VectorXd kct = lin.contact_stiffness * t, dct = lin.contact_damping * t;
  const Eigen::VectorXd mt = lin.mass.cwiseProduct(t);
  const int row = static_cast<int>(output);
  // the sparsity of K, D and M: one pattern, factorized per frequency
  std::vector<Eigen::Triplet<C>> pattern;
  std::vector<std::complex<double>> out;
  Eigen::SparseLU<Eigen::SparseMatrix<C>> lu;
  bool analyzed = false;
  for (double fhz : frequencies_hz) {
    if (!(fhz > 0.0)) throw InputError("hub_transfer: frequencies must be > 0");
    const double w = 2.0 * std::numbers::pi * fhz;
    std::vector<C> g;  // Maxwell factors i w tau / (1 + i w tau)
    for (const auto& mx : lin.maxwell) g.push_back(C(0.0, w * mx.relaxation_time) / C(1.0, w * mx.relaxation_time));
    std::vector<Eigen::Triplet<C>> trip;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double k = lin.stiffness(i, j), d = lin.damping(i, j);
        const double m = i == j ? lin.mass(i) : 0.0;
        C km(0.0, 0.0);
        for (std::size_t a = 0; a < g.size(); ++a) km += lin.maxwell[a].stiffness(i, j) * g[a];
        if (k != 0.0 || d != 0.0 || m != 0.0 || km != C(0.0, 0.0))
          trip.emplace_back(i, j, C(-w * w * m - k, -w * d) - km);
      }
    Eigen::SparseMatrix<C> a(n, n);
    a.setFromTriplets(trip.begin(), trip.end());
    a.makeCompressed();
    if (!analyzed) {
      lu.analyzePattern(a);
      analyzed = true;
    }
    lu.factorize(a);
    if (lu.info() != Eigen::Success)
      throw NumericalError("hub_transfer: the dynamic stiffness is singular at " + std::to_string(fhz) + " Hz");
    Eigen::VectorXcd rhs(n);
    for (int i = 0; i < n; ++i) rhs(i) = C(kct(i) + w * w * mt(i), w * dct(i));
    const Eigen::VectorXcd dq = lu.solve(rhs);
    C y(0.0, 0.0);
    for (int k = 0; k < n; ++k) {
      C ck(lin.force_q(row, k), w * lin.force_v(row, k));
      for (std::size_t a = 0; a < g.size(); ++a) ck += lin.maxwell[a].force_q(row, k) * g[a];
      y += ck * dq(k);
    }
    out.push_back(y);
  }
  return out;
}

}  // namespace ftire
