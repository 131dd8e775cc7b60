/*
 * The C ABI's through paths (design §12): a 2-axis path through four way
 * points, hit exactly at the times jp_through_waypoint_times gives, through
 * the interior ones moving (faster than stopping at each), at rest at both
 * ends; sampled within the per-axis limits; under norm limits
 * (JP_LIMITS_NORM) |v|, |a|, |j| within them at every sample, every way
 * point exactly, in every shape; the fill-an-array protocol; and the errors
 * (a NaN coordinate names its way point; an unknown limits kind, NULL
 * arrays, NULL, wrong handle kind); the through stream (design §13): pushed
 * everything first it is never slower than stopping, never faster than the
 * offline plan, within the limits (per axis, or the norms at every
 * set-point) and exactly at the last way point at rest; pushed while moving,
 * continuous; its stop; its errors. Compiled with -Wall -Wextra -Wpedantic
 * -Werror.
 * Prints "N passed, N failed" last; exits non-zero on any failure.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jerkplan.h"

#include "check.h"

#define DIM 2
#define N 4

static const double POINTS[N * DIM] = {0.0, 0.0, 1.0, 1.0, 2.0, 1.5, 3.0, 0.0};
static const double AXIS_V[DIM] = {1.0, 2.0}, AXIS_A[DIM] = {2.0, 4.0}, AXIS_J[DIM] = {10.0, 10.0};
static const jp_path_limits PER_AXIS = {JP_LIMITS_PER_AXIS, {0.0, 0.0, 0.0}, AXIS_V, AXIS_A,
                                        AXIS_J};
static const jp_path_limits NORM = {JP_LIMITS_NORM, {1.0, 2.0, 10.0}, NULL, NULL, NULL};
/* What LIMIT_RELATIVE allows above a limit at a sample. */
#define TOL (1 + 1e-9)

static void through_path(void) {
  jp_through *path = NULL;
  CHECK(jp_through_plan(POINTS, N, DIM, &PER_AXIS, JP_SHAPE_CONSTANT_JERK, &path, msg,
                        sizeof msg) == JP_OK);
  CHECK(path != NULL && msg[0] == '\0');
  double duration = 0.0, stop = 0.0;
  size_t n = 0, dim = 0;
  CHECK(jp_through_duration(path, &duration) == JP_OK && duration > 0.0);
  CHECK(jp_through_stop_duration(path, &stop) == JP_OK && duration < stop);
  CHECK(jp_through_dimension(path, &dim) == JP_OK && dim == DIM);
  CHECK(jp_through_waypoint_count(path, &n) == JP_OK && n == N);
  /* Way point times: count query, too small, then filled. */
  double times[N] = {0}, vel[N * DIM] = {0};
  CHECK(jp_through_waypoint_times(path, NULL, 0, &n) == JP_OK && n == N);
  CHECK(jp_through_waypoint_times(path, times, N - 1, &n) == JP_BUFFER_TOO_SMALL);
  CHECK(jp_through_waypoint_times(path, times, N, &n) == JP_OK && n == N);
  CHECK(times[0] == 0.0 && times[N - 1] == duration);
  for (size_t i = 1; i < N; ++i) CHECK(times[i] > times[i - 1]);
  CHECK(jp_through_waypoint_velocities(path, vel, N * DIM, &n) == JP_OK && n == N * DIM);
  /* At rest at the ends; the interior way points passed moving, up and right. */
  CHECK(vel[0] == 0.0 && vel[1] == 0.0 && vel[6] == 0.0 && vel[7] == 0.0);
  CHECK(vel[2] > 0.0 && vel[3] > 0.0);
  /* Every way point hit exactly at its time, at its velocity. */
  double p[DIM], v[DIM], a[DIM];
  for (size_t i = 0; i < N; ++i) {
    CHECK(jp_through_at(path, times[i], p, v, a, NULL, DIM) == JP_OK);
    for (size_t k = 0; k < DIM; ++k) {
      CHECK(fabs(p[k] - POINTS[i * DIM + k]) <= 1e-12);
      CHECK(fabs(v[k] - vel[i * DIM + k]) <= 1e-9);
    }
  }
  CHECK(jp_through_at(path, 0.0, p, v, a, NULL, 3) == JP_WRONG_LENGTH);
  /* Samples within the per-axis limits, the last one at the end exactly. */
  const double period = 0.001;
  CHECK(jp_through_sample(path, period, NULL, NULL, NULL, NULL, NULL, DIM, 0, &n) == JP_OK);
  double *ts = malloc(n * sizeof *ts), *ps = malloc(n * DIM * sizeof *ps);
  double *vs = malloc(n * DIM * sizeof *vs), *as = malloc(n * DIM * sizeof *as);
  CHECK(ts && ps && vs && as);
  size_t got = 0;
  CHECK(jp_through_sample(path, period, ts, ps, vs, as, NULL, DIM, n - 1, &got) ==
        JP_BUFFER_TOO_SMALL);
  CHECK(jp_through_sample(path, period, ts, ps, vs, as, NULL, DIM, n, &got) == JP_OK && got == n);
  CHECK(ts[n - 1] == duration && ps[(n - 1) * DIM] == POINTS[6] && ps[(n - 1) * DIM + 1] == 0.0);
  int within = 1;
  for (size_t i = 0; i < n; ++i)
    for (size_t k = 0; k < DIM; ++k)
      within &= fabs(vs[i * DIM + k]) <= AXIS_V[k] * TOL && fabs(as[i * DIM + k]) <= AXIS_A[k] * TOL;
  CHECK(within);
  CHECK(jp_through_sample(path, 0.0, ts, NULL, NULL, NULL, NULL, DIM, n, &got) ==
        JP_NOT_POSITIVE);
  free(ts);
  free(ps);
  free(vs);
  free(as);
  jp_through_free(path);
}

/* |x| of the DIM numbers at x. */
static double norm(const double *x) { return hypot(x[0], x[1]); }

static void norm_limits(void) {
  /* Under norm limits, in every shape: the norms at every sample within
   * them, every way point exactly at its time, faster than stopping; the
   * same limits as equal per-axis arrays (what one struct for every axis
   * meant before) exceed |v| somewhere, and plan another path. */
  const int shapes[3] = {JP_SHAPE_SINE, JP_SHAPE_SMOOTH, JP_SHAPE_CONSTANT_JERK};
  for (int s = 0; s < 3; ++s) {
    jp_through *path = NULL;
    CHECK(jp_through_plan(POINTS, N, DIM, &NORM, shapes[s], &path, msg, sizeof msg) == JP_OK);
    double duration = 0.0, stop = 0.0, times[N], p[DIM];
    size_t n = 0;
    CHECK(jp_through_duration(path, &duration) == JP_OK);
    CHECK(jp_through_stop_duration(path, &stop) == JP_OK && duration < stop);
    CHECK(jp_through_waypoint_times(path, times, N, &n) == JP_OK && n == N);
    for (size_t i = 0; i < N; ++i) {
      CHECK(jp_through_at(path, times[i], p, NULL, NULL, NULL, DIM) == JP_OK);
      CHECK(p[0] == POINTS[i * DIM] && p[1] == POINTS[i * DIM + 1]);
    }
    const double period = 0.0005;
    CHECK(jp_through_sample(path, period, NULL, NULL, NULL, NULL, NULL, DIM, 0, &n) == JP_OK);
    double *ts = malloc(n * sizeof *ts), *vs = malloc(n * DIM * sizeof *vs);
    double *as = malloc(n * DIM * sizeof *as), *js = malloc(n * DIM * sizeof *js);
    CHECK(ts && vs && as && js);
    size_t got = 0;
    CHECK(jp_through_sample(path, period, ts, NULL, vs, as, js, DIM, n, &got) == JP_OK && got == n);
    int within = 1;
    for (size_t i = 0; i < n; ++i)
      within &= norm(&vs[i * DIM]) <= NORM.norm.max_velocity * TOL &&
                norm(&as[i * DIM]) <= NORM.norm.max_acceleration * TOL &&
                norm(&js[i * DIM]) <= NORM.norm.max_jerk * TOL;
    CHECK(within);
    CHECK(ts[n - 1] == duration);
    jp_through_free(path);
    /* The old meaning, spelled per axis with equal arrays. */
    const double v[DIM] = {1.0, 1.0}, a[DIM] = {2.0, 2.0}, j[DIM] = {10.0, 10.0};
    const jp_path_limits equal = {JP_LIMITS_PER_AXIS, {0.0, 0.0, 0.0}, v, a, j};
    CHECK(jp_through_plan(POINTS, N, DIM, &equal, shapes[s], &path, msg, sizeof msg) == JP_OK);
    double boxed = 0.0;
    CHECK(jp_through_duration(path, &boxed) == JP_OK && boxed != duration);
    CHECK(jp_through_sample(path, period, NULL, NULL, NULL, NULL, NULL, DIM, 0, &n) == JP_OK);
    double *ws = malloc(n * DIM * sizeof *ws);
    CHECK(ws != NULL);
    CHECK(jp_through_sample(path, period, NULL, NULL, ws, NULL, NULL, DIM, n, &got) == JP_OK);
    double fastest = 0.0;
    for (size_t i = 0; i < n; ++i) fastest = fmax(fastest, norm(&ws[i * DIM]));
    CHECK(fastest > NORM.norm.max_velocity * TOL);
    jp_through_free(path);
    free(ts);
    free(vs);
    free(as);
    free(js);
    free(ws);
  }
}

static void errors(void) {
  jp_through *path = (jp_through *)&msg; /* overwritten with NULL on failure */
  double bad[N * DIM];
  memcpy(bad, POINTS, sizeof bad);
  bad[5] = NAN;
  CHECK(jp_through_plan(bad, N, DIM, &PER_AXIS, JP_SHAPE_SINE, &path, msg, sizeof msg) ==
        JP_NOT_FINITE_AT);
  CHECK(path == NULL && strstr(msg, "2") != NULL);
  const jp_path_limits unknown = {7, NORM.norm, NULL, NULL, NULL};
  CHECK(jp_through_plan(POINTS, N, DIM, &unknown, JP_SHAPE_SINE, &path, msg, sizeof msg) ==
        JP_INVALID_ARGUMENT);
  const jp_path_limits no_axes = {JP_LIMITS_PER_AXIS, NORM.norm, NULL, NULL, NULL};
  CHECK(jp_through_plan(POINTS, N, DIM, &no_axes, JP_SHAPE_SINE, &path, msg, sizeof msg) ==
        JP_NULL_POINTER);
  CHECK(jp_through_plan(POINTS, N, DIM, NULL, JP_SHAPE_SINE, &path, msg, sizeof msg) ==
        JP_NULL_POINTER);
  const jp_path_limits negative = {JP_LIMITS_NORM, {-1.0, 2.0, 10.0}, NULL, NULL, NULL};
  CHECK(jp_through_plan(POINTS, N, DIM, &negative, JP_SHAPE_SINE, &path, msg, sizeof msg) !=
        JP_OK);
  CHECK(jp_through_plan(POINTS, 1, DIM, &PER_AXIS, JP_SHAPE_SINE, &path, msg, sizeof msg) !=
        JP_OK);
  CHECK(jp_through_plan(NULL, N, DIM, &PER_AXIS, JP_SHAPE_SINE, &path, msg, sizeof msg) ==
        JP_NULL_POINTER);
  CHECK(jp_through_plan(POINTS, N, 0, &PER_AXIS, JP_SHAPE_SINE, &path, msg, sizeof msg) ==
        JP_WRONG_LENGTH);
  CHECK(jp_through_plan(POINTS, N, DIM, &PER_AXIS, 9, &path, msg, sizeof msg) ==
        JP_INVALID_ARGUMENT);
  CHECK(path == NULL);
  double d = 0.0;
  CHECK(jp_through_duration(NULL, &d) == JP_NULL_POINTER);
  /* A handle of another kind is refused, not misread. */
  jp_motion *m = NULL;
  const double p1[DIM] = {0.0, 0.0}, p2[DIM] = {1.0, 1.0};
  const jp_limits axes[DIM] = {{1.0, 2.0, 10.0}, {2.0, 4.0, 10.0}};
  CHECK(jp_motion_plan(DIM, p1, NULL, NULL, p2, NULL, axes, DIM, JP_SHAPE_SINE, JP_SYNC_TIME,
                       0.0, &m, msg, sizeof msg) == JP_OK);
  CHECK(jp_through_duration((const jp_through *)(const void *)m, &d) == JP_BAD_HANDLE);
  jp_motion_free(m);
  jp_through_free(NULL);
}

/* Runs a stream to rest, pushing POINTS[next..] whenever less than `lead`
 * seconds of motion are left; checks the limits (per axis, or with `norms`
 * |v|, |a|, |j| against NORM) and p, v, a continuity at every set-point.
 * Returns the time of the first "done" set-point. */
static double run_stream(jp_through_stream *s, size_t next, double lead, double period,
                         int norms) {
  const double *vmax = AXIS_V, *amax = AXIS_A, *jmax = AXIS_J;
  const double nv[DIM] = {1.0, 1.0}, na[DIM] = {2.0, 2.0}, nj[DIM] = {10.0, 10.0};
  if (norms) vmax = nv, amax = na, jmax = nj;
  double p[DIM], v[DIM], a[DIM], prev_p[DIM], prev_v[DIM], prev_a[DIM];
  int first = 1, within = 1, continuous = 1;
  jp_setpoint sp = {0};
  for (long k = 0; k < 1000000; ++k) {
    double left = 0.0;
    CHECK(jp_through_stream_time_to_end(s, &left) == JP_OK);
    if (next < N && left <= lead) {
      int32_t outcome = -1;
      jp_error e = jp_through_stream_push(s, &POINTS[next * DIM], DIM, &outcome, msg, sizeof msg);
      if (e == JP_OK) ++next;
      else CHECK(e == JP_WINDOW_FULL);
    }
    double j[DIM];
    CHECK(jp_through_stream_next(s, p, v, a, j, DIM, &sp) == JP_OK);
    if (norms)
      within &= norm(v) <= NORM.norm.max_velocity * TOL &&
                norm(a) <= NORM.norm.max_acceleration * TOL && norm(j) <= NORM.norm.max_jerk * TOL;
    for (size_t i = 0; i < DIM; ++i) {
      within &= fabs(v[i]) <= vmax[i] * TOL && fabs(a[i]) <= amax[i] * TOL;
      if (!first)
        continuous &= fabs(p[i] - prev_p[i]) <= vmax[i] * period * TOL &&
                      fabs(v[i] - prev_v[i]) <= amax[i] * period * TOL &&
                      fabs(a[i] - prev_a[i]) <= jmax[i] * period * TOL;
      prev_p[i] = p[i];
      prev_v[i] = v[i];
      prev_a[i] = a[i];
    }
    first = 0;
    if (next == N && sp.status == JP_MOTION_DONE) break;
  }
  CHECK(within && continuous);
  CHECK(sp.status == JP_MOTION_DONE && sp.piece_kind == JP_NO_PIECE);
  CHECK(p[0] == POINTS[6] && p[1] == POINTS[7] && v[0] == 0.0 && v[1] == 0.0);
  return sp.t;
}

static void streaming(void) {
  const double period = 0.001;
  jp_through_stream *s = NULL;
  CHECK(jp_through_stream_new(DIM, 8, &PER_AXIS, period, JP_SHAPE_CONSTANT_JERK, POINTS, &s,
                              msg, sizeof msg) == JP_OK);
  int32_t outcome = -1;
  CHECK(jp_through_stream_push(s, &POINTS[2], DIM, &outcome, msg, sizeof msg) == JP_OK &&
        outcome == JP_PUSH_FROM_REST);
  CHECK(jp_through_stream_push(s, &POINTS[4], DIM, &outcome, msg, sizeof msg) == JP_OK &&
        outcome == JP_PUSH_BLENDED);
  CHECK(jp_through_stream_push(s, &POINTS[6], DIM, &outcome, msg, sizeof msg) == JP_OK);
  size_t queued = 0;
  double left = 0.0, t = -1.0;
  CHECK(jp_through_stream_queued(s, &queued) == JP_OK && queued == 3);
  CHECK(jp_through_stream_time_to_end(s, &left) == JP_OK);
  /* Against the offline plan of the same way points. */
  jp_through *path = NULL;
  double full = 0.0, stop = 0.0;
  CHECK(jp_through_plan(POINTS, N, DIM, &PER_AXIS, JP_SHAPE_CONSTANT_JERK, &path, msg,
                        sizeof msg) == JP_OK);
  CHECK(jp_through_duration(path, &full) == JP_OK && jp_through_stop_duration(path, &stop) == JP_OK);
  jp_through_free(path);
  CHECK(left >= full * (1 - 1e-9) && left < stop);
  double end = run_stream(s, N, 0.0, period, 0);
  CHECK(end >= left && end < left + period * (1 + 1e-9));
  CHECK(jp_through_stream_time(s, &t) == JP_OK && t > end);
  jp_through_stream_free(s);
  /* Pushed while moving, one second ahead. */
  CHECK(jp_through_stream_new(DIM, 2, &PER_AXIS, period, JP_SHAPE_SINE, POINTS, &s, msg,
                              sizeof msg) == JP_OK);
  run_stream(s, 1, 1.0, period, 0);
  jp_through_stream_free(s);
  /* Under norm limits (each axis under them over sqrt(2), design §13):
   * pushed everything first, never faster than the offline norm plan, the
   * norms at every set-point; pushed while moving, the same. */
  CHECK(jp_through_stream_new(DIM, 8, &NORM, period, JP_SHAPE_CONSTANT_JERK, POINTS, &s, msg,
                              sizeof msg) == JP_OK);
  for (size_t i = 1; i < N; ++i)
    CHECK(jp_through_stream_push(s, &POINTS[i * DIM], DIM, NULL, msg, sizeof msg) == JP_OK);
  CHECK(jp_through_plan(POINTS, N, DIM, &NORM, JP_SHAPE_CONSTANT_JERK, &path, msg, sizeof msg) ==
        JP_OK);
  CHECK(jp_through_duration(path, &full) == JP_OK && jp_through_stop_duration(path, &stop) == JP_OK);
  jp_through_free(path);
  CHECK(jp_through_stream_time_to_end(s, &left) == JP_OK);
  CHECK(left >= full * (1 - 1e-9));
  run_stream(s, N, 0.0, period, 1);
  jp_through_stream_free(s);
  CHECK(jp_through_stream_new(DIM, 2, &NORM, period, JP_SHAPE_SINE, POINTS, &s, msg,
                              sizeof msg) == JP_OK);
  run_stream(s, 1, 1.0, period, 1);
  jp_through_stream_free(s);
  /* Stop, refusals, errors. */
  CHECK(jp_through_stream_new(DIM, 2, &PER_AXIS, period, JP_SHAPE_SINE, POINTS, &s, msg,
                              sizeof msg) == JP_OK);
  CHECK(jp_through_stream_push(s, &POINTS[2], DIM, NULL, msg, sizeof msg) == JP_OK);
  CHECK(jp_through_stream_push(s, &POINTS[4], DIM, NULL, msg, sizeof msg) == JP_OK);
  CHECK(jp_through_stream_push(s, &POINTS[6], DIM, NULL, msg, sizeof msg) == JP_WINDOW_FULL);
  CHECK(jp_through_stream_push(s, &POINTS[6], 3, NULL, msg, sizeof msg) == JP_WRONG_LENGTH);
  double p[DIM];
  for (int k = 0; k < 500; ++k) CHECK(jp_through_stream_next(s, p, NULL, NULL, NULL, DIM, NULL) == JP_OK);
  CHECK(jp_through_stream_next(s, p, NULL, NULL, NULL, 3, NULL) == JP_WRONG_LENGTH);
  CHECK(jp_through_stream_stop(s) == JP_OK);
  int32_t status = -1;
  CHECK(jp_through_stream_status(s, &status) == JP_OK && status == JP_MOTION_STOPPING);
  CHECK(jp_through_stream_push(s, &POINTS[6], DIM, NULL, msg, sizeof msg) == JP_STOPPING);
  jp_setpoint sp = {0};
  double v[DIM];
  do CHECK(jp_through_stream_next(s, p, v, NULL, NULL, DIM, &sp) == JP_OK);
  while (sp.status == JP_MOTION_STOPPING);
  CHECK(sp.status == JP_MOTION_DONE && v[0] == 0.0 && v[1] == 0.0);
  CHECK(jp_through_stream_push(s, &POINTS[6], DIM, &outcome, msg, sizeof msg) == JP_OK &&
        outcome == JP_PUSH_FROM_REST);
  jp_through_stream_free(s);
  CHECK(jp_through_stream_new(DIM, 0, &PER_AXIS, period, JP_SHAPE_SINE, POINTS, &s, msg,
                              sizeof msg) == JP_WRONG_LENGTH && s == NULL);
  CHECK(jp_through_stream_new(DIM, 2, &PER_AXIS, 0.0, JP_SHAPE_SINE, POINTS, &s, msg,
                              sizeof msg) == JP_NOT_POSITIVE);
  CHECK(jp_through_stream_new(DIM, 2, &PER_AXIS, period, JP_SHAPE_SINE, NULL, &s, msg,
                              sizeof msg) == JP_NULL_POINTER);
  CHECK(jp_through_stream_new(DIM, 2, NULL, period, JP_SHAPE_SINE, POINTS, &s, msg,
                              sizeof msg) == JP_NULL_POINTER);
  CHECK(jp_through_stream_time(NULL, &t) == JP_NULL_POINTER);
  jp_through_stream_free(NULL);
}

/* Way-point times a double cannot tell apart (design §1, "Time
   resolution"): a last span of 7.5e-134 where the coordinates are of
   magnitude 1 is planned (its last two way points share a time); so is the
   fuzz case, a 3.6 s segment moving x by 3.8 at 1.8e25 s, far below 4 ulps
   of its magnitude 3.7e25 (before: JP_OUT_OF_RANGE). */
static void time_resolution(void) {
  static const double tiny[6] = {0.0, -1.0, 0.0, 0.0, 0.0, -7.48946662e-134};
  static const double huge[6] = {-0.16679534912109376, -3.6604362774128266e25,
                                 -0.17586669921875, -3.0, -4.0, -1.0};
  static const double v[DIM] = {1.0, 1.0}, a[DIM] = {10.0, 10.0}, j[DIM] = {200.0, 200.0};
  const jp_path_limits axes = {JP_LIMITS_PER_AXIS, {0.0, 0.0, 0.0}, v, a, j};
  const jp_path_limits slow = {JP_LIMITS_NORM, {2.0, 0.001, 0.1}, NULL, NULL, NULL};
  char msg[256];
  jp_through *path = NULL;
  CHECK(jp_through_plan(tiny, 3, DIM, &axes, JP_SHAPE_SINE, &path, msg, sizeof msg) == JP_OK);
  double times[3], p[DIM];
  size_t n = 0;
  CHECK(jp_through_waypoint_times(path, times, 3, &n) == JP_OK && n == 3);
  CHECK(times[1] == times[2]);
  CHECK(jp_through_at(path, times[2], p, NULL, NULL, NULL, DIM) == JP_OK);
  CHECK(p[0] == tiny[4] && p[1] == tiny[5]);
  jp_through_free(path);
  path = NULL;
  CHECK(jp_through_plan(huge, 3, DIM, &slow, JP_SHAPE_SINE, &path, msg, sizeof msg) == JP_OK);
  double duration = 0.0;
  CHECK(jp_through_duration(path, &duration) == JP_OK);
  CHECK(jp_through_at(path, duration, p, NULL, NULL, NULL, DIM) == JP_OK);
  CHECK(p[0] == huge[4] && p[1] == huge[5]);
  jp_through_free(path);
}

int main(void) {
  through_path();
  norm_limits();
  errors();
  streaming();
  time_resolution();
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
