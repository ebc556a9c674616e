# Benchmarks (not part of ctest: they measure time, they do not test).
#
#   nicemesh_bench        plain main: >= 1e6 triangles, throughput, peak memory
#   nicemesh_micro_bench  Google Benchmark: meshing at a few mesh sizes
find_package(benchmark REQUIRED)

add_library(nicemesh_bench_domain STATIC bench_domain.cpp)
target_include_directories(nicemesh_bench_domain PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(nicemesh_bench_domain PRIVATE ${NICEMESH_WARNINGS})
target_link_libraries(nicemesh_bench_domain PUBLIC nicemesh)

add_executable(nicemesh_bench mesh_bench.cpp)
set_target_properties(nicemesh_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# For nicemesh::io::read_domain (src/ is private to the library target).
target_include_directories(nicemesh_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(nicemesh_bench PRIVATE ${NICEMESH_WARNINGS})
target_link_libraries(nicemesh_bench PRIVATE nicemesh_bench_domain nicemesh PkgConfig::GMPXX
                      nlohmann_json::nlohmann_json)

add_executable(nicemesh_micro_bench micro_bench.cpp)
set_target_properties(nicemesh_micro_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_options(nicemesh_micro_bench PRIVATE ${NICEMESH_WARNINGS})
target_link_libraries(nicemesh_micro_bench PRIVATE nicemesh_bench_domain nicemesh PkgConfig::GMPXX
                      benchmark::benchmark)

# Fingerprints of benchmark meshes (counts and hashes of vertices, triangles,
# boundary edges, report): equal output before and after a speed-up.
add_executable(nicemesh_mesh_digest mesh_digest.cpp)
set_target_properties(nicemesh_mesh_digest PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_options(nicemesh_mesh_digest PRIVATE ${NICEMESH_WARNINGS})
target_link_libraries(nicemesh_mesh_digest PRIVATE nicemesh_bench_domain nicemesh PkgConfig::GMPXX)

# nicemesh vs CGAL's 2D Delaunay mesher (triangle counts and throughput).
# Optional twice over: only with -DNICEMESH_WITH_CGAL=ON (tools/bench-cgal.sh
# sets it) and only if CGAL is installed (libcgal-dev); otherwise skipped, so
# a machine without CGAL (CI) configures and builds as before.
if(NICEMESH_WITH_CGAL)
  find_package(CGAL QUIET)
  if(CGAL_FOUND)
    add_executable(nicemesh_cgal_compare cgal_compare.cpp)
    set_target_properties(nicemesh_cgal_compare PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    target_include_directories(nicemesh_cgal_compare PRIVATE ${PROJECT_SOURCE_DIR}/src)
    # CGAL's headers are included as SYSTEM headers (the imported target
    # CGAL::CGAL marks its include directories so), which keeps our
    # -Werror from failing on warnings inside CGAL; our own code in this
    # file still gets the full warning set.
    target_compile_options(nicemesh_cgal_compare PRIVATE ${NICEMESH_WARNINGS})
    target_compile_definitions(nicemesh_cgal_compare PRIVATE NICEMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(nicemesh_cgal_compare PRIVATE nicemesh_bench_domain nicemesh CGAL::CGAL
                          PkgConfig::GMPXX nlohmann_json::nlohmann_json)
  else()
    message(STATUS "CGAL not found: nicemesh_cgal_compare is not built (apt-get install libcgal-dev)")
  endif()
endif()
