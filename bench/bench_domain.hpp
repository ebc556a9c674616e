// The benchmark domain and the search for a mesh size, shared by
// nicemesh_bench and nicemesh_micro_bench.
#pragma once

#include <cstddef>
#include <functional>
#include <nicemesh/nicemesh.hpp>
#include <string>
#include <vector>

namespace nicemesh::bench {

// A 1000 x 1000 square with a 5 x 4 grid of rectangular holes (20 by
// default; fewer takes the first `holes` of the grid, row by row). Hole
// corners, widths and heights are non-dyadic (37.3, 41.7, ...) so that no
// hole side lies on a quadtree grid line: every hole side needs a real
// boundary band, as it would for measured input.
constexpr int kGridHoles = 20;
Domain square_with_holes(int holes = kGridHoles);

// Domains by name, for --domain: "holes20" (the default above),
// "holes20-integer", the same grid with every coordinate rounded to an
// integer (hole sides then lie on grid lines once cells reach side 1), and
// "disk5000", for the general engine: a 4000-gon disk with 20 50-gon holes
// (5,000 vertices, edges in every direction).
// Returns false for an unknown name.
bool named_domain(const std::string& name, Domain& domain, std::string& description);

// One trial mesh of the size search: its triangle count, or the engine's
// message when nicemesh::mesh() threw.
struct Trial {
  double max_size = 0;
  std::size_t triangles = 0;
  std::string error;  // empty: the mesh was computed
};

struct SizeSearch {
  double max_size = 0;        // the size bound found (0: none met the target)
  std::size_t triangles = 0;  // triangles of the mesh at that bound
  std::vector<Trial> trials;  // every mesh computed, in order
};

// Finds an Options::max_size whose mesh has at least `target` triangles, as
// few above it as the search sees. The count is a step function of the size
// (quadtree cells are dyadic, so it jumps by about 4x when the cell size
// halves): scale the size by sqrt(triangles / target), a few times, then
// shrink until the target is met. A size at which the engine throws is
// recorded and the search goes on with a slightly smaller one. `mesh_at`
// meshes at a size (the caller decides where: in-process or in a child).
SizeSearch find_max_size(std::size_t target, double first_guess,
                         const std::function<Trial(double max_size)>& mesh_at);

// A first guess for the search: about 8 triangles per (max_size/3)^2 cell.
double first_guess_for(const Domain& domain, std::size_t target);

}  // namespace nicemesh::bench
