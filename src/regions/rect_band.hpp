// The boundary band of a rectilinear ring, by construction (paper sections 4
// and 6.2 for axis-parallel edges):
//
//  * every edge e has a band of constant depth d_e in [g/2, 3g/2): the
//    distance from the edge to its staircase line (g = the band's cell size);
//    the staircase is the ring offset by these depths;
//  * at a convex vertex the *corner rectangle* between the vertex and the
//    staircase corner, at a reflex vertex the *reflex block*: the 2g x 2g
//    block of grid cells at the staircase corner, minus the quadrant outside
//    the domain. Both are vertex regions, triangulated by the local search of
//    local_region.hpp (the census in rect_band_test.cpp measures them);
//  * between the vertex regions, *columns*: the g x d_e rectangles between
//    the edge and one staircase step, split by a diagonal (smallest angle
//    atan(1/2) = 26.57 degrees at the extreme depths). A column of depth >= g
//    also takes the midpoint of a side that a vertex region asks for (three
//    or four right triangles, smallest angle atan(d/2g) >= 26.57).
//
// The band of one ring has one cell size (classify.cpp, uniform bands).
// The construction first checks that the classifier's staircase is exactly
// the offset ring it assumes, and throws MeshingError (with the place) where
// it is not.
#pragma once

#include "quadtree/refine.hpp"
#include "regions/band.hpp"
#include "regions/classify.hpp"
#include "regions/local_region.hpp"

namespace nicemesh::regions {

// A vertex region in world coordinates. Directions are unit axis vectors.
struct VertexFrame {
  Point v;       // the input vertex
  Point s;       // the staircase corner: v + d_in * n_in + d_out * n_out
  Point t_in;    // direction of the edge ending at v (domain on its left)
  Point t_out;   // direction of the edge starting at v
  double g = 0;  // band cell size
  // Optional points the neighbours accept: the midpoint of the side shared
  // with the last column of the incoming edge / the first column of the
  // outgoing edge (columns of depth >= g accept one).
  bool in_column_takes_midpoint = false;
  bool out_column_takes_midpoint = false;
};

// Which side of a region boundary a vertex starts.
enum class RegionSide : std::uint8_t { in_edge, out_edge, in_column, out_column, staircase };

struct VertexRegion {
  LocalRegion region;
  std::vector<RegionSide> side;  // per boundary vertex: the side from it to the next
  Point in_end, out_end;         // where the region ends on the incoming / outgoing edge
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

// The smallest angle the vertex regions must reach (else the search goes on
// to interior points).
constexpr double kVertexRegionGoodEnough = 30.0;

// Triangulates the band of a rectilinear ring. Throws MeshingError with the
// location if the staircase is not the offset ring, or a vertex region has
// no non-obtuse triangulation.
BandResult rectilinear_band(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs);

}  // namespace nicemesh::regions
