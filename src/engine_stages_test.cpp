// The runs nicemesh::mesh tries in turn (engine_stages.hpp, EngineRun):
// coarse boundary cells where every ring is slanted and the bands beside
// them fit, the short crawl where every band past its ends comes from the
// band program's first tier, the long one where one does not, and no
// second run after any other error.
#include "engine_stages.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <nicemesh/nicemesh.hpp>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "gen/general_gen.hpp"
#include "io/formats.hpp"
#include "quadtree/refine.hpp"
#include "regions/no_triangulation.hpp"
#include "support/mesh_verdict.hpp"

namespace nicemesh {
namespace {

testsupport::MeshBounds general_bounds() {
  testsupport::MeshBounds bounds;
  bounds.max_angle = 90.0 + 2e-7;  // G2 within its rounding tolerance (the exact checker decides)
  return bounds;
}

// poly2tri's polygon_test_02.dat (tests/data/PROVENANCE.md): the long
// crawl takes the small size of its notch along the whole ring (20,323
// triangles when measured with the interior fans, 17,029 with the
// templates), the short one stops it after 16 cells and every band past
// its ends comes from the band program's first tier (3,492; 3,026).
TEST(BoundaryGrading, ShortCrawlMakesFewerTrianglesWhereTheBandsFit) {
  const Domain d =
      io::read_domain(std::string(NICEMESH_SOURCE_DIR) + "/tests/data/meshes/polygon_test_02.dat");
  const Result graded = mesh(d);
  Options fine;
  fine.grade_boundary = false;
  const Result long_crawl = mesh(d, fine);
  EXPECT_EQ(graded.report.crawl_generations, detail::kShortCrawlGenerations);
  EXPECT_EQ(long_crawl.report.crawl_generations, detail::kLongCrawlGenerations);
  EXPECT_FALSE(graded.report.coarse_cells);  // no band beside the coarse cells above 25 degrees
  EXPECT_FALSE(long_crawl.report.coarse_cells);
  EXPECT_EQ(graded.report.vertex_block, quadtree::RefineOptions{}.vertex_block);
  EXPECT_LT(3 * graded.mesh.triangles.size(), long_crawl.mesh.triangles.size());
  EXPECT_EQ(testsupport::mesh_problems(d, graded, general_bounds()), "");
  EXPECT_EQ(testsupport::mesh_problems(d, long_crawl, general_bounds()), "");
}

// Slit 7000 of the 140-run (offset by 1e6): with the short crawl, the
// default cells and the coarse cells with 3 x 3 vertex blocks refuse it
// (with the default cells an angle below 20 degrees beside a crawl's end);
// a ladder of those runs then meshes it with the long crawl, the same mesh
// as the long crawl alone. (nicemesh::mesh tries the coarse cells with no
// vertex blocks first since session 35, and they mesh it.)
TEST(BoundaryGrading, LongCrawlWhereTheShortOneLeavesNoTriangulation) {
  const testgen::general::GeneratedDomain slit = testgen::general::generate_general(
      testgen::general::Family::slit, 7000, testgen::Transform::offset_1e6);
  const Domain d = slit.domain();
  const detail::EngineRun short_runs[] = {{detail::kShortCrawlGenerations, true},
                                          {detail::kShortCrawlGenerations, false}};
  const detail::EngineRun ladder[] = {{detail::kShortCrawlGenerations, true},
                                      {detail::kShortCrawlGenerations, false},
                                      {detail::kLongCrawlGenerations, false}};
  const detail::EngineRun long_only[] = {{detail::kLongCrawlGenerations, false}};
  EXPECT_THROW(detail::mesh_with_runs(d, {}, short_runs), detail::NoTriangulation);
  const Result graded = detail::mesh_with_runs(d, {}, ladder);
  const Result long_crawl = detail::mesh_with_runs(d, {}, long_only);
  EXPECT_EQ(graded.report.crawl_generations, detail::kLongCrawlGenerations);
  EXPECT_FALSE(graded.report.coarse_cells);
  EXPECT_EQ(graded.mesh.vertices, long_crawl.mesh.vertices);
  EXPECT_EQ(graded.mesh.triangles, long_crawl.mesh.triangles);
  testsupport::MeshBounds bounds = general_bounds();
  bounds.min_angle = std::min(20.0, slit.min_angle_deg) - 1e-7;  // G3 at its input vertices, less rounding
  EXPECT_EQ(testsupport::mesh_problems(d, graded, bounds), "");
  const Result first_run = mesh(d);
  EXPECT_TRUE(first_run.report.coarse_cells);
  EXPECT_EQ(first_run.report.vertex_block, detail::kCoarsestVertexBlock);
  EXPECT_EQ(first_run.report.crawl_generations, detail::kShortCrawlGenerations);
  EXPECT_LT(first_run.mesh.triangles.size(), graded.mesh.triangles.size());
  EXPECT_EQ(testsupport::mesh_problems(d, first_run, bounds), "");
}

// poly2tri's star.dat (tests/data/PROVENANCE.md): every ring is slanted
// and the bands beside the coarse cells fit above 25 degrees, so the first
// run's mesh is the result: the coarse cells with no vertex blocks (689
// triangles when measured with the interior fans, against 715 with 3 x 3
// blocks and 1,637 with the default cells and the short crawl; 621 with
// the interior templates).
TEST(BoundaryGrading, CoarseCellsFirstWhereEveryRingIsSlanted) {
  const Domain d = io::read_domain(std::string(NICEMESH_SOURCE_DIR) + "/tests/data/meshes/star.dat");
  const Result graded = mesh(d);
  const detail::EngineRun default_cells[] = {{detail::kShortCrawlGenerations, false}};
  const Result fine = detail::mesh_with_runs(d, {}, default_cells);
  const detail::EngineRun three_by_three[] = {
      {detail::kShortCrawlGenerations, true, detail::kCoarseVertexBlock}};
  const Result blocks = detail::mesh_with_runs(d, {}, three_by_three);
  EXPECT_TRUE(graded.report.coarse_cells);
  EXPECT_EQ(graded.report.vertex_block, detail::kCoarsestVertexBlock);
  EXPECT_TRUE(blocks.report.coarse_cells);
  EXPECT_EQ(blocks.report.vertex_block, detail::kCoarseVertexBlock);
  EXPECT_LT(graded.mesh.triangles.size(), blocks.mesh.triangles.size());
  EXPECT_EQ(testsupport::mesh_problems(d, blocks, general_bounds()), "");
  EXPECT_EQ(graded.report.crawl_generations, detail::kShortCrawlGenerations);
  EXPECT_FALSE(fine.report.coarse_cells);
  EXPECT_LT(2 * graded.mesh.triangles.size(), fine.mesh.triangles.size());
  EXPECT_GE(graded.report.min_steiner_angle_deg, 25.0);  // the first run's bands are above the first bar
  EXPECT_EQ(testsupport::mesh_problems(d, graded, general_bounds()), "");
  EXPECT_EQ(testsupport::mesh_problems(d, fine, general_bounds()), "");
  // With a size bound the coarse run is left out (api.cpp): the mesh is
  // the default cells' with the short crawl under the same bound.
  Options bounded;
  bounded.max_size = 1e4;  // the star spans about 240: a bound that does not bind
  const Result with_bound = mesh(d, bounded);
  const Result fine_with_bound = detail::mesh_with_runs(d, bounded, default_cells);
  EXPECT_FALSE(with_bound.report.coarse_cells);
  EXPECT_EQ(with_bound.mesh.triangles, fine_with_bound.mesh.triangles);
  EXPECT_EQ(with_bound.mesh.triangles, fine.mesh.triangles);
}

// A square hole in a slanted quadrilateral: rect_band meshes the hole's
// ring and needs the default cells, so the coarse run is skipped and the
// mesh is the one of the runs after it.
TEST(BoundaryGrading, CoarseCellsFirstSkippedWithARectilinearRing) {
  const Domain d =
      Domain::from_rings({{{0, 0}, {10, 0}, {10, 10}, {0, 10.3}}, {{4, 4}, {4, 6}, {6, 6}, {6, 4}}});
  const Result graded = mesh(d);
  const detail::EngineRun without_coarse[] = {{detail::kShortCrawlGenerations, false},
                                              {detail::kLongCrawlGenerations, false}};
  const Result fine = detail::mesh_with_runs(d, {}, without_coarse);
  EXPECT_FALSE(graded.report.coarse_cells);
  EXPECT_EQ(graded.mesh.vertices, fine.mesh.vertices);
  EXPECT_EQ(graded.mesh.triangles, fine.mesh.triangles);
  EXPECT_EQ(testsupport::mesh_problems(d, graded, general_bounds()), "");
  // A coarse run that is the last one runs there with the default cells.
  const detail::EngineRun coarse_only[] = {{detail::kShortCrawlGenerations, true}};
  const Result last = detail::mesh_with_runs(d, {}, coarse_only);
  EXPECT_FALSE(last.report.coarse_cells);
  EXPECT_EQ(last.mesh.triangles, fine.mesh.triangles);
}

// The message of the coarse run's refusal (detail::NoTriangulation) when
// it runs alone, or "meshed".
std::string coarse_run_refusal(const Domain& d) {
  const detail::EngineRun coarse_only[] = {{detail::kShortCrawlGenerations, true}};
  try {
    detail::mesh_with_runs(d, {}, coarse_only);
    return "meshed";
  } catch (const detail::NoTriangulation& e) {
    return e.what();
  }
}

// Spiral 1014 of the long run: with the coarse cells its staircase jumps
// across a thin arm and does not follow the ring once around. That is a
// refusal for want of a construction (it was a plain MeshingError, which
// ended the ladder), so the default cells mesh it.
TEST(BoundaryGrading, CoarseStaircaseThatMissesTheRingIsARefusal) {
  const testgen::general::GeneratedDomain spiral =
      testgen::general::generate_general(testgen::general::Family::spiral, 1014);
  const Domain d = spiral.domain();
  const std::string refusal = coarse_run_refusal(d);
  EXPECT_NE(refusal.find("does not go once around the ring"), std::string::npos) << refusal;
  const Result graded = mesh(d);
  EXPECT_FALSE(graded.report.coarse_cells);
  testsupport::MeshBounds bounds = general_bounds();
  bounds.min_angle = std::min(20.0, spiral.min_angle_deg) - 1e-7;
  EXPECT_EQ(testsupport::mesh_problems(d, graded, bounds), "");
}

// Comb 5020 of the 1,000-run (offset by 1e6): the coarse cells' staircase
// took 593 rounds of splits (16.9 s) before its band was refused; the
// coarse run now gives up after kCoarseStaircaseRounds of them.
TEST(BoundaryGrading, CoarseRunGivesUpOnAStaircaseThatKeepsSplitting) {
  const Domain d = testgen::general::generate_general(testgen::general::Family::comb, 5020).domain();
  const std::string refusal = coarse_run_refusal(d);
  EXPECT_NE(refusal.find("rounds of splits"), std::string::npos) << refusal;
}

// The cell limit is no refusal for want of a construction: a longer crawl
// only makes more cells, so the first run's error is the engine's.
TEST(BoundaryGrading, OtherErrorsEndTheRun) {
  const Domain d = Domain::from_rings({{{0, 0}, {10, 0}, {10, 10}, {0, 10.3}}});
  Options tiny;
  tiny.max_cells = 8;
  try {
    mesh(d, tiny);
    FAIL() << "a tree of 8 cells meshed a slanted quadrilateral";
  } catch (const detail::NoTriangulation& e) {
    FAIL() << "the cell limit came as a refusal for want of a construction: " << e.what();
  } catch (const MeshingError& e) {
    EXPECT_NE(std::string(e.what()).find("Options::max_cells"), std::string::npos) << e.what();
  }
  const detail::EngineRun none[] = {{0, false}};
  EXPECT_THROW(detail::mesh_with_runs(d, {}, std::span<const detail::EngineRun>()), std::invalid_argument);
  EXPECT_THROW(detail::mesh_with_runs(d, {}, none), std::invalid_argument);
}

}  // namespace
}  // namespace nicemesh
