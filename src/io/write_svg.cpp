// SVG picture of a mesh: triangles coloured by their largest angle.
//
// Size stays sensible for big meshes: triangles are grouped into one <path>
// per colour (1-degree bins from 60 to 90, black for obtuse beyond G2's
// rounding tolerance), coordinates are
// pixels with 6 significant digits, and edge strokes are dropped above
// kMaxStrokedTriangles (they would paint the picture solid anyway).
#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "geometry/predicates.hpp"
#include "io/formats.hpp"
#include "io/output_file.hpp"

namespace nicemesh::io {
namespace {

constexpr double kDrawingSize = 1000;  // px, the longer side of the mesh
constexpr double kMargin = 10;
constexpr double kLegendHeight = 60;
constexpr std::size_t kMaxStrokedTriangles = 200000;
constexpr int kColourBins = 30;  // one per degree in [60, 90]

// Colour of a largest angle t in [60, 90]: green -> yellow -> red, linear in
// RGB on each half (the legend's gradient uses the same three stops).
std::string colour_of(double max_angle) {
  const double t = std::clamp((max_angle - 60.0) / 30.0, 0.0, 1.0);
  const int r = static_cast<int>(std::lround(230 * std::min(1.0, 2 * t)));
  const int g = static_cast<int>(std::lround(230 * std::min(1.0, 2 * (1 - t))));
  char buffer[8];
  std::snprintf(buffer, sizeof buffer, "#%02x%02x00", r, g);
  return buffer;
}

void append_number(std::string& out, double value) {
  char buffer[32];
  const int n = std::snprintf(buffer, sizeof buffer, "%.6g", value);
  out.append(buffer, static_cast<std::size_t>(n));
}

}  // namespace

void write_svg(const std::string& path, const Mesh& mesh) {
  const std::size_t num_vertices = mesh.vertices.size();
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    for (std::uint32_t v : mesh.triangles[i]) {
      if (v >= num_vertices) {
        throw Error("triangle " + std::to_string(i) + " refers to vertex " + std::to_string(v) +
                    " out of range (" + std::to_string(num_vertices) + " vertices)");
      }
    }
  }

  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x, max_x = -min_x, max_y = -min_x;
  for (const Point& p : mesh.vertices) {
    min_x = std::min(min_x, p.x), max_x = std::max(max_x, p.x);
    min_y = std::min(min_y, p.y), max_y = std::max(max_y, p.y);
  }
  if (num_vertices == 0) min_x = min_y = max_x = max_y = 0;
  const double extent = std::max(max_x - min_x, max_y - min_y);
  const double scale = extent > 0 ? kDrawingSize / extent : 1.0;
  const double width = (max_x - min_x) * scale + 2 * kMargin;
  const double height = (max_y - min_y) * scale + 2 * kMargin;
  const double canvas_width = std::max(width, 520.0);
  // y axis up: the top of the picture is max_y.
  auto append_point = [&](std::string& out, const Point& p) {
    append_number(out, kMargin + (p.x - min_x) * scale);
    out.push_back(' ');
    append_number(out, kMargin + (max_y - p.y) * scale);
  };

  // One path per colour bin; bin kColourBins is the obtuse (black) bin.
  std::vector<std::string> paths(kColourBins + 1);
  double min_angle = mesh.triangles.empty() ? 0 : 180, max_angle = 0;
  std::size_t obtuse = 0, within_tolerance = 0;
  for (const auto& t : mesh.triangles) {
    const Point &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const std::array<double, 3> angles = {geometry::angle_deg(a, b, c), geometry::angle_deg(b, c, a),
                                          geometry::angle_deg(c, a, b)};
    const double largest = std::max({angles[0], angles[1], angles[2]});
    min_angle = std::min({min_angle, angles[0], angles[1], angles[2]});
    max_angle = std::max(max_angle, largest);
    // Obtuse is decided exactly, the bin of the others from the float angle.
    // A right angle at a rounded point on a slanted segment can be obtuse on
    // the doubles by less than G2's tolerance (kRightAngleToleranceDeg); the
    // checker accepts it, so it is drawn as 90 degrees and counted apart
    // (Capital_A.txt has 30 such triangles and no obtuse one).
    const bool exactly_obtuse =
        geometry::dot_sign(a, b, c) < 0 || geometry::dot_sign(b, c, a) < 0 || geometry::dot_sign(c, a, b) < 0;
    const bool is_obtuse = exactly_obtuse && (geometry::obtuse_beyond_tolerance(a, b, c) ||
                                              geometry::obtuse_beyond_tolerance(b, c, a) ||
                                              geometry::obtuse_beyond_tolerance(c, a, b));
    obtuse += is_obtuse ? 1 : 0;
    within_tolerance += exactly_obtuse && !is_obtuse ? 1 : 0;
    const int bin = is_obtuse ? kColourBins
                              : std::clamp(static_cast<int>(std::floor(largest - 60.0)), 0, kColourBins - 1);
    std::string& out = paths[static_cast<std::size_t>(bin)];
    out.push_back('M');
    append_point(out, a);
    out.push_back(' ');
    append_point(out, b);
    out.push_back(' ');
    append_point(out, c);
    out.push_back('Z');
  }

  OutputFile file(path);
  std::FILE* out = file.get();
  std::fprintf(out,
               "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
               "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.6g\" height=\"%.6g\" "
               "viewBox=\"0 0 %.6g %.6g\">\n"
               "<title>nicemesh: %zu triangles, %zu vertices</title>\n"
               "<defs><linearGradient id=\"angle-scale\" x1=\"0\" y1=\"0\" x2=\"1\" y2=\"0\">"
               "<stop offset=\"0\" stop-color=\"%s\"/><stop offset=\"0.5\" stop-color=\"%s\"/>"
               "<stop offset=\"1\" stop-color=\"%s\"/></linearGradient></defs>\n"
               "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n",
               canvas_width, height + kLegendHeight, canvas_width, height + kLegendHeight,
               mesh.triangles.size(), num_vertices, colour_of(60).c_str(), colour_of(75).c_str(),
               colour_of(90).c_str());

  const bool stroked = mesh.triangles.size() <= kMaxStrokedTriangles;
  std::fprintf(out, "<g id=\"triangles\" stroke-linejoin=\"round\"%s>\n",
               stroked ? " stroke=\"#202020\" stroke-width=\"0.3\" stroke-opacity=\"0.7\"" : "");
  for (int bin = 0; bin <= kColourBins; ++bin) {
    const std::string& d = paths[static_cast<std::size_t>(bin)];
    if (d.empty()) continue;
    const std::string fill = bin == kColourBins ? "#000000" : colour_of(60.0 + bin + 0.5);
    std::fprintf(out, "<path fill=\"%s\" d=\"%s\"/>\n", fill.c_str(), d.c_str());
  }
  std::fprintf(out, "</g>\n");

  std::string boundary;
  for (const BoundaryEdge& e : mesh.boundary_edges) {
    if (e.a >= num_vertices || e.b >= num_vertices) continue;
    boundary.push_back('M');
    append_point(boundary, mesh.vertices[e.a]);
    boundary.push_back('L');
    append_point(boundary, mesh.vertices[e.b]);
  }
  if (!boundary.empty()) {
    std::fprintf(out,
                 "<path id=\"boundary\" fill=\"none\" stroke=\"black\" stroke-width=\"2\" "
                 "stroke-linecap=\"round\" d=\"%s\"/>\n",
                 boundary.c_str());
  }

  // Legend: the colour scale and the statistics.
  const std::string rounding_note =
      within_tolerance == 0 ? std::string()
                            : ", " + std::to_string(within_tolerance) + " right within 1e-7&#176; (rounding)";
  const double y0 = height + 8;
  std::fprintf(out,
               "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"13\">\n"
               "<text x=\"%.6g\" y=\"%.6g\">largest angle</text>\n"
               "<rect x=\"%.6g\" y=\"%.6g\" width=\"240\" height=\"14\" fill=\"url(#angle-scale)\" "
               "stroke=\"black\" stroke-width=\"0.5\"/>\n"
               "<text x=\"%.6g\" y=\"%.6g\" text-anchor=\"middle\">60&#176;</text>\n"
               "<text x=\"%.6g\" y=\"%.6g\" text-anchor=\"middle\">75&#176;</text>\n"
               "<text x=\"%.6g\" y=\"%.6g\" text-anchor=\"middle\">90&#176;</text>\n"
               "<rect x=\"%.6g\" y=\"%.6g\" width=\"14\" height=\"14\" fill=\"black\"/>\n"
               "<text x=\"%.6g\" y=\"%.6g\">&gt; 90&#176;</text>\n"
               "<text x=\"%.6g\" y=\"%.6g\">%zu triangles, %zu vertices, min angle %.2f&#176;, "
               "max angle %.2f&#176;, %zu obtuse%s</text>\n"
               "</g>\n</svg>\n",
               kMargin, y0 + 11, kMargin + 100, y0, kMargin + 100, y0 + 28, kMargin + 220, y0 + 28,
               kMargin + 340, y0 + 28, kMargin + 360, y0, kMargin + 380, y0 + 11, kMargin, y0 + 48,
               mesh.triangles.size(), num_vertices, min_angle, max_angle, obtuse, rounding_note.c_str());
  file.close();
}

}  // namespace nicemesh::io
