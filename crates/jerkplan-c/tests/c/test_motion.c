/*
 * The C ABI's many-axis motions (design §10): a 3-axis motion from a moving
 * start to a target, every axis arriving together and exactly; sampled;
 * a stop by velocity control; phase sync on a collinear request and its
 * fallback; and the argument errors (naming the axis). Compiled with -Wall
 * -Wextra -Wpedantic -Werror. Prints "N passed, N failed" last; exits
 * non-zero on any failure.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jerkplan.h"

#include "check.h"

#define AXES 3

static const double P1[AXES] = {0.0, 0.5, -0.2};
static const double V1[AXES] = {0.2, -0.3, 0.1};
static const double A1[AXES] = {0.5, 0.0, -0.2};
static const double P2[AXES] = {1.0, -0.5, 0.3};
static const jp_limits PER_AXIS[AXES] = {{1.0, 2.0, 10.0}, {2.0, 4.0, 20.0}, {0.5, 1.0, 5.0}};

static void position_control(void) {
  jp_motion *m = NULL;
  CHECK(jp_motion_plan(AXES, P1, V1, A1, P2, NULL, PER_AXIS, AXES, JP_SHAPE_CONSTANT_JERK,
                       JP_SYNC_TIME, 0.0, &m, msg, sizeof msg) == JP_OK);
  CHECK(m != NULL && msg[0] == '\0');
  double duration = 0.0, mins[AXES] = {0};
  size_t n = 0, axes = 0;
  int32_t sync = -1;
  CHECK(jp_motion_duration(m, &duration) == JP_OK && duration > 0.0);
  CHECK(jp_motion_axes(m, &axes) == JP_OK && axes == AXES);
  CHECK(jp_motion_sync(m, &sync) == JP_OK && sync == JP_SYNC_TIME);
  CHECK(jp_motion_axis_durations(m, mins, AXES, &n) == JP_OK && n == AXES);
  for (size_t k = 0; k < AXES; ++k) CHECK(mins[k] <= duration);
  double p[AXES], v[AXES], a[AXES], j[AXES];
  CHECK(jp_motion_at(m, duration, p, v, a, j, AXES) == JP_OK);
  for (size_t k = 0; k < AXES; ++k) CHECK(p[k] == P2[k] && v[k] == 0.0 && a[k] == 0.0);
  CHECK(jp_motion_at(m, 0.0, p, NULL, NULL, NULL, AXES) == JP_OK);
  for (size_t k = 0; k < AXES; ++k) CHECK(p[k] == P1[k]);
  CHECK(jp_motion_at(m, 0.0, p, v, a, j, 2) == JP_WRONG_LENGTH);
  /* Samples: count, then fill; every axis within its limits. */
  const double period = 0.001;
  CHECK(jp_motion_sample(m, period, NULL, NULL, NULL, NULL, NULL, AXES, 0, &n) == JP_OK);
  double *ts = malloc(n * sizeof *ts), *vs = malloc(n * AXES * sizeof *vs);
  double *as = malloc(n * AXES * sizeof *as), *ps = malloc(n * AXES * sizeof *ps);
  CHECK(ts && vs && as && ps);
  size_t got = 0;
  CHECK(jp_motion_sample(m, period, ts, ps, vs, as, NULL, AXES, n - 1, &got) ==
        JP_BUFFER_TOO_SMALL);
  CHECK(jp_motion_sample(m, period, ts, ps, vs, as, NULL, AXES, n, &got) == JP_OK && got == n);
  CHECK(ts[n - 1] == duration && ps[(n - 1) * AXES] == P2[0]);
  int within = 1;
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < AXES; ++k)
      within &= fabs(vs[i * AXES + k]) <= PER_AXIS[k].max_velocity * (1 + 1e-9) &&
                fabs(as[i * AXES + k]) <= PER_AXIS[k].max_acceleration * (1 + 1e-9);
  CHECK(within);
  free(ts);
  free(vs);
  free(as);
  free(ps);
  jp_motion_free(m);
}

static void stop_and_phase(void) {
  jp_motion *m = NULL;
  const jp_limits same = {1.0, 2.0, 10.0};
  /* A stop: velocity control (p2 NULL) to v2 = NULL, zeros. */
  CHECK(jp_motion_plan(AXES, P1, V1, A1, NULL, NULL, &same, 1, JP_SHAPE_SINE, JP_SYNC_TIME, 0.0,
                       &m, msg, sizeof msg) == JP_OK);
  double duration = 0.0, v[AXES], a[AXES];
  CHECK(jp_motion_duration(m, &duration) == JP_OK);
  CHECK(jp_motion_at(m, duration, NULL, v, a, NULL, AXES) == JP_OK);
  for (size_t k = 0; k < AXES; ++k) CHECK(v[k] == 0.0 && a[k] == 0.0);
  jp_motion_free(m);
  /* Phase: rest to rest is collinear; a moving start off the line is not. */
  int32_t sync = -1;
  CHECK(jp_motion_plan(AXES, P1, NULL, NULL, P2, NULL, &same, 1, JP_SHAPE_SMOOTH, JP_SYNC_PHASE,
                       0.0, &m, msg, sizeof msg) == JP_OK);
  CHECK(jp_motion_sync(m, &sync) == JP_OK && sync == JP_SYNC_PHASE);
  jp_motion_free(m);
  CHECK(jp_motion_plan(AXES, P1, V1, NULL, P2, NULL, &same, 1, JP_SHAPE_SMOOTH, JP_SYNC_PHASE,
                       0.0, &m, msg, sizeof msg) == JP_OK);
  CHECK(jp_motion_sync(m, &sync) == JP_OK && sync == JP_SYNC_TIME);
  jp_motion_free(m);
  /* A prescribed duration. */
  CHECK(jp_motion_plan(AXES, P1, V1, A1, P2, NULL, &same, 1, JP_SHAPE_CONSTANT_JERK,
                       JP_SYNC_NONE, 8.0, &m, msg, sizeof msg) == JP_OK);
  CHECK(jp_motion_duration(m, &duration) == JP_OK && duration >= 8.0);
  jp_motion_free(m);
}

static void errors(void) {
  jp_motion *m = (jp_motion *)&msg; /* overwritten with NULL on failure */
  const double bad_v1[AXES] = {0.0, NAN, 0.0};
  CHECK(jp_motion_plan(AXES, P1, bad_v1, NULL, P2, NULL, PER_AXIS, AXES, JP_SHAPE_SINE,
                       JP_SYNC_TIME, 0.0, &m, msg, sizeof msg) == JP_NOT_FINITE_AT);
  CHECK(m == NULL && strcmp(msg, "v1[1] must be finite, got nan") == 0);
  CHECK(jp_motion_plan(AXES, P1, NULL, NULL, P2, NULL, PER_AXIS, 2, JP_SHAPE_SINE, JP_SYNC_TIME,
                       0.0, &m, msg, sizeof msg) == JP_WRONG_LENGTH);
  CHECK(jp_motion_plan(AXES, P1, NULL, NULL, P2, NULL, PER_AXIS, AXES, JP_SHAPE_SINE, 7, 0.0, &m,
                       msg, sizeof msg) == JP_INVALID_ARGUMENT);
  CHECK(jp_motion_plan(AXES, NULL, NULL, NULL, P2, NULL, PER_AXIS, AXES, JP_SHAPE_SINE,
                       JP_SYNC_TIME, 0.0, &m, msg, sizeof msg) == JP_NULL_POINTER);
  CHECK(jp_motion_plan(0, P1, NULL, NULL, P2, NULL, PER_AXIS, AXES, JP_SHAPE_SINE, JP_SYNC_TIME,
                       0.0, &m, msg, sizeof msg) == JP_WRONG_LENGTH);
  CHECK(jp_motion_plan(AXES, P1, NULL, NULL, P2, NULL, PER_AXIS, AXES, JP_SHAPE_SINE,
                       JP_SYNC_TIME, INFINITY, &m, msg, sizeof msg) == JP_NOT_FINITE);
  CHECK(strcmp(msg, "duration must be finite, got inf") == 0);
  double d = 0.0;
  CHECK(jp_motion_duration(NULL, &d) == JP_NULL_POINTER);
  jp_motion_free(NULL);
}

int main(void) {
  position_control();
  stop_and_phase();
  errors();
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
