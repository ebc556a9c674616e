// Small domains of the general configuration census
// (src/regions/ring_band_census_test.cpp), shared with the tests that
// single out one of its cases.
#pragma once

#include <algorithm>
#include <cmath>
#include <nicemesh/nicemesh.hpp>
#include <numbers>
#include <vector>

namespace nicemesh::testsupport {

// Where the ray from the origin in direction phi leaves the box [-L, L]^2.
inline Point on_box(double phi, double L) {
  const double c = std::cos(phi), s = std::sin(phi);
  const double t = L / std::max(std::fabs(c), std::fabs(s));
  return {t * c, t * s};
}

// A vertex v = (0, 0) of interior angle theta: the outgoing edge at angle
// phi, the incoming one from angle phi + theta (counter-clockwise ring).
// Below 90 degrees the triangle v A B (its other angles are >= 45); from 90
// on the box [-8, 8]^2 with the wedge outside the angle cut away (its edges
// meet the box at 45 to 135 degrees).
inline std::vector<Point> vertex_case(double theta_deg, double phi_deg) {
  const double L = 8.0;
  const double phi = phi_deg * std::numbers::pi / 180.0, theta = theta_deg * std::numbers::pi / 180.0;
  if (theta_deg < 90)
    return {{0, 0},
            {L * std::cos(phi), L * std::sin(phi)},
            {L * std::cos(phi + theta), L * std::sin(phi + theta)}};
  std::vector<Point> ring{{0, 0}, on_box(phi, L)};
  // Box corners strictly between phi and phi + theta, counter-clockwise.
  for (int k = 0; k < 8; ++k) {
    double a = std::numbers::pi / 4 + std::numbers::pi / 2 * k;
    if (a <= phi) continue;
    if (a >= phi + theta) break;
    ring.push_back({L * std::sqrt(2.0) * std::cos(a), L * std::sqrt(2.0) * std::sin(a)});
  }
  ring.push_back(on_box(phi + theta, L));
  return ring;
}

}  // namespace nicemesh::testsupport
