#include "regions/acute_cut.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>

#include "geometry/format.hpp"
#include "geometry/point_key.hpp"
#include "geometry/predicates.hpp"
#include "geometry/segment_point.hpp"
#include "geometry/triangle_quality.hpp"
#include "regions/acute_wedge.hpp"
#include "regions/no_triangulation.hpp"

namespace nicemesh::regions {

namespace {

// Shares of the incident edges' lengths and of the clearance (see the
// header): 0.3 leaves 40 % of an edge between the cuts at its two ends, and
// 0.45 + 0.45 < 1 keeps the discs of two cuts apart.
constexpr double kLegShare = 0.3;
constexpr double kClearShare = 0.45;

// Wide wedges (theta >= kWideWedgeFromDeg) take legs of kWideLegShare of
// their edges. A wedge of 60 degrees or more is about as wide as it is
// tall, so the channel beyond AB is no narrower than the wedge and a long
// cut saves nothing there; but a long AB crosses the cell-size changes
// along the edges, and the strips need the band's points on AB about
// evenly spaced (the census's 2:1 trapezoid with theta 28.5, a corner of
// 61.5 degrees: with 0.3, eleven intervals of 0.05 to 0.48 on AB and 14.7
// degrees in the wedge). Measured with cuts below 63 degrees (session 22):
// legs of 0.3 lose two census cases (21.95 degrees in the 2:1 rows), 0.25
// none but the 2:1 row of theta 15-30 drops 26.72 -> 25.15, 0.2 and 0.15
// none and no row drops; on the 37 CGAL-table files 0.2 makes 0.12 % more
// triangles in all, 0.15 0.36 % and 0.1 0.59 %.
constexpr double kWideWedgeFromDeg = 60.0;
constexpr double kWideLegShare = 0.2;
// ... and from 63 degrees (cut since session 26, up to acute_cut.hpp's
// kCutAcuteBelowDeg of 68) shorter still. In the census's vertices off the
// grid, a corner of 67 degrees beside a nearly vertical edge (theta 159,
// phi 44) had legs of 1.7 across leaves of 0.03 to 0.25: 16.7 degrees in
// the wedge, refused, with 0.2; 21.9 with 0.15 (25.8 with every leaf on the
// cut of one size, as the cuts of 63 degrees or more get: classify.hpp,
// wide_cut_segments) and 22.9 with 0.1,
// but with 0.1 a triangle of 54 degrees (two corners of 63) was refused.
// 0.15 for all wedges from 60 on made 0.23 % more triangles on the 37
// CGAL-table files than 0.2 below 63.
// (kWidestWedgeFromDeg is in acute_cut.hpp: the classifier's one-size
// leaves along a cut start there too.)
constexpr double kWidestLegShare = 0.15;

// The leg points A and B move to exactly representable points on their
// edges (a dyadic parameter) by at most this fraction of their distance
// from v: |vA| = |vB| to 0.1 %. A thin wedge needs less: v A B is
// non-obtuse only while |vA| / |vB| stays below 1 / cos(theta) (a mismatch
// d of the legs tilts AB by about d / theta radians against base angles of
// 90 - theta / 2), so each leg may take at most an eighth of that margin,
// which is the smaller bound below about 7 degrees. A 1.07-degree vertex at
// integer coordinates (the engine fuzzer's (0, 255) (4, 40) (65, 40) (189,
// 8) (40, 3) (0, 0)) had its exact leg points 0.0246 apart in length on
// legs of 64.5 (0.038 %, within 0.1 %): v A B obtuse at B by 0.6 degrees,
// and no wedge. With the bound the exact search takes a finer dyadic
// parameter, or, where none is near enough, the point is rounded on or
// outside its edge (below), as at most coordinates.
constexpr double kLegShift = 1e-3;

double length(const Point& p, const Point& q) { return std::hypot(q.x - p.x, q.y - p.y); }

// A directed edge by the bit patterns of its ends.
using EdgeKey = std::array<std::uint64_t, 4>;
EdgeKey edge_key(const Point& p, const Point& q) {
  const geometry::PointKey a = geometry::key_of(p), b = geometry::key_of(q);
  return {a.x, a.y, b.x, b.y};
}

// The acute wedge's strips (acute_wedge.cpp) run parallel to AB, so one
// strip height has to suit both ends of AB: at an end with a short interval
// f0 f1 the leg point must not pass under f1 (the height is below |f0 f1|
// over the tangent of the leg's part of the angle), at an end with a long
// interval the triangle over it must not be obtuse at its apex on the leg
// (the height is above about |f0 f1| / 2). Near 60 degrees, where the
// wedge is about as wide as it is tall, uneven intervals can leave no strip
// at all (stars with holes 1823 of the long property run: 59.96 degrees,
// nine intervals of 0.16 down to 0.04 of AB). Such an AB gets more points:
// a band triangle p q X on an interval is split at the foot F of X into
// p F X and F q X, right-angled at F (within G2's rounding tolerance),
// whose other angles are those of p and q and their complements, and F is
// one more far point of the wedge (1823: 30.3 degrees in the wedge after
// one split). Tried only where the wedge fails on the band's points or
// keeps less than G3's bound (mesh_acute_cuts' min_angle_deg: stars with
// holes 11771, scaled by 1e-6, a cut of 61.9 degrees with twelve intervals
// of 0.035 to 0.18 of AB, where the graded wedge keeps 10.83 degrees and
// one split 32.56; the mesh would be refused either way, so no mesh that
// the engine returned changes), on the kFootSplitTries longest intervals
// whose split keeps that bound, and kept where the smaller of the split's
// and the wedge's smallest angles is largest and above the wedge's before
// the split; where no single split meshes a failed wedge, the longest
// interval is split and the search goes on, up to kMaxFootSplits points.
// The feet fall where the band's apexes are, not in the middle: with a cut
// below 70 degrees instead of 60 the census's trapezoid corner of 68
// degrees (thirteen intervals, 0.03 of AB at one end and 0.17 at the
// other) still had no strip after four splits (the 0.17 became 0.05 and
// 0.12), though two midpoint splits would mesh it. With the shorter legs
// of wide wedges (kWideLegShare) the cut went up to 63 degrees, and with
// kWidestLegShare to 68 (acute_cut.hpp, kCutAcuteBelowDeg).
constexpr std::size_t kFootSplitTries = 8;
constexpr int kMaxFootSplits = 4;

// The band triangles on AB, by their directed edge there: the triangle's
// index in the band and its corner at the edge's first end.
using TrianglesOnCut = std::map<EdgeKey, std::pair<std::size_t, int>>;

TrianglesOnCut triangles_on_cut(const BandResult& band, const std::vector<Point>& ab) {
  std::set<EdgeKey> intervals;
  for (std::size_t i = 0; i + 1 < ab.size(); ++i) {
    intervals.insert(edge_key(ab[i], ab[i + 1]));
    intervals.insert(edge_key(ab[i + 1], ab[i]));
  }
  TrianglesOnCut out;
  for (std::size_t t = 0; t < band.triangles.size(); ++t)
    for (int i = 0; i < 3; ++i) {
      const EdgeKey key = edge_key(band.triangles[t][i], band.triangles[t][(i + 1) % 3]);
      if (intervals.count(key) != 0) out.emplace(key, std::make_pair(t, i));
    }
  return out;
}

struct FootSplit {
  std::size_t triangle = 0;  // the split band triangle
  int side = 0;              // its corner at the interval's first end (in the triangle's order)
  Point foot;
  double min_angle = -1;  // the smaller of the two new triangles' smallest angles
};

// The band triangle on the interval p q of AB, split at the foot of its
// apex; min_angle < 0 if there is none or a new triangle is not nice.
FootSplit foot_split(const BandResult& band, const TrianglesOnCut& on_cut, const Point& p, const Point& q) {
  FootSplit out;
  auto it = on_cut.find(edge_key(p, q));
  if (it == on_cut.end()) it = on_cut.find(edge_key(q, p));
  if (it == on_cut.end()) return out;
  const auto [t, i] = it->second;
  const std::array<Point, 3>& tri = band.triangles[t];
  const Point &u = tri[i], &w = tri[(i + 1) % 3], &x = tri[(i + 2) % 3];
  const detail::SegmentFoot on_uw = detail::closest_on_segment(x, u, w);
  const Point& foot = on_uw.q;
  if (on_uw.t <= 0 || on_uw.t >= 1 || foot == u || foot == w) return out;
  constexpr auto kTolerance = geometry::RightAngles::within_tolerance;
  const double a1 = geometry::nice_min_angle(u, foot, x, -1, kTolerance);
  const double a2 = geometry::nice_min_angle(foot, w, x, -1, kTolerance);
  if (a1 < 0 || a2 < 0) return out;
  return {t, i, foot, std::min(a1, a2)};
}

// The wedge of the cut at v on the band's points `ab`; where it has no
// strip plan or keeps less than min_angle_deg, band triangles on AB are
// split at the feet of their apexes (see kFootSplitTries), and `band` and
// `ab` keep the splits made.
AcuteWedge wedge_with_foot_splits(const Point& v, std::vector<Point>& ab, BandResult& band,
                                  double min_angle_deg) {
  AcuteWedge wedge = acute_vertex_wedge(v, ab);
  if (wedge.min_angle_off_apex >= min_angle_deg) return wedge;
  TrianglesOnCut on_cut = triangles_on_cut(band, ab);
  for (int round = 0; round < kMaxFootSplits && wedge.min_angle_off_apex < min_angle_deg; ++round) {
    std::vector<std::size_t> order(ab.size() - 1);
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
      return length(ab[i], ab[i + 1]) > length(ab[j], ab[j + 1]);
    });
    // A split must do better than the wedge has (-1 where it failed).
    FootSplit best, longest;
    best.min_angle = wedge.min_angle_off_apex;
    bool improved = false;
    std::size_t best_at = 0, longest_at = 0, tried = 0;
    for (const std::size_t i : order) {
      if (tried == kFootSplitTries) break;
      FootSplit split = foot_split(band, on_cut, ab[i], ab[i + 1]);
      if (split.min_angle < min_angle_deg) continue;  // e.g. a half of an earlier split
      ++tried;
      if (longest.min_angle < 0) {
        longest = split;
        longest_at = i;
      }
      std::vector<Point> trial(ab);
      trial.insert(trial.begin() + static_cast<std::ptrdiff_t>(i + 1), split.foot);
      AcuteWedge trial_wedge = acute_vertex_wedge(v, trial);
      if (trial_wedge.min_angle_off_apex < 0) continue;
      split.min_angle = std::min(split.min_angle, trial_wedge.min_angle_off_apex);
      if (split.min_angle > best.min_angle) {
        best = split;
        best_at = i;
        wedge = std::move(trial_wedge);
        improved = true;
      }
    }
    // A weak wedge that no split improves stays (the mesh is refused);
    // where none meshes a failed wedge, split the longest interval and go on.
    if (!improved) {
      if (wedge.min_angle_off_apex >= 0) break;
      best = longest;
      best_at = longest_at;
    }
    if (best.min_angle < 0) break;
    const std::array<Point, 3> t = band.triangles[best.triangle];
    const Point &u = t[best.side], &w = t[(best.side + 1) % 3], &x = t[(best.side + 2) % 3];
    on_cut.erase(edge_key(u, w));
    band.triangles[best.triangle] = {u, best.foot, x};
    on_cut.emplace(edge_key(u, best.foot), std::make_pair(best.triangle, 0));
    on_cut.emplace(edge_key(best.foot, w), std::make_pair(band.triangles.size(), 0));
    band.triangles.push_back({best.foot, w, x});
    ab.insert(ab.begin() + static_cast<std::ptrdiff_t>(best_at + 1), best.foot);
  }
  return wedge;
}

}  // namespace

std::vector<AcuteCut> plan_acute_cuts(const detail::Boundary& b, double below_deg) {
  std::vector<AcuteCut> cuts;
  for (std::uint32_t v = 0; v < b.vertices.size(); ++v) {
    const double theta = b.interior_angle_deg(v);
    if (!(theta < below_deg)) continue;
    const std::uint32_t in = b.prev_edge[v], out = b.next_edge[v];
    const Point& p = b.vertices[v];
    const Point& prev = b.vertices[b.edges[in].a];
    const Point& next = b.vertices[b.edges[out].b];
    // Clearance: the nearest edge that does not end at v. Linear in the
    // number of edges per acute vertex (sizing only, floating point).
    double clear2 = std::numeric_limits<double>::infinity();
    for (std::uint32_t e = 0; e < b.edges.size(); ++e) {
      if (b.edges[e].a == v || b.edges[e].b == v) continue;
      clear2 = std::min(
          clear2, detail::squared_distance_to_segment(p, b.vertices[b.edges[e].a], b.vertices[b.edges[e].b]));
    }
    const double len_in = length(p, prev), len_out = length(p, next);
    const double share = theta >= kWidestWedgeFromDeg ? kWidestLegShare
                         : theta >= kWideWedgeFromDeg ? kWideLegShare
                                                      : kLegShare;
    const double s = std::min({share * len_in, share * len_out, kClearShare * std::sqrt(clear2)});
    // Exactly on the edges where the coordinates allow: a dyadic parameter
    // within a fraction kLegShift of the wanted one, or, for thin wedges,
    // of an eighth of the margin that keeps v A B non-obtuse, whichever is
    // smaller (kLegShift).
    const double max_shift = std::min(kLegShift, (1 / std::cos(theta * (std::numbers::pi / 180)) - 1) / 8);
    const double t_in = s / len_in, t_out = s / len_out;
    AcuteCut cut;
    cut.vertex = v;
    cut.v = p;
    cut.theta_deg = theta;
    cut.a = geometry::point_on_segment(p, prev, t_in, max_shift * t_in).p;
    cut.b = geometry::point_on_segment(p, next, t_out, max_shift * t_out).p;
    // A rounded A or B goes on or just outside its edge (the domain is on
    // the left of every ring edge), so that the angle at v is not below the
    // input angle (geometry::round_to_side).
    cut.a = geometry::round_to_side(cut.a, prev, p, -1, 2 * geometry::largest_ulp(prev, p));
    cut.b = geometry::round_to_side(cut.b, p, next, -1, 2 * geometry::largest_ulp(p, next));
    cuts.push_back(cut);
  }
  return cuts;
}

ReducedDomain cut_acute_vertices(const detail::ValidDomain& vd, const std::vector<AcuteCut>& cuts) {
  ReducedDomain out;
  out.domain = vd;
  detail::ValidDomain& d = out.domain;
  for (const AcuteCut& cut : cuts) {
    const std::uint32_t v = cut.vertex;
    // v's ring and its position there.
    std::size_t ring = d.rings.size(), pos = 0;
    for (std::size_t q = 0; q < d.rings.size() && ring == d.rings.size(); ++q) {
      const auto& vs = d.rings[q].vertices;
      const auto it = std::find(vs.begin(), vs.end(), v);
      if (it == vs.end()) continue;
      ring = q;
      pos = static_cast<std::size_t>(it - vs.begin());
    }
    if (ring == d.rings.size())
      throw MeshingError("internal: acute vertex " + std::to_string(v) + " at " +
                             geometry::format_point(cut.v) + " is on no ring",
                         cut.v);
    detail::Ring& r = d.rings[ring];
    const std::size_t n = r.vertices.size();
    const std::uint32_t seg_in = r.segments[(pos + n - 1) % n], seg_out = r.segments[pos];
    const auto b_index = static_cast<std::uint32_t>(d.points.size());
    d.points[v] = cut.a;
    d.points.push_back(cut.b);
    d.original_index.push_back(vd.original_index.empty() ? v : vd.original_index[v]);
    d.segments[seg_out].a = b_index;
    const auto ab = static_cast<std::uint32_t>(d.segments.size());
    d.segments.push_back(Segment{v, b_index, 0});
    // Ring edge k runs from vertices[k] to vertices[k + 1] on segments[k]:
    // ... prev -> A (seg_in), A -> B (ab), B -> next (seg_out) ...
    r.vertices.insert(r.vertices.begin() + static_cast<std::ptrdiff_t>(pos + 1), b_index);
    r.segments.insert(r.segments.begin() + static_cast<std::ptrdiff_t>(pos), ab);
    out.cut_segment.push_back(ab);
    out.in_segment.push_back(seg_in);
    out.out_segment.push_back(seg_out);
  }
  return out;
}

BandResult mesh_acute_cuts(const ReducedDomain& reduced, const detail::Boundary& rb,
                           const std::vector<AcuteCut>& cuts, std::vector<BandResult>& bands,
                           double min_angle_deg) {
  BandResult out;
  if (cuts.empty()) return out;
  const std::size_t num_segments = reduced.domain.segments.size();
  std::vector<int> cut_of_segment(num_segments, -1);
  for (std::size_t k = 0; k < cuts.size(); ++k) cut_of_segment[reduced.cut_segment[k]] = static_cast<int>(k);
  std::vector<std::uint32_t> edge_of_segment(num_segments, 0);
  for (std::uint32_t e = 0; e < rb.edges.size(); ++e) edge_of_segment[rb.edges[e].segment] = e;

  // The points the reduced mesh put on each AB; those pieces leave the
  // bands (AB is inside the input domain). Which band put them there: the
  // band whose triangles a foot split changes.
  std::vector<std::vector<Point>> on_ab(cuts.size());
  std::vector<std::size_t> band_of_cut(cuts.size(), 0);
  for (std::size_t bi = 0; bi < bands.size(); ++bi) {
    auto& pieces = bands[bi].ring_pieces;
    const auto keep =
        std::stable_partition(pieces.begin(), pieces.end(), [&](const BandResult::RingPiece& piece) {
          const int k = cut_of_segment[rb.edges[piece.edge].segment];
          if (k < 0) return true;
          on_ab[static_cast<std::size_t>(k)].push_back(piece.a);
          on_ab[static_cast<std::size_t>(k)].push_back(piece.b);
          band_of_cut[static_cast<std::size_t>(k)] = bi;
          return false;
        });
    pieces.erase(keep, pieces.end());
  }

  for (std::size_t k = 0; k < cuts.size(); ++k) {
    const AcuteCut& cut = cuts[k];
    // In order from A to B, each point once.
    std::vector<Point>& ab = on_ab[k];
    const auto along = [&](const Point& p) { return detail::foot_parameter(p, cut.a, cut.b); };
    std::sort(ab.begin(), ab.end(), [&](const Point& p, const Point& q) { return along(p) < along(q); });
    ab.erase(std::unique(ab.begin(), ab.end()), ab.end());
    if (ab.size() < 2 || !(ab.front() == cut.a) || !(ab.back() == cut.b))
      throw MeshingError("internal: the band's points on the cut A B of the acute vertex at " +
                             geometry::format_point(cut.v) + " do not run from A to B",
                         cut.v);
    const AcuteWedge wedge = wedge_with_foot_splits(cut.v, ab, bands[band_of_cut[k]], min_angle_deg);
    if (wedge.min_angle_off_apex < 0)
      throw detail::NoTriangulation("could not mesh the cut v A B of the acute vertex at " +
                                        geometry::format_point(cut.v) + " (interior angle " +
                                        std::to_string(cut.theta_deg) + " degrees, " +
                                        std::to_string(ab.size() - 1) + " intervals on A B)",
                                    cut.v);
    // The wedge's edges that no other wedge triangle shares and that are
    // not on AB lie on the legs: the ring pieces of the input edges there.
    // Oriented as in their (counter-clockwise) triangle, the domain on the
    // left, as every ring piece.
    std::set<EdgeKey> directed, on_cut;
    for (const auto& t : wedge.triangles)
      for (int q = 0; q < 3; ++q) directed.insert(edge_key(t[q], t[(q + 1) % 3]));
    for (std::size_t i = 0; i + 1 < ab.size(); ++i) {
      on_cut.insert(edge_key(ab[i], ab[i + 1]));
      on_cut.insert(edge_key(ab[i + 1], ab[i]));
    }
    // Which leg: the smaller sine of the angle to vA or vB (floating point;
    // a leg point is on its leg up to rounding, at angle theta from the other).
    const auto sine_to = [&](const Point& p, const Point& end) {
      const double ux = end.x - cut.v.x, uy = end.y - cut.v.y, wx = p.x - cut.v.x, wy = p.y - cut.v.y;
      return std::fabs(ux * wy - uy * wx) / (std::hypot(ux, uy) * std::hypot(wx, wy));
    };
    for (const auto& t : wedge.triangles) {
      out.triangles.push_back(t);
      for (int q = 0; q < 3; ++q) {
        const Point& p = t[q];
        const Point& r = t[(q + 1) % 3];
        if (directed.count(edge_key(r, p)) != 0 || on_cut.count(edge_key(p, r)) != 0) continue;
        const Point probe = p == cut.v ? r : p;
        const bool in_leg = sine_to(probe, cut.a) < sine_to(probe, cut.b);
        out.ring_pieces.push_back(
            {p, r, edge_of_segment[in_leg ? reduced.in_segment[k] : reduced.out_segment[k]]});
      }
    }
  }
  return out;
}

}  // namespace nicemesh::regions
