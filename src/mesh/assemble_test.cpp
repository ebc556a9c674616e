// Assembly with the interior cell templates (regions/interior_cell.hpp) and
// with the centre fans (Options::interior_fans): the same cells and bands,
// so the fans' mesh has the templates' vertices plus one centre for each
// cell with a side midpoint and for each block of four cells that the
// templates join, and two more triangles for each; both meshes pass the
// exact checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nicemesh/nicemesh.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "io/formats.hpp"
#include "support/mesh_verdict.hpp"

namespace nicemesh {
namespace {

bool less(const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }

void expect_fans_add_centres_only(const Domain& d, const std::string& name, const Options& base = {}) {
  SCOPED_TRACE(name);
  Options fans = base;
  fans.interior_fans = true;
  const Result fewest = mesh(d, base);
  const Result fanned = mesh(d, fans);
  testsupport::MeshBounds bounds;
  bounds.max_angle = 90.0 + 2e-7;  // G2 within its rounding tolerance (the exact checker decides)
  EXPECT_EQ(testsupport::mesh_problems(d, fewest, bounds), "");
  EXPECT_EQ(testsupport::mesh_problems(d, fanned, bounds), "");
  ASSERT_LT(fewest.mesh.triangles.size(), fanned.mesh.triangles.size());
  const std::size_t centres = fanned.mesh.vertices.size() - fewest.mesh.vertices.size();
  EXPECT_EQ(fanned.mesh.triangles.size() - fewest.mesh.triangles.size(), 2 * centres);
  std::vector<Point> a = fewest.mesh.vertices, b = fanned.mesh.vertices;
  std::sort(a.begin(), a.end(), less);
  std::sort(b.begin(), b.end(), less);
  EXPECT_TRUE(std::includes(b.begin(), b.end(), a.begin(), a.end(), less));
  // Every interior angle of the fans is 45 or 90 degrees, so their
  // smallest Steiner angle is not below the templates' atan(1/2).
  EXPECT_GE(fanned.report.min_steiner_angle_deg, fewest.report.min_steiner_angle_deg - 1e-9);
  EXPECT_GE(fewest.report.min_steiner_angle_deg, 20.0);
}

TEST(InteriorCells, TemplatesAgainstCentreFans) {
  const std::string data = std::string(NICEMESH_SOURCE_DIR) + "/tests/data/meshes/";
  expect_fans_add_centres_only(io::read_domain(data + "star.dat"), "star.dat");
  expect_fans_add_centres_only(io::read_domain(data + "polygon_test_02.dat"), "polygon_test_02.dat");
  // The rectilinear engine, graded and under a size bound.
  const Domain holes =
      Domain::from_rings({{{0, 0}, {10, 0}, {10, 7}, {0, 7}}, {{2, 2}, {2, 3}, {3.3, 3}, {3.3, 2}}});
  expect_fans_add_centres_only(holes, "square with a hole");
  Options bounded;
  bounded.max_size = 0.7;
  expect_fans_add_centres_only(holes, "square with a hole, max_size 0.7", bounded);
  // A uniform interior (a square under a size bound): no cell has a
  // midpoint, so the fans and the templates differ only by the blocks of
  // four cells, six triangles each instead of eight.
  expect_fans_add_centres_only(Domain::from_rings({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}}),
                               "square, max_size 0.5", [] {
                                 Options o;
                                 o.max_size = 0.5;
                                 return o;
                               }());
}

}  // namespace
}  // namespace nicemesh
