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

#include <cmath>
#include <nicemesh/nicemesh.hpp>

#include "geometry/predicates.hpp"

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

// The double n steps of one ulp above v (below for n < 0).
inline double ulps_away(double v, int n) {
  for (; n > 0; --n) v = std::nextafter(v, INFINITY);
  for (; n < 0; ++n) v = std::nextafter(v, -INFINITY);
  return v;
}

// p (a rounded point on or next to the line a b) itself if it lies on that
// line or strictly on the `side` of it (+1 left of a -> b, -1 right),
// else the nearest double within 3 ulps of p in each coordinate that does
// and lies within `delta` of the line, strictly between the perpendiculars
// at a and b (exact tests). p if there is none.
//
// For the legs of an acute vertex v: a leg point on or outside its leg's
// line turns the ray from v outward, so the angle at v is not below the
// input angle (G3 asks for min(c, input angle) there; a point rounded into
// the domain takes about ulp / |v p| radians off it, over 1e-7 degrees at
// an offset of 1e6 with legs of 1e-3).
inline Point round_to_side(const Point& p, const Point& a, const Point& b, int side, double delta) {
  auto qualifies = [&](const Point& q) {
    const int o = orient2d(a, b, q);
    return o == 0 || o == side;
  };
  if (qualifies(p)) return p;
  Point best = p;
  int best_d = 1 << 30;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j) {
      const int d = i * i + j * j;
      if (d >= best_d) continue;
      const Point q{ulps_away(p.x, i), ulps_away(p.y, j)};
      if (qualifies(q) && within_distance_of_segment(q, a, b, delta)) {
        best = q;
        best_d = d;
      }
    }
  return best;
}

}  // namespace nicemesh::geometry
