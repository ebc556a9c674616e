// read_domain(): format dispatch, and the small text formats (poly2tri .dat,
// JIGSAW .msh, CDT .txt).
#include <algorithm>
#include <cctype>
#include <string>

#include "geometry/predicates.hpp"
#include "io/formats.hpp"
#include "io/read_common.hpp"

namespace nicemesh::io {
namespace detail {
namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string extension_of(const std::string& path) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  return lower(path.substr(dot));
}

bool only_whitespace(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c) != 0; });
}

std::size_t last_line_number(const std::vector<TextLine>& lines) {
  return lines.empty() ? 0 : lines.back().number;
}

}  // namespace

Domain read_poly2tri(const std::string& path, const ReadOptions& options, std::vector<std::string>& notes) {
  const std::string text = read_file_text(path);
  const std::vector<TextLine> lines = split_lines(text, '\0', "", /*keep_empty=*/true);
  std::vector<std::vector<Point>> rings(1);
  std::vector<std::pair<std::size_t, Point>> steiner;
  bool in_steiner = false;
  for (const TextLine& line : lines) {
    // poly2tri's testbed stops at the first empty line.
    if (line.tokens.empty()) break;
    if (line.tokens.size() == 1 && lower(std::string(line.tokens[0])) == "hole") {
      rings.emplace_back();
      in_steiner = false;
      continue;
    }
    if (line.tokens.size() == 1 && lower(std::string(line.tokens[0])) == "steiner") {
      in_steiner = true;
      continue;
    }
    if (line.tokens.size() != 2) {
      fail(path, line.number,
           "expected 'x y', HOLE or STEINER, found " + std::to_string(line.tokens.size()) + " values");
    }
    const Point p{parse_coordinate(line.tokens[0], path, line.number, "x coordinate"),
                  parse_coordinate(line.tokens[1], path, line.number, "y coordinate")};
    if (in_steiner) {
      steiner.emplace_back(line.number, p);
    } else {
      rings.back().push_back(p);
    }
  }
  if (rings.front().empty()) {
    fail(path, 0,
         only_whitespace(text) ? "the file is empty" : "no polygon vertices before the first empty line");
  }
  for (std::size_t r = 1; r < rings.size(); ++r) {
    if (rings[r].empty())
      fail(path, 0,
           "hole " + std::to_string(r - 1) + " (HOLE section " + std::to_string(r) + ") has no vertices");
  }
  if (!steiner.empty() && options.boundary_only) {
    notes.push_back(path + ":" + std::to_string(steiner.front().first) + ": left out " +
                    std::to_string(steiner.size()) + " Steiner (interior) points, the first at " +
                    format_point(steiner.front().second) + " (--boundary-only)");
  } else if (!steiner.empty()) {
    throw UnsupportedError(path + ":" + std::to_string(steiner.front().first) + ": " +
                           std::to_string(steiner.size()) + " Steiner (interior) points, the first at " +
                           format_point(steiner.front().second) +
                           "; interior points not supported yet (--boundary-only meshes the rings alone)");
  }
  return Domain::from_rings(rings);
}

Domain read_jigsaw(const std::string& path) {
  const std::string text = read_file_text(path);
  const std::vector<TextLine> lines = split_lines(text, '#', ";", /*keep_empty=*/false);
  if (lines.empty()) fail(path, 0, "the file is empty");
  Domain domain;
  bool have_points = false;
  bool have_edges = false;
  std::size_t i = 0;
  while (i < lines.size()) {
    const TextLine& header = lines[i++];
    const std::string first(header.tokens[0]);
    const std::size_t eq = first.find('=');
    if (eq == std::string::npos) {
      fail(path, header.number, "expected 'KEY=VALUE' (e.g. point=N), found '" + first + "'");
    }
    const std::string key = lower(first.substr(0, eq));
    const std::string value = first.substr(eq + 1);
    if (key == "mshid") continue;
    if (key == "ndims") {
      if (parse_integer(value, path, header.number, "ndims") != 2) {
        fail(path, header.number, "ndims=" + value + ": only 2-dimensional geometry is supported");
      }
      continue;
    }
    const std::uint32_t count = parse_count(value, path, header.number, key + " count");
    if (lines.size() - i < count) {
      fail(path, last_line_number(lines),
           "truncated file: " + key + "=" + std::to_string(count) + " at line " +
               std::to_string(header.number) + " announces " + std::to_string(count) + " lines, but only " +
               std::to_string(lines.size() - i) + " follow");
    }
    if (key == "point") {
      if (have_points) fail(path, header.number, "a second point= section");
      have_points = true;
      for (std::uint32_t k = 0; k < count; ++k) {
        const TextLine& line = lines[i++];
        if (line.tokens.size() < 2) {
          fail(path, line.number,
               "point " + std::to_string(k) + ": expected 'x;y;tag', found " +
                   std::to_string(line.tokens.size()) + " values");
        }
        domain.points.push_back(
            {parse_coordinate(line.tokens[0], path, line.number, "x of point " + std::to_string(k)),
             parse_coordinate(line.tokens[1], path, line.number, "y of point " + std::to_string(k))});
      }
    } else if (key == "edge2") {
      if (have_edges) fail(path, header.number, "a second edge2= section");
      have_edges = true;
      for (std::uint32_t k = 0; k < count; ++k) {
        const TextLine& line = lines[i++];
        if (line.tokens.size() < 2) {
          fail(path, line.number,
               "edge " + std::to_string(k) + ": expected 'i;j;tag', found " +
                   std::to_string(line.tokens.size()) + " values");
        }
        Segment s;
        s.a = parse_count(line.tokens[0], path, line.number, "first point of edge " + std::to_string(k));
        s.b = parse_count(line.tokens[1], path, line.number, "second point of edge " + std::to_string(k));
        if (line.tokens.size() >= 3) {
          s.marker = static_cast<int>(
              parse_integer(line.tokens[2], path, line.number, "tag of edge " + std::to_string(k)));
        }
        domain.segments.push_back(s);
        // Point indices are checked once all sections are read (the edge
        // section may come first).
      }
    } else {
      i += count;  // a section this reader has no use for (tria3, value, ...)
    }
  }
  if (!have_points) fail(path, 0, "no point= section");
  for (std::size_t k = 0; k < domain.segments.size(); ++k) {
    const Segment& s = domain.segments[k];
    if (s.a >= domain.points.size() || s.b >= domain.points.size()) {
      fail(path, 0,
           "edge " + std::to_string(k) + " (" + std::to_string(s.a) + ";" + std::to_string(s.b) +
               ") refers to a point index out of range (0-based, " + std::to_string(domain.points.size()) +
               " points)");
    }
  }
  return domain;
}

Domain read_cdt(const std::string& path) {
  const std::string text = read_file_text(path);
  const std::vector<TextLine> lines = split_lines(text, '\0', "", /*keep_empty=*/false);
  if (lines.empty()) fail(path, 0, "the file is empty");
  // Whitespace-separated tokens; the line structure only matters for messages.
  struct Token {
    std::string_view text;
    std::size_t line;
  };
  std::vector<Token> tokens;
  for (const TextLine& line : lines) {
    for (std::string_view t : line.tokens) tokens.push_back({t, line.number});
  }
  std::size_t next = 0;
  auto take = [&](const std::string& what) -> const Token& {
    if (next >= tokens.size()) {
      fail(path, lines.back().number, "truncated file: expected " + what + ", found the end of the file");
    }
    return tokens[next++];
  };
  const Token& nv = take("the vertex count");
  const std::uint32_t num_vertices = parse_count(nv.text, path, nv.line, "vertex count");
  const Token& ne = take("the edge count");
  const std::uint32_t num_edges = parse_count(ne.text, path, ne.line, "edge count");
  Domain domain;
  // No reserve(num_vertices): a corrupt count must give "truncated", not bad_alloc.
  for (std::uint32_t k = 0; k < num_vertices; ++k) {
    const std::string name = "vertex " + std::to_string(k) + " of " + std::to_string(num_vertices);
    const Token& x = take("x of " + name);
    const Token& y = take("y of " + name);
    domain.points.push_back({parse_coordinate(x.text, path, x.line, "x of vertex " + std::to_string(k)),
                             parse_coordinate(y.text, path, y.line, "y of vertex " + std::to_string(k))});
  }
  for (std::uint32_t k = 0; k < num_edges; ++k) {
    const std::string name = "edge " + std::to_string(k) + " of " + std::to_string(num_edges);
    const Token& a = take("first vertex of " + name);
    const Token& b = take("second vertex of " + name);
    Segment s;
    const long long max = static_cast<long long>(num_vertices) - 1;
    s.a = parse_count(a.text, path, a.line, "first vertex of edge " + std::to_string(k) + " (0-based index)",
                      max);
    s.b = parse_count(b.text, path, b.line, "second vertex of edge " + std::to_string(k) + " (0-based index)",
                      max);
    domain.segments.push_back(s);
  }
  if (next < tokens.size()) {
    fail(path, tokens[next].line,
         "unexpected data '" + std::string(tokens[next].text) + "' after the last of " +
             std::to_string(num_edges) + " edges");
  }
  return domain;
}

namespace {

Domain read_any(const std::string& path, const ReadOptions& options, std::vector<std::string>& notes) {
  const std::string ext = extension_of(path);
  if (ext == ".poly" || ext == ".node") return read_triangle(path);
  if (ext == ".json" || ext == ".geojson") return read_json(path, options, notes);
  if (ext == ".dat") return read_poly2tri(path, options, notes);
  if (ext == ".msh") return read_jigsaw(path);
  if (ext == ".txt") return read_cdt(path);
  throw InputError(path + ": unknown input format" +
                   (ext.empty() ? " (no file extension)" : " '" + ext + "'") +
                   "; supported: .poly/.node (Triangle), .json/.geojson (CG:SHOP, GeoJSON, earcut rings), "
                   ".dat (poly2tri), .msh (JIGSAW), .txt (CDT)");
}

// Boundary only: drops the points that no segment has as an endpoint or
// passes through (exact test), renumbering the rest in order. A point on a
// segment that does not end there stays: validation rejects that as a
// T-junction, a defect rather than an interior point.
void drop_points_on_no_segment(const std::string& path, Domain& domain, std::vector<std::string>& notes) {
  const std::size_t n = domain.points.size();
  std::vector<std::uint8_t> used(n, 0);
  for (const Segment& s : domain.segments) {
    if (s.a < n) used[s.a] = 1;
    if (s.b < n) used[s.b] = 1;
  }
  // Validation names a segment's bad index; such segments pass no point.
  auto on_some_segment = [&](const Point& p) {
    return std::any_of(domain.segments.begin(), domain.segments.end(), [&](const Segment& s) {
      return s.a < n && s.b < n && geometry::on_segment(p, domain.points[s.a], domain.points[s.b]);
    });
  };
  std::size_t dropped = 0;
  std::uint32_t first = 0;
  std::vector<std::uint32_t> index(n, 0);
  std::vector<Point> points;
  for (std::uint32_t v = 0; v < n; ++v) {
    if (!used[v] && !on_some_segment(domain.points[v])) {
      if (dropped++ == 0) first = v;
      continue;
    }
    index[v] = static_cast<std::uint32_t>(points.size());
    points.push_back(domain.points[v]);
  }
  if (dropped == 0) return;
  notes.push_back(path + ": left out " + std::to_string(dropped) + (dropped == 1 ? " point" : " points") +
                  " on no segment (the first is point " + std::to_string(first) + " " +
                  format_point(domain.points[first]) + ") (--boundary-only)");
  for (Segment& s : domain.segments) {
    if (s.a < n) s.a = index[s.a];
    if (s.b < n) s.b = index[s.b];
  }
  domain.points = std::move(points);
}

}  // namespace
}  // namespace detail

Domain read_domain(const std::string& path) {
  std::vector<std::string> notes;
  return read_domain(path, ReadOptions{}, notes);
}

Domain read_domain(const std::string& path, const ReadOptions& options, std::vector<std::string>& notes) {
  Domain domain = detail::read_any(path, options, notes);
  if (options.boundary_only) detail::drop_points_on_no_segment(path, domain, notes);
  return domain;
}

}  // namespace nicemesh::io
