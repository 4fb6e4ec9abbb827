#include "sphflume/io/number_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>

namespace sphflume {
namespace {

std::vector<std::string> split_cells(std::string line) {
  if (auto c = line.find('#'); c != std::string::npos) line.resize(c);
  const bool csv = line.find(',') != std::string::npos;
  std::vector<std::string> cells;
  std::string cell;
  auto flush = [&](bool keep_empty) {
    const auto b = cell.find_first_not_of(" \t\r\"");
    const auto e = cell.find_last_not_of(" \t\r\"");
    std::string trimmed = b == std::string::npos ? "" : cell.substr(b, e - b + 1);
    if (keep_empty || !trimmed.empty()) cells.push_back(trimmed);
    cell.clear();
  };
  for (char ch : line) {
    const bool sep = csv ? ch == ',' : (ch == ' ' || ch == '\t' || ch == ';');
    if (sep) flush(csv);
    else cell += ch;
  }
  flush(csv && !cells.empty());
  return cells;
}

bool parse_number(const std::string& s, double& v) {
  if (s.empty()) {
    v = std::nan("");
    return true;
  }
  char* end = nullptr;
  v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

bool all_numbers(const std::vector<std::string>& cells) {
  double v;
  return std::all_of(cells.begin(), cells.end(), [&](const std::string& c) { return !c.empty() && parse_number(c, v); });
}

}  // namespace

NumberTable read_number_table(const std::string& path, const std::string& shown) {
  std::ifstream in(path);
  if (!in) throw TableError(shown + ": cannot open the file");
  NumberTable t;
  t.file = shown;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const std::vector<std::string> cells = split_cells(line);
    if (cells.empty()) continue;
    if (t.columns.empty()) {
      t.columns.resize(cells.size());
      if (!all_numbers(cells)) {
        t.names = cells;
        continue;
      }
      for (std::size_t c = 0; c < cells.size(); ++c) t.names.push_back(std::to_string(c + 1));
    }
    if (cells.size() != t.columns.size())
      throw TableError(shown + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) + " cells, expected " +
                       std::to_string(t.columns.size()) + " as in the first line");
    for (std::size_t c = 0; c < cells.size(); ++c) {
      double v;
      if (!parse_number(cells[c], v))
        throw TableError(shown + ":" + std::to_string(lineno) + ": column " + std::to_string(c + 1) + " ('" +
                         t.names[c] + "') = '" + cells[c] + "' is not a number");
      t.columns[c].push_back(v);
    }
    t.lines.push_back(lineno);
  }
  if (t.rows() == 0) throw TableError(shown + ": no rows of numbers");
  return t;
}

std::size_t column_index(const NumberTable& t, const std::string& name, const std::string& key) {
  const bool number = !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) { return std::isdigit(c); });
  if (number) {
    std::size_t i = 0;
    const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), i);
    if (ec == std::errc{} && i >= 1 && i <= t.columns.size()) return i - 1;
  } else {
    const auto it = std::find(t.names.begin(), t.names.end(), name);
    if (it != t.names.end()) return static_cast<std::size_t>(it - t.names.begin());
  }
  std::string there;
  for (std::size_t c = 0; c < t.names.size(); ++c) there += (c ? ", " : "") + std::to_string(c + 1) + " '" + t.names[c] + "'";
  throw TableError(t.file + ": key '" + key + "' = \"" + name + "\": no such column; allowed a name or a number of: " + there);
}

}  // namespace sphflume
