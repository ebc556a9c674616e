// The ring band's square step (ring_band.cpp, add_square_step), its end
// clearance on acute cuts, its isosceles partners and its certified
// rounding, each on an input that needs it, run through the pipeline's
// stages so that the band can be built with and without them.
#include "regions/ring_band.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nicemesh/nicemesh.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"
#include "engine_stages.hpp"
#include "gen/general_gen.hpp"
#include "geometry/point_key.hpp"
#include "geometry/triangle_quality.hpp"
#include "io/formats.hpp"
#include "regions/acute_cut.hpp"
#include "regions/classify.hpp"
#include "support/index_csv.hpp"
#include "support/mesh_verdict.hpp"

namespace nicemesh::regions {
namespace {

// CDT's tests/inputs/"square with crack.txt" (artem-ogre/CDT, MPL-2.0; in
// ../shared/data as cdt/square_with_crack.txt): the unit square with a slit
// 2e-4 wide at its mouth down to (0.5, 0.5).
Domain square_with_crack() {
  return Domain::from_rings({{{0, 0}, {1, 0}, {1, 1}, {0.5001, 1}, {0.5, 0.5}, {0.4999, 1}, {0, 1}}});
}

// poly2tri's testbed/data/polygon_test_02.dat (jhasse/poly2tri; in
// ../shared/data as poly2tri/polygon_test_02.dat): a rectangle with a
// slanted notch in its bottom side.
Domain poly2tri_polygon_test_02() {
  return Domain::from_rings({{{0.9636984967276516, 0.7676550649687783},
                              {0.9636984967276516, -0.7676550649687641},
                              {-0.3074475690811459, -0.7676550649687641},
                              {0.09401654924378076, -0.2590574983578904},
                              {0.10567230819363671, -0.09864698028880525},
                              {-0.03901177977841874, -0.028405214140875046},
                              {-0.428964921810446, -0.08483619470406722},
                              {-0.5128305980156834, -0.12847817634298053},
                              {-0.5512747518916774, -0.2148501697175078},
                              {-0.5917836778064418, -0.7037530067555622},
                              {-0.5520451065921502, -0.7676550649687641},
                              {-0.9636984967276516, -0.7676550649687641},
                              {-0.9636984967276516, 0.767655064968778}}});
}

// CDT's tests/inputs/"Capital A.txt" (artem-ogre/CDT, MPL-2.0; in
// ../shared/data as cdt/Capital_A.txt): the letter A with its triangular
// hole.
Domain capital_a() {
  return Domain::from_rings(
      {{{0.200000, -0.776400}, {0.220000, -0.773200}, {0.245600, -0.756400}, {0.277600, -0.702000},
        {0.488800, -0.207600}, {0.504800, -0.207600}, {0.740800, -0.7396},   {0.756000, -0.761200},
        {0.774400, -0.7724},   {0.800000, -0.776400}, {0.800000, -0.792400}, {0.579200, -0.792400},
        {0.579200, -0.776400}, {0.621600, -0.771600}, {0.633600, -0.762800}, {0.639200, -0.744400},
        {0.620800, -0.684400}, {0.587200, -0.604400}, {0.360800, -0.604400}, {0.319200, -0.706800},
        {0.312000, -0.739600}, {0.318400, -0.761200}, {0.334400, -0.771600}, {0.371200, -0.776400},
        {0.371200, -0.792400}, {0.200000, -0.792400}},
       {{0.374400, -0.570000}, {0.574400, -0.5700}, {0.473600, -0.330800}}});
}

// CG:SHOP 2025 instance simple-polygon_60_0347cd75 (region boundary, no
// constraints; in ../shared/data as
// cgshop2025/instances/simple-polygon_60_0347cd75.instance.json, from
// JacobusTheSecond/nonObtuseTri, published by the CG:SHOP 2025 organisers).
// Vertex (3480, 1879) has an interior angle of 51.1 degrees, so it is cut.
Domain cgshop_simple_polygon_60() {
  return Domain::from_rings(
      {{{2578, 1824}, {2271, 1804}, {1641, 1550}, {1343, 1520}, {1228, 1939}, {1215, 1940}, {910, 1760},
        {909, 1694},  {686, 1806},  {179, 1804},  {24, 1951},   {166, 1536},  {444, 1664},  {592, 1378},
        {359, 1042},  {215, 1112},  {104, 856},   {34, 851},    {0, 668},     {223, 578},   {21, 456},
        {10, 0},      {438, 328},   {786, 266},   {815, 623},   {820, 614},   {1012, 422},  {1267, 519},
        {1410, 128},  {1760, 84},   {1849, 191},  {2030, 411},  {2569, 296},  {2342, 634},  {2480, 652},
        {2972, 786},  {2971, 208},  {3080, 167},  {3397, 137},  {3621, 37},   {3230, 372},  {3278, 485},
        {3856, 592},  {3627, 1012}, {3685, 1076}, {3616, 1168}, {3710, 1182}, {3931, 1552}, {3480, 1879},
        {3491, 1665}, {3354, 1640}, {3365, 1492}, {3155, 1058}, {2914, 1453}, {2567, 1280}, {2463, 1177},
        {2283, 1121}, {2213, 1368}, {2159, 1613}, {2414, 1532}}});
}

// The pipeline's stages as nicemesh::mesh runs them up to the acute wedges
// (detail::EngineStages), with the given band options; throws what the
// first failing stage throws. Returns the bands.
// `nearly_straight_convex_clearance`, if given, replaces the classifier's
// (to rebuild a configuration that its default now avoids).
std::vector<BandResult> bands_and_wedges(const Domain& d, RingBandOptions options,
                                         std::optional<double> nearly_straight_convex_clearance = {}) {
  const detail::ValidDomain vd = detail::validate(d);
  detail::EngineStages stages(vd, quadtree::RefineOptions{});
  stages.tree.refine();
  ClassifyOptions classify_options = stages.classify_options();
  if (nearly_straight_convex_clearance)
    classify_options.nearly_straight_convex_clearance = *nearly_straight_convex_clearance;
  const Classification cls = classify(stages.tree, classify_options);
  std::vector<BandResult> bands = stages.ring_bands(cls, std::move(options));
  stages.acute_wedges(bands);
  return bands;
}

// The whole mesh passes the checker with the guarantees: every angle at
// most 90, at least 20 at Steiner points and at least min(20, the input
// angle) at the input vertices.
void expect_nice_mesh(const Domain& d) {
  const detail::ValidDomain vd = detail::validate(d);
  const detail::Boundary b(vd);
  double smallest_input_angle = 180;
  for (std::uint32_t v = 0; v < b.vertices.size(); ++v)
    smallest_input_angle = std::min(smallest_input_angle, b.interior_angle_deg(v));
  const Result r = mesh(d);
  EXPECT_EQ(
      testsupport::mesh_problems(
          d, r, {std::min(detail::kMinAngleGuarantee, smallest_input_angle) - 1e-7, 90.0 + 2e-7, false}),
      "");
  EXPECT_GE(r.report.min_steiner_angle_deg, detail::kMinAngleGuarantee);
}

// A domain of the generated families (tests/gen/general_gen.hpp).
Domain generated(testgen::general::Family family, std::uint64_t seed, testgen::Transform transform) {
  return testgen::general::generate_general(family, seed, transform).domain();
}

// Without the isosceles partners, and without the dense tier, which finds
// bands above 20 degrees without them too (on star 2124, 27.4).
RingBandOptions without_partners() {
  RingBandOptions options;
  options.isosceles_partners_below_deg = 0;
  options.dense_fans_below_deg = 0;
  return options;
}

// The smallest angle of the bands that bands_and_wedges builds.
double smallest_band_angle(const Domain& d, const RingBandOptions& options,
                           std::optional<double> nearly_straight_convex_clearance = {}) {
  double smallest = 180;
  for (const BandResult& band : bands_and_wedges(d, options, nearly_straight_convex_clearance))
    for (const auto& t : band.triangles)
      smallest = std::min(smallest, geometry::min_angle_deg(t[0], t[1], t[2]));
  return smallest;
}

// In the generated spiral 7005 (smallest input angle 74 degrees) the
// staircase meets a wall of two small cell sides beside a coarse band
// cell; the band behind the wall's lower side has no point a good
// triangle on it could use. Without the square step (and without the
// dense tier) the best band has an angle of 15.3 degrees; with it, 20 or
// more, and the whole mesh passes.
// (poly2tri's polygon_test_02.dat needed the step until the tooth rule's
// limit went from 120 to 250 generations, the crack's mouth below until
// the teeth that the ring crosses, the letter A until the tooth rule
// covered the axis-parallel edges of slanted rings.)
TEST(RingBandSquareStep, Spiral7005NeedsIt) {
  const Domain d = generated(testgen::general::Family::spiral, 7005, testgen::Transform::none);
  RingBandOptions without;
  without.square_steps = false;
  without.dense_fans_below_deg = 0;  // which finds a band of 27.3 degrees without the step
  EXPECT_LT(smallest_band_angle(d, without), detail::kMinAngleGuarantee);
  EXPECT_GE(smallest_band_angle(d, RingBandOptions{}), detail::kMinAngleGuarantee);
  expect_nice_mesh(d);
}

// Comb 3188 of a fresh generated set (scaled by 1e-6): a tooth crawl ends
// at a wall of one coarse side (two fine ones) with the ring 0.51 of the
// side below the wall's foot, and the square's top side has an optional
// midpoint. The centred fan leaves 18.6 degrees below the wall's foot in
// the full program's best band (and the dense fans do not help), so the
// last tier runs with the off-centre square steps (ring_band.cpp,
// square_step_off_centres) and its band is above 20; the whole mesh
// passes.
TEST(RingBandSquareStep, OffCentreFanAtACrawlsEnd) {
  const Domain d = generated(testgen::general::Family::comb, 3188, testgen::Transform::scale_1e_minus6);
  RingBandOptions without;
  without.off_centre_square_steps = false;
  EXPECT_LT(smallest_band_angle(d, without), detail::kMinAngleGuarantee);
  int last_tier = 0;
  for (const BandResult& band : bands_and_wedges(d, RingBandOptions{})) last_tier += band.dense_fans;
  EXPECT_GE(last_tier, 1);
  EXPECT_GE(smallest_band_angle(d, RingBandOptions{}), detail::kMinAngleGuarantee);
  expect_nice_mesh(d);
}

TEST(RingBandSquareStep, PolygonTest02Meshes) { expect_nice_mesh(poly2tri_polygon_test_02()); }

TEST(RingBandSquareStep, SquareWithCrackMeshes) { expect_nice_mesh(square_with_crack()); }

TEST(RingBandSquareStep, CapitalAMeshes) { expect_nice_mesh(capital_a()); }

// Stars with holes 2124 (none of its angles below 70.8 degrees): at the
// 70.8-degree vertex the band's cut v A B took A at 0.30 on one edge and B
// at 0.58 on the other, and the triangle below it had an angle of 16.1
// degrees. With the isosceles partners (ring_band.cpp) the cut can be
// isosceles, and every band angle is 20 or more.
TEST(RingBandPartners, Star2124NeedsThem) {
  const Domain d = generated(testgen::general::Family::star_holes, 2124, testgen::Transform::none);
  EXPECT_LT(smallest_band_angle(d, without_partners()), detail::kMinAngleGuarantee);
  EXPECT_GE(smallest_band_angle(d, RingBandOptions{}), detail::kMinAngleGuarantee);
  expect_nice_mesh(d);
}

// Comb 7015 offset by 1e6 (cells of about 2e-3 at coordinates of 1e6),
// without the isosceles partners: the band has a foot with right angles on
// both sides (90.000003 and 89.999999 degrees after rounding). Along its
// edge no double mends both; off the line, away from the band, the two
// sum to less than 180, and 3 ulp from the line (2 before) there is one
// where both are within G2's tolerance (certify_ring_points).
TEST(RingBandCertify, FootWithRightAnglesOnBothSides) {
  const Domain d = generated(testgen::general::Family::comb, 7015, testgen::Transform::offset_1e6);
  EXPECT_NO_THROW(bands_and_wedges(d, without_partners()));
}

// A classification that runs out of rounds says where the refinement still
// went on: square_with_crack's tooth crawl along the slit takes about 1,550
// rounds, so 50 stop it inside the unit square, on the crawl.
TEST(ClassifyRounds, RunningOutNamesWhereTheRefinementWentOn) {
  const detail::ValidDomain vd = detail::validate(square_with_crack());
  const detail::Boundary boundary(vd);
  quadtree::FeatureTree tree(boundary, quadtree::RefineOptions{});
  tree.refine();
  ClassifyOptions options;
  options.max_rounds = 50;
  try {
    classify(tree, options);
    FAIL() << "50 rounds were enough";
  } catch (const MeshingError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("after 50 refinement rounds (the last cell split was at ("), std::string::npos)
        << what;
    EXPECT_GT(e.where().x, 0.0);
    EXPECT_LT(e.where().x, 1.0);
    EXPECT_GT(e.where().y, 0.0);
    EXPECT_LT(e.where().y, 1.0);
  }
  options.max_rounds = ClassifyOptions{}.max_rounds;
  EXPECT_NO_THROW(classify(tree, options));
}

// Without the end clearance on the cut A B the band puts a point close to
// A or B beside much longer intervals (the projection of a staircase
// vertex), and no blended strip of the wedge below A B is non-obtuse at
// both ends (acute_wedge.hpp); until the chain plans, that was a refusal.
// Now the chain plans mesh that wedge, and the bands and wedges keep 27.53
// degrees with or without the clearance. (Until the teeth that the ring
// crosses, simple-polygon_150_743d6b9c's 59.8 degree vertex was such a
// place, with 3.3 beside 7 to 14.)
TEST(RingBandCutEnds, ChainPlansMeshTheCutWithoutEndClearance) {
  const Domain d = cgshop_simple_polygon_60();
  RingBandOptions without;
  without.cut_end_clearance = 0;
  EXPECT_GE(smallest_band_angle(d, without), 27.5);
  EXPECT_GE(smallest_band_angle(d, RingBandOptions{}), 27.5);
  expect_nice_mesh(d);
}

// CG:SHOP 2025 instance simple-polygon_100_6101abad (region boundary, no
// constraints; in ../shared/data as
// cgshop2025/instances/simple-polygon_100_6101abad.instance.json, from
// JacobusTheSecond/nonObtuseTri, published by the CG:SHOP 2025 organisers).
Domain cgshop_simple_polygon_100() {
  return Domain::from_rings(
      {{{10375, 4650}, {10375, 4850}, {10275, 4650}, {10075, 4650}, {10075, 4850}, {10175, 5150},
        {10375, 5150}, {10175, 5350}, {9875, 5650},  {10275, 5650}, {10375, 5850}, {10275, 6150},
        {10075, 6150}, {9775, 5850},  {9675, 5850},  {9675, 6150},  {9775, 6150},  {9825, 7500},
        {10075, 7600}, {9825, 7700},  {9825, 8050},  {10075, 8300}, {10175, 8300}, {10175, 8600},
        {10075, 8600}, {9975, 8750},  {9675, 8300},  {4875, 6100},  {4225, 4850},  {3825, 5150},
        {3725, 5150},  {3925, 5650},  {4025, 5650},  {4225, 5650},  {4225, 5850},  {4125, 5850},
        {4025, 5850},  {3825, 6150},  {3925, 7600},  {4025, 8300},  {4225, 8600},  {4025, 8600},
        {3825, 8750},  {3825, 8600},  {3725, 8300},  {3675, 8050},  {3675, 7850},  {3525, 6650},
        {3425, 6450},  {3725, 5850},  {3725, 5650},  {3625, 5350},  {3525, 5150},  {3625, 4850},
        {3725, 4850},  {3825, 4850},  {3825, 4650},  {3725, 4650},  {3625, 4650},  {3625, 4350},
        {3525, 4350},  {3525, 3850},  {3625, 3650},  {3725, 3350},  {3925, 3350},  {4125, 3350},
        {3925, 3650},  {4025, 3650},  {4125, 3650},  {4225, 3650},  {4225, 3850},  {3725, 4150},
        {3925, 4150},  {4125, 4150},  {4225, 4150},  {9675, 5150},  {9875, 5150},  {9975, 4850},
        {9775, 4850},  {9875, 4650},  {9775, 4350},  {9675, 4350},  {9875, 3850},  {9675, 3650},
        {9675, 3200},  {9775, 3200},  {10075, 3350}, {10175, 3350}, {10375, 3350}, {11125, 3750},
        {11125, 4050}, {10375, 3650}, {10175, 3650}, {10075, 3650}, {10175, 3850}, {10075, 3850},
        {9975, 3850},  {10075, 4150}, {10075, 4350}, {10375, 4350}}});
}

// A ring with slanted edges takes the general band on every edge, its
// axis-parallel ones included, so the tooth rule (classify.cpp) must split
// the coarse band leaves beside those too. Under the horizontal edge
// (10275, 4650)-(10075, 4650) a band leaf of side 8 beside interior leaves
// of side 4 kept the staircase 10 below the ring, then 2 below it past a
// wall 8 high: no band ("past the staircase point (10256, 4648)") while
// the rule looked at slanted edges only.
TEST(RingBandTeeth, AxisParallelEdgeOfSlantedRing) { expect_nice_mesh(cgshop_simple_polygon_100()); }

// The screen of the starts (ring_band.cpp, starts_beating) gives the bands
// of solving every start. In Triangle's double_hex2.poly (../shared/data)
// two later starts beat the first on ring 1 (found by logging the solves of
// every start), so the screen must let them through: with the first start
// alone that band differs. The other two domains have no such start (the
// screen must then keep the first's band).
TEST(RingBandStarts, ScreenKeepsTheBandsOfEveryStart) {
  const Domain hex = io::read_domain(testdata::data_dir() + "/triangle/double_hex2.poly");
  // The full program's starts: no lean tier (which tries the nearest start
  // only) in any of the three.
  RingBandOptions screen, every, first_only;
  screen.lean_fans_within_deg = every.lean_fans_within_deg = first_only.lean_fans_within_deg = 0;
  every.screen_starts = false;
  first_only.starts = 1;
  const std::vector<BandResult> hex_first = bands_and_wedges(hex, first_only);
  const std::vector<BandResult> hex_screened = bands_and_wedges(hex, screen);
  ASSERT_GT(hex_screened.size(), 1u);
  EXPECT_NE(hex_screened[1].triangles, hex_first[1].triangles)
      << "no later start wins: the test lost its case";
  for (const Domain& d : {hex, capital_a(), cgshop_simple_polygon_60()}) {
    const std::vector<BandResult> screened = bands_and_wedges(d, screen);
    const std::vector<BandResult> solved = bands_and_wedges(d, every);
    ASSERT_EQ(screened.size(), solved.size());
    for (std::size_t r = 0; r < screened.size(); ++r)
      EXPECT_EQ(screened[r].triangles, solved[r].triangles) << "ring " << r;
  }
}

// The program's table as a ring of rows (ring_band.cpp, lay_out_rows) gives
// the bands of one row per node: a 1,000-gon of radius 1000 with a 200-gon
// hole, and the letter A (rings of 128 or 256 rows instead of tables of
// 0.1 to 9.5 million states; with too few rows for the lower moves' reach
// the test fails).
TEST(RingBandRows, RingOfRowsKeepsTheBands) {
  std::vector<Point> outer, hole;
  for (int i = 0; i < 1000; ++i)
    outer.push_back(
        {1000 * std::cos(2 * std::numbers::pi * i / 1000), 1000 * std::sin(2 * std::numbers::pi * i / 1000)});
  for (int i = 0; i < 200; ++i)
    hole.push_back({300 + 200 * std::cos(-2 * std::numbers::pi * i / 200),
                    200 * std::sin(-2 * std::numbers::pi * i / 200)});
  RingBandOptions per_node;
  per_node.ring_of_rows = false;
  for (const Domain& d : {Domain::from_rings({outer, hole}), capital_a()}) {
    const std::vector<BandResult> ring = bands_and_wedges(d, RingBandOptions{});
    const std::vector<BandResult> dense = bands_and_wedges(d, per_node);
    ASSERT_EQ(ring.size(), dense.size());
    for (std::size_t r = 0; r < ring.size(); ++r) {
      EXPECT_FALSE(ring[r].triangles.empty()) << "ring " << r;
      EXPECT_EQ(ring[r].triangles, dense[r].triangles) << "ring " << r;
    }
  }
}

RingBandOptions without_lean_tier() {
  RingBandOptions options;
  options.lean_fans_within_deg = 0;
  return options;
}

// The input vertices of d, to tell a band's Steiner corners from the
// corners at input vertices (which keep the input angle, which the program
// does not score).
std::unordered_set<geometry::PointKey, geometry::PointKeyHash> input_vertices(const Domain& d) {
  const detail::Boundary b(detail::validate(d));
  std::unordered_set<geometry::PointKey, geometry::PointKeyHash> keys;
  for (const Point& p : b.vertices) keys.insert(geometry::key_of(p));
  return keys;
}

// The smallest angle of a band at its Steiner corners.
double smallest_steiner_angle(const std::unordered_set<geometry::PointKey, geometry::PointKeyHash>& input,
                              const BandResult& band) {
  double smallest = 180;
  for (const auto& t : band.triangles)
    for (int q = 0; q < 3; ++q) {
      if (input.count(geometry::key_of(t[q])) != 0) continue;
      smallest = std::min(smallest, geometry::angle_deg(t[q], t[(q + 1) % 3], t[(q + 2) % 3]));
    }
  return smallest;
}

// The early bar (RingBandOptions::early_bar_deg, 26.5 degrees) spares
// states but never changes a band: a ring whose best band is above it
// keeps that band, one whose best is below it gets the band of the first
// bar (25) or of no bar, with the lean tier and without it. The domains
// have rings of both kinds (the test fails if they lose either): the
// letter A, a CG:SHOP polygon, Triangle's double_hex2.poly and spiral 1248
// of the long run, whose outer ring has no lean band above 25 degrees.
TEST(RingBandBars, EarlyBarKeepsTheBands) {
  const std::vector<Domain> domains{
      capital_a(), cgshop_simple_polygon_60(),
      io::read_domain(testdata::data_dir() + "/triangle/double_hex2.poly"),
      generated(testgen::general::Family::spiral, 1248, testgen::Transform::none)};
  int above = 0, below = 0;
  for (const RingBandOptions& tiers : {RingBandOptions{}, without_lean_tier()}) {
    RingBandOptions no_early = tiers;
    no_early.early_bar_deg = 0;
    for (const Domain& d : domains) {
      const std::vector<BandResult> early = bands_and_wedges(d, tiers);
      const std::vector<BandResult> late = bands_and_wedges(d, no_early);
      const auto input = input_vertices(d);
      ASSERT_EQ(early.size(), late.size());
      for (std::size_t r = 0; r < early.size(); ++r) {
        EXPECT_FALSE(early[r].triangles.empty()) << "ring " << r;
        EXPECT_EQ(early[r].triangles, late[r].triangles) << "ring " << r;
        (smallest_steiner_angle(input, early[r]) > tiers.early_bar_deg ? above : below) += 1;
      }
    }
  }
  EXPECT_GT(above, 0) << "no band above the early bar: the test lost its case";
  EXPECT_GT(below, 0) << "no band below the early bar: the test lost its case";
}

// A 400-gon of radius 100: vertices of 179.1 degrees, edges of 1.6.
Domain fine_circle() {
  std::vector<Point> ring;
  for (int i = 0; i < 400; ++i)
    ring.push_back(
        {100 * std::cos(2 * std::numbers::pi * i / 400), 100 * std::sin(2 * std::numbers::pi * i / 400)});
  return Domain::from_rings({ring});
}

// A fine circle (fine_circle) takes the lean tier (ring_band.cpp, run):
// the outer ring's band comes from the lean ring points, every angle of it
// above the first bar of 25 degrees, and the whole mesh passes. With the tier off the band is
// the full program's.
TEST(RingBandLeanFans, FineCircleTakesTheLeanTier) {
  const Domain d = fine_circle();
  const std::vector<BandResult> lean = bands_and_wedges(d, RingBandOptions{});
  ASSERT_EQ(lean.size(), 1u);
  EXPECT_TRUE(lean[0].lean_fans);
  EXPECT_GT(smallest_band_angle(d, RingBandOptions{}), 25.0);
  const std::vector<BandResult> full = bands_and_wedges(d, without_lean_tier());
  EXPECT_FALSE(full[0].lean_fans);
  EXPECT_FALSE(full[0].triangles.empty());
  expect_nice_mesh(d);
}

// The same circle with the lean tier's fewest divisions (the default,
// RingBandOptions::lean_fewest_divisions) and with every division: at its
// vertices of 179.1 degrees the fewest leave out the fifths of the angle,
// and both lean sets give a band above the first bar, different bands
// (the option is live on this ring); FineCircleTakesTheLeanTier checks
// the default's whole mesh.
TEST(RingBandLeanFans, FewestDivisionsStillTakeTheLeanTierOnTheFineCircle) {
  const Domain d = fine_circle();
  RingBandOptions every;
  every.lean_fewest_divisions = false;
  const std::vector<BandResult> fewest = bands_and_wedges(d, RingBandOptions{});
  const std::vector<BandResult> all = bands_and_wedges(d, every);
  ASSERT_EQ(fewest.size(), 1u);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_TRUE(fewest[0].lean_fans);
  EXPECT_TRUE(all[0].lean_fans);
  EXPECT_GT(smallest_band_angle(d, RingBandOptions{}), 25.0);
  EXPECT_GT(smallest_band_angle(d, every), 25.0);
  EXPECT_NE(fewest[0].triangles, all[0].triangles);
}

// Spiral 1248 of the long run (no transform): on the lean ring points its
// outer ring has no band above 25 degrees (the lean set alone gave 19.8),
// so the full program runs there and gives the band it gives without the
// tier; its other ring takes the lean tier.
TEST(RingBandLeanFans, SpiralWithoutALeanBandGetsTheFullProgram) {
  const Domain d = generated(testgen::general::Family::spiral, 1248, testgen::Transform::none);
  const std::vector<BandResult> tiered = bands_and_wedges(d, RingBandOptions{});
  const std::vector<BandResult> full = bands_and_wedges(d, without_lean_tier());
  ASSERT_EQ(tiered.size(), 2u);
  ASSERT_EQ(full.size(), 2u);
  EXPECT_FALSE(tiered[0].lean_fans);
  EXPECT_FALSE(tiered[0].triangles.empty());
  EXPECT_EQ(tiered[0].triangles, full[0].triangles);
  EXPECT_TRUE(tiered[1].lean_fans);
  expect_nice_mesh(d);
}

RingBandOptions without_dense_tier() {
  RingBandOptions options;
  options.dense_fans_below_deg = 0;
  return options;
}

// Near-collinear 3606 of a fresh generated set (no transform): a nearly
// straight convex vertex one fine cell below a staircase wall, whose fan
// has to split the angle at a direction that neither the usual fractions
// of it nor the nearby staircase vertices' directions give. The full
// program's best band has an angle below 20 degrees (17.8), so the dense
// tier runs (ring_band.cpp, run) and its band is above 20. Since session
// 31 the classifier keeps such a vertex 1.25 cells from the staircase
// (ClassifyOptions::nearly_straight_convex_clearance) and the full
// program keeps 26.6 degrees there, so the test rebuilds the
// configuration with the clearance of 1.0 it had before; the whole mesh
// (default options) passes.
TEST(RingBandDenseFans, NearlyStraightVertexBelowAWallGetsTheDenseTier) {
  const Domain d = generated(testgen::general::Family::near_collinear, 3606, testgen::Transform::none);
  constexpr double kClearanceBefore = 1.0;
  EXPECT_LT(smallest_band_angle(d, without_dense_tier(), kClearanceBefore), detail::kMinAngleGuarantee);
  int dense = 0;
  for (const BandResult& band : bands_and_wedges(d, RingBandOptions{}, kClearanceBefore))
    dense += band.dense_fans;
  EXPECT_GE(dense, 1);
  EXPECT_GE(smallest_band_angle(d, RingBandOptions{}, kClearanceBefore), detail::kMinAngleGuarantee);
  EXPECT_GE(smallest_band_angle(d, without_dense_tier()), detail::kMinAngleGuarantee);
  expect_nice_mesh(d);
}

// A ring whose full band is above the bar keeps that band: the tier does
// not run (no band of the letter A, a CG:SHOP polygon and Triangle's
// double_hex2.poly comes from it) and the bands are those without it.
TEST(RingBandDenseFans, RingsAboveTheBarKeepTheirBands) {
  const std::vector<Domain> domains{capital_a(), cgshop_simple_polygon_60(),
                                    io::read_domain(testdata::data_dir() + "/triangle/double_hex2.poly")};
  for (const Domain& d : domains) {
    const std::vector<BandResult> tiered = bands_and_wedges(d, RingBandOptions{});
    const std::vector<BandResult> without = bands_and_wedges(d, without_dense_tier());
    ASSERT_EQ(tiered.size(), without.size());
    for (std::size_t r = 0; r < tiered.size(); ++r) {
      EXPECT_FALSE(tiered[r].dense_fans) << "ring " << r;
      EXPECT_EQ(tiered[r].triangles, without[r].triangles) << "ring " << r;
    }
  }
}
}  // namespace
}  // namespace nicemesh::regions
