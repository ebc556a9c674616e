#include "mesh/quality.hpp"

#include <algorithm>
#include <cstddef>

#include "geometry/predicates.hpp"

namespace nicemesh::detail {

void compute_quality(const Mesh& mesh, QualityReport& report) {
  report.vertices = mesh.vertices.size();
  report.triangles = mesh.triangles.size();
  report.steiner_points =
      mesh.vertices.size() > mesh.num_input_vertices ? mesh.vertices.size() - mesh.num_input_vertices : 0;
  report.angle_histogram.fill(0);

  double min_angle = 180, max_angle = 0, min_steiner = 180;
  bool any_corner = false;
  const std::size_t num_vertices = mesh.vertices.size();
  for (const auto& tri : mesh.triangles) {
    // A triangle with an index out of range has no angles; the checker
    // reports it, statistics just skip it.
    if (tri[0] >= num_vertices || tri[1] >= num_vertices || tri[2] >= num_vertices) continue;
    for (int corner = 0; corner < 3; ++corner) {
      const std::uint32_t o = tri[corner], a = tri[(corner + 1) % 3], b = tri[(corner + 2) % 3];
      const double angle = geometry::angle_deg(mesh.vertices[o], mesh.vertices[a], mesh.vertices[b]);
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

}  // namespace nicemesh::detail
