// Smooth boundaries: regular n-gons (a circle drawn with n vertices), alone
// and with n-gon holes. Every vertex is nearly straight (180 - 360/n
// degrees) and every edge slope occurs, at every offset against the grid,
// so these exercise the ring band along slanted edges next to the
// vertices that the band must join to the staircase (ClassifyOptions::
// slanted_convex_clearance; before it, n = 64, 100, 200 and the rotated
// 37 and 150 were refused).
#include <gtest/gtest.h>

#include <cmath>
#include <nicemesh/nicemesh.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "support/mesh_verdict.hpp"

namespace {

using nicemesh::Point;

std::vector<Point> ngon(int n, double cx, double cy, double r, double phase, bool clockwise) {
  std::vector<Point> ring;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * std::numbers::pi * (clockwise ? -i : i) / n;
    ring.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  return ring;
}

// The mesh (empty if the engine refused), checked.
nicemesh::Result expect_nice(const nicemesh::Domain& domain, const std::string& name) {
  nicemesh::Result result;
  try {
    result = nicemesh::mesh(domain);
  } catch (const std::exception& e) {
    ADD_FAILURE() << name << ": " << e.what();
    return {};
  }
  // Every input angle is above 20 degrees, so c = 20 holds everywhere.
  const std::string problems = nicemesh::testsupport::mesh_problems(domain, result, {});
  EXPECT_TRUE(problems.empty()) << name << ": " << problems;
  return result;
}

TEST(SmoothRings, RegularPolygonsMesh) {
  for (int n : {16, 32, 64, 100, 200, 500})
    expect_nice(nicemesh::Domain::from_rings({ngon(n, 0, 0, 1000, 0, false)}),
                "circle n=" + std::to_string(n));
}

TEST(SmoothRings, RotatedPolygonsMesh) {
  for (int n : {7, 13, 37, 150})
    expect_nice(nicemesh::Domain::from_rings({ngon(n, 0, 0, 1000, 0.1, false)}),
                "circle n=" + std::to_string(n) + " phase 0.1");
}

// 5,000 vertices: the coarse band cells beside a convex staircase corner
// that the tooth splits at corner neighbours refine (classify.cpp; an angle
// of 14.5 degrees before them). 0.57 million triangles, about 9 s in
// Release.
TEST(SmoothRings, FiveThousandVerticesMesh) {
  expect_nice(nicemesh::Domain::from_rings({ngon(5000, 0, 0, 1000, 0.1, false)}), "circle n=5000 phase 0.1");
}

TEST(SmoothRings, PolygonWithHolesMeshes) {
  std::vector<std::vector<Point>> rings{ngon(120, 0, 0, 1000, 0, false)};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if ((i + j) % 2 != 0) continue;
      rings.push_back(ngon(24, -450 + 450 * i, -450 + 450 * j, 120, 0.05 * (i + 3 * j), true));
    }
  expect_nice(nicemesh::Domain::from_rings(rings), "120-gon with 5 24-gon holes");
}

// Chains of long edges (quadtree::RefineOptions::chain_edge_cells): the
// cells along a finely drawn curve are up to a third of its edge length,
// not a sixth. Each of these failed with a looser rule, cells of more than
// a third of the edge: the 400-gon with edges of 1.6 cells (no non-obtuse
// triangulation of its band), a 50-gon hole of radius 60 in a square (the
// disk5000 benchmark's holes) with edges of 1.9 cells (the same), the
// 5,000-gon above with 2.5 cells (angles of 7.9 degrees).
TEST(SmoothRings, LongEdgeChainsMesh) {
  expect_nice(nicemesh::Domain::from_rings({ngon(400, 0, 0, 100, 0, false)}), "circle n=400 r=100");
  expect_nice(nicemesh::Domain::from_rings({{{-660, -520}, {-460, -520}, {-460, -320}, {-660, -320}},
                                            ngon(50, -560, -420, 60, 0, true)}),
              "square with a 50-gon hole");
}

// The size the chains save: a 40-gon of radius 10 took 3,547 triangles with
// the split rules alone, 1,497 as chains.
TEST(SmoothRings, CircleOfFortyEdgesTakesUnderTwoThousandTriangles) {
  const nicemesh::Domain circle = nicemesh::Domain::from_rings({ngon(40, 0, 0, 10, 0, false)});
  const nicemesh::Result result = expect_nice(circle, "circle n=40 r=10");
  EXPECT_GT(result.mesh.triangles.size(), 0u);
  EXPECT_LT(result.mesh.triangles.size(), 2000u);
}

}  // namespace
