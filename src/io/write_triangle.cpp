// Triangle's .node/.ele/.poly output (https://www.cs.cmu.edu/~quake/triangle.html).
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "io/formats.hpp"
#include "io/output_file.hpp"

namespace nicemesh::io {
void write_triangle(const std::string& base, const Mesh& mesh) {
  // Node marker: the marker of a boundary edge at the vertex (the first
  // non-zero one), else 0 — Triangle's convention for boundary nodes.
  std::vector<int> node_marker(mesh.vertices.size(), 0);
  for (const BoundaryEdge& edge : mesh.boundary_edges) {
    for (std::uint32_t v : {edge.a, edge.b}) {
      if (v < node_marker.size() && node_marker[v] == 0) node_marker[v] = edge.marker;
    }
  }

  {
    OutputFile node(base + ".node");
    // The comment keeps num_input_vertices for read_triangle_mesh; Triangle
    // and other readers skip '#' lines.
    std::fprintf(node.get(), "# nicemesh mesh; num_input_vertices %u\n", mesh.num_input_vertices);
    std::fprintf(node.get(), "%zu 2 0 1\n", mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      std::fprintf(node.get(), "%zu %.17g %.17g %d\n", i + 1, mesh.vertices[i].x, mesh.vertices[i].y,
                   node_marker[i]);
    }
    node.close();
  }
  {
    OutputFile ele(base + ".ele");
    std::fprintf(ele.get(), "%zu 3 0\n", mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& t = mesh.triangles[i];
      std::fprintf(ele.get(), "%zu %u %u %u\n", i + 1, t[0] + 1, t[1] + 1, t[2] + 1);
    }
    ele.close();
  }
  {
    OutputFile poly(base + ".poly");
    std::fprintf(poly.get(), "0 2 0 1\n");  // the vertices are those of BASE.node
    std::fprintf(poly.get(), "%zu 1\n", mesh.boundary_edges.size());
    for (std::size_t i = 0; i < mesh.boundary_edges.size(); ++i) {
      const BoundaryEdge& e = mesh.boundary_edges[i];
      std::fprintf(poly.get(), "%zu %u %u %d\n", i + 1, e.a + 1, e.b + 1, e.marker);
    }
    std::fprintf(poly.get(), "0\n");  // no hole seeds: the mesh has no triangles in holes
    poly.close();
  }
}

}  // namespace nicemesh::io
