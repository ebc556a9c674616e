// The readers on the real data of ../shared/data, checked against INDEX.csv,
// plus small hand-written files for each format's corner cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "domain/valid_domain.hpp"
#include "io/formats.hpp"
#include "support/index_csv.hpp"

namespace nicemesh::io {
namespace {

namespace fs = std::filesystem;

using testdata::data_dir;
using Row = testdata::IndexRow;

// key: "collection/file"
std::map<std::string, Row> read_index() {
  std::map<std::string, Row> rows;
  for (Row& row : testdata::read_index_rows()) {
    const std::string key = row["collection"] + "/" + row["file"];
    rows[key] = std::move(row);
  }
  return rows;
}

long field_number(const Row& row, const std::string& key) {
  const auto it = row.find(key);
  if (it == row.end() || it->second.empty()) return -1;
  return std::stol(it->second);
}

// Issue names of the "issues" column ("a=1;b=2" -> {a, b}).
std::set<std::string> issue_names(const Row& row) {
  std::set<std::string> names;
  std::stringstream list(row.at("issues"));
  std::string item;
  while (std::getline(list, item, ';')) {
    if (!item.empty()) names.insert(item.substr(0, item.find('=')));
  }
  return names;
}

bool only_duplicate_issues(const std::set<std::string>& issues) {
  static const std::set<std::string> kDuplicates{"dup_consecutive", "duplicate_points", "duplicate_segment"};
  return std::all_of(issues.begin(), issues.end(),
                     [](const std::string& i) { return kDuplicates.count(i) > 0; });
}

struct Outcome {
  std::string stage;  // "read" or "validate" (where it stopped), "ok"
  std::string kind;   // "ok", "InputError", "UnsupportedError", "other"
  std::string message;
  Domain domain;
  detail::ValidDomain valid;
};

Outcome run(const std::string& path) {
  Outcome out;
  out.stage = "read";
  try {
    out.domain = read_domain(path);
    out.stage = "validate";
    out.valid = detail::validate(out.domain);
    out.stage = "ok";
    out.kind = "ok";
  } catch (const InputError& e) {
    out.kind = "InputError";
    out.message = e.what();
  } catch (const UnsupportedError& e) {
    out.kind = "UnsupportedError";
    out.message = e.what();
  } catch (const std::exception& e) {
    out.kind = "other";
    out.message = e.what();
  }
  return out;
}

bool is_input_file(const fs::path& p) {
  static const std::set<std::string> kExtensions{".poly", ".node", ".json", ".geojson",
                                                 ".dat",  ".msh",  ".txt"};
  return kExtensions.count(p.extension().string()) > 0;
}

std::size_t num_rings(const Domain& d) {
  if (d.ring_of_segment.empty()) return 0;
  return *std::max_element(d.ring_of_segment.begin(), d.ring_of_segment.end()) + 1;
}

// Ring input keeps a repeated closing vertex; INDEX.csv counts it once.
std::size_t closing_repeats(const Domain& d) {
  std::size_t count = 0;
  for (std::size_t s = 0; s < d.segments.size(); ++s) {
    const bool last_of_ring = s + 1 == d.segments.size() || d.ring_of_segment[s + 1] != d.ring_of_segment[s];
    const bool single_point = s == 0 || d.ring_of_segment[s - 1] != d.ring_of_segment[s];
    if (!d.ring_of_segment.empty() && last_of_ring && !single_point &&
        d.points[d.segments[s].a] == d.points[d.segments[s].b]) {
      ++count;
    }
  }
  return count;
}

TEST(Readers, EveryDataFileAgainstIndex) {
  if (!fs::exists(data_dir() + "/INDEX.csv")) GTEST_SKIP() << "no data at " << data_dir();
  const std::map<std::string, Row> index = read_index();
  ASSERT_GT(index.size(), 200u);

  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(data_dir())) {
    if (entry.is_regular_file() && is_input_file(entry.path())) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GT(files.size(), 200u);

  std::ostringstream table;
  table << "\n" << std::left;
  char header[256];
  std::snprintf(header, sizeof header, "%-62s %-22s %-8s %-6s %-6s %-5s %-16s %s\n", "file", "category",
                "points", "segs", "rings", "holes", "outcome", "message / warnings");
  table << header;
  std::map<std::string, int> tally;
  std::size_t counted = 0, validated_clean = 0;
  for (const fs::path& path : files) {
    const std::string relative = fs::relative(path, data_dir()).generic_string();
    const std::string key = relative;
    const Outcome out = run(path.string());
    SCOPED_TRACE(relative + ": " + out.kind + " " + out.message);
    ASSERT_NE(out.kind, "other") << "unexpected exception type";
    // The message names the file whenever the reader rejected it.
    if (out.stage == "read") {
      EXPECT_NE(out.message.find(path.filename().string()), std::string::npos);
    }

    const bool is_solution = relative.find("/solutions/") != std::string::npos;
    if (is_solution) {
      EXPECT_EQ(out.kind, "InputError");  // a solution is not an input domain
      EXPECT_EQ(out.stage, "read");
      ++tally["solution rejected"];
      continue;
    }
    const auto it = index.find(key.substr(0, key.rfind('/')) + "/" + path.filename().string());
    ASSERT_NE(it, index.end()) << "not in INDEX.csv";
    const Row& row = it->second;
    const std::string category = row.at("category");
    const std::string format = row.at("format");
    const std::set<std::string> issues = issue_names(row);

    // --- counts -----------------------------------------------------------
    const long vertices = field_number(row, "vertices");
    const long segments = field_number(row, "segments");
    const long holes = field_number(row, "holes");
    if (out.stage != "read") {
      const Domain& d = out.domain;
      ++counted;
      if (format.rfind("CG:SHOP", 0) == 0) {
        EXPECT_EQ(static_cast<long>(d.points.size()), vertices);
        EXPECT_EQ(static_cast<long>(d.segments.size()),
                  field_number(row, "boundary_vertices") + field_number(row, "points_on_boundary_edges"));
      } else if (!d.ring_of_segment.empty() || relative.rfind("earcut", 0) == 0 ||
                 relative.rfind("polylabel", 0) == 0 || relative.rfind("poly2tri", 0) == 0) {
        EXPECT_EQ(static_cast<long>(d.points.size() - closing_repeats(d)), vertices);
        if (holes >= 0 && !d.ring_of_segment.empty()) {
          EXPECT_EQ(static_cast<long>(num_rings(d)) - 1, holes);
        }
      } else {
        EXPECT_EQ(static_cast<long>(d.points.size()), vertices);
        if (segments >= 0) {
          EXPECT_EQ(static_cast<long>(d.segments.size()), segments);
        }
        if (holes >= 0 && format.find("Triangle") != std::string::npos) {
          EXPECT_EQ(static_cast<long>(d.holes.size()), holes);
        }
      }
    }

    // --- outcome by category ---------------------------------------------
    const long isolated = field_number(row, "isolated_points");
    const long dangling = field_number(row, "dangling_vertices");
    if (category == "clean" && format.rfind("CG:SHOP", 0) == 0) {
      const bool unsupported =
          field_number(row, "constraints") > 0 || field_number(row, "interior_points") > 0;
      EXPECT_EQ(out.kind, unsupported ? "UnsupportedError" : "ok");
    } else if (category == "clean") {
      // poly2tri's steiner.dat is a clean square with free interior points.
      EXPECT_EQ(out.kind, relative == "poly2tri/steiner.dat" ? "UnsupportedError" : "ok");
    } else if (category == "clean-pslg") {
      if (segments == 0) {
        EXPECT_EQ(out.kind, "InputError");  // a point set has no boundary
      } else if (dangling > 0) {
        EXPECT_EQ(out.kind, "InputError");
      } else if (isolated > 0 || segments > vertices) {
        EXPECT_EQ(out.kind, "UnsupportedError");  // interior points or segments
      } else {
        EXPECT_EQ(out.kind, "ok");
        ++validated_clean;
      }
    } else if (category == "crossing" || category == "degenerate") {
      EXPECT_EQ(out.kind, "InputError");
    } else if (category == "touching/duplicate-only" || category == "pslg-with-defects") {
      const bool pslg_complete = segments > 0 && isolated == 0 && dangling == 0;
      const bool ring_format = segments < 0;
      // duplicates.txt: its "points on segment interiors" are exact
      // duplicates of segment endpoints, so merging cleans it completely.
      if ((only_duplicate_issues(issues) && (ring_format || pslg_complete)) ||
          relative == "cdt/duplicates.txt") {
        EXPECT_EQ(out.kind, "ok");
        EXPECT_FALSE(out.valid.warnings.empty()) << "duplicates cleaned without a warning";
      } else {
        EXPECT_NE(out.kind, "ok");
      }
    } else if (category.empty()) {
      // Triangle .node point sets: read fine, but a point set has no domain.
      EXPECT_EQ(out.stage, "validate");
      EXPECT_EQ(out.kind, "InputError");
      EXPECT_NE(out.message.find("no boundary"), std::string::npos);
    }
    if (out.kind == "ok") {
      // Normalised output: domain on the left of every ring, one segment per edge.
      std::size_t ring_edges = 0;
      for (const detail::Ring& r : out.valid.rings) ring_edges += r.vertices.size();
      EXPECT_EQ(ring_edges, out.valid.segments.size());
      EXPECT_EQ(out.valid.points.size(), out.valid.original_index.size());
    }

    ++tally[out.kind];
    std::string note = out.message;
    if (out.kind == "ok") {
      std::size_t nholes = 0;
      for (const detail::Ring& r : out.valid.rings) nholes += r.hole;
      note = std::to_string(out.valid.rings.size()) + " rings, " + std::to_string(nholes) + " holes";
      for (const std::string& w : out.valid.warnings) note += "; " + w;
    }
    if (note.size() > 150) note = note.substr(0, 147) + "...";
    char line[512];
    std::snprintf(line, sizeof line, "%-62s %-22s %-8zu %-6zu %-6zu %-5zu %-16s %s\n", relative.c_str(),
                  category.c_str(), out.domain.points.size(), out.domain.segments.size(),
                  num_rings(out.domain), out.domain.holes.size(), out.kind.c_str(), note.c_str());
    table << line;
  }
  table << "totals:";
  for (const auto& [kind, count] : tally) table << " " << kind << "=" << count;
  table << "\n";
  std::printf("%s", table.str().c_str());
  EXPECT_GT(counted, 90u);
  EXPECT_GE(validated_clean, 8u);
}

TEST(Readers, LakesNestingGivesSixIslandHoles) {
  const std::string path = data_dir() + "/jigsaw/lakes.msh";
  if (!fs::exists(path)) GTEST_SKIP();
  const detail::ValidDomain v = detail::validate(read_domain(path));
  // Lake Superior: the shore is the outer ring, the six islands are holes
  // (even-odd nesting), each inside the shore.
  ASSERT_EQ(v.rings.size(), 7u);
  int outer = -1;
  for (std::size_t r = 0; r < v.rings.size(); ++r)
    if (!v.rings[r].hole) outer = static_cast<int>(r);
  ASSERT_GE(outer, 0);
  for (const detail::Ring& r : v.rings) {
    if (r.hole) {
      EXPECT_EQ(r.parent, outer);
    }
  }
}

TEST(Readers, TrianglePolyKeepsMarkersAndHoleSeed) {
  const std::string path = data_dir() + "/triangle/A.poly";
  if (!fs::exists(path)) GTEST_SKIP();
  const Domain d = read_domain(path);
  ASSERT_EQ(d.points.size(), 29u);
  EXPECT_DOUBLE_EQ(d.points[0].x, 0.2);  // 1-based file: vertex "1" is index 0
  EXPECT_DOUBLE_EQ(d.points[0].y, -0.7764);
  ASSERT_EQ(d.holes.size(), 1u);
  EXPECT_DOUBLE_EQ(d.holes[0].x, 0.47);
  const detail::ValidDomain v = detail::validate(d);
  ASSERT_EQ(v.rings.size(), 2u);
  EXPECT_EQ(v.rings[0].hole + v.rings[1].hole, 1);
}

// --- hand-written files ---------------------------------------------------

class ReaderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(NICEMESH_BINARY_DIR) / "readers_test_tmp" /
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  static std::string input_error(const std::string& path) {
    try {
      read_domain(path);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  }
  fs::path dir_;
};

TEST_F(ReaderFiles, PolyZeroBasedWithMarkersAndRegions) {
  const std::string path = write("sq.poly",
                                 "# a square with a square hole\n"
                                 "8 2 1 1\n"
                                 "0 0 0 7 1\n1 10 0 7 1\n2 10 10 7 1\n3 0 10 7 1\n"
                                 "4 4 4 0 2\n5 6 4 0 2\n6 6 6 0 2\n7 4 6 0 2\n"
                                 "8 1\n0 0 1 11\n1 1 2 12\n2 2 3 13\n3 3 0 14\n"
                                 "4 4 5 20\n5 5 6 20\n6 6 7 20\n7 7 4 20\n"
                                 "1\n0 5 5\n"
                                 "1\n0 1 1 3 0.5\n");
  const Domain d = read_domain(path);
  ASSERT_EQ(d.points.size(), 8u);
  ASSERT_EQ(d.segments.size(), 8u);
  EXPECT_EQ(d.segments[0].a, 0u);
  EXPECT_EQ(d.segments[0].b, 1u);
  EXPECT_EQ(d.segments[2].marker, 13);
  ASSERT_EQ(d.holes.size(), 1u);
  const detail::ValidDomain v = detail::validate(d);
  ASSERT_EQ(v.rings.size(), 2u);
  std::set<int> outer_markers;
  for (const detail::Ring& r : v.rings) {
    for (std::uint32_t s : r.segments) {
      if (r.hole) {
        EXPECT_EQ(v.segments[s].marker, 20);
      } else {
        outer_markers.insert(v.segments[s].marker);
      }
    }
  }
  EXPECT_EQ(outer_markers, (std::set<int>{11, 12, 13, 14}));
}

TEST_F(ReaderFiles, PolyWithZeroVerticesReadsNodeBeside) {
  write("tri.node", "3 2 0 0\n1 0 0\n2 4 0\n3 0 4\n");
  const std::string path = write("tri.poly", "0 2 0 0\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n");
  const Domain d = read_domain(path);
  ASSERT_EQ(d.points.size(), 3u);
  EXPECT_EQ(d.points[1], (Point{4, 0}));
  EXPECT_EQ(d.segments[2].a, 2u);
  EXPECT_EQ(d.segments[2].b, 0u);
  const std::string missing = write("lonely.poly", "0 2 0 0\n3 0\n1 1 2\n2 2 3\n3 3 1\n0\n");
  const std::string msg = input_error(missing);
  EXPECT_NE(msg.find("lonely.node"), std::string::npos) << msg;
}

TEST_F(ReaderFiles, PolyErrorsNameFileAndLine) {
  EXPECT_NE(input_error(write("t1.poly", "4 2 0 0\n1 0 0\n2 1 0\n")).find("t1.poly:3: truncated"),
            std::string::npos);
  EXPECT_NE(input_error(write("t2.poly", "3 2 0 0\n1 0 0\n2 x 0\n3 0 1\n")).find("t2.poly:3:"),
            std::string::npos);
  const std::string range = input_error(write("t3.poly", "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n1 0\n1 1 4\n0\n"));
  EXPECT_NE(range.find("t3.poly:6:"), std::string::npos) << range;
  EXPECT_NE(range.find("vertex 4"), std::string::npos) << range;
  const std::string nan = input_error(write("t4.poly", "3 2 0 0\n1 0 0\n2 nan 0\n3 0 1\n"));
  EXPECT_NE(nan.find("not finite"), std::string::npos) << nan;
}

TEST_F(ReaderFiles, NodeAloneIsAPointSet) {
  const Domain d = read_domain(write("p.node", "3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n"));
  EXPECT_EQ(d.points.size(), 3u);
  EXPECT_TRUE(d.segments.empty());
}

TEST_F(ReaderFiles, CgshopInsertsPointsOnBoundaryEdges) {
  // Square 0..3 with point 4 on edge 0-1 and point 5 on edge 2-3, listed
  // out of order along nothing.
  const std::string path = write("i.json", R"({"instance_uid":"t","num_points":6,"points_x":[0,4,4,0,2,1],)"
                                           R"("points_y":[0,0,4,4,0,4],"region_boundary":[0,1,2,3],)"
                                           R"("num_constraints":0,"additional_constraints":[]})");
  const Domain d = read_domain(path);
  ASSERT_EQ(d.points.size(), 6u);
  ASSERT_EQ(d.segments.size(), 6u);
  EXPECT_EQ(d.segments[0].b, 4u);
  EXPECT_EQ(d.segments[1].a, 4u);
  EXPECT_EQ(d.segments[3].b, 5u);
  EXPECT_NO_THROW(detail::validate(d));

  const std::string interior =
      write("j.json", R"({"points_x":[0,4,4,0,1],"points_y":[0,0,4,4,1],"region_boundary":[0,1,2,3],)"
                      R"("additional_constraints":[]})");
  try {
    read_domain(interior);
    FAIL() << "no UnsupportedError";
  } catch (const UnsupportedError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("interior points not supported yet"), std::string::npos) << msg;
    EXPECT_NE(msg.find("point 4 (1, 1)"), std::string::npos) << msg;
  }
  const std::string constrained =
      write("k.json", R"({"points_x":[0,4,4,0],"points_y":[0,0,4,4],"region_boundary":[0,1,2,3],)"
                      R"("additional_constraints":[[0,2]]})");
  try {
    read_domain(constrained);
    FAIL() << "no UnsupportedError";
  } catch (const UnsupportedError& e) {
    EXPECT_NE(std::string(e.what()).find("has 1 additional constraints"), std::string::npos) << e.what();
  }
}

// --boundary-only: what the engine cannot mesh yet is left out, named in a
// note; what is a defect (a point on a segment it does not end) stays for
// validation to reject.
TEST_F(ReaderFiles, BoundaryOnlyLeavesOutInteriorPointsAndConstraints) {
  const ReadOptions boundary_only{true};
  // Square with point 4 on edge 0-1 (a ring vertex), points 5 and 6 inside
  // and outside, and a constraint.
  const std::string path =
      write("b.json", R"({"points_x":[0,4,4,0,2,1,9],"points_y":[0,0,4,4,0,1,9],"region_boundary":[0,1,2,3],)"
                      R"("additional_constraints":[[0,5],[5,6]]})");
  EXPECT_THROW(read_domain(path), UnsupportedError);
  std::vector<std::string> notes;
  const Domain d = read_domain(path, boundary_only, notes);
  ASSERT_EQ(d.points.size(), 5u);  // 0-4, renumbered in order
  EXPECT_EQ(d.points[4].x, 2);
  EXPECT_EQ(d.points[4].y, 0);
  ASSERT_EQ(d.segments.size(), 5u);
  for (const Segment& s : d.segments) {
    EXPECT_LT(s.a, 5u);
    EXPECT_LT(s.b, 5u);
  }
  EXPECT_NO_THROW(detail::validate(d));
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_NE(notes[0].find("2 additional constraints"), std::string::npos) << notes[0];
  EXPECT_NE(notes[1].find("left out 2 points on no segment (the first is point 5 (1, 1))"), std::string::npos)
      << notes[1];

  // Nothing to leave out: no notes, the same domain.
  notes.clear();
  const std::string plain = write("p.json", R"([[[0,0],[4,0],[4,4],[0,4]]])");
  EXPECT_EQ(read_domain(plain, boundary_only, notes).points.size(), 4u);
  EXPECT_TRUE(notes.empty());

  // poly2tri STEINER points.
  notes.clear();
  const Domain s = read_domain(write("s.dat", "0 0\n10 0\n10 10\nSTEINER\n2 2\n3 2\n"), boundary_only, notes);
  EXPECT_EQ(s.points.size(), 3u);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("s.dat:5: left out 2 Steiner"), std::string::npos) << notes[0];

  // An isolated point of a PSLG (CDT .txt) goes; a point on a segment it
  // does not end (a T-junction) stays, and validation rejects it.
  notes.clear();
  const Domain c =
      read_domain(write("c.txt", "4 3\n0 0\n4 0\n0 4\n1 1\n0 1\n1 2\n2 0\n"), boundary_only, notes);
  EXPECT_EQ(c.points.size(), 3u);
  EXPECT_EQ(notes.size(), 1u);
  notes.clear();
  const Domain t =
      read_domain(write("t.txt", "4 3\n0 0\n4 0\n0 4\n2 0\n0 1\n1 2\n2 0\n"), boundary_only, notes);
  EXPECT_EQ(t.points.size(), 4u);
  EXPECT_TRUE(notes.empty());
  EXPECT_THROW(detail::validate(t), InputError);
}

TEST_F(ReaderFiles, GeoJsonVariants) {
  const std::string polygon =
      write("a.geojson", R"({"type":"Feature","properties":{},"geometry":{"type":"Polygon","coordinates":)"
                         R"([[[0,0],[10,0],[10,10],[0,10],[0,0]],[[4,4],[4,6],[6,6],[6,4],[4,4]]]}})");
  const Domain d = read_domain(polygon);
  EXPECT_EQ(d.points.size(), 10u);
  EXPECT_EQ(num_rings(d), 2u);
  const detail::ValidDomain v = detail::validate(d);
  ASSERT_EQ(v.rings.size(), 2u);
  EXPECT_TRUE(v.rings[1].hole);
  EXPECT_EQ(v.points.size(), 8u);

  // Two polygons, the second an island inside the first one's hole.
  const std::string multi =
      write("m.json", R"({"type":"FeatureCollection","features":[)"
                      R"({"type":"Feature","geometry":{"type":"Polygon","coordinates":)"
                      R"([[[0,0],[10,0],[10,10],[0,10]],[[2,2],[8,2],[8,8],[2,8]]]}},)"
                      R"({"type":"Feature","geometry":{"type":"MultiPolygon","coordinates":)"
                      R"([[[[4,4],[6,4],[6,6],[4,6]]]]}}]})");
  const detail::ValidDomain mv = detail::validate(read_domain(multi));
  ASSERT_EQ(mv.rings.size(), 3u);
  EXPECT_EQ(mv.rings[0].hole + mv.rings[1].hole + mv.rings[2].hole, 1);

  const std::string line = write("l.json", R"({"type":"LineString","coordinates":[[0,0],[1,1]]})");
  const std::string msg = input_error(line);
  EXPECT_NE(msg.find("LineString"), std::string::npos) << msg;
  EXPECT_NE(msg.find("/type"), std::string::npos) << msg;
}

TEST_F(ReaderFiles, JsonSyntaxErrorHasLine) {
  const std::string msg = input_error(write("bad.json", "[[[0,0],[1,0],\n[1,1],,[0,1]]]\n"));
  EXPECT_NE(msg.find("bad.json:2:"), std::string::npos) << msg;
  EXPECT_NE(msg.find("syntax error"), std::string::npos) << msg;
  const std::string path_msg = input_error(write("str.json", R"([[[0,0],[1,"a"],[1,1]]])"));
  EXPECT_NE(path_msg.find("/0/1/1"), std::string::npos) << path_msg;
}

TEST_F(ReaderFiles, Poly2triHoleSteinerAndStop) {
  const Domain d = read_domain(write("h.dat", "0 0\n10 0\n10 10\n0 10\nHOLE\n4 4\n4 6\n6 6\n6 4\n\n99 99\n"));
  EXPECT_EQ(d.points.size(), 8u);  // stops at the empty line
  EXPECT_EQ(num_rings(d), 2u);
  EXPECT_THROW(read_domain(write("s.dat", "0 0\n10 0\n10 10\nSTEINER\n2 2\n")), UnsupportedError);
  EXPECT_NE(input_error(write("e.dat", "")).find("empty"), std::string::npos);
  EXPECT_NE(input_error(write("x.dat", "0 0\n1 0 5\n")).find("x.dat:2:"), std::string::npos);
}

TEST_F(ReaderFiles, JigsawAndCdt) {
  const Domain j = read_domain(write("t.msh",
                                     "# test\nmshid=1\nndims=2\npoint=3\n0;0;0\n4;0;0\n0;4;0\n"
                                     "edge2=3\n0;1;5\n1;2;5\n2;0;6\n"));
  EXPECT_EQ(j.points.size(), 3u);
  ASSERT_EQ(j.segments.size(), 3u);
  EXPECT_EQ(j.segments[2].marker, 6);
  EXPECT_NE(input_error(write("u.msh", "mshid=1\nndims=2\npoint=3\n0;0;0\n4;0;0\n")).find("truncated"),
            std::string::npos);
  EXPECT_NE(input_error(write("r.msh", "point=2\n0;0;0\n1;0;0\nedge2=1\n0;2;0\n")).find("out of range"),
            std::string::npos);

  const Domain c = read_domain(write("t.txt", "3 3\n0 0\n4 0\n0 4\n0 1\n1 2\n2 0\n"));
  EXPECT_EQ(c.points.size(), 3u);
  EXPECT_EQ(c.segments.size(), 3u);
  EXPECT_NO_THROW(detail::validate(c));
  const std::string trunc = input_error(write("v.txt", "3 3\n0 0\n4 0\n0 4\n0 1\n1 2\n"));
  EXPECT_NE(trunc.find("v.txt:6: truncated"), std::string::npos) << trunc;
  const std::string range = input_error(write("w.txt", "3 1\n0 0\n4 0\n0 4\n0 3\n"));
  EXPECT_NE(range.find("w.txt:5:"), std::string::npos) << range;
}

TEST_F(ReaderFiles, HugeAnnouncedCountIsTruncatedNotBadAlloc) {
  EXPECT_NE(input_error(write("big.poly", "99999999 2 0 0\n1 0 0\n")).find("truncated"), std::string::npos);
  EXPECT_NE(input_error(write("big.txt", "99999999 0\n0 0\n")).find("truncated"), std::string::npos);
  EXPECT_NE(input_error(write("big.msh", "point=99999999\n0;0;0\n")).find("truncated"), std::string::npos);
}

// Corrupted copies of real files (bytes replaced, files cut short): the
// readers and the validation may only ever throw nicemesh's own errors.
TEST_F(ReaderFiles, CorruptedRealFilesOnlyThrowTypedErrors) {
  const std::vector<std::string> sources{"triangle/A.poly",        "jigsaw/lakes.msh",      "earcut/issue16.json",
                                         "poly2tri/stalactite.dat", "cdt/Capital_A.txt",     "triangle/double_hex2.poly",
                                         "cgshop2025/instances/point-set_10_4bcb7c21.instance.json"};
  const std::string alphabet = "0123456789.-+eE#\n ;,[]{}\"x";
  std::uint64_t state = 12345;
  auto next = [&state]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::size_t>(state >> 33);
  };
  std::size_t runs = 0, rejected = 0;
  for (const std::string& source : sources) {
    const std::string path = data_dir() + "/" + source;
    if (!fs::exists(path)) continue;
    std::ifstream in(path, std::ios::binary);
    const std::string original((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string ext = fs::path(path).extension().string();
    for (int trial = 0; trial < 60; ++trial) {
      std::string text = original;
      if (trial % 3 == 0) {
        text.resize(next() % text.size());
      } else {
        for (int k = 0; k < 1 + trial % 4; ++k) text[next() % text.size()] = alphabet[next() % alphabet.size()];
      }
      const std::string mutated = write("m" + std::to_string(trial) + ext, text);
      ++runs;
      try {
        detail::validate(read_domain(mutated));
      } catch (const Error&) {
        ++rejected;
      } catch (const std::exception& e) {
        ADD_FAILURE() << source << " trial " << trial << ": untyped exception " << e.what();
      }
    }
  }
  if (runs == 0) GTEST_SKIP() << "no data";
  EXPECT_GT(rejected, runs / 3);  // most corruptions are caught
}

TEST_F(ReaderFiles, UnknownExtensionAndMissingFile) {
  EXPECT_NE(input_error(write("a.xyz", "1 2\n")).find("unknown input format '.xyz'"), std::string::npos);
  EXPECT_NE(input_error((dir_ / "nope.poly").string()).find("cannot open"), std::string::npos);
}

}  // namespace
}  // namespace nicemesh::io
