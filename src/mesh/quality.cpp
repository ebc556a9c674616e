#include "mesh/quality.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <unordered_map>

#include "geometry/format.hpp"
#include "geometry/point_key.hpp"
#include "geometry/predicates.hpp"
#include "regions/no_triangulation.hpp"

namespace nicemesh::detail {

namespace {

// geometry::angle_deg(o, a, b) is atan2(|s|, c) in degrees, with c and s the
// dot and cross products of a - o and b - o: a function of (|s|, c) alone.
// Quadtree meshes repeat the same few (|s|, c) pairs millions of times (one
// per template, level and orientation), so a small direct-mapped cache keyed
// by their exact bit patterns returns the very same doubles without the
// atan2. A miss calls angle_deg itself.
class AngleCache {
 public:
  AngleCache() { slots_.fill(Slot{}); }

  double angle(const Point& o, const Point& a, const Point& b) {
    const double ux = a.x - o.x, uy = a.y - o.y, vx = b.x - o.x, vy = b.y - o.y;
    const double c = ux * vx + uy * vy;
    const double s = std::fabs(ux * vy - uy * vx);
    std::uint64_t cb = 0, sb = 0;
    std::memcpy(&cb, &c, 8);
    std::memcpy(&sb, &s, 8);
    // splitmix64's finalizer: the keys are doubles like g^2 whose low
    // mantissa bits are all zero, so the high bits must reach the index.
    std::uint64_t h = cb ^ (sb * 0x9E3779B97F4A7C15ull);
    h = (h ^ (h >> 30)) * 0xBF58476D1CE4E5B9ull;
    h = (h ^ (h >> 27)) * 0x94D049BB133111EBull;
    h ^= h >> 31;
    Slot& slot = slots_[h & (kSlots - 1)];
    if (slot.used && slot.c == cb && slot.s == sb) return slot.angle;
    const double angle = geometry::angle_deg(o, a, b);
    slot = Slot{cb, sb, angle, true};
    return angle;
  }

 private:
  struct Slot {
    std::uint64_t c = 0, s = 0;
    double angle = 0;
    bool used = false;
  };
  static constexpr std::size_t kSlots = 1024;
  std::array<Slot, kSlots> slots_;
};

}  // namespace

void compute_quality(const Mesh& mesh, QualityReport& report) {
  report.vertices = mesh.vertices.size();
  report.triangles = mesh.triangles.size();
  report.steiner_points =
      mesh.vertices.size() > mesh.num_input_vertices ? mesh.vertices.size() - mesh.num_input_vertices : 0;
  report.angle_histogram.fill(0);

  AngleCache cache;
  double min_angle = 180, max_angle = 0, min_steiner = 180;
  bool any_corner = false;
  const std::size_t num_vertices = mesh.vertices.size();
  for (const auto& tri : mesh.triangles) {
    // A triangle with an index out of range has no angles; the checker
    // reports it, statistics just skip it.
    if (tri[0] >= num_vertices || tri[1] >= num_vertices || tri[2] >= num_vertices) continue;
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t o = tri[corner], a = tri[(corner + 1) % 3], b = tri[(corner + 2) % 3];
      const double angle = cache.angle(mesh.vertices[o], mesh.vertices[a], mesh.vertices[b]);
      any_corner = true;
      min_angle = std::min(min_angle, angle);
      max_angle = std::max(max_angle, angle);
      if (o >= mesh.num_input_vertices) min_steiner = std::min(min_steiner, angle);
      // Bins [0,5), ..., [170,175), [175,180]: 180 belongs to the last bin.
      const auto bin = static_cast<std::size_t>(std::clamp(angle / 5.0, 0.0, 35.0));
      ++report.angle_histogram[std::min<std::size_t>(bin, 35)];
    }
  }
  if (!any_corner) min_angle = 0;
  report.min_angle_deg = min_angle;
  report.max_angle_deg = max_angle;
  report.min_steiner_angle_deg = min_steiner;
}

void check_min_angles(const Mesh& mesh, const std::vector<InputCorner>& input_corners, double c) {
  std::unordered_map<geometry::PointKey, double, geometry::PointKeyHash> input_angle;
  for (const InputCorner& ic : input_corners) input_angle.emplace(geometry::key_of(ic.p), ic.angle_deg);
  double worst_shortfall = 0, worst_angle = 0;
  std::size_t below = 0;
  Point worst_at;
  for (const auto& t : mesh.triangles)
    for (int q = 0; q < 3; ++q) {
      const Point& o = mesh.vertices[t[q]];
      const double a = geometry::angle_deg(o, mesh.vertices[t[(q + 1) % 3]], mesh.vertices[t[(q + 2) % 3]]);
      double bound = c;
      const auto it = input_angle.find(geometry::key_of(o));
      if (it != input_angle.end()) bound = std::min(bound, it->second - geometry::kRightAngleToleranceDeg);
      if (a >= bound) continue;
      ++below;
      if (bound - a > worst_shortfall) {
        worst_shortfall = bound - a;
        worst_angle = a;
        worst_at = o;
      }
    }
  if (below > 0)
    throw NoTriangulation("could not keep every angle >= " + geometry::format_number(c) +
                              " degrees: an angle of " + geometry::format_number(worst_angle) + " at " +
                              geometry::format_point(worst_at) + " (the worst of " + std::to_string(below) +
                              (below == 1 ? " corner" : " corners") + " below the bound)",
                          worst_at);
}

}  // namespace nicemesh::detail
