// Pieces shared by the domain generators of the property tests
// (rectilinear_gen.hpp, general_gen.hpp): the random numbers with a fixed
// mapping, the coordinate transforms, and a size measure the tests use.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nicemesh/nicemesh.hpp>
#include <nlohmann/json.hpp>
#include <exception>
#include <random>
#include <string>
#include <vector>

#include "domain/valid_domain.hpp"

namespace nicemesh::testgen {

// Random numbers with a fixed mapping from 64-bit integers:
// std::mt19937_64's output is fixed by the standard, and these mappings are
// our own (std::uniform_*_distribution differs between standard libraries).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t bits() { return engine_(); }
  // Uniform in [0, n) for n > 0. The modulo bias (< n / 2^64) is irrelevant
  // here; what matters is that the mapping is the same everywhere.
  std::uint64_t below(std::uint64_t n) { return engine_() % n; }
  // Uniform integer in [lo, hi].
  int range(int lo, int hi) { return lo + static_cast<int>(below(static_cast<std::uint64_t>(hi - lo) + 1)); }
  // Uniform in [0, 1) with 53 random bits.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  bool chance(int num, int den) {
    return below(static_cast<std::uint64_t>(den)) < static_cast<std::uint64_t>(num);
  }

 private:
  std::mt19937_64 engine_;
};

// Coordinate transforms applied last, the same function to every
// coordinate (so axis-parallel edges stay exactly axis-parallel).
enum class Transform { none, offset_1e6, scale_1e_minus6, scale_1e3 };

// Names safe in file names (reproducers are named after them).
inline const char* transform_name(Transform t) {
  switch (t) {
    case Transform::none:
      return "none";
    case Transform::offset_1e6:
      return "offset_1e6";
    case Transform::scale_1e_minus6:
      return "scale_1e-6";
    case Transform::scale_1e3:
      return "scale_1e3";
  }
  return "?";
}

inline double apply_transform(Transform t, double v) {
  switch (t) {
    case Transform::none:
      return v;
    case Transform::offset_1e6:
      return v + 1e6;
    case Transform::scale_1e_minus6:
      return v * 1e-6;
    case Transform::scale_1e3:
      return v * 1e3;
  }
  return v;
}

// A generated domain (anything with `rings`) as an earcut-style JSON ring
// list (coordinates round-trip: nlohmann/json writes doubles with 17
// significant digits).
template <class Generated>
std::string rings_json(const Generated& g) {
  nlohmann::json rings = nlohmann::json::array();
  for (const auto& ring : g.rings) {
    nlohmann::json r = nlohmann::json::array();
    for (const auto& p : ring) r.push_back(nlohmann::json::array({p.x, p.y}));
    rings.push_back(std::move(r));
  }
  return rings.dump();
}

// Empty if the library's own validation takes the generated domain as it
// is: nothing merged or dropped, no warning but a ring reorientation.
// Otherwise what is wrong (a generator bug, not an engine failure).
template <class Generated>
std::string validation_problem(const Generated& g) {
  try {
    const nicemesh::detail::ValidDomain v = nicemesh::detail::validate(g.domain());
    if (v.rings.size() != g.rings.size())
      return "validation found " + std::to_string(v.rings.size()) + " rings, generated " +
             std::to_string(g.rings.size());
    if (v.points.size() != g.vertex_count())
      return "validation kept " + std::to_string(v.points.size()) + " points of " +
             std::to_string(g.vertex_count());
    for (const auto& w : v.warnings)
      if (w.rfind("reoriented", 0) != 0) return "validation warning: " + w;
  } catch (const std::exception& e) {
    return std::string("validation rejected it: ") + e.what();
  }
  return {};
}

// The shortest edge of the rings relative to their extent (the larger of
// the coordinate ranges, both axes together).
inline double shortest_relative_edge(const std::vector<std::vector<Point>>& rings) {
  double lo = 1e300, hi = -1e300, shortest = 1e300;
  for (const auto& ring : rings)
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Point& a = ring[k];
      const Point& b = ring[(k + 1) % ring.size()];
      lo = std::min({lo, a.x, a.y});
      hi = std::max({hi, a.x, a.y});
      shortest = std::min(shortest, std::hypot(a.x - b.x, a.y - b.y));
    }
  return shortest / (hi - lo);
}

}  // namespace nicemesh::testgen
