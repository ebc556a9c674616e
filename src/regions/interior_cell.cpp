#include "regions/interior_cell.hpp"

#include <stdexcept>

namespace nicemesh::regions {

namespace {

using Triangle = std::array<std::uint8_t, 3>;

struct Template {
  std::array<Triangle, 8> triangles{};  // up to 6, or 8 for a fan
  std::uint8_t size = 0;
};

constexpr std::uint8_t C(int corner) { return static_cast<std::uint8_t>(corner); }
constexpr std::uint8_t M(int side) { return static_cast<std::uint8_t>(kSideMidpoint + side); }

// The templates for the midpoint sets {} {0} {0, 1} {0, 2} {0, 1, 2} and
// {0, 1, 2, 3}; every other set is one of them turned by quarter turns.
struct Canonical {
  unsigned midpoints;
  Template t;
};
constexpr Canonical kCanonical[] = {
    {0b0000, {{{{C(0), C(1), C(2)}, {C(0), C(2), C(3)}}}, 2}},
    {0b0001, {{{{M(0), C(1), C(2)}, {M(0), C(2), C(3)}, {M(0), C(3), C(0)}}}, 3}},
    {0b0011, {{{{M(0), C(1), M(1)}, {C(0), M(0), C(3)}, {M(0), M(1), C(3)}, {M(1), C(2), C(3)}}}, 4}},
    {0b0101, {{{{C(0), M(0), M(2)}, {C(0), M(2), C(3)}, {M(0), C(1), C(2)}, {M(0), C(2), M(2)}}}, 4}},
    {0b0111,
     {{{{C(0), M(0), M(2)}, {C(0), M(2), C(3)}, {M(0), C(1), M(1)}, {M(1), C(2), M(2)}, {M(0), M(1), M(2)}}},
      5}},
    {0b1111,
     {{{{M(0), C(1), M(1)},
        {M(1), C(2), M(2)},
        {M(2), C(3), M(3)},
        {M(3), C(0), M(0)},
        {M(0), M(1), M(2)},
        {M(0), M(2), M(3)}}},
      6}},
};

// A local point turned by r quarter turns counter-clockwise.
constexpr std::uint8_t turned(std::uint8_t p, int r) {
  return p < kSideMidpoint ? static_cast<std::uint8_t>((p + r) % 4)
                           : static_cast<std::uint8_t>(kSideMidpoint + (p - kSideMidpoint + r) % 4);
}
constexpr unsigned turned_set(unsigned midpoints, int r) {
  return ((midpoints << r) | (midpoints >> (4 - r))) & 0xFu;
}

constexpr std::array<Template, 16> make_table() {
  std::array<Template, 16> table{};
  for (const Canonical& c : kCanonical)
    for (int r = 0; r < 4; ++r) {
      Template& t = table[turned_set(c.midpoints, r)];
      if (t.size != 0) continue;  // a set that a quarter turn maps to itself keeps its first form
      t.size = c.t.size;
      for (std::uint8_t k = 0; k < c.t.size; ++k)
        for (int i = 0; i < 3; ++i) t.triangles[k][i] = turned(c.t.triangles[k][i], r);
    }
  return table;
}

constexpr std::array<Template, 16> kTable = make_table();

// The fans (Options::interior_fans): from the centre to each side, through
// its midpoint if any (45-45-90 triangles with the right angle at the
// midpoint, or at the centre where a side has none).
constexpr std::array<Template, 16> make_fan_table() {
  std::array<Template, 16> table{};
  table[0] = kTable[0];
  for (unsigned mids = 1; mids < 16; ++mids) {
    Template& t = table[mids];
    for (int s = 0; s < 4; ++s) {
      const std::uint8_t a = C(s), e = C((s + 1) % 4);
      if ((mids >> s & 1u) != 0) {
        t.triangles[t.size++] = {kCentre, a, M(s)};
        t.triangles[t.size++] = {kCentre, M(s), e};
      } else {
        t.triangles[t.size++] = {kCentre, a, e};
      }
    }
  }
  return table;
}
constexpr std::array<Template, 16> kFans = make_fan_table();

}  // namespace

std::span<const std::array<std::uint8_t, 3>> interior_cell_triangles(unsigned midpoints, bool fan) {
  if (midpoints > 15) throw std::invalid_argument("interior_cell_triangles: a midpoint set is 4 bits");
  const Template& t = (fan ? kFans : kTable)[midpoints];
  return {t.triangles.data(), t.size};
}

}  // namespace nicemesh::regions
