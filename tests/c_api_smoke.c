/* The C API from C99 (docs/c-api.md, "Example"): a tire standing loaded on a flat road, then
 * rolling at 10 m/s for 0.1 s at a fixed axle height, Fz printed every 10 ms.
 *
 * tests/test_c_api.cpp compiles this file with the project's C compiler in strict C99 mode, so
 * the header stays plain C. Sample run, after linking it against libftire:
 *   ./c_api_smoke tests/data/ftire/hand_205_55R16.yaml */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ftire/ftire_c.h"

/* Rim state of a wheel at axle height z [m] rolling along x at v [m/s] and spin w [rad/s]:
 * rotation about the spin axis y by the angle w t, row-major world-from-rim. */
static ftire_rim_state rolling_rim(double t, double z, double v, double w) {
  ftire_rim_state r;
  const double c = cos(w * t), s = sin(w * t);
  memset(&r, 0, sizeof r);
  r.time = t;
  r.position[0] = v * t;
  r.position[2] = z;
  r.rotation[0] = c;  r.rotation[2] = s;
  r.rotation[4] = 1.0;
  r.rotation[6] = -s; r.rotation[8] = c;
  r.velocity[0] = v;
  r.angular_velocity[1] = w;
  return r;
}

int main(int argc, char** argv) {
  char message[512];
  ftire_tire* tire = NULL;
  ftire_outputs out;
  double z, v = 10.0, w;
  int k, rc;
  ftire_rim_state rim;
  if (argc < 2) {
    fprintf(stderr, "usage: %s TIRE_DATA_FILE\n", argv[0]);
    return 2;
  }
  rc = ftire_create_ex(argv[1], &tire, message, sizeof message);
  if (rc != FTIRE_OK) {
    fprintf(stderr, "%s: %s\n", ftire_status_name(rc), message);
    return rc;
  }
  z = ftire_outer_radius(tire) - 0.015; /* 15 mm deflection */
  w = v / 0.307;                        /* rolling radius of a 205/55 R16 */
  ftire_set_road_flat(tire, 0.0, 1.0);
  rim = rolling_rim(0.0, z, v, w);
  rc = ftire_initialize(tire, &rim, 1);
  for (k = 1; rc == FTIRE_OK && k <= 100; ++k) {
    rim = rolling_rim(1e-3 * k, z, v, w);
    rc = ftire_step(tire, &rim, &out);
    if (rc == FTIRE_OK && k % 10 == 0) printf("t = %.3f s  Fz = %.1f N\n", out.time, out.force_c[2]);
  }
  if (rc != FTIRE_OK) fprintf(stderr, "%s: %s\n", ftire_status_name(rc), ftire_message(tire));
  ftire_destroy(tire);
  return rc;
}
