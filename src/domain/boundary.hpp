// The domain boundary as the engine sees it: vertices with their two ring
// neighbours and directed edges with the domain on their left.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "domain/valid_domain.hpp"

namespace nicemesh::detail {

struct RingEdge {
  std::uint32_t a = 0, b = 0;  // vertex indices, domain on the left of a->b
  std::uint32_t ring = 0;
  std::uint32_t segment = 0;  // ValidDomain::segments index
};

struct Boundary {
  std::vector<Point> vertices;  // = ValidDomain::points
  std::vector<RingEdge> edges;
  std::vector<std::uint32_t> prev_edge;  // per vertex: edge ending at it
  std::vector<std::uint32_t> next_edge;  // per vertex: edge starting at it
  std::vector<std::uint32_t> ring_of_vertex;
  std::uint32_t num_rings = 0;
  Point lo{}, hi{};  // bounding box

  explicit Boundary(const ValidDomain& d);
  // Interior angle of the domain at vertex v, degrees in (0, 360): from the
  // outgoing edge counter-clockwise to the incoming one. Convex (< 180),
  // straight and reflex (> 180) are decided exactly; the value is floating
  // point.
  double interior_angle_deg(std::uint32_t v) const;
  // Is edge e neither horizontal nor vertical? (The general engine's edges;
  // rings without any are meshed by rect_band.)
  bool slanted(std::uint32_t e) const {
    const Point& p = vertices[edges[e].a];
    const Point& q = vertices[edges[e].b];
    return p.x != q.x && p.y != q.y;
  }
  // Per ring: does it have a slanted edge? Those rings are meshed by the
  // general band program (ring_band.hpp), the others by rect_band.
  std::vector<bool> slanted_rings() const {
    std::vector<bool> r(num_rings, false);
    for (std::uint32_t e = 0; e < edges.size(); ++e)
      if (slanted(e)) r[edges[e].ring] = true;
    return r;
  }
  // Is vertex v reflex (its ring turns clockwise there)? Exact.
  bool reflex(std::uint32_t v) const;
  // Does a slanted edge end at vertex v?
  bool slanted_vertex(std::uint32_t v) const { return slanted(prev_edge[v]) || slanted(next_edge[v]); }
  bool edges_adjacent(std::uint32_t e, std::uint32_t f) const {
    const auto& x = edges[e];
    const auto& y = edges[f];
    return x.a == y.a || x.a == y.b || x.b == y.a || x.b == y.b;
  }
};

// Parameter t of the perpendicular foot of p on the line a + t (b - a)
// (floating point, a != b).
inline double foot_parameter(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy);
}

// The point of the segment [a, b] nearest to p, and its parameter (floating
// point, a != b).
struct SegmentFoot {
  double t = 0;
  Point q;
};
inline SegmentFoot closest_on_segment(const Point& p, const Point& a, const Point& b) {
  const double t = std::clamp(foot_parameter(p, a, b), 0.0, 1.0);
  return {t, {a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)}};
}

// Squared distance from p to the segment [a, b] (floating point, for sizing
// decisions only; topology uses exact predicates).
double squared_distance_to_segment(const Point& p, const Point& a, const Point& b);
// Squared distance between the segment [a, b] and the axis-aligned box.
double squared_distance_segment_box(const Point& a, const Point& b, const Point& lo, const Point& hi);

}  // namespace nicemesh::detail
