// ../shared/data/INDEX.csv for the tests that sweep the real data: where it
// is, and its rows keyed by column name.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace nicemesh::testdata {

// The shared data folder: beside the source tree (here and in CI).
inline std::string data_dir() { return std::string(NICEMESH_SOURCE_DIR) + "/../shared/data"; }

// RFC 4180 CSV: quoted fields may hold commas, quotes ("") and newlines;
// rows end at LF or CRLF; blank lines are skipped.
inline std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false, any = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
      continue;
    }
    if (c == '"') {
      quoted = true;
      any = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
      any = true;
    } else if (c == '\n' || c == '\r') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        row.push_back(field);
        rows.push_back(row);
      }
      row.clear();
      field.clear();
      any = false;
    } else {
      field += c;
      any = true;
    }
  }
  if (any || !field.empty()) {
    row.push_back(field);
    rows.push_back(row);
  }
  return rows;
}

// One row of INDEX.csv as column -> value (missing trailing fields are
// empty).
using IndexRow = std::map<std::string, std::string>;

// The rows of INDEX.csv after its header, in file order; empty if the file
// is missing.
inline std::vector<IndexRow> read_index_rows() {
  std::ifstream in(data_dir() + "/INDEX.csv", std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const auto table = parse_csv(buffer.str());
  std::vector<IndexRow> rows;
  for (std::size_t r = 1; r < table.size(); ++r) {
    IndexRow row;
    for (std::size_t k = 0; k < table[0].size(); ++k) row[table[0][k]] = k < table[r].size() ? table[r][k] : "";
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace nicemesh::testdata
