// Example 03 (C++17): the thesis §5.2 path streamed to a 1 kHz controller
// through the C ABI, with the way points arriving late (mirrors
// examples/03_stream.py).
//
// A simulated control loop calls jp_stream_next once per millisecond. The
// way points (10,10), (2,80), (100,100), (150,50), (100,10) are not known
// in advance: each is pushed only when the arm is within `lead` seconds of
// the end of the motion known so far (default 0.05 s; the first argument
// overrides it). With 50 ms left the arm is already in its last
// deceleration, so it stops at each way point before going on; with a
// lead of a second or so the pushes come in time to blend.
//
// vmax 259 mm/s, amax 890 mm/s², jmax 8900 mm/s³ on the norms, tightness
// 10 mm. stdout: the set-points as CSV (t, p0, p1, v0, v1, a0, a1, j0,
// j1). stderr: one summary line. Exits non-zero if a set-point exceeds a
// limit by more than 1e-9 relative, or the arm does not end at rest at
// (100, 10).
#include <jerkplan.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

// -0.0 as 0.0 (x + 0.0 changes nothing else, IEEE 754): the CSV shows no
// "-0" for a rest reached from a negative velocity.
static double z(double x) { return x + 0.0; }

namespace {

// The library owns the handle; unique_ptr frees it.
struct StreamDeleter {
  void operator()(jp_stream *s) const { jp_stream_free(s); }
};
using StreamPtr = std::unique_ptr<jp_stream, StreamDeleter>;

int fail(const char *what, jp_error s, const char *msg = "") {
  std::fprintf(stderr, "%s: %s %s\n", what, jp_error_name(s), msg);
  return 2;
}

template <std::size_t N>
double norm(const std::array<double, N> &x) {
  double sum = 0.0;
  for (double e : x) {
    sum += e * e;
  }
  return std::sqrt(sum);
}

}  // namespace

int main(int argc, char **argv) {
  double lead = 0.05;
  if (argc > 1) {
    char *end = nullptr;
    lead = std::strtod(argv[1], &end);
    if (end == argv[1] || *end != '\0' || !std::isfinite(lead) || lead < 0.0) {
      std::fprintf(stderr, "usage: %s [lead seconds >= 0]\n", argv[0]);
      return 2;
    }
  }

  constexpr std::size_t n = 5, dim = 2, capacity = 8;
  constexpr double vmax = 259.0, amax = 890.0, jmax = 8900.0, tightness = 10.0, dt = 0.001;
  constexpr double slack = 1.0 + 1e-9;  // design §7: limits hold to 1e-9 relative
  const std::array<double, n * dim> points = {10, 10, 2, 80, 100, 100, 150, 50, 100, 10};
  jp_path_limits limits{};
  limits.kind = JP_LIMITS_NORM;
  limits.norm = jp_limits{vmax, amax, jmax};

  std::array<char, 256> msg{};
  jp_stream *raw = nullptr;
  jp_error s = jp_stream_new(dim, capacity, &limits, dt, JP_SHAPE_SINE, tightness,
                              points.data(), &raw, msg.data(), msg.size());
  if (s != JP_OK) {
    return fail("jp_stream_new", s, msg.data());
  }
  const StreamPtr stream(raw);

  // Pushes by outcome, indexed by jp_push_outcome.
  std::array<long, 5> outcomes{};
  std::array<double, 3> worst{};  // |v|/vmax, |a|/amax, |j|/jmax
  std::array<double, dim> p{}, v{}, a{}, j{};
  jp_setpoint sp{};
  std::size_t next = 1;  // the next way point to send
  long setpoints = 0;
  bool within_limits = true;

  std::printf("t,p0,p1,v0,v1,a0,a1,j0,j1\n");
  // The controller: one set-point per tick. An hour of ticks at most.
  for (long k = 0; k < 3600000; ++k) {
    double left = 0.0;
    if ((s = jp_stream_time_to_end(stream.get(), &left)) != JP_OK) {
      return fail("jp_stream_time_to_end", s);
    }
    if (next < n && left <= lead) {
      int32_t outcome = -1;
      s = jp_stream_push(stream.get(), &points[next * dim], dim, NAN, NAN, &outcome, msg.data(),
                         msg.size());
      if (s != JP_OK) {
        return fail("jp_stream_push", s, msg.data());
      }
      if (outcome >= 0 && outcome < static_cast<int32_t>(outcomes.size())) {
        ++outcomes[static_cast<std::size_t>(outcome)];
      }
      ++next;
    }
    s = jp_stream_next(stream.get(), p.data(), v.data(), a.data(), j.data(), dim, &sp);
    if (s != JP_OK) {
      return fail("jp_stream_next", s);
    }
    ++setpoints;
    std::printf("%.3f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", sp.t, z(p[0]), z(p[1]), z(v[0]),
                z(v[1]), z(a[0]), z(a[1]), z(j[0]), z(j[1]));
    const std::array<double, 3> ratio = {norm(v) / vmax, norm(a) / amax, norm(j) / jmax};
    for (std::size_t i = 0; i < ratio.size(); ++i) {
      worst[i] = std::fmax(worst[i], ratio[i]);
      // A NaN fails this test too.
      if (!(ratio[i] <= slack)) {
        within_limits = false;
      }
    }
    if (next == n && sp.status == JP_MOTION_DONE) {
      break;
    }
  }

  const double *goal = &points[(n - 1) * dim];
  const bool at_rest = sp.status == JP_MOTION_DONE && p[0] == goal[0] && p[1] == goal[1] &&
                       norm(v) == 0.0 && norm(a) == 0.0;
  std::fprintf(stderr,
               "03_stream: lead %g s, %ld set-points; pushes: %ld from rest, %ld blended, %ld "
               "stop (decelerating), %ld stop (cannot reach blend), %ld stop (as planned); "
               "worst |v|/vmax %.9f, "
               "|a|/amax %.9f, |j|/jmax %.9f; final (%.9g, %.9g)%s\n",
               lead, setpoints, outcomes[JP_PUSH_FROM_REST], outcomes[JP_PUSH_BLENDED],
               outcomes[JP_PUSH_STOPS_AT_PREVIOUS_DECELERATING],
               outcomes[JP_PUSH_STOPS_AT_PREVIOUS_CANNOT_REACH_BLEND],
               outcomes[JP_PUSH_STOPS_AT_PREVIOUS], worst[0], worst[1],
               worst[2], p[0], p[1], at_rest ? " at rest" : " NOT AT REST");
  if (!within_limits) {
    std::fprintf(stderr, "03_stream: a set-point exceeds a limit by more than 1e-9 relative\n");
  }
  return within_limits && at_rest ? 0 : 1;
}
