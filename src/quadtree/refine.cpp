#include "quadtree/refine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "geometry/predicates.hpp"

namespace nicemesh::quadtree {
namespace {

// The wedge rule of acute vertices (FeatureTree::acute_wedge_too_coarse):
// cells beside both edges at distance d from the vertex are at most
// kAcuteWedgeCells * d * tan(theta / 2), beyond kAcuteTipKeepOut of the
// shorter edge. With 0.7 and a quarter, vertices of 60 to 66 degrees kept
// cells as large as the cut vAB itself up to the tip region, and the band
// between AB and the staircase was two cells deep there, with angles of 19
// degrees at best (stars with holes 5004: a 63.5-degree vertex, cells of
// 0.25, the staircase 0.55 from the leg point A, 19.6 degrees; moderate
// 1369, a 65.8-degree vertex, 19.1). Measured on the nine domains refused
// by the property runs before: a keep-out of an eighth meshes moderate
// 1369 and near-collinear 7009, and with 0.5 as well stars with holes 1373
// and 5004 (0.5 with a quarter: not 5004; a sixteenth: the same four). On
// the 37 CGAL-table files 2.4 % more triangles in all, the median ratio and
// every smallest angle unchanged; the census's acute 45-89 row 28.50 ->
// 28.23 degrees, its worst row unchanged. The long run of 10,003: 1369 and
// 1373 mesh, but stars with holes 1359 and moderate 2391, beside vertices
// of 62 degrees, are refused with it (19.6 and 14.5 degrees; they meshed
// before): the rule moves the staircase near such tips, it does not give
// the band a construction for them. Since session 22 vertices below 63
// degrees are cut (68 since session 26: acute_cut.hpp, kCutAcuteBelowDeg)
// and both mesh; the quadtree is built on the reduced domain, so the rule
// now sees the acute vertices of 68 to 90 degrees only.
constexpr double kAcuteWedgeCells = 0.5;
constexpr double kAcuteTipKeepOut = 0.125;

// The vertices of a chain (FeatureTree::long_edge_chain) are within this
// many degrees of straight: every interior angle from 91 to 269 degrees,
// neither a right angle nor sharper.
constexpr double kChainDeviationDeg = 89.0;

}  // namespace

using detail::squared_distance_segment_box;
using detail::squared_distance_to_segment;

FeatureTree::FeatureTree(const detail::Boundary& boundary, const RefineOptions& options)
    : boundary_(boundary), options_(options), tree(boundary.lo, boundary.hi) {
  tree.set_max_cells(options.max_cells);
  Features root;
  root.edges = static_cast<std::uint32_t>(boundary_.edges.size());
  root.verts = static_cast<std::uint32_t>(boundary_.vertices.size());
  features_.push_back(root);
  for (std::uint32_t e = 0; e < root.edges; ++e) pool_.push_back(e);
  for (std::uint32_t v = 0; v < root.verts; ++v) pool_.push_back(v);
  status_.push_back(CentreStatus::unknown);
  slanted_ring_ = boundary_.slanted_rings();
  // Acute vertices, for acute_wedge_too_coarse. The tip (within
  // kAcuteTipKeepOut of the shorter edge) is left to the band's cut, else
  // the rule would refine towards the vertex without end.
  acute_tips_.assign(boundary_.vertices.size(), AcuteTip{});
  for (std::uint32_t v = 0; v < boundary_.vertices.size(); ++v) {
    const double theta = boundary_.interior_angle_deg(v);
    if (theta >= 90.0) continue;
    const Point& p = boundary_.vertices[v];
    const Point& u = boundary_.vertices[boundary_.edges[boundary_.prev_edge[v]].a];
    const Point& w = boundary_.vertices[boundary_.edges[boundary_.next_edge[v]].b];
    acute_tips_[v] = {
        std::tan(theta * (3.14159265358979323846 / 360.0)),
        kAcuteTipKeepOut * std::min(std::hypot(u.x - p.x, u.y - p.y), std::hypot(w.x - p.x, w.y - p.y))};
  }
  tree.on_split = [this](std::uint32_t p, const std::array<std::uint32_t, 4>& kids) { on_split(p, kids); };
  reserve_for_max_cell();
}

void FeatureTree::reserve_for_max_cell() {
  // With a size bound the interior is a grid of cells no larger than
  // max_cell: about area / g^2 leaves, 4/3 as many cells, for the largest
  // cell side g <= max_cell. Room for them up front spares the copies and
  // fresh pages of the arrays growing by doubling (on disk5000 at 6 million
  // triangles this took the quadtree stage from 1.62 to 1.31 s).
  // Reserved room that is never used costs address space only.
  if (!std::isfinite(options_.max_cell) || options_.max_cell <= 0) return;
  double twice_area = 0;  // outer rings counter-clockwise, holes clockwise
  for (const auto& e : boundary_.edges) {
    const Point& a = boundary_.vertices[e.a];
    const Point& b = boundary_.vertices[e.b];
    twice_area += a.x * b.y - a.y * b.x;
  }
  std::uint32_t level = 0;
  while (level < tree.max_level() && tree.cell_size(level) > options_.max_cell) ++level;
  const double g = tree.cell_size(level);
  const double cells = std::fabs(twice_area) / 2 / (g * g) * (4.0 / 3.0) * 1.1;
  constexpr double kMaxReserve = 1 << 28;  // 268 million cells: beyond that, let the arrays grow
  if (cells > 1024 && cells < kMaxReserve) {
    const auto n = static_cast<std::size_t>(cells);
    tree.reserve(n);
    features_.reserve(n);
    status_.reserve(n);
  }
}

void FeatureTree::on_split(std::uint32_t parent, const std::array<std::uint32_t, 4>& kids) {
  const std::size_t need = tree.cells().size();
  features_.resize(need);
  status_.resize(need, CentreStatus::unknown);
  const Features pf = features_[parent];
  for (std::uint32_t kid : kids) {
    const CellKey& k = tree.cells()[kid].key;
    const Point lo = grown_lo(k), hi = grown_hi(k);
    Features f;
    f.begin = static_cast<std::uint32_t>(pool_.size());
    // Indices, not iterators: push_back may move the pool.
    for (std::uint32_t x = 0; x < pf.edges; ++x) {
      const std::uint32_t e = pool_[pf.begin + x];
      const auto& ed = boundary_.edges[e];
      if (squared_distance_segment_box(boundary_.vertices[ed.a], boundary_.vertices[ed.b], lo, hi) == 0)
        pool_.push_back(e);
    }
    f.edges = static_cast<std::uint32_t>(pool_.size() - f.begin);
    for (std::uint32_t x = 0; x < pf.verts; ++x) {
      const std::uint32_t v = pool_[pf.begin + pf.edges + x];
      const Point& p = boundary_.vertices[v];
      if (p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y) pool_.push_back(v);
    }
    f.verts = static_cast<std::uint32_t>(pool_.size() - f.begin - f.edges);
    if (pool_.size() > std::numeric_limits<std::uint32_t>::max())
      throw MeshingError("quadtree feature lists exceed 2^32 entries", tree.centre(k));
    features_[kid] = f;
  }
}

// Inside the wedge of an acute vertex the two edges are adjacent, so the
// clearance rule never separates them; away from the vertex they are as
// good as non-adjacent. A cell at distance d >= g from the vertex that sees
// both edges is split while g > kAcuteWedgeCells * d * tan(theta / 2) (and
// d is beyond the tip, kAcuteTipKeepOut): the wedge is then wide enough for
// interior cells between the two edge bands, and the band construction
// only has to cut off the tip (paper section 6.1).
bool FeatureTree::acute_wedge_too_coarse(std::uint32_t c, std::uint32_t e, std::uint32_t f) const {
  const auto& ee = boundary_.edges[e];
  const auto& fe = boundary_.edges[f];
  std::uint32_t v;
  if (ee.b == fe.a)
    v = ee.b;
  else if (fe.b == ee.a)
    v = fe.b;
  else
    return false;
  const AcuteTip& tip = acute_tips_[v];
  if (tip.half_tan == 0) return false;  // not an acute vertex
  const Point& p = boundary_.vertices[v];
  const CellKey& k = tree.cells()[c].key;
  const Point lo = tree.lower_left(k);
  const double g = tree.size(k);
  const double dx = std::max({lo.x - p.x, 0.0, p.x - lo.x - g});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - lo.y - g});
  const double d = std::hypot(dx, dy);
  return d >= g && d >= tip.keep_out && g > kAcuteWedgeCells * d * tip.half_tan;
}

// The split rules below keep one vertex, or two adjacent edges, per cell
// neighbourhood: vertices 1.5 cell sides apart at least, and so cells of
// about a sixth of the edge length where a ring has short edges, although
// nothing there is close to anything but its ring neighbours (the paper's
// local feature size at such a vertex is about the edge length). A
// neighbourhood that holds only a chain of long edges is left alone:
// consecutive edges of one ring, each at least chain_edge_cells sides long
// (chain_reflex_edge_cells at a reflex end), every vertex between two of
// them within kChainDeviationDeg of straight. With edges of 3 sides at
// least the neighbourhood (4 sides wide) holds at most two vertices of the
// chain where they are within 30 degrees of straight, and up to four
// around sharper turns. Only on rings with a slanted edge (the general band
// program, which fans every vertex above 90 degrees); rect_band's census
// assumes the split rules. The length is about room between the classifier's clearances at
// the two ends (ClassifyOptions: 1 cell at convex slanted vertices, 1.5 at
// reflex ones) for a level piece of staircase.
//
// Measured first on nearly straight chains (vertices within 30 degrees of
// straight), on regular n-gons, edges of 1.57 to 7.5: edges of 3.1 to 3.8
// cells mesh, and edges of 1.6 to 2.5 cells (a rule of 1.5 or 1.6) gave
// bands with no non-obtuse triangulation (400-gon, the 50-gon holes of the
// disk5000 benchmark) or angles of 7.9 degrees (5,000-gon). With 3 cells at
// reflex vertices too, five near-collinear domains of the long run of
// 10,003 were refused for angles of 18 to 19.9 degrees at staircase notches
// between vertices that alternate between 179.99 and 180.01 degrees (1496
// 1713 1827 2110 2218; 1713: an edge of 3.6 cells); with 4 they mesh. Then
// the range of angles, on the 37 CGAL-table files (median ratio, triangles
// in all): within 30 degrees 102.9, 1,378,485; 45 and 60 102.2; 75 98.3;
// 89 98.0, 1,308,661 (up to 39 % fewer on a file, no smallest angle lower).
bool FeatureTree::long_edge_chain(std::uint32_t c, std::span<const std::uint32_t> el) const {
  const double min_edge_cells = options_.chain_edge_cells;
  if (min_edge_cells <= 0 || el.size() < 2) return false;
  const auto& b = boundary_;
  const std::uint32_t ring = b.edges[el[0]].ring;
  if (!slanted_ring_[ring]) return false;
  for (std::uint32_t e : el)
    if (b.edges[e].ring != ring) return false;
  const auto listed = [&](std::uint32_t e) { return std::find(el.begin(), el.end(), e) != el.end(); };
  const auto before = [&](std::uint32_t e) { return b.prev_edge[b.edges[e].a]; };
  // The chain's first edge; a whole ring in the list is no chain.
  std::uint32_t first = el[0];
  for (std::size_t steps = 0; listed(before(first)); ++steps) {
    if (steps == el.size()) return false;
    first = before(first);
  }
  const double g = tree.size(tree.cells()[c].key);
  std::size_t length = 0;
  for (std::uint32_t e = first;; e = b.next_edge[b.edges[e].b]) {
    ++length;
    const Point& p = b.vertices[b.edges[e].a];
    const Point& q = b.vertices[b.edges[e].b];
    const bool at_reflex = b.reflex(b.edges[e].a) || b.reflex(b.edges[e].b);
    const double min_edge = (at_reflex ? options_.chain_reflex_edge_cells : min_edge_cells) * g;
    if (std::hypot(q.x - p.x, q.y - p.y) < min_edge) return false;
    if (!listed(b.next_edge[b.edges[e].b])) break;
    if (std::fabs(b.interior_angle_deg(b.edges[e].b) - 180.0) > kChainDeviationDeg) return false;
  }
  // Every listed edge on the chain (not two chains of one ring).
  return length == el.size();
}

bool FeatureTree::wants_split(std::uint32_t c) {
  const auto el = edges_near(c);
  const CellKey& k = tree.cells()[c].key;
  // Two vertices, or edges that are not all adjacent: split, unless they
  // are a chain of long edges (checked only here, where the counts would
  // split: this runs for every cell the refinement makes).
  bool crowded = features_[c].verts >= 2 || el.size() >= 4;
  if (el.size() == 3)
    crowded = crowded || !(boundary_.edges_adjacent(el[0], el[1]) && boundary_.edges_adjacent(el[1], el[2]) &&
                           boundary_.edges_adjacent(el[0], el[2]));
  if (el.size() == 2) crowded = crowded || !boundary_.edges_adjacent(el[0], el[1]);
  if (crowded) return !long_edge_chain(c, el) || tree.size(k) > options_.max_cell;
  if (el.size() == 2 && acute_wedge_too_coarse(c, el[0], el[1])) return true;
  if (tree.size(k) > options_.max_cell) {
    if (!el.empty()) return true;
    if (centre_status(c) == CentreStatus::inside) return true;
  }
  return false;
}

CentreStatus FeatureTree::decide(const Point& p, std::uint32_t e) const {
  const auto& ed = boundary_.edges[e];
  const Point& a = boundary_.vertices[ed.a];
  const Point& b = boundary_.vertices[ed.b];
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double t = ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
  if (t > 1e-9 && t < 1 - 1e-9) {
    const int o = geometry::orient2d(a, b, p);
    return o > 0 ? CentreStatus::inside : o < 0 ? CentreStatus::outside : CentreStatus::on_boundary;
  }
  // Nearest point is (about) a vertex: decide with the wedge at the vertex.
  const std::uint32_t v = t <= 0.5 ? ed.a : ed.b;
  const auto& in = boundary_.edges[boundary_.prev_edge[v]];
  const auto& out = boundary_.edges[boundary_.next_edge[v]];
  const Point& u = boundary_.vertices[in.a];
  const Point& c = boundary_.vertices[v];
  const Point& w = boundary_.vertices[out.b];
  if (p == c) return CentreStatus::on_boundary;
  const int l1 = geometry::orient2d(u, c, p), l2 = geometry::orient2d(c, w, p);
  const bool convex = geometry::orient2d(u, c, w) >= 0;
  if (convex) {
    if (l1 > 0 && l2 > 0) return CentreStatus::inside;
    if (l1 < 0 || l2 < 0) {
      // On the far side of one line; outside unless exactly on a segment.
      if ((l1 == 0 && geometry::on_segment(p, u, c)) || (l2 == 0 && geometry::on_segment(p, c, w)))
        return CentreStatus::on_boundary;
      return CentreStatus::outside;
    }
    return (geometry::on_segment(p, u, c) || geometry::on_segment(p, c, w)) ? CentreStatus::on_boundary
                                                                            : CentreStatus::outside;
  }
  if (l1 > 0 || l2 > 0) {
    if ((l1 == 0 && geometry::on_segment(p, u, c)) || (l2 == 0 && geometry::on_segment(p, c, w)))
      return CentreStatus::on_boundary;
    return CentreStatus::inside;
  }
  if (geometry::on_segment(p, u, c) || geometry::on_segment(p, c, w)) return CentreStatus::on_boundary;
  return CentreStatus::outside;
}

CentreStatus FeatureTree::point_status(const Point& p, std::uint32_t cell) {
  std::int64_t c = cell;
  while (c >= 0) {
    const auto el = edges_near(static_cast<std::uint32_t>(c));
    const CellKey& k = tree.cells()[c].key;
    const double g = tree.size(k);
    // The grown cell contains the disc of radius reach*g around any point of
    // the cell: an edge that near is in the list.
    const std::int64_t up = tree.parent(static_cast<std::uint32_t>(c));
    const double radius = up < 0 ? std::numeric_limits<double>::infinity() : options_.reach * g;
    double best = radius * radius;
    std::int64_t best_e = -1;
    for (std::uint32_t e : el) {
      const auto& ed = boundary_.edges[e];
      const double d = squared_distance_to_segment(p, boundary_.vertices[ed.a], boundary_.vertices[ed.b]);
      if (d <= best) {
        best = d;
        best_e = e;
      }
    }
    if (best_e >= 0) return decide(p, static_cast<std::uint32_t>(best_e));
    if (up < 0) return CentreStatus::outside;  // no boundary at all
    // No feature within reach: p has the status of every point of the disc
    // of radius reach*g around it. The parent's centre is a corner of this
    // cell, within g*sqrt(2) of p, so for reach >= sqrt(2) it is in that
    // disc: take its status, which is cached (each cell's is computed once).
    // With a smaller reach (the coarse cells of nicemesh::mesh's first run,
    // 0.75) it is in the disc where p is near enough to it, as the cell's
    // own centre is (g / sqrt(2) away); 0.9 of the radius leaves room for
    // the rounding of the distances. Without this the coarse run decided
    // every centre from an ancestor's long lists: issue 3's disk at 5.9
    // million triangles took 1.27 s of quadtree and 3.36 s of regions,
    // against 0.26 and 0.38 with the default cells.
    if (options_.reach * options_.reach >= 2) return centre_status(static_cast<std::uint32_t>(up));
    const Point q = tree.centre(tree.cells()[up].key);
    const double dq = (p.x - q.x) * (p.x - q.x) + (p.y - q.y) * (p.y - q.y);
    if (dq <= 0.81 * radius * radius) return centre_status(static_cast<std::uint32_t>(up));
    // A smaller reach: decide p itself with the parent's lists (supersets).
    c = up;
  }
  return CentreStatus::outside;
}

CentreStatus FeatureTree::centre_status(std::uint32_t cell) {
  if (status_[cell] != CentreStatus::unknown) return status_[cell];
  const Point p = tree.centre(tree.cells()[cell].key);
  status_[cell] = point_status(p, cell);
  return status_[cell];
}

double FeatureTree::distance_to_boundary(std::uint32_t c) const {
  const CellKey& k = tree.cells()[c].key;
  const Point lo = tree.lower_left(k);
  const double g = tree.size(k);
  const Point hi{lo.x + g, lo.y + g};
  double best = options_.reach * g;
  best *= best;
  for (std::uint32_t e : edges_near(c)) {
    const auto& ed = boundary_.edges[e];
    best = std::min(best,
                    squared_distance_segment_box(boundary_.vertices[ed.a], boundary_.vertices[ed.b], lo, hi));
  }
  return std::sqrt(best);
}

std::uint32_t FeatureTree::leaf_containing(const Point& p) const {
  std::uint32_t c = 0;
  CellKey k{0, 0, 0};
  while (!tree.is_leaf(c)) {
    const Point mid = tree.centre(k);
    const std::uint64_t di = p.x >= mid.x ? 1 : 0, dj = p.y >= mid.y ? 1 : 0;
    k = CellKey{2 * k.i + di, 2 * k.j + dj, k.level + 1};
    c = tree.child(c, dj != 0 ? (di != 0 ? 2 : 3) : (di != 0 ? 1 : 0));
  }
  return c;
}

std::vector<std::uint32_t> FeatureTree::leaves_along(const Point& a, const Point& b,
                                                     std::size_t max_leaves) const {
  std::vector<std::uint32_t> out;
  const double dx = b.x - a.x, dy = b.y - a.y, len = std::hypot(dx, dy);
  if (max_leaves == 0) return out;
  if (!(len > 0)) return {leaf_containing(a)};
  for (double t = 0;;) {
    const Point p = t >= 1 ? b : Point{a.x + t * dx, a.y + t * dy};
    const std::uint32_t c = leaf_containing(p);
    if (out.empty() || out.back() != c) {
      if (out.size() == max_leaves) break;
      out.push_back(c);
    }
    if (t >= 1) break;
    // Where the segment leaves c, then a little beyond (leaf_containing
    // takes the upper-right leaf on a side, the one just left when the
    // segment runs down or to the left); at least one ulp further, so the
    // walk ends however small the leaves are against the segment.
    const CellKey k = tree.cells()[c].key;
    const Point lo = tree.lower_left(k);
    const double g = tree.size(k);
    double exit = 1;
    if (dx > 0) exit = std::min(exit, (lo.x + g - a.x) / dx);
    if (dx < 0) exit = std::min(exit, (lo.x - a.x) / dx);
    if (dy > 0) exit = std::min(exit, (lo.y + g - a.y) / dy);
    if (dy < 0) exit = std::min(exit, (lo.y - a.y) / dy);
    const double next = std::max(exit, t) + 1e-6 * g / len;
    t = std::min(1.0, next > t ? next : std::nextafter(t, 2.0));
  }
  return out;
}

namespace {
// Scanning the newer cells pays while they are few (a classification
// round splits a few teeth); past that, the block is looked at again.
// Regions stage of earcut's issue35.json: 3.6 s looking at every block,
// 2.3 s with this limit, 2.5 s with 256, 3.0 s with 4096.
constexpr std::size_t kMaxScan = 1024;

struct CellBox {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  void add(const CellBox& b) {
    x0 = std::min(x0, b.x0);
    y0 = std::min(y0, b.y0);
    x1 = std::max(x1, b.x1);
    y1 = std::max(y1, b.y1);
  }
  // The same strict test as block_unchanged's per box: a box that meets
  // [lo, hi] so makes the union meet it so too.
  bool meets(const Point& lo, const Point& hi) const {
    return x0 < hi.x && x1 > lo.x && y0 < hi.y && y1 > lo.y;
  }
};

// The box of the cell split to make cell c (cells after the root come in
// fours, the children of one split: indices 4m + 1 to 4m + 4).
CellBox split_box(const Quadtree& tree, std::size_t c) {
  const CellKey& k = tree.cells()[c].key;
  const CellKey parent{k.i >> 1, k.j >> 1, k.level - 1};
  const Point lo = tree.lower_left(parent);
  const double g = tree.size(parent);
  return {lo.x, lo.y, lo.x + g, lo.y + g};
}
}  // namespace

// For one pass of refine_vertex_blocks: suffix[m] is the union of the split
// boxes of cells first + 4m to n0 (the cells when the pass began, the last
// kMaxScan of them), `fresh` that of the cells made during the pass (up to
// fresh_upto). The union of the boxes a block's scan would look at is
// within the two, so where they miss the block the scan would find nothing.
struct FeatureTree::SplitBoxes {
  std::size_t first = 1, n0 = 1, fresh_upto = 1;
  std::vector<CellBox> suffix;
  CellBox fresh;
  explicit SplitBoxes(const Quadtree& tree) : n0(tree.cells().size()), fresh_upto(n0) {
    first = n0 > kMaxScan + 1 ? n0 - kMaxScan : 1;  // both 1 mod 4, as every cell count is
    suffix.resize((n0 - first) / 4 + 1);
    for (std::size_t m = suffix.size() - 1; m-- > 0;) {
      suffix[m] = suffix[m + 1];
      suffix[m].add(split_box(tree, first + 4 * m));
    }
  }
  // The union for the cells from `since` (at least first) to now.
  CellBox since(const Quadtree& tree, std::size_t since_cells) {
    for (; fresh_upto < tree.cells().size(); fresh_upto += 4) fresh.add(split_box(tree, fresh_upto));
    CellBox u = fresh;
    if (since_cells < n0) u.add(suffix[(since_cells - first) / 4]);
    return u;
  }
};

bool FeatureTree::block_unchanged(const DoneBlock& d, SplitBoxes& split) const {
  const auto& cells = tree.cells();
  if (d.cells_then == 0) return false;
  if (cells.size() - d.cells_then > kMaxScan) return false;
  if (!split.since(tree, d.cells_then).meets(d.lo, d.hi)) return true;
  for (std::size_t c = d.cells_then; c < cells.size(); c += 4)
    if (split_box(tree, c).meets(d.lo, d.hi)) return false;
  return true;
}

bool FeatureTree::refine_vertex_blocks(bool backwards) {
  bool changed = false;
  const int b = options_.vertex_block;
  const auto n = static_cast<std::uint32_t>(boundary_.vertices.size());
  done_blocks_.resize(n);
  SplitBoxes split(tree);
  for (std::uint32_t q = 0; q < n; ++q) {
    const std::uint32_t v = backwards ? n - 1 - q : q;
    if (block_unchanged(done_blocks_[v], split)) continue;
    for (;;) {
      const std::uint32_t leaf = leaf_containing(boundary_.vertices[v]);
      const CellKey k = tree.cells()[leaf].key;
      bool finer = false;
      for (int dj = -b; dj <= b && !finer; ++dj)
        for (int di = -b; di <= b && !finer; ++di) {
          const std::int64_t i = static_cast<std::int64_t>(k.i) + di, j = static_cast<std::int64_t>(k.j) + dj;
          const std::int64_t n = std::int64_t{1} << k.level;
          if (i < 0 || j < 0 || i >= n || j >= n) continue;
          const CellKey q{static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j), k.level};
          if (tree.find_containing_from(leaf, q) < 0) finer = true;
        }
      if (finer) {
        tree.split(leaf);
        changed = true;
        continue;
      }
      std::vector<std::uint32_t> created;
      tree.refine_region(k.level, static_cast<std::int64_t>(k.i) - b, static_cast<std::int64_t>(k.j) - b,
                         static_cast<std::int64_t>(k.i) + b, static_cast<std::int64_t>(k.j) + b, &created);
      if (!created.empty()) changed = true;
      const Point lo = tree.lower_left(k);
      const double g = tree.size(k);
      done_blocks_[v] = {static_cast<std::uint32_t>(tree.cells().size()),
                         {lo.x - b * g, lo.y - b * g},
                         {lo.x + (b + 1) * g, lo.y + (b + 1) * g}};
      break;
    }
  }
  return changed;
}

void FeatureTree::refine() {
  // 1. Split rules, top-down from every leaf made since the last call (the
  // older ones satisfied them already, and the rules only get easier to
  // satisfy for smaller cells).
  std::vector<std::uint32_t> work;
  for (std::uint32_t c = refined_upto_; c < tree.cells().size(); ++c)
    if (tree.is_leaf(c)) work.push_back(c);
  while (!work.empty()) {
    const std::uint32_t c = work.back();
    work.pop_back();
    if (!tree.is_leaf(c) || !wants_split(c)) continue;
    const auto kids = tree.split(c);
    work.insert(work.end(), kids.begin(), kids.end());
  }
  // 2. Vertex blocks and balance, until both hold.
  for (int round = 0; round < 64; ++round) {
    const std::size_t before = tree.cells().size();
    // Alternate directions: a block refined late must reach the blocks of
    // the vertices before it too (src/quadtree/refine_test.cpp).
    refine_vertex_blocks(round % 2 == 1);
    tree.balance();
    if (tree.cells().size() == before) {
      refined_upto_ = static_cast<std::uint32_t>(tree.cells().size());
      return;
    }
  }
  throw MeshingError("quadtree refinement did not settle (vertex blocks vs. balance)");
}

}  // namespace nicemesh::quadtree
