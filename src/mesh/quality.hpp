// Angle and size statistics of a mesh (the QualityReport numbers).
#pragma once

#include <nicemesh/nicemesh.hpp>

namespace nicemesh::detail {

// Fills vertices, triangles, steiner_points (= vertices - num_input_vertices),
// min/max angle, min_steiner_angle_deg and angle_histogram of `report`; leaves
// stage_seconds and warnings alone. Angles are floating point (for reports);
// the exact angle test is nicemesh::check. For a mesh without triangles all
// angles are 0; without a Steiner corner min_steiner_angle_deg is 180 (the
// minimum over no corners, capped at the largest possible angle).
void compute_quality(const Mesh& mesh, QualityReport& report);

}  // namespace nicemesh::detail
