// The boundary band of a ring of any shape (paper sections 5 and 6.2): one
// bottleneck dynamic program around the whole ring, between the ring (the
// *upper* chain) and its staircase (the *lower* chain), as recorded in
// ../shared/docs/CONSTRUCTIONS.md sections 1 and 3.
//
// Upper chain: the ring's vertices (mandatory) and, on every edge, optional
// Steiner points: the perpendicular feet of the nearby staircase vertices,
// their horizontal and vertical projections, and midpoints of the gaps
// between those. Points on a slanted edge are exactly representable where
// the input allows it (geometry/segment_point.hpp). At every vertex of more
// than 90 degrees the chain visits the vertex twice with optional *ring
// points* around it in between; a step between two ring points also adds
// the fan triangle to the vertex, so the angle at the vertex is split into
// pieces the score sees. A *cap step* goes from a point before the vertex
// straight to one of its ring points (or from a ring point to a point after
// the vertex), with the fan triangle on the edge piece: the vertex then
// leaves the band's chain and the ring points stand in for it (a vertex
// region of O(1) triangles, paper section 6.2), much as the two edge points
// of a cut stand in for an acute vertex.
//
// Lower chain: the staircase vertices in ring direction (interior-cell side
// midpoints optional), with *ears* at the staircase's notches (the triangle
// on two staircase sides) and *split ears* (the same halved at the midpoint
// of the shortcut; at a g x g notch, two 45-45-90 triangles).
//
// State (lower node, upper point): that segment is a mesh edge and the band
// behind it is triangulated. Moves advance on the lower chain (a triangle on
// a staircase side, an ear or a split ear) or on the upper chain (a triangle
// on a ring piece, skipping optional points; at an acute vertex the *cut*:
// the triangle on the two edge points around the vertex plus the triangle at
// the vertex, so a sharp input angle stays in one triangle). The program
// maximises the smallest angle, with every triangle non-obtuse by exact
// tests; it is linear in the ring length (the windows are a few cell sides).
//
// The result is verified before it is returned: every triangle counter-
// clockwise and non-obtuse (exact), every interior edge shared by exactly two
// triangles, and the unshared edges exactly the ring pieces and the reversed
// staircase. By the winding argument of check/checker.cpp the triangles then
// tile the band exactly. Anything else throws MeshingError with the place.
#pragma once

#include <cstdint>
#include <vector>

#include "quadtree/refine.hpp"
#include "regions/band.hpp"
#include "regions/classify.hpp"

namespace nicemesh::regions {

struct RingBandOptions {
  // How far along the ring, in sides of its cell, a staircase vertex may be
  // joined to upper points.
  double window = 6.0;
  // Longest triangle side on the ring, in cell sides.
  double max_reach = 3.5;
  // Vertices with an interior angle above this (degrees) get ring points.
  // With cap steps, on 200 moderate property domains (seeds 1000-1199):
  // above 200 degrees 114 mesh, above 150 130, above 90 157 (60 the same).
  double fan_above = 90.0;
  // Acute vertices above this angle get ring points too (the cut stays
  // possible): the fan splits the angle into pieces the score sees.
  double fan_acute_above = 40.0;
  // Start states (cuts of the cyclic program) tried.
  int starts = 12;
  // Solve only the starts after the first that one sweep over all of them
  // finds able to beat it (ring_band.cpp, starts_beating): the same band
  // (on nazca_monkey.dat the 11 later solves, 4.2 s, become one sweep of
  // about 0.6 s). Off only to test that sameness.
  bool screen_starts = true;
  // The program's table as a ring of rows where that is smaller
  // (ring_band.cpp, lay_out_rows; the band is the same); off, one row per
  // lower node, only to test that sameness.
  bool ring_of_rows = true;
  // The program first looks only for bands whose smallest angle (the
  // score) is above this many degrees, and again with no bar if there is
  // none: the band is the same either way, and the bar spares the states
  // that only worse triangles reach (ring_band.cpp, run). 0: no first bar.
  double first_bar_deg = 25.0;
  // The first tier's band or none: the lean tier's where the ring has lean
  // fans, else the full program's with every angle above first_bar_deg (no
  // search without the bar, no dense tier); where it finds none, the band
  // is refused (detail::NoTriangulation). nicemesh::mesh runs its short
  // tooth crawl so (engine_stages.hpp, kShortCrawlGenerations): the long
  // crawl follows where a band is refused, so a short crawl is kept only
  // where its bands come as easily as the long crawl's mostly do (on the
  // 37 CGAL-table files: 4.56 s against 4.48 with the long crawl alone;
  // with every tier in the short run 6.67 s, the band program's slow tiers
  // rescuing bands past the short crawl's ends with smaller angles, the
  // census's worst 20.16 degrees against 23.88 so).
  bool first_bar_only = false;
  // Before first_bar_deg the program tries this higher bar (0: none): the
  // band is again the same (the best one, if its score is above the bar;
  // otherwise the search goes on with first_bar_deg), and a higher bar
  // spares more states. 26.5 is just below atan(1/2) = 26.57 degrees, the
  // smallest angle of the quadtree's 1:2 right triangles, which most bands
  // reach: on the 37 shared-data files of the CGAL table the band stage
  // takes 4.01 s instead of 4.23 (the sums of each file's best of 3;
  // identical meshes); a bar above a ring's best costs a sweep that fails
  // (27.5 degrees or more: no gain over 25).
  double early_bar_deg = 26.5;
  // Lean fans first: the program first runs without the ring points 12
  // degrees to either side of the nearby staircase vertices' directions at
  // the vertices within this many degrees of straight (add_ring_points),
  // from the nearest start, and keeps that band if it finds one above
  // first_bar_deg whose ring points can be certified; otherwise it runs on
  // every ring point, as with 0 (no lean tier). A refusal is the full
  // program's. On issue 3's 5,000-vertex disk the outer ring has 255,424
  // upper points instead of 345,808 and its band takes 0.8 s instead of
  // 1.4 s; without the full program behind it, two of the long run's
  // 10,003 domains had no band above 20 degrees (ring_band.cpp, run).
  double lean_fans_within_deg = 30.0;
  // ... and at those vertices the lean tier splits the angle into the
  // fewest parts of add_ring_points' range only, k0 to k0 + 2 (k0 =
  // max(2, ceil(theta / 90))), not up to ceil(theta / 40): no fifths of a
  // vertex between 160 and 180 degrees, no sixths above 200. On issue 3's
  // disk the outer ring's 4,000 vertices of 179.9 degrees then have 29
  // ring points on average in the lean tier, not 41 (its upper chain
  // 217,284 points instead of 263,820), and its band takes about
  // 0.5 s instead of 0.65 (the same smallest angle, 26.57 degrees). On
  // the 37 CGAL-table files every file meshes in the same run of the
  // ladder (490,561 -> 490,444 triangles). Dropping the quarters too, or
  // the ring points at the staircase vertices' distances, made runs of
  // the ladder fail there (lakes.msh, nazca_monkey.dat: 1.9 times the
  // triangles or the long crawl). On the long run of 10,003 generated
  // domains it costs some coarse runs: 8,311 -> 8,250 mesh with the
  // coarse cells (42 near-collinear runs, 16 spirals), the others with
  // the default ones, none refused. Trying the fewest divisions first and
  // every division after (a scratch build) kept 580 coarse meshes of a
  // fresh 700 against 578, but took 17 % more of the 37 files' CLI time
  // (the second lean solve where both fail). Off only to measure it.
  bool lean_fewest_divisions = true;
  // Dense fans last: where the full program's best band has an angle
  // below this many degrees (G3's c, detail::kMinAngleGuarantee), or it has
  // none, the program runs once more with rays every dense_fan_step_deg
  // around each fanned vertex besides the usual ones (ring_band.cpp,
  // add_ring_points), and keeps the better band (run). A ring whose full
  // band is above the bar keeps it, so the tier costs only rings the engine
  // would otherwise refuse; a refusal is then the dense program's (or the
  // full one's, if the dense one is no better). The usual rays split a
  // vertex's angle into halves to fifths or point at the nearby staircase
  // vertices; where the band needs a split between them, the dense ones
  // have it: on the generated domains near-collinear 3606 (17.8 degrees
  // before, 24.1 after), spiral 3529 (15.6, 27.2), slit 4024 (18.3, 31.2)
  // and spike 5007 (17.1; smallest Steiner angle 25.9) mesh with it (steps
  // of 5 and 2.5 degrees mesh the same four, 10 only two). The same last
  // tier has the off-centre square steps (below). 0: no last tier.
  double dense_fans_below_deg = 20.0;
  double dense_fan_step_deg = 5.0;
  // Square steps (ring_band.cpp, add_square_step): the fan that takes the
  // band past a wall beside a coarse band cell. Off only to measure them.
  bool square_steps = true;
  // Off-centre square steps (ring_band.cpp, square_step_off_centres): fan
  // centres a quarter to three eighths of the side from one wall, for the
  // square step at a tooth crawl's end. Part of the last tier only (with
  // the dense fans: where the full program's best band is below
  // dense_fans_below_deg), so that no ring the full program meshes above
  // that bar changes: offered in every tier (a first build) they changed
  // the census's bands, its worst from 22.98 to 20.64 degrees at an acute
  // wedge whose base took other points. Comb 3188 and slit 4034 of the
  // fresh generated set mesh with them. Off only to measure them.
  bool off_centre_square_steps = true;
  // Segments (ValidDomain indices) that are the cuts A B of acute vertices
  // (acute_cut.hpp): the wedge later meshes v A B on the points the band
  // puts on them, and its strips need the two end intervals not much
  // shorter than the others (see add_edge_points).
  std::vector<std::uint32_t> cut_segments;
  // On a cut, no optional point closer to A or B than this many cell sides.
  double cut_end_clearance = 0.5;
  // At vertices below this angle (degrees), the wanted points of each edge
  // within 3 cells of the vertex get a partner on the other edge at the
  // same distance (ring_band.cpp, isosceles_partners; none on a cut A B):
  // the band's cut v A B at a vertex below 90 is best isosceles, and above
  // 90 they mended the end of an acute cut (comb 1896). 0: none.
  double isosceles_partners_below_deg = 135.0;
};

// Triangulates the band of ring `ring` between the ring and its staircase.
// Throws MeshingError with the location if no non-obtuse triangulation is
// found or the verification fails.
BandResult ring_band(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs,
                     const RingBandOptions& options = {});

}  // namespace nicemesh::regions
