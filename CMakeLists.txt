cmake_minimum_required(VERSION 3.20)
project(nicemesh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NICEMESH_BUILD_TESTS "Build the test suite" ON)
option(NICEMESH_BUILD_BENCH "Build the benchmarks" ON)
option(NICEMESH_WITH_CGAL "Build the CGAL comparison benchmark (needs libcgal-dev)" OFF)
set(NICEMESH_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined")
option(NICEMESH_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only; see tools/fuzz.sh)" OFF)

include(GNUInstallDirs)

# Reproducible arithmetic: no contraction of a*b+c into an FMA, which would
# silently change the sign of a dot product that should be exactly zero.
set(NICEMESH_WARNINGS -Wall -Wextra -Wpedantic -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 reports false -Wrestrict/-Wstringop-overflow positives inside
  # libstdc++'s std::string at -O2 (GCC bug 105651); they are not ours.
  list(APPEND NICEMESH_WARNINGS -Wno-restrict -Wno-stringop-overflow)
endif()
add_compile_options(-ffp-contract=off)
if(NICEMESH_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # ASan instrumentation makes GCC 12 report false -Wmaybe-uninitialized
    # inside libstdc++ (std::function, std::regex).
    list(APPEND NICEMESH_WARNINGS -Wno-maybe-uninitialized)
  endif()
  add_compile_options(-fsanitize=${NICEMESH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${NICEMESH_SANITIZE})
endif()

if(NICEMESH_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NICEMESH_BUILD_FUZZERS needs clang (libFuzzer), e.g. CXX=clang++-14")
  endif()
  # Coverage for libFuzzer in every object, the library's included; the
  # fuzz targets link the fuzzer's main (fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
find_package(nlohmann_json 3 REQUIRED)

# --- the library: every stage under src/ except the CLI and the tests -------
file(GLOB_RECURSE NICEMESH_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
list(FILTER NICEMESH_LIB_SOURCES EXCLUDE REGEX "_test\\.cpp$")
list(FILTER NICEMESH_LIB_SOURCES EXCLUDE REGEX "/src/cli/")
add_library(nicemesh STATIC ${NICEMESH_LIB_SOURCES})
add_library(nicemesh::nicemesh ALIAS nicemesh)
target_include_directories(nicemesh
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(nicemesh PRIVATE ${NICEMESH_WARNINGS})
target_link_libraries(nicemesh PRIVATE PkgConfig::GMPXX $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
set_target_properties(nicemesh PROPERTIES POSITION_INDEPENDENT_CODE ON)

# --- the command-line tool, at build/nicemesh --------------------------------
file(GLOB NICEMESH_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/cli/*.cpp)
list(FILTER NICEMESH_CLI_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_executable(nicemesh_cli ${NICEMESH_CLI_SOURCES})
set_target_properties(nicemesh_cli PROPERTIES OUTPUT_NAME nicemesh RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_include_directories(nicemesh_cli PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_options(nicemesh_cli PRIVATE ${NICEMESH_WARNINGS})
target_link_libraries(nicemesh_cli PRIVATE nicemesh PkgConfig::GMPXX nlohmann_json::nlohmann_json)
target_compile_definitions(nicemesh_cli PRIVATE NICEMESH_VERSION="${PROJECT_VERSION}")

# --- install and the exported CMake package ---------------------------------
install(TARGETS nicemesh EXPORT nicemeshTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS nicemesh_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/nicemesh DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT nicemeshTargets NAMESPACE nicemesh:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nicemesh)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/nicemeshConfig.cmake.in
  ${PROJECT_BINARY_DIR}/nicemeshConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nicemesh)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/nicemeshConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/nicemeshConfig.cmake ${PROJECT_BINARY_DIR}/nicemeshConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/nicemesh)

# --- tests: *_test.cpp beside each stage, plus tests/ -----------------------
if(NICEMESH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE NICEMESH_TEST_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/src/*_test.cpp ${PROJECT_SOURCE_DIR}/tests/*_test.cpp)
  add_executable(nicemesh_tests ${NICEMESH_TEST_SOURCES})
  target_include_directories(nicemesh_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_options(nicemesh_tests PRIVATE ${NICEMESH_WARNINGS})
  target_link_libraries(nicemesh_tests PRIVATE nicemesh PkgConfig::GMPXX nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(nicemesh_tests PRIVATE
    NICEMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    NICEMESH_BINARY_DIR="${PROJECT_BINARY_DIR}"
    NICEMESH_CLI="$<TARGET_FILE:nicemesh_cli>")
  add_dependencies(nicemesh_tests nicemesh_cli)
  gtest_discover_tests(nicemesh_tests WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  if(EXISTS ${PROJECT_SOURCE_DIR}/tests/CMakeLists.txt)
    add_subdirectory(tests)
  endif()
endif()

if(NICEMESH_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

if(NICEMESH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
