#pragma once
// A numeric CSV with a header line, held column by column; every error names the file, the line and the
// column, and what the file has instead.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphflume::app {

// A record file that cannot be used as given (bad line, missing column, uneven sampling).
struct CsvError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CsvTable {
  std::string file;
  std::vector<std::string> columns;          // header names, in file order
  std::vector<std::vector<double>> values;   // values[column][row]
  std::vector<int> lines;                    // file line (1-based) of each row
  std::size_t rows() const { return lines.size(); }
  // Index of the column called `name`; throws CsvError listing the columns that exist.
  std::size_t column(const std::string& name) const;
};

// Comma-separated, first non-comment line the header; blank lines and lines starting with '#' skipped.
CsvTable read_csv(const std::string& path);

// The step of the first column (time), checked uniform: each step within `tolerance` (relative) of the
// first one, so that a gap or a repeated row is caught where it is. Returns the mean step over the record.
double uniform_step(const CsvTable& t, double tolerance = 1e-3);

}  // namespace sphflume::app
