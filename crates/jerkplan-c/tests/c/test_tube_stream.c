/*
 * The C ABI's tube stream (design §15): way points pushed ahead and while
 * moving, every set-point within the tolerance of the polyline of the way
 * points pushed and within the norm limits, p, v, a continuous, at rest
 * exactly at the last way point; faster than stopping, not faster than
 * jp_tube_plan's search; the deviation bound within the tolerance; stop()
 * along the path inside the tube; the refusals and errors (a bad tolerance
 * named `tolerance`, a repeated way point, a full window, stopping, wrong
 * lengths, NULLs). Kept to two corners: each push searches design §14's
 * start grid, and this runs under valgrind too. Compiled with -Wall
 * -Wextra -Wpedantic -Werror. Prints "N passed, N failed" last; exits
 * non-zero on any failure.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jerkplan.h"

#include "check.h"

#define DIM 2
#define N 4

/* Two corners, in mm; limits of the thesis §5.2. */
static const double POINTS[N * DIM] = {0.0, 0.0, 100.0, 0.0, 100.0, 100.0, 200.0, 120.0};
static const double TOLERANCE = 5.0;
static const jp_limits NORM = {259.0, 890.0, 8900.0};
static const double PERIOD = 0.001;

/* Distance from (x, y) to the polyline of the first `n` way points. */
static double polyline_distance(double x, double y, size_t n) {
  double best = hypot(x - POINTS[0], y - POINTS[1]);
  for (size_t i = 0; i + 1 < n; ++i) {
    const double ax = POINTS[i * DIM], ay = POINTS[i * DIM + 1];
    const double dx = POINTS[(i + 1) * DIM] - ax, dy = POINTS[(i + 1) * DIM + 1] - ay;
    double s = ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy);
    s = s < 0.0 ? 0.0 : s > 1.0 ? 1.0 : s;
    const double d = hypot(x - ax - s * dx, y - ay - s * dy);
    if (d < best) best = d;
  }
  return best;
}

/* Runs a stream to rest, pushing POINTS[next..] whenever at most `lead`
 * seconds of motion are left; checks the tube, the limits and p, v, a
 * continuity at every set-point. Returns the time of the first "done"
 * set-point; counts the pushes that passed a way point moving. */
static double run_stream(jp_tube_stream *s, size_t next, double lead, int *blended) {
  double p[DIM], v[DIM], a[DIM], j[DIM], prev_p[DIM], prev_v[DIM], prev_a[DIM];
  int first = 1, within = 1, inside = 1, continuous = 1;
  const double tol = 1 + 1e-9;
  jp_setpoint sp = {0};
  for (long k = 0; k < 1000000; ++k) {
    double left = 0.0;
    CHECK(jp_tube_stream_time_to_end(s, &left) == JP_OK);
    if (next < N && left <= lead) {
      int32_t outcome = -1;
      jp_error e = jp_tube_stream_push(s, &POINTS[next * DIM], DIM, &outcome, msg, sizeof msg);
      if (e == JP_OK) {
        ++next;
        *blended += outcome == JP_PUSH_BLENDED;
      } else {
        CHECK(e == JP_WINDOW_FULL);
      }
    }
    CHECK(jp_tube_stream_next(s, p, v, a, j, DIM, &sp) == JP_OK);
    inside &= polyline_distance(p[0], p[1], next) <= TOLERANCE * tol;
    within &= hypot(v[0], v[1]) <= NORM.max_velocity * tol &&
              hypot(a[0], a[1]) <= NORM.max_acceleration * tol &&
              hypot(j[0], j[1]) <= NORM.max_jerk * tol;
    if (!first)
      continuous &= hypot(p[0] - prev_p[0], p[1] - prev_p[1]) <= NORM.max_velocity * PERIOD * tol &&
                    hypot(v[0] - prev_v[0], v[1] - prev_v[1]) <= NORM.max_acceleration * PERIOD * tol &&
                    hypot(a[0] - prev_a[0], a[1] - prev_a[1]) <= NORM.max_jerk * PERIOD * tol;
    memcpy(prev_p, p, sizeof p);
    memcpy(prev_v, v, sizeof v);
    memcpy(prev_a, a, sizeof a);
    first = 0;
    if (next == N && sp.status == JP_MOTION_DONE) break;
  }
  CHECK(within && inside && continuous);
  CHECK(sp.status == JP_MOTION_DONE && sp.piece_kind == JP_NO_PIECE);
  CHECK(p[0] == POINTS[(N - 1) * DIM] && p[1] == POINTS[(N - 1) * DIM + 1] && v[0] == 0.0 &&
        v[1] == 0.0);
  return sp.t;
}

static void pushed_first(void) {
  const jp_path_limits lim = {JP_LIMITS_NORM, NORM, NULL, NULL, NULL};
  jp_tube_stream *s = NULL;
  CHECK(jp_tube_stream_new(DIM, 8, &lim, PERIOD, JP_SHAPE_CONSTANT_JERK, TOLERANCE, POINTS, &s,
                           msg, sizeof msg) == JP_OK);
  int32_t outcome = -1;
  CHECK(jp_tube_stream_push(s, &POINTS[2], DIM, &outcome, msg, sizeof msg) == JP_OK &&
        outcome == JP_PUSH_FROM_REST);
  CHECK(jp_tube_stream_push(s, &POINTS[4], DIM, &outcome, msg, sizeof msg) == JP_OK &&
        outcome == JP_PUSH_BLENDED);
  CHECK(jp_tube_stream_push(s, &POINTS[6], DIM, &outcome, msg, sizeof msg) == JP_OK);
  size_t queued = 0;
  double left = 0.0, bound = -1.0, t = -1.0;
  CHECK(jp_tube_stream_queued(s, &queued) == JP_OK && queued == 3);
  CHECK(jp_tube_stream_time_to_end(s, &left) == JP_OK);
  CHECK(jp_tube_stream_deviation_bound(s, &bound) == JP_OK && bound > 0.0 && bound <= TOLERANCE);
  /* Against the offline search on the same way points. */
  jp_tube *path = NULL;
  double full = 0.0, stop = 0.0;
  CHECK(jp_tube_plan(POINTS, N, DIM, &lim, JP_SHAPE_CONSTANT_JERK, TOLERANCE, &path, msg,
                     sizeof msg) == JP_OK);
  CHECK(jp_tube_duration(path, &full) == JP_OK && jp_tube_stop_duration(path, &stop) == JP_OK);
  jp_tube_free(path);
  CHECK(left >= full * (1 - 1e-9) && left < stop);
  int blended = 0;
  double end = run_stream(s, N, 0.0, &blended);
  CHECK(end >= left && end < left + PERIOD * (1 + 1e-9));
  CHECK(jp_tube_stream_time(s, &t) == JP_OK && t > end);
  jp_tube_stream_free(s);
}

static void while_moving(void) {
  const jp_path_limits lim = {JP_LIMITS_NORM, NORM, NULL, NULL, NULL};
  jp_tube_stream *s = NULL;
  CHECK(jp_tube_stream_new(DIM, 2, &lim, PERIOD, JP_SHAPE_SINE, TOLERANCE, POINTS, &s, msg,
                           sizeof msg) == JP_OK);
  int blended = 0;
  run_stream(s, 1, 0.7, &blended);
  CHECK(blended > 0);
  jp_tube_stream_free(s);
}

static void stop_and_errors(void) {
  const jp_path_limits lim = {JP_LIMITS_NORM, NORM, NULL, NULL, NULL};
  jp_tube_stream *s = NULL;
  CHECK(jp_tube_stream_new(DIM, 2, &lim, PERIOD, JP_SHAPE_SINE, TOLERANCE, POINTS, &s, msg,
                           sizeof msg) == JP_OK);
  CHECK(jp_tube_stream_push(s, &POINTS[0], DIM, NULL, msg, sizeof msg) == JP_REPEATS_PREVIOUS);
  CHECK(jp_tube_stream_push(s, &POINTS[2], DIM, NULL, msg, sizeof msg) == JP_OK);
  CHECK(jp_tube_stream_push(s, &POINTS[4], DIM, NULL, msg, sizeof msg) == JP_OK);
  CHECK(jp_tube_stream_push(s, &POINTS[6], DIM, NULL, msg, sizeof msg) == JP_WINDOW_FULL);
  CHECK(jp_tube_stream_push(s, &POINTS[6], 3, NULL, msg, sizeof msg) == JP_WRONG_LENGTH);
  double p[DIM], v[DIM];
  for (int k = 0; k < 200; ++k)
    CHECK(jp_tube_stream_next(s, p, NULL, NULL, NULL, DIM, NULL) == JP_OK);
  CHECK(jp_tube_stream_next(s, p, NULL, NULL, NULL, 3, NULL) == JP_WRONG_LENGTH);
  CHECK(jp_tube_stream_stop(s) == JP_OK);
  int32_t status = -1;
  CHECK(jp_tube_stream_status(s, &status) == JP_OK && status == JP_MOTION_STOPPING);
  CHECK(jp_tube_stream_push(s, &POINTS[6], DIM, NULL, msg, sizeof msg) == JP_STOPPING);
  jp_setpoint sp = {0};
  int inside = 1;
  do {
    CHECK(jp_tube_stream_next(s, p, v, NULL, NULL, DIM, &sp) == JP_OK);
    inside &= polyline_distance(p[0], p[1], 3) <= TOLERANCE * (1 + 1e-9);
  } while (sp.status == JP_MOTION_STOPPING);
  CHECK(inside);
  CHECK(sp.status == JP_MOTION_DONE && v[0] == 0.0 && v[1] == 0.0);
  /* Stopped on the first segment (y = 0), before its end. */
  CHECK(p[1] == 0.0 && p[0] > 0.0 && p[0] < POINTS[2]);
  int32_t outcome = -1;
  CHECK(jp_tube_stream_push(s, &POINTS[0], DIM, &outcome, msg, sizeof msg) == JP_OK &&
        outcome == JP_PUSH_FROM_REST);
  jp_tube_stream_free(s);
  const double bad[] = {0.0, -1.0, NAN, INFINITY};
  for (size_t k = 0; k < sizeof bad / sizeof bad[0]; ++k) {
    msg[0] = '\0';
    CHECK(jp_tube_stream_new(DIM, 2, &lim, PERIOD, JP_SHAPE_SINE, bad[k], POINTS, &s, msg,
                             sizeof msg) != JP_OK &&
          s == NULL && strstr(msg, "tolerance") != NULL);
  }
  CHECK(jp_tube_stream_new(DIM, 0, &lim, PERIOD, JP_SHAPE_SINE, TOLERANCE, POINTS, &s, msg,
                           sizeof msg) == JP_WRONG_LENGTH && s == NULL);
  CHECK(jp_tube_stream_new(DIM, 2, &lim, 0.0, JP_SHAPE_SINE, TOLERANCE, POINTS, &s, msg,
                           sizeof msg) == JP_NOT_POSITIVE);
  CHECK(jp_tube_stream_new(DIM, 2, NULL, PERIOD, JP_SHAPE_SINE, TOLERANCE, POINTS, &s, msg,
                           sizeof msg) == JP_NULL_POINTER);
  CHECK(jp_tube_stream_new(DIM, 2, &lim, PERIOD, JP_SHAPE_SINE, TOLERANCE, NULL, &s, msg,
                           sizeof msg) == JP_NULL_POINTER);
  /* Per-axis limits: one set per axis. */
  const double vmax[DIM] = {259.0, 259.0}, amax[DIM] = {890.0, 890.0}, jmax[DIM] = {8900.0, 8900.0};
  const jp_path_limits axes = {JP_LIMITS_PER_AXIS, NORM, vmax, amax, jmax};
  CHECK(jp_tube_stream_new(DIM, 2, &axes, PERIOD, JP_SHAPE_SMOOTH, TOLERANCE, POINTS, &s, msg,
                           sizeof msg) == JP_OK);
  CHECK(jp_tube_stream_push(s, &POINTS[2], DIM, NULL, msg, sizeof msg) == JP_OK);
  jp_setpoint last = {0};
  do CHECK(jp_tube_stream_next(s, p, v, NULL, NULL, DIM, &last) == JP_OK);
  while (last.status != JP_MOTION_DONE);
  CHECK(p[0] == POINTS[2] && p[1] == POINTS[3]);
  jp_tube_stream_free(s);
  double t = 0.0;
  CHECK(jp_tube_stream_time(NULL, &t) == JP_NULL_POINTER);
  CHECK(jp_tube_stream_deviation_bound(NULL, &t) == JP_NULL_POINTER);
  jp_tube_stream_free(NULL);
}

int main(void) {
  pushed_first();
  while_moving();
  stop_and_errors();
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
