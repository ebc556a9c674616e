// Configuration census of the rectilinear vertex regions (design notes
// section 3): every construction of rect_band.hpp swept over where the vertex
// sits in its grid cell, with and without the optional staircase midpoints
// (interior cells of the band's size offer them, larger ones do not). It
// prints the worst smallest angle per case; the engine's stated constant
// (README) is the minimum of this table.
#include "regions/rect_band.hpp"

#include "geometry/predicates.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <string>
#include <vector>

namespace nicemesh::regions {
namespace {

struct Worst {
  double angle = 180;
  Point where{};
  int failures = 0;
  int cases = 0;
};

// The exact checks a band triangle must pass, on top of the search's own.
void expect_nice(const LocalTriangulation& t, const LocalRegion& r) {
  double area2 = 0;
  for (const auto& tri : t.triangles) {
    ASSERT_GT(geometry::orient2d(tri[0], tri[1], tri[2]), 0);
    ASSERT_GE(geometry::dot_sign(tri[0], tri[1], tri[2]), 0);
    ASSERT_GE(geometry::dot_sign(tri[1], tri[2], tri[0]), 0);
    ASSERT_GE(geometry::dot_sign(tri[2], tri[0], tri[1]), 0);
    area2 += (tri[1].x - tri[0].x) * (tri[2].y - tri[0].y) - (tri[1].y - tri[0].y) * (tri[2].x - tri[0].x);
  }
  double poly2 = 0;
  const auto& b = r.boundary;
  for (std::size_t k = 0; k < b.size(); ++k) {
    const Point& p = b[k].p;
    const Point& q = b[(k + 1) % b.size()].p;
    poly2 += p.x * q.y - p.y * q.x;
  }
  // The triangles tile the region (areas agree; the search's diagonals are
  // exactly inside, so equal area means no overlap and no gap).
  EXPECT_NEAR(area2, poly2, 1e-9 * std::fabs(poly2));
}

// Reflex vertex at v (in the unit grid), outgoing edge +x, incoming edge
// going up (+y) from below, domain on the left of both.
// What a vertex region's neighbour puts on their shared side of depth d: a
// column takes an optional midpoint when d >= 1; with `forced`, a transition
// region beside it (deep columns have d >= 1.25) has made it mandatory.
SideMidpoint side_offer(double d, bool forced) {
  if (forced && d >= 1.25) return SideMidpoint::mandatory;
  return d >= 1 ? SideMidpoint::optional : SideMidpoint::none;
}

VertexRegion reflex_case(const Point& v, bool stair_midpoints, bool forced = false) {
  VertexFrame f;
  f.v = v;
  f.s = {std::floor(v.x - 0.5), std::ceil(v.y + 0.5)};
  f.t_in = {0, 1};
  f.t_out = {1, 0};
  f.g = 1;
  f.out_side = side_offer(f.s.y - v.y, forced);
  f.in_side = side_offer(v.x - f.s.x, forced);
  std::vector<RegionVertex> stair;
  for (int k = 4; k >= 0; --k) {
    const bool half = k % 2 == 1;
    if (half && !stair_midpoints) continue;
    stair.push_back({{f.s.x + 0.5 * k, f.s.y}, half});
  }
  for (int k = 1; k <= 4; ++k) {
    const bool half = k % 2 == 1;
    if (half && !stair_midpoints) continue;
    stair.push_back({{f.s.x, f.s.y - 0.5 * k}, half});
  }
  return reflex_vertex_block(f, stair);
}

// Convex vertex at v: outgoing edge +x, incoming edge going down (-y).
VertexRegion convex_case(const Point& v, bool takes, bool forced = false) {
  VertexFrame f;
  f.v = v;
  f.s = {std::ceil(v.x + 0.5), std::ceil(v.y + 0.5)};
  f.t_in = {0, -1};
  f.t_out = {1, 0};
  f.g = 1;
  f.out_side = takes ? side_offer(f.s.y - v.y, forced) : SideMidpoint::none;
  f.in_side = takes ? side_offer(f.s.x - v.x, forced) : SideMidpoint::none;
  return convex_vertex_rectangle(f);
}

// Straight vertex at v: both edges +x, domain above.
VertexRegion straight_case(const Point& v, bool stair_midpoints, bool forced = false) {
  VertexFrame f;
  f.v = v;
  f.t_in = {1, 0};
  f.t_out = {1, 0};
  f.g = 1;
  const double top = std::ceil(v.y + 0.5), left = std::floor(v.x - 0.5);
  f.s = {left, top};
  f.out_side = f.in_side = side_offer(top - v.y, forced);
  std::vector<RegionVertex> stair;
  for (int k = 4; k >= 0; --k) {
    const bool half = k % 2 == 1;
    if (half && !stair_midpoints) continue;
    stair.push_back({{left + 0.5 * k, top}, half});
  }
  return straight_vertex_block(f, stair);
}

// A step of the staircase along an edge in direction +x (domain above):
// the transition region is the deeper (wider, width 1) column beside it; the
// shallow neighbour has width 1/2 and depth dB in [1/4, 3/4); the step is
// 1/2, or 1 when dB < 1/2. `far_takes`: the deep column's neighbour on the
// far side (a plain column, or another region) takes a side midpoint.
VertexRegion transition_case(double dB, bool step_one, bool big_left, bool stair_midpoints, bool far_takes,
                             bool near_forced = false) {
  const double dA = dB + (step_one ? 1.0 : 0.5);
  std::vector<RegionVertex> stair;
  auto add = [&](double x, double y, bool optional) {
    if (!optional || stair_midpoints) stair.push_back({{x, y}, optional});
  };
  if (big_left) {
    add(0, dA, false);
    add(0.5, dA, true);
    add(1, dA, false);
    if (step_one) {
      add(1, dB + 0.75, true);
      add(1, dB + 0.5, false);
    }
    add(1, dB + 0.25, true);
    add(1, dB, false);
  } else {
    add(0, dB, false);
    add(0, dB + 0.25, true);
    if (step_one) {
      add(0, dB + 0.5, false);
      add(0, dB + 0.75, true);
    }
    add(0, dA, false);
    add(0.5, dA, true);
    add(1, dA, false);
  }
  // The far neighbour: a plain column of the same width and depth (takes a
  // midpoint when dA >= 1) or another region that has decided against one.
  const SideMidpoint big = far_takes && dA >= 1 ? SideMidpoint::optional : SideMidpoint::none;
  // The shallow neighbour: a plain column (takes one when dB >= 1/2), or the
  // deep column of the next step, which may require it (near_forced).
  const SideMidpoint small = dB >= 0.5 ? (near_forced ? SideMidpoint::mandatory : SideMidpoint::optional)
                                       : SideMidpoint::none;
  return transition_block({1, 0}, 0, stair, big_left ? big : small, big_left ? small : big);
}

// Triangulates one case and keeps the worst.
void measure(Worst& w, const Point& where, const VertexRegion& r) {
  const LocalTriangulation t = triangulate_local_region(r.region, kVertexRegionGoodEnough);
  ++w.cases;
  if (t.min_angle < 0) {
    ++w.failures;
    w.angle = -1;
    w.where = where;
    return;
  }
  expect_nice(t, r.region);
  if (t.min_angle < w.angle) {
    w.angle = t.min_angle;
    w.where = where;
  }
}

// One parameter in [0, 1) on n values (dyadic for n a power of two).
template <class Make>
Worst sweep1(int n, Make make) {
  Worst w;
  for (int i = 0; i < n; ++i) {
    const double x = i / static_cast<double>(n);
    measure(w, {x, 0}, make(x));
  }
  return w;
}

// Vertex offsets in [0, 1)^2 on an n x n grid, including the grid line
// itself and 1/2.
template <class Make>
Worst sweep(int n, Make make) {
  Worst w;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Point v{i / static_cast<double>(n), j / static_cast<double>(n)};
      measure(w, v, make(v));
    }
  return w;
}

int census_resolution() {
  const char* s = std::getenv("NICEMESH_CENSUS_N");
  return s ? std::atoi(s) : 24;
}

TEST(RectBandCensus, WorstAnglesPerConstruction) {
  const int n = census_resolution();
  struct Row {
    std::string name;
    bool engine;  // a case the engine meets (asserted); else for comparison
    Worst w;
  };
  std::vector<Row> rows;
  // The cases the engine meets: the classifier makes the staircase cells
  // beside reflex and straight vertices the band's size (so their side
  // midpoints are offered), and columns of depth >= width take a side
  // midpoint (shallower ones by splitting at the staircase midpoint above).
  rows.push_back({"reflex 270", true, sweep(n, [](const Point& v) { return reflex_case(v, true); })});
  rows.push_back({"straight 180", true, sweep(n, [](const Point& v) { return straight_case(v, true); })});
  rows.push_back({"convex 90", true, sweep(n, [](const Point& v) { return convex_case(v, true); })});
  // The same with the midpoints of deep sides required by a transition
  // region next to it (solve order: transitions first).
  rows.push_back({"reflex 270, deep sides' midpoints required", true,
                  sweep(n, [](const Point& v) { return reflex_case(v, true, true); })});
  rows.push_back({"straight 180, deep sides' midpoints required", true,
                  sweep(n, [](const Point& v) { return straight_case(v, true, true); })});
  rows.push_back({"convex 90, deep sides' midpoints required", true,
                  sweep(n, [](const Point& v) { return convex_case(v, true, true); })});
  for (bool far_takes : {true, false})
    for (bool mids : {true, false})
      for (bool big_left : {true, false})
        for (bool step_one : {false, true}) {
          const std::string name = std::string("step ") + (big_left ? "down " : "up ") + (step_one ? "1" : "1/2") +
                                   (mids ? "" : ", no staircase midpoints") +
                                   (far_takes ? "" : ", far side takes no midpoint");
          // dB in [1/4, 3/4) for steps of 1/2, [1/4, 1/2) for steps of 1.
          const Worst w = sweep1(128, [&](double x) {
            return transition_case(0.25 + (step_one ? 0.25 : 0.5) * x, step_one, big_left, mids, far_takes);
          });
          // A deep column's far neighbour always takes the midpoint except
          // when it is a wider column without a staircase midpoint above
          // (README, limitations): that case is for comparison.
          rows.push_back({name, far_takes || !step_one, w});
        }
  for (bool big_left : {true, false})
    rows.push_back({std::string("step ") + (big_left ? "down" : "up") + " 1/2, shallow side's midpoint required", true,
                    sweep1(128, [&](double x) { return transition_case(0.25 + 0.5 * x, false, big_left, true, true, true); })});
  const int nc = std::max(4, n / 2);
  rows.push_back({"reflex 270 without staircase midpoints", false,
                  sweep(nc, [](const Point& v) { return reflex_case(v, false); })});
  rows.push_back({"straight 180 without staircase midpoints", false,
                  sweep(nc, [](const Point& v) { return straight_case(v, false); })});
  rows.push_back({"convex 90 without column midpoints", false,
                  sweep(nc, [](const Point& v) { return convex_case(v, false); })});
  std::printf("\nConfiguration census (vertex offsets %d x %d, comparison rows %d x %d; step depths 128):\n", n, n,
              nc, nc);
  std::printf("| construction | met by the engine | cases | no triangulation | worst smallest angle | at |\n"
              "|---|---|---|---|---|---|\n");
  double guaranteed = 180;
  for (const Row& r : rows) {
    std::printf("| %s | %s | %d | %d | %.2f | (%.4f, %.4f) |\n", r.name.c_str(), r.engine ? "yes" : "no", r.w.cases,
                r.w.failures, r.w.angle, r.w.where.x, r.w.where.y);
    if (r.engine) guaranteed = std::min(guaranteed, r.w.angle);
  }
  std::printf("minimum over the cases the engine meets: %.2f degrees\n", guaranteed);
  for (const Row& r : rows) {
    if (!r.engine) continue;
    EXPECT_EQ(r.w.failures, 0) << r.name;
    // Stronger than G3 (c = 20, engine_stages.hpp kMinAngleGuarantee): the rectilinear
    // constructions keep 25 degrees, which the README states for them.
    EXPECT_GE(r.w.angle, 25.0) << r.name << " at (" << r.w.where.x << ", " << r.w.where.y << ")";
  }
}

}  // namespace
}  // namespace nicemesh::regions
