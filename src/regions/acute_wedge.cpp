#include "regions/acute_wedge.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

// Largest cotangent over the strip between the far line (far) and the near
// line (near) at distance h, triangulated by the strip rule.
double strip_cot(const std::vector<double>& far, const std::vector<double>& near, double h) {
  const std::size_t n = far.size() - 1;
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k) {
    worst = std::max(worst, strip_triangle_cot(far[k], far[k + 1], near[k], h));
    if (worst == kInfeasible) return worst;
  }
  for (std::size_t k = 0; k + 1 < n; ++k) {
    worst = std::max(worst, strip_triangle_cot(near[k], near[k + 1], far[k + 1], h));
    if (worst == kInfeasible) return worst;
  }
  return worst;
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

// The near points for height h: ends on the legs, interior ones
// a blend of the uniform spread and the far intervals' midpoints, clamped
// into the middle of their far interval if clamp > 0 (kNearClamp).
void place_near(const std::vector<double>& far, double y_far, const Legs& legs, double h, double blend,
                double clamp, std::vector<double>& near) {
  const std::size_t n = far.size() - 1;
  near.resize(n);
  const double y_near = y_far - h;
  near[0] = -y_near * legs.left;
  near[n - 1] = y_near * legs.right;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const double uniform =
        near[0] + (near[n - 1] - near[0]) * static_cast<double>(k) / static_cast<double>(n - 1);
    const double midpoint = 0.5 * (far[k] + far[k + 1]);
    near[k] = (1 - blend) * uniform + blend * midpoint;
    if (clamp > 0) {
      const double l = far[k + 1] - far[k];
      near[k] = std::clamp(near[k], far[k] + clamp * l, far[k + 1] - clamp * l);
    }
  }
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

// The best feasible strip for each blend, unclamped and clamped (different
// blends leave different near lines, which is what the next strip sees),
// best first.
std::vector<StripPlan> strips_per_blend(const std::vector<double>& far, double y_far, const Legs& legs,
                                        int height_count, int blend_count) {
  const std::size_t n = far.size() - 1;
  if (n <= 2) blend_count = 1;  // no interior near points: the blend does not matter
  const int families = n <= 2 ? 1 : 2;
  std::vector<StripPlan> best(static_cast<std::size_t>(blend_count * families));
  StripPlan trial;
  for (const double h : strip_heights(far, y_far, legs, height_count)) {
    for (int slot_index = 0; slot_index < blend_count * families; ++slot_index) {
      const int b = slot_index % blend_count;
      const double blend = blend_count == 1 ? 0.0 : static_cast<double>(b) / (blend_count - 1);
      place_near(far, y_far, legs, h, blend, slot_index < blend_count ? 0.0 : kNearClamp, trial.near);
      const double cot = strip_cot(far, trial.near, h);
      StripPlan& slot = best[static_cast<std::size_t>(slot_index)];
      if (cot < slot.cot) {
        slot.cot = cot;
        slot.h = h;
        slot.near = trial.near;
      }
    }
  }
  std::erase_if(best, [](const StripPlan& p) { return p.cot == kInfeasible; });
  std::sort(best.begin(), best.end(), [](const StripPlan& a, const StripPlan& b) { return a.cot < b.cot; });
  return best;
}

// The worst cotangent of the remaining strips below the far line when each
// next one is chosen looking `depth` strips ahead (coarse grids); 0 when
// only the apex triangle is left (its angles off the apex are >= 45).
double remaining_cot(const std::vector<double>& far, double y_far, const Legs& legs, int depth) {
  if (far.size() <= 2) return 0;
  double best = kInfeasible;
  for (const StripPlan& plan : strips_per_blend(far, y_far, legs, 16, 6)) {
    if (plan.cot >= best) break;  // sorted: no later plan can do better
    const double ahead = depth > 0 ? remaining_cot(plan.near, y_far - plan.h, legs, depth - 1) : 0;
    best = std::min(best, std::max(plan.cot, ahead));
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
    const double ahead = remaining_cot(plans[i].near, y_far - plans[i].h, legs, kLookahead - 1);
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

StripPlan chain_strip(const std::vector<double>& far, double y_far, const Legs& legs, double h) {
  const std::size_t n = far.size() - 1;
  const double y_near = y_far - h;
  const auto position = [&](std::size_t k, int i) {
    if (k == 0) return -y_near * legs.left;
    if (k == n - 1) return y_near * legs.right;
    return far[k] + (far[k + 1] - far[k]) * (i + 0.5) / kChainSamples;
  };
  const auto samples = [&](std::size_t k) { return k == 0 || k == n - 1 ? 1 : kChainSamples; };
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
  plan.near.resize(n);
  int i = 0;
  for (std::size_t k = n - 1;; --k) {
    plan.near[k] = position(k, i);
    if (k == 0) break;
    i = from[k][static_cast<std::size_t>(i)];
  }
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

}  // namespace

AcuteWedge acute_vertex_wedge(const Point& v, const std::vector<Point>& ab) {
  AcuteWedge failed;
  failed.exact_on_legs = false;
  if (ab.size() < 2) return failed;
  // A proper acute wedge (exact): v off AB and the angle at v below 90.
  if (geometry::orient2d(v, ab.front(), ab.back()) == 0 ||
      geometry::dot_sign(v, ab.front(), ab.back()) <= 0) {
    return failed;
  }
  // The frame: v at the origin, AB horizontal above it, so that the strips
  // lie between lines parallel to AB (up to the rounding of the points on
  // it) and the far line runs from left (x < 0) to right.
  std::vector<Point> far_world(ab);
  Point ex = minus(ab.back(), ab.front());
  const double base = std::hypot(ex.x, ex.y);
  ex = {ex.x / base, ex.y / base};
  if (geometry::orient2d(ab.front(), ab.back(), v) > 0) {  // v on the left of A -> B: go from B to A
    std::reverse(far_world.begin(), far_world.end());
    ex = {-ex.x, -ex.y};
  }
  const Frame frame{v, ex, {-ex.y, ex.x}};
  std::vector<double> far(far_world.size());
  for (std::size_t k = 0; k < far.size(); ++k) {
    far[k] = dot(minus(far_world[k], v), frame.ex);
    if (k > 0 && !(far[k] > far[k - 1])) return failed;  // not in order along AB
  }
  const Point left_end = far_world.front(), right_end = far_world.back();
  const double left_height = dot(minus(left_end, v), frame.ey);
  const double right_height = dot(minus(right_end, v), frame.ey);
  const double height = 0.5 * (left_height + right_height);
  const Legs legs{-far.front() / height, far.back() / height};
  // Strips need the foot of v strictly inside AB (it is, for a cut near
  // isosceles); a single interval is the triangle v A B itself.
  if (far.size() > 2 && !(legs.left > 0 && legs.right > 0)) return failed;
  double y_far = height;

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
      const auto on_left = geometry::point_on_segment(v, left_end, y_near / left_height, shift);
      const auto on_right = geometry::point_on_segment(v, right_end, y_near / right_height, shift);
      legs_exact = on_left.exact && on_right.exact;
      if (want_exact && !legs_exact) return false;
      near_world.assign(n, Point{});
      near_world[0] = on_left.p;
      near_world[n - 1] = on_right.p;
      if (n == 2) {
        // The apex triangle's base: leg points on or outside their legs, so
        // that its angle at v is not below the input angle.
        near_world[0] =
            geometry::round_to_side(near_world[0], v, left_end, -geometry::orient2d(v, left_end, right_end),
                                    2 * geometry::largest_ulp(v, left_end));
        near_world[1] =
            geometry::round_to_side(near_world[1], v, right_end, -geometry::orient2d(v, right_end, left_end),
                                    2 * geometry::largest_ulp(v, right_end));
      }
      for (std::size_t k = 1; k + 1 < n; ++k) near_world[k] = frame.to_world(plan.near[k], y_near);
      strip.clear();
      for (std::size_t k = 0; k < n; ++k) strip.push_back({far_world[k + 1], far_world[k], near_world[k]});
      for (std::size_t k = 0; k + 1 < n; ++k)
        strip.push_back({near_world[k], near_world[k + 1], far_world[k + 1]});
      return std::all_of(strip.begin(), strip.end(), [](const std::array<Point, 3>& t) {
        return geometry::nice_triangle(t[0], t[1], t[2]);
      });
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

  out.min_angle_off_apex = 180;
  for (const auto& t : out.triangles)
    out.min_angle_off_apex = std::min(out.min_angle_off_apex, min_angle_except(t, v));
  return out;
}

}  // namespace nicemesh::regions
