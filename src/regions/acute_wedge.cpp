#include "regions/acute_wedge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/predicates.hpp"
#include "geometry/segment_point.hpp"
#include "geometry/triangle_quality.hpp"

namespace nicemesh::regions {
namespace {

constexpr double kInfeasible = std::numeric_limits<double>::infinity();

// Largest parameter shifts along a leg when looking for an exactly
// representable point, tried in turn: 2^-34 of the leg is far below the
// planning margin; the larger ones (for long legs in coordinates with many
// bits: a point a + t (b - a) with t = k / 2^s needs about s more bits than
// the coordinates) move the point visibly and rely on the exact test.
constexpr double kLegShifts[] = {0x1p-34, 0x1p-30, 0x1p-26, 0x1p-22};

// Planning keeps every right angle this far (relative to the strip height)
// from being obtuse, so that the rounding of the final doubles (and the leg
// shift above) cannot tip it over; the exact test decides in the end.
constexpr double kMargin = 1e-7;

// Wedges whose nested strips keep less than this (degrees) are also tried
// as graded wedges (graded_wedge), and the better of the two is kept. The
// nested strips keep 34 degrees or more on the census's even spacings
// (AcuteWedgeCensus.WorstAnglesOverAngleAndSpacing), so those are as
// before; in the general census the graded wedges take the 2:1 edge row of
// theta 30-45 from 23.50 to 26.61 degrees (a trapezoid's cut corner), the
// others do not move.
constexpr double kGradedBelowDeg = 30;

// The legs in the frame: the left one is x = -left y, the right one
// x = right y (the tangents of the two parts of the angle at v on either
// side of its foot on AB; equal for an exactly isosceles cut).
struct Legs {
  double left = 0, right = 0;
};

// world = origin + x ex + y ey, a rotation (right-handed: ex x ey = +1).
struct Frame {
  Point origin, ex, ey;
  Point to_world(double x, double y) const {
    return {origin.x + x * ex.x + y * ey.x, origin.y + x * ex.y + y * ey.y};
  }
};

// Largest cotangent among the angles of the triangle with base [b0, b1] on
// one line and apex with foot a on a parallel line at distance h; kInfeasible
// if it is obtuse (or within the margin of it). With p, q the distances of
// the foot to the base ends, the base angles have cotangents p/h and q/h and
// the apex angle (h^2 - p q) / (h (p + q)); the smallest angle has the
// largest cotangent since all lie in (0, 90].
double strip_triangle_cot(double b0, double b1, double a, double h) {
  const double p = a - b0, q = b1 - a;
  if (p < kMargin * h || q < kMargin * h) return kInfeasible;
  const double apex = h * h - p * q;
  if (apex < kMargin * h * h) return kInfeasible;
  return std::max({p / h, q / h, apex / (h * (p + q))});
}

struct StripPlan {
  double h = 0;
  std::vector<double> near;  // local x of the near points; the ends on the legs
  double cot = kInfeasible;
};

// A second family of near lines: the same blends, each interior near
// point then moved into the middle of its far interval, at least this
// fraction of the interval from either end. With uneven far intervals (the
// band puts 8:1 spacings on A B where cell sizes change along the cut) no
// single blend fits both ends: the midpoints leave the long end interval
// half a far interval longer at every strip (poly2tri stalactite.dat's
// 30-degree vertex: 28.8 -> 33.4 -> 38.1, 18.96 degrees), the uniform
// spread puts near points outside their far intervals. Clamping the blend
// into each interval keeps it as even as the far line allows (25.43).
constexpr double kNearClamp = 0.2;

// Near point k of the n points of a near line from left to right (its
// ends, on the legs): interior ones a blend of the uniform spread and the
// far intervals' midpoints, clamped into the middle of their far interval
// if clamp > 0 (kNearClamp).
double blended_near_point(const std::vector<double>& far, double left, double right, double blend,
                          double clamp, std::size_t k) {
  const std::size_t n = far.size() - 1;
  if (k == 0) return left;
  if (k == n - 1) return right;
  const double uniform = left + (right - left) * static_cast<double>(k) / static_cast<double>(n - 1);
  const double midpoint = 0.5 * (far[k] + far[k + 1]);
  const double x = (1 - blend) * uniform + blend * midpoint;
  if (clamp <= 0) return x;
  const double l = far[k + 1] - far[k];
  return std::clamp(x, far[k] + clamp * l, far[k + 1] - clamp * l);
}

// The near points for height h: ends on the legs, the others by
// blended_near_point.
void place_near(const std::vector<double>& far, double y_far, const Legs& legs, double h, double blend,
                double clamp, std::vector<double>& near) {
  const std::size_t n = far.size() - 1;
  near.resize(n);
  const double y_near = y_far - h;
  const double left = -y_near * legs.left, right = y_near * legs.right;
  for (std::size_t k = 0; k < n; ++k) near[k] = blended_near_point(far, left, right, blend, clamp, k);
}

// Largest cotangent over the strip between the far line and place_near's
// line at distance h, triangulated by the strip rule, point by point and
// stopped as soon as a triangle reaches `cap`: the exact value where it is
// below cap, else some value >= cap. The searches below only compare a
// strip with the best one so far, and most candidates lose within their
// first triangles (a wedge of 223 intervals, the fuzzer's cut with its
// leaves made even: 90 % of its time went into the full evaluations).
double blended_strip_cot(const std::vector<double>& far, double y_far, const Legs& legs, double h,
                         double blend, double clamp, double cap) {
  const std::size_t n = far.size() - 1;
  const double y_near = y_far - h;
  const double left = -y_near * legs.left, right = y_near * legs.right;
  // The right end first: the end triangles, whose near points are fixed on
  // the legs, are most often the worst, and the left end comes first below.
  // (n >= 2: the callers' far lines have two intervals or more.)
  const double before_end = blended_near_point(far, left, right, blend, clamp, n - 2);
  double worst = std::max(strip_triangle_cot(far[n - 1], far[n], right, h),
                          strip_triangle_cot(before_end, right, far[n - 1], h));
  if (worst >= cap) return worst;
  double previous = 0;
  for (std::size_t k = 0; k + 1 < n; ++k) {  // the rest, left to right
    const double t = blended_near_point(far, left, right, blend, clamp, k);
    worst = std::max(worst, strip_triangle_cot(far[k], far[k + 1], t, h));
    if (k > 0) worst = std::max(worst, strip_triangle_cot(previous, t, far[k], h));
    if (worst >= cap) return worst;
    previous = t;
  }
  return worst;
}

// The grid of heights below the far line: a geometric range of the far
// spacing plus the critical height (slightly lowered) beyond which t_0 passes
// under f_1 (or t_n-1 under f_n-1) and the end triangle turns obtuse.
std::vector<double> strip_heights(const std::vector<double>& far, double y_far, const Legs& legs, int count) {
  const std::size_t n = far.size() - 1;
  const double spacing = (far[n] - far[0]) / static_cast<double>(n);
  const double h_critical =
      std::min({y_far, (far[1] - far[0]) / legs.left, (far[n] - far[n - 1]) / legs.right});
  std::vector<double> heights;
  for (int i = 0; i < count; ++i) {
    const double h = spacing * 0.1 * std::pow(60.0, static_cast<double>(i) / (count - 1));
    if (h < h_critical) heights.push_back(h);
  }
  for (const double below : {1e-2, 1e-3, 1e-5}) heights.push_back(h_critical * (1 - below));
  return heights;
}

// The blend slots of a strip over far intervals (far.size() - 1 of them):
// blend_count unclamped, then as many clamped; one, unclamped, over at most
// two intervals (no interior near points: the blend does not matter).
int blend_slots(const std::vector<double>& far, int blend_count) {
  return far.size() - 1 <= 2 ? 1 : 2 * blend_count;
}

// Calls visit(slot, h, blend, clamp) for every blended trial strip (the
// heights of strip_heights times the blend slots) until it returns false.
template <class Visit>
void for_each_blended_trial(const std::vector<double>& far, double y_far, const Legs& legs, int height_count,
                            int blend_count, Visit visit) {
  const int slots = blend_slots(far, blend_count);
  if (slots == 1) blend_count = 1;
  for (const double h : strip_heights(far, y_far, legs, height_count))
    for (int slot = 0; slot < slots; ++slot) {
      const int b = slot % blend_count;
      const double blend = blend_count == 1 ? 0.0 : static_cast<double>(b) / (blend_count - 1);
      if (!visit(static_cast<std::size_t>(slot), h, blend, slot < blend_count ? 0.0 : kNearClamp)) return;
    }
}

// The best feasible strip for each blend, unclamped and clamped (different
// blends leave different near lines, which is what the next strip sees),
// best first.
std::vector<StripPlan> strips_per_blend(const std::vector<double>& far, double y_far, const Legs& legs,
                                        int height_count, int blend_count) {
  std::vector<StripPlan> best(static_cast<std::size_t>(blend_slots(far, blend_count)));
  for_each_blended_trial(far, y_far, legs, height_count, blend_count,
                         [&](std::size_t slot_index, double h, double blend, double clamp) {
                           StripPlan& slot = best[slot_index];
                           const double cot = blended_strip_cot(far, y_far, legs, h, blend, clamp, slot.cot);
                           if (cot < slot.cot) {
                             slot.cot = cot;
                             slot.h = h;
                             place_near(far, y_far, legs, h, blend, clamp, slot.near);
                           }
                           return true;
                         });
  std::erase_if(best, [](const StripPlan& p) { return p.cot == kInfeasible; });
  std::sort(best.begin(), best.end(), [](const StripPlan& a, const StripPlan& b) { return a.cot < b.cot; });
  return best;
}

// The smallest cotangent of strips_per_blend's plans, or, once one is at
// most `enough`, some cotangent <= enough (the caller takes the larger of
// this and `enough`); kInfeasible if no strip is feasible.
double best_strip_cot(const std::vector<double>& far, double y_far, const Legs& legs, int height_count,
                      int blend_count, double enough) {
  double best = kInfeasible;
  for_each_blended_trial(far, y_far, legs, height_count, blend_count,
                         [&](std::size_t, double h, double blend, double clamp) {
                           best = std::min(best, blended_strip_cot(far, y_far, legs, h, blend, clamp, best));
                           return best > enough;
                         });
  return best;
}

// The worst cotangent of the remaining strips below the far line when each
// next one is chosen looking `depth` strips ahead (coarse grids); 0 when
// only the apex triangle is left (its angles off the apex are >= 45). At
// depth 0 the next strip alone, and only as far as it is above `enough`
// (the result is exact where it exceeds enough, else some value <= enough).
double remaining_cot(const std::vector<double>& far, double y_far, const Legs& legs, int depth,
                     double enough = 0) {
  if (far.size() <= 2) return 0;
  if (depth == 0) return best_strip_cot(far, y_far, legs, 16, 6, enough);
  double best = kInfeasible;
  for (const StripPlan& plan : strips_per_blend(far, y_far, legs, 16, 6)) {
    if (plan.cot >= best) break;  // sorted: no later plan can do better
    best = std::min(best, std::max(plan.cot, remaining_cot(plan.near, y_far - plan.h, legs, depth - 1)));
  }
  return best;
}

// Feasible strips below the far line, best first by their own worst angle
// and that of the strips they leave to the next steps (greedy choice alone
// lets uneven end gaps grow from strip to strip).
std::vector<StripPlan> candidate_strips(const std::vector<double>& far, double y_far, const Legs& legs) {
  constexpr int kLookahead = 1;
  std::vector<StripPlan> plans = strips_per_blend(far, y_far, legs, 48, 11);
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < plans.size(); ++i) {
    const double ahead = remaining_cot(plans[i].near, y_far - plans[i].h, legs, kLookahead - 1, plans[i].cot);
    order.emplace_back(std::max(plans[i].cot, ahead), i);
  }
  std::sort(order.begin(), order.end());
  std::vector<StripPlan> sorted;
  for (const auto& [score, i] : order) sorted.push_back(plans[i]);
  return sorted;
}

// The chain plans: for each height, the interior near points that make the
// strip's worst angle largest, found by dynamic programming along the strip.
// The strip rule couples only neighbours: each triangle has one or two near
// points, and two only if they are consecutive (t_k is the apex over [f_k,
// f_k+1] and a base end under f_k and under f_k+1), so the best worst
// cotangent left of t_k is a function of t_k alone, built from that of t_k-1
// (a shortest-path recursion over the strip). Each interior t_k takes one of
// kChainSamples evenly spread positions inside its far interval. The blends
// above fix the shape of the near line in advance (uniform, midpoints,
// clamped) and can miss every feasible line: with uneven far intervals a
// strip exists only where each t_k sits near one end of its interval, and
// which end alternates with the gaps (the star-with-holes domains 1094, 1736,
// 2046 and 2060 of the long property run, angles 50-60 degrees with 4 to 15
// intervals, had no blended strip that passed). These plans come after the
// blended ones, so a wedge that the blends could mesh is meshed as before
// (and the census, which the blends pass, does not see them).
constexpr int kChainSamples = 64;
// Wedges and strips of more than kBoundedFrom intervals get smaller
// searches (here and in the graded wedges below), so that their work does
// not grow as n^3: a chain strip of k intervals costs k times the samples
// squared per height, and the nested strips take up to n strips of
// n, n - 1, ... intervals (each with chain plans where the blends fail).
// Every case of the wedge censuses has at most 10 intervals, and so does
// every wedge of the 37 CGAL-table files but two (15 and 22 intervals).
// Beyond, a chain strip takes kChainSampleBudget / k samples per interval
// (at least kMinChainSamples): on a 5-vertex domain the engine fuzzer
// found (fuzz/, a wedge of 55 intervals) the chain plans took 3.3 s of
// the graded search's 3.4; the whole run 2.1 -> 0.57 s with the bound (the
// wedge 21.06 -> 21.04 degrees).
constexpr std::size_t kBoundedFrom = 10;
constexpr int kChainSampleBudget = 640;  // samples x intervals
constexpr int kMinChainSamples = 16;

// A search size for n intervals: `full` up to kBoundedFrom, beyond it
// budget / n, but at least `minimum` (the chain and tilted strips'
// samples, the graded wedge's tries).
int bounded_size(std::size_t n, int full, int budget, int minimum) {
  if (n <= kBoundedFrom) return full;
  return std::max(minimum, budget / static_cast<int>(n));
}

// The near points of a strip's dynamic program (chain_strip,
// tilted_strip), read back from its pointers: from[k][i] is t_k-1's sample
// where t_k takes sample i, and the last near point has one sample.
template <class Position, class NearPoint>
void walk_back(const std::vector<std::vector<int>>& from, const Position& position,
               std::vector<NearPoint>& near) {
  const std::size_t n = from.size();
  near.resize(n);
  int i = 0;
  for (std::size_t k = n - 1;; --k) {
    near[k] = position(k, i);
    if (k == 0) break;
    i = from[k][static_cast<std::size_t>(i)];
  }
}

StripPlan chain_strip(const std::vector<double>& far, double y_far, const Legs& legs, double h) {
  const std::size_t n = far.size() - 1;
  const int per_interval = bounded_size(n, kChainSamples, kChainSampleBudget, kMinChainSamples);
  const double y_near = y_far - h;
  const auto position = [&](std::size_t k, int i) {
    if (k == 0) return -y_near * legs.left;
    if (k == n - 1) return y_near * legs.right;
    return far[k] + (far[k + 1] - far[k]) * (i + 0.5) / per_interval;
  };
  const auto samples = [&](std::size_t k) { return k == 0 || k == n - 1 ? 1 : per_interval; };
  // worst[i]: the best worst cotangent of the triangles left of t_k at its
  // i-th position (those over [f_j, f_j+1] for j <= k and under f_j for
  // j <= k); from[k][i]: t_k-1's position there.
  std::vector<double> worst{strip_triangle_cot(far[0], far[1], position(0, 0), h)}, next;
  std::vector<std::vector<int>> from(n);
  for (std::size_t k = 1; k < n; ++k) {
    next.assign(static_cast<std::size_t>(samples(k)), kInfeasible);
    from[k].assign(next.size(), -1);
    for (int i = 0; i < samples(k); ++i) {
      const double t = position(k, i);
      const double own = strip_triangle_cot(far[k], far[k + 1], t, h);
      if (own == kInfeasible) continue;
      for (int j = 0; j < samples(k - 1); ++j) {
        if (worst[static_cast<std::size_t>(j)] == kInfeasible) continue;
        const double c = std::max(
            {own, worst[static_cast<std::size_t>(j)], strip_triangle_cot(position(k - 1, j), t, far[k], h)});
        if (c < next[static_cast<std::size_t>(i)]) {
          next[static_cast<std::size_t>(i)] = c;
          from[k][static_cast<std::size_t>(i)] = j;
        }
      }
    }
    worst.swap(next);
  }
  StripPlan plan;
  plan.cot = worst[0];
  if (plan.cot == kInfeasible) return plan;
  plan.h = h;
  walk_back(from, position, plan.near);
  return plan;
}

// The feasible chain plans over the height grid, best first.
std::vector<StripPlan> chain_strips(const std::vector<double>& far, double y_far, const Legs& legs) {
  std::vector<StripPlan> plans;
  for (const double h : strip_heights(far, y_far, legs, 48)) {
    StripPlan plan = chain_strip(far, y_far, legs, h);
    if (plan.cot != kInfeasible) plans.push_back(std::move(plan));
  }
  std::sort(plans.begin(), plans.end(), [](const StripPlan& a, const StripPlan& b) { return a.cot < b.cot; });
  return plans;
}

double dot(const Point& a, const Point& b) { return a.x * b.x + a.y * b.y; }
Point minus(const Point& a, const Point& b) { return {a.x - b.x, a.y - b.y}; }

double min_angle_except(const std::array<Point, 3>& t, const Point& apex) {
  double worst = 180;
  for (int i = 0; i < 3; ++i) {
    if (t[i] == apex) continue;
    worst = std::min(worst, geometry::angle_deg(t[i], t[(i + 1) % 3], t[(i + 2) % 3]));
  }
  return worst;
}

// The wedge in its frame (see the header): AB's points as they come from
// left to right (far_world), their x (far), the ends A and B as left_end and
// right_end with their heights, and the legs' slopes.
struct WedgeFrame {
  Frame frame;
  std::vector<Point> far_world;
  std::vector<double> far;
  Point left_end, right_end;
  double left_height = 0, right_height = 0, height = 0;
  Legs legs;
  Point to_frame(const Point& p) const {
    const Point d = minus(p, frame.origin);
    return {dot(d, frame.ex), dot(d, frame.ey)};
  }
};

// The frame of the wedge v, ab; false if it is not a proper acute wedge
// with its points in order along AB.
bool wedge_frame(const Point& v, const std::vector<Point>& ab, WedgeFrame& wf) {
  if (ab.size() < 2) return false;
  // A proper acute wedge (exact): v off AB and the angle at v below 90.
  if (geometry::orient2d(v, ab.front(), ab.back()) == 0 ||
      geometry::dot_sign(v, ab.front(), ab.back()) <= 0) {
    return false;
  }
  // The frame: v at the origin, AB horizontal above it, so that the strips
  // lie between lines parallel to AB (up to the rounding of the points on
  // it) and the far line runs from left (x < 0) to right.
  wf.far_world = ab;
  Point ex = minus(ab.back(), ab.front());
  const double base = std::hypot(ex.x, ex.y);
  ex = {ex.x / base, ex.y / base};
  if (geometry::orient2d(ab.front(), ab.back(), v) > 0) {  // v on the left of A -> B: go from B to A
    std::reverse(wf.far_world.begin(), wf.far_world.end());
    ex = {-ex.x, -ex.y};
  }
  wf.frame = Frame{v, ex, {-ex.y, ex.x}};
  wf.far.resize(wf.far_world.size());
  for (std::size_t k = 0; k < wf.far.size(); ++k) {
    wf.far[k] = dot(minus(wf.far_world[k], v), wf.frame.ex);
    if (k > 0 && !(wf.far[k] > wf.far[k - 1])) return false;  // not in order along AB
  }
  wf.left_end = wf.far_world.front();
  wf.right_end = wf.far_world.back();
  wf.left_height = dot(minus(wf.left_end, v), wf.frame.ey);
  wf.right_height = dot(minus(wf.right_end, v), wf.frame.ey);
  wf.height = 0.5 * (wf.left_height + wf.right_height);
  wf.legs = Legs{-wf.far.front() / wf.height, wf.far.back() / wf.height};
  // Strips need the foot of v strictly inside AB (it is, for a cut near
  // isosceles); a single interval is the triangle v A B itself.
  return wf.far.size() <= 2 || (wf.legs.left > 0 && wf.legs.right > 0);
}

// The strip between the far and near lines (world points, n + 1 and n), by
// the strip rule, counter-clockwise.
void strip_triangles(const std::vector<Point>& far_world, const std::vector<Point>& near_world,
                     std::vector<std::array<Point, 3>>& strip) {
  const std::size_t n = near_world.size();
  strip.clear();
  for (std::size_t k = 0; k < n; ++k) strip.push_back({far_world[k + 1], far_world[k], near_world[k]});
  for (std::size_t k = 0; k + 1 < n; ++k)
    strip.push_back({near_world[k], near_world[k + 1], far_world[k + 1]});
}

bool all_nice(const std::vector<std::array<Point, 3>>& triangles) {
  return std::all_of(triangles.begin(), triangles.end(),
                     [](const std::array<Point, 3>& t) { return geometry::nice_triangle(t[0], t[1], t[2]); });
}

// The near line's leg points at parameters tl and tr along v -> left_end
// and v -> right_end (geometry::point_on_segment with the given shift).
// When they are the apex triangle's base (two intervals left) they go on or
// outside their legs, so that its angle at v is not below the input angle.
// Returns whether both are exactly on the legs.
bool place_leg_points(const Point& v, const WedgeFrame& wf, double tl, double tr, double shift,
                      std::vector<Point>& near_world) {
  const std::size_t n = near_world.size();
  const auto on_left = geometry::point_on_segment(v, wf.left_end, tl, shift);
  const auto on_right = geometry::point_on_segment(v, wf.right_end, tr, shift);
  near_world[0] = on_left.p;
  near_world[n - 1] = on_right.p;
  if (n == 2) {
    near_world[0] = geometry::round_to_side(near_world[0], v, wf.left_end,
                                            -geometry::orient2d(v, wf.left_end, wf.right_end),
                                            2 * geometry::largest_ulp(v, wf.left_end));
    near_world[1] = geometry::round_to_side(near_world[1], v, wf.right_end,
                                            -geometry::orient2d(v, wf.right_end, wf.left_end),
                                            2 * geometry::largest_ulp(v, wf.right_end));
  }
  return on_left.exact && on_right.exact;
}

// One try at a strip: the near line's leg points at parameters tl and tr
// (place_leg_points; near_world's interior points already set), the strip
// below far_world, and its exact test. False if the strip is not nice, or
// if exact leg points are wanted and these are not; legs_exact tells which.
bool try_strip(const Point& v, const WedgeFrame& wf, const std::vector<Point>& far_world, double tl,
               double tr, double shift, bool want_exact, std::vector<Point>& near_world,
               std::vector<std::array<Point, 3>>& strip, bool& legs_exact) {
  legs_exact = place_leg_points(v, wf, tl, tr, shift, near_world);
  if (want_exact && !legs_exact) return false;
  strip_triangles(far_world, near_world, strip);
  return all_nice(strip);
}

void finish(const Point& v, AcuteWedge& out) {
  out.min_angle_off_apex = 180;
  for (const auto& t : out.triangles)
    out.min_angle_off_apex = std::min(out.min_angle_off_apex, min_angle_except(t, v));
}

// Nested strips between lines parallel to AB (the header).
AcuteWedge nested_strips(const Point& v, const std::vector<Point>& ab) {
  AcuteWedge failed;
  failed.exact_on_legs = false;
  WedgeFrame wf;
  if (!wedge_frame(v, ab, wf)) return failed;
  const Frame& frame = wf.frame;
  const Legs& legs = wf.legs;
  std::vector<double> far = wf.far;
  std::vector<Point> far_world = wf.far_world;
  double y_far = wf.height;

  AcuteWedge out;
  std::vector<Point> near_world;
  std::vector<std::array<Point, 3>> strip;
  bool chained = false;
  while (far.size() > 2) {
    const std::size_t n = far.size() - 1;
    std::vector<StripPlan> plans;
    // Realizes a plan with the leg points found with the given shift; true
    // if every strip triangle is nice on the final doubles (and, when asked,
    // both leg points are exactly on the legs).
    bool legs_exact = false;
    const auto realize = [&](const StripPlan& plan, double shift, bool want_exact) {
      const double y_near = y_far - plan.h;
      near_world.assign(n, Point{});
      for (std::size_t k = 1; k + 1 < n; ++k) near_world[k] = frame.to_world(plan.near[k], y_near);
      return try_strip(v, wf, far_world, y_near / wf.left_height, y_near / wf.right_height, shift, want_exact,
                       near_world, strip, legs_exact);
    };
    // The first plan of the list that passes, exact leg points first (a
    // point off the input segment is a defect the checker has to tolerate),
    // then rounded ones; the strip and leg points are left as realized.
    const auto first_passing = [&](const std::vector<StripPlan>& list) -> const StripPlan* {
      for (const StripPlan& plan : list)
        for (const double shift : kLegShifts)
          if (realize(plan, shift, true)) return &plan;
      for (const StripPlan& plan : list)
        if (realize(plan, kLegShifts[0], false)) return &plan;
      return nullptr;
    };
    // The blended plans first; where none passes, the chain plans, which
    // then go first for the rest of the wedge (the blends' near lines lead
    // back into the uneven spacing that stopped them: 21.7 instead of 24.9
    // degrees on the 15 intervals of AcuteWedge.BandPointsThatNoBlendFits).
    const StripPlan* chosen = nullptr;
    for (int attempt = 0; attempt < 2 && !chosen; ++attempt) {
      const bool chain = (attempt == 0) == chained;
      plans = chain ? chain_strips(far, y_far, legs) : candidate_strips(far, y_far, legs);
      chosen = first_passing(plans);
      chained = chained || (chain && chosen);
    }
    if (!chosen) return failed;
    out.exact_on_legs = out.exact_on_legs && legs_exact;
    out.triangles.insert(out.triangles.end(), strip.begin(), strip.end());
    y_far -= chosen->h;
    far = chosen->near;
    far_world.swap(near_world);
  }
  // The apex triangle keeps the input angle whole.
  const std::array<Point, 3> apex{v, far_world[1], far_world[0]};
  if (!geometry::nice_triangle(apex[0], apex[1], apex[2])) return failed;
  out.triangles.push_back(apex);
  finish(v, out);
  return out;
}

// Graded wedges. Strips between parallel lines need the band's points on
// AB about evenly spaced: a strip of height h fits a far interval of length
// l only if its triangle's angles hold, about h <= 2.8 l for the apex angle
// of a short interval and h >= l / 2.8 for the base angles of a long one
// (at 20 degrees), so one height serves at most a ratio of about 8 between
// intervals, and less at the ends (AcuteWedge.BandPointsThatNoBlendFits).
// The band puts such spacings on AB where the cell size changes along the
// cut (spike 3495 of a fresh property run: 29.4 degrees, intervals of 0.033
// to 0.25 of AB, the nested strips 18.5 degrees). A first strip whose near
// line is tilted can be shallow under the short intervals and deep under
// the long ones; its near points, once every triangle keeps the strip's
// quality, are spread as evenly as the strip allows, and the nested strips
// below it see an even far line (spike 3495: 30.0 degrees in the tilted
// strip, 28.4 in all with nested strips below it, 29.75 with tilted ones
// there too, kGradedLevels).

// Largest cotangent of the triangle (a, b, c), which must be counter-
// clockwise and non-obtuse with kMargin; kInfeasible otherwise (its
// smallest angle has the largest cotangent).
double triangle_cot(const Point& a, const Point& b, const Point& c) {
  const double abx = b.x - a.x, aby = b.y - a.y, acx = c.x - a.x, acy = c.y - a.y;
  const double cross = abx * acy - aby * acx;
  if (!(cross > 0)) return kInfeasible;
  const double bcx = c.x - b.x, bcy = c.y - b.y;
  const double at_a = abx * acx + aby * acy, at_b = -(abx * bcx + aby * bcy), at_c = acx * bcx + acy * bcy;
  const double margin = kMargin * cross;
  if (at_a < margin || at_b < margin || at_c < margin) return kInfeasible;
  return std::max({at_a, at_b, at_c}) / cross;
}

// Cotangent of the angle at o turning counter-clockwise from u to w, which
// must be below 90 degrees with kMargin; kInfeasible otherwise.
double corner_cot(const Point& o, const Point& u, const Point& w) {
  const double ux = u.x - o.x, uy = u.y - o.y, wx = w.x - o.x, wy = w.y - o.y;
  const double cross = ux * wy - uy * wx;
  if (!(cross > 0)) return kInfeasible;
  const double d = ux * wx + uy * wy;
  return d < kMargin * cross ? kInfeasible : d / cross;
}

// The tilted strip's near points are spread evenly within this quality
// (or the strip's best, if lower).
constexpr double kEvenWithinDeg = 30;
// Leg points of the tilted near line: depths along each leg of 0.25 to 4
// times the end interval there, on a geometric grid of kTiltSteps each.
constexpr int kTiltSteps = 20;
// Samples per far interval for the tilted strip's interior near points.
constexpr int kTiltSamples = 40;
// The best tilted strips that get the nested strips below them.
constexpr int kTiltTries = 12;
// Below a tilted strip whose nested strips keep less than kGradedBelowDeg,
// the next strip may be tilted too, down to kGradedLevels tilted strips,
// each deeper one on a coarser grid (kDeepSteps) with fewer tries
// (kDeepTries). On the uneven census (AcuteWedgeCensus.UnevenSpacingFromSizeChanges,
// 702 cases) one level leaves 20 wedges failed (the nested strips alone
// 103), two 3, three none; the spike 3495 wedge 28.4 -> 29.75 degrees.
constexpr int kGradedLevels = 3;
constexpr int kDeepTries = 2;
constexpr int kDeepSteps = 8;
// The search's work bound. Each try runs the nested strips below its
// tilted strip (O(n^3) for n intervals: n strips, each choosing among
// O(n) candidate lines scored in O(n)), and each tilted strip's dynamic
// program costs n times the samples squared, so with the sizes above a
// wedge of 31 intervals took 1.7 s and one of 33 took 7.4 s (5-vertex
// domains the engine fuzzer found, fuzz/fuzz_mesh_engine.cpp). Up to
// kBoundedFrom intervals nothing changes (see kChainSamples); beyond, the
// samples per interval and the first strip's tries shrink as 1 / n (to at
// least kMinTiltSamples and kMinTiltTries), and beyond kTwoLevelsFrom
// intervals the tilted strips stop at two levels: the two graded searches
// then took 0.08 and 0.7 s (the whole runs 2.5 -> 0.14 s and 7.9 -> 1.2
// s), their wedges 23.50 degrees (23.38 before; the nested strips 18.61)
// and 12.69 (the same; that domain is refused either way). The censuses
// print the same tables, the 37 CGAL-table files give the same counts and
// smallest angles, the long run of 10,003 the same outcome.
constexpr int kTiltSampleBudget = 400;  // samples x intervals
constexpr int kMinTiltSamples = 8;
constexpr int kTiltTryBudget = 120;  // tries x intervals
constexpr int kMinTiltTries = 2;
constexpr std::size_t kTwoLevelsFrom = 20;

struct TiltedPlan {
  std::vector<Point> near;  // frame coordinates; near[0] on the left leg, near.back() on the right
  double tl = 0, tr = 0;    // the leg points' parameters along v -> A and v -> B (frame: left and right ends)
  double cot = kInfeasible;
};

// The strip below AB (frame points far, horizontal, far[0] on the left leg,
// far.back() on the right) whose near line runs straight from tl far[0] to
// tr far.back(), its interior points chosen by dynamic programming along
// the strip as in chain_strip. The near line's corners with the legs (those
// of the next strip's end triangles, or of the apex triangle) are in the
// score. Without a cap the plan maximizes the strip's smallest angle; with
// a cap (a cotangent) every triangle stays within it and the plan makes the
// near intervals as even as it can (least squares of their deviations from
// the mean, relative).
TiltedPlan tilted_strip(const std::vector<Point>& far, double tl, double tr, double cap = kInfeasible) {
  const std::size_t n = far.size() - 1;
  TiltedPlan plan;
  plan.tl = tl;
  plan.tr = tr;
  const Point origin{0, 0};
  const Point t0{tl * far[0].x, tl * far[0].y}, t1{tr * far[n].x, tr * far[n].y};
  const double ends = std::max(corner_cot(t0, origin, t1), corner_cot(t1, t0, origin));
  const int per_interval = bounded_size(n, kTiltSamples, kTiltSampleBudget, kMinTiltSamples);
  const auto position = [&](std::size_t k, int i) -> Point {
    if (k == 0) return t0;
    if (k == n - 1) return t1;
    const double x = far[k].x + (far[k + 1].x - far[k].x) * (i + 0.5) / per_interval;
    return {x, t0.y + (x - t0.x) / (t1.x - t0.x) * (t1.y - t0.y)};
  };
  const auto samples = [&](std::size_t k) { return k == 0 || k == n - 1 ? 1 : per_interval; };
  const bool even = cap != kInfeasible;
  const double mean = std::hypot(t1.x - t0.x, t1.y - t0.y) / static_cast<double>(n - 1);
  // worst[i]: the worst cotangent left of t_k at its i-th position on the
  // chosen path; spread[i]: that path's squared deviations (with a cap).
  std::vector<double> worst{std::max(ends, triangle_cot(far[1], far[0], t0))}, spread{0.0}, next_worst,
      next_spread;
  if (worst[0] > cap) return plan;  // kInfeasible > any cap
  std::vector<std::vector<int>> from(n);
  for (std::size_t k = 1; k < n; ++k) {
    next_worst.assign(static_cast<std::size_t>(samples(k)), kInfeasible);
    next_spread.assign(next_worst.size(), kInfeasible);
    from[k].assign(next_worst.size(), -1);
    for (int i = 0; i < samples(k); ++i) {
      const auto ii = static_cast<std::size_t>(i);
      const Point t = position(k, i);
      const double own = triangle_cot(far[k + 1], far[k], t);
      if (own > cap) continue;
      for (int j = 0; j < samples(k - 1); ++j) {
        const auto jj = static_cast<std::size_t>(j);
        if (worst[jj] == kInfeasible) continue;
        const Point s = position(k - 1, j);
        const double c = std::max({own, worst[jj], triangle_cot(s, t, far[k])});
        if (c > cap) continue;
        if (even) {
          const double dev = std::hypot(t.x - s.x, t.y - s.y) / mean - 1;
          if (spread[jj] + dev * dev >= next_spread[ii]) continue;
          next_spread[ii] = spread[jj] + dev * dev;
        } else if (c >= next_worst[ii]) {
          continue;
        }
        next_worst[ii] = c;
        from[k][ii] = j;
      }
    }
    worst.swap(next_worst);
    spread.swap(next_spread);
  }
  if (worst[0] == kInfeasible) return plan;
  plan.cot = worst[0];
  walk_back(from, position, plan.near);
  return plan;
}

// A first strip with a tilted near line (the best `tries` of a grid of
// steps x steps leg points, evened within kEvenWithinDeg), then nested
// strips below it or, where those keep less than kGradedBelowDeg and
// `levels` allows, another graded wedge; the best wedge of those.
AcuteWedge graded_wedge(const Point& v, const std::vector<Point>& ab, int levels, int tries, int steps) {
  AcuteWedge best;
  best.exact_on_legs = false;
  WedgeFrame wf;
  if (!wedge_frame(v, ab, wf) || wf.far.size() <= 2) return best;
  const std::size_t n = wf.far.size() - 1;
  std::vector<Point> far(wf.far.size());
  for (std::size_t k = 0; k <= n; ++k) far[k] = wf.to_frame(wf.far_world[k]);
  const double left_leg = std::hypot(far[0].x, far[0].y), right_leg = std::hypot(far[n].x, far[n].y);
  const double even_cot = 1 / std::tan(kEvenWithinDeg * (std::numbers::pi / 180));
  std::vector<TiltedPlan> plans;
  for (int a = 0; a < steps; ++a)
    for (int b = 0; b < steps; ++b) {
      const auto depth = [&](int step) {
        return 0.25 * std::pow(16.0, static_cast<double>(step) / (steps - 1));
      };
      const double tl = 1 - depth(a) * (far[1].x - far[0].x) / left_leg;
      const double tr = 1 - depth(b) * (far[n].x - far[n - 1].x) / right_leg;
      if (!(tl > 0.02) || !(tr > 0.02)) continue;
      const TiltedPlan best_strip = tilted_strip(far, tl, tr);
      if (best_strip.cot == kInfeasible) continue;
      TiltedPlan evened = tilted_strip(far, tl, tr, std::max(best_strip.cot, even_cot));
      if (evened.cot != kInfeasible) plans.push_back(std::move(evened));
    }
  std::sort(plans.begin(), plans.end(),
            [](const TiltedPlan& x, const TiltedPlan& y) { return x.cot < y.cot; });
  std::vector<Point> near_world(n);
  std::vector<std::array<Point, 3>> strip;
  int tried = 0;
  for (const TiltedPlan& plan : plans) {
    if (tried == tries) break;
    // A wedge is no better than its first strip: sorted, no later plan beats the best.
    if (std::atan(1 / plan.cot) * (180 / std::numbers::pi) <= best.min_angle_off_apex) break;
    for (std::size_t k = 1; k + 1 < n; ++k) near_world[k] = wf.frame.to_world(plan.near[k].x, plan.near[k].y);
    // Exact leg points first, then rounded ones, as nested_strips.
    bool legs_exact = false;
    const auto realize = [&](double shift, bool want_exact) {
      return try_strip(v, wf, wf.far_world, plan.tl, plan.tr, shift, want_exact, near_world, strip,
                       legs_exact);
    };
    if (std::none_of(std::begin(kLegShifts), std::end(kLegShifts),
                     [&](double shift) { return realize(shift, true); }) &&
        !realize(kLegShifts[0], false))
      continue;
    ++tried;
    AcuteWedge rest = nested_strips(v, near_world);
    if (levels > 1 && rest.min_angle_off_apex < kGradedBelowDeg) {
      AcuteWedge deeper = graded_wedge(v, near_world, levels - 1, kDeepTries, kDeepSteps);
      if (deeper.min_angle_off_apex > rest.min_angle_off_apex) rest = std::move(deeper);
    }
    if (rest.min_angle_off_apex < 0) continue;
    AcuteWedge w;
    w.triangles = strip;
    w.triangles.insert(w.triangles.end(), rest.triangles.begin(), rest.triangles.end());
    w.exact_on_legs = legs_exact && rest.exact_on_legs;
    w.graded = true;
    finish(v, w);
    if (w.min_angle_off_apex > best.min_angle_off_apex) best = std::move(w);
  }
  return best;
}

}  // namespace

AcuteWedge nested_strip_wedge(const Point& v, const std::vector<Point>& ab) { return nested_strips(v, ab); }

AcuteWedge acute_vertex_wedge(const Point& v, const std::vector<Point>& ab) {
  AcuteWedge nested = nested_strips(v, ab);
  if (nested.min_angle_off_apex >= kGradedBelowDeg) return nested;
  const std::size_t n = ab.size() - 1;
  const int levels = n > kTwoLevelsFrom ? 2 : kGradedLevels;
  const int tries = bounded_size(n, kTiltTries, kTiltTryBudget, kMinTiltTries);
  AcuteWedge graded = graded_wedge(v, ab, levels, tries, kTiltSteps);
  return graded.min_angle_off_apex > nested.min_angle_off_apex ? graded : nested;
}

}  // namespace nicemesh::regions
