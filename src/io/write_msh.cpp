// Gmsh MSH 4.1 and 2.2 ASCII output
// (https://gmsh.info/doc/texinfo/gmsh.html#MSH-file-format).
//
// Layout: one surface entity (tag 1) holding all nodes and all triangles,
// physical surface 1 "domain"; one curve entity per boundary marker holding
// that marker's boundary edges as 2-node lines, each with its own physical
// curve "marker_<m>". Physical curve tags are the markers themselves when all
// markers are positive (what a FEM user sets boundary conditions by), else
// 1, 2, ... in increasing marker order; the name always carries the marker.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "io/formats.hpp"
#include "io/output_file.hpp"

namespace nicemesh::io {
namespace {


struct Box {
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  void add(const Point& p) {
    min_x = std::min(min_x, p.x), min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x), max_y = std::max(max_y, p.y);
  }
  // An empty box is written as the origin.
  Box finite() const { return min_x <= max_x ? *this : Box{0, 0, 0, 0}; }
};

// The boundary edges grouped by marker, with each group's tags.
struct CurveGroup {
  int marker = 0;
  int tag = 0;  // curve entity tag = physical curve tag
  std::vector<const BoundaryEdge*> edges;
  Box box;
};

std::vector<CurveGroup> group_by_marker(const Mesh& mesh) {
  std::map<int, CurveGroup> by_marker;
  for (const BoundaryEdge& edge : mesh.boundary_edges) {
    if (edge.a >= mesh.vertices.size() || edge.b >= mesh.vertices.size()) {
      throw Error("boundary edge (" + std::to_string(edge.a) + ", " + std::to_string(edge.b) +
                  ") refers to a vertex out of range (" + std::to_string(mesh.vertices.size()) +
                  " vertices)");
    }
    CurveGroup& group = by_marker[edge.marker];
    group.marker = edge.marker;
    group.edges.push_back(&edge);
    group.box.add(mesh.vertices[edge.a]);
    group.box.add(mesh.vertices[edge.b]);
  }
  std::vector<CurveGroup> groups;
  for (auto& [marker, group] : by_marker) groups.push_back(std::move(group));
  const bool all_positive =
      std::all_of(groups.begin(), groups.end(), [](const CurveGroup& g) { return g.marker > 0; });
  for (std::size_t i = 0; i < groups.size(); ++i) {
    groups[i].tag = all_positive ? groups[i].marker : static_cast<int>(i + 1);
  }
  return groups;
}

void check_triangles(const Mesh& mesh) {
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (std::uint32_t v : mesh.triangles[i]) {
      if (v >= mesh.vertices.size()) {
        throw Error("triangle " + std::to_string(i) + " refers to vertex " + std::to_string(v) +
                    " out of range (" + std::to_string(mesh.vertices.size()) + " vertices)");
      }
    }
  }
}

void write_physical_names(std::FILE* out, const std::vector<CurveGroup>& groups) {
  std::fprintf(out, "$PhysicalNames\n%zu\n", groups.size() + 1);
  for (const CurveGroup& g : groups) std::fprintf(out, "1 %d \"marker_%d\"\n", g.tag, g.marker);
  std::fprintf(out, "2 1 \"domain\"\n$EndPhysicalNames\n");
}

}  // namespace

void write_msh41(const std::string& path, const Mesh& mesh) {
  check_triangles(mesh);
  const std::vector<CurveGroup> groups = group_by_marker(mesh);
  Box all;
  for (const Point& p : mesh.vertices) all.add(p);
  all = all.finite();

  OutputFile file(path);
  std::FILE* out = file.get();
  std::fprintf(out, "$MeshFormat\n4.1 0 %zu\n$EndMeshFormat\n", sizeof(double));
  write_physical_names(out, groups);

  // numPoints numCurves numSurfaces numVolumes; points omitted.
  std::fprintf(out, "$Entities\n0 %zu 1 0\n", groups.size());
  for (const CurveGroup& g : groups) {
    const Box b = g.box.finite();
    std::fprintf(out, "%d %.17g %.17g 0 %.17g %.17g 0 1 %d 0\n", g.tag, b.min_x, b.min_y, b.max_x, b.max_y,
                 g.tag);
  }
  std::fprintf(out, "1 %.17g %.17g 0 %.17g %.17g 0 1 1 %zu", all.min_x, all.min_y, all.max_x, all.max_y,
               groups.size());
  for (const CurveGroup& g : groups) std::fprintf(out, " %d", g.tag);
  std::fprintf(out, "\n$EndEntities\n");

  // All nodes in one block on the surface entity, tags 1..N.
  const std::size_t n = mesh.vertices.size();
  std::fprintf(out, "$Nodes\n%d %zu %zu %zu\n", n > 0 ? 1 : 0, n, n > 0 ? std::size_t{1} : 0, n);
  if (n > 0) {
    std::fprintf(out, "2 1 0 %zu\n", n);
    for (std::size_t i = 1; i <= n; ++i) std::fprintf(out, "%zu\n", i);
    for (const Point& p : mesh.vertices) std::fprintf(out, "%.17g %.17g 0\n", p.x, p.y);
  }
  std::fprintf(out, "$EndNodes\n");

  // Element tags: the lines of each curve first, then the triangles.
  const std::size_t num_lines = mesh.boundary_edges.size();
  const std::size_t num_elements = num_lines + mesh.triangles.size();
  const std::size_t blocks = groups.size() + (mesh.triangles.empty() ? 0 : 1);
  std::fprintf(out, "$Elements\n%zu %zu %zu %zu\n", blocks, num_elements,
               num_elements > 0 ? std::size_t{1} : 0, num_elements);
  std::size_t tag = 1;
  for (const CurveGroup& g : groups) {
    std::fprintf(out, "1 %d 1 %zu\n", g.tag, g.edges.size());
    for (const BoundaryEdge* e : g.edges) std::fprintf(out, "%zu %u %u\n", tag++, e->a + 1, e->b + 1);
  }
  if (!mesh.triangles.empty()) {
    std::fprintf(out, "2 1 2 %zu\n", mesh.triangles.size());
    for (const auto& t : mesh.triangles)
      std::fprintf(out, "%zu %u %u %u\n", tag++, t[0] + 1, t[1] + 1, t[2] + 1);
  }
  std::fprintf(out, "$EndElements\n");
  file.close();
}

void write_msh22(const std::string& path, const Mesh& mesh) {
  check_triangles(mesh);
  const std::vector<CurveGroup> groups = group_by_marker(mesh);

  OutputFile file(path);
  std::FILE* out = file.get();
  std::fprintf(out, "$MeshFormat\n2.2 0 %zu\n$EndMeshFormat\n", sizeof(double));
  write_physical_names(out, groups);

  std::fprintf(out, "$Nodes\n%zu\n", mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    std::fprintf(out, "%zu %.17g %.17g 0\n", i + 1, mesh.vertices[i].x, mesh.vertices[i].y);
  }
  std::fprintf(out, "$EndNodes\n");

  // elm-number elm-type number-of-tags physical-tag elementary-tag nodes...
  std::fprintf(out, "$Elements\n%zu\n", mesh.boundary_edges.size() + mesh.triangles.size());
  std::size_t tag = 1;
  for (const CurveGroup& g : groups) {
    for (const BoundaryEdge* e : g.edges) {
      std::fprintf(out, "%zu 1 2 %d %d %u %u\n", tag++, g.tag, g.tag, e->a + 1, e->b + 1);
    }
  }
  for (const auto& t : mesh.triangles) {
    std::fprintf(out, "%zu 2 2 1 1 %u %u %u\n", tag++, t[0] + 1, t[1] + 1, t[2] + 1);
  }
  std::fprintf(out, "$EndElements\n");
  file.close();
}

}  // namespace nicemesh::io
