// Exact hashing of points by their bit patterns (for deduplicating mesh
// vertices: two points are the same vertex iff their doubles are equal).
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <cstdint>
#include <cstring>

namespace nicemesh::geometry {

struct PointKey {
  std::uint64_t x = 0, y = 0;
  friend bool operator==(const PointKey& a, const PointKey& b) { return a.x == b.x && a.y == b.y; }
};

struct PointKeyHash {
  std::size_t operator()(const PointKey& k) const {
    std::uint64_t h = (k.x * 0x9E3779B97F4A7C15ull) ^ (k.y + 0x7F4A7C159E3779B9ull + (k.x >> 7));
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

inline PointKey key_of(const Point& p) {
  // +0.0 and -0.0 are the same point.
  const double x = p.x == 0 ? 0.0 : p.x, y = p.y == 0 ? 0.0 : p.y;
  PointKey k;
  std::memcpy(&k.x, &x, 8);
  std::memcpy(&k.y, &y, 8);
  return k;
}

}  // namespace nicemesh::geometry
