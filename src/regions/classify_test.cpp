// The classifier's rule for the cuts of acute vertices (classify.cpp,
// Classifier::uneven_cut_base_leaves): the leaves a cut A B crosses stay
// within a size ratio of 2, so that the acute wedge gets about evenly
// spaced band points on A B. The domains are five that the engine fuzzer
// found refused (fuzz/corpus/mesh_engine: 334bbb57..., 56bfdb85...,
// wedge_33_intervals, cut_416_leaves and cut_266_leaves; duplicate
// vertices dropped).
#include "regions/classify.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"
#include "engine_stages.hpp"
#include "gen/general_gen.hpp"
#include "regions/acute_cut.hpp"
#include "regions/ring_band.hpp"
#include "support/census_domains.hpp"
#include "support/mesh_verdict.hpp"

namespace nicemesh::regions {
namespace {

const std::vector<Domain>& fuzzed_domains() {
  static const std::vector<Domain> domains = {
      // 23 intervals of 0.027 to 1.28 on the cut of its 21.8-degree vertex
      // (0.1, 0.1): the crawl from the thin part at (40.1, 40.1) lines
      // the leg along y = x with small cells; the wedge kept 8.5 degrees.
      Domain::from_rings({{{0.1, 0.1}, {40.1, 40.1}, {39.1, 35.1}, {65.1, 136.1}, {40.1, 100.1}}}),
      // A 32.4-degree vertex at (250, 0) beside the crawl from the
      // vertex (125, 1), half a unit above the opposite edge (11.8 degrees).
      Domain::from_rings({{{125, 1}, {0, 120}, {0, 1}, {250, 0}, {100, 96}}}),
      // A 23.5-degree vertex at (100.1, 0.1) and a 0.08-degree spike at
      // (65.1, 41.1); 33 intervals on the cut (14.3 degrees).
      Domain::from_rings({{{3.1, 0.1}, {3.1, 40.1}, {65.1, 41.1}, {8.1, 40.1}, {100.1, 0.1}}}),
      // Two of session 25's fuzz run at offset 1e6, whose cuts are 416 and
      // 266 of their smallest leaves long (refused with a cap of 256: "could
      // not mesh the cut", 81 intervals, and 14.4 degrees).
      Domain::from_rings({{{1e6, 1e6 + 1}, {1e6, 1e6 + 250}, {1e6 + 255, 1e6 + 120}, {1e6, 1e6}}}),
      Domain::from_rings({{{1e6 + 250, 1e6 + 120}, {1e6 + 251, 1e6}, {1e6 + 250, 1e6}, {1e6, 1e6}}}),
  };
  return domains;
}

// Which cut rule classify gets: none, the engine's options
// (EngineStages::classify_options: ratio 2 along the cuts, 1 along the
// wide ones) or those with every cut taking ratio 2.
enum class CutRule { none, ratio_two, engine };

// The largest ratio of leaf sizes along any cut A B after classification
// under `rule`.
double worst_cut_base_ratio(const Domain& d, CutRule rule) {
  const detail::ValidDomain vd = detail::validate(d);
  detail::EngineStages stages(vd, quadtree::RefineOptions{});
  stages.tree.refine();
  const ReducedDomain& reduced = stages.reduced;
  const detail::Boundary& boundary = stages.boundary;
  quadtree::FeatureTree& tree = stages.tree;
  ClassifyOptions options;
  if (rule != CutRule::none) options = stages.classify_options();
  if (rule == CutRule::ratio_two) options.wide_cut_segments.clear();
  classify(tree, options);
  double worst = 0;
  for (const std::uint32_t s : reduced.cut_segment) {
    const auto e = std::find_if(boundary.edges.begin(), boundary.edges.end(),
                                [&](const detail::RingEdge& edge) { return edge.segment == s; });
    EXPECT_NE(e, boundary.edges.end());
    if (e == boundary.edges.end()) continue;
    double lo = 1e300, hi = 0;
    for (const std::uint32_t c :
         tree.leaves_along(boundary.vertices[e->a], boundary.vertices[e->b], 100000)) {
      const double g = tree.quadtree().size(tree.quadtree().cells()[c].key);
      lo = std::min(lo, g);
      hi = std::max(hi, g);
    }
    worst = std::max(worst, hi / lo);
  }
  return worst;
}

// With a classifier rule on, the program finds every ring band; with it
// off, some ring has none ("no non-obtuse triangulation of the boundary
// band"), else the test has lost its case.
void expect_bands_only_with_the_rule(const detail::EngineStages& stages, const Classification& cls,
                                     bool rule) {
  if (rule) {
    EXPECT_NO_THROW(stages.ring_bands(cls, RingBandOptions{}));
    return;
  }
  try {
    stages.ring_bands(cls, RingBandOptions{});
    ADD_FAILURE() << "the domain has its bands without the rule: the test lost its case";
  } catch (const MeshingError& e) {
    EXPECT_NE(std::string(e.what()).find("no non-obtuse triangulation of the boundary band"),
              std::string::npos)
        << e.what();
  }
}

// Classifies vd with the engine's options and a rule off, then on
// (set_rule(options, on)); checks that the bands need the rule and returns
// measure(classification) without and with it.
template <class SetRule, class Measure>
std::array<std::size_t, 2> classify_without_and_with(const detail::ValidDomain& vd, SetRule set_rule,
                                                     Measure measure) {
  std::array<std::size_t, 2> out{};
  for (const bool rule : {false, true}) {
    detail::EngineStages stages(vd, quadtree::RefineOptions{});
    stages.tree.refine();
    ClassifyOptions options = stages.classify_options();
    set_rule(options, rule);
    const Classification cls = classify(stages.tree, options);
    out[rule] = measure(cls);
    expect_bands_only_with_the_rule(stages, cls, rule);
  }
  return out;
}

// The smallest interior angle of the domain's input vertices (degrees).
double smallest_input_angle(const detail::ValidDomain& vd) {
  const detail::Boundary input(vd);
  double smallest = 180;
  for (std::uint32_t v = 0; v < input.vertices.size(); ++v)
    smallest = std::min(smallest, input.interior_angle_deg(v));
  return smallest;
}

TEST(Classify, CutBaseLeavesStayWithinTwiceTheSmallest) {
  for (const Domain& d : fuzzed_domains()) {
    // Without the rule the crawl's small cells meet coarse ones on A B.
    const double without = worst_cut_base_ratio(d, CutRule::none),
                 with = worst_cut_base_ratio(d, CutRule::ratio_two);
    std::printf("leaf size ratio along the cuts: %g without the rule, %g with it\n", without, with);
    EXPECT_GE(without, 8.0);
    EXPECT_LE(with, 2.0);
  }
}

// The cuts of wide wedges get leaves of one size (the engine's options,
// EngineStages::classify_options, list those of 63 degrees or more): the
// census's off-grid box (GeneralCensus.
// ObtuseAndReflexVerticesOffTheGrid, theta 159, phi 44, offset (0.45,
// 0.9)), whose corner of 67 degrees beside a nearly vertical edge had
// leaves of two sizes along its cut and 21.93 degrees in the wedge (25.78
// with one size).
TEST(Classify, WideCutsGetLeavesOfOneSize) {
  std::vector<Point> ring = testsupport::vertex_case(159, 44);
  for (Point& p : ring) p = {p.x + 0.45, p.y + 0.9};
  const Domain d = Domain::from_rings({ring});
  const double narrow_rule = worst_cut_base_ratio(d, CutRule::ratio_two),
               wide_rule = worst_cut_base_ratio(d, CutRule::engine);
  std::printf("leaf size ratio along the cuts: %g as a narrow cut, %g as a wide one\n", narrow_rule,
              wide_rule);
  EXPECT_EQ(narrow_rule, 2.0);
  EXPECT_EQ(wide_rule, 1.0);
  const Result mesh_result = nicemesh::mesh(d);
  testsupport::MeshBounds bounds;
  bounds.max_angle = 90.0 + 2e-7;  // G2 within its tolerance (the checker decides)
  EXPECT_EQ(testsupport::mesh_problems(d, mesh_result, bounds), "");
  EXPECT_GE(mesh_result.report.min_steiner_angle_deg, 25.5);
}

// The first three; the two at offset 1e6 (tens of thousands of triangles
// whose exact check takes seconds with the sanitizers) are meshed and
// checked by the fuzz corpus's replay (tools/run-tests.sh).
TEST(Classify, CutsBesideACrawlMesh) {
  for (std::size_t k = 0; k < 3; ++k) {
    const Domain& d = fuzzed_domains()[k];
    const Result r = nicemesh::mesh(d);
    // G3: the smallest input angle stays whole (less rounding), every
    // Steiner angle >= 20.
    testsupport::MeshBounds bounds;
    bounds.min_angle = std::min(20.0, smallest_input_angle(detail::validate(d))) - 1e-7;
    // G2 within its rounding tolerance of 1e-7 degrees (the exact checker
    // decides); the report's floating-point angles may show a few ulps more.
    bounds.max_angle = 90.0 + 2e-7;
    EXPECT_EQ(testsupport::mesh_problems(d, r, bounds), "");
    EXPECT_GE(r.report.min_steiner_angle_deg, 20.0);
  }
}

// Comb 9442 (offset by 1e6) of a fresh generated set: a column of interior
// leaves one leaf wide ends 0.33 before the tip of a finger 0.1 wide
// (Classifier::deep_column_tips). Without the rule the band in the
// finger's tip has no triangulation; with it the leaf beyond the tip is
// split, the finer interior runs up the finger, and the whole mesh is
// nice.
TEST(ClassifyDeepColumnTips, Comb9442NeedsThem) {
  const Domain d =
      testgen::general::generate_general(testgen::general::Family::comb, 9442, testgen::Transform::offset_1e6)
          .domain();
  const detail::ValidDomain vd = detail::validate(d);
  const auto leaves = classify_without_and_with(
      vd, [](ClassifyOptions& o, bool on) { o.deep_column_tips = on; },
      [](const Classification& cls) { return cls.leaves.size(); });
  EXPECT_GT(leaves[1], leaves[0]);
  const Result r = mesh(d);
  EXPECT_EQ(testsupport::mesh_problems(d, r, {detail::kMinAngleGuarantee - 1e-7, 90.0 + 2e-7, false}), "");
  EXPECT_GE(r.report.min_steiner_angle_deg, detail::kMinAngleGuarantee);
}

// Stars with holes 17013 and 17635 (offset by 1e6) of the sixth fresh
// generated set: the clearance disc of a reflex vertex (326 and 319
// degrees) leaves a band leaf with interior on three sides beside a leaf
// hanging into the band (Classifier::demote_pocket_flanks). Without the
// rule the ring's band has no triangulation past the pocket; with it the
// hanging leaf is band, and the whole mesh is nice.
TEST(ClassifyPocketFlanks, Stars17013And17635NeedThem) {
  for (const std::uint64_t seed : {17013, 17635}) {
    SCOPED_TRACE(seed);
    const Domain d = testgen::general::generate_general(testgen::general::Family::star_holes, seed).domain();
    const detail::ValidDomain vd = detail::validate(d);
    const auto interior = classify_without_and_with(
        vd, [](ClassifyOptions& o, bool on) { o.demote_pocket_flanks = on; },
        [](const Classification& cls) {
          std::size_t count = 0;
          for (const std::uint32_t c : cls.leaves) count += cls.interior[c];
          return count;
        });
    EXPECT_LT(interior[1], interior[0]);
    // G3: every Steiner angle >= c, an input angle (17013 has one of 19.87
    // degrees) whole less rounding; G2 within its tolerance.
    const Result r = mesh(d);
    EXPECT_EQ(
        testsupport::mesh_problems(
            d, r,
            {std::min(detail::kMinAngleGuarantee, smallest_input_angle(vd)) - 1e-7, 90.0 + 2e-7, false}),
        "");
    EXPECT_GE(r.report.min_steiner_angle_deg, detail::kMinAngleGuarantee);
  }
}
}  // namespace
}  // namespace nicemesh::regions
