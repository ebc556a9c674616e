// The exact mesh checker: guarantees G1 (conforming exact cover) and G2
// (non-obtuse) of the design notes, decided on the double coordinates as
// given with exact predicates.
//
// Why these checks prove G1 (so no exact area sum is needed):
//   (a) every triangle is strictly counter-clockwise (orient2d > 0);
//   (b) every directed triangle edge u->v is either matched by exactly one
//       reverse edge v->u of another triangle and by no second u->v, or it is
//       unmatched; and
//   (c) the unmatched edges, with their direction, are exactly a subdivision
//       of the validated domain's boundary segments in ring direction (domain
//       on the left): each segment a->b is chained from a to b by unmatched
//       edges lying on it and strictly advancing towards b, and no unmatched
//       edge is left over.
// Let p be a point on no mesh edge. The number of triangles containing p is
// the sum of the winding numbers of their boundaries around p (each is 1 or
// 0 by (a)). By (b) the matched edges cancel in that sum of 1-chains, so it
// equals the winding number of the unmatched edges, which by (c) is the
// winding number of the domain boundary: 1 inside the domain, 0 outside. So
// the triangles cover the domain exactly once and nothing outside it. With
// that, a vertex inside another triangle's edge (a T-junction) is impossible:
// the edge would be unmatched (no single triangle has that edge on the other
// side) and not on the boundary, or the vertex's own triangles would overlap
// the edge's two triangles. Input vertices are checked to be mesh vertices
// by exact coordinate equality.
//
// The boundary tolerance (rounded Steiner points on slanted segments). A
// point a + t (b - a) on a slanted segment is usually not a pair of doubles
// (src/geometry/segment_point.hpp); rounded, it lies a few ulps off the
// segment. So in (c) a mesh vertex p that is not exactly on segment a->b
// (the exact on_segment test comes first) is still accepted as on it when,
// decided exactly,
//   (1) p lies strictly inside the segment's slab: (p - a).(b - a) > 0 and
//       (p - b).(a - b) > 0, and
//   (2) its distance to the line ab is at most
//         delta(a, b) = 4 ulp(M),  M = max(|a.x|, |a.y|, |b.x|, |b.y|),
//       i.e. cross(b - a, p - a)^2 <= delta^2 |b - a|^2 in rationals.
// (Rounding a.x + t * (b.x - a.x) in double errs by at most 2.5 ulp(M) per
// coordinate, so at most 3.6 ulp(M) from the line: delta covers every
// correctly computed rounded point.) The tolerance is symmetric: a vertex a
// few ulps outside the domain is accepted like one a few ulps inside, since
// rounding to nearest falls on either side and neither side is more wrong;
// a one-sided rule would force the engine to round directionally and would
// not make the cover exact anyway. Input vertices must still be mesh
// vertices exactly, and every unmatched edge must still advance strictly
// towards b. What the argument above then proves: the triangles cover
// exactly (each point once; nothing else) the polygon P' whose boundary is
// the chain of unmatched edges, i.e. the input boundary with each segment
// replaced by the mesh's boundary vertices on it. Every edge of P' lies in
// its segment's slab within delta of the segment, so P' lies within delta of
// the input boundary, and P' is the input boundary itself when
// boundary_vertices_off_segment is 0. Precisely, the number of triangles
// over p is the winding number of P' around p; moving every vertex of P'
// straight to its segment never sweeps over a point farther than delta from
// the input boundary, so there the cover is exactly the domain's. Inside
// that delta band, P' is simple unless chains of two segments cross, which
// needs two parts of the input boundary within 2 delta of each other (in
// practice: a rounded vertex within a few ulps of a corner); this checker
// does not test for such a crossing, where triangles could overlap by an
// ulp-sized sliver. Everything else is decided exactly on the written
// coordinates, rounded vertices included. CheckReport counts
// the vertices accepted by the tolerance only (boundary_vertices_off_segment)
// and their largest distance to the segment (max_boundary_offset).
//
// G2 (non-obtuse) is decided exactly on the written coordinates against
// 90 degrees plus kRightAngleToleranceDeg (1e-7 degrees): a right angle at a
// rounded perpendicular foot on a slanted segment is tipped over 90 by about
// an ulp over the cell size, which no exact construction on doubles can
// avoid (design notes section 4; certified rounding is the later step). An
// angle beyond the tolerance is a G2 failure. Angles over 90 within it are
// counted (angles_over_90) with the largest excess (max_angle_excess_deg),
// so "exactly non-obtuse" is visible as angles_over_90 == 0.
//
// The total area is still compared in long double against the exact domain
// area, with a rigorous error bound (plus 2 delta |b - a| per segment that
// has rounded vertices: the chain is monotone along the segment and within
// delta of it), only as a sanity check of the checker itself; it runs in
// linear time like the rest (4 million triangles check in a few seconds),
// whereas an exact rational area sum would cost microseconds per triangle.
#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "domain/valid_domain.hpp"
#include "geometry/format.hpp"
#include "geometry/predicates.hpp"

namespace nicemesh {
namespace {

constexpr std::size_t kMaxProblems = 20;

using geometry::format_point;

// By how much the angle a-o-b exceeds 90 degrees (degrees, floating point,
// for the report): asin(-cos) of the angle, accurate at tiny excesses where
// angle_deg's 90 + x loses x to rounding.
double angle_excess_deg(const Point& o, const Point& a, const Point& b) {
  const long double ux = static_cast<long double>(a.x) - o.x, uy = static_cast<long double>(a.y) - o.y;
  const long double vx = static_cast<long double>(b.x) - o.x, vy = static_cast<long double>(b.y) - o.y;
  const long double c = (ux * vx + uy * vy) / std::sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy));
  return static_cast<double>(std::asin(std::min(1.0L, std::max(0.0L, -c))) * 180.0L /
                             3.14159265358979323846L);
}

// Collects findings; keeps the first kMaxProblems - 1 and then one line that
// says how many more there were. finish() must be called before the report
// is returned.
class Problems {
 public:
  explicit Problems(std::vector<std::string>& out) : out_(out) {}
  Problems(const Problems&) = delete;
  Problems& operator=(const Problems&) = delete;

  void add(const std::string& message) {
    ++total_;
    if (out_.size() + 1 < kMaxProblems) out_.push_back(message);
  }
  std::size_t total() const { return total_; }
  void finish() {
    if (finished_) return;
    finished_ = true;
    const std::size_t listed = out_.size();
    if (total_ > listed) out_.push_back("... and " + std::to_string(total_ - listed) + " more problems");
  }

 private:
  std::vector<std::string>& out_;
  std::size_t total_ = 0;
  bool finished_ = false;
};

// Exact coordinates as a hash key; -0.0 and +0.0 are the same point.
struct PointKey {
  std::uint64_t x, y;
  friend bool operator==(const PointKey&, const PointKey&) = default;
};
struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const {
    return static_cast<std::size_t>(k.x * 0x9E3779B97F4A7C15ull ^ (k.y + 0x7F4A7C159E3779B9ull + (k.x >> 7)));
  }
};
PointKey key_of(const Point& p) {
  const double x = p.x + 0.0, y = p.y + 0.0;  // turns -0.0 into +0.0
  PointKey key{};
  std::memcpy(&key.x, &x, sizeof x);
  std::memcpy(&key.y, &y, sizeof y);
  return key;
}

std::string triangle_name(std::size_t t, const std::array<std::uint32_t, 3>& tri) {
  return "triangle " + std::to_string(t) + " (" + std::to_string(tri[0]) + ", " + std::to_string(tri[1]) +
         ", " + std::to_string(tri[2]) + ")";
}

struct HalfEdge {
  std::uint32_t from, to, triangle;
};

// delta(a, b) of the boundary tolerance: 4 ulp of the largest coordinate
// magnitude of the segment's ends (a power of two, so exact).
double boundary_tolerance(const Point& a, const Point& b) { return 4 * geometry::largest_ulp(a, b); }

// Where a point off the exact segment stands relative to the tolerance.
struct OffsetTest {
  bool in_slab = false;   // strictly between the perpendiculars at a and b
  bool accepted = false;  // in the slab and within delta of the line ab
  double offset = 0;      // distance to the line ab (floating point)
};

// Exact except for `offset`: conditions (1) and (2) of the comment on top.
OffsetTest test_offset(const Point& p, const Point& a, const Point& b, double delta) {
  OffsetTest result;
  result.in_slab = geometry::dot_sign4(p, a, b, a) > 0 && geometry::dot_sign4(p, b, a, b) > 0;
  if (!result.in_slab) return result;
  result.accepted = geometry::within_distance_of_segment(p, a, b, delta);
  const mpq_class dx = mpq_class(b.x) - mpq_class(a.x), dy = mpq_class(b.y) - mpq_class(a.y);
  const mpq_class cross = dx * (mpq_class(p.y) - mpq_class(a.y)) - dy * (mpq_class(p.x) - mpq_class(a.x));
  const mpq_class offset_squared = cross * cross / (dx * dx + dy * dy);
  result.offset = std::sqrt(offset_squared.get_d());
  return result;
}

}  // namespace

CheckReport check(const Domain& domain, const Mesh& mesh) {
  const detail::ValidDomain valid_domain = detail::validate(domain);
  CheckReport report;
  report.vertices = mesh.vertices.size();
  report.triangles = mesh.triangles.size();
  Problems problems(report.problems);
  const std::vector<Point>& vertices = mesh.vertices;
  const std::size_t num_vertices = vertices.size();
  auto at = [&](std::uint32_t v) { return "vertex " + std::to_string(v) + " " + format_point(vertices[v]); };

  for (std::size_t v = 0; v < num_vertices; ++v) {
    if (!std::isfinite(vertices[v].x) || !std::isfinite(vertices[v].y)) {
      problems.add("vertex " + std::to_string(v) + " has a non-finite coordinate " +
                   format_point(vertices[v]));
    }
  }
  const bool finite = problems.total() == 0;

  // --- Indices and orientation (a). Triangles with an index out of range
  // take part in nothing else.
  std::vector<char> usable(mesh.triangles.size(), 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    if (tri[0] >= num_vertices || tri[1] >= num_vertices || tri[2] >= num_vertices) {
      problems.add(triangle_name(t, tri) + " refers to a vertex out of range (" +
                   std::to_string(num_vertices) + " vertices)");
      continue;
    }
    usable[t] = 1;
    if (!finite) continue;
    const int orientation = geometry::orient2d(vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]);
    if (orientation <= 0) {
      problems.add(triangle_name(t, tri) + " at " + format_point(vertices[tri[0]]) + " " +
                   format_point(vertices[tri[1]]) + " " + format_point(vertices[tri[2]]) + " is " +
                   (orientation < 0 ? "clockwise (folded)" : "degenerate (zero area)"));
    }
  }
  if (!finite) {
    // Predicates on infinities or NaNs mean nothing; stop here.
    problems.finish();
    report.valid = false;
    report.non_obtuse = false;
    return report;
  }

  // --- Edge matching (b) on a compressed table of the directed edges out of
  // each vertex: linear time, no hashing.
  std::vector<std::uint32_t> first_out(num_vertices + 1, 0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!usable[t]) continue;
    for (std::uint32_t v : mesh.triangles[t]) ++first_out[v + 1];
  }
  for (std::size_t v = 0; v < num_vertices; ++v) first_out[v + 1] += first_out[v];
  std::vector<std::uint32_t> out_to(first_out[num_vertices]), out_triangle(first_out[num_vertices]);
  {
    std::vector<std::uint32_t> fill(first_out.begin(), first_out.end() - 1);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      if (!usable[t]) continue;
      const auto& tri = mesh.triangles[t];
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t from = tri[k], to = tri[(k + 1) % 3];
        out_to[fill[from]] = to;
        out_triangle[fill[from]++] = static_cast<std::uint32_t>(t);
      }
    }
  }
  std::vector<HalfEdge> unmatched;
  for (std::uint32_t u = 0; u < num_vertices; ++u) {
    if (first_out[u] == first_out[u + 1]) {
      problems.add(at(u) + " is used by no triangle");
      continue;
    }
    for (std::uint32_t h = first_out[u]; h < first_out[u + 1]; ++h) {
      const std::uint32_t v = out_to[h];
      if (v == u) continue;  // a repeated corner: reported as degenerate
      std::uint32_t same = 0, earlier_same = 0, other_triangle = 0;
      for (std::uint32_t g = first_out[u]; g < first_out[u + 1]; ++g) {
        if (out_to[g] != v) continue;
        ++same;
        if (g < h) ++earlier_same;
        if (g != h) other_triangle = out_triangle[g];
      }
      std::uint32_t reverse = 0;
      for (std::uint32_t g = first_out[v]; g < first_out[v + 1]; ++g) reverse += out_to[g] == u ? 1 : 0;
      if (same > 1) {
        if (earlier_same == 0) {
          problems.add("edge " + at(u) + " -> " + at(v) + " is used in the same direction by " +
                       std::to_string(same) + " triangles (" + std::to_string(out_triangle[h]) + ", " +
                       std::to_string(other_triangle) + ", ...): overlapping or folded triangles");
        }
      } else if (reverse == 0) {
        unmatched.push_back({u, v, out_triangle[h]});
      }
      // reverse > 1 is reported at v, where the reverse edges are "same".
    }
  }

  // --- Input vertices are mesh vertices (exact coordinates).
  std::unordered_map<PointKey, std::uint32_t, PointKeyHash> input_index;
  input_index.reserve(valid_domain.points.size() * 2);
  for (std::uint32_t i = 0; i < valid_domain.points.size(); ++i)
    input_index.emplace(key_of(valid_domain.points[i]), i);
  constexpr std::uint32_t kMissing = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> mesh_vertex_of_input(valid_domain.points.size(), kMissing);
  for (std::uint32_t v = 0; v < num_vertices; ++v) {
    const auto it = input_index.find(key_of(vertices[v]));
    if (it == input_index.end()) continue;
    // Should there be duplicates, prefer a vertex that triangles use.
    std::uint32_t& mapped = mesh_vertex_of_input[it->second];
    const auto used = [&](std::uint32_t w) { return first_out[w] != first_out[w + 1]; };
    if (mapped == kMissing || (!used(mapped) && used(v))) mapped = v;
  }
  for (std::uint32_t i = 0; i < valid_domain.points.size(); ++i) {
    if (mesh_vertex_of_input[i] == kMissing) {
      problems.add("input vertex " +
                   std::to_string(valid_domain.original_index.empty() ? i : valid_domain.original_index[i]) +
                   " " + format_point(valid_domain.points[i]) + " is not a mesh vertex");
    }
  }

  // --- The boundary (c): chain every segment from a to b.
  std::sort(unmatched.begin(), unmatched.end(),
            [](const HalfEdge& l, const HalfEdge& r) { return l.from < r.from; });
  std::vector<char> chained(unmatched.size(), 0);
  std::vector<std::uint32_t> segment_of_unmatched(unmatched.size(), 0);
  std::vector<char> off_segment(num_vertices, 0);  // accepted by the tolerance only
  // Per segment with vertices off it: delta(a, b) * |b - a| (area check).
  long double off_segment_area_slack = 0;
  for (std::uint32_t s = 0; s < valid_domain.segments.size(); ++s) {
    const Segment& segment = valid_domain.segments[s];
    const Point& a = valid_domain.points[segment.a];
    const Point& b = valid_domain.points[segment.b];
    const std::string name =
        "segment " + std::to_string(s) + " " + format_point(a) + " -> " + format_point(b);
    std::uint32_t current = mesh_vertex_of_input[segment.a];
    if (current == kMissing || mesh_vertex_of_input[segment.b] == kMissing) {
      problems.add(name + " cannot be covered: an end is not a mesh vertex");
      continue;
    }
    const double delta = boundary_tolerance(a, b);
    bool segment_has_off_vertices = false;
    while (!(vertices[current] == b)) {
      const auto first = std::lower_bound(unmatched.begin(), unmatched.end(), current,
                                          [](const HalfEdge& e, std::uint32_t v) { return e.from < v; });
      std::size_t next = unmatched.size();
      // Exact path first: an unmatched edge to a vertex on the segment.
      for (auto it = first; it != unmatched.end() && it->from == current; ++it) {
        const std::size_t i = static_cast<std::size_t>(it - unmatched.begin());
        const Point& to = vertices[it->to];
        if (!chained[i] && geometry::on_segment(to, a, b) &&
            geometry::dot_sign4(to, vertices[current], b, a) > 0) {
          next = i;
          break;
        }
      }
      // Then the tolerance for a rounded vertex; remember the nearest one
      // beyond it for the message.
      OffsetTest nearest_rejected;
      std::uint32_t nearest_rejected_vertex = kMissing;
      for (auto it = first; next == unmatched.size() && it != unmatched.end() && it->from == current; ++it) {
        const std::size_t i = static_cast<std::size_t>(it - unmatched.begin());
        const Point& to = vertices[it->to];
        // (Not on the segment: the exact loop would have taken it.)
        if (chained[i] || geometry::dot_sign4(to, vertices[current], b, a) <= 0) continue;
        const OffsetTest offset = test_offset(to, a, b, delta);
        if (offset.accepted) {
          next = i;
          if (!off_segment[it->to]) {
            off_segment[it->to] = 1;
            ++report.boundary_vertices_off_segment;
            report.max_boundary_offset = std::max(report.max_boundary_offset, offset.offset);
          }
          segment_has_off_vertices = true;
        } else if (offset.in_slab &&
                   (nearest_rejected_vertex == kMissing || offset.offset < nearest_rejected.offset)) {
          nearest_rejected = offset;
          nearest_rejected_vertex = it->to;
        }
      }
      if (next == unmatched.size()) {
        std::string hint;
        if (nearest_rejected_vertex != kMissing) {
          char buffer[160];
          std::snprintf(buffer, sizeof buffer, " is %.3g off the segment, more than the tolerance %.3g",
                        nearest_rejected.offset, delta);
          hint = "; the boundary edge to " + at(nearest_rejected_vertex) + buffer;
        }
        problems.add(name + " is not covered by boundary edges of the mesh after " + at(current) +
                     " (a gap, a triangle on the wrong side, or triangles on both sides)" + hint);
        break;
      }
      chained[next] = 1;
      segment_of_unmatched[next] = s;
      current = unmatched[next].to;
    }
    if (segment_has_off_vertices) {
      const long double length =
          std::hypot(static_cast<long double>(b.x) - a.x, static_cast<long double>(b.y) - a.y);
      off_segment_area_slack += static_cast<long double>(delta) * length;
    }
  }
  for (std::size_t i = 0; i < unmatched.size(); ++i) {
    if (chained[i]) continue;
    const HalfEdge& e = unmatched[i];
    problems.add("edge " + at(e.from) + " -> " + at(e.to) + " of " +
                 triangle_name(e.triangle, mesh.triangles[e.triangle]) +
                 " has a triangle on one side only but is not on the domain boundary (a hanging vertex, "
                 "a gap, a covered hole or a triangle outside the domain)");
  }

  // --- Mesh::boundary_edges must list the boundary edges with their markers
  // (the writers rely on it). An empty list (a bare .node/.ele) is accepted.
  if (!mesh.boundary_edges.empty()) {
    std::unordered_map<std::uint64_t, std::uint32_t> segment_of_edge;  // undirected edge -> segment
    segment_of_edge.reserve(unmatched.size() * 2);
    auto edge_key = [](std::uint32_t a, std::uint32_t b) {
      return (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    };
    for (std::size_t i = 0; i < unmatched.size(); ++i) {
      if (chained[i])
        segment_of_edge.emplace(edge_key(unmatched[i].from, unmatched[i].to), segment_of_unmatched[i]);
    }
    std::unordered_map<std::uint64_t, std::uint32_t> listed;
    for (std::size_t i = 0; i < mesh.boundary_edges.size(); ++i) {
      const BoundaryEdge& e = mesh.boundary_edges[i];
      const std::string name = "boundary edge " + std::to_string(i) + " (" + std::to_string(e.a) + ", " +
                               std::to_string(e.b) + ")";
      const auto it = segment_of_edge.find(edge_key(e.a, e.b));
      if (e.a >= num_vertices || e.b >= num_vertices || it == segment_of_edge.end()) {
        problems.add(name + " is not an edge of the mesh on the domain boundary");
      } else if (++listed[it->first] > 1) {
        problems.add(name + " is listed twice");
      } else if (e.marker != valid_domain.segments[it->second].marker) {
        problems.add(name + " has marker " + std::to_string(e.marker) + " but lies on segment " +
                     std::to_string(it->second) + " with marker " +
                     std::to_string(valid_domain.segments[it->second].marker));
      }
    }
    if (listed.size() < segment_of_edge.size()) {
      problems.add(std::to_string(segment_of_edge.size() - listed.size()) +
                   " mesh edges on the domain boundary are missing from the boundary edge list");
    }
  }

  // --- Sanity check of the argument above: total area in long double with a
  // rigorous error bound against the exact domain area.
  if (problems.total() == 0) {
    mpq_class twice_domain_area = 0;
    for (const detail::Ring& ring : valid_domain.rings) {
      const std::size_t n = ring.vertices.size();
      for (std::size_t k = 0; k < n; ++k) {
        const Point& p = valid_domain.points[ring.vertices[k]];
        const Point& q = valid_domain.points[ring.vertices[(k + 1) % n]];
        twice_domain_area += mpq_class(p.x) * mpq_class(q.y) - mpq_class(q.x) * mpq_class(p.y);
      }
    }
    const long double unit = std::numeric_limits<long double>::epsilon() / 2;
    long double sum = 0, magnitude = 0, abs_sum = 0;
    for (const auto& tri : mesh.triangles) {
      const Point &a = vertices[tri[0]], &b = vertices[tri[1]], &c = vertices[tri[2]];
      const long double l = (static_cast<long double>(b.x) - a.x) * (static_cast<long double>(c.y) - a.y);
      const long double r = (static_cast<long double>(b.y) - a.y) * (static_cast<long double>(c.x) - a.x);
      sum += l - r;
      abs_sum += std::fabs(l - r);
      magnitude += std::fabs(l) + std::fabs(r);
    }
    const long double exact = twice_domain_area.get_d();
    const long double bound =
        2 * (8 * unit * magnitude + (static_cast<long double>(mesh.triangles.size()) + 4) * unit * abs_sum) +
        std::fabs(exact) * std::numeric_limits<double>::epsilon() +
        4 * off_segment_area_slack;  // twice the area, and a factor 2 for rounding
    if (std::fabs(sum - exact) > bound) {
      char buffer[160];
      std::snprintf(buffer, sizeof buffer, "total triangle area %.17Lg differs from the domain area %.17Lg",
                    sum / 2, exact / 2);
      problems.add(std::string(buffer) + " although all topological checks passed (a checker bug?)");
    }
  }
  report.valid = problems.total() == 0;

  // --- G2: every angle <= 90 degrees (exact, with the rounding tolerance);
  // statistics.
  double min_angle = 180, max_angle = 0;
  bool any_angle = false;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!usable[t]) continue;
    const auto& tri = mesh.triangles[t];
    bool obtuse = false;
    for (int k = 0; k < 3; ++k) {
      const Point &o = vertices[tri[k]], &p = vertices[tri[(k + 1) % 3]], &q = vertices[tri[(k + 2) % 3]];
      const double angle = geometry::angle_deg(o, p, q);
      any_angle = true;
      min_angle = std::min(min_angle, angle);
      max_angle = std::max(max_angle, angle);
      if (geometry::dot_sign(o, p, q) >= 0) continue;
      if (!geometry::obtuse_beyond_tolerance(o, p, q)) {
        ++report.angles_over_90;
        report.max_angle_excess_deg = std::max(report.max_angle_excess_deg, angle_excess_deg(o, p, q));
        continue;
      }
      if (!obtuse) {
        obtuse = true;
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, "%.17g", angle);
        problems.add(triangle_name(t, tri) + " is obtuse: " + buffer + " degrees at " + at(tri[k]));
      }
    }
    report.obtuse_triangles += obtuse ? 1 : 0;
  }
  report.min_angle_deg = any_angle ? min_angle : 0;
  report.max_angle_deg = max_angle;
  report.non_obtuse = report.obtuse_triangles == 0 &&
                      std::all_of(usable.begin(), usable.end(), [](char u) { return u != 0; });
  problems.finish();
  return report;
}

}  // namespace nicemesh
