#include "stages/load/formats/opensim/opensim.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::opensim {
namespace {

std::string_view strip(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  return s;
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    out.push_back(l);
    if (end == text.size()) break;
    pos = end + 1;
  }
  return out;
}

// Splits on tabs, or on runs of whitespace when the line holds no tab.
std::vector<std::string_view> fields_of(std::string_view l) {
  std::vector<std::string_view> out;
  if (l.find('\t') != std::string_view::npos) {
    std::size_t p = 0;
    while (true) {
      const std::size_t t = l.find('\t', p);
      out.push_back(strip(l.substr(p, t == std::string_view::npos ? l.npos : t - p)));
      if (t == std::string_view::npos) break;
      p = t + 1;
    }
  } else {
    std::size_t p = 0;
    while (p < l.size()) {
      while (p < l.size() && l[p] == ' ') ++p;
      const std::size_t b = p;
      while (p < l.size() && l[p] != ' ') ++p;
      if (p > b) out.push_back(l.substr(b, p - b));
    }
  }
  return out;
}

// Line 2 and 3 of a .trc: keys and values separated by tabs, where writers put runs of tabs
// and spaces (OpenSim's own Moco example has "100.0\t\t 100.0\t\t 238"): one separator each.
std::vector<std::string_view> header_fields(std::string_view l) {
  std::vector<std::string_view> out;
  std::size_t p = 0;
  auto sep = [](char c) { return c == '\t' || c == ' '; };
  while (p < l.size()) {
    while (p < l.size() && sep(l[p])) ++p;
    const std::size_t b = p;
    while (p < l.size() && !sep(l[p])) ++p;
    if (p > b) out.push_back(l.substr(b, p - b));
  }
  return out;
}

double number(std::string_view s, const std::string& file, long line, long col) {
  if (s.empty() || s == "NaN" || s == "nan") return kNaN;
  double v = 0.0;
  const char* b = s.data();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    throw InputError(file, "not a number: '" + std::string(s) + "'", line, col);
  }
  return v;
}

// A count written in the header (NumMarkers, NumFrames, nRows): a whole number that fits, or
// an InputError quoting the text as written (never an overflowed conversion).
long header_count(std::string_view text, const std::string& file, long line, const char* key) {
  const double v = number(text, file, line, 0);
  if (!std::isfinite(v) || v < 0.0 || v > 1e9 || v != std::floor(v)) {
    throw InputError(file, std::string(key) + " '" + std::string(text) + "' is not a count", line,
                     0, key);
  }
  return static_cast<long>(v);
}

}  // namespace

double uniform_rate(const std::vector<double>& t, const std::string& file, const char* what) {
  if (t.size() < 2) throw InputError(file, std::string(what) + ": fewer than 2 samples");
  const double span = t.back() - t.front();
  if (!(span > 0.0)) throw InputError(file, std::string(what) + ": time does not increase");
  const double dt = span / static_cast<double>(t.size() - 1);
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!(std::fabs(t[i] - (t.front() + static_cast<double>(i) * dt)) <= 0.25 * dt)) {
      throw InputError(file, std::string(what) + ": sample " + std::to_string(i + 1) +
                                 " at t = " + std::to_string(t[i]) +
                                 " s is off the uniform grid (non-uniform sampling)");
    }
  }
  return 1.0 / dt;
}

const std::string* Trc::find(std::string_view key) const {
  for (const auto& [k, v] : header) {
    if (k == key) return &v;
  }
  return nullptr;
}

long Mot::column(std::string_view label) const {
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c] == label) return static_cast<long>(c);
  }
  return -1;
}

bool looks_like_trc(std::string_view text) {
  return text.starts_with("PathFileType");
}

bool looks_like_mot(std::string_view text) {
  const std::size_t e = text.find("endheader");
  return e != std::string_view::npos && e < 4096;
}

Trc parse_trc(std::string_view text, const std::string& file) {
  const auto lines = lines_of(text);
  if (lines.size() < 5 || !lines[0].starts_with("PathFileType")) {
    throw InputError(file, "not a TRC file: expected PathFileType on line 1 and 5 header lines", 1);
  }
  Trc t;
  const auto l1 = fields_of(lines[0]);
  if (l1.size() > 1) t.path_file_type = std::string(l1[1]);
  const auto keys = header_fields(lines[1]);
  const auto vals = header_fields(lines[2]);
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (keys[k].empty()) continue;
    t.header.emplace_back(std::string(keys[k]), k < vals.size() ? std::string(vals[k]) : "");
  }
  const std::string* rate = t.find("DataRate");
  if (!rate) throw InputError(file, "DataRate missing from the header", 2);
  t.data_rate_hz = number(*rate, file, 3, 1);
  if (!(t.data_rate_hz > 0.0)) {
    throw InputError(file, "DataRate must be positive", 3, 0, "DataRate");
  }
  t.rate_hz = t.data_rate_hz;
  if (const std::string* u = t.find("Units")) t.units = *u;
  // Line 4: Frame#, Time, then each marker name followed by two empty cells.
  const auto l4 = fields_of(lines[3]);
  for (std::size_t k = 2; k < l4.size(); ++k) {
    if (!l4[k].empty()) t.names.emplace_back(l4[k]);
  }
  if (const std::string* nm = t.find("NumMarkers")) {
    const auto n = static_cast<std::size_t>(header_count(*nm, file, 3, "NumMarkers"));
    if (n != t.names.size()) {
      throw InputError(file,
                       "NumMarkers is " + std::to_string(n) + " but line 4 names " +
                           std::to_string(t.names.size()) + " markers",
                       4);
    }
  }
  const std::size_t nm = t.names.size();
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 5; i < lines.size(); ++i) {
    const auto f = fields_of(lines[i]);
    if (f.empty() || (f.size() == 1 && f[0].empty())) continue;  // blank lines
    const auto line = static_cast<long>(i + 1);
    if (f.size() < 2) throw InputError(file, "row has fewer than 2 fields", line);
    t.frame.push_back(std::lround(number(f[0], file, line, 1)));
    t.time_s.push_back(number(f[1], file, line, 2));
    std::vector<double> r(3 * nm, kNaN);
    for (std::size_t c = 2; c < f.size() && c < 2 + 3 * nm; ++c) {
      r[c - 2] = number(f[c], file, line, static_cast<long>(c + 1));
    }
    rows.push_back(std::move(r));
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  for (std::size_t k = 0; k < nm; ++k) {
    Eigen::MatrixXd p(n, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a)
        p(i, a) = rows[static_cast<std::size_t>(i)][3 * k + static_cast<std::size_t>(a)];
      if (p.row(i).hasNaN()) p.row(i).setConstant(kNaN);
    }
    t.positions.push_back(std::move(p));
  }
  if (const std::string* nf = t.find("NumFrames")) {
    const long want = header_count(*nf, file, 3, "NumFrames");
    if (want != static_cast<long>(n)) {
      throw InputError(file, "NumFrames is " + std::to_string(want) + " but " + std::to_string(n) +
                                 " data rows follow (truncated?)");
    }
  }
  // The Time column is what the rows are; DataRate is a claim about them. A trial decimated
  // after capture keeps the original DataRate (std_walking5_markers.trc: 250 Hz, rows 0.04 s
  // apart).
  bool has_time = t.time_s.size() >= 3;
  for (double x : t.time_s) has_time = has_time && std::isfinite(x);
  if (has_time) {
    // The rows' step from their span (times rounded in the file average out), each row on that
    // grid (uniform_rate). A last row off it (std_walking5_markers.trc ends 0.008 s after the
    // row before) is dropped with a warning; a row off it anywhere else is non-uniform
    // sampling, which Raw cannot hold (uniform_rate's error).
    double step = 0.0;
    try {
      step = 1.0 / uniform_rate(t.time_s, file, "Time column");
    } catch (const InputError&) {
      const std::vector<double> head(t.time_s.begin(), t.time_s.end() - 1);
      step = 1.0 / uniform_rate(head, file, "Time column");
      char buf[240];
      std::snprintf(buf, sizeof buf,
                    "Time column: row %zu at t = %g s is off the %g s grid; that last row is "
                    "dropped",
                    t.time_s.size(), t.time_s.back(), step);
      t.warnings.emplace_back(buf);
      t.frame.pop_back();
      t.time_s.pop_back();
      for (auto& p : t.positions) p.conservativeResize(p.rows() - 1, 3);
    }
    const double from_time = 1.0 / step;
    if (std::fabs(from_time - t.data_rate_hz) > 1e-3 * t.data_rate_hz) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "DataRate is %g Hz but the Time column steps by %g s (%g Hz); the Time "
                    "column is used",
                    t.data_rate_hz, step, from_time);
      t.warnings.emplace_back(buf);
      t.rate_hz = from_time;
    }
  }
  return t;
}

Mot parse_mot(std::string_view text, const std::string& file) {
  const auto lines = lines_of(text);
  Mot m;
  std::size_t i = 0;
  bool ended = false;
  for (; i < lines.size(); ++i) {
    const std::string_view l = strip(lines[i]);
    if (l == "endheader") {
      ended = true;
      ++i;
      break;
    }
    const std::size_t eq = l.find('=');
    if (eq == std::string_view::npos) {
      if (i == 0) m.name = std::string(l);
      continue;
    }
    m.header.emplace_back(std::string(strip(l.substr(0, eq))),
                          std::string(strip(l.substr(eq + 1))));
  }
  if (!ended) throw InputError(file, "no 'endheader' line: not an OpenSim .mot/.sto file");
  for (const auto& [k, v] : m.header) {
    if (k == "inDegrees") m.in_degrees = v == "yes";
  }
  while (i < lines.size() && strip(lines[i]).empty()) ++i;
  if (i >= lines.size()) throw InputError(file, "no column labels after 'endheader'");
  for (auto f : fields_of(lines[i])) {
    if (!f.empty()) m.columns.emplace_back(f);
  }
  const long label_line = static_cast<long>(i + 1);
  ++i;
  std::vector<std::vector<double>> rows;
  for (; i < lines.size(); ++i) {
    auto f = fields_of(lines[i]);
    while (!f.empty() && f.back().empty()) f.pop_back();
    if (f.empty()) continue;
    const auto line = static_cast<long>(i + 1);
    if (f.size() != m.columns.size()) {
      throw InputError(file,
                       "row has " + std::to_string(f.size()) + " fields but line " +
                           std::to_string(label_line) + " names " +
                           std::to_string(m.columns.size()) + " columns",
                       line);
    }
    std::vector<double> r;
    for (std::size_t c = 0; c < f.size(); ++c)
      r.push_back(number(f[c], file, line, static_cast<long>(c + 1)));
    rows.push_back(std::move(r));
  }
  m.data.resize(static_cast<Eigen::Index>(rows.size()),
                static_cast<Eigen::Index>(m.columns.size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < m.columns.size(); ++c) {
      m.data(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
    }
  }
  for (const auto& [k, v] : m.header) {
    if (k == "nRows" && header_count(v, file, 0, "nRows") != m.data.rows()) {
      throw InputError(file, "nRows is " + v + " but " + std::to_string(m.data.rows()) +
                                 " data rows follow (truncated?)");
    }
    if (k == "nColumns" && header_count(v, file, 0, "nColumns") != m.data.cols()) {
      throw InputError(file, "nColumns is " + v + " but the labels name " +
                                 std::to_string(m.data.cols()) + " columns");
    }
  }
  return m;
}

}  // namespace quadwalk::opensim
