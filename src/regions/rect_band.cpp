#include "regions/rect_band.hpp"

#include "geometry/point_key.hpp"
#include "geometry/predicates.hpp"
#include "geometry/triangle_quality.hpp"

#include <algorithm>
#ifdef NICEMESH_RECT_DEBUG
#include <cstdio>
#endif
#include <cmath>
#include <sstream>
#include <string>
#include <unordered_map>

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
Point unit_axis(const Point& a, const Point& b) {
  if (a.x == b.x) return {0, b.y > a.y ? 1.0 : -1.0};
  return {b.x > a.x ? 1.0 : -1.0, 0};
}

std::string fmt(const Point& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

void push(VertexRegion& r, const Point& p, bool optional, RegionSide side) {
  r.region.boundary.push_back(RegionVertex{p, optional});
  r.side.push_back(side);
}

}  // namespace

VertexRegion convex_vertex_rectangle(const VertexFrame& f) {
  const Point a = project(f.v, f.t_out, f.s);  // on the outgoing edge
  const Point b = project(f.v, f.t_in, f.s);   // on the incoming edge
  VertexRegion r;
  push(r, f.v, false, RegionSide::out_edge);
  push(r, mid(f.v, a), true, RegionSide::out_edge);
  push(r, a, false, RegionSide::out_column);
  if (f.out_column_takes_midpoint) push(r, mid(a, f.s), true, RegionSide::out_column);
  push(r, f.s, false, RegionSide::in_column);
  if (f.in_column_takes_midpoint) push(r, mid(f.s, b), true, RegionSide::in_column);
  push(r, b, false, RegionSide::in_edge);
  push(r, mid(b, f.v), true, RegionSide::in_edge);
  r.region.interior_candidates = {mid(f.v, f.s)};
  r.out_end = a;
  r.in_end = b;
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
  if (f.out_column_takes_midpoint) push(r, mid(a, far_out), true, RegionSide::out_column);
  for (std::size_t k = 0; k + 1 < stair.size(); ++k) push(r, stair[k].p, stair[k].optional, RegionSide::staircase);
  push(r, stair.back().p, false, RegionSide::in_column);
  if (f.in_column_takes_midpoint) push(r, mid(far_in, d), true, RegionSide::in_column);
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
  r.out_end = a;
  r.in_end = d;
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
  if (f.out_column_takes_midpoint) push(r, mid(a, far_out), true, RegionSide::out_column);
  for (std::size_t k = 0; k + 1 < stair.size(); ++k) push(r, stair[k].p, stair[k].optional, RegionSide::staircase);
  push(r, far_in, false, RegionSide::in_column);
  if (f.in_column_takes_midpoint) push(r, mid(far_in, d), true, RegionSide::in_column);
  const Point top_mid = mid(far_in, far_out);
  const Point foot = project(f.v, f.t_out, top_mid);
  r.region.interior_candidates = {mid(f.v, top_mid), mid(f.v, far_in), mid(f.v, far_out), mid(foot, top_mid),
                                  mid(mid(d, f.v), mid(far_in, top_mid)), mid(mid(f.v, a), mid(top_mid, far_out))};
  r.out_end = a;
  r.in_end = d;
  return r;
}

namespace {

class RectilinearBand {
 public:
  RectilinearBand(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs)
      : b_(tree.boundary()), ring_(ring), stairs_(stairs) {}

  BandResult run();

 private:
  [[noreturn]] void fail(const std::string& what, const Point& where) const {
    throw MeshingError("boundary band of ring " + std::to_string(ring_) + ": " + what + " near " + fmt(where),
                       where);
  }
  void read_ring();
  void read_staircase();
  void match_corners();
  void plan_edges();
  void vertex_region(std::size_t i);
  void columns(std::size_t i);
  void emit(const std::array<Point, 3>& t);
  void use_stair_point(const Point& p, const Point& where);
  // The staircase corner of a turning vertex.
  const Point& corner(std::size_t i) const { return stairs_.vertices[mandatory_[corner_[i]]].p; }
  // The staircase points between two points of it, in staircase order.
  std::vector<RegionVertex> stair_between(const Point& from, const Point& to, const Point& where);

  const detail::Boundary& b_;
  std::uint32_t ring_;
  const Staircase& stairs_;
  double g_ = 0;
  // Ring: vertices v[i], edges e[i] from v[i] to v[i+1], directions t[i].
  std::vector<Point> v_, t_;
  std::vector<std::uint32_t> e_;
  // Staircase: indices of the mandatory vertices; per ring vertex the
  // position of its corner among them.
  std::vector<std::size_t> mandatory_;
  std::vector<std::size_t> corner_;
  enum class Kind : std::uint8_t { convex, reflex, straight };
  std::vector<Kind> kind_;
  // Per edge: a point of its staircase line (a turning vertex's corner).
  std::vector<Point> stair_ref_;
  // Per straight vertex: the staircase points over its two columns.
  std::vector<Point> top_in_, top_out_;
  std::unordered_map<geometry::PointKey, std::size_t, geometry::PointKeyHash> stair_index_;
  std::vector<std::uint8_t> stair_used_;
  // Per ring vertex: where its region ends on the incoming / outgoing edge.
  std::vector<Point> in_end_, out_end_;
  // Per edge: number of columns, depth, and the side midpoints its first
  // (left) and last (right) column must take for the vertex regions.
  std::vector<std::int64_t> columns_;
  std::vector<double> depth_;
  std::vector<std::uint8_t> mid_first_, mid_last_;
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
  const Point& p0 = sv[mandatory_[0]].p;
  const Point& p1 = sv[mandatory_[1]].p;
  g_ = std::fabs(p1.x - p0.x) + std::fabs(p1.y - p0.y);
  for (std::size_t k = 0; k < mandatory_.size(); ++k) {
    const Point& a = sv[mandatory_[k]].p;
    const Point& c = sv[mandatory_[(k + 1) % mandatory_.size()]].p;
    const bool axis = (a.x == c.x) != (a.y == c.y);
    if (!axis || std::fabs(c.x - a.x) + std::fabs(c.y - a.y) != g_)
      fail("staircase steps are not all one cell size (graded bands are not supported yet)", a);
  }
  stair_used_.assign(sv.size(), 0);
}

void RectilinearBand::match_corners() {
  const auto& sv = stairs_.vertices;
  const std::size_t n = mandatory_.size(), m = v_.size();
  auto dir = [&](std::size_t k) { return unit_axis(sv[mandatory_[k % n]].p, sv[mandatory_[(k + 1) % n]].p); };
  std::vector<std::size_t> corners, turning;
  for (std::size_t k = 0; k < n; ++k)
    if (!(dir(k + n - 1) == dir(k))) corners.push_back(k);
  for (std::size_t i = 0; i < m; ++i)
    if (kind_[i] != Kind::straight) turning.push_back(i);
  const std::size_t mt = turning.size();
  if (corners.size() != mt)
    fail("staircase has " + std::to_string(corners.size()) + " corners for " + std::to_string(mt) +
             " corners of the ring (the band is not the offset ring)",
         v_[0]);
  // Corner c belongs to ring vertex i if it turns the same way and lies at
  // band depths in [g/2, 3g/2) from both edges.
  auto fits = [&](std::size_t i, std::size_t c) {
    const Point& s = sv[mandatory_[corners[c]]].p;
    const Point& tin = t_[(i + m - 1) % m];
    const Point& tout = t_[i];
    if (!(dir(corners[c] + n - 1) == tin) || !(dir(corners[c]) == tout)) return false;
    const double din = along(s, left_normal(tin)) - along(v_[i], left_normal(tin));
    const double dout = along(s, left_normal(tout)) - along(v_[i], left_normal(tout));
    return din >= g_ / 2 && din < 1.5 * g_ && dout >= g_ / 2 && dout < 1.5 * g_;
  };
  corner_.assign(m, 0);
  for (std::size_t c0 = 0; c0 < mt; ++c0) {
    if (!fits(turning[0], c0)) continue;
    bool all = true;
    for (std::size_t q = 1; q < mt && all; ++q) all = fits(turning[q], (c0 + q) % mt);
    if (!all) continue;
    for (std::size_t q = 0; q < mt; ++q) corner_[turning[q]] = corners[(c0 + q) % mt];
    // Every edge's staircase line passes through the corner of the last
    // turning vertex at or before it.
    stair_ref_.resize(m);
    std::size_t last = turning.back();
    for (std::size_t i = 0; i < m; ++i) {
      if (kind_[i] != Kind::straight) last = i;
      stair_ref_[i] = corner(last);
    }
    return;
  }
  fail("staircase corners do not match the ring's vertices at band depths in [g/2, 3g/2)", v_[0]);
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
    if (out.size() > 16) fail("a vertex region does not fit on the staircase (edge too short)", where);
  }
  return out;
}

void RectilinearBand::plan_edges() {
  const std::size_t m = v_.size();
  in_end_.resize(m);
  out_end_.resize(m);
  top_in_.resize(m);
  top_out_.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    const Point& tin = t_[(i + m - 1) % m];
    if (kind_[i] == Kind::convex) {
      out_end_[i] = project(v_[i], t_[i], corner(i));
      in_end_[i] = project(v_[i], tin, corner(i));
    } else if (kind_[i] == Kind::reflex) {
      out_end_[i] = project(v_[i], t_[i], add(corner(i), t_[i], 2 * g_));
      in_end_[i] = project(v_[i], tin, add(corner(i), left_normal(t_[i]), -2 * g_));
    } else {
      // Two columns around the vertex: from the grid line at least g/2
      // before it to the one 2g further on.
      const Point& ref = stair_ref_[i];
      const double k = std::floor((along(v_[i], t_[i]) - along(ref, t_[i]) - g_ / 2) / g_);
      top_in_[i] = add(ref, t_[i], k * g_);
      top_out_[i] = add(top_in_[i], t_[i], 2 * g_);
      in_end_[i] = project(v_[i], t_[i], top_in_[i]);
      out_end_[i] = project(v_[i], t_[i], top_out_[i]);
    }
  }
  columns_.resize(m);
  depth_.resize(m);
  mid_first_.assign(m, 0);
  mid_last_.assign(m, 0);
  for (std::size_t i = 0; i < m; ++i) {
    const double len = along(in_end_[(i + 1) % m], t_[i]) - along(out_end_[i], t_[i]);
    const double k = len / g_;
    if (k < 0 || k != std::floor(k))
      fail("the vertex regions at the two ends of an edge overlap (edge too short for its band)", v_[i]);
    columns_[i] = static_cast<std::int64_t>(k);
    depth_[i] = along(stair_ref_[i], left_normal(t_[i])) - along(v_[i], left_normal(t_[i]));
  }
}

void RectilinearBand::use_stair_point(const Point& p, const Point& where) {
  auto it = stair_index_.find(geometry::key_of(p));
  if (it == stair_index_.end()) fail("internal: a band point is not on the staircase", where);
  stair_used_[it->second] = 1;
  const StairVertex& s = stairs_.vertices[it->second];
  if (s.optional) out_.used_midpoints.push_back({static_cast<std::uint32_t>(s.owner), s.owner_side});
}

void RectilinearBand::emit(const std::array<Point, 3>& t) {
  const double q = geometry::nice_min_angle(t[0], t[1], t[2]);
  if (q < 0) fail("internal: a band template made an obtuse or inverted triangle", t[0]);
  out_.min_angle_deg = std::min(out_.min_angle_deg, q);
  out_.triangles.push_back(t);
}

void RectilinearBand::vertex_region(std::size_t i) {
  const std::size_t m = v_.size();
  const std::size_t in = (i + m - 1) % m;
  VertexFrame f;
  f.v = v_[i];
  f.s = kind_[i] == Kind::straight ? top_in_[i] : corner(i);
  f.t_in = t_[in];
  f.t_out = t_[i];
  f.g = g_;
  // Columns of depth >= g take one side midpoint (atan(d / 2g) >= 26.57).
  f.in_column_takes_midpoint = columns_[in] > 0 && depth_[in] >= g_;
  f.out_column_takes_midpoint = columns_[i] > 0 && depth_[i] >= g_;
  VertexRegion r;
  if (kind_[i] == Kind::convex) {
    r = convex_vertex_rectangle(f);
  } else if (kind_[i] == Kind::reflex) {
    // The staircase from two steps before the corner to two steps after,
    // reversed (the block walks it against the ring direction).
    const Point n_out = left_normal(f.t_out);
    auto stair = stair_between(add(f.s, n_out, -2 * g_), add(f.s, f.t_out, 2 * g_), f.v);
    std::reverse(stair.begin(), stair.end());
    r = reflex_vertex_block(f, stair);
  } else {
    auto stair = stair_between(top_in_[i], top_out_[i], f.v);
    std::reverse(stair.begin(), stair.end());
    r = straight_vertex_block(f, stair);
  }
  const LocalTriangulation lt = triangulate_local_region(r.region, kVertexRegionGoodEnough);
  if (lt.min_angle < 0) fail("no non-obtuse triangulation of the vertex region", f.v);
#ifdef NICEMESH_RECT_DEBUG
  if (lt.min_angle < 25)
    std::fprintf(stderr, "region kind %d at (%.17g, %.17g) g=%g s=(%.17g, %.17g) min %.2f takes in %d out %d\n",
                 static_cast<int>(kind_[i]), f.v.x, f.v.y, g_, f.s.x, f.s.y, lt.min_angle,
                 f.in_column_takes_midpoint, f.out_column_takes_midpoint);
#endif
  for (const auto& t : lt.triangles) emit(t);
  const auto& bd = r.region.boundary;
  std::size_t prev = bd.size();
  for (std::size_t k = 0; k <= bd.size(); ++k) {
    const std::size_t kk = k % bd.size();
    if (!lt.used[kk]) continue;
    if (prev < bd.size()) {
      const RegionSide s = r.side[prev];
      if (s == RegionSide::out_edge) out_.ring_pieces.push_back({bd[prev].p, bd[kk].p, e_[i]});
      if (s == RegionSide::in_edge) out_.ring_pieces.push_back({bd[prev].p, bd[kk].p, e_[in]});
    }
    prev = kk;
    if (k == bd.size()) break;
    const RegionSide s = r.side[kk];
    if (s == RegionSide::staircase || (s == RegionSide::in_column && !bd[kk].optional))
      use_stair_point(bd[kk].p, f.v);
    if (bd[kk].optional && s == RegionSide::out_column) mid_first_[i] = 1;
    if (bd[kk].optional && s == RegionSide::in_column) mid_last_[in] = 1;
  }
}

void RectilinearBand::columns(std::size_t i) {
  const Point& t = t_[i];
  const Point& s = stair_ref_[i];
  for (std::int64_t j = 0; j < columns_[i]; ++j) {
    const Point bl = add(out_end_[i], t, static_cast<double>(j) * g_);
    const Point br = add(out_end_[i], t, static_cast<double>(j + 1) * g_);
    const Point tl = project(s, t, bl), tr = project(s, t, br);
    use_stair_point(tl, bl);
    use_stair_point(tr, br);
    const bool ml = j == 0 && mid_first_[i], mr = j + 1 == columns_[i] && mid_last_[i];
    const Point l = mid(bl, tl), r = mid(br, tr);
    // Right triangles with legs g and d (or d/2): see the header.
    if (ml && mr) {
      emit({l, bl, br});
      emit({l, br, r});
      emit({l, r, tr});
      emit({l, tr, tl});
    } else if (ml) {
      emit({bl, br, l});
      emit({l, br, tr});
      emit({l, tr, tl});
    } else if (mr) {
      emit({bl, br, r});
      emit({bl, r, tl});
      emit({tl, r, tr});
    } else {
      emit({bl, br, tr});
      emit({bl, tr, tl});
    }
    out_.ring_pieces.push_back({bl, br, e_[i]});
  }
}

BandResult RectilinearBand::run() {
  out_.min_angle_deg = 180;
  read_ring();
  read_staircase();
  match_corners();
  plan_edges();
  for (std::size_t i = 0; i < v_.size(); ++i) vertex_region(i);
  for (std::size_t i = 0; i < v_.size(); ++i) columns(i);
  for (std::size_t k : mandatory_)
    if (!stair_used_[k]) fail("internal: a staircase vertex is not used by the band", stairs_.vertices[k].p);
  return std::move(out_);
}

}  // namespace

BandResult rectilinear_band(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs) {
  RectilinearBand band(tree, ring, stairs);
  return band.run();
}

}  // namespace nicemesh::regions
