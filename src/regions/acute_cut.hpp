// Acute input vertices, cut off before the quadtree is built (paper section
// 6.1).
//
// At an acute vertex v the two edges meet at theta < 90 degrees, so no
// staircase of interior cells reaches into the wedge and the boundary band
// would have to split or squeeze theta. The paper cuts the wedge off with
// the isosceles triangle v A B (A on the incoming edge, B on the outgoing
// edge, |vA| = |vB|) and meshes v A B by itself on the points the rest of
// the mesh puts on AB (section 7). Here the cut is made on the domain: the
// engine meshes the *reduced* domain, where v is replaced by A, B and the
// new edge AB, whose corners A and B have angles 90 + theta / 2 (obtuse,
// handled by the ring band's vertex fans); then acute_vertex_wedge
// (acute_wedge.hpp) meshes v A B with exactly the points the band put on
// AB, so the two meshes conform, and the sharp angle stays in one triangle.
//
// The size of the cut (the legs' length s):
//   - s <= kLegShare * the length of each incident edge, so the cuts of the
//     two ends of an edge leave its middle and never meet (a smaller share,
//     kWideLegShare, for wedges of 60 degrees or more: acute_cut.cpp);
//   - s <= kClearShare * the distance from v to the nearest edge not incident
//     to v, so v A B (inside the disc of radius s around v) holds no other
//     boundary point, and two cuts are disjoint (their discs are);
//   - otherwise as large as allowed: the wedge's mesh has m^2 triangles for
//     m intervals on AB whatever theta, while the channel beyond AB costs
//     cells in proportion to its length over its width.
// This is our form of the paper's non-small-cut and constant-clearance
// conditions for the reduced domain: AB is at distance s cos(theta / 2)
// from v, and its clearance from the other features is a constant share of
// v's. The pipeline cuts only vertices below kCutAcuteBelow (api.cpp, 63
// degrees); why not every acute one: see the README's General engine
// section.
#pragma once

#include <cstdint>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"
#include "regions/band.hpp"

namespace nicemesh::regions {

struct AcuteCut {
  std::uint32_t vertex = 0;  // v's index in the ValidDomain
  Point v;                   // its point
  Point a, b;                // A on the incoming edge, B on the outgoing edge
  double theta_deg = 0;      // the interior angle at v
};

// The vertices below `below_deg` degrees, with their cuts.
std::vector<AcuteCut> plan_acute_cuts(const detail::Boundary& boundary, double below_deg);

// The domain with every cut triangle v A B removed. Points: v's index now
// holds A, B is appended; the segments keep their indices (the incoming one
// ends at A, the outgoing one starts at B), and each cut adds the segment
// A -> B at the end, marker 0. cut_segment[k] is cut k's AB segment.
struct ReducedDomain {
  detail::ValidDomain domain;
  std::vector<std::uint32_t> cut_segment;
  std::vector<std::uint32_t> in_segment, out_segment;  // per cut: the legs' segments
};
ReducedDomain cut_acute_vertices(const detail::ValidDomain& vd, const std::vector<AcuteCut>& cuts);

// Meshes every cut triangle and hands it over as one more band: takes the
// reduced bands' ring pieces on each AB out of `bands` (AB is inside the
// input domain) and returns the wedges' triangles with their ring pieces on
// the legs. `reduced_boundary` is the reduced domain's Boundary (ring
// piece edges index it). Where a wedge has no strip plan on a band's
// points, triangles of that band on AB are split at the feet of their
// apexes (acute_cut.cpp), none below min_angle_deg (G3's c). Throws
// MeshingError at v if a wedge fails.
BandResult mesh_acute_cuts(const ReducedDomain& reduced, const detail::Boundary& reduced_boundary,
                           const std::vector<AcuteCut>& cuts, std::vector<BandResult>& bands,
                           double min_angle_deg);

}  // namespace nicemesh::regions
