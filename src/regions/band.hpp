// What a boundary-band construction hands to the assembly: the triangles of
// the band of one ring, the mesh edges on the ring, and the optional
// staircase midpoints it used (the interior cells that own them must use
// them too). The construction for rectilinear rings is rect_band.hpp.
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace nicemesh::regions {

struct BandResult {
  std::vector<std::array<Point, 3>> triangles;  // counter-clockwise
  // Mesh edges on the ring: endpoints and the ring edge (Boundary::edges).
  struct RingPiece {
    Point a, b;
    std::uint32_t edge;
  };
  std::vector<RingPiece> ring_pieces;
  // Optional staircase midpoints the band used: (interior leaf, side).
  std::vector<std::pair<std::uint32_t, int>> used_midpoints;
  // The band came from the lean tier of the ring band's program
  // (RingBandOptions::lean_fans_within_deg); false for every other band.
  bool lean_fans = false;
  // The band came from the last tier, the dense fans and off-centre square
  // steps (RingBandOptions::dense_fans_below_deg).
  bool dense_fans = false;
};

}  // namespace nicemesh::regions
