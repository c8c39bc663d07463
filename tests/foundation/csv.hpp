// The CSV files the command line writes (evaluations.csv: a header line,
// then a row an evaluation), read back by the tests. A field holding a comma,
// a quote or a line break is quoted, a quote inside it doubled (RFC 4180).
#pragma once

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mfal::test {

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // without the header

  // The index of column `name`; throws std::out_of_range when there is none.
  size_t column(const std::string &name) const {
    const auto at = std::find(header.begin(), header.end(), name);
    if (at == header.end()) throw std::out_of_range("no column '" + name + "'");
    return static_cast<size_t>(at - header.begin());
  }
  bool has(const std::string &name) const { return std::find(header.begin(), header.end(), name) != header.end(); }
  // Row `row`'s field in column `name`.
  const std::string &at(size_t row, const std::string &name) const { return rows.at(row).at(column(name)); }
};

// Reads one record from `in` into `fields`; false at the end of the input. A
// quoted field may span lines; a trailing comma ends in an empty field.
inline bool read_record(std::istream &in, std::vector<std::string> &fields) {
  fields.clear();
  std::string line;
  if (!std::getline(in, line)) return false;
  std::string field;
  bool quoted = false;
  for (size_t i = 0;; ++i) {
    if (i == line.size()) {
      if (!quoted) break;
      if (!std::getline(in, line)) throw std::runtime_error("csv: a quoted field is not closed");
      field += '\n';
      i = static_cast<size_t>(-1);
      continue;
    }
    const char ch = line[i];
    if (quoted) {
      if (ch != '"') field += ch;
      else if (i + 1 < line.size() && line[i + 1] == '"') field += '"', ++i;
      else quoted = false;
    } else if (ch == '"' && field.empty()) {
      quoted = true;
    } else if (ch == ',') {
      fields.push_back(std::move(field));
      field.clear();
    } else {
      field += ch;
    }
  }
  fields.push_back(std::move(field));
  return true;
}

inline Csv read_csv(const std::filesystem::path &file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  Csv csv;
  read_record(in, csv.header);
  for (std::vector<std::string> row; read_record(in, row);) csv.rows.push_back(row);
  return csv;
}

}  // namespace mfal::test
