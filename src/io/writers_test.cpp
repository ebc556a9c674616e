#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nicemesh/nicemesh.hpp>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "io/formats.hpp"
#include "mesh/quality.hpp"

namespace nicemesh::io {
namespace {

std::string output_dir() {
  const std::string dir = std::string(NICEMESH_BINARY_DIR) + "/test_output/writers";
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

// An n x n grid of [0,n]^2 cut into right triangles, with the boundary
// edges marked by side: bottom 1, right 2, top 3, left 4.
Mesh grid_mesh(std::uint32_t n) {
  Mesh mesh;
  auto id = [n](std::uint32_t i, std::uint32_t j) { return j * (n + 1) + i; };
  for (std::uint32_t j = 0; j <= n; ++j) {
    for (std::uint32_t i = 0; i <= n; ++i) mesh.vertices.push_back({double(i), double(j)});
  }
  for (std::uint32_t j = 0; j < n; ++j) {
    for (std::uint32_t i = 0; i < n; ++i) {
      mesh.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      mesh.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  for (std::uint32_t k = 0; k < n; ++k) {
    mesh.boundary_edges.push_back({id(k, 0), id(k + 1, 0), 0, 1});
    mesh.boundary_edges.push_back({id(n, k), id(n, k + 1), 1, 2});
    mesh.boundary_edges.push_back({id(n - k, n), id(n - k - 1, n), 2, 3});
    mesh.boundary_edges.push_back({id(0, n - k), id(0, n - k - 1), 3, 4});
  }
  mesh.num_input_vertices = 4;
  return mesh;
}

std::uint64_t bits(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(Writers, TriangleRoundTripIsBitExact) {
  Mesh mesh;
  mesh.vertices = {{0.1, 1.0 / 3},
                   {-0.0, 1e-310},  // negative zero and a subnormal
                   {1e300, -123456.789e10},
                   {std::nextafter(1.0, 2.0), std::nextafter(-1.0, 0.0)},
                   {M_PI, -std::numeric_limits<double>::min()}};
  mesh.triangles = {{0, 1, 2}, {2, 3, 4}, {4, 0, 1}};
  mesh.boundary_edges = {{0, 1, 0, 5}, {1, 2, 1, -3}, {3, 4, 2, 0}};
  mesh.num_input_vertices = 3;
  const std::string base = output_dir() + "/round_trip";
  write_triangle(base, mesh);
  const Mesh back = read_triangle_mesh(base);

  ASSERT_EQ(back.vertices.size(), mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    EXPECT_EQ(bits(back.vertices[i].x), bits(mesh.vertices[i].x)) << "vertex " << i;
    EXPECT_EQ(bits(back.vertices[i].y), bits(mesh.vertices[i].y)) << "vertex " << i;
  }
  EXPECT_EQ(back.triangles, mesh.triangles);
  ASSERT_EQ(back.boundary_edges.size(), mesh.boundary_edges.size());
  for (std::size_t i = 0; i < mesh.boundary_edges.size(); ++i) {
    EXPECT_EQ(back.boundary_edges[i].a, mesh.boundary_edges[i].a);
    EXPECT_EQ(back.boundary_edges[i].b, mesh.boundary_edges[i].b);
    EXPECT_EQ(back.boundary_edges[i].marker, mesh.boundary_edges[i].marker);
  }
  EXPECT_EQ(back.num_input_vertices, 3u);

  // The node markers come from the boundary edges (first non-zero one).
  const std::string node = read_text(base + ".node");
  EXPECT_NE(node.find("\n5 2 0 1\n"), std::string::npos) << node;
  EXPECT_NE(node.find("\n2 -0 "), std::string::npos) << node;  // vertex 2 (1-based) keeps its sign
  EXPECT_NE(node.find(" 5\n3 "), std::string::npos) << node;   // and marker 5 of edge (0, 1)
}

TEST(Writers, ReadsZeroBasedTriangleFilesWithCommentsAndAttributes) {
  const std::string base = output_dir() + "/zero_based";
  write_text(base + ".node",
             "# a comment line\n"
             "4 2 1 1  # header with one attribute\n"
             "0 0 0 7.5 1\n1 1 0 7.5 1\n\n2 1 1 7.5 0\n3 0 1 7.5 1\n");
  write_text(base + ".ele", "2 3 0\n0 0 1 2\n1 0 2 3\n");
  std::filesystem::remove(base + ".poly");
  const Mesh mesh = read_triangle_mesh(base);
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[2], (Point{1, 1}));
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[1], (std::array<std::uint32_t, 3>{0, 2, 3}));
  EXPECT_TRUE(mesh.boundary_edges.empty());
}

void expect_input_error(const std::string& base, const std::string& where) {
  try {
    read_triangle_mesh(base);
    ADD_FAILURE() << "no InputError for " << base << ", expected one at " << where;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
  }
}

TEST(Writers, MalformedTriangleMeshNamesFileAndLine) {
  const std::string base = output_dir() + "/malformed";
  std::filesystem::remove(base + ".poly");
  write_text(base + ".node", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");
  write_text(base + ".ele", "1 3 0\n1 1 2 4\n");  // node 4 does not exist
  expect_input_error(base, base + ".ele:2: node number 4 out of range");
  write_text(base + ".ele", "2 3 0\n1 1 2 3\n");  // a triangle missing
  expect_input_error(base, base + ".ele:2: unexpected end of file");
  write_text(base + ".ele", "1 3 0\n1 1 2 3\n");
  write_text(base + ".node", "3 2 0 0\n1 0 0\n2 1 zero\n3 0 1\n");
  expect_input_error(base, base + ".node:3: expected a finite number y");
  write_text(base + ".node", "3 2 0 0\n1 0 0\n3 1 0\n2 0 1\n");
  expect_input_error(base, base + ".node:3: vertex number 3 out of sequence");
  write_text(base + ".node", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n");
  write_text(base + ".poly", "0 2 0 1\n1 1\n1 1 2\n");  // marker missing
  expect_input_error(base, base + ".poly:3:");
  std::filesystem::remove(base + ".poly");
  EXPECT_EQ(read_triangle_mesh(base).triangles.size(), 1u);
  expect_input_error(output_dir() + "/does_not_exist", "does_not_exist.node");
}

// Runs a shell command, returns its exit status and its output (stdout and
// stderr together).
int run(const std::string& command, std::string& output) {
  output.clear();
  std::FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return -1;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
  const int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// gmsh parses the file and reports node and element counts; it converts it
// to the other MSH version, whose physical names must survive. gmsh must be
// installed (CI installs it): a missing gmsh fails the test.
void expect_gmsh_reads(const std::string& path, const Mesh& mesh, const char* convert_to) {
  const std::string converted = path + ".converted.msh";
  std::filesystem::remove(converted);
  std::string output;
  const int status =
      run("gmsh '" + path + "' -0 -o '" + converted + "' -format " + convert_to + " -nopopup", output);
  ASSERT_EQ(status, 0) << "gmsh failed or is not installed (apt-get install gmsh):\n" << output;
  EXPECT_EQ(output.find("Error"), std::string::npos) << output;
  EXPECT_EQ(output.find("Warning"), std::string::npos) << output;
  std::smatch match;
  ASSERT_TRUE(std::regex_search(output, match, std::regex(R"((\d+) nodes)"))) << output;
  EXPECT_EQ(std::stoul(match[1]), mesh.vertices.size()) << output;
  ASSERT_TRUE(std::regex_search(output, match, std::regex(R"((\d+) elements)"))) << output;
  EXPECT_EQ(std::stoul(match[1]), mesh.triangles.size() + mesh.boundary_edges.size()) << output;

  const std::string text = read_text(converted);
  for (const char* name : {"\"domain\"", "\"marker_1\"", "\"marker_2\"", "\"marker_3\"", "\"marker_4\""}) {
    EXPECT_NE(text.find(name), std::string::npos) << name << " lost in " << converted;
  }
}

TEST(Writers, GmshReadsMsh41) {
  const Mesh mesh = grid_mesh(3);
  const std::string path = output_dir() + "/grid41.msh";
  write_msh41(path, mesh);
  const std::string text = read_text(path);
  EXPECT_EQ(text.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n", 0), 0u);
  EXPECT_NE(text.find("$Entities\n0 4 1 0\n"), std::string::npos);
  expect_gmsh_reads(path, mesh, "msh22");
}

TEST(Writers, GmshReadsMsh22) {
  const Mesh mesh = grid_mesh(3);
  const std::string path = output_dir() + "/grid22.msh";
  write_msh22(path, mesh);
  EXPECT_EQ(read_text(path).rfind("$MeshFormat\n2.2 0 8\n$EndMeshFormat\n", 0), 0u);
  expect_gmsh_reads(path, mesh, "msh41");
}

// A minimal XML well-formedness check: every start tag is closed in order;
// returns the number of elements per tag name, or sets `error`.
std::map<std::string, std::size_t> xml_elements(const std::string& text, std::string& error) {
  std::map<std::string, std::size_t> count;
  std::vector<std::string> open;
  std::size_t pos = 0;
  while ((pos = text.find('<', pos)) != std::string::npos) {
    if (text.compare(pos, 2, "<?") == 0) {
      pos = text.find("?>", pos);
      if (pos == std::string::npos) break;
      continue;
    }
    if (text.compare(pos, 4, "<!--") == 0) {
      pos = text.find("-->", pos);
      if (pos == std::string::npos) break;
      continue;
    }
    // The end of the tag, skipping '>' inside quoted attribute values.
    std::size_t end = pos + 1;
    char quote = 0;
    for (; end < text.size(); ++end) {
      if (quote != 0) {
        if (text[end] == quote) quote = 0;
      } else if (text[end] == '"' || text[end] == '\'') {
        quote = text[end];
      } else if (text[end] == '>') {
        break;
      }
    }
    if (end >= text.size()) {
      error = "unterminated tag at " + std::to_string(pos);
      return count;
    }
    const bool closing = text[pos + 1] == '/';
    const bool self_closing = text[end - 1] == '/';
    const std::size_t name_start = pos + (closing ? 2 : 1);
    const std::size_t name_end = text.find_first_of(" \t\n/>", name_start);
    const std::string name = text.substr(name_start, name_end - name_start);
    if (closing) {
      if (open.empty() || open.back() != name) {
        error = "</" + name + "> does not close <" + (open.empty() ? "" : open.back()) + ">";
        return count;
      }
      open.pop_back();
    } else {
      ++count[name];
      if (!self_closing) open.push_back(name);
    }
    pos = end + 1;
  }
  if (!open.empty()) error = "<" + open.back() + "> is not closed";
  return count;
}

// The whitespace-separated numbers of the DataArray named `name`.
std::vector<double> data_array(const std::string& text, const std::string& name) {
  const std::size_t at = text.find("Name=\"" + name + "\"");
  if (at == std::string::npos) return {};
  const std::size_t start = text.find('>', at) + 1;
  const std::size_t end = text.find("</DataArray>", start);
  std::istringstream in(text.substr(start, end - start));
  std::vector<double> values;
  double v;
  while (in >> v) values.push_back(v);
  return values;
}

TEST(Writers, VtuIsWellFormedWithConsistentCounts) {
  const Mesh mesh = grid_mesh(4);
  const std::string path = output_dir() + "/grid.vtu";
  write_vtu(path, mesh);
  const std::string text = read_text(path);
  std::string error;
  const auto elements = xml_elements(text, error);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_EQ(elements.at("VTKFile"), 1u);
  EXPECT_EQ(elements.at("Piece"), 1u);
  EXPECT_EQ(elements.at("DataArray"), 5u);
  EXPECT_NE(text.find("NumberOfPoints=\"25\" NumberOfCells=\"32\""), std::string::npos);

  const std::vector<double> connectivity = data_array(text, "connectivity");
  ASSERT_EQ(connectivity.size(), 3 * mesh.triangles.size());
  for (std::size_t i = 0; i < connectivity.size(); ++i) {
    EXPECT_EQ(connectivity[i], mesh.triangles[i / 3][i % 3]);
  }
  const std::vector<double> offsets = data_array(text, "offsets");
  ASSERT_EQ(offsets.size(), mesh.triangles.size());
  EXPECT_EQ(offsets.back(), 3.0 * mesh.triangles.size());
  const std::vector<double> types = data_array(text, "types");
  ASSERT_EQ(types.size(), mesh.triangles.size());
  for (double t : types) EXPECT_EQ(t, 5.0);
  const std::vector<double> max_angle = data_array(text, "max_angle_deg");
  ASSERT_EQ(max_angle.size(), mesh.triangles.size());
  for (double a : max_angle) EXPECT_NEAR(a, 90.0, 1e-9);
}

TEST(Writers, SvgIsWellFormedWithOneSubpathPerTriangleAndLegend) {
  Mesh mesh = grid_mesh(5);
  // One obtuse triangle in the corner: drawn black.
  mesh.vertices.push_back({-1, -0.1});
  mesh.triangles.push_back({static_cast<std::uint32_t>(mesh.vertices.size() - 1), 1, 0});
  // And a right angle that rounding made obtuse by about 6e-11 degrees
  // (accepted by G2's tolerance): drawn as 90 degrees, counted apart.
  const auto o = static_cast<std::uint32_t>(mesh.vertices.size());
  mesh.vertices.push_back({10, 10});
  mesh.vertices.push_back({11, 10});
  mesh.vertices.push_back({10 - 1e-12, 11});
  mesh.triangles.push_back({o, o + 1, o + 2});
  const std::string path = output_dir() + "/grid.svg";
  write_svg(path, mesh);
  const std::string text = read_text(path);
  std::string error;
  const auto elements = xml_elements(text, error);
  ASSERT_TRUE(error.empty()) << error;
  EXPECT_EQ(elements.at("svg"), 1u);
  EXPECT_GE(elements.at("text"), 4u);

  const std::size_t group = text.find("<g id=\"triangles\"");
  ASSERT_NE(group, std::string::npos);
  const std::string triangles = text.substr(group, text.find("</g>", group) - group);
  std::size_t subpaths = 0;
  for (char c : triangles) subpaths += c == 'M' ? 1 : 0;
  EXPECT_EQ(subpaths, mesh.triangles.size());
  EXPECT_NE(triangles.find("fill=\"#000000\""), std::string::npos) << "the obtuse triangle is not black";
  EXPECT_NE(text.find(std::to_string(mesh.triangles.size()) + " triangles"), std::string::npos);
  EXPECT_NE(text.find("1 obtuse, 1 right within 1e-7"), std::string::npos);
  std::size_t black = 0;
  for (std::size_t at = triangles.find("fill=\"#000000\""); at < triangles.size();
       at = triangles.find("fill=\"#000000\"", at + 1))
    for (std::size_t m = at; m < triangles.size() && triangles[m] != '/'; ++m)
      black += triangles[m] == 'M' ? 1 : 0;
  EXPECT_EQ(black, 1u) << "only the triangle obtuse beyond the tolerance is black";
  EXPECT_NE(text.find("id=\"boundary\""), std::string::npos);
}

TEST(Writers, JsonReportParsesBackWithAllFields) {
  Result result;
  result.mesh = grid_mesh(2);
  detail::compute_quality(result.mesh, result.report);
  result.report.stage_seconds = {{"quadtree", 0.25}, {"regions", 0.5}, {"quadtree", 0.125}};
  result.report.warnings = {"dropped duplicate vertex 3 (1, 2)"};
  const std::string path = output_dir() + "/report.json";
  write_report_json(path, result);

  const nlohmann::json json = nlohmann::json::parse(read_text(path));
  for (const char* field : {"vertices", "triangles", "steiner_points", "min_angle_deg", "max_angle_deg",
                            "min_steiner_angle_deg", "angle_histogram", "stage_seconds", "warnings"}) {
    EXPECT_TRUE(json.contains(field)) << field;
  }
  EXPECT_EQ(json["vertices"], 9);
  EXPECT_EQ(json["triangles"], 8);
  EXPECT_EQ(json["steiner_points"], 5);
  EXPECT_DOUBLE_EQ(json["min_angle_deg"].get<double>(), result.report.min_angle_deg);
  EXPECT_DOUBLE_EQ(json["max_angle_deg"].get<double>(), result.report.max_angle_deg);
  EXPECT_EQ(json["angle_histogram"]["bin_width_deg"], 5);
  const auto counts = json["angle_histogram"]["counts"].get<std::vector<std::size_t>>();
  ASSERT_EQ(counts.size(), 36u);
  std::size_t total = 0;
  for (std::size_t c : counts) total += c;
  EXPECT_EQ(total, 3 * result.mesh.triangles.size());
  EXPECT_EQ(counts[9], 16u);  // 45 degrees: [45, 50)
  EXPECT_EQ(counts[18], 8u);  // 90 degrees: [90, 95)
  EXPECT_DOUBLE_EQ(json["stage_seconds"]["quadtree"].get<double>(), 0.375);
  EXPECT_DOUBLE_EQ(json["stage_seconds"]["regions"].get<double>(), 0.5);
  EXPECT_EQ(json["warnings"].size(), 1u);
  EXPECT_EQ(json["warnings"][0], "dropped duplicate vertex 3 (1, 2)");
}

TEST(Writers, UnwritablePathThrows) {
  const Mesh mesh = grid_mesh(1);
  const std::string missing = output_dir() + "/no/such/dir/out";
  EXPECT_THROW(write_triangle(missing, mesh), Error);
  EXPECT_THROW(write_msh41(missing + ".msh", mesh), Error);
  EXPECT_THROW(write_msh22(missing + ".msh", mesh), Error);
  EXPECT_THROW(write_vtu(missing + ".vtu", mesh), Error);
  EXPECT_THROW(write_svg(missing + ".svg", mesh), Error);
  EXPECT_THROW(write_report_json(missing + ".json", Result{}), Error);
  // A full disk: the error shows when the buffered data is flushed.
  if (std::filesystem::exists("/dev/full")) {
    EXPECT_THROW(write_vtu("/dev/full", grid_mesh(30)), Error);
  }
}

}  // namespace
}  // namespace nicemesh::io
