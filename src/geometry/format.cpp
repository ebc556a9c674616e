#include "geometry/format.hpp"

#include <array>
#include <charconv>
#include <system_error>

namespace nicemesh::geometry {

std::string format_number(double value) {
  std::array<char, 64> buffer{};
  auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  if (ec != std::errc()) return "?";
  return std::string(buffer.data(), end);
}

std::string format_point(const Point& p) { return "(" + format_number(p.x) + ", " + format_number(p.y) + ")"; }

}  // namespace nicemesh::geometry
