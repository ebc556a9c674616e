# A minimal downstream project: proves that an installed nicemesh is usable
# with find_package() alone (headers, static library, its private GMP link).
cmake_minimum_required(VERSION 3.20)
project(nicemesh_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(nicemesh REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE nicemesh::nicemesh)
