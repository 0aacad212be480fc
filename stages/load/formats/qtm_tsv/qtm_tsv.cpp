#include "stages/load/formats/qtm_tsv/qtm_tsv.hpp"

#include "stages/load/plausible.hpp"

#include <charconv>
#include <cmath>
#include <limits>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::qtm {
namespace {

struct Line {
  long number;  // 1-based
  std::vector<std::string_view> fields;
  std::size_t raw_fields = 0;  // tab-separated fields before trailing empty ones were dropped
};

std::string_view strip(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  return s;
}

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> out;
  long n = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view l = text.substr(pos, end - pos);
    if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
    ++n;
    Line line{n, {}};
    std::size_t p = 0;
    while (true) {
      const std::size_t t = l.find('\t', p);
      line.fields.push_back(strip(l.substr(p, t == std::string_view::npos ? l.npos : t - p)));
      if (t == std::string_view::npos) break;
      p = t + 1;
    }
    line.raw_fields = line.fields.size();
    // Rows ending in a tab: the empty last field is not data.
    while (line.fields.size() > 1 && line.fields.back().empty()) line.fields.pop_back();
    if (!(line.fields.size() == 1 && line.fields[0].empty())) out.push_back(std::move(line));
    pos = end + 1;
  }
  return out;
}

bool is_header_key(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s) {
    if (!((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return s.front() >= 'A' && s.front() <= 'Z';
}

double number(std::string_view s, const std::string& file, long line, long col,
              const std::string& what) {
  if (s.empty() || s == "NaN" || s == "nan" || s == "-") return kNaN;
  double v = 0.0;
  const char* b = s.data();
  if (*b == '+') ++b;
  const auto r = std::from_chars(b, s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) {
    throw InputError(file, "not a number: '" + std::string(s) + "'", line, col, what);
  }
  return v;
}

// Reads the header lines; returns the index of the first non-header line.
std::size_t read_header(const std::vector<Line>& lines, TsvHeader& h) {
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    const auto& f = lines[i].fields;
    if (!is_header_key(f[0])) break;
    std::vector<std::string> vals;
    for (std::size_t k = 1; k < f.size(); ++k) vals.emplace_back(f[k]);
    h.entries.emplace_back(std::string(f[0]), std::move(vals));
    h.line_numbers.push_back(lines[i].number);
  }
  return i;
}

double header_number(const TsvHeader& h, std::string_view key, const std::string& file,
                     bool required) {
  const std::string* v = h.find(key);
  if (!v) {
    if (required) throw InputError(file, "header key " + std::string(key) + " missing");
    return kNaN;
  }
  return number(*v, file, h.line(key), 2, std::string(key));
}

// FREQUENCY: present, a number, positive and plausible for the record (plausible.hpp); each
// fault named at its line.
double header_rate(const TsvHeader& h, RecordKind kind, const std::string& file) {
  const double rate = header_number(h, "FREQUENCY", file, true);
  const long line = h.line("FREQUENCY");
  if (!(rate > 0.0)) throw InputError(file, "FREQUENCY must be positive", line, 2, "FREQUENCY");
  check_sampling_rate(rate, kind, file, line, 2, "FREQUENCY");
  return rate;
}

}  // namespace

const std::string* TsvHeader::find(std::string_view key) const {
  for (const auto& [k, v] : entries) {
    if (k == key) return v.empty() ? nullptr : &v.front();
  }
  return nullptr;
}

long TsvHeader::line(std::string_view key) const {
  for (std::size_t i = 0; i < entries.size() && i < line_numbers.size(); ++i) {
    if (entries[i].first == key) return line_numbers[i];
  }
  return 0;
}

const std::vector<std::string>* TsvHeader::values(std::string_view key) const {
  for (const auto& [k, v] : entries) {
    if (k == key) return &v;
  }
  return nullptr;
}

bool looks_like_qtm_tsv(std::string_view text) {
  return text.starts_with("NO_OF_FRAMES\t") || text.starts_with("NO_OF_SAMPLES\t");
}

bool is_force_export(std::string_view text) {
  return text.find("\nDATA_INCLUDED\tForce") != std::string_view::npos ||
         text.find("\nFORCE_PLATE_") != std::string_view::npos;
}

Markers3d parse_markers_3d(std::string_view text, const std::string& file) {
  const std::vector<Line> lines = split_lines(text);
  Markers3d m;
  std::size_t i = read_header(lines, m.header);
  m.rate_hz = header_rate(m.header, RecordKind::markers, file);
  const double nf = header_number(m.header, "NO_OF_FRAMES", file, false);
  if (const auto* names = m.header.values("MARKER_NAMES")) m.names = *names;
  if (m.names.empty()) throw InputError(file, "header key MARKER_NAMES missing or empty");
  const std::size_t nm = m.names.size();
  // The column-header row (Frame, Time, <name> X, ...) is optional in older exports.
  std::size_t first_col = 0;
  if (i < lines.size() && lines[i].fields[0] == "Frame") {
    const auto& f = lines[i].fields;
    first_col = (f.size() > 1 && f[1] == "Time") ? 2 : 1;
    if (f.size() < first_col + 3 * nm) {
      throw InputError(file,
                       "column header has " + std::to_string(f.size()) + " columns; " +
                           std::to_string(nm) + " markers need " +
                           std::to_string(first_col + 3 * nm),
                       lines[i].number);
    }
    ++i;
  } else {
    first_col = 0;
  }
  const std::size_t nrows = lines.size() - i;
  m.positions_mm.assign(nm, Eigen::MatrixXd(static_cast<Eigen::Index>(nrows), 3));
  for (std::size_t r = 0; r < nrows; ++r) {
    const Line& l = lines[i + r];
    // A row whose last markers are missing ends in empty fields: they were
    // dropped by split_lines but are there (missing = NaN below).
    if (l.raw_fields < first_col + 3 * nm) {
      throw InputError(file,
                       "row has " + std::to_string(l.raw_fields) + " fields, expected " +
                           std::to_string(first_col + 3 * nm),
                       l.number);
    }
    if (first_col >= 1)
      m.frame.push_back(std::lround(number(l.fields[0], file, l.number, 1, "Frame")));
    if (first_col >= 2) m.time_s.push_back(number(l.fields[1], file, l.number, 2, "Time"));
    for (std::size_t k = 0; k < nm; ++k) {
      Eigen::MatrixXd& p = m.positions_mm[k];
      const auto row = static_cast<Eigen::Index>(r);
      for (int a = 0; a < 3; ++a) {
        const std::size_t c = first_col + 3 * k + static_cast<std::size_t>(a);
        const std::string_view field = c < l.fields.size() ? l.fields[c] : std::string_view{};
        p(row, a) =
            number(field, file, l.number, static_cast<long>(c + 1), m.names[k] + " " + "XYZ"[a]);
      }
      if (p.row(row).hasNaN() || (p(row, 0) == 0.0 && p(row, 1) == 0.0 && p(row, 2) == 0.0)) {
        p.row(row).setConstant(kNaN);
      }
    }
  }
  m.frames = static_cast<long>(nrows);
  if (std::isfinite(nf) && std::lround(nf) != m.frames) {
    throw InputError(file,
                     "NO_OF_FRAMES is " + std::to_string(std::lround(nf)) + " but " +
                         std::to_string(m.frames) + " data rows follow (truncated?)",
                     m.header.line("NO_OF_FRAMES"), 2, "NO_OF_FRAMES");
  }
  if (m.time_s.empty()) {
    for (std::size_t r = 0; r < nrows; ++r) {
      const double fr =
          m.frame.empty() ? static_cast<double>(r + 1) : static_cast<double>(m.frame[r]);
      m.time_s.push_back((fr - 1.0) / m.rate_hz);
    }
  }
  return m;
}

PlateForce parse_force(std::string_view text, const std::string& file) {
  const std::vector<Line> lines = split_lines(text);
  PlateForce pf;
  std::size_t i = read_header(lines, pf.header);
  pf.rate_hz = header_rate(pf.header, RecordKind::force, file);
  const double ns = header_number(pf.header, "NO_OF_SAMPLES", file, false);
  const double fs = header_number(pf.header, "FIRST_SAMPLE", file, false);
  pf.first_sample = std::isfinite(fs) ? std::lround(fs) : 1;
  if (const auto* v = pf.header.find("FORCE_PLATE_NAME")) pf.plate_name = *v;
  if (const auto* v = pf.header.find("FORCE_PLATE_TYPE")) pf.plate_type = *v;
  if (const auto* v = pf.header.find("DESCRIPTION")) {
    pf.local_coordinates = v->find("local") != std::string::npos;
  }
  const char* corner[4] = {"POSX_POSY", "NEGX_POSY", "NEGX_NEGY", "POSX_NEGY"};
  for (int k = 0; k < 4; ++k) {
    for (int a = 0; a < 3; ++a) {
      const std::string key =
          std::string("FORCE_PLATE_CORNER_") + corner[k] + "_" + std::string(1, "XYZ"[a]);
      pf.corners_mm(a, k) = header_number(pf.header, key, file, true);
    }
  }
  pf.length_mm = header_number(pf.header, "FORCE_PLATE_LENGTH", file, false);
  pf.width_mm = header_number(pf.header, "FORCE_PLATE_WIDTH", file, false);
  if (i >= lines.size()) throw InputError(file, "no column header row after the header");
  const auto& cols = lines[i].fields;
  auto col = [&](std::string_view name) -> std::size_t {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (cols[c] == name) return c;
    }
    throw InputError(file, "column '" + std::string(name) + "' missing", lines[i].number);
  };
  const std::size_t c_sample = col("Sample"), c_time = col("Time");
  const char* names[9] = {"Force_X",  "Force_Y", "Force_Z", "Moment_X", "Moment_Y",
                          "Moment_Z", "COP_X",   "COP_Y",   "COP_Z"};
  std::size_t c[9];
  for (int k = 0; k < 9; ++k) c[k] = col(names[k]);
  ++i;
  const std::size_t nrows = lines.size() - i;
  const auto n = static_cast<Eigen::Index>(nrows);
  pf.force_N.resize(n, 3);
  pf.moment_Nm.resize(n, 3);
  pf.cop_mm.resize(n, 3);
  std::size_t need = std::max(c_sample, c_time);
  for (std::size_t k : c) need = std::max(need, k);
  for (std::size_t r = 0; r < nrows; ++r) {
    const Line& l = lines[i + r];
    if (l.fields.size() <= need) {
      throw InputError(file,
                       "row has " + std::to_string(l.fields.size()) + " fields, expected " +
                           std::to_string(need + 1),
                       l.number);
    }
    pf.sample.push_back(std::lround(
        number(l.fields[c_sample], file, l.number, static_cast<long>(c_sample + 1), "Sample")));
    pf.time_s.push_back(
        number(l.fields[c_time], file, l.number, static_cast<long>(c_time + 1), "Time"));
    const auto row = static_cast<Eigen::Index>(r);
    for (int k = 0; k < 9; ++k) {
      const double v =
          number(l.fields[c[k]], file, l.number, static_cast<long>(c[k] + 1), names[k]);
      if (k < 3)
        pf.force_N(row, k) = v;
      else if (k < 6)
        pf.moment_Nm(row, k - 3) = v;
      else
        pf.cop_mm(row, k - 6) = v;
    }
  }
  if (std::isfinite(ns) && std::lround(ns) != static_cast<long>(nrows)) {
    throw InputError(file,
                     "NO_OF_SAMPLES is " + std::to_string(std::lround(ns)) + " but " +
                         std::to_string(nrows) + " data rows follow (truncated?)",
                     pf.header.line("NO_OF_SAMPLES"), 2, "NO_OF_SAMPLES");
  }
  return pf;
}

}  // namespace quadwalk::qtm
