#include "regions/local_region.hpp"

#include "geometry/predicates.hpp"
#include "geometry/triangle_quality.hpp"

#include <algorithm>

namespace nicemesh::regions {
namespace {

using geometry::orient2d;
using geometry::SegmentRelation;

// Polygon triangulation by dynamic programming over the chain (Klincsek):
// best[i][j] is the best smallest angle of a triangulation of the chain
// i..j closed by the segment (j, i). A run of optional points on one straight
// side may be skipped: then (i, j) is a boundary edge.
class PolygonProgram {
 public:
  PolygonProgram(const std::vector<Point>& p, const std::vector<std::uint8_t>& optional)
      : p_(p), opt_(optional), n_(p.size()), best_(n_ * n_, kUnknown), arg_(n_ * n_, -1), diag_(n_ * n_, -1) {}

  // Point 0 must be mandatory. The chain closes with the edge (J, 0), where
  // the points after J (if any) are optional points on that edge, skipped.
  double solve() {
    double best = -1;
    if (n_ < 3) return best;
    for (std::size_t J = n_ - 1; J >= 2; --J) {
      if (J < n_ - 1 && (!opt_[J + 1] || orient2d(p_[J], p_[0], p_[J + 1]) != 0)) break;
      for (std::size_t k = 1; k < J; ++k) {
        const double q = geometry::nice_min_angle(p_[0], p_[k], p_[J]);
        if (q <= best) continue;
        const double v = std::min({q, value(0, k), value(k, J)});
        if (v > best) {
          best = v;
          close_j_ = J;
          close_k_ = k;
        }
      }
    }
    return best;
  }

  // Triangles of the solution and which points they use.
  void collect(std::vector<std::array<Point, 3>>& out, std::vector<std::uint8_t>& used) const {
    used.assign(n_, 0);
    out.push_back({p_[0], p_[close_k_], p_[close_j_]});
    collect(0, close_k_, out, used);
    collect(close_k_, close_j_, out, used);
  }

 private:
  static constexpr double kUnknown = -2;
  static constexpr double kEdge = 180;

  // The chain from i to j is one straight boundary side whose inner points
  // are all optional: skipping them, (i, j) is a boundary edge.
  bool skippable(std::size_t i, std::size_t j) const {
    if (j == i + 1) return true;
    for (std::size_t k = i + 1; k < j; ++k)
      if (!opt_[k] || orient2d(p_[i], p_[j], p_[k]) != 0) return false;
    return true;
  }

  bool in_cone(std::size_t i, std::size_t j) const {
    const Point& a = p_[i];
    const Point& prev = p_[(i + n_ - 1) % n_];
    const Point& next = p_[(i + 1) % n_];
    const Point& b = p_[j];
    if (orient2d(prev, a, next) >= 0) return orient2d(a, b, prev) > 0 && orient2d(b, a, next) > 0;
    return !(orient2d(a, b, next) >= 0 && orient2d(b, a, prev) >= 0);
  }

  // Is (i, j) a diagonal inside the polygon, meeting its boundary only at i
  // and j?
  bool diagonal(std::size_t i, std::size_t j) {
    int& d = diag_[i * n_ + j];
    if (d >= 0) return d != 0;
    bool ok = in_cone(i, j) && in_cone(j, i);
    for (std::size_t k = 0; ok && k < n_; ++k) {
      const std::size_t l = (k + 1) % n_;
      const SegmentRelation r = geometry::segment_relation(p_[i], p_[j], p_[k], p_[l]);
      if (k == i || k == j || l == i || l == j) {
        if (r == SegmentRelation::overlap) ok = false;
        // Touching at the shared endpoint is fine; touching elsewhere means
        // a boundary point on the diagonal.
        if (r == SegmentRelation::touch) {
          const Point& s = (k == i || k == j) ? p_[l] : p_[k];
          if (geometry::on_segment(s, p_[i], p_[j])) ok = false;
        }
      } else if (r != SegmentRelation::disjoint) {
        ok = false;
      }
    }
    d = ok ? 1 : 0;
    return ok;
  }

  double value(std::size_t i, std::size_t j) {
    double& b = best_[i * n_ + j];
    if (b != kUnknown) return b;
    if (skippable(i, j)) {
      b = kEdge;
      return b;
    }
    b = -1;
    if (!diagonal(i, j)) return b;
    for (std::size_t k = i + 1; k < j; ++k) {
      const double q = geometry::nice_min_angle(p_[i], p_[k], p_[j]);
      if (q <= b) continue;
      const double left = value(i, k);
      if (left <= b) continue;
      const double right = value(k, j);
      const double v = std::min({q, left, right});
      if (v > b) {
        b = v;
        arg_[i * n_ + j] = static_cast<std::int64_t>(k);
      }
    }
    return b;
  }

  void collect(std::size_t i, std::size_t j, std::vector<std::array<Point, 3>>& out,
               std::vector<std::uint8_t>& used) const {
    used[i] = used[j] = 1;
    const std::int64_t k = arg_[i * n_ + j];
    if (k < 0) return;  // a boundary edge (possibly over skipped points)
    const auto kk = static_cast<std::size_t>(k);
    out.push_back({p_[i], p_[kk], p_[j]});
    collect(i, kk, out, used);
    collect(kk, j, out, used);
  }

  const std::vector<Point>& p_;
  const std::vector<std::uint8_t>& opt_;
  std::size_t n_;
  std::vector<double> best_;
  std::vector<std::int64_t> arg_;
  std::vector<int> diag_;
  std::size_t close_j_ = 0, close_k_ = 0;
};

// Exact point-in-polygon (crossing number), false on the boundary.
bool strictly_inside(const Point& q, const std::vector<Point>& p) {
  bool in = false;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const Point& a = p[k];
    const Point& b = p[(k + 1) % p.size()];
    if (geometry::on_segment(q, a, b)) return false;
    if ((a.y > q.y) != (b.y > q.y)) {
      const int o = orient2d(a, b, q);
      if ((b.y > a.y) ? o > 0 : o < 0) in = !in;
    }
  }
  return in;
}

// The segment from interior point q to boundary point i meets the boundary
// only at i.
bool spoke(const Point& q, std::size_t i, const std::vector<Point>& p) {
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::size_t l = (k + 1) % p.size();
    const SegmentRelation r = geometry::segment_relation(q, p[i], p[k], p[l]);
    if (r == SegmentRelation::disjoint) continue;
    if (r == SegmentRelation::touch && (k == i || l == i)) {
      const Point& s = k == i ? p[l] : p[k];
      if (!geometry::on_segment(s, q, p[i])) continue;
    }
    return false;
  }
  return true;
}

LocalTriangulation search(const std::vector<Point>& p, const std::vector<std::uint8_t>& opt,
                          const std::vector<Point>& candidates, double good_enough);

}  // namespace

LocalTriangulation triangulate_local_region(const LocalRegion& region, double good_enough) {
  // The program starts at a mandatory point.
  const std::size_t n = region.boundary.size();
  std::size_t start = 0;
  while (start < n && region.boundary[start].optional) ++start;
  if (start == n) return {};
  std::vector<Point> p;
  std::vector<std::uint8_t> opt;
  for (std::size_t k = 0; k < n; ++k) {
    const RegionVertex& v = region.boundary[(start + k) % n];
    p.push_back(v.p);
    opt.push_back(v.optional ? 1 : 0);
  }
  LocalTriangulation best = search(p, opt, region.interior_candidates, good_enough);
  if (best.min_angle >= 0) {
    std::vector<std::uint8_t> used(n, 0);
    for (std::size_t k = 0; k < n; ++k) used[(start + k) % n] = best.used[k];
    best.used = std::move(used);
  }
  return best;
}

namespace {

LocalTriangulation search(const std::vector<Point>& p, const std::vector<std::uint8_t>& opt,
                          const std::vector<Point>& candidates, double good_enough) {
  const std::size_t n = p.size();
  LocalTriangulation best;
  {
    PolygonProgram prog(p, opt);
    best.min_angle = prog.solve();
    if (best.min_angle > 0) prog.collect(best.triangles, best.used);
  }
  if (best.min_angle >= good_enough) return best;

  // One interior point q, joined to boundary points i < j: the two polygons
  // i..j,q and j..i,q are triangulated on their own.
  for (const Point& q : candidates) {
    if (!strictly_inside(q, p)) continue;
    std::vector<std::uint8_t> ok(n, 0);
    for (std::size_t i = 0; i < n; ++i) ok[i] = spoke(q, i, p) ? 1 : 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!ok[i]) continue;
      for (std::size_t j = i + 2; j < n; ++j) {
        if (!ok[j] || (i == 0 && j == n - 1)) continue;
        std::vector<Point> p1(p.begin() + static_cast<std::ptrdiff_t>(i), p.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        std::vector<std::uint8_t> o1(opt.begin() + static_cast<std::ptrdiff_t>(i),
                                     opt.begin() + static_cast<std::ptrdiff_t>(j) + 1);
        p1.push_back(q);
        o1.push_back(0);
        o1.front() = o1[o1.size() - 2] = 0;
        PolygonProgram a(p1, o1);
        const double va = a.solve();
        if (va <= best.min_angle) continue;
        std::vector<Point> p2(p.begin() + static_cast<std::ptrdiff_t>(j), p.end());
        std::vector<std::uint8_t> o2(opt.begin() + static_cast<std::ptrdiff_t>(j), opt.end());
        p2.insert(p2.end(), p.begin(), p.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        o2.insert(o2.end(), opt.begin(), opt.begin() + static_cast<std::ptrdiff_t>(i) + 1);
        p2.push_back(q);
        o2.push_back(0);
        o2.front() = o2[o2.size() - 2] = 0;
        PolygonProgram b(p2, o2);
        const double vb = b.solve();
        const double v = std::min(va, vb);
        if (v <= best.min_angle) continue;
        best.min_angle = v;
        best.triangles.clear();
        std::vector<std::uint8_t> u1, u2;
        a.collect(best.triangles, u1);
        b.collect(best.triangles, u2);
        best.used.assign(n, 0);
        for (std::size_t k = 0; k + 1 < u1.size(); ++k) best.used[i + k] |= u1[k];
        for (std::size_t k = 0; k + 1 < u2.size(); ++k) best.used[(j + k) % n] |= u2[k];
      }
    }
    if (best.min_angle >= good_enough) break;
  }
  return best;
}

}  // namespace

}  // namespace nicemesh::regions
