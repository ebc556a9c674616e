// Every input file of the shared data collection (../shared/data, listed in
// its INDEX.csv) is read the way the CLI reads it (io::read_domain), meshed
// and checked:
//   - defective files (category pslg-with-defects, touching/duplicate-only,
//     crossing, degenerate) are rejected with InputError, or cleaned by the
//     validator when the fix is unambiguous and then treated like clean ones;
//   - clean polygon files mesh with a passing exact check, or are refused
//     with UnsupportedError / MeshingError;
//   - clean files that are no polygon-with-holes domain (point sets: .node
//     files, CDT files without segments; PSLGs with dangling segment ends)
//     may also be rejected with InputError.
// A returned mesh that fails the checker, or any other exception, fails.
//
// NICEMESH_SHARED_MAX_VERTICES (default 6000, i.e. everything today) skips
// clean files with more input vertices, to bound the runtime once the
// general engine meshes the large outlines.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nicemesh/nicemesh.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "domain/valid_domain.hpp"
#include "io/formats.hpp"
#include "support/index_csv.hpp"

namespace {

namespace fs = std::filesystem;
namespace testdata = nicemesh::testdata;

std::size_t to_count(const std::string& s) { return s.empty() ? 0 : std::strtoull(s.c_str(), nullptr, 10); }

enum class Expect { clean_polygon, clean_non_domain, defective };

struct Entry {
  std::string collection, file, category, issues;
  std::size_t vertices = 0;
  Expect expect = Expect::clean_polygon;
};

enum class Result { meshed, unsupported, refused, rejected, skipped, failed };

struct Tally {
  std::size_t meshed = 0, unsupported = 0, refused = 0, rejected = 0, skipped = 0, failed = 0, cleaned = 0;
  double seconds = 0;
};

std::string truncated(const std::string& s, std::size_t n) {
  return s.size() <= n ? s : s.substr(0, n) + "...";
}

// The input files of INDEX.csv (not the solutions), with what to expect.
std::vector<Entry> index_entries() {
  const std::vector<testdata::IndexRow> rows = testdata::read_index_rows();
  if (rows.empty()) {
    ADD_FAILURE() << "INDEX.csv has no rows";
    return {};
  }
  for (const char* name :
       {"collection", "file", "format", "vertices", "dangling_vertices", "segments", "category", "issues"})
    if (!rows[0].count(name)) {
      ADD_FAILURE() << "INDEX.csv has no column " << name;
      return {};
    }
  auto get = [](const testdata::IndexRow& row, const char* name) { return row.at(name); };

  std::vector<Entry> entries;
  for (const auto& row : rows) {
    Entry e;
    e.collection = get(row, "collection");
    e.file = get(row, "file");
    const std::string format = get(row, "format");
    // Not inputs: solutions (and any mesh files) are checked elsewhere.
    if (format.find("solution") != std::string::npos || e.collection.find("solutions") != std::string::npos)
      continue;
    e.category = get(row, "category");
    e.issues = get(row, "issues");
    e.vertices = to_count(get(row, "vertices"));
    const bool point_set = fs::path(e.file).extension() == ".node" ||
                           (e.collection == "cdt" && to_count(get(row, "segments")) == 0);
    const bool open_ends = to_count(get(row, "dangling_vertices")) > 0;
    if (e.category == "clean" || e.category == "clean-pslg" || e.category.empty())
      e.expect = point_set || open_ends ? Expect::clean_non_domain : Expect::clean_polygon;
    else
      e.expect = Expect::defective;
    entries.push_back(e);
  }
  return entries;
}

TEST(SharedData, EveryCleanPolygonMeshesOrIsRefusedClearly) {
  const fs::path data = fs::path(testdata::data_dir());
  const fs::path index_file = data / "INDEX.csv";
  if (!fs::exists(index_file)) GTEST_SKIP() << "no shared data at " << data.string();
  const std::vector<Entry> entries = index_entries();
  ASSERT_GT(entries.size(), 50u) << "INDEX.csv lists too few input files";

  const std::size_t max_vertices = [] {
    const char* v = std::getenv("NICEMESH_SHARED_MAX_VERTICES");
    return v != nullptr && *v != '\0' ? std::strtoull(v, nullptr, 10) : 6000ULL;
  }();

  std::map<std::string, Tally> tally;
  std::vector<std::string> not_meshed;  // clean polygon files with their message
  std::vector<std::pair<double, std::string>> timings;
  const auto t_all = std::chrono::steady_clock::now();
  for (const Entry& e : entries) {
    Tally& t = tally[e.collection];
    const std::string path = (data / e.collection / e.file).string();
    const std::string what = e.collection + "/" + e.file + " (" +
                             (e.category.empty() ? "no category" : e.category) +
                             (e.issues.empty() ? "" : ": " + truncated(e.issues, 80)) + ")";
    if (e.expect != Expect::defective && e.vertices > max_vertices) {
      ++t.skipped;
      continue;
    }
    const auto t0 = std::chrono::steady_clock::now();
    Result result = Result::failed;
    std::string message;
    bool cleaned = false;
    try {
      const nicemesh::Domain domain = nicemesh::io::read_domain(path);
      const nicemesh::Result r = nicemesh::mesh(domain);
      const nicemesh::CheckReport c = nicemesh::check(domain, r.mesh);
      // Reorienting a ring is no repair; merging duplicates etc. is.
      cleaned = std::any_of(r.report.warnings.begin(), r.report.warnings.end(),
                            [](const std::string& w) { return w.rfind("reoriented", 0) != 0; });
      if (c.ok() && !r.mesh.triangles.empty()) {
        result = Result::meshed;
      } else {
        std::ostringstream s;
        s << "returned a mesh that fails the check: valid=" << c.valid << " non_obtuse=" << c.non_obtuse
          << " obtuse=" << c.obtuse_triangles << " triangles=" << r.mesh.triangles.size();
        for (std::size_t k = 0; k < std::min<std::size_t>(c.problems.size(), 3); ++k)
          s << "\n    " << c.problems[k];
        message = s.str();
      }
    } catch (const nicemesh::InputError& err) {
      message = std::string("InputError: ") + err.what();
      result = e.expect == Expect::clean_polygon ? Result::failed : Result::rejected;
      if (result == Result::failed) message = "a clean polygon file was rejected as invalid: " + message;
    } catch (const nicemesh::UnsupportedError& err) {
      message = std::string("UnsupportedError: ") + err.what();
      result = Result::unsupported;
    } catch (const nicemesh::MeshingError& err) {
      message = std::string("MeshingError: ") + err.what();
      result = Result::refused;
    } catch (const std::exception& err) {
      message = std::string("unexpected exception: ") + err.what();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t.seconds += seconds;
    timings.push_back({seconds, e.collection + "/" + e.file});
    t.cleaned += cleaned;
    switch (result) {
      case Result::meshed:
        ++t.meshed;
        break;
      case Result::unsupported:
        ++t.unsupported;
        break;
      case Result::refused:
        ++t.refused;
        break;
      case Result::rejected:
        ++t.rejected;
        break;
      case Result::skipped:
        ++t.skipped;
        break;
      case Result::failed:
        ++t.failed;
        ADD_FAILURE() << what << ": " << message;
        break;
    }
    if (e.expect == Expect::clean_polygon && result != Result::meshed) {
      // The readers' messages start with the path, which `what` names already.
      if (message.find(path + ":") != std::string::npos)
        message.erase(message.find(path + ":"), path.size() + 2);
      not_meshed.push_back(what + ": " + truncated(message, 160));
    }
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();

  std::printf("%-22s %6s %11s %7s %8s %7s %6s %7s %8s\n", "collection", "meshed", "unsupported", "refused",
              "rejected", "skipped", "FAILED", "cleaned", "seconds");
  Tally sum;
  for (const auto& [collection, t] : tally) {
    std::printf("%-22s %6zu %11zu %7zu %8zu %7zu %6zu %7zu %8.2f\n", collection.c_str(), t.meshed,
                t.unsupported, t.refused, t.rejected, t.skipped, t.failed, t.cleaned, t.seconds);
    sum.meshed += t.meshed;
    sum.unsupported += t.unsupported;
    sum.refused += t.refused;
    sum.rejected += t.rejected;
    sum.skipped += t.skipped;
    sum.failed += t.failed;
    sum.cleaned += t.cleaned;
  }
  std::printf("%-22s %6zu %11zu %7zu %8zu %7zu %6zu %7zu %8.2f\n", "TOTAL", sum.meshed, sum.unsupported,
              sum.refused, sum.rejected, sum.skipped, sum.failed, sum.cleaned, total);
  std::printf(
      "(rejected = InputError: defective files, and point sets / open PSLGs that are no domain;\n"
      " cleaned = meshed after a clean-up by the validator, e.g. merged duplicate points/segments)\n");
  std::printf("clean polygon files that did not mesh (%zu):\n", not_meshed.size());
  for (const auto& line : not_meshed) std::printf("  %s\n", line.c_str());
  std::sort(timings.rbegin(), timings.rend());
  std::printf("slowest files:");
  for (std::size_t k = 0; k < std::min<std::size_t>(timings.size(), 5); ++k)
    std::printf(" %s %.2fs%s", timings[k].second.c_str(), timings[k].first, k + 1 < 5 ? "," : "");
  std::printf("\n");
  EXPECT_EQ(sum.failed, 0u);
  // Something was actually exercised.
  EXPECT_GT(sum.meshed + sum.unsupported + sum.refused + sum.rejected, 50u);
  // The files that mesh today (README "What works today"): the floor, so
  // that an engine change that loses one fails here.
  EXPECT_GE(sum.meshed, 52u);
  // No clean polygon is refused by the engine any more (the last three,
  // CG:SHOP simple polygons, mesh since the tooth rule covers axis-parallel
  // edges of rings with slanted ones).
  EXPECT_EQ(sum.refused, 0u);
}

// The clean files the default reading refuses as not supported yet (a
// CG:SHOP instance's interior points and additional constraints, poly2tri
// STEINER points, isolated points of a PSLG), read with --boundary-only's
// io::ReadOptions: the rings alone mesh with a passing exact check. Issue 3
// asks for "the CG:SHOP region boundaries" to mesh: every CG:SHOP instance
// must. Files whose rings share vertices (interior segments) stay
// unsupported: boundary-only leaves no segment out.
TEST(SharedData, BoundaryOnlyMeshesTheRingsOfEveryUnsupportedFile) {
  const fs::path data = fs::path(testdata::data_dir());
  if (!fs::exists(data / "INDEX.csv")) GTEST_SKIP() << "no shared data at " << data.string();
  std::size_t meshed = 0, cgshop = 0, cgshop_meshed = 0, still_unsupported = 0;
  std::vector<std::string> left;
  const auto t_all = std::chrono::steady_clock::now();
  for (const Entry& e : index_entries()) {
    if (e.expect == Expect::defective) continue;
    const std::string path = (data / e.collection / e.file).string();
    try {
      // Reading and validation are where input is found unsupported.
      (void)nicemesh::detail::validate(nicemesh::io::read_domain(path));
      continue;  // supported as it is: not this test's
    } catch (const nicemesh::UnsupportedError&) {
    } catch (const std::exception&) {
      continue;
    }
    const bool is_cgshop = e.collection.rfind("cgshop2025", 0) == 0;
    cgshop += is_cgshop;
    const std::string what = e.collection + "/" + e.file;
    try {
      std::vector<std::string> notes;
      const nicemesh::Domain domain = nicemesh::io::read_domain(path, {true}, notes);
      const nicemesh::Result r = nicemesh::mesh(domain);
      EXPECT_FALSE(notes.empty()) << what << ": nothing left out, yet the default reading was refused";
      const nicemesh::CheckReport c = nicemesh::check(domain, r.mesh);
      EXPECT_TRUE(c.ok()) << what << ": the mesh fails the check"
                          << (c.problems.empty() ? "" : ": " + c.problems.front());
      EXPECT_GE(r.report.min_steiner_angle_deg, 20.0) << what;
      if (c.ok()) {
        ++meshed;
        cgshop_meshed += is_cgshop;
      }
    } catch (const nicemesh::UnsupportedError& err) {
      ++still_unsupported;
      left.push_back(what + ": " + truncated(err.what(), 140));
      EXPECT_FALSE(is_cgshop) << what << ": " << err.what();
    } catch (const std::exception& err) {
      ADD_FAILURE() << what << ": " << err.what();
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_all).count();
  std::printf("boundary only: %zu meshed (%zu of %zu CG:SHOP instances), %zu still unsupported, %.2f s\n",
              meshed, cgshop_meshed, cgshop, still_unsupported, seconds);
  for (const auto& line : left) std::printf("  %s\n", line.c_str());
  EXPECT_EQ(cgshop_meshed, cgshop);
  // The 69 CG:SHOP instances with interior points or constraints and the
  // others of the 74 of the tally above (README "What works today").
  EXPECT_GE(cgshop, 69u);
  EXPECT_GE(meshed, 71u);
}

}  // namespace
