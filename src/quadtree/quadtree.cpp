#include "quadtree/quadtree.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <string>

namespace nicemesh::quadtree {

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
  insert(CellKey{0, 0, 0}, true);
}

void Quadtree::insert(const CellKey& k, bool leaf) {
  index_.emplace(k, static_cast<std::uint32_t>(cells_.size()));
  cells_.push_back(Cell{k, leaf});
}

Point Quadtree::lower_left(const CellKey& k) const {
  const double g = level_size_[k.level];
  return {origin_.x + static_cast<double>(k.i) * g, origin_.y + static_cast<double>(k.j) * g};
}

Point Quadtree::corner(const CellKey& k, int c) const {
  const double g = level_size_[k.level];
  Point p = lower_left(k);
  if (c == 1 || c == 2) p.x += g;
  if (c == 2 || c == 3) p.y += g;
  return p;
}

Point Quadtree::centre(const CellKey& k) const {
  const double h = level_size_[k.level + 1];
  Point p = lower_left(k);
  return {p.x + h, p.y + h};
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
  std::vector<std::uint32_t> out;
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
  cells_[c].leaf = false;
  std::array<std::uint32_t, 4> kids{};
  const CellKey child[4] = {{2 * k.i, 2 * k.j, k.level + 1},
                            {2 * k.i + 1, 2 * k.j, k.level + 1},
                            {2 * k.i + 1, 2 * k.j + 1, k.level + 1},
                            {2 * k.i, 2 * k.j + 1, k.level + 1}};
  for (int q = 0; q < 4; ++q) {
    kids[q] = static_cast<std::uint32_t>(cells_.size());
    insert(child[q], true);
  }
  if (on_split) on_split(c, kids);
  return kids;
}

std::int64_t Quadtree::find(const CellKey& k) const {
  auto it = index_.find(k);
  if (it == index_.end()) return -1;
  return it->second;
}

std::int64_t Quadtree::find_containing(const CellKey& k) const {
  CellKey a = k;
  for (;;) {
    auto it = index_.find(a);
    if (it != index_.end()) return cells_[it->second].leaf ? static_cast<std::int64_t>(it->second) : -1;
    if (a.level == 0) return -1;
    a = CellKey{a.i >> 1, a.j >> 1, a.level - 1};
  }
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

void Quadtree::side_neighbours(std::uint32_t c, int side, std::vector<std::uint32_t>& out) const {
  out.clear();
  CellKey nk;
  if (!across(cells_[c].key, side, nk)) return;
  const std::int64_t same = find_containing(nk);
  if (same >= 0) {
    out.push_back(static_cast<std::uint32_t>(same));
    return;
  }
  // Subdivided: collect the leaves of nk adjacent to our side, in CCW order
  // of our side (bottom: left to right, right: bottom to top, ...).
  std::vector<CellKey> stack{nk};
  std::vector<std::uint32_t> found;
  while (!stack.empty()) {
    CellKey q = stack.back();
    stack.pop_back();
    auto it = index_.find(q);
    if (it == index_.end()) continue;
    if (cells_[it->second].leaf) {
      found.push_back(it->second);
      continue;
    }
    const CellKey kids[4] = {{2 * q.i, 2 * q.j, q.level + 1},
                             {2 * q.i + 1, 2 * q.j, q.level + 1},
                             {2 * q.i + 1, 2 * q.j + 1, q.level + 1},
                             {2 * q.i, 2 * q.j + 1, q.level + 1}};
    // The two children of q that touch our side (which is q's opposite side).
    switch (side) {
      case kBottom: stack.push_back(kids[3]); stack.push_back(kids[2]); break;   // q's top
      case kRight: stack.push_back(kids[0]); stack.push_back(kids[3]); break;    // q's left
      case kTop: stack.push_back(kids[0]); stack.push_back(kids[1]); break;      // q's bottom
      default: stack.push_back(kids[1]); stack.push_back(kids[2]); break;        // q's right
    }
  }
  // Sort along the side, CCW order of our cell's boundary.
  auto pos = [&](std::uint32_t l) {
    const Point p = lower_left(cells_[l].key);
    return (side == kBottom || side == kTop) ? p.x : p.y;
  };
  std::sort(found.begin(), found.end(), [&](std::uint32_t a, std::uint32_t b) {
    return (side == kBottom || side == kRight) ? pos(a) < pos(b) : pos(a) > pos(b);
  });
  out = std::move(found);
}

void Quadtree::balance() {
  // Only cells made since the last balance can break it.
  std::deque<std::uint32_t> queue;
  for (std::uint32_t c = balanced_upto_; c < cells_.size(); ++c)
    if (cells_[c].leaf) queue.push_back(c);
  while (!queue.empty()) {
    const std::uint32_t c = queue.front();
    queue.pop_front();
    if (!cells_[c].leaf) continue;
    const CellKey k = cells_[c].key;
    if (k.level < 2) continue;
    // Every cell of level k.level-1 around the parent must exist (be a leaf
    // or subdivided): look at the 8 neighbours of the parent.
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
        for (;;) {
          std::int64_t leaf = find_containing(nk);
          if (leaf < 0) break;                       // exists at nk's level or finer
          if (cells_[leaf].key.level >= nk.level) break;
          auto kids = split(static_cast<std::uint32_t>(leaf));
          for (auto kid : kids) queue.push_back(kid);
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
  for (std::int64_t j = j0; j <= j1; ++j) {
    for (std::int64_t i = i0; i <= i1; ++i) {
      CellKey k{static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j), level};
      for (;;) {
        std::int64_t leaf = find_containing(k);
        if (leaf < 0 || cells_[leaf].key.level >= level) break;
        auto kids = split(static_cast<std::uint32_t>(leaf));
        if (created) created->insert(created->end(), kids.begin(), kids.end());
      }
    }
  }
}

}  // namespace nicemesh::quadtree
