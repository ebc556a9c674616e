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
//     two ends of an edge leave its middle and never meet (smaller shares,
//     kWideLegShare and kWidestLegShare, for wedges of 60 and of 63 degrees
//     or more: acute_cut.cpp);
//   - s <= kClearShare * the distance from v to the nearest edge not incident
//     to v, so v A B (inside the disc of radius s around v) holds no other
//     boundary point, and two cuts are disjoint (their discs are);
//   - otherwise as large as allowed: the wedge's mesh has m^2 triangles for
//     m intervals on AB whatever theta, while the channel beyond AB costs
//     cells in proportion to its length over its width.
// This is our form of the paper's non-small-cut and constant-clearance
// conditions for the reduced domain: AB is at distance s cos(theta / 2)
// from v, and its clearance from the other features is a constant share of
// v's. The pipeline cuts only vertices below kCutAcuteBelowDeg (68
// degrees, below); why not every acute one: see the README's General engine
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

// The pipeline (engine_stages.cpp) cuts the input vertices below this angle and
// meshes them with the acute wedge (acute_wedge.hpp); the others get the
// band's vertex fans (ring_band.hpp). With the ring band's square steps and the
// clearance by slope, the general census meshes 601 of 611 cases with 40
// and 608 with 50, 55, 60 and 65 (every edge case: the trapezoids' corners
// of 45 to 47 degrees were the refused ones; 89.9 loses vertex cases);
// 200 moderate domains 179 with 40 and 60, 140 of every family 64 / 65,
// shared-data files 31 / 32. Before those changes, 60 had meshed 67
// instead of 69 of 280 generated domains. Measured again in session 19
// (with the foot splits of acute_cut.cpp): of the eleven domains the
// property runs refused, 65 meshes seven and 70 eight (vertices of 60 to
// 66 degrees whose band was two cells deep above the vertex), and the 37
// CGAL-table files all mesh; but the census's 2:1 rows lose 2 cases with
// 65 and 4 with 70 (trapezoid corners of 60 to 68 degrees: no strip for
// the wedge, or angles below 20), their worst 23.50 -> 21.95. Kept at 60
// until session 22: with legs of 0.2 of the edges from 60 degrees on
// (acute_cut.cpp, kWideLegShare) every census case meshes with 63 and no
// row drops (the acute 45-89 row 28.23 -> 29.00: its 60-degree vertex is
// cut), and stars with holes 1359, moderate 2391 and slit 2196 of the long
// run mesh (vertices of 60.7 to 62.1 degrees whose band between the tip
// triangle and the staircase was two or three cells deep: 19.6, 14.5 and
// 16.6 degrees before); with 65 and 70 every case meshes too, but rows drop
// (the 2:1 row of theta 15-30 26.72 -> 24.39; with 70 also acute 45-89
// 29.00 -> 26.73). Up to 68 since session 26: the census's vertices off
// the dyadic grid (ring_band_census_test.cpp, *OffTheGrid) showed the
// band's own cut of vertices of 63 to 68 degrees (ring_band.cpp,
// upper_step) as the weak spot: the triangles of 51 to 54 degrees (whose
// other two corners are 63 to 64.5) kept 21.3 to 22.1 degrees, vertices
// of 65.5 to 66 24.3, and stars with holes 3222 of the fresh run (a vertex
// of 63.26 degrees, three cells from a staircase wall) had no band at all
// (with that vertex turned up, no band to 63.4 degrees, then 14.2 to 18.8
// degrees up to 66.3, refused). Cut below 68 (with the legs of
// acute_cut.cpp's kWidestLegShare, and band leaves of one size along these
// cuts, classify.hpp's wide_cut_segments) all of those mesh at 25 or
// more; the box corners of 63 to 68 degrees in the obtuse and reflex rows,
// cut now, keep 22.98 and 26.93 (their rows had 22.98 and 26.00); the
// off-grid rows' worst goes 21.26 -> 22.98. The 37 CGAL-table files get
// 1.3 % more triangles (README). Cut below 69 or 70, a vertex of 68 to 69
// degrees in simple-polygon_150_743d6b9c loses 26.89 -> 24.29 degrees.
constexpr double kCutAcuteBelowDeg = 68.0;

// The widest wedges, from this angle up to kCutAcuteBelowDeg: their legs
// are the shortest share of their edges (acute_cut.cpp, kWidestLegShare),
// and the pipeline gives their cuts band leaves of one size along A B
// (engine_stages.cpp; classify.hpp, wide_cut_segments), the others within a ratio
// of 2.
constexpr double kWidestWedgeFromDeg = 63.0;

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
