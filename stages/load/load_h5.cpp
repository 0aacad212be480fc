#include "stages/load/load_h5.hpp"

#include "stages/common/field_sink.hpp"
#include "stages/common/h5store.hpp"

namespace quadwalk {
namespace {

std::vector<double> times(double t0, double rate, Eigen::Index n) {
  std::vector<double> t(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i)
    t[static_cast<std::size_t>(i)] = t0 + static_cast<double>(i) / rate;
  return t;
}

}  // namespace

void write_raw(h5::Group& g, const Raw& raw) {
  h5::write_matrix(g, "force_N", raw.force_N, "N");
  h5::Object f = g.open_dataset("force_N");
  h5::set_attr(f, "columns", std::string("Fx,Fy,Fz"));
  h5::set_attr(f, "frame", std::string("lab axes; force on the dog from the ground"));
  h5::write_vector(g, "force_time_s", times(raw.force_t0_s, raw.force_rate_hz, raw.force_N.rows()),
                   "s");
  h5::write_scalar(g, "force_rate_hz", raw.force_rate_hz, "Hz");
  h5::write_scalar(g, "force_t0_s", raw.force_t0_s, "s");
  h5::write_array3(g, "markers_m", raw.markers_m, "m");
  const Eigen::Index m = raw.markers_m.empty() ? 0 : raw.markers_m.front().rows();
  h5::write_strings(g, "marker_names", raw.marker_names);
  h5::write_vector(g, "marker_time_s", times(raw.marker_t0_s, raw.marker_rate_hz, m), "s");
  h5::write_scalar(g, "marker_rate_hz", raw.marker_rate_hz, "Hz");
  h5::write_scalar(g, "marker_t0_s", raw.marker_t0_s, "s");
  if (!raw.plate_force_N.empty()) {
    // Lab files with force plates: each plate's force on the dog and its
    // centre of pressure, samples x plates x 3.
    h5::write_array3(g, "plate_force_N", raw.plate_force_N, "N");
    h5::write_array3(g, "plate_cop_m", raw.plate_cop_m, "m");
  }
  std::vector<std::string> files, hashes;
  for (const auto& s : raw.sources) {
    files.push_back(s.path);
    hashes.push_back(s.sha256);
  }
  h5::write_strings(g, "source_files", files);
  h5::write_strings(g, "source_sha256", hashes);
  h5::set_attr(g, "markers_file", raw.markers_file);
  h5::set_attr(g, "force_file", raw.force_file);
  h5::write_strings(g, "warnings", raw.warnings);
  h5::set_attr(g, "dog", raw.meta.dog);
  h5::set_attr(g, "speed_label", raw.meta.speed_label);
  h5::set_attr(g, "notes", raw.meta.notes);
}

Raw read_raw(const h5::Group& g) {
  Raw raw;
  raw.force_N = h5::read_matrix(g, "force_N");
  raw.force_rate_hz = h5::read_scalar(g, "force_rate_hz");
  raw.force_t0_s = h5::read_scalar(g, "force_t0_s");
  raw.markers_m = h5::read_array3(g, "markers_m");
  raw.marker_names = h5::read_strings(g, "marker_names");
  raw.marker_rate_hz = h5::read_scalar(g, "marker_rate_hz");
  raw.marker_t0_s = h5::read_scalar(g, "marker_t0_s");
  if (g.has("plate_force_N")) {
    raw.plate_force_N = h5::read_array3(g, "plate_force_N");
    raw.plate_cop_m = h5::read_array3(g, "plate_cop_m");
  }
  const auto files = h5::read_strings(g, "source_files");
  const auto hashes = h5::read_strings(g, "source_sha256");
  for (std::size_t i = 0; i < files.size() && i < hashes.size(); ++i) {
    raw.sources.push_back({files[i], hashes[i]});
  }
  raw.markers_file = h5::attr_string(g, "markers_file");
  raw.force_file = h5::attr_string(g, "force_file");
  raw.warnings = h5::read_strings(g, "warnings");
  raw.meta.dog = h5::attr_string(g, "dog");
  raw.meta.speed_label = h5::attr_string(g, "speed_label");
  raw.meta.notes = h5::attr_string(g, "notes");
  return raw;
}

void expose_raw(FieldSink& s, const Raw& raw) {
  s.matrix("force_N", "N", raw.force_N, true);
  const auto force_time = times(raw.force_t0_s, raw.force_rate_hz, raw.force_N.rows());
  s.list("force_time_s", "s", force_time, false);
  s.number("force_rate_hz", "Hz", raw.force_rate_hz);
  s.number("force_t0_s", "s", raw.force_t0_s);
  s.array3("markers_m", "m", raw.markers_m);
  s.texts("marker_names", raw.marker_names);
  const Eigen::Index m = raw.markers_m.empty() ? 0 : raw.markers_m.front().rows();
  const auto marker_time = times(raw.marker_t0_s, raw.marker_rate_hz, m);
  s.list("marker_time_s", "s", marker_time, false);
  s.number("marker_rate_hz", "Hz", raw.marker_rate_hz);
  s.number("marker_t0_s", "s", raw.marker_t0_s);
  if (!raw.plate_force_N.empty()) {
    s.array3("plate_force_N", "N", raw.plate_force_N);
    s.array3("plate_cop_m", "m", raw.plate_cop_m);
  }
  std::vector<std::string> files, hashes;
  for (const auto& f : raw.sources) {
    files.push_back(f.path);
    hashes.push_back(f.sha256);
  }
  s.texts("source_files", files);
  s.texts("source_sha256", hashes);
  s.text("markers_file", raw.markers_file);
  s.text("force_file", raw.force_file);
  s.texts("warnings", raw.warnings);
  s.text("dog", raw.meta.dog);
  s.text("speed_label", raw.meta.speed_label);
  s.text("notes", raw.meta.notes);
}

}  // namespace quadwalk
