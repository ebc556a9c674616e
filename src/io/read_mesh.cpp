// Reads a mesh in Triangle's .node/.ele(/.poly) format (read_triangle_mesh).
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "io/formats.hpp"

namespace nicemesh::io {
namespace {

// The lines of a Triangle file as tokens, without comments and blank lines,
// each with its 1-based line number for error messages.
class TokenLines {
 public:
  explicit TokenLines(const std::string& path) : path_(path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot open '" + path + "' for reading");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    text_ = buffer.str();
  }

  // Tokens of the next non-empty line; false at the end of the file.
  bool next(std::vector<std::string_view>& tokens) {
    tokens.clear();
    while (tokens.empty() && pos_ < text_.size()) {
      std::size_t end = text_.find('\n', pos_);
      if (end == std::string::npos) end = text_.size();
      std::string_view line(text_.data() + pos_, end - pos_);
      pos_ = end + 1;
      ++line_number_;
      const std::size_t hash = line.find('#');
      if (hash != std::string_view::npos) {
        comments_.emplace_back(line.substr(hash + 1));
        line = line.substr(0, hash);
      }
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        std::size_t j = i;
        while (j < line.size() && !is_space(line[j])) ++j;
        if (j > i) tokens.push_back(line.substr(i, j - i));
        i = j;
      }
    }
    return !tokens.empty();
  }

  // Reads the next line and requires at least `count` tokens.
  void require(std::vector<std::string_view>& tokens, std::size_t count, const char* what) {
    if (!next(tokens)) fail(std::string("unexpected end of file, expected ") + what);
    if (tokens.size() < count) {
      fail(std::string("expected ") + what + " (" + std::to_string(count) + " numbers), found " +
           std::to_string(tokens.size()));
    }
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(path_ + ":" + std::to_string(line_number_) + ": " + message);
  }

  long long integer(std::string_view token, const char* what) const {
    long long value = 0;
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size()) {
      fail(std::string("expected an integer ") + what + ", found '" + std::string(token) + "'");
    }
    return value;
  }

  double real(std::string_view token, const char* what) const {
    double value = 0;
    if (!token.empty() && token.front() == '+') token.remove_prefix(1);
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) {
      fail(std::string("expected a finite number ") + what + ", found '" + std::string(token) + "'");
    }
    return value;
  }

  const std::vector<std::string>& comments() const { return comments_; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

  std::string path_;
  std::string text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
  std::vector<std::string> comments_;
};

bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

// Converts a node number of the file to a 0-based index, checking the range.
std::uint32_t node_index(const TokenLines& lines, std::string_view token, long long first_index,
                         std::size_t num_nodes) {
  const long long value = lines.integer(token, "node number");
  const long long index = value - first_index;
  if (index < 0 || index >= static_cast<long long>(num_nodes)) {
    lines.fail("node number " + std::to_string(value) + " out of range [" + std::to_string(first_index) +
               ", " + std::to_string(first_index + static_cast<long long>(num_nodes) - 1) + "]");
  }
  return static_cast<std::uint32_t>(index);
}

std::size_t count(const TokenLines& lines, std::string_view token, const char* what) {
  const long long value = lines.integer(token, what);
  if (value < 0 || value > std::numeric_limits<std::uint32_t>::max()) {
    lines.fail(std::string("invalid ") + what + " " + std::to_string(value));
  }
  return static_cast<std::size_t>(value);
}

}  // namespace

Mesh read_triangle_mesh(const std::string& base) {
  Mesh mesh;
  std::vector<std::string_view> tokens;
  long long first_index = 1;

  // --- BASE.node: "N 2 attributes markers", then "i x y [attributes] [marker]".
  TokenLines node(base + ".node");
  node.require(tokens, 1, "the header 'vertices dimension attributes markers'");
  const std::size_t num_nodes = count(node, tokens[0], "number of vertices");
  if (tokens.size() >= 2 && node.integer(tokens[1], "dimension") != 2) node.fail("dimension must be 2");
  mesh.vertices.reserve(num_nodes);
  for (std::size_t i = 0; i < num_nodes; ++i) {
    node.require(tokens, 3, "a vertex line 'number x y'");
    const long long number = node.integer(tokens[0], "vertex number");
    if (i == 0) {
      if (number != 0 && number != 1) node.fail("the first vertex must be numbered 0 or 1");
      first_index = number;
    } else if (number != first_index + static_cast<long long>(i)) {
      node.fail("vertex number " + std::to_string(number) + " out of sequence, expected " +
                std::to_string(first_index + static_cast<long long>(i)));
    }
    mesh.vertices.push_back({node.real(tokens[1], "x"), node.real(tokens[2], "y")});
  }
  for (const std::string& comment : node.comments()) {
    // Written by write_triangle: "# nicemesh mesh; num_input_vertices K".
    const std::size_t at = comment.find("num_input_vertices");
    if (at == std::string::npos) continue;
    const unsigned long long k = std::strtoull(comment.c_str() + at + 18, nullptr, 10);
    if (k <= mesh.vertices.size()) mesh.num_input_vertices = static_cast<std::uint32_t>(k);
  }

  // --- BASE.ele: "T nodes_per_triangle attributes", then "i a b c ...".
  TokenLines ele(base + ".ele");
  ele.require(tokens, 1, "the header 'triangles nodes_per_triangle attributes'");
  const std::size_t num_triangles = count(ele, tokens[0], "number of triangles");
  const long long corners = tokens.size() >= 2 ? ele.integer(tokens[1], "nodes per triangle") : 3;
  if (corners != 3 && corners != 6) ele.fail("nodes per triangle must be 3 or 6");
  mesh.triangles.reserve(num_triangles);
  for (std::size_t i = 0; i < num_triangles; ++i) {
    ele.require(tokens, 1 + static_cast<std::size_t>(corners), "a triangle line 'number a b c'");
    mesh.triangles.push_back({node_index(ele, tokens[1], first_index, num_nodes),
                              node_index(ele, tokens[2], first_index, num_nodes),
                              node_index(ele, tokens[3], first_index, num_nodes)});
  }

  // --- BASE.poly (optional): the boundary edges with their markers.
  const std::string poly_path = base + ".poly";
  if (file_exists(poly_path)) {
    TokenLines poly(poly_path);
    poly.require(tokens, 1, "the header 'vertices dimension attributes markers'");
    const std::size_t listed = count(poly, tokens[0], "number of vertices");
    if (listed != 0 && listed != num_nodes) {
      poly.fail("lists " + std::to_string(listed) + " vertices but " + base + ".node has " +
                std::to_string(num_nodes));
    }
    for (std::size_t i = 0; i < listed; ++i) poly.require(tokens, 3, "a vertex line 'number x y'");
    poly.require(tokens, 1, "the header 'segments markers'");
    const std::size_t num_segments = count(poly, tokens[0], "number of segments");
    const bool has_markers = tokens.size() >= 2 && poly.integer(tokens[1], "marker flag") != 0;
    mesh.boundary_edges.reserve(num_segments);
    for (std::size_t i = 0; i < num_segments; ++i) {
      poly.require(tokens, has_markers ? 4 : 3, "a segment line 'number a b [marker]'");
      BoundaryEdge edge;
      edge.a = node_index(poly, tokens[1], first_index, num_nodes);
      edge.b = node_index(poly, tokens[2], first_index, num_nodes);
      // The file does not say which domain segment an edge lies on.
      edge.segment = 0;
      if (has_markers) {
        const long long marker = poly.integer(tokens[3], "segment marker");
        if (marker < std::numeric_limits<int>::min() || marker > std::numeric_limits<int>::max()) {
          poly.fail("segment marker " + std::to_string(marker) + " out of range");
        }
        edge.marker = static_cast<int>(marker);
      }
      mesh.boundary_edges.push_back(edge);
    }
  }
  return mesh;
}

}  // namespace nicemesh::io
