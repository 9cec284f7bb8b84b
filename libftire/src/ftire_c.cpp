// The FTire C API (ftire/ftire_c.h; docs/c-api.md): a boundary over FTireSimulation that
// turns the caller's rim states into a trajectory, keeps one instance's road, pressure and
// state together, and turns every C++ failure into a status code and a message.
#include "ftire/ftire_c.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <numbers>
#include <sstream>
#include <string>

#include "ftire/error.h"
#include "ftire/ftire_model.h"
#include "ftire/road.h"
#include "ftire/tire_data.h"

namespace {

using ftire::RimKinematics;
using ftire::RimPose;

// Lets memcmp compare two outputs (the header promises no padding).
static_assert(sizeof(ftire_outputs) == 15 * sizeof(double) + 4 * sizeof(int),
              "ftire_outputs must have no padding bytes");

// A rotation the caller passed: orthonormal to this much (max |Q^T Q - I|_ij), det > 0. Loose
// enough for a vehicle model's integrated attitude or single-precision data, tight enough to
// reject a scaled or sheared matrix; the matrix is used as given.
constexpr double kRotationTolerance = 1e-6;

// Why a rim state cannot be used; empty when it can.
std::string check_rim_state(const ftire_rim_state& r) {
  const auto finite = [](const double* v, int n) {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  };
  if (!std::isfinite(r.time)) return "rim state: time is not finite";
  if (!finite(r.position, 3)) return "rim state: position is not finite";
  if (!finite(r.rotation, 9)) return "rim state: rotation is not finite";
  if (!finite(r.velocity, 3)) return "rim state: velocity is not finite";
  if (!finite(r.angular_velocity, 3)) return "rim state: angular_velocity is not finite";
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> q(r.rotation);
  const double off = (q.transpose() * q - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(off <= kRotationTolerance) || !(q.determinant() > 0.0)) {
    std::ostringstream m;
    m << "rim state: rotation is not a rotation matrix (max |Q^T Q - I| = " << off
      << ", det Q = " << q.determinant() << "; expected <= " << kRotationTolerance << " and > 0)";
    return m.str();
  }
  // the C-axis needs a spin axis off the vertical (x_C = y_C x e_z)
  if (!(std::abs(q(2, 1)) < 1.0 - 1e-9))
    return "rim state: rotation puts the spin axis vertical, where the C-axis is undefined";
  return {};
}

RimPose pose_of(const ftire_rim_state& r) {
  RimPose p;
  p.position = Eigen::Vector3d(r.position[0], r.position[1], r.position[2]);
  p.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.rotation);
  p.velocity = Eigen::Vector3d(r.velocity[0], r.velocity[1], r.velocity[2]);
  p.angular_velocity =
      Eigen::Vector3d(r.angular_velocity[0], r.angular_velocity[1], r.angular_velocity[2]);
  return p;
}

// The rim motion over one caller step [t0, t1], s = (t - t0) / h, h = t1 - t0:
//   position  c(s) = c0 + h01 (c1 - c0) + h (h10 v0 + h11 v1)   (cubic Hermite; h00 + h01 = 1)
//             h01 = 3 s^2 - 2 s^3, h10 = s^3 - 2 s^2 + s, h11 = s^3 - s^2,
//             velocity and acceleration its first and second time derivatives;
//   rotation  Q(s) = exp(s [phi]x) Q0 with exp([phi]x) = Q1 Q0^T (the geodesic, world frame),
//             phi on the branch |phi| = theta + 2 pi k closest to (w0 + w1) h / 2, so a step
//             over more than half a turn still turns the way the rim spins;
//   angular velocity w(s) = w0 + s (w1 - w0), angular acceleration (w1 - w0) / h.
// For constant velocity and constant spin about a fixed axis every piece is exact. Before the
// first step (t1 = t0) it is the start state at rest in acceleration. The end points return
// the caller's pose exactly.
class RimSegment {
 public:
  void hold(const RimPose& p, double t) {
    start_ = end_ = p;
    t0_ = t1_ = t;
  }
  void set(const RimPose& start, double t0, const RimPose& end, double t1) {
    start_ = start;
    end_ = end;
    t0_ = t0;
    t1_ = t1;
    const double h = t1 - t0;
    const Eigen::AngleAxisd rel(Eigen::Matrix3d(end.rotation * start.rotation.transpose()));
    double theta = rel.angle();  // [0, pi]
    Eigen::Vector3d axis = rel.axis();
    const Eigen::Vector3d predicted = 0.5 * (start.angular_velocity + end.angular_velocity) * h;
    // no relative rotation: the axis is arbitrary, take the spin's (whole turns)
    if (theta < 1e-12 && predicted.norm() > std::numbers::pi) axis = predicted.normalized();
    const double turns = std::round((axis.dot(predicted) - theta) / (2.0 * std::numbers::pi));
    angle_ = theta + 2.0 * std::numbers::pi * turns;
    axis_ = axis;
  }

  RimKinematics at(double t) const {
    RimKinematics k;
    if (!(t1_ > t0_)) {
      k.pose = start_;
      return k;
    }
    const double h = t1_ - t0_;
    const double s = (t - t0_) / h, s2 = s * s, s3 = s2 * s;
    const double h01 = 3 * s2 - 2 * s3, h10 = s3 - 2 * s2 + s, h11 = s3 - s2;
    const double d01 = 6 * s - 6 * s2, d10 = 3 * s2 - 4 * s + 1, d11 = 3 * s2 - 2 * s;
    const double a01 = 6 - 12 * s, a10 = 6 * s - 4, a11 = 6 * s - 2;
    const Eigen::Vector3d delta = end_.position - start_.position;
    const Eigen::Vector3d &v0 = start_.velocity, &v1 = end_.velocity;
    const Eigen::Vector3d &w0 = start_.angular_velocity, &w1 = end_.angular_velocity;
    k.acceleration = (a01 / h * delta + a10 * v0 + a11 * v1) / h;
    k.angular_acceleration = (w1 - w0) / h;
    if (s <= 0.0) {
      k.pose = start_;
    } else if (s >= 1.0) {
      k.pose = end_;
    } else {
      k.pose.position = start_.position + h01 * delta + h * (h10 * v0 + h11 * v1);
      k.pose.velocity = d01 / h * delta + d10 * v0 + d11 * v1;
      k.pose.rotation = Eigen::AngleAxisd(s * angle_, axis_).toRotationMatrix() * start_.rotation;
      k.pose.angular_velocity = w0 + s * (w1 - w0);
    }
    return k;
  }

 private:
  RimPose start_, end_;
  double t0_ = 0.0, t1_ = 0.0;
  double angle_ = 0.0;  // [rad] signed turn about axis_ from start to end
  Eigen::Vector3d axis_ = Eigen::Vector3d::UnitX();
};

// The caller's road. A failing callback must not throw through the contact processor (whose
// elements may be evaluated on several threads), so the first failure is recorded,
// thread-safely, and every later query returns the default surface; the C boundary reports it
// after the call and discards the result.
class CallbackRoad final : public ftire::Road {
 public:
  CallbackRoad(ftire_road_callback sample, ftire_road_bound_callback bound, void* user)
      : sample_(sample), bound_(bound), user_(user) {}

  ftire::RoadSample sample(double x, double y, double t) const override {
    ftire::RoadSample r;
    if (failed_.load(std::memory_order_relaxed)) return r;
    double height = 0.0, normal[3] = {0.0, 0.0, 1.0}, friction = 1.0, vs[3] = {0.0, 0.0, 0.0};
    const int rc = sample_(user_, x, y, t, &height, normal, &friction, vs);
    const Eigen::Vector3d n(normal[0], normal[1], normal[2]);
    const Eigen::Vector3d v(vs[0], vs[1], vs[2]);
    const char* what = nullptr;
    if (rc != 0) what = "returned an error";
    else if (!std::isfinite(height)) what = "gave a non-finite height";
    else if (!n.allFinite() || !(n.z() > 0.0)) what = "gave a normal that is not finite with n_z > 0";
    else if (!std::isfinite(friction) || !(friction >= 0.0)) what = "gave a friction scale that is not finite and >= 0";
    else if (!v.allFinite()) what = "gave a non-finite surface velocity";
    if (what) {
      record("road callback " + std::string(what), rc, x, y, t);
      return r;
    }
    r.height_m = height;
    r.normal = n / n.norm();
    r.friction_scale = friction;
    r.surface_velocity_mps = v;
    return r;
  }

  double max_height(double x0, double x1, double y0, double y1, double t) const override {
    const double none = std::numeric_limits<double>::infinity();
    if (!bound_ || failed_.load(std::memory_order_relaxed)) return none;
    double bound = none;
    const int rc = bound_(user_, x0, x1, y0, y1, t, &bound);
    if (rc != 0 || std::isnan(bound)) {
      record(rc != 0 ? "road bound callback returned an error" : "road bound callback gave NaN",
             rc, 0.5 * (x0 + x1), 0.5 * (y0 + y1), t);
      return none;
    }
    return bound;
  }

  // The first failure since the last call (and resets it), empty when none.
  std::string take_error() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::string m;
    m.swap(message_);
    failed_.store(false);
    return m;
  }

 private:
  void record(const std::string& what, int rc, double x, double y, double t) const {
    if (failed_.exchange(true)) return;  // keep the first
    std::ostringstream m;
    m << what << " (code " << rc << ") at x = " << x << " m, y = " << y << " m, t = " << t << " s";
    std::lock_guard<std::mutex> lock(mutex_);
    message_ = m.str();
  }

  ftire_road_callback sample_;
  ftire_road_bound_callback bound_;
  void* user_;
  mutable std::atomic<bool> failed_{false};
  mutable std::mutex mutex_;
  mutable std::string message_;
};

// What the simulation holds on to for its whole life: the instance's current road, which
// ftire_set_road_* may swap between steps without rebuilding the simulation.
class RoadSlot final : public ftire::Road {
 public:
  ftire::RoadSample sample(double x, double y, double t) const override { return road_->sample(x, y, t); }
  double height(double x, double y, double t) const override { return road_->height(x, y, t); }
  double max_height(double x0, double x1, double y0, double y1, double t) const override {
    return road_->max_height(x0, x1, y0, y1, t);
  }
  void set(std::unique_ptr<ftire::Road> road, CallbackRoad* callback) {
    road_ = std::move(road);
    callback_ = callback;
  }
  CallbackRoad* callback() const { return callback_; }

 private:
  std::unique_ptr<ftire::Road> road_ = std::make_unique<ftire::FlatRoad>();
  CallbackRoad* callback_ = nullptr;  // road_ when it is the caller's, else null
};

enum class Phase { kCreated, kRunning, kFailed };

// Whether the unloaded tire touches the road with the rim at `pose`.
bool unloaded_tire_touches(const ftire::FTireModel& model, const ftire::Road& road,
                           const RimPose& pose, const ftire::FTireState& unloaded) {
  ftire::ContactOptions co;
  co.with_jacobians = false;
  co.time_step = INFINITY;
  ftire::ContactResult c;
  evaluate_contact(model.belt(), model.tread(), road, unloaded.time, pose, unloaded.belt.position,
                   unloaded.belt.velocity, unloaded.tread, co, c);
  return c.elements_in_contact > 0;
}

// The static equilibrium at `pose` from the unloaded `state`: one Newton solve; where that
// fails (deep on a cleat, say) the rim is lowered along world z from where the unloaded tire
// touches the road, in steps of at most 2 mm, each solved from the last, as a rig loads a tire
// (friction then follows that path).
ftire::FTireStaticSummary static_start(const ftire::FTireModel& model, const ftire::Road& road,
                                       const RimPose& pose, double pressure,
                                       ftire::FTireState& state) {
  ftire::FTireOutput ignored;
  ftire::FTireState direct = state;
  ftire::FTireStaticSummary s = ftire::solve_ftire_static(model, road, pose, pressure, {}, direct, ignored);
  if (s.converged) {
    state = std::move(direct);
    return s;
  }
  const auto lifted = [&](double lift) {
    RimPose p = pose;
    p.position.z() += lift;
    return p;
  };
  // the touch height: bracket it by doubling, then bisect to 0.01 mm
  double lo = 0.0, hi = 0.01;
  while (unloaded_tire_touches(model, road, lifted(hi), state)) {
    lo = hi;
    hi *= 2.0;
    if (hi > 100.0) {
      s.message += "; the unloaded tire touches the road even 100 m above this pose";
      return s;
    }
  }
  while (hi - lo > 1e-5) {
    const double mid = 0.5 * (lo + hi);
    if (unloaded_tire_touches(model, road, lifted(mid), state)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  // lower in steps of 2 mm, halving a step whose Newton solve fails (down to 1/16), since
  // the contact set switching at one height can defeat Newton there but not nearby
  double z = hi, dz = 0.002;
  int halvings = 0;
  while (z > 0.0) {
    const double next = std::max(0.0, z - dz);
    ftire::FTireState trial = state;
    s = ftire::solve_ftire_static(model, road, lifted(next), pressure, {}, trial, ignored);
    if (s.converged) {
      state = std::move(trial);
      z = next;
      dz = 0.002;
      halvings = 0;
    } else if (++halvings <= 4) {
      dz *= 0.5;
    } else {
      std::ostringstream m;
      m << "static equilibrium: lowering the rim onto the road from " << hi << " m above the pose, "
        << "stuck " << z << " m above it: " << s.message;
      s.message = m.str();
      return s;
    }
  }
  return s;
}

void fill_outputs(const ftire::FTireOutput& o, int substeps, int iterations, ftire_outputs& out) {
  out.time = o.time;
  for (int i = 0; i < 3; ++i) {
    out.force_c[i] = o.force_c(i);
    out.moment_c[i] = o.moment_c(i);
    out.contact_force_w[i] = o.contact_force_w(i);
  }
  out.contact_area = o.contact_area;
  out.peak_pressure = o.peak_pressure;
  out.footprint_length = o.footprint_length;
  out.footprint_width = o.footprint_width;
  out.friction_power = o.friction_power;
  out.elements_in_contact = o.elements_in_contact;
  out.elements_sliding = o.elements_sliding;
  out.substeps = substeps;
  out.newton_iterations = iterations;
}

}  // namespace

// The instance. Global namespace: the C header declares it there.
struct ftire_tire {
  std::unique_ptr<ftire::FTireModel> model;
  double max_rim_rotation_per_step = 0.0;  // [rad] from the data file
  RoadSlot road;
  double pressure = 0.0;  // [Pa] gauge
  double gravity = ftire::FTireSimulationOptions{}.gravity;  // [m/s^2] the library's default
  Phase phase = Phase::kCreated;
  RimSegment segment;
  ftire::RimTrajectory trajectory;  // reads `segment`; the simulation holds a copy
  // ftire_initialize knows no rim acceleration: the first step starts the simulation again at
  // the same state with that of its segment (see ftire_step)
  bool first_step = false;
  ftire_rim_state last_rim{};  // the rim at the current time
  std::unique_ptr<ftire::FTireSimulation> sim;
  ftire_outputs outputs{};
  std::string message;
  const char* fallback_message = nullptr;  // when the message itself could not be stored
};

namespace {

int fail(ftire_tire* t, int status, const char* text) noexcept {
  if (!t) return status;
  try {
    t->message = text;
    t->fallback_message = nullptr;
  } catch (...) {
    t->fallback_message = "out of memory while storing the error message";
  }
  return status;
}
int fail(ftire_tire* t, int status, const std::string& text) noexcept {
  return fail(t, status, text.c_str());
}
// The same with a prefix, joined where running out of memory is caught.
int fail(ftire_tire* t, int status, const char* prefix, const char* text) noexcept {
  try {
    return fail(t, status, std::string(prefix) + text);
  } catch (...) {
    return fail(t, status, text);
  }
}

// Runs a call's body with the instance's message cleared and every exception mapped to a status.
template <class Body>
int guarded(ftire_tire* t, Body&& body) noexcept {
  if (!t) return FTIRE_INVALID_INPUT;
  t->message.clear();
  t->fallback_message = nullptr;
  try {
    return body();
  } catch (const ftire::InputError& e) {
    return fail(t, FTIRE_INVALID_INPUT, e.what());
  } catch (const ftire::NumericalError& e) {
    return fail(t, FTIRE_NUMERICAL_FAILURE, e.what());
  } catch (const std::bad_alloc&) {
    return fail(t, FTIRE_INTERNAL, "out of memory");
  } catch (const std::exception& e) {
    return fail(t, FTIRE_INTERNAL, "internal error: ", e.what());
  } catch (...) {
    return fail(t, FTIRE_INTERNAL, "internal error: unknown exception");
  }
}

// The road callback's recorded failure, if any, as a failed call.
int callback_failure(ftire_tire* t, const char* during) {
  CallbackRoad* cb = t->road.callback();
  if (!cb) return FTIRE_OK;
  const std::string m = cb->take_error();
  if (m.empty()) return FTIRE_OK;
  return fail(t, FTIRE_INVALID_INPUT, std::string(during) + ": " + m);
}

void set_road(ftire_tire* t, std::unique_ptr<ftire::Road> road, CallbackRoad* callback) {
  t->road.set(std::move(road), callback);
}

void copy_message(const char* text, char* buffer, size_t size) {
  if (!buffer || size == 0) return;
  const size_t n = std::min(std::strlen(text), size - 1);
  std::memcpy(buffer, text, n);
  buffer[n] = '\0';
}

}  // namespace

extern "C" {

const char* ftire_status_name(int status) {
  switch (status) {
    case FTIRE_OK: return "FTIRE_OK";
    case FTIRE_INVALID_INPUT: return "FTIRE_INVALID_INPUT";
    case FTIRE_USAGE_ERROR: return "FTIRE_USAGE_ERROR";
    case FTIRE_NUMERICAL_FAILURE: return "FTIRE_NUMERICAL_FAILURE";
    case FTIRE_INTERNAL: return "FTIRE_INTERNAL";
    case FTIRE_FAILED_STATE: return "FTIRE_FAILED_STATE";
    default: return "unknown status";
  }
}

int ftire_create(const char* tire_data_path, ftire_tire** out) {
  return ftire_create_ex(tire_data_path, out, nullptr, 0);
}

int ftire_create_ex(const char* tire_data_path, ftire_tire** out, char* message_buffer,
                    size_t buffer_size) {
  const auto failed = [&](int status, const char* text) {
    copy_message(text, message_buffer, buffer_size);
    return status;
  };
  if (!out) return failed(FTIRE_INVALID_INPUT, "ftire_create: out is NULL");
  *out = nullptr;
  if (!tire_data_path) return failed(FTIRE_INVALID_INPUT, "ftire_create: tire_data_path is NULL");
  try {
    auto t = std::make_unique<ftire_tire>();
    const ftire::TireDataFile file = ftire::load_tire_data_file(tire_data_path);
    t->model = ftire::load_ftire_model(file, tire_data_path);
    t->max_rim_rotation_per_step = file.basic.discretization.max_rim_rotation_per_step;
    t->pressure = file.basic.operating.nominal_pressure;
    copy_message("", message_buffer, buffer_size);
    *out = t.release();
    return FTIRE_OK;
  } catch (const ftire::InputError& e) {
    return failed(FTIRE_INVALID_INPUT, e.what());
  } catch (const std::bad_alloc&) {
    return failed(FTIRE_INTERNAL, "out of memory");
  } catch (const std::exception& e) {
    return failed(FTIRE_INTERNAL, e.what());
  } catch (...) {
    return failed(FTIRE_INTERNAL, "internal error: unknown exception");
  }
}

void ftire_destroy(ftire_tire* tire) { delete tire; }

const char* ftire_message(const ftire_tire* tire) {
  if (!tire) return "no instance (NULL)";
  return tire->fallback_message ? tire->fallback_message : tire->message.c_str();
}

int ftire_set_road_file(ftire_tire* tire, const char* road_file_path) {
  return guarded(tire, [&]() -> int {
    if (!road_file_path) return fail(tire, FTIRE_INVALID_INPUT, "ftire_set_road_file: path is NULL");
    set_road(tire, ftire::load_road_file(road_file_path), nullptr);
    return FTIRE_OK;
  });
}

int ftire_set_road_flat(ftire_tire* tire, double height, double friction_scale) {
  return guarded(tire, [&]() -> int {
    set_road(tire, std::make_unique<ftire::FlatRoad>(height, friction_scale), nullptr);
    return FTIRE_OK;
  });
}

int ftire_set_road_cleat_spec(ftire_tire* tire, const char* cleat_spec) {
  return guarded(tire, [&]() -> int {
    if (!cleat_spec) return fail(tire, FTIRE_INVALID_INPUT, "ftire_set_road_cleat_spec: spec is NULL");
    set_road(tire, ftire::make_road(ftire::parse_cleat_spec(cleat_spec)), nullptr);
    return FTIRE_OK;
  });
}

int ftire_set_road_callback(ftire_tire* tire, ftire_road_callback callback, void* user_data) {
  return ftire_set_road_callbacks(tire, callback, nullptr, user_data);
}

int ftire_set_road_callbacks(ftire_tire* tire, ftire_road_callback callback,
                             ftire_road_bound_callback bound, void* user_data) {
  return guarded(tire, [&]() -> int {
    if (!callback) return fail(tire, FTIRE_INVALID_INPUT, "ftire_set_road_callbacks: callback is NULL");
    auto road = std::make_unique<CallbackRoad>(callback, bound, user_data);
    CallbackRoad* view = road.get();
    set_road(tire, std::move(road), view);
    return FTIRE_OK;
  });
}

int ftire_set_pressure(ftire_tire* tire, double pressure_pa_gauge) {
  return guarded(tire, [&]() -> int {
    if (!(pressure_pa_gauge >= 0.0) || !std::isfinite(pressure_pa_gauge))
      return fail(tire, FTIRE_INVALID_INPUT, "ftire_set_pressure: expected a finite pressure >= 0 Pa");
    tire->pressure = pressure_pa_gauge;
    if (tire->sim) tire->sim->set_pressure(pressure_pa_gauge);
    return FTIRE_OK;
  });
}

int ftire_set_gravity(ftire_tire* tire, double gravity) {
  return guarded(tire, [&]() -> int {
    if (!(gravity >= 0.0) || !std::isfinite(gravity))
      return fail(tire, FTIRE_INVALID_INPUT, "ftire_set_gravity: expected a finite gravity >= 0 m/s^2");
    tire->gravity = gravity;
    return FTIRE_OK;
  });
}

int ftire_initialize(ftire_tire* tire, const ftire_rim_state* rim, int start_static_equilibrium) {
  return guarded(tire, [&]() -> int {
    if (!rim) return fail(tire, FTIRE_INVALID_INPUT, "ftire_initialize: rim is NULL");
    if (const std::string why = check_rim_state(*rim); !why.empty())
      return fail(tire, FTIRE_INVALID_INPUT, "ftire_initialize: " + why);
    // pessimistic until the end: an exception anywhere below leaves the instance failed
    tire->phase = Phase::kFailed;
    tire->sim.reset();
    if (tire->road.callback()) tire->road.callback()->take_error();
    const ftire::FTireModel& model = *tire->model;
    const RimPose pose = pose_of(*rim);
    ftire::FTireState state = ftire::ftire_reference_state(model);
    state.time = rim->time;
    if (start_static_equilibrium) {
      const ftire::FTireStaticSummary s = static_start(model, tire->road, pose, tire->pressure, state);
      if (const int rc = callback_failure(tire, "ftire_initialize (static equilibrium)")) return rc;
      if (!s.converged)
        return fail(tire, FTIRE_NUMERICAL_FAILURE, "ftire_initialize: " + s.message);
    }
    ftire::FTireSimulationOptions options;
    options.gravity = tire->gravity;
    options.max_rim_rotation_per_step = tire->max_rim_rotation_per_step;
    auto sim = std::make_unique<ftire::FTireSimulation>(model, tire->road, options);
    tire->segment.hold(pose, rim->time);
    // the simulation keeps this function for its life; each step re-aims the segment it reads
    const RimSegment* segment = &tire->segment;
    tire->trajectory = [segment](double t) { return segment->at(t); };
    sim->initialize(state, tire->trajectory, tire->pressure);
    if (const int rc = callback_failure(tire, "ftire_initialize")) return rc;
    tire->sim = std::move(sim);
    tire->last_rim = *rim;
    fill_outputs(tire->sim->output(), 0, 0, tire->outputs);
    tire->first_step = true;
    tire->phase = Phase::kRunning;
    return FTIRE_OK;
  });
}

int ftire_step(ftire_tire* tire, const ftire_rim_state* rim_at_end, ftire_outputs* out) {
  return guarded(tire, [&]() -> int {
    if (tire->phase == Phase::kCreated)
      return fail(tire, FTIRE_USAGE_ERROR, "ftire_step: the instance is not initialized (call ftire_initialize first)");
    if (tire->phase == Phase::kFailed)
      return fail(tire, FTIRE_FAILED_STATE, "ftire_step: the instance failed earlier; call ftire_initialize to start again");
    if (!rim_at_end) return fail(tire, FTIRE_INVALID_INPUT, "ftire_step: rim_at_end is NULL");
    if (const std::string why = check_rim_state(*rim_at_end); !why.empty())
      return fail(tire, FTIRE_INVALID_INPUT, "ftire_step: " + why);
    ftire::FTireSimulation& sim = *tire->sim;
    const double t0 = sim.state().time;
    const double h = rim_at_end->time - t0;
    if (!(h > 0.0) || !std::isfinite(h)) {
      std::ostringstream m;
      m << "ftire_step: the rim state's time " << rim_at_end->time
        << " s must lie after the current time " << t0 << " s";
      return fail(tire, FTIRE_INVALID_INPUT, m.str());
    }
    // from here on the state changes: failed unless the step completes
    tire->phase = Phase::kFailed;
    tire->segment.set(pose_of(tire->last_rim), t0, pose_of(*rim_at_end), rim_at_end->time);
    if (tire->first_step) {
      // The belt's initial accelerations must be consistent with the rim's: generalized-alpha
      // damps an error there only at the highest frequencies (and not at all with rho_inf = 1).
      // The segment's acceleration at its start is second-order accurate in h, zero for
      // uniform motion.
      const ftire::FTireState start = sim.state();
      sim.initialize(start, tire->trajectory, tire->pressure);
      tire->first_step = false;
    }
    const ftire::FTireStepSummary s = sim.step(h);
    if (const int rc = callback_failure(tire, "ftire_step")) return rc;
    if (!s.converged) return fail(tire, FTIRE_NUMERICAL_FAILURE, "ftire_step: " + s.message);
    tire->last_rim = *rim_at_end;
    fill_outputs(sim.output(), s.substeps, s.newton_iterations, tire->outputs);
    tire->phase = Phase::kRunning;
    if (out) *out = tire->outputs;
    return FTIRE_OK;
  });
}

int ftire_get_outputs(ftire_tire* tire, ftire_outputs* out) {
  return guarded(tire, [&]() -> int {
    if (!out) return fail(tire, FTIRE_INVALID_INPUT, "ftire_get_outputs: out is NULL");
    if (!tire->sim)
      return fail(tire, FTIRE_USAGE_ERROR, "ftire_get_outputs: the instance is not initialized");
    *out = tire->outputs;
    return FTIRE_OK;
  });
}

double ftire_outer_radius(const ftire_tire* tire) {
  return tire ? tire->model->outer_radius() : std::numeric_limits<double>::quiet_NaN();
}

int ftire_belt_node_count(const ftire_tire* tire) {
  return tire ? tire->model->belt().node_count() : 0;
}

int ftire_belt_positions(ftire_tire* tire, double* xyz, size_t node_capacity) {
  return guarded(tire, [&]() -> int {
    const ftire::BeltModel& belt = tire->model->belt();
    const size_t n = static_cast<size_t>(belt.node_count());
    if (!xyz || node_capacity < n) {
      std::ostringstream m;
      m << "ftire_belt_positions: expected a buffer for " << n << " nodes (" << 3 * n
        << " doubles), found " << (xyz ? node_capacity : 0);
      return fail(tire, FTIRE_INVALID_INPUT, m.str());
    }
    const Eigen::VectorXd q =
        tire->sim ? tire->sim->state().belt.position : ftire::reference_state(belt).position;
    for (size_t i = 0; i < n; ++i)
      for (size_t d = 0; d < 3; ++d)
        xyz[3 * i + d] = q(static_cast<Eigen::Index>(ftire::kBeltDofPerNode * i + d));
    return FTIRE_OK;
  });
}

}  // extern "C"
