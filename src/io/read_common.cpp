#include "io/read_common.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>

namespace nicemesh::io::detail {

std::string read_file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file for reading");
  std::ostringstream contents;
  contents << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return contents.str();
}

void fail(const std::string& file, std::size_t line, const std::string& what) {
  if (line == 0) throw InputError(file + ": " + what);
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

std::vector<TextLine> split_lines(std::string_view text, char comment, std::string_view separators,
                                  bool keep_empty) {
  std::vector<TextLine> lines;
  std::size_t number = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++number;
    if (comment != '\0') {
      const std::size_t hash = line.find(comment);
      if (hash != std::string_view::npos) line = line.substr(0, hash);
    }
    TextLine parsed;
    parsed.number = number;
    auto is_separator = [&](char c) {
      return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' ||
             separators.find(c) != std::string_view::npos;
    };
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_separator(line[i])) ++i;
      const std::size_t start = i;
      while (i < line.size() && !is_separator(line[i])) ++i;
      if (i > start) parsed.tokens.push_back(line.substr(start, i - start));
    }
    if (!parsed.tokens.empty() || keep_empty) lines.push_back(std::move(parsed));
  }
  return lines;
}

double parse_coordinate(std::string_view token, const std::string& file, std::size_t line,
                        const std::string& what) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec == std::errc::result_out_of_range) {
    fail(file, line, what + " '" + std::string(token) + "' is out of the range of double");
  }
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
    fail(file, line, what + ": expected a number, found '" + std::string(token) + "'");
  }
  if (!std::isfinite(value)) {
    fail(file, line,
         what + " is not finite ('" + std::string(token) + "'): NaN/inf coordinates are not allowed");
  }
  return value;
}

long long parse_integer(std::string_view token, const std::string& file, std::size_t line,
                        const std::string& what) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  long long value = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty()) {
    fail(file, line, what + ": expected an integer, found '" + std::string(token) + "'");
  }
  return value;
}

std::uint32_t parse_count(std::string_view token, const std::string& file, std::size_t line,
                          const std::string& what, long long max) {
  const long long value = parse_integer(token, file, line, what);
  if (value < 0 || value > max) {
    fail(file, line,
         what + " " + std::to_string(value) + " is out of range (0.." + std::to_string(max) + ")");
  }
  return static_cast<std::uint32_t>(value);
}

}  // namespace nicemesh::io::detail
