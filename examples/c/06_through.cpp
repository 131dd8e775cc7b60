// Example 06 (C++17): the thesis §5.2 way points passed exactly, through
// the C ABI (mirrors examples/06_through.py; design §12 and §13).
//
// The thesis's norm limits (|v| ≤ 259 mm/s, |a| ≤ 890 mm/s², |j| ≤ 8900
// mm/s³: JP_LIMITS_NORM; JP_LIMITS_PER_AXIS bounds each axis instead),
// constant-jerk. Plans the path offline (jp_through_plan: each segment
// shares the norms out between the axes) and prints its set-points at 1 kHz as CSV on stdout:
// t, x, y, vx, vy, ax, ay, jx, jy. To stderr: the way-point times and
// velocities, then the same way points streamed (jp_through_stream, each
// pushed one second before the known motion ends; each axis under the norm
// limits over √2, design §13) and when it ends.
#include <jerkplan.h>

#include <array>
#include <cstdio>
#include <memory>
#include <vector>

// -0.0 as 0.0 (x + 0.0 changes nothing else, IEEE 754).
static double z(double x) { return x + 0.0; }

namespace {

struct ThroughDeleter {
  void operator()(jp_through *p) const { jp_through_free(p); }
};
struct StreamDeleter {
  void operator()(jp_through_stream *s) const { jp_through_stream_free(s); }
};

int fail(const char *what, jp_error s, const char *msg = "") {
  std::fprintf(stderr, "%s: %s %s\n", what, jp_error_name(s), msg);
  return 1;
}

}  // namespace

int main() {
  constexpr std::size_t n = 5, dim = 2;
  const std::array<double, n * dim> points = {10, 10, 2, 80, 100, 100, 150, 50, 100, 10};
  const jp_path_limits limits = {JP_LIMITS_NORM, {259.0, 890.0, 8900.0}, nullptr, nullptr, nullptr};
  std::array<char, 256> msg{};

  jp_through *raw = nullptr;
  jp_error s = jp_through_plan(points.data(), n, dim, &limits, JP_SHAPE_CONSTANT_JERK, &raw,
                               msg.data(), msg.size());
  if (s != JP_OK) return fail("jp_through_plan", s, msg.data());
  const std::unique_ptr<jp_through, ThroughDeleter> path(raw);

  double duration = 0.0, stop = 0.0;
  jp_through_duration(path.get(), &duration);
  jp_through_stop_duration(path.get(), &stop);
  std::array<double, n> times{};
  std::array<double, n * dim> velocities{};
  std::size_t count = 0;
  if ((s = jp_through_waypoint_times(path.get(), times.data(), n, &count)) != JP_OK)
    return fail("jp_through_waypoint_times", s);
  if ((s = jp_through_waypoint_velocities(path.get(), velocities.data(), n * dim, &count)) != JP_OK)
    return fail("jp_through_waypoint_velocities", s);
  std::fprintf(stderr, "duration %.6f s (stopping at every way point %.6f s)\n", duration, stop);
  for (std::size_t i = 0; i < n; ++i)
    std::fprintf(stderr, "  way point %zu at %.6f s, velocity (%.3f, %.3f)\n", i, times[i],
                 z(velocities[i * dim]), z(velocities[i * dim + 1]));

  constexpr double period = 0.001;
  std::size_t samples = 0;
  if ((s = jp_through_sample(path.get(), period, nullptr, nullptr, nullptr, nullptr, nullptr, dim,
                             0, &samples)) != JP_OK)
    return fail("jp_through_sample", s);
  std::vector<double> t(samples), p(samples * dim), v(samples * dim), a(samples * dim),
      j(samples * dim);
  if ((s = jp_through_sample(path.get(), period, t.data(), p.data(), v.data(), a.data(), j.data(),
                             dim, samples, &samples)) != JP_OK)
    return fail("jp_through_sample", s);
  std::printf("t,x,y,vx,vy,ax,ay,jx,jy\n");
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t r = k * dim;
    std::printf("%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t[k], z(p[r]), z(p[r + 1]),
                z(v[r]), z(v[r + 1]), z(a[r]), z(a[r + 1]), z(j[r]), z(j[r + 1]));
  }

  // Streamed: each way point pushed once less than 1 s of motion is left.
  jp_through_stream *sraw = nullptr;
  if ((s = jp_through_stream_new(dim, 4, &limits, period, JP_SHAPE_CONSTANT_JERK,
                                 points.data(), &sraw, msg.data(), msg.size())) != JP_OK)
    return fail("jp_through_stream_new", s, msg.data());
  const std::unique_ptr<jp_through_stream, StreamDeleter> stream(sraw);
  std::size_t next = 1, passing = 0;
  jp_setpoint sp{};
  std::array<double, dim> q{};
  for (;;) {
    double left = 0.0;
    jp_through_stream_time_to_end(stream.get(), &left);
    if (next < n && left <= 1.0) {
      int32_t outcome = -1;
      if ((s = jp_through_stream_push(stream.get(), &points[next * dim], dim, &outcome, msg.data(),
                                      msg.size())) != JP_OK)
        return fail("jp_through_stream_push", s, msg.data());
      passing += outcome == JP_PUSH_BLENDED;
      ++next;
    }
    if ((s = jp_through_stream_next(stream.get(), q.data(), nullptr, nullptr, nullptr, dim, &sp)) !=
        JP_OK)
      return fail("jp_through_stream_next", s);
    if (next == n && sp.status == JP_MOTION_DONE) break;
  }
  std::fprintf(stderr, "streamed: %zu of %zu pushes pass the previous way point, at rest at "
               "(%g, %g) at %.3f s\n", passing, n - 1, q[0], q[1], sp.t);
  return 0;
}
