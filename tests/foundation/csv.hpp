// The CSV files the command line writes (evaluations.csv: a header line,
// then a row an evaluation; no quoted fields), read back by the tests.
#pragma once

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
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

// A line's fields; a trailing comma ends in an empty one.
inline std::vector<std::string> csv_fields(const std::string &line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string field; std::getline(s, field, ',');) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

inline Csv read_csv(const std::filesystem::path &file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot be read");
  Csv csv;
  std::string line;
  if (std::getline(in, line)) csv.header = csv_fields(line);
  while (std::getline(in, line)) csv.rows.push_back(csv_fields(line));
  return csv;
}

}  // namespace mfal::test
