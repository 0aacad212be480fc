// `make_c3d TRIAL_DIR OUT.c3d`: a plain-text trial folder written as one C3D file (the test
// support's writer, tests/support/c3d_writer.hpp), so the Python tests and the C3D example have
// a dog's C3D file without committing one. A C3D file's analog rate is an integer multiple of
// its point rate: a force record that is not (the bundled trials: 1000 Hz force, 240 Hz
// markers) is resampled linearly to the next multiple above it (here 1200 Hz).

#include <cmath>
#include <fstream>
#include <iostream>

#include "stages/load/trial_folder.hpp"
#include "tests/support/c3d_writer.hpp"

namespace {

// The force at `multiple` times the marker rate, linear between the file's samples.
void resample_force(quadwalk::Raw& raw) {
  const double ratio = raw.force_rate_hz / raw.marker_rate_hz;
  if (std::fabs(ratio - std::round(ratio)) <= 1e-9 * ratio) return;
  const double rate = std::ceil(ratio) * raw.marker_rate_hz;
  const Eigen::Index n_in = raw.force_N.rows();
  const double t_end = static_cast<double>(n_in - 1) / raw.force_rate_hz;
  const auto n = static_cast<Eigen::Index>(std::floor(t_end * rate)) + 1;
  Eigen::MatrixXd out(n, raw.force_N.cols());
  for (Eigen::Index i = 0; i < n; ++i) {
    const double x = static_cast<double>(i) / rate * raw.force_rate_hz;  // input sample index
    const auto k = std::min<Eigen::Index>(static_cast<Eigen::Index>(x), n_in - 2);
    const double w = x - static_cast<double>(k);
    out.row(i) = (1.0 - w) * raw.force_N.row(k) + w * raw.force_N.row(k + 1);
  }
  raw.force_N = out;
  raw.force_rate_hz = rate;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: make_c3d TRIAL_DIR OUT.c3d\n";
    return 2;
  }
  try {
    quadwalk::Raw raw = quadwalk::load_trial_folder(argv[1]);
    resample_force(raw);
    const std::string bytes = quadwalk::c3d::write_raw_as_c3d(raw);
    std::ofstream out(argv[2], std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out.flush()) {
      std::cerr << "make_c3d: cannot write " << argv[2] << "\n";
      return 1;
    }
  } catch (const std::exception& e) {
    std::cerr << "make_c3d: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
