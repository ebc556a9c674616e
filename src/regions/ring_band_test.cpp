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

// CG:SHOP 2025 instance simple-polygon_150_743d6b9c (region boundary, no
// constraints; in ../shared/data as
// cgshop2025/instances/simple-polygon_150_743d6b9c.instance.json, from
// JacobusTheSecond/nonObtuseTri, published by the CG:SHOP 2025 organisers).
// Vertex (2953, 4017) has an interior angle of 59.78 degrees, just below
// api.cpp's kCutAcuteBelow, so it is cut.
Domain cgshop_simple_polygon_150() {
  return Domain::from_rings(
      {{{2874, 2810}, {2843, 2810}, {2724, 2810}, {2772, 2686}, {2803, 2623}, {2465, 2686}, {2417, 2883},
        {2299, 2883}, {2339, 2961}, {2283, 3056}, {2213, 3056}, {2126, 2946}, {2181, 2883}, {2055, 2686},
        {2024, 3111}, {1717, 3111}, {1669, 2930}, {1551, 3032}, {1488, 3032}, {1425, 3032}, {1354, 2914},
        {1213, 2946}, {929, 3371},  {937, 3473},  {1299, 3237}, {1362, 3237}, {1425, 3395}, {1488, 3395},
        {2157, 3371}, {2165, 3473}, {2575, 3473}, {2882, 3473}, {2953, 4017}, {2803, 3954}, {2496, 3954},
        {2087, 3954}, {1748, 4017}, {1630, 4134}, {1134, 4017}, {858, 3954},  {827, 4017},  {110, 4017},
        {142, 3954},  {528, 3473},  {575, 3395},  {646, 3395},  {646, 3237},  {575, 3237},  {386, 3111},
        {79, 3111},   {0, 2812},    {31, 2812},   {150, 2810},  {181, 2810},  {110, 2686},  {449, 2623},
        {417, 2686},  {331, 2810},  {465, 2898},  {543, 2961},  {606, 2883},  {638, 2883},  {701, 2961},
        {614, 3056},  {646, 3056},  {795, 3111},  {748, 2930},  {780, 2914},  {858, 2623},  {1165, 2623},
        {1244, 2142}, {646, 2064},  {575, 2064},  {575, 1906},  {614, 1906},  {646, 1906},  {780, 1583},
        {638, 1552},  {606, 1552},  {575, 1552},  {465, 1567},  {575, 1724},  {386, 1780},  {79, 1780},
        {331, 1479},  {181, 1479},  {31, 1481},   {0, 1481},    {110, 1355},  {520, 709},   {614, 733},
        {646, 575},   {646, 394},   {614, 394},   {543, 299},   {575, 221},   {638, 221},   {701, 299},
        {748, 268},   {795, 449},   {1165, 1292}, {1134, 1355}, {1354, 1583}, {1362, 1701}, {1551, 1701},
        {1488, 1906}, {1362, 1906}, {1488, 2064}, {1551, 2064}, {2165, 2142}, {2252, 2064}, {2283, 2064},
        {2283, 1906}, {2252, 1725}, {2268, 1552}, {2157, 1599}, {2024, 1780}, {1780, 1292}, {1858, 811},
        {1425, 733},  {1299, 733},  {1299, 575},  {1362, 575},  {1488, 370},  {1425, 370},  {1354, 252},
        {1299, 370},  {1213, 284},  {1354, 0},    {1433, 0},    {2213, 394},  {2339, 299},  {2417, 221},
        {2693, 148},  {2724, 148},  {2874, 148},  {2283, 394},  {2252, 575},  {2165, 811},  {2575, 811},
        {2874, 709},  {2803, 1292}, {2772, 1355}, {2693, 1479}, {2724, 1479}, {2843, 1479}, {2874, 1479},
        {3024, 1479}, {2953, 2686}, {2992, 2810}}});
}

// The pipeline's stages as nicemesh::mesh runs them up to the acute wedges,
// with the given band options; throws what the first failing stage throws.
void bands_and_wedges(const Domain& d, RingBandOptions options) {
  const detail::ValidDomain vd = detail::validate(d);
  const detail::Boundary input(vd);
  const std::vector<AcuteCut> cuts = plan_acute_cuts(input, 60.0);  // api.cpp's kCutAcuteBelow
  const ReducedDomain reduced = cut_acute_vertices(vd, cuts);
  const detail::Boundary boundary(reduced.domain);
  quadtree::FeatureTree tree(boundary, quadtree::RefineOptions{});
  tree.refine();
  const Classification cls = classify(tree, ClassifyOptions{});
  options.cut_segments = reduced.cut_segment;
  std::vector<BandResult> bands;
  for (std::uint32_t r = 0; r < cls.stairs.size(); ++r)
    bands.push_back(ring_band(tree, r, cls.stairs[r], options));
  mesh_acute_cuts(reduced, boundary, cuts, bands);
}

// Without the end clearance on the cut A B, the band puts a point 3.3 from
// A beside intervals of 7 to 14 (the projection of a staircase vertex), and
// no strip of the wedge below A B is non-obtuse at both ends. With it the
// wedge is found and the whole mesh passes the checker with the guarantees.
TEST(RingBandCutEnds, NearSixtyDegreeCutNeedsEndClearance) {
  const Domain d = cgshop_simple_polygon_150();
  RingBandOptions without;
  without.cut_end_clearance = 0;
  EXPECT_THROW(bands_and_wedges(d, without), MeshingError);
  EXPECT_NO_THROW(bands_and_wedges(d, RingBandOptions{}));

  const Result r = mesh(d);
  EXPECT_EQ(testsupport::mesh_problems(d, r, {20.0 - 1e-7, 90.0 + 2e-7, false}), "");
}

}  // namespace
}  // namespace nicemesh::regions
