// Every stage's HDF5 layout is symmetric: the output read back from a trial file and written
// again gives the same group, attribute for attribute and dataset for dataset (so a stage reused
// from a file hands the next stages exactly what computing it would have).

#include <H5Cpp.h>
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

std::vector<std::string> attribute_names(const H5::Group& g) {
  std::vector<std::string> out;
  for (int i = 0; i < g.getNumAttrs(); ++i) {
    const std::string n = g.openAttribute(static_cast<unsigned>(i)).getName();
    if (!kProvenance.count(n)) out.push_back(n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// An attribute or dataset's values as doubles (numbers) or as text (strings).
std::string attribute_text(const H5::Attribute& a) {
  const auto n = static_cast<std::size_t>(a.getSpace().getSimpleExtentNpoints());
  if (a.getTypeClass() == H5T_STRING) {
    // quadwalk writes variable-length strings: one or a list of them (a table's units).
    std::vector<char*> ptrs(n, nullptr);
    if (n > 0) a.read(a.getStrType(), ptrs.data());
    std::string s;
    for (char* p : ptrs) {
      s += std::string(p ? p : "") + "\n";
      H5free_memory(p);
    }
    return s;
  }
  std::vector<double> v(n);
  if (n > 0) a.read(H5::PredType::NATIVE_DOUBLE, v.data());
  std::string s;
  for (double x : v) s += std::isnan(x) ? "nan " : canonical_number(x) + " ";
  return s;
}

void expect_same_groups(const H5::Group& a, const H5::Group& b, const std::string& where) {
  const auto na = attribute_names(a);
  ASSERT_EQ(na, attribute_names(b)) << where;
  for (const auto& n : na) {
    EXPECT_EQ(attribute_text(a.openAttribute(n)), attribute_text(b.openAttribute(n)))
        << where << " attribute " << n;
  }
  ASSERT_EQ(a.getNumObjs(), b.getNumObjs()) << where;
  for (hsize_t i = 0; i < a.getNumObjs(); ++i) {
    const std::string n = a.getObjnameByIdx(i);
    ASSERT_TRUE(b.nameExists(n)) << where << " dataset " << n;
    const H5::DataSet da = a.openDataSet(n), db = b.openDataSet(n);
    EXPECT_EQ(da.getSpace().getSimpleExtentNpoints(), db.getSpace().getSimpleExtentNpoints());
    if (da.getTypeClass() == H5T_COMPOUND) {
      const h5::Table ta = h5::read_table(a, n), tb = h5::read_table(b, n);
      EXPECT_EQ(ta.names, tb.names) << where << "/" << n;
      EXPECT_EQ(ta.units, tb.units) << where << "/" << n;
      EXPECT_EQ(ta.columns, tb.columns) << where << "/" << n;
    } else if (da.getTypeClass() == H5T_STRING) {
      EXPECT_EQ(h5::read_strings(a, n), h5::read_strings(b, n)) << where << "/" << n;
    } else {
      const auto count = static_cast<std::size_t>(da.getSpace().getSimpleExtentNpoints());
      std::vector<double> va(count), vb(count);
      if (count > 0) {
        da.read(va.data(), H5::PredType::NATIVE_DOUBLE);
        db.read(vb.data(), H5::PredType::NATIVE_DOUBLE);
      }
      for (std::size_t k = 0; k < count; ++k) {
        if (std::isnan(va[k]) && std::isnan(vb[k])) continue;
        ASSERT_EQ(va[k], vb[k]) << where << "/" << n << "[" << k << "]";
      }
    }
    for (int k = 0; k < da.getNumAttrs(); ++k) {
      const H5::Attribute x = da.openAttribute(static_cast<unsigned>(k));
      EXPECT_EQ(attribute_text(x), attribute_text(db.openAttribute(x.getName())))
          << where << "/" << n << " attribute " << x.getName();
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
  const H5::H5File original(run.h5_file.string(), H5F_ACC_RDONLY);
  H5::H5File copy = h5::create_file((tmp / "copy.h5").string());
  H5::Group root = copy.openGroup("/");
  for (const StageDecl* s : builtin_registry().stages()) {
    const H5::Group from = original.openGroup(s->name);
    H5::Group to = root.createGroup(s->name);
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
  const H5::H5File file(run.h5_file.string(), H5F_ACC_RDONLY);
  for (const StageDecl* s : builtin_registry().stages()) {
    const H5::Group g = file.openGroup(s->name);
    std::set<std::string> in_file;
    for (const auto& a : attribute_names(g)) in_file.insert(a);
    for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
      const std::string n = g.getObjnameByIdx(i);
      in_file.insert(n);
      const H5::DataSet d = g.openDataSet(n);
      if (d.getTypeClass() == H5T_COMPOUND) {
        const H5::CompType t = d.getCompType();
        for (int k = 0; k < t.getNmembers(); ++k) {
          in_file.insert(n + "." + t.getMemberName(static_cast<unsigned>(k)));
        }
      }
    }
    NameSink sink;
    s->expose(sink, s->read(g));
    EXPECT_EQ(sink.names, in_file) << s->name;
  }
}
