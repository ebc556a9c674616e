// nicemesh::mesh(): the pipeline of design notes section 2.
//
//   validate -> quadtree (split rules, vertex blocks, size cap, balance)
//   -> regions (interior cells, staircases, one band per ring)
//   -> band triangulations -> assembly -> quality report and guarantees.
#include <chrono>
#include <cmath>
#include <limits>
#include <nicemesh/nicemesh.hpp>
#include <unordered_map>
#include <vector>

#include "domain/valid_domain.hpp"
#include "engine_stages.hpp"
#include "geometry/format.hpp"
#include "geometry/point_key.hpp"
#include "geometry/predicates.hpp"
#include "mesh/assemble.hpp"
#include "mesh/quality.hpp"
#include "regions/classify.hpp"

namespace nicemesh {
namespace {

using detail::kMinAngleGuarantee;

class StageClock {
 public:
  explicit StageClock(QualityReport& r, bool on)
      : report_(r), on_(on), t0_(std::chrono::steady_clock::now()) {}
  void lap(const char* stage) {
    const auto t = std::chrono::steady_clock::now();
    if (on_) report_.stage_seconds.push_back({stage, std::chrono::duration<double>(t - t0_).count()});
    t0_ = t;
  }

 private:
  QualityReport& report_;
  bool on_;
  std::chrono::steady_clock::time_point t0_;
};

using geometry::format_number;
using geometry::format_point;

// Largest cell side for the size options: interior triangles have edges up
// to g*sqrt(2) and areas up to g^2/2; band triangles reach about 3 g.
double max_cell_for(const Options& o) {
  double cap = std::numeric_limits<double>::infinity();
  if (o.max_size > 0) cap = std::min(cap, o.max_size / 3.0);
  if (o.max_area > 0) cap = std::min(cap, std::sqrt(o.max_area) / 3.0);
  return cap;
}

// Size bounds actually met (checked on the mesh; a violation is a bug).
void check_size(const Mesh& m, const Options& o) {
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const Point& a = m.vertices[m.triangles[t][0]];
    const Point& b = m.vertices[m.triangles[t][1]];
    const Point& c = m.vertices[m.triangles[t][2]];
    const double area = 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    const double e = std::max({std::hypot(b.x - a.x, b.y - a.y), std::hypot(c.x - b.x, c.y - b.y),
                               std::hypot(a.x - c.x, a.y - c.y)});
    if ((o.max_area > 0 && area > o.max_area) || (o.max_size > 0 && e > o.max_size))
      throw MeshingError(
          "internal: triangle " + std::to_string(t) + " at " + format_point(a) + " exceeds the size bound",
          a);
  }
}

}  // namespace

Result mesh(const Domain& domain, const Options& options) {
  if (!(options.max_area >= 0) || !(options.max_size >= 0) || std::isinf(options.max_area) ||
      std::isinf(options.max_size))
    throw InputError("max_area and max_size must be finite and >= 0");
  Result result;
  StageClock clock(result.report, options.timings);
  const detail::ValidDomain vd = detail::validate(domain);
  result.report.warnings = vd.warnings;
  clock.lap("validate");

  // The engine meshes the reduced domain, without the cut triangles; the
  // wedges join it at the end, on the points its bands put on each cut.
  quadtree::RefineOptions ro;
  ro.max_cell = max_cell_for(options);
  detail::EngineStages stages(vd, ro);
  stages.tree.refine();
  clock.lap("quadtree");

  const regions::Classification cls = regions::classify(stages.tree, stages.classify_options());
  clock.lap("regions");

  std::vector<regions::BandResult> bands = stages.ring_bands(cls);
  regions::BandResult wedges = stages.acute_wedges(bands);
  bands.push_back(std::move(wedges));
  clock.lap("boundary bands");

  result.mesh = detail::assemble_mesh(vd, stages.tree, cls, bands);
  clock.lap("assembly");

  detail::compute_quality(result.mesh, result.report);
  check_size(result.mesh, options);
  // G3: every angle >= min(c, beta_v), beta_v the input angle of the wedge
  // the corner lies in; at a Steiner point (or an input vertex whose angle is
  // at least c) that is c. Never return a mesh that breaks it.
  if (result.report.min_angle_deg < kMinAngleGuarantee) {
    std::unordered_map<geometry::PointKey, double, geometry::PointKeyHash> input_angle;
    for (std::uint32_t v = 0; v < stages.input_boundary.vertices.size(); ++v)
      input_angle.emplace(geometry::key_of(stages.input_boundary.vertices[v]),
                          stages.input_boundary.interior_angle_deg(v));
    // Name the worst corner (the largest shortfall), not the first one
    // found: that is where the mesh is furthest from the guarantee.
    double worst_shortfall = 0, worst_angle = 0;
    std::size_t below = 0;
    Point worst_at;
    for (const auto& t : result.mesh.triangles)
      for (int q = 0; q < 3; ++q) {
        const Point& o = result.mesh.vertices[t[q]];
        const double a = geometry::angle_deg(o, result.mesh.vertices[t[(q + 1) % 3]],
                                             result.mesh.vertices[t[(q + 2) % 3]]);
        double bound = kMinAngleGuarantee;
        const auto it = input_angle.find(geometry::key_of(o));
        // The corner of an uncut input angle reappears recomputed from
        // rounded Steiner points on its legs (offset by 1e6, features of
        // 10: about 1e-8 degrees off); allow G2's 1e-7.
        if (it != input_angle.end()) bound = std::min(bound, it->second - geometry::kRightAngleToleranceDeg);
        if (a >= bound) continue;
        ++below;
        if (bound - a > worst_shortfall) {
          worst_shortfall = bound - a;
          worst_angle = a;
          worst_at = o;
        }
      }
    if (below > 0)
      throw MeshingError("could not keep every angle >= " + format_number(kMinAngleGuarantee) +
                             " degrees: an angle of " + format_number(worst_angle) + " at " +
                             format_point(worst_at) + " (the worst of " + std::to_string(below) +
                             (below == 1 ? " corner" : " corners") + " below the bound)",
                         worst_at);
  }
  clock.lap("quality");
  return result;
}

}  // namespace nicemesh
