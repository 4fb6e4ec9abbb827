#include "app/csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace sphflume::app {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  std::string out = s.substr(a, b - a + 1);
  if (out.size() >= 2 && out.front() == '"' && out.back() == '"') out = out.substr(1, out.size() - 2);
  return out;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

std::string list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c] == name) return c;
  throw CsvError(file + ": no column '" + name + "'; the header has: " + list(columns));
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CsvError(path + ": cannot open the file");
  CsvTable t;
  t.file = path;
  std::string line;
  for (int lineno = 1; std::getline(in, line); ++lineno) {
    const std::string body = trim(line);
    if (body.empty() || body.front() == '#') continue;
    const auto fields = split(line);
    const std::string where = path + ":" + std::to_string(lineno);
    if (t.columns.empty()) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (fields[c].empty()) throw CsvError(where + ": header field " + std::to_string(c + 1) + " is empty");
        for (std::size_t d = 0; d < c; ++d)
          if (fields[d] == fields[c]) throw CsvError(where + ": column '" + fields[c] + "' appears twice in the header");
      }
      t.columns = fields;
      t.values.resize(fields.size());
      continue;
    }
    if (fields.size() != t.columns.size())
      throw CsvError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                     std::to_string(t.columns.size()) + " (" + list(t.columns) + ")");
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const char* s = fields[c].c_str();
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(s, &end);
      if (fields[c].empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        throw CsvError(where + ": column '" + t.columns[c] + "' = '" + fields[c] + "': expected a finite number");
      t.values[c].push_back(v);
    }
    t.lines.push_back(lineno);
  }
  if (t.columns.empty()) throw CsvError(path + ": no header line (expected e.g. 't,eta')");
  if (t.rows() == 0) throw CsvError(path + ": no data rows below the header (" + list(t.columns) + ")");
  return t;
}

double uniform_step(const CsvTable& t, double tolerance) {
  const auto& time = t.values.front();
  const std::string& tn = t.columns.front();
  if (t.rows() < 2) throw CsvError(t.file + ": one data row: a record needs at least two samples of '" + tn + "'");
  const double dt0 = time[1] - time[0];
  for (std::size_t i = 1; i < t.rows(); ++i) {
    const double d = time[i] - time[i - 1];
    if (!(d > 0.0))
      throw CsvError(t.file + ":" + std::to_string(t.lines[i]) + ": " + tn + " = " + num(time[i]) + " does not increase " +
                     "after " + tn + " = " + num(time[i - 1]) + " (line " + std::to_string(t.lines[i - 1]) +
                     "): the first column is time and must increase");
    if (std::abs(d - dt0) > tolerance * dt0)
      throw CsvError(t.file + ":" + std::to_string(t.lines[i]) + ": " + tn + " = " + num(time[i]) + " follows " + tn +
                     " = " + num(time[i - 1]) + " (line " + std::to_string(t.lines[i - 1]) + ") by " + num(d) +
                     " s: the record must be uniformly sampled, step " + num(dt0) + " s as in the first two rows (" +
                     "tolerance " + num(100.0 * tolerance) + " %)");
  }
  return (time.back() - time.front()) / static_cast<double>(t.rows() - 1);
}

}  // namespace sphflume::app
