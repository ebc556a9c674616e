// nicemesh_bench: meshes a rectilinear domain with holes to at least one
// million triangles and prints the throughput (triangles per second) and the
// peak memory (bytes per triangle) against the project's targets.
//
//   nicemesh_bench [--target N] [DOMAIN_FILE]   one size, 3 timed runs
//   nicemesh_bench --sizes [DOMAIN_FILE]        ~1e5, 1e6, 4e6 triangles
//
// Without DOMAIN_FILE the domain is generated in code (bench_domain.cpp).
// Every mesh is computed in a forked child process: VmHWM (the peak resident
// set) is per process, so a fresh child per measurement gives every run the
// same baseline and the parent never holds a mesh. Only the nicemesh::mesh()
// call is timed.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <nicemesh/nicemesh.hpp>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "bench_domain.hpp"
#include "io/formats.hpp"

namespace {

using nicemesh::Domain;
using nicemesh::Options;

// Targets of the design notes (G5 and the memory budget).
constexpr double kTargetTrianglesPerSecond = 2e6;
constexpr double kTargetBytesPerTriangle = 100;

// What one child reports about one mesh.
struct Run {
  double seconds = 0;
  long baseline_rss_bytes = 0;  // VmRSS just before nicemesh::mesh()
  long peak_rss_bytes = 0;      // VmHWM just after it
  std::size_t triangles = 0;
  std::size_t vertices = 0;
  std::size_t steiner_points = 0;
  double min_angle_deg = 0;
  double max_angle_deg = 0;
  std::vector<std::pair<std::string, double>> stage_seconds;

  long peak_increase_bytes() const { return peak_rss_bytes - baseline_rss_bytes; }
  double bytes_per_triangle() const {
    return triangles == 0 ? 0 : static_cast<double>(peak_increase_bytes()) / static_cast<double>(triangles);
  }
  double triangles_per_second() const { return seconds > 0 ? static_cast<double>(triangles) / seconds : 0; }
};

// A /proc/self/status field in bytes ("VmRSS:  1234 kB"), -1 if absent.
long status_bytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while (std::getline(in, line)) {
    if (line.compare(0, n, field) == 0 && line.size() > n && line[n] == ':') {
      return std::atol(line.c_str() + n + 1) * 1024;
    }
  }
  return -1;
}

// Runs in the child: meshes once and returns the report as JSON text.
std::string mesh_once(const Domain& domain, const Options& options) {
  nlohmann::json out;
  try {
    // Reset the peak to the current RSS (Linux >= 4.0); a fresh child's peak
    // is its RSS at fork anyway, this only makes it independent of that.
    if (std::FILE* f = std::fopen("/proc/self/clear_refs", "w")) {
      std::fputs("5", f);
      std::fclose(f);
    }
    const long baseline = status_bytes("VmRSS");
    const auto t0 = std::chrono::steady_clock::now();
    const nicemesh::Result result = nicemesh::mesh(domain, options);
    const auto t1 = std::chrono::steady_clock::now();
    const long peak = status_bytes("VmHWM");
    out["seconds"] = std::chrono::duration<double>(t1 - t0).count();
    out["baseline_rss_bytes"] = baseline;
    out["peak_rss_bytes"] = peak;
    out["triangles"] = result.mesh.triangles.size();
    out["vertices"] = result.mesh.vertices.size();
    out["steiner_points"] = result.report.steiner_points;
    out["min_angle_deg"] = result.report.min_angle_deg;
    out["max_angle_deg"] = result.report.max_angle_deg;
    nlohmann::json stages = nlohmann::json::array();
    for (const auto& s : result.report.stage_seconds) stages.push_back({s.stage, s.seconds});
    out["stages"] = stages;
  } catch (const std::exception& e) {
    out["error"] = e.what();
  }
  return out.dump();
}

// Meshes in a forked child and returns what it measured; throws
// std::runtime_error with the engine's message if the child failed.
Run run_in_child(const Domain& domain, const Options& options) {
  // Nothing buffered may be inherited by the child.
  std::fflush(stdout);
  std::fflush(stderr);
  int fds[2];
  if (pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    close(fds[0]);
    const std::string text = mesh_once(domain, options);
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t w = write(fds[1], text.data() + done, text.size() - done);
      if (w <= 0) _exit(3);
      done += static_cast<std::size_t>(w);
    }
    close(fds[1]);
    _exit(0);
  }
  close(fds[1]);
  std::string text;
  char buf[4096];
  for (;;) {
    const ssize_t r = read(fds[0], buf, sizeof buf);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    text.append(buf, static_cast<std::size_t>(r));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || text.empty()) {
    std::ostringstream msg;
    msg << "the meshing child process failed (";
    if (WIFSIGNALED(status))
      msg << "killed by signal " << WTERMSIG(status);
    else
      msg << "exit status " << WEXITSTATUS(status);
    msg << ") at max_size " << options.max_size;
    throw std::runtime_error(msg.str());
  }
  const nlohmann::json j = nlohmann::json::parse(text);
  if (j.contains("error")) {
    std::ostringstream msg;
    msg << "nicemesh::mesh threw at max_size " << options.max_size << ": " << j["error"].get<std::string>();
    throw std::runtime_error(msg.str());
  }
  Run run;
  run.seconds = j["seconds"];
  run.baseline_rss_bytes = j["baseline_rss_bytes"];
  run.peak_rss_bytes = j["peak_rss_bytes"];
  run.triangles = j["triangles"];
  run.vertices = j["vertices"];
  run.steiner_points = j["steiner_points"];
  run.min_angle_deg = j["min_angle_deg"];
  run.max_angle_deg = j["max_angle_deg"];
  for (const auto& s : j["stages"])
    run.stage_seconds.emplace_back(s[0].get<std::string>(), s[1].get<double>());
  return run;
}

Options options_for(double max_size) {
  Options o;
  o.max_size = max_size;
  return o;
}

// The size search, meshing in children; prints every trial on which the
// engine threw (the message names the ring and where).
nicemesh::bench::SizeSearch search(const Domain& domain, std::size_t target) {
  const nicemesh::bench::SizeSearch found =
      nicemesh::bench::find_max_size(target, nicemesh::bench::first_guess_for(domain, target), [&](double s) {
        nicemesh::bench::Trial trial;
        try {
          trial.triangles = run_in_child(domain, options_for(s)).triangles;
        } catch (const std::exception& e) {
          trial.error = e.what();
        }
        return trial;
      });
  for (const nicemesh::bench::Trial& t : found.trials)
    if (!t.error.empty()) std::printf("  size search: %s\n", t.error.c_str());
  return found;
}

// Index of the fastest run and the median time of `runs` (non-empty).
std::size_t fastest(const std::vector<Run>& runs) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < runs.size(); ++i)
    if (runs[i].seconds < runs[best].seconds) best = i;
  return best;
}
double median_seconds(const std::vector<Run>& runs) {
  std::vector<double> t;
  for (const Run& r : runs) t.push_back(r.seconds);
  std::sort(t.begin(), t.end());
  const std::size_t n = t.size();
  return n % 2 == 1 ? t[n / 2] : 0.5 * (t[n / 2 - 1] + t[n / 2]);
}
double median_bytes_per_triangle(const std::vector<Run>& runs) {
  std::vector<double> b;
  for (const Run& r : runs) b.push_back(r.bytes_per_triangle());
  std::sort(b.begin(), b.end());
  const std::size_t n = b.size();
  return n % 2 == 1 ? b[n / 2] : 0.5 * (b[n / 2 - 1] + b[n / 2]);
}

void print_domain(const std::string& name, const Domain& d) {
  std::printf("domain: %s (%zu vertices, %zu segments)\n", name.c_str(), d.points.size(), d.segments.size());
}

int run_single(const Domain& domain, std::size_t target) {
  const nicemesh::bench::SizeSearch found = search(domain, target);
  if (found.triangles == 0) {
    std::printf("FAILED: no max_size tried gave a mesh with >= %zu triangles (%zu meshes tried)\n", target,
                found.trials.size());
    return 1;
  }
  std::printf("size search: max_size = %.6g gives %zu triangles (target >= %zu, %zu meshes)\n\n",
              found.max_size, found.triangles, target, found.trials.size());

  constexpr int kRuns = 3;
  std::vector<Run> runs;
  for (int i = 0; i < kRuns; ++i) runs.push_back(run_in_child(domain, options_for(found.max_size)));

  std::printf("%-6s %10s %14s %16s %16s %14s\n", "run", "seconds", "triangles/s", "baseline RSS MB",
              "peak incr. MB", "bytes/triangle");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const Run& r = runs[i];
    std::printf("%-6zu %10.3f %14.0f %16.1f %16.1f %14.1f\n", i + 1, r.seconds, r.triangles_per_second(),
                static_cast<double>(r.baseline_rss_bytes) / 1048576.0,
                static_cast<double>(r.peak_increase_bytes()) / 1048576.0, r.bytes_per_triangle());
  }
  const Run& best = runs[fastest(runs)];
  const double median = median_seconds(runs);
  const double tps_best = best.triangles_per_second();
  const double tps_median = median > 0 ? static_cast<double>(best.triangles) / median : 0;
  const double bpt = median_bytes_per_triangle(runs);
  std::printf("%-6s %10.3f %14.0f\n", "best", best.seconds, tps_best);
  std::printf("%-6s %10.3f %14.0f %16s %16s %14.1f\n\n", "median", median, tps_median, "", "", bpt);

  std::printf("mesh: %zu triangles, %zu vertices (%zu Steiner points), angles %.2f .. %.2f degrees\n\n",
              best.triangles, best.vertices, best.steiner_points, best.min_angle_deg, best.max_angle_deg);
  std::printf("stages of the best run:\n");
  for (const auto& [stage, seconds] : best.stage_seconds)
    std::printf("  %-16s %8.3f s  %5.1f %%\n", stage.c_str(), seconds,
                best.seconds > 0 ? 100.0 * seconds / best.seconds : 0.0);
  std::printf("\ntarget ratios:\n");
  std::printf("  throughput / %.0e triangles/s     = %.3f (best), %.3f (median)   [>= 1 meets the target]\n",
              kTargetTrianglesPerSecond, tps_best / kTargetTrianglesPerSecond,
              tps_median / kTargetTrianglesPerSecond);
  std::printf("  (bytes/triangle) / %.0f             = %.3f (median)              [<= 1 meets the target]\n",
              kTargetBytesPerTriangle, bpt / kTargetBytesPerTriangle);
  return 0;
}

int run_sizes(const Domain& domain) {
  const std::size_t targets[] = {100000, 1000000, 4000000};
  bool failed = false;
  std::printf("%-10s %10s %10s %10s %14s %10s %14s\n", "target", "max_size", "triangles", "seconds",
              "triangles/s", "ns/tri", "bytes/triangle");
  for (const std::size_t target : targets) {
    const nicemesh::bench::SizeSearch found = search(domain, target);
    if (found.triangles == 0) {
      std::printf("%-10zu FAILED: no max_size tried gave a mesh with enough triangles\n", target);
      failed = true;
      continue;
    }
    // Best of 3, or a single run when one takes long (the 4e6 mesh).
    std::vector<Run> runs{run_in_child(domain, options_for(found.max_size))};
    if (runs[0].seconds < 5.0)
      for (int i = 0; i < 2; ++i) runs.push_back(run_in_child(domain, options_for(found.max_size)));
    const Run& best = runs[fastest(runs)];
    std::printf("%-10zu %10.4g %10zu %10.3f %14.0f %10.1f %14.1f\n", target, found.max_size, best.triangles,
                best.seconds, best.triangles_per_second(),
                1e9 * best.seconds / static_cast<double>(best.triangles), best.bytes_per_triangle());
    std::fflush(stdout);
  }
  std::printf(
      "\nlinear time means a constant ns/tri column (best of 3 runs; 1 run when a run takes > 5 s)\n");
  return failed ? 1 : 0;
}

void usage() {
  std::fprintf(stderr,
               "usage: nicemesh_bench [--sizes] [--target TRIANGLES] [--domain NAME | DOMAIN_FILE]\n"
               "  default: square 1000 x 1000 with 20 rectangular holes at non-dyadic\n"
               "  coordinates (--domain holes20), >= 1e6 triangles, 3 timed runs.\n"
               "  --domain holes20-integer: the same holes, coordinates rounded to integers.\n"
               "  --domain disk5000: a 4000-gon disk with 20 50-gon holes (the general engine).\n"
               "  --sizes: ~1e5, 1e6 and 4e6 triangles, time and triangles/s each.\n");
}

}  // namespace

int main(int argc, char** argv) {
  bool sizes = false;
  std::size_t target = 1000000;
  std::string file;
  std::string domain_name = "holes20";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--sizes") {
      sizes = true;
    } else if (arg == "--target" && i + 1 < argc) {
      target = static_cast<std::size_t>(std::atof(argv[++i]));
      if (target == 0) {
        usage();
        return 2;
      }
    } else if (arg == "--domain" && i + 1 < argc) {
      domain_name = argv[++i];
    } else if (arg == "-h" || arg == "--help") {
      usage();
      return 0;
    } else if (!arg.empty() && arg[0] != '-' && file.empty()) {
      file = arg;
    } else {
      usage();
      return 2;
    }
  }
  try {
    Domain domain;
    if (file.empty()) {
      std::string description;
      if (!nicemesh::bench::named_domain(domain_name, domain, description)) {
        std::fprintf(stderr, "nicemesh_bench: unknown --domain '%s'\n", domain_name.c_str());
        usage();
        return 2;
      }
      print_domain(domain_name + ": " + description, domain);
    } else {
      domain = nicemesh::io::read_domain(file);
      print_domain(file, domain);
    }
    return sizes ? run_sizes(domain) : run_single(domain, target);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "nicemesh_bench: %s\n", e.what());
    return 1;
  }
}
