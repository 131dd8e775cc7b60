// Example 02 (C++17): the thesis §5.2 path through the C ABI (mirrors
// examples/02_path.py).
//
// Five way points in the plane, vmax 259 mm/s, amax 890 mm/s², jmax
// 8900 mm/s³ on the norms, tightness 10 mm. Prints the set-points at 1 kHz
// as CSV on stdout: t, x, y, vx, vy, ax, ay, jx, jy (the last row at the
// final instant exactly); the pieces and the way-point speeds go to stderr.
#include <jerkplan.h>

#include <array>
#include <cstdio>
#include <memory>
#include <vector>

// -0.0 as 0.0 (x + 0.0 changes nothing else, IEEE 754): the CSV shows no
// "-0" for a rest reached from a negative velocity.
static double z(double x) { return x + 0.0; }

namespace {

// The library owns the handle; unique_ptr frees it.
struct PathDeleter {
  void operator()(jp_path *p) const { jp_path_free(p); }
};
using PathPtr = std::unique_ptr<jp_path, PathDeleter>;

int fail(const char *what, jp_error s, const char *msg = "") {
  std::fprintf(stderr, "%s: %s %s\n", what, jp_error_name(s), msg);
  return 1;
}

}  // namespace

int main() {
  constexpr std::size_t n = 5, dim = 2;
  const std::array<double, n * dim> points = {10, 10, 2, 80, 100, 100, 150, 50, 100, 10};
  jp_path_limits limits{};
  limits.kind = JP_LIMITS_NORM;
  limits.norm = jp_limits{259.0, 890.0, 8900.0};

  std::array<char, 256> msg{};
  jp_path *raw = nullptr;
  jp_error s = jp_path_plan(points.data(), n, dim, &limits, 10.0, nullptr, nullptr,
                             JP_SHAPE_SINE, nullptr, nullptr, &raw, msg.data(), msg.size());
  if (s != JP_OK) {
    return fail("jp_path_plan", s, msg.data());
  }
  const PathPtr path(raw);

  double duration = 0.0;
  if ((s = jp_path_duration(path.get(), &duration)) != JP_OK) {
    return fail("jp_path_duration", s);
  }
  std::array<jp_path_piece, 2 * n> pieces{};
  std::size_t count = 0;
  if ((s = jp_path_pieces(path.get(), pieces.data(), pieces.size(), &count)) != JP_OK) {
    return fail("jp_path_pieces", s);
  }
  std::fprintf(stderr, "duration %.6f s, %zu pieces\n", duration, count);
  for (std::size_t i = 0; i < count; ++i) {
    const jp_path_piece &q = pieces[i];
    std::fprintf(stderr, "  %-5s way point %zu  %.6f .. %.6f s\n",
                 q.kind == JP_PIECE_BLEND ? "blend" : "line", q.waypoint, q.start, q.end);
  }
  for (std::size_t i = 0; i < n; ++i) {
    jp_waypoint_info info{};
    if ((s = jp_path_waypoint_info(path.get(), i, &info)) != JP_OK) {
      return fail("jp_path_waypoint_info", s);
    }
    std::fprintf(stderr, "  way point %zu: tightness %g, speed %.6f\n", i,
                 info.effective_tightness, info.speed);
  }

  // 1 kHz, by the core's sampling rule (t = k·period, then the final
  // instant): a count query, then one call fills the caller's arrays.
  constexpr double period = 0.001;
  std::size_t samples = 0;
  if ((s = jp_path_sample(path.get(), period, nullptr, nullptr, nullptr, nullptr, nullptr, dim,
                          0, &samples)) != JP_OK) {
    return fail("jp_path_sample", s);
  }
  std::vector<double> t(samples), p(samples * dim), v(samples * dim), a(samples * dim),
      j(samples * dim);
  if ((s = jp_path_sample(path.get(), period, t.data(), p.data(), v.data(), a.data(), j.data(),
                          dim, samples, &samples)) != JP_OK) {
    return fail("jp_path_sample", s);
  }
  std::printf("t,x,y,vx,vy,ax,ay,jx,jy\n");
  for (std::size_t k = 0; k < samples; ++k) {
    const std::size_t r = k * dim;
    std::printf("%.6f,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", t[k], z(p[r]), z(p[r + 1]),
                z(v[r]), z(v[r + 1]), z(a[r]), z(a[r + 1]), z(j[r]), z(j[r + 1]));
  }
  return 0;
}
