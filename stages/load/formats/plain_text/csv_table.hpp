#pragma once
// A numeric CSV table as the plain-text trial format defines it
// (docs/spec/trial-format.md): a header line naming the columns, then
// one row of numbers per sample; an empty field or NaN is a missing value.
// Pure parsing of a text buffer: the caller reads the file.

#include <string>
#include <string_view>
#include <vector>

namespace quadwalk {

struct CsvTable {
  std::string file;                         // for error messages
  std::vector<std::string> columns;         // header names, trimmed
  std::vector<std::vector<double>> values;  // values[column][row]; NaN = missing
  std::vector<long> line_of_row;            // 1-based file line of each data row

  std::size_t rows() const { return line_of_row.size(); }
  // Column index by exact name, then case-insensitively; -1 if absent.
  long find(std::string_view name) const;
  // Like find() but throws InputError naming the file and the missing column.
  std::size_t require(std::string_view name) const;
};

// Parses `text` (the whole file). Throws InputError naming `file`, the line
// and the column for: no header, duplicate or empty column names, a row with
// the wrong number of fields, a field that is not a number.
CsvTable parse_csv_table(std::string_view text, const std::string& file);

// A whole, finite decimal number (a leading '+' allowed), read by std::from_chars (correctly
// rounded). False for anything else, including NaN and infinities.
bool parse_number(std::string_view s, double& value);

// The uniform sampling of a time column, checked: strictly increasing, every
// interval within 25% of the median interval, every sample within half an
// interval of the least-squares line. Throws InputError naming the line.
struct Sampling {
  double t0_s;
  double rate_hz;
};
Sampling check_uniform_time(const CsvTable& table, std::size_t time_column);

}  // namespace quadwalk
