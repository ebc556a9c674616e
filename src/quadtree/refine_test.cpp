// Refinement of the feature quadtree (refine.cpp).
#include "quadtree/refine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nicemesh/nicemesh.hpp>
#include <numbers>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"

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

}  // namespace
}  // namespace nicemesh::quadtree
