// Refinement of the feature quadtree (refine.cpp).
#include "quadtree/refine.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nicemesh/nicemesh.hpp>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"
#include "support/mesh_verdict.hpp"

namespace nicemesh::quadtree {
namespace {

// A regular n-gon of radius r: its vertices are closer together than the
// blocks of cells around them are wide, so each vertex block refines its
// neighbours'.
Domain circle(int n, double r) {
  std::vector<Point> ring;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    ring.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return Domain::from_rings({ring});
}

// The vertex blocks and the balance are repeated until both hold. Sweeping
// the vertices in one direction only, a block refined late reached the
// vertices before it one round at a time: this 5,000-gon needed 190 rounds
// and hit the cap of 64 ("did not settle"). Alternating directions settle
// it in 3.
TEST(Refinement, ManyCloseVerticesSettle) {
  const detail::ValidDomain vd = detail::validate(circle(5000, 1000));
  const detail::Boundary boundary(vd);
  FeatureTree tree(boundary, RefineOptions{});
  ASSERT_NO_THROW(tree.refine());
  // Every vertex block holds (sampled): the 7 x 7 cells of the level of a
  // vertex's leaf around it are leaves, neither coarser nor split.
  const Quadtree& q = tree.quadtree();
  const int b = RefineOptions{}.vertex_block;
  for (std::uint32_t v = 0; v < boundary.vertices.size(); v += 97) {
    const CellKey k = q.cells()[tree.leaf_containing(boundary.vertices[v])].key;
    for (int dj = -b; dj <= b; ++dj)
      for (int di = -b; di <= b; ++di) {
        const CellKey n{k.i + static_cast<std::uint64_t>(di), k.j + static_cast<std::uint64_t>(dj), k.level};
        const std::int64_t c = q.find(n);
        EXPECT_TRUE(c >= 0 && q.is_leaf(static_cast<std::uint32_t>(c)))
            << "vertex " << v << " block cell " << di << "," << dj;
      }
  }
}

// The side of the leaf holding each vertex of a regular n-gon of radius r,
// smallest and largest over the vertices.
std::pair<double, double> vertex_leaf_sides(int n, double r, const RefineOptions& options) {
  const detail::ValidDomain vd = detail::validate(circle(n, r));
  const detail::Boundary boundary(vd);
  FeatureTree tree(boundary, options);
  tree.refine();
  const Quadtree& q = tree.quadtree();
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for (const Point& p : boundary.vertices) {
    const double g = q.size(q.cells()[tree.leaf_containing(p)].key);
    lo = std::min(lo, g);
    hi = std::max(hi, g);
  }
  return {lo, hi};
}

// A 40-gon of radius 10 has edges of 1.56 and vertices of 171 degrees: the
// split rules alone (two vertices within 1.5 cell sides) stop at cells of
// 0.25, a sixth of an edge; as a chain of long edges (3 cells at least)
// the cells at its vertices are 0.5.
TEST(Refinement, LongEdgeChainsKeepCellsAThirdOfTheEdge) {
  RefineOptions off;
  off.chain_edge_cells = 0;
  const auto [off_lo, off_hi] = vertex_leaf_sides(40, 10, off);
  EXPECT_LE(off_hi, 0.25);
  const auto [on_lo, on_hi] = vertex_leaf_sides(40, 10, RefineOptions{});
  EXPECT_GE(on_lo, 0.5);
  // Never coarser than the rule allows: an edge of at least 3 cell sides.
  EXPECT_LE(3 * on_hi, 2 * 10 * std::sin(std::numbers::pi / 40));
}

// Every leaf whose neighbourhood holds two vertices is on a chain of long
// edges: both from 91 to 269 degrees, their edges at least 3 sides long.
TEST(Refinement, TwoVerticesNearALeafOnlyOnALongEdgeChain) {
  for (int n : {5, 7, 40, 100, 400}) {
    const detail::ValidDomain vd = detail::validate(circle(n, 100));
    const detail::Boundary boundary(vd);
    FeatureTree tree(boundary, RefineOptions{});
    tree.refine();
    const Quadtree& q = tree.quadtree();
    std::size_t with_two = 0;
    for (std::uint32_t c = 0; c < q.cells().size(); ++c) {
      if (!q.is_leaf(c) || tree.vertices_near(c).size() < 2) continue;
      ++with_two;
      const double g = q.size(q.cells()[c].key);
      for (std::uint32_t v : tree.vertices_near(c)) {
        EXPECT_NEAR(boundary.interior_angle_deg(v), 180.0, 89.0) << "n " << n << " cell " << c;
        const Point& p = boundary.vertices[v];
        const Point& w = boundary.vertices[boundary.edges[boundary.next_edge[v]].b];
        EXPECT_GE(std::hypot(w.x - p.x, w.y - p.y), 3 * g) << "n " << n << " cell " << c;
      }
    }
    // The rule is used on the circles: some leaves see two vertices.
    if (n >= 40) {
      EXPECT_GT(with_two, 0u) << "n " << n;
    }
  }
}

// leaves_along walks a segment's leaves in order: each one contains a point
// of the segment, consecutive ones share a side or a corner, and every
// sample point of the segment lies in a listed leaf; max_leaves stops it.
TEST(Refinement, LeavesAlongASegment) {
  const detail::ValidDomain vd = detail::validate(circle(12, 10));
  const detail::Boundary boundary(vd);
  FeatureTree tree(boundary, RefineOptions{});
  tree.refine();
  const Quadtree& qt = tree.quadtree();
  for (const auto& [a, b] : std::vector<std::pair<Point, Point>>{{{-9, -3}, {8, 5}},
                                                                 {{8, 5}, {-9, -3}},
                                                                 {{0, -9.5}, {0, 9.5}},
                                                                 {{3, 3}, {-3, -3}},
                                                                 {{-9, 1}, {9, 1}}}) {
    const std::vector<std::uint32_t> along = tree.leaves_along(a, b, 100000);
    ASSERT_GE(along.size(), 2u);
    EXPECT_EQ(along.front(), tree.leaf_containing(a));
    EXPECT_EQ(along.back(), tree.leaf_containing(b));
    for (std::size_t k = 0; k < along.size(); ++k) {
      EXPECT_TRUE(qt.is_leaf(along[k]));
      if (k == 0) continue;
      // Neighbours: their closed boxes touch.
      const Point p = qt.lower_left(qt.cells()[along[k - 1]].key),
                  q = qt.lower_left(qt.cells()[along[k]].key);
      const double gp = qt.size(qt.cells()[along[k - 1]].key), gq = qt.size(qt.cells()[along[k]].key);
      EXPECT_TRUE(p.x <= q.x + gq && q.x <= p.x + gp && p.y <= q.y + gq && q.y <= p.y + gp) << k;
    }
    for (int i = 0; i <= 1000; ++i) {
      const double t = i / 1000.0;
      const std::uint32_t c = tree.leaf_containing({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)});
      EXPECT_NE(std::find(along.begin(), along.end(), c), along.end()) << t;
    }
    EXPECT_EQ(tree.leaves_along(a, b, 3).size(), 3u);
  }
}

// Options::max_cells: a slot 1e-9 wide and 5 long at offset 1e6 would
// need about 5e10 cells (with the default of 1e8 the CLI refuses it after
// 19 s and 5.7 GB at the peak); with a limit of 100,000 the refinement stops with a
// MeshingError naming the limit and the place, and a domain that needs
// fewer cells meshes as with no limit.
TEST(Refinement, CellLimitRefusesAThinSlotWithThePlace) {
  constexpr double o = 1e6;
  const Domain slot = Domain::from_rings({{{o, o},
                                           {o + 10, o},
                                           {o + 10, o + 10},
                                           {o + 5 + 1e-9, o + 10},
                                           {o + 5 + 1e-9, o + 5},
                                           {o + 5, o + 5},
                                           {o + 5, o + 10},
                                           {o, o + 10}}});
  Options limited;
  limited.max_cells = 100000;
  try {
    (void)mesh(slot, limited);
    ADD_FAILURE() << "the slot meshed within 100,000 cells";
  } catch (const MeshingError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("more than 100000 cells (Options::max_cells)"), std::string::npos) << what;
    EXPECT_GE(e.where().x, o + 4);  // at the slot
    EXPECT_LE(e.where().x, o + 6);
  }
  const Domain square = Domain::from_rings({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}});
  const Result within = mesh(square, limited);
  EXPECT_EQ(within.mesh.triangles.size(), mesh(square).mesh.triangles.size());
  EXPECT_EQ(testsupport::mesh_problems(square, within, {20.0, 90.0, false}),
            "");  // a square: right isosceles triangles
}

}  // namespace
}  // namespace nicemesh::quadtree
