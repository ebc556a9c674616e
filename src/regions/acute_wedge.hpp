// The isosceles cut at an acute input vertex (paper section 6.1), meshed by
// nested strips (CONSTRUCTIONS.md section 2).
//
// Frame: v at the origin, AB horizontal on the line y = H above it, the legs
// x = -tau_l y and x = tau_r y (tau_l = tau_r = tan(theta / 2) for an exact
// isosceles cut; the frame follows AB, so the rounding of A and B only makes
// the two differ). The points the rest of the mesh puts on AB form the first
// "far" line. While the far line has n > 1 intervals, a strip of height h is
// cut off below it: the near line y_n = y_f - h gets n points, its two ends
// on the legs, and the strip is triangulated by the strip rule
// (CONSTRUCTIONS.md section 0): (f_k, f_k+1, t_k) for k < n and
// (t_k, t_k+1, f_k+1) for k < n - 1. A triangle with base on one line and
// apex on the other, the apex's foot at distances p, q from the base ends,
// is non-obtuse iff p >= 0, q >= 0 and p q <= h^2. The near line then
// becomes the far line. The last line has one interval and closes with the
// single triangle (v, t_0, t_1), angles theta, 90 - theta/2, 90 - theta/2:
// the input angle is never split. With m intervals on AB that makes
// 1 + sum_{n=2..m} (2n - 1) = m^2 triangles, whatever theta.
//
// Choosing a strip: heights h on a geometric grid of the far spacing plus
// the critical height (slightly lowered) beyond which t_0 passes under f_1
// (or t_n-1 under f_n-1), times interior placements blending a uniform
// spread with the far intervals' midpoints. Candidates are ranked by the
// worse of their own smallest angle and that of the best next strip below
// them (one strip of lookahead: choosing greedily lets uneven end gaps grow
// from strip to strip, 26 degrees instead of 34 at small theta, m = 8).
// Cotangents rank the candidates; the chosen strip must pass the exact
// test (geometry::nice_triangle) on its final doubles, else the next one
// is tried. Where no blended strip passes (uneven band points on AB), the
// chain plans are tried: at each height, the interior near points chosen
// by dynamic programming along the strip among 64 positions per far
// interval, maximizing the strip's smallest angle; once used, they go
// first for the rest of the wedge. Planning keeps right angles 1e-7 of h
// away from obtuse.
//
// Graded wedges: parallel strips fit the band's points on AB only where
// they are about evenly spaced (one height for a short and a long interval
// holds the angles for a length ratio of about 8 at 20 degrees, less at the
// ends). Where the nested strips keep less than 30 degrees, the wedge is
// also built with a first strip whose near line is tilted, from a leg point
// at depth 0.25 to 4 times the end interval on one leg to one on the other
// (a grid), shallow under short intervals and deep under long ones: its
// interior near points chosen by dynamic programming along the strip (the
// strip's smallest angle, with the near line's corners at the legs), then
// spread as evenly as a strip within min(30 degrees, that angle) allows;
// the nested strips mesh the rest below it, or, where they keep less than
// 30 degrees, another tilted strip (up to three). The better wedge is kept.
#pragma once

#include <array>
#include <nicemesh/nicemesh.hpp>
#include <vector>

namespace nicemesh::regions {

struct AcuteWedge {
  std::vector<std::array<Point, 3>> triangles;  // counter-clockwise, tile the triangle v A B exactly
  double min_angle_off_apex = -1;               // smallest angle at any corner except the apex v (-1: failed)
  bool exact_on_legs = true;  // every point put on the legs vA, vB is exactly on the segment
  bool graded = false;        // the first strip's near line is tilted (graded wedge, below)
};

// Triangulates the triangle (v, A, B), A = ab.front(), B = ab.back(), where
// |vA| = |vB| up to the rounding of A and B and the angle AvB is acute
// (checked exactly; otherwise the result is failed, with no triangles).
// `ab` lists every point the rest of the mesh puts on segment AB, in order
// from A to B; all are used and none is added on AB. Either orientation of
// (v, A, B) is accepted (the construction is mirror-symmetric); the output
// triangles are always counter-clockwise. For a domain boundary oriented
// counter-clockwise (domain on the left), A on the incoming edge and B on
// the outgoing edge make (v, A, B) clockwise.
//
// Points on the legs vA and vB come from geometry::point_on_segment(v, A or
// B, ...): exactly on the leg when the coordinates allow it (integer and
// other short-mantissa inputs), else rounded and exact_on_legs = false.
// Every triangle is counter-clockwise and non-obtuse exactly on its double
// coordinates; exactly one triangle touches v and its angle at v is AvB.
// A failed result (min_angle_off_apex = -1, no triangles) means no strip
// passed the exact test; the census (acute_wedge_test.cpp) has none.
AcuteWedge acute_vertex_wedge(const Point& v, const std::vector<Point>& ab);

// The nested strips alone, without the graded alternative (for the census,
// which compares the two).
AcuteWedge nested_strip_wedge(const Point& v, const std::vector<Point>& ab);

}  // namespace nicemesh::regions
