// Private helpers shared by the input readers (read_*.cpp): text splitting,
// number parsing with file:line error messages, and the per-format readers
// that read_domain() dispatches to.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nicemesh/nicemesh.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "geometry/format.hpp"
#include "io/formats.hpp"

namespace nicemesh::io::detail {

using geometry::format_number;
using geometry::format_point;

// Whole file as bytes; InputError if it cannot be opened.
std::string read_file_text(const std::string& path);

// "FILE:LINE: what" (or "FILE: what" for line 0).
[[noreturn]] void fail(const std::string& file, std::size_t line, const std::string& what);

// One line of a text file split into tokens. Tokens point into the text
// the lines were made from, which must outlive them.
struct TextLine {
  std::size_t number = 0;  // 1-based
  std::vector<std::string_view> tokens;
};

// Splits text into lines and tokens. Everything from `comment` (if not '\0')
// to the end of the line is dropped; tokens are separated by whitespace and
// by any character of `separators`. Lines without tokens are dropped unless
// keep_empty is set.
std::vector<TextLine> split_lines(std::string_view text, char comment, std::string_view separators,
                                  bool keep_empty);

// Number parsing with the location in the message. parse_coordinate also
// rejects NaN and infinities ("what" names the value, e.g. "x of vertex 3").
double parse_coordinate(std::string_view token, const std::string& file, std::size_t line,
                        const std::string& what);
long long parse_integer(std::string_view token, const std::string& file, std::size_t line,
                        const std::string& what);
// parse_integer, then checks 0 <= value <= max.
std::uint32_t parse_count(std::string_view token, const std::string& file, std::size_t line,
                          const std::string& what, long long max = 100'000'000);

// Readers of the individual formats.
Domain read_triangle(const std::string& path);  // .poly and .node
// CG:SHOP, GeoJSON, earcut rings. With options.boundary_only a CG:SHOP
// instance's additional constraints are left out (and noted) and its points
// off the region boundary are left in the domain unused, for read_domain's
// boundary-only pass to drop.
Domain read_json(const std::string& path, const ReadOptions& options, std::vector<std::string>& notes);
// .dat; with options.boundary_only the STEINER section is left out (noted).
Domain read_poly2tri(const std::string& path, const ReadOptions& options, std::vector<std::string>& notes);
Domain read_jigsaw(const std::string& path);    // .msh
Domain read_cdt(const std::string& path);       // .txt

}  // namespace nicemesh::io::detail
