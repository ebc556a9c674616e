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
