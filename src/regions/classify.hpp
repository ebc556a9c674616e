// Classification of the quadtree leaves against the domain, and the
// staircases: the boundaries of the union of interior cells.
//
// A leaf is an *interior cell* when its centre is inside the domain and the
// closed cell keeps a clearance of at least alpha * g from the boundary
// (g its side). Interior cells are triangulated by the square templates
// (mesh/); everything else inside the domain is the *band* of some ring: the
// region between the ring and its staircase, triangulated by regions/rect_band.
#pragma once

#include <cstdint>
#include <vector>

#include "quadtree/refine.hpp"

namespace nicemesh::regions {

// A vertex of a staircase. Optional vertices are midpoints of an interior
// cell's side that faces the band in one piece; the band may use them or not.
struct StairVertex {
  Point p;
  bool optional = false;
  std::int64_t owner = -1;  // for optional midpoints: the interior leaf
  int owner_side = -1;      // and its side
  std::uint32_t cell = 0;   // the interior leaf the vertex belongs to (for feature lookups)
  double g = 0;             // size of the interior cell the vertex belongs to
};

// A closed staircase, with the interior cells on its left: ring direction.
struct Staircase {
  std::vector<StairVertex> vertices;
};

struct Classification {
  std::vector<std::uint8_t> interior;  // per cell index
  std::vector<std::uint32_t> leaves;
  // One staircase per ring (index = ring). Filled by classify().
  std::vector<Staircase> stairs;
};

// The long tooth crawl (ClassifyOptions::tooth_generations), in generations.
inline constexpr int kLongToothCrawl = 1000;

struct ClassifyOptions {
  double alpha = 0.5;
  // The clearance from a slanted edge, in cell sides: from
  // slanted_alpha_near_axis for an edge almost along an axis to
  // slanted_alpha_diagonal at 45 degrees, linear in the tangent of the
  // edge's angle to the nearer axis. The band of a slanted edge is
  // triangulated by ring_band's program. With one clearance for every slope
  // and c = 20, 0.5 meshed 41 and 0.4 60 of 200 moderate domains (seeds
  // 1000-1199); 0.35 and 0.45 fewer. By slope, measured as 200 moderate
  // domains from seed 1000 / 140 of every family from seed 7000 / the
  // general census of 611 / files of ../shared/data that mesh:
  //   - before ring_band's square steps: 0.4 -> 0.4 164 / 40 / 587 / 24;
  //     0.5 -> 0.35 173 / 45 / 591 / 23; 0.7 -> 0.3 176 / 53 / 601 / 26,
  //     but 0.7 broke the thin channels of 0.5 and 1 degree spikes and
  //     square_with_crack.txt (a 2-cell wall beside a coarse band cell:
  //     the square step's configuration);
  //   - with them: 0.6 -> 0.3 179 / 64 / 601 / 31; 0.7 -> 0.3 185 / 62 /
  //     601 / 32 (with an earlier form of their ray points: 0.4 -> 0.4
  //     172 / 50 / 587 / 30, 0.8 -> 0.3 179 / 61 / 601 / 28). 0.7 leaves
  //     angles of 18.4 and 14.6 degrees in the 1 and 5 degree spike
  //     channels (AcuteCut.SpikeTipStaysInOneTriangle), so the default is
  //     0.6 -> 0.3.
  // Edges along an axis keep alpha, so rectilinear domains mesh as before.
  double slanted_alpha_near_axis = 0.6;
  double slanted_alpha_diagonal = 0.3;
  // At a reflex vertex with a slanted edge, the clearance from the two
  // edges continued through the vertex into the domain (the single slanted
  // clearance before the slope-dependent one).
  double slanted_corner_alpha = 0.4;
  // ... but only at reflex vertices below this interior angle. The two
  // continued edges meet at 360 degrees minus the angle; near a slit's end
  // (close to 360) they run together, and the cells along them for 3 cell
  // sides became a tail of band pointing away from the tip, too far from
  // the ring for any band triangle (slit 5109 of the 1,000-run, seed 5000).
  double corner_extension_below_deg = 330.0;
  // Clearance from reflex vertices, in cell sides: the band must leave room
  // for the fan around the vertex.
  double reflex_clearance = 0.5;
  // The same at reflex vertices with a slanted edge (ring_band's fans need
  // more room than rect_band's vertex regions): on 200 moderate property
  // domains (seeds 1000-1199) 0.5 meshes 17, 0.75 meshes 22, 1.0 20 and
  // 1.25 19 (with c = 25, early on). With the teeth that the ring crosses
  // (classify.cpp), as 200 moderate (seed 1000) / 140 of every family
  // (seed 7000) / census of 611 / shared-data files that mesh: 0.75 198 /
  // 123 / 608 / 41, 1.0 200 / 132 / 608 / 44, 1.25 200 / 133 / 609 / 48,
  // 1.5 200 / 133 / 609 / 49 (triangles on the shared files with slanted
  // edges: median +0.05 % for 1.25).
  double slanted_reflex_clearance = 1.5;
  // ... except at slanted reflex vertices within nearly_straight_within_deg
  // of 180 degrees: there the disc of 1.5 cells cuts a notch into the
  // staircase beside an almost straight ring, and where the ring is nearly
  // along an axis the notch leaves a step two cells wide under the band
  // with no ring point over it, so no band triangle can stand on it
  // (near-collinear runs 1092 and 2176 of the long run, beside vertices of
  // 180.0013 and 180.0002 degrees: no band). Such a vertex needs less room
  // for its fan, but not none: the convex clearance of 1.0 meshes 1092 and
  // 2176 and refuses seven other near-collinear runs (angles below 20 and
  // one no band); 1.25 and 1.4 mesh all nine and six more near-collinear
  // runs refused in earlier runs (within 0.1, 1 or 5 degrees of straight
  // alike). Within 1 degree, on the 37 CGAL-table files 1.25 moves
  // six counts by at most 0.1 % and 1.4 three; within 180 degrees (every
  // slanted reflex vertex) 1.25 refuses a file and 1.4 moves 36 counts.
  // On a fresh set of 10,003 generated domains (seeds 3000-4428) 1.25
  // refuses near-collinear 3493 (no band), which 1.4 and 1.5 mesh; so 1.4.
  double nearly_straight_reflex_clearance = 1.4;
  double nearly_straight_within_deg = 1.0;
  // Clearance from convex vertices with a slanted edge, in cell sides. Such
  // a vertex is a fixed point of the ring that the band must join to the
  // staircase; with only the edges' clearance a staircase corner could come
  // within half a cell of it, and the triangles between them had angles
  // down to 13 degrees. Regular n-gons of radius 1000
  // (tests/smooth_rings_test.cpp): without it n = 64, 100, 200 and 1000
  // fail (16, 32 and 500 mesh); 0.75 meshes all but 64, 1.0 all of them.
  // Before the tooth splits at corner neighbours (classify.cpp), on 200
  // moderate domains (seed 1000) / 140 of every family (seed 7000) / the
  // census of 611 / shared-data files: 0 (none) 179 / 65 / 608 / 32, 0.75
  // and 1.0 181 / 71 / 608 / 32, 1.5 181 / 70 / 607 / 32.
  double slanted_convex_clearance = 1.0;
  // ... and within nearly_straight_within_deg of 180 degrees (a convex
  // vertex of a nearly collinear run), more. With 1.0 such a vertex could
  // sit one cell below a staircase corner beside a notch of the staircase,
  // where no band triangle on the corner kept 20 degrees: near-collinear
  // 9052 of the set of seeds 9000-10428 (18.33 degrees, 35 corners below
  // 20 at a dozen places along its runs), 13254 and 13379 of the set of
  // seeds 13000-14428 were refused. 1.25 and 1.4 mesh all three (9052:
  // smallest angle 27.6); 1.25 moves 11 of the 243 files of
  // ../shared/data (20 with --boundary-only) by at most 1.5 % of their
  // triangles and no smallest angle (docs/ENGINE-LOG.md, session 31).
  double nearly_straight_convex_clearance = 1.25;
  // Classification rounds (each splits something and classifies again) before
  // giving up. The tooth rule refines one generation per round, so a crawl of
  // kToothGenerations (classify.cpp) generations along a thin part takes
  // several hundred rounds (the census's 1-degree vertex needed more than 400
  // with 120 generations); 2,000 -> 6,000 with 1,000 generations; 6,000 ->
  // 20,000 once the rounds became incremental (a round of the crawl costs well
  // under a millisecond: slit 1205's first 6,000 took 0.6 s): slits 1205 and
  // 1962 and comb 1380 of the long property run (seeds 1000-2428) mesh after
  // 6,850, 7,678 and 7,315 rounds (2.8, 3.5 and 5.8 s; 357,000 to 505,000
  // triangles).
  int max_rounds = 20000;
  // ... of them, the rounds that end in the staircase matching's splits
  // (each one rebuilds the staircase of the whole tree, tens of
  // milliseconds on a comb of 45 vertices) before the classifier refuses
  // with detail::NoTriangulation. The coarse run of nicemesh::mesh sets
  // detail::kCoarseStaircaseRounds; by default no limit of its own.
  int max_staircase_rounds = 20000;
  // The tooth crawl's limit (classify.cpp, above Classifier::run): teeth
  // split because of a finer interior neighbour that is the child of a
  // split tooth of this generation or later do not count, so the small size
  // follows the ring for at most this many cells beyond where it starts.
  // kLongToothCrawl is the crawl that every domain the engine meshes was
  // first measured with; nicemesh::mesh tries detail::kShortCrawlGenerations
  // first (engine_stages.hpp). Below 65,535 (16 bits per cell).
  int tooth_generations = kLongToothCrawl;
  // Deep column tips (classify.cpp, Classifier::deep_column_tips): split the
  // band leaf beyond the end of an interior column one leaf wide where the
  // band ahead is a dead end of a channel. Off only to measure it.
  bool deep_column_tips = true;
  // Pockets at a reflex vertex's clearance (classify.cpp,
  // Classifier::demote_pocket_flanks): demote an interior leaf hanging into
  // the band beside a band leaf with interior on three sides, where the
  // band leaf is within the clearance of a reflex slanted vertex of at
  // least pocket_flanks_from_deg. Off only to measure it.
  bool demote_pocket_flanks = true;
  double pocket_flanks_from_deg = 270.0;
  // The cut A B of each acute vertex (acute_cut.hpp; segment indices of the
  // reduced domain) gets evenly sized band leaves: a leaf that A B
  // crosses is split while it is more than cut_base_size_ratio times the
  // smallest leaf A B crosses, unless A B would then be more than
  // cut_base_max_cells of the smallest leaves long (see
  // Classifier::uneven_cut_base_leaves for why and what was measured).
  std::vector<std::uint32_t> cut_segments;
  double cut_base_size_ratio = 2.0;
  // The cuts of wide wedges (segment indices, also in cut_segments) take
  // wide_cut_base_size_ratio instead (1: every leaf on A B of one size).
  // The pipeline lists the cuts of 63 degrees or more (engine_stages.cpp; see
  // Classifier::uneven_cut_base_leaves).
  std::vector<std::uint32_t> wide_cut_segments;
  double wide_cut_base_size_ratio = 1.0;
  double cut_base_max_cells = 1024.0;
};

// Classifies the leaves, removes pinches (interior cells that meet only at a
// corner along the band), and matches every ring to exactly one staircase.
// Where the bands of two rings are not separated by interior cells (or a
// ring has no staircase), the band cells there are split and the tree
// rebalanced, until every ring has its own band.
Classification classify(quadtree::FeatureTree& tree, const ClassifyOptions& options);

}  // namespace nicemesh::regions
