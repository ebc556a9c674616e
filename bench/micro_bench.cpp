// nicemesh_micro_bench: Google Benchmark timings of nicemesh::mesh() on the
// benchmark domains (bench_domain.cpp). The argument is the target mesh size
// in thousands of triangles; the max_size that reaches it is searched once
// per domain and argument, outside the timed loop.
//
//   BM_mesh_square_with_holes          20 holes at non-dyadic coordinates
//   BM_mesh_square_with_integer_holes  the same holes rounded to integers
#include <benchmark/benchmark.h>
#include <nicemesh/nicemesh.hpp>

#include <map>
#include <string>
#include <utility>

#include "bench_domain.hpp"

namespace {

const nicemesh::Domain& domain(const std::string& name) {
  static std::map<std::string, nicemesh::Domain> domains;
  auto it = domains.find(name);
  if (it == domains.end()) {
    nicemesh::Domain d;
    std::string description;
    nicemesh::bench::named_domain(name, d, description);
    it = domains.emplace(name, std::move(d)).first;
  }
  return it->second;
}

nicemesh::Options options_for(double max_size) {
  nicemesh::Options o;
  o.max_size = max_size;
  return o;
}

// The size search, once per (domain, target).
const nicemesh::bench::SizeSearch& search(const std::string& name, std::size_t target) {
  static std::map<std::pair<std::string, std::size_t>, nicemesh::bench::SizeSearch> cache;
  const auto key = std::make_pair(name, target);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const nicemesh::Domain& d = domain(name);
  nicemesh::bench::SizeSearch found = nicemesh::bench::find_max_size(
      target, nicemesh::bench::first_guess_for(d, target), [&](double s) {
        nicemesh::bench::Trial trial;
        try {
          trial.triangles = nicemesh::mesh(d, options_for(s)).mesh.triangles.size();
        } catch (const nicemesh::Error& e) {
          trial.error = e.what();
        }
        return trial;
      });
  return cache.emplace(key, std::move(found)).first->second;
}

void mesh_benchmark(benchmark::State& state, const std::string& name) {
  const std::size_t target = static_cast<std::size_t>(state.range(0)) * 1000;
  const nicemesh::bench::SizeSearch& found = search(name, target);
  if (found.triangles == 0) {
    std::string why = "no max_size reaches the target triangle count";
    if (!found.trials.empty() && !found.trials.back().error.empty()) why += ": " + found.trials.back().error;
    state.SkipWithError(why.c_str());
    return;
  }
  const nicemesh::Domain& d = domain(name);
  const nicemesh::Options options = options_for(found.max_size);
  std::size_t triangles = 0;
  for (auto _ : state) {
    nicemesh::Result r = nicemesh::mesh(d, options);
    triangles = r.mesh.triangles.size();
    benchmark::DoNotOptimize(r.mesh.triangles.data());
    benchmark::ClobberMemory();
  }
  state.counters["max_size"] = found.max_size;
  state.counters["triangles"] = static_cast<double>(triangles);
  state.counters["triangles/s"] =
      benchmark::Counter(static_cast<double>(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_mesh_square_with_holes(benchmark::State& state) { mesh_benchmark(state, "holes20"); }
void BM_mesh_square_with_integer_holes(benchmark::State& state) { mesh_benchmark(state, "holes20-integer"); }

BENCHMARK(BM_mesh_square_with_holes)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_mesh_square_with_integer_holes)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
