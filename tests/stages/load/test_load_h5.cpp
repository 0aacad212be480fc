// The load stage's HDF5 adapter is symmetric: read_raw(write_raw(raw)) gives back every field
// of Raw, the warnings and the names of the files included, so a reused /raw group and a
// freshly loaded trial are the same Raw.

#include "stages/load/load_h5.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stages/common/h5store.hpp"
#include "tests/support/temp_dir.hpp"

using namespace quadwalk;

namespace {

// Equal element by element, NaN equal to NaN.
void expect_same(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      if (std::isnan(a(i, j))) {
        EXPECT_TRUE(std::isnan(b(i, j))) << what << " (" << i << ", " << j << ")";
      } else {
        EXPECT_EQ(a(i, j), b(i, j)) << what << " (" << i << ", " << j << ")";
      }
    }
  }
}

Raw round_trip(const Raw& raw, const quadwalk::testing::TempDir& tmp) {
  const std::string path = (tmp / "trial.h5").string();
  {
    h5::File file = h5::create_file(path);
    h5::Group g = h5::create_group(file, "raw");
    write_raw(g, raw);
  }
  h5::File file = h5::open_read(path);
  return read_raw(file.open_group("raw"));
}

Raw full_raw() {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Raw raw;
  raw.force_rate_hz = 1000.0;
  raw.force_t0_s = 3.52;
  raw.force_N.resize(4, 3);
  raw.force_N << 1.5, -2.25, 300.125, 0, 0, 0, nan, nan, nan, 1e-9, -7.0, 12345.678;
  raw.marker_rate_hz = 250.0;
  raw.marker_t0_s = 3.52;
  raw.marker_names = {"trunk", "LH", "name, with comma"};
  for (int k = 0; k < 3; ++k) {
    Eigen::MatrixXd m(2, 3);
    m << 0.1 * k, 0.2, 0.5, nan, nan, nan;
    raw.markers_m.push_back(m);
  }
  for (int p = 0; p < 2; ++p) {
    raw.plate_force_N.push_back(raw.force_N * (p + 1));
    Eigen::MatrixXd cop(4, 3);
    cop << 0.1, 0.2, 0, nan, nan, nan, nan, nan, nan, 0.3 * p, 0.4, 0;
    raw.plate_cop_m.push_back(cop);
  }
  raw.markers_file = "trial/walk.trc";
  raw.force_file = "trial/walk.mot";
  raw.sources = {{"trial/walk.trc", std::string(64, 'a')},
                 {"trial/walk.mot", std::string(64, 'b')},
                 {"trial/trial.yaml", std::string(64, 'c')}};
  raw.meta = {"dog3", "slow", "two lines\nof notes"};
  raw.warnings = {
      "trial/walk.mot (ground_force_vxyz): the vertical force points down when "
      "loaded; negated",
      "trial/trial.yaml:4: unknown key 'colour' ignored"};
  return raw;
}

}  // namespace

TEST(LoadH5, RoundTripGivesBackEveryField) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const Raw a = full_raw();
  const Raw b = round_trip(a, tmp);
  EXPECT_EQ(b.force_rate_hz, a.force_rate_hz);
  EXPECT_EQ(b.force_t0_s, a.force_t0_s);
  expect_same(a.force_N, b.force_N, "force_N");
  EXPECT_EQ(b.marker_rate_hz, a.marker_rate_hz);
  EXPECT_EQ(b.marker_t0_s, a.marker_t0_s);
  EXPECT_EQ(b.marker_names, a.marker_names);
  ASSERT_EQ(b.markers_m.size(), a.markers_m.size());
  for (std::size_t k = 0; k < a.markers_m.size(); ++k) {
    expect_same(a.markers_m[k], b.markers_m[k], "markers_m " + std::to_string(k));
  }
  ASSERT_EQ(b.plate_force_N.size(), 2u);
  ASSERT_EQ(b.plate_cop_m.size(), 2u);
  for (std::size_t p = 0; p < 2; ++p) {
    expect_same(a.plate_force_N[p], b.plate_force_N[p], "plate_force_N " + std::to_string(p));
    expect_same(a.plate_cop_m[p], b.plate_cop_m[p], "plate_cop_m " + std::to_string(p));
  }
  EXPECT_EQ(b.markers_file, "trial/walk.trc");
  EXPECT_EQ(b.force_file, "trial/walk.mot");
  ASSERT_EQ(b.sources.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(b.sources[i].path, a.sources[i].path);
    EXPECT_EQ(b.sources[i].sha256, a.sources[i].sha256);
  }
  EXPECT_EQ(b.meta.dog, "dog3");
  EXPECT_EQ(b.meta.speed_label, "slow");
  EXPECT_EQ(b.meta.notes, "two lines\nof notes");
  EXPECT_EQ(b.warnings, a.warnings);
  EXPECT_EQ(b.force_t_end_s(), 3.52 + 3.0 / 1000.0);
}

// A plain-text trial: no plates, no warnings; the empty lists come back empty.
TEST(LoadH5, RoundTripOfATrialWithoutPlatesOrWarnings) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  Raw a = full_raw();
  a.plate_force_N.clear();
  a.plate_cop_m.clear();
  a.warnings.clear();
  a.markers_file = "trial/markers.csv";
  a.force_file = "trial/grf.csv";
  const Raw b = round_trip(a, tmp);
  EXPECT_TRUE(b.plate_force_N.empty());
  EXPECT_TRUE(b.plate_cop_m.empty());
  EXPECT_TRUE(b.warnings.empty());
  EXPECT_EQ(b.markers_file, "trial/markers.csv");
  EXPECT_EQ(b.force_file, "trial/grf.csv");
  expect_same(a.force_N, b.force_N, "force_N");
}

// The times written beside the samples (for readers of the file) are t0 + i / rate.
TEST(LoadH5, TimeColumnsFromRateAndOrigin) {
  const auto tmp = quadwalk::testing::TempDir::for_current_test();
  const Raw a = full_raw();
  round_trip(a, tmp);
  h5::File file = h5::open_read((tmp / "trial.h5").string());
  const h5::Group g = file.open_group("raw");
  const std::vector<double> t = h5::read_vector(g, "force_time_s");
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(t[3], 3.52 + 3.0 / 1000.0);
  EXPECT_EQ(h5::read_vector(g, "marker_time_s"), (std::vector<double>{3.52, 3.52 + 1.0 / 250.0}));
  EXPECT_EQ(h5::read_units(g, "force_N"), "N");
}
