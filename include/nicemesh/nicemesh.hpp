// nicemesh — nice (non-obtuse, no-small-angle, graded) triangulations of
// polygonal domains with holes, built on a balanced quadtree.
//
// This is the one header users include. Everything else lives in src/.
//
//   nicemesh::Domain d = nicemesh::Domain::from_rings({outer, hole1});
//   nicemesh::Result r = nicemesh::mesh(d, nicemesh::Options{});
//   nicemesh::CheckReport c = nicemesh::check(d, r.mesh);
//
// Errors are reported by exceptions derived from nicemesh::Error (see below);
// the library never exits the process and never returns a half-built mesh.
#pragma once

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace nicemesh {

struct Point {
  double x = 0;
  double y = 0;
  friend bool operator==(const Point& a, const Point& b) { return a.x == b.x && a.y == b.y; }
};

// An input segment between two points of Domain::points, with a boundary
// marker (Triangle's convention: 0 = none given). Markers are carried to the
// mesh edges that subdivide the segment.
struct Segment {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  int marker = 0;
};

// A planar straight-line graph: points, segments and hole seeds (a point
// strictly inside each hole). Rings given by from_rings() are stored the
// same way: ring 0 is the outer boundary, every further ring a hole.
struct Domain {
  std::vector<Point> points;
  std::vector<Segment> segments;
  std::vector<Point> holes;

  // Rings: first the outer boundary, then the holes, each as a list of
  // vertices (closing vertex optional, any orientation). Segments get
  // marker = ring index + 1. Hole seeds are not needed for rings: the
  // validated domain knows which ring is a hole.
  static Domain from_rings(const std::vector<std::vector<Point>>& rings);

  // Filled by from_rings(): ring_of_segment[i] is the ring of segment i.
  // Empty for PSLG input (then rings are recovered from the segments and
  // classified by the hole seeds).
  std::vector<std::uint32_t> ring_of_segment;
};

// Options with their defaults. A zero or negative size bound means "none".
struct Options {
  // Upper bound on the area of every triangle (Triangle's -a).
  double max_area = 0;
  // Upper bound on the length of every mesh edge.
  double max_size = 0;
  // Collect per-stage timings in the report (cheap; on by default).
  bool timings = true;
  // Most quadtree cells the engine may make (0: no limit). Past it the run
  // fails with MeshingError at the cell it was splitting, instead of
  // running out of memory on features far thinner than they are long (a
  // slot 1e-9 wide and 5 long would need about 5e10 cells). The tree takes
  // about 56 bytes a cell (400 million cells: 22.4 GB at the peak), so the
  // default stops at about 5.6 GB, room for tens of millions of triangles.
  std::size_t max_cells = 100'000'000;
  // Grading along the boundary (README, "General engine"). The smallest
  // cell size near a small feature follows the boundary cell by cell (the
  // classifier's tooth crawl). true: on a domain whose every ring has a
  // slanted edge and with no size bound (max_area and max_size 0), first
  // with coarse cells near the boundary (about twice the default size) and
  // the crawl for 16 cells, without vertex blocks and then with 3 x 3 ones;
  // then with the default cells, for 16 cells; each kept where the boundary
  // bands come from the band program's first tier with every angle above 25
  // degrees (and, with the coarse cells, every angle is at least 25);
  // otherwise for 1,000 cells (the domain meshed up to four times). Smaller
  // meshes: median 56.1 times CGAL's triangles on the 37 CGAL-table files
  // (with interior_fans; 46.8 without) against 93.2 without the coarse
  // cells, and 5.8 times fewer triangles with the short crawl on poly2tri's
  // polygon_test_02.dat. false: the default cells and 1,000 generations
  // everywhere, the engine before session 33.
  bool grade_boundary = true;
  // Interior cells with hanging side midpoints fanned from their centre
  // (4 + m triangles for m midpoints, every angle 45 or 90 degrees), as
  // before session 35. false: the fewest triangles with every angle at
  // least atan(1/2) = 26.57 degrees (2 + m; regions/interior_cell.hpp), the
  // smallest angle most boundary bands have anyway, and six triangles for
  // a block of four sibling cells without midpoints instead of eight: on
  // the 37 CGAL-table files 490,561 triangles instead of 602,965 (19 %
  // fewer), median ratio to CGAL's 46.8 instead of 56.1.
  bool interior_fans = false;
};

// Mesh edges that lie on input segments, with the segment's marker.
struct BoundaryEdge {
  std::uint32_t a = 0;
  std::uint32_t b = 0;
  std::uint32_t segment = 0;  // index into the validated domain's segments
  int marker = 0;
};

struct Mesh {
  std::vector<Point> vertices;
  // Counter-clockwise vertex triples.
  std::vector<std::array<std::uint32_t, 3>> triangles;
  // Every mesh edge on an input segment, once.
  std::vector<BoundaryEdge> boundary_edges;
  // vertices[0 .. num_input_vertices) are the input vertices (after the
  // validation's clean-up), in the order of the validated domain.
  std::uint32_t num_input_vertices = 0;
};

struct StageTime {
  std::string stage;
  double seconds = 0;
};

struct QualityReport {
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  std::size_t steiner_points = 0;
  double min_angle_deg = 0;  // smallest angle of any triangle
  double max_angle_deg = 0;  // largest angle of any triangle
  // Smallest angle at a corner that is not an input vertex (G3's c).
  double min_steiner_angle_deg = 0;
  // Histogram of all angles in 5-degree bins: [0,5), [5,10), ..., [175,180].
  std::array<std::size_t, 36> angle_histogram{};
  std::vector<StageTime> stage_seconds;
  std::vector<std::string> warnings;  // e.g. dropped duplicate vertices
  // How far the smallest cell size followed the boundary (the tooth
  // crawl, in cells; Options::grade_boundary): 16, or 1,000 where 16 left
  // a boundary band below 25 degrees, an acute wedge or an angle below 20
  // degrees (with either cells), or with grade_boundary off.
  int crawl_generations = 0;
  // The quadtree's coarse boundary cells made the mesh (Options::
  // grade_boundary): the first run, on domains whose every ring has a
  // slanted edge and with no size bound, where every band beside them fits
  // above 25 degrees and no angle is below 25.
  bool coarse_cells = false;
  // Half-width, in cells, of the block of equal cells around each input
  // vertex in the run that made the mesh: 3 (7 x 7) with the default cells,
  // 0 (the vertex's own cell) or 1 (3 x 3) with the coarse ones.
  int vertex_block = 0;
};

struct Result {
  Mesh mesh;
  QualityReport report;
};

// Meshes the domain. Throws InputError for invalid input, UnsupportedError
// for valid input the engine cannot handle yet, MeshingError if a guarantee
// cannot be met (never returns a mesh that fails the guarantees).
Result mesh(const Domain& domain, const Options& options = {});

// Result of the exact checker (guarantees G1 and G2 of the design notes).
struct CheckReport {
  bool valid = false;  // G1 holds: conforming, exact cover, no folds
  // G2 holds: every angle <= 90 degrees, exactly on the doubles, up to the
  // rounding tolerance of 1e-7 degrees for right angles at rounded points on
  // slanted segments (see src/check/checker.cpp).
  bool non_obtuse = false;
  std::size_t obtuse_triangles = 0;  // triangles with an angle beyond 90 + 1e-7 degrees
  // Angles over 90 degrees but within the tolerance, and the largest excess
  // (degrees, floating point); 0 means the mesh is exactly non-obtuse.
  std::size_t angles_over_90 = 0;
  double max_angle_excess_deg = 0;
  std::size_t vertices = 0;
  std::size_t triangles = 0;
  double min_angle_deg = 0;
  double max_angle_deg = 0;
  // Mesh vertices on the domain boundary that are not exactly on their input
  // segment but were accepted by the documented boundary tolerance (rounded
  // Steiner points on slanted segments; see src/check/checker.cpp), and the
  // largest distance of such a vertex to its segment (floating point, for
  // reporting; 0 when every boundary vertex is exactly on its segment).
  std::size_t boundary_vertices_off_segment = 0;
  double max_boundary_offset = 0;
  // Human-readable findings, each naming triangles/vertices/segments by index.
  std::vector<std::string> problems;
  bool ok() const { return valid && non_obtuse; }
};

CheckReport check(const Domain& domain, const Mesh& mesh);

// ---------------------------------------------------------------------------
// Errors. Every error names what is wrong and where (indices and
// coordinates); the CLI maps them to exit statuses.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The input is wrong (malformed file, self-intersection, ...). CLI exit 2.
class InputError : public Error {
 public:
  explicit InputError(const std::string& what, std::vector<std::uint32_t> indices = {},
                      std::vector<Point> points = {})
      : Error(what), indices_(std::move(indices)), points_(std::move(points)) {}
  const std::vector<std::uint32_t>& indices() const { return indices_; }
  const std::vector<Point>& points() const { return points_; }

 private:
  std::vector<std::uint32_t> indices_;
  std::vector<Point> points_;
};

// Valid input that this version cannot mesh yet (e.g. interior constraints).
// CLI exit 1.
class UnsupportedError : public Error {
 public:
  using Error::Error;
};

// The engine could not produce a mesh with the guarantees. CLI exit 1.
class MeshingError : public Error {
 public:
  explicit MeshingError(const std::string& what, Point where = {}) : Error(what), where_(where) {}
  Point where() const { return where_; }

 private:
  Point where_;
};

}  // namespace nicemesh
