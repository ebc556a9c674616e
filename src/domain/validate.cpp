// Input validation: exact, near-linear (uniform grid of segment buckets).
//
// Two kinds of input arrive here. Ring input (Domain::ring_of_segment filled
// by from_rings) says which ring every segment belongs to: ring 0 is the
// outer boundary, every further ring a hole. PSLG input (Triangle, JIGSAW,
// CDT) is just points and segments: the loops are recovered by walking the
// degree-2 graph and classified by nesting or by hole seeds.
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numeric>
#include <string>

#include "domain/valid_domain.hpp"
#include "geometry/format.hpp"
#include "geometry/predicates.hpp"

namespace nicemesh::detail {
namespace {

using geometry::orient2d;
using geometry::SegmentRelation;

// Coordinates in messages: the shortest text that reads back exactly.
using geometry::format_point;

std::string list_of(const std::vector<std::uint32_t>& items, std::size_t max_items = 10) {
  std::string out;
  for (std::size_t k = 0; k < items.size() && k < max_items; ++k) {
    if (k) out += ", ";
    out += std::to_string(items[k]);
  }
  if (items.size() > max_items) out += ", ...";
  return out;
}

// A segment after merging coincident points: endpoints are canonical vertex
// ids (the smallest input index of each group of equal points).
struct Edge {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  std::uint32_t input = 0;  // index into Domain::segments
  int marker = 0;
  std::uint32_t ring = 0;  // ring input: ring of the segment
  std::uint32_t loop = 0;  // loop it ends up in
};

// A closed loop: edge k joins verts[k] and verts[k+1] (cyclically).
struct Loop {
  std::vector<std::uint32_t> verts;
  std::vector<std::uint32_t> edges;
};

// Uniform grid over the bounding box; each cell lists the edges that may
// pass through it (a conservative superset).
class Grid {
 public:
  Grid(const std::vector<Point>& points, const std::vector<Edge>& edges,
       const std::vector<std::uint32_t>& used) {
    double min_x = INFINITY, min_y = INFINITY, max_x = -INFINITY, max_y = -INFINITY;
    for (std::uint32_t v : used) {
      min_x = std::min(min_x, points[v].x);
      max_x = std::max(max_x, points[v].x);
      min_y = std::min(min_y, points[v].y);
      max_y = std::max(max_y, points[v].y);
    }
    if (used.empty()) min_x = min_y = max_x = max_y = 0;
    x0_ = min_x;
    y0_ = min_y;
    const double w = max_x - min_x, h = max_y - min_y;
    const double cells = std::max<double>(1, static_cast<double>(edges.size()));
    if (w > 0 && h > 0 && std::isfinite(w) && std::isfinite(h)) {
      nx_ = static_cast<int>(std::clamp(std::sqrt(cells * w / h), 1.0, 2048.0));
      ny_ = static_cast<int>(std::clamp(std::sqrt(cells * h / w), 1.0, 2048.0));
    } else if (w > 0 && std::isfinite(w)) {
      nx_ = static_cast<int>(std::clamp(cells, 1.0, 4096.0));
    } else if (h > 0 && std::isfinite(h)) {
      ny_ = static_cast<int>(std::clamp(cells, 1.0, 4096.0));
    }
    inv_w_ = (w > 0 && std::isfinite(w)) ? nx_ / w : 0;
    inv_h_ = (h > 0 && std::isfinite(h)) ? ny_ / h : 0;

    std::vector<std::pair<std::uint32_t, std::uint32_t>> entries;  // (cell, edge)
    entries.reserve(edges.size() * 2);
    for (std::uint32_t e = 0; e < edges.size(); ++e) {
      visit_cells(points[edges[e].a], points[edges[e].b],
                  [&](int c, int r) { entries.emplace_back(static_cast<std::uint32_t>(r * nx_ + c), e); });
    }
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (const auto& [cell, e] : entries) ++start_[cell + 1];
    for (std::size_t k = 1; k < start_.size(); ++k) start_[k] += start_[k - 1];
    items_.resize(entries.size());
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    for (const auto& [cell, e] : entries) items_[fill[cell]++] = e;
    stamp_.assign(edges.size(), 0);
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int col(double x) const { return clamp_index((x - x0_) * inv_w_, nx_); }
  int row(double y) const { return clamp_index((y - y0_) * inv_h_, ny_); }

  template <typename F>
  void for_each_in_cell(int c, int r, F&& f) const {
    const std::size_t cell = static_cast<std::size_t>(r) * nx_ + c;
    for (std::uint32_t k = start_[cell]; k < start_[cell + 1]; ++k) f(items_[k]);
  }

  // Each edge whose cells meet the horizontal ray from p to +x, once.
  template <typename F>
  void for_each_right_of(const Point& p, F&& f) {
    ++query_;
    const int r = row(p.y);
    for (int c = col(p.x); c < nx_; ++c) {
      for_each_in_cell(c, r, [&](std::uint32_t e) {
        if (stamp_[e] == query_) return;
        stamp_[e] = query_;
        f(e);
      });
    }
  }

 private:
  static int clamp_index(double t, int n) {
    if (!(t > 0)) return 0;
    if (t >= n) return n - 1;
    return static_cast<int>(t);
  }

  // Calls f(col, row) for every cell the segment a-b may touch. Long
  // diagonal segments are limited per row to the columns near the line (one
  // cell of slack either side absorbs the rounding of the interpolation).
  template <typename F>
  void visit_cells(const Point& a, const Point& b, F&& f) const {
    const int c0 = col(std::min(a.x, b.x)), c1 = col(std::max(a.x, b.x));
    const int r0 = row(std::min(a.y, b.y)), r1 = row(std::max(a.y, b.y));
    if (static_cast<long long>(c1 - c0 + 1) * (r1 - r0 + 1) <= 16 || r0 == r1 || c0 == c1) {
      for (int r = r0; r <= r1; ++r)
        for (int c = c0; c <= c1; ++c) f(c, r);
      return;
    }
    const double lo_y = std::min(a.y, b.y), hi_y = std::max(a.y, b.y);
    for (int r = r0; r <= r1; ++r) {
      const double band_lo = std::max(lo_y, y0_ + r / inv_h_);
      const double band_hi = std::min(hi_y, y0_ + (r + 1) / inv_h_);
      const double xa = a.x + (band_lo - a.y) * (b.x - a.x) / (b.y - a.y);
      const double xb = a.x + (band_hi - a.y) * (b.x - a.x) / (b.y - a.y);
      int from = c0, to = c1;
      if (std::isfinite(xa) && std::isfinite(xb)) {
        from = std::max(c0, col(std::min(xa, xb)) - 1);
        to = std::min(c1, col(std::max(xa, xb)) + 1);
      }
      for (int c = from; c <= to; ++c) f(c, r);
    }
  }

  double x0_ = 0, y0_ = 0, inv_w_ = 0, inv_h_ = 0;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t query_ = 0;
};

class Validator {
 public:
  explicit Validator(const Domain& domain) : in_(domain), ring_mode_(!domain.ring_of_segment.empty()) {}

  ValidDomain run() {
    check_numbers();
    merge_points();
    build_edges();
    if (ring_mode_) {
      build_ring_loops();
      check_ring_isolated();
    } else {
      count_degrees();
    }
    grid_ = std::make_unique<Grid>(in_.points, edges_, used_vertices());
    check_intersections();
    if (!ring_mode_) {
      check_pslg_degrees();
      walk_loops();
    }
    classify();
    return assemble();
  }

 private:
  // --- messages ------------------------------------------------------------
  std::string vtx(std::uint32_t v) const { return "vertex " + std::to_string(v) + " " + format_point(in_.points[v]); }
  // The refusal of `count` interior points that lie on no `what` (ring or
  // segment), naming the first.
  UnsupportedError points_on_nothing(std::size_t count, const char* what, std::uint32_t first) const {
    return UnsupportedError(
        std::to_string(count) + " point" + (count > 1 ? "s lie" : " lies") + " on no " + what +
        " (the first is " + vtx(first) +
        "); interior points not supported yet (the CLI's --boundary-only leaves them out)");
  }
  std::string seg(const Edge& e) const {
    std::string s = "segment " + std::to_string(e.input) + " (" + vtx(e.a) + " - " + vtx(e.b) + ")";
    if (ring_mode_) s += " of ring " + std::to_string(e.ring);
    return s;
  }
  std::string loop_name(std::uint32_t l) const {
    if (ring_mode_) return "ring " + std::to_string(l);
    return "the loop of " + std::to_string(loops_[l].edges.size()) + " segments through " +
           vtx(loops_[l].verts[0]);
  }

  // --- steps ---------------------------------------------------------------
  void check_numbers() {
    const std::size_t n = in_.points.size();
    for (std::uint32_t i = 0; i < n; ++i) {
      const Point& p = in_.points[i];
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        throw InputError("vertex " + std::to_string(i) + " has a non-finite coordinate " + format_point(p) +
                             " (NaN and infinity are not allowed)",
                         {i}, {p});
      }
    }
    for (std::uint32_t s = 0; s < in_.segments.size(); ++s) {
      const Segment& g = in_.segments[s];
      if (g.a >= n || g.b >= n) {
        throw InputError("segment " + std::to_string(s) + " refers to vertex " +
                             std::to_string(std::max(g.a, g.b)) + ", but there are only " +
                             std::to_string(n) + " vertices",
                         {s});
      }
    }
    if (ring_mode_ && in_.ring_of_segment.size() != in_.segments.size()) {
      throw InputError("ring_of_segment has " + std::to_string(in_.ring_of_segment.size()) + " entries for " +
                       std::to_string(in_.segments.size()) + " segments");
    }
  }

  // Exactly coincident points get one canonical id: the smallest input index.
  void merge_points() {
    const std::size_t n = in_.points.size();
    std::vector<std::uint32_t> order(n);
    std::iota(order.begin(), order.end(), 0);
    const auto& p = in_.points;
    std::sort(order.begin(), order.end(), [&](std::uint32_t u, std::uint32_t v) {
      if (p[u].x != p[v].x) return p[u].x < p[v].x;
      if (p[u].y != p[v].y) return p[u].y < p[v].y;
      return u < v;
    });
    canon_.assign(n, 0);
    std::uint32_t merged = 0, example_dup = 0, example_of = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t v = order[k];
      if (k > 0 && p[order[k - 1]] == p[v]) {
        canon_[v] = canon_[order[k - 1]];
        if (merged++ == 0) {
          example_dup = v;
          example_of = canon_[v];
        }
      } else {
        canon_[v] = v;
      }
    }
    // Ring input reports duplicates as dropped ring vertices (or rejects them
    // as touching), so only PSLG input gets this warning.
    if (merged > 0 && !ring_mode_) {
      warnings_.push_back("merged " + std::to_string(merged) + " exactly coincident points (e.g. vertex " +
                          std::to_string(example_dup) + " = " + vtx(example_of) + ")");
    }
  }

  void build_edges() {
    std::uint32_t dropped = 0, closing = 0;
    std::uint32_t example = 0;
    for (std::uint32_t s = 0; s < in_.segments.size(); ++s) {
      const Segment& g = in_.segments[s];
      Edge e{canon_[g.a], canon_[g.b], s, g.marker, ring_mode_ ? in_.ring_of_segment[s] : 0, 0};
      if (e.a == e.b) {
        const bool is_closing =
            ring_mode_ && (s + 1 == in_.segments.size() || in_.ring_of_segment[s + 1] != e.ring);
        if (is_closing) {
          ++closing;
        } else if (dropped++ == 0) {
          example = s;
        }
        continue;
      }
      edges_.push_back(e);
    }
    if (closing > 0) {
      warnings_.push_back("dropped the repeated closing vertex of " + std::to_string(closing) + " ring" +
                          (closing > 1 ? "s" : ""));
    }
    if (dropped > 0) {
      const Segment& g = in_.segments[example];
      warnings_.push_back(
          "dropped " + std::to_string(dropped) + " zero-length segment" + (dropped > 1 ? "s" : "") +
          (ring_mode_ ? " between duplicate consecutive vertices" : " (coincident endpoints)") +
          " (e.g. segment " + std::to_string(example) + ": vertex " + std::to_string(g.a) + " = vertex " +
          std::to_string(g.b) + " " + format_point(in_.points[g.a]) + ")");
    }
    if (!ring_mode_) {
      // Exact duplicate segments (same two endpoints, either direction).
      std::vector<std::uint32_t> order(edges_.size());
      std::iota(order.begin(), order.end(), 0);
      auto key = [&](std::uint32_t k) {
        return std::pair(std::min(edges_[k].a, edges_[k].b), std::max(edges_[k].a, edges_[k].b));
      };
      std::sort(order.begin(), order.end(),
                [&](std::uint32_t u, std::uint32_t v) { return key(u) != key(v) ? key(u) < key(v) : u < v; });
      std::vector<bool> keep(edges_.size(), true);
      std::uint32_t duplicates = 0, dup_example = 0, dup_of = 0;
      for (std::size_t k = 1; k < order.size(); ++k) {
        if (key(order[k]) == key(order[k - 1])) {
          keep[order[k]] = false;
          if (duplicates++ == 0) {
            dup_example = edges_[order[k]].input;
            dup_of = edges_[order[k - 1]].input;
          }
        }
      }
      if (duplicates > 0) {
        std::vector<Edge> kept;
        for (std::size_t k = 0; k < edges_.size(); ++k)
          if (keep[k]) kept.push_back(edges_[k]);
        edges_ = std::move(kept);
        warnings_.push_back("merged " + std::to_string(duplicates) + " duplicate segment" +
                            (duplicates > 1 ? "s" : "") + " (e.g. segment " + std::to_string(dup_example) +
                            " = segment " + std::to_string(dup_of) + ")");
      }
    }
    if (edges_.empty()) {
      throw InputError(in_.segments.empty() ? "no boundary: a point set has no domain; give segments"
                                            : "no boundary: every segment has zero length");
    }
  }

  // Ring input: each ring's edges in order must form a closed chain of at
  // least 3 distinct vertices that no other ring (and no other part of the
  // same ring) visits.
  void build_ring_loops() {
    std::uint32_t num_rings = 0;
    for (std::uint32_t r : in_.ring_of_segment) num_rings = std::max(num_rings, r + 1);
    std::vector<std::vector<std::uint32_t>> ring_edges(num_rings);
    for (std::uint32_t k = 0; k < edges_.size(); ++k) ring_edges[edges_[k].ring].push_back(k);
    loops_.resize(num_rings);
    owner_ring_.assign(in_.points.size(), kNone);
    for (std::uint32_t r = 0; r < num_rings; ++r) {
      Loop& loop = loops_[r];
      loop.edges = ring_edges[r];
      for (std::size_t k = 0; k < loop.edges.size(); ++k) {
        const Edge& e = edges_[loop.edges[k]];
        const Edge& next = edges_[loop.edges[(k + 1) % loop.edges.size()]];
        if (e.b != next.a) {
          throw InputError("ring " + std::to_string(r) + " is not a closed chain: segment " +
                               std::to_string(e.input) + " ends at " + vtx(e.b) + " but the next segment " +
                               std::to_string(next.input) + " starts at " + vtx(next.a),
                           {e.input, next.input});
        }
        loop.verts.push_back(e.a);
        edges_[loop.edges[k]].loop = r;
      }
      if (loop.verts.size() < 3) {
        std::vector<std::uint32_t> original;
        std::vector<Point> where;
        for (std::uint32_t s = 0; s < in_.segments.size(); ++s) {
          if (in_.ring_of_segment[s] == r) {
            original.push_back(in_.segments[s].a);
            where.push_back(in_.points[in_.segments[s].a]);
          }
        }
        std::vector<std::uint32_t> distinct;
        for (std::uint32_t v : original)
          if (std::find(distinct.begin(), distinct.end(), canon_[v]) == distinct.end())
            distinct.push_back(canon_[v]);
        std::string names;
        for (std::size_t k = 0; k < distinct.size(); ++k) names += (k ? ", " : "") + vtx(distinct[k]);
        throw InputError("ring " + std::to_string(r) + " has fewer than 3 distinct vertices (" +
                             std::to_string(distinct.size()) + ": " + names + ")",
                         original, where);
      }
      for (std::size_t k = 0; k < loop.verts.size(); ++k) {
        const std::uint32_t v = loop.verts[k];
        if (owner_ring_[v] == kNone) {
          owner_ring_[v] = r;
          continue;
        }
        // The input index of this visit (v is the first copy of the point).
        const std::uint32_t copy = in_.segments[edges_[loop.edges[k]].input].a;
        const std::string again = copy == v ? "" : " (again as vertex " + std::to_string(copy) + ")";
        const std::uint32_t other = owner_ring_[v];
        if (other == r) {
          throw InputError("ring " + std::to_string(r) + " touches itself: " + vtx(v) + " is visited twice" +
                               again + " (a repeated non-consecutive vertex)",
                           {v, copy}, {in_.points[v]});
        }
        throw InputError("rings " + std::to_string(other) + " and " + std::to_string(r) +
                             " touch: they share " + vtx(v) + again,
                         {v, copy}, {in_.points[v]});
      }
      // All vertices collinear: zero area.
      const Point& p0 = in_.points[loop.verts[0]];
      const Point& p1 = in_.points[loop.verts[1]];
      const bool flat = std::all_of(loop.verts.begin() + 2, loop.verts.end(),
                                    [&](std::uint32_t v) { return orient2d(p0, p1, in_.points[v]) == 0; });
      if (flat) {
        throw InputError("ring " + std::to_string(r) + " has zero area: all its " +
                             std::to_string(loop.verts.size()) + " vertices are collinear (from " +
                             vtx(loop.verts[0]) + ")",
                         {loop.verts[0]}, {p0});
      }
    }
  }

  // Points that no ring visits (only possible in a hand-made Domain).
  void check_ring_isolated() const {
    std::uint32_t count = 0, first = 0;
    for (std::uint32_t v = 0; v < in_.points.size(); ++v) {
      if (canon_[v] == v && owner_ring_[v] == kNone && count++ == 0) first = v;
    }
    if (count > 0) {
      throw points_on_nothing(count, "ring", first);
    }
  }

  void count_degrees() {
    degree_.assign(in_.points.size(), 0);
    for (const Edge& e : edges_) {
      ++degree_[e.a];
      ++degree_[e.b];
    }
  }

  std::vector<std::uint32_t> used_vertices() const {
    std::vector<std::uint32_t> used;
    for (std::uint32_t v = 0; v < in_.points.size(); ++v)
      if (canon_[v] == v) used.push_back(v);
    return used;
  }

  // Any two segments may only meet at a shared endpoint, and must not be
  // collinear-overlapping there.
  void check_intersections() {
    for (int r = 0; r < grid_->ny(); ++r) {
      for (int c = 0; c < grid_->nx(); ++c) {
        cell_.clear();
        grid_->for_each_in_cell(c, r, [&](std::uint32_t e) { cell_.push_back(e); });
        for (std::size_t i = 0; i < cell_.size(); ++i)
          for (std::size_t j = i + 1; j < cell_.size(); ++j) check_pair(edges_[cell_[i]], edges_[cell_[j]]);
      }
    }
    if (!ring_mode_) {
      // Isolated points on a segment: the segment passes through a vertex it
      // does not stop at.
      for (std::uint32_t v : used_vertices()) {
        if (degree_[v] != 0) continue;
        const Point& p = in_.points[v];
        grid_->for_each_in_cell(grid_->col(p.x), grid_->row(p.y), [&](std::uint32_t k) {
          const Edge& e = edges_[k];
          if (geometry::on_segment(p, in_.points[e.a], in_.points[e.b])) {
            throw InputError(
                vtx(v) + " lies on " + seg(e) + " but is not one of its endpoints (a T-junction)",
                {v, e.input}, {p});
          }
        });
      }
    }
  }

  // Ring input names the ring(s): "ring 2 self-intersects: " or
  // "rings 0 and 3 touch: "; PSLG input has no rings to name.
  std::string ring_prefix(const Edge& e, const Edge& f, const char* verb) const {
    if (!ring_mode_) return "";
    if (e.ring == f.ring) return "ring " + std::to_string(e.ring) + " self-intersects: ";
    return "rings " + std::to_string(std::min(e.ring, f.ring)) + " and " +
           std::to_string(std::max(e.ring, f.ring)) + " " + verb + ": ";
  }

  void check_pair(const Edge& e, const Edge& f) {
    const int shared = (e.a == f.a || e.a == f.b) + (e.b == f.a || e.b == f.b);
    const Point &a = in_.points[e.a], &b = in_.points[e.b], &c = in_.points[f.a], &d = in_.points[f.b];
    const SegmentRelation rel = geometry::segment_relation(a, b, c, d);
    const std::vector<std::uint32_t> ids{e.input, f.input};
    if (shared >= 1) {
      if (rel == SegmentRelation::overlap) {
        const std::string what = ring_prefix(e, f, "overlap");
        throw InputError(what + "overlapping collinear segments: " + seg(e) + " and " + seg(f) +
                             " run along each other (a spike or doubled edge)",
                         ids, {a, b, c, d});
      }
      return;
    }
    if (rel == SegmentRelation::disjoint) return;
    const std::string prefix = ring_prefix(e, f,
                                           rel == SegmentRelation::cross   ? "cross"
                                           : rel == SegmentRelation::touch ? "touch"
                                                                           : "overlap");
    if (rel == SegmentRelation::cross) {
      // Where, approximately (for the message only).
      const double den = (b.x - a.x) * (d.y - c.y) - (b.y - a.y) * (d.x - c.x);
      const double t = ((c.x - a.x) * (d.y - c.y) - (c.y - a.y) * (d.x - c.x)) / den;
      const Point at{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      throw InputError(prefix + seg(e) + " and " + seg(f) + " cross near " + format_point(at), ids, {a, b, c, d, at});
    }
    if (rel == SegmentRelation::touch) {
      // An endpoint of one lies in the interior of the other (a T-junction).
      std::uint32_t v = e.a;
      const Edge* on = &f;
      if (geometry::on_segment(b, c, d)) {
        v = e.b;
      } else if (geometry::on_segment(c, a, b)) {
        v = f.a;
        on = &e;
      } else if (geometry::on_segment(d, a, b)) {
        v = f.b;
        on = &e;
      }
      throw InputError(
          prefix + vtx(v) + " lies on " + seg(*on) + " (the boundary touches itself, a T-junction)",
          {v, on->input}, {in_.points[v]});
    }
    throw InputError(prefix + "overlapping collinear segments: " + seg(e) + " and " + seg(f) + " overlap",
                     ids, {a, b, c, d});
  }

  void check_pslg_degrees() {
    // Dangling ends first: they make the input wrong, not just unsupported.
    for (const Edge& e : edges_) {
      for (std::uint32_t v : {e.a, e.b}) {
        if (degree_[v] == 1) {
          throw InputError(
              seg(e) + " has an open end at " + vtx(v) + " (dangling segment; the boundary must be closed)",
              {e.input, v}, {in_.points[v]});
        }
      }
    }
    for (const Edge& e : edges_) {
      for (std::uint32_t v : {e.a, e.b}) {
        if (degree_[v] > 2) {
          std::vector<std::uint32_t> at;
          for (const Edge& f : edges_)
            if (f.a == v || f.b == v) at.push_back(f.input);
          throw UnsupportedError(
              vtx(v) + " is shared by " + std::to_string(degree_[v]) + " segments (" + list_of(at) +
              "); interior segments are not supported yet (every vertex must have exactly 2)");
        }
      }
    }
    std::vector<std::uint32_t> isolated;
    for (std::uint32_t v : used_vertices())
      if (degree_[v] == 0) isolated.push_back(v);
    if (!isolated.empty()) {
      throw points_on_nothing(isolated.size(), "segment", isolated.front());
    }
  }

  // Every vertex has degree 2 now: the segments form disjoint simple loops.
  void walk_loops() {
    std::vector<std::array<std::uint32_t, 2>> incident(in_.points.size(), {kNone, kNone});
    for (std::uint32_t k = 0; k < edges_.size(); ++k) {
      for (std::uint32_t v : {edges_[k].a, edges_[k].b})
        (incident[v][0] == kNone ? incident[v][0] : incident[v][1]) = k;
    }
    std::vector<bool> seen(edges_.size(), false);
    for (std::uint32_t start = 0; start < edges_.size(); ++start) {
      if (seen[start]) continue;
      Loop loop;
      const auto id = static_cast<std::uint32_t>(loops_.size());
      std::uint32_t k = start;
      std::uint32_t v = edges_[start].a;
      while (!seen[k]) {
        seen[k] = true;
        edges_[k].loop = id;
        loop.verts.push_back(v);
        loop.edges.push_back(k);
        v = edges_[k].a == v ? edges_[k].b : edges_[k].a;
        k = incident[v][0] == k ? incident[v][1] : incident[v][0];
      }
      loops_.push_back(std::move(loop));
    }
  }

  // +1 if the loop runs counter-clockwise. At the lexicographically smallest
  // vertex the loop is convex, so the turn there is the orientation (it is
  // never 0: that would be a collinear overlap, rejected above).
  int orientation(const Loop& loop) const {
    const auto& p = in_.points;
    std::size_t m = 0;
    for (std::size_t k = 1; k < loop.verts.size(); ++k) {
      const Point &q = p[loop.verts[k]], &best = p[loop.verts[m]];
      if (q.x < best.x || (q.x == best.x && q.y < best.y)) m = k;
    }
    const std::size_t n = loop.verts.size();
    return orient2d(p[loop.verts[(m + n - 1) % n]], p[loop.verts[m]], p[loop.verts[(m + 1) % n]]);
  }

  // The loops (other than `skip`) that contain p strictly, by the parity of
  // crossings of the ray from p to +x (half-open rule at vertices, exact).
  std::vector<std::uint32_t> containers(const Point& p, std::uint32_t skip) {
    crossings_.resize(loops_.size(), 0);
    std::vector<std::uint32_t> touched;
    grid_->for_each_right_of(p, [&](std::uint32_t k) {
      const Edge& e = edges_[k];
      if (e.loop == skip) return;
      const Point &a = in_.points[e.a], &b = in_.points[e.b];
      if ((a.y > p.y) == (b.y > p.y)) return;
      const int o = orient2d(a, b, p);
      if (o == 0) return;  // p on the segment: excluded by the callers
      const bool right = (b.y > a.y) ? o > 0 : o < 0;
      if (!right) return;
      if (crossings_[e.loop]++ == 0) touched.push_back(e.loop);
    });
    std::vector<std::uint32_t> inside;
    for (std::uint32_t l : touched) {
      if (crossings_[l] % 2 == 1) inside.push_back(l);
      crossings_[l] = 0;
    }
    std::sort(inside.begin(), inside.end());
    return inside;
  }

  void classify() {
    const auto num_loops = static_cast<std::uint32_t>(loops_.size());
    hole_.assign(num_loops, false);
    parent_.assign(num_loops, -1);
    std::vector<std::vector<std::uint32_t>> inside(num_loops);
    for (std::uint32_t l = 0; l < num_loops; ++l) inside[l] = containers(in_.points[loops_[l].verts[0]], l);

    if (ring_mode_) {
      for (std::uint32_t l = 1; l < num_loops; ++l) {
        const Point& p = in_.points[loops_[l].verts[0]];
        if (std::find(inside[l].begin(), inside[l].end(), 0) == inside[l].end()) {
          throw InputError("hole ring " + std::to_string(l) + " is not inside the outer ring 0 (its " +
                               vtx(loops_[l].verts[0]) + " lies outside)",
                           {l, loops_[l].verts[0]}, {p});
        }
        for (std::uint32_t other : inside[l]) {
          if (other != 0) {
            throw InputError("hole ring " + std::to_string(l) + " lies inside hole ring " +
                                 std::to_string(other) + " (its " + vtx(loops_[l].verts[0]) +
                                 " is inside; holes must not nest)",
                             {l, other}, {p});
          }
        }
        hole_[l] = true;
        parent_[l] = 0;
      }
      return;
    }

    std::vector<std::size_t> depth(num_loops);
    for (std::uint32_t l = 0; l < num_loops; ++l) depth[l] = inside[l].size();
    std::vector<int> parent_loop(num_loops, -1);
    for (std::uint32_t l = 0; l < num_loops; ++l) {
      for (std::uint32_t c : inside[l])
        if (parent_loop[l] < 0 || depth[c] > depth[static_cast<std::uint32_t>(parent_loop[l])])
          parent_loop[l] = static_cast<int>(c);
    }
    // face_domain[l]: is the region just inside loop l part of the domain?
    std::vector<bool> face_domain(num_loops);
    if (in_.holes.empty()) {
      for (std::uint32_t l = 0; l < num_loops; ++l) face_domain[l] = depth[l] % 2 == 0;  // even-odd nesting
    } else {
      std::vector<int> seed_of(num_loops, -1);
      for (std::uint32_t h = 0; h < in_.holes.size(); ++h) {
        const Point& s = in_.holes[h];
        if (!std::isfinite(s.x) || !std::isfinite(s.y)) {
          throw InputError("hole seed " + std::to_string(h) + " has a non-finite coordinate " + format_point(s), {h},
                           {s});
        }
        grid_->for_each_in_cell(grid_->col(s.x), grid_->row(s.y), [&](std::uint32_t k) {
          if (geometry::on_segment(s, in_.points[edges_[k].a], in_.points[edges_[k].b])) {
            throw InputError("hole seed " + std::to_string(h) + " " + format_point(s) + " lies on " + seg(edges_[k]) +
                                 "; a seed must lie strictly inside its hole",
                             {h, edges_[k].input}, {s});
          }
        });
        const std::vector<std::uint32_t> around = containers(s, kNone);
        if (around.empty()) {
          throw InputError("hole seed " + std::to_string(h) + " " + format_point(s) +
                               " lies in no hole: it is outside every boundary loop",
                           {h}, {s});
        }
        std::uint32_t innermost = around[0];
        for (std::uint32_t c : around)
          if (depth[c] > depth[innermost]) innermost = c;
        if (seed_of[innermost] < 0) seed_of[innermost] = static_cast<int>(h);
      }
      for (std::uint32_t l = 0; l < num_loops; ++l) face_domain[l] = seed_of[l] < 0;
      for (std::uint32_t l = 0; l < num_loops; ++l) {
        const bool outside = parent_loop[l] >= 0 && face_domain[static_cast<std::uint32_t>(parent_loop[l])];
        if (face_domain[l] == outside) {
          if (outside) {
            throw UnsupportedError(
                loop_name(l) +
                " has the domain on both sides (no hole seed inside it); interior segments are "
                "not supported yet");
          }
          const int seed = seed_of[l] >= 0 ? seed_of[l] : seed_of[static_cast<std::uint32_t>(parent_loop[l])];
          throw InputError(loop_name(l) + " has holes on both sides (hole seed " + std::to_string(seed) +
                               " " + format_point(in_.holes[static_cast<std::uint32_t>(seed)]) +
                               " makes one side a hole and the other side is not domain either)",
                           {loops_[l].verts[0]}, {in_.points[loops_[l].verts[0]]});
        }
      }
    }
    for (std::uint32_t l = 0; l < num_loops; ++l) {
      hole_[l] = !face_domain[l];
      if (hole_[l]) parent_[l] = parent_loop[l];
    }
  }

  ValidDomain assemble() {
    ValidDomain out;
    // Compact the points, in input order.
    std::vector<std::uint32_t> new_index(in_.points.size(), kNone);
    std::vector<bool> on_loop(in_.points.size(), false);
    for (const Loop& loop : loops_)
      for (std::uint32_t v : loop.verts) on_loop[v] = true;
    for (std::uint32_t v = 0; v < in_.points.size(); ++v) {
      if (!on_loop[v]) continue;
      new_index[v] = static_cast<std::uint32_t>(out.points.size());
      out.points.push_back(in_.points[v]);
      out.original_index.push_back(v);
    }
    std::vector<std::uint32_t> reoriented;
    for (std::uint32_t l = 0; l < loops_.size(); ++l) {
      Loop& loop = loops_[l];
      const int want = hole_[l] ? -1 : +1;
      if (orientation(loop) != want) {
        // Reverse: vertices v0, v_{n-1}, ..., v1 and edges e_{n-1}, ..., e0.
        std::reverse(loop.verts.begin() + 1, loop.verts.end());
        std::reverse(loop.edges.begin(), loop.edges.end());
        reoriented.push_back(l);
      }
      Ring ring;
      ring.hole = hole_[l];
      ring.parent = parent_[l];
      const std::size_t n = loop.verts.size();
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t a = loop.verts[k], b = loop.verts[(k + 1) % n];
        ring.vertices.push_back(new_index[a]);
        ring.segments.push_back(static_cast<std::uint32_t>(out.segments.size()));
        out.segments.push_back({new_index[a], new_index[b], edges_[loop.edges[k]].marker});
      }
      out.rings.push_back(std::move(ring));
    }
    // PSLG loops have no given direction; only ring input was "reoriented".
    if (ring_mode_ && !reoriented.empty()) {
      warnings_.push_back("reoriented " + std::to_string(reoriented.size()) + " ring" +
                          (reoriented.size() > 1 ? "s" : "") + " (" + list_of(reoriented) +
                          ") so that the domain lies on the left: outer counter-clockwise, holes clockwise");
    }
    out.warnings = std::move(warnings_);
    return out;
  }

  static constexpr std::uint32_t kNone = 0xffffffffu;

  const Domain& in_;
  const bool ring_mode_;
  std::vector<std::uint32_t> canon_;
  std::vector<Edge> edges_;
  std::vector<Loop> loops_;
  std::vector<std::uint32_t> owner_ring_;
  std::vector<std::uint32_t> degree_;
  std::vector<bool> hole_;
  std::vector<int> parent_;
  std::vector<std::string> warnings_;
  std::unique_ptr<Grid> grid_;
  std::vector<std::uint32_t> cell_;
  std::vector<std::uint32_t> crossings_;
};

}  // namespace

ValidDomain validate(const Domain& domain) { return Validator(domain).run(); }

}  // namespace nicemesh::detail
