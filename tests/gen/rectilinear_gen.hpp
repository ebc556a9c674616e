// Generator of valid rectilinear (axis-parallel) polygons with holes for the
// property tests (design notes section 5).
//
// Every domain is built from a set of cells on a small k x k grid whose
// boundary is a set of disjoint simple rings: the filled cells are
// 4-connected and no 2 x 2 block of cells (the outside counting as empty) is
// a checkerboard, which is exactly the condition for the traced boundary to
// have no pinch vertex. Grid line i is then mapped to a random increasing
// coordinate (non-uniform spacings), so the vertices are arbitrary doubles,
// not integers or dyadic numbers. Extra holes are placed strictly inside
// single filled cells, which gives holes off the grid lines with a clearance
// > 0 from everything else.
//
// Deterministic from (family, seed) on every platform: std::mt19937_64's
// output is fixed by the standard, the mappings from 64-bit integers to
// ranges below are our own (std::uniform_*_distribution differs between
// standard libraries), and only +, -, * and / are used on doubles (no libm
// functions, whose last bit is not specified).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <nicemesh/nicemesh.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "domain/valid_domain.hpp"
#include "gen/gen_common.hpp"

namespace nicemesh::testgen {

// ---------------------------------------------------------------------------
// Families and transforms.
enum class Family { random_orthogonal, comb, spiral, staircase, slit, letter };

inline const std::vector<Family>& all_families() {
  static const std::vector<Family> families = {Family::random_orthogonal, Family::comb, Family::spiral,
                                               Family::staircase,         Family::slit, Family::letter};
  return families;
}

inline const char* family_name(Family f) {
  switch (f) {
    case Family::random_orthogonal:
      return "random";
    case Family::comb:
      return "comb";
    case Family::spiral:
      return "spiral";
    case Family::staircase:
      return "staircase";
    case Family::slit:
      return "slit";
    case Family::letter:
      return "letter";
  }
  return "?";
}

// The transform a seed gets: seeds cycle through all four, so any run of
// consecutive seeds covers them evenly.
inline Transform transform_for_seed(std::uint64_t seed) { return static_cast<Transform>(seed % 4); }

struct GeneratedDomain {
  Family family = Family::random_orthogonal;
  std::uint64_t seed = 0;
  Transform transform = Transform::none;
  std::string description;  // what was built, for failure messages
  // Ring 0 the outer boundary, then the holes (random orientation and start).
  std::vector<std::vector<Point>> rings;

  std::size_t vertex_count() const {
    std::size_t n = 0;
    for (const auto& r : rings) n += r.size();
    return n;
  }
  Domain domain() const { return Domain::from_rings(rings); }
};

struct GenOptions {
  // Domains with more vertices are discarded and drawn again.
  std::size_t max_vertices = 40;
  // Control mode for triage: the same cell sets with small dyadic
  // coordinates: integer grid spacings 1..8 (so thin teeth and slits become
  // one unit wide) and origin, in-cell holes and collinear vertices at
  // multiples of 1/8 of their cell or edge (every coordinate a multiple of
  // 1/64), no transform. A shape that fails with arbitrary coordinates but
  // passes here points at rounding or thin features, not at the topology.
  bool dyadic = false;
  // Range of the grid spacings (cell widths) outside the families' own thin
  // features (comb teeth, slits of 1e-3 of the size).
  double min_spacing = 0.05;
  double max_spacing = 5.0;
};

// ---------------------------------------------------------------------------
// Cell sets and their boundaries.
namespace detail {

class CellGrid {
 public:
  CellGrid(int nx, int ny) : nx_(nx), ny_(ny), cells_(static_cast<std::size_t>(nx * ny), 0) {}

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  bool in_range(int c, int r) const { return c >= 0 && r >= 0 && c < nx_ && r < ny_; }
  bool filled(int c, int r) const { return in_range(c, r) && cells_[index(c, r)] != 0; }
  void set(int c, int r, bool value) {
    if (!in_range(c, r)) throw std::logic_error("cell out of range");
    cells_[index(c, r)] = value ? 1 : 0;
  }
  int count() const {
    int n = 0;
    for (auto v : cells_) n += v;
    return n;
  }
  std::vector<std::array<int, 2>> filled_cells() const {
    std::vector<std::array<int, 2>> out;
    for (int r = 0; r < ny_; ++r)
      for (int c = 0; c < nx_; ++c)
        if (filled(c, r)) out.push_back({c, r});
    return out;
  }

  // The 2 x 2 block with lower-left cell (c, r) is a checkerboard: its
  // centre vertex would be visited twice by the boundary.
  bool checkerboard(int c, int r) const {
    const bool a = filled(c, r), b = filled(c + 1, r), d = filled(c, r + 1), e = filled(c + 1, r + 1);
    return a == e && b == d && a != b;
  }
  // No checkerboard among the four blocks that contain cell (c, r).
  bool no_pinch_around(int c, int r) const {
    return !checkerboard(c - 1, r - 1) && !checkerboard(c, r - 1) && !checkerboard(c - 1, r) &&
           !checkerboard(c, r);
  }
  // All cells of [c0, c1] x [r0, r1] are filled (out of range counts as empty).
  bool all_filled(int c0, int r0, int c1, int r1) const {
    for (int r = r0; r <= r1; ++r)
      for (int c = c0; c <= c1; ++c)
        if (!filled(c, r)) return false;
    return true;
  }

  // The boundary of the filled set is a set of disjoint simple rings.
  bool valid() const {
    for (int r = -1; r < ny_; ++r)
      for (int c = -1; c < nx_; ++c)
        if (checkerboard(c, r)) return false;
    const auto cells = filled_cells();
    if (cells.empty()) return false;
    std::vector<std::uint8_t> seen(cells_.size(), 0);
    std::vector<std::array<int, 2>> stack = {cells.front()};
    seen[index(cells.front()[0], cells.front()[1])] = 1;
    std::size_t reached = 1;
    while (!stack.empty()) {
      const auto [c, r] = stack.back();
      stack.pop_back();
      const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int nc = c + dc[k], nr = r + dr[k];
        if (filled(nc, nr) && !seen[index(nc, nr)]) {
          seen[index(nc, nr)] = 1;
          ++reached;
          stack.push_back({nc, nr});
        }
      }
    }
    return reached == cells.size();
  }

  // Swaps the axes / mirrors (for random orientations of templates).
  CellGrid transposed() const {
    CellGrid t(ny_, nx_);
    for (int r = 0; r < ny_; ++r)
      for (int c = 0; c < nx_; ++c) t.set(r, c, filled(c, r));
    return t;
  }
  CellGrid mirrored_x() const {
    CellGrid t(nx_, ny_);
    for (int r = 0; r < ny_; ++r)
      for (int c = 0; c < nx_; ++c) t.set(nx_ - 1 - c, r, filled(c, r));
    return t;
  }
  CellGrid mirrored_y() const {
    CellGrid t(nx_, ny_);
    for (int r = 0; r < ny_; ++r)
      for (int c = 0; c < nx_; ++c) t.set(c, ny_ - 1 - r, filled(c, r));
    return t;
  }

 private:
  std::size_t index(int c, int r) const { return static_cast<std::size_t>(r * nx_ + c); }
  int nx_, ny_;
  std::vector<std::uint8_t> cells_;
};

using GridVertex = std::array<int, 2>;

// Boundary rings of a valid cell set, on grid-vertex indices, without
// collinear vertices: the outer ring first (counter-clockwise), then the
// holes (clockwise). Throws std::logic_error for an invalid set.
inline std::vector<std::vector<GridVertex>> trace_boundary(const CellGrid& g) {
  if (!g.valid()) throw std::logic_error("trace_boundary: invalid cell set");
  // Directed boundary edges with the filled cell on the left; without a
  // checkerboard every grid vertex starts at most one of them.
  std::map<GridVertex, GridVertex> next;
  auto add = [&](GridVertex a, GridVertex b) {
    if (!next.emplace(a, b).second) throw std::logic_error("trace_boundary: pinch vertex");
  };
  for (const auto& [c, r] : g.filled_cells()) {
    if (!g.filled(c, r - 1)) add({c, r}, {c + 1, r});
    if (!g.filled(c + 1, r)) add({c + 1, r}, {c + 1, r + 1});
    if (!g.filled(c, r + 1)) add({c + 1, r + 1}, {c, r + 1});
    if (!g.filled(c - 1, r)) add({c, r + 1}, {c, r});
  }
  std::vector<std::vector<GridVertex>> outer, holes;
  while (!next.empty()) {
    std::vector<GridVertex> loop;
    GridVertex v = next.begin()->first;
    while (true) {
      auto it = next.find(v);
      if (it == next.end()) break;
      loop.push_back(v);
      v = it->second;
      next.erase(it);
    }
    if (v != loop.front()) throw std::logic_error("trace_boundary: open chain");
    // Drop the vertices where the direction does not change.
    std::vector<GridVertex> corners;
    const std::size_t n = loop.size();
    for (std::size_t k = 0; k < n; ++k) {
      const GridVertex& p = loop[(k + n - 1) % n];
      const GridVertex& q = loop[k];
      const GridVertex& s = loop[(k + 1) % n];
      const long long cross = static_cast<long long>(q[0] - p[0]) * (s[1] - q[1]) -
                              static_cast<long long>(q[1] - p[1]) * (s[0] - q[0]);
      if (cross != 0) corners.push_back(q);
    }
    long long twice_area = 0;
    for (std::size_t k = 0; k < corners.size(); ++k) {
      const GridVertex& p = corners[k];
      const GridVertex& q = corners[(k + 1) % corners.size()];
      twice_area += static_cast<long long>(p[0]) * q[1] - static_cast<long long>(q[0]) * p[1];
    }
    (twice_area > 0 ? outer : holes).push_back(std::move(corners));
  }
  if (outer.size() != 1)
    throw std::logic_error("trace_boundary: " + std::to_string(outer.size()) + " outer rings");
  outer.insert(outer.end(), holes.begin(), holes.end());
  return outer;
}

// A family's construction before it is given coordinates.
struct Draft {
  CellGrid grid{1, 1};
  std::vector<double> widths_x, widths_y;         // cell widths (spacings of the grid lines)
  std::vector<std::array<int, 2>> in_cell_holes;  // filled cells that get a hole inside
  std::string description;
};

// Non-uniform grid spacing in [o.min_spacing, o.max_spacing], small
// spacings more likely.
inline double random_spacing(Rng& rng, const GenOptions& o) {
  const double u = rng.unit();
  return o.min_spacing + (o.max_spacing - o.min_spacing) * u * u;
}

inline std::vector<double> random_spacings(Rng& rng, const GenOptions& o, int n) {
  std::vector<double> w(static_cast<std::size_t>(n));
  for (auto& v : w) v = random_spacing(rng, o);
  return w;
}

// Picks up to `count` distinct filled cells for holes inside cells.
inline void pick_in_cell_holes(Rng& rng, Draft& d, int count) {
  auto cells = d.grid.filled_cells();
  for (int k = 0; k < count && !cells.empty(); ++k) {
    const std::size_t i = rng.below(cells.size());
    d.in_cell_holes.push_back(cells[i]);
    cells.erase(cells.begin() + static_cast<std::ptrdiff_t>(i));
  }
}

// Removes the w x h rectangle of cells at (c, r) when it and the ring of
// cells around it are filled: the removed cells become a hole with a
// clearance of at least one cell from every other ring.
inline bool try_cell_hole(CellGrid& g, int c, int r, int w, int h) {
  if (!g.all_filled(c - 1, r - 1, c + w, r + h)) return false;
  for (int rr = r; rr < r + h; ++rr)
    for (int cc = c; cc < c + w; ++cc) g.set(cc, rr, false);
  return true;
}

// --- the families ---------------------------------------------------------

// Union of random cells grown from one cell (a random polyomino), with holes
// cut out of its interior.
inline Draft build_random(Rng& rng, const GenOptions& o) {
  Draft d;
  const int nx = rng.range(3, 7), ny = rng.range(3, 7);
  d.grid = CellGrid(nx, ny);
  const int target = rng.range(3, std::max(3, nx * ny * 3 / 4));
  d.grid.set(rng.range(0, nx - 1), rng.range(0, ny - 1), true);
  for (int tries = 0; tries < 40 * target && d.grid.count() < target; ++tries) {
    const auto cells = d.grid.filled_cells();
    const auto [c, r] = cells[rng.below(cells.size())];
    const int dir = rng.range(0, 3);
    const int nc = c + (dir == 0) - (dir == 1), nr = r + (dir == 2) - (dir == 3);
    if (!d.grid.in_range(nc, nr) || d.grid.filled(nc, nr)) continue;
    d.grid.set(nc, nr, true);
    if (!d.grid.no_pinch_around(nc, nr)) d.grid.set(nc, nr, false);
  }
  int cell_holes = 0;
  for (int k = rng.range(0, 3); k > 0; --k) {
    const int w = rng.range(1, 2), h = rng.range(1, 2);
    cell_holes += try_cell_hole(d.grid, rng.range(1, nx - 2), rng.range(1, ny - 2), w, h);
  }
  d.widths_x = random_spacings(rng, o, nx);
  d.widths_y = random_spacings(rng, o, ny);
  pick_in_cell_holes(rng, d, rng.range(0, 3));
  d.description = "random polyomino " + std::to_string(nx) + "x" + std::to_string(ny) + " grid, " +
                  std::to_string(d.grid.count()) + " cells, " + std::to_string(cell_holes) + " cell holes";
  return d;
}

// A bar with many thin teeth on one or both sides.
inline Draft build_comb(Rng& rng, const GenOptions& o) {
  Draft d;
  const bool two_sided = rng.chance(1, 3);
  const int teeth = two_sided ? rng.range(2, 4) : rng.range(2, 7);
  const int base_rows = rng.range(1, 2), max_height = rng.range(1, 3);
  const int nx = 2 * teeth - 1;
  const int ny = base_rows + max_height * (two_sided ? 2 : 1);
  const int base0 = two_sided ? max_height : 0;
  d.grid = CellGrid(nx, ny);
  for (int r = base0; r < base0 + base_rows; ++r)
    for (int c = 0; c < nx; ++c) d.grid.set(c, r, true);
  for (int t = 0; t < teeth; ++t) {
    const int up = rng.range(1, max_height);
    for (int k = 0; k < up; ++k) d.grid.set(2 * t, base0 + base_rows + k, true);
    if (two_sided) {
      const int down = rng.range(1, max_height);
      for (int k = 0; k < down; ++k) d.grid.set(2 * t, base0 - 1 - k, true);
    }
  }
  const bool thin_gaps = rng.chance(1, 3);
  d.widths_x.resize(static_cast<std::size_t>(nx));
  for (int c = 0; c < nx; ++c) {
    const bool tooth = c % 2 == 0;
    d.widths_x[static_cast<std::size_t>(c)] =
        tooth ? rng.uniform(0.02, 0.3) : (thin_gaps ? rng.uniform(0.01, 0.1) : random_spacing(rng, o));
  }
  d.widths_y = random_spacings(rng, o, ny);
  // Teeth are long: rows above the base get spacings up to 5 each.
  pick_in_cell_holes(rng, d, rng.range(0, 2));
  d.description = "comb with " + std::to_string(teeth) + " teeth" + (two_sided ? " on both sides" : "") +
                  (thin_gaps ? ", thin gaps" : "");
  return d;
}

// An orthogonal spiral corridor: arms of lengths 2, 2, 4, 4, 6, 6, ... cells
// with a wall of one cell between neighbouring arms.
inline Draft build_spiral(Rng& rng, const GenOptions& o) {
  Draft d;
  const int arms = rng.range(3, 8);
  const int scale = rng.chance(1, 3) ? 2 : 1;
  std::vector<std::array<int, 2>> path = {{0, 0}};
  const int dc[4] = {1, 0, -1, 0}, dr[4] = {0, 1, 0, -1};
  int c = 0, r = 0;
  const int dir0 = rng.range(0, 3);
  const bool clockwise = rng.chance(1, 2);
  for (int a = 0; a < arms; ++a) {
    const int dir = (dir0 + (clockwise ? 4 - a % 4 : a)) % 4;
    const int len = 2 * (a / 2 + 1);
    for (int k = 0; k < len; ++k) {
      c += dc[dir];
      r += dr[dir];
      path.push_back({c, r});
    }
  }
  int cmin = 0, rmin = 0, cmax = 0, rmax = 0;
  for (const auto& p : path) {
    cmin = std::min(cmin, p[0]);
    cmax = std::max(cmax, p[0]);
    rmin = std::min(rmin, p[1]);
    rmax = std::max(rmax, p[1]);
  }
  const int nx = (cmax - cmin + 1) * scale, ny = (rmax - rmin + 1) * scale;
  d.grid = CellGrid(nx, ny);
  for (const auto& p : path)
    for (int i = 0; i < scale; ++i)
      for (int j = 0; j < scale; ++j) d.grid.set((p[0] - cmin) * scale + i, (p[1] - rmin) * scale + j, true);
  d.widths_x = random_spacings(rng, o, nx);
  d.widths_y = random_spacings(rng, o, ny);
  pick_in_cell_holes(rng, d, rng.range(0, 2));
  d.description = "spiral with " + std::to_string(arms) + " arms" + (clockwise ? ", clockwise" : "") +
                  (scale == 2 ? ", corridor 2 cells wide" : "");
  return d;
}

// Staircases: a stepped triangle, a stepped band along the diagonal, or a
// stepped pyramid.
inline Draft build_staircase(Rng& rng, const GenOptions& o) {
  Draft d;
  const int variant = rng.range(0, 2);
  std::string what;
  if (variant == 0) {
    const int steps = rng.range(2, 8);
    d.grid = CellGrid(steps, steps);
    for (int c = 0; c < steps; ++c)
      for (int r = 0; r < steps - c; ++r) d.grid.set(c, r, true);
    what = "stepped triangle, " + std::to_string(steps) + " steps";
    if (steps >= 5 && rng.chance(1, 2)) what += try_cell_hole(d.grid, 1, 1, 1, 1) ? ", cell hole" : "";
  } else if (variant == 1) {
    const int steps = rng.range(3, 8), width = rng.range(1, 2);
    d.grid = CellGrid(steps, steps + width);
    for (int c = 0; c < steps; ++c)
      for (int k = 0; k <= width; ++k) d.grid.set(c, c + k, true);
    what = "stepped band, " + std::to_string(steps) + " steps, width " + std::to_string(width);
  } else {
    const int steps = rng.range(2, 5);
    d.grid = CellGrid(2 * steps - 1, steps);
    for (int c = 0; c < 2 * steps - 1; ++c)
      for (int r = 0; r < steps - std::abs(c - (steps - 1)); ++r) d.grid.set(c, r, true);
    what = "stepped pyramid, " + std::to_string(steps) + " steps";
    if (steps >= 4 && rng.chance(1, 2))
      what += try_cell_hole(d.grid, steps - 1, 1, 1, 1) ? ", cell hole" : "";
  }
  if (rng.chance(1, 2)) d.grid = d.grid.mirrored_x();
  if (rng.chance(1, 2)) d.grid = d.grid.mirrored_y();
  d.widths_x = random_spacings(rng, o, d.grid.nx());
  d.widths_y = random_spacings(rng, o, d.grid.ny());
  pick_in_cell_holes(rng, d, rng.range(0, 2));
  d.description = what;
  return d;
}

// A rectangle with thin notches cut in from its sides and thin slit holes:
// the slits run along grid lines of width 1e-3 of the domain's size.
inline Draft build_slit(Rng& rng, const GenOptions& o) {
  Draft d;
  const int nx = rng.range(5, 8), ny = rng.range(5, 7);
  d.grid = CellGrid(nx, ny);
  for (int r = 0; r < ny; ++r)
    for (int c = 0; c < nx; ++c) d.grid.set(c, r, true);
  std::vector<bool> thin_x(static_cast<std::size_t>(nx), false), thin_y(static_cast<std::size_t>(ny), false);
  int notches = 0, slit_holes = 0;
  for (int k = rng.range(1, 3); k > 0; --k) {
    const int side = rng.range(0, 3);  // 0 bottom, 1 top, 2 left, 3 right
    const bool vertical = side < 2;
    const int lines = vertical ? nx : ny, across = vertical ? ny : nx;
    const int line = 1 + 2 * rng.range(0, (lines - 3) / 2);  // odd interior columns/rows
    const int depth = rng.range(1, across - 2);
    CellGrid trial = d.grid;
    for (int j = 0; j < depth; ++j) {
      const int along = (side == 0 || side == 2) ? j : across - 1 - j;
      if (vertical)
        trial.set(line, along, false);
      else
        trial.set(along, line, false);
    }
    if (!trial.valid()) continue;
    d.grid = trial;
    (vertical ? thin_x : thin_y)[static_cast<std::size_t>(line)] = true;
    ++notches;
  }
  for (int k = rng.range(0, 2); k > 0; --k) {
    const bool vertical = rng.chance(1, 2);
    const int lines = vertical ? nx : ny, across = vertical ? ny : nx;
    if (lines < 5 || across < 3) continue;
    const int line = rng.range(2, lines - 3);
    const int from = rng.range(1, across - 2), to = rng.range(from, across - 2);
    CellGrid trial = d.grid;
    const bool ok = vertical ? try_cell_hole(trial, line, from, 1, to - from + 1)
                             : try_cell_hole(trial, from, line, to - from + 1, 1);
    if (!ok || !trial.valid()) continue;
    d.grid = trial;
    (vertical ? thin_x : thin_y)[static_cast<std::size_t>(line)] = true;
    ++slit_holes;
  }
  d.widths_x = random_spacings(rng, o, nx);
  d.widths_y = random_spacings(rng, o, ny);
  double size = 0, sx = 0, sy = 0;
  for (int c = 0; c < nx; ++c)
    sx += thin_x[static_cast<std::size_t>(c)] ? 0 : d.widths_x[static_cast<std::size_t>(c)];
  for (int r = 0; r < ny; ++r)
    sy += thin_y[static_cast<std::size_t>(r)] ? 0 : d.widths_y[static_cast<std::size_t>(r)];
  size = std::max(sx, sy);
  for (int c = 0; c < nx; ++c)
    if (thin_x[static_cast<std::size_t>(c)])
      d.widths_x[static_cast<std::size_t>(c)] = 1e-3 * size * rng.uniform(0.8, 1.2);
  for (int r = 0; r < ny; ++r)
    if (thin_y[static_cast<std::size_t>(r)])
      d.widths_y[static_cast<std::size_t>(r)] = 1e-3 * size * rng.uniform(0.8, 1.2);
  pick_in_cell_holes(rng, d, rng.range(0, 1));
  d.description = "rectangle with " + std::to_string(notches) + " thin notches and " +
                  std::to_string(slit_holes) + " thin slit holes (width 1e-3 of " + std::to_string(size) +
                  ")";
  return d;
}

// L, T, U and H shapes made of blocks, with holes cut out of the blocks or
// placed inside cells.
inline Draft build_letter(Rng& rng, const GenOptions& o) {
  Draft d;
  static const char* const kLetters = "LTUH";
  const int which = rng.range(0, 3);
  // Blocks of the 3 x 3 template, row 0 at the bottom.
  auto in_letter = [which](int bc, int br) {
    switch (which) {
      case 0:
        return bc == 0 || br == 0;  // L
      case 1:
        return br == 2 || bc == 1;  // T
      case 2:
        return bc == 0 || bc == 2 || br == 0;  // U
      default:
        return bc == 0 || bc == 2 || br == 1;  // H
    }
  };
  const int block = rng.chance(1, 2) ? 3 : 1;
  d.grid = CellGrid(3 * block, 3 * block);
  for (int br = 0; br < 3; ++br)
    for (int bc = 0; bc < 3; ++bc)
      if (in_letter(bc, br))
        for (int j = 0; j < block; ++j)
          for (int i = 0; i < block; ++i) d.grid.set(bc * block + i, br * block + j, true);
  int cell_holes = 0;
  if (block == 3)
    for (int br = 0; br < 3; ++br)
      for (int bc = 0; bc < 3; ++bc)
        if (in_letter(bc, br) && rng.chance(1, 2))
          cell_holes += try_cell_hole(d.grid, bc * 3 + 1, br * 3 + 1, 1, 1);
  if (rng.chance(1, 2)) d.grid = d.grid.transposed();
  if (rng.chance(1, 2)) d.grid = d.grid.mirrored_x();
  if (rng.chance(1, 2)) d.grid = d.grid.mirrored_y();
  d.widths_x = random_spacings(rng, o, d.grid.nx());
  d.widths_y = random_spacings(rng, o, d.grid.ny());
  pick_in_cell_holes(rng, d, rng.range(0, block == 1 ? 3 : 1));
  d.description = std::string(1, kLetters[which]) + " shape, blocks of " + std::to_string(block) +
                  " cells, " + std::to_string(cell_holes) + " cell holes";
  return d;
}

inline Draft build(Family f, Rng& rng, const GenOptions& o) {
  switch (f) {
    case Family::random_orthogonal:
      return build_random(rng, o);
    case Family::comb:
      return build_comb(rng, o);
    case Family::spiral:
      return build_spiral(rng, o);
    case Family::staircase:
      return build_staircase(rng, o);
    case Family::slit:
      return build_slit(rng, o);
    case Family::letter:
      return build_letter(rng, o);
  }
  throw std::logic_error("unknown family");
}

// Grid line coordinates: a random origin plus the running sum of widths.
inline std::vector<double> grid_lines(Rng& rng, const GenOptions& o, const std::vector<double>& widths) {
  const bool dyadic = o.dyadic;
  const double origin = rng.uniform(-20, 20);
  std::vector<double> lines = {dyadic ? static_cast<double>(static_cast<int>(origin)) : origin};
  // Dyadic: widths 1..8 in the order of the drawn widths' sizes.
  for (double w : widths)
    lines.push_back(lines.back() +
                    (dyadic ? static_cast<double>(1 + static_cast<int>(w / o.max_spacing * 7.99)) : w));
  return lines;
}

// Fractions snapped to multiples of 1/8 in dyadic mode (kept inside (0, 1)).
inline double snap_fraction(double f, bool dyadic) {
  if (!dyadic) return f;
  const int eighths = std::clamp(static_cast<int>(f * 8 + 0.5), 1, 7);
  return eighths / 8.0;
}

// A hole strictly inside the cell [x0, x1] x [y0, y1]: a rectangle or an L,
// at random fractions of the cell (at least 10% of the cell from its sides).
inline std::vector<Point> in_cell_hole(Rng& rng, double x0, double x1, double y0, double y1, bool dyadic) {
  auto at = [](double lo, double hi, double f) { return lo + (hi - lo) * f; };
  std::vector<std::array<double, 2>> unit;
  if (rng.chance(1, 2)) {
    const double a = rng.uniform(0.1, 0.4), b = rng.uniform(0.6, 0.9);
    const double c = rng.uniform(0.1, 0.4), e = rng.uniform(0.6, 0.9);
    unit = {{a, c}, {b, c}, {b, e}, {a, e}};
  } else {
    // Snapped to eighths in dyadic mode: 1/8, 3/8 .. 5/8, 7/8 stay ordered.
    const double a = rng.uniform(0.1, 0.2), b = rng.uniform(0.4, 0.6), c = rng.uniform(0.8, 0.9);
    const double p = rng.uniform(0.1, 0.2), q = rng.uniform(0.4, 0.6), s = rng.uniform(0.8, 0.9);
    unit = {{a, p}, {c, p}, {c, q}, {b, q}, {b, s}, {a, s}};
    const bool flip_x = rng.chance(1, 2), flip_y = rng.chance(1, 2);
    for (auto& u : unit) {
      if (flip_x) u[0] = 1 - u[0];
      if (flip_y) u[1] = 1 - u[1];
    }
  }
  std::vector<Point> ring;
  for (const auto& u : unit)
    ring.push_back({at(x0, x1, snap_fraction(u[0], dyadic)), at(y0, y1, snap_fraction(u[1], dyadic))});
  return ring;
}

// Inserts collinear (180-degree) vertices at random points inside edges.
inline int insert_collinear(Rng& rng, std::vector<Point>& ring, bool dyadic) {
  std::vector<Point> out;
  int inserted = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point a = ring[k], b = ring[(k + 1) % ring.size()];
    out.push_back(a);
    if (!rng.chance(1, 4)) continue;
    const double f = snap_fraction(rng.uniform(0.2, 0.8), dyadic);
    // One coordinate is shared, so the new point is exactly on the edge.
    out.push_back(a.x == b.x ? Point{a.x, a.y + (b.y - a.y) * f} : Point{a.x + (b.x - a.x) * f, a.y});
    ++inserted;
  }
  ring = std::move(out);
  return inserted;
}

}  // namespace detail

// ---------------------------------------------------------------------------
// Generates a domain of the family, deterministic from (family, seed). Draws
// again (from the same random stream) until it has at most
// options.max_vertices vertices. Throws std::logic_error on a generator bug.
inline GeneratedDomain generate(Family family, std::uint64_t seed, const GenOptions& options = {}) {
  // Different families with the same seed get different streams.
  Rng rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(family) * 0xD1B54A32D192ED03ULL + 1);
  GeneratedDomain out;
  out.family = family;
  out.seed = seed;
  out.transform = options.dyadic ? Transform::none : transform_for_seed(seed);
  for (int attempt = 0; attempt < 1000; ++attempt) {
    detail::Draft draft = detail::build(family, rng, options);
    const auto loops = detail::trace_boundary(draft.grid);
    const std::vector<double> xs = detail::grid_lines(rng, options, draft.widths_x);
    const std::vector<double> ys = detail::grid_lines(rng, options, draft.widths_y);
    std::vector<std::vector<Point>> rings;
    for (const auto& loop : loops) {
      std::vector<Point> ring;
      for (const auto& v : loop)
        ring.push_back({xs[static_cast<std::size_t>(v[0])], ys[static_cast<std::size_t>(v[1])]});
      rings.push_back(std::move(ring));
    }
    for (const auto& [c, r] : draft.in_cell_holes) {
      const auto ci = static_cast<std::size_t>(c), ri = static_cast<std::size_t>(r);
      rings.push_back(detail::in_cell_hole(rng, xs[ci], xs[ci + 1], ys[ri], ys[ri + 1], options.dyadic));
    }
    int collinear = 0;
    if (rng.chance(1, 3))
      for (auto& ring : rings) collinear += detail::insert_collinear(rng, ring, options.dyadic);
    std::size_t vertices = 0;
    for (const auto& ring : rings) vertices += ring.size();
    if (vertices > options.max_vertices) continue;
    // Random orientation and start vertex of every ring, then the transform.
    for (auto& ring : rings) {
      if (rng.chance(1, 2)) std::reverse(ring.begin(), ring.end());
      std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(rng.below(ring.size())),
                  ring.end());
      for (auto& p : ring) p = {apply_transform(out.transform, p.x), apply_transform(out.transform, p.y)};
    }
    out.rings = std::move(rings);
    out.description = draft.description + ", " + std::to_string(draft.in_cell_holes.size()) +
                      " in-cell holes, " + std::to_string(collinear) + " collinear vertices, " +
                      std::to_string(vertices) + " vertices, transform " + transform_name(out.transform) +
                      (options.dyadic ? ", dyadic control" : "");
    return out;
  }
  throw std::logic_error(std::string("generator: no ") + family_name(family) + " domain with at most " +
                         std::to_string(options.max_vertices) + " vertices for seed " + std::to_string(seed));
}

// Empty if the generated domain is what the generator promises (valid by
// the library's own validation, nothing merged or dropped, every edge
// axis-parallel); otherwise what is wrong. A non-empty answer is a generator
// bug, not an engine failure.
inline std::string generator_problem(const GeneratedDomain& g) {
  for (std::size_t r = 0; r < g.rings.size(); ++r)
    for (std::size_t k = 0; k < g.rings[r].size(); ++k) {
      const Point& a = g.rings[r][k];
      const Point& b = g.rings[r][(k + 1) % g.rings[r].size()];
      if ((a.x != b.x) == (a.y != b.y))
        return "ring " + std::to_string(r) + " edge " + std::to_string(k) +
               " is not axis-parallel or has length 0";
    }
  if (std::string problem = validation_problem(g); !problem.empty()) return problem;
  return {};
}

}  // namespace nicemesh::testgen
