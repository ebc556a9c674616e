// The bad-input catalog (tests/data/bad): one defect per file, each with the
// exit status the CLI must return (2 = bad input, 1 = valid but unsupported)
// and a fragment its message must contain.
//
// Every row is checked twice: through the library (read_domain + validate,
// the exception type standing for the exit status) and end to end through
// the `nicemesh mesh FILE -o OUTDIR/base` command, which must also leave
// OUTDIR empty.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "domain/valid_domain.hpp"
#include "io/formats.hpp"

namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* file;
  int exit_status;       // 2: InputError, 1: UnsupportedError
  const char* fragment;  // must appear in the message
};

// clang-format off
const BadInput kCatalog[] = {
    // Malformed files (reader errors name the file and line or JSON path).
    {"empty.poly",                          2, "empty"},
    {"empty.json",                          2, "empty"},
    {"truncated.poly",                      2, "truncated.poly:4: truncated file"},
    {"truncated.msh",                       2, "truncated"},
    {"truncated.txt",                       2, "truncated.txt:7: truncated file"},
    {"missing_node.poly",                   2, "missing_node.node, which cannot be opened"},
    {"bad_header.poly",                     2, "bad_header.poly:1: number of vertices: expected an integer"},
    {"non_numeric.msh",                     2, "non_numeric.msh:6: y of point 1: expected a number, found 'zero'"},
    {"nan_coordinate.poly",                 2, "nan_coordinate.poly:4: x of vertex 3 is not finite"},
    {"inf_coordinate.txt",                  2, "inf_coordinate.txt:4: x of vertex 2 is not finite"},
    {"index_out_of_range.poly",             2, "index_out_of_range.poly:9: segment 3 of 4 refers to vertex 5"},
    {"unknown_extension.xyz",               2, "unknown input format '.xyz'"},
    {"syntax_error.json",                   2, "syntax_error.json:2: JSON syntax error"},
    {"linestring.geojson",                  2, "\"LineString\" is not a polygon"},
    {"string_coordinate.geojson",           2, "expected a number, found string at JSON path /coordinates/0/1/1"},
    {"cgshop_bad_index.instance.json",      2, "point index 7 out of range (4 points) at JSON path /region_boundary/3"},
    // Geometrically invalid domains (validation errors name indices and coordinates).
    {"bowtie.dat",                          2, "ring 0 self-intersects"},
    {"zero_area.dat",                       2, "ring 0 has zero area"},
    {"figure_eight.geojson",                2, "vertex 2 (5, 5) is visited twice"},
    {"two_vertex_ring.json",                2, "ring 1 has fewer than 3 distinct vertices"},
    {"touching_hole.json",                  2, "rings 0 and 1 touch: they share vertex 0 (0, 0)"},
    {"hole_on_outer_edge.json",             2, "vertex 4 (5, 0) lies on segment 0"},
    {"hole_outside.geojson",                2, "hole ring 1 is not inside the outer ring 0"},
    {"hole_in_hole.json",                   2, "hole ring 2 lies inside hole ring 1"},
    {"overlapping_holes.json",              2, "rings 1 and 2 cross"},
    {"overlapping_segments.txt",            2, "overlapping collinear segments"},
    {"t_junction.txt",                      2, "vertex 4 (5, 0) lies on segment 0"},
    {"dangling.poly",                       2, "segment 4 (vertex 0 (0, 0) - vertex 4 (5, 5)) has an open end at vertex 4 (5, 5)"},
    {"point_set.node",                      2, "no boundary: a point set has no domain"},
    {"seed_outside.poly",                   2, "hole seed 0 (20, 20) lies in no hole"},
    {"seed_on_segment.poly",                2, "hole seed 0 (5, 4) lies on segment 4"},
    // Valid, but beyond this version.
    {"cgshop_constraints.instance.json",    1, "has 1 additional constraints; interior constraints are not supported yet"},
    {"cgshop_interior_point.instance.json", 1, "point 4 (3, 4)); interior points not supported yet"},
    {"steiner_points.dat",                  1, "interior points not supported yet"},
    {"isolated_point.txt",                  1, "vertex 4 (3, 3)); interior points not supported yet"},
    {"interior_segment.poly",               1, "interior segments are not supported yet"},
};
// clang-format on

std::string bad_dir() { return std::string(NICEMESH_SOURCE_DIR) + "/tests/data/bad"; }

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string quote(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

class BadInputs : public ::testing::TestWithParam<BadInput> {};

TEST(BadInputCatalog, AtLeast24FilesAllListed) {
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(bad_dir())) {
    if (!entry.is_regular_file()) continue;
    ++files;
    const std::string name = entry.path().filename().string();
    bool listed = false;
    for (const BadInput& row : kCatalog) listed = listed || name == row.file;
    EXPECT_TRUE(listed) << name << " is in tests/data/bad but not in the catalog";
  }
  EXPECT_GE(files, 24u);
  EXPECT_EQ(files, std::size(kCatalog));
}

// The library: the exception type gives the exit status.
TEST_P(BadInputs, LibraryRejects) {
  const BadInput& row = GetParam();
  const std::string path = bad_dir() + "/" + row.file;
  int status = 0;
  std::string message;
  try {
    const nicemesh::Domain domain = nicemesh::io::read_domain(path);
    nicemesh::detail::validate(domain);
  } catch (const nicemesh::InputError& e) {
    status = 2;
    message = e.what();
  } catch (const nicemesh::UnsupportedError& e) {
    status = 1;
    message = e.what();
  }
  EXPECT_EQ(status, row.exit_status) << message;
  EXPECT_NE(message.find(row.fragment), std::string::npos) << "message: " << message;
}

// End to end: exit status, message on stderr, no output files.
TEST_P(BadInputs, CliRejectsAndWritesNothing) {
  const BadInput& row = GetParam();
  if (!fs::exists(NICEMESH_CLI)) GTEST_SKIP() << "CLI not built: " << NICEMESH_CLI;
  const fs::path work = fs::path(NICEMESH_BINARY_DIR) / "bad_inputs_test" / row.file;
  const fs::path out_dir = work / "out";
  fs::remove_all(work);
  fs::create_directories(out_dir);
  const fs::path err = work / "stderr.txt";
  const std::string input = bad_dir() + "/" + row.file;
  const std::string command = quote(NICEMESH_CLI) + " mesh " + quote(input) + " -o " +
                              quote((out_dir / "base").string()) + " >" +
                              quote((work / "stdout.txt").string()) + " 2>" + quote(err.string());
  const int raw = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(raw)) << command;
  const std::string stderr_text = read_text(err);
  EXPECT_EQ(WEXITSTATUS(raw), row.exit_status) << stderr_text;
  EXPECT_NE(stderr_text.find(row.fragment), std::string::npos) << "stderr: " << stderr_text;
  // The message names the input file.
  EXPECT_NE(stderr_text.find(row.file), std::string::npos) << "stderr: " << stderr_text;
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(out_dir)) left.push_back(entry.path().filename().string());
  EXPECT_TRUE(left.empty()) << "output left behind, e.g. " << (left.empty() ? "" : left.front());
}

std::string row_name(const ::testing::TestParamInfo<BadInput>& info) {
  std::string name = info.param.file;
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Catalog, BadInputs, ::testing::ValuesIn(kCatalog), row_name);

}  // namespace
