// The boundary band of a rectilinear ring, by construction (paper sections 4
// and 6.2 for axis-parallel edges).
//
// The band between an edge and its staircase is cut by the perpendiculars
// through the staircase points into *columns*: a column of width w (the band
// leaf size there) and depth d in [w/2, 3w/2) (the classifier's clearance
// rule) is split by a diagonal, smallest angle atan(1/2) = 26.57 degrees at
// the extreme depths. Where the cell size changes along the edge the
// staircase has a *step* (of w/2 or w, between columns of widths w and w/2);
// the deeper column beside it, with the step on its side, is a *transition
// region*. At every input vertex the *vertex region*: at a convex vertex the
// corner rectangle between the vertex and the staircase corner, at a reflex
// vertex the 2g x 2g block of grid cells at the staircase corner minus the
// quadrant outside the domain, at a straight vertex the two columns around
// it. Transition and vertex regions are triangulated by the exact local
// search of local_region.hpp; the configuration census (rect_band_test.cpp)
// sweeps every one of them over its parameters and measures its worst angle.
//
// Regions and columns share their sides. A side may carry its midpoint: a
// column of depth >= its width takes one (three or four right triangles,
// smallest angle atan(d/2w) >= 26.57), a shallower one by splitting itself in
// two at the staircase midpoint above; between two regions the midpoint is
// used if either needs it (transition regions are asked first).
//
// The construction reads the classifier's staircase, checks that its corners
// are the ring's corners offset into the domain and that its steps fit the
// cases above, and throws MeshingError with the place where they do not.
#pragma once

#include "quadtree/refine.hpp"
#include "regions/band.hpp"
#include "regions/classify.hpp"
#include "regions/local_region.hpp"

namespace nicemesh::regions {

// The midpoint of a side a region shares with a neighbour: not offered,
// offered (the region may use it), or required (the neighbour uses it).
enum class SideMidpoint : std::uint8_t { none, optional, mandatory };

// A vertex region in world coordinates. Directions are unit axis vectors.
struct VertexFrame {
  Point v;       // the input vertex
  Point s;       // the staircase corner: v + d_in * n_in + d_out * n_out
  Point t_in;    // direction of the edge ending at v (domain on its left)
  Point t_out;   // direction of the edge starting at v
  double g = 0;  // band cell size
  // The midpoints of the sides shared with the neighbour on the incoming
  // edge / the outgoing edge (a column of depth >= its width takes one).
  SideMidpoint in_side = SideMidpoint::none;
  SideMidpoint out_side = SideMidpoint::none;
};

// Which side of a region boundary a vertex starts.
enum class RegionSide : std::uint8_t { in_edge, out_edge, in_column, out_column, staircase };

struct VertexRegion {
  LocalRegion region;
  std::vector<RegionSide> side;  // per boundary vertex: the side from it to the next
  std::int64_t in_mid = -1, out_mid = -1;  // boundary index of the side midpoints, if offered
};

// The region at a convex (90 degree) vertex: the corner rectangle.
VertexRegion convex_vertex_rectangle(const VertexFrame& f);
// The region at a reflex (270 degree) vertex: the 2g x 2g block at the
// staircase corner minus the outside quadrant. `stair` lists the staircase
// points on the block's two grid sides from the far end of the outgoing
// side, through the corner, to the far end of the incoming side, with the
// optional ones (interior-cell side midpoints) flagged.
VertexRegion reflex_vertex_block(const VertexFrame& f, const std::vector<RegionVertex>& stair);

// The region at a straight (180 degree) vertex: the two columns around it.
// `stair` lists their staircase points from the far end on the outgoing side
// to the far end on the incoming side (f.s is not used).
VertexRegion straight_vertex_block(const VertexFrame& f, const std::vector<RegionVertex>& stair);

// The region around a step of the staircase (where the band's cell size
// changes along an edge): the columns on both sides of one or more steps.
// `stair` lists the staircase from the top of its first column to the top
// of its last, in staircase order (ring direction t), optional points
// flagged; `base` is along(ring line, left normal of t).
VertexRegion transition_block(const Point& t, double base, const std::vector<RegionVertex>& stair,
                              SideMidpoint left, SideMidpoint right);

// The smallest angle the vertex regions must reach (else the search goes on
// to interior points).
constexpr double kVertexRegionGoodEnough = 26.5;

// Triangulates the band of a rectilinear ring. Throws MeshingError with the
// location if the staircase is not the offset ring, or a vertex region has
// no non-obtuse triangulation.
BandResult rectilinear_band(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs);

}  // namespace nicemesh::regions
