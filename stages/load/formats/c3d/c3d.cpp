#include "stages/load/formats/c3d/c3d.hpp"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>

#include "stages/common/constants.hpp"
#include "stages/common/errors.hpp"

namespace quadwalk::c3d {
namespace {

constexpr std::size_t kBlock = 512;

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string trim(std::string_view s) {
  auto pad = [](char c) { return c == '\0' || c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  std::size_t b = 0, e = s.size();
  while (b < e && pad(s[b])) ++b;
  while (e > b && pad(s[e - 1])) --e;
  return std::string(s.substr(b, e - b));
}

[[noreturn]] void fail(const std::string& file, const std::string& section, std::size_t offset,
                       const std::string& what) {
  throw InputError(file, section + " at byte offset " + std::to_string(offset) + ": " + what);
}

// Bounds-checked access to the file's bytes in the processor's byte order.
class Bytes {
 public:
  Bytes(std::span<const std::uint8_t> b, const std::string& file) : b_(b), file_(file) {}
  std::size_t size() const { return b_.size(); }
  Processor proc = Processor::intel;

  [[noreturn]] void fail(const std::string& section, std::size_t offset,
                         const std::string& what) const {
    c3d::fail(file_, section, offset, what);
  }
  void need(const std::string& section, std::size_t offset, std::size_t n) const {
    if (offset > b_.size() || n > b_.size() - offset) {
      fail(section, offset,
           "file ends at byte " + std::to_string(b_.size()) + " but " + std::to_string(n) +
               " more byte(s) are needed (truncated or inconsistent file)");
    }
  }
  std::uint8_t u8(const std::string& sec, std::size_t off) const {
    need(sec, off, 1);
    return b_[off];
  }
  std::int8_t i8(const std::string& sec, std::size_t off) const {
    return static_cast<std::int8_t>(u8(sec, off));
  }
  std::uint16_t u16(const std::string& sec, std::size_t off) const {
    need(sec, off, 2);
    return raw_u16(off);
  }
  std::int16_t i16(const std::string& sec, std::size_t off) const {
    return static_cast<std::int16_t>(u16(sec, off));
  }
  float f32(const std::string& sec, std::size_t off) const {
    need(sec, off, 4);
    return raw_f32(off);
  }
  // Unchecked versions for the data section, whose extent is checked once.
  std::uint16_t raw_u16(std::size_t off) const {
    const auto lo = static_cast<std::uint16_t>(b_[off]);
    const auto hi = static_cast<std::uint16_t>(b_[off + 1]);
    return proc == Processor::mips ? static_cast<std::uint16_t>((lo << 8) | hi)
                                   : static_cast<std::uint16_t>((hi << 8) | lo);
  }
  float raw_f32(std::size_t off) const {
    const std::uint32_t b0 = b_[off], b1 = b_[off + 1], b2 = b_[off + 2], b3 = b_[off + 3];
    switch (proc) {
      case Processor::intel:
        return std::bit_cast<float>(b0 | (b1 << 8) | (b2 << 16) | (b3 << 24));
      case Processor::mips:
        return std::bit_cast<float>((b0 << 24) | (b1 << 16) | (b2 << 8) | b3);
      case Processor::dec: {
        // VAX F_floating: two little-endian 16-bit words, the first holding
        // sign, exponent (bias 128) and the high mantissa bits, with the
        // binary point before the hidden bit. Swapping the words gives IEEE's
        // bit layout with a value 4 times too large (exponent bias 2 higher).
        const std::uint32_t bits = (b1 << 24) | (b0 << 16) | (b3 << 8) | b2;
        if ((bits & 0x7F800000u) == 0) return 0.0f;  // VAX zero (or reserved operand)
        return std::bit_cast<float>(bits) / 4.0f;
      }
    }
    return 0.0f;
  }
  std::string_view chars(const std::string& sec, std::size_t off, std::size_t n) const {
    need(sec, off, n);
    return {reinterpret_cast<const char*>(b_.data() + off), n};
  }

 private:
  std::span<const std::uint8_t> b_;
  const std::string& file_;
};

void parse_parameters(const Bytes& in, C3dFile& f, std::size_t start, std::size_t limit) {
  const std::string sec = "parameter section";
  std::size_t pos = start + 4;
  while (pos + 2 <= limit) {
    const std::int8_t name_len_signed = in.i8(sec, pos);
    if (name_len_signed == 0) break;  // end of the section
    const int name_len = std::abs(static_cast<int>(name_len_signed));
    const bool locked = name_len_signed < 0;
    const int id = in.i8(sec, pos + 1);
    const std::size_t record = pos;
    const std::string name =
        upper(trim(in.chars(sec, pos + 2, static_cast<std::size_t>(name_len))));
    const std::size_t next_word = pos + 2 + static_cast<std::size_t>(name_len);
    const std::uint16_t next_off = in.u16(sec, next_word);
    std::size_t q = next_word + 2;
    if (id < 0) {
      Group g;
      g.id = -id;
      g.name = name;
      g.locked = locked;
      const std::uint8_t dlen = in.u8(sec, q);
      g.description = trim(in.chars(sec, q + 1, dlen));
      f.groups.push_back(std::move(g));
    } else if (id > 0) {
      Parameter p;
      p.name = name;
      p.locked = locked;
      p.offset = record;
      const int type = in.i8(sec, q);
      if (type != -1 && type != 1 && type != 2 && type != 4) {
        in.fail(sec, q,
                "parameter '" + name + "' has data type " + std::to_string(type) +
                    " (expected -1 char, 1 byte, 2 int16 or 4 float)");
      }
      p.type = static_cast<ParamType>(type);
      const int ndims = in.u8(sec, q + 1);
      if (ndims > 7) {
        in.fail(sec, q + 1,
                "parameter '" + name + "' has " + std::to_string(ndims) +
                    " dimensions (at most 7 allowed)");
      }
      std::size_t count = 1;
      for (int d = 0; d < ndims; ++d) {
        const int dim = in.u8(sec, q + 2 + static_cast<std::size_t>(d));
        p.dims.push_back(dim);
        count *= static_cast<std::size_t>(dim);
      }
      q += 2 + static_cast<std::size_t>(ndims);
      const std::size_t elem = static_cast<std::size_t>(std::abs(type));
      in.need(sec, q, count * elem);
      if (p.type == ParamType::character) {
        p.chars = std::string(in.chars(sec, q, count));
      } else {
        p.values.reserve(count);
        for (std::size_t i = 0; i < count; ++i) {
          const std::size_t o = q + i * elem;
          if (p.type == ParamType::byte) p.values.push_back(in.u8(sec, o));
          if (p.type == ParamType::int16) p.values.push_back(in.i16(sec, o));
          if (p.type == ParamType::float32) p.values.push_back(in.f32(sec, o));
        }
      }
      q += count * elem;
      const std::uint8_t dlen = in.u8(sec, q);
      p.description = trim(in.chars(sec, q + 1, dlen));
      // The group name is resolved below: a parameter may precede its group.
      p.group = std::to_string(id);
      f.parameters.push_back(std::move(p));
    }
    if (next_off == 0) break;  // the last record
    pos = next_word + next_off;
  }
  std::vector<int> orphan_ids;
  std::vector<int> orphan_counts;
  for (Parameter& p : f.parameters) {
    const int id = std::stoi(p.group);
    auto g =
        std::find_if(f.groups.begin(), f.groups.end(), [&](const Group& x) { return x.id == id; });
    if (g != f.groups.end()) {
      p.group = g->name;
      continue;
    }
    p.group = "GROUP" + std::to_string(id);
    auto it = std::find(orphan_ids.begin(), orphan_ids.end(), id);
    if (it == orphan_ids.end()) {
      orphan_ids.push_back(id);
      orphan_counts.push_back(1);
    } else {
      ++orphan_counts[static_cast<std::size_t>(it - orphan_ids.begin())];
    }
  }
  for (std::size_t i = 0; i < orphan_ids.size(); ++i) {
    const std::string id = std::to_string(orphan_ids[i]);
    f.warnings.push_back(std::to_string(orphan_counts[i]) +
                         " parameter(s) belong to group number " + id +
                         ", which is not defined; kept under the name GROUP" + id);
  }
}

Processor processor_from_byte(const Bytes& in, std::size_t off) {
  const std::uint8_t b = in.u8("parameter section", off);
  switch (b) {
    case 84:
      return Processor::intel;
    case 85:
      return Processor::dec;
    case 86:
      return Processor::mips;
    default:
      in.fail("parameter section", off,
              "processor type " + std::to_string(b) + " (expected 84 Intel, 85 DEC, 86 MIPS)");
  }
}

std::optional<double> number(const C3dFile& f, std::string_view g, std::string_view n,
                             std::size_t i = 0) {
  const Parameter* p = f.find(g, n);
  if (!p || p->type == ParamType::character || i >= p->values.size()) return std::nullopt;
  return p->values[i];
}

std::optional<long> count_param(const C3dFile& f, std::string_view g, std::string_view n) {
  const Parameter* p = f.find(g, n);
  if (!p || p->type == ParamType::character || p->values.empty()) return std::nullopt;
  return p->integer(0, true);
}

// Bytes of one frame of the data section with `analog_values` analog words per frame.
std::size_t data_frame_bytes(const C3dFile& f, long analog_values) {
  const std::size_t word = f.float_storage ? 4 : 2;
  return static_cast<std::size_t>(4L * f.header.points + analog_values) * word;
}

// True when the data section holds exactly the frames with that layout (up to the padding of
// its last 512-byte block).
bool data_fills_exactly(const C3dFile& f, long analog_values) {
  const std::size_t frame = data_frame_bytes(f, analog_values);
  const std::size_t start =
      static_cast<std::size_t>(std::max(f.header.data_block - 1, 0L)) * kBlock;
  if (frame == 0 || f.file_bytes < start || f.frames() <= 0) return false;
  const std::size_t need = frame * static_cast<std::size_t>(f.frames());
  const std::size_t have = f.file_bytes - start;
  return have >= need && have - need < kBlock;
}

void resolve_frames(C3dFile& f) {
  const Header& h = f.header;
  f.first_frame = h.first_frame;
  f.last_frame = h.last_frame;
  // C3D numbers frames from 1; a writer counting from 0 means the same frames, one lower.
  if (f.first_frame == 0) {
    f.first_frame = 1;
    f.last_frame = h.last_frame + 1;
    f.warnings.push_back("the header's first frame is 0 (C3D frames count from 1); frames " +
                         std::to_string(h.first_frame) + ".." + std::to_string(h.last_frame) +
                         " are read as 1.." + std::to_string(f.last_frame));
  }
  // POINT:FRAMES is int16 and the header's frame words are 16-bit: more than
  // 65,535 frames need TRIAL:ACTUAL_START_FIELD / ACTUAL_END_FIELD, each two
  // 16-bit words (low, high).
  const Parameter* s = f.find("TRIAL", "ACTUAL_START_FIELD");
  const Parameter* e = f.find("TRIAL", "ACTUAL_END_FIELD");
  if (s && e && s->values.size() >= 2 && e->values.size() >= 2) {
    const long first = s->integer(0, true) + 65536L * s->integer(1, true);
    const long last = e->integer(0, true) + 65536L * e->integer(1, true);
    if (last >= first && first >= 1 && (first != f.first_frame || last != f.last_frame)) {
      f.first_frame = first;
      f.last_frame = last;
    }
  } else if (const auto lf = number(f, "POINT", "LONG_FRAMES");
             lf && *lf > 65535.0 && f.last_frame - f.first_frame + 1 < static_cast<long>(*lf)) {
    f.last_frame = f.first_frame + static_cast<long>(*lf) - 1;
  }
  if (f.last_frame < f.first_frame) {
    fail(f.file, "header", 6,
         "last frame " + std::to_string(f.last_frame) + " is before first frame " +
             std::to_string(f.first_frame));
  }
  if (const auto pf = count_param(f, "POINT", "FRAMES");
      pf && f.frames() <= 65535 && *pf != f.frames()) {
    f.warnings.push_back("POINT:FRAMES is " + std::to_string(*pf) + " but the header gives " +
                         std::to_string(f.frames()) + " frames (" + std::to_string(f.first_frame) +
                         ".." + std::to_string(f.last_frame) + "); the header is used");
  }
}

}  // namespace

const char* processor_name(Processor p) {
  switch (p) {
    case Processor::intel:
      return "intel";
    case Processor::dec:
      return "dec";
    case Processor::mips:
      return "mips";
  }
  return "?";
}

std::size_t Parameter::count() const {
  std::size_t n = 1;
  for (int d : dims) n *= static_cast<std::size_t>(d);
  return n;
}

std::vector<std::string> Parameter::strings() const {
  std::vector<std::string> out;
  if (type != ParamType::character) return out;
  if (dims.size() <= 1) {
    out.push_back(trim(chars));
    return out;
  }
  const auto len = static_cast<std::size_t>(dims[0]);
  if (len == 0) return out;
  for (std::size_t i = 0; i + len <= chars.size(); i += len) {
    out.push_back(trim(std::string_view(chars).substr(i, len)));
  }
  return out;
}

long Parameter::integer(std::size_t i, bool as_uint16) const {
  if (i >= values.size()) return 0;
  const long v = std::lround(values[i]);
  if (as_uint16 && type == ParamType::int16 && v < 0) return v + 65536;
  return v;
}

const Parameter* C3dFile::find(std::string_view group, std::string_view name) const {
  const std::string g = upper(group), n = upper(name);
  for (const Parameter& p : parameters) {
    if (p.group == g && p.name == n) return &p;
  }
  return nullptr;
}

std::vector<std::string> C3dFile::strings_with_continuations(std::string_view group,
                                                             std::string_view name) const {
  std::vector<std::string> out;
  const Parameter* p = find(group, name);
  for (int k = 2; p; ++k) {
    const std::vector<std::string> s = p->strings();
    out.insert(out.end(), s.begin(), s.end());
    p = find(group, std::string(name) + std::to_string(k));
  }
  return out;
}

std::vector<double> C3dFile::values_with_continuations(std::string_view group,
                                                       std::string_view name) const {
  std::vector<double> out;
  const Parameter* p = find(group, name);
  for (int k = 2; p; ++k) {
    out.insert(out.end(), p->values.begin(), p->values.end());
    p = find(group, std::string(name) + std::to_string(k));
  }
  return out;
}

namespace {

struct LengthName {
  const char* name;  // upper case
  const char* unit;
  double metres;
};
constexpr LengthName kLengths[] = {
    {"MM", "mm", 1e-3},          {"CM", "cm", 1e-2},          {"M", "m", 1.0},
    {"MILLIMETERS", "mm", 1e-3}, {"MILLIMETRES", "mm", 1e-3}, {"CENTIMETERS", "cm", 1e-2},
    {"CENTIMETRES", "cm", 1e-2}, {"METERS", "m", 1.0},        {"METRES", "m", 1.0}};

}  // namespace

double metres_per_unit(std::string_view units) {
  const std::string u = upper(trim(units));
  for (const auto& l : kLengths) {
    if (u == l.name) return l.metres;
  }
  return 0.0;
}

std::string length_unit_from_prefix(std::string_view units) {
  const std::string u = upper(trim(units));
  if (u.empty()) return "";
  std::string found;
  for (const auto& l : kLengths) {
    if (std::string_view(l.name).starts_with(u)) {
      if (!found.empty() && found != l.unit) return "";  // "C": only cm; "M": mm or m
      found = l.unit;
    }
  }
  return found;
}

bool looks_like_c3d(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 2 * kBlock || bytes[1] != 0x50 || bytes[0] == 0) return false;
  const std::size_t p = (static_cast<std::size_t>(bytes[0]) - 1) * kBlock;
  return p + 4 <= bytes.size() && bytes[p + 1] == 0x50 && bytes[p + 3] >= 84 && bytes[p + 3] <= 86;
}

void parse_header(std::span<const std::uint8_t> bytes, C3dFile& f) {
  Bytes in(bytes, f.file);
  f.file_bytes = bytes.size();
  in.need("header", 0, kBlock);

  // Header word 1: parameter block and the 0x50 key.
  f.header.parameter_block = in.u8("header", 0);
  if (in.u8("header", 1) != 0x50) {
    in.fail("header", 1, "byte 2 is not 0x50: not a C3D file");
  }
  if (f.header.parameter_block < 2) {
    in.fail("header", 0,
            "parameter section block " + std::to_string(f.header.parameter_block) +
                " (must be 2 or more)");
  }
  const std::size_t pstart = static_cast<std::size_t>(f.header.parameter_block - 1) * kBlock;
  in.need("parameter section", pstart, 4);
  f.parameter_blocks = in.u8("parameter section", pstart + 2);
  in.proc = processor_from_byte(in, pstart + 3);
  f.processor = in.proc;

  Header& h = f.header;
  h.points = in.u16("header", 2);
  h.analog_per_frame = in.u16("header", 4);
  h.first_frame = in.u16("header", 6);
  h.last_frame = in.u16("header", 8);
  h.max_interpolation_gap = in.u16("header", 10);
  h.scale = in.f32("header", 12);
  h.data_block = in.u16("header", 16);
  h.analog_samples_per_frame = in.u16("header", 18);
  h.frame_rate_hz = in.f32("header", 20);
}

void parse_parameter_section(std::span<const std::uint8_t> bytes, C3dFile& f) {
  Bytes in(bytes, f.file);
  in.proc = f.processor;
  const Header& h = f.header;
  const std::size_t pstart = static_cast<std::size_t>(h.parameter_block - 1) * kBlock;
  // The parameter records: bounded by the declared section, or by the data
  // section when the declared block count is too small (some writers).
  std::size_t plimit = pstart + static_cast<std::size_t>(f.parameter_blocks) * kBlock;
  if (h.data_block > f.header.parameter_block) {
    plimit = std::max(plimit, static_cast<std::size_t>(h.data_block - 1) * kBlock);
  }
  plimit = std::min(plimit, in.size());
  parse_parameters(in, f, pstart, plimit);
}

void resolve_points(C3dFile& f) {
  const Header& h = f.header;
  // Storage and scale: POINT:SCALE, or the header's when missing.
  if (const auto s = number(f, "POINT", "SCALE")) {
    f.point_scale = *s;
  } else {
    f.point_scale = h.scale;
    f.warnings.push_back("POINT:SCALE missing; the header's scale factor " +
                         message_number(h.scale) + " is used");
  }
  f.float_storage = f.point_scale < 0.0;
  if ((h.scale < 0.0) != f.float_storage && h.scale != 0.0) {
    f.warnings.push_back("the header's scale " + message_number(h.scale) + " and POINT:SCALE " +
                         message_number(f.point_scale) +
                         " differ in sign; POINT:SCALE decides the "
                         "storage (" +
                         std::string(f.float_storage ? "float" : "int16") + ")");
  }
  f.point_scale = std::fabs(f.point_scale);
  if (f.point_scale == 0.0) {
    f.point_scale = 1.0;
    f.warnings.push_back("POINT:SCALE is 0; taken as 1");
  }

  if (const auto r = number(f, "POINT", "RATE"); r && *r > 0.0 && std::isfinite(*r)) {
    f.point_rate_hz = *r;
  } else {
    f.point_rate_hz = h.frame_rate_hz;
    f.warnings.push_back("POINT:RATE missing; the header's frame rate " +
                         message_number(h.frame_rate_hz) + " Hz is used");
  }
  if (!(f.point_rate_hz > 0.0) || !std::isfinite(f.point_rate_hz)) {
    fail(f.file, "header", 20,
         "point frame rate " + message_number(f.point_rate_hz) + " Hz is not positive");
  }
  resolve_frames(f);

  // Points: the header's count governs the data layout.
  const long npoints = h.points;
  if (const auto used = count_param(f, "POINT", "USED"); used && *used != npoints) {
    f.warnings.push_back("POINT:USED is " + std::to_string(*used) + " but the header gives " +
                         std::to_string(npoints) + " points; the header is used");
  }
  f.point_units = "mm";
  if (const Parameter* u = f.find("POINT", "UNITS")) {
    const auto s = u->strings();
    if (!s.empty() && !s[0].empty()) f.point_units = s[0];
  }
  // Some writers cut the unit's name to 4 characters ("mete"): a prefix of exactly one unit.
  if (metres_per_unit(f.point_units) == 0.0) {
    if (const std::string unit = length_unit_from_prefix(f.point_units); !unit.empty()) {
      f.warnings.push_back("POINT:UNITS '" + f.point_units + "' is read as '" + unit +
                           "' (the start of that unit's name, cut short by the writer)");
      f.point_units = unit;
    }
  }
  f.point_labels = f.strings_with_continuations("POINT", "LABELS");
  f.point_descriptions = f.strings_with_continuations("POINT", "DESCRIPTIONS");
  if (static_cast<long>(f.point_labels.size()) < npoints) {
    f.warnings.push_back("POINT:LABELS names " + std::to_string(f.point_labels.size()) + " of " +
                         std::to_string(npoints) +
                         " points; the rest are named "
                         "point_<n>");
  }
  f.point_labels.resize(static_cast<std::size_t>(npoints));
  for (long i = 0; i < npoints; ++i) {
    auto& l = f.point_labels[static_cast<std::size_t>(i)];
    if (l.empty()) l = "point_" + std::to_string(i + 1);
  }
  f.point_descriptions.resize(static_cast<std::size_t>(npoints));
}

void resolve_analog(C3dFile& f) {
  const Header& h = f.header;
  // Analog layout: header word 3 holds channels x samples per frame. Some writers store the
  // channel count there instead; the file's size then proves which layout the data have.
  int spf = h.analog_samples_per_frame;
  long nch = 0;
  long values = h.analog_per_frame;
  const auto used = count_param(f, "ANALOG", "USED");
  if (h.analog_per_frame > 0) {
    if (spf <= 0) {
      fail(f.file, "header", 18,
           "analog samples per frame is " + std::to_string(spf) + " but there are " +
               std::to_string(h.analog_per_frame) + " analog values per frame");
    }
    const bool divisible = h.analog_per_frame % spf == 0;
    const bool used_says_count = used && *used == h.analog_per_frame && spf > 1;
    const long alt_values = static_cast<long>(h.analog_per_frame) * spf;
    if ((!divisible || used_says_count) && data_fills_exactly(f, alt_values)) {
      f.warnings.push_back("the header's word 3 is " + std::to_string(h.analog_per_frame) +
                           ", read as the analog channel count (" +
                           std::to_string(h.analog_per_frame) + " channels x " +
                           std::to_string(spf) +
                           " samples per frame = " + std::to_string(alt_values) +
                           " values per frame), the layout the file's size proves");
      nch = h.analog_per_frame;
      values = alt_values;
    } else if (!divisible) {
      fail(f.file, "header", 4,
           std::to_string(h.analog_per_frame) +
               " analog values per frame is not a multiple "
               "of " +
               std::to_string(spf) + " samples per frame");
    } else {
      nch = h.analog_per_frame / spf;
    }
  } else {
    spf = std::max(spf, 0);
  }
  f.analog_values_per_frame = values;
  if (used && *used != nch) {
    f.warnings.push_back("ANALOG:USED is " + std::to_string(*used) + " but the header gives " +
                         std::to_string(nch) + " channels; the header is used");
  }
  f.samples_per_frame = spf;
  if (const auto r = number(f, "ANALOG", "RATE"); r && *r > 0.0 && std::isfinite(*r)) {
    f.analog_rate_hz = *r;
    if (nch > 0) {
      const double ratio = f.analog_rate_hz / f.point_rate_hz;
      if (std::fabs(ratio - std::round(ratio)) > 1e-6 * ratio) {
        throw InputError(f.file, "ANALOG:RATE " + message_number(f.analog_rate_hz) +
                                     " Hz is not an integer "
                                     "multiple of POINT:RATE " +
                                     message_number(f.point_rate_hz) + " Hz (ratio " +
                                     message_number(ratio) + "); such files are refused");
      }
      if (std::lround(ratio) != spf) {
        throw InputError(f.file, "ANALOG:RATE / POINT:RATE = " + message_number(ratio) +
                                     " but the header stores " + std::to_string(spf) +
                                     " analog samples per frame (inconsistent file)");
      }
    }
  } else {
    f.analog_rate_hz = f.point_rate_hz * spf;
    if (nch > 0) {
      f.warnings.push_back(
          std::string(f.find("ANALOG", "RATE") ? "ANALOG:RATE is " + message_number(r ? *r : 0.0)
                                               : "ANALOG:RATE missing") +
          "; derived from the header as " + std::to_string(spf) + " samples per frame x " +
          message_number(f.point_rate_hz) + " Hz = " + message_number(f.analog_rate_hz) + " Hz");
    }
  }
  const auto nchs = static_cast<std::size_t>(nch);
  f.analog_labels = f.strings_with_continuations("ANALOG", "LABELS");
  f.analog_descriptions = f.strings_with_continuations("ANALOG", "DESCRIPTIONS");
  f.analog_units = f.strings_with_continuations("ANALOG", "UNITS");
  f.analog_labels.resize(nchs);
  for (std::size_t i = 0; i < nchs; ++i) {
    if (f.analog_labels[i].empty()) f.analog_labels[i] = "channel_" + std::to_string(i + 1);
  }
  f.analog_descriptions.resize(nchs);
  f.analog_units.resize(nchs);
  if (const Parameter* fm = f.find("ANALOG", "FORMAT")) {
    const auto s = fm->strings();
    f.analog_unsigned = !s.empty() && upper(s[0]) == "UNSIGNED";
  }
  f.analog_scale = f.values_with_continuations("ANALOG", "SCALE");
  f.analog_offset = f.values_with_continuations("ANALOG", "OFFSET");
  if (nch > 0 && f.analog_scale.size() < nchs) {
    f.warnings.push_back("ANALOG:SCALE has " + std::to_string(f.analog_scale.size()) +
                         " values for " + std::to_string(nch) +
                         " channels; the missing ones are taken as 1");
  }
  if (nch > 0 && f.analog_offset.size() < nchs) {
    f.warnings.push_back("ANALOG:OFFSET has " + std::to_string(f.analog_offset.size()) +
                         " values for " + std::to_string(nch) +
                         " channels; the missing ones are taken as 0");
  }
  f.analog_scale.resize(nchs, 1.0);
  f.analog_offset.resize(nchs, 0.0);
  if (f.analog_unsigned) {
    // OFFSET is stored as int16; for unsigned data an offset above 32767 reads negative.
    for (double& o : f.analog_offset) {
      if (o < 0.0) o += 65536.0;
    }
  }
  if (const auto g = number(f, "ANALOG", "GEN_SCALE")) {
    f.analog_gen_scale = *g;
    if (f.analog_gen_scale == 0.0) {
      f.analog_gen_scale = 1.0;
      if (nch > 0) f.warnings.push_back("ANALOG:GEN_SCALE is 0; taken as 1");
    }
  } else if (nch > 0) {
    f.warnings.push_back("ANALOG:GEN_SCALE missing; taken as 1");
  }
}

void read_data_section(std::span<const std::uint8_t> bytes, C3dFile& f) {
  Bytes in(bytes, f.file);
  in.proc = f.processor;
  const Header& h = f.header;
  const long npoints = h.points;
  const int spf = f.samples_per_frame;
  const std::size_t nchs = f.analog_labels.size();
  const auto nch = static_cast<long>(nchs);
  // Data section.
  if (h.data_block < 2) {
    in.fail("header", 16,
            "data section block " + std::to_string(h.data_block) + " (must be 2 or more)");
  }
  if (const auto ds = count_param(f, "POINT", "DATA_START"); ds && *ds != h.data_block) {
    f.warnings.push_back("POINT:DATA_START is " + std::to_string(*ds) +
                         " but the header gives "
                         "block " +
                         std::to_string(h.data_block) + "; the header is used");
  }
  const std::size_t word = f.float_storage ? 4 : 2;
  const std::size_t frame_bytes = data_frame_bytes(f, f.analog_values_per_frame);
  const std::size_t dstart = static_cast<std::size_t>(h.data_block - 1) * kBlock;
  if (frame_bytes > 0) {
    const std::size_t avail = dstart <= in.size() ? (in.size() - dstart) / frame_bytes : 0;
    const auto want = static_cast<std::size_t>(f.frames());
    // The header's frame range against the file's size: when the data section ends exactly
    // after a whole frame, short of the header's last (Optotrak writes a last frame and
    // POINT:FRAMES of 1149 for 29 stored frames), or holds exactly POINT:FRAMES frames, the
    // size proves the count. A section ending inside a frame is a truncated file.
    const std::size_t data_bytes = dstart <= in.size() ? in.size() - dstart : 0;
    const std::size_t rest = data_bytes % frame_bytes;
    const auto pf = count_param(f, "POINT", "FRAMES");
    // POINT:FRAMES frames, then at most the padding of the last 512-byte block.
    const bool pf_agrees = pf && *pf > 0 && static_cast<std::size_t>(*pf) <= avail &&
                           data_bytes - static_cast<std::size_t>(*pf) * frame_bytes < kBlock;
    if (avail > 0 && avail < want && (rest == 0 || pf_agrees)) {
      const std::size_t k = pf_agrees ? static_cast<std::size_t>(*pf) : avail;
      std::erase_if(f.warnings,
                    [](const std::string& w) { return w.starts_with("POINT:FRAMES is "); });
      f.warnings.push_back("the header gives frames " + std::to_string(f.first_frame) + ".." +
                           std::to_string(f.last_frame) + " (" + std::to_string(want) +
                           ") but the data section " +
                           (pf_agrees ? "holds POINT:FRAMES = " + std::to_string(k) + " frames"
                                      : "ends exactly after frame " + std::to_string(k)) +
                           " (the file's size); " + std::to_string(k) + " frames are read");
      f.last_frame = f.first_frame + static_cast<long>(k) - 1;
    }
  }
  const auto nframes = static_cast<std::size_t>(f.frames());
  if (frame_bytes > 0) {
    const std::size_t avail = dstart <= in.size() ? (in.size() - dstart) / frame_bytes : 0;
    if (avail < nframes) {
      in.fail("data section", dstart + avail * frame_bytes,
              "frame " + std::to_string(avail + 1) + " of " + std::to_string(nframes) + " needs " +
                  std::to_string(frame_bytes) + " bytes but the file ends at byte " +
                  std::to_string(in.size()) + " (truncated)");
    }
  }
  const auto nf = static_cast<Eigen::Index>(nframes);
  const auto np = static_cast<Eigen::Index>(npoints);
  f.points.assign(static_cast<std::size_t>(npoints), Eigen::MatrixXd(nf, 3));
  f.residuals.resize(nf, np);
  f.camera_masks.resize(nf, np);
  f.analog.resize(nf * spf, static_cast<Eigen::Index>(nch));
  auto read_word = [&](std::size_t off) -> double {
    if (f.float_storage) return static_cast<double>(in.raw_f32(off));
    return static_cast<double>(static_cast<std::int16_t>(in.raw_u16(off)));
  };
  for (std::size_t fr = 0; fr < nframes; ++fr) {
    std::size_t off = dstart + fr * frame_bytes;
    const auto r = static_cast<Eigen::Index>(fr);
    for (Eigen::Index p = 0; p < np; ++p) {
      double xyz[3];
      for (int a = 0; a < 3; ++a) {
        xyz[a] = read_word(off);
        off += word;
      }
      // The fourth word: high byte = cameras that saw the point, low byte =
      // residual / scale; negative = invalid. In float files it is a float
      // holding that 16-bit integer.
      double w = read_word(off);
      off += word;
      long iw = std::isfinite(w) ? std::lround(w) : -1;
      if (iw < -32768 || iw > 65535) iw = -1;
      const auto w16 = static_cast<std::int16_t>(static_cast<std::uint16_t>(iw & 0xFFFF));
      Eigen::MatrixXd& pt = f.points[static_cast<std::size_t>(p)];
      if (w16 < 0 || iw < 0) {
        pt.row(r).setConstant(kNaN);
        f.residuals(r, p) = -1.0;
        f.camera_masks(r, p) = 0;
      } else {
        const double k = f.float_storage ? 1.0 : f.point_scale;
        for (int a = 0; a < 3; ++a) pt(r, a) = xyz[a] * k;
        f.residuals(r, p) = static_cast<double>(w16 & 0xFF) * f.point_scale;
        f.camera_masks(r, p) = (w16 >> 8) & 0x7F;
      }
    }
    for (int s = 0; s < spf; ++s) {
      const Eigen::Index row = r * spf + s;
      for (std::size_t c = 0; c < nchs; ++c) {
        double v;
        if (f.float_storage) {
          v = static_cast<double>(in.raw_f32(off));
        } else if (f.analog_unsigned) {
          v = static_cast<double>(in.raw_u16(off));
        } else {
          v = static_cast<double>(static_cast<std::int16_t>(in.raw_u16(off)));
        }
        off += word;
        f.analog(row, static_cast<Eigen::Index>(c)) =
            (v - f.analog_offset[c]) * f.analog_scale[c] * f.analog_gen_scale;
      }
    }
  }
}

C3dFile parse_c3d(std::span<const std::uint8_t> bytes, const std::string& file) {
  C3dFile f;
  f.file = file;
  parse_header(bytes, f);
  parse_parameter_section(bytes, f);
  resolve_points(f);
  resolve_analog(f);
  read_data_section(bytes, f);
  return f;
}

C3dFile read_c3d(const std::filesystem::path& path, FileCache* files) {
  FileCache own;
  const std::string& bytes = (files ? *files : own).bytes(path);
  if (bytes.empty()) throw InputError(path.string(), "header at byte offset 0: file is empty");
  return parse_c3d(std::string_view(bytes), path.string());
}

}  // namespace quadwalk::c3d
