// nicemesh_mesh_digest: fingerprints of meshes of the benchmark domains, for
// checking that a performance change leaves the output bit-identical.
//
//   nicemesh_mesh_digest [--domain NAME] [MAX_SIZE ...]
//
// For every size bound (default: 40, 9.7 and 4.88748, the last one is the
// ~1.8e6-triangle mesh of nicemesh_bench on holes20-integer) prints the
// vertex, triangle and boundary-edge counts, an FNV-1a hash of the vertex
// coordinates (bit patterns), of the triangles, of the boundary edges and of
// the quality report (angles, histogram). Run it before and after a change:
// the lines must be equal. Default domain: holes20-integer.
#include <nicemesh/nicemesh.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_domain.hpp"

namespace {

struct Fnv {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void bytes(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 0x100000001b3ull;
  }
  void u64(std::uint64_t v) { bytes(&v, 8); }
  void f64(double v) { bytes(&v, 8); }
};

}  // namespace

int main(int argc, char** argv) {
  std::string name = "holes20-integer";
  std::vector<double> sizes;
  for (int a = 1; a < argc; ++a) {
    if (std::strcmp(argv[a], "--domain") == 0 && a + 1 < argc) {
      name = argv[++a];
    } else {
      sizes.push_back(std::strtod(argv[a], nullptr));
    }
  }
  if (sizes.empty()) sizes = {40, 9.7, 4.88748};
  nicemesh::Domain domain;
  std::string description;
  if (!nicemesh::bench::named_domain(name, domain, description)) {
    std::fprintf(stderr, "unknown domain %s\n", name.c_str());
    return 2;
  }
  int status = 0;
  for (double s : sizes) {
    nicemesh::Options o;
    o.max_size = s;
    try {
      const nicemesh::Result r = nicemesh::mesh(domain, o);
      Fnv v, t, b, q;
      for (const auto& p : r.mesh.vertices) {
        v.f64(p.x);
        v.f64(p.y);
      }
      for (const auto& tri : r.mesh.triangles) t.bytes(tri.data(), sizeof(tri));
      for (const auto& e : r.mesh.boundary_edges) {
        b.u64(e.a);
        b.u64(e.b);
        b.u64(e.segment);
        b.u64(static_cast<std::uint64_t>(e.marker));
      }
      q.f64(r.report.min_angle_deg);
      q.f64(r.report.max_angle_deg);
      q.f64(r.report.min_steiner_angle_deg);
      q.u64(r.report.steiner_points);
      for (std::size_t c : r.report.angle_histogram) q.u64(c);
      std::printf("%s max_size %g: %zu vertices %zu triangles %zu boundary edges (%u input) "
                  "vertices %016llx triangles %016llx boundary %016llx report %016llx\n",
                  name.c_str(), s, r.mesh.vertices.size(), r.mesh.triangles.size(), r.mesh.boundary_edges.size(),
                  r.mesh.num_input_vertices, static_cast<unsigned long long>(v.h),
                  static_cast<unsigned long long>(t.h), static_cast<unsigned long long>(b.h),
                  static_cast<unsigned long long>(q.h));
    } catch (const nicemesh::Error& e) {
      std::printf("%s max_size %g: error: %s\n", name.c_str(), s, e.what());
      status = 1;
    }
  }
  return status;
}
