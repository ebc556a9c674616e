#include "mesh/assemble.hpp"

#include <bit>
#include <cstdint>

#include "geometry/point_key.hpp"
#include "regions/interior_cell.hpp"

namespace nicemesh::detail {

using geometry::key_of;
using geometry::PointKey;
using quadtree::CellKey;

namespace {

constexpr std::uint32_t kNoVertex = 0xFFFFFFFFu;

// Exact deduplication of the points that are not quadtree grid points (see
// VertexIndex): an open-addressing hash set of vertex indices (linear
// probing, power-of-two table), keyed by the bit pattern of the point stored
// in mesh.vertices itself. 4 bytes per slot, no nodes.
class PointMap {
 public:
  PointMap(Mesh& m, std::size_t expected) : mesh_(m) { rehash(std::bit_ceil(expected * 2 + 16)); }

  std::uint32_t get(const Point& p) {
    const PointKey k = key_of(p);
    std::size_t h = mix(k) & mask_;
    for (;;) {
      const std::uint32_t s = slots_[h];
      if (s == kNoVertex) break;
      if (key_of(mesh_.vertices[s]) == k) return s;
      h = (h + 1) & mask_;
    }
    const auto index = static_cast<std::uint32_t>(mesh_.vertices.size());
    mesh_.vertices.push_back(p);
    slots_[h] = index;
    if (2 * ++count_ > slots_.size()) rehash(slots_.size() * 2);
    return index;
  }

 private:
  // splitmix64's finalizer over both coordinates: grid points are doubles
  // with all-zero low mantissa bits, so the high bits must reach the index.
  static std::size_t mix(const PointKey& k) {
    std::uint64_t h = k.x ^ (k.y * 0x9E3779B97F4A7C15ull + 0x632BE59BD9B4E019ull);
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
    return static_cast<std::size_t>(h ^ (h >> 31));
  }

  void rehash(std::size_t capacity) {
    std::vector<std::uint32_t> old(capacity, kNoVertex);
    old.swap(slots_);
    mask_ = capacity - 1;
    for (std::uint32_t v : old) {
      if (v == kNoVertex) continue;
      std::size_t h = mix(key_of(mesh_.vertices[v])) & mask_;
      while (slots_[h] != kNoVertex) h = (h + 1) & mask_;
      slots_[h] = v;
    }
  }

  Mesh& mesh_;
  std::vector<std::uint32_t> slots_;
  std::size_t mask_ = 0;
  std::size_t count_ = 0;
};

// Vertex numbers, assigned in order of first use. Every point has an owner:
// the leaf whose half-open square [x, x+g) x [y, y+g) contains it. A point
// that is its owner's lower-left corner (every cell corner is one; interior
// cells find the owner by a short walk in the tree, without hashing) keeps
// its number in a per-cell slot; any other point (centres, hanging
// midpoints, band vertices off the grid) goes to a hash map. The route is a
// function of the point alone, so equal points get one number.
class VertexIndex {
 public:
  VertexIndex(Mesh& m, const quadtree::Quadtree& qt, std::size_t expected_other)
      : mesh_(m), qt_(qt), corner_(qt.cells().size(), kNoVertex), other_(m, expected_other) {}

  // Any point.
  std::uint32_t get(const Point& p) { return get_owned(owner_of(p), p); }

  // A point whose owner is known.
  std::uint32_t get_owned(std::uint32_t owner, const Point& p) {
    if (!(p == qt_.lower_left(qt_.cells()[owner].key))) return other_.get(p);
    std::uint32_t& v = corner_[owner];
    if (v == kNoVertex) {
      v = static_cast<std::uint32_t>(mesh_.vertices.size());
      mesh_.vertices.push_back(p);
    }
    return v;
  }

  // A point that is not a lower-left corner of its owner.
  std::uint32_t get_other(const Point& p) { return other_.get(p); }

  // The point p, the lower-left corner of the cell `k` (inside the root or
  // not), near cell `from`.
  std::uint32_t get_corner_of(std::uint32_t from, const CellKey& k, const Point& p) {
    const std::uint64_t n = std::uint64_t{1} << k.level;
    if (k.i >= n || k.j >= n) return other_.get(p);  // outside the root: never a template vertex
    return get_owned(qt_.leaf_at_corner(from, k), p);
  }

 private:
  std::uint32_t owner_of(const Point& p) const {
    // Half-open descent: right/up at a centre line.
    std::uint32_t c = 0;
    while (!qt_.is_leaf(c)) {
      const Point mid = qt_.centre(qt_.cells()[c].key);
      const int di = p.x >= mid.x ? 1 : 0, dj = p.y >= mid.y ? 1 : 0;
      c = qt_.child(c, dj != 0 ? (di != 0 ? 2 : 3) : (di != 0 ? 1 : 0));
    }
    return c;
  }

  Mesh& mesh_;
  const quadtree::Quadtree& qt_;
  std::vector<std::uint32_t> corner_;  // per cell index: its lower-left corner's vertex
  PointMap other_;
};

}  // namespace

Mesh assemble_mesh(const ValidDomain& domain, const quadtree::FeatureTree& tree,
                   const regions::Classification& cls, const std::vector<regions::BandResult>& bands,
                   bool interior_fans) {
  const quadtree::Quadtree& qt = tree.quadtree();
  const auto& b = tree.boundary();

  // Side midpoints of interior cells: present where the neighbour across the
  // side is split (a hanging vertex of the balanced tree) or where the band
  // chose to use it.
  // A leaf c has exactly two side neighbours on side s iff the cell of its
  // size across s is split into two leaves along that side: found from the
  // split cells (about a third as many as the leaves) looking back at a
  // leaf of their own size.
  std::vector<std::uint8_t> mids(qt.cells().size(), 0);
  std::vector<std::uint32_t> nb;
  std::size_t interior = 0;
  for (std::uint32_t c : cls.leaves) interior += cls.interior[c] ? 1 : 0;
  const auto& cells = qt.cells();
  for (std::uint32_t n = 0; n < cells.size(); ++n) {
    if (cells[n].leaf) continue;
    for (int s = 0; s < 4; ++s) {
      // n's two children on its side s.
      if (!qt.is_leaf(qt.child(n, s)) || !qt.is_leaf(qt.child(n, (s + 1) % 4))) continue;
      qt.side_neighbours(n, s, nb);
      if (nb.size() != 1) continue;
      const std::uint32_t c = nb[0];
      if (cells[c].key.level != cells[n].key.level || c >= cls.interior.size() || !cls.interior[c]) continue;
      mids[c] |= static_cast<std::uint8_t>(1u << ((s + 2) % 4));
    }
  }
  for (const auto& band : bands)
    for (const auto& [cell, side] : band.used_midpoints) mids[cell] |= static_cast<std::uint8_t>(1u << side);

  // Blocks of four interior sibling leaves none of which has a side
  // midpoint: the block is one square whose four side midpoints are the
  // children's corners on its sides, so the template of four midpoints
  // (six triangles, 45 and 90 degrees) covers it with exactly the points
  // the neighbours see, instead of the children's eight triangles; only
  // the block's centre goes (no other cell has it). Not with the fans,
  // which keep the meshes of before session 35. (A block of such blocks
  // would have its points at quarters of its sides, which no template
  // takes.)
  std::vector<std::uint8_t> merged;
  if (!interior_fans) {
    merged.assign(cells.size(), 0);
    for (std::uint32_t n = 0; n < cells.size(); ++n) {
      if (cells[n].leaf) continue;
      bool block = true;
      for (int q = 0; q < 4 && block; ++q) {
        const std::uint32_t ch = qt.child(n, q);
        block = cells[ch].leaf && ch < cls.interior.size() && cls.interior[ch] && mids[ch] == 0;
      }
      merged[n] = block ? 1 : 0;
    }
  }
  // The block whose template covers leaf c, or -1.
  const auto block_of = [&](std::uint32_t c) -> std::int64_t {
    if (merged.empty()) return -1;
    const std::int64_t up = qt.parent(c);
    return up >= 0 && merged[static_cast<std::size_t>(up)] != 0 ? up : -1;
  };

  // Exact sizes, so that the arrays are allocated once.
  std::size_t num_triangles = 0, band_vertices = 0, num_boundary_edges = 0, midpoint_vertices = 0;
  for (std::uint32_t c : cls.leaves) {
    if (!cls.interior[c]) continue;
    if (const std::int64_t b = block_of(c); b >= 0) {
      if (c == qt.child(static_cast<std::uint32_t>(b), 0))
        num_triangles += regions::interior_cell_triangles(regions::kEveryMidpoint).size();
      continue;
    }
    num_triangles += regions::interior_cell_triangles(mids[c], interior_fans).size();
    midpoint_vertices += static_cast<std::size_t>(std::popcount(mids[c])) + (interior_fans && mids[c] != 0);
  }
  for (const auto& band : bands) {
    num_triangles += band.triangles.size();
    band_vertices += band.triangles.size() + band.ring_pieces.size();
    num_boundary_edges += band.ring_pieces.size();
  }

  Mesh mesh;
  // About one vertex per interior cell (corners are shared) plus the band's.
  mesh.vertices.reserve(domain.points.size() + interior + interior / 8 + band_vertices);
  mesh.triangles.reserve(num_triangles);
  mesh.boundary_edges.reserve(num_boundary_edges);
  VertexIndex vi(mesh, qt, domain.points.size() + band_vertices + midpoint_vertices);
  for (const Point& p : domain.points) vi.get(p);
  mesh.num_input_vertices = static_cast<std::uint32_t>(domain.points.size());

  // Corners of a leaf: its own lower-left one, the others are the
  // lower-left corners of the cells of its size to the right, above right,
  // above.
  const auto leaf_corner = [&](std::uint32_t c, int q) {
    const CellKey k = cells[c].key;
    const std::uint32_t l = k.level;
    switch (q) {
      case 0:
        return vi.get_owned(c, qt.corner(k, 0));
      case 1:
        return vi.get_corner_of(c, CellKey{k.i + 1, k.j, l}, qt.corner(k, 1));
      case 2:
        return vi.get_corner_of(c, CellKey{k.i + 1, k.j + 1, l}, qt.corner(k, 2));
      default:
        return vi.get_corner_of(c, CellKey{k.i, k.j + 1, l}, qt.corner(k, 3));
    }
  };
  for (std::uint32_t c : cls.leaves) {
    if (!cls.interior[c]) continue;
    if (const std::int64_t b = block_of(c); b >= 0) {
      if (c != qt.child(static_cast<std::uint32_t>(b), 0)) continue;
      // Child q (counter-clockwise from the lower left, as the corners)
      // has the block's corner q at its corner q, and the midpoint of the
      // block's side q at its corner q + 1.
      // (Not the centre, which no triangle has now.)
      std::uint32_t point[8];
      for (int q = 0; q < 4; ++q) {
        const std::uint32_t child = qt.child(static_cast<std::uint32_t>(b), q);
        point[q] = leaf_corner(child, q);
        point[regions::kSideMidpoint + q] = leaf_corner(child, (q + 1) % 4);
      }
      for (const auto& t : regions::interior_cell_triangles(regions::kEveryMidpoint))
        mesh.triangles.push_back({point[t[0]], point[t[1]], point[t[2]]});
      continue;
    }
    const CellKey k = cells[c].key;
    const std::uint32_t l = k.level;
    // The cell's template (regions/interior_cell.hpp) on its corners and
    // the midpoints of the sides that have one.
    std::uint32_t point[9] = {
        leaf_corner(c, 0), leaf_corner(c, 1), leaf_corner(c, 2), leaf_corner(c, 3), 0, 0, 0, 0, 0};
    if (interior_fans && mids[c] != 0) point[regions::kCentre] = vi.get_other(qt.centre(k));  // inside c
    for (int s = 0; s < 4; ++s) {
      if ((mids[c] & (1u << s)) == 0) continue;
      const Point mp = qt.side_midpoint(k, s);
      std::uint32_t& m = point[regions::kSideMidpoint + s];
      switch (s) {
        case quadtree::kBottom:
        case quadtree::kLeft:
          m = vi.get_other(mp);
          break;  // on c's own side, c owns it
        case quadtree::kRight:
          m = vi.get_corner_of(c, CellKey{2 * k.i + 2, 2 * k.j + 1, l + 1}, mp);
          break;
        default:
          m = vi.get_corner_of(c, CellKey{2 * k.i + 1, 2 * k.j + 2, l + 1}, mp);
          break;
      }
    }
    for (const auto& t : regions::interior_cell_triangles(mids[c], interior_fans))
      mesh.triangles.push_back({point[t[0]], point[t[1]], point[t[2]]});
  }
  for (const auto& band : bands) {
    for (const auto& t : band.triangles) mesh.triangles.push_back({vi.get(t[0]), vi.get(t[1]), vi.get(t[2])});
    for (const auto& piece : band.ring_pieces) {
      BoundaryEdge be;
      be.a = vi.get(piece.a);
      be.b = vi.get(piece.b);
      be.segment = b.edges[piece.edge].segment;
      be.marker = domain.segments[be.segment].marker;
      mesh.boundary_edges.push_back(be);
    }
  }
  return mesh;
}

}  // namespace nicemesh::detail
