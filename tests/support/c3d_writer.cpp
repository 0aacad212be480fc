#include "tests/support/c3d_writer.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace quadwalk::c3d {
namespace {

class Out {
 public:
  explicit Out(Processor p) : p_(p) {}
  std::string bytes;
  void u8(int v) { bytes.push_back(static_cast<char>(static_cast<std::uint8_t>(v & 0xFF))); }
  void i16(long v) {
    const auto w = static_cast<std::uint16_t>(v & 0xFFFF);
    if (p_ == Processor::mips) {
      u8(w >> 8);
      u8(w & 0xFF);
    } else {
      u8(w & 0xFF);
      u8(w >> 8);
    }
  }
  void f32(double v) {
    const auto f = static_cast<float>(v);
    std::uint32_t b = std::bit_cast<std::uint32_t>(f);
    if (p_ == Processor::dec) {
      // IEEE -> VAX F: value x 4 in IEEE layout, then the two 16-bit words swapped.
      if (f == 0.0f) {
        b = 0;
      } else {
        b = std::bit_cast<std::uint32_t>(f * 4.0f);
      }
      const std::uint32_t hi = b >> 16, lo = b & 0xFFFF;
      u8(static_cast<int>(hi & 0xFF));
      u8(static_cast<int>(hi >> 8));
      u8(static_cast<int>(lo & 0xFF));
      u8(static_cast<int>(lo >> 8));
      return;
    }
    if (p_ == Processor::mips) {
      for (int s = 24; s >= 0; s -= 8) u8(static_cast<int>((b >> s) & 0xFF));
    } else {
      for (int s = 0; s <= 24; s += 8) u8(static_cast<int>((b >> s) & 0xFF));
    }
  }
  void put_i16_at(std::size_t off, long v) {
    const auto w = static_cast<std::uint16_t>(v & 0xFFFF);
    const char a = static_cast<char>(w & 0xFF), b = static_cast<char>(w >> 8);
    if (p_ == Processor::mips) {
      bytes[off] = b;
      bytes[off + 1] = a;
    } else {
      bytes[off] = a;
      bytes[off + 1] = b;
    }
  }
  void pad_to_block() {
    while (bytes.size() % 512 != 0) u8(0);
  }

 private:
  Processor p_;
};

int proc_byte(Processor p) {
  return p == Processor::intel ? 84 : p == Processor::dec ? 85 : 86;
}

}  // namespace

WriteParam int_param(std::string group, std::string name, std::vector<double> values, bool scalar) {
  WriteParam p{std::move(group), std::move(name), ParamType::int16, {}, std::move(values), {}};
  if (!scalar) p.dims = {static_cast<int>(p.values.size())};
  return p;
}

WriteParam float_param(std::string group, std::string name, std::vector<double> values,
                       std::vector<int> dims) {
  WriteParam p{std::move(group), std::move(name),   ParamType::float32,
               std::move(dims),  std::move(values), {}};
  if (p.dims.empty() && p.values.size() != 1) p.dims = {static_cast<int>(p.values.size())};
  return p;
}

WriteParam string_param(std::string group, std::string name, const std::string& value) {
  return WriteParam{std::move(group),
                    std::move(name),
                    ParamType::character,
                    {static_cast<int>(value.size())},
                    {},
                    value};
}

WriteParam strings_param(std::string group, std::string name,
                         const std::vector<std::string>& values, int len) {
  std::size_t l = static_cast<std::size_t>(std::max(len, 1));
  for (const auto& v : values) l = std::max(l, v.size());
  std::string chars;
  for (const auto& v : values) chars += v + std::string(l - v.size(), ' ');
  return WriteParam{std::move(group),
                    std::move(name),
                    ParamType::character,
                    {static_cast<int>(l), static_cast<int>(values.size())},
                    {},
                    chars};
}

std::vector<WriteParam> standard_parameters(const C3dWriteSpec& spec,
                                            const std::vector<std::string>& point_labels,
                                            const std::vector<std::string>& analog_labels) {
  const auto np = static_cast<double>(spec.points.size());
  const auto nc = static_cast<std::size_t>(spec.analog.cols());
  std::vector<WriteParam> ps;
  ps.push_back(int_param("POINT", "USED", {np}, true));
  ps.push_back(
      float_param("POINT", "SCALE", {spec.float_storage ? -spec.point_scale : spec.point_scale}));
  ps.push_back(float_param("POINT", "RATE", {spec.point_rate_hz}));
  ps.push_back(
      int_param("POINT", "FRAMES", {static_cast<double>(std::min(spec.frames, 32767L))}, true));
  ps.push_back(strings_param("POINT", "LABELS", point_labels));
  ps.push_back(string_param("POINT", "UNITS", "mm"));
  ps.push_back(int_param("ANALOG", "USED", {static_cast<double>(nc)}, true));
  ps.push_back(float_param("ANALOG", "RATE", {spec.point_rate_hz * spec.samples_per_frame}));
  ps.push_back(float_param("ANALOG", "GEN_SCALE", {1.0}));
  if (nc > 0) {
    ps.push_back(float_param("ANALOG", "SCALE", std::vector<double>(nc, 1.0)));
    ps.push_back(int_param("ANALOG", "OFFSET", std::vector<double>(nc, 0.0)));
    ps.push_back(strings_param("ANALOG", "LABELS", analog_labels));
    ps.push_back(strings_param("ANALOG", "UNITS", std::vector<std::string>(nc, "N")));
  }
  return ps;
}

std::string write_c3d(const C3dWriteSpec& spec) {
  Out o(spec.processor);
  const bool fl = spec.float_storage;
  const auto np = static_cast<long>(spec.points.size());
  const long nc = spec.analog.cols();
  const long spf = spec.samples_per_frame;

  // Parameter section first (block 2), to know where the data starts.
  std::vector<std::string> groups;
  for (const auto& p : spec.params) {
    if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
  }
  const bool has_ds = std::any_of(spec.params.begin(), spec.params.end(), [](const WriteParam& p) {
    return p.group == "POINT" && p.name == "DATA_START";
  });
  std::vector<WriteParam> params = spec.params;
  if (!has_ds) {
    if (std::find(groups.begin(), groups.end(), "POINT") == groups.end()) groups.push_back("POINT");
    params.push_back(int_param("POINT", "DATA_START", {0.0}, true));
  }
  Out ps(spec.processor);
  ps.u8(1);
  ps.u8(0x50);
  ps.u8(0);  // block count, patched below
  ps.u8(proc_byte(spec.processor));
  std::size_t data_start_value_off = 0;
  auto record = [&](const std::string& name, int id, bool locked, auto&& body) {
    const int len = static_cast<int>(name.size());
    ps.u8(locked ? -len : len);
    ps.u8(id);
    ps.bytes += name;
    const std::size_t next_off = ps.bytes.size();
    ps.i16(0);
    body();
    ps.put_i16_at(next_off, static_cast<long>(ps.bytes.size() - next_off));
  };
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const int id = static_cast<int>(g + 1);
    record(groups[g], -id, false, [&] { ps.u8(0); });
    for (const auto& p : params) {
      if (p.group != groups[g]) continue;
      record(p.name, id, p.locked, [&] {
        ps.u8(static_cast<int>(p.type));
        ps.u8(static_cast<int>(p.dims.size()));
        for (int d : p.dims) ps.u8(d);
        if (p.type == ParamType::character) {
          ps.bytes += p.chars;
        } else {
          if (p.group == "POINT" && p.name == "DATA_START") data_start_value_off = ps.bytes.size();
          for (double v : p.values) {
            if (p.type == ParamType::byte) ps.u8(static_cast<int>(std::lround(v)));
            if (p.type == ParamType::int16) ps.i16(std::lround(v));
            if (p.type == ParamType::float32) ps.f32(v);
          }
        }
        ps.u8(0);  // description length
      });
    }
  }
  ps.u8(0);  // end of the parameter records
  ps.u8(0);
  ps.pad_to_block();
  const long pblocks = static_cast<long>(ps.bytes.size() / 512);
  ps.bytes[2] = static_cast<char>(pblocks);
  const long data_block = 2 + pblocks;
  if (data_start_value_off != 0 && !has_ds) ps.put_i16_at(data_start_value_off, data_block);

  // Header.
  o.u8(2);
  o.u8(0x50);
  o.i16(np);
  o.i16(spec.header_analog_word >= 0 ? spec.header_analog_word : nc * spf);
  o.i16(spec.first_frame);
  const long last = spec.header_last_frame >= 0
                        ? spec.header_last_frame
                        : std::min(spec.first_frame + spec.frames - 1, 65535L);
  o.i16(last);
  o.i16(10);
  o.f32(fl ? -spec.point_scale : spec.point_scale);
  o.i16(data_block);
  o.i16(spf);
  o.f32(spec.point_rate_hz);
  o.pad_to_block();
  o.bytes += ps.bytes;

  // Data.
  for (long fr = 0; fr < spec.frames; ++fr) {
    for (long p = 0; p < np; ++p) {
      const Eigen::MatrixXd& m = spec.points[static_cast<std::size_t>(p)];
      const bool invalid = m.row(fr).hasNaN();
      for (int a = 0; a < 3; ++a) {
        const double v = invalid ? 0.0 : m(fr, a);
        if (fl) {
          o.f32(v);
        } else {
          o.i16(std::lround(v / spec.point_scale));
        }
      }
      const double w = invalid ? -1.0 : 0.0;
      if (fl) {
        o.f32(w);
      } else {
        o.i16(std::lround(w));
      }
    }
    for (long s = 0; s < spf; ++s) {
      for (long c = 0; c < nc; ++c) {
        const double v = spec.analog(fr * spf + s, c);
        if (fl) {
          o.f32(v);
        } else {
          o.i16(std::lround(v));
        }
      }
    }
  }
  o.pad_to_block();
  return std::move(o.bytes);
}

std::string write_raw_as_c3d(const Raw& raw, Processor processor) {
  if (!(raw.marker_rate_hz > 0.0) || !(raw.force_rate_hz > 0.0)) {
    throw std::invalid_argument("write_raw_as_c3d: rates must be positive");
  }
  const double ratio = raw.force_rate_hz / raw.marker_rate_hz;
  if (std::fabs(ratio - std::round(ratio)) > 1e-9 * ratio || std::round(ratio) < 1.0) {
    throw std::invalid_argument(
        "write_raw_as_c3d: the force rate is not an integer multiple of the marker rate, which "
        "a C3D file cannot hold");
  }
  if (std::fabs(raw.force_t0_s - raw.marker_t0_s) > 1e-9) {
    throw std::invalid_argument("write_raw_as_c3d: the two clocks must start together");
  }
  C3dWriteSpec s;
  s.processor = processor;
  s.float_storage = true;
  s.point_rate_hz = raw.marker_rate_hz;
  s.samples_per_frame = static_cast<int>(std::lround(ratio));
  s.first_frame = std::lround(raw.marker_t0_s * raw.marker_rate_hz) + 1;
  const Eigen::Index nm = raw.markers_m.empty() ? 0 : raw.markers_m[0].rows();
  s.frames = std::min<long>(nm, raw.force_N.rows() / s.samples_per_frame);
  for (const auto& m : raw.markers_m) s.points.push_back(m.topRows(s.frames) * 1000.0);
  const Eigen::Index na = s.frames * s.samples_per_frame;
  s.analog = Eigen::MatrixXd::Zero(na, 6);
  s.analog.col(0) = raw.force_N.col(0).head(na);
  s.analog.col(1) = -raw.force_N.col(1).head(na);
  s.analog.col(2) = -raw.force_N.col(2).head(na);
  s.params = standard_parameters(s, raw.marker_names, {"Fx", "Fy", "Fz", "Mx", "My", "Mz"});
  for (auto& p : s.params) {
    if (p.name == "UNITS" && p.group == "ANALOG") {
      p = strings_param("ANALOG", "UNITS", {"N", "N", "N", "Nmm", "Nmm", "Nmm"});
    }
  }
  // One TYPE-2 plate, 1 m square centred on the lab origin, its axes x = lab
  // x, y = -lab y, z = -lab z (down), the plate origin 40 mm below the surface.
  s.params.push_back(int_param("FORCE_PLATFORM", "USED", {1}, true));
  s.params.push_back(int_param("FORCE_PLATFORM", "TYPE", {2}));
  s.params.push_back(int_param("FORCE_PLATFORM", "ZERO", {0, 0}));
  s.params.push_back(float_param("FORCE_PLATFORM", "CORNERS",
                                 {500, -500, 0, -500, -500, 0, -500, 500, 0, 500, 500, 0},
                                 {3, 4, 1}));
  s.params.push_back(float_param("FORCE_PLATFORM", "ORIGIN", {0, 0, -40}, {3, 1}));
  s.params.push_back(float_param("FORCE_PLATFORM", "CHANNEL", {}, {}));
  s.params.back() =
      WriteParam{"FORCE_PLATFORM", "CHANNEL", ParamType::int16, {6, 1}, {1, 2, 3, 4, 5, 6}, {}};
  return write_c3d(s);
}

void set_param(C3dWriteSpec& spec, const WriteParam& p) {
  for (auto& q : spec.params) {
    if (q.group == p.group && q.name == p.name) {
      q = p;
      return;
    }
  }
  spec.params.push_back(p);
}

}  // namespace quadwalk::c3d
