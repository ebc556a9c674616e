#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nicemesh/nicemesh.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "geometry/predicates.hpp"
#include "geometry/segment_point.hpp"

namespace nicemesh {
namespace {

bool mentions(const CheckReport& report, const std::string& text) {
  return std::any_of(report.problems.begin(), report.problems.end(),
                     [&](const std::string& p) { return p.find(text) != std::string::npos; });
}

std::string all_problems(const CheckReport& report) {
  std::string out;
  for (const std::string& p : report.problems) out += p + "\n";
  return out;
}

// The square [0,2]^2 (ring 0, marker 1) and its two right triangles.
Domain square_domain() { return Domain::from_rings({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}}); }

Mesh two_triangle_square() {
  Mesh mesh;
  mesh.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  mesh.boundary_edges = {{0, 1, 0, 1}, {1, 2, 1, 1}, {2, 3, 2, 1}, {3, 0, 3, 1}};
  mesh.num_input_vertices = 4;
  return mesh;
}

// A structured n x n grid of the square [0,2]^2, each cell cut by a diagonal;
// every boundary segment is split into n edges.
Mesh grid_square(std::uint32_t n) {
  Mesh mesh;
  auto id = [n](std::uint32_t i, std::uint32_t j) { return j * (n + 1) + i; };
  for (std::uint32_t j = 0; j <= n; ++j) {
    for (std::uint32_t i = 0; i <= n; ++i) mesh.vertices.push_back({2.0 * i / n, 2.0 * j / n});
  }
  for (std::uint32_t j = 0; j < n; ++j) {
    for (std::uint32_t i = 0; i < n; ++i) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return mesh;  // no boundary edge list: accepted as "not given"
}

// The annulus [0,4]^2 minus [1,3]^2, and a mesh of it with 8 triangles.
Domain annulus_domain() {
  return Domain::from_rings({{{0, 0}, {4, 0}, {4, 4}, {0, 4}}, {{1, 1}, {3, 1}, {3, 3}, {1, 3}}});
}

Mesh annulus_mesh() {
  Mesh mesh;
  mesh.vertices = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 1}, {3, 3}, {1, 3}};
  mesh.triangles = {{0, 1, 5}, {0, 5, 4}, {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
  mesh.num_input_vertices = 8;
  return mesh;
}

TEST(Checker, TwoRightTrianglesOfASquarePass) {
  const CheckReport report = check(square_domain(), two_triangle_square());
  EXPECT_TRUE(report.valid) << all_problems(report);
  EXPECT_TRUE(report.non_obtuse);
  EXPECT_TRUE(report.ok());
  EXPECT_TRUE(report.problems.empty()) << all_problems(report);
  EXPECT_EQ(report.vertices, 4u);
  EXPECT_EQ(report.triangles, 2u);
  EXPECT_EQ(report.obtuse_triangles, 0u);
  EXPECT_NEAR(report.min_angle_deg, 45.0, 1e-12);
  EXPECT_NEAR(report.max_angle_deg, 90.0, 1e-12);
}

TEST(Checker, RefinedGridWithSplitSegmentsPasses) {
  const CheckReport report = check(square_domain(), grid_square(64));
  EXPECT_TRUE(report.ok()) << all_problems(report);
  EXPECT_EQ(report.triangles, 2u * 64 * 64);
  EXPECT_EQ(report.boundary_vertices_off_segment, 0u);
  EXPECT_EQ(report.max_boundary_offset, 0.0);
}

TEST(Checker, AnnulusWithHolePasses) {
  const CheckReport report = check(annulus_domain(), annulus_mesh());
  EXPECT_TRUE(report.valid) << all_problems(report);
}

TEST(Checker, DetectsMissingInputVertex) {
  // The input has a collinear vertex in the middle of the bottom side.
  const Domain domain = Domain::from_rings({{{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}});
  Mesh mesh = two_triangle_square();
  mesh.boundary_edges.clear();
  const CheckReport report = check(domain, mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "(1, 0) is not a mesh vertex")) << all_problems(report);
}

TEST(Checker, DetectsFoldedTriangle) {
  // A fan around a centre that lies below the square: one triangle is
  // clockwise and the fan covers the square once in the winding sense.
  Mesh mesh;
  mesh.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, -1}};
  mesh.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  const CheckReport report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "triangle 0 (0, 1, 4)")) << all_problems(report);
  EXPECT_TRUE(mentions(report, "clockwise")) << all_problems(report);
}

TEST(Checker, DetectsDegenerateTriangle) {
  Mesh mesh = two_triangle_square();
  mesh.vertices.push_back({1, 1});  // on the diagonal 0-2
  mesh.triangles = {{0, 1, 2}, {0, 4, 3}, {4, 2, 3}, {0, 2, 4}};
  const CheckReport report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "degenerate")) << all_problems(report);
}

TEST(Checker, DetectsHangingVertex) {
  // Vertex 4 lies inside the diagonal of triangle (0, 2, 3): a T-junction.
  Mesh mesh;
  mesh.vertices = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 1}};
  mesh.triangles = {{0, 1, 4}, {4, 1, 2}, {0, 2, 3}};
  const CheckReport report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "one side only")) << all_problems(report);
}

TEST(Checker, DetectsCoveredHole) {
  Mesh mesh = annulus_mesh();
  mesh.triangles.push_back({4, 5, 6});
  mesh.triangles.push_back({4, 6, 7});
  const CheckReport report = check(annulus_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "is not covered")) << all_problems(report);
}

TEST(Checker, DetectsOverlappingTriangles) {
  // Both diagonals: every point of the square is covered twice.
  Mesh mesh = two_triangle_square();
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {1, 3, 0}};
  const CheckReport report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "same direction")) << all_problems(report);
}

TEST(Checker, DetectsObtuseTriangle) {
  const Domain domain = Domain::from_rings({{{0, 0}, {4, 0}, {1, 1}}});
  Mesh mesh;
  mesh.vertices = {{0, 0}, {4, 0}, {1, 1}};
  mesh.triangles = {{0, 1, 2}};
  const CheckReport report = check(domain, mesh);
  EXPECT_TRUE(report.valid) << all_problems(report);
  EXPECT_FALSE(report.non_obtuse);
  EXPECT_FALSE(report.ok());
  EXPECT_EQ(report.obtuse_triangles, 1u);
  EXPECT_GT(report.max_angle_deg, 90.0);
  EXPECT_TRUE(mentions(report, "obtuse")) << all_problems(report);
}

TEST(Checker, AngleOverNinetyWithinTheToleranceIsCountedNotFailed) {
  // A right angle at (0, 0), then the apex moved left by one ulp: the float
  // angle still prints as 90, the exact dot product is negative. G2 accepts
  // it (1e-7 degrees of rounding tolerance) and the report counts it.
  const double left = std::nextafter(0.0, -1.0);
  const Domain right = Domain::from_rings({{{0, 0}, {1, 0}, {0, 1}}});
  const Domain tipped = Domain::from_rings({{{0, 0}, {1, 0}, {left, 1}}});
  Mesh mesh;
  mesh.vertices = {{0, 0}, {1, 0}, {0, 1}};
  mesh.triangles = {{0, 1, 2}};
  const CheckReport exact = check(right, mesh);
  EXPECT_TRUE(exact.ok());
  EXPECT_EQ(exact.angles_over_90, 0u);
  EXPECT_EQ(exact.max_angle_excess_deg, 0.0);
  mesh.vertices[2].x = left;
  const CheckReport report = check(tipped, mesh);
  EXPECT_TRUE(report.ok()) << all_problems(report);
  EXPECT_EQ(report.obtuse_triangles, 0u);
  EXPECT_EQ(report.angles_over_90, 1u);
  EXPECT_GT(report.max_angle_excess_deg, 0.0);
  EXPECT_LT(report.max_angle_excess_deg, 1e-7);
}

TEST(Checker, AngleJustBeyondTheToleranceIsObtuse) {
  // 90 + 1.01e-7 degrees at (0, 0): beyond G2's tolerance, decided exactly.
  const double e = std::tan(1.01e-7 * 3.14159265358979323846 / 180.0);
  const Domain domain = Domain::from_rings({{{0, 0}, {1, 0}, {-e, 1}}});
  Mesh mesh;
  mesh.vertices = {{0, 0}, {1, 0}, {-e, 1}};
  mesh.triangles = {{0, 1, 2}};
  const CheckReport report = check(domain, mesh);
  EXPECT_TRUE(report.valid) << all_problems(report);
  EXPECT_FALSE(report.non_obtuse);
  EXPECT_EQ(report.obtuse_triangles, 1u);
  EXPECT_EQ(report.angles_over_90, 0u);
  EXPECT_TRUE(mentions(report, "obtuse")) << all_problems(report);
}

TEST(Checker, DetectsUncoveredSegment) {
  Mesh mesh = two_triangle_square();
  mesh.triangles = {{0, 1, 2}};
  mesh.boundary_edges.clear();
  const CheckReport report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "segment ")) << all_problems(report);
  EXPECT_TRUE(mentions(report, "is not covered")) << all_problems(report);
  EXPECT_TRUE(mentions(report, "vertex 3 (0, 2) is used by no triangle")) << all_problems(report);
}

TEST(Checker, BoundaryVertexOffTheSegmentBeyondTheToleranceIsDetected) {
  // (1, 0) moved into the square. By the smallest subnormal it is within the
  // boundary tolerance (4 ulp(2) = 2^-49) and accepted; by 1e-12 it is not.
  Mesh mesh = grid_square(2);
  mesh.vertices[1].y = std::nextafter(0.0, 1.0);
  CheckReport report = check(square_domain(), mesh);
  EXPECT_TRUE(report.valid) << all_problems(report);
  EXPECT_EQ(report.boundary_vertices_off_segment, 1u);

  mesh.vertices[1].y = 1e-12;
  report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "is not covered")) << all_problems(report);
  EXPECT_TRUE(mentions(report, "more than the tolerance")) << all_problems(report);
}

// --- The boundary tolerance for rounded vertices on slanted segments.

// The right triangle (0, 0), (1, 0), (0, 3) with the slanted side
// (1, 0) -> (0, 3), and a mesh of it that splits the slanted side at p: the
// fan (0, 0), (1, 0), p and (0, 0), p, (0, 3).
const Point kCornerA{0, 0}, kCornerB{1, 0}, kCornerC{0, 3};
Domain slanted_triangle_domain() { return Domain::from_rings({{kCornerA, kCornerB, kCornerC}}); }

Mesh slanted_triangle_mesh(const Point& p) {
  Mesh mesh;
  mesh.vertices = {kCornerA, kCornerB, kCornerC, p};
  mesh.triangles = {{0, 1, 3}, {0, 3, 2}};
  mesh.num_input_vertices = 3;
  return mesh;
}

// 4 ulp(3) = 2^-49: the tolerance of the slanted side.
const double kSlantedTolerance = std::ldexp(1.0, -49);

TEST(CheckerBoundaryTolerance, ExactVertexOnASlantedSegmentIsNotOffTheSegment) {
  const Point middle{0.5, 1.5};  // exactly (B + C) / 2
  ASSERT_EQ(geometry::orient2d(kCornerB, kCornerC, middle), 0);
  const CheckReport report = check(slanted_triangle_domain(), slanted_triangle_mesh(middle));
  EXPECT_TRUE(report.valid) << all_problems(report);
  EXPECT_EQ(report.boundary_vertices_off_segment, 0u);
  EXPECT_EQ(report.max_boundary_offset, 0.0);
}

TEST(CheckerBoundaryTolerance, VertexOneUlpInsideASlantedSegmentIsAccepted) {
  const Point inside{std::nextafter(0.5, 0.0), 1.5};
  ASSERT_GT(geometry::orient2d(kCornerB, kCornerC, inside), 0) << "must be off the segment, inside";
  const CheckReport report = check(slanted_triangle_domain(), slanted_triangle_mesh(inside));
  EXPECT_TRUE(report.valid) << all_problems(report);
  EXPECT_FALSE(mentions(report, "segment")) << all_problems(report);
  EXPECT_EQ(report.boundary_vertices_off_segment, 1u);
  // Moved by (0.5 - x) along x: (0.5 - x) * 3 / sqrt(10) from the line.
  const double expected = (0.5 - inside.x) * 3 / std::sqrt(10.0);
  EXPECT_NEAR(report.max_boundary_offset, expected, expected * 1e-12);
  EXPECT_LE(report.max_boundary_offset, kSlantedTolerance);
}

TEST(CheckerBoundaryTolerance, RoundedSteinerPointIsAccepted) {
  // The engine's own rounding (segment_point.hpp); look for a parameter
  // whose rounded point really is off the segment, on either side.
  std::size_t off_points = 0;
  for (int k = 1; k < 40; ++k) {
    const geometry::SegmentPoint rounded =
        geometry::point_on_segment(kCornerB, kCornerC, k / 41.0, 0);  // no exact shift allowed
    if (geometry::orient2d(kCornerB, kCornerC, rounded.p) == 0) continue;
    ++off_points;
    EXPECT_FALSE(rounded.exact);
    const CheckReport report = check(slanted_triangle_domain(), slanted_triangle_mesh(rounded.p));
    EXPECT_TRUE(report.valid) << "t = " << k << "/41\n" << all_problems(report);
    EXPECT_EQ(report.boundary_vertices_off_segment, 1u);
    EXPECT_GT(report.max_boundary_offset, 0.0);
    EXPECT_LE(report.max_boundary_offset, kSlantedTolerance);
  }
  EXPECT_GE(off_points, 5u) << "too few rounded points off the segment to test anything";
}

TEST(CheckerBoundaryTolerance, ManyRoundedPointsOnOneSegmentAreCountedOnce) {
  // A fan from (0, 0) over 999 rounded points on the slanted side.
  Mesh mesh;
  mesh.vertices = {kCornerA, kCornerB, kCornerC};
  mesh.num_input_vertices = 3;
  std::uint32_t previous = 1;
  std::size_t expected_off = 0;
  for (int k = 1; k < 1000; ++k) {
    const Point p = geometry::point_on_segment(kCornerB, kCornerC, k / 1000.0, 0).p;
    expected_off += geometry::orient2d(kCornerB, kCornerC, p) != 0 ? 1 : 0;
    mesh.vertices.push_back(p);
    const auto current = static_cast<std::uint32_t>(mesh.vertices.size() - 1);
    mesh.triangles.push_back({0, previous, current});
    previous = current;
  }
  mesh.triangles.push_back({0, previous, 2});
  ASSERT_GT(expected_off, 100u);
  const CheckReport report = check(slanted_triangle_domain(), mesh);
  EXPECT_TRUE(report.valid) << all_problems(report);
  EXPECT_EQ(report.boundary_vertices_off_segment, expected_off);
  EXPECT_LE(report.max_boundary_offset, kSlantedTolerance);
}

TEST(CheckerBoundaryTolerance, VertexFarOffASlantedSegmentIsRejectedNamingTheSegment) {
  const Point pushed{0.5 * (1 - 1e-9), 1.5};  // 1e-9 relative: far beyond 2^-49
  ASSERT_GT(geometry::orient2d(kCornerB, kCornerC, pushed), 0);
  const CheckReport report = check(slanted_triangle_domain(), slanted_triangle_mesh(pushed));
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "(1, 0) -> (0, 3) is not covered")) << all_problems(report);
  EXPECT_TRUE(mentions(report, "more than the tolerance")) << all_problems(report);
  EXPECT_EQ(report.boundary_vertices_off_segment, 0u);
}

TEST(CheckerBoundaryTolerance, VertexOneUlpOutsideASlantedSegmentIsAcceptedToo) {
  // The tolerance is symmetric: rounding to nearest lands on either side.
  const Point outside{std::nextafter(0.5, 1.0), 1.5};
  ASSERT_LT(geometry::orient2d(kCornerB, kCornerC, outside), 0) << "must be off the segment, outside";
  const CheckReport report = check(slanted_triangle_domain(), slanted_triangle_mesh(outside));
  EXPECT_TRUE(report.valid) << all_problems(report);
  EXPECT_EQ(report.boundary_vertices_off_segment, 1u);
  EXPECT_LE(report.max_boundary_offset, kSlantedTolerance);
}

TEST(CheckerBoundaryTolerance, InputVerticesMustStillMatchExactly) {
  // The corner (1, 0) written one ulp off: no tolerance for input vertices.
  Mesh mesh = slanted_triangle_mesh({0.5, 1.5});
  mesh.vertices[1].x = std::nextafter(1.0, 2.0);
  const CheckReport report = check(slanted_triangle_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "(1, 0) is not a mesh vertex")) << all_problems(report);
}

TEST(Checker, DetectsWrongBoundaryMarkerAndIndexOutOfRange) {
  Mesh mesh = two_triangle_square();
  mesh.boundary_edges[2].marker = 7;
  CheckReport report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_TRUE(mentions(report, "marker 7")) << all_problems(report);

  mesh = two_triangle_square();
  mesh.triangles[1][2] = 9;
  report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_FALSE(report.non_obtuse);
  EXPECT_TRUE(mentions(report, "out of range")) << all_problems(report);
}

TEST(Checker, ListsAtMostTwentyProblems) {
  Mesh mesh = grid_square(20);
  for (auto& t : mesh.triangles) std::swap(t[1], t[2]);  // all clockwise
  const CheckReport report = check(square_domain(), mesh);
  EXPECT_FALSE(report.valid);
  EXPECT_LE(report.problems.size(), 20u);
  EXPECT_NE(report.problems.back().find("more problems"), std::string::npos);
}

// --- Real data: the simple polygons of the CG:SHOP 2025 instances (no holes,
// many collinear vertices), triangulated by exact ear clipping. Such a
// triangulation is valid (G1) but usually obtuse; removing or flipping one
// triangle must make it invalid.

// Ear clipping with exact predicates. An ear tip is strictly convex and its
// closed triangle contains no other remaining vertex. Empty on failure.
std::vector<std::array<std::uint32_t, 3>> ear_clip(const std::vector<Point>& points) {
  std::vector<std::uint32_t> ring(points.size());
  for (std::uint32_t i = 0; i < ring.size(); ++i) ring[i] = i;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  while (ring.size() > 3) {
    bool clipped = false;
    for (std::size_t k = 0; k < ring.size() && !clipped; ++k) {
      const std::uint32_t p = ring[(k + ring.size() - 1) % ring.size()], i = ring[k],
                          n = ring[(k + 1) % ring.size()];
      if (geometry::orient2d(points[p], points[i], points[n]) <= 0) continue;
      bool empty = true;
      for (std::uint32_t q : ring) {
        if (q == p || q == i || q == n) continue;
        if (geometry::orient2d(points[p], points[i], points[q]) >= 0 &&
            geometry::orient2d(points[i], points[n], points[q]) >= 0 &&
            geometry::orient2d(points[n], points[p], points[q]) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      triangles.push_back({p, i, n});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(k));
      clipped = true;
    }
    if (!clipped) return {};
  }
  if (geometry::orient2d(points[ring[0]], points[ring[1]], points[ring[2]]) <= 0) return {};
  triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

TEST(Checker, EarClippedCgshopPolygonsAreValidAndBrokenOnesAreNot) {
  const std::filesystem::path dir = std::string(NICEMESH_SOURCE_DIR) + "/../shared/data/cgshop2025/instances";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  std::size_t meshes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("ortho_", 0) != 0 && name.rfind("simple-polygon_", 0) != 0) continue;
    std::ifstream in(entry.path());
    const nlohmann::json instance = nlohmann::json::parse(in);
    std::vector<Point> ring;
    for (std::size_t i : instance["region_boundary"].get<std::vector<std::size_t>>()) {
      ring.push_back({instance["points_x"][i].get<double>(), instance["points_y"][i].get<double>()});
    }
    Mesh mesh;
    mesh.vertices = ring;
    mesh.num_input_vertices = static_cast<std::uint32_t>(ring.size());
    mesh.triangles = ear_clip(ring);
    ASSERT_EQ(mesh.triangles.size(), ring.size() - 2) << name << ": ear clipping failed";
    const Domain domain = Domain::from_rings({ring});
    const CheckReport report = check(domain, mesh);
    EXPECT_TRUE(report.valid) << name << "\n" << all_problems(report);
    EXPECT_EQ(report.triangles, ring.size() - 2);
    EXPECT_EQ(report.boundary_vertices_off_segment, 0u) << name;

    Mesh missing = mesh;
    missing.triangles.erase(missing.triangles.begin() +
                            static_cast<std::ptrdiff_t>(missing.triangles.size() / 2));
    EXPECT_FALSE(check(domain, missing).valid) << name << ": a missing triangle went unnoticed";
    Mesh flipped = mesh;
    std::swap(flipped.triangles[0][0], flipped.triangles[0][1]);
    EXPECT_FALSE(check(domain, flipped).valid) << name << ": a flipped triangle went unnoticed";
    ++meshes;
  }
  EXPECT_GE(meshes, 10u);
}

}  // namespace
}  // namespace nicemesh
