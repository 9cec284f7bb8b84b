#include "fetire/inflation.h"

#include "fetire/cyclic_modal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <utility>

namespace fetire {

namespace {
// a converged increment of at most this many Newton iterations lets a cut-back increment grow
constexpr int kEasyIterations = 5;
}  // namespace

std::string InflationOptions::Validate() const {
  if (!(pressure_pa > 0.0)) return "pressure_pa must be > 0";
  if (pressure_steps < 1) return "pressure_steps must be >= 1";
  if (max_cutbacks < 0) return "max_cutbacks must be >= 0";
  if (!(temperature_k > 0.0)) return "temperature_k must be > 0";
  if (!(atmospheric_pressure_pa > 0.0)) return "atmospheric_pressure_pa must be > 0";
  if (std::string e = newton.Validate(); !e.empty()) return "newton." + e;
  return "";
}

std::string InflationSummary::BriefReport() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "inflation: %s, %zu increments, %d Newton iterations%s, V %.6g -> %.6g m^3, %.3f s",
                to_string(termination), steps.size(), newton_iterations, by_symmetry ? " (through one sector)" : "",
                volume_uninflated_m3, volume_inflated_m3, time_s);
  return std::string(buf) + (message.empty() ? "" : " (" + message + ")");
}

bool PressureControlledSystem::evaluate(const Eigen::VectorXd& u, Eigen::VectorXd& residual, SparseMatrix* tangent,
                                        std::optional<RankOne>* rank_one) {
  const Eigen::VectorXd x = model_.positions(u);
  if (tangent) {
    // K_T = K_int - p d2V/du2 (the follower load of a pressure-controlled, closed cavity),
    // assembled in place on the model's fixed pattern
    if (!model_.assemble_tangent(x, *tangent, &internal_)) return false;
    model_.add_cavity_hessian(x, -p_, *tangent, &volume_gradient_);
  } else {
    model_.evaluate_internal(x, false, internal_);
    if (!internal_.valid) return false;
    model_.cavity_volume(x, &volume_gradient_, nullptr);
  }
  // r = f_int - p dV/du
  residual = internal_.force - p_ * volume_gradient_;
  scale_ = std::max(1.0, p_ * volume_gradient_.norm());
  if (rank_one) rank_one->reset();
  return residual.allFinite();
}

InflationSummary inflate(const FeModel& model, const InflationOptions& options, InflatedState& state) {
  const auto t0 = std::chrono::steady_clock::now();
  InflationSummary s;
  auto finish = [&](Termination t, std::string msg) {
    s.termination = t;
    s.message = std::move(msg);
    s.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
  };
  if (std::string e = options.Validate(); !e.empty()) return finish(Termination::kFailure, "invalid options: " + e);
  if (state.u.size() != model.dof()) state.u = Eigen::VectorXd::Zero(model.dof());
  s.volume_uninflated_m3 = model.cavity_volume(model.positions(Eigen::VectorXd::Zero(model.dof())), nullptr, nullptr);

  // one solver for all increments: the tangent pattern is fixed, so the symbolic analysis is
  // done once
  SymmetricSolver solver;
  if (options.use_symmetry) {
    if (std::optional<CyclicSectors> sectors = cyclic_sectors(model)) {
      auto reduction = std::make_shared<const WaveZeroReduction>(std::move(*sectors));
      // an invariant start (the reference, or an inflated state) stays invariant
      const Eigen::VectorXd round_trip = reduction->expand(reduction->restrict(state.u));
      if ((round_trip - state.u).lpNorm<Eigen::Infinity>() <= 1e-12 * (1.0 + state.u.lpNorm<Eigen::Infinity>())) {
        solver.set_wave_zero(std::move(reduction));
        s.by_symmetry = true;
      }
    }
  }
  const double dp_nominal = options.pressure_pa / options.pressure_steps;
  double p_done = 0.0;
  double dp = dp_nominal;
  int cutbacks = 0;
  // displacement and pressure change of the last converged increment, for the secant predictor
  Eigen::VectorXd du_last;
  double dp_last = 0.0;
  while (p_done < options.pressure_pa * (1.0 - 1e-12)) {
    const double p = std::min(options.pressure_pa, p_done + dp);
    PressureControlledSystem system(model, p);
    auto attempt = [&](Eigen::VectorXd& u) {
      NewtonSummary ns = solve_newton(system, u, options.newton, solver);
      s.newton_iterations += static_cast<int>(ns.iterations.size());
      s.factorizations += ns.factorizations;
      s.steps.push_back({p, ns});
      return ns;
    };
    // start from the secant extrapolation of the last increment (on the smooth inflation curve
    // it starts Newton much closer); should that fail, from the last converged state
    Eigen::VectorXd u = state.u;
    const bool predicted = dp_last > 0.0;
    if (predicted) u += ((p - p_done) / dp_last) * du_last;
    NewtonSummary ns = attempt(u);
    if (!ns.converged() && predicted) {
      s.steps.back().newton.message += " (from the predicted start; retried from the last converged state)";
      u = state.u;
      ns = attempt(u);
    }
    // an equilibrium with an inverted (non-positive) cavity is no inflated tire: the shell has
    // snapped through; treat it as a failed increment
    if (ns.converged() && !(model.cavity_volume(model.positions(u), nullptr, nullptr) > 0.0)) {
      ns.termination = Termination::kFailure;
      ns.message = "the equilibrium found has a non-positive cavity volume (the shell snapped through)";
      s.steps.back().newton = ns;
    }
    if (ns.converged()) {
      du_last = u - state.u;
      dp_last = p - p_done;
      state.u = std::move(u);
      p_done = p;
      // after a cutback, grow the increment again while Newton converges easily
      if (dp < dp_nominal && static_cast<int>(ns.iterations.size()) <= kEasyIterations)
        dp = std::min(dp_nominal, 2.0 * dp);
      continue;
    }
    if (++cutbacks > options.max_cutbacks) {
      char where[160];
      std::snprintf(where, sizeof where, "inflation increment to %.4g Pa (from %.4g Pa) failed after %d cutbacks: ", p,
                    p_done, options.max_cutbacks);
      return finish(Termination::kNoConvergence, where + ns.BriefReport());
    }
    dp *= 0.5;  // cut the increment back and retry from the last converged state
  }
  const Eigen::VectorXd x = model.positions(state.u);
  state.pressure_pa = options.pressure_pa;
  state.volume_m3 = model.cavity_volume(x, nullptr, nullptr);
  state.gas = GasModel::from_inflated_state(options.pressure_pa, state.volume_m3, options.temperature_k,
                                            options.atmospheric_pressure_pa);
  s.volume_inflated_m3 = state.volume_m3;
  return finish(Termination::kConverged, "");
}

}  // namespace fetire
