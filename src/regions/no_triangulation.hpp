// The engine's refusal for want of a construction: no triangulation of a
// boundary band or of an acute wedge with every angle within the bounds
// (non-obtuse up to G2's tolerance, G3's smallest angle) was found, or the
// band's points could not be rounded so that they stay within them.
//
// nicemesh::mesh meshes with a short tooth crawl first and, where that
// ends in this refusal, again with the long crawl (engine_stages.hpp,
// kShortCrawlGenerations). Every other MeshingError (a failed verification
// of a band, the quadtree's cell limit, coordinates too coarse for the
// cells) ends the run at once: a longer crawl cannot mend it, and a failed
// verification is a bug, never retried.
#pragma once

#include <nicemesh/nicemesh.hpp>

namespace nicemesh::detail {

class NoTriangulation : public MeshingError {
 public:
  using MeshingError::MeshingError;
};

}  // namespace nicemesh::detail
