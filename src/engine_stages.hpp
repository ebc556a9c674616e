// The engine's stages from a validated domain to the boundary bands (design
// notes section 2), as nicemesh::mesh runs them: the acute cuts and the
// reduced domain, the feature quadtree, the classifier's options for the
// cuts, one band per ring and the acute wedges. nicemesh::mesh times the
// stages between the calls; the tests that look at one stage (the
// classifier's leaves along a cut, a ring's band under other band options)
// run the same stages instead of a copy of them.
#pragma once

#include <cstdint>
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
  // regions::kWidestWedgeFromDeg or more.
  regions::ClassifyOptions classify_options() const;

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

}  // namespace nicemesh::detail
