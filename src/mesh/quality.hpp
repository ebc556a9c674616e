// Angle and size statistics of a mesh (the QualityReport numbers).
#pragma once

#include <nicemesh/nicemesh.hpp>
#include <vector>

namespace nicemesh::detail {

// Fills vertices, triangles, steiner_points (= vertices - num_input_vertices),
// min/max angle, min_steiner_angle_deg and angle_histogram of `report`; leaves
// stage_seconds and warnings alone. Angles are floating point (for reports);
// the exact angle test is nicemesh::check. For a mesh without triangles all
// angles are 0; without a Steiner corner min_steiner_angle_deg is 180 (the
// minimum over no corners, capped at the largest possible angle).
void compute_quality(const Mesh& mesh, QualityReport& report);

// An input vertex and its interior angle (degrees), for check_min_angles.
struct InputCorner {
  Point p;
  double angle_deg = 0;
};

// G3 on a finished mesh: every corner's angle is at least min(c, the
// interior angle of the input vertex at that corner, if it is one), the
// latter less G2's 1e-7 degrees (the corner of an uncut input angle
// reappears recomputed from rounded Steiner points on its legs: offset by
// 1e6, features of 10, about 1e-8 degrees off). Otherwise throws
// MeshingError at the worst corner, the one with the largest shortfall
// (where the mesh is furthest from the guarantee, not the first found),
// with its angle and how many corners fall short.
void check_min_angles(const Mesh& mesh, const std::vector<InputCorner>& input_corners, double c);

}  // namespace nicemesh::detail
