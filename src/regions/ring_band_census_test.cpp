// Configuration census of the general engine's boundary constructions
// (issue 3, item 5), run through the whole pipeline: every configuration is
// a small domain meshed by nicemesh::mesh and verified by nicemesh::check.
//
// Rows:
//   - edge band: a trapezoid whose top edge rises at theta (0 to 45 degrees
//     by 0.5, the h/v reduction covers the other directions) at four offsets
//     of the edge against the cell grid;
//   - edge band across size changes: the same trapezoids with a small hole
//     under the edge's left part, so the cells along the edge grade 2:1
//     (g/2, g, 2g neighbours; 0 to 45 degrees by 0.5, two offsets);
//   - vertex: a vertex of interior angle theta (1 to 359 degrees) with both
//     edges slanted, at two rotations: the triangle v A B for theta < 180,
//     a box with the wedge cut out for theta > 180.
// For each row the table gives the cases, how many mesh, how many are
// refused (MeshingError with a location: the engine has no construction
// for that configuration yet), and over the meshed ones the smallest angle
// at a Steiner point and the largest excess of an angle over 90 degrees
// (within G2's 1e-7 tolerance; 0 means exactly non-obtuse). A bad mesh (checker failure,
// an angle below min(c = 20, theta) or above 90 + 1e-7) fails the test at
// once. The meshed counts are asserted against the floor measured today;
// the target is every case, and then the smallest angle is G3's c.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nicemesh/nicemesh.hpp>
#include <string>
#include <vector>

#include "engine_stages.hpp"
#include "support/census_domains.hpp"
#include "support/mesh_verdict.hpp"

namespace nicemesh {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMinAngle = detail::kMinAngleGuarantee;
// Meshed cases measured today (the target is all of them). The tooth
// splits at corner neighbours (classify.cpp) cost two size-change cases
// (181 before: theta 18 offset 0 and theta 44.5 offset 0.37 then kept
// angles of 18.6 and 16.7 degrees) and meshed the 75-degree vertex case.
// Teeth that the ring crosses (classify.cpp) mesh every size-change case
// but two (theta 31 offset 0, whose 59-degree corner is cut and the wedge
// fails, and one more of theta 30-45) and the 1-degree vertex again; the
// clearance of 1.5 cells from reflex slanted vertices (classify.hpp)
// meshes the 355-degree vertex at phi 31 too. The last two size-change
// cases mesh since the tooth rule covers the axis-parallel edges of rings
// with slanted ones and the wedge's near lines can be clamped into their
// far intervals (acute_wedge.cpp, kNearClamp): every case meshes.
constexpr int kEdgeFloor = 364;        // of 364
constexpr int kVertexFloor = 78;       // of 78
constexpr int kSizeChangeFloor = 182;  // of 182
// Smallest Steiner angles of the off-grid vertex rows (see
// AcuteVerticesOffTheGrid), as measured in session 26, rounded down: acute
// 1-39, 40-62, 62.5-70, 71-89, obtuse 91-179, reflex 181-269, 271-359
// (23.88, 25.00, 25.61, 27.00, 22.98, 26.93, 26.57). With the cut below 63
// degrees, as before that session, the rows were 23.88, 21.26, 24.25,
// 27.00, 22.98, 26.00 and 26.57 (acute_cut.hpp, kCutAcuteBelowDeg); with
// the cut below 68 but leaves of two sizes along its wide cuts, obtuse
// 21.93 (a 67-degree corner) and reflex 181-269 25.51 (classify.hpp,
// wide_cut_segments).
// Since session 33 the engine first meshes with the short tooth crawl
// (engine_stages.hpp, kShortCrawlGenerations: the small size follows the
// ring for 16 cells, not 1,000), keeping it only where every band comes
// from the band program's first tier above 25 degrees, and the obtuse and
// reflex rows keep more: 26.04, 26.57 and 26.00 (the long crawl where the
// short one's bands fall below the bar). With every tier in the short run
// they fell to 22.43, 20.16 and 20.16 (a ring piece of 0.79 over a band
// 0.29 deep where the short crawl stopped). Since session 34 the first run
// has coarse boundary cells (engine_stages.hpp, kCoarseReach), kept only
// where every angle is at least 25 degrees (kCoarseMinAngle), and the rows
// are 25.30, 25.75, 25.40, 26.00, 26.57, 26.57 and 26.19: the acute rows'
// worst cases mesh with the coarse cells above 25 where the default ones
// made 23.88, and a few cases with the coarse cells (at 25.40 and 26.00)
// fall below their default meshes' 25.61 and 27.00; with no floor on the
// coarse run's angles (c = 20 alone) the acute rows fell to 22.76, 25.75,
// 21.28 and 26.00. With Options::grade_boundary off (the default cells and
// the long crawl alone) the floors of session 26 hold (kOffGridFineFloor).
// Since session 35 the coarse cells are tried first with no vertex blocks
// (engine_stages.hpp, kCoarsestVertexBlock), again with no angle below 25:
// 25.54, 26.57, 26.76, 25.42, 26.57, 26.57 and 25.82 (the acute 71-89 and
// reflex 271-359 rows lower, the three other acute rows higher). And since
// session 35 the interior cells with a side midpoint have triangles of
// atan(1/2) = 26.57 degrees (interior_cell.hpp), so no row is above that:
// 26.76 -> 26.57, and with the fine boundary 26.93 -> 26.57.
constexpr double kOffGridFloor[7] = {25.5, 26.5, 26.5, 25.4, 26.5, 26.5, 25.8};
constexpr double kOffGridFineFloor[7] = {23.8, 24.9, 25.5, 26.9, 22.9, 26.5, 26.5};

struct Row {
  std::string name;
  int cases = 0, meshed = 0, refused = 0, bad = 0;
  double worst_steiner = 180, worst_excess = 0;  // excess over 90 degrees (checker)
  // The same with Options::interior_fans: the interior's angles are then 45
  // or 90, so this is the boundary constructions' worst (the default mesh's
  // interior templates have angles of atan(1/2) = 26.57, which hide a
  // band's better worst).
  double worst_steiner_fans = 180;
  std::string first_refusal;
};

const double kAtanHalfDeg = std::atan(0.5) * 180.0 / kPi;

// Meshes one configuration and files the outcome in `row`; a bad mesh adds
// a test failure.
void run_case(Row& row, const std::string& name, const std::vector<std::vector<Point>>& rings,
              double input_angle, const Options& options = {}) {
  ++row.cases;
  const Domain domain = Domain::from_rings(rings);
  Result result;
  try {
    result = mesh(domain, options);
  } catch (const MeshingError& e) {
    ++row.refused;
    if (row.first_refusal.empty()) row.first_refusal = name + ": " + e.what();
    return;
  }
  CheckReport check;
  const std::string problems = testsupport::mesh_problems(
      domain, result, {std::min(kMinAngle, input_angle) - 1e-9, 90.0 + 2e-7, false}, &check);
  if (!problems.empty()) {
    ++row.bad;
    ADD_FAILURE() << name << ": bad mesh: " << problems;
    return;
  }
  ++row.meshed;
  row.worst_steiner = std::min(row.worst_steiner, result.report.min_steiner_angle_deg);
  row.worst_excess = std::max(row.worst_excess, check.max_angle_excess_deg);
  // The fans' mesh has the same bands: its smallest Steiner angle is the
  // bands' (or 45), and the templates' is that or atan(1/2), whichever is
  // smaller where a cell has a midpoint.
  Options fans = options;
  fans.interior_fans = true;
  const Result fanned = mesh(domain, fans);
  const std::string fan_problems = testsupport::mesh_problems(
      domain, fanned, {std::min(kMinAngle, input_angle) - 1e-9, 90.0 + 2e-7, false});
  if (!fan_problems.empty()) ADD_FAILURE() << name << ": bad mesh with interior fans: " << fan_problems;
  const double a = result.report.min_steiner_angle_deg, f = fanned.report.min_steiner_angle_deg;
  EXPECT_TRUE(a <= f + 1e-9 && a >= std::min(f, kAtanHalfDeg) - 1e-9)
      << name << ": " << a << " with the templates, " << f << " with the fans";
  row.worst_steiner_fans = std::min(row.worst_steiner_fans, f);
}

// Trapezoid (0, 0), (8, 0), (8, h0 + 8 tan theta), (0, h0).
std::vector<Point> edge_case(double theta_deg, double offset) {
  const double h0 = 3.0 + offset, h1 = h0 + 8.0 * std::tan(theta_deg * kPi / 180.0);
  return {{0, 0}, {8, 0}, {8, h1}, {0, h0}};
}

using testsupport::vertex_case;

void print_table(const std::vector<Row>& rows) {
  std::printf(
      "\n| configuration | cases | meshed | refused | smallest Steiner angle | with interior fans | "
      "largest excess over 90 | first refusal |\n"
      "|---|---|---|---|---|---|---|---|\n");
  for (const Row& r : rows) {
    char steiner[32] = "-", fans[32] = "-", largest[32] = "-";
    if (r.meshed > 0) {
      std::snprintf(steiner, sizeof steiner, "%.2f", r.worst_steiner);
      std::snprintf(fans, sizeof fans, "%.2f", r.worst_steiner_fans);
      std::snprintf(largest, sizeof largest, "%.1e", r.worst_excess);
    }
    std::printf("| %s | %d | %d | %d | %s | %s | %s | %.90s |\n", r.name.c_str(), r.cases, r.meshed,
                r.refused, steiner, fans, largest, r.first_refusal.c_str());
  }
}

int total_meshed(const std::vector<Row>& rows) {
  int n = 0;
  for (const Row& r : rows) n += r.meshed;
  return n;
}

// Edge-band rows: theta from 0 to 45 by 0.5 degrees in groups of `width`
// degrees, at each offset; `rings(theta, offset)` builds the domain.
template <class Rings>
std::vector<Row> edge_rows(const std::string& label, int width, const std::vector<double>& offsets,
                           const std::string& suffix, Rings rings) {
  std::vector<Row> rows;
  for (int lo = 0; lo < 45; lo += width) {
    Row row;
    row.name = label + std::to_string(lo) + "-" + std::to_string(lo + width);
    for (int half = 2 * lo; half < 2 * (lo + width) + (lo + width == 45 ? 1 : 0); ++half)
      for (double offset : offsets) {
        const double theta = half / 2.0;
        run_case(row, "edge theta " + std::to_string(theta) + " offset " + std::to_string(offset) + suffix,
                 rings(theta, offset), 90.0 - theta);
      }
    rows.push_back(row);
  }
  return rows;
}

TEST(GeneralCensus, EdgeDirections) {
  const std::vector<Row> rows = edge_rows(
      "edge band, theta ", 5, {0.0, 0.13, 0.37, 0.71}, "",
      [](double theta, double offset) { return std::vector<std::vector<Point>>{edge_case(theta, offset)}; });
  print_table(rows);
  EXPECT_GE(total_meshed(rows), kEdgeFloor);
}

// The edge band across changes of the cell size along the edge (issue 3,
// item 5: neighbour sizes g/2, g, 2g). The trapezoid of EdgeDirections with
// a small square hole (side 0.25) 1.2 below the top edge's left part: the
// split rules refine around the hole, so the cells along the edge grade
// from about a quarter of the hole's distance up to the trapezoid's size,
// with a 2:1 step wherever the balanced tree changes level.
TEST(GeneralCensus, EdgeDirectionsAcrossSizeChanges) {
  const std::vector<Row> rows = edge_rows(
      "edge band, 2:1 size changes, theta ", 15, {0.0, 0.37}, " with hole", [](double theta, double offset) {
        const std::vector<Point> outer = edge_case(theta, offset);
        // Below the top edge at x = 2 (y = h0 + 2 tan theta), 1.2 down.
        const double top = outer[3].y + 2.0 * std::tan(theta * kPi / 180.0);
        const double cy = top - 1.2, h = 0.125;
        const std::vector<Point> hole{{2 - h, cy - h}, {2 - h, cy + h}, {2 + h, cy + h}, {2 + h, cy - h}};
        return std::vector<std::vector<Point>>{outer, hole};
      });
  print_table(rows);
  EXPECT_GE(total_meshed(rows), kSizeChangeFloor);
  // The worst of these rows was 23.50 degrees (theta 30-45, a trapezoid's
  // cut corner) before the graded wedges (acute_wedge.hpp); now 26.57.
  for (const Row& row : rows) EXPECT_GE(row.worst_steiner, 26.5) << row.name;
}

TEST(GeneralCensus, VertexAngles) {
  const std::vector<std::pair<std::string, std::vector<double>>> groups = {
      {"acute 1-30", {1, 2, 5, 10, 15, 20, 30}},
      {"acute 45-89", {45, 60, 75, 89}},
      // Around the thresholds of the cut (acute_cut.hpp, kCutAcuteBelowDeg:
      // 63 until session 26, 68 since) and of its legs (acute_cut.cpp,
      // kWideWedgeFromDeg and kWidestWedgeFromDeg): cut below 68 degrees,
      // the band's vertex fan from 68 on.
      {"acute 59.9-70", {59.9, 60.5, 61.5, 62.5, 62.99, 63, 64, 66, 67.99, 68, 70}},
      {"obtuse 90.5-175", {90.5, 100, 120, 135, 150, 165, 175}},
      {"reflex 185-270.5", {185, 200, 225, 250, 270.5}},
      {"reflex 290-359", {290, 315, 340, 355, 359}},
  };
  std::vector<Row> rows;
  for (const auto& [name, thetas] : groups) {
    Row row;
    row.name = "vertex, " + name;
    for (double theta : thetas)
      for (double phi : {7.0, 31.0})
        run_case(row, "vertex theta " + std::to_string(theta) + " phi " + std::to_string(phi),
                 {vertex_case(theta, phi)}, theta);
    rows.push_back(row);
  }
  print_table(rows);
  EXPECT_GE(total_meshed(rows), kVertexFloor);
}

// The vertex rows again with the vertex off the dyadic grid (issue 3, item
// 5: crossing offsets along the cell sides). VertexAngles puts v at the
// origin, a corner of every cell size, at two rotations; here the whole
// domain is translated by four offsets that are no dyadic fractions, at
// five rotations, so the staircase meets v (and the domain's other
// corners) in every position. The rows span theta from 1 to 359 degrees;
// each row's smallest Steiner angle is asserted against the floor measured
// when the row was made (session 26), and every case must mesh.
struct OffGridRow {
  std::string name;
  std::vector<double> thetas;
  double floor;  // smallest Steiner angle measured over the row
};

void run_off_grid_rows(const std::vector<OffGridRow>& specs, const Options& options = {}) {
  std::vector<Row> rows;
  for (const OffGridRow& spec : specs) {
    Row row;
    row.name = "vertex off the grid, " + spec.name + (options.grade_boundary ? "" : " (--fine-boundary)");
    for (double theta : spec.thetas)
      for (double phi : {3.0, 7.0, 17.0, 31.0, 44.0})
        for (const Point offset :
             {Point{0.13, 0.37}, Point{0.37, 0.71}, Point{0.71, 0.13}, Point{0.45, 0.9}}) {
          std::vector<Point> ring = vertex_case(theta, phi);
          for (Point& p : ring) p = {p.x + offset.x, p.y + offset.y};
          run_case(row,
                   "vertex theta " + std::to_string(theta) + " phi " + std::to_string(phi) + " offset (" +
                       std::to_string(offset.x) + ", " + std::to_string(offset.y) + ")",
                   {ring}, theta, options);
        }
    rows.push_back(row);
  }
  print_table(rows);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].meshed, rows[i].cases) << rows[i].first_refusal;
    EXPECT_GE(rows[i].worst_steiner, specs[i].floor) << rows[i].name;
  }
}

std::vector<double> angles_from(double from, double to, double step) {
  std::vector<double> out;
  for (int k = 0; from + k * step <= to + 1e-9; ++k) out.push_back(from + k * step);
  return out;
}

TEST(GeneralCensus, AcuteVerticesOffTheGrid) {
  run_off_grid_rows({{"acute 1-39", angles_from(1, 39, 2), kOffGridFloor[0]},
                     {"acute 40-62", angles_from(40, 62, 1), kOffGridFloor[1]},
                     // Around the cut's threshold (acute_cut.hpp, kCutAcuteBelowDeg).
                     {"acute 62.5-70", angles_from(62.5, 70, 0.5), kOffGridFloor[2]},
                     {"acute 71-89", angles_from(71, 89, 1), kOffGridFloor[3]}});
}

TEST(GeneralCensus, ObtuseAndReflexVerticesOffTheGrid) {
  run_off_grid_rows({{"obtuse 91-179", angles_from(91, 179, 4), kOffGridFloor[4]},
                     {"reflex 181-269", angles_from(181, 269, 4), kOffGridFloor[5]},
                     {"reflex 271-359", angles_from(271, 359, 4), kOffGridFloor[6]}});
}

// The same rows with the long crawl alone (Options::grade_boundary off,
// the CLI's --fine-boundary): the floors measured before the short crawl.
TEST(GeneralCensus, ObtuseAndReflexVerticesOffTheGridFineBoundary) {
  Options fine;
  fine.grade_boundary = false;
  run_off_grid_rows({{"obtuse 91-179", angles_from(91, 179, 4), kOffGridFineFloor[4]},
                     {"reflex 181-269", angles_from(181, 269, 4), kOffGridFineFloor[5]},
                     {"reflex 271-359", angles_from(271, 359, 4), kOffGridFineFloor[6]}},
                    fine);
}

// Vertices within a degree of straight on either side (classify.hpp,
// nearly_straight_within_deg: their clearances differ from the other
// slanted vertices'), which the rows above step over (179 is 1.0 from
// straight). Session 31: 200 of 200 mesh, the smallest Steiner angle
// 27.12 (theta 180.95, phi 44), with the nearly straight convex clearance
// of 1.25 cells as with 1.0 before it; 26.57 with session 33's short
// crawl first.
TEST(GeneralCensus, NearlyStraightVerticesOffTheGrid) {
  run_off_grid_rows({{"nearly straight 179.05-180.95",
                      {179.05, 179.5, 179.9, 179.99, 179.9999, 180.0001, 180.01, 180.1, 180.5, 180.95},
                      26.5}});
}

// Squares of side 10 sqrt(2) rotated by alpha (their corners on a circle
// of radius 10): every right angle rounded either way by a few ulps. They
// all mesh (regression: below 10 degrees the corners' right angles were
// split with a 19-24 degree piece until right angles could be cut off whole).
TEST(GeneralCensus, RotatedSquaresMesh) {
  Row row;
  row.name = "rotated squares";
  for (double alpha : {0.5, 1.0, 3.0, 5.0, 10.0, 20.0, 30.0, 40.0, 44.5}) {
    std::vector<Point> ring;
    for (int k = 0; k < 4; ++k) {
      const double a = (alpha + 90.0 * k) * kPi / 180.0;
      ring.push_back({10 * std::cos(a), 10 * std::sin(a)});
    }
    run_case(row, "square rotated by " + std::to_string(alpha), {ring}, 90.0);
  }
  print_table({row});
  EXPECT_EQ(row.meshed, row.cases) << row.first_refusal;
}

}  // namespace
}  // namespace nicemesh
