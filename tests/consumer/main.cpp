// Uses only the installed public header: meshes the unit square and checks
// the result with the library's exact checker. Exit 0 on success.
#include <exception>
#include <iostream>
#include <nicemesh/nicemesh.hpp>

int main() {
  try {
    const nicemesh::Domain square = nicemesh::Domain::from_rings({{{0, 0}, {1, 0}, {1, 1}, {0, 1}}});
    const nicemesh::Result result = nicemesh::mesh(square);
    const nicemesh::CheckReport report = nicemesh::check(square, result.mesh);
    std::cout << "consumer: " << result.mesh.vertices.size() << " vertices, " << result.mesh.triangles.size()
              << " triangles, valid " << report.valid << ", non-obtuse " << report.non_obtuse << '\n';
    for (const auto& problem : report.problems) std::cout << "consumer: problem: " << problem << '\n';
    if (result.mesh.triangles.empty() || !report.ok()) return 1;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "consumer: " << e.what() << '\n';
    return 1;
  }
}
