// validate(): every clean-up and every rejection rule on tiny hand-made domains.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "domain/valid_domain.hpp"
#include "geometry/predicates.hpp"

namespace nicemesh::detail {
namespace {

using Rings = std::vector<std::vector<Point>>;

const std::vector<Point> kSquare{{0, 0}, {10, 0}, {10, 10}, {0, 10}};  // counter-clockwise

// Message of the InputError that validate throws ("" if none).
std::string input_error(const Domain& d) {
  try {
    validate(d);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

std::string unsupported_error(const Domain& d) {
  try {
    validate(d);
  } catch (const UnsupportedError& e) {
    return e.what();
  }
  return "(no UnsupportedError)";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// Twice the signed area of a ring of the validated domain.
double signed_area2(const ValidDomain& v, const Ring& r) {
  double sum = 0;
  for (std::size_t k = 0; k < r.vertices.size(); ++k) {
    const Point& a = v.points[r.vertices[k]];
    const Point& b = v.points[r.vertices[(k + 1) % r.vertices.size()]];
    sum += a.x * b.y - a.y * b.x;
  }
  return sum;
}

// Every ring edge is its segment, in ring direction.
void expect_consistent(const ValidDomain& v) {
  std::size_t edges = 0;
  for (const Ring& r : v.rings) {
    ASSERT_EQ(r.vertices.size(), r.segments.size());
    for (std::size_t k = 0; k < r.vertices.size(); ++k) {
      const Segment& s = v.segments[r.segments[k]];
      EXPECT_EQ(s.a, r.vertices[k]);
      EXPECT_EQ(s.b, r.vertices[(k + 1) % r.vertices.size()]);
    }
    edges += r.segments.size();
    EXPECT_GT(signed_area2(v, r) * (r.hole ? -1 : 1), 0) << "domain not on the left";
  }
  EXPECT_EQ(edges, v.segments.size());
  ASSERT_EQ(v.points.size(), v.original_index.size());
}

Domain pslg(std::vector<Point> points, std::vector<std::pair<std::uint32_t, std::uint32_t>> segments,
            std::vector<Point> holes = {}) {
  Domain d;
  d.points = std::move(points);
  for (const auto& [a, b] : segments) d.segments.push_back({a, b, 0});
  d.holes = std::move(holes);
  return d;
}

// Axis-parallel square loop of side 2h around (cx, cy), appended to d.
void add_square(Domain& d, double cx, double cy, double h, int marker = 0) {
  const auto first = static_cast<std::uint32_t>(d.points.size());
  d.points.insert(d.points.end(), {{cx - h, cy - h}, {cx + h, cy - h}, {cx + h, cy + h}, {cx - h, cy + h}});
  for (std::uint32_t k = 0; k < 4; ++k) d.segments.push_back({first + k, first + (k + 1) % 4, marker});
}

// --- clean-ups ---------------------------------------------------------------

TEST(Validate, SquareWithHoleIsNormalised) {
  // Outer clockwise and hole counter-clockwise: both get reversed.
  const Rings rings{{{0, 0}, {0, 10}, {10, 10}, {10, 0}}, {{4, 4}, {6, 4}, {6, 6}, {4, 6}}};
  const ValidDomain v = validate(Domain::from_rings(rings));
  ASSERT_EQ(v.rings.size(), 2u);
  EXPECT_FALSE(v.rings[0].hole);
  EXPECT_EQ(v.rings[0].parent, -1);
  EXPECT_TRUE(v.rings[1].hole);
  EXPECT_EQ(v.rings[1].parent, 0);
  EXPECT_EQ(v.points.size(), 8u);
  EXPECT_EQ(v.segments.size(), 8u);
  expect_consistent(v);
  for (std::uint32_t s : v.rings[0].segments) EXPECT_EQ(v.segments[s].marker, 1);
  for (std::uint32_t s : v.rings[1].segments) EXPECT_EQ(v.segments[s].marker, 2);
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_TRUE(contains(v.warnings[0], "reoriented 2 rings (0, 1)")) << v.warnings[0];
}

TEST(Validate, CorrectlyOrientedInputHasNoWarnings) {
  const Rings rings{kSquare, {{4, 4}, {4, 6}, {6, 6}, {6, 4}}};
  const ValidDomain v = validate(Domain::from_rings(rings));
  EXPECT_TRUE(v.warnings.empty());
  expect_consistent(v);
}

TEST(Validate, RepeatedClosingVertexDropped) {
  const ValidDomain v = validate(Domain::from_rings({{{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 0}}}));
  EXPECT_EQ(v.points.size(), 4u);
  EXPECT_EQ(v.rings[0].vertices.size(), 4u);
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_TRUE(contains(v.warnings[0], "closing vertex")) << v.warnings[0];
  expect_consistent(v);
}

TEST(Validate, DuplicateConsecutiveVerticesDropped) {
  const ValidDomain v =
      validate(Domain::from_rings({{{0, 0}, {10, 0}, {10, 0}, {10, 0}, {10, 10}, {0, 10}}}));
  EXPECT_EQ(v.points.size(), 4u);
  // original_index points back to the first copy (input vertex 1).
  EXPECT_EQ(v.original_index[1], 1u);
  EXPECT_EQ(v.original_index[2], 4u);
  ASSERT_EQ(v.warnings.size(), 1u);
  EXPECT_TRUE(contains(v.warnings[0], "dropped 2 zero-length segments")) << v.warnings[0];
  EXPECT_TRUE(contains(v.warnings[0], "(10, 0)")) << v.warnings[0];
}

TEST(Validate, PslgCoincidentPointsAndDuplicateSegmentsMerged) {
  // Square 0-1-2-3 with a second copy (4) of point 2 and a doubled segment.
  Domain d = pslg({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {10, 10}}, {{0, 1}, {1, 4}, {2, 3}, {3, 0}, {1, 0}});
  const ValidDomain v = validate(d);
  EXPECT_EQ(v.points.size(), 4u);
  EXPECT_EQ(v.segments.size(), 4u);
  ASSERT_EQ(v.rings.size(), 1u);
  expect_consistent(v);
  ASSERT_EQ(v.warnings.size(), 2u);
  EXPECT_TRUE(contains(v.warnings[0], "merged 1 exactly coincident points")) << v.warnings[0];
  EXPECT_TRUE(contains(v.warnings[1], "merged 1 duplicate segment")) << v.warnings[1];
  for (std::uint32_t k = 0; k < v.points.size(); ++k) EXPECT_EQ(v.points[k], d.points[v.original_index[k]]);
}

TEST(Validate, PslgZeroLengthSegmentDropped) {
  Domain d = pslg({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {0, 10}}, {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 0}});
  const ValidDomain v = validate(d);
  EXPECT_EQ(v.segments.size(), 4u);
  EXPECT_EQ(v.warnings.size(), 2u);
}

// --- rejected: numbers, sizes ----------------------------------------------------

TEST(Validate, NanAndInfinityRejectedWithIndex) {
  Domain d = Domain::from_rings({{{0, 0}, {1, 0}, {std::nan(""), 1}}});
  const std::string m = input_error(d);
  EXPECT_TRUE(contains(m, "vertex 2")) << m;
  EXPECT_TRUE(contains(m, "nan")) << m;
  d.points[2] = {1, std::numeric_limits<double>::infinity()};
  EXPECT_TRUE(contains(input_error(d), "non-finite coordinate (1, inf)")) << input_error(d);
  try {
    validate(d);
  } catch (const InputError& e) {
    ASSERT_EQ(e.indices().size(), 1u);
    EXPECT_EQ(e.indices()[0], 2u);
  }
}

TEST(Validate, RingWithTwoVerticesRejected) {
  const std::string m = input_error(Domain::from_rings({kSquare, {{4, 4}, {6, 6}, {4, 4}}}));
  EXPECT_TRUE(contains(m, "ring 1 has fewer than 3 distinct vertices (2: vertex 4 (4, 4), vertex 5 (6, 6))"))
      << m;
}

TEST(Validate, ZeroAreaRingRejected) {
  const std::string m = input_error(Domain::from_rings({{{0, 0}, {1, 1}, {3, 3}}}));
  EXPECT_TRUE(contains(m, "ring 0 has zero area")) << m;
}

TEST(Validate, NoSegmentsIsNoBoundary) {
  const std::string m = input_error(pslg({{0, 0}, {1, 0}, {0, 1}}, {}));
  EXPECT_TRUE(contains(m, "no boundary: a point set has no domain; give segments")) << m;
}

// --- rejected: one ring ----------------------------------------------------------

TEST(Validate, BowtieSelfIntersects) {
  const std::string m = input_error(Domain::from_rings({{{0, 0}, {10, 10}, {10, 0}, {0, 10}}}));
  EXPECT_TRUE(contains(m, "ring 0 self-intersects")) << m;
  EXPECT_TRUE(contains(m, "cross near (5, 5)")) << m;
  EXPECT_TRUE(contains(m, "segment 0 (vertex 0 (0, 0) - vertex 1 (10, 10))")) << m;
}

TEST(Validate, VertexOnOwnEdgeRejected) {
  // Vertex 4 (5, 0) touches edge 0-1 from inside: a pinched polygon.
  const std::string m =
      input_error(Domain::from_rings({{{0, 0}, {10, 0}, {10, 10}, {6, 10}, {5, 0}, {4, 10}, {0, 10}}}));
  EXPECT_TRUE(contains(m, "vertex 4 (5, 0) lies on segment 0")) << m;
}

TEST(Validate, RepeatedNonConsecutiveVertexRejected) {
  const std::string m =
      input_error(Domain::from_rings({{{0, 0}, {10, 0}, {5, 5}, {10, 10}, {0, 10}, {5, 5}}}));
  EXPECT_TRUE(contains(m, "ring 0 touches itself: vertex 2 (5, 5) is visited twice")) << m;
}

TEST(Validate, SpikeOverlapRejected) {
  // 0-10-5 back along the same line: a collinear spike.
  const std::string m = input_error(Domain::from_rings({{{0, 0}, {10, 0}, {5, 0}, {5, 5}}}));
  EXPECT_TRUE(contains(m, "overlapping collinear segments")) << m;
}

TEST(Validate, ExactlyOnEdgeIsDetectedButNearlyIsNot) {
  // In doubles 0.6 is exactly 2 * 0.3, so (0.3, 0.3) lies exactly on the
  // edge from (0, 0) to (0.6, 0.6); one ulp to the left it does not.
  const auto ring = [](Point p) {
    return Domain::from_rings({{{0, 0}, {0.6, 0.6}, {0, 1}, {-1, 1}, p, {-1, 0.5}}});
  };
  const std::string m = input_error(ring({0.3, 0.3}));
  EXPECT_TRUE(contains(m, "vertex 4 (0.3, 0.3) lies on segment 0")) << m;
  EXPECT_NO_THROW(validate(ring({std::nextafter(0.3, 0.0), 0.3})));
}

// --- rejected: two rings ---------------------------------------------------------

TEST(Validate, HoleTouchingOuterAtVertexRejected) {
  const std::string m = input_error(Domain::from_rings({kSquare, {{0, 0}, {4, 2}, {2, 4}}}));
  EXPECT_TRUE(contains(m, "rings 0 and 1 touch: they share vertex 0 (0, 0)")) << m;
}

TEST(Validate, HoleTJunctionWithOuterRejected) {
  const std::string m = input_error(Domain::from_rings({kSquare, {{5, 0}, {6, 2}, {4, 2}}}));
  EXPECT_TRUE(contains(m, "rings 0 and 1 touch: vertex 4 (5, 0) lies on segment 0")) << m;
}

TEST(Validate, HoleCrossingOuterRejected) {
  const std::string m = input_error(Domain::from_rings({kSquare, {{8, 4}, {12, 4}, {12, 6}, {8, 6}}}));
  EXPECT_TRUE(contains(m, "rings 0 and 1 cross")) << m;
}

TEST(Validate, HoleOverlappingOuterEdgeRejected) {
  const std::string m = input_error(Domain::from_rings({kSquare, {{2, 0}, {4, 0}, {3, 2}}}));
  EXPECT_TRUE(contains(m, "rings 0 and 1 overlap")) << m;
  EXPECT_TRUE(contains(m, "segment 4 (vertex 4 (2, 0) - vertex 5 (4, 0)) of ring 1")) << m;
  const std::string overlap = input_error(Domain::from_rings({kSquare, {{-1, 0}, {4, 0}, {3, -2}}}));
  EXPECT_TRUE(contains(overlap, "overlap")) << overlap;
}

TEST(Validate, HoleOutsideRejected) {
  const std::string m = input_error(Domain::from_rings({kSquare, {{20, 20}, {22, 20}, {22, 22}}}));
  EXPECT_TRUE(contains(m, "hole ring 1 is not inside the outer ring 0")) << m;
  EXPECT_TRUE(contains(m, "(20, 20)")) << m;
}

TEST(Validate, HoleInsideHoleRejected) {
  const std::string m =
      input_error(Domain::from_rings({kSquare, {{1, 1}, {9, 1}, {9, 9}, {1, 9}}, {{4, 4}, {6, 4}, {6, 6}}}));
  EXPECT_TRUE(contains(m, "hole ring 2 lies inside hole ring 1")) << m;
}

TEST(Validate, OverlappingHolesRejected) {
  const std::string m = input_error(
      Domain::from_rings({kSquare, {{1, 1}, {5, 1}, {5, 5}, {1, 5}}, {{3, 3}, {7, 3}, {7, 7}, {3, 7}}}));
  EXPECT_TRUE(contains(m, "rings 1 and 2 cross")) << m;
}

// --- PSLG --------------------------------------------------------------------------

TEST(Validate, PslgDanglingSegment) {
  Domain d;
  add_square(d, 0, 0, 5);
  d.points.push_back({2, 2});
  d.segments.push_back({0, 4, 0});
  const std::string m = input_error(d);
  EXPECT_TRUE(
      contains(m, "segment 4 (vertex 0 (-5, -5) - vertex 4 (2, 2)) has an open end at vertex 4 (2, 2)"))
      << m;
}

TEST(Validate, PslgInteriorSegmentUnsupported) {
  Domain d;
  add_square(d, 0, 0, 5);
  d.segments.push_back({0, 2, 0});  // diagonal: degree 3 at vertices 0 and 2
  const std::string m = unsupported_error(d);
  EXPECT_TRUE(contains(m, "vertex 0 (-5, -5) is shared by 3 segments")) << m;
  EXPECT_TRUE(contains(m, "interior segments are not supported yet")) << m;
}

TEST(Validate, PslgIsolatedPointUnsupported) {
  Domain d;
  add_square(d, 0, 0, 5);
  d.points.push_back({1, 2});
  const std::string m = unsupported_error(d);
  EXPECT_TRUE(contains(m, "interior points not supported yet")) << m;
  EXPECT_TRUE(contains(m, "vertex 4 (1, 2)")) << m;
}

TEST(Validate, PslgIsolatedPointOnSegmentRejected) {
  Domain d;
  add_square(d, 0, 0, 5);
  d.points.push_back({0, -5});
  const std::string m = input_error(d);
  EXPECT_TRUE(contains(m, "vertex 4 (0, -5) lies on segment 0")) << m;
}

TEST(Validate, PslgOverlappingCollinearSegments) {
  Domain d =
      pslg({{0, 0}, {10, 0}, {10, 10}, {0, 10}, {2, 0}, {5, 0}}, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}});
  const std::string m = input_error(d);
  EXPECT_TRUE(contains(m, "overlapping collinear segments")) << m;
  EXPECT_TRUE(contains(m, "segment 4")) << m;
}

TEST(Validate, PslgCrossingSegments) {
  Domain d;
  add_square(d, 0, 0, 5);
  add_square(d, 5, 5, 2);
  const std::string m = input_error(d);
  EXPECT_TRUE(contains(m, "cross near")) << m;
}

TEST(Validate, PslgEvenOddNesting) {
  // Three nested squares and one separate square: outer, hole, island, outer.
  Domain d;
  add_square(d, 0, 0, 10, 1);
  add_square(d, 0, 0, 6, 2);
  add_square(d, 0, 0, 2, 3);
  add_square(d, 30, 0, 2, 4);
  const ValidDomain v = validate(d);
  ASSERT_EQ(v.rings.size(), 4u);
  expect_consistent(v);
  EXPECT_FALSE(v.rings[0].hole);
  EXPECT_TRUE(v.rings[1].hole);
  EXPECT_EQ(v.rings[1].parent, 0);
  EXPECT_FALSE(v.rings[2].hole);
  EXPECT_EQ(v.rings[2].parent, -1);
  EXPECT_FALSE(v.rings[3].hole);
  for (std::size_t r = 0; r < 4; ++r) {
    EXPECT_EQ(v.segments[v.rings[r].segments[0]].marker, static_cast<int>(r) + 1);
  }
}

TEST(Validate, PslgHoleSeeds) {
  Domain d;
  add_square(d, 0, 0, 10);
  add_square(d, 0, 0, 2);
  d.holes = {{0, 0}};
  const ValidDomain v = validate(d);
  ASSERT_EQ(v.rings.size(), 2u);
  EXPECT_TRUE(v.rings[1].hole);
  expect_consistent(v);

  d.holes = {{0, 2}};  // on the inner square's top edge
  EXPECT_TRUE(contains(input_error(d), "hole seed 0 (0, 2) lies on segment 6")) << input_error(d);
  d.holes = {{50, 0}};
  EXPECT_TRUE(contains(input_error(d), "hole seed 0 (50, 0) lies in no hole")) << input_error(d);
  // A seed in the annulus: the outer loop then has holes on both sides.
  d.holes = {{5, 5}};
  EXPECT_TRUE(contains(input_error(d), "holes on both sides")) << input_error(d);
  // Seeds given, but the inner loop has none: it has domain on both sides.
  d.holes = {{50, 50}};
  add_square(d, 50, 50, 1);
  EXPECT_TRUE(contains(unsupported_error(d), "interior segments are not supported yet"))
      << unsupported_error(d);
}

// --- size ----------------------------------------------------------------------------

TEST(Validate, HundredThousandVerticesNearLinear) {
  // A 50,000-gon (a wobbly circle) with 2,500 square holes on a grid inside.
  const int n = 50000;
  std::vector<Point> outer;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    const double r = 1000 + ((k % 2) ? 0.5 : 0);
    outer.push_back({r * std::cos(t), r * std::sin(t)});
  }
  Rings rings{outer};
  for (int i = 0; i < 50; ++i) {
    for (int j = 0; j < 50; ++j) {
      const double x = -600 + 24 * i, y = -600 + 24 * j;
      rings.push_back({{x, y}, {x, y + 10}, {x + 10, y + 10}, {x + 10, y}});
    }
  }
  const Domain d = Domain::from_rings(rings);
  ASSERT_GE(d.points.size(), 60000u);
  const auto start = std::chrono::steady_clock::now();
  const ValidDomain v = validate(d);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("validate: %zu vertices, %zu rings in %.3f s\n", d.points.size(), v.rings.size(), seconds);
  EXPECT_EQ(v.rings.size(), rings.size());
  EXPECT_EQ(v.segments.size(), d.points.size());
  // Not a benchmark: only guards against quadratic blow-up (minutes).
  EXPECT_LT(seconds, 30.0);
}

}  // namespace
}  // namespace nicemesh::detail
