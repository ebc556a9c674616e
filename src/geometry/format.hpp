// Coordinates in messages: the shortest text that reads back to the same
// double, so a reported point can be pasted into an input file exactly.
#pragma once

#include <nicemesh/nicemesh.hpp>

#include <string>

namespace nicemesh::geometry {

// "0.1", "1e+300" (std::to_chars, shortest round trip).
std::string format_number(double value);
// "(x, y)" with format_number.
std::string format_point(const Point& p);

}  // namespace nicemesh::geometry
