#pragma once
// A table of numbers from a text file, as laboratories write them: CSV with a header line of names, or
// columns separated by whitespace, tabs or semicolons with or without a header; `#` starts a comment.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace sphflume {

// Thrown for a file that cannot be read as a table; what() starts with "file:line:".
class TableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NumberTable {
  std::string file;                          // as shown in messages
  std::vector<std::string> names;            // from the header; "1".."n" without one
  std::vector<std::vector<double>> columns;  // columns[c][row]; an empty cell or "nan" is NaN
  std::vector<int> lines;                    // the file line of each row
  std::size_t rows() const { return lines.size(); }
};

// Every row must have as many cells as the first; a cell that is not a number is an error naming its line and
// column. A first line whose cells are not all numbers is the header.
NumberTable read_number_table(const std::string& path, const std::string& shown);

// The column that `name` selects: the header name, or its 1-based number when `name` is all digits. Throws
// TableError naming `key` and the columns there are.
std::size_t column_index(const NumberTable& table, const std::string& name, const std::string& key);

}  // namespace sphflume
