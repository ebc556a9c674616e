#include "regions/rect_band.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <unordered_map>

#include "geometry/format.hpp"
#include "geometry/point_key.hpp"
#include "geometry/predicates.hpp"
#include "geometry/triangle_quality.hpp"
#include "regions/no_triangulation.hpp"

namespace nicemesh::regions {
namespace {

// Exact helpers on axis-parallel geometry. Directions are unit axis vectors,
// so p + a * dir changes one coordinate by a; on grid points (multiples of
// the power-of-two cell size) with a a multiple of g that is exact.
Point add(const Point& p, const Point& dir, double a) { return {p.x + dir.x * a, p.y + dir.y * a}; }
double along(const Point& p, const Point& dir) { return dir.x != 0 ? p.x * dir.x : p.y * dir.y; }
// The point of the axis-parallel line through `on` with direction `dir` at
// q's position along that direction (one coordinate from each: exact).
Point project(const Point& on, const Point& dir, const Point& q) {
  return dir.x != 0 ? Point{q.x, on.y} : Point{on.x, q.y};
}
Point mid(const Point& a, const Point& b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }
Point left_normal(const Point& t) { return {-t.y, t.x}; }
bool strictly_between(double a, double x, double b) { return (a < x && x < b) || (b < x && x < a); }
// A point given by its position along the direction t and along t's left
// normal (both exact: the coordinates are these or their negatives).
Point world(const Point& t, double s, double u) {
  if (t.x != 0) return {s * t.x, u * t.x};
  return {-u * t.y, s * t.y};
}

Point unit_axis(const Point& a, const Point& b) {
  if (a.x == b.x) return {0, b.y > a.y ? 1.0 : -1.0};
  return {b.x > a.x ? 1.0 : -1.0, 0};
}

using geometry::format_point;

void push(VertexRegion& r, const Point& p, bool optional, RegionSide side) {
  r.region.boundary.push_back(RegionVertex{p, optional});
  r.side.push_back(side);
}

void side_midpoint(VertexRegion& r, SideMidpoint m, const Point& p, RegionSide side) {
  if (m == SideMidpoint::none) return;
  (side == RegionSide::in_column ? r.in_mid : r.out_mid) = static_cast<std::int64_t>(r.region.boundary.size());
  push(r, p, m == SideMidpoint::optional, side);
}

}  // namespace

VertexRegion convex_vertex_rectangle(const VertexFrame& f) {
  const Point a = project(f.v, f.t_out, f.s);  // on the outgoing edge
  const Point b = project(f.v, f.t_in, f.s);   // on the incoming edge
  VertexRegion r;
  push(r, f.v, false, RegionSide::out_edge);
  push(r, mid(f.v, a), true, RegionSide::out_edge);
  push(r, a, false, RegionSide::out_column);
  side_midpoint(r, f.out_side, mid(a, f.s), RegionSide::out_column);
  push(r, f.s, false, RegionSide::in_column);
  side_midpoint(r, f.in_side, mid(f.s, b), RegionSide::in_column);
  push(r, b, false, RegionSide::in_edge);
  push(r, mid(b, f.v), true, RegionSide::in_edge);
  r.region.interior_candidates = {mid(f.v, f.s)};
  return r;
}

VertexRegion reflex_vertex_block(const VertexFrame& f, const std::vector<RegionVertex>& stair) {
  const double g = f.g;
  const Point n_out = left_normal(f.t_out);
  const Point far_out = add(f.s, f.t_out, 2 * g);  // end of the block's side on the outgoing staircase
  const Point far_in = add(f.s, n_out, -2 * g);    // end of its side on the incoming staircase
  const Point top_mid = add(f.s, f.t_out, g);      // the grid points between
  const Point side_mid = add(f.s, n_out, -g);
  const Point a = project(f.v, f.t_out, far_out);  // where the block ends on the outgoing edge
  const Point d = project(f.v, f.t_in, far_in);    // and on the incoming edge
  VertexRegion r;
  push(r, f.v, false, RegionSide::out_edge);
  {
    // Optional points on the outgoing edge: its midpoint in the block and
    // the foot of the grid point above, in order from v.
    // Optional points on the outgoing edge: its midpoint and quarter points
    // in the block and the feet of the staircase points above.
    std::vector<Point> on_out = {mid(f.v, a), mid(f.v, mid(f.v, a)), mid(mid(f.v, a), a)};
    for (const RegionVertex& sp : stair) {
      const Point foot = project(f.v, f.t_out, sp.p);
      if (strictly_between(along(f.v, f.t_out), along(foot, f.t_out), along(a, f.t_out))) on_out.push_back(foot);
    }
    std::sort(on_out.begin(), on_out.end(),
              [&](const Point& p, const Point& q) { return along(p, f.t_out) < along(q, f.t_out); });
    on_out.erase(std::unique(on_out.begin(), on_out.end()), on_out.end());
    for (const Point& p : on_out) push(r, p, true, RegionSide::out_edge);
  }
  push(r, a, false, RegionSide::out_column);
  side_midpoint(r, f.out_side, mid(a, far_out), RegionSide::out_column);
  for (std::size_t k = 0; k + 1 < stair.size(); ++k) push(r, stair[k].p, stair[k].optional, RegionSide::staircase);
  push(r, stair.back().p, false, RegionSide::in_column);
  side_midpoint(r, f.in_side, mid(far_in, d), RegionSide::in_column);
  push(r, d, false, RegionSide::in_edge);
  {
    std::vector<Point> on_in = {mid(d, f.v), mid(d, mid(d, f.v)), mid(mid(d, f.v), f.v)};
    for (const RegionVertex& sp : stair) {
      const Point foot = project(f.v, f.t_in, sp.p);
      if (strictly_between(along(d, f.t_in), along(foot, f.t_in), along(f.v, f.t_in))) on_in.push_back(foot);
    }
    std::sort(on_in.begin(), on_in.end(),
              [&](const Point& p, const Point& q) { return along(p, f.t_in) < along(q, f.t_in); });
    on_in.erase(std::unique(on_in.begin(), on_in.end()), on_in.end());
    for (const Point& p : on_in) push(r, p, true, RegionSide::in_edge);
  }
  // Interior candidates: the block's centre grid point, the centres of its
  // three quarters around v, and points on the two edges continued through v.
  const Point centre = add(top_mid, n_out, -g);
  auto& c = r.region.interior_candidates;
  c = {centre,
       mid(f.v, f.s),
       mid(f.v, far_out),
       mid(f.v, far_in),
       mid(f.v, centre),
       mid(f.v, top_mid),
       mid(f.v, side_mid),
       add(f.v, n_out, g / 2),
       add(f.v, f.t_out, -g / 2),
       add(add(f.v, f.t_out, -g / 2), n_out, g / 2)};
  // A quarter grid over the block, and quarter steps around v.
  for (int a = 1; a < 8; ++a)
    for (int b = 1; b < 8; ++b) c.push_back(add(add(f.s, f.t_out, a * g / 4), n_out, -b * g / 4));
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      if (a != 0 || b != 0) c.push_back(add(add(f.v, f.t_out, a * g / 4), n_out, b * g / 4));
  if (along(centre, f.t_out) < along(f.v, f.t_out)) c.push_back(project(f.v, f.t_out, centre));
  if (along(centre, f.t_in) > along(f.v, f.t_in)) c.push_back(project(f.v, f.t_in, centre));
  return r;
}

VertexRegion straight_vertex_block(const VertexFrame& f, const std::vector<RegionVertex>& stair) {
  const Point& far_out = stair.front().p;
  const Point& far_in = stair.back().p;
  const Point a = project(f.v, f.t_out, far_out);
  const Point d = project(f.v, f.t_out, far_in);
  VertexRegion r;
  push(r, d, false, RegionSide::in_edge);
  push(r, mid(d, f.v), true, RegionSide::in_edge);
  push(r, f.v, false, RegionSide::out_edge);
  push(r, mid(f.v, a), true, RegionSide::out_edge);
  push(r, a, false, RegionSide::out_column);
  side_midpoint(r, f.out_side, mid(a, far_out), RegionSide::out_column);
  for (std::size_t k = 0; k + 1 < stair.size(); ++k) push(r, stair[k].p, stair[k].optional, RegionSide::staircase);
  push(r, far_in, false, RegionSide::in_column);
  side_midpoint(r, f.in_side, mid(far_in, d), RegionSide::in_column);
  const Point top_mid = mid(far_in, far_out);
  const Point foot = project(f.v, f.t_out, top_mid);
  r.region.interior_candidates = {mid(f.v, top_mid), mid(f.v, far_in), mid(f.v, far_out), mid(foot, top_mid),
                                  mid(mid(d, f.v), mid(far_in, top_mid)), mid(mid(f.v, a), mid(top_mid, far_out))};
  return r;
}

VertexRegion transition_block(const Point& t, double base, const std::vector<RegionVertex>& stair,
                              SideMidpoint left, SideMidpoint right) {
  const Point n = left_normal(t);
  auto s_of = [&](const Point& p) { return along(p, t); };
  std::vector<Point> chain;  // the mandatory staircase points
  for (const RegionVertex& v : stair)
    if (!v.optional) chain.push_back(v.p);
  const Point& top0 = chain.front();
  const Point& top1 = chain.back();
  const double s0 = s_of(top0), s1 = s_of(top1);
  const Point b0 = world(t, s0, base), b1 = world(t, s1, base);
  VertexRegion r;
  push(r, b0, false, RegionSide::out_edge);
  // Optional points on the ring line: feet of the staircase points and
  // midpoints of the columns.
  std::vector<double> feet;
  for (std::size_t c = 0; c + 1 < chain.size(); ++c) {
    const double a = s_of(chain[c]), b = s_of(chain[c + 1]);
    if (a == b) continue;
    feet.push_back((a + b) / 2);
    feet.push_back(a);
  }
  std::sort(feet.begin(), feet.end());
  feet.erase(std::unique(feet.begin(), feet.end()), feet.end());
  for (double s : feet)
    if (s > s0 && s < s1) push(r, world(t, s, base), true, RegionSide::out_edge);
  push(r, b1, false, RegionSide::out_column);
  side_midpoint(r, right, mid(b1, top1), RegionSide::out_column);
  for (std::size_t k = stair.size() - 1; k > 0; --k) push(r, stair[k].p, stair[k].optional, RegionSide::staircase);
  push(r, top0, false, RegionSide::in_column);
  side_midpoint(r, left, mid(top0, b0), RegionSide::in_column);
  // Interior candidates: quarter points of every column at quarter depths
  // and at the depths of the other columns, those taken exactly from the
  // staircase points (a point level with a staircase corner makes exact
  // right angles).
  std::vector<double> levels;
  for (const Point& p : chain) levels.push_back(along(p, n));
  auto& cand = r.region.interior_candidates;
  for (std::size_t c = 0; c + 1 < chain.size(); ++c) {
    const double a = s_of(chain[c]), b = s_of(chain[c + 1]), top = along(chain[c], n);
    if (a == b) continue;
    std::vector<double> us = {base + (top - base) / 4, (base + top) / 2, base + 3 * (top - base) / 4};
    for (double e : levels)
      if (std::fabs(e - base) < std::fabs(top - base)) {
        us.push_back(e);
        us.push_back((base + e) / 2);
        us.push_back((e + top) / 2);
      }
    for (int k = 0; k <= 4; ++k)
      for (double u : us) cand.push_back(world(t, a + (b - a) * k / 4, u));
  }
  return r;
}

namespace {

class RectilinearBand {
 public:
  RectilinearBand(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs)
      : b_(tree.boundary()), ring_(ring), stairs_(stairs) {}

  BandResult run();

 private:
  enum class Kind : std::uint8_t { convex, reflex, straight };
  // A region of a run: chain indices [first, last] under it.
  struct Item {
    std::size_t first = 0, last = 0;
    std::size_t vertex = 0;  // ring vertex, or SIZE_MAX for a transition
  };
  // A run: the straight line of the ring between two turning vertices (its
  // edges meet at straight vertices) and the staircase chain above it.
  struct Run {
    std::size_t a = 0, b = 0;        // turning vertices at its ends
    Point t, n;                      // direction and left normal
    double base = 0;                 // along(line, n)
    std::vector<std::size_t> chain;  // mandatory staircase positions, corner(a) .. corner(b)
    std::vector<Item> items;         // vertex regions (first and last: the end vertices) and transitions
    // Per chain piece (k, k+1): a plain column? and the side midpoints the
    // regions beside it asked for.
    std::vector<std::uint8_t> plain, mid_left, mid_right;
    // Per chain index: the midpoint of the side between two regions there
    // (0 not decided yet, 1 used, 2 not used).
    std::vector<std::uint8_t> side_mid;
  };

  // A construction that does not fit: the engine's refusal (NoTriangulation).
  [[noreturn]] void fail(const std::string& what, const Point& where) const {
    throw detail::NoTriangulation(message(what, where), where);
  }
  // A broken invariant: a bug, never a refusal to retry.
  [[noreturn]] void internal_error(const std::string& what, const Point& where) const {
    throw MeshingError(message("internal: " + what, where), where);
  }
  std::string message(const std::string& what, const Point& where) const {
    return "boundary band of ring " + std::to_string(ring_) + ": " + what + " near " + format_point(where);
  }
  const Point& P(std::size_t k) const { return stairs_.vertices[mandatory_[k % mandatory_.size()]].p; }
  Point dir(std::size_t k) const { return unit_axis(P(k), P(k + 1)); }
  double step(std::size_t k) const { return std::fabs(P(k + 1).x - P(k).x) + std::fabs(P(k + 1).y - P(k).y); }
  double s_of(const Run& r, std::size_t c) const { return along(P(r.chain[c]), r.t); }
  double d_of(const Run& r, std::size_t c) const { return along(P(r.chain[c]), r.n) - r.base; }
  void read_ring();
  void read_staircase();
  void match_corners();
  void plan_run(Run& r);
  std::vector<RegionVertex> stair_between(const Point& from, const Point& to, const Point& where);
  using Builder = std::function<VertexRegion(SideMidpoint, SideMidpoint)>;
  void solve_region(const Builder& build, const Point& where, Run* in_run, std::int64_t left_k, Run* out_run,
                    std::int64_t right_k, std::uint32_t in_edge, std::uint32_t out_edge, bool midpoints_last,
                    bool probe = false);
  void turning_region(std::size_t i, Run& in_run, Run& out_run);
  void straight_region(Run& r, const Item& it);
  void transition_region(Run& r, const Item& it, bool probe);
  void plain_columns(Run& r);
  // The local search, remembered per region (the probe pass and the final
  // pass often ask for the same region again).
  // `interior`: may the search use an interior point?
  const LocalTriangulation& solve_cached(const LocalRegion& region, bool interior) {
    std::string key(1, interior ? 'i' : 'b');
    key.reserve(region.boundary.size() * 17 + 1);
    for (const RegionVertex& v : region.boundary) {
      key.append(reinterpret_cast<const char*>(&v.p), sizeof(Point));
      key.push_back(v.optional ? '1' : '0');
    }
    auto it = solved_.find(key);
    if (it == solved_.end()) {
      LocalTriangulation t;
      if (interior) {
        t = triangulate_local_region(region, kVertexRegionGoodEnough);
      } else {
        LocalRegion boundary_only{region.boundary, {}};
        t = triangulate_local_region(boundary_only, kVertexRegionGoodEnough);
      }
      it = solved_.emplace(std::move(key), std::move(t)).first;
    }
    return it->second;
  }
  void emit(const std::array<Point, 3>& t);
  void use_stair_point(const Point& p, const Point& where);
  std::uint32_t edge_at(const Run& r, double s0, double s1) const;
  // What a region may put on its side at chain index k of run r (its left
  // side if `left`): the neighbour is a plain column or another region.
  SideMidpoint offer(const Run& r, std::int64_t k, bool left) const {
    const std::int64_t piece = left ? k - 1 : k;
    if (piece < 0 || static_cast<std::size_t>(piece) >= r.plain.size()) return SideMidpoint::none;
    if (r.plain[static_cast<std::size_t>(piece)])
      return column_takes_midpoint(r, piece) ? SideMidpoint::optional : SideMidpoint::none;
    const std::uint8_t st = r.side_mid[static_cast<std::size_t>(k)];
    return st == 1 ? SideMidpoint::mandatory : st == 2 ? SideMidpoint::none : SideMidpoint::optional;
  }
  void record(Run& r, std::int64_t k, bool left, bool used) {
    const std::int64_t piece = left ? k - 1 : k;
    if (piece < 0 || static_cast<std::size_t>(piece) >= r.plain.size()) return;
    if (r.plain[static_cast<std::size_t>(piece)]) {
      if (used) (left ? r.mid_right : r.mid_left)[static_cast<std::size_t>(piece)] = 1;
      return;
    }
    std::uint8_t& st = r.side_mid[static_cast<std::size_t>(k)];
    if (st == 0) st = used ? 1 : 2;
  }
  // The optional staircase point over the middle of piece c (the side
  // midpoint of the interior cell above), if any.
  const StairVertex* top_midpoint(const Run& r, std::size_t c) const {
    const auto& sv = stairs_.vertices;
    const std::size_t a = mandatory_[r.chain[c] % mandatory_.size()];
    const std::size_t k = (a + 1) % sv.size();
    return sv[k].optional ? &sv[k] : nullptr;
  }
  bool column_takes_midpoint(const Run& r, std::int64_t c) const {
    if (c < 0 || static_cast<std::size_t>(c) >= r.plain.size() || !r.plain[static_cast<std::size_t>(c)])
      return false;
    const std::size_t k = static_cast<std::size_t>(c);
    // Columns of depth >= width take one side midpoint (atan(d / 2w) >=
    // 26.57); shallower ones of depth >= width/2 split in two at the
    // staircase midpoint above, if there is one, and the half takes it.
    const double w = s_of(r, k + 1) - s_of(r, k), d = d_of(r, k);
    return d >= w || (2 * d >= w && top_midpoint(r, k) != nullptr);
  }
  // A rectangle bl, br, tr, tl (counter-clockwise) with optional midpoints of
  // its left and right sides: right triangles (see the header).
  void rectangle(const Point& bl, const Point& br, const Point& tr, const Point& tl, bool ml, bool mr);

  const detail::Boundary& b_;
  std::uint32_t ring_;
  const Staircase& stairs_;
  std::vector<Point> v_, t_;
  std::vector<std::uint32_t> e_;
  std::vector<Kind> kind_;
  std::vector<std::size_t> mandatory_;
  std::vector<std::size_t> corner_;  // per turning vertex: position among the mandatory points
  std::unordered_map<geometry::PointKey, std::size_t, geometry::PointKeyHash> stair_index_;
  std::vector<std::uint8_t> stair_used_;
  std::unordered_map<std::string, LocalTriangulation> solved_;
  std::size_t wants_changed_ = 0;  // side midpoints newly wanted in a probe pass
  BandResult out_;
};

void RectilinearBand::read_ring() {
  std::uint32_t e0 = 0;
  while (b_.edges[e0].ring != ring_) ++e0;
  std::uint32_t e = e0;
  do {
    e_.push_back(e);
    v_.push_back(b_.vertices[b_.edges[e].a]);
    t_.push_back(unit_axis(b_.vertices[b_.edges[e].a], b_.vertices[b_.edges[e].b]));
    e = b_.next_edge[b_.edges[e].b];
  } while (e != e0);
  const std::size_t m = v_.size();
  for (std::size_t i = 0; i < m; ++i) {
    const int o = geometry::orient2d(v_[(i + m - 1) % m], v_[i], v_[(i + 1) % m]);
    kind_.push_back(o > 0 ? Kind::convex : o < 0 ? Kind::reflex : Kind::straight);
  }
}

void RectilinearBand::read_staircase() {
  const auto& sv = stairs_.vertices;
  for (std::size_t k = 0; k < sv.size(); ++k) {
    stair_index_.emplace(geometry::key_of(sv[k].p), k);
    if (!sv[k].optional) mandatory_.push_back(k);
  }
  if (mandatory_.size() < 4) fail("staircase has fewer than 4 vertices", v_[0]);
  for (std::size_t k = 0; k < mandatory_.size(); ++k)
    if ((P(k).x == P(k + 1).x) == (P(k).y == P(k + 1).y))
      internal_error("staircase step is not axis-parallel", P(k));
  stair_used_.assign(sv.size(), 0);
}

void RectilinearBand::match_corners() {
  const std::size_t n = mandatory_.size(), m = v_.size();
  std::vector<std::size_t> corners, turning;
  for (std::size_t k = 0; k < n; ++k)
    if (!(dir(k + n - 1) == dir(k))) corners.push_back(k);
  for (std::size_t i = 0; i < m; ++i)
    if (kind_[i] != Kind::straight) turning.push_back(i);
  // Corner k belongs to turning vertex i if it turns the same way, its two
  // steps have one size g (vertex blocks are uniform) and it lies at band
  // depths in [g/2, 3g/2) from both edges. Corners between are the steps
  // where the band's cell size changes.
  auto fits = [&](std::size_t i, std::size_t k) {
    const Point& tin = t_[(i + m - 1) % m];
    const Point& tout = t_[i];
    if (!(dir(k + n - 1) == tin) || !(dir(k) == tout)) return false;
    const double g = step(k);
    if (step(k + n - 1) != g) return false;
    const double din = along(P(k), left_normal(tin)) - along(v_[i], left_normal(tin));
    const double dout = along(P(k), left_normal(tout)) - along(v_[i], left_normal(tout));
    return din >= g / 2 && din < 1.5 * g && dout >= g / 2 && dout < 1.5 * g;
  };
  corner_.assign(m, 0);
  const std::size_t nc = corners.size();
  for (std::size_t c0 = 0; c0 < nc; ++c0) {
    if (!fits(turning[0], corners[c0])) continue;
    std::size_t c = c0;
    bool all = true;
    for (std::size_t q = 1; q < turning.size() && all; ++q) {
      do c = (c + 1) % nc;
      while (c != c0 && !fits(turning[q], corners[c]));
      all = c != c0;
      if (all) corner_[turning[q]] = corners[c];
    }
    if (!all) continue;
    corner_[turning[0]] = corners[c0];
    return;
  }
  fail("staircase corners do not match the ring's corners at band depths in [g/2, 3g/2)", v_[0]);
}

std::vector<RegionVertex> RectilinearBand::stair_between(const Point& from, const Point& to, const Point& where) {
  const auto& sv = stairs_.vertices;
  auto a = stair_index_.find(geometry::key_of(from));
  auto b = stair_index_.find(geometry::key_of(to));
  if (a == stair_index_.end() || b == stair_index_.end())
    fail("a vertex region does not fit on the staircase (edge too short)", where);
  std::vector<RegionVertex> out;
  for (std::size_t k = a->second;; k = (k + 1) % sv.size()) {
    out.push_back(RegionVertex{sv[k].p, sv[k].optional});
    if (k == b->second) break;
    if (out.size() > 32) fail("a region does not fit on the staircase", where);
  }
  return out;
}

void RectilinearBand::use_stair_point(const Point& p, const Point& where) {
  auto it = stair_index_.find(geometry::key_of(p));
  if (it == stair_index_.end()) internal_error("a band point is not on the staircase", where);
  stair_used_[it->second] = 1;
  const StairVertex& s = stairs_.vertices[it->second];
  if (s.optional) out_.used_midpoints.push_back({static_cast<std::uint32_t>(s.owner), s.owner_side});
}

void RectilinearBand::emit(const std::array<Point, 3>& t) {
  // The angle bound is checked once on the whole mesh (api.cpp); here only
  // what a template must never produce.
  if (!geometry::nice_triangle(t[0], t[1], t[2]))
    internal_error("a band template made an obtuse or inverted triangle", t[0]);
  out_.triangles.push_back(t);
}

std::uint32_t RectilinearBand::edge_at(const Run& r, double s0, double s1) const {
  const std::size_t m = v_.size();
  for (std::size_t i = r.a;; i = (i + 1) % m) {
    const double lo = along(v_[i], r.t), hi = along(v_[(i + 1) % m], r.t);
    if (lo <= s0 && s1 <= hi) return e_[i];
    if ((i + 1) % m == r.b) break;
  }
  internal_error("a band piece straddles a vertex", world(r.t, s0, r.base));
}

// With midpoints_last, offered side midpoints are tried last: a region that
// is good enough without them leaves its neighbours free (a midpoint it
// takes, a neighbouring region must take too).
void RectilinearBand::solve_region(const Builder& build, const Point& where, Run* in_run, std::int64_t left_k,
                                   Run* out_run, std::int64_t right_k, std::uint32_t in_edge,
                                   std::uint32_t out_edge, bool midpoints_last, bool probe) {
  const SideMidpoint in_offer = offer(*in_run, left_k, true), out_offer = offer(*out_run, right_k, false);
  auto plain = [&](SideMidpoint m) {
    return midpoints_last && m == SideMidpoint::optional ? SideMidpoint::none : m;
  };
  const bool offers = midpoints_last && (in_offer == SideMidpoint::optional || out_offer == SideMidpoint::optional);
  // Without the offered midpoints: first on the boundary points alone (the
  // interior search is the expensive part), then with the midpoints, and
  // only if neither is good enough, the full search without them.
  VertexRegion region = build(plain(in_offer), plain(out_offer));
  LocalTriangulation lt = solve_cached(region.region, !offers);
  if (offers && lt.min_angle < kVertexRegionGoodEnough) {
    VertexRegion r2 = build(in_offer, out_offer);
    LocalTriangulation l2 = solve_cached(r2.region, true);
    if (l2.min_angle > lt.min_angle) {
      region = std::move(r2);
      lt = std::move(l2);
    }
    if (lt.min_angle < kVertexRegionGoodEnough) {
      VertexRegion r3 = build(plain(in_offer), plain(out_offer));
      LocalTriangulation l3 = solve_cached(r3.region, true);
      if (l3.min_angle > lt.min_angle) {
        region = std::move(r3);
        lt = std::move(l3);
      }
    }
  }
  if (probe) {
    // Only note the sides shared with other regions whose midpoint this
    // region wants; they are decided before any region is solved for real.
    auto want = [&](Run& r, std::int64_t k, bool left, std::int64_t idx) {
      const std::int64_t piece = left ? k - 1 : k;
      if (idx < 0 || !lt.used.size() || !lt.used[static_cast<std::size_t>(idx)]) return;
      if (piece < 0 || static_cast<std::size_t>(piece) >= r.plain.size() || r.plain[static_cast<std::size_t>(piece)])
        return;
      std::uint8_t& st = r.side_mid[static_cast<std::size_t>(k)];
      if (st != 1) ++wants_changed_;
      st = 1;
    };
    if (lt.min_angle >= 0) {
      want(*in_run, left_k, true, region.in_mid);
      want(*out_run, right_k, false, region.out_mid);
    }
    return;
  }
  if (lt.min_angle < 0) fail("no non-obtuse triangulation of the region", where);
  for (const auto& t : lt.triangles) emit(t);
  const auto& bd = region.region.boundary;
  std::size_t prev = bd.size();
  for (std::size_t k = 0; k <= bd.size(); ++k) {
    const std::size_t kk = k % bd.size();
    if (!lt.used[kk]) continue;
    if (prev < bd.size()) {
      const RegionSide s = region.side[prev];
      if (s == RegionSide::out_edge || s == RegionSide::in_edge) {
        std::uint32_t e = s == RegionSide::out_edge ? out_edge : in_edge;
        if (e == UINT32_MAX) {
          const Run& r = s == RegionSide::out_edge ? *out_run : *in_run;
          const double s0 = along(bd[prev].p, r.t), s1 = along(bd[kk].p, r.t);
          e = edge_at(r, std::min(s0, s1), std::max(s0, s1));
        }
        out_.ring_pieces.push_back({bd[prev].p, bd[kk].p, e});
      }
    }
    prev = kk;
    if (k == bd.size()) break;
    const RegionSide s = region.side[kk];
    if (s == RegionSide::staircase ||
        (s == RegionSide::in_column && static_cast<std::int64_t>(kk) != region.in_mid))
      use_stair_point(bd[kk].p, where);
  }
  record(*in_run, left_k, true, region.in_mid >= 0 && lt.used[static_cast<std::size_t>(region.in_mid)]);
  record(*out_run, right_k, false, region.out_mid >= 0 && lt.used[static_cast<std::size_t>(region.out_mid)]);
}

// Cuts a run into its regions: the vertex regions of its two end vertices
// and of its straight vertices, transition regions around the steps of the
// staircase (where the band's cell size changes: the columns on both sides
// of a step), and plain columns.
void RectilinearBand::plan_run(Run& r) {
  const std::size_t m = v_.size(), n = mandatory_.size();
  r.t = t_[r.a];
  r.n = left_normal(r.t);
  r.base = along(v_[r.a], r.n);
  for (std::size_t k = corner_[r.a];; k = (k + 1) % n) {
    r.chain.push_back(k);
    if (k == corner_[r.b] && r.chain.size() > 1) break;
    if (r.chain.size() > n + 1) internal_error("staircase chain does not reach the next corner", v_[r.b]);
  }
  const std::size_t L = r.chain.size() - 1;
  r.items.push_back({0, kind_[r.a] == Kind::reflex ? std::size_t{2} : std::size_t{0}, r.a});
  for (std::size_t i = (r.a + 1) % m; i != r.b; i = (i + 1) % m) {
    // Straight vertex: the two columns around it, from the chain point at
    // least g/2 before it.
    const double sv = along(v_[i], r.t);
    std::size_t j = r.items.back().last;
    while (j < L && s_of(r, j + 1) <= sv) ++j;
    if (j >= L || d_of(r, j) != d_of(r, j + 1)) fail("a straight vertex sits under a staircase step", v_[i]);
    const double g = s_of(r, j + 1) - s_of(r, j);
    if (sv - s_of(r, j) < g / 2) {
      if (j == 0) fail("a straight vertex is too close to a vertex region", v_[i]);
      --j;
    }
    if (j + 2 > L || j < r.items.back().last || d_of(r, j) != d_of(r, j + 2) ||
        s_of(r, j + 2) - s_of(r, j) != 2 * g)
      fail("the staircase over a straight vertex is not two equal steps", v_[i]);
    r.items.push_back({j, j + 2, i});
  }
  if (L < 2 && kind_[r.b] == Kind::reflex) fail("the reflex block does not fit on the staircase", v_[r.b]);
  r.items.push_back({kind_[r.b] == Kind::reflex ? L - 2 : L, L, r.b});
  for (std::size_t q = 0; q + 1 < r.items.size(); ++q)
    if (r.items[q].last > r.items[q + 1].first)
      fail("the vertex regions at the two ends of an edge overlap (edge too short for its band)",
           v_[r.items[q].vertex]);

  r.plain.assign(L, 0);
  r.mid_left.assign(L, 0);
  r.mid_right.assign(L, 0);
  r.side_mid.assign(L + 1, 0);
  std::vector<Item> transitions;
  for (std::size_t q = 0; q + 1 < r.items.size(); ++q) {
    const std::size_t lo = r.items[q].last, hi = r.items[q + 1].first;
    for (std::size_t c = lo; c < hi; ++c) r.plain[c] = s_of(r, c + 1) != s_of(r, c);
    for (std::size_t c = lo; c < hi; ++c) {
      if (s_of(r, c + 1) != s_of(r, c)) continue;
      // A step (one or more vertical pieces c..e). The deeper column beside
      // it (the wider one) takes the step on its side: the transition region.
      std::size_t e = c;
      while (e + 1 < hi && s_of(r, e + 2) == s_of(r, e + 1)) ++e;
      const bool before_deeper = d_of(r, c) > d_of(r, e + 1);
      if ((before_deeper && c == lo) || (!before_deeper && e + 2 > hi)) {
        fail("a change of band size right beside a vertex region", P(r.chain[c]));
      }
      const std::size_t first = before_deeper ? c - 1 : c, last = before_deeper ? e + 1 : e + 2;
      if (!transitions.empty() && transitions.back().last > first)
        transitions.back().last = std::max(transitions.back().last, last);
      else
        transitions.push_back({first, last, SIZE_MAX});
      c = e;
    }
  }
  for (const Item& it : transitions)
    for (std::size_t c = it.first; c < it.last; ++c) r.plain[c] = 0;
  // Keep the items in chain order: end regions first and last.
  std::vector<Item> all;
  std::size_t tq = 0;
  for (const Item& it : r.items) {
    while (tq < transitions.size() && transitions[tq].first < it.first) all.push_back(transitions[tq++]);
    all.push_back(it);
  }
  r.items = std::move(all);
}

void RectilinearBand::turning_region(std::size_t i, Run& in_run, Run& out_run) {
  const std::size_t m = v_.size();
  const std::size_t in = (i + m - 1) % m;
  VertexFrame f;
  f.v = v_[i];
  f.s = P(corner_[i]);
  f.t_in = t_[in];
  f.t_out = t_[i];
  f.g = step(corner_[i]);
  std::vector<RegionVertex> stair;
  if (kind_[i] == Kind::reflex) {
    // The staircase from two steps before the corner to two steps after,
    // reversed (the block walks it against the ring direction).
    const Point n_out = left_normal(f.t_out);
    stair = stair_between(add(f.s, n_out, -2 * f.g), add(f.s, f.t_out, 2 * f.g), f.v);
    std::reverse(stair.begin(), stair.end());
  }
  const bool convex = kind_[i] == Kind::convex;
  const Builder build = [&](SideMidpoint in_side, SideMidpoint out_side) {
    VertexFrame g = f;
    g.in_side = in_side;
    g.out_side = out_side;
    return convex ? convex_vertex_rectangle(g) : reflex_vertex_block(g, stair);
  };
  solve_region(build, f.v, &in_run, static_cast<std::int64_t>(in_run.items.back().first), &out_run,
               static_cast<std::int64_t>(out_run.items.front().last), e_[in], e_[i], true);
}

void RectilinearBand::straight_region(Run& r, const Item& it) {
  VertexFrame f;
  f.v = v_[it.vertex];
  f.t_in = r.t;
  f.t_out = r.t;
  f.g = s_of(r, it.first + 1) - s_of(r, it.first);
  f.s = P(r.chain[it.first]);
  auto stair = stair_between(P(r.chain[it.first]), P(r.chain[it.last]), f.v);
  std::reverse(stair.begin(), stair.end());
  const Builder build = [&](SideMidpoint in_side, SideMidpoint out_side) {
    VertexFrame g = f;
    g.in_side = in_side;
    g.out_side = out_side;
    return straight_vertex_block(g, stair);
  };
  solve_region(build, f.v, &r, static_cast<std::int64_t>(it.first), &r, static_cast<std::int64_t>(it.last),
               UINT32_MAX, UINT32_MAX, true);
}

void RectilinearBand::transition_region(Run& r, const Item& it, bool probe) {
  const Point& top0 = P(r.chain[it.first]);
  const auto stair = stair_between(top0, P(r.chain[it.last]), top0);
  const Builder build = [&](SideMidpoint left, SideMidpoint right) {
    return transition_block(r.t, r.base, stair, left, right);
  };
  // A step as deep as the column is wide needs the midpoint of the column's
  // far side (census); transitions are solved first and take what they need.
  solve_region(build, top0, &r, static_cast<std::int64_t>(it.first), &r, static_cast<std::int64_t>(it.last),
               UINT32_MAX, UINT32_MAX, true, probe);
}

void RectilinearBand::rectangle(const Point& bl, const Point& br, const Point& tr, const Point& tl, bool ml,
                                bool mr) {
  const Point l = mid(bl, tl), rr = mid(br, tr);
  if (ml && mr) {
    emit({l, bl, br});
    emit({l, br, rr});
    emit({l, rr, tr});
    emit({l, tr, tl});
  } else if (ml) {
    emit({bl, br, l});
    emit({l, br, tr});
    emit({l, tr, tl});
  } else if (mr) {
    emit({bl, br, rr});
    emit({bl, rr, tl});
    emit({tl, rr, tr});
  } else {
    emit({bl, br, tr});
    emit({bl, tr, tl});
  }
}

void RectilinearBand::plain_columns(Run& r) {
  for (std::size_t c = 0; c < r.plain.size(); ++c) {
    if (!r.plain[c]) continue;
    const double s0 = s_of(r, c), s1 = s_of(r, c + 1);
    const Point bl = world(r.t, s0, r.base), br = world(r.t, s1, r.base);
    const Point& tl = P(r.chain[c]);
    const Point& tr = P(r.chain[c + 1]);
    use_stair_point(tl, bl);
    use_stair_point(tr, br);
    const bool ml = r.mid_left[c], mr = r.mid_right[c];
    const std::uint32_t e = edge_at(r, s0, s1);
    if ((ml || mr) && d_of(r, c) < s1 - s0) {
      // Shallow column taking a side midpoint: two half columns.
      const StairVertex* tm = top_midpoint(r, c);
      if (tm == nullptr) internal_error("a shallow column was asked for a side midpoint", bl);
      use_stair_point(tm->p, bl);
      const Point bm = world(r.t, (s0 + s1) / 2, r.base);
      rectangle(bl, bm, tm->p, tl, ml, false);
      rectangle(bm, br, tr, tm->p, false, mr);
      out_.ring_pieces.push_back({bl, bm, e});
      out_.ring_pieces.push_back({bm, br, e});
      continue;
    }
    rectangle(bl, br, tr, tl, ml, mr);
    out_.ring_pieces.push_back({bl, br, e});
  }
}

BandResult RectilinearBand::run() {
  read_ring();
  read_staircase();
  match_corners();
  const std::size_t m = v_.size();
  std::vector<std::size_t> turning;
  for (std::size_t i = 0; i < m; ++i)
    if (kind_[i] != Kind::straight) turning.push_back(i);
  std::vector<Run> runs(turning.size());
  for (std::size_t q = 0; q < turning.size(); ++q) {
    runs[q].a = turning[q];
    runs[q].b = turning[(q + 1) % turning.size()];
    plan_run(runs[q]);
  }
  // Probe the transitions until the midpoints they want settle (a midpoint
  // one of them requires can make its neighbour want its other side's),
  // then solve them for real.
  for (int pass = 0; pass < 8; ++pass) {
    wants_changed_ = 0;
    for (Run& r : runs)
      for (const Item& it : r.items)
        if (it.vertex == SIZE_MAX) transition_region(r, it, true);
    if (wants_changed_ == 0) break;
  }
  for (Run& r : runs)
    for (const Item& it : r.items)
      if (it.vertex == SIZE_MAX) transition_region(r, it, false);
  for (std::size_t q = 0; q < runs.size(); ++q) {
    turning_region(runs[q].a, runs[(q + runs.size() - 1) % runs.size()], runs[q]);
    for (const Item& it : runs[q].items)
      if (it.vertex != SIZE_MAX && kind_[it.vertex] == Kind::straight) straight_region(runs[q], it);
  }
  for (Run& r : runs) plain_columns(r);
  for (std::size_t k : mandatory_)
    if (!stair_used_[k]) internal_error("a staircase vertex is not used by the band", stairs_.vertices[k].p);
  return std::move(out_);
}


}  // namespace

BandResult rectilinear_band(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs) {
  RectilinearBand band(tree, ring, stairs);
  return band.run();
}

}  // namespace nicemesh::regions
