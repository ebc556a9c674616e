#include "regions/ring_band.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <limits>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "geometry/format.hpp"
#include "geometry/point_key.hpp"
#include "geometry/predicates.hpp"
#include "geometry/segment_point.hpp"
#include "geometry/triangle_quality.hpp"
#include "regions/no_triangulation.hpp"
#include "util/huge_pages.hpp"

namespace nicemesh::regions {
namespace {

using geometry::key_of;
using geometry::orient2d;
using geometry::PointKey;

constexpr double kPi = 3.14159265358979323846;
constexpr float kUnreached = -1.0f;
constexpr float kStartScore = 1e9f;

// Tents at convex staircase corners, at these fractions of the sides.
constexpr int kTentScales = 3;
constexpr double kTentScale[kTentScales] = {1.0, 0.75, 0.5};
// Pockets (a U-shaped bay of the staircase) up to this many squares wide.
constexpr int kPocketWidth = 6;
// Lower nodes per staircase vertex: the vertex, a split-ear midpoint, two
// points per tent scale, the inner points of a pocket's bridge,
constexpr std::size_t kTentSlot = 2;
constexpr std::size_t kBridgeSlot = kTentSlot + 2 * kTentScales;
// the centre of a square step's fan, and that of a square step with a
// lead-in (it starts on the square's fourth side, at a vertex that may
// have a step of its own).
constexpr std::size_t kStepSlot = kBridgeSlot + (kPocketWidth - 1);
constexpr std::size_t kLeadStepSlot = kStepSlot + 1;
// The off-centre fan points of a square step without leads (see
// square_step_off_centres): two walls, kOffCentres offsets each.
constexpr int kOffCentres = 3;
constexpr double kOffCentreOffset[kOffCentres] = {0.25, 0.3125, 0.375};
constexpr std::size_t kOffStepSlot = kLeadStepSlot + 1;
constexpr std::size_t kSlots = kOffStepSlot + 2 * kOffCentres;

using geometry::format_point;

double dist(const Point& a, const Point& b) { return std::hypot(b.x - a.x, b.y - a.y); }
// |ab| > r, without the square root (the program's hot test).
bool farther_than(const Point& a, const Point& b, double r) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return dx * dx + dy * dy > r * r;
}
Point midpoint(const Point& a, const Point& b) { return {(a.x + b.x) / 2, (a.y + b.y) / 2}; }

// Right angles on slanted edges (perpendicular feet) are rounded, so the
// band judges them within G2's tolerance (geometry/predicates.hpp).
constexpr auto kRightAngles = geometry::RightAngles::within_tolerance;

// A floating-point filter in front of the exact test: clockwise, or a
// corner whose cosine is below -1e-8 (more than 5e-7 degrees beyond 90,
// far outside G2's tolerance of 1e-7 degrees), with margins that dwarf the
// rounding of the products. Most candidate triangles of the program fail
// here. Only where squared lengths underflow could it reject a nice
// triangle; that loses a candidate, never correctness (every band is
// verified exactly before it is used).
//
// With a rounding allowance r (RingBand::rounding_, 0 unless the ring's
// coordinates are large against its cells) a corner passes while its dot is
// at least -r times its longer leg, and the filter keeps a margin of twice
// that.
bool certainly_not_nice(const Point& a, const Point& b, const Point& c, double rounding = 0) {
  const double abx = b.x - a.x, aby = b.y - a.y, bcx = c.x - b.x, bcy = c.y - b.y, cax = a.x - c.x,
               cay = a.y - c.y;
  const double ab2 = abx * abx + aby * aby, bc2 = bcx * bcx + bcy * bcy, ca2 = cax * cax + cay * cay;
  const double cross = abx * (-cay) - aby * (-cax);  // (b - a) x (c - a)
  if (cross < 0 && cross * cross > 1e-20 * ab2 * ca2) return true;
  // Corner dots: at a, (b - a).(c - a) = -(ab . ca); similarly at b and c.
  const double da = -(abx * cax + aby * cay), db = -(abx * bcx + aby * bcy), dc = -(bcx * cax + bcy * cay);
  const double r2 = 4 * rounding * rounding;
  auto beyond = [r2](double d, double l1, double l2) {
    return d < 0 && d * d > 1e-16 * l1 * l2 && d * d > r2 * std::max(l1, l2);
  };
  return beyond(da, ab2, ca2) || beyond(db, ab2, bc2) || beyond(dc, bc2, ca2);
}

// Non-obtuse up to the rounding of the ring points: counter-clockwise
// (exact), and at each corner o with legs u, v within G2's tolerance or,
// if o is a movable ring point (bit 0, 1, 2 of `movable` for a, b, c), with
// u . v >= -rounding max(|u|, |v|) (floating point): moving o by `rounding`
// turns its shorter leg by at most rounding / min(|u|, |v|). At a fixed
// corner (an input vertex, a staircase point) no allowance: moving its
// neighbours could not open an angle that several triangles share (the
// halves of a vertex of 180.00006 degrees). Only the program's choices use
// it; certify_ring_points then moves the ring points so that the triangles
// hold G2 exactly as verify checks it.
bool nice_up_to_rounding(const Point& a, const Point& b, const Point& c, double rounding, unsigned movable) {
  if (geometry::orient2d(a, b, c) <= 0) return false;
  auto corner = [rounding](const Point& o, const Point& p, const Point& q, bool moves) {
    if (!geometry::obtuse_beyond_tolerance(o, p, q)) return true;
    if (!moves) return false;
    const double ux = p.x - o.x, uy = p.y - o.y, vx = q.x - o.x, vy = q.y - o.y;
    return -(ux * vx + uy * vy) <= rounding * std::max(std::hypot(ux, uy), std::hypot(vx, vy));
  };
  return corner(a, b, c, (movable & 1u) != 0) && corner(b, c, a, (movable & 2u) != 0) &&
         corner(c, a, b, (movable & 4u) != 0);
}

// The program's score of a triangle: the squared sine of its smallest angle
// (the corner `skip` left out; geometry::min_angle_sin2), -1 if it is not
// counter-clockwise and non-obtuse (exact, within the tolerance). On the
// angles of a non-obtuse triangle (0 to 90 degrees) the squared sine grows
// with the angle, so the program's max-min choices are those of the angles
// themselves, without the two atan2 calls a triangle that cost a sixth of
// the band's time. A triangle whose score is at most `floor` cannot raise a
// state the program already reached with `floor`, so it scores -1 before
// the exact tests, which cost most of the program's time; the choices are
// the same as without the floor.
float triangle_score(const Point& a, const Point& b, const Point& c, int skip = -1, float floor = kUnreached,
                     double rounding = 0, unsigned movable = 0) {
  if (certainly_not_nice(a, b, c, rounding)) return kUnreached;
  const auto score = static_cast<float>(geometry::min_angle_sin2(a, b, c, skip));
  if (score <= floor) return kUnreached;
  if (movable != 0 && rounding > 0 ? !nice_up_to_rounding(a, b, c, rounding, movable)
                                   : !geometry::nice_triangle(a, b, c, kRightAngles))
    return kUnreached;
  return score;
}

// The score of an angle of `deg` degrees (see triangle_score), as a bar of
// the program: none (kUnreached) for 0.
float bar_of(double deg) {
  return deg > 0 ? static_cast<float>(std::pow(std::sin(deg * (kPi / 180)), 2)) : kUnreached;
}

// Bounding box of a block of consecutive upper points (see rejects_all).
struct PointBox {
  double x0, y0, x1, y1;
};

// The first tests of upper_step(node, x, y) for one (node, x) and many y,
// with the constants of the pair computed once: the step's triangle
// (u, w, L) (u = upper point x, w = upper point y, L the node) is refused
// if |uw| exceeds the reach, or if it is clockwise or obtuse at u or at L
// by a margin (the three are linear in w). A rejection here implies one by
// upper_step (farther_than is the same test; beyond the margins the
// cosine is below -1e-6, far beyond certainly_not_nice's -1e-8 whatever
// the rounding), so the program's values are unchanged; it skips about
// half of the calls, which cost most of the band's time.
class UpperStepFilter {
 public:
  UpperStepFilter(const Point& u, const Point& l, double reach, double rounding = 0)
      : u_(u),
        l_(l),
        reach_(reach),
        lx_(l.x - u.x),
        ly_(l.y - u.y),
        ul_(std::sqrt(lx_ * lx_ + ly_ * ly_)) {  // |L - u|; not hypot: slower
    // Plus twice triangle_score's rounding allowance (its longer leg is at
    // most reach + |L - u|).
    margin_u_ = 1e-6 * ul_ * reach + 2 * rounding * (reach + ul_);
    margin_l_ =
        1e-6 * ul_ * (reach + ul_) + 2 * rounding * (reach + ul_);  // |wL| <= |wu| + |uL| within the reach
  }
  bool rejects(const Point& w) const {
    if (farther_than(u_, w, reach_)) return true;
    const double wx = w.x - u_.x, wy = w.y - u_.y, lx = lx_, ly = ly_;
    const double at_u = wx * lx + wy * ly;                            // (w - u) . (L - u)
    const double cross = wx * ly - wy * lx;                           // (w - u) x (L - u)
    const double at_l = (w.x - l_.x) * (-lx) + (w.y - l_.y) * (-ly);  // (w - L) . (u - L)
    return at_u < -margin_u_ || cross < -margin_u_ || at_l < -margin_l_;
  }
  // True only if rejects(w) holds for every point w of the box: the box is
  // farther than the reach, or one of the three linear forms of rejects is
  // below its margin at the box corner where the form is largest. The slack
  // covers the rounding of a form at that corner and at any point of the
  // box (coordinates of one ulp `ulp` at most, lengths up to `ext`): both
  // use the same rounded L - u, so the form at a point is at most the form
  // at the corner in exact arithmetic, and within the slack in floating
  // point. A block it skips holds no point that rejects would let through.
  bool rejects_all(const PointBox& b, double ulp) const {
    const double dx = std::max({b.x0 - u_.x, 0.0, u_.x - b.x1});
    const double dy = std::max({b.y0 - u_.y, 0.0, u_.y - b.y1});
    const double r = reach_ * (1 + 1e-9) + 8 * ulp;
    if (dx * dx + dy * dy > r * r) return true;
    const double ext = reach_ + ul_ + (b.x1 - b.x0) + (b.y1 - b.y0);
    const double slack = 16 * (ulp + 2.3e-16 * ext) * (std::fabs(lx_) + std::fabs(ly_));
    // (w - u) . (L - u), largest towards L - u.
    const double ax = lx_ >= 0 ? b.x1 : b.x0, ay = ly_ >= 0 ? b.y1 : b.y0;
    if ((ax - u_.x) * lx_ + (ay - u_.y) * ly_ < -margin_u_ - slack) return true;
    // (w - u) x (L - u) = (w - u).x ly - (w - u).y lx.
    const double cx = ly_ >= 0 ? b.x1 : b.x0, cy = lx_ <= 0 ? b.y1 : b.y0;
    if ((cx - u_.x) * ly_ - (cy - u_.y) * lx_ < -margin_u_ - slack) return true;
    // (w - L) . (u - L), largest towards u - L.
    const double bx = lx_ >= 0 ? b.x0 : b.x1, by = ly_ >= 0 ? b.y0 : b.y1;
    return (bx - l_.x) * (-lx_) + (by - l_.y) * (-ly_) < -margin_l_ - slack;
  }

 private:
  Point u_, l_;
  double reach_, lx_, ly_, ul_ = 0, margin_u_ = 0, margin_l_ = 0;
};

struct UpperPoint {
  Point p;
  double pos = 0;            // arc length from the ring's first vertex
  std::uint32_t edge = 0;    // ring edge of the piece that starts here
  std::int32_t vertex = -1;  // Boundary vertex, if this is a ring vertex
  std::int32_t fan = -1;     // the vertex whose ring point this is
  float phi = 0;             // a ring point: its angle at that vertex from the incoming edge
  float theta = 0;           // a ring point: the vertex's interior angle
  bool optional = false;
  bool cuttable = false;  // an acute vertex: the band may cut it off
  bool movable = false;   // rounded (certify_ring_points): on a slanted edge, not a projection; a ring point
};

struct LowerNode {
  Point p;
  double pos = 0;           // unwrapped arc length of the nearest ring point
  double g = 0;             // cell size
  std::int32_t stair = -1;  // staircase vertex (rotated index), -1 for a split-ear or tent point
};

// A step along the lower chain to node `to`, with the triangles it fixes
// besides the one on the upper point (ears, split ears, tents): 28 bytes,
// the triangles kept apart (RingBand::fixed_), since the sweep reads the
// moves of every node it passes and most moves fix none.
struct LowerMove {
  std::uint32_t to;
  float extra = kStartScore;      // smallest score of the fixed triangles
  std::uint32_t fixed_begin = 0;  // the fixed triangles: RingBand::fixed_[fixed_begin ...]
  std::int32_t notch = -1;        // the staircase corner cut off (still on the band boundary)
  std::int32_t notch_end = -1;    // a pocket: staircase vertices notch..notch_end stay on the boundary
  std::int32_t fill = -1;         // a pocket: index of its fill triangles in RingBand::fills_
  std::int16_t incoming = -1;     // its index among the moves into `to` (RingBand::incoming)
  std::uint8_t fixed_count = 0;
};

LowerMove side_move(std::uint32_t to) { return LowerMove{to}; }

// A wanted point on a ring edge. Feet and projections make right angles
// with the staircase (the foot with the segment to it; a projection with a
// staircase side), so they are placed as precisely as doubles allow: the
// foot rounded (its right angle then holds within G2's tolerance), a
// projection with the staircase vertex's y (horizontal) or x (vertical)
// copied exactly, so that its right angle at the staircase is exact.
// Gap points need no right angle and may move to an exact point nearby.
struct EdgeCandidate {
  enum Kind : std::uint8_t { foot, horizontal, vertical, diagonal, gap };
  double t = 0;
  double g = 0;  // cell size there
  Kind kind = gap;
  double fixed = 0;  // the copied coordinate of a projection
};

// How the program reached a state (k, x): by an upper step from upper point
// x - dx of node k (move < 0; an upper step spans at most 400 points), or
// by the lower move RingBand::incoming(k)[move] at the same upper point x
// (lower moves keep x). 4 bytes: the table has a state per node and upper
// point of its window (37 million on the outer ring of the disk5000
// benchmark), and it is left uninitialised (see solve); each byte of it is
// a fresh page to fault in.
struct Back {
  std::int16_t move;
  std::uint16_t dx;
};
// The band's per-node and per-point arrays are util::HugePageVector: on
// the disk5000 benchmark's outer ring a few of them hold tens of megabytes
// (494,641 lower nodes, 15 slots per staircase vertex), whose 4 KiB page
// faults took about a tenth of the band's time.
constexpr std::int64_t kMaxUpperStep = 400;  // points an upper step may span (solve)
// Upper points per block of the y loop's skips (solve, build_upper_blocks).
constexpr std::int64_t kUpperBlock = 16;

class RingBand {
 public:
  RingBand(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs,
           const RingBandOptions& options)
      : tree_(tree), b_(tree.boundary()), ring_(ring), stairs_(stairs), opt_(options) {
    std::sort(opt_.cut_segments.begin(), opt_.cut_segments.end());
  }

  BandResult run();

 private:
  struct Foot {
    std::uint32_t k = 0;  // ring order index of the edge
    double t = 0;
    double d = std::numeric_limits<double>::infinity();
  };

  void walk_ring();
  // The nearest point of this ring to p, from the edge lists of p's leaf
  // or, if it lists no edge of the ring within reach of the leaf, of the
  // nearest ancestor that does (every ring edge if none); nearby_edges gets
  // that list's ring edges.
  Foot nearest_on_ring(const Point& p, std::vector<std::uint32_t>* nearby_edges) const {
    return nearest_accepted(p, nearby_edges, [](const Point&) { return true; });
  }
  // The same among the feet q with accept(q): from the first list (leaf,
  // then ancestors) that has one within its reach; none (d infinite) if no
  // ring edge has.
  template <class Accept>
  Foot nearest_accepted(const Point& p, std::vector<std::uint32_t>* nearby_edges, Accept accept) const;
  // The wanted points of the ring edges and what finds them (the staircase
  // grid, turns and square steps): the same for both tiers of run.
  void prepare_upper();
  // The upper points of the tier (lean_) from what prepare_upper found.
  void build_upper();
  // Does the lean tier leave out ring points (a vertex that gets a fan
  // lies within opt_.lean_fans_within_deg of straight)?
  bool has_lean_fans() const;
  // Does some vertex of the ring get a fan (so that the dense tier has rays
  // to add)?
  bool has_fans() const;
  bool gets_fan(double theta) const {
    const bool cuttable = theta < 90.0 + geometry::kRightAngleToleranceDeg;
    return (theta > opt_.fan_above && !cuttable) || (cuttable && theta > opt_.fan_acute_above);
  }
  // A vertex whose fan the lean tier thins (0 turns the tier off).
  bool lean_vertex(double theta) const { return std::fabs(theta - 180.0) < opt_.lean_fans_within_deg; }
  std::vector<std::vector<EdgeCandidate>> edge_candidates();
  void add_ring_points(std::size_t k, double theta);
  void add_edge_points(std::size_t k, std::vector<EdgeCandidate>& c, std::vector<EdgeCandidate>& partners);
  std::vector<std::vector<EdgeCandidate>> isosceles_partners(
      const std::vector<std::vector<EdgeCandidate>>& cand) const;
  // Ring edge k is the cut A B of an acute vertex (opt_.cut_segments).
  bool on_cut(std::size_t k) const {
    return std::binary_search(opt_.cut_segments.begin(), opt_.cut_segments.end(),
                              b_.edges[ring_edges_[k]].segment);
  }
  // The lower chain: its nodes and moves (both tiers).
  void build_lower();
  // Each node's window of upper points and the table's layout (per tier).
  void build_windows();
  // The best band over the start states (see run), with the first bar and
  // again with none if the bar finds none; for the lean tier only the
  // nearest start, with the first bar only.
  struct Search {
    float best = kUnreached;
    std::int64_t best_x = -1;   // its start, -1: none
    bool back_of_best = false;  // the back pointers of the last solve are best_x's
    std::int64_t nearest_start = 0;
  };
  Search search(bool lean_tier);
  // The band of a search that found one; none if its ring points cannot
  // be certified (certify_ring_points; `uncertified` gets the place).
  std::optional<BandResult> band_of(const Search& s, Point& uncertified);
  // One tier of run: lean or dense fans (lean_, dense_) or neither (the
  // full program). Its band, if the program finds one whose ring points can
  // be certified, with its score in `best`; otherwise none, and `failure`
  // (if given) gets why, with the place.
  enum class Tier { lean, full, dense };
  std::optional<BandResult> run_tier(Tier tier, float& best, std::optional<detail::NoTriangulation>* failure);
  // A pocket at staircase vertex i (see the definition).
  void add_pocket(std::size_t i, const std::vector<double>& P, std::vector<std::uint8_t>& has_node);
  // Numbers the nodes that exist (has_node) densely, in slot order.
  void compact_nodes(const std::vector<std::uint8_t>& has_node);
  // Square steps (see add_square_step): found on the cyclic staircase
  // before the upper points, which take their ray points; their moves are
  // added with the lower chain.
  struct SquareStep {
    std::size_t i = 0, c = 0, l = 0;  // stairs_ indices, c and l counted on from i (may pass n)
    Point o;                          // the square's centre
    double a = 0;                     // its side
    // The staircase reaches i along the square's fourth side (its last
    // lead_in vertices before i lie on it) or leaves l along the third (its
    // first lead_out vertices after l): the move starts at the first vertex
    // on the fourth side and ends at the last on the third (see
    // find_square_steps).
    std::size_t lead_in = 0, lead_out = 0;
  };
  void find_square_steps();
  // Staircase vertex j of stairs_ (the cyclic order, j unwrapped: taken
  // modulo its size), as square steps count their indices.
  const StairVertex& stair_at(std::size_t j) const { return stairs_.vertices[j % stairs_.vertices.size()]; }
  void add_square_step(std::size_t i, std::size_t l, const SquareStep& st, const std::vector<double>& P,
                       std::vector<std::uint8_t>& has_node);
  // The off-centre fan points of a square step without leads, in slot
  // order (none for a step with a lead; see add_square_step).
  std::vector<Point> square_step_off_centres(const SquareStep& st) const;
  // next_turn_[i]: the first staircase vertex after i (stairs_ order,
  // unwrapped: in (i, i + n]) where the staircase turns, i.e. that is not
  // inside a straight run. One pass, so that the pockets and square steps
  // find the end of a run in O(1) instead of walking it from every vertex.
  void find_turns();
  // The end of the straight run from vertex i of stair_ (rotated): the next
  // turn, at most the last vertex n; i itself if i is the last.
  std::size_t run_end(std::size_t i) const {
    const std::size_t n = stairs_.vertices.size();
    if (i >= n) return i;
    const std::size_t o = (start_ + i) % n;
    return std::min(i + (next_turn_[o] - o), n);
  }
  // Points where the ray from p along dir crosses a ring edge within reach.
  void add_ray_candidates(std::vector<std::vector<EdgeCandidate>>& cand, const Point& p, const Point& dir,
                          double g, double reach);
  // The ring foot that places staircase vertex i (stairs_ order) along the
  // ring: the nearest, unless it lies across the interior cells (where the
  // interior is a few cells thin, the nearest edge may be the ring's other
  // side, and the vertex's position would jump along the ring: the windows
  // of the program then miss the band's true upper points; comb domains had
  // no band there). Then the nearest foot on the band's side.
  Foot stair_foot(std::size_t i, const Foot& nearest) const;
  // Staircase vertices within distance r of p (a hash grid of cell r_grid).
  std::vector<StairVertex> near_stairs(const Point& p, double r) const;
  // Extended upper index x -> point and position.
  // Extended indices run over a few turns of the ring (the program's
  // states lie in turns 1 and 2, the windows reach into 0 and 3); the
  // division is the program's most frequent operation, so these subtract.
  std::int64_t wrap(std::int64_t x) const {
    if (x < 2 * m_) return x < m_ ? x : x - m_;
    return x < 3 * m_ ? x - 2 * m_ : (x < 4 * m_ ? x - 3 * m_ : x % m_);
  }
  // The next mandatory upper point after extended index x (extended).
  std::int64_t next_mandatory(std::int64_t x) const {
    const std::int64_t r = wrap(x);
    return next_mandatory_[static_cast<std::size_t>(r)] + (x - r);
  }
  const UpperPoint& up(std::int64_t x) const { return upper_[static_cast<std::size_t>(wrap(x))]; }
  double up_pos(std::int64_t x) const {
    return upper_[static_cast<std::size_t>(x % m_)].pos + S_ * (x / m_ - 1);
  }
  bool covers_reflex(std::uint32_t node, const Point& a, const Point& b, const Point& c) const;
  // The score of a step (the smallest angle of its triangles, -1 if one is
  // not nice or none can score above `floor`); `out` gets the triangles.
  float upper_step(std::uint32_t node, std::int64_t x, std::int64_t y, std::vector<std::array<Point, 3>>* out,
                   float floor = kUnreached) const;
  float lower_step(std::uint32_t node, const LowerMove& mv, std::int64_t x,
                   std::vector<std::array<Point, 3>>* out, float floor = kUnreached) const;
  // The program from start x0. States whose value is at most `bar` are not
  // expanded: a path through them cannot end above `bar` (values only fall
  // along a path), so every state that can is computed exactly as without
  // it, and a result at most `bar` means only that this start is no better.
  float solve(std::int64_t x0, bool keep_back, float bar = kUnreached);
  // The program's pass over the states (solve and starts_beating; Labels
  // is ValueLabels or StartLabels); returns the last node it reached.
  template <class Labels>
  std::size_t sweep(Labels& labels, float bar) const;
  std::vector<bool> starts_beating(const std::vector<std::int64_t>& starts, float bar);
  // Slot of state (lower node k, upper point x) in the program's table
  // (value_, back_row_, mask_); x must lie in node k's window.
  std::int64_t state(std::size_t k, std::int64_t x) const { return row_start_[k] + (x - lo_[k]); }
  // Node k's row: its first slot and its number of states.
  std::size_t row_size(std::size_t k) const {
    return static_cast<std::size_t>(std::max<std::int64_t>(0, hi_[k] - lo_[k] + 1));
  }
  // Lays the table out (see rows_), after build_lower.
  void lay_out_rows();
  // The back pointer that the last keep_back solve gave state (k, x).
  Back back_of(std::size_t k, std::int64_t x) const;
  std::optional<BandResult> reconstruct(std::int64_t x0, Point& uncertified);
  void build_upper_blocks();
  void verify(const BandResult& r, const std::vector<std::pair<Point, Point>>& boundary) const;
  // False (`at` the place) if a triangle stays obtuse.
  bool certify_ring_points(BandResult& r, std::vector<std::pair<Point, Point>>& boundary,
                           const std::vector<std::int64_t>& used_x, Point& at) const;

  const quadtree::FeatureTree& tree_;
  const detail::Boundary& b_;
  std::uint32_t ring_;
  const Staircase& stairs_;
  RingBandOptions opt_;

  std::vector<std::uint32_t> ring_edges_;  // ring order
  std::vector<double> start_pos_;          // per ring order index
  std::vector<std::int32_t> order_of_edge_;
  double S_ = 0;

  // The tier of run: the lean fans (see RingBandOptions::lean_fans_within_deg)
  // or the dense ones (RingBandOptions::dense_fans_below_deg).
  bool lean_ = false, dense_ = false;
  // The lower chain has the off-centre square steps (the last tier's).
  bool off_centres_ = false;
  // prepare_upper's wanted points and isosceles partners, per ring edge.
  std::vector<std::vector<EdgeCandidate>> candidates_, partners_;
  util::HugePageVector<UpperPoint> upper_;
  std::int64_t m_ = 0;
  // Per block of kUpperBlock upper points (by index, the last one shorter):
  // their bounding box. solve's upper steps pass over a block that
  // UpperStepFilter::rejects_all (see build_upper_blocks); coord_ulp_ is
  // one ulp of the band's largest coordinate.
  std::vector<PointBox> upper_boxes_;
  double coord_ulp_ = 0;
  util::HugePageVector<std::int64_t> next_mandatory_;  // per upper index (cyclic, may exceed m_)

  std::vector<StairVertex> stair_;  // rotated so that stair_[0] is the start
  util::HugePageVector<LowerNode> lower_;
  // The lower moves out of each node, node k's at
  // lower_moves_[move_begin_[k] .. move_begin_[k + 1]) (moves_from). While
  // build_lower makes them, they are pending_moves_ (slot, move), in the
  // order made; compact_nodes sorts them by node, keeping that order
  // among the moves of a node (the index of a move is part of its back
  // pointer).
  util::HugePageVector<LowerMove> lower_moves_;
  util::HugePageVector<std::uint32_t> move_begin_;
  std::vector<std::pair<std::uint32_t, LowerMove>> pending_moves_;
  void add_move(std::uint32_t from, const LowerMove& mv) { pending_moves_.emplace_back(from, mv); }
  std::span<const LowerMove> moves_from(std::size_t k) const {
    return {lower_moves_.data() + move_begin_[k], move_begin_[k + 1] - move_begin_[k]};
  }
  // The lower moves into each node, as (node, index in moves_from):
  // node k's are incoming_[incoming_begin_[k] .. incoming_begin_[k + 1]).
  std::vector<std::pair<std::uint32_t, std::uint16_t>> incoming_;
  util::HugePageVector<std::uint32_t> incoming_begin_;
  std::span<const std::pair<std::uint32_t, std::uint16_t>> incoming(std::size_t k) const {
    return {incoming_.data() + incoming_begin_[k], incoming_begin_[k + 1] - incoming_begin_[k]};
  }
  // The triangles that lower moves fix (LowerMove::fixed_begin).
  std::vector<std::array<Point, 3>> fixed_;
  // A move to `to` that fixes `triangles` (their smallest score `score`)
  // and cuts off staircase corner `notch`.
  LowerMove fixing_move(std::uint32_t to, float score, std::initializer_list<std::array<Point, 3>> triangles,
                        std::int32_t notch) {
    LowerMove mv{to, score};
    mv.fixed_begin = static_cast<std::uint32_t>(fixed_.size());
    mv.fixed_count = static_cast<std::uint8_t>(triangles.size());
    mv.notch = notch;
    fixed_.insert(fixed_.end(), triangles);
    return mv;
  }
  std::vector<std::vector<std::array<Point, 3>>> fills_;
  std::vector<SquareStep> square_steps_;
  std::vector<std::size_t> next_turn_;  // see find_turns
  std::size_t start_ = 0;               // stair_[i] = stairs_.vertices[(start_ + i) % n]
  util::HugePageVector<std::int64_t> lo_, hi_;
  util::HugePageVector<std::vector<std::uint32_t>> reflex_near_;
  std::vector<std::uint32_t> vertex_node_;  // per staircase vertex (rotated index): its node
  // The program's table: one row of states (the node's window of upper
  // points) per lower node. A sweep writes only into the rows of the node it
  // is at and of the nodes up to max_jump_ ahead (lower moves go forward,
  // at most that far), and reads back only those, so the rows live in a
  // ring of rows_ (a power of two above max_jump_) rows of max_row_ slots,
  // each row cleared when its node comes within max_jump_ and retired
  // (its back pointers and results kept) when the sweep is past it. On
  // issue 3's 5,000-vertex disk the outer ring's lean tier has 92,427 nodes
  // and 22.9 million states in windows of up to 299 points, and moves of up
  // to 29 nodes: a ring of 32 rows (256 while nodes were numbered by slot,
  // compact_nodes) instead of a table of 91 MB of values and as much of
  // back pointers. Where the ring would not be smaller (rows_ 0), every
  // node has its own row.
  std::size_t rows_ = 0, max_row_ = 0, max_jump_ = 0, table_size_ = 0;
  util::HugePageVector<std::int64_t> row_start_;  // per node: the slot of its first state
  std::vector<float> value_;                      // per slot (solve)
  std::vector<Back> back_row_;                    // per slot, where a keep_back solve wrote a value
  std::vector<std::uint16_t> mask_;               // per slot (starts_beating)
  // The back pointers of the states a keep_back solve reached: per node,
  // its range of backs_, in order of x.
  util::HugePageVector<std::pair<std::uint32_t, std::uint32_t>> back_range_;
  util::HugePageVector<std::pair<std::uint32_t, Back>> backs_;  // (x - lo_[k], back pointer)
  // The last node that the last solve reached (wrote a value into): with
  // no bar, the last node with a state worth >= 0.
  std::size_t last_reached_ = 0;
  std::vector<double> stair_pos_;  // per original staircase index
  double grid_ = 0;
  // The program's rounding allowance (see nice_up_to_rounding), a length:
  // 0 unless a rounded ring point can tip a right angle by more than G2's
  // tolerance, i.e. unless 4 ulp of the ring's largest coordinate over its
  // smallest cell exceeds sin(1e-7 degrees) (coordinates offset by 1e6
  // with cells of 1e-3, say). Set by run.
  double rounding_ = 0;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> stair_grid_;
  std::uint64_t grid_key(double x, double y) const {
    const auto i = static_cast<std::int64_t>(std::floor(x / grid_)),
               j = static_cast<std::int64_t>(std::floor(y / grid_));
    return (static_cast<std::uint64_t>(i) << 32) ^ static_cast<std::uint64_t>(j & 0xFFFFFFFF);
  }
};

void RingBand::walk_ring() {
  std::uint32_t e0 = 0;
  while (b_.edges[e0].ring != ring_) ++e0;
  order_of_edge_.assign(b_.edges.size(), -1);
  std::uint32_t e = e0;
  do {
    order_of_edge_[e] = static_cast<std::int32_t>(ring_edges_.size());
    ring_edges_.push_back(e);
    e = b_.next_edge[b_.edges[e].b];
  } while (e != e0);
  start_pos_.resize(ring_edges_.size() + 1);
  start_pos_[0] = 0;
  for (std::size_t k = 0; k < ring_edges_.size(); ++k) {
    const auto& ed = b_.edges[ring_edges_[k]];
    start_pos_[k + 1] = start_pos_[k] + dist(b_.vertices[ed.a], b_.vertices[ed.b]);
  }
  S_ = start_pos_.back();
}

template <class Accept>
RingBand::Foot RingBand::nearest_accepted(const Point& p, std::vector<std::uint32_t>* nearby_edges,
                                          Accept accept) const {
  // Trusting the first list with a ring edge instead (beyond its reach an
  // unlisted edge can be nearer) gave moderate domain 5034 an edge 0.68
  // away at a staircase vertex 0.3755 from another: no ring points faced
  // the vertex and there was no band.
  auto foot = [&](std::uint32_t e) {
    return detail::closest_on_segment(p, b_.vertices[b_.edges[e].a], b_.vertices[b_.edges[e].b]);
  };
  const quadtree::FeatureTree::NearestEdge n =
      tree_.nearest_listed_edge(tree_.leaf_containing(p), [&](std::uint32_t e) {
        if (b_.edges[e].ring != ring_) return std::numeric_limits<double>::infinity();
        const detail::SegmentFoot f = foot(e);
        return accept(f.q) ? dist(f.q, p) : std::numeric_limits<double>::infinity();
      });
  if (nearby_edges) {
    nearby_edges->clear();
    if (n.edge >= 0)
      for (std::uint32_t e : tree_.edges_near(n.cell))
        if (b_.edges[e].ring == ring_) nearby_edges->push_back(e);
  }
  Foot best;
  if (n.edge < 0) return best;
  const auto e = static_cast<std::uint32_t>(n.edge);
  return {static_cast<std::uint32_t>(order_of_edge_[e]), foot(e).t, n.d};
}

std::vector<StairVertex> RingBand::near_stairs(const Point& p, double r) const {
  std::vector<StairVertex> out;
  const auto span = static_cast<int>(std::ceil(r / grid_));
  if (span > 64) {
    for (const StairVertex& sv : stairs_.vertices)
      if (dist(sv.p, p) <= r) out.push_back(sv);
    return out;
  }
  for (int di = -span; di <= span; ++di)
    for (int dj = -span; dj <= span; ++dj) {
      const auto it = stair_grid_.find(grid_key(p.x + di * grid_, p.y + dj * grid_));
      if (it == stair_grid_.end()) continue;
      for (std::uint32_t i : it->second)
        if (dist(stairs_.vertices[i].p, p) <= r) out.push_back(stairs_.vertices[i]);
    }
  return out;
}

RingBand::Foot RingBand::stair_foot(std::size_t i, const Foot& nearest) const {
  const std::size_t n = stairs_.vertices.size();
  const Point& p = stairs_.vertices[i].p;
  const Point& prev = stairs_.vertices[(i + n - 1) % n].p;
  const Point& next = stairs_.vertices[(i + 1) % n].p;
  const int turn = orient2d(prev, p, next);
  if (turn > 0) return nearest;  // a convex corner of the interior: the band is 270 degrees around p
  // Right normals of the two staircase sides at p: the band's side.
  const double lin = dist(prev, p), lout = dist(p, next);
  const Point nin{(p.y - prev.y) / lin, -(p.x - prev.x) / lin};
  const Point nout{(next.y - p.y) / lout, -(next.x - p.x) / lout};
  // Across the interior: at a notch, against the bisector of the band's
  // quarter; on a straight run, more than 45 degrees into the interior.
  auto across = [&](const Point& q) {
    const double dx = q.x - p.x, dy = q.y - p.y;
    if (turn < 0) return dx * (nin.x + nout.x) + dy * (nin.y + nout.y) < 0;
    return dx * nin.x + dy * nin.y < -std::sqrt(0.5) * std::hypot(dx, dy);
  };
  const auto& ne = b_.edges[ring_edges_[nearest.k]];
  const Point& na = b_.vertices[ne.a];
  const Point& nb = b_.vertices[ne.b];
  if (!across({na.x + nearest.t * (nb.x - na.x), na.y + nearest.t * (nb.y - na.y)})) return nearest;
  // The nearest foot on the band's side; the nearest foot if none.
  const Foot f = nearest_accepted(p, nullptr, [&](const Point& q) { return !across(q); });
  return f.d < std::numeric_limits<double>::infinity() ? f : nearest;
}

// Wanted points on every ring edge (ring order): the feet and the
// horizontal and vertical projections of the staircase vertices within
// reach. Also fills stair_pos_.
std::vector<std::vector<EdgeCandidate>> RingBand::edge_candidates() {
  std::vector<std::vector<EdgeCandidate>> cand(ring_edges_.size());
  stair_pos_.resize(stairs_.vertices.size());
  std::vector<std::uint32_t> nearby;
  for (std::size_t i = 0; i < stairs_.vertices.size(); ++i) {
    const StairVertex& sv = stairs_.vertices[i];
    const Foot f = stair_foot(i, nearest_on_ring(sv.p, &nearby));
    const double len = start_pos_[f.k + 1] - start_pos_[f.k];
    stair_pos_[i] = start_pos_[f.k] + f.t * len;
    const double reach = opt_.max_reach * sv.g;
    for (std::uint32_t e : nearby) {
      const std::size_t k = static_cast<std::size_t>(order_of_edge_[e]);
      const Point& a = b_.vertices[b_.edges[e].a];
      const Point& q = b_.vertices[b_.edges[e].b];
      const double dx = q.x - a.x, dy = q.y - a.y;
      const double t = detail::foot_parameter(sv.p, a, q);
      const double d = std::fabs((sv.p.x - a.x) * dy - (sv.p.y - a.y) * dx) / std::hypot(dx, dy);
      if (t > 0 && t < 1 && d <= reach) cand[k].push_back({t, sv.g, EdgeCandidate::foot, 0});
      if (dy != 0) {
        const double th = (sv.p.y - a.y) / dy;
        if (th > 0 && th < 1 && std::fabs(a.x + th * dx - sv.p.x) <= reach)
          cand[k].push_back({th, sv.g, EdgeCandidate::horizontal, sv.p.y});
      }
      if (dx != 0) {
        const double tv = (sv.p.x - a.x) / dx;
        if (tv > 0 && tv < 1 && std::fabs(a.y + tv * dy - sv.p.y) <= reach)
          cand[k].push_back({tv, sv.g, EdgeCandidate::vertical, sv.p.x});
      }
    }
  }
  // Square steps turn the lower chain onto the square's diagonal
  // (add_square_step). Its sides A O and O L meet the ring at right angles
  // only where the lines through A, O and L normal to the diagonal (the
  // direction from the corner to O) cross the ring, so those points are
  // wanted too.
  for (const SquareStep& st : square_steps_) {
    const StairVertex& c = stair_at(st.c);
    const Point dir{st.o.x - c.p.x, st.o.y - c.p.y};
    const double reach = 2 * opt_.max_reach * st.a;
    for (const Point& p : {stair_at(st.i).p, st.o, stair_at(st.l).p})
      add_ray_candidates(cand, p, dir, c.g, reach);
    // With a lead-in the chain's first side is W O, parallel to A C; with
    // a lead-out its last is O E, parallel to C L.
    const Point &a = stair_at(st.i).p, &l = stair_at(st.l).p;
    if (st.lead_in > 0)
      for (const Point& p : {stair_at(st.i + stairs_.vertices.size() - st.lead_in).p, st.o})
        add_ray_candidates(cand, p, {l.x - c.p.x, l.y - c.p.y}, c.g, reach);
    if (st.lead_out > 0)
      for (const Point& p : {st.o, stair_at(st.l + st.lead_out).p})
        add_ray_candidates(cand, p, {a.x - c.p.x, a.y - c.p.y}, c.g, reach);
  }
  return cand;
}

void RingBand::add_ray_candidates(std::vector<std::vector<EdgeCandidate>>& cand, const Point& p,
                                  const Point& dir, double g, double reach) {
  std::vector<std::uint32_t> nearby;
  nearest_on_ring(p, &nearby);
  const double dl = std::hypot(dir.x, dir.y);
  for (std::uint32_t e : nearby) {
    const Point& a = b_.vertices[b_.edges[e].a];
    const Point& q = b_.vertices[b_.edges[e].b];
    const double dx = q.x - a.x, dy = q.y - a.y;
    const double den = dir.x * dy - dir.y * dx;
    if (den == 0) continue;
    const double ex = a.x - p.x, ey = a.y - p.y;
    const double sr = (ex * dy - ey * dx) / den, tr = (ex * dir.y - ey * dir.x) / den;
    if (sr > 0 && tr > 0 && tr < 1 && sr * dl <= reach)
      cand[static_cast<std::size_t>(order_of_edge_[e])].push_back({tr, g, EdgeCandidate::diagonal, 0});
  }
}

// Ring points around vertex v = start of ring edge k, interior angle theta:
// directions splitting the angle evenly (a few divisions) and towards the
// nearby staircase vertices, clockwise from the incoming edge; radii the
// distances of those vertices (a fan triangle (v, r, L) is non-obtuse only
// if |vr| and |vL| are within a factor cos(angle at v) of each other) and a
// few fractions of the nearest one.
void RingBand::add_ring_points(std::size_t k, double theta) {
  const auto& qt = tree_.quadtree();
  const std::uint32_t e = ring_edges_[k];
  const std::uint32_t v = b_.edges[e].a;
  const Point& a = b_.vertices[v];
  const double len = start_pos_[k + 1] - start_pos_[k];
  const double gv = qt.size(qt.cells()[tree_.leaf_containing(a)].key);
  const Point& u = b_.vertices[b_.edges[b_.prev_edge[v]].a];
  const double lin = dist(a, u), lout = len;
  const double din = std::atan2(u.y - a.y, u.x - a.x);
  std::vector<double> phis, radii;
  const int k0 = std::max(2, static_cast<int>(std::ceil(theta / 90.0)));
  const int k1 = lean_ && lean_vertex(theta) && opt_.lean_fewest_divisions
                     ? k0 + 2
                     : std::max(k0 + 2, static_cast<int>(std::ceil(theta / 40.0)));
  for (int div = k0; div <= k1; ++div)
    for (int j = 1; j < div; ++j) phis.push_back(theta * j / div);
  // The dense tier's rays (RingBandOptions::dense_fan_step_deg), as far from
  // the edges as the staircase directions' below.
  if (dense_ && opt_.dense_fan_step_deg > 0)
    for (double phi = opt_.dense_fan_step_deg; phi < theta - 5.0; phi += opt_.dense_fan_step_deg)
      if (phi > 5.0) phis.push_back(phi);
  double to_stair = std::numeric_limits<double>::infinity();
  const std::vector<StairVertex> around = near_stairs(a, 3.0 * gv);
  for (const StairVertex& sv : around) to_stair = std::min(to_stair, dist(sv.p, a));
  for (const StairVertex& sv : around) {
    // Ring points stay in the band: no farther out than the nearest
    // staircase vertices.
    const double d = dist(sv.p, a);
    if (d > 1.3 * to_stair) continue;
    radii.push_back(std::min(d, to_stair));
    double phi = (din - std::atan2(sv.p.y - a.y, sv.p.x - a.x)) * 180.0 / kPi;
    while (phi < 0) phi += 360.0;
    while (phi >= 360.0) phi -= 360.0;
    for (double off : {-12.0, 0.0, 12.0})
      if ((off == 0.0 || !(lean_ && lean_vertex(theta))) && phi + off > 5.0 && phi + off < theta - 5.0)
        phis.push_back(phi + off);
  }
  if (!std::isfinite(to_stair)) to_stair = gv;
  radii.push_back(0.5 * to_stair);
  radii.push_back(0.75 * to_stair);
  const double cap = 0.6 * std::min(lin, lout);
  for (double& r : radii) r = std::min(r, cap);
  std::sort(radii.begin(), radii.end());
  radii.erase(std::unique(radii.begin(), radii.end(), [](double x, double y) { return y < 1.03 * x; }),
              radii.end());
  std::sort(phis.begin(), phis.end());
  phis.erase(std::unique(phis.begin(), phis.end(), [](double x, double y) { return y - x < 0.5; }),
             phis.end());
  for (double phi : phis) {
    const double ang = din - phi * kPi / 180.0;
    for (double r : radii) {
      UpperPoint rp;
      rp.p = {a.x + r * std::cos(ang), a.y + r * std::sin(ang)};
      rp.pos = start_pos_[k];
      rp.edge = e;
      rp.fan = static_cast<std::int32_t>(v);
      rp.phi = static_cast<float>(phi);
      rp.theta = static_cast<float>(theta);
      rp.optional = true;
      rp.movable = true;  // inside the domain, on no segment
      upper_.push_back(rp);
    }
  }
}

// The cut at a vertex v of less than 90 degrees (upper_step) is the
// triangle v A B on the upper points A and B around v. Isosceles, its
// angles at A and B are 90 - theta / 2 (45 to 60 degrees for theta from 90
// down to 60; below, the acute cut takes over). With A at a wanted point
// of one edge and B wherever the other edge's points happen to be, the
// triangle A B L below it had an angle of 16 degrees at A (stars with
// holes 2124: a vertex of 70.8 degrees, cut at 0.30 on one edge and 0.58
// on the other). So every wanted point within 3 cells of such a vertex
// gets a partner on the other edge at the same distance from v; and so at
// every vertex below opt_.isosceles_partners_below_deg (comb 1896: without
// them an angle of 17.5 degrees beside the end A of a 1.7-degree tooth's
// cut, where the angle is 90.8 degrees). Never on a cut A B: the acute
// wedge meshes v A B on the points the band leaves there, and the band
// does not see the wedge's angles. With partners on every cut, star 1823's
// cut of 60 degrees meshes (no strip fitted its end intervals), but
// debug.dat's of 15 degrees got an angle of 19.4 in the wedge; with them
// on cuts of 45 degrees or more, the general census's edge rows of 30-35
// degrees went from 28.00 to 22.42 (the wedges of their cut corners).
// Partners go on an edge only where they displace no other point
// (add_edge_points).
std::vector<std::vector<EdgeCandidate>> RingBand::isosceles_partners(
    const std::vector<std::vector<EdgeCandidate>>& cand) const {
  const std::size_t n = ring_edges_.size();
  std::vector<std::vector<EdgeCandidate>> partners(n);
  auto len = [&](std::size_t k) { return start_pos_[k + 1] - start_pos_[k]; };
  // The wanted points of edge `from` mirrored onto edge `to` through their
  // shared vertex; `from_leaves` says whether that vertex starts `from`.
  auto mirror = [&](std::size_t from, std::size_t to, bool from_leaves) {
    if (on_cut(to)) return;
    for (const EdgeCandidate& ec : cand[from]) {
      const double d = (from_leaves ? ec.t : 1 - ec.t) * len(from);  // from the vertex
      if (d < 3 * ec.g && d < 0.45 * len(to))
        partners[to].push_back({from_leaves ? 1 - d / len(to) : d / len(to), ec.g, EdgeCandidate::gap, 0});
    }
  };
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t v = b_.edges[ring_edges_[k]].a;
    if (!(b_.interior_angle_deg(v) < opt_.isosceles_partners_below_deg)) continue;
    const std::size_t in = (k + n - 1) % n;  // the edge into v; edge k leaves it
    mirror(in, k, false);
    mirror(k, in, true);
  }
  return partners;
}

// Optional points on ring edge k: the wanted points c, plus points
// splitting gaps longer than 0.3 cell sides. Near-duplicates (closer than
// 2 % of a cell side) are dropped unless both make right angles: a foot and
// a projection a hair apart are different right angles, and the program
// never uses both.
void RingBand::add_edge_points(std::size_t k, std::vector<EdgeCandidate>& c,
                               std::vector<EdgeCandidate>& partners) {
  const std::uint32_t e = ring_edges_[k];
  const Point& a = b_.vertices[b_.edges[e].a];
  const Point& q = b_.vertices[b_.edges[e].b];
  const double len = start_pos_[k + 1] - start_pos_[k];
  auto by_t = [](const EdgeCandidate& x, const EdgeCandidate& y) { return x.t < y.t; };
  std::sort(c.begin(), c.end(), by_t);
  std::vector<EdgeCandidate> with_gaps;
  double prev_t = 0, prev_g = c.empty() ? len : c.front().g;
  for (std::size_t i = 0; i <= c.size(); ++i) {
    const double t = i < c.size() ? c[i].t : 1.0;
    const double g = i < c.size() ? c[i].g : prev_g;
    const double gap = (t - prev_t) * len;
    const double gl = std::min(g, prev_g);
    if (gap > 0.3 * gl) {
      const int pieces = std::max(2, static_cast<int>(std::ceil(gap / gl)));
      for (int j = 1; j < pieces && j < 16; ++j)
        with_gaps.push_back({prev_t + (t - prev_t) * j / pieces, gl, EdgeCandidate::gap, 0});
    }
    if (i < c.size()) with_gaps.push_back(c[i]);
    prev_t = t;
    prev_g = g;
  }
  std::stable_sort(with_gaps.begin(), with_gaps.end(), by_t);
  // On an axis-parallel edge a + t (q - a) is always exactly on it.
  const bool axis_edge = a.x == q.x || a.y == q.y;
  // The acute wedge's strips (acute_wedge.hpp) cut the first strip below
  // A B at one height for all its intervals: an end interval much shorter
  // than the next leaves no height at which both end triangles are
  // non-obtuse (the funny.dat cut of 59.9 degrees had 0.13 beside 0.75).
  const bool cut = on_cut(k);
  auto point_of = [&](const EdgeCandidate& ec) -> Point {
    const double x = a.x + ec.t * (q.x - a.x), y = a.y + ec.t * (q.y - a.y);
    if (ec.kind == EdgeCandidate::horizontal) return {x, ec.fixed};
    if (ec.kind == EdgeCandidate::vertical) return {ec.fixed, y};
    if (ec.kind == EdgeCandidate::foot || ec.kind == EdgeCandidate::diagonal || axis_edge) return {x, y};
    return geometry::point_on_segment(a, q, ec.t, std::min(1e-3, 0.01 * ec.g / len)).p;
  };
  auto min_gap = [&](const EdgeCandidate& ec) { return 0.02 * ec.g / len; };
  auto clear_of_cut_ends = [&](const EdgeCandidate& ec) {
    return !cut || std::min(ec.t, 1 - ec.t) * len >= opt_.cut_end_clearance * ec.g;
  };
  std::vector<EdgeCandidate> kept;
  std::vector<Point> at;  // kept[i]'s point
  double last = 0;
  bool last_right = false;
  for (const EdgeCandidate& ec : with_gaps) {
    const bool right = ec.kind != EdgeCandidate::gap;
    if (1 - ec.t < min_gap(ec) || (ec.t - last < min_gap(ec) && !(right && last_right))) continue;
    if (!clear_of_cut_ends(ec) || ec.t <= last) continue;
    const Point p = point_of(ec);
    if (p == a || p == q || (at.empty() ? !upper_.empty() && upper_.back().p == p : at.back() == p)) continue;
    kept.push_back(ec);
    at.push_back(p);
    last = ec.t;
    last_right = right;
  }
  // Partners (isosceles_partners) only between points farther apart than
  // the near-duplicate distance, so that they displace none.
  std::sort(partners.begin(), partners.end(), by_t);
  for (const EdgeCandidate& pc : partners) {
    const auto i =
        static_cast<std::size_t>(std::lower_bound(kept.begin(), kept.end(), pc, by_t) - kept.begin());
    const double before = i > 0 ? kept[i - 1].t : 0, after = i < kept.size() ? kept[i].t : 1;
    if (pc.t - before < min_gap(pc) || after - pc.t < min_gap(pc) || !clear_of_cut_ends(pc)) continue;
    const Point p = point_of(pc);
    if (p == a || p == q || (i > 0 && at[i - 1] == p) || (i < kept.size() && at[i] == p)) continue;
    kept.insert(kept.begin() + static_cast<std::ptrdiff_t>(i), pc);
    at.insert(at.begin() + static_cast<std::ptrdiff_t>(i), p);
  }
  for (std::size_t i = 0; i < kept.size(); ++i) {
    const EdgeCandidate& ec = kept[i];
    UpperPoint ep;
    ep.p = at[i];
    ep.pos = start_pos_[k] + ec.t * len;
    ep.edge = e;
    ep.optional = true;
    // (Points on a cut segment may move too: the acute wedge takes them
    // from the band's ring pieces afterwards.) A projection may not: its
    // copied coordinate is what makes the right angle at its staircase
    // vertex exact, so moving it could only trade one angle over 90 for
    // another. Where coordinates are large against the cells, an angle at
    // a projection within the rounding allowance could then never be
    // certified (combs 1126 and 1159 and slit 2086 of the long run, offset
    // by 1e6, were refused so, each at a right angle at a projection);
    // without the allowance the program judges it exactly and finds
    // another band.
    const bool projection = ec.kind == EdgeCandidate::horizontal || ec.kind == EdgeCandidate::vertical;
    ep.movable = !axis_edge && !projection;
    upper_.push_back(ep);
  }
}

void RingBand::prepare_upper() {
  // A hash grid over the staircase, for the searches around vertices.
  grid_ = 0;
  for (const StairVertex& sv : stairs_.vertices) grid_ = std::max(grid_, sv.g);
  if (grid_ <= 0) grid_ = 1;
  for (std::uint32_t i = 0; i < stairs_.vertices.size(); ++i)
    stair_grid_[grid_key(stairs_.vertices[i].p.x, stairs_.vertices[i].p.y)].push_back(i);
  find_turns();
  find_square_steps();
  candidates_ = edge_candidates();
  partners_ = isosceles_partners(candidates_);
}

bool RingBand::has_lean_fans() const {
  for (const std::uint32_t e : ring_edges_) {
    const double theta = b_.interior_angle_deg(b_.edges[e].a);
    if (gets_fan(theta) && lean_vertex(theta)) return true;
  }
  return false;
}

bool RingBand::has_fans() const {
  for (const std::uint32_t e : ring_edges_)
    if (gets_fan(b_.interior_angle_deg(b_.edges[e].a))) return true;
  return false;
}

void RingBand::build_upper() {
  upper_.clear();
  for (std::size_t k = 0; k < ring_edges_.size(); ++k) {
    const std::uint32_t e = ring_edges_[k];
    const std::uint32_t v = b_.edges[e].a;
    const double theta = b_.interior_angle_deg(v);
    UpperPoint vp;
    vp.p = b_.vertices[v];
    vp.pos = start_pos_[k];
    vp.edge = e;
    vp.vertex = static_cast<std::int32_t>(v);
    // Acute vertices, and right angles (a rotated right angle is 90 within
    // a few ulps either way): the cut keeps the angle in one triangle, its
    // non-obtuseness decided with G2's tolerance like every other triangle.
    vp.cuttable = theta < 90.0 + geometry::kRightAngleToleranceDeg;
    upper_.push_back(vp);
    if (gets_fan(theta)) {
      add_ring_points(k, theta);
      upper_.push_back(vp);  // the second visit of v
    }
    add_edge_points(k, candidates_[k], partners_[k]);
  }
  m_ = static_cast<std::int64_t>(upper_.size());
  // next_mandatory_[i] = smallest j > i (extended, < i + m + 1) with a mandatory point.
  next_mandatory_.assign(upper_.size(), 0);
  std::int64_t next = -1;
  for (std::int64_t i = 2 * m_ - 1; i >= 0; --i) {
    if (i < m_) next_mandatory_[static_cast<std::size_t>(i)] = next;
    if (!upper_[static_cast<std::size_t>(i % m_)].optional) next = i;
  }
}

void RingBand::build_lower() {
  const std::size_t n = stairs_.vertices.size();
  // Start at a mandatory staircase vertex that is not a notch (a notch is
  // best cut off by an ear, with no edge to the ring), close to the ring and
  // far from the ring's vertices (in the middle of an edge band).
  std::size_t start = 0;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const StairVertex& sv = stairs_.vertices[i];
    if (sv.optional) continue;
    if (orient2d(stairs_.vertices[(i + n - 1) % n].p, sv.p, stairs_.vertices[(i + 1) % n].p) < 0) continue;
    const double p = stair_pos_[i];
    const auto it = std::upper_bound(start_pos_.begin(), start_pos_.end(), p);
    const std::size_t k = static_cast<std::size_t>(std::max<std::ptrdiff_t>(1, it - start_pos_.begin()) - 1);
    const double to_vertex =
        std::min(p - start_pos_[k], start_pos_[std::min(k + 1, start_pos_.size() - 1)] - p) / sv.g;
    const double score =
        nearest_on_ring(sv.p, nullptr).d / sv.g + (to_vertex < 3 ? 10 : 0) - 1e-3 * to_vertex;
    if (score < best) {
      best = score;
      start = i;
    }
  }
  start_ = start;
  stair_.clear();
  std::vector<double> pos;
  for (std::size_t i = 0; i <= n; ++i) {
    stair_.push_back(stairs_.vertices[(start + i) % n]);
    pos.push_back(stair_pos_[(start + i) % n]);
  }
  // Unwrap positions.
  std::vector<double> P(n + 1);
  P[0] = pos[0];
  for (std::size_t i = 1; i <= n; ++i) {
    double d = pos[i] - pos[i - 1];
    if (d > S_ / 2) d -= S_;
    if (d <= -S_ / 2) d += S_;
    P[i] = P[i - 1] + d;
  }
  // A staircase that does not follow the ring once around (on a thin arm
  // its positions jump to the ring's other side) has no band between them:
  // a refusal for want of a construction, not a broken invariant (spiral
  // 1014 of the long run with session 34's coarse cells; the default cells
  // mesh it).
  if (std::fabs(P[n] - P[0] - S_) > 1e-6 * S_)
    throw detail::NoTriangulation("the staircase of ring " + std::to_string(ring_) +
                                      " does not go once around the ring (near " + format_point(stair_[0].p) +
                                      ")",
                                  stair_[0].p);
  // Nodes: kSlots i the staircase vertex i, kSlots i + 1 the midpoint of a
  // split ear at i, then two points per tent scale at the corner after i.
  lower_.assign(kSlots * n + 1, LowerNode{});
  for (std::size_t i = 0; i <= n; ++i)
    lower_[kSlots * i] = LowerNode{stair_[i].p, P[i], stair_[i].g, static_cast<std::int32_t>(i)};
  pending_moves_.clear();
  pending_moves_.reserve(4 * n);
  fixed_.clear();
  std::vector<std::uint8_t> has_node(kSlots * n + 1, 0);
  for (std::size_t i = 0; i <= n; ++i) has_node[kSlots * i] = 1;
  auto node = [](std::size_t i) { return static_cast<std::uint32_t>(kSlots * i); };
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t k = node(i);
    // Effective sides from i: to i+1, or to i+2 over an optional midpoint.
    std::vector<std::size_t> nexts{i + 1};
    if (i + 2 <= n && stair_[i + 1].optional) nexts.push_back(i + 2);
    bool tent_done[kTentScales] = {};
    for (std::size_t j : nexts) {
      add_move(k, side_move(node(j)));
      if (stair_[j].optional || j >= n) continue;
      std::vector<std::size_t> thirds{j + 1};
      if (j + 2 <= n && stair_[j + 1].optional) thirds.push_back(j + 2);
      for (std::size_t l : thirds) {
        const Point &a = stair_[i].p, &c = stair_[j].p, &d = stair_[l].p;
        const int turn = orient2d(a, c, d);
        for (int ts = 0; ts < kTentScales && turn > 0; ++ts) {
          if (tent_done[ts]) continue;
          // A tent at a corner of the interior region that points into the
          // band (the band turns 270 degrees there): points p1, p2 opposite
          // the two sides at a fraction f of their lengths, and three right
          // triangles at the corner (legs 1 : f, then f : f, then f : 1;
          // f = 1/2 keeps 26.6 degrees). The lower chain then runs
          // diagonally, like the band of a 45-degree edge; without it the
          // corner's sides see the ring only at grazing angles. Smaller
          // tents fit where the ring passes close to the corner.
          const double f = kTentScale[ts];
          const double la = dist(a, c), lb = dist(d, c);
          const Point p1{c.x - (d.x - c.x) / lb * la * f, c.y - (d.y - c.y) / lb * la * f};
          const Point p2{c.x - (a.x - c.x) / la * lb * f, c.y - (a.y - c.y) / la * lb * f};
          bool inside = true;
          for (const Point& q : {p1, p2}) {
            const Foot ft = nearest_on_ring(q, nullptr);
            const auto& ed = b_.edges[ring_edges_[ft.k]];
            if (!(ft.d >= 0.3 * f * std::min(la, lb) && ft.t > 0 && ft.t < 1 &&
                  orient2d(b_.vertices[ed.a], b_.vertices[ed.b], q) > 0))
              inside = false;
          }
          if (!inside) continue;
          const float sc =
              std::min({triangle_score(a, p1, c), triangle_score(c, p1, p2), triangle_score(c, p2, d)});
          if (sc < 0) continue;
          tent_done[ts] = true;
          const std::uint32_t t1 = k + kTentSlot + 2 * static_cast<std::uint32_t>(ts), t2 = t1 + 1;
          lower_[t1] = LowerNode{p1, P[i] + (P[j] - P[i]) * (1 - 0.25 * f), stair_[i].g, -1};
          lower_[t2] = LowerNode{p2, P[j] + (P[l] - P[j]) * 0.25 * f, stair_[i].g, -1};
          has_node[t1] = has_node[t2] = 1;
          add_move(k,
                   fixing_move(t1, sc, {{a, p1, c}, {c, p1, p2}, {c, p2, d}}, static_cast<std::int32_t>(j)));
          add_move(t1, side_move(t2));
          add_move(t2, side_move(node(l)));
        }
        if (turn >= 0) continue;  // not a notch facing the band
        const float s = triangle_score(a, d, c);
        if (s < 0) continue;
        add_move(k, fixing_move(node(l), s, {{a, d, c}}, static_cast<std::int32_t>(j)));
        if (j == i + 1 && l == i + 2) {
          const Point mpt = midpoint(a, d);
          const float s1 = std::min(triangle_score(a, mpt, c), triangle_score(mpt, d, c));
          if (s1 < 0 || !(mpt.x == (a.x + d.x) / 2)) continue;
          lower_[k + 1] = LowerNode{mpt, (P[i] + P[l]) / 2, stair_[i].g, -1};
          has_node[k + 1] = 1;
          add_move(k, fixing_move(k + 1, s1, {{a, mpt, c}, {mpt, d, c}}, static_cast<std::int32_t>(j)));
          add_move(k + 1, side_move(node(l)));
        }
      }
    }
  }
  fills_.clear();
  for (std::size_t i = 0; i < n; ++i) add_pocket(i, P, has_node);
  for (const SquareStep& st : square_steps_) {
    const std::size_t ri = (st.i + n - start) % n, rl = ri + (st.l - st.i);
    if (rl <= n) add_square_step(ri, rl, st, P, has_node);
  }
  compact_nodes(has_node);
  // The moves into each node, in the order of (node, index) as before
  // (a counting sort by target).
  incoming_begin_.assign(lower_.size() + 1, 0);
  for (const LowerMove& mv : lower_moves_) ++incoming_begin_[mv.to + 1];
  for (std::size_t k = 0; k < lower_.size(); ++k) incoming_begin_[k + 1] += incoming_begin_[k];
  incoming_.assign(incoming_begin_.back(), {});
  std::vector<std::uint32_t> filled(lower_.size(), 0);
  for (std::size_t k = 0; k < lower_.size(); ++k)
    for (std::size_t mi = 0; mi < move_begin_[k + 1] - move_begin_[k]; ++mi) {
      LowerMove& mv = lower_moves_[move_begin_[k] + mi];
      const std::uint32_t i = filled[mv.to]++;
      if (i >= static_cast<std::uint32_t>(std::numeric_limits<std::int16_t>::max()) ||
          mi > std::numeric_limits<std::uint16_t>::max())
        throw MeshingError("internal: too many lower moves at a staircase point of the band", lower_[k].p);
      mv.incoming = static_cast<std::int16_t>(i);
      incoming_[incoming_begin_[mv.to] + i] = {static_cast<std::uint32_t>(k), static_cast<std::uint16_t>(mi)};
    }
}

// Nodes have kSlots slots per staircase vertex, so that the constructions
// can name them while they are built, but only about one slot in five holds
// one (a vertex, and the tents, pockets and square steps where they fit):
// the windows, the program's rows and its back pointers are per node, so
// the nodes are numbered densely. Slot order is kept, so every move still
// goes forward and the program visits the nodes in the same order (the
// bands are the same); the moves reach fewer nodes ahead, so the ring of
// rows is shorter.
void RingBand::compact_nodes(const std::vector<std::uint8_t>& has_node) {
  std::vector<std::uint32_t> id(lower_.size(), std::numeric_limits<std::uint32_t>::max());
  std::uint32_t count = 0;
  for (std::size_t k = 0; k < lower_.size(); ++k)
    if (has_node[k]) id[k] = count++;
  util::HugePageVector<LowerNode> nodes(count);
  for (std::size_t k = 0; k < lower_.size(); ++k)
    if (has_node[k]) nodes[id[k]] = lower_[k];
  // The pending moves by node (a stable counting sort).
  move_begin_.assign(count + 1, 0);
  for (auto& [from, mv] : pending_moves_) {
    if (!has_node[from])
      throw MeshingError("internal: a lower move of the band leaves an empty slot", lower_[from].p);
    if (!has_node[mv.to])
      throw MeshingError("internal: a lower move of the band ends in an empty slot", lower_[from].p);
    from = id[from];
    mv.to = id[mv.to];
    ++move_begin_[from + 1];
  }
  for (std::uint32_t k = 0; k < count; ++k) move_begin_[k + 1] += move_begin_[k];
  lower_moves_.resize(pending_moves_.size());
  {
    std::vector<std::uint32_t> next(move_begin_.begin(), move_begin_.end() - 1);
    for (const auto& [from, mv] : pending_moves_) lower_moves_[next[from]++] = mv;
  }
  pending_moves_.clear();
  vertex_node_.assign(stair_.size(), 0);
  for (std::size_t i = 0; i < stair_.size(); ++i) vertex_node_[i] = id[kSlots * i];
  lower_ = std::move(nodes);
}

void RingBand::build_windows() {
  // Windows of upper points per node, and the reflex ring vertices nearby.
  lo_.assign(lower_.size(), 0);
  hi_.assign(lower_.size(), -1);
  reflex_near_.assign(lower_.size(), {});
  util::HugePageVector<double> ext(static_cast<std::size_t>(4 * m_));
  for (std::int64_t x = 0; x < 4 * m_; ++x) ext[static_cast<std::size_t>(x)] = up_pos(x);
  std::vector<std::int64_t> reflex_x;
  for (std::int64_t x = 0; x < 4 * m_; ++x) {
    const UpperPoint& u = up(x);
    if (u.vertex >= 0 && u.fan < 0 && b_.reflex(static_cast<std::uint32_t>(u.vertex))) reflex_x.push_back(x);
  }
  for (std::size_t k = 0; k < lower_.size(); ++k) {
    const double R = opt_.window * lower_[k].g;
    lo_[k] = std::lower_bound(ext.begin(), ext.end(), lower_[k].pos - R) - ext.begin();
    hi_[k] = (std::upper_bound(ext.begin(), ext.end(), lower_[k].pos + R) - ext.begin()) - 1;
    // reflex_x is increasing: the ones in the window by binary search (a
    // scan of all of them per node is quadratic on a ring with many).
    for (auto it = std::lower_bound(reflex_x.begin(), reflex_x.end(), lo_[k] - 2);
         it != reflex_x.end() && *it <= hi_[k] + 2; ++it) {
      const auto v = static_cast<std::uint32_t>(up(*it).vertex);
      if (std::find(reflex_near_[k].begin(), reflex_near_[k].end(), v) == reflex_near_[k].end())
        reflex_near_[k].push_back(v);
    }
  }
  lay_out_rows();
}

void RingBand::lay_out_rows() {
  const std::size_t nodes = lower_.size();
  max_row_ = 0;
  max_jump_ = 0;
  std::size_t dense = 0;
  for (std::size_t k = 0; k < nodes; ++k) {
    max_row_ = std::max(max_row_, row_size(k));
    dense += row_size(k);
    for (const LowerMove& mv : moves_from(k)) {
      if (mv.to <= k) throw MeshingError("internal: a lower move of the band goes backwards", lower_[k].p);
      max_jump_ = std::max<std::size_t>(max_jump_, mv.to - k);
    }
  }
  rows_ = 1;
  while (rows_ <= max_jump_ + 1) rows_ *= 2;
  row_start_.assign(nodes, 0);
  if (opt_.ring_of_rows && rows_ * max_row_ < dense) {
    for (std::size_t k = 0; k < nodes; ++k)
      row_start_[k] = static_cast<std::int64_t>((k & (rows_ - 1)) * max_row_);
    table_size_ = rows_ * max_row_;
  } else {
    rows_ = 0;
    std::size_t next = 0;
    for (std::size_t k = 0; k < nodes; ++k) {
      row_start_[k] = static_cast<std::int64_t>(next);
      next += row_size(k);
    }
    table_size_ = next;
  }
}

// A square step: from staircase vertex i the staircase runs a distance a to
// a corner c where it turns into the band (a notch, the band's angle there
// is 90 degrees), then runs the same distance a to vertex l: two sides of a
// square of side a that lies in the band. This is the tooth of
// CONSTRUCTIONS.md section 1 seen from the band: where a coarse band cell
// of side a sits beside finer interior cells, the staircase climbs a wall
// of two small sides at its side. The lower side of such a wall faces band
// whose only points are the ring's, all below the wall's foot, so every
// triangle on it is obtuse at the foot, and the classifier's tooth splits
// (a few generations) do not reach every such cell in a thin channel. The
// move fans the half square from its centre O (right triangles of 45
// degrees when the sides' vertices are at 0, a/2 and a; the scores reject
// anything else) and goes i -> O -> l: the lower chain then runs along the
// square's diagonal, like the band of a 45-degree edge. O must keep 0.75 a
// from the ring (so the half square holds no ring point) and no other
// staircase vertex may lie in the square. Every notch with two equal sides
// of up to 4 cells gets the move; the program decides where it is used
// (keeping it to squares with a mandatory vertex inside a side, where an
// ear cannot do, meshed 174 instead of 179 of 200 moderate domains). With
// the default clearances and the cut below 40, 31 files of ../shared/data
// mesh with the steps and 24 without (square_with_crack.txt among the 7:
// RingBandSquareStep).
// The diagonal's sides need ring points on the normals through A, O and L
// (edge_candidates). Where the staircase runs along the square's other two
// sides on its way in or out (a lead-in or lead-out, find_square_steps),
// the fan takes those sides too.
void RingBand::find_turns() {
  const std::size_t n = stairs_.vertices.size();
  auto sp = [&](std::size_t j) -> const Point& { return stair_at(j).p; };
  std::vector<std::uint8_t> turn(n);
  for (std::size_t j = 0; j < n; ++j)
    turn[j] = !(orient2d(sp(j + n - 1), sp(j), sp(j + 1)) == 0 &&
                geometry::dot_sign(sp(j), sp(j + n - 1), sp(j + 1)) < 0);
  next_turn_.assign(n, 2 * n);
  std::size_t last = 2 * n;
  for (std::size_t k = 2 * n; k-- > 0;) {
    if (k < n) next_turn_[k] = last;
    if (turn[k % n]) last = k;
  }
}

void RingBand::find_square_steps() {
  square_steps_.clear();
  if (!opt_.square_steps) return;
  const std::size_t n = stairs_.vertices.size();
  auto sp = [&](std::size_t j) -> const Point& { return stair_at(j).p; };
  std::unordered_set<PointKey, geometry::PointKeyHash> on_chain;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = next_turn_[i];
    if (c + 1 >= i + n) continue;
    const Point A = sp(i), C = sp(c), next = sp(c + 1);
    if (!(A.x == C.x || A.y == C.y) || orient2d(A, C, next) >= 0) continue;
    const double a = dist(A, C);
    if (a > 4 * stair_at(c).g) continue;
    const double len = dist(C, next);
    const Point L{C.x + (next.x - C.x) / len * a, C.y + (next.y - C.y) / len * a};
    std::size_t l = c + 1;
    while (l < i + n && !(sp(l) == L) && orient2d(C, next, sp(l)) == 0 && geometry::dot_sign(sp(l), C, L) < 0)
      ++l;
    if (l >= i + n || !(sp(l) == L)) continue;
    const Point O = midpoint(A, L);
    const Foot ft = nearest_on_ring(O, nullptr);
    const auto& ed = b_.edges[ring_edges_[ft.k]];
    if (!(ft.d > 0.75 * a && orient2d(b_.vertices[ed.a], b_.vertices[ed.b], O) > 0)) continue;
    on_chain.clear();
    for (std::size_t j = i; j <= l; ++j) on_chain.insert(key_of(sp(j)));
    // A lead-in: the staircase comes to A along the square's fourth side
    // D A (D the fourth corner) from outside the square; or a lead-out: it
    // leaves L along the third side L D. Their vertices on those sides lie
    // on the square but not in the half square the fan covers, and those
    // sides face no ring point the band could use (they all lie beyond the
    // square), so the fan takes them too: from W, the first vertex on the
    // fourth side, (W, A, O) is the right isosceles triangle when W is the
    // side's midpoint, and likewise (L, E, O) to the last, E, on the third.
    // Comb domain 5088 had no band without the lead-in: a wall of two fine
    // cells beside a one-cell tooth whose side was the square's.
    const Point D{A.x + L.x - C.x, A.y + L.y - C.y};
    auto on_side = [&](const Point& q, const Point& corner) {
      return !(q == corner) && orient2d(corner, D, q) == 0 && geometry::dot_sign(q, corner, D) <= 0;
    };
    std::size_t lead_in = 0, lead_out = 0;
    while (l + lead_in + 2 < i + n && on_side(sp(i + n - 1 - lead_in), A)) {
      on_chain.insert(key_of(sp(i + n - 1 - lead_in)));
      ++lead_in;
    }
    while (l + lead_out + 3 + lead_in < i + n && on_side(sp(l + 1 + lead_out), L)) {
      on_chain.insert(key_of(sp(l + 1 + lead_out)));
      ++lead_out;
    }
    auto in_square = [&](const Point& q) {
      return std::fabs(q.x - O.x) <= a / 2 && std::fabs(q.y - O.y) <= a / 2;
    };
    if ((lead_in > 0 && in_square(sp(i + n - 1 - lead_in))) ||
        (lead_out > 0 && in_square(sp(l + 1 + lead_out))))
      continue;
    bool empty = true;
    for (const StairVertex& sv : near_stairs(O, 0.75 * a))
      if (in_square(sv.p) && !on_chain.count(key_of(sv.p))) empty = false;
    if (empty) square_steps_.push_back({i, c, l, O, a, lead_in, lead_out});
  }
}

void RingBand::add_square_step(std::size_t i, std::size_t l, const SquareStep& st,
                               const std::vector<double>& P, std::vector<std::uint8_t>& has_node) {
  const Point C = stair_at(st.c).p, O = st.o;
  const double a = st.a;
  // With a lead-in the move starts on the fourth side, with a lead-out it
  // ends on the third.
  if (st.lead_in > i || l + st.lead_out > stairs_.vertices.size()) return;
  const std::size_t from = i - st.lead_in, end = l + st.lead_out, c = i + (st.c - st.i);
  // The fan over the chain's mandatory vertices and the optional ones at
  // the sides' midpoints (the others stay unused); O lies right of the
  // chain, in the band. An off-centre fan point keeps only the midpoint of
  // its own wall (the other side's optional midpoint would have an obtuse
  // angle in the fan; square_step_off_centres).
  auto chain = [&](bool mid_in, bool mid_out) {
    std::vector<Point> fan{stair_[from].p};
    // The chain's vertices after j0 up to j1, the midpoints of its sides
    // being those a / 2 from `corner`.
    auto take = [&](std::size_t j0, std::size_t j1, const Point& corner, bool midpoints) {
      for (std::size_t j = j0 + 1; j <= j1; ++j)
        if (j == j1 || !stair_[j].optional || (midpoints && dist(stair_[j].p, corner) == a / 2))
          fan.push_back(stair_[j].p);
    };
    take(from, i, stair_[i].p, true);  // the lead-in, on the fourth side
    take(i, c, C, mid_in);             // the two sides at C
    take(c, l, C, mid_out);
    take(l, end, stair_[l].p, true);  // the lead-out, on the third side
    return fan;
  };
  const std::uint32_t k = static_cast<std::uint32_t>(kSlots * from);
  // The fan from centre X as the move from -> node `to` -> end, if every
  // triangle is non-obtuse.
  auto add_fan = [&](const std::vector<Point>& fan, const Point& X, std::uint32_t to) {
    std::vector<std::array<Point, 3>> tri;
    float score = kStartScore;
    for (std::size_t j = 0; j + 1 < fan.size(); ++j) {
      const std::array<Point, 3> t{fan[j + 1], fan[j], X};
      score = std::min(score, triangle_score(t[0], t[1], t[2]));
      tri.push_back(t);
    }
    if (score < 0) return;
    lower_[to] = LowerNode{X, (P[i] + P[l]) / 2, stair_[i].g, -1};
    has_node[to] = 1;
    LowerMove first{to, score};
    first.notch = static_cast<std::int32_t>(from + 1);
    first.notch_end = static_cast<std::int32_t>(end - 1);
    first.fill = static_cast<std::int32_t>(fills_.size());
    fills_.push_back(std::move(tri));
    add_move(k, first);
    add_move(to, side_move(static_cast<std::uint32_t>(kSlots * end)));
  };
  add_fan(chain(true, true), O, k + static_cast<std::uint32_t>(st.lead_in > 0 ? kLeadStepSlot : kStepSlot));
  const std::vector<Point> off = square_step_off_centres(st);
  for (std::size_t j = 0; j < off.size(); ++j) {
    const bool first_wall = j < kOffCentres;
    add_fan(chain(first_wall, !first_wall), off[j], k + static_cast<std::uint32_t>(kOffStepSlot + j));
  }
}

// Off-centre square steps. Where a tooth crawl ends (CONSTRUCTIONS.md
// section 1), the fine staircase's last vertex A is the foot of a wall A K
// of one coarse side a (two fine sides, its midpoint M a vertex), the
// staircase runs on along the coarse side K L, and the ring lies a distance
// d below A, nearly parallel to the fine staircase. The centred fan's band
// side at O is a straight angle: from d of about a / 2 on, one ring point Y
// serves both band triangles at O (right angles there), on the diagonal's
// normal through O, and the triangle below A has atan(d / (a + d)) at Y,
// below 20 degrees up to d = 0.57 a (comb 3188 at 0.51 a, slit 4034 at
// 0.56 a). With the fan's centre moved along the wall's midline to
// S = M + t (L - K), 0 < t < 1/2, the fan S A M, S M K, S K L stays
// non-obtuse (right angles at M; at A atan(2 t), 26.6 degrees for t = 1/4)
// provided it leaves out the optional midpoint of K L, which would have an
// obtuse angle in it (the coarse cell beyond keeps that side whole), and
// the band side of S is below 180 degrees (150 for t = 1/4), so one ring
// point serves A S and S L without right angles at S. A model of the
// corner (tools/sweeps/off_centre_square_step.py: the best band on a flat
// ring with ring points every 0.02 a) gives the fans of t = 1/4, 5/16 and
// 3/8 at least 20.79 degrees for d / a from 0.3 to 0.8 (26.85 at 0.55),
// where the centred fan's falls to 19.54 at 0.55. The mirror image (the
// crawl ending at the wall K L) takes S = midpoint(K, L) + t (A - K). The
// program chooses among the centres; the off-centre ones are in the last
// tier only (RingBandOptions::off_centre_square_steps).
std::vector<Point> RingBand::square_step_off_centres(const SquareStep& st) const {
  if (!off_centres_ || st.lead_in > 0 || st.lead_out > 0) return {};
  const Point A = stair_at(st.i).p, K = stair_at(st.c).p, L = stair_at(st.l).p;
  std::vector<Point> off;
  for (const auto& [wall, across] : {std::pair{midpoint(A, K), Point{L.x - K.x, L.y - K.y}},
                                     std::pair{midpoint(K, L), Point{A.x - K.x, A.y - K.y}}})
    for (const double t : kOffCentreOffset) off.push_back({wall.x + t * across.x, wall.y + t * across.y});
  return off;
}

// A pocket: from staircase vertex i the staircase runs down a wall, turns
// into the band twice (two notches) and climbs an equally tall wall to
// vertex l, a U-shaped bay of w x h with h and w multiples of a square side
// s (h <= 2 s, w <= kPocketWidth s) and every staircase vertex between on
// the s/2 lattice. Such bays are where a coarse band cell sits between finer
// interior cells (the teeth of CONSTRUCTIONS.md section 1); their walls face
// each other, with the ring beyond the bay's mouth, so no triangle on a wall
// reaches the ring without an obtuse angle. The move bridges the mouth
// (i -> bridge points -> l, the squares' top sides) and fills the bay with
// the squares fanned from their centres: right triangles of 45 degrees, or
// 26.6 and 63.4 at a square side whose midpoint is a staircase vertex. The
// bridge points must keep 0.3 s from the ring, inside the domain.
void RingBand::add_pocket(std::size_t i, const std::vector<double>& P, std::vector<std::uint8_t>& has_node) {
  const std::size_t n = stair_.size() - 1;
  // Runs of collinear staircase sides from i: wall, bottom, wall.
  const std::size_t c1 = run_end(i);
  if (c1 == i || c1 >= n) return;
  const std::size_t c2 = run_end(c1);
  if (c2 == c1 || c2 >= n) return;
  if (orient2d(stair_[i].p, stair_[c1].p, stair_[c2].p) >= 0) return;  // notches turn right
  if (orient2d(stair_[c1].p, stair_[c2].p, stair_[c2 + 1].p) >= 0) return;
  const Point A = stair_[i].p, C1 = stair_[c1].p, C2 = stair_[c2].p;
  if (!(A.x == C1.x || A.y == C1.y) || !(C1.x == C2.x || C1.y == C2.y)) return;
  const double h = dist(A, C1), w = dist(C1, C2);
  // The second wall, up to the height of i.
  const Point up{(A.x - C1.x) / h, (A.y - C1.y) / h}, along{(C2.x - C1.x) / w, (C2.y - C1.y) / w};
  const Point L{C2.x + (A.x - C1.x), C2.y + (A.y - C1.y)};
  std::size_t l = c2 + 1;
  while (l <= n && !(stair_[l].p == L)) {
    if (orient2d(C2, L, stair_[l].p) != 0) return;
    ++l;
  }
  if (l > n) return;
  for (const double sq : {h, h / 2}) {
    const double cols = w / sq;
    const int nc = static_cast<int>(std::lround(cols)), nr = static_cast<int>(std::lround(h / sq));
    if (std::fabs(cols - nc) > 1e-9 || nc < 1 || nc > kPocketWidth) continue;
    // Every staircase vertex between i and l on the s/2 lattice.
    std::unordered_set<PointKey, geometry::PointKeyHash> on_chain;
    bool lattice = true;
    for (std::size_t j = i; j <= l && lattice; ++j) {
      const Point& q = stair_[j].p;
      const double a = ((q.x - C1.x) * along.x + (q.y - C1.y) * along.y) / (sq / 2);
      const double b = ((q.x - C1.x) * up.x + (q.y - C1.y) * up.y) / (sq / 2);
      if (std::fabs(a - std::round(a)) > 1e-9 || std::fabs(b - std::round(b)) > 1e-9) lattice = false;
      on_chain.insert(key_of(q));
    }
    if (!lattice) continue;
    auto at = [&](double a, double b) {  // lattice point, in squares from C1
      return Point{C1.x + sq * (a * along.x + b * up.x), C1.y + sq * (a * along.y + b * up.y)};
    };
    // Every square corner on the bay's walls and bottom is a staircase
    // vertex: the fill may not split a staircase side the interior cell
    // beyond it does not split (squares of h / 2 in a bay whose sides are
    // h long would).
    bool corners = true;
    for (int a = 0; a <= nc && corners; ++a)
      if (!on_chain.count(key_of(at(a, 0)))) corners = false;
    for (int b = 1; b < nr && corners; ++b)
      if (!on_chain.count(key_of(at(0, b))) || !on_chain.count(key_of(at(nc, b)))) corners = false;
    if (!corners) continue;
    // Bridge points: inside, away from the ring.
    bool clear = true;
    for (int a = 1; a < nc && clear; ++a) {
      const Point q = at(a, nr);
      const Foot ft = nearest_on_ring(q, nullptr);
      const auto& ed = b_.edges[ring_edges_[ft.k]];
      if (!(ft.d >= 0.3 * sq && orient2d(b_.vertices[ed.a], b_.vertices[ed.b], q) > 0)) clear = false;
    }
    if (!clear) continue;
    // The squares, fanned from their centres (counter-clockwise corners).
    const bool ccw = orient2d(C1, at(1, 0), at(0, 1)) > 0;
    std::vector<std::array<Point, 3>> tri;
    float score = kStartScore;
    for (int a = 0; a < nc; ++a)
      for (int b = 0; b < nr; ++b) {
        const Point o = at(a + 0.5, b + 0.5);
        std::vector<Point> ring{at(a, b)};
        const double cx[4][2] = {{a + 0.5, static_cast<double>(b)},
                                 {a + 1.0, b + 0.5},
                                 {a + 0.5, b + 1.0},
                                 {static_cast<double>(a), b + 0.5}};
        const double kx[4][2] = {{a + 1.0, static_cast<double>(b)},
                                 {a + 1.0, b + 1.0},
                                 {static_cast<double>(a), b + 1.0},
                                 {static_cast<double>(a), static_cast<double>(b)}};
        for (int sd = 0; sd < 4; ++sd) {
          const Point mid = at(cx[sd][0], cx[sd][1]);
          if (on_chain.count(key_of(mid))) ring.push_back(mid);
          if (sd < 3) ring.push_back(at(kx[sd][0], kx[sd][1]));
        }
        if (!ccw) std::reverse(ring.begin(), ring.end());
        for (std::size_t q = 0; q < ring.size(); ++q) {
          const std::array<Point, 3> t{ring[q], ring[(q + 1) % ring.size()], o};
          score = std::min(score, triangle_score(t[0], t[1], t[2]));
          tri.push_back(t);
        }
      }
    if (score < 0) continue;
    // Nodes and moves: i -> bridge points -> l.
    const std::uint32_t k = static_cast<std::uint32_t>(kSlots * i);
    std::uint32_t prev = k;
    LowerMove first{0, score};
    first.notch = static_cast<std::int32_t>(i + 1);
    first.notch_end = static_cast<std::int32_t>(l - 1);
    first.fill = static_cast<std::int32_t>(fills_.size());
    fills_.push_back(std::move(tri));
    for (int a = 1; a <= nc; ++a) {
      std::uint32_t to = static_cast<std::uint32_t>(kSlots * l);
      if (a < nc) {
        to = k + static_cast<std::uint32_t>(kBridgeSlot) + static_cast<std::uint32_t>(a - 1);
        lower_[to] = LowerNode{at(a, nr), P[i] + (P[l] - P[i]) * a / nc, stair_[i].g, -1};
        has_node[to] = 1;
      }
      if (a == 1) {
        first.to = to;
        add_move(k, first);
      } else {
        add_move(prev, side_move(to));
      }
      prev = to;
    }
    return;
  }
}

bool RingBand::covers_reflex(std::uint32_t node, const Point& a, const Point& b, const Point& c) const {
  for (std::uint32_t v : reflex_near_[node]) {
    const Point& p = b_.vertices[v];
    if (p == a || p == b || p == c) continue;
    if (orient2d(a, b, p) >= 0 && orient2d(b, c, p) >= 0 && orient2d(c, a, p) >= 0) return true;
  }
  return false;
}

float RingBand::upper_step(std::uint32_t node, std::int64_t x, std::int64_t y,
                           std::vector<std::array<Point, 3>>* out, float floor) const {
  const UpperPoint& u = up(x);
  const UpperPoint& w = up(y);
  const Point& L = lower_[node].p;
  // Between x and y: only optional points, or exactly one vertex: a
  // cuttable one (the cut), or a fan vertex passed between a ring point of
  // it and a point off its fan (a cap step, below).
  const std::int64_t nm = next_mandatory(x);
  std::int64_t cut = -1;
  std::int32_t cap = -1;
  if (nm < y) {
    const UpperPoint& c = up(nm);
    std::int64_t nm2 = next_mandatory(nm);
    // A cut passes both visits of a fan vertex when it uses no ring point.
    if (c.cuttable && u.fan < 0 && w.fan < 0 && nm2 < y && up(nm2).vertex == c.vertex)
      nm2 = next_mandatory(nm2);
    if (nm2 < y) return kUnreached;
    if (c.cuttable && u.fan < 0 && w.fan < 0)
      cut = nm;
    else if (c.vertex >= 0 && ((u.fan < 0 && w.fan == c.vertex) || (u.fan == c.vertex && w.fan < 0)))
      cap = c.vertex;
    else
      return kUnreached;
  }
  if (u.p == w.p) {  // the two visits of a vertex with no ring point between
    return (u.vertex >= 0 && u.vertex == w.vertex && cut < 0) ? kStartScore : kUnreached;
  }
  const double reach = opt_.max_reach * lower_[node].g;
  if (farther_than(u.p, w.p, reach)) return kUnreached;
  const unsigned mu = u.movable ? 1u : 0u, mw = w.movable ? 1u : 0u;
  float s = triangle_score(u.p, w.p, L, -1, floor, rounding_, mu | mw << 1);
  if (s < 0 || covers_reflex(node, u.p, w.p, L)) return kUnreached;
  if (cut >= 0) {
    const Point& v = up(cut).p;
    s = std::min(s, triangle_score(u.p, v, w.p, 1, floor, rounding_, mu | mw << 2));
    if (s < 0) return kUnreached;
    if (out) out->push_back({u.p, v, w.p});
  }
  // A fan triangle at v: between two ring points of v, or in a cap step
  // from a point before v on the ring to a ring point (or from a ring point
  // to a point after v), which leaves v off the band's upper chain: the
  // ring points then replace v, like the two edge points of a cut.
  const std::int32_t fan_vertex = cap >= 0 ? cap : (u.fan >= 0 && u.fan == w.fan ? u.fan : -1);
  if (fan_vertex >= 0) {
    const Point& v = b_.vertices[static_cast<std::uint32_t>(fan_vertex)];
    s = std::min(s, triangle_score(v, w.p, u.p, -1, floor, rounding_, mw << 1 | mu << 2));
    if (s < 0) return kUnreached;
    if (out) out->push_back({v, w.p, u.p});
  }
  if (out) out->push_back({u.p, w.p, L});
  return s;
}

float RingBand::lower_step(std::uint32_t node, const LowerMove& mv, std::int64_t x,
                           std::vector<std::array<Point, 3>>* out, float floor) const {
  const Point& U = up(x).p;
  const Point& a = lower_[node].p;
  const Point& c = lower_[mv.to].p;
  if (farther_than(a, U, opt_.max_reach * lower_[node].g)) return kUnreached;
  float s = std::min(mv.extra, triangle_score(a, U, c, -1, floor, rounding_, up(x).movable ? 2u : 0u));
  if (s < 0 || covers_reflex(node, a, U, c)) return kUnreached;
  if (out) {
    out->push_back({a, U, c});
    out->insert(out->end(), fixed_.begin() + mv.fixed_begin,
                fixed_.begin() + mv.fixed_begin + mv.fixed_count);
    if (mv.fill >= 0) {
      const auto& f = fills_[static_cast<std::size_t>(mv.fill)];
      out->insert(out->end(), f.begin(), f.end());
    }
  }
  return s;
}

// Most upper steps that solve looks at are refused by UpperStepFilter (on
// nazca_monkey.dat 296 of 466 million; 92 million beyond the reach, the
// others on the wrong side of u or L): runs of consecutive upper points,
// since the points come in ring order. A block whose box the filter
// rejects as a whole is passed over. The program's values and choices are
// the same: no point of the block would have changed a value, and where
// solve's fan test would have jumped from a point of the block to the fan
// vertex's second visit, the points after the block up to there are ring
// points of the same fan with larger phi, so the first of them jumps
// to the same place.
void RingBand::build_upper_blocks() {
  const auto blocks = static_cast<std::size_t>((m_ + kUpperBlock - 1) / kUpperBlock);
  upper_boxes_.assign(
      blocks, PointBox{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                       -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});
  coord_ulp_ = 0;
  for (std::size_t i = 0; i < upper_.size(); ++i) {
    const UpperPoint& u = upper_[i];
    PointBox& b = upper_boxes_[i / static_cast<std::size_t>(kUpperBlock)];
    b = {std::min(b.x0, u.p.x), std::min(b.y0, u.p.y), std::max(b.x1, u.p.x), std::max(b.y1, u.p.y)};
    coord_ulp_ = std::max(coord_ulp_, geometry::largest_ulp(u.p, u.p));
  }
  for (const LowerNode& n : lower_) coord_ulp_ = std::max(coord_ulp_, geometry::largest_ulp(n.p, n.p));
}

// The program's labels of the states, for sweep: the best score of a path
// from the start (and its back pointer, if kept); solve's table. open and
// retire are sweep's calls as a node's row enters and leaves the table.
struct ValueLabels {
  float* value = nullptr;
  Back* back = nullptr;     // null: not kept
  std::int64_t start = -1;  // slot of the start state (in node 0's row)
  std::size_t last = 0;     // the last node
  std::int64_t end = -1;    // slot of the end state (in the last node's row), -1: none
  // Results, kept as the rows retire: the end state's value and (if kept)
  // the reached states' back pointers.
  float end_value = kUnreached;
  util::HugePageVector<std::pair<std::uint32_t, std::uint32_t>>* back_range = nullptr;
  util::HugePageVector<std::pair<std::uint32_t, Back>>* backs = nullptr;
  using Source = float;
  Source source(std::size_t s) const { return value[s]; }
  static bool live(Source v, float bar) { return v > bar; }
  // Can a step from a state worth v, whose fixed triangles score `extra`,
  // raise state t?
  bool may_gain(Source v, std::size_t t, float extra) const { return value[t] < std::min(v, extra); }
  float floor(std::size_t t, float bar) const { return std::max(value[t], bar); }
  bool take(Source v, std::size_t t, float score, Back b) {
    const float s = std::min(v, score);
    if (s <= value[t]) return false;
    value[t] = s;
    if (back != nullptr) back[t] = b;
    return true;
  }
  void open(std::size_t k, std::size_t first, std::size_t size) {
    std::fill(value + first, value + first + size, kUnreached);
    if (k == 0 && start >= 0) value[start] = kStartScore;
  }
  void retire(std::size_t k, std::size_t first, std::size_t size) {
    if (k == last && end >= 0) end_value = value[end];
    if (back == nullptr) return;
    // Every reached state but the start got its back pointer with its value.
    const auto begin = static_cast<std::uint32_t>(backs->size());
    for (std::size_t i = 0; i < size; ++i)
      if (value[first + i] > kUnreached && !(k == 0 && static_cast<std::int64_t>(first + i) == start))
        backs->push_back({static_cast<std::uint32_t>(i), back[first + i]});
    (*back_range)[k] = {begin, static_cast<std::uint32_t>(backs->size())};
  }
};

// The other labels: which of up to 16 starts reach a state on a path whose
// every step scores above the bar (bit j for start j); starts_beating's
// table. A state is reached so by a start exactly when that start's solve
// with the same bar gives it a value above the bar.
struct StartLabels {
  std::uint16_t* mask = nullptr;
  float bar = kUnreached;
  std::vector<std::pair<std::int64_t, std::uint16_t>> seeds;  // node 0's slots and their bits
  std::size_t last = 0;
  std::vector<std::int64_t> ends;  // per start: the slot of its end state in the last node's row, -1 if none
  std::uint16_t reached = 0;       // the starts whose end state is reached
  using Source = std::uint16_t;
  Source source(std::size_t s) const { return mask[s]; }
  static bool live(Source m, float) { return m != 0; }
  bool may_gain(Source m, std::size_t t, float extra) const {
    return extra > bar && (mask[t] | m) != mask[t];
  }
  float floor(std::size_t, float b) const { return b; }
  bool take(Source m, std::size_t t, float score, Back) {
    if (score <= bar) return false;
    mask[t] = static_cast<std::uint16_t>(mask[t] | m);
    return true;
  }
  void open(std::size_t k, std::size_t first, std::size_t size) {
    std::fill(mask + first, mask + first + size, std::uint16_t{0});
    if (k == 0)
      for (const auto& [slot, bits] : seeds) mask[slot] = static_cast<std::uint16_t>(mask[slot] | bits);
  }
  void retire(std::size_t k, std::size_t, std::size_t) {
    if (k != last) return;
    for (std::size_t j = 0; j < ends.size(); ++j)
      if (ends[j] >= 0 && ((mask[ends[j]] >> j) & 1u) != 0)
        reached = static_cast<std::uint16_t>(reached | (1u << j));
  }
};

template <class Labels>
std::size_t RingBand::sweep(Labels& labels, float bar) const {
  const std::size_t last = lower_.size() - 1;
  // The last node with a reached state: upper steps stay in their node and
  // lower moves go forward, so no state after it is reached once the loop
  // passes it. A sweep with a high bar that dies early ends there instead
  // of scanning the whole ring.
  std::size_t frontier = 0;  // at most last: lower moves go to nodes of the ring
  // The smallest step in phi (degrees) whose fan triangle can score above
  // the bar: its angle at the vertex is the step (within kPhiMargin, the
  // rounding of phi and of the ring points), and a score is the squared
  // sine of the smallest angle.
  constexpr float kPhiMargin = 1.0f;
  const float min_fan_step =
      bar > 0
          ? static_cast<float>(std::asin(std::sqrt(std::min(1.0f, bar))) * (180 / 3.14159265358979323846)) -
                kPhiMargin
          : 0.0f;
  // The rows enter the table in node order, up to max_jump_ ahead of the
  // node the sweep is at, and retire in node order, when their slots are
  // needed again or at the end (see rows_).
  std::size_t opened = 0, retired = 0;
  const auto retire_before = [&](std::size_t t) {
    for (; retired < t; ++retired)
      labels.retire(retired, static_cast<std::size_t>(row_start_[retired]), row_size(retired));
  };
  const auto open_through = [&](std::size_t t) {
    for (t = std::min(t, last); opened <= t; ++opened) {
      if (rows_ > 0 && opened >= rows_) retire_before(opened - rows_ + 1);
      labels.open(opened, static_cast<std::size_t>(row_start_[opened]), row_size(opened));
    }
  };
  for (std::size_t k = 0; k <= frontier; ++k) {
    open_through(k + max_jump_);
    if (hi_[k] < lo_[k]) continue;
    const auto node = static_cast<std::uint32_t>(k);
    for (std::int64_t x = lo_[k]; x <= hi_[k]; ++x) {
      const auto from = labels.source(static_cast<std::size_t>(state(k, x)));
      if (!Labels::live(from, bar)) continue;  // bar >= kUnreached: unreached states too
      // Upper steps within this node: up to the next mandatory point, or
      // beyond it over a cuttable vertex (both visits of a fanned one) or in
      // a cap step.
      std::int64_t limit = next_mandatory(x);
      const UpperPoint &ux = up(x), &ul = up(limit);
      const bool over_cut = ul.cuttable && ux.fan < 0;
      const bool cap_in = ux.fan < 0 && ul.vertex >= 0 && up(limit + 1).fan == ul.vertex;
      const bool cap_out = ux.fan >= 0 && ul.vertex == ux.fan;
      // A fan triangle's angle at v is the step in phi (from the incoming
      // edge for a cap in, to the outgoing edge for a cap out): beyond 90
      // degrees (with a margin for the rounded phi) it is obtuse, and so
      // for every later ring point, as they come in increasing phi.
      if (over_cut || cap_in || (cap_out && ux.theta - ux.phi <= 90 + kPhiMargin))
        limit = next_mandatory(limit);
      if (over_cut && up(limit).vertex == ul.vertex) limit = next_mandatory(limit);  // both visits
      limit = std::min({hi_[k], x + (ux.fan >= 0 || ux.vertex >= 0 || cap_in ? kMaxUpperStep : 64), limit});
      const bool fan_from = ux.fan >= 0 || ux.vertex < 0;  // a fan triangle follows a step to a ring point
      const float phi_from = ux.fan >= 0 ? ux.phi : 0.0f;
      const UpperStepFilter filter(ux.p, lower_[k].p, opt_.max_reach * lower_[k].g, rounding_);
      std::int64_t block_end = x + 1;  // extended index where the next block starts
      for (std::int64_t y = x + 1; y <= limit; ++y) {
        if (y >= block_end) {
          const std::int64_t r = wrap(y);
          const auto blk = static_cast<std::size_t>(r / kUpperBlock);
          block_end = y + std::min((r / kUpperBlock + 1) * kUpperBlock, m_) - r;
          if (filter.rejects_all(upper_boxes_[blk], coord_ulp_)) {
            y = block_end - 1;
            continue;
          }
        }
        const UpperPoint& uy = up(y);
        if (fan_from && uy.fan >= 0) {
          if (uy.phi - phi_from > 90 + kPhiMargin) {
            y = next_mandatory(y) - 1;  // on to the vertex's second visit
            continue;
          }
          // Below the bar the fan triangle's angle at the vertex (the step
          // in phi) scores too low.
          if (uy.phi - phi_from < min_fan_step) continue;
        }
        const auto to = static_cast<std::size_t>(state(k, y));  // x < y <= hi_[k]
        if (!labels.may_gain(from, to, kStartScore) || filter.rejects(uy.p)) continue;
        labels.take(from, to, upper_step(node, x, y, nullptr, labels.floor(to, bar)),
                    Back{-1, static_cast<std::uint16_t>(y - x)});
      }
      if (k == last) continue;
      const std::span<const LowerMove> moves = moves_from(k);
      for (std::size_t mi = 0; mi < moves.size(); ++mi) {
        const LowerMove& mv = moves[mi];
        if (x < lo_[mv.to] || x > hi_[mv.to]) continue;
        const auto to = static_cast<std::size_t>(state(mv.to, x));
        if (!labels.may_gain(from, to, mv.extra)) continue;
        if (labels.take(from, to, lower_step(node, mv, x, nullptr, labels.floor(to, bar)),
                        Back{mv.incoming, 0}))
          frontier = std::max<std::size_t>(frontier, mv.to);
      }
    }
  }
  retire_before(opened);
  return frontier;
}

float RingBand::solve(std::int64_t x0, bool keep_back, float bar) {
  if (value_.size() != table_size_) value_.assign(table_size_, kUnreached);
  if (keep_back && back_row_.size() != table_size_) back_row_.assign(table_size_, Back{0, 0});
  ValueLabels labels;
  labels.value = value_.data();
  labels.back = keep_back ? back_row_.data() : nullptr;
  const std::size_t last = lower_.size() - 1;
  labels.last = last;
  if (x0 >= lo_[0] && x0 <= hi_[0]) labels.start = state(0, x0);
  if (x0 + m_ >= lo_[last] && x0 + m_ <= hi_[last]) labels.end = state(last, x0 + m_);
  if (keep_back) {
    back_range_.assign(lower_.size(), {0, 0});
    backs_.clear();
    labels.back_range = &back_range_;
    labels.backs = &backs_;
  }
  last_reached_ = 0;
  if (labels.start < 0) return kUnreached;
  last_reached_ = sweep(labels, bar);
  return labels.end_value;
}

Back RingBand::back_of(std::size_t k, std::int64_t x) const {
  const auto [begin, end] = back_range_[k];
  const auto off = static_cast<std::uint32_t>(x - lo_[k]);
  const auto it =
      std::lower_bound(backs_.begin() + begin, backs_.begin() + end, off,
                       [](const std::pair<std::uint32_t, Back>& e, std::uint32_t o) { return e.first < o; });
  if (it == backs_.begin() + end || it->first != off)
    throw MeshingError("internal: broken back pointers in ring band", lower_[k].p);
  return it->second;
}

// The starts after the first rarely beat it, but each of their solves
// sweeps most of the ring before it dies (on nazca_monkey.dat 11 of them
// took 4.2 s after the first's 1.0 s): one sweep over all of them at once
// tells which can beat `bar`, and only those are solved. A start that
// cannot beat the first cannot beat a better one either, so run keeps the
// same best start and band.
std::vector<bool> RingBand::starts_beating(const std::vector<std::int64_t>& starts, float bar) {
  std::vector<bool> can(starts.size(), false);
  const std::size_t last = lower_.size() - 1;
  constexpr std::size_t kBits = 16;
  if (mask_.size() != table_size_) mask_.assign(table_size_, 0);
  for (std::size_t from = 0; from < starts.size(); from += kBits) {
    const std::size_t to = std::min(starts.size(), from + kBits);
    StartLabels labels;
    labels.mask = mask_.data();
    labels.bar = bar;
    labels.last = last;
    for (std::size_t j = from; j < to; ++j) {
      if (starts[j] >= lo_[0] && starts[j] <= hi_[0])
        labels.seeds.push_back({state(0, starts[j]), static_cast<std::uint16_t>(1u << (j - from))});
      const std::int64_t end = starts[j] + m_;
      labels.ends.push_back(end >= lo_[last] && end <= hi_[last] ? state(last, end) : -1);
    }
    if (labels.seeds.empty()) continue;
    sweep(labels, bar);
    for (std::size_t j = from; j < to; ++j)
      if (((labels.reached >> (j - from)) & 1u) != 0) can[j] = true;
  }
  return can;
}

std::optional<BandResult> RingBand::reconstruct(std::int64_t x0, Point& uncertified) {
  BandResult r;
  std::vector<std::int64_t> used_x;       // upper points on the band boundary, reversed
  std::vector<std::uint32_t> used_nodes;  // lower nodes, reversed
  std::size_t k = lower_.size() - 1;
  std::int64_t x = x0 + m_;
  used_x.push_back(x);
  used_nodes.push_back(static_cast<std::uint32_t>(k));
  while (!(k == 0 && x == x0)) {
    const Back bk = back_of(k, x);
    // The predecessor: the same node at a lower upper point, or an earlier
    // node at the same one, in its window (so the walk ends).
    if (bk.move >= 0 && static_cast<std::size_t>(bk.move) >= incoming(k).size())
      throw MeshingError("internal: broken back pointers in ring band", lower_[k].p);
    const auto from = bk.move < 0 ? std::pair<std::uint32_t, std::uint16_t>{}
                                  : incoming(k)[static_cast<std::size_t>(bk.move)];
    const std::size_t pk = bk.move < 0 ? k : from.first;
    const std::int64_t px = bk.move < 0 ? x - bk.dx : x;
    if (pk > k || (pk == k && px >= x) || px < lo_[pk] || px > hi_[pk])
      throw MeshingError("internal: broken back pointers in ring band", lower_[k].p);
    if (bk.move < 0) {
      upper_step(static_cast<std::uint32_t>(pk), px, x, &r.triangles);
      // A cut vertex lies between: it is on the boundary too.
      const std::int64_t nm = next_mandatory(px);
      if (nm < x) used_x.push_back(nm);
      used_x.push_back(px);
    } else {
      const LowerMove& mv = moves_from(pk)[from.second];
      lower_step(static_cast<std::uint32_t>(pk), mv, x, &r.triangles);
      // The staircase vertices a fill leaves on the band boundary: those it
      // uses (a square step may pass over optional ones).
      std::unordered_set<PointKey, geometry::PointKeyHash> in_fill;
      if (mv.fill >= 0)
        for (const auto& t : fills_[static_cast<std::size_t>(mv.fill)])
          for (const Point& q : t) in_fill.insert(key_of(q));
      for (std::int32_t q = std::max(mv.notch, mv.notch_end); q >= mv.notch && mv.notch >= 0; --q)
        if (mv.fill < 0 || in_fill.count(key_of(stair_[static_cast<std::size_t>(q)].p)))
          used_nodes.push_back(vertex_node_[static_cast<std::size_t>(q)]);
      used_nodes.push_back(static_cast<std::uint32_t>(pk));
    }
    k = pk;
    x = px;
  }
  std::reverse(used_x.begin(), used_x.end());
  std::reverse(used_nodes.begin(), used_nodes.end());
  used_x.erase(std::unique(used_x.begin(), used_x.end()), used_x.end());
  // Ring pieces between consecutive boundary points (ring points are not on
  // the ring; the two visits of a fan vertex are one point).
  std::vector<std::pair<Point, Point>> boundary;
  std::int64_t prev = -1;
  for (std::int64_t ux : used_x) {
    if (up(ux).fan >= 0) continue;
    if (prev >= 0 && !(up(prev).p == up(ux).p)) {
      const UpperPoint& a = up(prev);
      r.ring_pieces.push_back({a.p, up(ux).p, a.edge});
      boundary.push_back({a.p, up(ux).p});
    }
    prev = ux;
  }
  // The staircase, reversed, and the optional midpoints used.
  std::int32_t prev_stair = -1;
  for (std::uint32_t node : used_nodes) {
    const std::int32_t s = lower_[node].stair;
    if (s < 0) continue;
    if (prev_stair >= 0)
      boundary.push_back(
          {stair_[static_cast<std::size_t>(s)].p, stair_[static_cast<std::size_t>(prev_stair)].p});
    const StairVertex& sv = stair_[static_cast<std::size_t>(s)];
    if (sv.optional && static_cast<std::size_t>(s) < stair_.size() - 1)
      r.used_midpoints.push_back({static_cast<std::uint32_t>(sv.owner), sv.owner_side});
    prev_stair = s;
  }
  if (rounding_ > 0 && !certify_ring_points(r, boundary, used_x, uncertified)) return std::nullopt;
  verify(r, boundary);
  return r;
}

// Design notes section 4, certified rounding: the program accepted right
// angles at rounded ring points up to rounding_ (nice_up_to_rounding); here
// each ring point at which a triangle is obtuse beyond G2's tolerance moves
// to one of the doubles next to it, within 3 ulp of its edge's line (the
// checker's boundary tolerance is 4), where all of its triangles are
// counter-clockwise and non-obtuse within the tolerance (exact). A right
// angle at a foot has room on the side away from its neighbour along the
// edge (a few ulps there make it acute by far less than the tolerance), so
// a point nearby does. A foot with a right angle on each side (two
// triangles, the angles summing to 180) has room only off the line, on the
// side away from the band, where they sum to less: with 2 ulp there (the
// limit until 2026-12-20) comb 7015 of the regression domains (offset 1e6)
// kept one of 90.000003 degrees when its projections stopped moving (and
// without the isosceles partners); 3 ulp mend it. Nearest first; a few
// passes, since a move changes the neighbours' angles by a few ulps too. If
// a triangle stays obtuse the band is refused.
bool RingBand::certify_ring_points(BandResult& r, std::vector<std::pair<Point, Point>>& boundary,
                                   const std::vector<std::int64_t>& used_x, Point& at) const {
  // Movable point -> its ring edge, or kFree for a fan's ring point (inside
  // the domain, so any double nearby will do).
  constexpr std::uint32_t kFree = std::numeric_limits<std::uint32_t>::max();
  std::unordered_map<PointKey, std::uint32_t, geometry::PointKeyHash> edge_of;
  for (std::int64_t ux : used_x)
    if (up(ux).movable) edge_of[key_of(up(ux).p)] = up(ux).fan >= 0 ? kFree : up(ux).edge;
  std::unordered_map<PointKey, std::vector<std::uint32_t>, geometry::PointKeyHash> triangles_at;
  for (std::uint32_t t = 0; t < r.triangles.size(); ++t)
    for (const Point& q : r.triangles[t]) triangles_at[key_of(q)].push_back(t);
  auto nice = [](const std::array<Point, 3>& t) {
    return geometry::nice_triangle(t[0], t[1], t[2], kRightAngles);
  };
  // The doubles around p, nearest first (in ulps of each coordinate).
  constexpr int kReach = 4;
  std::vector<std::pair<int, int>> offsets;
  for (int i = -kReach; i <= kReach; ++i)
    for (int j = -kReach; j <= kReach; ++j)
      if (i != 0 || j != 0) offsets.push_back({i, j});
  std::stable_sort(offsets.begin(), offsets.end(), [](const auto& a, const auto& b) {
    return a.first * a.first + a.second * a.second < b.first * b.first + b.second * b.second;
  });
  // A place of the farther moves and the doubles next to it.
  std::vector<std::pair<int, int>> around;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) around.push_back({i, j});
  auto try_move = [&](const Point p) {  // a copy: the triangles' own corners change below
    const auto e = edge_of.find(key_of(p));
    if (e == edge_of.end()) return false;
    const std::uint32_t edge = e->second;
    auto stays_on_edge = [&](const Point& q) {
      if (edge == kFree) return true;
      const Point& a = b_.vertices[b_.edges[edge].a];
      const Point& b = b_.vertices[b_.edges[edge].b];
      return geometry::within_distance_of_segment(q, a, b, 3 * geometry::largest_ulp(a, b));
    };
    const std::vector<std::uint32_t> tris = triangles_at[key_of(p)];
    auto fits = [&](const Point& q) {  // q keeps every triangle at p nice
      if (triangles_at.count(key_of(q)) || !stays_on_edge(q)) return false;
      for (std::uint32_t t : tris) {
        std::array<Point, 3> moved = r.triangles[t];
        for (Point& c : moved)
          if (c == p) c = q;
        if (!nice(moved)) return false;
      }
      return true;
    };
    // The first of the doubles at the ulp offsets `near` from c (in order) that fits.
    auto first_fit = [&](const Point& c,
                         const std::vector<std::pair<int, int>>& near) -> std::optional<Point> {
      for (const auto& [i, j] : near) {
        const Point q{geometry::ulps_away(c.x, i), geometry::ulps_away(c.y, j)};
        if (fits(q)) return q;
      }
      return std::nullopt;
    };
    std::optional<Point> to = first_fit(p, offsets);
    // Farther: where the point's edge crosses the circle of a right angle
    // at it at a shallow slant, every double within kReach ulps that stays
    // on the edge can lie on the obtuse side (comb 27391 of the property
    // runs, offset by 1e6: an edge point 90.00015 degrees at cells of
    // 2.4e-4, ulps of 1.2e-10). So along the edge (a fan's ring point, free
    // to move: in eight directions), 6 to 1,024 ulps away, nearest first,
    // each place with the doubles next to it: at most 1,024 ulps (1.2e-7 at
    // coordinates of 1e6, half a thousandth of that comb's cells), and like
    // the near moves only to where every triangle at the point stays
    // counter-clockwise and nice.
    if (!to) {
      const double ulp = geometry::largest_ulp(p, p);
      std::vector<Point> dirs;
      if (edge != kFree) {
        const Point& a = b_.vertices[b_.edges[edge].a];
        const Point& b = b_.vertices[b_.edges[edge].b];
        const double len = dist(a, b);
        dirs = {{(b.x - a.x) / len, (b.y - a.y) / len}, {(a.x - b.x) / len, (a.y - b.y) / len}};
      } else {
        for (int d = 0; d < 8; ++d) dirs.push_back({std::cos(d * kPi / 4), std::sin(d * kPi / 4)});
      }
      for (double steps = 6; steps <= 1024 && !to; steps *= 1.5)
        for (std::size_t d = 0; d < dirs.size() && !to; ++d)
          to = first_fit({p.x + steps * ulp * dirs[d].x, p.y + steps * ulp * dirs[d].y}, around);
    }
    if (to) {
      const Point q = *to;
      for (std::uint32_t t : tris)
        for (Point& c : r.triangles[t])
          if (c == p) c = q;
      for (auto& piece : r.ring_pieces) {
        if (piece.a == p) piece.a = q;
        if (piece.b == p) piece.b = q;
      }
      for (auto& [s, t] : boundary) {
        if (s == p) s = q;
        if (t == p) t = q;
      }
      edge_of[key_of(q)] = edge;
      edge_of.erase(key_of(p));
      triangles_at[key_of(q)] = tris;
      triangles_at.erase(key_of(p));
      return true;
    }
    return false;
  };
  // A move keeps every triangle at the point nice, so it never makes one
  // obtuse and each move mends one: only the obtuse ones need another look.
  std::vector<std::uint32_t> obtuse;
  for (std::uint32_t t = 0; t < r.triangles.size(); ++t)
    if (!nice(r.triangles[t])) obtuse.push_back(t);
  for (int pass = 0; pass < 4 && !obtuse.empty(); ++pass) {
    std::vector<std::uint32_t> still;
    for (std::uint32_t t : obtuse) {
      if (nice(r.triangles[t])) continue;  // mended by a move for another triangle
      bool mended = false;
      for (std::size_t q = 0; q < 3 && !mended; ++q) mended = try_move(r.triangles[t][q]);
      if (!mended) still.push_back(t);
    }
    if (still.size() == obtuse.size()) break;  // nothing moved: a further pass would not either
    obtuse.swap(still);
  }
  if (!obtuse.empty()) {
    at = r.triangles[obtuse.front()][0];
    return false;
  }
  return true;
}

void RingBand::verify(const BandResult& r, const std::vector<std::pair<Point, Point>>& boundary) const {
  struct PairHash {
    std::size_t operator()(const std::pair<PointKey, PointKey>& k) const {
      geometry::PointKeyHash h;
      return h(k.first) * 0x9E3779B97F4A7C15ull ^ h(k.second);
    }
  };
  std::unordered_map<std::pair<PointKey, PointKey>, int, PairHash> count;
  count.reserve(r.triangles.size() * 4);
  for (const auto& t : r.triangles) {
    if (!geometry::nice_triangle(t[0], t[1], t[2], kRightAngles))
      throw MeshingError("internal: ring band triangle at " + format_point(t[0]) +
                             " is not counter-clockwise and non-obtuse",
                         t[0]);
    for (int q = 0; q < 3; ++q) {
      int& c = count[{key_of(t[q]), key_of(t[(q + 1) % 3])}];
      if (++c > 1)
        throw MeshingError("ring band of ring " + std::to_string(ring_) + ": overlapping triangles at edge " +
                               format_point(t[q]) + " -> " + format_point(t[(q + 1) % 3]),
                           t[q]);
    }
  }
  std::unordered_map<std::pair<PointKey, PointKey>, int, PairHash> expected;
  for (const auto& [a, b] : boundary) expected[{key_of(a), key_of(b)}] += 1;
  for (const auto& [e, c] : count) {
    const bool reversed = count.count({e.second, e.first}) != 0;
    if (reversed) continue;
    auto it = expected.find(e);
    if (it == expected.end() || it->second != 1) {
      Point p;
      std::memcpy(&p.x, &e.first.x, sizeof p.x);
      std::memcpy(&p.y, &e.first.y, sizeof p.y);
      throw MeshingError("ring band of ring " + std::to_string(ring_) +
                             ": the triangles do not tile the band (an unmatched edge at " + format_point(p) +
                             ")",
                         p);
    }
    it->second = 0;
  }
  for (const auto& [e, c] : expected)
    if (c != 0) {
      Point p;
      std::memcpy(&p.x, &e.first.x, sizeof p.x);
      std::memcpy(&p.y, &e.first.y, sizeof p.y);
      throw MeshingError("ring band of ring " + std::to_string(ring_) + ": a boundary piece at " +
                             format_point(p) + " is not covered",
                         p);
    }
}

RingBand::Search RingBand::search(bool lean_tier) {
  // Start states: the upper points nearest the start vertex's ring position.
  std::vector<std::int64_t> starts;
  for (std::int64_t x = lo_[0]; x <= hi_[0]; ++x)
    if (up(x).fan < 0) starts.push_back(x);
  std::sort(starts.begin(), starts.end(), [&](std::int64_t a, std::int64_t b) {
    return std::fabs(up_pos(a) - lower_[0].pos) < std::fabs(up_pos(b) - lower_[0].pos);
  });
  if (starts.size() > static_cast<std::size_t>(lean_tier ? 1 : opt_.starts))
    starts.resize(static_cast<std::size_t>(lean_tier ? 1 : opt_.starts));
  Search out;
  out.nearest_start = starts.empty() ? lo_[0] : starts[0];
  float best = kUnreached;
  // Each start after the first needs to beat the best so far only. The
  // first keeps its back pointers: it is usually the best, and then its
  // path is the one the solve below would find (a state worth at least
  // `best` gets the same value and back pointer with or without the bar,
  // see solve), so that second full solve is skipped.
  // The same holds for a first bar: the starts look only for bands with
  // every score above opt_.first_bar_deg, and again with no bar if none
  // has one (before it, above opt_.early_bar_deg). Either way the band is
  // the best one, as without the bars. The lean tier stops after
  // first_bar_deg.
  const float first_bar = bar_of(opt_.first_bar_deg);
  std::vector<float> bars;
  if (first_bar > kUnreached && opt_.early_bar_deg > opt_.first_bar_deg)
    bars.push_back(bar_of(opt_.early_bar_deg));
  bars.push_back(first_bar);
  if (first_bar > kUnreached) bars.push_back(kUnreached);
  for (const float bar : bars) {
    best = bar;
    if (starts.empty()) break;
    const float s0 = solve(starts.front(), true, best);
    if (s0 > best) {
      best = s0;
      out.best_x = starts.front();
      out.back_of_best = true;
    }
    const std::vector<std::int64_t> others(starts.begin() + 1, starts.end());
    const std::vector<bool> can = !opt_.screen_starts ? std::vector<bool>(others.size(), true)
                                  : others.empty()    ? std::vector<bool>()
                                                      : starts_beating(others, best);
    for (std::size_t j = 0; j < others.size(); ++j) {
      if (!can[j]) continue;
      const float s = solve(others[j], false, best);
      if (s > best) {
        best = s;
        out.best_x = others[j];
        out.back_of_best = false;
      }
    }
    if (out.best_x >= 0 || bar == kUnreached || ((lean_tier || opt_.first_bar_only) && bar == first_bar))
      break;
  }
  out.best = out.best_x < 0 ? kUnreached : best;
  return out;
}

std::optional<BandResult> RingBand::band_of(const Search& s, Point& uncertified) {
  // Again for the back pointers if the last solve was not the best's,
  // expanding only the states that can lie on a path worth `best` (the
  // values of those are unchanged).
  if (!s.back_of_best) solve(s.best_x, true, std::nextafter(s.best, kUnreached));
  std::optional<BandResult> r = reconstruct(s.best_x, uncertified);
  if (r) {
    r->lean_fans = lean_;
    r->dense_fans = dense_;
  }
  return r;
}

// Three tiers. Most of the band's time goes to the ring points of the fans
// (on issue 3's disk, 60 at each of the outer ring's 4,000 vertices of
// 179.9 degrees), and most bands need only some of them. So the program
// first runs on a lean set (RingBandOptions::lean_fans_within_deg), from
// the nearest start only, and keeps its band if every score is above the
// first bar and its ring points can be certified (certify_ring_points,
// where coordinates are large against the cells); a ring where it finds
// no such band gets the full program, exactly as with no lean tier, so
// every ring that meshed without the tier meshes with it. With every start the lean tier cost more where it
// fails: the 140-run's meshing took 18.2 s against 17.5 with the nearest
// start only, 19.4 without the tier. The lean set is not a subset in the
// program's terms (upper steps from edge points span at most 64 upper
// points), so a lean band can score higher than the full one: on the disk
// 27.6 against 26.75 degrees. The lean set alone, with no full program
// behind it (session 20), left two rings of the long run of 10,003 with
// no band above 20 degrees (spiral 1248, near-collinear 1989). Where the
// full program's best band is below G3's c (or there is none), the dense
// tier (RingBandOptions::dense_fans_below_deg) runs it again on more ring
// points and, where the ring has square steps, with the off-centre ones in
// the lower chain (built again for it; square_step_off_centres), and the
// better band is kept; a refusal is the better one's. Where the full
// band is above the bar, the last tier does not run, so no such ring's
// band changes with what the tier adds.
BandResult RingBand::run() {
  walk_ring();
  prepare_upper();
  build_lower();
  {
    double ulp = 0, g_min = std::numeric_limits<double>::infinity();
    for (std::uint32_t e : ring_edges_)
      ulp = std::max(ulp, geometry::largest_ulp(b_.vertices[b_.edges[e].a], b_.vertices[b_.edges[e].b]));
    for (const LowerNode& n : lower_) g_min = std::min(g_min, n.g);
    const double sin_tolerance = std::sin(geometry::kRightAngleToleranceDeg * (3.14159265358979323846 / 180));
    rounding_ = 4 * ulp > sin_tolerance * g_min ? 4 * ulp : 0;
  }
  float best = kUnreached;
  if (opt_.first_bar_deg > 0 && has_lean_fans()) {
    if (std::optional<BandResult> lean = run_tier(Tier::lean, best, nullptr)) return std::move(*lean);
    // RingBandOptions::first_bar_only: the first tier's band or none.
    if (opt_.first_bar_only) {
      const Point& v = b_.vertices[b_.edges[ring_edges_[0]].a];
      throw detail::NoTriangulation(
          "no boundary band of ring " + std::to_string(ring_) +
              " with every angle above the first bar in the lean tier (ring vertex " + format_point(v) + ")",
          v);
    }
  }
  // The full program, and where its best band is below the dense bar (or
  // it has none) the last tier, if it has fans to add rays to or square
  // steps to move off centre (the lower chain built again with them); the
  // better band is kept.
  std::optional<detail::NoTriangulation> failure;
  float full_best = kUnreached;
  std::optional<BandResult> full = run_tier(Tier::full, full_best, &failure);
  if (full && (full_best > bar_of(opt_.dense_fans_below_deg) || opt_.first_bar_only)) return std::move(*full);
  if (opt_.first_bar_only) throw *failure;
  const bool dense_rays = opt_.dense_fan_step_deg > 0 && has_fans();
  const bool off_centres = opt_.off_centre_square_steps && !square_steps_.empty();
  if (opt_.dense_fans_below_deg > 0 && (dense_rays || off_centres)) {
    if (off_centres) {
      off_centres_ = true;
      build_lower();
    }
    std::optional<BandResult> dense = run_tier(Tier::dense, best, nullptr);
    if (dense && (!full || best > full_best)) return std::move(*dense);
  }
  if (full) return std::move(*full);
  throw *failure;
}

std::optional<BandResult> RingBand::run_tier(Tier tier, float& best,
                                             std::optional<detail::NoTriangulation>* failure) {
  lean_ = tier == Tier::lean;
  dense_ = tier == Tier::dense;
  build_upper();
  build_windows();
  build_upper_blocks();
  const Search s = search(lean_);
  best = s.best;
  if (s.best_x >= 0) {
    Point uncertified;
    std::optional<BandResult> r = band_of(s, uncertified);
    if (!r && failure != nullptr)
      *failure = detail::NoTriangulation(
          "could not round the points of the boundary band of ring " + std::to_string(ring_) + " near " +
              format_point(uncertified) +
              " so that every angle is at most 90 + 1e-7 degrees (the coordinates are "
              "large against the cells there)",
          uncertified);
    return r;
  }
  if (failure == nullptr) return std::nullopt;
  // Name the place where the program got stuck: the last node the
  // nearest start reached, and the staircase vertex after it. With
  // first_bar_only (a run of nicemesh::mesh before its last, whose refusal
  // only moves the ladder on) the last bar's sweep names it: a sweep with
  // no bar costs as much as the whole program (comb 1213 at offset 1e6 of
  // the long run: 4.3 s of its coarse run's bands).
  if (!opt_.first_bar_only) solve(s.nearest_start, false);
  const std::size_t far = std::min(last_reached_, lower_.size() - 1);
  std::size_t next = far + 1;  // the staircase vertex after it
  while (next < lower_.size() - 1 && lower_[next].stair < 0) ++next;
  const Point p = lower_[std::min(next, lower_.size() - 1)].p;
  *failure = detail::NoTriangulation("no non-obtuse triangulation of the boundary band of ring " +
                                         std::to_string(ring_) + " past the staircase point " +
                                         format_point(lower_[far].p) + " (next " + format_point(p) + ")",
                                     lower_[far].p);
  return std::nullopt;
}

}  // namespace

BandResult ring_band(const quadtree::FeatureTree& tree, std::uint32_t ring, const Staircase& stairs,
                     const RingBandOptions& options) {
  RingBand band(tree, ring, stairs, options);
  return band.run();
}

}  // namespace nicemesh::regions
