#include "stages/load/formats/plain_text/csv_table.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>

#include "stages/common/errors.hpp"

namespace quadwalk {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto ca = static_cast<unsigned char>(a[i]);
    const auto cb = static_cast<unsigned char>(b[i]);
    if (std::tolower(ca) != std::tolower(cb)) return false;
  }
  return true;
}

// Splits one line on commas into trimmed fields (no quoting: the format's
// fields are numbers and plain names).
void split(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      out.push_back(trim(line.substr(start)));
      return;
    }
    out.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

// A field: empty or NaN (any case) is missing; otherwise it must be a
// complete decimal number.
bool parse_field(std::string_view s, double& value) {
  if (s.empty() || iequals(s, "nan")) {
    value = nan;
    return true;
  }
  return parse_number(s, value);
}

}  // namespace

bool parse_number(std::string_view s, double& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  return ec == std::errc() && ptr == s.data() + s.size() && std::isfinite(value);
}

long CsvTable::find(std::string_view name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<long>(i);
  }
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (iequals(columns[i], name)) return static_cast<long>(i);
  }
  return -1;
}

std::size_t CsvTable::require(std::string_view name) const {
  const long i = find(name);
  if (i < 0) {
    std::string have;
    for (const auto& c : columns) have += (have.empty() ? "" : ",") + c;
    throw InputError(
        file, "missing required column '" + std::string(name) + "' (header has: " + have + ")", 1);
  }
  return static_cast<std::size_t>(i);
}

CsvTable parse_csv_table(std::string_view text, const std::string& file) {
  CsvTable table;
  table.file = file;
  std::vector<std::string_view> fields;
  long line_no = 0;
  bool have_header = false;
  std::size_t pos = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // UTF-8 byte-order mark
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    split(line, fields);
    if (!have_header) {
      for (std::size_t c = 0; c < fields.size(); ++c) {
        const std::string name(fields[c]);
        double probe = 0;
        if (name.empty()) {
          throw InputError(file, "header has an empty column name", line_no,
                           static_cast<long>(c + 1));
        }
        if (parse_field(fields[c], probe)) {
          throw InputError(
              file, "expected a header line of column names, found the number '" + name + "'",
              line_no, static_cast<long>(c + 1));
        }
        if (std::find(table.columns.begin(), table.columns.end(), name) != table.columns.end()) {
          throw InputError(file, "duplicate column name '" + name + "'", line_no,
                           static_cast<long>(c + 1));
        }
        table.columns.push_back(name);
      }
      // One row per remaining line at most: reserving that much once avoids regrowing every
      // column (each regrowth copies the column and touches fresh memory).
      std::size_t rows_left = 1;
      for (std::size_t at = text.find('\n', pos); at != std::string_view::npos;
           at = text.find('\n', at + 1)) {
        ++rows_left;
      }
      table.values.resize(table.columns.size());
      for (auto& column : table.values) column.reserve(rows_left);
      table.line_of_row.reserve(rows_left);
      have_header = true;
      continue;
    }
    if (fields.size() != table.columns.size()) {
      throw InputError(file,
                       "expected " + std::to_string(table.columns.size()) +
                           " comma-separated fields as in the header, found " +
                           std::to_string(fields.size()),
                       line_no);
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double v = 0;
      if (!parse_field(fields[c], v)) {
        throw InputError(
            file,
            "expected a number (or empty/NaN for missing), got '" + std::string(fields[c]) + "'",
            line_no, static_cast<long>(c + 1), table.columns[c]);
      }
      table.values[c].push_back(v);
    }
    table.line_of_row.push_back(line_no);
  }
  if (!have_header) throw InputError(file, "file is empty: expected a header line and data rows");
  if (table.rows() == 0) throw InputError(file, "no data rows after the header", 1);
  return table;
}

Sampling check_uniform_time(const CsvTable& table, std::size_t time_column) {
  const std::vector<double>& t = table.values[time_column];
  const std::string& name = table.columns[time_column];
  const std::size_t n = t.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(t[i])) {
      throw InputError(table.file, "time is missing: every row needs a time", table.line_of_row[i],
                       static_cast<long>(time_column + 1), name);
    }
  }
  if (n < 2) {
    throw InputError(table.file, "need at least two samples to know the sampling rate",
                     table.line_of_row[0]);
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(t[i] > t[i - 1])) {
      throw InputError(table.file,
                       "time is not increasing: " + std::to_string(t[i]) + " s after " +
                           std::to_string(t[i - 1]) + " s",
                       table.line_of_row[i], static_cast<long>(time_column + 1), name);
    }
  }
  std::vector<double> dt(n - 1);
  for (std::size_t i = 1; i < n; ++i) dt[i - 1] = t[i] - t[i - 1];
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < dt.size(); ++i) {
    // 25% leaves room for times printed with few decimals (240 Hz at 0.1 ms
    // resolution varies by 1.2%) while catching a dropped or doubled sample.
    if (std::abs(dt[i] - median) > 0.25 * median) {
      throw InputError(table.file,
                       "non-uniform sampling: interval " + std::to_string(dt[i]) +
                           " s differs from the file's interval " + std::to_string(median) + " s",
                       table.line_of_row[i + 1], static_cast<long>(time_column + 1), name);
    }
  }
  // Least-squares line t = t0 + i * h gives the rate free of print rounding.
  double si = 0, st = 0, sii = 0, sit = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    si += x;
    st += t[i];
    sii += x * x;
    sit += x * t[i];
  }
  const double nn = static_cast<double>(n);
  const double h = (nn * sit - si * st) / (nn * sii - si * si);
  double t0 = (st - h * si) / nn;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(t[i] - (t0 + h * static_cast<double>(i))) > 0.5 * h) {
      throw InputError(table.file, "non-uniform sampling: time drifts from a uniform clock",
                       table.line_of_row[i], static_cast<long>(time_column + 1), name);
    }
  }
  double rate = 1.0 / h;
  // Snap a rate within 1 ppm of an integer (1000 Hz, 240 Hz) to it, and the
  // origin to the first sample when it lies within print rounding of it.
  if (std::abs(rate - std::round(rate)) < 1e-6 * rate) rate = std::round(rate);
  if (std::abs(t0 - t[0]) < 0.01 * h) t0 = t[0];
  return {t0, rate};
}

}  // namespace quadwalk
