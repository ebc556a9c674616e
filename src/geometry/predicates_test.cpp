// The exact predicates against GMP on inputs built to be (nearly)
// degenerate, where the floating-point filter cannot decide and the exact
// stages (axis shortcuts, error-free fast path, expansions, GMP) must.
#include "geometry/predicates.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "geometry/segment_point.hpp"
#include "geometry/triangle_quality.hpp"

namespace nicemesh::geometry {
namespace {

int gmp_orient(const Point& a, const Point& b, const Point& c) {
  const mpq_class d =
      (mpq_class(b.x) - a.x) * (mpq_class(c.y) - a.y) - (mpq_class(b.y) - a.y) * (mpq_class(c.x) - a.x);
  return sgn(d);
}

int gmp_dot4(const Point& a, const Point& b, const Point& c, const Point& d) {
  const mpq_class v =
      (mpq_class(a.x) - b.x) * (mpq_class(c.x) - d.x) + (mpq_class(a.y) - b.y) * (mpq_class(c.y) - d.y);
  return sgn(v);
}

TEST(Predicates, AgreeWithGmpOnNearlyDegenerateInput) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double scales[] = {1e-6, 1, 1e3, 1e6};
  int naive_wrong = 0;  // cases where plain double arithmetic gets the sign wrong
  for (int trial = 0; trial < 20000; ++trial) {
    const double s = scales[trial % 4], off = (trial % 8 < 4) ? 0 : 1e6;
    const Point a{off + s * u(rng), off + s * u(rng)};
    const Point b{off + s * u(rng), off + s * u(rng)};
    // c on the line ab (rounded), nudged by a few ulps; or axis-aligned.
    const double t = u(rng);
    Point c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    const int nudge = static_cast<int>(trial % 5) - 2;
    for (int k = 0; k < std::abs(nudge); ++k) c.x = std::nextafter(c.x, nudge > 0 ? INFINITY : -INFINITY);
    if (trial % 7 == 0) c.x = a.x;
    if (trial % 11 == 0) c.y = b.y;
    const int o = orient2d(a, b, c);
    ASSERT_EQ(o, gmp_orient(a, b, c)) << trial;
    const double naive = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    naive_wrong += ((naive > 0) - (naive < 0)) != o;
    // Right angles at a: d perpendicular to b - a (rounded), nudged.
    Point d{a.x - (b.y - a.y) * t, a.y + (b.x - a.x) * t};
    if (trial % 3 == 0) d.y = std::nextafter(d.y, INFINITY);
    ASSERT_EQ(dot_sign4(b, a, d, a), gmp_dot4(b, a, d, a)) << trial;
    ASSERT_EQ(dot_sign(a, b, d), gmp_dot4(b, a, d, a)) << trial;
  }
  EXPECT_GT(naive_wrong, 100);  // the hard cases were really exercised
}

// The right-angle tolerance: an angle 90 + x degrees at o = (0, 0) between
// (1, 0) and (-tan x, 1).
bool tipped_beyond(double excess_deg, double scale = 1, double offset = 0) {
  const double e = std::tan(excess_deg * 3.14159265358979323846 / 180.0);
  const Point o{offset, offset};
  return obtuse_beyond_tolerance(o, {offset + scale, offset}, {offset - e * scale, offset + scale});
}

TEST(Predicates, RightAngleToleranceSeparatesJustInsideFromJustBeyond) {
  EXPECT_EQ(kRightAngleToleranceDeg, 1e-7);
  // Exact right angles and acute angles are never beyond.
  EXPECT_FALSE(obtuse_beyond_tolerance({0, 0}, {1, 0}, {0, 1}));
  EXPECT_FALSE(obtuse_beyond_tolerance({0, 0}, {1, 0}, {1, 1}));
  // One ulp over 90 degrees, and 0.99 of the tolerance: within it.
  EXPECT_FALSE(obtuse_beyond_tolerance({0, 0}, {1, 0}, {std::nextafter(0.0, -1.0), 1}));
  EXPECT_FALSE(tipped_beyond(0.99e-7));
  // 1.01 of the tolerance and clearly obtuse angles: beyond it.
  EXPECT_TRUE(tipped_beyond(1.01e-7));
  EXPECT_TRUE(tipped_beyond(1e-3));
  EXPECT_TRUE(obtuse_beyond_tolerance({0, 0}, {1, 0}, {-1, 1}));
  // The same decisions far from the origin and at tiny and huge scales
  // (the exact stage decides where the filter cannot).
  for (double scale : {1e-6, 1e6, 1e-150, 1e150}) {
    EXPECT_FALSE(tipped_beyond(0.99e-7, scale)) << scale;
    EXPECT_TRUE(tipped_beyond(1.01e-7, scale)) << scale;
  }
  // At 1e6 the apex's x is rounded to an ulp of 1e6 (a few % of the tip).
  EXPECT_FALSE(tipped_beyond(0.9e-7, 1, 1e6));
  EXPECT_TRUE(tipped_beyond(1.1e-7, 1, 1e6));
}

TEST(Predicates, RightAngleToleranceAgreesWithGmpNearTheBound) {
  // sin^2 of the tolerance as the predicate uses it (rounded down).
  const mpq_class s2(3.0461741e-18);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), ex(0.9e-7, 1.1e-7);
  for (int trial = 0; trial < 2000; ++trial) {
    const Point o{u(rng) * 100, u(rng) * 100};
    const double phi = u(rng) * 3.14159265358979323846, r1 = 1 + u(rng) * 0.5, r2 = 1 + u(rng) * 0.5;
    const double psi = phi + (90 + ex(rng)) * 3.14159265358979323846 / 180.0;
    const Point a{o.x + r1 * std::cos(phi), o.y + r1 * std::sin(phi)};
    const Point b{o.x + r2 * std::cos(psi), o.y + r2 * std::sin(psi)};
    const mpq_class ux = mpq_class(a.x) - o.x, uy = mpq_class(a.y) - o.y;
    const mpq_class vx = mpq_class(b.x) - o.x, vy = mpq_class(b.y) - o.y;
    const mpq_class d = ux * vx + uy * vy;
    const bool beyond = sgn(d) < 0 && d * d > s2 * (ux * ux + uy * uy) * (vx * vx + vy * vy);
    ASSERT_EQ(obtuse_beyond_tolerance(o, a, b), beyond) << trial;
  }
}

TEST(Predicates, LargestUlpIsThePowerOfTwoOfTheLargestCoordinate) {
  EXPECT_EQ(largest_ulp({1, 0}, {0, 0.5}), std::ldexp(1.0, -52));
  EXPECT_EQ(largest_ulp({0.75, -1e6}, {2, 3}), std::ldexp(1.0, 20 - 53));  // 2^19 <= 1e6 < 2^20
  EXPECT_EQ(largest_ulp({1e6, 0}, {0, 0}), std::nextafter(1e6, 2e6) - 1e6);
  EXPECT_GT(largest_ulp({0, 0}, {0, 0}), 0);
}

TEST(Predicates, WithinDistanceOfSegmentIsExact) {
  // Segment (0, 0) -> (4, 3), length 5: p = (2, 1.5) + s (-0.6, 0.8) is at
  // distance |s| from its line.
  const Point a{0, 0}, b{4, 3};
  EXPECT_TRUE(within_distance_of_segment({2, 1.5}, a, b, 0));
  EXPECT_TRUE(within_distance_of_segment({2 - 0.6 * 0.5, 1.5 + 0.8 * 0.5}, a, b, 0.5));
  EXPECT_FALSE(within_distance_of_segment({2 - 0.6 * 0.5, 1.5 + 0.8 * 0.5}, a, b, 0.49));
  EXPECT_FALSE(within_distance_of_segment({2 + 0.6 * 0.5, 1.5 - 0.8 * 0.5}, a, b, 0.49));
  // Outside the slab, or at an end, it is not near the segment.
  EXPECT_FALSE(within_distance_of_segment({-0.1, 0}, a, b, 1));
  EXPECT_FALSE(within_distance_of_segment(a, a, b, 1));
  EXPECT_FALSE(within_distance_of_segment({4.1, 3}, a, b, 1));
  // One ulp off a slanted segment at 1e6: within 1 ulp, not within half.
  const Point c{1e6, 1e6}, d{1e6 + 1, 1e6 + 1};
  const double ulp = largest_ulp(c, d);
  const Point off{1e6 + 0.5, std::nextafter(1e6 + 0.5, 2e6)};  // distance ulp / sqrt(2)
  EXPECT_TRUE(within_distance_of_segment(off, c, d, ulp));
  EXPECT_FALSE(within_distance_of_segment(off, c, d, ulp / 2));
}

TEST(SegmentPoint, RoundToSideKeepsPointsOnTheLineAndMovesTheOthersOut) {
  // At an offset of 1e6 the point a + t (b - a) of a slanted segment is
  // rounded; moved to the right (-1) or left (+1) side, it stays within
  // delta of the line and inside the segment's slab.
  const Point a{1e6 + 0.1, 1e6 + 0.2}, b{1e6 + 0.7, 1e6 + 0.3};
  const double delta = 2 * largest_ulp(a, b);
  int moved = 0;
  for (int k = 1; k < 200; ++k) {
    const double t = k / 200.0;
    const Point p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
    for (int side : {-1, 1}) {
      const Point q = round_to_side(p, a, b, side, delta);
      const int o = orient2d(a, b, q);
      EXPECT_TRUE(o == 0 || o == side) << k << " " << side;
      EXPECT_TRUE(within_distance_of_segment(q, a, b, delta)) << k;
      if (!(q == p)) ++moved;
    }
  }
  EXPECT_GT(moved, 0);  // some rounded points were on the wrong side
  // A point exactly on the line stays.
  EXPECT_EQ(round_to_side({0.5, 0.5}, {0, 0}, {1, 1}, -1, 1e-15), (Point{0.5, 0.5}));
}

// The band program scores triangles by min_angle_sin2 instead of
// min_angle_deg: on triangles with no counted angle above 90 degrees the two
// must agree (as angles) and so order triangles alike.
TEST(TriangleQuality, MinAngleSin2IsTheSquaredSineOfTheSmallestAngle) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1, 1);
  int checked = 0;
  for (int t = 0; t < 20000; ++t) {
    const Point a{u(rng), u(rng)}, b{u(rng), u(rng)}, c{u(rng), u(rng)};
    for (int skip = -1; skip < 3; ++skip) {
      const double x = geometry::angle_deg(a, b, c), y = geometry::angle_deg(b, c, a), z = 180 - x - y;
      const double angles[3] = {x, y, z};
      bool counted_obtuse = false;
      for (int i = 0; i < 3; ++i) counted_obtuse = counted_obtuse || (i != skip && angles[i] > 90);
      if (counted_obtuse) continue;
      const double deg = geometry::min_angle_deg(a, b, c, skip);
      const double from_sin2 = std::asin(std::sqrt(geometry::min_angle_sin2(a, b, c, skip))) * 180 / M_PI;
      ASSERT_NEAR(from_sin2, deg, 1e-6) << "triangle " << t << " skip " << skip;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20000);
  // A repeated point scores 0, not NaN.
  EXPECT_EQ(geometry::min_angle_sin2({0, 0}, {0, 0}, {1, 0}), 0.0);
  EXPECT_EQ(geometry::min_angle_sin2({0, 0}, {1, 0}, {0, 1}), 0.5);     // 45 degrees
  EXPECT_EQ(geometry::min_angle_sin2({0, 0}, {1, 0}, {0, 1}, 1), 0.5);  // 45 at c
  EXPECT_NEAR(geometry::min_angle_sin2({0, 0}, {2, 0}, {1, 1e-3}, 2), 1e-6,
              1e-11);  // about 0.057 degrees at a and b
}

}  // namespace
}  // namespace nicemesh::geometry
