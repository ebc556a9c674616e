// Generator of valid general polygonal domains (outer ring + holes, edges in
// any direction) for the property tests of the general engine.
//
// Families: star-shaped polygons with small star/convex holes placed with
// clearance, spirals, combs of many thin teeth, rectangles with long thin
// slits, star polygons with sharp spikes (tip angles 1..30 degrees), polygons
// whose edges are replaced by nearly collinear runs (vertices off the line by
// 1e-6 of the edge length), and a "moderate" family (every interior angle in
// [60, 175] or [185, 300] degrees, no near-collinear runs) for the first
// version of the general engine. Every family is rotated by a random angle
// (so no edge is axis-parallel except by accident) and can be offset by 1e6
// or scaled by 1e-6 afterwards (the same domain: the transform is applied
// last and does not touch the random stream).
//
// Deterministic from (family, seed, transform) on every platform:
// std::mt19937_64's output is fixed by the standard, the mappings from 64-bit
// integers to ranges are our own (std::uniform_*_distribution differs
// between standard libraries), and every coordinate is computed with +, -,
// *, / and std::sqrt only (correctly rounded by IEEE 754); sine and cosine
// are our own polynomials, since libm's last bit is not specified. Only the
// reported smallest angle uses std::atan2 (it does not feed back into the
// coordinates).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <nicemesh/nicemesh.hpp>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "domain/valid_domain.hpp"
#include "gen/gen_common.hpp"

namespace nicemesh::testgen::general {

using testgen::apply_transform;
using testgen::rings_json;
using testgen::Rng;
using testgen::validation_problem;
using testgen::Transform;
using testgen::transform_name;

// ---------------------------------------------------------------------------
// Families and transforms.
enum class Family { star_holes, spiral, comb, slit, spike, near_collinear, moderate };

inline const std::vector<Family>& all_families() {
  static const std::vector<Family> families = {Family::star_holes, Family::spiral, Family::comb,
                                               Family::slit,       Family::spike,  Family::near_collinear,
                                               Family::moderate};
  return families;
}

inline const char* family_name(Family f) {
  switch (f) {
    case Family::star_holes:
      return "star_holes";
    case Family::spiral:
      return "spiral";
    case Family::comb:
      return "comb";
    case Family::slit:
      return "slit";
    case Family::spike:
      return "spike";
    case Family::near_collinear:
      return "near_collinear";
    case Family::moderate:
      return "moderate";
  }
  return "?";
}

// The transforms this generator cycles through (the first three of
// testgen::Transform; scale_1e3 is the rectilinear suite's).
inline const std::vector<Transform>& all_transforms() {
  static const std::vector<Transform> transforms = {Transform::none, Transform::offset_1e6,
                                                    Transform::scale_1e_minus6};
  return transforms;
}

// The transform a seed gets by default: consecutive seeds cycle through all
// three, so any run of seeds covers them evenly.
inline Transform transform_for_seed(std::uint64_t seed) { return static_cast<Transform>(seed % 3); }

struct GeneratedDomain {
  Family family = Family::star_holes;
  std::uint64_t seed = 0;
  Transform transform = Transform::none;
  std::string name;         // "<family>-<seed>-<transform>", unique, usable as a file name
  std::string description;  // what was built, for failure messages
  // Ring 0 the outer boundary, then the holes (random orientation and start).
  std::vector<std::vector<Point>> rings;
  // Smallest interior angle of the domain (at any ring vertex, measured on
  // the domain's side), in degrees.
  double min_angle_deg = 0;

  std::size_t vertex_count() const {
    std::size_t n = 0;
    for (const auto& r : rings) n += r.size();
    return n;
  }
  Domain domain() const { return Domain::from_rings(rings); }
};

namespace detail {

constexpr double kPi = 3.14159265358979323846;

inline double radians(double deg) { return deg * (kPi / 180.0); }

// sin and cos with + - * / only: reduction to [-pi/4, pi/4] and Taylor
// polynomials (error < 1e-17 there). Deterministic everywhere.
inline std::array<double, 2> sincos(double theta) {
  const double half_pi = kPi / 2;
  const double k = std::floor(theta / half_pi + 0.5);  // floor is exact
  const double r = theta - k * half_pi;
  const double r2 = r * r;
  double s = 0, c = 0, term_s = r, term_c = 1;
  for (int n = 1; n <= 10; ++n) {
    s += term_s;
    c += term_c;
    term_s = -term_s * r2 / ((2.0 * n) * (2.0 * n + 1));
    term_c = -term_c * r2 / ((2.0 * n - 1) * (2.0 * n));
  }
  long long q = static_cast<long long>(k) % 4;
  if (q < 0) q += 4;
  switch (q) {
    case 0:
      return {s, c};
    case 1:
      return {c, -s};
    case 2:
      return {-s, -c};
    default:
      return {-c, s};
  }
}

inline Point polar(double r, double theta) {
  const auto [s, c] = sincos(theta);
  return {r * c, r * s};
}

inline double cross(const Point& o, const Point& a, const Point& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

inline double signed_area(const std::vector<Point>& ring) {
  double a = 0;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Point& p = ring[k];
    const Point& q = ring[(k + 1) % ring.size()];
    a += p.x * q.y - p.y * q.x;
  }
  return a / 2;
}

// Distance from p to segment ab (double; only used with large clearances).
inline double segment_distance(const Point& p, const Point& a, const Point& b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a.x + t * dx - p.x, ey = a.y + t * dy - p.y;
  return std::sqrt(ex * ex + ey * ey);
}

inline double ring_distance(const Point& p, const std::vector<Point>& ring) {
  double d = 1e300;
  for (std::size_t k = 0; k < ring.size(); ++k)
    d = std::min(d, segment_distance(p, ring[k], ring[(k + 1) % ring.size()]));
  return d;
}

// Even-odd ray casting (only used away from the boundary).
inline bool inside(const Point& p, const std::vector<Point>& ring) {
  bool in = false;
  for (std::size_t k = 0, j = ring.size() - 1; k < ring.size(); j = k++) {
    const Point& a = ring[k];
    const Point& b = ring[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
  }
  return in;
}

// Corner test without libm: with the domain on the left of every directed
// edge, every convex corner has an angle in [min_deg, max_convex_deg] and
// every reflex corner one in [min_reflex_deg, max_reflex_deg].
struct AngleWindow {
  double min_deg = 60, max_convex_deg = 175, min_reflex_deg = 185, max_reflex_deg = 300;
  bool allow_reflex = true;
};

inline bool corners_within(const std::vector<Point>& ring_left, const AngleWindow& w) {
  // The angle between a = p - v and b = n - v is theta; the corner is theta
  // when convex and 360 - theta when reflex. cos is decreasing on [0, 180].
  const double cos_min = sincos(radians(w.min_deg))[1];
  const double cos_max_convex = sincos(radians(w.max_convex_deg))[1];
  const double cos_reflex_lo = sincos(radians(360 - w.max_reflex_deg))[1];  // theta >= 360 - max
  const double cos_reflex_hi = sincos(radians(360 - w.min_reflex_deg))[1];  // theta <= 360 - min
  const std::size_t n = ring_left.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point& p = ring_left[(k + n - 1) % n];
    const Point& v = ring_left[k];
    const Point& q = ring_left[(k + 1) % n];
    const double ax = p.x - v.x, ay = p.y - v.y, bx = q.x - v.x, by = q.y - v.y;
    const double len = std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
    if (!(len > 0)) return false;
    const double cos_theta = (ax * bx + ay * by) / len;
    // Convex: the turn p -> v -> q is to the left.
    const bool convex = cross(p, v, q) > 0;
    if (convex) {
      if (cos_theta > cos_min || cos_theta < cos_max_convex) return false;
    } else {
      if (!w.allow_reflex) return false;
      if (cos_theta > cos_reflex_lo || cos_theta < cos_reflex_hi) return false;
    }
  }
  return true;
}

// Smallest interior angle, degrees (std::atan2: informational only).
inline double min_interior_angle_deg(const std::vector<std::vector<Point>>& rings) {
  double best = 360;
  for (std::size_t r = 0; r < rings.size(); ++r) {
    std::vector<Point> ring = rings[r];
    // Domain on the left: outer counter-clockwise, holes clockwise.
    const bool ccw = signed_area(ring) > 0;
    if (ccw != (r == 0)) std::reverse(ring.begin(), ring.end());
    const std::size_t n = ring.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Point& p = ring[(k + n - 1) % n];
      const Point& v = ring[k];
      const Point& q = ring[(k + 1) % n];
      // Angle from (q - v) counter-clockwise to (p - v).
      const double ux = q.x - v.x, uy = q.y - v.y, wx = p.x - v.x, wy = p.y - v.y;
      double a = std::atan2(ux * wy - uy * wx, ux * wx + uy * wy) * (180.0 / kPi);
      if (a < 0) a += 360;
      best = std::min(best, a);
    }
  }
  return best;
}

// A star polygon around c: k vertices at jittered angles, radii in
// [rho_lo, rho_hi]. Counter-clockwise, star-shaped from c.
inline std::vector<Point> star_ring(Rng& rng, Point c, int k, double rho_lo, double rho_hi, double jitter) {
  const double phase = rng.uniform(0, 2 * kPi);
  const double step = 2 * kPi / k;
  std::vector<Point> ring;
  for (int j = 0; j < k; ++j) {
    const double theta = phase + step * (j + rng.uniform(-jitter, jitter));
    const Point d = polar(rng.uniform(rho_lo, rho_hi), theta);
    ring.push_back({c.x + d.x, c.y + d.y});
  }
  return ring;
}

// Places up to `count` holes inside `outer` (counter-clockwise). Each hole is
// a star polygon inside a disc of radius rho (drawn from [rho_lo, rho_hi]);
// the disc keeps `clearance` from the outer ring and from every other disc.
// `moderate` holes are near-regular 4..7-gons whose own angles are in
// [60, 175] (so the domain's angles there are in [185, 300]).
inline std::vector<std::vector<Point>> place_holes(Rng& rng, const std::vector<Point>& outer, int count,
                                                   double rho_lo, double rho_hi, double clearance,
                                                   bool moderate) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Point& p : outer) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  std::vector<std::pair<Point, double>> discs;
  std::vector<std::vector<Point>> holes;
  for (int attempt = 0; attempt < 60 * count && static_cast<int>(holes.size()) < count; ++attempt) {
    const Point c{rng.uniform(x0, x1), rng.uniform(y0, y1)};
    const double rho = rng.uniform(rho_lo, rho_hi);
    if (!inside(c, outer) || ring_distance(c, outer) < rho + clearance) continue;
    bool clear = true;
    for (const auto& [o, r] : discs) {
      const double dx = o.x - c.x, dy = o.y - c.y;
      if (std::sqrt(dx * dx + dy * dy) < rho + r + clearance) clear = false;
    }
    if (!clear) continue;
    std::vector<Point> hole;
    if (moderate) {
      // Own angles in [60, 175]: as seen from the domain, reflex [185, 300].
      std::vector<Point> candidate;
      for (int tries = 0; tries < 50 && hole.empty(); ++tries) {
        // Counter-clockwise: the hole's own angles, all convex.
        candidate = star_ring(rng, c, rng.range(4, 7), 0.9 * rho, rho, 0.12);
        if (corners_within(candidate, AngleWindow{60, 175, 185, 300, false})) hole = candidate;
      }
      if (hole.empty()) continue;
    } else if (rng.chance(1, 2)) {
      hole = star_ring(rng, c, rng.range(3, 8), 0.85 * rho, rho, 0.2);  // near-convex
    } else {
      hole = star_ring(rng, c, rng.range(5, 10), 0.35 * rho, rho, 0.3);  // star
    }
    discs.push_back({c, rho});
    holes.push_back(std::move(hole));
  }
  return holes;
}

inline double extent(const std::vector<Point>& ring) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const Point& p : ring) {
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  return std::max(x1 - x0, y1 - y0);
}

struct Draft {
  std::vector<std::vector<Point>> rings;  // outer counter-clockwise first
  std::string description;
};

// --- the families ------------------------------------------------------------

inline Draft build_star_holes(Rng& rng) {
  Draft d;
  const int n = rng.range(6, 30);
  d.rings.push_back(star_ring(rng, {0, 0}, n, 0.3, 1.0, 0.4));
  const int want = rng.range(1, 5);
  auto holes = place_holes(rng, d.rings[0], want, 0.03, 0.12, 0.01, false);
  d.description =
      "star polygon of " + std::to_string(n) + " vertices, " + std::to_string(holes.size()) + " holes";
  for (auto& h : holes) d.rings.push_back(std::move(h));
  return d;
}

// A strip of width w around the Archimedean spiral r = 1 + theta / (2 pi)
// (pitch 1), sampled at jittered angles. Gap between turns 1 - w >= 0.4 is
// larger than the chords' sag (< 0.25), so the polygon is simple.
inline Draft build_spiral(Rng& rng) {
  Draft d;
  const double w = rng.uniform(0.3, 0.6);
  const double turns = rng.uniform(1.25, 3.0);
  const int per_turn = rng.range(12, 24);
  const double step = 2 * kPi / per_turn;
  const double end = turns * 2 * kPi;
  std::vector<double> thetas = {0};
  while (thetas.back() + 1.3 * step < end) thetas.push_back(thetas.back() + step * rng.uniform(0.7, 1.3));
  thetas.push_back(end);
  std::vector<Point> ring;
  auto radius = [](double theta) { return 1 + theta / (2 * kPi); };
  for (double t : thetas) ring.push_back(polar(radius(t) + w / 2, t));
  for (auto it = thetas.rbegin(); it != thetas.rend(); ++it) ring.push_back(polar(radius(*it) - w / 2, *it));
  d.rings.push_back(ring);
  // Small holes inside the strip (clearance from both walls).
  auto holes = place_holes(rng, ring, rng.range(0, 2), 0.03, 0.08, 0.02, false);
  for (auto& h : holes) d.rings.push_back(std::move(h));
  d.description = "spiral of " + std::to_string(turns).substr(0, 4) + " turns, width " +
                  std::to_string(w).substr(0, 4) + ", " + std::to_string(thetas.size()) + " samples, " +
                  std::to_string(holes.size()) + " holes";
  return d;
}

// A base bar with many thin (possibly sheared, tapered or pointed) teeth.
inline Draft build_comb(Rng& rng) {
  Draft d;
  const int teeth = rng.range(5, 20);
  const double pitch = 1.0, base = 1.0;
  const double width = rng.uniform(0.05, 0.3) * pitch;
  const double gap = pitch - width;
  std::vector<Point> ring = {{0, 0}, {teeth * pitch, 0}, {teeth * pitch, base}};
  int pointed = 0;
  for (int i = teeth - 1; i >= 0; --i) {
    const double x = i * pitch + 0.5 * gap + rng.uniform(-0.1, 0.1) * gap;
    const double shear = rng.uniform(-0.3, 0.3) * gap;
    const double height = rng.uniform(3, 10) * pitch;
    ring.push_back({x + width, base});
    if (rng.chance(1, 4)) {
      ring.push_back({x + shear + 0.5 * width, base + height});
      ++pointed;
    } else {
      const double top = width * rng.uniform(0.3, 1.0);
      ring.push_back({x + shear + top, base + height});
      ring.push_back({x + shear, base + height});
    }
    ring.push_back({x, base});
  }
  ring.push_back({0, base});
  d.rings.push_back(ring);
  auto holes = place_holes(rng, ring, rng.range(0, 2), 0.1, 0.3, 0.05, false);
  for (auto& h : holes) d.rings.push_back(std::move(h));
  d.description = "comb of " + std::to_string(teeth) + " teeth (" + std::to_string(pointed) +
                  " pointed), width " + std::to_string(width).substr(0, 5) + ", " +
                  std::to_string(holes.size()) + " holes";
  return d;
}

// A rectangle with long thin notches from the bottom and the top (widths
// 1e-3 .. 1e-2 of the height, depths 0.5 .. 0.9 of it, slanted).
inline Draft build_slit(Rng& rng) {
  Draft d;
  const int slits = rng.range(1, 6);
  const double height = 1.0, length = rng.uniform(1.0, 1.5) * slits;
  const double spacing = length / slits;
  std::vector<Point> bottom, top;  // bottom left to right, top right to left
  for (int i = 0; i < slits; ++i) {
    const double c = (i + 0.5) * spacing;
    const double w = height * rng.uniform(1e-3, 1e-2);
    const double depth = height * rng.uniform(0.5, 0.9);
    const double tilt = rng.uniform(-0.2, 0.2) * spacing;
    const bool pointed = rng.chance(1, 3);
    const double tip = pointed ? 0 : w * rng.uniform(0.3, 1.0);
    if (i % 2 == 0) {
      bottom.push_back({c - w / 2, 0});
      bottom.push_back({c + tilt - tip / 2, depth});
      if (!pointed) bottom.push_back({c + tilt + tip / 2, depth});
      bottom.push_back({c + w / 2, 0});
    } else {
      top.push_back({c - w / 2, height});
      top.push_back({c + tilt - tip / 2, height - depth});
      if (!pointed) top.push_back({c + tilt + tip / 2, height - depth});
      top.push_back({c + w / 2, height});
    }
  }
  std::vector<Point> ring = {{0, 0}};
  for (const Point& p : bottom) ring.push_back(p);
  ring.push_back({length, 0});
  ring.push_back({length, height});
  for (auto it = top.rbegin(); it != top.rend(); ++it) ring.push_back(*it);
  ring.push_back({0, height});
  d.rings.push_back(ring);
  auto holes = place_holes(rng, ring, rng.range(0, 2), 0.03, 0.1, 0.02, false);
  for (auto& h : holes) d.rings.push_back(std::move(h));
  d.description =
      "rectangle with " + std::to_string(slits) + " slits, " + std::to_string(holes.size()) + " holes";
  return d;
}

// A star polygon with 1..4 spikes. A spike's tip T = (1 + D) u(phi) and its
// base points B = u(phi) +- h u_perp(phi) with h = D tan(alpha / 2) make the
// tip angle exactly alpha (up to rounding). The other vertices avoid the
// spikes' angular ranges, so the ring stays ordered by polar angle around
// the origin, i.e. star-shaped.
inline Draft build_spike(Rng& rng) {
  Draft d;
  const int spikes = rng.range(1, 4);
  const double phase = rng.uniform(0, 2 * kPi);
  struct Spike {
    double phi, alpha_deg, depth, half_width;
  };
  std::vector<Spike> list;
  for (int j = 0; j < spikes; ++j) {
    Spike s;
    s.phi = phase + (j + rng.uniform(-0.1, 0.1)) * 2 * kPi / spikes;
    s.alpha_deg = rng.uniform(1, 30);
    s.depth = rng.uniform(0.5, 2.0);
    const auto [sn, cs] = sincos(radians(s.alpha_deg / 2));
    s.half_width = s.depth * sn / cs;
    list.push_back(s);
  }
  // Angular exclusion around spike j: |angle - phi| < h + margin (atan h < h).
  std::vector<Point> ring;
  std::string angles;
  for (int j = 0; j < spikes; ++j) {
    const Spike& s = list[static_cast<std::size_t>(j)];
    const Spike& next = list[static_cast<std::size_t>((j + 1) % spikes)];
    const double next_phi = next.phi + (j + 1 == spikes ? 2 * kPi : 0);
    const Point u = polar(1, s.phi);
    const Point perp{-u.y, u.x};
    ring.push_back({u.x - s.half_width * perp.x, u.y - s.half_width * perp.y});
    ring.push_back({(1 + s.depth) * u.x, (1 + s.depth) * u.y});
    ring.push_back({u.x + s.half_width * perp.x, u.y + s.half_width * perp.y});
    // Fill the gap to the next spike with vertices at most pi/4 apart.
    const double from = s.phi + s.half_width + 0.05, to = next_phi - next.half_width - 0.05;
    const int fill = std::max(1, static_cast<int>((to - from) / (kPi / 4)) + 1);
    for (int k = 0; k <= fill; ++k) {
      const double t = from + (to - from) * (k + rng.uniform(0.0, 0.8) * (k < fill ? 1 : 0)) / (fill + 1.0);
      ring.push_back(polar(rng.uniform(0.6, 1.0), t));
    }
    angles += (j ? ", " : "") + std::to_string(s.alpha_deg).substr(0, 5);
  }
  d.rings.push_back(ring);
  auto holes = place_holes(rng, ring, rng.range(0, 2), 0.05, 0.15, 0.03, false);
  for (auto& h : holes) d.rings.push_back(std::move(h));
  d.description = std::to_string(spikes) + " spikes with tip angles " + angles + " degrees, " +
                  std::to_string(holes.size()) + " holes";
  return d;
}

// Replaces edge a -> b by a run of m vertices off the line by up to
// 1e-6 of the edge length (a graph over the edge, so still simple).
inline void insert_run(Rng& rng, std::vector<Point>& out, const Point& a, const Point& b, int m) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double len = std::sqrt(dx * dx + dy * dy);
  const double nx = -dy / len, ny = dx / len;
  const int mode = rng.range(0, 2);  // 0 random sign, 1 one side, 2 on the line (rounded)
  for (int k = 0; k < m; ++k) {
    const double t = (k + 1 + rng.uniform(-0.4, 0.4)) / (m + 1.0);
    double off = 0;
    if (mode == 0) off = rng.uniform(-1e-6, 1e-6) * len;
    if (mode == 1) off = rng.uniform(0.1e-6, 1e-6) * len;
    out.push_back({a.x + t * dx + off * nx, a.y + t * dy + off * ny});
  }
}

inline std::vector<Point> with_runs(Rng& rng, const std::vector<Point>& ring, int max_run, int& inserted) {
  std::vector<Point> out;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    out.push_back(ring[k]);
    if (rng.chance(1, 2)) continue;
    const int m = rng.range(3, max_run);
    insert_run(rng, out, ring[k], ring[(k + 1) % ring.size()], m);
    inserted += m;
  }
  return out;
}

inline Draft build_near_collinear(Rng& rng) {
  Draft d;
  const int n = rng.range(4, 8);
  const std::vector<Point> base = star_ring(rng, {0, 0}, n, 0.6, 1.0, 0.2);
  auto holes = place_holes(rng, base, rng.range(0, 2), 0.08, 0.2, 0.05, false);
  int inserted = 0;
  d.rings.push_back(with_runs(rng, base, 40, inserted));
  for (auto& h : holes) d.rings.push_back(with_runs(rng, h, 10, inserted));
  d.description = "star of " + std::to_string(n) + " corners with " + std::to_string(inserted) +
                  " nearly collinear vertices, " + std::to_string(holes.size()) + " holes";
  return d;
}

// Wide star polygon: corners in [60, 175] (convex) or [185, 300] (reflex);
// holes near-regular 4..7-gons with their own angles in [60, 175].
inline Draft build_moderate(Rng& rng) {
  Draft d;
  for (int attempt = 0; attempt < 10000; ++attempt) {
    // Triangles and quadrilaterals bring corners near 60 degrees; the
    // corner test rejects what is too sharp or too flat.
    const int n = rng.range(3, 14);
    std::vector<Point> ring = star_ring(rng, {0, 0}, n, 0.45, 1.0, 0.3);
    if (!corners_within(ring, AngleWindow{})) continue;
    d.rings.push_back(ring);
    auto holes = place_holes(rng, ring, rng.range(0, 3), 0.06, 0.2, 0.05, true);
    for (auto& h : holes) d.rings.push_back(std::move(h));
    d.description =
        "moderate star of " + std::to_string(n) + " vertices, " + std::to_string(holes.size()) + " holes";
    return d;
  }
  throw std::logic_error("generator: no moderate star polygon found");
}

inline Draft build(Family f, Rng& rng) {
  switch (f) {
    case Family::star_holes:
      return build_star_holes(rng);
    case Family::spiral:
      return build_spiral(rng);
    case Family::comb:
      return build_comb(rng);
    case Family::slit:
      return build_slit(rng);
    case Family::spike:
      return build_spike(rng);
    case Family::near_collinear:
      return build_near_collinear(rng);
    case Family::moderate:
      return build_moderate(rng);
  }
  throw std::logic_error("unknown family");
}

}  // namespace detail

// ---------------------------------------------------------------------------
// Generates a domain of the family, deterministic from (family, seed,
// transform). The geometry depends on (family, seed) only; the transform is
// applied to the finished coordinates, so the three transforms of a seed are
// the same domain. Throws std::logic_error on a generator bug.
inline GeneratedDomain generate_general(Family family, std::uint64_t seed, Transform transform) {
  // Different families with the same seed get different streams.
  Rng rng(seed * 0x9E3779B97F4A7C15ULL + static_cast<std::uint64_t>(family) * 0xD1B54A32D192ED03ULL + 7);
  detail::Draft draft = detail::build(family, rng);
  // Random rotation, size and position, then random orientation and start
  // vertex of every ring.
  const auto [s, c] = detail::sincos(rng.uniform(0, 2 * detail::kPi));
  const double size = rng.uniform(0.5, 20) / detail::extent(draft.rings[0]);
  const double tx = rng.uniform(-50, 50), ty = rng.uniform(-50, 50);
  GeneratedDomain out;
  out.family = family;
  out.seed = seed;
  out.transform = transform;
  for (auto& ring : draft.rings) {
    for (Point& p : ring) p = {tx + size * (c * p.x - s * p.y), ty + size * (s * p.x + c * p.y)};
    if (rng.chance(1, 2)) std::reverse(ring.begin(), ring.end());
    std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(rng.below(ring.size())), ring.end());
    for (Point& p : ring) p = {apply_transform(transform, p.x), apply_transform(transform, p.y)};
  }
  out.rings = std::move(draft.rings);
  out.min_angle_deg = detail::min_interior_angle_deg(out.rings);
  out.name = std::string(family_name(family)) + "-" + std::to_string(seed) + "-" + transform_name(transform);
  out.description = draft.description + ", " + std::to_string(out.vertex_count()) + " vertices, transform " +
                    transform_name(transform) + ", smallest angle " + std::to_string(out.min_angle_deg) +
                    " degrees";
  return out;
}

inline GeneratedDomain generate_general(Family family, std::uint64_t seed) {
  return generate_general(family, seed, transform_for_seed(seed));
}

// Empty if the generated domain is what the generator promises: valid by
// the library's own validation with nothing merged or dropped (only ring
// reorientation allowed), and the family's angle promise kept. Otherwise
// what is wrong: a generator bug, not an engine failure.
inline std::string generator_problem(const GeneratedDomain& g) {
  if (std::string problem = validation_problem(g); !problem.empty()) return problem;
  if (g.family == Family::moderate && g.min_angle_deg < 60 - 1e-9)
    return "moderate domain with an angle of " + std::to_string(g.min_angle_deg) + " degrees";
  if (g.family == Family::spike && !(g.min_angle_deg >= 1 - 1e-6 && g.min_angle_deg <= 30 + 1e-6))
    return "spike domain whose smallest angle " + std::to_string(g.min_angle_deg) + " is not in [1, 30]";
  return {};
}

}  // namespace nicemesh::testgen::general
