#include "bench_domain.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace nicemesh::bench {

namespace {

std::vector<std::vector<Point>> hole_grid(int holes, bool integer) {
  std::vector<std::vector<Point>> rings;
  rings.push_back({{0, 0}, {1000, 0}, {1000, 1000}, {0, 1000}});
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 5 && static_cast<int>(rings.size()) <= holes; ++col) {
      // Columns 191.7 apart, rows 233.3 apart; sizes grow a little along the
      // grid so the holes are not translates of each other. The largest
      // reaches x = 908.1, y = 851.6: all stay inside and apart.
      const double x0 = 37.3 + 191.7 * col;
      const double y0 = 53.9 + 233.3 * row;
      const double w = 41.7 + 13.1 * col + 3.3 * row;
      const double h = 57.1 + 9.7 * row + 2.9 * col;
      const double x1 = x0 + w, y1 = y0 + h;
      if (integer)
        rings.push_back({{std::round(x0), std::round(y0)},
                         {std::round(x1), std::round(y0)},
                         {std::round(x1), std::round(y1)},
                         {std::round(x0), std::round(y1)}});
      else
        rings.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
    }
  }
  return rings;
}

// A regular n-gon of radius r around (cx, cy) from angle phase, counter-
// clockwise, or clockwise (reversed) for a hole.
std::vector<Point> ngon(int n, double cx, double cy, double r, double phase, bool hole) {
  std::vector<Point> ring;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * std::numbers::pi * i / n;
    ring.push_back({cx + r * std::cos(t), cy + r * std::sin(t)});
  }
  if (hole) std::reverse(ring.begin(), ring.end());
  return ring;
}

// Issue 3's speed domain for the general engine: a disk drawn as a
// 4000-gon of radius 1000 with a 5 x 4 grid of 50-gon holes of radius 60
// (5,000 vertices, every edge slanted but the few at the axes, every
// vertex nearly straight). Each hole starts at its own angle, so no two
// are translates on the grid.
std::vector<std::vector<Point>> disk_grid() {
  std::vector<std::vector<Point>> rings{ngon(4000, 0, 0, 1000, 0, false)};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 4; ++j)
      rings.push_back(ngon(50, -560 + 280 * i, -420 + 280 * j, 60, 0.37 * i + 0.11 * j, true));
  return rings;
}

}  // namespace

Domain square_with_holes(int holes) { return Domain::from_rings(hole_grid(holes, false)); }

bool named_domain(const std::string& name, Domain& domain, std::string& description) {
  if (name == "holes20") {
    domain = Domain::from_rings(hole_grid(kGridHoles, false));
    description = "square 1000 x 1000 with 20 rectangular holes at non-dyadic coordinates";
    return true;
  }
  if (name == "holes20-integer") {
    domain = Domain::from_rings(hole_grid(kGridHoles, true));
    description = "square 1000 x 1000 with 20 rectangular holes, coordinates rounded to integers";
    return true;
  }
  if (name == "disk5000") {
    domain = Domain::from_rings(disk_grid());
    description = "4000-gon of radius 1000 with 20 50-gon holes of radius 60 (5,000 vertices, slanted edges)";
    return true;
  }
  return false;
}

double first_guess_for(const Domain& domain, std::size_t target) {
  double lo_x = std::numeric_limits<double>::infinity(), hi_x = -lo_x;
  double lo_y = lo_x, hi_y = -lo_x;
  for (const Point& p : domain.points) {
    lo_x = std::min(lo_x, p.x);
    hi_x = std::max(hi_x, p.x);
    lo_y = std::min(lo_y, p.y);
    hi_y = std::max(hi_y, p.y);
  }
  const double area = std::max(hi_x - lo_x, 1e-300) * std::max(hi_y - lo_y, 1e-300);
  // Interior cells of side max_size/3 fan into 4..8 triangles each.
  const double cell = std::sqrt(area * 6.0 / static_cast<double>(std::max<std::size_t>(target, 1)));
  return 3.0 * cell;
}

SizeSearch find_max_size(std::size_t target, double first_guess,
                         const std::function<Trial(double)>& mesh_at) {
  SizeSearch best;
  const Trial* last = nullptr;
  auto measure = [&](double s) {
    best.trials.push_back(mesh_at(s));
    best.trials.back().max_size = s;
    last = &best.trials.back();
    const bool better = best.triangles == 0 || last->triangles < best.triangles;
    if (last->error.empty() && last->triangles >= target && better) {
      best.max_size = s;
      best.triangles = last->triangles;
    }
  };
  auto near_target = [&] {
    return last->error.empty() && last->triangles >= target &&
           static_cast<double>(last->triangles) < 1.15 * static_cast<double>(target);
  };
  // Scale by the square root of the count ratio (count ~ 1/size^2): three
  // sizes in all, fewer when one lands just above the target.
  double size = first_guess;
  for (int step = 0; step < 3; ++step) {
    if (step > 0) {
      if (!last->error.empty())
        size *= 0.9;  // the engine threw: try a nearby size
      else if (last->triangles == 0)
        size *= 0.5;
      else
        size *= std::sqrt(static_cast<double>(last->triangles) / static_cast<double>(target));
    }
    measure(size);
    if (near_target()) break;
  }
  // The count is a step function: if no size met the target yet, shrink
  // until one does (each step crosses at most one dyadic level). Stop at a
  // quarter of the first guess (16x its triangles): below that the engine is
  // failing, not the search, and the meshes get huge.
  for (int step = 0; step < 6 && best.triangles == 0 && size * 0.8 >= 0.25 * first_guess; ++step) {
    size *= 0.8;
    measure(size);
  }
  return best;
}

}  // namespace nicemesh::bench
