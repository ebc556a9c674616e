// Configuration census of the acute-vertex wedge (acute_wedge.hpp): the
// nested-strip construction swept over the input angle, the number of
// intervals on AB, the end gaps and the coordinate frame, with every output
// checked exactly. The stated constant kWorstAngle is the minimum of the
// printed table.
#include "regions/acute_wedge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "geometry/predicates.hpp"
#include "geometry/segment_point.hpp"
#include "geometry/triangle_quality.hpp"

namespace nicemesh::regions {
namespace {

// Every angle off the apex of every census case is at least this (degrees).
constexpr double kWorstAngle = 33.5;  // measured 33.98 (m = 4 and 8, theta below 5 degrees)

constexpr double kDeg = std::numbers::pi / 180;

enum class FrameKind { generic, offset, tiny, integer };
constexpr FrameKind kFrameKinds[] = {FrameKind::generic, FrameKind::offset, FrameKind::tiny,
                                     FrameKind::integer};

const char* frame_name(FrameKind k) {
  switch (k) {
    case FrameKind::generic:
      return "generic";
    case FrameKind::offset:
      return "offset 1e6";
    case FrameKind::tiny:
      return "scaled 1e-6";
    case FrameKind::integer:
      return "integer";
  }
  return "?";
}

struct WedgeInput {
  Point v;
  std::vector<Point> ab;
};

// The wedge of angle theta at v whose intervals on AB, from A, have the
// given relative lengths. `flip` swaps the orientation of (v, A, B).
WedgeInput make_wedge_with_intervals(double theta_deg, const std::vector<double>& lengths, FrameKind kind,
                                     bool flip, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double phi = 2 * std::numbers::pi * unit(rng);
  double width = 1;
  Point v{20 * unit(rng) - 10, 20 * unit(rng) - 10};
  switch (kind) {
    case FrameKind::generic:
      width = 1 + 2 * unit(rng);
      break;
    case FrameKind::offset:
      // Large coordinates, but the wedge big enough that one ulp of them is
      // below 1e-12 of its size (the area check's tolerance).
      width = 1000 * (1 + unit(rng));
      v = {1e6 + v.x, -1e6 + v.y};
      break;
    case FrameKind::tiny:
      width = 1e-6 * (1 + unit(rng));
      v = {v.x * 1e-6, v.y * 1e-6};
      break;
    case FrameKind::integer:
      width = 4096;
      v = {std::round(100 * v.x), std::round(100 * v.y)};
      break;
  }
  const double half = theta_deg * kDeg / 2, sign = flip ? -1 : 1;
  const double leg = width / (2 * std::sin(half));
  Point a{v.x + leg * std::cos(phi + sign * half), v.y + leg * std::sin(phi + sign * half)};
  Point b{v.x + leg * std::cos(phi - sign * half), v.y + leg * std::sin(phi - sign * half)};
  if (kind == FrameKind::integer) {
    a = {std::round(a.x), std::round(a.y)};
    b = {std::round(b.x), std::round(b.y)};
  }
  const int m = static_cast<int>(lengths.size());
  double total = 0;
  for (double l : lengths) total += l;
  WedgeInput in{v, {a}};
  double along = 0;
  for (int k = 0; k + 1 < m; ++k) {
    along += lengths[static_cast<std::size_t>(k)];
    in.ab.push_back(geometry::point_on_segment(a, b, along / total, 1e-9).p);
  }
  in.ab.push_back(b);
  return in;
}

// The wedge of angle theta at v with m intervals on AB: the end intervals
// gap_a and gap_b times the middle ones (for m = 2 their ratio is what
// counts). `flip` swaps the orientation of (v, A, B).
WedgeInput make_wedge(double theta_deg, int m, double gap_a, double gap_b, FrameKind kind, bool flip,
                      std::mt19937_64& rng) {
  std::vector<double> lengths;
  if (m == 1) {
    lengths = {1};
  } else {
    lengths.assign(static_cast<std::size_t>(m), 1.0);
    lengths.front() = gap_a;
    lengths.back() = gap_b;
  }
  return make_wedge_with_intervals(theta_deg, lengths, kind, flip, rng);
}

bool less_point(const Point& a, const Point& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); }
struct PointLess {
  bool operator()(const Point& a, const Point& b) const { return less_point(a, b); }
};
using Edge = std::pair<Point, Point>;
struct EdgeLess {
  bool operator()(const Edge& a, const Edge& b) const {
    if (!(a.first == b.first)) return less_point(a.first, b.first);
    return less_point(a.second, b.second);
  }
};

// Twice the signed area of (a, b, c), relative to o (differences of nearby
// coordinates are exact, so large offsets cost nothing).
long double area2(const Point& o, const Point& a, const Point& b, const Point& c) {
  const long double ax = a.x - o.x, ay = a.y - o.y, bx = b.x - o.x, by = b.y - o.y, cx = c.x - o.x,
                    cy = c.y - o.y;
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

// p on the leg o-e: exactly, or within a few ulps of the coordinates.
bool on_leg(const Point& p, const Point& o, const Point& e, bool exact) {
  if (exact) return geometry::on_segment(p, o, e);
  const double len = std::hypot(e.x - o.x, e.y - o.y);
  const double scale = std::max({std::fabs(o.x), std::fabs(o.y), std::fabs(e.x), std::fabs(e.y)});
  const double off = std::fabs(static_cast<double>(area2(o, o, e, p))) / len;
  const double along = ((p.x - o.x) * (e.x - o.x) + (p.y - o.y) * (e.y - o.y)) / len;
  const double tol = 16 * std::numeric_limits<double>::epsilon() * scale;
  return off <= tol && along >= -tol && along <= len + tol;
}

// Every exact check of a wedge; returns "" or what is wrong.
std::string check_wedge(const WedgeInput& in, const AcuteWedge& w, bool legs_must_be_exact) {
  const Point& v = in.v;
  const Point& a = in.ab.front();
  const Point& b = in.ab.back();
  if (w.min_angle_off_apex < 0) return "construction failed";
  if (legs_must_be_exact && !w.exact_on_legs) return "leg points not exact";
  const std::size_t m = in.ab.size() - 1;
  if (w.triangles.size() != m * m) return "triangle count " + std::to_string(w.triangles.size());

  long double sum = 0;
  std::map<Edge, int, EdgeLess> directed;
  std::map<Point, int, PointLess> vertices;
  int at_apex = 0;
  double min_angle = 180;
  for (const auto& t : w.triangles) {
    if (!geometry::nice_triangle(t[0], t[1], t[2])) return "triangle not counter-clockwise and non-obtuse";
    sum += area2(v, t[0], t[1], t[2]);
    for (int i = 0; i < 3; ++i) {
      if (++directed[{t[i], t[(i + 1) % 3]}] > 1) return "directed edge used twice (overlap)";
      ++vertices[t[i]];
      if (t[i] == v) {
        ++at_apex;
        // The apex angle is the input angle: the other two corners lie on
        // the two legs.
        const Point& p = t[(i + 1) % 3];
        const Point& q = t[(i + 2) % 3];
        const bool split = !((on_leg(p, v, a, w.exact_on_legs) && on_leg(q, v, b, w.exact_on_legs)) ||
                             (on_leg(p, v, b, w.exact_on_legs) && on_leg(q, v, a, w.exact_on_legs)));
        if (split) return "apex triangle's corners are not on both legs";
        if (std::fabs(geometry::angle_deg(v, p, q) - geometry::angle_deg(v, a, b)) > 1e-7) {
          return "apex angle differs from the input angle";
        }
      } else {
        min_angle = std::min(min_angle, geometry::angle_deg(t[i], t[(i + 1) % 3], t[(i + 2) % 3]));
      }
    }
  }
  if (at_apex != 1) return "apex in " + std::to_string(at_apex) + " triangles";
  if (std::fabs(min_angle - w.min_angle_off_apex) > 1e-9) return "reported min angle is wrong";
  const long double whole = std::fabs(area2(v, v, a, b));
  if (std::fabs(std::fabs(sum) - whole) > 1e-12L * whole) return "areas do not sum to the area of vAB";

  // Boundary edges: consecutive points of ab (each pair exactly once), or on
  // a leg.
  std::map<Edge, int, EdgeLess> ab_pairs;
  for (std::size_t k = 0; k + 1 < in.ab.size(); ++k) ab_pairs[{in.ab[k], in.ab[k + 1]}] = 0;
  for (const auto& [edge, count] : directed) {
    if (directed.count({edge.second, edge.first})) continue;  // interior, shared by two
    auto it = ab_pairs.find(edge);
    if (it == ab_pairs.end()) it = ab_pairs.find({edge.second, edge.first});
    if (it != ab_pairs.end()) {
      ++it->second;
      continue;
    }
    const bool leg_a =
        on_leg(edge.first, v, a, w.exact_on_legs) && on_leg(edge.second, v, a, w.exact_on_legs);
    const bool leg_b =
        on_leg(edge.first, v, b, w.exact_on_legs) && on_leg(edge.second, v, b, w.exact_on_legs);
    if (!leg_a && !leg_b) return "boundary edge neither on AB nor on a leg";
  }
  for (const auto& [pair, count] : ab_pairs) {
    if (count != 1) return "an interval of AB is not a boundary edge";
  }
  // No point added on AB: every vertex not in ab is strictly on v's side.
  const int v_side = geometry::orient2d(a, b, v);
  for (const auto& [p, count] : vertices) {
    if (std::find(in.ab.begin(), in.ab.end(), p) != in.ab.end()) continue;
    if (geometry::orient2d(a, b, p) != v_side) return "a point was added on or beyond AB";
  }
  return "";
}

struct Worst {
  double angle = 180;
  int cases = 0;
};

TEST(AcuteWedgeCensus, WorstAnglesOverAngleAndSpacing) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> thetas = {0.1, 0.25, 1, 1.5};
  for (double t = 2; t <= 89.5; t += 0.5) thetas.push_back(t);
  thetas.push_back(89.9);
  thetas.push_back(89.99);
  const std::vector<std::pair<double, double>> gaps = {{1, 1}, {2, 2},   {1.5, 1.5},
                                                       {2, 1}, {1, 1.7}, {1.3, 2}};
  const double range_ends[] = {0.1, 5, 15, 30, 45, 60, 75, 85, 89, 90};
  constexpr int kRanges = 9, kMaxM = 8;
  Worst table[kRanges][kMaxM + 1];
  Worst per_frame[4];

  std::mt19937_64 rng(20240611);
  int failures = 0, cases = 0, skipped = 0;
  double worst = 180;
  std::string worst_case;
  for (const double theta : thetas) {
    const int range = static_cast<int>(std::upper_bound(std::begin(range_ends), std::end(range_ends), theta) -
                                       std::begin(range_ends)) -
                      1;
    for (int m = 1; m <= kMaxM; ++m) {
      for (std::size_t g = 0; g < (m == 1 ? 1 : gaps.size()); ++g) {
        for (int f = 0; f < 4; ++f) {
          const FrameKind kind = kFrameKinds[f];
          const bool flip = ((cases + f) % 2) == 1;
          const WedgeInput in = make_wedge(theta, m, gaps[g].first, gaps[g].second, kind, flip, rng);
          // Rounding an integer frame can push theta = 89.9 to 90 or beyond.
          if (geometry::dot_sign(in.v, in.ab.front(), in.ab.back()) <= 0) {
            EXPECT_GT(theta, 89.9);
            ++skipped;
            continue;
          }
          ++cases;
          const AcuteWedge w = acute_vertex_wedge(in.v, in.ab);
          const std::string problem = check_wedge(in, w, kind == FrameKind::integer);
          char where[200];
          std::snprintf(where, sizeof where, "theta %.2f m %d gaps %.2f/%.2f frame %s%s", theta, m,
                        gaps[g].first, gaps[g].second, frame_name(kind), flip ? " flipped" : "");
          if (!problem.empty()) {
            if (++failures <= 10) ADD_FAILURE() << where << ": " << problem;
            continue;
          }
          Worst& cell = table[range][m];
          cell.angle = std::min(cell.angle, w.min_angle_off_apex);
          ++cell.cases;
          per_frame[f].angle = std::min(per_frame[f].angle, w.min_angle_off_apex);
          ++per_frame[f].cases;
          if (w.min_angle_off_apex < worst) {
            worst = w.min_angle_off_apex;
            worst_case = where;
          }
        }
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::printf("acute wedge census: %d cases (%d integer frames skipped as not acute), %d failed, %.1f s\n",
              cases, skipped, failures, seconds);
  std::printf("worst min angle off the apex (degrees), theta range x m:\n%-14s", "theta");
  for (int m = 1; m <= kMaxM; ++m) std::printf("  m=%d  ", m);
  std::printf("\n");
  for (int r = 0; r < kRanges; ++r) {
    char label[32];
    std::snprintf(label, sizeof label, "[%g, %g)", range_ends[r], range_ends[r + 1]);
    std::printf("%-14s", label);
    for (int m = 1; m <= kMaxM; ++m) std::printf(" %6.2f ", table[r][m].cases ? table[r][m].angle : -1.0);
    std::printf("\n");
  }
  std::printf("%-14s", "all");
  for (int m = 1; m <= kMaxM; ++m) {
    double col = 180;
    for (int r = 0; r < kRanges; ++r) col = std::min(col, table[r][m].angle);
    std::printf(" %6.2f ", col);
  }
  std::printf("\nper frame:");
  for (int f = 0; f < 4; ++f)
    std::printf(" %s %.2f (%d)", frame_name(kFrameKinds[f]), per_frame[f].angle, per_frame[f].cases);
  std::printf("\nworst %.3f at %s\n", worst, worst_case.c_str());

  EXPECT_EQ(failures, 0);
  EXPECT_GE(worst, kWorstAngle) << worst_case;
}

// The band's points on AB where the cell size changes along the cut:
// intervals in runs whose lengths differ by factors of 2, 4 or 8 (a step
// from one size to the next, a short or a long end interval, a fine run in
// the middle, and a staircase 1 1 2 2 4 4 8 8 as the 2:1 balance grades
// it), over the cut's angles (up to 68 degrees, acute_cut.hpp's
// kCutAcuteBelowDeg) and 3 to 10 intervals. Spacings like these stopped the nested strips alone
// (spike 3495 of a fresh property run). The table gives, per pattern and
// for narrow (1-40 degrees) and wide (50-67.9) wedges, the worst angle off
// the apex of the nested strips alone and of the wedge (acute_vertex_wedge:
// nested or graded), every wedge checked exactly.
TEST(AcuteWedgeCensus, UnevenSpacingFromSizeChanges) {
  const auto start = std::chrono::steady_clock::now();
  const double thetas[] = {1, 5, 10, 20, 30, 40, 50, 60, 62.9, 65, 67.9};
  const int ms[] = {3, 4, 5, 6, 8, 10};
  struct Pattern {
    const char* name;
    double ratio;
    std::vector<double> (*lengths)(int m, double r);
  };
  const auto step = [](int m, double r) {
    std::vector<double> l(static_cast<std::size_t>(m), 1.0);
    for (int k = m / 2; k < m; ++k) l[static_cast<std::size_t>(k)] = r;
    return l;
  };
  const auto short_end = [](int m, double r) {
    std::vector<double> l(static_cast<std::size_t>(m), 1.0);
    l.front() = 1 / r;
    return l;
  };
  const auto long_end = [](int m, double r) {
    std::vector<double> l(static_cast<std::size_t>(m), 1.0);
    l.front() = r;
    return l;
  };
  const auto fine_middle = [](int m, double r) {
    std::vector<double> l(static_cast<std::size_t>(m), r);
    for (int k = m / 3; k < m - m / 3; ++k) l[static_cast<std::size_t>(k)] = 1;
    return l;
  };
  const auto staircase = [](int m, double r) {
    std::vector<double> l;
    for (int k = 0; k < m; ++k) l.push_back(std::min(r, std::pow(2.0, k / 2)));
    return l;
  };
  std::vector<Pattern> patterns;
  for (const double r : {2.0, 4.0, 8.0}) {
    patterns.push_back({"step", r, step});
    patterns.push_back({"short end", r, short_end});
    patterns.push_back({"long end", r, long_end});
    patterns.push_back({"fine middle", r, fine_middle});
  }
  patterns.push_back({"staircase", 8, staircase});
  struct Row {
    Worst nested[2], wedge[2];
    int nested_failed[2] = {0, 0};
    int graded = 0;
  };
  std::vector<Row> rows(patterns.size());
  std::mt19937_64 rng(20261223);
  int cases = 0, failures = 0, wide_ratio8_failures = 0;
  for (std::size_t pi = 0; pi < patterns.size(); ++pi)
    for (const double theta : thetas)
      for (const int m : ms) {
        const Pattern& pattern = patterns[pi];
        const int wide = theta >= 45 ? 1 : 0;
        const FrameKind kind = kFrameKinds[cases % 4];
        const bool flip = (cases / 4) % 2 == 1;
        const WedgeInput in =
            make_wedge_with_intervals(theta, pattern.lengths(m, pattern.ratio), kind, flip, rng);
        ++cases;
        char where[200];
        std::snprintf(where, sizeof where, "theta %.1f %s (ratio %g) m %d frame %s%s", theta, pattern.name,
                      pattern.ratio, m, frame_name(kind), flip ? " flipped" : "");
        Row& row = rows[pi];
        const AcuteWedge nested = nested_strip_wedge(in.v, in.ab);
        if (nested.min_angle_off_apex < 0) {
          ++row.nested_failed[wide];
        } else {
          row.nested[wide].angle = std::min(row.nested[wide].angle, nested.min_angle_off_apex);
          ++row.nested[wide].cases;
        }
        const AcuteWedge w = acute_vertex_wedge(in.v, in.ab);
        const std::string problem = check_wedge(in, w, false);
        if (!problem.empty()) {
          ++failures;
          // The wedges of 63 to 68 degrees (cut since session 26) find no
          // construction on some spacings of ratio 8: counted, not a test
          // failure (the engine gives these cuts band leaves of one size,
          // classify.hpp wide_cut_segments, and splits band triangles on AB
          // at feet where a wedge fails, or refuses the domain).
          const bool known_limit = theta > 63 && pattern.ratio == 8 && problem == "construction failed";
          if (known_limit) {
            ++wide_ratio8_failures;
          } else if (failures <= 10) {
            ADD_FAILURE() << where << ": " << problem;
          }
          continue;
        }
        // Never worse than the nested strips alone.
        EXPECT_GE(w.min_angle_off_apex, nested.min_angle_off_apex) << where;
        row.graded += w.graded ? 1 : 0;
        row.wedge[wide].angle = std::min(row.wedge[wide].angle, w.min_angle_off_apex);
        ++row.wedge[wide].cases;
      }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("acute wedge census, uneven spacing: %d cases, %d failed, %.1f s\n", cases, failures, seconds);
  std::printf("worst min angle off the apex (degrees); -1: some case failed\n");
  std::printf("%-12s %5s | %13s %13s | %13s %13s | %6s %6s\n", "pattern", "ratio", "nested 1-40",
              "wedge 1-40", "nested 50-68", "wedge 50-68", "nested", "graded");
  std::printf("%-12s %5s | %13s %13s | %13s %13s | %6s %6s\n", "", "", "", "", "", "", "failed", "");
  const auto cell = [](const Worst& w, int failed) { return failed > 0 || w.cases == 0 ? -1.0 : w.angle; };
  for (std::size_t pi = 0; pi < patterns.size(); ++pi) {
    const Row& row = rows[pi];
    std::printf("%-12s %5g | %13.2f %13.2f | %13.2f %13.2f | %6d %6d\n", patterns[pi].name,
                patterns[pi].ratio, cell(row.nested[0], row.nested_failed[0]), cell(row.wedge[0], 0),
                cell(row.nested[1], row.nested_failed[1]), cell(row.wedge[1], 0),
                row.nested_failed[0] + row.nested_failed[1], row.graded);
  }
  // Measured in session 26: 5 of the 60 cases of ratio 8 at 65 and 67.9
  // degrees (steps and a long end, m 4 to 10) have no wedge; none else.
  EXPECT_EQ(failures, wide_ratio8_failures);
  EXPECT_LE(wide_ratio8_failures, 5);
  // Floors measured today: spacings of ratio 2 keep the nested strips'
  // quality; ratio 4 on narrow wedges gets above 24 degrees. The rest of the
  // table (ratio 4 on wide wedges, ratio 8) is below G3's 20 degrees in
  // places: in the engine the foot splits (acute_cut.cpp) add points on AB
  // there, or the domain is refused.
  for (std::size_t pi = 0; pi < patterns.size(); ++pi) {
    if (patterns[pi].ratio == 2) {
      EXPECT_GE(rows[pi].wedge[0].angle, 32.5) << patterns[pi].name;
      EXPECT_GE(rows[pi].wedge[1].angle, 32.5) << patterns[pi].name;
    }
    if (patterns[pi].ratio == 4) {
      EXPECT_GE(rows[pi].wedge[0].angle, 24.5) << patterns[pi].name;
    }
  }
}

// A single interval on AB: the wedge is the one triangle v A B, whatever the
// angle, so a 1 degree input angle stays whole with 89.5 degree base angles.
TEST(AcuteWedge, OneDegreeSingleIntervalIsOneTriangle) {
  const Point v{3, -2};
  const double half = 0.5 * kDeg, leg = 40;
  const Point a{v.x + leg * std::cos(half), v.y + leg * std::sin(half)};
  const Point b{v.x + leg * std::cos(-half), v.y + leg * std::sin(-half)};
  const AcuteWedge w = acute_vertex_wedge(v, {a, b});
  ASSERT_EQ(w.triangles.size(), 1u);
  EXPECT_TRUE(geometry::nice_triangle(w.triangles[0][0], w.triangles[0][1], w.triangles[0][2]));
  for (const Point& p : {v, a, b}) {
    EXPECT_NE(std::find(w.triangles[0].begin(), w.triangles[0].end(), p), w.triangles[0].end());
  }
  EXPECT_NEAR(w.min_angle_off_apex, 89.5, 1e-6);
  EXPECT_TRUE(w.exact_on_legs);  // nothing was put on the legs
}

// Two intervals at 1 degree: one strip (three triangles) and the apex
// triangle; the input angle is still in one triangle.
TEST(AcuteWedge, OneDegreeTwoIntervals) {
  const Point v{0, 0};
  const double half = 0.5 * kDeg, leg = 100;
  const Point a{leg * std::cos(half), leg * std::sin(half)};
  const Point b{leg * std::cos(-half), leg * std::sin(-half)};
  const Point mid = geometry::point_on_segment(a, b, 0.5, 1e-9).p;
  const AcuteWedge w = acute_vertex_wedge(v, {a, mid, b});
  ASSERT_EQ(w.triangles.size(), 4u);
  int at_v = 0;
  for (const auto& t : w.triangles) at_v += static_cast<int>(std::count(t.begin(), t.end(), v));
  EXPECT_EQ(at_v, 1);
  EXPECT_GE(w.min_angle_off_apex, kWorstAngle);
}

// Uneven points on A B, as the band leaves them where cell sizes change
// along the cut: poly2tri's stalactite.dat (../shared/data/poly2tri, from
// the poly2tri test data) has a 30.26 degree vertex at (350, 500) whose cut
// got these 12 intervals, 5.7 to 28.8 long, once the tooth rule split band
// leaves along its vertical edge. Blends of the uniform spread and the far
// midpoints alone made the long end interval grow from strip to strip
// (28.8, 33.4, 38.1) and the wedge kept 18.96 degrees; near points clamped
// into the middle of their far intervals (kNearClamp) keep 25.4, and the
// graded wedge (its first strip tilted) 32.9.
TEST(AcuteWedge, UnevenBandPointsOnAB) {
  const double intervals[] = {5.74, 7, 14.2, 11.4, 13.4, 10.9, 8.29, 14, 16.6, 28.1, 21.6, 28.8};
  double total = 0;
  for (const double l : intervals) total += l;
  const double half = 0.5 * 30.26 * kDeg;
  const double leg = total / (2 * std::sin(half));
  const Point v{350, 500};
  const Point a{v.x + leg * std::cos(half), v.y + leg * std::sin(half)};
  const Point b{v.x + leg * std::cos(-half), v.y + leg * std::sin(-half)};
  std::vector<Point> ab{a};
  double run = 0;
  for (std::size_t k = 0; k + 1 < std::size(intervals); ++k) {
    run += intervals[k];
    ab.push_back(geometry::point_on_segment(a, b, run / total, 1e-9).p);
  }
  ab.push_back(b);
  const AcuteWedge w = acute_vertex_wedge(v, ab);
  std::printf("uneven A B (12 intervals, 30.26 degrees): %.3f\n", w.min_angle_off_apex);
  EXPECT_GE(w.min_angle_off_apex, 32.5);  // 25.44 with the nested strips alone
}

// Cuts whose band points on AB leave no blended strip (uneven intervals,
// 0.4 to 2 times the mean, at angles of 50 to 60 degrees): the long
// property run refused these star-with-holes domains with "could not mesh
// the cut v A B" until the chain plans (acute_wedge.cpp, chain_strip). The
// points are the engine's, written with 17 digits; the nested strips keep
// 24.93, 28.48 and 30.55 degrees (without the chain plans all three fail),
// the wedges (graded where that is better) 36.12, 30.61 and 30.55.
// Star with holes 1823's cut (9 intervals, 1.48 and 0.37 times the mean at
// the ends, 59.96 degrees) is still refused: a strip between parallel
// lines needs end gaps g_0 <= h (l + 1 / l) and g_n >= l h, l = tan(theta
// / 2), so no height fits an end ratio above 1 + 1 / l^2 = 4.0.
TEST(AcuteWedge, BandPointsThatNoBlendFits) {
  const std::vector<WedgeInput> cases{
      // star_holes 1094 (scale 1e-6, 50.76 degrees, 15 intervals)
      {{2.27346757697625e-06, 4.3433713833665005e-05},
       {{2.0118526311895892e-06, 4.3040769620233721e-05},
        {2.006653372027911e-06, 4.3049434255633372e-05},
        {1.9976995922343479e-06, 4.3064355850219727e-05},
        {1.9842873142878524e-06, 4.3086707592010498e-05},
        {1.9749925488105544e-06, 4.3102197443830086e-05},
        {1.9638160358164538e-06, 4.3120823253223683e-05},
        {1.9554336510708782e-06, 4.3134792610268879e-05},
        {1.9470512663253026e-06, 4.3148761967314075e-05},
        {1.9371509552001953e-06, 4.3165260969109255e-05},
        {1.9261674431863706e-06, 4.3183565139770508e-05},
        {1.908284405924376e-06, 4.3213367462158203e-05},
        {1.879992188360698e-06, 4.3260516823675642e-05},
        {1.858069613875556e-06, 4.3297051089237057e-05},
        {1.8367522568763987e-06, 4.3332576751708984e-05},
        {1.8188692196144044e-06, 4.336237907409668e-05},
        {1.8036429052440665e-06, 4.3387753932013326e-05}}},
      // star_holes 2046 (no transform, 59.74 degrees, 5 intervals)
      {{-11.325680681272679, 10.656372307833522},
       {{-11.070893777887202, 10.975590751381459},
        {-11.059004424460046, 10.945464132487368},
        {-11.031196027572717, 10.875},
        {-10.981865261859546, 10.75},
        {-10.95162536029023, 10.67337463970977},
        {-10.921559193279107, 10.597189508138079}}},
      // star_holes 2060 (scale 1e-6, 58.26 degrees, 4 intervals)
      {{2.2552700511287297e-05, 2.9091035749048544e-05},
       {{2.2580765079890132e-05, 2.8521673466823755e-05},
        {2.252220255591776e-05, 2.8550624847412109e-05},
        {2.2384941211358053e-05, 2.8618482329584363e-05},
        {2.2172927856445312e-05, 2.8723294740517819e-05},
        {2.2083274216996256e-05, 2.8767616543281057e-05}}},
  };
  for (const WedgeInput& in : cases) {
    const AcuteWedge w = acute_vertex_wedge(in.v, in.ab);
    std::printf("band points at (%g, %g), %zu intervals: %.3f\n", in.v.x, in.v.y, in.ab.size() - 1,
                w.min_angle_off_apex);
    EXPECT_EQ(check_wedge(in, w, false), "") << in.ab.size() - 1 << " intervals";
    EXPECT_GE(w.min_angle_off_apex, 30.5) << in.ab.size() - 1 << " intervals";
  }
}

// Both orientations of (v, A, B) give mirrored meshes of the same quality.
// The cut of spike 3495's tip (29.36 degrees; a fresh property run, no
// transform): the band put 8 intervals of 0.033 to 0.25 of AB on it, finer
// towards A where the cells are smaller. The nested strips alone keep 18.5
// degrees (one height for the 0.033 and the 0.25 intervals); the graded
// wedge, its first strip tilted, 29.4. The points are the engine's.
TEST(AcuteWedge, GradedWedgeTakesUnevenBandPoints) {
  const WedgeInput in{{-21.830462670764671, -15.825405030141097},
                      {{-22.029715337622171, -15.731082126618627},
                       {-22.0234375, -15.723603687322127},
                       {-22.021047348415205, -15.720756432485016},
                       {-22.01765713749564, -15.716717862504362},
                       {-22.012804764458838, -15.7109375},
                       {-22.00339583504784, -15.69972916495216},
                       {-21.986571693905649, -15.6796875},
                       {-21.968585873546537, -15.658261991114847},
                       {-21.957876764347191, -15.645504824095413}}};
  const AcuteWedge nested = nested_strip_wedge(in.v, in.ab);
  const AcuteWedge w = acute_vertex_wedge(in.v, in.ab);
  std::printf("spike 3495's cut: nested strips %.3f, the wedge %.3f (%s)\n", nested.min_angle_off_apex,
              w.min_angle_off_apex, w.graded ? "graded" : "nested");
  EXPECT_EQ(check_wedge(in, w, false), "");
  EXPECT_LT(nested.min_angle_off_apex, 20);
  EXPECT_TRUE(w.graded);
  EXPECT_GE(w.min_angle_off_apex, 29);
}

TEST(AcuteWedge, MirroredInputGivesSameQuality) {
  std::mt19937_64 rng(7);
  for (const double theta : {10.0, 45.0, 80.0}) {
    const WedgeInput in = make_wedge(theta, 5, 1.5, 1.5, FrameKind::integer, false, rng);
    std::vector<Point> reversed(in.ab.rbegin(), in.ab.rend());
    const AcuteWedge w1 = acute_vertex_wedge(in.v, in.ab);
    const AcuteWedge w2 = acute_vertex_wedge(in.v, reversed);
    EXPECT_EQ(check_wedge(in, w1, true), "");
    EXPECT_EQ(check_wedge({in.v, reversed}, w2, true), "");
    EXPECT_NEAR(w1.min_angle_off_apex, w2.min_angle_off_apex, 1e-6) << theta;
  }
}

// Inputs that are no acute wedge fail cleanly.
TEST(AcuteWedge, RejectsNonAcuteAndDegenerateInput) {
  const Point v{0, 0};
  EXPECT_LT(acute_vertex_wedge(v, {{1, 0}, {0, 1}}).min_angle_off_apex, 0);   // right angle
  EXPECT_LT(acute_vertex_wedge(v, {{1, 0}, {-1, 1}}).min_angle_off_apex, 0);  // obtuse
  EXPECT_LT(acute_vertex_wedge(v, {{1, 0}, {2, 0}}).min_angle_off_apex, 0);   // collinear
  EXPECT_LT(acute_vertex_wedge(v, {{1, 0}}).min_angle_off_apex, 0);           // no segment
  EXPECT_LT(acute_vertex_wedge(v, {{2, -1}, {2, 1.5}, {2, 0}, {2, 1}}).min_angle_off_apex,
            0);  // out of order
  // One interval is the triangle itself, even with a right angle at A ...
  EXPECT_EQ(acute_vertex_wedge(v, {{1, 0}, {1, 1}}).triangles.size(), 1u);
  // ... but strips need the foot of v strictly inside AB.
  EXPECT_LT(acute_vertex_wedge(v, {{1, 0}, {1, 0.5}, {1, 1}}).min_angle_off_apex, 0);
}

}  // namespace
}  // namespace nicemesh::regions
