// Minimal reader for the cited reference tables: '#' lines are comments (citation, parameters),
// the first other line is the header row, the rest are numeric rows.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace particula::analytic::test {

struct CsvTable {
  std::vector<std::string> comments;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  [[nodiscard]] std::size_t index(const std::string& name) const {
    for (std::size_t j = 0; j < columns.size(); ++j)
      if (columns[j] == name) return j;
    throw std::out_of_range("CsvTable: no column '" + name + "'");
  }
  [[nodiscard]] std::vector<double> column(const std::string& name) const {
    const std::size_t j = index(name);
    std::vector<double> out;
    for (const auto& row : rows) out.push_back(row.at(j));
    return out;
  }
  // "key=value" pairs found in the comment lines, e.g. "R1=0.5 R2=1 Omega1=1".
  [[nodiscard]] std::map<std::string, double> parameters() const {
    std::map<std::string, double> out;
    for (const auto& line : comments) {
      std::istringstream words(line);
      std::string word;
      while (words >> word) {
        // Allow "(N=400" and "nu=1;" as written in prose.
        while (!word.empty() && (word.front() == '(')) word.erase(0, 1);
        while (!word.empty() && (word.back() == ';' || word.back() == ',' || word.back() == ')'))
          word.pop_back();
        const auto eq = word.find('=');
        if (eq == std::string::npos || eq == 0 || eq + 1 == word.size()) continue;
        double value = 0.0;
        const char* first = word.data() + eq + 1;
        const char* last = word.data() + word.size();
        const auto [ptr, ec] = std::from_chars(first, last, value);
        if (ec == std::errc{} && ptr == last) out[word.substr(0, eq)] = value;
      }
    }
    return out;
  }
};

inline double parse_number(const std::string& cell, const std::string& where) {
  double value = 0.0;
  const char* last = cell.data() + cell.size();
  const auto [ptr, ec] = std::from_chars(cell.data(), last, value);
  if (ec != std::errc{} || ptr != last)
    throw std::runtime_error(where + ": not a number: '" + cell + "'");
  return value;
}

inline std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) cells.push_back(cell);
  return cells;
}

inline CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  CsvTable table;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line.front() == '#') {
      table.comments.push_back(line.substr(1));
      continue;
    }
    auto cells = split(line);
    if (table.columns.empty()) {
      table.columns = std::move(cells);
      continue;
    }
    const std::string where = path + ":" + std::to_string(line_no);
    if (cells.size() != table.columns.size())
      throw std::runtime_error(where + ": expected " + std::to_string(table.columns.size()) +
                               " cells");
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(parse_number(c, where));
    table.rows.push_back(std::move(row));
  }
  if (table.columns.empty() || table.rows.empty()) throw std::runtime_error(path + ": no data");
  return table;
}

}  // namespace particula::analytic::test

namespace particula::analytic::test {

// Half a unit in the last place of `value` printed with `digits` significant digits (%.{digits}g):
// the rounding error of a correctly printed number, the natural tolerance against a table.
inline double printed_half_unit(double value, int digits) {
  if (value == 0.0) return 0.0;
  const double exponent = std::floor(std::log10(std::abs(value)));
  return 0.5 * std::pow(10.0, exponent - (digits - 1));
}

}  // namespace particula::analytic::test
