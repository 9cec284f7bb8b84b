// FTire/fit: the objective, the optimizers and the diagnostics (ftire/fit.h, docs/ftire-fit.md).
#include "ftire/fit.h"

#include <ceres/ceres.h>
#include <nlopt.hpp>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>

#include "fit_internal.h"
#include "ftire/error.h"
#include "ftire/ftire_model.h"
#include "ftire/parallel.h"

namespace ftire {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string file_name(const std::string& path) { return std::filesystem::path(path).filename().string(); }

// ---- residual layout ------------------------------------------------------------------------

// One compared channel of one test over its window.
struct Block {
  int test = 0;
  Load quantity = Load::kFz;
  Axes axes = Axes::kW;
  std::string source;
  std::vector<double> t, m;  // times and measured values of the samples compared
  double sigma = 1.0;        // measured standard deviation over the window
  double weight = 1.0;       // test weight x channel weight
};

struct Layout {
  std::vector<Block> blocks;
  int residuals = 0;
};

const FitTestSettings* find_settings(const std::vector<FitTestSettings>& list, const CleatMeasurement& m) {
  const std::string name = file_name(m.path);
  for (const FitTestSettings& s : list)
    if (s.file == name) return &s;
  return nullptr;
}

// What one test compares in one stage (stage == nullptr: the plan alone, for the report).
// Precedence: the stage's entry for the test, then the stage's channels or window, then the
// plan's entry for the test, then the plan's channels or window.
struct TestView {
  double weight = 1.0;
  const std::vector<FitChannel>* channels = nullptr;
  FitWindow window;
};
TestView view_of(const FitPlan& plan, const FitStage* stage, const CleatMeasurement& m) {
  const FitTestSettings* ts = stage ? find_settings(stage->tests, m) : nullptr;
  const FitTestSettings* ps = find_settings(plan.tests, m);
  TestView v;
  v.weight = ts ? ts->weight : ps ? ps->weight : 1.0;
  if (ts && ts->channels) v.channels = &*ts->channels;
  else if (stage && stage->channels) v.channels = &*stage->channels;
  else if (ps && ps->channels) v.channels = &*ps->channels;
  else v.channels = &plan.channels;
  if (ts && ts->window) v.window = *ts->window;
  else if (stage && stage->window) v.window = *stage->window;
  else if (ps && ps->window) v.window = *ps->window;
  else v.window = plan.window;
  return v;
}

// The latest window end of a test over the plan and its stages: what the simulation must cover.
double window_end(const FitPlan& plan, const CleatMeasurement& m) {
  double to = view_of(plan, nullptr, m).window.to_s;
  for (const FitStage& st : plan.stages) to = std::max(to, view_of(plan, &st, m).window.to_s);
  return to;
}

Layout make_layout(const FitPlan& plan, const std::vector<CleatMeasurement>& meas, const FitStage* stage) {
  Layout L;
  for (std::size_t i = 0; i < meas.size(); ++i) {
    const CleatMeasurement& me = meas[i];
    const TestView view = view_of(plan, stage, me);
    const double wt = view.weight;
    const std::vector<FitChannel>& chans = *view.channels;
    const FitWindow& w = view.window;
    const double tc = me.cleat_time_s();
    for (const FitChannel& c : chans) {
      if (!(c.weight * wt > 0.0)) continue;
      const MeasuredChannel* mc = me.find(c.quantity);
      if (!mc)
        throw InputError({me.path, 0, 0}, std::string("channel ") + to_string(c.quantity),
                         std::string("a measured ") + to_string(c.quantity) + " channel (the fit plan " +
                             plan.path + " compares it)",
                         "none");
      Block b;
      b.test = static_cast<int>(i);
      b.quantity = c.quantity;
      b.axes = mc->axes;
      b.source = mc->source;
      b.weight = c.weight * wt;
      for (std::size_t k = 0; k < me.time_s.size(); ++k) {
        const double t = me.time_s[k];
        if (t < tc + w.from_s || t > tc + w.to_s || !std::isfinite(mc->values[k])) continue;
        b.t.push_back(t);
        b.m.push_back(mc->values[k]);
      }
      if (b.t.size() < 8)
        throw InputError({me.path, 0, 0}, "window",
                         "at least 8 available samples of " + mc->source + " in the window [" +
                             format_number(tc + w.from_s) + ", " + format_number(tc + w.to_s) + "] s",
                         std::to_string(b.t.size()));
      double mean = 0.0;
      for (double x : b.m) mean += x / b.m.size();
      double var = 0.0;
      for (double x : b.m) var += (x - mean) * (x - mean) / b.m.size();
      b.sigma = std::sqrt(var);
      if (!(b.sigma > 0.0))
        throw InputError({me.path, mc->line, 0}, mc->source, "a channel that varies over the window", "a constant");
      L.residuals += static_cast<int>(b.t.size());
      L.blocks.push_back(std::move(b));
    }
  }
  const auto check = [&](const std::vector<FitTestSettings>& list, const std::string& prefix) {
    for (const FitTestSettings& s : list) {
      bool found = false;
      for (const CleatMeasurement& m : meas) found = found || file_name(m.path) == s.file;
      if (!found)
        throw InputError({plan.path, 0, 0}, prefix + "tests." + s.file, "the file name of one of the measurements",
                         "no such measurement");
    }
  };
  const std::string where = stage ? "stages[" + std::to_string(stage - plan.stages.data()) + "]." : "";
  check(plan.tests, "");
  if (stage) check(stage->tests, where);
  if (L.blocks.empty())
    throw InputError({plan.path, 0, 0}, where + "tests", "at least one test channel with a weight > 0", "none");
  return L;
}

// The simulated channel at time t (linear interpolation of the uniformly sampled run).
double simulated_at(const CleatTestResult& run, Load q, Axes a, double t) {
  const std::vector<double>& ts = run.time_s;
  const double dt = ts.size() > 1 ? ts[1] - ts[0] : 1.0;
  double u = t / dt;
  std::size_t j = static_cast<std::size_t>(std::max(0.0, std::floor(u)));
  if (j + 1 >= ts.size()) j = ts.size() - 2;
  u = std::clamp(u - static_cast<double>(j), 0.0, 1.0);
  const auto at = [&](std::size_t k) {
    const Eigen::Vector3d F(run.fx_n[k], run.fy_n[k], run.fz_n[k]), M(run.mx_nm[k], run.my_nm[k], run.mz_nm[k]);
    return load_in_axes(q, a, F, M, run.axle_height_m);
  };
  return (1.0 - u) * at(j) + u * at(j + 1);
}

// What one block's residuals say (for the report).
struct BlockFit {
  double rms = 0.0, offset = 0.0, drift = 0.0;
  std::vector<double> simulated;  // with the nuisance terms added (comparable to the measurement)
};

// r = sqrt(w / n) e / sigma with e = (s - m) projected off span{1, t} (or {1}, or nothing).
void block_residuals(const Block& b, const CleatTestResult& run, FitNuisance nuisance, double* r, BlockFit* fit) {
  const std::size_t n = b.t.size();
  std::vector<double> d(n), s(n);
  double tbar = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = simulated_at(run, b.quantity, b.axes, b.t[i]);
    d[i] = s[i] - b.m[i];
    tbar += b.t[i] / n;
  }
  double a = 0.0, slope = 0.0;
  if (nuisance != FitNuisance::kNone) {
    double dm = 0.0;
    for (double x : d) dm += x / n;
    a = dm;
    if (nuisance == FitNuisance::kOffsetDrift) {
      double stt = 0.0, std_ = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        stt += (b.t[i] - tbar) * (b.t[i] - tbar);
        std_ += (b.t[i] - tbar) * (d[i] - dm);
      }
      slope = stt > 0.0 ? std_ / stt : 0.0;
    }
  }
  const double scale = std::sqrt(b.weight / n) / b.sigma;
  double ss = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = d[i] - a - slope * (b.t[i] - tbar);
    r[i] = scale * e;
    ss += e * e;
  }
  if (fit) {
    fit->rms = std::sqrt(ss / n);
    fit->offset = -(a + slope * (b.t.front() - tbar));  // measured - simulated
    fit->drift = -slope;
    fit->simulated.resize(n);
    for (std::size_t i = 0; i < n; ++i) fit->simulated[i] = s[i] - a - slope * (b.t[i] - tbar);
  }
}

// ---- evaluations ----------------------------------------------------------------------------

struct Prepared {
  PreprocessedData internal;
  std::vector<InternalValue> values;
  std::vector<Eigen::MatrixXd> jacobians;
};

struct Evaluation {
  bool ok = false;
  std::string failure;
  std::vector<CleatTestResult> runs;
  std::shared_ptr<const Prepared> prepared;
};

}  // namespace

bool accepted_at_floor(const PreprocessSummary& s, double floor) {
  if (s.ok()) return true;
  if (!(floor > 0.0) || s.internal.empty()) return false;
  int fitted = 0;
  for (const PreprocessTarget& t : s.targets) {
    if (!t.fitted) continue;
    ++fitted;
    // a failed static path leaves its targets non-finite
    if (!std::isfinite(t.relative_error) || std::abs(t.relative_error) > floor) return false;
  }
  return fitted > 0;
}

namespace {

// Preprocesses and simulates candidates; owns the preprocessing cache and the statistics.
class Evaluator {
 public:
  Evaluator(const FitPlan& plan, const std::vector<CleatMeasurement>& meas, const FitOptions& options,
            FitSummary& stats, std::shared_ptr<const Prepared> warm)
      : plan_(plan), meas_(meas), options_(options), stats_(stats), warm_(std::move(warm)) {}

  bool stopped() const { return !ignore_stop_ && (forced_stop_ || (options_.stop && options_.stop->load())); }
  // the final report evaluation runs even after a stop; stopped() stays true afterwards
  void ignore_stop() { ignore_stop_ = true; }
  void restore_stop(bool was_stopped) {
    ignore_stop_ = false;
    forced_stop_ = was_stopped;
  }

  std::vector<Evaluation> run(const std::vector<TireData>& cands) {
    const int nc = static_cast<int>(cands.size());
    std::vector<Evaluation> ev(nc);
    std::vector<std::unique_ptr<FTireModel>> models(nc);
    std::shared_ptr<const Prepared> warm;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      warm = warm_;
    }
    const int inner_threads = nc == 1 ? options_.threads : 1;
    parallel_for(nc, options_.threads, [&](int i) {
      const auto t0 = Clock::now();
      try {
        ev[i].prepared = prepare(cands[i], warm, inner_threads, ev[i].failure);
        if (ev[i].prepared) {
          TireDataFile f;
          f.basic = cands[i];
          f.basic_sha256 = ev[i].prepared->internal.basic_data_sha256;
          f.preprocessed = ev[i].prepared->internal;
          models[i] = load_ftire_model(f, "<fit candidate>");
        }
      } catch (const std::exception& e) {
        ev[i].failure = std::string("preprocessing: ") + e.what();
        ev[i].prepared.reset();
      }
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.preprocess_time_s += seconds_since(t0);
    });
    const int nt = static_cast<int>(meas_.size());
    for (Evaluation& e : ev) e.runs.resize(nt);
    std::vector<std::string> sim_fail(static_cast<std::size_t>(nc) * nt);
    parallel_for(nc * nt, options_.threads, [&](int k) {
      const int i = k / nt, j = k % nt;
      if (!models[i] || stopped()) return;
      const auto t0 = Clock::now();
      CleatTestOptions o = meas_[j].conditions;
      o.step_s = plan_.step_s;
      // up to the test's window end (no later sample is compared), one step beyond for the
      // interpolation
      o.duration_s = std::min(meas_[j].time_s.back(),
                              meas_[j].cleat_time_s() + window_end(plan_, meas_[j])) +
                     plan_.step_s;
      o.simulation.max_rim_rotation_per_step = cands[i].discretization.max_rim_rotation_per_step;
      try {
        CleatTestResult r = run_cleat_test(*models[i], o);
        bool finite = r.converged;
        for (double x : r.fz_n) finite = finite && std::isfinite(x);
        for (double x : r.fx_n) finite = finite && std::isfinite(x);
        if (!r.converged) sim_fail[k] = file_name(meas_[j].path) + ": " + r.message;
        else if (!finite) sim_fail[k] = file_name(meas_[j].path) + ": non-finite forces";
        ev[i].runs[j] = std::move(r);
      } catch (const std::exception& e) {
        sim_fail[k] = file_name(meas_[j].path) + ": " + e.what();
      }
      std::lock_guard<std::mutex> lock(mutex_);
      stats_.simulation_time_s += seconds_since(t0);
    });
    std::lock_guard<std::mutex> lock(mutex_);
    for (int i = 0; i < nc; ++i) {
      ++stats_.evaluations;
      if (!models[i] && ev[i].failure.empty()) ev[i].failure = "stopped";
      for (int j = 0; j < nt && ev[i].failure.empty(); ++j)
        if (!sim_fail[i * nt + j].empty()) ev[i].failure = "simulation " + sim_fail[i * nt + j];
      if (ev[i].failure.empty() && stopped()) ev[i].failure = "stopped";
      ev[i].ok = ev[i].failure.empty();
      if (!ev[i].ok && ev[i].failure != "stopped") {
        ++stats_.rejected;
        if (stats_.rejections.size() < 10) stats_.rejections.push_back(ev[i].failure);
      }
    }
    return ev;
  }

  // A new warm start for the candidates that follow (a new stage); the cached results of the
  // old one are dropped, so that within a stage the objective depends on the parameters only.
  void set_warm(std::shared_ptr<const Prepared> p) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!p) return;
    warm_ = std::move(p);
    cache_.clear();
  }

 private:
  std::shared_ptr<const Prepared> prepare(const TireData& cand, const std::shared_ptr<const Prepared>& warm,
                                          int threads, std::string& failure) {
    const std::string hash = tire_data_hash(format_basic_data(cand));
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = cache_.find(hash);
      if (it != cache_.end()) {
        ++stats_.cache_hits;
        return it->second;
      }
    }
    TireDataFile f;
    f.basic = cand;
    f.basic_sha256 = hash;
    PreprocessOptions po;
    po.tolerance = plan_.preprocess_tolerance;
    po.warm_tolerance = plan_.preprocess_warm_tolerance;
    po.validate = false;
    po.reassess = false;  // the targets as the solver met them: one static evaluation less per pressure
    po.threads = threads;
    po.max_iterations = 60;
    if (warm && !plan_.preprocess_cold) {
      po.warm_start = warm->values;
      po.warm_jacobians = warm->jacobians;
    }
    const PreprocessSummary s = preprocess_tire_data(f, "<fit candidate>", po);
    if (!accepted_at_floor(s, plan_.preprocess_floor)) {
      failure = "preprocessing did not converge: " + s.message;
      return nullptr;
    }
    if (!s.ok()) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++stats_.floor_accepted;
    }
    auto p = std::make_shared<Prepared>();
    p->internal = preprocessed_data_for(f, s);
    p->values = s.internal;
    p->jacobians = s.jacobians;
    std::lock_guard<std::mutex> lock(mutex_);
    if (cache_.size() > 2000) cache_.clear();
    cache_[hash] = p;
    return p;
  }

  const FitPlan& plan_;
  const std::vector<CleatMeasurement>& meas_;
  const FitOptions& options_;
  FitSummary& stats_;
  std::shared_ptr<const Prepared> warm_;
  std::map<std::string, std::shared_ptr<const Prepared>> cache_;
  std::mutex mutex_;
  bool ignore_stop_ = false, forced_stop_ = false;
};

// ---- one stage's problem in solver scale ----------------------------------------------------

class StageProblem {
 public:
  StageProblem(Evaluator& ev, const Layout& layout, const FitPlan& plan, std::vector<FitParameter> params,
               const TireData& current, int max_evaluations)
      : ev_(ev), layout_(layout), plan_(plan), params_(std::move(params)), current_(current),
        limit_(max_evaluations) {
    TireData copy = current_;
    const auto items = fit_detail::basic_data_items(copy);
    for (const FitParameter& p : params_) {
      const fit_detail::BasicDataItem* it = fit_detail::find_item(items, p.key);
      tables_.push_back(it && it->table ? *it->table : std::vector<double>{});
      lo_.push_back(to_z(p, p.lower));
      hi_.push_back(to_z(p, p.upper));
    }
  }

  int n() const { return static_cast<int>(params_.size()); }
  int m() const { return layout_.residuals; }
  const std::vector<double>& lower() const { return lo_; }
  const std::vector<double>& upper() const { return hi_; }
  static double to_z(const FitParameter& p, double v) { return p.log_scale ? std::log(v) : v; }
  double value(int j, double z) const { return params_[j].log_scale ? std::exp(z) : z; }
  int evaluations() const { return evaluations_; }
  bool limit_reached() const { return evaluations_ >= limit_; }
  bool stopped() const { return ev_.stopped(); }

  TireData candidate(const double* z) const {
    TireData d = current_;
    for (int j = 0; j < n(); ++j)
      fit_detail::set_parameter(d, params_[j], value(j, std::clamp(z[j], lo_[j], hi_[j])), &tables_[j]);
    return d;
  }

  // Residuals at z (and the row-major m x n Jacobian by forward differences, columns in parallel
  // with the base point). False when the point could not be evaluated (rejected, stopped, limit).
  bool evaluate(const double* z_in, double* r, double* jac) {
    // a point outside the bounds is evaluated at its projection onto them (Ceres runs without
    // bounds: with them it line-searches every projected step with full Jacobians)
    std::vector<double> zb(z_in, z_in + n());
    for (int j = 0; j < n(); ++j) zb[j] = std::clamp(zb[j], lo_[j], hi_[j]);
    const double* z = zb.data();
    const bool have_base = last_ok_ && zb == last_z_;
    if (stopped() || (!have_base && limit_reached()) || (jac && limit_reached())) return false;
    std::vector<TireData> cands;
    std::vector<double> steps;
    if (!have_base) cands.push_back(candidate(z));
    if (jac) {
      for (int j = 0; j < n(); ++j) {
        const FitParameter& p = params_[j];
        double h = p.log_scale ? plan_.finite_difference_step : plan_.finite_difference_step * (p.upper - p.lower);
        if (z[j] + h > hi_[j]) h = -h;  // stay inside the bounds
        std::vector<double> zp = zb;
        zp[j] += h;
        cands.push_back(candidate(zp.data()));
        steps.push_back(h);
      }
    }
    std::vector<Evaluation> ev = ev_.run(cands);
    evaluations_ += static_cast<int>(cands.size());
    std::size_t k = 0;
    if (!have_base) {
      last_ok_ = ev[0].ok;
      last_z_ = zb;
      last_ = std::move(ev[0]);
      k = 1;
      if (last_ok_) {
        last_r_.resize(m());
        residuals(last_, last_r_.data(), nullptr);
        const double c = 0.5 * last_r_.squaredNorm();
        if (c < best_cost_) {
          best_cost_ = c;
          best_z_ = zb;
          best_prepared_ = last_.prepared;
        }
      }
    }
    if (!last_ok_) return false;
    std::copy(last_r_.data(), last_r_.data() + m(), r);
    if (jac) {
      // a column whose candidate was rejected (its preprocessing or a test did not converge) is
      // taken once more from the other side of z; only if that fails too is the point lost
      std::vector<int> retry;
      std::vector<TireData> again;
      for (int j = 0; j < n(); ++j) {
        if (ev[k + static_cast<std::size_t>(j)].ok) continue;
        const double h = -steps[j];
        if (z[j] + h < lo_[j] || z[j] + h > hi_[j]) return false;
        std::vector<double> zp = zb;
        zp[j] += h;
        again.push_back(candidate(zp.data()));
        retry.push_back(j);
        steps[j] = h;
      }
      if (!again.empty()) {
        std::vector<Evaluation> ev2 = ev_.run(again);
        evaluations_ += static_cast<int>(again.size());
        for (std::size_t q = 0; q < retry.size(); ++q) {
          if (!ev2[q].ok) return false;
          ev[k + static_cast<std::size_t>(retry[q])] = std::move(ev2[q]);
        }
      }
      Eigen::VectorXd rp(m());
      for (int j = 0; j < n(); ++j, ++k) {
        residuals(ev[k], rp.data(), nullptr);
        for (int i = 0; i < m(); ++i) jac[static_cast<std::size_t>(i) * n() + j] = (rp[i] - last_r_[i]) / steps[j];
      }
    }
    return true;
  }

  void residuals(const Evaluation& e, double* r, std::vector<BlockFit>* fits) const {
    int off = 0;
    if (fits) fits->resize(layout_.blocks.size());
    for (std::size_t b = 0; b < layout_.blocks.size(); ++b) {
      const Block& bl = layout_.blocks[b];
      block_residuals(bl, e.runs[bl.test], plan_.nuisance, r + off, fits ? &(*fits)[b] : nullptr);
      off += static_cast<int>(bl.t.size());
    }
  }

  // The cost 1/2 |r|^2 at z; +inf when the point is rejected.
  double cost(const double* z) {
    Eigen::VectorXd r(m());
    if (!evaluate(z, r.data(), nullptr)) return kInf;
    return 0.5 * r.squaredNorm();
  }

  double best_cost() const { return best_cost_; }
  const std::vector<double>& best_z() const { return best_z_; }
  const std::shared_ptr<const Prepared>& best_prepared() const { return best_prepared_; }
  const Evaluation& last() const { return last_; }
  const Eigen::VectorXd& last_residuals() const { return last_r_; }
  const std::vector<FitParameter>& params() const { return params_; }
  void reset_best() { best_cost_ = kInf; best_z_.clear(); }

 private:
  Evaluator& ev_;
  const Layout& layout_;
  const FitPlan& plan_;
  std::vector<FitParameter> params_;
  TireData current_;
  int limit_;
  std::vector<std::vector<double>> tables_;
  std::vector<double> lo_, hi_;
  int evaluations_ = 0;
  bool last_ok_ = false;
  std::vector<double> last_z_;
  Evaluation last_;
  Eigen::VectorXd last_r_;
  double best_cost_ = kInf;
  std::vector<double> best_z_;
  std::shared_ptr<const Prepared> best_prepared_;
};

class CeresCost final : public ceres::CostFunction {
 public:
  explicit CeresCost(StageProblem& p) : p_(p) {
    set_num_residuals(p.m());
    mutable_parameter_block_sizes()->push_back(p.n());
  }
  bool Evaluate(double const* const* x, double* r, double** jac) const override {
    return p_.evaluate(x[0], r, jac ? jac[0] : nullptr);
  }

 private:
  StageProblem& p_;
};

class StopCallback final : public ceres::IterationCallback {
 public:
  explicit StopCallback(const StageProblem& p) : p_(p) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return p_.stopped() || p_.limit_reached() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const StageProblem& p_;
};

std::string run_ceres(StageProblem& p, std::vector<double>& z, bool dogleg) {
  ceres::Problem::Options po;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  problem.AddResidualBlock(new CeresCost(p), nullptr, z.data());
  ceres::Solver::Options so;
  so.trust_region_strategy_type = dogleg ? ceres::DOGLEG : ceres::LEVENBERG_MARQUARDT;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = 200;
  // the objective carries the preprocessing's small jumps (static values kept or re-solved):
  // stop at relative changes well below the fit's accuracy (0.5 %) but above that noise:
  // a relative cost change of 1e-3, a step of 1e-4 of |ln value| (0.04 % of a frequency)
  so.function_tolerance = 1e-3;
  so.parameter_tolerance = 1e-4;
  so.gradient_tolerance = 1e-12;
  so.initial_trust_region_radius = 1.0;  // a first step of order one in the (log) solver scale
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  so.num_threads = 1;
  StopCallback cb(p);
  so.callbacks.push_back(&cb);
  ceres::Solver::Summary s;
  ceres::Solve(so, &problem, &s);
  std::string words = ceres::TerminationTypeToString(s.termination_type);
  if (p.stopped()) words = "stopped by the user (best so far kept)";
  else if (p.limit_reached() && s.termination_type == ceres::USER_FAILURE) words = "evaluation limit reached";
  else words += ": " + s.message;
  return words;
}

std::string run_nlopt(StageProblem& p, std::vector<double>& z, FitOptimizer o, int max_evaluations) {
  nlopt::algorithm a = nlopt::LN_BOBYQA;
  switch (o) {
    case FitOptimizer::kNloptSbplx: a = nlopt::LN_SBPLX; break;
    case FitOptimizer::kNloptCrs2: a = nlopt::GN_CRS2_LM; break;
    case FitOptimizer::kNloptDirectL: a = nlopt::GN_DIRECT_L; break;
    case FitOptimizer::kNloptMlsl: a = nlopt::G_MLSL_LDS; break;
    default: break;
  }
  nlopt::opt opt(a, static_cast<unsigned>(p.n()));
  opt.set_lower_bounds(p.lower());
  opt.set_upper_bounds(p.upper());
  opt.set_maxeval(max_evaluations);
  opt.set_xtol_rel(1e-5);
  opt.set_ftol_rel(1e-7);
  nlopt::opt local(nlopt::LN_BOBYQA, static_cast<unsigned>(p.n()));
  if (o == FitOptimizer::kNloptMlsl) {
    local.set_xtol_rel(1e-4);
    local.set_ftol_rel(1e-6);
    opt.set_local_optimizer(local);
  }
  struct Ctx {
    StageProblem* p;
    double worst;
    nlopt::opt* opt;
  } ctx{&p, 0.0, &opt};
  opt.set_min_objective(
      [](unsigned n, const double* x, double*, void* data) -> double {
        Ctx& c = *static_cast<Ctx*>(data);
        (void)n;
        if (c.p->stopped() || c.p->limit_reached()) {
          c.opt->force_stop();
          return c.worst > 0 ? c.worst : 1e30;
        }
        const double f = c.p->cost(x);
        if (std::isfinite(f)) {
          c.worst = std::max(c.worst, f);
          return f;
        }
        return c.worst > 0 ? 10.0 * c.worst : 1e30;  // a rejected candidate: worse than any seen
      },
      &ctx);
  double f = 0.0;
  std::string words;
  try {
    const nlopt::result r = opt.optimize(z, f);
    switch (r) {
      case nlopt::FTOL_REACHED: words = "converged: relative cost change below 1e-7"; break;
      case nlopt::XTOL_REACHED: words = "converged: relative parameter change below 1e-5"; break;
      case nlopt::MAXEVAL_REACHED: words = "evaluation limit reached"; break;
      case nlopt::STOPVAL_REACHED: words = "cost target reached"; break;
      case nlopt::MAXTIME_REACHED: words = "time limit reached"; break;
      // BOBYQA and the global methods report plain success when their own criterion (the
      // final trust-region radius, the search's end) is met
      case nlopt::SUCCESS: words = "converged (NLopt's own stopping criterion)"; break;
      default: words = "NLopt result " + std::to_string(static_cast<int>(r)); break;
    }
  } catch (const nlopt::forced_stop&) {
    words = p.stopped() ? "stopped by the user (best so far kept)" : "evaluation limit reached";
  } catch (const nlopt::roundoff_limited&) {
    words = "stopped by round-off (NLopt)";
  } catch (const std::exception& e) {
    words = std::string("NLopt failed: ") + e.what();
  }
  if (p.stopped()) words = "stopped by the user (best so far kept)";
  return words;
}

// ---- helpers for the report -----------------------------------------------------------------

std::string fmt(double x, int sig = 5) { return format_display(x, sig); }

}  // namespace

std::vector<std::string> multi_start_flags(const FitStageSummary& ss, const FitStage& stage) {
  std::vector<std::string> flags;
  if (ss.start_costs.size() < 2) return flags;
  const double best = *std::min_element(ss.start_costs.begin(), ss.start_costs.end());
  const auto near_best = [&](double c) { return std::isfinite(c) && c <= 1.05 * best + 1e-12; };
  int worse = 0, failed = 0;
  for (double c : ss.start_costs) {
    if (!std::isfinite(c)) ++failed;
    else worse += !near_best(c);
  }
  if (failed > 0)
    flags.push_back("multi-start: in stage '" + ss.name + "' " + std::to_string(failed) + " of " +
                    std::to_string(ss.start_costs.size()) + " starts found no evaluable point");
  if (worse > 0)
    flags.push_back("local minima: in stage '" + ss.name + "' " + std::to_string(worse) + " of " +
                    std::to_string(ss.start_costs.size()) + " starts ended at a cost more than 5 % above the best (" +
                    fmt(best) + ")");
  // Starts that end at about the same cost but apart in an item: a flat or rough valley, the
  // result depends on where the optimizer started (1 % apart: far beyond the few 1e-4 a
  // converged point moves with the noise of the simulation and the preprocessing)
  for (std::size_t j = 0; j < stage.parameters.size(); ++j) {
    double lo = kInf, hi = -kInf;
    for (std::size_t k = 0; k < ss.start_costs.size() && k < ss.start_solutions.size(); ++k) {
      if (!near_best(ss.start_costs[k]) || j >= ss.start_solutions[k].size()) continue;
      lo = std::min(lo, ss.start_solutions[k][j]);
      hi = std::max(hi, ss.start_solutions[k][j]);
    }
    const double spread = hi > lo ? (hi - lo) / std::max(std::abs(hi), std::abs(lo)) : 0.0;
    if (spread > 0.01)
      flags.push_back("local minima: in stage '" + ss.name + "' starts within 5 % of the best cost ended " +
                      fmt(100.0 * spread, 3) + " % apart in " + stage.parameters[j].key +
                      " (a flat or rough valley: the result depends on the start)");
  }
  return flags;
}

FitSummary run_fit(const TireDataFile& base, const FitPlan& plan, const std::vector<CleatMeasurement>& meas,
                   const FitOptions& options) {
  const auto t_start = Clock::now();
  FitSummary S;
  if (meas.empty()) throw InputError("ftire-fit: no measurements");
  if (plan.stages.empty()) throw InputError(plan.path + ": no stages");
  // the basic data at the plan's discretization
  TireData current = base.basic;
  if (plan.belt_segments) current.discretization.belt_segments = *plan.belt_segments;
  if (plan.contact_lines) current.discretization.contact_lines = *plan.contact_lines;
  if (plan.contact_spacing) current.discretization.contact_spacing = *plan.contact_spacing;
  std::shared_ptr<const Prepared> warm;
  if (base.preprocessed) {
    auto p = std::make_shared<Prepared>();
    p->values = base.preprocessed->internal;
    warm = p;
  }
  Evaluator ev(plan, meas, options, S, warm);
  const auto progress = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };

  // every free item once, in plan order (later stages override the bounds of earlier ones)
  std::vector<FitParameter> all;
  std::vector<std::string> stage_of;
  for (const FitStage& st : plan.stages)
    for (const FitParameter& p : st.parameters) {
      bool seen = false;
      for (std::size_t k = 0; k < all.size(); ++k)
        if (all[k].key == p.key) all[k] = p, stage_of[k] = st.name, seen = true;
      if (!seen) all.push_back(p), stage_of.push_back(st.name);
    }
  // the initial value of an item is its start in the first stage that frees it
  std::vector<double> initial_values;
  for (const FitParameter& p : all) {
    double v = p.initial;
    bool first = true;
    for (const FitStage& st : plan.stages)
      for (const FitParameter& q : st.parameters)
        if (q.key == p.key && first) v = q.initial, first = false;
    initial_values.push_back(v);
  }
  // (tables are fitted as factors on the file's tables, which `current` keeps)
  const Layout report_layout = make_layout(plan, meas, nullptr);
  // every stage's comparison, made (and so checked) before anything is simulated
  std::vector<Layout> stage_layouts;
  for (const FitStage& st : plan.stages) stage_layouts.push_back(make_layout(plan, meas, &st));

  // the initial evaluation (plan channels): cost and RMS before the fit
  std::vector<std::vector<BlockFit>> initial_fits(1);
  {
    StageProblem p0(ev, report_layout, plan, all, current, 1);
    std::vector<double> z;
    for (std::size_t k = 0; k < all.size(); ++k) z.push_back(StageProblem::to_z(all[k], initial_values[k]));
    progress("initial evaluation: preprocessing and " + std::to_string(meas.size()) + " tests");
    const double c = p0.cost(z.data());
    if (!std::isfinite(c)) {
      S.message = "the start point cannot be evaluated: " + (S.rejections.empty() ? "stopped" : S.rejections.front());
      S.wall_time_s = seconds_since(t_start);
      S.fitted = base.basic;
      return S;
    }
    S.cost_initial = c;
    p0.residuals(p0.last(), Eigen::VectorXd(p0.m()).data(), &initial_fits[0]);
    // the first stage starts from the start point's preprocessing at the plan's discretization
    ev.set_warm(p0.best_prepared());
    progress("initial cost " + fmt(c));
  }

  // the stages in sequence; each starts where the previous ended
  std::vector<double> values = initial_values;  // of `all`
  const auto index_of = [&](const std::string& key) {
    for (std::size_t k = 0; k < all.size(); ++k)
      if (all[k].key == key) return static_cast<int>(k);
    return -1;
  };
  // `src` with the free items (but those in `except`) at `vals`; tables as factors on src's
  const auto data_with = [&](const TireData& src, const std::vector<double>& vals,
                             const std::vector<std::string>& except) {
    TireData d = src;
    TireData copy = src;
    const auto items = fit_detail::basic_data_items(copy);
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (std::find(except.begin(), except.end(), all[k].key) != except.end()) continue;
      const fit_detail::BasicDataItem* it = fit_detail::find_item(items, all[k].key);
      fit_detail::set_parameter(d, all[k], vals[k], it && it->table ? it->table : nullptr);
    }
    return d;
  };
  bool stopped = false;
  for (std::size_t si = 0; si < plan.stages.size() && !stopped; ++si) {
    const FitStage& st = plan.stages[si];
    FitStageSummary ss;
    ss.name = st.name;
    ss.optimizer = st.optimizer;
    std::vector<std::string> keys;
    for (const FitParameter& p : st.parameters) keys.push_back(p.key);
    // the stage's tables are applied by the stage problem on the file's tables: leave them out
    const TireData stage_base = data_with(current, values, keys);
    const Layout& layout = stage_layouts[si];
    StageProblem prob(ev, layout, plan, st.parameters, stage_base, st.max_evaluations);
    std::vector<double> z_now;
    for (const FitParameter& p : st.parameters) z_now.push_back(StageProblem::to_z(p, values[index_of(p.key)]));
    double best = kInf;
    std::vector<double> best_z = z_now;
    std::shared_ptr<const Prepared> best_prep;
    std::mt19937_64 rng(plan.seed + 7919 * si);
    std::string words;
    ss.cost_initial = prob.cost(z_now.data());
    for (int s = 0; s < st.multi_start && !ev.stopped() && !prob.limit_reached(); ++s) {
      std::vector<double> z = z_now;
      // a random start must be evaluable (preprocessing meets its targets there): up to five draws
      for (int draw = 0; s > 0 && draw < 5; ++draw) {
        for (int j = 0; j < prob.n(); ++j)
          z[j] = std::uniform_real_distribution<double>(prob.lower()[j], prob.upper()[j])(rng);
        if (std::isfinite(prob.cost(z.data())) || ev.stopped() || prob.limit_reached()) break;
      }
      // A random start is far from the stage's start: its candidates are preprocessed warm from
      // its own preprocessing (fixed for this start's run), not re-solved from the far point.
      if (s > 0 && prob.last().prepared) ev.set_warm(prob.last().prepared);
      prob.reset_best();
      progress("stage '" + st.name + "' (" + to_string(st.optimizer) + "), start " + std::to_string(s + 1) + " of " +
               std::to_string(st.multi_start));
      const bool ceres_opt = st.optimizer == FitOptimizer::kCeresLevenbergMarquardt ||
                             st.optimizer == FitOptimizer::kCeresDogleg;
      const std::string w = ceres_opt ? run_ceres(prob, z, st.optimizer == FitOptimizer::kCeresDogleg)
                                      : run_nlopt(prob, z, st.optimizer, st.max_evaluations - prob.evaluations());
      if (s == 0 || prob.best_cost() < best) words = w;
      const std::vector<double>& zb = prob.best_z().empty() ? z : prob.best_z();
      ss.start_costs.push_back(prob.best_cost());
      std::vector<double> sol;
      for (int j = 0; j < prob.n(); ++j) sol.push_back(prob.value(j, zb[j]));
      ss.start_solutions.push_back(sol);
      if (prob.best_cost() < best) {
        best = prob.best_cost();
        best_z = zb;
        best_prep = prob.best_prepared();
      }
      progress("  start " + std::to_string(s + 1) + ": cost " + fmt(prob.best_cost()) + " (" + w + ")");
    }
    // the next stage's preprocessing starts from this stage's best point (within a stage the
    // warm start stays fixed, so that the objective is a function of the parameters alone)
    ev.set_warm(best_prep);
    if (ss.start_costs.empty()) words = ev.stopped() ? "stopped by the user (best so far kept)" : "evaluation limit reached";
    if (std::isfinite(best) && best <= ss.cost_initial) {
      for (int j = 0; j < prob.n(); ++j) values[index_of(st.parameters[j].key)] = prob.value(j, best_z[j]);
      ss.cost_final = best;
    } else {
      ss.cost_final = ss.cost_initial;
    }
    ss.termination = words;
    ss.evaluations = prob.evaluations();
    S.stages.push_back(ss);
    stopped = ev.stopped();
  }

  // the final point: residuals, Jacobian over every free item, covariance (plan channels)
  {
    // every item is set by the problem itself, so its base is `current` (the file's tables)
    StageProblem pf(ev, report_layout, plan, all, current, std::numeric_limits<int>::max());
    std::vector<double> z;
    for (std::size_t k = 0; k < all.size(); ++k) z.push_back(StageProblem::to_z(all[k], values[k]));
    const int n = pf.n(), m = pf.m();
    Eigen::VectorXd r(m);
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> J(m, n);
    // a stopped fit still gets its residuals (one evaluation), but no Jacobian
    const bool was_stopped = ev.stopped();
    ev.ignore_stop();
    progress(was_stopped ? std::string("final evaluation")
                         : "final evaluation and Jacobian (" + std::to_string(n + 1) + " evaluations)");
    bool have_j = false;
    if (!was_stopped) have_j = pf.evaluate(z.data(), r.data(), J.data());
    if (!have_j && pf.evaluate(z.data(), r.data(), nullptr)) r = pf.last_residuals();
    ev.restore_stop(was_stopped);
    const bool have_r = pf.last_residuals().size() == m;
    S.cost_final = have_r ? 0.5 * r.squaredNorm() : S.cost_initial;
    std::vector<BlockFit> fits;
    if (have_r) pf.residuals(pf.last(), Eigen::VectorXd(m).data(), &fits);
    // per test, per channel
    for (std::size_t i = 0; i < meas.size(); ++i) {
      FitTestResult tr;
      tr.file = meas[i].path;
      for (std::size_t b = 0; b < report_layout.blocks.size(); ++b) {
        const Block& bl = report_layout.blocks[b];
        if (bl.test != static_cast<int>(i)) continue;
        FitChannelResult c;
        c.quantity = bl.quantity;
        c.axes = bl.axes;
        c.source = bl.source;
        c.samples = static_cast<int>(bl.t.size());
        c.rms_initial = initial_fits[0][b].rms;
        if (have_r) {
          c.rms = fits[b].rms;
          c.normalized = fits[b].rms / bl.sigma;
          c.offset = fits[b].offset;
          c.drift = fits[b].drift;
          c.time_s = bl.t;
          c.measured = bl.m;
          c.simulated = fits[b].simulated;
        }
        tr.channels.push_back(std::move(c));
      }
      S.tests.push_back(std::move(tr));
    }
    // covariance in solver scale: s^2 (J^T J)^-1, s^2 = |r|^2 / (m - n)
    Eigen::MatrixXd cov = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
    bool singular = false;
    if (have_j) {
      const Eigen::MatrixXd JtJ = J.transpose() * J;
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(JtJ);
      const double lmax = es.eigenvalues().cwiseAbs().maxCoeff();
      Eigen::VectorXd inv = Eigen::VectorXd::Zero(n);
      for (int k = 0; k < n; ++k) {
        const double l = es.eigenvalues()[k];
        if (l > 1e-12 * lmax && l > 0.0) inv[k] = 1.0 / l;
        else singular = true;
      }
      const double s2 = r.squaredNorm() / std::max(1, m - n);
      cov = s2 * es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
      if (singular)
        S.flags.push_back("non-identifiable: J^T J is singular (some combination of the free items does not "
                          "change the simulated channels)");
    }
    S.correlation = Eigen::MatrixXd::Constant(n, n, std::numeric_limits<double>::quiet_NaN());
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        if (cov(a, a) > 0 && cov(b, b) > 0) S.correlation(a, b) = cov(a, b) / std::sqrt(cov(a, a) * cov(b, b));
    for (int k = 0; k < n; ++k) {
      FitParameterResult pr;
      pr.key = all[k].key;
      pr.scale = all[k].scale;
      pr.unit = all[k].scale ? "-" : si_unit(all[k].dimension);
      pr.initial = initial_values[k];
      pr.fitted = values[k];
      pr.stage = stage_of[k];
      const double sz = std::sqrt(std::max(0.0, cov(k, k)));
      pr.std_dev = std::isnan(cov(k, k)) ? std::numeric_limits<double>::quiet_NaN()
                                         : (all[k].log_scale ? values[k] * sz : sz);
      const double zk = z[k], lo = pf.lower()[k], hi = pf.upper()[k];
      const double tol = all[k].log_scale ? 1e-4 : 1e-4 * (hi - lo);
      pr.at_bound = zk - lo < tol || hi - zk < tol;
      if (pr.at_bound)
        S.flags.push_back("at bound: " + pr.key + " = " + fmt(pr.fitted) + " " + pr.unit + " at its " +
                          (zk - lo < tol ? "lower" : "upper") + " bound");
      if (std::isfinite(pr.std_dev) && pr.std_dev > 0.5 * std::abs(pr.fitted))
        S.flags.push_back("non-identifiable: " + pr.key + " (std " + fmt(100.0 * pr.std_dev / std::abs(pr.fitted), 3) +
                          " % of the value)");
      S.parameters.push_back(pr);
    }
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b)
        if (std::abs(S.correlation(a, b)) > 0.95)
          S.flags.push_back("non-identifiable: " + all[a].key + " and " + all[b].key + " are correlated (r = " +
                            fmt(S.correlation(a, b), 3) + ")");
  }
  // multi-start spread
  for (std::size_t si = 0; si < S.stages.size() && si < plan.stages.size(); ++si)
    for (std::string& f : multi_start_flags(S.stages[si], plan.stages[si])) S.flags.push_back(std::move(f));
  if (S.rejected > 0)
    S.flags.push_back("rejected candidates: " + std::to_string(S.rejected) + " (first: " + S.rejections.front() + ")");
  S.complete = !stopped && !ev.stopped();
  for (const FitStageSummary& ss : S.stages)
    if (ss.termination == "evaluation limit reached") S.complete = false;
  if (stopped || ev.stopped()) S.flags.push_back("incomplete: stopped by the user; the best result so far is reported");
  else if (!S.complete) S.flags.push_back("incomplete: an evaluation limit was reached before convergence");
  S.ok = std::isfinite(S.cost_final);
  S.fitted = data_with(base.basic, values, {});
  S.wall_time_s = seconds_since(t_start);
  return S;
}

std::string FitSummary::Report() const {
  std::ostringstream os;
  os << "FTire/fit " << (complete ? "complete" : "INCOMPLETE") << ": cost " << fmt(cost_initial) << " -> "
     << fmt(cost_final) << " in " << evaluations << " evaluations, " << fmt(wall_time_s, 4) << " s wall ("
     << fmt(evaluations ? wall_time_s / evaluations : 0.0, 3) << " s per evaluation; thread time "
     << fmt(preprocess_time_s, 4) << " s preprocessing, " << fmt(simulation_time_s, 4) << " s simulation; "
     << cache_hits << " preprocessing cache hits, " << rejected << " rejected"
     << (floor_accepted > 0 ? ", " + std::to_string(floor_accepted) + " accepted at the preprocessing floor" : std::string())
     << ")\n";
  if (!message.empty()) os << "  " << message << "\n";
  os << "\nStages\n";
  for (const FitStageSummary& s : stages) {
    os << "  " << s.name << " (" << to_string(s.optimizer) << "): " << s.termination << "; cost " << fmt(s.cost_initial)
       << " -> " << fmt(s.cost_final) << ", " << s.evaluations << " evaluations";
    if (s.start_costs.size() > 1) {
      os << "; starts:";
      for (double c : s.start_costs) os << " " << fmt(c);
    }
    os << "\n";
  }
  os << "\nParameters (std from the covariance s^2 (J^T J)^-1 at the end)\n";
  for (const FitParameterResult& p : parameters)
    os << "  " << std::left << std::setw(52) << p.key << std::right << " " << std::setw(12) << fmt(p.initial, 6)
       << " -> " << std::setw(12) << fmt(p.fitted, 6) << " +- " << std::setw(10) << fmt(p.std_dev, 3) << " "
       << (p.scale ? "(factor)" : p.unit) << (p.at_bound ? "  AT BOUND" : "") << "\n";
  if (correlation.rows() > 1) {
    os << "\nCorrelation\n";
    for (int a = 0; a < correlation.rows(); ++a) {
      os << "  ";
      for (int b = 0; b < correlation.cols(); ++b) os << std::setw(7) << std::fixed << std::setprecision(3) << correlation(a, b);
      os << "   " << parameters[a].key << "\n";
    }
    os.unsetf(std::ios::fixed);
  }
  os << "\nTests (RMS over the window after offset and drift; normalized by the measured std)\n";
  for (const FitTestResult& t : tests) {
    os << "  " << t.file << "\n";
    for (const FitChannelResult& c : t.channels)
      os << "    " << std::left << std::setw(4) << c.source << std::right << " rms " << std::setw(9) << fmt(c.rms_initial, 4)
         << " -> " << std::setw(9) << fmt(c.rms, 4) << (static_cast<int>(c.quantity) < 3 ? " N" : " N m")
         << "  normalized " << fmt(c.normalized, 3) << "  offset " << fmt(c.offset, 4) << ", drift " << fmt(c.drift, 4)
         << "/s  (" << c.samples << " samples)\n";
  }
  os << "\nFlags\n";
  if (flags.empty()) os << "  none\n";
  for (const std::string& f : flags) os << "  " << f << "\n";
  return os.str();
}

Json FitSummary::ToJson() const {
  Json j = Json::object();
  j.set("complete", complete);
  j.set("cost_initial", cost_initial);
  j.set("cost_final", cost_final);
  j.set("evaluations", evaluations);
  j.set("rejected", rejected);
  j.set("floor_accepted", floor_accepted);
  j.set("cache_hits", cache_hits);
  j.set("wall_time_s", wall_time_s);
  j.set("time_per_evaluation_s", evaluations ? wall_time_s / evaluations : 0.0);
  j.set("preprocess_time_s", preprocess_time_s);
  j.set("simulation_time_s", simulation_time_s);
  Json& ps = j.set("parameters", Json::array());
  for (const FitParameterResult& p : parameters) {
    Json o = Json::object();
    o.set("key", p.key);
    o.set("unit", p.unit);
    o.set("factor", p.scale);
    o.set("initial", p.initial);
    o.set("fitted", p.fitted);
    o.set("std", p.std_dev);
    o.set("at_bound", p.at_bound);
    o.set("stage", p.stage);
    ps.push(std::move(o));
  }
  Json& corr = j.set("correlation", Json::array());
  for (int a = 0; a < correlation.rows(); ++a) {
    std::vector<double> row(correlation.cols());
    for (int b = 0; b < correlation.cols(); ++b) row[b] = correlation(a, b);
    corr.push(Json(row));
  }
  Json& st = j.set("stages", Json::array());
  for (const FitStageSummary& s : stages) {
    Json o = Json::object();
    o.set("name", s.name);
    o.set("optimizer", to_string(s.optimizer));
    o.set("termination", s.termination);
    o.set("cost_initial", s.cost_initial);
    o.set("cost_final", s.cost_final);
    o.set("evaluations", s.evaluations);
    o.set("start_costs", Json(s.start_costs));
    st.push(std::move(o));
  }
  Json& ts = j.set("tests", Json::array());
  for (const FitTestResult& t : tests) {
    Json o = Json::object();
    o.set("file", t.file);
    Json rms = Json::object(), norm = Json::object(), init = Json::object(), off = Json::object(), dr = Json::object();
    for (const FitChannelResult& c : t.channels) {
      rms.set(to_string(c.quantity), c.rms);
      norm.set(to_string(c.quantity), c.normalized);
      init.set(to_string(c.quantity), c.rms_initial);
      off.set(to_string(c.quantity), c.offset);
      dr.set(to_string(c.quantity), c.drift);
    }
    o.set("rms", std::move(rms));
    o.set("normalized_rms", std::move(norm));
    o.set("rms_initial", std::move(init));
    o.set("offset", std::move(off));
    o.set("drift_per_s", std::move(dr));
    ts.push(std::move(o));
  }
  Json& fl = j.set("flags", Json::array());
  for (const std::string& f : flags) fl.push(f);
  return j;
}

}  // namespace ftire
