// The balanced quadtree of paper section 4.
//
// Structure only: cells are addressed by (level, i, j) on a power-of-two
// root square whose corner is a multiple of its side, so every cell corner,
// side midpoint and centre is an exact double (checked when the tree is
// built; too deep a refinement for the coordinate magnitude is an error, not
// a silent rounding). What a cell means for the domain (inside, band, ...) is
// decided elsewhere (regions/).
//
// Storage is a pointer tree in one array: the four children of a cell are
// made together and stored consecutively (first_child .. first_child + 3, in
// the order ll, lr, ur, ul), and every cell knows its parent. Lookups by key
// walk the tree (from the root, or from a nearby cell for neighbours), so no
// hash map is needed and memory per cell is a few words.
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "util/huge_pages.hpp"

namespace nicemesh::quadtree {

struct CellKey {
  std::uint64_t i = 0;
  std::uint64_t j = 0;
  std::uint32_t level = 0;
  friend bool operator==(const CellKey& a, const CellKey& b) {
    return a.i == b.i && a.j == b.j && a.level == b.level;
  }
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = (k.i * 0x9E3779B97F4A7C15ull) ^ (k.j + 0x632BE59BD9B4E019ull) ^
                      (static_cast<std::uint64_t>(k.level) * 0x94D049BB133111EBull);
    h ^= h >> 29;
    h *= 0xBF58476D1CE4E5B9ull;
    h ^= h >> 32;
    return static_cast<std::size_t>(h);
  }
};

// Is k a key of a cell inside the root? (Keys one step outside it wrap
// around to huge indices, which this rejects too.)
inline bool in_root(const CellKey& k) {
  if (k.level >= 63) return false;
  const std::uint64_t n = std::uint64_t{1} << k.level;
  return k.i < n && k.j < n;
}

// Sides of a cell, counter-clockwise from the bottom.
enum Side : int { kBottom = 0, kRight = 1, kTop = 2, kLeft = 3 };

struct Cell {
  CellKey key;
  bool leaf = true;
  // Index of the first of the four children (ll, lr, ur, ul follow it);
  // meaningful only when !leaf. (Fits in the padding after `leaf`.)
  std::uint32_t first_child = 0;
};

class Quadtree {
 public:
  // Root: the smallest power-of-two square, with corner at a multiple of a
  // quarter of its side, that contains [lo, hi] with a margin of a quarter of
  // the extent on every side (so no cell touching the root boundary meets
  // the domain).
  Quadtree(Point lo, Point hi);

  double root_size() const { return root_size_; }
  Point origin() const { return origin_; }
  std::uint32_t max_level() const { return max_level_; }
  // Most cells split may make (0: no limit; Options::max_cells).
  void set_max_cells(std::size_t n) { max_cells_ = n; }

  double cell_size(std::uint32_t level) const { return level_size_[level]; }
  double size(const CellKey& k) const { return level_size_[k.level]; }
  // Exact corner coordinates. (Inline: called millions of times.)
  Point lower_left(const CellKey& k) const {
    const double g = level_size_[k.level];
    return {origin_.x + static_cast<double>(k.i) * g, origin_.y + static_cast<double>(k.j) * g};
  }
  Point corner(const CellKey& k, int c) const {  // 0 ll, 1 lr, 2 ur, 3 ul (CCW)
    const double g = level_size_[k.level];
    Point p = lower_left(k);
    if (c == 1 || c == 2) p.x += g;
    if (c == 2 || c == 3) p.y += g;
    return p;
  }
  Point centre(const CellKey& k) const {
    const double h = level_size_[k.level + 1];
    const Point p = lower_left(k);
    return {p.x + h, p.y + h};
  }
  Point side_midpoint(const CellKey& k, int side) const;

  // Leaves, by index; indices of split cells are reused by nobody (they are
  // marked !leaf). Use leaves() for a compact list after building.
  using Cells = util::HugePageVector<Cell>;
  const Cells& cells() const { return cells_; }
  // Room for this many cells without moving the arrays (a hint).
  void reserve(std::size_t cells) {
    cells_.reserve(cells);
    parent_.reserve(cells);
  }
  std::vector<std::uint32_t> leaves() const;
  bool is_leaf(std::uint32_t c) const { return cells_[c].leaf; }
  // Parent cell index, -1 for the root.
  std::int64_t parent(std::uint32_t c) const { return c == 0 ? -1 : static_cast<std::int64_t>(parent_[c]); }
  // Child q (0 ll, 1 lr, 2 ur, 3 ul) of a split cell.
  std::uint32_t child(std::uint32_t c, int q) const { return cells_[c].first_child + static_cast<std::uint32_t>(q); }

  // Splits a leaf into four children (returned in order ll, lr, ur, ul).
  // Throws MeshingError if the children would not have exact coordinates.
  std::array<std::uint32_t, 4> split(std::uint32_t c);

  // The cell at exactly this key (a leaf or a split cell), or -1.
  std::int64_t find(const CellKey& k) const;
  // The leaf containing the cell k (k itself or an ancestor), or -1 if k is
  // subdivided further (its leaves are smaller) or outside the root.
  std::int64_t find_containing(const CellKey& k) const;
  // The same, starting the search at cell `near` (any cell; the closer to k
  // in the tree, the faster).
  std::int64_t find_containing_from(std::uint32_t near, const CellKey& k) const;

  // The leaf whose half-open square [x, x+g) x [y, y+g) contains the lower
  // left corner of cell k (k inside the root), searching from cell `near`.
  std::uint32_t leaf_at_corner(std::uint32_t near, const CellKey& k) const;

  // Leaves that share a side (portion of positive length) with leaf c, on
  // the given side. One leaf (same size or larger) or two smaller ones after
  // balancing (more if the tree is not balanced yet).
  void side_neighbours(std::uint32_t c, int side, std::vector<std::uint32_t>& out) const;

  // 2:1 balance across sides and corners (strong balance).
  void balance();

  // Splits leaves until every leaf has level >= min_level in the given
  // integer region at level `level`: cells (level, i0..i1, j0..j1).
  void refine_region(std::uint32_t level, std::int64_t i0, std::int64_t j0, std::int64_t i1,
                     std::int64_t j1, std::vector<std::uint32_t>* created = nullptr);

  // Called after every split with the parent and its four children, so that
  // per-cell data kept outside the tree (feature lists) can follow.
  std::function<void(std::uint32_t, const std::array<std::uint32_t, 4>&)> on_split;

 private:
  // Deepest existing cell that is k or an ancestor of k, searching from
  // `from` (walks up to a common ancestor, then down).
  std::uint32_t locate(std::uint32_t from, const CellKey& k) const;
  // The same for k at from's level (inside the root).
  std::uint32_t locate_same_level(std::uint32_t from, const CellKey& k) const;
  void collect_side_leaves(std::uint32_t q, int side, std::vector<std::uint32_t>& out) const;

  Point origin_;
  double root_size_ = 1;
  std::uint32_t max_level_ = 0;
  std::size_t max_cells_ = 0;
  std::vector<double> level_size_;
  Cells cells_;
  util::HugePageVector<std::uint32_t> parent_;
  std::uint32_t balanced_upto_ = 0;
  // Per cell: balance() has made the 8 neighbours of this (split) cell.
  std::vector<std::uint8_t> neighbourhood_done_;
};

}  // namespace nicemesh::quadtree
