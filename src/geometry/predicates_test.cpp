// The exact predicates against GMP on inputs built to be (nearly)
// degenerate, where the floating-point filter cannot decide and the exact
// stages (axis shortcuts, error-free fast path, expansions, GMP) must.
#include "geometry/predicates.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace nicemesh::geometry {
namespace {

int gmp_orient(const Point& a, const Point& b, const Point& c) {
  const mpq_class d = (mpq_class(b.x) - a.x) * (mpq_class(c.y) - a.y) - (mpq_class(b.y) - a.y) * (mpq_class(c.x) - a.x);
  return sgn(d);
}

int gmp_dot4(const Point& a, const Point& b, const Point& c, const Point& d) {
  const mpq_class v = (mpq_class(a.x) - b.x) * (mpq_class(c.x) - d.x) + (mpq_class(a.y) - b.y) * (mpq_class(c.y) - d.y);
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

}  // namespace
}  // namespace nicemesh::geometry
