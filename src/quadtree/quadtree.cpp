#include "quadtree/quadtree.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "geometry/format.hpp"

namespace nicemesh::quadtree {

namespace {

// Child index (0 ll, 1 lr, 2 ur, 3 ul) from the x and y bits.
inline std::uint32_t quadrant(std::uint64_t di, std::uint64_t dj) {
  return dj != 0 ? (di != 0 ? 2u : 3u) : (di != 0 ? 1u : 0u);
}

}  // namespace

Quadtree::Quadtree(Point lo, Point hi) {
  const double extent = std::max(hi.x - lo.x, hi.y - lo.y);
  const double margin = extent / 4;
  double s = std::exp2(std::ceil(std::log2(extent * 1.5)));
  for (;;) {
    // Corner at a multiple of s/4: still an exact multiple of every cell
    // side below the second level, and such a square always fits once
    // s >= 2 * (extent + 2 * margin).
    const double q = s / 4;
    origin_.x = std::floor((lo.x - margin) / q) * q;
    origin_.y = std::floor((lo.y - margin) / q) * q;
    if (origin_.x + s >= hi.x + margin && origin_.y + s >= hi.y + margin) break;
    s *= 2;
  }
  root_size_ = s;
  // Deepest level whose half-cell offsets are still exact doubles at the
  // magnitude of the root's corners.
  const double m = std::max({std::fabs(origin_.x), std::fabs(origin_.x + s), std::fabs(origin_.y),
                             std::fabs(origin_.y + s)});
  int e = 0;
  std::frexp(m, &e);  // m = f * 2^e, f in [0.5, 1): exponent of m is e - 1
  const int s_exp = static_cast<int>(std::lround(std::log2(s)));
  const int limit = s_exp - (e - 1) + 51;
  max_level_ = static_cast<std::uint32_t>(std::clamp(limit, 0, 60));
  level_size_.resize(max_level_ + 2);
  for (std::uint32_t l = 0; l < level_size_.size(); ++l) level_size_[l] = std::ldexp(s, -static_cast<int>(l));
  cells_.push_back(Cell{CellKey{0, 0, 0}, true, 0});
  parent_.push_back(0);
}

Point Quadtree::side_midpoint(const CellKey& k, int side) const {
  const double g = level_size_[k.level], h = level_size_[k.level + 1];
  Point p = lower_left(k);
  switch (side) {
    case kBottom: return {p.x + h, p.y};
    case kRight: return {p.x + g, p.y + h};
    case kTop: return {p.x + h, p.y + g};
    default: return {p.x, p.y + h};
  }
}

std::vector<std::uint32_t> Quadtree::leaves() const {
  std::size_t count = 0;
  for (const Cell& cell : cells_) count += cell.leaf ? 1 : 0;
  std::vector<std::uint32_t> out;
  out.reserve(count);
  for (std::uint32_t c = 0; c < cells_.size(); ++c)
    if (cells_[c].leaf) out.push_back(c);
  return out;
}

std::array<std::uint32_t, 4> Quadtree::split(std::uint32_t c) {
  const CellKey k = cells_[c].key;
  if (k.level + 1 > max_level_) {
    const Point p = lower_left(k);
    throw MeshingError("the quadtree would need cells smaller than the coordinates can represent exactly near (" +
                           std::to_string(p.x) + ", " + std::to_string(p.y) +
                           "): features too small relative to the coordinate magnitude",
                       p);
  }
  if (max_cells_ > 0 && cells_.size() + 4 > max_cells_) {
    const Point p = lower_left(k);
    throw MeshingError("the quadtree would need more than " + std::to_string(max_cells_) +
                           " cells (Options::max_cells), splitting a cell of side " +
                           geometry::format_number(level_size_[k.level]) + " at " +
                           geometry::format_point(p) + ": features too thin for their length",
                       p);
  }
  const auto first = static_cast<std::uint32_t>(cells_.size());
  cells_[c].leaf = false;
  cells_[c].first_child = first;
  const std::uint32_t l = k.level + 1;
  cells_.push_back(Cell{CellKey{2 * k.i, 2 * k.j, l}, true, 0});
  cells_.push_back(Cell{CellKey{2 * k.i + 1, 2 * k.j, l}, true, 0});
  cells_.push_back(Cell{CellKey{2 * k.i + 1, 2 * k.j + 1, l}, true, 0});
  cells_.push_back(Cell{CellKey{2 * k.i, 2 * k.j + 1, l}, true, 0});
  parent_.insert(parent_.end(), 4, c);
  const std::array<std::uint32_t, 4> kids{first, first + 1, first + 2, first + 3};
  if (on_split) on_split(c, kids);
  return kids;
}

std::uint32_t Quadtree::locate(std::uint32_t from, const CellKey& k) const {
  std::uint32_t a = from;
  // Up to the nearest ancestor-or-self of k (the root is one).
  for (;;) {
    const CellKey& ka = cells_[a].key;
    if (ka.level <= k.level) {
      const std::uint32_t d = k.level - ka.level;
      if ((k.i >> d) == ka.i && (k.j >> d) == ka.j) break;
    }
    a = parent_[a];
  }
  // Down along k's bits while the cell is split.
  for (;;) {
    const Cell& cell = cells_[a];
    if (cell.leaf || cell.key.level >= k.level) return a;
    const std::uint32_t d = k.level - cell.key.level - 1;
    a = cell.first_child + quadrant((k.i >> d) & 1, (k.j >> d) & 1);
  }
}

std::uint32_t Quadtree::locate_same_level(std::uint32_t from, const CellKey& k) const {
  // k is at from's level: their common ancestor is as many levels up as the
  // highest bit in which the coordinates differ.
  const CellKey& kf = cells_[from].key;
  const int up = std::bit_width((kf.i ^ k.i) | (kf.j ^ k.j));
  std::uint32_t a = from;
  for (int u = 0; u < up; ++u) a = parent_[a];
  for (int d = up - 1; d >= 0; --d) {
    const Cell& cell = cells_[a];
    if (cell.leaf) return a;
    a = cell.first_child + quadrant((k.i >> d) & 1, (k.j >> d) & 1);
  }
  return a;
}

std::uint32_t Quadtree::leaf_at_corner(std::uint32_t near, const CellKey& k) const {
  std::uint32_t a = cells_[near].key.level == k.level ? locate_same_level(near, k) : locate(near, k);
  // k itself split: its lower-left descendants all start at that corner.
  while (!cells_[a].leaf) a = cells_[a].first_child;
  return a;
}

std::int64_t Quadtree::find(const CellKey& k) const {
  if (!in_root(k)) return -1;
  const std::uint32_t a = locate(0, k);
  return cells_[a].key.level == k.level ? static_cast<std::int64_t>(a) : -1;
}

std::int64_t Quadtree::find_containing(const CellKey& k) const { return find_containing_from(0, k); }

std::int64_t Quadtree::find_containing_from(std::uint32_t near, const CellKey& k) const {
  if (!in_root(k)) return -1;
  // The deepest existing cell on k's path: a leaf at k's level or above, or
  // k itself split further.
  const std::uint32_t a = locate(near, k);
  return cells_[a].leaf ? static_cast<std::int64_t>(a) : -1;
}

namespace {
// Neighbour key across a side at the same level; false if outside the root.
bool across(const CellKey& k, int side, CellKey& out) {
  const std::uint64_t n = std::uint64_t{1} << k.level;
  out = k;
  switch (side) {
    case kBottom:
      if (k.j == 0) return false;
      out.j = k.j - 1;
      return true;
    case kRight:
      if (k.i + 1 >= n) return false;
      out.i = k.i + 1;
      return true;
    case kTop:
      if (k.j + 1 >= n) return false;
      out.j = k.j + 1;
      return true;
    default:
      if (k.i == 0) return false;
      out.i = k.i - 1;
      return true;
  }
}
}  // namespace

void Quadtree::collect_side_leaves(std::uint32_t q, int side, std::vector<std::uint32_t>& out) const {
  const Cell& cell = cells_[q];
  if (cell.leaf) {
    out.push_back(q);
    return;
  }
  // The two children of q that touch our side (q's opposite side), in CCW
  // order of our cell's boundary (bottom: left to right, right: bottom to
  // top, top: right to left, left: top to bottom).
  const std::uint32_t f = cell.first_child;
  switch (side) {
    case kBottom: collect_side_leaves(f + 3, side, out); collect_side_leaves(f + 2, side, out); break;
    case kRight: collect_side_leaves(f + 0, side, out); collect_side_leaves(f + 3, side, out); break;
    case kTop: collect_side_leaves(f + 1, side, out); collect_side_leaves(f + 0, side, out); break;
    default: collect_side_leaves(f + 2, side, out); collect_side_leaves(f + 1, side, out); break;
  }
}

void Quadtree::side_neighbours(std::uint32_t c, int side, std::vector<std::uint32_t>& out) const {
  out.clear();
  CellKey nk;
  if (!across(cells_[c].key, side, nk)) return;
  const std::uint32_t a = locate_same_level(c, nk);
  if (cells_[a].leaf) {
    out.push_back(a);  // same size or larger
    return;
  }
  collect_side_leaves(a, side, out);  // subdivided: its leaves along our side
}

void Quadtree::balance() {
  // Only cells made since the last balance can break it. FIFO order (a
  // vector with a read position).
  std::vector<std::uint32_t> queue;
  for (std::uint32_t c = balanced_upto_; c < cells_.size(); ++c)
    if (cells_[c].leaf) queue.push_back(c);
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::uint32_t c = queue[head];
    if (!cells_[c].leaf) continue;
    const CellKey k = cells_[c].key;
    if (k.level < 2) continue;
    // Every cell of level k.level-1 around the parent must exist (be a leaf
    // or subdivided): look at the 8 neighbours of the parent. Once that
    // holds for one child it holds for its siblings too (cells are never
    // removed), so each parent is looked at once.
    const std::uint32_t parent_cell = parent_[c];
    if (parent_cell >= neighbourhood_done_.size()) neighbourhood_done_.resize(cells_.size(), 0);
    if (neighbourhood_done_[parent_cell]) continue;
    neighbourhood_done_[parent_cell] = 1;
    const CellKey parent{k.i >> 1, k.j >> 1, k.level - 1};
    const std::int64_t n = std::int64_t{1} << parent.level;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const std::int64_t ni = static_cast<std::int64_t>(parent.i) + dx;
        const std::int64_t nj = static_cast<std::int64_t>(parent.j) + dy;
        if (ni < 0 || nj < 0 || ni >= n || nj >= n) continue;
        CellKey nk{static_cast<std::uint64_t>(ni), static_cast<std::uint64_t>(nj), parent.level};
        // Split coarser leaves down to nk's level.
        std::uint32_t leaf = locate_same_level(parent_cell, nk);
        for (;;) {
          // Exists at nk's level (leaf or split): done.
          if (!cells_[leaf].leaf || cells_[leaf].key.level >= nk.level) break;
          const auto kids = split(leaf);
          queue.insert(queue.end(), kids.begin(), kids.end());
          leaf = locate(leaf, nk);
        }
      }
    }
  }
  balanced_upto_ = static_cast<std::uint32_t>(cells_.size());
}

void Quadtree::refine_region(std::uint32_t level, std::int64_t i0, std::int64_t j0, std::int64_t i1,
                             std::int64_t j1, std::vector<std::uint32_t>* created) {
  const std::int64_t n = std::int64_t{1} << level;
  i0 = std::max<std::int64_t>(i0, 0);
  j0 = std::max<std::int64_t>(j0, 0);
  i1 = std::min<std::int64_t>(i1, n - 1);
  j1 = std::min<std::int64_t>(j1, n - 1);
  std::uint32_t near = 0;
  for (std::int64_t j = j0; j <= j1; ++j) {
    for (std::int64_t i = i0; i <= i1; ++i) {
      CellKey k{static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j), level};
      for (;;) {
        const std::int64_t leaf = find_containing_from(near, k);
        if (leaf < 0) break;
        near = static_cast<std::uint32_t>(leaf);
        if (cells_[leaf].key.level >= level) break;
        auto kids = split(static_cast<std::uint32_t>(leaf));
        if (created) created->insert(created->end(), kids.begin(), kids.end());
      }
    }
  }
}

}  // namespace nicemesh::quadtree
