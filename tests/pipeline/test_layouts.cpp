// Every stage's HDF5 layout is symmetric: the output read back from a trial file and written
// again gives the same group, attribute for attribute and dataset for dataset (so a stage reused
// from a file hands the next stages exactly what computing it would have).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "pipeline/lib/config.hpp"
#include "pipeline/lib/registry.hpp"
#include "pipeline/lib/trial_runner.hpp"
#include "stages/common/field_sink.hpp"
#include "stages/common/h5store.hpp"
#include "stages/common/param_field.hpp"
#include "stages/uncertainty/params.hpp"
#include "tests/pipeline/trial_fixture.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using namespace quadwalk;
using quadwalk::testing::TempDir;

namespace {

// The provenance attributes the runner adds beside a stage's own layout.
const std::set<std::string> kProvenance = {"stage", "stage_version", "config", "config_hash",
                                           "input_hash"};

// The names of an object's attributes, or of a group's members, in HDF5's name order.
herr_t collect_attribute(hid_t, const char* name, const H5A_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->emplace_back(name);
  return 0;
}
std::vector<std::string> all_attribute_names(const h5::Object& o) {
  std::vector<std::string> out;
  hsize_t at = 0;
  EXPECT_GE(H5Aiterate2(o.id(), H5_INDEX_NAME, H5_ITER_INC, &at, collect_attribute, &out), 0);
  return out;
}
std::vector<std::string> member_names(const h5::Group& g) {
  std::vector<std::string> out;
  hsize_t at = 0;
  EXPECT_GE(H5Literate(g.id(), H5_INDEX_NAME, H5_ITER_INC, &at, collect_link, &out), 0);
  return out;
}

std::vector<std::string> attribute_names(const h5::Group& g) {
  std::vector<std::string> out;
  for (const std::string& n : all_attribute_names(g)) {
    if (!kProvenance.count(n)) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

H5T_class_t type_class(const h5::Object& dataset) {
  const h5::Object t(H5Dget_type(dataset.id()));
  return H5Tget_class(t.id());
}

std::size_t points(hid_t space_id) {
  const h5::Object space(space_id);
  return static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.id()));
}

// An attribute's values as doubles (numbers) or as text (strings).
std::string attribute_text(const h5::Object& owner, const std::string& name) {
  const h5::Object a(H5Aopen(owner.id(), name.c_str(), H5P_DEFAULT));
  if (a.id() < 0) return "(no attribute " + name + ")";
  const std::size_t n = points(H5Aget_space(a.id()));
  const h5::Object type(H5Aget_type(a.id()));
  if (H5Tget_class(type.id()) == H5T_STRING) {
    // quadwalk writes variable-length strings: one or a list of them (a table's units).
    std::vector<char*> ptrs(n, nullptr);
    if (n > 0) {
      EXPECT_GE(H5Aread(a.id(), type.id(), ptrs.data()), 0);
    }
    std::string s;
    for (char* p : ptrs) {
      s += std::string(p ? p : "") + "\n";
      H5free_memory(p);
    }
    return s;
  }
  std::vector<double> v(n);
  if (n > 0) {
    EXPECT_GE(H5Aread(a.id(), H5T_NATIVE_DOUBLE, v.data()), 0);
  }
  std::string s;
  for (double x : v) s += std::isnan(x) ? "nan " : canonical_number(x) + " ";
  return s;
}

void expect_same_groups(const h5::Group& a, const h5::Group& b, const std::string& where) {
  const auto na = attribute_names(a);
  ASSERT_EQ(na, attribute_names(b)) << where;
  for (const auto& n : na) {
    EXPECT_EQ(attribute_text(a, n), attribute_text(b, n)) << where << " attribute " << n;
  }
  const std::vector<std::string> members = member_names(a);
  ASSERT_EQ(members, member_names(b)) << where;
  for (const std::string& n : members) {
    const h5::Object da = a.open_dataset(n), db = b.open_dataset(n);
    const std::size_t count = points(H5Dget_space(da.id()));
    EXPECT_EQ(count, points(H5Dget_space(db.id())));
    if (type_class(da) == H5T_COMPOUND) {
      const h5::Table ta = h5::read_table(a, n), tb = h5::read_table(b, n);
      EXPECT_EQ(ta.names, tb.names) << where << "/" << n;
      EXPECT_EQ(ta.units, tb.units) << where << "/" << n;
      EXPECT_EQ(ta.columns, tb.columns) << where << "/" << n;
    } else if (type_class(da) == H5T_STRING) {
      EXPECT_EQ(h5::read_strings(a, n), h5::read_strings(b, n)) << where << "/" << n;
    } else {
      std::vector<double> va(count), vb(count);
      if (count > 0) {
        ASSERT_GE(H5Dread(da.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, va.data()), 0);
        ASSERT_GE(H5Dread(db.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, vb.data()), 0);
      }
      for (std::size_t k = 0; k < count; ++k) {
        if (std::isnan(va[k]) && std::isnan(vb[k])) continue;
        ASSERT_EQ(va[k], vb[k]) << where << "/" << n << "[" << k << "]";
      }
    }
    const std::vector<std::string> attrs = all_attribute_names(da);
    EXPECT_EQ(attrs, all_attribute_names(db)) << where << "/" << n;
    for (const std::string& x : attrs) {
      EXPECT_EQ(attribute_text(da, x), attribute_text(db, x))
          << where << "/" << n << " attribute " << x;
    }
  }
}

// sample_trials/dog3/trial_01 processed into tmp/out, with the optional uncertainty stage on
// (few draws), so that every stage of the registry has its group.
TrialRun dog3_trial_01(const TempDir& tmp) {
  DogConfig dog = load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
  auto& u = dog.params.get<UncertaintyParams>("uncertainty");
  u.requested = true;
  u.draws = 3;
  h5::configure_library();
  return process_trial(fixture::source_dir() / "sample_trials/dog3/trial_01", dog, tmp / "out");
}

}  // namespace

TEST(StageLayouts, EveryStageReadsBackWhatItWrote) {
  const TempDir tmp = TempDir::for_current_test();
  const TrialRun run = dog3_trial_01(tmp);
  ASSERT_TRUE(run.summary.ok()) << run.summary.status;
  h5::configure_library();
  const h5::File original = h5::open_read(run.h5_file.string());
  h5::File copy = h5::create_file((tmp / "copy.h5").string());
  h5::Group root = copy.open_group("/");
  for (const StageDecl* s : builtin_registry().stages()) {
    const h5::Group from = original.open_group(s->name);
    h5::Group to = root.create_group(s->name);
    s->write(to, s->read(from));
    expect_same_groups(from, to, "/" + s->name);
  }
}

namespace {

// The names a stage's expose() hands out, and the table columns under "table.column".
class NameSink : public FieldSink {
 public:
  std::set<std::string> names;
  void number(const std::string& n, const std::string&, double) override { names.insert(n); }
  void integer(const std::string& n, long) override { names.insert(n); }
  void text(const std::string& n, const std::string&) override { names.insert(n); }
  void texts(const std::string& n, const std::vector<std::string>&) override { names.insert(n); }
  void list(const std::string& n, const std::string&, const std::vector<double>&, bool) override {
    names.insert(n);
  }
  void matrix(const std::string& n, const std::string&, const Eigen::MatrixXd&, bool) override {
    names.insert(n);
  }
  void array3(const std::string& n, const std::string&,
              const std::vector<Eigen::MatrixXd>&) override {
    names.insert(n);
  }
  void table(const std::string& n, const std::vector<TableColumn>& cols) override {
    names.insert(n);
    for (const auto& c : cols) names.insert(n + "." + c.name);
  }
};

}  // namespace

// The Python module's view of each stage (StageDecl::expose) names exactly what the stage's
// group holds: every attribute, dataset and table column, none more.
TEST(StageLayouts, ExposeNamesWhatTheGroupHolds) {
  const TempDir tmp = TempDir::for_current_test();
  const TrialRun run = dog3_trial_01(tmp);
  ASSERT_TRUE(run.summary.ok()) << run.summary.status;
  const h5::File file = h5::open_read(run.h5_file.string());
  for (const StageDecl* s : builtin_registry().stages()) {
    const h5::Group g = file.open_group(s->name);
    std::set<std::string> in_file;
    for (const auto& a : attribute_names(g)) in_file.insert(a);
    for (const std::string& n : member_names(g)) {
      in_file.insert(n);
      const h5::Object d = g.open_dataset(n);
      if (type_class(d) == H5T_COMPOUND) {
        const h5::Object t(H5Dget_type(d.id()));
        for (int k = 0; k < H5Tget_nmembers(t.id()); ++k) {
          char* member = H5Tget_member_name(t.id(), static_cast<unsigned>(k));
          in_file.insert(n + "." + member);
          H5free_memory(member);
        }
      }
    }
    NameSink sink;
    s->expose(sink, s->read(g));
    EXPECT_EQ(sink.names, in_file) << s->name;
  }
}
