// The triangulation of an interior cell (design notes section 2,
// "Interior"): a square whose sides carry any subset of their midpoints
// (hanging vertices of the balanced tree, or staircase midpoints that a band
// used).
//
// The design notes fan such a square from its centre (4 + m triangles for m
// midpoints, all 45-45-90). These templates use the fewest triangles that
// keep every angle non-obtuse and at least atan(1/2) = 26.57 degrees, the
// smallest angle of the quadtree's 1:2 right triangles, which the bands
// already have (rect_band's columns, most general bands): 2, 3, 4, 5 and 6
// triangles for 0 to 4 midpoints instead of 2, 5, 6, 7 and 8. Every corner
// and midpoint is a vertex of some triangle and no other point is used, so
// neighbouring cells conform exactly as with the fan. With four midpoints
// every angle is 45 or 90 degrees.
//
//   one midpoint M on a side: the fan from M to the far corners (a 53-63-63
//     triangle between two right triangles of 26.57 degrees);
//   two around a corner: the corner's right isosceles triangle, two right
//     triangles at the other corners and a 37-72-72 one;
//   two on opposite sides: the two half cells, each cut by a diagonal;
//   three: the half cell without a midpoint cut by a diagonal, the other
//     half's two corner triangles and the right isosceles triangle between
//     its three midpoints;
//   four: the four corner triangles and the inner square cut in two.
//
// The assembly (mesh/assemble.cpp) also gives the four-midpoint template to
// a block of four sibling interior leaves none of which has a midpoint: the
// block's side midpoints are the children's corners, so its six triangles
// replace their eight on the same points.
#pragma once

#include <array>
#include <cstdint>
#include <span>

namespace nicemesh::regions {

// Local point numbers of a cell: corners 0 to 3 counter-clockwise from the
// lower left (Quadtree::corner), then the side midpoints 4 + s for side s
// (quadtree::Side: bottom, right, top, left; side s runs from corner s to
// corner s + 1), and the centre (used by the fans only).
constexpr int kSideMidpoint = 4;
constexpr int kCentre = 8;
// The midpoint set of all four sides (the blocks of the assembly).
constexpr unsigned kEveryMidpoint = 0b1111;

// The triangles (counter-clockwise, local point numbers) of a cell whose
// side s has its midpoint where bit s of `midpoints` is set (0 to 15): the
// templates above, or with `fan` the design notes' fan from the centre
// (Options::interior_fans; two triangles where there is no midpoint).
std::span<const std::array<std::uint8_t, 3>> interior_cell_triangles(unsigned midpoints, bool fan = false);

}  // namespace nicemesh::regions
