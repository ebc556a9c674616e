# libFuzzer targets (clang only): configure a separate tree with
#   CXX=clang++-14 cmake -S . -B build-fuzz -DNICEMESH_BUILD_FUZZERS=ON
# or run tools/fuzz.sh, which does that and fuzzes each target for a while.
foreach(target fuzz_read_domain fuzz_mesh_engine)
  add_executable(${target} ${target}.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${target} PRIVATE ${NICEMESH_WARNINGS})
  target_link_libraries(${target} PRIVATE nicemesh PkgConfig::GMPXX nlohmann_json::nlohmann_json)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endforeach()
