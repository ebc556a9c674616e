// Refinement of the quadtree against the domain boundary (paper section 4):
// the split rules, the local uniform block at every vertex, the size cap and
// 2:1 balance; plus the per-cell feature lists and inside/outside status that
// the region classification needs.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "domain/boundary.hpp"
#include "quadtree/quadtree.hpp"

namespace nicemesh::quadtree {

struct RefineOptions {
  // Largest cell side allowed inside the domain (from the size options).
  double max_cell = std::numeric_limits<double>::infinity();
  // A cell "sees" the features within `reach` cell sides of it: its feature
  // lists hold the edges and vertices meeting the cell grown by reach * g on
  // every side. Split rules look at that neighbourhood, which gives the
  // clearance between non-adjacent features that the boundary bands need.
  // 1.5 rather than 2 makes 1.5-3.5 times fewer triangles and every suite
  // still meshes; the cached inside test of refine.cpp needs reach >= sqrt(2).
  double reach = 1.5;
  // Half-width, in cells, of the uniform block of equal cells around every
  // input vertex (3 -> a 7 x 7 block): the vertex regions of rect_band (up to
  // 2 cells from the vertex) then never meet a change of cell size.
  int vertex_block = 3;
  // Chains of long edges (FeatureTree::long_edge_chain): a cell whose
  // neighbourhood holds only consecutive edges of one ring that has a
  // slanted edge, every vertex between them from 91 to 269 degrees and
  // every edge at least this many cell sides long, is not split for holding
  // two vertices or two non-adjacent edges. Along a finely drawn curve the
  // cells are then up to a third of the edge length instead of a sixth (a
  // regular 40-gon: 3,547 -> 1,497 triangles). 0 turns the rule off. Edges
  // with a reflex end need chain_reflex_edge_cells.
  double chain_edge_cells = 3.0;
  double chain_reflex_edge_cells = 4.0;
  // Options::max_cells (0: no limit).
  std::size_t max_cells = 0;
};

enum class CentreStatus : std::int8_t { unknown, inside, outside, on_boundary };

class FeatureTree {
 public:
  FeatureTree(const detail::Boundary& boundary, const RefineOptions& options);

  // Applies the split rules, the vertex blocks, the size cap and 2:1 balance
  // until all hold together.
  void refine();

  // Splits a leaf, keeping the feature lists (used for later refinements).
  void split(std::uint32_t cell) { tree.split(cell); }

  const Quadtree& quadtree() const { return tree; }
  Quadtree& quadtree() { return tree; }
  // Feature lists of a cell (ranges of one pooled array; valid until the
  // next split).
  std::span<const std::uint32_t> edges_near(std::uint32_t cell) const {
    const Features& f = features_[cell];
    return {pool_.data() + f.begin, f.edges};
  }
  std::span<const std::uint32_t> vertices_near(std::uint32_t cell) const {
    const Features& f = features_[cell];
    return {pool_.data() + f.begin + f.edges, f.verts};
  }
  const detail::Boundary& boundary() const { return boundary_; }
  const RefineOptions& options() const { return options_; }

  // Is the centre of the cell inside the domain? Exact side tests against the
  // nearest boundary feature (found in the cell's or an ancestor's list).
  CentreStatus centre_status(std::uint32_t cell);
  // Distance from the closed cell to the boundary, capped at reach * g.
  double distance_to_boundary(std::uint32_t cell) const;
  // Leaf containing p (the upper-right one when p is on cell sides).
  std::uint32_t leaf_containing(const Point& p) const;
  // The leaves the segment [a, b] passes through, in order from a to b
  // (floating point: a walk from leaf to leaf that steps 1e-6 of a leaf's
  // side past each exit point, so a leaf that the segment only grazes
  // within that step may be left out). At most max_leaves: the walk stops
  // there (the caller sees a full list).
  std::vector<std::uint32_t> leaves_along(const Point& a, const Point& b, std::size_t max_leaves) const;

  // Inside/outside of an arbitrary point, using the given cell's lists (p
  // must lie in that cell); exact side test against the nearest feature.
  CentreStatus point_status(const Point& p, std::uint32_t cell);

  // The nearest edge to a point p of `cell` among the edges e with a finite
  // distance(e) (the distance from p to e, infinity to leave e out). A
  // cell's list holds every edge within reach * g of the cell, so the
  // nearest listed edge is the nearest edge only if it is within reach * g:
  // otherwise an edge the list leaves out can be nearer, and the parent's
  // list decides (the root's holds every edge). `cell` of the result is the
  // cell whose list decided; edge -1 if no edge has a finite distance.
  struct NearestEdge {
    std::int64_t edge = -1;
    double d = std::numeric_limits<double>::infinity();
    std::uint32_t cell = 0;
  };
  template <class Distance>
  NearestEdge nearest_listed_edge(std::uint32_t cell, Distance distance) const {
    NearestEdge best;
    for (std::int64_t c = cell, up; c >= 0; c = up) {
      best.cell = static_cast<std::uint32_t>(c);
      for (std::uint32_t e : edges_near(best.cell)) {
        const double d = distance(e);
        if (d < best.d) {
          best.d = d;
          best.edge = e;
        }
      }
      up = tree.parent(best.cell);
      if (up < 0 || best.d <= options_.reach * tree.size(tree.cells()[best.cell].key)) break;
    }
    return best;
  }

 private:
  bool wants_split(std::uint32_t cell);
  bool acute_wedge_too_coarse(std::uint32_t cell, std::uint32_t e, std::uint32_t f) const;
  bool long_edge_chain(std::uint32_t cell, std::span<const std::uint32_t> edges) const;
  void on_split(std::uint32_t parent, const std::array<std::uint32_t, 4>& kids);
  CentreStatus decide(const Point& p, std::uint32_t edge) const;
  // The cell grown by reach * g on every side.
  Point grown_lo(const CellKey& k) const {
    const Point p = tree.lower_left(k);
    const double r = options_.reach * tree.size(k);
    return {p.x - r, p.y - r};
  }
  Point grown_hi(const CellKey& k) const {
    const Point p = tree.lower_left(k);
    const double g = tree.size(k), r = options_.reach * g;
    return {p.x + g + r, p.y + g + r};
  }
  bool refine_vertex_blocks(bool backwards);
  void reserve_for_max_cell();

  const detail::Boundary& boundary_;
  RefineOptions options_;
  Quadtree tree;
  std::vector<bool> slanted_ring_;  // per ring: has a slanted edge (long_edge_chain)
  // Per cell index: its edge list then its vertex list, consecutive in
  // pool_ (cells far from the boundary have empty lists and cost no pool
  // entries).
  struct Features {
    std::uint32_t begin = 0;
    std::uint32_t edges = 0;
    std::uint32_t verts = 0;
  };
  util::HugePageVector<Features> features_;
  util::HugePageVector<std::uint32_t> pool_;
  std::vector<CentreStatus> status_;
  // Per vertex: tan(theta / 2) of an acute vertex (0 for the others) and the
  // distance within which the wedge rule leaves its cells alone.
  struct AcuteTip {
    double half_tan = 0;
    double keep_out = 0;
  };
  std::vector<AcuteTip> acute_tips_;
  std::uint32_t refined_upto_ = 0;
  // Per vertex: its vertex block as last completed (the box of the block's
  // cells) and the number of cells then. Cells are only ever split, and a
  // split inside the box makes cells with later indices that overlap it;
  // while none does, the block is still complete and refine_vertex_blocks
  // would leave it as it is, so it skips the vertex (the classification
  // rounds call refine hundreds of times).
  struct DoneBlock {
    std::uint32_t cells_then = 0;  // 0: not completed yet
    Point lo, hi;
  };
  std::vector<DoneBlock> done_blocks_;
  // The cells split since a cell count, for block_unchanged: their boxes'
  // union, as a first test before the boxes one by one.
  struct SplitBoxes;
  bool block_unchanged(const DoneBlock& d, SplitBoxes& split) const;
};

}  // namespace nicemesh::quadtree
