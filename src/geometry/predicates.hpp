// Exact geometric predicates on double coordinates.
//
// Every decision that can change topology (which side, inside or out, obtuse
// or not) goes through these. Each one evaluates in double with a forward
// error bound first; when the sign is not certain, exact shortcuts (a zero
// coordinate difference), an error-free evaluation (dyadic points with few
// significant bits, the quadtree's), floating-point expansions, and GMP out
// of the expansions' range decide in turn, so the answer is always the exact
// sign of the expression on the given doubles.
#pragma once

#include <nicemesh/nicemesh.hpp>

namespace nicemesh::geometry {

// Sign of the signed area of (a, b, c): +1 counter-clockwise, -1 clockwise,
// 0 collinear.
int orient2d(const Point& a, const Point& b, const Point& c);

// Sign of the dot product (a - o) . (b - o). The angle a-o-b is obtuse iff
// this is -1, a right angle iff 0.
int dot_sign(const Point& o, const Point& a, const Point& b);

// G2's tolerance where rounding prevents an exact right angle (issue 3,
// design notes G2): an angle may exceed 90 degrees by at most this much.
// Rectilinear constructions and points the engine can place exactly keep
// every angle exactly <= 90; a perpendicular foot on a slanted segment is
// rarely a pair of doubles, and rounding it tips the right angle by about
// one ulp over the cell size, far below this bound.
constexpr double kRightAngleToleranceDeg = 1e-7;

// True iff the angle a-o-b exceeds 90 degrees by more than the tolerance,
// i.e. (a - o) . (b - o) < -sin(tol) |a - o| |b - o| (decided exactly, with
// sin^2(tol) rounded down so that the test never accepts more than the
// tolerance).
bool obtuse_beyond_tolerance(const Point& o, const Point& a, const Point& b);

// One ulp of the largest coordinate magnitude of a and b (a power of two, so
// exact): the scale of the rounding of points computed on segment a b.
double largest_ulp(const Point& a, const Point& b);

// True iff p lies strictly between the perpendiculars to segment a b at a
// and at b, and within distance delta of the line a b (exact: cross(b - a,
// p - a)^2 <= delta^2 |b - a|^2 in rationals). The checker's boundary
// tolerance for rounded Steiner points (check/checker.cpp).
bool within_distance_of_segment(const Point& p, const Point& a, const Point& b, double delta);

// Sign of (a - b) . (c - d): general form of dot_sign.
int dot_sign4(const Point& a, const Point& b, const Point& c, const Point& d);

// Compare |a - b|^2 with |c - d|^2 exactly: -1, 0, +1.
int compare_squared_distance(const Point& a, const Point& b, const Point& c, const Point& d);

// True iff p lies on the closed segment [a, b] (exact).
bool on_segment(const Point& p, const Point& a, const Point& b);

// How two closed segments meet (exact).
enum class SegmentRelation {
  disjoint,  // no common point
  cross,     // proper crossing at one interior point of both
  touch,     // one common point that is an endpoint of at least one
  overlap,   // collinear with a common part of positive length
};
SegmentRelation segment_relation(const Point& a, const Point& b, const Point& c, const Point& d);

// Angle a-o-b in degrees (floating point, for reports).
double angle_deg(const Point& o, const Point& a, const Point& b);

}  // namespace nicemesh::geometry
