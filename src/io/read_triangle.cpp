// Triangle's .poly and .node formats (J. R. Shewchuk).
#include <cctype>
#include <string>

#include "io/read_common.hpp"

namespace nicemesh::io::detail {
namespace {

// Walks the non-empty lines of a file, with a clear message at a premature end.
class LineCursor {
 public:
  LineCursor(const std::string& file, std::vector<TextLine> lines) : file_(file), lines_(std::move(lines)) {}

  bool at_end() const { return pos_ >= lines_.size(); }
  bool empty() const { return lines_.empty(); }

  const TextLine& next(const std::string& what) {
    if (at_end()) {
      fail(file_, lines_.empty() ? 0 : lines_.back().number,
           "truncated file: expected " + what + ", found the end of the file");
    }
    return lines_[pos_++];
  }

 private:
  const std::string& file_;
  std::vector<TextLine> lines_;
  std::size_t pos_ = 0;
};

void need_tokens(const std::string& file, const TextLine& line, std::size_t count, const std::string& what) {
  if (line.tokens.size() < count) {
    fail(file, line.number,
         what + ": expected at least " + std::to_string(count) + " values, found " +
             std::to_string(line.tokens.size()));
  }
}

// Reads the vertex section (the whole of a .node file). Returns the index
// base (0 or 1) that the first vertex uses.
int read_vertices(const std::string& file, LineCursor& cursor, std::vector<Point>& points) {
  const TextLine& header =
      cursor.next("the vertex header '<#vertices> <dimension> <#attributes> <#markers>'");
  const std::uint32_t count = parse_count(header.tokens[0], file, header.number, "number of vertices");
  if (header.tokens.size() >= 2 && parse_integer(header.tokens[1], file, header.number, "dimension") != 2) {
    fail(file, header.number, "dimension " + std::string(header.tokens[1]) + ": only 2-D input is supported");
  }
  int base = 0;
  for (std::uint32_t k = 0; k < count; ++k) {
    const std::string what = "vertex " + std::to_string(k + 1) + " of " + std::to_string(count);
    const TextLine& line = cursor.next(what);
    need_tokens(file, line, 3, what + " ('<index> <x> <y> ...')");
    const long long index = parse_integer(line.tokens[0], file, line.number, "index of " + what);
    if (k == 0) {
      if (index != 0 && index != 1) {
        fail(file, line.number, "the first vertex must be numbered 0 or 1, found " + std::to_string(index));
      }
      base = static_cast<int>(index);
    } else if (index != base + static_cast<long long>(k)) {
      fail(file, line.number,
           "vertex number " + std::to_string(index) + " out of sequence (expected " +
               std::to_string(base + k) + ")");
    }
    // Attributes and the vertex boundary marker follow; Domain has no place
    // for them, so they are skipped.
    points.push_back(
        {parse_coordinate(line.tokens[1], file, line.number, "x of vertex " + std::to_string(index)),
         parse_coordinate(line.tokens[2], file, line.number, "y of vertex " + std::to_string(index))});
  }
  return base;
}

std::string replace_extension(const std::string& path, const std::string& ext) {
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return path + ext;
  return path.substr(0, dot) + ext;
}

}  // namespace

Domain read_triangle(const std::string& path) {
  const std::string text = read_file_text(path);
  LineCursor cursor(path, split_lines(text, '#', "", /*keep_empty=*/false));
  if (cursor.empty()) fail(path, 0, "the file is empty (no vertex header)");
  Domain domain;
  std::string tail = path.size() >= 5 ? path.substr(path.size() - 5) : path;
  for (char& c : tail) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool is_node = tail == ".node";
  if (is_node) {
    // A .node file alone is a point set: no segments, no holes.
    read_vertices(path, cursor, domain.points);
    return domain;
  }

  int base = 0;
  {
    LineCursor peek = cursor;
    const TextLine& header = peek.next("the vertex header");
    if (parse_count(header.tokens[0], path, header.number, "number of vertices") == 0) {
      // Triangle's convention: the vertices are in BASE.node beside the .poly.
      cursor.next("the vertex header");
      const std::string node_path = replace_extension(path, ".node");
      std::string node_text;
      try {
        node_text = read_file_text(node_path);
      } catch (const InputError&) {
        fail(path, header.number,
             "the .poly lists 0 vertices, so they are read from " + node_path + ", which cannot be opened");
      }
      LineCursor node_cursor(node_path, split_lines(node_text, '#', "", false));
      if (node_cursor.empty()) fail(node_path, 0, "the file is empty (no vertex header)");
      base = read_vertices(node_path, node_cursor, domain.points);
    } else {
      base = read_vertices(path, cursor, domain.points);
    }
  }

  const TextLine& seg_header = cursor.next("the segment header '<#segments> <#markers>'");
  const std::uint32_t num_segments =
      parse_count(seg_header.tokens[0], path, seg_header.number, "number of segments");
  const bool has_markers =
      seg_header.tokens.size() >= 2 &&
      parse_integer(seg_header.tokens[1], path, seg_header.number, "segment marker flag") != 0;
  const long long num_points = static_cast<long long>(domain.points.size());
  for (std::uint32_t k = 0; k < num_segments; ++k) {
    const std::string what = "segment " + std::to_string(base + k) + " of " + std::to_string(num_segments);
    const TextLine& line = cursor.next(what);
    need_tokens(path, line, 3, what + " ('<index> <v1> <v2> [marker]')");
    Segment s;
    for (int end = 0; end < 2; ++end) {
      const long long v = parse_integer(line.tokens[1 + end], path, line.number, "vertex of " + what);
      if (v < base || v - base >= num_points) {
        fail(path, line.number,
             what + " refers to vertex " + std::to_string(v) + ", but the vertices are numbered " +
                 std::to_string(base) + ".." + std::to_string(base + num_points - 1));
      }
      (end == 0 ? s.a : s.b) = static_cast<std::uint32_t>(v - base);
    }
    if (has_markers && line.tokens.size() >= 4) {
      s.marker =
          static_cast<int>(parse_integer(line.tokens[3], path, line.number, "boundary marker of " + what));
    }
    domain.segments.push_back(s);
  }

  // Triangle requires the hole section; CGAL writes .poly files without it,
  // so a file that ends after the segments has no holes.
  if (cursor.at_end()) return domain;
  const TextLine& hole_header = cursor.next("the hole header '<#holes>'");
  const std::uint32_t num_holes =
      parse_count(hole_header.tokens[0], path, hole_header.number, "number of holes");
  for (std::uint32_t k = 0; k < num_holes; ++k) {
    const std::string what = "hole " + std::to_string(base + k) + " of " + std::to_string(num_holes);
    const TextLine& line = cursor.next(what);
    need_tokens(path, line, 3, what + " ('<index> <x> <y>')");
    domain.holes.push_back({parse_coordinate(line.tokens[1], path, line.number, "x of " + what),
                            parse_coordinate(line.tokens[2], path, line.number, "y of " + what)});
  }
  // An optional regional-attributes section may follow; meshing ignores it.
  return domain;
}

}  // namespace nicemesh::io::detail
