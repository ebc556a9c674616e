// Property tests of the general engine on generated polygons with holes
// (tests/gen/general_gen.hpp): every returned mesh must pass the exact
// checker (G1, G2), keep every angle <= 90 degrees and >= min(20, smallest
// input angle); the engine may instead refuse (UnsupportedError or
// MeshingError), never return a bad mesh.
//
// Knobs (environment):
//   NICEMESH_GENERAL_MIN_OK   how many of the moderate suite's domains must
//                             mesh (default: the floor measured today, 40)
//   NICEMESH_GENERAL_STRICT=1 refusals fail the moderate suite, AllFamilies
//                             and the long run too (default: only bad meshes)
//   NICEMESH_PROPERTY_COUNT, NICEMESH_PROPERTY_SEED   the long run:
//     NICEMESH_PROPERTY_COUNT=10000 NICEMESH_PROPERTY_SEED=1000
//       build/nicemesh_tests --gtest_also_run_disabled_tests --gtest_filter='*GeneralProperty10k*'
//   NICEMESH_PROPERTY_FAMILY=moderate (say) restricts the long run to one family
// Every bad mesh (and, in strict mode, every refusal) is written to
// <build>/general-property-failures/<family>-<seed>-<transform>.json
// (earcut-style rings); reproduce with `build/nicemesh mesh <that file>`.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <nicemesh/nicemesh.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "engine_stages.hpp"
#include "gen/general_gen.hpp"
#include "support/mesh_verdict.hpp"

namespace {

namespace fs = std::filesystem;
namespace gen = nicemesh::testgen::general;
using gen::Family;
using gen::GeneratedDomain;

// G3's c of the general engine; an input corner smaller than that bounds the
// mesh's smallest angle instead.
constexpr double kMinAngle = 20.0;
// The exact right-angle test is check().non_obtuse (G2 within its rounding
// tolerance of 1e-7 degrees); the report's floating-point angles may show
// 90 plus that tolerance plus a few ulps.
constexpr double kMaxAngle = 90.0 + 2e-7;
// An unsplit input corner reappears in the mesh, recomputed from rounded
// differences: allow that rounding below the input angle.
constexpr double kAngleSlack = 1e-7;

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  return std::strtoull(v, nullptr, 10);
}

bool strict() {
  const char* v = std::getenv("NICEMESH_GENERAL_STRICT");
  return v != nullptr && std::string(v) == "1";
}

fs::path failure_dir() { return fs::path(NICEMESH_BINARY_DIR) / "general-property-failures"; }

enum class Kind { meshed, refused, bad, generator_bug };

struct Outcome {
  Kind kind = Kind::meshed;
  std::string message;  // empty when meshed
  double seconds = 0;
  bool long_crawl = false;    // meshed by the last run, the long tooth crawl (engine_stages.hpp)
  bool coarse_cells = false;  // meshed by a first run, with coarse boundary cells
  bool no_blocks = false;     // ... the first one, with no vertex blocks (kCoarsestVertexBlock)
};

// Meshes one generated domain and checks every property; the failed
// properties are the message.
Outcome run_one(const GeneratedDomain& g) {
  Outcome out;
  if (const std::string problem = gen::generator_problem(g); !problem.empty()) {
    out.kind = Kind::generator_bug;
    out.message = "GENERATOR BUG (not an engine failure): " + problem;
    return out;
  }
  const nicemesh::Domain domain = g.domain();
  nicemesh::Result result;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    result = nicemesh::mesh(domain);
  } catch (const nicemesh::MeshingError& e) {
    std::ostringstream s;
    s.precision(17);
    s << "MeshingError at (" << e.where().x << ", " << e.where().y << "): " << e.what();
    out.kind = Kind::refused;
    out.message = s.str();
  } catch (const nicemesh::UnsupportedError& e) {
    out.kind = Kind::refused;
    out.message = std::string("UnsupportedError: ") + e.what();
  } catch (const nicemesh::InputError& e) {
    out.kind = Kind::bad;
    out.message = std::string("InputError on a domain that validate() accepts: ") + e.what();
  } catch (const std::exception& e) {
    out.kind = Kind::bad;
    out.message = std::string("unexpected exception: ") + e.what();
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out.kind != Kind::meshed) return out;
  out.long_crawl = result.report.crawl_generations != nicemesh::detail::kShortCrawlGenerations;
  out.coarse_cells = result.report.coarse_cells;
  out.no_blocks =
      result.report.coarse_cells && result.report.vertex_block == nicemesh::detail::kCoarsestVertexBlock;

  const std::string problems = nicemesh::testsupport::mesh_problems(
      domain, result, {std::min(kMinAngle, g.min_angle_deg) - kAngleSlack, kMaxAngle, false});
  if (!problems.empty()) {
    out.kind = Kind::bad;
    out.message = problems;
  }
  return out;
}

// Writes the reproducer and returns the full failure message.
std::string report_failure(const GeneratedDomain& g, const Outcome& o) {
  const std::string json = gen::rings_json(g);
  const fs::path file = failure_dir() / (g.name + ".json");
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  std::ofstream(file) << json << "\n";
  std::ostringstream s;
  s << g.name << " (" << g.description << "):\n  " << o.message << "\n  reproduce: " << NICEMESH_CLI
    << " mesh " << file.string()
    << "\n  domain: " << (json.size() > 2000 ? json.substr(0, 2000) + "..." : json);
  return s.str();
}

struct Tally {
  std::size_t meshed = 0, refused = 0, bad = 0, generator_bugs = 0;
  std::size_t coarse_cells = 0, no_blocks = 0, long_crawl = 0;  // of the meshed
  double seconds = 0;
  std::string first_refusal;
  std::vector<std::uint64_t> refused_seeds;  // the first few, to reproduce
  std::size_t total() const { return meshed + refused + bad + generator_bugs; }
};

std::string table(const std::map<std::string, Tally>& tally) {
  std::ostringstream s;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %6s %6s %6s %5s %7s %5s %6s %8s  %s\n", "family", "meshed",
                "coarse", "blocks0", "long", "refused", "bad", "genbug", "seconds", "first refusal");
  s << line;
  Tally sum;
  for (const auto& [family, t] : tally) {
    std::string first = t.first_refusal.substr(0, 110);
    std::snprintf(line, sizeof line, "%-16s %6zu %6zu %6zu %5zu %7zu %5zu %6zu %8.2f  ", family.c_str(),
                  t.meshed, t.coarse_cells, t.no_blocks, t.long_crawl, t.refused, t.bad, t.generator_bugs,
                  t.seconds);
    s << line << first << "\n";
    sum.meshed += t.meshed;
    sum.coarse_cells += t.coarse_cells;
    sum.no_blocks += t.no_blocks;
    sum.long_crawl += t.long_crawl;
    sum.refused += t.refused;
    sum.bad += t.bad;
    sum.generator_bugs += t.generator_bugs;
    sum.seconds += t.seconds;
  }
  std::snprintf(line, sizeof line, "%-16s %6zu %6zu %6zu %5zu %7zu %5zu %6zu %8.2f\n", "TOTAL", sum.meshed,
                sum.coarse_cells, sum.no_blocks, sum.long_crawl, sum.refused, sum.bad, sum.generator_bugs,
                sum.seconds);
  s << line;
  return s.str();
}

struct Case {
  Family family;
  std::uint64_t seed;
};

// Runs the cases; a bad mesh or a generator bug always fails the test, a
// refusal only when refusals_fail. Returns the tally.
std::map<std::string, Tally> run_cases(const std::vector<Case>& cases, bool refusals_fail,
                                       std::size_t max_printed,
                                       std::vector<std::string>* failing_names = nullptr) {
  std::map<std::string, Tally> tally;
  std::size_t printed = 0;
  for (const Case& c : cases) {
    const GeneratedDomain g = gen::generate_general(c.family, c.seed);
    const Outcome o = run_one(g);
    Tally& t = tally[gen::family_name(c.family)];
    t.seconds += o.seconds;
    bool failed = false;
    switch (o.kind) {
      case Kind::meshed:
        ++t.meshed;
        t.coarse_cells += o.coarse_cells ? 1 : 0;
        t.no_blocks += o.no_blocks ? 1 : 0;
        t.long_crawl += o.long_crawl ? 1 : 0;
        break;
      case Kind::refused:
        ++t.refused;
        if (t.first_refusal.empty()) t.first_refusal = g.name + ": " + o.message;
        if (t.refused_seeds.size() < 30) t.refused_seeds.push_back(c.seed);
        failed = refusals_fail;
        break;
      case Kind::bad:
        ++t.bad;
        failed = true;
        break;
      case Kind::generator_bug:
        ++t.generator_bugs;
        failed = true;
        break;
    }
    if (!failed) continue;
    if (failing_names != nullptr) failing_names->push_back(g.name);
    const std::string message = report_failure(g, o);
    if (++printed <= max_printed) ADD_FAILURE() << message;
  }
  return tally;
}

Tally sum_of(const std::map<std::string, Tally>& tally) {
  Tally sum;
  for (const auto& [family, t] : tally) {
    sum.meshed += t.meshed;
    sum.refused += t.refused;
    sum.bad += t.bad;
    sum.generator_bugs += t.generator_bugs;
  }
  return sum;
}

// --- the generator itself ----------------------------------------------------

TEST(GeneralGenerators, ProduceValidDomains) {
  for (Family f : gen::all_families())
    for (std::uint64_t seed = 0; seed < 50; ++seed)
      for (gen::Transform t : gen::all_transforms()) {
        const GeneratedDomain g = gen::generate_general(f, seed, t);
        EXPECT_EQ(gen::generator_problem(g), "")
            << g.name << " (" << g.description << "): " << gen::rings_json(g);
        EXPECT_GE(g.rings.front().size(), 3u) << g.name;
      }
}

TEST(GeneralGenerators, AreDeterministicAndTransformTheSameDomain) {
  for (Family f : gen::all_families())
    for (std::uint64_t seed = 0; seed < 10; ++seed) {
      const GeneratedDomain a = gen::generate_general(f, seed, gen::Transform::none);
      ASSERT_EQ(gen::rings_json(a), gen::rings_json(gen::generate_general(f, seed, gen::Transform::none)))
          << a.name;
      const GeneratedDomain off = gen::generate_general(f, seed, gen::Transform::offset_1e6);
      const GeneratedDomain tiny = gen::generate_general(f, seed, gen::Transform::scale_1e_minus6);
      ASSERT_EQ(off.rings.size(), a.rings.size());
      ASSERT_EQ(tiny.rings.size(), a.rings.size());
      for (std::size_t r = 0; r < a.rings.size(); ++r) {
        ASSERT_EQ(off.rings[r].size(), a.rings[r].size());
        for (std::size_t k = 0; k < a.rings[r].size(); ++k) {
          EXPECT_EQ(off.rings[r][k].x, a.rings[r][k].x + 1e6) << a.name;
          EXPECT_EQ(tiny.rings[r][k].y, a.rings[r][k].y * 1e-6) << a.name;
        }
      }
      // The smallest angle survives the transforms (up to rounding).
      EXPECT_NEAR(off.min_angle_deg, a.min_angle_deg, 1e-3) << a.name;
      EXPECT_NEAR(tiny.min_angle_deg, a.min_angle_deg, 1e-6) << a.name;
    }
  // The default transform cycles with the seed.
  EXPECT_EQ(gen::generate_general(Family::comb, 4).transform, gen::Transform::offset_1e6);
  EXPECT_EQ(gen::generate_general(Family::comb, 5).transform, gen::Transform::scale_1e_minus6);
}

// How far the ring turns at vertex k (radians, 0 for a straight vertex).
double turn_at(const std::vector<nicemesh::Point>& ring, std::size_t k) {
  const nicemesh::Point& p = ring[(k + ring.size() - 1) % ring.size()];
  const nicemesh::Point& v = ring[k];
  const nicemesh::Point& q = ring[(k + 1) % ring.size()];
  return std::abs(std::atan2((v.x - p.x) * (q.y - v.y) - (v.y - p.y) * (q.x - v.x),
                             (v.x - p.x) * (q.x - v.x) + (v.y - p.y) * (q.y - v.y)));
}

// Each family has the feature it is named for, in a good share of seeds.
TEST(GeneralGenerators, FamiliesHaveTheirFeatures) {
  constexpr std::uint64_t kSeeds = 50;
  auto each = [&](Family f, auto&& fn) {
    for (std::uint64_t seed = 0; seed < kSeeds; ++seed)
      fn(gen::generate_general(f, seed, gen::Transform::none));
  };
  int with_holes = 0, with_many_holes = 0;
  each(Family::star_holes, [&](const GeneratedDomain& g) {
    with_holes += g.rings.size() > 1;
    with_many_holes += g.rings.size() > 3;
  });
  EXPECT_GT(with_holes, 40);
  EXPECT_GT(with_many_holes, 5);

  double moderate_min = 360;
  int moderate_holes = 0;
  each(Family::moderate, [&](const GeneratedDomain& g) {
    moderate_min = std::min(moderate_min, g.min_angle_deg);
    moderate_holes += g.rings.size() > 1;
    // No near-collinear corners either: every corner at least 5 degrees
    // away from 180.
    for (const auto& ring : g.rings)
      for (std::size_t k = 0; k < ring.size(); ++k) {
        const double turn = turn_at(ring, k);
        EXPECT_GT(turn, 4.9 * 3.14159265358979 / 180) << g.name;
      }
  });
  EXPECT_GE(moderate_min, 60.0);
  EXPECT_LT(moderate_min, 80.0);  // and it does get near the bound
  EXPECT_GT(moderate_holes, 20);

  double spike_lo = 360, spike_hi = 0;
  each(Family::spike, [&](const GeneratedDomain& g) {
    spike_lo = std::min(spike_lo, g.min_angle_deg);
    spike_hi = std::max(spike_hi, g.min_angle_deg);
  });
  EXPECT_LT(spike_lo, 3.0);
  EXPECT_GT(spike_hi, 15.0);

  // Slits: an edge shorter than 1e-2 of the extent; near-collinear runs: a
  // corner turning by less than 1e-4 radians (but more than 0).
  int thin = 0;
  each(Family::slit,
       [&](const GeneratedDomain& g) { thin += nicemesh::testgen::shortest_relative_edge(g.rings) < 1e-2; });
  EXPECT_GT(thin, 40);
  int nearly_straight = 0;
  each(Family::near_collinear, [&](const GeneratedDomain& g) {
    const auto& ring = g.rings.front();
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const double turn = turn_at(ring, k);
      if (turn < 1e-4) {
        ++nearly_straight;
        break;
      }
    }
  });
  EXPECT_GT(nearly_straight, 40);
  int many_teeth = 0;
  each(Family::comb, [&](const GeneratedDomain& g) { many_teeth += g.rings.front().size() > 40; });
  EXPECT_GT(many_teeth, 10);
}

// --- meshing ------------------------------------------------------------------

// The moderate family (every angle >= 60 degrees): the first target of the
// general engine. Bad meshes always fail; fewer than NICEMESH_GENERAL_MIN_OK
// meshed domains fail too (default: the measured floor; target: all).
TEST(GeneralPropertySuite, ModerateDomainsMeshNicely) {
  constexpr std::uint64_t kSeeds = 40;
  std::vector<Case> cases;
  for (std::uint64_t seed = 0; seed < kSeeds; ++seed) cases.push_back({Family::moderate, seed});
  // The default is the floor measured today: all 40 (37 before band leaves
  // that the ring crosses could be teeth, see README "Status").
  const std::size_t min_ok = env_u64("NICEMESH_GENERAL_MIN_OK", 40);
  const auto tally = run_cases(cases, strict(), 20);
  const std::string summary = table(tally);
  std::printf("%s", summary.c_str());
  const Tally sum = sum_of(tally);
  EXPECT_EQ(sum.bad, 0u) << "bad meshes (reproducers in " << failure_dir().string() << ")\n" << summary;
  EXPECT_EQ(sum.generator_bugs, 0u);
  EXPECT_GE(sum.meshed, min_ok) << "only " << sum.meshed << " of " << cases.size()
                                << " moderate domains meshed (NICEMESH_GENERAL_MIN_OK=" << min_ok << ")\n"
                                << summary;
}

// Domains of the long runs that a construction was made for: each must
// mesh (refusals fail). Moderate 1008, 1011, 1032, 1065 and 1092 had no
// non-obtuse band before ring_band's cap steps (stuck within 1.5 cells of
// a vertex: nearly straight, reflex or obtuse); with them all five mesh.
TEST(GeneralPropertySuite, RegressionDomainsMesh) {
  // Moderate domains that need the cap steps of ring_band (none meshes
  // before them), and spiky stars (tips of 1 to 30 degrees) that need the
  // acute cut of acute_cut.hpp (none meshes before it).
  // Moderate 1006 and 1024 need the tooth splits at corner neighbours
  // (classify.cpp); before them 1006 had no band beside a long wall facing
  // a 49-degree edge and 1024 an angle of 18.4 degrees.
  // Spiral 7009 and slit 7002 need the teeth that the ring crosses
  // (classify.cpp; before them, no band); combs 7014 and 7015 need the
  // band-side feet of the staircase vertices (ring_band.cpp, stair_foot;
  // before them, no band where the interior between two teeth of the comb
  // is a few cells wide).
  // Offset by 1e6 (seed % 3 == 1) with cells of about 1e-3, a rounded ring
  // point tips a right angle by some 1e-6 degrees, beyond G2's 1e-7: spike
  // 5005, comb 7006 and near-collinear 7006 need the certified rounding of
  // ring_band.cpp (certify_ring_points; before it, angles below 20 or no
  // band), near-collinear 7003 its rule of no allowance at fixed corners
  // (a nearly straight vertex split in two halves of 90.00003 degrees),
  // spike 7000 its moves of points on a cut segment; comb 5113 (a
  // 2.9-degree tooth) the leg points rounded outward (round_to_side in
  // acute_cut.cpp and acute_wedge.cpp; before it, the angle at the tip came
  // out more than 1e-7 degrees below the input angle).
  // Slits 5053 (offset by 1e6), 5106 and 5090 (scaled by 1e-6; an angle
  // of 19.0 degrees before) need the tooth crawl of up to 1,000
  // generations (classify.cpp, kToothGenerations; no band with 250).
  // Moderate 5034 needs the nearest ring edge found within the reach of a
  // cell's list (ring_band.cpp, nearest_accepted): a staircase vertex 0.3755
  // from a nearly vertical edge got an edge 0.68 away as its nearest, so
  // no ring point faced it and there was no band. Slit 5109 needs the
  // continued edges left out at a slit's end (classify.hpp,
  // corner_extension_below_deg; before, no band in the tail they made).
  // Comb 5088 needs the square step's lead-in (ring_band.cpp,
  // find_square_steps; before, no band beside a wall of two fine cells
  // whose square a one-cell tooth's side met).
  // Slit 2086 (offset by 1e6) needs projections kept where they are
  // (ring_band.cpp, add_edge_points; before, "could not round the points"
  // at a right angle of 90.0004 degrees at a projection; with that alone,
  // comb 7015 got a foot with right angles on both sides, 90.000003 and
  // 89.999999 degrees, until certify_ring_points could move points 3 ulp
  // off the line). Stars with holes 2124 (a vertex of 70.8 degrees) and
  // comb 1896 (the end of a 1.7-degree tooth's cut) need the isosceles
  // partners (ring_band.cpp, isosceles_partners; before, refused, the
  // messages naming angles of 16.8 and 17.5 degrees). Combs 1290, 1273
  // (offset by 1e6) and 2213 (scaled by 1e-6) need the splits at an
  // island's mouth (classify.cpp, island_mouth; before, a channel between
  // two teeth was demoted to band whole, and there was no band). Combs
  // 1575 and 1590 and slits 1707 and 5021 (scaled by 1e-6) need the end of
  // a stopped crawl demoted (classify.cpp, demote_crawl_ends; before, no
  // band beside a fine cell hanging into the band). Moderate 1369 and
  // near-collinear 7009 (both offset by 1e6) and stars with holes 1373
  // (scaled by 1e-6) and 5004 need the tighter wedge rule of acute vertices
  // (refine.cpp, kAcuteWedgeCells and kAcuteTipKeepOut; before, angles of
  // 19.1, 18.4 and 19.6 degrees beside vertices of 60 to 66 degrees, and
  // no band for 7009). Stars with holes 1823 (scaled by 1e-6, a cut of
  // 59.96 degrees) needs a band triangle on AB split at a foot
  // (acute_cut.cpp, kFootSplitTries; before, no strip plan for its wedge).
  std::vector<Case> cases{{Family::moderate, 1369},       {Family::near_collinear, 7009},
                          {Family::star_holes, 1373},     {Family::star_holes, 5004},
                          {Family::star_holes, 1823},     {Family::comb, 1290},
                          {Family::comb, 1273},           {Family::comb, 2213},
                          {Family::comb, 1575},           {Family::comb, 1590},
                          {Family::slit, 1707},           {Family::slit, 5021},
                          {Family::slit, 2086},           {Family::star_holes, 2124},
                          {Family::comb, 1896},           {Family::comb, 5088},
                          {Family::slit, 5109},           {Family::moderate, 5034},
                          {Family::slit, 5053},           {Family::slit, 5106},
                          {Family::slit, 5090},           {Family::spike, 5005},
                          {Family::comb, 7006},           {Family::comb, 5113},
                          {Family::near_collinear, 7006}, {Family::near_collinear, 7003},
                          {Family::spike, 7000},          {Family::moderate, 1008},
                          {Family::moderate, 1011},       {Family::moderate, 1032},
                          {Family::moderate, 1065},       {Family::moderate, 1092},
                          {Family::spike, 5000},          {Family::spike, 5010},
                          {Family::spike, 5011},          {Family::spike, 5014},
                          {Family::spike, 5016},          {Family::spike, 5021},
                          {Family::moderate, 1006},       {Family::moderate, 1024},
                          {Family::spiral, 7009},         {Family::slit, 7002},
                          {Family::comb, 7014},           {Family::comb, 7015}};
  // Stars with holes 1359, moderate 2391 and slit 2196 need the cut of
  // vertices below 63 degrees with the shorter legs of wide wedges
  // (acute_cut.hpp, kCutAcuteBelowDeg; acute_cut.cpp, kWideLegShare; before, angles
  // of 19.6, 14.5 and 16.6 degrees beside vertices of 62.1, 62.0 and 60.7
  // degrees). Near-collinear runs 1092 and 2176 (offset by 1e6) need the
  // smaller clearance of nearly straight reflex vertices (classify.hpp,
  // nearly_straight_reflex_clearance; before, no band at a step of two
  // cells beside vertices of 180.0013 and 180.0002 degrees).
  cases.insert(cases.end(), {{Family::star_holes, 1359},
                             {Family::moderate, 2391},
                             {Family::slit, 2196},
                             {Family::near_collinear, 1092},
                             {Family::near_collinear, 2176}});
  // Spike 3495 (a fresh set's seed) needs the graded wedge (acute_wedge.hpp):
  // its 29.4-degree tip's cut has intervals of 0.033 to 0.25 of AB, where the
  // nested strips alone keep 18.5 degrees.
  cases.push_back({Family::spike, 3495});
  // Stars with holes 3222 (a fresh set's seed) needs the cut below 68
  // degrees (acute_cut.hpp, kCutAcuteBelowDeg): its vertex of 63.26
  // degrees, three cells from a staircase wall, had no band before.
  cases.push_back({Family::star_holes, 3222});
  // Near-collinear 3606, spiral 3529 (offset by 1e6) and slit 4024 (offset
  // by 1e6) of the fresh set and spike 5007 of the 1,000-run need the dense
  // fans (ring_band.hpp, dense_fans_below_deg; before, angles of 17.8,
  // 15.6, 18.3 and 17.1 degrees).
  cases.insert(
      cases.end(),
      {{Family::near_collinear, 3606}, {Family::spiral, 3529}, {Family::slit, 4024}, {Family::spike, 5007}});
  // Comb 3188 and slit 4034 (scaled by 1e-6) of the fresh set need the
  // off-centre square steps (ring_band.cpp, square_step_off_centres;
  // before, 18.63 and 19.72 degrees below the foot of a wall at a tooth
  // crawl's end).
  cases.insert(cases.end(), {{Family::comb, 3188}, {Family::slit, 4034}});
  // Comb 3745 of the fresh set and comb 9442 of the set of seeds
  // 9000-10428 (both offset by 1e6) need the deep column tips
  // (classify.cpp, Classifier::deep_column_tips; before, no band in a
  // finger's tip beyond a column one leaf wide).
  cases.insert(cases.end(), {{Family::comb, 3745}, {Family::comb, 9442}});
  // Stars with holes 11771 of the set of seeds 11000-12428 (scaled by 1e-6)
  // needs the foot splits of a weak wedge (acute_cut.cpp, kFootSplitTries;
  // before, the graded wedge of its 61.9-degree cut kept 10.83 degrees).
  cases.push_back({Family::star_holes, 11771});
  // Near-collinear 9052 (offset by 1e6) of the set of seeds 9000-10428
  // and 13254 and 13379 (the latter scaled by 1e-6) of the set of seeds
  // 13000-14428 need the clearance of nearly straight convex vertices
  // (classify.hpp, nearly_straight_convex_clearance; before, angles of
  // 18.33, 16.44 and 16.76 degrees, 35, 70 and 5 corners below 20).
  cases.insert(
      cases.end(),
      {{Family::near_collinear, 9052}, {Family::near_collinear, 13254}, {Family::near_collinear, 13379}});
  // Stars with holes 17013 and 17635 (offset by 1e6) of the set of seeds
  // 17000-18428 need the pockets at a reflex vertex's clearance demoted
  // (classify.cpp, Classifier::demote_pocket_flanks; before, no band past
  // the mouth of a pocket one leaf deep), and spiral 1923 of the long run
  // needs that rule kept to vertices of 270 degrees or more
  // (ClassifyOptions::pocket_flanks_from_deg; at every reflex vertex, 14.3
  // degrees beside a 95-degree corner).
  cases.insert(cases.end(),
               {{Family::star_holes, 17013}, {Family::star_holes, 17635}, {Family::spiral, 1923}});
  // Comb 27391 of the set of seeds 27000-28428 (offset by 1e6) needs the
  // farther moves of certify_ring_points (ring_band.cpp; before, an edge
  // point of 90.00015 degrees that no double within 4 ulps mended, and the
  // domain was refused).
  cases.push_back({Family::comb, 27391});
  const auto tally = run_cases(cases, true, 20);
  const Tally sum = sum_of(tally);
  EXPECT_EQ(sum.meshed, cases.size()) << table(tally);
}

// Every family, 6 seeds each (two per transform). Bad meshes fail; refusals
// fail only with NICEMESH_GENERAL_STRICT=1.
TEST(GeneralPropertySuite, AllFamilies) {
  constexpr std::uint64_t kSeeds = 6;
  std::vector<Case> cases;
  for (Family f : gen::all_families())
    for (std::uint64_t seed = 0; seed < kSeeds; ++seed) cases.push_back({f, 100 + seed});
  const auto tally = run_cases(cases, strict(), 20);
  const std::string summary = table(tally);
  std::printf("%s", summary.c_str());
  const Tally sum = sum_of(tally);
  EXPECT_EQ(sum.bad, 0u) << summary;
  EXPECT_EQ(sum.generator_bugs, 0u) << summary;
  // The floor measured today (38 of 42; 34 before the clearance of 1.5
  // cells from reflex slanted vertices, 24 before band leaves that the
  // ring crosses could be teeth, 22 before the tooth splits at corner
  // neighbours, 19 before the clearance from convex slanted
  // vertices, 11 before the square steps, the clearance by slope and the
  // cut below 60, 6 before the acute cut).
  EXPECT_GE(sum.meshed, 38u) << summary;
  if (strict()) {
    EXPECT_EQ(sum.refused, 0u) << summary;
  }
}

// The long run over every family (families interleaved, seeds from
// NICEMESH_PROPERTY_SEED). Prints every failing case's name
// (<family>-<seed>-<transform>) so it can be reproduced with
// generate_general(family, seed) or from the written JSON.
TEST(DISABLED_GeneralProperty10k, RunMany) {
  const std::uint64_t count = env_u64("NICEMESH_PROPERTY_COUNT", 10000);
  const std::uint64_t seed0 = env_u64("NICEMESH_PROPERTY_SEED", 1000);
  std::vector<Family> families = gen::all_families();
  if (const char* only = std::getenv("NICEMESH_PROPERTY_FAMILY")) {
    families.erase(std::remove_if(families.begin(), families.end(),
                                  [&](Family f) { return gen::family_name(f) != std::string(only); }),
                   families.end());
    ASSERT_FALSE(families.empty()) << "NICEMESH_PROPERTY_FAMILY=" << only << " names no family";
  }
  std::vector<Case> cases;
  for (std::uint64_t i = 0; i < count; ++i)
    cases.push_back({families[i % families.size()], seed0 + i / families.size()});
  std::vector<std::string> failing;
  const auto tally = run_cases(cases, strict(), 20, &failing);
  const std::string summary = table(tally);
  std::printf("general property run of %llu domains from seed %llu:\n%s",
              static_cast<unsigned long long>(count), static_cast<unsigned long long>(seed0),
              summary.c_str());
  for (const auto& [family, t] : tally) {
    if (t.refused_seeds.empty()) continue;
    std::printf("%s refused seeds (first %zu):", family.c_str(), t.refused_seeds.size());
    for (std::uint64_t seed : t.refused_seeds) std::printf(" %llu", static_cast<unsigned long long>(seed));
    std::printf("\n");
  }
  if (!failing.empty()) {
    std::printf("failing cases (%zu; reproducers in %s):\n", failing.size(), failure_dir().string().c_str());
    for (const auto& name : failing) std::printf("  %s\n", name.c_str());
  }
  const Tally sum = sum_of(tally);
  EXPECT_EQ(sum.bad + sum.generator_bugs + (strict() ? sum.refused : 0), 0u) << summary;
}

}  // namespace
