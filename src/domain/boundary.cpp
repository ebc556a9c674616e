#include "domain/boundary.hpp"

#include "geometry/predicates.hpp"

#include <algorithm>
#include <cmath>

namespace nicemesh::detail {

Boundary::Boundary(const ValidDomain& d) : vertices(d.points) {
  prev_edge.assign(vertices.size(), 0);
  next_edge.assign(vertices.size(), 0);
  ring_of_vertex.assign(vertices.size(), 0);
  num_rings = static_cast<std::uint32_t>(d.rings.size());
  for (std::uint32_t r = 0; r < d.rings.size(); ++r) {
    const Ring& ring = d.rings[r];
    const std::size_t n = ring.vertices.size();
    for (std::size_t k = 0; k < n; ++k) {
      RingEdge e;
      e.a = ring.vertices[k];
      e.b = ring.vertices[(k + 1) % n];
      e.ring = r;
      e.segment = ring.segments[k];
      const auto id = static_cast<std::uint32_t>(edges.size());
      next_edge[e.a] = id;
      prev_edge[e.b] = id;
      ring_of_vertex[e.a] = r;
      edges.push_back(e);
    }
  }
  lo = hi = vertices.empty() ? Point{} : vertices[0];
  for (const Point& p : vertices) {
    lo.x = std::min(lo.x, p.x);
    lo.y = std::min(lo.y, p.y);
    hi.x = std::max(hi.x, p.x);
    hi.y = std::max(hi.y, p.y);
  }
}

bool Boundary::reflex(std::uint32_t v) const {
  const Point& u = vertices[edges[prev_edge[v]].a];
  const Point& w = vertices[edges[next_edge[v]].b];
  return geometry::orient2d(u, vertices[v], w) < 0;
}

double Boundary::interior_angle_deg(std::uint32_t v) const {
  const Point& p = vertices[v];
  const Point& u = vertices[edges[prev_edge[v]].a];
  const Point& w = vertices[edges[next_edge[v]].b];
  const double ux = u.x - p.x, uy = u.y - p.y, wx = w.x - p.x, wy = w.y - p.y;
  double a = std::atan2(wx * uy - wy * ux, wx * ux + wy * uy) * (180.0 / 3.14159265358979323846);
  if (a <= 0) a += 360.0;
  // The side of 180 degrees from the exact turn (the rounded atan2 may
  // disagree for nearly straight vertices).
  const int turn = geometry::orient2d(u, p, w);
  if (turn > 0 && a >= 180.0) a = std::nextafter(180.0, 0.0);
  if (turn < 0 && a <= 180.0) a = std::nextafter(180.0, 360.0);
  if (turn == 0 && geometry::dot_sign(p, u, w) < 0) a = 180.0;
  return a;
}

double squared_distance_to_segment(const Point& p, const Point& a, const Point& b) {
  if (a == b) return (p.x - a.x) * (p.x - a.x) + (p.y - a.y) * (p.y - a.y);
  const SegmentFoot f = closest_on_segment(p, a, b);
  const double qx = f.q.x - p.x, qy = f.q.y - p.y;
  return qx * qx + qy * qy;
}

namespace {
bool segment_meets_box(const Point& a, const Point& b, const Point& lo, const Point& hi) {
  // Liang-Barsky clipping.
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
      if (t0 > t1) return false;
    }
  }
  return true;
}
double squared_distance_point_box(const Point& p, const Point& lo, const Point& hi) {
  const double dx = std::max({lo.x - p.x, 0.0, p.x - hi.x});
  const double dy = std::max({lo.y - p.y, 0.0, p.y - hi.y});
  return dx * dx + dy * dy;
}
}  // namespace

double squared_distance_segment_box(const Point& a, const Point& b, const Point& lo, const Point& hi) {
  if (segment_meets_box(a, b, lo, hi)) return 0;
  double best = std::min(squared_distance_point_box(a, lo, hi), squared_distance_point_box(b, lo, hi));
  const Point corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  for (const Point& c : corners) best = std::min(best, squared_distance_to_segment(c, a, b));
  return best;
}

}  // namespace nicemesh::detail
