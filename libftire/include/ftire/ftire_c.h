#ifndef FTIRE_FTIRE_C_H
#define FTIRE_FTIRE_C_H
/* The FTire C API (DESIGN.md sections 2 and 6; docs/c-api.md): one tire instance driven by a
 * caller that prescribes the rim motion, step by step, with any step length.
 *
 * Plain C99, usable from C, C++ and any FFI. An instance (ftire_tire) owns its model, its road
 * and its state; there is no global mutable state, so any number of instances may run at once,
 * on any threads, as long as one instance is used by one thread at a time.
 *
 * Errors: every function that can fail returns an ftire_status and never lets an exception or
 * a crash through. The message of the last failed call on an instance is ftire_message(); a
 * failed ftire_create writes its message into a caller buffer (ftire_create_ex).
 *
 * Frames (ftire/ftire_model.h). World = road frame, ISO 8855: x forward, y left, z up, nominal
 * road plane z = 0. Rim frame: x forward, y along the spin axis (left), z up at zero rotation;
 * world = position + rotation * rim. C-axis: y_C = rotation * e_y, x_C = y_C x e_z normalized,
 * z_C = x_C x y_C. SI units throughout (m, s, rad, N, Pa; pressures gauge). */
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Status codes; the first four match the exit codes of the command-line tools. */
enum ftire_status {
  FTIRE_OK = 0,
  FTIRE_INVALID_INPUT = 1,     /* bad argument, file, spec, rim state or road callback value */
  FTIRE_USAGE_ERROR = 2,       /* call out of order (ftire_step before ftire_initialize) */
  FTIRE_NUMERICAL_FAILURE = 3, /* a step or the static equilibrium did not converge */
  FTIRE_INTERNAL = 4,          /* unexpected failure inside the library (out of memory, bug) */
  FTIRE_FAILED_STATE = 5       /* the instance failed earlier; call ftire_initialize again */
};

/* The name of a status code ("FTIRE_OK", ...), or "unknown status"; a static string. */
const char* ftire_status_name(int status);

/* One tire instance (opaque). */
typedef struct ftire_tire ftire_tire;

/* Rim pose and motion at one instant, world frame. */
typedef struct ftire_rim_state {
  double time;                /* [s] */
  double position[3];         /* [m] rim centre */
  double rotation[9];         /* [-] world-from-rim rotation Q, row-major (Q[3 i + j] = Q_ij):
                                 max |Q^T Q - I| <= 1e-6, det Q > 0, spin axis Q e_y not
                                 vertical (the C-axis needs it); used as given */
  double velocity[3];         /* [m/s] of the rim centre */
  double angular_velocity[3]; /* [rad/s] of the rim, world frame */
} ftire_rim_state;

/* What an evaluation reports. Laid out without padding bytes (15 doubles, then 4 ints), so two
 * results compare with memcmp. */
typedef struct ftire_outputs {
  double time;               /* [s] time of the state */
  double force_c[3];         /* [N] force of the tire on the rim, C-axis (wheel load Fz > 0) */
  double moment_c[3];        /* [N m] moment of the tire on the rim about its centre, C-axis */
  double contact_force_w[3]; /* [N] force of the road on the tread, world frame */
  double contact_area;       /* [m^2] net rubber area in contact */
  double peak_pressure;      /* [Pa] largest contact pressure of an element */
  double footprint_length;   /* [m] world-x extent of the elements in contact */
  double footprint_width;    /* [m] world-y extent of the elements in contact */
  double friction_power;     /* [W] dissipated by sliding tread elements */
  int elements_in_contact;   /* [-] tread contact elements touching the road */
  int elements_sliding;      /* [-] of those, the sliding ones */
  int substeps;              /* [-] substeps of the last ftire_step (0 after ftire_initialize) */
  int newton_iterations;     /* [-] summed over the substeps of the last ftire_step */
} ftire_outputs;

/* A user road: at (x, y) [m] and time t [s], world frame, write the surface height [m], the
 * upward surface normal (n_z > 0; need not be unit length; (0, 0, 1) where the surface has
 * none), the friction scale [-] >= 0 on the tire's friction coefficients and the surface
 * velocity [m/s] (moving roads: drums, plates). On entry the outputs hold the defaults
 * height 0, normal (0, 0, 1), friction scale 1, surface velocity 0: a callback may set only
 * what it knows. Return 0 on success; anything else (or a non-finite output) fails the call
 * that evaluated the road with FTIRE_INVALID_INPUT. Called from inside ftire_initialize and
 * ftire_step, possibly from several threads at once, so it must not change shared data
 * without synchronization. */
typedef int (*ftire_road_callback)(void* user, double x, double y, double t, double* height,
                                   double normal[3], double* friction_scale,
                                   double surface_velocity[3]);

/* Optional: an upper bound [m] of the road height over the box [x0, x1] x [y0, y1] [m] at time
 * t [s], for the contact elements' rapid proximity test (a too low bound loses contact). Return
 * 0 on success. Without it every element is tested against the road in every evaluation. */
typedef int (*ftire_road_bound_callback)(void* user, double x0, double x1, double y0, double y1,
                                         double t, double* max_height);

/* ---- life cycle ---------------------------------------------------------------------------- */

/* Loads a tire data file with internal data (docs/data-file.md) and builds the model. The new
 * instance has a flat road at z = 0 with friction scale 1, the file's nominal pressure, the
 * library's default gravity (that of FTireSimulationOptions, 0: a rig's tared hub, and what the
 * static start assumes; set 9.81 m/s^2 for a vehicle), and is not initialized. On failure
 * *out = NULL. */
int ftire_create(const char* tire_data_path, ftire_tire** out);
/* The same; on failure the message (NUL-terminated, truncated to buffer_size - 1 characters) is
 * written to message_buffer when it is not NULL and buffer_size > 0, else "" on success. */
int ftire_create_ex(const char* tire_data_path, ftire_tire** out, char* message_buffer,
                    size_t buffer_size);
/* Frees the instance; NULL is a no-op. */
void ftire_destroy(ftire_tire* tire);

/* The message of the last call on this instance that did not return FTIRE_OK ("" after a
 * successful call). Owned by the instance, valid until the next call on it. */
const char* ftire_message(const ftire_tire* tire);

/* ---- road (may change between steps; the default is flat at z = 0) ------------------------- */

/* A road file (docs/roads.md): flat, cleat, plank, pothole, sine, step, drum, four_post, grid. */
int ftire_set_road_file(ftire_tire* tire, const char* road_file_path);
/* A level road at height [m] with friction scale [-] >= 0. */
int ftire_set_road_flat(ftire_tire* tire, double height, double friction_scale);
/* A cleat on a flat road from a SPEC such as "20x20:profile=round:edge=3mm:x=0.5m". */
int ftire_set_road_cleat_spec(ftire_tire* tire, const char* cleat_spec);
/* A user road (see ftire_road_callback); user_data is passed through untouched. */
int ftire_set_road_callback(ftire_tire* tire, ftire_road_callback callback, void* user_data);
/* The same with a height bound for the proximity test; bound may be NULL. */
int ftire_set_road_callbacks(ftire_tire* tire, ftire_road_callback callback,
                             ftire_road_bound_callback bound, void* user_data);

/* ---- operating conditions ------------------------------------------------------------------ */

/* Inflation pressure [Pa, gauge] >= 0; while running it applies from the next step on. */
int ftire_set_pressure(ftire_tire* tire, double pressure_pa_gauge);
/* Gravity [m/s^2] >= 0 on the belt mass along world -z; applies from the next
 * ftire_initialize on. The static equilibrium of ftire_initialize is solved without it (with
 * gravity the belt's own weight, about 1.3 % of a passenger-car wheel load, then settles in
 * during the first steps). */
int ftire_set_gravity(ftire_tire* tire, double gravity);

/* ---- running ------------------------------------------------------------------------------- */

/* Starts a run at rim->time with the rim in state *rim: from the inflated, unloaded tire, or,
 * when start_static_equilibrium != 0, from the static equilibrium at that pose (rim at rest,
 * friction anchors where the elements touch), so that a run can start loaded; the velocities
 * of *rim then set the motion from which the run starts. Also clears a failed state. */
int ftire_initialize(ftire_tire* tire, const ftire_rim_state* rim, int start_static_equilibrium);

/* Advances to rim_at_end->time (any step length h > 0 from the current time) with the rim
 * reaching *rim_at_end. Between the previous and the new rim state the motion is interpolated:
 * position by the cubic Hermite curve of the two positions and velocities, rotation along the
 * geodesic (constant rotation vector, the turn closest to the mean angular velocity times h),
 * angular velocity linearly; the accelerations are the derivatives of these curves.
 * Non-finite values, a rotation that is not one or h <= 0: FTIRE_INVALID_INPUT, the instance is
 * unchanged. Non-convergence (FTIRE_NUMERICAL_FAILURE) or a failing road callback
 * (FTIRE_INVALID_INPUT): the instance is failed (state at the last good substep) and further
 * steps return FTIRE_FAILED_STATE until ftire_initialize. `out` may be NULL; it is written only on
 * success. */
int ftire_step(ftire_tire* tire, const ftire_rim_state* rim_at_end, ftire_outputs* out);

/* ---- results ------------------------------------------------------------------------------- */

/* The outputs of the current state (after ftire_initialize or the last successful step). */
int ftire_get_outputs(ftire_tire* tire, ftire_outputs* out);
/* [m] The largest radius of the unloaded tread surface (where a rim at that height touches a
 * flat road); NaN for NULL. */
double ftire_outer_radius(const ftire_tire* tire);
/* [-] The number of belt nodes N; 0 for NULL. */
int ftire_belt_node_count(const ftire_tire* tire);
/* Rim-frame positions [m] of the belt nodes, x0 y0 z0 x1 ... (3 N doubles) into xyz, which holds
 * node_capacity nodes (>= N, else FTIRE_INVALID_INPUT). Before ftire_initialize: the inflated,
 * unloaded reference shape. Node i sits at angle 2 pi i / N from the top towards the front. */
int ftire_belt_positions(ftire_tire* tire, double* xyz, size_t node_capacity);

#ifdef __cplusplus
}
#endif

#endif /* FTIRE_FTIRE_C_H */
