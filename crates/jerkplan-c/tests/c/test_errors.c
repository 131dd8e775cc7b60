/*
 * The C ABI's error paths, one by one, and two success paths (thesis §5.1
 * segment, §5.2 path). Compiled with -Wall -Wextra -Wpedantic -Werror.
 * Prints "N passed, N failed" last; exits non-zero on any failure.
 *
 * The streaming planner's: JP_WINDOW_FULL from more pushes than the
 * window holds, JP_STOPPING from a push during a stop, and its argument
 * errors; its success path is the §5.2 path pushed way point by way point.
 * With orientations: a 3-D square pushed with a quaternion per way point
 * while the arm moves, the angular limits checked on |w|, |dw|, |ddw| at
 * every set-point; and the errors of a push without orientation, NaN or
 * zero quaternions, NULLs and the wrong kind of stream.
 *
 * JP_PANIC and JP_OTHER_CORE_ERROR cannot be produced from any input (the
 * core has no reachable panic, and every core error has its code): here
 * only their names and numbers are checked; the panic boundary itself is
 * tested in Rust (crates/jerkplan-c/src/boundary.rs,
 * a_panic_becomes_jp_panic...).
 */
#include <float.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "jerkplan.h"

#include "check.h"

/* A call's status is `want`; its name is printed on a mismatch. */
#define CHECK_STATUS(call, want)                                             \
  do {                                                                       \
    jp_error got_ = (call);                                                 \
    if (got_ == (want)) {                                                    \
      ++passed;                                                              \
    } else {                                                                 \
      ++failed;                                                              \
      fprintf(stderr, "%s:%d: %s returned %s, expected %s (msg: %s)\n",      \
              __FILE__, __LINE__, #call, jp_error_name(got_),               \
              jp_error_name(want), msg);                                    \
    }                                                                        \
  } while (0)

static const jp_limits THESIS_5_1 = {444.5, 2540.0, 79760.0};
static const double PATH_5_2[10] = {10, 10, 2, 80, 100, 100, 150, 50, 100, 10};

static int contains(const char *haystack, const char *needle) {
  return strstr(haystack, needle) != NULL;
}

static int within(double value, double limit) {
  return fabs(value) <= limit * (1.0 + 1e-9);
}

static void error_names(void) {
  CHECK(strcmp(jp_error_name(JP_OK), "JP_OK") == 0);
  CHECK(strcmp(jp_error_name(JP_INFEASIBLE), "JP_INFEASIBLE") == 0);
  CHECK(strcmp(jp_error_name(JP_PANIC), "JP_PANIC") == 0);
  CHECK(strcmp(jp_error_name(JP_OTHER_CORE_ERROR), "JP_OTHER_CORE_ERROR") == 0);
  CHECK(strcmp(jp_error_name(12345), "JP_UNKNOWN_ERROR") == 0);
  CHECK(strcmp(jp_error_name(-1), "JP_UNKNOWN_ERROR") == 0);
  /* Stable numbers: the core's Error::code() and the binding's own. */
  CHECK(JP_NOT_FINITE == 1 && JP_INFEASIBLE == 5 && JP_WRONG_LENGTH == 11);
  CHECK(JP_WINDOW_FULL == 12 && JP_STOPPING == 13);
  CHECK(strcmp(jp_error_name(JP_WINDOW_FULL), "JP_WINDOW_FULL") == 0);
  CHECK(JP_NULL_POINTER == 100 && JP_PANIC == 104);
  CHECK(jp_version() != NULL && jp_version()[0] >= '0' && jp_version()[0] <= '9');
}

/* §5.1: 300 mm from rest to rest reaches amax and vmax. */
static void segment_success(void) {
  jp_segment *seg = NULL;
  double duration = 0.0;
  size_t n = 0;
  jp_control_point cps[8];
  jp_control_point one[1];
  jp_state end;
  jp_sample *samples;
  size_t i;
  int limits_hold = 1;

  msg[0] = 'x';
  CHECK_STATUS(jp_segment_plan(0.0, 300.0, 0.0, 0.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, &seg,
                               msg, sizeof msg),
               JP_OK);
  CHECK(seg != NULL);
  CHECK(msg[0] == '\0');
  CHECK_STATUS(jp_segment_duration(seg, &duration), JP_OK);
  CHECK(duration > 300.0 / 444.5 && duration < 1.0);

  /* Count query, too small, then the real thing. */
  CHECK_STATUS(jp_segment_control_points(seg, NULL, 0, &n), JP_OK);
  CHECK(n >= 2 && n <= 8);
  n = 0;
  CHECK_STATUS(jp_segment_control_points(seg, one, 1, &n), JP_BUFFER_TOO_SMALL);
  CHECK(n >= 2 && n <= 8);
  CHECK_STATUS(jp_segment_control_points(seg, cps, 8, &n), JP_OK);
  CHECK(cps[0].t == 0.0 && cps[0].p == 0.0);
  CHECK(cps[n - 1].p == 300.0 && cps[n - 1].v == 0.0 && cps[n - 1].t == duration);

  CHECK_STATUS(jp_segment_at(seg, duration, &end), JP_OK);
  CHECK(fabs(end.p - 300.0) < 1e-9 && fabs(end.v) < 1e-9);

  /* 1 kHz set-points: count query, too small, fill; the limits hold. */
  CHECK_STATUS(jp_segment_sample(seg, 0.001, NULL, 0, &n), JP_OK);
  CHECK(n == (size_t)ceil(duration / 0.001) + 1 || n == (size_t)ceil(duration / 0.001));
  samples = (jp_sample *)malloc(n * sizeof *samples);
  CHECK(samples != NULL);
  if (samples != NULL) {
    size_t need = n;
    CHECK_STATUS(jp_segment_sample(seg, 0.001, samples, need - 1, &n), JP_BUFFER_TOO_SMALL);
    CHECK(n == need);
    CHECK_STATUS(jp_segment_sample(seg, 0.001, samples, need, &n), JP_OK);
    CHECK(samples[0].t == 0.0 && samples[1].t == 0.001);
    CHECK(samples[n - 1].t == duration && samples[n - 1].p == 300.0);
    for (i = 0; i < n; ++i) {
      if (!within(samples[i].v, 444.5) || !within(samples[i].a, 2540.0) ||
          !within(samples[i].j, 79760.0)) {
        limits_hold = 0;
      }
    }
    CHECK(limits_hold);
    free(samples);
  }

  /* The sampling rule: a tenth of the duration gives 11 samples, the last
   * interval a whole period (not 2.2e-16 s). */
  {
    jp_sample tenth[12];
    CHECK_STATUS(jp_segment_sample(seg, duration / 10, tenth, 12, &n), JP_OK);
    CHECK(n == 11);
    CHECK(tenth[10].t == duration && tenth[10].t - tenth[9].t > 0.99 * duration / 10);
  }

  /* Errors of the accessors. */
  CHECK_STATUS(jp_segment_sample(seg, 0.0, NULL, 0, &n), JP_NOT_POSITIVE);
  CHECK_STATUS(jp_segment_sample(seg, NAN, NULL, 0, &n), JP_NOT_FINITE);
  CHECK_STATUS(jp_segment_sample(seg, 1e-300, NULL, 0, &n), JP_TOO_MANY_SAMPLES);
  CHECK(n == SIZE_MAX);
  CHECK_STATUS(jp_segment_sample(seg, 0.001, NULL, 5, &n), JP_NULL_POINTER);
  CHECK_STATUS(jp_segment_sample(seg, 0.001, NULL, 0, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_segment_control_points(seg, cps, 8, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_segment_duration(seg, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_segment_at(seg, 0.0, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_segment_duration(NULL, &duration), JP_NULL_POINTER);
  CHECK_STATUS(jp_segment_at(NULL, 0.0, &end), JP_NULL_POINTER);
  jp_segment_free(seg);
  jp_segment_free(NULL);
}

static void segment_errors(void) {
  jp_segment *seg = (jp_segment *)&seg; /* must be reset to NULL */
  jp_limits bad = THESIS_5_1;
  size_t i;
  char small[8];

  CHECK_STATUS(jp_segment_plan(NAN, 1.0, 0.0, 0.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, &seg, msg,
                               sizeof msg),
               JP_NOT_FINITE);
  CHECK(seg == NULL);
  CHECK(contains(msg, "p1 must be finite"));

  bad.max_acceleration = -1.0;
  CHECK_STATUS(jp_segment_plan(0.0, 1.0, 0.0, 0.0, 0.0, bad, JP_SHAPE_SINE, &seg, msg, sizeof msg),
               JP_NOT_POSITIVE);
  CHECK(contains(msg, "amax must be positive, got -1"));

  /* Any start state plans (design §8): above vmax (braked first), moving away
     from the target, a target speed the direct ramp cannot reach (overshoot
     and return), a start acceleration. */
  {
    const double starts[][5] = {{0.0, 300.0, 500.0, 0.0, 0.0},
                                {0.0, 300.0, -10.0, 0.0, 0.0},
                                {0.0, 1.0, 0.0, 400.0, 0.0},
                                {0.0, 10.0, 100.0, 0.0, -2540.0}};
    for (i = 0; i < sizeof starts / sizeof starts[0]; i++) {
      jp_state s_end;
      double d = 0.0;
      CHECK_STATUS(jp_segment_plan(starts[i][0], starts[i][1], starts[i][2], starts[i][3],
                                   starts[i][4], THESIS_5_1, JP_SHAPE_SINE, &seg, msg,
                                   sizeof msg),
                   JP_OK);
      CHECK_STATUS(jp_segment_duration(seg, &d), JP_OK);
      CHECK_STATUS(jp_segment_at(seg, d, &s_end), JP_OK);
      CHECK(s_end.p == starts[i][1] && s_end.v == starts[i][3] && s_end.a == 0.0);
      jp_segment_free(seg);
      seg = NULL;
    }
  }
  /* What is still refused: a target speed above vmax, with its value. */
  CHECK_STATUS(jp_segment_plan(0.0, 1.0, 0.0, 500.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, &seg, msg,
                               sizeof msg),
               JP_SPEED_ABOVE_LIMIT);
  CHECK(seg == NULL);
  CHECK(contains(msg, "v2 = 500"));
  /* A smooth start with jerk, from the full state. */
  {
    jp_state start = {0.0, 100.0, 1000.0, 50000.0};
    jp_state s0;
    CHECK_STATUS(jp_segment_plan_from(start, 50.0, 0.0, THESIS_5_1, JP_SHAPE_SMOOTH, &seg, msg,
                                      sizeof msg),
                 JP_OK);
    CHECK_STATUS(jp_segment_at(seg, 0.0, &s0), JP_OK);
    CHECK(s0.a == 1000.0 && s0.j == 50000.0);
    jp_segment_free(seg);
    seg = NULL;
  }
  /* A prescribed duration: ends exactly then; below the minimum it is
   * refused, naming `duration`. */
  {
    jp_state start = {0.0, 100.0, 1000.0, 0.0};
    jp_state s_end;
    double d = 0.0;
    int moved = -1;
    CHECK_STATUS(jp_segment_plan_timed(start, 300.0, 0.0, THESIS_5_1, JP_SHAPE_CONSTANT_JERK, 3.0,
                                       &seg, &moved, msg, sizeof msg),
                 JP_OK);
    CHECK_STATUS(jp_segment_duration(seg, &d), JP_OK);
    CHECK(d == 3.0 && moved == 0);
    CHECK_STATUS(jp_segment_at(seg, 3.0, &s_end), JP_OK);
    CHECK(s_end.p == 300.0 && s_end.v == 0.0 && s_end.a == 0.0);
    jp_segment_free(seg);
    seg = NULL;
    CHECK_STATUS(jp_segment_plan_timed(start, 300.0, 0.0, THESIS_5_1, JP_SHAPE_CONSTANT_JERK, 0.1,
                                       &seg, NULL, msg, sizeof msg),
                 JP_DURATION_BELOW_MINIMUM);
    CHECK(seg == NULL);
    CHECK(contains(msg, "duration = 0.1"));
  }

  CHECK_STATUS(jp_segment_plan(-1e308, 1e308, 0.0, 0.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, &seg, msg,
                               sizeof msg),
               JP_OUT_OF_RANGE);

  CHECK_STATUS(jp_segment_plan(0.0, 1.0, 0.0, 0.0, 0.0, THESIS_5_1, 7, &seg, msg, sizeof msg),
               JP_INVALID_ARGUMENT);
  CHECK(contains(msg, "shape") && contains(msg, "got 7"));

  CHECK_STATUS(jp_segment_plan(0.0, 1.0, 0.0, 0.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, NULL, msg,
                               sizeof msg),
               JP_NULL_POINTER);
  CHECK(contains(msg, "out"));

  /* Messages: truncated, always terminated; NULL or length 0 is fine. */
  memset(small, 'x', sizeof small);
  CHECK_STATUS(jp_segment_plan(0.0, 1.0, 0.0, 500.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, &seg, small,
                               sizeof small),
               JP_SPEED_ABOVE_LIMIT);
  CHECK(small[sizeof small - 1] == '\0' && strlen(small) == sizeof small - 1);
  CHECK(strncmp(small, "v2 = 50", 7) == 0);
  memset(small, 'x', sizeof small);
  CHECK_STATUS(jp_segment_plan(0.0, 1.0, 0.0, 500.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, &seg, small, 1),
               JP_SPEED_ABOVE_LIMIT);
  CHECK(small[0] == '\0' && small[1] == 'x');
  CHECK_STATUS(jp_segment_plan(0.0, 1.0, 0.0, 500.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, &seg, small, 0),
               JP_SPEED_ABOVE_LIMIT);
  CHECK(small[0] == '\0' && small[1] == 'x');
  CHECK_STATUS(jp_segment_plan(0.0, 1.0, 0.0, 500.0, 0.0, THESIS_5_1, JP_SHAPE_SINE, &seg, NULL, 99),
               JP_SPEED_ABOVE_LIMIT);
}

static jp_path_limits norm_limits(double v, double a, double j) {
  jp_path_limits l;
  memset(&l, 0, sizeof l);
  l.kind = JP_LIMITS_NORM;
  l.norm.max_velocity = v;
  l.norm.max_acceleration = a;
  l.norm.max_jerk = j;
  return l;
}

static jp_error plan_2d(const double *points, size_t n, const jp_path_limits *limits,
                         double tightness, const double *speeds, jp_path **out) {
  return jp_path_plan(points, n, 2, limits, tightness, NULL, speeds, JP_SHAPE_SINE, NULL, NULL,
                      out, msg, sizeof msg);
}

/* §5.2: five way points in 2-D, tightness 10. */
static void path_success(void) {
  const jp_path_limits lim = norm_limits(259.0, 890.0, 8900.0);
  jp_path *path = NULL;
  double duration = 0.0, t;
  size_t n = 0, dim = 0, i, k;
  jp_waypoint_info info;
  jp_path_piece pieces[16];
  jp_angular_state rot;
  double p[2], v[2], a[2], j[2];
  int limits_hold = 1, contiguous = 1;

  CHECK_STATUS(plan_2d(PATH_5_2, 5, &lim, 10.0, NULL, &path), JP_OK);
  CHECK(path != NULL && msg[0] == '\0');
  CHECK_STATUS(jp_path_duration(path, &duration), JP_OK);
  CHECK(duration > 0.0);
  CHECK_STATUS(jp_path_dimension(path, &dim), JP_OK);
  CHECK(dim == 2);
  CHECK_STATUS(jp_path_waypoint_count(path, &n), JP_OK);
  CHECK(n == 5);

  /* Every interior way point keeps its tightness (all lines > 20 long). */
  for (i = 1; i < 4; ++i) {
    CHECK_STATUS(jp_path_waypoint_info(path, i, &info), JP_OK);
    CHECK(info.effective_tightness == 10.0 && info.speed > 0.0 && info.speed <= 259.0);
  }
  CHECK_STATUS(jp_path_waypoint_info(path, 0, &info), JP_OK);
  CHECK(info.speed == 0.0);
  CHECK_STATUS(jp_path_waypoint_info(path, 5, &info), JP_INVALID_ARGUMENT);
  CHECK_STATUS(jp_path_waypoint_info(path, 1, NULL), JP_NULL_POINTER);

  /* Four lines and three blends, back to back. */
  CHECK_STATUS(jp_path_pieces(path, NULL, 0, &n), JP_OK);
  CHECK(n == 7);
  CHECK_STATUS(jp_path_pieces(path, pieces, 3, &n), JP_BUFFER_TOO_SMALL);
  CHECK(n == 7);
  CHECK_STATUS(jp_path_pieces(path, pieces, 16, &n), JP_OK);
  CHECK(pieces[0].kind == JP_PIECE_LINE && pieces[1].kind == JP_PIECE_BLEND);
  CHECK(pieces[1].waypoint == 1 && pieces[6].end == duration);
  for (i = 1; i < n; ++i) {
    if (pieces[i].start != pieces[i - 1].end) {
      contiguous = 0;
    }
  }
  CHECK(contiguous);

  CHECK_STATUS(jp_path_at(path, 0.0, p, v, a, j, 2), JP_OK);
  CHECK(p[0] == 10.0 && p[1] == 10.0 && v[0] == 0.0);
  CHECK_STATUS(jp_path_at(path, duration, p, NULL, NULL, NULL, 2), JP_OK);
  CHECK(p[0] == 100.0 && p[1] == 10.0);
  for (k = 0; (t = (double)k * 0.001) < duration; ++k) {
    if (jp_path_at(path, t, p, v, a, j, 2) != JP_OK) {
      limits_hold = 0;
    }
    if (!within(hypot(v[0], v[1]), 259.0) || !within(hypot(a[0], a[1]), 890.0) ||
        !within(hypot(j[0], j[1]), 8900.0)) {
      limits_hold = 0;
    }
  }
  CHECK(limits_hold);

  CHECK_STATUS(jp_path_at(path, 0.5, p, v, a, j, 3), JP_WRONG_LENGTH);
  CHECK_STATUS(jp_path_orientation_at(path, 0.5, &rot), JP_INVALID_ARGUMENT);
  CHECK_STATUS(jp_path_duration(NULL, &duration), JP_NULL_POINTER);
  CHECK_STATUS(jp_path_duration(path, NULL), JP_NULL_POINTER);

  /* A handle of the other kind is refused, and not freed. */
  CHECK_STATUS(jp_segment_duration((const jp_segment *)path, &t), JP_BAD_HANDLE);
  jp_segment_free((jp_segment *)path);
  CHECK_STATUS(jp_path_duration(path, &t), JP_OK);
  jp_path_free(path);
  jp_path_free(NULL);
}

/* jp_path_sample: the core's rule (T/10 gives 11 samples), count query,
 * too small, rows of dim values that jp_path_at reproduces, errors. */
static void path_sampling(void) {
  const jp_path_limits lim = norm_limits(259.0, 890.0, 8900.0);
  jp_path *path = NULL;
  double duration = 0.0, t[11], p[22], v[22], q[2], w[2];
  size_t n = 0, k;
  int same = 1;
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &lim, 10.0, NULL, &path), JP_OK);
  CHECK_STATUS(jp_path_duration(path, &duration), JP_OK);
  CHECK_STATUS(jp_path_sample(path, duration / 10, NULL, NULL, NULL, NULL, NULL, 2, 0, &n),
               JP_OK);
  CHECK(n == 11);
  CHECK_STATUS(jp_path_sample(path, duration / 10, t, p, v, NULL, NULL, 2, 10, &n),
               JP_BUFFER_TOO_SMALL);
  CHECK_STATUS(jp_path_sample(path, duration / 10, t, p, v, NULL, NULL, 2, 11, &n), JP_OK);
  CHECK(t[0] == 0.0 && t[10] == duration && p[20] == 100.0 && p[21] == 10.0);
  for (k = 0; k < n; ++k) {
    CHECK_STATUS(jp_path_at(path, t[k], q, w, NULL, NULL, 2), JP_OK);
    if (q[0] != p[2 * k] || q[1] != p[2 * k + 1] || w[0] != v[2 * k] || w[1] != v[2 * k + 1]) {
      same = 0;
    }
  }
  CHECK(same);
  CHECK_STATUS(jp_path_sample(path, duration / 10, t, p, v, NULL, NULL, 3, 11, &n),
               JP_WRONG_LENGTH);
  CHECK_STATUS(jp_path_sample(path, -1.0, t, p, v, NULL, NULL, 2, 11, &n), JP_NOT_POSITIVE);
  CHECK_STATUS(jp_path_sample(path, 1e-300, NULL, NULL, NULL, NULL, NULL, 2, 0, &n),
               JP_TOO_MANY_SAMPLES);
  CHECK(n == SIZE_MAX);
  CHECK_STATUS(jp_path_sample(NULL, 0.1, NULL, NULL, NULL, NULL, NULL, 2, 0, &n),
               JP_NULL_POINTER);
  jp_path_free(path);
}

static void path_errors(void) {
  const jp_path_limits lim = norm_limits(259.0, 890.0, 8900.0);
  jp_path_limits axes;
  jp_path *path = (jp_path *)&path;
  double pts[10];
  double speeds[5] = {0, 100, -1, 100, 0};
  const double vmax[2] = {259, 259}, amax[2] = {890, 890}, jmax[2] = {8900, 0};
  const double jmax_ok[2] = {8900, 8900};
  const double line3[6] = {0, 0, 0, 100, 0, 0};
  const double quats[8] = {1, 0, 0, 0, 0.7071067811865476, 0, 0, 0.7071067811865476};
  const jp_limits angular = {1.0, 5.0, 50.0};
  jp_angular_state rot;
  double duration;

  memcpy(pts, PATH_5_2, sizeof pts);
  pts[5] = NAN;
  CHECK_STATUS(plan_2d(pts, 5, &lim, 10.0, NULL, &path), JP_NOT_FINITE_AT);
  CHECK(path == NULL);
  CHECK(contains(msg, "points[2]"));

  CHECK_STATUS(plan_2d(PATH_5_2, 5, &lim, 10.0, speeds, &path), JP_OUT_OF_DOMAIN_AT);
  CHECK(contains(msg, "speeds[2]"));
  CHECK_STATUS(jp_path_plan(PATH_5_2, 5, 0, &lim, 10.0, NULL, NULL, JP_SHAPE_SINE, NULL, NULL,
                            &path, msg, sizeof msg),
               JP_OUT_OF_DOMAIN_AT);

  memcpy(pts, PATH_5_2, sizeof pts);
  pts[4] = pts[2];
  pts[5] = pts[3];
  CHECK_STATUS(plan_2d(pts, 5, &lim, 10.0, NULL, &path), JP_REPEATED_WAYPOINT);
  CHECK(contains(msg, "points[2] repeats points[1]"));

  CHECK_STATUS(plan_2d(PATH_5_2, 1, &lim, 10.0, NULL, &path), JP_TOO_FEW_WAYPOINTS);
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &lim, INFINITY, NULL, &path), JP_NOT_FINITE);
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &lim, -1.0, NULL, &path), JP_NOT_POSITIVE);
  {
    const jp_path_limits bad = norm_limits(0.0, 890.0, 8900.0);
    CHECK_STATUS(plan_2d(PATH_5_2, 5, &bad, 10.0, NULL, &path), JP_NOT_POSITIVE);
    CHECK(contains(msg, "vmax"));
  }

  /* Per-axis limits: NULL arrays, a zero limit, then a success. */
  memset(&axes, 0, sizeof axes);
  axes.kind = JP_LIMITS_PER_AXIS;
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &axes, 10.0, NULL, &path), JP_NULL_POINTER);
  CHECK(contains(msg, "axis_max_velocity"));
  axes.axis_max_velocity = vmax;
  axes.axis_max_acceleration = amax;
  axes.axis_max_jerk = jmax;
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &axes, 10.0, NULL, &path), JP_OUT_OF_DOMAIN_AT);
  CHECK(contains(msg, "jmax[1]"));
  axes.axis_max_jerk = jmax_ok;
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &axes, 10.0, NULL, &path), JP_OK);
  jp_path_free(path);
  axes.kind = 5;
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &axes, 10.0, NULL, &path), JP_INVALID_ARGUMENT);
  CHECK(contains(msg, "got 5"));

  CHECK_STATUS(plan_2d(NULL, 5, &lim, 10.0, NULL, &path), JP_NULL_POINTER);
  CHECK(contains(msg, "points"));
  CHECK_STATUS(plan_2d(PATH_5_2, 5, NULL, 10.0, NULL, &path), JP_NULL_POINTER);
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &lim, 10.0, NULL, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_path_plan(PATH_5_2, SIZE_MAX, 2, &lim, 10.0, NULL, NULL, JP_SHAPE_SINE, NULL,
                            NULL, &path, msg, sizeof msg),
               JP_INVALID_ARGUMENT);
  CHECK_STATUS(jp_path_plan(PATH_5_2, 5, 2, &lim, 10.0, NULL, NULL, -1, NULL, NULL, &path, msg,
                            sizeof msg),
               JP_INVALID_ARGUMENT);

  /* Orientations: angular limits are required; a quarter turn about z. */
  CHECK_STATUS(jp_path_plan(line3, 2, 3, &lim, 0.0, NULL, NULL, JP_SHAPE_SMOOTH, quats, NULL,
                            &path, msg, sizeof msg),
               JP_NULL_POINTER);
  CHECK(contains(msg, "angular_limits"));
  {
    /* The angular limits' own names, not the translation's. */
    const jp_limits slow = {-1.0, 5.0, 50.0};
    CHECK_STATUS(jp_path_plan(line3, 2, 3, &lim, 0.0, NULL, NULL, JP_SHAPE_SMOOTH, quats, &slow,
                              &path, msg, sizeof msg),
                 JP_NOT_POSITIVE);
    CHECK(contains(msg, "angular_limits.vmax must be positive, got -1.0"));
  }
  CHECK_STATUS(jp_path_plan(line3, 2, 3, &lim, 0.0, NULL, NULL, JP_SHAPE_SMOOTH, quats,
                            &angular, &path, msg, sizeof msg),
               JP_OK);
  CHECK_STATUS(jp_path_duration(path, &duration), JP_OK);
  CHECK_STATUS(jp_path_orientation_at(path, duration, &rot), JP_OK);
  CHECK(fabs(rot.q[0] - 0.7071067811865476) < 1e-12 && fabs(rot.q[3] - 0.7071067811865476) < 1e-12);
  CHECK(rot.angular_velocity[2] == 0.0);
  CHECK_STATUS(jp_path_orientation_at(path, 0.5 * duration, NULL), JP_NULL_POINTER);
  jp_path_free(path);
}

static jp_error stream_2d(size_t capacity, const jp_path_limits *limits, double period,
                           jp_stream **out) {
  return jp_stream_new(2, capacity, limits, period, JP_SHAPE_SINE, 10.0, PATH_5_2, out, msg,
                       sizeof msg);
}

static jp_error push_2d(jp_stream *s, const double *point, int32_t *outcome) {
  return jp_stream_push(s, point, 2, NAN, NAN, outcome, msg, sizeof msg);
}

/* Runs a stream for at most `ticks` set-points, or until it is done; checks
 * every set-point's time (k·period) and limits (259, 890, 8900 on the norms,
 * or per axis). Returns the ticks run. */
static size_t run_stream(jp_stream *s, size_t ticks, int per_axis, double *p,
                         int *limits_hold, int *pieces_seen) {
  double v[2], a[2], j[2], t0 = 0.0;
  jp_setpoint sp;
  size_t k, tick0;
  if (jp_stream_time(s, &t0) != JP_OK) {
    *limits_hold = 0;
  }
  tick0 = (size_t)(t0 / 0.001 + 0.5);
  for (k = 0; k < ticks; ++k) {
    /* t is the tick count times the period, never a running sum. */
    if (jp_stream_next(s, p, v, a, j, 2, &sp) != JP_OK || sp.t != (double)(tick0 + k) * 0.001) {
      *limits_hold = 0;
    }
    if (per_axis ? !within(v[0], 259.0) || !within(v[1], 259.0) || !within(a[0], 890.0) ||
                       !within(a[1], 890.0) || !within(j[0], 8900.0) || !within(j[1], 8900.0)
                 : !within(hypot(v[0], v[1]), 259.0) || !within(hypot(a[0], a[1]), 890.0) ||
                       !within(hypot(j[0], j[1]), 8900.0)) {
      *limits_hold = 0;
    }
    if (sp.piece_kind == JP_PIECE_LINE) {
      *pieces_seen |= 1;
    } else if (sp.piece_kind == JP_PIECE_BLEND) {
      *pieces_seen |= 2;
    } else if (sp.piece_kind == JP_NO_PIECE) {
      *pieces_seen |= 4;
    }
    if (sp.status == JP_MOTION_DONE) {
      return k + 1;
    }
  }
  return k;
}

/* §5.2 streamed: the first way point at rest, the others while moving. */
static void stream_success(void) {
  const jp_path_limits lim = norm_limits(259.0, 890.0, 8900.0);
  jp_stream *s = NULL;
  int32_t outcome = -1, state = -1;
  size_t queued = 99, discarded = 99, i, ticks = 0;
  double p[2] = {0, 0}, v[2], t = -1.0, left = -1.0;
  jp_setpoint sp;
  int limits_hold = 1, pieces = 0;

  msg[0] = 'x';
  CHECK_STATUS(stream_2d(8, &lim, 0.001, &s), JP_OK);
  CHECK(s != NULL && msg[0] == '\0');
  CHECK_STATUS(jp_stream_status(s, &state), JP_OK);
  CHECK(state == JP_MOTION_DONE);
  CHECK_STATUS(jp_stream_queued(s, &queued), JP_OK);
  CHECK(queued == 0);
  CHECK_STATUS(jp_stream_time_to_end(s, &left), JP_OK);
  CHECK(left == 0.0);

  /* At rest, before any push: the start point, no piece. */
  CHECK_STATUS(jp_stream_next(s, p, v, NULL, NULL, 2, &sp), JP_OK);
  CHECK(p[0] == 10.0 && p[1] == 10.0 && v[0] == 0.0 && v[1] == 0.0);
  CHECK(sp.t == 0.0 && sp.status == JP_MOTION_DONE && sp.piece_kind == JP_NO_PIECE);

  CHECK_STATUS(push_2d(s, PATH_5_2 + 2, &outcome), JP_OK);
  CHECK(outcome == JP_PUSH_FROM_REST && msg[0] == '\0');
  CHECK_STATUS(jp_stream_status(s, &state), JP_OK);
  CHECK(state == JP_MOTION_MOVING);
  CHECK_STATUS(jp_stream_time_to_end(s, &left), JP_OK);
  CHECK(left > 0.0);
  /* The second before the motion starts (it extends the plan not yet
   * started), the others 0.2 s apart while moving: in time to blend. */
  for (i = 2; i < 5; ++i) {
    if (i > 2) {
      ticks += run_stream(s, 200, 0, p, &limits_hold, &pieces);
    }
    CHECK_STATUS(push_2d(s, PATH_5_2 + 2 * i, &outcome), JP_OK);
    CHECK(outcome == JP_PUSH_BLENDED);
  }
  CHECK_STATUS(jp_stream_queued(s, &queued), JP_OK);
  CHECK(queued >= 1 && queued <= 4);
  ticks += run_stream(s, 100000, 0, p, &limits_hold, &pieces);
  CHECK(limits_hold);
  CHECK(pieces == 7); /* lines, blends, and rest at the end */
  CHECK(p[0] == 100.0 && p[1] == 10.0);
  CHECK_STATUS(jp_stream_time(s, &t), JP_OK);
  CHECK(t == (double)(ticks + 1) * 0.001); /* +1: the call at rest first */
  CHECK_STATUS(jp_stream_status(s, &state), JP_OK);
  CHECK(state == JP_MOTION_DONE);
  CHECK_STATUS(jp_stream_stop(s, &discarded), JP_OK); /* at rest: nothing to do */
  CHECK(discarded == 0);

  /* At rest again: the next push starts from rest. */
  {
    const double back[2] = {10, 10};
    CHECK_STATUS(push_2d(s, back, NULL), JP_OK);
    CHECK_STATUS(jp_stream_stop(s, NULL), JP_OK);
  }

  /* Too late to blend, both ways. 0.2 s into the first line the arm is
   * too fast to slow to the sharp corner's blend speed in the 25 mm left
   * before the blend: it stops at (2, 80). Within 50 ms of that stop it is
   * in its last deceleration. */
  {
    jp_stream *late = NULL;
    CHECK_STATUS(stream_2d(8, &lim, 0.001, &late), JP_OK);
    CHECK_STATUS(push_2d(late, PATH_5_2 + 2, &outcome), JP_OK);
    run_stream(late, 200, 0, p, &limits_hold, &pieces);
    CHECK_STATUS(push_2d(late, PATH_5_2 + 4, &outcome), JP_OK);
    CHECK(outcome == JP_PUSH_STOPS_AT_PREVIOUS_CANNOT_REACH_BLEND);
    for (i = 0; i < 100000; ++i) {
      if (jp_stream_time_to_end(late, &left) != JP_OK || left <= 0.05) {
        break;
      }
      run_stream(late, 1, 0, p, &limits_hold, &pieces);
    }
    CHECK(left > 0.0);
    CHECK_STATUS(push_2d(late, PATH_5_2 + 6, &outcome), JP_OK);
    CHECK(outcome == JP_PUSH_STOPS_AT_PREVIOUS_DECELERATING);
    run_stream(late, 100000, 0, p, &limits_hold, &pieces);
    CHECK(limits_hold);
    CHECK(p[0] == 150.0 && p[1] == 50.0);
    jp_stream_free(late);
  }

  /* A handle of another kind is refused, and not freed. */
  CHECK_STATUS(jp_path_duration((const jp_path *)s, &t), JP_BAD_HANDLE);
  jp_path_free((jp_path *)s);
  CHECK_STATUS(jp_stream_time(s, &t), JP_OK);
  jp_stream_free(s);
  jp_stream_free(NULL);
}

static void stream_errors(void) {
  const jp_path_limits lim = norm_limits(259.0, 890.0, 8900.0);
  jp_path_limits axes;
  const double vmax[2] = {259, 259}, amax[2] = {890, 0}, jmax[2] = {8900, 8900};
  const double amax_ok[2] = {890, 890};
  double start17[17] = {0};
  double bad[2] = {50, NAN};
  const double far[2] = {500, 500};
  jp_stream *s = (jp_stream *)&s; /* must be reset to NULL */
  jp_path *path = NULL;
  jp_setpoint sp;
  int32_t outcome = -1, state = -1;
  size_t discarded = 99, k;
  double p[3], t;
  int limits_hold = 1, pieces = 0;

  /* jp_stream_new: every argument. */
  CHECK_STATUS(stream_2d(8, &lim, 0.0, &s), JP_NOT_POSITIVE);
  CHECK(s == NULL);
  CHECK(contains(msg, "period must be positive, got 0.0"));
  CHECK_STATUS(stream_2d(8, &lim, -0.001, &s), JP_NOT_POSITIVE);
  CHECK_STATUS(stream_2d(8, &lim, NAN, &s), JP_NOT_FINITE);
  CHECK_STATUS(stream_2d(1, &lim, 0.001, &s), JP_WRONG_LENGTH);
  CHECK(contains(msg, "capacity must be at least 2"));
  /* Storage sizes are the core's (StreamSizes::new): 2·capacity·dim
     overflows size_t; the slots of SIZE_MAX / 64 way points overflow the
     largest allocation. */
  CHECK_STATUS(stream_2d(SIZE_MAX, &lim, 0.001, &s), JP_STORAGE_TOO_LARGE);
  CHECK(contains(msg, "too large"));
  CHECK_STATUS(stream_2d(SIZE_MAX / 64, &lim, 0.001, &s), JP_STORAGE_TOO_LARGE);
  CHECK(contains(msg, "cannot be allocated"));
  CHECK_STATUS(jp_stream_new(0, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, start17, &s, msg,
                             sizeof msg),
               JP_WRONG_LENGTH);
  CHECK(contains(msg, "start must have 1 to 16 coordinates"));
  CHECK_STATUS(jp_stream_new(17, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, start17, &s, msg,
                             sizeof msg),
               JP_WRONG_LENGTH);
  CHECK(contains(msg, "start must have 1 to 16 coordinates"));
  CHECK_STATUS(jp_stream_new(16, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, start17, &s, msg,
                             sizeof msg),
               JP_OK);
  jp_stream_free(s);
  CHECK_STATUS(jp_stream_new(2, 8, &lim, 0.001, JP_SHAPE_SINE, -1.0, PATH_5_2, &s, msg,
                             sizeof msg),
               JP_NOT_POSITIVE);
  CHECK_STATUS(jp_stream_new(2, 8, &lim, 0.001, JP_SHAPE_SINE, INFINITY, PATH_5_2, &s, msg,
                             sizeof msg),
               JP_NOT_FINITE);
  CHECK_STATUS(jp_stream_new(2, 8, &lim, 0.001, 3, 10.0, PATH_5_2, &s, msg, sizeof msg),
               JP_INVALID_ARGUMENT);
  CHECK(contains(msg, "shape") && contains(msg, "got 3"));
  CHECK_STATUS(jp_stream_new(2, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, bad, &s, msg, sizeof msg),
               JP_NOT_FINITE_AT);
  CHECK(contains(msg, "[1]"));
  CHECK_STATUS(jp_stream_new(2, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, NULL, &s, msg, sizeof msg),
               JP_NULL_POINTER);
  CHECK(contains(msg, "start"));
  CHECK_STATUS(stream_2d(8, NULL, 0.001, &s), JP_NULL_POINTER);
  CHECK(contains(msg, "limits"));
  CHECK_STATUS(stream_2d(8, &lim, 0.001, NULL), JP_NULL_POINTER);
  {
    const jp_path_limits zero = norm_limits(259.0, 890.0, 0.0);
    CHECK_STATUS(stream_2d(8, &zero, 0.001, &s), JP_NOT_POSITIVE);
    CHECK(contains(msg, "jmax"));
  }
  memset(&axes, 0, sizeof axes);
  axes.kind = JP_LIMITS_PER_AXIS;
  CHECK_STATUS(stream_2d(8, &axes, 0.001, &s), JP_NULL_POINTER);
  CHECK(contains(msg, "axis_max_velocity"));
  axes.axis_max_velocity = vmax;
  axes.axis_max_acceleration = amax;
  axes.axis_max_jerk = jmax;
  CHECK_STATUS(stream_2d(8, &axes, 0.001, &s), JP_OUT_OF_DOMAIN_AT);
  CHECK(contains(msg, "amax[1]"));
  axes.kind = 2;
  CHECK_STATUS(stream_2d(8, &axes, 0.001, &s), JP_INVALID_ARGUMENT);
  CHECK(contains(msg, "got 2"));
  axes.kind = JP_LIMITS_PER_AXIS;
  axes.axis_max_acceleration = amax_ok;

  /* Per axis, capacity 3: the start point and two more way points fit,
   * the third push is back-pressure, and the window is left as it was. */
  CHECK_STATUS(stream_2d(3, &axes, 0.001, &s), JP_OK);
  CHECK_STATUS(push_2d(s, PATH_5_2 + 2, &outcome), JP_OK);
  CHECK(outcome == JP_PUSH_FROM_REST);
  CHECK_STATUS(push_2d(s, PATH_5_2 + 4, &outcome), JP_OK);
  outcome = -1;
  CHECK_STATUS(push_2d(s, PATH_5_2 + 6, &outcome), JP_WINDOW_FULL);
  CHECK(outcome == -1);
  CHECK(contains(msg, "capacity = 3"));

  /* Bad way points. */
  CHECK_STATUS(jp_stream_push(s, PATH_5_2, 3, NAN, NAN, &outcome, msg, sizeof msg),
               JP_WRONG_LENGTH);
  CHECK_STATUS(jp_stream_push(s, bad, 2, NAN, NAN, &outcome, msg, sizeof msg),
               JP_NOT_FINITE_AT);
  CHECK(contains(msg, "[1]"));
  CHECK_STATUS(jp_stream_push(s, far, 2, -1.0, NAN, &outcome, msg, sizeof msg),
               JP_NOT_POSITIVE);
  CHECK(contains(msg, "speed must not be negative, got -1.0"));
  CHECK_STATUS(jp_stream_push(s, far, 2, NAN, -2.0, &outcome, msg, sizeof msg),
               JP_NOT_POSITIVE);
  CHECK(contains(msg, "tightness must not be negative, got -2.0"));
  CHECK_STATUS(jp_stream_push(s, far, 2, NAN, INFINITY, &outcome, msg, sizeof msg),
               JP_NOT_FINITE);
  CHECK(contains(msg, "tightness must be finite"));
  CHECK_STATUS(jp_stream_push(s, NULL, 2, NAN, NAN, &outcome, msg, sizeof msg),
               JP_NULL_POINTER);
  CHECK(contains(msg, "point"));
  CHECK_STATUS(jp_stream_push(NULL, far, 2, NAN, NAN, &outcome, msg, sizeof msg),
               JP_NULL_POINTER);

  /* The other calls: wrong dimension, NULL handle or output. */
  CHECK_STATUS(jp_stream_next(s, p, NULL, NULL, NULL, 3, &sp), JP_WRONG_LENGTH);
  CHECK_STATUS(jp_stream_time(s, &t), JP_OK);
  CHECK(t == 0.0); /* the refused call did not tick */
  CHECK_STATUS(jp_stream_next(NULL, p, NULL, NULL, NULL, 2, &sp), JP_NULL_POINTER);
  CHECK_STATUS(jp_stream_status(s, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_stream_status(NULL, &state), JP_NULL_POINTER);
  CHECK_STATUS(jp_stream_time_to_end(s, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_stream_queued(s, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_stream_time(s, NULL), JP_NULL_POINTER);
  CHECK_STATUS(jp_stream_stop(NULL, &discarded), JP_NULL_POINTER);

  /* Moving: stop, and every push is refused until the arm is at rest. */
  run_stream(s, 300, 1, p, &limits_hold, &pieces);
  CHECK_STATUS(jp_stream_stop(s, &discarded), JP_OK);
  CHECK(discarded <= 2);
  CHECK_STATUS(jp_stream_status(s, &state), JP_OK);
  CHECK(state == JP_MOTION_STOPPING);
  CHECK_STATUS(push_2d(s, far, &outcome), JP_STOPPING);
  CHECK(contains(msg, "stopping"));
  CHECK_STATUS(jp_stream_stop(s, &discarded), JP_OK);
  CHECK(discarded == 0);
  for (k = 0; k < 100 && state == JP_MOTION_STOPPING; ++k) {
    run_stream(s, 1, 1, p, &limits_hold, &pieces);
    CHECK_STATUS(jp_stream_status(s, &state), JP_OK);
    if (state == JP_MOTION_STOPPING) {
      CHECK_STATUS(push_2d(s, far, &outcome), JP_STOPPING);
    }
  }
  run_stream(s, 100000, 1, p, &limits_hold, &pieces);
  CHECK(limits_hold);
  CHECK_STATUS(jp_stream_status(s, &state), JP_OK);
  CHECK(state == JP_MOTION_DONE);
  CHECK_STATUS(push_2d(s, far, &outcome), JP_OK);
  CHECK(outcome == JP_PUSH_FROM_REST);

  /* At rest where the stop left it: that very point repeats it. */
  {
    double here[2];
    jp_stream *s2 = NULL;
    CHECK_STATUS(stream_2d(4, &lim, 0.001, &s2), JP_OK);
    here[0] = PATH_5_2[0];
    here[1] = PATH_5_2[1];
    CHECK_STATUS(push_2d(s2, here, &outcome), JP_REPEATS_PREVIOUS);
    jp_stream_free(s2);
  }

  /* Handles of another kind. */
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &lim, 10.0, NULL, &path), JP_OK);
  CHECK_STATUS(jp_stream_next((jp_stream *)path, p, NULL, NULL, NULL, 2, &sp), JP_BAD_HANDLE);
  CHECK_STATUS(push_2d((jp_stream *)path, far, &outcome), JP_BAD_HANDLE);
  jp_stream_free((jp_stream *)path);
  CHECK_STATUS(jp_path_duration(path, &t), JP_OK);
  jp_path_free(path);
  jp_stream_free(s);
}

/* A 3-D square with a lift; an orientation per way point (the last in the
 * other hemisphere, -q). Limits 1, 5, 50 on the translation's norms, 2, 10,
 * 100 on the rotation's (rad/s, rad/s^2, rad/s^3). */
static const double SQUARE[18] = {0, 0, 0, 0.3, 0, 0, 0.3, 0.3, 0, 0, 0.3, 0.1, 0, 0, 0.1,
                                  0.2, 0.1, 0};
#define H_ 0.7071067811865476
static const double TURNS[6][4] = {{1, 0, 0, 0},  {H_, 0, 0, H_}, {0, 0, 0, 1},
                                   {0, H_, 0, H_}, {H_, H_, 0, 0}, {-1, 0, 0, 0}};
static const jp_limits ANGULAR = {2.0, 10.0, 100.0};

static jp_error stream_oriented_3d(size_t capacity, const jp_limits *angular,
                                    const double *start_q, jp_stream **out) {
  const jp_path_limits lim = norm_limits(1.0, 5.0, 50.0);
  return jp_stream_new_oriented(3, capacity, &lim, angular, 0.001, JP_SHAPE_SMOOTH, 0.05, SQUARE,
                                start_q, out, msg, sizeof msg);
}

static double norm3(const double *x) { return sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]); }

/* The square streamed with orientations: the first way point at rest, the
 * others whenever at most 0.3 s of known motion is left. */
static void stream_oriented_success(void) {
  jp_stream *s = NULL;
  double p[3], v[3], a[3], j[3], q[4] = {0, 0, 0, 0}, w[3] = {9, 9, 9}, dw[3], ddw[3];
  double left = 0.0, dot;
  jp_setpoint sp;
  int32_t outcome = -1;
  size_t next = 1, k;
  int limits_hold = 1, angular_hold = 1, unit = 1, rotated = 0, outcomes = 0;

  msg[0] = 'x';
  CHECK_STATUS(stream_oriented_3d(8, &ANGULAR, TURNS[0], &s), JP_OK);
  CHECK(s != NULL && msg[0] == '\0');
  /* Before any set-point: at rest in the start orientation. */
  CHECK_STATUS(jp_stream_orientation(s, q, w, dw, ddw), JP_OK);
  CHECK(q[0] == 1.0 && q[1] == 0.0 && q[2] == 0.0 && q[3] == 0.0);
  CHECK(w[0] == 0.0 && w[1] == 0.0 && w[2] == 0.0 && ddw[2] == 0.0);
  CHECK_STATUS(jp_stream_orientation(s, NULL, NULL, NULL, NULL), JP_OK);

  for (k = 0; k < 100000; ++k) {
    if (next < 6 && (next == 1 || left <= 0.3)) {
      CHECK_STATUS(jp_stream_push_oriented(s, SQUARE + 3 * next, 3, TURNS[next], NAN, NAN,
                                           &outcome, msg, sizeof msg),
                   JP_OK);
      outcomes |= 1 << outcome;
      ++next;
    }
    if (jp_stream_next(s, p, v, a, j, 3, &sp) != JP_OK ||
        jp_stream_orientation(s, q, w, dw, ddw) != JP_OK ||
        jp_stream_time_to_end(s, &left) != JP_OK) {
      limits_hold = 0;
    }
    if (!within(norm3(v), 1.0) || !within(norm3(a), 5.0) || !within(norm3(j), 50.0)) {
      limits_hold = 0;
    }
    if (!within(norm3(w), ANGULAR.max_velocity) ||
        !within(norm3(dw), ANGULAR.max_acceleration) || !within(norm3(ddw), ANGULAR.max_jerk)) {
      angular_hold = 0;
    }
    if (fabs(sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1.0) > 1e-12) {
      unit = 0;
    }
    if (norm3(w) > 0.5 * ANGULAR.max_velocity) {
      rotated = 1;
    }
    if (next == 6 && sp.status == JP_MOTION_DONE) {
      break;
    }
  }
  CHECK(limits_hold);
  CHECK(angular_hold);
  CHECK(unit);
  CHECK(rotated); /* the rotations really ran */
  CHECK(outcomes & (1 << JP_PUSH_FROM_REST));
  CHECK(p[0] == 0.2 && p[1] == 0.1 && p[2] == 0.0 && norm3(v) == 0.0);
  /* At rest in the last orientation (q and -q are the same). */
  dot = q[0] * TURNS[5][0] + q[1] * TURNS[5][1] + q[2] * TURNS[5][2] + q[3] * TURNS[5][3];
  CHECK(fabs(fabs(dot) - 1.0) < 1e-12);
  CHECK(norm3(w) == 0.0 && norm3(dw) == 0.0);
  jp_stream_free(s);
}

static void stream_oriented_errors(void) {
  const jp_path_limits lim = norm_limits(259.0, 890.0, 8900.0);
  const jp_limits zero_jerk = {2.0, 10.0, 0.0};
  const double nan_q[4] = {1, 0, NAN, 0}, zero_q[4] = {0, 0, 0, 0};
  double q[4] = {7, 7, 7, 7}, t;
  jp_stream *s = (jp_stream *)&s; /* must be reset to NULL */
  jp_stream *plain = NULL;
  jp_path *path = NULL;
  int32_t outcome = -1;

  /* jp_stream_new_oriented: its own arguments (the others as jp_stream_new). */
  CHECK_STATUS(stream_oriented_3d(8, NULL, TURNS[0], &s), JP_NULL_POINTER);
  CHECK(s == NULL && contains(msg, "angular_limits"));
  s = (jp_stream *)&s;
  CHECK_STATUS(stream_oriented_3d(8, &ANGULAR, NULL, &s), JP_NULL_POINTER);
  CHECK(s == NULL && contains(msg, "start_orientation"));
  CHECK_STATUS(stream_oriented_3d(8, &ANGULAR, nan_q, &s), JP_NOT_FINITE);
  CHECK(contains(msg, "start_orientation must be a quaternion"));
  CHECK_STATUS(stream_oriented_3d(8, &ANGULAR, zero_q, &s), JP_NOT_POSITIVE);
  CHECK(contains(msg, "start_orientation must not be the zero quaternion"));
  CHECK_STATUS(stream_oriented_3d(8, &zero_jerk, TURNS[0], &s), JP_NOT_POSITIVE);
  CHECK(contains(msg, "angular_limits.jmax must be positive, got 0.0"));
  CHECK_STATUS(stream_oriented_3d(1, &ANGULAR, TURNS[0], &s), JP_WRONG_LENGTH);
  CHECK_STATUS(stream_oriented_3d(SIZE_MAX / 4, &ANGULAR, TURNS[0], &s), JP_STORAGE_TOO_LARGE);
  CHECK_STATUS(stream_oriented_3d(8, &ANGULAR, TURNS[0], NULL), JP_NULL_POINTER);
  CHECK(s == NULL);

  /* Pushes on an oriented stream: an orientation is required and must be
   * usable; a refused push changes nothing. */
  CHECK_STATUS(stream_oriented_3d(4, &ANGULAR, TURNS[0], &s), JP_OK);
  CHECK_STATUS(jp_stream_push(s, SQUARE + 3, 3, NAN, NAN, &outcome, msg, sizeof msg),
               JP_WRONG_LENGTH);
  CHECK(outcome == -1 && contains(msg, "orientations"));
  CHECK_STATUS(jp_stream_push_oriented(s, SQUARE + 3, 3, nan_q, NAN, NAN, &outcome, msg,
                                       sizeof msg),
               JP_NOT_FINITE);
  CHECK(outcome == -1 && contains(msg, "orientation must be a quaternion"));
  CHECK_STATUS(jp_stream_push_oriented(s, SQUARE + 3, 3, zero_q, NAN, NAN, &outcome, msg,
                                       sizeof msg),
               JP_NOT_POSITIVE);
  CHECK_STATUS(jp_stream_push_oriented(s, SQUARE + 3, 3, NULL, NAN, NAN, &outcome, msg,
                                       sizeof msg),
               JP_NULL_POINTER);
  CHECK(contains(msg, "orientation is NULL"));
  CHECK_STATUS(jp_stream_push_oriented(s, NULL, 3, TURNS[1], NAN, NAN, &outcome, msg,
                                       sizeof msg),
               JP_NULL_POINTER);
  CHECK(contains(msg, "point"));
  CHECK_STATUS(jp_stream_push_oriented(s, SQUARE + 3, 2, TURNS[1], NAN, NAN, &outcome, msg,
                                       sizeof msg),
               JP_WRONG_LENGTH);
  CHECK_STATUS(jp_stream_push_oriented(NULL, SQUARE + 3, 3, TURNS[1], NAN, NAN, &outcome, msg,
                                       sizeof msg),
               JP_NULL_POINTER);
  CHECK(outcome == -1);
  CHECK_STATUS(jp_stream_time_to_end(s, &t), JP_OK);
  CHECK(t == 0.0); /* nothing was queued */
  CHECK_STATUS(jp_stream_push_oriented(s, SQUARE + 3, 3, TURNS[1], NAN, NAN, &outcome, msg,
                                       sizeof msg),
               JP_OK);
  CHECK(outcome == JP_PUSH_FROM_REST && msg[0] == '\0');
  CHECK_STATUS(jp_stream_orientation(NULL, q, NULL, NULL, NULL), JP_NULL_POINTER);

  /* A stream without orientations: no oriented push, no orientation. */
  CHECK_STATUS(stream_2d(4, &lim, 0.001, &plain), JP_OK);
  CHECK_STATUS(jp_stream_push_oriented(plain, PATH_5_2 + 2, 2, TURNS[1], NAN, NAN, &outcome,
                                       msg, sizeof msg),
               JP_WRONG_LENGTH);
  CHECK(contains(msg, "orientations"));
  CHECK_STATUS(jp_stream_orientation(plain, q, NULL, NULL, NULL), JP_INVALID_ARGUMENT);
  CHECK(q[0] == 7.0 && q[3] == 7.0); /* nothing written */

  /* A handle of another kind. */
  CHECK_STATUS(plan_2d(PATH_5_2, 5, &lim, 10.0, NULL, &path), JP_OK);
  CHECK_STATUS(jp_stream_orientation((const jp_stream *)path, q, NULL, NULL, NULL),
               JP_BAD_HANDLE);
  CHECK_STATUS(jp_stream_push_oriented((jp_stream *)path, SQUARE + 3, 3, TURNS[1], NAN, NAN,
                                       &outcome, msg, sizeof msg),
               JP_BAD_HANDLE);
  jp_path_free(path);
  jp_stream_free(plain);
  jp_stream_free(s);
}

/* Issue 8: taking over a moving arm at the thesis limits. The first
 * set-point is the arm's state; a push straight ahead passes the stop's end
 * (blended); the arm ends at rest at the pushed point within the limits. A
 * corner at the end of so short a stop (about 11 mm) has no room for its
 * blend: the arm stops there, and the push says so. An acceleration across
 * the velocity is planned by stopping first (design §11): a push meanwhile
 * goes from that rest point, and a stop during it keeps it. */
static void stream_moving(void) {
  jp_path_limits lim = {0};
  jp_stream *s = NULL;
  double p[2], v[2], a[2], j[2];
  const double start[2] = {10.0, 10.0}, v0[2] = {100.0, 0.0}, a0[2] = {300.0, 0.0};
  const double across[2] = {0.0, 300.0}, target[2] = {300.0, 10.0};
  const double corner[2] = {100.0, 100.0};
  jp_setpoint sp;
  int32_t outcome = -1;
  int limits_hold = 1, pieces_seen = 0;
  int32_t state = -1;
  size_t discarded = 0;
  double left = 0.0;
  lim.kind = 0;
  lim.norm = (jp_limits){259.0, 890.0, 8900.0};
  CHECK_STATUS(jp_stream_new_moving(2, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, start, v0, a0, &s,
                                    msg, sizeof msg),
               JP_OK);
  CHECK(s != NULL);
  /* On the line: no stop first, no certificate (NaN written). */
  {
    int32_t proven = -1;
    double t_in = 0.0, peak = 0.0;
    CHECK(jp_stream_take_over_proof(s, &proven, &t_in, &peak) == JP_OK);
    CHECK(proven == 0 && isnan(t_in) && isnan(peak));
    CHECK(jp_stream_take_over_proof(s, NULL, &t_in, NULL) == JP_NULL_POINTER);
    CHECK(jp_stream_take_over_proof(NULL, &proven, NULL, NULL) == JP_NULL_POINTER);
  }
  CHECK(jp_stream_next(s, p, v, a, j, 2, &sp) == JP_OK);
  CHECK(p[0] == 10.0 && p[1] == 10.0 && fabs(v[0] - 100.0) < 1e-9 && fabs(a[0] - 300.0) < 1e-6);
  CHECK_STATUS(push_2d(s, target, &outcome), JP_OK);
  CHECK(outcome == JP_PUSH_BLENDED);
  run_stream(s, 100000, 0, p, &limits_hold, &pieces_seen);
  CHECK(limits_hold && p[0] == 300.0 && p[1] == 10.0);
  jp_stream_free(s);
  s = NULL;
  CHECK_STATUS(jp_stream_new_moving(2, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, start, v0, a0, &s,
                                    msg, sizeof msg),
               JP_OK);
  CHECK(jp_stream_next(s, p, v, a, j, 2, &sp) == JP_OK);
  CHECK_STATUS(push_2d(s, corner, &outcome), JP_OK);
  CHECK(outcome == JP_PUSH_STOPS_AT_PREVIOUS);
  limits_hold = 1;
  run_stream(s, 100000, 0, p, &limits_hold, &pieces_seen);
  CHECK(limits_hold && p[0] == 100.0 && p[1] == 100.0);
  jp_stream_free(s);
  s = NULL;
  /* Across the velocity: the stream stops first (no piece of the path),
   * then goes from that rest point to the way point pushed meanwhile. */
  CHECK_STATUS(jp_stream_new_moving(2, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, start, v0, across,
                                    &s, msg, sizeof msg),
               JP_OK);
  CHECK(s != NULL);
  CHECK(jp_stream_next(s, p, v, a, j, 2, &sp) == JP_OK);
  CHECK(p[0] == 10.0 && p[1] == 10.0 && fabs(v[0] - 100.0) < 1e-9 && fabs(a[1] - 300.0) < 1e-6);
  CHECK(sp.piece_kind == JP_NO_PIECE && sp.status == JP_MOTION_MOVING);
  CHECK(jp_stream_time_to_end(s, &left) == JP_OK && left > 0.0);
  CHECK_STATUS(push_2d(s, target, &outcome), JP_OK);
  CHECK(outcome == JP_PUSH_FROM_REST);
  limits_hold = 1;
  run_stream(s, 100000, 0, p, &limits_hold, &pieces_seen);
  CHECK(limits_hold && p[0] == 300.0 && p[1] == 10.0);
  jp_stream_free(s);
  s = NULL;
  /* jp_stream_stop during that stop: already stopping, the push dropped. */
  CHECK_STATUS(jp_stream_new_moving(2, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, start, v0, across,
                                    &s, msg, sizeof msg),
               JP_OK);
  CHECK(jp_stream_next(s, p, v, a, j, 2, &sp) == JP_OK);
  CHECK_STATUS(push_2d(s, target, &outcome), JP_OK);
  CHECK(jp_stream_stop(s, &discarded) == JP_OK && discarded == 1);
  CHECK(jp_stream_status(s, &state) == JP_OK && state == JP_MOTION_STOPPING);
  limits_hold = 1;
  run_stream(s, 100000, 0, p, &limits_hold, &pieces_seen);
  CHECK(limits_hold && p[0] > 10.0 && p[1] > 10.0);
  CHECK(jp_stream_next(s, p, v, a, j, 2, &sp) == JP_OK);
  CHECK(v[0] == 0.0 && v[1] == 0.0 && a[0] == 0.0 && a[1] == 0.0);
  jp_stream_free(s);
  s = NULL;
  CHECK_STATUS(jp_stream_new_moving(2, 8, &lim, 0.001, JP_SHAPE_SINE, 10.0, start, NULL, a0, &s,
                                    msg, sizeof msg),
               JP_NULL_POINTER);
  /* Design §11, the brake back inside: at |v| = vmax = 0.1 with 4 across
   * it no stop keeps |v| within vmax (refused before); the stream brakes
   * back inside: |a| and |j| within their limits at every set-point, |v|
   * over vmax only in one stretch from the start, the pushed way point
   * reached at rest. jp_stream_take_over_proof says when |v| is back
   * within vmax (t_in, about 0.158 s) and bounds it before (peak, about
   * 0.176), and every set-point keeps both. */
  {
    const double still[2] = {0.0, 0.0}, fast[2] = {0.1, 0.0}, side[2] = {0.0, 4.0};
    const double goal[2] = {0.3, -0.2};
    int over = 0, back = 0, brake_holds = 1, proof_holds = 1;
    int32_t proven = 0;
    double t_in = 0.0, peak = 0.0;
    size_t k;
    lim.norm = (jp_limits){0.1, 5.0, 50.0};
    CHECK_STATUS(jp_stream_new_moving(2, 8, &lim, 0.001, JP_SHAPE_SINE, 0.05, still, fast, side,
                                      &s, msg, sizeof msg),
                 JP_OK);
    CHECK(s != NULL);
    CHECK(jp_stream_take_over_proof(s, &proven, &t_in, &peak) == JP_OK);
    CHECK(proven == 1 && t_in > 0.155 && t_in < 0.159 && peak > 0.175 && peak < 0.177);
    CHECK(jp_stream_next(s, p, v, a, j, 2, &sp) == JP_OK && sp.piece_kind == JP_NO_PIECE);
    CHECK_STATUS(push_2d(s, goal, &outcome), JP_OK);
    CHECK(outcome == JP_PUSH_FROM_REST);
    for (k = 0; k < 100000; ++k) {
      int outside;
      if (jp_stream_next(s, p, v, a, j, 2, &sp) != JP_OK || !within(hypot(a[0], a[1]), 5.0) ||
          !within(hypot(j[0], j[1]), 50.0)) {
        brake_holds = 0;
      }
      outside = !within(hypot(v[0], v[1]), 0.1);
      if (!within(hypot(v[0], v[1]), peak) || (sp.t >= t_in && outside)) {
        proof_holds = 0;
      }
      over |= outside;
      if (over && !outside) {
        back = 1;
      } else if (back && outside) {
        brake_holds = 0;
      }
      if (sp.status == JP_MOTION_DONE) {
        break;
      }
    }
    CHECK(brake_holds && proof_holds && over && back);
    CHECK(p[0] == 0.3 && p[1] == -0.2 && v[0] == 0.0 && v[1] == 0.0 && a[0] == 0.0 && a[1] == 0.0);
    jp_stream_free(s);
    s = NULL;
  }
}

/* Issue 8: a take-over with orientations, the translation moving along x
 * (accelerating across it: the stop first), the orientation at rest. The
 * first set-point is that state; every set-point keeps the translation and
 * angular limits; the motion ends at the pushed way point in its
 * orientation. */
static const double ZERO3[3] = {0.0, 0.0, 0.0};

static void stream_moving_oriented(void) {
  const jp_path_limits lim = norm_limits(1.0, 5.0, 50.0);
  const double start[3] = {0.0, 0.0, 0.0}, v0[3] = {0.4, 0.0, 0.0}, a0[3] = {0.0, 1.0, 0.0};
  const double goal[3] = {0.5, 0.3, 0.0};
  double p[3], v[3], a[3], j[3], q[4], w[3], dw[3], ddw[3];
  int holds = 1;
  int32_t outcome = -1;
  size_t k;
  jp_stream *s = NULL;
  jp_setpoint sp;
  CHECK_STATUS(jp_stream_new_moving_oriented(3, 8, &lim, NULL, 0.001, JP_SHAPE_SINE, 0.05, start,
                                             TURNS[0], v0, a0, ZERO3, ZERO3, &s, msg, sizeof msg),
               JP_NULL_POINTER);
  CHECK(s == NULL && contains(msg, "angular_limits"));
  CHECK_STATUS(jp_stream_new_moving_oriented(3, 8, &lim, &ANGULAR, 0.001, JP_SHAPE_SINE, 0.05,
                                             start, TURNS[0], NULL, a0, ZERO3, ZERO3, &s, msg,
                                             sizeof msg),
               JP_NULL_POINTER);
  CHECK(s == NULL && contains(msg, "start_velocity"));
  CHECK_STATUS(jp_stream_new_moving_oriented(3, 8, &lim, &ANGULAR, 0.001, JP_SHAPE_SINE, 0.05,
                                             start, TURNS[0], v0, a0, ZERO3, NULL, &s, msg,
                                             sizeof msg),
               JP_NULL_POINTER);
  CHECK(s == NULL && contains(msg, "start_angular_acceleration"));
  CHECK_STATUS(jp_stream_new_moving_oriented(3, 8, &lim, &ANGULAR, 0.001, JP_SHAPE_SINE, 0.05,
                                             start, TURNS[0], v0, a0, ZERO3, ZERO3, &s, msg,
                                             sizeof msg),
               JP_OK);
  CHECK(s != NULL);
  /* Not rotating: no angular brake, no certificate (NaN written). */
  {
    int32_t proven = -1;
    double t_in = 0.0, peak = 0.0;
    CHECK(jp_stream_take_over_angular_proof(s, &proven, &t_in, &peak) == JP_OK);
    CHECK(proven == 0 && isnan(t_in) && isnan(peak));
    CHECK(jp_stream_take_over_angular_proof(s, NULL, &t_in, NULL) == JP_NULL_POINTER);
  }
  CHECK(jp_stream_next(s, p, v, a, j, 3, &sp) == JP_OK);
  CHECK(fabs(v[0] - 0.4) < 1e-12 && fabs(a[1] - 1.0) < 1e-9);
  CHECK(jp_stream_orientation(s, q, w, dw, ddw) == JP_OK);
  CHECK(q[0] == 1.0 && q[1] == 0.0 && q[2] == 0.0 && q[3] == 0.0 && norm3(w) == 0.0);
  CHECK_STATUS(jp_stream_push_oriented(s, goal, 3, TURNS[1], NAN, NAN, &outcome, msg, sizeof msg),
               JP_OK);
  for (k = 0; k < 100000; ++k) {
    if (jp_stream_next(s, p, v, a, j, 3, &sp) != JP_OK || !within(norm3(v), 1.0) ||
        !within(norm3(a), 5.0) || !within(norm3(j), 50.0) ||
        jp_stream_orientation(s, q, w, dw, ddw) != JP_OK ||
        !within(norm3(w), ANGULAR.max_velocity) ||
        !within(norm3(dw), ANGULAR.max_acceleration) || !within(norm3(ddw), ANGULAR.max_jerk)) {
      holds = 0;
    }
    if (sp.status == JP_MOTION_DONE) {
      break;
    }
  }
  CHECK(holds && p[0] == goal[0] && p[1] == goal[1] && p[2] == goal[2]);
  CHECK(fabs(q[0] - H_) < 1e-12 && fabs(q[3] - H_) < 1e-12 && norm3(w) == 0.0);
  jp_stream_free(s);
}

/* Issue 8: a take-over of a rotating arm (design §11, "A rotating arm"):
 * ω across dω, the translation moving along x; the first set-point is that
 * state (p, v, a, ω, dω), every set-point keeps the translation and angular
 * limits with q and ω continuous, the arm is at rest before it follows the
 * pushed way point, and the motion ends there in its orientation; stop()
 * right after the take-over rests where the brake ends. */
static void stream_rotating_take_over(void) {
  const jp_path_limits lim = norm_limits(1.0, 5.0, 50.0);
  const double start[3] = {0.0, 0.0, 0.0}, v0[3] = {0.4, 0.0, 0.0}, a0[3] = {1.0, 0.0, 0.0};
  const double w0[3] = {0.8, -0.6, 0.3}, dw0[3] = {-2.0, 3.5, 1.0}, inf[3] = {INFINITY, 0, 0};
  const double goal[3] = {0.5, 0.3, 0.0};
  double p[3], v[3], a[3], j[3], q[4], w[3], dw[3], ddw[3], pq[4], pw[3], pdw[3];
  int holds = 1, rested = 0, pass;
  int32_t outcome = -1;
  size_t k, discarded = 99;
  jp_stream *s = NULL;
  jp_setpoint sp;
  CHECK_STATUS(jp_stream_new_moving_oriented(3, 8, &lim, &ANGULAR, 0.001, JP_SHAPE_SMOOTH, 0.05,
                                             start, TURNS[0], v0, a0, inf, ZERO3, &s, msg,
                                             sizeof msg),
               JP_NOT_FINITE);
  CHECK(s == NULL && contains(msg, "start_angular_velocity"));
  for (pass = 0; pass < 2; ++pass) {
    CHECK_STATUS(jp_stream_new_moving_oriented(3, 8, &lim, &ANGULAR, 0.001, JP_SHAPE_SMOOTH, 0.05,
                                               start, TURNS[0], v0, a0, w0, dw0, &s, msg,
                                               sizeof msg),
                 JP_OK);
    /* The angular brake is certified as the translation's stop is
     * (|ω| = 1.04 under 2: within it throughout). */
    {
      int32_t proven = 0;
      double t_in = -1.0, peak = 0.0;
      CHECK(jp_stream_take_over_angular_proof(s, &proven, &t_in, &peak) == JP_OK);
      CHECK(proven == 1 && t_in == 0.0 && peak >= norm3(w0) &&
            within(peak, ANGULAR.max_velocity));
    }
    if (pass == 0) {
      CHECK_STATUS(
          jp_stream_push_oriented(s, goal, 3, TURNS[1], NAN, NAN, &outcome, msg, sizeof msg),
          JP_OK);
      CHECK(outcome == JP_PUSH_FROM_REST);
    } else {
      CHECK(jp_stream_stop(s, &discarded) == JP_OK && discarded == 0);
    }
    for (k = 0; k < 100000; ++k) {
      if (jp_stream_next(s, p, v, a, j, 3, &sp) != JP_OK ||
          jp_stream_orientation(s, q, w, dw, ddw) != JP_OK) {
        holds = 0;
        break;
      }
      if (k == 0) {
        CHECK(p[0] == 0.0 && fabs(v[0] - 0.4) < 1e-12 && fabs(a[0] - 1.0) < 1e-9);
        CHECK(fabs(w[0] - 0.8) < 1e-12 && fabs(w[1] + 0.6) < 1e-12 && fabs(dw[1] - 3.5) < 1e-9);
        CHECK(q[0] == TURNS[0][0] && q[1] == TURNS[0][1]);
      } else {
        double dq = 0.0, rw = 0.0;
        size_t d;
        for (d = 0; d < 4; ++d) {
          dq += (q[d] - pq[d]) * (q[d] - pq[d]);
        }
        for (d = 0; d < 3; ++d) {
          double r = w[d] - pw[d] - 0.0005 * (dw[d] + pdw[d]);
          rw += r * r;
        }
        if (sqrt(dq) > 0.5 * ANGULAR.max_velocity * 0.001 * (1 + 1e-9) + 1e-12 ||
            sqrt(rw) > ANGULAR.max_jerk * 1e-6 / 4.0 * (1 + 1e-9) + 1e-12 * ANGULAR.max_velocity) {
          holds = 0;
        }
      }
      if (!within(norm3(v), 1.0) || !within(norm3(a), 5.0) || !within(norm3(j), 50.0) ||
          !within(norm3(w), ANGULAR.max_velocity) ||
          !within(norm3(dw), ANGULAR.max_acceleration) || !within(norm3(ddw), ANGULAR.max_jerk)) {
        holds = 0;
      }
      if (k > 0 && norm3(v) == 0.0 && norm3(a) == 0.0 && norm3(w) == 0.0) {
        rested = 1;
      }
      memcpy(pq, q, sizeof q);
      memcpy(pw, w, sizeof w);
      memcpy(pdw, dw, sizeof dw);
      if (sp.status == JP_MOTION_DONE) {
        break;
      }
    }
    CHECK(holds && rested && norm3(v) == 0.0 && norm3(w) == 0.0);
    if (pass == 0) {
      CHECK(p[0] == goal[0] && p[1] == goal[1] && p[2] == goal[2]);
      CHECK(fabs(q[0] - H_) < 1e-12 && fabs(q[3] - H_) < 1e-12);
    }
    jp_stream_free(s);
    s = NULL;
  }
}

int main(void) {
  error_names();
  segment_success();
  segment_errors();
  path_success();
  path_sampling();
  path_errors();
  stream_success();
  stream_errors();
  stream_moving();
  stream_oriented_success();
  stream_oriented_errors();
  stream_moving_oriented();
  stream_rotating_take_over();
  printf("jerkplan C ABI (%s): %d passed, %d failed\n", jp_version(), passed, failed);
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
