// The acute cut (acute_cut.hpp): which vertices are cut, how large the cut
// is, and that the reduced domain is a valid domain whose area is the input's
// minus the cut triangles.
#include "regions/acute_cut.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"
#include "geometry/predicates.hpp"
#include "support/mesh_verdict.hpp"

namespace nicemesh::regions {
namespace {

double ring_area(const detail::ValidDomain& d, const detail::Ring& r) {
  double a = 0;
  for (std::size_t k = 0; k < r.vertices.size(); ++k) {
    const Point& p = d.points[r.vertices[k]];
    const Point& q = d.points[r.vertices[(k + 1) % r.vertices.size()]];
    a += p.x * q.y - q.x * p.y;
  }
  return 0.5 * a;  // positive for the outer ring, negative for holes (domain on the left)
}

double domain_area(const detail::ValidDomain& d) {
  double a = 0;
  for (const auto& r : d.rings) a += ring_area(d, r);
  return a;
}

double triangle_area(const Point& a, const Point& b, const Point& c) {
  return 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}

// Back to a Domain, for the validator.
Domain as_domain(const detail::ValidDomain& d) {
  std::vector<std::vector<Point>> rings;
  for (const auto& r : d.rings) {
    std::vector<Point> ring;
    for (std::uint32_t v : r.vertices) ring.push_back(d.points[v]);
    rings.push_back(ring);
  }
  return Domain::from_rings(rings);
}

// A spike of 2 atan(1/30) = 3.8 degrees on a square, with a square hole:
// the square's corners are right angles, the spike's base corners reflex,
// so only the spike's tip is acute.
Domain spike_domain() {
  return Domain::from_rings(
      {{{0, 0}, {10, 0}, {10, 4}, {40, 5}, {10, 6}, {10, 10}, {0, 10}}, {{2, 2}, {2, 4}, {4, 4}, {4, 2}}});
}

TEST(AcuteCut, CutsOnlyTheVerticesBelowTheThreshold) {
  const detail::ValidDomain vd = detail::validate(spike_domain());
  const detail::Boundary b(vd);
  const auto cuts = plan_acute_cuts(b, 40.0);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_EQ(vd.points[cuts[0].vertex], (Point{40, 5}));
  EXPECT_NEAR(cuts[0].theta_deg, 2 * std::atan(1.0 / 30) * 180 / std::numbers::pi, 1e-9);
  // Right angles are not below 90.
  EXPECT_EQ(plan_acute_cuts(b, 90.0).size(), 1u);
  EXPECT_TRUE(plan_acute_cuts(b, 1.0).empty());
}

TEST(AcuteCut, LegsAreIsoscelesOnTheEdgesAndWithinTheirShares) {
  const detail::ValidDomain vd = detail::validate(spike_domain());
  const detail::Boundary b(vd);
  const AcuteCut cut = plan_acute_cuts(b, 40.0).at(0);
  const Point prev = b.vertices[b.edges[b.prev_edge[cut.vertex]].a];
  const Point next = b.vertices[b.edges[b.next_edge[cut.vertex]].b];
  // A on the incoming edge, B on the outgoing one, exactly (integer input).
  EXPECT_TRUE(geometry::on_segment(cut.a, prev, cut.v));
  EXPECT_TRUE(geometry::on_segment(cut.b, cut.v, next));
  const double la = std::hypot(cut.a.x - cut.v.x, cut.a.y - cut.v.y);
  const double lb = std::hypot(cut.b.x - cut.v.x, cut.b.y - cut.v.y);
  EXPECT_NEAR(la / lb, 1.0, 2e-3);
  // The legs take at most 0.3 of each edge (both edges are about 30 long;
  // the nearest other edge, the square's side x = 10, is 30 away).
  const double edge = std::hypot(prev.x - cut.v.x, prev.y - cut.v.y);
  EXPECT_LE(la, 0.3 * edge * (1 + 1e-3));
  EXPECT_GE(la, 0.3 * edge * (1 - 1e-3));
}

// The engine fuzzer's hexagon (fuzz/, session 24) with a 1.07-degree tip
// at (0, 255) on integer coordinates: with leg points moved by up to 0.1 %
// to exact points on the edges, |vA| and |vB| were 64.522 and 64.497 and
// v A B was obtuse at B (90.6 degrees), so no wedge could mesh it and the
// domain was refused. A thin wedge's legs now agree to an eighth of the
// margin 1 / cos(theta) - 1 each (acute_cut.cpp, kLegShift).
TEST(AcuteCut, ThinWedgeAtIntegerCoordinatesKeepsTheCutNonObtuse) {
  const Domain d = Domain::from_rings({{{0, 255}, {4, 40}, {65, 40}, {189, 8}, {40, 3}, {0, 0}}});
  const detail::ValidDomain vd = detail::validate(d);
  const detail::Boundary b(vd);
  const auto cuts = plan_acute_cuts(b, 63.0);
  const auto tip = std::find_if(cuts.begin(), cuts.end(), [](const AcuteCut& c) {
    return c.v == Point{0, 255};
  });
  ASSERT_NE(tip, cuts.end());
  EXPECT_NEAR(tip->theta_deg, 1.0658, 1e-4);
  // Non-obtuse at A and B, exactly (the apex angle is theta).
  EXPECT_GT(geometry::dot_sign(tip->a, tip->v, tip->b), 0);
  EXPECT_GT(geometry::dot_sign(tip->b, tip->a, tip->v), 0);
  const double la = std::hypot(tip->a.x - tip->v.x, tip->a.y - tip->v.y);
  const double lb = std::hypot(tip->b.x - tip->v.x, tip->b.y - tip->v.y);
  const double margin = 1 / std::cos(tip->theta_deg * std::numbers::pi / 180) - 1;
  EXPECT_LT(std::fabs(la / lb - 1), margin / 3);
  // And the domain meshes with the guarantees (it was refused).
  const Result r = nicemesh::mesh(d);
  testsupport::MeshBounds bounds;
  bounds.min_angle = tip->theta_deg - 1e-7;  // the input angle, kept whole
  EXPECT_EQ(testsupport::mesh_problems(d, r, bounds), "");
  EXPECT_GE(r.report.min_steiner_angle_deg, 20.0);
}

TEST(AcuteCut, WideWedgesTakeShorterLegs) {
  // The general census's 2:1 trapezoid of theta 28.5 (offset 0.37): its
  // corner at (8, h1) is 61.5 degrees, a wide wedge, so its legs are 0.2 of
  // the shorter incident edge (the vertical side, h1 long; the nearest
  // other edge, the bottom side, is h1 away) instead of 0.3.
  const double h0 = 3.37, h1 = h0 + 8 * std::tan(28.5 * std::numbers::pi / 180);
  const detail::ValidDomain vd = detail::validate(Domain::from_rings({{{0, 0}, {8, 0}, {8, h1}, {0, h0}}}));
  const detail::Boundary b(vd);
  const auto cuts = plan_acute_cuts(b, 63.0);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_NEAR(cuts[0].theta_deg, 61.5, 1e-9);
  const double la = std::hypot(cuts[0].a.x - cuts[0].v.x, cuts[0].a.y - cuts[0].v.y);
  EXPECT_NEAR(la, 0.2 * h1, 1e-3 * 0.2 * h1);
  // From 63 degrees on (cut below 68 since session 26) the share is 0.15:
  // an isosceles triangle with a 65-degree apex at the origin and legs of
  // 10 (its other corners, 57.5 degrees, are cut with 0.3 of the base).
  {
    const double apex = 65 * std::numbers::pi / 180;
    const detail::ValidDomain tri =
        detail::validate(Domain::from_rings({{{0, 0}, {10, 0}, {10 * std::cos(apex), 10 * std::sin(apex)}}}));
    const detail::Boundary tb(tri);
    const auto tri_cuts = plan_acute_cuts(tb, kCutAcuteBelowDeg);
    ASSERT_EQ(tri_cuts.size(), 3u);
    const auto at_origin = std::find_if(tri_cuts.begin(), tri_cuts.end(), [](const AcuteCut& c) {
      return c.v == Point{0, 0};
    });
    ASSERT_NE(at_origin, tri_cuts.end());
    EXPECT_NEAR(std::hypot(at_origin->a.x, at_origin->a.y), 1.5, 1.5e-3);
    EXPECT_NEAR(std::hypot(at_origin->b.x, at_origin->b.y), 1.5, 1.5e-3);
  }
  // A narrow tip keeps the share of 0.3: the 3.8-degree spike of
  // CutsOnlyTheVerticesBelowTheThreshold, whose edges are about 30 long.
  const detail::ValidDomain spike = detail::validate(spike_domain());
  const detail::Boundary spike_boundary(spike);
  const AcuteCut narrow = plan_acute_cuts(spike_boundary, 63.0).at(0);
  EXPECT_GT(std::hypot(narrow.a.x - narrow.v.x, narrow.a.y - narrow.v.y), 0.29 * 30);
}

TEST(AcuteCut, ClearanceLimitsTheCutNearOtherEdges) {
  // A 20-degree tip at the origin with a hole 1 unit in front of it: the
  // legs stay within 0.45 of the clearance, far below 0.3 of the edges.
  const double t = std::tan(10.0 * std::numbers::pi / 180);
  const Domain d = Domain::from_rings(
      {{{0, 0}, {100, -100 * t}, {100, 100 * t}}, {{1, -0.05}, {1, 0.05}, {1.1, 0.05}, {1.1, -0.05}}});
  const detail::ValidDomain vd = detail::validate(d);
  const detail::Boundary b(vd);
  const auto cuts = plan_acute_cuts(b, 40.0);
  ASSERT_EQ(cuts.size(), 1u);
  const double la = std::hypot(cuts[0].a.x, cuts[0].a.y);
  EXPECT_LE(la, 0.45 * 1.0 * (1 + 1e-3));
  EXPECT_GE(la, 0.45 * 1.0 * (1 - 1e-3));
}

TEST(AcuteCut, ReducedDomainIsValidAndLosesExactlyTheCutTriangles) {
  // Every corner of this triangle is acute (61, 46 and 73 degrees): three
  // cuts, two on each edge; the hole's corners are reflex on the domain's
  // side (315, 270, 315).
  const Domain d = Domain::from_rings({{{0, 0}, {10, 1}, {3, 7}}, {{3, 2}, {4, 3}, {5, 2}}});
  const detail::ValidDomain vd = detail::validate(d);
  const detail::Boundary b(vd);
  const auto cuts = plan_acute_cuts(b, 90.0);
  ASSERT_EQ(cuts.size(), 3u);
  const ReducedDomain reduced = cut_acute_vertices(vd, cuts);
  ASSERT_EQ(reduced.cut_segment.size(), cuts.size());
  EXPECT_EQ(reduced.domain.points.size(), vd.points.size() + cuts.size());
  EXPECT_EQ(reduced.domain.segments.size(), vd.segments.size() + cuts.size());
  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const Segment& ab = reduced.domain.segments[reduced.cut_segment[k]];
    EXPECT_EQ(reduced.domain.points[ab.a], cuts[k].a);
    EXPECT_EQ(reduced.domain.points[ab.b], cuts[k].b);
    EXPECT_EQ(reduced.domain.segments[reduced.in_segment[k]].b, ab.a);
    EXPECT_EQ(reduced.domain.segments[reduced.out_segment[k]].a, ab.b);
  }
  // The validator accepts the reduced rings (simple, holes inside, no
  // crossings): the cut triangles held no other boundary point.
  EXPECT_NO_THROW(detail::validate(as_domain(reduced.domain)));
  double cut_area = 0;
  for (const AcuteCut& c : cuts) cut_area += triangle_area(c.v, c.a, c.b);
  EXPECT_NEAR(domain_area(reduced.domain), domain_area(vd) - cut_area, 1e-9 * domain_area(vd));
}

// Through the whole pipeline: spikes of 0.5 to 30 degrees on a square with a
// hole mesh, pass the exact checker, and the tip is a corner of exactly one
// triangle, whose angle there is the input angle (issue 3, item 3: a sharp
// angle stays in one triangle and does not spread).
TEST(AcuteCut, SpikeTipStaysInOneTriangle) {
  for (double theta : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0}) {
    const double w = 30 * std::tan(theta / 2 * std::numbers::pi / 180);
    const Point tip{40, 5};
    const Domain d = Domain::from_rings({{{0, 0}, {10, 0}, {10, 5 - w}, tip, {10, 5 + w}, {10, 10}, {0, 10}},
                                         {{2, 2}, {2, 4}, {4, 4}, {4, 2}}});
    const Result r = mesh(d);
    EXPECT_EQ(testsupport::mesh_problems(d, r, {std::min(20.0, theta) - 1e-9, 90.0 + 2e-7, false}), "")
        << "theta " << theta;
    int at_tip = 0;
    for (const auto& t : r.mesh.triangles)
      for (int q = 0; q < 3; ++q) {
        if (!(r.mesh.vertices[t[q]] == tip)) continue;
        ++at_tip;
        const double angle =
            geometry::angle_deg(tip, r.mesh.vertices[t[(q + 1) % 3]], r.mesh.vertices[t[(q + 2) % 3]]);
        EXPECT_NEAR(angle, theta, 1e-6) << "theta " << theta;
      }
    EXPECT_EQ(at_tip, 1) << "theta " << theta;
  }
}

}  // namespace
}  // namespace nicemesh::regions
