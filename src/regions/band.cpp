#include "regions/band.hpp"

#include "geometry/predicates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#ifdef NICEMESH_BAND_DEBUG
#include <cstdio>
#endif

namespace nicemesh::regions {
namespace {

using geometry::dot_sign;
using geometry::orient2d;

// A point of the upper sequence (the ring).
struct UPoint {
  Point p;
  bool vertex = false;       // must be used (input vertex or vertex-fan point)
  bool corner = false;       // convex vertex of at most 90 degrees: a corner triangle may cut it
  bool on_ring = true;       // lies on the ring (else a fan point inside the domain)
  // Reflex vertices appear twice (two copies of the vertex) with optional
  // fan points between them; fan_centre is the vertex's index for both the
  // copies and the fan points, else -1.
  std::int64_t fan_centre = -1;
  std::int64_t fan_span = 0;  // first copy of a reflex vertex: index distance to the second copy
  std::uint32_t edge = 0;    // ring edge the point lies on (for a vertex: the edge starting at it)
  std::uint32_t prev_edge = 0;  // for a vertex: the edge ending at it
};

constexpr double kRadToDeg = 180.0 / M_PI;
// Optional fan points around reflex vertices: fractions of the distance from
// the vertex to the nearest staircase vertex, and how the wedge is divided.
constexpr double kFanRadii[] = {0.4, 0.55, 0.7};
constexpr int kFanDivisions[] = {3, 4};

double corner_angle(const Point& o, const Point& a, const Point& b) {
  const double ux = a.x - o.x, uy = a.y - o.y, vx = b.x - o.x, vy = b.y - o.y;
  return std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy) * kRadToDeg;
}

// Smallest angle of (a, b, c) if it is counter-clockwise and non-obtuse
// (exact tests), else -1.
double nice_min_angle(const Point& a, const Point& b, const Point& c) {
  if (orient2d(a, b, c) <= 0) return -1;
  if (dot_sign(a, b, c) < 0 || dot_sign(b, c, a) < 0 || dot_sign(c, a, b) < 0) return -1;
  const double x = corner_angle(a, b, c), y = corner_angle(b, c, a);
  return std::min({x, y, 180.0 - x - y});
}

// Strictly inside or on the boundary of triangle (a, b, c) (CCW), excluding
// the corners themselves.
bool touches_triangle(const Point& p, const Point& a, const Point& b, const Point& c) {
  if (p == a || p == b || p == c) return false;
  return orient2d(a, b, p) >= 0 && orient2d(b, c, p) >= 0 && orient2d(c, a, p) >= 0;
}

bool strictly_inside(const Point& p, const Point& a, const Point& b, const Point& c) {
  return orient2d(a, b, p) > 0 && orient2d(b, c, p) > 0 && orient2d(c, a, p) > 0;
}

bool crosses(const Point& a, const Point& b, const Point& c, const Point& d) {
  return geometry::segment_relation(a, b, c, d) == geometry::SegmentRelation::cross;
}

struct Score {
  double min_angle = -1;
  int triangles = 0;
  bool better_than(const Score& o) const {
    if (min_angle != o.min_angle) return min_angle > o.min_angle;
    return triangles < o.triangles;
  }
};

enum class Move : std::uint8_t { none, chain, skip, ear, split_ear, advance };

struct Back {
  std::int32_t pi = -1, pj = -1;
  Move move = Move::none;
  std::int32_t corner = -1;  // U index of a cut corner, or -1
  std::int32_t split_j = -1;  // for split ears: the U index at the ear's centre
};

class BandSolver {
 public:
  BandSolver(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs, const BandOptions& o)
      : tree_(tree), ring_(ring), opt_(o) {
    build_upper(stairs);
    lower_ = stairs.vertices;
  }

  BandResult solve();

 private:
  void build_upper(const Staircase& stairs);
  BandResult run(std::size_t s0, std::size_t u0, bool& ok, std::size_t& died_at);
  // Is the triangle free of nearby chain and ring features?
  bool clear(const Point& a, const Point& b, const Point& c, std::int64_t i, std::int64_t j) const;
  const StairVertex& S(std::int64_t i) const { return S_[static_cast<std::size_t>(i)]; }
  const UPoint& U(std::int64_t j) const { return U_[static_cast<std::size_t>(j)]; }
  // U advance j -> j2: -2 if not allowed, -1 if no corner, else the corner's index.
  std::int64_t advance_corner(std::int64_t j, std::int64_t j2) const;
  // The next mandatory staircase vertex after i, skipping at most one
  // optional midpoint; -1 past the end.
  std::int64_t next_mandatory(std::int64_t i) const {
    const std::int64_t n = static_cast<std::int64_t>(S_.size()) - 1;
    if (i + 1 > n) return -1;
    if (!S(i + 1).optional) return i + 1;
    if (i + 2 > n || S(i + 2).optional) return -1;
    return i + 2;
  }
  // Triangles for a U advance j -> j2 under `apex` (a corner triangle, a
  // fan triangle, or none between the two copies of a reflex vertex);
  // returns their number, or -1 if the advance is not allowed.
  int u_step_triangles(std::int64_t j, std::int64_t j2, const Point& apex, std::array<Point, 3>* tris) const;
  void emit_u_step(std::int64_t j, std::int64_t j2, const Point& apex, BandResult& out) const;

  const quadtree::FeatureTree& tree_;
  std::uint32_t ring_;
  BandOptions opt_;
  std::vector<UPoint> upper_;
  std::vector<StairVertex> lower_;
  // Rotated, closed copies (last = first) used by one run.
  std::vector<UPoint> U_;
  std::vector<StairVertex> S_;
};

void BandSolver::build_upper(const Staircase& stairs) {
  const auto& b = tree_.boundary();
  std::vector<std::uint32_t> ring_edges;
  for (std::uint32_t e = 0; e < b.edges.size(); ++e)
    if (b.edges[e].ring == ring_) ring_edges.push_back(e);
  std::vector<std::vector<std::pair<double, Point>>> cand(ring_edges.size());
  std::vector<std::int64_t> slot(b.edges.size(), -1);
  for (std::size_t q = 0; q < ring_edges.size(); ++q) slot[ring_edges[q]] = static_cast<std::int64_t>(q);
  // Perpendicular feet of the staircase vertices on the nearby edges of this
  // ring. On axis-parallel edges the foot is exact (one coordinate copied).
  for (const StairVertex& sv : stairs.vertices) {
    for (std::uint32_t e : tree_.edges_near(sv.cell)) {
      if (slot[e] < 0) continue;
      const Point& a = b.vertices[b.edges[e].a];
      const Point& c = b.vertices[b.edges[e].b];
      Point f;
      double t;
      if (a.y == c.y) {
        f = {sv.p.x, a.y};
        t = (sv.p.x - a.x) / (c.x - a.x);
      } else if (a.x == c.x) {
        f = {a.x, sv.p.y};
        t = (sv.p.y - a.y) / (c.y - a.y);
      } else {
        const double dx = c.x - a.x, dy = c.y - a.y;
        t = ((sv.p.x - a.x) * dx + (sv.p.y - a.y) * dy) / (dx * dx + dy * dy);
        f = {a.x + t * dx, a.y + t * dy};
      }
      if (!(t > 0 && t < 1) || f == a || f == c) continue;
      const double d = std::hypot(f.x - sv.p.x, f.y - sv.p.y);
      if (d > 3.0 * sv.g) continue;
      cand[static_cast<std::size_t>(slot[e])].emplace_back(t, f);
    }
  }
  // Reflex vertices (the vertex regions of paper section 6.2, type A, here
  // solved by the same program): the vertex is listed twice, with optional
  // fan points inside the wedge between the copies. Going from copy to copy
  // directly fans the vertex straight to the staircase; going through fan
  // points surrounds it with triangles (v, r_a, r_b) first.
  std::vector<std::uint8_t> reflex(b.vertices.size(), 0);
  for (std::uint32_t e : ring_edges) {
    const std::uint32_t v = b.edges[e].a;
    const Point& u = b.vertices[b.edges[b.prev_edge[v]].a];
    reflex[v] = orient2d(u, b.vertices[v], b.vertices[b.edges[e].b]) < 0;
  }
  auto nearest_stair = [&](const Point& o) {
    double best = std::numeric_limits<double>::infinity();
    for (const StairVertex& sv : stairs.vertices) best = std::min(best, std::hypot(sv.p.x - o.x, sv.p.y - o.y));
    return best;
  };
  for (std::size_t q = 0; q < ring_edges.size(); ++q) {
    const std::uint32_t eid = ring_edges[q];
    const auto& edge = b.edges[eid];
    auto& list = cand[q];
    std::sort(list.begin(), list.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    list.erase(std::unique(list.begin(), list.end(), [](const auto& x, const auto& y) { return x.second == y.second; }),
               list.end());
    const Point& a = b.vertices[edge.a];
    const Point& c = b.vertices[edge.b];
    UPoint v;
    v.p = a;
    v.vertex = true;
    v.edge = eid;
    v.prev_edge = b.prev_edge[edge.a];
    const Point& u = b.vertices[b.edges[v.prev_edge].a];
    v.corner = orient2d(u, a, c) > 0 && dot_sign(a, u, c) >= 0;
    if (reflex[edge.a]) {
      v.fan_centre = edge.a;
      upper_.push_back(v);
      const double reach = nearest_stair(a);
      const double phi_out = std::atan2(c.y - a.y, c.x - a.x);
      double sweep = std::atan2(u.y - a.y, u.x - a.x) - phi_out;  // CCW from outgoing to incoming
      while (sweep <= 0) sweep += 2 * M_PI;
      std::vector<std::pair<double, Point>> fan;
      auto add_fan = [&](double ccw, double r) {
        // ccw: angle from the outgoing edge, counter-clockwise, inside the wedge.
        const double margin = 5.0 / kRadToDeg;
        if (!(ccw > margin && ccw < sweep - margin)) return;
        const double phi = phi_out + ccw;
        fan.emplace_back(-ccw + 1e-9 * r, Point{a.x + r * std::cos(phi), a.y + r * std::sin(phi)});
      };
      for (int k : kFanDivisions)
        for (int t = 1; t < k; ++t)
          for (double f : kFanRadii) add_fan(sweep * (1.0 - static_cast<double>(t) / k), f * reach);
      // Towards the staircase vertices near the vertex: a point between the
      // vertex and a staircase corner that points at it.
      for (const StairVertex& sv : stairs.vertices) {
        const double d = std::hypot(sv.p.x - a.x, sv.p.y - a.y);
        if (sv.optional || d > 1.6 * reach) continue;
        double ccw = std::atan2(sv.p.y - a.y, sv.p.x - a.x) - phi_out;
        while (ccw < 0) ccw += 2 * M_PI;
        for (double f : kFanRadii) add_fan(ccw, f * d);
      }
      // In ring order: from the incoming edge's side clockwise to the outgoing one.
      std::sort(fan.begin(), fan.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      upper_.back().fan_span = static_cast<std::int64_t>(fan.size()) + 1;
      for (const auto& [key, p] : fan) {
        UPoint r;
        r.p = p;
        r.on_ring = false;
        r.fan_centre = edge.a;
        r.edge = eid;
        r.prev_edge = v.prev_edge;
        upper_.push_back(r);
      }
      upper_.push_back(v);
    } else {
      upper_.push_back(v);
    }
    const Point first = a;
    const Point last_pt = c;
    // Candidates and the midpoints between consecutive ones (ends included).
    Point last = first;
    auto push_mid = [&](const Point& p, const Point& r) {
      Point m;
      if (a.y == c.y) m = {(p.x + r.x) / 2, a.y};
      else if (a.x == c.x) m = {a.x, (p.y + r.y) / 2};
      else m = {(p.x + r.x) / 2, (p.y + r.y) / 2};
      if (m == p || m == r) return;
      UPoint mp;
      mp.p = m;
      mp.edge = eid;
      upper_.push_back(mp);
    };
    for (const auto& [t, f] : list) {
      push_mid(last, f);
      UPoint cp;
      cp.p = f;
      cp.edge = eid;
      upper_.push_back(cp);
      last = f;
    }
    push_mid(last, last_pt);
  }
}

std::int64_t BandSolver::advance_corner(std::int64_t j, std::int64_t j2) const {
  std::int64_t corner = -1;
  for (std::int64_t t = j + 1; t < j2; ++t) {
    if (!U(t).vertex) continue;
    if (!U(t).corner || corner >= 0) return -2;
    corner = t;
  }
  return corner;
}

bool BandSolver::clear(const Point& a, const Point& b, const Point& c, std::int64_t i, std::int64_t j) const {
  const std::int64_t n = static_cast<std::int64_t>(S_.size()) - 1;
  const std::int64_t m = static_cast<std::int64_t>(U_.size()) - 1;
  const double lox = std::min({a.x, b.x, c.x}), hix = std::max({a.x, b.x, c.x});
  const double loy = std::min({a.y, b.y, c.y}), hiy = std::max({a.y, b.y, c.y});
  auto in_box = [&](const Point& p) { return p.x >= lox && p.x <= hix && p.y >= loy && p.y <= hiy; };
  auto seg_box = [&](const Point& p, const Point& q) {
    return !(std::max(p.x, q.x) < lox || std::min(p.x, q.x) > hix || std::max(p.y, q.y) < loy ||
             std::min(p.y, q.y) > hiy);
  };
  auto tri_crosses = [&](const Point& p, const Point& q) {
    if (!seg_box(p, q)) return false;
    return crosses(a, b, p, q) || crosses(b, c, p, q) || crosses(c, a, p, q);
  };
  for (std::int64_t k = std::max<std::int64_t>(0, i - 6); k <= std::min(n, i + 8); ++k) {
    const Point& p = S(k).p;
    // An optional midpoint may lie on a triangle's edge (it is then unused).
    if (in_box(p) && (S(k).optional ? strictly_inside(p, a, b, c) : touches_triangle(p, a, b, c))) return false;
    if (k < n && tri_crosses(p, S(k + 1).p)) return false;
  }
  for (std::int64_t k = std::max<std::int64_t>(0, j - 16); k <= std::min(m, j + 20); ++k) {
    if (!U(k).vertex) continue;
    const Point& p = U(k).p;
    if (in_box(p) && touches_triangle(p, a, b, c)) return false;
    // The two ring edges at this vertex.
    const auto& bd = tree_.boundary();
    const auto& e1 = bd.edges[U(k).edge];
    const auto& e0 = bd.edges[U(k).prev_edge];
    if (tri_crosses(bd.vertices[e1.a], bd.vertices[e1.b])) return false;
    if (tri_crosses(bd.vertices[e0.a], bd.vertices[e0.b])) return false;
  }
  return true;
}

BandResult BandSolver::run(std::size_t s0, std::size_t u0, bool& ok, std::size_t& died_at) {
  // Rotate so that the start bridge is (S_0, U_0), and close both sequences.
  S_.clear();
  U_.clear();
  for (std::size_t k = 0; k <= lower_.size(); ++k) S_.push_back(lower_[(s0 + k) % lower_.size()]);
  for (std::size_t k = 0; k <= upper_.size(); ++k) U_.push_back(upper_[(u0 + k) % upper_.size()]);
  const std::int64_t n = static_cast<std::int64_t>(S_.size()) - 1;
  const std::int64_t m = static_cast<std::int64_t>(U_.size()) - 1;
  // Window of U indices per chain position: around the nearest U point,
  // found by a monotone walk.
  std::vector<std::int64_t> lo(static_cast<std::size_t>(n + 1)), hi(static_cast<std::size_t>(n + 1));
  std::vector<std::int64_t> fan_lo, fan_hi;
  {
    std::int64_t j = 0;
    auto d2 = [&](std::int64_t i, std::int64_t t) {
      const double dx = S(i).p.x - U(t).p.x, dy = S(i).p.y - U(t).p.y;
      return dx * dx + dy * dy;
    };
    for (std::int64_t i = 0; i <= n; ++i) {
      std::int64_t best = j;
      for (std::int64_t t = j; t <= std::min(m, j + 3 * opt_.u_window); ++t)
        if (d2(i, t) < d2(i, best)) best = t;
      j = best;
      if (i == n) j = m;
      lo[static_cast<std::size_t>(i)] = std::max<std::int64_t>(0, j - opt_.u_window);
      hi[static_cast<std::size_t>(i)] = std::min<std::int64_t>(m, j + opt_.u_window);
    }
    // A window that reaches into a reflex vertex's fan covers all of it
    // (both copies of the vertex and every fan point between).
    fan_lo.assign(static_cast<std::size_t>(m + 1), 0);
    fan_hi.assign(static_cast<std::size_t>(m + 1), 0);
    for (std::int64_t t = 0; t <= m; ++t) fan_lo[static_cast<std::size_t>(t)] = fan_hi[static_cast<std::size_t>(t)] = t;
    for (std::int64_t t = 0; t <= m; ++t) {
      if (U(t).fan_span <= 0) continue;
      const std::int64_t e = std::min(m, t + U(t).fan_span);
      for (std::int64_t q = t; q <= e; ++q) {
        fan_lo[static_cast<std::size_t>(q)] = t;
        fan_hi[static_cast<std::size_t>(q)] = e;
      }
    }
    for (std::int64_t i = 0; i <= n; ++i) {
      auto& l = lo[static_cast<std::size_t>(i)];
      auto& h = hi[static_cast<std::size_t>(i)];
      l = fan_lo[static_cast<std::size_t>(l)];
      h = fan_hi[static_cast<std::size_t>(h)];
    }
    lo[0] = 0;
    hi[static_cast<std::size_t>(n)] = m;
  }
  std::vector<std::size_t> offset(static_cast<std::size_t>(n + 2), 0);
  for (std::int64_t i = 0; i <= n; ++i)
    offset[static_cast<std::size_t>(i + 1)] =
        offset[static_cast<std::size_t>(i)] + static_cast<std::size_t>(hi[static_cast<std::size_t>(i)] - lo[static_cast<std::size_t>(i)] + 1);
  std::vector<Score> score(offset.back());
  std::vector<Back> back(offset.back());
  auto at = [&](std::int64_t i, std::int64_t j) -> std::int64_t {
    if (i > n || j < lo[static_cast<std::size_t>(i)] || j > hi[static_cast<std::size_t>(i)]) return -1;
    return static_cast<std::int64_t>(offset[static_cast<std::size_t>(i)]) + (j - lo[static_cast<std::size_t>(i)]);
  };
  score[static_cast<std::size_t>(at(0, 0))] = Score{1e9, 0};

  auto relax = [&](std::int64_t i2, std::int64_t j2, Score s, const Back& bk) {
    const std::int64_t t = at(i2, j2);
    if (t < 0) return;
    if (s.better_than(score[static_cast<std::size_t>(t)])) {
      score[static_cast<std::size_t>(t)] = s;
      back[static_cast<std::size_t>(t)] = bk;
    }
  };
  using Tri = std::array<Point, 3>;
  // Evaluates triangles on top of a state's score; -1 if any is not nice.
  auto extend = [&](Score s, const Tri* tris, int count, std::int64_t i, std::int64_t j,
                    const Score& target) -> Score {
    for (int t = 0; t < count; ++t) {
      const double a = nice_min_angle(tris[t][0], tris[t][1], tris[t][2]);
      if (a < 0) return Score{};
      s.min_angle = std::min(s.min_angle, a);
      s.triangles += 1;
    }
    if (!s.better_than(target)) return Score{};
    for (int t = 0; t < count; ++t)
      if (!clear(tris[t][0], tris[t][1], tris[t][2], i, j)) return Score{};
    return s;
  };
  auto target_score = [&](std::int64_t i2, std::int64_t j2) {
    const std::int64_t t = at(i2, j2);
    return t < 0 ? Score{1e18, 0} : score[static_cast<std::size_t>(t)];
  };

  std::int64_t reached = 0;
  Tri tris[8];
  for (std::int64_t i = 0; i <= n; ++i) {
    for (std::int64_t j = lo[static_cast<std::size_t>(i)]; j <= hi[static_cast<std::size_t>(i)]; ++j) {
      const Score cur = score[static_cast<std::size_t>(at(i, j))];
      if (cur.min_angle < 0) continue;
      reached = std::max(reached, i);
      const Point sj = U(j).p;
      const Point si = S(i).p;
      const auto bk = [&](Move mv, std::int64_t corner = -1, std::int64_t j2 = -1) {
        return Back{static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), mv, static_cast<std::int32_t>(corner),
                    static_cast<std::int32_t>(j2)};
      };
      if (i + 1 <= n) {  // chain step
        tris[0] = {sj, S(i + 1).p, si};
        const Score s = extend(cur, tris, 1, i, j, target_score(i + 1, j));
        if (s.min_angle >= 0) relax(i + 1, j, s, bk(Move::chain));
      }
      if (i + 2 <= n && S(i + 1).optional) {  // skip an optional midpoint
        tris[0] = {sj, S(i + 2).p, si};
        const Score s = extend(cur, tris, 1, i, j, target_score(i + 2, j));
        if (s.min_angle >= 0) relax(i + 2, j, s, bk(Move::skip));
      }
      // Ears over a convex notch S_i, S_a, S_b of the staircase: S_a a cell
      // corner, optional midpoints on the legs may be left out or used as
      // the ear's end.
      const std::int64_t ea = next_mandatory(i);
      for (std::int64_t eb = ea + 1; ea >= 0 && eb <= std::min(n, ea + 2); ++eb) {
        if (eb == ea + 2 && !S(ea + 1).optional) break;
        if (orient2d(si, S(eb).p, S(ea).p) <= 0) continue;
        const Point s1 = S(ea).p;
        const Point s2 = S(eb).p;
        tris[0] = {si, s2, s1};
        tris[1] = {sj, s2, si};
        const Score s = extend(cur, tris, 2, i, j, target_score(eb, j));
        if (s.min_angle >= 0) relax(eb, j, s, bk(Move::ear));
        // Split ear through the notch centre, with an optional U advance at the centre.
        const Point mid{(si.x + s2.x) / 2, (si.y + s2.y) / 2};
        for (std::int64_t j2 = j; j2 <= std::min(m, j + opt_.u_step); ++j2) {
          int count = 0;
          tris[count++] = {si, mid, s1};
          tris[count++] = {s1, mid, s2};
          tris[count++] = {sj, mid, si};
          if (j2 > j) {
            const int k = u_step_triangles(j, j2, mid, tris + count);
            if (k < 0) break;
            count += k;
          }
          tris[count++] = {U(j2).p, s2, mid};
          const Score sc = extend(cur, tris, count, i, j, target_score(eb, j2));
          if (sc.min_angle >= 0) relax(eb, j2, sc, bk(Move::split_ear, -1, j2));
        }
      }
      // Straight from copy to copy of a reflex vertex: it fans to the staircase.
      if (U(j).fan_span > 0 && j + U(j).fan_span <= m)
        relax(i, j + U(j).fan_span, cur, bk(Move::advance, -1, j + U(j).fan_span));
      // Advance on the ring (anywhere within a reflex vertex's fan).
      const std::int64_t step_end =
          U(j).fan_centre >= 0 ? std::max(j + opt_.u_step, fan_hi[static_cast<std::size_t>(j)]) : j + opt_.u_step;
      for (std::int64_t j2 = j + 1; j2 <= std::min(m, step_end); ++j2) {
        const int k = u_step_triangles(j, j2, si, tris);
        if (k < 0) break;
        const Score s = extend(cur, tris, k, i, j, target_score(i, j2));
        if (s.min_angle >= 0) relax(i, j2, s, bk(Move::advance, -1, j2));
      }
    }
  }
  BandResult out;
  const Score fin = score[static_cast<std::size_t>(at(n, m))];
#ifdef NICEMESH_BAND_DEBUG
  if (fin.min_angle < 0) {
    std::fprintf(stderr, "band ring %u: reached i=%lld of %lld\n", ring_, (long long)reached, (long long)n);
    for (std::int64_t i = std::max<std::int64_t>(0, reached - 3); i <= std::min(n, reached + 3); ++i) {
      std::fprintf(stderr, "  S[%lld]=(%g,%g)%s window [%lld,%lld]:", (long long)i, S(i).p.x, S(i).p.y,
                   S(i).optional ? " opt" : "", (long long)lo[i], (long long)hi[i]);
      for (std::int64_t j = lo[i]; j <= hi[i]; ++j)
        if (score[at(i, j)].min_angle >= 0) std::fprintf(stderr, " %lld(%.1f)", (long long)j, score[at(i, j)].min_angle);
      std::fprintf(stderr, "\n");
    }
    for (std::int64_t j = std::max<std::int64_t>(0, lo[reached] - 2); j <= std::min(m, hi[reached] + 2); ++j)
      std::fprintf(stderr, "  U[%lld]=(%g,%g)%s%s\n", (long long)j, U(j).p.x, U(j).p.y, U(j).vertex ? " V" : "",
                   U(j).fan_centre >= 0 ? " fan" : "");
  }
#endif
  if (fin.min_angle < 0) {
    ok = false;
    died_at = static_cast<std::size_t>(reached);
    return out;
  }
  ok = true;
  out.min_angle_deg = fin.min_angle;
  auto use_mid = [&](std::int64_t i) {
    const StairVertex& v = S(i);
    if (v.optional) out.used_midpoints.emplace_back(static_cast<std::uint32_t>(v.owner), v.owner_side);
  };
  std::int64_t i = n, j = m;
  while (i != 0 || j != 0) {
    const Back bk = back[static_cast<std::size_t>(at(i, j))];
    const std::int64_t pi = bk.pi, pj = bk.pj;
    const Point sj = U(pj).p;
    const Point si = S(pi).p;
    switch (bk.move) {
      case Move::chain:
        out.triangles.push_back({sj, S(pi + 1).p, si});
        use_mid(pi + 1);
        break;
      case Move::skip:
        out.triangles.push_back({sj, S(pi + 2).p, si});
        break;
      case Move::ear: {
        use_mid(i);
        const std::int64_t ea = next_mandatory(pi);
        out.triangles.push_back({si, S(i).p, S(ea).p});
        out.triangles.push_back({sj, S(i).p, si});
        break;
      }
      case Move::split_ear: {
        use_mid(i);
        const Point s1 = S(next_mandatory(pi)).p, s2 = S(i).p;
        const Point mid{(si.x + s2.x) / 2, (si.y + s2.y) / 2};
        out.triangles.push_back({si, mid, s1});
        out.triangles.push_back({s1, mid, s2});
        out.triangles.push_back({sj, mid, si});
        if (bk.split_j > pj) emit_u_step(pj, bk.split_j, mid, out);
        out.triangles.push_back({U(bk.split_j).p, s2, mid});
        break;
      }
      case Move::advance:
        emit_u_step(pj, bk.split_j, si, out);
        break;
      case Move::none:
        throw MeshingError("internal: broken band back-pointer", si);
    }
    i = pi;
    j = pj;
  }
  return out;
}

int BandSolver::u_step_triangles(std::int64_t j, std::int64_t j2, const Point& apex,
                                 std::array<Point, 3>* tris) const {
  const UPoint& a = U(j);
  const UPoint& b = U(j2);
  // Between two copies of a reflex vertex.
  if (a.fan_centre >= 0 && a.fan_centre == b.fan_centre) {
    for (std::int64_t t = j + 1; t < j2; ++t)
      if (U(t).vertex) return -1;
    if (a.vertex && b.vertex) return 0;  // straight from copy to copy: the vertex fans to the staircase
    const Point& v = tree_.boundary().vertices[static_cast<std::size_t>(a.fan_centre)];
    tris[0] = {a.p, b.p, apex};
    if (!a.vertex && !b.vertex) {
      tris[1] = {v, b.p, a.p};
      return 2;
    }
    return 1;
  }
  if (a.fan_centre >= 0 && !a.vertex) return -1;  // must end the fan at the second copy
  const std::int64_t corner = advance_corner(j, j2);
  if (corner == -2) return -1;
  if (corner >= 0) {
    tris[0] = {a.p, U(corner).p, b.p};
    tris[1] = {a.p, b.p, apex};
    return 2;
  }
  tris[0] = {a.p, b.p, apex};
  return 1;
}

void BandSolver::emit_u_step(std::int64_t j, std::int64_t j2, const Point& apex, BandResult& out) const {
  std::array<Point, 3> tris[3];
  const int k = u_step_triangles(j, j2, apex, tris);
  for (int t = 0; t < k; ++t) out.triangles.push_back(tris[t]);
  // Mesh edges on the ring.
  auto piece = [&](std::int64_t ja, std::int64_t jb) {
    const UPoint& p = U(ja);
    const UPoint& q = U(jb);
    if (!p.on_ring || !q.on_ring || p.p == q.p) return;
    const std::uint32_t e = q.vertex ? q.prev_edge : q.edge;
    out.ring_pieces.push_back(BandResult::RingPiece{p.p, q.p, e});
  };
  const std::int64_t corner = (U(j).fan_centre >= 0 && U(j).fan_centre == U(j2).fan_centre) ? -1 : advance_corner(j, j2);
  if (corner >= 0) {
    piece(j, corner);
    piece(corner, j2);
  } else {
    piece(j, j2);
  }
}

BandResult BandSolver::solve() {
  if (lower_.size() < 3 || upper_.size() < 3)
    throw MeshingError("internal: degenerate band", tree_.boundary().vertices[tree_.boundary().edges[0].a]);
  // Start bridges: mandatory chain vertices spread around the staircase, each
  // joined to its nearest ring point.
  BandResult best;
  bool any = false;
  std::size_t died = 0, died_s0 = 0;
  const int starts = std::max(1, opt_.starts);
  for (int k = 0; k < starts; ++k) {
    std::size_t s0 = lower_.size() * static_cast<std::size_t>(k) / static_cast<std::size_t>(starts);
    while (lower_[s0].optional) s0 = (s0 + 1) % lower_.size();
    std::size_t u0 = 0;
    double bd = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < upper_.size(); ++t) {
      if (upper_[t].fan_centre >= 0) continue;
      const double d = std::hypot(upper_[t].p.x - lower_[s0].p.x, upper_[t].p.y - lower_[s0].p.y);
      if (d < bd) {
        bd = d;
        u0 = t;
      }
    }
    bool ok = false;
    std::size_t died_at = 0;
    BandResult r = run(s0, u0, ok, died_at);
    if (ok && (!any || r.min_angle_deg > best.min_angle_deg)) {
      best = std::move(r);
      any = true;
    }
    if (!ok && !any) {
      died = died_at;
      died_s0 = s0;
    }
    if (any && best.min_angle_deg >= 30) break;
  }
  if (!any) {
    const Point where = lower_[(died_s0 + died) % lower_.size()].p;
    throw MeshingError("no non-obtuse triangulation of the boundary band of ring " + std::to_string(ring_) +
                           " near (" + std::to_string(where.x) + ", " + std::to_string(where.y) + ")",
                       where);
  }
  return best;
}

}  // namespace

BandResult triangulate_band(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs,
                            const BandOptions& options) {
  BandSolver solver(tree, ring, stairs, options);
  return solver.solve();
}

}  // namespace nicemesh::regions
