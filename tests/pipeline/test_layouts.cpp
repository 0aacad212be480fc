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

}  // namespace

TEST(StageLayouts, EveryStageReadsBackWhatItWrote) {
  const TempDir tmp = TempDir::for_current_test();
  DogConfig dog = load_dog_file(fixture::source_dir() / "config/dogs/dog3.yaml");
  // The optional uncertainty stage on (few draws), so its group is read back too.
  auto& u = dog.params.get<UncertaintyParams>("uncertainty");
  u.requested = true;
  u.draws = 3;
  const TrialRun run =
      process_trial(fixture::source_dir() / "sample_trials/dog3/trial_01", dog, tmp / "out");
  ASSERT_TRUE(run.summary.ok()) << run.summary.status;
  h5::quiet_errors();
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
