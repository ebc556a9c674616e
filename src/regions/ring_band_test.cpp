// The ring band's square step (ring_band.cpp, add_square_step) on an input
// that needs it, run through the pipeline's stages so that the band can be
// built with and without the step.
#include "regions/ring_band.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nicemesh/nicemesh.hpp>
#include <numbers>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"
#include "regions/acute_cut.hpp"
#include "regions/classify.hpp"
#include "support/mesh_verdict.hpp"

namespace nicemesh::regions {
namespace {

// CDT's tests/inputs/"square with crack.txt" (artem-ogre/CDT, MPL-2.0; in
// ../shared/data as cdt/square_with_crack.txt): the unit square with a slit
// 2e-4 wide at its mouth down to (0.5, 0.5).
Domain square_with_crack() {
  return Domain::from_rings({{{0, 0}, {1, 0}, {1, 1}, {0.5001, 1}, {0.5, 0.5}, {0.4999, 1}, {0, 1}}});
}

// The band of the reduced domain's one ring, as nicemesh::mesh builds it
// (acute cut, quadtree, classification), with the given options.
BandResult crack_band(const RingBandOptions& options) {
  const detail::ValidDomain vd = detail::validate(square_with_crack());
  const detail::Boundary input(vd);
  const std::vector<AcuteCut> cuts = plan_acute_cuts(input, 60.0);  // api.cpp's kCutAcuteBelow
  const ReducedDomain reduced = cut_acute_vertices(vd, cuts);
  const detail::Boundary boundary(reduced.domain);
  quadtree::FeatureTree tree(boundary, quadtree::RefineOptions{});
  tree.refine();
  const Classification cls = classify(tree, ClassifyOptions{});
  return ring_band(tree, 0, cls.stairs[0], options);
}

// At the slit's mouth the staircase steps from coarse to fine cells with a
// wall of two small sides beside a coarse band cell; the band behind the
// wall's lower side has no point a non-obtuse triangle on it could use.
// Without the step the program finds no band; with it the band is found and
// verified (ring_band verifies every band it returns), and the whole mesh
// passes the checker with the guarantees.
TEST(RingBandSquareStep, CrackMouthNeedsIt) {
  RingBandOptions without;
  without.square_steps = false;
  EXPECT_THROW(crack_band(without), MeshingError);
  EXPECT_NO_THROW(crack_band(RingBandOptions{}));

  const Domain d = square_with_crack();
  const Result r = mesh(d);
  const double tip = 2 * std::atan(1e-4 / 0.5) * 180 / std::numbers::pi;  // the slit's angle, degrees
  EXPECT_EQ(testsupport::mesh_problems(d, r, {tip - 1e-7, 90.0 + 2e-7, false}), "");
  EXPECT_GE(r.report.min_steiner_angle_deg, 20.0);
}

}  // namespace
}  // namespace nicemesh::regions
