/*
 * The C ABI's tube paths (design §14): a 2-axis path along three way
 * points within a tolerance of the polyline, under norm limits: faster
 * than stopping at the corner, the corner's deviation within its bound and
 * the bound within the tolerance, every sample within the tolerance of the
 * polyline and within the limits, at rest exactly at both ends; the
 * fill-an-array protocol; per-axis limits; and the errors (a non-positive
 * or non-finite tolerance named `tolerance`, NULL limits, an unknown
 * limits kind, a wrong handle kind); a dense circle, one spline. Kept to
 * one corner where corners are searched: that is slow, and this runs under
 * valgrind too. Compiled with -Wall -Wextra
 * -Wpedantic -Werror. Prints "N passed, N failed" last; exits non-zero on
 * any failure.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jerkplan.h"

#include "check.h"

#define DIM 2
#define N 3

/* A right-angle corner at (100, 0), in mm; limits of the thesis §5.2. */
static const double POINTS[N * DIM] = {0.0, 0.0, 100.0, 0.0, 100.0, 100.0};
static const double TOLERANCE = 5.0;
static const jp_limits NORM = {259.0, 890.0, 8900.0};

/* Distance from (x, y) to the polyline. */
static double polyline_distance(double x, double y) {
  double best = INFINITY;
  for (size_t i = 0; i + 1 < N; ++i) {
    const double ax = POINTS[i * DIM], ay = POINTS[i * DIM + 1];
    const double dx = POINTS[(i + 1) * DIM] - ax, dy = POINTS[(i + 1) * DIM + 1] - ay;
    double s = ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy);
    s = s < 0.0 ? 0.0 : s > 1.0 ? 1.0 : s;
    const double d = hypot(x - ax - s * dx, y - ay - s * dy);
    if (d < best) best = d;
  }
  return best;
}

static void tube_path(void) {
  const jp_path_limits lim = {JP_LIMITS_NORM, NORM, NULL, NULL, NULL};
  jp_tube *path = NULL;
  CHECK(jp_tube_plan(POINTS, N, DIM, &lim, JP_SHAPE_SINE, TOLERANCE, &path, msg, sizeof msg) ==
        JP_OK);
  CHECK(path != NULL && msg[0] == '\0');
  double duration = 0.0, stop = 0.0;
  size_t n = 0, dim = 0;
  CHECK(jp_tube_duration(path, &duration) == JP_OK && duration > 0.0);
  CHECK(jp_tube_stop_duration(path, &stop) == JP_OK && duration < stop);
  CHECK(jp_tube_dimension(path, &dim) == JP_OK && dim == DIM);
  CHECK(jp_tube_corner_count(path, &n) == JP_OK && n == N - 2);
  /* Corners: count query, too small, then filled. */
  jp_tube_corner corners[N - 2];
  memset(corners, 0, sizeof corners);
  CHECK(jp_tube_corners(path, NULL, 0, &n) == JP_OK && n == N - 2);
  CHECK(jp_tube_corners(path, corners, 0, &n) == JP_BUFFER_TOO_SMALL);
  CHECK(jp_tube_corners(path, NULL, 1, &n) == JP_NULL_POINTER);
  CHECK(jp_tube_corners(path, corners, N - 2, &n) == JP_OK && n == N - 2);
  const jp_tube_corner c = corners[0];
  CHECK(c.waypoint == 1);
  CHECK(c.start > 0.0 && c.duration > 0.0 && c.start + c.duration < duration);
  CHECK(c.deviation > 0.0 && c.deviation <= c.deviation_bound);
  CHECK(c.deviation_bound <= TOLERANCE);
  /* The corner moves: it leaves the polyline before its way point, at speed. */
  CHECK(c.reach > 0.0 && c.reach < 100.0);
  CHECK(c.speed_in > 0.0 && c.speed_out > 0.0);
  CHECK(c.speed_in <= NORM.max_velocity && c.speed_out <= NORM.max_velocity);
  /* It rejoins the polyline after its way point, within the segment. */
  CHECK(c.exit_reach > 0.0 && c.exit_reach < 100.0);
  /* A sine corner never turns its acceleration (constant-jerk only). */
  CHECK(c.turn_acceleration == 0.0);
  {
    /* A reversal in constant jerk does (design §14): its acceleration
       across the turn, within the limit. */
    static const double BACK[3 * DIM] = {0.0, 0.0, 100.0, 0.0, 0.0, 0.0};
    jp_tube *back = NULL;
    jp_tube_corner r;
    size_t m = 0;
    CHECK(jp_tube_plan(BACK, 3, DIM, &lim, JP_SHAPE_CONSTANT_JERK, TOLERANCE, &back, msg,
                       sizeof msg) == JP_OK);
    CHECK(jp_tube_corners(back, &r, 1, &m) == JP_OK && m == 1);
    CHECK(r.turn_acceleration > 0.0 && r.turn_acceleration <= NORM.max_acceleration);
    CHECK(r.exit_reach == r.reach && r.reach > 0.0);
    jp_tube_free(back);
  }
  /* At rest exactly at both ends. */
  double p[DIM], v[DIM], a[DIM];
  CHECK(jp_tube_at(path, 0.0, p, v, a, NULL, DIM) == JP_OK);
  CHECK(p[0] == POINTS[0] && p[1] == POINTS[1] && v[0] == 0.0 && v[1] == 0.0);
  CHECK(jp_tube_at(path, duration, p, v, NULL, NULL, DIM) == JP_OK);
  CHECK(p[0] == POINTS[4] && p[1] == POINTS[5] && v[0] == 0.0 && v[1] == 0.0);
  CHECK(jp_tube_at(path, 0.0, p, v, a, NULL, 3) == JP_WRONG_LENGTH);
  /* Samples: inside the tube, within the norm limits, the last at the end. */
  const double period = 0.001;
  CHECK(jp_tube_sample(path, period, NULL, NULL, NULL, NULL, NULL, DIM, 0, &n) == JP_OK);
  double *ts = malloc(n * sizeof *ts), *ps = malloc(n * DIM * sizeof *ps);
  double *vs = malloc(n * DIM * sizeof *vs), *as = malloc(n * DIM * sizeof *as);
  CHECK(ts && ps && vs && as);
  size_t got = 0;
  CHECK(jp_tube_sample(path, period, ts, ps, vs, as, NULL, DIM, n - 1, &got) ==
        JP_BUFFER_TOO_SMALL);
  CHECK(jp_tube_sample(path, period, ts, ps, vs, as, NULL, DIM, n, &got) == JP_OK && got == n);
  CHECK(ts[n - 1] == duration && ps[(n - 1) * DIM] == POINTS[4] &&
        ps[(n - 1) * DIM + 1] == POINTS[5]);
  int inside = 1, within = 1;
  double widest = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const double d = polyline_distance(ps[i * DIM], ps[i * DIM + 1]);
    if (d > widest) widest = d;
    inside &= d <= TOLERANCE * (1 + 1e-9);
    within &= hypot(vs[i * DIM], vs[i * DIM + 1]) <= NORM.max_velocity * (1 + 1e-9) &&
              hypot(as[i * DIM], as[i * DIM + 1]) <= NORM.max_acceleration * (1 + 1e-9);
  }
  CHECK(inside && within);
  /* The samples leave the polyline by about the corner's deviation. */
  CHECK(widest <= c.deviation_bound * (1 + 1e-9) && widest > 0.5 * c.deviation);
  CHECK(jp_tube_sample(path, 0.0, ts, NULL, NULL, NULL, NULL, DIM, n, &got) == JP_NOT_POSITIVE);
  free(ts);
  free(ps);
  free(vs);
  free(as);
  jp_tube_free(path);
}

static void per_axis(void) {
  /* Per-axis limits, the constant-jerk shape. */
  const double vmax[DIM] = {183.1, 183.1}, amax[DIM] = {629.3, 629.3}, jmax[DIM] = {6293, 6293};
  const jp_path_limits lim = {JP_LIMITS_PER_AXIS, {0.0, 0.0, 0.0}, vmax, amax, jmax};
  jp_tube *path = NULL;
  CHECK(jp_tube_plan(POINTS, N, DIM, &lim, JP_SHAPE_CONSTANT_JERK, TOLERANCE, &path, msg,
                     sizeof msg) == JP_OK);
  double duration = 0.0, stop = 0.0, p[DIM];
  CHECK(jp_tube_duration(path, &duration) == JP_OK);
  CHECK(jp_tube_stop_duration(path, &stop) == JP_OK && duration < stop);
  CHECK(jp_tube_at(path, duration, p, NULL, NULL, NULL, DIM) == JP_OK);
  CHECK(p[0] == POINTS[4] && p[1] == POINTS[5]);
  jp_tube_free(path);
}

static void errors(void) {
  const jp_path_limits lim = {JP_LIMITS_NORM, NORM, NULL, NULL, NULL};
  jp_tube *path = (jp_tube *)&msg; /* overwritten with NULL on failure */
  CHECK(jp_tube_plan(POINTS, N, DIM, &lim, JP_SHAPE_SINE, 0.0, &path, msg, sizeof msg) ==
        JP_NOT_POSITIVE);
  CHECK(path == NULL && strstr(msg, "tolerance") != NULL);
  CHECK(jp_tube_plan(POINTS, N, DIM, &lim, JP_SHAPE_SINE, -1.0, &path, msg, sizeof msg) ==
        JP_NOT_POSITIVE);
  CHECK(strstr(msg, "tolerance") != NULL);
  CHECK(jp_tube_plan(POINTS, N, DIM, &lim, JP_SHAPE_SINE, NAN, &path, msg, sizeof msg) ==
        JP_NOT_FINITE);
  CHECK(strstr(msg, "tolerance") != NULL);
  double bad[N * DIM];
  memcpy(bad, POINTS, sizeof bad);
  bad[3] = NAN;
  CHECK(jp_tube_plan(bad, N, DIM, &lim, JP_SHAPE_SINE, TOLERANCE, &path, msg, sizeof msg) ==
        JP_NOT_FINITE_AT);
  CHECK(path == NULL && strstr(msg, "1") != NULL);
  /* Finite, but the span to way point 2 overflows f64: named, up front. */
  bad[3] = POINTS[3];
  bad[4] = 1e300;
  bad[5] = 1e300;
  CHECK(jp_tube_plan(bad, N, DIM, &lim, JP_SHAPE_SINE, TOLERANCE, &path, msg, sizeof msg) ==
        JP_OUT_OF_DOMAIN_AT);
  CHECK(path == NULL && strstr(msg, "points[2] is too far") != NULL);
  CHECK(jp_tube_plan(POINTS, 1, DIM, &lim, JP_SHAPE_SINE, TOLERANCE, &path, msg, sizeof msg) ==
        JP_TOO_FEW_WAYPOINTS);
  CHECK(jp_tube_plan(NULL, N, DIM, &lim, JP_SHAPE_SINE, TOLERANCE, &path, msg, sizeof msg) ==
        JP_NULL_POINTER);
  CHECK(jp_tube_plan(POINTS, N, DIM, NULL, JP_SHAPE_SINE, TOLERANCE, &path, msg, sizeof msg) ==
        JP_NULL_POINTER);
  CHECK(jp_tube_plan(POINTS, N, 0, &lim, JP_SHAPE_SINE, TOLERANCE, &path, msg, sizeof msg) ==
        JP_WRONG_LENGTH);
  CHECK(jp_tube_plan(POINTS, N, DIM, &lim, 9, TOLERANCE, &path, msg, sizeof msg) ==
        JP_INVALID_ARGUMENT);
  const jp_path_limits unknown = {7, NORM, NULL, NULL, NULL};
  CHECK(jp_tube_plan(POINTS, N, DIM, &unknown, JP_SHAPE_SINE, TOLERANCE, &path, msg,
                     sizeof msg) == JP_INVALID_ARGUMENT);
  const jp_path_limits no_axes = {JP_LIMITS_PER_AXIS, NORM, NULL, NULL, NULL};
  CHECK(jp_tube_plan(POINTS, N, DIM, &no_axes, JP_SHAPE_SINE, TOLERANCE, &path, msg,
                     sizeof msg) == JP_NULL_POINTER);
  CHECK(path == NULL);
  double d = 0.0;
  CHECK(jp_tube_duration(NULL, &d) == JP_NULL_POINTER);
  /* A handle of another kind is refused, not misread. */
  jp_through *through = NULL;
  CHECK(jp_through_plan(POINTS, N, DIM, &lim, JP_SHAPE_SINE, &through, msg, sizeof msg) == JP_OK);
  CHECK(jp_tube_duration((const jp_tube *)(const void *)through, &d) == JP_BAD_HANDLE);
  jp_through_free(through);
  jp_tube_free(NULL);
}

/* A dense polyline (design §14): 129 points on the circle of radius 1,
 * vmax 1, amax 2, jmax 10, tolerance 1e-3, is one spline through every way
 * point. Every corner is passed at speed in no time, its deviation within
 * its bound and the tolerance; 20,001 samples inside the tube and within
 * the norm limits (velocity, acceleration, jerk); at rest at both ends. */
#define CIRCLE_N 129
static void dense_circle(void) {
  static double pts[CIRCLE_N * DIM];
  const double pi = acos(-1.0);
  for (size_t k = 0; k < CIRCLE_N; ++k) {
    const double th = 2.0 * pi * (double)k / (CIRCLE_N - 1);
    pts[k * DIM] = k + 1 == CIRCLE_N ? 1.0 : cos(th);
    pts[k * DIM + 1] = k + 1 == CIRCLE_N ? 0.0 : sin(th);
  }
  const double tol = 1e-3;
  const jp_limits one = {1.0, 2.0, 10.0};
  const jp_path_limits lim = {JP_LIMITS_NORM, one, NULL, NULL, NULL};
  jp_tube *path = NULL;
  CHECK(jp_tube_plan(pts, CIRCLE_N, DIM, &lim, JP_SHAPE_CONSTANT_JERK, tol, &path, msg,
                     sizeof msg) == JP_OK);
  double duration = 0.0, stop = 0.0;
  CHECK(jp_tube_duration(path, &duration) == JP_OK);
  CHECK(jp_tube_stop_duration(path, &stop) == JP_OK && duration < 0.2 * stop);
  static jp_tube_corner corners[CIRCLE_N - 2];
  size_t n = 0;
  CHECK(jp_tube_corners(path, corners, CIRCLE_N - 2, &n) == JP_OK && n == CIRCLE_N - 2);
  int passes = 1;
  for (size_t i = 0; i < n; ++i) {
    const jp_tube_corner c = corners[i];
    passes &= c.duration == 0.0 && c.reach == 0.0 && c.speed_in == c.speed_out &&
              c.speed_in > 0.0 && c.deviation <= c.deviation_bound && c.deviation_bound <= tol;
  }
  CHECK(passes);
  const size_t count = 20001;
  double *ps = malloc(count * DIM * sizeof *ps), *vs = malloc(count * DIM * sizeof *vs);
  double *as = malloc(count * DIM * sizeof *as), *js = malloc(count * DIM * sizeof *js);
  CHECK(ps && vs && as && js);
  int inside = 1, within = 1;
  for (size_t k = 0; k < count; ++k) {
    double *p = ps + k * DIM, *v = vs + k * DIM, *a = as + k * DIM, *j = js + k * DIM;
    /* The last at the duration itself: duration * k / (count - 1) may round
     * below it, where the end is not yet exact. */
    const double t = k + 1 == count ? duration : duration * (double)k / (double)(count - 1);
    CHECK(jp_tube_at(path, t, p, v, a, j, DIM) == JP_OK);
    double d = INFINITY;
    for (size_t i = 0; i + 1 < CIRCLE_N; ++i) {
      const double ax = pts[i * DIM], ay = pts[i * DIM + 1];
      const double dx = pts[(i + 1) * DIM] - ax, dy = pts[(i + 1) * DIM + 1] - ay;
      double s = ((p[0] - ax) * dx + (p[1] - ay) * dy) / (dx * dx + dy * dy);
      s = s < 0.0 ? 0.0 : s > 1.0 ? 1.0 : s;
      const double e = hypot(p[0] - ax - s * dx, p[1] - ay - s * dy);
      if (e < d) d = e;
    }
    inside &= d <= tol * (1 + 1e-9);
    within &= hypot(v[0], v[1]) <= one.max_velocity * (1 + 1e-9) &&
              hypot(a[0], a[1]) <= one.max_acceleration * (1 + 1e-9) &&
              hypot(j[0], j[1]) <= one.max_jerk * (1 + 1e-9);
  }
  CHECK(inside && within);
  const size_t last = (count - 1) * DIM;
  CHECK(ps[0] == pts[0] && ps[1] == pts[1] && vs[0] == 0.0 && vs[1] == 0.0);
  CHECK(ps[last] == 1.0 && ps[last + 1] == 0.0 && vs[last] == 0.0 && vs[last + 1] == 0.0);
  free(ps);
  free(vs);
  free(as);
  free(js);
  jp_tube_free(path);
}

int main(void) {
  tube_path();
  per_axis();
  dense_circle();
  errors();
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
