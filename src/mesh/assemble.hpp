// Assembly of the final mesh: interior cells by their square templates, the
// band triangles, exact vertex deduplication, boundary edges with markers.
#pragma once

#include "domain/valid_domain.hpp"
#include "quadtree/refine.hpp"
#include "regions/band.hpp"
#include "regions/classify.hpp"

#include <vector>

namespace nicemesh::detail {

// Interior cells by regions::interior_cell_triangles (their centre fans with
// `interior_fans`, Options::interior_fans).
Mesh assemble_mesh(const ValidDomain& domain, const quadtree::FeatureTree& tree,
                   const regions::Classification& cls, const std::vector<regions::BandResult>& bands,
                   bool interior_fans = false);

}  // namespace nicemesh::detail
