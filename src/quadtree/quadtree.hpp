// The balanced quadtree of paper section 4.
//
// Structure only: cells are addressed by (level, i, j) on a power-of-two
// root square whose corner is a multiple of its side, so every cell corner,
// side midpoint and centre is an exact double (checked when the tree is
// built; too deep a refinement for the coordinate magnitude is an error, not
// a silent rounding). What a cell means for the domain (inside, band, ...) is
// decided elsewhere (regions/).
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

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

// Sides of a cell, counter-clockwise from the bottom.
enum Side : int { kBottom = 0, kRight = 1, kTop = 2, kLeft = 3 };

struct Cell {
  CellKey key;
  bool leaf = true;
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

  double cell_size(std::uint32_t level) const { return level_size_[level]; }
  double size(const CellKey& k) const { return level_size_[k.level]; }
  // Exact corner coordinates.
  Point lower_left(const CellKey& k) const;
  Point corner(const CellKey& k, int c) const;  // 0 ll, 1 lr, 2 ur, 3 ul (CCW)
  Point centre(const CellKey& k) const;
  Point side_midpoint(const CellKey& k, int side) const;

  // Leaves, by index; indices of split cells are reused by nobody (they are
  // marked !leaf). Use leaves() for a compact list after building.
  const std::vector<Cell>& cells() const { return cells_; }
  std::vector<std::uint32_t> leaves() const;
  bool is_leaf(std::uint32_t c) const { return cells_[c].leaf; }

  // Splits a leaf into four children (returned in order ll, lr, ur, ul).
  // Throws MeshingError if the children would not have exact coordinates.
  std::array<std::uint32_t, 4> split(std::uint32_t c);

  // The leaf at exactly this key, or -1.
  std::int64_t find(const CellKey& k) const;
  // The leaf containing the cell k (k itself or an ancestor), or -1 if k is
  // subdivided further (its leaves are smaller) or outside the root.
  std::int64_t find_containing(const CellKey& k) const;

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
  void insert(const CellKey& k, bool leaf);
  Point origin_;
  double root_size_ = 1;
  std::uint32_t max_level_ = 0;
  std::vector<double> level_size_;
  std::vector<Cell> cells_;
  std::uint32_t balanced_upto_ = 0;
  std::unordered_map<CellKey, std::uint32_t, CellKeyHash> index_;
};

}  // namespace nicemesh::quadtree
