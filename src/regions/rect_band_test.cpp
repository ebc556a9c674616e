// Configuration census of the rectilinear vertex regions (design notes
// section 3): every construction of rect_band.hpp swept over where the vertex
// sits in its grid cell, with and without the optional staircase midpoints
// (interior cells of the band's size offer them, larger ones do not). It
// prints the worst smallest angle per case; the engine's stated constant
// (README) is the minimum of this table.
#include "regions/rect_band.hpp"

#include "geometry/predicates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

namespace nicemesh::regions {
namespace {

struct Worst {
  double angle = 180;
  Point where{};
  int failures = 0;
  int cases = 0;
};

// The exact checks a band triangle must pass, on top of the search's own.
void expect_nice(const LocalTriangulation& t, const LocalRegion& r) {
  double area2 = 0;
  for (const auto& tri : t.triangles) {
    ASSERT_GT(geometry::orient2d(tri[0], tri[1], tri[2]), 0);
    ASSERT_GE(geometry::dot_sign(tri[0], tri[1], tri[2]), 0);
    ASSERT_GE(geometry::dot_sign(tri[1], tri[2], tri[0]), 0);
    ASSERT_GE(geometry::dot_sign(tri[2], tri[0], tri[1]), 0);
    area2 += (tri[1].x - tri[0].x) * (tri[2].y - tri[0].y) - (tri[1].y - tri[0].y) * (tri[2].x - tri[0].x);
  }
  double poly2 = 0;
  const auto& b = r.boundary;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const Point& p = b[k].p;
    const Point& q = b[(k + 1) % b.size()].p;
    poly2 += p.x * q.y - p.y * q.x;
  }
  // The triangles tile the region (areas agree; the search's diagonals are
  // exactly inside, so equal area means no overlap and no gap).
  EXPECT_NEAR(area2, poly2, 1e-9 * std::fabs(poly2));
}

// Reflex vertex at v (in the unit grid), outgoing edge +x, incoming edge
// going up (+y) from below, domain on the left of both.
VertexRegion reflex_case(const Point& v, bool stair_midpoints) {
  VertexFrame f;
  f.v = v;
  f.s = {std::floor(v.x - 0.5), std::ceil(v.y + 0.5)};
  f.t_in = {0, 1};
  f.t_out = {1, 0};
  f.g = 1;
  f.out_column_takes_midpoint = f.s.y - v.y >= 1;
  f.in_column_takes_midpoint = v.x - f.s.x >= 1;
  std::vector<RegionVertex> stair;
  for (int k = 4; k >= 0; --k) {
    const bool half = k % 2 == 1;
    if (half && !stair_midpoints) continue;
    stair.push_back({{f.s.x + 0.5 * k, f.s.y}, half});
  }
  for (int k = 1; k <= 4; ++k) {
    const bool half = k % 2 == 1;
    if (half && !stair_midpoints) continue;
    stair.push_back({{f.s.x, f.s.y - 0.5 * k}, half});
  }
  return reflex_vertex_block(f, stair);
}

// Convex vertex at v: outgoing edge +x, incoming edge going down (-y).
VertexRegion convex_case(const Point& v, bool takes) {
  VertexFrame f;
  f.v = v;
  f.s = {std::ceil(v.x + 0.5), std::ceil(v.y + 0.5)};
  f.t_in = {0, -1};
  f.t_out = {1, 0};
  f.g = 1;
  f.out_column_takes_midpoint = takes && f.s.y - v.y >= 1;
  f.in_column_takes_midpoint = takes && f.s.x - v.x >= 1;
  return convex_vertex_rectangle(f);
}

// Straight vertex at v: both edges +x, domain above.
VertexRegion straight_case(const Point& v, bool stair_midpoints) {
  VertexFrame f;
  f.v = v;
  f.t_in = {1, 0};
  f.t_out = {1, 0};
  f.g = 1;
  const double top = std::ceil(v.y + 0.5), left = std::floor(v.x - 0.5);
  f.s = {left, top};
  f.out_column_takes_midpoint = f.in_column_takes_midpoint = top - v.y >= 1;
  std::vector<RegionVertex> stair;
  for (int k = 4; k >= 0; --k) {
    const bool half = k % 2 == 1;
    if (half && !stair_midpoints) continue;
    stair.push_back({{left + 0.5 * k, top}, half});
  }
  return straight_vertex_block(f, stair);
}

template <class Make>
Worst sweep(int n, Make make) {
  Worst w;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      // Offsets in [0, 1), including the grid line itself and 1/2.
      const Point v{i / static_cast<double>(n), j / static_cast<double>(n)};
      const VertexRegion r = make(v);
      const LocalTriangulation t = triangulate_local_region(r.region, kVertexRegionGoodEnough);
      ++w.cases;
      if (t.min_angle < 0) {
        ++w.failures;
        w.angle = -1;
        w.where = v;
        continue;
      }
      expect_nice(t, r.region);
      if (t.min_angle < w.angle) {
        w.angle = t.min_angle;
        w.where = v;
      }
    }
  return w;
}

int census_resolution() {
  const char* s = std::getenv("NICEMESH_CENSUS_N");
  return s ? std::atoi(s) : 24;
}

TEST(RectBandCensus, VertexRegionsWorstAngles) {
  const int n = census_resolution();
  struct Row {
    std::string name;
    Worst w;
  };
  std::vector<Row> rows;
  // The cases the engine meets: the classifier makes the staircase cells
  // beside reflex and straight vertices the band's size (so their side
  // midpoints are offered), and columns of depth >= g take a side midpoint.
  rows.push_back({"reflex 270", sweep(n, [](const Point& v) { return reflex_case(v, true); })});
  rows.push_back({"straight 180", sweep(n, [](const Point& v) { return straight_case(v, true); })});
  rows.push_back({"convex 90", sweep(n, [](const Point& v) { return convex_case(v, true); })});
  const std::size_t used = rows.size();
  // For comparison only (the engine avoids them), at a coarser resolution:
  // without the midpoints.
  const int nc = std::max(4, n / 2);
  rows.push_back({"(reflex 270 without staircase midpoints)", sweep(nc, [](const Point& v) { return reflex_case(v, false); })});
  rows.push_back({"(straight 180 without staircase midpoints)", sweep(nc, [](const Point& v) { return straight_case(v, false); })});
  rows.push_back({"(convex 90 without column midpoints)", sweep(nc, [](const Point& v) { return convex_case(v, false); })});
  std::printf("\nCensus of vertex regions (%d x %d offsets each; comparison rows %d x %d):\n", n, n, nc, nc);
  std::printf("| case | cases | no triangulation | worst smallest angle | at offset |\n|---|---|---|---|---|\n");
  for (const Row& r : rows)
    std::printf("| %s | %d | %d | %.2f | (%.4f, %.4f) |\n", r.name.c_str(), r.w.cases, r.w.failures, r.w.angle,
                r.w.where.x, r.w.where.y);
  for (std::size_t k = 0; k < used; ++k) {
    EXPECT_EQ(rows[k].w.failures, 0) << rows[k].name;
    // The engine's guarantee (api.cpp kMinAngleGuarantee).
    EXPECT_GE(rows[k].w.angle, 25.0) << rows[k].name << " at offset (" << rows[k].w.where.x << ", "
                                     << rows[k].w.where.y << ")";
  }
}

}  // namespace
}  // namespace nicemesh::regions
