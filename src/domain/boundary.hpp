// The domain boundary as the engine sees it: vertices with their two ring
// neighbours and directed edges with the domain on their left.
#pragma once

#include "domain/valid_domain.hpp"

#include <cstdint>
#include <vector>

namespace nicemesh::detail {

struct RingEdge {
  std::uint32_t a = 0, b = 0;  // vertex indices, domain on the left of a->b
  std::uint32_t ring = 0;
  std::uint32_t segment = 0;   // ValidDomain::segments index
};

struct Boundary {
  std::vector<Point> vertices;            // = ValidDomain::points
  std::vector<RingEdge> edges;
  std::vector<std::uint32_t> prev_edge;   // per vertex: edge ending at it
  std::vector<std::uint32_t> next_edge;   // per vertex: edge starting at it
  std::vector<std::uint32_t> ring_of_vertex;
  std::uint32_t num_rings = 0;
  Point lo{}, hi{};                       // bounding box

  explicit Boundary(const ValidDomain& d);
  bool edges_adjacent(std::uint32_t e, std::uint32_t f) const {
    const auto& x = edges[e];
    const auto& y = edges[f];
    return x.a == y.a || x.a == y.b || x.b == y.a || x.b == y.b;
  }
};

// Squared distance from p to the segment [a, b] (floating point, for sizing
// decisions only; topology uses exact predicates).
double squared_distance_to_segment(const Point& p, const Point& a, const Point& b);
// Squared distance between the segment [a, b] and the axis-aligned box.
double squared_distance_segment_box(const Point& a, const Point& b, const Point& lo, const Point& hi);

}  // namespace nicemesh::detail
