// FTire preprocessing: basic data -> internal data (ftire/preprocess.h,
// docs/ftire-preprocessing.md).
#include "ftire/preprocess.h"

#include "ftire/parallel.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <iomanip>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>

#include "ftire/atomic_file.h"
#include "ftire/belt_modal.h"
#include "ftire/belt_parameters.h"
#include "ftire/error.h"
#include "ftire/ftire_model.h"
#include "ftire/ftire_rigs.h"
#include "ftire/ftire_static.h"
#include "ftire/road.h"
#include "ftire/tread.h"

namespace ftire {

namespace {

constexpr double kPi = std::numbers::pi;

// Acceptance tolerances of the fitted targets (issue #6): relative.
constexpr double kFrequencyTolerance = 0.005;
constexpr double kForceTolerance = 0.01;
constexpr double kDampingTolerance = 0.02;
// the modes whose projected damping ratios fix the four dampers (tangential, radial, lateral,
// torsion-to-rim), in the dampers' order
constexpr const char* kDamperModes[4] = {"in_plane_rotation", "in_plane_translation",
                                         "out_of_plane_translation", "out_of_plane_rotation"};

std::string num(double v, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << v;
  return s.str();
}

// ---------------------------------------------------------------------------------------------
// The internal unknowns at one pressure (physical values, SI).

enum Unknown : int {
  kTangential = 0,  // k_t [N/m^2]
  kRadialTotal,     // K_r = k_r + k_f [N/m^2], the small-amplitude radial stiffness
  kLateral,         // k_y [N/m^2]
  kPressureWidth,   // b_p [m], effective pressure width (BeltParameters::pressure_width)
  kOutOfPlaneBending,  // EI_o [N m^2]
  kRadialProgression,  // g = k2 / k_r [1/m]: F' = k_r (d + g d |d|)
  kFrictionShare,   // s_f = k_f / K_r [-] in (0, 1)
  kInPlaneBending,  // EI [N m^2]
  kSectionBending,  // c_k [N/rad]
  kTorsionCoupling,  // GJ [N m^2]
  kUnknownCount
};

const char* unknown_name(int u) {
  static const char* names[kUnknownCount] = {
      "tangential stiffness k_t", "radial stiffness k_r + k_f", "lateral stiffness k_y",
      "effective pressure width b_p", "out-of-plane bending stiffness EI_o",
      "radial progression k2 / k_r", "friction share k_f / (k_r + k_f)",
      "in-plane bending stiffness EI", "section-bending stiffness to rim",
      "torsion coupling GJ"};
  return names[u];
}

using Point = std::array<double, kUnknownCount>;

// Unknown z (what the solver sees) <-> physical value: log, or logit for the share.
// The progression is linear, scaled so that z is the relative stiffening at 10 mm (it may be
// negative: a degressive spring).
double to_solver(int u, double x) {
  if (u == kRadialProgression) return 0.01 * x;
  return u == kFrictionShare ? std::log(x / (1.0 - x)) : std::log(x);
}
double from_solver(int u, double z) {
  if (u == kRadialProgression) return 100.0 * z;
  return u == kFrictionShare ? 1.0 / (1.0 + std::exp(-z)) : std::exp(z);
}

struct Dampers {
  double tangential = 0.0, radial = 0.0, lateral = 0.0, torsion = 0.0;  // [N s/m^2], [N s/rad]
};

// What stays fixed at every pressure (from the basic data, or assumed).
struct Fixed {
  BeltParameters base;  // radius, width, mass, node count, extension, ...
  TreadParameters tread;
  Friction friction;
  double maxwell_share = 0.0;  // k_m / k_r [-]
  double friction_slip = 0.001;  // u_f = F_f / k_f [m], the friction elements' slip onset
  double maxwell_time = 0.0;   // c_m / k_m [s]
};

BeltParameters belt_at(const Fixed& fixed, const Point& x, const Dampers& c, double pressure) {
  BeltParameters b = fixed.base;
  b.reference_pressure = pressure;
  const double k_f = x[kFrictionShare] * x[kRadialTotal];
  b.radial.stiffness = x[kRadialTotal] - k_f;
  b.radial.friction_stiffness = k_f;
  b.radial.friction_force = k_f * fixed.friction_slip;
  b.radial.stiffness_quadratic = x[kRadialProgression] * b.radial.stiffness;
  b.tangential.stiffness = x[kTangential];
  b.lateral.stiffness = x[kLateral];
  // the tilt stiffness comes from the pretension p b_p R alone: no torsion spring (see
  // BeltParameters::pressure_width and docs/ftire-preprocessing.md)
  b.torsion_to_rim.stiffness = 0.0;
  b.pressure_width = x[kPressureWidth];
  b.out_of_plane_bending.stiffness = x[kOutOfPlaneBending];
  b.in_plane_bending.stiffness = x[kInPlaneBending];
  b.lateral_bending_to_rim.stiffness = x[kSectionBending];
  b.torsion.stiffness = x[kTorsionCoupling];
  b.tangential.damping = c.tangential;
  b.radial.damping = c.radial;
  b.lateral.damping = c.lateral;
  b.torsion_to_rim.damping = c.torsion;
  // the Maxwell spring is a share of the radial spring (assumed, see Fixed)
  b.radial.maxwell_stiffness = fixed.maxwell_share * b.radial.stiffness;
  b.radial.maxwell_damping = fixed.maxwell_time * b.radial.maxwell_stiffness;
  return b;
}

// ---------------------------------------------------------------------------------------------
// Targets.

// A named mode as a wave family member: wave number, plane, and which coordinate dominates.
struct ModeSelector {
  int wave_number = 0;
  bool in_plane = true;
  int dominant = 0;  // local coordinate 0 r, 1 t, 2 y, 3 beta, 4 kappa
};

std::optional<ModeSelector> selector_of(const std::string& name) {
  if (name == "in_plane_rotation") return ModeSelector{0, true, 1};
  if (name == "in_plane_translation") return ModeSelector{1, true, -1};
  if (name == "out_of_plane_translation") return ModeSelector{0, false, 2};
  if (name == "out_of_plane_rotation") return ModeSelector{1, false, 2};
  if (name == "out_of_plane_bending_2") return ModeSelector{2, false, 2};
  return std::nullopt;
}

// The mode of a wave family that `sel` names: in-plane / out-of-plane, then the largest share
// of the dominant coordinate (the lowest when dominant < 0).
const BeltWaveMode* pick(const std::vector<BeltWaveMode>& modes, const BeltWaveReduction& r,
                         const ModeSelector& sel) {
  const BeltWaveMode* best = nullptr;
  double best_share = -1.0;
  for (const BeltWaveMode& m : modes) {
    if (m.in_plane != sel.in_plane || m.frequency_hz <= 0.0) continue;
    if (sel.dominant < 0) return &m;  // ascending: the lowest
    const double share = r.mass(sel.dominant) * std::norm(m.shape(sel.dominant));
    if (share > best_share + 1e-12) {
      best_share = share;
      best = &m;
    }
  }
  return best;
}

// One static load case walked along its measured deflections.
struct StaticRun {
  std::string key;  // "static[i].flat"
  StaticCase load_case = StaticCase::kFlat;
  std::optional<CleatSpec> cleat;
  double camber = 0.0;
  const ForceDeflection* curve = nullptr;
  int fit_upto = -1;  // the largest data index a fitted target needs (-1: none)
};

// A fitted target at one pressure.
struct FitTarget {
  std::string key;
  std::string unit;
  double target = 0.0;
  double tolerance = 0.0;
  int unknown = 0;
  // a frequency ...
  std::optional<ModeSelector> mode;
  // ... or a static force: run index, data index
  int run = -1, index = -1;
  std::string note;
};

struct PressureProblem {
  double pressure = 0.0;
  int modal_index = -1, static_index = -1;
  const ModalDataSet* modal = nullptr;
  const StaticDataSet* statics = nullptr;
  std::vector<StaticRun> runs;
  std::vector<FitTarget> targets;  // one per active unknown, same order as `active`
  std::vector<int> active;         // unknowns the targets fix
  Point start{};
  Dampers dampers;
};

// The loading path: the data deflections up to `upto` with steps of at most `max_step` in
// between; `marks[i]` is the path index of data point i.
std::vector<double> loading_path(const std::vector<double>& d, int upto, double max_step,
                                 std::vector<int>& marks) {
  std::vector<double> path;
  marks.clear();
  double last = 0.0;
  for (int i = 0; i <= upto; ++i) {
    const int sub = std::max(1, static_cast<int>(std::ceil((d[i] - last) / max_step - 1e-9)));
    for (int k = 1; k <= sub; ++k) path.push_back(last + (d[i] - last) * k / sub);
    marks.push_back(static_cast<int>(path.size()) - 1);
    last = d[i];
  }
  return path;
}

// F_z at the curve's points 0..upto along one loading path; on failure nullopt, with the points
// reached before it in `reached` (the path's prefix is the same whatever upto is).
std::optional<std::vector<double>> run_static(const FTireModel& model, const StaticRun& run,
                                              double pressure, int upto, double max_step,
                                              std::string& failure, FTireStaticWorkspace* workspace = nullptr,
                                              std::vector<double>* reached = nullptr) {
  FTireStaticCaseOptions o;
  o.workspace = workspace;
  o.load_case = run.load_case;
  o.pressure = pressure;
  o.cleat = run.cleat;
  o.camber_rad = run.camber;
  // 1e-7 of the contact forces: the stick/slip switching of the radial friction elements
  // can stall Newton near 1e-8, and 1e-7 is far below the forward-difference steps' effect
  o.solver.tolerance = 1e-7;
  std::vector<int> marks;
  o.deflection_path = loading_path(run.curve->deflection, upto, max_step, marks);
  const FTireStaticCaseSummary s = ftire_static_load_case(model, o);
  std::vector<double> fz;
  for (int m : marks)
    if (static_cast<std::size_t>(m) < s.steps.size()) fz.push_back(s.steps[static_cast<std::size_t>(m)].force_n.z());
  if (!s.converged) {
    failure = run.key + ": " + s.message;
    if (reached) *reached = std::move(fz);
    return std::nullopt;
  }
  return fz;
}

// Everything one evaluation at one pressure computes.
struct Evaluation {
  bool ok = false;
  std::string failure;
  std::vector<double> achieved;  // per fitted target
};

// Static-solve buffers for concurrent evaluations: each evaluation takes one and returns it,
// so that the buffers (and the belt tangent's sparsity pattern) live from one evaluation to the
// next instead of being allocated, faulted in and sorted anew (FTireStaticWorkspace). Owned by
// one solve; at most one buffer per thread that evaluates at once.
class WorkspacePool {
 public:
  /// A buffer held until the lease ends; without a pool, a buffer of its own.
  class Lease {
   public:
    explicit Lease(WorkspacePool* pool) : pool_(pool), w_(pool ? pool->take() : std::make_unique<FTireStaticWorkspace>()) {}
    ~Lease() {
      if (pool_) pool_->give(std::move(w_));
    }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;
    FTireStaticWorkspace& operator*() const { return *w_; }

   private:
    WorkspacePool* pool_;
    std::unique_ptr<FTireStaticWorkspace> w_;
  };

 private:
  std::unique_ptr<FTireStaticWorkspace> take() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (free_.empty()) return std::make_unique<FTireStaticWorkspace>();
    std::unique_ptr<FTireStaticWorkspace> w = std::move(free_.back());
    free_.pop_back();
    return w;
  }
  void give(std::unique_ptr<FTireStaticWorkspace> w) {
    std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(w));
  }

  std::mutex mutex_;
  std::vector<std::unique_ptr<FTireStaticWorkspace>> free_;
};

// `threads` > 1 runs the static paths of the evaluation at once (each with its own workspace;
// the model is only read), with the same results as one after another.
Evaluation evaluate(const Fixed& fixed, const PressureProblem& pp, const Point& x,
                    double max_step, bool with_static = true, WorkspacePool* pool = nullptr,
                    int threads = 1) {
  Evaluation e;
  e.achieved.assign(pp.targets.size(), 0.0);
  try {
    const BeltParameters b = belt_at(fixed, x, pp.dampers, pp.pressure);
    if (const std::string m = b.Validate(); !m.empty()) {
      e.failure = "belt parameters: " + m;
      return e;
    }
    // the tread (thousands of contact elements) only where a static path needs it
    std::optional<FTireModel> tire;
    std::optional<BeltModel> belt_only;
    if (with_static) tire.emplace(b, fixed.tread, fixed.friction);
    else belt_only.emplace(b);
    const BeltModel& belt = tire ? tire->belt() : *belt_only;
    std::vector<BeltWaveReduction> red;
    std::vector<std::vector<BeltWaveMode>> modes;
    std::vector<std::optional<std::vector<double>>> forces(pp.runs.size());
    if (with_static) {
      // the runs the targets need, in target order (so that a failure names the first, as in turn)
      std::vector<int> needed;
      for (const FitTarget& t : pp.targets)
        if (!t.mode && std::find(needed.begin(), needed.end(), t.run) == needed.end()) needed.push_back(t.run);
      std::vector<std::string> failures(needed.size());
      parallel_for(static_cast<int>(needed.size()), threads, [&](int k) {
        const StaticRun& run = pp.runs[static_cast<std::size_t>(needed[static_cast<std::size_t>(k)])];
        // a workspace of the pool's (from earlier evaluations) for as long as this run lasts
        const WorkspacePool::Lease lease(pool);
        forces[static_cast<std::size_t>(needed[static_cast<std::size_t>(k)])] =
            run_static(*tire, run, pp.pressure, run.fit_upto, max_step, failures[static_cast<std::size_t>(k)], &*lease);
      });
      for (std::size_t k = 0; k < needed.size(); ++k)
        if (!forces[static_cast<std::size_t>(needed[k])]) {
          e.failure = failures[k];
          return e;
        }
    }
    for (std::size_t i = 0; i < pp.targets.size(); ++i) {
      const FitTarget& t = pp.targets[i];
      if (t.mode) {
        const int n = t.mode->wave_number;
        while (static_cast<int>(red.size()) <= n) {
          red.push_back(reduce_to_wave(belt, pp.pressure, static_cast<int>(red.size())));
          modes.push_back(belt_wave_modes(red.back()));
        }
        const BeltWaveMode* m = pick(modes[n], red[n], *t.mode);
        if (!m) {
          e.failure = t.key + ": no such mode";
          return e;
        }
        e.achieved[i] = m->frequency_hz;
      } else if (with_static) {
        e.achieved[i] = (*forces[static_cast<std::size_t>(t.run)])[static_cast<std::size_t>(t.index)];
      }
    }
    e.ok = true;
  } catch (const std::exception& ex) {
    e.failure = ex.what();
  }
  return e;
}

// The modal unknowns of `x` so that the frequency targets hold to 1e-10 (Newton on the log
// scale with a forward-difference Jacobian; the frequencies are cheap and smooth, and nearly
// decoupled: each mainly depends on its own unknown). The static unknowns stay as they are.
bool solve_modal(const Fixed& fixed, const PressureProblem& pp, Point& x, std::string& failure) {
  std::vector<int> rows, unknowns;
  for (std::size_t i = 0; i < pp.targets.size(); ++i)
    if (pp.targets[i].mode) {
      rows.push_back(static_cast<int>(i));
      unknowns.push_back(pp.targets[i].unknown);
    }
  const int m = static_cast<int>(rows.size());
  const auto residual = [&](const Point& at, Eigen::VectorXd& r) {
    const Evaluation e = evaluate(fixed, pp, at, 0.0, false);
    if (!e.ok) {
      failure = e.failure;
      return false;
    }
    r.resize(m);
    for (int k = 0; k < m; ++k)
      r(k) = e.achieved[static_cast<std::size_t>(rows[k])] / pp.targets[static_cast<std::size_t>(rows[k])].target - 1.0;
    return true;
  };
  const auto moved = [&](const Point& at, const Eigen::VectorXd& dy) {
    Point y = at;
    for (int k = 0; k < m; ++k) y[static_cast<std::size_t>(unknowns[k])] *= std::exp(dy(k));
    return y;
  };
  Eigen::VectorXd r;
  if (!residual(x, r)) return false;
  for (int it = 0; it < 30; ++it) {
    if (r.cwiseAbs().maxCoeff() < 1e-11) return true;
    constexpr double h = 1e-6;  // eigenvalues are smooth; round-off ~1e-14
    Eigen::MatrixXd j(m, m);
    for (int k = 0; k < m; ++k) {
      Eigen::VectorXd dy = Eigen::VectorXd::Zero(m), rk;
      dy(k) = h;
      if (!residual(moved(x, dy), rk)) return false;
      j.col(k) = (rk - r) / h;
    }
    Eigen::VectorXd step = -j.fullPivLu().solve(r);
    // damped: halve the step until the residual falls
    bool accepted = false;
    for (int half = 0; half < 12 && !accepted; ++half, step *= 0.5) {
      const Point trial = moved(x, step);
      Eigen::VectorXd rt;
      if (residual(trial, rt) && rt.norm() < r.norm()) {
        x = trial;
        r = rt;
        accepted = true;
      }
    }
    if (!accepted && r.cwiseAbs().maxCoeff() < 1e-8) return true;  // round-off level
    if (!accepted) {
      failure = "the modal frequencies cannot be met (Newton stalled at |r| = " + num(r.norm()) + ")";
      return false;
    }
  }
  if (r.cwiseAbs().maxCoeff() < 1e-8) return true;
  failure = "the modal frequencies did not converge in 30 Newton iterations";
  return false;
}

// r_i = achieved_i / target_i - 1 over the active unknowns z (solver scale); the Jacobian by
// forward differences, columns in parallel.
class TargetCost final : public ceres::CostFunction {
 public:
  TargetCost(const Fixed& fixed, const PressureProblem& pp, const PreprocessOptions& o,
             std::atomic<int>& evaluations, std::string& last_failure, std::mutex& failure_mutex)
      : fixed_(fixed), pp_(pp), options_(o), evaluations_(evaluations),
        last_failure_(last_failure), failure_mutex_(failure_mutex) {
    for (std::size_t i = 0; i < pp.targets.size(); ++i)
      if (!pp.targets[i].mode) {
        rows_.push_back(static_cast<int>(i));
        unknowns_.push_back(pp.targets[i].unknown);
      }
    const int m = static_cast<int>(rows_.size());
    set_num_residuals(m);
    mutable_parameter_block_sizes()->push_back(m);
  }
  const std::vector<int>& unknowns() const { return unknowns_; }
  /// Every target's achieved value (pp.targets order) of a successful evaluation at exactly z,
  /// if it is among the last 16.
  std::optional<std::vector<double>> achieved_at(const std::vector<double>& z) const {
    std::lock_guard<std::mutex> lock(recent_mutex_);
    for (auto it = recent_.rbegin(); it != recent_.rend(); ++it)
      if (it->first == z) return it->second;
    return std::nullopt;
  }

  /// The point for solver unknowns z: static unknowns from z, modal ones solved for them.
  std::optional<Point> point(const double* z, std::string& failure) const {
    Point x = pp_.start;
    for (std::size_t k = 0; k < unknowns_.size(); ++k)
      x[static_cast<std::size_t>(unknowns_[k])] = from_solver(unknowns_[k], z[k]);
    if (!solve_modal(fixed_, pp_, x, failure)) return std::nullopt;
    return x;
  }

  /// `threads`: for the static paths of this one evaluation (0: options.threads; the parallel
  /// Jacobian columns pass 1)
  bool residuals(const double* z, double* r, int threads = 0) const {
    std::string failure;
    const std::optional<Point> x = point(z, failure);
    Evaluation e;
    if (x) e = evaluate(fixed_, pp_, *x, options_.max_static_step, true, &pool_, threads > 0 ? threads : options_.threads);
    else e.failure = failure;
    ++evaluations_;
    if (!e.ok) {
      std::lock_guard<std::mutex> lock(failure_mutex_);
      last_failure_ = e.failure;
      return false;
    }
    if (!options_.reassess) {
      // the last few successful evaluations, for achieved_at()
      std::lock_guard<std::mutex> lock(recent_mutex_);
      recent_.emplace_back(std::vector<double>(z, z + num_residuals()), e.achieved);
      if (recent_.size() > 16) recent_.erase(recent_.begin());
    }
    for (std::size_t k = 0; k < rows_.size(); ++k) {
      const auto i = static_cast<std::size_t>(rows_[k]);
      r[k] = e.achieved[i] / pp_.targets[i].target - 1.0;
    }
    return true;
  }

  bool Evaluate(double const* const* parameters, double* r, double** jacobians) const override {
    const int m = num_residuals();
    const double* z = parameters[0];
    if (!jacobians || !jacobians[0]) return residuals(z, r);
    // column k: z + h e_k; h = 1e-4 on the log scale is a 0.01 % change, far above the static
    // solver's relative noise (1e-8) and small against the curvature of the residuals
    constexpr double h = 1e-4;
    std::vector<std::vector<double>> cols(static_cast<std::size_t>(m + 1),
                                          std::vector<double>(static_cast<std::size_t>(m)));
    std::vector<char> ok(static_cast<std::size_t>(m + 1), 0);
    std::vector<double> step(static_cast<std::size_t>(m + 1), h);
    parallel_for(m + 1, options_.threads, [&](int k) {
      std::vector<double> zk(z, z + m);
      auto& col = cols[static_cast<std::size_t>(k)];
      if (k == 0) {
        ok[0] = residuals(zk.data(), col.data(), 1);
        return;
      }
      // forward, or backward where the forward point fails (a static path that stalls)
      for (double hk : {h, -h}) {
        zk[static_cast<std::size_t>(k - 1)] = z[k - 1] + hk;
        if (residuals(zk.data(), col.data(), 1)) {
          step[static_cast<std::size_t>(k)] = hk;
          ok[static_cast<std::size_t>(k)] = 1;
          return;
        }
      }
    });
    for (char c : ok)
      if (!c) return false;
    for (int i = 0; i < m; ++i) r[i] = cols[0][static_cast<std::size_t>(i)];
    for (int k = 0; k < m; ++k)
      for (int i = 0; i < m; ++i)
        jacobians[0][i * m + k] =
            (cols[static_cast<std::size_t>(k + 1)][static_cast<std::size_t>(i)] - r[i]) /
            step[static_cast<std::size_t>(k + 1)];
    return true;
  }

 private:
  const Fixed& fixed_;
  const PressureProblem& pp_;
  const PreprocessOptions& options_;
  std::atomic<int>& evaluations_;
  std::string& last_failure_;
  std::mutex& failure_mutex_;
  std::vector<int> rows_, unknowns_;
  mutable WorkspacePool pool_;
  mutable std::mutex recent_mutex_;
  mutable std::vector<std::pair<std::vector<double>, std::vector<double>>> recent_;
};

// Newton on the square system with Broyden's rank-one updates of the forward-difference
// Jacobian: after the first Jacobian (m + 1 evaluations, in parallel) one evaluation per
// iteration. Steps are limited to 1 on the solver scale (a factor e) and halved until |r|
// falls; a stalled update is replaced by a fresh Jacobian once. Returns false when it does not
// reach |r|_2 <= tol (the caller then runs Ceres' dogleg from the best point).
// `jacobian`: on entry an m x m start (a warm start's, with r valid at z) or empty; on return
// the last Jacobian estimate.
bool broyden_solve(const TargetCost& cost, std::vector<double>& z, std::vector<double>& r, double tol,
                   int max_iterations, int& iterations, Eigen::MatrixXd& jacobian) {
  const int m = static_cast<int>(z.size());
  const auto norm = [](const std::vector<double>& v) {
    double s = 0.0;
    for (double x : v) s += x * x;
    return std::sqrt(s);
  };
  Eigen::MatrixXd j(m, m);
  const auto fresh_jacobian = [&]() {
    std::vector<double> jr(static_cast<std::size_t>(m * m)), rr(static_cast<std::size_t>(m));
    double* jp[1] = {jr.data()};
    const double* zp[1] = {z.data()};
    if (!cost.Evaluate(zp, rr.data(), jp)) return false;
    for (int a = 0; a < m; ++a)
      for (int b = 0; b < m; ++b) j(a, b) = jr[static_cast<std::size_t>(a * m + b)];
    r = rr;
    return true;
  };
  bool fresh = false;
  if (jacobian.rows() == m && jacobian.cols() == m && jacobian.allFinite()) {
    j = jacobian;
  } else {
    if (!fresh_jacobian()) return false;
    fresh = true;
  }
  struct Keep {
    Eigen::MatrixXd& out;
    Eigen::MatrixXd& j;
    ~Keep() { out = j; }
  } keep{jacobian, j};
  for (int it = 0; it < max_iterations; ++it) {
    if (norm(r) <= tol) return true;
    const Eigen::Map<const Eigen::VectorXd> rv(r.data(), m);
    Eigen::VectorXd dz = -j.fullPivLu().solve(rv);
    if (!dz.allFinite()) return false;
    const double big = dz.cwiseAbs().maxCoeff();
    if (big > 1.0) dz /= big;
    bool accepted = false;
    std::vector<double> zt(z), rt(static_cast<std::size_t>(m));
    for (int half = 0; half < 4 && !accepted; ++half, dz *= 0.5) {
      for (int k = 0; k < m; ++k) zt[static_cast<std::size_t>(k)] = z[static_cast<std::size_t>(k)] + dz(k);
      if (cost.residuals(zt.data(), rt.data()) && norm(rt) < norm(r)) accepted = true;
    }
    if (!accepted) {
      if (fresh) return false;
      if (!fresh_jacobian()) return false;
      fresh = true;
      continue;
    }
    dz *= 2.0;  // undo the last halving of the loop
    ++iterations;
    const Eigen::Map<const Eigen::VectorXd> rtv(rt.data(), m);
    j += ((rtv - rv) - j * dz) * dz.transpose() / dz.squaredNorm();
    z = zt;
    r = rt;
    fresh = false;
  }
  return norm(r) <= tol;
}

// Stops the solver as soon as every residual is within the tolerance (|r|_2 <= tol implies it).
class ToleranceCallback final : public ceres::IterationCallback {
 public:
  explicit ToleranceCallback(double tol) : tol_(tol) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    return std::sqrt(2.0 * s.cost) <= tol_ ? ceres::SOLVER_TERMINATE_SUCCESSFULLY
                                          : ceres::SOLVER_CONTINUE;
  }

 private:
  double tol_;
};

// ---------------------------------------------------------------------------------------------
// Set-up from the basic data.

double max_tread_depth(const Geometry& g) {
  if (const auto* d = std::get_if<double>(&g.tread_depth)) return *d;
  const auto& p = std::get<TreadDepthProfile>(g.tread_depth);
  return *std::max_element(p.depth.begin(), p.depth.end());
}

// The data point closest to deflection d_ref.
int nearest_index(const std::vector<double>& d, double d_ref) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(d.size()); ++i)
    if (std::abs(d[i] - d_ref) < std::abs(d[best] - d_ref)) best = i;
  return best;
}

// Deflection at which the curve carries `load` (linear interpolation through (0, 0)).
double deflection_at_load(const ForceDeflection& c, double load) {
  double d0 = 0.0, f0 = 0.0;
  for (std::size_t i = 0; i < c.deflection.size(); ++i) {
    if (c.fz[i] >= load) return d0 + (load - f0) * (c.deflection[i] - d0) / (c.fz[i] - f0);
    d0 = c.deflection[i];
    f0 = c.fz[i];
  }
  return c.deflection.back();
}

}  // namespace

const char* to_string(PreprocessTermination t) {
  switch (t) {
    case PreprocessTermination::kConverged: return "converged";
    case PreprocessTermination::kNoConvergence: return "no convergence";
  }
  return "?";
}

std::string PreprocessOptions::Validate() const {
  // up to the 1 % acceptance of a force target (a fit's re-solves; the residual norm bounds every target)
  if (!(tolerance > 0.0 && tolerance <= 0.01)) return "tolerance must be in (0, 0.01]";
  if (max_iterations < 1) return "max_iterations must be >= 1";
  if (threads < 1) return "threads must be >= 1";
  if (!reassess && (validate || fit_rolling)) return "reassess = false needs validate = false and fit_rolling = false";
  if (!(max_static_step > 0.0 && max_static_step <= 0.01))
    return "max_static_step must be in (0, 0.01] m";
  return {};
}

double PreprocessSummary::worst_target_ratio() const {
  // a fitted target the model could not evaluate (NaN) is not met: std::max would drop the NaN
  double w = 0.0;
  for (const PreprocessTarget& t : targets)
    if (t.fitted && t.tolerance > 0.0) {
      if (!std::isfinite(t.relative_error)) return std::numeric_limits<double>::infinity();
      w = std::max(w, std::abs(t.relative_error) / t.tolerance);
    }
  return w;
}

std::string PreprocessSummary::BriefReport() const {
  std::ostringstream s;
  int fitted = 0;
  for (const PreprocessTarget& t : targets) fitted += t.fitted;
  s << "preprocessing " << to_string(termination) << ": " << fitted << " targets, worst "
    << std::fixed << std::setprecision(2) << 100.0 * worst_target_ratio()
    << " % of its tolerance, " << iterations << " iterations, " << evaluations
    << " evaluations, " << std::setprecision(2) << time_s << " s";
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

std::string PreprocessSummary::FullReport() const {
  std::ostringstream s;
  s << BriefReport() << "\n";
  for (int pass = 0; pass < 2; ++pass) {
    s << (pass == 0 ? "targets (fitted):\n" : "validation (not fitted):\n");
    for (const PreprocessTarget& t : targets) {
      if (t.fitted != (pass == 0)) continue;
      s << "  " << std::left << std::setw(52) << t.key << std::right << " target "
        << std::setw(12) << num(t.target) << "  achieved " << std::setw(12) << num(t.achieved)
        << "  " << std::showpos << std::fixed << std::setprecision(3)
        << 100.0 * t.relative_error << std::noshowpos << " % " << t.unit;
      s.unsetf(std::ios::fixed);
      if (!t.note.empty()) s << "  (" << t.note << ")";
      s << "\n";
    }
  }
  s << "internal data:\n";
  for (const InternalValue& v : internal) s << "  " << v.name << ": " << num(v.values[0], 8) << "\n";
  s << "assumed:\n";
  for (const std::string& a : assumed) s << "  " << a << "\n";
  return s.str();
}

Json targets_json(const PreprocessSummary& summary) {
  Json list = Json::array();
  for (const PreprocessTarget& t : summary.targets) {
    auto& o = list.push(Json::object());
    o.set("key", t.key);
    o.set("unit", t.unit);
    o.set("target", t.target);
    o.set("achieved", t.achieved);
    o.set("relative_error", t.relative_error);
    o.set("fitted", t.fitted);
    if (t.fitted) o.set("tolerance", t.tolerance);
    if (!t.note.empty()) o.set("note", t.note);
  }
  return list;
}

PreprocessedData preprocessed_data_for(const TireDataFile& file, const PreprocessSummary& s) {
  PreprocessedData d;
  d.basic_data_sha256 = file.basic_sha256;
  d.preprocessing_version = kPreprocessingVersion;
  d.internal = s.internal;
  return d;
}

// Fixed data, the pressures to fit and their targets and start points.
struct Setup {
  Fixed fixed;
  std::vector<PressureProblem> problems;
  std::vector<std::string> assumed;
};

Setup make_setup(const TireDataFile& file, const std::string& label,
                 const PreprocessOptions& options) {
  Setup setup;
  const TireData& d = file.basic;
  const SourceLocation where{label, 0, 0};
  std::vector<std::string>& assumed = setup.assumed;
  // ---- fixed data (from the basic data, or assumed) ----
  Fixed& fixed = setup.fixed;
  BeltParameters& base = fixed.base;
  base.node_count = d.discretization.belt_segments;
  base.mass = d.mass.total * d.mass.belt_fraction;
  // belt radius: outer radius - deepest groove - cap base - half the belt package (1.5 mm)
  constexpr double kHalfBeltPackage = 0.0015;
  base.radius = 0.5 * d.geometry.overall_diameter - max_tread_depth(d.geometry) -
                d.geometry.cap_base_height - kHalfBeltPackage;
  assumed.push_back("belt_radius_m = overall_diameter / 2 - tread depth - cap_base_height"
                            " - 1.5 mm (half the belt package)");
  base.width = 0.94 * d.geometry.tread_width;
  assumed.push_back("belt_width_m = 0.94 tread_width (steel belt inside the tread edges)");
  // EA: A11 ~ 2e7 N/m of a steel-belt package over the belt width; breathing mode far above
  // the fitted ones (extension is practically inextensible, it fixes nothing in the targets)
  base.extension.stiffness = 2.0e7 * base.width;
  assumed.push_back("belt_extension_stiffness_n = 2e7 N/m x belt width (steel belt "
                            "membrane stiffness A11)");
  // Maxwell element, not yet fitted to rolling data (preprocessing version 1): +5 % radial
  // stiffness for loading faster than 2 ms. Stored as a share and a relaxation time.
  fixed.friction_slip = 0.001;
  assumed.push_back("belt_radial_friction_force_n_m = k_f x 1 mm (the friction elements "
                            "slip beyond 1 mm; no unloading curve in the data fixes it)");
  fixed.maxwell_share = 0.05;
  fixed.maxwell_time = 0.002;
  assumed.push_back("belt_radial_maxwell_stiffness_n_m2 = 0.05 k_r, relaxation time 2 ms "
                            "(rolling data is validation in preprocessing version 1)");
  if (!(base.radius > 0.05))
    throw InputError(where, "geometry.overall_diameter",
                     "an outer radius that leaves a belt radius > 0.05 m below the tread",
                     num(d.geometry.overall_diameter) + " m");
  {
    const double arc = base.radius * 2.0 * kPi / base.node_count;
    TireDataFile shell;
    shell.basic = d;
    fixed.tread = tread_parameters_from(shell, base.radius, arc, label);
  }
  fixed.friction = d.friction;
  const double m_line = base.mass / (2.0 * kPi * base.radius);  // m' [kg/m]
  const double b = base.width, r0 = base.radius;

  // ---- pressures to fit: modal sets with a flat curve at the same pressure ----
  std::vector<PressureProblem>& problems = setup.problems;
  for (std::size_t i = 0; i < d.modal.size(); ++i) {
    for (std::size_t j = 0; j < d.static_data.size(); ++j) {
      if (std::abs(d.modal[i].pressure - d.static_data[j].pressure) > 1.0) continue;
      if (!d.static_data[j].flat) continue;
      PressureProblem pp;
      pp.pressure = d.modal[i].pressure;
      pp.modal_index = static_cast<int>(i);
      pp.static_index = static_cast<int>(j);
      pp.modal = &d.modal[i];
      pp.statics = &d.static_data[j];
      problems.push_back(std::move(pp));
      break;
    }
  }
  if (problems.empty())
    throw InputError(where, "modal, static",
                     "modal data (in_plane_rotation, in_plane_translation, "
                     "out_of_plane_translation, out_of_plane_rotation) and a static flat curve "
                     "at one pressure",
                     "no pressure with both");
  // the two pressures closest to nominal
  std::sort(problems.begin(), problems.end(), [&](const PressureProblem& a, const PressureProblem& c) {
    return std::abs(a.pressure - d.operating.nominal_pressure) <
           std::abs(c.pressure - d.operating.nominal_pressure);
  });
  if (problems.size() > 2) problems.resize(2);

  for (PressureProblem& pp : problems) {
    const std::string mkey = "modal[" + std::to_string(pp.modal_index) + "].modes.";
    const std::string skey = "static[" + std::to_string(pp.static_index) + "].";
    const auto mode = [&](const char* name) -> const Mode* {
      for (const Mode& m : pp.modal->modes)
        if (m.name == name) return &m;
      return nullptr;
    };
    for (const char* required : {"in_plane_rotation", "in_plane_translation",
                                 "out_of_plane_translation", "out_of_plane_rotation"})
      if (!mode(required))
        throw InputError(where, mkey + required, "the frequency of this mode (required)", "none");
    const double w_rot = 2.0 * kPi * mode("in_plane_rotation")->frequency;
    const double w_tr = 2.0 * kPi * mode("in_plane_translation")->frequency;
    const double w_yt = 2.0 * kPi * mode("out_of_plane_translation")->frequency;
    const double w_yr = 2.0 * kPi * mode("out_of_plane_rotation")->frequency;
    // ring estimates (docs/ftire-structure.md): omega_rot^2 = k_t / m';
    // omega_tr^2 = (K_r + k_t) / (2 m'); omega_yt^2 = k_y / m';
    // omega_yr^2 (m' R^2 + m' b^2 / 12) = k_y R^2 + p b_p R (the pretension tilts it back)
    if (!(w_rot * w_rot < 2.0 * w_tr * w_tr * 0.98))
      throw InputError(where, mkey + "in_plane_rotation.frequency, " + mkey +
                                  "in_plane_translation.frequency",
                       "in_plane_rotation below sqrt(2) times in_plane_translation (a positive "
                       "radial stiffness needs omega_tr^2 > omega_rot^2 / 2)",
                       num(mode("in_plane_rotation")->frequency) + " Hz against " +
                           num(mode("in_plane_translation")->frequency) + " Hz");
    const double tilt_inertia = m_line * (r0 * r0 + b * b / 12.0);
    const double c_b0 = w_yr * w_yr * tilt_inertia - w_yt * w_yt * m_line * r0 * r0;
    if (!(w_yr > w_yt * 0.99 * std::sqrt(m_line * r0 * r0 / tilt_inertia)))
      throw InputError(where, mkey + "out_of_plane_rotation.frequency, " + mkey +
                                  "out_of_plane_translation.frequency",
                       "out_of_plane_rotation above out_of_plane_translation (the lateral springs "
                       "alone tilt the belt at about the translation frequency)",
                       num(mode("out_of_plane_rotation")->frequency) + " Hz against " +
                           num(mode("out_of_plane_translation")->frequency) + " Hz");
    Point& x = pp.start;
    x[kTangential] = m_line * w_rot * w_rot;
    x[kRadialTotal] = 2.0 * m_line * w_tr * w_tr - x[kTangential];
    x[kLateral] = m_line * w_yt * w_yt;
    x[kPressureWidth] = std::clamp(c_b0 / (pp.pressure * r0), 0.05 * b, 2.0 * b);
    x[kOutOfPlaneBending] = 800.0 * std::pow(b / 0.15, 3);
    x[kRadialProgression] = 0.0;
    x[kFrictionShare] = 0.5;
    x[kInPlaneBending] = 6.0 * std::pow(b / 0.15, 3);
    x[kSectionBending] = m_line * b * b / 180.0 * std::pow(2.0 * kPi * 150.0, 2);
    x[kTorsionCoupling] = 40.0 * std::pow(b / 0.15, 3);
    // a nearby set's values, read by name (its pressure law evaluated at this pressure)
    if (!options.warm_start.empty()) {
      TireDataFile ws;
      ws.basic = d;
      ws.preprocessed = PreprocessedData{};
      ws.preprocessed->internal = options.warm_start;
      try {
        const BeltParameters w = belt_parameters_from(ws, label);
        const BeltModel wm(w);
        const RimElementLaw rl = wm.rim_law(RimDirection::kRadial, pp.pressure);
        const double arc = wm.arc_length();
        const auto at = [&](double c, double kp) {
          return pressure_scaled(c, kp, pp.pressure, w.reference_pressure);
        };
        const double kr_tot = (rl.stiffness + rl.friction_stiffness) / arc;
        if (kr_tot > 0.0 && rl.friction_stiffness > 0.0) {
          x[kRadialTotal] = kr_tot;
          x[kFrictionShare] = std::clamp(rl.friction_stiffness / arc / kr_tot, 0.01, 0.99);
          x[kRadialProgression] = rl.stiffness_quadratic / rl.stiffness;
        }
        x[kTangential] = at(w.tangential.stiffness, w.tangential.pressure_sensitivity);
        x[kLateral] = at(w.lateral.stiffness, w.lateral.pressure_sensitivity);
        x[kPressureWidth] = wm.pressure_width(pp.pressure);
        x[kOutOfPlaneBending] =
            at(w.out_of_plane_bending.stiffness, w.out_of_plane_bending.pressure_sensitivity);
        x[kInPlaneBending] = at(w.in_plane_bending.stiffness, w.in_plane_bending.pressure_sensitivity);
        x[kSectionBending] =
            at(w.lateral_bending_to_rim.stiffness, w.lateral_bending_to_rim.pressure_sensitivity);
        x[kTorsionCoupling] = at(w.torsion.stiffness, w.torsion.pressure_sensitivity);
        for (double& v : x)
          if (!(v > 0.0) || !std::isfinite(v)) throw InputError("warm start: a value <= 0");
      } catch (const InputError&) {
        // an unusable warm start falls back to the estimates above
        pp.start = x;
      }
    }

    // the targets, one per unknown
    const auto add_mode = [&](const char* name, int unknown) {
      const Mode* m = mode(name);
      FitTarget t;
      t.key = mkey + name + ".frequency";
      t.unit = "Hz";
      t.target = m->frequency;
      t.tolerance = kFrequencyTolerance;
      t.unknown = unknown;
      t.mode = selector_of(name);
      pp.targets.push_back(t);
      pp.active.push_back(unknown);
    };
    add_mode("in_plane_rotation", kTangential);
    add_mode("in_plane_translation", kRadialTotal);
    add_mode("out_of_plane_translation", kLateral);
    add_mode("out_of_plane_rotation", kPressureWidth);

    const StaticDataSet& st = *pp.statics;
    const auto cleat_of = [](const Cleat& c) {
      CleatSpec spec;  // transversal; ftire_static_load_case turns it along x for that case
      spec.cleat = c;
      return spec;
    };
    const double d_nominal = deflection_at_load(*st.flat, d.operating.nominal_load);
    const auto add_run = [&](const std::string& name, StaticCase c, const ForceDeflection* curve,
                             std::optional<CleatSpec> cleat, double camber) {
      StaticRun r;
      r.key = skey + name;
      r.load_case = c;
      r.curve = curve;
      r.cleat = cleat;
      r.camber = camber;
      pp.runs.push_back(r);
      return static_cast<int>(pp.runs.size()) - 1;
    };
    const auto add_force = [&](int run, int index, int unknown) {
      StaticRun& r = pp.runs[static_cast<std::size_t>(run)];
      FitTarget t;
      t.key = r.key + ".fz[" + std::to_string(index) + "]";
      t.unit = "N";
      t.target = r.curve->fz[static_cast<std::size_t>(index)];
      t.tolerance = kForceTolerance;
      t.unknown = unknown;
      t.run = run;
      t.index = index;
      t.note = "at " + num(1e3 * r.curve->deflection[static_cast<std::size_t>(index)], 4) + " mm";
      r.fit_upto = std::max(r.fit_upto, index);
      pp.targets.push_back(t);
      pp.active.push_back(unknown);
    };
    const int flat = add_run("flat", StaticCase::kFlat, &*st.flat, std::nullopt, 0.0);
    const int last = static_cast<int>(st.flat->fz.size()) - 1;
    add_force(flat, last, kFrictionShare);
    if (last > 0)
      add_force(flat, 0, kRadialProgression);
    else
      assumed.push_back(skey + "flat has one point: a linear radial spring (no k2)");
    if (st.cleat_transversal) {
      const int r = add_run("cleat_transversal", StaticCase::kCleatTransversal,
                            &st.cleat_transversal->curve, cleat_of(st.cleat_transversal->cleat), 0.0);
      add_force(r, nearest_index(st.cleat_transversal->curve.deflection, d_nominal), kInPlaneBending);
    } else {
      assumed.push_back(skey + "cleat_transversal missing: belt_in_plane_bending_stiffness "
                                       "= 6 N m^2 (b / 0.15 m)^3");
    }
    if (st.cleat_longitudinal) {
      const int r = add_run("cleat_longitudinal", StaticCase::kCleatLongitudinal,
                            &st.cleat_longitudinal->curve, cleat_of(st.cleat_longitudinal->cleat), 0.0);
      add_force(r, nearest_index(st.cleat_longitudinal->curve.deflection, d_nominal), kSectionBending);
    } else {
      assumed.push_back(skey + "cleat_longitudinal missing: section bending to rim from a "
                                       "150 Hz cross-section mode");
    }
    if (st.camber_flat) {
      const int r = add_run("camber_flat", StaticCase::kCamberFlat, &st.camber_flat->curve,
                            std::nullopt, st.camber_flat->camber);
      add_force(r, nearest_index(st.camber_flat->curve.deflection, d_nominal), kTorsionCoupling);
    } else {
      assumed.push_back(skey + "camber_flat missing: belt_torsion_stiffness = 40 N m^2 "
                                       "(b / 0.15 m)^3");
    }
    if (pp.modal == &d.modal[static_cast<std::size_t>(problems[0].modal_index)])
      assumed.push_back("belt_out_of_plane_bending_stiffness_n_m2 = 800 N m^2 (b / 0.15 m)^3 "
                                "(the out-of-plane bending modes are validation: coupled with the "
                                "torsion, they depend on it more than on EI_o)");
  }
  if (problems.size() == 1)
    assumed.push_back("one pressure: stiffness pressure sensitivities 0.5 (radial, "
                              "tangential, lateral, torsion to rim), 0 for the others and the "
                              "dampers");

  return setup;
}

// F_z [N] of the tire rolling freely at speed v [m/s] with the axle d [m] below the static
// touch height (the rig's fixed axle, spin at zero drive torque), or nullopt with `failure`.
std::optional<double> rolling_fz(const FTireModel& model, double pressure, double d, double v,
                                 std::string& failure) {
  FTireStaticCaseOptions o;
  o.pressure = pressure;
  o.deflection_m = d;
  const FTireStaticCaseSummary s = ftire_static_load_case(model, o);
  if (!s.converged) {
    failure = "rolling preload: " + s.message;
    return std::nullopt;
  }
  const FreeRolling fr = find_free_rolling(model, s.final_state, s.touch_height_m - d, v, pressure,
                                           model.outer_radius() - d / 3.0, FTireSimulationOptions{});
  if (!fr.converged) {
    failure = "free rolling at " + num(v * 3.6) + " km/h: " + fr.message;
    return std::nullopt;
  }
  return fr.force_c.z();
}

// The two rolling points the Maxwell fit uses: slowest and fastest curve of the reference
// pressure, the point nearest the nominal-load deflection of each.
struct RollingPoint {
  int curve = -1, index = -1;
  double speed = 0.0, deflection = 0.0, fz = 0.0;
  std::string key;
};
std::vector<RollingPoint> rolling_points(const PressureProblem& pp, double nominal_load) {
  const auto& rl = pp.statics->rolling;
  if (rl.size() < 2 || !pp.statics->flat) return {};
  int slow = 0, fast = 0;
  for (int k = 1; k < static_cast<int>(rl.size()); ++k) {
    if (rl[k].speed < rl[slow].speed) slow = k;
    if (rl[k].speed > rl[fast].speed) fast = k;
  }
  if (slow == fast) return {};
  const double d_nom = deflection_at_load(*pp.statics->flat, nominal_load);
  std::vector<RollingPoint> out;
  for (int c : {slow, fast}) {
    RollingPoint r;
    r.curve = c;
    r.index = nearest_index(rl[c].curve.deflection, d_nom);
    r.speed = rl[c].speed;
    r.deflection = rl[c].curve.deflection[static_cast<std::size_t>(r.index)];
    r.fz = rl[c].curve.fz[static_cast<std::size_t>(r.index)];
    r.key = "static[" + std::to_string(pp.static_index) + "].rolling[" + std::to_string(c) + "].fz[" +
            std::to_string(r.index) + "]";
    out.push_back(r);
  }
  return out;
}

// F_z at both rolling points, the two runs in parallel.
std::optional<std::vector<double>> rolling_pair(const FTireModel& model, double pressure,
                                                const std::vector<RollingPoint>& pts, std::string& failure) {
  std::vector<std::optional<double>> f(pts.size());
  std::vector<std::string> fail(pts.size());
  parallel_for(static_cast<int>(pts.size()), 2, [&](int i) {
    f[static_cast<std::size_t>(i)] = rolling_fz(model, pressure, pts[static_cast<std::size_t>(i)].deflection,
                                                pts[static_cast<std::size_t>(i)].speed, fail[static_cast<std::size_t>(i)]);
  });
  std::vector<double> out;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!f[i]) {
      failure = fail[i];
      return std::nullopt;
    }
    out.push_back(*f[i]);
  }
  return out;
}

// The mode name in a frequency target's key "<mkey><name>.frequency".
std::string mode_name(const std::string& key, const std::string& mkey) {
  return key.substr(mkey.size(), key.size() - mkey.size() - std::string(".frequency").size());
}

// A reported figure; fitted (in the square target set) when it has an acceptance tolerance.
PreprocessTarget make_target(std::string key, std::string unit, double target, double achieved, double tol,
                             std::string note) {
  PreprocessTarget t;
  t.key = std::move(key);
  t.unit = std::move(unit);
  t.target = target;
  t.achieved = achieved;
  t.relative_error = target != 0.0 ? achieved / target - 1.0 : achieved;
  t.fitted = tol > 0.0;
  t.tolerance = tol;
  t.note = std::move(note);
  return t;
}

// One pressure's solution.
struct PressureSolution {
  Point x{};
  Dampers dampers;
  Eigen::MatrixXd jacobian;  // the last Jacobian estimate (PreprocessSummary::jacobians)
  int iterations = 0;
  std::string message;  // how the solver missed its tolerance (empty: it did not)
  std::optional<std::vector<double>> achieved;  // without options.reassess: the solver's values
  Eigen::Vector4d damping = Eigen::Vector4d::Zero();  // the damping ratios the dampers give (A c)
};

// The fitted targets from the solver's last evaluation at each pressure's solution (modal
// frequencies and static forces) and from the damper solve (damping ratios A c), for
// PreprocessOptions::reassess = false. False (nothing reported) where that is not available:
// reassess on, validation or the rolling fit wanted, a pressure whose solution point was not
// among the cached evaluations, or a fitted mode without one of the four dampers' ratios.
bool report_from_solver(const Setup& setup, const PreprocessOptions& options,
                        const std::vector<PressureSolution>& solutions, PreprocessSummary& summary) {
  if (options.reassess || options.validate || options.fit_rolling) return false;
  if (solutions.size() != setup.problems.size()) return false;
  std::vector<PreprocessTarget> fitted;
  const auto add = [&](std::string key, std::string unit, double target, double value, double tol,
                       std::string note) {
    fitted.push_back(make_target(std::move(key), std::move(unit), target, value, tol,
                                 std::move(note) + " (the solver's evaluation)"));
  };
  for (std::size_t pi = 0; pi < setup.problems.size(); ++pi) {
    const PressureProblem& pp = setup.problems[pi];
    if (!solutions[pi].achieved) return false;
    const std::vector<double>& v = *solutions[pi].achieved;
    const std::string mkey = "modal[" + std::to_string(pp.modal_index) + "].modes.";
    for (std::size_t i = 0; i < pp.targets.size(); ++i) {
      const FitTarget& t = pp.targets[i];
      if (!t.mode) {
        add(t.key, "N", t.target, v[i], kForceTolerance, t.note + ", fixes " + unknown_name(t.unknown));
        continue;
      }
      add(t.key, "Hz", t.target, v[i], kFrequencyTolerance, std::string("fixes ") + unknown_name(t.unknown));
      const std::string name = mode_name(t.key, mkey);
      for (const Mode& md : pp.modal->modes) {
        if (md.name != name) continue;
        int j = 0;
        while (j < 4 && name != kDamperModes[j]) ++j;
        if (j == 4) return false;
        add(mkey + name + ".damping_ratio", "-", md.damping_ratio, solutions[pi].damping(j), kDampingTolerance,
            "projected modal damping");
      }
    }
  }
  for (PreprocessTarget& t : fitted) summary.targets.push_back(std::move(t));
  return true;
}

// Every fitted target and validation figure with the model exactly as `file` (which has
// internal data) loads it; appends to summary.targets, fitted first.
void assess(const TireDataFile& file, const std::string& label, const Setup& setup,
            const PreprocessOptions& options, PreprocessSummary& summary) {
  const std::unique_ptr<FTireModel> model = load_ftire_model(file, label);
  const TireData& d = file.basic;
  std::vector<PreprocessTarget> fitted, validation;
  const auto add = [](std::vector<PreprocessTarget>& to, std::string key, std::string unit,
                      double target, double achieved, double tol, std::string note) {
    to.push_back(make_target(std::move(key), std::move(unit), target, achieved, tol, std::move(note)));
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const PressureProblem& pp : setup.problems) {
    const std::string mkey = "modal[" + std::to_string(pp.modal_index) + "].modes.";
    // fitted modes: frequency and projected damping ratio from the wave reduction
    for (const FitTarget& t : pp.targets) {
      if (!t.mode) continue;
      const BeltWaveReduction red = reduce_to_wave(model->belt(), pp.pressure, t.mode->wave_number);
      const std::vector<BeltWaveMode> modes = belt_wave_modes(red);
      const BeltWaveMode* m = pick(modes, red, *t.mode);
      add(fitted, t.key, "Hz", t.target, m ? m->frequency_hz : nan, kFrequencyTolerance,
          std::string("fixes ") + unknown_name(t.unknown));
      const std::string name = mode_name(t.key, mkey);
      for (const Mode& md : pp.modal->modes)
        if (md.name == name)
          add(fitted, mkey + name + ".damping_ratio", "-", md.damping_ratio,
              m ? m->damping_ratio : nan, kDampingTolerance, "projected modal damping");
    }
    // the other modes of the data: the full modal analysis, by name (validation only)
    if (options.validate) {
      const BeltState ref = reference_state(model->belt());
      BeltConditions c;
      c.pressure = pp.pressure;
      const BeltModalSummary ms = belt_modes(model->belt(), ref, c, BeltModalOptions{});
      const BeltLinearization lin = linearize_belt(model->belt(), ref, c);
      for (const Mode& md : pp.modal->modes) {
        if (selector_of(md.name) && md.name != "out_of_plane_bending_2") continue;
        const BeltMode* m = ms.ok() ? find_mode(ms, md.name) : nullptr;
        double zeta = nan;
        if (m && m->frequency_hz > 0.0)
          zeta = m->shape.dot(lin.damping * m->shape) / (2.0 * 2.0 * kPi * m->frequency_hz);
        add(validation, mkey + md.name + ".frequency", "Hz", md.frequency,
            m ? m->frequency_hz : nan, 0.0, m ? "" : "no such mode in the model");
        add(validation, mkey + md.name + ".damping_ratio", "-", md.damping_ratio, zeta, 0.0,
            "projected modal damping");
      }
    }
    // static curves: every point along the measured path
    for (const StaticRun& run : pp.runs) {
      const int upto = options.validate ? static_cast<int>(run.curve->fz.size()) - 1 : run.fit_upto;
      std::string failure;
      std::vector<double> reached;
      const auto full = run_static(*model, run, pp.pressure, upto, options.max_static_step, failure, nullptr, &reached);
      // a path that fails beyond a point still has that point (a validation point past the
      // fitted one must not take the fitted target with it)
      const std::vector<double>& f = full ? *full : reached;
      for (int i = 0; i <= upto; ++i) {
        const bool have = static_cast<std::size_t>(i) < f.size();
        bool is_fit = false;
        for (const FitTarget& t : pp.targets)
          if (!t.mode && t.run >= 0 && &pp.runs[static_cast<std::size_t>(t.run)] == &run && t.index == i) {
            is_fit = true;
            add(fitted, t.key, "N", t.target, have ? f[static_cast<std::size_t>(i)] : nan,
                kForceTolerance,
                have ? t.note + ", fixes " + unknown_name(t.unknown) : "not computed: " + failure);
          }
        if (!is_fit)
          add(validation, run.key + ".fz[" + std::to_string(i) + "]", "N",
              run.curve->fz[static_cast<std::size_t>(i)], have ? f[static_cast<std::size_t>(i)] : nan,
              0.0, have ? "at " + num(1e3 * run.curve->deflection[static_cast<std::size_t>(i)], 4) + " mm"
                        : "not computed: " + failure);
      }
    }
    // the fitted rolling points (fit_rolling, reference pressure)
    const std::vector<RollingPoint> rp =
        options.fit_rolling && &pp == &setup.problems.front() ? rolling_points(pp, d.operating.nominal_load)
                                                               : std::vector<RollingPoint>{};
    if (!rp.empty()) {
      std::string failure;
      const auto f = rolling_pair(*model, pp.pressure, rp, failure);
      for (std::size_t k = 0; k < rp.size(); ++k)
        add(fitted, rp[k].key, "N", rp[k].fz, f ? (*f)[k] : nan, kForceTolerance,
            f ? "rolling at " + num(rp[k].speed * 3.6, 4) + " km/h, " + num(1e3 * rp[k].deflection, 4) +
                    " mm, fixes the Maxwell " + (k == 0 ? "share" : "relaxation time")
              : failure);
    }
    if (!options.validate) continue;
    const StaticDataSet& st = *pp.statics;
    const std::string skey = "static[" + std::to_string(pp.static_index) + "].";
    if (st.camber_cleat) {
      StaticRun r;
      r.key = skey + "camber_cleat";
      r.load_case = StaticCase::kCamberCleat;
      CleatSpec cs;
      cs.cleat = st.camber_cleat->cleat;
      r.cleat = cs;
      r.camber = st.camber_cleat->camber;
      r.curve = &st.camber_cleat->curve;
      std::string failure;
      const int upto = static_cast<int>(r.curve->fz.size()) - 1;
      const auto f = run_static(*model, r, pp.pressure, upto, options.max_static_step, failure);
      for (int i = 0; i <= upto; ++i)
        add(validation, r.key + ".fz[" + std::to_string(i) + "]", "N",
            r.curve->fz[static_cast<std::size_t>(i)], f ? (*f)[static_cast<std::size_t>(i)] : nan, 0.0,
            f ? "at " + num(1e3 * r.curve->deflection[static_cast<std::size_t>(i)], 4) + " mm" : failure);
    }
    if (rp.empty())
      for (std::size_t k = 0; k < st.rolling.size(); ++k)
        add(validation, skey + "rolling[" + std::to_string(k) + "]", "N", st.rolling[k].curve.fz.back(),
            nan, 0.0, options.fit_rolling ? "not computed: only the reference pressure's rolling is fitted"
                                          : "not computed: rolling is fitted only with fit_rolling (--rolling)");
    // tangential stiffnesses and footprint at the nominal load (as FTire/calc defines them)
    const auto tangential = [&](StaticCase c, const std::optional<double>& target, const char* key,
                                const char* unit) {
      if (!target) return;
      FTireStaticCaseOptions o;
      o.load_case = c;
      o.pressure = pp.pressure;
      o.load_n = d.operating.nominal_load;
      const FTireStaticCaseSummary s = ftire_static_load_case(*model, o);
      double k = nan;
      if (s.converged) {
        const FTireStaticStep* lv = nullptr;
        const FTireStaticStep* lt = nullptr;
        for (const FTireStaticStep& x : s.steps) (x.tangential ? lt : lv) = &x;
        const double travel = c == StaticCase::kTorsion ? 3.0 * kPi / 180.0 : 0.010;
        if (lv && lt)
          k = c == StaticCase::kLateral        ? (lt->force_n.y() - lv->force_n.y()) / travel
              : c == StaticCase::kLongitudinal ? (lt->force_n.x() - lv->force_n.x()) / travel
                                               : (lt->moment_nm.z() - lv->moment_nm.z()) / travel;
      }
      add(validation, skey + key, unit, *target, k, 0.0,
          s.converged ? "at the nominal load" : s.message);
    };
    tangential(StaticCase::kLateral, st.lateral_stiffness, "lateral_stiffness", "N/m");
    tangential(StaticCase::kLongitudinal, st.longitudinal_stiffness, "longitudinal_stiffness", "N/m");
    tangential(StaticCase::kTorsion, st.torsional_stiffness, "torsional_stiffness", "N m/rad");
    if (st.footprint) {
      FTireStaticCaseOptions o;
      o.pressure = pp.pressure;
      o.load_n = d.operating.nominal_load;
      const FTireStaticCaseSummary s = ftire_static_load_case(*model, o);
      const bool ok = s.converged && !s.steps.empty();
      add(validation, skey + "footprint.length", "m", st.footprint->length,
          ok ? s.steps.back().footprint_length_m : nan, 0.0, "at the nominal load");
      add(validation, skey + "footprint.width", "m", st.footprint->width,
          ok ? s.steps.back().footprint_width_m : nan, 0.0, "at the nominal load");
    }
  }
  for (auto* list : {&fitted, &validation})
    for (PreprocessTarget& t : *list) summary.targets.push_back(std::move(t));
}

// Solves one pressure: the static unknowns by Broyden, then Ceres' dogleg where that stalls
// (the modal unknowns inside every evaluation), then the dampers from their linear system.
// `pi` indexes options.warm_jacobians. pp.start is the start on entry and the solution after.
PressureSolution solve_pressure(const Fixed& fixed, PressureProblem& pp, std::size_t pi,
                                const PreprocessOptions& options, std::atomic<int>& evaluations,
                                const SourceLocation& where) {
  PressureSolution out;
  std::string last_failure;
  std::mutex failure_mutex;
  auto* cost = new TargetCost(fixed, pp, options, evaluations, last_failure, failure_mutex);
  const std::vector<int> su = cost->unknowns();
  const int m = static_cast<int>(su.size());
  // the modal unknowns at the start point first (also checks the start is usable)
  if (!solve_modal(fixed, pp, pp.start, last_failure))
    throw NumericalError("preprocessing at " + num(pp.pressure * 1e-5) + " bar: " + last_failure);
  std::vector<double> z(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k)
    z[static_cast<std::size_t>(k)] = to_solver(su[k], pp.start[static_cast<std::size_t>(su[k])]);
  // a start that already meets every target (a warm start from the same data) needs no solve
  std::vector<double> r0v(static_cast<std::size_t>(m));
  const bool start_ok = m == 0 || cost->residuals(z.data(), r0v.data());
  double r0n = 0.0;
  for (double v : r0v) r0n += v * v;
  const double keep = options.warm_start.empty() ? options.tolerance
                                                 : std::max(options.tolerance, options.warm_tolerance);
  const bool solve = !(start_ok && std::sqrt(r0n) <= keep);
  const std::vector<double> z_start = z;
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, z.data());
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  // Powell's dogleg: a square system, so the Gauss-Newton step is the Newton step, kept
  // inside a trust region of radius 1 on the log scale (a factor e) at the start
  so.trust_region_strategy_type = ceres::DOGLEG;
  so.minimizer_progress_to_stdout = false;
  so.max_num_iterations = options.max_iterations;
  so.function_tolerance = 1e-8;  // a non-zero minimum (data outside the model family) ends here
  so.gradient_tolerance = 1e-16;
  so.parameter_tolerance = 1e-12;
  so.initial_trust_region_radius = 1.0;
  so.logging_type = ceres::SILENT;

  ToleranceCallback stop(options.tolerance);
  so.callbacks.push_back(&stop);
  ceres::Solver::Summary cs;
  if (solve) {
    // Broyden first (few evaluations near the solution), Ceres' dogleg where it stalls
    int bi = 0;
    Eigen::MatrixXd jac;
    if (start_ok && pi < options.warm_jacobians.size()) jac = options.warm_jacobians[pi];
    const bool done = broyden_solve(*cost, z, r0v, options.tolerance, options.max_iterations, bi, jac);
    out.jacobian = jac;
    out.iterations += bi;
    if (!done) {
      ceres::Solve(so, &problem, &cs);
      out.iterations += static_cast<int>(cs.iterations.size()) - 1;  // iteration 0 is the start
    }
  } else {
    // kept for the next warm start, one entry per pressure
    if (pi < options.warm_jacobians.size()) out.jacobian = options.warm_jacobians[pi];
  }
  std::string point_failure;
  const std::optional<Point> xs = cost->point(z.data(), point_failure);
  if (!xs)
    throw NumericalError("preprocessing at " + num(pp.pressure * 1e-5) + " bar: " + point_failure);
  const Point x = *xs;
  pp.start = x;
  out.x = x;
  if (!options.reassess) out.achieved = cost->achieved_at(z);

  // the solver's last residual (the frequencies hold exactly at every point); assess() below
  // evaluates every target again with the written data
  if (solve) {
    double rn = 0.0;
    for (double v : r0v) rn += v * v;
    const double final_norm = !cs.iterations.empty() && cs.IsSolutionUsable() ? std::sqrt(2.0 * cs.final_cost)
                                                                              : std::sqrt(rn);
    if (!(final_norm <= options.tolerance)) {
      std::ostringstream msg;
      msg << "at " << num(pp.pressure * 1e-5) << " bar the solver ended at |r| = " << num(final_norm, 3);
      if (!cs.message.empty()) msg << " with '" << cs.message << "'";
      if (!last_failure.empty()) msg << "; last failed evaluation: " << last_failure;
      // where it ended: an unknown run off towards a bound points at data outside the model family
      // (those whose log, or the share's logit, moved by more than ln 1e4 are flagged: they went
      // towards 0, 1 or infinity without meeting their target)
      msg << "; the static unknowns there:";
      std::vector<std::string> ran_off;
      for (int k = 0; k < m; ++k) {
        const std::size_t kk = static_cast<std::size_t>(k);
        msg << (k ? ", " : " ") << unknown_name(su[k]) << " " << num(x[static_cast<std::size_t>(su[k])], 4);
        if (su[k] != kRadialProgression && std::abs(z[kk] - z_start[kk]) > std::log(1e4)) {
          msg << " (start " << num(from_solver(su[k], z_start[kk]), 4) << ")";
          ran_off.push_back(unknown_name(su[k]));
        }
      }
      if (!ran_off.empty()) {
        msg << "; ";
        for (std::size_t k = 0; k < ran_off.size(); ++k) msg << (k ? ", " : "") << ran_off[k];
        msg << " went towards 0 or infinity (a factor of 1e4 or more from the start) without "
               "meeting the targets: the data lie outside what the ring model reproduces "
               "(docs/ftire-preprocessing.md)";
      }
      out.message = msg.str();
    }
  }

  // dampers: the projected damping ratios are linear in the four dampers (the modes do not
  // depend on them): zeta_i = sum_j A_ij c_j, A_ij = phi_i^H D_j phi_i / (2 omega_i)
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  Eigen::Vector4d zeta;
  for (int i = 0; i < 4; ++i)
    for (const Mode& md : pp.modal->modes)
      if (md.name == kDamperModes[i]) zeta(i) = md.damping_ratio;
  for (int j = 0; j < 4; ++j) {
    Dampers unit;
    (j == 0 ? unit.tangential : j == 1 ? unit.radial : j == 2 ? unit.lateral : unit.torsion) = 1.0;
    const BeltModel bm(belt_at(fixed, x, unit, pp.pressure));
    for (int i = 0; i < 4; ++i) {
      const ModeSelector sel = *selector_of(kDamperModes[i]);
      const BeltWaveReduction red = reduce_to_wave(bm, pp.pressure, sel.wave_number);
      const std::vector<BeltWaveMode> modes = belt_wave_modes(red);
      if (const BeltWaveMode* md = pick(modes, red, sel)) a(i, j) = md->damping_ratio;
    }
  }
  const Eigen::Vector4d c = a.fullPivLu().solve(zeta);
  for (int j = 0; j < 4; ++j)
    if (!(c(j) >= 0.0)) {
      const std::string mkey = "modal[" + std::to_string(pp.modal_index) + "].modes.";
      throw InputError(where,
                       mkey + "in_plane_rotation.damping_ratio, " + mkey +
                           "in_plane_translation.damping_ratio, " + mkey +
                           "out_of_plane_translation.damping_ratio, " + mkey +
                           "out_of_plane_rotation.damping_ratio",
                       "damping ratios that non-negative dampers produce",
                       std::string("a negative ") +
                           (j == 0 ? "tangential" : j == 1 ? "radial" : j == 2 ? "lateral" : "torsion-to-rim") +
                           " damper (" + num(c(j)) + ")");
    }
  pp.dampers = {c(0), c(1), c(2), c(3)};
  out.dampers = pp.dampers;
  out.damping = a * c;
  return out;
}

PreprocessSummary preprocess_tire_data(const TireDataFile& file, const std::string& label,
                                       const PreprocessOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  PreprocessSummary summary;
  if (const std::string m = options.Validate(); !m.empty())
    throw InputError("preprocessing options: " + m);
  const TireData& d = file.basic;
  const SourceLocation where{label, 0, 0};
  Setup setup = make_setup(file, label, options);
  summary.assumed = setup.assumed;
  Fixed& fixed = setup.fixed;
  std::vector<PressureProblem>& problems = setup.problems;

  // ---- solve each pressure ----
  std::atomic<int> evaluations{0};
  std::vector<PressureSolution> solutions(problems.size());
  if (!options.warm_start.empty() && problems.size() > 1 && options.threads >= 2) {
    // A warm start gives every pressure its own start, so the pressures are independent: they
    // are solved at once, the threads shared out (the same results as one after the other: a
    // fit's warm re-solve, whose Jacobians are known, is otherwise one evaluation after another).
    PreprocessOptions each = options;
    each.threads = std::max(1, options.threads / static_cast<int>(problems.size()));
    std::vector<std::exception_ptr> errors(problems.size());
    parallel_for(static_cast<int>(problems.size()), options.threads, [&](int pi) {
      const auto i = static_cast<std::size_t>(pi);
      try {
        solutions[i] = solve_pressure(fixed, problems[i], i, each, evaluations, where);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    });
    for (const std::exception_ptr& e : errors)  // the first pressure's error, as in turn
      if (e) std::rethrow_exception(e);
  } else {
    for (std::size_t pi = 0; pi < problems.size(); ++pi) {
      PressureProblem& pp = problems[pi];
      if (pi > 0 && options.warm_start.empty()) {
        // start from the first pressure's solution (the ring estimates cover the modal unknowns)
        const Point& prev = solutions[0].x;
        for (int u : {kRadialProgression, kFrictionShare, kInPlaneBending, kSectionBending,
                      kTorsionCoupling, kOutOfPlaneBending})
          if (std::find(pp.active.begin(), pp.active.end(), u) != pp.active.end())
            pp.start[static_cast<std::size_t>(u)] = prev[static_cast<std::size_t>(u)];
      }
      solutions[pi] = solve_pressure(fixed, pp, pi, options, evaluations, where);
    }
  }
  for (PressureSolution& s : solutions) {
    summary.jacobians.push_back(std::move(s.jacobian));
    summary.iterations += s.iterations;
    if (summary.message.empty()) summary.message = s.message;
  }

  // ---- the pressure law through both pressures ----
  BeltParameters out = belt_at(fixed, solutions[0].x, solutions[0].dampers, problems[0].pressure);
  if (problems.size() == 2) {
    const BeltParameters two = belt_at(fixed, solutions[1].x, solutions[1].dampers, problems[1].pressure);
    const double p1 = problems[0].pressure, p2 = problems[1].pressure;
    // value v1 at p1 (the reference), v2 at p2: k_p = (v2 / v1 - 1) / (p2 / p1 - 1)
    const auto kp = [&](double v1, double v2) {
      return v1 > 0.0 ? (v2 / v1 - 1.0) / (p2 / p1 - 1.0) : 0.0;
    };
    out.radial.pressure_sensitivity = kp(out.radial.stiffness, two.radial.stiffness);
    out.radial.friction_stiffness_pressure_sensitivity =
        kp(out.radial.friction_stiffness, two.radial.friction_stiffness);
    out.radial.friction_force_pressure_sensitivity =
        kp(out.radial.friction_force, two.radial.friction_force);
    out.radial.quadratic_pressure_sensitivity =
        kp(out.radial.stiffness_quadratic, two.radial.stiffness_quadratic);
    for (auto member : {&BeltParameters::radial, &BeltParameters::tangential, &BeltParameters::lateral}) {
      if (member != &BeltParameters::radial)
        (out.*member).pressure_sensitivity = kp((out.*member).stiffness, (two.*member).stiffness);
      (out.*member).damping_pressure_sensitivity = kp((out.*member).damping, (two.*member).damping);
    }
    for (auto member : {&BeltParameters::torsion_to_rim, &BeltParameters::lateral_bending_to_rim}) {
      (out.*member).pressure_sensitivity = kp((out.*member).stiffness, (two.*member).stiffness);
      (out.*member).damping_pressure_sensitivity = kp((out.*member).damping, (two.*member).damping);
    }
    out.pressure_width_sensitivity = kp(out.pressure_width, two.pressure_width);
    for (auto member : {&BeltParameters::in_plane_bending, &BeltParameters::out_of_plane_bending,
                        &BeltParameters::torsion})
      (out.*member).pressure_sensitivity = kp((out.*member).stiffness, (two.*member).stiffness);
  } else {
    out.radial.pressure_sensitivity = 0.5;
    out.tangential.pressure_sensitivity = 0.5;
    out.lateral.pressure_sensitivity = 0.5;
    out.torsion_to_rim.pressure_sensitivity = 0.5;
  }
  // ---- Maxwell elements from rolling (optional): share s_m = k_m / k_r and tau = c_m / k_m ----
  if (options.fit_rolling) {
    const PressureProblem& pp = problems.front();
    const std::vector<RollingPoint> rp = rolling_points(pp, d.operating.nominal_load);
    if (rp.empty()) {
      summary.assumed.push_back("fit_rolling: no two rolling curves at the reference pressure");
    } else {
      const auto with = [&](double share, double tau) {
        BeltParameters b = out;
        b.radial.maxwell_stiffness = share * b.radial.stiffness;
        b.radial.maxwell_damping = tau * b.radial.maxwell_stiffness;
        return b;
      };
      std::string failure;
      // r(z) for z = (log s_m, log tau)
      const auto residual = [&](const Eigen::Vector2d& z, Eigen::Vector2d& r) {
        const FTireModel m(with(std::exp(z(0)), std::exp(z(1))), fixed.tread, fixed.friction);
        const auto f = rolling_pair(m, pp.pressure, rp, failure);
        ++evaluations;
        if (!f) return false;
        for (int k = 0; k < 2; ++k) r(k) = (*f)[static_cast<std::size_t>(k)] / rp[static_cast<std::size_t>(k)].fz - 1.0;
        return true;
      };
      // Newton with a forward-difference Jacobian (step 0.05 on the log scale: the free-rolling
      // runs' own scatter is ~1e-4 of F_z) and steps of at most 1
      Eigen::Vector2d z(std::log(0.05), std::log(0.002)), r;
      bool ok = residual(z, r);
      for (int it = 0; ok && it < 8 && r.cwiseAbs().maxCoeff() > 0.2 * kForceTolerance; ++it) {
        Eigen::Matrix2d j;
        for (int k = 0; k < 2 && ok; ++k) {
          Eigen::Vector2d zk = z, rk;
          zk(k) += 0.05;
          ok = residual(zk, rk);
          j.col(k) = (rk - r) / 0.05;
        }
        if (!ok) break;
        Eigen::Vector2d dz = -j.fullPivLu().solve(r);
        if (!dz.allFinite()) break;
        if (dz.cwiseAbs().maxCoeff() > 1.0) dz /= dz.cwiseAbs().maxCoeff();
        Eigen::Vector2d rt;
        if (!residual(z + dz, rt)) break;
        z += dz;
        r = rt;
        ++summary.iterations;
      }
      if (ok) {
        out = with(std::exp(z(0)), std::exp(z(1)));
        summary.assumed.erase(std::remove_if(summary.assumed.begin(), summary.assumed.end(),
                                             [](const std::string& a) { return a.rfind("belt_radial_maxwell", 0) == 0; }),
                              summary.assumed.end());
      } else {
        summary.message = "the rolling fit failed: " + failure;
      }
    }
  }
  summary.internal = belt_internal_values(out);

  // ---- every target again with the model as the file will load it, then validation ----
  // (or, without options.reassess, the fitted targets as the solver met them)
  if (!report_from_solver(setup, options, solutions, summary)) {
    TireDataFile written = file;
    written.preprocessed = preprocessed_data_for(file, summary);
    assess(written, label, setup, options, summary);
  }
  summary.evaluations = evaluations;
  summary.termination = summary.worst_target_ratio() <= 1.0 ? PreprocessTermination::kConverged
                                                             : PreprocessTermination::kNoConvergence;
  if (summary.ok()) summary.message.clear();
  else if (summary.message.empty())
    summary.message = "the solver met its tolerance, but the written internal data's own analyses miss "
                      "these targets (a non-finite one could not be evaluated)";
  summary.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return summary;
}

PreprocessSummary check_preprocessed(const TireDataFile& file, const std::string& label,
                                     const PreprocessOptions& options) {
  const auto t_start = std::chrono::steady_clock::now();
  if (const std::string m = options.Validate(); !m.empty())
    throw InputError("preprocessing options: " + m);
  if (!file.preprocessed)
    throw InputError(SourceLocation{label, 0, 0}, "preprocessed", "internal data (a second document)",
                     "none");
  PreprocessSummary summary;
  const Setup setup = make_setup(file, label, options);
  summary.assumed = setup.assumed;
  summary.internal = file.preprocessed->internal;
  summary.cached = true;
  assess(file, label, setup, options, summary);
  summary.termination = summary.worst_target_ratio() <= 1.0 ? PreprocessTermination::kConverged
                                                             : PreprocessTermination::kNoConvergence;
  if (!summary.ok()) summary.message = "the internal data does not meet every target";
  summary.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return summary;
}

TireData model_basic_data(const TireDataFile& file, const std::string& label,
                          const ModelDataRequest& request) {
  const std::unique_ptr<FTireModel> model = load_ftire_model(file, label);
  TireData out = file.basic;
  out.modal.clear();
  out.static_data.clear();
  const char* names[4] = {"in_plane_rotation", "in_plane_translation", "out_of_plane_translation",
                          "out_of_plane_rotation"};
  for (double p : request.pressures) {
    ModalDataSet ms;
    ms.pressure = p;
    for (const char* name : names) {
      const ModeSelector sel = *selector_of(name);
      const BeltWaveReduction red = reduce_to_wave(model->belt(), p, sel.wave_number);
      const std::vector<BeltWaveMode> modes = belt_wave_modes(red);
      const BeltWaveMode* m = pick(modes, red, sel);
      if (!m) throw NumericalError(std::string("model_basic_data: no ") + name + " mode");
      ms.modes.push_back({name, m->frequency_hz, m->damping_ratio});
    }
    out.modal.push_back(ms);
    StaticDataSet st;
    st.pressure = p;
    ForceDeflection curve;
    curve.deflection = request.deflections;
    const auto run = [&](StaticCase c, std::optional<CleatSpec> cleat, double camber) {
      StaticRun r;
      r.key = std::string("model ") + to_string(c);
      r.load_case = c;
      r.cleat = cleat;
      r.camber = camber;
      r.curve = &curve;
      std::string failure;
      const auto f = run_static(*model, r, p, static_cast<int>(curve.deflection.size()) - 1,
                                request.max_static_step, failure);
      if (!f) throw NumericalError("model_basic_data: " + failure);
      ForceDeflection fd = curve;
      fd.fz = *f;
      return fd;
    };
    CleatSpec cs;
    cs.cleat = request.cleat;
    st.flat = run(StaticCase::kFlat, std::nullopt, 0.0);
    st.cleat_transversal = CleatCase{request.cleat, run(StaticCase::kCleatTransversal, cs, 0.0)};
    st.cleat_longitudinal = CleatCase{request.cleat, run(StaticCase::kCleatLongitudinal, cs, 0.0)};
    st.camber_flat = CamberFlatCase{request.camber, run(StaticCase::kCamberFlat, std::nullopt, request.camber)};
    for (double v : request.rolling_speeds) {
      RollingCase rc;
      rc.speed = v;
      rc.curve.deflection = request.rolling_deflections.empty() ? request.deflections : request.rolling_deflections;
      for (double dd : rc.curve.deflection) {
        std::string failure;
        const auto f = rolling_fz(*model, p, dd, v, failure);
        if (!f) throw NumericalError("model_basic_data: " + failure);
        rc.curve.fz.push_back(*f);
      }
      st.rolling.push_back(rc);
    }
    out.static_data.push_back(st);
  }
  return out;
}

PreprocessFileResult preprocess_file(const std::string& path, const PreprocessOptions& options,
                                     bool force) {
  PreprocessFileResult r{load_tire_data_file(path), std::nullopt, false, false};
  const bool current = r.file.preprocessed_is_current(kPreprocessingVersion);
  const bool hand = r.file.preprocessed && r.file.preprocessed->hand_parameterized;
  if (!force && (current || hand)) {
    r.stale_hand_data = hand && r.file.basic_sha256 != r.file.preprocessed->basic_data_sha256;
    return r;
  }
  PreprocessSummary s = preprocess_tire_data(r.file, path, options);
  if (!s.ok()) {
    std::ostringstream m;
    m << path << ": preprocessing did not meet its targets: " << s.message << "\n";
    for (const PreprocessTarget& t : s.targets)
      if (t.fitted)
        m << "  " << t.key << ": target " << num(t.target) << " " << t.unit << ", achieved "
          << num(t.achieved) << " (" << std::showpos << std::setprecision(3)
          << 100.0 * t.relative_error << std::noshowpos << " %, tolerance "
          << 100.0 * t.tolerance << " %)" << (std::isfinite(t.achieved) || t.note.empty() ? "" : ": " + t.note)
          << "\n";
    throw NumericalError(m.str());
  }
  const std::string text = read_text_file(path);
  if (tire_data_hash(text) != r.file.basic_sha256)
    throw InputError(path + ": the basic data changed while it was preprocessed; run again");
  const std::string updated = append_preprocessed(text, preprocessed_data_for(r.file, s));
  write_text_atomic(path, updated, {});
  r.wrote = true;
  r.file = load_tire_data_file(path);
  r.summary = std::move(s);
  return r;
}

}  // namespace ftire
