// The engine's stages from a validated domain to the boundary bands (design
// notes section 2), as nicemesh::mesh runs them: the acute cuts and the
// reduced domain, the feature quadtree, the classifier's options for the
// cuts, one band per ring and the acute wedges. nicemesh::mesh times the
// stages between the calls; the tests that look at one stage (the
// classifier's leaves along a cut, a ring's band under other band options)
// run the same stages instead of a copy of them.
#pragma once

#include <cstdint>
#include <nicemesh/nicemesh.hpp>
#include <span>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"
#include "quadtree/refine.hpp"
#include "regions/acute_cut.hpp"
#include "regions/band.hpp"
#include "regions/classify.hpp"
#include "regions/ring_band.hpp"

namespace nicemesh::detail {

// The smallest angle the engine guarantees at every corner (G3's c) for the
// domains it supports today. Measured by the configuration census.
constexpr double kMinAngleGuarantee = 20.0;

// The short tooth crawl (regions::ClassifyOptions::tooth_generations) that
// nicemesh::mesh tries first (with the coarse cells below, then with the
// default ones); where it ends in a refusal for want of a construction
// (regions/no_triangulation.hpp), the long crawl of
// kLongCrawlGenerations follows, the engine of every measurement before
// session 33. The crawl carries the smallest cell size along the ring, one
// cell a generation; the long one runs along whole edges (on
// polygon_test_02.dat 20,323 triangles against 3,492), but past the end of
// a short one the band sometimes has no triangulation (the construction
// for a crawl's end is missing, docs/ENGINE-LOG.md session 28). In the
// short run the general bands keep only the band program's first tier
// (RingBandOptions::first_bar_only: every angle above 25 degrees). Measured
// on the 37 CGAL-table files with slanted edges (triangles in all, the
// files that needed the long crawl counted at its count), with every tier
// in the short run: 1,000 generations 1,326,896; 32 1,063,113 (1 file
// refused), 16 1,030,211 (1), 8 994,975 (3); 16 with the first tier only,
// as kept, 1,213,279 (4 files meshed with the long crawl).
constexpr int kShortCrawlGenerations = 16;
constexpr int kLongCrawlGenerations = regions::kLongToothCrawl;

// Not copyable or movable: the feature tree refers to `boundary`.
class EngineStages {
 public:
  // Plans the acute cuts of `vd` (below regions::kCutAcuteBelowDeg), cuts
  // them off and builds the feature quadtree of the reduced domain (not yet
  // refined: `tree.refine()` is the quadtree stage).
  EngineStages(const ValidDomain& vd, const quadtree::RefineOptions& refine);
  EngineStages(const EngineStages&) = delete;
  EngineStages& operator=(const EngineStages&) = delete;

  // The classifier's options for the cuts: their segments keep leaves of a
  // bounded size ratio along them, of one size along the cuts of
  // regions::kWidestWedgeFromDeg or more; the tooth crawl's limit.
  regions::ClassifyOptions classify_options(int tooth_generations = kLongCrawlGenerations) const;

  // One band per ring of the classification: the general ring band (with
  // `options`, the cuts' segments added) on rings with a slanted edge, the
  // rectilinear band on the others.
  std::vector<regions::BandResult> ring_bands(const regions::Classification& cls,
                                              regions::RingBandOptions options = {}) const;

  // The acute wedges on the points the bands put on the cuts (takes those
  // ring pieces out of `bands`), as one more band, with no angle below
  // `min_angle_deg` (at an input vertex, below the smaller of it and the
  // input angle).
  regions::BandResult acute_wedges(std::vector<regions::BandResult>& bands,
                                   double min_angle_deg = kMinAngleGuarantee) const;

  const ValidDomain& input;
  const Boundary input_boundary;
  const std::vector<regions::AcuteCut> cuts;
  const regions::ReducedDomain reduced;
  const Boundary boundary;  // of the reduced domain
  quadtree::FeatureTree tree;
};

// The coarse cells of nicemesh::mesh's first run: a cell sees the features
// within 0.75 of its side (RefineOptions::reach, 1.5 by default) and every
// input vertex has a 3 x 3 block of equal cells (vertex_block 1, 3 by
// default), so the cells near a feature are about twice as large. Measured
// as the first run of the ladder before the two of session 33, on the 37
// CGAL-table files (median ratio to CGAL's triangles / triangles in all /
// files the coarse run meshed): reach 1.0 with 3 x 3 blocks 74.3 /
// 1,084,447 / 24; 0.75 with 5 x 5 66.0 / 829,722 / 27; 0.75 with 3 x 3 60.8
// / 650,941 / 25 (kept); 0.75 with 1 x 1 57.6 / 843,749 / 24; 0.6 with 3 x 3
// 80.6 / 834,451 / 17; without it 93.2 / 1,213,279. With 0.5 and 5 x 5
// blocks as the only run, 10 of the 37 were refused.
//
// The classifier's vertex clearances (ClassifyOptions: 1.0 to 1.5 cell
// sides at slanted vertices) look only at the vertices in a cell's feature
// list, those within reach * g of the cell (a square grown by it), so with
// this reach a vertex more than 0.75 cell sides off the cell along either
// axis is not seen: in the coarse run the clearances act as at most that
// (0.75 to 1.06 cell sides, by direction). Much of what
// the coarse cells save comes from it. Measured in session 36 on the 37
// CGAL-table files with the clearances held in full there (the parent's
// list, and the clearance in the smaller of the cell's side and the side
// of the vertex's leaf, as a larger cell beside a block of small ones
// otherwise leaves a pocket of band): the coarse run kept on 5 files
// instead of 28, median ratio 46.8 -> 75.8, triangles 490,561 -> 949,388.
// On issue 3's disk the coarse run is refused either way: as it is, ring 0
// has an angle of 21.6 degrees where a vertex sits 1.1 cells from an
// interior cell (within the 1.25 it would keep); with the clearances held,
// ring 0 has no non-obtuse band past a staircase corner beside band cells
// twice the size of the interior ones.
constexpr double kCoarseReach = 0.75;
constexpr int kCoarseVertexBlock = 1;
// ... and before that run one with no block (vertex_block 0: the vertex's
// own cell only), kept where its bands fit above the first bar and every
// angle is above kCoarseMinAngle, as for the 3 x 3 blocks. On the 37
// CGAL-table files (session 35) 24 of them mesh with it, 19 with fewer
// triangles than before and 5 with as many, none with more (up to 3.5
// times fewer: tank.dat, which the 3 x 3 blocks refused, as they did
// Orange_County.txt and simple-polygon_100_4b4ba391); median ratio 60.8 ->
// 56.1, triangles 650,941 -> 602,965, the CLI's time on the 37 files 5.2 ->
// 5.8 s (the runs refused before the 3 x 3 one). The census's worst goes
// 25.30 -> 25.42 degrees (ring_band_census_test.cpp, kOffGridFloor).
constexpr int kCoarsestVertexBlock = 0;
// ... and a mesh of the coarse run is kept only if every angle is at
// least this (at an input vertex, at least the smaller of this and its
// input angle), the band program's first bar (RingBandOptions::
// first_bar_deg), so the coarse cells cost no angle below 25 degrees
// that the default cells would not: their acute wedges went down to 21.28
// degrees in the census (acute vertices off the grid, 62.5 to 70 degrees),
// against 25.61 with the default cells.
constexpr double kCoarseMinAngle = 25.0;
// ... and its classification gives up (a refusal, so the default cells
// follow) after this many rounds that end in the staircase matching's
// splits (ClassifyOptions::max_staircase_rounds). On comb 5020 (offset by
// 1e6) of the 1,000-run the coarse cells' staircase took 593 such rounds
// (16.9 s of the coarse run's classification, to end in a refused band;
// the default cells mesh it in 1.1 s with none), while no coarse run that
// meshed among 500 domains of the 1,000-run took more than 13.
constexpr int kCoarseStaircaseRounds = 32;

// One run of nicemesh::mesh's ladder (mesh_with_runs).
struct EngineRun {
  int tooth_generations = kLongCrawlGenerations;  // at most 65,534
  // The quadtree's coarse boundary cells (kCoarseReach, kCoarseVertexBlock)
  // instead of RefineOptions' defaults. Only on domains whose every ring
  // has a slanted edge: rect_band, which meshes the rectilinear rings,
  // needs the defaults' 7 x 7 vertex blocks and split rules (with the
  // coarse cells its staircase corners stop matching the ring's).
  bool coarse_cells = false;
  // The coarse cells' vertex blocks (RefineOptions::vertex_block).
  int coarse_vertex_block = kCoarseVertexBlock;
};

// nicemesh::mesh with the given runs tried in turn: the first run that
// meshes is the result; a refusal for want of a construction
// (NoTriangulation) moves on to the next run, the last one's is thrown, and
// any other error ends the run at once. Every run but the last keeps only
// bands above the band program's first bar (RingBandOptions::first_bar_only).
// A coarse run that is not the last is skipped on a domain with a
// rectilinear ring; a last one runs there with the default cells.
// nicemesh::mesh is {coarse with kCoarsestVertexBlock, kShortCrawlGenerations},
// {coarse with kCoarseVertexBlock, kShortCrawlGenerations},
// {kShortCrawlGenerations}, {kLongCrawlGenerations}, without the coarse runs
// where the options bound the size (api.cpp); the tests mesh with one run
// alone to compare.
Result mesh_with_runs(const Domain& domain, const Options& options, std::span<const EngineRun> runs);

}  // namespace nicemesh::detail
