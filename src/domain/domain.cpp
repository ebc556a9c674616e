#include <nicemesh/nicemesh.hpp>
#include <string>

namespace nicemesh {

Domain Domain::from_rings(const std::vector<std::vector<Point>>& rings) {
  Domain domain;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    const std::vector<Point>& ring = rings[r];
    if (ring.empty()) {
      throw InputError("ring " + std::to_string(r) + " has no vertices", {static_cast<std::uint32_t>(r)});
    }
    // Every vertex is kept as given, including a repeated closing vertex and
    // consecutive duplicates: validate() drops them and reports what it
    // dropped, with indices that match the caller's data.
    const auto first = static_cast<std::uint32_t>(domain.points.size());
    const auto count = static_cast<std::uint32_t>(ring.size());
    domain.points.insert(domain.points.end(), ring.begin(), ring.end());
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::uint32_t next = (k + 1 == count) ? 0 : k + 1;
      domain.segments.push_back({first + k, first + next, static_cast<int>(r) + 1});
      domain.ring_of_segment.push_back(static_cast<std::uint32_t>(r));
    }
  }
  return domain;
}

}  // namespace nicemesh
