// A small polygonal region of the boundary band (a vertex region, paper
// section 6.2) triangulated by exhaustive search: the best non-obtuse
// triangulation of the polygon on its own boundary points, where the
// optional points may be left out, or, if that is not good enough, with one
// interior Steiner point from a candidate list.
//
// Why a search and not a fixed pattern: the region around an input vertex
// depends on two continuous offsets (where the vertex sits in its grid cell),
// and the paper's figures for these patterns are lost. The search is exact
// (orientation and right-angle tests on the actual coordinates) and small
// (a polygon of at most ~24 points), and the configuration census
// (rect_band_test.cpp) sweeps the offsets to measure its worst angle.
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <array>
#include <cstdint>
#include <vector>

namespace nicemesh::regions {

struct RegionVertex {
  Point p;
  // May be left out. Optional points lie on a straight side strictly between
  // two other points of that side.
  bool optional = false;
};

// A simple polygon, counter-clockwise.
struct LocalRegion {
  std::vector<RegionVertex> boundary;
  std::vector<Point> interior_candidates;  // strictly inside
};

struct LocalTriangulation {
  std::vector<std::array<Point, 3>> triangles;  // counter-clockwise, non-obtuse
  std::vector<std::uint8_t> used;               // per boundary vertex
  double min_angle = -1;                        // -1: none found
};

// Best triangulation (largest smallest angle). The search over interior
// points runs only when the boundary alone gives less than `good_enough`
// degrees.
LocalTriangulation triangulate_local_region(const LocalRegion& region, double good_enough);

}  // namespace nicemesh::regions
