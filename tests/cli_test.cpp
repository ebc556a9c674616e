// End-to-end tests of the `nicemesh` command-line tool: exit statuses,
// atomic output (nothing written on failure), --format, and `check`.
//
// The tool is run as a child process (NICEMESH_CLI) in a fresh temporary
// directory per test, so the tests see exactly what a user would.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct RunResult {
  int exit_status = -1;
  std::string out;
  std::string err;
};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good()) << path;
}

std::string quote(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) {
    if (c == '\'') {
      quoted += "'\\''";
    } else {
      quoted += c;
    }
  }
  return quoted + "'";
}

// An L-shaped domain (8 x 8 minus the upper-right 4 x 4), rectilinear with
// integer coordinates, in Triangle's .poly format (1-based). No holes: these
// tests are about the tool, not about the engine's coverage.
constexpr const char* kLShapePoly = R"(# L-shape (hand-made for the CLI test)
6 2 0 0
1 0 0
2 8 0
3 8 4
4 4 4
5 4 8
6 0 8
6 0
1 1 2
2 2 3
3 3 4
4 4 5
5 5 6
6 6 1
0
)";

// A rectilinear figure eight: edge 4 (x = 2) crosses edge 1 (y = 0) at
// (2, 0), which no mesher may accept.
constexpr const char* kSelfCrossingPoly = R"(# self-crossing rectilinear ring
6 2 0 0
1 0 0
2 4 0
3 4 4
4 2 4
5 2 -2
6 0 -2
6 0
1 1 2
2 2 3
3 3 4
4 4 5
5 5 6
6 6 1
0
)";

// The counts in the header line of a Triangle .node or .ele file.
std::size_t header_count(const fs::path& path) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::size_t count = 0;
    if (fields >> count) return count;
  }
  return 0;
}

// Every run of the tool on these small inputs takes well under a second.
constexpr int kTimeoutSeconds = 60;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        fs::temp_directory_path() / ("nicemesh_cli_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add, ec);
    for (const auto& entry : fs::recursive_directory_iterator(dir_, ec)) {
      if (entry.is_directory(ec))
        fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add, ec);
    }
    fs::remove_all(dir_, ec);
  }

  // Runs the CLI with `args` in `cwd` (default: the test directory).
  RunResult run(const std::vector<std::string>& args, const fs::path& cwd = {}) const {
    const fs::path work = cwd.empty() ? dir_ : cwd;
    const fs::path out_file = dir_.parent_path() / (dir_.filename().string() + ".stdout");
    const fs::path err_file = dir_.parent_path() / (dir_.filename().string() + ".stderr");
    // coreutils' timeout turns a hanging run into a clear failure (status 124).
    std::string command = "cd " + quote(work.string()) + " && timeout " + std::to_string(kTimeoutSeconds) +
                          " " + quote(NICEMESH_CLI);
    for (const std::string& arg : args) command += " " + quote(arg);
    command += " >" + quote(out_file.string()) + " 2>" + quote(err_file.string());
    const int status = std::system(command.c_str());
    RunResult result;
    result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(out_file);
    result.err = read_text(err_file);
    fs::remove(out_file);
    fs::remove(err_file);
    return result;
  }

  // Names of all entries of `dir` (hidden temporaries included).
  static std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
    return names;
  }

  fs::path write_input(const std::string& name, const std::string& text, const fs::path& subdir = "in") {
    fs::create_directories(dir_ / subdir);
    const fs::path path = dir_ / subdir / name;
    write_text(path, text);
    return path;
  }

  fs::path make_dir(const std::string& name) {
    fs::create_directories(dir_ / name);
    return dir_ / name;
  }

  fs::path dir_;
};

// Every line of stderr carries the tool's prefix.
void expect_prefixed(const std::string& err) {
  std::istringstream lines(err);
  std::string line;
  while (std::getline(lines, line)) EXPECT_EQ(line.rfind("nicemesh: ", 0), 0u) << "stderr line: " << line;
}

TEST_F(CliTest, HelpAndVersionExitZero) {
  const RunResult help = run({"--help"});
  EXPECT_EQ(help.exit_status, 0);
  EXPECT_NE(help.out.find("usage:"), std::string::npos);
  EXPECT_NE(help.out.find("--max-area"), std::string::npos);
  EXPECT_NE(help.out.find("check DOMAIN BASE"), std::string::npos);
  EXPECT_EQ(run({"mesh", "--help"}).exit_status, 0);

  const RunResult version = run({"--version"});
  EXPECT_EQ(version.exit_status, 0);
  EXPECT_EQ(version.out.rfind("nicemesh ", 0), 0u) << version.out;
  // The version printed is the one the build declares.
  const std::string cmake = read_text(fs::path(NICEMESH_SOURCE_DIR) / "CMakeLists.txt");
  const std::string marker = "project(nicemesh VERSION ";
  const std::size_t at = cmake.find(marker);
  ASSERT_NE(at, std::string::npos);
  const std::string declared =
      cmake.substr(at + marker.size(), cmake.find_first_of(" )", at + marker.size()) - (at + marker.size()));
  EXPECT_EQ(version.out, "nicemesh " + declared + "\n");
}

TEST_F(CliTest, UsageErrorsExitTwoAndNameTheProblem) {
  const fs::path input = write_input("L.poly", kLShapePoly);
  const fs::path out = make_dir("out");
  struct Case {
    std::vector<std::string> args;
    std::string mentioned;
  };
  const std::vector<Case> cases = {
      {{}, "INPUT"},
      {{"mesh"}, "INPUT"},
      {{"--bogus", input.string()}, "--bogus"},
      {{input.string(), "--max-area", "0"}, "--max-area"},
      {{input.string(), "--max-area", "-1"}, "--max-area"},
      {{input.string(), "--max-area", "nan"}, "--max-area"},
      {{input.string(), "--max-area=inf"}, "--max-area"},
      {{input.string(), "--max-size", "1x"}, "--max-size"},
      {{input.string(), "--max-size"}, "--max-size"},
      {{input.string(), "-o"}, "-o"},
      {{input.string(), "--format", "msh,stl"}, "stl"},
      {{input.string(), "--format", ""}, "--format"},
      {{input.string(), input.string()}, "more than one"},
      {{"check", input.string()}, "check"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = c.args;
    const RunResult result = run(args, out);
    std::string shown;
    for (const std::string& a : args) shown += a + " ";
    EXPECT_EQ(result.exit_status, 2) << shown << "\n" << result.err;
    EXPECT_NE(result.err.find(c.mentioned), std::string::npos) << shown << "\nstderr: " << result.err;
    expect_prefixed(result.err);
  }
  EXPECT_TRUE(entries(out).empty()) << "a usage error wrote files";
}

TEST_F(CliTest, MissingOrMalformedInputExitsTwoAndWritesNothing) {
  const fs::path out = make_dir("out");
  RunResult missing = run({"mesh", (dir_ / "no-such-file.poly").string(), "-o", "out/"});
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_NE(missing.err.find("no-such-file.poly"), std::string::npos) << missing.err;

  const fs::path garbage = write_input("garbage.poly", "this is not a poly file\n");
  RunResult malformed = run({"mesh", garbage.string(), "-o", "out/", "--format", "all"});
  EXPECT_EQ(malformed.exit_status, 2) << malformed.err;
  EXPECT_NE(malformed.err.find("garbage.poly"), std::string::npos) << malformed.err;
  expect_prefixed(malformed.err);
  EXPECT_TRUE(entries(out).empty());
}

TEST_F(CliTest, RejectedDomainWritesNothing) {
  const fs::path crossing = write_input("crossing.poly", kSelfCrossingPoly);
  const fs::path out = make_dir("out");
  const RunResult result = run({"mesh", crossing.string(), "-o", "out/", "--format", "all"});
  EXPECT_EQ(result.exit_status, 2) << result.err;
  expect_prefixed(result.err);
  EXPECT_TRUE(entries(out).empty()) << "files left behind by a rejected input";
}

TEST_F(CliTest, FailedRunLeavesEarlierOutputsUntouched) {
  const fs::path input = write_input("L.poly", kLShapePoly);
  const fs::path crossing = write_input("crossing.poly", kSelfCrossingPoly);
  make_dir("out");
  ASSERT_EQ(run({input.string(), "-o", "out/result", "-q"}).exit_status, 0);
  const std::string node_before = read_text(dir_ / "out/result.node");
  const std::set<std::string> before = entries(dir_ / "out");

  EXPECT_NE(run({crossing.string(), "-o", "out/result", "--format", "all"}).exit_status, 0);
  EXPECT_EQ(entries(dir_ / "out"), before);
  EXPECT_EQ(read_text(dir_ / "out/result.node"), node_before);
}

// The failure policy (issue 3, G6) on a domain the engine cannot mesh with
// the guarantees: exit 1, a message saying what failed and where, and no
// file written. The domain (tests/data/refused) is a square at offset 1e6
// with a notch 4.7e-10 wide: its cells would have to be finer than the
// coordinates' spacing there (no known domain within issue 3's range is
// refused since session 32; the fuzzer's cut of 143 intervals, this
// test's domain before, meshes since the even-leaves cap is 1,024). Which
// corner a failed angle check names (the worst, not the first) is
// CheckMinAngles' test (src/mesh/quality_test.cpp).
TEST_F(CliTest, MeshingFailureExitsOneWithThePlaceAndWritesNothing) {
  const fs::path input =
      fs::path(NICEMESH_SOURCE_DIR) / "tests/data/refused/notch_below_coordinate_resolution.json";
  ASSERT_TRUE(fs::exists(input)) << input;
  make_dir("out");
  const RunResult result = run({"mesh", input.string(), "-o", "out/run", "--format", "all"});
  EXPECT_EQ(result.exit_status, 1) << result.err;
  expect_prefixed(result.err);
  EXPECT_NE(result.err.find("meshing failed"), std::string::npos) << result.err;
  EXPECT_NE(
      result.err.find("the quadtree would need cells smaller than the coordinates can represent exactly "
                      "near (1000005.000000, 1000010.000000)"),
      std::string::npos)
      << result.err;
  EXPECT_TRUE(fs::is_empty(dir_ / "out")) << "a failed run left files behind";
}

// --boundary-only: a CG:SHOP instance with interior points and a
// constraint is refused without it (exit 1, the message names the option,
// nothing written); with it the ring alone is meshed, the warnings say what
// was left out (stderr and the JSON report), and `check` needs the same
// option to read the domain the same way.
TEST_F(CliTest, BoundaryOnlyMeshesTheRegionBoundaryAndSaysWhatItLeftOut) {
  const fs::path input =
      write_input("inst.json", R"({"points_x":[0,8,8,0,3,5],"points_y":[0,0,8,8,3,5],)"
                               R"("region_boundary":[0,1,2,3],"additional_constraints":[[4,5]]})");
  make_dir("out");
  const RunResult refused = run({"mesh", input.string(), "-o", "out/inst"});
  EXPECT_EQ(refused.exit_status, 1) << refused.err;
  EXPECT_NE(refused.err.find("--boundary-only"), std::string::npos) << refused.err;
  EXPECT_TRUE(fs::is_empty(dir_ / "out")) << "a refused run left files behind";

  const RunResult meshed =
      run({"mesh", input.string(), "-o", "out/inst", "--boundary-only", "-f", "json", "-q"});
  ASSERT_EQ(meshed.exit_status, 0) << meshed.err;
  EXPECT_NE(
      meshed.err.find("warning: " + input.string() + ": left out the instance's 1 additional constraints"),
      std::string::npos)
      << meshed.err;
  EXPECT_NE(meshed.err.find("left out 2 points on no segment (the first is point 4 (3, 3))"),
            std::string::npos)
      << meshed.err;
  const std::string report = read_text(dir_ / "out/inst.json");
  EXPECT_NE(report.find("left out 2 points on no segment"), std::string::npos) << report;
  // The mesh's input vertices are the ring's four.
  EXPECT_NE(read_text(dir_ / "out/inst.node").find("num_input_vertices 4"), std::string::npos);

  const RunResult checked = run({"check", input.string(), "out/inst", "-b"});
  EXPECT_EQ(checked.exit_status, 0) << checked.err;
  EXPECT_NE(checked.out.find("\"valid\": true"), std::string::npos) << checked.out;
  EXPECT_EQ(run({"check", input.string(), "out/inst"}).exit_status, 1);
}

// --fine-boundary runs the long tooth crawl alone with the default cells
// (Options::grade_boundary off): on poly2tri's polygon_test_02.dat
// (tests/data/PROVENANCE.md) more triangles than the default's short
// crawl, on its star.dat more than the default's coarse cells; the JSON
// report says which run made the mesh, and every mesh passes `check`.
TEST_F(CliTest, FineBoundaryRunsTheLongCrawlAndTheReportSaysSo) {
  const fs::path input = fs::path(NICEMESH_SOURCE_DIR) / "tests/data/meshes/polygon_test_02.dat";
  make_dir("out");
  ASSERT_EQ(run({"mesh", input.string(), "-o", "out/graded", "-f", "json", "-q"}).exit_status, 0);
  const RunResult fine =
      run({"mesh", input.string(), "-o", "out/fine", "--fine-boundary", "-f", "json", "-q"});
  ASSERT_EQ(fine.exit_status, 0) << fine.err;
  const auto graded_report = nlohmann::json::parse(read_text(dir_ / "out/graded.json"));
  const auto fine_report = nlohmann::json::parse(read_text(dir_ / "out/fine.json"));
  EXPECT_EQ(graded_report["crawl_generations"], 16);
  EXPECT_EQ(fine_report["crawl_generations"], 1000);
  EXPECT_EQ(graded_report["coarse_cells"], false);  // no band beside the coarse cells above 25 degrees
  EXPECT_EQ(fine_report["coarse_cells"], false);
  EXPECT_LT(graded_report["triangles"].get<std::size_t>(), fine_report["triangles"].get<std::size_t>());
  for (const char* base : {"out/graded", "out/fine"}) {
    const RunResult checked = run({"check", input.string(), base});
    EXPECT_EQ(checked.exit_status, 0) << base << ": " << checked.out << checked.err;
  }
  EXPECT_EQ(run({"mesh", input.string(), "--fine-boundary=yes"}).exit_status, 2);

  // poly2tri's star.dat: the default's first run, with coarse boundary
  // cells, makes the mesh; --fine-boundary has the default cells.
  const fs::path star = fs::path(NICEMESH_SOURCE_DIR) / "tests/data/meshes/star.dat";
  ASSERT_EQ(run({"mesh", star.string(), "-o", "out/star", "-f", "json", "-q"}).exit_status, 0);
  ASSERT_EQ(
      run({"mesh", star.string(), "-o", "out/star_fine", "--fine-boundary", "-f", "json", "-q"}).exit_status,
      0);
  const auto star_report = nlohmann::json::parse(read_text(dir_ / "out/star.json"));
  const auto star_fine = nlohmann::json::parse(read_text(dir_ / "out/star_fine.json"));
  EXPECT_EQ(star_report["coarse_cells"], true);
  EXPECT_EQ(star_report["vertex_block"], 0);
  EXPECT_EQ(star_fine["vertex_block"], 3);
  EXPECT_EQ(star_fine["coarse_cells"], false);
  EXPECT_LT(star_report["triangles"].get<std::size_t>(), star_fine["triangles"].get<std::size_t>());
  for (const char* base : {"out/star", "out/star_fine"}) {
    const RunResult checked = run({"check", star.string(), base});
    EXPECT_EQ(checked.exit_status, 0) << base << ": " << checked.out << checked.err;
  }
}

TEST_F(CliTest, DefaultBaseIsInputStemInCurrentDirectory) {
  const fs::path input = write_input("L.poly", kLShapePoly);
  const fs::path work = make_dir("work");
  const RunResult result = run({input.string()}, work);
  ASSERT_EQ(result.exit_status, 0) << result.err;
  EXPECT_EQ(entries(work), (std::set<std::string>{"L.node", "L.ele", "L.poly"}));
  EXPECT_GT(header_count(work / "L.node"), 0u);
  EXPECT_GT(header_count(work / "L.ele"), 0u);
  // The input is untouched and no temporaries are left beside it.
  EXPECT_EQ(read_text(input), kLShapePoly);
  EXPECT_EQ(entries(dir_ / "in"), (std::set<std::string>{"L.poly"}));
}

TEST_F(CliTest, RefusesToOverwriteTheInput) {
  const fs::path input = write_input("L.poly", kLShapePoly);
  const RunResult result = run({"L.poly"}, dir_ / "in");
  EXPECT_EQ(result.exit_status, 2) << result.err;
  EXPECT_NE(result.err.find("overwrite"), std::string::npos) << result.err;
  EXPECT_EQ(read_text(input), kLShapePoly);
  EXPECT_EQ(entries(dir_ / "in"), (std::set<std::string>{"L.poly"}));
}

TEST_F(CliTest, SummaryOnStderrUnlessQuiet) {
  const fs::path input = write_input("L.poly", kLShapePoly);
  make_dir("out");
  const RunResult loud = run({"mesh", input.string(), "-o", "out/"});
  ASSERT_EQ(loud.exit_status, 0) << loud.err;
  expect_prefixed(loud.err);
  const std::size_t triangles = header_count(dir_ / "out/L.ele");
  EXPECT_NE(loud.err.find("6 vertices, 0 holes -> " + std::to_string(triangles) + " triangles"),
            std::string::npos)
      << loud.err;
  EXPECT_TRUE(loud.out.empty()) << "mesh must keep stdout clean: " << loud.out;

  const RunResult quiet = run({"mesh", input.string(), "-o", "out/", "--quiet"});
  ASSERT_EQ(quiet.exit_status, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("triangles"), std::string::npos) << quiet.err;
  std::istringstream lines(quiet.err);
  for (std::string line; std::getline(lines, line);) {
    EXPECT_EQ(line.rfind("nicemesh: warning: ", 0), 0u) << "only warnings with --quiet: " << line;
  }
}

TEST_F(CliTest, FormatListWritesExactlyTheRequestedFiles) {
  const fs::path input = write_input("L.poly", kLShapePoly);
  const fs::path some = make_dir("some");
  ASSERT_EQ(run({"mesh", input.string(), "-o", "some/", "--format", "msh,svg", "-q"}).exit_status, 0);
  EXPECT_EQ(entries(some), (std::set<std::string>{"L.node", "L.ele", "L.poly", "L.msh", "L.svg"}));
  EXPECT_NE(read_text(some / "L.msh").find("$MeshFormat\n4.1"), std::string::npos);
  EXPECT_NE(read_text(some / "L.svg").find("<svg"), std::string::npos);

  const fs::path all = make_dir("all");
  ASSERT_EQ(run({input.string(), "-o", "all/mesh", "--format=node,msh,msh22,vtu,svg,json", "-q"}).exit_status,
            0);
  EXPECT_EQ(entries(all), (std::set<std::string>{"mesh.node", "mesh.ele", "mesh.poly", "mesh.msh",
                                                 "mesh.v22.msh", "mesh.vtu", "mesh.svg", "mesh.json"}));
  EXPECT_NE(read_text(all / "mesh.v22.msh").find("$MeshFormat\n2.2"), std::string::npos);
  EXPECT_NE(read_text(all / "mesh.vtu").find("VTKFile"), std::string::npos);
  EXPECT_TRUE(nlohmann::json::accept(read_text(all / "mesh.json")));

  // An existing directory given without the trailing slash is a directory too.
  const fs::path plain = make_dir("plain");
  ASSERT_EQ(run({input.string(), "-o", "plain", "-q"}).exit_status, 0);
  EXPECT_EQ(entries(plain), (std::set<std::string>{"L.node", "L.ele", "L.poly"}));
}

TEST_F(CliTest, UnwritableOutputExitsNonZeroAndLeavesNothing) {
  const fs::path input = write_input("L.poly", kLShapePoly);

  // A directory that does not exist.
  RunResult absent = run({input.string(), "-o", (dir_ / "absent/base").string()});
  EXPECT_EQ(absent.exit_status, 2) << absent.err;
  EXPECT_FALSE(fs::exists(dir_ / "absent"));

  // A directory where nobody can create files, not even root.
  RunResult proc = run({input.string(), "-o", "/proc/", "--format", "all"});
  EXPECT_NE(proc.exit_status, 0) << proc.err;
  expect_prefixed(proc.err);

  // One target is a directory: fails before anything is written.
  const fs::path blocked = make_dir("blocked");
  fs::create_directories(blocked / "L.svg");
  RunResult clash = run({input.string(), "-o", "blocked/", "--format", "svg"});
  EXPECT_EQ(clash.exit_status, 2) << clash.err;
  EXPECT_EQ(entries(blocked), (std::set<std::string>{"L.svg"}));

  // A read-only directory (meaningless for root, who may write anyway).
  if (::geteuid() != 0) {
    const fs::path read_only = make_dir("read-only");
    fs::permissions(read_only, fs::perms::owner_read | fs::perms::owner_exec);
    RunResult denied = run({input.string(), "-o", "read-only/", "--format", "all"});
    EXPECT_NE(denied.exit_status, 0) << denied.err;
    fs::permissions(read_only, fs::perms::owner_all);
    EXPECT_TRUE(entries(read_only).empty());
  }
}

TEST_F(CliTest, CheckAcceptsTheMeshItWroteAndRejectsACorruptedOne) {
  const fs::path input = write_input("L.poly", kLShapePoly);
  make_dir("out");
  ASSERT_EQ(run({input.string(), "-o", "out/L", "-q"}).exit_status, 0);

  const RunResult good = run({"check", input.string(), "out/L"});
  ASSERT_EQ(good.exit_status, 0) << good.err << good.out;
  const nlohmann::json report = nlohmann::json::parse(good.out);
  EXPECT_TRUE(report.at("valid").get<bool>());
  EXPECT_TRUE(report.at("non_obtuse").get<bool>());
  EXPECT_EQ(report.at("obtuse_triangles").get<std::size_t>(), 0u);
  EXPECT_EQ(report.at("vertices").get<std::size_t>(), header_count(dir_ / "out/L.node"));
  EXPECT_EQ(report.at("triangles").get<std::size_t>(), header_count(dir_ / "out/L.ele"));
  EXPECT_LE(report.at("max_angle_deg").get<double>(), 90.0 + 1e-9);
  EXPECT_GT(report.at("min_angle_deg").get<double>(), 0.0);
  EXPECT_TRUE(report.at("problems").empty());

  // Drop the last triangle: the mesh no longer covers the domain.
  std::istringstream ele(read_text(dir_ / "out/L.ele"));
  std::vector<std::string> lines;
  for (std::string line; std::getline(ele, line);) {
    if (line.find_first_not_of(" \t\r") != std::string::npos && line[line.find_first_not_of(" \t")] != '#') {
      lines.push_back(line);
    }
  }
  ASSERT_GE(lines.size(), 3u);
  std::istringstream header(lines[0]);
  std::size_t triangles = 0;
  std::string rest;
  header >> triangles;
  std::getline(header, rest);
  ASSERT_EQ(triangles + 1, lines.size());
  std::string corrupted = std::to_string(triangles - 1) + rest + "\n";
  for (std::size_t k = 1; k + 1 < lines.size(); ++k) corrupted += lines[k] + "\n";
  write_text(dir_ / "out/L.ele", corrupted);

  const RunResult bad = run({"check", input.string(), "out/L"});
  EXPECT_EQ(bad.exit_status, 1) << bad.err << bad.out;
  const nlohmann::json bad_report = nlohmann::json::parse(bad.out);
  EXPECT_FALSE(bad_report.at("valid").get<bool>());
  EXPECT_EQ(bad_report.at("triangles").get<std::size_t>(), triangles - 1);
  EXPECT_FALSE(bad_report.at("problems").empty());

  // A triangle naming a vertex that does not exist: the file is bad, exit 2.
  std::string dangling = lines[0] + "\n1 0 1 999999\n";
  for (std::size_t k = 2; k < lines.size(); ++k) dangling += lines[k] + "\n";
  write_text(dir_ / "out/L.ele", dangling);
  const RunResult broken = run({"check", input.string(), "out/L"});
  EXPECT_EQ(broken.exit_status, 2) << broken.err << broken.out;
  expect_prefixed(broken.err);

  // Missing mesh files: exit 2, naming the file.
  const RunResult missing = run({"check", input.string(), "out/nothing"});
  EXPECT_EQ(missing.exit_status, 2);
  EXPECT_NE(missing.err.find("nothing.node"), std::string::npos) << missing.err;
}

// Every rectilinear CG:SHOP instance meshes with the guarantees (checker ok,
// every angle in [25, 90] degrees). Should one fail, it must fail cleanly:
// exit 1, nothing written (G6).
TEST_F(CliTest, CgshopOrthogonalInstancesMeshNicely) {
  const fs::path root = fs::path(NICEMESH_SOURCE_DIR) / "../shared/data/cgshop2025";
  if (!fs::exists(root)) GTEST_SKIP() << "shared data not found at " << root;
  std::vector<fs::path> instances;
  for (const char* sub : {"instances", "examples"})
    for (const auto& entry : fs::directory_iterator(root / sub)) {
      const std::string name = entry.path().filename().string();
      if (name.find("ortho") != std::string::npos && name.find(".instance.json") != std::string::npos)
        instances.push_back(entry.path());
    }
  std::sort(instances.begin(), instances.end());
  ASSERT_GE(instances.size(), 10u);
  int meshed_count = 0;
  for (const fs::path& instance : instances) {
    const std::string stem = instance.filename().string().substr(0, instance.filename().string().size() - 5);
    const fs::path out = dir_ / ("out-" + stem);
    make_dir(out.filename().string());
    const RunResult meshed =
        run({"mesh", instance.string(), "-o", out.string() + "/", "--format", "json", "-q"});
    const fs::path base = out / stem;
    if (meshed.exit_status == 0) {
      ++meshed_count;
      const RunResult checked = run({"check", instance.string(), base.string()});
      EXPECT_EQ(checked.exit_status, 0) << instance << checked.out << checked.err;
      const auto report = nlohmann::json::parse(read_text(base.string() + ".json"));
      EXPECT_GE(report.at("min_angle_deg").get<double>(), 25.0) << instance;
      EXPECT_LE(report.at("max_angle_deg").get<double>(), 90.0) << instance;
    } else {
      EXPECT_EQ(meshed.exit_status, 1) << instance << meshed.err;
      EXPECT_NE(meshed.err.find("meshing failed"), std::string::npos) << meshed.err;
      EXPECT_TRUE(fs::is_empty(out)) << instance << ": a failed run left files behind";
    }
    EXPECT_EQ(meshed.exit_status, 0) << instance << ": " << meshed.err;
  }
  std::printf("rectilinear CG:SHOP instances meshed: %d of %zu\n", meshed_count, instances.size());
}

}  // namespace
