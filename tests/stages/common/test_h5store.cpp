// The trial-file helpers: scalars as unit-suffixed group attributes, small datasets compact,
// large ones contiguous, both read back exactly with their units.
#include "stages/common/h5store.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;
using namespace quadwalk;

namespace {

fs::path temp_file(const std::string& name) {
  return fs::temp_directory_path() / ("quadwalk_test_h5store_" + name + ".h5");
}

H5D_layout_t layout_of(const H5::Group& g, const std::string& name) {
  return g.openDataSet(name).getCreatePlist().getLayout();
}

}  // namespace

TEST(H5Store, NameCarriesUnits) {
  EXPECT_TRUE(h5::name_carries_units("V_mps", "m/s"));
  EXPECT_TRUE(h5::name_carries_units("T_s", "s"));
  EXPECT_TRUE(h5::name_carries_units("az_min_mps2", "m/s^2"));
  EXPECT_TRUE(h5::name_carries_units("phase_pct", "%"));
  EXPECT_TRUE(h5::name_carries_units("I_kgm2", "kg m^2"));
  EXPECT_TRUE(h5::name_carries_units("froude", "1"));  // dimensionless: no suffix asked for
  EXPECT_FALSE(h5::name_carries_units("V_s", "m/s"));
  EXPECT_FALSE(h5::name_carries_units("x_m", "m/s"));
  EXPECT_FALSE(h5::name_carries_units("_s", "s"));  // a suffix alone is not a name
  EXPECT_FALSE(h5::name_carries_units("F_lbf", "lbf"));  // a unit quadwalk never writes
}

TEST(H5Store, ScalarIsAnAttributeOfTheGroup) {
  h5::quiet_errors();
  const fs::path p = temp_file("scalar");
  {
    H5::H5File f = h5::create_file(p.string());
    H5::Group g = f.createGroup("events");
    h5::write_scalar(g, "V_mps", 1.25, "m/s");
    h5::write_scalar(g, "froude", 0.3, "1");
    EXPECT_THROW(h5::write_scalar(g, "T_m", 0.5, "s"), std::logic_error);
  }
  H5::H5File f(p.string(), H5F_ACC_RDONLY);
  const H5::Group g = f.openGroup("events");
  EXPECT_EQ(h5::read_scalar(g, "V_mps"), 1.25);
  EXPECT_EQ(h5::attr_double(g, "froude"), 0.3);
  EXPECT_FALSE(g.nameExists("V_mps"));  // not a dataset
  EXPECT_FALSE(h5::has_attr(g, "T_m"));
  fs::remove(p);
}

TEST(H5Store, SmallDatasetsCompactLargeContiguousBothExact) {
  h5::quiet_errors();
  const fs::path p = temp_file("layout");
  std::vector<double> small(100), large(10000);
  for (std::size_t i = 0; i < small.size(); ++i) small[i] = 0.1 * static_cast<double>(i);
  for (std::size_t i = 0; i < large.size(); ++i) large[i] = 1.0 / (1.0 + static_cast<double>(i));
  {
    H5::H5File f = h5::create_file(p.string());
    H5::Group g = f.createGroup("com");
    h5::write_vector(g, "small_m", small, "m");  // 800 bytes: in the object header
    h5::write_vector(g, "large_s", large, "s");  // 80 kB: over HDF5's 64 KiB compact limit
    h5::write_strings(g, "names", {"trunk", "LH"});
  }
  H5::H5File f(p.string(), H5F_ACC_RDONLY);
  const H5::Group g = f.openGroup("com");
  EXPECT_EQ(layout_of(g, "small_m"), H5D_COMPACT);
  EXPECT_EQ(layout_of(g, "large_s"), H5D_CONTIGUOUS);
  EXPECT_EQ(h5::read_vector(g, "small_m"), small);
  EXPECT_EQ(h5::read_vector(g, "large_s"), large);
  EXPECT_EQ(h5::read_units(g, "small_m"), "m");
  EXPECT_EQ(h5::read_units(g, "large_s"), "s");
  EXPECT_EQ(h5::read_strings(g, "names"), (std::vector<std::string>{"trunk", "LH"}));
  fs::remove(p);
}

TEST(H5Store, ListsAreAttributesEmptyIncluded) {
  h5::quiet_errors();
  const fs::path p = temp_file("list");
  {
    H5::H5File f = h5::create_file(p.string());
    H5::Group g = f.createGroup("events");
    h5::write_list(g, "LH_on_s", {0.125, 0.875, 1.5}, "s");
    h5::write_list(g, "RF_window_on_s", {}, "s");
    EXPECT_THROW(h5::write_list(g, "LH_off_m", {1.0}, "s"), std::logic_error);
  }
  H5::H5File f(p.string(), H5F_ACC_RDONLY);
  const H5::Group g = f.openGroup("events");
  EXPECT_EQ(h5::read_list(g, "LH_on_s"), (std::vector<double>{0.125, 0.875, 1.5}));
  EXPECT_TRUE(h5::read_list(g, "RF_window_on_s").empty());
  EXPECT_FALSE(g.nameExists("LH_on_s"));
  fs::remove(p);
}
