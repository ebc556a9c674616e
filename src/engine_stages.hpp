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
// nicemesh::mesh tries first; where it ends in a refusal for want of a
// construction (regions/no_triangulation.hpp), the long crawl of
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
  // ring pieces out of `bands`), as one more band.
  regions::BandResult acute_wedges(std::vector<regions::BandResult>& bands) const;

  const ValidDomain& input;
  const Boundary input_boundary;
  const std::vector<regions::AcuteCut> cuts;
  const regions::ReducedDomain reduced;
  const Boundary boundary;  // of the reduced domain
  quadtree::FeatureTree tree;
};

// nicemesh::mesh with the given tooth crawls tried in turn (each at most
// 65,534 generations): the first run that meshes is the result; a refusal
// for want of a construction (NoTriangulation) moves on to the next crawl,
// the last one's is thrown, and any other error ends the run at once.
// nicemesh::mesh is {kShortCrawlGenerations, kLongCrawlGenerations}; the
// tests mesh with one crawl alone to compare.
Result mesh_with_crawls(const Domain& domain, const Options& options, std::span<const int> tooth_generations);

}  // namespace nicemesh::detail
