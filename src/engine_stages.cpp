#include "engine_stages.hpp"

#include "regions/rect_band.hpp"

namespace nicemesh::detail {

EngineStages::EngineStages(const ValidDomain& vd, const quadtree::RefineOptions& refine)
    : input(vd),
      input_boundary(vd),
      cuts(regions::plan_acute_cuts(input_boundary, regions::kCutAcuteBelowDeg)),
      reduced(regions::cut_acute_vertices(vd, cuts)),
      boundary(reduced.domain),
      tree(boundary, refine) {}

regions::ClassifyOptions EngineStages::classify_options(int tooth_generations) const {
  regions::ClassifyOptions options;
  options.tooth_generations = tooth_generations;
  options.cut_segments = reduced.cut_segment;
  for (std::size_t k = 0; k < cuts.size(); ++k)
    if (cuts[k].theta_deg >= regions::kWidestWedgeFromDeg)
      options.wide_cut_segments.push_back(reduced.cut_segment[k]);
  return options;
}

std::vector<regions::BandResult> EngineStages::ring_bands(const regions::Classification& cls,
                                                          regions::RingBandOptions options) const {
  options.cut_segments = reduced.cut_segment;
  const std::vector<bool> general = boundary.slanted_rings();
  std::vector<regions::BandResult> bands;
  bands.reserve(cls.stairs.size() + 1);  // and the wedges
  for (std::uint32_t r = 0; r < cls.stairs.size(); ++r)
    bands.push_back(general[r] ? regions::ring_band(tree, r, cls.stairs[r], options)
                               : regions::rectilinear_band(tree, r, cls.stairs[r]));
  return bands;
}

regions::BandResult EngineStages::acute_wedges(std::vector<regions::BandResult>& bands,
                                               double min_angle_deg) const {
  return regions::mesh_acute_cuts(reduced, boundary, cuts, bands, min_angle_deg);
}

}  // namespace nicemesh::detail
