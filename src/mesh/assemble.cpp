#include "mesh/assemble.hpp"

#include "geometry/point_key.hpp"

#include <unordered_map>

namespace nicemesh::detail {

using geometry::key_of;
using geometry::PointKey;
using geometry::PointKeyHash;

namespace {

class VertexMap {
 public:
  explicit VertexMap(Mesh& m) : mesh_(m) {}
  std::uint32_t get(const Point& p) {
    auto [it, fresh] = map_.emplace(key_of(p), static_cast<std::uint32_t>(mesh_.vertices.size()));
    if (fresh) mesh_.vertices.push_back(p);
    return it->second;
  }
  void reserve(std::size_t n) { map_.reserve(n); }

 private:
  Mesh& mesh_;
  std::unordered_map<PointKey, std::uint32_t, PointKeyHash> map_;
};

}  // namespace

Mesh assemble_mesh(const ValidDomain& domain, const quadtree::FeatureTree& tree,
                   const regions::Classification& cls, const std::vector<regions::BandResult>& bands) {
  const quadtree::Quadtree& qt = tree.quadtree();
  const auto& b = tree.boundary();
  Mesh mesh;
  VertexMap vm(mesh);
  vm.reserve(cls.leaves.size() * 2 + domain.points.size());
  for (const Point& p : domain.points) vm.get(p);
  mesh.num_input_vertices = static_cast<std::uint32_t>(domain.points.size());

  // Side midpoints of interior cells: present where the neighbour across the
  // side is split (a hanging vertex of the balanced tree) or where the band
  // chose to use it.
  std::vector<std::uint8_t> mids(qt.cells().size(), 0);
  std::vector<std::uint32_t> nb;
  for (std::uint32_t c : cls.leaves) {
    if (!cls.interior[c]) continue;
    for (int s = 0; s < 4; ++s) {
      qt.side_neighbours(c, s, nb);
      if (nb.size() == 2) mids[c] |= static_cast<std::uint8_t>(1u << s);
    }
  }
  for (const auto& band : bands)
    for (const auto& [cell, side] : band.used_midpoints) mids[cell] |= static_cast<std::uint8_t>(1u << side);

  mesh.triangles.reserve(cls.leaves.size() * 4);
  for (std::uint32_t c : cls.leaves) {
    if (!cls.interior[c]) continue;
    const auto& k = qt.cells()[c].key;
    std::uint32_t corner[4];
    for (int q = 0; q < 4; ++q) corner[q] = vm.get(qt.corner(k, q));
    if (mids[c] == 0) {
      // Two right isosceles triangles: the fewest for a square.
      mesh.triangles.push_back({corner[0], corner[1], corner[2]});
      mesh.triangles.push_back({corner[0], corner[2], corner[3]});
      continue;
    }
    // Fan from the centre: 45-45-90 triangles with a right angle at each
    // midpoint, or at the centre where a side has no midpoint.
    const std::uint32_t centre = vm.get(qt.centre(k));
    for (int s = 0; s < 4; ++s) {
      const std::uint32_t a = corner[s], e = corner[(s + 1) % 4];
      if (mids[c] & (1u << s)) {
        const std::uint32_t m = vm.get(qt.side_midpoint(k, s));
        mesh.triangles.push_back({centre, a, m});
        mesh.triangles.push_back({centre, m, e});
      } else {
        mesh.triangles.push_back({centre, a, e});
      }
    }
  }
  for (const auto& band : bands) {
    for (const auto& t : band.triangles) mesh.triangles.push_back({vm.get(t[0]), vm.get(t[1]), vm.get(t[2])});
    for (const auto& piece : band.ring_pieces) {
      BoundaryEdge be;
      be.a = vm.get(piece.a);
      be.b = vm.get(piece.b);
      be.segment = b.edges[piece.edge].segment;
      be.marker = domain.segments[be.segment].marker;
      mesh.boundary_edges.push_back(be);
    }
  }
  return mesh;
}

}  // namespace nicemesh::detail
