#include "regions/classify.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <set>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "geometry/format.hpp"
#include "geometry/point_key.hpp"
#include "geometry/predicates.hpp"
#include "regions/no_triangulation.hpp"
#include "util/huge_pages.hpp"

namespace nicemesh::regions {
namespace {

// The tooth crawl's limit (ClassifyOptions::tooth_generations): teeth split
// because of a finer interior neighbour that is itself the child of a split
// tooth of this generation or later do not count (see Classifier::run). How
// the long crawl's 1,000 was chosen: measured on the census (GeneralCensus,
// 420 cases), 200 moderate property domains and square_with_crack.txt's
// triangles: 1 generation 360 / 22 / 1,066; 3 generations 390 / 26 / 1,123;
// with 6, 390 / 28 / 1,241 and with 20, 391 / 29 / 1,804 (the crawl along
// the crack's slit; these two before later splits inherited the
// generation). Measured again with the acute cut, 3 -> 6 -> 12 generations:
// 200 moderate domains (seed 1000) 160 / 164 / 164, 140 of every family
// (seed 7000) 35 / 38 / 40, the census 413 of 429 throughout;
// square_with_crack.txt has 1,123 triangles with 3 and 1,495 with 12;
// cdt/gh_issue.txt meshes with 12. Since band leaves that the ring crosses
// count as teeth too (Classifier::run), the small size follows the ring
// further and the limit matters more: as 200 moderate (seed 1000) / 140 of
// every family (seed 7000) / census of 611 / shared-data files that mesh,
// 12 generations 191 / 90 / 598 / 31, 24 198 / 101 / 605 / 36, 36 198 / 110
// / 606 / 38, 60 198 / 116 / 606 / 40, 120 198 / 121 / 607 / 41 with 400
// rounds and 198 / 121 / 608 / 41 with 2,000 rounds (250 generations: 198 /
// 122 / 608 / 41). The price is the crawl: square_with_crack.txt has 1,790
// triangles with the old rule, 10,208 with 60, 15,891 with 120 and 27,192
// with 250; the median shared-data file with slanted edges 40 % more with
// 60 or 120. Where the limit stops a crawl, the band is left with a pocket
// beside the last finer column (a band leaf of twice its size whose corner
// nearly touches the ring), and that is where most no-band refusals are
// (slit 7008 and comb 5007 of the long runs: with more generations the
// failure moves along the edge to the new end of the crawl, or the crawl
// reaches the edge's end and the domain meshes). 120 -> 250 generations
// (the tooth_generation_ byte allows 254): 140 of every family (seed 7000)
// 135 -> 137, the census 611 with the same row minima, the 52 shared files
// still mesh, 3 % more triangles on them (geometric mean;
// square_with_crack.txt 34,858 -> 62,696, polygon_test_02.dat 8,280 -> 20,323,
// issue35.json 294,130 -> 310,729, the others within 2 %). 250 -> 1,000
// generations (a 16-bit tooth_generation_; affordable since the rounds
// reuse the per-cell facts): of the 22 domains of the 1,000-run (seed 5000)
// refused with 250, 17 mesh (the other 5: moderate 5034 and slit 5109 fail
// at once, away from a crawl; spike 5007 and star_holes 5004 keep angles of
// 17.5 and 19.7 degrees; comb 5075 meshes with 4,000), 140 of every family
// (seed 7000) 137 -> 139, the census 611 with the same row minima, the 52
// shared files still mesh, two of them with more triangles:
// square_with_crack.txt 62,696 -> 184,084 (its regions stage 1.1 -> 4.2 s)
// and issue35.json 310,729 -> 339,805 (geometric mean over the 52: +2.3 %).
// The whole 1,000-run: 978 -> 992 meshed (combs 5071 and 5088 and slit 5021
// are lost: the crawl's end moves, and a pocket with it). Of those 25
// refused with 250 or 1,000, 14 mesh with 500, 17 with 1,000, 20 with 2,000
// (slit 5136 lost); 4,000 generations make 445,873 triangles of
// square_with_crack.txt in 44 s. The fix that the chaos asks for is a band
// construction for the pocket itself. Since session 33 nicemesh::mesh
// meshes with a short crawl first (detail::kShortCrawlGenerations) and with
// the long one only where the short one leaves a band or a wedge with no
// triangulation.

// Islands of interior cells (Classifier::island_mouth): the staircase
// edges an island needs before the band leaves at its mouth are split
// rather than the island demoted, and how near (in the leaf's sides) a
// band leaf beside the island must come to the main staircase to count as
// the mouth.
constexpr std::size_t kLongIsland = 16;
constexpr double kMouthReach = 2.0;

using quadtree::CellKey;
using quadtree::CentreStatus;
using quadtree::FeatureTree;

using geometry::key_of;
using geometry::PointKey;
using geometry::PointKeyHash;

// A directed piece of the interior region's boundary, interior on its left.
struct StairEdge {
  Point a, b;
  bool has_mid = false;  // optional midpoint (whole side faces one band leaf)
  Point mid;
  std::uint32_t owner = 0;  // interior leaf on the left
  int side = 0;
  std::uint32_t band_leaf = 0;  // leaf on the right
};

struct UnionFind {
  std::vector<std::uint32_t> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (p[x] != x) x = p[x] = p[p[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) { p[find(a)] = find(b); }
};

class Classifier {
 public:
  Classifier(FeatureTree& ft, const ClassifyOptions& o) : ft_(ft), qt_(ft.quadtree()), opt_(o) {
    // Per edge: its clearance in cell sides (ClassifyOptions).
    const auto& b = ft_.boundary();
    general_ring_ = b.slanted_rings();
    edge_alpha_.resize(b.edges.size(), opt_.alpha);
    for (std::uint32_t e = 0; e < b.edges.size(); ++e) {
      if (!b.slanted(e)) continue;
      const Point& p = b.vertices[b.edges[e].a];
      const Point& q = b.vertices[b.edges[e].b];
      const double ax = std::fabs(q.x - p.x), ay = std::fabs(q.y - p.y);
      const double tangent = std::min(ax, ay) / std::max(ax, ay);  // of the angle to the nearer axis
      edge_alpha_[e] = opt_.slanted_alpha_near_axis +
                       (opt_.slanted_alpha_diagonal - opt_.slanted_alpha_near_axis) * tangent;
    }
    std::vector<std::uint32_t> cuts = opt_.cut_segments, wide = opt_.wide_cut_segments;
    std::sort(cuts.begin(), cuts.end());
    std::sort(wide.begin(), wide.end());
    for (std::uint32_t e = 0; e < b.edges.size(); ++e)
      if (std::binary_search(cuts.begin(), cuts.end(), b.edges[e].segment)) {
        cut_edges_.push_back(e);
        cut_size_ratio_.push_back(std::binary_search(wide.begin(), wide.end(), b.edges[e].segment)
                                      ? opt_.wide_cut_base_size_ratio
                                      : opt_.cut_base_size_ratio);
      }
  }

  Classification run();

 private:
  // The per-cell facts below depend on the cell and the boundary only, so
  // they are computed once per cell and reused by every classification
  // round (a crawl of tooth generations takes hundreds of rounds over the
  // same leaves; on earcut's issue35.json these facts cost more than half
  // of the meshing time when computed again each round).
  static bool cached(util::HugePageVector<std::int8_t>& cache, std::uint32_t c, auto compute) {
    if (cache[c] < 0) cache[c] = compute() ? 1 : 0;
    return cache[c] != 0;
  }
  bool in_domain(std::uint32_t c) {
    return cached(in_domain_, c, [&] {
      const CentreStatus s = ft_.centre_status(c);
      return s == CentreStatus::inside || s == CentreStatus::on_boundary || ft_.distance_to_boundary(c) == 0;
    });
  }
  // A band leaf that can be a tooth (see run): near an edge of a ring with
  // slanted edges, with a child far enough from the boundary to be interior
  // at its own size.
  bool tooth_candidate(std::uint32_t c);
  void classify_leaves();
  bool raw_interior(std::uint32_t c);
  bool coarse_behind(std::uint32_t c);
  int tooth_trigger(std::uint32_t c);
  bool coarse_beside_vertex(std::uint32_t c);
  // Brings the split sets up to date: for every leaf (all) or for the
  // leaves forget_neighbourhoods listed since the last call.
  void update_split_sets(bool all);
  // The tooth generation of a cell: that of its nearest split-tooth child
  // ancestor (itself included), so that cells a later balance split out of
  // a tooth's child keep its generation; 0 if none.
  int tooth_generation(std::uint32_t c) const {
    for (std::int64_t a = c; a >= 0; a = qt_.parent(static_cast<std::uint32_t>(a)))
      if (static_cast<std::size_t>(a) < tooth_generation_.size() &&
          tooth_generation_[static_cast<std::size_t>(a)] > 0)
        return tooth_generation_[static_cast<std::size_t>(a)];
    return 0;
  }
  // The children of split cells take the generation after their trigger's.
  void mark_generations(const std::vector<std::pair<std::uint32_t, int>>& split) {
    for (const auto& [c, trigger] : split) {
      if (qt_.is_leaf(c)) continue;
      for (int q = 0; q < 4; ++q) {
        const std::uint32_t ch = qt_.child(c, q);
        if (tooth_generation_.size() <= ch) tooth_generation_.resize(ch + 1, 0);
        tooth_generation_[ch] = static_cast<std::uint16_t>(trigger + 1);
      }
    }
  }
  // Splits the leaves among `cells` and restores the refinement rules;
  // false if there were none.
  bool split_all(const std::vector<std::uint32_t>& cells) {
    if (cells.empty()) return false;
    const auto before = static_cast<std::uint32_t>(qt_.cells().size());
    for (std::uint32_t c : cells)
      if (qt_.is_leaf(c)) {
        last_split_ = qt_.centre(qt_.cells()[c].key);
        ft_.split(c);
      }
    ft_.refine();
    forget_neighbourhoods(before);
    return true;
  }
  // The band leaf tests of run that look at a leaf's neighbours (the band
  // leaf coarser than the interior behind it, the tooth's trigger) are kept
  // per leaf, since a crawl of tooth generations takes a thousand rounds
  // over the same leaves (square_with_crack.txt: 1,554 rounds of 87,616
  // leaves, two thirds of its time in the neighbour searches). A leaf's
  // neighbours change only where cells are split, and then it touches one
  // of the new leaves: those new leaves and every leaf beside or beyond a
  // corner of one forget their tests. The rest keep answers that a fresh
  // test would give again (the tests read only the neighbours' levels,
  // per-cell facts and tooth generations, which are fixed once a cell
  // exists), so the rounds split the same cells in the same order.
  void forget_neighbourhoods(std::uint32_t first_new);
  void for_each_neighbour(std::uint32_t c, auto visit);
  int side_away_from_boundary(std::uint32_t c);
  int compute_side_away_from_boundary(std::uint32_t c) const;
  void stair_edges(std::vector<StairEdge>& out);
  std::vector<std::vector<std::uint32_t>> link(const std::vector<StairEdge>& edges,
                                               std::vector<Point>& pinches);
  void demote_crawl_ends();
  void demote_pocket_flanks();
  // The number of n's sides with an interior leaf beside them.
  int interior_sides(std::uint32_t n);
  // The band leaves beyond deep column tips, with the generation that
  // triggers each (see the definition).
  std::vector<std::pair<std::uint32_t, int>> deep_column_tips();
  // Does the segment a b cross a ring edge listed near c's parent?
  bool crosses_ring_near(std::uint32_t c, const Point& a, const Point& b) const;
  std::vector<std::uint32_t> uneven_cut_base_leaves() const;
  void remove_pinches(std::vector<StairEdge>& edges, std::vector<std::vector<std::uint32_t>>& loops);
  std::vector<std::uint32_t> island_mouth(const std::vector<StairEdge>& edges,
                                          const std::vector<std::vector<std::uint32_t>>& loops,
                                          const std::vector<std::uint32_t>& by_length) const;
  bool match(const std::vector<StairEdge>& edges, const std::vector<std::vector<std::uint32_t>>& loops,
             std::vector<int>& ring_loop, std::vector<std::uint32_t>& to_split);
  // Whether the box [lo, lo + size]^2 keeps its clearance from every edge
  // in `edges`: alpha * size from axis-parallel edges, from slanted ones
  // between slanted_alpha_near_axis and slanted_alpha_diagonal * size by
  // their slope (ClassifyOptions).
  bool clear_of_edges(std::span<const std::uint32_t> edges, const Point& lo, double size) const {
    const auto& b = ft_.boundary();
    const Point hi{lo.x + size, lo.y + size};
    for (std::uint32_t e : edges) {
      const double need = edge_alpha_[e] * size;
      if (detail::squared_distance_segment_box(b.vertices[b.edges[e].a], b.vertices[b.edges[e].b], lo, hi) <
          need * need)
        return false;
    }
    return true;
  }
  double clearance_ratio(std::uint32_t c) const {
    return ft_.distance_to_boundary(c) / qt_.size(qt_.cells()[c].key);
  }

  FeatureTree& ft_;
  quadtree::Quadtree& qt_;
  ClassifyOptions opt_;
  std::vector<std::uint8_t> interior_;
  std::vector<std::uint32_t> cut_edges_;  // ring edges that are an acute vertex's cut A B
  std::vector<double> cut_size_ratio_;    // per cut edge: its leaves' size ratio (ClassifyOptions)
  // The per-cell caches below (millions of cells on a large mesh) are on
  // huge pages: they grow with every classification round.
  util::HugePageVector<std::int8_t> raw_interior_;  // per cell: classify_leaves' result, -1 not yet computed
  // Per cell, -1 until computed: in_domain, tooth_candidate, and
  // side_away_from_boundary (-2 until computed).
  util::HugePageVector<std::int8_t> in_domain_, tooth_candidate_, away_side_;
  // Per cell, -1 until computed (again after forget_neighbourhoods): is the
  // band leaf coarser than an interior leaf behind it; the generation of
  // the finer interior neighbour that makes it a tooth (ClassifyOptions::tooth_generations:
  // none).
  util::HugePageVector<std::int8_t> coarse_behind_;
  util::HugePageVector<std::int32_t> tooth_trigger_;
  std::vector<std::uint8_t> corner_extends_;  // per vertex: reflex, below corner_extension_below_deg
  // Per vertex: its clearance in cell sides (raw_interior); -1 for a
  // convex corner of axis-parallel edges, which has none.
  std::vector<double> vertex_clearance_;
  std::vector<double> edge_alpha_;               // per boundary edge: its clearance in cell sides
  std::vector<bool> general_ring_;               // per ring: meshed by the general band program
  std::vector<std::uint16_t> tooth_generation_;  // per cell: 0, or 1 + the generation that split its parent
  std::vector<std::uint32_t> leaves_;
  // See classify_leaves: the cell count at its last call, and whether
  // interior_ (and leaves_) must be rebuilt from the raw classification.
  std::uint32_t cells_seen_ = 0;
  bool reclassify_all_ = true;
  // The leaves that the first three stages of run would split (a band leaf
  // coarser than the interior behind it; a tooth; an interior leaf coarser
  // than the band beside a reflex vertex), in index order, and the cells
  // whose tests may have changed since they were last looked at.
  std::set<std::uint32_t> coarse_leaves_, tooth_leaves_, vertex_coarse_leaves_;
  std::vector<std::uint32_t> dirty_;
  std::vector<std::uint32_t> nb_, around_;
  std::vector<std::uint8_t> beside_other_;  // per cell: an interior leaf beside one that is not (stair_edges)
  // The centre of the cell split last (reported if the rounds run out).
  Point last_split_{};
};

int Classifier::side_away_from_boundary(std::uint32_t c) {
  // The side of the cell opposite to the direction of the nearest boundary
  // point (by the dominant axis of that direction), or -1 if none is near.
  if (away_side_[c] == -2) away_side_[c] = static_cast<std::int8_t>(compute_side_away_from_boundary(c));
  return away_side_[c];
}

// The leaves beside c (its four sides) and beyond its four corners: balance
// is strong (across corners too), so a leaf beyond a corner is at least
// g/2, and the one holding the point g/8 past the corner touches it (that
// point is the lower-left corner of a cell three levels down, found from c
// rather than from the root).
void Classifier::for_each_neighbour(std::uint32_t c, auto visit) {
  for (int s = 0; s < 4; ++s) {
    qt_.side_neighbours(c, s, nb_);
    for (std::uint32_t n : nb_) visit(n);
  }
  const CellKey& kc = qt_.cells()[c].key;
  for (int q = 0; q < 4; ++q) {
    const CellKey corner{(q & 1) != 0 ? 8 * kc.i + 9 : 8 * kc.i - 1,
                         (q >> 1) != 0 ? 8 * kc.j + 9 : 8 * kc.j - 1, kc.level + 3};
    if (quadtree::in_root(corner)) visit(qt_.leaf_at_corner(c, corner));
  }
}

void Classifier::forget_neighbourhoods(std::uint32_t first_new) {
  const std::size_t n = qt_.cells().size();
  coarse_behind_.resize(n, -1);
  tooth_trigger_.resize(n, -1);
  std::vector<std::uint32_t> around;
  for (auto c = first_new; c < n; ++c) {
    if (!qt_.is_leaf(c)) continue;
    around.push_back(c);
    for_each_neighbour(c, [&](std::uint32_t m) { around.push_back(m); });
  }
  for (std::uint32_t m : around) {
    coarse_behind_[m] = -1;
    tooth_trigger_[m] = -1;
  }
  // The split sets look again at those, and at the split cells (which are
  // no longer leaves).
  dirty_.insert(dirty_.end(), around.begin(), around.end());
  for (auto c = first_new; c < n; ++c) {
    const std::int64_t p = qt_.parent(c);
    if (p >= 0) dirty_.push_back(static_cast<std::uint32_t>(p));
  }
}

int Classifier::compute_side_away_from_boundary(std::uint32_t c) const {
  if (ft_.edges_near(c).empty()) return -1;
  const auto& b = ft_.boundary();
  const Point o = qt_.centre(qt_.cells()[c].key);
  auto foot = [&](std::uint32_t e) {
    return detail::closest_on_segment(o, b.vertices[b.edges[e].a], b.vertices[b.edges[e].b]).q;
  };
  // The nearest edge, not the nearest of c's list (beyond reach an unlisted
  // edge can be nearer).
  const quadtree::FeatureTree::NearestEdge n = ft_.nearest_listed_edge(c, [&](std::uint32_t e) {
    const Point f = foot(e);
    return std::hypot(f.x - o.x, f.y - o.y);
  });
  const Point near = foot(static_cast<std::uint32_t>(n.edge));
  const double vx = near.x - o.x, vy = near.y - o.y;
  if (std::fabs(vx) >= std::fabs(vy)) return vx > 0 ? quadtree::kLeft : quadtree::kRight;
  return vy > 0 ? quadtree::kBottom : quadtree::kTop;
}

// Distance from p to the closed square [lo, lo + g]^2.
double distance_to_square(const Point& p, const Point& lo, double g) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - lo.x - g});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - lo.y - g});
  return std::hypot(dx, dy);
}

bool Classifier::raw_interior(std::uint32_t c) {
  return cached(raw_interior_, c, [&] {
    const auto& b = ft_.boundary();
    const auto& k = qt_.cells()[c].key;
    const double g = qt_.size(k);
    bool in = ft_.centre_status(c) == CentreStatus::inside &&
              clear_of_edges(ft_.edges_near(c), qt_.lower_left(k), g);
    if (in) {
      const Point lo = qt_.lower_left(k);
      const Point hi{lo.x + g, lo.y + g};
      // The vertices of c's feature list only: with a reach below the
      // clearance (the coarse cells, engine_stages.hpp kCoarseReach) a
      // vertex beyond the reach is not kept away from.
      for (std::uint32_t v : ft_.vertices_near(c)) {
        if (vertex_clearance_[v] < 0) continue;  // a convex corner of axis-parallel edges
        const Point& p = b.vertices[v];
        if (distance_to_square(p, lo, g) < vertex_clearance_[v] * g) in = false;
        if (!corner_extends_[v]) continue;
        // The two edges continued through the vertex into the domain count
        // as edges for the clearance, so that the staircase turns the corner
        // on the lines the two edge bands already use (no interior corner
        // pointing at the vertex through a thin neck of band).
        const Point& u = b.vertices[b.edges[b.prev_edge[v]].a];
        const Point& w = b.vertices[b.edges[b.next_edge[v]].b];
        const double lin = std::hypot(p.x - u.x, p.y - u.y), lout = std::hypot(w.x - p.x, w.y - p.y);
        const double reach = 3 * g;
        const Point ext_in{p.x + (p.x - u.x) / lin * reach, p.y + (p.y - u.y) / lin * reach};
        const Point ext_out{p.x - (w.x - p.x) / lout * reach, p.y - (w.y - p.y) / lout * reach};
        const double av = b.slanted_vertex(v) ? opt_.slanted_corner_alpha : opt_.alpha;
        const double a2 = av * g * av * g;
        // Band where the two continued edge bands overlap: the corner
        // rectangle between the vertex and the staircase's corner.
        if (detail::squared_distance_segment_box(p, ext_in, lo, hi) < a2 &&
            detail::squared_distance_segment_box(p, ext_out, lo, hi) < a2)
          in = false;
      }
    }
    return in;
  });
}

void Classifier::classify_leaves() {
  const auto& b = ft_.boundary();
  if (vertex_clearance_.empty()) {
    corner_extends_.assign(b.vertices.size(), 0);
    vertex_clearance_.assign(b.vertices.size(), 0.0);
    for (std::uint32_t v = 0; v < b.vertices.size(); ++v) {
      const bool reflex = b.reflex(v);
      const double theta = b.interior_angle_deg(v);
      corner_extends_[v] = reflex && theta < opt_.corner_extension_below_deg;
      const bool nearly_straight = std::fabs(theta - 180.0) < opt_.nearly_straight_within_deg;
      double& clearance = vertex_clearance_[v];
      if (!b.slanted_vertex(v))
        clearance = reflex ? opt_.reflex_clearance : -1;
      else if (!reflex)
        clearance = nearly_straight ? opt_.nearly_straight_convex_clearance : opt_.slanted_convex_clearance;
      else
        clearance = nearly_straight ? opt_.nearly_straight_reflex_clearance : opt_.slanted_reflex_clearance;
    }
  }
  const std::size_t n = qt_.cells().size();
  // A cell's raw classification depends on the cell and the boundary only;
  // the classification rounds (every split starts one) reuse it.
  raw_interior_.resize(n, -1);
  in_domain_.resize(n, -1);
  tooth_candidate_.resize(n, -1);
  coarse_behind_.resize(n, -1);
  tooth_trigger_.resize(n, -1);
  away_side_.resize(n, -2);
  // interior_: the raw classification of the leaves, 0 elsewhere. Unless
  // the staircase stage changed it since (reclassify_all_), it is brought
  // up to date from the last round's: the cells made since (indices from
  // cells_seen_ on) get theirs, the leaves they were split from 0. A crawl
  // of tooth generations takes a thousand rounds (comb 1148 of the long
  // run: 2,544 rounds of up to 420,000 leaves), and looking at every leaf
  // in each round took half of its time; the split sets of the first three
  // stages are kept the same way (update_split_sets). leaves_ is the list
  // of leaves (index order) only where this rebuilt it; run lists them
  // again for the column tips and the staircase stage.
  if (reclassify_all_) {
    leaves_ = qt_.leaves();
    interior_.assign(n, 0);
    for (std::uint32_t c : leaves_) interior_[c] = raw_interior(c) ? 1 : 0;
  } else {
    interior_.resize(n, 0);
    for (auto c = cells_seen_; c < n; ++c) {
      const std::int64_t p = qt_.parent(c);
      if (p >= 0 && p < cells_seen_) interior_[static_cast<std::size_t>(p)] = 0;  // a leaf until split
      if (qt_.is_leaf(c)) interior_[c] = raw_interior(c) ? 1 : 0;
    }
  }
  cells_seen_ = static_cast<std::uint32_t>(n);
  update_split_sets(reclassify_all_);
  reclassify_all_ = false;
}

void Classifier::stair_edges(std::vector<StairEdge>& out) {
  out.clear();
  // Only an interior leaf beside one that is not has staircase edges. Most
  // leaves are interior (784,644 of 948,316 on issue 3's disk at the
  // benchmark's 1e6 point), so those beside the others are found from the
  // others' side (the side neighbours of a balanced tree's leaves are
  // symmetric), and only they are walked, in leaf order as before: the
  // same edges in the same order, under a quarter of the neighbour lookups.
  beside_other_.assign(qt_.cells().size(), 0);
  for (std::uint32_t c : leaves_) {
    if (interior_[c]) continue;
    for (int s = 0; s < 4; ++s) {
      qt_.side_neighbours(c, s, nb_);
      for (std::uint32_t n : nb_) beside_other_[n] |= interior_[n];
    }
  }
  for (std::uint32_t c : leaves_) {
    if (!interior_[c]) continue;
    const CellKey& k = qt_.cells()[c].key;
    if (!beside_other_[c]) {
      const std::uint64_t n = std::uint64_t{1} << k.level;
      if (k.i == 0 || k.j == 0 || k.i + 1 == n || k.j + 1 == n)
        throw MeshingError("internal: interior cell on the root boundary", qt_.centre(k));
      continue;
    }
    for (int s = 0; s < 4; ++s) {
      qt_.side_neighbours(c, s, nb_);
      const Point a = qt_.corner(k, s), b = qt_.corner(k, (s + 1) % 4), m = qt_.side_midpoint(k, s);
      if (nb_.size() == 1) {
        if (interior_[nb_[0]]) continue;
        StairEdge e{a, b, true, m, c, s, nb_[0]};
        out.push_back(e);
      } else if (nb_.size() == 2) {
        if (!interior_[nb_[0]]) out.push_back(StairEdge{a, m, false, {}, c, s, nb_[0]});
        if (!interior_[nb_[1]]) out.push_back(StairEdge{m, b, false, {}, c, s, nb_[1]});
      } else {
        throw MeshingError("internal: interior cell on the root boundary or unbalanced tree", qt_.centre(k));
      }
    }
  }
}

std::vector<std::vector<std::uint32_t>> Classifier::link(const std::vector<StairEdge>& edges,
                                                         std::vector<Point>& pinches) {
  std::unordered_map<PointKey, std::uint32_t, PointKeyHash> start;
  start.reserve(edges.size() * 2);
  pinches.clear();
  for (std::uint32_t e = 0; e < edges.size(); ++e) {
    auto [it, fresh] = start.emplace(key_of(edges[e].a), e);
    if (!fresh) pinches.push_back(edges[e].a);
  }
  std::vector<std::vector<std::uint32_t>> loops;
  if (!pinches.empty()) return loops;
  std::vector<std::uint8_t> used(edges.size(), 0);
  for (std::uint32_t e0 = 0; e0 < edges.size(); ++e0) {
    if (used[e0]) continue;
    std::vector<std::uint32_t> loop;
    std::uint32_t e = e0;
    while (!used[e]) {
      used[e] = 1;
      loop.push_back(e);
      auto it = start.find(key_of(edges[e].b));
      if (it == start.end()) throw MeshingError("internal: open staircase", edges[e].b);
      e = it->second;
    }
    if (e != e0) throw MeshingError("internal: staircase does not close", edges[e].a);
    loops.push_back(std::move(loop));
  }
  return loops;
}

void Classifier::remove_pinches(std::vector<StairEdge>& edges,
                                std::vector<std::vector<std::uint32_t>>& loops) {
  // Pinches: two interior cells meeting at a corner with band on both other
  // sides. Demote the one with less clearance until none is left.
  for (int pass = 0;; ++pass) {
    stair_edges(edges);
    std::vector<Point> pinches;
    loops = link(edges, pinches);
    if (pinches.empty()) return;
    if (pass > 1000) throw MeshingError("internal: pinch removal does not settle", pinches[0]);
    std::unordered_map<PointKey, std::vector<std::uint32_t>, PointKeyHash> owners;
    for (const Point& p : pinches) owners[key_of(p)];
    for (const StairEdge& e : edges) {
      auto ia = owners.find(key_of(e.a));
      if (ia != owners.end()) ia->second.push_back(e.owner);
      auto ib = owners.find(key_of(e.b));
      if (ib != owners.end()) ib->second.push_back(e.owner);
    }
    for (auto& [k, list] : owners) {
      std::uint32_t worst = list[0];
      for (std::uint32_t c : list)
        if (clearance_ratio(c) < clearance_ratio(worst)) worst = c;
      interior_[worst] = 0;
    }
  }
}

// Matches rings to staircases through the band components. Returns true when
// every ring has exactly one; otherwise demotes interior islands (returns
// false with to_split empty) or lists the band leaves to split.
bool Classifier::match(const std::vector<StairEdge>& edges,
                       const std::vector<std::vector<std::uint32_t>>& loops, std::vector<int>& ring_loop,
                       std::vector<std::uint32_t>& to_split) {
  const auto& boundary = ft_.boundary();
  to_split.clear();
  UnionFind uf(qt_.cells().size());
  std::vector<std::uint8_t> band(qt_.cells().size(), 0);
  for (std::uint32_t c : leaves_) band[c] = !interior_[c] && in_domain(c);
  for (std::uint32_t c : leaves_) {
    if (!band[c]) continue;
    for (int s : {quadtree::kRight, quadtree::kTop}) {
      qt_.side_neighbours(c, s, nb_);
      for (std::uint32_t n : nb_)
        if (band[n]) uf.unite(c, n);
    }
  }
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> comp_rings, comp_loops;
  for (std::uint32_t r = 0; r < boundary.num_rings; ++r) {
    std::uint32_t e = 0;
    while (boundary.edges[e].ring != r) ++e;
    const std::uint32_t leaf = ft_.leaf_containing(boundary.vertices[boundary.edges[e].a]);
    if (!band[leaf])
      throw MeshingError("internal: ring vertex in an interior cell", qt_.centre(qt_.cells()[leaf].key));
    comp_rings[uf.find(leaf)].push_back(r);
  }
  for (std::uint32_t l = 0; l < loops.size(); ++l) {
    const std::uint32_t leaf = edges[loops[l][0]].band_leaf;
    if (!band[leaf])
      throw MeshingError("internal: staircase beside a cell outside the domain", edges[loops[l][0]].a);
    comp_loops[uf.find(leaf)].push_back(l);
  }
  // A band component without a ring is a pocket of inside cells that lacked
  // clearance only relative to their own size: they are inside and away
  // from the boundary, so they become interior cells.
  bool demoted = false;
  for (auto& [comp, ls] : comp_loops) {
    if (comp_rings.count(comp)) continue;
    for (std::uint32_t c : leaves_)
      if (band[c] && uf.find(c) == comp) {
        if (ft_.centre_status(c) != CentreStatus::inside || ft_.distance_to_boundary(c) == 0)
          throw MeshingError("internal: band pocket touching the boundary without a ring",
                             qt_.centre(qt_.cells()[c].key));
        interior_[c] = 1;
        demoted = true;
      }
  }
  std::vector<std::uint8_t> bad(qt_.cells().size(), 0);
  ring_loop.assign(boundary.num_rings, -1);
  for (auto& [comp, rs] : comp_rings) {
    auto it = comp_loops.find(comp);
    const std::size_t nloops = it == comp_loops.end() ? 0 : it->second.size();
    if (rs.size() == 1 && nloops == 1) {
      ring_loop[rs[0]] = static_cast<int>(it->second[0]);
      continue;
    }
    if (rs.size() == 1 && nloops > 1) {
      // Islands of interior cells inside the band: keep the longest
      // staircase. Where coarser band leaves cut an island off (the fine
      // cells of a vertex block, say), split them so the island can join;
      // otherwise demote the cells along the other staircases.
      auto ls = it->second;
      std::sort(ls.begin(), ls.end(),
                [&](std::uint32_t a, std::uint32_t b) { return loops[a].size() > loops[b].size(); });
      std::vector<std::uint32_t> coarse;
      for (std::size_t q = 1; q < ls.size(); ++q)
        for (std::uint32_t e : loops[ls[q]])
          if (qt_.cells()[edges[e].band_leaf].key.level < qt_.cells()[edges[e].owner].key.level)
            coarse.push_back(edges[e].band_leaf);
      if (!coarse.empty()) {
        to_split.insert(to_split.end(), coarse.begin(), coarse.end());
        continue;
      }
      const std::vector<std::uint32_t> mouth = island_mouth(edges, loops, ls);
      if (!mouth.empty()) {
        to_split.insert(to_split.end(), mouth.begin(), mouth.end());
        continue;
      }
      for (std::size_t q = 1; q < ls.size(); ++q)
        for (std::uint32_t e : loops[ls[q]]) interior_[edges[e].owner] = 0;
      demoted = true;
      continue;
    }
    bad[comp] = 1;  // two rings share a band, or a ring has no staircase
  }
  for (std::uint32_t c : leaves_)
    if (band[c] && bad[uf.find(c)]) to_split.push_back(c);
  return !demoted && to_split.empty();
}

// Where the generation limit stops a crawl of tooth splits (see
// ClassifyOptions::tooth_generations and run), a child of the last split tooth can hang
// into the band beside the coarse tooth that was not split: an interior
// cell, finer than that tooth, with band on three sides, one fine cell
// below the fine staircase. Its side towards the coarse band faces along
// the ring where the ring is farther away, and the band program found no
// triangulation there (combs 1575, 1590 and 1659 and slit 1707 of the long
// run). Demote such a cell: the staircase then runs level from the fine
// side to the coarse side. Children with interior on two sides or more
// stay: demoting those too opened bays two fine cells deep beside the
// coarse side's wall (with every such child demoted, combs 5071, 5075 and
// 5120 of the 1,000-run lost their band, and square_with_crack.txt's crawl
// end dropped from 28.1 to 20.3 degrees). Done once the split rules have
// settled (as pinches are), so no rule splits around the demoted cells.
int Classifier::interior_sides(std::uint32_t n) {
  int sides = 0;
  for (int s = 0; s < 4; ++s) {
    qt_.side_neighbours(n, s, around_);
    if (std::any_of(around_.begin(), around_.end(), [&](std::uint32_t m) { return interior_[m] != 0; }))
      ++sides;
  }
  return sides;
}

void Classifier::demote_crawl_ends() {
  std::vector<std::uint32_t> ends;
  // leaves_ was just listed (run); a stopped tooth's trigger is at the
  // limit, so every finer interior leaf beside it is a child of the limit
  // generation (tooth_trigger takes the smallest generation among them).
  for (std::uint32_t c : leaves_) {
    if (interior_[c] || !in_domain(c)) continue;
    if (!tooth_candidate(c) || tooth_trigger(c) < opt_.tooth_generations) continue;
    const std::uint32_t level = qt_.cells()[c].key.level;
    for (int s = 0; s < 4; ++s) {
      qt_.side_neighbours(c, s, nb_);
      for (std::uint32_t n : nb_)
        if (interior_[n] && qt_.cells()[n].key.level > level && interior_sides(n) <= 1) ends.push_back(n);
    }
  }
  for (std::uint32_t n : ends) interior_[n] = 0;
}

// Pockets at the clearance of slanted vertices. Around a reflex slanted
// vertex the band takes the leaves within 1.5 sides of it (ClassifyOptions,
// the vertex clearances), and where the edge of that disc runs along a
// column of leaves it can leave a band leaf with interior on three sides
// (a pocket one leaf deep, open towards the vertex) beside an interior
// leaf of its size with interior on one side only (a leaf hanging into
// the band). Stars with holes 17013 and 17635 of the sixth fresh set of
// generated domains (reflex vertices of 326 and 319 degrees, leaves of
// 1/64 and 1/32): the clearance disc cut one leaf of a column off and left
// the leaves on either side of it interior; no band triangle reaches the
// back of the pocket from the ring ("no non-obtuse triangulation of the
// boundary band past the staircase point" at the pocket's mouth). Demote
// the hanging leaf: the pocket joins the band beside it and the staircase
// runs up the column's side as a wall. Done once, with the crawl ends (a
// leaf that the demotion leaves hanging stays), and only at pockets within
// the clearance of a reflex slanted vertex of 270 degrees or more
// (ClassifyOptions::pocket_flanks_from_deg; rect_band's rings keep their
// staircases), where the disc wraps around the vertex. Wider rules were
// measured and not kept: at any pocket beside a hanging leaf, a convex
// corner of CG:SHOP simple-polygon-exterior_150_c5de53a9
// (--boundary-only) went from 33.7 to 25.4 degrees; at pockets within the
// clearance of any reflex slanted vertex, four files of ../shared/data
// changed (pockets at vertices of 180.2 to 218.9 degrees) and spiral 1923
// of the long run, pockets at vertices of 190.5 to 198.6 degrees beside a
// 95-degree corner, had no band above 14.3 degrees (refused).
void Classifier::demote_pocket_flanks() {
  const auto& bd = ft_.boundary();
  std::vector<std::uint32_t> flanks;
  for (std::uint32_t c : leaves_) {
    if (interior_[c] || !in_domain(c)) continue;
    // The pocket lies within the clearance of a sharp reflex slanted
    // vertex (which is why it is band).
    const auto& key = qt_.cells()[c].key;
    const double g = qt_.size(key);
    const Point lo = qt_.lower_left(key);
    const auto near = ft_.vertices_near(c);
    if (std::none_of(near.begin(), near.end(), [&](std::uint32_t v) {
          return bd.reflex(v) && bd.slanted_vertex(v) &&
                 bd.interior_angle_deg(v) >= opt_.pocket_flanks_from_deg &&
                 distance_to_square(bd.vertices[v], lo, g) < vertex_clearance_[v] * g;
        }))
      continue;
    if (interior_sides(c) != 3) continue;
    const std::uint32_t level = key.level;
    for (int s = 0; s < 4; ++s) {
      qt_.side_neighbours(c, s, nb_);
      for (std::uint32_t n : nb_)
        if (interior_[n] && qt_.cells()[n].key.level == level && interior_sides(n) <= 1) flanks.push_back(n);
    }
  }
  for (std::uint32_t n : flanks) interior_[n] = 0;
}

// Deep column tips. Where a thin finger of the domain (a comb's tooth) is a
// little more than three cells of some size wide, the interior can be a
// column one leaf wide up its middle that ends well before the finger's
// end (off the middle, a leaf of that size beyond it is just too close to
// one wall): the band then fills the finger's tip, a channel
// several cells long with the staircase only at the column's end. Every
// band triangle has a vertex on the staircase and one on the ring, so no
// band reaches into such a channel ("no non-obtuse triangulation of the
// boundary band past the staircase point": combs 3745 and 9442 of the
// fresh generated sets, a column of cells 0.031 wide ending 0.33 before
// the tip of a finger 0.1 wide). The tooth rule does not see it (the band
// leaf beyond the tip has the column's size, no finer interior beside it).
// Split the band leaf c beside such a column tip n (an interior leaf of
// c's size with interior leaves on one of its sides only; at a column's
// end that is the side opposite c) when
// - some child of c could be interior at its size (tooth_candidate),
// - no input vertex is within c's reach (a column pointing at a vertex
//   would follow it down to the coordinates' resolution: the census's
//   vertex cases at the origin did, without this and the channel test),
// - the ring lies on both sides of c within 3 sides across the column (a
//   channel, not a band beside one edge), and
// - no ring edge lies within 2.5 sides ahead of the tip (the dead end is
//   deeper than a band triangle on the tip's side can reach).
// Finer cells need proportionally less clearance, so the children nearest
// the finger's middle are interior and the tooth rule takes the finer size
// on up the finger. The children count as a tooth generation after the
// tip's (ClassifyOptions::tooth_generations limits both). It changes no mesh of
// ../shared/data (243 files, with and without --boundary-only) and no
// census case.
std::vector<std::pair<std::uint32_t, int>> Classifier::deep_column_tips() {
  std::vector<std::pair<std::uint32_t, int>> out;
  for (std::uint32_t c : leaves_) {
    if (interior_[c] || !in_domain(c) || !tooth_candidate(c) || !ft_.vertices_near(c).empty()) continue;
    const auto& key = qt_.cells()[c].key;
    const double g = qt_.size(key);
    const Point lo = qt_.lower_left(key);
    const Point centre{lo.x + g / 2, lo.y + g / 2};
    int trigger = opt_.tooth_generations;
    for (int s = 0; s < 4; ++s) {
      qt_.side_neighbours(c, s, nb_);
      for (std::uint32_t n : nb_) {
        if (!interior_[n] || qt_.cells()[n].key.level != key.level || interior_sides(n) != 1) continue;
        // d: from the tip n to c, a unit axis direction.
        const Point nlo = qt_.lower_left(qt_.cells()[n].key);
        const Point d{(lo.x - nlo.x) / g, (lo.y - nlo.y) / g};
        const Point foot{centre.x - d.x * g / 2, centre.y - d.y * g / 2};  // mid of the tip's side
        const Point ahead{foot.x + d.x * 2.5 * g, foot.y + d.y * 2.5 * g};
        const Point left{centre.x - d.y * 3 * g, centre.y + d.x * 3 * g};
        const Point right{centre.x + d.y * 3 * g, centre.y - d.x * 3 * g};
        if (!crosses_ring_near(c, foot, ahead) && crosses_ring_near(c, centre, left) &&
            crosses_ring_near(c, centre, right))
          trigger = std::min(trigger, tooth_generation(n));
      }
    }
    if (trigger < opt_.tooth_generations) out.push_back({c, trigger});
  }
  return out;
}

bool Classifier::crosses_ring_near(std::uint32_t c, const Point& a, const Point& b) const {
  // The parent's list reaches 1.5 of its sides (3 of c's) around it.
  const std::int64_t up = qt_.parent(c);
  const auto& bd = ft_.boundary();
  for (std::uint32_t e : ft_.edges_near(up >= 0 ? static_cast<std::uint32_t>(up) : c)) {
    const Point& p = bd.vertices[bd.edges[e].a];
    const Point& q = bd.vertices[bd.edges[e].b];
    if (geometry::segment_relation(a, b, p, q) != geometry::SegmentRelation::disjoint) return true;
  }
  return false;
}

// A long island of interior cells cut off from the ring's main staircase
// by band leaves of its own size: a channel of the domain whose mouth lies
// between two vertices, where their clearances (a cell side and a half
// from a slanted reflex vertex) leave no room for a cell of that size
// (comb 1290 of the long run: a channel 0.035 wide and 1.6 long, cells of
// 0.0078, the mouth between two reflex vertices). Demoting the island
// leaves a band the width of the channel with no staircase in it, and no
// band triangulation crosses that: "no non-obtuse triangulation" at the
// mouth. Instead split the band leaves beside the island that come within
// kMouthReach of their sides of the main staircase: finer cells need
// proportionally less clearance, and join the island to the main interior
// through the mouth. Down to a quarter of the island's finest cells, then
// the island is demoted as before. Islands with fewer than kLongIsland
// staircase edges (a few cells) are demoted as before: their band is a
// few cells wide.
std::vector<std::uint32_t> Classifier::island_mouth(const std::vector<StairEdge>& edges,
                                                    const std::vector<std::vector<std::uint32_t>>& loops,
                                                    const std::vector<std::uint32_t>& by_length) const {
  // The band leaves to look at (beside a long island, not below half its
  // finest cells) and the largest box they search.
  std::vector<std::uint32_t> beside;
  double bucket = 0;
  for (std::size_t q = 1; q < by_length.size(); ++q) {
    const std::vector<std::uint32_t>& island = loops[by_length[q]];
    if (island.size() < kLongIsland) continue;
    double finest = std::numeric_limits<double>::infinity();
    for (std::uint32_t e : island) finest = std::min(finest, qt_.size(qt_.cells()[edges[e].owner].key));
    for (std::uint32_t e : island) {
      const double g = qt_.size(qt_.cells()[edges[e].band_leaf].key);
      if (g < finest / 2) continue;
      beside.push_back(edges[e].band_leaf);
      bucket = std::max(bucket, (1 + 2 * kMouthReach) * g);
    }
  }
  std::vector<std::uint32_t> mouth;
  if (beside.empty()) return mouth;
  // The main staircase's vertices in buckets of that box's side: a box
  // meets at most 2 x 2 of them.
  const auto cell_of = [bucket](double v) { return static_cast<std::int64_t>(std::floor(v / bucket)); };
  const auto key = [](std::int64_t i, std::int64_t j) {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32 | static_cast<std::uint32_t>(j);
  };
  std::unordered_map<std::uint64_t, std::vector<Point>> main_points;
  for (std::uint32_t e : loops[by_length[0]])
    main_points[key(cell_of(edges[e].a.x), cell_of(edges[e].a.y))].push_back(edges[e].a);
  std::sort(beside.begin(), beside.end());
  beside.erase(std::unique(beside.begin(), beside.end()), beside.end());
  for (std::uint32_t b : beside) {
    const double g = qt_.size(qt_.cells()[b].key);
    const Point lo = qt_.lower_left(qt_.cells()[b].key);
    const double r = kMouthReach * g;
    const Point box_lo{lo.x - r, lo.y - r}, box_hi{lo.x + g + r, lo.y + g + r};
    bool near = false;
    for (std::int64_t i = cell_of(box_lo.x); i <= cell_of(box_hi.x) && !near; ++i)
      for (std::int64_t j = cell_of(box_lo.y); j <= cell_of(box_hi.y) && !near; ++j) {
        const auto it = main_points.find(key(i, j));
        if (it == main_points.end()) continue;
        near = std::any_of(it->second.begin(), it->second.end(), [&](const Point& p) {
          return p.x >= box_lo.x && p.x <= box_hi.x && p.y >= box_lo.y && p.y <= box_hi.y;
        });
      }
    if (near) mouth.push_back(b);
  }
  return mouth;
}

// The acute wedge (acute_wedge.hpp) meshes the cut v A B on the points the
// band puts on A B, with strips parallel to A B: one strip height fits
// intervals of a length ratio up to about 8 (4 on wedges above 45
// degrees, AcuteWedgeCensus.UnevenSpacingFromSizeChanges), its graded
// wedges somewhat more. Where the crawl of tooth generations lines one
// leg's edge with small cells and the other leg's cells are coarse, the 2:1
// balance grades the leaves along A B from one size to the other: the
// three small domains of the engine fuzzer's corpus that were refused
// (classify_test.cpp) had leaf size ratios of 8 to 32 along a cut, one of
// them 23 intervals of 0.027 to 1.28 on a cut of 6.8 (ratio 47; its wedge
// kept 8.5 degrees, no graded wedge more than 8.8 even without the work
// bound). So the leaves A B crosses are split while they are more than
// cut_base_size_ratio (2) times the smallest of them: on that cut 104
// intervals of ratio 4.5, the wedge 27.4 degrees. All three mesh (27.4,
// 22.8 and 29.0 degrees; 19,391 -> 30,850, 14,717 -> 16,649 and 89,569 ->
// 94,463 triangles), so does a quadrilateral at offset 1e6 that a later
// fuzz run found (18.8 degrees before, 27.3); 7 of the corpus's 156 other
// meshes change (3 % to 39 % more triangles; five smallest angles fall,
// 30.35 -> 27.93 three times, 24.5 and 24.8 -> 23.8, two rise, 20.44 ->
// 30.45 and 23.50 -> 31.26). The censuses, the 37
// CGAL-table files (counts and smallest angles), the long run of 10,003
// (none refused) and the fresh one (the same 7 refused) do not change.
// Evenly spaced, the nested strips keep 50 degrees on that cut from 30 to
// 800 intervals, but make m^2 triangles for m intervals (40,000 in 0.7 s at
// 200, 160,000 in 3.9 s at 400, 640,000 in 16 s at 800), and the evened
// cuts get about half an interval per smallest leaf of their length (104
// on the cut above, 218 of its smallest leaves long), hence
// cut_base_max_cells (512 until session 32). With 256, a later fuzz run's corpus of 727
// (644 meshed) kept 3 refused, two of them quadrilaterals at offset 1e6
// whose cuts are 266 and 416 of their smallest leaves long (14.4 degrees;
// "could not mesh the cut", 81 intervals); with 512 both mesh (27.9 and
// 27.0 degrees, 35,990 and 50,247 triangles, under 0.5 s). A fuzzed
// 58.8-degree corner whose cut is 516 long stayed refused (143 intervals;
// evened, 377 leaves on A B, 223 intervals and 19.12 degrees in the wedge,
// 20.24 with the foot splits of weak wedges, but 43 s for their 32 wedge
// builds); since the blended strips stop at the best strip so far
// (acute_wedge.cpp, blended_strip_cot: 8 s, the same mesh) the cap is
// 1,024, and it meshes. The larger cap changes no mesh of ../shared/data
// (243 files, with and without --boundary-only) or of the fuzzer's
// corpus of session 32 (1,106 domains, 980 of them valid). A ratio of
// 1 (every leaf on A B of the smallest size; session 26) raised a
// 67-degree corner of the census's vertices off the grid from 21.9 to
// 25.8 degrees and left the 37 CGAL-table files as they were, but on the
// fuzzer's working corpus of 727 it made 4.8 % more triangles (8 meshes
// 1.5 times as large or more, one 3 times: 47,660 -> 144,937) and
// refused one more domain (19.4 degrees). So only the cuts of wide
// wedges, 63 degrees or more (ClassifyOptions::wide_cut_segments, cut
// since session 26 with legs of 0.15 of their edges), take a ratio of 1:
// the 67-degree corner 25.8, the census's off-grid rows of obtuse and
// reflex vertices 21.93 -> 22.98 and 25.51 -> 26.93, the 37 files the
// same, and on the fuzz corpus 4 meshes change (3 smallest angles rise,
// 23.49 -> 26.90, 24.10 -> 31.24, 26.27 -> 26.75, with 9 to 28 % more
// triangles; one mesh 59,953 -> 138,272 triangles, 28.43 -> 26.79).
std::vector<std::uint32_t> Classifier::uneven_cut_base_leaves() const {
  std::vector<std::uint32_t> out;
  const auto& bd = ft_.boundary();
  // A segment of length l crosses at most sqrt(2) l / g + 3 dyadic leaves
  // of sides >= g, so a walk that finds more than this many has a smallest
  // leaf below l / cut_base_max_cells: the rule leaves that cut alone.
  const auto most = static_cast<std::size_t>(1.5 * opt_.cut_base_max_cells) + 4;
  for (std::size_t k = 0; k < cut_edges_.size(); ++k) {
    const std::uint32_t e = cut_edges_[k];
    const Point& a = bd.vertices[bd.edges[e].a];
    const Point& b = bd.vertices[bd.edges[e].b];
    const std::vector<std::uint32_t> along = ft_.leaves_along(a, b, most + 1);
    if (along.size() > most) continue;
    double smallest = std::numeric_limits<double>::infinity();
    for (std::uint32_t c : along) smallest = std::min(smallest, qt_.size(qt_.cells()[c].key));
    if (std::hypot(b.x - a.x, b.y - a.y) > opt_.cut_base_max_cells * smallest) continue;
    for (std::uint32_t c : along)
      if (qt_.size(qt_.cells()[c].key) > cut_size_ratio_[k] * smallest) out.push_back(c);
  }
  return out;
}

bool Classifier::tooth_candidate(std::uint32_t c) {
  return cached(tooth_candidate_, c, [&] {
    const auto& bd = ft_.boundary();
    const auto near = ft_.edges_near(c);
    if (std::none_of(near.begin(), near.end(),
                     [&](std::uint32_t e) { return general_ring_[bd.edges[e].ring]; }))
      return false;
    const double g = qt_.size(qt_.cells()[c].key);
    // A leaf that the ring crosses (distance 0) counts too: there the
    // staircase stays a whole coarse cell away from the ring beside the
    // finer interior, and the band has a pocket a cell deep (the census's
    // 2:1 rows had angles of 20 to 21 degrees there, 26 to 28 with it).
    const bool crossed = ft_.distance_to_boundary(c) <= 0;
    // Only where splitting helps: some child is far enough from the
    // boundary to be interior at its own size (and, in a crossed leaf, has
    // its centre inside the domain).
    const Point lo = qt_.lower_left(qt_.cells()[c].key);
    for (int q = 0; q < 4; ++q) {
      const Point clo{lo.x + (q & 1) * g / 2, lo.y + (q >> 1) * g / 2};
      if (clear_of_edges(near, clo, g / 2) &&
          (!crossed || ft_.point_status({clo.x + g / 4, clo.y + g / 4}, c) == CentreStatus::inside))
        return true;
    }
    return false;
  });
}

// The split tests of run's first three stages, for one leaf (see
// update_split_sets): the first two are kept per cell until
// forget_neighbourhoods.
bool Classifier::coarse_behind(std::uint32_t c) {
  if (coarse_behind_[c] < 0) {
    coarse_behind_[c] = 0;
    const int behind = side_away_from_boundary(c);
    if (behind >= 0) {
      qt_.side_neighbours(c, behind, nb_);
      const std::uint32_t level = qt_.cells()[c].key.level;
      for (std::uint32_t n : nb_)
        if (interior_[n] && qt_.cells()[n].key.level > level) coarse_behind_[c] = 1;
    }
  }
  return coarse_behind_[c] != 0;
}

int Classifier::tooth_trigger(std::uint32_t c) {
  if (tooth_trigger_[c] < 0) {
    const std::uint32_t level = qt_.cells()[c].key.level;
    int trigger = opt_.tooth_generations;  // smallest generation of a finer interior neighbour
    // Beside c, and beyond a corner: a finer interior leaf that touches
    // only a corner counts too, since the staircase then turns at that
    // corner, a convex corner of the interior close to the ring, beside the
    // coarse band cell (on circles of 5,000 vertices the band there had
    // angles of 14 degrees; tests/smooth_rings_test.cpp).
    for_each_neighbour(c, [&](std::uint32_t nbr) {
      if (interior_[nbr] && qt_.cells()[nbr].key.level > level)
        trigger = std::min(trigger, tooth_generation(nbr));
    });
    tooth_trigger_[c] = trigger;
  }
  return tooth_trigger_[c];
}

bool Classifier::coarse_beside_vertex(std::uint32_t c) {
  const auto& bd = ft_.boundary();
  const std::uint32_t level = qt_.cells()[c].key.level;
  double band_size = 0;
  for (int s = 0; s < 4 && band_size == 0; ++s) {
    qt_.side_neighbours(c, s, nb_);
    for (std::uint32_t nbr : nb_)
      if (!interior_[nbr] && qt_.cells()[nbr].key.level > level) band_size = qt_.size(qt_.cells()[nbr].key);
  }
  if (band_size == 0) return false;
  const Point lo = qt_.lower_left(qt_.cells()[c].key);
  const double g = qt_.size(qt_.cells()[c].key);
  for (std::uint32_t v : ft_.vertices_near(c)) {
    const Point& p = bd.vertices[v];
    const int turn = geometry::orient2d(bd.vertices[bd.edges[bd.prev_edge[v]].a], p,
                                        bd.vertices[bd.edges[bd.next_edge[v]].b]);
    if (turn > 0) continue;
    const double dx = std::max({lo.x - p.x, 0.0, p.x - lo.x - g});
    const double dy = std::max({lo.y - p.y, 0.0, p.y - lo.y - g});
    if (std::max(dx, dy) < 3 * band_size) return true;
  }
  return false;
}

void Classifier::update_split_sets(bool all) {
  auto consider = [&](std::uint32_t c) {
    coarse_leaves_.erase(c);
    tooth_leaves_.erase(c);
    vertex_coarse_leaves_.erase(c);
    if (!qt_.is_leaf(c)) return;
    if (!interior_[c] && in_domain(c)) {
      if (coarse_behind(c)) coarse_leaves_.insert(c);
      if (tooth_candidate(c) && tooth_trigger(c) < opt_.tooth_generations) tooth_leaves_.insert(c);
    }
    if (interior_[c] && !ft_.vertices_near(c).empty() && coarse_beside_vertex(c))
      vertex_coarse_leaves_.insert(c);
  };
  if (all) {
    coarse_leaves_.clear();
    tooth_leaves_.clear();
    vertex_coarse_leaves_.clear();
    for (std::uint32_t c : leaves_) consider(c);
  } else {
    // A cell beside several new leaves is listed once for each of them.
    std::sort(dirty_.begin(), dirty_.end());
    dirty_.erase(std::unique(dirty_.begin(), dirty_.end()), dirty_.end());
    for (std::uint32_t c : dirty_) consider(c);
  }
  dirty_.clear();
}

Classification Classifier::run() {
  const auto& boundary = ft_.boundary();
  int staircase_rounds = 0;  // rounds that ended in the staircase matching's splits
  for (int round = 0; round < opt_.max_rounds; ++round) {
    classify_leaves();
    // The band must not be coarser than the staircase behind it: a band
    // leaf with a smaller interior leaf on its side away from the boundary
    // would make the band several staircase steps thick (slivers). Split it.
    // (Only "behind", not beside: beside is a step of the staircase, and
    // splitting there would spread the small size along the whole edge.)
    {
      const std::vector<std::uint32_t> coarse(coarse_leaves_.begin(), coarse_leaves_.end());
      if (split_all(coarse)) continue;
    }
    // Near slanted edges the staircase must not step away from the ring
    // where the cell size changes: a band leaf (whether the ring crosses it
    // or not) that has a finer interior leaf beside it and a child far
    // enough from the boundary to be interior at its size is a "tooth"
    // (CONSTRUCTIONS.md section 1): the staircase climbs a wall of small
    // cells around it, and the band behind it is two or three small cells
    // deep with no ring point in front of the wall. Split it. A few
    // generations only (ClassifyOptions::tooth_generations): a finer neighbour that is a
    // split tooth's child of a later generation does not count, or the small
    // size crawls along the whole edge, one cell per round
    // (square_with_crack.txt's thin slit gives every band cell along it an
    // interior-able child; without a limit the classifier gave up after 400
    // rounds). Rectilinear rings (rect_band) keep their tree: only leaves
    // near an edge of a ring with slanted edges split, its axis-parallel
    // edges included, since the general band meshes them too (CG:SHOP
    // simple-polygon_100_6101abad had no band under a horizontal edge while
    // only slanted edges counted; ring_band_test.cpp). That costs triangles
    // where the crawl follows such an edge: polygon_test_02.dat 2,043 ->
    // 8,280, square_with_crack.txt 15,905 -> 34,858; excluding crossed
    // leaves there keeps those counts but loses a census case.
    {
      std::vector<std::pair<std::uint32_t, int>> teeth;  // cell, generation of its trigger
      for (std::uint32_t c : tooth_leaves_) teeth.push_back({c, tooth_trigger(c)});
      std::vector<std::uint32_t> cells;
      for (const auto& t : teeth) cells.push_back(t.first);
      if (split_all(cells)) {
        mark_generations(teeth);
        continue;
      }
    }
    // The acute wedges need about evenly spaced points on their cuts.
    if (split_all(uneven_cut_base_leaves())) continue;
    // Beside a reflex or straight vertex, the vertex region takes the side
    // midpoints of the staircase cells (rect_band.hpp; without them its
    // worst angle drops from 26.4 to 20 degrees in the census): interior
    // leaves there must not be larger than the band leaves next to them.
    {
      const std::vector<std::uint32_t> coarse(vertex_coarse_leaves_.begin(), vertex_coarse_leaves_.end());
      if (split_all(coarse)) continue;
    }
    // A column of interior leaves one leaf wide that ends in a channel of
    // band: split the leaf beyond its tip (deep_column_tips). The leaves
    // are listed once for it and the staircase stage.
    leaves_ = qt_.leaves();
    if (opt_.deep_column_tips) {
      const std::vector<std::pair<std::uint32_t, int>> tips = deep_column_tips();
      std::vector<std::uint32_t> cells;
      for (const auto& t : tips) cells.push_back(t.first);
      if (split_all(cells)) {
        mark_generations(tips);
        continue;
      }
    }
    std::vector<StairEdge> edges;
    std::vector<std::vector<std::uint32_t>> loops;
    std::vector<int> ring_loop;
    std::vector<std::uint32_t> to_split;
    bool matched = false;
    reclassify_all_ = true;  // pinches, pockets and islands change interior_
    demote_crawl_ends();
    if (opt_.demote_pocket_flanks) demote_pocket_flanks();
    for (int pass = 0; pass < 200; ++pass) {
      remove_pinches(edges, loops);
      if (match(edges, loops, ring_loop, to_split)) {
        matched = true;
        break;
      }
      if (!to_split.empty()) break;
    }
    if (!matched) {
      if (!split_all(to_split)) throw MeshingError("internal: staircase matching does not settle");
      if (++staircase_rounds > opt_.max_staircase_rounds)
        throw detail::NoTriangulation(
            "the staircase did not match the rings after " + std::to_string(opt_.max_staircase_rounds) +
                " rounds of splits (the last cell split was at " + geometry::format_point(last_split_) + ")",
            last_split_);
      continue;
    }
    Classification result;
    result.interior = interior_;
    result.leaves = leaves_;
    result.stairs.resize(boundary.num_rings);
    for (std::uint32_t r = 0; r < boundary.num_rings; ++r) {
      for (std::uint32_t e : loops[static_cast<std::size_t>(ring_loop[r])]) {
        const StairEdge& se = edges[e];
        const double g = qt_.size(qt_.cells()[se.owner].key);
        result.stairs[r].vertices.push_back(StairVertex{se.a, false, -1, -1, se.owner, g});
        if (se.has_mid)
          result.stairs[r].vertices.push_back(
              StairVertex{se.mid, true, static_cast<std::int64_t>(se.owner), se.side, se.owner, g});
      }
    }
    return result;
  }
  // Where the refinement still went on: a crawl of tooth generations along
  // a thin part, as a rule. A refusal for want of a construction (the
  // bands of such a part have none), so the ladder of nicemesh::mesh goes
  // on to its next run (engine_stages.hpp).
  throw detail::NoTriangulation(
      "could not separate the boundary bands of the rings after " + std::to_string(opt_.max_rounds) +
          " refinement rounds (the last cell split was at " + geometry::format_point(last_split_) + ")",
      last_split_);
}

}  // namespace

Classification classify(FeatureTree& tree, const ClassifyOptions& options) {
  // tooth_generation_ stores 1 + a generation below the limit in 16 bits.
  if (options.tooth_generations < 1 || options.tooth_generations >= 65535)
    throw std::invalid_argument("ClassifyOptions::tooth_generations must be from 1 to 65,534");
  Classifier c(tree, options);
  return c.run();
}

}  // namespace nicemesh::regions
