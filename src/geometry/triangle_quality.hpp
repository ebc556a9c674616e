// Quality of a candidate triangle, for the constructions that choose among
// several: exact orientation and right-angle tests, floating-point angles
// only for ranking.
#pragma once

#include <algorithm>

#include "geometry/predicates.hpp"

namespace nicemesh::geometry {

// How a construction's right angles are judged: exactly (<= 90 degrees on
// the doubles), or within G2's rounding tolerance (kRightAngleToleranceDeg),
// for constructions whose perpendicular feet on slanted segments cannot be
// represented exactly.
enum class RightAngles { exact, within_tolerance };

// Is (a, b, c) counter-clockwise with no obtuse angle? (exact)
inline bool nice_triangle(const Point& a, const Point& b, const Point& c,
                          RightAngles mode = RightAngles::exact) {
  if (orient2d(a, b, c) <= 0) return false;
  if (mode == RightAngles::exact)
    return dot_sign(a, b, c) >= 0 && dot_sign(b, c, a) >= 0 && dot_sign(c, a, b) >= 0;
  return !obtuse_beyond_tolerance(a, b, c) && !obtuse_beyond_tolerance(b, c, a) &&
         !obtuse_beyond_tolerance(c, a, b);
}

// Smallest angle (degrees, floating point) of (a, b, c), the corner `skip`
// (0, 1, 2 for a, b, c; -1: none) left out. No orientation or right-angle
// test.
inline double min_angle_deg(const Point& a, const Point& b, const Point& c, int skip = -1) {
  const double x = angle_deg(a, b, c), y = angle_deg(b, c, a);
  const double angles[3] = {x, y, 180.0 - x - y};
  double m = 180;
  for (int i = 0; i < 3; ++i)
    if (i != skip) m = std::min(m, angles[i]);
  return m;
}

// The squared sine of the smallest angle of (a, b, c), the corner `skip`
// left out (floating point, no orientation or right-angle test; 0 for a
// triangle with a repeated point or side lengths whose fourth powers
// overflow). Where every counted angle is at most 90
// degrees it orders triangles as min_angle_deg does: sin^2 grows on
// [0, 90]. At a corner with legs u, v, sin^2 = (u x v)^2 / (|u|^2 |v|^2),
// and u x v is the same at the three corners, so the smallest counted
// angle is the one with the largest product of squared legs.
inline double min_angle_sin2(const Point& a, const Point& b, const Point& c, int skip = -1) {
  const double abx = b.x - a.x, aby = b.y - a.y, acx = c.x - a.x, acy = c.y - a.y, bcx = c.x - b.x,
               bcy = c.y - b.y;
  const double ab2 = abx * abx + aby * aby, ac2 = acx * acx + acy * acy, bc2 = bcx * bcx + bcy * bcy;
  const double legs[3] = {ab2 * ac2, ab2 * bc2, ac2 * bc2};  // at a, b, c
  double most = 0;
  for (int i = 0; i < 3; ++i)
    if (i != skip) most = std::max(most, legs[i]);
  if (!(most > 0)) return 0;
  const double cross = abx * acy - aby * acx;
  const double sin2 = cross * cross / most;
  return sin2 >= 0 ? std::min(sin2, 1.0) : 0;  // 0 where the products overflow (NaN)
}

// Smallest angle (degrees) of (a, b, c) if it is counter-clockwise and has no
// obtuse angle (both exact; right angles judged by `mode`), else -1. `skip` (0, 1, 2 for a, b, c) names a
// corner whose angle does not count, e.g. an input angle kept whole (G3
// bounds it by the input angle itself).
inline double nice_min_angle(const Point& a, const Point& b, const Point& c, int skip = -1,
                             RightAngles mode = RightAngles::exact) {
  if (!nice_triangle(a, b, c, mode)) return -1;
  return min_angle_deg(a, b, c, skip);
}

}  // namespace nicemesh::geometry
