// Property tests on generated rectilinear polygons with holes (design notes
// section 5): every valid rectilinear domain must mesh, pass the exact
// checker (G1, G2) and keep every angle in [25, 90] degrees (G3's c for the
// rectilinear engine).
//
// The fixed-seed suite runs 10 domains of each family. The long run is (one
// command line)
//   NICEMESH_PROPERTY_COUNT=10000 NICEMESH_PROPERTY_SEED=1000
//     build/nicemesh_tests --gtest_also_run_disabled_tests --gtest_filter='*Property10k*'
// Every failure is written to <build>/property-failures/<family>-<seed>.json
// (earcut-style rings) and can be reproduced with
//   build/nicemesh mesh <build>/property-failures/<family>-<seed>.json
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nicemesh/nicemesh.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "gen/rectilinear_gen.hpp"
#include "support/mesh_verdict.hpp"

namespace {

namespace fs = std::filesystem;
using nicemesh::testgen::Family;
using nicemesh::testgen::GeneratedDomain;

// Rectilinear domains keep 25 degrees, more than G3's c = 20 (README).
constexpr double kMinAngle = 25.0;
// The exact right-angle test is check().non_obtuse; the floating-point
// report computes an exact right angle from rounded differences and may
// show 90 + a few ulps, which is no violation.
constexpr double kMaxAngle = 90.0 + 1e-9;

fs::path failure_dir() { return fs::path(NICEMESH_BINARY_DIR) / "property-failures"; }

fs::path failure_file(const GeneratedDomain& g) {
  return failure_dir() /
         (std::string(nicemesh::testgen::family_name(g.family)) + "-" + std::to_string(g.seed) + ".json");
}

struct Outcome {
  bool generator_bug = false;
  bool ok = true;
  std::string message;  // what went wrong (empty when ok)
  // The engine refused with a MeshingError (G6: a clear error, no mesh).
  bool refused = false;
};

// Meshes one generated domain and checks every property; the first failed
// property is the message.
Outcome run_one(const GeneratedDomain& g) {
  Outcome out;
  if (const std::string problem = nicemesh::testgen::generator_problem(g); !problem.empty()) {
    out.generator_bug = true;
    out.ok = false;
    out.message = "GENERATOR BUG (not an engine failure): " + problem;
    return out;
  }
  const nicemesh::Domain domain = g.domain();
  nicemesh::Result result;
  try {
    result = nicemesh::mesh(domain);
  } catch (const nicemesh::MeshingError& e) {
    std::ostringstream s;
    s.precision(17);
    s << "mesh() threw MeshingError at (" << e.where().x << ", " << e.where().y << "): " << e.what();
    out.ok = false;
    out.refused = true;
    out.message = s.str();
    return out;
  } catch (const nicemesh::UnsupportedError& e) {
    out.ok = false;
    out.message = std::string("mesh() threw UnsupportedError: ") + e.what();
    return out;
  } catch (const nicemesh::InputError& e) {
    out.ok = false;
    out.message = std::string("mesh() threw InputError on a domain that validate() accepts: ") + e.what();
    return out;
  } catch (const std::exception& e) {
    out.ok = false;
    out.message = std::string("mesh() threw an unexpected exception: ") + e.what();
    return out;
  }
  // Rectilinear meshes are exactly non-obtuse (no rounded points).
  out.message = nicemesh::testsupport::mesh_problems(domain, result, {kMinAngle, kMaxAngle, true});
  out.ok = out.message.empty();
  return out;
}

// Writes the reproducer and returns the full failure message.
std::string report_failure(const GeneratedDomain& g, const Outcome& o) {
  const std::string json = nicemesh::testgen::rings_json(g);
  const fs::path file = failure_file(g);
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  std::ofstream(file) << json << "\n";
  std::ostringstream s;
  s << "family " << nicemesh::testgen::family_name(g.family) << ", seed " << g.seed << " (" << g.description
    << "):\n  " << o.message << "\n  reproduce: " << NICEMESH_CLI << " mesh " << file.string()
    << "\n  domain: " << json;
  return s.str();
}

// --- the fixed-seed suite ---------------------------------------------------

struct Case {
  Family family;
  std::uint64_t seed;
};

std::vector<Case> fixed_cases() {
  std::vector<Case> cases;
  for (Family f : nicemesh::testgen::all_families())
    for (std::uint64_t seed = 0; seed < 10; ++seed) cases.push_back({f, seed});
  // Regression cases from long runs: each failed once (a side midpoint two
  // transition regions both needed was decided by the first alone).
  const std::pair<Family, std::uint64_t> regressions[] = {{Family::comb, 501},
                                                          {Family::comb, 2044},
                                                          {Family::letter, 2003},
                                                          {Family::letter, 2008},
                                                          {Family::letter, 2034},
                                                          {Family::letter, 2099},
                                                          {Family::letter, 2122},
                                                          {Family::random_orthogonal, 2058},
                                                          {Family::random_orthogonal, 2108},
                                                          {Family::spiral, 2041},
                                                          {Family::spiral, 2104},
                                                          {Family::spiral, 2134}};
  for (const auto& [f, seed] : regressions) cases.push_back({f, seed});
  return cases;
}

// Every fixed-seed domain meshes with the guarantees (checker ok, angles in
// [25, 90]). A refusal (MeshingError) fails the test too, with the
// reproducer written to property-failures/; a bad mesh, a crash or another
// exception never passes.
TEST(RectilinearPropertySuite, EveryDomainMeshesNicely) {
  std::map<std::string, std::array<std::size_t, 2>> tally;  // meshed, refused
  std::size_t meshed = 0;
  for (const Case& c : fixed_cases()) {
    const GeneratedDomain g = nicemesh::testgen::generate(c.family, c.seed);
    const Outcome o = run_one(g);
    auto& t = tally[nicemesh::testgen::family_name(c.family)];
    if (o.ok) {
      ++t[0];
      ++meshed;
      continue;
    }
    if (o.refused) ++t[1];
    ADD_FAILURE() << report_failure(g, o);
  }
  for (const auto& [family, t] : tally)
    std::printf("%-10s meshed %zu, refused %zu\n", family.c_str(), t[0], t[1]);
  std::printf("meshed %zu of %zu\n", meshed, fixed_cases().size());
  EXPECT_EQ(meshed, fixed_cases().size());
}

// --- the generator itself ----------------------------------------------------

TEST(RectilinearGenerator, IsDeterministicAndValidAcrossFamilies) {
  std::map<std::string, int> with_holes;
  for (Family f : nicemesh::testgen::all_families()) {
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      const GeneratedDomain a = nicemesh::testgen::generate(f, seed);
      const GeneratedDomain b = nicemesh::testgen::generate(f, seed);
      ASSERT_EQ(nicemesh::testgen::rings_json(a), nicemesh::testgen::rings_json(b))
          << nicemesh::testgen::family_name(f) << " seed " << seed;
      EXPECT_EQ(nicemesh::testgen::generator_problem(a), "")
          << nicemesh::testgen::family_name(f) << " seed " << seed << " (" << a.description
          << "): " << nicemesh::testgen::rings_json(a);
      EXPECT_LE(a.vertex_count(), 40u);
      EXPECT_GE(a.rings.front().size(), 4u);
      if (a.rings.size() > 1) ++with_holes[nicemesh::testgen::family_name(f)];
    }
  }
  // Holes are part of every family; a generator that never makes them
  // would make the suite blind to hole handling.
  for (Family f : nicemesh::testgen::all_families())
    EXPECT_GT(with_holes[nicemesh::testgen::family_name(f)], 5) << nicemesh::testgen::family_name(f);
}

TEST(RectilinearGenerator, CoordinatesAreNotOnlyIntegersOrDyadic) {
  // A dyadic double with a small denominator times 2^20 is an integer.
  const GeneratedDomain g = nicemesh::testgen::generate(Family::random_orthogonal, 0);
  int non_dyadic = 0;
  for (const auto& ring : g.rings)
    for (const auto& p : ring)
      non_dyadic += (p.x * 1048576.0 != static_cast<double>(static_cast<long long>(p.x * 1048576.0)));
  EXPECT_GT(non_dyadic, 0);
}

TEST(RectilinearGenerator, DyadicControlIsOnTheGridOf64ths) {
  nicemesh::testgen::GenOptions options;
  options.dyadic = true;
  for (Family f : nicemesh::testgen::all_families())
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      const GeneratedDomain g = nicemesh::testgen::generate(f, seed, options);
      EXPECT_EQ(nicemesh::testgen::generator_problem(g), "") << nicemesh::testgen::rings_json(g);
      for (const auto& ring : g.rings)
        for (const auto& p : ring) {
          EXPECT_EQ(p.x * 64, std::floor(p.x * 64)) << nicemesh::testgen::family_name(f) << " seed " << seed;
          EXPECT_EQ(p.y * 64, std::floor(p.y * 64)) << nicemesh::testgen::family_name(f) << " seed " << seed;
        }
    }
}

TEST(RectilinearGenerator, TransformsCycleWithTheSeed) {
  const GeneratedDomain offset = nicemesh::testgen::generate(Family::letter, 1);
  ASSERT_EQ(offset.transform, nicemesh::testgen::Transform::offset_1e6);
  for (const auto& ring : offset.rings)
    for (const auto& p : ring) {
      EXPECT_GT(p.x, 1e6 - 100);
      EXPECT_LT(p.x, 1e6 + 100);
    }
  const GeneratedDomain tiny = nicemesh::testgen::generate(Family::letter, 2);
  ASSERT_EQ(tiny.transform, nicemesh::testgen::Transform::scale_1e_minus6);
  for (const auto& ring : tiny.rings)
    for (const auto& p : ring) EXPECT_LT(std::abs(p.x), 1e-3);
}

TEST(RectilinearGenerator, SlitsAreThinRelativeToTheSize) {
  // Some slit domain must have an edge shorter than 2e-3 of its extent.
  bool found = false;
  for (std::uint64_t seed = 0; seed < 20 && !found; ++seed) {
    const GeneratedDomain g = nicemesh::testgen::generate(Family::slit, seed);
    found = nicemesh::testgen::shortest_relative_edge(g.rings) < 2e-3;
  }
  EXPECT_TRUE(found);
}

// --- the long run -----------------------------------------------------------

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  return std::strtoull(v, nullptr, 10);
}

TEST(RectilinearPropertyLong, DISABLED_Property10k) {
  const std::uint64_t count = env_u64("NICEMESH_PROPERTY_COUNT", 10000);
  const std::uint64_t seed0 = env_u64("NICEMESH_PROPERTY_SEED", 1000);
  const auto& families = nicemesh::testgen::all_families();
  std::map<std::string, std::array<std::size_t, 3>> tally;  // run, failed, generator bugs
  std::size_t failures = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    const Family f = families[i % families.size()];
    const std::uint64_t seed = seed0 + i / families.size();
    const GeneratedDomain g = nicemesh::testgen::generate(f, seed);
    const Outcome o = run_one(g);
    auto& t = tally[nicemesh::testgen::family_name(f)];
    ++t[0];
    if (o.ok) continue;
    ++t[1];
    t[2] += o.generator_bug;
    // Print the first few in full; all reproducers go to files.
    const std::string message = report_failure(g, o);
    if (++failures <= 20) ADD_FAILURE() << message;
  }
  std::ostringstream summary;
  for (const auto& [family, t] : tally)
    summary << "  " << family << ": " << t[0] - t[1] << "/" << t[0] << " passed" << (t[2] ? " (" : "")
            << (t[2] ? std::to_string(t[2]) + " generator bugs)" : "") << "\n";
  std::cout << "property run of " << count << " domains from seed " << seed0 << ":\n" << summary.str();
  EXPECT_EQ(failures, 0u) << "reproducers in " << failure_dir().string() << "\n" << summary.str();
}

}  // namespace
