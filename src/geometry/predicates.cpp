#include "geometry/predicates.hpp"

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <limits>

namespace nicemesh::geometry {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

int sign_of(const mpq_class& q) { return sgn(q); }

// Error-free transformations (Dekker, Knuth; exact without FMA contraction,
// which the build disables). Used to certify that a double expression was
// evaluated without any rounding, which is the common case for quadtree
// points (dyadic with few significant bits) and avoids GMP there.
inline bool exact_diff(double a, double b, double& x) {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  return (bv - b) + (a - av) == 0 && std::isfinite(x);
}
inline void split(double a, double& hi, double& lo) {
  const double c = 134217729.0 * a;  // 2^27 + 1
  const double abig = c - a;
  hi = c - abig;
  lo = a - hi;
}
inline bool exact_product(double a, double b, double& x) {
  x = a * b;
  if (!std::isfinite(x) || std::fabs(a) > 1e150 || std::fabs(b) > 1e150) return false;
  double ahi, alo, bhi, blo;
  split(a, ahi, alo);
  split(b, bhi, blo);
  const double err1 = x - ahi * bhi;
  const double err2 = err1 - alo * bhi;
  const double err3 = err2 - ahi * blo;
  return alo * blo - err3 == 0;
}
// Sign of p*q - r*s (or + when plus) if every step is exact; 2 if unknown.
inline int exact_sign(double p, double q, double r, double s, bool plus) {
  double l, m;
  if (!exact_product(p, q, l) || !exact_product(r, s, m)) return 2;
  if (plus) m = -m;
  return (l > m) - (l < m);
}

int sign_of(double v) { return (v > 0) - (v < 0); }

// Exact sums of products by floating-point expansions (Shewchuk): every
// product is split exactly into two doubles, the terms are added into a
// nonoverlapping expansion without rounding, and the sign of the sum is the
// sign of its largest component. Valid while no product over- or
// underflows; outside that range (or for non-finite input) GMP decides.
class ExactSum {
 public:
  // Adds s * a * b (s = +1 or -1).
  void add_product(double a, double b, double s) {
    const double x = a * b;
    double ahi, alo, bhi, blo;
    split(a, ahi, alo);
    split(b, bhi, blo);
    const double err = alo * blo - (((x - ahi * bhi) - alo * bhi) - ahi * blo);
    grow(s * x);
    grow(s * err);
  }
  int sign() const {
    for (int i = n_ - 1; i >= 0; --i)
      if (e_[i] != 0) return e_[i] > 0 ? 1 : -1;
    return 0;
  }

 private:
  void grow(double b) {
    double q = b;
    int k = 0;
    for (int i = 0; i < n_; ++i) {
      const double hi = q + e_[i];
      const double bv = hi - q;
      const double av = hi - bv;
      const double lo = (q - av) + (e_[i] - bv);
      q = hi;
      if (lo != 0) e_[k++] = lo;
    }
    if (q != 0) e_[k++] = q;
    n_ = k;
  }
  double e_[40] = {};
  int n_ = 0;
};

// Products of these magnitudes neither overflow nor lose their error term
// to underflow.
bool expansion_safe(std::initializer_list<double> v) {
  for (double x : v)
    if (!std::isfinite(x) || std::fabs(x) > 1e100 || (x != 0 && std::fabs(x) < 1e-100)) return false;
  return true;
}

// One term s * a * b of an exact sum of products.
struct ProductTerm {
  double a, b, s;
};

// Exact sign of a sum of products: floating-point expansions while no
// product can over- or underflow, GMP otherwise.
int sign_of_products(std::initializer_list<ProductTerm> terms) {
  bool safe = true;
  for (const ProductTerm& t : terms) safe = safe && expansion_safe({t.a, t.b});
  if (safe) {
    ExactSum e;
    for (const ProductTerm& t : terms) e.add_product(t.a, t.b, t.s);
    return e.sign();
  }
  mpq_class v = 0;
  for (const ProductTerm& t : terms) v += mpq_class(t.a) * mpq_class(t.b) * static_cast<int>(t.s);
  return sign_of(v);
}

// Exact (b - a) x (c - a), expanded: bx cy - by cx - ax cy + ay cx + ax by - ay bx.
int orient_exact(const Point& a, const Point& b, const Point& c) {
  return sign_of_products(
      {{b.x, c.y, 1}, {b.y, c.x, -1}, {a.x, c.y, -1}, {a.y, c.x, 1}, {a.x, b.y, 1}, {a.y, b.x, -1}});
}

// Exact (a - b) . (c - d), expanded.
int dot4_exact(const Point& a, const Point& b, const Point& c, const Point& d) {
  return sign_of_products({{a.x, c.x, 1},
                           {a.x, d.x, -1},
                           {b.x, c.x, -1},
                           {b.x, d.x, 1},
                           {a.y, c.y, 1},
                           {a.y, d.y, -1},
                           {b.y, c.y, -1},
                           {b.y, d.y, 1}});
}

}  // namespace

namespace {
// Sign of a - b for doubles (exact).
int cmp(double a, double b) { return (a > b) - (a < b); }
}  // namespace

int orient2d(const Point& a, const Point& b, const Point& c) {
  const double l = (b.x - a.x) * (c.y - a.y);
  const double r = (b.y - a.y) * (c.x - a.x);
  const double det = l - r;
  // Shewchuk's bound for the simple filter (differences rounded too).
  const double bound = (3.0 * kEps + 16.0 * kEps * kEps) * (std::fabs(l) + std::fabs(r));
  if (det > bound || -det > bound) return sign_of(det);
  // One difference exactly zero (axis-parallel pieces, common in the
  // quadtree constructions): the sign is a product of two comparisons.
  if (b.x == a.x) return -cmp(b.y, a.y) * cmp(c.x, a.x);
  if (b.y == a.y) return cmp(b.x, a.x) * cmp(c.y, a.y);
  if (c.x == a.x) return cmp(b.x, a.x) * cmp(c.y, a.y);
  if (c.y == a.y) return -cmp(b.y, a.y) * cmp(c.x, a.x);
  double bx, by, cx, cy;
  if (exact_diff(b.x, a.x, bx) && exact_diff(b.y, a.y, by) && exact_diff(c.x, a.x, cx) &&
      exact_diff(c.y, a.y, cy)) {
    const int s = exact_sign(bx, cy, by, cx, false);
    if (s != 2) return s;
  }
  return orient_exact(a, b, c);
}

int dot_sign4(const Point& a, const Point& b, const Point& c, const Point& d) {
  const double l = (a.x - b.x) * (c.x - d.x);
  const double r = (a.y - b.y) * (c.y - d.y);
  const double v = l + r;
  const double bound = (3.0 * kEps + 16.0 * kEps * kEps) * (std::fabs(l) + std::fabs(r));
  if (std::isfinite(v) && (v > bound || -v > bound)) return sign_of(v);
  // One product exactly zero: the sign of the other, from comparisons.
  if (a.x == b.x || c.x == d.x) return cmp(a.y, b.y) * cmp(c.y, d.y);
  if (a.y == b.y || c.y == d.y) return cmp(a.x, b.x) * cmp(c.x, d.x);
  double ux, uy, vx, vy;
  if (exact_diff(a.x, b.x, ux) && exact_diff(a.y, b.y, uy) && exact_diff(c.x, d.x, vx) &&
      exact_diff(c.y, d.y, vy)) {
    const int s = exact_sign(ux, vx, uy, vy, true);
    if (s != 2) return s;
  }
  return dot4_exact(a, b, c, d);
}

int dot_sign(const Point& o, const Point& a, const Point& b) { return dot_sign4(a, o, b, o); }

namespace {
// sin^2(1e-7 degrees) = 3.0461741978...e-18, rounded down.
constexpr double kSin2RightAngleTolerance = 3.0461741e-18;
static_assert(kRightAngleToleranceDeg == 1e-7,
              "kSin2RightAngleTolerance belongs to a tolerance of 1e-7 degrees");
}  // namespace

bool obtuse_beyond_tolerance(const Point& o, const Point& a, const Point& b) {
  if (dot_sign(o, a, b) >= 0) return false;
  // Filter in long double (range enough for any squared double difference):
  // the ratio d^2 / (|u|^2 |v|^2) carries a relative error of a few ulps,
  // so 10 % margins around sin^2(tol) are certain.
  const long double ux = static_cast<long double>(a.x) - o.x, uy = static_cast<long double>(a.y) - o.y;
  const long double vx = static_cast<long double>(b.x) - o.x, vy = static_cast<long double>(b.y) - o.y;
  const long double d = ux * vx + uy * vy;
  const long double n = (ux * ux + uy * uy) * (vx * vx + vy * vy);
  if (std::isfinite(n) && n > 0) {
    const long double r = d * d / n;
    if (r > 1.1L * kSin2RightAngleTolerance) return true;
    if (r < 0.9L * kSin2RightAngleTolerance) return false;
  }
  const mpq_class qux = mpq_class(a.x) - mpq_class(o.x), quy = mpq_class(a.y) - mpq_class(o.y);
  const mpq_class qvx = mpq_class(b.x) - mpq_class(o.x), qvy = mpq_class(b.y) - mpq_class(o.y);
  const mpq_class qd = qux * qvx + quy * qvy;
  const mpq_class qn = (qux * qux + quy * quy) * (qvx * qvx + qvy * qvy);
  return qd * qd > mpq_class(kSin2RightAngleTolerance) * qn;
}

double largest_ulp(const Point& a, const Point& b) {
  const double largest = std::max({std::fabs(a.x), std::fabs(a.y), std::fabs(b.x), std::fabs(b.y)});
  int exponent = 0;
  std::frexp(largest, &exponent);  // largest = f 2^exponent, f in [0.5, 1)
  return std::max(std::ldexp(1.0, exponent - 53), std::numeric_limits<double>::denorm_min());
}

bool within_distance_of_segment(const Point& p, const Point& a, const Point& b, double delta) {
  if (dot_sign4(p, a, b, a) <= 0 || dot_sign4(p, b, a, b) <= 0) return false;
  const mpq_class dx = mpq_class(b.x) - mpq_class(a.x), dy = mpq_class(b.y) - mpq_class(a.y);
  const mpq_class cross = dx * (mpq_class(p.y) - mpq_class(a.y)) - dy * (mpq_class(p.x) - mpq_class(a.x));
  return cross * cross <= mpq_class(delta) * mpq_class(delta) * (dx * dx + dy * dy);
}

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
    const bool use_x =
        std::fabs(b.x - a.x) + std::fabs(d.x - c.x) >= std::fabs(b.y - a.y) + std::fabs(d.y - c.y);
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
