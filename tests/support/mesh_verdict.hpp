// What every mesh the engine returns must satisfy (G1-G3), judged the same
// way by every suite that meshes: the exact checker first (G1 and G2 on the
// written coordinates), then the report's angles against the suite's bounds.
#pragma once

#include <algorithm>
#include <nicemesh/nicemesh.hpp>
#include <sstream>
#include <string>

namespace nicemesh::testsupport {

struct MeshBounds {
  double min_angle = 20.0;         // G3: c, or the smallest input angle below it (minus rounding slack)
  double max_angle = 90.0 + 1e-9;  // the report's floating-point largest angle
  // Rectilinear domains promise G2 exactly: no angle over 90 at all, not
  // even within the checker's rounding tolerance for slanted edges.
  bool exact_right_angles = false;
};

// Empty if the mesh has every property, else what fails (checker problems
// abridged to five). The checker's report goes to *report when given.
inline std::string mesh_problems(const Domain& domain, const Result& result, const MeshBounds& bounds,
                                 CheckReport* report = nullptr) {
  std::ostringstream s;
  s.precision(10);
  bool ok = true;
  auto fail = [&]() -> std::ostringstream& {
    s << (ok ? "" : "; ");
    ok = false;
    return s;
  };
  const CheckReport check = nicemesh::check(domain, result.mesh);
  if (!check.ok()) {
    fail() << "check() failed: valid=" << check.valid << " non_obtuse=" << check.non_obtuse
           << " obtuse_triangles=" << check.obtuse_triangles << "; problems:";
    const std::size_t shown = std::min<std::size_t>(check.problems.size(), 5);
    for (std::size_t k = 0; k < shown; ++k) s << "\n    " << check.problems[k];
    if (check.problems.size() > shown) s << "\n    ... " << check.problems.size() - shown << " more";
  }
  if (bounds.exact_right_angles && check.angles_over_90 != 0)
    fail() << check.angles_over_90 << " angles over 90 degrees (by up to " << check.max_angle_excess_deg
           << "), where G2 is exact";
  if (!(result.report.min_angle_deg >= bounds.min_angle))
    fail() << "min angle " << result.report.min_angle_deg << " < " << bounds.min_angle << " degrees";
  if (!(result.report.max_angle_deg <= bounds.max_angle))
    fail() << "max angle " << result.report.max_angle_deg << " > 90 degrees";
  if (result.mesh.triangles.empty()) fail() << "empty mesh";
  if (report != nullptr) *report = check;
  return s.str();
}

}  // namespace nicemesh::testsupport
