// libFuzzer target: the whole engine on small polygonal domains with holes.
//
// The bytes become up to three rings of 3 to 18 vertices on a 256 x 256
// integer grid, placed by one transform byte at the scales the property
// tests use (unit, scaled by 1e-6, offset by 1e6, shifted by 0.1). Most
// byte strings give crossing rings; those are InputError, like every other
// invalid domain. For a valid domain, issue 3's failure policy allows two
// outcomes: a mesh that the exact checker accepts and whose Steiner corners
// keep c = 20 degrees, or MeshingError (a refusal, with the place). Anything
// else aborts: a crash, a hang (libFuzzer's -timeout), a sanitizer report,
// an untyped exception, a mesh the checker rejects, a Steiner angle below
// c. A refusal is not a bug here; the property runs count those.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nicemesh/nicemesh.hpp>
#include <vector>

#include "geometry/predicates.hpp"

namespace {

constexpr double kC = 20.0;                 // README, G3
constexpr double kRoundingDeg = 1e-7;       // G3's rounding allowance
constexpr std::size_t kMaxTriangles = 2e6;  // a fuzz input is small; more is a size bug

// NICEMESH_FUZZ_VERBOSE=1 prints each input's outcome (to replay a corpus).
bool verbose() {
  static const bool v = std::getenv("NICEMESH_FUZZ_VERBOSE") != nullptr;
  return v;
}

[[noreturn]] void fail(const char* what, double value) {
  std::fprintf(stderr, "fuzz_mesh_engine: %s (%.17g)\n", what, value);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::size_t at = 0;
  auto next = [&]() -> std::uint8_t { return at < size ? data[at++] : 0; };
  if (size < 8) return 0;
  const std::uint8_t transform = next();
  const int rings = 1 + next() % 3;
  std::vector<std::vector<nicemesh::Point>> polygon;
  for (int r = 0; r < rings && at < size; ++r) {
    const int n = 3 + next() % 16;
    std::vector<nicemesh::Point> ring;
    for (int i = 0; i < n; ++i) {
      double x = next(), y = next();
      switch (transform % 4) {
        case 1:
          x *= 1e-6, y *= 1e-6;
          break;
        case 2:
          x += 1e6, y += 1e6;
          break;
        case 3:
          x += 0.1, y += 0.1;
          break;
        default:
          break;
      }
      ring.push_back({x, y});
    }
    polygon.push_back(std::move(ring));
  }
  nicemesh::Domain domain;
  try {
    domain = nicemesh::Domain::from_rings(polygon);
  } catch (const nicemesh::InputError& e) {
    if (verbose()) std::fprintf(stderr, "invalid: %s\n", e.what());
    return 0;
  }
  nicemesh::Options options;
  options.timings = false;
  nicemesh::Result result;
  try {
    result = nicemesh::mesh(domain, options);
  } catch (const nicemesh::InputError& e) {
    // Crossing, touching or degenerate rings: rejected with the place.
    if (verbose()) std::fprintf(stderr, "invalid: %s\n", e.what());
    return 0;
  } catch (const nicemesh::MeshingError& e) {
    // A refusal with the place (issue 3, failure policy).
    if (verbose()) std::fprintf(stderr, "refused: %s\n", e.what());
    return 0;
  }
  const nicemesh::Mesh& m = result.mesh;
  if (m.triangles.size() > kMaxTriangles) fail("too many triangles", static_cast<double>(m.triangles.size()));
  const nicemesh::CheckReport report = nicemesh::check(domain, m);
  if (!report.ok()) {
    for (const auto& p : report.problems) std::fprintf(stderr, "  %s\n", p.c_str());
    fail("the checker rejects the mesh the engine returned", static_cast<double>(report.problems.size()));
  }
  // G3 at Steiner corners, recomputed here from the mesh rather than taken
  // from the engine's own report.
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      if (t[k] < m.num_input_vertices) continue;
      const double a = nicemesh::geometry::angle_deg(m.vertices[t[k]], m.vertices[t[(k + 1) % 3]],
                                                     m.vertices[t[(k + 2) % 3]]);
      if (a < kC - kRoundingDeg) fail("a Steiner corner below c", a);
    }
  if (verbose()) std::fprintf(stderr, "meshed: %zu triangles\n", m.triangles.size());
  return 0;
}
