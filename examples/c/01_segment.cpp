// Example 01 (C++17): one segment through the C ABI, thesis §5.1 (mirrors
// examples/01_segment.py and crates/jerkplan/examples/01_segment.rs).
//
// 300 mm from rest to rest under vmax 444.5 mm/s, amax 2540 mm/s², jmax
// 79760 mm/s³ (the case that reaches both amax and vmax). Prints the
// duration and the control points; exits non-zero if planning fails or the
// segment does not end at rest at 300 mm.
#include <jerkplan.h>

#include <array>
#include <cstdio>
#include <memory>

namespace {

struct SegmentDeleter {
  void operator()(jp_segment *s) const { jp_segment_free(s); }
};
using SegmentPtr = std::unique_ptr<jp_segment, SegmentDeleter>;

int fail(const char *what, jp_error s, const char *msg = "") {
  std::fprintf(stderr, "%s: %s %s\n", what, jp_error_name(s), msg);
  return 1;
}

}  // namespace

int main() {
  std::array<char, 256> msg{};
  jp_segment *raw = nullptr;
  jp_error s = jp_segment_plan(0.0, 300.0, 0.0, 0.0, 0.0, jp_limits{444.5, 2540.0, 79760.0},
                                JP_SHAPE_SINE, &raw, msg.data(), msg.size());
  if (s != JP_OK) {
    return fail("jp_segment_plan", s, msg.data());
  }
  SegmentPtr seg(raw);
  double duration = 0.0;
  if ((s = jp_segment_duration(seg.get(), &duration)) != JP_OK) {
    return fail("jp_segment_duration", s);
  }
  std::array<jp_control_point, 8> cps{};
  std::size_t n = 0;
  if ((s = jp_segment_control_points(seg.get(), cps.data(), cps.size(), &n)) != JP_OK) {
    return fail("jp_segment_control_points", s);
  }
  std::printf("duration: %.9f s\n", duration);
  std::printf("control points (%zu):\n", n);
  std::printf("%12s %14s %14s %14s\n", "t [s]", "p [mm]", "v [mm/s]", "a [mm/s^2]");
  for (std::size_t k = 0; k < n; ++k) {
    std::printf("%12.9f %14.9f %14.9f %14.9f\n", cps[k].t, cps[k].p, cps[k].v, cps[k].a);
  }
  jp_state end{};
  if ((s = jp_segment_at(seg.get(), duration, &end)) != JP_OK) {
    return fail("jp_segment_at", s);
  }
  if (end.p != 300.0 || end.v != 0.0 || end.a != 0.0) {
    std::fprintf(stderr, "01_segment: does not end at rest at 300 mm\n");
    return 1;
  }
  return 0;
}
