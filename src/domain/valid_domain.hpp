// The validated domain: what every stage after input validation works on.
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace nicemesh::detail {

// A closed boundary loop. Edge k runs from vertices[k] to vertices[k+1]
// (cyclically) and lies on input segment segments[k]. Orientation is
// normalised so that the domain is always on the LEFT of every directed edge:
// outer rings are counter-clockwise, hole rings clockwise.
struct Ring {
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> segments;
  bool hole = false;
  // For a hole: the outer ring it lies in; for an outer ring: -1.
  int parent = -1;
};

struct ValidDomain {
  // Distinct points (exact duplicates merged). Every point is on some ring.
  std::vector<Point> points;
  // One segment per ring edge, a -> b in ring direction, marker kept.
  std::vector<Segment> segments;
  std::vector<Ring> rings;
  // Clean-ups that were made (dropped duplicate vertices, reoriented rings).
  std::vector<std::string> warnings;
  // original_index[i]: index of points[i] in the input Domain::points.
  std::vector<std::uint32_t> original_index;
};

// Validates with exact predicates and normalises. Throws InputError naming the
// offending vertices/segments by index and coordinates; UnsupportedError for
// valid inputs beyond the current engine (interior segments or points).
ValidDomain validate(const Domain& domain);

}  // namespace nicemesh::detail
