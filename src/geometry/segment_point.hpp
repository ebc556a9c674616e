// Steiner points on input segments that are exactly representable.
//
// A point on a slanted segment a-b is rarely a pair of doubles: the ideal
// point a + t (b - a) rounds off the segment. Design notes section 4 asks
// for certified rounding; the first step is to avoid rounding altogether
// where the input allows it. For a dyadic parameter t = k / 2^s the point is
// exact whenever (b - a) is exact and a + t (b - a) fits in 53 bits, which
// holds for integer and other short-mantissa coordinates (CG:SHOP instances,
// most hand-made .poly files). Where no such t lies near the wanted one, the
// rounded point is returned and flagged, and the checker's documented
// boundary tolerance (check/checker.cpp) applies to it.
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <cmath>

namespace nicemesh::geometry {

struct SegmentPoint {
  Point p;
  double t = 0;        // the parameter used
  bool exact = false;  // p == a + t (b - a) exactly (so p lies on the segment)
};

namespace detail_segment_point {

// x + y computed exactly? (error-free transformation: the rounding error of
// the sum is zero)
inline bool sum_is_exact(double x, double y, double s) {
  const double bv = s - x;
  const double av = s - bv;
  return (x - av) + (y - bv) == 0;
}

}  // namespace detail_segment_point

// The point a + t (b - a) for a dyadic t within max_shift of t_wanted (and
// inside [0, 1]), exactly representable when possible.
inline SegmentPoint point_on_segment(const Point& a, const Point& b, double t_wanted, double max_shift) {
  using detail_segment_point::sum_is_exact;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const bool diff_exact = sum_is_exact(b.x, -a.x, dx) && sum_is_exact(b.y, -a.y, dy);
  if (diff_exact && max_shift > 0) {
    int s = 1;
    while (s < 60 && std::ldexp(1.0, -s) > max_shift) ++s;
    for (int bits = s; bits <= s + 4 && bits < 62; ++bits) {
      const double scale = std::ldexp(1.0, bits);
      const double k0 = std::nearbyint(t_wanted * scale);
      for (double dk : {0.0, 1.0, -1.0}) {
        const double t = (k0 + dk) / scale;
        if (t <= 0 || t >= 1 || std::fabs(t - t_wanted) > max_shift) continue;
        const double px = t * dx, py = t * dy;
        if (std::fma(t, dx, -px) != 0 || std::fma(t, dy, -py) != 0) continue;
        const double x = a.x + px, y = a.y + py;
        if (!sum_is_exact(a.x, px, x) || !sum_is_exact(a.y, py, y)) continue;
        return {{x, y}, t, true};
      }
    }
  }
  const double t = t_wanted;
  return {{a.x + t * dx, a.y + t * dy}, t, false};
}

}  // namespace nicemesh::geometry
