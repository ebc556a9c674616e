// nicemesh_cgal_compare: nicemesh against CGAL's 2D Delaunay mesher
// (CGAL::refine_Delaunay_mesh_2 on a Constrained_Delaunay_triangulation_2)
// on the inputs nicemesh supports today, rectilinear domains with holes.
//
//   nicemesh_cgal_compare [--boundary-only] [FILE ...]
//                                          size comparison, default options
//   nicemesh_cgal_compare --speed [--runs N] [--target T] [--domain NAME]
//                                          throughput on the holes20 domain
//                                          (or disk5000, holes20-integer)
//
// Size mode: every file is read with nicemesh's own reader
// (nicemesh::io::read_domain, as the CLI does; --boundary-only as the CLI's
// option: interior points and CG:SHOP constraints left out, for both
// meshers) and meshed by
// nicemesh::mesh(domain, {}) and by CGAL with
// Delaunay_mesh_size_criteria_2(0.125, 0): the aspect bound
// B = 1/(4 sin^2 theta) = 0.125 is CGAL's default, theta ~ 20.7 degrees, and
// 0 means no size bound, so both meshers make the smallest mesh their
// quality rules allow. Without FILE arguments: every `*ortho*.instance.json`
// of <source>/../shared/data/cgshop2025/{instances,examples} and every
// <source>/examples/*.poly.
//
// Speed mode: the default benchmark domain of nicemesh_bench (holes20),
// meshed by nicemesh at the max_size H that nicemesh_bench's size search
// picks for >= T triangles (default 1e6), and by CGAL with
// Delaunay_mesh_size_criteria_2(0.125, H) (H bounds CGAL's edge lengths too)
// and with (0.125, H_cgal), H_cgal chosen so that CGAL's mesh has about as
// many triangles as nicemesh's (throughput depends on the mesh size).
//
// CGAL's time covers building the constrained triangulation, marking the
// domain and refining; nicemesh's covers the nicemesh::mesh() call. Both run
// in this process, one after the other, best of --runs (default 3) in speed
// mode and a single run each in size mode.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <limits>
#include <nicemesh/nicemesh.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bench_domain.hpp"
#include "io/formats.hpp"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
// The int is the nesting level of the face (0 outside, 1 inside the outer
// ring, 2 inside a hole, ...), used only while marking the domain.
using Fb_info = CGAL::Triangulation_face_base_with_info_2<int, K>;
using Fb_constrained = CGAL::Constrained_triangulation_face_base_2<K, Fb_info>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K, Fb_constrained>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Face_handle = CDT::Face_handle;

// CGAL's default aspect bound: B = 1/(4 sin^2 theta), theta ~ 20.7 degrees.
constexpr double kCgalAspectBound = 0.125;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct MeshStats {
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  double seconds = 0;
  double min_angle_deg = 0;
  double max_angle_deg = 0;
  double area = 0;    // summed triangle areas: both meshes must cover the domain
  std::string error;  // empty: the mesh was computed
};

double triangle_area(double ax, double ay, double bx, double by, double cx, double cy) {
  return 0.5 * std::abs((bx - ax) * (cy - ay) - (by - ay) * (cx - ax));
}

// Angle at `a` of the triangle (a, b, c), in degrees.
double angle_deg(const K::Point_2& a, const K::Point_2& b, const K::Point_2& c) {
  const double ux = b.x() - a.x(), uy = b.y() - a.y();
  const double vx = c.x() - a.x(), vy = c.y() - a.y();
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180.0 / M_PI;
}

// Marks the faces of `cdt` inside the domain (set_in_domain). With hole
// seeds (Triangle-style PSLG input): everything but the component of the
// infinite face and the components of the seeds, crossing no constraint.
// Without seeds (rings, CG:SHOP): by nesting-level parity, counted in
// constrained edges crossed from the infinite face; odd levels are inside.
void mark_domain(CDT& cdt, const std::vector<nicemesh::Point>& hole_seeds) {
  for (Face_handle f : cdt.all_face_handles()) {
    f->info() = -1;
    f->set_in_domain(false);
  }
  // Flood fills the component of `start` (not crossing constraints) with
  // `level`; neighbours across a constraint go to `border`.
  auto flood = [&](Face_handle start, int level, std::deque<CDT::Edge>& border) {
    if (start->info() != -1) return;
    std::deque<Face_handle> queue{start};
    start->info() = level;
    while (!queue.empty()) {
      const Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        const Face_handle n = f->neighbor(i);
        if (n->info() != -1) continue;
        if (cdt.is_constrained(CDT::Edge(f, i))) {
          border.push_back(CDT::Edge(f, i));
        } else {
          n->info() = level;
          queue.push_back(n);
        }
      }
    }
  };
  std::deque<CDT::Edge> border;
  if (!hole_seeds.empty()) {
    flood(cdt.infinite_face(), 0, border);
    for (const nicemesh::Point& s : hole_seeds) {
      const Face_handle f = cdt.locate(K::Point_2(s.x, s.y));
      if (f != Face_handle() && !cdt.is_infinite(f)) flood(f, 0, border);
    }
    for (Face_handle f : cdt.finite_face_handles()) f->set_in_domain(f->info() == -1);
    return;
  }
  flood(cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    const CDT::Edge e = border.front();
    border.pop_front();
    const Face_handle n = e.first->neighbor(e.second);
    if (n->info() == -1) flood(n, e.first->info() + 1, border);
  }
  for (Face_handle f : cdt.finite_face_handles()) f->set_in_domain(f->info() % 2 == 1);
}

MeshStats mesh_with_cgal(const nicemesh::Domain& domain, double size_bound) {
  MeshStats stats;
  try {
    const auto t0 = std::chrono::steady_clock::now();
    CDT cdt;
    std::vector<CDT::Vertex_handle> handles;
    handles.reserve(domain.points.size());
    for (const nicemesh::Point& p : domain.points) handles.push_back(cdt.insert(K::Point_2(p.x, p.y)));
    for (const nicemesh::Segment& s : domain.segments)
      if (handles[s.a] != handles[s.b]) cdt.insert_constraint(handles[s.a], handles[s.b]);
    mark_domain(cdt, domain.holes);
    // domain_specified = true: keep the marks set above.
    CGAL::refine_Delaunay_mesh_2(cdt, Criteria(kCgalAspectBound, size_bound), true);
    stats.seconds = seconds_since(t0);
    stats.vertices = cdt.number_of_vertices();
    stats.min_angle_deg = 180;
    for (Face_handle f : cdt.finite_face_handles()) {
      if (!f->is_in_domain()) continue;
      ++stats.triangles;
      const K::Point_2 &p = f->vertex(0)->point(), &q = f->vertex(1)->point(), &r = f->vertex(2)->point();
      stats.area += triangle_area(p.x(), p.y(), q.x(), q.y(), r.x(), r.y());
      for (int i = 0; i < 3; ++i) {
        const double a = angle_deg(f->vertex(i)->point(), f->vertex((i + 1) % 3)->point(),
                                   f->vertex((i + 2) % 3)->point());
        stats.min_angle_deg = std::min(stats.min_angle_deg, a);
        stats.max_angle_deg = std::max(stats.max_angle_deg, a);
      }
    }
  } catch (const std::exception& e) {
    stats.error = e.what();
  }
  return stats;
}

MeshStats mesh_with_nicemesh(const nicemesh::Domain& domain, double max_size) {
  MeshStats stats;
  try {
    nicemesh::Options options;
    options.max_size = max_size;
    const auto t0 = std::chrono::steady_clock::now();
    const nicemesh::Result result = nicemesh::mesh(domain, options);
    stats.seconds = seconds_since(t0);
    stats.triangles = result.mesh.triangles.size();
    stats.vertices = result.mesh.vertices.size();
    stats.min_angle_deg = result.report.min_angle_deg;
    stats.max_angle_deg = result.report.max_angle_deg;
    for (const auto& t : result.mesh.triangles) {
      const nicemesh::Point &p = result.mesh.vertices[t[0]], &q = result.mesh.vertices[t[1]],
                            &r = result.mesh.vertices[t[2]];
      stats.area += triangle_area(p.x, p.y, q.x, q.y, r.x, r.y);
    }
  } catch (const std::exception& e) {
    stats.error = e.what();
  }
  return stats;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<std::string> default_inputs() {
  namespace fs = std::filesystem;
  const fs::path source(NICEMESH_SOURCE_DIR);
  std::vector<std::string> files;
  for (const char* sub : {"instances", "examples"}) {
    const fs::path dir = source / ".." / "shared" / "data" / "cgshop2025" / sub;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<std::string> here;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
      const std::string name = e.path().filename().string();
      const std::string suffix = ".instance.json";
      if (name.find("ortho") != std::string::npos && name.size() > suffix.size() &&
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        here.push_back(e.path().lexically_normal().string());
    }
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  std::vector<std::string> polys;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(source / "examples", ec))
    if (e.path().extension() == ".poly") polys.push_back(e.path().lexically_normal().string());
  std::sort(polys.begin(), polys.end());
  files.insert(files.end(), polys.begin(), polys.end());
  return files;
}

std::string angles(const MeshStats& s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f .. %.1f", s.min_angle_deg, s.max_angle_deg);
  return buf;
}

int run_sizes(std::vector<std::string> files, const nicemesh::io::ReadOptions& read) {
  if (files.empty()) files = default_inputs();
  if (files.empty()) {
    std::fprintf(stderr, "nicemesh_cgal_compare: no input files (none given, none found by default)\n");
    return 2;
  }
  std::printf("nicemesh: nicemesh::mesh(domain, {}) (default options: no size bound)\n");
  std::printf(
      "CGAL %s: refine_Delaunay_mesh_2, Delaunay_mesh_size_criteria_2(%.3f, 0)"
      " (~20.7 deg min angle, no size bound)\n\n",
      CGAL_VERSION_STR, kCgalAspectBound);
  std::printf(
      "| input | input vertices | nicemesh triangles | CGAL triangles | ratio ours/CGAL |"
      " nicemesh ms | CGAL ms | nicemesh angles | CGAL angles |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  std::vector<double> ratios;
  std::vector<std::string> failures;
  for (const std::string& file : files) {
    const std::string name = std::filesystem::path(file).filename().string();
    nicemesh::Domain domain;
    try {
      std::vector<std::string> notes;
      domain = nicemesh::io::read_domain(file, read, notes);
      for (const std::string& note : notes) std::fprintf(stderr, "note: %s\n", note.c_str());
    } catch (const std::exception& e) {
      std::printf("| %s | - | read failed | - | - | - | - | - | - |\n", name.c_str());
      failures.push_back(name + ": read: " + e.what());
      continue;
    }
    const MeshStats ours = mesh_with_nicemesh(domain, 0);
    const MeshStats cgal = mesh_with_cgal(domain, 0);
    if (!ours.error.empty()) failures.push_back(name + ": nicemesh: " + ours.error);
    if (!cgal.error.empty()) failures.push_back(name + ": CGAL: " + cgal.error);
    const bool both = ours.error.empty() && cgal.error.empty() && cgal.triangles > 0;
    const double ratio = both ? static_cast<double>(ours.triangles) / static_cast<double>(cgal.triangles) : 0;
    if (both) ratios.push_back(ratio);
    // Same domain, same area: a mismatch means CGAL's domain marking (or a
    // mesher) is wrong, and the counts are not comparable.
    if (ours.error.empty() && cgal.error.empty() &&
        std::abs(ours.area - cgal.area) > 1e-9 * std::max(ours.area, cgal.area)) {
      char buf[160];
      std::snprintf(buf, sizeof buf, ": areas differ: nicemesh %.17g, CGAL %.17g", ours.area, cgal.area);
      failures.push_back(name + buf);
    }
    const std::string ours_tri = ours.error.empty() ? std::to_string(ours.triangles) : "failed";
    const std::string cgal_tri = cgal.error.empty() ? std::to_string(cgal.triangles) : "failed";
    char ratio_text[32] = "-";
    if (both) std::snprintf(ratio_text, sizeof ratio_text, "%.2f", ratio);
    std::printf("| %s | %zu | %s | %s | %s | %.2f | %.2f | %s | %s |\n", name.c_str(), domain.points.size(),
                ours_tri.c_str(), cgal_tri.c_str(), ratio_text, 1e3 * ours.seconds, 1e3 * cgal.seconds,
                ours.error.empty() ? angles(ours).c_str() : "-",
                cgal.error.empty() ? angles(cgal).c_str() : "-");
    std::fflush(stdout);
  }
  std::printf("\nmedian ratio ours/CGAL (triangles): %.3f over %zu of %zu inputs\n", median(ratios),
              ratios.size(), files.size());
  for (const std::string& f : failures) std::printf("  failure: %s\n", f.c_str());
  return failures.empty() ? 0 : 1;
}

// Best (fastest) of `runs` meshes by `mesh_at`; the error of the first
// failing run, if any.
template <typename MeshFn>
MeshStats best_of(int runs, MeshFn mesh_at) {
  MeshStats best;
  for (int i = 0; i < runs; ++i) {
    const MeshStats s = mesh_at();
    if (!s.error.empty()) return s;
    if (i == 0 || s.seconds < best.seconds) best = s;
  }
  return best;
}

int run_speed(int runs, std::size_t target, const std::string& name) {
  nicemesh::Domain domain;
  std::string description;
  if (!nicemesh::bench::named_domain(name, domain, description)) {
    std::fprintf(stderr, "nicemesh_cgal_compare: unknown --domain '%s'\n", name.c_str());
    return 2;
  }
  std::printf("domain: %s: %s (%zu vertices, %zu segments)\n", name.c_str(), description.c_str(),
              domain.points.size(), domain.segments.size());
  const nicemesh::bench::SizeSearch found =
      nicemesh::bench::find_max_size(target, nicemesh::bench::first_guess_for(domain, target), [&](double s) {
        nicemesh::bench::Trial trial;
        const MeshStats m = mesh_with_nicemesh(domain, s);
        trial.triangles = m.triangles;
        trial.error = m.error;
        return trial;
      });
  for (const nicemesh::bench::Trial& t : found.trials)
    if (!t.error.empty()) std::printf("  size search: max_size %.6g: %s\n", t.max_size, t.error.c_str());
  if (found.triangles == 0) {
    std::printf("FAILED: no max_size gave a nicemesh mesh with >= %zu triangles\n", target);
    return 1;
  }
  const double h = found.max_size;
  std::printf("size bound H = %.6g (nicemesh_bench's search for >= %zu triangles; %zu meshes tried)\n", h,
              target, found.trials.size());
  std::printf(
      "nicemesh: max_size = H; CGAL %s: Delaunay_mesh_size_criteria_2(%.3f, H or H_cgal); best of %d "
      "runs\n\n",
      CGAL_VERSION_STR, kCgalAspectBound, runs);

  const MeshStats ours = best_of(runs, [&] { return mesh_with_nicemesh(domain, h); });
  if (!ours.error.empty()) {
    std::printf("FAILED: nicemesh at max_size H: %s\n", ours.error.c_str());
    return 1;
  }
  const MeshStats cgal_same_h = best_of(runs, [&] { return mesh_with_cgal(domain, h); });
  // At the same H CGAL makes far fewer triangles (its triangles may reach
  // edge length H, nicemesh's quadtree cells are smaller), and throughput
  // depends on the mesh size: also time CGAL at a bound H_cgal whose mesh
  // has about nicemesh's triangle count (count ~ 1/size^2: scale by the
  // square root of the count ratio until within 5 %, at most 4 meshes).
  double h_cgal = h;
  if (cgal_same_h.error.empty() && cgal_same_h.triangles > 0) {
    std::size_t count = cgal_same_h.triangles;
    for (int step = 0; step < 4; ++step) {
      const double ratio = static_cast<double>(count) / static_cast<double>(ours.triangles);
      if (std::abs(ratio - 1) < 0.05) break;
      h_cgal *= std::sqrt(ratio);
      const MeshStats trial = mesh_with_cgal(domain, h_cgal);
      if (!trial.error.empty() || trial.triangles == 0) break;
      count = trial.triangles;
    }
  }
  const MeshStats cgal_same_count = best_of(runs, [&] { return mesh_with_cgal(domain, h_cgal); });

  char same_h_label[64], same_count_label[64], ours_label[64];
  std::snprintf(ours_label, sizeof ours_label, "nicemesh, max_size H = %.4g", h);
  std::snprintf(same_h_label, sizeof same_h_label, "CGAL, size bound H = %.4g", h);
  std::snprintf(same_count_label, sizeof same_count_label, "CGAL, size bound H_cgal = %.4g", h_cgal);
  std::printf("| mesher | triangles | vertices | seconds | triangles/s | angles (deg) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|\n");
  int status = 0;
  const std::pair<const char*, const MeshStats*> rows[] = {
      {ours_label, &ours}, {same_h_label, &cgal_same_h}, {same_count_label, &cgal_same_count}};
  for (const auto& [name, s] : rows) {
    if (!s->error.empty()) {
      std::printf("| %s | failed: %s | | | | |\n", name, s->error.c_str());
      status = 1;
      continue;
    }
    std::printf("| %s | %zu | %zu | %.3f | %.0f | %s |\n", name, s->triangles, s->vertices, s->seconds,
                s->seconds > 0 ? static_cast<double>(s->triangles) / s->seconds : 0.0, angles(*s).c_str());
  }
  auto tps = [](const MeshStats& m) {
    return m.seconds > 0 ? static_cast<double>(m.triangles) / m.seconds : 0.0;
  };
  std::printf("\n");
  for (const auto& [label, c] :
       {std::pair<const char*, const MeshStats*>{"same H", &cgal_same_h},
        std::pair<const char*, const MeshStats*>{"comparable count (H_cgal)", &cgal_same_count}}) {
    if (!c->error.empty() || tps(*c) <= 0) continue;
    std::printf("%-26s throughput ratio ours/CGAL %.3f, triangle ratio %.2f, wall time ratio %.2f\n", label,
                tps(ours) / tps(*c), static_cast<double>(ours.triangles) / static_cast<double>(c->triangles),
                ours.seconds / c->seconds);
  }
  return status;
}

void usage() {
  std::fprintf(stderr,
               "usage: nicemesh_cgal_compare [--boundary-only] [FILE ...]\n"
               "       nicemesh_cgal_compare --speed [--runs N] [--target TRIANGLES] [--domain NAME]\n"
               "  FILE ...: meshed by nicemesh (default options) and CGAL (aspect bound 0.125, no size\n"
               "  bound); default: the rectilinear CG:SHOP 2025 instances (*ortho*) and examples/*.poly.\n"
               "  --boundary-only: read the FILEs as nicemesh --boundary-only does (the rings alone).\n"
               "  --speed: the holes20 benchmark domain at the nicemesh_bench size bound H (>= 1e6\n"
               "  triangles by default), CGAL with the same edge-length bound H; --domain picks another\n"
               "  of nicemesh_bench's domains (holes20-integer, disk5000).\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool speed = false;
  std::string domain_name = "holes20";
  int runs = 3;
  std::size_t target = 1000000;
  std::vector<std::string> files;
  nicemesh::io::ReadOptions read;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--speed") {
      speed = true;
    } else if (arg == "--boundary-only") {
      read.boundary_only = true;
    } else if (arg == "--domain" && i + 1 < argc) {
      domain_name = argv[++i];
    } else if (arg == "--runs" && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
      if (runs < 1) {
        usage();
        return 2;
      }
    } else if (arg == "--target" && i + 1 < argc) {
      target = static_cast<std::size_t>(std::atof(argv[++i]));
      if (target == 0) {
        usage();
        return 2;
      }
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] != '-') {
      files.push_back(arg);
    } else {
      usage();
      return 2;
    }
  }
  try {
    return speed ? run_speed(runs, target, domain_name) : run_sizes(files, read);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nicemesh_cgal_compare: %s\n", e.what());
    return 1;
  }
}
