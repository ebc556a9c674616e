// VTK XML UnstructuredGrid (.vtu), ASCII, for ParaView/VisIt/meshio.
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

#include "geometry/predicates.hpp"
#include "io/formats.hpp"
#include "io/output_file.hpp"

namespace nicemesh::io {
void write_vtu(const std::string& path, const Mesh& mesh) {
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (std::uint32_t v : mesh.triangles[i]) {
      if (v >= mesh.vertices.size()) {
        throw Error("triangle " + std::to_string(i) + " refers to vertex " + std::to_string(v) +
                    " out of range (" + std::to_string(mesh.vertices.size()) + " vertices)");
      }
    }
  }
  OutputFile file(path);
  std::FILE* out = file.get();
  std::fprintf(out,
               "<?xml version=\"1.0\"?>\n"
               "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
               "  <UnstructuredGrid>\n"
               "    <Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n"
               "      <Points>\n"
               "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n",
               mesh.vertices.size(), mesh.triangles.size());
  for (const Point& p : mesh.vertices) std::fprintf(out, "%.17g %.17g 0\n", p.x, p.y);
  std::fprintf(out,
               "        </DataArray>\n"
               "      </Points>\n"
               "      <Cells>\n"
               "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (const auto& t : mesh.triangles) std::fprintf(out, "%u %u %u\n", t[0], t[1], t[2]);
  std::fprintf(out,
               "        </DataArray>\n"
               "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t i = 1; i <= mesh.triangles.size(); ++i) std::fprintf(out, "%zu\n", 3 * i);
  std::fprintf(out,
               "        </DataArray>\n"
               "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
  // 5 = VTK_TRIANGLE.
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) std::fputs("5\n", out);
  std::fprintf(out,
               "        </DataArray>\n"
               "      </Cells>\n"
               "      <CellData Scalars=\"max_angle_deg\">\n"
               "        <DataArray type=\"Float64\" Name=\"max_angle_deg\" format=\"ascii\">\n");
  for (const auto& t : mesh.triangles) {
    const Point &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double max_angle =
        std::max({geometry::angle_deg(a, b, c), geometry::angle_deg(b, c, a), geometry::angle_deg(c, a, b)});
    std::fprintf(out, "%.9g\n", max_angle);  // a colour value, not geometry
  }
  std::fprintf(out,
               "        </DataArray>\n"
               "      </CellData>\n"
               "    </Piece>\n"
               "  </UnstructuredGrid>\n"
               "</VTKFile>\n");
  file.close();
}

}  // namespace nicemesh::io
