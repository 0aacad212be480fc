// The trial-file helpers: scalars as unit-suffixed group attributes, small datasets compact,
// large ones contiguous, both read back exactly with their units.
#include "stages/common/h5store.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

H5D_layout_t layout_of(const h5::Group& g, const std::string& name) {
  const h5::Object plist(H5Dget_create_plist(g.open_dataset(name).id()));
  return H5Pget_layout(plist.id());
}

hssize_t points_of(const h5::Object& ds) {
  const h5::Object space(H5Dget_space(ds.id()));
  return H5Sget_simple_extent_npoints(space.id());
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
  EXPECT_FALSE(h5::name_carries_units("_s", "s"));       // a suffix alone is not a name
  EXPECT_FALSE(h5::name_carries_units("F_lbf", "lbf"));  // a unit quadwalk never writes
}

TEST(H5Store, ScalarIsAnAttributeOfTheGroup) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path p = tmp / "scalar.h5";
  {
    h5::File f = h5::create_file(p.string());
    h5::Group g = f.create_group("events");
    h5::write_scalar(g, "V_mps", 1.25, "m/s");
    h5::write_scalar(g, "froude", 0.3, "1");
    EXPECT_THROW(h5::write_scalar(g, "T_m", 0.5, "s"), std::logic_error);
  }
  h5::File f = h5::open_read(p.string());
  const h5::Group g = f.open_group("events");
  EXPECT_EQ(h5::read_scalar(g, "V_mps"), 1.25);
  EXPECT_EQ(h5::attr_double(g, "froude"), 0.3);
  EXPECT_FALSE(g.has("V_mps"));  // not a dataset
  EXPECT_FALSE(h5::has_attr(g, "T_m"));
  fs::remove(p);
}

TEST(H5Store, SmallDatasetsCompactLargeContiguousBothExact) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path p = tmp / "layout.h5";
  std::vector<double> small(100), large(10000);
  for (std::size_t i = 0; i < small.size(); ++i) small[i] = 0.1 * static_cast<double>(i);
  for (std::size_t i = 0; i < large.size(); ++i) large[i] = 1.0 / (1.0 + static_cast<double>(i));
  {
    h5::File f = h5::create_file(p.string());
    h5::Group g = f.create_group("com");
    h5::write_vector(g, "small_m", small, "m");  // 800 bytes: in the object header
    h5::write_vector(g, "large_s", large, "s");  // 80 kB: over HDF5's 64 KiB compact limit
    h5::write_strings(g, "names", {"trunk", "LH"});
  }
  h5::File f = h5::open_read(p.string());
  const h5::Group g = f.open_group("com");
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
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path p = tmp / "list.h5";
  {
    h5::File f = h5::create_file(p.string());
    h5::Group g = f.create_group("events");
    h5::write_list(g, "LH_on_s", {0.125, 0.875, 1.5}, "s");
    h5::write_list(g, "RF_window_on_s", {}, "s");
    EXPECT_THROW(h5::write_list(g, "LH_off_m", {1.0}, "s"), std::logic_error);
  }
  h5::File f = h5::open_read(p.string());
  const h5::Group g = f.open_group("events");
  EXPECT_EQ(h5::read_list(g, "LH_on_s"), (std::vector<double>{0.125, 0.875, 1.5}));
  EXPECT_TRUE(h5::read_list(g, "RF_window_on_s").empty());
  EXPECT_FALSE(g.has("LH_on_s"));
  fs::remove(p);
}

// A stage's series as one compound dataset: fields in order, named like the columns, each
// column's units listed in a `units` attribute; checked through the C API as well as through
// read_table.
TEST(H5Store, TableIsOneCompoundDatasetWithNamedColumnsAndUnits) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path p = tmp / "table.h5";
  const std::vector<double> t = {0.0, 0.001, 0.002}, v = {1.5, -2.25, 3.0}, z = {0.1, 0.2, -0.3};
  {
    h5::File f = h5::create_file(p.string());
    h5::Group g = f.create_group("com");
    h5::write_table(g, "series", {{"t_s", &t, "s"}, {"vx_mps", &v, "m/s"}, {"z_m", &z, "m"}});
  }
  h5::File f = h5::open_read(p.string());
  const h5::Group g = f.open_group("com");
  const h5::Object ds = g.open_dataset("series");
  const hid_t type = H5Dget_type(ds.id());
  ASSERT_EQ(H5Tget_class(type), H5T_COMPOUND);
  ASSERT_EQ(H5Tget_nmembers(type), 3);
  char* second = H5Tget_member_name(type, 1);
  EXPECT_STREQ(second, "vx_mps");
  H5free_memory(second);
  EXPECT_EQ(H5Tget_size(type), 3 * sizeof(double));
  H5Tclose(type);
  EXPECT_EQ(points_of(ds), 3);
  EXPECT_EQ(layout_of(g, "series"), H5D_COMPACT);  // 72 bytes

  const h5::Table table = h5::read_table(g, "series");
  EXPECT_EQ(table.names, (std::vector<std::string>{"t_s", "vx_mps", "z_m"}));
  EXPECT_EQ(table.units, (std::vector<std::string>{"s", "m/s", "m"}));
  EXPECT_EQ(table.column("t_s"), t);
  EXPECT_EQ(table.column("vx_mps"), v);
  EXPECT_EQ(table.column("z_m"), z);
  try {
    (void)table.column("vz_mps");
    ADD_FAILURE() << "a missing column must throw";
  } catch (const h5::Error& e) {
    EXPECT_NE(std::string(e.what()).find("/com/series has no column 'vz_mps'"), std::string::npos)
        << e.what();
  }
}

TEST(H5Store, LargeTableIsContiguousAndReadsBackExactly) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path p = tmp / "table_large.h5";
  std::vector<double> a(3000), b(3000);
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = static_cast<double>(i) / 7.0;
    b[i] = -static_cast<double>(i * i);
  }
  {
    h5::File f = h5::create_file(p.string());
    h5::Group g = f.create_group("model");
    h5::write_table(g, "series", {{"Ep_J", &a, "J"}, {"P_com_W", &b, "W"}});
  }
  h5::File f = h5::open_read(p.string());
  const h5::Group g = f.open_group("model");
  EXPECT_EQ(layout_of(g, "series"), H5D_CONTIGUOUS);  // 48 KB > the compact limit
  const h5::Table table = h5::read_table(g, "series");
  EXPECT_EQ(table.column("Ep_J"), a);
  EXPECT_EQ(table.column("P_com_W"), b);
}

TEST(H5Store, TableRefusesUnequalLengthsRepeatedNamesAndNamesWithoutUnits) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path p = tmp / "table_bad.h5";
  h5::File f = h5::create_file(p.string());
  h5::Group g = f.create_group("com");
  const std::vector<double> two = {1, 2}, three = {1, 2, 3};
  EXPECT_THROW(h5::write_table(g, "a", {{"t_s", &two, "s"}, {"z_m", &three, "m"}}),
               std::logic_error);
  EXPECT_THROW(h5::write_table(g, "b", {{"t_s", &two, "s"}, {"t_s", &two, "s"}}), std::logic_error);
  EXPECT_THROW(h5::write_table(g, "c", {{"t_m", &two, "s"}}), std::logic_error);
  EXPECT_THROW(h5::write_table(g, "d", {}), std::logic_error);
  // Nothing half-written.
  EXPECT_FALSE(g.has("a") || g.has("b") || g.has("c") || g.has("d"));
  // A plain dataset is not a table.
  h5::write_vector(g, "t_s", two, "s");
  EXPECT_THROW((void)h5::read_table(g, "t_s"), h5::Error);
}

TEST(H5Store, EmptyTableReadsBackEmpty) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path p = tmp / "table_empty.h5";
  const std::vector<double> none;
  {
    h5::File f = h5::create_file(p.string());
    h5::Group g = f.create_group("com");
    h5::write_table(g, "series", {{"t_s", &none, "s"}, {"vx_mps", &none, "m/s"}});
  }
  h5::File f = h5::open_read(p.string());
  const h5::Table table = h5::read_table(f.open_group("com"), "series");
  EXPECT_EQ(table.names.size(), 2u);
  EXPECT_TRUE(table.column("vx_mps").empty());
}

// In-memory files (HDF5's core driver, built in a buffer kept per thread): two open at once in
// one thread (the second gets the driver's own memory) and a third after them (the kept buffer
// again, now larger than it needs) each give an image that, written to disk, reads back exactly
// as written, byte for byte HDF5's own copy of the image. The first file is larger than 1 MiB,
// so the buffer grows step by step.
TEST(H5Store, InMemoryFilesOpenTogetherOrInTurnGiveExactImages) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  auto values = [](std::size_t n, double scale) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = scale * static_cast<double>(i) + 0.25;
    return v;
  };
  auto fill = [](h5::File& f, const std::vector<double>& v) {
    h5::Group root = f.open_group("/");
    h5::Group g = h5::create_group(root, "g");
    h5::write_vector(g, "x_m", v, "m");
  };
  // in_place: the file was built in the thread's kept buffer, so its image is that memory
  // itself (the core driver's, H5Fget_vfd_handle), not a copy of it.
  auto save = [&](h5::File& f, const std::string& name, bool in_place) {
    // HDF5's own copy of the image, taken while the file is open.
    f.flush();
    std::string reference(static_cast<std::size_t>(H5Fget_file_image(f.id(), nullptr, 0)), '\0');
    ASSERT_EQ(H5Fget_file_image(f.id(), reference.data(), reference.size()),
              static_cast<ssize_t>(reference.size()));
    void* handle = nullptr;
    ASSERT_GE(H5Fget_vfd_handle(f.id(), H5P_DEFAULT, &handle), 0);
    const void* driver_memory = *static_cast<unsigned char**>(handle);
    const std::string_view image = h5::close_to_image(f);
    EXPECT_EQ(static_cast<const void*>(image.data()) == driver_memory, in_place) << name;
    EXPECT_TRUE(reference == image) << name;
    std::ofstream(tmp / name, std::ios::binary).write(image.data(), image.size());
  };
  auto read_back = [&](const std::string& name) {
    const h5::File f = h5::open_read((tmp / name).string());
    return h5::read_vector(f.open_group("g"), "x_m");
  };
  const std::vector<double> a = values(200000, 1.0), b = values(3000, -2.0), c = values(10, 3.0);
  {
    h5::File fa = h5::create_in_memory("a.h5");
    h5::File fb = h5::create_in_memory("b.h5");
    fill(fa, a);
    fill(fb, b);
    save(fb, "b.h5", false);  // the buffer is a's
    save(fa, "a.h5", true);
  }
  {
    h5::File fc = h5::create_in_memory("c.h5");
    fill(fc, c);
    save(fc, "c.h5", true);
  }
  EXPECT_EQ(read_back("a.h5"), a);
  EXPECT_EQ(read_back("b.h5"), b);
  EXPECT_EQ(read_back("c.h5"), c);
  EXPECT_GT(fs::file_size(tmp / "a.h5"), std::uintmax_t{1} << 20);
}

// A group of the file still open when it is closed to its image: HDF5 keeps the file open for
// the group, so its last bytes are not in the buffer yet; the image is HDF5's copy instead, and
// the next file gets the driver's own memory while the buffer is still the first file's.
TEST(H5Store, InMemoryFileWithAnObjectStillOpenGivesHdf5sCopy) {
  h5::configure_library();
  const std::vector<double> v = {1.5, 2.5, 3.5};
  std::string reference;
  std::string image;
  {
    h5::File f = h5::create_in_memory("open.h5");
    h5::Group root = f.open_group("/");
    h5::Group g = h5::create_group(root, "g");
    h5::write_vector(g, "x_m", v, "m");
    f.flush();
    reference.resize(static_cast<std::size_t>(H5Fget_file_image(f.id(), nullptr, 0)));
    ASSERT_EQ(H5Fget_file_image(f.id(), reference.data(), reference.size()),
              static_cast<ssize_t>(reference.size()));
    image = std::string(h5::close_to_image(f));  // g and root still open
  }
  EXPECT_TRUE(image == reference);
  // Read back from the image: the same values.
  const h5::Object fapl(H5Pcreate(H5P_FILE_ACCESS));
  ASSERT_GE(H5Pset_fapl_core(fapl.id(), 64 * 1024, false), 0);
  ASSERT_GE(H5Pset_file_image(fapl.id(), image.data(), image.size()), 0);
  const h5::File back(H5Fopen("open-back.h5", H5F_ACC_RDONLY, fapl.id()));
  ASSERT_GE(back.id(), 0);
  EXPECT_EQ(h5::read_vector(back.open_group("g"), "x_m"), v);
}

// h5::Error is a std::exception (HDF5's C++ exceptions were not, and twice let a bad file abort
// a command) and names the file and the object that failed.
TEST(H5Store, ErrorsAreStdExceptionsNamingFileAndObject) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path junk = tmp / "junk.h5";
  std::ofstream(junk) << "not an HDF5 file\n";
  try {
    (void)h5::open_read(junk.string());
    ADD_FAILURE() << "a text file must not open as HDF5";
  } catch (const std::exception& e) {
    EXPECT_EQ(std::string(e.what()), "cannot open " + junk.string() + " as an HDF5 file");
  }
  const fs::path p = tmp / "groups.h5";
  {
    h5::File f = h5::create_file(p.string());
    h5::Group g = f.create_group("com");
    h5::write_scalar(g, "V_mps", 1.0, "m/s");
  }
  const h5::File f = h5::open_read(p.string());
  try {
    (void)f.open_group("model");
    ADD_FAILURE() << "a missing group must throw";
  } catch (const h5::Error& e) {
    EXPECT_EQ(std::string(e.what()), "no group " + p.string() + ":/model");
  }
  try {
    (void)h5::attr_double(f.open_group("com"), "T_s");
    ADD_FAILURE() << "a missing attribute must throw";
  } catch (const h5::Error& e) {
    EXPECT_EQ(std::string(e.what()), "no attribute 'T_s' on " + p.string() + ":/com");
  }
}

// Copies of a handle share the object: it stays open while any copy lives, and the last one
// closes it.
TEST(H5Store, HandlesCloseTheirObjectWithTheLastCopy) {
  h5::configure_library();
  const TempDir tmp = TempDir::for_current_test();
  const fs::path p = tmp / "handles.h5";
  {
    h5::File f = h5::create_file(p.string());
    (void)f.create_group("com");
  }
  hid_t id = H5I_INVALID_HID;
  {
    const h5::File f = h5::open_read(p.string());
    h5::Group copy;
    {
      const h5::Group g = f.open_group("com");
      id = g.id();
      copy = g;
      EXPECT_EQ(H5Iget_ref(id), 2);
    }
    EXPECT_GT(H5Iis_valid(id), 0);  // the copy keeps it open
    EXPECT_EQ(H5Iget_ref(id), 1);
    h5::Group moved = std::move(copy);
    EXPECT_EQ(copy.id(), H5I_INVALID_HID);
    EXPECT_EQ(moved.id(), id);
  }
  EXPECT_LE(H5Iis_valid(id), 0);  // closed with its last handle
}
