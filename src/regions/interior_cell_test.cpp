// The interior cell templates (interior_cell.hpp) for all 16 midpoint sets,
// on the cell [0, 2]^2 in integers, so every test is exact: the triangles
// are counter-clockwise, non-obtuse and tile the cell (areas add up, every
// piece of a side is covered once, every inner edge twice), every corner and
// present midpoint is used and no absent one, and the smallest angle is
// atan(1/2) or more (45 degrees for the centre fans); and the exact checker
// (nicemesh::check) passes each of them as a mesh of the cell.
#include "regions/interior_cell.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <map>
#include <nicemesh/nicemesh.hpp>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace nicemesh::regions {
namespace {

struct P {
  long long x, y;
};
constexpr P kPoint[9] = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0}, {2, 1}, {1, 2}, {0, 1}, {1, 1}};

long long cross(const P& o, const P& a, const P& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}
long long dot(const P& o, const P& a, const P& b) {
  return (a.x - o.x) * (b.x - o.x) + (a.y - o.y) * (b.y - o.y);
}
double angle_deg(const P& o, const P& a, const P& b) {
  return std::atan2(static_cast<double>(std::llabs(cross(o, a, b))), static_cast<double>(dot(o, a, b))) *
         180 / std::numbers::pi;
}

// Checks that the template of `mids` (or its fan) tiles the cell as the
// top says and returns its smallest angle in degrees.
double smallest_angle_of_tiling(unsigned mids, bool fan) {
  SCOPED_TRACE("midpoints " + std::to_string(mids) + (fan ? " (fan)" : ""));
  const auto triangles = interior_cell_triangles(mids, fan);
  long long twice_area = 0;
  std::map<std::pair<int, int>, int> edges;  // directed edge -> count
  bool used[9] = {};
  double smallest = 180;
  for (const auto& t : triangles) {
    const P& a = kPoint[t[0]];
    const P& b = kPoint[t[1]];
    const P& c = kPoint[t[2]];
    EXPECT_GT(cross(a, b, c), 0) << "not counter-clockwise";
    twice_area += cross(a, b, c);
    EXPECT_GE(dot(a, b, c), 0);  // non-obtuse at every corner, exactly
    EXPECT_GE(dot(b, c, a), 0);
    EXPECT_GE(dot(c, a, b), 0);
    smallest = std::min({smallest, angle_deg(a, b, c), angle_deg(b, c, a), angle_deg(c, a, b)});
    for (int i = 0; i < 3; ++i) {
      used[t[i]] = true;
      ++edges[{t[i], t[(i + 1) % 3]}];
    }
  }
  EXPECT_EQ(twice_area, 8);  // the cell's area, 4
  // And the project's exact checker on the cell as a domain (the points
  // the template uses, in local order).
  Mesh mesh;
  std::uint32_t index[9] = {};
  for (std::uint8_t q = 0; q < 9; ++q) {
    bool uses = false;
    for (const auto& t : triangles) uses = uses || t[0] == q || t[1] == q || t[2] == q;
    if (!uses) continue;
    index[q] = static_cast<std::uint32_t>(mesh.vertices.size());
    mesh.vertices.push_back({static_cast<double>(kPoint[q].x), static_cast<double>(kPoint[q].y)});
  }
  for (const auto& t : triangles) mesh.triangles.push_back({index[t[0]], index[t[1]], index[t[2]]});
  const CheckReport check = nicemesh::check(Domain::from_rings({{{0, 0}, {2, 0}, {2, 2}, {0, 2}}}), mesh);
  EXPECT_TRUE(check.ok()) << (check.problems.empty() ? "" : check.problems.front());
  EXPECT_EQ(check.angles_over_90, 0u);
  EXPECT_EQ(used[kCentre], fan && mids != 0);
  const auto count = [&](int from, int to) {
    const auto it = edges.find({from, to});
    return it == edges.end() ? 0 : it->second;
  };
  for (int s = 0; s < 4; ++s) {
    EXPECT_TRUE(used[s]) << "corner " << s;
    const bool has = (mids >> s & 1u) != 0;
    EXPECT_EQ(used[kSideMidpoint + s], has) << "midpoint of side " << s;
    // The side's pieces, each covered once in the cell's direction.
    const int from = s, to = (s + 1) % 4, mid = kSideMidpoint + s;
    if (has) {
      EXPECT_EQ(count(from, mid), 1);
      EXPECT_EQ(count(mid, to), 1);
      EXPECT_EQ(count(to, mid) + count(mid, from) + count(from, to), 0);
    } else {
      EXPECT_EQ(count(from, to), 1);
      EXPECT_EQ(count(to, from), 0);
    }
  }
  // Every other edge is inner: once in each direction.
  for (const auto& [e, n] : edges) {
    const bool on_side = [&] {
      for (int s = 0; s < 4; ++s) {
        const int from = s, to = (s + 1) % 4, mid = kSideMidpoint + s;
        if (e == std::make_pair(from, to) || e == std::make_pair(from, mid) || e == std::make_pair(mid, to))
          return true;
      }
      return false;
    }();
    if (on_side) continue;
    EXPECT_EQ(n, 1) << e.first << "-" << e.second;
    EXPECT_EQ(count(e.second, e.first), 1) << e.first << "-" << e.second << " has no twin";
  }
  return smallest;
}

TEST(InteriorCell, EveryMidpointSetIsTiledNicely) {
  const double atan_half = std::atan(0.5) * 180 / std::numbers::pi;
  for (unsigned mids = 0; mids < 16; ++mids) {
    const auto m = static_cast<std::size_t>(std::popcount(mids));
    // 2, 3, 4, 5, 6 triangles: two fewer than the centre fan's 4 + m.
    EXPECT_EQ(interior_cell_triangles(mids).size(), 2 + m) << mids;
    const double smallest = smallest_angle_of_tiling(mids, false);
    EXPECT_GE(smallest, atan_half - 1e-12) << mids;
    const double expected =
        m == 0 || m == 4 ? 45.0 : atan_half;  // right isosceles triangles only with 0 or 4
    EXPECT_NEAR(smallest, expected, 1e-12) << mids;
  }
}

TEST(InteriorCell, FansHaveOnlyRightIsoscelesTriangles) {
  for (unsigned mids = 0; mids < 16; ++mids) {
    const auto m = static_cast<std::size_t>(std::popcount(mids));
    EXPECT_EQ(interior_cell_triangles(mids, true).size(), mids == 0 ? 2 : 4 + m) << mids;
    EXPECT_NEAR(smallest_angle_of_tiling(mids, true), 45.0, 1e-12) << mids;
  }
}

TEST(InteriorCell, NoMidpointKeepsTheDiagonalFromTheLowerLeftCorner) {
  const auto t = interior_cell_triangles(0);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0], (std::array<std::uint8_t, 3>{0, 1, 2}));
  EXPECT_EQ(t[1], (std::array<std::uint8_t, 3>{0, 2, 3}));
  EXPECT_THROW(interior_cell_triangles(16), std::invalid_argument);
}

}  // namespace
}  // namespace nicemesh::regions
