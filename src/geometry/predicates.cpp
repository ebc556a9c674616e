#include "geometry/predicates.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace nicemesh::geometry {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

int sign_of(const mpq_class& q) { return sgn(q); }

int sign_of(double v) { return (v > 0) - (v < 0); }

// Exact (a - o) x (b - o).
int orient_exact(const Point& a, const Point& b, const Point& c) {
  mpq_class ax(a.x), ay(a.y), bx(b.x), by(b.y), cx(c.x), cy(c.y);
  mpq_class det = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  return sign_of(det);
}

int dot4_exact(const Point& a, const Point& b, const Point& c, const Point& d) {
  mpq_class v = (mpq_class(a.x) - mpq_class(b.x)) * (mpq_class(c.x) - mpq_class(d.x)) +
                (mpq_class(a.y) - mpq_class(b.y)) * (mpq_class(c.y) - mpq_class(d.y));
  return sign_of(v);
}

}  // namespace

int orient2d(const Point& a, const Point& b, const Point& c) {
  const double l = (b.x - a.x) * (c.y - a.y);
  const double r = (b.y - a.y) * (c.x - a.x);
  const double det = l - r;
  // Shewchuk's bound for the simple filter (differences rounded too).
  const double bound = (3.0 * kEps + 16.0 * kEps * kEps) * (std::fabs(l) + std::fabs(r));
  if (det > bound || -det > bound) return sign_of(det);
  if (!std::isfinite(det)) return orient_exact(a, b, c);
  return orient_exact(a, b, c);
}

int dot_sign4(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double l = (a.x - b.x) * (c.x - d.x);
  const double r = (a.y - b.y) * (c.y - d.y);
  const double v = l + r;
  const double bound = (3.0 * kEps + 16.0 * kEps * kEps) * (std::fabs(l) + std::fabs(r));
  if (std::isfinite(v) && (v > bound || -v > bound)) return sign_of(v);
  return dot4_exact(a, b, c, d);
}

int dot_sign(const Point& o, const Point& a, const Point& b) { return dot_sign4(a, o, b, o); }

int compare_squared_distance(const Point& a, const Point& b, const Point& c, const Point& d) {
  mpq_class dx1 = mpq_class(a.x) - mpq_class(b.x), dy1 = mpq_class(a.y) - mpq_class(b.y);
  mpq_class dx2 = mpq_class(c.x) - mpq_class(d.x), dy2 = mpq_class(c.y) - mpq_class(d.y);
  mpq_class v = dx1 * dx1 + dy1 * dy1 - dx2 * dx2 - dy2 * dy2;
  return sign_of(v);
}

bool on_segment(const Point& p, const Point& a, const Point& b) {
  if (orient2d(a, b, p) != 0) return false;
  return std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= p.y &&
         p.y <= std::max(a.y, b.y);
}

SegmentRelation segment_relation(const Point& a, const Point& b, const Point& c, const Point& d) {
  const int o1 = orient2d(a, b, c), o2 = orient2d(a, b, d);
  const int o3 = orient2d(c, d, a), o4 = orient2d(c, d, b);
  if (o1 == 0 && o2 == 0) {
    // Collinear: project on the dominant axis and intersect the intervals.
    const bool use_x = std::fabs(b.x - a.x) + std::fabs(d.x - c.x) >= std::fabs(b.y - a.y) + std::fabs(d.y - c.y);
    auto key = [&](const Point& p) { return use_x ? p.x : p.y; };
    double lo1 = std::min(key(a), key(b)), hi1 = std::max(key(a), key(b));
    double lo2 = std::min(key(c), key(d)), hi2 = std::max(key(c), key(d));
    double lo = std::max(lo1, lo2), hi = std::min(hi1, hi2);
    if (lo > hi) return SegmentRelation::disjoint;
    if (lo == hi) return SegmentRelation::touch;
    return SegmentRelation::overlap;
  }
  if (o1 * o2 > 0 || o3 * o4 > 0) return SegmentRelation::disjoint;
  if (o1 != 0 && o2 != 0 && o3 != 0 && o4 != 0) return SegmentRelation::cross;
  return SegmentRelation::touch;
}

double angle_deg(const Point& o, const Point& a, const Point& b) {
  const double ux = a.x - o.x, uy = a.y - o.y, vx = b.x - o.x, vy = b.y - o.y;
  const double c = ux * vx + uy * vy;
  const double s = ux * vy - uy * vx;
  return std::atan2(std::fabs(s), c) * 180.0 / M_PI;
}

}  // namespace nicemesh::geometry
