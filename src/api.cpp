// nicemesh::mesh(): the pipeline of design notes section 2.
//
//   validate -> quadtree (split rules, vertex blocks, size cap, balance)
//   -> regions (interior cells, staircases, one band per ring)
//   -> band triangulations -> assembly -> quality report and guarantees,
// first with coarse boundary cells and a short tooth crawl (the vertex's
// own cell at each input vertex, then 3 x 3 blocks), then with the default
// cells and the short crawl (these runs' bands from the band program's
// first tier only) and, where those runs are refused for want of a
// construction, with the long crawl (engine_stages.hpp).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <nicemesh/nicemesh.hpp>
#include <span>
#include <stdexcept>
#include <vector>

#include "domain/boundary.hpp"
#include "domain/valid_domain.hpp"
#include "engine_stages.hpp"
#include "geometry/format.hpp"
#include "mesh/assemble.hpp"
#include "mesh/quality.hpp"
#include "regions/classify.hpp"
#include "regions/no_triangulation.hpp"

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

// One run of the engine on the validated domain with the tooth crawl's
// limit `tooth_generations` and, if `coarse`, the coarse boundary cells
// (engine_stages.hpp): the stages of design notes section 2, timed into
// `result`. With `bands_above_first_bar` the general bands keep only
// triangulations whose every angle is above RingBandOptions::first_bar_deg
// (25 degrees) and refuse the ring otherwise, without the program's slower
// tiers (RingBandOptions::first_bar_only).
void mesh_once(const detail::ValidDomain& vd, const Options& options, const detail::EngineRun& run,
               bool bands_above_first_bar, Result& result, StageClock& clock) {
  const int tooth_generations = run.tooth_generations;
  const bool coarse = run.coarse_cells;
  // The engine meshes the reduced domain, without the cut triangles; the
  // wedges join it at the end, on the points its bands put on each cut.
  quadtree::RefineOptions ro;
  ro.max_cell = max_cell_for(options);
  ro.max_cells = options.max_cells;
  if (coarse) {
    ro.reach = detail::kCoarseReach;
    ro.vertex_block = run.coarse_vertex_block;
  }
  detail::EngineStages stages(vd, ro);
  stages.tree.refine();
  clock.lap("quadtree");

  regions::ClassifyOptions classify_options = stages.classify_options(tooth_generations);
  if (coarse) classify_options.max_staircase_rounds = detail::kCoarseStaircaseRounds;
  const regions::Classification cls = regions::classify(stages.tree, classify_options);
  clock.lap("regions");

  regions::RingBandOptions band_options;
  band_options.first_bar_only = bands_above_first_bar;
  std::vector<regions::BandResult> bands = stages.ring_bands(cls, band_options);
  // G3's c, or the coarse run's higher floor (engine_stages.hpp).
  const double min_angle = coarse ? detail::kCoarseMinAngle : kMinAngleGuarantee;
  regions::BandResult wedges = stages.acute_wedges(bands, min_angle);
  bands.push_back(std::move(wedges));
  clock.lap("boundary bands");

  result.mesh = detail::assemble_mesh(vd, stages.tree, cls, bands, options.interior_fans);
  clock.lap("assembly");

  detail::compute_quality(result.mesh, result.report);
  check_size(result.mesh, options);
  // G3: every angle >= min(c, beta_v), beta_v the input angle of the wedge
  // the corner lies in; at a Steiner point (or an input vertex whose angle is
  // at least c) that is c. Never return a mesh that breaks it.
  if (result.report.min_angle_deg < min_angle) {
    std::vector<detail::InputCorner> corners;
    corners.reserve(stages.input_boundary.vertices.size());
    for (std::uint32_t v = 0; v < stages.input_boundary.vertices.size(); ++v)
      corners.push_back({stages.input_boundary.vertices[v], stages.input_boundary.interior_angle_deg(v)});
    detail::check_min_angles(result.mesh, corners, min_angle);
  }
  result.report.crawl_generations = tooth_generations;
  result.report.coarse_cells = coarse;
  result.report.vertex_block = ro.vertex_block;
  clock.lap("quality");
}

}  // namespace

namespace detail {

Result mesh_with_runs(const Domain& domain, const Options& options, std::span<const EngineRun> runs) {
  if (!(options.max_area >= 0) || !(options.max_size >= 0) || std::isinf(options.max_area) ||
      std::isinf(options.max_size))
    throw InputError("max_area and max_size must be finite and >= 0");
  if (runs.empty()) throw std::invalid_argument("mesh_with_runs: no run to try");
  Result result;
  StageClock clock(result.report, options.timings);
  const detail::ValidDomain vd = detail::validate(domain);
  result.report.warnings = vd.warnings;
  // Only a ladder with a coarse run needs to know whether every ring is
  // slanted (the bounded and --fine-boundary ladders have none).
  bool every_ring_slanted = false;
  if (std::any_of(runs.begin(), runs.end(), [](const EngineRun& r) { return r.coarse_cells; })) {
    const std::vector<bool> slanted = detail::Boundary(vd).slanted_rings();
    every_ring_slanted = std::all_of(slanted.begin(), slanted.end(), [](bool s) { return s; });
  }
  clock.lap("validate");
  // A refusal for want of a construction (NoTriangulation) moves on to the
  // next run; the last one's refusal is the engine's. Every run but the
  // last keeps only bands above the first bar (mesh_once): where the bands
  // past a short crawl's ends (or beside coarse cells) fit only with
  // smaller angles, or only through the band program's slow tiers, the
  // next run goes on instead. Any other error (a failed verification, the
  // cell limit) ends the run at once. The stages' times add up over the
  // runs (the JSON report sums a stage's pieces).
  for (std::size_t k = 0;; ++k) {
    const bool last = k + 1 == runs.size();
    if (runs[k].coarse_cells && !every_ring_slanted && !last) continue;
    try {
      detail::EngineRun run = runs[k];
      run.coarse_cells = run.coarse_cells && every_ring_slanted;
      mesh_once(vd, options, run, !last, result, clock);
      return result;
    } catch (const detail::NoTriangulation&) {
      if (last) throw;
      clock.lap("refused run");  // the refused run's time after its last finished stage
    }
  }
}

}  // namespace detail

Result mesh(const Domain& domain, const Options& options) {
  using detail::EngineRun;
  // The coarse cells first with no vertex blocks, then with 3 x 3 ones
  // (engine_stages.hpp, kCoarsestVertexBlock).
  static constexpr EngineRun kGraded[] = {
      {detail::kShortCrawlGenerations, true, detail::kCoarsestVertexBlock},
      {detail::kShortCrawlGenerations, true, detail::kCoarseVertexBlock},
      {detail::kShortCrawlGenerations, false},
      {detail::kLongCrawlGenerations, false}};
  // With a size bound (max_size or max_area) the coarse run is left out:
  // the bound sets the resolution, and on issue 3's disk the coarse run is
  // refused at each of the benchmark's three bounds (ring 0's band has no
  // angle of 25 degrees beside its coarse cells) and cost 30 to 48 % of
  // the time (0.34, 1.7 and 5.9 million triangles: 1.31 -> 1.71, 1.55 ->
  // 2.12, 2.60 -> 3.84 s). Without a bound the engine makes the smallest
  // mesh it can, and tries it.
  static constexpr EngineRun kGradedBounded[] = {{detail::kShortCrawlGenerations, false},
                                                 {detail::kLongCrawlGenerations, false}};
  static constexpr EngineRun kFine[] = {{detail::kLongCrawlGenerations, false}};
  if (!options.grade_boundary) return detail::mesh_with_runs(domain, options, kFine);
  const bool size_bound = options.max_size > 0 || options.max_area > 0;
  return size_bound ? detail::mesh_with_runs(domain, options, kGradedBounded)
                    : detail::mesh_with_runs(domain, options, kGraded);
}

}  // namespace nicemesh
