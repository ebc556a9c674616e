// The boundary band of one ring: the annulus between the ring and its
// staircase of interior cells (the paper's P** minus P***, all around the
// ring, vertex regions included), triangulated by a bottleneck dynamic
// program (design notes section 3, CONSTRUCTIONS.md section 1).
//
// Why one region per ring: crossing points of edges with grid lines are not
// input vertices, so nothing forces mesh vertices there; treating the whole
// band as one region lets the Steiner points on the edges be chosen freely
// (perpendicular feet of staircase vertices, and midpoints between feet),
// and removes the inconsistencies of paper section 7 by construction: the
// band only ever uses points that the interior cells already have (their
// corners) or may add (their side midpoints).
//
// The program walks the ring (upper sequence U: input vertices, which must
// be used, and candidate points on the edges, which may be skipped) and the
// staircase (lower chain S: cell corners, which must be used, and side
// midpoints, which may be skipped) together. A state is a bridge edge
// (S_i, U_j); moves add one triangle (advance on S or on U) or a small fixed
// pattern: an *ear* cutting a convex notch of S, a *split ear* through the
// notch's centre (at a g x g notch: four 45-45-90 triangles), or a *corner*
// triangle at a convex input vertex of at most 90 degrees. Every triangle
// must be counter-clockwise and non-obtuse (exact predicates) and must not
// contain or cross nearby boundary features; the program maximises the
// smallest angle.
#pragma once

#include "quadtree/refine.hpp"
#include "regions/classify.hpp"

#include <array>
#include <cstdint>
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
  double min_angle_deg = 0;
};

struct BandOptions {
  int u_window = 16;   // U candidates considered around each chain vertex
  int u_step = 10;     // longest U advance (candidates skipped + 1)
  int starts = 4;      // start bridges tried
};

// Triangulates the band of ring `ring`. Throws MeshingError (with the
// location) if no triangulation with non-obtuse triangles exists among the
// candidates.
BandResult triangulate_band(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs,
                            const BandOptions& options = {});

}  // namespace nicemesh::regions
